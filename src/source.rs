//! Reading scene and include files: a regular file of bounded size, decoded as UTF-8,
//! with the diagnostic for text that is not. Shared by the loader and `#include`.
//!
//! A lone carriage return (the line break of old Mac files) is read as a line feed, as
//! POV-Ray reads it: comments end there and diagnostics count lines the same way. The
//! replacement keeps every byte offset, so spans stay valid.

use std::io::Read;
use std::path::Path;

use crate::diag::{Diagnostic, FileId, Span};

/// Why a source file could not be read.
pub enum ReadError {
    Io(std::io::Error),
    /// Not UTF-8: the text decoded lossily, the offset of the first bad byte, and the
    /// text read as Latin-1 (each byte one character, as POV-Ray reads such files) with
    /// that byte's offset in it.
    Utf8 {
        text: String,
        offset: usize,
        latin1: (String, usize),
    },
}

/// Scene and include files larger than this are refused rather than read.
pub const MAX_SOURCE_BYTES: u64 = 256 << 20;

/// Reads a scene or include file: a regular file of at most [`MAX_SOURCE_BYTES`]. A
/// folder, a device (`/dev/zero`), a pipe or a socket is refused by its metadata before
/// it is opened, so reading never blocks on a pipe or runs on without end; a file that
/// grows while it is read is still cut at the limit.
pub fn read_source(path: &Path) -> Result<String, ReadError> {
    let meta = std::fs::metadata(path).map_err(ReadError::Io)?;
    if !meta.is_file() {
        return Err(ReadError::Io(std::io::Error::other(not_a_file(&meta))));
    }
    let too_large =
        || ReadError::Io(std::io::Error::other(format!("it is larger than {} MiB", MAX_SOURCE_BYTES >> 20)));
    if meta.len() > MAX_SOURCE_BYTES {
        return Err(too_large());
    }
    let mut bytes = Vec::new();
    let file = std::fs::File::open(path).map_err(ReadError::Io)?;
    file.take(MAX_SOURCE_BYTES + 1).read_to_end(&mut bytes).map_err(ReadError::Io)?;
    if bytes.len() as u64 > MAX_SOURCE_BYTES {
        return Err(too_large());
    }
    // A byte-order mark says nothing the parser needs.
    if bytes.starts_with(b"\xEF\xBB\xBF") {
        bytes.drain(..3);
    }
    lone_cr_to_lf(&mut bytes);
    String::from_utf8(bytes).map_err(|e| {
        let offset = e.utf8_error().valid_up_to();
        let bytes = e.as_bytes();
        let latin1 = bytes.iter().copied().map(char::from).collect();
        // Each byte from 0x80 on takes two bytes once read as Latin-1.
        let latin1_offset = offset + bytes[..offset].iter().filter(|&&b| b >= 0x80).count();
        let latin1 = (latin1, latin1_offset);
        ReadError::Utf8 { text: String::from_utf8_lossy(e.as_bytes()).into_owned(), offset, latin1 }
    })
}

/// What a path that is not a regular file is, for "cannot read `x`: it is a directory".
fn not_a_file(meta: &std::fs::Metadata) -> &'static str {
    let t = meta.file_type();
    if t.is_dir() {
        return "it is a directory";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "it is a named pipe, not a regular file";
        }
        if t.is_socket() {
            return "it is a socket, not a regular file";
        }
        if t.is_char_device() || t.is_block_device() {
            return "it is a device, not a regular file";
        }
    }
    "it is not a regular file"
}

/// Scene text given directly (not read from a file), with lone carriage returns read as
/// line feeds, as for files.
pub fn normalise_text(text: &str) -> String {
    if !text.contains('\r') {
        return text.to_string();
    }
    let mut bytes = text.as_bytes().to_vec();
    lone_cr_to_lf(&mut bytes);
    // Replacing one ASCII byte with another keeps the text UTF-8.
    String::from_utf8(bytes).unwrap_or_else(|e| String::from_utf8_lossy(e.as_bytes()).into_owned())
}

/// Turns each `\r` not followed by `\n` into `\n`, in place.
fn lone_cr_to_lf(bytes: &mut [u8]) {
    for i in 0..bytes.len() {
        if bytes[i] == b'\r' && bytes.get(i + 1) != Some(&b'\n') {
            bytes[i] = b'\n';
        }
    }
}

/// The warning for a POV-Ray file that is not UTF-8 and was read as Latin-1.
pub fn latin1_warning(file: FileId, offset: usize) -> Diagnostic {
    Diagnostic::warning(
        "rayscene::utf8",
        "the file is not valid UTF-8; it was read as Latin-1",
        Span::new(file, offset, offset + 1),
    )
    .with_label("the first byte that is not UTF-8")
    .with_help("save the file as UTF-8 text to silence this")
}

pub fn utf8_error(file: FileId, offset: usize) -> Diagnostic {
    Diagnostic::error("rayscene::utf8", "the file is not valid UTF-8", Span::new(file, offset, offset + 1))
        .with_label("this byte does not belong to a UTF-8 character")
        .with_help("save the file as UTF-8 text")
}

/// The reason part of an I/O error, without the "(os error 2)" noise.
pub fn io_reason(e: &std::io::Error) -> String {
    match e.kind() {
        std::io::ErrorKind::NotFound => "no such file".into(),
        std::io::ErrorKind::PermissionDenied => "permission denied".into(),
        std::io::ErrorKind::IsADirectory => "it is a directory".into(),
        _ => {
            let s = e.to_string();
            s.split(" (os error").next().unwrap_or(&s).to_string()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lone_carriage_returns_become_line_feeds() {
        assert_eq!(normalise_text("a\rb\r\nc\n\r"), "a\nb\r\nc\n\n");
        assert_eq!(normalise_text("plain"), "plain");
    }
}

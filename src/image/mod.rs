//! Stage 5: writing pixels. Linear values are clipped, converted from the scene's
//! working gamma, sRGB-encoded and quantised as `floor(v * 255 + 0.5)`, as POV-Ray 3.7
//! does; then written as binary PPM or as PNG with an sRGB chunk. Files are written
//! atomically: to a temporary file beside the target, renamed into place only when
//! complete. The temporary file has a name no one can guess and is always created
//! fresh, so nothing planted at that name (a symbolic link to a precious file, say) is
//! ever opened.

mod buffer;
pub mod part;
mod png;
mod ppm;

pub use buffer::Image;

use std::ffi::OsString;
use std::fs::{File, OpenOptions};
use std::hash::BuildHasher;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicU64, Ordering};

use crate::colour::{srgb_decode, srgb_encode};

/// The output formats, chosen by file extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Ppm,
    Png,
}

impl Format {
    pub fn from_path(path: &Path) -> Option<Format> {
        match path.extension()?.to_str()?.to_ascii_lowercase().as_str() {
            "ppm" => Some(Format::Ppm),
            "png" => Some(Format::Png),
            _ => None,
        }
    }
}

/// One channel to a byte. `assumed_gamma` is the scene's working gamma: 1 means its
/// values are linear light.
pub fn encode_channel(v: f32, assumed_gamma: f64) -> u8 {
    let v = f64::from(v).clamp(0.0, 1.0);
    let linear = if assumed_gamma == 1.0 { v } else { v.powf(assumed_gamma) };
    (srgb_encode(linear) * 255.0 + 0.5).floor() as u8
}

/// The image as 8-bit sRGB, row-major RGB, encoded on all threads.
pub fn encode(image: &Image, assumed_gamma: f64) -> Vec<u8> {
    use rayon::prelude::*;
    const CHUNK: usize = 16 * 1024;
    let mut out = vec![0u8; image.pixels.len() * 3];
    let chunks = out.par_chunks_mut(CHUNK * 3).zip(image.pixels.par_chunks(CHUNK));
    if assumed_gamma == 1.0 {
        let table = ByteThresholds::shared();
        chunks.for_each(|(bytes, pixels)| encode_into(bytes, pixels, |c| table.encode(c)));
    } else {
        chunks.for_each(|(bytes, pixels)| encode_into(bytes, pixels, |c| encode_channel(c, assumed_gamma)));
    }
    out
}

fn encode_into(bytes: &mut [u8], pixels: &[[f32; 3]], channel: impl Fn(f32) -> u8) {
    for (b, p) in bytes.chunks_exact_mut(3).zip(pixels) {
        for (b, &c) in b.iter_mut().zip(p) {
            *b = channel(c);
        }
    }
}

/// `encode_channel` for linear scenes without a `powf` per channel. A value in (0, 1)
/// first looks up its bucket, the values sharing the top bits of their `f32`; most
/// buckets lie inside one byte. Otherwise the byte is found among the linear values at
/// which each byte begins, in eight comparisons, and values within rounding of such a
/// start are settled by the exact formula. The result is always the formula's.
struct ByteThresholds {
    starts: [f32; 256],
    /// Per bucket, its byte, or `MIXED` when the bucket spans the start of a byte.
    buckets: Vec<u16>,
}

/// `f32` bits dropped to find a value's bucket: buckets are 2^-9 of their values wide,
/// a fifth of the narrowest byte's width in linear light.
const BUCKET_SHIFT: u32 = 14;
const MIXED: u16 = u16::MAX;

impl ByteThresholds {
    /// The table, built once per process.
    fn shared() -> &'static ByteThresholds {
        static TABLE: std::sync::OnceLock<ByteThresholds> = std::sync::OnceLock::new();
        TABLE.get_or_init(ByteThresholds::new)
    }

    fn new() -> ByteThresholds {
        let mut starts = [0.0f32; 256];
        for (b, t) in starts.iter_mut().enumerate().skip(1) {
            *t = srgb_decode((b as f64 - 0.5) / 255.0) as f32;
        }
        let mut table = ByteThresholds { starts, buckets: Vec::new() };
        let count = (1.0f32.to_bits() >> BUCKET_SHIFT) as usize;
        // The byte is monotonic in the value, so equal bytes at a bucket's two ends
        // hold for all of it.
        table.buckets = (0..count as u32)
            .map(|i| {
                let first = table.search(f32::from_bits(i << BUCKET_SHIFT));
                let last = table.search(f32::from_bits(((i + 1) << BUCKET_SHIFT) - 1));
                if first == last { u16::from(first) } else { MIXED }
            })
            .collect();
        table
    }

    fn encode(&self, v: f32) -> u8 {
        if v > 0.0 && v < 1.0 {
            let byte = self.buckets[(v.to_bits() >> BUCKET_SHIFT) as usize];
            if byte != MIXED {
                return byte as u8;
            }
        }
        self.search(v)
    }

    fn search(&self, v: f32) -> u8 {
        // The last start not above v: the number of starts (after the first) <= v.
        let b = self.starts[1..].partition_point(|&t| t <= v);
        let near = |t: f32| (v - t).abs() <= t.abs() * 1e-5 + 1e-12;
        if near(self.starts[b]) || self.starts.get(b + 1).is_some_and(|&t| near(t)) {
            return encode_channel(v, 1.0);
        }
        b as u8
    }
}

/// The temporary file being written, so that an interrupt can remove it.
static IN_PROGRESS: Mutex<Option<PathBuf>> = Mutex::new(None);

/// Removes the temporary file of a write in progress, if any; for interrupt handlers.
pub fn remove_partial_output() {
    if let Some(p) = IN_PROGRESS.lock().ok().and_then(|mut g| g.take()) {
        let _ = std::fs::remove_file(p);
    }
}

/// Checks, before any work is done, that `path` can be written: it is not a folder or a
/// device, and a file can be created beside it.
pub fn check_writable(path: &Path) -> std::io::Result<()> {
    if let Ok(meta) = std::fs::metadata(path) {
        if meta.is_dir() {
            return Err(std::io::Error::other("it is a directory"));
        }
        if !meta.is_file() {
            return Err(std::io::Error::other("it is not a regular file"));
        }
    }
    let (file, tmp) = create_temp(path)?;
    drop(file);
    std::fs::remove_file(&tmp)
}

/// Whether `a` and `b` name the same existing file (through links too).
pub fn is_same_file(a: &Path, b: &Path) -> bool {
    let (Ok(x), Ok(y)) = (std::fs::metadata(a), std::fs::metadata(b)) else { return false };
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        x.dev() == y.dev() && x.ino() == y.ino()
    }
    #[cfg(not(unix))]
    {
        let _ = (x, y);
        matches!((a.canonicalize(), b.canonicalize()), (Ok(p), Ok(q)) if p == q)
    }
}

/// Text to store in an image file, as (key, text): PPM comments, PNG text chunks.
pub type Records<'a> = &'a [(&'a str, String)];

/// Writes `rgb` (8-bit, `width * height * 3` bytes) to `path` atomically, with
/// `records` in the file's header.
pub fn write(
    path: &Path,
    format: Format,
    (width, height): (u32, u32),
    rgb: &[u8],
    records: Records<'_>,
) -> std::io::Result<()> {
    let (file, tmp) = create_temp(path)?;
    if let Ok(mut g) = IN_PROGRESS.lock() {
        *g = Some(tmp.clone());
    }
    let result = (|| {
        let mut out = BufWriter::new(file);
        write_to(&mut out, format, (width, height), rgb, records)?;
        let file = out.into_inner().map_err(|e| e.into_error())?;
        file.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    if let Ok(mut g) = IN_PROGRESS.lock() {
        *g = None;
    }
    result
}

/// Creates a hidden temporary file in the target's folder (so the final rename stays on
/// one file system) under an unpredictable name. `create_new` is `O_CREAT | O_EXCL`: it
/// fails on any existing name, a symbolic link included, so it never follows one.
fn create_temp(path: &Path) -> std::io::Result<(File, PathBuf)> {
    let name = path.file_name().unwrap_or_default();
    let mut last = None;
    for _ in 0..16 {
        let mut tmp_name = OsString::from(".");
        tmp_name.push(name);
        tmp_name.push(format!(".{:016x}.tmp", unpredictable()));
        let tmp = path.with_file_name(tmp_name);
        match open_fresh(&tmp) {
            Ok(file) => return Ok((file, tmp)),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => last = Some(e),
            Err(e) => return Err(e),
        }
    }
    Err(last.unwrap_or_else(|| std::io::Error::other("cannot create a temporary file")))
}

/// Creates `path` for writing; fails if anything, a link included, is already there.
fn open_fresh(path: &Path) -> std::io::Result<File> {
    OpenOptions::new().write(true).create_new(true).open(path)
}

/// 64 bits no other process can predict: the standard library's randomly keyed hasher
/// (seeded from the operating system) over the process, the time and a counter.
fn unpredictable() -> u64 {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let now = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).unwrap_or_default();
    std::collections::hash_map::RandomState::new().hash_one((
        std::process::id(),
        now.as_nanos(),
        COUNTER.fetch_add(1, Ordering::Relaxed),
    ))
}

/// Writes the image to a stream (standard output, a buffer).
pub fn write_to(
    out: &mut impl Write,
    format: Format,
    (width, height): (u32, u32),
    rgb: &[u8],
    records: Records<'_>,
) -> std::io::Result<()> {
    match format {
        Format::Ppm => ppm::write(out, width, height, rgb, records),
        Format::Png => png::write(out, width, height, rgb, records),
    }
}

/// The file's bytes; a convenience for tests that compare them.
pub fn to_bytes(format: Format, width: u32, height: u32, rgb: &[u8]) -> std::io::Result<Vec<u8>> {
    let mut out = Vec::new();
    write_to(&mut out, format, (width, height), rgb, &[])?;
    out.flush()?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The table gives the formula's byte for every value, boundaries included.
    #[test]
    fn threshold_table_is_exact() {
        let table = ByteThresholds::shared();
        let mut v = -0.01f32;
        while v < 1.02 {
            assert_eq!(table.encode(v), encode_channel(v, 1.0), "at {v}");
            v += 1.0e-5;
        }
        for (b, &t) in table.starts.iter().enumerate().skip(1) {
            for x in [t, f32::from_bits(t.to_bits() - 1), f32::from_bits(t.to_bits() + 1)] {
                assert_eq!(table.encode(x), encode_channel(x, 1.0), "around the start of byte {b}");
            }
        }
        let direct = table.buckets.iter().filter(|&&b| b != MIXED).count();
        assert!(direct * 10 > table.buckets.len() * 9, "most buckets give their byte directly: {direct}");
    }

    /// A link planted where the temporary file goes is never followed, dangling or not.
    #[cfg(unix)]
    #[test]
    fn a_fresh_file_is_never_opened_through_a_link() {
        let dir = std::env::temp_dir().join(format!("rayscene-fresh-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("precious"), b"keep").unwrap();
        std::os::unix::fs::symlink(dir.join("precious"), dir.join("link")).unwrap();
        std::os::unix::fs::symlink(dir.join("nowhere"), dir.join("dangling")).unwrap();
        for name in ["link", "dangling"] {
            let e = open_fresh(&dir.join(name)).unwrap_err();
            assert_eq!(e.kind(), std::io::ErrorKind::AlreadyExists, "{name}");
        }
        assert_eq!(std::fs::read(dir.join("precious")).unwrap(), b"keep");
        assert!(!dir.join("nowhere").exists());
        let (a, b) = (unpredictable(), unpredictable());
        assert_ne!(a, b);
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// POV-Ray writes rgb 0.5 as 188 in a linear scene and as 128 with assumed_gamma 2.2.
    #[test]
    fn encoding_matches_pov_ray() {
        assert_eq!(encode_channel(0.5, 1.0), 188);
        assert_eq!(encode_channel(0.5, 2.2), 128);
        assert_eq!(encode_channel(0.0, 1.0), 0);
        assert_eq!(encode_channel(1.0, 1.0), 255);
        assert_eq!(encode_channel(7.0, 1.0), 255);
        assert_eq!(encode_channel(-1.0, 1.0), 0);
    }
}

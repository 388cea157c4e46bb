//! Binary PPM (P6), 8 bits per channel: the simplest image format there is. Records
//! are comments in the header (`# key: text`).

use std::io::{self, Write};

pub fn write(out: &mut impl Write, width: u32, height: u32, rgb: &[u8], records: super::Records<'_>) -> io::Result<()> {
    writeln!(out, "P6")?;
    for (key, text) in records {
        // A comment ends at the line's end: a record is one line.
        writeln!(out, "# {key}: {}", text.replace(['\n', '\r'], " "))?;
    }
    write!(out, "{width} {height}\n255\n")?;
    out.write_all(rgb)
}

//! 8-bit RGB PNG with an sRGB chunk (and the matching gAMA and cHRM chunks). Records
//! are `tEXt` chunks.

use std::io::{self, Write};

pub fn write(out: &mut impl Write, width: u32, height: u32, rgb: &[u8], records: super::Records<'_>) -> io::Result<()> {
    let mut encoder = png::Encoder::new(out, width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
    // The fast deflate tuned for PNG: a render's file is written in a fraction of the
    // time the balanced setting takes, a little larger.
    encoder.set_compression(png::Compression::Fast);
    for (key, text) in records {
        encoder.add_text_chunk(key.to_string(), text.clone()).map_err(io::Error::other)?;
    }
    let mut writer = encoder.write_header().map_err(io::Error::other)?;
    writer.write_image_data(rgb).map_err(io::Error::other)?;
    writer.finish().map_err(io::Error::other)
}

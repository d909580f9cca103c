//! Reading windows back from an X server: `xwd` output (X11's `XWDFileHeader`) as
//! 0x00RRGGBB pixels. Shared by the tests of real windows (`#[path]`-included).
#![allow(dead_code)]

use std::process::Command;

/// An image read back from the X server, as 0x00RRGGBB values.
#[derive(Debug)]
pub struct Image {
    /// Width.
    pub width: usize,
    /// Height.
    pub height: usize,
    /// 0x00RRGGBB, top row first.
    pub pixels: Vec<u32>,
}

/// Parses an XWD file (X11 `XWDFileHeader`: big-endian 32-bit fields) holding a ZPixmap
/// of 24 or 32 bits per pixel.
pub fn parse_xwd(data: &[u8]) -> Image {
    let field = |i: usize| u32::from_be_bytes(data[i * 4..i * 4 + 4].try_into().unwrap());
    let header_size = field(0) as usize;
    assert_eq!(field(1), 7, "XWD version");
    assert_eq!(field(2), 2, "ZPixmap");
    let width = field(4) as usize;
    let height = field(5) as usize;
    let msb_first = field(7) == 1;
    let bpp = field(11) as usize;
    let bytes_per_line = field(12) as usize;
    let masks = [field(14), field(15), field(16)];
    let ncolors = field(19) as usize;
    assert!(bpp == 24 || bpp == 32, "{bpp} bits per pixel");
    let start = header_size + ncolors * 12;
    assert!(data.len() >= start + bytes_per_line * height, "short XWD");
    let channel = |value: u32, mask: u32| -> u32 {
        let v = (value & mask) >> mask.trailing_zeros();
        let bits = mask.count_ones();
        if bits >= 8 {
            v >> (bits - 8)
        } else {
            v * 255 / ((1 << bits) - 1)
        }
    };
    let mut pixels = Vec::with_capacity(width * height);
    for y in 0..height {
        let row = &data[start + y * bytes_per_line..];
        for x in 0..width {
            let bytes = &row[x * bpp / 8..(x + 1) * bpp / 8];
            let value = if msb_first {
                bytes.iter().fold(0u32, |v, &b| (v << 8) | u32::from(b))
            } else {
                bytes
                    .iter()
                    .rev()
                    .fold(0u32, |v, &b| (v << 8) | u32::from(b))
            };
            let [r, g, b] = masks.map(|m| channel(value, m));
            pixels.push((r << 16) | (g << 8) | b);
        }
    }
    Image {
        width,
        height,
        pixels,
    }
}

/// The window's contents, by `xwd -id` (on the inherited `DISPLAY`).
pub fn screenshot(id: &str) -> Image {
    screenshot_on(None, id)
}

/// The window's contents, by `xwd -id`, on `display` (or the inherited `DISPLAY`).
pub fn screenshot_on(display: Option<&str>, id: &str) -> Image {
    let mut cmd = Command::new("xwd");
    cmd.args(["-silent", "-id", id]);
    if let Some(d) = display {
        cmd.env("DISPLAY", d);
    }
    let output = cmd
        .output()
        .expect("running xwd (scripts/deps.sh installs x11-apps)");
    assert!(
        output.status.success(),
        "xwd: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    parse_xwd(&output.stdout)
}

//! Pixel storage modes (`glPixelStore`, GL 1.5 spec section 3.6.1 and 4.3.2).

/// Pack (readback) or unpack parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelStore {
    /// `GL_*_SWAP_BYTES`
    pub swap_bytes: bool,
    /// `GL_*_LSB_FIRST`
    pub lsb_first: bool,
    /// `GL_*_ROW_LENGTH` (0: the image width)
    pub row_length: i32,
    /// `GL_*_SKIP_ROWS`
    pub skip_rows: i32,
    /// `GL_*_SKIP_PIXELS`
    pub skip_pixels: i32,
    /// `GL_*_ALIGNMENT`: 1, 2, 4 or 8.
    pub alignment: i32,
    /// `GL_*_IMAGE_HEIGHT`
    pub image_height: i32,
    /// `GL_*_SKIP_IMAGES`
    pub skip_images: i32,
}

impl Default for PixelStore {
    fn default() -> PixelStore {
        PixelStore {
            swap_bytes: false,
            lsb_first: false,
            row_length: 0,
            skip_rows: 0,
            skip_pixels: 0,
            alignment: 4,
            image_height: 0,
            skip_images: 0,
        }
    }
}

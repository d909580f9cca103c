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

/// The largest pixel map (`GL_MAX_PIXEL_MAP_TABLE`).
pub const MAX_PIXEL_MAP_TABLE: usize = 256;

/// The ten pixel maps, in the order of their enums (`GL_PIXEL_MAP_I_TO_I` is 0x0C70, then
/// S_TO_S, I_TO_R, I_TO_G, I_TO_B, I_TO_A, R_TO_R, G_TO_G, B_TO_B, A_TO_A).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PixelMap {
    /// `GL_PIXEL_MAP_I_TO_I`
    IToI = 0,
    /// `GL_PIXEL_MAP_S_TO_S`
    SToS,
    /// `GL_PIXEL_MAP_I_TO_R`
    IToR,
    /// `GL_PIXEL_MAP_I_TO_G`
    IToG,
    /// `GL_PIXEL_MAP_I_TO_B`
    IToB,
    /// `GL_PIXEL_MAP_I_TO_A`
    IToA,
    /// `GL_PIXEL_MAP_R_TO_R`
    RToR,
    /// `GL_PIXEL_MAP_G_TO_G`
    GToG,
    /// `GL_PIXEL_MAP_B_TO_B`
    BToB,
    /// `GL_PIXEL_MAP_A_TO_A`
    AToA,
}

impl PixelMap {
    /// The map a `GL_PIXEL_MAP_*` enum names.
    pub fn from_enum(e: u32) -> Option<PixelMap> {
        use PixelMap::*;
        const ALL: [PixelMap; 10] = [IToI, SToS, IToR, IToG, IToB, IToA, RToR, GToG, BToB, AToA];
        let i = e.checked_sub(crate::gl_enums::PIXEL_MAP_I_TO_I)? as usize;
        ALL.get(i).copied()
    }

    /// The map whose size a `GL_PIXEL_MAP_*_SIZE` enum queries.
    pub fn from_size_enum(e: u32) -> Option<PixelMap> {
        PixelMap::from_enum(e.checked_sub(0x40)?)
    }

    /// Whether the map's values are indices (I_TO_I, S_TO_S) rather than colors.
    pub fn to_index(self) -> bool {
        matches!(self, PixelMap::IToI | PixelMap::SToS)
    }

    /// Whether the map is looked up with an index (its size must be a power of two).
    pub fn from_index(self) -> bool {
        (self as usize) < PixelMap::RToR as usize
    }
}

/// Pixel transfer state (`glPixelTransfer`, `glPixelMap`, `glPixelZoom`; GL 1.5 spec
/// sections 3.6.3 and 3.6.5, state table 6.17).
#[derive(Clone, Debug, PartialEq)]
pub struct PixelTransfer {
    /// `GL_MAP_COLOR`
    pub map_color: bool,
    /// `GL_MAP_STENCIL`
    pub map_stencil: bool,
    /// `GL_INDEX_SHIFT`
    pub index_shift: i32,
    /// `GL_INDEX_OFFSET`
    pub index_offset: i32,
    /// `GL_RED_SCALE` ... `GL_ALPHA_SCALE`
    pub scale: [f32; 4],
    /// `GL_RED_BIAS` ... `GL_ALPHA_BIAS`
    pub bias: [f32; 4],
    /// `GL_DEPTH_SCALE`
    pub depth_scale: f32,
    /// `GL_DEPTH_BIAS`
    pub depth_bias: f32,
    /// The maps, indexed by [`PixelMap`]; each holds 1 to [`MAX_PIXEL_MAP_TABLE`] values
    /// (indices stored as floats for I_TO_I and S_TO_S).
    pub maps: [Vec<f32>; 10],
    /// `GL_ZOOM_X`, `GL_ZOOM_Y`
    pub zoom: [f32; 2],
}

impl Default for PixelTransfer {
    fn default() -> PixelTransfer {
        PixelTransfer {
            map_color: false,
            map_stencil: false,
            index_shift: 0,
            index_offset: 0,
            scale: [1.0; 4],
            bias: [0.0; 4],
            depth_scale: 1.0,
            depth_bias: 0.0,
            maps: std::array::from_fn(|_| vec![0.0]),
            zoom: [1.0, 1.0],
        }
    }
}

impl PixelTransfer {
    /// The map `m`.
    pub fn map(&self, m: PixelMap) -> &[f32] {
        &self.maps[m as usize]
    }

    /// Whether color scale and bias change nothing.
    pub fn color_identity(&self) -> bool {
        self.scale == [1.0; 4] && self.bias == [0.0; 4] && !self.map_color
    }
}

impl PixelStore {
    /// The store for a 1D or 2D image: SKIP_IMAGES and IMAGE_HEIGHT apply to 3D images
    /// only (GL 1.5 section 3.8.1), so they are zeroed.
    pub fn without_images(&self) -> PixelStore {
        PixelStore {
            skip_images: 0,
            image_height: 0,
            ..*self
        }
    }
}

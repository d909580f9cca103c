//! Rasterization state: shading, culling, polygon mode, point and line size
//! (GL 1.5 spec, sections 2.14.7 and 3.3-3.5).

/// Which faces are culled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CullMode {
    /// `GL_FRONT`
    Front,
    /// `GL_BACK`
    Back,
    /// `GL_FRONT_AND_BACK`
    FrontAndBack,
}

/// How polygons are drawn (`glPolygonMode`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PolygonMode {
    /// `GL_POINT`
    Point = 0,
    /// `GL_LINE`
    Line = 1,
    /// `GL_FILL`
    Fill = 2,
}

/// Rasterization state.
#[derive(Clone, Debug)]
pub struct RasterState {
    /// `GL_SHADE_MODEL` is `GL_SMOOTH`.
    pub smooth: bool,
    /// `GL_CULL_FACE`
    pub cull_enabled: bool,
    /// `GL_CULL_FACE_MODE`
    pub cull_mode: CullMode,
    /// `GL_FRONT_FACE` is `GL_CCW`.
    pub front_ccw: bool,
    /// `GL_POLYGON_MODE` for front and back faces.
    pub polygon_mode: [PolygonMode; 2],
    /// `GL_POINT_SIZE`
    pub point_size: f32,
    /// `GL_LINE_WIDTH`
    pub line_width: f32,
    /// `GL_POLYGON_OFFSET_POINT`, `_LINE`, `_FILL`, by [`PolygonMode`] order.
    pub offset_enabled: [bool; 3],
    /// `GL_POLYGON_OFFSET_FACTOR`
    pub offset_factor: f32,
    /// `GL_POLYGON_OFFSET_UNITS`
    pub offset_units: f32,
    /// Stippling, antialiasing and point parameters (sections 3.3-3.5).
    pub style: StyleState,
}

/// The largest point size and line width softgl draws (`GL_*_SIZE_RANGE`,
/// `GL_*_WIDTH_RANGE`, aliased and smooth): larger ones are clamped to it.
pub const MAX_POINT_SIZE: f32 = 64.0;
/// See [`MAX_POINT_SIZE`].
pub const MAX_LINE_WIDTH: f32 = 64.0;

/// Stippling, antialiasing and point parameters (GL 1.5 sections 3.3-3.5).
#[derive(Clone, Debug, PartialEq)]
pub struct StyleState {
    /// `GL_LINE_STIPPLE`
    pub line_stipple: bool,
    /// `GL_LINE_STIPPLE_REPEAT`, 1 to 256.
    pub line_stipple_factor: i32,
    /// `GL_LINE_STIPPLE_PATTERN`
    pub line_stipple_pattern: u16,
    /// `GL_POLYGON_STIPPLE`
    pub polygon_stipple: bool,
    /// The polygon stipple: bit x of row y for window pixel (x mod 32, y mod 32).
    pub polygon_stipple_mask: [u32; 32],
    /// `GL_POINT_SMOOTH`
    pub point_smooth: bool,
    /// `GL_LINE_SMOOTH`
    pub line_smooth: bool,
    /// `GL_POLYGON_SMOOTH`
    pub polygon_smooth: bool,
    /// `GL_POINT_SIZE_MIN`
    pub point_size_min: f32,
    /// `GL_POINT_SIZE_MAX`
    pub point_size_max: f32,
    /// `GL_POINT_FADE_THRESHOLD_SIZE`
    pub point_fade_threshold: f32,
    /// `GL_POINT_DISTANCE_ATTENUATION`: a, b, c of 1 / (a + b d + c d^2).
    pub point_attenuation: [f32; 3],
}

impl Default for StyleState {
    fn default() -> StyleState {
        StyleState {
            line_stipple: false,
            line_stipple_factor: 1,
            line_stipple_pattern: 0xFFFF,
            polygon_stipple: false,
            polygon_stipple_mask: [u32::MAX; 32],
            point_smooth: false,
            line_smooth: false,
            polygon_smooth: false,
            point_size_min: 0.0,
            point_size_max: MAX_POINT_SIZE,
            point_fade_threshold: 1.0,
            point_attenuation: [1.0, 0.0, 0.0],
        }
    }
}

impl RasterState {
    /// Whether polygon offset applies to polygons drawn in `mode`.
    pub fn offset_for(&self, mode: PolygonMode) -> bool {
        self.offset_enabled[mode as usize]
    }
}

impl Default for RasterState {
    fn default() -> RasterState {
        RasterState {
            smooth: true,
            cull_enabled: false,
            cull_mode: CullMode::Back,
            front_ccw: true,
            polygon_mode: [PolygonMode::Fill; 2],
            point_size: 1.0,
            line_width: 1.0,
            offset_enabled: [false; 3],
            offset_factor: 0.0,
            offset_units: 0.0,
            style: StyleState::default(),
        }
    }
}

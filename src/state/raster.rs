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
        }
    }
}

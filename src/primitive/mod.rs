//! Primitive assembly and processing (GL 1.5 sections 2.6.1, 2.12, 2.14.7, 3.5.1):
//! vertices become points, lines and triangles ([`assembly`]); triangles are given a
//! facing, culled, colored by face and provoking vertex, clipped ([`clip`]), projected to
//! window coordinates and handed to the rasterizer.

pub mod assembly;
pub mod clip;
pub mod feedback;

use glam::Vec4;

use crate::raster::scene::{Command, Renderer};
use crate::raster::{RasterVarying, RasterVertex};
use crate::state::derived::Derived;
use crate::state::raster::{CullMode, PolygonMode, RasterState};
use crate::vertex::{TexVertex, VertexOut};
use clip::ClipVertex;

pub use assembly::{Assembler, PrimitiveType};

/// A processed vertex as primitive assembly and the stages after it see it: a
/// [`VertexOut`], untextured, or a [`TexVertex`] with its varyings.
pub trait AssembledVertex: Copy {
    /// A placeholder, never drawn.
    const ZERO: Self;
    /// Whether the vertex has varyings for the rasterizer.
    const TEXTURED: bool;
    /// Position, colors, edge flag and fog.
    fn base(&self) -> &VertexOut;
    /// The varyings for the face `side` (0 front, 1 back); zero when untextured.
    fn varying(&self, side: usize) -> RasterVarying;
}

impl AssembledVertex for VertexOut {
    const ZERO: Self = VertexOut::ZERO;
    const TEXTURED: bool = false;
    #[inline(always)]
    fn base(&self) -> &VertexOut {
        self
    }
    #[inline(always)]
    fn varying(&self, _: usize) -> RasterVarying {
        RasterVarying::default()
    }
}

impl AssembledVertex for TexVertex {
    const ZERO: Self = TexVertex {
        v: VertexOut::ZERO,
        var: crate::vertex::Varying::ZERO,
    };
    const TEXTURED: bool = true;
    #[inline(always)]
    fn base(&self) -> &VertexOut {
        &self.v
    }
    #[inline(always)]
    fn varying(&self, side: usize) -> RasterVarying {
        RasterVarying {
            tex: self.var.tex,
            secondary: self.var.secondary[side],
        }
    }
}

/// Receives assembled primitives: the stage after assembly.
pub trait PrimitiveSink<V: AssembledVertex> {
    /// A point.
    fn point(&mut self, v: &V);
    /// A line segment; `pv` is the provoking vertex (for flat shading).
    fn line(&mut self, a: &V, b: &V, pv: &V);
    /// A triangle in the order given; `pv` is the provoking vertex of the primitive it
    /// came from (not necessarily one of the three: a quad's v3 provokes both halves);
    /// `edges[i]` is the edge flag of the edge from vertex i to vertex i+1 (polygon mode).
    fn triangle(&mut self, v: [&V; 3], pv: &V, edges: [bool; 3]);
    /// The line stipple counter restarts (GL 1.5 section 3.4.2): before each segment of
    /// `GL_LINES`, the first of a strip or loop, and each polygon (its edges in
    /// `GL_LINE` mode).
    fn reset_line_stipple(&mut self) {}
    /// Whether quads split along v1-v3 always (as Mesa's clipping path does; selection
    /// and feedback, which Mesa runs on that path, report the triangles).
    fn clip_split_quads(&self) -> bool {
        false
    }
}

/// The rest of the pipeline after assembly, drawing into a framebuffer.
pub struct Pipeline<'a> {
    /// Derived state (viewport transform and rasterizer ops).
    pub derived: &'a Derived,
    /// Raster state (culling, front face, polygon mode).
    pub raster: &'a RasterState,
    /// Two-sided lighting selects back colors for back faces.
    pub two_side: bool,
    /// Where primitives are recorded for rasterization.
    pub render: &'a mut Renderer,
    /// Scratch buffers for clipping, reused between triangles.
    pub scratch: &'a mut clip::Scratch,
    /// In `GL_SELECT` and `GL_FEEDBACK` mode, where primitives go instead of the
    /// rasterizer.
    pub capture: Option<&'a mut feedback::Capture>,
    /// What primitives are clipped against: the derived volume, whose guard band the
    /// rasterizer's scissoring makes invisible; when capturing, the view volume itself
    /// (selection and feedback see the clipped primitives, GL 1.5 section 5.2).
    pub clip: clip::ClipVolume,
}

/// Perspective division and the viewport transform (see [`crate::vertex::window`]).
fn to_window(d: &Derived, v: &ClipVertex) -> RasterVertex {
    raster_vertex(crate::vertex::window(d, v.pos), v.color, v.fog)
}

/// One unit of the 24-bit depth buffer in window depth: polygon offset's r.
const DEPTH_UNIT: f32 = 1.0 / 16_777_215.0;

/// Moves a vertex's window depth by a polygon offset. Not clamped here: the rasterizer
/// clamps each fragment's depth to [0, 1], as the spec says of the offset depth (clamping
/// the vertices would tilt the polygon's depth plane).
fn offset_depth(v: &mut RasterVertex, offset: f32) {
    if offset != 0.0 {
        v.z += offset;
    }
}

/// The depth offset of a polygon through window points `p` (x, y, depth) (GL 1.5 section
/// 3.5.5): `factor * m + units * r`, m = max(|dz/dx|, |dz/dy|), r one depth unit.
fn polygon_offset(raster: &RasterState, p: [Vec4; 3]) -> f32 {
    let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
    let area = e1.x * e2.y - e1.y * e2.x;
    let m = if area != 0.0 {
        let dzdx = (e1.z * e2.y - e2.z * e1.y) / area;
        let dzdy = (e2.z * e1.x - e1.z * e2.x) / area;
        dzdx.abs().max(dzdy.abs())
    } else {
        0.0
    };
    let o = raster.offset_factor * m + raster.offset_units * DEPTH_UNIT;
    if o.is_finite() { o } else { 0.0 }
}

fn raster_vertex(win: Vec4, color: Vec4, fog: f32) -> RasterVertex {
    RasterVertex {
        x: win.x,
        y: win.y,
        z: win.z,
        inv_w: win.w,
        color: color.to_array(),
        fog,
    }
}

impl<'a> Pipeline<'a> {
    /// The pipeline for the current state.
    pub fn new(
        derived: &'a Derived,
        raster: &'a RasterState,
        lighting: &crate::state::LightingState,
        render: &'a mut Renderer,
        scratch: &'a mut clip::Scratch,
        capture: Option<&'a mut feedback::Capture>,
    ) -> Pipeline<'a> {
        Pipeline {
            derived,
            raster,
            two_side: lighting.enabled && lighting.two_side,
            render,
            scratch,
            clip: if capture.is_some() {
                clip::ClipVolume {
                    gb: (1.0, 1.0),
                    ..derived.clip
                }
            } else {
                derived.clip
            },
            capture,
        }
    }

    /// Records a command for rasterization, flushing the scene first when it is full.
    fn record(&mut self, command: Command, y_min: f32, y_max: f32) {
        self.render.record(command, &self.derived.ops, y_min, y_max);
    }

    /// A point with the width and alpha fade its clip position gives it, with its
    /// varyings when textured.
    fn record_point(&mut self, mut v: RasterVertex, clip: Vec4, var: RasterVarying) {
        if let Some(c) = self.capture.as_deref_mut() {
            c.point(&v, &var);
            return;
        }
        let (size, fade) = self.derived.point_sizing.width(clip, false);
        if fade != 1.0 {
            v.color[3] = v.color[3].clamp(0.0, 1.0) * fade;
        }
        let half = size * 0.5 + 1.0;
        if self.derived.ops.texture.is_some() {
            self.render.record_varying(
                |at| Command::TexPoint(v, size, at),
                &[var],
                &self.derived.ops,
                v.y - half,
                v.y + half,
            );
        } else {
            self.record(Command::Point(v, size), v.y - half, v.y + half);
        }
    }

    /// Records a triangle, with its varyings when textured.
    fn record_triangle(&mut self, t: [RasterVertex; 3], var: [RasterVarying; 3]) {
        if let Some(c) = self.capture.as_deref_mut() {
            c.triangle(&t, &var);
            return;
        }
        let y_min = t[0].y.min(t[1].y).min(t[2].y);
        let y_max = t[0].y.max(t[1].y).max(t[2].y);
        if self.derived.ops.texture.is_some() {
            self.render.record_varying(
                |at| Command::TexTriangle(t, at),
                &var,
                &self.derived.ops,
                y_min,
                y_max,
            );
        } else {
            self.record(Command::Triangle(t), y_min, y_max);
        }
    }

    fn emit_line(&mut self, a: ClipVertex, b: ClipVertex) {
        self.emit_offset_line(a, b, 0.0);
    }

    /// A line whose window depth is moved by `offset` (a polygon's edge in GL_LINE mode).
    fn emit_offset_line(&mut self, a: ClipVertex, b: ClipVertex, offset: f32) {
        if let Some((a, b)) = clip::clip_line(a, b, &self.clip) {
            let (mut ra, mut rb) = (to_window(self.derived, &a), to_window(self.derived, &b));
            offset_depth(&mut ra, offset);
            offset_depth(&mut rb, offset);
            let reset = std::mem::take(&mut self.scratch.line_reset);
            if let Some(c) = self.capture.as_deref_mut() {
                c.line([&ra, &rb], [&a.var, &b.var], reset);
                return;
            }
            let half = self.derived.ops.line_width * 0.5 + 1.0;
            // The stipple counter of the first fragment, and where the next segment's
            // starts.
            let stipple = self.scratch.line_stipple;
            if self.derived.ops.style.line_stipple.is_some() {
                self.scratch.line_stipple = stipple.wrapping_add(
                    crate::raster::line::stipple_advance(&self.derived.ops, &ra, &rb),
                );
            }
            let (y_min, y_max) = (ra.y.min(rb.y) - half, ra.y.max(rb.y) + half);
            if self.derived.ops.texture.is_some() {
                self.render.record_varying(
                    |at| Command::TexLine([ra, rb], stipple, at),
                    &[a.var, b.var],
                    &self.derived.ops,
                    y_min,
                    y_max,
                );
            } else {
                self.record(Command::Line([ra, rb], stipple), y_min, y_max);
            }
        }
    }
}

impl Pipeline<'_> {
    /// The depth offset of the triangle `cv`, from its window coordinates (after clipping
    /// when a vertex is behind the eye; a triangle clipped away has none). Out of line:
    /// the common triangle has no offset, and its path stays short.
    #[cold]
    #[inline(never)]
    fn offset_of(&mut self, cv: &[ClipVertex; 3]) -> f32 {
        let d = self.derived;
        let win = |c: &ClipVertex| crate::vertex::window(d, c.pos);
        if cv.iter().all(|c| c.pos.w > 0.0) {
            // (User planes do not change a polygon's plane.)
            return polygon_offset(self.raster, [win(&cv[0]), win(&cv[1]), win(&cv[2])]);
        }
        let clipped: Vec<Vec4> = clip::clip_triangle(*cv, &self.clip, self.scratch)
            .iter()
            .map(win)
            .take(3)
            .collect();
        match clipped[..] {
            [a, b, c] => polygon_offset(self.raster, [a, b, c]),
            _ => 0.0,
        }
    }
}

impl<V: AssembledVertex> PrimitiveSink<V> for Pipeline<'_> {
    fn point(&mut self, v: &V) {
        let (var, v) = (v.varying(0), v.base());
        if !clip::point_kept(v.clip, &self.clip) {
            return;
        }
        let rv = raster_vertex(v.win, v.colors[0], v.fog);
        self.record_point(rv, v.clip, var);
    }

    fn reset_line_stipple(&mut self) {
        self.scratch.line_stipple = 0;
        self.scratch.line_reset = true;
    }

    fn clip_split_quads(&self) -> bool {
        self.capture.is_some()
    }

    fn line(&mut self, a: &V, b: &V, pv: &V) {
        let (ca, cb) = if self.derived.ops.smooth {
            (a.base().colors[0], b.base().colors[0])
        } else {
            (pv.base().colors[0], pv.base().colors[0])
        };
        self.emit_line(
            ClipVertex {
                pos: a.base().clip,
                color: ca,
                fog: a.base().fog,
                var: a.varying(0),
            },
            ClipVertex {
                pos: b.base().clip,
                color: cb,
                fog: b.base().fog,
                var: b.varying(0),
            },
        );
    }

    fn triangle(&mut self, tv: [&V; 3], pv: &V, edges: [bool; 3]) {
        let v = [tv[0].base(), tv[1].base(), tv[2].base()];
        // Facing from the homogeneous determinant: its sign is the sign of the window-space
        // area for any w, so it needs no division and works before clipping.
        let (p0, p1, p2) = (v[0].clip, v[1].clip, v[2].clip);
        let det = glam::Vec3::new(p0.x, p0.y, p0.w)
            .dot(glam::Vec3::new(p1.x, p1.y, p1.w).cross(glam::Vec3::new(p2.x, p2.y, p2.w)));
        if det == 0.0 || !det.is_finite() {
            return;
        }
        let ccw = det > 0.0;
        let front = ccw == self.raster.front_ccw;
        if self.raster.cull_enabled {
            let culled = match self.raster.cull_mode {
                CullMode::Front => front,
                CullMode::Back => !front,
                CullMode::FrontAndBack => true,
            };
            if culled {
                return;
            }
        }
        let side = usize::from(!front && self.two_side);
        let smooth = self.derived.ops.smooth;
        let color = |i: usize| -> Vec4 {
            if smooth {
                v[i].colors[side]
            } else {
                pv.base().colors[side]
            }
        };
        let cv = |i: usize| ClipVertex {
            pos: v[i].clip,
            color: color(i),
            fog: v[i].fog,
            var: tv[i].varying(side),
        };
        let mode = self.raster.polygon_mode[usize::from(!front)];
        let d = self.derived;
        let volume = self.clip;
        let vol = &volume;
        let offset = self.raster.offset_for(mode);
        if mode == PolygonMode::Fill
            && !offset
            && self.capture.is_none()
            && v.iter().all(|c| clip::inside_guard_band(c.clip, vol))
        {
            // Nothing to clip or offset (the common case): straight to window
            // coordinates, computed once per vertex; varyings only when textured.
            let t = [
                raster_vertex(v[0].win, color(0), v[0].fog),
                raster_vertex(v[1].win, color(1), v[1].fog),
                raster_vertex(v[2].win, color(2), v[2].fog),
            ];
            let y_min = t[0].y.min(t[1].y).min(t[2].y);
            let y_max = t[0].y.max(t[1].y).max(t[2].y);
            if V::TEXTURED {
                let var = [
                    tv[0].varying(side),
                    tv[1].varying(side),
                    tv[2].varying(side),
                ];
                self.render.record_varying(
                    |at| Command::TexTriangle(t, at),
                    &var,
                    &d.ops,
                    y_min,
                    y_max,
                );
            } else {
                self.record(Command::Triangle(t), y_min, y_max);
            }
            return;
        }
        self.general_triangle(
            [cv(0), cv(1), cv(2)],
            [v[0].win, v[1].win, v[2].win],
            mode,
            offset,
            edges,
        );
    }
}

impl Pipeline<'_> {
    /// A triangle with polygon offset, an unfilled polygon mode, or vertices to clip.
    fn general_triangle(
        &mut self,
        cv: [ClipVertex; 3],
        win: [Vec4; 3],
        mode: PolygonMode,
        offset: bool,
        edges: [bool; 3],
    ) {
        let offset = if offset { self.offset_of(&cv) } else { 0.0 };
        if mode != PolygonMode::Fill {
            // Unfilled polygons: edges with their flag set become lines, or vertices points.
            // Lines from the last edge (v2 to v0) on, as Mesa's unfilled stage orders them
            // (its feedback shows it; the stipple runs on in that order).
            let order: [usize; 3] = if mode == PolygonMode::Line {
                [2, 0, 1]
            } else {
                [0, 1, 2]
            };
            for i in order {
                if !edges[i] {
                    continue;
                }
                if mode == PolygonMode::Line {
                    self.emit_offset_line(cv[i], cv[(i + 1) % 3], offset);
                } else if clip::point_kept(cv[i].pos, &self.clip) {
                    let mut rv = to_window(self.derived, &cv[i]);
                    offset_depth(&mut rv, offset);
                    self.record_point(rv, cv[i].pos, cv[i].var);
                }
            }
            return;
        }
        let d = self.derived;
        let volume = self.clip;
        let vol = &volume;
        if cv.iter().all(|c| clip::inside_guard_band(c.pos, vol)) {
            // Nothing to clip: window coordinates were computed once per vertex.
            let mut t = [
                raster_vertex(win[0], cv[0].color, cv[0].fog),
                raster_vertex(win[1], cv[1].color, cv[1].fog),
                raster_vertex(win[2], cv[2].color, cv[2].fog),
            ];
            for r in &mut t {
                offset_depth(r, offset);
            }
            self.record_triangle(t, [cv[0].var, cv[1].var, cv[2].var]);
            return;
        }
        let mut win = std::mem::take(&mut self.scratch.window);
        let mut var = std::mem::take(&mut self.scratch.varyings);
        win.clear();
        var.clear();
        for c in clip::clip_triangle(cv, vol, self.scratch) {
            let mut r = to_window(d, c);
            offset_depth(&mut r, offset);
            win.push(r);
            var.push(c.var);
        }
        let capturing = self.capture.is_some();
        for i in 2..win.len() {
            if capturing {
                // The fan as Mesa's clipper emits it, around the first vertex taken last
                // (selection and feedback report the triangles).
                self.record_triangle([win[i - 1], win[i], win[0]], [var[i - 1], var[i], var[0]]);
            } else {
                self.record_triangle([win[0], win[i - 1], win[i]], [var[0], var[i - 1], var[i]]);
            }
        }
        self.scratch.window = win;
        self.scratch.varyings = var;
    }
}

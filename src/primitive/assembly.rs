//! Primitive assembly: the ten `glBegin` modes as a streaming state machine over processed
//! vertices (GL 1.5 section 2.6.1). Quads, quad strips and polygons are split into
//! triangles; every triangle carries its provoking vertex (table 2.2: the last vertex of the
//! primitive, the first for polygons) and its edge flags (strips and fans have none: all
//! their edges are boundary edges, section 2.6.2). Incomplete primitives at `glEnd` are
//! dropped, as the spec says. The sink is told where the line stipple restarts
//! ([`PrimitiveSink::reset_line_stipple`]): before each `GL_LINES` segment, the first segment
//! of a strip or loop, and each polygon (triangle, quad, `GL_POLYGON`; for its edges in
//! `GL_LINE` mode).

use super::PrimitiveSink;
use crate::gl_enums as gl;
use crate::vertex::VertexOut;

/// A `glBegin` mode, without GL enums.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PrimitiveType {
    /// `GL_POINTS`
    Points,
    /// `GL_LINES`
    Lines,
    /// `GL_LINE_STRIP`
    LineStrip,
    /// `GL_LINE_LOOP`
    LineLoop,
    /// `GL_TRIANGLES`
    Triangles,
    /// `GL_TRIANGLE_STRIP`
    TriangleStrip,
    /// `GL_TRIANGLE_FAN`
    TriangleFan,
    /// `GL_QUADS`
    Quads,
    /// `GL_QUAD_STRIP`
    QuadStrip,
    /// `GL_POLYGON`
    Polygon,
}

impl PrimitiveType {
    /// The mode for a `glBegin` enum, or None for an invalid one.
    pub fn from_gl(mode: u32) -> Option<PrimitiveType> {
        Some(match mode {
            gl::POINTS => PrimitiveType::Points,
            gl::LINES => PrimitiveType::Lines,
            gl::LINE_STRIP => PrimitiveType::LineStrip,
            gl::LINE_LOOP => PrimitiveType::LineLoop,
            gl::TRIANGLES => PrimitiveType::Triangles,
            gl::TRIANGLE_STRIP => PrimitiveType::TriangleStrip,
            gl::TRIANGLE_FAN => PrimitiveType::TriangleFan,
            gl::QUADS => PrimitiveType::Quads,
            gl::QUAD_STRIP => PrimitiveType::QuadStrip,
            gl::POLYGON => PrimitiveType::Polygon,
            _ => return None,
        })
    }
}

/// Streaming assembler: feed vertices in order, then `finish`.
#[derive(Clone, Debug)]
pub struct Assembler {
    mode: PrimitiveType,
    /// Vertices seen so far in this glBegin/glEnd.
    count: usize,
    /// The first vertex (fans, polygons, line loops).
    first: Option<VertexOut>,
    /// The three most recent vertices, a ring written at `head` (see [`Assembler::back`]);
    /// `count` says how many are real.
    ring: [VertexOut; 3],
    head: usize,
    /// A polygon's latest triangle, held back until we know whether its closing edge
    /// (back to the first vertex) is a boundary edge, i.e. whether it is the last one.
    pending: Option<([VertexOut; 3], [bool; 3])>,
}

impl Assembler {
    /// A new primitive of the given mode.
    pub fn new(mode: PrimitiveType) -> Assembler {
        Assembler {
            mode,
            count: 0,
            first: None,
            ring: [VertexOut::ZERO; 3],
            head: 0,
            pending: None,
        }
    }

    /// The mode.
    pub fn mode(&self) -> PrimitiveType {
        self.mode
    }

    /// The k-th most recent vertex (1: the previous one), k in 1..=3.
    #[inline(always)]
    fn back(&self, k: usize) -> &VertexOut {
        &self.ring[(self.head + 3 - k) % 3]
    }

    fn push_recent(&mut self, v: VertexOut) {
        self.ring[self.head] = v;
        self.head = (self.head + 1) % 3;
    }

    /// Adds one vertex, emitting whatever primitive it completes.
    pub fn vertex(&mut self, v: VertexOut, sink: &mut impl PrimitiveSink) {
        let i = self.count;
        self.count += 1;
        if i == 0 {
            self.first = Some(v);
        }
        use PrimitiveType::*;
        match self.mode {
            Points => sink.point(&v),
            Lines => {
                if i % 2 == 1 {
                    sink.reset_line_stipple();
                    sink.line(self.back(1), &v, &v);
                }
            }
            LineStrip | LineLoop => {
                if i == 1 {
                    sink.reset_line_stipple();
                }
                if i >= 1 {
                    sink.line(self.back(1), &v, &v);
                }
            }
            Triangles => {
                if i % 3 == 2 {
                    sink.reset_line_stipple();
                    let (a, b) = (self.back(2), self.back(1));
                    sink.triangle([a, b, &v], &v, [a.edge, b.edge, v.edge]);
                }
            }
            TriangleStrip => {
                if i >= 2 {
                    sink.reset_line_stipple();
                    let (a, b) = (self.back(2), self.back(1));
                    // Odd triangles swap the first two vertices to keep the winding.
                    if (i - 2).is_multiple_of(2) {
                        sink.triangle([a, b, &v], &v, [true; 3]);
                    } else {
                        sink.triangle([b, a, &v], &v, [true; 3]);
                    }
                }
            }
            TriangleFan => {
                if i >= 2 {
                    sink.reset_line_stipple();
                    let f = self.first.as_ref().expect("first");
                    sink.triangle([f, self.back(1), &v], &v, [true; 3]);
                }
            }
            Quads => {
                if i % 4 == 3 {
                    sink.reset_line_stipple();
                    let (a, b, c) = (self.back(3), self.back(2), self.back(1));
                    // The spec leaves the split to the implementation. Mesa's llvmpipe
                    // splits along v0-v2 when nothing needs clipping and along v1-v3 on its
                    // clipping path; smooth-shaded quads show the difference, so follow it.
                    // The last vertex provokes both halves either way.
                    let inside = [a, b, c, &v]
                        .iter()
                        .all(|p| super::clip::point_inside(p.clip));
                    if inside {
                        sink.triangle([a, b, c], &v, [a.edge, b.edge, false]);
                        sink.triangle([a, c, &v], &v, [false, c.edge, v.edge]);
                    } else {
                        sink.triangle([a, b, &v], &v, [a.edge, false, v.edge]);
                        sink.triangle([b, c, &v], &v, [b.edge, c.edge, false]);
                    }
                }
            }
            QuadStrip => {
                if i >= 3 && i % 2 == 1 {
                    sink.reset_line_stipple();
                    let (a, b, c) = (self.back(3), self.back(2), self.back(1));
                    // The quad (a, b, v, c): triangles (c, a, v) and (a, b, v).
                    sink.triangle([c, a, &v], &v, [true, false, true]);
                    sink.triangle([a, b, &v], &v, [true, true, false]);
                }
            }
            Polygon => {
                if i == 2 {
                    sink.reset_line_stipple();
                }
                if i >= 2 {
                    let (f, b) = (self.first.expect("first"), *self.back(1));
                    // A fan around the first vertex, which provokes (flat shading).
                    let first_edge = if i == 2 { f.edge } else { false };
                    if let Some((t, e)) = self.pending.take() {
                        sink.triangle([&t[0], &t[1], &t[2]], &t[0], e);
                    }
                    self.pending = Some(([f, b, v], [first_edge, b.edge, false]));
                }
            }
        }
        self.push_recent(v);
    }

    /// Ends the primitive (`glEnd`): closes a line loop; drops incomplete primitives.
    pub fn finish(&mut self, sink: &mut impl PrimitiveSink) {
        if self.mode == PrimitiveType::LineLoop && self.count >= 2 {
            let (last, first) = (*self.back(1), self.first.expect("first"));
            sink.line(&last, &first, &first);
        }
        if let Some((t, mut e)) = self.pending.take() {
            e[2] = t[2].edge;
            sink.triangle([&t[0], &t[1], &t[2]], &t[0], e);
        }
        self.count = 0;
        self.first = None;
        self.head = 0;
    }
}

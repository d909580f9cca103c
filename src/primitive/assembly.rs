//! Primitive assembly: the ten `glBegin` modes as a streaming state machine over processed
//! vertices (GL 1.5 section 2.6.1). Quads, quad strips and polygons are split into
//! triangles; every triangle carries its provoking vertex (table 2.2: the last vertex of the
//! primitive, the first for polygons) and its edge flags (strips and fans have none: all
//! their edges are boundary edges, section 2.6.2). Incomplete primitives at `glEnd` are
//! dropped, as the spec says. The sink is told where the line stipple restarts
//! ([`PrimitiveSink::reset_line_stipple`]): before each `GL_LINES` segment, the first segment
//! of a strip or loop, and each polygon (triangle, quad, `GL_POLYGON`; for its edges in
//! `GL_LINE` mode).

use super::{AssembledVertex, PrimitiveSink};
use crate::gl_enums as gl;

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

/// Streaming assembler: feed vertices in order, then `finish`. Generic over the vertex
/// type so that untextured vertices stay small.
#[derive(Clone, Debug)]
pub struct Assembler<V: AssembledVertex> {
    mode: PrimitiveType,
    /// Vertices seen so far in this glBegin/glEnd.
    count: usize,
    /// The first vertex (fans, polygons, line loops).
    first: Option<V>,
    /// The three most recent vertices, a ring written at `head` (see [`Assembler::back`]);
    /// `count` says how many are real.
    ring: [V; 3],
    head: usize,
    /// A polygon's latest triangle, held back until we know whether its closing edge
    /// (back to the first vertex) is a boundary edge, i.e. whether it is the last one.
    pending: Option<([V; 3], [bool; 3])>,
}

impl<V: AssembledVertex> Assembler<V> {
    /// A new primitive of the given mode.
    pub fn new(mode: PrimitiveType) -> Assembler<V> {
        Assembler {
            mode,
            count: 0,
            first: None,
            ring: [V::ZERO; 3],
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
    fn back(&self, k: usize) -> &V {
        &self.ring[(self.head + 3 - k) % 3]
    }

    fn push_recent(&mut self, v: V) {
        self.ring[self.head] = v;
        self.head = (self.head + 1) % 3;
    }

    /// Adds one vertex, emitting whatever primitive it completes.
    pub fn vertex(&mut self, v: V, sink: &mut impl PrimitiveSink<V>) {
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
                    sink.triangle(
                        [a, b, &v],
                        &v,
                        [a.base().edge, b.base().edge, v.base().edge],
                    );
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
                    self.quad([self.back(3), self.back(2), self.back(1), &v], sink);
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
                    let first_edge = if i == 2 { f.base().edge } else { false };
                    if let Some((t, e)) = self.pending.take() {
                        sink.triangle([&t[0], &t[1], &t[2]], &t[0], e);
                    }
                    self.pending = Some(([f, b, v], [first_edge, b.base().edge, false]));
                }
            }
        }
        self.push_recent(v);
    }

    /// Adds a batch of vertices, as [`Assembler::vertex`] for each in turn. Whole
    /// independent triangles and quads go to the sink straight from `vs`, without
    /// passing through the ring.
    pub fn vertices(&mut self, vs: &[V], sink: &mut impl PrimitiveSink<V>) {
        let n = match self.mode {
            PrimitiveType::Triangles => 3,
            PrimitiveType::Quads => 4,
            _ => 0,
        };
        let mut rest = vs;
        if n != 0 && self.count.is_multiple_of(n) && vs.len() >= n {
            if self.count == 0 {
                self.first = Some(vs[0]);
            }
            let whole = vs.len() / n * n;
            for p in vs[..whole].chunks_exact(n) {
                // The ring and count as if each vertex had been added on its own.
                self.count += n;
                if n == 3 {
                    let (a, b, c) = (&p[0], &p[1], &p[2]);
                    sink.reset_line_stipple();
                    sink.triangle([a, b, c], c, [a.base().edge, b.base().edge, c.base().edge]);
                } else {
                    self.quad([&p[0], &p[1], &p[2], &p[3]], sink);
                }
            }
            let tail = &vs[whole - 3..whole];
            self.ring = [tail[0], tail[1], tail[2]];
            self.head = 0;
            rest = &vs[whole..];
        }
        for v in rest {
            self.vertex(*v, sink);
        }
    }

    /// A quad (a, b, c, v) as two triangles.
    #[inline(always)]
    fn quad(&self, [a, b, c, v]: [&V; 4], sink: &mut impl PrimitiveSink<V>) {
        sink.reset_line_stipple();
        // The spec leaves the split to the implementation. Mesa's llvmpipe splits along
        // v0-v2 when nothing needs clipping and along v1-v3 on its clipping path;
        // smooth-shaded quads show the difference, so follow it. The last vertex
        // provokes both halves either way.
        let inside = !sink.clip_split_quads()
            && [a, b, c, v]
                .iter()
                .all(|p| super::clip::point_inside(p.base().clip));
        if inside {
            sink.triangle([a, b, c], v, [a.base().edge, b.base().edge, false]);
            sink.triangle([a, c, v], v, [false, c.base().edge, v.base().edge]);
        } else {
            sink.triangle([a, b, v], v, [a.base().edge, false, v.base().edge]);
            sink.triangle([b, c, v], v, [b.base().edge, c.base().edge, false]);
        }
    }

    /// Ends the primitive (`glEnd`): closes a line loop; drops incomplete primitives.
    pub fn finish(&mut self, sink: &mut impl PrimitiveSink<V>) {
        if self.mode == PrimitiveType::LineLoop && self.count >= 2 {
            let (last, first) = (*self.back(1), self.first.expect("first"));
            sink.line(&last, &first, &first);
        }
        if let Some((t, mut e)) = self.pending.take() {
            e[2] = t[2].base().edge;
            sink.triangle([&t[0], &t[1], &t[2]], &t[0], e);
        }
        self.count = 0;
        self.first = None;
        self.head = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vertex::VertexOut;
    use glam::Vec4;

    /// Records what assembly emits, each vertex by its x (the vertex's number).
    #[derive(Default, PartialEq, Debug)]
    struct Log(Vec<String>);

    impl PrimitiveSink<VertexOut> for Log {
        fn point(&mut self, v: &VertexOut) {
            self.0.push(format!("p {}", v.clip.x));
        }
        fn line(&mut self, a: &VertexOut, b: &VertexOut, pv: &VertexOut) {
            self.0
                .push(format!("l {} {} pv {}", a.clip.x, b.clip.x, pv.clip.x));
        }
        fn triangle(&mut self, v: [&VertexOut; 3], pv: &VertexOut, e: [bool; 3]) {
            self.0.push(format!(
                "t {} {} {} pv {} {e:?}",
                v[0].clip.x, v[1].clip.x, v[2].clip.x, pv.clip.x
            ));
        }
        fn reset_line_stipple(&mut self) {
            self.0.push("reset".into());
        }
    }

    fn vertices(n: usize) -> Vec<VertexOut> {
        (0..n)
            .map(|i| VertexOut {
                // Inside the view volume for i < 6, outside beyond (the quad split).
                clip: Vec4::new(i as f32, 0.0, 0.0, 6.0),
                edge: i % 5 != 1,
                ..VertexOut::ZERO
            })
            .collect()
    }

    const MODES: [PrimitiveType; 10] = [
        PrimitiveType::Points,
        PrimitiveType::Lines,
        PrimitiveType::LineStrip,
        PrimitiveType::LineLoop,
        PrimitiveType::Triangles,
        PrimitiveType::TriangleStrip,
        PrimitiveType::TriangleFan,
        PrimitiveType::Quads,
        PrimitiveType::QuadStrip,
        PrimitiveType::Polygon,
    ];

    /// Batches, split anywhere, emit exactly what the vertices fed one by one emit.
    #[test]
    fn batches_emit_what_single_vertices_emit() {
        let vs = vertices(23);
        for mode in MODES {
            let mut one = Log::default();
            let mut asm = Assembler::new(mode);
            for v in &vs {
                asm.vertex(*v, &mut one);
            }
            asm.finish(&mut one);
            assert!(!one.0.is_empty(), "{mode:?}");
            for split in [&[23][..], &[1, 22], &[3, 9, 11], &[4, 4, 15], &[2, 5, 7, 9]] {
                let mut batched = Log::default();
                let mut asm = Assembler::new(mode);
                let mut at = 0;
                for &n in split {
                    asm.vertices(&vs[at..at + n], &mut batched);
                    at += n;
                }
                asm.finish(&mut batched);
                assert_eq!(batched, one, "{mode:?} split {split:?}");
            }
        }
    }

    /// A second primitive after glEnd starts afresh (the assembler is reused).
    #[test]
    fn finish_resets_for_the_next_primitive() {
        let vs = vertices(7);
        for mode in MODES {
            let mut a = Log::default();
            let mut asm = Assembler::new(mode);
            asm.vertices(&vs, &mut a);
            asm.finish(&mut a);
            let mut b = Log::default();
            asm.vertices(&vs, &mut b);
            asm.finish(&mut b);
            assert_eq!(a, b, "{mode:?}");
        }
    }
}

//! Clipping in clip coordinates (GL 1.5 section 2.12), with every attribute interpolated
//! at the new vertices.
//!
//! Triangles are clipped against the near and far planes always, and against the x and y
//! planes only where they reach beyond a guard band around the viewport (the rasterizer
//! scissors the rest), which keeps window coordinates inside the rasterizer's fixed-point
//! range without creating vertices for ordinary off-screen overlap. A new vertex is always
//! interpolated from the inside vertex of an edge towards the outside one, so two triangles
//! sharing a clipped edge get the same new vertex (no cracks).

use glam::Vec4;

use crate::state::transform::MAX_CLIP_PLANES;

/// How far beyond the viewport, in pixels, geometry may reach before x/y clipping.
pub const GUARD_BAND_PIXELS: f32 = 8192.0;

/// What primitives are clipped against: the view volume (x and y beyond the guard band)
/// and the enabled user clip planes, in clip coordinates (GL 1.5 section 2.12).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClipVolume {
    /// The guard band as multiples of w in x and y.
    pub gb: (f32, f32),
    /// The enabled user planes as (a, b, c, d): inside where a x + b y + c z + d w >= 0.
    pub user: [Vec4; MAX_CLIP_PLANES],
    /// How many of `user` are in use.
    pub user_count: usize,
}

impl ClipVolume {
    /// The view volume with guard band `gb` and no user planes.
    pub fn new(gb: (f32, f32)) -> ClipVolume {
        ClipVolume {
            gb,
            user: [Vec4::ZERO; MAX_CLIP_PLANES],
            user_count: 0,
        }
    }

    fn user_planes(&self) -> &[Vec4] {
        &self.user[..self.user_count]
    }

    /// Whether `p` is on the inside of every user plane.
    #[inline(always)]
    pub fn inside_user_planes(&self, p: Vec4) -> bool {
        self.user_count == 0 || self.user_planes().iter().all(|pl| pl.dot(p) >= 0.0)
    }
}

/// A vertex in clip coordinates with the attributes to interpolate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClipVertex {
    /// Clip coordinates.
    pub pos: Vec4,
    /// Color (already chosen for the face).
    pub color: Vec4,
    /// Fog coordinate.
    pub fog: f32,
    /// Texture coordinates and secondary color (zero when not textured).
    pub var: crate::raster::RasterVarying,
}

impl ClipVertex {
    fn lerp(&self, other: &ClipVertex, t: f32) -> ClipVertex {
        ClipVertex {
            pos: self.pos.lerp(other.pos, t),
            color: self.color.lerp(other.color, t),
            fog: self.fog + (other.fog - self.fog) * t,
            var: self.var.lerp(&other.var, t),
        }
    }
}

/// Reusable buffers, so clipping allocates nothing per triangle.
#[derive(Default, Debug)]
pub struct Scratch {
    a: Vec<ClipVertex>,
    b: Vec<ClipVertex>,
    /// Window-coordinate vertices of the last clipped polygon (used by the pipeline).
    pub window: Vec<crate::raster::RasterVertex>,
    /// Their varyings.
    pub varyings: Vec<crate::raster::RasterVarying>,
    /// The line stipple restarted since the last segment (feedback's
    /// `GL_LINE_RESET_TOKEN`).
    pub line_reset: bool,
    /// The line stipple counter the next segment starts from: state of the pipeline after
    /// assembly kept here, as this lives as long as the context (GL 1.5 section 3.4.2).
    pub line_stipple: u32,
}

/// Smallest w kept, so the perspective division is finite.
const W_EPSILON: f32 = 1e-30;

/// Fixed planes, then user planes.
const MAX_PLANES: usize = 7 + MAX_CLIP_PLANES;

/// The clip planes as (a, b, c, d) with inside meaning a x + b y + c z + d w >= 0, and how
/// many there are: the view volume's seven, then the user planes.
fn planes(vol: &ClipVolume) -> ([Vec4; MAX_PLANES], usize) {
    let gb = vol.gb;
    let mut p = [Vec4::ZERO; MAX_PLANES];
    p[..7].copy_from_slice(&[
        Vec4::new(0.0, 0.0, 1.0, 1.0),   // near: z >= -w
        Vec4::new(0.0, 0.0, -1.0, 1.0),  // far: z <= w
        Vec4::new(0.0, 0.0, 0.0, 1.0),   // w > 0
        Vec4::new(1.0, 0.0, 0.0, gb.0),  // left guard band
        Vec4::new(-1.0, 0.0, 0.0, gb.0), // right
        Vec4::new(0.0, 1.0, 0.0, gb.1),  // bottom
        Vec4::new(0.0, -1.0, 0.0, gb.1), // top
    ]);
    let user = vol.user_planes();
    p[7..7 + user.len()].copy_from_slice(user);
    (p, 7 + user.len())
}

fn distance(plane: Vec4, p: Vec4, index: usize) -> f32 {
    let d = plane.dot(p);
    if index == 2 { d - W_EPSILON } else { d }
}

fn outcode(p: Vec4, planes: &[Vec4]) -> u32 {
    let mut code = 0;
    for (i, pl) in planes.iter().enumerate() {
        // NaN coordinates count as outside every plane, so such primitives are dropped.
        if !(distance(*pl, p, i) >= 0.0) {
            code |= 1 << i;
        }
    }
    code
}

/// Whether a vertex needs no clipping: inside the near, far and w > 0 planes, within the
/// guard band (multiples of w) in x and y, and inside every user plane.
#[inline(always)]
pub fn inside_guard_band(p: Vec4, vol: &ClipVolume) -> bool {
    let gb = vol.gb;
    p.w > W_EPSILON
        && p.z.abs() <= p.w
        && p.x.abs() <= gb.0 * p.w
        && p.y.abs() <= gb.1 * p.w
        && vol.inside_user_planes(p)
}

/// Whether a point is inside the view volume (points are clipped whole).
pub fn point_inside(p: Vec4) -> bool {
    p.x >= -p.w && p.x <= p.w && p.y >= -p.w && p.y <= p.w && p.z >= -p.w && p.z <= p.w && p.w > 0.0
}

/// Whether a point is drawn: inside the view volume and every user plane.
pub fn point_kept(p: Vec4, vol: &ClipVolume) -> bool {
    point_inside(p) && vol.inside_user_planes(p)
}

/// Clips a triangle; returns the clipped convex polygon (empty when nothing is left).
pub fn clip_triangle<'s>(
    tri: [ClipVertex; 3],
    vol: &ClipVolume,
    s: &'s mut Scratch,
) -> &'s [ClipVertex] {
    // (The pipeline sends triangles here only when some vertex is outside the guard band;
    // an inside triangle still comes back whole through the outcodes.)
    s.a.clear();
    let (planes, n) = planes(vol);
    let planes = &planes[..n];
    let codes = [
        outcode(tri[0].pos, planes),
        outcode(tri[1].pos, planes),
        outcode(tri[2].pos, planes),
    ];
    s.a.clear();
    if codes[0] & codes[1] & codes[2] != 0 {
        return &s.a;
    }
    s.a.extend_from_slice(&tri);
    let all = codes[0] | codes[1] | codes[2];
    if all == 0 {
        return &s.a;
    }
    for (i, pl) in planes.iter().enumerate() {
        if all & (1 << i) == 0 {
            continue;
        }
        s.b.clear();
        let n = s.a.len();
        for j in 0..n {
            let (p, q) = (s.a[j], s.a[(j + 1) % n]);
            let (dp, dq) = (distance(*pl, p.pos, i), distance(*pl, q.pos, i));
            let (p_in, q_in) = (dp >= 0.0, dq >= 0.0);
            if p_in {
                s.b.push(p);
            }
            if p_in != q_in {
                // Interpolate from the inside vertex towards the outside one.
                let v = if p_in {
                    p.lerp(&q, dp / (dp - dq))
                } else {
                    q.lerp(&p, dq / (dq - dp))
                };
                s.b.push(v);
            }
        }
        std::mem::swap(&mut s.a, &mut s.b);
        if s.a.len() < 3 {
            s.a.clear();
            return &s.a;
        }
    }
    &s.a
}

/// Clips a line segment; None when nothing is left.
pub fn clip_line(
    a: ClipVertex,
    b: ClipVertex,
    vol: &ClipVolume,
) -> Option<(ClipVertex, ClipVertex)> {
    let (planes, n) = planes(vol);
    let planes = &planes[..n];
    let (ca, cb) = (outcode(a.pos, planes), outcode(b.pos, planes));
    if ca & cb != 0 {
        return None;
    }
    if ca | cb == 0 {
        return Some((a, b));
    }
    let (mut t0, mut t1) = (0.0f32, 1.0f32);
    for (i, pl) in planes.iter().enumerate() {
        let (da, db) = (distance(*pl, a.pos, i), distance(*pl, b.pos, i));
        if da < 0.0 && db < 0.0 {
            return None;
        }
        if da < 0.0 {
            t0 = t0.max(da / (da - db));
        } else if db < 0.0 {
            t1 = t1.min(da / (da - db));
        }
    }
    if t0 > t1 {
        return None;
    }
    let na = if t0 > 0.0 { a.lerp(&b, t0) } else { a };
    let nb = if t1 < 1.0 { a.lerp(&b, t1) } else { b };
    Some((na, nb))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f32, y: f32, z: f32, w: f32, c: f32) -> ClipVertex {
        ClipVertex {
            pos: Vec4::new(x, y, z, w),
            color: Vec4::splat(c),
            fog: 0.0,
            var: Default::default(),
        }
    }

    #[test]
    fn inside_triangle_is_unchanged() {
        let mut s = Scratch::default();
        let tri = [
            v(0.0, 0.0, 0.0, 1.0, 0.0),
            v(0.5, 0.0, 0.0, 1.0, 0.5),
            v(0.0, 0.5, 0.0, 1.0, 1.0),
        ];
        assert_eq!(
            clip_triangle(tri, &ClipVolume::new((4.0, 4.0)), &mut s),
            &tri
        );
    }

    #[test]
    fn outside_triangle_is_dropped() {
        let mut s = Scratch::default();
        let tri = [
            v(0.0, 0.0, 2.0, 1.0, 0.0),
            v(0.5, 0.0, 3.0, 1.0, 0.5),
            v(0.0, 0.5, 2.5, 1.0, 1.0),
        ];
        assert!(clip_triangle(tri, &ClipVolume::new((4.0, 4.0)), &mut s).is_empty());
    }

    #[test]
    fn near_plane_crossing_interpolates_attributes() {
        let mut s = Scratch::default();
        // One vertex behind the near plane (z < -w): the edge is cut at z = -w.
        let tri = [
            v(0.0, 0.0, -3.0, 1.0, 0.0),
            v(0.5, 0.0, 0.0, 1.0, 1.0),
            v(0.0, 0.5, 0.0, 1.0, 1.0),
        ];
        let poly = clip_triangle(tri, &ClipVolume::new((4.0, 4.0)), &mut s).to_vec();
        assert_eq!(poly.len(), 4);
        for p in &poly {
            assert!(p.pos.z >= -p.pos.w - 1e-6, "{p:?}");
            // Color is linear in the clip-space parameter: z goes -3 -> 0 as color 0 -> 1.
            let expected = (p.pos.z + 3.0) / 3.0;
            assert!((p.color.x - expected).abs() < 1e-5, "{p:?}");
        }
    }

    #[test]
    fn shared_edge_gets_identical_new_vertices() {
        let mut s = Scratch::default();
        let a = v(-0.5, 0.0, -5.0, 1.0, 0.0);
        let b = v(0.5, 0.2, 0.5, 1.0, 1.0);
        let c = v(0.0, 0.9, 0.0, 1.0, 0.3);
        let d = v(0.0, -0.9, 0.0, 1.0, 0.7);
        let p1 = clip_triangle([a, b, c], &ClipVolume::new((4.0, 4.0)), &mut s).to_vec();
        let p2 = clip_triangle([b, a, d], &ClipVolume::new((4.0, 4.0)), &mut s).to_vec();
        let on_edge = |p: &Vec<ClipVertex>| -> Vec<ClipVertex> {
            p.iter()
                .filter(|q| (q.pos.z + q.pos.w).abs() < 1e-6)
                .copied()
                .collect()
        };
        let e1 = on_edge(&p1);
        let e2 = on_edge(&p2);
        assert!(e1.iter().any(|q| e2.contains(q)), "{e1:?} {e2:?}");
    }

    #[test]
    fn huge_triangle_is_cut_to_the_guard_band() {
        let mut s = Scratch::default();
        let tri = [
            v(-1e9, -1e9, 0.0, 1.0, 0.0),
            v(1e9, -1e9, 0.0, 1.0, 0.0),
            v(0.0, 1e9, 0.0, 1.0, 0.0),
        ];
        let poly = clip_triangle(tri, &ClipVolume::new((4.0, 4.0)), &mut s);
        assert!(poly.len() >= 3);
        for p in poly {
            assert!(
                p.pos.x.abs() <= 4.0 * p.pos.w + 1e-3 && p.pos.y.abs() <= 4.0 * p.pos.w + 1e-3,
                "{p:?}"
            );
        }
    }

    #[test]
    fn lines_are_clipped_to_the_volume() {
        let (a, b) = clip_line(
            v(0.0, 0.0, -2.0, 1.0, 0.0),
            v(0.0, 0.0, 0.0, 1.0, 1.0),
            &ClipVolume::new((4.0, 4.0)),
        )
        .unwrap();
        assert!((a.pos.z + 1.0).abs() < 1e-6 && (a.color.x - 0.5).abs() < 1e-6);
        assert_eq!(b.pos.z, 0.0);
        assert!(
            clip_line(
                v(0.0, 0.0, 2.0, 1.0, 0.0),
                v(0.0, 0.0, 3.0, 1.0, 1.0),
                &ClipVolume::new((4.0, 4.0))
            )
            .is_none()
        );
    }

    #[test]
    fn user_planes_cut_triangles_lines_and_points() {
        // x <= 0.25 (inside where -x + 0.25 w >= 0).
        let mut vol = ClipVolume::new((4.0, 4.0));
        vol.user[0] = Vec4::new(-1.0, 0.0, 0.0, 0.25);
        vol.user_count = 1;
        let mut s = Scratch::default();
        let tri = [
            v(-0.5, -0.5, 0.0, 1.0, 0.0),
            v(0.5, -0.5, 0.0, 1.0, 1.0),
            v(-0.5, 0.5, 0.0, 1.0, 0.0),
        ];
        assert!(!inside_guard_band(tri[1].pos, &vol));
        let poly = clip_triangle(tri, &vol, &mut s).to_vec();
        assert_eq!(poly.len(), 4);
        for p in &poly {
            assert!(p.pos.x <= 0.25 + 1e-6, "{p:?}");
        }
        // The new vertex on the bottom edge is at x = 0.25, color 0.75 of the way.
        assert!(poly.iter().any(|p| (p.pos.x - 0.25).abs() < 1e-6
            && (p.pos.y + 0.5).abs() < 1e-6
            && (p.color.x - 0.75).abs() < 1e-6));
        let (a, b) = clip_line(tri[0], tri[1], &vol).unwrap();
        assert_eq!(a.pos, tri[0].pos);
        assert!((b.pos.x - 0.25).abs() < 1e-6);
        assert!(point_kept(tri[0].pos, &vol));
        assert!(!point_kept(tri[1].pos, &vol));
        assert!(point_kept(tri[1].pos, &ClipVolume::new((4.0, 4.0))));
    }
}

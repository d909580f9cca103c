//! Texture sampling (GL 1.5 sections 3.8.7-3.8.9): wrap modes, level of detail, filters.
//!
//! The contract: [`lambda`] (or [`lambda_cube`]) gives the unbiased level of detail of a
//! fragment from the derivatives of its texture coordinates; [`sample`] gives the filtered
//! texture value at the fragment's (s, t, r) (already divided by q; the direction vector for
//! cube maps) as RGBA in [0, 1], the base format's missing components filled in as stored
//! (table 3.15: LUMINANCE is (L, L, L, 1), ALPHA (0, 0, 0, A) ...), depth textures compared
//! and expanded by the depth texture mode. [`choose`] picks, once per primitive, a function
//! equal to [`sample`] for the texture (a fast one where there is one); [`Fast2d`] is that
//! fast path as a value to keep for a primitive, one fragment ([`Fast2d::sample`]) or four
//! ([`Fast2d::sample4`]) at a time.
//!
//! `tex` must be complete (the validate step's job): every face has its levels, each level
//! as many texels as its size says.
//!
//! Rounding follows Mesa's swrast (`s_texfilter.c`) where the spec leaves room: the texel
//! index of NEAREST is `floor(s * size)` and LINEAR's `u = s * size - 1/2` (for REPEAT
//! without first taking the fraction of s), the clamps as Mesa writes them, the nearest
//! mipmap level as `ceil(lambda + 1/2) - 1`. Filtering is done in texel units (0..255
//! for color images) with `a + w * (b - a)` lerps, s first, then t, then r, and divided by
//! 255 once at the end; so every fast path that does the same operations equals it to
//! the bit.
//!
//! NaN coordinates are taken as 0 and the others clamped to +-2^30 (where floats have no
//! fraction left); a NaN level of detail is taken as 0 (magnification).

use super::{BaseFormat, BoundTexture, Dim, Filter, Image, Sampler, Texels, Wrap};
use crate::state::fragment::CompareFunc;

/// `GL_MAX_TEXTURE_LOD_BIAS`: what Mesa's llvmpipe reports (16).
pub const MAX_TEXTURE_LOD_BIAS: f32 = 16.0;

/// floor(x) in floats without a libm call (x86-64's baseline has no `roundss`); exact for
/// every finite x (from 2^23 on, floats are integers).
#[inline(always)]
fn floorf(x: f32) -> f32 {
    if x.abs() < 8_388_608.0 {
        let t = (x as i32) as f32;
        if t > x { t - 1.0 } else { t }
    } else {
        x
    }
}

/// Coordinates and texel positions are kept within +-2^30 (where floats have no fraction
/// left, and the texel position times any texture size stays finite).
const COORD_LIMIT: f32 = 1_073_741_824.0;

/// An integral float as an integer, clamped to +-2^30 first (so a SIMD conversion, which
/// does not saturate, gives the same).
#[inline(always)]
fn to_int(f: f32) -> i32 {
    f.clamp(-COORD_LIMIT, COORD_LIMIT) as i32
}

/// floor(x) as an integer, clamped to +-2^30.
#[inline(always)]
fn ifloor(x: f32) -> i32 {
    to_int(floorf(x))
}

/// A coordinate as the wrap modes see it: NaN is taken as 0, the rest clamped to +-2^30.
#[inline(always)]
fn finite(x: f32) -> f32 {
    #[allow(clippy::eq_op)]
    let x = if x == x { x } else { 0.0 };
    x.clamp(-COORD_LIMIT, COORD_LIMIT)
}

/// `a + w * (b - a)`: the interpolation every filter uses (Mesa's LERP).
#[inline(always)]
fn lerp4(w: f32, a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
    [
        a[0] + w * (b[0] - a[0]),
        a[1] + w * (b[1] - a[1]),
        a[2] + w * (b[2] - a[2]),
        a[3] + w * (b[3] - a[3]),
    ]
}

/// The texel index along one axis of `size` texels for NEAREST (section 3.8.7 and 3.8.8,
/// as Mesa's `nearest_texel_location`): in [0, size) except for CLAMP_TO_BORDER, which
/// gives -1 or `size` (the border) outside.
#[inline(always)]
pub fn nearest_index(wrap: Wrap, s: f32, size: i32) -> i32 {
    let sz = size as f32;
    match wrap {
        Wrap::Repeat => wrap_repeat(ifloor(s * sz), size),
        Wrap::Clamp => {
            if s <= 0.0 {
                0
            } else if s >= 1.0 {
                size - 1
            } else {
                ifloor(s * sz)
            }
        }
        Wrap::ClampToEdge => {
            let min = 1.0 / (2.0 * sz);
            let max = 1.0 - min;
            if s < min {
                0
            } else if s > max {
                size - 1
            } else {
                ifloor(s * sz)
            }
        }
        Wrap::ClampToBorder => {
            let min = -1.0 / (2.0 * sz);
            let max = 1.0 - min;
            if s <= min {
                -1
            } else if s >= max {
                size
            } else {
                ifloor(s * sz)
            }
        }
        Wrap::MirroredRepeat => {
            let min = 1.0 / (2.0 * sz);
            let max = 1.0 - min;
            let u = mirror(s);
            if u < min {
                0
            } else if u > max {
                size - 1
            } else {
                ifloor(u * sz)
            }
        }
    }
}

/// i mod size (in [0, size)), by a mask for powers of two.
#[inline(always)]
fn wrap_repeat(i: i32, size: i32) -> i32 {
    if size & (size - 1) == 0 {
        i & (size - 1)
    } else {
        i.rem_euclid(size)
    }
}

/// mirror(s) of MIRRORED_REPEAT: the fraction of s, reversed when floor(s) is odd.
#[inline(always)]
fn mirror(s: f32) -> f32 {
    let flr = floorf(s);
    if (flr as i64) & 1 != 0 {
        1.0 - (s - flr)
    } else {
        s - flr
    }
}

/// The two texel indices along one axis of `size` texels for LINEAR and the weight of the
/// second (section 3.8.8, as Mesa's `linear_texel_locations`): i0 = floor(u), i1 = i0 + 1,
/// alpha = frac(u), u = s' * size - 1/2 for the wrapped s'. REPEAT wraps both indices,
/// CLAMP_TO_EDGE and MIRRORED_REPEAT keep them in [0, size), CLAMP gives -1 or `size`
/// (the border) at the edges, CLAMP_TO_BORDER also.
#[inline(always)]
pub fn linear_indices(wrap: Wrap, s: f32, size: i32) -> (i32, i32, f32) {
    let sz = size as f32;
    match wrap {
        Wrap::Repeat => {
            let u = s * sz - 0.5;
            let f = floorf(u);
            let i0 = wrap_repeat(to_int(f), size);
            let i1 = if i0 + 1 == size { 0 } else { i0 + 1 };
            (i0, i1, u - f)
        }
        Wrap::Clamp | Wrap::ClampToEdge => {
            let u = if s <= 0.0 {
                0.0
            } else if s >= 1.0 {
                sz
            } else {
                s * sz
            } - 0.5;
            let f = floorf(u);
            let i0 = to_int(f);
            if wrap == Wrap::Clamp {
                (i0, i0 + 1, u - f)
            } else {
                (i0.max(0), (i0 + 1).min(size - 1), u - f)
            }
        }
        Wrap::ClampToBorder => {
            let min = -1.0 / (2.0 * sz);
            let max = 1.0 - min;
            let u = if s <= min {
                min * sz
            } else if s >= max {
                max * sz
            } else {
                s * sz
            } - 0.5;
            let f = floorf(u);
            let i0 = to_int(f);
            (i0, i0 + 1, u - f)
        }
        Wrap::MirroredRepeat => {
            let u = mirror(s) * sz - 0.5;
            let f = floorf(u);
            let i0 = to_int(f);
            (i0.max(0), (i0 + 1).min(size - 1), u - f)
        }
    }
}

/// The border color as a texel of `base` (Mesa's `get_border_color`: the missing
/// components as the format fills them; L and I take the red component).
pub fn border_texel(border: [f32; 4], base: BaseFormat) -> [f32; 4] {
    let [r, g, b, a] = border;
    match base {
        BaseFormat::Alpha => [0.0, 0.0, 0.0, a],
        BaseFormat::Luminance => [r, r, r, 1.0],
        BaseFormat::LuminanceAlpha => [r, r, r, a],
        BaseFormat::Intensity => [r, r, r, r],
        BaseFormat::Rgb => [r, g, b, 1.0],
        BaseFormat::Rgba => [r, g, b, a],
        BaseFormat::Depth => [r, r, r, r],
    }
}

/// One level being sampled: the image, how many of its axes are used, and its
/// out-of-image value, in texel units (0..255 for color; depth, or the comparison's 0 or
/// 1, for depth images).
struct Level<'a> {
    img: &'a Image,
    axes: u8,
    border: [f32; 4],
    compare: Option<(CompareFunc, f32)>,
}

impl<'a> Level<'a> {
    fn new(img: &'a Image, axes: u8, s: &Sampler, r: f32) -> Level<'a> {
        let compare = match img.texels {
            Texels::Depth(_) => s.compare.map(|f| (f, r.clamp(0.0, 1.0))),
            Texels::Color(_) => None,
        };
        let border = match img.texels {
            Texels::Color(_) => border_texel(s.border_color, img.base).map(|c| c * 255.0),
            Texels::Depth(_) => {
                let d = s.border_color[0];
                [compared(compare, d); 4]
            }
        };
        Level {
            img,
            axes,
            border,
            compare,
        }
    }

    /// The texel at (i, j, k) counted from the first texel inside the border (so -1 is
    /// the border), or the border color outside the image.
    #[inline]
    fn fetch(&self, i: i32, j: i32, k: i32) -> [f32; 4] {
        let img = self.img;
        let b = img.border as i32;
        let i = i + b;
        let j = if self.axes >= 2 { j + b } else { j };
        let k = if self.axes >= 3 { k + b } else { k };
        if i < 0
            || j < 0
            || k < 0
            || i >= img.width as i32
            || j >= img.height as i32
            || k >= img.depth as i32
        {
            return self.border;
        }
        let idx =
            ((k as usize * img.height as usize) + j as usize) * img.width as usize + i as usize;
        match &img.texels {
            Texels::Color(t) => t[idx].map(|c| c as f32),
            Texels::Depth(d) => [compared(self.compare, d[idx]); 4],
        }
    }
}

/// A depth value, or its comparison's result (1 or 0) with the texture's r.
#[inline]
fn compared(compare: Option<(CompareFunc, f32)>, d: f32) -> f32 {
    match compare {
        Some((f, r)) => {
            if f.test_f32(r, d) {
                1.0
            } else {
                0.0
            }
        }
        None => d,
    }
}

/// The value within one level with one filter, in texel units.
fn sample_level(lv: &Level, wrap: [Wrap; 3], c: [f32; 3], filter: Filter) -> [f32; 4] {
    let img = lv.img;
    let size = [
        img.inner_width() as i32,
        img.inner_height() as i32,
        img.inner_depth() as i32,
    ];
    match filter {
        Filter::Nearest => {
            let i = nearest_index(wrap[0], c[0], size[0]);
            let j = if lv.axes >= 2 {
                nearest_index(wrap[1], c[1], size[1])
            } else {
                0
            };
            let k = if lv.axes >= 3 {
                nearest_index(wrap[2], c[2], size[2])
            } else {
                0
            };
            lv.fetch(i, j, k)
        }
        Filter::Linear => {
            let (i0, i1, a) = linear_indices(wrap[0], c[0], size[0]);
            if lv.axes == 1 {
                return lerp4(a, lv.fetch(i0, 0, 0), lv.fetch(i1, 0, 0));
            }
            let (j0, j1, b) = linear_indices(wrap[1], c[1], size[1]);
            let plane = |k: i32| {
                lerp4(
                    b,
                    lerp4(a, lv.fetch(i0, j0, k), lv.fetch(i1, j0, k)),
                    lerp4(a, lv.fetch(i0, j1, k), lv.fetch(i1, j1, k)),
                )
            };
            if lv.axes == 2 {
                return plane(0);
            }
            let (k0, k1, g) = linear_indices(wrap[2], c[2], size[2]);
            lerp4(g, plane(k0), plane(k1))
        }
    }
}

/// The level of detail lambda_base = log2(rho) (section 3.8.8, equations 3.18-3.20) from
/// the derivatives of (s, t, r) with respect to window x and y, each scaled by the base
/// level's size without borders (w_s, h_s, d_s); 1D textures use only s, 2D ones s and t.
/// No bias, no clamps (see [`sample`]); -inf when the derivatives are 0.
///
/// Cube maps: as Mesa's swrast does, the derivatives of s and t (the direction's first two
/// components) scaled by the face's size; an approximation: [`lambda_cube`] is exact.
pub fn lambda(tex: &BoundTexture, d_dx: [f32; 3], d_dy: [f32; 3]) -> f32 {
    let img = tex.base();
    let (w, h, d) = (
        img.inner_width() as f32,
        img.inner_height() as f32,
        img.inner_depth() as f32,
    );
    let scale = match tex.dim {
        Dim::D1 => [w, 0.0, 0.0],
        Dim::D2 | Dim::Cube => [w, h, 0.0],
        Dim::D3 => [w, h, d],
    };
    rho_log2(scale, d_dx, d_dy)
}

fn rho_log2(scale: [f32; 3], d_dx: [f32; 3], d_dy: [f32; 3]) -> f32 {
    let len = |v: [f32; 3]| {
        let (x, y, z) = (v[0] * scale[0], v[1] * scale[1], v[2] * scale[2]);
        (x * x + y * y + z * z).sqrt()
    };
    len(d_dx).max(len(d_dy)).log2()
}

/// The level of detail of a cube map, exactly: the derivatives of the face's (s, t)
/// (table 3.17's s = (sc / |ma| + 1) / 2, differentiated through the face the direction
/// `dir` selects) from those of the direction, scaled by the face's size.
pub fn lambda_cube(tex: &BoundTexture, dir: [f32; 3], d_dx: [f32; 3], d_dy: [f32; 3]) -> f32 {
    let Some(axes) = cube_axes(dir) else {
        return 0.0;
    };
    let img = tex.base();
    let ma = dir[axes.ma].abs();
    let sm = dir[axes.ma].signum();
    let sc = axes.sc_sign * dir[axes.sc];
    let tc = axes.tc_sign * dir[axes.tc];
    let face = |d: [f32; 3]| {
        let dma = sm * d[axes.ma];
        let ds = 0.5 * (axes.sc_sign * d[axes.sc] * ma - sc * dma) / (ma * ma);
        let dt = 0.5 * (axes.tc_sign * d[axes.tc] * ma - tc * dma) / (ma * ma);
        [ds, dt, 0.0]
    };
    let scale = [img.inner_width() as f32, img.inner_height() as f32, 0.0];
    rho_log2(scale, face(d_dx), face(d_dy))
}

/// Which components of a direction give a cube face's sc, tc and ma (table 3.17).
struct CubeAxes {
    face: usize,
    sc: usize,
    sc_sign: f32,
    tc: usize,
    tc_sign: f32,
    ma: usize,
}

/// Table 3.17, with Mesa's choice on ties (x before y before z; +X, +Y for a zero major
/// component, -Z for rz = 0). `None` for the zero vector.
fn cube_axes(r: [f32; 3]) -> Option<CubeAxes> {
    let [rx, ry, rz] = r;
    let (ax, ay, az) = (rx.abs(), ry.abs(), rz.abs());
    let a = |face, sc, sc_sign, tc, tc_sign, ma| CubeAxes {
        face,
        sc,
        sc_sign,
        tc,
        tc_sign,
        ma,
    };
    let axes = if ax >= ay && ax >= az {
        if ax == 0.0 {
            return None;
        }
        if rx >= 0.0 {
            a(0, 2, -1.0, 1, -1.0, 0)
        } else {
            a(1, 2, 1.0, 1, -1.0, 0)
        }
    } else if ay >= ax && ay >= az {
        if ry >= 0.0 {
            a(2, 0, 1.0, 2, 1.0, 1)
        } else {
            a(3, 0, 1.0, 2, -1.0, 1)
        }
    } else if rz > 0.0 {
        a(4, 0, 1.0, 1, -1.0, 2)
    } else {
        a(5, 0, -1.0, 1, -1.0, 2)
    };
    Some(axes)
}

/// The cube face a direction selects (0..6: +X, -X, +Y, -Y, +Z, -Z) and the face's (s, t)
/// = ((sc / |ma| + 1) / 2, (tc / |ma| + 1) / 2) (table 3.17). The zero vector (or a NaN
/// one) gives +X at its center.
pub fn cube_face(r: [f32; 3]) -> (usize, f32, f32) {
    match cube_axes(r) {
        Some(a) => {
            let ima = 1.0 / r[a.ma].abs();
            let sc = a.sc_sign * r[a.sc];
            let tc = a.tc_sign * r[a.tc];
            (a.face, (sc * ima + 1.0) * 0.5, (tc * ima + 1.0) * 0.5)
        }
        None => (0, 0.5, 0.5),
    }
}

/// The spec's c (section 3.8.9): the level of detail above which the min filter applies.
#[inline]
pub fn mag_min_threshold(s: &Sampler) -> f32 {
    if s.mag == Filter::Linear && s.min.filter == Filter::Nearest && s.min.mip.is_some() {
        0.5
    } else {
        0.0
    }
}

/// The level of detail as [`sample`] uses it: lambda plus the bias (clamped to
/// +-[`MAX_TEXTURE_LOD_BIAS`]), clamped to [min_lod, max_lod]; NaN gives 0.
#[inline]
pub fn final_lambda(s: &Sampler, lambda: f32) -> f32 {
    let l = lambda
        + s.lod_bias
            .clamp(-MAX_TEXTURE_LOD_BIAS, MAX_TEXTURE_LOD_BIAS);
    let l = if l > s.max_lod { s.max_lod } else { l };
    let l = if l < s.min_lod { s.min_lod } else { l };
    if l.is_nan() { 0.0 } else { l }
}

/// The level (counted from the base level) MIPMAP_NEAREST selects among `levels` levels
/// (section 3.8.8: the base for lambda <= 1/2, else ceil(lambda + 1/2) - 1, at most the
/// last).
#[inline]
pub fn nearest_level(lambda: f32, levels: usize) -> usize {
    let last = levels - 1;
    if lambda <= 0.5 {
        0
    } else {
        let d = (lambda + 0.5).ceil() - 1.0;
        if d >= last as f32 { last } else { d as usize }
    }
}

/// The two levels MIPMAP_LINEAR blends and the weight of the second (section 3.8.8:
/// floor(lambda) and the next, frac(lambda); the last level alone, weight 0, from
/// lambda >= last on).
#[inline]
pub fn linear_levels(lambda: f32, levels: usize) -> (usize, usize, f32) {
    let last = levels - 1;
    if lambda >= last as f32 {
        (last, last, 0.0)
    } else {
        let f = floorf(lambda.max(0.0));
        (f as usize, f as usize + 1, lambda.max(0.0) - f)
    }
}

/// The filtered value of `tex` at (s, t, r) (divided by q; the direction for cube maps)
/// with the unbiased level of detail `lambda` ([`lambda`]), as RGBA in [0, 1]: the bias,
/// the lod clamps, magnification or minification (section 3.8.9's c), mipmap level
/// selection and blending, the wrap modes, borders and the border color. Depth textures:
/// with a comparison, each texel compared with r clamped to [0, 1] (1 or 0) before
/// filtering, as Mesa does; then (d, d, d, 1), (d, d, d, d) or (0, 0, 0, d) as the depth
/// texture mode (Luminance, Intensity, Alpha) says.
pub fn sample(tex: &BoundTexture, coord: [f32; 3], lambda: f32) -> [f32; 4] {
    sample_with::<true>(tex, coord, lambda)
}

/// [`sample`] without the fast path for levels (what the fast paths are tested against).
#[cfg(test)]
fn sample_reference(tex: &BoundTexture, coord: [f32; 3], lambda: f32) -> [f32; 4] {
    sample_with::<false>(tex, coord, lambda)
}

/// [`sample`]; `FAST`: levels [`Fast2d::level`] accepts are sampled by it (equal to the
/// bit to the general level sampler, tested so).
#[inline]
fn sample_with<const FAST: bool>(tex: &BoundTexture, coord: [f32; 3], lambda: f32) -> [f32; 4] {
    let sp = &tex.sampler;
    let coord = coord.map(finite);
    let (face, c, axes) = match tex.dim {
        Dim::D1 => (0, coord, 1),
        Dim::D2 => (0, coord, 2),
        Dim::D3 => (0, coord, 3),
        Dim::Cube => {
            let (f, s, t) = cube_face(coord);
            (f, [s, t, coord[2]], 2)
        }
    };
    let levels = &tex.faces[face];
    let l = final_lambda(sp, lambda);
    // One level's value: color in [0, 1], depth (or the comparison's result).
    let at = |level: usize, filter: Filter| {
        let img = &levels[level];
        if FAST
            && axes == 2
            && let Some(f) = Fast2d::level(img, sp.wrap, filter)
        {
            return f.sample(c[0], c[1]);
        }
        let lv = Level::new(img, axes, sp, coord[2]);
        let v = sample_level(&lv, sp.wrap, c, filter);
        match img.texels {
            Texels::Color(_) => v.map(|x| x / 255.0),
            Texels::Depth(_) => v,
        }
    };
    let v = if l <= mag_min_threshold(sp) {
        at(0, sp.mag)
    } else {
        match sp.min.mip {
            None => at(0, sp.min.filter),
            Some(Filter::Nearest) => at(nearest_level(l, levels.len()), sp.min.filter),
            Some(Filter::Linear) => {
                let (d1, d2, f) = linear_levels(l, levels.len());
                let t1 = at(d1, sp.min.filter);
                if d1 == d2 {
                    t1
                } else {
                    lerp4(f, t1, at(d2, sp.min.filter))
                }
            }
        }
    };
    match levels[0].texels {
        Texels::Color(_) => v,
        Texels::Depth(_) => expand_depth(v[0], sp.depth_mode),
    }
}

/// A depth texture's value as the depth texture mode expands it.
#[inline]
pub fn expand_depth(d: f32, mode: BaseFormat) -> [f32; 4] {
    match mode {
        BaseFormat::Intensity => [d, d, d, d],
        BaseFormat::Alpha => [0.0, 0.0, 0.0, d],
        _ => [d, d, d, 1.0],
    }
}

/// A sampling function chosen once per primitive ([`choose`]): the arguments and result
/// of [`sample`].
pub type SampleFn = fn(&BoundTexture, [f32; 3], f32) -> [f32; 4];

/// The function to sample `tex` with: a [`Fast2d`] one where the texture allows it, else
/// [`sample`]; equal to [`sample`] to the bit either way.
pub fn choose(tex: &BoundTexture) -> SampleFn {
    match Fast2d::new(tex) {
        Some(f) => FAST_FNS[f.code()],
        None => sample,
    }
}

/// [`Fast2d`]'s eight variants as [`SampleFn`]s, by [`Fast2d::code`].
const FAST_FNS: [SampleFn; 8] = [
    fast_fn::<false, false, false>,
    fast_fn::<false, false, true>,
    fast_fn::<false, true, false>,
    fast_fn::<false, true, true>,
    fast_fn::<true, false, false>,
    fast_fn::<true, false, true>,
    fast_fn::<true, true, false>,
    fast_fn::<true, true, true>,
];

fn fast_fn<const LINEAR: bool, const REPEAT_S: bool, const REPEAT_T: bool>(
    tex: &BoundTexture,
    c: [f32; 3],
    _lambda: f32,
) -> [f32; 4] {
    match Fast2d::new(tex) {
        Some(f) => f.at::<LINEAR, REPEAT_S, REPEAT_T>(c[0], c[1]),
        None => sample(tex, c, _lambda),
    }
}

/// The fast path for the common texture: 2D, color, no border, no mipmapping and the same
/// filter (NEAREST or LINEAR) for minification and magnification (so the level of detail
/// does not matter), REPEAT or CLAMP_TO_EDGE in s and t. It samples the `[u8; 4]` texels
/// directly, with power-of-two wrapping by masks, and computes what [`sample`] computes,
/// operation for operation (equal to the bit).
///
/// Build it once per primitive (or span) with [`Fast2d::new`], then call
/// [`Fast2d::sample`] (one predictable branch on the variant) or, in code specialized per
/// variant, [`Fast2d::at`].
#[derive(Clone, Copy, Debug)]
pub struct Fast2d<'a> {
    image: &'a Image,
    texels: &'a [[u8; 4]],
    w: i32,
    h: i32,
    wf: f32,
    hf: f32,
    /// w - 1 for a power-of-two width, else -1 (wrap with rem_euclid).
    wmask: i32,
    hmask: i32,
    linear: bool,
    repeat_s: bool,
    repeat_t: bool,
}

impl<'a> Fast2d<'a> {
    /// The fast path for `tex`, if it has one.
    pub fn new(tex: &'a BoundTexture) -> Option<Fast2d<'a>> {
        let sp = &tex.sampler;
        if tex.dim != Dim::D2 || sp.min.mip.is_some() || sp.min.filter != sp.mag {
            return None;
        }
        Fast2d::level(tex.faces.first()?.first()?, sp.wrap, sp.mag)
    }

    /// The fast path for one 2D level (of a 2D texture or a cube map's face) sampled with
    /// `filter` and these wraps (s and t), if it has one: a color image without border,
    /// REPEAT or CLAMP_TO_EDGE.
    #[inline]
    pub fn level(img: &'a Image, wrap: [Wrap; 3], filter: Filter) -> Option<Fast2d<'a>> {
        let repeat = |w: Wrap| match w {
            Wrap::Repeat => Some(true),
            Wrap::ClampToEdge => Some(false),
            _ => None,
        };
        let (repeat_s, repeat_t) = (repeat(wrap[0])?, repeat(wrap[1])?);
        let Texels::Color(texels) = &img.texels else {
            return None;
        };
        if img.border != 0 || img.depth != 1 {
            return None;
        }
        let (w, h) = (img.width as i32, img.height as i32);
        if w < 1 || h < 1 || texels.len() != (w as usize) * (h as usize) {
            return None;
        }
        let mask = |n: i32| if n & (n - 1) == 0 { n - 1 } else { -1 };
        Some(Fast2d {
            image: img,
            texels,
            w,
            h,
            wf: w as f32,
            hf: h as f32,
            wmask: mask(w),
            hmask: mask(h),
            linear: filter == Filter::Linear,
            repeat_s,
            repeat_t,
        })
    }

    /// The variant: LINEAR * 4 + REPEAT_S * 2 + REPEAT_T (the index of [`choose`]'s
    /// functions).
    pub fn code(&self) -> usize {
        self.linear as usize * 4 + self.repeat_s as usize * 2 + self.repeat_t as usize
    }

    /// The texture value at (s, t), as [`sample`] gives it.
    #[inline(always)]
    pub fn sample(&self, s: f32, t: f32) -> [f32; 4] {
        match self.code() {
            0 => self.at::<false, false, false>(s, t),
            1 => self.at::<false, false, true>(s, t),
            2 => self.at::<false, true, false>(s, t),
            3 => self.at::<false, true, true>(s, t),
            4 => self.at::<true, false, false>(s, t),
            5 => self.at::<true, false, true>(s, t),
            6 => self.at::<true, true, false>(s, t),
            _ => self.at::<true, true, true>(s, t),
        }
    }

    #[inline(always)]
    fn nearest<const REPEAT: bool>(s: f32, size: i32, sizef: f32, mask: i32) -> i32 {
        if REPEAT {
            let i = ifloor(s * sizef);
            if mask >= 0 {
                i & mask
            } else {
                i.rem_euclid(size)
            }
        } else {
            nearest_index(Wrap::ClampToEdge, s, size)
        }
    }

    #[inline(always)]
    fn linear<const REPEAT: bool>(s: f32, size: i32, sizef: f32, mask: i32) -> (i32, i32, f32) {
        if REPEAT {
            let u = s * sizef - 0.5;
            let f = floorf(u);
            if mask >= 0 {
                let i0 = to_int(f) & mask;
                (i0, (i0 + 1) & mask, u - f)
            } else {
                let i0 = to_int(f).rem_euclid(size);
                (i0, if i0 + 1 == size { 0 } else { i0 + 1 }, u - f)
            }
        } else {
            linear_indices(Wrap::ClampToEdge, s, size)
        }
    }

    #[inline(always)]
    fn texel(&self, i: i32, j: i32) -> [f32; 4] {
        self.texels[(j * self.w + i) as usize].map(|c| c as f32)
    }

    /// The texture value at (s, t) for one variant (which must be this texture's: see
    /// [`Fast2d::code`]).
    #[inline(always)]
    pub fn at<const LINEAR: bool, const REPEAT_S: bool, const REPEAT_T: bool>(
        &self,
        s: f32,
        t: f32,
    ) -> [f32; 4] {
        let (s, t) = (finite(s), finite(t));
        if LINEAR {
            let (i0, i1, a) = Self::linear::<REPEAT_S>(s, self.w, self.wf, self.wmask);
            let (j0, j1, b) = Self::linear::<REPEAT_T>(t, self.h, self.hf, self.hmask);
            let row0 = (j0 * self.w) as usize;
            let row1 = (j1 * self.w) as usize;
            let (i0, i1) = (i0 as usize, i1 as usize);
            bilinear(
                [
                    self.texels[row0 + i0],
                    self.texels[row0 + i1],
                    self.texels[row1 + i0],
                    self.texels[row1 + i1],
                ],
                a,
                b,
            )
        } else {
            let i = Self::nearest::<REPEAT_S>(s, self.w, self.wf, self.wmask);
            let j = Self::nearest::<REPEAT_T>(t, self.h, self.hf, self.hmask);
            self.texel(i, j).map(|x| x / 255.0)
        }
    }
}

impl Fast2d<'_> {
    /// Four fragments at once: the texture values at (s[k], t[k]), each as [`sample`]
    /// gives it (equal to the bit). LINEAR with power-of-two REPEAT or CLAMP_TO_EDGE
    /// computes the four fragments' texel positions and weights in SIMD.
    #[inline(always)]
    pub fn sample4(&self, s: [f32; 4], t: [f32; 4]) -> [[f32; 4]; 4] {
        match self.code() {
            0 => self.at4::<false, false, false>(s, t),
            1 => self.at4::<false, false, true>(s, t),
            2 => self.at4::<false, true, false>(s, t),
            3 => self.at4::<false, true, true>(s, t),
            4 => self.at4::<true, false, false>(s, t),
            5 => self.at4::<true, false, true>(s, t),
            6 => self.at4::<true, true, false>(s, t),
            _ => self.at4::<true, true, true>(s, t),
        }
    }

    /// [`Fast2d::sample4`] for one variant (which must be this texture's).
    #[inline(always)]
    pub fn at4<const LINEAR: bool, const REPEAT_S: bool, const REPEAT_T: bool>(
        &self,
        s: [f32; 4],
        t: [f32; 4],
    ) -> [[f32; 4]; 4] {
        #[cfg(target_arch = "x86_64")]
        if LINEAR && (!REPEAT_S || self.wmask >= 0) && (!REPEAT_T || self.hmask >= 0) {
            use safe_arch::m128;
            let (i0, i1, a) =
                simd::linear_axis::<REPEAT_S>(m128::from_array(s), self.w, self.wf, self.wmask);
            let (j0, j1, b) =
                simd::linear_axis::<REPEAT_T>(m128::from_array(t), self.h, self.hf, self.hmask);
            return [0, 1, 2, 3].map(|k| {
                let row0 = (j0[k] * self.w) as usize;
                let row1 = (j1[k] * self.w) as usize;
                let (i0, i1) = (i0[k] as usize, i1[k] as usize);
                bilinear(
                    [
                        self.texels[row0 + i0],
                        self.texels[row0 + i1],
                        self.texels[row1 + i0],
                        self.texels[row1 + i1],
                    ],
                    a[k],
                    b[k],
                )
            });
        }
        [0, 1, 2, 3].map(|k| self.at::<LINEAR, REPEAT_S, REPEAT_T>(s[k], t[k]))
    }
}

/// Bilinear filtering in fixed point, four fragments at once (as llvmpipe filters 8-bit
/// textures): the texel positions as [`Fast2d::at4`] finds them, 16-bit weights, lerps in
/// 16-bit lanes with the texels as 8.8 fixed point.
#[cfg(target_arch = "x86_64")]
impl<'a> Fast2d<'a> {
    /// Whether [`Fast2d::linear4_fixed`] takes this texture: LINEAR, and REPEAT only with
    /// a power-of-two size.
    pub fn has_linear4_fixed(&self) -> bool {
        self.linear
            && (!self.repeat_s || self.wmask >= 0)
            && (!self.repeat_t || self.hmask >= 0)
            && self.w < 1 << 15
            && self.h < 1 << 15
    }

    /// The LINEAR texture values at (s[k], t[k]) (variant `REPEAT_S`, `REPEAT_T`: the
    /// texture's, which [`Fast2d::has_linear4_fixed`] must take) in 8.8 fixed point: 256 *
    /// the value in 0..=255 per channel, as u16 lanes r, g, b, a of fragments 0 and 1 in
    /// the first vector, 2 and 3 in the second. The weights are off by at most 2^-15 (the
    /// fraction's rounding to 1/65536 and the scale of 65535) and each of the three lerps
    /// truncates by at most 2 / 256: each value is within 1/16 of a step of 1/255 of 255 *
    /// [`Fast2d::at4`]'s.
    #[inline(always)]
    pub fn linear4_fixed<const REPEAT_S: bool, const REPEAT_T: bool>(
        &self,
        s: [f32; 4],
        t: [f32; 4],
    ) -> [safe_arch::m128i; 2] {
        use safe_arch::*;
        // Texel positions and weights W in 0..=65535: in 16.16 fixed point where the
        // coordinates allow, else from the float positions, W = round(65535 * fraction).
        let (s, t) = (m128::from_array(s), m128::from_array(t));
        let axis = |x: m128, size: i32, sizef: f32, mask: i32, repeat: bool| {
            let fixed = if repeat {
                simd::linear_axis_fixed::<true>(x, size, sizef, mask)
            } else {
                simd::linear_axis_fixed::<false>(x, size, sizef, mask)
            };
            fixed.unwrap_or_else(|| {
                let (i0, i1, f) = if repeat {
                    simd::linear_axis::<true>(x, size, sizef, mask)
                } else {
                    simd::linear_axis::<false>(x, size, sizef, mask)
                };
                let w = convert_to_i32_m128i_from_m128(mul_m128(
                    m128::from_array(f),
                    set_splat_m128(65535.0),
                ));
                (m128i::from(i0), m128i::from(i1), w)
            })
        };
        let (i0, i1, a) = axis(s, self.w, self.wf, self.wmask, REPEAT_S);
        let (j0, j1, b) = axis(t, self.h, self.hf, self.hmask, REPEAT_T);
        // Row starts j * w, in 16-bit multiplies (sizes are below 2^15), then the texels'
        // indices.
        let w = set_splat_i32_m128i(self.w);
        let (r0, r1) = (
            mul_i16_horizontal_add_m128i(j0, w),
            mul_i16_horizontal_add_m128i(j1, w),
        );
        let gather = |r: m128i, i: m128i| -> m128i {
            let idx: [i32; 4] = add_i32_m128i(r, i).into();
            let px = |k: usize| i32::from_le_bytes(self.texels[idx[k] as usize]);
            m128i::from([px(0), px(1), px(2), px(3)])
        };
        // Where no fragment's second texel wraps or clamps (i1 = i0 + 1 for all four), a
        // row's two texels are neighbours: one 8-byte load per fragment and row, split
        // into the first and second texels by two shuffles.
        let adjacent = move_mask_i8_m128i(cmp_eq_mask_i32_m128i(
            i1,
            add_i32_m128i(i0, set_splat_i32_m128i(1)),
        )) == 0xffff;
        let pairs = |r: m128i| -> (m128i, m128i) {
            let idx: [i32; 4] = add_i32_m128i(r, i0).into();
            let pair = |k: usize| {
                let i = idx[k] as usize;
                let p = &self.texels[i..i + 2];
                (u32::from_le_bytes(p[0]) as u64 | (u32::from_le_bytes(p[1]) as u64) << 32) as i64
            };
            split_pairs([pair(0), pair(1), pair(2), pair(3)])
        };
        let ((t00, t10), (t01, t11)) = if adjacent {
            (pairs(r0), pairs(r1))
        } else {
            (
                (gather(r0, i0), gather(r0, i1)),
                (gather(r1, i0), gather(r1, i1)),
            )
        };
        lerp_fixed([t00, t10, t01, t11], a, b)
    }

    /// The fixed-point LINEAR filter of [`Fast2d::linear4_fixed`] on the image's
    /// [`Image::wrapped_texels`], where it has them (and [`Fast2d::has_linear4_fixed`]).
    pub fn wrapped4(&self) -> Option<Wrapped4<'a>> {
        if !self.has_linear4_fixed() {
            return None;
        }
        let texels = self.image.wrapped_texels()?;
        Some(Wrapped4 {
            texels,
            stride: (self.w + 1) as u16,
            wmask: self.wmask,
            hmask: self.hmask,
            umax: ((self.w - 1) * 65536) as f32,
            vmax: ((self.h - 1) * 65536) as f32,
            scale_s: self.wf * 65536.0,
            scale_t: self.hf * 65536.0,
        })
    }
}

/// Four pairs of neighbouring texels (the first in the low half) as the four first and
/// the four second texels.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn split_pairs(p: [i64; 4]) -> (safe_arch::m128i, safe_arch::m128i) {
    use safe_arch::*;
    let a = cast_to_m128_from_m128i(set_i64_m128i(p[1], p[0]));
    let b = cast_to_m128_from_m128i(set_i64_m128i(p[3], p[2]));
    (
        cast_to_m128i_from_m128(shuffle_abi_f32_all_m128::<0b10_00_10_00>(a, b)),
        cast_to_m128i_from_m128(shuffle_abi_f32_all_m128::<0b11_01_11_01>(a, b)),
    )
}

/// The bilinear filter of four fragments' texels t00, t10, t01, t11 (RGBA8, one fragment
/// per 32-bit lane) with weights W in 0..=65535 (the second texel's; in the low 16 bits
/// of each 32-bit lane) `a` in s and `b` in t, in 8.8 fixed point as
/// [`Fast2d::linear4_fixed`] gives it.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn lerp_fixed(
    t: [safe_arch::m128i; 4],
    a: safe_arch::m128i,
    b: safe_arch::m128i,
) -> [safe_arch::m128i; 2] {
    use safe_arch::*;
    // Per fragment, its weight W in all four channels' lanes, and 65535 - W.
    let weights = |x: m128i| -> [[m128i; 2]; 2] {
        let dup = |v: m128i| bitor_m128i(v, shl_imm_u32_m128i::<16>(v));
        let lo = dup(unpack_low_i32_m128i(x, x));
        let hi = dup(unpack_high_i32_m128i(x, x));
        let ones = set_splat_i16_m128i(-1);
        [[bitxor_m128i(lo, ones), lo], [bitxor_m128i(hi, ones), hi]]
    };
    let (wa, wb) = (weights(a), weights(b));
    let zero = m128i::default();
    // Texels as 8.8 (the byte in the high half of each 16-bit lane).
    let halves = |v: m128i| [unpack_low_i8_m128i(zero, v), unpack_high_i8_m128i(zero, v)];
    // x * (65535 - W) / 65536 + y * W / 65536, each product truncated: at most
    // 65535/65536 * max(x, y), so no lane overflows.
    let lerp = |x: m128i, y: m128i, w: [m128i; 2]| {
        add_i16_m128i(
            mul_u16_keep_high_m128i(x, w[0]),
            mul_u16_keep_high_m128i(y, w[1]),
        )
    };
    let [t00, t10, t01, t11] = t.map(halves);
    let half = |h: usize| {
        let top = lerp(t00[h], t10[h], wa[h]);
        let bottom = lerp(t01[h], t11[h], wa[h]);
        lerp(top, bottom, wb[h])
    };
    [half(0), half(1)]
}

/// [`Fast2d::linear4_fixed`] on an image's [`Image::wrapped_texels`]: the second texel
/// of a bilinear filter is always the next one in s and in t (REPEAT's wraps and
/// CLAMP_TO_EDGE's clamps done on the first texel's position), so each fragment's four
/// texels are two 8-byte loads, and positions come in as 16.16 fixed point in floats.
#[cfg(target_arch = "x86_64")]
#[derive(Clone, Copy, Debug)]
pub struct Wrapped4<'a> {
    texels: &'a [u32],
    /// Texels per row: the width + 1 (below 2^15).
    stride: u16,
    wmask: i32,
    hmask: i32,
    /// The last texel's position in s and t (16.16), where CLAMP_TO_EDGE clamps.
    umax: f32,
    vmax: f32,
    /// The width times 65536: the position of s is `s * scale_s - 32768`.
    pub scale_s: f32,
    /// The height times 65536 (for t).
    pub scale_t: f32,
}

#[cfg(target_arch = "x86_64")]
impl Wrapped4<'_> {
    /// The LINEAR texture values (as [`Fast2d::linear4_fixed`] gives them) at the
    /// positions `u` = s * w * 65536 - 32768 and `v` (the same in t) of four fragments,
    /// floats: REPEAT (`REPEAT_S`, `REPEAT_T`, the texture's) takes any position below
    /// 2^31 in magnitude (others, and NaN, give some texel of the image), CLAMP_TO_EDGE
    /// any at all. The weights are the positions' fractions rounded to 1/65536, as
    /// `linear4_fixed`'s.
    #[inline(always)]
    pub fn filter<const REPEAT_S: bool, const REPEAT_T: bool>(
        &self,
        u: safe_arch::m128,
        v: safe_arch::m128,
    ) -> [safe_arch::m128i; 2] {
        use safe_arch::*;
        // The first texel (wrapped or clamped) and the weight of the second.
        let axis = |x: m128, max: f32, mask: i32, repeat: bool| -> (m128i, m128i) {
            let x = if repeat {
                x
            } else {
                // NaN gives 0 (maxps returns its second operand).
                min_m128(max_m128(x, m128::default()), set_splat_m128(max))
            };
            let f = convert_to_i32_m128i_from_m128(x);
            let i = shr_imm_i32_m128i::<16>(f);
            let i = if repeat {
                bitand_m128i(i, set_splat_i32_m128i(mask))
            } else {
                i
            };
            (i, bitand_m128i(f, set_splat_i32_m128i(0xffff)))
        };
        let (i, a) = axis(u, self.umax, self.wmask, REPEAT_S);
        let (j, b) = axis(v, self.vmax, self.hmask, REPEAT_T);
        let stride = self.stride as usize;
        let idx: [i32; 4] = add_i32_m128i(
            mul_i16_horizontal_add_m128i(j, set_splat_i32_m128i(stride as i32)),
            i,
        )
        .into();
        // Texel (i, j) and its neighbours (i + 1, j), (i, j + 1), (i + 1, j + 1).
        let quad = |k: usize| -> (i64, i64) {
            // (Indices are below 2^30: as u32, the slice's end cannot overflow, and its
            // length stride + 2 bounds the four reads.)
            let i = idx[k] as u32 as usize;
            let q = &self.texels[i..i + stride + 2];
            let pair = |x: u32, y: u32| (x as u64 | (y as u64) << 32) as i64;
            (pair(q[0], q[1]), pair(q[stride], q[stride + 1]))
        };
        let (q0, q1, q2, q3) = (quad(0), quad(1), quad(2), quad(3));
        let (t00, t10) = split_pairs([q0.0, q1.0, q2.0, q3.0]);
        let (t01, t11) = split_pairs([q0.1, q1.1, q2.1, q3.1]);
        lerp_fixed([t00, t10, t01, t11], a, b)
    }
}

/// x - floor(x) for four floats (0 for magnitudes from 2^23 on, NaN for NaN and
/// infinities): a REPEAT coordinate brought near 0, for [`Wrapped4::filter`].
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub fn fract4(x: safe_arch::m128) -> safe_arch::m128 {
    x - simd::floorf(x)
}

/// The fast path's texel positions for four fragments: the scalar functions' operations,
/// lane by lane (so equal to them).
#[cfg(target_arch = "x86_64")]
mod simd {
    use super::COORD_LIMIT;
    use safe_arch::*;

    /// [`super::finite`]
    #[inline(always)]
    fn finite(x: m128) -> m128 {
        let x = bitand_m128(x, cmp_eq_mask_m128(x, x));
        min_m128(
            max_m128(x, set_splat_m128(-COORD_LIMIT)),
            set_splat_m128(COORD_LIMIT),
        )
    }

    /// [`super::floorf`]
    #[inline(always)]
    pub(super) fn floorf(x: m128) -> m128 {
        let t = convert_to_m128_from_i32_m128i(truncate_m128_to_m128i(x));
        let t = t - bitand_m128(cmp_gt_mask_m128(t, x), set_splat_m128(1.0));
        let abs = bitand_m128(x, cast_to_m128_from_m128i(set_splat_i32_m128i(0x7fff_ffff)));
        let small = cmp_lt_mask_m128(abs, set_splat_m128(8_388_608.0));
        bitor_m128(bitand_m128(small, t), bitandnot_m128(small, x))
    }

    /// [`super::to_int`]
    #[inline(always)]
    fn to_int(f: m128) -> m128i {
        truncate_m128_to_m128i(min_m128(
            max_m128(f, set_splat_m128(-COORD_LIMIT)),
            set_splat_m128(COORD_LIMIT),
        ))
    }

    /// [`super::Fast2d`]'s linear indices (REPEAT with a power-of-two size `mask + 1`, or
    /// [`super::linear_indices`]'s CLAMP_TO_EDGE) for four coordinates.
    #[inline(always)]
    pub(super) fn linear_axis<const REPEAT: bool>(
        s: m128,
        size: i32,
        sizef: f32,
        mask: i32,
    ) -> ([i32; 4], [i32; 4], [f32; 4]) {
        let s = finite(s);
        let sz = set_splat_m128(sizef);
        let half = set_splat_m128(0.5);
        let u = if REPEAT {
            s * sz - half
        } else {
            let m = s * sz;
            let ge1 = cmp_ge_mask_m128(s, set_splat_m128(1.0));
            let m = bitor_m128(bitand_m128(ge1, sz), bitandnot_m128(ge1, m));
            let le0 = cmp_le_mask_m128(s, m128::default());
            bitandnot_m128(le0, m) - half
        };
        let f = floorf(u);
        let a = (u - f).to_array();
        let i = to_int(f);
        let one = set_splat_i32_m128i(1);
        let (i0, i1) = if REPEAT {
            let m = set_splat_i32_m128i(mask);
            let i0 = bitand_m128i(i, m);
            (i0, bitand_m128i(add_i32_m128i(i0, one), m))
        } else {
            let zero = m128i::default();
            let i0 = bitandnot_m128i(cmp_lt_mask_i32_m128i(i, zero), i);
            let i1 = add_i32_m128i(i, one);
            let last = set_splat_i32_m128i(size - 1);
            let over = cmp_gt_mask_i32_m128i(i1, last);
            let i1 = bitor_m128i(bitand_m128i(over, last), bitandnot_m128i(over, i1));
            (i0, i1)
        };
        (<[i32; 4]>::from(i0), <[i32; 4]>::from(i1), a)
    }

    /// [`linear_axis`] in 16.16 fixed point for [`super::Fast2d::linear4_fixed`]: u (as
    /// `linear_axis` finds it) rounded to 1/65536, its integer part the first texel (before
    /// wrapping), its fraction the weight of the second, in 0..=65535. None when some |u|
    /// is 2^15 or more. Where the rounding carries u to the next integer the texels move on
    /// by one and the weight drops from about 65535 to 0: the same value of the lerp.
    #[inline(always)]
    pub(super) fn linear_axis_fixed<const REPEAT: bool>(
        s: m128,
        size: i32,
        sizef: f32,
        mask: i32,
    ) -> Option<(m128i, m128i, m128i)> {
        let s = finite(s);
        let sz = set_splat_m128(sizef);
        let half = set_splat_m128(0.5);
        let u = if REPEAT {
            s * sz - half
        } else {
            let m = s * sz;
            let ge1 = cmp_ge_mask_m128(s, set_splat_m128(1.0));
            let m = bitor_m128(bitand_m128(ge1, sz), bitandnot_m128(ge1, m));
            let le0 = cmp_le_mask_m128(s, m128::default());
            bitandnot_m128(le0, m) - half
        };
        let abs = bitand_m128(u, cast_to_m128_from_m128i(set_splat_i32_m128i(0x7fff_ffff)));
        if move_mask_m128(cmp_ge_mask_m128(abs, set_splat_m128(32767.0))) != 0 {
            return None;
        }
        let fixed = convert_to_i32_m128i_from_m128(u * set_splat_m128(65536.0));
        let i = shr_imm_i32_m128i::<16>(fixed);
        let frac = bitand_m128i(fixed, set_splat_i32_m128i(0xffff));
        let one = set_splat_i32_m128i(1);
        let (i0, i1) = if REPEAT {
            let m = set_splat_i32_m128i(mask);
            let i0 = bitand_m128i(i, m);
            (i0, bitand_m128i(add_i32_m128i(i0, one), m))
        } else {
            let zero = m128i::default();
            let i0 = bitandnot_m128i(cmp_lt_mask_i32_m128i(i, zero), i);
            let i1 = add_i32_m128i(i, one);
            let last = set_splat_i32_m128i(size - 1);
            let over = cmp_gt_mask_i32_m128i(i1, last);
            let i1 = bitor_m128i(bitand_m128i(over, last), bitandnot_m128i(over, i1));
            (i0, i1)
        };
        Some((i0, i1, frac))
    }
}

/// The bilinear filter of four texels t00, t10, t01, t11 (weights a in s, b in t), divided
/// by 255: [`sample_level`]'s lerps, four components at once.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn bilinear(t: [[u8; 4]; 4], a: f32, b: f32) -> [f32; 4] {
    use safe_arch::{
        add_m128, convert_to_m128_from_i32_m128i, div_m128, m128, m128i, mul_m128, set_i32_m128i_s,
        set_splat_m128, sub_m128, unpack_low_i8_m128i, unpack_low_i16_m128i,
    };
    let z = m128i::default();
    let f = |c: [u8; 4]| {
        let v = set_i32_m128i_s(i32::from_le_bytes(c));
        convert_to_m128_from_i32_m128i(unpack_low_i16_m128i(unpack_low_i8_m128i(v, z), z))
    };
    let lerp = |w: m128, x: m128, y: m128| add_m128(x, mul_m128(w, sub_m128(y, x)));
    let (wa, wb) = (set_splat_m128(a), set_splat_m128(b));
    let v = lerp(wb, lerp(wa, f(t[0]), f(t[1])), lerp(wa, f(t[2]), f(t[3])));
    div_m128(v, set_splat_m128(255.0)).to_array()
}

/// The bilinear filter of four texels (portable form).
#[cfg(not(target_arch = "x86_64"))]
#[inline(always)]
fn bilinear(t: [[u8; 4]; 4], a: f32, b: f32) -> [f32; 4] {
    let f = |c: [u8; 4]| c.map(|c| c as f32);
    lerp4(b, lerp4(a, f(t[0]), f(t[1])), lerp4(a, f(t[2]), f(t[3]))).map(|x| x / 255.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::MinFilter;
    use std::sync::Arc;

    const NEAREST: MinFilter = MinFilter {
        filter: Filter::Nearest,
        mip: None,
    };
    const LINEAR: MinFilter = MinFilter {
        filter: Filter::Linear,
        mip: None,
    };

    fn color_image(w: u32, h: u32, border: u32, base: BaseFormat, t: Vec<[u8; 4]>) -> Arc<Image> {
        assert_eq!(t.len(), (w * h) as usize);
        Arc::new(Image {
            width: w,
            height: h,
            depth: 1,
            border,
            internal_format: 0,
            base,
            texels: Texels::Color(t),
            cache: Default::default(),
        })
    }

    fn depth_image(w: u32, h: u32, d: Vec<f32>) -> Arc<Image> {
        Arc::new(Image {
            width: w,
            height: h,
            depth: 1,
            border: 0,
            internal_format: 0,
            base: BaseFormat::Depth,
            texels: Texels::Depth(d),
            cache: Default::default(),
        })
    }

    fn tex(
        dim: Dim,
        levels: Vec<Arc<Image>>,
        min: MinFilter,
        mag: Filter,
        wrap: Wrap,
    ) -> BoundTexture {
        BoundTexture {
            dim,
            faces: vec![levels],
            sampler: Sampler {
                min,
                mag,
                wrap: [wrap; 3],
                ..Sampler::default()
            },
        }
    }

    /// Red channel values (0..255) of a 1D RGBA image.
    fn red_1d(reds: &[u8]) -> Arc<Image> {
        let t = reds.iter().map(|&r| [r, 0, 0, 255]).collect::<Vec<_>>();
        color_image(reds.len() as u32, 1, 0, BaseFormat::Rgba, t)
    }

    fn close(a: [f32; 4], b: [f32; 4]) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-5)
    }

    #[track_caller]
    fn red_is(t: &BoundTexture, s: [f32; 3], expected_255: f32) {
        let v = sample(t, s, 0.0);
        assert!(
            (v[0] - expected_255 / 255.0).abs() < 1e-5,
            "at {s:?}: red {} expected {}",
            v[0] * 255.0,
            expected_255
        );
    }

    #[test]
    fn nearest_wrap_modes_on_3x1() {
        use Wrap::*;
        // Texels 10, 20, 30; the border color's red 1.0 (255). u = s * 3, i = floor(u).
        let rows: &[(Wrap, f32, f32)] = &[
            (Repeat, 0.5, 20.0),          // u 1.5 -> 1
            (Repeat, -0.1, 30.0),         // u -0.3 -> -1 mod 3 = 2
            (Repeat, 1.2, 10.0),          // u 3.6 -> 3 mod 3 = 0
            (Repeat, 2.9, 30.0),          // u 8.7 -> 8 mod 3 = 2
            (Clamp, -0.5, 10.0),          // s <= 0 -> 0
            (Clamp, 1.5, 30.0),           // s >= 1 -> 2
            (Clamp, 1.0, 30.0),           // s = 1 -> w - 1
            (ClampToEdge, -0.5, 10.0),    // clamped to 1/6 -> 0
            (ClampToEdge, 0.99, 30.0),    // u 2.97 -> 2
            (ClampToEdge, 7.0, 30.0),     // clamped to 5/6 -> 2
            (ClampToBorder, -0.2, 255.0), // below -1/6: i = -1, the border color
            (ClampToBorder, -0.1, 255.0), // u -0.3 -> -1
            (ClampToBorder, 0.0, 10.0),   // u 0 -> 0
            (ClampToBorder, 1.1, 255.0),  // u 3.3 -> 3 = w
            (ClampToBorder, 0.5, 20.0),
            (MirroredRepeat, 1.2, 30.0), // floor 1 odd: 1 - 0.2 = 0.8, u 2.4 -> 2
            (MirroredRepeat, -0.2, 10.0), // floor -1 odd: 1 - 0.8 = 0.2, u 0.6 -> 0
            (MirroredRepeat, 2.5, 20.0), // floor 2 even: 0.5, u 1.5 -> 1
            (MirroredRepeat, 1.0, 30.0), // floor 1 odd: 1 - 0 = 1 > 5/6 -> 2
        ];
        for &(wrap, s, expected) in rows {
            let mut t = tex(
                Dim::D1,
                vec![red_1d(&[10, 20, 30])],
                NEAREST,
                Filter::Nearest,
                wrap,
            );
            t.sampler.border_color = [1.0, 0.0, 0.0, 1.0];
            red_is(&t, [s, 0.0, 0.0], expected);
        }
    }

    #[test]
    fn linear_wrap_modes_on_3x1() {
        use Wrap::*;
        // Texels 0, 90, 180; border color red 255. u = s' * 3 - 0.5, i0 = floor(u),
        // alpha = frac(u), value = T[i0] + alpha * (T[i1] - T[i0]).
        let rows: &[(Wrap, f32, f32)] = &[
            (Repeat, 0.0, 90.0),       // u -0.5: i0 = -1 mod 3 = 2 (180), i1 = 0 (0), a .5
            (Repeat, 0.5, 90.0),       // u 1: i0 1, a 0
            (Repeat, 0.25, 22.5),      // u 0.25: 0 + .25 * 90
            (Repeat, 1.25, 22.5),      // u 3.25: i0 3 mod 3 = 0
            (Clamp, 0.0, 127.5),       // u -0.5: border 255 and 0, a .5
            (Clamp, -3.0, 127.5),      // s clamped to 0
            (Clamp, 1.0, 217.5),       // u 2.5: 180 and the border 255, a .5
            (ClampToEdge, 0.0, 0.0),   // i0 -1 -> 0, i1 0
            (ClampToEdge, 0.1, 0.0),   // u -0.2: both 0
            (ClampToEdge, 1.0, 180.0), // u 2.5: i0 2, i1 3 -> 2
            (ClampToEdge, 0.5, 90.0),
            (ClampToBorder, -1.0, 255.0), // s -> -1/6, u -1: i0 -1 (border), a 0
            (ClampToBorder, 0.0, 127.5),  // u -0.5: border and 0, a .5
            (ClampToBorder, 2.0, 255.0),  // s -> 7/6, u 3: i0 3 (border), a 0
            (MirroredRepeat, 1.25, 157.5), // mirror 0.75, u 1.75: 90 + .75 * 90
            (MirroredRepeat, -0.1, 0.0),  // mirror 0.1, u -0.2 -> edge 0
            (MirroredRepeat, 2.25, 22.5), // mirror 0.25 (floor 2 even)
        ];
        for &(wrap, s, expected) in rows {
            let mut t = tex(
                Dim::D1,
                vec![red_1d(&[0, 90, 180])],
                LINEAR,
                Filter::Linear,
                wrap,
            );
            t.sampler.border_color = [1.0, 0.0, 0.0, 1.0];
            red_is(&t, [s, 0.0, 0.0], expected);
        }
    }

    /// A 2x2 image with a one-texel border: inner red 10, 20 / 30, 40 (rows j = 0, 1),
    /// the border texels red 200 + their i + 10 j in the bordered image (i, j in 0..4).
    fn bordered_2x2() -> Arc<Image> {
        let mut t = vec![[0u8; 4]; 16];
        for j in 0..4 {
            for i in 0..4 {
                t[j * 4 + i] = [200 + i as u8 + 10 * j as u8, 0, 0, 255];
            }
        }
        t[4 + 1] = [10, 0, 0, 255];
        t[4 + 2] = [20, 0, 0, 255];
        t[8 + 1] = [30, 0, 0, 255];
        t[8 + 2] = [40, 0, 0, 255];
        color_image(4, 4, 1, BaseFormat::Rgba, t)
    }

    #[test]
    fn borders_are_texels_and_the_border_color_is_not_used() {
        use Wrap::*;
        let mk = |min, mag, wrap| {
            let mut t = tex(Dim::D2, vec![bordered_2x2()], min, mag, wrap);
            t.sampler.border_color = [0.5, 0.5, 0.5, 0.5];
            t
        };
        // CLAMP, LINEAR at (0, 0.25): u = -0.5 -> i0 -1 (bordered 0), i1 0 (bordered 1),
        // a .5; v = 0.25 * 2 - 0.5 = 0 -> j0 0 (bordered 1), b 0.
        // Border texel (0, 1) is 200 + 0 + 10 = 210; inner (0, 0) 10: 110.
        red_is(&mk(LINEAR, Filter::Linear, Clamp), [0.0, 0.25, 0.0], 110.0);
        // At (1, 1): u = 1.5 -> i0 1 (bordered 2: inner), i1 2 (bordered 3: border),
        // v likewise; texels (2,2) = 40, (3,2) = 223, (2,3) = 232, (3,3) = 233:
        // rows: 40 + .5 * 183 = 131.5, 232 + .5 * 1 = 232.5; then 131.5 + .5 * 101 = 182.
        red_is(&mk(LINEAR, Filter::Linear, Clamp), [1.0, 1.0, 0.0], 182.0);
        // CLAMP_TO_EDGE never reaches the border: (0, 0.25) gives inner (0, 0).
        red_is(
            &mk(LINEAR, Filter::Linear, ClampToEdge),
            [0.0, 0.25, 0.0],
            10.0,
        );
        // CLAMP_TO_BORDER, NEAREST, at (-0.5, 0.75): i -1 (bordered 0), j 1 (bordered 2):
        // the border texel 200 + 0 + 20 = 220.
        red_is(
            &mk(NEAREST, Filter::Nearest, ClampToBorder),
            [-0.5, 0.75, 0.0],
            220.0,
        );
        // REPEAT: (0, 0) LINEAR: i0 -1 mod 2 = 1, i1 0; j likewise: all four inner:
        // rows (j0 = 1): 40 + .5 * (30 - 40) = 35, (j1 = 0): 20 + .5 * (10 - 20) = 15;
        // 35 + .5 * (15 - 35) = 25.
        red_is(&mk(LINEAR, Filter::Linear, Repeat), [0.0, 0.0, 0.0], 25.0);
    }

    #[test]
    fn the_border_color_takes_the_image_format() {
        // CLAMP_TO_BORDER, NEAREST, outside a 1x1 image: the border color (.2, .4, .6, .8)
        // as each base format keeps it (L and I from red).
        let rows = [
            (BaseFormat::Alpha, [0.0, 0.0, 0.0, 0.8]),
            (BaseFormat::Luminance, [0.2, 0.2, 0.2, 1.0]),
            (BaseFormat::LuminanceAlpha, [0.2, 0.2, 0.2, 0.8]),
            (BaseFormat::Intensity, [0.2, 0.2, 0.2, 0.2]),
            (BaseFormat::Rgb, [0.2, 0.4, 0.6, 1.0]),
            (BaseFormat::Rgba, [0.2, 0.4, 0.6, 0.8]),
        ];
        for (base, expected) in rows {
            let img = color_image(1, 1, 0, base, vec![[9, 9, 9, 9]]);
            let mut t = tex(
                Dim::D2,
                vec![img],
                NEAREST,
                Filter::Nearest,
                Wrap::ClampToBorder,
            );
            t.sampler.border_color = [0.2, 0.4, 0.6, 0.8];
            let v = sample(&t, [-1.0, 0.5, 0.0], 0.0);
            assert!(close(v, expected), "{base:?}: {v:?}");
            // Inside: the texel.
            assert!(close(sample(&t, [0.5, 0.5, 0.0], 0.0), [9.0 / 255.0; 4]));
        }
        // With LINEAR and CLAMP on a 1x1 image at s = 0, t = .5: half the border color
        // (red .2 -> 51 of 255) and half the texel (100): 75.5.
        let img = color_image(1, 1, 0, BaseFormat::Rgba, vec![[100, 0, 0, 255]]);
        let mut t = tex(Dim::D2, vec![img], LINEAR, Filter::Linear, Wrap::Clamp);
        t.sampler.wrap[1] = Wrap::ClampToEdge;
        t.sampler.border_color = [0.2, 0.4, 0.6, 0.8];
        red_is(&t, [0.0, 0.5, 0.0], 75.5);
    }

    /// A 2D texture of 4 levels 8x8, 4x4, 2x2, 1x1 of reds 0, 40, 80, 120.
    fn mipmapped(min: MinFilter, mag: Filter) -> BoundTexture {
        let levels = (0..4)
            .map(|l| {
                let n = 8 >> l;
                color_image(
                    n,
                    n,
                    0,
                    BaseFormat::Rgba,
                    vec![[40 * l as u8, 0, 0, 255]; (n * n) as usize],
                )
            })
            .collect();
        tex(Dim::D2, levels, min, mag, Wrap::Repeat)
    }

    #[test]
    fn mipmap_level_selection() {
        use Filter::{Linear as L, Nearest as N};
        let mf = |filter, mip| MinFilter { filter, mip };
        let lambdas = [0.0, 0.4, 0.6, 1.0, 2.5, 3.2, 5.0];
        // Expected red per lambda. c = 0.5 for mag LINEAR with NEAREST_MIPMAP_*, else 0.
        // MIPMAP_NEAREST: level 0 for lambda <= .5, else ceil(lambda + .5) - 1
        //   (0.6 -> 1, 1 -> 1, 2.5 -> 2, 3.2 -> 3, 5 -> 3 the last).
        // MIPMAP_LINEAR: floor(lambda) and the next, weight frac(lambda), the last from 3 on:
        //   0.4 -> .4 * 40 = 16, 0.6 -> 24, 1 -> 40, 2.5 -> 80 + .5 * 40 = 100.
        let rows: &[(MinFilter, Filter, [f32; 7])] = &[
            (mf(N, None), L, [0.0; 7]),
            (mf(L, None), L, [0.0; 7]),
            (
                mf(N, Some(N)),
                L,
                [0.0, 0.0, 40.0, 40.0, 80.0, 120.0, 120.0],
            ),
            (
                mf(L, Some(N)),
                L,
                [0.0, 0.0, 40.0, 40.0, 80.0, 120.0, 120.0],
            ),
            (
                mf(N, Some(L)),
                L,
                [0.0, 0.0, 24.0, 40.0, 100.0, 120.0, 120.0],
            ), // 0.4 <= c
            (
                mf(L, Some(L)),
                L,
                [0.0, 16.0, 24.0, 40.0, 100.0, 120.0, 120.0],
            ),
            (
                mf(N, Some(L)),
                N,
                [0.0, 16.0, 24.0, 40.0, 100.0, 120.0, 120.0],
            ), // c = 0
        ];
        for (min, mag, expected) in rows {
            let t = mipmapped(*min, *mag);
            for (l, e) in lambdas.iter().zip(expected) {
                let v = sample(&t, [0.3, 0.6, 0.0], *l);
                assert!(
                    (v[0] * 255.0 - e).abs() < 1e-3,
                    "{min:?} {mag:?} lambda {l}: {} not {e}",
                    v[0] * 255.0
                );
            }
        }
        // The bias (lambda 0 + 1 -> level 1), clamped to 16 (-20 + 16 = -4: magnified),
        // and the lod clamps (2.5 -> max_lod 1.5: 40 + .5 * 40 = 60; 0 -> min_lod 1: 40).
        let mut t = mipmapped(mf(L, Some(N)), L);
        t.sampler.lod_bias = 1.0;
        assert!((sample(&t, [0.3, 0.6, 0.0], 0.0)[0] * 255.0 - 40.0).abs() < 1e-3);
        t.sampler.lod_bias = 100.0;
        assert!((sample(&t, [0.3, 0.6, 0.0], -20.0)[0]).abs() < 1e-6);
        assert!((sample(&t, [0.3, 0.6, 0.0], -15.0)[0] * 255.0 - 40.0).abs() < 1e-3);
        let mut t = mipmapped(mf(L, Some(L)), L);
        t.sampler.max_lod = 1.5;
        assert!((sample(&t, [0.3, 0.6, 0.0], 2.5)[0] * 255.0 - 60.0).abs() < 1e-3);
        t.sampler.min_lod = 1.0;
        assert!((sample(&t, [0.3, 0.6, 0.0], 0.0)[0] * 255.0 - 40.0).abs() < 1e-3);
    }

    #[test]
    fn three_dimensional_filters() {
        // 2x2x2, red 10 * (4 k + 2 j + i) at (i, j, k).
        let img = Arc::new(Image {
            width: 2,
            height: 2,
            depth: 2,
            border: 0,
            internal_format: 0,
            base: BaseFormat::Rgba,
            texels: Texels::Color((0..8).map(|n| [10 * n, 0, 0, 255]).collect()),
            cache: Default::default(),
        });
        let t = tex(
            Dim::D3,
            vec![img.clone()],
            LINEAR,
            Filter::Linear,
            Wrap::ClampToEdge,
        );
        // The center: every weight .5, the mean of 0..70: 35.
        red_is(&t, [0.5, 0.5, 0.5], 35.0);
        // u = v = w = 0: texel (0, 0, 0).
        red_is(&t, [0.25, 0.25, 0.25], 0.0);
        // s: .5 between i 0 and 1; t: j 0; r: w = 1.0, k 1 (k1 clamped to 1):
        // (40 + 50) / 2 = 45.
        red_is(&t, [0.5, 0.25, 0.75], 45.0);
        // NEAREST with REPEAT in r: r = 1.6 -> floor(3.2) = 3 mod 2 = 1; (0.7, 0.2): i 1, j 0:
        // 10 * (4 + 0 + 1) = 50.
        let t = tex(Dim::D3, vec![img], NEAREST, Filter::Nearest, Wrap::Repeat);
        red_is(&t, [0.7, 0.2, 1.6], 50.0);
    }

    #[test]
    fn lambda_from_known_derivatives() {
        let img = |w, h, d| {
            Arc::new(Image {
                width: w,
                height: h,
                depth: d,
                border: 0,
                internal_format: 0,
                base: BaseFormat::Rgba,
                texels: Texels::Color(vec![[0; 4]; (w * h * d) as usize]),
                cache: Default::default(),
            })
        };
        let t2 = tex(
            Dim::D2,
            vec![img(64, 32, 1)],
            NEAREST,
            Filter::Nearest,
            Wrap::Repeat,
        );
        // u = 64 s, v = 32 t: one texel per pixel in x and y: rho 1, lambda 0.
        assert_eq!(
            lambda(&t2, [1.0 / 64.0, 0.0, 0.0], [0.0, 1.0 / 32.0, 0.0]),
            0.0
        );
        // du/dx 4, dv/dx 3: |(4, 3)| = 5 beats dv/dy 2: log2 5.
        let l = lambda(&t2, [4.0 / 64.0, 3.0 / 32.0, 0.0], [0.0, 2.0 / 32.0, 0.0]);
        assert!((l - 5f32.log2()).abs() < 1e-6);
        // The y derivatives win: (0, 8) -> 3. r is ignored in 2D.
        assert_eq!(
            lambda(&t2, [1.0 / 64.0, 0.0, 9.0], [0.0, 8.0 / 32.0, 9.0]),
            3.0
        );
        // 1D (16 wide): only s: 0.5 * 16 = 8 -> 3.
        let t1 = tex(
            Dim::D1,
            vec![img(16, 1, 1)],
            NEAREST,
            Filter::Nearest,
            Wrap::Repeat,
        );
        assert_eq!(lambda(&t1, [0.5, 100.0, 100.0], [0.0, 100.0, 0.0]), 3.0);
        // 3D (16 cubed): dw/dx = 0.25 * 16 = 4 -> 2.
        let t3 = tex(
            Dim::D3,
            vec![img(16, 16, 16)],
            NEAREST,
            Filter::Nearest,
            Wrap::Repeat,
        );
        assert_eq!(lambda(&t3, [0.0, 0.0, 0.25], [0.0; 3]), 2.0);
        // Magnification by 4: -2; no change: -inf (then clamped by min_lod in sample).
        assert_eq!(
            lambda(&t2, [1.0 / 256.0, 0.0, 0.0], [0.0, 1.0 / 128.0, 0.0]),
            -2.0
        );
        assert_eq!(lambda(&t2, [0.0; 3], [0.0; 3]), f32::NEG_INFINITY);
    }

    #[test]
    fn lambda_of_cube_maps() {
        let face = color_image(16, 16, 0, BaseFormat::Rgba, vec![[0; 4]; 256]);
        let t = BoundTexture {
            dim: Dim::Cube,
            faces: vec![vec![face]; 6],
            sampler: Sampler::default(),
        };
        // +X at (1, 0, 0): s = (-rz / rx + 1) / 2, t = (-ry / rx + 1) / 2.
        // drz/dx = 1/8: ds/dx = -1/16, times 16 = -1; dry/dy = 1/4: dt/dy = -1/8 -> -2.
        // rho = 2: lambda 1.
        assert_eq!(
            lambda_cube(&t, [1.0, 0.0, 0.0], [0.0, 0.0, 0.125], [0.0, 0.25, 0.0]),
            1.0
        );
        // Along the major axis at (2, 0, 1): sc = -1, s = (-1 / rx + 1) / 2,
        // ds/drx = 1 / (2 rx^2) = 1/8, times 16 = 2: lambda 1.
        let l = lambda_cube(&t, [2.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0; 3]);
        assert!((l - 1.0).abs() < 1e-6, "{l}");
        // -Z at (0, 0, -4): s = (-rx / 4 + 1) / 2: drx/dx = 2 -> ds = -1/4, times 16: 4 -> 2.
        assert_eq!(
            lambda_cube(&t, [0.0, 0.0, -4.0], [2.0, 0.0, 0.0], [0.0; 3]),
            2.0
        );
        // The approximation of lambda: s and t derivatives times the face size: 16 * 1/4 -> 2.
        assert_eq!(lambda(&t, [0.25, 0.0, 5.0], [0.0; 3]), 2.0);
    }

    #[test]
    fn cube_face_selection() {
        // Table 3.17: face, sc, tc, ma; s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2.
        let rows = [
            // +X: sc = -rz = .4, tc = -ry = -.2: (.7, .4)
            ([1.0, 0.2, -0.4], 0, 0.7, 0.4),
            // -X: sc = rz = -.4, tc = -ry = -.2: (.3, .4)
            ([-1.0, 0.2, -0.4], 1, 0.3, 0.4),
            // +Y: sc = rx = .2, tc = rz = -.4: (.6, .3)
            ([0.2, 1.0, -0.4], 2, 0.6, 0.3),
            // -Y: sc = rx = .2, tc = -rz = .4: (.6, .7)
            ([0.2, -1.0, -0.4], 3, 0.6, 0.7),
            // +Z: sc = rx = .2, tc = -ry = .4: (.6, .7)
            ([0.2, -0.4, 1.0], 4, 0.6, 0.7),
            // -Z: sc = -rx = -.2, tc = -ry = .4: (.4, .7)
            ([0.2, -0.4, -1.0], 5, 0.4, 0.7),
            // -Z with |ma| = 2: sc = -.4 / 2, tc = .8 / 2: (.4, .7)
            ([0.4, -0.8, -2.0], 5, 0.4, 0.7),
            // Ties: x before y before z.
            ([1.0, 1.0, 1.0], 0, 0.0, 0.0),
            ([0.5, -1.0, 1.0], 3, 0.75, 0.0),
        ];
        for (dir, face, s, t) in rows {
            let (f, fs, ft) = cube_face(dir);
            assert_eq!(f, face, "{dir:?}");
            assert!(
                (fs - s).abs() < 1e-6 && (ft - t).abs() < 1e-6,
                "{dir:?}: ({fs}, {ft})"
            );
        }
        // Sampling reads the selected face: each 1x1 face red 10 * (face + 1).
        let t = BoundTexture {
            dim: Dim::Cube,
            faces: (0..6)
                .map(|f| {
                    vec![color_image(
                        1,
                        1,
                        0,
                        BaseFormat::Rgb,
                        vec![[10 * (f + 1), 0, 0, 255]],
                    )]
                })
                .collect(),
            sampler: Sampler {
                min: NEAREST,
                mag: Filter::Nearest,
                ..Sampler::default()
            },
        };
        for (dir, face, _, _) in rows {
            red_is(&t, dir, 10.0 * (face as f32 + 1.0));
        }
    }

    #[test]
    fn depth_comparison_with_each_function() {
        use CompareFunc::*;
        // A 1x1 depth texture of 0.5; r = .25, .5, .75: 1 where "r <func> 0.5" holds.
        let rows = [
            (Never, [0.0, 0.0, 0.0]),
            (Less, [1.0, 0.0, 0.0]),
            (Equal, [0.0, 1.0, 0.0]),
            (LessEqual, [1.0, 1.0, 0.0]),
            (Greater, [0.0, 0.0, 1.0]),
            (NotEqual, [1.0, 0.0, 1.0]),
            (GreaterEqual, [0.0, 1.0, 1.0]),
            (Always, [1.0, 1.0, 1.0]),
        ];
        for (func, expected) in rows {
            let mut t = tex(
                Dim::D2,
                vec![depth_image(1, 1, vec![0.5])],
                NEAREST,
                Filter::Nearest,
                Wrap::Repeat,
            );
            t.sampler.compare = Some(func);
            for (r, e) in [0.25, 0.5, 0.75].into_iter().zip(expected) {
                assert_eq!(
                    sample(&t, [0.5, 0.5, r], 0.0),
                    [e, e, e, 1.0],
                    "{func:?} r {r}"
                );
            }
        }
        // r is clamped to [0, 1]: 1.5 > 1.0 would pass, 1.0 > 1.0 does not.
        let mut t = tex(
            Dim::D2,
            vec![depth_image(1, 1, vec![1.0])],
            NEAREST,
            Filter::Nearest,
            Wrap::Repeat,
        );
        t.sampler.compare = Some(Greater);
        assert_eq!(sample(&t, [0.5, 0.5, 1.5], 0.0)[0], 0.0);
        t.sampler.compare = Some(GreaterEqual);
        assert_eq!(sample(&t, [0.5, 0.5, 1.5], 0.0)[0], 1.0);
        // The depth texture modes: Luminance (d, d, d, 1), Intensity (d, d, d, d),
        // Alpha (0, 0, 0, d); without comparison, the depth itself.
        let mut t = tex(
            Dim::D2,
            vec![depth_image(1, 1, vec![0.25])],
            NEAREST,
            Filter::Nearest,
            Wrap::Repeat,
        );
        assert_eq!(sample(&t, [0.5, 0.5, 0.9], 0.0), [0.25, 0.25, 0.25, 1.0]);
        t.sampler.depth_mode = BaseFormat::Intensity;
        assert_eq!(sample(&t, [0.5, 0.5, 0.9], 0.0), [0.25; 4]);
        t.sampler.depth_mode = BaseFormat::Alpha;
        assert_eq!(sample(&t, [0.5, 0.5, 0.9], 0.0), [0.0, 0.0, 0.0, 0.25]);
        t.sampler.compare = Some(LessEqual);
        assert_eq!(sample(&t, [0.5, 0.5, 0.1], 0.0), [0.0, 0.0, 0.0, 1.0]);
        // LINEAR compares each texel, then weights the results: texels .2 and .8, r .5,
        // LEQUAL: 0 and 1; at s = .375 (u = .25): .25. Without comparison: .2 + .25 * .6.
        let mut t = tex(
            Dim::D2,
            vec![depth_image(2, 1, vec![0.2, 0.8])],
            LINEAR,
            Filter::Linear,
            Wrap::ClampToEdge,
        );
        t.sampler.compare = Some(LessEqual);
        assert!((sample(&t, [0.375, 0.5, 0.5], 0.0)[0] - 0.25).abs() < 1e-6);
        t.sampler.compare = None;
        assert!((sample(&t, [0.375, 0.5, 0.5], 0.0)[0] - 0.35).abs() < 1e-6);
    }

    #[test]
    fn non_finite_inputs_give_colors_in_range() {
        let t = mipmapped(
            MinFilter {
                filter: Filter::Linear,
                mip: Some(Filter::Linear),
            },
            Filter::Linear,
        );
        for c in [f32::NAN, f32::INFINITY, -f32::INFINITY, 1e30, -1e30] {
            for l in [f32::NAN, f32::INFINITY, -f32::INFINITY, 0.7] {
                let v = sample(&t, [c, 0.5, c], l);
                assert!(v.iter().all(|x| (0.0..=1.0).contains(x)), "{c} {l}: {v:?}");
            }
        }
    }

    /// A small deterministic generator (xorshift) for the random comparisons.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            self.0
        }
        fn f(&mut self, lo: f32, hi: f32) -> f32 {
            lo + (hi - lo) * ((self.next() >> 40) as f32 / (1u64 << 24) as f32)
        }
    }

    fn random_image(rng: &mut Rng, w: u32, h: u32) -> Arc<Image> {
        let t = (0..w * h)
            .map(|_| rng.next().to_le_bytes()[..4].try_into().unwrap())
            .collect();
        color_image(w, h, 0, BaseFormat::Rgba, t)
    }

    /// Coordinates that test the edges: texel boundaries and centers, 0, 1, outside,
    /// huge and non-finite values.
    fn edge_coords(n: u32) -> Vec<f32> {
        let mut v = vec![
            0.0,
            -0.0,
            1.0,
            -1.0,
            2.0,
            0.5,
            1e-7,
            -1e-7,
            0.9999999,
            1.0000001,
            1e9,
            -1e9,
            3e9,
            -3e9,
            1e30,
            -1e30,
            f32::NAN,
            f32::INFINITY,
            -f32::INFINITY,
            f32::MIN_POSITIVE,
        ];
        for k in -(2 * n as i32)..=(4 * n as i32) {
            v.push(k as f32 / (2 * n) as f32);
            v.push(k as f32 / n as f32);
        }
        v
    }

    #[test]
    fn fast_paths_equal_the_general_sampler_to_the_bit() {
        let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
        let mut variants = [false; 8];
        for (w, h) in [
            (1, 1),
            (2, 2),
            (8, 4),
            (5, 3),
            (3, 8),
            (256, 256),
            (7, 1),
            (1, 6),
        ] {
            let img = random_image(&mut rng, w, h);
            for filter in [Filter::Nearest, Filter::Linear] {
                for ws in [Wrap::Repeat, Wrap::ClampToEdge] {
                    for wt in [Wrap::Repeat, Wrap::ClampToEdge] {
                        let mut t = tex(
                            Dim::D2,
                            vec![img.clone()],
                            MinFilter { filter, mip: None },
                            filter,
                            ws,
                        );
                        t.sampler.wrap[1] = wt;
                        let fast = Fast2d::new(&t).expect("eligible");
                        variants[fast.code()] = true;
                        let f = choose(&t);
                        let check = |s: f32, tc: f32| {
                            let g = sample_reference(&t, [s, tc, 0.3], 0.7);
                            let a = fast.sample(s, tc);
                            let b = f(&t, [s, tc, 0.3], 0.7);
                            assert!(
                                g.map(f32::to_bits) == a.map(f32::to_bits)
                                    && a.map(f32::to_bits) == b.map(f32::to_bits),
                                "{w}x{h} {filter:?} {ws:?} {wt:?} at ({s}, {tc}): {g:?} {a:?} {b:?}"
                            );
                        };
                        let check4 = |s: [f32; 4], tc: [f32; 4]| {
                            let v = fast.sample4(s, tc);
                            for k in 0..4 {
                                check(s[k], tc[k]);
                                let g = sample_reference(&t, [s[k], tc[k], 0.0], 0.0);
                                assert!(
                                    g.map(f32::to_bits) == v[k].map(f32::to_bits),
                                    "sample4 {w}x{h} {filter:?} {ws:?} {wt:?} at ({}, {}): {g:?} {:?}",
                                    s[k],
                                    tc[k],
                                    v[k]
                                );
                            }
                        };
                        for _ in 0..1000 {
                            let mut r = || rng.f(-3.0, 3.0);
                            check4([r(), r(), r(), r()], [r(), r(), r(), r()]);
                        }
                        let es = edge_coords(w);
                        let et = edge_coords(h);
                        for (k, &s) in es.iter().enumerate() {
                            for q in et.chunks(4).skip(k % 3).step_by(3) {
                                let tc = [q[0], q[q.len() / 2], q[q.len() - 1], s];
                                check4([s, -s, s * 0.5, tc[0]], tc);
                            }
                        }
                    }
                }
            }
        }
        assert!(variants.iter().all(|&v| v));
    }

    #[test]
    fn fast_levels_of_mipmaps_and_cube_faces_equal_the_general_sampler_to_the_bit() {
        let mut rng = Rng(77);
        let mip = |rng: &mut Rng, w: u32, h: u32| {
            let mut levels = vec![];
            let (mut w, mut h) = (w, h);
            loop {
                levels.push(random_image(rng, w, h));
                if w == 1 && h == 1 {
                    break;
                }
                (w, h) = ((w / 2).max(1), (h / 2).max(1));
            }
            levels
        };
        use Filter::{Linear as L, Nearest as N};
        let mins = [
            (N, None),
            (L, None),
            (N, Some(N)),
            (L, Some(N)),
            (N, Some(L)),
            (L, Some(L)),
        ];
        for (w, h) in [(16, 8), (6, 5)] {
            let levels = mip(&mut rng, w, h);
            for (filter, m) in mins {
                for mag in [N, L] {
                    for wrap in [Wrap::Repeat, Wrap::ClampToEdge, Wrap::Clamp] {
                        let mut t = tex(
                            Dim::D2,
                            levels.clone(),
                            MinFilter { filter, mip: m },
                            mag,
                            wrap,
                        );
                        t.sampler.wrap[1] = Wrap::Repeat;
                        let mut cube = t.clone();
                        cube.dim = Dim::Cube;
                        cube.faces = (0..6).map(|_| mip(&mut rng, w, w)).collect();
                        for _ in 0..500 {
                            let c = [rng.f(-2.0, 2.0), rng.f(-2.0, 2.0), rng.f(-2.0, 2.0)];
                            let l = rng.f(-1.0, 5.0);
                            for t in [&t, &cube] {
                                let (a, b) = (sample(t, c, l), sample_reference(t, c, l));
                                assert!(
                                    a.map(f32::to_bits) == b.map(f32::to_bits),
                                    "{:?} {c:?} {l}: {a:?} {b:?}",
                                    t.sampler
                                );
                            }
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn fast_paths_are_chosen_only_where_they_apply() {
        let img = color_image(4, 4, 0, BaseFormat::Rgba, vec![[1; 4]; 16]);
        let base = tex(Dim::D2, vec![img], LINEAR, Filter::Linear, Wrap::Repeat);
        assert!(Fast2d::new(&base).is_some());
        let mut t = base.clone();
        t.sampler.mag = Filter::Nearest; // min LINEAR, mag NEAREST: lambda matters
        assert!(Fast2d::new(&t).is_none());
        let mut t = base.clone();
        t.sampler.min.mip = Some(Filter::Nearest);
        assert!(Fast2d::new(&t).is_none());
        for w in [Wrap::Clamp, Wrap::ClampToBorder, Wrap::MirroredRepeat] {
            let mut t = base.clone();
            t.sampler.wrap[1] = w;
            assert!(Fast2d::new(&t).is_none());
        }
        let mut t = base.clone();
        t.dim = Dim::D1;
        assert!(Fast2d::new(&t).is_none());
        let t = tex(
            Dim::D2,
            vec![bordered_2x2()],
            LINEAR,
            Filter::Linear,
            Wrap::Repeat,
        );
        assert!(Fast2d::new(&t).is_none());
        let t = tex(
            Dim::D2,
            vec![depth_image(1, 1, vec![0.5])],
            LINEAR,
            Filter::Linear,
            Wrap::Repeat,
        );
        assert!(Fast2d::new(&t).is_none());
        // choose falls back to the general sampler.
        assert_eq!(choose(&t) as usize, sample as SampleFn as usize);
    }

    /// Time per fragment of the fast bilinear path on a 256x256 texture, as the benchmark
    /// draws it (run with --ignored --nocapture).
    #[test]
    #[ignore]
    fn fast_bilinear_timing() {
        let mut rng = Rng(1);
        let img = random_image(&mut rng, 256, 256);
        let t = tex(Dim::D2, vec![img], LINEAR, Filter::Linear, Wrap::Repeat);
        let fast = Fast2d::new(&t).unwrap();
        let (w, h) = (1920, 1080);
        // CPU time of this thread (the machine is shared), in clock ticks of 10 ms.
        let cpu = || -> f64 {
            let st = std::fs::read_to_string("/proc/thread-self/stat").unwrap();
            let f: Vec<&str> = st.rsplit(')').next().unwrap().split_whitespace().collect();
            f[11].parse::<f64>().unwrap() * 1e7
        };
        let reps = 10;
        let c0 = cpu();
        let mut acc = [0.0f32; 4];
        for _ in 0..reps {
            for y in 0..h {
                let tc = (y as f32 + 0.5) / h as f32;
                for x in 0..w {
                    let s = (x as f32 + 0.5) / w as f32;
                    let v = fast.sample(s, tc);
                    for k in 0..4 {
                        acc[k] += v[k];
                    }
                }
            }
        }
        let ns = (cpu() - c0) / (reps * w * h) as f64;
        let c0 = cpu();
        let mut acc4 = [0.0f32; 4];
        for _ in 0..reps {
            for y in 0..h {
                let tc = (y as f32 + 0.5) / h as f32;
                for x in (0..w).step_by(4) {
                    let s = [0, 1, 2, 3].map(|k| ((x + k) as f32 + 0.5) / w as f32);
                    let v = fast.sample4(s, [tc; 4]);
                    for p in v {
                        for k in 0..4 {
                            acc4[k] += p[k];
                        }
                    }
                }
            }
        }
        let ns4 = (cpu() - c0) / (reps * w * h) as f64;
        assert_eq!(acc, acc4);
        let start = std::time::Instant::now();
        let mut acc2 = [0.0f32; 4];
        for y in 0..h / 8 {
            let tc = (y as f32 + 0.5) / h as f32;
            for x in 0..w {
                let s = (x as f32 + 0.5) / w as f32;
                let v = sample_reference(&t, [s, tc, 0.0], 0.0);
                for k in 0..4 {
                    acc2[k] += v[k];
                }
            }
        }
        let ns_general = start.elapsed().as_nanos() as f64 / (w * h / 8) as f64;
        // LINEAR_MIPMAP_LINEAR between two levels through sample.
        let mut levels = vec![];
        for n in [256, 128, 64, 32, 16, 8, 4, 2, 1] {
            levels.push(random_image(&mut rng, n, n));
        }
        let mm = tex(
            Dim::D2,
            levels,
            MinFilter {
                filter: Filter::Linear,
                mip: Some(Filter::Linear),
            },
            Filter::Linear,
            Wrap::Repeat,
        );
        let c0 = cpu();
        let mut acc3 = [0.0f32; 4];
        for y in 0..h / 4 {
            let tc = (y as f32 + 0.5) / h as f32;
            for x in 0..w {
                let s = (x as f32 + 0.5) / w as f32;
                let v = sample(&mm, [s, tc, 0.0], 0.6);
                for k in 0..4 {
                    acc3[k] += v[k];
                }
            }
        }
        let ns_mip = (cpu() - c0) / (w * h / 4) as f64;
        println!("sample, LINEAR_MIPMAP_LINEAR: {ns_mip:.2} ns/fragment ({acc3:?})");
        println!(
            "fast bilinear: {ns:.2} ns/fragment, four at once {ns4:.2} ns, general: {ns_general:.2} ns ({acc:?} {acc2:?})"
        );
    }
}

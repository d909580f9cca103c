//! Stippling and point parameters (GL 1.5 sections 3.3, 3.4.2, 3.5.2): `glLineStipple`,
//! `glPolygonStipple`, `glGetPolygonStipple`, `glPointParameter*`. (The capabilities,
//! `GL_LINE_STIPPLE`, `GL_POLYGON_STIPPLE` and the `*_SMOOTH` ones, are in `enable.rs`.)

use super::Context;
use crate::error::{GlError, GlResult};
use crate::gl_enums as gl;
use crate::state::PixelStore;

/// The layout of a 32x32 bitmap (a polygon stipple) in client memory under the pixel store
/// parameters `p` (GL 1.5 section 3.6.4, format GL_COLOR_INDEX / type GL_BITMAP): the
/// bit index of pixel (x, y) and the bytes the image spans. Rows are k = a * ceil(l / 8a)
/// bytes, l the row length (GL_*_ROW_LENGTH, or 32), a the alignment; GL_*_SKIP_ROWS rows
/// and GL_*_SKIP_PIXELS bits are skipped; GL_*_LSB_FIRST says whether bit 0 of a byte is
/// its first pixel (otherwise bit 7 is). Byte swapping does not apply to bitmaps.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BitmapLayout {
    stride: usize,
    skip_rows: usize,
    skip_pixels: usize,
    lsb_first: bool,
}

/// The polygon stipple's size.
const STIPPLE: usize = 32;

impl BitmapLayout {
    /// The layout under `p`.
    pub fn new(p: &PixelStore) -> BitmapLayout {
        let l = if p.row_length > 0 {
            p.row_length as usize
        } else {
            STIPPLE
        };
        let a = p.alignment.max(1) as usize;
        BitmapLayout {
            stride: a * l.div_ceil(8 * a),
            skip_rows: p.skip_rows.max(0) as usize,
            skip_pixels: p.skip_pixels.max(0) as usize,
            lsb_first: p.lsb_first,
        }
    }

    /// The byte and the mask of the bit holding pixel (x, y) (row 0 first in memory).
    fn bit(&self, x: usize, y: usize) -> (usize, u8) {
        let i = self.skip_pixels + x;
        let byte = (self.skip_rows + y) * self.stride + i / 8;
        let shift = if self.lsb_first { i % 8 } else { 7 - i % 8 };
        (byte, 1 << shift)
    }

    /// The bytes a 32x32 bitmap spans: up to its last byte.
    pub fn size(&self) -> usize {
        self.bit(STIPPLE - 1, STIPPLE - 1).0 + 1
    }
}

impl Context {
    /// `glLineStipple`: the repeat factor is clamped to [1, 256]; the pattern's bit 0 is
    /// used first.
    pub fn line_stipple(&mut self, factor: i32, pattern: u16) -> GlResult {
        self.outside_begin_end()?;
        let st = &mut self.raster.style;
        st.line_stipple_factor = factor.clamp(1, 256);
        st.line_stipple_pattern = pattern;
        self.dirty();
        Ok(())
    }

    /// The bytes `glPolygonStipple` reads under the current unpack parameters.
    pub fn polygon_stipple_size(&self) -> usize {
        BitmapLayout::new(&self.unpack).size()
    }

    /// The bytes `glGetPolygonStipple` writes under the current pack parameters.
    pub fn get_polygon_stipple_size(&self) -> usize {
        BitmapLayout::new(&self.pack).size()
    }

    /// `glPolygonStipple`: the 32x32 mask, unpacked like a `glBitmap` image with the unpack
    /// parameters (row 0 is the bottom row: window y mod 32 = 0). GL_INVALID_VALUE if
    /// `mask` is shorter than [`Context::polygon_stipple_size`] (nothing changes).
    pub fn polygon_stipple(&mut self, mask: &[u8]) -> GlResult {
        self.outside_begin_end()?;
        let layout = BitmapLayout::new(&self.unpack);
        if mask.len() < layout.size() {
            return Err(GlError::InvalidValue);
        }
        let mut rows = [0u32; STIPPLE];
        for (y, row) in rows.iter_mut().enumerate() {
            for x in 0..STIPPLE {
                let (byte, bit) = layout.bit(x, y);
                if mask[byte] & bit != 0 {
                    *row |= 1 << x;
                }
            }
        }
        self.raster.style.polygon_stipple_mask = rows;
        self.dirty();
        Ok(())
    }

    /// `glGetPolygonStipple`: the mask packed with the pack parameters into `out` (bits of
    /// the bytes it spans that are no pixel of the mask are left as they are).
    /// GL_INVALID_VALUE if `out` is shorter than [`Context::get_polygon_stipple_size`].
    pub fn get_polygon_stipple(&mut self, out: &mut [u8]) -> GlResult {
        self.outside_begin_end()?;
        let layout = BitmapLayout::new(&self.pack);
        if out.len() < layout.size() {
            return Err(GlError::InvalidValue);
        }
        let rows = self.raster.style.polygon_stipple_mask;
        for (y, row) in rows.iter().enumerate() {
            for x in 0..STIPPLE {
                let (byte, bit) = layout.bit(x, y);
                if row >> x & 1 != 0 {
                    out[byte] |= bit;
                } else {
                    out[byte] &= !bit;
                }
            }
        }
        Ok(())
    }

    /// `glPointParameterf[v]`/`i[v]` (GL 1.5 section 3.3): GL_POINT_SIZE_MIN,
    /// GL_POINT_SIZE_MAX, GL_POINT_FADE_THRESHOLD_SIZE (one value each, GL_INVALID_VALUE
    /// if negative) and GL_POINT_DISTANCE_ATTENUATION (three: a, b, c). GL_INVALID_ENUM for
    /// another name, and for GL_POINT_DISTANCE_ATTENUATION given one value (`vector`
    /// false: the glPointParameterf/i forms).
    pub fn point_parameter(&mut self, pname: u32, params: &[f32], vector: bool) -> GlResult {
        self.outside_begin_end()?;
        let count = match pname {
            gl::POINT_SIZE_MIN | gl::POINT_SIZE_MAX | gl::POINT_FADE_THRESHOLD_SIZE => 1,
            gl::POINT_DISTANCE_ATTENUATION if vector => 3,
            _ => return Err(GlError::InvalidEnum),
        };
        if params.len() < count {
            return Err(GlError::InvalidValue);
        }
        let st = &mut self.raster.style;
        let v = params[0];
        if count == 1 && !(v >= 0.0) {
            return Err(GlError::InvalidValue);
        }
        match pname {
            gl::POINT_SIZE_MIN => st.point_size_min = v,
            gl::POINT_SIZE_MAX => st.point_size_max = v,
            gl::POINT_FADE_THRESHOLD_SIZE => st.point_fade_threshold = v,
            _ => st.point_attenuation = [params[0], params[1], params[2]],
        }
        self.dirty();
        Ok(())
    }
}

/// How many values `glPointParameterfv`/`iv` read for `pname` (0 for an unknown one).
pub fn point_parameter_count(pname: u32) -> usize {
    match pname {
        gl::POINT_DISTANCE_ATTENUATION => 3,
        gl::POINT_SIZE_MIN | gl::POINT_SIZE_MAX | gl::POINT_FADE_THRESHOLD_SIZE => 1,
        _ => 0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::context::{Context, ContextConfig};

    fn ctx() -> Context {
        Context::new(ContextConfig::new(64, 64))
    }

    /// A mask whose row y has only pixel x = y set, as MSB-first bytes.
    fn diagonal_msb() -> Vec<u8> {
        let mut m = vec![0u8; 128];
        for y in 0..32 {
            m[y * 4 + y / 8] = 0x80 >> (y % 8);
        }
        m
    }

    #[test]
    fn polygon_stipple_bit_order_both_ways() {
        let mut c = ctx();
        let m = diagonal_msb();
        c.polygon_stipple(&m).unwrap();
        for (y, row) in c.raster.style.polygon_stipple_mask.iter().enumerate() {
            assert_eq!(*row, 1 << y, "row {y}");
        }
        // The same bytes read LSB first: byte bit 7 - (y % 8) is pixel 8 (y / 8) + 7 - y % 8.
        c.pixel_store(gl::UNPACK_LSB_FIRST, 1).unwrap();
        c.polygon_stipple(&m).unwrap();
        for (y, row) in c.raster.style.polygon_stipple_mask.iter().enumerate() {
            assert_eq!(*row, 1 << (8 * (y / 8) + 7 - y % 8), "row {y}");
        }
        // Read back with LSB first packing: the bytes given; MSB first: bits reversed in
        // each byte.
        c.pixel_store(gl::PACK_LSB_FIRST, 1).unwrap();
        let mut out = vec![0u8; 128];
        c.get_polygon_stipple(&mut out).unwrap();
        assert_eq!(out, m);
        c.pixel_store(gl::PACK_LSB_FIRST, 0).unwrap();
        c.get_polygon_stipple(&mut out).unwrap();
        let reversed: Vec<u8> = m.iter().map(|b| b.reverse_bits()).collect();
        assert_eq!(out, reversed);
    }

    #[test]
    fn polygon_stipple_honours_row_length_skips_and_alignment() {
        let mut c = ctx();
        // Rows of 40 pixels (5 bytes, aligned to 8), 1 row and 3 pixels skipped.
        c.pixel_store(gl::UNPACK_ROW_LENGTH, 40).unwrap();
        c.pixel_store(gl::UNPACK_ALIGNMENT, 8).unwrap();
        c.pixel_store(gl::UNPACK_SKIP_ROWS, 1).unwrap();
        c.pixel_store(gl::UNPACK_SKIP_PIXELS, 3).unwrap();
        // Spans up to row 32's byte holding bit 3 + 31 = 34: 32 * 8 + 4 + 1 bytes.
        assert_eq!(c.polygon_stipple_size(), 32 * 8 + 5);
        let mut m = vec![0u8; c.polygon_stipple_size()];
        // Pixel (0, 0) is bit 3 of row 1 (MSB first: 0x10); pixel (31, 2): bit 34 of row 3.
        m[8] = 0x10;
        m[3 * 8 + 4] = 0x80 >> 2;
        c.polygon_stipple(&m).unwrap();
        let rows = c.raster.style.polygon_stipple_mask;
        assert_eq!(rows[0], 1);
        assert_eq!(rows[2], 1 << 31);
        assert!(
            rows.iter()
                .enumerate()
                .all(|(y, &r)| y == 0 || y == 2 || r == 0)
        );
        // Too short: an error, nothing changes.
        assert_eq!(
            c.polygon_stipple(&m[..m.len() - 1]),
            Err(GlError::InvalidValue)
        );
        assert_eq!(c.raster.style.polygon_stipple_mask, rows);
    }

    #[test]
    fn point_parameters_validate_and_query() {
        let mut c = ctx();
        c.point_parameter(gl::POINT_SIZE_MIN, &[2.0], false)
            .unwrap();
        c.point_parameter(gl::POINT_SIZE_MAX, &[10.0], true)
            .unwrap();
        c.point_parameter(gl::POINT_FADE_THRESHOLD_SIZE, &[3.0], false)
            .unwrap();
        c.point_parameter(gl::POINT_DISTANCE_ATTENUATION, &[1.0, 0.5, 0.25], true)
            .unwrap();
        assert_eq!(c.get(gl::POINT_SIZE_MIN).unwrap().to_doubles(), vec![2.0]);
        assert_eq!(c.get(gl::POINT_SIZE_MAX).unwrap().to_doubles(), vec![10.0]);
        assert_eq!(
            c.get(gl::POINT_FADE_THRESHOLD_SIZE).unwrap().to_doubles(),
            vec![3.0]
        );
        assert_eq!(
            c.get(gl::POINT_DISTANCE_ATTENUATION).unwrap().to_doubles(),
            vec![1.0, 0.5, 0.25]
        );
        let before = c.raster.style.clone();
        assert_eq!(
            c.point_parameter(gl::POINT_SIZE_MIN, &[-1.0], false),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            c.point_parameter(gl::POINT_FADE_THRESHOLD_SIZE, &[f32::NAN], false),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            c.point_parameter(gl::POINT_DISTANCE_ATTENUATION, &[1.0], false),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(
            c.point_parameter(gl::POINT_SIZE, &[1.0], false),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(c.raster.style, before);
    }

    #[test]
    fn line_stipple_clamps_the_factor_and_queries() {
        let mut c = ctx();
        c.line_stipple(0, 0x00FF).unwrap();
        assert_eq!(c.get(gl::LINE_STIPPLE_REPEAT).unwrap().to_ints(), vec![1]);
        c.line_stipple(300, 0xF0F0).unwrap();
        assert_eq!(c.get(gl::LINE_STIPPLE_REPEAT).unwrap().to_ints(), vec![256]);
        assert_eq!(
            c.get(gl::LINE_STIPPLE_PATTERN).unwrap().to_ints(),
            vec![0xF0F0]
        );
        assert!(!c.is_enabled(gl::LINE_STIPPLE).unwrap());
        c.enable(gl::LINE_STIPPLE).unwrap();
        assert!(c.is_enabled(gl::LINE_STIPPLE).unwrap());
        assert_eq!(c.get(gl::LINE_STIPPLE).unwrap().to_bools(), vec![true]);
    }

    /// A 64x8 context with a pixel per unit, the line stipple on with (factor, pattern).
    fn stippled(factor: i32, pattern: u16) -> Context {
        let mut c = ctx();
        c.viewport(0, 0, 64, 8).unwrap();
        c.matrix_mode(gl::PROJECTION).unwrap();
        c.ortho(0.0, 64.0, 0.0, 8.0, -1.0, 1.0).unwrap();
        c.matrix_mode(gl::MODELVIEW).unwrap();
        c.enable(gl::LINE_STIPPLE).unwrap();
        c.line_stipple(factor, pattern).unwrap();
        c
    }

    /// Draws `mode` through `xs` on row 2's centers; the columns lit.
    fn lit(c: &mut Context, mode: u32, xs: &[f32]) -> Vec<u32> {
        c.clear(gl::COLOR_BUFFER_BIT).unwrap();
        c.begin(mode).unwrap();
        for &x in xs {
            c.vertex2f(x, 2.5);
        }
        c.end().unwrap();
        let fb = c.framebuffer();
        (0..64).filter(|&x| fb.pixel(x, 2)[0] != 0).collect()
    }

    #[test]
    fn the_stipple_counter_continues_along_strips_and_restarts_for_lines() {
        // 0x0F0F: four on, four off. A strip from 0.5 through 4.5 to 10.5: the first
        // segment's fragments 0-3 take counters 0-3 (on), the second's 4-9 take 4-9: on
        // for 8 and 9 only.
        let mut c = stippled(1, 0x0F0F);
        assert_eq!(
            lit(&mut c, gl::LINE_STRIP, &[0.5, 4.5, 10.5]),
            vec![0, 1, 2, 3, 8, 9]
        );
        // The same as GL_LINES: the second segment restarts at 0 (columns 4-7 on).
        assert_eq!(
            lit(&mut c, gl::LINES, &[0.5, 4.5, 4.5, 10.5]),
            vec![0, 1, 2, 3, 4, 5, 6, 7]
        );
        // A loop goes on through its closing segment: 0.5 -> 6.5 (counters 0-5), 6.5 -> 12.5
        // (6-11), back 12.5 -> 0.5 drawn from 12 down to 1 (12-23): on 16-19, i.e. the
        // closing segment's fragments 4-7 from its start, columns 8 down to 5.
        assert_eq!(
            lit(&mut c, gl::LINE_LOOP, &[0.5, 6.5, 12.5]),
            vec![0, 1, 2, 3, 5, 6, 7, 8, 9, 10, 11]
        );
        // Each glBegin restarts.
        assert_eq!(
            lit(&mut c, gl::LINE_STRIP, &[0.5, 4.5, 10.5]),
            vec![0, 1, 2, 3, 8, 9]
        );
        // The repeat factor: bit 0 only, each bit used 3 times: counters 0-2 on.
        let mut c = stippled(3, 0x0001);
        assert_eq!(lit(&mut c, gl::LINES, &[0.5, 40.5]), vec![0, 1, 2]);
        // Factor 2 with 0b0110: counters 2-5 on; from 20 (right to left) columns 18-15.
        let mut c = stippled(2, 0x0006);
        assert_eq!(lit(&mut c, gl::LINES, &[20.5, 0.5]), vec![15, 16, 17, 18]);
        // Off: every fragment.
        c.disable(gl::LINE_STIPPLE).unwrap();
        assert_eq!(lit(&mut c, gl::LINES, &[0.5, 6.5]), vec![0, 1, 2, 3, 4, 5]);
    }

    #[test]
    fn wide_stippled_lines_stipple_whole_columns() {
        // Width 3: each kept column has three fragments, each dropped column none.
        let mut c = stippled(1, 0x0F0F);
        c.line_width(3.0).unwrap();
        lit(&mut c, gl::LINES, &[0.5, 12.5]);
        let fb = c.framebuffer();
        for x in 0..12 {
            let col: Vec<bool> = (0..8).map(|y| fb.pixel(x, y)[0] != 0).collect();
            let on = (x / 4) % 2 == 0;
            let want: Vec<bool> = (0..8).map(|y| on && (1..=3).contains(&y)).collect();
            assert_eq!(col, want, "column {x}");
        }
    }

    #[test]
    fn point_size_attenuation_by_hand() {
        use crate::state::derived::{PointSizing, derived_width};
        use glam::{Mat4, Vec4};
        // With the identity projection the eye position is the clip one: (3, 4, 0) is 5
        // away. 1 / (1 + 0.2 * 5 + 0.04 * 25) = 1/3: size 6 becomes 6 / sqrt(3).
        let mut p = PointSizing {
            size: 6.0,
            attenuation: Some(([1.0, 0.2, 0.04], Mat4::IDENTITY)),
            ..PointSizing::default()
        };
        let (w, fade) = p.width(Vec4::new(3.0, 4.0, 0.0, 1.0), false);
        assert!((w - 6.0 / 3f32.sqrt()).abs() < 1e-5, "{w}");
        assert_eq!(fade, 1.0);
        // w = 2 in clip coordinates: the eye point is (1.5, 2, 0), 2.5 away:
        // 1 / (1 + 0.5 + 0.25) = 4/7.
        let (w, _) = p.width(Vec4::new(3.0, 4.0, 0.0, 2.0), false);
        assert!((w - 6.0 * (4.0f32 / 7.0).sqrt()).abs() < 1e-5, "{w}");
        // Clamped to [min, max].
        p.min = 4.0;
        assert_eq!(p.width(Vec4::new(3.0, 4.0, 0.0, 1.0), false).0, 4.0);
        p.max = 2.0;
        p.min = 0.0;
        assert_eq!(p.width(Vec4::new(0.0, 0.0, 0.0, 1.0), false).0, 2.0);
        // The fade (multisampling only): below the threshold, drawn at the threshold with
        // alpha times (derived / threshold)^2.
        assert_eq!(derived_width(0.5, 2.0, true), (2.0, 0.0625));
        assert_eq!(derived_width(0.5, 2.0, false), (0.5, 1.0));
        assert_eq!(derived_width(3.0, 2.0, true), (3.0, 1.0));
    }

    #[test]
    fn attenuated_points_get_their_size_through_the_pipeline() {
        // The eye distance of a point at (0, 0, -3) in eye coordinates is 3: with
        // attenuation (0, 0, 1) size 12 becomes 12 / 3 = 4 (16 pixels); at (0, 0, -6), 2;
        // at (4, 0, -3), 5 away: 12 / 5 = 2.4, drawn 2 wide.
        let mut c = ctx();
        c.viewport(0, 0, 64, 64).unwrap();
        c.matrix_mode(gl::PROJECTION).unwrap();
        c.ortho(-32.0, 32.0, -32.0, 32.0, 0.0, 10.0).unwrap();
        c.matrix_mode(gl::MODELVIEW).unwrap();
        c.point_size(12.0).unwrap();
        c.point_parameter(gl::POINT_DISTANCE_ATTENUATION, &[0.0, 0.0, 1.0], true)
            .unwrap();
        for (p, want) in [
            ([0.0, 0.0, -3.0], 16),
            ([0.0, 0.0, -6.0], 4),
            ([4.0, 0.0, -3.0], 4),
        ] {
            c.clear(gl::COLOR_BUFFER_BIT).unwrap();
            c.begin(gl::POINTS).unwrap();
            c.vertex3f(p[0], p[1], p[2]);
            c.end().unwrap();
            let fb = c.framebuffer();
            let n = (0..64)
                .flat_map(|x| (0..64).map(move |y| (x, y)))
                .filter(|&(x, y)| fb.pixel(x, y)[0] != 0)
                .count();
            assert_eq!(n, want, "{p:?}");
        }
    }

    #[test]
    fn the_polygon_stipple_is_in_window_coordinates() {
        // Row y of the stipple has pixels x with (x + y) % 3 == 0 set; a rectangle from
        // (3, 5) to (60, 50) (beyond one 32-pixel period) keeps exactly those pixels, on
        // the fast span path and on the general one (blending on).
        let mut m = vec![0u8; 128];
        for y in 0..32 {
            for x in 0..32 {
                if (x + y) % 3 == 0 {
                    m[y * 4 + x / 8] |= 0x80 >> (x % 8);
                }
            }
        }
        for blend in [false, true] {
            let mut c = ctx();
            c.viewport(0, 0, 64, 64).unwrap();
            c.matrix_mode(gl::PROJECTION).unwrap();
            c.ortho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0).unwrap();
            c.matrix_mode(gl::MODELVIEW).unwrap();
            c.polygon_stipple(&m).unwrap();
            c.enable(gl::POLYGON_STIPPLE).unwrap();
            if blend {
                c.enable(gl::BLEND).unwrap();
            }
            c.rect(3.0, 5.0, 60.0, 50.0).unwrap();
            let fb = c.framebuffer();
            for y in 0..64u32 {
                for x in 0..64u32 {
                    let inside = (3..60).contains(&x) && (5..50).contains(&y);
                    let want = inside && ((x % 32) + (y % 32)) % 3 == 0;
                    assert_eq!(fb.pixel(x, y)[0] != 0, want, "({x}, {y}) blend {blend}");
                }
            }
        }
    }

    /// In GL_LINE mode, the pixels lit by `mode` over the vertices given as (x, y, edge flag).
    fn line_mode_pixels(mode: u32, verts: &[(f32, f32, bool)]) -> usize {
        let mut c = ctx();
        c.viewport(0, 0, 64, 64).unwrap();
        c.matrix_mode(gl::PROJECTION).unwrap();
        c.ortho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0).unwrap();
        c.matrix_mode(gl::MODELVIEW).unwrap();
        c.polygon_mode(gl::FRONT_AND_BACK, gl::LINE).unwrap();
        c.begin(mode).unwrap();
        for &(x, y, e) in verts {
            c.edge_flag(e);
            c.vertex2f(x, y);
        }
        c.end().unwrap();
        let fb = c.framebuffer();
        (0..64)
            .flat_map(|x| (0..64).map(move |y| (x, y)))
            .filter(|&(x, y)| fb.pixel(x, y)[0] != 0)
            .count()
    }

    #[test]
    fn edge_flags_hide_polygon_edges_but_not_strip_edges() {
        // A square as a polygon, all flags on: its four 20-pixel edges (80 pixels). With
        // the flags off from the second vertex on, only the first edge (20).
        let sq = |f: [bool; 4]| {
            [
                (10.5, 10.5, f[0]),
                (30.5, 10.5, f[1]),
                (30.5, 30.5, f[2]),
                (10.5, 30.5, f[3]),
            ]
        };
        assert_eq!(line_mode_pixels(gl::POLYGON, &sq([true; 4])), 80);
        assert_eq!(
            line_mode_pixels(gl::POLYGON, &sq([true, false, false, false])),
            20
        );
        assert_eq!(
            line_mode_pixels(gl::QUADS, &sq([false, true, false, false])),
            20
        );
        // GL 1.5 section 2.6.2: strips and fans have no flagged edges; every edge is drawn
        // (Mesa's llvmpipe applies the flags to them too).
        let strip = [
            (10.5, 10.5, false),
            (10.5, 30.5, false),
            (30.5, 10.5, false),
            (30.5, 30.5, false),
        ];
        let all_on: Vec<_> = strip.iter().map(|&(x, y, _)| (x, y, true)).collect();
        let n = line_mode_pixels(gl::TRIANGLE_STRIP, &all_on);
        assert!(n > 60, "{n}");
        assert_eq!(line_mode_pixels(gl::TRIANGLE_STRIP, &strip), n);
        assert_eq!(
            line_mode_pixels(gl::TRIANGLE_FAN, &strip),
            line_mode_pixels(gl::TRIANGLE_FAN, &all_on)
        );
    }
}

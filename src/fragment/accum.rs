//! The accumulation buffer (GL 1.5 section 4.2.4): four signed 16-bit channels a pixel,
//! each the fixed-point value v / 32767 in [-1, 1], as Mesa stores it for 8-bit color
//! buffers, with Mesa's arithmetic (truncating conversions, sums that wrap). It lives
//! outside the banded framebuffer: only glAccum and glClear touch it, on the calling
//! thread, after the color buffer is drawn.

/// The operation of a glAccum call.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AccumOp {
    /// `GL_ACCUM`: accum += color * value.
    Accum,
    /// `GL_LOAD`: accum = color * value.
    Load,
    /// `GL_RETURN`: color = accum * value (clamped, through the color mask).
    Return,
    /// `GL_MULT`: accum *= value.
    Mult,
    /// `GL_ADD`: accum += value.
    Add,
}

/// Rows of pixels, bottom row first, `width` values each.
#[derive(Clone, Debug)]
pub struct AccumBuffer {
    width: usize,
    height: usize,
    values: Vec<[i16; 4]>,
}

/// A color in [-1, 1] as the stored value Mesa's FLOAT_TO_SHORT gives (the clear value).
pub fn clear_value(c: f32) -> i16 {
    (((65535.0 * c.clamp(-1.0, 1.0)) as i32 - 1) / 2) as i16
}

impl AccumBuffer {
    /// A buffer of `width` x `height`, all zero.
    pub fn new(width: u32, height: u32) -> AccumBuffer {
        let (w, h) = (width.max(1) as usize, height.max(1) as usize);
        AccumBuffer {
            width: w,
            height: h,
            values: vec![[0; 4]; w * h],
        }
    }

    /// Width and height.
    pub fn size(&self) -> (u32, u32) {
        (self.width as u32, self.height as u32)
    }

    /// The stored values of pixel (x, y).
    pub fn at(&self, x: usize, y: usize) -> [i16; 4] {
        self.values[y * self.width + x]
    }

    /// Pixels of `bounds` ([x0, y0, x1, y1), clamped to the buffer): (x, y, value).
    fn rect(&mut self, bounds: [i32; 4]) -> impl Iterator<Item = (usize, usize, &mut [i16; 4])> {
        let w = self.width;
        let x0 = bounds[0].clamp(0, w as i32) as usize;
        let x1 = bounds[2].clamp(0, w as i32) as usize;
        let y0 = bounds[1].clamp(0, self.height as i32) as usize;
        let y1 = bounds[3].clamp(0, self.height as i32) as usize;
        self.values
            .chunks_exact_mut(w)
            .enumerate()
            .skip(y0)
            .take(y1.saturating_sub(y0))
            .flat_map(move |(y, row)| {
                row[x0..x1.max(x0)]
                    .iter_mut()
                    .enumerate()
                    .map(move |(i, v)| (x0 + i, y, v))
            })
    }

    /// glClear's part: `rgba` (each in [-1, 1]) into the pixels of `bounds`.
    pub fn clear(&mut self, bounds: [i32; 4], rgba: [f32; 4]) {
        let v = rgba.map(clear_value);
        for (_, _, p) in self.rect(bounds) {
            *p = v;
        }
    }

    /// GL_ACCUM (`load` false) or GL_LOAD (`load` true) of the pixels of `bounds`, with
    /// `color(x, y)` the color buffer's RGBA in [0, 1].
    pub fn accum_or_load(
        &mut self,
        bounds: [i32; 4],
        value: f32,
        load: bool,
        color: impl Fn(usize, usize) -> [f32; 4],
    ) {
        let scale = value * 32767.0;
        for (x, y, p) in self.rect(bounds) {
            let c = color(x, y);
            for i in 0..4 {
                let v = (c[i] * scale) as i16;
                p[i] = if load { v } else { p[i].wrapping_add(v) };
            }
        }
    }

    /// GL_ADD (`bias` true) or GL_MULT of the pixels of `bounds`.
    pub fn scale_or_bias(&mut self, bounds: [i32; 4], value: f32, bias: bool) {
        let incr = (value * 32767.0) as i16;
        for (_, _, p) in self.rect(bounds) {
            for c in p.iter_mut() {
                *c = if bias {
                    c.wrapping_add(incr)
                } else {
                    (*c as f32 * value) as i16
                };
            }
        }
    }

    /// GL_RETURN's colors: `write(x, y, rgba)` for every pixel of `bounds`, with the
    /// stored values times `value` (unclamped; the write clamps).
    pub fn returned(
        &mut self,
        bounds: [i32; 4],
        value: f32,
        mut write: impl FnMut(usize, usize, [f32; 4]),
    ) {
        let scale = value / 32767.0;
        for (x, y, p) in self.rect(bounds) {
            write(x, y, p.map(|c| c as f32 * scale));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accum_ops_on_known_values() {
        let mut a = AccumBuffer::new(3, 2);
        let all = [0, 0, 3, 2];
        // Clear to (0.5, -1, 1, 0): FLOAT_TO_SHORT gives (32767 - 1) / 2, (-65535 - 1) / 2,
        // (65535 - 1) / 2, (0 - 1) / 2 = 16383, -32768, 32767, 0.
        a.clear(all, [0.5, -1.0, 1.0, 0.0]);
        assert_eq!(a.at(2, 1), [16383, -32768, 32767, 0]);
        // LOAD 0.5 of color (1, 0.2, 0, 1): 32767 * 0.5 = 16383.5 -> 16383; 0.2 * 16383.5 =
        // 3276.7 -> 3276.
        a.accum_or_load(all, 0.5, true, |_, _| [1.0, 0.2, 0.0, 1.0]);
        assert_eq!(a.at(0, 0), [16383, 3276, 0, 16383]);
        // ACCUM 0.25 of the same color: + 8191 (8191.75), + 1638 (1638.35), + 0, + 8191.
        a.accum_or_load(all, 0.25, false, |_, _| [1.0, 0.2, 0.0, 1.0]);
        assert_eq!(a.at(1, 1), [24574, 4914, 0, 24574]);
        // ADD -0.5: -16383 (-16383.5 truncated).
        a.scale_or_bias(all, -0.5, true);
        assert_eq!(a.at(0, 1), [8191, -11469, -16383, 8191]);
        // MULT 2: doubled (exact).
        a.scale_or_bias(all, 2.0, false);
        assert_eq!(a.at(2, 0), [16382, -22938, -32766, 16382]);
        // RETURN 1: v / 32767.
        let mut got = Vec::new();
        a.returned([1, 1, 2, 2], 1.0, |x, y, c| got.push((x, y, c)));
        assert_eq!(got.len(), 1);
        let (x, y, c) = got[0];
        assert_eq!((x, y), (1, 1));
        let want = [
            16382.0 / 32767.0,
            -22938.0 / 32767.0,
            -32766.0 / 32767.0,
            16382.0 / 32767.0,
        ];
        for i in 0..4 {
            assert!((c[i] - want[i]).abs() < 1e-6, "{c:?}");
        }
    }

    #[test]
    fn operations_stay_inside_the_bounds() {
        let mut a = AccumBuffer::new(4, 4);
        a.clear([1, 1, 3, 2], [1.0; 4]);
        a.scale_or_bias([-5, -5, 2, 100], 0.5, true);
        let (inside, both, outside) = (a.at(2, 1), a.at(1, 1), a.at(0, 3));
        assert_eq!(inside, [32767; 4]);
        // 32767 + 16383 wraps in 16 bits, as Mesa's sum does.
        assert_eq!(both, [32767i16.wrapping_add(16383); 4]);
        assert_eq!(outside, [16383; 4]);
        assert_eq!(a.at(3, 3), [0; 4]);
    }
}

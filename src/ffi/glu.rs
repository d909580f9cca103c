//! GLU entry points over [`crate::glu`].

use super::{cmd, entry, read_array, slice, slice_mut, with_ctx};
use crate::glu;
use crate::glu::mipmap;
use crate::state::PixelStore;

/// The bytes of a client image GLU reads or writes under `st`: the GL's count
/// ([`crate::pixel::image_size`]), or GLU's own where the GL refuses the format and type
/// (GLU takes GL_BITMAP with any format).
fn image_bytes(st: &PixelStore, w: i32, h: i32, d: i32, format: u32, ty: u32) -> usize {
    match crate::pixel::image_size(st, w, h, d, format, ty) {
        Ok(n) => n,
        Err(_) => mipmap::client_span(st, w, h, d, format, ty),
    }
}

/// The pixel unpack modes of the current context (the defaults without one).
fn unpack_modes() -> PixelStore {
    with_ctx(|c| Some(c.unpack)).unwrap_or_default()
}

/// Runs a mipmap builder on the current context with the caller's image as a slice of
/// the bytes it spans under the unpack modes; 0 (nothing done) without a context.
fn build(
    data: *const std::ffi::c_void,
    size: [i32; 3],
    format: u32,
    ty: u32,
    f: impl FnOnce(&mut crate::context::Context, &[u8]) -> i32,
) -> i32 {
    let n = image_bytes(&unpack_modes(), size[0], size[1], size[2], format, ty);
    // SAFETY: GLU requires `data` to point at the image the unpack modes describe, which
    // spans n bytes; it is only read during the call.
    let bytes = unsafe { slice(data.cast::<u8>(), n) };
    with_ctx(|c| f(c, bytes))
}

/// A NUL-terminated copy of one of GLU's static strings.
fn c_string(s: Option<&'static str>) -> *const u8 {
    let Some(s) = s else { return std::ptr::null() };
    // The strings are a fixed set: keep one NUL-terminated copy of each for the process.
    static TABLE: std::sync::OnceLock<std::sync::Mutex<Vec<&'static [u8]>>> =
        std::sync::OnceLock::new();
    let table = TABLE.get_or_init(Default::default);
    let mut t = table.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(found) = t.iter().find(|b| &b[..b.len() - 1] == s.as_bytes()) {
        return found.as_ptr();
    }
    let leaked: &'static [u8] = Box::leak(format!("{s}\0").into_bytes().into_boxed_slice());
    t.push(leaked);
    leaked.as_ptr()
}

fn write(p: *mut f64, v: f64) {
    if !p.is_null() {
        // SAFETY: GLU requires the output pointers to point at a writable GLdouble.
        unsafe { p.write_unaligned(v) };
    }
}

entry! {
    fn gluPerspective(fovy: f64, aspect: f64, near: f64, far: f64) {
        cmd(move |c| glu::perspective(c, fovy, aspect, near, far));
    }
    fn gluLookAt(ex: f64, ey: f64, ez: f64, cx: f64, cy: f64, cz: f64, ux: f64, uy: f64, uz: f64) {
        cmd(move |c| glu::look_at(c, ex, ey, ez, cx, cy, cz, ux, uy, uz));
    }
    fn gluOrtho2D(left: f64, right: f64, bottom: f64, top: f64) {
        cmd(move |c| glu::ortho_2d(c, left, right, bottom, top));
    }
    fn gluErrorString(code: u32) -> *const u8 {
        c_string(glu::error_string(code))
    }
    fn gluGetString(name: u32) -> *const u8 {
        c_string(glu::get_string(name))
    }
    fn gluProject(
        objx: f64, objy: f64, objz: f64, model: *const f64, proj: *const f64, view: *const i32,
        winx: *mut f64, winy: *mut f64, winz: *mut f64,
    ) -> i32 {
        // SAFETY: GLU requires model and proj to point at 16 doubles and view at 4 ints.
        let (m, p, v) = unsafe { (read_array::<f64, 16>(model), read_array::<f64, 16>(proj), read_array::<i32, 4>(view)) };
        let (Some(m), Some(p), Some(v)) = (m, p, v) else { return 0 };
        match glu::project([objx, objy, objz], &m, &p, &v) {
            Some(w) => {
                write(winx, w[0]);
                write(winy, w[1]);
                write(winz, w[2]);
                1
            }
            None => 0,
        }
    }
    fn gluUnProject(
        winx: f64, winy: f64, winz: f64, model: *const f64, proj: *const f64, view: *const i32,
        objx: *mut f64, objy: *mut f64, objz: *mut f64,
    ) -> i32 {
        // SAFETY: GLU requires model and proj to point at 16 doubles and view at 4 ints.
        let (m, p, v) = unsafe { (read_array::<f64, 16>(model), read_array::<f64, 16>(proj), read_array::<i32, 4>(view)) };
        let (Some(m), Some(p), Some(v)) = (m, p, v) else { return 0 };
        match glu::unproject([winx, winy, winz], &m, &p, &v) {
            Some(o) => {
                write(objx, o[0]);
                write(objy, o[1]);
                write(objz, o[2]);
                1
            }
            None => 0,
        }
    }
    fn gluScaleImage(
        format: u32, win: i32, hin: i32, tin: u32, din: *const std::ffi::c_void,
        wout: i32, hout: i32, tout: u32, dout: *mut std::ffi::c_void,
    ) -> i32 {
        if let Some(r) = mipmap::scale_image_check(format, win, hin, tin, wout, hout, tout) {
            return r;
        }
        let (unpack, pack) = with_ctx(|c| Some((c.unpack, c.pack))).unwrap_or_default();
        let n_in = image_bytes(&unpack, win, hin, 1, format, tin);
        let n_out = image_bytes(&pack, wout, hout, 1, format, tout);
        // SAFETY: GLU requires dataIn to point at the input image the unpack modes
        // describe (n_in bytes) and dataOut at writable memory for the output image the
        // pack modes describe (n_out bytes), not overlapping; both only during the call.
        let (input, output) = unsafe { (slice(din.cast::<u8>(), n_in), slice_mut(dout.cast::<u8>(), n_out)) };
        let mut empty: [u8; 0] = [];
        let output = output.unwrap_or(&mut empty);
        mipmap::scale_image_with(&unpack, &pack, format, win, hin, tin, input, wout, hout, tout, output)
    }
    fn gluBuild1DMipmapLevels(
        target: u32, internal: i32, width: i32, format: u32, ty: u32, level: i32, base: i32,
        max: i32, data: *const std::ffi::c_void,
    ) -> i32 {
        build(data, [width, 1, 1], format, ty, |c, d| {
            mipmap::build_1d_mipmap_levels(c, target, internal, width, format, ty, level, base, max, d)
        })
    }
    fn gluBuild1DMipmaps(
        target: u32, internal: i32, width: i32, format: u32, ty: u32, data: *const std::ffi::c_void,
    ) -> i32 {
        build(data, [width, 1, 1], format, ty, |c, d| {
            mipmap::build_1d_mipmaps(c, target, internal, width, format, ty, d)
        })
    }
    fn gluBuild2DMipmapLevels(
        target: u32, internal: i32, width: i32, height: i32, format: u32, ty: u32, level: i32,
        base: i32, max: i32, data: *const std::ffi::c_void,
    ) -> i32 {
        build(data, [width, height, 1], format, ty, |c, d| {
            mipmap::build_2d_mipmap_levels(c, target, internal, width, height, format, ty, level, base, max, d)
        })
    }
    fn gluBuild2DMipmaps(
        target: u32, internal: i32, width: i32, height: i32, format: u32, ty: u32,
        data: *const std::ffi::c_void,
    ) -> i32 {
        build(data, [width, height, 1], format, ty, |c, d| {
            mipmap::build_2d_mipmaps(c, target, internal, width, height, format, ty, d)
        })
    }
    fn gluBuild3DMipmapLevels(
        target: u32, internal: i32, width: i32, height: i32, depth: i32, format: u32, ty: u32,
        level: i32, base: i32, max: i32, data: *const std::ffi::c_void,
    ) -> i32 {
        build(data, [width, height, depth], format, ty, |c, d| {
            mipmap::build_3d_mipmap_levels(c, target, internal, width, height, depth, format, ty, level, base, max, d)
        })
    }
    fn gluBuild3DMipmaps(
        target: u32, internal: i32, width: i32, height: i32, depth: i32, format: u32, ty: u32,
        data: *const std::ffi::c_void,
    ) -> i32 {
        build(data, [width, height, depth], format, ty, |c, d| {
            mipmap::build_3d_mipmaps(c, target, internal, width, height, depth, format, ty, d)
        })
    }
}

//! GLU entry points over [`crate::glu`].

use super::{cmd, entry, read_array, slice, slice_mut, with_ctx};
use crate::glu;
use crate::glu::mipmap;
use crate::glu::quadric::{self, QuadricSettings};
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

/// A `GLUquadric`: what `gluNewQuadric` returns (C sees an opaque pointer), owned by the
/// caller until `gluDeleteQuadric`.
#[repr(C)]
pub struct Quadric {
    settings: QuadricSettings,
    /// The `GLU_ERROR` callback.
    error: Option<unsafe extern "C" fn(u32)>,
}

/// The quadric behind a handle (None for null).
fn quadric<'a>(q: *mut Quadric) -> Option<&'a mut Quadric> {
    // SAFETY: GLU requires a quadric handle to be null or one gluNewQuadric returned and
    // gluDeleteQuadric has not freed; GL is single-threaded per context, so no other
    // reference to it exists during the call.
    unsafe { q.as_mut() }
}

/// SGI's `gluQuadricError`: calls the quadric's GLU_ERROR callback, if it has one.
fn quadric_error(q: &Quadric, code: u32) {
    if let Some(f) = q.error {
        // SAFETY: the program gave this function as the GLU_ERROR callback, which GLU
        // calls with the error code (a GLenum).
        unsafe { f(code) }
    }
}

/// Applies a setting to a quadric, reporting GLU_INVALID_ENUM through its callback.
fn quadric_set(q: *mut Quadric, f: impl FnOnce(&mut QuadricSettings) -> Result<(), u32>) {
    if let Some(q) = quadric(q)
        && let Err(e) = f(&mut q.settings)
    {
        quadric_error(q, e);
    }
}

/// Draws a quadric as one GL command (compiled into the display list being made, with the
/// quadric's settings of now), after checking its arguments at call time as SGI's GLU
/// does: an error goes to the quadric's callback and nothing is drawn or compiled.
fn quadric_draw(
    q: *mut Quadric,
    error: Option<u32>,
    draw: impl Fn(&mut crate::context::Context, &QuadricSettings) + Send + Sync + 'static,
) {
    let Some(q) = quadric(q) else { return };
    if let Some(e) = error {
        quadric_error(q, e);
        return;
    }
    let settings = q.settings;
    cmd(move |c| {
        draw(c, &settings);
        Ok(())
    });
}

entry! {
    fn gluNewQuadric() -> *mut Quadric {
        Box::into_raw(Box::new(Quadric { settings: QuadricSettings::default(), error: None }))
    }
    fn gluDeleteQuadric(q: *mut Quadric) {
        if !q.is_null() {
            // SAFETY: a non-null handle is one gluNewQuadric made with Box::into_raw and
            // not yet deleted (GLU's contract); it is not used after this.
            drop(unsafe { Box::from_raw(q) });
        }
    }
    fn gluQuadricCallback(q: *mut Quadric, which: u32, f: Option<unsafe extern "C" fn()>) {
        let Some(q) = quadric(q) else { return };
        if which != quadric::GLU_ERROR {
            quadric_error(q, glu::GLU_INVALID_ENUM);
            return;
        }
        // SAFETY: GLU passes callbacks as `void (*)(void)`; the GLU_ERROR callback is
        // really a `void (*)(GLenum)`, and is only ever called as that. Both are
        // function pointers of the same size and ABI.
        q.error = f.map(|f| unsafe {
            std::mem::transmute::<unsafe extern "C" fn(), unsafe extern "C" fn(u32)>(f)
        });
    }
    fn gluQuadricNormals(q: *mut Quadric, normals: u32) {
        quadric_set(q, |s| s.set_normals(normals));
    }
    fn gluQuadricOrientation(q: *mut Quadric, orientation: u32) {
        quadric_set(q, |s| s.set_orientation(orientation));
    }
    fn gluQuadricDrawStyle(q: *mut Quadric, style: u32) {
        quadric_set(q, |s| s.set_draw_style(style));
    }
    fn gluQuadricTexture(q: *mut Quadric, texture: u8) {
        if let Some(q) = quadric(q) {
            q.settings.texture = texture != 0;
        }
    }
    fn gluSphere(q: *mut Quadric, radius: f64, slices: i32, stacks: i32) {
        quadric_draw(q, quadric::sphere_error(radius, slices, stacks), move |c, s| {
            quadric::sphere(c, s, radius, slices, stacks)
        });
    }
    fn gluCylinder(q: *mut Quadric, base: f64, top: f64, height: f64, slices: i32, stacks: i32) {
        quadric_draw(q, quadric::cylinder_error(base, top, height, slices, stacks), move |c, s| {
            quadric::cylinder(c, s, base, top, height, slices, stacks)
        });
    }
    fn gluDisk(q: *mut Quadric, inner: f64, outer: f64, slices: i32, loops: i32) {
        quadric_draw(q, quadric::disk_error(inner, outer, slices, loops), move |c, s| {
            quadric::disk(c, s, inner, outer, slices, loops)
        });
    }
    fn gluPartialDisk(
        q: *mut Quadric, inner: f64, outer: f64, slices: i32, loops: i32, start: f64, sweep: f64,
    ) {
        quadric_draw(q, quadric::disk_error(inner, outer, slices, loops), move |c, s| {
            quadric::partial_disk(c, s, inner, outer, slices, loops, start, sweep)
        });
    }
    fn gluPickMatrix(x: f64, y: f64, dx: f64, dy: f64, viewport: *const i32) {
        // SAFETY: GLU requires viewport to point at 4 GLints; they are copied now (a
        // display list keeps the values).
        let Some(vp) = (unsafe { read_array::<i32, 4>(viewport) }) else { return };
        cmd(move |c| glu::pick_matrix(c, x, y, dx, dy, &vp));
    }
    fn gluCheckExtension(name: *const std::ffi::c_char, list: *const std::ffi::c_char) -> u8 {
        if name.is_null() || list.is_null() {
            return 0;
        }
        // SAFETY: GLU requires both to be NUL-terminated strings, read during the call.
        let (name, list) = unsafe { (std::ffi::CStr::from_ptr(name), std::ffi::CStr::from_ptr(list)) };
        glu::check_extension(name.to_bytes(), list.to_bytes()) as u8
    }
    fn gluUnProject4(
        winx: f64, winy: f64, winz: f64, clipw: f64, model: *const f64, proj: *const f64,
        view: *const i32, near: f64, far: f64,
        objx: *mut f64, objy: *mut f64, objz: *mut f64, objw: *mut f64,
    ) -> i32 {
        // SAFETY: GLU requires model and proj to point at 16 doubles and view at 4 ints.
        let (m, p, v) = unsafe { (read_array::<f64, 16>(model), read_array::<f64, 16>(proj), read_array::<i32, 4>(view)) };
        let (Some(m), Some(p), Some(v)) = (m, p, v) else { return 0 };
        match glu::unproject4([winx, winy, winz], clipw, &m, &p, &v, near, far) {
            Some(o) => {
                write(objx, o[0]);
                write(objy, o[1]);
                write(objz, o[2]);
                write(objw, o[3]);
                1
            }
            None => 0,
        }
    }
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

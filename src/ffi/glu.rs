//! GLU entry points over [`crate::glu`].

use super::{call, entry, read_array};
use crate::glu;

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
        call(|c| glu::perspective(c, fovy, aspect, near, far));
    }
    fn gluLookAt(ex: f64, ey: f64, ez: f64, cx: f64, cy: f64, cz: f64, ux: f64, uy: f64, uz: f64) {
        call(|c| glu::look_at(c, ex, ey, ez, cx, cy, cz, ux, uy, uz));
    }
    fn gluOrtho2D(left: f64, right: f64, bottom: f64, top: f64) {
        call(|c| glu::ortho_2d(c, left, right, bottom, top));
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
}

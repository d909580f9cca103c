//! Selection and feedback entry points (GL 1.5 sections 5.2, 5.3). glRenderMode writes the
//! hit records or feedback values the context gathered into the program's buffer when a
//! mode ends; glSelectBuffer and glFeedbackBuffer only remember where it is. The name
//! stack commands and glPassThrough are compiled into display lists; glRenderMode,
//! glSelectBuffer and glFeedbackBuffer execute at once.

use super::{cmd, entry, with_ctx};
use crate::context::ModeOutput;

/// Copies `values` to the program's buffer at `addr` (as many as it holds).
fn write_out<T: Copy>(addr: usize, values: &[T]) {
    if addr == 0 || values.is_empty() {
        return;
    }
    let dst = addr as *mut T;
    // SAFETY: GL requires the buffer given to glSelectBuffer/glFeedbackBuffer to stay
    // valid, with room for the size given, until glRenderMode ends the mode; the context
    // never gathers more values than that size.
    unsafe { std::ptr::copy_nonoverlapping(values.as_ptr(), dst, values.len()) };
}

entry! {
    fn glRenderMode(mode: u32) -> i32 {
        with_ctx(|c| {
            let r = c.render_mode(mode);
            match c.record(r) {
                Some((n, out)) => {
                    match out {
                        Some(ModeOutput::Select(addr, v)) => write_out(addr, &v),
                        Some(ModeOutput::Feedback(addr, v)) => write_out(addr, &v),
                        None => {}
                    }
                    n
                }
                None => 0,
            }
        })
    }
    fn glSelectBuffer(size: i32, buffer: *mut u32) {
        let addr = buffer as usize;
        with_ctx(|c| {
            let r = c.select_buffer(if buffer.is_null() { size.min(0) } else { size }, addr);
            c.record(r);
        })
    }
    fn glFeedbackBuffer(size: i32, ty: u32, buffer: *mut f32) {
        let addr = buffer as usize;
        with_ctx(|c| {
            let r = c.feedback_buffer(if buffer.is_null() { size.min(0) } else { size }, ty, addr);
            c.record(r);
        })
    }
    fn glInitNames() {
        cmd(|c| c.init_names());
    }
    fn glLoadName(name: u32) {
        cmd(move |c| c.load_name(name));
    }
    fn glPushName(name: u32) {
        cmd(move |c| c.push_name(name));
    }
    fn glPopName() {
        cmd(|c| c.pop_name());
    }
    fn glPassThrough(token: f32) {
        cmd(move |c| c.pass_through(token));
    }
}

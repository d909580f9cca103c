//! Display-list entry points (GL 1.5 section 5.4). `glNewList`, `glEndList`,
//! `glGenLists`, `glDeleteLists` and `glIsList` execute at once even while a list is
//! being compiled; `glCallList`, `glCallLists` and `glListBase` are compiled like any
//! other command (see [`crate::context::Context::command`]).

use std::ffi::c_void;

use super::{call, cmd, cmd0, entry, slice, with_ctx};
use crate::error::GlError;

entry! {
    fn glNewList(list: u32, mode: u32) {
        call(|c| c.new_list(list, mode));
    }
    fn glEndList() {
        call(|c| c.end_list());
    }
    fn glGenLists(range: i32) -> u32 {
        with_ctx(|c| {
            let r = c.gen_lists(range);
            c.record(r).unwrap_or(0)
        })
    }
    fn glDeleteLists(list: u32, range: i32) {
        call(|c| c.delete_lists(list, range));
    }
    fn glIsList(list: u32) -> u8 {
        with_ctx(|c| {
            let r = c.is_list(list);
            c.record(r).map_or(0, u8::from)
        })
    }
    fn glCallList(list: u32) {
        cmd0(move |c| c.call_list(list));
    }
    fn glCallLists(n: i32, ty: u32, lists: *const c_void) {
        if n < 0 {
            return cmd(|_| Err(GlError::InvalidValue));
        }
        let Some(size) = crate::context::call_lists_size(ty) else {
            return cmd(|_| Err(GlError::InvalidEnum));
        };
        // SAFETY: GL requires lists to hold n elements of type ty, n * size bytes (NULL:
        // nothing to read, the call does nothing).
        let bytes = unsafe { slice(lists.cast::<u8>(), n as usize * size) };
        // The offsets are read now (compiled into a list, they are copied); the list base
        // is added when the lists are called.
        match crate::context::call_lists_offsets(ty, bytes) {
            Ok(offsets) => cmd0(move |c| c.call_lists(&offsets)),
            Err(e) => cmd(move |_| Err(e)),
        }
    }
    fn glListBase(base: u32) {
        cmd(move |c| c.list_base(base));
    }
}

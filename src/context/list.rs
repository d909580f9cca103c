//! Display lists (GL 1.5 section 5.4).
//!
//! A GL command is a closure over the [`Context`]: immediate mode runs it at once
//! ([`Context::command`]), and while a list is being compiled the same closure is kept in
//! the list instead (`GL_COMPILE`) or as well (`GL_COMPILE_AND_EXECUTE`). A list is the
//! sequence of the commands it was given, replayed by `glCallList` against whatever the
//! state is then, so it records exactly what immediate mode does. Arguments are captured
//! by value when the command is compiled; commands that read client memory (images,
//! bitmaps, stipples, name arrays) copy it then, unpacked with the pixel store modes of
//! that moment ([`Context::with_unpack`]), as the spec says. Commands the spec executes
//! immediately (queries, client state, `glFlush`, `glGenLists`, ...) never reach
//! [`Context::command`]. Errors of compiled commands are generated when they execute.

use std::collections::HashMap;
use std::sync::Arc;

use super::Context;
use crate::error::{GlError, GlResult};
use crate::gl_enums as gl;
use crate::state::PixelStore;

/// One compiled command.
pub type ListCommand = Arc<dyn Fn(&mut Context) -> GlResult + Send + Sync>;

/// How deep `glCallList` may nest (`GL_MAX_LIST_NESTING`; the spec's minimum).
pub const MAX_LIST_NESTING: u32 = 64;

/// The display lists of a context and the list being compiled.
#[derive(Default)]
pub(crate) struct Lists {
    /// Every list name in use, with its commands (empty for names `glGenLists` reserved).
    lists: HashMap<u32, Arc<[ListCommand]>>,
    /// The list `glNewList` opened.
    compiling: Option<Compiling>,
    /// `GL_LIST_BASE`.
    pub(crate) base: u32,
    /// How many `glCallList`s are executing.
    depth: u32,
}

impl std::fmt::Debug for Lists {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Lists")
            .field("lists", &self.lists.len())
            .field("compiling", &self.compiling.as_ref().map(|c| c.name))
            .field("base", &self.base)
            .finish()
    }
}

struct Compiling {
    name: u32,
    execute: bool,
    commands: Vec<ListCommand>,
}

impl Context {
    /// Runs a GL command, or compiles it into the list being made (and runs it too in
    /// `GL_COMPILE_AND_EXECUTE` mode). Every command the spec allows in display lists
    /// goes through here.
    #[inline]
    pub fn command<F>(&mut self, f: F) -> GlResult
    where
        F: Fn(&mut Context) -> GlResult + Send + Sync + 'static,
    {
        match &mut self.lists.compiling {
            None => f(self),
            Some(c) => {
                let f: ListCommand = Arc::new(f);
                c.commands.push(f.clone());
                if c.execute { f(self) } else { Ok(()) }
            }
        }
    }

    /// Whether a display list is being compiled.
    #[inline]
    pub fn compiling_list(&self) -> bool {
        self.lists.compiling.is_some()
    }

    /// Runs `f` with the unpack pixel store modes set to `store` (a compiled command
    /// replaying client memory it copied under those modes), then restores them.
    pub fn with_unpack<R>(&mut self, store: PixelStore, f: impl FnOnce(&mut Context) -> R) -> R {
        let saved = std::mem::replace(&mut self.unpack, store);
        let r = f(self);
        self.unpack = saved;
        r
    }

    /// `glNewList`: starts compiling list `name`. GL_INVALID_VALUE for name 0,
    /// GL_INVALID_ENUM for a mode other than GL_COMPILE and GL_COMPILE_AND_EXECUTE,
    /// GL_INVALID_OPERATION while a list is being compiled or between glBegin and glEnd.
    pub fn new_list(&mut self, name: u32, mode: u32) -> GlResult {
        self.outside_begin_end()?;
        if name == 0 {
            return Err(GlError::InvalidValue);
        }
        let execute = match mode {
            gl::COMPILE => false,
            gl::COMPILE_AND_EXECUTE => true,
            _ => return Err(GlError::InvalidEnum),
        };
        if self.lists.compiling.is_some() {
            return Err(GlError::InvalidOperation);
        }
        self.lists.compiling = Some(Compiling {
            name,
            execute,
            commands: Vec::new(),
        });
        Ok(())
    }

    /// `glEndList`: the list compiled since `glNewList` replaces any list of that name.
    /// GL_INVALID_OPERATION without a glNewList, or between glBegin and glEnd.
    pub fn end_list(&mut self) -> GlResult {
        self.outside_begin_end()?;
        let c = self
            .lists
            .compiling
            .take()
            .ok_or(GlError::InvalidOperation)?;
        self.lists.lists.insert(c.name, c.commands.into());
        Ok(())
    }

    /// `glCallList`: runs the commands of list `name` in order, errors included, as if
    /// called one by one; nothing for a name that is no list, or nested deeper than
    /// [`MAX_LIST_NESTING`].
    pub fn call_list(&mut self, name: u32) {
        if self.lists.depth >= MAX_LIST_NESTING {
            return;
        }
        let Some(list) = self.lists.lists.get(&name).cloned() else {
            return;
        };
        self.lists.depth += 1;
        for cmd in list.iter() {
            let r = cmd(self);
            self.record(r);
        }
        self.lists.depth -= 1;
    }

    /// `glCallLists`: `glCallList(base + offset)` for each offset, with the list base
    /// of the moment (`glListBase`).
    pub fn call_lists(&mut self, offsets: &[u32]) {
        for &o in offsets {
            self.call_list(self.lists.base.wrapping_add(o));
        }
    }

    /// `glListBase`.
    pub fn list_base(&mut self, base: u32) -> GlResult {
        self.outside_begin_end()?;
        self.lists.base = base;
        Ok(())
    }

    /// `glGenLists`: the first of `range` consecutive unused names, now reserved as
    /// empty lists; 0 for a range of 0 or when no such run exists. GL_INVALID_VALUE for a
    /// negative range.
    pub fn gen_lists(&mut self, range: i32) -> GlResult<u32> {
        self.outside_begin_end()?;
        if range < 0 {
            return Err(GlError::InvalidValue);
        }
        if range == 0 {
            return Ok(0);
        }
        let range = range as u32;
        // The first run after the highest name in use, or, when that would overflow, the
        // first gap that is long enough.
        let start = match self.lists.lists.keys().max() {
            None => Some(1),
            Some(&m) if m.checked_add(range).is_some() => Some(m + 1),
            Some(_) => {
                let mut used: Vec<u32> = self.lists.lists.keys().copied().collect();
                used.sort_unstable();
                let mut next = 1u32;
                let mut found = None;
                for u in used {
                    if u - next >= range {
                        found = Some(next);
                        break;
                    }
                    next = u + 1;
                }
                found
            }
        };
        let Some(start) = start else {
            return Ok(0);
        };
        let empty: Arc<[ListCommand]> = Arc::new([]);
        for n in start..start + range {
            self.lists.lists.insert(n, empty.clone());
        }
        Ok(start)
    }

    /// `glDeleteLists`: frees the names `list .. list + range` (unused ones are
    /// ignored). GL_INVALID_VALUE for a negative range.
    pub fn delete_lists(&mut self, list: u32, range: i32) -> GlResult {
        self.outside_begin_end()?;
        if range < 0 {
            return Err(GlError::InvalidValue);
        }
        let end = list.saturating_add(range as u32);
        if (range as usize) < self.lists.lists.len() {
            for n in list..end {
                self.lists.lists.remove(&n);
            }
        } else {
            self.lists.lists.retain(|&n, _| !(list..end).contains(&n));
        }
        Ok(())
    }

    /// `glIsList`: whether `name` is a display list (made, or reserved by glGenLists).
    pub fn is_list(&mut self, name: u32) -> GlResult<bool> {
        self.outside_begin_end()?;
        Ok(self.lists.lists.contains_key(&name))
    }

    /// The display-list state for glGet: `GL_LIST_INDEX`, `GL_LIST_MODE`,
    /// `GL_LIST_BASE`, `GL_MAX_LIST_NESTING`.
    pub(super) fn query_lists(&self, pname: u32) -> Option<super::get::GetValue> {
        use super::get::GetValue;
        let c = self.lists.compiling.as_ref();
        let v = match pname {
            gl::LIST_INDEX => c.map_or(0, |c| c.name as i64),
            gl::LIST_MODE => c.map_or(0, |c| {
                if c.execute {
                    gl::COMPILE_AND_EXECUTE as i64
                } else {
                    gl::COMPILE as i64
                }
            }),
            gl::LIST_BASE => self.lists.base as i64,
            gl::MAX_LIST_NESTING => MAX_LIST_NESTING as i64,
            _ => return None,
        };
        Some(GetValue::Int(vec![v]))
    }
}

/// The list offsets of a `glCallLists` array of `n` elements of type `ty` (GL 1.5
/// section 5.4: each element, or for `GL_2_BYTES` .. `GL_4_BYTES` each group of bytes
/// read as a big-endian number). GL_INVALID_ENUM for another type; `data` must hold
/// `n * call_lists_size(ty)` bytes.
pub fn call_lists_offsets(ty: u32, data: &[u8]) -> GlResult<Vec<u32>> {
    let size = call_lists_size(ty).ok_or(GlError::InvalidEnum)?;
    Ok(data
        .chunks_exact(size)
        .map(|b| match ty {
            gl::BYTE => b[0] as i8 as i32 as u32,
            gl::UNSIGNED_BYTE => b[0] as u32,
            gl::SHORT => i16::from_ne_bytes([b[0], b[1]]) as i32 as u32,
            gl::UNSIGNED_SHORT => u16::from_ne_bytes([b[0], b[1]]) as u32,
            gl::INT | gl::UNSIGNED_INT => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
            gl::FLOAT => f32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as i64 as u32,
            // GL_2_BYTES, GL_3_BYTES, GL_4_BYTES: big-endian groups.
            _ => b.iter().fold(0u32, |acc, &x| (acc << 8) | x as u32),
        })
        .collect())
}

/// The bytes one `glCallLists` element of type `ty` takes, or None for a bad type.
pub fn call_lists_size(ty: u32) -> Option<usize> {
    Some(match ty {
        gl::BYTE | gl::UNSIGNED_BYTE => 1,
        gl::SHORT | gl::UNSIGNED_SHORT | gl::_2_BYTES => 2,
        gl::_3_BYTES => 3,
        gl::INT | gl::UNSIGNED_INT | gl::FLOAT | gl::_4_BYTES => 4,
        _ => return None,
    })
}

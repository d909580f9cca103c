//! GLUT's font entry points (`glutBitmapCharacter` ... `glutStrokeString`) and the font
//! handles, with the GLUT entry points' (`super::glut`) rules and messages.
//!
//! The handles: on Unix, freeglut's and GLUT's headers define `GLUT_BITMAP_8_BY_13` and the
//! others as the addresses of extern data (`(void *) &glutBitmap8By13`), so softgl exports
//! those nine symbols and knows a font by its address. They are 8 bytes, as freeglut
//! 3.4's (`void *`), so a program linked against the system's freeglut (whose executable
//! may hold copies of them, through copy relocations) runs on softgl's with no complaint
//! from the loader; softgl reads their addresses through the dynamic symbol table (see
//! [`resolved`]), so it knows the program's copies too.

use std::ffi::{CStr, c_int, c_uchar, c_void};

use super::glut::{require_init, stroke_font_draw_join_dots, warn};
use super::{cmd, entry};
use crate::glut::fonts::{self, Bitmap, BitmapFont, Stroke, StrokeFont};

/// A font handle's storage: 8 bytes, as freeglut's `void *glutBitmap8By13`. Its content
/// (the Windows headers' number for the font) is not used; only its address is.
#[repr(transparent)]
pub struct FontHandle(usize);

macro_rules! handles {
    ($($name:ident = $value:expr;)*) => {$(
        #[doc = concat!("`", stringify!($name), "`: its address is a GLUT font handle.")]
        #[unsafe(no_mangle)]
        pub static $name: FontHandle = FontHandle($value);
    )*};
}

handles! {
    glutStrokeRoman = 0;
    glutStrokeMonoRoman = 1;
    glutBitmap9By15 = 2;
    glutBitmap8By13 = 3;
    glutBitmapTimesRoman10 = 4;
    glutBitmapTimesRoman24 = 5;
    glutBitmapHelvetica10 = 6;
    glutBitmapHelvetica12 = 7;
    glutBitmapHelvetica18 = 8;
}

/// The address a symbol has for the program: where a program's executable holds a copy
/// of one of the handles (a copy relocation), the dynamic linker resolves the name to the
/// copy, and that is the address the program passes. Looked up once per handle.
fn resolved(name: &'static CStr, ours: &'static FontHandle) -> [usize; 2] {
    // SAFETY: dlsym with RTLD_DEFAULT and a NUL-terminated name only reads the loaded
    // objects' symbol tables; the result is used as a number, never dereferenced.
    let found = unsafe { libc::dlsym(libc::RTLD_DEFAULT, name.as_ptr()) } as usize;
    [ours as *const FontHandle as usize, found]
}

/// The nine handles' addresses (ours and the program's), computed once.
fn addresses() -> &'static [[usize; 2]; 9] {
    static ADDRESSES: std::sync::OnceLock<[[usize; 2]; 9]> = std::sync::OnceLock::new();
    ADDRESSES.get_or_init(|| {
        [
            resolved(c"glutStrokeRoman", &glutStrokeRoman),
            resolved(c"glutStrokeMonoRoman", &glutStrokeMonoRoman),
            resolved(c"glutBitmap9By15", &glutBitmap9By15),
            resolved(c"glutBitmap8By13", &glutBitmap8By13),
            resolved(c"glutBitmapTimesRoman10", &glutBitmapTimesRoman10),
            resolved(c"glutBitmapTimesRoman24", &glutBitmapTimesRoman24),
            resolved(c"glutBitmapHelvetica10", &glutBitmapHelvetica10),
            resolved(c"glutBitmapHelvetica12", &glutBitmapHelvetica12),
            resolved(c"glutBitmapHelvetica18", &glutBitmapHelvetica18),
        ]
    })
}

/// Which handle `font` is (the Windows numbering: 0 and 1 stroke, 2..=8 bitmap).
fn handle_index(font: *const c_void) -> Option<usize> {
    let p = font as usize;
    if p == 0 {
        return None;
    }
    addresses().iter().position(|a| a.contains(&p))
}

/// The bitmap font a handle names.
fn bitmap_font(font: *const c_void) -> Option<&'static BitmapFont> {
    let f = match handle_index(font)? {
        2 => Bitmap::Fixed9By15,
        3 => Bitmap::Fixed8By13,
        4 => Bitmap::TimesRoman10,
        5 => Bitmap::TimesRoman24,
        6 => Bitmap::Helvetica10,
        7 => Bitmap::Helvetica12,
        8 => Bitmap::Helvetica18,
        _ => return None,
    };
    Some(f.font())
}

/// The stroke font a handle names.
fn stroke_font(font: *const c_void) -> Option<&'static StrokeFont> {
    let f = match handle_index(font)? {
        0 => Stroke::Roman,
        1 => Stroke::MonoRoman,
        _ => return None,
    };
    Some(f.font())
}

/// freeglut's warning for a handle that is not a bitmap font (it prints the pointer's
/// low 32 bits, `%08x`).
fn bitmap_or_warn(name: &str, font: *const c_void) -> Option<&'static BitmapFont> {
    let f = bitmap_font(font);
    if f.is_none() {
        warn(&format!(
            "{name}: bitmap font 0x{:08x} not found. Make sure you're not passing a stroke font.",
            font as usize as u32
        ));
    }
    f
}

/// freeglut's warning for a handle that is not a stroke font.
fn stroke_or_warn(name: &str, font: *const c_void) -> Option<&'static StrokeFont> {
    let f = stroke_font(font);
    if f.is_none() {
        warn(&format!(
            "{name}: stroke font 0x{:08x} not found. Make sure you're not passing a bitmap font.",
            font as usize as u32
        ));
    }
    f
}

/// A C string's bytes (empty for NULL).
fn bytes(s: *const c_uchar) -> Vec<u8> {
    if s.is_null() {
        return Vec::new();
    }
    // SAFETY: GLUT requires a NUL-terminated string; NULL was handled above.
    unsafe { CStr::from_ptr(s.cast()) }.to_bytes().to_vec()
}

entry! {
    fn glutBitmapCharacter(font: *const c_void, character: c_int) {
        require_init("glutBitmapCharacter");
        let Some(f) = bitmap_or_warn("glutBitmapCharacter", font) else { return };
        cmd(move |c| fonts::bitmap_character(c, f, character));
    }
    fn glutBitmapString(font: *const c_void, string: *const c_uchar) {
        require_init("glutBitmapString");
        let Some(f) = bitmap_or_warn("glutBitmapString", font) else { return };
        let text = bytes(string);
        if !text.is_empty() {
            cmd(move |c| fonts::bitmap_string(c, f, &text));
        }
    }
    fn glutBitmapWidth(font: *const c_void, character: c_int) -> c_int {
        require_init("glutBitmapWidth");
        // freeglut checks the character before the font.
        if !(1..256).contains(&character) {
            return 0;
        }
        bitmap_or_warn("glutBitmapWidth", font).map_or(0, |f| f.width(character))
    }
    fn glutBitmapLength(font: *const c_void, string: *const c_uchar) -> c_int {
        require_init("glutBitmapLength");
        bitmap_or_warn("glutBitmapLength", font).map_or(0, |f| f.length(&bytes(string)))
    }
    fn glutBitmapHeight(font: *const c_void) -> c_int {
        require_init("glutBitmapHeight");
        bitmap_or_warn("glutBitmapHeight", font).map_or(0, |f| f.height)
    }
    fn glutStrokeCharacter(font: *const c_void, character: c_int) {
        require_init("glutStrokeCharacter");
        let Some(f) = stroke_or_warn("glutStrokeCharacter", font) else { return };
        // Read now, as freeglut does: a display list keeps the points or not.
        let dots = stroke_font_draw_join_dots();
        cmd(move |c| fonts::stroke_character(c, f, character, dots));
    }
    fn glutStrokeString(font: *const c_void, string: *const c_uchar) {
        require_init("glutStrokeString");
        let Some(f) = stroke_or_warn("glutStrokeString", font) else { return };
        let text = bytes(string);
        if !text.is_empty() {
            cmd(move |c| fonts::stroke_string(c, f, &text));
        }
    }
    fn glutStrokeWidthf(font: *const c_void, character: c_int) -> f32 {
        require_init("glutStrokeWidth");
        stroke_or_warn("glutStrokeWidth", font).map_or(0.0, |f| f.width_f(character))
    }
    fn glutStrokeWidth(font: *const c_void, character: c_int) -> c_int {
        require_init("glutStrokeWidth");
        // freeglut: (int)(glutStrokeWidthf(...) + 0.5f), a bad font warning once.
        (glutStrokeWidthf(font, character) + 0.5) as c_int
    }
    fn glutStrokeLengthf(font: *const c_void, string: *const c_uchar) -> f32 {
        require_init("glutStrokeLength");
        stroke_or_warn("glutStrokeLength", font).map_or(0.0, |f| f.length_f(&bytes(string)))
    }
    fn glutStrokeLength(font: *const c_void, string: *const c_uchar) -> c_int {
        require_init("glutStrokeLength");
        (glutStrokeLengthf(font, string) + 0.5) as c_int
    }
    fn glutStrokeHeight(font: *const c_void) -> f32 {
        require_init("glutStrokeHeight");
        stroke_or_warn("glutStrokeHeight", font).map_or(0.0, |f| f.height)
    }
}

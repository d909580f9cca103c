//! Window-system input as GLUT sees it, from either source: a real window
//! ([`super::backend::Backend`]) or a `SOFTGL_EVENTS` script ([`super::script`]).
//! Coordinates are window pixels with the origin at the top left, as GLUT reports them.

/// `GLUT_ACTIVE_SHIFT`
pub const ACTIVE_SHIFT: i32 = 1;
/// `GLUT_ACTIVE_CTRL`
pub const ACTIVE_CTRL: i32 = 2;
/// `GLUT_ACTIVE_ALT`
pub const ACTIVE_ALT: i32 = 4;

/// GLUT's special key codes (`GLUT_KEY_*`, freeglut 3 values).
#[allow(missing_docs)]
pub mod special {
    pub const F1: i32 = 1;
    pub const F12: i32 = 12;
    pub const LEFT: i32 = 100;
    pub const UP: i32 = 101;
    pub const RIGHT: i32 = 102;
    pub const DOWN: i32 = 103;
    pub const PAGE_UP: i32 = 104;
    pub const PAGE_DOWN: i32 = 105;
    pub const HOME: i32 = 106;
    pub const END: i32 = 107;
    pub const INSERT: i32 = 108;
    pub const NUM_LOCK: i32 = 0x6D;
    pub const BEGIN: i32 = 0x6E;
    pub const DELETE: i32 = 0x6F;
    pub const SHIFT_L: i32 = 0x70;
    pub const SHIFT_R: i32 = 0x71;
    pub const CTRL_L: i32 = 0x72;
    pub const CTRL_R: i32 = 0x73;
    pub const ALT_L: i32 = 0x74;
    pub const ALT_R: i32 = 0x75;
}

/// `GLUT_LEFT_BUTTON`
pub const LEFT_BUTTON: i32 = 0;
/// `GLUT_MIDDLE_BUTTON`
pub const MIDDLE_BUTTON: i32 = 1;
/// `GLUT_RIGHT_BUTTON`
pub const RIGHT_BUTTON: i32 = 2;
/// The wheel turned up (away from the user), as freeglut reports it without a wheel callback.
pub const WHEEL_UP_BUTTON: i32 = 3;
/// The wheel turned down.
pub const WHEEL_DOWN_BUTTON: i32 = 4;

/// A key: a character for the keyboard callback, or a special key code.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Key {
    /// A character as X's `XLookupString` gives it: shift applied (`'A'`), control applied
    /// (`ctrl+a` is 1), Enter 13, Tab 9, Backspace 8, Escape 27, Delete 127, space 32.
    Char(u8),
    /// A special key (`special::*`): function, arrow, page, home/end, insert, and the
    /// modifier keys themselves, which freeglut 3 reports as special keys.
    Special(i32),
}

/// What happened.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Input {
    /// A key went down (`repeat`: by auto-repeat) or up. `x`, `y`: the pointer.
    Key {
        /// Which key.
        key: Key,
        /// Pressed (true) or released.
        down: bool,
        /// An auto-repeated press (or its release).
        repeat: bool,
        /// Pointer x.
        x: i32,
        /// Pointer y.
        y: i32,
    },
    /// A mouse button (0 left, 1 middle, 2 right, 5.. others) went down or up.
    Button {
        /// GLUT button number.
        button: i32,
        /// Pressed (true) or released.
        down: bool,
        /// Pointer x.
        x: i32,
        /// Pointer y.
        y: i32,
    },
    /// The wheel turned by `clicks` (positive: up, away from the user) on `axis`
    /// (0 vertical, 1 horizontal).
    Wheel {
        /// 0 vertical, 1 horizontal.
        axis: i32,
        /// Whole clicks, signed.
        clicks: i32,
        /// Pointer x.
        x: i32,
        /// Pointer y.
        y: i32,
    },
    /// The pointer moved to (x, y) (motion if a button is held, passive motion otherwise:
    /// GLUT's state decides).
    Move {
        /// Pointer x.
        x: i32,
        /// Pointer y.
        y: i32,
    },
    /// The pointer entered (true) or left the window.
    Entry(bool),
    /// The window's size changed (by the user or the window manager).
    Resized {
        /// New width.
        width: i32,
        /// New height.
        height: i32,
    },
    /// The window moved on the screen.
    Moved {
        /// New x.
        x: i32,
        /// New y.
        y: i32,
    },
    /// The window must be drawn again (exposed).
    Expose,
    /// The window became visible (true) or hidden / fully covered.
    Visible(bool),
    /// The user asked to close the window (the window manager's close button).
    CloseRequested,
}

/// One input event for one window, with the modifiers held when it happened
/// (`ACTIVE_*` bits, before the event: a Shift key's own press has no Shift).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Event {
    /// GLUT window id.
    pub window: i32,
    /// What happened.
    pub input: Input,
    /// `ACTIVE_SHIFT | ACTIVE_CTRL | ACTIVE_ALT` bits.
    pub modifiers: i32,
}

/// `glutSetCursor` shapes (`GLUT_CURSOR_*` values).
#[allow(missing_docs)]
pub mod cursor {
    pub const RIGHT_ARROW: i32 = 0;
    pub const LEFT_ARROW: i32 = 1;
    pub const INFO: i32 = 2;
    pub const DESTROY: i32 = 3;
    pub const HELP: i32 = 4;
    pub const CYCLE: i32 = 5;
    pub const SPRAY: i32 = 6;
    pub const WAIT: i32 = 7;
    pub const TEXT: i32 = 8;
    pub const CROSSHAIR: i32 = 9;
    pub const UP_DOWN: i32 = 10;
    pub const LEFT_RIGHT: i32 = 11;
    pub const TOP_SIDE: i32 = 12;
    pub const BOTTOM_SIDE: i32 = 13;
    pub const LEFT_SIDE: i32 = 14;
    pub const RIGHT_SIDE: i32 = 15;
    pub const TOP_LEFT_CORNER: i32 = 16;
    pub const TOP_RIGHT_CORNER: i32 = 17;
    pub const BOTTOM_RIGHT_CORNER: i32 = 18;
    pub const BOTTOM_LEFT_CORNER: i32 = 19;
    pub const INHERIT: i32 = 100;
    pub const NONE: i32 = 101;
    pub const FULL_CROSSHAIR: i32 = 102;
}

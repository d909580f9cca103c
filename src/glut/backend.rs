//! The window system as GLUT's main loop uses it. Headless runs have no backend; with the
//! `window` cargo feature (on by default), [`super::window::open`] gives one for X11 or
//! Wayland when a display can be opened.
//!
//! The backend knows nothing of GL or of GLUT's callbacks: it opens windows, shows pixels
//! and reports [`Event`]s. Window ids are GLUT's.

use std::time::Duration;

use super::event::Event;

/// What a new window looks like.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct WindowSpec {
    /// Title (also the icon title).
    pub title: String,
    /// Position of the top-left corner on the screen; None lets the window manager choose
    /// (`glutInitWindowPosition` with negative values, GLUT's default).
    pub position: Option<(i32, i32)>,
    /// Size of the drawing area in pixels.
    pub size: (i32, i32),
}

/// A window system.
pub trait Backend {
    /// Opens a top-level window, shown at once (GLUT maps windows when created).
    fn create_window(&mut self, id: i32, spec: &WindowSpec) -> Result<(), String>;
    /// Closes a window; its events stop.
    fn destroy_window(&mut self, id: i32);
    /// `glutSetWindowTitle`.
    fn set_title(&mut self, id: i32, title: &str);
    /// `glutReshapeWindow`: asks for a new drawing-area size (a `Resized` event follows
    /// when the window system grants it).
    fn request_size(&mut self, id: i32, width: i32, height: i32);
    /// `glutPositionWindow`.
    fn set_position(&mut self, id: i32, x: i32, y: i32);
    /// `glutFullScreen` (true) / leaving it (`glutLeaveFullScreen`, false).
    fn set_fullscreen(&mut self, id: i32, on: bool);
    /// `glutShowWindow` (true) / `glutHideWindow` (false).
    fn set_visible(&mut self, id: i32, visible: bool);
    /// `glutIconifyWindow`.
    fn iconify(&mut self, id: i32);
    /// `glutSetCursor` (a `super::event::cursor` value).
    fn set_cursor(&mut self, id: i32, cursor: i32);
    /// `glutWarpPointer` (window coordinates, origin top left).
    fn warp_pointer(&mut self, id: i32, x: i32, y: i32);
    /// Shows a frame: `pixels` holds `width * height` values `0x00RRGGBB`, top row first.
    /// A size other than the window's current one is drawn at the top left (what is left
    /// over is black).
    fn present(&mut self, id: i32, width: i32, height: i32, pixels: &[u32]);
    /// Appends the events that have arrived to `out`. Waits until at least one has, or
    /// until `timeout` (None: no limit; zero: does not wait).
    fn poll(&mut self, timeout: Option<Duration>, out: &mut Vec<Event>);
    /// The screen's size in pixels, and in millimetres.
    fn screen_size(&self) -> ((i32, i32), (i32, i32));
}

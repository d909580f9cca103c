//! GLUT in safe Rust: windows, display modes, the main loop's decisions, frame counting
//! and headless capture. The C layer (`ffi/glut.rs`) owns the callbacks (C function
//! pointers) and calls them; this module decides *what* happens next ([`Glut::next_action`]),
//! so the loop itself holds no borrow while user code runs.
//!
//! Backends: this issue has the headless one only; a window backend plugs in at
//! [`Glut::present`] and as a source of events in [`Glut::next_action`].

pub mod shapes;

use std::path::PathBuf;
use std::time::Instant;

use crate::context::{Context, ContextConfig};

/// `GLUT_DOUBLE`
pub const GLUT_DOUBLE: u32 = 0x0002;
/// `GLUT_INDEX`
pub const GLUT_INDEX: u32 = 0x0001;
/// `GLUT_ACCUM`
pub const GLUT_ACCUM: u32 = 0x0004;
/// `GLUT_ALPHA`
pub const GLUT_ALPHA: u32 = 0x0008;
/// `GLUT_DEPTH`
pub const GLUT_DEPTH: u32 = 0x0010;
/// `GLUT_STENCIL`
pub const GLUT_STENCIL: u32 = 0x0020;
/// `GLUT_MULTISAMPLE`
pub const GLUT_MULTISAMPLE: u32 = 0x0080;
/// `GLUT_STEREO`
pub const GLUT_STEREO: u32 = 0x0100;

/// glutGet state names (freeglut_std.h / freeglut_ext.h values).
#[allow(missing_docs)]
pub mod get {
    pub const WINDOW_X: u32 = 0x0064;
    pub const WINDOW_Y: u32 = 0x0065;
    pub const WINDOW_WIDTH: u32 = 0x0066;
    pub const WINDOW_HEIGHT: u32 = 0x0067;
    pub const WINDOW_BUFFER_SIZE: u32 = 0x0068;
    pub const WINDOW_STENCIL_SIZE: u32 = 0x0069;
    pub const WINDOW_DEPTH_SIZE: u32 = 0x006A;
    pub const WINDOW_RED_SIZE: u32 = 0x006B;
    pub const WINDOW_GREEN_SIZE: u32 = 0x006C;
    pub const WINDOW_BLUE_SIZE: u32 = 0x006D;
    pub const WINDOW_ALPHA_SIZE: u32 = 0x006E;
    pub const WINDOW_ACCUM_RED_SIZE: u32 = 0x006F;
    pub const WINDOW_ACCUM_ALPHA_SIZE: u32 = 0x0072;
    pub const WINDOW_DOUBLEBUFFER: u32 = 0x0073;
    pub const WINDOW_RGBA: u32 = 0x0074;
    pub const WINDOW_PARENT: u32 = 0x0075;
    pub const WINDOW_NUM_CHILDREN: u32 = 0x0076;
    pub const WINDOW_COLORMAP_SIZE: u32 = 0x0077;
    pub const WINDOW_NUM_SAMPLES: u32 = 0x0078;
    pub const WINDOW_STEREO: u32 = 0x0079;
    pub const WINDOW_CURSOR: u32 = 0x007A;
    pub const WINDOW_FORMAT_ID: u32 = 0x007B;
    pub const INIT_STATE: u32 = 0x007C;
    pub const WINDOW_SRGB: u32 = 0x007D;
    pub const SCREEN_WIDTH: u32 = 0x00C8;
    pub const SCREEN_HEIGHT: u32 = 0x00C9;
    pub const SCREEN_WIDTH_MM: u32 = 0x00CA;
    pub const SCREEN_HEIGHT_MM: u32 = 0x00CB;
    pub const MENU_NUM_ITEMS: u32 = 0x012C;
    pub const DISPLAY_MODE_POSSIBLE: u32 = 0x0190;
    pub const INIT_WINDOW_X: u32 = 0x01F4;
    pub const INIT_WINDOW_Y: u32 = 0x01F5;
    pub const INIT_WINDOW_WIDTH: u32 = 0x01F6;
    pub const INIT_WINDOW_HEIGHT: u32 = 0x01F7;
    pub const INIT_DISPLAY_MODE: u32 = 0x01F8;
    pub const WINDOW_BORDER_WIDTH: u32 = 0x01FA;
    pub const WINDOW_HEADER_HEIGHT: u32 = 0x01FB;
    pub const VERSION: u32 = 0x01FC;
    pub const FULL_SCREEN: u32 = 0x01FF;
    pub const ELAPSED_TIME: u32 = 0x02BC;
}

/// The screen size reported headless.
pub const HEADLESS_SCREEN: (i32, i32) = (1920, 1080);

/// What counts as the end of a frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FrameEnd {
    /// `glutSwapBuffers` (frames of double-buffered windows).
    Swap,
    /// `glFlush` or `glFinish` (frames of single-buffered windows).
    Flush,
}

/// Where and which frame to capture, from `SOFTGL_CAPTURE` / `SOFTGL_CAPTURE_FRAME`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Capture {
    /// Output path (`.png` or `.ppm`).
    pub path: PathBuf,
    /// Frame number, from 1.
    pub frame: u64,
    /// Whether the path was given (otherwise it is the default `<program>.png`).
    pub explicit: bool,
}

impl Capture {
    /// Reads the environment. `program` names the default output file. An unparsable
    /// frame number is an error message.
    pub fn from_env(program: &str) -> Result<Capture, String> {
        let frame = match std::env::var("SOFTGL_CAPTURE_FRAME") {
            Ok(s) => match s.trim().parse::<u64>() {
                Ok(n) if n >= 1 => n,
                _ => {
                    return Err(format!(
                        "SOFTGL_CAPTURE_FRAME must be a frame number from 1, not '{s}'"
                    ));
                }
            },
            Err(_) => 1,
        };
        Ok(match std::env::var_os("SOFTGL_CAPTURE") {
            Some(p) if !p.is_empty() => Capture {
                path: PathBuf::from(p),
                frame,
                explicit: true,
            },
            _ => Capture {
                path: PathBuf::from(format!("{program}.png")),
                frame,
                explicit: false,
            },
        })
    }
}

/// One GLUT window. `ctx` is None while the window is current: the current context then
/// lives with the caller (the C layer keeps it thread-local).
pub struct Window<W> {
    /// Window id, from 1.
    pub id: i32,
    /// Title.
    pub title: String,
    /// Position (x, y) on the screen.
    pub pos: (i32, i32),
    /// Size in pixels.
    pub size: (i32, i32),
    /// Display mode bits.
    pub mode: u32,
    /// The user's callbacks.
    pub callbacks: W,
    /// The GL context, when not current.
    pub ctx: Option<Context>,
    /// A redisplay is pending.
    pub needs_display: bool,
    /// A reshape is pending (set at creation, as GLUT calls reshape before the first display).
    pub needs_reshape: bool,
}

/// What the main loop should do next.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    /// Make `window` current and call its reshape callback (or the default reshape,
    /// `glViewport(0, 0, w, h)`).
    Reshape {
        /// Window id.
        window: i32,
        /// New width.
        width: i32,
        /// New height.
        height: i32,
    },
    /// Make `window` current and call its display callback.
    Display {
        /// Window id.
        window: i32,
    },
    /// Call the idle callback.
    Idle,
    /// Nothing can happen any more (headless, no pending work, no idle callback).
    Stall,
}

/// Per-window callbacks as far as the main loop needs to know them.
pub trait WindowCallbacks: Default {
    /// A display callback is registered.
    fn has_display(&self) -> bool;
}

/// GLUT's state.
pub struct Glut<W> {
    /// glutInit was called.
    pub initialized: bool,
    /// The program name (from `argv[0]`), for messages and the default capture file.
    pub program: String,
    /// glutInitWindowPosition.
    pub init_pos: (i32, i32),
    /// glutInitWindowSize.
    pub init_size: (i32, i32),
    /// glutInitDisplayMode.
    pub init_mode: u32,
    /// Windows by id - 1 (None once destroyed).
    pub windows: Vec<Option<Window<W>>>,
    /// The current window id (0: none).
    pub current: i32,
    /// Frames ended so far.
    pub frames: u64,
    /// What to capture, once known (at glutInit).
    pub capture: Option<Capture>,
    /// The clock's start (glutInit).
    pub start: Instant,
    /// The idle callback is set.
    pub has_idle: bool,
    /// Idle calls since the last frame (a headless run whose idle callback never draws
    /// would spin forever; it is stopped with a message).
    pub idle_without_frame: u64,
    /// Display calls since the last frame (likewise, for a display callback that posts
    /// redisplays but never swaps or flushes).
    pub displays_without_frame: u64,
}

/// Idle calls without a frame after which a headless run gives up.
pub const MAX_IDLE_WITHOUT_FRAME: u64 = 1_000_000;
/// Display calls without a frame after which a headless run gives up.
pub const MAX_DISPLAYS_WITHOUT_FRAME: u64 = 10_000;

impl<W: WindowCallbacks> Default for Glut<W> {
    fn default() -> Self {
        Glut {
            initialized: false,
            program: "softgl".to_string(),
            init_pos: (-1, -1),
            init_size: (300, 300),
            init_mode: 0,
            windows: Vec::new(),
            current: 0,
            frames: 0,
            capture: None,
            start: Instant::now(),
            has_idle: false,
            idle_without_frame: 0,
            displays_without_frame: 0,
        }
    }
}

impl<W: WindowCallbacks> Glut<W> {
    /// `glutInit`: records the program name from `argv[0]` and reads the capture settings.
    pub fn init(&mut self, argv0: Option<&str>) -> Result<(), String> {
        if let Some(a) = argv0 {
            let base = a.rsplit(['/', '\\']).next().unwrap_or(a);
            let base = base.strip_suffix(".exe").unwrap_or(base);
            if !base.is_empty() {
                self.program = base.to_string();
            }
        }
        self.initialized = true;
        self.start = Instant::now();
        self.capture = Some(Capture::from_env(&self.program)?);
        Ok(())
    }

    /// `glutCreateWindow`: a new window with the init size, position and mode, whose
    /// context is returned to be made current. Returns (id, context).
    pub fn create_window(&mut self, title: &str) -> (i32, Context) {
        let id = self.windows.len() as i32 + 1;
        let (w, h) = (self.init_size.0.max(1), self.init_size.1.max(1));
        let mode = self.init_mode;
        let cfg = ContextConfig {
            width: w as u32,
            height: h as u32,
            depth: mode & GLUT_DEPTH != 0,
            double_buffered: mode & GLUT_DOUBLE != 0,
            alpha: mode & GLUT_ALPHA != 0,
        };
        self.windows.push(Some(Window {
            id,
            title: title.to_string(),
            pos: (self.init_pos.0.max(0), self.init_pos.1.max(0)),
            size: (w, h),
            mode,
            callbacks: W::default(),
            ctx: None,
            needs_display: true,
            needs_reshape: true,
        }));
        (id, Context::new(cfg))
    }

    /// The window with this id.
    pub fn window(&self, id: i32) -> Option<&Window<W>> {
        self.windows.get((id as usize).wrapping_sub(1))?.as_ref()
    }

    /// The window with this id, for changing it.
    pub fn window_mut(&mut self, id: i32) -> Option<&mut Window<W>> {
        self.windows
            .get_mut((id as usize).wrapping_sub(1))?
            .as_mut()
    }

    /// The current window.
    pub fn current_window(&self) -> Option<&Window<W>> {
        self.window(self.current)
    }

    /// The current window, for changing it.
    pub fn current_window_mut(&mut self) -> Option<&mut Window<W>> {
        let id = self.current;
        self.window_mut(id)
    }

    /// `glutPostRedisplay` for the current window (several posts make one redisplay).
    pub fn post_redisplay(&mut self) {
        if let Some(w) = self.current_window_mut() {
            w.needs_display = true;
        }
    }

    /// The main loop's next step.
    pub fn next_action(&mut self) -> Action {
        for w in self.windows.iter_mut().flatten() {
            if w.needs_reshape {
                w.needs_reshape = false;
                return Action::Reshape {
                    window: w.id,
                    width: w.size.0,
                    height: w.size.1,
                };
            }
        }
        if self.displays_without_frame < MAX_DISPLAYS_WITHOUT_FRAME {
            for w in self.windows.iter_mut().flatten() {
                if w.needs_display && w.callbacks.has_display() {
                    w.needs_display = false;
                    self.displays_without_frame += 1;
                    return Action::Display { window: w.id };
                }
            }
        } else {
            return Action::Stall;
        }
        if self.has_idle {
            self.idle_without_frame += 1;
            if self.idle_without_frame <= MAX_IDLE_WITHOUT_FRAME {
                return Action::Idle;
            }
        }
        Action::Stall
    }

    /// A frame may have ended (`glutSwapBuffers`, `glFlush`, `glFinish` in the current
    /// window). Returns the capture to write now, if this is the frame to capture.
    pub fn frame_end(&mut self, kind: FrameEnd) -> Option<Capture> {
        let double = self
            .current_window()
            .is_some_and(|w| w.mode & GLUT_DOUBLE != 0);
        let counts = match kind {
            FrameEnd::Swap => double,
            FrameEnd::Flush => !double,
        };
        if !counts {
            return None;
        }
        self.frames += 1;
        self.idle_without_frame = 0;
        self.displays_without_frame = 0;
        match &self.capture {
            Some(c) if c.frame == self.frames => Some(c.clone()),
            _ => None,
        }
    }

    /// Shows a finished frame (headless: nothing to show).
    pub fn present(&mut self, _ctx: &Context) {}

    /// `glutGet` for state not needing the GL context. Unknown names give -1 (as freeglut,
    /// which also warns).
    pub fn get(&self, what: u32) -> Option<i32> {
        let w = self.current_window();
        let mode = w.map_or(self.init_mode, |w| w.mode);
        let bit = |b: u32| i32::from(mode & b != 0);
        let wv = |f: fn(&Window<W>) -> i32| w.map_or(0, f);
        Some(match what {
            get::WINDOW_X => wv(|w| w.pos.0),
            get::WINDOW_Y => wv(|w| w.pos.1),
            get::WINDOW_WIDTH => wv(|w| w.size.0),
            get::WINDOW_HEIGHT => wv(|w| w.size.1),
            get::WINDOW_BUFFER_SIZE => {
                if w.is_none() {
                    0
                } else if mode & GLUT_ALPHA != 0 {
                    32
                } else {
                    24
                }
            }
            get::WINDOW_STENCIL_SIZE => 0,
            get::WINDOW_DEPTH_SIZE => {
                if w.is_some() && mode & GLUT_DEPTH != 0 {
                    24
                } else {
                    0
                }
            }
            get::WINDOW_RED_SIZE | get::WINDOW_GREEN_SIZE | get::WINDOW_BLUE_SIZE => {
                if w.is_some() { 8 } else { 0 }
            }
            get::WINDOW_ALPHA_SIZE => {
                if w.is_some() && mode & GLUT_ALPHA != 0 {
                    8
                } else {
                    0
                }
            }
            get::WINDOW_ACCUM_RED_SIZE..=get::WINDOW_ACCUM_ALPHA_SIZE => 0,
            get::WINDOW_DOUBLEBUFFER => {
                if w.is_some() {
                    bit(GLUT_DOUBLE)
                } else {
                    0
                }
            }
            get::WINDOW_RGBA => i32::from(w.is_some()),
            get::WINDOW_PARENT | get::WINDOW_NUM_CHILDREN | get::WINDOW_COLORMAP_SIZE => 0,
            get::WINDOW_NUM_SAMPLES
            | get::WINDOW_STEREO
            | get::WINDOW_CURSOR
            | get::WINDOW_FORMAT_ID => 0,
            get::WINDOW_SRGB => 0,
            get::INIT_STATE => i32::from(self.initialized),
            get::SCREEN_WIDTH => HEADLESS_SCREEN.0,
            get::SCREEN_HEIGHT => HEADLESS_SCREEN.1,
            get::SCREEN_WIDTH_MM => HEADLESS_SCREEN.0 * 254 / 960,
            get::SCREEN_HEIGHT_MM => HEADLESS_SCREEN.1 * 254 / 960,
            get::MENU_NUM_ITEMS => 0,
            get::DISPLAY_MODE_POSSIBLE => i32::from(
                mode & (GLUT_INDEX | GLUT_STENCIL | GLUT_ACCUM | GLUT_STEREO | GLUT_MULTISAMPLE)
                    == 0,
            ),
            get::INIT_WINDOW_X => self.init_pos.0,
            get::INIT_WINDOW_Y => self.init_pos.1,
            get::INIT_WINDOW_WIDTH => self.init_size.0,
            get::INIT_WINDOW_HEIGHT => self.init_size.1,
            get::INIT_DISPLAY_MODE => self.init_mode as i32,
            get::WINDOW_BORDER_WIDTH | get::WINDOW_HEADER_HEIGHT | get::FULL_SCREEN => 0,
            get::VERSION => 30400,
            get::ELAPSED_TIME => self.start.elapsed().as_millis().min(i32::MAX as u128) as i32,
            _ => return None,
        })
    }
}

/// Draws shape batches with immediate-mode calls (normal, then vertex, per vertex).
pub fn draw_batches(ctx: &mut Context, batches: &[shapes::Batch]) -> crate::GlResult {
    for b in batches {
        ctx.begin(b.mode)?;
        for (v, n) in b.vertices.iter().zip(&b.normals) {
            ctx.normal3f(n[0], n[1], n[2]);
            ctx.vertex3f(v[0], v[1], v[2]);
        }
        ctx.end()?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Default)]
    struct Cb(bool);
    impl WindowCallbacks for Cb {
        fn has_display(&self) -> bool {
            self.0
        }
    }

    #[test]
    fn main_loop_reshapes_then_displays_then_stalls() {
        let mut g: Glut<Cb> = Glut::default();
        g.init_size = (200, 100);
        let (id, _ctx) = g.create_window("t");
        g.current = id;
        g.window_mut(id).unwrap().callbacks.0 = true;
        assert_eq!(
            g.next_action(),
            Action::Reshape {
                window: id,
                width: 200,
                height: 100
            }
        );
        assert_eq!(g.next_action(), Action::Display { window: id });
        assert_eq!(g.next_action(), Action::Stall);
        g.post_redisplay();
        g.post_redisplay();
        assert_eq!(g.next_action(), Action::Display { window: id });
        assert_eq!(g.next_action(), Action::Stall);
    }

    #[test]
    fn a_display_that_never_ends_a_frame_stalls_instead_of_spinning() {
        let mut g: Glut<Cb> = Glut::default();
        let (id, _ctx) = g.create_window("t");
        g.current = id;
        g.window_mut(id).unwrap().callbacks.0 = true;
        assert!(matches!(g.next_action(), Action::Reshape { .. }));
        let mut displays = 0;
        loop {
            match g.next_action() {
                Action::Display { .. } => {
                    displays += 1;
                    g.post_redisplay(); // as the display callback would
                }
                Action::Stall => break,
                a => panic!("unexpected {a:?}"),
            }
        }
        assert_eq!(displays, MAX_DISPLAYS_WITHOUT_FRAME);
    }

    #[test]
    fn frames_count_swaps_when_double_and_flushes_when_single() {
        let mut g: Glut<Cb> = Glut::default();
        g.capture = Some(Capture {
            path: "x.png".into(),
            frame: 2,
            explicit: true,
        });
        g.init_mode = GLUT_DOUBLE;
        let (id, _) = g.create_window("d");
        g.current = id;
        assert_eq!(g.frame_end(FrameEnd::Flush), None);
        assert_eq!(g.frame_end(FrameEnd::Swap), None);
        assert!(g.frame_end(FrameEnd::Swap).is_some());
        g.init_mode = 0;
        let (id2, _) = g.create_window("s");
        g.current = id2;
        assert_eq!(g.frame_end(FrameEnd::Swap), None);
        assert_eq!(g.frames, 2);
        g.frame_end(FrameEnd::Flush);
        assert_eq!(g.frames, 3);
    }
}

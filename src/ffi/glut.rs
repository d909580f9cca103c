//! GLUT entry points. The GLUT state ([`Glut`]) is thread-local here with the C callbacks;
//! [`glutMainLoop`] asks it what to do next and calls user code with no borrow held, so
//! callbacks may call any GL or GLUT function.

use std::cell::RefCell;
use std::ffi::{CStr, c_char, c_int, c_uchar, c_uint};

use super::{call, entry, swap_current, with_ctx};
use crate::glut::{self, Action, Capture, FrameEnd, Glut, WindowCallbacks, shapes};

type DisplayFn = extern "C" fn();
type ReshapeFn = extern "C" fn(c_int, c_int);
type KeyboardFn = extern "C" fn(c_uchar, c_int, c_int);
type SpecialFn = extern "C" fn(c_int, c_int, c_int);
type MouseFn = extern "C" fn(c_int, c_int, c_int, c_int);
type MotionFn = extern "C" fn(c_int, c_int);

/// A window's C callbacks.
#[derive(Default, Clone, Copy)]
pub struct CCallbacks {
    display: Option<DisplayFn>,
    reshape: Option<ReshapeFn>,
    keyboard: Option<KeyboardFn>,
    special: Option<SpecialFn>,
    mouse: Option<MouseFn>,
    motion: Option<MotionFn>,
    passive_motion: Option<MotionFn>,
}

impl WindowCallbacks for CCallbacks {
    fn has_display(&self) -> bool {
        self.display.is_some()
    }
}

#[derive(Default)]
struct State {
    glut: Glut<CCallbacks>,
    idle: Option<DisplayFn>,
}

thread_local! {
    static STATE: RefCell<State> = RefCell::new(State::default());
    /// glutMainLoop is running (it never returns).
    static IN_MAIN_LOOP: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

fn with_state<R>(f: impl FnOnce(&mut State) -> R) -> R {
    STATE.with(|s| f(&mut s.borrow_mut()))
}

/// Prints a GLUT error the way freeglut does and exits, as freeglut does for misuse
/// that leaves no sensible way on (e.g. glutCreateWindow before glutInit).
fn fatal(msg: &str) -> ! {
    let program = with_state(|s| s.glut.program.clone());
    eprintln!("softgl ({program}): ERROR: {msg}");
    std::process::exit(1);
}

fn warn(msg: &str) {
    let program = with_state(|s| s.glut.program.clone());
    eprintln!("softgl ({program}): WARNING: {msg}");
}

/// Makes window `id` current: its context becomes the thread's current context. A softgl
/// offscreen context that was current goes back to its handle first (`ffi/softgl.rs`); the
/// current window's context is then set aside in its window, and made current again here.
fn set_current(id: i32) {
    if with_state(|s| s.glut.window(id).is_none()) {
        return;
    }
    super::softgl::release_current();
    with_state(|s| {
        let g = &mut s.glut;
        let old = g.current;
        let Some(incoming) = g.window_mut(id).and_then(|w| w.ctx.take()) else {
            return; // already current
        };
        if let Some(outgoing) = swap_current(Some(incoming))
            && let Some(w) = g.window_mut(old)
        {
            w.ctx = Some(outgoing);
        }
        g.current = id;
    });
}

/// For `softgl_make_current`: the current window's context, if current, goes back into its
/// window (GLUT's current window stays the same).
pub(crate) fn park_current_window() {
    with_state(|s| {
        if let Some(w) = s.glut.current_window_mut()
            && w.ctx.is_none()
        {
            w.ctx = swap_current(None);
        }
    });
}

/// For `softgl_make_current(NULL)`: the current window's context is current again.
pub(crate) fn resume_current_window() {
    set_current(with_state(|s| s.glut.current));
}

/// Sets a callback of the current window (GLUT: callbacks belong to the current window).
fn set_callback(name: &str, f: impl FnOnce(&mut CCallbacks)) {
    let ok = with_state(|s| match s.glut.current_window_mut() {
        Some(w) => {
            f(&mut w.callbacks);
            true
        }
        None => false,
    });
    if !ok {
        fatal(&format!(
            "Function <{name}> called with no current window defined."
        ));
    }
}

/// Writes a captured frame and exits 0 (the capture contract), or exits 1 on failure.
fn write_capture(c: &Capture) -> ! {
    resume_current_window(); // the window's frame, not a softgl context's
    let result = with_ctx(|ctx| Some(ctx.framebuffer().write_image(&c.path)));
    // (None: no current context.)
    match result {
        Some(Ok(())) => {
            if !c.explicit {
                eprintln!(
                    "softgl: headless run: wrote frame {} to {}",
                    c.frame,
                    c.path.display()
                );
            }
            std::process::exit(0);
        }
        Some(Err(e)) => {
            eprintln!("softgl: cannot write {}: {e}", c.path.display());
            std::process::exit(1);
        }
        None => {
            eprintln!("softgl: nothing to capture: no current window");
            std::process::exit(1);
        }
    }
}

/// Called at every glutSwapBuffers, glFlush and glFinish: counts frames, captures.
pub(crate) fn frame_end(kind: FrameEnd) {
    if super::softgl::is_current() {
        return; // a softgl offscreen context's glFlush: no window's frame
    }
    // Without a window there is no context and no frame (GL calls made before
    // glutCreateWindow do nothing).
    let capture = with_state(|s| {
        s.glut.current_window()?;
        s.glut.frame_end(kind)
    });
    if let Some(c) = capture {
        write_capture(&c);
    }
}

/// Removes GLUT's own command-line options from argv (as GLUT does), applying -geometry.
fn parse_args(argcp: *mut c_int, argv: *mut *mut c_char) -> Option<String> {
    if argcp.is_null() || argv.is_null() {
        return None;
    }
    // SAFETY: glutInit requires argcp to point at argc and argv at argc C strings.
    let argc = unsafe { *argcp }.max(0) as usize;
    // SAFETY: as above; argv holds argc pointers.
    let args: &mut [*mut c_char] = unsafe { std::slice::from_raw_parts_mut(argv, argc) };
    let text = |p: *mut c_char| -> String {
        if p.is_null() {
            String::new()
        } else {
            // SAFETY: argv entries are NUL-terminated C strings.
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    let argv0 = args.first().map(|&p| text(p));
    let mut keep: Vec<*mut c_char> = Vec::with_capacity(argc);
    let mut i = 0;
    while i < argc {
        let a = text(args[i]);
        if i > 0 {
            match a.as_str() {
                "-display" | "-geometry" => {
                    if a == "-geometry" && i + 1 < argc {
                        apply_geometry(&text(args[i + 1]));
                    }
                    i += 2;
                    continue;
                }
                "-direct" | "-indirect" | "-iconic" | "-gldebug" | "-sync" => {
                    i += 1;
                    continue;
                }
                _ => {}
            }
        }
        keep.push(args[i]);
        i += 1;
    }
    let n = keep.len();
    args[..n].copy_from_slice(&keep);
    if n < argc {
        args[n] = std::ptr::null_mut();
    }
    // SAFETY: argcp is valid (checked above).
    unsafe { *argcp = n as c_int };
    argv0
}

/// `-geometry WxH+X+Y` (any part optional).
fn apply_geometry(spec: &str) {
    let (size, pos) = match spec.find(['+', '-']) {
        Some(k) => spec.split_at(k),
        None => (spec, ""),
    };
    if let Some((w, h)) = size.split_once(['x', 'X'])
        && let (Ok(w), Ok(h)) = (w.parse::<i32>(), h.parse::<i32>())
    {
        set_init_size(w, h);
    }
    let nums: Vec<i32> = pos.split('+').filter_map(|p| p.parse().ok()).collect();
    if let [x, y] = nums[..] {
        with_state(|s| s.glut.init_pos = (x, y));
    }
}

/// The largest window: GL_MAX_VIEWPORT_DIMS. (A bigger framebuffer could not be drawn to
/// in full, and one of, say, 100000 x 100000 pixels would abort the program when its
/// memory cannot be had.)
const MAX_WINDOW_DIM: i32 = crate::state::transform::MAX_VIEWPORT_DIM;

/// Sets the initial window size, clamped to [`MAX_WINDOW_DIM`] (with a warning).
fn set_init_size(width: i32, height: i32) {
    let (w, h) = (width.min(MAX_WINDOW_DIM), height.min(MAX_WINDOW_DIM));
    if (w, h) != (width, height) {
        warn(&format!(
            "window size {width} x {height} is larger than the largest window \
             ({MAX_WINDOW_DIM} x {MAX_WINDOW_DIM}); using {w} x {h}"
        ));
    }
    with_state(|s| s.glut.init_size = (w, h));
}

/// Which shape, with its arguments' bits: the key of the shape cache.
type ShapeKey = (u8, [u64; 4]);

/// Draws a GLUT shape. Programs draw the same few shapes every frame, so the geometry of
/// the last [`SHAPE_CACHE`] distinct ones is kept rather than recomputed.
fn draw(kind: u8, args: [u64; 4], make: impl FnOnce() -> Vec<shapes::Batch>) {
    let key: ShapeKey = (kind, args);
    let cached = SHAPES.with(|c| {
        c.borrow()
            .iter()
            .find(|(k, _)| *k == key)
            .map(|(_, b)| b.clone())
    });
    let batches = match cached {
        Some(b) => b,
        None => {
            let b = std::rc::Rc::new(make());
            let vertices: usize = b.iter().map(|x| x.vertices.len()).sum();
            if vertices > SHAPE_CACHE_VERTICES {
                call(|c| glut::draw_batches(c, &b));
                return;
            }
            SHAPES.with(|c| {
                let mut c = c.borrow_mut();
                if c.len() >= SHAPE_CACHE {
                    c.remove(0);
                }
                c.push((key, b.clone()));
            });
            b
        }
    };
    call(|c| glut::draw_batches(c, &batches));
}

/// Shapes kept by [`draw`].
const SHAPE_CACHE: usize = 8;
/// Shapes larger than this many vertices are not kept (bounds the cache's memory).
const SHAPE_CACHE_VERTICES: usize = 1 << 16;

thread_local! {
    static SHAPES: RefCell<Vec<(ShapeKey, std::rc::Rc<Vec<shapes::Batch>>)>> = const { RefCell::new(Vec::new()) };
}

entry! {
    fn glutInit(argcp: *mut c_int, argv: *mut *mut c_char) {
        if with_state(|s| s.glut.initialized) {
            warn("illegal glutInit() reinitialization attempt; ignored");
            return;
        }
        let argv0 = parse_args(argcp, argv);
        if let Err(e) = with_state(|s| s.glut.init(argv0.as_deref())) {
            fatal(&e);
        }
    }
    fn glutInitDisplayMode(mode: c_uint) {
        with_state(|s| s.glut.init_mode = mode);
    }
    fn glutInitWindowPosition(x: c_int, y: c_int) {
        with_state(|s| s.glut.init_pos = (x, y));
    }
    fn glutInitWindowSize(width: c_int, height: c_int) {
        if width > 0 && height > 0 {
            set_init_size(width, height);
        }
    }
    fn glutCreateWindow(title: *const c_char) -> c_int {
        if !with_state(|s| s.glut.initialized) {
            fatal("Function <glutCreateWindow> called without first calling 'glutInit'.");
        }
        let title = if title.is_null() {
            String::new()
        } else {
            // SAFETY: title is a NUL-terminated C string.
            unsafe { CStr::from_ptr(title) }.to_string_lossy().into_owned()
        };
        let id = with_state(|s| {
            let (id, ctx) = s.glut.create_window(&title);
            if let Some(w) = s.glut.window_mut(id) {
                w.ctx = Some(ctx);
            }
            id
        });
        // The new window becomes current (its context moves from the window to CURRENT).
        set_current(id);
        id
    }
    fn glutGetWindow() -> c_int {
        with_state(|s| s.glut.current)
    }
    fn glutDisplayFunc(f: Option<DisplayFn>) {
        if f.is_none() {
            fatal("glutDisplayFunc(NULL): a display callback is required");
        }
        set_callback("glutDisplayFunc", |c| c.display = f);
    }
    fn glutReshapeFunc(f: Option<ReshapeFn>) {
        set_callback("glutReshapeFunc", |c| c.reshape = f);
    }
    fn glutKeyboardFunc(f: Option<KeyboardFn>) {
        set_callback("glutKeyboardFunc", |c| c.keyboard = f);
    }
    fn glutSpecialFunc(f: Option<SpecialFn>) {
        set_callback("glutSpecialFunc", |c| c.special = f);
    }
    fn glutMouseFunc(f: Option<MouseFn>) {
        set_callback("glutMouseFunc", |c| c.mouse = f);
    }
    fn glutMotionFunc(f: Option<MotionFn>) {
        set_callback("glutMotionFunc", |c| c.motion = f);
    }
    fn glutPassiveMotionFunc(f: Option<MotionFn>) {
        set_callback("glutPassiveMotionFunc", |c| c.passive_motion = f);
    }
    fn glutIdleFunc(f: Option<DisplayFn>) {
        with_state(|s| {
            s.idle = f;
            s.glut.has_idle = f.is_some();
        });
    }
    fn glutPostRedisplay() {
        let ok = with_state(|s| {
            let has = s.glut.current_window().is_some();
            s.glut.post_redisplay();
            has
        });
        if !ok {
            fatal("Function <glutPostRedisplay> called with no current window defined.");
        }
    }
    fn glutSwapBuffers() {
        resume_current_window(); // swaps the window's buffers, not a softgl context's
        call(|c| c.finish());
        with_ctx(|c| with_state(|s| s.glut.present(c)));
        frame_end(FrameEnd::Swap);
    }
    fn glutGet(what: u32) -> c_int {
        match with_state(|s| s.glut.get(what)) {
            Some(v) => v,
            None => {
                warn(&format!("glutGet(): missing enum handle {what}"));
                -1
            }
        }
    }
    fn glutMainLoop() {
        // GLUT 3: "should be called at most once"; called again from a callback it would
        // recurse without end (a stack overflow once a callback posts a redisplay).
        if IN_MAIN_LOOP.with(|m| m.replace(true)) {
            fatal("Function <glutMainLoop> called from inside the main loop (call it once)");
        }
        main_loop();
    }
    fn glutSolidSphere(radius: f64, slices: c_int, stacks: c_int) {
        draw(0, [radius.to_bits(), slices as u64, stacks as u64, 0], || shapes::solid_sphere(radius, slices, stacks));
    }
    fn glutWireSphere(radius: f64, slices: c_int, stacks: c_int) {
        draw(1, [radius.to_bits(), slices as u64, stacks as u64, 0], || shapes::wire_sphere(radius, slices, stacks));
    }
    fn glutSolidCube(size: f64) {
        draw(2, [size.to_bits(), 0, 0, 0], || shapes::solid_cube(size));
    }
    fn glutWireCube(size: f64) {
        draw(3, [size.to_bits(), 0, 0, 0], || shapes::wire_cube(size));
    }
    fn glutSolidCone(base: f64, height: f64, slices: c_int, stacks: c_int) {
        draw(4, [base.to_bits(), height.to_bits(), slices as u64, stacks as u64], || shapes::solid_cone(base, height, slices, stacks));
    }
    fn glutWireCone(base: f64, height: f64, slices: c_int, stacks: c_int) {
        draw(5, [base.to_bits(), height.to_bits(), slices as u64, stacks as u64], || shapes::wire_cone(base, height, slices, stacks));
    }
    fn glutSolidTorus(inner: f64, outer: f64, sides: c_int, rings: c_int) {
        draw(6, [inner.to_bits(), outer.to_bits(), sides as u64, rings as u64], || shapes::solid_torus(inner, outer, sides, rings));
    }
    fn glutWireTorus(inner: f64, outer: f64, sides: c_int, rings: c_int) {
        draw(7, [inner.to_bits(), outer.to_bits(), sides as u64, rings as u64], || shapes::wire_torus(inner, outer, sides, rings));
    }
}

/// The main loop: reshape, display, idle as GLUT orders them; headless, it ends when the
/// frame to capture is written, or when nothing more can happen.
fn main_loop() {
    let missing = with_state(|s| {
        s.glut
            .windows
            .iter()
            .flatten()
            .find(|w| w.callbacks.display.is_none())
            .map(|w| w.id)
    });
    if let Some(id) = missing {
        fatal(&format!("No display callback registered for window {id}"));
    }
    if with_state(|s| s.glut.windows.is_empty()) {
        fatal("glutMainLoop called with no windows");
    }
    loop {
        let action = with_state(|s| s.glut.next_action());
        match action {
            Action::Reshape {
                window,
                width,
                height,
            } => {
                set_current(window);
                let cb = with_state(|s| s.glut.window(window).and_then(|w| w.callbacks.reshape));
                match cb {
                    Some(f) => f(width, height),
                    None => call(|c| c.viewport(0, 0, width, height)),
                }
            }
            Action::Display { window } => {
                set_current(window);
                let cb = with_state(|s| s.glut.window(window).and_then(|w| w.callbacks.display));
                if let Some(f) = cb {
                    f();
                }
            }
            Action::Idle => {
                if let Some(f) = with_state(|s| s.idle) {
                    f();
                }
            }
            Action::Stall => stall(),
        }
    }
}

/// Headless and nothing left to do: write what there is, or say why not.
fn stall() -> ! {
    let (capture, frames, has_idle) =
        with_state(|s| (s.glut.capture.clone(), s.glut.frames, s.glut.has_idle));
    let Some(c) = capture else {
        std::process::exit(0);
    };
    if frames == 0 && !c.explicit && c.frame == 1 {
        // The program drew but never ended a frame (no swap, no flush): show what it drew.
        write_capture(&c);
    }
    let displays = with_state(|s| s.glut.displays_without_frame);
    let why = if displays >= glut::MAX_DISPLAYS_WITHOUT_FRAME {
        format!("it displayed {displays} times without ending a frame")
    } else if has_idle {
        "its idle callback stopped producing frames".to_string()
    } else {
        "nothing more can happen without input".to_string()
    };
    eprintln!(
        "softgl: headless run: the program ended {frames} frame(s) and then {why}; frame {} never came",
        c.frame
    );
    std::process::exit(1);
}

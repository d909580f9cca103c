//! The real-window [`Backend`]: X11 or Wayland through winit, pixels shown through
//! softbuffer. Both load the system's libraries at run time (libX11, libxcb, libxkbcommon,
//! libwayland-client...), so building needs none of them, and a machine without a display
//! simply gets no backend ([`open`] returns None).
//!
//! winit runs its event loop by "pumping" ([`EventLoopExtPumpEvents::pump_app_events`]), so
//! GLUT's main loop stays in charge: every request (a window to create, a title...) takes
//! effect before the call returns, and [`Backend::poll`] pumps with the caller's timeout.
//! winit allows one event loop per process: [`open`] succeeds at most once.
//!
//! Input is translated to GLUT's terms ([`super::event`]): keys as X's `XLookupString` and
//! freeglut 3 report them, buttons numbered as freeglut numbers X's buttons, coordinates in
//! physical pixels with the origin at the top left of the drawing area.

use std::collections::{HashMap, HashSet};
use std::num::NonZeroU32;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;
use std::rc::Rc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use softbuffer::{Context as SoftContext, Surface};
use winit::application::ApplicationHandler;
use winit::dpi::{PhysicalPosition, PhysicalSize};
use winit::event::{
    DeviceEvent, DeviceId, ElementState, MouseButton, MouseScrollDelta, StartCause, WindowEvent,
};
use winit::event_loop::{
    ActiveEventLoop, ControlFlow, DeviceEvents, EventLoop, OwnedDisplayHandle,
};
use winit::keyboard::{Key as WKey, KeyLocation, NamedKey, NativeKey, PhysicalKey};
use winit::platform::pump_events::{EventLoopExtPumpEvents, PumpStatus};
use winit::platform::wayland::EventLoopBuilderExtWayland;
use winit::platform::x11::EventLoopBuilderExtX11;
use winit::window::{CursorIcon, Fullscreen, Window, WindowAttributes, WindowId};

use super::backend::{Backend, WindowSpec};
use super::event::{
    ACTIVE_ALT, ACTIVE_CTRL, ACTIVE_SHIFT, Event, Input, Key, LEFT_BUTTON, MIDDLE_BUTTON,
    RIGHT_BUTTON, cursor, special,
};

/// Set once an event loop has been built (or tried): winit refuses a second one.
static OPENED: AtomicBool = AtomicBool::new(false);

/// Opens the display named by `WAYLAND_DISPLAY` (when its socket exists) or `DISPLAY`.
/// None, without a message, when there is none or it cannot be opened, and on any call
/// after the first that got as far as trying (winit allows one event loop per process).
/// May be called from any thread; the backend then belongs to that thread.
pub fn open() -> Option<Box<dyn Backend>> {
    let wayland = wayland_available();
    let x11 = env_set("DISPLAY");
    if !wayland && !x11 {
        return None;
    }
    if OPENED.swap(true, Ordering::SeqCst) {
        return None;
    }
    // winit reports a missing display as an error, but a missing or broken system library
    // can make it panic: either way there is no window system.
    let built = catch_unwind(|| {
        let mut builder = EventLoop::builder();
        if wayland {
            EventLoopBuilderExtWayland::with_wayland(&mut builder);
            EventLoopBuilderExtWayland::with_any_thread(&mut builder, true);
        } else {
            EventLoopBuilderExtX11::with_x11(&mut builder);
            EventLoopBuilderExtX11::with_any_thread(&mut builder, true);
        }
        builder.build()
    });
    let event_loop = match built {
        Ok(Ok(event_loop)) => event_loop,
        _ => return None,
    };
    event_loop.set_control_flow(ControlFlow::Wait);
    // Raw button events even when no window has the focus: see `App::wheel_release`.
    event_loop.listen_device_events(DeviceEvents::Always);
    let context = match SoftContext::new(event_loop.owned_display_handle()) {
        Ok(context) => context,
        Err(err) => {
            eprintln!("softgl: cannot draw to the display ({err}); running headless");
            return None;
        }
    };
    let mut backend = WinitBackend {
        app: App {
            windows: HashMap::new(),
            ids: HashMap::new(),
            requests: Vec::new(),
            results: HashMap::new(),
            events: Vec::new(),
            modifiers: 0,
            held: HashSet::new(),
            wheel_release: None,
            pressed: HashMap::new(),
            screen: None,
            context,
            focus: FocusHelper::Unknown,
            warned: HashSet::new(),
        },
        event_loop,
        dead: false,
    };
    // The first pump delivers winit's start-up callbacks, where the screen is measured.
    backend.pump(Some(Duration::ZERO));
    if backend.dead {
        return None;
    }
    Some(Box::new(backend))
}

fn env_set(name: &str) -> bool {
    std::env::var_os(name).is_some_and(|v| !v.is_empty())
}

/// Whether a Wayland compositor seems to be there: `WAYLAND_SOCKET`, or a
/// `WAYLAND_DISPLAY` whose socket exists (winit would not fall back to X11 otherwise).
fn wayland_available() -> bool {
    if env_set("WAYLAND_SOCKET") {
        return true;
    }
    let Some(name) = std::env::var_os("WAYLAND_DISPLAY").filter(|v| !v.is_empty()) else {
        return false;
    };
    let path = PathBuf::from(&name);
    if path.is_absolute() {
        return path.exists();
    }
    std::env::var_os("XDG_RUNTIME_DIR").is_some_and(|dir| PathBuf::from(dir).join(name).exists())
}

/// The backend: winit's event loop and the state its callbacks fill in.
struct WinitBackend {
    // Declared first so that windows and surfaces go before the event loop.
    app: App,
    event_loop: EventLoop<()>,
    /// winit panicked: nothing more is asked of it.
    dead: bool,
}

/// One open window.
struct Win {
    surface: Surface<OwnedDisplayHandle, Rc<Window>>,
    window: Rc<Window>,
    /// The pointer's last position in the window.
    pointer: (i32, i32),
    /// Scrolling not yet amounting to a whole click, per axis.
    wheel: [f64; 2],
}

/// Whether softgl gives its X11 windows the keyboard focus itself.
enum FocusHelper {
    /// Not looked at yet (at the first window).
    Unknown,
    /// Wayland, a window manager, or no connection: not our business.
    NotNeeded,
    /// X11 and no window manager (no `_NET_SUPPORTING_WM_CHECK` on the root window).
    NoWindowManager(Box<x11rb::rust_connection::RustConnection>),
}

impl FocusHelper {
    fn connect() -> FocusHelper {
        use x11rb::protocol::xproto::{AtomEnum, ConnectionExt};
        if wayland_available() || !env_set("DISPLAY") {
            return FocusHelper::NotNeeded;
        }
        let Ok((conn, screen)) = x11rb::connect(None) else {
            return FocusHelper::NotNeeded;
        };
        let root = {
            use x11rb::connection::Connection;
            match conn.setup().roots.get(screen) {
                Some(s) => s.root,
                None => return FocusHelper::NotNeeded,
            }
        };
        let wm = conn
            .intern_atom(true, b"_NET_SUPPORTING_WM_CHECK")
            .ok()
            .and_then(|c| c.reply().ok())
            .map(|r| r.atom)
            .filter(|&a| a != 0)
            .and_then(|atom| {
                conn.get_property(false, root, atom, AtomEnum::ANY, 0, 1)
                    .ok()?
                    .reply()
                    .ok()
            })
            .is_some_and(|r| r.value_len > 0);
        if wm {
            FocusHelper::NotNeeded
        } else {
            FocusHelper::NoWindowManager(Box::new(conn))
        }
    }
}

/// A request that needs winit's `ActiveEventLoop`, carried out in the next callback.
enum Request {
    Create(i32, WindowSpec),
}

/// What the callbacks share.
struct App {
    windows: HashMap<i32, Win>,
    ids: HashMap<WindowId, i32>,
    requests: Vec<Request>,
    results: HashMap<i32, Result<(), String>>,
    /// Converted events not yet handed out.
    events: Vec<Event>,
    /// `ACTIVE_*` bits as winit last reported them.
    modifiers: i32,
    /// Modifier keys held (their `special` codes), to tell a modifier key's own events.
    held: HashSet<i32>,
    /// X11: the wheel "button" (4 to 7) just released. winit 0.30.13 reports a wheel
    /// button's release as a second turn (its PR 4386 fixes that); the raw release comes
    /// just before, so the wheel event right after it, if it is that button's, is dropped.
    /// Any other raw event (the next press, motion) clears it, so a winit that no longer
    /// sends the extra event loses nothing.
    wheel_release: Option<u32>,
    /// What each key held down was reported as: its release reports the same, even if
    /// Shift or Control went up first (X would give `b` for the release of a `B`).
    pressed: HashMap<PhysicalKey, Key>,
    /// Size in pixels and millimetres, measured at start-up.
    screen: Option<((i32, i32), (i32, i32))>,
    context: SoftContext<OwnedDisplayHandle>,
    /// X11 with no window manager: a connection of our own, to give windows the keyboard
    /// focus (None: Wayland, a window manager, or not looked at yet).
    focus: FocusHelper,
    /// Kinds of failures already reported on stderr.
    warned: HashSet<&'static str>,
}

impl App {
    /// Reports a failure on stderr the first time this kind happens.
    fn warn(&mut self, kind: &'static str, detail: impl std::fmt::Display) {
        if self.warned.insert(kind) {
            eprintln!("softgl: {kind}: {detail}");
        }
    }

    /// Carries out the queued requests and measures the screen, once there is an
    /// `ActiveEventLoop`.
    fn service(&mut self, event_loop: &ActiveEventLoop) {
        if self.screen.is_none() {
            self.screen = Some(measure_screen(event_loop));
        }
        for request in std::mem::take(&mut self.requests) {
            match request {
                Request::Create(id, spec) => {
                    let result = self.create(event_loop, id, &spec);
                    self.results.insert(id, result);
                }
            }
        }
    }

    fn create(
        &mut self,
        event_loop: &ActiveEventLoop,
        id: i32,
        spec: &WindowSpec,
    ) -> Result<(), String> {
        let (w, h) = spec.size;
        let mut attributes = WindowAttributes::default()
            .with_title(spec.title.clone())
            .with_inner_size(PhysicalSize::new(w.max(1) as u32, h.max(1) as u32))
            .with_visible(true);
        if let Some((x, y)) = spec.position {
            attributes = attributes.with_position(PhysicalPosition::new(x, y));
        }
        let window = Rc::new(
            event_loop
                .create_window(attributes)
                .map_err(|e| e.to_string())?,
        );
        let surface = Surface::new(&self.context, window.clone()).map_err(|e| e.to_string())?;
        if let Some(old) = self.windows.remove(&id) {
            self.ids.remove(&old.window.id());
        }
        self.ids.insert(window.id(), id);
        self.windows.insert(
            id,
            Win {
                surface,
                window,
                pointer: (0, 0),
                wheel: [0.0; 2],
            },
        );
        // A new window takes the keyboard, as window managers give it.
        self.focus_without_wm(id);
        Ok(())
    }

    /// With no window manager on X11 nobody gives a window the keyboard focus, and winit
    /// delivers keys only to the window it knows is focused (freeglut gets them anyway,
    /// through X's pointer-root focus). There, a new window and the window the pointer
    /// enters take the focus, which is what pointer-root focus amounts to. With a window
    /// manager (or on Wayland) this does nothing: focus is the window manager's business.
    fn focus_without_wm(&mut self, id: i32) {
        let Some(window) = self.windows.get(&id).map(|w| w.window.clone()) else {
            return;
        };
        if matches!(self.focus, FocusHelper::Unknown) {
            self.focus = FocusHelper::connect();
        }
        if let FocusHelper::NoWindowManager(conn) = &self.focus {
            use winit::raw_window_handle::{HasWindowHandle, RawWindowHandle};
            let xid = match window.window_handle().map(|h| h.as_raw()) {
                Ok(RawWindowHandle::Xlib(h)) => h.window as u32,
                Ok(RawWindowHandle::Xcb(h)) => h.window.get(),
                _ => return,
            };
            use x11rb::connection::Connection;
            use x11rb::protocol::xproto::{ConnectionExt, InputFocus};
            let done = conn
                .set_input_focus(InputFocus::PARENT, xid, x11rb::CURRENT_TIME)
                .map(|_| ())
                .and_then(|()| conn.flush());
            if let Err(e) = done {
                self.warn("cannot give the window the keyboard focus", e);
            }
        }
    }

    fn push(&mut self, window: i32, input: Input) {
        self.events.push(Event {
            window,
            input,
            modifiers: self.modifiers,
        });
    }

    fn key(&mut self, id: i32, event: &winit::event::KeyEvent) {
        let down = event.state == ElementState::Pressed;
        let ctrl = self.modifiers & ACTIVE_CTRL != 0;
        let key = if down {
            let key = glut_key(&event.logical_key, event.location, ctrl);
            match key {
                Some(key) => self.pressed.insert(event.physical_key, key),
                None => self.pressed.remove(&event.physical_key),
            };
            key
        } else {
            self.pressed
                .remove(&event.physical_key)
                .or_else(|| glut_key(&event.logical_key, event.location, ctrl))
        };
        let Some(key) = key else {
            return;
        };
        let (x, y) = self.windows.get(&id).map_or((0, 0), |w| w.pointer);
        let mut modifiers = self.modifiers;
        if let Key::Special(code) = key
            && let Some((bit, pair)) = modifier_key(code)
        {
            // "Before the event": a modifier key's own press does not count it (unless its
            // twin is held), its release does. winit's order of ModifiersChanged and the
            // key event differs between window systems; this does not depend on it.
            if down {
                self.held.insert(code);
                if !self.held.contains(&pair) {
                    modifiers &= !bit;
                }
            } else {
                self.held.remove(&code);
                modifiers |= bit;
            }
        }
        self.events.push(Event {
            window: id,
            input: Input::Key {
                key,
                down,
                repeat: event.repeat,
                x,
                y,
            },
            modifiers,
        });
    }

    fn wheel(&mut self, id: i32, delta: MouseScrollDelta) {
        if let Some(button) = self.wheel_release.take() {
            let unit = match button {
                4 => (0.0, 1.0),
                5 => (0.0, -1.0),
                6 => (1.0, 0.0),
                _ => (-1.0, 0.0),
            };
            if let MouseScrollDelta::LineDelta(x, y) = delta
                && (x, y) == unit
            {
                return;
            }
        }
        let Some(win) = self.windows.get_mut(&id) else {
            return;
        };
        let (dx, dy) = match delta {
            MouseScrollDelta::LineDelta(x, y) => (f64::from(x), f64::from(y)),
            MouseScrollDelta::PixelDelta(p) => {
                // A wheel click scrolls about 15 logical pixels on Wayland.
                let per_click = 15.0 * win.window.scale_factor();
                (p.x / per_click, p.y / per_click)
            }
        };
        let (x, y) = win.pointer;
        let mut clicks = [0; 2];
        for (axis, d) in [dy, dx].into_iter().enumerate() {
            win.wheel[axis] += d;
            let whole = win.wheel[axis].trunc();
            win.wheel[axis] -= whole;
            clicks[axis] = whole as i32;
        }
        for (axis, clicks) in clicks.into_iter().enumerate() {
            if clicks != 0 {
                self.push(
                    id,
                    Input::Wheel {
                        axis: axis as i32,
                        clicks,
                        x,
                        y,
                    },
                );
            }
        }
    }
}

impl ApplicationHandler for App {
    fn new_events(&mut self, event_loop: &ActiveEventLoop, _cause: StartCause) {
        self.service(event_loop);
    }

    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        self.service(event_loop);
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        self.service(event_loop);
    }

    fn device_event(&mut self, _: &ActiveEventLoop, _: DeviceId, event: DeviceEvent) {
        self.wheel_release = match event {
            DeviceEvent::Button {
                button: button @ 4..=7,
                state: ElementState::Released,
            } => Some(button),
            _ => None,
        };
    }

    fn window_event(&mut self, _: &ActiveEventLoop, window_id: WindowId, event: WindowEvent) {
        if let WindowEvent::ModifiersChanged(m) = &event {
            let s = m.state();
            self.modifiers = (if s.shift_key() { ACTIVE_SHIFT } else { 0 })
                | (if s.control_key() { ACTIVE_CTRL } else { 0 })
                | (if s.alt_key() { ACTIVE_ALT } else { 0 });
            return;
        }
        let Some(&id) = self.ids.get(&window_id) else {
            return;
        };
        match event {
            // winit makes up presses for the keys held when a window gets the focus (GLUT
            // does not report those) and releases when it loses it (kept: no key stays
            // down for the program).
            WindowEvent::KeyboardInput {
                event,
                is_synthetic,
                ..
            } if !(is_synthetic && event.state == ElementState::Pressed) => self.key(id, &event),
            WindowEvent::MouseInput { state, button, .. } => {
                let (x, y) = self.windows.get(&id).map_or((0, 0), |w| w.pointer);
                let input = Input::Button {
                    button: glut_button(button),
                    down: state == ElementState::Pressed,
                    x,
                    y,
                };
                self.push(id, input);
            }
            WindowEvent::MouseWheel { delta, .. } => self.wheel(id, delta),
            WindowEvent::CursorMoved { position, .. } => {
                let (x, y) = (position.x.round() as i32, position.y.round() as i32);
                if let Some(win) = self.windows.get_mut(&id) {
                    win.pointer = (x, y);
                }
                self.push(id, Input::Move { x, y });
            }
            WindowEvent::CursorEntered { .. } => {
                self.focus_without_wm(id);
                self.push(id, Input::Entry(true));
            }
            WindowEvent::CursorLeft { .. } => self.push(id, Input::Entry(false)),
            WindowEvent::Resized(size) => {
                let input = Input::Resized {
                    width: size.width as i32,
                    height: size.height as i32,
                };
                self.push(id, input);
            }
            WindowEvent::Moved(p) => self.push(id, Input::Moved { x: p.x, y: p.y }),
            WindowEvent::RedrawRequested => self.push(id, Input::Expose),
            WindowEvent::Occluded(hidden) => self.push(id, Input::Visible(!hidden)),
            WindowEvent::CloseRequested => self.push(id, Input::CloseRequested),
            WindowEvent::Focused(false) => self.held.clear(),
            _ => {}
        }
    }
}

/// The primary (or first) monitor's size in pixels, and in millimetres as its scale factor
/// implies (winit does not report physical sizes; a scale of 1 is 96 dpi).
fn measure_screen(event_loop: &ActiveEventLoop) -> ((i32, i32), (i32, i32)) {
    let monitor = event_loop
        .primary_monitor()
        .or_else(|| event_loop.available_monitors().next());
    let (size, scale) = match monitor {
        Some(m) if m.size().width > 0 && m.size().height > 0 => (m.size(), m.scale_factor()),
        // Nothing known: a common size, so that programs centring windows get sane numbers.
        _ => (PhysicalSize::new(1024, 768), 1.0),
    };
    let dpi = 96.0 * if scale > 0.0 { scale } else { 1.0 };
    let mm = |px: u32| (f64::from(px) * 25.4 / dpi).round() as i32;
    (
        (size.width as i32, size.height as i32),
        (mm(size.width), mm(size.height)),
    )
}

/// GLUT's button number: X's button number less one, as freeglut reports them (3 and 4 are
/// the wheel, 5 and 6 the horizontal wheel, so back and forward are 7 and 8).
fn glut_button(button: MouseButton) -> i32 {
    match button {
        MouseButton::Left => LEFT_BUTTON,
        MouseButton::Middle => MIDDLE_BUTTON,
        MouseButton::Right => RIGHT_BUTTON,
        MouseButton::Back => 7,
        MouseButton::Forward => 8,
        // X11: X's button number (10 and up here).
        MouseButton::Other(n) if n < 0x100 => i32::from(n) - 1,
        // Wayland: a Linux input code; BTN_TASK (0x117) follows BTN_BACK.
        MouseButton::Other(n) => 9 + i32::from(n.saturating_sub(0x117)),
    }
}

/// For a modifier key's `special` code: its `ACTIVE_*` bit and its twin's code.
fn modifier_key(code: i32) -> Option<(i32, i32)> {
    match code {
        special::SHIFT_L => Some((ACTIVE_SHIFT, special::SHIFT_R)),
        special::SHIFT_R => Some((ACTIVE_SHIFT, special::SHIFT_L)),
        special::CTRL_L => Some((ACTIVE_CTRL, special::CTRL_R)),
        special::CTRL_R => Some((ACTIVE_CTRL, special::CTRL_L)),
        special::ALT_L => Some((ACTIVE_ALT, special::ALT_R)),
        special::ALT_R => Some((ACTIVE_ALT, special::ALT_L)),
        _ => None,
    }
}

/// What `XLookupString` does to a character with Control held (libX11's `XkbToControl`).
fn control(c: u8) -> u8 {
    match c {
        b'@'..=b'~' | b' ' => c & 0x1F,
        b'2' => 0,
        b'3'..=b'7' => c - (b'3' - 0x1B),
        b'8' => 0x7F,
        b'/' => b'_' & 0x1F,
        _ => c,
    }
}

/// A key as GLUT reports it, from winit's layout-resolved key (shift already applied);
/// None for keys GLUT has no code for (and for non-ASCII text).
fn glut_key(key: &WKey, location: KeyLocation, ctrl: bool) -> Option<Key> {
    let char_key = |c: u8| Some(Key::Char(if ctrl { control(c) } else { c }));
    let special_key = |code: i32| Some(Key::Special(code));
    let side = |left: i32, right: i32| {
        special_key(if location == KeyLocation::Right {
            right
        } else {
            left
        })
    };
    match key {
        WKey::Character(s) => match s.as_bytes() {
            &[c] if c.is_ascii() => char_key(c),
            _ => None,
        },
        WKey::Named(named) => match named {
            NamedKey::Enter => char_key(13),
            NamedKey::Tab => char_key(9),
            NamedKey::Backspace => char_key(8),
            NamedKey::Escape => char_key(27),
            NamedKey::Space => char_key(b' '),
            // X gives the main Delete key the text DEL; the keypad's has none, and freeglut
            // reports it as a special key.
            NamedKey::Delete if location == KeyLocation::Numpad => special_key(special::DELETE),
            NamedKey::Delete => char_key(0x7F),
            NamedKey::F1 => special_key(special::F1),
            NamedKey::F2 => special_key(2),
            NamedKey::F3 => special_key(3),
            NamedKey::F4 => special_key(4),
            NamedKey::F5 => special_key(5),
            NamedKey::F6 => special_key(6),
            NamedKey::F7 => special_key(7),
            NamedKey::F8 => special_key(8),
            NamedKey::F9 => special_key(9),
            NamedKey::F10 => special_key(10),
            NamedKey::F11 => special_key(11),
            NamedKey::F12 => special_key(special::F12),
            NamedKey::ArrowLeft => special_key(special::LEFT),
            NamedKey::ArrowUp => special_key(special::UP),
            NamedKey::ArrowRight => special_key(special::RIGHT),
            NamedKey::ArrowDown => special_key(special::DOWN),
            NamedKey::PageUp => special_key(special::PAGE_UP),
            NamedKey::PageDown => special_key(special::PAGE_DOWN),
            NamedKey::Home => special_key(special::HOME),
            NamedKey::End => special_key(special::END),
            NamedKey::Insert => special_key(special::INSERT),
            NamedKey::NumLock => special_key(special::NUM_LOCK),
            NamedKey::Shift => side(special::SHIFT_L, special::SHIFT_R),
            NamedKey::Control => side(special::CTRL_L, special::CTRL_R),
            NamedKey::Alt => side(special::ALT_L, special::ALT_R),
            _ => None,
        },
        // winit has no name for XK_Begin and XK_KP_Begin (keypad 5 without Num Lock).
        WKey::Unidentified(NativeKey::Xkb(0xFF58 | 0xFF9D)) => special_key(special::BEGIN),
        _ => None,
    }
}

/// The winit cursor for a `glutSetCursor` shape (None: hidden).
fn cursor_icon(shape: i32) -> Option<CursorIcon> {
    Some(match shape {
        cursor::NONE => return None,
        cursor::INFO => CursorIcon::Pointer,
        cursor::DESTROY => CursorIcon::NotAllowed,
        cursor::HELP => CursorIcon::Help,
        cursor::CYCLE => CursorIcon::Move,
        cursor::SPRAY => CursorIcon::Cell,
        cursor::WAIT => CursorIcon::Wait,
        cursor::TEXT => CursorIcon::Text,
        cursor::CROSSHAIR | cursor::FULL_CROSSHAIR => CursorIcon::Crosshair,
        cursor::UP_DOWN => CursorIcon::NsResize,
        cursor::LEFT_RIGHT => CursorIcon::EwResize,
        cursor::TOP_SIDE => CursorIcon::NResize,
        cursor::BOTTOM_SIDE => CursorIcon::SResize,
        cursor::LEFT_SIDE => CursorIcon::WResize,
        cursor::RIGHT_SIDE => CursorIcon::EResize,
        cursor::TOP_LEFT_CORNER => CursorIcon::NwResize,
        cursor::TOP_RIGHT_CORNER => CursorIcon::NeResize,
        cursor::BOTTOM_RIGHT_CORNER => CursorIcon::SeResize,
        cursor::BOTTOM_LEFT_CORNER => CursorIcon::SwResize,
        // RIGHT_ARROW, LEFT_ARROW (winit has one arrow), INHERIT and anything else.
        _ => CursorIcon::Default,
    })
}

impl WinitBackend {
    /// Runs winit's loop once, waiting up to `timeout` (None: until something happens).
    fn pump(&mut self, timeout: Option<Duration>) {
        if self.dead {
            return;
        }
        let (event_loop, app) = (&mut self.event_loop, &mut self.app);
        let pumped = catch_unwind(AssertUnwindSafe(|| {
            event_loop.pump_app_events(timeout, app)
        }));
        match pumped {
            Ok(PumpStatus::Continue) => {}
            Ok(PumpStatus::Exit(code)) => {
                self.app.warn("the window system's event loop ended", code);
                self.dead = true;
            }
            Err(_) => {
                self.app
                    .warn("the window system failed", "no more windows or events");
                self.dead = true;
            }
        }
    }

    /// Pumps without waiting: requests made since take effect.
    fn flush(&mut self) {
        self.pump(Some(Duration::ZERO));
    }

    fn window(&self, id: i32) -> Option<&Window> {
        self.app.windows.get(&id).map(|w| &*w.window)
    }
}

impl Backend for WinitBackend {
    fn create_window(&mut self, id: i32, spec: &WindowSpec) -> Result<(), String> {
        if self.dead {
            return Err("the window system failed".into());
        }
        self.app.results.remove(&id);
        self.app.requests.push(Request::Create(id, spec.clone()));
        let deadline = Instant::now() + Duration::from_secs(5);
        loop {
            self.flush();
            if let Some(result) = self.app.results.remove(&id) {
                return result;
            }
            if self.dead || Instant::now() > deadline {
                self.app.requests.clear();
                return Err("the window system did not create the window".into());
            }
        }
    }

    fn destroy_window(&mut self, id: i32) {
        if let Some(win) = self.app.windows.remove(&id) {
            self.app.ids.remove(&win.window.id());
            self.app.events.retain(|e| e.window != id);
            drop(win);
            self.flush();
            self.app.events.retain(|e| e.window != id);
        }
    }

    fn set_title(&mut self, id: i32, title: &str) {
        if let Some(w) = self.window(id) {
            w.set_title(title);
            self.flush();
        }
    }

    fn request_size(&mut self, id: i32, width: i32, height: i32) {
        if let Some(w) = self.window(id) {
            let size = PhysicalSize::new(width.max(1) as u32, height.max(1) as u32);
            // Some window systems grant the size at once and send no Resized for it.
            if let Some(granted) = w.request_inner_size(size) {
                let input = Input::Resized {
                    width: granted.width as i32,
                    height: granted.height as i32,
                };
                self.app.push(id, input);
            }
            self.flush();
        }
    }

    fn set_position(&mut self, id: i32, x: i32, y: i32) {
        if let Some(w) = self.window(id) {
            w.set_outer_position(PhysicalPosition::new(x, y));
            self.flush();
        }
    }

    fn set_fullscreen(&mut self, id: i32, on: bool) {
        if let Some(w) = self.window(id) {
            w.set_fullscreen(on.then_some(Fullscreen::Borderless(None)));
            self.flush();
        }
    }

    fn set_visible(&mut self, id: i32, visible: bool) {
        if let Some(w) = self.window(id) {
            w.set_visible(visible);
            self.flush();
        }
    }

    fn iconify(&mut self, id: i32) {
        if let Some(w) = self.window(id) {
            w.set_minimized(true);
            self.flush();
        }
    }

    fn set_cursor(&mut self, id: i32, shape: i32) {
        if let Some(w) = self.window(id) {
            match cursor_icon(shape) {
                None => w.set_cursor_visible(false),
                Some(icon) => {
                    w.set_cursor(icon);
                    w.set_cursor_visible(true);
                }
            }
            self.flush();
        }
    }

    fn warp_pointer(&mut self, id: i32, x: i32, y: i32) {
        let Some(w) = self.window(id) else {
            return;
        };
        if let Err(err) = w.set_cursor_position(PhysicalPosition::new(x, y)) {
            self.app.warn("cannot move the pointer", err);
        }
        self.flush();
    }

    fn present(&mut self, id: i32, width: i32, height: i32, pixels: &[u32]) {
        let Some(win) = self.app.windows.get_mut(&id) else {
            return;
        };
        let size = win.window.inner_size();
        let (Some(sw), Some(sh)) = (NonZeroU32::new(size.width), NonZeroU32::new(size.height))
        else {
            return;
        };
        let result = win.surface.resize(sw, sh).and_then(|()| {
            let mut buffer = win.surface.buffer_mut()?;
            let (sw, sh) = (size.width as usize, size.height as usize);
            let (w, h) = (width.max(0) as usize, height.max(0) as usize);
            for (y, row) in buffer.chunks_exact_mut(sw).take(sh).enumerate() {
                let src = if y < h {
                    let start = (y * w).min(pixels.len());
                    &pixels[start..(start + w.min(sw)).min(pixels.len())]
                } else {
                    &[]
                };
                row[..src.len()].copy_from_slice(src);
                row[src.len()..].fill(0);
            }
            buffer.present()
        });
        if let Err(err) = result {
            self.app.warn("cannot show a frame", err);
        }
    }

    fn poll(&mut self, timeout: Option<Duration>, out: &mut Vec<Event>) {
        if self.dead {
            // Nothing will ever come: wait as asked, but not forever.
            std::thread::sleep(timeout.unwrap_or(Duration::from_millis(100)));
            return;
        }
        let deadline = timeout.map(|t| Instant::now() + t);
        self.flush();
        while self.app.events.is_empty() && !self.dead {
            let now = Instant::now();
            let wait = match deadline {
                Some(d) if now >= d => break,
                Some(d) => Some(d - now),
                None => None,
            };
            self.pump(wait);
        }
        out.append(&mut self.app.events);
    }

    fn screen_size(&self) -> ((i32, i32), (i32, i32)) {
        self.app.screen.unwrap_or(((1024, 768), (271, 203)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_codes_follow_xlookupstring() {
        assert_eq!(control(b'a'), 1);
        assert_eq!(control(b'A'), 1);
        assert_eq!(control(b'z'), 26);
        assert_eq!(control(b'['), 27);
        assert_eq!(control(b' '), 0);
        assert_eq!(control(b'2'), 0);
        assert_eq!(control(b'3'), 27);
        assert_eq!(control(b'7'), 31);
        assert_eq!(control(b'8'), 127);
        assert_eq!(control(b'/'), 31);
        assert_eq!(control(b'1'), b'1');
        assert_eq!(control(13), 13);
        assert_eq!(control(127), 127);
    }

    #[test]
    fn keys_map_to_glut_codes() {
        let ch = |s: &str| WKey::Character(s.into());
        let std = KeyLocation::Standard;
        assert_eq!(glut_key(&ch("a"), std, false), Some(Key::Char(b'a')));
        assert_eq!(glut_key(&ch("B"), std, false), Some(Key::Char(b'B')));
        assert_eq!(glut_key(&ch("a"), std, true), Some(Key::Char(1)));
        assert_eq!(glut_key(&ch("é"), std, false), None);
        let named = |k| WKey::Named(k);
        assert_eq!(
            glut_key(&named(NamedKey::Enter), std, false),
            Some(Key::Char(13))
        );
        assert_eq!(
            glut_key(&named(NamedKey::Space), std, true),
            Some(Key::Char(0))
        );
        assert_eq!(
            glut_key(&named(NamedKey::Delete), std, false),
            Some(Key::Char(127))
        );
        assert_eq!(
            glut_key(&named(NamedKey::Delete), KeyLocation::Numpad, false),
            Some(Key::Special(special::DELETE))
        );
        assert_eq!(
            glut_key(&named(NamedKey::F5), std, false),
            Some(Key::Special(5))
        );
        assert_eq!(
            glut_key(&named(NamedKey::Shift), KeyLocation::Right, false),
            Some(Key::Special(special::SHIFT_R))
        );
        assert_eq!(
            glut_key(&named(NamedKey::Control), KeyLocation::Left, false),
            Some(Key::Special(special::CTRL_L))
        );
        assert_eq!(
            glut_key(&WKey::Unidentified(NativeKey::Xkb(0xFF9D)), std, false),
            Some(Key::Special(special::BEGIN))
        );
        assert_eq!(glut_key(&named(NamedKey::CapsLock), std, false), None);
    }

    #[test]
    fn buttons_are_numbered_as_freeglut_does() {
        assert_eq!(glut_button(MouseButton::Left), 0);
        assert_eq!(glut_button(MouseButton::Middle), 1);
        assert_eq!(glut_button(MouseButton::Right), 2);
        assert_eq!(glut_button(MouseButton::Back), 7);
        assert_eq!(glut_button(MouseButton::Forward), 8);
        assert_eq!(glut_button(MouseButton::Other(10)), 9);
        assert_eq!(glut_button(MouseButton::Other(0x117)), 9);
    }
}

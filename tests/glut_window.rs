//! GLUT programs in real softgl windows, on a private Xvfb, read back with `xwd` and driven
//! with `xdotool` (real X input through winit):
//!
//! * `lecture_program_window_shows_its_capture`: the lecture's `light_sphere.c`, unchanged,
//!   in a real window: what the window shows equals, pixel for pixel, the frame softgl
//!   captures headless.
//! * `interactive_session_replays_headless`: `c_examples/interactive.c` in a real window,
//!   played the session of `c_examples/interactive.events` as real mouse and keyboard input
//!   (drags, clicks with ctrl, the wheel, keys with shift, special keys, a menu chosen with
//!   the mouse, a window resize); at each `capture` the window must show exactly what the
//!   same script, replayed headless through `SOFTGL_EVENTS`, captured. (The headless
//!   captures themselves are compared with Mesa + freeglut in `tests/interactive.rs`.)
//! * `menu_in_a_real_window`: the right button opens the menu over the frame; the release
//!   over an entry calls the menu callback and no mouse callback.
//! * `focus_is_left_to_a_window_manager`: with no window manager softgl focuses its windows
//!   itself (the session above needs no `xdotool windowfocus`); with one, it does not.
//! * `timers_animate_a_real_window_on_the_wall_clock`: a timer animation keeps drawing in a
//!   real window.
//! * `a_window_after_glut_exit_and_glut_init_is_real`: the window system survives glutExit.
//! * `drawing_into_the_front_shows_at_glflush`: a double-buffered window shows what is
//!   drawn into its front buffer at glFlush, never the back without a swap; a front
//!   selected after drawing into the back is the frame the window shows.
mod common;
#[path = "common/compare.rs"]
mod compare;
#[path = "common/xwd.rs"]
mod xwd;

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use softgl::glut::menu::{self, Item, ItemKind, Menu};

fn xdotool(display: &str, args: &[&str]) -> String {
    let out = Command::new("xdotool")
        .args(args)
        .env("DISPLAY", display)
        .output()
        .expect("running xdotool (scripts/deps.sh installs it)");
    assert!(
        out.status.success(),
        "xdotool {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).trim().to_string()
}

/// A program running in a real window; killed when dropped.
struct Running {
    child: Child,
    window: String,
    display: String,
}

impl Drop for Running {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

impl Running {
    fn start(exe: &Path, cwd: &Path, display: &str, title: &str) -> Running {
        Running::launch(exe, &[], cwd, display, title, Stdio::null())
    }

    /// Starts `exe args` on `display` (never headless, no script or capture), its output
    /// to `stdout`, and waits for its window named `title`.
    fn launch(
        exe: &Path,
        args: &[&str],
        cwd: &Path,
        display: &str,
        title: &str,
        stdout: Stdio,
    ) -> Running {
        let child = Command::new(exe)
            .args(args)
            .current_dir(cwd)
            .env("DISPLAY", display)
            .env_remove("WAYLAND_DISPLAY")
            .env_remove("SOFTGL_HEADLESS")
            .env_remove("SOFTGL_CAPTURE")
            .env_remove("SOFTGL_CAPTURE_FRAME")
            .env_remove("SOFTGL_EVENTS")
            .stdout(stdout)
            .stderr(Stdio::inherit())
            .spawn()
            .expect("starting the program");
        let mut r = Running {
            child,
            window: String::new(),
            display: display.to_string(),
        };
        let deadline = Instant::now() + Duration::from_secs(60);
        loop {
            let out = Command::new("xdotool")
                .args(["search", "--onlyvisible", "--name", &format!("^{title}$")])
                .env("DISPLAY", display)
                .output()
                .unwrap();
            let id = String::from_utf8_lossy(&out.stdout).trim().to_string();
            if !id.is_empty() {
                r.window = id.lines().next().unwrap().to_string();
                break;
            }
            assert!(
                r.child.try_wait().unwrap().is_none(),
                "the program exited before its window showed (did it run headless?)"
            );
            assert!(
                Instant::now() < deadline,
                "no window named {title} appeared"
            );
            std::thread::sleep(Duration::from_millis(100));
        }
        r
    }

    fn xdo(&self, args: &[&str]) {
        xdotool(&self.display, args);
    }

    /// The window's picture once it has stopped changing (the program has handled what was
    /// sent and shown its frame): two reads 250 ms apart that agree, and not all black.
    fn settled(&self) -> xwd::Image {
        let deadline = Instant::now() + Duration::from_secs(30);
        let mut last = self.shot();
        loop {
            std::thread::sleep(Duration::from_millis(250));
            let now = self.shot();
            if now.pixels == last.pixels
                && (now.width, now.height) == (last.width, last.height)
                && now.pixels.iter().any(|&p| p != 0)
            {
                return now;
            }
            assert!(Instant::now() < deadline, "the window never settled");
            last = now;
        }
    }

    /// Waits (up to 30 s: a loaded machine may take a while to deliver input and draw)
    /// until the window shows exactly `expected`; the error says how the last picture
    /// differed.
    fn shows(&self, expected: &Path) -> Result<xwd::Image, String> {
        let deadline = Instant::now() + Duration::from_secs(30);
        loop {
            let shot = self.shot();
            match same_pixels(&shot, expected) {
                Ok(()) => return Ok(shot),
                Err(e) if Instant::now() >= deadline => return Err(e),
                Err(_) => std::thread::sleep(Duration::from_millis(100)),
            }
        }
    }

    /// Waits (up to 30 s) until the window shows something other than `before`.
    fn changes_from(&self, before: &xwd::Image) -> xwd::Image {
        let deadline = Instant::now() + Duration::from_secs(30);
        loop {
            let shot = self.shot();
            if shot.pixels != before.pixels {
                return shot;
            }
            assert!(Instant::now() < deadline, "the window did not change");
            std::thread::sleep(Duration::from_millis(100));
        }
    }

    fn shot(&self) -> xwd::Image {
        xwd::screenshot_on(Some(&self.display), &self.window)
    }
}

/// Whether the window shows exactly `expected` (a PNG written by softgl); else where not.
fn same_pixels(shot: &xwd::Image, expected: &Path) -> Result<(), String> {
    let want = compare::Image::read_png(expected)?;
    if (shot.width, shot.height) != (want.width, want.height) {
        return Err(format!(
            "window is {}x{}, {} is {}x{}",
            shot.width,
            shot.height,
            expected.display(),
            want.width,
            want.height
        ));
    }
    let mut differing = 0;
    let mut first = None;
    for y in 0..want.height {
        for x in 0..want.width {
            let p = shot.pixels[y * shot.width + x];
            let got = [(p >> 16) as u8, (p >> 8) as u8, p as u8];
            if got != want.pixel(x, y) {
                differing += 1;
                first.get_or_insert((x, y, got, want.pixel(x, y)));
            }
        }
    }
    match first {
        None => Ok(()),
        Some((x, y, got, want)) => Err(format!(
            "{differing} pixels differ from {}; first at ({x}, {y}): window {got:?}, capture {want:?}",
            expected.display()
        )),
    }
}

fn build(name: &str, src: &Path) -> (PathBuf, PathBuf) {
    let dir = common::scratch(&format!("glut-window-{name}"));
    let exe = dir.join(name);
    common::compile_c(src, &exe, &["-w"]);
    (dir, exe)
}

#[test]
fn lecture_program_window_shows_its_capture() {
    let x = common::Xvfb::start();
    let (dir, exe) = build(
        "light_sphere",
        &common::repo().join("c_examples/light_sphere.c"),
    );
    let out = common::run_headless(&exe, &dir, &[("SOFTGL_CAPTURE", "capture.png")]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let running = Running::start(&exe, &dir, x.display(), "Light Test");
    let geometry = xdotool(x.display(), &["getwindowgeometry", &running.window]);
    assert!(geometry.contains("Position: 100,100"), "{geometry}");
    assert!(geometry.contains("Geometry: 500x500"), "{geometry}");
    running.shows(&dir.join("capture.png")).unwrap();
}

/// xdotool's name for a `key` step's key (with `shift+` etc. kept).
fn keysym(spec: &str) -> String {
    let (mods, key) = match spec.rfind('+') {
        Some(k) if k + 1 < spec.len() => spec.split_at(k + 1),
        _ => ("", spec),
    };
    let name = match key {
        "space" => "space",
        "esc" => "Escape",
        "enter" => "Return",
        "tab" => "Tab",
        "backspace" => "BackSpace",
        // xdotool types '+' with Shift held (and X would report it); the keypad's plus
        // gives '+' alone, as `key +` does.
        "+" => "KP_Add",
        "-" => "minus",
        k => k,
    };
    format!("{mods}{name}")
}

fn special(name: &str) -> &str {
    match name {
        "LEFT" => "Left",
        "RIGHT" => "Right",
        "UP" => "Up",
        "DOWN" => "Down",
        "PAGE_UP" => "Prior",
        "PAGE_DOWN" => "Next",
        "HOME" => "Home",
        "END" => "End",
        "INSERT" => "Insert",
        f => f, // F1..F12
    }
}

/// `ctrl+left` → (["ctrl"], "left").
fn split_mods(spec: &str) -> (Vec<&str>, &str) {
    let mut parts: Vec<&str> = spec.split('+').collect();
    let last = parts.pop().unwrap();
    (parts, last)
}

fn button_number(name: &str) -> &'static str {
    match name {
        "left" => "1",
        "middle" => "2",
        "right" => "3",
        b => panic!("button {b}"),
    }
}

/// interactive.c's menus as softgl draws them (labels from the program).
fn interactive_menus() -> (Menu, Menu) {
    let e = |l: &str, v| Item {
        label: l.into(),
        kind: ItemKind::Entry(v),
    };
    let shapes = Menu {
        items: vec![e("Sphere", 0), e("Cube", 1), e("Torus", 2), e("Cone", 3)],
    };
    let colours = Menu {
        items: vec![
            e("Red", 0),
            e("Green", 1),
            e("Blue", 2),
            e("Gold", 3),
            Item {
                label: "Shape".into(),
                kind: ItemKind::Sub(1),
            },
            e("Quit", 99),
        ],
    };
    (colours, shapes)
}

#[test]
fn interactive_session_replays_headless() {
    let x = common::Xvfb::start();
    let src = common::repo().join("c_examples/interactive.c");
    let (dir, exe) = build("interactive", &src);
    let text =
        std::fs::read_to_string(common::repo().join("c_examples/interactive.events")).unwrap();
    let steps: Vec<String> = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .flat_map(|l| l.split(';'))
        .map(|s| s.trim().to_string())
        .filter(|s| !s.is_empty() && s != "quit")
        .collect();
    // Headless replay: the captures to match.
    let headless = dir.join("headless");
    std::fs::create_dir_all(&headless).unwrap();
    let out = common::run_headless(&exe, &headless, &[("SOFTGL_EVENTS", &steps.join(";"))]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );

    let win = Running::start(&exe, &dir, x.display(), "interactive");
    let w = win.window.clone();
    // No `xdotool windowfocus`: with no window manager softgl gives its window the
    // keyboard itself (freeglut gets keys through X's pointer-root focus).
    win.settled();
    let (colours, shapes) = interactive_menus();
    let mut pointer = (-1, -1);
    let mut size = (400, 400);
    let mut captures = 0;
    for step in &steps {
        let words: Vec<&str> = step.split_whitespace().collect();
        let at = |xs: &str, ys: &str| (xs.parse::<i32>().unwrap(), ys.parse::<i32>().unwrap());
        let move_to = |p: (i32, i32), pointer: &mut (i32, i32)| {
            if *pointer != p {
                win.xdo(&[
                    "mousemove",
                    "--window",
                    &w,
                    &p.0.to_string(),
                    &p.1.to_string(),
                ]);
                *pointer = p;
            }
        };
        match words[..] {
            ["move", xs, ys] => move_to(at(xs, ys), &mut pointer),
            [verb @ ("press" | "release" | "click"), b, xs, ys] => {
                move_to(at(xs, ys), &mut pointer);
                let (mods, b) = split_mods(b);
                for m in &mods {
                    win.xdo(&["keydown", m]);
                }
                let cmd = match verb {
                    "press" => "mousedown",
                    "release" => "mouseup",
                    _ => "click",
                };
                win.xdo(&[cmd, button_number(b)]);
                for m in mods.iter().rev() {
                    win.xdo(&["keyup", m]);
                }
            }
            ["wheel", dir, xs, ys] => {
                move_to(at(xs, ys), &mut pointer);
                win.xdo(&["click", if dir == "up" { "4" } else { "5" }]);
            }
            ["key", k] => win.xdo(&["key", &keysym(k)]),
            ["special", k] => win.xdo(&["key", special(k)]),
            ["menu", "right", entry] => {
                // Opens at the pointer (inside the window here), items ITEM_HEIGHT high.
                let path: Vec<i32> = entry.split('.').map(|n| n.parse().unwrap()).collect();
                let (x0, y0) = pointer;
                let h = menu::ITEM_HEIGHT;
                win.xdo(&["mousedown", "3"]);
                let item_center = |x: i32, y: i32, i: i32| (x + 10, y + (i - 1) * h + h / 2);
                let mut p = item_center(x0, y0, path[0]);
                win.xdo(&[
                    "mousemove",
                    "--window",
                    &w,
                    &p.0.to_string(),
                    &p.1.to_string(),
                ]);
                if let [top, sub] = path[..] {
                    // The submenu opens at the right edge, level with its item.
                    let (sx, sy) = (x0 + menu::width(&colours), y0 + (top - 1) * h);
                    assert!(menu::width(&shapes) > 10);
                    p = item_center(sx, sy, sub);
                    win.xdo(&[
                        "mousemove",
                        "--window",
                        &w,
                        &p.0.to_string(),
                        &p.1.to_string(),
                    ]);
                }
                win.xdo(&["mouseup", "3"]);
                pointer = p;
            }
            ["reshape", ws, hs] => {
                win.xdo(&["windowsize", &w, ws, hs]);
                size = at(ws, hs);
            }
            ["capture", name] => {
                captures += 1;
                let want = compare::Image::read_png(&headless.join(name)).unwrap();
                assert_eq!((want.width as i32, want.height as i32), size, "{name}");
                if let Err(e) = win.shows(&headless.join(name)) {
                    let shot = win.shot();
                    let mut img = compare::Image::new(shot.width, shot.height);
                    for (i, p) in shot.pixels.iter().enumerate() {
                        img.set_pixel(
                            i % shot.width,
                            i / shot.width,
                            [(p >> 16) as u8, (p >> 8) as u8, *p as u8],
                        );
                    }
                    let _ = img.write_png(&dir.join(format!("window-{name}")));
                    panic!("after the steps up to '{step}': {e}");
                }
            }
            _ => panic!("step '{step}' is not played by this test"),
        }
        // Let the program take each step before the next (X delivers in order anyway).
        std::thread::sleep(Duration::from_millis(60));
    }
    assert_eq!(captures, 5);
}

#[test]
fn menu_in_a_real_window() {
    let x = common::Xvfb::start();
    let (dir, exe) = build("events", &common::repo().join("tests/c/events.c"));
    let log = dir.join("log.txt");
    let out = std::fs::File::create(&log).unwrap();
    let win = Running::launch(&exe, &["returns"], &dir, x.display(), "events", out.into());
    let w = win.window.clone();
    let before = win.settled();
    // The window is 64x48: the menu (3 items of 18 px) opens at the top left, moved in.
    win.xdo(&["mousemove", "--window", &w, "2", "2"]);
    win.xdo(&["mousedown", "3"]);
    // The menu shows over the frame.
    win.changes_from(&before);
    // Third item: "Blue", value 13 (the menu is moved up to fit: items from y = 0).
    let y = (2 * menu::ITEM_HEIGHT + menu::ITEM_HEIGHT / 2).to_string();
    win.xdo(&["mousemove", "--window", &w, "10", &y]);
    win.xdo(&["mouseup", "3"]);
    let deadline = Instant::now() + Duration::from_secs(30);
    loop {
        let text = std::fs::read_to_string(&log).unwrap();
        if text.contains("menustatus 0") {
            assert!(text.contains("menustatus 1 2 2"), "{text}");
            // The pointer came in: the entry callback (GLUT_ENTERED), in the window.
            assert!(text.contains("entry w1 1"), "{text}");
            assert!(text.contains("menu 2 13 w1"), "{text}");
            assert!(!text.contains("mouse 2"), "{text}");
            break;
        }
        assert!(Instant::now() < deadline, "no menu callback:\n{text}");
        std::thread::sleep(Duration::from_millis(100));
    }
    // Closed: the window shows the frame again.
    let deadline = Instant::now() + Duration::from_secs(30);
    while win.shot().pixels != before.pixels {
        assert!(Instant::now() < deadline, "the menu's picture stayed");
        std::thread::sleep(Duration::from_millis(100));
    }
}

/// With a window manager (here: the `_NET_SUPPORTING_WM_CHECK` property a window manager
/// puts on the root window), softgl leaves the keyboard focus to it: keys sent to a
/// window nobody focused do not arrive; once focused (as a window manager would), they do.
#[test]
fn focus_is_left_to_a_window_manager() {
    use x11rb::connection::Connection;
    use x11rb::protocol::xproto::{AtomEnum, ConnectionExt, PropMode};
    use x11rb::wrapper::ConnectionExt as _;
    let x = common::Xvfb::start();
    let (conn, screen) = x11rb::connect(Some(x.display())).expect("connecting to Xvfb");
    let root = conn.setup().roots[screen].root;
    let atom = conn
        .intern_atom(false, b"_NET_SUPPORTING_WM_CHECK")
        .unwrap()
        .reply()
        .unwrap()
        .atom;
    conn.change_property32(PropMode::REPLACE, root, atom, AtomEnum::WINDOW, &[root])
        .unwrap();
    conn.flush().unwrap();

    let (dir, exe) = build("events-wm", &common::repo().join("tests/c/events.c"));
    let log = dir.join("log.txt");
    let out = std::fs::File::create(&log).unwrap();
    let win = Running::launch(&exe, &["returns"], &dir, x.display(), "events", out.into());
    let w = win.window.clone();
    win.settled();
    win.xdo(&["mousemove", "--window", &w, "10", "10"]);
    win.xdo(&["key", "a"]);
    // The pointer's motion arrives (so the key would have too, had the window the focus).
    let deadline = Instant::now() + Duration::from_secs(30);
    while !std::fs::read_to_string(&log)
        .unwrap()
        .contains("passive 10 10")
    {
        assert!(Instant::now() < deadline, "no motion");
        std::thread::sleep(Duration::from_millis(100));
    }
    std::thread::sleep(Duration::from_millis(500));
    let text = std::fs::read_to_string(&log).unwrap();
    assert!(
        !text.contains("key 97"),
        "softgl took the focus from the window manager:\n{text}"
    );
    win.xdo(&["windowfocus", "--sync", &w]);
    win.xdo(&["key", "b"]);
    let deadline = Instant::now() + Duration::from_secs(30);
    while !std::fs::read_to_string(&log).unwrap().contains("key 98") {
        assert!(Instant::now() < deadline, "the focused window got no key");
        std::thread::sleep(Duration::from_millis(100));
    }
}

/// In a real window without a script the clock is the wall clock: `animated.c`'s 20 ms
/// timer keeps turning its cube while nothing else happens (the loop sleeps until the next
/// timer is due, rather than stopping as a headless run with nothing to do would).
#[test]
fn timers_animate_a_real_window_on_the_wall_clock() {
    let x = common::Xvfb::start();
    let (dir, exe) = build("animated", &common::repo().join("c_examples/animated.c"));
    let mut win = Running::start(&exe, &dir, x.display(), "animated");
    let first = win.changes_from(&xwd::Image {
        width: 0,
        height: 0,
        pixels: Vec::new(),
    });
    // Frames keep coming: three different pictures in a row.
    let second = win.changes_from(&first);
    let third = win.changes_from(&second);
    assert_ne!(first.pixels, third.pixels);
    assert!(
        win.child.try_wait().unwrap().is_none(),
        "the program stopped"
    );
}

/// glutExit then glutInit again: the new window is a real window too (the window system
/// stays open; winit can be opened once per process).
#[test]
fn a_window_after_glut_exit_and_glut_init_is_real() {
    let x = common::Xvfb::start();
    let (dir, exe) = build("events-reinit", &common::repo().join("tests/c/events.c"));
    // Running::launch fails the test if the program ends (as a headless run would) before
    // a window named "again" shows.
    let win = Running::launch(&exe, &["reinit"], &dir, x.display(), "again", Stdio::null());
    let shot = win.settled();
    assert_eq!((shot.width, shot.height), (50, 40));
}

/// `tests/c/front_window.c`: what is drawn into the front of a double-buffered window shows
/// at glFlush; the back shows only at a swap; a front selected after drawing into the back
/// (since the swap) is made from the frame the window shows.
#[test]
fn drawing_into_the_front_shows_at_glflush() {
    let x = common::Xvfb::start();
    let (dir, exe) = build(
        "front_window",
        &common::repo().join("tests/c/front_window.c"),
    );
    let win = Running::start(&exe, &dir, x.display(), "front_window");
    let px = |shot: &xwd::Image, x: usize, y: usize| shot.pixels[y * shot.width + x] & 0xFF_FFFF;
    let wait_for = |what: &str, ok: &dyn Fn(&xwd::Image) -> bool| {
        let deadline = Instant::now() + Duration::from_secs(30);
        loop {
            let shot = win.shot();
            if (shot.width, shot.height) == (60, 40) && ok(&shot) {
                return shot;
            }
            assert!(
                Instant::now() < deadline,
                "the window never showed {what}: (5, 20) {:06x}, (45, 20) {:06x}, (5, 5) {:06x}",
                px(&shot, 5, 20),
                px(&shot, 45, 20),
                px(&shot, 5, 5)
            );
            std::thread::sleep(Duration::from_millis(100));
        }
    };
    // The front's green left half at glFlush; the blue back (flushed, not swapped) never.
    wait_for("green | red", &|s| {
        px(s, 5, 20) == 0x00FF00 && px(s, 45, 20) == 0xFF0000
    });
    std::thread::sleep(Duration::from_millis(500));
    let shot = win.shot();
    assert_eq!((px(&shot, 5, 20), px(&shot, 45, 20)), (0x00FF00, 0xFF0000));
    win.xdo(&["key", "--window", &win.window, "s"]);
    wait_for("cyan", &|s| {
        px(s, 5, 20) == 0x00FFFF && px(s, 45, 20) == 0x00FFFF
    });
    win.xdo(&["key", "--window", &win.window, "f"]);
    // (5, 5) is in the top-left 10x10 corner (window rows top first).
    let shot = wait_for("the white corner", &|s| px(s, 5, 5) == 0xFFFFFF);
    assert_eq!(
        px(&shot, 45, 20),
        0x00FFFF,
        "the front is the shown frame, not the back"
    );
    assert_eq!(px(&shot, 15, 5), 0x00FFFF);
}

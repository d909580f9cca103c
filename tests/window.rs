//! The real-window backend (`softgl::glut::window`, feature `window`) against a private
//! Xvfb: pixels shown, input from xdotool translated to GLUT's terms, window requests.
//!
//! winit allows one event loop per process, so each check runs in a child process (this
//! test binary again, running only the `child` test with `SOFTGL_WINDOW_TEST` naming what
//! to do); in the parent, `child` does nothing.
#![cfg(feature = "window")]

mod common;
#[path = "common/xwd.rs"]
mod xwd;

use std::process::{Command, Output};
use std::time::{Duration, Instant};

use softgl::glut::backend::{Backend, WindowSpec};
use softgl::glut::event::{ACTIVE_CTRL, ACTIVE_SHIFT, Event, Input, Key, special};

const ROLE: &str = "SOFTGL_WINDOW_TEST";

/// Runs `child` in a new process with `role`, the given environment set and the display
/// variables not given removed; panics with its output unless it succeeds.
fn run_child(role: &str, env: &[(&str, &str)]) -> Output {
    let mut cmd = Command::new(std::env::current_exe().unwrap());
    cmd.args(["child", "--exact", "--nocapture", "--test-threads=1"])
        .env(ROLE, role)
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .env_remove("WAYLAND_SOCKET");
    for (k, v) in env {
        cmd.env(k, v);
    }
    let output = output_within(cmd, Duration::from_secs(180));
    assert!(
        output.status.success(),
        "child {role} failed ({}):\n--- stdout\n{}\n--- stderr\n{}",
        output.status,
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    output
}

/// Runs `cmd` to its end, killing it if it takes longer than `limit`.
fn output_within(mut cmd: Command, limit: Duration) -> Output {
    use std::io::Read;
    use std::process::Stdio;
    let mut child = cmd
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("running the test binary");
    fn read_all(mut pipe: impl Read + Send + 'static) -> std::thread::JoinHandle<Vec<u8>> {
        std::thread::spawn(move || {
            let mut bytes = Vec::new();
            let _ = pipe.read_to_end(&mut bytes);
            bytes
        })
    }
    let stdout = read_all(child.stdout.take().unwrap());
    let stderr = read_all(child.stderr.take().unwrap());
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("waiting for the child") {
            break status;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            break child.wait().expect("waiting for the child");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    Output {
        status,
        stdout: stdout.join().unwrap(),
        stderr: stderr.join().unwrap(),
    }
}

#[test]
fn no_display_gives_none_silently() {
    let output = run_child("none", &[]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!stderr.contains("softgl:"), "{stderr}");
}

#[test]
fn unreachable_display_gives_none_silently() {
    // A display number with no server (no socket for it).
    let n = (200..1000)
        .find(|n| !std::path::Path::new(&format!("/tmp/.X11-unix/X{n}")).exists())
        .unwrap();
    let display = format!(":{n}");
    let output = run_child("none", &[("DISPLAY", &display)]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!stderr.contains("softgl:"), "{stderr}");
}

#[test]
fn x11_window() {
    let xvfb = common::Xvfb::start();
    run_child("x11", &[("DISPLAY", xvfb.display())]);
}

/// The child's side; nothing in the parent.
#[test]
fn child() {
    match std::env::var(ROLE).as_deref() {
        Ok("none") => {
            assert!(softgl::glut::window::open().is_none());
            assert!(softgl::glut::window::open().is_none());
        }
        Ok("x11") => x11_checks(),
        Ok(other) => panic!("unknown role {other}"),
        Err(_) => {}
    }
}

// ---------------------------------------------------------------------------------------
// Helpers

/// Runs xdotool; its stdout, trimmed, if it succeeded.
fn xdotool(args: &[&str]) -> Result<String, String> {
    let output = Command::new("xdotool")
        .args(args)
        .output()
        .expect("running xdotool (scripts/deps.sh installs it)");
    if output.status.success() {
        Ok(String::from_utf8_lossy(&output.stdout).trim().to_string())
    } else {
        Err(format!(
            "xdotool {args:?}: {}",
            String::from_utf8_lossy(&output.stderr)
        ))
    }
}

/// Runs xdotool and panics if it fails.
fn xdo(args: &[&str]) -> String {
    xdotool(args).unwrap_or_else(|e| panic!("{e}"))
}

/// Retries `f` while pumping the backend, for up to five seconds; the last result.
fn retry<T>(backend: &mut dyn Backend, mut f: impl FnMut() -> T, ok: impl Fn(&T) -> bool) -> T {
    let start = Instant::now();
    loop {
        let value = f();
        if ok(&value) || start.elapsed() > Duration::from_secs(5) {
            return value;
        }
        let mut sink = Vec::new();
        backend.poll(Some(Duration::from_millis(50)), &mut sink);
    }
}

/// Polls until `done` holds for the events gathered (or five seconds pass); returns them.
fn poll_until(backend: &mut dyn Backend, done: impl Fn(&[Event]) -> bool) -> Vec<Event> {
    let start = Instant::now();
    let mut events = Vec::new();
    while !done(&events) && start.elapsed() < Duration::from_secs(5) {
        backend.poll(Some(Duration::from_millis(100)), &mut events);
    }
    events
}

/// The key, button and wheel events among `events`.
fn inputs(events: &[Event]) -> Vec<Event> {
    events
        .iter()
        .filter(|e| {
            matches!(
                e.input,
                Input::Key { .. } | Input::Button { .. } | Input::Wheel { .. }
            )
        })
        .copied()
        .collect()
}

use xwd::{Image, screenshot};

/// The test pattern: quadrants of four colours, a white grid every 10 pixels, a yellow
/// top row and a cyan left column (the edges show any offset).
fn pattern(width: usize, height: usize) -> Vec<u32> {
    let mut pixels = Vec::with_capacity(width * height);
    for y in 0..height {
        for x in 0..width {
            let p = if y == 0 {
                0xFFFF00
            } else if x == 0 {
                0x00FFFF
            } else if x % 10 == 0 || y % 10 == 0 {
                0xFFFFFF
            } else {
                match (x < width / 2, y < height / 2) {
                    (true, true) => 0xFF0000,
                    (false, true) => 0x00FF00,
                    (true, false) => 0x0000FF,
                    (false, false) => 0x804020,
                }
            };
            pixels.push(p);
        }
    }
    pixels
}

/// The first pixel where `image` differs from `expected` (w x h), if any.
fn first_difference(image: &Image, w: usize, h: usize, expected: &[u32]) -> Option<String> {
    if (image.width, image.height) != (w, h) {
        return Some(format!(
            "size {}x{}, expected {w}x{h}",
            image.width, image.height
        ));
    }
    let i = image
        .pixels
        .iter()
        .zip(expected)
        .position(|(a, b)| a != b)?;
    Some(format!(
        "pixel ({}, {}) is {:06x}, expected {:06x}",
        i % w,
        i / w,
        image.pixels[i],
        expected[i]
    ))
}

fn key(key: Key, down: bool, modifiers: i32) -> Event {
    Event {
        window: 1,
        input: Input::Key {
            key,
            down,
            repeat: false,
            x: 50,
            y: 60,
        },
        modifiers,
    }
}

fn press_release(k: Key, modifiers: i32) -> [Event; 2] {
    [key(k, true, modifiers), key(k, false, modifiers)]
}

/// Sends the key(s) with xdotool and checks the key events that arrive.
fn check_keys(backend: &mut dyn Backend, keys: &str, expected: &[Event]) {
    xdo(&["key", keys]);
    let events = poll_until(backend, |e| inputs(e).len() >= expected.len());
    assert_eq!(inputs(&events), expected, "xdotool key {keys}");
}

// ---------------------------------------------------------------------------------------
// The checks, in the child with DISPLAY set to the private Xvfb

fn x11_checks() {
    let mut backend = softgl::glut::window::open().expect("open() under Xvfb");
    let backend = &mut *backend;
    assert!(
        softgl::glut::window::open().is_none(),
        "a second open() in one process"
    );

    let ((sw, sh), (mw, mh)) = backend.screen_size();
    assert_eq!((sw, sh), (1280, 1024));
    assert!(
        (300..400).contains(&mw) && (240..320).contains(&mh),
        "{mw}x{mh} mm"
    );

    // A window where it was asked for, as large as asked.
    let spec = WindowSpec {
        title: "t".into(),
        position: Some((40, 30)),
        size: (200, 150),
    };
    backend.create_window(1, &spec).expect("create_window");
    let id = retry(
        backend,
        || xdotool(&["search", "--name", "^t$"]),
        Result::is_ok,
    )
    .expect("the window, by its title");
    let id = id.lines().next().unwrap().to_string();
    let geometry = xdo(&["getwindowgeometry", &id]);
    assert!(geometry.contains("Position: 40,30"), "{geometry}");
    assert!(geometry.contains("Geometry: 200x150"), "{geometry}");
    let events = poll_until(backend, |e| e.iter().any(|e| e.input == Input::Expose));
    assert!(
        events
            .iter()
            .any(|e| e.window == 1 && e.input == Input::Expose),
        "no Expose: {events:?}"
    );

    // The frame shown exactly.
    let frame = pattern(200, 150);
    backend.present(1, 200, 150, &frame);
    let difference = retry(
        backend,
        || first_difference(&screenshot(&id), 200, 150, &frame),
        Option::is_none,
    );
    assert_eq!(difference, None, "the frame on screen");

    // Pointer and buttons.
    xdo(&["mousemove", "--window", &id, "50", "60"]);
    let events = poll_until(backend, |e| {
        e.iter().any(|e| e.input == Input::Move { x: 50, y: 60 })
    });
    assert!(
        events
            .iter()
            .any(|e| e.window == 1 && e.input == Input::Entry(true)),
        "no Entry: {events:?}"
    );
    assert!(
        events
            .iter()
            .any(|e| e.window == 1 && e.input == Input::Move { x: 50, y: 60 } && e.modifiers == 0),
        "no Move to (50, 60): {events:?}"
    );
    xdo(&["windowfocus", "--sync", &id]);
    let button = |button, down| Event {
        window: 1,
        input: Input::Button {
            button,
            down,
            x: 50,
            y: 60,
        },
        modifiers: 0,
    };
    for (x_button, glut_button) in [("1", 0), ("2", 1), ("3", 2)] {
        xdo(&["click", x_button]);
        let events = poll_until(backend, |e| inputs(e).len() >= 2);
        assert_eq!(
            inputs(&events),
            [button(glut_button, true), button(glut_button, false)],
            "click {x_button}"
        );
    }

    // The wheel: one click each way, as whole clicks.
    let wheel = |axis, clicks| Event {
        window: 1,
        input: Input::Wheel {
            axis,
            clicks,
            x: 50,
            y: 60,
        },
        modifiers: 0,
    };
    for (x_button, expected) in [("4", wheel(0, 1)), ("5", wheel(0, -1))] {
        xdo(&["click", x_button]);
        let events = poll_until(backend, |e| !inputs(e).is_empty());
        // Give a duplicate (smooth scrolling reported as well) the time to show up.
        let mut events = inputs(&events);
        backend.poll(Some(Duration::from_millis(200)), &mut events);
        assert_eq!(inputs(&events), [expected], "click {x_button}");
    }
    // Quick turns each count (none is taken for the duplicate above).
    xdo(&["click", "--repeat", "3", "--delay", "20", "4"]);
    let events = poll_until(backend, |e| inputs(e).len() >= 3);
    let mut events = inputs(&events);
    backend.poll(Some(Duration::from_millis(200)), &mut events);
    assert_eq!(inputs(&events), [wheel(0, 1); 3], "click --repeat 3 4");
    xdo(&["click", "6"]);
    let events = poll_until(backend, |e| !inputs(e).is_empty());
    let mut events = inputs(&events);
    backend.poll(Some(Duration::from_millis(200)), &mut events);
    assert_eq!(inputs(&events).len(), 1, "click 6: {events:?}");
    assert!(
        matches!(inputs(&events)[0].input, Input::Wheel { axis: 1, clicks, .. } if clicks.abs() == 1),
        "click 6: {events:?}"
    );

    // Keys, as XLookupString and freeglut give them.
    check_keys(backend, "a", &press_release(Key::Char(b'a'), 0));
    check_keys(
        backend,
        "shift+b",
        &[
            key(Key::Special(special::SHIFT_L), true, 0),
            key(Key::Char(b'B'), true, ACTIVE_SHIFT),
            // xdotool lets go of the keys in the order it pressed them; the release is
            // reported as the key the press was.
            key(Key::Special(special::SHIFT_L), false, ACTIVE_SHIFT),
            key(Key::Char(b'B'), false, 0),
        ],
    );
    check_keys(
        backend,
        "ctrl+a",
        &[
            key(Key::Special(special::CTRL_L), true, 0),
            key(Key::Char(1), true, ACTIVE_CTRL),
            key(Key::Special(special::CTRL_L), false, ACTIVE_CTRL),
            key(Key::Char(1), false, 0),
        ],
    );
    check_keys(backend, "F5", &press_release(Key::Special(5), 0));
    check_keys(
        backend,
        "Left",
        &press_release(Key::Special(special::LEFT), 0),
    );
    check_keys(backend, "Return", &press_release(Key::Char(13), 0));
    check_keys(backend, "Escape", &press_release(Key::Char(27), 0));
    check_keys(backend, "BackSpace", &press_release(Key::Char(8), 0));
    check_keys(backend, "Delete", &press_release(Key::Char(127), 0));
    check_keys(backend, "space", &press_release(Key::Char(b' '), 0));
    check_keys(
        backend,
        "Page_Up",
        &press_release(Key::Special(special::PAGE_UP), 0),
    );

    // A key held: X's auto-repeat (after 660 ms, then every 40 ms, Xvfb's defaults) gives
    // presses flagged as repeats, and one release.
    xdo(&["keydown", "x"]);
    let start = Instant::now();
    let mut events = Vec::new();
    // Kept down a second and a half, so that repeats come even on a slow machine.
    while start.elapsed() < Duration::from_millis(1500) {
        backend.poll(Some(Duration::from_millis(50)), &mut events);
    }
    xdo(&["keyup", "x"]);
    let released = |e: &Event| matches!(e.input, Input::Key { down: false, .. });
    let more = poll_until(backend, |e| e.iter().any(released));
    let events = inputs(&[events, more].concat());
    let held = |down, repeat| Input::Key {
        key: Key::Char(b'x'),
        down,
        repeat,
        x: 50,
        y: 60,
    };
    assert!(events.len() >= 3, "{events:?}");
    assert_eq!(events[0].input, held(true, false), "{events:?}");
    assert!(
        events[1..events.len() - 1]
            .iter()
            .all(|e| e.input == held(true, true)),
        "{events:?}"
    );
    assert_eq!(
        events[events.len() - 1].input,
        held(false, false),
        "{events:?}"
    );

    // A smaller frame: at the top left, black around.
    let small = pattern(100, 50);
    backend.present(1, 100, 50, &small);
    let mut expected = vec![0; 200 * 150];
    for y in 0..50 {
        expected[y * 200..y * 200 + 100].copy_from_slice(&small[y * 100..y * 100 + 100]);
    }
    let difference = retry(
        backend,
        || first_difference(&screenshot(&id), 200, 150, &expected),
        Option::is_none,
    );
    assert_eq!(difference, None, "a smaller frame on screen");
    // A larger one: its top left part.
    let large = pattern(300, 300);
    backend.present(1, 300, 300, &large);
    let expected: Vec<u32> = (0..150)
        .flat_map(|y| large[y * 300..y * 300 + 200].iter().copied())
        .collect();
    let difference = retry(
        backend,
        || first_difference(&screenshot(&id), 200, 150, &expected),
        Option::is_none,
    );
    assert_eq!(difference, None, "a larger frame on screen");

    // A new size.
    backend.request_size(1, 300, 200);
    let resized = Input::Resized {
        width: 300,
        height: 200,
    };
    let events = poll_until(backend, |e| e.iter().any(|e| e.input == resized));
    assert!(
        events.iter().any(|e| e.window == 1 && e.input == resized),
        "no Resized: {events:?}"
    );
    let geometry = xdo(&["getwindowgeometry", &id]);
    assert!(geometry.contains("Geometry: 300x200"), "{geometry}");
    let frame = pattern(300, 200);
    backend.present(1, 300, 200, &frame);
    let difference = retry(
        backend,
        || first_difference(&screenshot(&id), 300, 200, &frame),
        Option::is_none,
    );
    assert_eq!(difference, None, "the frame after the resize");

    // A new position.
    backend.set_position(1, 100, 120);
    let geometry = retry(
        backend,
        || xdo(&["getwindowgeometry", &id]),
        |g| g.contains("Position: 100,120"),
    );
    assert!(geometry.contains("Position: 100,120"), "{geometry}");

    // A new title.
    backend.set_title(1, "renamed");
    let name = retry(backend, || xdo(&["getwindowname", &id]), |n| n == "renamed");
    assert_eq!(name, "renamed");

    // Cursor shapes and hiding do not fail.
    for shape in [0, 2, 7, 9, 100, 101, 102, 18] {
        backend.set_cursor(1, shape);
    }

    // Hidden and shown again.
    backend.set_visible(1, false);
    let visible = retry(
        backend,
        || xdotool(&["search", "--onlyvisible", "--name", "^renamed$"]),
        Result::is_err,
    );
    assert!(visible.is_err(), "still visible after set_visible(false)");
    backend.set_visible(1, true);
    let visible = retry(
        backend,
        || xdotool(&["search", "--onlyvisible", "--name", "^renamed$"]),
        Result::is_ok,
    );
    assert!(visible.is_ok(), "not visible after set_visible(true)");

    // Gone.
    backend.destroy_window(1);
    let found = retry(
        backend,
        || xdotool(&["search", "--name", "^renamed$"]),
        Result::is_err,
    );
    assert!(found.is_err(), "the window is still there: {found:?}");
    let mut events = Vec::new();
    backend.poll(Some(Duration::from_millis(200)), &mut events);
    assert!(
        events.iter().all(|e| e.window != 1),
        "events for a destroyed window: {events:?}"
    );
    // Unknown windows are ignored.
    backend.present(1, 2, 2, &[0; 4]);
    backend.set_title(1, "x");
}

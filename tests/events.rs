//! GLUT's event model driven by `SOFTGL_EVENTS` scripts, headless: `tests/c/events.c` logs
//! every callback it gets (with `glutGetModifiers` and `GLUT_ELAPSED_TIME`), and these tests
//! check the log against GLUT 3 / freeglut semantics, step kind by step kind.
mod common;
#[path = "common/compare.rs"]
mod compare;

use std::path::PathBuf;
use std::sync::OnceLock;

fn program() -> &'static PathBuf {
    static EXE: OnceLock<PathBuf> = OnceLock::new();
    EXE.get_or_init(|| {
        let dir = common::scratch("events-build");
        let exe = dir.join("events");
        common::compile_c(
            &common::repo().join("tests/c/events.c"),
            &exe,
            &["-Wall", "-Werror"],
        );
        exe
    })
}

struct Run {
    status: Option<i32>,
    lines: Vec<String>,
    stderr: String,
    dir: PathBuf,
}

fn run(name: &str, variant: &str, script: &str, env: &[(&str, &str)]) -> Run {
    let dir = common::scratch(&format!("events-{name}"));
    let mut all = vec![("SOFTGL_EVENTS", script)];
    all.extend_from_slice(env);
    let mut cmd = std::process::Command::new(program());
    cmd.arg(variant)
        .current_dir(&dir)
        .env("SOFTGL_HEADLESS", "1")
        .env_remove("DISPLAY")
        .env_remove("SOFTGL_CAPTURE")
        .env_remove("SOFTGL_CAPTURE_FRAME");
    for (k, v) in all {
        cmd.env(k, v);
    }
    let out = cmd.output().expect("running events");
    Run {
        status: out.status.code(),
        lines: String::from_utf8_lossy(&out.stdout)
            .lines()
            .map(str::to_string)
            .collect(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
        dir,
    }
}

impl Run {
    /// The log from the first line starting with `from` on, `n` lines.
    fn after(&self, from: &str, n: usize) -> Vec<&str> {
        let k = self
            .lines
            .iter()
            .position(|l| l.starts_with(from))
            .unwrap_or_else(|| panic!("no line starting {from:?} in {:#?}", self.lines));
        self.lines[k..].iter().take(n).map(String::as_str).collect()
    }

    fn ok(&self) -> &Self {
        assert_eq!(
            self.status,
            Some(0),
            "stderr: {}\nlog: {:#?}",
            self.stderr,
            self.lines
        );
        self
    }
}

#[test]
fn first_frame_comes_before_the_script() {
    let r = run("first", "basic", "key a", &[]);
    r.ok();
    assert_eq!(
        r.lines[..4],
        [
            "menus 1 2 items=3",
            "reshape w1 64 48",
            "status w1 1",
            "display w1 0"
        ]
    );
    // The script ends: exit 0, no idle callback ran (idle only in `idle` steps).
    assert!(
        !r.lines.iter().any(|l| l.starts_with("idle")),
        "{:#?}",
        r.lines
    );
}

#[test]
fn keys_and_special_keys_with_modifiers() {
    let r = run(
        "keys",
        "basic",
        "key a; key shift+b; key ctrl+c; special F5; special alt+LEFT; key space; key esc; \
         key enter; key tab; key backspace; special PAGE_DOWN; special INSERT; special F12",
        &[],
    );
    r.ok();
    let got = r.after("key 97", 32);
    assert_eq!(
        got,
        [
            "key 97 0 0 mods=0",
            "keyup 97 0 0 mods=0",
            // freeglut 3 reports the Shift key itself as a special key.
            "special 112 0 0 mods=0",
            "key 66 0 0 mods=1",
            "keyup 66 0 0 mods=1",
            "specialup 112 0 0 mods=1",
            // ctrl+c is the control character 3.
            "special 114 0 0 mods=0",
            "key 3 0 0 mods=2",
            "keyup 3 0 0 mods=2",
            "specialup 114 0 0 mods=2",
            "special 5 0 0 mods=0",
            "specialup 5 0 0 mods=0",
            "special 116 0 0 mods=0",
            "special 100 0 0 mods=4",
            "specialup 100 0 0 mods=4",
            "specialup 116 0 0 mods=4",
            "key 32 0 0 mods=0",
            "keyup 32 0 0 mods=0",
            "key 27 0 0 mods=0",
            "keyup 27 0 0 mods=0",
            "key 13 0 0 mods=0",
            "keyup 13 0 0 mods=0",
            "key 9 0 0 mods=0",
            "keyup 9 0 0 mods=0",
            "key 8 0 0 mods=0",
            "keyup 8 0 0 mods=0",
            "special 105 0 0 mods=0",
            "specialup 105 0 0 mods=0",
            "special 108 0 0 mods=0",
            "specialup 108 0 0 mods=0",
            "special 12 0 0 mods=0",
            "specialup 12 0 0 mods=0",
        ]
    );
}

#[test]
fn buttons_motion_and_passive_motion() {
    let r = run(
        "mouse",
        "basic",
        "move 10 12; press left 10 12; move 20 22; release left 20 22; move 21 23; \
         click ctrl+middle 5 6; key x",
        &[],
    );
    r.ok();
    assert_eq!(
        r.after("passive 10 12", 12),
        [
            "passive 10 12",
            "mouse 0 0 10 12 mods=0",
            "motion 20 22",
            "mouse 0 1 20 22 mods=0",
            "passive 21 23",
            // The pointer goes to the click first.
            "passive 5 6",
            "special 114 5 6 mods=0",
            "mouse 1 0 5 6 mods=2",
            "mouse 1 1 5 6 mods=2",
            "specialup 114 5 6 mods=2",
            // Keys report where the pointer is.
            "key 120 5 6 mods=0",
            "keyup 120 5 6 mods=0",
        ]
    );
}

#[test]
fn the_wheel_is_buttons_3_and_4_without_a_wheel_callback() {
    let r = run(
        "wheel-buttons",
        "basic",
        "wheel up 7 8; wheel down 7 8",
        &[],
    );
    r.ok();
    assert_eq!(
        r.after("passive 7 8", 5),
        [
            "passive 7 8",
            "mouse 3 0 7 8 mods=0",
            "mouse 3 1 7 8 mods=0",
            "mouse 4 0 7 8 mods=0",
            "mouse 4 1 7 8 mods=0",
        ]
    );
    let r = run(
        "wheel-func",
        "wheel",
        "wheel up 7 8; wheel shift+down 7 8",
        &[],
    );
    r.ok();
    assert_eq!(
        r.after("passive 7 8", 5),
        [
            "passive 7 8",
            "wheel 0 1 7 8 mods=0",
            "special 112 7 8 mods=0",
            "wheel 0 -1 7 8 mods=1",
            "specialup 112 7 8 mods=1",
        ]
    );
    assert!(!r.lines.iter().any(|l| l.starts_with("mouse 3")));
}

#[test]
fn menus_entries_and_submenus() {
    let r = run(
        "menus",
        "basic",
        "move 3 4; menu right 1; menu right 2.2; menu right 3; click right 9 9",
        &[],
    );
    r.ok();
    assert_eq!(
        r.after("menustatus", 9),
        [
            "menustatus 1 3 4",
            "menu 2 11 w1",
            "menustatus 0 3 4",
            "menustatus 1 3 4",
            // The submenu's own callback, with the submenu current.
            "menu 1 22 w1",
            "menustatus 0 3 4",
            "menustatus 1 3 4",
            "menu 2 13 w1",
            "menustatus 0 3 4",
        ]
    );
    // A click of the menu's button reaches no mouse callback.
    assert!(
        !r.lines.iter().any(|l| l.starts_with("mouse 2")),
        "{:#?}",
        r.lines
    );
}

#[test]
fn timers_fire_in_order_with_their_values_on_the_virtual_clock() {
    // Registered at 0: 100 ms (1), 50 ms (2), 100 ms (3). The first frame moved the clock
    // to 16 ms; `wait 33` brings it to 49.
    let r = run("timers", "basic", "wait 33; key a; wait 1; wait 100", &[]);
    r.ok();
    let timers: Vec<&str> = r
        .lines
        .iter()
        .filter(|l| l.starts_with("timer") || l.starts_with("key "))
        .map(String::as_str)
        .collect();
    assert_eq!(
        timers,
        [
            "key 97 0 0 mods=0",
            "timer 2 50",
            "timer 1 100",
            "timer 3 100"
        ]
    );
}

#[test]
fn idle_steps_reshape_and_redisplay_coalescing() {
    let r = run("idle", "basic", "idle 3; reshape 80 60; key c", &[]);
    r.ok();
    assert_eq!(
        r.after("idle", 8),
        [
            "idle 16",
            "idle 16",
            "idle 16",
            "reshape w1 80 60",
            "display w1 16",
            "key 99 0 0 mods=0",
            "keyup 99 0 0 mods=0",
            // Two glutPostRedisplay calls, one display.
            "display w1 32",
        ]
    );
    assert_eq!(
        r.lines.iter().filter(|l| l.starts_with("display")).count(),
        3
    );
}

#[test]
fn capture_steps_write_the_current_frame() {
    let r = run(
        "capture",
        "basic",
        "capture before.png; key c; capture after.ppm",
        &[],
    );
    r.ok();
    let before = compare::Image::read_png(&r.dir.join("before.png")).unwrap();
    let after = compare::Image::read_ppm(&r.dir.join("after.ppm")).unwrap();
    // The clear colour: (shade, 0.5, 1 - shade) with shade 0, then 1.
    assert_eq!(before.pixel(0, 0), [0, 128, 255]);
    assert_eq!(after.pixel(0, 0), [255, 128, 0]);
    assert_eq!((before.width, before.height), (64, 48));
}

#[test]
fn softgl_capture_without_a_frame_number_is_written_at_the_end_of_the_script() {
    let r = run(
        "capture-end",
        "basic",
        "key c",
        &[("SOFTGL_CAPTURE", "end.png")],
    );
    r.ok();
    assert_eq!(
        compare::Image::read_png(&r.dir.join("end.png"))
            .unwrap()
            .pixel(5, 5),
        [255, 128, 0]
    );
    // With a frame number, that frame (frame 1 is before the script).
    let r = run(
        "capture-frame",
        "basic",
        "key c",
        &[("SOFTGL_CAPTURE", "f1.png"), ("SOFTGL_CAPTURE_FRAME", "1")],
    );
    r.ok();
    assert_eq!(
        compare::Image::read_png(&r.dir.join("f1.png"))
            .unwrap()
            .pixel(5, 5),
        [0, 128, 255]
    );
    assert!(
        !r.lines.iter().any(|l| l.starts_with("key")),
        "{:#?}",
        r.lines
    );
}

#[test]
fn quit_follows_glut_action_on_window_close() {
    // Default (GLUT_ACTION_EXIT): the close callback, then exit 0; the rest is not run.
    let r = run("quit-exit", "basic", "quit; key a", &[]);
    r.ok();
    assert_eq!(r.lines.last().unwrap(), "close w1");
    // GLUT_ACTION_GLUTMAINLOOP_RETURNS: glutMainLoop returns.
    let r = run("quit-returns", "returns", "quit; key a", &[]);
    r.ok();
    assert_eq!(r.after("close", 2), ["close w1", "after main loop"]);
    // GLUT_ACTION_CONTINUE_EXECUTION with two windows: the loop goes on until none is left
    // ('d' destroys window 2; input goes to window 1, the first one open).
    let r = run(
        "quit-continue",
        "continue",
        "key d; key a; quit; key a",
        &[],
    );
    r.ok();
    assert_eq!(
        r.after("key 100", 5),
        [
            "key 100 0 0 mods=0",
            "keyup 100 0 0 mods=0",
            "key 97 0 0 mods=0",
            "keyup 97 0 0 mods=0",
            "close w1",
        ]
    );
    assert_eq!(r.lines.last().unwrap(), "after main loop");
}

#[test]
fn two_windows_each_with_their_own_callbacks_and_context() {
    let r = run("two-windows", "continue", "key a", &[]);
    r.ok();
    assert_eq!(
        r.lines[..9],
        [
            "menus 1 2 items=3",
            "reshape w1 64 48",
            "reshape w2 32 16",
            "status w1 1",
            "status w2 1",
            "display w1 0",
            "state w1 line width 1",
            "display w2 16",
            "state w2 line width 3",
        ]
    );
    // `window N` sends later steps to window N; each window keeps its own size.
    let r = run(
        "window-step",
        "continue",
        "window 2; reshape 40 20; window 1; reshape 50 30",
        &[],
    );
    r.ok();
    assert_eq!(
        r.after("reshape w2 40", 4),
        [
            "reshape w2 40 20",
            "display w2 32",
            "reshape w1 50 30",
            "display w1 48"
        ]
    );
}

#[test]
fn leave_main_loop_and_main_loop_event() {
    let r = run("leave", "leave", "key q; key a", &[]);
    r.ok();
    assert_eq!(
        r.after("key 113", 2),
        ["key 113 0 0 mods=0", "after main loop"]
    );
    // A program's own loop: one script step per glutMainLoopEvent; the script's end exits.
    let r = run("loopevent", "loopevent", "key a; key b", &[]);
    r.ok();
    assert_eq!(
        r.after("round 0", 10),
        [
            "round 0",
            "reshape w1 64 48",
            "status w1 1",
            "display w1 0",
            "key 97 0 0 mods=0",
            "keyup 97 0 0 mods=0",
            "round 1",
            "key 98 0 0 mods=0",
            "keyup 98 0 0 mods=0",
            "round 2",
        ]
    );
}

#[test]
fn an_animation_gives_the_same_frames_every_run() {
    let capture = |name: &str, frame: &str| {
        let r = run(
            name,
            "animate",
            "",
            &[("SOFTGL_CAPTURE", "f.png"), ("SOFTGL_CAPTURE_FRAME", frame)],
        );
        r.ok();
        (std::fs::read(r.dir.join("f.png")).unwrap(), r.lines)
    };
    let (a5, log5) = capture("anim-5a", "5");
    let (b5, _) = capture("anim-5b", "5");
    let (a30, _) = capture("anim-30a", "30");
    let (b30, _) = capture("anim-30b", "30");
    assert_eq!(a5, b5);
    assert_eq!(a30, b30);
    assert_ne!(a5, a30);
    // A 20 ms timer on the virtual clock: each tick at exactly 20 ms more.
    let ticks: Vec<&str> = log5
        .iter()
        .filter(|l| l.starts_with("timer"))
        .map(String::as_str)
        .collect();
    assert_eq!(
        ticks,
        ["timer 1 20", "timer 2 40", "timer 3 60", "timer 4 80"]
    );
}

#[test]
fn malformed_scripts_exit_2_naming_the_step() {
    for (script, needle) in [
        (
            "key a; kye b",
            "SOFTGL_EVENTS step 2 ('kye b'): unknown step",
        ),
        (
            "click left 1",
            "SOFTGL_EVENTS step 1 ('click left 1'): expected",
        ),
        (
            "menu left 1",
            "SOFTGL_EVENTS step 1 ('menu left 1'): no menu is attached",
        ),
        (
            "key a; menu right 4",
            "SOFTGL_EVENTS step 2 ('menu right 4'): the menu has 3 item(s)",
        ),
        ("menu right 2", "is a submenu"),
        (
            "window 3",
            "SOFTGL_EVENTS step 1 ('window 3'): there is no window 3",
        ),
        ("window x", "window ids are whole numbers"),
    ] {
        let r = run("bad", "basic", script, &[]);
        assert_eq!(r.status, Some(2), "{script}: {}", r.stderr);
        assert!(r.stderr.contains(needle), "{script}: {}", r.stderr);
    }
}

#[test]
fn window_management_headless() {
    let r = run(
        "manage",
        "manage",
        "key h; key u; key f; key g; key p; key w; key k",
        &[],
    );
    r.ok();
    // glutGetModifiers outside an input callback: freeglut's warning and -1.
    assert!(r.lines.contains(&"outside -1".to_string()));
    assert!(
        r.stderr
            .contains("glutGetModifiers() called outside an input callback")
    );
    let log: Vec<&str> = r
        .lines
        .iter()
        .map(String::as_str)
        .filter(|l| !l.starts_with("key") && !l.starts_with("fullscreen"))
        .collect();
    let k = log.iter().position(|l| l.starts_with("display")).unwrap();
    assert_eq!(
        log[k..],
        [
            "display w1 0",
            // h: hidden (the visibility callback), u: shown again, and redrawn.
            "geometry 0 0 64 48",
            "visibility w1 0",
            "geometry 0 0 64 48",
            "visibility w1 1",
            "display w1 16",
            // f: full screen is the (headless) screen, 1920x1080; g: back.
            "geometry 0 0 1920 1080",
            "reshape w1 1920 1080",
            "display w1 32",
            "geometry 0 0 64 48",
            "reshape w1 64 48",
            "display w1 48",
            // p: glutPositionWindow + glutReshapeWindow.
            "geometry 30 40 100 50",
            "reshape w1 100 50",
            "display w1 64",
            // w: glutWarpPointer moves the pointer (passive motion, as X reports it).
            "geometry 30 40 100 50",
            "passive 11 13",
            "geometry 30 40 100 50",
        ]
    );
    assert!(r.lines.iter().any(|l| l == "fullscreen 1 cursor 100"));
    // k: glutSetCursor(GLUT_CURSOR_CROSSHAIR) is what GLUT_WINDOW_CURSOR reports.
    assert!(r.lines.iter().any(|l| l == "fullscreen 0 cursor 9"));
}

//! How a headless run ends, and the GLUT calls test harnesses make before their window.
//!
//! - `tests/c/run_end.c`: the frame to capture (`SOFTGL_CAPTURE` with or without
//!   `SOFTGL_CAPTURE_FRAME`, or the default first frame to `<program>.png`) is written at
//!   its swap or flush, and the run ends (exit 0) only when that callback returns to
//!   GLUT's loop: code after the swap runs and sees the frame. A program that leaves the
//!   loop itself (`glutLeaveMainLoop` with `GLUT_ACTION_GLUTMAINLOOP_RETURNS`, its window
//!   destroyed), calls `exit`, or never enters the loop ends as it says, with its status.
//! - `tests/c/glut_context.c`: `glutInitContextVersion`/`Flags`/`Profile` are read back by
//!   `glutGet`; a version above GL_VERSION's is refused at `glutCreateWindow` as freeglut
//!   refuses a context it cannot create ("Unable to create OpenGL M.m context (flags F,
//!   profile P)", exit 1); `glutInitErrorFunc` and `glutInitWarningFunc` handlers get
//!   GLUT's messages instead of stderr.
mod common;
#[path = "common/compare.rs"]
mod compare;

use std::path::{Path, PathBuf};
use std::process::Output;
use std::sync::OnceLock;

fn build(name: &str) -> PathBuf {
    let dir = common::scratch(&format!("run-end-build-{name}"));
    let exe = dir.join(name);
    common::compile_c(
        &common::repo().join(format!("tests/c/{name}.c")),
        &exe,
        &["-Wall", "-Werror"],
    );
    exe
}

fn run_end() -> &'static Path {
    static EXE: OnceLock<PathBuf> = OnceLock::new();
    EXE.get_or_init(|| build("run_end"))
}

fn glut_context() -> &'static Path {
    static EXE: OnceLock<PathBuf> = OnceLock::new();
    EXE.get_or_init(|| build("glut_context"))
}

struct Run {
    out: Output,
    dir: PathBuf,
}

impl Run {
    fn status(&self) -> Option<i32> {
        self.out.status.code()
    }
    fn stdout(&self) -> Vec<String> {
        String::from_utf8_lossy(&self.out.stdout)
            .lines()
            .map(str::to_string)
            .collect()
    }
    fn stderr(&self) -> String {
        String::from_utf8_lossy(&self.out.stderr).into_owned()
    }
    fn expect(&self, status: i32, lines: &[&str]) {
        assert_eq!(
            (self.status(), self.stdout()),
            (Some(status), lines.iter().map(|s| s.to_string()).collect()),
            "stderr: {}",
            self.stderr()
        );
    }
    /// The captured image's top-left pixel (RGB).
    fn captured(&self, file: &str) -> [u8; 3] {
        let img = compare::Image::read_png(&self.dir.join(file))
            .unwrap_or_else(|e| panic!("{file} was not written: {e}; stderr: {}", self.stderr()));
        img.pixel(0, 0)
    }
}

fn run(exe: &Path, test: &str, args: &[&str], env: &[(&str, &str)]) -> Run {
    let dir = common::scratch(&format!("run-end-{test}"));
    let mut cmd = std::process::Command::new(exe);
    cmd.args(args)
        .current_dir(&dir)
        .env("SOFTGL_HEADLESS", "1")
        .env_remove("DISPLAY")
        .env_remove("SOFTGL_EVENTS")
        .env_remove("SOFTGL_CAPTURE")
        .env_remove("SOFTGL_CAPTURE_FRAME");
    for (k, v) in env {
        cmd.env(k, v);
    }
    let out = cmd.output().expect("running the program");
    Run { out, dir }
}

fn capture(test: &str, variant: &str) -> Run {
    run(
        run_end(),
        test,
        &[variant],
        &[("SOFTGL_CAPTURE", "out.png")],
    )
}

/// Frame n clears to red n * 40.
fn frame_color(n: u8) -> [u8; 3] {
    [n * 40, 0, 255]
}

#[test]
fn code_after_the_captured_swap_runs_before_the_run_ends() {
    let r = capture("after-swap", "after-swap");
    r.expect(
        0,
        &["frame 1 read after the swap: 40 0 255", "display returns"],
    );
    assert_eq!(r.captured("out.png"), frame_color(1));
}

#[test]
fn a_later_capture_frame_ends_the_run_after_its_callback() {
    let r = run(
        run_end(),
        "frame-3",
        &["after-swap"],
        &[("SOFTGL_CAPTURE", "out.png"), ("SOFTGL_CAPTURE_FRAME", "3")],
    );
    r.expect(
        0,
        &[
            "frame 1 read after the swap: 40 0 255",
            "display returns",
            "frame 2 read after the swap: 80 0 255",
            "display returns",
            "frame 3 read after the swap: 120 0 255",
            "display returns",
        ],
    );
    assert_eq!(r.captured("out.png"), frame_color(3));
}

#[test]
fn the_default_headless_run_also_ends_after_the_callback() {
    let r = run(run_end(), "default", &["after-swap"], &[]);
    r.expect(
        0,
        &["frame 1 read after the swap: 40 0 255", "display returns"],
    );
    assert_eq!(r.captured("run_end.png"), frame_color(1));
    assert!(
        r.stderr().contains("wrote frame 1 to run_end.png"),
        "{}",
        r.stderr()
    );
}

#[test]
fn a_single_buffered_frame_ends_at_its_flush_and_the_run_after_the_callback() {
    let r = capture("single", "single");
    r.expect(0, &["frame 1 read after the swap: 40 0 255"]);
    assert_eq!(r.captured("out.png"), frame_color(1));
}

#[test]
fn glut_main_loop_returns_after_leave_main_loop_when_asked_to() {
    let r = capture("leave-returns", "leave-returns");
    r.expect(
        7,
        &[
            "frame 1 read after the swap: 40 0 255",
            "leaving the loop",
            "display returns",
            "glutMainLoop returned; main returns 7",
        ],
    );
    assert_eq!(r.captured("out.png"), frame_color(1));
}

#[test]
fn leave_main_loop_with_action_exit_exits_0_from_glut_main_loop() {
    let r = capture("leave-exit", "leave-exit");
    r.expect(
        0,
        &[
            "frame 1 read after the swap: 40 0 255",
            "leaving the loop",
            "display returns",
        ],
    );
}

#[test]
fn destroying_the_last_window_lets_the_program_end_as_it_says() {
    let r = capture("destroy", "destroy");
    r.expect(
        7,
        &[
            "frame 1 read after the swap: 40 0 255",
            "window destroyed",
            "glutMainLoop returned; main returns 7",
        ],
    );
    assert_eq!(r.captured("out.png"), frame_color(1));
}

#[test]
fn exit_in_the_callback_gives_the_programs_status() {
    let r = capture("exit", "exit-in-callback");
    r.expect(4, &["frame 1 read after the swap: 40 0 255", "exit(4)"]);
    assert_eq!(r.captured("out.png"), frame_color(1));
}

#[test]
fn a_program_that_never_enters_the_loop_ends_as_it_says() {
    let r = capture("no-loop", "no-loop");
    r.expect(
        5,
        &[
            "frame 1 read after the swap: 40 0 255",
            "main returns 5 without entering the loop",
        ],
    );
    assert_eq!(r.captured("out.png"), frame_color(1));
}

#[test]
fn a_frame_captured_before_the_loop_ends_the_run_when_the_loop_is_entered() {
    let r = capture("swap-then-loop", "swap-then-loop");
    r.expect(0, &["entering the loop"]);
    assert_eq!(r.captured("out.png"), frame_color(1));
}

fn context(test: &str, args: &[&str]) -> Run {
    run(glut_context(), test, args, &[("SOFTGL_CAPTURE", "out.png")])
}

/// GL_VERSION's major and minor, as the program prints them once its window is made
/// (found once: the tests asking run in parallel, and each run empties its folder).
fn implemented_version() -> (i32, i32) {
    static VERSION: OnceLock<(i32, i32)> = OnceLock::new();
    *VERSION.get_or_init(read_version)
}

fn read_version() -> (i32, i32) {
    let r = context("version", &["1", "0", "0", "0"]);
    let line = r
        .stdout()
        .into_iter()
        .find_map(|l| l.strip_prefix("created; GL_VERSION ").map(str::to_string))
        .unwrap_or_else(|| panic!("no window: {:?} {}", r.stdout(), r.stderr()));
    let number = line.split(' ').next().unwrap().to_string();
    let (major, minor) = number.split_once('.').unwrap();
    (major.parse().unwrap(), minor.parse().unwrap())
}

#[test]
fn context_requests_read_back_and_up_to_gl_version_are_granted() {
    let (major, minor) = implemented_version();
    let (ma, mi) = (major.to_string(), minor.to_string());
    // The compatibility profile, the debug flag; and a core profile below 3.2, which
    // GLX_ARB_create_context_profile ignores (freeglut asks for a legacy context).
    for (args, asked) in [
        (vec!["1", "0", "0", "0"], "asked for 1.0 flags 0 profile 0"),
        (
            vec![&ma, &mi, "1", "2"],
            &*format!("asked for {major}.{minor} flags 1 profile 2"),
        ),
        (vec!["1", "1", "0", "1"], "asked for 1.1 flags 0 profile 1"),
    ] {
        let r = context("granted", &args);
        assert_eq!(r.status(), Some(0), "{args:?}: {}", r.stderr());
        let out = r.stdout();
        assert_eq!(out[0], asked);
        assert!(out[1].starts_with("created; GL_VERSION "), "{out:?}");
    }
}

#[test]
fn a_version_above_gl_version_is_refused_as_freeglut_refuses_it() {
    let (major, minor) = implemented_version();
    let next = format!("{}", minor + 1);
    let ma = major.to_string();
    for (args, msg) in [
        (
            vec![ma.as_str(), next.as_str(), "0", "0"],
            format!(
                "Unable to create OpenGL {major}.{} context (flags 0, profile 0)",
                minor + 1
            ),
        ),
        (
            vec!["3", "2", "2", "1"],
            "Unable to create OpenGL 3.2 context (flags 2, profile 1)".to_string(),
        ),
    ] {
        let r = context("refused", &args);
        assert_eq!(r.status(), Some(1), "{args:?}: {:?}", r.stdout());
        assert!(r.stderr().contains(&msg), "{args:?}: {}", r.stderr());
        assert!(
            !r.stdout().iter().any(|l| l.starts_with("created")),
            "{:?}",
            r.stdout()
        );
    }
}

#[test]
fn error_and_warning_handlers_get_glut_messages() {
    let r = context(
        "handlers",
        &["9", "9", "0", "0", "error-func", "warning-func"],
    );
    r.expect(
        1,
        &[
            "warning handler: illegal glutInit() reinitialization attempt; ignored",
            "asked for 9.9 flags 0 profile 0",
            "error handler: Unable to create OpenGL 9.9 context (flags 0, profile 0)",
        ],
    );
    assert!(
        !r.stderr().contains("reinitialization") && !r.stderr().contains("Unable"),
        "messages went to stderr too: {}",
        r.stderr()
    );
    // Without handlers they go to stderr.
    let r = context("no-handlers", &["9", "9", "0", "0"]);
    assert!(
        r.stderr()
            .contains("WARNING: illegal glutInit() reinitialization attempt")
    );
    assert!(r.stderr().contains("Unable to create OpenGL 9.9 context"));
}

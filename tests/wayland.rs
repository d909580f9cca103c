//! The window backend on Wayland: a private, headless Weston compositor (Debian's `weston`,
//! `--backend=headless-backend.so`). Weston's headless output cannot be read back or sent
//! input here, so these check the protocol a softgl program speaks (libwayland's
//! `WAYLAND_DEBUG` trace) and that the program behaves as headless:
//!
//! * the lecture's `light_sphere.c` opens an xdg toplevel titled as GLUT asked, attaches
//!   500x500 XRGB shared-memory buffers (softbuffer) and captures the same frame as headless;
//! * a scripted run of `tests/c/events.c` in a Wayland window gives the same callbacks, in
//!   the same order, as the headless run.
mod common;

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

struct Weston {
    child: Child,
    runtime: PathBuf,
    socket: String,
}

impl Weston {
    fn start(name: &str) -> Weston {
        use std::os::unix::fs::PermissionsExt;
        use std::os::unix::process::CommandExt;
        let runtime = common::scratch(&format!("wayland-{name}-xdg"));
        std::fs::set_permissions(&runtime, std::fs::Permissions::from_mode(0o700)).unwrap();
        let socket = format!("softgl-{name}-{}", std::process::id());
        let child = Command::new("weston")
            .args([
                "--backend=headless-backend.so",
                &format!("--socket={socket}"),
                "--idle-time=0",
            ])
            .env("XDG_RUNTIME_DIR", &runtime)
            .env_remove("DISPLAY")
            .env_remove("WAYLAND_DISPLAY")
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .process_group(0) // its helper clients go with it
            .spawn()
            .expect("starting weston (scripts/deps.sh installs it)");
        let w = Weston {
            child,
            runtime,
            socket,
        };
        let deadline = Instant::now() + Duration::from_secs(60);
        while !w.runtime.join(&w.socket).exists() {
            assert!(Instant::now() < deadline, "weston did not start");
            std::thread::sleep(Duration::from_millis(100));
        }
        w
    }

    /// Runs `exe` as a client of this compositor, with libwayland's protocol trace.
    fn run(&self, exe: &Path, cwd: &Path, args: &[&str], env: &[(&str, &str)]) -> Output {
        let mut cmd = Command::new(exe);
        cmd.args(args)
            .current_dir(cwd)
            .env("XDG_RUNTIME_DIR", &self.runtime)
            .env("WAYLAND_DISPLAY", &self.socket)
            .env("WAYLAND_DEBUG", "1")
            .env_remove("DISPLAY")
            .env_remove("SOFTGL_HEADLESS")
            .env_remove("SOFTGL_CAPTURE")
            .env_remove("SOFTGL_CAPTURE_FRAME")
            .env_remove("SOFTGL_EVENTS");
        for (k, v) in env {
            cmd.env(k, v);
        }
        cmd.output().expect("running the client")
    }
}

impl Drop for Weston {
    fn drop(&mut self) {
        let _ = Command::new("kill")
            .args(["-TERM", "--", &format!("-{}", self.child.id())])
            .status();
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn build(name: &str, src: &Path) -> (PathBuf, PathBuf) {
    let dir = common::scratch(&format!("wayland-{name}"));
    let exe = dir.join(name);
    common::compile_c(src, &exe, &["-w"]);
    (dir, exe)
}

#[test]
fn lecture_program_opens_a_wayland_window() {
    let weston = Weston::start("lecture");
    let (dir, exe) = build(
        "light_sphere",
        &common::repo().join("c_examples/light_sphere.c"),
    );
    let headless = common::run_headless(&exe, &dir, &[("SOFTGL_CAPTURE", "headless.png")]);
    assert!(headless.status.success());
    let out = weston.run(&exe, &dir, &[], &[("SOFTGL_CAPTURE", "wayland.png")]);
    let trace = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{trace}");
    assert!(
        trace.contains(".set_title(\"Light Test\")"),
        "no xdg toplevel titled Light Test:\n{trace}"
    );
    // softbuffer's frame: 500x500, 4 bytes a pixel, format 1 (XRGB8888), attached, committed.
    assert!(
        trace.contains(".create_buffer(") && trace.contains(", 500, 500, 2000, 1)"),
        "no 500x500 XRGB buffer:\n{trace}"
    );
    assert!(trace.contains(".attach(") && trace.contains(".commit()"));
    assert_eq!(
        std::fs::read(dir.join("wayland.png")).unwrap(),
        std::fs::read(dir.join("headless.png")).unwrap()
    );
}

#[test]
fn scripted_input_in_a_wayland_window_matches_headless() {
    let weston = Weston::start("events");
    let (dir, exe) = build("events", &common::repo().join("tests/c/events.c"));
    let script = "key a; key shift+b; move 10 12; press left 10 12; move 20 22; \
                  release left 20 22; wheel up 7 8; menu right 2.2; reshape 80 60; \
                  wait 120; capture s.png";
    let out = weston.run(&exe, &dir, &["basic"], &[("SOFTGL_EVENTS", script)]);
    let trace = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{trace}");
    assert!(
        trace.contains(".set_title(\"events\")"),
        "no Wayland window:\n{trace}"
    );
    let headless = Command::new(&exe)
        .arg("basic")
        .current_dir(&dir)
        .env("SOFTGL_HEADLESS", "1")
        .env("SOFTGL_EVENTS", script)
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .unwrap();
    assert!(headless.status.success());
    let log = |o: &Output| String::from_utf8_lossy(&o.stdout).into_owned();
    assert_eq!(log(&out), log(&headless));
    assert!(log(&out).contains("menu 1 22 w1"), "{}", log(&out));
}

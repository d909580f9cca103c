//! A test in the style of piglit's GLUT framework (`tests/c/piglit_style.c`), built against
//! the **system** freeglut and Mesa headers, run headless on softgl three ways: linked to
//! libsoftgl, and linked to the system's `-lglut -lGL` run through the drop-in folder and
//! through `LD_PRELOAD`. It looks every GL function up with `glXGetProcAddressARB` (glBegin
//! included), asks for a 1.0 compatibility context, sets
//! `GLUT_ACTION_GLUTMAINLOOP_RETURNS`, draws, swaps, reads pixels after the swap, destroys
//! its window, leaves the loop, and prints its result after `glutMainLoop` returns: every
//! step must run and the result must be a pass, with the program's own exit status.
//! (The same program passes on Mesa + freeglut under Xvfb, except that Mesa's
//! `glXGetProcAddressARB` gives a function for any `gl*` name, the unknown one included;
//! softgl gives NULL, which the program prints and this test wants.)
mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

fn source() -> PathBuf {
    common::repo().join("tests/c/piglit_style.c")
}

fn cc(args: &[&str], exe: &Path) {
    assert!(
        Path::new("/usr/include/GL/freeglut.h").exists(),
        "the system freeglut headers are missing: run scripts/deps.sh"
    );
    let out = Command::new("cc")
        .args(["-Wall", "-Werror"])
        .arg(source())
        .arg("-o")
        .arg(exe)
        .args(args)
        .output()
        .expect("running cc");
    assert!(
        out.status.success(),
        "compiling piglit_style.c: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Runs the harness headless; checks every step's line, the result and the status.
fn check(exe: &Path, dir: &Path, env: &[(&str, String)]) {
    let mut cmd = Command::new(exe);
    cmd.current_dir(dir)
        .env("SOFTGL_HEADLESS", "1")
        .env_remove("DISPLAY")
        .env_remove("SOFTGL_CAPTURE")
        .env_remove("SOFTGL_CAPTURE_FRAME")
        .env_remove("SOFTGL_EVENTS");
    for (k, v) in env {
        cmd.env(k, v);
    }
    let out = cmd.output().expect("running the harness");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let lines: Vec<&str> = stdout.lines().collect();
    let expected_prefixes = [
        "dispatch: 17 functions looked up",
        "dispatch: an unknown name gives NULL",
        "GL_VERSION 1.",
        "display: drawing",
        "display: swapped; probing after the swap",
        "display: probes pass",
        "display: left the main loop",
        "main loop returned",
        "PIGLIT: {\"result\": \"pass\" }",
    ];
    assert_eq!(
        lines.len(),
        expected_prefixes.len(),
        "{exe:?} {env:?}: stdout:\n{stdout}\nstderr:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for (line, want) in lines.iter().zip(expected_prefixes) {
        assert!(
            line.starts_with(want),
            "{line:?} is not {want:?}:\n{stdout}"
        );
    }
    assert!(lines[2].contains("softgl"), "not softgl's GL: {}", lines[2]);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
}

#[test]
fn linked_to_softgl() {
    let dir = common::scratch("harness-softgl");
    let exe = dir.join("piglit_style");
    let lib = common::lib_dir().display().to_string();
    cc(
        &[
            &format!("-L{lib}"),
            &format!("-Wl,-rpath,{lib}"),
            "-lsoftgl",
            "-lm",
        ],
        &exe,
    );
    check(&exe, &dir, &[]);
}

/// Built as a piglit test is: against the system's freeglut and libGL.
fn system_build(name: &str) -> (PathBuf, PathBuf) {
    let dir = common::scratch(name);
    let exe = dir.join("piglit_style");
    cc(&["-lglut", "-lGL", "-lm"], &exe);
    (dir, exe)
}

#[test]
fn system_build_through_the_drop_in_folder() {
    let (dir, exe) = system_build("harness-drop-in");
    let drop_in = common::lib_dir().join("drop-in");
    check(
        &exe,
        &dir,
        &[("LD_LIBRARY_PATH", drop_in.display().to_string())],
    );
}

#[test]
fn system_build_with_ld_preload() {
    let (dir, exe) = system_build("harness-preload");
    let lib = common::lib_dir().join("libsoftgl.so");
    check(&exe, &dir, &[("LD_PRELOAD", lib.display().to_string())]);
}

//! GLUT's fonts against freeglut's.
//!
//! * `metrics_and_drawing_state_equal_freeglut`: `tests/c/font_metrics.c` prints every
//!   metric (`glutBitmapWidth` and `glutStrokeWidth(f)` of every code -1..256, heights,
//!   lengths of strings with '\n', Latin-1, codes a font lacks, NULL), the warnings and
//!   results of bad font handles, and, in a window, the raster position and modelview
//!   translation after each drawing call. It is built three ways: against the system's
//!   freeglut and Mesa and run under a private Xvfb (LIBGL_ALWAYS_SOFTWARE=1), which is
//!   the reference; against softgl's headers; against the system's headers but linked to
//!   softgl alone (the font handles are then copies in the executable); and the freeglut
//!   build itself run on softgl through the drop-in folder (its copies of the handles sized
//!   by the system's freeglut). The three softgl runs must print exactly what freeglut
//!   printed.
//! * `generator_reproduces_the_tables`: `scripts/gen_fonts.py --check` (the committed
//!   `src/glut/fonts/*_data.rs` are what the generator makes from the system's freeglut).
//!
//! The pixels of the bitmap fonts are compared with Mesa + freeglut's by
//! `tests/images.rs` (`c_examples/fonts.c`).

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

const PROGRAM: &str = "tests/c/font_metrics.c";

fn lines(out: &[u8]) -> Vec<String> {
    String::from_utf8_lossy(out)
        .lines()
        .map(str::to_string)
        .collect()
}

/// Builds the program against the system's freeglut and Mesa, runs it there: the
/// reference output; also returns the executable.
fn freeglut_output(dir: &Path) -> (Vec<String>, PathBuf) {
    assert!(
        Path::new("/usr/include/GL/freeglut.h").exists(),
        "the system freeglut is missing: apt-get install freeglut3-dev"
    );
    let exe = dir.join("font_metrics_freeglut");
    common::check(
        Command::new("cc")
            .arg(common::repo().join(PROGRAM))
            .arg("-o")
            .arg(&exe)
            .args(["-lglut", "-lGL", "-lm"])
            .output()
            .expect("running cc"),
        "compiling font_metrics.c against freeglut",
    );
    let xvfb = common::Xvfb::start();
    let out = common::check(
        Command::new(&exe)
            .current_dir(dir)
            .env("DISPLAY", xvfb.display())
            .env("LIBGL_ALWAYS_SOFTWARE", "1")
            .env_remove("LD_PRELOAD")
            .env_remove("LD_LIBRARY_PATH")
            .output()
            .expect("running font_metrics under freeglut"),
        "font_metrics on freeglut + Mesa",
    );
    (lines(&out.stdout), exe)
}

/// The freeglut build run on softgl through the drop-in folder.
fn drop_in_output(dir: &Path, exe: &Path) -> Vec<String> {
    let out = common::check(
        common::run_headless(
            exe,
            dir,
            &[(
                "LD_LIBRARY_PATH",
                common::lib_dir().join("drop-in").to_str().unwrap(),
            )],
        ),
        "font_metrics (freeglut build) on softgl's drop-in folder",
    );
    assert!(
        out.stderr.is_empty(),
        "the drop-in run said: {}",
        common::text(&out.stderr)
    );
    lines(&out.stdout)
}

fn softgl_output(dir: &Path, system_headers: bool) -> Vec<String> {
    let exe = dir.join(if system_headers {
        "font_metrics_system_headers"
    } else {
        "font_metrics"
    });
    let src = common::repo().join(PROGRAM);
    if system_headers {
        let shim = common::repo().join("scripts/mesa-reference/shim");
        common::compile_c_with(&src, &exe, &shim, common::lib_dir(), &[]);
    } else {
        common::compile_c(&src, &exe, &[]);
    }
    let out = common::check(
        common::run_headless(&exe, dir, &[]),
        "font_metrics on softgl",
    );
    lines(&out.stdout)
}

fn assert_same(what: &str, ours: &[String], reference: &[String]) {
    let differing: Vec<String> = ours
        .iter()
        .zip(reference)
        .filter(|(a, b)| a != b)
        .take(8)
        .map(|(a, b)| format!("  softgl:   {a}\n  freeglut: {b}"))
        .collect();
    assert!(
        differing.is_empty() && ours.len() == reference.len(),
        "{what}: {} lines, freeglut {}; first differences:\n{}",
        ours.len(),
        reference.len(),
        differing.join("\n")
    );
}

#[test]
fn metrics_and_drawing_state_equal_freeglut() {
    let dir = common::scratch("fonts-metrics");
    let (reference, freeglut_exe) = freeglut_output(&dir);
    // The reference really has everything: all fonts, the warnings, the drawing part.
    assert!(
        reference.len() > 150 && reference.last().map(String::as_str) == Some("done"),
        "freeglut's run printed only {} lines",
        reference.len()
    );
    assert!(
        reference
            .iter()
            .filter(|l| l.starts_with("warning: "))
            .count()
            >= 12
    );
    assert!(reference.iter().any(|l| l == "unpack alignment 8"));
    assert_same("softgl's headers", &softgl_output(&dir, false), &reference);
    assert_same("system headers", &softgl_output(&dir, true), &reference);
    assert_same("drop-in", &drop_in_output(&dir, &freeglut_exe), &reference);
}

#[test]
fn generator_reproduces_the_tables() {
    let lib = Path::new("/usr/lib/x86_64-linux-gnu/libglut.so.3.12");
    if !lib.exists() {
        eprintln!(
            "skipped: {} (Debian 12's freeglut) is not installed",
            lib.display()
        );
        return;
    }
    let out = Command::new("python3")
        .arg(common::repo().join("scripts/gen_fonts.py"))
        .arg("--check")
        .output()
        .expect("running python3");
    assert!(
        out.status.success(),
        "scripts/gen_fonts.py --check: {}{}",
        common::text(&out.stdout),
        common::text(&out.stderr)
    );
}

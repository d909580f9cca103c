//! softgl's own C API, the offscreen contexts of `include/softgl.h` (`src/ffi/softgl.rs`):
//!
//! - the committed header is what build.rs generates now (`SOFTGL_BLESS=1` updates it);
//! - it declares exactly the `softgl_*` functions `libsoftgl.so` exports, and compiles and
//!   links strictly as C89 and as C++ (C linkage);
//! - `tests/c/offscreen.c` (no GLUT) runs its pixel checks; `tests/c/offscreen_glut.c`
//!   mixes an offscreen context with a GLUT window, single- and double-buffered, and the
//!   captured frame is the window's.
mod common;
#[path = "common/compare.rs"]
mod compare;

use std::collections::BTreeSet;
use std::fs;
use std::path::Path;
use std::process::Command;

/// What build.rs generated from `src/ffi/softgl.rs` for this build.
const GENERATED: &str = include_str!(concat!(env!("OUT_DIR"), "/softgl.h"));

fn header_path() -> std::path::PathBuf {
    common::repo().join("include/softgl.h")
}

use common::{check, text};

#[test]
fn header_is_up_to_date() {
    let path = header_path();
    let committed = fs::read_to_string(&path).unwrap_or_default();
    if committed == GENERATED {
        return;
    }
    if std::env::var_os("SOFTGL_BLESS").is_some_and(|v| v == "1") {
        fs::write(&path, GENERATED).unwrap();
        eprintln!("updated {}", path.display());
        return;
    }
    let line = committed
        .lines()
        .zip(GENERATED.lines())
        .position(|(a, b)| a != b)
        .unwrap_or_else(|| committed.lines().count().min(GENERATED.lines().count()));
    panic!(
        "{} is not what build.rs generates from src/ffi/softgl.rs (they differ from line \
         {}:\n  committed: {:?}\n  generated: {:?}).\nUpdate it: SOFTGL_BLESS=1 cargo test \
         --release --test offscreen header_is_up_to_date",
        path.display(),
        line + 1,
        committed.lines().nth(line).unwrap_or("<end>"),
        GENERATED.lines().nth(line).unwrap_or("<end>"),
    );
}

/// `src` without its `/* */` comments.
fn strip_comments(src: &str) -> String {
    let mut out = String::new();
    let mut rest = src;
    while let Some(i) = rest.find("/*") {
        out.push_str(&rest[..i]);
        match rest[i + 2..].find("*/") {
            Some(j) => rest = &rest[i + 2 + j + 2..],
            None => {
                rest = "";
            }
        }
    }
    out.push_str(rest);
    out
}

/// The functions the header declares: every `softgl_name (` outside comments.
fn declared() -> BTreeSet<String> {
    let src = strip_comments(&fs::read_to_string(header_path()).unwrap());
    let mut names = BTreeSet::new();
    let mut rest = src.as_str();
    while let Some(i) = rest.find("softgl_") {
        let after = &rest[i..];
        let end = after
            .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .unwrap_or(after.len());
        let before_ok = rest[..i]
            .chars()
            .last()
            .is_none_or(|c| !(c.is_ascii_alphanumeric() || c == '_'));
        if before_ok && after[end..].trim_start().starts_with('(') {
            names.insert(after[..end].to_string());
        }
        rest = &after[end..];
    }
    names
}

/// The `softgl_*` functions libsoftgl.so exports.
fn exported() -> BTreeSet<String> {
    let lib = common::lib_dir().join("libsoftgl.so");
    let out = check(
        Command::new("nm")
            .args(["-D", "--defined-only"])
            .arg(&lib)
            .output()
            .expect("running nm"),
        "nm -D --defined-only libsoftgl.so",
    );
    text(&out.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2))
        .map(|s| s.split('@').next().unwrap().to_string())
        .filter(|s| s.starts_with("softgl_"))
        .collect()
}

#[test]
fn header_declares_exactly_the_exports() {
    let declared = declared();
    let exported = exported();
    assert!(
        declared.len() >= 8,
        "only {} functions read from include/softgl.h: {declared:?}",
        declared.len()
    );
    let undeclared: Vec<_> = exported.difference(&declared).collect();
    let missing: Vec<_> = declared.difference(&exported).collect();
    assert!(
        undeclared.is_empty() && missing.is_empty(),
        "exported by libsoftgl.so but not declared in include/softgl.h: {undeclared:?}\n\
         declared in include/softgl.h but not exported: {missing:?}"
    );
}

/// A program referencing every declared function, compiled strictly as C89 and as C++ and
/// linked: the header is clean in both, and its names are the library's, unmangled.
#[test]
fn header_compiles_and_links_as_c89_and_cxx() {
    let dir = common::scratch("offscreen-header");
    let mut src = String::from(
        "#include <softgl.h>\n#include <GL/glu.h>\n\ntypedef void (*any_fn)(void);\n\
         any_fn every_function[] = {\n",
    );
    for name in declared() {
        src.push_str(&format!("    (any_fn){name},\n"));
    }
    src.push_str(
        "    0\n};\n\nint main(void)\n{\n    SoftglContext *c = softgl_context_create(4, 4, \
         SOFTGL_DEPTH | SOFTGL_DOUBLE | SOFTGL_ALPHA);\n    size_t n = 64;\n    \
         unsigned char px[64];\n    int ok = softgl_make_current(c) && softgl_read_rgba(c, \
         px, n) == 64;\n    glClear(GL_COLOR_BUFFER_BIT);\n    softgl_context_destroy(c);\n    \
         return ok && every_function[0] ? 0 : 1;\n}\n",
    );
    let file = dir.join("all.c");
    fs::write(&file, src).unwrap();
    let strict = [
        "-pedantic",
        "-Wall",
        "-Wextra",
        "-Werror",
        "-Wstrict-prototypes",
    ];
    let mut c89 = vec!["-std=c89"];
    c89.extend(strict);
    let exe = dir.join("all-c89");
    common::compile_c(&file, &exe, &c89);
    check(
        Command::new(&exe).output().unwrap(),
        "the C89 program using softgl.h",
    );
    let have_cxx = Command::new("g++")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !have_cxx {
        eprintln!("warning: g++ not found, the C++ check is skipped");
        return;
    }
    let lib = common::lib_dir();
    let exe = dir.join("all-cxx");
    check(
        Command::new("g++")
            .args(["-x", "c++", "-std=c++98"])
            .args(["-pedantic", "-Wall", "-Wextra", "-Werror"])
            .arg(&file)
            .arg("-o")
            .arg(&exe)
            .arg(format!("-I{}", common::repo().join("include").display()))
            .arg(format!("-L{}", lib.display()))
            .arg(format!("-Wl,-rpath,{}", lib.display()))
            .arg("-lsoftgl")
            .output()
            .expect("running g++"),
        "compiling and linking softgl.h as C++",
    );
    check(
        Command::new(&exe).output().unwrap(),
        "the C++ program using softgl.h",
    );
}

#[test]
fn offscreen_c_program() {
    let dir = common::scratch("offscreen-c");
    let exe = dir.join("offscreen");
    common::compile_c(
        &common::repo().join("tests/c/offscreen.c"),
        &exe,
        &[
            "-std=c99",
            "-pedantic",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-pthread",
        ],
    );
    let out = Command::new(&exe)
        .current_dir(&dir)
        .env_remove("DISPLAY")
        .output()
        .expect("running offscreen");
    let stdout = text(&out.stdout);
    let stderr = text(&out.stderr);
    assert!(
        out.status.success(),
        "offscreen.c failed ({}):\n{stdout}\nstderr:\n{stderr}",
        out.status
    );
    assert!(
        stdout.contains(" checks passed, 0 failed"),
        "unexpected output:\n{stdout}"
    );
    let passed: usize = stdout
        .split("offscreen: ")
        .nth(1)
        .and_then(|s| s.split_whitespace().next())
        .and_then(|n| n.parse().ok())
        .unwrap_or(0);
    assert!(passed > 400, "only {passed} checks ran:\n{stdout}");
    // Misuse is reported, one line per failed call, naming the function.
    for msg in [
        "softgl: softgl_context_create: width and height must be 1 to 16384, not 0 x 10",
        "softgl: softgl_context_create: unknown flags 0x80",
        "softgl: softgl_make_current: the context is current on another thread",
        "softgl: softgl_context_destroy: the context is current on another thread",
        "softgl: softgl_make_current: the context was current on a thread that has exited",
        "softgl: softgl_read_rgba: the destination holds 12287 bytes",
        "softgl: softgl_write_image: cannot write no-such-dir/a.png",
        "is not a softgl context (never created, or destroyed)",
    ] {
        assert!(stderr.contains(msg), "stderr lacks `{msg}`:\n{stderr}");
    }
    assert!(
        !stderr.contains("internal error"),
        "a panic was caught:\n{stderr}"
    );

    // The image files it wrote.
    let (w, h, px) = read_ppm(&dir.join("a.ppm"));
    assert_eq!((w, h), (20, 10));
    assert_eq!(pixel(&px, w, h, 0, 0), [255, 0, 0]);
    assert_eq!(pixel(&px, w, h, 19, 9), [0, 0, 255]);
    let (w, h, rgb) = read_png(&dir.join("b.png"));
    assert_eq!((w, h), (32, 32));
    assert_eq!(pixel(&rgb, w, h, 0, 0), [255, 255, 255]);
    assert_eq!(pixel(&rgb, w, h, 31, 31), [0, 0, 0]);
    let (w2, h2, ppm) = read_ppm(&dir.join("b.PPM"));
    assert_eq!((w2, h2, &ppm), (w, h, &rgb), "b.PPM and b.png differ");
}

/// The offscreen context and a GLUT window in one program; the captured frame (the first
/// single-buffered, the second double-buffered) must be the window's: 40 x 30 green with a
/// blue bottom-left quadrant.
fn glut_mix(double: bool) {
    let name = if double {
        "offscreen-glut-double"
    } else {
        "offscreen-glut-single"
    };
    let dir = common::scratch(name);
    let exe = dir.join(name);
    let mut flags = vec!["-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror"];
    if double {
        flags.push("-DOFFSCREEN_DOUBLE");
    }
    common::compile_c(
        &common::repo().join("tests/c/offscreen_glut.c"),
        &exe,
        &flags,
    );
    let frame = if double { "2" } else { "1" };
    let env = [
        ("SOFTGL_CAPTURE", "frame.ppm"),
        ("SOFTGL_CAPTURE_FRAME", frame),
    ];
    let out = common::run_headless(&exe, &dir, &env);
    let out = check(out, name);
    assert!(!text(&out.stdout).contains("FAIL"), "{}", text(&out.stdout));
    let (w, h, px) = read_ppm(&dir.join("frame.ppm"));
    assert_eq!((w, h), (40, 30), "the capture is not the window's");
    for (x, y, want) in [
        (0, 0, [0, 0, 255]),
        (19, 14, [0, 0, 255]),
        (20, 14, [0, 255, 0]),
        (19, 15, [0, 255, 0]),
        (39, 29, [0, 255, 0]),
    ] {
        assert_eq!(
            pixel(&px, w, h, x, y),
            want,
            "pixel ({x}, {y}) of the capture"
        );
    }
    assert!(
        px.chunks_exact(3).all(|p| p != [255, 0, 0]),
        "the offscreen context's red reached the window"
    );
}

#[test]
fn offscreen_with_a_single_buffered_glut_window() {
    glut_mix(false);
}

#[test]
fn offscreen_with_a_double_buffered_glut_window() {
    glut_mix(true);
}

/// Pixel (x, y), y from the bottom, of a top-row-first RGB image.
fn pixel(rgb: &[u8], w: usize, h: usize, x: usize, y: usize) -> [u8; 3] {
    let i = ((h - 1 - y) * w + x) * 3;
    [rgb[i], rgb[i + 1], rgb[i + 2]]
}

fn read_ppm(path: &Path) -> (usize, usize, Vec<u8>) {
    let img = compare::Image::read_ppm(path).unwrap_or_else(|e| panic!("{e}"));
    (img.width, img.height, img.rgb)
}

fn read_png(path: &Path) -> (usize, usize, Vec<u8>) {
    let file = fs::File::open(path).unwrap_or_else(|e| panic!("opening {}: {e}", path.display()));
    let mut reader = png::Decoder::new(std::io::BufReader::new(file))
        .read_info()
        .unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.color_type, png::ColorType::Rgb);
    buf.truncate(info.buffer_size());
    (info.width as usize, info.height as usize, buf)
}

//! softgl as a drop-in for programs built against the system's Mesa and freeglut: examples
//! from `c_examples/` compiled with the system headers and linked to the **system**
//! libraries (`-lglut -lGLU -lGL -lm`), then run headless on softgl two ways:
//!
//! - `LD_LIBRARY_PATH=<target>/release/drop-in`, whose `libGL.so.1`, `libGLU.so.1`,
//!   `libglut.so.3.12`... are links to `libsoftgl.so` (made by build.rs): the loader maps
//!   softgl once and no system GL or GLUT library at all;
//! - `LD_PRELOAD=<target>/release/libsoftgl.so`: the system libraries are loaded, but every
//!   GL, GLU and GLUT symbol of the program binds to softgl.
//!
//! Both frames must be the frame of the same program linked to softgl directly, and pass
//! the Mesa reference `tests/ref/<name>.png` under the rule of `tests/common/compare.rs`.
//! What the loader did comes from its own trace (`LD_DEBUG=libs,bindings`).
//!
//! And `tests/c/dropin_procs.c`, built with the system's `GL/glx.h` and `GL/freeglut.h`,
//! gets softgl's functions from glXGetProcAddress[ARB] and glutGetProcAddress through the
//! drop-in folder.
mod common;
#[path = "common/compare.rs"]
mod compare;

use std::path::{Path, PathBuf};
use std::process::Command;

use compare::Image;

/// The sonames build.rs links, with the library each stands for.
const SONAMES: &[&str] = &[
    "libGL.so.1",
    "libGLU.so.1",
    "libglut.so.3",
    "libglut.so.3.12",
    "libOSMesa.so.8",
    "libOpenGL.so.0",
];

/// The system libraries that must not be loaded in a drop-in run (file name prefixes).
const SYSTEM_GL_LIBS: &[&str] = &[
    "libGL.so",
    "libGLU.so",
    "libglut.so",
    "libGLX.so",
    "libGLX_",
    "libGLdispatch.so",
    "libOpenGL.so",
    "libOSMesa.so",
    "libglapi.so",
];

fn drop_in_dir() -> PathBuf {
    common::lib_dir().join("drop-in")
}

fn library() -> PathBuf {
    common::lib_dir().join("libsoftgl.so")
}

fn shim() -> PathBuf {
    common::repo().join("scripts/mesa-reference/shim")
}

#[test]
fn drop_in_folder_links_every_soname_to_the_library() {
    use std::os::unix::fs::MetadataExt;
    let lib = std::fs::metadata(library()).unwrap();
    for name in SONAMES {
        let link = drop_in_dir().join(name);
        let meta = std::fs::symlink_metadata(&link)
            .unwrap_or_else(|e| panic!("{}: {e} (build.rs makes it)", link.display()));
        assert!(
            meta.file_type().is_symlink(),
            "{} is no symlink",
            link.display()
        );
        assert_eq!(
            std::fs::read_link(&link).unwrap(),
            Path::new("../libsoftgl.so"),
            "{} does not point at ../libsoftgl.so (relative)",
            link.display()
        );
        let target = std::fs::metadata(&link).unwrap();
        assert_eq!(
            (target.dev(), target.ino()),
            (lib.dev(), lib.ino()),
            "{} is not libsoftgl.so",
            link.display()
        );
    }
}

/// Compiles `c_examples/<name>.c` against the system headers and links it to the system's
/// freeglut, GLU and libGL; checks it needs them.
fn compile_against_system(name: &str, exe: &Path) {
    for h in ["/usr/include/GL/glut.h", "/usr/include/GL/glu.h"] {
        assert!(
            Path::new(h).exists(),
            "{h} is missing: apt-get install freeglut3-dev libglu1-mesa-dev"
        );
    }
    let src = common::repo().join("c_examples").join(format!("{name}.c"));
    let out = Command::new("cc")
        .arg(&src)
        .arg("-o")
        .arg(exe)
        .arg(format!("-I{}", shim().display()))
        // Every library stays needed, used or not, as a plain `cc` makes it on Debian.
        .arg("-Wl,--no-as-needed")
        .args(["-lglut", "-lGLU", "-lGL", "-lm"])
        .output()
        .expect("running cc");
    assert!(
        out.status.success(),
        "compiling {name} against the system libraries failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let dynamic = Command::new("readelf")
        .arg("-d")
        .arg(exe)
        .output()
        .expect("running readelf");
    let dynamic = String::from_utf8_lossy(&dynamic.stdout);
    let needed: Vec<&str> = dynamic
        .lines()
        .filter(|l| l.contains("(NEEDED)"))
        .filter_map(|l| l.split('[').nth(1)?.split(']').next())
        .collect();
    for lib in ["libGL.so.1", "libGLU.so.1"] {
        assert!(
            needed.contains(&lib),
            "{name} does not need {lib}: {needed:?}"
        );
    }
    assert!(
        needed.iter().any(|l| l.starts_with("libglut.so.3")),
        "{name} needs no freeglut: {needed:?}"
    );
    assert!(
        !needed.iter().any(|l| l.contains("softgl")),
        "{name} is linked to softgl: {needed:?}"
    );
}

/// What the loader traced (`LD_DEBUG_OUTPUT` files `<prefix>.<pid>`, all of them).
fn loader_trace(prefix: &Path) -> String {
    let dir = prefix.parent().unwrap();
    let stem = prefix.file_name().unwrap().to_string_lossy().into_owned();
    let mut text = String::new();
    for entry in std::fs::read_dir(dir).unwrap().flatten() {
        let file = entry.file_name().to_string_lossy().into_owned();
        if file.starts_with(&format!("{stem}.")) {
            text.push_str(&std::fs::read_to_string(entry.path()).unwrap());
        }
    }
    assert!(
        text.contains("calling init:"),
        "no loader trace at {}.*",
        prefix.display()
    );
    text
}

/// The objects the loader initialized (mapped), by path.
fn initialized(trace: &str) -> Vec<String> {
    trace
        .lines()
        .filter_map(|l| l.split("calling init: ").nth(1))
        .map(|p| p.trim().to_string())
        .collect()
}

/// (symbol, the object it bound to) for every GL, GLU and GLUT symbol `exe` itself binds.
fn gl_bindings(trace: &str, exe: &Path) -> Vec<(String, String)> {
    let from = format!("binding file {} [0] to ", exe.display());
    let mut out = Vec::new();
    for line in trace.lines() {
        let Some(rest) = line.split_once(&from).map(|(_, r)| r) else {
            continue;
        };
        let Some((object, sym)) = rest.split_once(" [0]: normal symbol `") else {
            continue;
        };
        let sym = sym.split('\'').next().unwrap();
        if sym.starts_with("gl") {
            out.push((sym.to_string(), object.to_string()));
        }
    }
    out
}

/// Runs `exe` headless capturing to `<dir>/<tag>.png`, with the loader tracing; returns
/// the image and the trace.
fn run(exe: &Path, dir: &Path, tag: &str, env: &[(&str, &str)]) -> (PathBuf, String) {
    let png = dir.join(format!("{tag}.png"));
    let trace = dir.join(format!("ld-{tag}"));
    let mut all = vec![
        ("SOFTGL_CAPTURE", png.to_str().unwrap()),
        ("LD_DEBUG", "libs,bindings"),
        ("LD_DEBUG_OUTPUT", trace.to_str().unwrap()),
    ];
    all.extend_from_slice(env);
    let out = common::run_headless(exe, dir, &all);
    assert!(
        out.status.success(),
        "{} ({tag}) exited with {:?}\nstderr:\n{}",
        exe.display(),
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        png.exists(),
        "{} ({tag}) wrote no {}",
        exe.display(),
        png.display()
    );
    (png, loader_trace(&trace))
}

fn check_program(name: &str) {
    let folder = format!("dropin-{name}");
    let dir = common::scratch(&folder);
    let reference = common::repo().join("tests/ref").join(format!("{name}.png"));

    // The same program linked to softgl directly: the frame both other runs must give.
    let direct = dir.join(format!("{name}-softgl"));
    let src = common::repo().join("c_examples").join(format!("{name}.c"));
    common::compile_c_with(&src, &direct, &shim(), common::lib_dir(), &[]);
    let (direct_png, _) = run(&direct, &dir, "direct", &[]);
    let want = Image::read_png(&direct_png).unwrap();

    let exe = dir.join(name);
    compile_against_system(name, &exe);
    let drop_in = drop_in_dir();
    let lib = library();

    // LD_LIBRARY_PATH: softgl answers to the system's sonames, mapped once.
    let (png, trace) = run(
        &exe,
        &dir,
        "drop-in",
        &[("LD_LIBRARY_PATH", drop_in.to_str().unwrap())],
    );
    let objects = initialized(&trace);
    let ours: Vec<&String> = objects
        .iter()
        .filter(|o| Path::new(o.as_str()).starts_with(&drop_in))
        .collect();
    assert_eq!(
        ours.len(),
        1,
        "softgl is not mapped exactly once: {objects:?}"
    );
    for o in &objects {
        let file = Path::new(o).file_name().unwrap().to_string_lossy();
        assert!(
            Path::new(o).starts_with(&drop_in)
                || !SYSTEM_GL_LIBS.iter().any(|s| file.starts_with(s)),
            "{name} (drop-in) loaded the system's {o}: {objects:?}"
        );
    }
    let bindings = gl_bindings(&trace, &exe);
    assert!(
        bindings.len() >= 10,
        "{name}: few GL bindings traced: {bindings:?}"
    );
    for (sym, object) in &bindings {
        assert_eq!(object, ours[0], "{name} (drop-in): {sym} bound to {object}");
    }
    assert_eq!(
        Image::read_png(&png).unwrap(),
        want,
        "{name}: the drop-in frame differs from the directly linked one"
    );
    compare::assert_matches_reference(&format!("{folder}-drop-in"), &png, &reference);

    // LD_PRELOAD: the system libraries are there, softgl's symbols come first.
    let (png, trace) = run(
        &exe,
        &dir,
        "preload",
        &[("LD_PRELOAD", lib.to_str().unwrap())],
    );
    let objects = initialized(&trace);
    assert!(
        objects.iter().any(|o| Path::new(o) == lib),
        "{name} (preload): softgl not loaded: {objects:?}"
    );
    let bindings = gl_bindings(&trace, &exe);
    assert!(
        bindings.len() >= 10,
        "{name}: few GL bindings traced: {bindings:?}"
    );
    for (sym, object) in &bindings {
        assert!(
            Path::new(object) == lib,
            "{name} (preload): {sym} bound to {object}, not softgl"
        );
    }
    assert_eq!(
        Image::read_png(&png).unwrap(),
        want,
        "{name}: the preloaded frame differs from the directly linked one"
    );
    compare::assert_matches_reference(&format!("{folder}-preload"), &png, &reference);
}

/// `tests/c/dropin_procs.c`, built with the system's `GL/glx.h` and `GL/freeglut.h` and
/// linked to the system's libGL and freeglut, run through the drop-in folder: the
/// look-ups with the system's prototypes give softgl's functions (dlsym's addresses) for
/// softgl's names, and NULL for what softgl lacks (where Mesa's glXGetProcAddress would
/// give a stub for any `gl` name).
#[test]
fn get_proc_address_through_the_drop_in_folder() {
    let dir = common::scratch("dropin-procs");
    let exe = dir.join("dropin_procs");
    let out = Command::new("cc")
        .arg(common::repo().join("tests/c/dropin_procs.c"))
        .arg("-o")
        .arg(&exe)
        .args([
            "-Wall",
            "-Wextra",
            "-Werror",
            "-Wl,--no-as-needed",
            "-lglut",
            "-lGL",
        ])
        .output()
        .expect("running cc");
    assert!(
        out.status.success(),
        "compiling dropin_procs.c against the system libraries failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // (name, resolves through glX, resolves through glut)
    let names: &[(&str, bool, bool)] = &[
        ("glBegin", true, true),
        ("glGetString", true, true),
        ("glXGetProcAddressARB", true, true),
        ("glutInit", false, true),
        ("glutSolidSphere", false, true),
        ("gluPerspective", false, false),
        ("glFooBar", false, false),
        ("", false, false),
    ];
    let drop_in = drop_in_dir();
    let run = Command::new(&exe)
        .args(names.iter().map(|n| n.0))
        .env("LD_LIBRARY_PATH", &drop_in)
        .env("SOFTGL_HEADLESS", "1")
        .env_remove("DISPLAY")
        .output()
        .expect("running dropin_procs");
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(run.status.success(), "{:?}\n{stdout}", run.status);
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(lines.len(), names.len(), "{stdout}");
    for (line, (name, gl, glut)) in lines.iter().zip(names) {
        let v: Vec<u64> = line
            .rsplitn(5, ' ')
            .take(4)
            .map(|x| u64::from_str_radix(x, 16).unwrap())
            .collect();
        let (dlsym, arb, glx, glut_p) = (v[3], v[2], v[1], v[0]);
        assert_eq!(
            dlsym != 0,
            *gl || *glut || name.starts_with("glu"),
            "{line}"
        );
        assert_eq!(
            (arb, glx),
            if *gl { (dlsym, dlsym) } else { (0, 0) },
            "{line}"
        );
        assert_eq!(glut_p, if *glut { dlsym } else { 0 }, "{line}");
    }
}

macro_rules! programs {
    ($($name:ident),* $(,)?) => {$(
        #[test]
        fn $name() {
            check_program(stringify!($name));
        }
    )*};
}

// Both lecture programs, and image tests using GLU, GLUT shapes, lighting and the raster
// state.
programs!(
    four_spheres,
    light_sphere,
    primitives,
    glut_shapes,
    wire_shapes,
    spot_attenuation,
    depth_funcs,
);

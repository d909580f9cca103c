//! `scripts/install.sh` (and the `Makefile` calling it): softgl installed like a system
//! library, then used the ways a user would.
//!
//! * `installed_tree`: the layout (library, drop-in symlinks in `lib/softgl/`, headers in
//!   `include/softgl/`, pkg-config and CMake files, the manifest listing exactly the files);
//! * `cmake_find_package`: `tests/install/cmake/` (`find_package(softgl)`) builds the lecture
//!   program `c_examples/four_spheres.c` unchanged against `softgl::GLUT` and a GL-only
//!   program against `softgl::GL`; they run with the installed library (CMake's rpath), and
//!   the frame matches Mesa's reference (`tests/ref/four_spheres.png`, the rule of
//!   `tests/common/compare.rs`);
//! * `pkg_config_softgl`: `cc four_spheres.c $(pkg-config --cflags --libs softgl)`, run
//!   with `LD_LIBRARY_PATH=<prefix>/lib`, same comparison;
//! * `pkg_config_alternatives`: `lib/softgl/pkgconfig/` in `PKG_CONFIG_PATH` makes
//!   `pkg-config glut glu gl` give softgl (and what it builds links to the installed
//!   library), without it pkg-config does not pick softgl;
//! * `drop_in_names`: a program linked to the system's libglut/libGLU/libGL runs on softgl
//!   with `LD_LIBRARY_PATH=<prefix>/lib/softgl`;
//! * `uninstall_reinstall_and_errors`, `destdir_and_makefile`: uninstall removes exactly
//!   what was installed, re-installing works, and the failures say what is wrong.
//! * `builds_only_when_needed`: without `--no-build`, cargo runs when the library is missing
//!   or older than the sources, and not otherwise.
//!
//! Every install uses `--no-build` with `CARGO_TARGET_DIR` set to the folder the tests built
//! the library in (`common::lib_dir`). cmake and pkg-config must be installed (scripts/deps.sh);
//! the tests fail, saying so, when they are not. Work happens in
//! `target/test-scratch/install-*/`.

mod common;
#[path = "common/compare.rs"]
mod compare;

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

/// The symlinks to `../libsoftgl.so` in `PREFIX/lib/softgl/`.
const DROP_IN: &[&str] = &[
    "libGL.so.1",
    "libGLU.so.1",
    "libglut.so.3",
    "libglut.so.3.12",
    "libOSMesa.so.8",
    "libOpenGL.so.0",
    "libGL.so",
    "libGLU.so",
    "libglut.so",
    "libOSMesa.so",
];

/// The alternative pkg-config files in `PREFIX/lib/softgl/pkgconfig/`.
const ALTERNATIVES: &[&str] = &["gl", "glu", "glut", "osmesa"];

fn script() -> PathBuf {
    common::repo().join("scripts/install.sh")
}

/// Fails the test, naming scripts/deps.sh, when `tool` cannot be run.
fn need(tool: &str) {
    let ok = Command::new(tool)
        .arg("--version")
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false);
    assert!(
        ok,
        "{tool} is not installed: the install tests need it (scripts/deps.sh installs cmake, \
         make and pkg-config)"
    );
}

/// The target folder the library was built in (what `--no-build` is pointed at).
fn target_dir() -> PathBuf {
    common::lib_dir()
        .parent()
        .expect("target/release")
        .to_path_buf()
}

/// `scripts/install.sh ARGS` with `--no-build` on our target folder (and `env`).
fn install_sh(args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut cmd = Command::new("bash");
    cmd.arg(script())
        .arg("--no-build")
        .args(args)
        .env("CARGO_TARGET_DIR", target_dir())
        .env_remove("DESTDIR");
    for (k, v) in env {
        cmd.env(k, v);
    }
    cmd.output().expect("running scripts/install.sh")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// Panics with the command's output unless it succeeded; returns its stdout.
fn check(what: &str, out: Output) -> String {
    assert!(
        out.status.success(),
        "{what} failed ({:?})\nstdout:\n{}\nstderr:\n{}",
        out.status,
        text(&out.stdout),
        text(&out.stderr)
    );
    text(&out.stdout)
}

fn install(prefix: &Path) {
    check(
        &format!("scripts/install.sh --no-build {}", prefix.display()),
        install_sh(&[prefix.to_str().unwrap()], &[]),
    );
}

/// One install shared by the tests that only use it.
fn prefix() -> &'static Path {
    static PREFIX: OnceLock<PathBuf> = OnceLock::new();
    PREFIX.get_or_init(|| {
        let prefix = common::scratch("install-prefix").join("usr");
        install(&prefix);
        prefix
    })
}

/// Every file, symlink and folder under `root`, relative to it (folders end in '/').
fn tree(root: &Path) -> BTreeSet<String> {
    fn walk(root: &Path, dir: &Path, out: &mut BTreeSet<String>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            let rel = p.strip_prefix(root).unwrap().to_string_lossy().into_owned();
            let meta = std::fs::symlink_metadata(&p).unwrap();
            if meta.is_dir() {
                out.insert(format!("{rel}/"));
                walk(root, &p, out);
            } else {
                out.insert(rel);
            }
        }
    }
    let mut out = BTreeSet::new();
    if root.exists() {
        walk(root, root, &mut out);
    }
    out
}

/// The files and links the manifest lists.
fn manifest(prefix: &Path) -> BTreeSet<String> {
    let m = std::fs::read_to_string(prefix.join("share/softgl/install-manifest.txt"))
        .expect("the manifest");
    m.lines()
        .filter_map(|l| {
            l.strip_prefix("file ")
                .or_else(|| l.strip_prefix("link "))
                .map(String::from)
        })
        .collect()
}

fn version() -> String {
    let toml = std::fs::read_to_string(common::repo().join("Cargo.toml")).unwrap();
    toml.lines()
        .find_map(|l| l.strip_prefix("version = \""))
        .and_then(|v| v.strip_suffix('"'))
        .expect("version in Cargo.toml")
        .to_string()
}

/// `ldd exe` with exactly `ld_path` as LD_LIBRARY_PATH (none when empty; cargo's own, which
/// names the build tree, is never inherited). Returns where libsoftgl.so resolves.
fn ldd_softgl(exe: &Path, ld_path: &str) -> String {
    let mut cmd = Command::new("ldd");
    cmd.arg(exe).env_remove("LD_LIBRARY_PATH");
    if !ld_path.is_empty() {
        cmd.env("LD_LIBRARY_PATH", ld_path);
    }
    let out = check("ldd", cmd.output().expect("running ldd"));
    out.lines()
        .find(|l| l.contains("libsoftgl.so"))
        .unwrap_or_else(|| panic!("ldd {} shows no libsoftgl.so:\n{out}", exe.display()))
        .to_string()
}

/// Asserts ldd resolves libsoftgl.so to `PREFIX/lib/libsoftgl.so`, not the build tree's.
fn assert_uses_installed(exe: &Path, ld_path: &str, prefix: &Path) {
    let line = ldd_softgl(exe, ld_path);
    let want = prefix.join("lib/libsoftgl.so");
    assert!(
        line.contains(&format!("=> {} ", want.display())),
        "{} does not use the installed {}: {line}",
        exe.display(),
        want.display()
    );
}

/// Runs `exe` headless (LD_LIBRARY_PATH exactly `ld_path`), capturing into `dir/out.png`,
/// and compares the frame with `tests/ref/four_spheres.png`.
fn run_four_spheres(exe: &Path, dir: &Path, ld_path: &str, label: &str) {
    let out = dir.join("out.png");
    let mut cmd = Command::new(exe);
    cmd.current_dir(dir)
        .env("SOFTGL_HEADLESS", "1")
        .env("SOFTGL_CAPTURE", &out)
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .env_remove("LD_LIBRARY_PATH");
    if !ld_path.is_empty() {
        cmd.env("LD_LIBRARY_PATH", ld_path);
    }
    let run = cmd.output().expect("running four_spheres");
    // `void main` leaves the exit status undefined: only the picture counts.
    assert!(
        out.exists(),
        "{label}: four_spheres wrote no {} ({:?})\nstderr:\n{}",
        out.display(),
        run.status,
        text(&run.stderr)
    );
    compare::assert_matches_reference(
        &format!("{label}-compare"),
        &out,
        &common::repo().join("tests/ref/four_spheres.png"),
    );
}

fn pkg_config(path: Option<&Path>, args: &[&str]) -> Output {
    let mut cmd = Command::new("pkg-config");
    cmd.args(args).env_remove("PKG_CONFIG_PATH");
    if let Some(p) = path {
        cmd.env("PKG_CONFIG_PATH", p);
    }
    cmd.output().expect("running pkg-config")
}

/// `cc SRC FLAGS -o EXE` (flags split on white space, as a shell would).
fn cc(src: &Path, flags: &str, exe: &Path) {
    let out = Command::new("cc")
        .arg(src)
        .args(flags.split_whitespace())
        .arg("-o")
        .arg(exe)
        .output()
        .expect("running cc");
    check(&format!("cc {} {flags}", src.display()), out);
}

fn readelf_needed(exe: &Path) -> Vec<String> {
    let out = check(
        "readelf -d",
        Command::new("readelf")
            .arg("-d")
            .arg(exe)
            .output()
            .expect("running readelf"),
    );
    out.lines()
        .filter(|l| l.contains("(NEEDED)"))
        .filter_map(|l| Some(l.split('[').nth(1)?.trim_end_matches(']').to_string()))
        .collect()
}

#[test]
fn installed_tree() {
    let prefix = prefix();
    let lib = prefix.join("lib");
    // the library itself, as built
    assert_eq!(
        std::fs::read(lib.join("libsoftgl.so")).unwrap(),
        std::fs::read(common::lib_dir().join("libsoftgl.so")).unwrap(),
        "the installed libsoftgl.so is not the built one"
    );
    assert!(lib.join("libsoftgl.a").is_file());
    // drop-in names: relative symlinks to ../libsoftgl.so, beside, not in lib/
    for name in DROP_IN {
        let link = lib.join("softgl").join(name);
        let to = std::fs::read_link(&link)
            .unwrap_or_else(|e| panic!("{} is not a symlink: {e}", link.display()));
        assert_eq!(to, Path::new("../libsoftgl.so"), "{}", link.display());
        assert!(link.exists(), "{} dangles", link.display());
        assert!(
            !lib.join(name).exists(),
            "{name} must not be in lib/ itself (it would replace the system's GL)"
        );
    }
    // headers: every file of include/, byte for byte, under include/softgl/ only
    let src = common::repo().join("include");
    let headers = tree(&src);
    assert!(headers.contains("GL/glut.h") && headers.contains("gl/glut.h"));
    for rel in headers.iter().filter(|r| !r.ends_with('/')) {
        let installed = prefix.join("include/softgl").join(rel);
        assert_eq!(
            std::fs::read(&installed).unwrap_or_else(|e| panic!("{}: {e}", installed.display())),
            std::fs::read(src.join(rel)).unwrap(),
            "{}",
            installed.display()
        );
    }
    let include_top: BTreeSet<String> = tree(&prefix.join("include"))
        .into_iter()
        .filter(|r| !r.trim_end_matches('/').contains('/'))
        .collect();
    assert_eq!(
        include_top,
        BTreeSet::from(["softgl/".to_string()]),
        "only include/softgl/ (no GL/ beside the system's)"
    );
    // pkg-config and CMake files
    let pc = std::fs::read_to_string(lib.join("pkgconfig/softgl.pc")).unwrap();
    assert!(
        pc.contains(&format!("prefix={}\n", prefix.display())),
        "{pc}"
    );
    assert!(pc.contains(&format!("Version: {}\n", version())), "{pc}");
    assert!(pc.contains("Cflags: -I${includedir}/softgl\n"), "{pc}");
    assert!(pc.contains("Libs: -L${libdir} -lsoftgl\n"), "{pc}");
    assert!(pc.contains("Libs.private:") && pc.contains("-lm"), "{pc}");
    for alt in ALTERNATIVES {
        assert!(lib.join(format!("softgl/pkgconfig/{alt}.pc")).is_file());
        assert!(
            !lib.join(format!("pkgconfig/{alt}.pc")).exists(),
            "{alt}.pc must not be in lib/pkgconfig (it would shadow the system's)"
        );
    }
    for f in ["softglConfig.cmake", "softglConfigVersion.cmake"] {
        assert!(lib.join("cmake/softgl").join(f).is_file(), "{f}");
    }
    let cv = std::fs::read_to_string(lib.join("cmake/softgl/softglConfigVersion.cmake")).unwrap();
    assert!(
        cv.contains(&format!("set(PACKAGE_VERSION \"{}\")", version())),
        "{cv}"
    );
    // the manifest lists exactly the files and links there are
    let files: BTreeSet<String> = tree(prefix)
        .into_iter()
        .filter(|r| !r.ends_with('/'))
        .collect();
    assert_eq!(
        manifest(prefix),
        files,
        "the manifest and the installed files differ"
    );
}

#[test]
fn cmake_find_package() {
    need("cmake");
    let prefix = prefix();
    let dir = common::scratch("install-cmake");
    let build = dir.join("build");
    let project = common::repo().join("tests/install/cmake");
    let examples = common::repo().join("c_examples");
    let configure = Command::new("cmake")
        .arg("-S")
        .arg(&project)
        .arg("-B")
        .arg(&build)
        .arg(format!("-DCMAKE_PREFIX_PATH={}", prefix.display()))
        .arg(format!("-DSOFTGL_EXAMPLES={}", examples.display()))
        .arg("-DCMAKE_BUILD_TYPE=Release")
        .env_remove("LD_LIBRARY_PATH")
        .env_remove("CMAKE_PREFIX_PATH")
        .output()
        .expect("running cmake");
    let said = check("cmake (configure)", configure);
    assert!(
        said.contains(&format!("softgl {}", version())),
        "find_package(softgl) did not report the version:\n{said}"
    );
    check(
        "cmake --build",
        Command::new("cmake")
            .arg("--build")
            .arg(&build)
            .output()
            .expect("running cmake --build"),
    );
    // CMake's rpath finds the installed library: no LD_LIBRARY_PATH at all
    let four = build.join("four_spheres");
    assert_uses_installed(&four, "", prefix);
    run_four_spheres(&four, &dir, "", "install-cmake");
    let gl_only = build.join("gl_only");
    assert_uses_installed(&gl_only, "", prefix);
    let run = Command::new(&gl_only)
        .arg(dir.join("gl_only.png"))
        .env_remove("LD_LIBRARY_PATH")
        .output()
        .expect("running gl_only");
    let out = check("gl_only", run);
    assert!(out.contains("softgl"), "GL_VERSION: {out}");
    assert!(dir.join("gl_only.png").exists());
}

/// A CMake config that asks for a version softgl is not: not found.
#[test]
fn cmake_version_check() {
    need("cmake");
    let prefix = prefix();
    let dir = common::scratch("install-cmake-version");
    std::fs::write(
        dir.join("CMakeLists.txt"),
        "cmake_minimum_required(VERSION 3.13)\nproject(v NONE)\n\
         find_package(softgl 99 QUIET)\nmessage(STATUS \"found=${softgl_FOUND}\")\n\
         find_package(softgl REQUIRED)\n\
         foreach(t softgl GL GLU GLUT OSMesa)\n\
           if(NOT TARGET softgl::${t})\n message(FATAL_ERROR \"no softgl::${t}\")\n endif()\n\
         endforeach()\n",
    )
    .unwrap();
    let out = Command::new("cmake")
        .arg("-S")
        .arg(&dir)
        .arg("-B")
        .arg(dir.join("build"))
        .arg(format!("-DCMAKE_PREFIX_PATH={}", prefix.display()))
        .output()
        .expect("running cmake");
    let said = check("cmake (version check)", out);
    assert!(said.contains("found=0"), "softgl 99 was found?\n{said}");
}

#[test]
fn pkg_config_softgl() {
    need("pkg-config");
    let prefix = prefix();
    let dir = common::scratch("install-pkg-config");
    let pcdir = prefix.join("lib/pkgconfig");
    let flags = check(
        "pkg-config --cflags --libs softgl",
        pkg_config(Some(&pcdir), &["--cflags", "--libs", "softgl"]),
    );
    assert_eq!(
        flags.split_whitespace().collect::<Vec<_>>(),
        [
            format!("-I{}/include/softgl", prefix.display()),
            format!("-L{}/lib", prefix.display()),
            "-lsoftgl".to_string()
        ]
    );
    let version = check(
        "pkg-config --modversion softgl",
        pkg_config(Some(&pcdir), &["--modversion", "softgl"]),
    );
    assert_eq!(version.trim(), self::version());
    let exe = dir.join("four_spheres");
    cc(
        &common::repo().join("c_examples/four_spheres.c"),
        &flags,
        &exe,
    );
    assert_eq!(readelf_needed(&exe)[0], "libsoftgl.so");
    // the installed library, through LD_LIBRARY_PATH (softgl.pc adds no rpath)
    let ld = prefix.join("lib");
    let ld = ld.to_str().unwrap();
    assert_uses_installed(&exe, ld, prefix);
    run_four_spheres(&exe, &dir, ld, "install-pkg-config");
    // softgl.pc's folder does not also bring the alternatives
    let gl = pkg_config(Some(&pcdir), &["--cflags", "--libs", "gl"]);
    assert!(
        !text(&gl.stdout).contains("softgl"),
        "lib/pkgconfig gives softgl for gl: {}",
        text(&gl.stdout)
    );
}

#[test]
fn pkg_config_alternatives() {
    need("pkg-config");
    let prefix = prefix();
    let dir = common::scratch("install-pkg-config-alternatives");
    let alt = prefix.join("lib/softgl/pkgconfig");
    let flags = check(
        "pkg-config --cflags --libs glut glu gl",
        pkg_config(Some(&alt), &["--cflags", "--libs", "glut", "glu", "gl"]),
    );
    let softgl = check(
        "pkg-config softgl",
        pkg_config(
            Some(&prefix.join("lib/pkgconfig")),
            &["--cflags", "--libs", "softgl"],
        ),
    );
    assert_eq!(
        flags.split_whitespace().collect::<Vec<_>>(),
        softgl.split_whitespace().collect::<Vec<_>>(),
        "the alternatives' flags are not softgl's"
    );
    let osmesa = check(
        "pkg-config osmesa",
        pkg_config(Some(&alt), &["--cflags", "--libs", "osmesa"]),
    );
    assert_eq!(osmesa.trim(), softgl.trim());
    // the same names and versions as the system's files
    let versions = check(
        "pkg-config --modversion",
        pkg_config(Some(&alt), &["--modversion", "gl", "glu", "glut", "osmesa"]),
    );
    assert_eq!(
        versions.split_whitespace().collect::<Vec<_>>(),
        ["1.2", "9.0.2", "3.4.0", "8.0.0"]
    );
    // what they build links to the installed library
    let exe = dir.join("gl_only");
    cc(
        &common::repo().join("tests/install/cmake/gl_only.c"),
        &flags,
        &exe,
    );
    let needed = readelf_needed(&exe);
    assert!(
        needed.contains(&"libsoftgl.so".to_string()),
        "NEEDED: {needed:?}"
    );
    let ld = prefix.join("lib");
    assert_uses_installed(&exe, ld.to_str().unwrap(), prefix);
    let run = Command::new(&exe)
        .env("LD_LIBRARY_PATH", &ld)
        .output()
        .expect("running gl_only");
    check("gl_only (pkg-config gl)", run);
    // without that folder pkg-config does not pick softgl (the system's files, or none)
    let system = pkg_config(None, &["--cflags", "--libs", "glut", "glu", "gl"]);
    let said = text(&system.stdout) + &text(&system.stderr);
    assert!(
        !said.contains("softgl") && !said.contains(&prefix.display().to_string()),
        "pkg-config without lib/softgl/pkgconfig gives softgl: {said}"
    );
}

/// A program linked to the system's libglut, libGLU and libGL runs on softgl when
/// LD_LIBRARY_PATH names PREFIX/lib/softgl (the opt-in the folder is for).
#[test]
fn drop_in_names() {
    let prefix = prefix();
    assert!(
        Path::new("/usr/include/GL/glut.h").exists(),
        "the system GLUT is missing: scripts/deps.sh installs freeglut3-dev"
    );
    let dir = common::scratch("install-drop-in");
    let exe = dir.join("four_spheres");
    let shim = common::repo().join("scripts/mesa-reference/shim");
    cc(
        &common::repo().join("c_examples/four_spheres.c"),
        &format!("-I{} -lglut -lGLU -lGL -lm", shim.display()),
        &exe,
    );
    let needed = readelf_needed(&exe);
    assert!(
        !needed.iter().any(|n| n.contains("softgl")),
        "NEEDED: {needed:?}"
    );
    let drop = prefix.join("lib/softgl");
    let ldd = check(
        "ldd",
        Command::new("ldd")
            .arg(&exe)
            .env("LD_LIBRARY_PATH", &drop)
            .output()
            .expect("running ldd"),
    );
    for line in ldd.lines().filter(|l| {
        ["libglut.so", "libGLU.so", "libGL.so"]
            .iter()
            .any(|n| l.trim_start().starts_with(n))
    }) {
        assert!(
            line.contains(&format!("=> {}/", drop.display())),
            "not the drop-in: {line}\n{ldd}"
        );
    }
    run_four_spheres(&exe, &dir, drop.to_str().unwrap(), "install-drop-in");
}

#[test]
fn uninstall_reinstall_and_errors() {
    let dir = common::scratch("install-uninstall");
    let prefix = dir.join("prefix");
    // a foreign file, there before the install, in a folder the install also uses
    std::fs::create_dir_all(prefix.join("lib/pkgconfig")).unwrap();
    std::fs::write(prefix.join("lib/pkgconfig/other.pc"), "not ours\n").unwrap();
    let before = tree(&prefix);
    install(&prefix);
    let first = tree(&prefix);
    // installing again over it works and gives the same tree
    install(&prefix);
    assert_eq!(tree(&prefix), first, "a second install changed the tree");
    // a foreign file put into one of our folders after the install keeps that folder
    std::fs::write(prefix.join("include/softgl/GL/local.h"), "/* mine */\n").unwrap();
    let p = prefix.to_str().unwrap();
    let out = check("--uninstall", install_sh(&["--uninstall", p], &[]));
    assert!(out.contains("removed"), "{out}");
    let mut expected = before.clone();
    expected.extend(
        [
            "include/",
            "include/softgl/",
            "include/softgl/GL/",
            "include/softgl/GL/local.h",
        ]
        .map(String::from),
    );
    assert_eq!(
        tree(&prefix),
        expected,
        "uninstall left or removed the wrong files"
    );
    assert_eq!(
        std::fs::read_to_string(prefix.join("lib/pkgconfig/other.pc")).unwrap(),
        "not ours\n"
    );
    // uninstalling again: nothing installed, said clearly, non-zero
    let again = install_sh(&["--uninstall", p], &[]);
    assert!(!again.status.success());
    assert!(
        text(&again.stderr).contains("nothing to uninstall"),
        "{}",
        text(&again.stderr)
    );
    // the folders the install created go with it when empty
    std::fs::remove_file(prefix.join("include/softgl/GL/local.h")).unwrap();
    let fresh = dir.join("fresh/prefix");
    install(&fresh);
    check(
        "--uninstall",
        install_sh(&["--uninstall", fresh.to_str().unwrap()], &[]),
    );
    assert!(!fresh.exists(), "{:?} left", tree(&fresh));

    // errors
    let none = install_sh(&[], &[]);
    assert_eq!(none.status.code(), Some(2));
    assert!(
        text(&none.stderr).contains("no PREFIX"),
        "{}",
        text(&none.stderr)
    );
    let file = dir.join("a-file");
    std::fs::write(&file, "").unwrap();
    let bad = install_sh(&[file.join("prefix").to_str().unwrap()], &[]);
    assert!(!bad.status.success());
    assert!(
        text(&bad.stderr).contains("is not a folder"),
        "{}",
        text(&bad.stderr)
    );
    let unbuilt = install_sh(
        &[dir.join("p2").to_str().unwrap()],
        &[("CARGO_TARGET_DIR", dir.join("no-target").to_str().unwrap())],
    );
    assert!(!unbuilt.status.success());
    assert!(
        text(&unbuilt.stderr).contains("libsoftgl.so is missing"),
        "{}",
        text(&unbuilt.stderr)
    );
    assert!(!dir.join("p2").exists());
    let relative = install_sh(
        &["usr"],
        &[("DESTDIR", dir.join("stage").to_str().unwrap())],
    );
    assert!(!relative.status.success());
    assert!(
        text(&relative.stderr).contains("must be absolute"),
        "{}",
        text(&relative.stderr)
    );
}

#[test]
fn destdir_and_makefile() {
    need("make");
    let dir = common::scratch("install-destdir");
    // DESTDIR: the files go under it, but name the final prefix
    let stage = dir.join("stage");
    let st = stage.to_str().unwrap();
    check(
        "DESTDIR install",
        install_sh(&["/opt/softgl-test"], &[("DESTDIR", st)]),
    );
    let staged = stage.join("opt/softgl-test");
    let pc = std::fs::read_to_string(staged.join("lib/pkgconfig/softgl.pc")).unwrap();
    assert!(pc.contains("prefix=/opt/softgl-test\n"), "{pc}");
    assert!(staged.join("lib/libsoftgl.so").is_file());
    assert!(!Path::new("/opt/softgl-test").exists());
    check(
        "DESTDIR uninstall",
        install_sh(&["--uninstall", "/opt/softgl-test"], &[("DESTDIR", st)]),
    );
    assert!(!staged.exists(), "left: {:?}", tree(&staged));

    // make install / make uninstall
    let prefix = dir.join("made");
    let make = |goal: &str| {
        Command::new("make")
            .arg("-C")
            .arg(common::repo())
            .arg(goal)
            .arg(format!("PREFIX={}", prefix.display()))
            .arg("NO_BUILD=1")
            .env("CARGO_TARGET_DIR", target_dir())
            .env_remove("DESTDIR")
            .env_remove("MAKEFLAGS")
            .output()
            .expect("running make")
    };
    check("make install", make("install"));
    assert!(prefix.join("lib/libsoftgl.so").is_file());
    assert!(prefix.join("lib/cmake/softgl/softglConfig.cmake").is_file());
    check("make uninstall", make("uninstall"));
    assert!(!prefix.exists(), "left: {:?}", tree(&prefix));
}

/// Without `--no-build` the script runs `cargo build --release --lib` (in the repository,
/// with the absolute `CARGO_TARGET_DIR`) when the library is missing or older than the
/// sources, and not when it is up to date. `CARGO` is a stand-in that logs its call and
/// "builds" by copying the real library.
#[test]
fn builds_only_when_needed() {
    let dir = common::scratch("install-build");
    let log = dir.join("cargo.log");
    let fake = dir.join("fake-cargo");
    let lib = common::lib_dir();
    std::fs::write(
        &fake,
        format!(
            "#!/bin/sh\necho \"$PWD|$*|$CARGO_TARGET_DIR\" >>'{log}'\n\
             mkdir -p \"$CARGO_TARGET_DIR/release\"\n\
             cp '{so}' '{a}' \"$CARGO_TARGET_DIR/release/\"\n",
            log = log.display(),
            so = lib.join("libsoftgl.so").display(),
            a = lib.join("libsoftgl.a").display(),
        ),
    )
    .unwrap();
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&fake, std::fs::Permissions::from_mode(0o755)).unwrap();
    let run = |prefix: &str| {
        let out = Command::new("bash")
            .arg(script())
            .arg(dir.join(prefix))
            .current_dir(&dir)
            .env("CARGO", &fake)
            .env("CARGO_TARGET_DIR", "target") // relative: to the caller's folder
            .env_remove("DESTDIR")
            .env_remove("SUDO_USER")
            .output()
            .expect("running scripts/install.sh");
        check("scripts/install.sh (building)", out);
        std::fs::read_to_string(&log).unwrap_or_default()
    };
    let first = run("p1");
    assert_eq!(
        first.trim(),
        format!(
            "{}|build --release --lib|{}",
            common::repo().display(),
            dir.join("target").display()
        ),
        "the build was not run as expected"
    );
    assert!(dir.join("p1/lib/libsoftgl.so").is_file());
    // now built and newer than the sources: no second build
    let second = run("p2");
    assert_eq!(second, first, "cargo ran again for an up-to-date library");
    assert!(dir.join("p2/lib/libsoftgl.so").is_file());
}

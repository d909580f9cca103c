//! Function lookup by name and the GL_VERSION / GL_EXTENSIONS strings, against the library's
//! exports (`nm -D --defined-only libsoftgl.so`) and the system's `GL/gl.h` and `GL/glext.h`
//! (which functions each GL version and extension has, and their prototypes):
//!
//! - build.rs's name lists are exactly the exports;
//! - every exported `gl*`/`glX*` function resolves through glXGetProcAddressARB,
//!   glXGetProcAddress, softgl_get_proc_address and glutGetProcAddress to the address dlsym
//!   gives, every `glut*` one through glutGetProcAddress only; anything else gives NULL
//!   (NULL too, without a crash);
//! - a name the headers declare resolves iff softgl exports it or it belongs to an extension
//!   GL_EXTENSIONS lists, and then to a core function of the same prototype;
//! - GL_VERSION is the highest version whose functions (and those of every version below)
//!   are all exported; GL_EXTENSIONS lists the extensions whose functions all resolve, and
//!   every extension the table knows whose functions are all available;
//! - the table `src/ffi/gl_features.txt` says what the headers say.
//!
//! `tests/c/procs.c` does the look-ups (linked to libsoftgl only).
mod common;

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::io::Write;
use std::process::{Command, Stdio};

// GL_NAMES, GLUT_NAMES, ALIASES: what build.rs generated for this build.
include!(concat!(env!("OUT_DIR"), "/proc_names.rs"));

const SYSTEM_GL: &str = "/usr/include/GL";

fn gl_like(name: &str, prefix: &str) -> bool {
    name.strip_prefix(prefix)
        .is_some_and(|r| r.starts_with(|c: char| c.is_ascii_uppercase()))
}

/// Every function libsoftgl.so exports.
fn exports() -> BTreeSet<String> {
    let lib = common::lib_dir().join("libsoftgl.so");
    let out = Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(&lib)
        .output()
        .expect("running nm");
    assert!(out.status.success(), "nm {} failed", lib.display());
    let set: BTreeSet<String> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter(|l| l.split_whitespace().nth(1) == Some("T"))
        .filter_map(|l| l.split_whitespace().nth(2))
        .map(|s| s.split('@').next().unwrap().to_string())
        .collect();
    assert!(set.len() > 200, "only {} functions exported?", set.len());
    set
}

// ---- the system headers ----------------------------------------------------------------

/// A function declared in gl.h or glext.h: its return and parameter types, normalized.
#[derive(Clone, Debug, PartialEq, Eq)]
struct Proto(String);

/// One `#ifndef GL_NAME / #define GL_NAME 1 ... #endif /* GL_NAME */` block: a version or
/// an extension, with the functions it declares.
#[derive(Default)]
struct Headers {
    blocks: BTreeMap<String, Vec<String>>,
    protos: BTreeMap<String, Proto>,
}

fn read_system(name: &str) -> String {
    let path = format!("{SYSTEM_GL}/{name}");
    fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!("{path}: {e} (these tests read the system's Mesa headers: apt-get install mesa-common-dev)")
    })
}

/// A parameter or return type as the calling convention sees it, without its parameter
/// name: `const GLfloat *v` -> `f32 *`. GL's scalar types become their size and kind (GLenum
/// and GLint are both `i32`: Mesa's glTexImage3DEXT takes its internal format as a GLenum
/// where glTexImage3D has a GLint, and is the same function), GLvoid is void, `const` goes,
/// `v[16]` is a pointer.
fn normalize(param: &str) -> String {
    let spaced = param.replace('*', " * ");
    let mut tokens: Vec<String> = spaced
        .split_whitespace()
        .filter(|t| *t != "const")
        .map(str::to_string)
        .collect();
    let words = tokens.iter().filter(|t| *t != "*").count();
    if let Some(last) = tokens.last_mut() {
        if last.contains('[') {
            *last = "*".into();
        } else if words >= 2 && last != "*" {
            tokens.pop();
        }
    }
    tokens
        .iter()
        .map(|t| {
            let t = t.trim_end_matches("ARB").trim_end_matches("EXT");
            match t {
                "GLvoid" | "void" => "void",
                "GLenum" | "GLint" | "GLuint" | "GLbitfield" | "GLsizei" => "i32",
                "GLboolean" | "GLubyte" | "GLbyte" | "GLchar" => "i8",
                "GLshort" | "GLushort" => "i16",
                "GLfloat" | "GLclampf" => "f32",
                "GLdouble" | "GLclampd" => "f64",
                "GLintptr" | "GLsizeiptr" => "isize",
                other => other,
            }
            .to_string()
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// `GLAPI void APIENTRY glFoo (GLenum a, const GLfloat *v)` -> (name, prototype).
fn declaration(stmt: &str) -> Option<(String, Proto)> {
    let stmt = &stmt[stmt.find("GLAPI ")? + "GLAPI ".len()..];
    let open = stmt.find('(')?;
    let close = stmt.rfind(')')?;
    let head: Vec<&str> = stmt[..open]
        .split_whitespace()
        .filter(|t| *t != "APIENTRY" && *t != "GLAPIENTRY")
        .collect();
    let (name, ret) = head.split_last()?;
    let params: Vec<String> = stmt[open + 1..close]
        .split(',')
        .map(normalize)
        .filter(|p| p != "void")
        .collect();
    Some((
        name.to_string(),
        Proto(format!(
            "{} ({})",
            normalize(&format!("{} x", ret.join(" "))),
            params.join(", ")
        )),
    ))
}

/// `src` with its `/* */` comments blanked (newlines kept).
fn strip_comments(src: &str) -> String {
    let mut out = String::with_capacity(src.len());
    let mut rest = src;
    while let Some(i) = rest.find("/*") {
        out.push_str(&rest[..i]);
        let end = rest[i..].find("*/").map_or(rest.len(), |j| i + j + 2);
        out.extend(rest[i..end].chars().filter(|&c| c == '\n'));
        out.push(' ');
        rest = &rest[end..];
    }
    out.push_str(rest);
    out
}

fn parse_headers() -> Headers {
    let mut h = Headers::default();
    for file in ["gl.h", "glext.h"] {
        let text = strip_comments(&read_system(file));
        let lines: Vec<&str> = text.lines().collect();
        // (block, its code so far, #if depth inside it)
        let mut open: Option<(String, String, usize)> = None;
        let mut code_outside = String::new();
        for (i, line) in lines.iter().enumerate() {
            let t = line.trim();
            if let Some(name) = t.strip_prefix("#ifndef ")
                && name.starts_with("GL_")
                && lines
                    .get(i + 1)
                    .is_some_and(|n| n.trim() == format!("#define {name} 1"))
            {
                open = Some((name.to_string(), String::new(), 0));
            } else if let Some((name, code, depth)) = &mut open {
                if t.starts_with("#if") {
                    *depth += 1;
                } else if t.starts_with("#endif") && *depth > 0 {
                    *depth -= 1;
                } else if t.starts_with("#endif") {
                    let mut fns = Vec::new();
                    for stmt in code.split(';') {
                        if let Some((f, p)) = declaration(&stmt.replace('\n', " ")) {
                            fns.push(f.clone());
                            h.protos.entry(f).or_insert(p);
                        }
                    }
                    let entry = h.blocks.entry(name.clone()).or_default();
                    for f in fns {
                        if !entry.contains(&f) {
                            entry.push(f);
                        }
                    }
                    open = None;
                } else if !t.starts_with('#') {
                    code.push_str(line);
                    code.push('\n');
                }
            } else if !t.starts_with('#') {
                code_outside.push_str(line);
                code_outside.push('\n');
            }
        }
        // gl.h declares GL 1.0-1.3 outside such blocks: their prototypes.
        for stmt in code_outside.split(';') {
            if let Some((f, p)) = declaration(&stmt.replace('\n', " ")) {
                h.protos.entry(f).or_insert(p);
            }
        }
    }
    for v in [
        "GL_VERSION_1_2",
        "GL_VERSION_1_5",
        "GL_ARB_multitexture",
        "GL_EXT_bgra",
    ] {
        assert!(
            h.blocks.contains_key(v),
            "no {v} block read from the headers"
        );
    }
    assert!(h.blocks.len() > 300, "only {} blocks read", h.blocks.len());
    assert_eq!(
        h.protos.get("glActiveTextureARB"),
        h.protos.get("glActiveTexture"),
        "the prototype reader is broken"
    );
    assert_ne!(
        h.protos.get("glVertexPointerEXT"),
        h.protos.get("glVertexPointer")
    );
    h
}

/// The GL versions after 1.1, in order, with their functions (glext.h's blocks).
fn versions(h: &Headers) -> Vec<(String, Vec<String>)> {
    ["1_2", "1_3", "1_4", "1_5"]
        .iter()
        .map(|v| {
            let fns = h.blocks[&format!("GL_VERSION_{v}")].clone();
            assert!(!fns.is_empty(), "GL_VERSION_{v} has no functions?");
            (v.replace('_', "."), fns)
        })
        .collect()
}

// ---- the table -------------------------------------------------------------------------

/// `src/ffi/gl_features.txt`'s records: (kind, name, items).
fn table() -> Vec<(String, String, Vec<String>)> {
    let text = fs::read_to_string(common::repo().join("src/ffi/gl_features.txt")).unwrap();
    let mut out: Vec<(String, String, Vec<String>)> = Vec::new();
    for line in text.lines() {
        let code = line.split('#').next().unwrap();
        let mut tokens = code.split_whitespace().map(str::to_string);
        if code.starts_with(|c: char| !c.is_whitespace()) {
            let kind = tokens.next().unwrap();
            let name = tokens.next().unwrap();
            out.push((kind, name, tokens.collect()));
        } else if let Some(last) = out.last_mut() {
            last.2.extend(tokens);
        }
    }
    assert!(out.len() > 20, "only {} records in the table", out.len());
    out
}

// ---- the look-ups ----------------------------------------------------------------------

/// One name's addresses: dlsym, glXGetProcAddressARB, glXGetProcAddress,
/// softgl_get_proc_address, glutGetProcAddress (0 for NULL).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Found {
    dlsym: u64,
    arb: u64,
    glx: u64,
    softgl: u64,
    glut: u64,
    osmesa: u64,
}

struct Lookups {
    found: BTreeMap<String, Found>,
    null: Found,
    version: String,
    extensions: String,
}

/// Runs tests/c/procs.c on `names`.
fn look_up(names: &BTreeSet<String>) -> Lookups {
    // Compiled once for all the tests (which run in parallel).
    static EXE: std::sync::OnceLock<std::path::PathBuf> = std::sync::OnceLock::new();
    let exe = EXE.get_or_init(|| {
        let exe = common::scratch("procs").join("procs");
        common::compile_c(
            &common::repo().join("tests/c/procs.c"),
            &exe,
            &["-Wall", "-Wextra", "-Werror"],
        );
        exe
    });
    let mut child = Command::new(exe)
        .current_dir(exe.parent().unwrap())
        .env("SOFTGL_HEADLESS", "1")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("running procs");
    let input: String = names.iter().map(|n| format!("{n}\n")).collect();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "procs exited with {:?}\n{}{stdout}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    let mut found = BTreeMap::new();
    let mut null = None;
    let (mut version, mut extensions) = (None, None);
    for line in stdout.lines() {
        if let Some(v) = line.strip_prefix("version ") {
            version = Some(v.to_string());
            continue;
        }
        if let Some(e) = line.strip_prefix("extensions ") {
            extensions = Some(e.to_string());
            continue;
        }
        if line == "extensions" {
            extensions = Some(String::new());
            continue;
        }
        let parts: Vec<&str> = line.rsplitn(7, ' ').collect();
        assert_eq!(parts.len(), 7, "cannot read `{line}`");
        let n = |i: usize| u64::from_str_radix(parts[i], 16).unwrap();
        let f = Found {
            dlsym: n(5),
            arb: n(4),
            glx: n(3),
            softgl: n(2),
            glut: n(1),
            osmesa: n(0),
        };
        if parts[6] == "(null)" {
            null = Some(f);
        } else {
            found.insert(parts[6].to_string(), f);
        }
    }
    assert_eq!(found.len(), names.len(), "procs answered for other names");
    Lookups {
        found,
        null: null.expect("no line for the NULL name"),
        version: version.expect("no version line"),
        extensions: extensions.expect("no extensions line"),
    }
}

/// Everything the tests look up: the exports, every function the headers declare, and
/// names that are nothing.
fn all_lookups(h: &Headers) -> Lookups {
    let mut names: BTreeSet<String> = exports();
    names.extend(h.protos.keys().cloned());
    for n in UNKNOWN {
        names.insert(n.to_string());
    }
    look_up(&names)
}

/// Names that are no GL function softgl has: must give NULL every way.
const UNKNOWN: &[&str] = &[
    "",
    "glFooBar",
    "gl",
    "glbegin",
    "GLBEGIN",
    "glBegin ",
    " glBegin",
    "glBeginx",
    "glXFooBar",
    "softgl_version",
    "OSMesaCreateContext",
    "main",
    "malloc",
];

// ---- tests -----------------------------------------------------------------------------

#[test]
fn name_lists_are_the_exports() {
    let exports = exports();
    let gl: BTreeSet<&str> = exports
        .iter()
        .map(String::as_str)
        .filter(|n| gl_like(n, "gl") && !gl_like(n, "glu") && !gl_like(n, "glut"))
        .collect();
    let glut: BTreeSet<&str> = exports
        .iter()
        .map(String::as_str)
        .filter(|n| gl_like(n, "glut"))
        .collect();
    let listed: BTreeSet<&str> = GL_NAMES.iter().copied().collect();
    assert_eq!(listed.len(), GL_NAMES.len(), "a name twice in GL_NAMES");
    assert_eq!(
        listed,
        gl,
        "GL_NAMES (build.rs) is not the gl*/glX* exports: only listed {:?}, only exported {:?}",
        listed.difference(&gl).collect::<Vec<_>>(),
        gl.difference(&listed).collect::<Vec<_>>()
    );
    let listed: BTreeSet<&str> = GLUT_NAMES.iter().copied().collect();
    assert_eq!(
        listed, glut,
        "GLUT_NAMES (build.rs) is not the glut* exports"
    );
    for f in [
        "glXGetProcAddress",
        "glXGetProcAddressARB",
        "glutGetProcAddress",
    ] {
        assert!(exports.contains(f), "{f} is not exported");
    }
}

#[test]
fn every_export_resolves_to_its_address_and_nothing_else_does() {
    let h = parse_headers();
    let l = all_lookups(&h);
    let exports = exports();
    let mut checked = (0, 0, 0);
    for name in &exports {
        let f = l.found[name];
        assert_ne!(f.dlsym, 0, "dlsym finds no {name}");
        if gl_like(name, "glut") {
            assert_eq!(f.glut, f.dlsym, "glutGetProcAddress({name})");
            assert_eq!(
                (f.arb, f.glx, f.softgl, f.osmesa),
                (0, 0, 0, 0),
                "{name} is no GL function"
            );
            checked.1 += 1;
        } else if gl_like(name, "gl") && !gl_like(name, "glu") {
            assert_eq!(
                (f.arb, f.glx, f.softgl, f.glut, f.osmesa),
                (f.dlsym, f.dlsym, f.dlsym, f.dlsym, f.dlsym),
                "{name}: glXGetProcAddressARB, glXGetProcAddress, softgl_get_proc_address, \
                 glutGetProcAddress, OSMesaGetProcAddress do not all give dlsym's address"
            );
            checked.0 += 1;
        } else if name.starts_with("OSMesa") {
            // OSMesaGetProcAddress gives the OSMesa functions too, as Mesa's does.
            assert_eq!(f.osmesa, f.dlsym, "OSMesaGetProcAddress({name})");
            assert_eq!(
                f.arb | f.glx | f.softgl | f.glut,
                0,
                "{name} resolved: {f:?}"
            );
        } else {
            // GLU, softgl's own API: not GL functions.
            assert_eq!(
                f.arb | f.glx | f.softgl | f.glut | f.osmesa,
                0,
                "{name} resolved: {f:?}"
            );
            checked.2 += 1;
        }
    }
    assert!(
        checked.0 > 100 && checked.1 > 30 && checked.2 > 10,
        "{checked:?}"
    );
    for name in UNKNOWN {
        let f = l.found[*name];
        assert_eq!(
            f.arb | f.glx | f.softgl | f.glut,
            0,
            "{name:?} resolved: {f:?}"
        );
        // OSMesaCreateContext is an OSMesa function (checked with the exports).
        if !name.starts_with("OSMesa") {
            assert_eq!(f.osmesa, 0, "OSMesaGetProcAddress({name:?}) resolved");
        }
    }
    assert_eq!(
        l.null,
        Found {
            dlsym: 0,
            arb: 0,
            glx: 0,
            softgl: 0,
            glut: 0,
            osmesa: 0
        },
        "a NULL name"
    );
}

/// Every function the system headers declare resolves iff softgl exports it or it is a
/// function of an extension GL_EXTENSIONS lists; an alias resolves to a core function with
/// the same prototype (as the headers write them), which dlsym finds.
#[test]
fn aliases_are_exactly_those_of_the_listed_extensions() {
    let h = parse_headers();
    let l = all_lookups(&h);
    let exports = exports();
    let listed: BTreeSet<&str> = l.extensions.split_whitespace().collect();
    // function -> the listed extension declaring it
    let of_listed: BTreeMap<&str, &str> = h
        .blocks
        .iter()
        .filter(|(b, _)| listed.contains(b.as_str()))
        .flat_map(|(b, fns)| fns.iter().map(move |f| (f.as_str(), b.as_str())))
        .collect();
    let by_address: BTreeMap<u64, &str> = exports
        .iter()
        .map(|n| (l.found[n].dlsym, n.as_str()))
        .collect();
    let mut aliases = BTreeMap::new();
    for name in h.protos.keys() {
        let f = l.found[name];
        assert_eq!(
            (f.glx, f.softgl, f.glut, f.osmesa),
            (f.arb, f.arb, f.arb, f.arb),
            "{name}: {f:?}"
        );
        if exports.contains(name) {
            continue; // checked above
        }
        assert_eq!(f.dlsym, 0, "{name}: dlsym finds what nm does not list");
        let Some(ext) = of_listed.get(name.as_str()) else {
            assert_eq!(
                f.arb, 0,
                "{name} resolves, but is no function of a listed extension"
            );
            continue;
        };
        assert_ne!(
            f.arb, 0,
            "{name}: of a listed extension, and does not resolve"
        );
        let core = by_address
            .get(&f.arb)
            .unwrap_or_else(|| panic!("{name} resolves to {:x}, no export", f.arb));
        assert_eq!(
            h.protos.get(name),
            h.protos.get(*core),
            "{name} resolves to {core}, whose prototype differs"
        );
        // The core function is the extension's name without the vendor suffix
        // (glActiveTextureARB of GL_ARB_multitexture is glActiveTexture).
        let vendor = ext.split('_').nth(1).unwrap();
        assert_eq!(
            Some(*core),
            name.strip_suffix(vendor),
            "{name} ({ext}) resolves to {core}"
        );
        aliases.insert(name.as_str(), *core);
    }
    // build.rs's alias list is what resolves.
    let generated: BTreeMap<&str, &str> = ALIASES.iter().copied().collect();
    assert_eq!(
        aliases, generated,
        "the aliases that resolve are not build.rs's ALIASES"
    );
}

#[test]
fn gl_version_is_the_highest_complete_version() {
    let h = parse_headers();
    let l = look_up(&BTreeSet::new());
    let exports = exports();
    let mut expected = "1.1".to_string();
    let mut next_missing = None;
    for (v, fns) in versions(&h) {
        let missing: Vec<String> = fns.into_iter().filter(|f| !exports.contains(f)).collect();
        if missing.is_empty() {
            expected = v;
        } else {
            next_missing = Some((v, missing));
            break;
        }
    }
    let want = format!("{expected} softgl {}", env!("CARGO_PKG_VERSION"));
    assert_eq!(
        l.version, want,
        "GL_VERSION (the next version lacks {next_missing:?})"
    );
    // "X.Y" then a space and vendor information, as the spec asks.
    let number = l.version.split(' ').next().unwrap();
    assert!(
        number.split('.').all(|p| p.parse::<u32>().is_ok()),
        "{number}"
    );
}

#[test]
fn gl_extensions_are_the_complete_ones() {
    let h = parse_headers();
    let l = all_lookups(&h);
    let exports = exports();
    let listed: Vec<&str> = l.extensions.split_whitespace().collect();
    let set: BTreeSet<&str> = listed.iter().copied().collect();
    assert_eq!(
        set.len(),
        listed.len(),
        "an extension twice: {}",
        l.extensions
    );
    assert!(!l.extensions.starts_with(' ') && !l.extensions.ends_with(' '));
    // Every listed extension exists, and all its functions resolve.
    for ext in &listed {
        let fns = h
            .blocks
            .get(*ext)
            .unwrap_or_else(|| panic!("{ext} is listed but is in neither gl.h nor glext.h"));
        for f in fns {
            assert_ne!(
                l.found[f].arb, 0,
                "{ext} is listed, but {f} does not resolve"
            );
        }
    }
    // Every extension the table knows whose functions are all available (exported, or the
    // core function of that name without the vendor suffix is exported with the same
    // prototype) is listed.
    let differs: &[&str] = &[
        // glPolygonOffsetEXT's bias is in other units than glPolygonOffset's.
        "glPolygonOffsetEXT",
    ];
    let available = |f: &str| {
        if exports.contains(f) {
            return true;
        }
        let core = f.trim_end_matches("ARB").trim_end_matches("EXT");
        core != f
            && !differs.contains(&f)
            && exports.contains(core)
            && h.protos.get(f) == h.protos.get(core)
    };
    let mut known = 0;
    for (kind, name, _) in table() {
        if kind != "extension" {
            continue;
        }
        known += 1;
        let fns = h
            .blocks
            .get(&name)
            .unwrap_or_else(|| panic!("the table's {name} is in neither gl.h nor glext.h"));
        if !fns.is_empty() && fns.iter().all(|f| available(f)) {
            assert!(
                set.contains(name.as_str()),
                "{name}: all its functions are there, not listed"
            );
        }
    }
    assert!(known >= 20, "only {known} extensions in the table");
}

/// The table's versions are glext.h's, and each of its extensions has exactly the functions
/// the headers give it (with aliases to core functions of the same prototype).
#[test]
fn the_table_says_what_the_headers_say() {
    let h = parse_headers();
    let mut versions_seen = Vec::new();
    for (kind, name, items) in table() {
        let (block, fns): (String, BTreeSet<String>) = match kind.as_str() {
            "version" => (
                format!("GL_VERSION_{}", name.replace('.', "_")),
                items.iter().cloned().collect(),
            ),
            "extension" => {
                let mut fns = BTreeSet::new();
                for item in &items {
                    if item == "works" || item == "no" {
                        continue;
                    }
                    let fname = match item.split_once('=') {
                        Some((alias, core)) => {
                            assert!(
                                h.protos.contains_key(core),
                                "{name}: {core} is declared nowhere"
                            );
                            assert_eq!(
                                h.protos.get(alias),
                                h.protos.get(core),
                                "{name}: {alias} and {core} have different prototypes"
                            );
                            let vendor = name.split('_').nth(1).unwrap();
                            assert_eq!(
                                alias.strip_suffix(vendor),
                                Some(core),
                                "{name}: {alias} is not {core} with the suffix {vendor}"
                            );
                            alias
                        }
                        None => item.as_str(),
                    };
                    fns.insert(fname.to_string());
                }
                (name.clone(), fns)
            }
            other => panic!("a `{other}` record"),
        };
        if kind == "version" {
            versions_seen.push(name.clone());
        }
        let want: BTreeSet<String> = h
            .blocks
            .get(&block)
            .unwrap_or_else(|| panic!("no {block} in gl.h or glext.h"))
            .iter()
            .cloned()
            .collect();
        assert_eq!(
            fns, want,
            "{block}: the table's functions are not the headers'"
        );
    }
    assert_eq!(versions_seen, ["1.2", "1.3", "1.4", "1.5"]);
}

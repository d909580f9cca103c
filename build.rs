//! Generates `include/softgl.h`, the header of softgl's own C API (`src/ffi/softgl.rs`), into
//! `$OUT_DIR/softgl.h` with cbindgen. `tests/offscreen.rs` checks that the committed
//! `include/softgl.h` equals it (and `SOFTGL_BLESS=1` there updates it).
//!
//! cbindgen does not expand macros, and every exported function is defined inside `entry!`
//! (`src/ffi/mod.rs`), so this script does that one expansion itself: it parses
//! `softgl.rs`, replaces each `entry! { fn name(args) -> ret { body } ... }` by the
//! `#[no_mangle] pub extern "C" fn`s the macro makes (bodies emptied), writes the result to
//! `$OUT_DIR/softgl_api.rs`, and gives cbindgen that one file (no `cargo metadata`, no
//! crate walk). The module's `//!` documentation becomes the header's opening comment.
//!
//! It also reads every `src/ffi/*.rs` module for the functions its `entry!` blocks define
//! (the library's exports) and generates, with the table `src/ffi/gl_features.txt`:
//! - `$OUT_DIR/procs.rs` (included by `src/ffi/procs.rs`): name-to-address lookups for the
//!   `gl*`/`glX*` and the `glut*` exports and for the aliases of the extensions listed, and
//!   the GL_VERSION and GL_EXTENSIONS strings as C strings;
//! - `$OUT_DIR/proc_names.rs` (included by `src/ffi/procs.rs` and `tests/procs.rs`): the
//!   names of those exports and the aliases, as lists;
//! - `$OUT_DIR/gl_strings.rs` (included by `src/lib.rs`): the same strings for Rust.
//!
//! And it makes the drop-in folder `<target>/<profile>/drop-in/`: the sonames programs
//! linked against the system's Mesa and freeglut ask for (`libGL.so.1`...), each a relative
//! symlink to `../libsoftgl.so`.
//!
//! Nothing here reads the system's GL headers: the build works without them.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

const SRC: &str = "src/ffi/softgl.rs";
const CONFIG: &str = "cbindgen.toml";
const FFI: &str = "src/ffi";
const FEATURES: &str = "src/ffi/gl_features.txt";

/// The sonames of the drop-in folder: Mesa's (glvnd's) libGL, libOpenGL and libOSMesa, GLU,
/// and freeglut (`libglut.so.3` upstream, `libglut.so.3.12` in Debian 12).
const DROP_IN: &[&str] = &[
    "libGL.so.1",
    "libGLU.so.1",
    "libglut.so.3",
    "libglut.so.3.12",
    "libOSMesa.so.8",
    "libOpenGL.so.0",
];

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed={SRC}");
    println!("cargo:rerun-if-changed={CONFIG}");
    // The whole folder: a new module file changes the exports too.
    println!("cargo:rerun-if-changed={FFI}");
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("OUT_DIR"));
    // Without these the crate does not compile, so a failure here stops the build with its
    // reason.
    if let Err(e) = procs::generate(&out) {
        panic!("build.rs: {e}");
    }
    if let Err(e) = drop_in(&out) {
        println!("cargo:warning=drop-in folder not made: {e}");
    }
    let header = out.join("softgl.h");
    if let Err(e) = generate(&out, &header) {
        // Not fatal here (rustc reports a broken softgl.rs better); the header check fails.
        println!("cargo:warning=softgl.h not generated: {e}");
        let msg = e.replace("*/", "* /");
        std::fs::write(
            &header,
            format!("#error \"softgl.h was not generated\" /* {msg} */\n"),
        )
        .expect("writing OUT_DIR/softgl.h");
    }
}

/// `entry!`'s input: a sequence of `fn`s (with attributes and bodies).
struct Entries(Vec<syn::ItemFn>);

impl syn::parse::Parse for Entries {
    fn parse(input: syn::parse::ParseStream) -> syn::Result<Self> {
        let mut fns = Vec::new();
        while !input.is_empty() {
            fns.push(input.parse()?);
        }
        Ok(Entries(fns))
    }
}

fn generate(out: &Path, header: &Path) -> Result<(), String> {
    let text = std::fs::read_to_string(SRC).map_err(|e| format!("reading {SRC}: {e}"))?;
    let file = syn::parse_file(&text).map_err(|e| format!("parsing {SRC}: {e}"))?;

    let mut items = Vec::new();
    for item in file.items {
        match item {
            syn::Item::Macro(m) if m.mac.path.is_ident("entry") => {
                let Entries(fns) = m
                    .mac
                    .parse_body()
                    .map_err(|e| format!("reading entry! in {SRC}: {e}"))?;
                for mut f in fns {
                    f.attrs.push(syn::parse_quote!(#[no_mangle]));
                    f.vis = syn::parse_quote!(pub);
                    f.sig.abi = Some(syn::parse_quote!(extern "C"));
                    f.block.stmts.clear();
                    items.push(syn::Item::Fn(f));
                }
            }
            other => items.push(other),
        }
    }
    let api = syn::File {
        shebang: None,
        attrs: Vec::new(),
        items,
    };
    let api_path = out.join("softgl_api.rs");
    std::fs::write(
        &api_path,
        quote::ToTokens::to_token_stream(&api).to_string(),
    )
    .map_err(|e| format!("writing {}: {e}", api_path.display()))?;

    let mut config =
        cbindgen::Config::from_file(CONFIG).map_err(|e| format!("reading {CONFIG}: {e}"))?;
    config.header = Some(opening_comment(&file.attrs));
    let bindings = cbindgen::Builder::new()
        .with_config(config)
        .with_src(&api_path)
        .generate()
        .map_err(|e| format!("cbindgen: {e}"))?;
    let mut text = Vec::new();
    bindings.write(&mut text);
    let text = String::from_utf8(text).map_err(|e| format!("cbindgen wrote non-UTF-8: {e}"))?;
    let text = c89_comments(&text)?;
    std::fs::write(header, text).map_err(|e| format!("writing {}: {e}", header.display()))
}

/// cbindgen ends its `#ifdef __cplusplus` lines with `//` comments, which C89 has not:
/// they become `/* */` (include/ must compile with -std=c89 -pedantic, see tests/headers.rs).
fn c89_comments(text: &str) -> Result<String, String> {
    let mut out = String::with_capacity(text.len());
    for line in text.lines() {
        match line.find("//") {
            Some(i) if line.starts_with(['#', '}']) => {
                let comment = line[i + 2..].trim();
                out.push_str(&format!("{} /* {comment} */\n", line[..i].trim_end()));
            }
            Some(_) if !line.trim_start().starts_with('*') && !line.starts_with("/*") => {
                return Err(format!("a `//` comment cbindgen wrote: {line}"));
            }
            _ => {
                out.push_str(line);
                out.push('\n');
            }
        }
    }
    Ok(out)
}

/// The module's `//!` lines as a C comment (code fences dropped, their contents kept).
fn opening_comment(attrs: &[syn::Attribute]) -> String {
    let mut lines = Vec::new();
    for attr in attrs {
        if let syn::Meta::NameValue(nv) = &attr.meta
            && nv.path.is_ident("doc")
            && let syn::Expr::Lit(syn::ExprLit {
                lit: syn::Lit::Str(s),
                ..
            }) = &nv.value
        {
            let v = s.value();
            let line = v.strip_prefix(' ').unwrap_or(&v).trim_end();
            if !line.starts_with("```") {
                lines.push(line.replace("*/", "* /"));
            }
        }
    }
    let mut c = String::from("/*\n");
    for l in &lines {
        if l.is_empty() {
            c.push_str(" *\n");
        } else {
            c.push_str(&format!(" * {l}\n"));
        }
    }
    c.push_str(" */");
    c
}

/// Makes `<target>/<profile>/drop-in/` with the [`DROP_IN`] sonames, each a symlink to
/// `../libsoftgl.so` (dangling until the library is linked, right after this script).
/// `OUT_DIR` is `<target>/[<triple>/]<profile>/build/softgl-<hash>/out`. Idempotent: a right
/// link is left alone, anything else by that name is replaced.
fn drop_in(out: &Path) -> Result<(), String> {
    let profile = out
        .ancestors()
        .nth(3)
        .ok_or_else(|| format!("OUT_DIR {} is not <profile>/build/<pkg>/out", out.display()))?;
    let dir = profile.join("drop-in");
    std::fs::create_dir_all(&dir).map_err(|e| format!("creating {}: {e}", dir.display()))?;
    let target = Path::new("../libsoftgl.so");
    for name in DROP_IN {
        let link = dir.join(name);
        match std::fs::read_link(&link) {
            Ok(t) if t == target => continue,
            _ if std::fs::symlink_metadata(&link).is_ok() => std::fs::remove_file(&link)
                .map_err(|e| format!("removing {}: {e}", link.display()))?,
            _ => {}
        }
        symlink(target, &link).map_err(|e| format!("linking {}: {e}", link.display()))?;
    }
    Ok(())
}

#[cfg(unix)]
fn symlink(target: &Path, link: &Path) -> std::io::Result<()> {
    std::os::unix::fs::symlink(target, link)
}

#[cfg(not(unix))]
fn symlink(_: &Path, _: &Path) -> std::io::Result<()> {
    Err(std::io::Error::other("no symbolic links on this system"))
}

/// The exports, the feature table and the generated lookups.
mod procs {
    use super::*;

    /// One exported function: its name, Rust path and the `#[cfg]`s it is under.
    pub struct Export {
        pub name: String,
        pub path: String,
        pub cfgs: Vec<String>,
    }

    impl Export {
        /// `#[cfg(...)]` attributes, as source text, to put before a generated item.
        fn attrs(&self) -> String {
            self.cfgs.iter().map(|c| format!("{c} ")).collect()
        }
    }

    fn cfg_attrs(attrs: &[syn::Attribute]) -> Vec<String> {
        attrs
            .iter()
            .filter(|a| a.path().is_ident("cfg"))
            .map(|a| quote::ToTokens::to_token_stream(a).to_string())
            .collect()
    }

    /// Every function defined in an `entry!` block of `src/ffi/mod.rs` and the modules it
    /// declares (`mod name;`: `src/ffi/name.rs` or `src/ffi/name/mod.rs`), inline modules
    /// included, in file order.
    pub fn exports() -> Result<Vec<Export>, String> {
        let root = Path::new(FFI).join("mod.rs");
        let file = parse(&root)?;
        let mut out = Vec::new();
        walk(&file.items, "crate::ffi", &[], &root, &mut out)?;
        let mut declared = BTreeSet::new();
        for item in &file.items {
            if let syn::Item::Mod(m) = item
                && m.content.is_none()
            {
                let name = m.ident.to_string();
                let flat = Path::new(FFI).join(format!("{name}.rs"));
                let path = if flat.exists() {
                    flat
                } else {
                    Path::new(FFI).join(&name).join("mod.rs")
                };
                let sub = parse(&path)?;
                walk(
                    &sub.items,
                    &format!("crate::ffi::{name}"),
                    &cfg_attrs(&m.attrs),
                    &path,
                    &mut out,
                )?;
                declared.insert(format!("{name}.rs"));
            }
        }
        // A file no `mod` names is not compiled: it exports nothing (say so).
        if let Ok(dir) = std::fs::read_dir(FFI) {
            for entry in dir.flatten() {
                let name = entry.file_name().to_string_lossy().into_owned();
                if name.ends_with(".rs") && name != "mod.rs" && !declared.contains(&name) {
                    println!("cargo:warning={FFI}/{name} is not a module of {FFI}/mod.rs");
                }
            }
        }
        Ok(out)
    }

    fn parse(path: &Path) -> Result<syn::File, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("reading {}: {e}", path.display()))?;
        syn::parse_file(&text).map_err(|e| format!("parsing {}: {e}", path.display()))
    }

    fn walk(
        items: &[syn::Item],
        module: &str,
        cfgs: &[String],
        file: &Path,
        out: &mut Vec<Export>,
    ) -> Result<(), String> {
        for item in items {
            match item {
                syn::Item::Macro(m)
                    if m.mac
                        .path
                        .segments
                        .last()
                        .is_some_and(|s| s.ident == "entry") =>
                {
                    let Entries(fns) = m
                        .mac
                        .parse_body()
                        .map_err(|e| format!("reading entry! in {}: {e}", file.display()))?;
                    for f in fns {
                        let mut c = cfgs.to_vec();
                        c.extend(cfg_attrs(&m.attrs));
                        c.extend(cfg_attrs(&f.attrs));
                        let name = f.sig.ident.to_string();
                        out.push(Export {
                            path: format!("{module}::{name}"),
                            name,
                            cfgs: c,
                        });
                    }
                }
                syn::Item::Mod(m) => {
                    if let Some((_, inner)) = &m.content {
                        let mut c = cfgs.to_vec();
                        c.extend(cfg_attrs(&m.attrs));
                        walk(inner, &format!("{module}::{}", m.ident), &c, file, out)?;
                    }
                }
                _ => {}
            }
        }
        Ok(())
    }

    /// `gl` then an upper-case letter: GL and GLX functions (not GLU, not GLUT).
    pub fn is_gl(name: &str) -> bool {
        name.strip_prefix("gl")
            .is_some_and(|r| r.starts_with(|c: char| c.is_ascii_uppercase()))
    }

    /// `glut` then an upper-case letter.
    pub fn is_glut(name: &str) -> bool {
        name.strip_prefix("glut")
            .is_some_and(|r| r.starts_with(|c: char| c.is_ascii_uppercase()))
    }

    /// `OSMesa` then an upper-case letter.
    pub fn is_osmesa(name: &str) -> bool {
        name.strip_prefix("OSMesa")
            .is_some_and(|r| r.starts_with(|c: char| c.is_ascii_uppercase()))
    }

    /// One item of an extension record.
    pub enum Item {
        /// The extension's name for the core function (second).
        Alias(String, String),
        /// A function exported under the extension's own name.
        Own(String),
    }

    pub struct Extension {
        pub name: String,
        pub items: Vec<Item>,
        /// For an extension without functions: whether it is listed.
        pub works: Option<bool>,
    }

    pub struct Table {
        /// (version, the functions it adds), in order.
        pub versions: Vec<(String, Vec<String>)>,
        pub extensions: Vec<Extension>,
    }

    /// Reads [`FEATURES`] (its format is described at its top).
    pub fn table() -> Result<Table, String> {
        let text =
            std::fs::read_to_string(FEATURES).map_err(|e| format!("reading {FEATURES}: {e}"))?;
        // Records: (first line number, tokens).
        let mut records: Vec<(usize, Vec<String>)> = Vec::new();
        for (i, line) in text.lines().enumerate() {
            let code = line.split('#').next().unwrap_or("");
            let tokens = code.split_whitespace().map(str::to_string);
            if code.starts_with(|c: char| !c.is_whitespace()) {
                records.push((i + 1, tokens.collect()));
            } else if let Some(last) = records.last_mut() {
                last.1.extend(tokens);
            } else if code.trim() != "" {
                return Err(format!("{FEATURES}:{}: continuation of nothing", i + 1));
            }
        }
        let mut table = Table {
            versions: Vec::new(),
            extensions: Vec::new(),
        };
        let mut seen = BTreeSet::new();
        for (line, tokens) in records {
            let err = |msg: &str| format!("{FEATURES}:{line}: {msg}");
            let (Some(kind), Some(name)) = (tokens.first(), tokens.get(1)) else {
                return Err(err(
                    "a record is `version X.Y ...` or `extension GL_NAME ...`",
                ));
            };
            if !seen.insert(name.clone()) {
                return Err(err(&format!("{name} twice")));
            }
            let rest = &tokens[2..];
            let check_fn = |f: &str| {
                if is_gl(f) && f.chars().all(|c| c.is_ascii_alphanumeric()) {
                    Ok(())
                } else {
                    Err(err(&format!("`{f}` is no GL function name")))
                }
            };
            match kind.as_str() {
                "version" => {
                    let ok = name
                        .split_once('.')
                        .is_some_and(|(a, b)| a.parse::<u8>().is_ok() && b.parse::<u8>().is_ok());
                    if !ok || rest.is_empty() {
                        return Err(err("`version X.Y` with its functions"));
                    }
                    for f in rest {
                        check_fn(f)?;
                    }
                    table.versions.push((name.clone(), rest.to_vec()));
                }
                "extension" => {
                    if !name.starts_with("GL_") {
                        return Err(err("extension names start with GL_"));
                    }
                    let works = match rest {
                        [w] if w == "works" => Some(true),
                        [w] if w == "no" => Some(false),
                        _ => None,
                    };
                    let mut items = Vec::new();
                    if works.is_none() {
                        if rest.is_empty() {
                            return Err(err("an extension without functions says works or no"));
                        }
                        for t in rest {
                            match t.split_once('=') {
                                Some((alias, core)) => {
                                    check_fn(alias)?;
                                    check_fn(core)?;
                                    if alias == core {
                                        return Err(err(&format!("{t}: an alias of itself")));
                                    }
                                    items.push(Item::Alias(alias.into(), core.into()));
                                }
                                None => {
                                    check_fn(t)?;
                                    items.push(Item::Own(t.clone()));
                                }
                            }
                        }
                    }
                    table.extensions.push(Extension {
                        name: name.clone(),
                        items,
                        works,
                    });
                }
                _ => return Err(err(&format!("unknown record `{kind}`"))),
            }
        }
        Ok(table)
    }

    /// What the exports and the table give: the version, the extensions listed and their
    /// aliases.
    pub struct Features {
        pub version: String,
        pub extensions: Vec<String>,
        /// alias -> core, for the extensions listed.
        pub aliases: BTreeMap<String, String>,
    }

    /// `exported`: the functions exported unconditionally (those under a `#[cfg]` are
    /// counted as missing: this script does not evaluate cfgs).
    pub fn features(table: &Table, exported: &BTreeSet<&str>) -> Features {
        let mut version = "1.1".to_string();
        for (v, fns) in &table.versions {
            if fns.iter().all(|f| exported.contains(f.as_str())) {
                version = v.clone();
            } else {
                break;
            }
        }
        let mut extensions = Vec::new();
        let mut aliases = BTreeMap::new();
        for ext in &table.extensions {
            let listed = match ext.works {
                Some(w) => w,
                None => ext.items.iter().all(|i| match i {
                    Item::Alias(_, core) => exported.contains(core.as_str()),
                    Item::Own(f) => exported.contains(f.as_str()),
                }),
            };
            if listed {
                extensions.push(ext.name.clone());
                for i in &ext.items {
                    if let Item::Alias(alias, core) = i
                        && !exported.contains(alias.as_str())
                    {
                        aliases.insert(alias.clone(), core.clone());
                    }
                }
            }
        }
        extensions.sort();
        Features {
            version,
            extensions,
            aliases,
        }
    }

    pub fn generate(out: &Path) -> Result<(), String> {
        println!("cargo:rerun-if-changed={FEATURES}");
        let exports = exports()?;
        let mut names = BTreeSet::new();
        for e in &exports {
            if !names.insert(e.name.as_str()) {
                return Err(format!("{} is defined twice in entry! blocks", e.name));
            }
        }
        let unconditional: BTreeSet<&str> = exports
            .iter()
            .filter(|e| e.cfgs.is_empty())
            .map(|e| e.name.as_str())
            .collect();
        let by_name: BTreeMap<&str, &Export> =
            exports.iter().map(|e| (e.name.as_str(), e)).collect();
        let table = table()?;
        let f = features(&table, &unconditional);
        let version = format!(
            "{} softgl {}",
            f.version,
            std::env::var("CARGO_PKG_VERSION").map_err(|e| format!("CARGO_PKG_VERSION: {e}"))?
        );
        let extensions = f.extensions.join(" ");

        // The name lists, also for the tests (tests/procs.rs includes this file).
        let mut n = String::from(
            "// Generated by build.rs from the entry! blocks of src/ffi/*.rs and\n\
             // src/ffi/gl_features.txt: do not edit.\n\n",
        );
        let list = |s: &mut String, doc: &str, konst: &str, pick: fn(&str) -> bool| {
            let _ = writeln!(
                s,
                "/// {doc}\n#[allow(dead_code)]\npub const {konst}: &[&str] = &["
            );
            for e in by_name.values().filter(|e| pick(&e.name)) {
                let _ = writeln!(s, "    {}{:?},", e.attrs(), e.name);
            }
            s.push_str("];\n\n");
        };
        list(
            &mut n,
            "Every exported `gl*` and `glX*` function, sorted.",
            "GL_NAMES",
            is_gl,
        );
        list(
            &mut n,
            "Every exported `glut*` function, sorted.",
            "GLUT_NAMES",
            is_glut,
        );
        n.push_str(
            "/// The extension names of core functions, of the extensions listed in \
             GL_EXTENSIONS:\n/// (alias, core), sorted.\n#[allow(dead_code)]\n\
             pub const ALIASES: &[(&str, &str)] = &[\n",
        );
        for (a, c) in &f.aliases {
            let _ = writeln!(n, "    ({a:?}, {c:?}),");
        }
        n.push_str("];\n");
        write(&out.join("proc_names.rs"), &n)?;

        let mut s = String::from(
            "// Generated by build.rs from the entry! blocks of src/ffi/*.rs and\n\
             // src/ffi/gl_features.txt: do not edit.\n\n",
        );
        let lookup = |s: &mut String, doc: &str, func: &str, pick: fn(&str) -> bool| {
            let _ = writeln!(
                s,
                "/// {doc}\npub(crate) fn {func}(name: &[u8]) -> *const () {{\n    match name {{"
            );
            for e in by_name.values().filter(|e| pick(&e.name)) {
                let _ = writeln!(
                    s,
                    "        {}b{:?} => {} as *const (),",
                    e.attrs(),
                    e.name,
                    e.path
                );
            }
            s.push_str("        _ => std::ptr::null(),\n    }\n}\n\n");
        };
        lookup(
            &mut s,
            "The entry point of an exported `gl*`/`glX*` function; null for any other name.",
            "gl_export",
            is_gl,
        );
        lookup(
            &mut s,
            "The entry point of an exported `glut*` function; null for any other name.",
            "glut_export",
            is_glut,
        );
        lookup(
            &mut s,
            "The entry point of an exported `OSMesa*` function; null for any other name.",
            "osmesa_export",
            is_osmesa,
        );
        s.push_str("/// The core function's entry point for an alias in [`ALIASES`]; null otherwise.\n// (A match with no alias but `_` while no extension with aliases is listed.)\n#[allow(clippy::match_single_binding)]\npub(crate) fn alias_export(name: &[u8]) -> *const () {\n    match name {\n");
        for (a, c) in &f.aliases {
            let _ = writeln!(
                s,
                "        b{a:?} => {} as *const (),",
                by_name[c.as_str()].path
            );
        }
        s.push_str("        _ => std::ptr::null(),\n    }\n}\n\n");
        let _ = writeln!(
            s,
            "/// `GL_VERSION`, NUL-terminated.\npub(crate) const VERSION_C: &std::ffi::CStr = c{version:?};\n\n/// `GL_EXTENSIONS`, NUL-terminated.\npub(crate) const EXTENSIONS_C: &std::ffi::CStr = c{extensions:?};"
        );
        write(&out.join("procs.rs"), &s)?;

        let strings = format!(
            "// Generated by build.rs: do not edit.\n\n\
             /// `GL_VERSION`: the highest GL version all of whose functions softgl exports (at\n\
             /// least 1.1; from `src/ffi/gl_features.txt`), then softgl's version.\n\
             pub const VERSION_STRING: &str = {version:?};\n\n\
             /// `GL_EXTENSIONS`: the extensions of `src/ffi/gl_features.txt` whose functions\n\
             /// softgl all exports (or, without functions, whose feature works), sorted,\n\
             /// separated by spaces.\n\
             pub const EXTENSIONS: &str = {extensions:?};\n"
        );
        write(&out.join("gl_strings.rs"), &strings)
    }

    fn write(path: &Path, text: &str) -> Result<(), String> {
        std::fs::write(path, text).map_err(|e| format!("writing {}: {e}", path.display()))
    }
}

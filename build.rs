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

use std::path::{Path, PathBuf};

const SRC: &str = "src/ffi/softgl.rs";
const CONFIG: &str = "cbindgen.toml";

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed={SRC}");
    println!("cargo:rerun-if-changed={CONFIG}");
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("OUT_DIR"));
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

//! softgl's OSMesa (`include/GL/osmesa.h`, `src/ffi/osmesa.rs`) against Mesa's own
//! (Debian's libosmesa6, Mesa 22.3, gallium llvmpipe), which every reference here comes from:
//! the same C programs, written for Mesa's OSMesa, are built against Mesa
//! (`cc prog.c -lOSMesa -lm`, system headers) and against softgl (`-Iinclude -lsoftgl -lm`),
//! run side by side, and what they leave behind is compared.
//!
//! - `tests/c/osmesa_render.c`: a lit sphere, triangles crossing in depth and a quad of alpha
//!   0.6 rendered into buffers of every format (RGBA, BGRA, ARGB, RGB, BGR, RGB_565), both Y
//!   directions, rows padded past the width. The buffers must have the same byte layout
//!   (same size; padding bytes left as they were, as Mesa leaves them), the pixels must
//!   pass the image rule of `tests/common/compare.rs` (alpha too, as its own image), the
//!   depth buffers from OSMesaGetDepthBuffer must have Mesa's size and bytes per value and
//!   values within [`DEPTH_TOLERANCE`] (after the same forgiving of one-pixel shifts), and
//!   OSMesaGetIntegerv, GL_ALPHA_BITS and GL_DEPTH_BITS must give what Mesa's give.
//! - `tests/c/osmesa_api.c`: the API's observable behaviour, one `key value` line each:
//!   when pixels reach the buffer (glFlush, glFinish, switching contexts, releasing; not
//!   glReadPixels, re-binding the current context or destroying it), the viewport and
//!   scissor on the first and later OSMesaMakeCurrent, OSMesaGetIntegerv before and after,
//!   OSMesaGetColorBuffer / OSMesaGetDepthBuffer, OSMesaGetProcAddress of the OSMesa names,
//!   two contexts with their own buffers, and the bad inputs Mesa survives (unknown format,
//!   bad type, zero size, NULL context or buffer, bad attributes). Every line must equal
//!   Mesa's, except those in [`DEVIATIONS`], where both Mesa's value and ours are checked.
//! - `tests/c/osmesa_misuse.c` (softgl only: Mesa crashes on most of it): NULL and destroyed
//!   contexts everywhere, calls with no context current, NULL output pointers; and OSMesa
//!   contexts mixed with softgl_* contexts. Nothing crashes, each call fails as documented.
//!
//! Where Mesa deviates from its own header or misbehaves, and what softgl does:
//! - OSMESA_BGR: the header lists it; gallium OSMesa refuses it at OSMesaMakeCurrent.
//!   softgl renders it (as Mesa's classic OSMesa did); it is compared with Mesa's RGB
//!   buffer, bytes swapped.
//! - OSMESA_RGB with GL_UNSIGNED_BYTE: Mesa's llvmpipe corrupts every other pixel of what
//!   it draws (clears are right); softpipe's is right and is the reference.
//! - OSMESA_RGB with GL_UNSIGNED_SHORT: Mesa (llvmpipe and softpipe) draws primitives but
//!   leaves the buffer black where glClear should have written; the reference is the RGB
//!   of Mesa's OSMESA_RGBA, GL_UNSIGNED_SHORT buffer.
//! - 16-bit and float buffers: Mesa stores the channels in RGBA order whatever the format
//!   (BGRA, ARGB); softgl does the same. Its values are softgl's 8-bit ones (c * 257,
//!   c / 255), so GL_ALPHA_BITS is 8 where Mesa's is 16 or 32, and the pixels differ from
//!   Mesa's by up to half an 8-bit count.
//! - The header says OSMesaMakeCurrent fails for a size above the internal limit: Mesa does
//!   not check it (16385 x 1 succeeds, and rendering then fails). softgl refuses a size
//!   above OSMESA_MAX_WIDTH / OSMESA_MAX_HEIGHT (16384).
//! - Mesa keeps a negative OSMESA_ROW_LENGTH (and crashes copying the next frame); softgl
//!   ignores it, with a message.
//! - Mesa crashes on a NULL context in OSMesaGetDepthBuffer / GetColorBuffer / Postprocess,
//!   on OSMesaPixelStore and most of OSMesaGetIntegerv with no current context, and on
//!   OSMesaGetDepthBuffer before the first OSMesaMakeCurrent; softgl fails with a message.
//! - Not deviations of Mesa's but softgl's limits: always a 24-bit depth buffer (Mesa's is 16-bit, 2 bytes a value, for
//!   16 <= depthBits < 24 without stencil); OpenGL 1.5 (a core profile or version above 1.5
//!   is refused; Mesa gives up to 4.5).
mod common;
#[path = "common/compare.rs"]
mod compare;

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use compare::Image;

/// Depth values (in [0, 1]) may differ by this much after forgiving one-pixel shifts
/// (2^-14: llvmpipe and softgl interpolate depth in different precisions).
const DEPTH_TOLERANCE: f64 = 1.0 / 16384.0;

const W: usize = 160;
const H: usize = 120;
const PAD: usize = 7;
/// What osmesa_render.c fills its buffers with before rendering.
const FILL: u8 = 0xA5;

use common::{check, text};

/// Compiles `tests/c/<name>.c` against Mesa's OSMesa, with the system headers.
fn compile_mesa(src: &Path, exe: &Path) {
    let out = Command::new("cc")
        .arg(src)
        .arg("-o")
        .arg(exe)
        .args(["-lOSMesa", "-lm"])
        .output()
        .expect("running cc");
    assert!(
        out.status.success(),
        "compiling {} against Mesa's OSMesa failed (scripts/deps.sh installs \
         libosmesa6-dev):\n{}",
        src.display(),
        text(&out.stderr)
    );
}

/// Runs a program in `dir`; Mesa's runs on `driver` (llvmpipe unless said otherwise).
fn run_in(exe: &Path, dir: &Path, driver: &str) -> Output {
    Command::new(exe)
        .current_dir(dir)
        .env("GALLIUM_DRIVER", driver)
        .env("LIBGL_ALWAYS_SOFTWARE", "1")
        .env("SOFTGL_HEADLESS", "1")
        .env_remove("DISPLAY")
        .output()
        .expect("running the program")
}

/// Builds `tests/c/<name>.c` against Mesa and against softgl, runs both, each in its own
/// folder; returns (Mesa's folder and output, ours).
fn run_both(name: &str) -> ((PathBuf, Output), (PathBuf, Output)) {
    let src = common::repo().join(format!("tests/c/{name}.c"));
    let base = common::scratch(name);
    let (mesa, ours) = (base.join("mesa"), base.join("softgl"));
    fs::create_dir_all(&mesa).unwrap();
    fs::create_dir_all(&ours).unwrap();
    compile_mesa(&src, &mesa.join("prog"));
    common::compile_c(&src, &ours.join("prog"), &["-Wall", "-Wextra", "-Werror"]);
    let m = check(
        run_in(&mesa.join("prog"), &mesa, "llvmpipe"),
        &format!("{name} on Mesa"),
    );
    let o = check(
        run_in(&ours.join("prog"), &ours, "llvmpipe"),
        &format!("{name} on softgl"),
    );
    ((mesa, m), (ours, o))
}

// ---------------------------------------------------------------------------------------------
// Rendering into every format.

/// A buffer format of osmesa_render.c.
#[derive(Clone, Copy, Debug)]
struct Format {
    name: &'static str,
    bytes: usize,
}

const fn format(name: &'static str, bytes: usize) -> Format {
    Format { name, bytes }
}

const FORMATS: [Format; 12] = [
    format("rgba", 4),
    format("bgra", 4),
    format("argb", 4),
    format("rgb", 3),
    format("bgr", 3),
    format("565", 2),
    format("rgbaus", 8),
    format("bgraus", 8),
    format("rgbus", 6),
    format("rgbaf", 16),
    format("argbf", 16),
    format("rgbf", 12),
];

impl Format {
    /// Whether pixels have alpha.
    fn alpha(self) -> bool {
        !matches!(self.name, "rgb" | "bgr" | "565" | "rgbus" | "rgbf")
    }
}

/// A pixel of a buffer as (r, g, b, a), a = 255 for formats without alpha; 16-bit and float
/// channels rounded to 8 bits.
fn decode(format: &str, p: &[u8]) -> [u8; 4] {
    let u16s = |i: usize| {
        let v = u16::from_ne_bytes([p[2 * i], p[2 * i + 1]]) as u32;
        ((v * 255 + 32767) / 65535) as u8
    };
    let f32s = |i: usize| {
        let v = f32::from_ne_bytes(p[4 * i..4 * i + 4].try_into().unwrap());
        (v.clamp(0.0, 1.0) * 255.0).round() as u8
    };
    match format {
        // Mesa stores 16-bit and float channels in RGBA order whatever the format.
        "rgbaus" | "bgraus" => [u16s(0), u16s(1), u16s(2), u16s(3)],
        "rgbus" => [u16s(0), u16s(1), u16s(2), 255],
        "rgbaf" | "argbf" => [f32s(0), f32s(1), f32s(2), f32s(3)],
        "rgbf" => [f32s(0), f32s(1), f32s(2), 255],
        "rgba" => [p[0], p[1], p[2], p[3]],
        "bgra" => [p[2], p[1], p[0], p[3]],
        "argb" => [p[1], p[2], p[3], p[0]],
        "rgb" => [p[0], p[1], p[2], 255],
        "bgr" => [p[2], p[1], p[0], 255],
        "565" => {
            let v = u16::from_ne_bytes([p[0], p[1]]) as u32;
            let x = |c: u32, max: u32| ((c * 255 + max / 2) / max) as u8;
            [x(v >> 11, 31), x((v >> 5) & 63, 63), x(v & 31, 31), 255]
        }
        _ => unreachable!("format {format}"),
    }
}

/// The buffer's pixels as an RGB image and an alpha image (alpha as grey), top row first.
fn images(buf: &[u8], f: Format, y_up: bool, row: usize) -> (Image, Image) {
    let (mut rgb, mut alpha) = (Image::new(W, H), Image::new(W, H));
    for y in 0..H {
        // Image row y (top first) is buffer row H - 1 - y when row 0 is the bottom.
        let r = if y_up { H - 1 - y } else { y };
        for x in 0..W {
            let i = (r * row + x) * f.bytes;
            let [cr, cg, cb, ca] = decode(f.name, &buf[i..i + f.bytes]);
            rgb.set_pixel(x, y, [cr, cg, cb]);
            alpha.set_pixel(x, y, [ca; 3]);
        }
    }
    (rgb, alpha)
}

/// Compares two images by the image rule; on failure writes them to
/// `target/test-scratch/osmesa-images/<name>/` and returns the message.
fn compare_images(name: &str, ours: &Image, mesa: &Image) -> Result<String, String> {
    let cmp = compare::compare(ours, mesa)?;
    if cmp.passes() {
        return Ok(format!("{name}: {}", cmp.summary()));
    }
    let dir = compare::write_failure_images(
        &compare::scratch_dir("osmesa-images").join(name),
        ours,
        mesa,
        Some(&cmp),
    );
    Err(format!(
        "{name}: {} (images in {})",
        cmp.summary(),
        dir.display()
    ))
}

/// A depth dump: width, height, bytes per value, values.
fn read_depth(path: &Path) -> (i32, i32, i32, Vec<u32>) {
    let b = fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let int = |i: usize| i32::from_ne_bytes(b[i * 4..i * 4 + 4].try_into().unwrap());
    let (w, h, bpv) = (int(0), int(1), int(2));
    assert_eq!(bpv, 4, "{}: {bpv} bytes per value", path.display());
    let values: Vec<u32> = b[12..]
        .chunks_exact(4)
        .map(|c| u32::from_ne_bytes(c.try_into().unwrap()))
        .collect();
    assert_eq!(values.len(), (w * h) as usize, "{}", path.display());
    (w, h, bpv, values)
}

/// Depth values `a` against `b` (width `w`, 24-bit): for how many pixels the forgiven
/// difference (as the image rule forgives: min over the 3x3 neighbourhood, max of both
/// directions) is above [`DEPTH_TOLERANCE`], and the largest.
fn depth_differences(a: &[u32], b: &[u32], w: usize) -> (usize, f64) {
    let h = a.len() / w;
    let d = |x: u32, y: u32| ((x & 0xFF_FFFF) as f64 - (y & 0xFF_FFFF) as f64).abs() / 16777215.0;
    let one_sided = |a: &[u32], b: &[u32]| -> Vec<f64> {
        let mut out = vec![0.0; a.len()];
        for y in 0..h {
            for x in 0..w {
                let mut best = f64::MAX;
                for qy in y.saturating_sub(1)..=(y + 1).min(h - 1) {
                    for qx in x.saturating_sub(1)..=(x + 1).min(w - 1) {
                        best = best.min(d(a[y * w + x], b[qy * w + qx]));
                    }
                }
                out[y * w + x] = best;
            }
        }
        out
    };
    let (ab, ba) = (one_sided(a, b), one_sided(b, a));
    let forgiven: Vec<f64> = ab.iter().zip(&ba).map(|(x, y)| x.max(*y)).collect();
    let over = forgiven.iter().filter(|&&x| x > DEPTH_TOLERANCE).count();
    (over, forgiven.iter().copied().fold(0.0, f64::max))
}

/// info.txt: case name -> the rest of its line.
fn read_info(dir: &Path) -> BTreeMap<String, String> {
    fs::read_to_string(dir.join("info.txt"))
        .unwrap()
        .lines()
        .filter_map(|l| l.split_once(' '))
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

#[test]
fn renders_every_format_as_mesa() {
    let ((mesa, _), (ours, _)) = run_both("osmesa_render");
    // Where Mesa's own buffer is no reference (see the module documentation): BGR, which
    // gallium OSMesa refuses, against Mesa's RGB; RGB (bytes) against softpipe's, as
    // llvmpipe corrupts it; RGB with GL_UNSIGNED_SHORT against the RGB of Mesa's RGBA one,
    // as both drivers leave it black where glClear should have written.
    let reference = |f: Format| match f.name {
        "bgr" => ("rgb", FORMATS[3], true),
        "rgb" => ("rgb", f, true),
        "rgbus" => ("rgbaus", FORMATS[6], false),
        _ => (f.name, f, false),
    };
    let softpipe = mesa.with_file_name("mesa-softpipe");
    fs::create_dir_all(&softpipe).unwrap();
    check(
        run_in(&mesa.join("prog"), &softpipe, "softpipe"),
        "osmesa_render on Mesa's softpipe",
    );
    let (mesa_info, our_info) = (read_info(&mesa), read_info(&ours));
    assert_eq!(mesa_info.len(), 48, "Mesa's info.txt: {mesa_info:?}");
    let mut failures = Vec::new();
    let mut summaries = Vec::new();
    for f in FORMATS {
        for y_up in [true, false] {
            for pad in [0, PAD] {
                let case = format!("{}_{}_{pad}", f.name, y_up as u8);
                let (ref_name, ref_format, on_softpipe) = reference(f);
                let ref_case = format!("{ref_name}_{}_{pad}", y_up as u8);
                let mut want = mesa_info[&case].clone();
                if f.name == "bgr" {
                    assert_eq!(
                        want, "make 0",
                        "Mesa's OSMesa now takes BGR: compare with it directly"
                    );
                    want = mesa_info[&ref_case].replace("format 6407", "format 4");
                }
                // softgl's framebuffer has 8-bit channels, whatever the buffer holds.
                want = want
                    .replace("alpha_bits 16", "alpha_bits 8")
                    .replace("alpha_bits 32", "alpha_bits 8");
                assert!(want.starts_with("make 1"), "Mesa: {case} {want}");
                assert_eq!(our_info[&case], want, "{case}: softgl's values vs Mesa's");

                // The bytes: the size of the format, padding untouched (as Mesa leaves it).
                let mesa = if on_softpipe { &softpipe } else { &mesa };
                let m = fs::read(mesa.join(format!("{ref_case}.color"))).unwrap();
                let o = fs::read(ours.join(format!("{case}.color"))).unwrap();
                let row = W + pad;
                assert_eq!(o.len(), row * H * f.bytes, "{case}: buffer size");
                assert_eq!(
                    m.len(),
                    row * H * ref_format.bytes,
                    "{ref_case}: Mesa's size"
                );
                for (buf, bpp, who) in [(&m, ref_format.bytes, "Mesa"), (&o, f.bytes, "softgl")] {
                    for r in 0..H {
                        let span = (r * row + W) * bpp..(r + 1) * row * bpp;
                        assert!(
                            buf[span.clone()].iter().all(|&b| b == FILL),
                            "{case}: {who} wrote into the padding of row {r}: {:02x?}",
                            &buf[span]
                        );
                    }
                }

                // The pixels, by the image rule; alpha as its own image.
                let (m_rgb, m_alpha) = images(&m, ref_format, y_up, row);
                let (o_rgb, o_alpha) = images(&o, f, y_up, row);
                let mut results = vec![compare_images(&case, &o_rgb, &m_rgb)];
                if f.alpha() {
                    results.push(compare_images(&format!("{case}-alpha"), &o_alpha, &m_alpha));
                }
                for r in results {
                    match r {
                        Ok(s) => summaries.push(s),
                        Err(e) => failures.push(e),
                    }
                }

                // The depth buffer.
                let (mw, mh, mb, mz) = read_depth(&mesa.join(format!("{ref_case}.depth")));
                let (ow, oh, ob, oz) = read_depth(&ours.join(format!("{case}.depth")));
                assert_eq!((ow, oh, ob), (mw, mh, mb), "{case}: depth buffer size");
                assert!(
                    oz.iter().all(|z| z >> 24 == 0),
                    "{case}: softgl's depth values have bits above the 24th"
                );
                let (over, max) = depth_differences(&oz, &mz, W);
                summaries.push(format!(
                    "{case}-depth: {over} values differ by more than {DEPTH_TOLERANCE:e}, \
                     max {max:e}"
                ));
                if over as f64 > compare::MAX_OVER_FRACTION * (W * H) as f64 {
                    failures.push(format!(
                        "{case}: {over} depth values differ from Mesa's by more than \
                         {DEPTH_TOLERANCE:e} (max {max:e})"
                    ));
                }
            }
        }
    }
    println!("{}", summaries.join("\n"));
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

// ---------------------------------------------------------------------------------------------
// The API's observable behaviour.

/// The lines of osmesa_api.c where softgl differs from Mesa on purpose: key, Mesa's value,
/// softgl's, why.
const DEVIATIONS: &[(&str, &str, &str, &str)] = &[
    (
        "attribs_core_3_2",
        "1",
        "0",
        "softgl is OpenGL 1.5: no core profile",
    ),
    ("attribs_2_1", "1", "0", "softgl is OpenGL 1.5"),
    (
        "make_bgr",
        "0",
        "1",
        "gallium OSMesa refuses the BGR its header lists",
    ),
    (
        "ext_16_0_depth_bits",
        "16",
        "24",
        "the depth buffer is always 24-bit",
    ),
    (
        "ext_16_0_depth_buffer",
        "4 2 2 1",
        "4 2 4 1",
        "the depth buffer is always 24-bit",
    ),
    (
        "row_length_after_negative",
        "-3",
        "10",
        "Mesa keeps a negative row length (and crashes at the next copy); softgl ignores it",
    ),
    (
        "make_huge",
        "1",
        "0",
        "Mesa does not check OSMESA_MAX_WIDTH (and cannot render); softgl refuses",
    ),
];

fn key_values(out: &Output) -> Vec<(String, String)> {
    text(&out.stdout)
        .lines()
        .map(|l| {
            let (k, v) = l.split_once(' ').unwrap_or((l, ""));
            (k.to_string(), v.to_string())
        })
        .collect()
}

#[test]
fn api_behaves_as_mesa() {
    let ((_, mesa), (_, ours)) = run_both("osmesa_api");
    let (mesa, ours) = (key_values(&mesa), key_values(&ours));
    assert!(mesa.len() > 150, "only {} lines from Mesa", mesa.len());
    assert_eq!(
        mesa.iter().map(|(k, _)| k).collect::<Vec<_>>(),
        ours.iter().map(|(k, _)| k).collect::<Vec<_>>(),
        "the two runs printed different lines"
    );
    let deviations: BTreeMap<&str, (&str, &str, &str)> = DEVIATIONS
        .iter()
        .map(|&(k, m, o, why)| (k, (m, o, why)))
        .collect();
    let mut wrong = Vec::new();
    for ((key, m), (_, o)) in mesa.iter().zip(&ours) {
        match deviations.get(key.as_str()) {
            Some(&(want_m, want_o, why)) if (m.as_str(), o.as_str()) != (want_m, want_o) => wrong
                .push(format!(
                    "{key}: Mesa {m:?}, softgl {o:?}; the deviation documented ({why}) is \
                     Mesa {want_m:?}, softgl {want_o:?}"
                )),
            Some(_) => {}
            None if m != o => wrong.push(format!("{key}: Mesa {m:?}, softgl {o:?}")),
            None => {}
        }
    }
    for key in deviations.keys() {
        assert!(
            mesa.iter().any(|(k, _)| k == key),
            "deviation {key} is not printed by osmesa_api.c"
        );
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

// ---------------------------------------------------------------------------------------------
// Misuse, and OSMesa with softgl's own contexts (softgl alone: Mesa crashes on most of it).

#[test]
fn misuse_and_mixed_contexts_never_crash() {
    let dir = common::scratch("osmesa_misuse");
    let exe = dir.join("prog");
    common::compile_c(
        &common::repo().join("tests/c/osmesa_misuse.c"),
        &exe,
        &["-std=c99", "-Wall", "-Wextra", "-Werror", "-pthread"],
    );
    let out = run_in(&exe, &dir, "llvmpipe");
    let (stdout, stderr) = (text(&out.stdout), text(&out.stderr));
    assert!(
        out.status.success() && stdout.contains("osmesa_misuse: 60 checks passed"),
        "osmesa_misuse failed ({}):\n{stdout}\n{stderr}",
        out.status
    );
    // Every failure says so on stderr, as "softgl: OSMesaXxx: why".
    let lines: Vec<&str> = stderr.lines().collect();
    assert!(
        lines.len() >= 20,
        "only {} messages:\n{stderr}",
        lines.len()
    );
    for l in lines {
        assert!(
            l.starts_with("softgl: OSMesa"),
            "a message not of the form \"softgl: OSMesaXxx: ...\": {l}"
        );
    }
}

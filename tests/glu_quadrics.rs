//! softgl's quadrics make exactly the GL calls the system's libGLU (SGI's quad.c, as Mesa
//! ships it) makes: `tests/c/glu_quadric_trace.c`, linked against the system libGLU with
//! its own glBegin/glEnd/glNormal3f/glTexCoord2f/glVertex3f, prints every call of
//! gluSphere, gluCylinder, gluDisk and gluPartialDisk in every draw style, normal mode,
//! orientation and with and without texture coordinates (and the GLU_ERROR callback's
//! codes for bad arguments); each case is replayed here through
//! `softgl::glu::quadric` with a recorder, and every call (floats bit for bit) must be
//! the same.
mod common;

use std::fmt::Write;
use std::process::Command;

use common::{check, text};
use softgl::glu::quadric::{self, QuadricSettings, QuadricSink};

/// Prints calls as the C program does.
#[derive(Default)]
struct Recorder(String);

impl QuadricSink for Recorder {
    fn begin(&mut self, mode: u32) {
        writeln!(self.0, "B {mode}").unwrap();
    }
    fn end(&mut self) {
        self.0.push_str("E\n");
    }
    fn normal(&mut self, x: f32, y: f32, z: f32) {
        let (x, y, z) = (x.to_bits(), y.to_bits(), z.to_bits());
        writeln!(self.0, "N {x:08x} {y:08x} {z:08x}").unwrap();
    }
    fn tex_coord(&mut self, s: f32, t: f32) {
        writeln!(self.0, "T {:08x} {:08x}", s.to_bits(), t.to_bits()).unwrap();
    }
    fn vertex(&mut self, x: f32, y: f32, z: f32) {
        let (x, y, z) = (x.to_bits(), y.to_bits(), z.to_bits());
        writeln!(self.0, "V {x:08x} {y:08x} {z:08x}").unwrap();
    }
}

/// softgl's calls for one `Q` line.
fn replay(q_line: &str) -> String {
    let f: Vec<&str> = q_line.split_whitespace().collect();
    let n = |i: usize| -> u32 { f[i].parse().unwrap() };
    let mut settings = QuadricSettings::default();
    settings.set_draw_style(n(2)).unwrap();
    settings.set_normals(n(3)).unwrap();
    settings.set_orientation(n(4)).unwrap();
    settings.texture = f[5] == "1";
    let a: Vec<f64> = f[6..].iter().map(|v| v.parse().unwrap()).collect();
    let mut rec = Recorder::default();
    let error = match f[1] {
        "sphere" => quadric::sphere_error(a[0], a[1] as i32, a[2] as i32),
        "cylinder" => quadric::cylinder_error(a[0], a[1], a[2], a[3] as i32, a[4] as i32),
        _ => quadric::disk_error(a[0], a[1], a[2] as i32, a[3] as i32),
    };
    if let Some(e) = error {
        writeln!(rec.0, "ERR {e}").unwrap();
    }
    let s = &settings;
    match f[1] {
        "sphere" => quadric::sphere(&mut rec, s, a[0], a[1] as i32, a[2] as i32),
        "cylinder" => quadric::cylinder(&mut rec, s, a[0], a[1], a[2], a[3] as i32, a[4] as i32),
        "disk" => quadric::disk(&mut rec, s, a[0], a[1], a[2] as i32, a[3] as i32),
        "partial" => quadric::partial_disk(
            &mut rec,
            s,
            a[0],
            a[1],
            a[2] as i32,
            a[3] as i32,
            a[4],
            a[5],
        ),
        other => panic!("unknown shape {other}"),
    }
    rec.0
}

#[test]
fn quadrics_make_the_same_gl_calls_as_system_libglu() {
    let src = common::repo().join("tests/c/glu_quadric_trace.c");
    let dir = common::scratch("glu_quadrics");
    let exe = dir.join("trace");
    let out = Command::new("cc")
        .arg(&src)
        .arg("-rdynamic")
        .arg("-o")
        .arg(&exe)
        .args(["-lGLU", "-lGL", "-lm"])
        .output()
        .expect("running cc");
    assert!(
        out.status.success(),
        "compiling against the system libGLU failed (scripts/deps.sh installs \
         libglu1-mesa-dev):\n{}",
        text(&out.stderr)
    );
    let trace = text(&check(Command::new(&exe).output().unwrap(), "the trace program").stdout);
    assert!(trace.ends_with("done\n"), "the trace program stopped early");
    let mut cases = 0;
    let mut errors = 0;
    let mut failures = Vec::new();
    for block in trace.split("Q ").skip(1) {
        let (head, calls) = block.split_once('\n').unwrap();
        let calls = calls.strip_suffix("done\n").unwrap_or(calls);
        let head = format!("Q {head}");
        cases += 1;
        errors += calls.starts_with("ERR") as usize;
        let ours = replay(&head);
        if ours != calls {
            let (m, o): (Vec<&str>, Vec<&str>) = (calls.lines().collect(), ours.lines().collect());
            let first = m
                .iter()
                .zip(&o)
                .position(|(a, b)| a != b)
                .unwrap_or(m.len().min(o.len()));
            failures.push(format!(
                "{head}: first difference at call {} of {} (softgl made {}):\n  libGLU: {}\n  softgl: {}",
                first + 1,
                m.len(),
                o.len(),
                m.get(first).unwrap_or(&"(none)"),
                o.get(first).unwrap_or(&"(none)")
            ));
        }
    }
    assert!(
        cases > 1000 && errors > 100,
        "too few cases: {cases}, {errors} with errors"
    );
    assert!(
        failures.is_empty(),
        "{} of {cases} cases differ:\n{}",
        failures.len(),
        failures
            .iter()
            .take(20)
            .cloned()
            .collect::<Vec<_>>()
            .join("\n")
    );
}

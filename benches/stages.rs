//! Benchmarks of the hot stages, each alone: vertex transform and lighting, triangle
//! setup, span fill, clear, and the whole immediate-mode path. `cargo bench` runs them.
//! (Texture sampling joins when texturing lands.) These measure softgl against itself
//! over time; scripts/bench.sh compares it with Mesa.

use criterion::{BatchSize, Criterion, black_box, criterion_group, criterion_main};
use glam::{Vec3, Vec4};
use softgl::framebuffer::Framebuffer;
use softgl::raster::{RasterOps, RasterVertex, triangle};
use softgl::state::fragment::CompareFunc;
use softgl::vertex::{self, VertexIn};
use softgl::{Context, ContextConfig, gl};

fn lit_context() -> Context {
    let mut c = Context::new(ContextConfig::new(256, 256));
    c.enable(gl::LIGHTING).unwrap();
    c.enable(gl::LIGHT0).unwrap();
    c.enable(gl::LIGHT1).unwrap();
    c.light(gl::LIGHT1, gl::POSITION, &[0.0, 0.0, 6.0, 1.0])
        .unwrap();
    c.light(gl::LIGHT1, gl::SPOT_DIRECTION, &[0.0, 0.0, -1.0])
        .unwrap();
    c.light(gl::LIGHT1, gl::SPOT_CUTOFF, &[40.0]).unwrap();
    c.light(gl::LIGHT1, gl::LINEAR_ATTENUATION, &[0.05])
        .unwrap();
    c.material(gl::FRONT, gl::SPECULAR, &[1.0; 4]).unwrap();
    c.material(gl::FRONT, gl::SHININESS, &[40.0]).unwrap();
    c
}

fn vertices(n: usize) -> Vec<VertexIn> {
    (0..n)
        .map(|i| {
            let a = i as f32 * 0.01;
            let n = Vec3::new(a.cos(), a.sin(), 0.3).normalize();
            VertexIn {
                obj: n.extend(1.0),
                normal: n,
                color: Vec4::ONE,
                edge: true,
                fog_coord: 0.0,
            }
        })
        .collect()
}

fn bench_vertex(c: &mut Criterion) {
    let input = vertices(1024);
    let mut out: Vec<vertex::VertexOut> = Vec::with_capacity(1024);
    let mut ctx = lit_context();
    // One begin/end validates the derived state the stage reads.
    ctx.begin(gl::POINTS).unwrap();
    ctx.end().unwrap();
    let (derived, lighting) = ctx.stage_state();
    c.bench_function("vertex: transform + 2 lights, 1024 vertices", |b| {
        b.iter(|| {
            out.clear();
            vertex::process(derived, lighting, black_box(&input), &[], &mut out);
        })
    });
    let unlit = Context::new(ContextConfig::new(16, 16));
    let (derived, lighting) = unlit.stage_state();
    c.bench_function("vertex: transform only, 1024 vertices", |b| {
        b.iter(|| {
            out.clear();
            vertex::process(derived, lighting, black_box(&input), &[], &mut out);
        })
    });
}

fn rv(x: f32, y: f32, c: f32) -> RasterVertex {
    RasterVertex {
        x,
        y,
        z: 0.5,
        inv_w: 1.0,
        color: [c, 1.0 - c, 0.5, 1.0],
        fog: 0.0,
    }
}

/// The triangles of a sphere of `n` slices and stacks in window coordinates, centered on
/// (cx, cy), radius `r` pixels, as quad strips split in two.
fn sphere_mesh(cx: f32, cy: f32, r: f32, n: usize) -> Vec<[RasterVertex; 3]> {
    use std::f32::consts::PI;
    let point = |i: usize, j: usize| {
        let (a, b) = (
            PI * (-0.5 + i as f32 / n as f32),
            2.0 * PI * j as f32 / n as f32,
        );
        let (x, y, z) = (a.cos() * b.cos(), a.sin(), a.cos() * b.sin());
        RasterVertex {
            x: cx + r * x,
            y: cy + r * y,
            z: 0.5 + 0.01 * z,
            inv_w: 1.0 / (15.0 + z),
            color: [0.2 + 0.3 * x.abs(), 0.4 + 0.2 * y, 0.6 + 0.3 * z, 1.0],
            fog: 0.0,
        }
    };
    let mut tris = Vec::new();
    for i in 0..n {
        for j in 0..n {
            let (p, q) = (point(i, j), point(i, j + 1));
            let (s, t) = (point(i + 1, j), point(i + 1, j + 1));
            tris.push([p, q, t]);
            tris.push([p, t, s]);
        }
    }
    tris
}

fn bench_raster(c: &mut Criterion) {
    let mut fb = Framebuffer::new(1024, 768, true);
    let ops = RasterOps {
        bounds: [0, 0, 1024, 768],
        depth_test: true,
        depth_write: true,
        depth_func: CompareFunc::Always,
        ..RasterOps::default()
    };
    let tiny = [
        rv(10.2, 10.3, 0.0),
        rv(11.7, 10.3, 0.5),
        rv(10.2, 11.8, 1.0),
    ];
    c.bench_function("triangle: setup of a 1-pixel triangle", |b| {
        b.iter(|| {
            // The band that holds it (row 10), as a scene draws it.
            triangle::draw(
                &mut fb.target(0),
                &ops,
                black_box([&tiny[0], &tiny[1], &tiny[2]]),
            )
        })
    });
    // The lecture's triangles: a 16x16 sphere (512 triangles, both faces, about 17
    // pixels each), 38 pixels in radius as at 500x500, clipped to one band, perspective-correct
    // colors.
    let mut sphere_fb = Framebuffer::new(500, 64, true);
    let sphere_ops = RasterOps {
        bounds: [0, 0, 500, 64],
        depth_func: CompareFunc::LessEqual,
        ..ops.clone()
    };
    let sphere = sphere_mesh(250.0, 32.0, 38.0, 16);
    c.bench_function("triangle: a 16x16 sphere, 38 px radius (lecture)", |b| {
        b.iter(|| {
            let mut t = sphere_fb.target(0);
            for v in black_box(&sphere) {
                triangle::draw(&mut t, &sphere_ops, [&v[0], &v[1], &v[2]]);
            }
        })
    });
    let big = [rv(0.0, 0.0, 0.0), rv(1024.0, 0.0, 0.5), rv(0.0, 768.0, 1.0)];
    c.bench_function("triangle: span fill of 393k pixels, depth test", |b| {
        b.iter(|| {
            fb.draw_each(|tg| triangle::draw(tg, &ops, black_box([&big[0], &big[1], &big[2]])))
        })
    });
    let ops_nodepth = RasterOps {
        depth_test: false,
        depth_write: false,
        ..ops.clone()
    };
    c.bench_function("triangle: span fill of 393k pixels, no depth", |b| {
        b.iter(|| {
            fb.draw_each(|tg| {
                triangle::draw(tg, &ops_nodepth, black_box([&big[0], &big[1], &big[2]]))
            })
        })
    });
}

fn bench_clear(c: &mut Criterion) {
    let mut ctx = Context::new(ContextConfig::new(1920, 1080));
    c.bench_function("clear: 1920x1080 color + depth", |b| {
        b.iter(|| {
            ctx.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT)
                .unwrap();
            ctx.sync();
        })
    });
}

fn bench_immediate(c: &mut Criterion) {
    c.bench_function(
        "immediate mode: 30k 1-pixel triangles through the API",
        |b| {
            b.iter_batched(
                || {
                    let mut ctx = Context::new(ContextConfig::new(1024, 768));
                    ctx.matrix_mode(gl::PROJECTION).unwrap();
                    ctx.ortho(0.0, 1024.0, 0.0, 768.0, -1.0, 1.0).unwrap();
                    ctx
                },
                |mut ctx| {
                    ctx.begin(gl::TRIANGLES).unwrap();
                    for i in 0..30_000 {
                        let (x, y) = ((i * 37 % 1024) as f32, (i * 101 % 768) as f32);
                        ctx.color3f(0.5, 0.2, (i % 7) as f32 / 7.0);
                        ctx.vertex2f(x, y);
                        ctx.vertex2f(x + 1.5, y);
                        ctx.vertex2f(x, y + 1.5);
                    }
                    ctx.end().unwrap();
                    ctx.sync();
                },
                BatchSize::LargeInput,
            )
        },
    );
}

criterion_group!(
    benches,
    bench_vertex,
    bench_raster,
    bench_clear,
    bench_immediate
);
criterion_main!(benches);

//! Deferred, parallel rasterization. Primitives in window coordinates are recorded as
//! [`Command`]s and binned by the horizontal bands of rows they may touch; at a sync point
//! ([`Scene::flush`]: a swap, glFlush/glFinish, readback, a full scene) every band runs its
//! commands in submission order, bands in parallel on worker threads.
//!
//! Each band is owned by one thread at a time and sees its commands in order, and triangle
//! setup depends only on the primitive (not on the band), so the result is bit-identical
//! whatever the number of threads, and identical to drawing everything at once.

use std::sync::{Mutex, OnceLock};

use super::{RasterOps, RasterVertex, line, point, triangle};
use crate::fragment;
use crate::framebuffer::{Framebuffer, Target};

/// Rows per band.
pub const BAND_ROWS: usize = 32;

/// Commands recorded before the scene is flushed anyway (bounds memory: about 120 bytes
/// per command).
pub const MAX_COMMANDS: usize = 16 * 1024;

/// One recorded drawing operation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Command {
    /// A triangle.
    Triangle([RasterVertex; 3]),
    /// A line segment.
    Line([RasterVertex; 2]),
    /// A point.
    Point(RasterVertex),
    /// A clear of the bounds in its ops: color (through the color mask) and/or depth
    /// (when the ops write depth).
    Clear {
        /// The clear color, if the color buffer is cleared.
        color: Option<[u8; 4]>,
        /// The 24-bit clear depth, if the depth buffer is cleared.
        depth: Option<u32>,
    },
}

#[derive(Clone, Copy, Debug)]
struct Entry {
    command: Command,
    ops: u32,
}

/// The number of threads rasterizing: `SOFTGL_THREADS` if set, else all cores.
pub fn default_threads() -> usize {
    static N: OnceLock<usize> = OnceLock::new();
    *N.get_or_init(|| {
        match std::env::var("SOFTGL_THREADS") {
            Ok(s) => match s.trim().parse::<usize>() {
                Ok(n) if n >= 1 => return n.min(256),
                _ => eprintln!("softgl: SOFTGL_THREADS must be a number from 1; using all cores"),
            },
            Err(_) => {}
        }
        std::thread::available_parallelism().map_or(1, |n| n.get())
    })
}

/// Recorded commands, binned by band.
#[derive(Debug)]
pub struct Scene {
    entries: Vec<Entry>,
    ops: Vec<RasterOps>,
    bins: Vec<Vec<u32>>,
    threads: usize,
}

impl Scene {
    /// An empty scene for a framebuffer `height` rows high.
    pub fn new(height: u32, threads: usize) -> Scene {
        let bands = (height as usize).div_ceil(BAND_ROWS).max(1);
        Scene {
            entries: Vec::new(),
            ops: Vec::new(),
            bins: vec![Vec::new(); bands],
            threads: threads.max(1),
        }
    }

    /// Sets the number of rasterizing threads (1: all on the calling thread).
    pub fn set_threads(&mut self, n: usize) {
        self.threads = n.max(1);
    }

    /// The number of rasterizing threads.
    pub fn threads(&self) -> usize {
        self.threads
    }

    /// Whether nothing is pending.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// Whether the scene is full and should be flushed.
    pub fn is_full(&self) -> bool {
        self.entries.len() >= MAX_COMMANDS
    }

    /// Records a command that may touch rows `y_min..=y_max` (window y, conservative).
    pub fn push(&mut self, command: Command, ops: &RasterOps, y_min: f32, y_max: f32) {
        let lo = (y_min.floor() as i64 - 1).max(ops.bounds[1] as i64).max(0);
        let hi = (y_max.ceil() as i64 + 1).min(ops.bounds[3] as i64 - 1);
        if lo > hi || ops.bounds[0] >= ops.bounds[2] {
            return;
        }
        let last = self.bins.len() as i64 - 1;
        let (b0, b1) = (
            (lo / BAND_ROWS as i64).min(last),
            (hi / BAND_ROWS as i64).min(last),
        );
        if self.ops.last() != Some(ops) {
            self.ops.push(*ops);
        }
        let index = self.entries.len() as u32;
        self.entries.push(Entry {
            command,
            ops: self.ops.len() as u32 - 1,
        });
        for bin in &mut self.bins[b0 as usize..=b1 as usize] {
            bin.push(index);
        }
    }

    /// Draws everything recorded into `fb` and empties the scene.
    pub fn flush(&mut self, fb: &mut Framebuffer) {
        if self.entries.is_empty() {
            return;
        }
        let bands = (fb.height() as usize).div_ceil(BAND_ROWS);
        debug_assert_eq!(bands, self.bins.len(), "scene and framebuffer sizes agree");
        let targets = fb.bands(BAND_ROWS);
        let (entries, ops) = (&self.entries, &self.ops);
        let busy = self.bins.iter().filter(|b| !b.is_empty()).count();
        let threads = self.threads.min(busy);
        if threads <= 1 {
            for (mut t, bin) in targets.into_iter().zip(&self.bins) {
                run_band(&mut t, bin, entries, ops);
            }
        } else {
            let work = Mutex::new(targets.into_iter().zip(&self.bins));
            let worker = || {
                loop {
                    let next = work.lock().unwrap_or_else(|e| e.into_inner()).next();
                    match next {
                        Some((mut t, bin)) => run_band(&mut t, bin, entries, ops),
                        None => break,
                    }
                }
            };
            std::thread::scope(|s| {
                for _ in 1..threads {
                    s.spawn(worker);
                }
                worker();
            });
        }
        self.entries.clear();
        self.ops.clear();
        for bin in &mut self.bins {
            bin.clear();
        }
    }

    /// Resizes for a framebuffer `height` rows high (the scene must be empty).
    pub fn resize(&mut self, height: u32) {
        debug_assert!(self.entries.is_empty());
        let bands = (height as usize).div_ceil(BAND_ROWS).max(1);
        self.bins.resize_with(bands, Vec::new);
    }
}

fn run_band(t: &mut Target, bin: &[u32], entries: &[Entry], ops: &[RasterOps]) {
    for &i in bin {
        let e = &entries[i as usize];
        let o = &ops[e.ops as usize];
        match &e.command {
            Command::Triangle(v) => triangle::draw(t, o, [&v[0], &v[1], &v[2]]),
            Command::Line(v) => line::draw(t, o, &v[0], &v[1]),
            Command::Point(v) => point::draw(t, o, v),
            Command::Clear { color, depth } => fragment::clear(t, o, *color, *depth),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene_image(threads: usize, w: u32, h: u32) -> Vec<[u8; 4]> {
        let mut fb = Framebuffer::new(w, h, true);
        let mut scene = Scene::new(h, threads);
        let ops = RasterOps {
            bounds: [0, 0, w as i32, h as i32],
            depth_test: true,
            depth_write: true,
            depth_func: crate::state::fragment::CompareFunc::Less,
            ..RasterOps::default()
        };
        scene.push(
            Command::Clear {
                color: Some([10, 20, 30, 255]),
                depth: Some(0xFFFFFF),
            },
            &ops,
            0.0,
            h as f32,
        );
        let mut s = 99u32;
        let mut rnd = move || {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            (s % 10_000) as f32 / 10_000.0
        };
        for _ in 0..500 {
            let v: [RasterVertex; 3] = std::array::from_fn(|_| RasterVertex {
                x: rnd() * w as f32,
                y: rnd() * h as f32,
                z: rnd(),
                inv_w: 0.5 + rnd(),
                color: [rnd(), rnd(), rnd(), 1.0],
            });
            let (y0, y1) = (
                v.iter().map(|p| p.y).fold(f32::MAX, f32::min),
                v.iter().map(|p| p.y).fold(f32::MIN, f32::max),
            );
            scene.push(Command::Triangle(v), &ops, y0, y1);
        }
        scene.flush(&mut fb);
        fb.color.clone()
    }

    #[test]
    fn output_is_identical_for_any_thread_count() {
        let one = scene_image(1, 123, 97);
        assert!(one.iter().any(|p| *p != [10, 20, 30, 255]));
        for n in [2, 3, 7] {
            assert!(scene_image(n, 123, 97) == one, "{n} threads differ from 1");
        }
    }

    #[test]
    fn binned_drawing_equals_drawing_directly() {
        let (w, h) = (64u32, 70u32);
        let ops = RasterOps {
            bounds: [0, 0, w as i32, h as i32],
            ..RasterOps::default()
        };
        let v = [
            RasterVertex {
                x: 1.0,
                y: 2.0,
                z: 0.5,
                inv_w: 1.0,
                color: [1.0, 0.0, 0.0, 1.0],
            },
            RasterVertex {
                x: 60.0,
                y: 30.0,
                z: 0.5,
                inv_w: 0.5,
                color: [0.0, 1.0, 0.0, 1.0],
            },
            RasterVertex {
                x: 20.0,
                y: 69.0,
                z: 0.5,
                inv_w: 0.25,
                color: [0.0, 0.0, 1.0, 1.0],
            },
        ];
        let mut direct = Framebuffer::new(w, h, false);
        triangle::draw(&mut direct.target(), &ops, [&v[0], &v[1], &v[2]]);
        let mut binned = Framebuffer::new(w, h, false);
        let mut scene = Scene::new(h, 2);
        scene.push(Command::Triangle(v), &ops, 2.0, 69.0);
        scene.flush(&mut binned);
        assert!(direct.color == binned.color);
    }
}

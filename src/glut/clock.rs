//! GLUT's clock (`GLUT_ELAPSED_TIME`) and timers (`glutTimerFunc`).
//!
//! In a real window without a script the clock is the wall clock. Headless, or with a
//! `SOFTGL_EVENTS` script, it is *virtual*: it starts at 0 at `glutInit` and moves only by
//! [`FRAME_MS`] per frame shown, by `wait` steps, and (headless, with nothing else to do) by
//! jumping to the next timer. An animated program then draws the same frames on every run
//! and every machine.

use std::time::Instant;

/// How far the virtual clock moves at each frame shown (`glutSwapBuffers`, or `glFlush` /
/// `glFinish` of a single-buffered window): 16 ms, about 60 frames per second.
pub const FRAME_MS: u64 = 16;

/// The clock.
#[derive(Clone, Debug)]
pub struct Clock {
    start: Instant,
    /// Some: virtual time in milliseconds.
    virtual_ms: Option<u64>,
}

impl Clock {
    /// The wall clock, from now.
    pub fn real() -> Clock {
        Clock {
            start: Instant::now(),
            virtual_ms: None,
        }
    }

    /// A virtual clock at 0.
    pub fn virtual_clock() -> Clock {
        Clock {
            start: Instant::now(),
            virtual_ms: Some(0),
        }
    }

    /// Whether the clock is virtual.
    pub fn is_virtual(&self) -> bool {
        self.virtual_ms.is_some()
    }

    /// Milliseconds since the start.
    pub fn now(&self) -> u64 {
        match self.virtual_ms {
            Some(t) => t,
            None => self.start.elapsed().as_millis().min(u64::MAX as u128) as u64,
        }
    }

    /// Moves a virtual clock forward by `ms` (the wall clock moves by itself).
    pub fn advance(&mut self, ms: u64) {
        if let Some(t) = &mut self.virtual_ms {
            *t = t.saturating_add(ms);
        }
    }

    /// Moves a virtual clock forward to `t`, if it is earlier.
    pub fn advance_to(&mut self, t: u64) {
        if let Some(v) = &mut self.virtual_ms {
            *v = (*v).max(t);
        }
    }
}

/// Pending timers, fired in order of due time, then of registration.
#[derive(Clone, Debug, Default)]
pub struct Timers {
    /// (due, id); ids increase with registration.
    pending: Vec<(u64, u64)>,
    next_id: u64,
}

impl Timers {
    /// Registers a timer due at `due`; returns its id.
    pub fn add(&mut self, due: u64) -> u64 {
        self.next_id += 1;
        let id = self.next_id;
        self.pending.push((due, id));
        id
    }

    /// The earliest due time.
    pub fn next_due(&self) -> Option<u64> {
        self.pending.iter().map(|&(d, _)| d).min()
    }

    /// Removes and returns the first timer due at or before `now`.
    pub fn pop_due(&mut self, now: u64) -> Option<u64> {
        let k = self
            .pending
            .iter()
            .enumerate()
            .filter(|(_, (d, _))| *d <= now)
            .min_by_key(|(_, t)| **t)?
            .0;
        Some(self.pending.remove(k).1)
    }

    /// How many are pending.
    pub fn len(&self) -> usize {
        self.pending.len()
    }

    /// None pending.
    pub fn is_empty(&self) -> bool {
        self.pending.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn timers_fire_by_due_time_then_registration() {
        let mut t = Timers::default();
        let a = t.add(30);
        let b = t.add(10);
        let c = t.add(10);
        assert_eq!(t.next_due(), Some(10));
        assert_eq!(t.pop_due(5), None);
        assert_eq!(t.pop_due(100), Some(b));
        assert_eq!(t.pop_due(100), Some(c));
        assert_eq!(t.pop_due(29), None);
        assert_eq!(t.pop_due(30), Some(a));
        assert!(t.is_empty());
    }

    #[test]
    fn virtual_clock_moves_only_when_told() {
        let mut c = Clock::virtual_clock();
        assert_eq!(c.now(), 0);
        c.advance(FRAME_MS);
        c.advance_to(5);
        assert_eq!(c.now(), 16);
        c.advance_to(40);
        assert_eq!(c.now(), 40);
    }
}

//! Occlusion queries (GL 1.5 section 4.1.6): glGenQueries, glDeleteQueries, glIsQuery,
//! glBeginQuery / glEndQuery of GL_SAMPLES_PASSED, glGetQueryiv, glGetQueryObject[u]iv.
//!
//! While a query is active, the ops carry its counter ([`crate::raster::RasterOps`]'s
//! `sample_counter`, which sends fragments down the general path) and every band counts
//! the fragments that pass the stencil and depth tests into its own table; asking for a
//! result draws what is recorded and sums the bands' counts (integers: the same for any
//! number of threads). Rendering without an active query counts nothing and keeps the
//! fast spans.

use std::collections::{BTreeMap, HashMap};

use super::Context;
use crate::error::{GlError, GlResult};
use crate::gl_enums as gl;

/// The query objects of a context.
#[derive(Debug, Default)]
pub(crate) struct Queries {
    /// Every name in use: None until its first glBeginQuery makes the object.
    objects: BTreeMap<u32, Option<QueryObject>>,
    /// The active GL_SAMPLES_PASSED query's name.
    active: Option<u32>,
    /// The last counter handed out.
    last_counter: u32,
    /// Samples collected from the framebuffer for counters whose query has no result yet.
    totals: HashMap<u32, u64>,
}

#[derive(Clone, Copy, Debug)]
struct QueryObject {
    /// The counter of its last glBeginQuery.
    counter: u32,
    /// The result, once collected.
    result: Option<u64>,
}

fn check_target(target: u32) -> GlResult {
    if target == gl::SAMPLES_PASSED {
        Ok(())
    } else {
        Err(GlError::InvalidEnum)
    }
}

impl Queries {
    fn new_counter(&mut self) -> u32 {
        self.last_counter = self.last_counter.wrapping_add(1).max(1);
        self.last_counter
    }

    /// Whether a counter's samples are still wanted (its query waits for a result).
    fn pending(&self, counter: u32) -> bool {
        self.objects
            .values()
            .flatten()
            .any(|q| q.counter == counter && q.result.is_none())
    }
}

impl Context {
    /// `glGenQueries`: `n` unused names (GL_INVALID_VALUE for n < 0). No object exists
    /// until a name's first glBeginQuery.
    pub fn gen_queries(&mut self, n: i32) -> GlResult<Vec<u32>> {
        self.outside_begin_end()?;
        if n < 0 {
            return Err(GlError::InvalidValue);
        }
        let q = &mut self.queries;
        let mut names = Vec::with_capacity(n as usize);
        let mut next = q
            .objects
            .keys()
            .next_back()
            .map_or(1, |&k| k.saturating_add(1));
        for _ in 0..n {
            while next == 0 || q.objects.contains_key(&next) {
                next = next.wrapping_add(1);
            }
            q.objects.insert(next, None);
            names.push(next);
            next = next.wrapping_add(1);
        }
        Ok(names)
    }

    /// `glDeleteQueries`: GL_INVALID_VALUE for n < 0 (given as `None` names); 0 and unused
    /// names are ignored. Deleting the active query ends it.
    pub fn delete_queries(&mut self, names: &[u32]) -> GlResult {
        self.outside_begin_end()?;
        for &name in names {
            if name == 0 {
                continue;
            }
            if self.queries.active == Some(name) {
                self.queries.active = None;
                self.fragment.sample_counter = 0;
                self.dirty();
            }
            if let Some(Some(obj)) = self.queries.objects.remove(&name) {
                self.queries.totals.remove(&obj.counter);
            }
        }
        Ok(())
    }

    /// `glIsQuery`: whether `name` is a query object (made by a glBeginQuery).
    pub fn is_query(&mut self, name: u32) -> GlResult<bool> {
        self.outside_begin_end()?;
        Ok(matches!(self.queries.objects.get(&name), Some(Some(_))))
    }

    /// `glBeginQuery(GL_SAMPLES_PASSED, id)`: GL_INVALID_ENUM for another target;
    /// GL_INVALID_OPERATION for id 0 or while a query is active. An id never generated
    /// is accepted (GL 1.5 allows it).
    pub fn begin_query(&mut self, target: u32, id: u32) -> GlResult {
        self.outside_begin_end()?;
        check_target(target)?;
        if id == 0 || self.queries.active.is_some() {
            return Err(GlError::InvalidOperation);
        }
        let counter = self.queries.new_counter();
        if let Some(Some(old)) = self.queries.objects.get(&id) {
            self.queries.totals.remove(&old.counter);
        }
        self.queries.objects.insert(
            id,
            Some(QueryObject {
                counter,
                result: None,
            }),
        );
        self.queries.active = Some(id);
        self.fragment.sample_counter = counter;
        self.dirty();
        Ok(())
    }

    /// `glEndQuery(GL_SAMPLES_PASSED)`: GL_INVALID_ENUM for another target,
    /// GL_INVALID_OPERATION when no query is active. The result is counted as the
    /// primitives recorded so far are drawn.
    pub fn end_query(&mut self, target: u32) -> GlResult {
        self.outside_begin_end()?;
        check_target(target)?;
        if self.queries.active.take().is_none() {
            return Err(GlError::InvalidOperation);
        }
        self.fragment.sample_counter = 0;
        self.dirty();
        Ok(())
    }

    /// `glGetQueryiv(GL_SAMPLES_PASSED, pname)`: GL_CURRENT_QUERY (the active query's
    /// name, or 0) or GL_QUERY_COUNTER_BITS (64); GL_INVALID_ENUM otherwise.
    pub fn get_query(&mut self, target: u32, pname: u32) -> GlResult<i32> {
        self.outside_begin_end()?;
        check_target(target)?;
        match pname {
            gl::CURRENT_QUERY => Ok(self.queries.active.unwrap_or(0) as i32),
            gl::QUERY_COUNTER_BITS => Ok(64),
            _ => Err(GlError::InvalidEnum),
        }
    }

    /// `glGetQueryObject[u]iv`: GL_QUERY_RESULT (the samples that passed, waiting for
    /// the drawing) or GL_QUERY_RESULT_AVAILABLE (always true: asking draws); the value
    /// is returned as u64. GL_INVALID_OPERATION for a name that is no query object or is
    /// the active query, GL_INVALID_ENUM for another pname.
    pub fn get_query_object(&mut self, id: u32, pname: u32) -> GlResult<u64> {
        self.outside_begin_end()?;
        let Some(Some(obj)) = self.queries.objects.get(&id).copied() else {
            return Err(GlError::InvalidOperation);
        };
        if self.queries.active == Some(id) {
            return Err(GlError::InvalidOperation);
        }
        if !matches!(pname, gl::QUERY_RESULT | gl::QUERY_RESULT_AVAILABLE) {
            return Err(GlError::InvalidEnum);
        }
        let result = match obj.result {
            Some(r) => r,
            None => {
                self.collect_samples();
                let r = self.queries.totals.remove(&obj.counter).unwrap_or(0);
                if let Some(Some(o)) = self.queries.objects.get_mut(&id) {
                    o.result = Some(r);
                }
                r
            }
        };
        Ok(if pname == gl::QUERY_RESULT {
            result
        } else {
            u64::from(gl::TRUE)
        })
    }

    /// Draws what is recorded and moves the bands' sample counts into the totals of the
    /// queries still waiting for them.
    fn collect_samples(&mut self) {
        let counts = self.render.drawn().take_samples();
        for (counter, n) in counts {
            if self.queries.pending(counter) {
                *self.queries.totals.entry(counter).or_insert(0) += n;
            }
        }
    }
}

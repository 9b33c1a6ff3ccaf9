//! The limits a search runs under: a deadline and a memory budget. Memory is the process's
//! resident size as Linux reports it in `/proc/self/statm`, read every few thousand steps, so a
//! search stops cleanly with an outcome instead of being killed by the allocator.

use std::time::{Duration, Instant};

/// How many checks pass between two readings of the resident size.
const MEMORY_EVERY: u32 = 4096;

/// When to give up.
#[derive(Clone, Debug)]
pub struct Limits {
    /// The instant after which the search stops.
    pub deadline: Instant,
    /// The most resident memory, in bytes, if limited.
    pub memory_bytes: Option<u64>,
}

impl Limits {
    /// Limits of `time` from now and no memory limit.
    pub fn time(time: Duration) -> Limits {
        Limits { deadline: Instant::now() + time, memory_bytes: None }
    }
}

/// Which limit stopped a search.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Exceeded {
    /// The deadline passed.
    Time,
    /// The process grew past the memory limit.
    Memory,
}

/// Checks limits cheaply, many times a second.
pub(crate) struct LimitCheck {
    limits: Limits,
    until_memory: u32,
}

impl LimitCheck {
    pub(crate) fn new(limits: &Limits) -> LimitCheck {
        LimitCheck { limits: limits.clone(), until_memory: 0 }
    }

    /// Which limit, if any, is exceeded now.
    pub(crate) fn exceeded(&mut self) -> Option<Exceeded> {
        if Instant::now() > self.limits.deadline {
            return Some(Exceeded::Time);
        }
        let limit = self.limits.memory_bytes?;
        if self.until_memory > 0 {
            self.until_memory -= 1;
            return None;
        }
        self.until_memory = MEMORY_EVERY;
        (resident_bytes()? > limit).then_some(Exceeded::Memory)
    }
}

/// The resident set size of this process, where the system says (Linux).
pub fn resident_bytes() -> Option<u64> {
    let statm = std::fs::read_to_string("/proc/self/statm").ok()?;
    let pages: u64 = statm.split_whitespace().nth(1)?.parse().ok()?;
    Some(pages * 4096)
}

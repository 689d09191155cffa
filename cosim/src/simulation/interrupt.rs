//! The stop flag: a run stops at the next step boundary once [`request`] was called (by the
//! command line's signal handler, or by an embedding program), and its results are flushed.
//! Installing signal handlers is the program's job, not the engine's.

use std::sync::atomic::{AtomicBool, Ordering};

static REQUESTED: AtomicBool = AtomicBool::new(false);

/// Whether the process asked its runs to stop.
pub fn requested() -> bool {
    REQUESTED.load(Ordering::Relaxed)
}

/// Asks every running simulation of the process to stop at its next step.
pub fn request() {
    REQUESTED.store(true, Ordering::Relaxed);
}

//! Criterion's measurement of this thread's CPU time (`CLOCK_THREAD_CPUTIME_ID` through `cpu-time`): on a
//! shared machine a wall clock also counts the time other processes held the core. Shared by the
//! benches (`#[path]`-included: pam-arm's `plant` and fmu-plant's `derivatives`).
use criterion::measurement::{Measurement, ValueFormatter, WallTime};

/// CPU time of the benchmarking thread, ns.
pub struct ThreadCpuTime;

static WALL: WallTime = WallTime;

impl Measurement for ThreadCpuTime {
    type Intermediate = cpu_time::ThreadTime;
    type Value = f64;

    fn start(&self) -> Self::Intermediate {
        cpu_time::ThreadTime::now()
    }

    fn end(&self, start: Self::Intermediate) -> f64 {
        start.elapsed().as_nanos() as f64
    }

    fn add(&self, a: &f64, b: &f64) -> f64 {
        a + b
    }

    fn zero(&self) -> f64 {
        0.0
    }

    fn to_f64(&self, value: &f64) -> f64 {
        *value
    }

    fn formatter(&self) -> &dyn ValueFormatter {
        // Nanoseconds, as the wall clock's values: its formatter prints them.
        WALL.formatter()
    }
}

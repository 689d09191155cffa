//! The master's time grid, one rule for every algorithm: the time after `n` steps is
//! `start + n h` (never a sum of steps), the run takes `N = ceil((stop - start) / h)` steps (a
//! quotient within rounding of a whole number is that number) and the last step ends exactly at
//! the stop time: shorter when the grid does not divide the interval, never past it.
//!
//! [`Grid::new`] refuses, before anything runs, a step that cannot advance time (at the start or
//! at the stop time the step is below what an `f64` can add there) and more than [`MAX_STEPS`]
//! steps (a run without a bound on time or disk).

use crate::{Error, Result};

/// The most communication steps one run may take (10⁹: the 600 s demo takes 6·10⁴).
pub const MAX_STEPS: u64 = 1_000_000_000;

/// Relative tolerance under which `(stop - start) / h` counts as a whole number of steps.
const ON_GRID: f64 = 1e-9;

/// The time grid of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
    /// The number of steps to the stop time.
    steps: u64,
    /// Whether the last step is a whole step `h` (the grid divides the interval).
    divides: bool,
}

/// A number for a message: plain when short, else in scientific notation (no 300-digit numbers).
pub fn num(value: f64) -> String {
    let magnitude = value.abs();
    if value == 0.0 || !value.is_finite() || (1e-4..1e9).contains(&magnitude) {
        format!("{value}")
    } else {
        format!("{value:e}")
    }
}

impl Grid {
    /// The grid from `start` to `stop` by `step`, checked (see the module documentation).
    pub fn new(start: f64, stop: f64, step: f64) -> Result<Grid> {
        if !step.is_finite() || step <= 0.0 {
            return Err(Error::Usage(format!(
                "step size must be positive and finite, got {}",
                num(step)
            )));
        }
        if !start.is_finite() || !stop.is_finite() {
            return Err(Error::Usage(format!(
                "start time {} and stop time {} must be finite",
                num(start),
                num(stop)
            )));
        }
        if stop < start {
            return Err(Error::Usage(format!(
                "stop time {} is before start time {}",
                num(stop),
                num(start)
            )));
        }
        for at in [start, stop] {
            // The grid times must grow by about h at every step: h must be well above the spacing
            // of f64 there (a quarter of h is the most rounding a grid time may carry).
            if step < 4.0 * spacing(at) {
                return Err(Error::Usage(format!(
                    "step size {} cannot advance time at t = {}: the smallest step there is {} (4 ulp)",
                    num(step),
                    num(at),
                    num(4.0 * spacing(at))
                )));
            }
        }
        let ratio = (stop - start) / step;
        let whole = ratio.round();
        let divides = (ratio - whole).abs() <= ON_GRID * whole.max(1.0);
        let count = if divides { whole } else { ratio.ceil() };
        if count > MAX_STEPS as f64 {
            return Err(Error::Usage(format!(
                "{} steps of {} from {} to {}: more than the limit of {MAX_STEPS} steps per run",
                num(count),
                num(step),
                num(start),
                num(stop)
            )));
        }
        Ok(Grid {
            start,
            stop,
            step,
            steps: count as u64,
            divides,
        })
    }

    /// The number of steps of the whole run.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The time after `n` steps: `start + n h`, the stop time after the last.
    pub fn time(&self, n: u64) -> f64 {
        if n >= self.steps {
            self.stop
        } else {
            self.start + n as f64 * self.step
        }
    }

    /// The size of step `n + 1` (from `time(n)`): `h`, the remainder to the stop time for the last
    /// step when the grid does not divide the interval.
    pub fn step_size(&self, n: u64) -> f64 {
        if n + 1 >= self.steps && !self.divides {
            self.stop - self.time(n)
        } else {
            self.step
        }
    }

    /// The number of steps that reach `until` (clamped to the stop time); a time within rounding of
    /// a grid point is that point.
    pub fn steps_until(&self, until: f64) -> u64 {
        if until >= self.stop {
            return self.steps;
        }
        let ratio = (until - self.start) / self.step;
        let whole = ratio.round();
        let n = if (ratio - whole).abs() <= ON_GRID * whole.max(1.0) {
            whole
        } else {
            ratio.ceil()
        };
        (n.max(0.0) as u64).min(self.steps)
    }
}

/// The distance from `value` to the next larger `f64` in magnitude.
fn spacing(value: f64) -> f64 {
    let magnitude = value.abs();
    f64::from_bits(magnitude.to_bits() + 1) - magnitude
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Finding 6 of issue 20: `--stop-time 1 --step 0.1` took 11 steps, the last at 1.0999999999999999.
    #[test]
    fn bug_stop_time_is_never_passed() {
        let grid = Grid::new(0.0, 1.0, 0.1).unwrap();
        assert_eq!(grid.steps(), 10);
        assert_eq!(grid.time(10), 1.0);
        assert_eq!(grid.time(3), 3.0 * 0.1);
        let demo = Grid::new(0.0, 600.0, 0.01).unwrap();
        assert_eq!(demo.steps(), 60_000);
        assert_eq!(demo.time(60_000), 600.0);
        // A grid that does not divide: the last step is shorter and ends at the stop time.
        let short = Grid::new(0.0, 1.05, 0.1).unwrap();
        assert_eq!(short.steps(), 11);
        assert!((short.step_size(10) - 0.05).abs() < 1e-12);
        assert_eq!(short.time(11), 1.05);
        assert_eq!(short.step_size(9), 0.1);
        for n in 0..short.steps() {
            assert!(short.time(n) + short.step_size(n) <= 1.05 + 1e-15);
        }
    }

    /// Finding 11 of issue 20: a step that cannot advance time looped forever.
    #[test]
    fn bug_a_step_that_cannot_advance_time_is_refused() {
        let error = Grid::new(1e17, 1e17 + 100.0, 1.0).unwrap_err().to_string();
        assert!(
            error.contains("step size 1 cannot advance time at t = 1e17"),
            "{error}"
        );
        let error = Grid::new(0.0, 1.0, 1e-300).unwrap_err().to_string();
        assert!(error.contains("cannot advance time at t = 1"), "{error}");
        let error = Grid::new(0.0, 1e12, 0.01).unwrap_err().to_string();
        assert!(
            error.contains("1e14 steps of 0.01 from 0 to 1e12"),
            "{error}"
        );
        assert!(error.contains("limit of 1000000000 steps"), "{error}");
        // stopTime="1e300": refused, and the message prints no 300-digit number (finding 16).
        let error = Grid::new(0.0, 1e300, 0.01).unwrap_err().to_string();
        assert!(error.contains("at t = 1e300"), "{error}");
        assert!(Grid::new(0.0, f64::INFINITY, 0.01).is_err());
        assert!(Grid::new(0.0, 1.0, f64::NAN).is_err());
        assert!(Grid::new(2.0, 1.0, 0.1).is_err());
    }

    #[test]
    fn steps_until_takes_a_grid_point_within_rounding() {
        let grid = Grid::new(0.0, 600.0, 0.01).unwrap();
        assert_eq!(grid.steps_until(30.0), 3000);
        assert_eq!(grid.steps_until(30.005), 3001);
        assert_eq!(grid.steps_until(1e9), 60_000);
        assert_eq!(grid.steps_until(-1.0), 0);
        assert_eq!(Grid::new(0.0, 0.0, 0.1).unwrap().steps(), 0);
    }

    #[test]
    fn numbers_in_messages_are_short() {
        assert_eq!(num(0.5), "0.5");
        assert_eq!(num(1e300), "1e300");
        assert_eq!(num(1e-300), "1e-300");
        assert_eq!(num(600.01), "600.01");
    }
}

//! Soft real-time pacing (`rig.mode = soft_real_time`, DCP SRT): where a step's deadlines lie on the
//! wall clock, and how a step takes its measurements.
//!
//! The rig's clock starts at the first doStep (STC_run then, not at initialization, so that the arm
//! does not run while the importer is still starting). The rig ticks every period `P` from that
//! instant `S` on: the tick at `S + jP` advances the arm over `[(j-1)P, jP]` with the newest valve
//! command and sends the measurements of `jP`. The importer's schedule is offset by half a period:
//! simulation time `t` is due at `S + P/2 + (t - t0)`. So the commands of the step at `t` reach the
//! rig half a period before the tick that applies them, and the measurements of `t + h` are in hand
//! half a period before the step's deadline: lock-step's semantics on a real-time clock, with half
//! a period of slack each way.
//!
//! Deadlines are absolute (the schedule's origin never moves), and a step never waits for a fresh
//! measurement beyond the point where the rig's next tick is due: after the deadline it takes the
//! newest measurement received; when none is newer than the last step's (a tick the rig skipped, a
//! lost datagram, an importer catching up after a slow step), it waits at most `0.4 P` for one and
//! otherwise keeps the last one. Before this (issue 20, finding 14) a step waited for a fresh
//! measurement without bound, so each missed tick or slow step cost a whole period for good and
//! the lateness grew for the whole session. Only when no fresh measurement came for `rig.timeout`
//! is the link lost.

use std::time::{Duration, Instant};

use dcp::{DcpError, DcpMaster};

/// The wall clock (a trait so that the deadline arithmetic is tested with an injected clock).
pub trait Clock {
    fn now(&self) -> Instant;
    fn sleep_until(&self, at: Instant);
}

/// `std::time::Instant` and `std::thread::sleep`.
pub struct WallClock;

impl Clock for WallClock {
    fn now(&self) -> Instant {
        Instant::now()
    }
    fn sleep_until(&self, at: Instant) {
        let left = at.saturating_duration_since(Instant::now());
        if !left.is_zero() {
            std::thread::sleep(left);
        }
    }
}

/// Where measurements come from: the newest one not taken before, waiting for one until `until`
/// (`None` if none came).
pub trait Measurements {
    fn newest(&mut self, until: Instant) -> Result<Option<Vec<f64>>, DcpError>;
}

impl Measurements for DcpMaster {
    fn newest(&mut self, until: Instant) -> Result<Option<Vec<f64>>, DcpError> {
        let wait = until.saturating_duration_since(Instant::now());
        Ok(self.receive_outputs(wait)?.map(|o| o.values))
    }
}

/// The schedule of one session, from its first step on.
#[derive(Debug)]
pub struct Pacing {
    /// Wall instant at which simulation time `sim_start` is due.
    origin: Instant,
    sim_start: f64,
    period: Duration,
    /// When the last fresh measurement was taken (the link is lost after `rig.timeout` without one).
    last_fresh: Instant,
    /// Steps that kept the last measurement (none newer came in time).
    pub stale_steps: u64,
}

impl Pacing {
    /// `rig_start`: when the rig's clock started (STC_run answered); `sim_start`: the first step's
    /// time; `period`: the rig's cycle.
    pub fn new(rig_start: Instant, sim_start: f64, period: Duration) -> Pacing {
        Pacing {
            origin: rig_start + period / 2,
            sim_start,
            period,
            last_fresh: rig_start,
            stale_steps: 0,
        }
    }

    /// The wall instant at which simulation time `t` is due.
    pub fn due(&self, t: f64) -> Instant {
        let ahead = t - self.sim_start;
        if ahead.is_finite() && ahead > 0.0 {
            // Beyond 2^40 s (35 000 years) a deadline is as good as never.
            let far = Duration::from_secs(1 << 40);
            let ahead = Duration::try_from_secs_f64(ahead).unwrap_or(far).min(far);
            self.origin + ahead
        } else {
            self.origin
        }
    }

    /// How late a step at time `t` is called at `now` (zero when early).
    pub fn lateness(&self, now: Instant, t: f64) -> Duration {
        now.saturating_duration_since(self.due(t))
    }

    /// The measurements at the end `t_end` of a step of length `h`: sleeps until `t_end` is due,
    /// takes the newest measurement, or waits for one at most until `0.4 P` past the deadline
    /// (not at all when the step is shorter than a period: most such steps see no tick). `None`:
    /// none newer came, keep the last one; an error when none came for `timeout`.
    pub fn measurements(
        &mut self,
        clock: &impl Clock,
        source: &mut impl Measurements,
        t_end: f64,
        h: f64,
        timeout: Duration,
    ) -> Result<Option<Vec<f64>>, DcpError> {
        let deadline = self.due(t_end);
        clock.sleep_until(deadline);
        let grace = if h >= self.period.as_secs_f64() {
            self.period.mul_f64(0.4)
        } else {
            Duration::ZERO
        };
        let give_up = (deadline + grace).max(clock.now());
        match source.newest(give_up)? {
            Some(values) => {
                self.last_fresh = clock.now();
                Ok(Some(values))
            }
            None if clock.now().saturating_duration_since(self.last_fresh) > timeout => {
                Err(DcpError::Timeout {
                    waiting_for: "fresh measurements (DAT_input_output) from the rig".into(),
                    after: timeout,
                })
            }
            None => {
                self.stale_steps += 1;
                Ok(None)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::Cell;
    use std::rc::Rc;

    /// A clock that moves only when told to.
    #[derive(Clone)]
    struct FakeClock(Rc<Cell<Instant>>);

    impl FakeClock {
        fn advance(&self, by: Duration) {
            self.0.set(self.0.get() + by);
        }
    }

    impl Clock for FakeClock {
        fn now(&self) -> Instant {
            self.0.get()
        }
        fn sleep_until(&self, at: Instant) {
            self.0.set(self.0.get().max(at));
        }
    }

    /// A rig ticking every `period` from `start`, each tick's measurement arriving `latency`
    /// later, except the ticks in `skipped` (an overloaded rig, a lost datagram).
    struct FakeRig {
        clock: FakeClock,
        start: Instant,
        period: Duration,
        latency: Duration,
        skipped: Vec<u64>,
        taken: u64,
    }

    impl FakeRig {
        fn arrival(&self, tick: u64) -> Instant {
            self.start + self.period * tick as u32 + self.latency
        }
    }

    impl Measurements for FakeRig {
        fn newest(&mut self, until: Instant) -> Result<Option<Vec<f64>>, DcpError> {
            let now = self.clock.now();
            let arrived = |t: u64, by: Instant| !self.skipped.contains(&t) && self.arrival(t) <= by;
            // The newest tick arrived by now, else the first one arriving by `until`.
            let mut newest = None;
            let mut tick = self.taken + 1;
            while self.arrival(tick) <= now {
                if arrived(tick, now) {
                    newest = Some(tick);
                }
                tick += 1;
            }
            if newest.is_none() {
                let next = (self.taken + 1..)
                    .find(|&t| !self.skipped.contains(&t))
                    .unwrap();
                if self.arrival(next) <= until {
                    self.clock.sleep_until(self.arrival(next));
                    newest = Some(next);
                } else {
                    self.clock.sleep_until(until);
                }
            }
            Ok(newest.map(|t| {
                self.taken = t;
                vec![t as f64]
            }))
        }
    }

    /// A fake clock, a rig of period 10 ms and 300 us latency that skips the ticks `skipped`, and
    /// the pacing of 10 ms steps from the clock's start.
    fn fake_rig(skipped: Vec<u64>) -> (FakeClock, FakeRig, Pacing) {
        let clock = FakeClock(Rc::new(Cell::new(Instant::now())));
        let period = Duration::from_millis(10);
        let start = clock.now();
        let rig = FakeRig {
            clock: clock.clone(),
            start,
            period,
            latency: Duration::from_micros(300),
            skipped,
            taken: 0,
        };
        (clock, rig, Pacing::new(start, 0.0, period))
    }

    /// 300 steps of 10 ms against a rig of period 10 ms that skips two ticks, with an importer
    /// that takes 50 us between steps and stalls 35 ms once (an ILC update at a trial's end):
    /// the lateness comes back to the overhead within a few steps and never exceeds the stall;
    /// only the steps around the skipped ticks and the stall keep a measurement.
    #[test]
    fn lateness_stays_bounded_after_skipped_ticks_and_a_slow_step() {
        let (clock, mut rig, mut pacing) = fake_rig(vec![40, 41, 150]);
        let h = 0.01;
        let mut lateness = Vec::new();
        let mut values = Vec::new();
        for k in 0..300 {
            let t = k as f64 * h;
            lateness.push(pacing.lateness(clock.now(), t));
            let y = pacing
                .measurements(&clock, &mut rig, t + h, h, Duration::from_secs(2))
                .unwrap();
            if let Some(y) = y {
                values.push((k, y[0]));
            }
            clock.advance(Duration::from_micros(50));
            if k == 200 {
                clock.advance(Duration::from_millis(35));
            }
        }
        let ms = |d: &Duration| d.as_secs_f64() * 1e3;
        // On schedule, a step is called 50 us after the last one's deadline.
        for (k, late) in lateness.iter().enumerate() {
            let bound = if (201..206).contains(&k) { 36.0 } else { 4.5 };
            assert!(ms(late) <= bound, "step {k}: {} ms late", ms(late));
        }
        let on_time = lateness.iter().filter(|l| ms(l) < 0.1).count();
        assert!(on_time >= 290, "{on_time} of 300 steps within 0.1 ms");
        assert!(
            lateness[299] < Duration::from_micros(100),
            "{:?}",
            lateness[299]
        );
        // On schedule, step k takes the measurements of tick k + 1 (lock-step's t + h).
        for &(k, tick) in values
            .iter()
            .filter(|(k, _)| *k < 39 || (60..149).contains(k))
        {
            assert_eq!(tick, (k + 1) as f64, "step {k}");
        }
        assert!(
            (3..=8).contains(&pacing.stale_steps),
            "{}",
            pacing.stale_steps
        );
    }

    #[test]
    fn no_fresh_measurement_for_the_timeout_is_a_lost_link() {
        let (clock, mut rig, mut pacing) = fake_rig((5..1000).collect());
        let timeout = Duration::from_millis(100);
        let mut k = 0;
        let error = loop {
            match pacing.measurements(&clock, &mut rig, (k + 1) as f64 * 0.01, 0.01, timeout) {
                Ok(_) => k += 1,
                Err(e) => break e,
            }
            assert!(k < 100, "no error after {k} steps");
        };
        assert!(matches!(error, DcpError::Timeout { .. }), "{error}");
        // The last fresh measurement was tick 4, at about 45 ms; the error comes 100 ms later.
        assert!((13..=16).contains(&k), "error at step {k}");
    }

    #[test]
    fn time_before_the_start_or_not_finite_is_due_at_the_origin() {
        let start = Instant::now();
        let pacing = Pacing::new(start, 2.0, Duration::from_millis(10));
        assert_eq!(pacing.due(1.0), start + Duration::from_millis(5));
        assert_eq!(pacing.due(f64::NAN), start + Duration::from_millis(5));
        assert_eq!(
            pacing.due(2.5),
            start + Duration::from_millis(5) + Duration::from_millis(500)
        );
        assert!(pacing.due(1e300) > start + Duration::from_secs(1 << 40));
    }
}

//! The random disturbances as smooth functions of time (issue 19 item 5): a Gauss-Markov process
//! sampled exactly at its own knots and interpolated between them, so that the integrator steps over
//! it instead of restarting at every communication step.
//!
//! **What and why.** The wearer's torque and the muscle drift are first-order filtered noise
//! (Ornstein-Uhlenbeck, stationary standard deviation σ, correlation time τ). The exact discretisation
//! x_{k+1} = ρ x_k + σ √(1 − ρ²) ξ_k, ρ = e^{−T/τ}, held over each 10 ms call (the former model) makes
//! the torque jump every call by σ√(1 − ρ²) ≈ 0.16 σ: each jump excites the arm's fast modes
//! (gas-spring stiffness on the link inertias, ≈ 300 s⁻¹) and the error-controlled integrator resolves
//! the transient, 40 right-hand sides per 10 ms instead of 7. A held sample at a longer period only makes
//! the jumps larger. Here the process is the same exact discretisation, but at knots t_k = t₀ + kT with
//! its own period T = τ / [`KNOTS_PER_CORRELATION_TIME`], and between knots the Catmull-Rom cubic
//! p(s) = Σ_j w_j(s) x_{k−1+j}, s = (t − t_k)/T ∈ [0, 1], divided by its standard deviation
//! √v(s), v(s) = Σ_jl w_j w_l ρ^{|j−l|}:
//!
//! * at every instant x(t) is Gaussian with exactly the variance σ² (v(0) = v(1) = 1, and the division
//!   restores it between knots, where the cubic alone would have 3 % less at s = ½);
//! * at the knots the sequence is exactly the Ornstein-Uhlenbeck discretisation: correlation ρ^{|j−k|}
//!   between x(t_j) and x(t_k), the former process's autocorrelation e^{−|Δt|/τ};
//! * the path is C¹ (v′(0) = 2 w′(0)ᵀCe₁ = ρ − ρ = 0, so the division keeps the Catmull-Rom slopes at the
//!   knots) and band-limited: it has no content above the knots' Nyquist frequency 1/(2T) = 4/τ
//!   ≈ 25 f_c, where the first-order spectrum holds 2.5 % of the variance;
//! * the phase-averaged autocorrelation lies within 0.03 of e^{−|Δt|/τ} at every lag (it is flatter at
//!   lags under T, the smoothing) and its integral, the correlation time, is 1.017 τ.
//!
//! `tests.rs` measures all of this over long runs against these formulas (the
//! `disturbances::tests::knot_noise_*` tests), with bounds of a few standard errors of the estimators.

use serde::{Deserialize, Serialize};

use crate::sensors::SplitMix64;

/// Knots per correlation time τ: T = τ/8. The deviations of the autocorrelation from e^{−|Δt|/τ} scale
/// with 1/this (0.06 at 4, 0.03 at 8, 0.015 at 16), the cost of the integrator with this (the curvature
/// of the path grows with the knot rate).
pub const KNOTS_PER_CORRELATION_TIME: f64 = 8.0;

/// Knots beyond which [`KnotNoise::advance_to`] jumps instead of stepping.
pub const FAR_KNOTS: f64 = 1000.0;

/// Most channels of one process (the drift: gas temperature and four rest contractions).
pub const MAX_CHANNELS: usize = 5;

/// The Catmull-Rom weights of the knots x_{k−1}, x_k, x_{k+1}, x_{k+2} at s ∈ [0, 1].
pub(super) fn weights(s: f64) -> [f64; 4] {
    let (s2, s3) = (s * s, s * s * s);
    [
        0.5 * (-s + 2.0 * s2 - s3),
        0.5 * (2.0 - 5.0 * s2 + 3.0 * s3),
        0.5 * (s + 4.0 * s2 - 3.0 * s3),
        0.5 * (-s2 + s3),
    ]
}

/// v(s) = wᵀCw with C_jl = ρ^{|j−l|}: the variance of the cubic between knots of unit variance.
fn cubic_variance(w: &[f64; 4], rho: f64) -> f64 {
    let (r2, r3) = (rho * rho, rho * rho * rho);
    w.iter().map(|x| x * x).sum::<f64>()
        + 2.0 * rho * (w[0] * w[1] + w[1] * w[2] + w[2] * w[3])
        + 2.0 * r2 * (w[0] * w[2] + w[1] * w[3])
        + 2.0 * r3 * w[0] * w[3]
}

/// One interval [t_k, t_k + T] of a knot process: the four knots around it, unit variance per channel.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Window {
    /// t_k, s (plant time).
    pub start_s: f64,
    /// T, s.
    pub period_s: f64,
    /// ρ = e^{−T/τ}.
    pub correlation: f64,
    /// x_{k−1}, x_k, x_{k+1}, x_{k+2} of each channel.
    pub knots: [[f64; 4]; MAX_CHANNELS],
}

impl Window {
    /// The unit-variance value of every channel at time `t_s` (clamped into the interval).
    pub fn value(&self, t_s: f64) -> [f64; MAX_CHANNELS] {
        let s = ((t_s - self.start_s) / self.period_s).clamp(0.0, 1.0);
        let w = weights(s);
        let scale = 1.0 / cubic_variance(&w, self.correlation).sqrt();
        std::array::from_fn(|c| {
            let x = &self.knots[c];
            scale * (w[0] * x[0] + w[1] * x[1] + w[2] * x[2] + w[3] * x[3])
        })
    }

    /// The end of the interval, t_k + T, s.
    pub fn end_s(&self) -> f64 {
        self.start_s + self.period_s
    }
}

/// A knot process: its current window and generator (saved with the plant).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct KnotNoise {
    window: Window,
    channels: usize,
    rng: SplitMix64,
}

impl KnotNoise {
    /// A process of `channels` channels and correlation time `tau_s` from `t0_s`, started from its
    /// stationary law (`stationary`) or at rest (x_{−1} = x_0 = 0: the value and slope 0 at t₀).
    pub fn new(
        channels: usize,
        tau_s: f64,
        t0_s: f64,
        stationary: bool,
        mut rng: SplitMix64,
    ) -> KnotNoise {
        let period_s = tau_s / KNOTS_PER_CORRELATION_TIME;
        let rho = (-1.0 / KNOTS_PER_CORRELATION_TIME).exp();
        let innovation = (1.0 - rho * rho).sqrt();
        let mut knots = [[0.0; 4]; MAX_CHANNELS];
        for x in knots.iter_mut().take(channels) {
            let mut previous = if stationary {
                rng.next_standard_normal()
            } else {
                0.0
            };
            x[0] = previous;
            for (j, knot) in x.iter_mut().enumerate().skip(1) {
                *knot = if j == 1 && !stationary {
                    0.0
                } else {
                    rho * previous + innovation * rng.next_standard_normal()
                };
                previous = *knot;
            }
        }
        KnotNoise {
            window: Window {
                start_s: t0_s,
                period_s,
                correlation: rho,
                knots,
            },
            channels,
            rng,
        }
    }

    /// The current window.
    pub fn window(&self) -> &Window {
        &self.window
    }

    /// Moves the window on by one knot: x_{k+3} = ρ x_{k+2} + √(1 − ρ²) ξ per channel, with the period of
    /// correlation time `tau_s` (a changed parameter acts from the next knot on).
    fn shift(&mut self, tau_s: f64) {
        let w = &mut self.window;
        w.start_s += w.period_s;
        w.period_s = tau_s / KNOTS_PER_CORRELATION_TIME;
        let rho = w.correlation;
        let innovation = (1.0 - rho * rho).sqrt();
        for x in w.knots.iter_mut().take(self.channels) {
            let next = rho * x[3] + innovation * self.rng.next_standard_normal();
            *x = [x[1], x[2], x[3], next];
        }
    }

    /// Moves the window on until it holds `t_s` (t_k ≤ t < t_k + T). More than [`FAR_KNOTS`] knots on
    /// (a process switched on late, a far time), the window jumps there with four knots drawn from the
    /// stationary law: after 1000 knots (125 τ) the correlation with the old ones is e^{−125} = 0 in
    /// double precision, so this is the same law, in bounded time.
    pub fn advance_to(&mut self, t_s: f64, tau_s: f64) {
        let w = &self.window;
        if (t_s - w.start_s) / w.period_s > FAR_KNOTS {
            let knots = ((t_s - w.start_s) / w.period_s).floor();
            let start_s = w.start_s + knots * w.period_s;
            let rng = self.rng;
            *self = KnotNoise::new(self.channels, tau_s, start_s, true, rng);
        }
        while t_s >= self.window.end_s() {
            self.shift(tau_s);
        }
    }

    /// The windows that cover [t0, t0 + dt], in order, the process left at the one that holds t0 + dt.
    pub fn cover(&mut self, t0_s: f64, dt: f64, tau_s: f64, out: &mut Vec<Window>) {
        self.advance_to(t0_s, tau_s);
        out.push(self.window);
        while self.window.end_s() < t0_s + dt {
            self.shift(tau_s);
            out.push(self.window);
        }
    }

    /// Every knot value (a restored state is checked: `plant/restore.rs`).
    pub(crate) fn values(&self) -> impl Iterator<Item = f64> + '_ {
        self.window.knots.iter().flatten().copied()
    }

    /// The window's start and period, s (checked on restore: a period ≤ 0 would never move on).
    pub(crate) fn timing(&self) -> (f64, f64) {
        (self.window.start_s, self.window.period_s)
    }
}

/// The window of `windows` (consecutive, ascending) that holds `t_s`.
pub fn window_at(windows: &[Window], t_s: f64) -> &Window {
    windows
        .iter()
        .rev()
        .find(|w| w.start_s <= t_s)
        .unwrap_or(&windows[0])
}

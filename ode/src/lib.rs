//! Error-controlled one-step ODE solvers for run-time sized systems `y' = f(t, y)`, with dense
//! output so that a caller can locate roots of functions of the solution inside a step (the Model
//! Exchange importer locates state events this way).
//!
//! - [`Method::DormandPrince`]: the explicit Dormand-Prince 5(4) pair (Dormand & Prince 1980), FSAL,
//!   with Shampine's 4th-order continuous extension (Hairer, Nørsett & Wanner, *Solving ODEs I*,
//!   section II.6), for non-stiff problems;
//! - [`Method::Rosenbrock`]: the linearly implicit Rosenbrock 2(3) method of Shampine & Reichelt
//!   (*The MATLAB ODE Suite*, 1997, the `ode23s` scheme), L-stable, with its own 2nd-order
//!   continuous extension, for stiff problems. The Jacobian is formed by forward differences
//!   (a W-method in practice: the order conditions hold for the exact Jacobian, the error
//!   estimate controls the step either way).
//!
//! This crate is meant to be shared: `pam-arm`'s fixed-size plant integrators
//! (`pam-arm/src/plant/integrator.rs`, `rosenbrock.rs`) use the same two families on `[f64; 26]` and can
//! move onto it later.

// Stage, tableau and matrix loops read clearest with indices over several arrays at once.
#![allow(clippy::needless_range_loop)]

mod dopri;
mod linalg;
mod rosenbrock;

pub use linalg::Lu;

/// Work vector holding the candidate solution of an attempt.
pub(crate) const Y_NEW: usize = 6;
/// Work vector holding f at the candidate.
pub(crate) const F_NEW: usize = 5;
/// Work vector for stage arguments.
pub(crate) const Y_TEMP: usize = 7;

/// Which method [`Solver`] uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// Dormand-Prince 5(4), explicit (non-stiff).
    #[default]
    DormandPrince,
    /// Rosenbrock 2(3), linearly implicit, L-stable (stiff).
    Rosenbrock,
}

impl std::str::FromStr for Method {
    type Err = String;
    fn from_str(text: &str) -> Result<Method, String> {
        match text {
            "dopri5" | "dormand-prince" => Ok(Method::DormandPrince),
            "rosenbrock" | "ros23" => Ok(Method::Rosenbrock),
            other => Err(format!(
                "unknown solver `{other}` (expected dopri5 or rosenbrock)"
            )),
        }
    }
}

/// The right-hand side `f(t, y)`. Errors of the system (an FMU call that failed) abort the step.
pub trait System {
    type Error;
    fn derivatives(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Self::Error>;
}

/// Tolerances and step limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    pub method: Method,
    pub relative_tolerance: f64,
    pub absolute_tolerance: f64,
    /// The largest step (0 or infinite: none).
    pub max_step: f64,
    /// Steps below this are refused as a failure to converge.
    pub min_step: f64,
}

impl Default for Settings {
    fn default() -> Settings {
        Settings {
            method: Method::DormandPrince,
            relative_tolerance: 1e-6,
            absolute_tolerance: 1e-8,
            max_step: f64::INFINITY,
            min_step: 1e-14,
        }
    }
}

impl Settings {
    /// Refuses tolerances that are not positive and finite, naming the value.
    pub fn validate(&self) -> Result<(), String> {
        for (name, value) in [
            ("relative tolerance", self.relative_tolerance),
            ("absolute tolerance", self.absolute_tolerance),
        ] {
            if !(value > 0.0 && value.is_finite() && value < 1.0) {
                return Err(format!("{name} must be in (0, 1), got {value}"));
            }
        }
        if self.max_step.is_nan() || self.max_step < 0.0 {
            return Err(format!("max step must be positive, got {}", self.max_step));
        }
        Ok(())
    }
}

/// Why a step failed.
#[derive(Debug, PartialEq)]
pub enum StepError<E> {
    /// The system's own error.
    System(E),
    /// The step size fell below `min_step` at time `t`.
    StepTooSmall { t: f64, h: f64 },
    /// The iteration matrix of the Rosenbrock method is singular at time `t`.
    Singular { t: f64 },
    /// The solution is not finite at time `t`.
    NotFinite { t: f64 },
}

impl<E: std::fmt::Display> std::fmt::Display for StepError<E> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StepError::System(e) => write!(f, "{e}"),
            StepError::StepTooSmall { t, h } => write!(
                f,
                "the solver's step fell to {h:e} s at t = {t}: the error cannot be controlled (a stiff model needs --solver rosenbrock, or a looser --tolerance)"
            ),
            StepError::Singular { t } => {
                write!(f, "the Rosenbrock iteration matrix is singular at t = {t}")
            }
            StepError::NotFinite { t } => write!(f, "the solution is not finite at t = {t}"),
        }
    }
}

/// Counts for reports and benchmarks.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Stats {
    pub accepted: u64,
    pub rejected: u64,
    pub evaluations: u64,
    pub jacobians: u64,
}

/// A one-step solver: [`Solver::restart`] at a point, then [`Solver::step`] repeatedly; after a step,
/// [`Solver::interpolate`] gives the solution anywhere in `[t_previous, t]`.
#[derive(Debug, Clone)]
pub struct Solver {
    settings: Settings,
    pub(crate) n: usize,
    pub(crate) t: f64,
    pub(crate) t_previous: f64,
    pub(crate) y: Vec<f64>,
    pub(crate) y_previous: Vec<f64>,
    /// f(t, y) at the current point (both methods need it first).
    pub(crate) f: Vec<f64>,
    pub(crate) h: f64,
    pub(crate) dense: Vec<Vec<f64>>,
    pub(crate) work: Vec<Vec<f64>>,
    pub(crate) lu: Option<Lu>,
    pub(crate) jacobian: Vec<f64>,
    /// The time at which `jacobian` was formed at the current point (reused after a rejection).
    pub(crate) jacobian_at: Option<f64>,
    pub(crate) stats: Stats,
    /// Absolute tolerance per component (all `settings.absolute_tolerance` unless set).
    absolute: Vec<f64>,
    /// The last step was a sliver's Euler step: interpolate linearly.
    linear: bool,
}

impl Solver {
    pub fn new(settings: Settings, n: usize) -> Solver {
        let stages = 8;
        Solver {
            settings,
            n,
            t: 0.0,
            t_previous: 0.0,
            y: vec![0.0; n],
            y_previous: vec![0.0; n],
            f: vec![0.0; n],
            h: 0.0,
            dense: vec![vec![0.0; n]; 5],
            work: vec![vec![0.0; n]; stages],
            lu: None,
            jacobian: vec![0.0; n * n],
            jacobian_at: None,
            stats: Stats::default(),
            absolute: vec![settings.absolute_tolerance; n],
            linear: false,
        }
    }

    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// One absolute tolerance per component (e.g. the relative tolerance times each state's nominal
    /// value, as FMI 2.0 section 3.2.2 suggests).
    pub fn set_absolute_tolerances(&mut self, absolute: &[f64]) {
        assert_eq!(absolute.len(), self.n, "one tolerance per state");
        self.absolute.copy_from_slice(absolute);
    }

    pub fn stats(&self) -> Stats {
        self.stats
    }

    pub fn t(&self) -> f64 {
        self.t
    }

    pub fn t_previous(&self) -> f64 {
        self.t_previous
    }

    /// The step size the next [`Solver::step`] tries first.
    pub fn next_step(&self) -> f64 {
        self.h
    }

    pub fn y(&self) -> &[f64] {
        &self.y
    }

    /// Starts (again) at `(t, y)`: evaluates `f` there and chooses a first step unless `h` is given
    /// (the last step size, after an event). Call it after every discontinuity.
    pub fn restart<S: System>(
        &mut self,
        system: &mut S,
        t: f64,
        y: &[f64],
        h: Option<f64>,
    ) -> Result<(), StepError<S::Error>> {
        assert_eq!(y.len(), self.n, "one value per state");
        self.t = t;
        self.t_previous = t;
        self.y.copy_from_slice(y);
        self.y_previous.copy_from_slice(y);
        self.jacobian_at = None;
        self.evaluate(system, t, None)?;
        self.h = match h {
            Some(h) if h > 0.0 => h,
            _ => self.initial_step(system)?,
        };
        Ok(())
    }

    fn evaluate<S: System>(
        &mut self,
        system: &mut S,
        t: f64,
        into: Option<usize>,
    ) -> Result<(), StepError<S::Error>> {
        self.stats.evaluations += 1;
        let out = match into {
            None => &mut self.f,
            Some(k) => &mut self.work[k],
        };
        system
            .derivatives(t, &self.y, out)
            .map_err(StepError::System)
    }

    /// f(t, work[Y_NEW]) into work[F_NEW].
    fn evaluate_new<S: System>(
        &mut self,
        system: &mut S,
        t: f64,
    ) -> Result<(), StepError<S::Error>> {
        self.stats.evaluations += 1;
        let candidate = std::mem::take(&mut self.work[Y_NEW]);
        let result = system.derivatives(t, &candidate, &mut self.work[F_NEW]);
        self.work[Y_NEW] = candidate;
        result.map_err(StepError::System)
    }

    /// f(t, work[Y_TEMP]) into work[k].
    pub(crate) fn evaluate_temp<S: System>(
        &mut self,
        system: &mut S,
        t: f64,
        k: usize,
    ) -> Result<(), StepError<S::Error>> {
        self.stats.evaluations += 1;
        let temp = std::mem::take(&mut self.work[Y_TEMP]);
        let result = system.derivatives(t, &temp, &mut self.work[k]);
        self.work[Y_TEMP] = temp;
        result.map_err(StepError::System)
    }

    /// The RMS norm of `error` weighted by the tolerances between y and the candidate.
    pub(crate) fn error_norm(&self, error: impl Fn(usize) -> f64) -> f64 {
        let mut sum = 0.0;
        for i in 0..self.n {
            let sc = self.scale(i, self.y[i], self.work[Y_NEW][i]);
            sum += (error(i) / sc).powi(2);
        }
        (sum / self.n.max(1) as f64).sqrt()
    }

    /// Takes the candidate of the last attempt: `work[Y_NEW]`, `work[F_NEW]`.
    fn accept(&mut self, t_new: f64) {
        self.t_previous = self.t;
        self.t = t_new;
        std::mem::swap(&mut self.y_previous, &mut self.y);
        std::mem::swap(&mut self.y, &mut self.work[Y_NEW]);
        std::mem::swap(&mut self.f, &mut self.work[F_NEW]);
        self.jacobian_at = None;
        self.linear = false;
    }

    /// The error norm's weight of component `i` between two values.
    fn scale(&self, i: usize, a: f64, b: f64) -> f64 {
        self.absolute[i] + self.settings.relative_tolerance * a.abs().max(b.abs())
    }

    /// Hairer-Wanner's starting step (Solving ODEs I, II.4): one explicit Euler step to estimate
    /// the second derivative.
    fn initial_step<S: System>(&mut self, system: &mut S) -> Result<f64, StepError<S::Error>> {
        let n = self.n.max(1) as f64;
        let (mut d0, mut d1) = (0.0, 0.0);
        for i in 0..self.n {
            let sc = self.scale(i, self.y[i], self.y[i]);
            d0 += (self.y[i] / sc).powi(2);
            d1 += (self.f[i] / sc).powi(2);
        }
        let (d0, d1) = ((d0 / n).sqrt(), (d1 / n).sqrt());
        let h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        let h0 = h0.min(self.max_step());
        let saved = self.y.clone();
        for i in 0..self.n {
            self.y[i] = saved[i] + h0 * self.f[i];
        }
        self.evaluate(system, self.t + h0, Some(0))?;
        self.y.copy_from_slice(&saved);
        let mut d2 = 0.0;
        for i in 0..self.n {
            let sc = self.scale(i, self.y[i], self.y[i]);
            d2 += ((self.work[0][i] - self.f[i]) / sc).powi(2);
        }
        let d2 = (d2 / n).sqrt() / h0;
        let order = match self.settings.method {
            Method::DormandPrince => 5.0,
            Method::Rosenbrock => 3.0,
        };
        let h1 = if d1.max(d2) <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / d1.max(d2)).powf(1.0 / order)
        };
        Ok((100.0 * h0).min(h1).min(self.max_step()))
    }

    fn max_step(&self) -> f64 {
        if self.settings.max_step > 0.0 {
            self.settings.max_step
        } else {
            f64::INFINITY
        }
    }

    /// One accepted step, not beyond `t_limit` (a communication point or a time event): retries
    /// with smaller steps until the error estimate is within tolerance. Returns the new time.
    pub fn step<S: System>(
        &mut self,
        system: &mut S,
        t_limit: f64,
    ) -> Result<f64, StepError<S::Error>> {
        let mut rejected_before = false;
        loop {
            let remaining = t_limit - self.t;
            let proposed = self.h.min(self.max_step());
            let mut h = proposed;
            // Land on the limit; halve the rest rather than leave a sliver before it.
            if h >= remaining * (1.0 - 1e-12) {
                h = remaining;
            } else if 2.0 * h > remaining {
                h = 0.5 * remaining;
            }
            if remaining
                <= self
                    .settings
                    .min_step
                    .max(8.0 * f64::EPSILON * self.t.abs())
            {
                // A sliver (a limit a rounding error away): one Euler step.
                for i in 0..self.n {
                    self.work[Y_NEW][i] = self.y[i] + remaining * self.f[i];
                }
                self.evaluate_new(system, t_limit)?;
                self.accept(t_limit);
                self.linear = true;
                self.h = proposed;
                return Ok(t_limit);
            }
            if h < self.settings.min_step {
                return Err(StepError::StepTooSmall { t: self.t, h });
            }
            let error = match self.settings.method {
                Method::DormandPrince => self.dopri_attempt(system, h)?,
                Method::Rosenbrock => self.rosenbrock_attempt(system, h)?,
            };
            let order = match self.settings.method {
                Method::DormandPrince => 5.0,
                Method::Rosenbrock => 3.0,
            };
            if error.is_nan() {
                return Err(StepError::NotFinite { t: self.t });
            }
            let factor = (0.9 * error.max(1e-10).powf(-1.0 / order)).clamp(0.2, 5.0);
            if error <= 1.0 {
                let t_new = if h == remaining { t_limit } else { self.t + h };
                self.accept(t_new);
                let next = h * if rejected_before {
                    factor.min(1.0)
                } else {
                    factor
                };
                // A step cut short by the limit does not shrink the next one.
                self.h = if h < proposed {
                    next.max(proposed)
                } else {
                    next
                };
                self.stats.accepted += 1;
                return Ok(t_new);
            }
            self.stats.rejected += 1;
            rejected_before = true;
            self.h = h * factor.min(0.5);
        }
    }

    /// The solution at `t` in `[t_previous, t]` of the last step, into `out`.
    pub fn interpolate(&self, t: f64, out: &mut [f64]) {
        let h = self.t - self.t_previous;
        if h <= 0.0 {
            out.copy_from_slice(&self.y);
            return;
        }
        let s = ((t - self.t_previous) / h).clamp(0.0, 1.0);
        if self.linear {
            for (i, value) in out.iter_mut().enumerate() {
                *value = self.y_previous[i] + s * (self.y[i] - self.y_previous[i]);
            }
            return;
        }
        match self.settings.method {
            Method::DormandPrince => dopri::interpolate(&self.dense, s, out),
            Method::Rosenbrock => rosenbrock::interpolate(&self.y_previous, &self.dense, h, s, out),
        }
    }
}

#[cfg(test)]
mod tests;

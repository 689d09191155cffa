//! Integrators of the plant over one communication step with the valve voltages held.
//!
//! * [`Integrator::Adaptive`] (the default): the spool's first-order lag solved exactly over the step
//!   (the voltage is held, so x(t) = x_cmd + (x₀ − x_cmd)e^(−t/τ_v)), and the rest of the state by the
//!   Dormand-Prince 5(4) pair with Hairer's PI step-size control (DOPRI5: safety 0.9, β = 0.04, step
//!   ratio in [0.2, 10]) in a mixed absolute/relative max-norm. The proposed next step is carried from
//!   one `advance` to the next (and saved with the plant), so the step stays as long as free motion
//!   allows instead of being set by the stiffest mode the arm could meet.
//!   A call that starts with a joint resting in an end stop (in contact, and the proposed step at least
//!   [`STIFF_MIN_STEP_S`]) is integrated instead by the Rosenbrock-W method ROS34PW2 (`rosenbrock`) with
//!   a finite-difference Jacobian kept across calls ([`StiffMemory`], saved with the plant): the stop's
//!   stiff mode bounds an explicit step to ~5 ms there, the L-stable linearly implicit one takes 10 ms.
//! * [`Integrator::FixedRk4`]: the former integrator, classical RK4 on the whole state (spool included)
//!   in equal substeps inside the stability bound; kept as the reference for the accuracy tests.
//!
//! Both are deterministic: a fixed sequence of floating-point operations, no threads, no clock.

use super::model::{DriftBase, Model, N, Vector};
use super::rosenbrock::{self, Factors, Transformed};
use crate::disturbances::Varying;
use crate::{AXES, PlantError};

mod stiff;
use serde::{Deserialize, Serialize};
pub(super) use stiff::advance_stiff;
use stiff::{STIFF_KEEP_STEP_S, STIFF_MIN_STEP_S};
pub use stiff::{STIFF_MAX_WAIT_CALLS, StiffMemory};

/// Which integrator `Plant::advance` uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Integrator {
    /// Error-controlled Dormand-Prince 5(4) with the exact spool lag, ROS34PW2 while a joint rests in an
    /// end stop (the default).
    Adaptive,
    /// Fixed-substep classical RK4 with substeps ≤ min(`solver.max_substep`, stability bound): the reference.
    FixedRk4,
}

/// Settings of the plant's integrator. The tolerances are absolute, per kind of state, plus one relative
/// tolerance; a step is accepted when every component's error estimate is within atol + rtol·|y|.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SolverSettings {
    pub integrator: Integrator,
    /// Absolute tolerance on the joint angles, rad.
    pub angle_tolerance_rad: f64,
    /// Absolute tolerance on the joint velocities, rad/s.
    pub velocity_tolerance_rad_s: f64,
    /// Absolute tolerance on the chamber pressures, Pa.
    pub pressure_tolerance_pa: f64,
    /// Absolute tolerance on the Bouc-Wen states (dimensionless).
    pub hysteresis_tolerance: f64,
    /// Relative tolerance on every component.
    pub relative_tolerance: f64,
    /// Longest step of the adaptive integrator, s (the communication step bounds it too).
    pub max_step_s: f64,
    /// Factor on every tolerance for a step that starts or ends with a joint beyond its end stop: the
    /// stop's stiffness kink (10⁴ N·m/rad at contact, Table 1 limits) is where the error estimate of a
    /// smooth-solution method is least reliable, so contact is integrated more tightly (in (0, 1]). Acts on
    /// the DP5 steps only: the ROS34PW2 steps of a joint resting in a stop use the plain tolerances.
    pub contact_tolerance_factor: f64,
}

impl Default for SolverSettings {
    fn default() -> Self {
        Self {
            integrator: Integrator::Adaptive,
            // Tuned on issue 12's three accuracy tests (README "Integrator"): the velocity tolerance is the
            // one that binds; these keep every joint angle within 5·10⁻⁷ rad of the h/100 reference.
            angle_tolerance_rad: 2e-8,
            velocity_tolerance_rad_s: 2e-6,
            pressure_tolerance_pa: 1.0,
            hysteresis_tolerance: 2e-6,
            relative_tolerance: 2e-8,
            max_step_s: 0.05,
            contact_tolerance_factor: 0.01,
        }
    }
}

impl SolverSettings {
    /// Refuses tolerances and steps that are not finite and positive, naming the value.
    pub fn validate(&self) -> Result<(), PlantError> {
        for (name, value) in [
            ("angle_tolerance_rad", self.angle_tolerance_rad),
            ("velocity_tolerance_rad_s", self.velocity_tolerance_rad_s),
            ("pressure_tolerance_pa", self.pressure_tolerance_pa),
            ("hysteresis_tolerance", self.hysteresis_tolerance),
            ("max_step_s", self.max_step_s),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(PlantError::InvalidSolverSetting {
                    name,
                    value,
                    limit: "must be finite and > 0",
                });
            }
        }
        // Tolerances the integrator cannot meet in double precision (issue 20, finding 13: a
        // crafted FMU state with 1e-300 ran a step for seconds before failing): about 1e4 ulps
        // of the variable's scale (angles ~1 rad, pressures ~1e5 Pa).
        for (name, value, floor, limit) in [
            (
                "angle_tolerance_rad",
                self.angle_tolerance_rad,
                1e-12,
                "must be >= 1e-12",
            ),
            (
                "velocity_tolerance_rad_s",
                self.velocity_tolerance_rad_s,
                1e-12,
                "must be >= 1e-12",
            ),
            (
                "pressure_tolerance_pa",
                self.pressure_tolerance_pa,
                1e-6,
                "must be >= 1e-6",
            ),
            (
                "hysteresis_tolerance",
                self.hysteresis_tolerance,
                1e-12,
                "must be >= 1e-12",
            ),
        ] {
            if value < floor {
                return Err(PlantError::InvalidSolverSetting { name, value, limit });
            }
        }
        if !(self.contact_tolerance_factor > 0.0 && self.contact_tolerance_factor <= 1.0) {
            return Err(PlantError::InvalidSolverSetting {
                name: "contact_tolerance_factor",
                value: self.contact_tolerance_factor,
                limit: "must be in (0, 1]",
            });
        }
        if !(self.relative_tolerance.is_finite() && self.relative_tolerance >= 0.0) {
            return Err(PlantError::InvalidSolverSetting {
                name: "relative_tolerance",
                value: self.relative_tolerance,
                limit: "must be finite and >= 0",
            });
        }
        Ok(())
    }

    fn absolute_tolerances(&self) -> Vector {
        std::array::from_fn(|k| match k / AXES {
            0 => self.angle_tolerance_rad,
            1 => self.velocity_tolerance_rad_s,
            2 | 3 => self.pressure_tolerance_pa,
            _ => self.hysteresis_tolerance,
        })
    }
}

/// The step-size controller's memory, carried across `advance` calls (part of the saved plant state, so a
/// restored run takes the very same steps).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct StepControl {
    /// The step the controller proposes next, s (0: not yet chosen).
    pub next_step_s: f64,
    /// The error norm of the last accepted step (Hairer's `facold`, ≥ 10⁻⁴).
    pub previous_error: f64,
    /// Calls of DP5 to take in contact before the Rosenbrock-W steps are tried again (they stepped
    /// short the last time: the rest of the arm moving, not the stop's mode, set the step).
    pub stiff_wait_calls: u32,
    /// The wait after the next short-stepping Rosenbrock-W call (doubles each time, up to
    /// [`STIFF_MAX_WAIT_CALLS`]; 0 again once a call starts out of contact).
    pub stiff_backoff_calls: u32,
}

impl Default for StepControl {
    fn default() -> Self {
        Self {
            next_step_s: 0.0,
            previous_error: 1e-4,
            stiff_wait_calls: 0,
            stiff_backoff_calls: 0,
        }
    }
}

impl StepControl {
    /// Whether a call that starts in contact takes the Rosenbrock-W steps: the proposed step is long (the
    /// joint rests, it does not strike) and they have not stepped short lately.
    pub(super) fn wants_stiff(&self) -> bool {
        self.next_step_s >= STIFF_MIN_STEP_S && self.stiff_wait_calls == 0
    }

    /// After a Rosenbrock-W call: if it ends proposing less than [`STIFF_KEEP_STEP_S`] it was held by
    /// accuracy, where DP5's order 5 is cheaper (issue 19: the excited arm with axis 1 resting in its
    /// stop while the others move, 34 evaluations per 10 ms against DP5's 21), so DP5 takes the next
    /// calls, twice as many each time it happens again.
    pub(super) fn after_stiff(&mut self) {
        if self.next_step_s < STIFF_KEEP_STEP_S {
            self.stiff_backoff_calls =
                (2 * self.stiff_backoff_calls).clamp(1, STIFF_MAX_WAIT_CALLS);
            self.stiff_wait_calls = self.stiff_backoff_calls;
        } else {
            self.stiff_backoff_calls = 0;
        }
    }

    /// After a DP5 call, `in_contact` whether it started in contact.
    pub(super) fn after_explicit(&mut self, in_contact: bool) {
        if in_contact {
            self.stiff_wait_calls = self.stiff_wait_calls.saturating_sub(1);
        } else {
            self.stiff_wait_calls = 0;
            self.stiff_backoff_calls = 0;
        }
    }
}

/// Work counters of the adaptive integrator since the plant was built (not saved with the state).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct IntegratorStats {
    /// Right-hand-side evaluations.
    pub evaluations: u64,
    /// Accepted steps.
    pub accepted: u64,
    /// Rejected steps.
    pub rejected: u64,
    /// `advance` calls integrated by the Rosenbrock-W method (a joint resting in an end stop).
    pub stiff_calls: u64,
}

/// First step when the controller has no history, s: short against every time constant of the plant (the
/// valve's 2 ms lag), the controller lengthens it by up to 10× per step.
const FIRST_STEP_S: f64 = 1e-4;
/// Most steps (accepted or rejected) in one `advance` before it gives up.
const MAX_STEPS_PER_ADVANCE: u32 = 1_000_000;

// Dormand & Prince (1980), the coefficients of Hairer's DOPRI5: the nodes c₂..c₅, the rows of a (stage
// i + 2 from stages 1..i + 1; the last row is b, first same as last) and the error weights e = b − b̂.
const C: [f64; 4] = [1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0];
const A: [[f64; 6]; 6] = [
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

const SAFETY: f64 = 0.9;
const BETA: f64 = 0.04;
const EXPONENT: f64 = 0.2 - BETA * 0.75;
const MIN_RATIO: f64 = 0.2;
const MAX_RATIO: f64 = 10.0;

/// y + h Σ aᵢ kᵢ.
#[inline(always)]
fn combine<const K: usize>(y: &Vector, h: f64, terms: [(f64, &Vector); K]) -> Vector {
    let mut out = [0.0; N];
    for n in 0..N {
        let mut sum = 0.0;
        for (a, k) in &terms {
            sum += a * k[n];
        }
        out[n] = y[n] + h * sum;
    }
    out
}

/// The spool lag solved exactly: x(t) = x_cmd + (x₀ − x_cmd) e^(−t/τ_v) (PHYSICS.md 2b, τ_v ẋ = x_cmd − x).
#[derive(Clone, Copy, Debug)]
pub(super) struct SpoolLag {
    pub start: [f64; AXES],
    pub set_point: [f64; AXES],
    pub time_constant_s: f64,
}

/// What acts over one `advance`: the valves' set points (as the spool lag), the external torque held,
/// and the disturbances that vary within the call (ripple, drift, wearer's torque; None: all held).
#[derive(Clone, Copy, Debug)]
pub(super) struct HeldInputs<'a> {
    pub spool: SpoolLag,
    pub external_n_m: [f64; AXES],
    pub varying: Option<(&'a Varying, DriftBase)>,
}

impl HeldInputs<'_> {
    /// ẏ at time t of the call (the spool where its lag has brought it by then, the varying
    /// disturbances where their paths are then).
    pub(super) fn rate(&self, model: &Model, t: f64, y: &Vector) -> Vector {
        self.rate_with_spool(model, t, y, &self.spool.at(t))
    }

    fn rate_with_spool(&self, model: &Model, t: f64, y: &Vector, spool: &[f64; AXES]) -> Vector {
        match &self.varying {
            None => model.derivative(y, spool, &self.external_n_m),
            Some((varying, base)) => {
                let offsets = varying.at(t);
                let external: [f64; AXES] =
                    std::array::from_fn(|i| self.external_n_m[i] + offsets.torque_n_m[i]);
                model
                    .with_offsets(&offsets, base)
                    .derivative(y, spool, &external)
            }
        }
    }

    /// The ends of the integration segments of a call of `dt`, ascending, `dt` last: the spools' centre
    /// crossings and the knots of the varying disturbances, where the right-hand side has a kink in time.
    fn segment_ends(&self, dt: f64) -> Vec<f64> {
        let (crossings, count) = self.spool.centre_crossings(dt);
        let mut ends: Vec<f64> = crossings[..count].to_vec();
        if let Some((varying, _)) = &self.varying {
            ends.extend(varying.knots_within(dt));
            ends.sort_by(f64::total_cmp);
        }
        ends.push(dt);
        ends
    }
}

impl StepControl {
    /// The step to start a call with: the one proposed at the end of the last call, or the first
    /// step of a run, at most `max_step`.
    fn first_step(&self, max_step: f64) -> f64 {
        if self.next_step_s > 0.0 {
            self.next_step_s
        } else {
            FIRST_STEP_S
        }
        .min(max_step)
    }
}

impl SpoolLag {
    /// x(t), written x₀ + (x_cmd − x₀)(1 − e^(−t/τ_v)) so that x(0) is x₀ bit for bit (the right-hand side
    /// at the start of a step is then the one at the end of the previous step, see `advance_adaptive`).
    pub fn at(&self, t: f64) -> [f64; AXES] {
        let progress = -(-t / self.time_constant_s).exp_m1();
        std::array::from_fn(|i| self.start[i] + (self.set_point[i] - self.start[i]) * progress)
    }

    /// The times in (0, dt) at which a spool passes the centre, ascending (at most one per axis: the lag is
    /// monotone). There the valve's path conductances C_max·max(±x, 0) have a kink (PHYSICS.md 2b path
    /// table), so the right-hand side is not smooth in time; the integrator ends a step on each of them.
    /// x(t*) = 0 ⇔ t* = τ_v ln(1 − x₀/x_cmd), for x₀ and x_cmd of opposite signs.
    pub fn centre_crossings(&self, dt: f64) -> ([f64; AXES], usize) {
        let mut times = [0.0; AXES];
        let mut count = 0;
        for i in 0..AXES {
            let (x0, target) = (self.start[i], self.set_point[i]);
            if x0 * target < 0.0 {
                let t = self.time_constant_s * (1.0 - x0 / target).ln();
                if t > 0.0 && t < dt {
                    // Insertion keeps the list sorted (and the order deterministic).
                    let mut k = count;
                    while k > 0 && times[k - 1] > t {
                        times[k] = times[k - 1];
                        k -= 1;
                    }
                    times[k] = t;
                    count += 1;
                }
            }
        }
        (times, count)
    }
}

/// Integrates y over [0, dt] with the adaptive pair; returns y(dt) and ẏ there, or the step size at which
/// it gave up (the error estimate stayed non-finite or too large down to 10⁻¹⁴ dt). `control` is updated
/// in place. `start_rate`, if given, must be ẏ at y0 for these inputs (the last call's end rate when
/// neither the parameters nor the external torque changed): it saves one evaluation and changes no bit.
pub(super) fn advance_adaptive(
    model: &Model,
    settings: &SolverSettings,
    (control, stats): (&mut StepControl, &mut IntegratorStats),
    y0: &Vector,
    start_rate: Option<&Vector>,
    inputs: &HeldInputs,
    dt: f64,
) -> Result<(Vector, Vector), f64> {
    let evaluations = std::cell::Cell::new(0_u64);
    let f = |t: f64, y: &Vector| {
        evaluations.set(evaluations.get() + 1);
        inputs.rate(model, t, y)
    };
    let atol = settings.absolute_tolerances();
    let rtol = settings.relative_tolerance;
    let max_step = settings.max_step_s;
    let mut h = control.first_step(max_step);
    let mut t = 0.0;
    let mut y = *y0;
    let mut k1 = match start_rate {
        Some(rate) => *rate,
        None => f(0.0, &y),
    };
    let mut rejected = false;
    let mut steps = 0_u32;
    for end in inputs.segment_ends(dt) {
        loop {
            steps += 1;
            if steps > MAX_STEPS_PER_ADVANCE {
                return Err(h);
            }
            let remaining = end - t;
            // Land on the segment's end exactly; stretch by up to 1 % rather than leave a sliver.
            let last = h * 1.01 >= remaining;
            let step = if last { remaining } else { h };
            let k2 = f(t + C[0] * step, &combine(&y, step, [(A[0][0], &k1)]));
            let k3 = f(
                t + C[1] * step,
                &combine(&y, step, [(A[1][0], &k1), (A[1][1], &k2)]),
            );
            let k4 = f(
                t + C[2] * step,
                &combine(&y, step, [(A[2][0], &k1), (A[2][1], &k2), (A[2][2], &k3)]),
            );
            let k5 = f(
                t + C[3] * step,
                &combine(
                    &y,
                    step,
                    [
                        (A[3][0], &k1),
                        (A[3][1], &k2),
                        (A[3][2], &k3),
                        (A[3][3], &k4),
                    ],
                ),
            );
            let t_new = if last { end } else { t + step };
            let k6 = f(
                t_new,
                &combine(
                    &y,
                    step,
                    [
                        (A[4][0], &k1),
                        (A[4][1], &k2),
                        (A[4][2], &k3),
                        (A[4][3], &k4),
                        (A[4][4], &k5),
                    ],
                ),
            );
            let y_new = combine(
                &y,
                step,
                [
                    (A[5][0], &k1),
                    (A[5][2], &k3),
                    (A[5][3], &k4),
                    (A[5][4], &k5),
                    (A[5][5], &k6),
                ],
            );
            let k7 = f(t_new, &y_new);
            let mut error = 0.0_f64;
            for n in 0..N {
                let estimate = step
                    * (E[0] * k1[n]
                        + E[2] * k3[n]
                        + E[3] * k4[n]
                        + E[4] * k5[n]
                        + E[5] * k6[n]
                        + E[6] * k7[n]);
                let scale = atol[n] + rtol * y[n].abs().max(y_new[n].abs());
                // NaN compares false: a non-finite estimate is an infinite error.
                let ratio = (estimate / scale).abs();
                error = if ratio.is_nan() {
                    f64::INFINITY
                } else {
                    error.max(ratio)
                };
            }
            // Tighter only across a kink of the end-stop law (a joint changes piece: strikes, leaves,
            // passes the damper's ramp): a joint resting in a stop is on one smooth piece.
            if model.stop_pieces(&y) != model.stop_pieces(&y_new) {
                error /= settings.contact_tolerance_factor;
            }
            let grow = error.powf(EXPONENT);
            if error <= 1.0 {
                let factor = (grow / control.previous_error.powf(BETA) / SAFETY)
                    .clamp(1.0 / MAX_RATIO, 1.0 / MIN_RATIO);
                let mut proposal = step / factor;
                if rejected {
                    proposal = proposal.min(step);
                }
                // A last step shortened to land on the end says nothing against the step it replaced.
                if last && step < h && !rejected {
                    proposal = proposal.max(h);
                }
                control.previous_error = error.max(1e-4);
                stats.accepted += 1;
                h = proposal.min(max_step);
                rejected = false;
                y = y_new;
                // First same as last: the right-hand side is continuous at a segment's end too.
                k1 = k7;
                t = t_new;
                if last {
                    break;
                }
            } else {
                let shrink = if error.is_finite() {
                    (grow / SAFETY).min(1.0 / MIN_RATIO)
                } else {
                    1.0 / MIN_RATIO
                };
                h = step / shrink;
                rejected = true;
                stats.rejected += 1;
                if h.is_nan() || h <= dt * 1e-14 {
                    return Err(h);
                }
            }
        }
    }
    control.next_step_s = h;
    stats.evaluations += evaluations.get();
    Ok((y, k1))
}

/// The extended state of the reference integrator: y and the spool positions.
type Extended = [f64; N + AXES];

/// Integrates y and the spool ODE over [0, dt] in `substeps` equal classical RK4 steps (the former
/// integrator, kept as the reference).
pub(super) fn advance_fixed_rk4(
    model: &Model,
    y0: &Vector,
    inputs: &HeldInputs,
    dt: f64,
    substeps: u64,
) -> (Vector, [f64; AXES]) {
    let spool = &inputs.spool;
    let f = |t: f64, z: &Extended| -> Extended {
        let y: Vector = std::array::from_fn(|n| z[n]);
        let x: [f64; AXES] = std::array::from_fn(|i| z[N + i]);
        let rate = inputs.rate_with_spool(model, t, &y, &x);
        std::array::from_fn(|n| {
            if n < N {
                rate[n]
            } else {
                let i = n - N;
                (spool.set_point[i] - z[n]) / spool.time_constant_s
            }
        })
    };
    let plus = |z: &Extended, k: &Extended, h: f64| -> Extended {
        std::array::from_fn(|n| z[n] + h * k[n])
    };
    let h = dt / substeps as f64;
    let mut z: Extended = std::array::from_fn(|n| if n < N { y0[n] } else { spool.start[n - N] });
    for step in 0..substeps {
        let t = step as f64 * h;
        let k1 = f(t, &z);
        let k2 = f(t + 0.5 * h, &plus(&z, &k1, 0.5 * h));
        let k3 = f(t + 0.5 * h, &plus(&z, &k2, 0.5 * h));
        let k4 = f(t + h, &plus(&z, &k3, h));
        z = plus(
            &plus(&plus(&plus(&z, &k1, h / 6.0), &k2, h / 3.0), &k3, h / 3.0),
            &k4,
            h / 6.0,
        );
    }
    (
        std::array::from_fn(|n| z[n]),
        std::array::from_fn(|i| z[N + i]),
    )
}

//! The Rosenbrock-W (ROS34PW2) driver over one call for a joint resting in an end stop, with the
//! Jacobian it keeps across calls.
use super::*;

/// The Rosenbrock-W steps take over a call that starts in an end stop only when the step the controller
/// proposes is at least this long, s. While a joint strikes a stop and bounces, the steps are short for
/// accuracy (0.2-0.5 ms) and DP5's order 5 needs fewer evaluations than ROS34PW2's order 3; once it rests
/// there, DP5 is held near its stability bound by the stop's mode (≈ 3 ms on the forearm axes, 5 ms on
/// axis 1) and the implicit steps grow to the whole communication step.
pub(in crate::plant) const STIFF_MIN_STEP_S: f64 = 2e-3;
/// A Rosenbrock-W call that ends proposing a shorter step than this was held by accuracy, not by the
/// stop's mode (DP5 is held to ≈ 3-5 ms there by stability): DP5 takes the next calls, s.
pub(in crate::plant) const STIFF_KEEP_STEP_S: f64 = 4e-3;
/// Longest wait before the Rosenbrock-W steps are tried again in contact, calls (1.28 s at 10 ms).
pub const STIFF_MAX_WAIT_CALLS: u32 = 128;
/// Accepted Rosenbrock steps after which the Jacobian is taken again (1 s of resting in a stop at 10 ms).
const JACOBIAN_REFRESH_STEPS: u32 = 100;
/// A proposed step up to this factor longer than the current one keeps the current one (and its LU).
const KEEP_STEP_RATIO: f64 = 1.2;
/// Finite-difference floors of |yⱼ| per kind of state: rad, rad/s, Pa, Bouc-Wen.
const DIFFERENCE_FLOOR: [f64; 6] = [1.0, 1.0, 1.0e5, 1.0e5, 1.0, 1.0];

/// The Jacobian the Rosenbrock-W steps use while a joint is in an end stop: part of the plant state (it
/// shapes the steps, so a saved and restored plant must carry it), refreshed at well-defined points (the
/// first step in contact, a rejected step, every `JACOBIAN_REFRESH_STEPS` accepted steps).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct StiffMemory {
    /// ∂f/∂y by forward differences where it was last taken, row-major.
    jacobian: Box<[[f64; N]; N]>,
    /// Accepted steps since.
    age: u32,
    /// LU factors of I/(hγ) − T for the last step h (a cache, recomputed from `jacobian` when missing).
    #[serde(skip)]
    factors: Option<Box<Factors<N>>>,
}

impl StiffMemory {
    /// Every entry of the Jacobian (a restored state is checked: `restore.rs`).
    pub(crate) fn jacobian_values(&self) -> impl Iterator<Item = f64> + '_ {
        self.jacobian.iter().flatten().copied()
    }
}

impl PartialEq for StiffMemory {
    fn eq(&self, other: &Self) -> bool {
        self.age == other.age && self.jacobian == other.jacobian
    }
}

/// The max-norm of `estimate` in units of the tolerance; NaN counts as infinite.
fn error_norm(estimate: &Vector, y: &Vector, y_new: &Vector, atol: &Vector, rtol: f64) -> f64 {
    let mut error = 0.0_f64;
    for n in 0..N {
        let scale = atol[n] + rtol * y[n].abs().max(y_new[n].abs());
        let ratio = (estimate[n] / scale).abs();
        error = if ratio.is_nan() {
            f64::INFINITY
        } else {
            error.max(ratio)
        };
    }
    error
}

/// Integrates y over [0, dt] by ROS34PW2 with error control (`rosenbrock`), for a call that starts with a
/// joint in an end stop: the stop's stiff mode (10⁴ N·m/rad on a link's inertia, λ ≈ −100 ± 440i s⁻¹)
/// then bounds an explicit step to ~5 ms while the linearly implicit one takes the whole 10 ms.
/// `memory` is the Jacobian kept from earlier calls (None: take one now); on success it holds the one to
/// keep, on error it is left as it was (only its LU cache may differ). Returns y(dt).
pub(in crate::plant) fn advance_stiff(
    model: &Model,
    settings: &SolverSettings,
    (control, stats, memory): (
        &mut StepControl,
        &mut IntegratorStats,
        &mut Option<StiffMemory>,
    ),
    y0: &Vector,
    start_rate: Option<&Vector>,
    inputs: &HeldInputs,
    dt: f64,
) -> Result<Vector, f64> {
    let evaluations = std::cell::Cell::new(0_u64);
    let f = |t: f64, y: &Vector| {
        evaluations.set(evaluations.get() + 1);
        inputs.rate(model, t, y)
    };
    let floor: Vector = std::array::from_fn(|k| DIFFERENCE_FLOOR[k / AXES]);
    let coefficients = Transformed::new();
    let atol = settings.absolute_tolerances();
    let rtol = settings.relative_tolerance;
    let max_step = settings.max_step_s;
    let mut h = control.first_step(max_step);
    // What to put back on an error: the caller's memory if it was replaced, and its age.
    let original_age = memory.as_ref().map(|m| m.age);
    let mut replaced: Option<Option<StiffMemory>> = None;
    let mut t = 0.0;
    let mut y = *y0;
    let mut f0 = match start_rate {
        Some(rate) => *rate,
        None => f(0.0, &y),
    };
    // Whether the Jacobian was taken at the current (t, y).
    let mut fresh = false;
    let mut rejected = false;
    let mut steps = 0_u32;
    let fail = |memory: &mut Option<StiffMemory>, replaced: Option<Option<StiffMemory>>, h| {
        if let Some(original) = replaced {
            *memory = original;
        }
        if let (Some(m), Some(age)) = (memory.as_mut(), original_age) {
            m.age = age;
        }
        Err(h)
    };
    let mut segments = inputs.segment_ends(dt).into_iter().peekable();
    while let Some(end) = segments.next() {
        loop {
            steps += 1;
            if steps > MAX_STEPS_PER_ADVANCE {
                stats.evaluations += evaluations.get();
                return fail(memory, replaced, h);
            }
            let stale = memory
                .as_ref()
                .is_none_or(|m| m.age >= JACOBIAN_REFRESH_STEPS || (rejected && !fresh));
            if stale && !fresh {
                let jacobian =
                    rosenbrock::jacobian(f, t, &y, &f0, &floor, |k| model.is_constant_component(k));
                let previous = memory.replace(StiffMemory {
                    jacobian,
                    age: 0,
                    factors: None,
                });
                if replaced.is_none() {
                    replaced = Some(previous);
                }
                fresh = true;
            }
            let stiff = memory.as_mut().expect("taken above");
            let remaining = end - t;
            let last = h * 1.01 >= remaining;
            let step = if last { remaining } else { h };
            if stiff
                .factors
                .as_ref()
                .is_none_or(|lu| lu.step_s.to_bits() != step.to_bits())
            {
                stiff.factors = Factors::new(&stiff.jacobian, step).map(Box::new);
            }
            let t_new = if last { end } else { t + step };
            let (y_new, error) = match &stiff.factors {
                Some(factors) => {
                    let (y_new, estimate) = rosenbrock::step(f, &coefficients, factors, t, &y, &f0);
                    (y_new, error_norm(&estimate, &y, &y_new, &atol, rtol))
                }
                // A singular W: as a failed step.
                None => (y, f64::INFINITY),
            };
            if error <= 1.0 {
                let factor = (error.powf(1.0 / 3.0) / SAFETY).clamp(1.0 / 6.0, 1.0 / MIN_RATIO);
                let mut proposal = step / factor;
                if rejected {
                    proposal = proposal.min(step);
                }
                if last && step < h && !rejected {
                    proposal = proposal.max(h);
                }
                // Keep the step (and its factors) unless it can grow by more than 20 %.
                if proposal > step && proposal < KEEP_STEP_RATIO * step && !last {
                    proposal = step;
                }
                stats.accepted += 1;
                stiff.age += 1;
                h = proposal.min(max_step);
                rejected = false;
                fresh = false;
                y = y_new;
                t = t_new;
                if last {
                    break;
                }
                f0 = f(t, &y);
            } else {
                let shrink = if error.is_finite() {
                    (error.powf(1.0 / 3.0) / SAFETY).min(1.0 / MIN_RATIO)
                } else {
                    1.0 / MIN_RATIO
                };
                h = step / shrink;
                rejected = true;
                stats.rejected += 1;
                if h.is_nan() || h <= dt * 1e-14 {
                    stats.evaluations += evaluations.get();
                    return fail(memory, replaced, h);
                }
            }
        }
        if segments.peek().is_some() {
            f0 = f(t, &y);
        }
    }
    control.next_step_s = h;
    stats.evaluations += evaluations.get();
    Ok(y)
}

//! Inverse kinematics on top of `pam-kinematics` (which owns FK and the Jacobian; nothing here re-implements them).
//!
//! * Eq. 14: Moore-Penrose pseudo-inverse J⁺ = Jᵀ(JJᵀ)⁻¹ of the 3x4 position Jacobian.
//! * PHYSICS.md 4: damped least squares J^# = Jᵀ(JJᵀ + λ²I)⁻¹, with λ² = λ_max²(1 − (σ_min/ε)²) when σ_min < ε.
//! * Eq. 15 plus a null-space term: Δq = J^#(p_d − p(q)) + (I − J^#J)k₀∇H(q), iterated to convergence at
//!   every sample, so that q(p) is a function of the target point alone: a closed Cartesian path gives a
//!   closed (cyclic) joint path, which ILC needs (plain resolved-rate IK drifts 7° per lap on trajectory 2).

use nalgebra::{Matrix3, Matrix3x4, Matrix4, Matrix4x3, Vector3, Vector4};
use pam_kinematics::{JOINTS, forward_kinematics, jacobian, joint_limits_rad, tip_and_jacobian};

/// Damping settings of the damped-least-squares inverse (PHYSICS.md 4).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Damping {
    /// Singular value below which damping starts, m/rad (ε).
    pub epsilon: f64,
    /// Largest damping factor, m/rad (λ_max), reached at σ_min = 0.
    pub lambda_max: f64,
}

impl Default for Damping {
    fn default() -> Self {
        Damping {
            epsilon: 0.05,
            lambda_max: 0.05,
        }
    }
}

/// Eq. 14: J⁺ = Jᵀ(JJᵀ)⁻¹. `None` when JJᵀ is singular (rank < 3).
pub fn pseudo_inverse(jac: &Matrix3x4<f64>) -> Option<Matrix4x3<f64>> {
    let jjt: Matrix3<f64> = jac * jac.transpose();
    jjt.try_inverse().map(|inv| jac.transpose() * inv)
}

/// Smallest singular value of J, m/rad.
pub fn smallest_singular_value(jac: &Matrix3x4<f64>) -> f64 {
    let jjt: Matrix3<f64> = jac * jac.transpose();
    jjt.symmetric_eigenvalues().min().max(0.0).sqrt()
}

/// Damped least squares J^# = Jᵀ(JJᵀ + λ²I)⁻¹ with the variable damping of PHYSICS.md 4:
/// λ = 0 (the exact pseudo-inverse of Eq. 14) while σ_min ≥ ε.
pub fn damped_pseudo_inverse(jac: &Matrix3x4<f64>, damping: &Damping) -> Matrix4x3<f64> {
    let jjt: Matrix3<f64> = jac * jac.transpose();
    let lambda_sq = damping_sq(&jjt, damping);
    let jjt: Matrix3<f64> = jjt + Matrix3::identity() * lambda_sq;
    // JJᵀ + λ²I is symmetric positive definite whenever λ > 0 or J has full rank.
    let inv = jjt.try_inverse().unwrap_or_else(Matrix3::zeros);
    jac.transpose() * inv
}

/// λ² of PHYSICS.md 4 from JJᵀ: λ_max²(1 − (σ_min/ε)²) when σ_min < ε, else 0, with σ_min² the
/// smallest eigenvalue of JJᵀ ([`smallest_singular_value`]).
///
/// The eigenvalue is only needed when damping is near: an LDLᵀ factorisation of JJᵀ − cI,
/// c = ε² + 10⁻⁹ tr(JJᵀ), with three positive pivots proves λ_min(JJᵀ) > c up to its rounding
/// (a few 10⁻¹⁶ tr), and nalgebra's symmetric eigenvalues are within a few 10⁻¹⁶ ‖JJᵀ‖ of the
/// exact ones: both errors are 10⁶ times smaller than the margin, so the eigen decomposition
/// would also give σ_min ≥ ε, λ² = 0, and it is skipped (the same bits; every planned sample of
/// the paper's two trajectories has σ_min ≥ 0.12 m/rad, and planning trajectory 1 took 48 ms with
/// the decomposition at every iteration, 14 ms now). Otherwise, and for a non-finite ε, the
/// eigenvalues are computed as before.
pub fn damping_sq(jjt: &Matrix3<f64>, damping: &Damping) -> f64 {
    let margin = damping.epsilon * damping.epsilon + 1e-9 * jjt.trace();
    if positive_definite_after_shift(jjt, margin) {
        return 0.0;
    }
    let sigma_min = jjt.symmetric_eigenvalues().min().max(0.0).sqrt();
    if sigma_min < damping.epsilon {
        damping.lambda_max.powi(2) * (1.0 - (sigma_min / damping.epsilon).powi(2))
    } else {
        0.0
    }
}

/// Whether the symmetric `a − shift·I` has three positive LDLᵀ pivots (lower triangle read);
/// false for a non-finite shift.
fn positive_definite_after_shift(a: &Matrix3<f64>, shift: f64) -> bool {
    if !shift.is_finite() {
        return false;
    }
    let d0 = a[(0, 0)] - shift;
    let (l10, l20) = (a[(1, 0)] / d0, a[(2, 0)] / d0);
    let d1 = a[(1, 1)] - shift - l10 * a[(1, 0)];
    let b21 = a[(2, 1)] - l20 * a[(1, 0)];
    let d2 = a[(2, 2)] - shift - l20 * a[(2, 0)] - b21 * b21 / d1;
    // A NaN anywhere (a non-finite entry, a zero pivot) fails a comparison.
    d0 > 0.0 && d1 > 0.0 && d2 > 0.0
}

/// Secondary objective of the redundant arm, maximised in the null space of J.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct NullSpaceObjective {
    /// Preferred posture q₀ (rad): H_cyclic = −½‖q − q₀‖² keeps the solution a function of the target point.
    pub preferred_rad: [f64; JOINTS],
    /// Fraction of the joint range near each Table 1 limit where the limit-avoidance term acts.
    pub limit_margin: f64,
    /// Stiffness of the limit-avoidance term relative to the cyclic term (a quadratic penalty on the
    /// depth inside the margin; keep k₀(1 + weight) < 2 for the iteration to converge).
    pub limit_weight: f64,
}

impl NullSpaceObjective {
    /// ∇H: pull to q₀ plus a push away from a limit inside the margin (zero elsewhere, so far from the
    /// limits the solution is exactly the posture closest to q₀).
    pub fn gradient(&self, q: &[f64; JOINTS]) -> Vector4<f64> {
        let limits = joint_limits_rad();
        Vector4::from_fn(|i, _| {
            let (lo, hi) = limits[i];
            let margin = self.limit_margin * (hi - lo);
            let mut g = self.preferred_rad[i] - q[i];
            if margin > 0.0 {
                let below = (lo + margin - q[i]).max(0.0) / margin;
                let above = (q[i] - (hi - margin)).max(0.0) / margin;
                g += self.limit_weight * (below - above) * margin;
            }
            g
        })
    }
}

/// Settings of the per-sample IK solve.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct IkSettings {
    pub damping: Damping,
    /// Null-space gain k₀ per iteration (dimensionless, 0..1).
    pub null_space_gain: f64,
    /// Maximum iterations per sample.
    pub max_iterations: usize,
    /// Stop when the position error is below this (m) and the joint step below `step_tolerance_rad`.
    pub position_tolerance_m: f64,
    pub step_tolerance_rad: f64,
}

impl Default for IkSettings {
    fn default() -> Self {
        IkSettings {
            damping: Damping::default(),
            null_space_gain: 0.4,
            max_iterations: 500,
            position_tolerance_m: 1e-9,
            step_tolerance_rad: 1e-11,
        }
    }
}

/// Result of one IK solve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkSolution {
    pub q_rad: [f64; JOINTS],
    /// ‖p_d − p(q)‖ at the end, m.
    pub residual_m: f64,
    pub iterations: usize,
}

/// Solves p(q) = target from `seed`: Δq = J^#e + (I − J^#J)k₀∇H, repeated until both the task error and
/// the null-space motion have converged.
pub fn solve_point(
    target: &Vector3<f64>,
    seed: &[f64; JOINTS],
    objective: &NullSpaceObjective,
    settings: &IkSettings,
) -> IkSolution {
    let mut q = Vector4::from_column_slice(seed);
    let mut iterations = 0;
    while iterations < settings.max_iterations {
        iterations += 1;
        let qa: [f64; JOINTS] = q.into();
        let (tip, jac) = tip_and_jacobian(&qa);
        let error = target - tip;
        let jsharp = damped_pseudo_inverse(&jac, &settings.damping);
        let projector = Matrix4::identity() - jsharp * jac;
        let step = jsharp * error + projector * objective.gradient(&qa) * settings.null_space_gain;
        q += step;
        if error.norm() < settings.position_tolerance_m && step.norm() < settings.step_tolerance_rad
        {
            break;
        }
    }
    // With damping active, I − J^#J is not an exact null-space projector and the iteration can settle
    // with a small task error: finish with task-only Newton steps.
    for _ in 0..20 {
        let qa: [f64; JOINTS] = q.into();
        let error = target - forward_kinematics(&qa);
        if error.norm() < settings.position_tolerance_m {
            break;
        }
        q += damped_pseudo_inverse(&jacobian(&qa), &settings.damping) * error;
    }
    let qa: [f64; JOINTS] = q.into();
    IkSolution {
        q_rad: qa,
        residual_m: (target - forward_kinematics(&qa)).norm(),
        iterations,
    }
}

//! Kinematics of the 4-DOF PAM rehabilitation arm of Chu, Lin & Chen, *Appl. Sci.* 2022, 12, 8419.
//!
//! One implementation, shared: the plant computes `tip.x/y/z` with [`forward_kinematics`], the controller
//! plans its rehabilitation trajectories with the same function and its [`jacobian`].
//!
//! # Frame convention (correction of the paper, PHYSICS.md section 4)
//! Table 2 printed literally, with the joint angle of the encoder as θ, does not put the paper's initial
//! states on the start points of its trajectories (trajectory 2 misses by 0.36 m). The convention that fits
//! both starts within 3 mm reverses every joint sign and maps the D-H base frame to a world frame:
//!
//! * θ_DH = (−90° − q₁, 90° − q₂, −q₃, 90° − q₄), i.e. Table 2's offsets applied to −q;
//! * p_world = (x₀, z₀, −y₀): y forward, z up, and q = 0 is the arm hanging straight down.
//!
//! Angles are joint angles `q` in radians, as measured on the arm (axis numbering 1..4 as in the paper).
#![forbid(unsafe_code)]

use nalgebra::{Matrix3, Matrix3x4, Matrix4, Vector3};

/// Number of joints (axes) of the arm.
pub const JOINTS: usize = 4;

/// Table 2: offset along z_{i-1} of joint 3 (upper-arm length), m.
pub const D3_M: f64 = 0.29;
/// Table 2: length along x of link 4 (forearm), m.
pub const A4_M: f64 = 0.27;

/// Table 1: the arm's joint limits in degrees, (min, max) for axes 1..4.
pub const JOINT_LIMITS_DEG: [(f64, f64); JOINTS] =
    [(-5.0, 45.0), (-10.0, 100.0), (-10.0, 20.0), (0.0, 100.0)];

/// Table 1 limits in radians, (min, max) for axes 1..4.
pub fn joint_limits_rad() -> [(f64, f64); JOINTS] {
    JOINT_LIMITS_DEG.map(|(lo, hi)| (lo.to_radians(), hi.to_radians()))
}

/// One row of Table 2 (the D-H parameters), with the offset on θ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DhRow {
    /// Constant added to the joint's D-H angle, rad.
    pub theta_offset: f64,
    /// Translation along z_{i-1}, m.
    pub d: f64,
    /// Translation along x_i, m.
    pub a: f64,
    /// Rotation about x_i, rad.
    pub alpha: f64,
}

/// Table 2 of the paper.
pub const DH_TABLE: [DhRow; JOINTS] = [
    DhRow {
        theta_offset: -std::f64::consts::FRAC_PI_2,
        d: 0.0,
        a: 0.0,
        alpha: std::f64::consts::FRAC_PI_2,
    },
    DhRow {
        theta_offset: std::f64::consts::FRAC_PI_2,
        d: 0.0,
        a: 0.0,
        alpha: -std::f64::consts::FRAC_PI_2,
    },
    DhRow {
        theta_offset: 0.0,
        d: D3_M,
        a: 0.0,
        alpha: std::f64::consts::FRAC_PI_2,
    },
    DhRow {
        theta_offset: std::f64::consts::FRAC_PI_2,
        d: 0.0,
        a: A4_M,
        alpha: 0.0,
    },
];

/// The sign between a joint angle q and the D-H angle (PHYSICS.md section 4: all joint signs reversed).
pub const JOINT_SIGN: f64 = -1.0;

/// D-H angles θ_i of Eqs. 3-6 for joint angles `q` (rad), with Table 2's offsets and the sign convention.
pub fn dh_angles(q: &[f64; JOINTS]) -> [f64; JOINTS] {
    std::array::from_fn(|i| DH_TABLE[i].theta_offset + JOINT_SIGN * q[i])
}

/// Eq. 1: the homogeneous transform ^{i-1}A_i of one D-H row for the D-H angle `theta`.
pub fn dh_transform(row: &DhRow, theta: f64) -> Matrix4<f64> {
    let (st, ct) = theta.sin_cos();
    let (sa, ca) = row.alpha.sin_cos();
    Matrix4::new(
        ct,
        -st * ca,
        st * sa,
        row.a * ct,
        st,
        ct * ca,
        -ct * sa,
        row.a * st,
        0.0,
        sa,
        ca,
        row.d,
        0.0,
        0.0,
        0.0,
        1.0,
    )
}

/// Rotation from the D-H base frame (frame 0) to the world frame: world = (x₀, z₀, −y₀).
pub fn base_to_world() -> Matrix3<f64> {
    Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -1.0, 0.0)
}

/// Eq. 2: the cumulative transforms ^0T_i for i = 0..4 (^0T_0 = I), in the D-H base frame.
pub fn base_frames(q: &[f64; JOINTS]) -> [Matrix4<f64>; JOINTS + 1] {
    let theta = dh_angles(q);
    let mut frames = [Matrix4::identity(); JOINTS + 1];
    for i in 0..JOINTS {
        frames[i + 1] = frames[i] * dh_transform(&DH_TABLE[i], theta[i]);
    }
    frames
}

/// A joint seen from the world frame: where its axis passes and which way +q turns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointFrame {
    /// A point on the joint axis (origin of D-H frame i-1), world frame, m.
    pub origin: Vector3<f64>,
    /// Unit vector about which a positive q_i rotates the distal links (right-hand rule), world frame.
    pub axis: Vector3<f64>,
}

/// (sin x, cos x), within 2.3·10⁻¹⁶ of `f64::sin_cos` (tested on |x| ≤ 20), for the chain's hot path:
/// fdlibm's kernels (`__kernel_sin`, `__kernel_cos`, minimax on [−π/4, π/4]) after a Cody-Waite reduction
/// by π/2 in two parts, used for |x| < 10⁶ (|n| < 2²⁰); larger or non-finite x go to `f64::sin_cos`.
/// Inlined, it has no call, no rounding-mode save and no large-argument path (callgrind: the chain with
/// its four sines and cosines fell from about 600 to 450 instructions).
pub fn sin_cos_reduced(x: f64) -> (f64, f64) {
    const FRAC_2_PI: f64 = std::f64::consts::FRAC_2_PI;
    // fdlibm's constants, as its source gives them (hex words). π/2 = PIO2_HI + PIO2_LO, PIO2_HI with 33
    // significant bits (so n·PIO2_HI is exact for |n| < 2²⁰).
    const PIO2_HI: f64 = f64::from_bits(0x3FF9_21FB_5440_0000);
    const PIO2_LO: f64 = f64::from_bits(0x3DD0_B461_1A62_6331);
    const S1: f64 = f64::from_bits(0xBFC5_5555_5555_5549);
    const S2: f64 = f64::from_bits(0x3F81_1111_1110_F8A6);
    const S3: f64 = f64::from_bits(0xBF2A_01A0_19C1_61D5);
    const S4: f64 = f64::from_bits(0x3EC7_1DE3_57B1_FE7D);
    const S5: f64 = f64::from_bits(0xBE5A_E5E6_8A2B_9CEB);
    const S6: f64 = f64::from_bits(0x3DE5_D93A_5ACF_D57C);
    const C1: f64 = f64::from_bits(0x3FA5_5555_5555_554C);
    const C2: f64 = f64::from_bits(0xBF56_C16C_16C1_5177);
    const C3: f64 = f64::from_bits(0x3EFA_01A0_19CB_1590);
    const C4: f64 = f64::from_bits(0xBE92_7E4F_809C_52AD);
    const C5: f64 = f64::from_bits(0x3E21_EE9E_BDB4_B1C4);
    const C6: f64 = f64::from_bits(0xBDA8_FAE9_BE88_38D4);
    if x.is_nan() || x.abs() >= 1.0e6 {
        return x.sin_cos();
    }
    // Round to nearest by the 1.5·2⁵² shift (|x·2/π| < 2⁵¹), without a libm call.
    const SHIFT: f64 = 6_755_399_441_055_744.0;
    let n = (x * FRAC_2_PI + SHIFT) - SHIFT;
    let y = (x - n * PIO2_HI) - n * PIO2_LO;
    let z = y * y;
    let sin = y + y * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
    let cos = 1.0 - 0.5 * z + z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
    match (n as i64).rem_euclid(4) {
        0 => (sin, cos),
        1 => (cos, -sin),
        2 => (-sin, -cos),
        _ => (-cos, sin),
    }
}

/// sin α and cos α of Table 2's twists (±90°, 0) as exact numbers: `f64::sin_cos(FRAC_PI_2)` gives a
/// cosine of 6·10⁻¹⁷ instead of 0, and recomputing it on every call is what made the chain slow.
const DH_TWIST_SIN_COS: [(f64, f64); JOINTS] = [(1.0, 0.0), (-1.0, 0.0), (1.0, 0.0), (0.0, 1.0)];

/// The four joint axes and the tip, in the world frame, for joint angles `q` (rad).
///
/// The returned `tip` equals [`forward_kinematics`]. Distal link i spans from `joints[i].origin` to
/// `joints[i+1].origin` (or to the tip for link 4); links 1 and 2 have zero length (the shoulder is a
/// spherical joint), link 3 is the upper arm (d₃) and link 4 the forearm (a₄).
///
/// This is Eq. 2 as a chain of 3×3 rotations and translations (one `sin_cos` per joint, the twists exact),
/// the plant's hot path (every right-hand-side evaluation); [`base_frames`] is the 4×4 form it is tested
/// against.
pub fn joint_frames(q: &[f64; JOINTS]) -> ([JointFrame; JOINTS], Vector3<f64>) {
    let theta = dh_angles(q);
    // Base-frame rotation columns (x, y, z) and origin of frame i, starting at frame 0.
    let mut x = Vector3::new(1.0, 0.0, 0.0);
    let mut y = Vector3::new(0.0, 1.0, 0.0);
    let mut z = Vector3::new(0.0, 0.0, 1.0);
    let mut origin = Vector3::zeros();
    // world = (x₀, z₀, −y₀)
    let world = |v: Vector3<f64>| Vector3::new(v.x, v.z, -v.y);
    let mut joints = [JointFrame {
        origin: Vector3::zeros(),
        axis: Vector3::zeros(),
    }; JOINTS];
    for i in 0..JOINTS {
        joints[i] = JointFrame {
            origin: world(origin),
            axis: world(JOINT_SIGN * z),
        };
        let row = &DH_TABLE[i];
        let (st, ct) = sin_cos_reduced(theta[i]);
        // ^{i-1}A_i = Rot_z(θ) Trans_z(d) Trans_x(a) Rot_x(α) (Eq. 1), with Table 2's twists (±90°, 0)
        // and offsets (d only on row 3, a only on row 4) written out: multiplying by their exact zeros
        // would still cost, floating point cannot drop them.
        let x_new = x * ct + y * st;
        let y_rot = y * ct - x * st;
        let (y_new, z_new) = match DH_TWIST_SIN_COS[i] {
            (1.0, _) => (z, -y_rot),
            (-1.0, _) => (-z, y_rot),
            _ => (y_rot, z),
        };
        if row.d != 0.0 {
            origin += z * row.d;
        }
        if row.a != 0.0 {
            origin += x_new * row.a;
        }
        x = x_new;
        y = y_new;
        z = z_new;
    }
    (joints, world(origin))
}

/// Eq. 7 with the frame convention above: the tip (end of the forearm) in the world frame, m.
pub fn forward_kinematics(q: &[f64; JOINTS]) -> Vector3<f64> {
    joint_frames(q).1
}

/// Eq. 12: the 3x4 position Jacobian ∂p_world/∂q, from J_v,i = axis_i × (p_tip − origin_i).
pub fn jacobian(q: &[f64; JOINTS]) -> Matrix3x4<f64> {
    tip_and_jacobian(q).1
}

/// [`forward_kinematics`] and [`jacobian`] from one [`joint_frames`] (the same bits as calling
/// both; the IK iteration needs the two at every step).
pub fn tip_and_jacobian(q: &[f64; JOINTS]) -> (Vector3<f64>, Matrix3x4<f64>) {
    let (joints, tip) = joint_frames(q);
    let mut jac = Matrix3x4::zeros();
    for (i, joint) in joints.iter().enumerate() {
        jac.set_column(i, &joint.axis.cross(&(tip - joint.origin)));
    }
    (tip, jac)
}

/// Eq. 7 as printed (closed form in the raw D-H angles θ_i, base frame). Kept to check [`base_frames`].
pub fn eq7_closed_form(theta: &[f64; JOINTS]) -> Vector3<f64> {
    let (s1, c1) = theta[0].sin_cos();
    let (s2, c2) = theta[1].sin_cos();
    let (s3, c3) = theta[2].sin_cos();
    let (s4, c4) = theta[3].sin_cos();
    let (a4, d3) = (A4_M, D3_M);
    Vector3::new(
        -a4 * c4 * (s1 * s3 - c1 * c2 * c3) - d3 * c1 * s2 - a4 * c1 * s2 * s4,
        a4 * c4 * (c1 * s3 + c2 * c3 * s1) - d3 * s1 * s2 - a4 * s1 * s2 * s4,
        d3 * c2 + a4 * c2 * s4 + a4 * c3 * c4 * s2,
    )
}

/// Degrees to radians for a joint vector.
pub fn deg_to_rad(q_deg: &[f64; JOINTS]) -> [f64; JOINTS] {
    q_deg.map(f64::to_radians)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Table 7 start point of rehabilitation trajectory 1 (k = 0), world frame.
    const TRAJ1_START: [f64; 3] = [-0.05, 0.4, -0.16];
    /// Table 8 start point of rehabilitation trajectory 2 (k = 0), world frame.
    const TRAJ2_START: [f64; 3] = [0.0, 0.45, -0.20];

    #[test]
    fn dh_product_equals_printed_eq7() {
        for q_deg in [
            [0.0, 0.0, 0.0, 0.0],
            [11.0, 33.0, 17.5, 79.0],
            [40.0, -7.0, 12.0, 3.0],
        ] {
            let q = deg_to_rad(&q_deg);
            let t = base_frames(&q)[JOINTS];
            let product = Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]);
            let printed = eq7_closed_form(&dh_angles(&q));
            assert!(
                (product - printed).norm() < 1e-12,
                "{q_deg:?}: {product} vs {printed}"
            );
        }
    }

    #[test]
    fn initial_states_land_on_trajectory_starts() {
        // Table 9 initial state (joint 2 from Table 9, the others from Table 7).
        let tip1 = forward_kinematics(&deg_to_rad(&[11.0, 33.0, 17.5, 79.0]));
        let err1 = (tip1 - Vector3::from(TRAJ1_START)).norm();
        assert!(
            err1 < 0.005,
            "trajectory 1 start misses by {err1} m: {tip1}"
        );
        // Table 8 initial state.
        let tip2 = forward_kinematics(&deg_to_rad(&[0.0, 39.0, 0.0, 57.0]));
        let err2 = (tip2 - Vector3::from(TRAJ2_START)).norm();
        assert!(
            err2 < 0.005,
            "trajectory 2 start misses by {err2} m: {tip2}"
        );
    }

    #[test]
    fn reduced_sin_cos_matches_libm() {
        let mut worst = 0.0_f64;
        for k in -200_000..=200_000 {
            let x = f64::from(k) * 1.0e-4 + 1.0e-9 * f64::from(k % 7);
            let (s, c) = sin_cos_reduced(x);
            let (s0, c0) = x.sin_cos();
            worst = worst.max((s - s0).abs()).max((c - c0).abs());
        }
        assert!(worst <= 2.3e-16, "largest difference {worst}");
        for x in [1.0e5, -3.0e5, 1.0e7, f64::INFINITY, f64::NAN] {
            let (s, c) = sin_cos_reduced(x);
            let (s0, c0) = x.sin_cos();
            assert!(
                (s - s0).abs() <= 1e-9 || (s.is_nan() && s0.is_nan()),
                "{x}: {s} vs {s0}"
            );
            assert!((c - c0).abs() <= 1e-9 || (c.is_nan() && c0.is_nan()));
        }
    }

    #[test]
    fn fast_chain_equals_the_4x4_product() {
        for q_deg in [
            [0.0, 0.0, 0.0, 0.0],
            [11.0, 33.0, 17.5, 79.0],
            [40.0, -7.0, 12.0, 3.0],
            [-5.0, 100.0, -10.0, 100.0],
        ] {
            let q = deg_to_rad(&q_deg);
            let frames = base_frames(&q);
            let r = base_to_world();
            let (joints, tip) = joint_frames(&q);
            for (i, joint) in joints.iter().enumerate() {
                let t = &frames[i];
                let origin = r * Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]);
                let axis = r * (JOINT_SIGN * Vector3::new(t[(0, 2)], t[(1, 2)], t[(2, 2)]));
                assert!(
                    (joint.origin - origin).norm() < 1e-15,
                    "{q_deg:?} joint {i}"
                );
                assert!((joint.axis - axis).norm() < 1e-15, "{q_deg:?} joint {i}");
            }
            let t = &frames[JOINTS];
            let product_tip = r * Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]);
            assert!((tip - product_tip).norm() < 1e-15, "{q_deg:?}");
            assert_eq!(tip, forward_kinematics(&q));
        }
    }

    #[test]
    fn hanging_arm_points_down() {
        let tip = forward_kinematics(&[0.0; JOINTS]);
        assert!(
            (tip - Vector3::new(0.0, 0.0, -(D3_M + A4_M))).norm() < 1e-12,
            "{tip}"
        );
    }

    #[test]
    fn jacobian_matches_finite_differences() {
        let q = deg_to_rad(&[11.0, 33.0, 17.5, 79.0]);
        let jac = jacobian(&q);
        let h = 1e-6;
        for i in 0..JOINTS {
            let mut qp = q;
            let mut qm = q;
            qp[i] += h;
            qm[i] -= h;
            let fd = (forward_kinematics(&qp) - forward_kinematics(&qm)) / (2.0 * h);
            assert!(
                (fd - jac.column(i)).norm() < 1e-8,
                "column {i}: {fd} vs {}",
                jac.column(i)
            );
        }
    }
}

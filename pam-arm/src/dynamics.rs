//! Rigid-body dynamics of the 4-DOF arm: M(q) q̈ + h(q, q̇) = τ, with h = C(q, q̇) q̇ + g(q).
//!
//! The chain comes from `pam_kinematics::joint_frames` (world frame, z up, gravity (0, 0, −9.81)).
//! Method (Kane / virtual power, exact, O(bodies × joints)):
//! * each body b has mass m_b, centre of mass c_b and a world-frame inertia tensor I_b about c_b;
//! * its Jacobians are J_v,j = z_j × (c_b − o_j) and J_ω,j = z_j for the joints j that move it;
//! * M = Σ_b (m_b J_vᵀJ_v + J_ωᵀ I_b J_ω) + diag(rotor inertia);
//! * h = Σ_b [m_b J_vᵀ(a_b − g) + J_ωᵀ(I_b α_b + ω_b × I_b ω_b)], where a_b and α_b are the accelerations
//!   with q̈ = 0, found by one outward recursion (ω_i = ω_{i−1} + z_i q̇_i, α_i = α_{i−1} + ω_{i−1} × z_i q̇_i,
//!   a_{o,i+1} = a_{o,i} + α_i × d + ω_i × (ω_i × d)). This is the recursive Newton-Euler bias force,
//!   so no finite differences of M are needed.
//!
//! Bodies (PHYSICS.md §1, Table 3 read as "mass carried by axis i", links 1 and 2 have zero length):
//! link 3 (upper arm, d₃ = 0.29 m) and link 4 (forearm, a₄ = 0.27 m) are uniform thin rods with the centre of
//! mass at mid-link (I = mL²/12 across the rod, 0 along it); the loads are point masses at the same mid-link
//! points (a strapped human arm segment). The masses of links 1 and 2 sit on the shoulder axes: they carry no
//! gravity torque and their inertia is part of the per-axis rotor inertia (pulley, bracket) \[E].

#[cfg(test)]
use nalgebra::{Matrix3, Vector3};
use nalgebra::{Matrix4, Vector4};
use pam_kinematics::{A4_M, D3_M, JOINTS, joint_frames};

/// Standard gravity, m/s²; the world frame has z up, so gravity is (0, 0, −G).
pub const GRAVITY_M_S2: f64 = 9.81;

/// The masses of the arm, kg, and the per-axis rotor inertia, kg·m².
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmMasses {
    /// Link masses m₁..m₄ (PHYSICS.md §1: 1.16, 0.293, 0.905, 1.33 kg).
    pub link_kg: [f64; JOINTS],
    /// Load on the upper arm (point mass at mid upper arm), kg.
    pub load_upper_arm_kg: f64,
    /// Load on the forearm (point mass at mid forearm), kg.
    pub load_forearm_kg: f64,
    /// Inertia about each joint axis that no link carries (pulley, bracket, links 1-2), kg·m².
    pub rotor_kg_m2: [f64; JOINTS],
}

/// One rigid body of the chain, with its full inertia tensor (the general form the tests check the
/// specialised sums against).
#[cfg(test)]
struct Body {
    /// Index of the joint whose link carries the body (joints 0..=link move it).
    link: usize,
    mass: f64,
    com: Vector3<f64>,
    inertia: Matrix3<f64>,
}

/// The arm's kinematic snapshot: axes, origins, bodies.
#[cfg(test)]
struct Snapshot {
    axes: [Vector3<f64>; JOINTS],
    origins: [Vector3<f64>; JOINTS + 1],
    bodies: [Body; 4],
}

#[cfg(test)]
fn rod_inertia(mass: f64, from: Vector3<f64>, to: Vector3<f64>) -> Matrix3<f64> {
    let d = to - from;
    let length = d.norm();
    if length == 0.0 {
        return Matrix3::zeros();
    }
    let e = d / length;
    (Matrix3::identity() - e * e.transpose()) * (mass * length * length / 12.0)
}

#[cfg(test)]
fn snapshot(q: &[f64; JOINTS], masses: &ArmMasses) -> Snapshot {
    let (joints, tip) = joint_frames(q);
    let axes = joints.map(|j| j.axis);
    let origins = [
        joints[0].origin,
        joints[1].origin,
        joints[2].origin,
        joints[3].origin,
        tip,
    ];
    let shoulder = origins[2];
    let elbow = origins[3];
    let upper_com = 0.5 * (shoulder + elbow);
    let fore_com = 0.5 * (elbow + tip);
    let bodies = [
        Body {
            link: 2,
            mass: masses.link_kg[2],
            com: upper_com,
            inertia: rod_inertia(masses.link_kg[2], shoulder, elbow),
        },
        Body {
            link: 3,
            mass: masses.link_kg[3],
            com: fore_com,
            inertia: rod_inertia(masses.link_kg[3], elbow, tip),
        },
        Body {
            link: 2,
            mass: masses.load_upper_arm_kg,
            com: upper_com,
            inertia: Matrix3::zeros(),
        },
        Body {
            link: 3,
            mass: masses.load_forearm_kg,
            com: fore_com,
            inertia: Matrix3::zeros(),
        },
    ];
    Snapshot {
        axes,
        origins,
        bodies,
    }
}

type V3 = [f64; 3];

#[inline(always)]
fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

#[inline(always)]
fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

#[inline(always)]
fn scale(a: V3, s: f64) -> V3 {
    [a[0] * s, a[1] * s, a[2] * s]
}

#[inline(always)]
fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline(always)]
fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The bias moment I α + ω × I ω of a thin rod along the unit vector e with I = c(1 − e eᵀ):
/// c[α − e(e·α) − (e·ω)(ω × e)] (ω × ω = 0).
#[inline(always)]
fn rod_bias_moment(c: f64, e: V3, omega: V3, alpha: V3) -> V3 {
    scale(
        sub(
            sub(alpha, scale(e, dot(e, alpha))),
            scale(cross(omega, e), dot(e, omega)),
        ),
        c,
    )
}

/// The joint-space dynamics at (q, q̇): the mass matrix M(q) and the bias h = C(q, q̇)q̇ + g(q), N·m.
///
/// The Kane sums of the module header, specialised to what moves and written in dot products: two bodies
/// (the upper arm with its load, the forearm with its load: a point load on a rod's centre only adds to the
/// rod's mass), rod inertias I = c(1 − e eᵀ), and the shoulder's three axes meeting in one point (links 1-2
/// have zero length, Table 2), which is also where the upper arm starts. With
/// (a × b)·(c × d) = (a·c)(b·d) − (a·d)(b·c):
/// * upper arm, centre (d₃/2)e: M_jk += (m d₃²/4 + c)(z_j·z_k − (e·z_j)(e·z_k)) for j, k ≤ 3;
/// * forearm, centre p = d₃e + (a₄/2)f, r₄ = (a₄/2)f from the elbow: m(z_j×r_j)·(z_k×r_k) + c(z_j·z_k −
///   (f·z_j)(f·z_k)), with r_j = p for the shoulder joints;
/// * h_j = Σ z_j·(r_j × m(a − g) + I α + ω × I ω), the bias accelerations a, α (q̈ = 0) from the outward
///   recursion, the shoulder point fixed.
///
/// This runs in every right-hand side; the tests check it against the general body sum with full inertia
/// tensors, the gradient of the potential energy and Lagrange's equations by finite differences.
pub fn mass_matrix_and_bias(
    q: &[f64; JOINTS],
    qdot: &[f64; JOINTS],
    masses: &ArmMasses,
) -> (Matrix4<f64>, Vector4<f64>) {
    let (joints, tip) = joint_frames(q);
    let z: [V3; JOINTS] = joints.map(|j| [j.axis.x, j.axis.y, j.axis.z]);
    let shoulder = [joints[2].origin.x, joints[2].origin.y, joints[2].origin.z];
    let elbow = [joints[3].origin.x, joints[3].origin.y, joints[3].origin.z];
    let tip = [tip.x, tip.y, tip.z];
    let upper = sub(elbow, shoulder);
    let fore = sub(tip, elbow);
    let e = scale(upper, 1.0 / D3_M);
    let f = scale(fore, 1.0 / A4_M);
    // Angular velocities and bias angular accelerations of links 3 and 4 (q̈ = 0).
    let w0 = scale(z[0], qdot[0]);
    let w1 = add(w0, scale(z[1], qdot[1]));
    let w2 = add(w1, scale(z[2], qdot[2]));
    let w3 = add(w2, scale(z[3], qdot[3]));
    let a1 = scale(cross(w0, z[1]), qdot[1]);
    let a2 = add(a1, scale(cross(w1, z[2]), qdot[2]));
    let a3 = add(a2, scale(cross(w2, z[3]), qdot[3]));
    // Bias accelerations: the shoulder point is fixed, the elbow turns with link 3.
    let elbow_acc = add(cross(a2, upper), cross(w2, cross(w2, upper)));
    let half_fore = scale(fore, 0.5);
    let fore_centre = add(upper, half_fore); // from the shoulder
    let fore_acc = add(
        elbow_acc,
        add(cross(a3, half_fore), cross(w3, cross(w3, half_fore))),
    );
    let upper_mass = masses.link_kg[2] + masses.load_upper_arm_kg;
    let fore_mass = masses.link_kg[3] + masses.load_forearm_kg;
    let upper_rod = masses.link_kg[2] * D3_M * D3_M / 12.0;
    let fore_rod = masses.link_kg[3] * A4_M * A4_M / 12.0;
    let gravity_up = [0.0, 0.0, GRAVITY_M_S2];

    let mut g = [[1.0; JOINTS]; JOINTS];
    for j in 0..JOINTS {
        for k in 0..j {
            g[j][k] = dot(z[j], z[k]);
            g[k][j] = g[j][k];
        }
    }
    let s: [f64; JOINTS] = std::array::from_fn(|j| dot(e, z[j]));
    let t: [f64; JOINTS] = std::array::from_fn(|j| dot(f, z[j]));
    let u: [f64; JOINTS] = std::array::from_fn(|j| dot(fore_centre, z[j]));
    let upper_coefficient = upper_mass * D3_M * D3_M / 4.0 + upper_rod;
    let centre_squared = dot(fore_centre, fore_centre);
    let centre_dot_r4 = dot(fore_centre, half_fore);
    let half = 0.5 * A4_M;

    let mut mass = [[0.0; JOINTS]; JOINTS];
    for j in 0..JOINTS {
        for k in 0..=j {
            let mut m = fore_rod * (g[j][k] - t[j] * t[k]);
            if j < 3 {
                // both shoulder joints: r_j = r_k = p
                m += upper_coefficient * (g[j][k] - s[j] * s[k])
                    + fore_mass * (g[j][k] * centre_squared - u[j] * u[k]);
            } else if k < 3 {
                // (z_k × p)·(z₄ × r₄) = (z_k·z₄)(p·r₄) − (z_k·r₄)(p·z₄), z_k·r₄ = (a₄/2) t_k
                m += fore_mass * (g[j][k] * centre_dot_r4 - half * t[k] * u[3]);
            } else {
                m += fore_mass * half * half * (1.0 - t[3] * t[3]);
            }
            mass[j][k] = m;
            mass[k][j] = m;
        }
        mass[j][j] += masses.rotor_kg_m2[j];
    }

    let upper_force = scale(add(scale(elbow_acc, 0.5), gravity_up), upper_mass);
    let fore_force = scale(add(fore_acc, gravity_up), fore_mass);
    let upper_moment = add(
        cross(scale(upper, 0.5), upper_force),
        rod_bias_moment(upper_rod, e, w2, a2),
    );
    let fore_rod_moment = rod_bias_moment(fore_rod, f, w3, a3);
    let shoulder_moment = add(
        upper_moment,
        add(cross(fore_centre, fore_force), fore_rod_moment),
    );
    let elbow_moment = add(cross(half_fore, fore_force), fore_rod_moment);
    let bias = [
        dot(z[0], shoulder_moment),
        dot(z[1], shoulder_moment),
        dot(z[2], shoulder_moment),
        dot(z[3], elbow_moment),
    ];
    (Matrix4::from_fn(|r, c| mass[r][c]), Vector4::from(bias))
}

/// The gravity torques g(q) (the torque each joint must supply to hold the pose), N·m.
pub fn gravity_torques(q: &[f64; JOINTS], masses: &ArmMasses) -> [f64; JOINTS] {
    let (_, bias) = mass_matrix_and_bias(q, &[0.0; JOINTS], masses);
    bias.into()
}

/// Kinetic energy ½ q̇ᵀ M(q) q̇, J.
pub fn kinetic_energy(q: &[f64; JOINTS], qdot: &[f64; JOINTS], masses: &ArmMasses) -> f64 {
    let (mass, _) = mass_matrix_and_bias(q, &[0.0; JOINTS], masses);
    let v = Vector4::from(*qdot);
    0.5 * v.dot(&(mass * v))
}

/// Gravitational potential energy Σ m g z_com (zero at the shoulder height), J.
pub fn potential_energy(q: &[f64; JOINTS], masses: &ArmMasses) -> f64 {
    let (joints, tip) = joint_frames(q);
    let (shoulder, elbow) = (joints[2].origin, joints[3].origin);
    let upper = masses.link_kg[2] + masses.load_upper_arm_kg;
    let fore = masses.link_kg[3] + masses.load_forearm_kg;
    GRAVITY_M_S2 * (upper * 0.5 * (shoulder.z + elbow.z) + fore * 0.5 * (elbow.z + tip.z))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn masses() -> ArmMasses {
        ArmMasses {
            link_kg: [1.16, 0.293, 0.905, 1.33],
            load_upper_arm_kg: 0.6,
            load_forearm_kg: 0.9,
            rotor_kg_m2: [0.01, 0.005, 0.002, 0.002],
        }
    }

    #[test]
    fn gravity_torque_equals_gradient_of_potential() {
        let q = [0.2, 0.6, 0.3, 1.4];
        let g = gravity_torques(&q, &masses());
        for i in 0..JOINTS {
            let h = 1e-6;
            let (mut qp, mut qm) = (q, q);
            qp[i] += h;
            qm[i] -= h;
            let fd =
                (potential_energy(&qp, &masses()) - potential_energy(&qm, &masses())) / (2.0 * h);
            assert!((fd - g[i]).abs() < 1e-7, "joint {i}: {fd} vs {}", g[i]);
        }
    }

    #[test]
    fn forearm_horizontal_by_hand() {
        // Arm hanging, elbow at 90°: the forearm points forward; its weight acts at a₄/2 = 0.135 m from the
        // elbow and from the shoulder axis of joint 2. Joints 1 and 3 carry no gravity torque.
        let m = ArmMasses {
            load_upper_arm_kg: 0.0,
            load_forearm_kg: 0.0,
            ..masses()
        };
        let g = gravity_torques(&[0.0, 0.0, 0.0, std::f64::consts::FRAC_PI_2], &m);
        let by_hand = 1.33 * 9.81 * 0.135;
        assert!((g[3] - by_hand).abs() < 1e-9, "{g:?}");
        assert!((g[1] - by_hand).abs() < 1e-9, "{g:?}");
        assert!(g[0].abs() < 1e-9 && g[2].abs() < 1e-9, "{g:?}");
    }

    #[test]
    fn bias_matches_lagrange_from_finite_differences() {
        // C(q, q̇)q̇ = Ṁq̇ − ½ ∂(q̇ᵀMq̇)/∂q, evaluated by central differences.
        let m = masses();
        let q = [0.3, 0.8, -0.1, 1.2];
        let v = [0.7, -0.4, 1.1, 0.9];
        let (_, bias) = mass_matrix_and_bias(&q, &v, &m);
        let g = gravity_torques(&q, &m);
        let h = 1e-6;
        let mat = |q: &[f64; 4]| mass_matrix_and_bias(q, &[0.0; 4], &m).0;
        let vv = Vector4::from(v);
        let shift = |s: f64| std::array::from_fn::<f64, 4, _>(|i| q[i] + s * v[i]);
        let mdot = (mat(&shift(h)) - mat(&shift(-h))) / (2.0 * h);
        let mut coriolis = mdot * vv;
        for k in 0..4 {
            let (mut qp, mut qm) = (q, q);
            qp[k] += h;
            qm[k] -= h;
            coriolis[k] -= 0.5 * (vv.dot(&(mat(&qp) * vv)) - vv.dot(&(mat(&qm) * vv))) / (2.0 * h);
        }
        for k in 0..4 {
            assert!(
                (bias[k] - g[k] - coriolis[k]).abs() < 1e-6,
                "{k}: {} vs {}",
                bias[k] - g[k],
                coriolis[k]
            );
        }
    }

    #[test]
    fn mass_matrix_equals_the_general_body_sum() {
        // M = Σ m J_vᵀJ_v + J_ωᵀ I J_ω + rotor, with the full 3×3 tensors of `snapshot` (loads as separate
        // point bodies): the specialised two-rod sum must agree.
        let m = masses();
        let q = [0.3, 0.8, -0.1, 1.2];
        let snap = snapshot(&q, &m);
        let mut general = Matrix4::from_diagonal(&Vector4::from(m.rotor_kg_m2));
        for body in &snap.bodies {
            for j in 0..=body.link {
                for k in 0..=body.link {
                    let jv = |i: usize| snap.axes[i].cross(&(body.com - snap.origins[i]));
                    general[(j, k)] += body.mass * jv(j).dot(&jv(k))
                        + snap.axes[j].dot(&(body.inertia * snap.axes[k]));
                }
            }
        }
        let (fast, _) = mass_matrix_and_bias(&q, &[0.0; 4], &m);
        assert!((fast - general).norm() < 1e-14, "{fast} vs {general}");
        let potential: f64 = snap
            .bodies
            .iter()
            .map(|b| b.mass * GRAVITY_M_S2 * b.com.z)
            .sum();
        assert!((potential_energy(&q, &m) - potential).abs() < 1e-14);
    }

    #[test]
    fn mass_matrix_is_symmetric_positive_definite() {
        let (mass, _) = mass_matrix_and_bias(&[0.1, 0.2, 0.3, 0.0], &[0.0; 4], &masses());
        assert!((mass - mass.transpose()).norm() < 1e-15);
        assert!(mass.cholesky().is_some());
    }
}

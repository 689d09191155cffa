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
use nalgebra::Matrix3;
use nalgebra::{Matrix4, Vector3, Vector4};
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

/// A thin rod (or a point mass, `rod_coefficient` = 0) of the chain: I = c(1 − e eᵀ) about its centre.
struct Rod {
    /// Index of the joint whose link carries the body (joints 0..=link move it).
    link: usize,
    mass: f64,
    com: Vector3<f64>,
    /// Unit vector along the rod.
    direction: Vector3<f64>,
    /// c = m L²/12 of the rod (its inertia across itself about the centre), kg·m².
    rod_coefficient: f64,
}

impl Rod {
    /// I w for the rod's world-frame inertia tensor.
    fn inertia_times(&self, w: &Vector3<f64>) -> Vector3<f64> {
        (w - self.direction * self.direction.dot(w)) * self.rod_coefficient
    }
}

/// The joint-space dynamics at (q, q̇): the mass matrix M(q) and the bias h = C(q, q̇)q̇ + g(q), N·m.
///
/// The same Kane sums as the module header, specialised to the two bodies that move (the upper arm with
/// its load, the forearm with its load; a point load on a rod's centre adds only to the rod's mass) and to
/// the rod inertia I = c(1 − e eᵀ), so that no 3×3 tensor is formed: this runs in every right-hand side.
pub fn mass_matrix_and_bias(
    q: &[f64; JOINTS],
    qdot: &[f64; JOINTS],
    masses: &ArmMasses,
) -> (Matrix4<f64>, Vector4<f64>) {
    let (joints, tip) = joint_frames(q);
    let axes = joints.map(|j| j.axis);
    let shoulder = joints[2].origin;
    let elbow = joints[3].origin;
    let upper = elbow - shoulder;
    let fore = tip - elbow;
    let bodies = [
        Rod {
            link: 2,
            mass: masses.link_kg[2] + masses.load_upper_arm_kg,
            com: shoulder + upper * 0.5,
            direction: upper / D3_M,
            rod_coefficient: masses.link_kg[2] * D3_M * D3_M / 12.0,
        },
        Rod {
            link: 3,
            mass: masses.link_kg[3] + masses.load_forearm_kg,
            com: elbow + fore * 0.5,
            direction: fore / A4_M,
            rod_coefficient: masses.link_kg[3] * A4_M * A4_M / 12.0,
        },
    ];
    // Outward recursion: angular velocity / bias angular acceleration of each link, bias acceleration of
    // each joint origin (a point on both the link before and the link after it).
    let mut omega = [Vector3::zeros(); JOINTS];
    let mut alpha = [Vector3::zeros(); JOINTS];
    let mut origin_acc = [Vector3::zeros(); JOINTS];
    let mut w_prev = Vector3::zeros();
    let mut a_prev = Vector3::zeros();
    for i in 0..JOINTS {
        omega[i] = w_prev + axes[i] * qdot[i];
        alpha[i] = a_prev + w_prev.cross(&axes[i]) * qdot[i];
        if i + 1 < JOINTS {
            let d = joints[i + 1].origin - joints[i].origin;
            origin_acc[i + 1] =
                origin_acc[i] + alpha[i].cross(&d) + omega[i].cross(&omega[i].cross(&d));
        }
        w_prev = omega[i];
        a_prev = alpha[i];
    }
    let gravity = Vector3::new(0.0, 0.0, -GRAVITY_M_S2);
    let mut mass = Matrix4::from_diagonal(&Vector4::from(masses.rotor_kg_m2));
    let mut bias = Vector4::zeros();
    for body in &bodies {
        if body.mass == 0.0 {
            continue;
        }
        let l = body.link;
        let jv: [Vector3<f64>; JOINTS] =
            std::array::from_fn(|j| axes[j].cross(&(body.com - joints[j].origin)));
        let r = body.com - joints[l].origin;
        let acc = origin_acc[l] + alpha[l].cross(&r) + omega[l].cross(&omega[l].cross(&r));
        let force = (acc - gravity) * body.mass;
        let moment = body.inertia_times(&alpha[l]) + omega[l].cross(&body.inertia_times(&omega[l]));
        let iz: [Vector3<f64>; JOINTS] = std::array::from_fn(|j| body.inertia_times(&axes[j]));
        for j in 0..=l {
            bias[j] += jv[j].dot(&force) + axes[j].dot(&moment);
            for k in 0..=j {
                let m = body.mass * jv[j].dot(&jv[k]) + axes[j].dot(&iz[k]);
                mass[(j, k)] += m;
                if k != j {
                    mass[(k, j)] += m;
                }
            }
        }
    }
    (mass, bias)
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

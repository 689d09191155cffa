//! The right-hand side of the plant, with every constant derived once from the parameters.
//!
//! This is the hot path of the simulation (tens of evaluations per 10 ms step), so it reads the
//! parameters in exactly one place ([`Model::new`]), forms no 3×3 tensor and allocates nothing. The
//! equations are those of `muscle`, `pneumatics`, `hysteresis` and `dynamics` (the README's table);
//! where a function there would recompute a constant (the muscle's κ_max is a square root, the ISO 6358
//! coefficient ρ₀√(T₀/T) another), the constant is cached here and the tests pin both forms together.

use crate::disturbances::Offsets;
use crate::dynamics::{ArmMasses, mass_matrix_and_bias};
use crate::hysteresis::{bouc_wen_rate, hysteresis_factor};
use crate::muscle::{MAX_STRETCH, MuscleConstants};
use crate::plant::{END_STOP_DAMPING_RAMP_RAD, end_stop_torque};
use crate::pneumatics::{
    GasConstants, chamber_in_out, iso6358_flow_function, valve_path_conductances,
};
use crate::{AXES, PlantParameters};
use nalgebra::Matrix4;

/// Length of the integrated state vector: angles, velocities, pressures a and b, hysteresis a and b (the
/// spool positions are not integrated: their first-order lag is solved exactly, see `integrator`).
pub(super) const N: usize = 6 * AXES;
/// The integrated state, laid out as the constants below.
pub(super) type Vector = [f64; N];
pub(super) const ANGLE: usize = 0;
pub(super) const VELOCITY: usize = AXES;
pub(super) const PRESSURE_A: usize = 2 * AXES;
pub(super) const PRESSURE_B: usize = 3 * AXES;
pub(super) const HYSTERESIS_A: usize = 4 * AXES;
pub(super) const HYSTERESIS_B: usize = 5 * AXES;

/// The constants of one axis.
#[derive(Clone, Copy, Debug)]
struct Axis {
    pulley_m: f64,
    /// r/Lₙ: contraction per radian.
    contraction_per_rad: f64,
    mid_angle_rad: f64,
    mid_contraction: f64,
    /// V₀ = π r₀² Lₙ.
    rest_volume_m3: f64,
    viscous: f64,
    coulomb: f64,
    angle_min_rad: f64,
    angle_max_rad: f64,
    breakaway_m: f64,
}

/// One muscle at one state.
#[derive(Clone, Copy, Debug)]
pub(super) struct Muscle {
    pub contraction: f64,
    /// Cable tension, N.
    pub tension_n: f64,
    /// Chamber volume, m³.
    pub volume_m3: f64,
    /// dV/dκ, m³.
    pub volume_per_contraction_m3: f64,
}

/// The muscle side of one axis at one state.
#[derive(Clone, Copy, Debug)]
pub(super) struct AxisForces {
    pub a: Muscle,
    /// Muscle b (axis 1: none, all zero; the return spring is in `torque`).
    pub b: Muscle,
    /// r(F_a − F_b) (axis 1: r(F_a − F_spring)), N·m.
    pub torque: f64,
}

/// The undisturbed values the varying disturbances are added to.
#[derive(Clone, Copy, Debug)]
pub(super) struct DriftBase {
    pub temperature_k: f64,
    pub contraction: [f64; AXES],
}

/// Everything the equations need, derived once from the parameters.
#[derive(Clone, Copy, Debug)]
pub(super) struct Model {
    axes: [Axis; AXES],
    pub muscle: MuscleConstants,
    max_contraction: f64,
    pub dead_volume_m3: f64,
    pub gas: GasConstants,
    /// ρ₀ √(T₀/T) of ISO 6358.
    flow_coefficient: f64,
    /// ψ(b_lam), the start of the laminar branch.
    psi_laminar: f64,
    pub supply_pa: f64,
    pub atmosphere_pa: f64,
    /// C_max and C_leak of each axis's valve: the valve's times its `valve_flow_scale`.
    sonic_conductance: [f64; AXES],
    leakage_conductance: [f64; AXES],
    pub valve_time_constant_s: f64,
    friction_smoothing_inverse: f64,
    /// R T.
    gas_rt: f64,
    /// a/(3k) of the volume law.
    volume_coefficient: f64,
    end_stop_stiffness: f64,
    end_stop_damping: f64,
    spring_preload_n: f64,
    spring_stiffness_n_m: f64,
    spring_angle_min_rad: f64,
    pub masses: ArmMasses,
    pub hysteresis: bool,
    hysteresis_half_width: f64,
}

impl Model {
    pub fn new(p: &PlantParameters) -> Self {
        let muscle = p.muscle_constants();
        let mid_angle = p.mid_range_angle_rad();
        let gas = p.gas_constants();
        Self {
            axes: std::array::from_fn(|i| Axis {
                pulley_m: p.pulley_radius_m[i],
                contraction_per_rad: p.pulley_radius_m[i] / p.muscle_length_m[i],
                mid_angle_rad: mid_angle[i],
                mid_contraction: p.mid_range_contraction[i],
                rest_volume_m3: muscle.area_m2 * p.muscle_length_m[i],
                viscous: p.viscous_friction_n_m_s[i],
                coulomb: p.coulomb_friction_n_m[i],
                angle_min_rad: p.angle_min_rad[i],
                angle_max_rad: p.angle_max_rad[i],
                breakaway_m: p.hysteresis_breakaway_strain * p.muscle_length_m[i],
            }),
            max_contraction: muscle.max_contraction(),
            muscle,
            dead_volume_m3: p.muscle_dead_volume_m3,
            flow_coefficient: gas.reference_density
                * (gas.reference_temperature_k / gas.temperature_k).sqrt(),
            psi_laminar: iso6358_flow_function(
                gas.laminar_ratio,
                gas.critical_ratio,
                gas.laminar_ratio,
            ),
            gas,
            supply_pa: p.supply_pressure_absolute_pa(),
            atmosphere_pa: p.atmospheric_pressure_pa,
            sonic_conductance: std::array::from_fn(|i| {
                p.valve_sonic_conductance * p.valve_flow_scale[i]
            }),
            leakage_conductance: std::array::from_fn(|i| {
                p.valve_leakage_conductance * p.valve_flow_scale[i]
            }),
            valve_time_constant_s: p.valve_time_constant_s,
            friction_smoothing_inverse: 1.0 / p.friction_smoothing_rad_s,
            gas_rt: p.gas_constant_j_kg_k * p.gas_temperature_k,
            volume_coefficient: muscle.a / (3.0 * muscle.k),
            end_stop_stiffness: p.end_stop_stiffness_n_m_rad,
            end_stop_damping: p.end_stop_damping_n_m_s,
            spring_preload_n: p.spring_preload_n,
            spring_stiffness_n_m: p.spring_stiffness_n_m,
            spring_angle_min_rad: p.angle_min_rad[0],
            masses: ArmMasses {
                link_kg: p.link_mass_kg,
                load_upper_arm_kg: p.load_upper_arm_kg,
                load_forearm_kg: p.load_forearm_kg,
                rotor_kg_m2: p.rotor_inertia_kg_m2,
            },
            hysteresis: p.hysteresis,
            hysteresis_half_width: p.hysteresis_half_width,
        }
    }

    /// This model with the varying disturbances of one instant (`disturbances::Varying`): the drift of
    /// the gas temperature (R T and ρ₀√(T₀/T) of Eq. 31 and ISO 6358) and of the
    /// rest contractions (Eq. 27's pretension), kept inside the table's ranges as
    /// `Disturbances::drifted_parameters` keeps them, from the undrifted values `base`.
    pub fn with_offsets(&self, offsets: &Offsets, base: &DriftBase) -> Model {
        let mut m = *self;
        if let Some((temperature, contraction)) = offsets.drift {
            let t = (base.temperature_k + temperature).clamp(250.0, 350.0);
            m.gas.temperature_k = t;
            m.gas_rt = m.gas.gas_constant * t;
            m.flow_coefficient =
                m.gas.reference_density * (m.gas.reference_temperature_k / t).sqrt();
            for (axis, (rest, offset)) in m
                .axes
                .iter_mut()
                .zip(base.contraction.iter().zip(contraction))
            {
                axis.mid_contraction = (rest + offset).clamp(0.0, 0.25);
            }
        }
        m
    }

    /// What [`with_offsets`](Self::with_offsets) offsets: this model's gas temperature and rest
    /// contractions.
    pub fn drift_base(&self) -> DriftBase {
        DriftBase {
            temperature_k: self.gas.temperature_k,
            contraction: self.axes.map(|a| a.mid_contraction),
        }
    }

    /// Contractions (κ_a, κ_b) of axis `i` at angle `q` (Eq. 27 with the pretension, `muscle::contraction_a/_b`).
    pub fn contractions(&self, i: usize, q: f64) -> (f64, f64) {
        let axis = &self.axes[i];
        let shift = axis.contraction_per_rad * (q - axis.mid_angle_rad);
        (axis.mid_contraction + shift, axis.mid_contraction - shift)
    }

    /// Tension, volume and dV/dκ of a muscle of axis `i` at contraction `kappa`, gauge pressure and
    /// Bouc-Wen state `z`: `muscle::muscle_force`, `chamber_volume` and `chamber_volume_per_contraction`
    /// with κ_max cached (Eqs. 22, 25, 26).
    fn muscle(&self, i: usize, kappa: f64, gauge_pa: f64, z: f64) -> Muscle {
        let m = &self.muscle;
        let kappa_max = self.max_contraction;
        let clamped = kappa.clamp(-MAX_STRETCH, kappa_max);
        let s = 1.0 - m.k * clamped;
        let shape = if kappa >= kappa_max {
            0.0
        } else {
            (m.a * s * s - m.b).max(0.0)
        };
        let factor = if self.hysteresis {
            hysteresis_factor(z, self.hysteresis_half_width)
        } else {
            1.0
        };
        let pneumatic = (m.area_m2 * gauge_pa * shape).max(0.0) * factor;
        let tension_n = (pneumatic + m.passive_stiffness_n * (-kappa).max(0.0)).max(0.0);
        let rest = self.axes[i].rest_volume_m3;
        let volume_m3 = rest * (1.0 + self.volume_coefficient * (1.0 - s * s * s) - m.b * clamped)
            + self.dead_volume_m3;
        let volume_per_contraction_m3 = if (-MAX_STRETCH..=kappa_max).contains(&kappa) {
            rest * shape
        } else {
            0.0
        };
        Muscle {
            contraction: kappa,
            tension_n,
            volume_m3,
            volume_per_contraction_m3,
        }
    }

    /// Axis 1's return spring, N (`plant::return_spring_force`).
    fn spring_force(&self, q: f64) -> f64 {
        let travel = self.axes[0].pulley_m * (q - self.spring_angle_min_rad);
        (self.spring_preload_n + self.spring_stiffness_n_m * travel).max(0.0)
    }

    /// The muscle side of axis `i` (Eq. 18: τ = r(F_a − F_b)).
    pub fn axis_forces(&self, i: usize, q: f64, pressure: (f64, f64), z: (f64, f64)) -> AxisForces {
        let (kappa_a, kappa_b) = self.contractions(i, q);
        let a = self.muscle(i, kappa_a, pressure.0 - self.atmosphere_pa, z.0);
        let r = self.axes[i].pulley_m;
        if i == 0 {
            AxisForces {
                a,
                b: Muscle {
                    contraction: 0.0,
                    tension_n: 0.0,
                    volume_m3: 0.0,
                    volume_per_contraction_m3: 0.0,
                },
                torque: r * (a.tension_n - self.spring_force(q)),
            }
        } else {
            let b = self.muscle(i, kappa_b, pressure.1 - self.atmosphere_pa, z.1);
            AxisForces {
                a,
                b,
                torque: r * (a.tension_n - b.tension_n),
            }
        }
    }

    /// Whether any joint of `y` is beyond its end stop.
    pub fn in_contact(&self, y: &Vector) -> bool {
        (0..AXES).any(|i| {
            let q = y[ANGLE + i];
            q > self.axes[i].angle_max_rad || q < self.axes[i].angle_min_rad
        })
    }

    /// Which smooth piece of the end-stop law (`end_stop_torque`) each joint of `y` is on: 0 free, then
    /// per side (above: 1-3, below: 4-6) inside the damper's 0.1° ramp, deeper, or moving out so fast
    /// that the law's "never pulls" clamp holds it at zero. The end-stop torque has a kink only where a
    /// joint changes piece; on one piece the right-hand side is as smooth as in free motion.
    pub fn stop_pieces(&self, y: &Vector) -> [u8; AXES] {
        std::array::from_fn(|i| {
            let axis = &self.axes[i];
            let (q, v) = (y[ANGLE + i], y[VELOCITY + i]);
            let (depth, outward, side) = if q > axis.angle_max_rad {
                (q - axis.angle_max_rad, -v, 1)
            } else if q < axis.angle_min_rad {
                (axis.angle_min_rad - q, v, 4)
            } else {
                return 0;
            };
            let ramp = (depth / END_STOP_DAMPING_RAMP_RAD).min(1.0);
            if self.end_stop_stiffness * depth - self.end_stop_damping * ramp * outward < 0.0 {
                side + 2
            } else if ramp < 1.0 {
                side
            } else {
                side + 1
            }
        })
    }

    /// Whether state component `k` is constant and enters no rate (axis 1's muscle-b pressure and
    /// Bouc-Wen state: it has no muscle b; every Bouc-Wen state with the hysteresis off): the Jacobian's
    /// column and row k are zero.
    pub fn is_constant_component(&self, k: usize) -> bool {
        k == PRESSURE_B || k == HYSTERESIS_B || (!self.hysteresis && k >= HYSTERESIS_A)
    }

    /// Signed ISO 6358 mass flow from `p_from` to `p_to` through `conductance`, kg/s
    /// (`pneumatics::valve_mass_flow` with ρ₀√(T₀/T) cached; Eqs. 34-35 replaced).
    fn mass_flow(&self, conductance: f64, p_from: f64, p_to: f64) -> f64 {
        let (up, down, sign) = if p_from >= p_to {
            (p_from, p_to, 1.0)
        } else {
            (p_to, p_from, -1.0)
        };
        if up <= 0.0 || conductance <= 0.0 {
            return 0.0;
        }
        let ratio = (down / up).clamp(0.0, 1.0);
        let (critical, laminar) = (self.gas.critical_ratio, self.gas.laminar_ratio);
        let psi = if ratio <= critical {
            1.0
        } else if ratio <= laminar {
            let x = (ratio - critical) / (1.0 - critical);
            (1.0 - x * x).max(0.0).sqrt()
        } else {
            self.psi_laminar * ((1.0 - ratio) / (1.0 - laminar)).max(0.0)
        };
        sign * conductance * self.flow_coefficient * up * psi
    }

    /// Ṗ of a chamber at `pressure` fed through `fill` from the supply and vented through `vent` (Eq. 31
    /// in the Richer-Hurmuzlu form), with the muscle's volume and its rate.
    fn chamber_pressure_rate(
        &self,
        pressure: f64,
        fill: f64,
        vent: f64,
        muscle: &Muscle,
        contraction_rate: f64,
    ) -> f64 {
        let (m_in, m_out) = chamber_in_out(
            self.mass_flow(fill, self.supply_pa, pressure),
            self.mass_flow(vent, pressure, self.atmosphere_pa),
        );
        // `pneumatics::pressure_rate` over one division.
        let gas = &self.gas;
        (self.gas_rt * (gas.alpha_in * m_in - gas.alpha_out * m_out)
            - gas.alpha * pressure * muscle.volume_per_contraction_m3 * contraction_rate)
            / muscle.volume_m3
    }

    /// Viscous plus tanh-smoothed Coulomb friction, N·m (`plant::friction_torque`, with 1/ω_s cached and
    /// tanh x = e/(e + 2), e = expm1(2x), on |x| ≤ 20, where tanh rounds to ±1 beyond).
    fn friction(&self, axis: &Axis, velocity: f64) -> f64 {
        let x = (velocity * self.friction_smoothing_inverse).clamp(-20.0, 20.0);
        let e = (2.0 * x).exp_m1();
        -axis.viscous * velocity - axis.coulomb * (e / (e + 2.0))
    }

    /// ẏ = f(y) for spool positions `spool` (exact, a function of time given by the integrator) and the
    /// external joint torque `external_n_m` (disturbances, added to the joint torques).
    pub fn derivative(
        &self,
        y: &Vector,
        spool: &[f64; AXES],
        external_n_m: &[f64; AXES],
    ) -> Vector {
        let mut rate = [0.0; N];
        let mut torque = [0.0; AXES];
        for i in 0..AXES {
            let axis = &self.axes[i];
            let (q, v) = (y[ANGLE + i], y[VELOCITY + i]);
            let (pa, pb) = (y[PRESSURE_A + i], y[PRESSURE_B + i]);
            let forces =
                self.axis_forces(i, q, (pa, pb), (y[HYSTERESIS_A + i], y[HYSTERESIS_B + i]));
            torque[i] = forces.torque
                + self.friction(axis, v)
                + end_stop_torque(
                    q,
                    v,
                    axis.angle_min_rad,
                    axis.angle_max_rad,
                    self.end_stop_stiffness,
                    self.end_stop_damping,
                )
                + external_n_m[i];
            rate[ANGLE + i] = v;
            let (fill_a, fill_b) = valve_path_conductances(
                spool[i],
                self.sonic_conductance[i],
                self.leakage_conductance[i],
            );
            // Muscle a: κ̇_a = r q̇ / Lₙ; fed through fill_a, vented through fill_b. Muscle b the mirror.
            let contraction_rate = axis.contraction_per_rad * v;
            rate[PRESSURE_A + i] =
                self.chamber_pressure_rate(pa, fill_a, fill_b, &forces.a, contraction_rate);
            if i > 0 {
                rate[PRESSURE_B + i] =
                    self.chamber_pressure_rate(pb, fill_b, fill_a, &forces.b, -contraction_rate);
            }
            if self.hysteresis {
                let r = axis.pulley_m;
                rate[HYSTERESIS_A + i] =
                    bouc_wen_rate(y[HYSTERESIS_A + i], -r * v, axis.breakaway_m);
                if i > 0 {
                    rate[HYSTERESIS_B + i] =
                        bouc_wen_rate(y[HYSTERESIS_B + i], r * v, axis.breakaway_m);
                }
            }
        }
        let angle: [f64; AXES] = std::array::from_fn(|i| y[ANGLE + i]);
        let velocity: [f64; AXES] = std::array::from_fn(|i| y[VELOCITY + i]);
        let (mass, bias) = mass_matrix_and_bias(&angle, &velocity, &self.masses);
        let rhs: [f64; AXES] = std::array::from_fn(|i| torque[i] - bias[i]);
        let acceleration = solve_symmetric_positive(&mass, &rhs);
        rate[VELOCITY..VELOCITY + AXES].copy_from_slice(&acceleration);
        rate
    }
}

/// x with M x = b for a symmetric positive-definite 4×4 M, by Cholesky (M = L Lᵀ) unrolled for the fixed
/// size; NaN where M is not positive definite (the integrator then rejects the step). Index loops are the
/// clearest form of the triangular recurrences.
#[allow(clippy::needless_range_loop)]
fn solve_symmetric_positive(m: &Matrix4<f64>, b: &[f64; AXES]) -> [f64; AXES] {
    let mut l = [[0.0; AXES]; AXES];
    for j in 0..AXES {
        let mut diagonal = m[(j, j)];
        for k in 0..j {
            diagonal -= l[j][k] * l[j][k];
        }
        if diagonal.is_nan() || diagonal <= 0.0 {
            return [f64::NAN; AXES];
        }
        let pivot = diagonal.sqrt();
        l[j][j] = pivot;
        let inverse = 1.0 / pivot;
        for i in j + 1..AXES {
            let mut sum = m[(i, j)];
            for k in 0..j {
                sum -= l[i][k] * l[j][k];
            }
            l[i][j] = sum * inverse;
        }
    }
    let mut y = [0.0; AXES];
    for i in 0..AXES {
        let mut sum = b[i];
        for k in 0..i {
            sum -= l[i][k] * y[k];
        }
        y[i] = sum / l[i][i];
    }
    let mut x = [0.0; AXES];
    for i in (0..AXES).rev() {
        let mut sum = y[i];
        for k in i + 1..AXES {
            sum -= l[k][i] * x[k];
        }
        x[i] = sum / l[i][i];
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::muscle::{
        chamber_volume, chamber_volume_per_contraction, contraction_a, contraction_b, muscle_force,
    };
    use crate::plant::friction_torque;
    use crate::pneumatics::{pressure_rate, valve_mass_flow};

    #[test]
    fn cholesky_solve_matches_nalgebra() {
        let masses = Model::new(&PlantParameters::default()).masses;
        let (m, _) = mass_matrix_and_bias(&[0.3, 0.8, -0.1, 1.2], &[0.0; AXES], &masses);
        let b = [0.3, -1.2, 2.0, 0.7];
        let x = solve_symmetric_positive(&m, &b);
        let expected = m.cholesky().unwrap().solve(&nalgebra::Vector4::from(b));
        for i in 0..AXES {
            assert!((x[i] - expected[i]).abs() <= 1e-12 * expected[i].abs().max(1.0));
        }
        let singular = Matrix4::from_diagonal_element(0.0);
        assert!(solve_symmetric_positive(&singular, &b)[0].is_nan());
    }

    #[test]
    fn cached_constants_give_the_equation_functions() {
        let p = PlantParameters::default();
        let model = Model::new(&p);
        let m = p.muscle_constants();
        for i in 0..AXES {
            for q in [-0.5, 0.0, 0.4, 1.0, 1.9] {
                let (ka, kb) = model.contractions(i, q);
                let mid = p.mid_range_angle_rad()[i];
                let (r, l) = (p.pulley_radius_m[i], p.muscle_length_m[i]);
                assert!(
                    (ka - contraction_a(q, mid, p.mid_range_contraction[i], r, l)).abs() < 1e-15
                );
                assert!(
                    (kb - contraction_b(q, mid, p.mid_range_contraction[i], r, l)).abs() < 1e-15
                );
            }
            for kappa in [-0.08, -0.05, -0.01, 0.0, 0.1, 0.2, 0.25, 0.3] {
                for gauge in [-1.0e4, 0.0, 2.0e5, 5.0e5] {
                    let z = 0.3;
                    let muscle = model.muscle(i, kappa, gauge, z);
                    let l = p.muscle_length_m[i];
                    let tension = muscle_force(&m, gauge, kappa, 1.0);
                    assert!((muscle.tension_n - tension).abs() <= 1e-12 * tension.max(1.0));
                    let volume = chamber_volume(&m, l, p.muscle_dead_volume_m3, kappa);
                    assert!((muscle.volume_m3 - volume).abs() <= 1e-15);
                    let dv = chamber_volume_per_contraction(&m, l, kappa);
                    assert!((muscle.volume_per_contraction_m3 - dv).abs() <= 1e-15);
                }
            }
        }
        for i in 0..AXES {
            for v in [
                -3.0, -0.2, -1e-3, -1e-9, 0.0, 1e-9, 1e-3, 0.04, 0.2, 3.0, 1e3,
            ] {
                let exact = friction_torque(
                    p.viscous_friction_n_m_s[i],
                    p.coulomb_friction_n_m[i],
                    p.friction_smoothing_rad_s,
                    v,
                );
                let fast = model.friction(&model.axes[i], v);
                assert!(
                    (exact - fast).abs() <= 1e-15 * exact.abs().max(1e-3),
                    "{v}: {exact} vs {fast}"
                );
            }
        }
        // A sealed chamber (no flow) that is compressed: only the volume term of Eq. 31.
        let muscle = model.muscle(3, 0.1, 3.0e5, 0.0);
        let (pressure, rate) = (4.0e5, 0.3);
        let exact = pressure_rate(
            pressure,
            muscle.volume_m3,
            muscle.volume_per_contraction_m3 * rate,
            0.0,
            0.0,
            &model.gas,
        );
        let fast = model.chamber_pressure_rate(pressure, 0.0, 0.0, &muscle, rate);
        assert!(
            (fast - exact).abs() <= 1e-12 * exact.abs(),
            "{fast} vs {exact}"
        );
        for (c, from, to) in [
            (3.3e-9, 6.0e5, 1.0e5),
            (3.3e-9, 6.0e5, 4.0e5),
            (1e-10, 5.0e5, 4.999e5),
            (1e-10, 4.0e5, 5.0e5),
            (0.0, 5.0e5, 1.0e5),
        ] {
            let exact = valve_mass_flow(c, from, to, &model.gas);
            let fast = model.mass_flow(c, from, to);
            assert!(
                (exact - fast).abs() <= 1e-15 * exact.abs(),
                "{exact} vs {fast}"
            );
        }
    }
}

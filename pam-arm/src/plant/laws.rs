//! The joint-torque laws of the right-hand side (return spring, friction, end stops) in their reference
//! form, and the bound on the plant's stiffness that sets the reference RK4's substep.
use super::*;

/// Axis 1's return spring, N: preload at the lower limit plus k_s times the cable travel r(q − q_min)
/// (PHYSICS.md 2b: the spring rate is per unit cable stretch). Never negative.
pub fn return_spring_force(p: &PlantParameters, q_rad: f64) -> f64 {
    let travel = p.pulley_radius_m[0] * (q_rad - p.angle_min_rad[0]);
    (p.spring_preload_n + p.spring_stiffness_n_m * travel).max(0.0)
}

/// Joint friction, N·m: viscous plus tanh-smoothed Coulomb, −B q̇ − τ_c tanh(q̇/ω_s).
pub fn friction_torque(viscous: f64, coulomb: f64, smoothing_rad_s: f64, velocity: f64) -> f64 {
    -viscous * velocity - coulomb * (velocity / smoothing_rad_s).tanh()
}

/// The end-stop torque, N·m: a stiff spring beyond the Table-1 limit, with a damper that engages over the
/// first 0.1° of penetration (continuous at contact) and that never pulls the joint into the stop.
pub fn end_stop_torque(
    q: f64,
    velocity: f64,
    min: f64,
    max: f64,
    stiffness: f64,
    damping: f64,
) -> f64 {
    if q > max {
        let depth = q - max;
        -(stiffness * depth + damping * (depth / END_STOP_DAMPING_RAMP_RAD).min(1.0) * velocity)
            .max(0.0)
    } else if q < min {
        let depth = min - q;
        (stiffness * depth - damping * (depth / END_STOP_DAMPING_RAMP_RAD).min(1.0) * velocity)
            .max(0.0)
    } else {
        0.0
    }
}

/// An upper bound on |λ| of the plant's linearisation (frozen coefficients) anywhere in the joint range,
/// 1/s, and its parts. See README "Integrator".
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StiffnessBound {
    /// Spool: 1/τ_v.
    pub spool: f64,
    /// Pressure: |∂Ṗ/∂P| ≤ (R T α_in / V_min) ρ₀ √(T₀/T) ΣC (1 + ψ'_max).
    pub pressure: f64,
    /// Mechanics: c_max/J_min + √(k_max/J_min) (|λ| of any damped mode is at most 2ζω + ω).
    pub mechanics: f64,
}

impl StiffnessBound {
    /// The bound for the given parameters.
    pub fn of(p: &PlantParameters) -> Self {
        let m = Model::new(p);
        let muscle = &m.muscle;
        let (bcr, blam) = (p.valve_critical_ratio, p.valve_laminar_ratio);
        let psi_lam = iso6358_flow_function(blam, bcr, blam);
        let slope = (psi_lam / (1.0 - blam)).max((blam - bcr) / ((1.0 - bcr).powi(2) * psi_lam));
        let mut min_volume = f64::INFINITY;
        let mut stiffness = 0.0_f64;
        let gauge_max = p.supply_pressure_pa;
        let shape_max = muscle.shape_factor(-MAX_STRETCH);
        for i in 0..AXES {
            let (r, length) = (p.pulley_radius_m[i], p.muscle_length_m[i]);
            // Smallest contraction reached: the joint range plus 2° of end-stop penetration.
            let span = r * ((p.angle_max_rad[i] - p.angle_min_rad[i]) / 2.0 + 2.0_f64.to_radians())
                / length;
            let kappa_low = (p.mid_range_contraction[i] - span).max(-MAX_STRETCH);
            let volume = chamber_volume(muscle, length, p.muscle_dead_volume_m3, kappa_low);
            min_volume = min_volume.min(volume);
            let area_gauge = muscle.area_m2 * gauge_max;
            let dforce_dkappa =
                area_gauge * 2.0 * muscle.a * muscle.k * (1.0 + muscle.k * MAX_STRETCH);
            let gas_spring = muscle.area_m2
                * shape_max
                * p.polytropic_volume
                * m.supply_pa
                * rest_volume_m3(muscle, length)
                * shape_max
                / volume;
            let mut per_muscle =
                r * r / length * (dforce_dkappa + gas_spring + muscle.passive_stiffness_n);
            if p.hysteresis {
                per_muscle += r * r * p.hysteresis_half_width * area_gauge * shape_max
                    / (p.hysteresis_breakaway_strain * length);
            }
            let muscles = if i == 0 { 1.0 } else { 2.0 };
            let spring = if i == 0 {
                p.spring_stiffness_n_m * r * r
            } else {
                0.0
            };
            stiffness = stiffness.max(muscles * per_muscle + spring);
        }
        // The largest valve (its `valve_flow_scale`; all 1 in the datasheet set) bounds the step.
        let largest_valve = p.valve_flow_scale.iter().copied().fold(0.0, f64::max);
        let conductance =
            2.0 * (p.valve_sonic_conductance + p.valve_leakage_conductance) * largest_valve;
        let pressure =
            p.gas_constant_j_kg_k * p.gas_temperature_k * p.polytropic_in.max(p.polytropic_out)
                / min_volume
                * p.reference_density_kg_m3
                * (p.reference_temperature_k / p.gas_temperature_k).sqrt()
                * conductance
                * (1.0 + slope);
        let inertia_min = p
            .rotor_inertia_kg_m2
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min);
        let damping = p.end_stop_damping_n_m_s
            + p.viscous_friction_n_m_s.iter().copied().fold(0.0, f64::max)
            + p.coulomb_friction_n_m.iter().copied().fold(0.0, f64::max)
                / p.friction_smoothing_rad_s;
        let k_max = p.end_stop_stiffness_n_m_rad + stiffness;
        let mechanics = damping / inertia_min + (k_max / inertia_min).sqrt();
        Self {
            spool: 1.0 / p.valve_time_constant_s,
            pressure,
            mechanics,
        }
    }

    /// The largest |λ|.
    pub fn max(&self) -> f64 {
        self.spool.max(self.pressure).max(self.mechanics)
    }

    /// The RK4 substep that keeps every h·λ inside the stability region: R / |λ|_max.
    pub fn stable_step_s(&self) -> f64 {
        RK4_STABLE_RADIUS / self.max()
    }
}

//! Every physical parameter of the plant, with its value source, limits and FMI-style name.
//!
//! Sources: \[P] the paper's tables, \[F] a datasheet or cited source (PHYSICS.md), \[E] an estimate, \[C]
//! computed in the PHYSICS.md prototype study, \[S] a setting (switch, seed, solver). One typed table
//! ([`PlantParameters::table`], built once) holds every parameter's name, kind, unit, range, default,
//! variability, source, fittability, description and accessors; `get`, `set`, the range checks of
//! `validate`, the FMU adapters (`pam-arm-fmi`: plant and rig) and `pamsim calibrate` all read it, so
//! nothing about a parameter is written twice.

use std::sync::LazyLock;

use crate::muscle::{MAX_STRETCH, MuscleConstants};
use crate::pneumatics::GasConstants;
use crate::{AXES, ParameterError};
use pam_kinematics::JOINT_LIMITS_DEG;
use parameter_table::{
    Columns, ParameterSpec, ParameterTable, Source, TableBuilder, TableError, ValueError,
    Variability, flag,
};
use serde::{Deserialize, Serialize};

mod table;
use table::build_table;

/// The physical parameters of the arm (SI units; pressures absolute unless the name says gauge).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlantParameters {
    /// Supply pressure set by the VPPM regulator, **gauge** (above atmosphere), Pa. Default 5 bar \[E];
    /// the muscles allow 6 bar \[F].
    pub supply_pressure_pa: f64,
    /// Atmospheric (ambient, exhaust) pressure, absolute, Pa. Default 101 325 Pa.
    pub atmospheric_pressure_pa: f64,
    /// Specific gas constant of air R, J/(kg·K). 287 \[F].
    pub gas_constant_j_kg_k: f64,
    /// Gas temperature T, K. 293 K \[E].
    pub gas_temperature_k: f64,
    /// Polytropic exponent of inflow α_in. 1.4 \[F: Richer & Hurmuzlu 2000].
    pub polytropic_in: f64,
    /// Polytropic exponent of outflow α_out. 1.0 \[F: Richer & Hurmuzlu 2000].
    pub polytropic_out: f64,
    /// Polytropic exponent of the volume term α. 1.2 \[F: Richer & Hurmuzlu 2000].
    pub polytropic_volume: f64,
    /// ISO 6358 reference density ρ₀, kg/m³. 1.185 \[F: ISO 6358].
    pub reference_density_kg_m3: f64,
    /// ISO 6358 reference temperature T₀, K. 293.15 \[F: ISO 6358].
    pub reference_temperature_k: f64,
    /// Load carried on the upper arm (point mass at mid upper arm), kg. Default 0; the paper's loaded case
    /// is 0.6 kg \[P].
    pub load_upper_arm_kg: f64,
    /// Load carried on the forearm (point mass at mid forearm), kg. Default 0; loaded case 0.9 kg \[P].
    pub load_forearm_kg: f64,
    /// Initial joint angles, rad. Default: Table 9 initial state 11/33/17.5/79° \[P].
    pub initial_angles_rad: [f64; AXES],
    /// Switch of the Bouc-Wen muscle hysteresis (off by default; see `hysteresis`).
    pub hysteresis: bool,
    /// Switch of the Gaussian pressure-sensor noise (off by default).
    pub sensor_noise: bool,
    /// Seed of the sensor-noise generator.
    pub noise_seed: u64,
    /// Inner radius r₀ of the muscles (DMSP/MAS-40: D₀ = 40 mm), m. 0.020 \[P].
    pub muscle_inner_radius_m: f64,
    /// Rest braid angle α₀ of the Tondu-Lopez fit, rad. 25.29° \[C].
    pub muscle_braid_angle_rad: f64,
    /// Tondu-Lopez correction factor k. 1.446 \[C].
    pub muscle_correction_k: f64,
    /// Dead volume (tubing, fittings) of each muscle chamber, m³. 20 cm³ \[E: 10-30].
    pub muscle_dead_volume_m3: f64,
    /// Stiffness of the passive term when stretched, N per unit stretch strain. 2·10⁵ N \[E].
    pub muscle_passive_stiffness_n: f64,
    /// Hysteresis loop half-width w, fraction of the static force. 0.05 \[E: 3-8 %].
    pub hysteresis_half_width: f64,
    /// Hysteresis break-away displacement δ, fraction of the muscle length. 0.005 \[E: 0.5-1 %].
    pub hysteresis_breakaway_strain: f64,
    /// Pulley radius r per axis, m. Table 3: 62/42/56/34 mm \[P]. Axis 4: Table 3's stroke 62.83 mm over
    /// 100° implies 36 mm; the printed radius 34 mm (also in the torque row) is kept.
    pub pulley_radius_m: [f64; AXES],
    /// Nominal muscle length Lₙ per axis, m. Table 3: 1000/1000/300/500 mm \[P].
    pub muscle_length_m: [f64; AXES],
    /// Contraction of each muscle at the axis's mid-range angle (pretension). 4.705/6.0/6.9/7.9 % \[C]: axis 1
    /// gives 2 % at −5° and 7.4 % at 45°; axes 2-4 keep both muscles in [2 %, 14 %].
    pub mid_range_contraction: [f64; AXES],
    /// Link masses m₁..m₄, kg: successive differences of Table 3's "mass carried by axis i"
    /// (3.688/2.528/2.235/1.330 kg) \[P, read per PHYSICS.md §1].
    pub link_mass_kg: [f64; AXES],
    /// Inertia about each joint axis not carried by the link rods (pulley, bracket, links 1-2), kg·m² \[E].
    pub rotor_inertia_kg_m2: [f64; AXES],
    /// Viscous friction B per joint, N·m·s/rad. 0.2 \[E: 0.1-0.5].
    pub viscous_friction_n_m_s: [f64; AXES],
    /// Coulomb friction τ_c per joint, N·m. 0.1 \[E: 0.05-0.3].
    pub coulomb_friction_n_m: [f64; AXES],
    /// Velocity scale ω_s of the tanh-smoothed Coulomb friction, rad/s. 0.05 \[E].
    pub friction_smoothing_rad_s: f64,
    /// Lower joint limits, rad. Table 1: −5/−10/−10/0° \[P].
    pub angle_min_rad: [f64; AXES],
    /// Upper joint limits, rad. Table 1: 45/100/20/100° \[P].
    pub angle_max_rad: [f64; AXES],
    /// End-stop stiffness, N·m/rad. 10⁴ \[E]: the strongest muscle (≈115 N·m) penetrates < 1°.
    pub end_stop_stiffness_n_m_rad: f64,
    /// End-stop damping (engaged progressively over the first 0.1° of penetration), N·m·s/rad. 10 \[E].
    pub end_stop_damping_n_m_s: f64,
    /// Sonic conductance C_max of a fully open MPYE path, m³/(s·Pa). 3.3·10⁻⁹ \[C from Q_N = 100 l/min, F].
    pub valve_sonic_conductance: f64,
    /// Leakage conductance C_leak of every path, m³/(s·Pa). 10⁻¹⁰ (3 % of C_max) \[F: MPYE controller code].
    pub valve_leakage_conductance: f64,
    /// ISO 6358 critical pressure ratio b_cr. 0.528 \[P, Eq. 35's C_r].
    pub valve_critical_ratio: f64,
    /// Start of the laminar branch b_lam. 0.999 \[F: MPYE controller code; PHYSICS.md 0.995-0.999].
    pub valve_laminar_ratio: f64,
    /// Spool time constant τ_v, s. 2 ms \[E: 100-125 Hz critical frequency].
    pub valve_time_constant_s: f64,
    /// Valve centre (closed) voltage u_w, V. 5 V \[P].
    pub valve_centre_voltage: f64,
    /// Axis-1 return-spring rate per unit cable travel k_s, N/m. 1500 \[E: 1-2 kN/m].
    pub spring_stiffness_n_m: f64,
    /// Axis-1 return-spring preload at the lower joint limit, N. 75 \[E: 50-100].
    pub spring_preload_n: f64,
    /// Encoder resolution, counts per revolution. 10 000 (2500 PPR × 4) \[E].
    pub encoder_counts_per_rev: f64,
    /// Standard deviation of the pressure-sensor noise, Pa. 3000 Pa = 0.3 % of the 10 bar span (SPAU-P10R
    /// repeatability) \[F/E].
    pub pressure_noise_std_pa: f64,
    /// Standard deviation of the noise on the angle the encoder sees, rad, before quantization: the jitter
    /// of the cable, pulley and encoder coupling between the joint and its encoder. 0.02° [E]; applied
    /// only with `sensor_noise`.
    pub angle_noise_std_rad: f64,
    /// Largest integrator substep, s (the step is also bounded by the stability limit). 0.5 ms \[E].
    pub max_substep_s: f64,
    // The non-repeatable disturbances (module `disturbances`, its table of equations); every level 0:
    // off in the datasheet set.
    /// Half-width b of the valve spool's dead band around u_w, V. 0 (off) \[E].
    pub valve_dead_band_v: f64,
    /// Width w of the valve's hysteresis (play) loop, V. 0 (off) \[E].
    pub valve_hysteresis_v: f64,
    /// Amplitude A of the supply-pressure ripple, Pa. 0 (off) \[E].
    pub supply_ripple_amplitude_pa: f64,
    /// Frequency f of the supply-pressure ripple, Hz. 4 Hz \[E].
    pub supply_ripple_frequency_hz: f64,
    /// Line resistance R of the supply: droop per unit supply mass flow, Pa/(kg/s). 0 (off) \[E].
    pub supply_droop_resistance_pa_s_kg: f64,
    /// Stationary standard deviation of the drift of the gas temperature, K. 0 (off) \[E].
    pub drift_temperature_std_k: f64,
    /// Stationary standard deviation of the drift (creep) of each axis's rest contraction. 0 (off) \[E].
    pub drift_contraction_std: f64,
    /// Correlation time τ of the drifts, s. 300 s \[E].
    pub drift_time_constant_s: f64,
    /// Stationary standard deviation of the wearer's interaction torque per axis, N·m. 0 (off) \[E].
    pub wearer_torque_std_n_m: f64,
    /// Bandwidth f_c of the wearer's interaction torque, Hz. 0.5 Hz \[E].
    pub wearer_bandwidth_hz: f64,
    /// Standard deviation of the start-of-trial error of the initial angles, rad. 0 (off) \[E].
    pub reset_angle_error_std_rad: f64,
    /// Seed of the disturbance generators (independent of `noise_seed`).
    pub disturbance_seed: u64,
    /// Flow scale s_v,i of axis i's valve and tubing: both conductances of its paths are
    /// s_v,i·C_max and s_v,i·C_leak (the spread between valves of one type, their tubing and fittings).
    /// 1 (every valve the datasheet's) \[E].
    #[serde(default = "unit_scales")]
    pub valve_flow_scale: [f64; AXES],
    /// Scale s_τ,i of the wearer's interaction torque on joint i: its stationary standard deviation is
    /// s_τ,i·σ_τ (how strongly the wearer's shoulder, upper arm and elbow interact). 1 \[E].
    #[serde(default = "unit_scales")]
    pub wearer_torque_scale: [f64; AXES],
    /// Scale s_b,i of axis i's valve dead band: its half-width is s_b,i·b (spool overlap differs from valve
    /// to valve and with wear). 1 \[E].
    #[serde(default = "unit_scales")]
    pub valve_dead_band_scale: [f64; AXES],
}

/// 1 on every axis (the neutral per-axis scales; the serde default of files written before them).
fn unit_scales() -> [f64; AXES] {
    [1.0; AXES]
}

impl Default for PlantParameters {
    fn default() -> Self {
        let limits = JOINT_LIMITS_DEG;
        Self {
            supply_pressure_pa: 5.0e5,
            atmospheric_pressure_pa: 101_325.0,
            gas_constant_j_kg_k: 287.0,
            gas_temperature_k: 293.0,
            polytropic_in: 1.4,
            polytropic_out: 1.0,
            polytropic_volume: 1.2,
            reference_density_kg_m3: 1.185,
            reference_temperature_k: 293.15,
            load_upper_arm_kg: 0.0,
            load_forearm_kg: 0.0,
            initial_angles_rad: [11.0, 33.0, 17.5, 79.0].map(f64::to_radians),
            hysteresis: false,
            sensor_noise: false,
            noise_seed: 0x5EED_2022,
            muscle_inner_radius_m: 0.020,
            muscle_braid_angle_rad: 25.29_f64.to_radians(),
            muscle_correction_k: 1.446,
            muscle_dead_volume_m3: 20.0e-6,
            muscle_passive_stiffness_n: 2.0e5,
            hysteresis_half_width: 0.05,
            hysteresis_breakaway_strain: 0.005,
            pulley_radius_m: [0.062, 0.042, 0.056, 0.034],
            muscle_length_m: [1.0, 1.0, 0.3, 0.5],
            mid_range_contraction: [0.047_05, 0.060, 0.069, 0.079],
            link_mass_kg: [1.16, 0.293, 0.905, 1.33],
            rotor_inertia_kg_m2: [0.02, 0.01, 0.004, 0.004],
            viscous_friction_n_m_s: [0.2; AXES],
            coulomb_friction_n_m: [0.1; AXES],
            friction_smoothing_rad_s: 0.05,
            angle_min_rad: limits.map(|l| l.0.to_radians()),
            angle_max_rad: limits.map(|l| l.1.to_radians()),
            end_stop_stiffness_n_m_rad: 1.0e4,
            end_stop_damping_n_m_s: 10.0,
            valve_sonic_conductance: 3.3e-9,
            valve_leakage_conductance: 1.0e-10,
            valve_critical_ratio: 0.528,
            valve_laminar_ratio: 0.999,
            valve_time_constant_s: 2.0e-3,
            valve_centre_voltage: 5.0,
            spring_stiffness_n_m: 1500.0,
            spring_preload_n: 75.0,
            encoder_counts_per_rev: 10_000.0,
            pressure_noise_std_pa: 3000.0,
            angle_noise_std_rad: 0.02f64.to_radians(),
            max_substep_s: 5.0e-4,
            valve_dead_band_v: 0.0,
            valve_hysteresis_v: 0.0,
            supply_ripple_amplitude_pa: 0.0,
            supply_ripple_frequency_hz: 4.0,
            supply_droop_resistance_pa_s_kg: 0.0,
            drift_temperature_std_k: 0.0,
            drift_contraction_std: 0.0,
            drift_time_constant_s: 300.0,
            wearer_torque_std_n_m: 0.0,
            wearer_bandwidth_hz: 0.5,
            reset_angle_error_std_rad: 0.0,
            disturbance_seed: 2022,
            valve_flow_scale: unit_scales(),
            wearer_torque_scale: unit_scales(),
            valve_dead_band_scale: unit_scales(),
        }
    }
}

static TABLE: LazyLock<ParameterTable<PlantParameters>> = LazyLock::new(build_table);

fn parameter_error(e: ValueError) -> ParameterError {
    match e {
        ValueError::NotFinite { name, value } => ParameterError::NotFinite { name, value },
        ValueError::OutOfRange {
            name,
            value,
            min,
            max,
            ..
        } => ParameterError::OutOfRange {
            name,
            value,
            min,
            max,
        },
        ValueError::NotInteger { name, value } => ParameterError::NotInteger { name, value },
    }
}

impl PlantParameters {
    /// The typed parameter table (built once): every parameter, including the switches and the seed.
    pub fn table() -> &'static ParameterTable<PlantParameters> {
        &TABLE
    }

    /// The spec of the parameter named `name`.
    pub fn spec(name: &str) -> Option<&'static ParameterSpec> {
        TABLE.spec(name)
    }

    /// The value of the parameter named as in [`table`](Self::table) (switches as 0/1), or `None` for an
    /// unknown name.
    pub fn get(&self, name: &str) -> Option<f64> {
        TABLE.get(self, name)
    }

    /// Set the parameter named as in [`table`](Self::table), refusing unknown names, non-finite values,
    /// values outside [min, max] and fractions of Integers and switches; on error nothing changes.
    /// Cross-parameter checks are in [`validate`](Self::validate).
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), ParameterError> {
        TABLE.set(self, name, value).map_err(|e| match e {
            TableError::Value(e) => parameter_error(e),
            TableError::Unknown(name)
            | TableError::NotNumeric(name)
            | TableError::NotText(name) => ParameterError::Unknown { name },
        })
    }

    /// True if the named parameter may only be set before initialization (`None`: unknown name).
    pub fn is_structural(name: &str) -> Option<bool> {
        TABLE
            .spec(name)
            .map(|s| s.variability == Variability::Fixed)
    }

    /// Check every range of the [`table`](Self::table) and the relations between parameters.
    pub fn validate(&self) -> Result<(), ParameterError> {
        TABLE.check_all(self).map_err(parameter_error)?;
        if self.valve_laminar_ratio <= self.valve_critical_ratio {
            return Err(ParameterError::Inconsistent {
                name: "valve.laminar_ratio".into(),
                value: self.valve_laminar_ratio,
                limit: format!(
                    "must exceed valve.critical_ratio = {}",
                    self.valve_critical_ratio
                ),
            });
        }
        let muscle = self.muscle_constants();
        let max_contraction = muscle.max_contraction();
        if !(0.05..0.6).contains(&max_contraction) {
            return Err(ParameterError::Inconsistent {
                name: "muscle.braid_angle".into(),
                value: self.muscle_braid_angle_rad,
                limit: format!(
                    "gives maximum contraction {max_contraction:.3}, outside [0.05, 0.6)"
                ),
            });
        }
        for i in 0..AXES {
            let (lo, hi) = (self.angle_min_rad[i], self.angle_max_rad[i]);
            if lo >= hi {
                return Err(ParameterError::Inconsistent {
                    name: format!("axis[{}].angle_min", i + 1),
                    value: lo,
                    limit: format!("must be below axis[{}].angle_max = {hi}", i + 1),
                });
            }
            let q0 = self.initial_angles_rad[i];
            if q0 < lo || q0 > hi {
                return Err(ParameterError::OutOfRange {
                    name: format!("axis[{}].initial_angle", i + 1),
                    value: q0,
                    min: lo,
                    max: hi,
                });
            }
            // Both muscles must stay inside [−5 %, κ_max) over the joint range (axis 1: muscle a only).
            let span = self.pulley_radius_m[i] * (hi - lo) / 2.0 / self.muscle_length_m[i];
            let (kappa_lo, kappa_hi) = (
                self.mid_range_contraction[i] - span,
                self.mid_range_contraction[i] + span,
            );
            if kappa_lo < -MAX_STRETCH || kappa_hi >= max_contraction {
                return Err(ParameterError::Inconsistent {
                    name: format!("axis[{}].mid_range_contraction", i + 1),
                    value: self.mid_range_contraction[i],
                    limit: format!(
                        "the joint range takes the muscles to contractions {kappa_lo:.4}..{kappa_hi:.4}, outside [{}, {max_contraction:.4})",
                        -MAX_STRETCH
                    ),
                });
            }
        }
        Ok(())
    }

    /// The Tondu-Lopez constants of the muscles.
    /// The gas and valve-flow constants of the pneumatics (Eq. 31's gas, ISO 6358's references).
    pub fn gas_constants(&self) -> GasConstants {
        GasConstants {
            gas_constant: self.gas_constant_j_kg_k,
            temperature_k: self.gas_temperature_k,
            alpha_in: self.polytropic_in,
            alpha_out: self.polytropic_out,
            alpha: self.polytropic_volume,
            reference_density: self.reference_density_kg_m3,
            reference_temperature_k: self.reference_temperature_k,
            critical_ratio: self.valve_critical_ratio,
            laminar_ratio: self.valve_laminar_ratio,
        }
    }

    pub fn muscle_constants(&self) -> MuscleConstants {
        MuscleConstants::new(
            self.muscle_inner_radius_m,
            self.muscle_braid_angle_rad,
            self.muscle_correction_k,
            self.muscle_passive_stiffness_n,
        )
    }

    /// Absolute supply pressure P_s = P_atm + supply gauge, Pa.
    pub fn supply_pressure_absolute_pa(&self) -> f64 {
        self.atmospheric_pressure_pa + self.supply_pressure_pa
    }

    /// Mid-range angle of each axis, rad.
    pub fn mid_range_angle_rad(&self) -> [f64; AXES] {
        std::array::from_fn(|i| 0.5 * (self.angle_min_rad[i] + self.angle_max_rad[i]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_named_uniquely() {
        PlantParameters::default().validate().unwrap();
        let table = PlantParameters::table();
        let mut names: Vec<_> = table.specs().map(|i| i.name.clone()).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), table.len());
        for name in [
            "axis[2].pulley_radius",
            "load.upper_arm",
            "supply_pressure",
            "noise_seed",
        ] {
            assert!(PlantParameters::spec(name).is_some(), "{name}");
        }
        for i in table.specs() {
            i.check(i.default).unwrap();
        }
        let leak = PlantParameters::spec("valve.leakage_conductance").unwrap();
        assert_eq!((leak.source, leak.fittable), (Source::Datasheet, true));
        assert!(
            !PlantParameters::spec("solver.max_substep")
                .unwrap()
                .fittable
        );
    }

    #[test]
    fn get_and_set_by_name() {
        let mut p = PlantParameters::default();
        assert_eq!(p.get("axis[4].pulley_radius"), Some(0.034));
        p.set("axis[4].pulley_radius", 0.036).unwrap();
        assert_eq!(p.pulley_radius_m[3], 0.036);
        p.set("load.forearm", 0.9).unwrap();
        assert_eq!(p.load_forearm_kg, 0.9);
        assert!(matches!(
            p.set("nonsense", 1.0),
            Err(ParameterError::Unknown { .. })
        ));
        let err = p.set("supply_pressure", 7.0e5).unwrap_err();
        let message = err.to_string();
        assert!(
            message.contains("supply_pressure")
                && message.contains("700000")
                && message.contains("600000"),
            "{message}"
        );
        assert!(p.set("load.forearm", f64::NAN).is_err());
        assert_eq!(p.load_forearm_kg, 0.9);
    }

    #[test]
    fn validate_names_the_offender() {
        let p = PlantParameters {
            initial_angles_rad: [0.0, 0.0, 0.5, 0.0],
            ..PlantParameters::default()
        };
        let message = p.validate().unwrap_err().to_string();
        assert!(message.contains("axis[3].initial_angle"), "{message}");
        let p = PlantParameters {
            mid_range_contraction: [0.047, 0.06, 0.069, 0.20],
            ..PlantParameters::default()
        };
        let message = p.validate().unwrap_err().to_string();
        assert!(
            message.contains("axis[4].mid_range_contraction"),
            "{message}"
        );
    }
}

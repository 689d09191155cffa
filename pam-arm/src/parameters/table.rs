//! The declarations of the plant's parameter table (`PlantParameters::table`), in the order of the FMU's
//! variables.
use super::*;

/// The parameter table, in the order of the FMU's variables. Tunable parameters may change during a
/// simulation; fittable ones are the candidates of `pamsim calibrate`.
pub(super) fn build_table() -> ParameterTable<PlantParameters> {
    let mut b = TableBuilder::new(PlantParameters::default(), AXES);
    b.scalar(
        "supply_pressure",
        Columns::real("Pa", 0.0, 6.0e5)
            .tunable()
            .source(Source::Estimate)
            .fittable(),
        "supply pressure, gauge (above atmosphere)",
        |p| p.supply_pressure_pa,
        |p, v| p.supply_pressure_pa = v,
    );
    b.scalar(
        "atmospheric_pressure",
        Columns::real("Pa", 5.0e4, 1.2e5).source(Source::Estimate),
        "atmospheric pressure, absolute",
        |p| p.atmospheric_pressure_pa,
        |p, v| p.atmospheric_pressure_pa = v,
    );
    b.scalar(
        "gas.gas_constant",
        Columns::real("J/(kg.K)", 200.0, 400.0).source(Source::Datasheet),
        "specific gas constant of air",
        |p| p.gas_constant_j_kg_k,
        |p, v| p.gas_constant_j_kg_k = v,
    );
    b.scalar(
        "gas.temperature",
        Columns::real("K", 250.0, 350.0).source(Source::Estimate),
        "gas temperature",
        |p| p.gas_temperature_k,
        |p, v| p.gas_temperature_k = v,
    );
    b.scalar(
        "gas.polytropic_in",
        Columns::real("1", 1.0, 1.4).source(Source::Datasheet),
        "polytropic exponent of inflow (Richer-Hurmuzlu)",
        |p| p.polytropic_in,
        |p, v| p.polytropic_in = v,
    );
    b.scalar(
        "gas.polytropic_out",
        Columns::real("1", 1.0, 1.4).source(Source::Datasheet),
        "polytropic exponent of outflow (Richer-Hurmuzlu)",
        |p| p.polytropic_out,
        |p, v| p.polytropic_out = v,
    );
    b.scalar(
        "gas.polytropic_volume",
        Columns::real("1", 1.0, 1.4).source(Source::Datasheet),
        "polytropic exponent of the volume-change term",
        |p| p.polytropic_volume,
        |p, v| p.polytropic_volume = v,
    );
    b.scalar(
        "gas.reference_density",
        Columns::real("kg/m3", 1.0, 1.4).source(Source::Datasheet),
        "ISO 6358 reference density",
        |p| p.reference_density_kg_m3,
        |p, v| p.reference_density_kg_m3 = v,
    );
    b.scalar(
        "gas.reference_temperature",
        Columns::real("K", 250.0, 350.0).source(Source::Datasheet),
        "ISO 6358 reference temperature",
        |p| p.reference_temperature_k,
        |p, v| p.reference_temperature_k = v,
    );
    b.scalar(
        "load.upper_arm",
        Columns::real("kg", 0.0, 5.0)
            .tunable()
            .source(Source::Paper),
        "load on the upper arm (point mass at mid upper arm)",
        |p| p.load_upper_arm_kg,
        |p, v| p.load_upper_arm_kg = v,
    );
    b.scalar(
        "load.forearm",
        Columns::real("kg", 0.0, 5.0)
            .tunable()
            .source(Source::Paper),
        "load on the forearm (point mass at mid forearm)",
        |p| p.load_forearm_kg,
        |p, v| p.load_forearm_kg = v,
    );
    b.scalar(
        "muscle.inner_radius",
        Columns::real("m", 0.004, 0.03).source(Source::Paper),
        "inner radius r0 of the muscles",
        |p| p.muscle_inner_radius_m,
        |p, v| p.muscle_inner_radius_m = v,
    );
    b.scalar(
        "muscle.braid_angle",
        Columns::real("rad", 0.2, 0.9)
            .source(Source::Calculated)
            .fittable(),
        "rest braid angle alpha0 (Tondu-Lopez fit)",
        |p| p.muscle_braid_angle_rad,
        |p, v| p.muscle_braid_angle_rad = v,
    );
    b.scalar(
        "muscle.correction_k",
        Columns::real("1", 1.0, 2.0)
            .source(Source::Calculated)
            .fittable(),
        "Tondu-Lopez correction factor k",
        |p| p.muscle_correction_k,
        |p, v| p.muscle_correction_k = v,
    );
    b.scalar(
        "muscle.dead_volume",
        Columns::real("m3", 1.0e-7, 1.0e-3)
            .source(Source::Estimate)
            .fittable(),
        "dead volume of each muscle chamber (tubing, fittings)",
        |p| p.muscle_dead_volume_m3,
        |p, v| p.muscle_dead_volume_m3 = v,
    );
    b.scalar(
        "muscle.passive_stiffness",
        Columns::real("N", 0.0, 1.0e6)
            .source(Source::Estimate)
            .fittable(),
        "passive stiffness when stretched, per unit strain",
        |p| p.muscle_passive_stiffness_n,
        |p, v| p.muscle_passive_stiffness_n = v,
    );
    b.scalar(
        "muscle.hysteresis_half_width",
        Columns::real("1", 0.0, 0.3)
            .source(Source::Estimate)
            .fittable(),
        "hysteresis loop half-width, fraction of the static force",
        |p| p.hysteresis_half_width,
        |p, v| p.hysteresis_half_width = v,
    );
    b.scalar(
        "muscle.hysteresis_breakaway",
        Columns::real("1", 1.0e-4, 0.05)
            .source(Source::Estimate)
            .fittable(),
        "hysteresis break-away displacement, fraction of the muscle length",
        |p| p.hysteresis_breakaway_strain,
        |p, v| p.hysteresis_breakaway_strain = v,
    );
    b.scalar(
        "friction.smoothing_velocity",
        Columns::real("rad/s", 1.0e-3, 1.0)
            .source(Source::Estimate)
            .fittable(),
        "velocity scale of the tanh-smoothed Coulomb friction",
        |p| p.friction_smoothing_rad_s,
        |p, v| p.friction_smoothing_rad_s = v,
    );
    b.scalar(
        "end_stop.stiffness",
        Columns::real("N.m/rad", 1.0e2, 1.0e5).source(Source::Estimate),
        "end-stop stiffness",
        |p| p.end_stop_stiffness_n_m_rad,
        |p, v| p.end_stop_stiffness_n_m_rad = v,
    );
    b.scalar(
        "end_stop.damping",
        Columns::real("N.m.s/rad", 0.0, 100.0).source(Source::Estimate),
        "end-stop damping",
        |p| p.end_stop_damping_n_m_s,
        |p, v| p.end_stop_damping_n_m_s = v,
    );
    b.scalar(
        "valve.sonic_conductance",
        Columns::real("m3/(s.Pa)", 1.0e-11, 1.0e-7)
            .source(Source::Calculated)
            .fittable(),
        "sonic conductance of a fully open valve path",
        |p| p.valve_sonic_conductance,
        |p, v| p.valve_sonic_conductance = v,
    );
    b.scalar(
        "valve.leakage_conductance",
        Columns::real("m3/(s.Pa)", 0.0, 1.0e-8)
            .source(Source::Datasheet)
            .fittable(),
        "leakage conductance of every valve path",
        |p| p.valve_leakage_conductance,
        |p, v| p.valve_leakage_conductance = v,
    );
    b.scalar(
        "valve.critical_ratio",
        Columns::real("1", 0.1, 0.6).source(Source::Paper),
        "ISO 6358 critical pressure ratio b_cr",
        |p| p.valve_critical_ratio,
        |p, v| p.valve_critical_ratio = v,
    );
    b.scalar(
        "valve.laminar_ratio",
        Columns::real("1", 0.9, 0.9999).source(Source::Datasheet),
        "start of the laminar flow branch b_lam",
        |p| p.valve_laminar_ratio,
        |p, v| p.valve_laminar_ratio = v,
    );
    b.scalar(
        "valve.time_constant",
        Columns::real("s", 1.0e-4, 0.05)
            .source(Source::Estimate)
            .fittable(),
        "spool time constant",
        |p| p.valve_time_constant_s,
        |p, v| p.valve_time_constant_s = v,
    );
    b.scalar(
        "valve.centre_voltage",
        Columns::real("V", 4.0, 6.0)
            .source(Source::Paper)
            .fittable(),
        "valve centre (closed) voltage u_w",
        |p| p.valve_centre_voltage,
        |p, v| p.valve_centre_voltage = v,
    );
    b.scalar(
        "spring.stiffness",
        Columns::real("N/m", 0.0, 1.0e5)
            .source(Source::Estimate)
            .fittable(),
        "axis-1 return-spring rate per unit cable travel",
        |p| p.spring_stiffness_n_m,
        |p, v| p.spring_stiffness_n_m = v,
    );
    b.scalar(
        "spring.preload",
        Columns::real("N", 0.0, 2000.0)
            .source(Source::Estimate)
            .fittable(),
        "axis-1 return-spring preload at the lower joint limit",
        |p| p.spring_preload_n,
        |p, v| p.spring_preload_n = v,
    );
    b.scalar(
        "sensor.encoder_counts",
        Columns::real("1", 100.0, 1.0e7).source(Source::Estimate),
        "encoder counts per revolution",
        |p| p.encoder_counts_per_rev,
        |p, v| p.encoder_counts_per_rev = v,
    );
    b.scalar(
        "sensor.pressure_noise_std",
        Columns::real("Pa", 0.0, 1.0e5)
            .tunable()
            .source(Source::Estimate),
        "standard deviation of the pressure-sensor noise",
        |p| p.pressure_noise_std_pa,
        |p, v| p.pressure_noise_std_pa = v,
    );
    b.scalar(
        "sensor.angle_noise_std",
        Columns::real("rad", 0.0, 0.01).tunable().source(Source::Estimate),
        "standard deviation of the noise on the angle the encoder sees (coupling jitter), before quantization",
        |p| p.angle_noise_std_rad,
        |p, v| p.angle_noise_std_rad = v,
    );
    b.scalar(
        "solver.max_substep",
        Columns::real("s", 1.0e-6, 2.0e-3).source(Source::Estimate),
        "substep of the reference fixed-step RK4 integrator (also bounded by its stability limit); the default adaptive integrator chooses its own steps",
        |p| p.max_substep_s,
        |p, v| p.max_substep_s = v,
    );
    b.per_axis(
        "axis[{axis}].initial_angle",
        Columns::real("rad", -std::f64::consts::PI, std::f64::consts::PI).source(Source::Paper),
        "initial joint angle, axis {axis}",
        |p, i| p.initial_angles_rad[i],
        |p, i, v| p.initial_angles_rad[i] = v,
    );
    b.per_axis(
        "axis[{axis}].pulley_radius",
        Columns::real("m", 0.005, 0.2).source(Source::Paper),
        "pulley radius, axis {axis}",
        |p, i| p.pulley_radius_m[i],
        |p, i, v| p.pulley_radius_m[i] = v,
    );
    b.per_axis(
        "axis[{axis}].muscle_length",
        Columns::real("m", 0.05, 3.0).source(Source::Paper),
        "nominal muscle length, axis {axis}",
        |p, i| p.muscle_length_m[i],
        |p, i, v| p.muscle_length_m[i] = v,
    );
    b.per_axis(
        "axis[{axis}].mid_range_contraction",
        Columns::real("1", 0.0, 0.25)
            .source(Source::Calculated)
            .fittable(),
        "muscle contraction at the mid-range angle (pretension), axis {axis}",
        |p, i| p.mid_range_contraction[i],
        |p, i, v| p.mid_range_contraction[i] = v,
    );
    b.per_axis(
        "axis[{axis}].link_mass",
        Columns::real("kg", 0.0, 20.0).source(Source::Paper),
        "link mass, axis {axis}",
        |p, i| p.link_mass_kg[i],
        |p, i, v| p.link_mass_kg[i] = v,
    );
    b.per_axis(
        "axis[{axis}].rotor_inertia",
        Columns::real("kg.m2", 1.0e-4, 1.0)
            .source(Source::Estimate)
            .fittable(),
        "inertia about the joint axis not carried by the links, axis {axis}",
        |p, i| p.rotor_inertia_kg_m2[i],
        |p, i, v| p.rotor_inertia_kg_m2[i] = v,
    );
    b.per_axis(
        "axis[{axis}].viscous_friction",
        Columns::real("N.m.s/rad", 0.0, 10.0)
            .tunable()
            .source(Source::Estimate)
            .fittable(),
        "viscous joint friction, axis {axis}",
        |p, i| p.viscous_friction_n_m_s[i],
        |p, i, v| p.viscous_friction_n_m_s[i] = v,
    );
    b.per_axis(
        "axis[{axis}].coulomb_friction",
        Columns::real("N.m", 0.0, 10.0)
            .tunable()
            .source(Source::Estimate)
            .fittable(),
        "Coulomb joint friction (tanh-smoothed), axis {axis}",
        |p, i| p.coulomb_friction_n_m[i],
        |p, i, v| p.coulomb_friction_n_m[i] = v,
    );
    b.per_axis(
        "axis[{axis}].angle_min",
        Columns::real("rad", -std::f64::consts::PI, std::f64::consts::PI).source(Source::Paper),
        "lower joint limit (end stop), axis {axis}",
        |p, i| p.angle_min_rad[i],
        |p, i, v| p.angle_min_rad[i] = v,
    );
    b.per_axis(
        "axis[{axis}].angle_max",
        Columns::real("rad", -std::f64::consts::PI, std::f64::consts::PI).source(Source::Paper),
        "upper joint limit (end stop), axis {axis}",
        |p, i| p.angle_max_rad[i],
        |p, i, v| p.angle_max_rad[i] = v,
    );
    b.scalar(
        "hysteresis",
        Columns::boolean().source(Source::Setting),
        "switch of the Bouc-Wen muscle hysteresis model",
        |p| flag(p.hysteresis),
        |p, v| p.hysteresis = v != 0.0,
    );
    b.scalar(
        "sensor_noise",
        Columns::boolean().source(Source::Setting),
        "switch of the sensor noise (pressure sensors, encoder coupling jitter)",
        |p| flag(p.sensor_noise),
        |p, v| p.sensor_noise = v != 0.0,
    );
    b.scalar(
        "noise_seed",
        Columns::integer(0.0, f64::from(i32::MAX)).source(Source::Setting),
        "seed of the sensor-noise generator",
        |p| p.noise_seed as f64,
        |p, v| p.noise_seed = v as u64,
    );
    // The disturbances (module `disturbances`): all off (level 0) in the datasheet set.
    let disturbance = |unit, max| Columns::real(unit, 0.0, max).tunable().fittable();
    b.scalar(
        "valve.dead_band",
        disturbance("V", 2.0),
        "half-width of the valve spool's dead band around the centre voltage: no spool motion while the command is closer than this to it",
        |p| p.valve_dead_band_v,
        |p, v| p.valve_dead_band_v = v,
    );
    b.scalar(
        "valve.hysteresis",
        disturbance("V", 2.0),
        "width of the valve's hysteresis (play) loop on the command",
        |p| p.valve_hysteresis_v,
        |p, v| p.valve_hysteresis_v = v,
    );
    b.scalar(
        "supply.ripple_amplitude",
        disturbance("Pa", 1.0e5),
        "amplitude of the supply-pressure ripple (seeded phase)",
        |p| p.supply_ripple_amplitude_pa,
        |p, v| p.supply_ripple_amplitude_pa = v,
    );
    b.scalar(
        "supply.ripple_frequency",
        Columns::real("Hz", 0.01, 1000.0).tunable(),
        "frequency of the supply-pressure ripple",
        |p| p.supply_ripple_frequency_hz,
        |p, v| p.supply_ripple_frequency_hz = v,
    );
    b.scalar(
        "supply.droop_resistance",
        disturbance("Pa.s/kg", 1.0e9),
        "supply droop per unit supply mass flow (line resistance), from the previous step's flow",
        |p| p.supply_droop_resistance_pa_s_kg,
        |p, v| p.supply_droop_resistance_pa_s_kg = v,
    );
    b.scalar(
        "drift.temperature_std",
        disturbance("K", 20.0),
        "stationary standard deviation of the slow drift of the gas temperature (warm-up between trials)",
        |p| p.drift_temperature_std_k,
        |p, v| p.drift_temperature_std_k = v,
    );
    b.scalar(
        "drift.contraction_std",
        disturbance("1", 0.01),
        "stationary standard deviation of the slow drift (creep) of each axis's rest contraction",
        |p| p.drift_contraction_std,
        |p, v| p.drift_contraction_std = v,
    );
    b.scalar(
        "drift.time_constant",
        Columns::real("s", 1.0, 1.0e5).tunable(),
        "correlation time of the muscle drifts (Ornstein-Uhlenbeck)",
        |p| p.drift_time_constant_s,
        |p, v| p.drift_time_constant_s = v,
    );
    b.scalar(
        "wearer.torque_std",
        disturbance("N.m", 20.0),
        "stationary standard deviation of the wearer's random interaction torque on each joint",
        |p| p.wearer_torque_std_n_m,
        |p, v| p.wearer_torque_std_n_m = v,
    );
    b.scalar(
        "wearer.bandwidth",
        Columns::real("Hz", 0.01, 10.0).tunable().fittable(),
        "bandwidth of the wearer's interaction torque (first-order filtered noise)",
        |p| p.wearer_bandwidth_hz,
        |p, v| p.wearer_bandwidth_hz = v,
    );
    b.scalar(
        "reset.angle_error_std",
        Columns::real("rad", 0.0, 0.05).fittable(),
        "standard deviation of the start-of-trial error of the initial angles (drawn at instantiate/reset)",
        |p| p.reset_angle_error_std_rad,
        |p, v| p.reset_angle_error_std_rad = v,
    );
    b.scalar(
        "disturbance.seed",
        Columns::integer(0.0, f64::from(i32::MAX)).source(Source::Setting),
        "seed of the disturbance generators (independent of noise_seed)",
        |p| p.disturbance_seed as f64,
        |p, v| p.disturbance_seed = v as u64,
    );
    // Per-axis spread of the real arm (neutral 1 in the datasheet set; appended so the value references
    // above stay as they were).
    b.per_axis(
        "axis[{axis}].valve_flow_scale",
        Columns::real("1", 0.01, 10.0)
            .source(Source::Estimate)
            .fittable(),
        "flow scale of axis {axis}'s valve and tubing: its path conductances are this times valve.sonic_conductance and valve.leakage_conductance",
        |p, i| p.valve_flow_scale[i],
        |p, i, v| p.valve_flow_scale[i] = v,
    );
    b.per_axis(
        "axis[{axis}].wearer_torque_scale",
        Columns::real("1", 0.0, 10.0)
            .tunable()
            .source(Source::Estimate)
            .fittable(),
        "scale of the wearer's interaction torque on joint {axis}: its standard deviation is this times wearer.torque_std",
        |p, i| p.wearer_torque_scale[i],
        |p, i, v| p.wearer_torque_scale[i] = v,
    );
    b.per_axis(
        "axis[{axis}].valve_dead_band_scale",
        Columns::real("1", 0.0, 10.0)
            .tunable()
            .source(Source::Estimate)
            .fittable(),
        "scale of axis {axis}'s valve dead band: its half-width is this times valve.dead_band",
        |p, i| p.valve_dead_band_scale[i],
        |p, i, v| p.valve_dead_band_scale[i] = v,
    );
    b.build()
}

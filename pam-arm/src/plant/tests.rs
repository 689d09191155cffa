use super::*;
use crate::muscle::contraction_a;

const HOLD_STEP_S: f64 = 0.01;

fn run(plant: &mut Plant, u: [f64; AXES], seconds: f64, mut each: impl FnMut(&Plant)) {
    let steps = (seconds / HOLD_STEP_S).round() as usize;
    for _ in 0..steps {
        plant.advance(u, HOLD_STEP_S).unwrap();
        each(plant);
    }
}

fn max_deg(a: &[f64; AXES], b: &[f64; AXES]) -> f64 {
    (0..AXES)
        .map(|i| (a[i] - b[i]).abs().to_degrees())
        .fold(0.0, f64::max)
}

#[test]
fn arm_at_rest_stays_at_rest() {
    for (params, seconds) in [
        (PlantParameters::default(), 2.0),
        (
            PlantParameters {
                load_upper_arm_kg: 0.6,
                load_forearm_kg: 0.9,
                hysteresis: true,
                ..PlantParameters::default()
            },
            1.0,
        ),
    ] {
        let mut plant = Plant::new(params).unwrap();
        let start = plant.outputs().joint_angle_rad;
        let u = plant.holding_valve_inputs();
        // Not trivially centred: axis 1 needs the exhaust side open to stay at its low pressure.
        assert!((u[0] - 5.0).abs() > 1.0, "{u:?}");
        let mut worst = 0.0_f64;
        run(&mut plant, u, seconds, |p| {
            worst = worst.max(max_deg(&p.outputs().joint_angle_rad, &start))
        });
        assert!(worst < 0.05, "drifted {worst}°");
    }
}

#[test]
fn centred_valves_do_not_hold_the_arm() {
    // The rest test is meaningful: with all valves at 5 V instead of the holding inputs, the arm moves.
    let mut plant = Plant::new(PlantParameters::default()).unwrap();
    let start = plant.outputs().joint_angle_rad;
    run(&mut plant, [5.0; AXES], 0.5, |_| {});
    assert!(max_deg(&plant.outputs().joint_angle_rad, &start) > 1.0);
}

#[test]
fn equilibrium_torque_by_hand() {
    // Arm hanging, elbow at 90°, 0.9 kg on the forearm: the forearm rod (1.33 kg) and the load both act at
    // a₄/2 = 0.135 m in front of the elbow and of the shoulder's flexion axis.
    let q = [0.0, 0.0, 0.0, 90.0_f64.to_radians()];
    let params = PlantParameters {
        initial_angles_rad: q,
        load_forearm_kg: 0.9,
        ..PlantParameters::default()
    };
    let plant = Plant::new(params.clone()).unwrap();
    let out = plant.outputs();
    let by_hand = (1.33 + 0.9) * 9.81 * 0.135; // 2.9533 N·m
    for axis in [1, 3] {
        let torque = params.pulley_radius_m[axis] * (out.force_a_n[axis] - out.force_b_n[axis]);
        assert!(
            (torque - by_hand).abs() < 1e-6,
            "axis {}: {torque} vs {by_hand}",
            axis + 1
        );
    }
    // Axis 3 (rotation about the vertical upper arm) carries no gravity torque: the muscles balance.
    let torque3 = params.pulley_radius_m[2] * (out.force_a_n[2] - out.force_b_n[2]);
    assert!(torque3.abs() < 1e-6, "{torque3}");
    // Axis 1 carries none either: the muscle balances the spring, 75 N + 1500 N/m × 0.062 m × 5° = 83.12 N.
    let spring = 75.0 + 1500.0 * 0.062 * 5.0_f64.to_radians();
    assert!(
        (out.force_a_n[0] - spring).abs() < 1e-6,
        "{} vs {spring}",
        out.force_a_n[0]
    );
    // The pressures that give these forces are the chamber pressures (force law inverted).
    let m = params.muscle_constants();
    let kappa_a = contraction_a(q[3], 50.0_f64.to_radians(), 0.079, 0.034, 0.5);
    let gauge = gauge_pressure_for_force(&m, out.force_a_n[3], kappa_a);
    assert!((gauge + params.atmospheric_pressure_pa - out.pressure_a_pa[3]).abs() < 1e-6);
}

#[test]
fn valve_step_moves_axis_4_the_right_way() {
    let plant = Plant::new(PlantParameters::default()).unwrap();
    let q0 = plant.outputs().joint_angle_rad[3];
    for (volts, sign) in [(7.0, 1.0), (3.0, -1.0)] {
        let mut p = plant.clone();
        let mut u = p.holding_valve_inputs();
        u[3] = volts;
        run(&mut p, u, 0.3, |_| {});
        let moved = (p.outputs().joint_angle_rad[3] - q0).to_degrees();
        assert!(sign * moved > 1.0, "{volts} V moved joint 4 by {moved}°");
    }
}

#[test]
fn end_stops_hold_within_a_degree() {
    // Axes 3 and 4 start 5° and 2° inside a limit and are driven into it with the valve fully open.
    let limits = pam_kinematics::JOINT_LIMITS_DEG;
    for (start_deg, volts, upper) in [
        ([11.0, 33.0, 18.0, 95.0], 10.0, true),
        ([11.0, 33.0, -8.0, 5.0], 0.0, false),
    ] {
        let params = PlantParameters {
            initial_angles_rad: start_deg.map(f64::to_radians),
            ..PlantParameters::default()
        };
        let mut p = Plant::new(params).unwrap();
        let mut u = p.holding_valve_inputs();
        u[2] = volts;
        u[3] = volts;
        let mut extreme = [if upper {
            f64::NEG_INFINITY
        } else {
            f64::INFINITY
        }; 2];
        run(&mut p, u, 1.0, |p| {
            for (k, axis) in [2, 3].into_iter().enumerate() {
                let q = p.outputs().joint_angle_rad[axis].to_degrees();
                extreme[k] = if upper {
                    extreme[k].max(q)
                } else {
                    extreme[k].min(q)
                };
            }
        });
        for (k, axis) in [2, 3].into_iter().enumerate() {
            let q_end = p.outputs().joint_angle_rad[axis].to_degrees();
            let (lo, hi) = limits[axis];
            if upper {
                assert!(
                    extreme[k] < hi + 1.0 && q_end > hi - 1.0,
                    "axis {}: max {}°, end {q_end}°",
                    axis + 1,
                    extreme[k]
                );
            } else {
                assert!(
                    extreme[k] > lo - 1.0 && q_end < lo + 1.0,
                    "axis {}: min {}°, end {q_end}°",
                    axis + 1,
                    extreme[k]
                );
            }
        }
    }
}

#[test]
fn pressures_stay_between_atmosphere_and_supply() {
    let params = PlantParameters::default();
    let (atmosphere, supply) = (
        params.atmospheric_pressure_pa,
        params.supply_pressure_absolute_pa(),
    );
    // Moving muscles compress or expand their gas, so a chamber can briefly pass the supply (or drop below
    // atmosphere) until the valve path vents it; allow 1 % of the supply gauge pressure for that.
    let tolerance = 0.01 * params.supply_pressure_pa;
    let plant = Plant::new(params).unwrap();
    let mut worst = (f64::INFINITY, f64::NEG_INFINITY);
    let mut check = |p: &Plant| {
        let o = p.outputs();
        for i in 0..AXES {
            for pressure in [o.pressure_a_pa[i], o.pressure_b_pa[i]] {
                worst = (worst.0.min(pressure), worst.1.max(pressure));
            }
        }
    };
    for volts in [0.0, 10.0] {
        let mut p = plant.clone();
        run(&mut p, [volts; AXES], 0.4, &mut check);
    }
    let mut p = plant.clone();
    let mut rng = SplitMix64::new(7);
    for _ in 0..50 {
        let u: [f64; AXES] = std::array::from_fn(|_| 12.0 * rng.next_open01() - 1.0);
        run(&mut p, u, 0.02, &mut check);
    }
    eprintln!("pressure range {worst:?} Pa vs [{atmosphere}, {supply}]");
    assert!(
        worst.0 > atmosphere - tolerance && worst.1 < supply + tolerance,
        "{worst:?} vs [{atmosphere}, {supply}]"
    );
}

#[test]
fn sealed_chambers_and_friction_do_not_create_energy() {
    let params = PlantParameters {
        valve_leakage_conductance: 0.0,
        ..PlantParameters::default()
    };
    let mut plant = Plant::new(params).unwrap();
    assert_eq!(plant.holding_valve_inputs(), [5.0; AXES]);
    // Displace from the equilibrium and push: the gas springs, gravity and inertia exchange energy.
    plant.state.angle[1] += 4.0_f64.to_radians();
    plant.state.angle[3] -= 6.0_f64.to_radians();
    plant.state.velocity = [0.3, -0.5, 0.8, 1.0];
    let total = |p: &Plant| p.mechanical_energy() + p.stored_energy();
    let initial = total(&plant);
    let mut highest = f64::NEG_INFINITY;
    let mut moved = 0.0_f64;
    let start = plant.state.angle;
    run(&mut plant, [5.0; AXES], 1.0, |p| {
        highest = highest.max(total(p));
        moved = moved.max(max_deg(&p.state.angle, &start));
    });
    eprintln!(
        "energy: initial {initial} J, highest excess {} J, dissipated {} J",
        highest - initial,
        initial - total(&plant)
    );
    assert!(
        highest <= initial + 1e-6,
        "energy grew by {} J",
        highest - initial
    );
    assert!(
        total(&plant) < initial - 0.01,
        "friction dissipated only {} J",
        initial - total(&plant)
    );
    assert!(moved > 1.0, "the arm hardly moved ({moved}°)");
}

mod accuracy;
use accuracy::valve_step;

#[test]
fn spool_lag_is_solved_exactly() {
    // The reference RK4 integrates τ ẋ = x_cmd − x; the adaptive integrator uses the closed form.
    let (params, mut u) = valve_step();
    u[0] = 9.0;
    let mut fast = Plant::new(params.clone()).unwrap();
    let mut reference = Plant::reference(&params, 4.0).unwrap();
    let start = fast.state.spool;
    fast.advance(u, 0.003).unwrap();
    reference.advance(u, 0.003).unwrap();
    let tau = params.valve_time_constant_s;
    for i in 0..AXES {
        let target = spool_set_point(u[i], params.valve_centre_voltage);
        let exact = start[i] + (target - start[i]) * -(-0.003 / tau).exp_m1();
        assert_eq!(fast.state.spool[i], exact);
        // RK4's own error on this linear lag: about (h/τ)⁵/120 per substep, 2·10⁻⁷ here.
        let gap = (reference.state.spool[i] - exact).abs();
        assert!(gap < 1e-6, "axis {}: {gap}", i + 1);
    }
}

#[test]
fn integrator_state_is_saved_and_restored() {
    // The step controller's memory is part of the plant state: a restored plant takes the same steps.
    let (params, u) = valve_step();
    let mut plant = Plant::new(params).unwrap();
    run(&mut plant, u, 0.05, |_| {});
    let control = plant.step_control();
    assert!(control.next_step_s > 0.0);
    let mut copy: Plant = serde_json::from_str(&serde_json::to_string(&plant).unwrap()).unwrap();
    assert_eq!(copy.step_control(), control);
    // The copy recomputes the first stage the original reuses (first same as last): same bits.
    assert!(plant.end_rate.is_some() && copy.end_rate.is_none());
    for _ in 0..10 {
        plant.advance(u, HOLD_STEP_S).unwrap();
        copy.advance(u, HOLD_STEP_S).unwrap();
        assert_eq!(
            plant.state.vector().map(f64::to_bits),
            copy.state.vector().map(f64::to_bits)
        );
    }
}

#[test]
fn external_torque_acts_on_the_joints() {
    let params = PlantParameters::default();
    let mut pushed = Plant::new(params.clone()).unwrap();
    let hold = pushed.holding_valve_inputs();
    assert_eq!(pushed.external_torque(), [0.0; AXES]);
    pushed.set_external_torque([0.0, 0.0, 0.0, 0.5]).unwrap();
    let mut still = Plant::new(params).unwrap();
    run(&mut pushed, hold, 0.2, |_| {});
    run(&mut still, hold, 0.2, |_| {});
    let (q_pushed, q_still) = (
        pushed.outputs().joint_angle_rad,
        still.outputs().joint_angle_rad,
    );
    assert!(
        q_pushed[3] > q_still[3] + 1e-4,
        "{q_pushed:?} vs {q_still:?}"
    );
    let err = pushed
        .set_external_torque([0.0, f64::INFINITY, 0.0, 0.0])
        .unwrap_err();
    assert!(err.to_string().contains("axis 2"), "{err}");
    assert_eq!(pushed.external_torque(), [0.0, 0.0, 0.0, 0.5]);
}

#[test]
fn bad_solver_settings_are_refused() {
    let mut plant = Plant::new(PlantParameters::default()).unwrap();
    let err = plant
        .set_solver_settings(SolverSettings {
            angle_tolerance_rad: -1.0,
            ..SolverSettings::default()
        })
        .unwrap_err();
    assert!(err.to_string().contains("angle_tolerance_rad"), "{err}");
    assert_eq!(plant.solver_settings(), &SolverSettings::default());
}

#[test]
fn rk4_region_contains_disc() {
    // |R(z)| ≤ 1 for R(z) = 1 + z + z²/2 + z³/6 + z⁴/24 on |z| ≤ 2.5, Re z ≤ 0 (boundary of the half-disc
    // suffices by the maximum principle).
    let r = |re: f64, im: f64| {
        let z = nalgebra::Complex::new(re, im);
        (1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0).norm()
    };
    for k in 0..=2000 {
        let angle = std::f64::consts::FRAC_PI_2 + std::f64::consts::PI * f64::from(k) / 2000.0;
        let (s, c) = angle.sin_cos();
        assert!(
            r(RK4_STABLE_RADIUS * c, RK4_STABLE_RADIUS * s) <= 1.0,
            "angle {angle}"
        );
        let y = RK4_STABLE_RADIUS * (f64::from(k) / 1000.0 - 1.0);
        assert!(r(0.0, y) <= 1.0 + 1e-12);
    }
}

#[test]
fn default_substep_is_inside_the_stability_bound() {
    let params = PlantParameters::default();
    let bound = StiffnessBound::of(&params);
    let plant = Plant::new(params).unwrap();
    assert!(plant.substep_limit_s() * bound.max() <= RK4_STABLE_RADIUS);
    // The pressures are not the stiff part with these volumes (see README).
    assert!(bound.pressure < bound.mechanics);
}

#[test]
fn serde_round_trip_replays_bit_for_bit() {
    let params = PlantParameters {
        hysteresis: true,
        sensor_noise: true,
        noise_seed: 99,
        ..PlantParameters::default()
    };
    let mut plant = Plant::new(params).unwrap();
    let u = [6.0, 4.5, 5.5, 7.0];
    run(&mut plant, u, 0.2, |_| {});
    let json = serde_json::to_string(&plant).unwrap();
    let mut copy: Plant = serde_json::from_str(&json).unwrap();
    let bits = |o: &PlantOutputs| {
        let mut v = Vec::new();
        for a in [
            o.joint_angle_rad,
            o.joint_velocity_rad_s,
            o.pressure_a_pa,
            o.pressure_b_pa,
            o.force_a_n,
            o.sensor_pressure_a_pa,
            o.sensor_pressure_b_pa,
        ] {
            v.extend(a.map(f64::to_bits));
        }
        v
    };
    for _ in 0..20 {
        plant.advance([4.0, 6.0, 3.0, 8.0], 0.01).unwrap();
        copy.advance([4.0, 6.0, 3.0, 8.0], 0.01).unwrap();
        assert_eq!(bits(&plant.outputs()), bits(&copy.outputs()));
        assert_eq!(plant.time().to_bits(), copy.time().to_bits());
    }
}

#[test]
fn tip_is_forward_kinematics_of_the_angles() {
    let mut plant = Plant::new(PlantParameters::default()).unwrap();
    run(&mut plant, [6.0, 6.0, 4.0, 6.0], 0.1, |_| {});
    let o = plant.outputs();
    let fk = pam_kinematics::forward_kinematics(&o.joint_angle_rad);
    assert_eq!(o.tip_m, [fk.x, fk.y, fk.z]);
    assert!(max_deg(&o.sensor_angle_rad, &o.joint_angle_rad) <= 0.018 + 1e-12);
}

#[test]
fn bad_steps_and_inputs_are_refused_without_change() {
    let mut plant = Plant::new(PlantParameters::default()).unwrap();
    let before = serde_json::to_string(&plant).unwrap();
    assert!(matches!(
        plant.advance([5.0; AXES], 0.0),
        Err(PlantError::InvalidStep { .. })
    ));
    assert!(matches!(
        plant.advance([5.0; AXES], -1.0),
        Err(PlantError::InvalidStep { .. })
    ));
    assert!(matches!(
        plant.advance([5.0; AXES], f64::NAN),
        Err(PlantError::InvalidStep { .. })
    ));
    let err = plant.advance([5.0, f64::NAN, 5.0, 5.0], 0.01).unwrap_err();
    assert!(
        matches!(err, PlantError::NonFiniteInput { axis: 2, .. }),
        "{err}"
    );
    assert!(err.to_string().contains("valve 2"), "{err}");
    assert_eq!(serde_json::to_string(&plant).unwrap(), before);
    // Out-of-range voltages are clamped, not refused: 12 V acts like 10 V.
    let (mut a, mut b) = (plant.clone(), plant.clone());
    a.advance([12.0, -3.0, 5.0, 5.0], 0.05).unwrap();
    b.advance([10.0, 0.0, 5.0, 5.0], 0.05).unwrap();
    assert_eq!(a.outputs(), b.outputs());
}

#[test]
fn pressure_sensor_noise_is_seeded() {
    let params = PlantParameters {
        sensor_noise: true,
        ..PlantParameters::default()
    };
    let mut a = Plant::new(params.clone()).unwrap();
    let mut b = Plant::new(params.clone()).unwrap();
    let mut c = Plant::new(PlantParameters {
        noise_seed: 1,
        ..params.clone()
    })
    .unwrap();
    let mut sum2 = 0.0;
    let n = 50;
    for _ in 0..n {
        let u = a.holding_valve_inputs();
        for p in [&mut a, &mut b, &mut c] {
            p.advance(u, 0.002).unwrap();
        }
        let (oa, ob, oc) = (a.outputs(), b.outputs(), c.outputs());
        assert_eq!(oa.sensor_pressure_a_pa, ob.sensor_pressure_a_pa);
        assert_ne!(oa.sensor_pressure_a_pa, oc.sensor_pressure_a_pa);
        sum2 += (oa.sensor_pressure_a_pa[3] - oa.pressure_a_pa[3]).powi(2);
    }
    let std = (sum2 / f64::from(n)).sqrt();
    assert!(
        std > 0.5 * params.pressure_noise_std_pa && std < 1.5 * params.pressure_noise_std_pa,
        "{std}"
    );
    // Without noise the sensors read the true pressures.
    let quiet = Plant::new(PlantParameters::default()).unwrap().outputs();
    assert_eq!(quiet.sensor_pressure_a_pa, quiet.pressure_a_pa);
}

#[test]
fn encoder_sees_seeded_jitter_only_with_sensor_noise() {
    let noisy = PlantParameters {
        sensor_noise: true,
        angle_noise_std_rad: 0.05f64.to_radians(),
        ..PlantParameters::default()
    };
    let mut a = Plant::new(noisy.clone()).unwrap();
    let mut quiet = Plant::new(PlantParameters::default()).unwrap();
    let count = std::f64::consts::TAU / noisy.encoder_counts_per_rev;
    let (mut sum2, n) = (0.0, 200);
    for _ in 0..n {
        let u = a.holding_valve_inputs();
        a.advance(u, 0.002).unwrap();
        quiet.advance(u, 0.002).unwrap();
        let out = a.outputs();
        sum2 += (out.sensor_angle_rad[3] - out.joint_angle_rad[3]).powi(2);
        // Readings stay whole counts.
        let counts = out.sensor_angle_rad[3] / count;
        assert!((counts - counts.round()).abs() < 1e-6, "{counts}");
        let q = quiet.outputs();
        assert!((q.sensor_angle_rad[3] - q.joint_angle_rad[3]).abs() <= 0.5 * count + 1e-12);
    }
    // Jitter (0.05°) and quantization (count/sqrt(12) = 0.0104°) add in quadrature.
    let expected = (noisy.angle_noise_std_rad.powi(2) + count * count / 12.0).sqrt();
    let std = (sum2 / f64::from(n)).sqrt();
    assert!(
        std > 0.7 * expected && std < 1.3 * expected,
        "{std} vs {expected}"
    );
}

#[test]
fn hysteresis_makes_force_depend_on_direction() {
    let params = PlantParameters {
        hysteresis: true,
        ..PlantParameters::default()
    };
    let mut plant = Plant::new(params).unwrap();
    let mut u = plant.holding_valve_inputs();
    u[3] = 8.0;
    run(&mut plant, u, 0.4, |_| {});
    // Joint 4 rising: muscle a shortens (z → −1), muscle b lengthens (z → +1).
    let (za, zb) = (plant.state.hysteresis_a[3], plant.state.hysteresis_b[3]);
    assert!(
        za < -0.3 && zb > 0.3 && za >= -1.0 && zb <= 1.0,
        "{za}, {zb}"
    );
    // The tension of muscle a is its static force scaled by (1 + w z): lower while it contracts.
    let mut static_state = plant.state;
    static_state.hysteresis_a = [0.0; AXES];
    let m = Model::new(&plant.params);
    let with = plant.state.axis_forces(&m, 3).a.tension_n;
    let without = static_state.axis_forces(&m, 3).a.tension_n;
    assert!(
        (with / without - (1.0 + 0.05 * za)).abs() < 1e-12,
        "{with} vs {without}"
    );
    let off = Plant::new(PlantParameters::default()).unwrap();
    assert_eq!(off.state.hysteresis_a, [0.0; AXES]);
}

#[test]
fn tunable_parameters_change_structural_ones_refused() {
    let mut plant = Plant::new(PlantParameters::default()).unwrap();
    plant.set_parameter("load.forearm", 0.9).unwrap();
    assert_eq!(plant.parameters().load_forearm_kg, 0.9);
    assert!(matches!(
        plant.set_parameter("axis[4].pulley_radius", 0.036),
        Err(ParameterError::Structural { .. })
    ));
    assert!(matches!(
        plant.set_parameter("load.forearm", 9.0),
        Err(ParameterError::OutOfRange { .. })
    ));
    assert_eq!(plant.parameters().load_forearm_kg, 0.9);
}

#[test]
fn unreachable_initial_pose_is_a_parameter_error() {
    let params = PlantParameters {
        supply_pressure_pa: 0.2e5,
        load_forearm_kg: 5.0,
        ..PlantParameters::default()
    };
    let err = Plant::new(params).unwrap_err();
    assert!(matches!(err, ParameterError::CannotHold { .. }), "{err}");
}

#[test]
fn first_same_as_last_follows_the_disturbances() {
    // Regression: the last stage of a step is reused as the first of the next only when the supply
    // pressure and external torque it saw are unchanged. With the supply ripple and the wearer's torque
    // moving them every call, a plant that keeps its end rate must still match, bit for bit, a copy that
    // recomputes it (a restored state has none).
    let params = PlantParameters {
        supply_ripple_amplitude_pa: 2.0e4,
        supply_ripple_frequency_hz: 3.0,
        wearer_torque_std_n_m: 0.3,
        wearer_bandwidth_hz: 2.0,
        ..PlantParameters::default()
    };
    let mut plant = Plant::new(params).unwrap();
    let u = plant.holding_valve_inputs();
    for k in 0..30 {
        let mut copy: Plant =
            serde_json::from_str(&serde_json::to_string(&plant).unwrap()).unwrap();
        assert!(copy.end_rate.is_none());
        plant.advance(u, HOLD_STEP_S).unwrap();
        copy.advance(u, HOLD_STEP_S).unwrap();
        assert_eq!(
            plant.state.vector().map(f64::to_bits),
            copy.state.vector().map(f64::to_bits),
            "step {k}"
        );
    }
}

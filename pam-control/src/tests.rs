//! Unit tests of the kinematics, trajectories, configuration and controller bookkeeping
//! (closed-loop tests against pam-arm are in `tests/closed_loop.rs`).

use nalgebra::{Matrix3, Vector3};
use pam_kinematics::{JOINTS, deg_to_rad, forward_kinematics, jacobian};

use crate::kinematics::{
    Damping, damped_pseudo_inverse, damping_sq, pseudo_inverse, smallest_singular_value,
};
use crate::trajectory::*;
use crate::{ArmController, ConfigError, ControllerConfig, Mode, TrajectoryKind};

const TS: f64 = 0.01;

fn max_joint_difference_deg(a: &[f64; JOINTS], b: &[f64; JOINTS]) -> f64 {
    (0..JOINTS)
        .map(|i| (a[i] - b[i]).to_degrees().abs())
        .fold(0.0, f64::max)
}

#[test]
fn initial_states_hit_the_trajectory_starts_within_5_mm() {
    let miss1 = (forward_kinematics(&deg_to_rad(&REHABILITATION_1_INITIAL_DEG))
        - rehabilitation_1_point(0.0))
    .norm();
    let miss2 = (forward_kinematics(&deg_to_rad(&REHABILITATION_2_INITIAL_DEG))
        - rehabilitation_2_point(0.0))
    .norm();
    assert!(miss1 < 0.005, "trajectory 1: {miss1} m");
    assert!(miss2 < 0.005, "trajectory 2: {miss2} m");
}

#[test]
fn pseudo_inverse_is_a_right_inverse() {
    for q_deg in [
        REHABILITATION_1_INITIAL_DEG,
        REHABILITATION_2_INITIAL_DEG,
        [30.0, 60.0, -5.0, 20.0],
    ] {
        let jac = jacobian(&deg_to_rad(&q_deg));
        let pinv = pseudo_inverse(&jac).expect("full rank");
        assert!(
            (jac * pinv - Matrix3::identity()).norm() < 1e-12,
            "{q_deg:?}"
        );
        // Moore-Penrose conditions J⁺JJ⁺ = J⁺ and (J⁺J)ᵀ = J⁺J.
        assert!((pinv * jac * pinv - pinv).norm() < 1e-12);
        let p = pinv * jac;
        assert!((p - p.transpose()).norm() < 1e-12);
        // Far from singularities the damped inverse is the pseudo-inverse.
        if smallest_singular_value(&jac) > Damping::default().epsilon {
            assert!((damped_pseudo_inverse(&jac, &Damping::default()) - pinv).norm() < 1e-12);
        }
    }
}

#[test]
fn damped_least_squares_stays_bounded_at_the_straight_elbow() {
    // q4 = 0: the elbow is straight and J loses rank (PHYSICS.md 4).
    let jac = jacobian(&deg_to_rad(&[10.0, 30.0, 5.0, 0.0]));
    assert!(smallest_singular_value(&jac) < 1e-6);
    let dls = damped_pseudo_inverse(&jac, &Damping::default());
    assert!(dls.iter().all(|v| v.is_finite()));
    assert!(dls.norm() < 100.0, "{}", dls.norm());
    // Still a right inverse along the directions J can move.
    let jj = jac * dls;
    let eigen = jj.symmetric_eigenvalues();
    assert!(
        eigen.iter().all(|&l| (-1e-9..=1.0 + 1e-9).contains(&l)),
        "{eigen}"
    );
}

/// The LDLᵀ shortcut of `damping_sq` gives the bits of the eigenvalue formula it skips: over a
/// grid of postures (the straight elbow included), and with ε just above, at and just below each
/// posture's σ_min, where the shortcut must step aside.
#[test]
fn damping_shortcut_matches_the_eigenvalue_formula_bit_for_bit() {
    let exact = |jac: &nalgebra::Matrix3x4<f64>, damping: &Damping| {
        let sigma_min = smallest_singular_value(jac);
        if sigma_min < damping.epsilon {
            damping.lambda_max.powi(2) * (1.0 - (sigma_min / damping.epsilon).powi(2))
        } else {
            0.0
        }
    };
    let (mut shortcut, mut damped) = (0, 0);
    for a in (-20..=40).step_by(15) {
        for b in (0..=90).step_by(15) {
            for c in (-10..=40).step_by(10) {
                for d in (0..=100).step_by(10) {
                    let jac = jacobian(&deg_to_rad(&[a as f64, b as f64, c as f64, d as f64]));
                    let sigma = smallest_singular_value(&jac);
                    for epsilon in [
                        0.05,
                        sigma * (1.0 + 1e-12),
                        sigma,
                        sigma * (1.0 - 1e-12),
                        sigma * 0.5,
                        sigma * 2.0,
                    ] {
                        let damping = Damping {
                            epsilon,
                            lambda_max: 0.05,
                        };
                        let want = exact(&jac, &damping);
                        let got = damping_sq(&(jac * jac.transpose()), &damping);
                        assert_eq!(got.to_bits(), want.to_bits(), "{a} {b} {c} {d} ε {epsilon}");
                        if want > 0.0 {
                            damped += 1;
                        } else if sigma > epsilon * 1.01 {
                            shortcut += 1;
                        }
                    }
                }
            }
        }
    }
    assert!(damped > 1000 && shortcut > 1000, "{damped} {shortcut}");
}

fn check_path_reproduces(path: &JointPath, point: impl Fn(f64) -> Vector3<f64>) {
    assert_eq!(path.len(), 2 * SAMPLES_PER_LEG);
    for (k, q) in path.samples.iter().enumerate() {
        let target = point(round_trip_fraction(k, SAMPLES_PER_LEG));
        let miss = (forward_kinematics(q) - target).norm();
        assert!(miss < 0.001, "sample {k} misses by {miss} m");
    }
}

#[test]
fn rehabilitation_1_path_reproduces_the_line_and_is_cyclic() {
    let path = rehabilitation_1(TS).unwrap();
    check_path_reproduces(&path, rehabilitation_1_point);
    assert!((path.period_s() - 30.0).abs() < 1e-9);
    // The return leg retraces the outward leg and the lap closes.
    let n = SAMPLES_PER_LEG;
    for k in 1..n {
        assert!(
            max_joint_difference_deg(&path.at(k), &path.at(2 * n - k)) < 0.01,
            "sample {k}"
        );
    }
    assert!(max_joint_difference_deg(&path.at(2 * n - 1), &path.at(1)) < 0.01);
    assert_eq!(path.at(2 * n), path.at(0));
    // Starts at (close to) the paper's initial state.
    assert!(
        max_joint_difference_deg(&path.at(0), &deg_to_rad(&REHABILITATION_1_INITIAL_DEG)) < 1.0
    );
}

#[test]
fn rehabilitation_2_path_reproduces_the_circle_and_closes_each_lap() {
    let path = rehabilitation_2(TS).unwrap();
    check_path_reproduces(&path, rehabilitation_2_point);
    let n = SAMPLES_PER_LEG;
    // The forward circle closes in joint space (no IK drift) ...
    let closure = max_joint_difference_deg(&path.at(n), &path.at(0));
    assert!(closure < 0.01, "forward lap closes within {closure}°");
    // ... and the backward circle retraces it (q is a function of the target point).
    for k in 1..n {
        assert!(
            max_joint_difference_deg(&path.at(k), &path.at(2 * n - k)) < 0.01,
            "sample {k}"
        );
    }
    assert!(
        max_joint_difference_deg(&path.at(0), &deg_to_rad(&REHABILITATION_2_INITIAL_DEG)) < 1.0
    );
}

#[test]
fn a_path_past_a_joint_limit_is_refused_naming_sample_joint_and_limit() {
    // Axis 4 sine 50 ± 60°: goes below 0° (Table 1: 0..100°).
    let error = sine(
        4,
        0.066,
        60f64.to_radians(),
        50f64.to_radians(),
        deg_to_rad(&REHABILITATION_1_INITIAL_DEG),
        TS,
    )
    .unwrap_err();
    let message = error.to_string();
    assert!(
        matches!(
            error,
            PathError::JointLimit {
                sample: 0,
                joint: 4,
                bound: "lower",
                ..
            }
        ),
        "{error:?}"
    );
    assert!(
        message.contains("sample 0")
            && message.contains("joint 4")
            && message.contains("lower limit 0°"),
        "{message}"
    );

    let text = "q1_deg,q2_deg,q3_deg,q4_deg\n0,30,0,50\n0,30,25,50\n";
    let message = parse_csv(text, "bad.csv", [0.0; JOINTS], TS)
        .unwrap_err()
        .to_string();
    assert!(
        message.contains("bad.csv: line 3")
            && message.contains("joint 3")
            && message.contains("upper limit 20°"),
        "{message}"
    );
}

#[test]
fn csv_errors_name_the_line() {
    let cases = [
        ("q1,q2\n", "line 1", "header"),
        (
            "# comment\nq1_deg,q2_deg,q3_deg,q4_deg\n1,2,3,4\n1,2,x,4\n",
            "line 4",
            "column 3: `x` is not a number",
        ),
        (
            "x_m,y_m,z_m\n0,0.4,-0.16\n0,0.4\n",
            "line 3",
            "expected 3 columns, found 2",
        ),
        ("x_m,y_m,z_m\n\n", "line 2", "no data rows"),
        (
            "x_m,y_m,z_m\n0,0.4,-0.16\n5,5,5\n",
            "line 3",
            "inverse kinematics misses",
        ),
    ];
    for (text, line, what) in cases {
        let message = parse_csv(
            text,
            "path.csv",
            deg_to_rad(&REHABILITATION_1_INITIAL_DEG),
            TS,
        )
        .unwrap_err()
        .to_string();
        assert!(
            message.contains(&format!("path.csv: {line}:")) && message.contains(what),
            "{text:?}: {message}"
        );
    }
}

#[test]
fn csv_cartesian_path_goes_through_the_same_ik() {
    let mut text = String::from("# trajectory 1 out and back\nx_m,y_m,z_m\n");
    for k in 0..2 * SAMPLES_PER_LEG {
        let p = rehabilitation_1_point(round_trip_fraction(k, SAMPLES_PER_LEG));
        text.push_str(&format!("{},{},{}\n", p.x, p.y, p.z));
    }
    let from_file = parse_csv(
        &text,
        "t1.csv",
        deg_to_rad(&REHABILITATION_1_INITIAL_DEG),
        TS,
    )
    .unwrap();
    let planned = rehabilitation_1(TS).unwrap();
    for k in 0..planned.len() {
        assert!(
            max_joint_difference_deg(&from_file.at(k), &planned.at(k)) < 1e-6,
            "sample {k}"
        );
    }
    let joints = parse_csv(
        "q1_deg,q2_deg,q3_deg,q4_deg\n11,33,17.5,79\n12,33,17,78\n",
        "j.csv",
        [0.0; JOINTS],
        TS,
    )
    .unwrap();
    assert_eq!(joints.len(), 2);
    assert_eq!(joints.at(3), deg_to_rad(&[12.0, 33.0, 17.0, 78.0]));
}

#[test]
fn sine_is_periodic_in_samples_and_starts_at_rest() {
    let path = sine(
        4,
        0.066,
        30f64.to_radians(),
        50f64.to_radians(),
        deg_to_rad(&REHABILITATION_1_INITIAL_DEG),
        TS,
    )
    .unwrap();
    assert_eq!(path.len(), 1515);
    assert!((path.at(0)[3].to_degrees() - 20.0).abs() < 1e-12);
    assert!((path.at(757)[3].to_degrees() - 80.0).abs() < 1e-3);
    assert_eq!(path.at(0)[0], 11f64.to_radians());
}

#[test]
fn default_config_is_valid_and_is_robust_ilc_on_trajectory_1() {
    let config = ControllerConfig::default();
    config.validate().unwrap();
    assert_eq!(config.mode, Mode::Ilc);
    assert_eq!(config.trajectory, TrajectoryKind::Rehabilitation1);
    assert!(config.ilc_robust);
    // Table 9 except axis 1 (see config::DEFAULT_KP).
    assert_eq!(config.kp[1..], crate::config::TABLE9_KP[1..]);
    assert_eq!(config.kd, crate::config::TABLE9_KD);
    assert_eq!(config.learning_rate, crate::config::TABLE9_LEARNING_RATE);
}

#[test]
fn describe_get_set_cover_every_parameter() {
    let info: Vec<_> = ControllerConfig::table().specs().collect();
    let names: Vec<&str> = info.iter().map(|p| p.name.as_ref()).collect();
    for expected in [
        "axis[2].kp",
        "axis[4].learning_rate",
        "ilc.lead",
        "ilc.q_cutoff",
        "valve.centre",
        "axis[1].eta_p",
    ] {
        assert!(
            names.contains(&expected),
            "{expected} missing from {names:?}"
        );
    }
    let mut unique = names.clone();
    unique.sort_unstable();
    unique.dedup();
    assert_eq!(unique.len(), names.len(), "duplicate names");
    let mut config = ControllerConfig::default();
    for p in info
        .iter()
        .filter(|p| p.kind != crate::config::Kind::String)
    {
        let value = config.get(&p.name).unwrap();
        assert!(
            value >= p.min && value <= p.max,
            "{}: default {value} outside {}..{}",
            p.name,
            p.min,
            p.max
        );
        // Setting the current value back is always accepted.
        config.set(&p.name, value).unwrap();
    }
    assert_eq!(config, ControllerConfig::default());
    config.set("axis[2].kp", 0.7).unwrap();
    assert_eq!(config.kp[1], 0.7);
    assert_eq!(config.get("axis[2].kp"), Some(0.7));
    assert!(matches!(
        config.set("axis[2].kp", -1.0),
        Err(ConfigError::OutOfRange { .. })
    ));
    assert!(matches!(
        config.set("axis[2].kp", f64::NAN),
        Err(ConfigError::NotFinite { .. })
    ));
    assert!(matches!(
        config.set("ilc.lead", 2.5),
        Err(ConfigError::NotInteger { .. })
    ));
    assert!(matches!(
        config.set("axis[5].kp", 1.0),
        Err(ConfigError::UnknownParameter(_))
    ));
    // Cross-check: the centre must stay inside the clamp; a refused change leaves everything as it was.
    let before = config.clone();
    assert!(matches!(
        config.set("valve.u_max", 4.0),
        Err(ConfigError::Inconsistent(_))
    ));
    assert_eq!(config, before);
    // Enumerations count from 1, as the FMU's items (regression: the table counted from 0).
    config.set("mode", 2.0).unwrap();
    assert_eq!(config.mode, Mode::LmsPid);
    assert!(config.set("mode", 0.0).is_err());
    config.set("trajectory", 5.0).unwrap_err();
    config.set_text("trajectory_file", "path.csv").unwrap();
    config.set("trajectory", 5.0).unwrap();
    assert_eq!(config.trajectory, TrajectoryKind::File);
}

#[test]
fn set_tunable_refuses_structural_parameters() {
    let mut controller = ArmController::new(sine_config(Mode::Pid)).unwrap();
    assert!(matches!(
        controller.set_tunable("sine.amplitude", 0.1),
        Err(ConfigError::Structural(_))
    ));
    assert!(matches!(
        controller.set_tunable("mode", 2.0),
        Err(ConfigError::Structural(_))
    ));
    controller.set_tunable("axis[4].kp", 0.9).unwrap();
    assert_eq!(controller.config().kp[3], 0.9);
}

fn sine_config(mode: Mode) -> ControllerConfig {
    ControllerConfig {
        mode,
        trajectory: TrajectoryKind::Sine,
        ..ControllerConfig::default()
    }
}

/// A crude stand-in plant for bookkeeping tests: each joint's velocity follows the valve voltage.
fn toy_plant_step(q: &mut [f64; JOINTS], u: &[f64; JOINTS]) {
    for i in 0..JOINTS {
        q[i] += (u[i] - 5.0) * 0.02 * TS;
    }
}

#[test]
fn trials_advance_after_one_period_and_record_rmse() {
    let mut controller = ArmController::new(sine_config(Mode::Ilc)).unwrap();
    let n = controller.path().len();
    let mut q = controller.initial_angles_rad();
    assert_eq!(controller.trial(), 1);
    assert_eq!(controller.last_trial_rmse_deg(), [0.0; JOINTS]);
    let first = controller.step(q, [0.0; JOINTS]);
    assert_eq!(first.reference_rad, controller.path().at(0));
    for _ in 1..n {
        let out = controller.step(q, [0.0; JOINTS]);
        toy_plant_step(&mut q, &out.valve_u);
    }
    assert_eq!(controller.trial(), 2);
    assert_eq!(controller.rmse_history_deg().len(), 1);
    assert!(controller.last_trial_rmse_deg()[3] > 0.0);
    let out = controller.step(q, [0.0; JOINTS]);
    assert_eq!(out.reference_rad, controller.path().at(0));
}

#[test]
fn external_reference_is_used_only_when_external() {
    let config = ControllerConfig {
        trajectory: TrajectoryKind::External,
        external_period_s: 1.0,
        ..ControllerConfig::default()
    };
    let mut controller = ArmController::new(config).unwrap();
    assert_eq!(controller.path().len(), 100);
    let reference = [0.1, 0.2, 0.0, 0.5];
    let out = controller.step([0.0; JOINTS], reference);
    assert_eq!(out.reference_rad, reference);
    assert_eq!(out.error_rad, reference);
    let out = controller.step([f64::NAN; JOINTS], reference);
    assert_eq!(out.error_rad, [0.0; JOINTS]);
    assert!(out.valve_u.iter().all(|u| u.is_finite()));
}

#[test]
fn serde_round_trip_reproduces_the_future_bit_for_bit() {
    for mode in [Mode::Pid, Mode::LmsPid, Mode::Ilc] {
        let mut controller = ArmController::new(sine_config(mode.clone())).unwrap();
        let mut q = controller.initial_angles_rad();
        for _ in 0..2000 {
            let out = controller.step(q, [0.0; JOINTS]);
            toy_plant_step(&mut q, &out.valve_u);
        }
        let bytes = bincode::serialize(&controller).unwrap();
        let mut restored: ArmController = bincode::deserialize(&bytes).unwrap();
        let (mut qa, mut qb) = (q, q);
        for _ in 0..2000 {
            let a = controller.step(qa, [0.0; JOINTS]);
            let b = restored.step(qb, [0.0; JOINTS]);
            assert_eq!(a, b, "{mode:?}");
            toy_plant_step(&mut qa, &a.valve_u);
            toy_plant_step(&mut qb, &b.valve_u);
        }
        assert_eq!(controller.rmse_history_deg(), restored.rmse_history_deg());
        assert_eq!(controller.lms_weights(), restored.lms_weights());
    }
}

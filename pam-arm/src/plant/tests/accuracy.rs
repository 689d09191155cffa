//! The adaptive integrator against the reference RK4 (issue 12: ≤ 1e-6 rad against h/100), in free
//! motion, in end-stop contact, resting in a stop, with the disturbances and under an excitation.
use super::*;

/// The largest joint-angle difference (rad) between the default adaptive integrator and the reference RK4
/// at h/`divisor`, with the valve voltages held at `u` for `seconds`.
fn error_against_reference(
    params: &PlantParameters,
    u: [f64; AXES],
    seconds: f64,
    divisor: f64,
) -> f64 {
    let mut fast = Plant::new(params.clone()).unwrap();
    let mut reference = Plant::reference(params, divisor).unwrap();
    let mut worst = 0.0_f64;
    for _ in 0..(seconds / HOLD_STEP_S).round() as usize {
        fast.advance(u, HOLD_STEP_S).unwrap();
        reference.advance(u, HOLD_STEP_S).unwrap();
        let (a, b) = (
            fast.outputs().joint_angle_rad,
            reference.outputs().joint_angle_rad,
        );
        worst = (0..AXES).map(|i| (a[i] - b[i]).abs()).fold(worst, f64::max);
    }
    let stats = fast.integrator_stats();
    eprintln!(
        "adaptive vs RK4 h/{divisor} over {seconds} s: max angle difference {worst:.3e} rad; \
         {:.2} evaluations, {:.2} steps, {:.3} rejections per 10 ms",
        stats.evaluations as f64 / (seconds / HOLD_STEP_S),
        stats.accepted as f64 / (seconds / HOLD_STEP_S),
        stats.rejected as f64 / (seconds / HOLD_STEP_S),
    );
    worst
}

/// Issue 12's valve-step test: axis 4 to 7 V, axis 2 to 4 V from rest.
pub(super) fn valve_step() -> (PlantParameters, [f64; AXES]) {
    let params = PlantParameters::default();
    let mut u = Plant::new(params.clone()).unwrap().holding_valve_inputs();
    u[3] = 7.0;
    u[1] = 4.0;
    (params, u)
}

/// Issue 12's end-stop test: axes 3 and 4 start 2° and 5° below their upper limits and are driven into
/// them with the valves fully open.
fn end_stop_contact() -> (PlantParameters, [f64; AXES]) {
    let params = PlantParameters {
        initial_angles_rad: [11.0_f64, 33.0, 18.0, 95.0].map(f64::to_radians),
        ..PlantParameters::default()
    };
    let mut u = Plant::new(params.clone()).unwrap().holding_valve_inputs();
    u[2] = 10.0;
    u[3] = 10.0;
    (params, u)
}

/// Issue 12 asks for ≤ 1e-6 rad against an h/100 reference.
const ANGLE_ERROR_LIMIT_RAD: f64 = 1e-6;

#[test]
fn integrator_converges_on_a_valve_step() {
    // Debug-friendly: against the reference RK4 at h/4 (its own error is 256× below that at h, which is
    // 5·10⁻¹¹ rad on this test).
    let (params, u) = valve_step();
    let error = error_against_reference(&params, u, 0.5, 4.0);
    assert!(
        error < ANGLE_ERROR_LIMIT_RAD,
        "max angle difference {error} rad"
    );
}

#[test]
#[cfg_attr(debug_assertions, ignore = "100× finer reference: run with --release")]
fn integrator_matches_a_tight_reference_on_a_valve_step() {
    let (params, u) = valve_step();
    let error = error_against_reference(&params, u, 1.0, 100.0);
    assert!(
        error < ANGLE_ERROR_LIMIT_RAD,
        "max angle difference {error} rad"
    );
}

#[test]
#[cfg_attr(debug_assertions, ignore = "100× finer reference: run with --release")]
fn integrator_matches_a_tight_reference_on_end_stop_contact() {
    let (params, u) = end_stop_contact();
    let mut probe = Plant::new(params.clone()).unwrap();
    let limits = params.angle_max_rad;
    let mut contact = false;
    for _ in 0..50 {
        probe.advance(u, HOLD_STEP_S).unwrap();
        let q = probe.outputs().joint_angle_rad;
        contact |= q[2] > limits[2] && q[3] > limits[3];
    }
    assert!(contact, "both axes must be in their stops within 0.5 s");
    let error = error_against_reference(&params, u, 0.5, 100.0);
    assert!(
        error < ANGLE_ERROR_LIMIT_RAD,
        "max angle difference {error} rad"
    );
}

/// `pamsim run` of the plant FMU, shortened: the valves centred at 5 V, axis 1 (started 2° below its
/// upper stop) rises into the stop within 1 s and rests there.
fn resting_in_an_end_stop() -> (PlantParameters, [f64; AXES]) {
    let params = PlantParameters {
        initial_angles_rad: [43.0_f64, 33.0, 17.5, 79.0].map(f64::to_radians),
        ..PlantParameters::default()
    };
    (params, [5.0; AXES])
}

#[test]
#[cfg_attr(debug_assertions, ignore = "100× finer reference: run with --release")]
fn integrator_matches_a_tight_reference_resting_in_an_end_stop() {
    let (params, u) = resting_in_an_end_stop();
    let error = error_against_reference(&params, u, 3.0, 100.0);
    assert!(
        error < ANGLE_ERROR_LIMIT_RAD,
        "max angle difference {error} rad"
    );
}

#[test]
fn resting_in_an_end_stop_takes_linearly_implicit_steps() {
    let (params, u) = resting_in_an_end_stop();
    let mut plant = Plant::new(params.clone()).unwrap();
    run(&mut plant, u, 1.5, |_| {});
    assert!(plant.outputs().joint_angle_rad[0] > params.angle_max_rad[0]);
    assert!(plant.stiff.is_some(), "a Jacobian is kept in contact");
    let before = plant.integrator_stats();
    run(&mut plant, u, 2.0, |_| {});
    let after = plant.integrator_stats();
    // DP5 needed 12 evaluations per 10 ms here (two 5 ms steps, stability-bound); ROS34PW2 takes one
    // 10 ms step of 4, plus a Jacobian of 15 evaluations every 100 steps.
    let per_step = (after.evaluations - before.evaluations) as f64 / 200.0;
    assert!(per_step < 4.5, "{per_step} evaluations per 10 ms");
    assert_eq!(after.rejected, before.rejected, "no rejected step at rest");
    // Leaving contact drops the Jacobian: the next call in free motion is DP5 again.
    plant.advance([0.0; AXES], 0.5).unwrap();
    assert!(plant.outputs().joint_angle_rad[0] < params.angle_max_rad[0]);
    plant.advance([0.0; AXES], 0.01).unwrap();
    assert!(plant.stiff.is_none());
}

#[test]
fn jacobian_in_contact_is_saved_and_restored() {
    // The kept Jacobian shapes the steps: a plant restored in contact (its LU cache not saved, rebuilt
    // from the Jacobian) takes the same steps bit for bit, across a refresh of the Jacobian (every 100
    // accepted steps).
    let (params, u) = resting_in_an_end_stop();
    let mut plant = Plant::new(params).unwrap();
    run(&mut plant, u, 1.2, |_| {});
    assert!(plant.stiff.is_some());
    let json = serde_json::to_string(&plant).unwrap();
    let mut copy: Plant = serde_json::from_str(&json).unwrap();
    assert_eq!(copy.stiff, plant.stiff);
    let mut clone = plant.clone();
    for _ in 0..150 {
        for p in [&mut plant, &mut copy, &mut clone] {
            p.advance(u, HOLD_STEP_S).unwrap();
        }
        let bits = plant.state.vector().map(f64::to_bits);
        assert_eq!(bits, copy.state.vector().map(f64::to_bits));
        assert_eq!(bits, clone.state.vector().map(f64::to_bits));
    }
    assert_eq!(copy.stiff, plant.stiff);
}

/// Regression (merge of the adaptive integrator with the disturbances): the rate saved at the end of one
/// `advance` (first-same-as-last) must not be reused when the wearer's torque, the supply ripple or the
/// drift change the right-hand side for the next call.
#[test]
fn integrator_is_accurate_with_every_disturbance_on() {
    let (mut params, u) = valve_step();
    for (name, value) in [
        ("wearer.torque_std", 0.5),
        ("supply.ripple_amplitude", 20_000.0),
        ("supply.droop_resistance", 1.0e7),
        ("drift.temperature_std", 3.0),
        ("drift.contraction_std", 0.005),
        ("drift.time_constant", 2.0),
    ] {
        params.set(name, value).unwrap();
    }
    let error = error_against_reference(&params, u, 0.5, 4.0);
    assert!(
        error < ANGLE_ERROR_LIMIT_RAD,
        "max angle difference {error} rad"
    );
}

/// Axis 1 rests in its upper stop (valves centred, as `resting_in_an_end_stop`) while axes 2-4 follow
/// valve chirps of ±0.8 V at 1-3 Hz around 5 V: the calibration's excitation in short (issue 19).
fn resting_while_the_others_move(k: usize) -> [f64; AXES] {
    let t = k as f64 * HOLD_STEP_S;
    let phase = std::f64::consts::TAU * (t + t * t / 3.0);
    std::array::from_fn(|i| {
        if i == 0 {
            5.0
        } else {
            5.0 + 0.8 * (phase + 1.3 * i as f64).sin()
        }
    })
}

#[test]
#[cfg_attr(debug_assertions, ignore = "100× finer reference: run with --release")]
fn integrator_matches_a_tight_reference_resting_in_a_stop_while_the_others_move() {
    let (params, _) = resting_in_an_end_stop();
    let mut fast = Plant::new(params.clone()).unwrap();
    let mut reference = Plant::reference(&params, 100.0).unwrap();
    let mut worst = 0.0_f64;
    let mut in_stop = 0;
    for k in 0..300 {
        let u = resting_while_the_others_move(k);
        fast.advance(u, HOLD_STEP_S).unwrap();
        reference.advance(u, HOLD_STEP_S).unwrap();
        let (a, b) = (
            fast.outputs().joint_angle_rad,
            reference.outputs().joint_angle_rad,
        );
        worst = (0..AXES).map(|i| (a[i] - b[i]).abs()).fold(worst, f64::max);
        in_stop += usize::from(a[0] > params.angle_max_rad[0]);
    }
    assert!(
        in_stop > 150,
        "axis 1 in its stop for {in_stop} of 300 calls"
    );
    assert!(
        worst < ANGLE_ERROR_LIMIT_RAD,
        "max angle difference {worst} rad"
    );
}

#[test]
fn rosenbrock_steps_held_by_accuracy_hand_the_calls_to_dp5() {
    // With the other axes moving the Rosenbrock-W steps are short (order 3, accuracy-bound), so after
    // each such call DP5 takes a doubling number of calls; resting quietly, they keep the stop
    // (`resting_in_an_end_stop_takes_linearly_implicit_steps`).
    let (params, _) = resting_in_an_end_stop();
    let mut plant = Plant::new(params.clone()).unwrap();
    let mut in_stop = 0_u64;
    for k in 0..300 {
        plant
            .advance(resting_while_the_others_move(k), HOLD_STEP_S)
            .unwrap();
        in_stop += u64::from(plant.outputs().joint_angle_rad[0] > params.angle_max_rad[0]);
    }
    let stats = plant.integrator_stats();
    assert!(
        in_stop > 150,
        "axis 1 in its stop for {in_stop} of 300 calls"
    );
    assert!(
        stats.stiff_calls * 10 < in_stop,
        "{} Rosenbrock-W calls of {in_stop} in the stop",
        stats.stiff_calls
    );
    assert!(plant.step_control().stiff_backoff_calls > 1);
}

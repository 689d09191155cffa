//! Issue 12, item 1, on the demo's first trial: the default (adaptive) integrator against the reference
//! RK4, in the closed loop of the controller's default robust ILC on rehabilitation trajectory 1 (30 s),
//! and the determinism of the result across threads. Run in release: `cargo test --release -p pam-arm`.

use pam_arm::{AXES, Plant, PlantParameters};
use pam_control::{ArmController, ControllerConfig};

const STEP_S: f64 = 0.01;
/// Issue 12: every joint angle within 1e-6 rad of the h/100 reference.
const ANGLE_ERROR_LIMIT_RAD: f64 = 1e-6;

fn demo_parameters(controller: &ArmController) -> PlantParameters {
    PlantParameters {
        initial_angles_rad: controller.initial_angles_rad(),
        ..PlantParameters::default()
    }
}

/// The closed loop for `steps` samples: the joint angles after each step and the valve inputs applied.
fn closed_loop(mut plant: Plant, steps: usize) -> (Vec<[f64; AXES]>, Vec<[f64; AXES]>) {
    let mut controller = ArmController::new(ControllerConfig::default()).unwrap();
    let (mut angles, mut inputs) = (Vec::new(), Vec::new());
    for _ in 0..steps {
        let u = controller
            .step(plant.outputs().joint_angle_rad, [0.0; AXES])
            .valve_u;
        plant.advance(u, STEP_S).unwrap();
        angles.push(plant.outputs().joint_angle_rad);
        inputs.push(u);
    }
    (angles, inputs)
}

fn replay(mut plant: Plant, inputs: &[[f64; AXES]]) -> Vec<[f64; AXES]> {
    inputs
        .iter()
        .map(|u| {
            plant.advance(*u, STEP_S).unwrap();
            plant.outputs().joint_angle_rad
        })
        .collect()
}

fn max_difference(a: &[[f64; AXES]], b: &[[f64; AXES]]) -> f64 {
    a.iter()
        .zip(b)
        .flat_map(|(x, y)| (0..AXES).map(move |i| (x[i] - y[i]).abs()))
        .fold(0.0, f64::max)
}

fn first_trial() -> (PlantParameters, usize) {
    let controller = ArmController::new(ControllerConfig::default()).unwrap();
    (demo_parameters(&controller), controller.path().len())
}

#[test]
fn first_trial_matches_the_reference_rk4_at_a_quarter_step() {
    // CI-sized: the reference at h/4 (RK4's error there is 256× below its error at h, itself ~5e-8 rad
    // on this trial), over the recorded valve inputs of the adaptive closed loop.
    let (params, steps) = first_trial();
    let (angles, inputs) = closed_loop(Plant::new(params.clone()).unwrap(), steps);
    let reference = replay(Plant::reference(&params, 4.0).unwrap(), &inputs);
    let error = max_difference(&angles, &reference);
    eprintln!("first trial ({steps} steps): adaptive vs RK4 h/4: {error:.3e} rad");
    assert!(error < ANGLE_ERROR_LIMIT_RAD, "{error} rad");
}

#[test]
#[ignore = "about a minute in release: cargo test --release -p pam-arm -- --ignored"]
fn first_trial_matches_the_reference_rk4_at_a_hundredth_step() {
    let (params, steps) = first_trial();
    let (angles, inputs) = closed_loop(Plant::new(params.clone()).unwrap(), steps);
    // The same valve inputs (pure integration error), and each plant in its own closed loop.
    let replayed = max_difference(
        &angles,
        &replay(Plant::reference(&params, 100.0).unwrap(), &inputs),
    );
    let (reference_loop, _) = closed_loop(Plant::reference(&params, 100.0).unwrap(), steps);
    let looped = max_difference(&angles, &reference_loop);
    eprintln!(
        "first trial ({steps} steps) vs RK4 h/100: {replayed:.3e} rad on the same inputs, \
         {looped:.3e} rad each in its own closed loop"
    );
    assert!(replayed < ANGLE_ERROR_LIMIT_RAD, "{replayed} rad");
    assert!(looped < ANGLE_ERROR_LIMIT_RAD, "{looped} rad");
}

#[test]
fn closed_loop_gives_the_same_bits_on_every_thread() {
    let (params, _) = first_trial();
    let bits = |angles: Vec<[f64; AXES]>| -> Vec<u64> {
        angles.iter().flat_map(|a| a.map(f64::to_bits)).collect()
    };
    let alone = bits(closed_loop(Plant::new(params.clone()).unwrap(), 300).0);
    let threads: Vec<_> = (0..3)
        .map(|_| {
            let params = params.clone();
            std::thread::spawn(move || bits(closed_loop(Plant::new(params).unwrap(), 300).0))
        })
        .collect();
    for thread in threads {
        assert_eq!(thread.join().unwrap(), alone);
    }
    assert_eq!(bits(closed_loop(Plant::new(params).unwrap(), 300).0), alone);
}

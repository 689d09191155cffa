//! CPU time per 10 ms communication step of the plant (issue 12, item 1), measured as this thread's time
//! on the CPU (`CLOCK_THREAD_CPUTIME_ID`, so a loaded machine does not inflate it as it does a wall clock),
//! at rest, over the demo's first closed-loop trial, with the valves centred and under the calibration's
//! 90 s excitation (issue 19); where the excited arm's steps go; `--accuracy` adds the angle error
//! against the reference RK4 at h/100 on the valve step, the end-stop contact, resting in an end stop,
//! the trial and the excitation (~2 min).
//!
//! `cargo run --release -p pam-arm --example step_cost [-- --accuracy]`
use pam_arm::{AXES, Integrator, Plant, PlantParameters, SolverSettings};
use pam_control::{ArmController, ControllerConfig};

const STEP_S: f64 = 0.01;

#[path = "../benches/support/excitation.rs"]
mod excitation;
use excitation::excitation;

/// Mean CPU µs per step over `repeats` runs of `inputs` from `start`, and evaluations per step.
fn cost(start: &Plant, inputs: &[[f64; AXES]], repeats: usize) -> (f64, f64) {
    let clock = cpu_time::ThreadTime::now();
    let mut evaluations = 0;
    for _ in 0..repeats {
        let mut plant = start.clone();
        for u in inputs {
            plant.advance(*u, STEP_S).unwrap();
            std::hint::black_box(plant.outputs());
        }
        evaluations += plant.integrator_stats().evaluations;
    }
    let steps = (repeats * inputs.len()) as f64;
    (
        clock.elapsed().as_secs_f64() / steps * 1e6,
        evaluations as f64 / steps,
    )
}

/// The same plant integrated by the reference RK4 at its stability bound.
fn with_rk4(start: &Plant) -> Plant {
    let mut p = start.clone();
    p.set_solver_settings(SolverSettings {
        integrator: Integrator::FixedRk4,
        ..SolverSettings::default()
    })
    .unwrap();
    p
}

fn angles(plant: &mut Plant, inputs: &[[f64; AXES]]) -> Vec<[f64; AXES]> {
    inputs
        .iter()
        .map(|u| {
            plant.advance(*u, STEP_S).unwrap();
            plant.outputs().joint_angle_rad
        })
        .collect()
}

/// The largest angle difference against RK4 at h/100, and the evaluations per step it took.
fn max_error(start: &Plant, params: &PlantParameters, inputs: &[[f64; AXES]]) -> (f64, f64) {
    let mut plant = start.clone();
    let fast = angles(&mut plant, inputs);
    let slow = angles(&mut Plant::reference(params, 100.0).unwrap(), inputs);
    let error = fast
        .iter()
        .zip(&slow)
        .flat_map(|(a, b)| (0..AXES).map(move |i| (a[i] - b[i]).abs()))
        .fold(0.0, f64::max);
    let evaluations = plant.integrator_stats().evaluations - start.integrator_stats().evaluations;
    (error, evaluations as f64 / inputs.len() as f64)
}

/// Where the excited arm's evaluations go: each call classed by what the joints do over it (beyond an
/// end stop at its start and end: resting; entering or leaving: a strike), the valve inputs (a step of
/// more than 0.1 V, a spool command crossing the centre) and the integrator the call took.
fn excited_causes(start: &Plant, inputs: &[[f64; AXES]]) {
    let p = start.parameters();
    let beyond =
        |q: [f64; AXES]| (0..AXES).any(|i| q[i] > p.angle_max_rad[i] || q[i] < p.angle_min_rad[i]);
    let causes = [
        "a joint resting beyond its stop (Rosenbrock-W)",
        "a joint resting beyond its stop (DP5)",
        "a joint striking or leaving a stop",
        "free, a valve step > 0.1 V",
        "free, a valve command crossing 5 V",
        "free, valves moving smoothly or held",
    ];
    let mut tally = [(0_u64, 0_u64, 0_u64); 6];
    let mut plant = start.clone();
    let mut previous = inputs[0];
    for u in inputs {
        let (q0, before) = (plant.outputs().joint_angle_rad, plant.integrator_stats());
        plant.advance(*u, STEP_S).unwrap();
        let (q1, after) = (plant.outputs().joint_angle_rad, plant.integrator_stats());
        let class = match (beyond(q0), beyond(q1)) {
            (true, true) if after.stiff_calls > before.stiff_calls => 0,
            (true, true) => 1,
            (false, false) if (0..AXES).any(|i| (u[i] - previous[i]).abs() > 0.1) => 3,
            (false, false) if (0..AXES).any(|i| (u[i] - 5.0) * (previous[i] - 5.0) < 0.0) => 4,
            (false, false) => 5,
            _ => 2,
        };
        let entry = &mut tally[class];
        entry.0 += 1;
        entry.1 += after.evaluations - before.evaluations;
        entry.2 += after.rejected - before.rejected;
        previous = *u;
    }
    let total = plant.integrator_stats().evaluations as f64;
    println!(
        "\n| excited arm, calls where | calls | RHS evaluations per call | rejected steps per call | share of the evaluations |\n|---|---|---|---|---|"
    );
    for (cause, (calls, evaluations, rejected)) in causes.iter().zip(tally) {
        let per = |x: u64| x as f64 / calls.max(1) as f64;
        println!(
            "| {cause} | {calls} | {:.1} | {:.2} | {:.0} % |",
            per(evaluations),
            per(rejected),
            100.0 * evaluations as f64 / total
        );
    }
}

fn main() {
    let accuracy = std::env::args().any(|a| a == "--accuracy");
    let mut controller = ArmController::new(ControllerConfig::default()).unwrap();
    let demo = PlantParameters {
        initial_angles_rad: controller.initial_angles_rad(),
        ..PlantParameters::default()
    };
    let start = Plant::new(demo.clone()).unwrap();
    let mut plant = start.clone();
    let trial: Vec<[f64; AXES]> = (0..controller.path().len())
        .map(|_| {
            let u = controller
                .step(plant.outputs().joint_angle_rad, [0.0; AXES])
                .valve_u;
            plant.advance(u, STEP_S).unwrap();
            u
        })
        .collect();
    let rest = vec![start.holding_valve_inputs(); 3000];
    let excited_start = Plant::new(PlantParameters::default()).unwrap();
    let excited = excitation(90.0, 11);
    // `pamsim run dist/pam_arm_plant.fmu`: the valves at their 5 V start values for 600 s.
    let centred = vec![[5.0; AXES]; 60_000];
    println!("| case | integrator | CPU µs per 10 ms step | RHS evaluations per step |");
    println!("|---|---|---|---|");
    for (case, inputs, repeats) in [
        ("at rest (holding inputs)", &rest, 10),
        ("demo closed loop, trial 1 (replayed)", &trial, 10),
        ("valves centred (5 V), 600 s", &centred, 1),
        ("excited: the calibration's 90 s excitation", &excited, 3),
    ] {
        let from = if inputs.len() == excited.len() {
            &excited_start
        } else {
            &start
        };
        let (us, evaluations) = cost(from, inputs, repeats);
        println!(
            "| {case} | adaptive (DP5, ROS34PW2 resting in a stop) | {us:.2} | {evaluations:.2} |"
        );
        let rk4_inputs = &inputs[..inputs.len().min(3000)];
        let (us, _) = cost(&with_rk4(from), rk4_inputs, 1);
        println!("| {case} | reference RK4 (h = 0.49 ms) | {us:.1} | 84 |");
    }
    excited_causes(&excited_start, &excited);
    paper_arm_cost();
    if accuracy {
        println!(
            "\n| test | max angle error vs RK4 h/100, rad | RHS evaluations per step |\n|---|---|---|"
        );
        let default = PlantParameters::default();
        let valve = Plant::new(default.clone()).unwrap();
        let mut step = valve.holding_valve_inputs();
        step[3] = 7.0;
        step[1] = 4.0;
        let (error, evaluations) = max_error(&valve, &default, &vec![step; 200]);
        println!(
            "| valve step (axis 4 to 7 V, axis 2 to 4 V), 2 s | {error:.2e} | {evaluations:.1} |"
        );
        let stop_params = PlantParameters {
            initial_angles_rad: [11.0_f64, 33.0, 18.0, 95.0].map(f64::to_radians),
            ..default
        };
        let stop = Plant::new(stop_params.clone()).unwrap();
        let mut u = stop.holding_valve_inputs();
        u[2] = 10.0;
        u[3] = 10.0;
        let (error, evaluations) = max_error(&stop, &stop_params, &vec![u; 100]);
        println!(
            "| end-stop contact (axes 3-4 driven into the upper stops), 1 s | {error:.2e} | {evaluations:.1} |"
        );
        let resting_params = PlantParameters {
            initial_angles_rad: [43.0_f64, 33.0, 17.5, 79.0].map(f64::to_radians),
            ..PlantParameters::default()
        };
        let resting = Plant::new(resting_params.clone()).unwrap();
        let (error, evaluations) = max_error(&resting, &resting_params, &vec![[5.0; AXES]; 300]);
        println!(
            "| resting in an end stop (valves at 5 V, axis 1 into its upper stop), 3 s | {error:.2e} | {evaluations:.1} |"
        );
        let (error, evaluations) = max_error(&start, &demo, &trial);
        println!(
            "| demo's first trial, 30 s closed loop (inputs replayed) | {error:.2e} | {evaluations:.1} |"
        );
        let (error, evaluations) = max_error(&excited_start, &PlantParameters::default(), &excited);
        println!(
            "| the calibration's 90 s excitation (chirps, then steps; axis 1 in its upper stop from 10 s) | {error:.2e} | {evaluations:.1} |"
        );
    }
}

/// The `component.name` = value pairs of an SSP parameter set, read as plain text (enough for the
/// files `pamsim calibrate` writes: one `<ssv:Parameter name=...>` then its `value=...`).
fn ssv_values(path: &str) -> Vec<(String, f64)> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let quoted = |from: &str, key: &str| -> Option<String> {
        let start = from.find(key)? + key.len();
        Some(from[start..].split('"').next()?.to_string())
    };
    text.split("<ssv:Parameter ")
        .skip(1)
        .filter_map(|chunk| {
            let value = match quoted(chunk, "value=\"")?.as_str() {
                "true" => 1.0,
                "false" => 0.0,
                v => v.parse().ok()?,
            };
            Some((quoted(chunk, "name=\"")?, value))
        })
        .collect()
}

/// The paper-calibrated arm (`examples/calibrate/paper-arm.ssv`, its disturbances on) in closed loop
/// with the controller as `dist/rehab-ilc-paper.ssp` sets it (Table 9 gains as printed on axis 1):
/// what a calibration's runs cost per step, one disturbance group at a time.
fn paper_arm_cost() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/calibrate/paper-arm.ssv"
    );
    let values = ssv_values(path);
    println!(
        "\n| paper-calibrated arm, trial 1 in closed loop, with | CPU µs per 10 ms step | RHS evaluations per step | rejected steps per 10 ms |"
    );
    println!("|---|---|---|---|");
    for group in [
        "nothing (datasheet plant)",
        "valve.",
        "axis[",
        "spring.",
        "supply.",
        "drift.",
        "wearer.",
        "reset.",
        "everything",
    ] {
        let mut config = ControllerConfig::default();
        config.set("axis[1].kp", 0.055).unwrap();
        config.set("axis[1].ki", 0.003).unwrap();
        let mut controller = ArmController::new(config).unwrap();
        let mut params = PlantParameters {
            initial_angles_rad: controller.initial_angles_rad(),
            ..PlantParameters::default()
        };
        for (name, value) in &values {
            let Some(name) = name.strip_prefix("plant.") else {
                continue;
            };
            let wearer_scale = name.starts_with("axis[") && name.ends_with("wearer_torque_scale");
            let take = match group {
                "everything" => true,
                "wearer." => name.starts_with("wearer.") || wearer_scale,
                "axis[" => name.starts_with("axis[") && !wearer_scale,
                g => name.starts_with(g),
            };
            if take {
                params.set(name, *value).unwrap();
            }
        }
        let mut plant = Plant::new(params).unwrap();
        let steps = controller.path().len();
        let clock = cpu_time::ThreadTime::now();
        for _ in 0..steps {
            let u = controller
                .step(plant.outputs().joint_angle_rad, [0.0; AXES])
                .valve_u;
            plant.advance(u, STEP_S).unwrap();
        }
        let us = clock.elapsed().as_secs_f64() / steps as f64 * 1e6;
        let stats = plant.integrator_stats();
        println!(
            "| {group} | {us:.1} | {:.1} | {:.2} |",
            stats.evaluations as f64 / steps as f64,
            stats.rejected as f64 / steps as f64
        );
    }
}

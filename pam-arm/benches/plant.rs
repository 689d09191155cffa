//! Issue 12, item 1: CPU per 10 ms communication step of the plant, at rest and in the demo's closed loop,
//! with the default (adaptive) integrator and with the reference RK4 it replaced.
//!
//! * `rest`: the arm at rest, valves at `holding_valve_inputs()`, one `advance(u, 0.01)` per iteration.
//! * `closed loop`: the valve inputs of the demo's first trial (default robust ILC on rehabilitation
//!   trajectory 1, 3000 samples of 10 ms, recorded once in closed loop), replayed one step per iteration
//!   (the plant restarts from rest after the 3000th), `outputs()` read after each step as a master does.
//! * `resting in an end stop`: the valves centred at 5 V (as `pamsim run dist/pam_arm_plant.fmu`), axis 1
//!   started 2° below its upper stop and advanced 1.5 s until it rests in it, then one step per iteration
//!   (the Rosenbrock-W path of the integrator, README "Integrator").
//! * `excited`: the 90 s valve excitation of the calibration examples (`support/excitation.rs`, the shape
//!   of `examples/calibrate/make-synthetic-log`: chirps, then steps, axis 1 resting in its upper stop
//!   from about 10 s) replayed one step per iteration from the datasheet arm at rest (issue 19).
//! * `reference`: the same closed-loop replay with the fixed-step RK4 at its stability bound (the former
//!   integrator; the accuracy reference at h/100 is the same code with 100× more substeps).
//!
//! Issue 12 asks for CPU time, so the measurement is this thread's time on the CPU
//! (`CLOCK_THREAD_CPUTIME_ID` through the `cpu-time` crate): on a shared machine a wall clock also counts
//! the time other processes held the core.
use criterion::{Criterion, criterion_group, criterion_main};
use pam_arm::{AXES, Integrator, Plant, PlantParameters, SolverSettings};
use pam_control::{ArmController, ControllerConfig};
use std::hint::black_box;

#[path = "support/excitation.rs"]
mod excitation;
#[path = "support/thread_cpu.rs"]
mod thread_cpu;
use thread_cpu::ThreadCpuTime;

const STEP_S: f64 = 0.01;

/// The plant at the demo's start and the valve inputs of its first closed-loop trial.
fn recorded_first_trial() -> (Plant, Vec<[f64; AXES]>) {
    let mut controller = ArmController::new(ControllerConfig::default()).expect("default config");
    let params = PlantParameters {
        initial_angles_rad: controller.initial_angles_rad(),
        ..PlantParameters::default()
    };
    let start = Plant::new(params).expect("default parameters are valid");
    let mut plant = start.clone();
    let inputs = (0..controller.path().len())
        .map(|_| {
            let u = controller
                .step(plant.outputs().joint_angle_rad, [0.0; AXES])
                .valve_u;
            plant.advance(u, STEP_S).expect("finite inputs");
            u
        })
        .collect();
    (start, inputs)
}

fn with_reference_rk4(mut plant: Plant) -> Plant {
    plant
        .set_solver_settings(SolverSettings {
            integrator: Integrator::FixedRk4,
            ..SolverSettings::default()
        })
        .expect("valid settings");
    plant
}

/// One replayed step per iteration, restarting from `start` at the end of the recording.
fn replay_steps(
    c: &mut Criterion<ThreadCpuTime>,
    name: &str,
    start: &Plant,
    inputs: &[[f64; AXES]],
) {
    let mut plant = start.clone();
    let mut k = 0;
    c.bench_function(name, |b| {
        b.iter(|| {
            if k == inputs.len() {
                plant = start.clone();
                k = 0;
            }
            plant.advance(black_box(inputs[k]), STEP_S).expect("finite");
            k += 1;
            black_box(plant.outputs())
        })
    });
}

fn one_step(c: &mut Criterion<ThreadCpuTime>) {
    let rest = Plant::new(PlantParameters::default()).expect("default parameters are valid");
    let hold = rest.holding_valve_inputs();
    for (name, start) in [
        ("plant: one 10 ms step at rest (adaptive)", rest.clone()),
        (
            "plant: one 10 ms step at rest (reference RK4)",
            with_reference_rk4(rest.clone()),
        ),
    ] {
        let mut plant = start;
        c.bench_function(name, |b| {
            b.iter(|| {
                plant.advance(black_box(hold), STEP_S).expect("finite");
                black_box(plant.outputs())
            })
        });
    }
    let mut resting = Plant::new(PlantParameters {
        initial_angles_rad: [43.0_f64, 33.0, 17.5, 79.0].map(f64::to_radians),
        ..PlantParameters::default()
    })
    .expect("valid parameters");
    let centred = [5.0; AXES];
    for _ in 0..150 {
        resting.advance(centred, STEP_S).expect("finite");
    }
    assert!(resting.outputs().joint_angle_rad[0] > resting.parameters().angle_max_rad[0]);
    c.bench_function(
        "plant: one 10 ms step resting in an end stop (adaptive)",
        |b| {
            b.iter(|| {
                resting.advance(black_box(centred), STEP_S).expect("finite");
                black_box(resting.outputs())
            })
        },
    );
    let (start, inputs) = recorded_first_trial();
    replay_steps(
        c,
        "plant: one 10 ms step in the demo's closed loop (adaptive)",
        &start,
        &inputs,
    );
    replay_steps(
        c,
        "plant: one 10 ms step under the calibration's excitation (adaptive)",
        &Plant::new(PlantParameters::default()).expect("default parameters are valid"),
        &excitation::excitation(90.0, 11),
    );
    replay_steps(
        c,
        "plant: one 10 ms step in the demo's closed loop (reference RK4)",
        &with_reference_rk4(start.clone()),
        &inputs,
    );
}

criterion_group! {
    name = benches;
    config = Criterion::default().with_measurement(ThreadCpuTime);
    targets = one_step
}
criterion_main!(benches);

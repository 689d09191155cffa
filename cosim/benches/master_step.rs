//! The master's own cost per FMU per step, on trivial C FMUs: a ring of 10 (one integrator, y = x,
//! ẋ = u, which has no direct feedthrough and so breaks the loop, and 9 gains, y = k u),
//! 1000 Jacobi steps per iteration (and the same with Gauss-Seidel). Setup (extracting, loading,
//! instantiating) and tear-down (dlclose, removing the extracted folders) are outside the
//! measurement: each iteration is the run's own `wall_time`: initialisation, the steps, recording
//! every output each step, and fmi2Terminate.
//!
//!     cargo bench -p cosim --bench master_step
//!
//! Throughput is reported in FMU-steps: time per element = cost per FMU per step. `Fmi3/...` is
//! the same ring of FMI 3.0 FMUs (tests/c/ring3.c: the same models, values and arithmetic per
//! call), the FMI 3.0 path of the engine against the FMI 2.0 one.

use cosim::algorithms::{AlgorithmKind, RunOptions, Simulation};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use ssp::{SspWriter, SystemFile};

#[path = "../../pamsim/tests/integration/support.rs"]
#[allow(dead_code)]
mod support;

const FMUS: usize = 10;
const STEPS: u64 = 1000;

fn ring(suffix: &str) -> std::path::PathBuf {
    // A ring of gains alone is an algebraic loop, which the master refuses (issue 10): the
    // integrator in it is what a real loop has, a state between output and input.
    let gain = support::test_fmu(&format!("gain{suffix}"));
    let integrator = support::test_fmu(&format!("integrator{suffix}"));
    let mut writer = SspWriter::new("ring");
    let names: Vec<String> = (0..FMUS)
        .map(|i| match i {
            0 => "integrator".to_string(),
            _ => format!("gain{i}"),
        })
        .collect();
    for name in &names {
        let fmu = if name == "integrator" {
            &integrator
        } else {
            &gain
        };
        writer.add_fmu(name, fmu).unwrap();
    }
    for i in 0..FMUS {
        writer
            .connect(&names[i], "y", &names[(i + 1) % FMUS], "u")
            .unwrap();
    }
    let path = support::out_dir().join(format!("bench-ring{suffix}.ssp"));
    writer.write(&path).unwrap();
    path
}

fn master_step(c: &mut Criterion) {
    let mut group = c.benchmark_group("master_step");
    group.sample_size(20);
    group.throughput(Throughput::Elements(FMUS as u64 * STEPS));
    let systems = [("", "Fmi2"), ("3", "Fmi3")]
        .map(|(suffix, standard)| (standard, SystemFile::open(ring(suffix)).unwrap()));
    let runs = [AlgorithmKind::Jacobi, AlgorithmKind::GaussSeidel]
        .into_iter()
        .flat_map(|a| systems.iter().map(move |s| (a, s)));
    for (algorithm, (standard, file)) in runs {
        let options = RunOptions {
            algorithm,
            start_time: Some(0.0),
            stop_time: Some(STEPS as f64 * 1e-3 - 1e-7),
            step_size: Some(1e-3),
            ..RunOptions::default()
        };
        // FMI 2.0 keeps the names of before (`Jacobi/...`), FMI 3.0 is `Fmi3/Jacobi/...`.
        let prefix = if *standard == "Fmi3" { "Fmi3/" } else { "" };
        group.bench_function(
            format!("{prefix}{algorithm:?}/{FMUS}_fmus_x_{STEPS}_steps"),
            |b| {
                // The time the run itself reports (initialisation, steps, recording, fmi2Terminate):
                // creating the Simulation (extraction, dlopen, instantiation) and dropping its FMUs
                // (dlclose, removing the extracted folders) stay outside the measurement.
                b.iter_custom(|iterations| {
                    let mut total = std::time::Duration::ZERO;
                    for _ in 0..iterations {
                        let simulation = Simulation::new(file, options.clone()).unwrap();
                        let outcome = std::hint::black_box(simulation.run());
                        total += outcome.wall_time;
                    }
                    total
                })
            },
        );
    }
    group.finish();
}

criterion_group!(benches, master_step);
criterion_main!(benches);

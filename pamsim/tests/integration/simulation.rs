//! `Simulation` driven by a library user: the verbs, observers, and the in-memory helpers.

use cosim::Error;
use cosim::algorithms::AlgorithmKind;
use cosim::simulation::{MemoryRecorder, Observer, RunOptions, Simulation, run_system_columns};
use ssp::SystemFile;

use crate::algorithms::loop_system;

fn options(algorithm: AlgorithmKind) -> RunOptions {
    RunOptions {
        algorithm,
        stop_time: Some(1.0),
        step_size: Some(0.01),
        ..RunOptions::default()
    }
}

#[test]
fn step_until_in_parts_and_after_reset_equals_one_run() {
    let path = loop_system("simulation-verbs");
    for algorithm in [AlgorithmKind::Jacobi, AlgorithmKind::GaussSeidel] {
        let file = SystemFile::open(&path).unwrap();
        let whole = Simulation::new(&file, options(algorithm)).unwrap().run();
        let mut simulation = Simulation::new(&file, options(algorithm)).unwrap();
        assert!(
            matches!(simulation.step(), Err(Error::Usage(_))),
            "step before initialize"
        );
        for _ in 0..2 {
            let mut recorder = MemoryRecorder::all();
            simulation.initialize().unwrap();
            for until in [0.25, 0.5, 2.0] {
                simulation
                    .step_until(until, &mut [&mut recorder as &mut dyn Observer])
                    .unwrap();
            }
            simulation.record_last(&mut [&mut recorder]).unwrap();
            assert_eq!(recorder.results(), &whole.results, "{algorithm:?}");
            assert_eq!(simulation.time(), whole.results.last_time().unwrap());
            simulation.terminate().unwrap();
            simulation.reset().unwrap();
        }
    }
}

#[test]
fn one_step_at_a_time_reads_values_by_name() {
    let file = SystemFile::open(loop_system("simulation-step")).unwrap();
    let mut simulation = Simulation::new(&file, options(AlgorithmKind::GaussSeidel)).unwrap();
    simulation.initialize().unwrap();
    assert_eq!(simulation.value("integrator.y"), Some(1.0));
    for _ in 0..10 {
        simulation.step().unwrap();
    }
    // y' = -y by explicit Euler, h = 0.01.
    let y = simulation.value("integrator.y").unwrap();
    assert!((y - 0.99f64.powi(10)).abs() < 1e-12, "{y}");
    assert!((simulation.time() - 0.1).abs() < 1e-15);
    assert_eq!(simulation.value("no.such"), None);
}

#[test]
fn run_system_columns_keeps_only_the_columns_asked_for() {
    let path = loop_system("simulation-columns");
    let mut options = options(AlgorithmKind::Jacobi);
    options.parameters.push(("gain.k".into(), "-2".into()));
    let run = run_system_columns(&path, options.clone(), &["integrator.y"]).unwrap();
    assert_eq!(run.results.names, vec!["integrator.y".to_string()]);
    let all = cosim::run_system(&path, options.clone()).unwrap();
    assert_eq!(
        run.results.column("integrator.y"),
        all.results.column("integrator.y")
    );
    let error = run_system_columns(&path, options, &["integrator.nope"]).unwrap_err();
    assert!(error.to_string().contains("integrator.nope"), "{error}");
}

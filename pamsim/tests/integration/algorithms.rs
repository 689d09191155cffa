//! Jacobi and Gauss-Seidel on two C FMUs with a known answer: an integrator y' = u (explicit Euler)
//! whose input is fed back through a gain k = -1, so x' = -x.

use cosim::algorithms::{AlgorithmKind, RunOptions, Simulation, Stop};
use ssp::{SspWriter, SystemFile};

use crate::support::{out_dir, test_fmu};

pub fn loop_system(name: &str) -> std::path::PathBuf {
    // Tests run in parallel: each call writes its own file.
    static COUNTER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let serial = COUNTER.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
    let path = out_dir().join(format!("{name}-{}-{serial}.ssp", std::process::id()));
    let mut writer = SspWriter::new(name);
    writer
        .add_fmu("integrator", &test_fmu("integrator"))
        .unwrap();
    writer.add_fmu("gain", &test_fmu("gain")).unwrap();
    writer.connect("integrator", "y", "gain", "u").unwrap();
    writer.connect("gain", "y", "integrator", "u").unwrap();
    writer.set_parameter("gain.k", "-1").unwrap();
    writer.set_parameter("integrator.x0", "1").unwrap();
    writer.experiment.stop_time = Some(1.0);
    writer.experiment.step_size = Some(0.1);
    writer.write(&path).unwrap();
    path
}

fn run(algorithm: AlgorithmKind) -> (Vec<f64>, Vec<f64>) {
    let file = SystemFile::open(loop_system(&format!("loop-{algorithm:?}"))).unwrap();
    let simulation = Simulation::new(
        &file,
        RunOptions {
            algorithm,
            ..RunOptions::default()
        },
    )
    .unwrap();
    if algorithm == AlgorithmKind::GaussSeidel {
        assert_eq!(
            simulation.step_order(),
            vec!["integrator", "gain"],
            "the integrator has no direct feedthrough"
        );
    }
    let outcome = simulation.run();
    assert!(matches!(outcome.stop, Stop::Finished), "{:?}", outcome.stop);
    (
        outcome.results.time(),
        outcome.results.column("integrator.y").unwrap(),
    )
}

#[test]
fn gauss_seidel_gives_explicit_euler_exactly() {
    let (time, x) = run(AlgorithmKind::GaussSeidel);
    assert_eq!(x.len(), 11);
    for (k, value) in x.iter().enumerate() {
        let expected = 0.9f64.powi(k as i32);
        assert!(
            (value - expected).abs() < 1e-12,
            "step {k}: {value} vs {expected}"
        );
    }
    assert!((time[10] - 1.0).abs() < 1e-12);
}

#[test]
fn jacobi_follows_fmpy_recurrence_with_one_step_delay_per_component() {
    let (_, x) = run(AlgorithmKind::Jacobi);
    // Connections start at 0; at step k the integrator gets the gain's output of step k-1, which saw
    // the integrator's output of step k-2 (0 before the first step).
    let h = 0.1;
    let mut expected = vec![1.0];
    let mut integrator_slot = 0.0; // value on the wire integrator.y -> gain.u
    let mut gain_slot = 0.0; // value on the wire gain.y -> integrator.u
    let mut state = 1.0;
    for _ in 0..10 {
        let new_state = state + h * gain_slot;
        let new_gain = -integrator_slot;
        state = new_state;
        integrator_slot = state;
        gain_slot = new_gain;
        expected.push(state);
    }
    for (k, (value, expected)) in x.iter().zip(&expected).enumerate() {
        assert!(
            (value - expected).abs() < 1e-12,
            "step {k}: {value} vs {expected}"
        );
    }
}

#[test]
fn gauss_seidel_is_closer_to_the_exact_solution_than_jacobi() {
    let (time, gauss_seidel) = run(AlgorithmKind::GaussSeidel);
    let (_, jacobi) = run(AlgorithmKind::Jacobi);
    let error = |x: &[f64]| {
        x.iter()
            .zip(&time)
            .map(|(v, t)| (v - (-t).exp()).abs())
            .fold(0.0, f64::max)
    };
    assert!(
        error(&gauss_seidel) < error(&jacobi),
        "{} vs {}",
        error(&gauss_seidel),
        error(&jacobi)
    );
}

#[test]
fn inputs_from_csv_and_decimation() {
    let csv = out_dir().join("gain-input.csv");
    std::fs::write(&csv, "time,gain.u\n0,0\n1,10\n").unwrap();
    let file = SystemFile::from_fmu(test_fmu("gain")).unwrap();
    let options = RunOptions {
        stop_time: Some(1.0),
        step_size: Some(0.1),
        algorithm: AlgorithmKind::GaussSeidel,
        decimation: 5,
        inputs: Some(cosim::results::InputTable::read(&csv).unwrap()),
        parameters: vec![("gain.k".into(), "2".into())],
        ..RunOptions::default()
    };
    let outcome = Simulation::new(&file, options).unwrap().run();
    let time = outcome.results.time();
    assert_eq!(time.len(), 3, "{time:?}");
    let y = outcome.results.column("gain.y").unwrap();
    // At the step from t = 0.4 the input is 4 (interpolated), y = 2 * 4 after it (row t = 0.5).
    assert!((y[1] - 8.0).abs() < 1e-9, "{y:?}");
}

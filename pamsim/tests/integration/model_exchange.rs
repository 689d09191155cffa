//! Model Exchange components (tests/c/me_fmu.c) integrated by the importer: in an SSP beside a
//! Co-Simulation FMU, with time events, state resets and terminateSimulation. The comparison with
//! FMPy's CVode runs is tests/python/test_pamsim_model_exchange.py.

use cosim::algorithms::{AlgorithmKind, RunOptions, Simulation, Stop};
use fmi_import::{Fmu, MeSettings, Mode};
use ssp::{SspWriter, SystemFile};

use crate::support::{out_dir, test_fmu};

fn run(path: &std::path::Path, options: RunOptions) -> cosim::simulation::RunResult {
    let file = SystemFile::open_any(path).unwrap();
    Simulation::new(&file, options).unwrap().run()
}

#[test]
fn a_model_exchange_ball_drives_a_co_simulation_gain_in_an_ssp() {
    let path = out_dir().join(format!("ball-gain-{}.ssp", std::process::id()));
    let mut writer = SspWriter::new("ball_gain");
    writer.add_fmu("ball", &test_fmu("bouncingball")).unwrap();
    writer.add_fmu("gain", &test_fmu("gain")).unwrap();
    writer.connect("ball", "h", "gain", "u").unwrap();
    writer.set_parameter("gain.k", "-2").unwrap();
    writer.experiment.stop_time = Some(3.0);
    writer.experiment.step_size = Some(0.01);
    writer.write(&path).unwrap();
    let outcome = run(
        &path,
        RunOptions {
            algorithm: AlgorithmKind::GaussSeidel,
            ..RunOptions::default()
        },
    );
    assert!(matches!(outcome.stop, Stop::Finished), "{:?}", outcome.stop);
    let time = outcome.results.time();
    let h = outcome.results.column("ball.h").unwrap();
    let y = outcome.results.column("gain.y").unwrap();
    assert_eq!(time.len(), 301);
    for k in 0..time.len() {
        assert_eq!(
            y[k],
            -2.0 * h[k],
            "gain sees the ball's height at t = {}",
            time[k]
        );
        assert!(
            h[k] >= 0.0,
            "the ball stays above the floor: h = {} at {}",
            h[k],
            time[k]
        );
    }
    // Free fall until the first bounce at sqrt(2/g) = 0.4515 s: h = 1 - g t²/2 (exact for the
    // 5th-order solver), then up again.
    let g = 9.81;
    for k in 0..=45 {
        let expected = 1.0 - 0.5 * g * time[k] * time[k];
        assert!(
            (h[k] - expected).abs() < 1e-9,
            "t = {}: {} vs {expected}",
            time[k],
            h[k]
        );
    }
    assert!(h[46] > h[45], "bounced: {} after {}", h[46], h[45]);
    assert_eq!(*h.last().unwrap(), 0.0, "at rest at the end");
}

#[test]
fn time_events_reset_the_state_and_terminate_simulation_ends_the_run_normally() {
    let fmu = test_fmu("timer");
    let outcome = run(&fmu, RunOptions::default());
    assert!(matches!(outcome.stop, Stop::Finished), "{:?}", outcome.stop);
    let time = outcome.results.time();
    let ticks = outcome.results.column("timer.ticks").unwrap();
    let x = outcome.results.column("timer.x").unwrap();
    // A tick every 0.25 s resets x (x' = 1) to 0: x is the time since the last tick.
    for k in 0..time.len() {
        let since = time[k] - 0.25 * ticks[k];
        assert!(
            (x[k] - since).abs() < 1e-9,
            "t = {}: x {} ticks {}",
            time[k],
            x[k],
            ticks[k]
        );
        assert_eq!(ticks[k], (time[k] / 0.25).floor(), "t = {}", time[k]);
    }
    let ended = run(
        &fmu,
        RunOptions {
            parameters: vec![("timer.limit".into(), "2".into())],
            ..RunOptions::default()
        },
    );
    match ended.stop {
        Stop::Ended { component, time } => {
            assert_eq!((component.as_str(), time), ("timer", 0.5));
        }
        other => panic!("expected the FMU to end the run, got {other:?}"),
    }
    // The row of the end: two ticks, x reset.
    let time = ended.results.time();
    assert_eq!(*time.last().unwrap(), 0.5, "{time:?}");
    assert_eq!(
        *ended.results.column("timer.ticks").unwrap().last().unwrap(),
        2.0
    );
}

#[test]
fn bad_settings_and_interfaces_are_refused_naming_them() {
    let fmu = Fmu::open(test_fmu("vanderpol")).unwrap();
    let bad = MeSettings {
        tolerance: 0.0,
        ..MeSettings::default()
    };
    let error = fmu
        .instantiate_as("v", false, Mode::ModelExchange, &bad)
        .unwrap_err();
    assert!(
        error
            .to_string()
            .contains("--tolerance must be in (0, 1), got 0"),
        "{error}"
    );
    let error = fmu
        .instantiate_as("v", false, Mode::CoSimulation, &MeSettings::default())
        .unwrap_err();
    assert!(
        error.to_string().contains("does not support Co-Simulation"),
        "{error}"
    );
}

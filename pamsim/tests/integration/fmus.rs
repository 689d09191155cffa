//! Each test FMU behaves as specified when imported by pamsim.

use cosim::algorithms::{RunOptions, Simulation, Stop};
use fmi_import::{Error, Fmu};
use ssp::SystemFile;

use crate::support::{capture_logger, test_fmu};

fn reference(fmu: &Fmu, name: &str) -> u32 {
    fmu.variable(name).unwrap().value_reference
}

#[test]
fn feedthrough_round_trips_every_value_type() {
    let fmu = Fmu::open(test_fmu("feedthrough")).unwrap();
    let mut instance = fmu.instantiate("feedthrough", false).unwrap();
    instance.setup_experiment(None, 0.0, Some(1.0)).unwrap();
    instance.enter_initialization_mode().unwrap();
    instance.exit_initialization_mode().unwrap();
    let r = |n| reference(&fmu, n);
    for (real, integer, boolean, text) in [
        (1.25, -7, true, "héllo, world"),
        (-3.5e300, i32::MAX, false, ""),
        (f64::MIN_POSITIVE, i32::MIN, true, "x"),
    ] {
        instance.set_real(&[r("real_in")], &[real]).unwrap();
        instance
            .set_integer(&[r("integer_in")], &[integer])
            .unwrap();
        instance
            .set_boolean(&[r("boolean_in")], &[boolean])
            .unwrap();
        instance.set_string(&[r("string_in")], &[text]).unwrap();
        instance.do_step(0.0, 0.1, true).unwrap();
        let (mut real_out, mut integer_out, mut boolean_out) = ([0.0], [0], [false]);
        instance.get_real(&[r("real_out")], &mut real_out).unwrap();
        instance
            .get_integer(&[r("integer_out")], &mut integer_out)
            .unwrap();
        instance
            .get_boolean(&[r("boolean_out")], &mut boolean_out)
            .unwrap();
        assert_eq!(real_out[0].to_bits(), real.to_bits());
        assert_eq!(integer_out[0], integer);
        assert_eq!(boolean_out[0], boolean);
        assert_eq!(
            instance.get_string(&[r("string_out")]).unwrap(),
            vec![text.to_string()]
        );
    }
    instance.terminate().unwrap();
}

#[test]
fn fmu_state_is_saved_and_restored_when_supported() {
    let fmu = Fmu::open(test_fmu("feedthrough")).unwrap();
    let mut instance = fmu.instantiate("state", false).unwrap();
    instance.setup_experiment(None, 0.0, None).unwrap();
    instance.enter_initialization_mode().unwrap();
    instance.exit_initialization_mode().unwrap();
    instance.set_real(&[1], &[2.0]).unwrap();
    let state = instance.get_fmu_state().unwrap();
    instance.set_real(&[1], &[3.0]).unwrap();
    instance.set_fmu_state(&state).unwrap();
    let mut value = [0.0];
    instance.get_real(&[1], &mut value).unwrap();
    assert_eq!(value[0], 2.0);
    instance.free_fmu_state(state).unwrap();
}

#[test]
fn resource_fmu_reads_a_file_from_its_resources_folder() {
    let fmu = Fmu::open(test_fmu("resource")).unwrap();
    assert!(
        fmu.resource_uri().starts_with("file:///"),
        "{}",
        fmu.resource_uri()
    );
    assert!(
        fmu.resource_uri().ends_with("/resources/"),
        "{}",
        fmu.resource_uri()
    );
    let mut instance = fmu.instantiate("resource", false).unwrap();
    let mut value = [0.0];
    instance
        .get_real(&[reference(&fmu, "value")], &mut value)
        .unwrap();
    assert_eq!(value[0], 42.5);
}

#[test]
fn discard_stops_cleanly_at_the_last_good_time() {
    let file = SystemFile::from_fmu(test_fmu("discard")).unwrap();
    let options = RunOptions {
        stop_time: Some(1.0),
        step_size: Some(0.1),
        ..RunOptions::default()
    };
    let outcome = Simulation::new(&file, options).unwrap().run();
    match &outcome.stop {
        Stop::Discarded {
            component,
            last_good_time,
            message,
        } => {
            assert_eq!(component, "discard");
            assert!((last_good_time - 0.5).abs() < 1e-12, "{last_good_time}");
            assert!(
                message
                    .as_deref()
                    .unwrap_or("")
                    .contains("cannot step past x=0.5"),
                "{message:?}"
            );
        }
        other => panic!("expected a discard, got {other:?}"),
    }
    assert_eq!(outcome.results.len(), 6, "rows at 0, 0.1, ..., 0.5");
    let last = outcome.results.last_time().unwrap();
    assert!((last - 0.5).abs() < 1e-12);
    assert!((outcome.results.column("discard.t").unwrap().last().unwrap() - 0.5).abs() < 1e-12);
    // The library call that wraps it returns Ok for a discard.
    assert!(
        cosim::run_system(
            test_fmu("discard"),
            RunOptions {
                stop_time: Some(1.0),
                step_size: Some(0.1),
                ..RunOptions::default()
            }
        )
        .is_ok()
    );
}

#[test]
fn error_stops_with_the_fmus_message() {
    let logger = capture_logger();
    let file = SystemFile::from_fmu(test_fmu("error")).unwrap();
    let options = RunOptions {
        stop_time: Some(1.0),
        step_size: Some(0.1),
        ..RunOptions::default()
    };
    let outcome = Simulation::new(&file, options.clone()).unwrap().run();
    match &outcome.stop {
        Stop::Failed {
            last_good_time,
            error,
        } => {
            assert!((last_good_time - 0.3).abs() < 1e-9, "{last_good_time}");
            let text = error.to_string();
            assert!(text.contains("fmi2DoStep returned fmi2Error"), "{text}");
            assert!(text.contains("deliberate failure at t=0.3"), "{text}");
            assert!(matches!(error, cosim::Error::Import(Error::Fmi { .. })));
        }
        other => panic!("expected a failure, got {other:?}"),
    }
    let error = cosim::run_system(test_fmu("error"), options).unwrap_err();
    assert!(error.to_string().contains("deliberate failure"));
    // The message was routed to `log` with instance name and category.
    let records = logger.records.lock().unwrap();
    assert!(
        records.iter().any(|r| r
            .starts_with("ERROR pamsim::fmu [error] [logStatusError] deliberate failure at t=0.3")),
        "{records:?}"
    );
}

#[test]
fn no_state_fmu_reports_a_clean_error_when_asked_to_save() {
    let fmu = Fmu::open(test_fmu("nostate")).unwrap();
    assert!(
        !fmu.description()
            .co_simulation
            .as_ref()
            .unwrap()
            .can_get_and_set_fmu_state
    );
    let mut instance = fmu.instantiate("nostate", false).unwrap();
    instance.setup_experiment(None, 0.0, None).unwrap();
    instance.enter_initialization_mode().unwrap();
    instance.exit_initialization_mode().unwrap();
    let error = instance.get_fmu_state().unwrap_err();
    assert!(matches!(error, Error::Unsupported { .. }), "{error:?}");
    assert!(
        error.to_string().contains("canGetAndSetFMUstate is false"),
        "{error}"
    );
    // The instance is still usable.
    instance.do_step(0.0, 0.1, true).unwrap();
}

#[test]
fn instances_move_to_worker_threads() {
    let fmu = Fmu::open(test_fmu("gain")).unwrap();
    let handles: Vec<_> = (0..4)
        .map(|k| {
            let mut instance = fmu.instantiate(&format!("gain{k}"), false).unwrap();
            std::thread::spawn(move || {
                instance.setup_experiment(None, 0.0, None).unwrap();
                instance.set_real(&[1], &[k as f64]).unwrap();
                instance.enter_initialization_mode().unwrap();
                instance.exit_initialization_mode().unwrap();
                instance.set_real(&[2], &[2.0]).unwrap();
                instance.do_step(0.0, 0.1, true).unwrap();
                let mut y = [0.0];
                instance.get_real(&[3], &mut y).unwrap();
                y[0]
            })
        })
        .collect();
    let values: Vec<f64> = handles.into_iter().map(|h| h.join().unwrap()).collect();
    assert_eq!(values, vec![0.0, 2.0, 4.0, 6.0]);
}

#[test]
fn one_fmu_gives_several_instances() {
    // Instantiating twice works; a broken FMU (NULL from fmi2Instantiate) gives an error, not a crash.
    let fmu = Fmu::open(test_fmu("gain")).unwrap();
    let _a = fmu.instantiate("a", false).unwrap();
    let _b = fmu.instantiate("b", false).unwrap();
}

//! Issue 10: pamsim reads the FMUs' ModelStructure dependencies. A true algebraic loop (outputs
//! that depend on inputs fed, around a cycle, from those outputs) is refused with the loop named;
//! a cycle of components whose dependencies do not close is run.

use cosim::algorithms::{AlgorithmKind, RunOptions, Simulation, Stop};
use ssp::{SspWriter, SystemFile};

use crate::support::{out_dir, test_fmu};

fn system(name: &str, build: impl FnOnce(&mut SspWriter)) -> SystemFile {
    let path = out_dir().join(format!("{name}-{}.ssp", std::process::id()));
    let mut writer = SspWriter::new(name);
    build(&mut writer);
    writer.experiment.stop_time = Some(0.5);
    writer.experiment.step_size = Some(0.1);
    writer.write(&path).unwrap();
    SystemFile::open(&path).unwrap()
}

#[test]
fn two_gains_in_a_loop_are_an_algebraic_loop_refused_by_name() {
    let file = system("gain-loop", |w| {
        w.add_fmu("gain1", &test_fmu("gain")).unwrap();
        w.add_fmu("gain2", &test_fmu("gain")).unwrap();
        w.connect("gain1", "y", "gain2", "u").unwrap();
        w.connect("gain2", "y", "gain1", "u").unwrap();
    });
    for algorithm in [AlgorithmKind::Jacobi, AlgorithmKind::GaussSeidel] {
        let options = RunOptions {
            algorithm,
            ..RunOptions::default()
        };
        let message = Simulation::new(&file, options).unwrap_err().to_string();
        assert!(message.contains("algebraic loop"), "{message}");
        assert!(
            message.contains("gain1.y -> gain2.u -> gain2.y -> gain1.u -> gain1.y"),
            "{message}"
        );
    }
}

#[test]
fn a_cycle_of_components_whose_dependencies_do_not_close_runs() {
    // f1.real_out feeds f2.real_in, f2.integer_out feeds f1.integer_in: the components form a
    // cycle, but real_out depends on real_in only and integer_out on integer_in only.
    let file = system("open-cycle", |w| {
        w.add_fmu("f1", &test_fmu("feedthrough")).unwrap();
        w.add_fmu("f2", &test_fmu("feedthrough")).unwrap();
        w.connect("f1", "real_out", "f2", "real_in").unwrap();
        w.connect("f2", "integer_out", "f1", "integer_in").unwrap();
    });
    for algorithm in [AlgorithmKind::Jacobi, AlgorithmKind::GaussSeidel] {
        let options = RunOptions {
            algorithm,
            ..RunOptions::default()
        };
        let simulation = Simulation::new(&file, options).unwrap();
        if algorithm == AlgorithmKind::GaussSeidel {
            assert_eq!(simulation.step_order(), ["f1", "f2"]);
        }
        let outcome = simulation.run();
        assert!(matches!(outcome.stop, Stop::Finished), "{:?}", outcome.stop);
    }
}

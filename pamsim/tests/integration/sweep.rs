//! A sweep returns exactly the results of the same runs made one by one.

use cosim::algorithms::{RunOptions, Simulation};
use cosim::sweep::{SweepParameter, run_sweep};
use ssp::SystemFile;

use crate::algorithms::loop_system;

#[test]
fn sweep_over_three_gains_equals_three_single_runs() {
    let path = loop_system("sweep");
    let base = RunOptions {
        stop_time: Some(2.0),
        step_size: Some(0.01),
        ..RunOptions::default()
    };
    let dimension = SweepParameter::parse("gain.k=-0.5,-1,-2").unwrap();
    let swept = run_sweep(&path, &base, &[dimension], 0);
    assert_eq!(swept.len(), 3);
    for ((combination, outcome), k) in swept.into_iter().zip(["-0.5", "-1", "-2"]) {
        assert_eq!(combination, vec![("gain.k".to_string(), k.to_string())]);
        let mut options = base.clone();
        options.parameters.push(("gain.k".into(), k.into()));
        let single = Simulation::new(&SystemFile::open(&path).unwrap(), options)
            .unwrap()
            .run();
        let outcome = outcome.unwrap();
        assert_eq!(outcome.results, single.results, "k = {k}");
        assert_eq!(outcome.results.len(), 201);
    }
}

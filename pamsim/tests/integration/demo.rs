//! The project's own FMUs (dist/pam_arm_plant.fmu + dist/pam_arm_controller.fmu) in the demo system
//! dist/rehab-ilc.ssp (scripts/make-systems): learning under Gauss-Seidel, sweeps, the CLI's table,
//! CSV and plots. Skipped, with a message, when dist/ has not been built (scripts/build-fmus).
//! Stop times are shortened (2 or 3 trials of 30 s) to keep each test fast.

use std::path::PathBuf;
use std::process::Command;

use cosim::algorithms::{AlgorithmKind, RunOptions, Simulation, Stop};
use cosim::sweep::{SweepParameter, run_sweep};
use ssp::{SspWriter, SystemFile};

use crate::support::out_dir;

fn dist() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("dist")
}

/// dist/rehab-ilc.ssp, or the same system written from dist/'s FMUs when only those exist; `None`
/// (the test is skipped) without the FMUs.
fn demo_system(test: &str) -> Option<PathBuf> {
    let ssp = dist().join("rehab-ilc.ssp");
    if ssp.is_file() {
        return Some(ssp);
    }
    let (plant, controller) = (
        dist().join("pam_arm_plant.fmu"),
        dist().join("pam_arm_controller.fmu"),
    );
    if !plant.is_file() || !controller.is_file() {
        eprintln!(
            "SKIPPED {test}: dist/rehab-ilc.ssp and dist/pam_arm_*.fmu not built (run scripts/build-fmus)"
        );
        return None;
    }
    let path = out_dir().join(format!("rehab-ilc-{test}-{}.ssp", std::process::id()));
    let mut writer = SspWriter::new("rehab-ilc");
    writer.add_fmu("plant", &plant).unwrap();
    writer.add_fmu("controller", &controller).unwrap();
    writer.connect_by_name("controller", "plant").unwrap();
    for (name, value) in [
        ("controller.mode", "3"),
        ("controller.trajectory", "3"),
        ("controller.sample_period", "0.01"),
        ("controller.ilc.max_trials", "20"),
    ] {
        writer.set_parameter(name, value).unwrap();
    }
    writer.experiment.stop_time = Some(600.0);
    writer.experiment.step_size = Some(0.01);
    writer.write(&path).unwrap();
    Some(path)
}

#[test]
fn gauss_seidel_run_of_the_demo_learns() {
    let Some(path) = demo_system("gauss_seidel_learns") else {
        return;
    };
    let options = RunOptions {
        algorithm: AlgorithmKind::GaussSeidel,
        stop_time: Some(90.0),
        step_size: Some(0.01),
        ..RunOptions::default()
    };
    let simulation = Simulation::new(&SystemFile::open(&path).unwrap(), options).unwrap();
    assert_eq!(
        simulation.step_order(),
        vec!["plant", "controller"],
        "the plant has no direct feedthrough"
    );
    let outcome = simulation.run();
    assert!(matches!(outcome.stop, Stop::Finished), "{:?}", outcome.stop);
    assert_eq!(outcome.steps, 9000);
    let ilc = outcome.ilc.expect("the controller is recognised as ILC");
    assert_eq!(ilc.unit, "deg");
    assert_eq!(ilc.axes, ["rmse[1]", "rmse[2]", "rmse[3]", "rmse[4]"]);
    let trials: Vec<i32> = ilc.trials.iter().map(|(t, _)| *t).collect();
    assert_eq!(trials, [1, 2, 3], "{}", ilc.table());
    let (first, third) = (&ilc.trials[0].1, &ilc.trials[2].1);
    for axis in 0..4 {
        assert!(
            third[axis] < first[axis],
            "axis {}: RMSE trial 3 {} deg >= trial 1 {} deg\n{}",
            axis + 1,
            third[axis],
            first[axis],
            ilc.table()
        );
        assert!(
            first[axis] > 0.0 && first[axis] < 10.0,
            "trial 1 RMSE of axis {} is {} deg",
            axis + 1,
            first[axis]
        );
    }
}

#[test]
fn sweep_over_three_learning_rates_equals_three_single_runs() {
    let Some(path) = demo_system("sweep_learning_rates") else {
        return;
    };
    let base = RunOptions {
        stop_time: Some(60.0),
        step_size: Some(0.01),
        ..RunOptions::default()
    };
    let rates = ["0.05", "0.1", "0.2"];
    let dimension = SweepParameter::parse("controller.axis[4].learning_rate=0.05,0.1,0.2").unwrap();
    let swept = run_sweep(&path, &base, &[dimension], 0);
    assert_eq!(swept.len(), 3);
    let mut second_trial = Vec::new();
    for ((combination, outcome), rate) in swept.into_iter().zip(rates) {
        assert_eq!(
            combination,
            vec![(
                "controller.axis[4].learning_rate".to_string(),
                rate.to_string()
            )]
        );
        let mut options = base.clone();
        options
            .parameters
            .push(("controller.axis[4].learning_rate".into(), rate.into()));
        let single = Simulation::new(&SystemFile::open(&path).unwrap(), options)
            .unwrap()
            .run();
        let outcome = outcome.unwrap();
        assert!(matches!(outcome.stop, Stop::Finished), "{:?}", outcome.stop);
        assert_eq!(
            outcome.results.len(),
            6001,
            "60 s at 0.01 s on start + n h: 6000 steps + the start row (issue 20 finding 6)"
        );
        assert_eq!(
            outcome.results, single.results,
            "learning rate {rate}: sweep and single run differ"
        );
        assert_eq!(outcome.ilc, single.ilc);
        second_trial.push(outcome.ilc.unwrap().trials[1].1[3]);
    }
    assert!(
        second_trial[0] != second_trial[1] && second_trial[1] != second_trial[2],
        "the learning rate reached the controller: {second_trial:?}"
    );
}

#[test]
fn cli_run_of_the_demo_prints_the_rmse_table_and_writes_csv_and_plots() {
    let Some(path) = demo_system("cli_run") else {
        return;
    };
    let dir = out_dir().join(format!("demo-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (csv, png) = (dir.join("rehab.csv"), dir.join("rehab.png"));
    let output = Command::new(env!("CARGO_BIN_EXE_pamsim"))
        .arg("run")
        .arg(&path)
        .args(["--stop-time", "60", "--no-progress", "--out"])
        .arg(&csv)
        .arg("--plot")
        .arg(&png)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert_eq!(
        output.status.code(),
        Some(0),
        "{stdout}\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(
        stdout.contains("RMSE per axis per trial (controller; deg):"),
        "{stdout}"
    );
    let rows: Vec<&str> = stdout
        .lines()
        .filter(|l| {
            l.trim_start().starts_with(|c: char| c.is_ascii_digit()) && !l.contains("steps")
        })
        .collect();
    assert_eq!(rows.len(), 2, "two finished trials in 60 s:\n{stdout}");
    assert!(stdout.contains("6000 steps"), "{stdout}");
    let header = std::fs::read_to_string(&csv)
        .unwrap()
        .lines()
        .next()
        .unwrap()
        .to_string();
    for column in [
        "\"time\"",
        "\"plant.joint[1].angle\"",
        "\"controller.valve[4].u\"",
        "\"controller.rmse[2]\"",
        "\"controller.trial\"",
        "\"controller.joint[3].angle\"",
        "\"plant.valve[1].u\"",
    ] {
        assert!(header.contains(column), "{column} not in {header}");
    }
    for plot in [png.clone(), dir.join("rehab-rmse.png")] {
        let bytes = std::fs::read(&plot).unwrap_or_else(|e| panic!("{}: {e}", plot.display()));
        assert!(
            bytes.starts_with(b"\x89PNG\r\n\x1a\n") && bytes.len() > 20_000,
            "{} is not a drawn PNG",
            plot.display()
        );
    }
}

#[test]
fn a_run_shorter_than_one_trial_prints_no_empty_rmse_table() {
    let Some(path) = demo_system("cli_short") else {
        return;
    };
    let output = Command::new(env!("CARGO_BIN_EXE_pamsim"))
        .arg("run")
        .arg(&path)
        .args(["--stop-time", "2", "--no-progress", "--out", "/dev/null"])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert_eq!(output.status.code(), Some(0), "{stdout}");
    assert!(stdout.contains("200 steps"), "{stdout}");
    assert!(
        !stdout.contains("RMSE per axis"),
        "no trial ended in 2 s:\n{stdout}"
    );
}

//! `pamsim calibrate` end to end on the integrator + gain loop of the C test FMUs
//! (x' = k x, x(0) = x0): the truth's log is recovered, a stopped run resumes from its log, and
//! config errors name the key.

use std::path::{Path, PathBuf};

use calibrate::{CalibrateOptions, calibrate};
use cosim::algorithms::{RunOptions, Simulation};
use ssp::SystemFile;

use crate::algorithms::loop_system;
use crate::support::out_dir;

const TRUTH_K: f64 = -1.7;
const TRUTH_X0: f64 = 1.3;

/// The loop system, its "measured" log from the truth, and a config fitting k and x0.
pub(crate) fn setup(name: &str, extra: &str) -> (PathBuf, PathBuf) {
    let folder = out_dir().join(format!("calibrate-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&folder).unwrap();
    let system = loop_system(&format!("calibrate-{name}"));
    let options = RunOptions {
        stop_time: Some(2.0),
        step_size: Some(0.01),
        parameters: vec![
            ("gain.k".into(), format!("{TRUTH_K:?}")),
            ("integrator.x0".into(), format!("{TRUTH_X0:?}")),
        ],
        ..RunOptions::default()
    };
    let truth = Simulation::new(&SystemFile::open(&system).unwrap(), options)
        .unwrap()
        .run();
    let measured = folder.join("measured.csv");
    truth.results.write_csv(&measured).unwrap();
    let config = folder.join("loop.toml");
    std::fs::write(
        &config,
        format!(
            r#"system = "{}"
[optimizer]
lhs_samples = 4
jobs = 2
{extra}
[[parameters]]
name = "gain.k"
lower = -3.0
upper = -0.5
start = -1.0
[[parameters]]
name = "integrator.x0"
lower = 0.5
upper = 2.0
log = true
[[experiments]]
name = "decay"
measured = "measured.csv"
stop_time = 2.0
step = 0.01
[[experiments.signals]]
model = "integrator.y"
scale = 0.01
window = [0.0, 2.0]
"#,
            system.display()
        ),
    )
    .unwrap();
    (config, folder)
}

pub(crate) fn args(config: &Path, out: &Path) -> CalibrateOptions {
    CalibrateOptions {
        config: config.to_path_buf(),
        out_dir: Some(out.to_path_buf()),
        data: Vec::new(),
        resume: false,
        time_budget: None,
        max_evaluations: None,
        jobs: None,
        no_progress: true,
    }
}

#[test]
fn the_loop_recovers_its_truth_and_writes_the_report() {
    let (config, folder) = setup("fit", "");
    let out = folder.join("out");
    let calibration = calibrate(&args(&config, &out)).unwrap();
    let best = &calibration.search.best;
    assert!((best[0] - TRUTH_K).abs() < 1e-5, "{best:?}");
    assert!((best[1] - TRUTH_X0).abs() < 1e-5, "{best:?}");
    assert!(calibration.search.cost < 1e-8 * calibration.search.start_cost);
    for file in [
        "evaluations.csv",
        "fitted.ssv",
        "parameters.csv",
        "correlations.csv",
        "report.md",
        "fit-decay.png",
        "objective.png",
    ] {
        assert!(out.join(file).is_file(), "{file}");
    }
    // fitted.ssv runs as a parameter set: the same values as the truth.
    let ssv = std::fs::read_to_string(out.join("fitted.ssv")).unwrap();
    let values = ssp::read_ssv_text(&ssv).unwrap();
    assert_eq!(values[0].name, "gain.k");
    assert!((values[0].value.parse::<f64>().unwrap() - TRUTH_K).abs() < 1e-5);
}

#[test]
fn a_stopped_calibration_resumes_from_its_log() {
    let (config, folder) = setup("resume", "");
    let out = folder.join("out");
    let mut first = args(&config, &out);
    first.max_evaluations = Some(7);
    let stopped = calibrate(&first).unwrap();
    assert!(
        stopped.search.termination.contains("limit"),
        "{}",
        stopped.search.termination
    );
    let logged = std::fs::read_to_string(out.join("evaluations.csv")).unwrap();
    // 7 limited evaluations + the 4 of the final Jacobian.
    assert_eq!(logged.lines().count(), 2 + 7 + 4); // the fingerprint line and the header
    let mut resumed = args(&config, &out);
    resumed.resume = true;
    let finished = calibrate(&resumed).unwrap();
    assert!((finished.search.best[0] - TRUTH_K).abs() < 1e-5);
    let log = std::fs::read_to_string(out.join("evaluations.csv")).unwrap();
    let mut numbers: Vec<usize> = log
        .lines()
        .skip(2)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    // Parallel runs finish out of order; the numbers go on from the first log without a gap.
    numbers.sort();
    assert_eq!(numbers, (1..=numbers.len()).collect::<Vec<_>>());
    assert!(numbers.len() > 11);
    // The start point and the Latin hypercube (5 runs) were not repeated.
    assert_eq!(
        log.lines()
            .filter(|l| l.contains(",start,") || l.contains(",lhs,"))
            .count(),
        5
    );
}

#[test]
fn a_spent_time_budget_still_reports_the_start_point() {
    let (config, folder) = setup("budget", "");
    let mut spent = args(&config, &folder.join("out"));
    spent.time_budget = Some(1e-9);
    let calibration = calibrate(&spent).unwrap();
    assert!(
        calibration.search.termination.contains("time budget"),
        "{}",
        calibration.search.termination
    );
    assert_eq!(calibration.search.best, vec![-1.0, 1.0]);
    assert!(
        calibration
            .statistics
            .standard_errors
            .iter()
            .all(|s| s.is_finite())
    );
    let mut bad = args(&config, &folder.join("out"));
    bad.time_budget = Some(-3.0);
    let error = calibrate(&bad).unwrap_err().to_string();
    assert!(
        error.contains("--time-budget") && error.contains("-3"),
        "{error}"
    );
}

#[test]
fn config_and_data_errors_name_the_key_or_column() {
    let (config, folder) = setup("errors", "");
    let text = std::fs::read_to_string(&config).unwrap();
    let broken = folder.join("broken.toml");
    let error_of = |text: String| {
        std::fs::write(&broken, text).unwrap();
        calibrate(&args(&broken, &folder.join("out")))
            .unwrap_err()
            .to_string()
    };
    let error = error_of(text.replace("name = \"gain.k\"", "name = \"gain.kk\""));
    assert!(
        error.contains("gain.kk") && error.contains("no variable `kk`"),
        "{error}"
    );
    let error = error_of(text.replace("model = \"integrator.y\"", "model = \"integrator.z\""));
    assert!(
        error.contains("integrator.z") && error.contains("recorded column"),
        "{error}"
    );
    let error = error_of(text.replace("scale = 0.01\n", "scale = 0.01\nmeasured = \"y2\"\n"));
    assert!(
        error.contains("no column `y2`") && error.contains("measured.csv"),
        "{error}"
    );
    let mut with_data = args(&config, &folder.join("out"));
    with_data.data = vec!["decays=measured.csv".into()];
    let error = calibrate(&with_data).unwrap_err().to_string();
    assert!(
        error.contains("no experiment `decays`") && error.contains("decay"),
        "{error}"
    );
}

/// Item 1 of issue 19 on the loop: with noise on the log, every interval profiled
/// (`[intervals] profile = "all"`). The model is nearly linear in k and x0 over the interval, so
/// the profile-likelihood interval is the Wald one to a few %; x0, searched in log space, keeps a
/// positive interval; the report says which kind each interval is; `profiles.csv` holds the
/// profile points with Delta chi^2 rising away from the optimum on both sides.
#[test]
fn profile_intervals_agree_with_wald_where_the_model_is_nearly_linear() {
    let (config, folder) = setup("profile", "[intervals]\nprofile = \"all\"\n");
    let measured = folder.join("measured.csv");
    let clean = cosim::results::Results::read_csv(&measured).unwrap();
    let mut noisy = cosim::results::Results::new(clean.names.clone());
    let column = clean.column_index("integrator.y").unwrap();
    for i in 0..clean.len() {
        let mut row = clean.row(i).to_vec();
        // A deterministic, zero-mean, white-looking sequence of standard deviation ~0.01.
        row[column + 1] += 0.01 * 3f64.sqrt() * (2.0 * ((i as f64 * 0.618_034).fract()) - 1.0);
        noisy.push_row(row[0], &row[1..]);
    }
    noisy.write_csv(&measured).unwrap();
    let out = folder.join("out");
    let calibration = calibrate(&args(&config, &out)).unwrap();
    let s = &calibration.statistics;
    for j in 0..2 {
        assert!(
            s.interval_kinds[j].starts_with("profile"),
            "{:?}",
            s.interval_kinds
        );
        let (low, high) = s.intervals[j];
        let best = calibration.search.best[j];
        let wald = s.t_quantile * s.naive_standard_errors[j];
        assert!(low < best && best < high, "{low} {best} {high}");
        for (side, expected) in [(best - low, wald), (high - best, wald)] {
            assert!(
                (side / expected - 1.0).abs() < 0.15,
                "{j}: {side} vs Wald {expected}"
            );
        }
    }
    assert!(s.intervals[1].0 > 0.0);
    let profiles = std::fs::read_to_string(out.join("profiles.csv")).unwrap();
    let x0: Vec<(f64, f64)> = profiles
        .lines()
        .skip(1)
        .filter(|l| l.starts_with("\"integrator.x0\""))
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            (f[1].parse().unwrap(), f[3].parse().unwrap())
        })
        .collect();
    assert!(x0.len() >= 3, "{profiles}");
    assert!(x0.iter().any(|p| p.1 > 3.84) && x0.iter().any(|p| p.0 < calibration.search.best[1]));
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        report.contains("## Intervals") && report.contains("profile likelihood"),
        "{report}"
    );
    let csv = std::fs::read_to_string(out.join("parameters.csv")).unwrap();
    assert!(csv.lines().next().unwrap().ends_with(",interval"), "{csv}");
}

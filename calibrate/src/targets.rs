//! The scalar targets of a calibration (`[[experiments.targets]]`): the value each computes from
//! a run (its ILC summary or its recorded columns).

use super::config::{TargetConfig, TargetKind};
use super::objective::{in_window, rms};
use cosim::algorithms::RunResult;
use cosim::results::Results;

fn windowed(results: &Results, name: &str, window: Option<[f64; 2]>) -> (Vec<f64>, Vec<f64>) {
    let column = results.column_index(name).map(|c| c + 1);
    let mut time = Vec::new();
    let mut values = Vec::new();
    if let Some(column) = column {
        for index in 0..results.len() {
            let row = results.row(index);
            if in_window(window, row[0]) {
                time.push(row[0]);
                values.push(row[column]);
            }
        }
    }
    (time, values)
}

/// The value a scalar target computes from a run.
pub fn target_value(target: &TargetConfig, run: &RunResult) -> std::result::Result<f64, String> {
    let ilc_trials = || {
        run.ilc
            .as_ref()
            .filter(|s| !s.trials.is_empty())
            .ok_or_else(|| {
                "the run has no ILC controller output (`trial`, `rmse[i]`) or finished no trial"
                    .to_string()
            })
    };
    let axis_of = |values: &[f64]| -> std::result::Result<f64, String> {
        let axis = target.axis.unwrap_or(1);
        values.get(axis - 1).copied().ok_or_else(|| {
            format!(
                "axis = {axis}, but the controller reports {} axes",
                values.len()
            )
        })
    };
    match target.kind {
        TargetKind::IlcRmse => {
            let summary = ilc_trials()?;
            let trial = target.trial.unwrap_or(1);
            let (_, values) = summary
                .trials
                .iter()
                .find(|(n, _)| *n == trial)
                .ok_or_else(|| {
                    format!(
                        "trial = {trial}, but the run finished trials {}..={}",
                        summary.trials[0].0,
                        summary.trials[summary.trials.len() - 1].0
                    )
                })?;
            axis_of(values)
        }
        TargetKind::IlcMinRmse | TargetKind::IlcBestTrial => {
            let summary = ilc_trials()?;
            let mut best = (0, f64::INFINITY);
            for (trial, values) in &summary.trials {
                let value = axis_of(values)?;
                if value < best.1 {
                    best = (*trial, value);
                }
            }
            Ok(if target.kind == TargetKind::IlcMinRmse {
                best.1
            } else {
                f64::from(best.0)
            })
        }
        TargetKind::Rmse | TargetKind::MaxError => {
            let reference = target.reference.as_deref().unwrap_or("");
            let actual = target.actual.as_deref().unwrap_or("");
            let (_, r) = windowed(&run.results, reference, target.window);
            let (_, a) = windowed(&run.results, actual, target.window);
            if r.is_empty() {
                return Err(format!("no rows in the window {:?}", target.window));
            }
            let errors = r.iter().zip(&a).map(|(r, a)| r - a);
            Ok(target.factor
                * if target.kind == TargetKind::Rmse {
                    rms(errors)
                } else {
                    errors.map(f64::abs).fold(0.0, f64::max)
                })
        }
        TargetKind::RiseTime => {
            let actual = target.actual.as_deref().unwrap_or("");
            let (time, values) = windowed(&run.results, actual, target.window);
            if values.len() < 2 {
                return Err(format!(
                    "fewer than 2 rows in the window {:?}",
                    target.window
                ));
            }
            let (first, last) = (values[0], values[values.len() - 1]);
            let threshold = first + target.fraction.unwrap_or(0.9) * (last - first);
            let rising = last >= first;
            time.iter()
                .zip(&values)
                .find(|(_, v)| {
                    if rising {
                        **v >= threshold
                    } else {
                        **v <= threshold
                    }
                })
                .map(|(t, _)| t - time[0])
                .ok_or_else(|| "the signal never reaches the threshold".to_string())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cosim::algorithms::{IlcSummary, Stop};
    use std::time::Duration;

    fn run_with(names: &[&str], rows: &[&[f64]], trials: Vec<(i32, Vec<f64>)>) -> RunResult {
        let mut results = Results::new(names.iter().map(|n| n.to_string()).collect());
        for row in rows {
            results.push_row(row[0], &row[1..]);
        }
        RunResult {
            results,
            stop: Stop::Finished,
            steps: rows.len() as u64,
            ilc: Some(IlcSummary {
                component: "c".into(),
                axes: vec!["rmse[1]".into(), "rmse[2]".into()],
                trials,
                unit: "deg".into(),
                scale: 1.0,
            }),
            wall_time: Duration::ZERO,
        }
    }

    fn target(kind: TargetKind) -> TargetConfig {
        TargetConfig {
            name: None,
            kind,
            target: 0.0,
            tolerance: 1.0,
            axis: Some(2),
            trial: Some(2),
            reference: Some("r".into()),
            actual: Some("a".into()),
            window: None,
            factor: 1.0,
            fraction: None,
        }
    }

    #[test]
    fn scalar_targets_on_a_hand_checkable_run() {
        // r - a = 0, 3, -4, 0 at t = 0..3: RMSE sqrt(25/4) = 2.5, max error 4.
        let run = run_with(
            &["r", "a"],
            &[
                &[0.0, 1.0, 1.0],
                &[1.0, 4.0, 1.0],
                &[2.0, 0.0, 4.0],
                &[3.0, 2.0, 2.0],
            ],
            vec![
                (1, vec![9.0, 3.0]),
                (2, vec![8.0, 1.5]),
                (3, vec![7.0, 2.0]),
            ],
        );
        let value = |t: TargetConfig| target_value(&t, &run).unwrap();
        assert_eq!(value(target(TargetKind::Rmse)), 2.5);
        assert_eq!(value(target(TargetKind::MaxError)), 4.0);
        let mut windowed = target(TargetKind::MaxError);
        windowed.window = Some([0.5, 1.5]);
        assert_eq!(value(windowed), 3.0);
        assert_eq!(value(target(TargetKind::IlcRmse)), 1.5);
        assert_eq!(value(target(TargetKind::IlcMinRmse)), 1.5);
        assert_eq!(value(target(TargetKind::IlcBestTrial)), 2.0);
        // `a` goes 1 -> 2 over the run; 90 % (1.9) is first reached at t = 2 (a = 4).
        assert_eq!(value(target(TargetKind::RiseTime)), 2.0);
        let mut missing = target(TargetKind::IlcRmse);
        missing.trial = Some(7);
        let error = target_value(&missing, &run).unwrap_err();
        assert!(
            error.contains("trial = 7") && error.contains("1..=3"),
            "{error}"
        );
    }
}

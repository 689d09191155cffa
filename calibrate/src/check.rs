//! `pamsim calibrate CONFIG.toml --check`: identifiability before the fit. For the configured
//! experiments (inputs, overrides, signals with their noise scales, targets), at the start point
//! and at `--check-points` Latin-hypercube points across the bounds: one forward-difference
//! Jacobian per point (all runs in parallel), the Fisher information `J^T J`, its eigen-
//! decomposition, the parameters and the combinations (eigenvectors named by their largest
//! shares) the experiments cannot identify to the tolerance, and every parameter's expected
//! standard error. No measured data are needed (a measured file only limits the time span).
//! Printed as a table and written to `identifiability.md` and `identifiability.csv`.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

use super::config::{Config, FitParameter};
use super::identifiability::{Assessment, Probe, Z95, describe_direction, sensitivities};
use super::optimizer::latin_hypercube;
use crate::{Error, Result};

/// What `--check` found.
#[derive(Debug)]
pub struct Check {
    pub names: Vec<String>,
    pub parameters: Vec<FitParameter>,
    /// `start`, `bounds 1`, ...
    pub labels: Vec<String>,
    /// One per point that ran (a failed point is reported in `failures`).
    pub assessments: Vec<(String, Assessment)>,
    pub failures: Vec<(String, String)>,
    pub runs: usize,
    pub seconds: f64,
    pub tolerance: f64,
}

/// The points of a check: the start point, then `points` Latin-hypercube points of the bounds.
pub fn check_points(
    parameters: &[FitParameter],
    points: usize,
    seed: u64,
) -> Vec<(String, Vec<f64>)> {
    let start: Vec<f64> = parameters.iter().map(FitParameter::start_value).collect();
    let mut list = vec![("start".to_string(), start)];
    for (k, unit) in latin_hypercube(points, parameters.len(), seed)
        .into_iter()
        .enumerate()
    {
        let values = parameters
            .iter()
            .zip(unit)
            .map(|(p, u)| p.from_unit(u))
            .collect();
        list.push((format!("bounds {}", k + 1), values));
    }
    list
}

/// Runs the check of `config`.
pub fn check(
    config: &Config,
    data: &BTreeMap<String, PathBuf>,
    points: usize,
    tolerance: f64,
) -> Result<Check> {
    if !(tolerance > 0.0 && tolerance.is_finite()) {
        return Err(Error::Usage(format!(
            "--check-tolerance: expected a relative half-width > 0 (0.05: +-5 %), got {tolerance}"
        )));
    }
    let began = Instant::now();
    let probe = Probe::new(config, data)?;
    let pool = super::optimizer::worker_pool(config.optimizer.jobs)?;
    let list = check_points(&config.parameters, points, config.optimizer.seed);
    let values: Vec<Vec<f64>> = list.iter().map(|(_, v)| v.clone()).collect();
    let results = sensitivities(
        &probe,
        &config.parameters,
        &values,
        config.optimizer.difference_step,
        &pool,
    );
    let mut assessments = Vec::new();
    let mut failures = Vec::new();
    for ((label, _), result) in list.iter().zip(results) {
        match result {
            Ok(s) => assessments.push((label.clone(), Assessment::new(&s, tolerance))),
            Err(e) => failures.push((label.clone(), e.to_string())),
        }
    }
    if assessments.is_empty() {
        let (label, why) = &failures[0];
        return Err(Error::System(format!(
            "--check: no point ran; at the {label} point: {why}"
        )));
    }
    Ok(Check {
        names: config.parameter_names(),
        parameters: config.parameters.clone(),
        labels: list.into_iter().map(|(l, _)| l).collect(),
        assessments,
        failures,
        runs: values.len() * (config.parameters.len() + 1),
        seconds: began.elapsed().as_secs_f64(),
        tolerance,
    })
}

fn percent(relative: f64) -> String {
    if relative.is_finite() {
        format!("{:.3} %", 100.0 * relative)
    } else {
        "inf".into()
    }
}

/// The check as Markdown (also what `--check` prints).
pub fn table(check: &Check) -> String {
    let (label, first) = &check.assessments[0];
    let mut text = format!(
        "# Identifiability check\n\n{} points ({} runs) in {:.2} s. Expected errors from the Fisher information J^T J of the configured experiments (residual scales = the noise's standard deviations); identifiable: the expected 95 % half-width ({Z95:.2} se) within {} of the value.\n\n",
        check.assessments.len(),
        check.runs,
        check.seconds,
        percent(check.tolerance),
    );
    let across = check.assessments.len() > 1;
    text.push_str(&format!(
        "| parameter | value ({label}) | expected se | relative se | identifiable |{}\n|---|---|---|---|---|{}\n",
        if across { " worst relative se across the bounds | identifiable everywhere |" } else { "" },
        if across { "---|---|" } else { "" }
    ));
    for (j, name) in check.names.iter().enumerate() {
        text.push_str(&format!(
            "| `{name}` | {:.6e} | {:.3e} | {} | {} |",
            first.values[j],
            first.standard_errors[j],
            percent(first.relative_errors[j]),
            if first.identifiable(j) {
                "yes"
            } else {
                "**no**"
            },
        ));
        if across {
            let worst = check
                .assessments
                .iter()
                .map(|(_, a)| a.relative_errors[j])
                .fold(0.0, f64::max);
            let everywhere = check.assessments.iter().all(|(_, a)| a.identifiable(j));
            text.push_str(&format!(
                " {} | {} |",
                percent(worst),
                if everywhere { "yes" } else { "**no**" }
            ));
        }
        text.push('\n');
    }
    for (label, assessment) in &check.assessments {
        let weak = assessment.weak_directions();
        text.push_str(&format!(
            "\n## {label}: log det F = {:.4}, smallest eigenvalue {:.4e}\n\n",
            assessment.log_det,
            assessment.min_eigenvalue()
        ));
        if weak.is_empty() {
            text.push_str(
                "Every direction of the parameter space is identifiable to the tolerance.\n",
            );
            continue;
        }
        text.push_str("Directions the experiments cannot identify (unit eigenvectors in relative coordinates; expected se along them):\n\n| eigenvalue | expected se | combination |\n|---|---|---|\n");
        for d in weak {
            text.push_str(&format!(
                "| {:.4e} | {} | {} |\n",
                d.eigenvalue,
                percent(d.standard_error),
                describe_direction(&check.names, &d.vector)
            ));
        }
    }
    for (label, why) in &check.failures {
        text.push_str(&format!("\nThe {label} point did not run: {why}\n"));
    }
    text
}

/// `identifiability.csv`: one row per point and parameter.
pub fn csv(check: &Check) -> String {
    let mut text = String::from(
        "point,name,value,expected_standard_error,relative_standard_error,identifiable\n",
    );
    for (label, a) in &check.assessments {
        for (j, name) in check.names.iter().enumerate() {
            text.push_str(&format!(
                "{label},\"{name}\",{:?},{:?},{:?},{}\n",
                a.values[j],
                a.standard_errors[j],
                a.relative_errors[j],
                a.identifiable(j)
            ));
        }
    }
    text
}

/// Writes `identifiability.md` and `identifiability.csv` into `out`.
pub fn write(check: &Check, out: &Path) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    let mut written = Vec::new();
    for (name, text) in [
        ("identifiability.md", table(check)),
        ("identifiability.csv", csv(check)),
    ] {
        let path = out.join(name);
        std::fs::write(&path, text).map_err(|e| Error::io(&path, e))?;
        written.push(path);
    }
    Ok(written)
}

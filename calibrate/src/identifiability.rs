//! Identifiability before the fit (`pamsim calibrate --check`) and the information matrix that
//! `pamsim design` maximises.
//!
//! The residuals of a calibration are `weight (model - measured) / scale` with `scale` the
//! sensor's noise standard deviation, so their sensitivities `J = d r / d theta` need no
//! measurement: they are the model's, and with unit-variance residuals the Fisher information of
//! the experiments is `F = J^T J` (the Gauss-Newton approximation of the likelihood's curvature;
//! the expected covariance of the estimate is `F^-1`, Cramer-Rao). Here `theta` is the
//! *relative* coordinate of each parameter: `ln p` for `log = true`, `p / |p0|` otherwise (`p / (upper -
//! lower)` when `p0 = 0`), so that a standard error of 0.01 is 1 % of the value whatever the
//! unit, and `log det F` and the eigenvalues compare parameters of any unit.
//!
//! [`Probe`] runs the config's experiments without reading a measured file (only its time span
//! when it exists): the outputs `weight model / scale` on the communication grid and the scalar
//! targets `value / tolerance`. [`information`] takes one forward-difference Jacobian (n + 1
//! runs, in parallel) at a point; [`Assessment`] is its eigen-decomposition (nalgebra's
//! `SymmetricEigen`): a direction `v` with eigenvalue `lambda` has the expected standard error
//! `1 / sqrt(lambda)`; it cannot be identified to the tolerance when `1.96 / sqrt(lambda)` exceeds
//! it, and it is named by the parameters with the largest shares of `v`.

use std::collections::BTreeMap;
use std::path::PathBuf;

use nalgebra::{DMatrix, SymmetricEigen};
use rayon::prelude::*;

use super::config::{Config, FitParameter, TargetConfig};
use super::experiment::{at_values, check_bounds, prepare, run_keeping, target_columns};
use super::objective::target_value;
use crate::{Error, Result};
use cosim::algorithms::{RunOptions, RunResult, Stop};
use cosim::results::InputTable;
use ssp::SystemFile;

/// The two-sided 95 % normal quantile used for the expected intervals.
pub const Z95: f64 = 1.959_963_985;

struct ProbeSignal {
    model: String,
    /// weight / scale
    factor: f64,
    window: Option<[f64; 2]>,
    /// The measured file's time span, when it exists.
    span: Option<(f64, f64)>,
}

struct ProbeExperiment {
    name: String,
    options: RunOptions,
    /// The columns its runs keep: the signals', the targets' and what [`Probe::record_also`] adds.
    kept: Vec<String>,
    /// Every column a run of it records (for messages).
    columns: Vec<String>,
    signals: Vec<ProbeSignal>,
    targets: Vec<TargetConfig>,
}

/// The config's experiments, run for their outputs only (no measured data needed).
pub struct Probe {
    system: SystemFile,
    names: Vec<String>,
    experiments: Vec<ProbeExperiment>,
}

impl std::fmt::Debug for Probe {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Probe").field("names", &self.names).finish()
    }
}

impl Probe {
    /// Prepares the experiments of `config` (`data` replaces measured files by experiment name;
    /// a measured file only limits the compared time span, and gives the replayed inputs).
    pub fn new(config: &Config, data: &BTreeMap<String, PathBuf>) -> Result<Probe> {
        let system = SystemFile::open_any(config.resolve(&config.system))?;
        let mut experiments = Vec::new();
        let mut prepared = Vec::new();
        for e in &config.experiments {
            let ready = prepare(config, e, data, &system, false)?;
            let span = ready.measured_span();
            let mut signals = Vec::new();
            for s in &e.signals {
                if !ready.columns.contains(&s.model) {
                    return Err(Error::Usage(format!(
                        "{}: signal model = `{}` is not a recorded column of the system",
                        ready.key, s.model
                    )));
                }
                signals.push(ProbeSignal {
                    model: s.model.clone(),
                    factor: s.weight / s.scale,
                    window: s.window,
                    span,
                });
            }
            let mut kept: Vec<String> = e.signals.iter().map(|s| s.model.clone()).collect();
            for column in target_columns(e) {
                if !kept.contains(&column) {
                    kept.push(column);
                }
            }
            experiments.push(ProbeExperiment {
                name: e.name.clone(),
                options: ready.options.clone(),
                kept,
                columns: ready.columns.clone(),
                signals,
                targets: e.targets.clone(),
            });
            prepared.push(ready);
        }
        // A probe keeps every column of its runs: bounded by the steps of each run.
        let bounds: Vec<_> = prepared.iter().zip(&config.experiments).collect();
        check_bounds(&bounds, config.parameters.len(), true)?;
        Ok(Probe {
            system,
            names: config.parameter_names(),
            experiments,
        })
    }

    /// The experiment names in config order.
    pub fn experiment_names(&self) -> Vec<String> {
        self.experiments.iter().map(|e| e.name.clone()).collect()
    }

    /// Replaces experiment `index`'s input table and stop time (a designed excitation); its
    /// measured span no longer applies.
    pub fn set_input(&mut self, index: usize, input: InputTable, stop_time: f64) {
        let experiment = &mut self.experiments[index];
        experiment.options.inputs = Some(input);
        experiment.options.stop_time = Some(stop_time);
        for signal in &mut experiment.signals {
            signal.span = None;
        }
    }

    /// Runs of experiment `index` keep `signals` too (`pamsim design`'s limited signals); a name
    /// that is not a recorded column is refused.
    pub fn record_also(&mut self, index: usize, signals: &[String]) -> Result<()> {
        let experiment = &mut self.experiments[index];
        for signal in signals {
            if !experiment.columns.contains(signal) {
                return Err(Error::Usage(format!(
                    "design config: `design.limits`: `{signal}` is not a recorded column of the system"
                )));
            }
            if !experiment.kept.contains(signal) {
                experiment.kept.push(signal.clone());
            }
        }
        Ok(())
    }

    /// Keeps only experiment `index`.
    pub fn keep_only(&mut self, index: usize) {
        let kept = self.experiments.swap_remove(index);
        self.experiments = vec![kept];
    }

    /// Runs experiment `index` with `values` for the fitted parameters.
    pub fn run(&self, index: usize, values: &[f64]) -> Result<RunResult> {
        self.run_with(index, values, None)
    }

    /// [`Probe::run`] with another input table and stop time.
    pub fn run_with(
        &self,
        index: usize,
        values: &[f64],
        input: Option<(InputTable, f64)>,
    ) -> Result<RunResult> {
        let experiment = &self.experiments[index];
        let mut options = at_values(&experiment.options, &self.names, values);
        if let Some((table, stop)) = input {
            options.inputs = Some(table);
            options.stop_time = Some(stop);
        }
        let run = run_keeping(&self.system, options, &experiment.kept, None)?;
        let failed =
            |why: String| Error::System(format!("experiment `{}`: {why}", experiment.name));
        match &run.stop {
            Stop::Finished | Stop::Ended { .. } => Ok(run),
            Stop::Discarded { last_good_time, .. } => Err(failed(format!(
                "the run was discarded at t = {last_good_time}"
            ))),
            Stop::Interrupted { last_good_time } => Err(failed(format!(
                "the run was interrupted at t = {last_good_time}"
            ))),
            Stop::Failed { .. } => Err(failed(run.into_result().unwrap_err().to_string())),
        }
    }

    /// The scaled outputs of experiment `index` from its run.
    pub fn outputs_of(&self, index: usize, run: &RunResult) -> Result<Vec<f64>> {
        experiment_outputs(&self.experiments[index], run)
    }

    /// The scaled outputs of every experiment at `values`: `weight model / scale` per signal on
    /// the grid, then `value / tolerance` per target (the residuals without the measurement).
    pub fn outputs(&self, values: &[f64]) -> Result<Vec<f64>> {
        let mut outputs = Vec::new();
        for (index, experiment) in self.experiments.iter().enumerate() {
            let run = self.run(index, values)?;
            outputs.extend(experiment_outputs(experiment, &run)?);
        }
        Ok(outputs)
    }
}

fn experiment_outputs(experiment: &ProbeExperiment, run: &RunResult) -> Result<Vec<f64>> {
    let mut outputs = Vec::new();
    let results = &run.results;
    for signal in &experiment.signals {
        let column = results
            .column_index(&signal.model)
            .ok_or_else(|| Error::System(format!("no column `{}`", signal.model)))?
            + 1;
        for index in 0..results.len() {
            let row = results.row(index);
            let t = row[0];
            let inside = signal
                .window
                .is_none_or(|[from, to]| t >= from - 1e-12 && t <= to + 1e-12)
                && signal
                    .span
                    .is_none_or(|(from, to)| t >= from - 1e-12 && t <= to + 1e-12);
            if inside {
                outputs.push(signal.factor * row[column]);
            }
        }
    }
    for target in &experiment.targets {
        let value = target_value(target, run).map_err(|what| {
            Error::System(format!(
                "experiment `{}`: target `{}`: {what}",
                experiment.name,
                target.label()
            ))
        })?;
        outputs.push(value / target.tolerance);
    }
    Ok(outputs)
}

/// The relative coordinate's unit of each parameter at `values`: `d p = unit d theta` (`p` for
/// log and nonzero linear parameters, the range for a linear parameter at zero).
pub fn relative_units(parameters: &[FitParameter], values: &[f64]) -> Vec<f64> {
    parameters
        .iter()
        .zip(values)
        .map(|(p, v)| {
            if v.abs() > 1e-9 * (p.upper - p.lower) {
                v.abs()
            } else {
                p.upper - p.lower
            }
        })
        .collect()
}

/// The points a forward-difference Jacobian at `values` runs (the point itself first), with
/// steps `step` of each parameter's (log) range, backwards near the upper bound; and the step of
/// each column in the parameter's unit.
pub fn difference_points(
    parameters: &[FitParameter],
    values: &[f64],
    step: f64,
) -> (Vec<Vec<f64>>, Vec<f64>) {
    let mut points = vec![values.to_vec()];
    let mut steps = Vec::new();
    for (j, p) in parameters.iter().enumerate() {
        let unit = p.to_unit(values[j]);
        let moved = if unit + step <= 1.0 {
            unit + step
        } else {
            unit - step
        };
        let mut point = values.to_vec();
        point[j] = p.from_unit(moved);
        steps.push(point[j] - values[j]);
        points.push(point);
    }
    (points, steps)
}

/// The sensitivities at one point: `J` (outputs x parameters) in relative coordinates.
#[derive(Debug, Clone)]
pub struct Sensitivity {
    pub values: Vec<f64>,
    pub units: Vec<f64>,
    /// The scaled outputs at the point.
    pub outputs: Vec<f64>,
    pub jacobian: DMatrix<f64>,
}

/// Assembles [`Sensitivity`] from the outputs at [`difference_points`] (in their order).
pub fn sensitivity_of(
    parameters: &[FitParameter],
    values: &[f64],
    steps: &[f64],
    runs: Vec<Result<Vec<f64>>>,
) -> Result<Sensitivity> {
    let mut runs = runs.into_iter();
    let base = runs
        .next()
        .ok_or_else(|| Error::System("no run at the point".into()))??;
    let units = relative_units(parameters, values);
    let mut jacobian = DMatrix::zeros(base.len(), parameters.len());
    for (j, run) in runs.enumerate() {
        let moved = run.map_err(|e| {
            Error::System(format!(
                "the run with `{}` moved to {:.6e}: {e}",
                parameters[j].name,
                values[j] + steps[j]
            ))
        })?;
        if moved.len() != base.len() {
            return Err(Error::System(format!(
                "the outputs changed length with `{}` ({} -> {})",
                parameters[j].name,
                base.len(),
                moved.len()
            )));
        }
        for i in 0..base.len() {
            jacobian[(i, j)] = (moved[i] - base[i]) / steps[j] * units[j];
        }
    }
    Ok(Sensitivity {
        values: values.to_vec(),
        units,
        outputs: base,
        jacobian,
    })
}

/// One forward-difference Jacobian at each of `points` (all runs in parallel on `pool`).
pub fn sensitivities(
    probe: &Probe,
    parameters: &[FitParameter],
    points: &[Vec<f64>],
    step: f64,
    pool: &rayon::ThreadPool,
) -> Vec<Result<Sensitivity>> {
    let plans: Vec<(Vec<Vec<f64>>, Vec<f64>)> = points
        .iter()
        .map(|v| difference_points(parameters, v, step))
        .collect();
    let flat: Vec<&Vec<f64>> = plans.iter().flat_map(|(p, _)| p.iter()).collect();
    let mut outputs: Vec<Result<Vec<f64>>> =
        pool.install(|| flat.par_iter().map(|v| probe.outputs(v)).collect());
    let mut result = Vec::new();
    for (point, (runs, steps)) in points.iter().zip(&plans) {
        let rest = outputs.split_off(runs.len());
        let mine = std::mem::replace(&mut outputs, rest);
        result.push(sensitivity_of(parameters, point, steps, mine));
    }
    result
}

/// A combination of parameters the experiments identify worst: an eigenvector of `F`.
#[derive(Debug, Clone)]
pub struct Direction {
    pub eigenvalue: f64,
    /// Expected standard error along the (unit) direction, relative: `1 / sqrt(lambda)`.
    pub standard_error: f64,
    pub vector: Vec<f64>,
}

/// The information at one point and what it says.
#[derive(Debug, Clone)]
pub struct Assessment {
    pub values: Vec<f64>,
    pub units: Vec<f64>,
    /// `J^T J` in relative coordinates.
    pub information: DMatrix<f64>,
    /// Ascending.
    pub directions: Vec<Direction>,
    /// Expected standard errors, relative (`sqrt(diag F^-1)`; infinite in a null space).
    pub relative_errors: Vec<f64>,
    /// In the parameters' units.
    pub standard_errors: Vec<f64>,
    /// `log det F` (minus infinity when singular).
    pub log_det: f64,
    pub tolerance: f64,
}

impl Assessment {
    /// The eigen-decomposition of `J^T J`; `tolerance`: the relative 95 % half-width a parameter
    /// must reach to count as identifiable (0.05: within +-5 %).
    pub fn new(sensitivity: &Sensitivity, tolerance: f64) -> Assessment {
        let n = sensitivity.values.len();
        let information = sensitivity.jacobian.transpose() * &sensitivity.jacobian;
        let eigen = SymmetricEigen::new(information.clone());
        let largest = eigen.eigenvalues.iter().cloned().fold(0.0, f64::max);
        let floor = largest * 1e-13;
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by(|&a, &b| eigen.eigenvalues[a].total_cmp(&eigen.eigenvalues[b]));
        let directions: Vec<Direction> = order
            .iter()
            .map(|&k| {
                let lambda = eigen.eigenvalues[k].max(0.0);
                Direction {
                    eigenvalue: lambda,
                    standard_error: if lambda > floor {
                        lambda.sqrt().recip()
                    } else {
                        f64::INFINITY
                    },
                    vector: eigen.eigenvectors.column(k).iter().copied().collect(),
                }
            })
            .collect();
        // diag(F^-1) = sum_k v_jk^2 / lambda_k; a share in a null direction makes it infinite.
        let relative_errors: Vec<f64> = (0..n)
            .map(|j| {
                directions
                    .iter()
                    .map(|d| {
                        let share = d.vector[j] * d.vector[j];
                        if d.standard_error.is_infinite() {
                            if share > 1e-12 { f64::INFINITY } else { 0.0 }
                        } else {
                            share * d.standard_error * d.standard_error
                        }
                    })
                    .sum::<f64>()
                    .sqrt()
            })
            .collect();
        let standard_errors = relative_errors
            .iter()
            .zip(&sensitivity.units)
            .map(|(e, u)| e * u)
            .collect();
        let log_det = directions
            .iter()
            .map(|d| {
                if d.eigenvalue > floor {
                    d.eigenvalue.ln()
                } else {
                    f64::NEG_INFINITY
                }
            })
            .sum();
        Assessment {
            values: sensitivity.values.clone(),
            units: sensitivity.units.clone(),
            information,
            directions,
            relative_errors,
            standard_errors,
            log_det,
            tolerance,
        }
    }

    /// Whether parameter `j`'s expected 95 % half-width is within the tolerance.
    pub fn identifiable(&self, j: usize) -> bool {
        Z95 * self.relative_errors[j] <= self.tolerance
    }

    /// The directions whose expected 95 % half-width exceeds the tolerance.
    pub fn weak_directions(&self) -> Vec<&Direction> {
        self.directions
            .iter()
            .filter(|d| Z95 * d.standard_error > self.tolerance)
            .collect()
    }

    /// The smallest eigenvalue (E-optimality).
    pub fn min_eigenvalue(&self) -> f64 {
        self.directions.first().map_or(0.0, |d| d.eigenvalue)
    }
}

/// A direction in parameter names: the shares of at least 0.2 (at least the largest), largest
/// first, e.g. `+0.71 axis[3].viscous_friction -0.70 axis[3].coulomb_friction`.
pub fn describe_direction(names: &[String], vector: &[f64]) -> String {
    let mut order: Vec<usize> = (0..vector.len()).collect();
    order.sort_by(|&a, &b| vector[b].abs().total_cmp(&vector[a].abs()));
    // The sign convention: the largest share positive.
    let sign = if vector[order[0]] < 0.0 { -1.0 } else { 1.0 };
    order
        .iter()
        .enumerate()
        .filter(|&(rank, &j)| rank == 0 || vector[j].abs() >= 0.2)
        .map(|(_, &j)| format!("{:+.2} {}", sign * vector[j], names[j]))
        .collect::<Vec<_>>()
        .join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parameter(name: &str, lower: f64, upper: f64, log: bool) -> FitParameter {
        FitParameter {
            name: name.into(),
            lower,
            upper,
            start: None,
            log,
        }
    }

    /// y_t = a x_t + b x_t + c z_t: a and b only enter as a + b; c is determined alone.
    #[test]
    fn a_sum_that_enters_alone_is_named_as_the_unidentifiable_direction() {
        let parameters = vec![
            parameter("m.a", 0.5, 2.0, true),
            parameter("m.b", 0.5, 2.0, true),
            parameter("m.c", 0.5, 2.0, false),
        ];
        let values = vec![1.0, 1.0, 1.0];
        let x: Vec<f64> = (0..50).map(|t| (0.3 * t as f64).sin()).collect();
        let z: Vec<f64> = (0..50).map(|t| (0.11 * t as f64).cos()).collect();
        let model = |v: &[f64]| -> Vec<f64> {
            (0..50)
                .map(|t| 100.0 * ((v[0] + v[1]) * x[t] + v[2] * z[t]))
                .collect()
        };
        let (points, steps) = difference_points(&parameters, &values, 1e-3);
        let runs = points.iter().map(|p| Ok(model(p))).collect();
        let sensitivity = sensitivity_of(&parameters, &values, &steps, runs).unwrap();
        let assessment = Assessment::new(&sensitivity, 0.05);
        assert!(assessment.relative_errors[0].is_infinite());
        assert!(assessment.relative_errors[1].is_infinite());
        assert!(
            assessment.identifiable(2),
            "{:?}",
            assessment.relative_errors
        );
        assert!(assessment.log_det.is_infinite() && assessment.log_det < 0.0);
        let weak = assessment.weak_directions();
        assert_eq!(weak.len(), 1);
        let names: Vec<String> = parameters.iter().map(|p| p.name.clone()).collect();
        let text = describe_direction(&names, &weak[0].vector);
        assert!(
            text.contains("+0.71 m.a -0.71 m.b") || text.contains("+0.71 m.b -0.71 m.a"),
            "{text}"
        );
        assert!(!text.contains("m.c"), "{text}");
    }

    /// y_t = c z_t with unit noise: se(c) = 1 / sqrt(sum z^2) (linear least squares, exact).
    #[test]
    fn expected_errors_are_the_least_squares_ones() {
        let parameters = vec![parameter("m.c", 1.0, 4.0, true)];
        let z: Vec<f64> = (0..40).map(|t| 1.0 + 0.1 * t as f64).collect();
        let values = vec![2.0];
        let (points, steps) = difference_points(&parameters, &values, 1e-3);
        let runs = points
            .iter()
            .map(|p| Ok(z.iter().map(|z| p[0] * z).collect()))
            .collect();
        let assessment = Assessment::new(
            &sensitivity_of(&parameters, &values, &steps, runs).unwrap(),
            0.05,
        );
        let exact = 1.0 / z.iter().map(|z| z * z).sum::<f64>().sqrt();
        assert!((assessment.standard_errors[0] / exact - 1.0).abs() < 1e-6);
        assert!((assessment.relative_errors[0] - exact / 2.0).abs() < 1e-6 * exact);
    }
}

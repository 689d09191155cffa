//! The objective: the config's experiments run in-process with the fitted values as parameter
//! overrides, turned into one residual vector (time-series residuals on the communication grid,
//! then scalar targets), whose half sum of squares is the cost.

use std::collections::BTreeMap;
use std::path::PathBuf;

use model_description::{BaseType, Causality};

use super::config::{Config, ExperimentConfig, TargetConfig};
use super::experiment::{Prepared, at_values, check_bounds, prepare, run_keeping, target_columns};
pub use super::targets::target_value;
use crate::{Error, Result};
use cosim::algorithms::{RunOptions, RunResult, Stop, num};
use cosim::results::InputTable;
use cosim::simulation::{Column, Observer};
use fmi_import::read_model_description_from_fmu;
use ssp::SystemFile;

struct Signal {
    model: String,
    measured: String,
    /// Column of `measured` in the measured table.
    measured_column: usize,
    weight: f64,
    scale: f64,
    window: Option<[f64; 2]>,
}

struct Experiment {
    name: String,
    options: RunOptions,
    measured_path: Option<PathBuf>,
    measured: Option<InputTable>,
    measured_span: (f64, f64),
    signals: Vec<Signal>,
    targets: Vec<TargetConfig>,
    /// The columns the targets read (recorded alone; the signals are compared as the run goes).
    target_columns: Vec<String>,
}

/// One signal of one experiment after a run: the grid points it compares and their residuals.
#[derive(Debug, Clone)]
pub struct SignalOutcome {
    pub label: String,
    pub time: Vec<f64>,
    pub model: Vec<f64>,
    pub measured: Vec<f64>,
    /// weight * (model - measured) / scale
    pub residuals: Vec<f64>,
}

impl SignalOutcome {
    /// RMS of model - measured in the signal's own unit.
    pub fn rms_error(&self) -> f64 {
        rms(self.model.iter().zip(&self.measured).map(|(m, y)| m - y))
    }
}

#[derive(Debug, Clone)]
pub struct TargetOutcome {
    pub label: String,
    pub value: f64,
    pub target: f64,
    pub tolerance: f64,
}

#[derive(Debug)]
pub struct ExperimentOutcome {
    pub name: String,
    pub run: RunResult,
    pub signals: Vec<SignalOutcome>,
    pub targets: Vec<TargetOutcome>,
}

/// All experiments of a config, prepared once (system opened, inputs and measured data read,
/// columns checked).
pub struct Objective {
    system: SystemFile,
    names: Vec<String>,
    experiments: Vec<Experiment>,
}

impl std::fmt::Debug for Objective {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Objective")
            .field("parameters", &self.names)
            .field(
                "experiments",
                &self.experiments.iter().map(|e| &e.name).collect::<Vec<_>>(),
            )
            .finish()
    }
}

pub(crate) fn rms(values: impl Iterator<Item = f64>) -> f64 {
    let (sum, count) = values.fold((0.0, 0usize), |(s, n), v| (s + v * v, n + 1));
    if count == 0 {
        f64::NAN
    } else {
        (sum / count as f64).sqrt()
    }
}

pub(crate) fn in_window(window: Option<[f64; 2]>, time: f64) -> bool {
    window.is_none_or(|[from, to]| time >= from - 1e-12 && time <= to + 1e-12)
}

fn listing(names: &[String]) -> String {
    let shown: Vec<&str> = names.iter().take(12).map(String::as_str).collect();
    let more = if names.len() > shown.len() {
        format!(", ... ({} in all)", names.len())
    } else {
        String::new()
    };
    format!("{}{more}", shown.join(", "))
}

impl Objective {
    /// Prepares the config's experiments; `data` replaces measured files by experiment name.
    pub fn new(config: &Config, data: &BTreeMap<String, PathBuf>) -> Result<Objective> {
        check_data_names(config, data)?;
        let system_path = config.resolve(&config.system);
        let system = SystemFile::open_any(&system_path)?;
        check_fitted_parameters(config, &system)?;
        let names = config.parameter_names();
        let mut prepared = Vec::new();
        for e in &config.experiments {
            prepared.push(prepare(config, e, data, &system, !e.signals.is_empty())?);
        }
        let bounds: Vec<_> = prepared.iter().zip(&config.experiments).collect();
        check_bounds(&bounds, names.len(), false)?;
        let experiments = (config.experiments.iter())
            .zip(prepared)
            .map(|(e, ready)| experiment_of(e, ready, &system_path))
            .collect::<Result<Vec<_>>>()?;
        Ok(Objective {
            system,
            names,
            experiments,
        })
    }

    pub fn parameter_names(&self) -> &[String] {
        &self.names
    }

    pub fn experiment_names(&self) -> Vec<String> {
        self.experiments.iter().map(|e| e.name.clone()).collect()
    }

    /// The measured file each experiment compares against (after `--data`).
    pub fn measured_paths(&self) -> Vec<(String, Option<PathBuf>)> {
        self.experiments
            .iter()
            .map(|e| (e.name.clone(), e.measured_path.clone()))
            .collect()
    }

    /// Runs every experiment with `values` for the fitted parameters.
    pub fn outcomes(&self, values: &[f64]) -> Result<Vec<ExperimentOutcome>> {
        self.experiments
            .iter()
            .map(|e| self.run_experiment(e, values))
            .collect()
    }

    /// The residual vector at `values`.
    pub fn residuals(&self, values: &[f64]) -> Result<Vec<f64>> {
        Ok(flatten(&self.outcomes(values)?))
    }

    /// One run of `experiment`, compared as it runs: the signals' residuals are taken at every
    /// recorded step (no run is kept in memory), the targets' columns recorded alone.
    fn run_experiment(&self, experiment: &Experiment, values: &[f64]) -> Result<ExperimentOutcome> {
        let options = at_values(&experiment.options, &self.names, values);
        let context = |error: Error| {
            let point = self
                .names
                .iter()
                .zip(values)
                .map(|(n, v)| format!("{n}={v:.6e}"))
                .collect::<Vec<_>>()
                .join(", ");
            Error::System(format!(
                "experiment `{}` at {point}: {error}",
                experiment.name
            ))
        };
        let mut comparison = Comparison::new(experiment);
        let run = run_keeping(
            &self.system,
            options,
            &experiment.target_columns,
            Some(&mut comparison),
        )
        .map_err(|error| context(error.into()))?;
        match &run.stop {
            // A component that ends the run early gives signals shorter than the targets: the
            // comparison below names that.
            Stop::Finished | Stop::Ended { .. } => {}
            Stop::Discarded { last_good_time, .. } => {
                return Err(context(Error::System(format!(
                    "the run was discarded at t = {}",
                    num(*last_good_time)
                ))));
            }
            Stop::Failed { .. } => return Err(context(run.into_result().unwrap_err().into())),
            Stop::Interrupted { last_good_time } => {
                return Err(context(Error::System(format!(
                    "the run was interrupted at t = {}",
                    num(*last_good_time)
                ))));
            }
        }
        let signals = comparison.finish()?;
        check_finite(&experiment.name, &signals)?;
        let mut targets = Vec::new();
        for target in &experiment.targets {
            let value = target_value(target, &run).map_err(|what| {
                Error::System(format!(
                    "experiment `{}`: target `{}`: {what}",
                    experiment.name,
                    target.label()
                ))
            })?;
            if !value.is_finite() {
                return Err(Error::System(format!(
                    "experiment `{}`: target `{}`: the run gives {value}, not a finite value",
                    experiment.name,
                    target.label()
                )));
            }
            targets.push(TargetOutcome {
                label: target.label(),
                value,
                target: target.target,
                tolerance: target.tolerance,
            });
        }
        Ok(ExperimentOutcome {
            name: experiment.name.clone(),
            run,
            signals,
            targets,
        })
    }
}

/// Every residual finite (finding 17: a NaN or overflowing model value made the cost NaN or inf
/// without a word): the first that is not is named with its time and values.
fn check_finite(experiment: &str, signals: &[SignalOutcome]) -> Result<()> {
    for signal in signals {
        if let Some(k) = signal.residuals.iter().position(|r| !r.is_finite()) {
            return Err(Error::System(format!(
                "experiment `{experiment}`: signal `{}` at t = {}: model {} against measured {} gives the residual {}, not a finite number",
                signal.label,
                num(signal.time[k]),
                num(signal.model[k]),
                num(signal.measured[k]),
                num(signal.residuals[k])
            )));
        }
    }
    Ok(())
}

fn check_data_names(config: &Config, data: &BTreeMap<String, PathBuf>) -> Result<()> {
    for name in data.keys() {
        if !config.experiments.iter().any(|e| &e.name == name) {
            return Err(Error::Usage(format!(
                "--data {name}=...: no experiment `{name}` (experiments: {})",
                config.experiment_list()
            )));
        }
    }
    Ok(())
}

/// The experiment of the fit from its config and its prepared run: signals and targets checked
/// against the recorded and measured columns.
fn experiment_of(
    e: &ExperimentConfig,
    ready: Prepared,
    system_path: &std::path::Path,
) -> Result<Experiment> {
    let key = &ready.key;
    let columns = &ready.columns;
    let mut signals = Vec::new();
    for s in &e.signals {
        if !columns.contains(&s.model) {
            return Err(Error::Usage(format!(
                "{key}: signal model = `{}` is not a recorded column of {} (columns: {})",
                s.model,
                system_path.display(),
                listing(columns)
            )));
        }
        let table = ready
            .measured
            .as_ref()
            .expect("checked: signals need measured");
        let path = ready.measured_path.as_ref().expect("with the table");
        let measured_name = s.measured_column();
        let measured_column = table.column_index(measured_name).ok_or_else(|| {
            Error::Usage(format!(
                "{key}: measured file {} has no column `{measured_name}` (columns: {})",
                path.display(),
                listing(&table.names)
            ))
        })?;
        if table.len() < 2 {
            return Err(Error::Usage(format!(
                "{key}: measured file {} has {} rows, expected at least 2",
                path.display(),
                table.len()
            )));
        }
        signals.push(Signal {
            model: s.model.clone(),
            measured: measured_name.to_string(),
            measured_column,
            weight: s.weight,
            scale: s.scale,
            window: s.window,
        });
    }
    for t in &e.targets {
        for column in [&t.reference, &t.actual].into_iter().flatten() {
            if !columns.contains(column) {
                return Err(Error::Usage(format!(
                    "{key}: target `{}`: `{column}` is not a recorded column (columns: {})",
                    t.label(),
                    listing(columns)
                )));
            }
        }
    }
    Ok(Experiment {
        name: e.name.clone(),
        measured_span: ready.measured_span().unwrap_or((0.0, 0.0)),
        options: ready.options,
        measured_path: ready.measured_path,
        measured: ready.measured.map(InputTable::from_results),
        signals,
        targets: e.targets.clone(),
        target_columns: target_columns(e),
    })
}

/// The signals of one run compared as the rows come (an [`Observer`]): per signal the grid points
/// in its window and the measured span, the model's and the measured value and the residual.
struct Comparison<'e> {
    experiment: &'e Experiment,
    /// The record column of each signal's model.
    columns: Vec<usize>,
    outcomes: Vec<SignalOutcome>,
}

impl<'e> Comparison<'e> {
    fn new(experiment: &'e Experiment) -> Comparison<'e> {
        let outcomes = experiment
            .signals
            .iter()
            .map(|signal| SignalOutcome {
                label: if signal.model == signal.measured {
                    signal.model.clone()
                } else {
                    format!("{} vs measured {}", signal.model, signal.measured)
                },
                time: Vec::new(),
                model: Vec::new(),
                measured: Vec::new(),
                residuals: Vec::new(),
            })
            .collect();
        Comparison {
            experiment,
            columns: Vec::new(),
            outcomes,
        }
    }

    /// The outcomes, each with at least one point.
    fn finish(self) -> Result<Vec<SignalOutcome>> {
        let (first, last) = self.experiment.measured_span;
        for (signal, outcome) in self.experiment.signals.iter().zip(&self.outcomes) {
            if outcome.time.is_empty() {
                return Err(Error::Usage(format!(
                    "experiment `{}`: signal `{}`: no point of the communication grid lies in the window {:?} and the measured time span [{}, {}]",
                    self.experiment.name,
                    signal.model,
                    signal.window,
                    num(first),
                    num(last)
                )));
            }
        }
        Ok(self.outcomes)
    }
}

impl Observer for Comparison<'_> {
    fn start(&mut self, columns: &[Column]) -> cosim::Result<()> {
        self.columns = self
            .experiment
            .signals
            .iter()
            .map(|signal| {
                columns
                    .iter()
                    .position(|c| c.name == signal.model)
                    .ok_or_else(|| {
                        cosim::Error::Usage(format!("no column `{}` in the run", signal.model))
                    })
            })
            .collect::<cosim::Result<_>>()?;
        Ok(())
    }

    fn record(&mut self, time: f64, values: &[f64]) -> cosim::Result<()> {
        let (first, last) = self.experiment.measured_span;
        if time < first - 1e-12 || time > last + 1e-12 {
            return Ok(());
        }
        let table = self.experiment.measured.as_ref();
        for ((signal, outcome), &column) in self
            .experiment
            .signals
            .iter()
            .zip(&mut self.outcomes)
            .zip(&self.columns)
        {
            if !in_window(signal.window, time) {
                continue;
            }
            let Some(table) = table else { continue };
            let measured = table.value(signal.measured_column, time, true);
            let model = values[column];
            outcome.time.push(time);
            outcome.model.push(model);
            outcome.measured.push(measured);
            outcome
                .residuals
                .push(signal.weight * (model - measured) / signal.scale);
        }
        Ok(())
    }
}

/// The residual vector of a set of outcomes: every signal's residuals, then every target's
/// (value - target) / tolerance.
pub fn flatten(outcomes: &[ExperimentOutcome]) -> Vec<f64> {
    let mut residuals = Vec::new();
    for outcome in outcomes {
        for signal in &outcome.signals {
            residuals.extend_from_slice(&signal.residuals);
        }
        for target in &outcome.targets {
            residuals.push((target.value - target.target) / target.tolerance);
        }
    }
    residuals
}

/// Every fitted parameter must be a Real parameter of a component of the system.
fn check_fitted_parameters(config: &Config, system: &SystemFile) -> Result<()> {
    let mut descriptions = BTreeMap::new();
    for (index, parameter) in config.parameters.iter().enumerate() {
        let key = format!("calibration config: parameters[{index}].name");
        let (component, variable) = parameter.name.split_once('.').expect("checked");
        let Some(c) = system.system.component(component) else {
            return Err(Error::Usage(format!(
                "{key}: `{}`: the system has no component `{component}` (components: {})",
                parameter.name,
                system
                    .system
                    .components
                    .iter()
                    .map(|c| c.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            )));
        };
        if !descriptions.contains_key(component) {
            descriptions.insert(
                component.to_string(),
                read_model_description_from_fmu(&system.component_path(c))?,
            );
        }
        let description = &descriptions[component];
        let Some(scalar) = description.variable(variable) else {
            return Err(Error::Usage(format!(
                "{key}: `{}`: component `{component}` has no variable `{variable}`",
                parameter.name
            )));
        };
        // The typed parameter tables tag descriptions `[E; fittable] ...`: say so when a fit
        // touches a parameter its model does not call fittable (allowed: the user decides).
        if let Some(tag) = scalar
            .description
            .as_deref()
            .and_then(|d| d.strip_prefix('['))
            .and_then(|d| d.split_once(']'))
            .map(|(tag, _)| tag)
            && !tag.contains("fittable")
        {
            log::warn!(
                "{}: the model does not mark this parameter fittable (its source tag is [{tag}])",
                parameter.name
            );
        }
        // Finding 4: an input (`valve[1].u`) or an output is not a parameter: a fit would set it
        // once and the run would overwrite it (an input from its connection or table).
        if scalar.value.base_type() != BaseType::Real || scalar.causality != Causality::Parameter {
            return Err(Error::Usage(format!(
                "{key}: `{}`: expected a Real parameter (causality parameter), the variable is a {:?} of causality {:?}",
                parameter.name,
                scalar.value.base_type(),
                scalar.causality
            )));
        }
    }
    Ok(())
}

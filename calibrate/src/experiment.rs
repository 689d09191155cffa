//! One configured experiment made ready to run, shared by the fit (`objective.rs`) and by
//! `--check` and `pamsim design` (`identifiability.rs`): its run options (inputs, overrides,
//! grid, algorithm), its measured file read and checked, the columns a run records, and the
//! bounds of `limits.rs` applied before anything runs.
//!
//! A measured file (issue 20 findings 4 and 17) must have strictly increasing, finite times, and
//! every column the experiment uses (signals, `replay`) finite values within
//! [`limits::MAX_MAGNITUDE`]; a refusal names the file, the line, the column and the values.
//! `replay` drives inputs of the system by measured columns (a logged closed loop replayed open
//! loop): the table is checked by the same rule as `pamsim run --input` (cosim: every column an
//! unconnected input of the system, once).

use std::collections::BTreeMap;
use std::path::PathBuf;

use super::config::{Config, ExperimentConfig, parameter_text};
use crate::{Error, Result, limits};
use cosim::algorithms::{Grid, RunOptions, RunResult, Simulation, num};
use cosim::results::{InputTable, Results};
use cosim::simulation::{IlcObserver, MemoryRecorder, Observer};
use ssp::SystemFile;

/// An experiment ready to run.
pub(crate) struct Prepared {
    /// `experiments `NAME``, for messages.
    pub key: String,
    pub options: RunOptions,
    pub measured_path: Option<PathBuf>,
    /// The measured table, when the file was needed or exists.
    pub measured: Option<Results>,
    /// The columns a run of the system records.
    pub columns: Vec<String>,
    pub grid: Grid,
}

impl Prepared {
    /// The measured file's first and last time.
    pub fn measured_span(&self) -> Option<(f64, f64)> {
        let table = self.measured.as_ref()?;
        let time = table.time();
        time.first().copied().zip(time.last().copied())
    }

    /// Grid points of this experiment's runs within `window` and the measured span: the most
    /// residuals one signal gives (before the run, for the bounds).
    pub fn points_in(&self, window: Option<[f64; 2]>) -> u64 {
        let (mut from, mut to) = (self.grid.start, self.grid.stop);
        if let Some([a, b]) = window {
            (from, to) = (from.max(a), to.min(b));
        }
        if let Some((a, b)) = self.measured_span() {
            (from, to) = (from.max(a), to.min(b));
        }
        if to < from {
            return 0;
        }
        ((to - from) / self.grid.step).floor() as u64 + 2
    }
}

/// The measured file of experiment `e` (after `--data`).
pub(crate) fn measured_path(
    config: &Config,
    e: &ExperimentConfig,
    data: &BTreeMap<String, PathBuf>,
) -> Option<PathBuf> {
    data.get(&e.name)
        .cloned()
        .or_else(|| e.measured.as_ref().map(|p| config.resolve(p)))
}

/// Prepares experiment `e` of `config` on `system`. The measured file is read when `needed` or
/// when it exists (`--check` runs without one).
pub(crate) fn prepare(
    config: &Config,
    e: &ExperimentConfig,
    data: &BTreeMap<String, PathBuf>,
    system: &SystemFile,
    needed: bool,
) -> Result<Prepared> {
    let key = format!("experiments `{}`", e.name);
    let mut options = experiment_options(config, e, &key)?;
    let measured_path = measured_path(config, e, data);
    let measured = match &measured_path {
        Some(path) if needed || path.exists() || !e.replay.is_empty() => {
            let table = Results::read_csv(path)?;
            let used: Vec<&str> = e
                .signals
                .iter()
                .map(|s| s.measured_column())
                .chain(e.replay.values().map(String::as_str))
                .collect();
            check_measured(path, &table, &used)?;
            Some(table)
        }
        _ => None,
    };
    if let (Some(table), Some(path)) = (&measured, &measured_path)
        && !e.replay.is_empty()
    {
        options.inputs = Some(replay_table(&key, path, table, &e.replay)?);
    }
    // Instantiated, not run: the recorded columns, the inputs checked, the grid bounded.
    let simulation = Simulation::new(system, options.clone())
        .map_err(|error| Error::Usage(format!("{key}: {error}")))?;
    Ok(Prepared {
        key,
        options,
        measured_path,
        measured,
        columns: simulation.column_names(),
        grid: simulation.grid(),
    })
}

/// The measured columns `replay` names, as an input table under the system inputs' names.
fn replay_table(
    key: &str,
    path: &std::path::Path,
    table: &Results,
    replay: &BTreeMap<String, String>,
) -> Result<InputTable> {
    let mut picked = Vec::new();
    for (input, column) in replay {
        let index = table.column_index(column).ok_or_else(|| {
            Error::Usage(format!(
                "{key}.replay.\"{input}\": measured file {} has no column `{column}`",
                path.display()
            ))
        })?;
        picked.push(index + 1);
    }
    let mut replayed = Results::new(replay.keys().cloned().collect());
    let mut row = Vec::with_capacity(picked.len());
    for i in 0..table.len() {
        let values = table.row(i);
        row.clear();
        row.extend(picked.iter().map(|&k| values[k]));
        replayed.push_row(values[0], &row);
    }
    Ok(InputTable::from_results_at(
        replayed,
        format!("{key}.replay (columns of {})", path.display()),
    ))
}

/// Times strictly increasing and finite; the `used` columns finite within the limit.
pub(crate) fn check_measured(path: &std::path::Path, table: &Results, used: &[&str]) -> Result<()> {
    let columns: Vec<(usize, &str)> = used
        .iter()
        .filter_map(|name| table.column_index(name).map(|k| (k + 1, *name)))
        .collect();
    let mut previous: Option<f64> = None;
    for i in 0..table.len() {
        let row = table.row(i);
        // Line 1 is the header.
        let line = i + 2;
        let time = row[0];
        if !limits::in_range(time) {
            return Err(Error::Usage(format!(
                "{}: line {line}, column 1 (time): {} is not a finite time within +-{:e} s",
                path.display(),
                num(time),
                limits::MAX_MAGNITUDE
            )));
        }
        if let Some(before) = previous
            && time <= before
        {
            return Err(Error::Usage(format!(
                "{}: line {line}: time {} {} the previous row's {} (line {}): measured times must increase strictly",
                path.display(),
                num(time),
                if time == before {
                    "repeats"
                } else {
                    "is before"
                },
                num(before),
                line - 1
            )));
        }
        previous = Some(time);
        for &(k, name) in &columns {
            if !limits::in_range(row[k]) {
                return Err(Error::Usage(format!(
                    "{}: line {line}, column {} `{name}`: {} is not a finite number within +-{:e}",
                    path.display(),
                    k + 1,
                    num(row[k]),
                    limits::MAX_MAGNITUDE
                )));
            }
        }
    }
    Ok(())
}

/// One run of `system` keeping only `columns` (and the ILC summary), `also` watching it: what a
/// calibration keeps of a run (issue 20 finding 8: every column of every run was kept).
pub(crate) fn run_keeping(
    system: &SystemFile,
    options: RunOptions,
    columns: &[String],
    also: Option<&mut dyn Observer>,
) -> cosim::Result<RunResult> {
    let mut simulation = Simulation::new(system, options)?;
    let mut recorder = MemoryRecorder::columns(columns);
    let mut ilc = IlcObserver::new();
    let outcome = match also {
        Some(observer) => simulation.run_with(&mut [observer, &mut recorder, &mut ilc]),
        None => simulation.run_with(&mut [&mut recorder, &mut ilc]),
    };
    Ok(RunResult {
        results: recorder.into_results(),
        stop: outcome.stop,
        steps: outcome.steps,
        ilc: ilc.into_summary(),
        wall_time: outcome.wall_time,
    })
}

/// The columns the targets of `e` read (rmse, max_error, rise_time), once each.
pub(crate) fn target_columns(e: &ExperimentConfig) -> Vec<String> {
    let mut columns: Vec<String> = Vec::new();
    for t in &e.targets {
        for column in [&t.reference, &t.actual].into_iter().flatten() {
            if !columns.contains(column) {
                columns.push(column.clone());
            }
        }
    }
    columns
}

/// `options` for one run with `values` of the fitted parameters `names` (appended as overrides),
/// without a progress bar.
pub(crate) fn at_values(options: &RunOptions, names: &[String], values: &[f64]) -> RunOptions {
    let mut options = options.clone();
    options.progress = false;
    (options.parameters).extend(
        (names.iter())
            .zip(values)
            .map(|(name, value)| (name.clone(), format!("{value:?}"))),
    );
    options
}

/// The run options of one configured experiment (its inputs, parameters, grid and algorithm);
/// `key` names the experiment in messages.
pub(crate) fn experiment_options(
    config: &Config,
    e: &ExperimentConfig,
    key: &str,
) -> Result<RunOptions> {
    let inputs = (e.input.as_ref())
        .map(|p| InputTable::read(&config.resolve(p)))
        .transpose()?;
    let mut parameters = Vec::new();
    for (name, value) in &e.parameters {
        let text = parameter_text(value).map_err(|what| {
            Error::Usage(format!(
                "calibration config: {key}.parameters.{name}: {what}"
            ))
        })?;
        parameters.push((name.clone(), text));
    }
    Ok(RunOptions {
        start_time: e.start_time,
        stop_time: e.stop_time,
        step_size: e.step,
        decimation: 1,
        inputs,
        parameters,
        algorithm: e.algorithm.map(|a| a.algorithm()).unwrap_or_default(),
        ..RunOptions::default()
    })
}

/// The bounds of a problem of `parameters` fitted parameters over prepared experiments (each with
/// its config): the residual count and the recorded rows within [`limits::MAX_RESIDUALS`]. A run
/// keeps the columns of every step when `keeps_every_column` (the probe) or when a target reads
/// recorded columns (rmse, max_error, rise_time).
pub(crate) fn check_bounds(
    experiments: &[(&Prepared, &ExperimentConfig)],
    parameters: usize,
    keeps_every_column: bool,
) -> Result<()> {
    let mut residuals: u64 = 0;
    for (prepared, e) in experiments {
        for signal in &e.signals {
            residuals = residuals.saturating_add(prepared.points_in(signal.window));
        }
        let records = keeps_every_column
            || (e.targets.iter()).any(|t| t.reference.is_some() || t.actual.is_some());
        let steps = prepared.grid.steps();
        if records && steps > limits::MAX_RESIDUALS as u64 {
            return Err(Error::Usage(format!(
                "{}: {steps} steps of {} s to {} s: its runs keep columns of every step, more than the limit of {} rows",
                prepared.key,
                num(prepared.grid.step),
                num(prepared.grid.stop),
                limits::MAX_RESIDUALS
            )));
        }
        limits::residuals(residuals, parameters)
            .map_err(|what| Error::Usage(format!("{}: {what}", prepared.key)))?;
    }
    Ok(())
}

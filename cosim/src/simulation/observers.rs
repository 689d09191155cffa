//! What watches a run: the [`Observer`] trait and the observers pamsim ships: the in-memory
//! recorder ([`MemoryRecorder`]), the ILC summary ([`IlcObserver`]) and the progress bar
//! ([`ProgressObserver`]). The CSV recorder is [`crate::results::CsvRecorder`].

use std::time::{Duration, Instant};

use model_description::{BaseType, Causality};

use super::Stop;
use super::network::Source;
use crate::results::{InputTable, Results};
use crate::{Error, Result};

/// One record column (after `time`): an output of a component, or a connected input (recorded
/// with the value of its source).
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    /// `component.variable`.
    pub name: String,
    pub component: String,
    pub variable: String,
    pub base_type: BaseType,
    pub causality: Causality,
    /// The Real variable's unit, if declared.
    pub unit: Option<String>,
}

/// The values of every column at one time, read on demand (nothing is copied unless asked).
#[derive(Clone, Copy)]
pub struct Row<'a> {
    pub(crate) sources: &'a [Source],
    pub(crate) outputs: &'a [f64],
    pub(crate) table: Option<&'a InputTable>,
    pub(crate) time: f64,
}

impl std::fmt::Debug for Row<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Row")
            .field("time", &self.time)
            .field("columns", &self.len())
            .finish()
    }
}

impl Row<'_> {
    pub fn len(&self) -> usize {
        self.sources.len()
    }

    pub fn is_empty(&self) -> bool {
        self.sources.is_empty()
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    /// The value of column `index` (an index into [`Observer::start`]'s columns).
    pub fn get(&self, index: usize) -> f64 {
        self.value(self.sources[index])
    }

    #[inline]
    fn value(&self, source: Source) -> f64 {
        match source {
            Source::Slot(slot) => self.outputs[slot],
            Source::Table(column) => self.table_value(column),
        }
    }

    #[cold]
    fn table_value(&self, column: usize) -> f64 {
        self.table
            .map(|t| t.value(column, self.time, true))
            .unwrap_or(0.0)
    }

    /// Every column's value, appended to `into`.
    pub fn extend_into(&self, into: &mut Vec<f64>) {
        into.extend(self.sources.iter().map(|&source| self.value(source)));
    }
}

/// Something that watches a run: the loop calls it and knows nothing else about it.
///
/// Order of calls: [`start`](Observer::start) once, then [`step`](Observer::step) at the start
/// time and after every communication step, [`record`](Observer::record) for the recorded rows
/// (the start, every `decimation`-th step, the last), and [`finish`](Observer::finish) once. An
/// `Err` from an observer ends the run as failed.
pub trait Observer {
    /// The record columns, in the order of every row.
    fn start(&mut self, columns: &[Column]) -> Result<()> {
        let _ = columns;
        Ok(())
    }

    /// Every step's values (and the start's), not copied.
    fn step(&mut self, row: &Row<'_>) -> Result<()> {
        let _ = row;
        Ok(())
    }

    /// A recorded row: `time` and one value per column.
    fn record(&mut self, time: f64, values: &[f64]) -> Result<()> {
        let _ = (time, values);
        Ok(())
    }

    /// The run ended (finished, discarded, failed or interrupted).
    fn finish(&mut self, stop: &Stop) -> Result<()> {
        let _ = stop;
        Ok(())
    }
}

/// Keeps the recorded rows in memory: every column, or the columns asked for.
#[derive(Debug, Default)]
pub struct MemoryRecorder {
    wanted: Option<Vec<String>>,
    picked: Vec<usize>,
    results: Results,
    scratch: Vec<f64>,
}

impl MemoryRecorder {
    /// Every column.
    pub fn all() -> MemoryRecorder {
        MemoryRecorder::default()
    }

    /// Only these columns (`component.variable`), in this order; a name that is not a column
    /// fails the run at its start.
    pub fn columns(names: &[impl AsRef<str>]) -> MemoryRecorder {
        MemoryRecorder {
            wanted: Some(names.iter().map(|n| n.as_ref().to_string()).collect()),
            ..MemoryRecorder::default()
        }
    }

    pub fn results(&self) -> &Results {
        &self.results
    }

    pub fn into_results(self) -> Results {
        self.results
    }
}

impl Observer for MemoryRecorder {
    fn start(&mut self, columns: &[Column]) -> Result<()> {
        match &self.wanted {
            None => {
                self.picked = (0..columns.len()).collect();
            }
            Some(wanted) => {
                self.picked = wanted
                    .iter()
                    .map(|name| {
                        columns.iter().position(|c| &c.name == name).ok_or_else(|| {
                            Error::Usage(format!(
                                "no column `{name}` in the results (a numeric output or connected input, `component.variable`)"
                            ))
                        })
                    })
                    .collect::<Result<_>>()?;
            }
        }
        self.results = Results::new(
            self.picked
                .iter()
                .map(|&k| columns[k].name.clone())
                .collect(),
        );
        Ok(())
    }

    fn record(&mut self, time: f64, values: &[f64]) -> Result<()> {
        if self.wanted.is_none() {
            self.results.push_row(time, values);
        } else {
            self.scratch.clear();
            self.scratch.extend(self.picked.iter().map(|&k| values[k]));
            self.results.push_row(time, &self.scratch);
        }
        Ok(())
    }
}

/// RMSE per axis per trial, read from an ILC controller's `trial` and `rmse[i]` outputs.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct IlcSummary {
    pub component: String,
    /// Column names, e.g. `rmse[1]`.
    pub axes: Vec<String>,
    /// (finished trial number, RMSE per axis in [`IlcSummary::unit`]) read when `trial` increments.
    pub trials: Vec<(i32, Vec<f64>)>,
    /// Unit of the RMSE values: `deg` when the FMU's `rmse[i]` are in rad (converted), else the FMU's unit.
    pub unit: String,
    /// Factor from the FMU's unit to [`IlcSummary::unit`] (180/pi for rad).
    pub scale: f64,
}

impl IlcSummary {
    pub fn table(&self) -> String {
        let mut text = format!(
            "RMSE per axis per trial ({}; {}):\n{:>6}",
            self.component, self.unit, "trial"
        );
        for axis in &self.axes {
            text.push_str(&format!(" {axis:>12}"));
        }
        text.push('\n');
        for (trial, values) in &self.trials {
            text.push_str(&format!("{trial:>6}"));
            for value in values {
                text.push_str(&format!(" {value:>12.5}"));
            }
            text.push('\n');
        }
        text
    }
}

/// Builds the [`IlcSummary`] of a run with an ILC controller: a component with an Integer output
/// `trial` and Real outputs `rmse[1]`, `rmse[2]`, ...; the RMSE is read each time `trial`
/// increments. Keeps only the table (a few numbers per trial).
#[derive(Debug, Default)]
pub struct IlcObserver {
    trial_column: Option<usize>,
    axis_columns: Vec<usize>,
    last_trial: Option<f64>,
    summary: Option<IlcSummary>,
}

impl IlcObserver {
    pub fn new() -> IlcObserver {
        IlcObserver::default()
    }

    /// The summary, `None` when the system has no ILC controller.
    pub fn summary(&self) -> Option<&IlcSummary> {
        self.summary.as_ref()
    }

    pub fn into_summary(self) -> Option<IlcSummary> {
        self.summary
    }
}

impl Observer for IlcObserver {
    fn start(&mut self, columns: &[Column]) -> Result<()> {
        let output = |component: &str, variable: &str, base_type: BaseType| {
            columns.iter().position(|c| {
                c.component == component
                    && c.variable == variable
                    && c.causality == Causality::Output
                    && c.base_type == base_type
            })
        };
        for candidate in columns.iter().filter(|c| c.variable == "trial") {
            let Some(trial) = output(&candidate.component, "trial", BaseType::Integer) else {
                continue;
            };
            let axes: Vec<usize> = (1..)
                .map_while(|axis| {
                    output(
                        &candidate.component,
                        &format!("rmse[{axis}]"),
                        BaseType::Real,
                    )
                })
                .collect();
            if axes.is_empty() {
                continue;
            }
            let (unit, scale) = match columns[axes[0]].unit.as_deref() {
                Some("rad") => ("deg".to_string(), 180.0 / std::f64::consts::PI),
                other => (other.unwrap_or("").to_string(), 1.0),
            };
            self.summary = Some(IlcSummary {
                component: candidate.component.clone(),
                axes: axes.iter().map(|&k| columns[k].variable.clone()).collect(),
                trials: Vec::new(),
                unit,
                scale,
            });
            self.trial_column = Some(trial);
            self.axis_columns = axes;
            break;
        }
        Ok(())
    }

    fn step(&mut self, row: &Row<'_>) -> Result<()> {
        let (Some(column), Some(summary)) = (self.trial_column, self.summary.as_mut()) else {
            return Ok(());
        };
        let trial = row.get(column);
        if let Some(previous) = self.last_trial
            && trial > previous
        {
            summary.trials.push((
                previous as i32,
                self.axis_columns
                    .iter()
                    .map(|&k| row.get(k) * summary.scale)
                    .collect(),
            ));
        }
        self.last_trial = Some(trial);
        Ok(())
    }
}

/// A progress bar on stderr (indicatif), shown only on a terminal and only once the run has taken
/// a second; it looks at the clock once every 256 steps.
#[derive(Debug)]
pub struct ProgressObserver {
    start: f64,
    stop: f64,
    began: Instant,
    steps: u64,
    bar: Option<indicatif::ProgressBar>,
    enabled: bool,
}

const PROGRESS_UNITS: u64 = 1000;

impl ProgressObserver {
    /// A bar from `start` to `stop` (simulated time); `enabled` false makes it do nothing.
    pub fn new(start: f64, stop: f64, enabled: bool) -> ProgressObserver {
        use std::io::IsTerminal;
        ProgressObserver {
            start,
            stop,
            began: Instant::now(),
            steps: 0,
            bar: None,
            enabled: enabled && std::io::stderr().is_terminal(),
        }
    }
}

impl ProgressObserver {
    /// Whether it can show anything (asked for, and stderr is a terminal).
    pub fn is_enabled(&self) -> bool {
        self.enabled
    }
}

impl Observer for ProgressObserver {
    fn step(&mut self, row: &Row<'_>) -> Result<()> {
        self.steps += 1;
        if !self.enabled || !self.steps.is_multiple_of(256) {
            return Ok(());
        }
        if self.bar.is_none() {
            if self.began.elapsed() < Duration::from_secs(1) {
                return Ok(());
            }
            let bar = indicatif::ProgressBar::new(PROGRESS_UNITS);
            bar.set_style(
                indicatif::ProgressStyle::with_template(
                    "[{bar:40}] {percent:>3}%  {msg}  {elapsed} elapsed, ~{eta} left",
                )
                .expect("a valid template")
                .progress_chars("#>."),
            );
            self.bar = Some(bar);
        }
        if let Some(bar) = &self.bar {
            let span = self.stop - self.start;
            let fraction = if span > 0.0 {
                ((row.time - self.start) / span).clamp(0.0, 1.0)
            } else {
                1.0
            };
            bar.set_position((fraction * PROGRESS_UNITS as f64) as u64);
            bar.set_message(format!("t = {:.3} s", row.time));
        }
        Ok(())
    }

    fn finish(&mut self, _stop: &Stop) -> Result<()> {
        if let Some(bar) = self.bar.take() {
            bar.finish_and_clear();
        }
        Ok(())
    }
}

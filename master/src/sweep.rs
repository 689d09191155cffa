//! Parameter sweeps: the same system run once per parameter combination, in parallel on all cores,
//! each run with its own extracted FMUs and instances.

use std::path::Path;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use crate::algorithms::{RunOptions, RunResult, Simulation};
use crate::system::SystemFile;
use crate::{Error, Result};

/// One sweep dimension: `component.variable` and its values (as text).
#[derive(Debug, Clone, PartialEq)]
pub struct SweepParameter {
    pub name: String,
    pub values: Vec<String>,
}

impl SweepParameter {
    /// Parses `name=v1,v2,...`.
    pub fn parse(text: &str) -> Result<SweepParameter> {
        let (name, values) = text
            .split_once('=')
            .ok_or_else(|| Error::Usage(format!("`{text}` is not name=v1,v2,...")))?;
        let values: Vec<String> = values
            .split(',')
            .map(|v| v.trim().to_string())
            .filter(|v| !v.is_empty())
            .collect();
        if name.trim().is_empty() || values.is_empty() {
            return Err(Error::Usage(format!("`{text}` is not name=v1,v2,...")));
        }
        Ok(SweepParameter {
            name: name.trim().to_string(),
            values,
        })
    }
}

/// All combinations (cartesian product, first parameter slowest).
pub fn combinations(parameters: &[SweepParameter]) -> Vec<Vec<(String, String)>> {
    let mut all = vec![Vec::new()];
    for parameter in parameters {
        let mut next = Vec::new();
        for prefix in &all {
            for value in &parameter.values {
                let mut combination: Vec<(String, String)> = prefix.clone();
                combination.push((parameter.name.clone(), value.clone()));
                next.push(combination);
            }
        }
        all = next;
    }
    all
}

/// Runs every combination; results in combination order. `jobs` 0 means all cores.
/// One run of a sweep: its parameter values and its outcome.
pub type SweepOutcome = (Vec<(String, String)>, Result<RunResult>);

pub fn run_sweep(
    path: &Path,
    base: &RunOptions,
    parameters: &[SweepParameter],
    jobs: usize,
) -> Vec<SweepOutcome> {
    let runs = combinations(parameters);
    let jobs = if jobs == 0 {
        std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1)
    } else {
        jobs
    }
    .min(runs.len())
    .max(1);
    let next = AtomicUsize::new(0);
    let slots: Vec<Mutex<Option<Result<RunResult>>>> =
        runs.iter().map(|_| Mutex::new(None)).collect();
    std::thread::scope(|scope| {
        for _ in 0..jobs {
            scope.spawn(|| {
                loop {
                    let index = next.fetch_add(1, Ordering::SeqCst);
                    if index >= runs.len() {
                        break;
                    }
                    let mut options = base.clone();
                    options.progress = false;
                    options.parameters.extend(runs[index].iter().cloned());
                    let outcome = SystemFile::open_any(path)
                        .and_then(|file| Simulation::new(&file, options))
                        .map(Simulation::run);
                    *slots[index]
                        .lock()
                        .expect("no panics while holding the lock") = Some(outcome);
                }
            });
        }
    });
    runs.into_iter()
        .zip(slots)
        .map(|(combination, slot)| {
            (
                combination,
                slot.into_inner()
                    .ok()
                    .flatten()
                    .unwrap_or_else(|| Err(Error::System("run did not finish".into()))),
            )
        })
        .collect()
}

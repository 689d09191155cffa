//! `pamsim calibrate CONFIG.toml`: fits parameters of any FMU or SSP system to measured CSV logs
//! and to scalar targets of its runs.
//!
//! - [`config`]: the TOML config and its checks (errors name the key and what was expected);
//! - [`objective`]: the experiments run in-process with the fitted values as parameter overrides,
//!   turned into one residual vector;
//! - [`optimizer`]: start point + Latin hypercube, then Levenberg-Marquardt, evaluations in
//!   parallel, a CSV log of every evaluation that `--resume` continues, a time budget;
//! - [`report`]: `fitted.ssv`, sensitivities, 95 % intervals and correlations from the Jacobian at
//!   the optimum, `report.md`, plots.
//!
//! See `docs/calibrate.md` for the workflow.

pub mod check;
pub mod config;
pub mod design;
pub mod design_report;
pub mod error;
pub mod evaluation_log;
mod experiment;
pub mod identifiability;
pub mod intervals;
pub mod limits;
pub mod objective;
pub mod optimizer;
mod paths;
pub mod report;
pub mod statistics;
pub mod targets;

use std::collections::BTreeMap;
use std::path::PathBuf;

use nalgebra::DMatrix;

pub use config::Config;
pub use error::{Error, Result};
use objective::Objective;
use optimizer::{EvaluationLog, Evaluator, Search, search};
use report::{ReportInput, Statistics, statistics, write_report};

/// What a calibration is asked to do: the config and the overrides of `pamsim calibrate`.
#[derive(Debug, Clone, Default)]
pub struct CalibrateOptions {
    /// The calibration config (TOML; see docs/calibrate.md).
    pub config: PathBuf,
    /// Output folder (default: the config's `output`, else `<config stem>-calibration` beside it).
    pub out_dir: Option<PathBuf>,
    /// Replace an experiment's measured file: `NAME=FILE.csv` (repeat).
    pub data: Vec<String>,
    /// Continue from the output folder's evaluations.csv.
    pub resume: bool,
    /// Wall-time budget in seconds (overrides the config's optimizer.time_budget).
    pub time_budget: Option<f64>,
    /// Most evaluations (overrides optimizer.max_evaluations).
    pub max_evaluations: Option<usize>,
    /// Parallel runs (overrides optimizer.jobs; 0: all cores).
    pub jobs: Option<usize>,
    /// No progress bar (it is shown only when stderr is a terminal anyway).
    pub no_progress: bool,
}

/// What a calibration found.
#[derive(Debug)]
pub struct Calibration {
    pub names: Vec<String>,
    pub search: Search,
    pub statistics: Statistics,
    pub evaluations: usize,
    pub out_dir: PathBuf,
    pub written: Vec<PathBuf>,
}

/// What makes a log belong to a calibration problem (issue 20 finding 4: `--resume` after narrowing
/// the bounds or with another `--data` reused the old costs): a SHA-256 (first 16 bytes, hex) of the
/// config file's bytes (parameters, bounds, targets) and of every experiment's measured and input
/// data as used (`--data` included).
fn problem_fingerprint(
    config_path: &std::path::Path,
    config: &Config,
    data: &BTreeMap<String, PathBuf>,
) -> Result<String> {
    use sha2::{Digest, Sha256};
    let read = |path: &std::path::Path| {
        fmi_import::archive::read_user_file(path, fmi_import::archive::USER_FILE_LIMIT)
    };
    let mut hash = Sha256::new();
    let mut field = |name: &str, bytes: &[u8]| {
        hash.update((name.len() as u64).to_le_bytes());
        hash.update(name.as_bytes());
        hash.update((bytes.len() as u64).to_le_bytes());
        hash.update(bytes);
    };
    field("config", &read(config_path)?);
    for experiment in &config.experiments {
        let measured = data
            .get(&experiment.name)
            .cloned()
            .or_else(|| experiment.measured.as_ref().map(|m| config.resolve(m)));
        for (what, path) in [
            ("measured", measured),
            (
                "input",
                experiment.input.as_ref().map(|i| config.resolve(i)),
            ),
        ] {
            if let Some(path) = path {
                field(what, &read(&path)?);
            }
        }
    }
    Ok(hash.finalize()[..16]
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect())
}

fn parse_data(data: &[String]) -> Result<BTreeMap<String, PathBuf>> {
    let mut map = BTreeMap::new();
    for item in data {
        let (name, file) = item.split_once('=').ok_or_else(|| {
            Error::Usage(format!(
                "--data `{item}`: expected NAME=FILE (an experiment name)"
            ))
        })?;
        map.insert(name.trim().to_string(), PathBuf::from(file.trim()));
    }
    Ok(map)
}

/// `--out-dir`, else the config's `output`, else `<config stem>-calibration` beside it.
pub fn out_dir_of(args: &CalibrateOptions, config: &Config) -> PathBuf {
    args.out_dir.clone().unwrap_or_else(|| {
        config.output.as_ref().map_or_else(
            || beside_config(&args.config, config, "calibration"),
            |o| config.resolve(o),
        )
    })
}

/// `<config stem>-<what>` in the config's folder (the default output folders).
pub(crate) fn beside_config(path: &std::path::Path, config: &Config, what: &str) -> PathBuf {
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "config".into());
    config.base.join(format!("{stem}-{what}"))
}

/// `pamsim calibrate --check`: the identifiability check of the options' config at its start
/// point and `points` points across the bounds (`tolerance`: see [`check::check`]), written to
/// the output folder; returns the check and the files written.
pub fn run_check(
    args: &CalibrateOptions,
    points: usize,
    tolerance: f64,
) -> Result<(check::Check, Vec<PathBuf>)> {
    limits::count("--check-points", points, limits::MAX_POINTS)
        .map_err(|(key, what)| Error::Usage(format!("{key}: {what}")))?;
    let (config, data, out) = read_with_overrides(args)?;
    let found = check::check(&config, &data, points, tolerance)?;
    let written = check::write(&found, &out)?;
    Ok((found, written))
}

/// The config with the command line's overrides (each within its limit), the `--data` files and
/// the output folder, checked before anything is written: no output is one of the inputs.
fn read_with_overrides(
    args: &CalibrateOptions,
) -> Result<(Config, BTreeMap<String, PathBuf>, PathBuf)> {
    let mut config = Config::read(&args.config)?;
    let usage = |(key, what): (String, String)| Error::Usage(format!("{key}: {what}"));
    if let Some(budget) = args.time_budget {
        if !(budget > 0.0 && budget <= config::MAX_TIME_BUDGET) {
            return Err(Error::Usage(format!(
                "--time-budget: expected 0 < seconds <= {:e}, got {budget:e}",
                config::MAX_TIME_BUDGET
            )));
        }
        config.optimizer.time_budget = Some(budget);
    }
    if let Some(max) = args.max_evaluations {
        if max == 0 {
            return Err(Error::Usage(
                "--max-evaluations: expected at least 1, got 0".into(),
            ));
        }
        limits::count("--max-evaluations", max, limits::MAX_EVALUATIONS).map_err(usage)?;
        config.optimizer.max_evaluations = max;
    }
    if let Some(jobs) = args.jobs {
        limits::count("--jobs", jobs, limits::MAX_JOBS).map_err(usage)?;
        config.optimizer.jobs = jobs;
    }
    let data = parse_data(&args.data)?;
    let out = out_dir_of(args, &config);
    paths::refuse_overwrite(
        &paths::outputs(&out, &config),
        &paths::inputs(&args.config, &config, &data),
    )?;
    Ok((config, data, out))
}

/// Runs a calibration as the arguments say.
pub fn calibrate(args: &CalibrateOptions) -> Result<Calibration> {
    let (config, data, out_dir) = read_with_overrides(args)?;
    let objective = Objective::new(&config, &data)?;
    std::fs::create_dir_all(&out_dir).map_err(|e| Error::io(&out_dir, e))?;
    let names = config.parameter_names();
    let log_path = out_dir.join("evaluations.csv");
    let problem = problem_fingerprint(&args.config, &config, &data)?;
    let (log, logged) = EvaluationLog::open(&log_path, &names, args.resume, &problem)?;
    use std::io::IsTerminal;
    let evaluator = Evaluator::new(
        &objective,
        config.parameters.clone(),
        &config.optimizer,
        log,
        logged,
        !args.no_progress && std::io::stderr().is_terminal(),
    )?;
    let found = search(&evaluator, &config.optimizer)?;
    // The Jacobian for the statistics: central differences in the parameters' units at the
    // optimum, steps of 1e-3 of the (log) range, one-sided at a bound. Not limited by the budget.
    let step = 1e-3;
    let mut points = Vec::new();
    let mut spans = Vec::new();
    for (j, p) in config.parameters.iter().enumerate() {
        let unit = p.to_unit(found.best[j]);
        let (low, high) = ((unit - step).max(0.0), (unit + step).min(1.0));
        let mut below = found.best.clone();
        below[j] = p.from_unit(low);
        let mut above = found.best.clone();
        above[j] = p.from_unit(high);
        spans.push(above[j] - below[j]);
        points.push(below);
        points.push(above);
    }
    let columns = evaluator.evaluate_batch(&points, "statistics", false);
    let outcomes = objective.outcomes(&found.best)?;
    let residuals = objective::flatten(&outcomes);
    let mut jacobian = DMatrix::zeros(residuals.len(), names.len());
    for j in 0..names.len() {
        let get = |k: usize| -> Result<Vec<f64>> {
            match &columns[k] {
                Ok(Some(r)) if r.len() == residuals.len() => Ok(r.clone()),
                Ok(_) => Err(Error::System(format!(
                    "the residuals near the optimum have another length than at it ({})",
                    names[j]
                ))),
                Err(error) => Err(Error::System(format!(
                    "the run for the Jacobian column of `{}` failed: {error}",
                    names[j]
                ))),
            }
        };
        let (below, above) = (get(2 * j)?, get(2 * j + 1)?);
        for i in 0..residuals.len() {
            jacobian[(i, j)] = (above[i] - below[i]) / spans[j];
        }
    }
    evaluator.finish_progress();
    let series = report::score_series(&outcomes);
    let mut statistics = statistics(&jacobian, &residuals, &found.best, &series);
    let (notes, profiled) = intervals::apply(
        &evaluator,
        &config.intervals,
        config.optimizer.difference_step,
        &found,
        &mut statistics,
        &out_dir,
        evaluator.was_stopped(),
    )?;
    let history = evaluator
        .history
        .lock()
        .map(|h| h.clone())
        .unwrap_or_default();
    let measured = objective.measured_paths();
    let written = write_report(
        &out_dir,
        &ReportInput {
            config_path: &args.config,
            system: &config.resolve(&config.system),
            measured: &measured,
            parameters: &config.parameters,
            search: &found,
            statistics: &statistics,
            outcomes: &outcomes,
            history: &history,
            evaluations: evaluator.evaluations(),
            wall_seconds: evaluator.elapsed().as_secs_f64(),
            notes: &notes,
        },
    )?;
    Ok(Calibration {
        names,
        search: found,
        statistics,
        evaluations: evaluator.evaluations(),
        out_dir,
        written: std::iter::once(log_path)
            .chain(written)
            .chain(profiled)
            .collect(),
    })
}

/// The fitted values with their 95 % intervals, as printed by `pamsim calibrate`.
pub fn summary_table(calibration: &Calibration) -> String {
    let search = &calibration.search;
    let s = &calibration.statistics;
    let mut text = format!(
        "{} evaluations; {}\ncost: start {:.6e}, global sample best {:.6e}, final {:.6e}\n{:<44} {:>14} {:>14} {:>30}\n",
        calibration.evaluations,
        search.termination,
        search.start_cost,
        search.global_best_cost,
        search.cost,
        "parameter",
        "start",
        "fitted",
        "95 % interval"
    );
    for (j, name) in calibration.names.iter().enumerate() {
        text.push_str(&format!(
            "{name:<44} {:>14.6e} {:>14.6e} [{:>13.6e}, {:>13.6e}] {}\n",
            search.start[j],
            search.best[j],
            s.intervals[j].0,
            s.intervals[j].1,
            s.interval_kinds[j].split(" (").next().unwrap_or("")
        ));
    }
    if s.rank_deficient {
        text.push_str("warning: J^T J is singular at the optimum: not every parameter is identifiable from these experiments\n");
    }
    text
}

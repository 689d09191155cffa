//! The search: the start point and a Latin-hypercube sample of the bounds, evaluated in parallel;
//! then Levenberg-Marquardt (crate `levenberg-marquardt` on nalgebra) from the best of them, on
//! bounded coordinates `value = bound(lower + (upper - lower) (1 + sin u) / 2)` (MINUIT's
//! transform; in log space for `log = true`) with a forward-difference Jacobian whose columns run
//! in parallel. Every evaluation is appended to a CSV log; `--resume` reads it back, skips the
//! Latin-hypercube points already done and starts the local search from the best logged point.
//! The time budget and the evaluation limit stop the search between evaluations.

use std::cell::RefCell;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressStyle};
use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra::storage::Owned;
use nalgebra::{DMatrix, DVector, Dyn};
use rand::rngs::StdRng;
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rayon::prelude::*;

use super::config::{FitParameter, OptimizerConfig};
use super::objective::Objective;
use crate::{Error, Result};

/// Half the sum of squares.
pub fn cost_of(residuals: &[f64]) -> f64 {
    0.5 * residuals.iter().map(|r| r * r).sum::<f64>()
}

/// One row of the evaluation log.
#[derive(Debug, Clone, PartialEq)]
pub struct LoggedEvaluation {
    pub evaluation: usize,
    pub phase: String,
    pub cost: f64,
    pub values: Vec<f64>,
    pub seconds: f64,
    pub note: String,
}

/// The CSV log of every evaluation: `evaluation,phase,cost,<parameter names>,seconds,note`.
pub struct EvaluationLog {
    path: PathBuf,
    file: std::fs::File,
}

fn log_header(names: &[String]) -> String {
    let mut header = String::from("evaluation,phase,cost");
    for name in names {
        header.push_str(&format!(",\"{name}\""));
    }
    header.push_str(",seconds,note");
    header
}

impl EvaluationLog {
    /// Creates the log (or, with `resume`, reads it and appends). Returns the rows read.
    pub fn open(
        path: &Path,
        names: &[String],
        resume: bool,
        problem: &str,
    ) -> Result<(EvaluationLog, Vec<LoggedEvaluation>)> {
        let header = log_header(names);
        let first_line = format!("# pamsim calibrate log, problem {problem}");
        let mut rows = Vec::new();
        if resume && path.exists() {
            // The one rule for a user's file: regular (a FIFO is refused, not waited on), size-limited.
            let text =
                fmi_import::archive::read_user_text(path, fmi_import::archive::USER_FILE_LIMIT)?;
            let mut lines = text.lines();
            let stamp = lines.next().unwrap_or("");
            if stamp != first_line {
                return Err(Error::Usage(format!(
                    "--resume: {} is the log of another problem (line 1 `{}`, this one's is `{first_line}`): the config, its bounds or the measured data differ; start without --resume or in another --out-dir",
                    path.display(),
                    stamp.chars().take(80).collect::<String>()
                )));
            }
            let found = lines.next().unwrap_or("");
            if found != header {
                return Err(Error::Usage(format!(
                    "--resume: {} has the header `{found}`, expected `{header}` (the config's parameters changed?)",
                    path.display()
                )));
            }
            for (number, line) in lines.enumerate() {
                if line.trim().is_empty() {
                    continue;
                }
                let row = parse_row(line, names.len()).ok_or_else(|| {
                    Error::Usage(format!(
                        "--resume: {} line {}: expected {} comma-separated fields",
                        path.display(),
                        number + 3,
                        names.len() + 5
                    ))
                })?;
                check_logged(path, number + 3, &row, names)?;
                rows.push(row);
            }
            let file = std::fs::OpenOptions::new()
                .append(true)
                .open(path)
                .map_err(|e| Error::io(path, e))?;
            return Ok((
                EvaluationLog {
                    path: path.to_path_buf(),
                    file,
                },
                rows,
            ));
        }
        let mut file = std::fs::File::create(path).map_err(|e| Error::io(path, e))?;
        writeln!(file, "{first_line}\n{header}").map_err(|e| Error::io(path, e))?;
        Ok((
            EvaluationLog {
                path: path.to_path_buf(),
                file,
            },
            rows,
        ))
    }

    fn append(&mut self, row: &LoggedEvaluation) -> Result<()> {
        let mut line = format!("{},{},{:?}", row.evaluation, row.phase, row.cost);
        for value in &row.values {
            line.push_str(&format!(",{value:?}"));
        }
        line.push_str(&format!(
            ",{:.3},\"{}\"",
            row.seconds,
            row.note.replace(['"', '\n'], "'")
        ));
        writeln!(self.file, "{line}").map_err(|e| Error::io(&self.path, e))
    }
}

/// A logged row as `calibrate` writes it (finding 17: a NaN or negative cost steered `--resume`):
/// a cost `>= 0` (inf for a failed run) in column 3, finite parameter values.
fn check_logged(path: &Path, line: usize, row: &LoggedEvaluation, names: &[String]) -> Result<()> {
    if row.cost.is_nan() || row.cost < 0.0 {
        return Err(Error::Usage(format!(
            "--resume: {} line {line}, column 3 (cost): {} is not a cost (>= 0, inf for a failed run)",
            path.display(),
            row.cost
        )));
    }
    if let Some(j) = row.values.iter().position(|v| !v.is_finite()) {
        return Err(Error::Usage(format!(
            "--resume: {} line {line}, column {} (`{}`): {} is not a finite value",
            path.display(),
            j + 4,
            names[j],
            row.values[j]
        )));
    }
    Ok(())
}

fn parse_row(line: &str, parameters: usize) -> Option<LoggedEvaluation> {
    let mut fields = line.splitn(parameters + 5, ',');
    let evaluation = fields.next()?.trim().parse().ok()?;
    let phase = fields.next()?.trim().to_string();
    let cost = fields.next()?.trim().parse().ok()?;
    let values = (0..parameters)
        .map(|_| fields.next()?.trim().parse().ok())
        .collect::<Option<Vec<f64>>>()?;
    let seconds = fields.next()?.trim().parse().ok()?;
    let note = fields.next()?.trim().trim_matches('"').to_string();
    Some(LoggedEvaluation {
        evaluation,
        phase,
        cost,
        values,
        seconds,
        note,
    })
}

/// Why an evaluation was not done.
#[derive(Debug, Clone)]
enum Refusal {
    Budget,
    Limit,
}

/// Runs evaluations (in parallel), logs them, keeps the best point, enforces the limits.
pub struct Evaluator<'a> {
    objective: &'a Objective,
    pub parameters: Vec<FitParameter>,
    pool: rayon::ThreadPool,
    log: Mutex<EvaluationLog>,
    pub history: Mutex<Vec<LoggedEvaluation>>,
    count: AtomicUsize,
    began: Instant,
    budget: Option<Duration>,
    max_evaluations: usize,
    stopped: AtomicBool,
    progress: ProgressBar,
    /// (cost, values) of the best successful evaluation.
    best: Mutex<Option<(f64, Vec<f64>)>>,
}

impl std::fmt::Debug for Evaluator<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Evaluator")
            .field("count", &self.count)
            .finish()
    }
}

impl<'a> Evaluator<'a> {
    pub fn new(
        objective: &'a Objective,
        parameters: Vec<FitParameter>,
        optimizer: &OptimizerConfig,
        log: EvaluationLog,
        logged: Vec<LoggedEvaluation>,
        show_progress: bool,
    ) -> Result<Evaluator<'a>> {
        let pool = worker_pool(optimizer.jobs)?;
        let progress = if show_progress {
            let bar = ProgressBar::new(optimizer.max_evaluations as u64);
            if let Ok(style) = ProgressStyle::with_template(
                "{bar:40} {pos}/{len} evaluations, {elapsed} elapsed, best cost {msg}",
            ) {
                bar.set_style(style);
            }
            bar
        } else {
            ProgressBar::hidden()
        };
        let best = logged
            .iter()
            .filter(|row| row.cost.is_finite())
            .min_by(|a, b| a.cost.total_cmp(&b.cost))
            .map(|row| (row.cost, row.values.clone()));
        progress.set_position(logged.len() as u64);
        let count = logged.iter().map(|r| r.evaluation).max().unwrap_or(0);
        Ok(Evaluator {
            objective,
            parameters,
            pool,
            log: Mutex::new(log),
            count: AtomicUsize::new(count),
            history: Mutex::new(logged),
            began: Instant::now(),
            budget: optimizer.time_budget.map(Duration::from_secs_f64),
            max_evaluations: optimizer.max_evaluations,
            stopped: AtomicBool::new(false),
            progress,
            best: Mutex::new(best),
        })
    }

    pub fn evaluations(&self) -> usize {
        self.count.load(Ordering::SeqCst)
    }

    pub fn elapsed(&self) -> Duration {
        self.began.elapsed()
    }

    pub fn best(&self) -> Option<(f64, Vec<f64>)> {
        self.best.lock().map(|b| b.clone()).unwrap_or(None)
    }

    /// Whether a limit (budget or evaluation count) stopped an evaluation.
    pub fn was_stopped(&self) -> bool {
        self.stopped.load(Ordering::SeqCst)
    }

    pub fn finish_progress(&self) {
        self.progress.finish_and_clear();
    }

    /// Reserves the next evaluation number, or says which limit refuses it.
    fn reserve(&self, limited: bool) -> std::result::Result<usize, Refusal> {
        if !limited {
            return Ok(self.count.fetch_add(1, Ordering::SeqCst) + 1);
        }
        if self.budget.is_some_and(|b| self.began.elapsed() >= b) {
            return Err(Refusal::Budget);
        }
        self.count
            .fetch_update(Ordering::SeqCst, Ordering::SeqCst, |done| {
                (done < self.max_evaluations).then_some(done + 1)
            })
            .map(|done| done + 1)
            .map_err(|_| Refusal::Limit)
    }

    /// One evaluation; `Ok(None)` when a limit refuses it (`limited`), `Err` when the run fails.
    fn evaluate(
        &self,
        values: &[f64],
        phase: &str,
        limited: bool,
    ) -> std::result::Result<Option<Vec<f64>>, String> {
        let evaluation = match self.reserve(limited) {
            Ok(evaluation) => evaluation,
            Err(refusal) => {
                self.stopped.store(true, Ordering::SeqCst);
                log::info!("evaluation refused: {refusal:?}");
                return Ok(None);
            }
        };
        let began = Instant::now();
        let outcome = self.objective.residuals(values).and_then(|residuals| {
            let cost = cost_of(&residuals);
            if cost.is_finite() {
                Ok(residuals)
            } else {
                Err(Error::System(format!(
                    "the cost (half the sum of {} squared residuals) is {cost}: the residuals are too large to sum",
                    residuals.len()
                )))
            }
        });
        let (cost, note) = match &outcome {
            Ok(residuals) => (cost_of(residuals), String::new()),
            Err(error) => (f64::INFINITY, error.to_string()),
        };
        let row = LoggedEvaluation {
            evaluation,
            phase: phase.to_string(),
            cost,
            values: values.to_vec(),
            seconds: began.elapsed().as_secs_f64(),
            note,
        };
        if let Ok(mut log) = self.log.lock()
            && let Err(error) = log.append(&row)
        {
            log::warn!("{error}");
        }
        if let Ok(mut history) = self.history.lock() {
            history.push(row);
        }
        if cost.is_finite()
            && let Ok(mut best) = self.best.lock()
            && best.as_ref().is_none_or(|(c, _)| cost < *c)
        {
            *best = Some((cost, values.to_vec()));
            self.progress.set_message(format!("{cost:.6e}"));
        }
        self.progress.inc(1);
        outcome.map(Some).map_err(|e| e.to_string())
    }

    /// Evaluates points in parallel; results in order.
    pub fn evaluate_batch(
        &self,
        points: &[Vec<f64>],
        phase: &str,
        limited: bool,
    ) -> Vec<std::result::Result<Option<Vec<f64>>, String>> {
        let labelled: Vec<(&[f64], &str)> = points.iter().map(|p| (p.as_slice(), phase)).collect();
        self.evaluate_labelled(&labelled, limited)
    }

    /// Evaluates (point, phase) pairs in parallel; results in order.
    pub fn evaluate_labelled(
        &self,
        points: &[(&[f64], &str)],
        limited: bool,
    ) -> Vec<std::result::Result<Option<Vec<f64>>, String>> {
        self.pool.install(|| {
            points
                .par_iter()
                .map(|(p, phase)| self.evaluate(p, phase, limited))
                .collect()
        })
    }

    /// Physical values from optimizer coordinates.
    fn values_of(&self, u: &[f64]) -> Vec<f64> {
        self.parameters
            .iter()
            .zip(u)
            .map(|(p, u)| p.from_unit(0.5 * (1.0 + u.sin())))
            .collect()
    }

    fn coordinates_of(&self, values: &[f64]) -> Vec<f64> {
        self.parameters
            .iter()
            .zip(values)
            .map(|(p, v)| (2.0 * p.to_unit(*v).clamp(1e-6, 1.0 - 1e-6) - 1.0).asin())
            .collect()
    }
}

/// The worker threads of `jobs` parallel runs (0: one per core).
pub(crate) fn worker_pool(jobs: usize) -> Result<rayon::ThreadPool> {
    let jobs = match jobs {
        0 => std::thread::available_parallelism().map_or(1, |n| n.get()),
        jobs => jobs,
    };
    rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| Error::System(format!("cannot start {jobs} worker threads: {e}")))
}

/// The Latin-hypercube sample in unit coordinates: `samples` points, one per stratum in every dimension.
pub fn latin_hypercube(samples: usize, dimensions: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = StdRng::seed_from_u64(seed);
    let mut points = vec![vec![0.0; dimensions]; samples];
    for d in 0..dimensions {
        let mut strata: Vec<usize> = (0..samples).collect();
        strata.shuffle(&mut rng);
        for (point, stratum) in points.iter_mut().zip(strata) {
            point[d] = (stratum as f64 + rng.random::<f64>()) / samples as f64;
        }
    }
    points
}

/// The outcome of the search.
#[derive(Debug, Clone)]
pub struct Search {
    pub start: Vec<f64>,
    pub start_cost: f64,
    pub global_best_cost: f64,
    pub best: Vec<f64>,
    pub cost: f64,
    pub termination: String,
}

struct LmProblem<'e, 'a> {
    evaluator: &'e Evaluator<'a>,
    u: DVector<f64>,
    step: f64,
    cache: RefCell<Option<(Vec<f64>, DVector<f64>)>>,
    failure: RefCell<Option<String>>,
}

impl LmProblem<'_, '_> {
    fn residuals_at(&self, u: &[f64]) -> Option<DVector<f64>> {
        if let Some((at, r)) = self.cache.borrow().as_ref()
            && at.as_slice() == u
        {
            return Some(r.clone());
        }
        let values = self.evaluator.values_of(u);
        match self
            .evaluator
            .evaluate_batch(&[values], "local", true)
            .pop()?
        {
            Ok(Some(r)) => {
                let r = DVector::from_vec(r);
                *self.cache.borrow_mut() = Some((u.to_vec(), r.clone()));
                Some(r)
            }
            Ok(None) => None,
            Err(error) => {
                *self.failure.borrow_mut() = Some(error);
                None
            }
        }
    }
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for LmProblem<'_, '_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, u: &DVector<f64>) {
        self.u.copy_from(u);
    }

    fn params(&self) -> DVector<f64> {
        self.u.clone()
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        self.residuals_at(self.u.as_slice())
    }

    fn jacobian(&self) -> Option<DMatrix<f64>> {
        let base = self.residuals_at(self.u.as_slice())?;
        let n = self.u.len();
        let points: Vec<Vec<f64>> = (0..n)
            .map(|j| {
                let mut u = self.u.as_slice().to_vec();
                u[j] += self.step;
                self.evaluator.values_of(&u)
            })
            .collect();
        let columns = self.evaluator.evaluate_batch(&points, "jacobian", true);
        let mut jacobian = DMatrix::zeros(base.len(), n);
        for (j, column) in columns.into_iter().enumerate() {
            match column {
                Ok(Some(r)) if r.len() == base.len() => {
                    for (i, value) in r.iter().enumerate() {
                        jacobian[(i, j)] = (value - base[i]) / self.step;
                    }
                }
                Ok(Some(r)) => {
                    *self.failure.borrow_mut() = Some(format!(
                        "the residual vector changed length ({} -> {})",
                        base.len(),
                        r.len()
                    ));
                    return None;
                }
                Ok(None) => return None,
                Err(error) => {
                    *self.failure.borrow_mut() = Some(error);
                    return None;
                }
            }
        }
        Some(jacobian)
    }
}

/// Start point + Latin hypercube, then Levenberg-Marquardt from the best point.
pub fn search(evaluator: &Evaluator, optimizer: &OptimizerConfig) -> Result<Search> {
    let parameters = evaluator.parameters.clone();
    let start: Vec<f64> = parameters.iter().map(FitParameter::start_value).collect();
    let logged = evaluator
        .history
        .lock()
        .map(|h| h.clone())
        .unwrap_or_default();
    let logged_global = logged
        .iter()
        .filter(|r| r.phase == "start" || r.phase == "lhs")
        .count();
    let mut points = vec![start.clone()];
    points.extend(
        latin_hypercube(optimizer.lhs_samples, parameters.len(), optimizer.seed)
            .into_iter()
            .map(|unit| {
                parameters
                    .iter()
                    .zip(unit)
                    .map(|(p, u)| p.from_unit(u))
                    .collect::<Vec<f64>>()
            }),
    );
    let phases: Vec<&str> = std::iter::once("start")
        .chain(std::iter::repeat_n("lhs", optimizer.lhs_samples))
        .collect();
    let remaining = logged_global.min(points.len());
    let labelled: Vec<(&[f64], &str)> = points
        .iter()
        .zip(&phases)
        .skip(remaining)
        .map(|(p, phase)| (p.as_slice(), *phase))
        .collect();
    let results = evaluator.evaluate_labelled(&labelled, true);
    let start_cost = match (remaining, results.first()) {
        (0, Some(Ok(Some(r)))) => cost_of(r),
        (0, Some(Err(error))) => {
            return Err(Error::System(format!(
                "the start point does not run: {error}"
            )));
        }
        _ => logged
            .iter()
            .find(|r| r.phase == "start" || r.evaluation == 1)
            .map(|r| r.cost)
            .unwrap_or(f64::NAN),
    };
    let failures: Vec<&String> = results.iter().filter_map(|r| r.as_ref().err()).collect();
    if !failures.is_empty() {
        log::warn!(
            "{} of {} global points failed; first: {}",
            failures.len(),
            results.len(),
            failures[0]
        );
    }
    if evaluator.best().is_none() && evaluator.was_stopped() {
        // A budget spent before anything ran still gets the start point (and its statistics).
        if let Some(Err(error)) = evaluator.evaluate_batch(&points[..1], "start", false).pop() {
            return Err(Error::System(format!(
                "the start point does not run: {error}"
            )));
        }
    }
    let (global_best_cost, global_best) = evaluator.best().ok_or_else(|| {
        Error::System(format!(
            "no point of the start sample ran ({} of {} failed{})",
            failures.len(),
            results.len(),
            failures
                .first()
                .map(|f| format!("; first: {f}"))
                .unwrap_or_default()
        ))
    })?;
    let mut termination = String::from("the evaluation limit or time budget ended the search");
    if !evaluator.was_stopped() {
        let u0 = evaluator.coordinates_of(&global_best);
        let problem = LmProblem {
            evaluator,
            u: DVector::from_vec(u0),
            step: optimizer.difference_step,
            cache: RefCell::new(None),
            failure: RefCell::new(None),
        };
        let (problem, report) = LevenbergMarquardt::new()
            .with_ftol(optimizer.tolerance)
            .with_xtol(optimizer.tolerance)
            .with_gtol(optimizer.tolerance)
            .with_patience(1000)
            .minimize(problem);
        termination = if let Some(failure) = problem.failure.borrow().as_ref() {
            format!("a run failed during the local search: {failure}")
        } else if evaluator.was_stopped() {
            termination
        } else {
            format!("Levenberg-Marquardt: {:?}", report.termination)
        };
    }
    let (cost, best) = evaluator
        .best()
        .expect("the global sample had a successful point");
    Ok(Search {
        start,
        start_cost,
        global_best_cost,
        best,
        cost,
        termination,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn latin_hypercube_has_one_point_per_stratum() {
        let points = latin_hypercube(8, 3, 5);
        for d in 0..3 {
            let mut strata: Vec<usize> = points.iter().map(|p| (p[d] * 8.0) as usize).collect();
            strata.sort();
            assert_eq!(strata, (0..8).collect::<Vec<_>>());
        }
        assert_eq!(points, latin_hypercube(8, 3, 5));
    }

    #[test]
    fn log_rows_round_trip() {
        let row = LoggedEvaluation {
            evaluation: 3,
            phase: "lhs".into(),
            cost: 1.25,
            values: vec![0.1, 2e-9],
            seconds: 0.5,
            note: "failed, at t = 1".into(),
        };
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("log.csv");
        let names = vec!["a.b".to_string(), "a.c".to_string()];
        let (mut log, rows) = EvaluationLog::open(&path, &names, false, "p1").unwrap();
        assert!(rows.is_empty());
        log.append(&row).unwrap();
        drop(log);
        let (_, rows) = EvaluationLog::open(&path, &names, true, "p1").unwrap();
        // Issue 20 finding 4: a log of another problem (bounds, config or data changed) is refused.
        let other = EvaluationLog::open(&path, &names, true, "p2")
            .err()
            .unwrap()
            .to_string();
        assert!(other.contains("the log of another problem"), "{other}");
        assert_eq!(rows, vec![row]);
        let error = EvaluationLog::open(&path, &names[..1], true, "p1")
            .err()
            .unwrap()
            .to_string();
        assert!(error.contains("header"), "{error}");
    }
}

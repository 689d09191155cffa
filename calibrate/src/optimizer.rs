//! The search: the start point and a Latin-hypercube sample of the bounds, evaluated in parallel;
//! then Levenberg-Marquardt (crate `levenberg-marquardt` on nalgebra) from the best of them, on
//! bounded coordinates `value = bound(lower + (upper - lower) (1 + sin u) / 2)` (MINUIT's
//! transform; in log space for `log = true`) with a forward-difference Jacobian whose columns run
//! in parallel. Every evaluation is appended to a CSV log; `--resume` reads it back, skips the
//! Latin-hypercube points already done and starts the local search from the best logged point.
//! The time budget and the evaluation limit stop the search between evaluations.

use std::cell::RefCell;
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
pub use crate::evaluation_log::{EvaluationLog, LoggedEvaluation};
use crate::{Error, Result};

/// Half the sum of squares.
pub fn cost_of(residuals: &[f64]) -> f64 {
    0.5 * residuals.iter().map(|r| r * r).sum::<f64>()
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

/// What a least-squares search over runs needs besides the search itself: the residuals of runs
/// at points (physical values) and the map from the bounded coordinates `u` to values. The local
/// search ([`LmProblem`]) and the profiles (`intervals.rs`) differ only in these.
pub(crate) trait RunProblem {
    /// The residual vectors of runs at `points`, in order; `None` ends the search.
    fn run(&self, points: &[Vec<f64>], phase: &str) -> Option<Vec<Vec<f64>>>;
    /// Physical values from coordinates.
    fn values_of(&self, u: &[f64]) -> Vec<f64>;
    /// Why the search ended, when it was not the search's choice.
    fn fail(&self, why: String) {
        let _ = why;
    }
}

/// A [`RunProblem`] as a Levenberg-Marquardt problem on coordinates `u`, with a forward-difference
/// Jacobian of step `step` whose columns run in parallel, and the last residuals cached.
pub(crate) struct Bounded<P> {
    pub problem: P,
    pub u: DVector<f64>,
    step: f64,
    cache: RefCell<Option<(Vec<f64>, DVector<f64>)>>,
}

impl<P: RunProblem> Bounded<P> {
    pub fn new(problem: P, u: Vec<f64>, step: f64) -> Bounded<P> {
        Bounded {
            problem,
            u: DVector::from_vec(u),
            step,
            cache: RefCell::new(None),
        }
    }

    pub fn residuals_at(&self, u: &[f64]) -> Option<DVector<f64>> {
        if let Some((at, r)) = self.cache.borrow().as_ref()
            && at.as_slice() == u
        {
            return Some(r.clone());
        }
        let values = self.problem.values_of(u);
        let r = DVector::from_vec(self.problem.run(&[values], "local")?.pop()?);
        *self.cache.borrow_mut() = Some((u.to_vec(), r.clone()));
        Some(r)
    }
}

impl<P: RunProblem> LeastSquaresProblem<f64, Dyn, Dyn> for Bounded<P> {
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
                self.problem.values_of(&u)
            })
            .collect();
        let columns = self.problem.run(&points, "jacobian")?;
        let mut jacobian = DMatrix::zeros(base.len(), n);
        for (j, r) in columns.iter().enumerate() {
            if r.len() != base.len() {
                self.problem.fail(format!(
                    "the residual vector changed length ({} -> {})",
                    base.len(),
                    r.len()
                ));
                return None;
            }
            for (i, value) in r.iter().enumerate() {
                jacobian[(i, j)] = (value - base[i]) / self.step;
            }
        }
        Some(jacobian)
    }
}

/// The local search's runs: limited evaluations of the evaluator; a failed run ends the search
/// with its message.
struct LmProblem<'e, 'a> {
    evaluator: &'e Evaluator<'a>,
    failure: RefCell<Option<String>>,
}

impl RunProblem for LmProblem<'_, '_> {
    fn run(&self, points: &[Vec<f64>], phase: &str) -> Option<Vec<Vec<f64>>> {
        let mut residuals = Vec::new();
        for outcome in self.evaluator.evaluate_batch(points, phase, true) {
            match outcome {
                Ok(Some(r)) => residuals.push(r),
                Ok(None) => return None,
                Err(error) => {
                    self.fail(error);
                    return None;
                }
            }
        }
        Some(residuals)
    }

    fn values_of(&self, u: &[f64]) -> Vec<f64> {
        self.evaluator.values_of(u)
    }

    fn fail(&self, why: String) {
        *self.failure.borrow_mut() = Some(why);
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
        let problem = Bounded::new(
            LmProblem {
                evaluator,
                failure: RefCell::new(None),
            },
            u0,
            optimizer.difference_step,
        );
        let (problem, report) = LevenbergMarquardt::new()
            .with_ftol(optimizer.tolerance)
            .with_xtol(optimizer.tolerance)
            .with_gtol(optimizer.tolerance)
            .with_patience(1000)
            .minimize(problem);
        termination = if let Some(failure) = problem.problem.failure.borrow().as_ref() {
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
}

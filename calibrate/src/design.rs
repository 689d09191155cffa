//! `pamsim design CONFIG.toml`: an excitation designed to identify the config's parameters.
//!
//! (The `[design]` config, the multisine and its search are one unit; the report and the plot are
//! in `design_report.rs`, the tests in `design_tests.rs`.)
//!
//! Per valve input a periodic finite Fourier series (Swevers, Ganseman, Tukel, De Schutter & Van
//! Brussel 1997, IEEE Trans. Robotics and Automation 13(5), 730-740: periodic excitation,
//! coefficients optimised on the information matrix)
//! `u_v(t) = o_v + sum_{k=1..H} a_vk sin(2 pi k t / T) + b_vk cos(2 pi k t / T)`, period `T`,
//! within the valve range (the oscillating part is scaled down until `u` stays inside it), whose
//! offsets and coefficients maximise `log det F` (D-optimal) or the smallest eigenvalue of `F`
//! (E-optimal), `F = J^T J` the Fisher information of the config's experiment (its signals,
//! noise scales, overrides and step) with the designed input, at the parameters' start values, in
//! relative coordinates (see `identifiability.rs`). The search is a (1+1) evolution strategy with
//! the 1/5 success rule (Rechenberg; each candidate costs one Jacobian, n + 1 runs in parallel). A
//! candidate whose simulated motion leaves a `[[design.limits]]` band (joint limits less their
//! margin, pressure limits) ranks below every one that stays inside.
//!
//! The result is checked by simulating it again from the written CSV. Output: `design-input.csv`
//! (the input table `pamsim run --input` plays), `design.md` (the expected standard errors with
//! the configured experiment beside them), `design.png` (valve commands and the predicted motion
//! of the limited signals).
//!
//! ```toml
//! [design]
//! experiment = "excitation"      # whose signals and scales (default: the first)
//! inputs = ["pam_arm_plant.valve[1].u", "pam_arm_plant.valve[2].u"]
//! duration = 20.0                # s
//! period = 10.0                  # s (default: the duration)
//! harmonics = 5                  # k = 1..H per valve
//! range = [0.0, 10.0]            # valve command range (V)
//! offset = 5.0                   # start offset (default: the middle of the range)
//! amplitude = 2.0                # start amplitude of each valve's oscillation
//! criterion = "d"                # or "e"
//! max_evaluations = 60           # candidate designs
//! seed = 1
//! [[design.limits]]
//! signal = "pam_arm_plant.joint[2].angle"
//! lower = -1.2
//! upper = 1.2
//! margin = 0.1
//! ```

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use rayon::prelude::*;
use serde::Deserialize;

use super::config::{Config, FitParameter};
use super::identifiability::{Assessment, Probe, difference_points, sensitivity_of};
use crate::{Error, Result, limits};
use cosim::algorithms::RunResult;
use cosim::results::{InputTable, Results};

/// What `pamsim design` is asked to do.
#[derive(Debug, Clone, Default)]
pub struct DesignOptions {
    /// The calibration config with a `[design]` section (see docs/calibrate.md).
    pub config: PathBuf,
    /// Output folder (default `<config stem>-design` beside the config).
    pub out_dir: Option<PathBuf>,
    /// Candidate designs (overrides design.max_evaluations).
    pub max_evaluations: Option<usize>,
    /// Parallel runs (overrides optimizer.jobs; 0: all cores).
    pub jobs: Option<usize>,
    /// Overrides design.criterion.
    pub criterion: Option<Criterion>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Criterion {
    /// D-optimal: log det F.
    #[default]
    D,
    /// E-optimal: the smallest eigenvalue of F.
    E,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Limit {
    pub signal: String,
    pub lower: f64,
    pub upper: f64,
    #[serde(default)]
    pub margin: f64,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DesignConfig {
    #[serde(default)]
    pub experiment: Option<String>,
    pub inputs: Vec<String>,
    pub duration: f64,
    #[serde(default)]
    pub period: Option<f64>,
    #[serde(default = "default_harmonics")]
    pub harmonics: usize,
    #[serde(default = "default_range")]
    pub range: [f64; 2],
    /// The start offset: one for every input, or one per input.
    #[serde(default)]
    pub offset: Option<PerInput>,
    #[serde(default)]
    pub amplitude: Option<f64>,
    #[serde(default)]
    pub criterion: Criterion,
    #[serde(default = "default_max_evaluations")]
    pub max_evaluations: usize,
    #[serde(default = "default_seed")]
    pub seed: u64,
    #[serde(default)]
    pub limits: Vec<Limit>,
}

/// A number for every input, or a list with one per input.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum PerInput {
    One(f64),
    Each(Vec<f64>),
}

fn default_harmonics() -> usize {
    5
}
fn default_range() -> [f64; 2] {
    [0.0, 10.0]
}
fn default_max_evaluations() -> usize {
    60
}
fn default_seed() -> u64 {
    1
}

fn bad(key: &str, what: String) -> Error {
    Error::Usage(format!("design config: `design.{key}`: {what}"))
}

impl DesignConfig {
    /// Reads and checks `[design]` of `config`.
    pub fn of(config: &Config) -> Result<DesignConfig> {
        let table = config.design.clone().ok_or_else(|| {
            Error::Usage("design config: no [design] section (see docs/calibrate.md)".into())
        })?;
        let design: DesignConfig = toml::Value::Table(table)
            .try_into()
            .map_err(|e| Error::Usage(format!("design config: [design]: {e}")))?;
        design.check()?;
        Ok(design)
    }

    fn check(&self) -> Result<()> {
        if self.inputs.is_empty() {
            return Err(bad("inputs", "expected at least one input name".into()));
        }
        if !(self.duration > 0.0 && self.duration.is_finite()) {
            return Err(bad(
                "duration",
                format!("expected s > 0, got {}", self.duration),
            ));
        }
        let period = self.period();
        if !(period > 0.0 && period <= self.duration) {
            return Err(bad(
                "period",
                format!(
                    "expected 0 < period <= duration ({}), got {period}",
                    self.duration
                ),
            ));
        }
        if self.harmonics == 0 {
            return Err(bad("harmonics", "expected at least 1".into()));
        }
        let [low, high] = self.range;
        if !(low.is_finite() && high.is_finite() && low < high) {
            return Err(bad(
                "range",
                format!("expected [low, high] with low < high, got [{low}, {high}]"),
            ));
        }
        if let Some(PerInput::Each(list)) = &self.offset
            && list.len() != self.inputs.len()
        {
            return Err(bad(
                "offset",
                format!(
                    "expected one offset per input ({}), got {}",
                    self.inputs.len(),
                    list.len()
                ),
            ));
        }
        for v in 0..self.inputs.len() {
            let offset = self.offset(v);
            if !(offset > low && offset < high) {
                return Err(bad(
                    "offset",
                    format!("expected values in ({low}, {high}), got {offset}"),
                ));
            }
        }
        if self.max_evaluations == 0 {
            return Err(bad("max_evaluations", "expected at least 1".into()));
        }
        for (key, value, limit) in [
            (
                "max_evaluations",
                self.max_evaluations,
                limits::MAX_EVALUATIONS,
            ),
            ("harmonics", self.harmonics, limits::MAX_POINTS),
            ("inputs", self.inputs.len(), limits::MAX_POINTS),
        ] {
            limits::count(key, value, limit).map_err(|(key, what)| bad(&key, what))?;
        }
        for (index, limit) in self.limits.iter().enumerate() {
            let width = limit.upper - limit.lower;
            if !(width > 0.0 && limit.margin >= 0.0 && 2.0 * limit.margin < width) {
                return Err(bad(
                    &format!("limits[{index}] ({})", limit.signal),
                    format!(
                        "expected lower < upper and 0 <= margin < (upper - lower) / 2, got [{}, {}] margin {}",
                        limit.lower, limit.upper, limit.margin
                    ),
                ));
            }
        }
        Ok(())
    }

    pub fn period(&self) -> f64 {
        self.period.unwrap_or(self.duration)
    }

    fn offset(&self, input: usize) -> f64 {
        match &self.offset {
            None => 0.5 * (self.range[0] + self.range[1]),
            Some(PerInput::One(value)) => *value,
            Some(PerInput::Each(list)) => list[input],
        }
    }
}

/// A multisine per input: `offset` and (a_k, b_k) for k = 1..H, flattened as
/// `[o_1, a_11, b_11, ..., o_2, ...]`.
#[derive(Debug, Clone)]
pub struct Multisine {
    pub inputs: usize,
    pub harmonics: usize,
    pub period: f64,
    pub coefficients: Vec<f64>,
}

impl Multisine {
    pub fn width(&self) -> usize {
        1 + 2 * self.harmonics
    }

    /// The value of input `v` at `t`.
    pub fn value(&self, v: usize, t: f64) -> f64 {
        let c = &self.coefficients[v * self.width()..(v + 1) * self.width()];
        let w = std::f64::consts::TAU * t / self.period;
        let mut u = c[0];
        for k in 0..self.harmonics {
            let phase = w * (k + 1) as f64;
            u += c[1 + 2 * k] * phase.sin() + c[2 + 2 * k] * phase.cos();
        }
        u
    }

    /// Clamps the offsets into the range and scales each input's oscillation down until the
    /// input stays in `range` on one period (sampled at `samples` points).
    pub fn project(&mut self, range: [f64; 2], samples: usize) {
        let [low, high] = range;
        let margin = 1e-3 * (high - low);
        for v in 0..self.inputs {
            let start = v * self.width();
            let offset = self.coefficients[start].clamp(low + margin, high - margin);
            self.coefficients[start] = offset;
            let (mut top, mut bottom) = (0.0f64, 0.0f64);
            for i in 0..samples {
                let t = self.period * i as f64 / samples as f64;
                let swing = self.value(v, t) - offset;
                top = top.max(swing);
                bottom = bottom.min(swing);
            }
            let mut factor = 1.0f64;
            if top > 0.0 {
                factor = factor.min((high - offset) / top);
            }
            if bottom < 0.0 {
                factor = factor.min((offset - low) / -bottom);
            }
            let end = start + self.width();
            if factor < 1.0 {
                for c in &mut self.coefficients[start + 1..end] {
                    *c *= factor;
                }
            }
        }
    }

    /// The input table on the grid `0, step, ..., duration`.
    pub fn table(&self, names: &[String], duration: f64, step: f64) -> Results {
        let mut table = Results::new(names.to_vec());
        let count = (duration / step).round() as usize;
        for i in 0..=count {
            let t = i as f64 * step;
            let row: Vec<f64> = (0..self.inputs).map(|v| self.value(v, t)).collect();
            table.push_row(t, &row);
        }
        table
    }
}

/// The start design: every input at the offset, `amplitude` spread over the harmonics with
/// Schroeder's phases (a low crest factor) shifted per input by a seeded random phase.
pub fn initial(design: &DesignConfig, rng: &mut StdRng) -> Multisine {
    let (inputs, harmonics) = (design.inputs.len(), design.harmonics);
    let amplitude = design
        .amplitude
        .unwrap_or(0.25 * (design.range[1] - design.range[0]));
    let each = amplitude / (harmonics as f64).sqrt();
    let mut coefficients = Vec::new();
    for v in 0..inputs {
        coefficients.push(design.offset(v));
        let shift: f64 = rng.random::<f64>() * std::f64::consts::TAU;
        for k in 1..=harmonics {
            let phase = -std::f64::consts::PI * (k * (k - 1)) as f64 / harmonics as f64 + shift;
            coefficients.push(each * phase.cos());
            coefficients.push(each * phase.sin());
        }
    }
    let mut multisine = Multisine {
        inputs,
        harmonics,
        period: design.period(),
        coefficients,
    };
    multisine.project(design.range, 400);
    multisine
}

/// How far a run leaves the limits' bands (0: inside), relative to each band's width.
pub fn violation(limits: &[Limit], run: &RunResult) -> Result<f64> {
    let mut total = 0.0;
    for limit in limits {
        let values = run.results.column(&limit.signal).ok_or_else(|| {
            Error::Usage(format!(
                "design config: `design.limits`: `{}` is not a recorded column of the system",
                limit.signal
            ))
        })?;
        let (low, high) = (limit.lower + limit.margin, limit.upper - limit.margin);
        let worst = values
            .iter()
            .map(|y| (y - high).max(low - y).max(0.0))
            .fold(0.0, f64::max);
        total += worst / (limit.upper - limit.lower);
    }
    Ok(total)
}

/// A candidate's evaluation.
#[derive(Debug, Clone)]
pub struct Scored {
    pub score: f64,
    pub violation: f64,
    pub assessment: Option<Assessment>,
    pub run: Option<Arc<RunResult>>,
    pub error: Option<String>,
}

fn criterion_of(assessment: &Assessment, criterion: Criterion) -> f64 {
    match criterion {
        Criterion::D => assessment.log_det,
        Criterion::E => assessment.min_eigenvalue().max(1e-300).ln(),
    }
}

/// One Jacobian of experiment 0 of `probe` at `values` (n + 1 runs in parallel), scored.
pub fn score(
    probe: &Probe,
    parameters: &[FitParameter],
    values: &[f64],
    step: f64,
    design: &DesignConfig,
    pool: &rayon::ThreadPool,
) -> Scored {
    let (points, steps) = difference_points(parameters, values, step);
    let mut runs: Vec<Result<RunResult>> =
        pool.install(|| points.par_iter().map(|p| probe.run(0, p)).collect());
    let outputs: Vec<Result<Vec<f64>>> = runs
        .iter()
        .map(|r| match r {
            Ok(run) => probe.outputs_of(0, run),
            Err(e) => Err(Error::System(e.to_string())),
        })
        .collect();
    let failed = |error: String| Scored {
        score: f64::NEG_INFINITY,
        violation: f64::INFINITY,
        assessment: None,
        run: None,
        error: Some(error),
    };
    let base = match runs.swap_remove(0) {
        Ok(run) => run,
        Err(e) => return failed(e.to_string()),
    };
    let violation = match violation(&design.limits, &base) {
        Ok(v) => v,
        Err(e) => return failed(e.to_string()),
    };
    match sensitivity_of(parameters, values, &steps, outputs) {
        Ok(s) => {
            let assessment = Assessment::new(&s, 0.05);
            let value = criterion_of(&assessment, design.criterion);
            let score = if violation > 0.0 {
                -1e12 - violation
            } else if value.is_finite() {
                value
            } else {
                -1e11
            };
            Scored {
                score,
                violation,
                assessment: Some(assessment),
                run: Some(Arc::new(base)),
                error: None,
            }
        }
        Err(e) => failed(e.to_string()),
    }
}

/// What `pamsim design` found.
#[derive(Debug)]
pub struct Designed {
    pub multisine: Multisine,
    pub start: Scored,
    pub best: Scored,
    /// The written CSV simulated again.
    pub checked: Scored,
    /// The configured experiment at the same point, for comparison.
    pub configured: Option<Assessment>,
    pub evaluations: usize,
    pub seconds: f64,
}

/// Gaussian steps of `sigma` times each coefficient's scale (the range for offsets, the start
/// amplitude per harmonic for the Fourier coefficients), projected into the valve range.
fn mutate(
    current: &Multisine,
    scales: &[f64],
    sigma: f64,
    design: &DesignConfig,
    rng: &mut StdRng,
) -> Multisine {
    let mut candidate = current.clone();
    for (c, s) in candidate.coefficients.iter_mut().zip(scales) {
        let (u, v): (f64, f64) = (rng.random(), rng.random());
        let normal = (-2.0 * (1.0 - u).ln()).sqrt() * (std::f64::consts::TAU * v).cos();
        *c += sigma * s * normal;
    }
    candidate.project(design.range, 400);
    candidate
}

/// The 1/5 success rule: sigma x 1.5 on success, x 1.5^(-1/4) on failure.
fn adapt(sigma: f64, success: bool) -> f64 {
    let factor = if success { 1.5 } else { 1.5f64.powf(-0.25) };
    (sigma * factor).clamp(1e-3, 2.0)
}

/// The search: while the start leaves the limits, a feasibility phase of single runs (batches of
/// one candidate per worker, the least violation kept; at most 10 x max_evaluations runs); then
/// the (1+1) evolution strategy on the criterion, one Jacobian per candidate. Returns the best
/// design, its score, the start's and the number of candidates and runs.
#[allow(clippy::too_many_arguments)]
fn search(
    probe: &mut Probe,
    parameters: &[FitParameter],
    values: &[f64],
    step: f64,
    design: &DesignConfig,
    grid_step: f64,
    pool: &rayon::ThreadPool,
    rng: &mut StdRng,
) -> (Multisine, Scored, Scored, usize) {
    let names = design.inputs.clone();
    let table =
        |m: &Multisine| InputTable::from_results(m.table(&names, design.duration, grid_step));
    let evaluate = |m: &Multisine, probe: &mut Probe| {
        probe.set_input(0, table(m), design.duration);
        score(probe, parameters, values, step, design, pool)
    };
    let mut current = initial(design, rng);
    let start = evaluate(&current, probe);
    let width = current.width();
    let amplitude = design
        .amplitude
        .unwrap_or(0.25 * (design.range[1] - design.range[0]));
    let scales: Vec<f64> = (0..current.coefficients.len())
        .map(|i| {
            if i % width == 0 {
                0.1 * (design.range[1] - design.range[0])
            } else {
                amplitude / (design.harmonics as f64).sqrt()
            }
        })
        .collect();
    let mut evaluations = 1;
    let (mut sigma, mut violation, mut runs) = (0.3, start.violation, 0);
    while violation > 0.0 && runs < 10 * design.max_evaluations {
        let batch: Vec<Multisine> = (0..pool.current_num_threads().max(1))
            .map(|_| mutate(&current, &scales, sigma, design, rng))
            .collect();
        let probe_ref: &Probe = probe;
        let found: Vec<f64> = pool.install(|| {
            batch
                .par_iter()
                .map(|m| {
                    probe_ref
                        .run_with(0, values, Some((table(m), design.duration)))
                        .and_then(|run| self::violation(&design.limits, &run))
                        .unwrap_or(f64::INFINITY)
                })
                .collect()
        });
        runs += batch.len();
        let (k, least) = found
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(b.1))
            .map(|(k, v)| (k, *v))
            .unwrap_or((0, f64::INFINITY));
        let success = least < violation;
        if success {
            (current, violation) = (batch[k].clone(), least);
        }
        sigma = adapt(sigma, success);
        log::info!("design feasibility: {runs} runs, violation {violation:.4}");
    }
    let mut best = if runs > 0 {
        evaluate(&current, probe)
    } else {
        start.clone()
    };
    sigma = 0.3;
    while evaluations < design.max_evaluations {
        let candidate = mutate(&current, &scales, sigma, design, rng);
        let scored = evaluate(&candidate, probe);
        evaluations += 1;
        log::info!(
            "design candidate {evaluations}: score {:.4} (best {:.4}, sigma {sigma:.3})",
            scored.score,
            best.score
        );
        let success = scored.score > best.score;
        if success {
            best = scored;
            current = candidate;
        }
        sigma = adapt(sigma, success);
    }
    (
        current,
        best,
        start,
        evaluations + runs / (parameters.len() + 1),
    )
}

/// Runs `pamsim design` as the arguments say.
pub fn design(args: &DesignOptions) -> Result<(Designed, DesignConfig, Config, PathBuf)> {
    let began = Instant::now();
    let mut config = Config::read(&args.config)?;
    let mut design = DesignConfig::of(&config).map_err(|e| match e {
        Error::Usage(m) => Error::Usage(format!("{}: {m}", args.config.display())),
        other => other,
    })?;
    if let Some(max) = args.max_evaluations {
        if max == 0 {
            return Err(Error::Usage(
                "--max-evaluations: expected at least 1, got 0".into(),
            ));
        }
        design.max_evaluations = max;
    }
    if let Some(criterion) = args.criterion {
        design.criterion = criterion;
    }
    if let Some(jobs) = args.jobs {
        config.optimizer.jobs = jobs;
    }
    let index = match &design.experiment {
        None => 0,
        Some(name) => config
            .experiments
            .iter()
            .position(|e| &e.name == name)
            .ok_or_else(|| {
                Error::Usage(format!(
                    "design config: `design.experiment`: no experiment `{name}` (experiments: {})",
                    config.experiment_list()
                ))
            })?,
    };
    let grid_step = config.experiments[index].step.unwrap_or(0.01);
    let out = (args.out_dir.clone())
        .unwrap_or_else(|| crate::beside_config(&args.config, &config, "design"));
    super::paths::refuse_design_overwrite(&args.config, &config, index, &out)?;
    let pool = super::optimizer::worker_pool(config.optimizer.jobs)?;
    // The designed experiment need not have an input file yet: without one there is no
    // configured excitation to compare with.
    let mut probing = config.clone();
    let has_input = probing.experiments[index]
        .input
        .as_ref()
        .is_some_and(|p| config.resolve(p).exists());
    if !has_input {
        probing.experiments[index].input = None;
    }
    let data = std::collections::BTreeMap::new();
    let mut probe = Probe::new(&probing, &data)?;
    probe.keep_only(index);
    let limited: Vec<String> = design.limits.iter().map(|l| l.signal.clone()).collect();
    probe.record_also(0, &limited)?;
    let parameters = config.parameters.clone();
    let values: Vec<f64> = parameters.iter().map(FitParameter::start_value).collect();
    let step = config.optimizer.difference_step;
    // The configured experiment as it is, for comparison (when its input plays).
    let configured = if has_input {
        score(&probe, &parameters, &values, step, &design, &pool).assessment
    } else {
        None
    };
    let mut rng = StdRng::seed_from_u64(design.seed);
    let (multisine, best, start, evaluations) = search(
        &mut probe,
        &parameters,
        &values,
        step,
        &design,
        grid_step,
        &pool,
        &mut rng,
    );
    if best.assessment.is_none() {
        return Err(Error::System(format!(
            "pamsim design: no candidate ran; the first: {}",
            start.error.clone().unwrap_or_default()
        )));
    }
    std::fs::create_dir_all(&out).map_err(|e| Error::io(&out, e))?;
    let csv = out.join("design-input.csv");
    multisine
        .table(&design.inputs, design.duration, grid_step)
        .write_csv(&csv)?;
    // The check: the written file, read back and simulated again.
    probe.set_input(0, InputTable::read(&csv)?, design.duration);
    let checked = score(&probe, &parameters, &values, step, &design, &pool);
    Ok((
        Designed {
            multisine,
            start,
            best,
            checked,
            configured,
            evaluations: evaluations + 2,
            seconds: began.elapsed().as_secs_f64(),
        },
        design,
        config,
        out,
    ))
}

#[cfg(test)]
#[path = "design_tests.rs"]
mod tests;

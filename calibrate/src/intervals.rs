//! Intervals where the parameter lives (issue 19 item 1).
//!
//! - Wald intervals in the space the parameter is searched in: for `log = true`,
//!   `ln p +- t se / p` (the delta method: `se(ln p) = se(p) / p`) mapped back,
//!   `[p exp(-t se / p), p exp(t se / p)]`, which never crosses zero or changes the sign; linear
//!   parameters keep `p +- t se`.
//! - Whether a Wald interval is to be trusted: not when its standard error is infinite (a null
//!   direction of `J^T J`), when the estimate sits at a bound, when the interval reaches beyond a
//!   bound, when it is wide (half-width above `wide` of the value, in the search space), or when
//!   the parameter is strongly correlated (|r| above `correlation`) with another one. The
//!   linearisation behind Wald is then not what the cost does.
//! - For those, the profile likelihood (Raue et al. 2009, Bioinformatics 25(15), 1923-1929): the
//!   parameter is fixed on a sequence of values stepping away from the optimum (in its search
//!   space), every other parameter re-optimised (Levenberg-Marquardt warm-started from the
//!   previous point), until `Delta chi^2 = (SSR(p) - SSR(p_hat)) / s^2` crosses the chi-square
//!   quantile `chi^2(1, 0.95) = 3.84`; the crossing (interpolated on `sqrt(Delta chi^2)`, which is
//!   linear in p where the cost is quadratic) is the interval's end. A profile that reaches a bound
//!   below the threshold leaves the interval open there: the data do not bound the parameter on
//!   that side (practically non-identifiable, in Raue's terms). `s^2` is the residual variance of
//!   the fit (1 when the scales are the noise's). The profile assumes independent residuals, as the
//!   naive covariance does.

use std::cell::Cell;

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use serde::Deserialize;

use super::config::FitParameter;
use super::optimizer::{Bounded, Evaluator, RunProblem, cost_of};
use super::report::Statistics;

/// `[intervals]` of the config.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IntervalConfig {
    /// `auto`: profiles where the Wald interval is not to be trusted; `all`; `none`.
    #[serde(default)]
    pub profile: ProfileMode,
    /// A Wald interval whose half-width exceeds this fraction of the value (in the search
    /// space: of ln p for log parameters) is called wide.
    #[serde(default = "default_wide")]
    pub wide: f64,
    /// |correlation| above this with another parameter: strongly correlated.
    #[serde(default = "default_correlation")]
    pub correlation: f64,
    /// Most runs of one parameter's profile (both sides); default 30 per parameter of the fit.
    #[serde(default)]
    pub max_evaluations: Option<usize>,
    /// Most profile points per side.
    #[serde(default = "default_points")]
    pub points: usize,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ProfileMode {
    #[default]
    Auto,
    All,
    None,
}

fn default_wide() -> f64 {
    0.5
}
fn default_correlation() -> f64 {
    0.95
}
fn default_points() -> usize {
    12
}

impl Default for IntervalConfig {
    fn default() -> Self {
        IntervalConfig {
            profile: ProfileMode::Auto,
            wide: default_wide(),
            correlation: default_correlation(),
            max_evaluations: None,
            points: default_points(),
        }
    }
}

impl IntervalConfig {
    /// The settings' limits: (key, what was expected).
    pub fn check(&self) -> Result<(), (&'static str, String)> {
        if !(self.wide > 0.0 && self.wide.is_finite()) {
            return Err((
                "intervals.wide",
                format!("expected a fraction > 0, got {}", self.wide),
            ));
        }
        if !(self.correlation > 0.0 && self.correlation <= 1.0) {
            return Err((
                "intervals.correlation",
                format!("expected 0 < |r| <= 1, got {}", self.correlation),
            ));
        }
        if self.points == 0 {
            return Err((
                "intervals.points",
                "expected at least 1 point per side".into(),
            ));
        }
        for (key, value, limit) in [
            ("intervals.points", self.points, crate::limits::MAX_POINTS),
            (
                "intervals.max_evaluations",
                self.max_evaluations.unwrap_or(0),
                crate::limits::MAX_EVALUATIONS,
            ),
        ] {
            crate::limits::count(key, value, limit).map_err(|(_, what)| (key, what))?;
        }
        Ok(())
    }
}

/// `chi^2(1)` quantile of the 95 % profile interval.
pub fn chi_square_95() -> f64 {
    use statrs::distribution::{ChiSquared, ContinuousCDF};
    ChiSquared::new(1.0)
        .map(|c| c.inverse_cdf(0.95))
        .unwrap_or(3.841_458_820_694_124)
}

/// The Wald interval `value +- quantile se` in the search space of `p`, mapped back.
pub fn wald(p: &FitParameter, value: f64, se: f64, quantile: f64) -> (f64, f64) {
    if p.log && value > 0.0 {
        let half = quantile * se / value;
        (value * (-half).exp(), value * half.exp())
    } else {
        (value - quantile * se, value + quantile * se)
    }
}

/// Puts the Wald intervals of `statistics` (reported, naive, simultaneous) in the search space.
pub fn to_search_space(parameters: &[FitParameter], values: &[f64], statistics: &mut Statistics) {
    let s = statistics;
    for (j, p) in parameters.iter().enumerate() {
        s.intervals[j] = wald(p, values[j], s.standard_errors[j], s.t_quantile);
        s.naive_intervals[j] = wald(p, values[j], s.naive_standard_errors[j], s.t_quantile);
        s.simultaneous_intervals[j] =
            wald(p, values[j], s.standard_errors[j], s.simultaneous_quantile);
        s.interval_kinds[j] = if p.log { "wald (log space)" } else { "wald" }.into();
    }
}

/// Why the Wald interval of each parameter is not to be trusted (`None`: it is).
pub fn distrust(
    parameters: &[FitParameter],
    names: &[String],
    values: &[f64],
    statistics: &Statistics,
    settings: &IntervalConfig,
) -> Vec<Option<String>> {
    let s = statistics;
    (0..parameters.len())
        .map(|j| {
            let p = &parameters[j];
            let mut why = Vec::new();
            let se = s.standard_errors[j];
            if !se.is_finite() {
                why.push("no finite standard error (J^T J singular)".to_string());
            }
            let unit = p.to_unit(values[j]);
            if !(1e-3..=1.0 - 1e-3).contains(&unit) {
                why.push("the estimate is at a bound".into());
            }
            let (low, high) = s.intervals[j];
            if se.is_finite() && (low < p.lower || high > p.upper) {
                why.push(format!(
                    "the Wald interval [{low:.4e}, {high:.4e}] reaches beyond the bounds [{:e}, {:e}]",
                    p.lower, p.upper
                ));
            }
            let relative = if p.log || values[j] != 0.0 {
                s.t_quantile * se / values[j].abs()
            } else {
                f64::INFINITY
            };
            if se.is_finite() && relative > settings.wide {
                why.push(format!(
                    "wide: half-width {:.0} % of the value{}",
                    100.0 * relative,
                    if p.log { " in log space" } else { "" }
                ));
            }
            if let Some((k, r)) = (0..parameters.len())
                .filter(|&k| k != j)
                .map(|k| (k, s.correlations[(j, k)]))
                .filter(|(_, r)| r.is_finite())
                .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
                && r.abs() > settings.correlation
            {
                why.push(format!("correlated {r:+.3} with {}", names[k]));
            }
            (!why.is_empty()).then(|| why.join("; "))
        })
        .collect()
}

/// One end of a profile interval.
#[derive(Debug, Clone)]
pub struct ProfileEnd {
    pub value: f64,
    /// No crossing of the threshold before the bound (or the evaluation limit): open.
    pub open: Option<String>,
}

/// A parameter's profile.
#[derive(Debug, Clone)]
pub struct Profile {
    pub parameter: usize,
    /// (value, cost, Delta chi^2), both sides, in order of value.
    pub points: Vec<(f64, f64, f64)>,
    pub low: ProfileEnd,
    pub high: ProfileEnd,
    pub evaluations: usize,
    /// A point of the profile whose cost is below the fit's: the fit had not converged.
    pub lower_cost: Option<(f64, f64)>,
}

/// A profile's runs: parameter `fixed` held at `fixed_value`, the others free; at most `limit`
/// runs, unlimited by the search's budget.
struct Restricted<'e, 'a> {
    evaluator: &'e Evaluator<'a>,
    fixed: usize,
    fixed_value: f64,
    free: Vec<usize>,
    runs: Cell<usize>,
    limit: usize,
}

impl RunProblem for Restricted<'_, '_> {
    fn values_of(&self, u: &[f64]) -> Vec<f64> {
        let parameters = &self.evaluator.parameters;
        let mut values = vec![self.fixed_value; parameters.len()];
        for (k, &j) in self.free.iter().enumerate() {
            values[j] = parameters[j].from_unit(0.5 * (1.0 + u[k].sin()));
        }
        values[self.fixed] = self.fixed_value;
        values
    }

    fn run(&self, points: &[Vec<f64>], _phase: &str) -> Option<Vec<Vec<f64>>> {
        if self.runs.get() + points.len() > self.limit {
            return None;
        }
        self.runs.set(self.runs.get() + points.len());
        self.evaluator
            .evaluate_batch(points, "profile", false)
            .into_iter()
            .map(|r| r.ok().flatten())
            .collect()
    }
}

/// The others re-optimised with parameter `j` fixed at `value`, from `warm`: (cost, values,
/// runs); `None` when no run succeeded or the limit came first.
fn reoptimise(
    evaluator: &Evaluator,
    j: usize,
    value: f64,
    warm: &[f64],
    step: f64,
    limit: usize,
) -> Option<(f64, Vec<f64>, usize)> {
    let parameters = &evaluator.parameters;
    let free: Vec<usize> = (0..parameters.len()).filter(|&k| k != j).collect();
    let u0: Vec<f64> = free
        .iter()
        .map(|&k| (2.0 * parameters[k].to_unit(warm[k]).clamp(1e-6, 1.0 - 1e-6) - 1.0).asin())
        .collect();
    let problem = Bounded::new(
        Restricted {
            evaluator,
            fixed: j,
            fixed_value: value,
            free,
            runs: Cell::new(0),
            limit,
        },
        u0,
        step,
    );
    if problem.problem.free.is_empty() {
        let r = problem.residuals()?;
        return Some((cost_of(r.as_slice()), problem.problem.values_of(&[]), 1));
    }
    let (problem, _) = LevenbergMarquardt::new()
        .with_ftol(1e-6)
        .with_xtol(1e-6)
        .with_gtol(1e-8)
        .with_patience(4)
        .minimize(problem);
    let u = problem.u.as_slice().to_vec();
    let r = problem.residuals_at(&u)?;
    Some((
        cost_of(r.as_slice()),
        problem.problem.values_of(&u),
        problem.problem.runs.get(),
    ))
}

/// The search coordinate of `p` (ln p for log) and back.
fn theta(p: &FitParameter, value: f64) -> f64 {
    if p.log { value.ln() } else { value }
}
fn from_theta(p: &FitParameter, theta: f64) -> f64 {
    if p.log { theta.exp() } else { theta }
}

/// The profile of parameter `j` from the optimum `best` (cost `cost`), with the residual
/// variance `variance` and the Wald standard error `se` (the first step's scale).
#[allow(clippy::too_many_arguments)]
pub fn profile(
    evaluator: &Evaluator,
    j: usize,
    best: &[f64],
    cost: f64,
    variance: f64,
    se: f64,
    settings: &IntervalConfig,
    difference_step: f64,
) -> Profile {
    let p = evaluator.parameters[j].clone();
    let n = best.len();
    let limit = settings.max_evaluations.unwrap_or(30 * n).max(2);
    let threshold = chi_square_95();
    let (lo, hi) = (theta(&p, p.lower), theta(&p, p.upper));
    let range = hi - lo;
    let centre = theta(&p, best[j]);
    let se_theta = if p.log { se / best[j] } else { se };
    let first = if se_theta.is_finite() && se_theta > 0.0 {
        (0.5 * se_theta).clamp(range / 1000.0, range / 4.0)
    } else {
        range / 20.0
    };
    let mut profile = Profile {
        parameter: j,
        points: vec![(best[j], cost, 0.0)],
        low: ProfileEnd {
            value: p.lower,
            open: None,
        },
        high: ProfileEnd {
            value: p.upper,
            open: None,
        },
        evaluations: 0,
        lower_cost: None,
    };
    for direction in [-1.0, 1.0] {
        let bound = if direction < 0.0 { lo } else { hi };
        let (mut at, mut delta, mut step) = (centre, 0.0f64, first);
        let mut warm = best.to_vec();
        let mut end = None;
        for _ in 0..settings.points {
            let next = if direction < 0.0 {
                (at - step).max(lo)
            } else {
                (at + step).min(hi)
            };
            if (next - at).abs() <= 1e-15 * range.max(1.0) {
                end = Some(ProfileEnd {
                    value: from_theta(&p, bound),
                    open: Some("reached the bound below the threshold".into()),
                });
                break;
            }
            let left = limit.saturating_sub(profile.evaluations);
            let Some((c, values, runs)) = reoptimise(
                evaluator,
                j,
                from_theta(&p, next),
                &warm,
                difference_step,
                left,
            ) else {
                end = Some(ProfileEnd {
                    value: from_theta(&p, at),
                    open: Some("the evaluation limit (or a failed run) ended the profile".into()),
                });
                break;
            };
            profile.evaluations += runs;
            let d = 2.0 * (c - cost) / variance;
            profile.points.push((from_theta(&p, next), c, d));
            if c < cost && profile.lower_cost.is_none_or(|(_, l)| c < l) {
                profile.lower_cost = Some((from_theta(&p, next), c));
            }
            if d >= threshold {
                // sqrt(Delta chi^2) is linear in theta where the cost is quadratic.
                let (a, b) = (delta.max(0.0).sqrt(), d.sqrt());
                let w = ((threshold.sqrt() - a) / (b - a)).clamp(0.0, 1.0);
                end = Some(ProfileEnd {
                    value: from_theta(&p, at + w * (next - at)),
                    open: None,
                });
                break;
            }
            if d - delta < 0.25 * threshold {
                step = (2.0 * step).min(range / 4.0);
            }
            (at, delta, warm) = (next, d, values);
        }
        let end = end.unwrap_or_else(|| ProfileEnd {
            value: from_theta(&p, at),
            open: Some(format!(
                "{} points did not reach the threshold",
                settings.points
            )),
        });
        if direction < 0.0 {
            profile.low = end;
        } else {
            profile.high = end;
        }
    }
    profile.points.sort_by(|a, b| a.0.total_cmp(&b.0));
    profile
}

/// The report's line for a profile interval: kind and reason.
pub fn profile_kind(profile: &Profile, why: &str) -> String {
    let mut kind = format!("profile likelihood (Wald not trusted: {why})");
    for (side, end) in [("lower", &profile.low), ("upper", &profile.high)] {
        if let Some(open) = &end.open {
            kind.push_str(&format!(
                "; {side} end open ({open}): not bounded by the data on that side"
            ));
        }
    }
    if let Some((value, cost)) = profile.lower_cost {
        kind.push_str(&format!(
            "; the profile found a lower cost {cost:.6e} at {value:.6e}: the fit had not converged"
        ));
    }
    kind
}

/// `profiles.csv`: every profile point.
pub fn profiles_csv(names: &[String], profiles: &[Profile]) -> String {
    let mut text = String::from("name,value,cost,delta_chi2\n");
    for profile in profiles {
        for (value, cost, delta) in &profile.points {
            text.push_str(&format!(
                "\"{}\",{value:?},{cost:?},{delta:?}\n",
                names[profile.parameter]
            ));
        }
    }
    text
}

/// Item 1 at the optimum: the Wald intervals in the search space, then a profile for every
/// parameter whose Wald interval is not to be trusted (or all, or none, as `[intervals]` says);
/// writes `profiles.csv` into `out` when there are profiles. Returns the report's notes (Markdown)
/// and the files written.
pub fn apply(
    evaluator: &Evaluator,
    settings: &IntervalConfig,
    difference_step: f64,
    search: &super::optimizer::Search,
    statistics: &mut Statistics,
    out: &std::path::Path,
    stopped: bool,
) -> crate::Result<(String, Vec<std::path::PathBuf>)> {
    let (best, cost) = (search.best.as_slice(), search.cost);
    let parameters = evaluator.parameters.clone();
    let names: Vec<String> = parameters.iter().map(|p| p.name.clone()).collect();
    to_search_space(&parameters, best, statistics);
    let reasons = distrust(&parameters, &names, best, statistics, settings);
    let variance = statistics.residual_variance;
    let mut notes = String::from("\n## Intervals\n\n");
    let chosen: Vec<usize> = (0..parameters.len())
        .filter(|&j| match settings.profile {
            ProfileMode::All => true,
            ProfileMode::Auto => reasons[j].is_some(),
            ProfileMode::None => false,
        })
        .collect();
    let skip = if stopped {
        Some("the evaluation limit or time budget ended the search, so the point is not an optimum")
    } else if !(variance.is_finite() && variance > 0.0) {
        Some("the fit has no degrees of freedom (no residual variance)")
    } else {
        None
    };
    if let Some(why) = skip
        && !chosen.is_empty()
    {
        for (j, reason) in reasons.iter().enumerate() {
            if let Some(reason) = reason {
                statistics.interval_kinds[j]
                    .push_str(&format!(" (not trusted: {reason}; no profile)"));
            }
        }
        notes.push_str(&format!("No profiles: {why}.\n\n"));
        return Ok((notes, Vec::new()));
    }
    notes.push_str(&format!(
        "Wald intervals are computed in the search space (log for `log = true`) and mapped back. Profile-likelihood intervals (Raue et al. 2009; `[intervals] profile = \"{}\"`): the parameter fixed on steps away from the optimum, the others re-optimised, the end where `(SSR - SSR_min) / s^2` crosses chi^2(1, 0.95) = {:.3}.\n\n| parameter | why Wald is not trusted | Wald 95 % | profile 95 % | runs |\n|---|---|---|---|---|\n",
        match settings.profile { ProfileMode::Auto => "auto", ProfileMode::All => "all", ProfileMode::None => "none" },
        chi_square_95()
    ));
    let mut profiles = Vec::new();
    for &j in &chosen {
        let why = reasons[j].clone().unwrap_or_else(|| "profile = all".into());
        let se = statistics.naive_standard_errors[j];
        let found = profile(
            evaluator,
            j,
            best,
            cost,
            variance,
            se,
            settings,
            difference_step,
        );
        let wald = statistics.intervals[j];
        statistics.intervals[j] = (found.low.value, found.high.value);
        statistics.interval_kinds[j] = profile_kind(&found, &why);
        notes.push_str(&format!(
            "| `{}` | {why} | [{:.6e}, {:.6e}] | [{:.6e}{}, {:.6e}{}] | {} |\n",
            names[j],
            wald.0,
            wald.1,
            found.low.value,
            if found.low.open.is_some() {
                " (open)"
            } else {
                ""
            },
            found.high.value,
            if found.high.open.is_some() {
                " (open)"
            } else {
                ""
            },
            found.evaluations
        ));
        profiles.push(found);
    }
    for (j, reason) in reasons.iter().enumerate() {
        if let Some(why) = reason
            && !chosen.contains(&j)
        {
            statistics.interval_kinds[j].push_str(&format!(" (not trusted: {why}; no profile)"));
        }
    }
    if chosen.is_empty() {
        notes.push_str("| (none) | every Wald interval is trusted | | | |\n");
    }
    notes.push('\n');
    let mut written = Vec::new();
    if !profiles.is_empty() {
        let path = out.join("profiles.csv");
        std::fs::write(&path, profiles_csv(&names, &profiles))
            .map_err(|e| crate::Error::io(&path, e))?;
        written.push(path);
    }
    Ok((notes, written))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_log_parameter_interval_stays_positive_and_matches_the_log_space_one() {
        let p = FitParameter {
            name: "a.b".into(),
            lower: 0.1,
            upper: 0.3,
            start: None,
            log: true,
        };
        // The case: 0.151 with se 0.55 gave [-0.93, 1.23] in linear space.
        let (low, high) = wald(&p, 0.151, 0.55, 1.96);
        assert!(low > 0.0 && high > 0.151);
        assert!(((0.151f64.ln() - low.ln()) - 1.96 * 0.55 / 0.151).abs() < 1e-12);
        assert!(((high.ln() - 0.151f64.ln()) - 1.96 * 0.55 / 0.151).abs() < 1e-12);
        // A narrow one is the linear one to first order.
        let (low, high) = wald(&p, 0.2, 1e-4, 1.96);
        assert!((low - (0.2 - 1.96e-4)).abs() < 1e-7 && (high - (0.2 + 1.96e-4)).abs() < 1e-7);
        assert!((chi_square_95() - 3.841_458_8).abs() < 1e-6);
    }
}

//! The checks of a calibration config: every error names the key and what was expected, every
//! count and number its limit (`limits.rs`).

use super::{
    Config, ExperimentConfig, MAX_TIME_BUDGET, SignalConfig, TargetConfig, TargetKind,
    parameter_text,
};
use crate::limits;
use crate::{Error, Result};

fn bad(key: &str, what: String) -> Error {
    Error::Usage(format!("calibration config: `{key}`: {what}"))
}

fn check_window(key: &str, window: Option<[f64; 2]>) -> Result<()> {
    if let Some([from, to]) = window
        && !(from.is_finite() && to.is_finite() && from < to)
    {
        return Err(bad(
            key,
            format!("expected [from, to] with from < to (s), got [{from}, {to}]"),
        ));
    }
    Ok(())
}

impl Config {
    pub(super) fn check(&self) -> Result<()> {
        self.intervals
            .check()
            .map_err(|(key, what)| bad(key, what))?;
        self.check_optimizer()?;
        self.check_parameters()?;
        if self.experiments.is_empty() {
            return Err(bad(
                "experiments",
                "expected at least one [[experiments]] entry".into(),
            ));
        }
        for (index, e) in self.experiments.iter().enumerate() {
            self.check_experiment(index, e)?;
        }
        Ok(())
    }

    fn check_parameters(&self) -> Result<()> {
        if self.parameters.is_empty() {
            return Err(bad(
                "parameters",
                "expected at least one [[parameters]] entry".into(),
            ));
        }
        for (index, p) in self.parameters.iter().enumerate() {
            let key = format!("parameters[{index}] ({})", p.name);
            if !p.name.contains('.') {
                return Err(bad(
                    &format!("parameters[{index}].name"),
                    format!("expected component.variable, got `{}`", p.name),
                ));
            }
            if self.parameters[..index].iter().any(|q| q.name == p.name) {
                return Err(bad(&key, "is listed twice".into()));
            }
            if !(p.lower.is_finite() && p.upper.is_finite() && p.lower < p.upper) {
                return Err(bad(
                    &format!("{key}.lower/upper"),
                    format!(
                        "expected finite lower < upper, got {} and {}",
                        p.lower, p.upper
                    ),
                ));
            }
            if p.log && p.lower <= 0.0 {
                return Err(bad(
                    &format!("{key}.lower"),
                    format!("log = true needs lower > 0, got {}", p.lower),
                ));
            }
            let start = p.start_value();
            if !(start >= p.lower && start <= p.upper) {
                return Err(bad(
                    &format!("{key}.start"),
                    format!(
                        "expected a value in [{}, {}], got {start}",
                        p.lower, p.upper
                    ),
                ));
            }
        }
        Ok(())
    }

    fn check_optimizer(&self) -> Result<()> {
        let o = &self.optimizer;
        if o.max_evaluations == 0 {
            return Err(bad(
                "optimizer.max_evaluations",
                "expected at least 1".into(),
            ));
        }
        if let Some(budget) = o.time_budget
            && !(budget > 0.0 && budget <= MAX_TIME_BUDGET)
        {
            return Err(bad(
                "optimizer.time_budget",
                format!("expected 0 < seconds <= {MAX_TIME_BUDGET:e}, got {budget:e}"),
            ));
        }
        if !(o.difference_step > 0.0 && o.difference_step < 0.1) {
            return Err(bad(
                "optimizer.difference_step",
                format!("expected 0 < step < 0.1, got {}", o.difference_step),
            ));
        }
        if o.tolerance.is_nan() || o.tolerance <= 0.0 {
            return Err(bad(
                "optimizer.tolerance",
                format!("expected > 0, got {}", o.tolerance),
            ));
        }
        for (key, value, limit) in [
            (
                "optimizer.lhs_samples",
                o.lhs_samples,
                limits::MAX_LHS_SAMPLES,
            ),
            (
                "optimizer.max_evaluations",
                o.max_evaluations,
                limits::MAX_EVALUATIONS,
            ),
            ("optimizer.jobs", o.jobs, limits::MAX_JOBS),
        ] {
            limits::count(key, value, limit).map_err(|(key, what)| bad(&key, what))?;
        }
        Ok(())
    }

    fn check_experiment(&self, index: usize, e: &ExperimentConfig) -> Result<()> {
        let key = format!("experiments[{index}] ({})", e.name);
        if self.experiments[..index].iter().any(|f| f.name == e.name) {
            return Err(bad(&key, "the name is used twice".into()));
        }
        if e.signals.is_empty() && e.targets.is_empty() {
            return Err(bad(
                &key,
                "expected at least one [[experiments.signals]] or [[experiments.targets]]".into(),
            ));
        }
        if !e.signals.is_empty() && e.measured.is_none() {
            return Err(bad(
                &format!("{key}.measured"),
                "signals need a measured CSV file (or --data NAME=FILE)".into(),
            ));
        }
        if let Some(step) = e.step
            && (step.is_nan() || step <= 0.0)
        {
            return Err(bad(
                &format!("{key}.step"),
                format!("expected > 0, got {step}"),
            ));
        }
        for (what, time) in [("start_time", e.start_time), ("stop_time", e.stop_time)] {
            if let Some(time) = time
                && !time.is_finite()
            {
                return Err(bad(
                    &format!("{key}.{what}"),
                    format!("expected a finite time (s), got {time}"),
                ));
            }
        }
        if !e.replay.is_empty() && e.measured.is_none() {
            return Err(bad(
                &format!("{key}.replay"),
                "replays columns of the measured file: expected `measured` (or --data NAME=FILE)"
                    .into(),
            ));
        }
        if !e.replay.is_empty() && e.input.is_some() {
            return Err(bad(
                &format!("{key}.replay"),
                "expected either `input` or `replay`: the inputs come from one table".into(),
            ));
        }
        for name in e.parameters.keys() {
            if self.parameters.iter().any(|p| &p.name == name) {
                return Err(bad(
                    &format!("{key}.parameters.{name}"),
                    "is also a fitted parameter".into(),
                ));
            }
            parameter_text(&e.parameters[name])
                .map_err(|what| bad(&format!("{key}.parameters.\"{name}\""), what))?;
        }
        for (number, s) in e.signals.iter().enumerate() {
            check_signal(&format!("{key}.signals[{number}] ({})", s.model), s)?;
        }
        for (number, t) in e.targets.iter().enumerate() {
            check_target(&format!("{key}.targets[{number}] ({})", t.kind.as_str()), t)?;
        }
        Ok(())
    }
}

fn check_signal(key: &str, s: &SignalConfig) -> Result<()> {
    // Finding 17: `weight = 1e308` squared to inf, reported as a run that did not run.
    if !(s.scale >= limits::MIN_SCALE && s.scale <= limits::MAX_MAGNITUDE) {
        return Err(bad(
            &format!("{key}.scale"),
            format!(
                "expected {:e} <= scale <= {:e}, got {:e}",
                limits::MIN_SCALE,
                limits::MAX_MAGNITUDE,
                s.scale
            ),
        ));
    }
    if !(s.weight >= 0.0 && s.weight <= limits::MAX_WEIGHT) {
        return Err(bad(
            &format!("{key}.weight"),
            format!(
                "expected 0 <= weight <= {:e}, got {:e}",
                limits::MAX_WEIGHT,
                s.weight
            ),
        ));
    }
    check_window(&format!("{key}.window"), s.window)?;
    Ok(())
}

fn check_target(key: &str, t: &TargetConfig) -> Result<()> {
    if !(t.tolerance >= 1.0 / limits::MAX_MAGNITUDE && t.tolerance <= limits::MAX_MAGNITUDE) {
        return Err(bad(
            &format!("{key}.tolerance"),
            format!(
                "expected {:e} <= tolerance <= {:e}, got {:e}",
                1.0 / limits::MAX_MAGNITUDE,
                limits::MAX_MAGNITUDE,
                t.tolerance
            ),
        ));
    }
    for (what, value) in [("target", t.target), ("factor", t.factor)] {
        if !limits::in_range(value) {
            return Err(bad(
                &format!("{key}.{what}"),
                format!(
                    "expected a finite number of magnitude <= {:e}, got {value:e}",
                    limits::MAX_MAGNITUDE
                ),
            ));
        }
    }
    check_window(&format!("{key}.window"), t.window)?;
    match t.kind {
        TargetKind::IlcRmse | TargetKind::IlcMinRmse | TargetKind::IlcBestTrial => {
            if t.axis.is_none_or(|a| a == 0) {
                return Err(bad(
                    &format!("{key}.axis"),
                    "expected an axis number 1, 2, ...".into(),
                ));
            }
            if t.kind == TargetKind::IlcRmse && t.trial.is_none_or(|n| n < 1) {
                return Err(bad(
                    &format!("{key}.trial"),
                    "expected a trial number 1, 2, ...".into(),
                ));
            }
        }
        TargetKind::Rmse | TargetKind::MaxError => {
            if t.reference.is_none() || t.actual.is_none() {
                return Err(bad(
                    key,
                    "expected `reference` and `actual` column names".into(),
                ));
            }
        }
        TargetKind::RiseTime => {
            if t.actual.is_none() {
                return Err(bad(
                    &format!("{key}.actual"),
                    "expected the column whose rise time is measured".into(),
                ));
            }
            if let Some(f) = t.fraction
                && !(f > 0.0 && f < 1.0)
            {
                return Err(bad(
                    &format!("{key}.fraction"),
                    format!("expected 0 < fraction < 1, got {f}"),
                ));
            }
        }
    }
    Ok(())
}

//! The bounds of a calibration, checked before anything runs (issue 20 findings 8 and 17: a stop
//! time of 1e300, a tiny step or `lhs_samples = 1e8` died allocating memory; NaN, inf or 1e300 in
//! measured data and a weight of 1e308 turned every cost into NaN or inf, reported as "no point
//! of the start sample ran (0 failed)").
//!
//! A run itself is bounded as `pamsim run` bounds it (the master's grid: at most
//! [`cosim::algorithms::MAX_STEPS`] steps, a step that advances time); a calibration keeps per run
//! only the residuals it compares (streamed, see `objective.rs`), so what it holds in memory is
//! bounded by [`MAX_RESIDUALS`] and, for the Jacobian, [`MAX_JACOBIAN_ENTRIES`].

/// Latin-hypercube points of the global search (each one run; the points are made up front).
pub const MAX_LHS_SAMPLES: usize = 100_000;
/// Evaluations of one calibration (`optimizer.max_evaluations`, `--max-evaluations`), profile
/// runs (`intervals.max_evaluations`) and designed candidates (`design.max_evaluations`).
pub const MAX_EVALUATIONS: usize = 10_000_000;
/// Parallel runs (`optimizer.jobs`, `--jobs`).
pub const MAX_JOBS: usize = 1024;
/// Profile points per side (`intervals.points`), check points (`--check-points`), harmonics and
/// designed inputs (`design.harmonics`, `design.inputs`).
pub const MAX_POINTS: usize = 10_000;
/// Residuals of one evaluation (all experiments): 80 MB as one vector of f64.
pub const MAX_RESIDUALS: usize = 10_000_000;
/// Residuals times fitted parameters: the Jacobian's 400 MB.
pub const MAX_JACOBIAN_ENTRIES: usize = 50_000_000;
/// The largest magnitude of a measured value, a target and of 1 / tolerance: its square, summed
/// over every residual, stays far from overflow (1e30 per residual).
pub const MAX_MAGNITUDE: f64 = 1e15;
/// The largest signal weight (a relative importance).
pub const MAX_WEIGHT: f64 = 1e6;
/// A residual scale lies in [MIN_SCALE, MAX_MAGNITUDE].
pub const MIN_SCALE: f64 = 1e-15;

/// `value` of `key` within `1..=limit`, else what was expected.
pub fn count(key: &str, value: usize, limit: usize) -> Result<(), (String, String)> {
    if value > limit {
        return Err((
            key.to_string(),
            format!("expected at most {limit}, got {value}"),
        ));
    }
    Ok(())
}

/// Whether a measured or configured number is finite and within [`MAX_MAGNITUDE`].
pub fn in_range(value: f64) -> bool {
    value.is_finite() && value.abs() <= MAX_MAGNITUDE
}

/// The residual count of a problem (`residuals` in all, `parameters` fitted) within the bounds.
pub fn residuals(residuals: u64, parameters: usize) -> Result<(), String> {
    if residuals > MAX_RESIDUALS as u64 {
        return Err(format!(
            "{residuals} residuals per evaluation: more than the limit of {MAX_RESIDUALS} (a shorter window, a larger step or fewer signals)"
        ));
    }
    let entries = residuals.saturating_mul(parameters as u64);
    if entries > MAX_JACOBIAN_ENTRIES as u64 {
        return Err(format!(
            "{residuals} residuals x {parameters} parameters: a Jacobian of more than the limit of {MAX_JACOBIAN_ENTRIES} entries"
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_and_residuals_name_the_limit() {
        assert!(count("a", 10, 10).is_ok());
        let (key, what) = count("optimizer.lhs_samples", 100_000_000, MAX_LHS_SAMPLES).unwrap_err();
        assert_eq!(key, "optimizer.lhs_samples");
        assert!(
            what.contains("at most 100000") && what.contains("100000000"),
            "{what}"
        );
        assert!(residuals(1000, 11).is_ok());
        let what = residuals(60_000_000_000, 1).unwrap_err();
        assert!(
            what.contains("60000000000") && what.contains("10000000"),
            "{what}"
        );
        let what = residuals(9_000_000, 11).unwrap_err();
        assert!(what.contains("50000000"), "{what}");
        assert!(
            in_range(-1e15) && !in_range(1e300) && !in_range(f64::NAN) && !in_range(f64::INFINITY)
        );
    }
}

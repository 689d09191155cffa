//! The linearised least-squares statistics at a calibration's optimum.
//!
//! Statistics are the linearised least-squares ones: with the residual Jacobian `J` (in the
//! parameters' own units, central differences at the optimum), `m` residuals, `n` parameters and
//! `s^2 = sum r^2 / (m - n)`, the covariance is `s^2 (J^T J)^-1` (computed on columns scaled
//! by |p|; when `J` is rank-deficient a parameter in the null space gets an infinite interval),
//! the 95 % interval `p +- t(0.975, m - n) se`, the correlation `C_ij / (se_i se_j)`, and the local sensitivity `|p_j| ||J_j|| / sqrt(m)`: the RMS change of
//! the (scaled) residuals for a 100 % change of the parameter.
//!
//! That covariance (reported as `naive`) assumes independent residuals. Measured time series are
//! not (encoder quantization of a slow angle, filtered noise, disturbances): the reported one is
//! the heteroskedasticity-and-autocorrelation-consistent sandwich
//! `m/(m-n) (J^T J)^-1 Omega (J^T J)^-1`, `Omega` the Newey-West (1987) Bartlett-kernel long-run
//! covariance of the scores `J_t^T r_t` of each experiment's time series, bandwidth by Andrews
//! (1991)'s AR(1) plug-in rule (see [`statistics`]).

use nalgebra::DMatrix;

use super::objective::ExperimentOutcome;

/// Linearised statistics at the optimum.
#[derive(Debug, Clone)]
pub struct Statistics {
    pub residuals: usize,
    pub degrees_of_freedom: usize,
    pub residual_variance: f64,
    pub t_quantile: f64,
    /// The reported standard errors: the HAC sandwich (Newey-West, Bartlett kernel, Andrews'
    /// bandwidth) over the time series of `series`; the naive ones when no series is given.
    pub standard_errors: Vec<f64>,
    pub intervals: Vec<(f64, f64)>,
    /// `s^2 (J^T J)^-1`: independent residuals assumed.
    pub naive_standard_errors: Vec<f64>,
    pub naive_intervals: Vec<(f64, f64)>,
    /// Student's t quantile `t(1 - 0.025 / n, m - n)` of the simultaneous intervals.
    pub simultaneous_quantile: f64,
    /// Bonferroni's simultaneous 95 % intervals `p +- t(1 - 0.025 / n, m - n) se` (HAC se): all
    /// n of them hold the truths together with probability at least 95 %.
    pub simultaneous_intervals: Vec<(f64, f64)>,
    /// Andrews' Bartlett bandwidth of each series with more than one time point.
    pub bandwidths: Vec<f64>,
    /// The correlations of the reported (HAC) covariance.
    pub correlations: DMatrix<f64>,
    pub sensitivities: Vec<f64>,
    /// `J^T J` is singular to working precision: some combination of parameters is not identifiable.
    pub rank_deficient: bool,
    /// What each reported interval is (`wald`, `wald (log space)`, `profile likelihood (...)`) and why.
    pub interval_kinds: Vec<String>,
}

/// One time series of residuals whose errors may be correlated in time: `series[t]` holds the
/// indices (into the residual vector) of the residuals taken at its t-th time point, one per
/// signal that shares the time grid. Different series are taken as independent.
pub type ScoreSeries = Vec<Vec<usize>>;

/// The series of an outcome set, indices in [`super::objective::flatten`]'s order: per experiment
/// one series whose time points hold every signal's residual when all its signals share one grid
/// (so errors correlated across signals, such as a disturbance seen in an angle and a pressure,
/// are counted too), else one series per signal; every scalar target a series of one point.
pub fn score_series(outcomes: &[ExperimentOutcome]) -> Vec<ScoreSeries> {
    let layout: Vec<ExperimentLayout> = outcomes
        .iter()
        .map(|o| {
            let signals = o
                .signals
                .iter()
                .map(|s| (s.time.as_slice(), s.residuals.len()))
                .collect();
            (signals, o.targets.len())
        })
        .collect();
    series_of_layout(&layout)
}

/// An experiment's signals (time grid, number of residuals) and its number of targets.
type ExperimentLayout<'a> = (Vec<(&'a [f64], usize)>, usize);

/// [`score_series`] from each experiment's signals (time grid, number of residuals) and number
/// of targets.
fn series_of_layout(experiments: &[ExperimentLayout]) -> Vec<ScoreSeries> {
    let mut series = Vec::new();
    let mut offset = 0;
    for (signals, targets) in experiments {
        let shared = signals
            .first()
            .is_some_and(|first| signals.iter().all(|s| s.0 == first.0 && s.1 == first.1));
        if shared {
            let points = signals[0].1;
            let mut starts = Vec::new();
            for signal in signals {
                starts.push(offset);
                offset += signal.1;
            }
            series.push(
                (0..points)
                    .map(|t| starts.iter().map(|s| s + t).collect())
                    .collect(),
            );
        } else {
            for signal in signals {
                series.push((0..signal.1).map(|t| vec![offset + t]).collect());
                offset += signal.1;
            }
        }
        for _ in 0..*targets {
            series.push(vec![vec![offset]]);
            offset += 1;
        }
    }
    series
}

/// Andrews' (1991, Econometrica 59(3), 817-858, eqs. 5.1, 6.2 and 6.4) automatic bandwidth of
/// the Bartlett kernel from AR(1) fits of each score column a (slope rho_a, innovation variance
/// sigma_a^2): `alpha(1) = sum_a 4 rho_a^2 sigma_a^4 / ((1 - rho_a)^6 (1 + rho_a)^2) / sum_a
/// sigma_a^4 / (1 - rho_a)^4`, `S_T = 1.1447 (alpha(1) T)^(1/3)`, at most T - 1. |rho| is clipped
/// at 0.99 (a unit root has no long-run variance).
pub fn andrews_bartlett_bandwidth(scores: &DMatrix<f64>) -> f64 {
    let (t_len, n) = scores.shape();
    if t_len < 2 {
        return 0.0;
    }
    let (mut numerator, mut denominator) = (0.0, 0.0);
    for a in 0..n {
        let g = scores.column(a);
        let lagged: f64 = (1..t_len).map(|t| g[t - 1] * g[t - 1]).sum();
        if lagged <= 0.0 || !lagged.is_finite() {
            continue;
        }
        let rho = ((1..t_len).map(|t| g[t] * g[t - 1]).sum::<f64>() / lagged).clamp(-0.99, 0.99);
        let sigma2 = (1..t_len)
            .map(|t| (g[t] - rho * g[t - 1]).powi(2))
            .sum::<f64>()
            / (t_len - 1) as f64;
        let sigma4 = sigma2 * sigma2;
        numerator += 4.0 * rho * rho * sigma4 / ((1.0 - rho).powi(6) * (1.0 + rho).powi(2));
        denominator += sigma4 / (1.0 - rho).powi(4);
    }
    if denominator <= 0.0 {
        return 0.0;
    }
    (1.1447 * (numerator / denominator * t_len as f64).cbrt()).min((t_len - 1) as f64)
}

/// The Newey-West (1987, Econometrica 55(3), 703-708) estimate of the long-run covariance
/// `Var(sum_t g_t)` of a score series `g` (T x n): `Omega = Gamma_0 + sum_{l=1}^{l < S}
/// (1 - l/S) (Gamma_l + Gamma_l^T)`, `Gamma_l = sum_{t >= l} g_t g_{t-l}^T`, with the Bartlett
/// bandwidth `S` (positive semi-definite for any S).
pub fn bartlett_long_run_covariance(scores: &DMatrix<f64>, bandwidth: f64) -> DMatrix<f64> {
    let t_len = scores.nrows();
    let mut omega = scores.transpose() * scores;
    let mut lag = 1;
    while (lag as f64) < bandwidth && lag < t_len {
        let weight = 1.0 - lag as f64 / bandwidth;
        let gamma = scores.rows(lag, t_len - lag).transpose() * scores.rows(0, t_len - lag);
        omega += (&gamma + gamma.transpose()) * weight;
        lag += 1;
    }
    omega
}

/// The 97.5 % quantile of Student's t with `dof` degrees of freedom (a table to 10, then the
/// Cornish-Fisher expansion, error below 1e-5).
pub fn t_quantile_975(dof: usize) -> f64 {
    match dof {
        0 => f64::NAN,
        1 => 12.706_204_736,
        2 => 4.302_652_730,
        3 => 3.182_446_305,
        4 => 2.776_445_105,
        5 => 2.570_581_836,
        6 => 2.446_911_851,
        7 => 2.364_624_252,
        8 => 2.306_004_135,
        9 => 2.262_157_163,
        10 => 2.228_138_852,
        _ => {
            let z: f64 = 1.959_963_985;
            let v = dof as f64;
            let g1 = (z.powi(3) + z) / 4.0;
            let g2 = (5.0 * z.powi(5) + 16.0 * z.powi(3) + 3.0 * z) / 96.0;
            let g3 = (3.0 * z.powi(7) + 19.0 * z.powi(5) + 17.0 * z.powi(3) - 15.0 * z) / 384.0;
            let g4 = (79.0 * z.powi(9) + 776.0 * z.powi(7) + 1482.0 * z.powi(5)
                - 1920.0 * z.powi(3)
                - 945.0 * z)
                / 92160.0;
            z + g1 / v + g2 / v.powi(2) + g3 / v.powi(3) + g4 / v.powi(4)
        }
    }
}

/// The `probability` quantile of Student's t with `dof` degrees of freedom (crate `statrs`); NaN
/// for no degrees of freedom.
pub fn t_quantile(probability: f64, dof: usize) -> f64 {
    use statrs::distribution::{ContinuousCDF, Normal, StudentsT};
    if dof == 0 {
        return f64::NAN;
    }
    if dof > 100_000 {
        // Beyond the t table's use: the normal's (their difference is below 1e-4 at 0.9995).
        return Normal::standard().inverse_cdf(probability);
    }
    StudentsT::new(0.0, 1.0, dof as f64)
        .map(|t| t.inverse_cdf(probability))
        .unwrap_or(f64::NAN)
}

/// Statistics from the Jacobian `jacobian` (m x n, d residual / d parameter), the residuals, the
/// fitted values and the residuals' time series (see [`ScoreSeries`]; empty: independent
/// residuals, the reported errors are the naive ones).
///
/// Naive: `C = s^2 (J^T J)^-1`, `s^2 = SSR / (m - n)`. Reported (HAC sandwich, White 1980 with
/// Newey-West 1987 per series): `C = m / (m - n) (J^T J)^-1 (sum_b Omega_b) (J^T J)^-1`, where
/// `Omega_b` is [`bartlett_long_run_covariance`] of the series b's scores `g_t = sum_{i at t}
/// J_i^T r_i` with [`andrews_bartlett_bandwidth`]; `m / (m - n)` is the degrees-of-freedom factor
/// that makes it equal the naive one for white residuals. Intervals `p +- t(0.975, m - n) se`.
pub fn statistics(
    jacobian: &DMatrix<f64>,
    residuals: &[f64],
    values: &[f64],
    series: &[ScoreSeries],
) -> Statistics {
    let (m, n) = jacobian.shape();
    let dof = m.saturating_sub(n);
    let sum_of_squares: f64 = residuals.iter().map(|r| r * r).sum();
    let variance = if dof > 0 {
        sum_of_squares / dof as f64
    } else {
        f64::NAN
    };
    // Columns scaled by the parameters' magnitudes first: a pressure in Pa beside a volume in m3
    // makes J^T J's entries differ by 1e18, beyond double precision's view of a rank.
    let scales: Vec<f64> = values
        .iter()
        .map(|v| if v.abs() > 0.0 { v.abs() } else { 1.0 })
        .collect();
    let scaled = DMatrix::from_fn(m, n, |i, j| jacobian[(i, j)] * scales[j]);
    let normal = scaled.transpose() * &scaled;
    let svd = normal.svd(true, true);
    let largest = svd.singular_values.max();
    let threshold = largest * 1e-12;
    let singular: Vec<usize> = (0..n)
        .filter(|&k| svd.singular_values[k].is_nan() || svd.singular_values[k] <= threshold)
        .collect();
    let rank_deficient = !singular.is_empty();
    let inverse = svd
        .clone()
        .pseudo_inverse(threshold)
        .unwrap_or_else(|_| DMatrix::from_element(n, n, f64::NAN));
    let naive = DMatrix::from_fn(n, n, |i, j| {
        inverse[(i, j)] * variance * scales[i] * scales[j]
    });
    let mut bandwidths = Vec::new();
    let robust = if series.is_empty() || dof == 0 {
        naive.clone()
    } else {
        let mut omega = DMatrix::zeros(n, n);
        for points in series {
            let scores = DMatrix::from_fn(points.len(), n, |t, j| {
                points[t]
                    .iter()
                    .filter(|&&i| i < m && i < residuals.len())
                    .map(|&i| scaled[(i, j)] * residuals[i])
                    .sum::<f64>()
            });
            let bandwidth = if points.len() > 1 {
                let bandwidth = andrews_bartlett_bandwidth(&scores);
                bandwidths.push(bandwidth);
                bandwidth
            } else {
                0.0
            };
            omega += bartlett_long_run_covariance(&scores, bandwidth);
        }
        let sandwich = &inverse * omega * &inverse * (m as f64 / dof as f64);
        DMatrix::from_fn(n, n, |i, j| sandwich[(i, j)] * scales[i] * scales[j])
    };
    // A parameter with a share in an unidentifiable direction has no finite interval.
    let v_t = svd.v_t.unwrap_or_else(|| DMatrix::zeros(n, n));
    let errors = |covariance: &DMatrix<f64>| -> Vec<f64> {
        (0..n)
            .map(|j| {
                if singular.iter().any(|&k| v_t[(k, j)].abs() > 1e-6) {
                    f64::INFINITY
                } else {
                    covariance[(j, j)].max(0.0).sqrt()
                }
            })
            .collect()
    };
    let t = t_quantile_975(dof);
    let simultaneous_quantile = t_quantile(1.0 - 0.025 / n.max(1) as f64, dof);
    let intervals_of = |errors: &[f64], t: f64| -> Vec<(f64, f64)> {
        values
            .iter()
            .zip(errors)
            .map(|(v, se)| (v - t * se, v + t * se))
            .collect()
    };
    let standard_errors = errors(&robust);
    let naive_standard_errors = errors(&naive);
    let correlations = DMatrix::from_fn(n, n, |i, j| {
        robust[(i, j)] / (standard_errors[i] * standard_errors[j])
    });
    let sensitivities = (0..n)
        .map(|j| values[j].abs() * jacobian.column(j).norm() / (m.max(1) as f64).sqrt())
        .collect();
    Statistics {
        residuals: m,
        degrees_of_freedom: dof,
        residual_variance: variance,
        t_quantile: t,
        intervals: intervals_of(&standard_errors, t),
        naive_intervals: intervals_of(&naive_standard_errors, t),
        simultaneous_quantile,
        simultaneous_intervals: intervals_of(&standard_errors, simultaneous_quantile),
        standard_errors,
        naive_standard_errors,
        bandwidths,
        correlations,
        sensitivities,
        rank_deficient,
        interval_kinds: vec!["wald".into(); n],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn straight_line_statistics_match_the_textbook_formulas() {
        // y = a + b x with residuals e: J = [1, x]; se(b) = s / sqrt(sum (x - mean)^2).
        let x = [0.0, 1.0, 2.0, 3.0, 4.0];
        let e = [0.1, -0.2, 0.05, 0.15, -0.1];
        let jacobian = DMatrix::from_fn(5, 2, |i, j| if j == 0 { 1.0 } else { x[i] });
        let stats = statistics(&jacobian, &e, &[1.0, 2.0], &[]);
        let s2 = e.iter().map(|r| r * r).sum::<f64>() / 3.0;
        let sxx: f64 = x.iter().map(|v| (v - 2.0) * (v - 2.0)).sum();
        assert!((stats.residual_variance - s2).abs() < 1e-15);
        assert!((stats.standard_errors[1] - (s2 / sxx).sqrt()).abs() < 1e-12);
        // se(a) = s sqrt(1/n + mean^2 / sxx); corr(a, b) = -mean / sqrt(sum x^2 / n).
        assert!((stats.standard_errors[0] - (s2 * (0.2 + 4.0 / sxx)).sqrt()).abs() < 1e-12);
        let corr = -2.0 / (30.0f64 / 5.0).sqrt();
        assert!((stats.correlations[(0, 1)] - corr).abs() < 1e-12);
        assert!((stats.t_quantile - 3.182446305).abs() < 1e-9);
        let (low, high) = stats.intervals[1];
        assert!((high - low - 2.0 * 3.182446305 * stats.standard_errors[1]).abs() < 1e-12);
        assert!(!stats.rank_deficient);
        // A duplicated column is not identifiable: no finite interval.
        let twice = DMatrix::from_fn(5, 2, |_, _| 1.0);
        let stats = statistics(&twice, &e, &[1.0, 1.0], &[]);
        assert!(stats.rank_deficient);
        assert!(stats.standard_errors.iter().all(|s| s.is_infinite()));
        // Regression (synthetic.toml with a ripple in Pa beside a volume in m3): columns 1e9 apart
        // in magnitude are not called singular, and the errors scale with the units.
        let units = [1e-5, 6000.0];
        let scaled = DMatrix::from_fn(5, 2, |i, j| jacobian[(i, j)] / units[j]);
        let stats = statistics(&scaled, &e, &[units[0], 2.0 * units[1]], &[]);
        assert!(!stats.rank_deficient);
        let plain = statistics(&jacobian, &e, &[1.0, 2.0], &[]);
        assert!((stats.standard_errors[1] / units[1] - plain.standard_errors[1]).abs() < 1e-9);
    }

    /// AR(1) residuals `e_t = rho e_{t-1} + w_t` on a straight-line fit `y = a + b t`: the exact
    /// variance of the least-squares slope is `c^T Sigma c` with `c_t = (t - mean) / Sxx` and
    /// `Sigma_st = rho^|s-t| / (1 - rho^2)`; for a trend regressor the naive `s^2 / Sxx` is too
    /// small by about `(1 - rho) / (1 + rho)` (1/9 at rho = 0.8). The HAC variance, averaged over
    /// replicates, approaches the exact one (the Bartlett kernel's bias is a few % at this T).
    #[test]
    fn hac_slope_variance_of_ar1_residuals_approaches_the_analytic_one() {
        use rand::{Rng, SeedableRng};
        let (t_len, rho, replicates) = (6000usize, 0.8f64, 16);
        let x: Vec<f64> = (0..t_len).map(|t| t as f64 / t_len as f64).collect();
        let mean = x.iter().sum::<f64>() / t_len as f64;
        let sxx: f64 = x.iter().map(|v| (v - mean).powi(2)).sum();
        let c: Vec<f64> = x.iter().map(|v| (v - mean) / sxx).collect();
        let mut exact = 0.0;
        for s in 0..t_len {
            let mut power = 1.0;
            let mut row = c[s] * c[s];
            for t in s + 1..t_len {
                power *= rho;
                row += 2.0 * c[s] * c[t] * power;
            }
            exact += row;
        }
        exact /= 1.0 - rho * rho;
        let asymptotic = (1.0 + rho) / (1.0 - rho) / ((1.0 - rho * rho) * sxx);
        assert!(
            (exact / asymptotic - 1.0).abs() < 0.01,
            "{exact} {asymptotic}"
        );
        let jacobian = DMatrix::from_fn(t_len, 2, |i, j| if j == 0 { 1.0 } else { x[i] });
        let series: Vec<ScoreSeries> = vec![(0..t_len).map(|t| vec![t]).collect()];
        let mut rng = rand::rngs::StdRng::seed_from_u64(11);
        let mut normal = move || {
            let (u, v): (f64, f64) = (rng.random(), rng.random());
            (-2.0 * (1.0 - u).ln()).sqrt() * (std::f64::consts::TAU * v).cos()
        };
        let (mut hac, mut naive) = (0.0, 0.0);
        for _ in 0..replicates {
            let mut e = vec![normal() / (1.0 - rho * rho).sqrt()];
            for t in 1..t_len {
                e.push(rho * e[t - 1] + normal());
            }
            // The least-squares residuals of the line fit (the values are then a and b).
            let e_mean = e.iter().sum::<f64>() / t_len as f64;
            let b = x.iter().zip(&e).map(|(x, e)| (x - mean) * e).sum::<f64>() / sxx;
            let r: Vec<f64> = x
                .iter()
                .zip(&e)
                .map(|(x, e)| e - e_mean - b * (x - mean))
                .collect();
            let stats = statistics(&jacobian, &r, &[1.0, 2.0], &series);
            assert_eq!(stats.bandwidths.len(), 1);
            assert!(stats.bandwidths[0] > 10.0, "{:?}", stats.bandwidths);
            hac += stats.standard_errors[1].powi(2) / replicates as f64;
            naive += stats.naive_standard_errors[1].powi(2) / replicates as f64;
        }
        let (hac, naive) = (hac / exact, naive / exact);
        assert!((0.85..1.1).contains(&hac), "HAC / exact = {hac}");
        let factor = (1.0 - rho) / (1.0 + rho);
        assert!(
            (naive / factor - 1.0).abs() < 0.1,
            "naive / exact = {naive}"
        );
        // White residuals: the HAC and the naive errors agree.
        let r: Vec<f64> = (0..t_len).map(|_| normal()).collect();
        let stats = statistics(&jacobian, &r, &[1.0, 2.0], &series);
        let ratio = stats.standard_errors[1] / stats.naive_standard_errors[1];
        assert!((ratio - 1.0).abs() < 0.15, "{ratio}");
    }

    #[test]
    fn score_series_group_signals_on_a_shared_grid() {
        let (grid, other, single) = ([0.0, 1.0, 2.0], [0.0, 1.0], [0.5]);
        let layout: Vec<ExperimentLayout> = vec![
            (vec![(&grid, 3), (&grid, 3)], 1),
            (vec![(&other, 2), (&single, 1)], 0),
        ];
        assert_eq!(
            series_of_layout(&layout),
            vec![
                vec![vec![0, 3], vec![1, 4], vec![2, 5]],
                vec![vec![6]],
                vec![vec![7], vec![8]],
                vec![vec![9]],
            ]
        );
    }

    #[test]
    fn t_quantiles_are_close_to_the_tables() {
        for (dof, table) in [
            (5, 2.570582),
            (10, 2.228139),
            (30, 2.042272),
            (1000, 1.962339),
        ] {
            assert!((t_quantile_975(dof) - table).abs() < 2e-4, "{dof}");
            assert!((t_quantile(0.975, dof) - table).abs() < 2e-4, "{dof}");
        }
        // Bonferroni over 11 parameters: the 1 - 0.025/11 quantiles (Simpson integration of the
        // density and bisection; the normal 2.83760 plus Cornish-Fisher (z^3 + z) / (4 v) at large v).
        assert!((t_quantile(1.0 - 0.025 / 11.0, 10) - 3.6388).abs() < 1e-3);
        assert!((t_quantile(1.0 - 0.025 / 11.0, 99_000) - 2.8377).abs() < 1e-3);
        assert!((t_quantile(1.0 - 0.025 / 11.0, 200_000) - 2.8376).abs() < 1e-3);
    }
}

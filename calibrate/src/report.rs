//! What a calibration leaves in its output folder: the fitted parameters as an SSP parameter set
//! (`fitted.ssv`), the statistics at the optimum (`parameters.csv`, `correlations.csv`,
//! `report.md`) and PNG plots (`fit-<experiment>.png`, `objective.png`). The statistics
//! themselves are computed in `statistics.rs` (re-exported here).

use std::path::{Path, PathBuf};

use plotters::prelude::*;

use super::config::FitParameter;
use super::objective::ExperimentOutcome;
use super::optimizer::{LoggedEvaluation, Search};
use crate::{Error, Result};
use plot::{COLOURS, FONT, draw_legend, draw_series, plot_error, register_fonts, title_bar};
use ssp::ssv_xml;
use ssp::{Parameter, SspType, System};

pub use crate::statistics::*;

/// The fitted values as an SSP parameter set (`component.variable` names, `ssv:Real`).
pub fn parameter_set_xml(parameters: &[FitParameter], values: &[f64]) -> String {
    let system = System {
        name: "fitted".into(),
        parameters: parameters
            .iter()
            .zip(values)
            .map(|(p, v)| {
                let (component, variable) = p.name.split_once('.').unwrap_or(("", &p.name));
                Parameter {
                    component: component.into(),
                    variable: variable.into(),
                    value_type: SspType::Real,
                    value: format!("{v:?}"),
                    unit: None,
                }
            })
            .collect(),
        ..System::default()
    };
    ssv_xml(&system)
}

fn write(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text).map_err(|e| Error::io(path, e))
}

/// Everything a report needs.
#[derive(Debug)]
pub struct ReportInput<'a> {
    pub config_path: &'a Path,
    pub system: &'a Path,
    pub measured: &'a [(String, Option<PathBuf>)],
    pub parameters: &'a [FitParameter],
    pub search: &'a Search,
    pub statistics: &'a Statistics,
    pub outcomes: &'a [ExperimentOutcome],
    pub history: &'a [LoggedEvaluation],
    pub evaluations: usize,
    pub wall_seconds: f64,
    /// Markdown appended before the file list (the profiles).
    pub notes: &'a str,
}

fn relative(value: f64, reference: f64) -> String {
    if reference != 0.0 {
        format!("{:.2} %", 100.0 * value / reference.abs())
    } else {
        "-".into()
    }
}

/// Writes fitted.ssv, parameters.csv, correlations.csv, report.md and the plots; returns the files.
pub fn write_report(out: &Path, input: &ReportInput) -> Result<Vec<PathBuf>> {
    let mut written = Vec::new();
    let statistics = input.statistics;
    let best = &input.search.best;
    let ssv = out.join("fitted.ssv");
    write(&ssv, &parameter_set_xml(input.parameters, best))?;
    written.push(ssv);

    let mut csv = String::from(
        "name,start,fitted,lower,upper,log,standard_error,ci95_low,ci95_high,sensitivity,at_bound,naive_standard_error,naive_ci95_low,naive_ci95_high,simultaneous95_low,simultaneous95_high,interval\n",
    );
    for (j, p) in input.parameters.iter().enumerate() {
        let at_bound = p.to_unit(best[j]) < 1e-3 || p.to_unit(best[j]) > 1.0 - 1e-3;
        csv.push_str(&format!(
            "\"{}\",{:?},{:?},{:?},{:?},{},{:?},{:?},{:?},{:?},{},{:?},{:?},{:?},{:?},{:?},\"{}\"\n",
            p.name,
            input.search.start[j],
            best[j],
            p.lower,
            p.upper,
            p.log,
            statistics.standard_errors[j],
            statistics.intervals[j].0,
            statistics.intervals[j].1,
            statistics.sensitivities[j],
            at_bound,
            statistics.naive_standard_errors[j],
            statistics.naive_intervals[j].0,
            statistics.naive_intervals[j].1,
            statistics.simultaneous_intervals[j].0,
            statistics.simultaneous_intervals[j].1,
            statistics.interval_kinds[j].replace('"', "'"),
        ));
    }
    let path = out.join("parameters.csv");
    write(&path, &csv)?;
    written.push(path);

    let n = input.parameters.len();
    let mut correlations = String::from("name");
    for p in input.parameters {
        correlations.push_str(&format!(",\"{}\"", p.name));
    }
    correlations.push('\n');
    for (i, p) in input.parameters.iter().enumerate() {
        correlations.push_str(&format!("\"{}\"", p.name));
        for j in 0..n {
            correlations.push_str(&format!(",{:.6}", statistics.correlations[(i, j)]));
        }
        correlations.push('\n');
    }
    let path = out.join("correlations.csv");
    write(&path, &correlations)?;
    written.push(path);

    let path = out.join("report.md");
    write(&path, &markdown(input))?;
    written.push(path);

    for outcome in input.outcomes {
        if outcome.signals.is_empty() {
            continue;
        }
        let path = out.join(format!("fit-{}.png", file_safe(&outcome.name)));
        plot_fit(&path, outcome)?;
        written.push(path);
    }
    let path = out.join("objective.png");
    plot_objective(&path, input.history)?;
    written.push(path);
    Ok(written)
}

pub(crate) fn file_safe(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

fn markdown(input: &ReportInput) -> String {
    let s = input.statistics;
    let search = input.search;
    let mut md = format!(
        "# Calibration report\n\nconfig `{}`, system `{}`\n\n",
        input.config_path.display(),
        input.system.display()
    );
    for (name, path) in input.measured {
        if let Some(path) = path {
            md.push_str(&format!(
                "- experiment `{name}`: measured `{}`\n",
                path.display()
            ));
        } else {
            md.push_str(&format!("- experiment `{name}`: scalar targets only\n"));
        }
    }
    md.push_str(&format!(
        "\n{} evaluations in {:.1} s; {}.\n\ncost (half sum of squared residuals): start {:.6e}, best of the global sample {:.6e}, final {:.6e}\n\n",
        input.evaluations, input.wall_seconds, search.termination, search.start_cost, search.global_best_cost, search.cost
    ));
    md.push_str(&format!(
        "{} residuals, {} degrees of freedom, residual variance s^2 = {:.6e} (1 if the residual scales are the noise's standard deviations), t(0.975) = {:.4}{}\n\n",
        s.residuals,
        s.degrees_of_freedom,
        s.residual_variance,
        s.t_quantile,
        if s.rank_deficient {
            "; **J^T J is singular: some parameters are not identifiable from these experiments (they get no finite interval)**"
        } else {
            ""
        }
    ));
    if s.bandwidths.is_empty() {
        md.push_str(
            "Standard errors: naive, `s^2 (J^T J)^-1` (no time series to correct for).\n\n",
        );
    } else {
        let (low, high) = s
            .bandwidths
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(a, b), w| (a.min(*w), b.max(*w)));
        md.push_str(&format!(
            "Standard errors: HAC sandwich `m/(m-n) (J^T J)^-1 Omega (J^T J)^-1`, Omega the Newey-West (Bartlett kernel) long-run covariance of the scores `J_t^T r_t` per time series ({} series, Andrews' bandwidth {:.1} to {:.1} samples): honest when the residuals are correlated in time. The naive `s^2 (J^T J)^-1` (independent residuals assumed) is beside it; their ratio is the variance inflation from the correlation.\n\n",
            s.bandwidths.len(),
            low,
            high
        ));
    }
    md.push_str(&format!("Each 95 % interval holds its truth with probability 95 %; of n = {} such intervals some miss by chance (at n = 11 and independent estimates only 57 % of fits have every truth inside). The simultaneous ones (Bonferroni, `p +- t(1 - 0.025/n, m - n) se`, t = {:.4}) hold all n truths together with probability at least 95 %.\n\n", input.parameters.len(), s.simultaneous_quantile));
    md.push_str("| parameter | start | fitted | standard error | 95 % interval | ± (relative) | simultaneous 95 % interval | naive standard error | naive 95 % interval | sensitivity | bounds | interval |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (j, p) in input.parameters.iter().enumerate() {
        let value = search.best[j];
        let (low, high) = s.intervals[j];
        let unit = p.to_unit(value);
        let bound_note = if !(1e-3..=1.0 - 1e-3).contains(&unit) {
            " **at a bound**"
        } else {
            ""
        };
        md.push_str(&format!(
            "| `{}` | {:.6e} | {:.6e} | {:.3e} | [{:.6e}, {:.6e}] | {} | [{:.6e}, {:.6e}] | {:.3e} | [{:.6e}, {:.6e}] | {:.3e} | [{:e}, {:e}]{}{bound_note} | {} |\n",
            p.name,
            search.start[j],
            value,
            s.standard_errors[j],
            low,
            high,
            relative(s.t_quantile * s.standard_errors[j], value),
            s.simultaneous_intervals[j].0,
            s.simultaneous_intervals[j].1,
            s.naive_standard_errors[j],
            s.naive_intervals[j].0,
            s.naive_intervals[j].1,
            s.sensitivities[j],
            p.lower,
            p.upper,
            if p.log { " log" } else { "" },
            s.interval_kinds[j],
        ));
    }
    md.push_str("\n## Correlations\n\n|   |");
    for j in 0..input.parameters.len() {
        md.push_str(&format!(" {} |", j + 1));
    }
    md.push_str("\n|---|");
    for _ in input.parameters {
        md.push_str("---|");
    }
    md.push('\n');
    for (i, p) in input.parameters.iter().enumerate() {
        md.push_str(&format!("| {} `{}` |", i + 1, p.name));
        for j in 0..input.parameters.len() {
            md.push_str(&format!(" {:+.3} |", s.correlations[(i, j)]));
        }
        md.push('\n');
    }
    md.push_str("\n## Experiments at the optimum\n\n");
    for outcome in input.outcomes {
        md.push_str(&format!("### {}\n\n", outcome.name));
        if !outcome.signals.is_empty() {
            md.push_str("| signal | points | RMS(model - measured) |\n|---|---|---|\n");
            for signal in &outcome.signals {
                md.push_str(&format!(
                    "| `{}` | {} | {:.6e} |\n",
                    signal.label,
                    signal.time.len(),
                    signal.rms_error()
                ));
            }
            md.push('\n');
        }
        if !outcome.targets.is_empty() {
            md.push_str(
                "| target | value | target | tolerance | within |\n|---|---|---|---|---|\n",
            );
            for t in &outcome.targets {
                md.push_str(&format!(
                    "| {} | {:.6} | {:.6} | {:.6} | {} |\n",
                    t.label,
                    t.value,
                    t.target,
                    t.tolerance,
                    if (t.value - t.target).abs() <= t.tolerance {
                        "yes"
                    } else {
                        "no"
                    }
                ));
            }
            md.push('\n');
        }
    }
    md.push_str(input.notes);
    md.push_str("Files: `fitted.ssv` (for `pamsim run --parameter-set` and FMPy's `read_ssv`), `parameters.csv`, `correlations.csv`, `evaluations.csv` (every evaluation; `--resume` continues from it), `fit-*.png`, `objective.png`.\n");
    md
}

fn plot_fit(path: &Path, outcome: &ExperimentOutcome) -> Result<()> {
    register_fonts();
    let signals: Vec<_> = outcome.signals.iter().take(8).collect();
    let (width, row, title) = (1800u32, 340u32, 56u32);
    let root =
        BitMapBackend::new(path, (width, title + row * signals.len() as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_error(path, e))?;
    let (top, body) = root.split_vertically(title);
    title_bar(
        &top,
        path,
        &format!(
            "{}: measured vs fitted, and residuals (model - measured)",
            outcome.name
        ),
    )?;
    let panels = body.split_evenly((signals.len(), 2));
    for (index, signal) in signals.iter().enumerate() {
        draw_series(
            &panels[2 * index],
            path,
            &signal.label,
            "value",
            &signal.time,
            &[
                ("measured", &signal.measured, COLOURS[0], 1),
                ("fitted", &signal.model, COLOURS[1], 2),
            ],
            None,
        )?;
        let difference: Vec<f64> = signal
            .model
            .iter()
            .zip(&signal.measured)
            .map(|(m, y)| m - y)
            .collect();
        draw_series(
            &panels[2 * index + 1],
            path,
            &format!("residual, RMS {:.3e}", signal.rms_error()),
            "model - measured",
            &signal.time,
            &[("residual", &difference, COLOURS[2], 1)],
            None,
        )?;
    }
    Ok(root.present().map_err(|e| plot_error(path, e))?)
}

fn plot_objective(path: &Path, history: &[LoggedEvaluation]) -> Result<()> {
    register_fonts();
    let points: Vec<(f64, f64)> = history
        .iter()
        .filter(|r| r.cost.is_finite() && r.cost > 0.0)
        .map(|r| (r.evaluation as f64, r.cost.log10()))
        .collect();
    let mut best = f64::INFINITY;
    let best_line: Vec<(f64, f64)> = points
        .iter()
        .map(|(x, y)| {
            best = best.min(*y);
            (*x, best)
        })
        .collect();
    let root = BitMapBackend::new(path, (1200, 700)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_error(path, e))?;
    let x_max = points.iter().map(|p| p.0).fold(1.0, f64::max);
    let (y_min, y_max) = points
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.1), b.max(p.1))
        });
    let (y_min, y_max) = if y_min.is_finite() {
        (y_min - 0.2, y_max + 0.2)
    } else {
        (0.0, 1.0)
    };
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "objective over evaluations (log10 of half the sum of squares)",
            (FONT, 24).into_font().style(FontStyle::Bold),
        )
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(78)
        .build_cartesian_2d(0.0..x_max + 1.0, y_min..y_max)
        .map_err(|e| plot_error(path, e))?;
    chart
        .configure_mesh()
        .x_desc("evaluation")
        .y_desc("log10 cost")
        .label_style((FONT, 16))
        .axis_desc_style((FONT, 18))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(|e| plot_error(path, e))?;
    chart
        .draw_series(
            points
                .iter()
                .map(|p| Circle::new(*p, 3, COLOURS[0].filled())),
        )
        .map_err(|e| plot_error(path, e))?
        .label("evaluation")
        .legend(|(x, y)| Circle::new((x + 12, y), 3, COLOURS[0].filled()));
    chart
        .draw_series(LineSeries::new(best_line, COLOURS[1].stroke_width(2)))
        .map_err(|e| plot_error(path, e))?
        .label("best so far")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], COLOURS[1].stroke_width(3)));
    draw_legend(&mut chart, path)?;
    Ok(root.present().map_err(|e| plot_error(path, e))?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_parameter_set_reads_back() {
        let parameters = vec![FitParameter {
            name: "plant.axis[2].viscous_friction".into(),
            lower: 0.0,
            upper: 1.0,
            start: None,
            log: false,
        }];
        let xml = parameter_set_xml(&parameters, &[0.125]);
        let read = ssp::read_ssv_text(&xml).unwrap();
        let read: Vec<_> = read
            .into_iter()
            .map(|p| (p.name, p.value_type, p.value))
            .collect();
        assert_eq!(
            read,
            vec![(
                "plant.axis[2].viscous_friction".to_string(),
                SspType::Real,
                "0.125".to_string()
            )]
        );
    }
}

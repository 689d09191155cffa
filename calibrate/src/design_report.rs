//! What `pamsim design` writes: `design.md` (the criterion, the expected standard errors beside
//! the configured experiment's, the directions still weak, the coefficients) and `design.png`
//! (the designed valve commands and the predicted motion of every limited signal, with its limits
//! and the margin band, from the run of the designed excitation).

use std::path::{Path, PathBuf};

use plotters::prelude::*;

use super::config::Config;
use super::design::{Criterion, DesignConfig, DesignOptions, Designed, Multisine, Scored};
use super::identifiability::{Z95, describe_direction};
use crate::{Error, Result};
use cosim::algorithms::RunResult;
use plot::{COLOURS, draw_series, plot_error, register_fonts, title_bar};

/// Draws the plot into `path`.
pub fn plot(
    path: &Path,
    run: &RunResult,
    multisine: &Multisine,
    design: &DesignConfig,
) -> Result<()> {
    register_fonts();
    let time = run.results.time();
    let commands: Vec<Vec<f64>> = (0..multisine.inputs)
        .map(|v| time.iter().map(|&t| multisine.value(v, t)).collect())
        .collect();
    let panels_count = 1 + design.limits.len();
    let (width, row, title) = (1600u32, 320u32, 56u32);
    let root =
        BitMapBackend::new(path, (width, title + row * panels_count as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_error(path, e))?;
    let (top, body) = root.split_vertically(title);
    title_bar(
        &top,
        path,
        "designed excitation: valve commands and predicted motion",
    )?;
    let panels = body.split_evenly((panels_count, 1));
    let lines: Vec<(&str, &[f64], RGBColor, u32)> = design
        .inputs
        .iter()
        .zip(&commands)
        .enumerate()
        .map(|(v, (name, values))| {
            (
                name.as_str(),
                values.as_slice(),
                COLOURS[v % COLOURS.len()],
                1,
            )
        })
        .collect();
    draw_series(
        &panels[0],
        path,
        "valve commands",
        "command",
        &time,
        &lines,
        Some(design.range[0]..design.range[1]),
    )?;
    for (k, limit) in design.limits.iter().enumerate() {
        let values = run
            .results
            .column(&limit.signal)
            .ok_or_else(|| Error::System(format!("no column `{}` to plot", limit.signal)))?;
        let constant = |v: f64| vec![v; time.len()];
        let (lower, upper) = (constant(limit.lower), constant(limit.upper));
        let (inner_low, inner_high) = (
            constant(limit.lower + limit.margin),
            constant(limit.upper - limit.margin),
        );
        draw_series(
            &panels[k + 1],
            path,
            &limit.signal,
            "value",
            &time,
            &[
                ("predicted", &values, COLOURS[0], 2),
                ("limit", &lower, COLOURS[1], 1),
                ("limit ", &upper, COLOURS[1], 1),
                ("limit less margin", &inner_low, COLOURS[4], 1),
                ("limit less margin ", &inner_high, COLOURS[4], 1),
            ],
            None,
        )?;
    }
    root.present().map_err(|e| plot_error(path, e))?;
    Ok(())
}

fn percent(relative: f64) -> String {
    if relative.is_finite() {
        format!("{:.3} %", 100.0 * relative)
    } else {
        "inf".into()
    }
}

/// `design.md`: the criterion and the expected standard errors, designed beside configured.
pub fn markdown(designed: &Designed, design: &DesignConfig, config: &Config) -> String {
    let names = config.parameter_names();
    let checked = designed.checked.assessment.as_ref();
    let mut md = format!(
        "# Designed excitation\n\n{} inputs x {} harmonics of 1/{} s, {} s, range [{}, {}]; criterion {}; {} candidate designs ({} runs each) in {:.1} s.\n\n",
        design.inputs.len(),
        design.harmonics,
        design.period(),
        design.duration,
        design.range[0],
        design.range[1],
        match design.criterion {
            Criterion::D => "D (log det F)",
            Criterion::E => "E (smallest eigenvalue of F)",
        },
        designed.evaluations,
        names.len() + 1,
        designed.seconds
    );
    let line = |label: &str, s: &Scored| match &s.assessment {
        Some(a) => format!(
            "- {label}: log det F = {:.4}, smallest eigenvalue {:.4e}, limits {}\n",
            a.log_det,
            a.min_eigenvalue(),
            if s.violation > 0.0 {
                format!("**violated** ({:.3} of a band)", s.violation)
            } else {
                "kept".into()
            }
        ),
        None => format!(
            "- {label}: did not run: {}\n",
            s.error.clone().unwrap_or_default()
        ),
    };
    md.push_str(&line("start design", &designed.start));
    md.push_str(&line("designed", &designed.best));
    md.push_str(&line(
        "designed, simulated again from design-input.csv",
        &designed.checked,
    ));
    if let Some(c) = &designed.configured {
        md.push_str(&format!(
            "- the configured experiment: log det F = {:.4}, smallest eigenvalue {:.4e}\n",
            c.log_det,
            c.min_eigenvalue()
        ));
    }
    md.push_str(&format!(
        "\nExpected standard errors at the start values (relative; {Z95:.2} se within 5 %: identifiable to +-5 %):\n\n| parameter | value | designed se | relative | within 5 % | configured experiment relative |\n|---|---|---|---|---|---|\n"
    ));
    if let Some(a) = checked {
        for (j, name) in names.iter().enumerate() {
            md.push_str(&format!(
                "| `{name}` | {:.6e} | {:.3e} | {} | {} | {} |\n",
                a.values[j],
                a.standard_errors[j],
                percent(a.relative_errors[j]),
                if a.identifiable(j) { "yes" } else { "**no**" },
                designed
                    .configured
                    .as_ref()
                    .map_or("-".into(), |c| percent(c.relative_errors[j]))
            ));
        }
        let weak = a.weak_directions();
        if !weak.is_empty() {
            md.push_str("\nDirections the designed excitation still cannot identify to 5 %:\n\n| eigenvalue | expected se | combination |\n|---|---|---|\n");
            for d in weak {
                md.push_str(&format!(
                    "| {:.4e} | {} | {} |\n",
                    d.eigenvalue,
                    percent(d.standard_error),
                    describe_direction(&names, &d.vector)
                ));
            }
        }
    }
    md.push_str("\nCoefficients (offset, then a_k sin + b_k cos for k = 1..H):\n\n");
    let width = designed.multisine.width();
    for (v, input) in design.inputs.iter().enumerate() {
        let c = &designed.multisine.coefficients[v * width..(v + 1) * width];
        md.push_str(&format!(
            "- `{input}`: {}\n",
            c.iter()
                .map(|x| format!("{x:.4}"))
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    md.push_str("\nFiles: `design-input.csv` (`pamsim run SYSTEM --input design-input.csv`), `design.md`, `design.png`.\n");
    md
}

/// `pamsim design`: designs and writes `design-input.csv`, `design.md` and `design.png`;
/// returns the Markdown summary and the files written.
pub fn run(args: &DesignOptions) -> Result<(String, Vec<PathBuf>)> {
    let (designed, design, config, out) = super::design::design(args)?;
    let md = markdown(&designed, &design, &config);
    let path = out.join("design.md");
    std::fs::write(&path, &md).map_err(|e| Error::io(&path, e))?;
    let mut written = vec![out.join("design-input.csv"), path];
    if let Some(run) = &designed.checked.run {
        let png = out.join("design.png");
        plot(&png, run, &designed.multisine, &design)?;
        written.push(png);
    }
    Ok((md, written))
}

//! `design.png`: the designed valve commands and the predicted motion of every limited signal,
//! with its limits and the margin band, from the run of the designed excitation.

use std::path::Path;

use plotters::prelude::*;

use super::design::{DesignConfig, Multisine};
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

//! PNG plots of results, drawn with `plotters` (bitmap backend). Text is rendered through
//! `ab_glyph` with DejaVu Sans embedded from the `dejavu` crate, so no system font is needed.
//!
//! - A run of the arm (a component with outputs `reference[i].angle`): per axis, reference vs
//!   actual angle (deg) over time and the tracking error (deg); with an ILC summary, a last row with
//!   the RMSE per trial (log scale). An ILC run also gets `<stem>-rmse.png`, the RMSE per trial alone.
//! - Any other system: one panel per recorded column (at most 16) against time.

use std::ops::Range;
use std::path::{Path, PathBuf};
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;

use cosim::results::Results;
use cosim::simulation::IlcSummary;
pub mod error;
pub use error::{Error, Result};

pub const FONT: &str = "sans-serif";
pub const COLOURS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];
/// Most points drawn per line (longer series are reduced to min/max pairs per bucket).
const MAX_POINTS: usize = 4000;

pub fn register_fonts() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The embedded fonts are valid TrueType files; a failure would only lose the text.
        let _ = plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
        let _ = plotters::style::register_font(FONT, FontStyle::Bold, dejavu::sans::bold());
    });
}

/// The legend of every chart: upper right, white and framed.
pub fn draw_legend<'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, BitMapBackend<'a>, CT>,
    path: &Path,
) -> Result<()> {
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font((FONT, 16))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(|e| plot_error(path, e))
}

pub fn plot_error<E: std::error::Error + Send + Sync>(
    path: &Path,
    error: DrawingAreaErrorKind<E>,
) -> Error {
    Error::Draw(format!("{}: cannot draw the plot: {error}", path.display()))
}

/// One arm axis: the columns it is drawn from.
struct Axis {
    number: usize,
    reference: Vec<f64>,
    actual: Vec<f64>,
    actual_name: String,
    error: Vec<f64>,
}

/// Finds the arm's axes: a component `C` with `C.reference[i].angle`; the actual angle is another
/// component's `joint[i].angle` output (else `C.joint[i].angle`); the error is `C.error[i]` (else
/// reference - actual). Angles in rad, returned in degrees.
fn arm_axes(results: &Results) -> Vec<Axis> {
    let Some(controller) = results
        .names
        .iter()
        .find_map(|n| n.strip_suffix(".reference[1].angle"))
        .map(str::to_string)
    else {
        return Vec::new();
    };
    let degrees = |v: Vec<f64>| v.into_iter().map(f64::to_degrees).collect::<Vec<_>>();
    let mut axes = Vec::new();
    for number in 1.. {
        let Some(reference) = results.column(&format!("{controller}.reference[{number}].angle"))
        else {
            break;
        };
        let joint = format!(".joint[{number}].angle");
        let actual_name = results
            .names
            .iter()
            .find(|n| n.ends_with(&joint) && !n.starts_with(&format!("{controller}.")))
            .cloned()
            .or_else(|| {
                results
                    .column_index(&format!("{controller}{joint}"))
                    .map(|i| results.names[i].clone())
            });
        let Some(actual_name) = actual_name else {
            break;
        };
        let actual = results.column(&actual_name).unwrap_or_default();
        let error = results
            .column(&format!("{controller}.error[{number}]"))
            .unwrap_or_else(|| reference.iter().zip(&actual).map(|(r, a)| r - a).collect());
        axes.push(Axis {
            number,
            reference: degrees(reference),
            actual: degrees(actual),
            actual_name,
            error: degrees(error),
        });
    }
    axes
}

/// `(x, y)` pairs of at most about `MAX_POINTS`: per bucket the first, min and max and last point.
fn reduce(time: &[f64], values: &[f64]) -> Vec<(f64, f64)> {
    let n = time.len().min(values.len());
    if n <= MAX_POINTS {
        return (0..n).map(|i| (time[i], values[i])).collect();
    }
    let bucket = n.div_ceil(MAX_POINTS / 2);
    let mut points = Vec::with_capacity(MAX_POINTS + 2);
    for start in (0..n).step_by(bucket) {
        let end = (start + bucket).min(n);
        let (mut low, mut high) = (start, start);
        for i in start..end {
            if values[i] < values[low] {
                low = i;
            }
            if values[i] > values[high] {
                high = i;
            }
        }
        let (first, second) = if low <= high {
            (low, high)
        } else {
            (high, low)
        };
        points.push((time[first], values[first]));
        if second != first {
            points.push((time[second], values[second]));
        }
    }
    points.push((time[n - 1], values[n - 1]));
    points
}

fn range_of<'a>(series: impl IntoIterator<Item = &'a [f64]>) -> Range<f64> {
    let (mut low, mut high) = (f64::INFINITY, f64::NEG_INFINITY);
    for values in series {
        for &v in values.iter().filter(|v| v.is_finite()) {
            low = low.min(v);
            high = high.max(v);
        }
    }
    if !low.is_finite() {
        return -1.0..1.0;
    }
    let pad = if high > low {
        0.05 * (high - low)
    } else {
        low.abs().max(1.0) * 0.05
    };
    (low - pad)..(high + pad)
}

/// The range between the `q` and `1 - q` quantiles (so a start-up spike does not squash a panel).
fn robust_range(values: &[f64], q: f64) -> Range<f64> {
    let mut sorted: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
    if sorted.len() < 100 {
        return range_of([values]);
    }
    sorted.sort_by(f64::total_cmp);
    let at = |p: f64| sorted[((sorted.len() - 1) as f64 * p).round() as usize];
    range_of([[at(q), at(1.0 - q)].as_slice()])
}

fn time_range(time: &[f64]) -> Range<f64> {
    match (time.first(), time.last()) {
        (Some(&a), Some(&b)) if b > a => a..b,
        (Some(&a), _) => a..a + 1.0,
        _ => 0.0..1.0,
    }
}

pub(crate) type Area<'a> = DrawingArea<BitMapBackend<'a>, Shift>;

/// A time-series panel with lines `(label, values, colour, width)`, y range over all values or `y`.
pub fn draw_series(
    area: &Area,
    path: &Path,
    title: &str,
    y_label: &str,
    time: &[f64],
    lines: &[(&str, &[f64], RGBColor, u32)],
    y: Option<Range<f64>>,
) -> Result<()> {
    let y = y.unwrap_or_else(|| range_of(lines.iter().map(|(_, v, _, _)| *v)));
    let mut chart = ChartBuilder::on(area)
        .caption(title, (FONT, 22).into_font().style(FontStyle::Bold))
        .margin(12)
        .x_label_area_size(48)
        .y_label_area_size(78)
        .build_cartesian_2d(time_range(time), y)
        .map_err(|e| plot_error(path, e))?;
    chart
        .configure_mesh()
        .x_desc("time (s)")
        .y_desc(y_label)
        .label_style((FONT, 16))
        .axis_desc_style((FONT, 18))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(|e| plot_error(path, e))?;
    for (label, values, colour, width) in lines {
        let (colour, width) = (*colour, *width);
        chart
            .draw_series(LineSeries::new(
                reduce(time, values),
                colour.stroke_width(width),
            ))
            .map_err(|e| plot_error(path, e))?
            .label(*label)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], colour.stroke_width(3))
            });
    }
    draw_legend(&mut chart, path)
}

/// RMSE per trial, one line per axis; log scale when every value is positive.
fn draw_rmse(area: &Area, path: &Path, ilc: &IlcSummary) -> Result<()> {
    let trials: Vec<f64> = ilc.trials.iter().map(|(t, _)| f64::from(*t)).collect();
    let x = match (trials.first(), trials.last()) {
        (Some(&a), Some(&b)) if b > a => (a - 0.5)..(b + 0.5),
        (Some(&a), _) => (a - 1.0)..(a + 1.0),
        _ => 0.0..1.0,
    };
    let values: Vec<f64> = ilc
        .trials
        .iter()
        .flat_map(|(_, v)| v.iter().copied())
        .filter(|v| v.is_finite())
        .collect();
    let title = format!("RMSE per trial ({})", ilc.component);
    let y_label = format!("RMSE ({})", ilc.unit);
    let positive = !values.is_empty() && values.iter().all(|v| *v > 0.0);
    let axis_label = |i: usize| ilc.axes[i].replace("rmse[", "axis ").replace(']', "");
    macro_rules! body {
        ($chart:expr) => {{
            let mut chart = $chart;
            chart
                .configure_mesh()
                .x_desc("trial")
                .y_desc(y_label.as_str())
                .x_labels(trials.len().clamp(2, 25))
                .x_label_formatter(&|v| format!("{v:.0}"))
                .y_labels(6)
                .y_label_formatter(&|v| {
                    if *v >= 0.01 {
                        format!("{v:.2}")
                    } else {
                        format!("{v:.0e}")
                    }
                })
                .label_style((FONT, 16))
                .axis_desc_style((FONT, 18))
                .light_line_style(RGBColor(235, 235, 235))
                .draw()
                .map_err(|e| plot_error(path, e))?;
            for axis in 0..ilc.axes.len() {
                let colour = COLOURS[axis % COLOURS.len()];
                let points: Vec<(f64, f64)> = ilc
                    .trials
                    .iter()
                    .map(|(t, v)| (f64::from(*t), v[axis]))
                    .filter(|(_, v)| !positive || *v > 0.0)
                    .collect();
                chart
                    .draw_series(LineSeries::new(points.clone(), colour.stroke_width(2)))
                    .map_err(|e| plot_error(path, e))?
                    .label(axis_label(axis))
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 24, y)], colour.stroke_width(3))
                    });
                chart
                    .draw_series(
                        points
                            .into_iter()
                            .map(|p| Circle::new(p, 4, colour.filled())),
                    )
                    .map_err(|e| plot_error(path, e))?;
            }
            draw_legend(&mut chart, path)?;
        }};
    }
    let mut builder = ChartBuilder::on(area);
    builder
        .caption(
            title.as_str(),
            (FONT, 22).into_font().style(FontStyle::Bold),
        )
        .margin(12)
        .x_label_area_size(48)
        .y_label_area_size(78);
    if positive {
        let low = values.iter().copied().fold(f64::INFINITY, f64::min);
        let high = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let (low, high) = if high > low {
            (low / 1.5, high * 1.5)
        } else {
            (low / 2.0, high * 2.0)
        };
        body!(
            builder
                .build_cartesian_2d(x, (low..high).log_scale())
                .map_err(|e| plot_error(path, e))?
        );
    } else {
        let y = range_of([values.as_slice()]);
        body!(
            builder
                .build_cartesian_2d(x, y)
                .map_err(|e| plot_error(path, e))?
        );
    }
    Ok(())
}

pub fn title_bar(area: &Area, path: &Path, text: &str) -> Result<()> {
    area.draw(&Text::new(
        text.to_string(),
        (20, 14),
        (FONT, 26).into_font().style(FontStyle::Bold),
    ))
    .map_err(|e| plot_error(path, e))
}

/// The columns [`plot_results`] draws from, in the order of `names`: a recorder for a plot keeps
/// only these (the arm's reference, joint and error columns; else the first 16).
pub fn columns_needed(names: &[String]) -> Vec<String> {
    let Some(controller) = names
        .iter()
        .find_map(|n| n.strip_suffix(".reference[1].angle"))
    else {
        return names.iter().take(16).cloned().collect();
    };
    let reference = format!("{controller}.reference[");
    let error = format!("{controller}.error[");
    names
        .iter()
        .filter(|n| {
            (n.starts_with(&reference) && n.ends_with("].angle"))
                || (n.contains(".joint[") && n.ends_with("].angle"))
                || n.starts_with(&error)
        })
        .cloned()
        .collect()
}

/// The path of the separate RMSE plot next to `path`: `<stem>-rmse.png`.
pub fn rmse_plot_path(path: &Path) -> PathBuf {
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "results".into());
    path.with_file_name(format!("{stem}-rmse.png"))
}

/// Draws the results into `path` (PNG) and, for an ILC run, the RMSE per trial into
/// [`rmse_plot_path`]; returns the files written.
pub fn plot_results(
    results: &Results,
    ilc: Option<&IlcSummary>,
    path: &Path,
) -> Result<Vec<PathBuf>> {
    register_fonts();
    let ilc = ilc.filter(|s| !s.trials.is_empty());
    let time = results.time();
    let axes = arm_axes(results);
    let mut written = Vec::new();
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    if !axes.is_empty() {
        let (width, row, title) = (1800u32, 380u32, 56u32);
        let height = title + row * axes.len() as u32 + if ilc.is_some() { 460 } else { 0 };
        let root = BitMapBackend::new(path, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| plot_error(path, e))?;
        let (top, body) = root.split_vertically(title);
        let end = time.last().copied().unwrap_or(0.0);
        title_bar(
            &top,
            path,
            &format!("{name}: tracking of {} joints over {end:.1} s", axes.len()),
        )?;
        let (rows, bottom) = body.split_vertically(row * axes.len() as u32);
        let panels = rows.split_evenly((axes.len(), 2));
        for (index, axis) in axes.iter().enumerate() {
            let actual = format!("actual ({})", axis.actual_name);
            draw_series(
                &panels[2 * index],
                path,
                &format!("Axis {}: reference vs actual angle", axis.number),
                "angle (deg)",
                &time,
                &[
                    (actual.as_str(), &axis.actual, COLOURS[1], 4),
                    ("reference", &axis.reference, COLOURS[0], 1),
                ],
                None,
            )?;
            // The error's range leaves out the first 0.1 % extremes: in the FMPy-compatible Jacobi
            // master the connections start at 0, which gives a spike in the first step.
            draw_series(
                &panels[2 * index + 1],
                path,
                &format!(
                    "Axis {}: tracking error (range without the 0.1 % extremes)",
                    axis.number
                ),
                "error (deg)",
                &time,
                &[("reference - actual", &axis.error, COLOURS[2], 1)],
                Some(robust_range(&axis.error, 0.001)),
            )?;
        }
        if let Some(ilc) = ilc {
            draw_rmse(&bottom, path, ilc)?;
        }
        root.present().map_err(|e| plot_error(path, e))?;
    } else {
        let columns: Vec<&String> = results.names.iter().take(16).collect();
        let rows = columns.len().div_ceil(2).max(1);
        let (width, row, title) = (1600u32, 340u32, 56u32);
        let root = BitMapBackend::new(path, (width, title + row * rows as u32)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| plot_error(path, e))?;
        let (top, body) = root.split_vertically(title);
        let more = if results.names.len() > columns.len() {
            format!(" (first 16 of {} columns)", results.names.len())
        } else {
            String::new()
        };
        title_bar(&top, path, &format!("{name}{more}"))?;
        let panels = body.split_evenly((rows, 2));
        for (index, column) in columns.iter().enumerate() {
            let values = results.column(column).unwrap_or_default();
            draw_series(
                &panels[index],
                path,
                column,
                "value",
                &time,
                &[(column.as_str(), &values, COLOURS[index % COLOURS.len()], 2)],
                None,
            )?;
        }
        root.present().map_err(|e| plot_error(path, e))?;
    }
    written.push(path.to_path_buf());
    if let Some(ilc) = ilc {
        let rmse_path = rmse_plot_path(path);
        let root = BitMapBackend::new(&rmse_path, (1200, 760)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| plot_error(&rmse_path, e))?;
        draw_rmse(&root, &rmse_path, ilc)?;
        root.present().map_err(|e| plot_error(&rmse_path, e))?;
        drop(root);
        written.push(rmse_path);
    }
    Ok(written)
}

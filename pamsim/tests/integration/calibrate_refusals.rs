//! Issue 20 findings 4, 8 and 17 on `pamsim calibrate` (the loop of the C test FMUs, see
//! `calibrate.rs`): what a calibration refuses before it runs, each refusal naming the file, line,
//! column or key and the limit; and the replay of logged inputs (finding 7's cause).

use std::path::{Path, PathBuf};

use calibrate::calibrate;
use cosim::results::Results;
use ssp::SspWriter;

use crate::calibrate::{args, setup};
use crate::support::test_fmu;

fn error_of(config: &Path, out: &Path) -> String {
    calibrate(&args(config, out)).unwrap_err().to_string()
}

/// The config of `setup` with `from` replaced by `to`, written beside it.
fn variant(config: &Path, name: &str, from: &str, to: &str) -> PathBuf {
    let text = std::fs::read_to_string(config).unwrap();
    assert!(text.contains(from), "{from}");
    let path = config.with_file_name(format!("{name}.toml"));
    std::fs::write(&path, text.replace(from, to)).unwrap();
    path
}

/// The measured log with `edit` applied to its data lines (header kept).
fn edit_measured(folder: &Path, edit: impl Fn(usize, &str) -> String) {
    let path = folder.join("measured.csv");
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines = text.lines();
    let mut out = format!("{}\n", lines.next().unwrap());
    for (i, line) in lines.enumerate() {
        out.push_str(&edit(i, line));
        out.push('\n');
    }
    std::fs::write(&path, out).unwrap();
}

#[test]
fn bug4_a_measured_file_named_as_an_output_is_not_overwritten() {
    let (config, folder) = setup("overwrite", "");
    let out = folder.join("out");
    std::fs::create_dir_all(&out).unwrap();
    for output in ["fitted.ssv", "evaluations.csv"] {
        let inside = out.join(output);
        std::fs::copy(folder.join("measured.csv"), &inside).unwrap();
        let before = std::fs::read(&inside).unwrap();
        let config = variant(
            &config,
            "overwrite",
            "measured = \"measured.csv\"",
            &format!("measured = \"out/{output}\""),
        );
        let error = error_of(&config, &out);
        assert!(
            error.contains(&format!("out/{output}")) && error.contains("measured file"),
            "{error}"
        );
        assert!(error.contains("refusing to overwrite"), "{error}");
        assert_eq!(std::fs::read(&inside).unwrap(), before, "{output} changed");
        std::fs::remove_file(&inside).unwrap();
    }
    // Nothing written at all, not even the log.
    assert!(!out.join("evaluations.csv").exists());
}

#[test]
fn bug4_unsorted_or_repeated_measured_times_are_refused_with_the_line() {
    let (config, folder) = setup("times", "");
    // Line 5 (data row 3) gets row 2's time: a repeat.
    let text = std::fs::read_to_string(folder.join("measured.csv")).unwrap();
    let second_time = text
        .lines()
        .nth(3)
        .unwrap()
        .split(',')
        .next()
        .unwrap()
        .to_string();
    edit_measured(&folder, |i, line| {
        if i == 3 {
            let rest = line.split_once(',').unwrap().1;
            format!("{second_time},{rest}")
        } else {
            line.to_string()
        }
    });
    let error = error_of(&config, &folder.join("out"));
    assert!(
        error.contains("measured.csv: line 5")
            && error.contains("repeats")
            && error.contains("line 4"),
        "{error}"
    );
    edit_measured(&folder, |i, line| {
        if i == 3 {
            let rest = line.split_once(',').unwrap().1;
            format!("0.005,{rest}")
        } else {
            line.to_string()
        }
    });
    let error = error_of(&config, &folder.join("out"));
    assert!(
        error.contains("line 5: time 0.005 is before") && error.contains("0.02"),
        "{error}"
    );
}

#[test]
fn bug4_a_fitted_input_or_output_is_refused_with_its_causality() {
    let (config, folder) = setup("causality", "");
    for (variable, causality) in [("integrator.u", "Input"), ("integrator.y", "Output")] {
        let config = variant(
            &config,
            "causality",
            "name = \"gain.k\"",
            &format!("name = \"{variable}\""),
        );
        let error = error_of(&config, &folder.join("out"));
        assert!(
            error.contains(variable) && error.contains(&format!("causality {causality}")),
            "{error}"
        );
    }
}

#[test]
fn bug4_input_and_replayed_columns_must_name_unconnected_inputs() {
    let (config, folder) = setup("inputs", "");
    // The loop's inputs are all connected: an input table column naming one is refused by the
    // check of `pamsim run --input`, as is a column that names no variable.
    for (column, why) in [("gain.u", "connected"), ("gain.w", "no variable `w`")] {
        let table = folder.join(format!("input-{}.csv", column.replace('.', "-")));
        std::fs::write(&table, format!("time,{column}\n0,1\n2,1\n")).unwrap();
        let config = variant(
            &config,
            "inputs",
            "measured = \"measured.csv\"",
            &format!(
                "measured = \"measured.csv\"\ninput = \"{}\"",
                table.display()
            ),
        );
        let error = error_of(&config, &folder.join("out"));
        assert!(error.contains(column) && error.contains(why), "{error}");
        let config = variant(
            &config,
            "inputs-replay",
            &format!("input = \"{}\"", table.display()),
            &format!("replay = {{ \"{column}\" = \"integrator.y\" }}"),
        );
        let error = error_of(&config, &folder.join("out"));
        assert!(
            error.contains(column) && error.contains(why) && error.contains("replay"),
            "{error}"
        );
    }
}

#[test]
fn bug17_non_finite_or_huge_measured_values_are_refused_with_file_line_and_column() {
    for (label, value) in [("nan", "NaN"), ("inf", "inf"), ("huge", "1e300")] {
        let (config, folder) = setup(&format!("values-{label}"), "");
        let header = std::fs::read_to_string(folder.join("measured.csv")).unwrap();
        let header: Vec<String> = header
            .lines()
            .next()
            .unwrap()
            .split(',')
            .map(|h| h.trim_matches('"').to_string())
            .collect();
        let column = header.iter().position(|h| h == "integrator.y").unwrap();
        edit_measured(&folder, |i, line| {
            if i == 7 {
                let mut fields: Vec<String> = line.split(',').map(String::from).collect();
                fields[column] = value.into();
                fields.join(",")
            } else {
                line.to_string()
            }
        });
        let error = error_of(&config, &folder.join("out"));
        assert!(
            error.contains("measured.csv: line 9")
                && error.contains(&format!("column {} `integrator.y`", column + 1))
                && error.contains("1e15"),
            "{label}: {error}"
        );
        assert!(!error.contains("no point of the start sample"), "{error}");
    }
}

#[test]
fn bug17_a_weight_or_scale_beyond_its_limit_is_refused() {
    let (config, folder) = setup("weight", "");
    let weighted = variant(
        &config,
        "weight",
        "scale = 0.01\n",
        "scale = 0.01\nweight = 1e308\n",
    );
    let error = error_of(&weighted, &folder.join("out"));
    assert!(
        error.contains(".weight") && error.contains("1e6") && error.contains("1e308"),
        "{error}"
    );
    let scaled = variant(&config, "scale", "scale = 0.01\n", "scale = 1e-300\n");
    let error = error_of(&scaled, &folder.join("out"));
    assert!(
        error.contains(".scale") && error.contains("1e-15"),
        "{error}"
    );
}

#[test]
fn bug17_a_resumed_log_with_a_nan_or_negative_cost_or_value_is_refused_with_the_column() {
    let (config, folder) = setup("resume-nan", "");
    let out = folder.join("out");
    let mut first = args(&config, &out);
    first.max_evaluations = Some(3);
    calibrate(&first).unwrap();
    let log = out.join("evaluations.csv");
    let text = std::fs::read_to_string(&log).unwrap();
    for (field, value, expected) in [
        (2, "NaN", "column 3 (cost)"),
        (2, "-1", "column 3 (cost)"),
        (3, "NaN", "column 4 (`gain.k`)"),
    ] {
        let mut lines: Vec<String> = text.lines().map(String::from).collect();
        let mut fields: Vec<String> = lines[3].split(',').map(String::from).collect();
        fields[field] = value.into();
        lines[3] = fields.join(",");
        std::fs::write(&log, lines.join("\n") + "\n").unwrap();
        let mut resumed = args(&config, &out);
        resumed.resume = true;
        let error = calibrate(&resumed).unwrap_err().to_string();
        assert!(
            error.contains("evaluations.csv line 4")
                && error.contains(expected)
                && error.contains(value),
            "{error}"
        );
    }
}

#[test]
fn bug8_runs_and_counts_beyond_the_limits_are_refused_before_running() {
    let (config, folder) = setup("bounds", "");
    let out = folder.join("out");
    for (name, from, to, expected) in [
        (
            "stop",
            "stop_time = 2.0",
            "stop_time = 1e300",
            "cannot advance time at t = 1e300",
        ),
        (
            "long",
            "stop_time = 2.0",
            "stop_time = 1e9",
            "limit of 1000000000 steps",
        ),
        ("step", "step = 0.01", "step = 1e-7", "limit of 10000000"),
        (
            "lhs",
            "lhs_samples = 4",
            "lhs_samples = 100000000",
            "optimizer.lhs_samples",
        ),
        ("jobs", "jobs = 2", "jobs = 100000", "optimizer.jobs"),
        (
            "points",
            "jobs = 2",
            "jobs = 2\n[intervals]\npoints = 1000000",
            "intervals.points",
        ),
    ] {
        let config = variant(&config, &format!("bounds-{name}"), from, to);
        let error = error_of(&config, &out);
        assert!(error.contains(expected), "{name}: {error}");
    }
    assert!(!out.join("evaluations.csv").exists());
    let mut many = args(&config, &out);
    many.max_evaluations = Some(100_000_000);
    let error = calibrate(&many).unwrap_err().to_string();
    assert!(
        error.contains("--max-evaluations") && error.contains("10000000"),
        "{error}"
    );
}

/// Finding 7's cause: a closed-loop log fitted by running the model's own loop compares against
/// commands the model never got. `replay` drives the system's inputs by the logged commands: the
/// integrator alone, driven by the loop's logged `gain.y`, recovers the truth's x0 and k-free
/// trajectory (the replayed commands carry k).
#[test]
fn replayed_commands_drive_an_open_input() {
    let (_, folder) = setup("replay", "");
    let system = folder.join("integrator.ssp");
    let mut writer = SspWriter::new("integrator_alone");
    writer
        .add_fmu("integrator", &test_fmu("integrator"))
        .unwrap();
    writer.write(&system).unwrap();
    let config = folder.join("replay.toml");
    std::fs::write(
        &config,
        format!(
            r#"system = "{}"
[optimizer]
lhs_samples = 2
jobs = 2
[[parameters]]
name = "integrator.x0"
lower = 0.5
upper = 2.0
[[experiments]]
name = "decay"
measured = "measured.csv"
replay = {{ "integrator.u" = "gain.y" }}
stop_time = 2.0
step = 0.01
algorithm = "gauss-seidel"
[[experiments.signals]]
model = "integrator.y"
scale = 0.01
"#,
            system.display()
        ),
    )
    .unwrap();
    let measured = Results::read_csv(&folder.join("measured.csv")).unwrap();
    assert!(measured.column_index("gain.y").is_some());
    let calibration = calibrate(&args(&config, &folder.join("out"))).unwrap();
    let x0 = calibration.search.best[0];
    assert!((x0 - 1.3).abs() < 0.05, "x0 = {x0}");
}

//! Regression tests of issue 20 (the second adversarial review) against `pamsim` as a process:
//! nothing a user types or a file holds is silently ignored. Each test names the finding it pins.

use std::path::PathBuf;
use std::time::Duration;

use crate::hardening::{pamsim, pamsim_within};
use crate::support::{test_fmu, unique_path};

fn unique(name: &str) -> PathBuf {
    unique_path("review2", name)
}

fn csv_times(path: &std::path::Path) -> Vec<String> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .skip(1)
        .map(|line| line.split(',').next().unwrap().to_string())
        .collect()
}

/// Finding 6: `--stop-time 1 --step 0.1` took 11 steps, the last at t = 1.0999999999999999 (time
/// accumulated by addition). Both algorithms: 10 steps on `start + n h`, the last row at 1.
#[test]
fn bug6_the_master_never_steps_past_the_stop_time() {
    let fmu = test_fmu("integrator");
    for algorithm in ["jacobi", "gauss-seidel"] {
        let out = unique(&format!("{algorithm}.csv"));
        let times_to = |stop: &str| {
            let run = pamsim(&[
                "run",
                fmu.to_str().unwrap(),
                "--stop-time",
                stop,
                "--step",
                "0.1",
                "--algorithm",
                algorithm,
                "--out",
                out.to_str().unwrap(),
                "--no-progress",
            ]);
            assert_eq!(run.code, Some(0), "{}", run.stderr);
            csv_times(&out)
        };
        let times = times_to("1");
        assert_eq!(times.len(), 11, "{algorithm}: {times:?}");
        assert_eq!(
            times[3].parse::<f64>().unwrap(),
            3.0 * 0.1,
            "{algorithm}: start + n h"
        );
        assert_eq!(
            times.last().unwrap().parse::<f64>().unwrap(),
            1.0,
            "{algorithm}"
        );
        // A grid that does not divide the interval: a shorter last step, ending at the stop time.
        let times = times_to("1.05");
        assert_eq!(times.len(), 12, "{algorithm}: {times:?}");
        assert_eq!(
            times.last().unwrap().parse::<f64>().unwrap(),
            1.05,
            "{algorithm}"
        );
    }
}

/// Finding 11: a step too small to advance time (`--start-time 1e17 --step 1`, `1e-300`) looped
/// forever writing identical rows; `1e300` had no bound. Refused before the run, exit 2.
#[test]
fn bug11_a_step_that_cannot_advance_time_is_refused_before_the_run() {
    let fmu = test_fmu("integrator");
    let out = unique("never.csv");
    for args in [
        ["--start-time", "1e17", "--stop-time", "2e17", "--step", "1"],
        ["--start-time", "0", "--stop-time", "1", "--step", "1e-300"],
        [
            "--start-time",
            "0",
            "--stop-time",
            "1e300",
            "--step",
            "0.01",
        ],
        ["--start-time", "0", "--stop-time", "1e12", "--step", "0.01"],
    ] {
        let mut all = vec![
            "run",
            fmu.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--no-progress",
        ];
        all.extend(args);
        let run = pamsim_within(&all, None, Duration::from_secs(20));
        assert_eq!(run.code, Some(2), "{args:?}: {}", run.stderr);
        assert!(
            run.stderr.contains("cannot advance time")
                || run.stderr.contains("limit of 1000000000 steps"),
            "{args:?}: {}",
            run.stderr
        );
        assert!(
            !run.stderr.contains("0000000000000000"),
            "a 300-digit number: {}",
            run.stderr
        );
        assert!(!out.exists(), "{args:?}: refused before the run, no CSV");
    }
}

/// Finding 1: `run --input` ignored a column that names no input (a typo, another component, a
/// parameter) and took the first of duplicate columns. Each is refused, naming the file, the column
/// and why, exit 2.
#[test]
fn bug1_an_input_column_that_feeds_no_input_is_refused() {
    let fmu = test_fmu("integrator");
    let out = unique("inputs.csv");
    let run_with = |table: &std::path::Path| {
        pamsim(&[
            "run",
            fmu.to_str().unwrap(),
            "--input",
            table.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--no-progress",
        ])
    };
    for (header, reason) in [
        (
            "time,integrator.uu",
            "column 2 `integrator.uu`: `integrator` has no variable `uu`",
        ),
        (
            "time,plant.u",
            "column 2 `plant.u`: no component `plant` (components: integrator)",
        ),
        (
            "time,integrator.x0",
            "column 2 `integrator.x0`: `x0` is not an input",
        ),
        (
            "time,integrator.y",
            "column 2 `integrator.y`: `y` is not an input",
        ),
        (
            "time,integrator.u,integrator.u",
            "column 3 `integrator.u`: appears twice",
        ),
    ] {
        let table = unique("table.csv");
        let width = header.split(',').count();
        let row = |t: &str| {
            std::iter::once(t)
                .chain(std::iter::repeat_n("1", width - 1))
                .collect::<Vec<_>>()
                .join(",")
        };
        std::fs::write(&table, format!("{header}\n{}\n{}\n", row("0"), row("1"))).unwrap();
        let run = run_with(&table);
        assert_eq!(run.code, Some(2), "{header}: {}", run.stderr);
        assert!(run.stderr.contains(reason), "{header}: {}", run.stderr);
        assert!(
            run.stderr.contains(table.to_str().unwrap()),
            "names the file: {}",
            run.stderr
        );
    }
    // A table that decreases in time or holds NaN: refused with the line.
    let table = unique("nan.csv");
    std::fs::write(&table, "time,integrator.u\n0,1\n1,NaN\n").unwrap();
    let run = run_with(&table);
    assert_eq!(run.code, Some(2), "{}", run.stderr);
    assert!(
        run.stderr
            .contains("line 3, column 2: NaN is not a finite number"),
        "{}",
        run.stderr
    );
    // The good table still runs.
    std::fs::write(&table, "time,integrator.u\n0,1\n1,1\n").unwrap();
    let run = run_with(&table);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
}

fn ssv(body: &str) -> String {
    format!(
        "<?xml version=\"1.0\"?>\n<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"p\">\n{body}\n</ssv:ParameterSet>\n"
    )
}

/// Finding 2: a `--parameter-set` that is not an SSV, a Parameter without a value, the same name
/// twice, two values in one Parameter, an Integer or String for a Real: accepted, nothing or
/// something arbitrary applied. Each is refused naming the file and the line, exit 2 (4 for the
/// type, found when the FMU is opened); `pamsim rig --parameter-set` reads with the same rule.
#[test]
fn bug2_a_parameter_set_that_is_not_what_it_says_is_refused() {
    let fmu = test_fmu("integrator");
    let out = unique("set.csv");
    let one = |value: &str| {
        ssv(&format!(
            "<ssv:Parameters><ssv:Parameter name=\"integrator.x0\">{value}</ssv:Parameter></ssv:Parameters>"
        ))
    };
    for (text, code, needle) in [
        (String::new(), 2, "no `ParameterSet`"),
        ("hello world".into(), 2, "text outside any element"),
        ("<foo/>".into(), 2, "the root element is `foo`"),
        (
            one(""),
            2,
            "line 3, column 17: parameter `integrator.x0` has no value",
        ),
        (
            one("<ssv:Real value=\"1\"/><ssv:Real value=\"2\"/>"),
            2,
            "has two values",
        ),
        (
            ssv(
                "<ssv:Parameters>\n<ssv:Parameter name=\"integrator.x0\"><ssv:Real value=\"1\"/></ssv:Parameter>\n<ssv:Parameter name=\"integrator.x0\"><ssv:Real value=\"2\"/></ssv:Parameter>\n</ssv:Parameters>",
            ),
            2,
            "given twice",
        ),
        (
            one("<ssv:Integer value=\"3\"/>"),
            4,
            "an SSV Integer value `3` for a Real variable",
        ),
        (
            one("<ssv:String value=\"x\"/>"),
            4,
            "an SSV String value `x` for a Real variable",
        ),
        (
            one("<ssv:Real value=\"1\" unit=\"deg\"/>"),
            2,
            "unit `deg` is not defined in the file's Units",
        ),
    ] {
        let set = unique("set.ssv");
        std::fs::write(&set, &text).unwrap();
        let run = pamsim(&[
            "run",
            fmu.to_str().unwrap(),
            "--parameter-set",
            set.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--no-progress",
        ]);
        assert_eq!(run.code, Some(code), "{text:?}: {}", run.stderr);
        assert!(run.stderr.contains(needle), "{text:?}: {}", run.stderr);
        if code == 2 {
            assert!(
                run.stderr.contains(set.to_str().unwrap()),
                "names the file: {}",
                run.stderr
            );
            let rig = pamsim(&[
                "rig",
                "--parameter-set",
                set.to_str().unwrap(),
                "--bind",
                "127.0.0.1:0",
            ]);
            assert_ne!(rig.code, Some(0), "rig accepted {text:?}: {}", rig.stderr);
            assert!(rig.stderr.contains(needle), "rig, {text:?}: {}", rig.stderr);
        }
    }
    // A good set is applied: x0 = 2.5 is the integrator's first output.
    let set = unique("good.ssv");
    std::fs::write(&set, one("<ssv:Real value=\"2.5\"/>")).unwrap();
    let run = pamsim(&[
        "run",
        fmu.to_str().unwrap(),
        "--parameter-set",
        set.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--no-progress",
    ]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    let first = std::fs::read_to_string(&out)
        .unwrap()
        .lines()
        .nth(1)
        .unwrap()
        .to_string();
    assert!(
        first.starts_with("0.0,2.5") || first.starts_with("0,2.5"),
        "{first}"
    );
}

/// Finding 3: `<ssv:Real value="1" unit="deg"/>` for `plant.axis[2].initial_angle` set 1 rad.
/// Resolved through the file's Units and converted to the plant's rad; a unit of another dimension
/// is refused. Needs dist/pam_arm_plant.fmu (skipped without).
#[test]
fn bug3_a_unit_in_a_parameter_set_is_converted_to_the_variable_unit() {
    let plant = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../dist/pam_arm_plant.fmu");
    if !plant.is_file() {
        eprintln!("SKIPPED bug3: dist/pam_arm_plant.fmu not built (scripts/build-fmus)");
        return;
    }
    let out = unique("deg.csv");
    let set = |unit: &str, base: &str| {
        let path = unique("deg.ssv");
        std::fs::write(&path, ssv(&format!(
            "<ssv:Parameters><ssv:Parameter name=\"pam_arm_plant.axis[2].initial_angle\"><ssv:Real value=\"30\" unit=\"{unit}\"/></ssv:Parameter></ssv:Parameters>\n<ssv:Units><ssv:Unit name=\"{unit}\"><ssv:BaseUnit {base}/></ssv:Unit></ssv:Units>"
        ))).unwrap();
        path
    };
    let good = set("deg", "rad=\"1\" factor=\"0.017453292519943295\"");
    let run_with = |set: &std::path::Path| {
        pamsim(&[
            "run",
            plant.to_str().unwrap(),
            "--parameter-set",
            set.to_str().unwrap(),
            "--stop-time",
            "0.01",
            "--step",
            "0.01",
            "--out",
            out.to_str().unwrap(),
            "--no-progress",
        ])
    };
    let run = run_with(&good);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    let results = cosim::results::Results::read_csv(&out).unwrap();
    let angle = results.column("pam_arm_plant.joint[2].angle").unwrap()[0];
    assert!(
        (angle - 30f64.to_radians()).abs() < 1e-9,
        "30 deg set {angle} rad"
    );
    let wrong = set("mm", "m=\"1\" factor=\"0.001\"");
    let run = run_with(&wrong);
    assert_eq!(run.code, Some(4), "{}", run.stderr);
    assert!(
        run.stderr
            .contains("`mm` and the variable's `rad` are of different dimensions"),
        "{}",
        run.stderr
    );
}

/// Finding 9: `--call-timeout 1e20` panicked ("cannot convert float seconds to Duration", exit
/// 101). Refused with the limit, exit 2. (`--time-budget` / `optimizer.time_budget` get the same
/// limit, `calibrate::config::MAX_TIME_BUDGET`.)
#[test]
fn bug9_huge_durations_are_refused_not_a_panic() {
    let fmu = test_fmu("integrator");
    let run = pamsim(&["--call-timeout", "1e20", "info", fmu.to_str().unwrap()]);
    assert_eq!(run.code, Some(2), "{}", run.stderr);
    assert!(
        run.stderr
            .contains("--call-timeout 1e20 must be a number of seconds from 0 to 1e9"),
        "{}",
        run.stderr
    );
}

/// Finding 5: `sweep merge` joined shards with `interrupted` and `not run: interrupted` runs, exit 0.
/// Refused naming the file, the line and the run, unless `--allow-incomplete`.
#[test]
fn bug5_merge_refuses_shards_with_unfinished_runs() {
    let dir = unique("merge");
    std::fs::create_dir_all(&dir).unwrap();
    let fingerprint = "0123456789abcdef";
    let one = dir.join("summary-1-of-2.csv");
    let two = dir.join("summary-2-of-2.csv");
    std::fs::write(&one, format!("# pamsim sweep shard 1/2 of 2 runs, sweep {fingerprint}\nrun,\"g.k\",steps,end_time,stop,csv\n1,\"1\",100,1.0,\"finished\",run-001.csv\n")).unwrap();
    std::fs::write(&two, format!("# pamsim sweep shard 2/2 of 2 runs, sweep {fingerprint}\nrun,\"g.k\",steps,end_time,stop,csv\n2,\"2\",,,\"not run: interrupted\",\n")).unwrap();
    let out = dir.join("summary.csv");
    let merge = pamsim(&[
        "sweep",
        "merge",
        one.to_str().unwrap(),
        two.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(merge.code, Some(2), "{}", merge.stderr);
    assert!(
        merge
            .stderr
            .contains("summary-2-of-2.csv: line 3: run 2 did not finish (not run: interrupted)"),
        "{}",
        merge.stderr
    );
    assert!(!out.exists());
    let merge = pamsim(&[
        "sweep",
        "merge",
        one.to_str().unwrap(),
        two.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--allow-incomplete",
    ]);
    assert_eq!(merge.code, Some(0), "{}", merge.stderr);
}

/// Finding 18 (part): `--decimate 0` acted as 1. Refused, exit 2.
#[test]
fn bug18_decimate_zero_is_refused() {
    let fmu = test_fmu("integrator");
    let out = unique("dec.csv");
    let run = pamsim(&[
        "run",
        fmu.to_str().unwrap(),
        "--decimate",
        "0",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.code, Some(2), "{}", run.stderr);
    assert!(run.stderr.contains("needs N >= 1"), "{}", run.stderr);
}

/// Finding 10: a FIFO as `--parameter-set` (run and rig) or as the calibrate config blocked
/// forever. Every path a user gives is read by one rule (`fmi_import::archive::read_user_file`):
/// refused at once, saying what it is.
#[test]
fn bug10_a_fifo_given_as_any_input_file_is_refused_at_once() {
    let fifo = unique("fifo");
    let made = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap();
    assert!(made.success());
    let fmu = test_fmu("integrator");
    let out = unique("fifo.csv");
    let f = fifo.to_str().unwrap();
    for args in [
        vec![
            "run",
            fmu.to_str().unwrap(),
            "--parameter-set",
            f,
            "--out",
            out.to_str().unwrap(),
        ],
        vec!["rig", "--parameter-set", f, "--bind", "127.0.0.1:0"],
        vec!["calibrate", f],
    ] {
        let run = pamsim_within(&args, None, Duration::from_secs(20));
        assert_ne!(run.code, Some(0), "{args:?}");
        assert!(run.stderr.contains("FIFO"), "{args:?}: {}", run.stderr);
    }
}

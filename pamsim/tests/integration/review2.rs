//! Regression tests of issue 20 (the second adversarial review) against `pamsim` as a process:
//! nothing a user types or a file holds is silently ignored. Each test names the finding it pins.

use std::path::PathBuf;
use std::time::Duration;

use crate::hardening::{Outcome, pamsim_within};
use crate::support::{out_dir, test_fmu};

fn pamsim(args: &[&str]) -> Outcome {
    pamsim_within(args, None, Duration::from_secs(60))
}

fn unique(name: &str) -> PathBuf {
    static COUNTER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let serial = COUNTER.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
    out_dir().join(format!("review2-{}-{serial}-{name}", std::process::id()))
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
        let run = pamsim(&[
            "run",
            fmu.to_str().unwrap(),
            "--stop-time",
            "1",
            "--step",
            "0.1",
            "--algorithm",
            algorithm,
            "--out",
            out.to_str().unwrap(),
            "--no-progress",
        ]);
        assert_eq!(run.code, Some(0), "{}", run.stderr);
        let times = csv_times(&out);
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
        let run = pamsim(&[
            "run",
            fmu.to_str().unwrap(),
            "--stop-time",
            "1.05",
            "--step",
            "0.1",
            "--algorithm",
            algorithm,
            "--out",
            out.to_str().unwrap(),
            "--no-progress",
        ]);
        assert_eq!(run.code, Some(0), "{}", run.stderr);
        let times = csv_times(&out);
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
        let run = pamsim(&[
            "run",
            fmu.to_str().unwrap(),
            "--input",
            table.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--no-progress",
        ]);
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
    let run = pamsim(&[
        "run",
        fmu.to_str().unwrap(),
        "--input",
        table.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.code, Some(2), "{}", run.stderr);
    assert!(
        run.stderr
            .contains("line 3, column 2: NaN is not a finite number"),
        "{}",
        run.stderr
    );
    // The good table still runs.
    std::fs::write(&table, "time,integrator.u\n0,1\n1,1\n").unwrap();
    let run = pamsim(&[
        "run",
        fmu.to_str().unwrap(),
        "--input",
        table.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--no-progress",
    ]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
}

//! The `pamsim` binary: subcommands, outputs and exit codes.

use std::process::Command;

use crate::support::{out_dir, test_fmu};

pub(crate) fn pamsim(args: &[&str]) -> (i32, String, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_pamsim"))
        .args(args)
        .output()
        .unwrap();
    (
        output.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&output.stdout).into_owned(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

/// `pamsim run SSP --algorithm gauss-seidel --out CSV`.
fn run_gauss_seidel(ssp: &std::path::Path, csv: &std::path::Path) -> (i32, String, String) {
    pamsim(&[
        "run",
        ssp.to_str().unwrap(),
        "--algorithm",
        "gauss-seidel",
        "--out",
        csv.to_str().unwrap(),
    ])
}

/// `pamsim ssp create SSP --fmu NAME=<test FMU MODEL>... REST...`, for `(NAME, MODEL)` pairs.
pub(crate) fn ssp_create(
    ssp: &std::path::Path,
    fmus: &[(&str, &str)],
    rest: &[&str],
) -> (i32, String, String) {
    let fmus: Vec<String> = fmus
        .iter()
        .map(|(name, model)| format!("{name}={}", test_fmu(model).display()))
        .collect();
    let mut args = vec!["ssp", "create", ssp.to_str().unwrap()];
    for fmu in &fmus {
        args.extend(["--fmu", fmu.as_str()]);
    }
    args.extend(rest);
    pamsim(&args)
}

#[test]
fn info_lists_the_variables() {
    let fmu = test_fmu("feedthrough");
    let (code, out, _) = pamsim(&["info", fmu.to_str().unwrap()]);
    assert_eq!(code, 0);
    for expected in [
        "feedthrough",
        "{pamsim-test-feedthrough}",
        "real_in",
        "string_out",
        "input",
        "output",
    ] {
        assert!(out.contains(expected), "{expected} missing in\n{out}");
    }
}

#[test]
fn validate_passes_a_good_fmu_and_fails_a_bad_archive() {
    let (code, out, _) = pamsim(&["validate", test_fmu("gain").to_str().unwrap()]);
    assert_eq!(code, 0, "{out}");
    let bad = out_dir().join("not-an-fmu.fmu");
    std::fs::write(&bad, b"not a zip").unwrap();
    let (code, _, err) = pamsim(&["validate", bad.to_str().unwrap()]);
    assert_eq!(code, 3, "{err}");
}

#[test]
fn ssp_create_then_run_writes_a_csv() {
    let ssp = out_dir().join("cli-loop.ssp");
    let csv = out_dir().join("cli-loop.csv");
    let (code, _, err) = ssp_create(
        &ssp,
        &[("integrator", "integrator"), ("gain", "gain")],
        &[
            "--connect",
            "integrator.y:gain.u",
            "--connect",
            "gain.y:integrator.u",
            "--param",
            "gain.k=-1",
            "--stop-time",
            "1",
            "--step",
            "0.1",
        ],
    );
    assert_eq!(code, 0, "{err}");
    let (code, out, err) = run_gauss_seidel(&ssp, &csv);
    assert_eq!(code, 0, "{out}{err}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "\"time\",\"integrator.y\",\"gain.y\",\"integrator.u\",\"gain.u\""
    );
    assert_eq!(text.lines().count(), 12);
    let last: Vec<f64> = text
        .lines()
        .last()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert!((last[1] - 0.9f64.powi(10)).abs() < 1e-12, "{last:?}");
}

#[test]
fn connect_by_name_needs_matching_names() {
    let ssp = out_dir().join("cli-by-name.ssp");
    let (code, _, err) = ssp_create(
        &ssp,
        &[("a", "gain"), ("b", "nostate")],
        &["--connect-by-name", "a:b"],
    );
    assert_eq!(code, 2, "{err}");
}

#[test]
fn failing_fmu_exits_1_with_its_message() {
    let (code, _, err) = pamsim(&[
        "run",
        test_fmu("error").to_str().unwrap(),
        "--stop-time",
        "1",
        "--step",
        "0.1",
    ]);
    assert_eq!(code, 1);
    assert!(err.contains("deliberate failure at t=0.3"), "{err}");
}

/// Regression (issue 9 item 8): a doStep returning fmi2Discard ended the run at t = 0.5 of 1 and
/// pamsim exited 0. Now exit 1 with the reason, unless `--accept-discard`.
#[test]
fn discard_exits_1_unless_accepted() {
    let discard = test_fmu("discard");
    let csv = out_dir().join("cli-discard.csv");
    let args = [
        "run",
        discard.to_str().unwrap(),
        "--stop-time",
        "1",
        "--step",
        "0.1",
        "--out",
        csv.to_str().unwrap(),
    ];
    let (code, out, err) = pamsim(&args);
    assert_eq!(code, 1, "{out}{err}");
    assert!(err.contains("discarded by discard at t = 0.5"), "{err}");
    assert!(err.contains("--accept-discard"), "{err}");
    // The rows up to the discard are written all the same.
    assert_eq!(std::fs::read_to_string(&csv).unwrap().lines().count(), 7);
    let mut accepted = args.to_vec();
    accepted.push("--accept-discard");
    let (code, out, err) = pamsim(&accepted);
    assert_eq!(code, 0, "{out}{err}");
    assert!(
        err.contains("warning: discarded by discard at t = 0.5"),
        "{err}"
    );
}

/// Regression (issue 9 item 9): `--out` or `--plot` equal to an input destroyed it (`pamsim run
/// x.ssp --out x.ssp` exited 0 and the .ssp was a CSV), and output paths were checked only after
/// the run. Now every output path is checked before the run.
#[test]
fn outputs_that_are_inputs_or_unwritable_are_refused_before_the_run() {
    let ssp = crate::algorithms::loop_system("cli-overwrite");
    let before = std::fs::read(&ssp).unwrap();
    for flag in ["--out", "--plot"] {
        let (code, out, err) = pamsim(&["run", ssp.to_str().unwrap(), flag, ssp.to_str().unwrap()]);
        assert_eq!(code, 2, "{flag}: {out}{err}");
        assert!(err.contains("is also the output"), "{flag}: {err}");
        assert!(!out.contains("steps in"), "{flag}: ran anyway: {out}");
        assert_eq!(
            std::fs::read(&ssp).unwrap(),
            before,
            "{flag} changed the input"
        );
    }
    // An FMU of the system, reached by another spelling of its path.
    let fmu = test_fmu("gain");
    let other_spelling = fmu
        .parent()
        .unwrap()
        .join(".")
        .join(fmu.file_name().unwrap());
    let fmu_before = std::fs::read(&fmu).unwrap();
    let (code, _, err) = pamsim(&[
        "run",
        fmu.to_str().unwrap(),
        "--out",
        other_spelling.to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
    assert_eq!(std::fs::read(&fmu).unwrap(), fmu_before);
    // A plot into a folder that does not exist: refused before the run, so no CSV either.
    let csv = out_dir().join("cli-unwritable-plot.csv");
    let _ = std::fs::remove_file(&csv);
    let missing = out_dir().join("no-such-folder").join("plot.png");
    let (code, out, err) = pamsim(&[
        "run",
        ssp.to_str().unwrap(),
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        missing.to_str().unwrap(),
    ]);
    assert_eq!(code, 4, "{out}{err}");
    assert!(err.contains("does not exist"), "{err}");
    assert!(
        !csv.exists(),
        "the run went ahead before the plot path was checked"
    );
    // --out and --plot the same file.
    let (code, _, err) = pamsim(&[
        "run",
        ssp.to_str().unwrap(),
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
}

/// Regression (issue 9 item 12): cleaning up after a failed initialisation, pamsim called
/// fmi2Terminate on instances still in initialisation mode (a spurious ERROR line from the FMU).
#[test]
fn cleanup_does_not_terminate_instances_in_initialization_mode() {
    let ssp = out_dir().join("cli-init-failure.ssp");
    let (code, _, err) = ssp_create(
        &ssp,
        &[("error", "error"), ("gain", "gain")],
        &["--param", "error.at=-1"],
    );
    assert_eq!(code, 0, "{err}");
    // Gauss-Seidel enters initialisation mode on both, then `error` fails to exit it first.
    let csv = out_dir().join("cli-init-failure.csv");
    let (code, out, err) = run_gauss_seidel(&ssp, &csv);
    assert_eq!(code, 1, "{out}{err}");
    // The streamed CSV has its header even though no row could be recorded.
    assert_eq!(
        std::fs::read_to_string(&csv).unwrap(),
        "\"time\",\"error.t\",\"gain.y\"\n"
    );
    assert!(
        err.contains("deliberate failure in fmi2ExitInitializationMode"),
        "{err}"
    );
    assert!(
        !err.contains("fmi2Terminate called outside step mode"),
        "fmi2Terminate reached an instance in initialisation mode:\n{err}"
    );
}

/// Regression (issue 9 item 12): Ctrl-C or SIGTERM left the extracted FMUs in /tmp (and, with
/// results held in memory, no CSV at all). Now the run stops at the next step, the streamed CSV
/// is complete and readable, the temporary folder is gone, and the exit code is 130.
#[test]
fn a_signal_stops_the_run_keeps_a_readable_csv_and_removes_the_temporary_folder() {
    for signal in ["TERM", "INT"] {
        let tmp = out_dir().join(format!("cli-signal-tmp-{signal}"));
        let _ = std::fs::remove_dir_all(&tmp);
        std::fs::create_dir_all(&tmp).unwrap();
        let csv = out_dir().join(format!("cli-signal-{signal}.csv"));
        let _ = std::fs::remove_file(&csv);
        // 1e9 steps (the limit per run): it only ends by the signal.
        let mut child = Command::new(env!("CARGO_BIN_EXE_pamsim"))
            .args([
                "run",
                test_fmu("integrator").to_str().unwrap(),
                "--stop-time",
                "1e6",
                "--step",
                "1e-3",
                "--out",
                csv.to_str().unwrap(),
            ])
            .env("TMPDIR", &tmp)
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        // Rows are streamed: wait until some reached the file (flushed every 0.5 s).
        let began = std::time::Instant::now();
        while std::fs::read_to_string(&csv).map_or(0, |t| t.lines().count()) < 3 {
            assert!(
                began.elapsed() < std::time::Duration::from_secs(20),
                "no rows streamed"
            );
            std::thread::sleep(std::time::Duration::from_millis(50));
        }
        assert!(
            std::fs::read_dir(&tmp).unwrap().count() > 0,
            "the FMU is extracted below TMPDIR while it runs"
        );
        let status = Command::new("kill")
            .args([format!("-{signal}"), child.id().to_string()])
            .status()
            .unwrap();
        assert!(status.success());
        let status = child.wait().unwrap();
        assert_eq!(status.code(), Some(130), "SIG{signal}: {status:?}");
        let left: Vec<_> = std::fs::read_dir(&tmp).unwrap().collect();
        assert!(left.is_empty(), "SIG{signal} left {left:?}");
        let results = cosim::results::Results::read_csv(&csv).unwrap();
        assert!(results.len() > 1, "SIG{signal}: {} rows", results.len());
        let text = std::fs::read_to_string(&csv).unwrap();
        assert!(text.ends_with('\n'), "the last row is complete");
    }
}

#[test]
fn sweep_writes_one_csv_per_run_and_a_summary() {
    let ssp = crate::algorithms::loop_system("cli-sweep");
    let dir = out_dir().join("cli-sweep-out");
    let _ = std::fs::remove_dir_all(&dir);
    let (code, out, err) = pamsim(&[
        "sweep",
        ssp.to_str().unwrap(),
        "--param",
        "gain.k=-0.5,-1,-2",
        "--out-dir",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{out}{err}");
    for run in ["run-001.csv", "run-002.csv", "run-003.csv", "summary.csv"] {
        assert!(dir.join(run).is_file(), "{run}");
    }
    assert_eq!(
        std::fs::read_to_string(dir.join("summary.csv"))
            .unwrap()
            .lines()
            .count(),
        4
    );
}

#[test]
fn three_shards_merged_equal_the_unsharded_sweep_byte_for_byte() {
    let ssp = crate::algorithms::loop_system("cli-shards");
    let whole = out_dir().join("cli-shards-whole");
    let sharded = out_dir().join("cli-shards-sharded");
    for dir in [&whole, &sharded] {
        let _ = std::fs::remove_dir_all(dir);
    }
    let sweep_with = |dir: &std::path::Path, shard: Option<&str>, extra: &[&str]| {
        let mut args = vec![
            "sweep".to_string(),
            ssp.display().to_string(),
            "--param".into(),
            "gain.k=-0.5,-1,-2,-4".into(),
            "--param".into(),
            "integrator.x0=1,2".into(),
            "--out-dir".into(),
            dir.display().to_string(),
            "--jobs".into(),
            "2".into(),
        ];
        if let Some(shard) = shard {
            args.extend(["--shard".to_string(), shard.to_string()]);
        }
        args.extend(extra.iter().map(|a| a.to_string()));
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let (code, out, err) = pamsim(&args);
        assert_eq!(code, 0, "{shard:?}: {out}{err}");
    };
    let sweep = |dir: &std::path::Path, shard: Option<&str>| sweep_with(dir, shard, &[]);
    sweep(&whole, None);
    for shard in ["2/3", "3/3", "1/3"] {
        sweep(&sharded, Some(shard));
    }
    let merged = sharded.join("summary.csv");
    let shards: Vec<String> = (1..=3)
        .map(|k| {
            sharded
                .join(format!("summary-{k}-of-3.csv"))
                .display()
                .to_string()
        })
        .collect();
    let (code, out, err) = pamsim(&[
        "sweep",
        "merge",
        &shards[2],
        &shards[0],
        &shards[1],
        "--out",
        merged.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{out}{err}");
    let expected = std::fs::read(whole.join("summary.csv")).unwrap();
    assert_eq!(
        String::from_utf8_lossy(&std::fs::read(&merged).unwrap()),
        String::from_utf8_lossy(&expected)
    );
    assert_eq!(String::from_utf8_lossy(&expected).lines().count(), 9);
    for run in 1..=8 {
        let name = format!("run-{run:03}.csv");
        assert_eq!(
            std::fs::read(whole.join(&name)).unwrap(),
            std::fs::read(sharded.join(&name)).unwrap(),
            "{name}"
        );
    }
    // A shard missing is refused, with its name.
    let (code, _, err) = pamsim(&[
        "sweep",
        "merge",
        &shards[0],
        &shards[1],
        "--out",
        sharded.join("partial.csv").to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("shard(s) 3/3 missing"), "{err}");
    // A shard of the same plan but with another --set is of another sweep: refused, by name.
    let other = out_dir().join("cli-shards-other");
    let _ = std::fs::remove_dir_all(&other);
    sweep_with(&other, Some("3/3"), &["--set", "integrator.x0=3"]);
    let foreign = other.join("summary-3-of-3.csv");
    let (code, _, err) = pamsim(&[
        "sweep",
        "merge",
        &shards[0],
        &shards[1],
        foreign.to_str().unwrap(),
        "--out",
        sharded.join("mixed.csv").to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("summary-3-of-3.csv")
            && err.contains("another sweep")
            && err.contains("--set"),
        "{err}"
    );
    assert!(!sharded.join("mixed.csv").exists());
    let (code, _, err) = pamsim(&[
        "sweep",
        ssp.to_str().unwrap(),
        "--param",
        "gain.k=1",
        "--shard",
        "4/3",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("shard 4/3"), "{err}");
}

#[test]
fn rig_forwards_to_the_rig_emulator() {
    let (code, stdout, _) = pamsim(&["rig", "--bind", "127.0.0.1:0", "--duration", "0.2"]);
    assert_eq!(code, 0, "{stdout}");
    assert!(stdout.starts_with("listening on 127.0.0.1:"), "{stdout}");
    let (code, _, stderr) = pamsim(&["rig", "--no-such-flag"]);
    assert_eq!(code, 2, "usage errors of the rig are exit 2: {stderr}");
    let (code, stdout, _) = pamsim(&["--help"]);
    assert_eq!(code, 0);
    assert!(stdout.contains("rig"), "{stdout}");
}

#[test]
fn a_parameter_of_an_unknown_component_names_the_components_there_are() {
    let fmu = test_fmu("gain");
    let (code, _, err) = pamsim(&[
        "run",
        fmu.to_str().unwrap(),
        "--stop-time",
        "0.1",
        "--param",
        "plant.k=2",
        "--out",
        "/dev/null",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("parameter `plant.k`: no component `plant` (components: gain)"),
        "{err}"
    );
}

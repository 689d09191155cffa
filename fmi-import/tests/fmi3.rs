//! FMI 3.0 Co-Simulation import (issue 16, item 4) over a C test FMU written for these tests
//! (`tests/c/stair3.c`, a double of the Reference FMU Stair): the run ends itself at t = 9 as
//! the Reference FMU's results do, parameters are set, the instantiation token is checked, and
//! what this importer does not drive (clocks) is refused with its reason.

use std::io::Write;
use std::path::{Path, PathBuf};

use fmi_import::{Error, Fmu3};

fn here() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/c")
}

fn corpus() -> PathBuf {
    std::env::var_os("FMI_CORPUS")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shared/fmi-corpus")
        })
}

/// The stair3 FMU with `edit` applied to its description, in a folder of the test's own.
fn stair3(name: &str, edit: impl Fn(String) -> String) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fmi3-tests");
    std::fs::create_dir_all(&dir).unwrap();
    let library = dir.join(format!("{name}.so"));
    let status = std::process::Command::new("cc")
        .args(["-shared", "-fPIC", "-O2", "-Wall", "-std=c99"])
        .arg(here().join("stair3.c"))
        .arg("-o")
        .arg(&library)
        .status()
        .expect("cc runs");
    assert!(status.success());
    let xml = edit(std::fs::read_to_string(here().join("stair3.xml")).unwrap());
    let fmu = dir.join(format!("{name}.fmu"));
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&fmu).unwrap());
    let options = zip::write::SimpleFileOptions::default();
    zip.start_file("modelDescription.xml", options).unwrap();
    zip.write_all(xml.as_bytes()).unwrap();
    zip.start_file("binaries/x86_64-linux/stair3.so", options)
        .unwrap();
    zip.write_all(&std::fs::read(&library).unwrap()).unwrap();
    zip.finish().unwrap();
    fmu
}

fn reference_stair() -> Vec<(f64, i32)> {
    let path = corpus().join("reference-fmus-0.0.41/fmi3/Stair/Stair_out.csv");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    (text.lines().skip(1))
        .map(|line| {
            let (t, c) = line.split_once(',').unwrap();
            (t.parse().unwrap(), c.parse().unwrap())
        })
        .collect()
}

/// Steps from 0 by 0.2 until the FMU ends the run; the rows (time, counter, scaled).
fn run(fmu: &Path, gain: f64) -> Vec<(f64, i32, f64)> {
    let fmu = Fmu3::open(fmu).unwrap();
    let mut instance = fmu.instantiate("stair", false).unwrap();
    instance.set_float64(&[2], &[gain]).unwrap();
    instance
        .enter_initialization_mode(None, 0.0, Some(10.0))
        .unwrap();
    instance.exit_initialization_mode().unwrap();
    let mut rows = Vec::new();
    let row = |instance: &mut fmi_import::Instance3, time: f64| {
        let (mut counter, mut scaled) = ([0], [0.0]);
        instance.get_int32(&[1], &mut counter).unwrap();
        instance.get_float64(&[3], &mut scaled).unwrap();
        (time, counter[0], scaled[0])
    };
    rows.push(row(&mut instance, 0.0));
    let mut time = 0.0;
    for step in 1..=50 {
        let next = step as f64 * 0.2;
        match instance.do_step(time, next - time, true) {
            Ok(()) => time = next,
            Err(Error::Terminated {
                instance: name,
                time: at,
            }) => {
                assert_eq!(name, "stair");
                rows.push(row(&mut instance, at));
                instance.terminate().unwrap();
                return rows;
            }
            Err(e) => panic!("{e}"),
        }
        rows.push(row(&mut instance, time));
    }
    panic!("the FMU never ended the run: {rows:?}");
}

/// terminateSimulation ends the run at t = 9 with counter 10, as the Reference FMU Stair's
/// own results (fmi3/Stair/Stair_out.csv) do, row for row.
#[test]
fn stair3_ends_the_run_at_9_as_the_reference_fmu() {
    let rows = run(&stair3("stair3", |x| x), 2.5);
    let expected = reference_stair();
    assert_eq!(rows.len(), expected.len(), "{rows:?}");
    for ((t, counter, scaled), (want_t, want)) in rows.iter().zip(&expected) {
        assert!((t - want_t).abs() < 1e-9, "{t} vs {want_t}");
        assert_eq!(counter, want, "t = {t}");
        assert_eq!(
            *scaled,
            2.5 * f64::from(*want),
            "t = {t}: the parameter was set"
        );
    }
}

/// The token of the description is what the binary gets: a wrong one fails instantiation.
#[test]
fn a_wrong_instantiation_token_fails_instantiation() {
    let fmu = stair3("stair3-token", |x| {
        x.replace("{fmi-import-test-stair3}", "{another}")
    });
    let fmu = Fmu3::open(&fmu).unwrap();
    let error = fmu.instantiate("stair", false).expect_err("refused");
    assert!(
        error.to_string().contains("fmi3InstantiateCoSimulation"),
        "{error}"
    );
}

/// Clocks need event mode, which this importer does not drive: refused with the reason.
#[test]
fn clocks_are_refused_with_their_names() {
    let fmu = stair3("stair3-clock", |x| {
        x.replace(
            "  </ModelVariables>",
            "    <Clock name=\"tick\" valueReference=\"9\" causality=\"input\" variability=\"discrete\" intervalVariability=\"triggered\"/>\n  </ModelVariables>",
        )
    });
    let error = Fmu3::open(&fmu).expect_err("refused").to_string();
    assert!(
        error.contains("clocks are not supported") && error.contains("tick"),
        "{error}"
    );
}

/// An FMU without its platform binary is refused naming the entry.
#[test]
fn a_missing_binary_is_named() {
    let fmu = stair3("stair3-nobinary", |x| {
        x.replace("modelIdentifier=\"stair3\"", "modelIdentifier=\"other\"")
    });
    let error = Fmu3::open(&fmu).expect_err("refused").to_string();
    assert!(
        error.contains("binaries/x86_64-linux/other.so is missing"),
        "{error}"
    );
}

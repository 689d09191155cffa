//! Issue 16: an FMU that ends the run ends it normally (items 2), and the command line's side of
//! the validation (item 1): errors refuse, warnings are printed once, `--strict` refuses on both;
//! `info` reads FMI 3.0 descriptions, FMI 1.0 is refused as such.

use std::path::{Path, PathBuf};

use crate::cli::{pamsim, ssp_create};
use crate::support::{out_dir, test_fmu, write_zip};

/// `../shared/fmi-corpus` of the repository (or `$FMI_CORPUS`, as every corpus test reads it).
fn corpus() -> PathBuf {
    std::env::var_os("FMI_CORPUS")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shared/fmi-corpus")
        })
}

/// The rows of a CSV with a header: (time, the other columns).
fn rows(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = (lines.next().unwrap().split(','))
        .map(|h| h.trim_matches('"').to_string())
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

/// Regression (issue 16): the Reference FMU Stair ends its run at t = 9 (doStep returns
/// fmi2Discard with fmi2Terminated true); pamsim exited 1 and dropped the last step. Our double of
/// it (tests/c/test_fmu.c, STAIR) must give the Reference FMU's own results: rows 0, 0.2, ... 9,
/// the last with counter 10, exit 0 and who ended the run.
#[test]
fn stair_ends_the_run_at_9_as_the_reference_fmu_does() {
    let stair = test_fmu("stair");
    let csv = out_dir().join("ending-stair.csv");
    let (code, out, err) = pamsim(&[
        "run",
        stair.to_str().unwrap(),
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(err.contains("ended by stair at t = 9"), "{err}");
    let (header, ours) = rows(&csv);
    assert_eq!(header, ["time", "stair.counter"]);
    let reference = corpus().join("reference-fmus-0.0.41/fmi2/Stair/Stair_out.csv");
    let (_, expected) = rows(&reference);
    assert_eq!(ours.len(), expected.len(), "rows: {ours:?}");
    for (row, (got, want)) in ours.iter().zip(&expected).enumerate() {
        assert!(
            (got[0] - want[0]).abs() < 1e-9,
            "row {row}: t {} vs {}",
            got[0],
            want[0]
        );
        assert_eq!(got[1], want[1], "row {row} (t = {}): counter", want[0]);
    }
    assert_eq!(ours.last().unwrap()[1], 10.0);
}

/// In a system, one component ending the run ends it for all: the step is done by every
/// component, recorded, and every instance terminated; exit 0.
#[test]
fn one_component_ending_the_run_ends_it_for_all() {
    let ssp = out_dir().join("ending-system.ssp");
    let (code, out, err) = ssp_create(
        &ssp,
        &[("stair", "stair"), ("copy", "feedthrough")],
        &[
            "--connect",
            "stair.counter:copy.integer_in",
            "--stop-time",
            "10",
            "--step",
            "0.2",
        ],
    );
    assert_eq!(code, 0, "{out}{err}");
    for (algorithm, copied) in [("gauss-seidel", 10.0), ("jacobi", 9.0)] {
        let csv = out_dir().join(format!("ending-system-{algorithm}.csv"));
        let (code, out, err) = pamsim(&[
            "run",
            ssp.to_str().unwrap(),
            "--algorithm",
            algorithm,
            "--out",
            csv.to_str().unwrap(),
        ]);
        assert_eq!(code, 0, "{algorithm}: {out}{err}");
        assert!(
            err.contains("ended by stair at t = 9"),
            "{algorithm}: {err}"
        );
        let (header, rows) = rows(&csv);
        let last = rows.last().unwrap();
        let column = |name: &str| header.iter().position(|h| h == name).unwrap();
        assert!((last[0] - 9.0).abs() < 1e-9, "{algorithm}: {last:?}");
        assert_eq!(last[column("stair.counter")], 10.0, "{algorithm}");
        // Gauss-Seidel passes the counter on within the step, Jacobi one step later.
        assert_eq!(last[column("copy.integer_out")], copied, "{algorithm}");
    }
}

/// An FMU of the gain model whose description lacks its InitialUnknowns: a rule of FMI 2.0
/// section 2.2.8 broken, harmless to a run (what PythonFMU 0.7 writes).
fn fmu_with_a_warning() -> PathBuf {
    let gain = test_fmu("gain");
    let fmu = out_dir().join("ending-warning.fmu");
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&gain).unwrap()).unwrap();
    let mut entries = Vec::new();
    for index in 0..zip.len() {
        let mut entry = zip.by_index(index).unwrap();
        let mut bytes = Vec::new();
        std::io::Read::read_to_end(&mut entry, &mut bytes).unwrap();
        if entry.name() == "modelDescription.xml" {
            let text = String::from_utf8(bytes).unwrap();
            let start = text.find("<InitialUnknowns>").unwrap();
            let end = text.find("</InitialUnknowns>").unwrap() + "</InitialUnknowns>".len();
            bytes = format!("{}{}", &text[..start], &text[end..]).into_bytes();
        }
        entries.push((
            Box::leak(entry.name().to_string().into_boxed_str()) as &str,
            bytes,
        ));
    }
    write_zip(&fmu, &entries);
    fmu
}

/// Regression (issue 16, item 1): every rule broken refused the FMU (exit 3). Now a warning is
/// printed (rule and section), once, and the FMU runs; `--strict` refuses it.
#[test]
fn warnings_are_printed_once_and_refused_only_when_strict() {
    let fmu = fmu_with_a_warning();
    let fmu = fmu.to_str().unwrap();
    let (code, out, err) = pamsim(&["validate", fmu]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(
        out.contains("warning: modelDescription.xml: ModelStructure/InitialUnknowns"),
        "{out}"
    );
    assert!(out.contains("FMI 2.0 section 2.2.8"), "{out}");
    assert!(!err.contains("InitialUnknowns"), "printed twice: {err}");
    let (code, out, err) = pamsim(&["validate", "--strict", fmu]);
    assert_eq!(code, 3, "{out}{err}");
    let run = ["run", fmu, "--stop-time", "0.3", "--step", "0.1"];
    let (code, out, err) = pamsim(&run);
    assert_eq!(code, 0, "{out}{err}");
    assert_eq!(err.matches("InitialUnknowns").count(), 1, "{err}");
    assert!(err.contains("FMI 2.0 section 2.2.8"), "{err}");
    let mut strict = run.to_vec();
    strict.push("--strict");
    let (code, out, err) = pamsim(&strict);
    assert_eq!(code, 3, "{out}{err}");
    assert!(err.contains("InitialUnknowns"), "{err}");
}

/// An `.fmu` holding only a description (no binaries): enough for `info`.
fn description_only(name: &str, xml: Vec<u8>) -> PathBuf {
    let fmu = out_dir().join(name);
    write_zip(&fmu, &[("modelDescription.xml", xml)]);
    fmu
}

/// Regression (issue 16): `info` on an FMI 3.0 FMU said `missing field @guid`.
#[test]
fn info_shows_an_fmi3_description() {
    let xml =
        std::fs::read(corpus().join("reference-fmus-0.0.41/fmi3/VanDerPol/modelDescription.xml"))
            .unwrap();
    let fmu = description_only("ending-vdp3.fmu", xml);
    let (code, out, err) = pamsim(&["info", fmu.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}{err}");
    for expected in [
        "3.0",
        "Instantiation token",
        "Co-Simulation",
        "x0",
        "Float64",
        "mu",
    ] {
        assert!(out.contains(expected), "{expected}: {out}");
    }
}

/// FMI 1.0 is refused as such, not as a parse error.
#[test]
fn fmi1_is_refused_as_not_supported() {
    let xml = br#"<?xml version="1.0"?><fmiModelDescription fmiVersion="1.0" modelName="m" modelIdentifier="m" guid="{x}" numberOfContinuousStates="0" numberOfEventIndicators="0"><ModelVariables/></fmiModelDescription>"#;
    let fmu = description_only("ending-fmi1.fmu", xml.to_vec());
    for command in ["info", "validate", "run"] {
        let (code, out, err) = pamsim(&[command, fmu.to_str().unwrap()]);
        assert_ne!(code, 0, "{command}");
        assert!(
            format!("{out}{err}").contains("FMI 1.0 is not supported"),
            "{command}: {out}{err}"
        );
    }
}

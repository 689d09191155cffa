//! FMI 3.0 Co-Simulation FMUs in the engine (issue 16, item 4): the project's own FMUs in both
//! standards (dist/ and dist/fmi3/, the same model code) give bit-identical results, alone and
//! in the shipped demo system with one or both components replaced by their FMI 3.0 twins.
//! Skipped, with a message, when dist/ has not been built (scripts/build-fmus).

use std::io::Read;
use std::path::{Path, PathBuf};

use cosim::algorithms::{AlgorithmKind, RunOptions};
use cosim::run_system;

use crate::support::{out_dir, write_zip};

fn dist() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../dist")
}

/// The FMI 2.0 and FMI 3.0 FMU of `model`, or None (skipped) when not built.
fn twins(model: &str, test: &str) -> Option<(PathBuf, PathBuf)> {
    let fmi2 = dist().join(format!("{model}.fmu"));
    let fmi3 = dist().join("fmi3").join(format!("{model}.fmu"));
    if fmi2.is_file() && fmi3.is_file() {
        return Some((fmi2, fmi3));
    }
    eprintln!(
        "SKIPPED {test}: dist/{model}.fmu and dist/fmi3/{model}.fmu not built (run scripts/build-fmus)"
    );
    None
}

/// The rows of a run of `path` (time and every column), as bits, with the column names.
fn run_bits(path: &Path, options: RunOptions) -> (Vec<String>, Vec<Vec<u64>>) {
    let result = run_system(path, options).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let width = result.results.names.len() + 1;
    let rows = (result.results.values.chunks(width))
        .map(|row| row.iter().map(|v| v.to_bits()).collect())
        .collect();
    (result.results.names, rows)
}

fn options(algorithm: AlgorithmKind, stop: f64) -> RunOptions {
    RunOptions {
        algorithm,
        stop_time: Some(stop),
        step_size: Some(0.01),
        ..RunOptions::default()
    }
}

#[test]
fn the_fmi3_plant_and_controller_alone_equal_their_fmi2_twins_bit_for_bit() {
    for model in ["pam_arm_plant", "pam_arm_controller"] {
        let Some((fmi2, fmi3)) = twins(model, "fmi3_alone") else {
            return;
        };
        // The plant with a valve open: the arm moves (the inputs from a table, as a user would).
        let table = out_dir().join(format!("fmi3-{model}-input.csv"));
        std::fs::write(&table, format!("time,{model}.valve[2].u\n0,0\n1,8\n3,8\n")).unwrap();
        let inputs =
            (model == "pam_arm_plant").then(|| cosim::results::InputTable::read(&table).unwrap());
        let run = |path: &Path| {
            run_bits(
                path,
                RunOptions {
                    inputs: inputs.clone(),
                    ..options(AlgorithmKind::GaussSeidel, 3.0)
                },
            )
        };
        let (names2, rows2) = run(&fmi2);
        let (names3, rows3) = run(&fmi3);
        assert_eq!(names2, names3, "{model}: the same columns");
        assert_eq!(rows2.len(), 301, "{model}");
        assert!(
            rows2 == rows3,
            "{model}: FMI 3.0 results differ from FMI 2.0's"
        );
        let varies = (0..names2.len()).any(|c| rows2.iter().any(|r| r[c] != rows2[0][c]));
        assert!(varies, "{model}: something changes over the run");
    }
}

/// The shipped demo system with the named components' FMUs replaced by their FMI 3.0 twins.
fn mixed_system(fmi3: &[&str], test: &str) -> Option<(PathBuf, PathBuf)> {
    let shipped = dist().join("rehab-ilc.ssp");
    if !shipped.is_file() || !dist().join("fmi3/pam_arm_plant.fmu").is_file() {
        eprintln!(
            "SKIPPED {test}: dist/rehab-ilc.ssp and dist/fmi3/ not built (run scripts/build-fmus)"
        );
        return None;
    }
    let mut archive = zip::ZipArchive::new(std::fs::File::open(&shipped).unwrap()).unwrap();
    let mut entries = Vec::new();
    for index in 0..archive.len() {
        let mut entry = archive.by_index(index).unwrap();
        let name = entry.name().to_string();
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).unwrap();
        for component in fmi3 {
            if name == format!("resources/{component}.fmu") {
                let model = format!("pam_arm_{component}.fmu");
                bytes = std::fs::read(dist().join("fmi3").join(model)).unwrap();
            }
        }
        entries.push((name, bytes));
    }
    let entries: Vec<(&str, Vec<u8>)> = entries
        .iter()
        .map(|(n, b)| (n.as_str(), b.clone()))
        .collect();
    let path = out_dir().join(format!(
        "mixed-{}-{}.ssp",
        fmi3.join("-"),
        std::process::id()
    ));
    write_zip(&path, &entries);
    Some((shipped, path))
}

#[test]
fn the_demo_system_with_fmi3_components_beside_fmi2_ones_is_bit_identical() {
    for fmi3 in [&["plant"][..], &["controller"], &["plant", "controller"]] {
        let Some((shipped, mixed)) = mixed_system(fmi3, "fmi3_mixed") else {
            return;
        };
        for algorithm in [AlgorithmKind::GaussSeidel, AlgorithmKind::Jacobi] {
            // Two ILC trials of 30 s.
            let (names2, rows2) = run_bits(&shipped, options(algorithm, 60.0));
            let (names3, rows3) = run_bits(&mixed, options(algorithm, 60.0));
            assert_eq!(names2, names3, "{fmi3:?} {algorithm:?}");
            assert_eq!(rows2.len(), 6001);
            assert!(
                rows2 == rows3,
                "{fmi3:?} in FMI 3.0, {algorithm:?}: the results differ"
            );
        }
    }
}

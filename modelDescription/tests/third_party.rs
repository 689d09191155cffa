//! Third-party exporters (issue 16): the FMUs `tests/fmus/build_third_party.py` builds from
//! registry packages (PythonFMU 0.7, pythonfmu3, FMPy's container FMU around this project's
//! controller) validate with no error, and with exactly the warnings their exporters are known
//! for, each named below with the rule it breaks.
//!
//! Needs the Python environment of `scripts/setup` (`.venv`, or `$PAM_PYTHON`) and
//! `dist/pam_arm_controller.fmu` (`scripts/build-fmus`); without them the test fails and says so.

use std::path::{Path, PathBuf};
use std::process::Command;

use model_description::{Description, Interface};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Builds the FMUs into a temporary folder; returns it (kept alive by the TempDir).
fn build() -> tempfile::TempDir {
    let python = std::env::var_os("PAM_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join(".venv/bin/python"));
    let out = tempfile::tempdir().unwrap();
    let controller = root().join("dist/pam_arm_controller.fmu");
    assert!(
        controller.is_file(),
        "{} is missing: run scripts/build-fmus",
        controller.display()
    );
    let result = Command::new(&python)
        .arg(root().join("tests/fmus/build_third_party.py"))
        .arg(out.path())
        .arg("--controller")
        .arg(&controller)
        .output()
        .unwrap_or_else(|e| {
            panic!(
                "{}: {e} (run scripts/setup, or set PAM_PYTHON)",
                python.display()
            )
        });
    assert!(
        result.status.success(),
        "build_third_party.py failed:\n{}\n{}",
        String::from_utf8_lossy(&result.stdout),
        String::from_utf8_lossy(&result.stderr)
    );
    out
}

fn warnings(folder: &Path, name: &str) -> (Description, Vec<String>) {
    let path = folder.join(name).join("modelDescription.xml");
    let xml = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let md = model_description::read(&xml).unwrap_or_else(|e| panic!("{name}: {e}"));
    let validation = md.validation(Some(Interface::CoSimulation));
    let errors: Vec<String> = validation.errors().map(ToString::to_string).collect();
    assert_eq!(errors, Vec::<String>::new(), "{name}: errors");
    let found = validation.warnings().map(ToString::to_string).collect();
    (md, found)
}

#[test]
fn third_party_fmus_validate_with_only_their_known_warnings() {
    let out = build();
    let folder = out.path();
    let (md, found) = warnings(folder, "AngleSensor");
    assert!(
        matches!(md, Description::Fmi2(_)),
        "PythonFMU 0.7 writes FMI 2.0"
    );
    // PythonFMU 0.7 writes no <InitialUnknowns>, though its outputs are calculated (the
    // deviation FMPy reports too).
    assert_eq!(
        found,
        [
            "ModelStructure/InitialUnknowns: lists [], expected [14, 15, 16, 17] (FMI 2.0 section 2.2.8)"
        ],
        "AngleSensor (PythonFMU 0.7)"
    );
    let (md, found) = warnings(folder, "AngleSensor3");
    assert!(
        matches!(md, Description::Fmi3(_)),
        "pythonfmu3 writes FMI 3.0"
    );
    assert_eq!(found, Vec::<String>::new(), "AngleSensor3 (pythonfmu3)");
    let (_, found) = warnings(folder, "ControllerContainer");
    assert_eq!(
        found,
        Vec::<String>::new(),
        "ControllerContainer (FMPy container)"
    );
}

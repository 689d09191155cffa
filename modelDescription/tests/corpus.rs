//! The conformance corpus (issue 16): every `modelDescription.xml` of the Modelica Association's
//! Reference FMUs v0.0.41 parses and validates without a problem. The files are third-party data,
//! read from `../shared/fmi-corpus` beside the repository (or `$FMI_CORPUS`), never copied here.

use std::path::PathBuf;

use model_description::ModelDescription;

/// `$FMI_CORPUS`, or `<repository>/../shared/fmi-corpus`.
fn corpus() -> PathBuf {
    std::env::var_os("FMI_CORPUS")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shared/fmi-corpus")
        })
}

/// The model folders of one FMI version, sorted; panics when the corpus is missing, so that a
/// machine without it fails the test instead of passing it with nothing read.
fn models(version: &str) -> Vec<(String, String)> {
    let folder = corpus().join("reference-fmus-0.0.41").join(version);
    let entries = std::fs::read_dir(&folder)
        .unwrap_or_else(|e| panic!("{}: {e} (set FMI_CORPUS)", folder.display()));
    let mut models: Vec<(String, String)> = entries
        .map(|e| e.expect("a directory entry").path())
        .filter(|p| p.join("modelDescription.xml").is_file())
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            let xml = std::fs::read_to_string(p.join("modelDescription.xml")).unwrap();
            (name, xml)
        })
        .collect();
    models.sort();
    models
}

/// One description breaks the letter of a rule, and is accepted on purpose: BouncingBall's
/// `der(v)` lists the parameter `g` among its `<Derivatives>` dependencies, where FMI 2.0
/// section 2.2.8 names only inputs, continuous states and time as knowns. FMI 3.0 (section
/// 2.4.8) adds the parameters to those knowns; the validator accepts them for FMI 2.0 as well
/// (see `structure_checks.rs`).
#[test]
fn every_fmi2_reference_fmu_validates_without_a_problem() {
    let models = models("fmi2");
    let names: Vec<&str> = models.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(
        names,
        [
            "BouncingBall",
            "Dahlquist",
            "Feedthrough",
            "Resource",
            "Stair",
            "VanDerPol"
        ]
    );
    for (name, xml) in &models {
        let md = ModelDescription::from_xml(xml).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(md.validate(), vec![], "{name}");
    }
}

/// The three that implement Model Exchange with continuous states list their state derivatives
/// in InitialUnknowns, as FMI 2.0 section 2.2.8 (3) asks.
#[test]
fn state_derivatives_are_initial_unknowns_of_the_model_exchange_fmus() {
    for (name, expected) in [
        ("BouncingBall", vec![3, 5]),
        ("Dahlquist", vec![3]),
        ("VanDerPol", vec![3, 5]),
    ] {
        let (_, xml) = models("fmi2").into_iter().find(|(n, _)| n == name).unwrap();
        let md = ModelDescription::from_xml(&xml).unwrap();
        assert!(md.model_exchange.is_some(), "{name}");
        let derivatives = &md.model_structure.derivatives;
        assert_eq!(
            model_description::initial_unknown_indices(&md.model_variables, derivatives),
            expected,
            "{name}"
        );
        let computed = model_description::ModelStructure::from_variables(&md.model_variables);
        let listed: Vec<u32> = computed.initial_unknowns.iter().map(|u| u.index).collect();
        assert_eq!(listed, expected, "{name}: from_variables");
    }
}

/// The rule fires where a Model Exchange FMU leaves its state derivatives out, and names them.
#[test]
fn initial_unknowns_without_the_state_derivatives_are_reported_with_the_section() {
    let (_, xml) = models("fmi2")
        .into_iter()
        .find(|(n, _)| n == "VanDerPol")
        .unwrap();
    let mut md = ModelDescription::from_xml(&xml).unwrap();
    md.model_structure.initial_unknowns.clear();
    let problems: Vec<String> = md.validate().iter().map(ToString::to_string).collect();
    assert_eq!(
        problems,
        ["ModelStructure/InitialUnknowns: lists [], expected [3, 5] (FMI 2.0 section 2.2.8)"]
    );
}

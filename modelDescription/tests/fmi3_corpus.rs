//! The FMI 3.0 half of the conformance corpus (issue 16): every `modelDescription.xml` of the
//! Reference FMUs v0.0.41 under `fmi3/` reads and validates by FMI 3.0's rules without a
//! problem. Read from `../shared/fmi-corpus` beside the repository (or `$FMI_CORPUS`).

use std::path::PathBuf;

use model_description::fmi3_import::{Fmi3Description, Variable};
use model_description::{Description, Error, Interface};

fn corpus() -> PathBuf {
    std::env::var_os("FMI_CORPUS")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shared/fmi-corpus")
        })
}

fn fmi3(name: &str) -> String {
    let path = corpus()
        .join("reference-fmus-0.0.41/fmi3")
        .join(name)
        .join("modelDescription.xml");
    std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (set FMI_CORPUS)", path.display()))
}

const MODELS: [&str; 9] = [
    "BouncingBall",
    "Clocks",
    "Dahlquist",
    "Feedthrough",
    "Resource",
    "Roberts",
    "Stair",
    "StateSpace",
    "VanDerPol",
];

#[test]
fn the_corpus_holds_the_nine_fmi3_reference_fmus() {
    let folder = corpus().join("reference-fmus-0.0.41/fmi3");
    let mut names: Vec<String> = std::fs::read_dir(&folder)
        .unwrap_or_else(|e| panic!("{}: {e}", folder.display()))
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, MODELS);
}

#[test]
fn every_fmi3_reference_fmu_validates_without_a_problem() {
    for name in MODELS {
        let xml = fmi3(name);
        let md = Fmi3Description::from_xml(&xml).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(md.validation(None).problems, vec![], "{name}");
        match model_description::read(&xml).unwrap() {
            Description::Fmi3(read) => assert_eq!(*read, md, "{name}"),
            other => panic!("{name}: read as {other:?}"),
        }
    }
}

/// Every variable element of the file is read: fmi-schema 0.8 drops `<Enumeration>` variables
/// and refuses `nominal` on a Float64 (Roberts); the reader here keeps and reads both.
#[test]
fn every_variable_of_the_file_is_read() {
    for name in MODELS {
        let xml = fmi3(name);
        let body =
            &xml[xml.find("<ModelVariables>").unwrap()..xml.find("</ModelVariables>").unwrap()];
        let elements = body
            .lines()
            .filter(|l| {
                let t = l.trim_start();
                t.starts_with('<')
                    && !t.starts_with("</")
                    && !t.starts_with("<!--")
                    && ![
                        "<Start",
                        "<Dimension",
                        "<Alias",
                        "<Annotation",
                        "<Tool",
                        "<ModelVariables",
                    ]
                    .iter()
                    .any(|p| t.starts_with(p))
            })
            .count();
        let md = Fmi3Description::from_xml(&xml).unwrap();
        assert_eq!(md.model_variables.variables.len(), elements, "{name}");
    }
    let feedthrough = Fmi3Description::from_xml(&fmi3("Feedthrough")).unwrap();
    let Some(Variable::Enumeration(e)) = feedthrough.variable("Enumeration_input") else {
        panic!("Enumeration_input not read");
    };
    assert_eq!(
        (e.declared_type.as_str(), e.value_reference),
        ("Option", 33)
    );
    let roberts = Fmi3Description::from_xml(&fmi3("Roberts")).unwrap();
    assert!(
        roberts
            .model_variables
            .variables
            .iter()
            .any(|v| matches!(v, Variable::Float64(f) if f.nominal.is_some())),
        "Roberts' nominal values"
    );
}

#[test]
fn the_fmi2_reader_recognises_an_fmi3_file_and_the_dispatch_reads_it() {
    let xml = fmi3("VanDerPol");
    let error = model_description::ModelDescription::from_xml(&xml).unwrap_err();
    assert!(matches!(&error, Error::Fmi3(v) if v == "3.0"), "{error}");
    assert!(error.to_string().contains("FMI 3.0"), "{error}");
    let md = model_description::read(&xml).unwrap();
    assert_eq!(md.fmi_version(), "3.0");
    assert_eq!(
        md.model_identifier(Interface::CoSimulation),
        Some("VanDerPol")
    );
    assert!(md.validation(Some(Interface::CoSimulation)).is_clean());
}

//! Issue 10: the .ssp files that `pamsim ssp create` writes run in OMSimulator (3.0) unchanged.
//! OMSimulator cannot be installed here; each property it needs is checked in the written SSD:
//! identifier names with the human-readable name kept as description, OMSimulator's annotation on
//! the System, parameters in a system-level .ssv named `component.variable` (as OMSimulator's
//! own exports), and no String connector that is not connected.

use std::io::Read;
use std::path::Path;

use quick_xml::Reader;
use quick_xml::events::Event;

use ssp::{SspWriter, identifier};

use crate::support::{out_dir, test_fmu};

/// Every element of an XML text: (path of local names joined by `/`, attributes).
fn elements(xml: &str) -> Vec<(String, Vec<(String, String)>)> {
    let mut reader = Reader::from_str(xml);
    let mut path: Vec<String> = Vec::new();
    let mut found = Vec::new();
    loop {
        let (start, empty) = match reader.read_event().unwrap() {
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(_) => {
                path.pop();
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let attributes = start
            .attributes()
            .map(|a| {
                let a = a.unwrap();
                (
                    String::from_utf8_lossy(a.key.as_ref()).into_owned(),
                    a.unescape_value().unwrap().into_owned(),
                )
            })
            .collect();
        path.push(String::from_utf8_lossy(start.name().as_ref()).into_owned());
        found.push((path.join("/"), attributes));
        if empty {
            path.pop();
        }
    }
    found
}

fn attribute<'a>(attributes: &'a [(String, String)], name: &str) -> Option<&'a str> {
    attributes
        .iter()
        .find(|(k, _)| k == name)
        .map(|(_, v)| v.as_str())
}

fn entry(ssp: &Path, name: &str) -> String {
    let mut archive = zip::ZipArchive::new(std::fs::File::open(ssp).unwrap()).unwrap();
    let mut text = String::new();
    archive
        .by_name(name)
        .unwrap()
        .read_to_string(&mut text)
        .unwrap();
    text
}

fn written(name: &str, build: impl FnOnce(&mut SspWriter)) -> (String, String) {
    let path = out_dir().join(format!(
        "oms-{}-{}.ssp",
        identifier(name),
        std::process::id()
    ));
    let mut writer = SspWriter::new(name);
    build(&mut writer);
    writer.write(&path).unwrap();
    let has_parameters = zip::ZipArchive::new(std::fs::File::open(&path).unwrap())
        .unwrap()
        .file_names()
        .any(|n| n == "resources/parameters.ssv");
    let ssv = if has_parameters {
        entry(&path, "resources/parameters.ssv")
    } else {
        String::new()
    };
    (entry(&path, "SystemStructure.ssd"), ssv)
}

fn loop_of_integrator_and_gain(w: &mut SspWriter) {
    w.add_fmu("integrator", &test_fmu("integrator")).unwrap();
    w.add_fmu("gain", &test_fmu("gain")).unwrap();
    w.connect("integrator", "y", "gain", "u").unwrap();
    w.connect("gain", "y", "integrator", "u").unwrap();
    w.set_parameter("gain.k", "-1").unwrap();
    w.experiment.stop_time = Some(1.0);
    w.experiment.step_size = Some(0.1);
}

#[test]
fn names_are_identifiers_and_the_given_name_is_the_description() {
    assert_eq!(identifier("rehab-ilc"), "rehab_ilc");
    assert_eq!(identifier("2 dof"), "_2_dof");
    assert_eq!(identifier("rig_ilc"), "rig_ilc");
    let (ssd, _) = written("rehab-ilc", loop_of_integrator_and_gain);
    let all = elements(&ssd);
    let root = &all[0];
    assert_eq!(root.0, "ssd:SystemStructureDescription");
    assert_eq!(attribute(&root.1, "name"), Some("rehab_ilc"));
    assert_eq!(attribute(&root.1, "description"), Some("rehab-ilc"));
    let system = all
        .iter()
        .find(|(p, _)| p == "ssd:SystemStructureDescription/ssd:System")
        .unwrap();
    assert_eq!(attribute(&system.1, "name"), Some("rehab_ilc"));
    assert_eq!(attribute(&system.1, "description"), Some("rehab-ilc"));
    for (path, attributes) in &all {
        if path.ends_with("ssd:Component") {
            let name = attribute(attributes, "name").unwrap();
            assert_eq!(identifier(name), name);
        }
    }
    // An explicit description wins; a name that is an identifier stays as it is.
    let (ssd, _) = written("loop", |w| {
        loop_of_integrator_and_gain(w);
        w.description = Some("integrator and gain, x' = -x".into());
    });
    let root = &elements(&ssd)[0];
    assert_eq!(attribute(&root.1, "name"), Some("loop"));
    assert_eq!(
        attribute(&root.1, "description"),
        Some("integrator and gain, x' = -x")
    );
}

#[test]
fn a_component_name_that_is_no_identifier_is_refused_naming_it() {
    let mut writer = SspWriter::new("s");
    let message = writer
        .add_fmu("my-plant", &test_fmu("gain"))
        .unwrap_err()
        .to_string();
    assert!(message.contains("`my-plant`"), "{message}");
    assert!(message.contains("my_plant"), "{message}");
}

#[test]
fn the_system_carries_omsimulators_fixed_step_master_annotation() {
    let (ssd, _) = written("annotated", loop_of_integrator_and_gain);
    let all = elements(&ssd);
    assert_eq!(
        attribute(&all[0].1, "xmlns:oms"),
        Some("https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd")
    );
    let system = "ssd:SystemStructureDescription/ssd:System";
    let annotation = all
        .iter()
        .find(|(p, _)| *p == format!("{system}/ssd:Annotations/ssc:Annotation"))
        .expect("a System annotation");
    assert_eq!(attribute(&annotation.1, "type"), Some("org.openmodelica"));
    let master = all
        .iter()
        .find(|(p, _)| {
            *p == format!(
                "{system}/ssd:Annotations/ssc:Annotation/oms:Annotations/oms:SimulationInformation/oms:FixedStepMaster"
            )
        })
        .expect("oms:FixedStepMaster");
    assert_eq!(attribute(&master.1, "stepSize"), Some("0.1"));
    // SSP 1.0 order: the System's Annotations come after its Elements and Connections.
    let position = |suffix: &str| {
        all.iter()
            .position(|(p, _)| *p == format!("{system}/{suffix}"))
            .unwrap()
    };
    assert!(position("ssd:Connections") < position("ssd:Annotations"));
    assert!(position("ssd:Elements") < position("ssd:Connections"));
}

#[test]
fn parameters_are_bound_at_system_level_by_component_and_variable() {
    let (ssd, ssv) = written("bound", |w| {
        loop_of_integrator_and_gain(w);
        w.set_parameter("integrator.x0", "2").unwrap();
    });
    let all = elements(&ssd);
    let bindings: Vec<_> = all
        .iter()
        .filter(|(p, _)| p.ends_with("ssd:ParameterBinding"))
        .collect();
    assert_eq!(bindings.len(), 1);
    assert_eq!(
        bindings[0].0,
        "ssd:SystemStructureDescription/ssd:System/ssd:ParameterBindings/ssd:ParameterBinding"
    );
    assert_eq!(
        attribute(&bindings[0].1, "source"),
        Some("resources/parameters.ssv")
    );
    let values = elements(&ssv);
    assert_eq!(values[0].0, "ssv:ParameterSet");
    assert_eq!(attribute(&values[0].1, "version"), Some("1.0"));
    let names: Vec<&str> = values
        .iter()
        .filter(|(p, _)| p.ends_with("ssv:Parameter"))
        .map(|(_, a)| attribute(a, "name").unwrap())
        .collect();
    assert_eq!(names, ["gain.k", "integrator.x0"]);
    for (path, attributes) in values.iter().filter(|(p, _)| p.contains("ssv:Parameter/")) {
        let kind = path.rsplit('/').next().unwrap();
        assert!(
            ["ssv:Real", "ssv:Integer", "ssv:Boolean", "ssv:String"].contains(&kind),
            "{path}"
        );
        assert!(attribute(attributes, "value").is_some(), "{path}");
    }
}

#[test]
fn no_string_connector_unless_it_is_connected() {
    // feedthrough has a String input and output: unconnected, neither is declared.
    let (ssd, _) = written("strings", |w| {
        w.add_fmu("f", &test_fmu("feedthrough")).unwrap();
        w.add_fmu("g", &test_fmu("feedthrough")).unwrap();
        w.connect("f", "real_out", "g", "real_in").unwrap();
    });
    let connectors: Vec<String> = elements(&ssd)
        .into_iter()
        .filter(|(p, _)| p.ends_with("ssd:Connector"))
        .map(|(_, a)| attribute(&a, "name").unwrap().to_owned())
        .collect();
    assert!(connectors.contains(&"real_out".to_owned()));
    assert!(
        !connectors.iter().any(|c| c.starts_with("string_")),
        "{connectors:?}"
    );
    // Connected, a String output and input are declared (FMPy needs every connection's ends).
    let (ssd, _) = written("connected-strings", |w| {
        w.add_fmu("f", &test_fmu("feedthrough")).unwrap();
        w.add_fmu("g", &test_fmu("feedthrough")).unwrap();
        w.connect("f", "string_out", "g", "string_in").unwrap();
    });
    assert!(ssd.contains("name=\"string_out\" kind=\"output\""), "{ssd}");
    assert!(ssd.contains("name=\"string_in\" kind=\"input\""), "{ssd}");
}

/// The demo system from the project's own FMUs, when they are built: the controller's String
/// parameter `trajectory_file` is no connector, and the names are identifiers.
#[test]
fn the_demo_system_declares_no_string_connector() {
    let dist = Path::new(env!("CARGO_MANIFEST_DIR")).join("../dist");
    let (plant, controller) = (
        dist.join("pam_arm_plant.fmu"),
        dist.join("pam_arm_controller.fmu"),
    );
    if !plant.is_file() || !controller.is_file() {
        eprintln!("SKIPPED: dist/pam_arm_*.fmu not built (run scripts/build-fmus)");
        return;
    }
    let (ssd, ssv) = written("rehab-ilc", |w| {
        w.add_fmu("plant", &plant).unwrap();
        w.add_fmu("controller", &controller).unwrap();
        w.connect_by_name("controller", "plant").unwrap();
        w.set_parameter("controller.mode", "3").unwrap();
        w.experiment.step_size = Some(0.01);
    });
    assert!(!ssd.contains("trajectory_file"), "{ssd}");
    assert!(!ssd.contains("<ssc:String"), "{ssd}");
    assert!(ssd.contains("stepSize=\"0.01\""));
    assert!(ssv.contains("name=\"controller.mode\""));
    // An Enumeration parameter is written as ssv:Integer (FMPy converts with int()).
    assert!(ssv.contains("<ssv:Integer value=\"3\"/>"), "{ssv}");
}

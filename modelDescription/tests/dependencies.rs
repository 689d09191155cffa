//! ModelStructure dependencies (issue 10): the committed modelDescriptions of the three FMUs say
//! that no output depends on the current inputs (FMI 2.0: an output without `dependencies`
//! depends on every input, so tools saw algebraic loops between plant and controller), and the
//! validator refuses dependencies on variables that are not knowns. With Model Exchange (the
//! plant, issue 17) the continuous states are knowns too: its outputs depend on states, never on
//! inputs, and its state derivatives may read the inputs.

use model_description::{Causality, ModelDescription, ModelStructure, OutputDependencies};

fn golden(name: &str) -> ModelDescription {
    let path = format!("{}/{name}.xml", env!("CARGO_MANIFEST_DIR"));
    let xml = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    ModelDescription::from_xml(&xml).unwrap()
}

#[test]
fn every_output_of_the_three_fmus_depends_on_the_state_only() {
    for name in ["pam_arm_plant", "pam_arm_controller", "pam_arm_rig"] {
        let md = golden(name);
        let causality = |i: u32| md.model_variables[i as usize - 1].causality;
        let derivatives: Vec<u32> = md
            .model_structure
            .derivatives
            .iter()
            .map(|u| u.index)
            .collect();
        let is_state = |i: u32| {
            md.model_structure.derivatives.iter().any(|u| {
                match &md.model_variables[u.index as usize - 1].value {
                    model_description::VariableType::Real(r) => r.derivative == Some(i),
                    _ => false,
                }
            })
        };
        assert!(!md.model_structure.outputs.is_empty(), "{name}");
        for output in &md.model_structure.outputs {
            let on = output.dependencies.as_ref().expect("declared");
            assert!(
                on.iter()
                    .all(|&d| causality(d) != Causality::Input && is_state(d)),
                "{name}: output {} depends on {on:?}",
                md.model_variables[output.index as usize - 1].name
            );
            // Model Exchange with continuous states (the plant): every output lists them; the
            // controller (ME without states) and the rig (CS only): none.
            let with_states = md.model_exchange.is_some() && !derivatives.is_empty();
            assert_eq!(!on.is_empty(), with_states, "{name}");
        }
        assert!(!md.model_structure.initial_unknowns.is_empty(), "{name}");
        for unknown in &md.model_structure.initial_unknowns {
            let on = unknown.dependencies.as_ref().expect("declared");
            let derivative = derivatives.contains(&unknown.index);
            assert!(
                on.iter().all(|&d| causality(d) == Causality::Parameter
                    || (derivative && causality(d) == Causality::Input)),
                "{name}: initial unknown {} depends on a non-parameter: {on:?}",
                unknown.index
            );
        }
        assert_eq!(md.validate(), vec![], "{name}");
    }
}

#[test]
fn a_declared_feedthrough_is_listed_and_a_dependency_on_a_non_known_is_refused() {
    let mut md = golden("pam_arm_plant");
    let declared = OutputDependencies::StateOnly {
        feedthrough: vec![(
            "tip.x".into(),
            vec!["valve[2].u".into(), "valve[1].u".into()],
        )],
    };
    md.model_structure =
        ModelStructure::for_variables(&md.model_variables, &declared, md.model_exchange.is_some());
    let index = |name: &str| {
        md.model_variables
            .iter()
            .position(|v| v.name == name)
            .unwrap() as u32
            + 1
    };
    let tip = md
        .model_structure
        .outputs
        .iter()
        .find(|u| u.index == index("tip.x"))
        .unwrap();
    let inputs: Vec<u32> = (tip.dependencies.as_ref().unwrap().iter())
        .copied()
        .filter(|&d| md.model_variables[d as usize - 1].causality == Causality::Input)
        .collect();
    assert_eq!(inputs, vec![index("valve[1].u"), index("valve[2].u")]);
    assert_eq!(md.validate(), vec![]);
    // An output that "depends" on another output: not a known.
    md.model_structure.outputs[0].dependencies = Some(vec![index("tip.z")]);
    let problems = md.validate();
    assert_eq!(problems.len(), 1, "{problems:?}");
    assert!(problems[0].message.contains("tip.z"), "{}", problems[0]);
}

#[test]
#[should_panic(expected = "no Input")]
fn a_feedthrough_from_a_variable_that_is_no_input_is_a_mistake_of_the_table() {
    let md = golden("pam_arm_plant");
    let declared = OutputDependencies::StateOnly {
        feedthrough: vec![("tip.x".into(), vec!["tip.y".into()])],
    };
    ModelStructure::from_variables_with(&md.model_variables, &declared);
}

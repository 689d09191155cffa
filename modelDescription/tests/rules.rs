//! Each rule of the FMI 2.0 validator fires on a crafted description that breaks it, with
//! its severity and the section of the standard it names (issue 16, item 1).

use model_description::{Interface, ModelDescription, Problem, Severity};

mod common;

/// A valid ME + CS description: a state `x` with `der(x)`, an input, a tunable parameter, an
/// Integer output and an Enumeration.
const BASE: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="crafted" guid="{00000000-0000-0000-0000-000000000001}">
  <ModelExchange modelIdentifier="crafted"/>
  <CoSimulation modelIdentifier="crafted" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions><Unit name="m"><DisplayUnit name="mm" factor="1000"/></Unit></UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Mode"><Enumeration><Item name="off" value="1"/><Item name="on" value="2"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <LogCategories><Category name="logAll"/></LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01" tolerance="1e-6"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous"><Real/></ScalarVariable>
    <ScalarVariable name="x" valueReference="1" causality="output" variability="continuous" initial="exact"><Real unit="m" displayUnit="mm" start="1"/></ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="2" causality="local" variability="continuous"><Real derivative="2"/></ScalarVariable>
    <ScalarVariable name="u" valueReference="3" causality="input" variability="continuous"><Real start="0" min="-1" max="1"/></ScalarVariable>
    <ScalarVariable name="k" valueReference="4" causality="parameter" variability="tunable"><Real start="2"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="0" causality="output" variability="discrete"><Integer/></ScalarVariable>
    <ScalarVariable name="mode" valueReference="1" causality="parameter" variability="fixed"><Enumeration declaredType="Mode" start="1"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="2" dependencies=""/><Unknown index="6" dependencies="2"/></Outputs>
    <Derivatives><Unknown index="3" dependencies="2 4 5"/></Derivatives>
    <InitialUnknowns><Unknown index="3" dependencies="2 4 5"/><Unknown index="6" dependencies="2"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>"#;

fn problems(xml: &str, mode: Option<Interface>) -> Vec<Problem> {
    let md = ModelDescription::from_xml(xml).unwrap_or_else(|e| panic!("{e}\n{xml}"));
    md.validation(mode).problems
}

#[test]
fn the_base_description_is_valid_for_either_mode() {
    for mode in [
        None,
        Some(Interface::ModelExchange),
        Some(Interface::CoSimulation),
    ] {
        assert_eq!(problems(BASE, mode), vec![], "{mode:?}");
    }
}

/// (what to replace, with what, severity, section, a part of the message).
const CASES: &[common::Case] = &[
    (
        r#"<ModelExchange modelIdentifier="crafted"/>
  <CoSimulation modelIdentifier="crafted" canHandleVariableCommunicationStepSize="true"/>"#,
        "",
        Severity::Error,
        "2.2.1",
        "neither ModelExchange nor CoSimulation",
    ),
    (
        r#"guid="{00000000-0000-0000-0000-000000000001}""#,
        r#"guid="""#,
        Severity::Warning,
        "2.2.1",
        "guid is empty",
    ),
    (
        r#"<ModelExchange modelIdentifier="crafted"/>"#,
        r#"<ModelExchange modelIdentifier="../crafted"/>"#,
        Severity::Error,
        "3.3.1",
        "cannot name the binary",
    ),
    (
        r#"<CoSimulation modelIdentifier="crafted""#,
        r#"<CoSimulation modelIdentifier="crafted-1""#,
        Severity::Warning,
        "4.3.1",
        "not a valid C identifier",
    ),
    (
        r#"<Unit name="m">"#,
        r#"<Unit name="s"/><Unit name="s"/><Unit name="m">"#,
        Severity::Warning,
        "2.2.2",
        "unit names are not unique",
    ),
    (
        r#"unit="m" displayUnit="mm""#,
        r#"unit="km""#,
        Severity::Warning,
        "2.2.2",
        "unit \"km\" is not in UnitDefinitions",
    ),
    (
        r#"displayUnit="mm""#,
        r#"displayUnit="cm""#,
        Severity::Warning,
        "2.2.2",
        "displayUnit \"cm\" is not defined for unit \"m\"",
    ),
    (
        r#"<Item name="on" value="2"/>"#,
        r#"<Item name="on" value="1"/>"#,
        Severity::Warning,
        "2.2.3",
        "not unique",
    ),
    (
        r#"<Enumeration declaredType="Mode" start="1"/>"#,
        r#"<Enumeration declaredType="Mood" start="1"/>"#,
        Severity::Warning,
        "2.2.3",
        "declaredType \"Mood\" is not defined",
    ),
    (
        r#"<Category name="logAll"/>"#,
        r#"<Category name="logAll"/><Category name="logAll"/>"#,
        Severity::Warning,
        "2.2.4",
        "category names are not unique",
    ),
    (
        r#"stepSize="0.01""#,
        r#"stepSize="0""#,
        Severity::Warning,
        "2.2.5",
        "stepSize 0 is not a positive number",
    ),
    (
        r#"stopTime="1""#,
        r#"stopTime="-1""#,
        Severity::Warning,
        "2.2.5",
        "stopTime -1 is before startTime 0",
    ),
    (
        r#"name="k""#,
        r#"name="u""#,
        Severity::Warning,
        "2.2.7",
        "name is not unique",
    ),
    (
        r#"name="k" valueReference="4" causality="parameter" variability="tunable""#,
        r#"name="k" valueReference="4" causality="parameter" variability="continuous""#,
        Severity::Warning,
        "2.2.7",
        "causality Parameter with variability Continuous is not allowed",
    ),
    (
        r#"variability="discrete"><Integer/>"#,
        r#"variability="continuous"><Integer/>"#,
        Severity::Warning,
        "2.2.7",
        "only Real variables can be continuous",
    ),
    (
        r#"causality="input" variability="continuous">"#,
        r#"causality="input" variability="continuous" initial="exact">"#,
        Severity::Warning,
        "2.2.7",
        "initial is not allowed for inputs",
    ),
    (
        r#"variability="tunable"><Real start="2"/>"#,
        r#"variability="tunable" initial="approx"><Real start="2"/>"#,
        Severity::Warning,
        "2.2.7",
        "a parameter must have initial=\"exact\"",
    ),
    (
        r#"<Real start="0" min="-1" max="1"/>"#,
        r#"<Real min="-1" max="1"/>"#,
        Severity::Warning,
        "2.2.7",
        "start value is required",
    ),
    (
        r#"<Real derivative="2"/>"#,
        r#"<Real derivative="2" start="0"/>"#,
        Severity::Warning,
        "2.2.7",
        "start value is not allowed with initial=\"calculated\"",
    ),
    (
        r#"<Real start="0" min="-1" max="1"/>"#,
        r#"<Real start="3" min="-1" max="1"/>"#,
        Severity::Warning,
        "2.2.7",
        "start 3 is outside",
    ),
    (
        r#"<Real start="0" min="-1" max="1"/>"#,
        r#"<Real start="0" min="1" max="-1"/>"#,
        Severity::Warning,
        "2.2.7",
        "min 1 is greater than max -1",
    ),
    (
        r#"declaredType="Mode" start="1""#,
        r#"declaredType="Mode" start="7""#,
        Severity::Warning,
        "2.2.7",
        "start 7 is not an item of \"Mode\"",
    ),
    (
        r#"<Real derivative="2"/>"#,
        r#"<Real derivative="9"/>"#,
        Severity::Error,
        "2.2.7",
        "derivative 9 is outside 1..=7",
    ),
    (
        r#"name="n" valueReference="0""#,
        r#"name="n" valueReference="1""#,
        Severity::Warning,
        "2.2.7",
        "Integer and Enumeration aliased",
    ),
    (
        r#"<Outputs><Unknown index="2" dependencies=""/>"#,
        r#"<Outputs><Unknown index="8" dependencies=""/>"#,
        Severity::Error,
        "2.2.8",
        "index 8 is outside 1..=7",
    ),
    (
        r#"<Unknown index="6" dependencies="2"/></Outputs>"#,
        r#"</Outputs>"#,
        Severity::Warning,
        "2.2.8",
        "Outputs: lists [2], expected [2, 6]",
    ),
    (
        r#"<InitialUnknowns><Unknown index="3" dependencies="2 4 5"/>"#,
        r#"<InitialUnknowns>"#,
        Severity::Warning,
        "2.2.8",
        "InitialUnknowns: lists [6], expected [3, 6]",
    ),
    (
        r#"<Unknown index="6" dependencies="2"/></InitialUnknowns>"#,
        r#"<Unknown index="6" dependencies="9"/></InitialUnknowns>"#,
        Severity::Error,
        "2.2.8",
        "dependency index 9 is outside 1..=7",
    ),
    (
        r#"<Unknown index="6" dependencies="2"/></Outputs>"#,
        r#"<Unknown index="6" dependencies="3"/></Outputs>"#,
        Severity::Warning,
        "2.2.8",
        "unknown 6 depends on 3 (\"der(x)\"), which is not a known",
    ),
    (
        r#"<Derivatives><Unknown index="3" dependencies="2 4 5"/>"#,
        r#"<Derivatives><Unknown index="3" dependencies="5 4 2"/>"#,
        Severity::Warning,
        "2.2.8",
        "are not in ascending order",
    ),
    (
        r#"<Derivatives><Unknown index="3" dependencies="2 4 5"/></Derivatives>"#,
        r#"<Derivatives><Unknown index="4" dependencies="2"/></Derivatives>"#,
        Severity::Error,
        "2.2.8",
        "index 4 (\"u\") is no state derivative",
    ),
];

#[test]
fn every_rule_fires_with_its_severity_and_section() {
    common::every_case_fires(BASE, CASES, "FMI 2.0", |xml| problems(xml, None));
}

#[test]
fn the_interface_asked_for_must_be_there() {
    let me_only = BASE.replacen(
        r#"<CoSimulation modelIdentifier="crafted" canHandleVariableCommunicationStepSize="true"/>"#,
        "",
        1,
    );
    assert_eq!(problems(&me_only, Some(Interface::ModelExchange)), vec![]);
    let found = problems(&me_only, Some(Interface::CoSimulation));
    assert_eq!(found.len(), 1, "{found:?}");
    assert_eq!(found[0].severity, Severity::Error);
    assert_eq!(
        found[0].to_string(),
        "fmiModelDescription: no CoSimulation element: the FMU does not implement Co-Simulation \
         (FMI 2.0 section 2.2.1)"
    );
    let found = problems(BASE, Some(Interface::ScheduledExecution));
    assert!(found[0].message.contains("FMI 3.0"), "{found:?}");
}

/// A `<Derivatives>` the importer cannot map onto the states stops a Model Exchange run only.
#[test]
fn a_broken_model_exchange_structure_is_an_error_for_model_exchange_only() {
    let broken = BASE.replacen(
        r#"<Derivatives><Unknown index="3" dependencies="2 4 5"/></Derivatives>"#,
        r#"<Derivatives><Unknown index="6" dependencies="2"/></Derivatives>"#,
        1,
    );
    let severity = |mode| {
        let found = problems(&broken, mode);
        let hit = found
            .iter()
            .find(|p| p.message.contains("is not a Real variable"));
        hit.unwrap_or_else(|| panic!("{found:?}")).severity
    };
    assert_eq!(severity(Some(Interface::ModelExchange)), Severity::Error);
    assert_eq!(severity(None), Severity::Error);
    assert_eq!(severity(Some(Interface::CoSimulation)), Severity::Warning);
}

#[test]
fn strict_refuses_on_warnings_too() {
    let md = ModelDescription::from_xml(&BASE.replacen(r#"name="k""#, r#"name="u""#, 1)).unwrap();
    let validation = md.validation(Some(Interface::CoSimulation));
    assert!(!validation.is_clean());
    assert_eq!(validation.errors().count(), 0);
    assert_eq!(validation.warnings().count(), 1);
    assert!(!validation.refuses(false));
    assert!(validation.refuses(true));
    assert_eq!(validation.refusals(true).count(), 1);
    assert_eq!(md.validate(), validation.problems);
    let clean = ModelDescription::from_xml(BASE).unwrap().validation(None);
    assert!(clean.is_clean() && !clean.refuses(true));
}

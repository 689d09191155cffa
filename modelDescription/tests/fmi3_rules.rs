//! Each rule of the FMI 3.0 validator fires on a crafted description that breaks it, with its
//! severity and the section of FMI 3.0 it names (issue 16, items 1 and 4).

use model_description::fmi3_import::Fmi3Description;
use model_description::{Description, Error, Interface, Problem, Severity};

mod common;

/// A valid ME + CS description: time, a state `x` (vr 1) with `der(x)` (2), an input `u` (3), a
/// tunable parameter `k` (4), a structural parameter `n` (5) sizing the array `a` (6), an Int32
/// output (7), an Enumeration (8) and an event indicator (9).
const BASE: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="crafted" instantiationToken="{00000000-0000-0000-0000-000000000003}">
  <ModelExchange modelIdentifier="crafted" canGetAndSetFMUState="true" canSerializeFMUState="true"/>
  <CoSimulation modelIdentifier="crafted" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions><Unit name="m"><BaseUnit m="1"/><DisplayUnit name="mm" factor="1000"/></Unit><Unit name="V"><BaseUnit kg="1" m="2" s="-3" A="-1"/></Unit></UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Position" unit="m"/>
    <EnumerationType name="Mode"><Item name="off" value="1"/><Item name="on" value="2"/></EnumerationType>
  </TypeDefinitions>
  <LogCategories><Category name="logAll"/></LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="x" valueReference="1" causality="output" initial="exact" start="1" declaredType="Position" displayUnit="mm" nominal="2"/>
    <Float64 name="der(x)" valueReference="2" derivative="1"/>
    <Float64 name="u" valueReference="3" causality="input" start="0" min="-1" max="1" unit="V"/>
    <Float64 name="k" valueReference="4" causality="parameter" variability="tunable" start="2"/>
    <UInt64 name="n" valueReference="5" causality="structuralParameter" variability="fixed" start="3" min="1"/>
    <Float64 name="a" valueReference="6" causality="parameter" variability="fixed" start="1 2 3"><Dimension valueReference="5"/></Float64>
    <Int32 name="count" valueReference="7" causality="output"/>
    <Enumeration name="mode" valueReference="8" declaredType="Mode" causality="parameter" variability="fixed" start="1"/>
    <Float64 name="z" valueReference="9"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="7" dependencies="1 3" dependenciesKind="dependent dependent"/>
    <ContinuousStateDerivative valueReference="2" dependencies="1 3 4" dependenciesKind="dependent constant tunable"/>
    <InitialUnknown valueReference="2" dependencies="1 3 4"/>
    <InitialUnknown valueReference="7" dependencies="1 3"/>
    <EventIndicator valueReference="9" dependencies="1"/>
  </ModelStructure>
</fmiModelDescription>"#;

fn problems(xml: &str, mode: Option<Interface>) -> Vec<Problem> {
    let md = Fmi3Description::from_xml(xml).unwrap_or_else(|e| panic!("{e}\n{xml}"));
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
    let md = Fmi3Description::from_xml(BASE).unwrap();
    assert_eq!(md.model_variables.variables.len(), 10);
    let volt = &md.unit_definitions.as_ref().unwrap().units[1];
    assert_eq!(volt.base_unit.as_ref().unwrap().ampere, Some(-1));
}

/// (what to replace, with what, severity, section, a part of the message).
const CASES: &[common::Case] = &[
    (
        r#"<ModelExchange modelIdentifier="crafted" canGetAndSetFMUState="true" canSerializeFMUState="true"/>
  <CoSimulation modelIdentifier="crafted" canHandleVariableCommunicationStepSize="true"/>"#,
        "",
        Severity::Error,
        "2.4.1",
        "the FMU implements no interface",
    ),
    (
        r#"instantiationToken="{00000000-0000-0000-0000-000000000003}""#,
        r#"instantiationToken="""#,
        Severity::Warning,
        "2.4.1",
        "instantiationToken is empty",
    ),
    (
        r#"<CoSimulation modelIdentifier="crafted""#,
        r#"<CoSimulation modelIdentifier="a/b""#,
        Severity::Error,
        "2.4.2",
        "cannot name the binary",
    ),
    (
        r#"<CoSimulation modelIdentifier="crafted""#,
        r#"<CoSimulation modelIdentifier="crafted.x""#,
        Severity::Warning,
        "2.4.2",
        "not a valid C identifier",
    ),
    (
        r#"canGetAndSetFMUState="true" canSerializeFMUState="true""#,
        r#"canSerializeFMUState="true""#,
        Severity::Warning,
        "2.4.2",
        "canGetAndSetFMUState must be true",
    ),
    (
        r#"<Unit name="V">"#,
        r#"<Unit name="m">"#,
        Severity::Warning,
        "2.4.3",
        "unit names are not unique",
    ),
    (
        r#"unit="V""#,
        r#"unit="W""#,
        Severity::Warning,
        "2.4.3",
        "unit \"W\" is not in UnitDefinitions",
    ),
    (
        r#"displayUnit="mm""#,
        r#"displayUnit="km""#,
        Severity::Warning,
        "2.4.3",
        "displayUnit \"km\" is not defined for unit \"m\"",
    ),
    (
        r#"<DisplayUnit name="mm" factor="1000"/>"#,
        r#"<DisplayUnit name="mm" factor="1000" offset="1" inverse="true"/>"#,
        Severity::Warning,
        "2.4.3",
        "inverse is only allowed with offset 0",
    ),
    (
        r#"<Item name="on" value="2"/>"#,
        r#"<Item name="off" value="2"/>"#,
        Severity::Warning,
        "2.4.4",
        "not unique",
    ),
    (
        r#"declaredType="Position""#,
        r#"declaredType="Place""#,
        Severity::Warning,
        "2.4.4",
        "declaredType \"Place\" is not defined",
    ),
    (
        r#"declaredType="Mode" causality"#,
        r#"declaredType="Position" causality"#,
        Severity::Warning,
        "2.4.4",
        "is a Float64 type, the variable a Enumeration",
    ),
    (
        r#"<Float64Type name="Position" unit="m"/>"#,
        r#"<Float64Type name="Position" unit="m"/><Float64Type name="k"/>"#,
        Severity::Warning,
        "2.4.4",
        "a type cannot have the name of a variable",
    ),
    (
        r#"<Category name="logAll"/>"#,
        r#"<Category name="logAll"/><Category name="logAll"/>"#,
        Severity::Warning,
        "2.4.5",
        "category names are not unique",
    ),
    (
        r#"stepSize="0.01""#,
        r#"stepSize="-1""#,
        Severity::Warning,
        "2.4.6",
        "stepSize -1 is not a positive number",
    ),
    (
        r#"name="k" valueReference="4""#,
        r#"name="k" valueReference="3""#,
        Severity::Warning,
        "2.4.7",
        "valueReference 3 is also that of \"u\": value references are unique",
    ),
    (
        r#"name="count" valueReference="7""#,
        r#"name="count" valueReference="3""#,
        Severity::Error,
        "2.4.7",
        "the C API cannot tell them apart",
    ),
    (
        r#"name="k""#,
        r#"name="u""#,
        Severity::Warning,
        "2.4.7",
        "name \"u\" is not unique",
    ),
    (
        r#"<Float64 name="z" valueReference="9"/>"#,
        r#"<Float64 name="z" valueReference="9"><Alias name="x"/></Float64>"#,
        Severity::Warning,
        "2.4.7",
        "name \"x\" is not unique (variables and aliases)",
    ),
    (
        r#"<Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>"#,
        "",
        Severity::Warning,
        "2.4.7",
        "0 variables have causality independent",
    ),
    (
        r#"name="time" valueReference="0" causality="independent" variability="continuous""#,
        r#"name="time" valueReference="0" causality="independent" variability="continuous" start="0""#,
        Severity::Warning,
        "2.4.7",
        "the independent variable has neither start nor initial",
    ),
    (
        r#"causality="parameter" variability="tunable""#,
        r#"causality="parameter" variability="discrete""#,
        Severity::Warning,
        "2.4.7",
        "causality parameter with variability Discrete is not allowed",
    ),
    (
        r#"<Int32 name="count" valueReference="7" causality="output"/>"#,
        r#"<Int32 name="count" valueReference="7" causality="output" variability="continuous"/>"#,
        Severity::Warning,
        "2.4.7",
        "only Float32 and Float64 variables can be continuous",
    ),
    (
        r#"causality="parameter" variability="tunable" start="2""#,
        r#"causality="parameter" variability="tunable" start="2" initial="approx""#,
        Severity::Warning,
        "2.4.7",
        "a parameter must have initial=\"exact\"",
    ),
    (
        r#"causality="input" start="0""#,
        r#"causality="input""#,
        Severity::Warning,
        "2.4.7",
        "start value is required",
    ),
    (
        r#"<Float64 name="der(x)" valueReference="2" derivative="1"/>"#,
        r#"<Float64 name="der(x)" valueReference="2" derivative="1" start="0"/>"#,
        Severity::Warning,
        "2.4.7",
        "start value is not allowed with initial=\"calculated\"",
    ),
    (
        r#"causality="input" start="0" min="-1""#,
        r#"causality="input" start="2" min="-1""#,
        Severity::Warning,
        "2.4.7",
        "start 2 is outside",
    ),
    (
        r#"start="0" min="-1" max="1""#,
        r#"start="0" min="1" max="-1""#,
        Severity::Warning,
        "2.4.7",
        "min 1 is greater than max -1",
    ),
    (
        r#"derivative="1"/>"#,
        r#"derivative="42"/>"#,
        Severity::Error,
        "2.4.7",
        "derivative 42 is no variable's value reference",
    ),
    (
        r#"<Dimension valueReference="5"/>"#,
        r#"<Dimension valueReference="55"/>"#,
        Severity::Error,
        "2.4.7",
        "Dimension names 55, no variable's value reference",
    ),
    (
        r#"<Dimension valueReference="5"/>"#,
        r#"<Dimension valueReference="7"/>"#,
        Severity::Error,
        "2.4.7",
        "a size is a UInt64",
    ),
    (
        r#"causality="structuralParameter" variability="fixed" start="3""#,
        r#"causality="parameter" variability="fixed" start="3""#,
        Severity::Warning,
        "2.4.7",
        "neither a structural parameter nor a constant",
    ),
    (
        r#"causality="structuralParameter" variability="fixed" start="3""#,
        r#"causality="structuralParameter" variability="fixed" start="0""#,
        Severity::Warning,
        "2.4.7",
        "whose start is not larger than 0",
    ),
    (
        r#"start="1 2 3"><Dimension"#,
        r#"start="1 2"><Dimension"#,
        Severity::Warning,
        "2.4.7",
        "2 start values for an array of",
    ),
    (
        r#"start="1 2 3"><Dimension valueReference="5"/>"#,
        r#"start="1 2"><Dimension start="3"/>"#,
        Severity::Warning,
        "2.4.7",
        "2 start values for an array of 3 elements",
    ),
    (
        r#"<UInt64 name="n" valueReference="5" causality="structuralParameter" variability="fixed" start="3" min="1"/>"#,
        r#"<UInt64 name="n" valueReference="5" causality="structuralParameter" variability="fixed" start="3" min="1"><Dimension start="2"/></UInt64>"#,
        Severity::Warning,
        "2.4.7",
        "a structural parameter cannot have a Dimension",
    ),
    (
        r#"<Int32 name="count" valueReference="7" causality="output"/>"#,
        r#"<Int32 name="count" valueReference="7" causality="output" clocks="77"/>"#,
        Severity::Error,
        "2.4.7",
        "clocks names 77, no variable's value reference",
    ),
    (
        r#"<Int32 name="count" valueReference="7" causality="output"/>"#,
        r#"<Int32 name="count" valueReference="7" causality="output" clocks="3"/>"#,
        Severity::Warning,
        "2.4.7",
        "which is no Clock",
    ),
    (
        r#"<Int32 name="count" valueReference="7" causality="output"/>"#,
        r#"<Int32 name="count" valueReference="7" causality="output" previous="3"/>"#,
        Severity::Warning,
        "2.4.7",
        "only a discrete clocked variable may have previous",
    ),
    (
        r#"<Output valueReference="1" dependencies=""/>"#,
        r#"<Output valueReference="1" dependencies=""/><Output valueReference="66"/>"#,
        Severity::Error,
        "2.4.8",
        "valueReference 66 is no variable's",
    ),
    (
        r#"<Output valueReference="1" dependencies=""/>"#,
        "",
        Severity::Warning,
        "2.4.8",
        "Output: lists [7], expected [1, 7]",
    ),
    (
        r#"<InitialUnknown valueReference="2" dependencies="1 3 4"/>"#,
        "",
        Severity::Warning,
        "2.4.8",
        "InitialUnknown: lists [7], expected [2, 7]",
    ),
    (
        r#"<InitialUnknown valueReference="7" dependencies="1 3"/>"#,
        r#"<InitialUnknown valueReference="7" dependencies="1 3"/><InitialUnknown valueReference="7"/>"#,
        Severity::Warning,
        "2.4.8",
        "lists a value reference twice",
    ),
    (
        r#"<ContinuousStateDerivative valueReference="2""#,
        r#"<ContinuousStateDerivative valueReference="9""#,
        Severity::Error,
        "2.4.8",
        "valueReference 9 (\"z\") is no state derivative",
    ),
    (
        r#"<ContinuousStateDerivative valueReference="2""#,
        r#"<ContinuousStateDerivative valueReference="7""#,
        Severity::Error,
        "2.4.8",
        "valueReference 7 (\"count\") is no continuous float",
    ),
    (
        r#"<EventIndicator valueReference="9""#,
        r#"<EventIndicator valueReference="7""#,
        Severity::Error,
        "2.4.8",
        "is no continuous Float32 or Float64",
    ),
    (
        r#"<Output valueReference="7" dependencies="1 3" dependenciesKind="dependent dependent"/>"#,
        r#"<Output valueReference="7" dependencies="1 3" dependenciesKind="dependent"/>"#,
        Severity::Warning,
        "2.4.8",
        "dependenciesKind needs dependencies, one kind each",
    ),
    (
        r#"<InitialUnknown valueReference="7" dependencies="1 3"/>"#,
        r#"<InitialUnknown valueReference="7" dependencies="1 3" dependenciesKind="fixed constant"/>"#,
        Severity::Warning,
        "2.4.8",
        "is not for InitialUnknown",
    ),
    (
        r#"<Output valueReference="7" dependencies="1 3" dependenciesKind="dependent dependent"/>"#,
        r#"<Output valueReference="7" dependencies="1 2" dependenciesKind="dependent dependent"/>"#,
        Severity::Warning,
        "2.4.8",
        "unknown 7 depends on 2 (\"der(x)\"), which is not a known",
    ),
    (
        r#"<InitialUnknown valueReference="7" dependencies="1 3"/>"#,
        r#"<InitialUnknown valueReference="7" dependencies="2 3"/>"#,
        Severity::Warning,
        "2.4.8",
        "unknown 7 depends on 2 (\"der(x)\"), which is not a known",
    ),
    (
        r#"<InitialUnknown valueReference="7" dependencies="1 3"/>"#,
        r#"<InitialUnknown valueReference="7" dependencies="1 99"/>"#,
        Severity::Error,
        "2.4.8",
        "dependency 99 is no variable's value reference",
    ),
];

#[test]
fn every_rule_fires_with_its_severity_and_section() {
    common::every_case_fires(BASE, CASES, "FMI 3.0", |xml| problems(xml, None));
}

#[test]
fn the_interface_asked_for_must_be_there_and_me_structure_matters_for_me_only() {
    let cs_only = BASE.replacen(
        r#"<ModelExchange modelIdentifier="crafted" canGetAndSetFMUState="true" canSerializeFMUState="true"/>"#,
        "",
        1,
    );
    let found = problems(&cs_only, Some(Interface::ModelExchange));
    assert_eq!(found.len(), 1, "{found:?}");
    assert_eq!(
        found[0].to_string(),
        "fmiModelDescription: no ModelExchange element: the FMU does not implement the interface \
         asked for (FMI 3.0 section 2.4.1)"
    );
    let found = problems(&cs_only, Some(Interface::ScheduledExecution));
    assert!(
        found[0].is_error() && found[0].message.contains("ScheduledExecution"),
        "{found:?}"
    );
    let broken = BASE.replacen(
        r#"<EventIndicator valueReference="9""#,
        r#"<EventIndicator valueReference="7""#,
        1,
    );
    let severity = |mode| {
        let found = problems(&broken, mode);
        found
            .iter()
            .find(|p| p.message.contains("no continuous Float32"))
            .unwrap()
            .severity
    };
    assert_eq!(severity(Some(Interface::ModelExchange)), Severity::Error);
    assert_eq!(severity(Some(Interface::CoSimulation)), Severity::Warning);
}

#[test]
fn the_reader_refuses_what_it_cannot_read_and_names_the_version() {
    let fmi1 = BASE.replacen(r#"fmiVersion="3.0""#, r#"fmiVersion="1.0""#, 1);
    let error = model_description::read(&fmi1).unwrap_err();
    assert!(matches!(error, Error::Fmi1(_)), "{error}");
    assert!(
        error.to_string().starts_with("FMI 1.0 is not supported"),
        "{error}"
    );
    // An unknown variable element is refused, not dropped.
    let unknown = BASE.replacen("<Int32 name=", "<Int128 name=", 1).replacen(
        r#"causality="output"/>"#,
        r#"causality="output"></Int128>"#,
        1,
    );
    assert!(matches!(
        model_description::read(&unknown),
        Err(Error::Parse(_))
    ));
    // Unknown root attributes and elements (vendor additions) are skipped.
    let vendor = BASE
        .replacen(
            "<fmiModelDescription ",
            r#"<fmiModelDescription xmlns:v="urn:v" v:extra="1" "#,
            1,
        )
        .replacen(
            "<ModelStructure>",
            "<VendorAnnotations><Tool name=\"t\"><x/></Tool></VendorAnnotations><ModelStructure>",
            1,
        );
    match model_description::read(&vendor) {
        Ok(Description::Fmi3(md)) => assert_eq!(md.model_variables.variables.len(), 10),
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        Fmi3Description::from_xml(&BASE.replacen(r#"fmiVersion="3.0""#, r#"fmiVersion="2.0""#, 1)),
        Err(Error::Version(v)) if v == "2.0"
    ));
}

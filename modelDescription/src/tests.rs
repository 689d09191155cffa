use super::*;

fn sample() -> ModelDescription {
    let variables = vec![
        ScalarVariable {
            name: "time".into(),
            value_reference: 0,
            description: None,
            causality: Causality::Independent,
            variability: Variability::Continuous,
            initial: None,
            value: VariableType::Real(RealType {
                unit: Some("s".into()),
                ..Default::default()
            }),
        },
        ScalarVariable {
            name: "valve[1].u".into(),
            value_reference: 1,
            description: Some("valve command & <voltage>".into()),
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            value: VariableType::Real(RealType {
                unit: Some("V".into()),
                min: Some(0.0),
                max: Some(10.0),
                start: Some(5.0),
                ..Default::default()
            }),
        },
        ScalarVariable {
            name: "joint[1].angle".into(),
            value_reference: 2,
            description: None,
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: None,
            value: VariableType::Real(RealType {
                unit: Some("rad".into()),
                display_unit: Some("deg".into()),
                ..Default::default()
            }),
        },
        ScalarVariable {
            name: "mode".into(),
            value_reference: 0,
            description: None,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: None,
            value: VariableType::Enumeration(EnumerationType {
                declared_type: "Mode".into(),
                start: Some(3),
                ..Default::default()
            }),
        },
        ScalarVariable {
            name: "trial".into(),
            value_reference: 1,
            description: None,
            causality: Causality::Output,
            variability: Variability::Discrete,
            initial: Some(Initial::Exact),
            value: VariableType::Integer(IntegerType {
                start: Some(1),
                ..Default::default()
            }),
        },
        ScalarVariable {
            name: "hysteresis".into(),
            value_reference: 0,
            description: None,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: None,
            value: VariableType::Boolean(BooleanType {
                start: Some(true),
                ..Default::default()
            }),
        },
        ScalarVariable {
            name: "trajectory_file".into(),
            value_reference: 0,
            description: None,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: None,
            value: VariableType::String(StringType {
                start: Some(String::new()),
                ..Default::default()
            }),
        },
    ];
    let mut md = ModelDescription {
        fmi_version: "2.0".into(),
        model_name: "sample".into(),
        guid: String::new(),
        description: Some("A sample".into()),
        author: None,
        version: Some("0.1.0".into()),
        generation_tool: Some("model-description tests".into()),
        variable_naming_convention: Some("structured".into()),
        number_of_event_indicators: Some(0),
        model_exchange: None,
        co_simulation: Some(CoSimulation {
            model_identifier: "sample".into(),
            can_handle_variable_communication_step_size: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            ..Default::default()
        }),
        unit_definitions: vec![
            Unit {
                name: "s".into(),
                base_unit: Some(BaseUnit {
                    s: Some(1),
                    ..Default::default()
                }),
                display_units: vec![],
            },
            Unit {
                name: "V".into(),
                base_unit: Some(BaseUnit {
                    kg: Some(1),
                    m: Some(2),
                    s: Some(-3),
                    ampere: Some(-1),
                    ..Default::default()
                }),
                display_units: vec![],
            },
            Unit {
                name: "rad".into(),
                base_unit: Some(BaseUnit {
                    rad: Some(1),
                    ..Default::default()
                }),
                display_units: vec![DisplayUnit {
                    name: "deg".into(),
                    factor: Some(180.0 / std::f64::consts::PI),
                    offset: None,
                }],
            },
        ],
        type_definitions: vec![SimpleType {
            name: "Mode".into(),
            description: None,
            kind: SimpleTypeKind::Enumeration(EnumerationTypeDefinition {
                quantity: None,
                items: vec![
                    EnumerationItem {
                        name: "pid".into(),
                        value: 1,
                        description: Some("PID".into()),
                    },
                    EnumerationItem {
                        name: "lms_pid".into(),
                        value: 2,
                        description: None,
                    },
                    EnumerationItem {
                        name: "ilc".into(),
                        value: 3,
                        description: None,
                    },
                ],
            }),
        }],
        log_categories: vec![Category {
            name: "logEvents".into(),
            description: Some("events".into()),
        }],
        default_experiment: Some(DefaultExperiment {
            start_time: Some(0.0),
            stop_time: Some(30.0),
            tolerance: None,
            step_size: Some(0.01),
        }),
        model_variables: variables,
        model_structure: ModelStructure::default(),
    };
    md.compute_model_structure();
    md.guid = guid_for("sample", &md);
    md
}

#[test]
fn writes_and_reads_back_the_same_description() {
    let md = sample();
    let xml = md.to_xml();
    assert!(
        xml.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>"),
        "{xml}"
    );
    assert!(xml.contains("valve command &amp; &lt;voltage&gt;"), "{xml}");
    let back = ModelDescription::from_xml(&xml).expect("reads back");
    assert_eq!(back, md);
    assert!(md.validate().is_empty(), "{:?}", md.validate());
}

#[test]
fn model_structure_follows_the_standard() {
    let md = sample();
    let outputs: Vec<u32> = md.model_structure.outputs.iter().map(|u| u.index).collect();
    assert_eq!(outputs, vec![3, 5]);
    // joint[1].angle is calculated by default; trial declares initial="exact", so it is no initial unknown.
    let initial: Vec<u32> = md
        .model_structure
        .initial_unknowns
        .iter()
        .map(|u| u.index)
        .collect();
    assert_eq!(initial, vec![3]);
}

#[test]
fn guid_changes_with_the_interface() {
    let md = sample();
    let mut changed = md.clone();
    if let VariableType::Real(r) = &mut changed.model_variables[1].value {
        r.max = Some(12.0);
    }
    assert_ne!(guid_for("sample", &md), guid_for("sample", &changed));
    assert_eq!(guid_for("sample", &md), guid_for("sample", &md.clone()));
    assert_eq!(md.guid.len(), 38);
}

#[test]
fn reads_a_foreign_description_with_extra_elements() {
    let xml = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="BouncingBall" guid="{1AE5E10D-9521-4DE3-80B9-D0EAAA7D5AF1}" numberOfEventIndicators="1">
  <ModelExchange modelIdentifier="BouncingBall" canGetAndSetFMUstate="true"/>
  <CoSimulation modelIdentifier="BouncingBall" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
  <UnitDefinitions><Unit name="m"><BaseUnit m="1"/></Unit><Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit></UnitDefinitions>
  <TypeDefinitions><SimpleType name="Position"><Real quantity="Position" unit="m"/></SimpleType></TypeDefinitions>
  <LogCategories><Category name="logEvents" description="Log events"/><Category name="logStatusError"/></LogCategories>
  <DefaultExperiment startTime="0" stopTime="3" stepSize="0.01"/>
  <VendorAnnotations><Tool name="x"><anything a="b"/></Tool></VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous"><Real/></ScalarVariable>
    <ScalarVariable name="h" valueReference="1" causality="output" initial="exact"><Real declaredType="Position" start="1"/></ScalarVariable>
    <ScalarVariable name="der(h)" valueReference="2" causality="local" initial="calculated"><Real derivative="2"/></ScalarVariable>
    <ScalarVariable name="g" valueReference="5" causality="parameter" variability="fixed" initial="exact"><Real unit="m/s" start="-9.81"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="2" dependencies=""/></Outputs>
    <Derivatives><Unknown index="3" dependencies="2"/></Derivatives>
    <InitialUnknowns><Unknown index="3" dependencies="2 4"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>"#;
    let md = ModelDescription::from_xml(xml).expect("parses");
    assert_eq!(
        md.co_simulation.as_ref().unwrap().model_identifier,
        "BouncingBall"
    );
    assert_eq!(md.model_variables.len(), 4);
    assert_eq!(
        md.model_variables[3].value.start_string().as_deref(),
        Some("-9.81")
    );
    assert_eq!(md.model_structure.outputs[0].dependencies, Some(vec![]));
    assert_eq!(
        md.model_structure.initial_unknowns[0].dependencies,
        Some(vec![2, 4])
    );
    assert_eq!(md.log_categories.len(), 2);
    assert_eq!(md.variable("g").unwrap().value_reference, 5);
}

#[test]
fn validation_lists_every_problem() {
    let mut md = sample();
    md.model_variables[2].name = "valve[1].u".into(); // duplicate name
    md.model_variables[1].value = VariableType::Real(RealType {
        unit: Some("bar".into()),
        start: Some(11.0),
        max: Some(10.0),
        ..Default::default()
    });
    md.model_variables[3].value = VariableType::Enumeration(EnumerationType {
        declared_type: "Mode".into(),
        start: Some(7),
        ..Default::default()
    });
    md.model_structure.outputs.clear();
    let problems: Vec<String> = md.validate().iter().map(ToString::to_string).collect();
    let all = problems.join("\n");
    assert!(all.contains("name is not unique"), "{all}");
    assert!(
        all.contains("unit \"bar\" is not in UnitDefinitions"),
        "{all}"
    );
    assert!(all.contains("start 11 is outside"), "{all}");
    assert!(all.contains("start 7 is not an item"), "{all}");
    assert!(all.contains("ModelStructure/Outputs"), "{all}");
}

#[test]
fn refuses_other_fmi_versions_and_broken_xml() {
    let xml = sample()
        .to_xml()
        .replace("fmiVersion=\"2.0\"", "fmiVersion=\"3.0\"");
    assert!(matches!(ModelDescription::from_xml(&xml), Err(Error::Fmi3(v)) if v == "3.0"));
    let fmi1 = sample()
        .to_xml()
        .replace("fmiVersion=\"2.0\"", "fmiVersion=\"1.0\"");
    let error = ModelDescription::from_xml(&fmi1).unwrap_err();
    assert!(matches!(&error, Error::Fmi1(v) if v == "1.0"));
    assert!(
        error.to_string().starts_with("FMI 1.0 is not supported"),
        "{error}"
    );
    let other = xml.replace("fmiVersion=\"3.0\"", "fmiVersion=\"4.0\"");
    assert!(matches!(ModelDescription::from_xml(&other), Err(Error::Version(v)) if v == "4.0"));
    assert!(matches!(
        ModelDescription::from_xml("<fmiModelDescription"),
        Err(Error::Parse(_))
    ));
}

/// Issue 9, item 3: 40 000 attributes on one element took 13 s (the reader's duplicate-attribute
/// check is quadratic). Now refused at once with the count and the limit; a vendor element with many
/// (but fewer than the limit) attributes still reads.
#[test]
fn refuses_an_element_with_more_attributes_than_the_limit() {
    let xml = sample().to_xml();
    let many: String = (0..40_000).map(|i| format!(" a{i}=\"x\"")).collect();
    let hostile = xml.replacen(
        "<fmiModelDescription",
        &format!("<fmiModelDescription{many}"),
        1,
    );
    match ModelDescription::from_xml(&hostile) {
        Err(Error::Limit(message)) => {
            assert!(message.contains("has 400"), "{message}");
            assert!(
                message.contains(&MAX_ATTRIBUTES_PER_ELEMENT.to_string()),
                "{message}"
            );
        }
        other => panic!("expected a limit error, got {other:?}"),
    }
    let some: String = (0..200).map(|i| format!(" vendor{i}=\"x\"")).collect();
    let fine = xml.replacen(
        "<fmiModelDescription",
        &format!("<fmiModelDescription{some}"),
        1,
    );
    assert_eq!(ModelDescription::from_xml(&fine).expect("reads"), sample());
}

#[test]
fn refuses_a_description_larger_than_the_limit() {
    let xml = sample().to_xml();
    let padding = " ".repeat(MAX_MODEL_DESCRIPTION_BYTES);
    let huge = xml.replacen(
        "<fmiModelDescription",
        &format!("<fmiModelDescription{padding}"),
        1,
    );
    match ModelDescription::from_xml(&huge) {
        Err(Error::Limit(message)) => assert!(message.contains("bytes"), "{message}"),
        other => panic!("expected a limit error, got {other:?}"),
    }
}

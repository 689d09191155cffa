//! The FMI 3.0 description generated from an FMI 2.0 one: value references, types, units through
//! declared types, the instantiation token, and what `fmi-schema` 0.8 itself cannot read of it.

use model_description::fmi3::{
    Fmi3ModelDescription, Fmi3Target, Fmi3Type, Fmi3ValueReferences, Variable, from_fmi2, schema,
};
use model_description::{BaseType, ModelDescription};

fn golden(name: &str) -> String {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(name);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn controller() -> (ModelDescription, Fmi3ModelDescription) {
    let md = ModelDescription::from_xml(&golden("pam_arm_controller.xml")).unwrap();
    let fmi3 = from_fmi2(&md, "pam_arm_controller");
    (md, fmi3)
}

#[test]
fn value_reference_i_is_the_variable_at_index_i_and_zero_is_time() {
    let (md, fmi3) = controller();
    let variables = &fmi3.model_variables.variables;
    assert_eq!(variables.len(), md.model_variables.len() + 1);
    assert_eq!(variables[0].name(), "time");
    assert_eq!(variables[0].value_reference(), 0);
    let map = Fmi3ValueReferences::new(&md);
    for (i, v) in md.model_variables.iter().enumerate() {
        let vr = i as u32 + 1;
        assert_eq!(variables[i + 1].name(), v.name);
        assert_eq!(variables[i + 1].value_reference(), vr);
        match map.target(vr) {
            Some(Fmi3Target::Variable {
                base,
                value_reference,
                ..
            }) => assert_eq!(
                (base, value_reference),
                (v.value.base_type(), v.value_reference)
            ),
            other => panic!("{vr}: {other:?}"),
        }
    }
    assert_eq!(map.target(0), Some(Fmi3Target::Time));
    assert_eq!(map.target(variables.len() as u32), None);
}

#[test]
fn enumerations_stay_enumerations_and_integers_become_int32() {
    let (md, fmi3) = controller();
    let mode = fmi3
        .model_variables
        .variables
        .iter()
        .find(|v| v.name() == "mode")
        .unwrap();
    let Variable::Enumeration(mode) = mode else {
        panic!("mode is {mode:?}")
    };
    assert_eq!(mode.declared_type, "Mode");
    assert_eq!(mode.start.as_ref().map(|s| s.0.clone()), Some(vec![3]));
    let map = Fmi3ValueReferences::new(&md);
    let trial = fmi3
        .model_variables
        .variables
        .iter()
        .find(|v| v.name() == "trial")
        .unwrap();
    assert!(matches!(trial, Variable::Int32(_)));
    assert!(matches!(
        map.target(trial.value_reference()),
        Some(Fmi3Target::Variable {
            kind: Fmi3Type::Int32,
            base: BaseType::Integer,
            ..
        })
    ));
}

#[test]
fn units_are_given_through_one_float64_type_per_unit_and_display_unit() {
    let (_, fmi3) = controller();
    let types = &fmi3.type_definitions.as_ref().unwrap().type_definitions;
    let angle = types
        .iter()
        .find_map(|t| match t {
            schema::TypeDefinition::Float64(f) if f.name == "rad in deg" => Some(f),
            _ => None,
        })
        .expect("a Float64Type for rad shown in deg");
    assert_eq!(angle.unit.as_deref(), Some("rad"));
    assert_eq!(angle.display_unit.as_deref(), Some("deg"));
    let Some(Variable::Float64(input)) = fmi3
        .model_variables
        .variables
        .iter()
        .find(|v| v.name() == "joint[1].angle")
    else {
        panic!("joint[1].angle is a Float64")
    };
    assert_eq!(input.declared_type.as_deref(), Some("rad in deg"));
}

#[test]
fn the_text_round_trips_and_the_token_follows_the_interface() {
    let (md, fmi3) = controller();
    let xml = fmi3.to_xml();
    assert_eq!(Fmi3ModelDescription::from_xml(&xml).unwrap(), fmi3);
    assert_eq!(
        from_fmi2(&md, "pam_arm_controller").instantiation_token,
        fmi3.instantiation_token
    );
    let mut changed = md.clone();
    changed.model_variables[0].name = "joint[1].measured_angle".into();
    assert_ne!(
        from_fmi2(&changed, "pam_arm_controller").instantiation_token,
        fmi3.instantiation_token
    );
    let mut described = md.clone();
    described.description = Some("another text".into());
    assert_eq!(
        from_fmi2(&described, "pam_arm_controller").instantiation_token,
        fmi3.instantiation_token,
        "the token ignores the description text, as the GUID does"
    );
}

#[test]
fn the_committed_fmi3_goldens_are_what_the_fmi2_goldens_give() {
    for id in ["pam_arm_plant", "pam_arm_controller", "pam_arm_rig"] {
        let md = ModelDescription::from_xml(&golden(&format!("{id}.xml"))).unwrap();
        assert_eq!(
            from_fmi2(&md, id).to_xml(),
            golden(&format!("fmi3/{id}.xml")),
            "{id}"
        );
    }
}

/// Why this crate writes `BaseUnit` itself: fmi-schema 0.8 spells the ampere exponent `a` and refuses
/// the standard's `A` (strict attributes), so its reader cannot read the plant's volt. When a later
/// fmi-schema reads it, this test fails: then drop our BaseUnit (see the module documentation).
#[test]
fn fmi_schema_0_8_refuses_the_standards_ampere_exponent() {
    use hard_xml::XmlRead;
    let ours = golden("fmi3/pam_arm_plant.xml");
    let result = schema::Fmi3ModelDescription::from_str(&ours);
    assert!(result.is_err(), "fmi-schema now reads A=: {result:?}");
    let volt = r#"<Unit name="V"><BaseUnit kg="1" m="2" s="-3" A="-1"/></Unit>"#;
    assert!(schema::Fmi3Unit::from_str(volt).is_err());
    let lowercase = r#"<Unit name="V"><BaseUnit kg="1" m="2" s="-3" a="-1"/></Unit>"#;
    assert!(schema::Fmi3Unit::from_str(lowercase).is_ok());
}

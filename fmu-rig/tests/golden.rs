//! The committed modelDescription/pam_arm_rig.xml is the reviewed interface: this test fails when the
//! generated XML differs. Regenerate with `UPDATE_GOLDEN=1 cargo test -p fmu-rig --test golden`.

#[test]
fn committed_model_description_is_current() {
    let generated = fmu_rig::model_description_xml();
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../modelDescription/pam_arm_rig.xml"
    );
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::write(path, &generated).unwrap();
    }
    let committed = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        committed == generated,
        "modelDescription/pam_arm_rig.xml is stale: the interface changed. Review the change and run \
         UPDATE_GOLDEN=1 cargo test -p fmu-rig --test golden"
    );
}

/// The swap of pam_arm_plant.fmu for pam_arm_rig.fmu must not break a single connection or parameter.
#[test]
fn every_plant_variable_is_identical_in_the_rig() {
    use fmi2_export::CoSimModel;
    let plant = pam_arm_fmi::PlantModel::interface().model_description();
    let rig = fmu_rig::RigModel::interface().model_description();
    use fmi2_export::model_description::{Causality, VariableType};
    for v in &plant.model_variables {
        // The plant's Model Exchange locals (spools, Bouc-Wen states, der(...)) come after every
        // variable of the shared table; the rig is Co-Simulation only (issue 17) and has none.
        if v.causality == Causality::Local && rig.variable(&v.name).is_none() {
            continue;
        }
        let r = rig
            .variable(&v.name)
            .unwrap_or_else(|| panic!("pam_arm_rig lacks {}", v.name));
        // ... and the `derivative` attribute (joint[i].velocity = der(joint[i].angle)) is ME's.
        let mut v = v.clone();
        if let VariableType::Real(real) = &mut v.value {
            real.derivative = None;
        }
        assert_eq!(
            r, &v,
            "{} differs between pam_arm_plant and pam_arm_rig",
            v.name
        );
    }
    let extra: Vec<&str> = rig
        .model_variables
        .iter()
        .filter(|v| plant.variable(&v.name).is_none())
        .map(|v| v.name.as_str())
        .collect();
    assert!(extra.iter().all(|n| n.starts_with("rig.")), "{extra:?}");
    // Every unit of the shared variables (the plant's derivatives add rad/s2, Pa/s and 1/s).
    let derivative_units = ["rad/s2", "Pa/s", "1/s"];
    assert!(
        plant
            .unit_definitions
            .iter()
            .filter(|u| !derivative_units.contains(&u.name.as_str()))
            .all(|u| rig.unit_definitions.contains(u))
    );
    assert!(
        rig.model_exchange.is_none(),
        "the rig is Co-Simulation only"
    );
    let cs = rig.co_simulation.unwrap();
    assert!(!cs.can_get_and_set_fmu_state && !cs.can_serialize_fmu_state);
}

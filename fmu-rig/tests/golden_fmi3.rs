//! The committed modelDescription/fmi3/pam_arm_rig.xml is the reviewed FMI 3.0 interface: this test
//! fails when the generated XML differs. Regenerate with
//! `UPDATE_GOLDEN=1 cargo test -p fmu-rig --test golden_fmi3`.

use fmi2_export::CoSimModel;

#[test]
fn committed_fmi3_model_description_is_current() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../modelDescription/fmi3/pam_arm_rig.xml");
    let xml = fmu_rig::RigModel::interface()
        .fmi3_model_description()
        .to_xml();
    fmi2_testkit::assert_golden(&path, &xml, "fmu-rig");
}

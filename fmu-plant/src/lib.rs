//! `pam_arm_plant`: the PAM arm (crate `pam-arm`, interface in `pam-arm-fmi`) as an FMI 2.0
//! Co-Simulation FMU. Everything FMI is in `fmi2-export`; this crate is the one export line.

use fmi2_export::CoSimModel;

fmi2_export::export_fmu!(pam_arm_fmi::PlantModel, model_exchange);

/// The generated modelDescription.xml of this FMU.
pub fn model_description_xml() -> String {
    pam_arm_fmi::PlantModel::interface()
        .model_description()
        .to_xml()
}

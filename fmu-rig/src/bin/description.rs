//! Prints the generated modelDescription.xml of pam_arm_rig (used by scripts/build-fmus): FMI 2.0, or
//! FMI 3.0 with `--fmi3`.
fn main() -> std::process::ExitCode {
    match fmi2_export::description_for_args::<fmu_rig::RigModel>(std::env::args().skip(1)) {
        Ok(xml) => {
            print!("{xml}");
            std::process::ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("{message}");
            std::process::ExitCode::from(2)
        }
    }
}

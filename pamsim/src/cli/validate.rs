//! `pamsim validate FMU|SYSTEM`: the project's checks, every problem listed.

use super::*;

pub(super) fn command(fmu: &Path) -> Result<i32> {
    let problems = if is_system_path(fmu) {
        validate_system(fmu)
    } else {
        validate_fmu(fmu)
    };
    if problems.is_empty() {
        println!("{}: no problems found", fmu.display());
        Ok(0)
    } else {
        for problem in &problems {
            println!("{problem}");
        }
        Err(Error::Validation(format!(
            "{}: {} problem(s)",
            fmu.display(),
            problems.len()
        )))
    }
}

/// Whether `path` is an SSP system: named `.ssp` or `.ssd`, or a zip holding SystemStructure.ssd.
fn is_system_path(path: &Path) -> bool {
    let extension = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    match extension.as_deref() {
        Some("ssp" | "ssd") => true,
        Some("fmu") => false,
        _ => fmi_import::archive::open_regular_file(path)
            .ok()
            .and_then(|file| zip::ZipArchive::new(file).ok())
            .is_some_and(|mut zip| zip.by_name("SystemStructure.ssd").is_ok()),
    }
}

/// `pamsim validate SYSTEM.ssp`: the SSP rules (see [`ssp::check`]), then each component
/// FMU as `validate X.fmu` checks it, its problems prefixed by the component.
pub fn validate_system(path: &Path) -> Vec<String> {
    let file = match SystemFile::open(path) {
        Ok(file) => file,
        Err(
            ssp::Error::Validation(text) | ssp::Error::Import(fmi_import::Error::Validation(text)),
        ) => {
            return text
                .lines()
                .skip(1)
                .map(|line| line.trim().to_string())
                .collect();
        }
        Err(error) => return vec![error.to_string()],
    };
    let mut problems = Vec::new();
    for component in &file.system.components {
        let shown = file.component_display_path(component);
        for problem in validate_fmu(&file.component_path(component)) {
            let problem = problem.replace(
                &file.component_path(component).display().to_string(),
                &shown.display().to_string(),
            );
            problems.push(format!("component `{}`: {problem}", component.name));
        }
    }
    problems
}

/// The project's checks of an FMU: archive, XML (model-description's `validate`) and library.
pub fn validate_fmu(path: &Path) -> Vec<String> {
    let mut problems = Vec::new();
    let description = match fmi_import::read_model_description_from_fmu_unchecked(path) {
        Ok(description) => description,
        Err(error) => return vec![error.to_string()],
    };
    problems.extend(
        description
            .validate()
            .iter()
            .map(|p| format!("modelDescription.xml: {p}")),
    );
    if description.fmi_version != "2.0" {
        problems.push(format!(
            "fmiVersion is {}, not 2.0",
            description.fmi_version
        ));
    }
    if description.guid.trim().is_empty() {
        problems.push("guid is empty".into());
    }
    match description.co_simulation.is_some() || description.model_exchange.is_some() {
        false => problems.push("neither a CoSimulation nor a ModelExchange element".into()),
        true if !problems.is_empty() => {}
        true => match Fmu::open(path) {
            Err(error) => problems.push(error.to_string()),
            Ok(fmu) => {
                for optional in [
                    "fmi2GetTypesPlatform",
                    "fmi2SetDebugLogging",
                    "fmi2Reset",
                    "fmi2GetFMUstate",
                    "fmi2SetFMUstate",
                    "fmi2FreeFMUstate",
                ] {
                    if !fmu.has_function(optional) {
                        problems.push(format!(
                            "{}.so does not export {optional}",
                            fmu.model_identifier()
                        ));
                    }
                }
                match fmu.instantiate("validate", false) {
                    Ok(instance) => drop(instance),
                    Err(error) => problems.push(format!("fmi2Instantiate failed: {error}")),
                }
            }
        },
    }
    problems
}

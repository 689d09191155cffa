//! `pamsim validate [--strict] FMU|SYSTEM`: the project's checks, every problem listed as
//! `error: ...` (the FMU cannot run correctly) or `warning: ...` (a rule of the standard broken,
//! the FMU runs). Exit 3 on an error, or on any problem with `--strict`.

use super::*;

use model_description::{Description, Interface, Severity, Validation};

/// One finding of `validate`: its severity and the text (`location: message (section)`).
pub type Finding = (Severity, String);

pub(super) fn command(fmu: &Path, strict: bool) -> Result<i32> {
    let findings = if is_system_path(fmu) {
        validate_system(fmu)
    } else {
        validate_fmu(fmu)
    };
    for (severity, text) in &findings {
        println!("{severity}: {text}");
    }
    let refused = (findings.iter())
        .filter(|(severity, _)| strict || *severity == Severity::Error)
        .count();
    let warnings = (findings.iter())
        .filter(|(severity, _)| *severity == Severity::Warning)
        .count();
    if refused > 0 {
        return Err(Error::Validation(format!(
            "{}: {refused} problem(s){}",
            fmu.display(),
            if strict { " (--strict)" } else { "" }
        )));
    }
    if warnings == 0 {
        println!("{}: no problems found", fmu.display());
    } else {
        println!("{}: no errors, {warnings} warning(s)", fmu.display());
    }
    Ok(0)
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

fn error(text: impl ToString) -> Finding {
    (Severity::Error, text.to_string())
}

/// `pamsim validate SYSTEM.ssp`: the SSP rules (see [`ssp::check`]), then each component
/// FMU as `validate X.fmu` checks it, its problems prefixed by the component.
pub fn validate_system(path: &Path) -> Vec<Finding> {
    let file = match SystemFile::open(path) {
        Ok(file) => file,
        Err(
            ssp::Error::Validation(text) | ssp::Error::Import(fmi_import::Error::Validation(text)),
        ) => {
            return text
                .lines()
                .skip(1)
                .map(|line| error(line.trim().trim_start_matches("error: ")))
                .collect();
        }
        Err(e) => return vec![error(e)],
    };
    let mut findings = Vec::new();
    for component in &file.system.components {
        let shown = file.component_display_path(component);
        for (severity, text) in validate_fmu(&file.component_path(component)) {
            let text = text.replace(
                &file.component_path(component).display().to_string(),
                &shown.display().to_string(),
            );
            findings.push((severity, format!("component `{}`: {text}", component.name)));
        }
    }
    findings
}

/// The project's checks of an FMU: archive, XML (model-description's validation by the rules of
/// its own standard) and library.
pub fn validate_fmu(path: &Path) -> Vec<Finding> {
    let description = match fmi_import::read_description_from_fmu_unchecked(path) {
        Ok(description) => description,
        Err(e) => return vec![error(e)],
    };
    // Co-Simulation where the FMU has it, else Model Exchange (which pamsim runs too).
    let mode = [Interface::CoSimulation, Interface::ModelExchange]
        .into_iter()
        .find(|interface| description.model_identifier(*interface).is_some());
    let validation: Validation = description.validation(mode);
    let mut findings: Vec<Finding> = (validation.problems.iter())
        .map(|p| (p.severity, format!("modelDescription.xml: {p}")))
        .collect();
    if description.instantiation_token().trim().is_empty() {
        findings.push(error(match description {
            Description::Fmi2(_) => "guid is empty",
            Description::Fmi3(_) => "instantiationToken is empty",
        }));
    }
    if findings
        .iter()
        .any(|(severity, _)| *severity == Severity::Error)
    {
        return findings;
    }
    // Printed above: opening the FMU must not log them a second time.
    fmi_import::first_report(path);
    match &description {
        Description::Fmi2(_) => findings.extend(check_fmi2_library(path)),
        Description::Fmi3(_) => findings.extend(check_fmi3_library(path)),
    }
    findings
}

/// Opens an FMI 2.0 FMU (library loaded, functions resolved) and instantiates it once.
fn check_fmi2_library(path: &Path) -> Vec<Finding> {
    let fmu = match Fmu::open(path) {
        Err(e) => return vec![error(e)],
        Ok(fmu) => fmu,
    };
    let mut findings = Vec::new();
    for optional in [
        "fmi2GetTypesPlatform",
        "fmi2SetDebugLogging",
        "fmi2Reset",
        "fmi2GetFMUstate",
        "fmi2SetFMUstate",
        "fmi2FreeFMUstate",
    ] {
        if !fmu.has_function(optional) {
            findings.push((
                Severity::Warning,
                format!(
                    "{}.so does not export {optional} (FMI 2.0 section 2.1: a binary exports every function)",
                    fmu.model_identifier()
                ),
            ));
        }
    }
    if let Err(e) = fmu.instantiate("validate", false) {
        findings.push(error(format!("fmi2Instantiate failed: {e}")));
    }
    findings
}

/// Opens an FMI 3.0 FMU (platform binary checked and loaded, functions resolved) and
/// instantiates it once.
fn check_fmi3_library(path: &Path) -> Vec<Finding> {
    match fmi_import::Fmu3::open(path).and_then(|fmu| fmu.instantiate("validate", false)) {
        Ok(instance) => {
            drop(instance);
            Vec::new()
        }
        Err(e) => vec![error(e)],
    }
}

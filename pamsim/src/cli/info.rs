//! `pamsim info FMU`: the model description as a table.

use super::*;

use model_description::fmi3_import::Fmi3Description;
use model_description::{Description, Interface};

pub(super) fn command(fmu: &Path) -> Result<i32> {
    let description = fmi_import::read_description_from_fmu_unchecked(fmu)?;
    let validation = description.validation(None);
    fmi_import::checked(fmu, &validation)?;
    match &description {
        Description::Fmi2(description) => print!("{}", info_text(description)),
        Description::Fmi3(description) => print!("{}", info_text_fmi3(description)),
    }
    Ok(0)
}

/// The text of `pamsim info` for an FMI 3.0 description.
pub fn info_text_fmi3(description: &Fmi3Description) -> String {
    let mut text = identity(
        [&description.model_name, &description.fmi_version],
        ("Instantiation token", &description.instantiation_token),
        [&description.description, &description.generation_tool],
    );
    let mut line = |label: &str, value: &str| text.push_str(&format!("  {label:<22}{value}\n"));
    let flag = |v: Option<bool>| v.unwrap_or(false).to_string();
    match &description.co_simulation {
        Some(cs) => {
            line("Co-Simulation", &cs.model_identifier);
            line(
                "  variable step",
                &flag(cs.can_handle_variable_communication_step_size),
            );
            line("  get/set FMU state", &flag(cs.can_get_and_set_fmu_state));
            line("  serialize FMU state", &flag(cs.can_serialize_fmu_state));
            line("  event mode", &flag(cs.has_event_mode));
            line("  early return", &flag(cs.might_return_early_from_do_step));
        }
        None => line("Co-Simulation", "not supported"),
    }
    for (name, identifier) in [
        (
            "Model Exchange",
            description.model_identifier(Interface::ModelExchange),
        ),
        (
            "Scheduled Execution",
            description.model_identifier(Interface::ScheduledExecution),
        ),
    ] {
        line(name, identifier.unwrap_or("not supported"));
    }
    if let Some(experiment) = &description.default_experiment {
        let show = |v: Option<f64>| v.map(|v| v.to_string()).unwrap_or_else(|| "-".into());
        line(
            "Default experiment",
            &format!(
                "start {} stop {} step {} tolerance {}",
                show(experiment.start_time),
                show(experiment.stop_time),
                show(experiment.step_size),
                show(experiment.tolerance)
            ),
        );
    }
    let variables = &description.model_variables.variables;
    text.push_str(&format!(
        "\nVariables ({}):\n  {:<32} {:<20} {:<12} {:>12} {:<10} {}\n",
        variables.len(),
        "name",
        "causality",
        "type",
        "start",
        "unit",
        "dimensions"
    ));
    for variable in variables {
        let start = variable
            .numeric_start()
            .map(|s| s.iter().map(f64::to_string).collect::<Vec<_>>().join(" "))
            .unwrap_or_default();
        let dimensions = (variable.dimensions().iter())
            .map(|d| match (d.as_fixed(), d.as_variable()) {
                (Some(n), _) => n.to_string(),
                (None, vr) => format!("vr {}", vr.unwrap_or_default()),
            })
            .collect::<Vec<_>>()
            .join(" x ");
        let causality = format!("{:?}", variable.causality());
        text.push_str(&format!(
            "  {:<32} {:<20} {:<12} {:>12} {:<10} {}\n",
            variable.name(),
            lower_first(&causality),
            format!("{:?}", variable.kind()),
            start,
            description.unit_of(variable).0.unwrap_or_default(),
            dimensions
        ));
    }
    text
}

/// The first lines of `pamsim info`, the same for both standards: model name, FMI version, the
/// GUID or instantiation token, description, generation tool.
fn identity(
    [name, version]: [&String; 2],
    (token_label, token): (&str, &String),
    [description, tool]: [&Option<String>; 2],
) -> String {
    [
        ("Model name", name.as_str()),
        ("FMI version", version.as_str()),
        (token_label, token.as_str()),
        ("Description", description.as_deref().unwrap_or("")),
        ("Generation tool", tool.as_deref().unwrap_or("")),
    ]
    .iter()
    .map(|(label, value)| format!("  {label:<22}{value}\n"))
    .collect()
}

fn lower_first(text: &str) -> String {
    let mut chars = text.chars();
    chars
        .next()
        .map(|c| c.to_ascii_lowercase().to_string() + chars.as_str())
        .unwrap_or_default()
}

fn variable_type(value: &VariableType) -> (&'static str, Option<String>) {
    match value {
        VariableType::Real(r) => ("Real", r.unit.clone()),
        VariableType::Integer(_) => ("Integer", None),
        VariableType::Boolean(_) => ("Boolean", None),
        VariableType::String(_) => ("String", None),
        VariableType::Enumeration(e) => ("Enumeration", Some(e.declared_type.clone())),
    }
}

/// The text of `pamsim info`.
pub fn info_text(description: &ModelDescription) -> String {
    let mut text = identity(
        [&description.model_name, &description.fmi_version],
        ("GUID", &description.guid),
        [&description.description, &description.generation_tool],
    );
    let mut line = |label: &str, value: &str| text.push_str(&format!("  {label:<22}{value}\n"));
    line(
        "Naming convention",
        description
            .variable_naming_convention
            .as_deref()
            .unwrap_or("flat"),
    );
    match &description.co_simulation {
        Some(cs) => {
            line("Co-Simulation", &cs.model_identifier);
            line(
                "  variable step",
                &cs.can_handle_variable_communication_step_size.to_string(),
            );
            line(
                "  get/set FMU state",
                &cs.can_get_and_set_fmu_state.to_string(),
            );
            line(
                "  serialize FMU state",
                &cs.can_serialize_fmu_state.to_string(),
            );
            line(
                "  once per process",
                &cs.can_be_instantiated_only_once_per_process.to_string(),
            );
        }
        None => line("Co-Simulation", "not supported"),
    }
    if let Some(experiment) = &description.default_experiment {
        let show = |v: Option<f64>| v.map(|v| v.to_string()).unwrap_or_else(|| "-".into());
        line(
            "Default experiment",
            &format!(
                "start {} stop {} step {} tolerance {}",
                show(experiment.start_time),
                show(experiment.stop_time),
                show(experiment.step_size),
                show(experiment.tolerance)
            ),
        );
    }
    line(
        "Log categories",
        &description
            .log_categories
            .iter()
            .map(|c| c.name.clone())
            .collect::<Vec<_>>()
            .join(", "),
    );
    text.push_str(&format!(
        "\nVariables ({}):\n  {:<32} {:<20} {:<12} {:>12} {:<10} {}\n",
        description.model_variables.len(),
        "name",
        "causality",
        "type",
        "start",
        "unit",
        "description"
    ));
    for variable in &description.model_variables {
        let (kind, unit) = variable_type(&variable.value);
        let causality = match variable.causality {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        };
        text.push_str(&format!(
            "  {:<32} {:<20} {:<12} {:>12} {:<10} {}\n",
            variable.name,
            causality,
            kind,
            variable.value.start_string().unwrap_or_default(),
            unit.unwrap_or_default(),
            variable.description.as_deref().unwrap_or("")
        ));
    }
    text
}

//! `pamsim info FMU`: the model description as a table.

use super::*;

pub(super) fn command(fmu: &Path) -> Result<i32> {
    let description = read_model_description_from_fmu(fmu)?;
    print!("{}", info_text(&description));
    Ok(0)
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
    let mut text = String::new();
    let mut line = |label: &str, value: &str| text.push_str(&format!("  {label:<22}{value}\n"));
    line("Model name", &description.model_name);
    line("FMI version", &description.fmi_version);
    line("GUID", &description.guid);
    line(
        "Description",
        description.description.as_deref().unwrap_or(""),
    );
    line(
        "Generation tool",
        description.generation_tool.as_deref().unwrap_or(""),
    );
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

//! The SSP 1.0 rules pamsim implements, checked before anything runs: one message per problem.
//!
//! Structure (the SSD alone): unique component names, unique connector names per component,
//! connections between declared connectors of named components, from a source kind (output,
//! calculatedParameter, inout) to a sink kind (input, parameter, inout), at most one connection into
//! each input (no fan-in), and component sources inside the archive. Interface (with each
//! component's modelDescription): every connector is a variable of the FMU with a matching
//! causality and type, both ends of a connection have compatible types, every parameter value names
//! a variable and parses for its type (an Enumeration value is one of its items), and each
//! modelDescription passes the `model-description` validation (value-reference and name collisions,
//! ModelStructure indices, start values).

use std::collections::{HashMap, HashSet};

use model_description::{Causality, ModelDescription, SimpleTypeKind, VariableType};

use super::{ConnectorKind, SspType, System};

/// Problems of the SSD alone.
pub fn structural_problems(system: &System, in_archive: bool) -> Vec<String> {
    let mut problems = Vec::new();
    let mut seen = HashSet::new();
    for component in &system.components {
        if !seen.insert(component.name.as_str()) {
            problems.push(format!(
                "component name `{}` is used more than once",
                component.name
            ));
        }
        let mut connectors = HashSet::new();
        for connector in &component.connectors {
            if !connectors.insert(connector.name.as_str()) {
                problems.push(format!(
                    "component `{}` declares connector `{}` more than once",
                    component.name, connector.name
                ));
            }
        }
        if in_archive && let Some(reason) = source_outside_archive(&component.source) {
            problems.push(format!(
                "component `{}`: source `{}` {reason}; sources must be inside the .ssp",
                component.name, component.source
            ));
        }
    }
    let mut fed: HashMap<(Option<&str>, &str), usize> = HashMap::new();
    for connection in &system.connections {
        let text = connection_text(
            connection.start_element.as_deref(),
            &connection.start_connector,
            connection.end_element.as_deref(),
            &connection.end_connector,
        );
        for (element, connector, is_start) in [
            (
                connection.start_element.as_deref(),
                connection.start_connector.as_str(),
                true,
            ),
            (
                connection.end_element.as_deref(),
                connection.end_connector.as_str(),
                false,
            ),
        ] {
            let Some(element) = element else {
                problems.push(format!(
                    "connection {text}: connectors of the system itself are not supported"
                ));
                continue;
            };
            let Some(component) = system.component(element) else {
                problems.push(format!(
                    "connection {text}: there is no component `{element}`"
                ));
                continue;
            };
            let Some(declared) = component.connectors.iter().find(|c| c.name == connector) else {
                problems.push(format!(
                    "connection {text}: component `{element}` declares no connector `{connector}`"
                ));
                continue;
            };
            let (allowed, role): (&[ConnectorKind], &str) = if is_start {
                (
                    &[
                        ConnectorKind::Output,
                        ConnectorKind::CalculatedParameter,
                        ConnectorKind::Inout,
                    ],
                    "start (an output)",
                )
            } else {
                (
                    &[
                        ConnectorKind::Input,
                        ConnectorKind::Parameter,
                        ConnectorKind::Inout,
                    ],
                    "end (an input)",
                )
            };
            if !allowed.contains(&declared.kind) {
                problems.push(format!(
                    "connection {text}: `{element}.{connector}` is a connector of kind {}, which cannot be the {role} of a connection",
                    declared.kind.as_str()
                ));
            }
        }
        *fed.entry((
            connection.end_element.as_deref(),
            connection.end_connector.as_str(),
        ))
        .or_default() += 1;
    }
    let mut fan_in: Vec<_> = fed.into_iter().filter(|(_, count)| *count > 1).collect();
    fan_in.sort();
    for ((element, connector), count) in fan_in {
        problems.push(format!(
            "{}.{connector} is the end of {count} connections; an input takes one (fan-in)",
            element.unwrap_or("(system)")
        ));
    }
    problems
}

fn connection_text(
    start_element: Option<&str>,
    start: &str,
    end_element: Option<&str>,
    end: &str,
) -> String {
    format!(
        "{}.{start} -> {}.{end}",
        start_element.unwrap_or("(system)"),
        end_element.unwrap_or("(system)")
    )
}

/// Why a component source leaves the archive, if it does.
fn source_outside_archive(source: &str) -> Option<&'static str> {
    if source.contains(':') {
        return Some("is a URI (only paths relative to the archive are allowed)");
    }
    match fmi_import::archive::safe_entry_path(source) {
        Ok(_) => None,
        Err(_) if source.starts_with('/') => Some("is an absolute path"),
        Err(_) => Some("leaves the archive (`..`, backslash or an empty name)"),
    }
}

fn ssp_type_of(value: &VariableType) -> SspType {
    SspType::from_variable(value)
}

/// Integer and Enumeration connect to each other (an Enumeration is an Integer in FMI 2.0).
fn compatible(a: SspType, b: SspType) -> bool {
    let integral = |t| matches!(t, SspType::Integer | SspType::Enumeration);
    a == b || (integral(a) && integral(b))
}

fn causality_name(causality: Causality) -> &'static str {
    match causality {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

fn kind_matches(kind: ConnectorKind, causality: Causality) -> bool {
    match kind {
        ConnectorKind::Input => causality == Causality::Input,
        ConnectorKind::Output => causality == Causality::Output,
        ConnectorKind::Parameter => causality == Causality::Parameter,
        ConnectorKind::CalculatedParameter => causality == Causality::CalculatedParameter,
        ConnectorKind::Inout | ConnectorKind::Unspecified => true,
    }
}

/// Problems between the SSD and its components' model descriptions (`descriptions[i]` is the one
/// of `system.components[i]`; `None` when it could not be read, which is reported elsewhere).
pub fn interface_problems(
    system: &System,
    descriptions: &[Option<&ModelDescription>],
) -> Vec<String> {
    let mut problems = Vec::new();
    let description_of = |name: &str| {
        system
            .components
            .iter()
            .position(|c| c.name == name)
            .and_then(|i| descriptions.get(i).copied().flatten())
    };
    for (component, description) in system.components.iter().zip(descriptions) {
        let Some(description) = description else {
            continue;
        };
        // Errors refuse the system (every problem with --strict); the warnings are printed once
        // when the component's FMU is opened.
        // Co-Simulation where the FMU has it, else Model Exchange (pamsim integrates it).
        let interface = if description.co_simulation.is_some() {
            model_description::Interface::CoSimulation
        } else {
            model_description::Interface::ModelExchange
        };
        let validation = description.validation(Some(interface));
        for problem in validation.refusals(fmi_import::strict()) {
            problems.push(format!(
                "component `{}` ({}): modelDescription.xml: {}: {problem}",
                component.name, component.source, problem.severity
            ));
        }
        for connector in &component.connectors {
            let Some(variable) = description.variable(&connector.name) else {
                problems.push(format!(
                    "component `{}`: connector `{}` is not a variable of {}",
                    component.name, connector.name, component.source
                ));
                continue;
            };
            if !kind_matches(connector.kind, variable.causality) {
                problems.push(format!(
                    "component `{}`: connector `{}` is declared {} but the FMU's variable is {}",
                    component.name,
                    connector.name,
                    connector.kind.as_str(),
                    causality_name(variable.causality)
                ));
            }
            let actual = ssp_type_of(&variable.value);
            if let Some(declared) = connector.value_type
                && !compatible(declared, actual)
            {
                problems.push(format!(
                    "component `{}`: connector `{}` is declared {} but the FMU's variable is {}",
                    component.name,
                    connector.name,
                    declared.as_str(),
                    actual.as_str()
                ));
            }
        }
    }
    for connection in &system.connections {
        let (Some(start_element), Some(end_element)) =
            (&connection.start_element, &connection.end_element)
        else {
            continue;
        };
        let text = connection_text(
            Some(start_element),
            &connection.start_connector,
            Some(end_element),
            &connection.end_connector,
        );
        let start =
            description_of(start_element).and_then(|d| d.variable(&connection.start_connector));
        let end = description_of(end_element).and_then(|d| d.variable(&connection.end_connector));
        let (Some(start), Some(end)) = (start, end) else {
            // An unknown variable is reported with its connector above, or the connector is missing.
            for (element, connector, variable) in [
                (start_element, &connection.start_connector, start),
                (end_element, &connection.end_connector, end),
            ] {
                if variable.is_none()
                    && description_of(element).is_some()
                    && system
                        .component(element)
                        .is_some_and(|c| c.connectors.iter().all(|k| &k.name != connector))
                {
                    problems.push(format!(
                        "connection {text}: `{element}` has no variable `{connector}`"
                    ));
                }
            }
            continue;
        };
        if start.causality == Causality::Input {
            problems.push(format!(
                "connection {text}: starts at an input (input to input is not a connection)"
            ));
        } else if !matches!(
            start.causality,
            Causality::Output | Causality::CalculatedParameter
        ) {
            problems.push(format!(
                "connection {text}: starts at a {} variable, not an output",
                causality_name(start.causality)
            ));
        }
        if end.causality == Causality::Output {
            problems.push(format!(
                "connection {text}: ends at an output (output to output is not a connection)"
            ));
        } else if end.causality != Causality::Input {
            problems.push(format!(
                "connection {text}: ends at a {} variable, not an input",
                causality_name(end.causality)
            ));
        }
        let (a, b) = (ssp_type_of(&start.value), ssp_type_of(&end.value));
        if !compatible(a, b) {
            problems.push(format!(
                "connection {text}: connects a {} to a {}",
                a.as_str(),
                b.as_str()
            ));
        }
        if a == SspType::String || b == SspType::String {
            problems.push(format!(
                "connection {text}: String connections are not supported"
            ));
        }
    }
    for parameter in &system.parameters {
        let Some(description) = description_of(&parameter.component) else {
            continue;
        };
        let name = parameter.full_name();
        let Some(variable) = description.variable(&parameter.variable) else {
            problems.push(format!(
                "parameter `{name}`: `{}` has no variable `{}`",
                parameter.component, parameter.variable
            ));
            continue;
        };
        if let Some(problem) = value_problem(description, &variable.value, &parameter.value) {
            problems.push(format!(
                "parameter `{name}` = `{}` ({} in the SSV): {problem}",
                parameter.value,
                parameter.value_type.as_str()
            ));
        }
    }
    problems
}

/// Why `text` is not a value of a variable of type `value`, if it is not.
pub fn value_problem(
    description: &ModelDescription,
    value: &VariableType,
    text: &str,
) -> Option<String> {
    let text = text.trim();
    match value {
        VariableType::Real(_) => match text.parse::<f64>() {
            Ok(v) if v.is_finite() => None,
            Ok(_) => Some("not a finite number".into()),
            Err(_) => Some("not a number".into()),
        },
        VariableType::Integer(_) => integral(text).err(),
        VariableType::Boolean(_) => (!matches!(text, "true" | "false" | "1" | "0"))
            .then(|| "not a Boolean (true, false, 1 or 0)".into()),
        VariableType::String(_) => None,
        VariableType::Enumeration(e) => match integral(text) {
            Err(problem) => Some(problem),
            Ok(v) => {
                let items: Vec<(i32, &str)> = description
                    .type_definitions
                    .iter()
                    .filter(|t| t.name == e.declared_type)
                    .filter_map(|t| match &t.kind {
                        SimpleTypeKind::Enumeration(d) => Some(d),
                        _ => None,
                    })
                    .flat_map(|d| d.items.iter().map(|i| (i.value, i.name.as_str())))
                    .collect();
                (!items.is_empty() && !items.iter().any(|(value, _)| *value == v)).then(|| {
                    format!(
                        "not an item of {} ({})",
                        e.declared_type,
                        items
                            .iter()
                            .map(|(value, name)| format!("{value}={name}"))
                            .collect::<Vec<_>>()
                            .join(", ")
                    )
                })
            }
        },
    }
}

/// An Integer value: an integer text, or a number text with no fractional part (SSV files may
/// write Integer values as Reals).
fn integral(text: &str) -> Result<i32, String> {
    if let Ok(v) = text.parse::<i32>() {
        return Ok(v);
    }
    match text.parse::<f64>() {
        Ok(v) if v.fract() == 0.0 && v >= f64::from(i32::MIN) && v <= f64::from(i32::MAX) => {
            Ok(v as i32)
        }
        Ok(_) => Err("not an integer (an Integer or Enumeration takes whole numbers)".into()),
        Err(_) => Err("not a number".into()),
    }
}

//! Reading SystemStructure.ssd and .ssv files (by local element names; namespaces are not checked).

use std::path::{Path, PathBuf};

use quick_xml::Reader;
use quick_xml::events::{BytesStart, Event};

use super::{Component, Connection, Connector, ConnectorKind, SspType, System, SystemFile, check};
use crate::{Error, Result};
use fmi_import::archive::{ExtractLimits, extract_to_temp};

fn attribute(element: &BytesStart, name: &str) -> Option<String> {
    element
        .attributes()
        .filter_map(|a| a.ok())
        .find(|a| a.key.local_name().as_ref() == name.as_bytes())
        .and_then(|a| a.unescape_value().ok().map(|v| v.into_owned()))
}

fn local_name(element: &BytesStart) -> String {
    String::from_utf8_lossy(element.local_name().as_ref()).into_owned()
}

/// One parameter of an SSV parameter set.
type RawParameter = crate::ssv::SsvParameter;

/// Parses an `.ssv` document (or an inline `ssv:ParameterSet`), strictly (see [`crate::ssv`]).
pub fn read_ssv_text(xml: &str) -> Result<Vec<RawParameter>> {
    crate::ssv::read_ssv(xml)
}

struct Binding {
    /// None: system level; Some(name): that component.
    element: Option<String>,
    prefix: String,
    source: Option<String>,
    inline: Vec<RawParameter>,
}

/// Parses SystemStructure.ssd. `read_source` loads a binding's `.ssv` by its `source` text.
/// Attributes that do not parse (a `stopTime="soon"`, an Integer value `2.5`) are refused, all of
/// them in one [`Error::Validation`], one line per problem.
pub fn read_ssd_text(xml: &str, read_source: &dyn Fn(&str) -> Result<String>) -> Result<System> {
    let (system, problems) = read_ssd_text_with_problems(xml, read_source)?;
    if problems.is_empty() {
        Ok(system)
    } else {
        Err(problems_error("SystemStructure.ssd", &problems))
    }
}

/// The one error of a list of problems: a line per problem.
pub(crate) fn problems_error(what: &str, problems: &[String]) -> Error {
    Error::Validation(format!(
        "{what}: {} problem(s):\n  {}",
        problems.len(),
        problems.join("\n  ")
    ))
}

/// A time attribute of the SSD: a finite number, else a problem naming the attribute and the text.
fn time_attribute(element: &BytesStart, name: &str, problems: &mut Vec<String>) -> Option<f64> {
    let text = attribute(element, name)?;
    match text.trim().parse::<f64>() {
        Ok(value) if value.is_finite() => Some(value),
        _ => {
            problems.push(format!(
                "{} {name}=\"{text}\" is not a finite number",
                local_name(element)
            ));
            None
        }
    }
}

/// Whether the text of an SSV value of `value_type` parses (a problem message if not).
fn typed_value_problem(value_type: SspType, text: &str) -> Option<String> {
    let text = text.trim();
    match value_type {
        SspType::Real => match text.parse::<f64>() {
            Ok(v) if v.is_finite() => None,
            _ => Some("is not a finite number".into()),
        },
        SspType::Integer | SspType::Enumeration => text
            .parse::<i64>()
            .is_err()
            .then(|| "is not an integer".into()),
        SspType::Boolean => (!matches!(text, "true" | "false" | "1" | "0"))
            .then(|| "is not a Boolean (true, false, 1 or 0)".into()),
        SspType::String => None,
    }
}

/// [`read_ssd_text`] that returns the attribute problems instead of failing on them.
pub fn read_ssd_text_with_problems(
    xml: &str,
    read_source: &dyn Fn(&str) -> Result<String>,
) -> Result<(System, Vec<String>)> {
    let mut problems: Vec<String> = Vec::new();
    let bad = |reason: String| Error::System(format!("SystemStructure.ssd: {reason}"));
    let mut reader = Reader::from_str(xml);
    let mut system = System::default();
    let mut depth_of_system = 0usize;
    let mut stack: Vec<String> = Vec::new();
    let mut component: Option<Component> = None;
    let mut bindings: Vec<Binding> = Vec::new();
    let mut binding: Option<Binding> = None;
    let mut inline_parameter: Option<String> = None;
    loop {
        let event = reader.read_event().map_err(|e| bad(e.to_string()))?;
        let (element, is_empty) = match &event {
            Event::Start(e) => (e.clone(), false),
            Event::Empty(e) => (e.clone(), true),
            Event::End(e) => {
                let name = String::from_utf8_lossy(e.local_name().as_ref()).into_owned();
                stack.pop();
                match name.as_str() {
                    "Component" => system.components.extend(component.take()),
                    "ParameterBinding" => bindings.extend(binding.take()),
                    "Parameter" => inline_parameter = None,
                    _ => {}
                }
                continue;
            }
            Event::Eof => break,
            Event::DocType(_) => return Err(bad(crate::DOCTYPE_REFUSED.into())),
            _ => continue,
        };
        let name = local_name(&element);
        // As the modelDescription reader (issue 20 finding 12: 80k attributes took 13.5 s, the
        // duplicate check of each lookup being linear).
        let attributes = element.attributes().with_checks(false).count();
        if attributes > model_description::MAX_ATTRIBUTES_PER_ELEMENT {
            return Err(bad(format!(
                "element `{name}` has {attributes} attributes, more than the limit of {}",
                model_description::MAX_ATTRIBUTES_PER_ELEMENT
            )));
        }
        match name.as_str() {
            "SystemStructureDescription" => {
                // SSP 1.0 only (issue 20 finding 18: version="2.0" was read as 1.0).
                if let Some(version) = attribute(&element, "version")
                    && version.trim() != "1.0"
                {
                    return Err(bad(format!(
                        "version=\"{version}\": this reader reads SSP 1.0 (version=\"1.0\") only"
                    )));
                }
            }
            "System" => {
                depth_of_system += 1;
                if depth_of_system > 1 {
                    return Err(bad("nested systems are not supported".into()));
                }
                system.name = attribute(&element, "name").unwrap_or_default();
                system.description = attribute(&element, "description");
            }
            "Component" => {
                let component_name = attribute(&element, "name")
                    .ok_or_else(|| bad("Component without name".into()))?;
                let source = attribute(&element, "source")
                    .ok_or_else(|| bad(format!("Component `{component_name}` without source")))?;
                if let Some(kind) = attribute(&element, "type")
                    && kind != "application/x-fmu-sharedlibrary"
                {
                    return Err(bad(format!(
                        "Component `{component_name}` has type {kind}; only FMUs are supported"
                    )));
                }
                let new = Component {
                    name: component_name,
                    source,
                    connectors: Vec::new(),
                };
                if is_empty {
                    system.components.push(new);
                } else {
                    component = Some(new);
                }
            }
            "Connector" => {
                let connector_name = attribute(&element, "name")
                    .ok_or_else(|| bad("Connector without name".into()))?;
                let kind = ConnectorKind::parse(&attribute(&element, "kind").unwrap_or_default());
                let connector = Connector {
                    name: connector_name,
                    kind,
                    value_type: None,
                };
                // System-level connectors are accepted but not used (no nested systems).
                if let Some(component) = component.as_mut() {
                    component.connectors.push(connector);
                }
            }
            "Real" | "Integer" | "Boolean" | "String" | "Enumeration" | "Binary" => {
                let parent = stack.last().map(String::as_str);
                if parent == Some("Connector") {
                    if let Some(connector) =
                        component.as_mut().and_then(|c| c.connectors.last_mut())
                    {
                        connector.value_type = SspType::parse(&name);
                    }
                } else if parent == Some("Parameter")
                    && let (Some(parameter), Some(binding)) =
                        (inline_parameter.as_ref(), binding.as_mut())
                {
                    let value_type = SspType::parse(&name).ok_or_else(|| {
                        bad(format!("parameter `{parameter}`: Binary is not supported"))
                    })?;
                    let value = attribute(&element, "value")
                        .ok_or_else(|| bad(format!("parameter `{parameter}` has no value")))?;
                    if let Some(unit) = attribute(&element, "unit") {
                        // Not silently ignored (issue 20 finding 3): inline sets take no units here.
                        return Err(bad(format!(
                            "parameter `{parameter}`: unit `{unit}` on an inline parameter is not supported; put the set in an .ssv with its Units"
                        )));
                    }
                    if binding.inline.iter().any(|p| &p.name == parameter) {
                        return Err(bad(format!("parameter `{parameter}` is given twice")));
                    }
                    binding.inline.push(crate::ssv::SsvParameter {
                        name: parameter.clone(),
                        value_type,
                        value,
                        unit: None,
                        line: 0,
                    });
                }
            }
            "ParameterBinding" => {
                let new = Binding {
                    element: component.as_ref().map(|c| c.name.clone()),
                    prefix: attribute(&element, "prefix").unwrap_or_default(),
                    source: attribute(&element, "source"),
                    inline: Vec::new(),
                };
                if let Some(base) = attribute(&element, "sourceBase")
                    && base != "SSD"
                {
                    return Err(bad(format!(
                        "ParameterBinding sourceBase=\"{base}\" is not supported"
                    )));
                }
                if is_empty {
                    bindings.push(new);
                } else {
                    binding = Some(new);
                }
            }
            "ParameterMapping" => return Err(bad("ParameterMapping is not supported".into())),
            "Parameter" => inline_parameter = attribute(&element, "name"),
            "Connection" => {
                let start_connector = attribute(&element, "startConnector")
                    .ok_or_else(|| bad("Connection without startConnector".into()))?;
                let end_connector = attribute(&element, "endConnector")
                    .ok_or_else(|| bad("Connection without endConnector".into()))?;
                system.connections.push(Connection {
                    start_element: attribute(&element, "startElement"),
                    start_connector,
                    end_element: attribute(&element, "endElement"),
                    end_connector,
                });
            }
            "DefaultExperiment" => {
                system.experiment.start_time = time_attribute(&element, "startTime", &mut problems);
                system.experiment.stop_time = time_attribute(&element, "stopTime", &mut problems);
                if let (Some(start), Some(stop)) =
                    (system.experiment.start_time, system.experiment.stop_time)
                    && stop < start
                {
                    problems.push(format!(
                        "DefaultExperiment stopTime {stop} is before startTime {start}"
                    ));
                }
            }
            "FixedStepMaster" => {
                system.experiment.step_size = time_attribute(&element, "stepSize", &mut problems);
                if let Some(step) = system.experiment.step_size
                    && step <= 0.0
                {
                    problems.push(format!("FixedStepMaster stepSize {step} is not positive"));
                }
            }
            _ => {}
        }
        if !is_empty {
            stack.push(name);
        }
    }
    if system.components.is_empty() {
        return Err(bad("no components".into()));
    }
    for binding in bindings {
        let mut raw = Vec::new();
        if let Some(source) = &binding.source {
            raw.extend(
                read_ssv_text(&read_source(source)?)
                    .map_err(|e| Error::System(format!("{source}: {e}")))?,
            );
        }
        raw.extend(binding.inline);
        for crate::ssv::SsvParameter {
            name,
            value_type,
            value,
            unit,
            ..
        } in raw
        {
            if let Some(problem) = typed_value_problem(value_type, &value) {
                problems.push(format!(
                    "parameter `{name}`: {} value `{value}` {problem}",
                    value_type.as_str()
                ));
            }
            let Some(relative) = name.strip_prefix(&binding.prefix) else {
                continue;
            };
            let (component, variable) = match &binding.element {
                Some(component) => (component.clone(), relative.to_string()),
                None => match relative.split_once('.') {
                    Some((component, variable)) => (component.to_string(), variable.to_string()),
                    None => {
                        return Err(bad(format!(
                            "system-level parameter `{name}` names no component"
                        )));
                    }
                },
            };
            if system.component(&component).is_none() {
                return Err(bad(format!(
                    "parameter `{name}`: no component `{component}`"
                )));
            }
            system.set_parameter_in(&component, &variable, value_type, &value, unit);
        }
    }
    for connection in &system.connections {
        for element in [&connection.start_element, &connection.end_element]
            .into_iter()
            .flatten()
        {
            if system.component(element).is_none() {
                return Err(bad(format!("connection names unknown element `{element}`")));
            }
        }
    }
    Ok((system, problems))
}

pub(super) fn open(path: &Path) -> Result<SystemFile> {
    let is_archive = {
        let mut magic = [0u8; 4];
        use std::io::Read;
        fmi_import::archive::open_regular_file(path)?
            .read_exact(&mut magic)
            .map_err(|e| Error::io(path, e))?;
        &magic == b"PK\x03\x04"
    };
    let (base, extracted): (PathBuf, Option<fmi_import::TempFolder>) = if is_archive {
        let dir = extract_to_temp(path, ExtractLimits::default())?;
        (dir.path().to_path_buf(), Some(dir))
    } else {
        let parent = path.parent().map(Path::to_path_buf).unwrap_or_default();
        (
            if parent.as_os_str().is_empty() {
                PathBuf::from(".")
            } else {
                parent
            },
            None,
        )
    };
    let ssd_path = if is_archive {
        base.join("SystemStructure.ssd")
    } else {
        path.to_path_buf()
    };
    // The one rule for a user's file (regular, at most USER_FILE_LIMIT, not an output). An entry
    // of an archive is named as `X.ssp: entry`, never by its temporary path (issue 20 finding 16).
    let in_archive = |entry: &str| is_archive.then(|| entry.to_string());
    let read_text = |file: &Path, entry: Option<String>| -> Result<String> {
        let limit = fmi_import::user_file::USER_FILE_LIMIT;
        fmi_import::user_file::read_text(file, limit).map_err(|e| match (entry, e) {
            (Some(entry), fmi_import::Error::Io { source, .. }) => {
                Error::System(format!("{entry}: {source}"))
            }
            (_, e) => Error::Import(e),
        })
    };
    let xml = read_text(&ssd_path, in_archive("SystemStructure.ssd")).map_err(|e| match e {
        Error::System(reason) => Error::System(format!("{}: {reason}", path.display())),
        other => other,
    })?;
    let read_source = |source: &str| -> Result<String> {
        let relative = fmi_import::archive::safe_entry_path(source).map_err(Error::System)?;
        read_text(&base.join(relative), in_archive(source))
    };
    let (system, mut problems) =
        read_ssd_text_with_problems(&xml, &read_source).map_err(|e| match e {
            Error::System(reason) => Error::System(format!("{}: {reason}", path.display())),
            other => other,
        })?;
    problems.extend(check::structural_problems(&system, is_archive));
    let file = SystemFile {
        system,
        path: path.to_path_buf(),
        base,
        _extracted: extracted,
    };
    // The components' model descriptions, read from the archives without extracting them.
    let mut descriptions = Vec::new();
    for component in &file.system.components {
        let readable = !(is_archive
            && problems
                .iter()
                .any(|p| p.contains(&format!("component `{}`: source", component.name))));
        let description = if readable {
            match fmi_import::read_model_description_from_archive(&file.component_path(component)) {
                Ok(description) => Some(description),
                Err(error) => {
                    problems.push(format!(
                        "component `{}`: {}: {}",
                        component.name,
                        component.source,
                        error_reason(&error)
                    ));
                    None
                }
            }
        } else {
            None
        };
        descriptions.push(description);
    }
    let references: Vec<Option<&model_description::ModelDescription>> =
        descriptions.iter().map(Option::as_ref).collect();
    problems.extend(check::interface_problems(&file.system, &references));
    if problems.is_empty() {
        Ok(file)
    } else {
        Err(problems_error(&path.display().to_string(), &problems))
    }
}

/// An error's text without the temporary path it may start with.
fn error_reason(error: &fmi_import::Error) -> String {
    use fmi_import::Error;
    match error {
        Error::Io { source, .. } => source.to_string(),
        Error::Archive { reason, .. }
        | Error::ModelDescription { reason, .. }
        | Error::Library { reason, .. } => reason.clone(),
        other => other.to_string(),
    }
}

//! Writing SSP 1.0 files that both pamsim and FMPy's `simulate_ssp` read.
//!
//! Choices made for FMPy: every input connector that is declared is also connected (FMPy's
//! `get_connections` fails on an unconnected input), every output of every component is declared
//! (FMPy records only declared connectors), parameters go into one system-level binding whose
//! `.ssv` (`resources/parameters.ssv`) uses full names `component.variable`, so
//! `fmpy.ssp.ssd.read_ssv(ssp, resource="resources/parameters.ssv")` is directly the `parameter_set`
//! argument of `simulate_ssp`; Enumeration parameters are written as `ssv:Integer` (FMPy converts
//! values with `int()`), and the fixed step is kept in a DefaultExperiment annotation.
//!
//! Choices made for OMSimulator (3.0), which must run the files unchanged: the SSD and its System
//! are named by an identifier ([`identifier`]: OMSimulator refuses `rehab-ilc` as "not a valid
//! ident"), the given name kept as their `description`; the System carries OMSimulator's
//! annotation (`ssc:Annotation type="org.openmodelica"` with
//! `oms:SimulationInformation/oms:FixedStepMaster stepSize`), without which OMSimulator cannot
//! make it a weakly coupled system ("[NewSystem] internal error"); other tools ignore it. The
//! system-level `.ssv` names parameters `component.variable`, as OMSimulator's own exports do.
//! String variables are declared as connectors only when connected: OMSimulator cannot import
//! a String connector (the controller's `trajectory_file` is a parameter, never a connector).

use std::io::Write;
use std::path::{Path, PathBuf};

use model_description::{Causality, ModelDescription};

use super::{Component, Connection, Connector, ConnectorKind, Experiment, SspType, System};
use crate::{Error, Result};
use fmi_import::read_model_description_from_fmu;

pub const STEP_ANNOTATION_TYPE: &str = "org.pamsim.fixedStepMaster";
pub const PARAMETERS_SOURCE: &str = "resources/parameters.ssv";
/// The type of OMSimulator's annotation, and its namespace.
pub const OMSIMULATOR_ANNOTATION_TYPE: &str = "org.openmodelica";
pub const OMSIMULATOR_NAMESPACE: &str =
    "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd";

/// `name` as an identifier (a letter or `_`, then letters, digits and `_`), as OMSimulator
/// requires of model, system and component names: every other character becomes `_`, and a
/// leading digit gets a `_` before it (`rehab-ilc` → `rehab_ilc`, `2dof` → `_2dof`).
pub fn identifier(name: &str) -> String {
    let mut id: String = name
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    if !id.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_') {
        id.insert(0, '_');
    }
    id
}

fn is_identifier(name: &str) -> bool {
    !name.is_empty() && identifier(name) == name
}

fn escape(text: &str) -> String {
    quick_xml::escape::escape(text).into_owned()
}

fn number(value: f64) -> String {
    format!("{value:?}")
}

/// The text of an `.ssv` file for the given parameters (names `component.variable`).
pub fn ssv_xml(system: &System) -> String {
    let mut xml = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    xml.push_str("<ssv:ParameterSet xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"parameters\">\n  <ssv:Parameters>\n");
    for parameter in &system.parameters {
        let value_type = match parameter.value_type {
            SspType::Enumeration => SspType::Integer,
            other => other,
        };
        xml.push_str(&format!(
            "    <ssv:Parameter name=\"{}\">\n      <ssv:{} value=\"{}\"/>\n    </ssv:Parameter>\n",
            escape(&parameter.full_name()),
            value_type.as_str(),
            escape(&parameter.value)
        ));
    }
    xml.push_str("  </ssv:Parameters>\n</ssv:ParameterSet>\n");
    xml
}

/// The text of SystemStructure.ssd; `parameters_source` is the `.ssv` to bind at system level.
pub fn ssd_xml(system: &System, parameters_source: Option<&str>) -> String {
    let mut xml = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let name = identifier(&system.name);
    let description = match (&system.description, name == system.name) {
        (Some(text), _) => format!(" description=\"{}\"", escape(text)),
        (None, false) => format!(" description=\"{}\"", escape(&system.name)),
        (None, true) => String::new(),
    };
    xml.push_str(&format!(
        "<ssd:SystemStructureDescription xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" xmlns:oms=\"{OMSIMULATOR_NAMESPACE}\" version=\"1.0\" name=\"{name}\"{description} generationTool=\"pamsim\">\n"
    ));
    xml.push_str(&format!("  <ssd:System name=\"{name}\"{description}>\n"));
    if let Some(source) = parameters_source {
        xml.push_str(&format!("    <ssd:ParameterBindings>\n      <ssd:ParameterBinding source=\"{}\"/>\n    </ssd:ParameterBindings>\n", escape(source)));
    }
    xml.push_str("    <ssd:Elements>\n");
    for component in &system.components {
        xml.push_str(&format!(
            "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"{}\">\n",
            escape(&component.name),
            escape(&component.source)
        ));
        if !component.connectors.is_empty() {
            xml.push_str("        <ssd:Connectors>\n");
            for connector in &component.connectors {
                match connector.value_type {
                    Some(value_type) => xml.push_str(&format!(
                        "          <ssd:Connector name=\"{}\" kind=\"{}\">\n            <ssc:{}/>\n          </ssd:Connector>\n",
                        escape(&connector.name),
                        connector.kind.as_str(),
                        value_type.as_str()
                    )),
                    None => xml.push_str(&format!("          <ssd:Connector name=\"{}\" kind=\"{}\"/>\n", escape(&connector.name), connector.kind.as_str())),
                }
            }
            xml.push_str("        </ssd:Connectors>\n");
        }
        xml.push_str("      </ssd:Component>\n");
    }
    xml.push_str("    </ssd:Elements>\n");
    if !system.connections.is_empty() {
        xml.push_str("    <ssd:Connections>\n");
        for connection in &system.connections {
            xml.push_str("      <ssd:Connection");
            if let Some(element) = &connection.start_element {
                xml.push_str(&format!(" startElement=\"{}\"", escape(element)));
            }
            xml.push_str(&format!(
                " startConnector=\"{}\"",
                escape(&connection.start_connector)
            ));
            if let Some(element) = &connection.end_element {
                xml.push_str(&format!(" endElement=\"{}\"", escape(element)));
            }
            xml.push_str(&format!(
                " endConnector=\"{}\"/>\n",
                escape(&connection.end_connector)
            ));
        }
        xml.push_str("    </ssd:Connections>\n");
    }
    // OMSimulator's master for a weakly coupled system; its default step when none is given.
    xml.push_str(&format!(
        "    <ssd:Annotations>\n      <ssc:Annotation type=\"{OMSIMULATOR_ANNOTATION_TYPE}\">\n        <oms:Annotations>\n          <oms:SimulationInformation>\n            <oms:FixedStepMaster description=\"oms-ma\" stepSize=\"{}\"/>\n          </oms:SimulationInformation>\n        </oms:Annotations>\n      </ssc:Annotation>\n    </ssd:Annotations>\n",
        number(system.experiment.step_size.unwrap_or(OMSIMULATOR_DEFAULT_STEP))
    ));
    xml.push_str("  </ssd:System>\n");
    let Experiment {
        start_time,
        stop_time,
        step_size,
    } = system.experiment;
    if start_time.is_some() || stop_time.is_some() || step_size.is_some() {
        xml.push_str("  <ssd:DefaultExperiment");
        if let Some(start) = start_time {
            xml.push_str(&format!(" startTime=\"{}\"", number(start)));
        }
        if let Some(stop) = stop_time {
            xml.push_str(&format!(" stopTime=\"{}\"", number(stop)));
        }
        match step_size {
            Some(step) => xml.push_str(&format!(
                ">\n    <ssd:Annotations>\n      <ssc:Annotation type=\"{STEP_ANNOTATION_TYPE}\">\n        <pamsim:FixedStepMaster xmlns:pamsim=\"urn:pamsim\" stepSize=\"{}\"/>\n      </ssc:Annotation>\n    </ssd:Annotations>\n  </ssd:DefaultExperiment>\n",
                number(step)
            )),
            None => xml.push_str("/>\n"),
        }
    }
    xml.push_str("</ssd:SystemStructureDescription>\n");
    xml
}

/// OMSimulator's own default step size, written when the system has none.
const OMSIMULATOR_DEFAULT_STEP: f64 = 1e-3;

/// Builds an `.ssp` from FMU files: components, connections (explicit or by name) and parameters.
#[derive(Debug, Default)]
pub struct SspWriter {
    /// The system's name: written as an identifier, and as the description when it is none.
    pub name: String,
    /// A human-readable description of the system (default: the name).
    pub description: Option<String>,
    fmus: Vec<(String, PathBuf, ModelDescription)>,
    connections: Vec<Connection>,
    parameters: Vec<(String, String, String)>,
    pub experiment: Experiment,
}

impl SspWriter {
    pub fn new(name: &str) -> SspWriter {
        SspWriter {
            name: name.to_string(),
            ..SspWriter::default()
        }
    }

    /// Adds a component `name` made from the FMU at `path` (copied to `resources/<name>.fmu`).
    pub fn add_fmu(&mut self, name: &str, path: &Path) -> Result<&mut Self> {
        if !is_identifier(name) {
            return Err(Error::Usage(format!(
                "component name `{name}` is not an identifier (a letter or `_`, then letters, digits or `_`; SSP tools such as OMSimulator refuse others), e.g. `{}`",
                identifier(name)
            )));
        }
        if self.fmus.iter().any(|(n, _, _)| n == name) {
            return Err(Error::Usage(format!("component `{name}` given twice")));
        }
        let description = read_model_description_from_fmu(path)?;
        self.fmus
            .push((name.to_string(), path.to_path_buf(), description));
        Ok(self)
    }

    fn description(&self, component: &str) -> Result<&ModelDescription> {
        self.fmus
            .iter()
            .find(|(n, _, _)| n == component)
            .map(|(_, _, d)| d)
            .ok_or_else(|| Error::Usage(format!("no component `{component}`")))
    }

    /// Connects `start_component.output` to `end_component.input`, checking both exist.
    pub fn connect(
        &mut self,
        start: &str,
        output: &str,
        end: &str,
        input: &str,
    ) -> Result<&mut Self> {
        let check = |component: &str, variable: &str, causality: Causality| -> Result<()> {
            let description = self.description(component)?;
            match description.variable(variable) {
                Some(v) if v.causality == causality => Ok(()),
                Some(_) => Err(Error::Usage(format!(
                    "`{component}.{variable}` is not an {causality:?}"
                ))),
                None => Err(Error::Usage(format!(
                    "`{component}` has no variable `{variable}`"
                ))),
            }
        };
        check(start, output, Causality::Output)?;
        check(end, input, Causality::Input)?;
        if self
            .connections
            .iter()
            .any(|c| c.end_element.as_deref() == Some(end) && c.end_connector == input)
        {
            return Err(Error::Usage(format!(
                "input `{end}.{input}` is connected twice"
            )));
        }
        self.connections.push(Connection {
            start_element: Some(start.into()),
            start_connector: output.into(),
            end_element: Some(end.into()),
            end_connector: input.into(),
        });
        Ok(self)
    }

    /// Connects every output of `a` to the same-named input of `b`, and every output of `b` to the
    /// same-named input of `a`. Returns how many connections were made.
    pub fn connect_by_name(&mut self, a: &str, b: &str) -> Result<usize> {
        let mut pairs = Vec::new();
        for (from, to) in [(a, b), (b, a)] {
            let source = self.description(from)?;
            let target = self.description(to)?;
            for variable in source
                .model_variables
                .iter()
                .filter(|v| v.causality == Causality::Output)
            {
                if let Some(input) = target.variable(&variable.name)
                    && input.causality == Causality::Input
                {
                    pairs.push((from.to_string(), variable.name.clone(), to.to_string()));
                }
            }
        }
        let count = pairs.len();
        for (from, name, to) in pairs {
            self.connect(&from, &name, &to, &name)?;
        }
        Ok(count)
    }

    /// Sets a parameter `component.variable=value` (the value is checked against the variable's type).
    pub fn set_parameter(&mut self, full_name: &str, value: &str) -> Result<&mut Self> {
        let (component, variable) = full_name.split_once('.').ok_or_else(|| {
            Error::Usage(format!(
                "parameter `{full_name}` must be component.variable"
            ))
        })?;
        let description = self.description(component)?;
        let scalar = description
            .variable(variable)
            .ok_or_else(|| Error::Usage(format!("`{component}` has no variable `{variable}`")))?;
        fmi_import::Value::parse(scalar.value.base_type(), value)?;
        self.parameters
            .retain(|(c, v, _)| !(c == component && v == variable));
        self.parameters.push((
            component.to_string(),
            variable.to_string(),
            value.to_string(),
        ));
        Ok(self)
    }

    /// The system this writer describes (sources `resources/<component>.fmu`).
    pub fn system(&self) -> Result<System> {
        let mut system = System {
            name: self.name.clone(),
            description: self.description.clone(),
            experiment: self.experiment,
            ..System::default()
        };
        for (name, _, description) in &self.fmus {
            let mut connectors = Vec::new();
            for variable in &description.model_variables {
                let connected_input = variable.causality == Causality::Input
                    && self.connections.iter().any(|c| {
                        c.end_element.as_deref() == Some(name) && c.end_connector == variable.name
                    });
                let connected_output = self.connections.iter().any(|c| {
                    c.start_element.as_deref() == Some(name) && c.start_connector == variable.name
                });
                // OMSimulator cannot import a String connector: declare one only when connected.
                let string = matches!(variable.value, model_description::VariableType::String(_));
                let output =
                    variable.causality == Causality::Output && (!string || connected_output);
                if output || connected_input {
                    connectors.push(Connector {
                        name: variable.name.clone(),
                        kind: if connected_input {
                            ConnectorKind::Input
                        } else {
                            ConnectorKind::Output
                        },
                        value_type: Some(SspType::from_variable(&variable.value)),
                    });
                }
            }
            system.components.push(Component {
                name: name.clone(),
                source: format!("resources/{name}.fmu"),
                connectors,
            });
        }
        system.connections = self.connections.clone();
        for (component, variable, value) in &self.parameters {
            let description = self.description(component)?;
            let value_type = SspType::from_variable(
                &description
                    .variable(variable)
                    .expect("checked in set_parameter")
                    .value,
            );
            system.set_parameter(component, variable, value_type, value);
        }
        Ok(system)
    }

    /// Writes the `.ssp` archive.
    pub fn write(&self, out: &Path) -> Result<()> {
        let system = self.system()?;
        let file = std::fs::File::create(out).map_err(|e| Error::io(out, e))?;
        let mut zip = zip::ZipWriter::new(file);
        let options = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated);
        let zip_error = |e: zip::result::ZipError| Error::System(format!("{}: {e}", out.display()));
        let parameters_source = (!system.parameters.is_empty()).then_some(PARAMETERS_SOURCE);
        zip.start_file("SystemStructure.ssd", options)
            .map_err(zip_error)?;
        zip.write_all(ssd_xml(&system, parameters_source).as_bytes())
            .map_err(|e| Error::io(out, e))?;
        if parameters_source.is_some() {
            zip.start_file(PARAMETERS_SOURCE, options)
                .map_err(zip_error)?;
            zip.write_all(ssv_xml(&system).as_bytes())
                .map_err(|e| Error::io(out, e))?;
        }
        // FMUs are zips already: stored, not compressed again.
        let stored = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Stored);
        for (name, path, _) in &self.fmus {
            zip.start_file(format!("resources/{name}.fmu"), stored)
                .map_err(zip_error)?;
            let bytes =
                fmi_import::user_file::read(path, fmi_import::user_file::ARCHIVE_FILE_LIMIT)?;
            zip.write_all(&bytes).map_err(|e| Error::io(out, e))?;
        }
        zip.finish().map_err(zip_error)?;
        Ok(())
    }
}

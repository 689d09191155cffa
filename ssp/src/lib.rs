//! SSP 1.0 systems: a flat system of FMU components, connections and parameter values.
//!
//! Read from an `.ssp` archive (SystemStructure.ssd plus the FMUs, usually under `resources/`) or a bare
//! `.ssd` (sources relative to its folder). Parameter values come from ParameterBindings, inline
//! (`ssd:ParameterValues/ssv:ParameterSet`) or in an `.ssv` file (`source`, relative to the SSD), at
//! system or component level, with `prefix`. Written by [`SspWriter`] so that FMPy's `simulate_ssp`
//! reads the same file (see the crate README for what FMPy does and does not apply).

/// Why an SSD or SSV with a document type declaration is refused (issue 20 finding 18: an entity
/// bomb, "billion laughs", was accepted): SSP 1.0 files declare none, and entities are not expanded.
pub const DOCTYPE_REFUSED: &str =
    "a <!DOCTYPE> declaration (DTD, entities) is not allowed in an SSP 1.0 file";

pub mod check;
pub mod error;
mod read;
mod ssv;
mod write;

use std::path::{Path, PathBuf};

pub use read::{read_ssd_text, read_ssd_text_with_problems, read_ssv_text};
pub use ssv::{SsvParameter, convert_unit, read_ssv};
pub use write::{SspWriter, identifier, ssd_xml, ssv_xml};

pub use error::{Error, Result};

/// Connector kinds of SSP 1.0 that pamsim uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ConnectorKind {
    Input,
    Output,
    Parameter,
    CalculatedParameter,
    Inout,
    Unspecified,
}

impl ConnectorKind {
    pub fn parse(text: &str) -> ConnectorKind {
        match text {
            "input" => ConnectorKind::Input,
            "output" => ConnectorKind::Output,
            "parameter" => ConnectorKind::Parameter,
            "calculatedParameter" => ConnectorKind::CalculatedParameter,
            "inout" => ConnectorKind::Inout,
            _ => ConnectorKind::Unspecified,
        }
    }
    pub fn as_str(self) -> &'static str {
        match self {
            ConnectorKind::Input => "input",
            ConnectorKind::Output => "output",
            ConnectorKind::Parameter => "parameter",
            ConnectorKind::CalculatedParameter => "calculatedParameter",
            ConnectorKind::Inout => "inout",
            ConnectorKind::Unspecified => "unspecified",
        }
    }
}

/// Value types of SSP connectors and parameters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SspType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

impl SspType {
    pub fn parse(text: &str) -> Option<SspType> {
        Some(match text {
            "Real" => SspType::Real,
            "Integer" => SspType::Integer,
            "Boolean" => SspType::Boolean,
            "String" => SspType::String,
            "Enumeration" => SspType::Enumeration,
            _ => return None,
        })
    }
    pub fn as_str(self) -> &'static str {
        match self {
            SspType::Real => "Real",
            SspType::Integer => "Integer",
            SspType::Boolean => "Boolean",
            SspType::String => "String",
            SspType::Enumeration => "Enumeration",
        }
    }
    pub fn from_variable(value: &model_description::VariableType) -> SspType {
        use model_description::VariableType as V;
        match value {
            V::Real(_) => SspType::Real,
            V::Integer(_) => SspType::Integer,
            V::Boolean(_) => SspType::Boolean,
            V::String(_) => SspType::String,
            V::Enumeration(_) => SspType::Enumeration,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Connector {
    pub name: String,
    pub kind: ConnectorKind,
    pub value_type: Option<SspType>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    pub name: String,
    /// The `source` attribute as written in the SSD (e.g. `resources/plant.fmu`).
    pub source: String,
    pub connectors: Vec<Connector>,
}

/// A connection from an output (start) to an input (end). An element name of `None` is the system.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Connection {
    pub start_element: Option<String>,
    pub start_connector: String,
    pub end_element: Option<String>,
    pub end_connector: String,
}

/// A parameter value: `component` + `variable` and the value's text as in the SSV.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    pub component: String,
    pub variable: String,
    pub value_type: SspType,
    pub value: String,
    /// A Real's SSV `unit`, resolved through its file's `Units` (None: the variable's own unit).
    pub unit: Option<model_description::Unit>,
}

impl Parameter {
    pub fn full_name(&self) -> String {
        format!("{}.{}", self.component, self.variable)
    }
}

/// A fixed-step experiment as stored in the SSD (DefaultExperiment plus pamsim's step annotation).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Experiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub step_size: Option<f64>,
}

/// A system description (the contents of SystemStructure.ssd).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct System {
    pub name: String,
    /// The human-readable description of the system (`description` of the SSD and its System).
    pub description: Option<String>,
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    /// Parameter values in the order they were read; a later value for the same variable wins.
    pub parameters: Vec<Parameter>,
    pub experiment: Experiment,
}

impl System {
    pub fn component(&self, name: &str) -> Option<&Component> {
        self.components.iter().find(|c| c.name == name)
    }

    /// Sets (or replaces) a parameter value, e.g. from `--param controller.learning_rate=0.5`.
    pub fn set_parameter(
        &mut self,
        component: &str,
        variable: &str,
        value_type: SspType,
        value: &str,
    ) {
        self.set_parameter_in(component, variable, value_type, value, None);
    }

    /// [`set_parameter`](Self::set_parameter) of a value in an SSV `unit`.
    pub fn set_parameter_in(
        &mut self,
        component: &str,
        variable: &str,
        value_type: SspType,
        value: &str,
        unit: Option<model_description::Unit>,
    ) {
        self.parameters
            .retain(|p| !(p.component == component && p.variable == variable));
        self.parameters.push(Parameter {
            component: component.into(),
            variable: variable.into(),
            value_type,
            value: value.into(),
            unit,
        });
    }
}

/// A system read from disk, with the folder its sources are resolved in (kept alive for an `.ssp`).
#[derive(Debug)]
pub struct SystemFile {
    pub system: System,
    pub path: PathBuf,
    base: PathBuf,
    _extracted: Option<fmi_import::TempFolder>,
}

impl SystemFile {
    /// Opens an `.ssp` (zip) or a bare `.ssd` file.
    pub fn open(path: impl AsRef<Path>) -> Result<SystemFile> {
        read::open(path.as_ref())
    }

    /// A one-component system made of a single `.fmu` (component named by its model identifier).
    pub fn from_fmu(path: impl AsRef<Path>) -> Result<SystemFile> {
        let path = path.as_ref();
        let description = fmi_import::read_model_description_from_fmu(path)?;
        let name = description
            .co_simulation
            .as_ref()
            .map(|c| c.model_identifier.clone())
            .unwrap_or_else(|| description.model_name.clone());
        let absolute = std::fs::canonicalize(path).map_err(|e| Error::io(path, e))?;
        let experiment = description
            .default_experiment
            .as_ref()
            .map(|d| Experiment {
                start_time: d.start_time,
                stop_time: d.stop_time,
                step_size: d.step_size,
            })
            .unwrap_or_default();
        let system = System {
            name: name.clone(),
            components: vec![Component {
                name,
                source: absolute.to_string_lossy().into_owned(),
                connectors: Vec::new(),
            }],
            experiment,
            ..System::default()
        };
        Ok(SystemFile {
            system,
            path: path.to_path_buf(),
            base: PathBuf::from("/"),
            _extracted: None,
        })
    }

    /// Opens `.fmu` files with [`SystemFile::from_fmu`], anything else with [`SystemFile::open`].
    pub fn open_any(path: impl AsRef<Path>) -> Result<SystemFile> {
        let path = path.as_ref();
        if path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("fmu"))
        {
            SystemFile::from_fmu(path)
        } else {
            SystemFile::open(path)
        }
    }

    /// How errors name a component's FMU: `system.ssp:resources/plant.fmu` inside an archive (not
    /// the temporary folder it is extracted to), else its path.
    pub fn component_display_path(&self, component: &Component) -> PathBuf {
        if self._extracted.is_some() {
            PathBuf::from(format!("{}:{}", self.path.display(), component.source))
        } else {
            self.component_path(component)
        }
    }

    /// Opens a component's FMU; its errors name it by [`SystemFile::component_display_path`].
    pub fn open_component(&self, component: &Component) -> fmi_import::Result<fmi_import::Fmu> {
        fmi_import::Fmu::open_as(
            self.component_path(component),
            self.component_display_path(component),
        )
    }

    /// The absolute location of a component's FMU.
    pub fn component_path(&self, component: &Component) -> PathBuf {
        let source = component
            .source
            .strip_prefix("file:")
            .map(|s| s.trim_start_matches("//"))
            .unwrap_or(&component.source);
        let source = Path::new(source);
        if source.is_absolute() {
            source.to_path_buf()
        } else {
            self.base.join(source)
        }
    }
}

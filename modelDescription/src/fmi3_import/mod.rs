//! FMI 3.0 `modelDescription.xml` as an importer reads it: any exporter's description, with the
//! types of the `fmi-schema` crate (rust-fmi) wherever they read the standard's elements right,
//! and validation by FMI 3.0's own rules ([`Fmi3Description::validation`], in `checks`).
//!
//! Taken from `fmi-schema` 0.8: the interface elements (`ModelExchange`, `CoSimulation`,
//! `ScheduledExecution`), `TypeDefinitions`, `LogCategories`, `DefaultExperiment`, `DisplayUnit`,
//! `ModelStructure` (its `Output`, `ContinuousStateDerivative`, `ClockedState`, `InitialUnknown`
//! and `EventIndicator` with dependencies and their kinds), the integer, Boolean, String,
//! Binary and Clock variables, `Dimension`, and the enums of causality, variability and initial.
//!
//! Written here, because `fmi-schema` 0.8 fails on real descriptions (found on the Reference FMUs
//! v0.0.41, see `tests/fmi3_corpus.rs`):
//! * `Float32`/`Float64` variables: its types lack `quantity`, `unit`, `displayUnit`,
//!   `relativeQuantity`, `unbounded` and `nominal`, and refuse unknown attributes, so the
//!   Reference FMU Roberts (`nominal` on its states) does not parse ("UnknownField { name:
//!   FmiFloat64, field: nominal }"), nor would any FMU that gives a variable its unit;
//! * `Enumeration` variables: its `ModelVariables` has no such element and reads leniently, so
//!   they are dropped without a word (Feedthrough: 35 variables in the file, 33 read);
//! * `BaseUnit`: it names the ampere and kelvin exponents `a` and `k` where the schema says `A`
//!   and `K`, and refuses unknown attributes, so a unit with either does not parse;
//! * hence `UnitDefinitions`, `ModelVariables` and the root element, which hold those.
//!
//! The root element reads leniently (an unknown attribute or element, which the schema does not
//! allow, is skipped); `ModelVariables` refuses an unknown variable element rather than drop it.

mod checks;
mod structure;
mod variables;

use hard_xml::{XmlRead, XmlWrite};

pub use fmi_schema::fmi3 as schema;
pub use variables::{
    EnumerationVariable, Float32Variable, Float64Variable, ModelVariables, Variable, VariableKind,
};

use crate::problem::{Interface, Validation};

/// `fmiModelDescription` of FMI 3.0, as read from any exporter and as this toolkit writes it
/// ([`crate::fmi3::from_fmi2`], also named [`crate::fmi3::Fmi3ModelDescription`]): one set of
/// types for both directions, the attributes in the order they are written.
#[derive(Debug, Default, PartialEq, XmlRead, XmlWrite)]
#[xml(tag = "fmiModelDescription")]
pub struct Fmi3Description {
    /// "3.0" (or a 3.0 development tag such as "3.0-beta.2").
    #[xml(attr = "fmiVersion")]
    pub fmi_version: String,
    /// The name of the model.
    #[xml(attr = "modelName")]
    pub model_name: String,
    /// Passed to fmi3Instantiate*, which checks it against the binary.
    #[xml(attr = "instantiationToken")]
    pub instantiation_token: String,
    /// A brief description of the model.
    #[xml(attr = "description")]
    pub description: Option<String>,
    /// Name and organization of the model author.
    #[xml(attr = "author")]
    pub author: Option<String>,
    /// Version of the model.
    #[xml(attr = "version")]
    pub version: Option<String>,
    /// Copyright of the FMU.
    #[xml(attr = "copyright")]
    pub copyright: Option<String>,
    /// License of the FMU.
    #[xml(attr = "license")]
    pub license: Option<String>,
    /// The tool that generated the XML file.
    #[xml(attr = "generationTool")]
    pub generation_tool: Option<String>,
    /// When the XML file was generated.
    #[xml(attr = "generationDateAndTime")]
    pub generation_date_and_time: Option<String>,
    /// "flat" or "structured".
    #[xml(attr = "variableNamingConvention")]
    pub variable_naming_convention: Option<String>,
    /// Present if the FMU implements Model Exchange.
    #[xml(child = "ModelExchange")]
    pub model_exchange: Option<schema::Fmi3ModelExchange>,
    /// Present if the FMU implements Co-Simulation.
    #[xml(child = "CoSimulation")]
    pub co_simulation: Option<schema::Fmi3CoSimulation>,
    /// Present if the FMU implements Scheduled Execution.
    #[xml(child = "ScheduledExecution")]
    pub scheduled_execution: Option<schema::Fmi3ScheduledExecution>,
    /// The units and their display units.
    #[xml(child = "UnitDefinitions")]
    pub unit_definitions: Option<UnitDefinitions>,
    /// The types variables declare with `declaredType`.
    #[xml(child = "TypeDefinitions")]
    pub type_definitions: Option<schema::TypeDefinitions>,
    /// The log categories of fmi3SetDebugLogging.
    #[xml(child = "LogCategories")]
    pub log_categories: Option<schema::LogCategories>,
    /// Default start, stop, tolerance and step size.
    #[xml(child = "DefaultExperiment")]
    pub default_experiment: Option<schema::DefaultExperiment>,
    /// Every variable of the FMU.
    #[xml(child = "ModelVariables", default)]
    pub model_variables: ModelVariables,
    /// Outputs, state derivatives, clocked states, initial unknowns and event indicators.
    #[xml(child = "ModelStructure", default)]
    pub model_structure: schema::ModelStructure,
}

/// `UnitDefinitions`.
#[derive(Debug, Default, PartialEq, XmlRead, XmlWrite)]
#[xml(tag = "UnitDefinitions")]
pub struct UnitDefinitions {
    /// The units, each named uniquely.
    #[xml(child = "Unit")]
    pub units: Vec<Unit>,
}

/// `Unit`: a unit with its SI base unit exponents and display units.
#[derive(Debug, Default, PartialEq, XmlRead, XmlWrite)]
#[xml(tag = "Unit")]
pub struct Unit {
    /// Name of the unit, as referenced by `unit` attributes.
    #[xml(attr = "name")]
    pub name: String,
    /// The unit in SI base units.
    #[xml(child = "BaseUnit")]
    pub base_unit: Option<BaseUnit>,
    /// Units in which values may be displayed.
    #[xml(child = "DisplayUnit")]
    pub display_units: Vec<schema::DisplayUnit>,
}

/// `BaseUnit`: exponents of the seven SI base units plus rad, and factor/offset (FMI 3.0 section
/// 2.4.3; the attribute names of the schema, `A` and `K` included).
#[derive(Debug, Default, PartialEq, XmlRead, XmlWrite)]
#[xml(tag = "BaseUnit")]
pub struct BaseUnit {
    /// Exponent of kilogram.
    #[xml(attr = "kg")]
    pub kg: Option<i32>,
    /// Exponent of metre.
    #[xml(attr = "m")]
    pub m: Option<i32>,
    /// Exponent of second.
    #[xml(attr = "s")]
    pub s: Option<i32>,
    /// Exponent of ampere.
    #[xml(attr = "A")]
    pub ampere: Option<i32>,
    /// Exponent of kelvin.
    #[xml(attr = "K")]
    pub kelvin: Option<i32>,
    /// Exponent of mole.
    #[xml(attr = "mol")]
    pub mol: Option<i32>,
    /// Exponent of candela.
    #[xml(attr = "cd")]
    pub cd: Option<i32>,
    /// Exponent of radian.
    #[xml(attr = "rad")]
    pub rad: Option<i32>,
    /// value_SI = factor * value + offset (default 1).
    #[xml(attr = "factor")]
    pub factor: Option<f64>,
    /// value_SI = factor * value + offset (default 0).
    #[xml(attr = "offset")]
    pub offset: Option<f64>,
}

impl Fmi3Description {
    /// Reads an FMI 3.0 modelDescription.xml (the limits of [`crate::MAX_MODEL_DESCRIPTION_BYTES`]
    /// and [`crate::MAX_ATTRIBUTES_PER_ELEMENT`] apply). An FMI 2.0 or 1.0 file is refused with
    /// the error that names its version.
    pub fn from_xml(xml: &str) -> Result<Fmi3Description, crate::Error> {
        let version = crate::check_reader_limits(xml)?;
        if let Some(version) = &version
            && crate::standard_of(version)? != 3
        {
            return Err(crate::Error::Version(version.clone()));
        }
        Fmi3Description::from_str(xml.trim_start_matches('\u{feff}'))
            .map_err(|e| crate::Error::Parse(format!("{e:?}")))
    }

    /// The variable with this value reference.
    pub fn variable_by_reference(&self, value_reference: u32) -> Option<&Variable> {
        (self.model_variables.variables.iter()).find(|v| v.value_reference() == value_reference)
    }

    /// The variable with this name.
    pub fn variable(&self, name: &str) -> Option<&Variable> {
        (self.model_variables.variables.iter()).find(|v| v.name() == name)
    }

    /// The model identifier of an interface the description declares.
    pub fn model_identifier(&self, interface: Interface) -> Option<&str> {
        match interface {
            Interface::ModelExchange => (self.model_exchange.as_ref()).map(|m| &m.model_identifier),
            Interface::CoSimulation => (self.co_simulation.as_ref()).map(|c| &c.model_identifier),
            Interface::ScheduledExecution => {
                (self.scheduled_execution.as_ref()).map(|s| &s.model_identifier)
            }
        }
        .map(String::as_str)
    }

    /// The problems by the rules of FMI 3.0 for an importer that means to use `mode` (None:
    /// whichever interface the description offers), split into errors and warnings.
    pub fn validation(&self, mode: Option<Interface>) -> Validation {
        Validation {
            problems: checks::validate(self, mode),
        }
    }
}

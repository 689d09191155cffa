//! FMI 2.0 `modelDescription.xml`: types, writer, reader, GUID and validation; FMI 3.0 reading and
//! validation in [`fmi3_import`], and [`read`], which reads either standard.
//!
//! Validation: [`ModelDescription::validation`] and [`fmi3_import::Fmi3Description::validation`]
//! return a [`Validation`], whose [`Problem`]s are errors (a correct run is impossible: refuse)
//! or warnings (a rule of the standard broken without harm to a run: report and go on), each
//! naming the standard and section of its rule; [`Validation::refuses`] with `strict` refuses on
//! warnings too. [`ModelDescription::validate`] lists all of them, for callers that refuse on any.
//!
//! This file is longer than 700 lines because it holds the serde types of the FMI 2.0 schema,
//! one per element with its documented fields; the checks live in their own modules.
//!
//! The types follow the FMI 2.0 standard (section 2.2, "FMI Description Schema"); the doc comments quote
//! or paraphrase it. One set of serde types serves both directions: [`ModelDescription::to_xml`] writes,
//! [`ModelDescription::from_xml`] reads, and unknown elements (vendor annotations, ModelExchange) are
//! ignored on reading.
//!
//! [`ModelStructure::from_variables`] computes `<Outputs>` and `<InitialUnknowns>` by the standard's rules,
//! and [`guid_for`] hashes the interface, so that the GUID changes whenever the interface changes.
#![forbid(unsafe_code)]

mod any;
pub mod fmi3_import;
pub mod problem;
mod structure;
mod structure_checks;
mod validate;

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

pub use any::{Description, read};
pub use problem::{Interface, Problem, Severity, Validation};
pub use structure::{OutputDependencies, default_initial, initial_unknown_indices};

/// Errors of reading a modelDescription.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The XML does not parse into an FMI 2.0 model description.
    #[error("modelDescription.xml does not parse: {0}")]
    Parse(String),
    /// The file declares an FMI version this reader does not read (see [`Error::Fmi1`] and
    /// [`Error::Fmi3`] for the two it recognises).
    #[error("fmiVersion is \"{0}\", this reader supports \"2.0\" and \"3.0\"")]
    Version(String),
    /// An FMI 1.0 description (`fmiVersion="1.0"`).
    #[error("FMI 1.0 is not supported (fmiVersion=\"{0}\"): only FMI 2.0 and 3.0 are")]
    Fmi1(String),
    /// An FMI 3.0 description given to the FMI 2.0 reader [`ModelDescription::from_xml`]; read it
    /// with [`read`].
    #[error("this is an FMI 3.0 description (fmiVersion=\"{0}\"), not FMI 2.0")]
    Fmi3(String),
    /// The file is larger than a reader limit allows (see [`MAX_MODEL_DESCRIPTION_BYTES`] and
    /// [`MAX_ATTRIBUTES_PER_ELEMENT`]).
    #[error("modelDescription.xml refused: {0}")]
    Limit(String),
}

/// The largest modelDescription.xml [`ModelDescription::from_xml`] reads (64 MiB). FMI 2.0 sets no
/// limit; 64 MiB holds a few hundred thousand variables, and a larger file costs gigabytes to parse.
pub const MAX_MODEL_DESCRIPTION_BYTES: usize = 64 << 20;

/// The most attributes one element may carry (256). The FMI 2.0 schema defines at most 21 on any
/// element; the limit leaves room for vendor attributes and keeps the XML reader's duplicate-attribute
/// check (quadratic in the attributes of one element) cheap: 40 000 attributes on one element took
/// 13 s before this limit (issue 9, item 3).
pub const MAX_ATTRIBUTES_PER_ELEMENT: usize = 256;

/// Refuses a document past the reader's limits, in one linear pass over the XML that does not check
/// attributes for duplicates (the deserializer does that afterwards, on at most
/// [`MAX_ATTRIBUTES_PER_ELEMENT`] per element). Returns the `fmiVersion` attribute of the root
/// element, if it has one.
pub(crate) fn check_reader_limits(xml: &str) -> Result<Option<String>, Error> {
    if xml.len() > MAX_MODEL_DESCRIPTION_BYTES {
        return Err(Error::Limit(format!(
            "{} bytes, more than the limit of {MAX_MODEL_DESCRIPTION_BYTES} bytes",
            xml.len()
        )));
    }
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut version = None;
    let mut root = true;
    loop {
        match reader.read_event() {
            Ok(quick_xml::events::Event::Start(element))
            | Ok(quick_xml::events::Event::Empty(element)) => {
                let count = element.attributes().with_checks(false).count();
                if count > MAX_ATTRIBUTES_PER_ELEMENT {
                    return Err(Error::Limit(format!(
                        "element <{}> at byte {} has {count} attributes, more than the limit of \
                         {MAX_ATTRIBUTES_PER_ELEMENT}",
                        String::from_utf8_lossy(element.name().as_ref()),
                        reader.buffer_position()
                    )));
                }
                if std::mem::take(&mut root) {
                    version = (element.attributes().with_checks(false).flatten())
                        .find(|a| a.key.as_ref() == b"fmiVersion")
                        .map(|a| String::from_utf8_lossy(&a.value).into_owned());
                }
            }
            Ok(quick_xml::events::Event::Eof) => return Ok(version),
            Ok(_) => {}
            // Malformed XML is reported by the deserializer, with its own message.
            Err(_) => return Ok(version),
        }
    }
}

/// The standard a `fmiVersion` names: Ok for "2.0" and FMI 3.0 ("3.0", "3.0.1", ...), the
/// error that names it otherwise.
pub(crate) fn standard_of(version: &str) -> Result<u8, Error> {
    match version.trim() {
        "2.0" => Ok(2),
        v if v.starts_with("1.") => Err(Error::Fmi1(v.into())),
        v if v == "3.0" || v.starts_with("3.0.") || v.starts_with("3.0-") => Ok(3),
        v => Err(Error::Version(v.into())),
    }
}

macro_rules! xml_list {
    ($module:ident, $element:literal, $item:ty) => {
        mod $module {
            use super::*;
            #[derive(Serialize, Deserialize)]
            struct Wrapper {
                #[serde(rename = $element, default)]
                items: Vec<$item>,
            }
            pub fn serialize<S: serde::Serializer>(
                items: &[$item],
                s: S,
            ) -> Result<S::Ok, S::Error> {
                Wrapper {
                    items: items.to_vec(),
                }
                .serialize(s)
            }
            pub fn deserialize<'de, D: serde::Deserializer<'de>>(
                d: D,
            ) -> Result<Vec<$item>, D::Error> {
                Ok(Wrapper::deserialize(d)?.items)
            }
        }
    };
}

xml_list!(unit_list, "Unit", Unit);
xml_list!(type_list, "SimpleType", SimpleType);
xml_list!(category_list, "Category", Category);
xml_list!(variable_list, "ScalarVariable", ScalarVariable);
xml_list!(unknown_list, "Unknown", Unknown);

fn is_false(b: &bool) -> bool {
    !*b
}

/// `fmiModelDescription`: the root element.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename = "fmiModelDescription")]
pub struct ModelDescription {
    /// Version of "FMI for Model Exchange or Co-Simulation" that was used ("2.0").
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    /// The name of the model as used in the modeling environment that generated the XML file.
    #[serde(rename = "@modelName")]
    pub model_name: String,
    /// "Fingerprint" of the XML file content to verify that XML file and C functions are compatible.
    #[serde(rename = "@guid")]
    pub guid: String,
    /// Optional string with a brief description of the model.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    /// Optional string with the name and organization of the model author.
    #[serde(rename = "@author", default, skip_serializing_if = "Option::is_none")]
    pub author: Option<String>,
    /// Optional version of the model.
    #[serde(rename = "@version", default, skip_serializing_if = "Option::is_none")]
    pub version: Option<String>,
    /// Optional name of the tool that generated the XML file.
    #[serde(
        rename = "@generationTool",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub generation_tool: Option<String>,
    /// "flat" or "structured" (default "flat").
    #[serde(
        rename = "@variableNamingConvention",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub variable_naming_convention: Option<String>,
    /// The (fixed) number of event indicators (Model Exchange only).
    #[serde(
        rename = "@numberOfEventIndicators",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub number_of_event_indicators: Option<u32>,
    /// Present if the FMU supports Model Exchange.
    #[serde(
        rename = "ModelExchange",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub model_exchange: Option<ModelExchange>,
    /// Present if the FMU supports Co-Simulation.
    #[serde(
        rename = "CoSimulation",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub co_simulation: Option<CoSimulation>,
    /// A global list of unit and display unit definitions.
    #[serde(
        rename = "UnitDefinitions",
        with = "unit_list",
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub unit_definitions: Vec<Unit>,
    /// A global list of type definitions utilized in ModelVariables.
    #[serde(
        rename = "TypeDefinitions",
        with = "type_list",
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub type_definitions: Vec<SimpleType>,
    /// The log categories the FMU can report, usable in fmi2SetDebugLogging.
    #[serde(
        rename = "LogCategories",
        with = "category_list",
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub log_categories: Vec<Category>,
    /// Default experiment settings.
    #[serde(
        rename = "DefaultExperiment",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub default_experiment: Option<DefaultExperiment>,
    /// The central FMU data structure defining all variables of the FMU that are visible/accessible.
    #[serde(rename = "ModelVariables", with = "variable_list", default)]
    pub model_variables: Vec<ScalarVariable>,
    /// Structure of the model: outputs, derivatives and initial unknowns with their dependencies.
    #[serde(rename = "ModelStructure", default)]
    pub model_structure: ModelStructure,
}

/// `ModelExchange`: the capability flags of a Model Exchange FMU (FMI 2.0, section 3.3.1).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelExchange {
    /// Short class name according to C syntax; the name of the shared library (without `lib`).
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    /// The model needs an external tool to run.
    #[serde(
        rename = "@needsExecutionTool",
        default,
        skip_serializing_if = "is_false"
    )]
    pub needs_execution_tool: bool,
    /// fmi2CompletedIntegratorStep need not be called (the FMU does nothing in it).
    #[serde(
        rename = "@completedIntegratorStepNotNeeded",
        default,
        skip_serializing_if = "is_false"
    )]
    pub completed_integrator_step_not_needed: bool,
    /// The FMU can be instantiated only once per process.
    #[serde(
        rename = "@canBeInstantiatedOnlyOncePerProcess",
        default,
        skip_serializing_if = "is_false"
    )]
    pub can_be_instantiated_only_once_per_process: bool,
    /// The FMU uses its own functions for memory allocation and freeing only.
    #[serde(
        rename = "@canNotUseMemoryManagementFunctions",
        default,
        skip_serializing_if = "is_false"
    )]
    pub can_not_use_memory_management_functions: bool,
    /// fmi2GetFMUstate, fmi2SetFMUstate and fmi2FreeFMUstate are supported.
    #[serde(rename = "@canGetAndSetFMUstate", default)]
    pub can_get_and_set_fmu_state: bool,
    /// fmi2SerializedFMUstateSize, fmi2SerializeFMUstate and fmi2DeSerializeFMUstate are supported.
    #[serde(rename = "@canSerializeFMUstate", default)]
    pub can_serialize_fmu_state: bool,
    /// fmi2GetDirectionalDerivative is supported.
    #[serde(
        rename = "@providesDirectionalDerivative",
        default,
        skip_serializing_if = "is_false"
    )]
    pub provides_directional_derivative: bool,
}

/// `CoSimulation`: the capability flags of a Co-Simulation FMU.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CoSimulation {
    /// Short class name according to C syntax; the name of the shared library (without `lib`).
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    /// The slave needs an external tool to run.
    #[serde(
        rename = "@needsExecutionTool",
        default,
        skip_serializing_if = "is_false"
    )]
    pub needs_execution_tool: bool,
    /// The slave can handle variable communication step size.
    #[serde(
        rename = "@canHandleVariableCommunicationStepSize",
        default,
        skip_serializing_if = "is_false"
    )]
    pub can_handle_variable_communication_step_size: bool,
    /// The slave can interpolate continuous inputs.
    #[serde(
        rename = "@canInterpolateInputs",
        default,
        skip_serializing_if = "is_false"
    )]
    pub can_interpolate_inputs: bool,
    /// The slave can provide derivatives of the outputs up to this order.
    #[serde(rename = "@maxOutputDerivativeOrder", default)]
    pub max_output_derivative_order: u32,
    /// The slave can run fmi2DoStep asynchronously (the standard's spelling).
    #[serde(
        rename = "@canRunAsynchronuously",
        default,
        skip_serializing_if = "is_false"
    )]
    pub can_run_asynchronuously: bool,
    /// The FMU can be instantiated only once per process.
    #[serde(
        rename = "@canBeInstantiatedOnlyOncePerProcess",
        default,
        skip_serializing_if = "is_false"
    )]
    pub can_be_instantiated_only_once_per_process: bool,
    /// The FMU uses its own functions for memory allocation and freeing only.
    #[serde(
        rename = "@canNotUseMemoryManagementFunctions",
        default,
        skip_serializing_if = "is_false"
    )]
    pub can_not_use_memory_management_functions: bool,
    /// fmi2GetFMUstate, fmi2SetFMUstate and fmi2FreeFMUstate are supported.
    #[serde(rename = "@canGetAndSetFMUstate", default)]
    pub can_get_and_set_fmu_state: bool,
    /// fmi2SerializedFMUstateSize, fmi2SerializeFMUstate and fmi2DeSerializeFMUstate are supported.
    #[serde(rename = "@canSerializeFMUstate", default)]
    pub can_serialize_fmu_state: bool,
    /// fmi2GetDirectionalDerivative is supported.
    #[serde(
        rename = "@providesDirectionalDerivative",
        default,
        skip_serializing_if = "is_false"
    )]
    pub provides_directional_derivative: bool,
}

/// `Unit`: a unit with its SI base unit exponents and display units.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Unit {
    /// Name of the unit, as referenced by `unit` attributes.
    #[serde(rename = "@name")]
    pub name: String,
    /// The unit in SI base units: value_SI = factor * value + offset.
    #[serde(rename = "BaseUnit", default, skip_serializing_if = "Option::is_none")]
    pub base_unit: Option<BaseUnit>,
    /// Units in which values may be displayed: value_display = factor * value + offset.
    #[serde(rename = "DisplayUnit", default, skip_serializing_if = "Vec::is_empty")]
    pub display_units: Vec<DisplayUnit>,
}

/// `BaseUnit`: exponents of the seven SI base units plus rad, and factor/offset.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BaseUnit {
    /// Exponent of kilogram.
    #[serde(rename = "@kg", default, skip_serializing_if = "Option::is_none")]
    pub kg: Option<i32>,
    /// Exponent of metre.
    #[serde(rename = "@m", default, skip_serializing_if = "Option::is_none")]
    pub m: Option<i32>,
    /// Exponent of second.
    #[serde(rename = "@s", default, skip_serializing_if = "Option::is_none")]
    pub s: Option<i32>,
    /// Exponent of ampere.
    #[serde(rename = "@A", default, skip_serializing_if = "Option::is_none")]
    pub ampere: Option<i32>,
    /// Exponent of kelvin.
    #[serde(rename = "@K", default, skip_serializing_if = "Option::is_none")]
    pub kelvin: Option<i32>,
    /// Exponent of mole.
    #[serde(rename = "@mol", default, skip_serializing_if = "Option::is_none")]
    pub mol: Option<i32>,
    /// Exponent of candela.
    #[serde(rename = "@cd", default, skip_serializing_if = "Option::is_none")]
    pub cd: Option<i32>,
    /// Exponent of radian.
    #[serde(rename = "@rad", default, skip_serializing_if = "Option::is_none")]
    pub rad: Option<i32>,
    /// value_SI = factor * value + offset (default 1).
    #[serde(rename = "@factor", default, skip_serializing_if = "Option::is_none")]
    pub factor: Option<f64>,
    /// value_SI = factor * value + offset (default 0).
    #[serde(rename = "@offset", default, skip_serializing_if = "Option::is_none")]
    pub offset: Option<f64>,
}

/// `DisplayUnit`: value_display = factor * value_unit + offset.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(rename = "DisplayUnit")]
pub struct DisplayUnit {
    /// Name of the display unit, as referenced by `displayUnit` attributes.
    #[serde(rename = "@name")]
    pub name: String,
    /// Factor (default 1).
    #[serde(rename = "@factor", default, skip_serializing_if = "Option::is_none")]
    pub factor: Option<f64>,
    /// Offset (default 0).
    #[serde(rename = "@offset", default, skip_serializing_if = "Option::is_none")]
    pub offset: Option<f64>,
}

/// `SimpleType`: a named type definition that variables refer to with `declaredType`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SimpleType {
    /// Name of the type, unique among the type definitions.
    #[serde(rename = "@name")]
    pub name: String,
    /// Description of the type.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    /// The base type and its attributes.
    #[serde(rename = "$value")]
    pub kind: SimpleTypeKind,
}

/// The base type of a [`SimpleType`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum SimpleTypeKind {
    /// A Real type with quantity and unit.
    Real(RealTypeDefinition),
    /// An Integer type.
    Integer(IntegerTypeDefinition),
    /// A Boolean type.
    Boolean(EmptyTypeDefinition),
    /// A String type.
    String(EmptyTypeDefinition),
    /// An Enumeration with its items.
    Enumeration(EnumerationTypeDefinition),
}

/// Attributes of a Real type definition.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RealTypeDefinition {
    /// Physical quantity of the variable, e.g. "Angle".
    #[serde(rename = "@quantity", default, skip_serializing_if = "Option::is_none")]
    pub quantity: Option<String>,
    /// Unit of the variable, defined in UnitDefinitions.
    #[serde(rename = "@unit", default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
    /// Default display unit.
    #[serde(
        rename = "@displayUnit",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub display_unit: Option<String>,
    /// Minimum value.
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<f64>,
    /// Maximum value.
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<f64>,
}

/// Attributes of an Integer type definition.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct IntegerTypeDefinition {
    /// Physical quantity.
    #[serde(rename = "@quantity", default, skip_serializing_if = "Option::is_none")]
    pub quantity: Option<String>,
    /// Minimum value.
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<i32>,
    /// Maximum value.
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<i32>,
}

/// Boolean and String type definitions carry no attributes.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EmptyTypeDefinition {}

/// An Enumeration type definition: its quantity and items.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EnumerationTypeDefinition {
    /// Physical quantity.
    #[serde(rename = "@quantity", default, skip_serializing_if = "Option::is_none")]
    pub quantity: Option<String>,
    /// The items; their values are unique.
    #[serde(rename = "Item", default)]
    pub items: Vec<EnumerationItem>,
}

/// One `Item` of an Enumeration.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EnumerationItem {
    /// Name of the item, unique within the enumeration.
    #[serde(rename = "@name")]
    pub name: String,
    /// The Integer value of the item.
    #[serde(rename = "@value")]
    pub value: i32,
    /// Description of the item.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
}

/// `Category`: a log category that fmi2SetDebugLogging accepts.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Category {
    /// Name of the category.
    #[serde(rename = "@name")]
    pub name: String,
    /// What the category logs.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
}

/// `DefaultExperiment`: default start, stop, tolerance and step size.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct DefaultExperiment {
    /// Default start time of the simulation.
    #[serde(
        rename = "@startTime",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub start_time: Option<f64>,
    /// Default stop time of the simulation.
    #[serde(rename = "@stopTime", default, skip_serializing_if = "Option::is_none")]
    pub stop_time: Option<f64>,
    /// Default relative integration tolerance.
    #[serde(
        rename = "@tolerance",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub tolerance: Option<f64>,
    /// Default communication step size (Co-Simulation).
    #[serde(rename = "@stepSize", default, skip_serializing_if = "Option::is_none")]
    pub step_size: Option<f64>,
}

/// `causality`: how the variable is visible from the outside of the model.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Causality {
    /// Independent parameter: a data value that is constant during the simulation.
    Parameter,
    /// A data value that is constant during the simulation and is computed during initialization.
    CalculatedParameter,
    /// The variable value can be provided from another model or slave.
    Input,
    /// The variable value can be used by another model or slave.
    Output,
    /// Local variable, calculated from other variables (the default).
    #[default]
    Local,
    /// The independent variable (usually "time").
    Independent,
}

/// `variability`: the time instants when a variable can change its value.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Variability {
    /// The value of the variable never changes.
    Constant,
    /// The value is fixed after initialization.
    Fixed,
    /// The value is constant between external events (may be changed by fmi2SetXXX in Event Mode / between steps).
    Tunable,
    /// The value changes only at event instants (CS: at communication points).
    Discrete,
    /// Only a Real variable can be continuous (the default).
    #[default]
    Continuous,
}

/// `initial`: how the variable is initialized.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Initial {
    /// Initialized with the start value.
    Exact,
    /// Iteration variable that starts with the start value.
    Approx,
    /// Calculated from other variables during initialization.
    Calculated,
}

/// `ScalarVariable`: one variable of the model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ScalarVariable {
    /// The full, unique name of the variable.
    #[serde(rename = "@name")]
    pub name: String,
    /// A handle of the variable to efficiently identify the variable value in the C functions.
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    /// An optional description string.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    /// Causality (default local).
    #[serde(rename = "@causality", default)]
    pub causality: Causality,
    /// Variability (default continuous).
    #[serde(rename = "@variability", default)]
    pub variability: Variability,
    /// Initial (default depends on causality and variability, see [`default_initial`]).
    #[serde(rename = "@initial", default, skip_serializing_if = "Option::is_none")]
    pub initial: Option<Initial>,
    /// The type of the variable and its type-specific attributes.
    #[serde(rename = "$value")]
    pub value: VariableType,
}

/// The type element of a [`ScalarVariable`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum VariableType {
    /// `Real`.
    Real(RealType),
    /// `Integer`.
    Integer(IntegerType),
    /// `Boolean`.
    Boolean(BooleanType),
    /// `String`.
    String(StringType),
    /// `Enumeration` (accessed through the Integer functions).
    Enumeration(EnumerationType),
}

/// The four base types of the C API.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BaseType {
    /// fmi2Real.
    Real,
    /// fmi2Integer (Integer and Enumeration variables).
    Integer,
    /// fmi2Boolean.
    Boolean,
    /// fmi2String.
    String,
}

impl VariableType {
    /// The C API base type through which the variable is accessed.
    pub fn base_type(&self) -> BaseType {
        match self {
            VariableType::Real(_) => BaseType::Real,
            VariableType::Integer(_) | VariableType::Enumeration(_) => BaseType::Integer,
            VariableType::Boolean(_) => BaseType::Boolean,
            VariableType::String(_) => BaseType::String,
        }
    }

    /// The start value as text, if there is one.
    pub fn start_string(&self) -> Option<String> {
        match self {
            VariableType::Real(r) => r.start.map(|v| v.to_string()),
            VariableType::Integer(i) => i.start.map(|v| v.to_string()),
            VariableType::Enumeration(e) => e.start.map(|v| v.to_string()),
            VariableType::Boolean(b) => b.start.map(|v| v.to_string()),
            VariableType::String(s) => s.start.clone(),
        }
    }

    /// The declared type, if any.
    pub fn declared_type(&self) -> Option<&str> {
        match self {
            VariableType::Real(r) => r.declared_type.as_deref(),
            VariableType::Integer(i) => i.declared_type.as_deref(),
            VariableType::Enumeration(e) => Some(&e.declared_type),
            VariableType::Boolean(b) => b.declared_type.as_deref(),
            VariableType::String(s) => s.declared_type.as_deref(),
        }
    }
}

/// Attributes of a `Real` variable.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RealType {
    /// Name of a type defined in TypeDefinitions.
    #[serde(
        rename = "@declaredType",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub declared_type: Option<String>,
    /// Physical quantity, e.g. "Angle".
    #[serde(rename = "@quantity", default, skip_serializing_if = "Option::is_none")]
    pub quantity: Option<String>,
    /// Unit, defined in UnitDefinitions.
    #[serde(rename = "@unit", default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
    /// Default display unit, defined with the unit.
    #[serde(
        rename = "@displayUnit",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub display_unit: Option<String>,
    /// Minimum value.
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<f64>,
    /// Maximum value.
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<f64>,
    /// Nominal value.
    #[serde(rename = "@nominal", default, skip_serializing_if = "Option::is_none")]
    pub nominal: Option<f64>,
    /// Initial or guess value.
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<f64>,
    /// Index (1-based) of the variable whose derivative this is.
    #[serde(
        rename = "@derivative",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub derivative: Option<u32>,
}

/// Attributes of an `Integer` variable.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct IntegerType {
    /// Name of a type defined in TypeDefinitions.
    #[serde(
        rename = "@declaredType",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub declared_type: Option<String>,
    /// Minimum value.
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<i32>,
    /// Maximum value.
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<i32>,
    /// Initial or guess value.
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<i32>,
}

/// Attributes of a `Boolean` variable.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BooleanType {
    /// Name of a type defined in TypeDefinitions.
    #[serde(
        rename = "@declaredType",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub declared_type: Option<String>,
    /// Initial or guess value.
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<bool>,
}

/// Attributes of a `String` variable.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StringType {
    /// Name of a type defined in TypeDefinitions.
    #[serde(
        rename = "@declaredType",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub declared_type: Option<String>,
    /// Initial or guess value.
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<String>,
}

/// Attributes of an `Enumeration` variable.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EnumerationType {
    /// Name of the Enumeration type defined in TypeDefinitions (required).
    #[serde(rename = "@declaredType")]
    pub declared_type: String,
    /// Minimum value.
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<i32>,
    /// Maximum value.
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<i32>,
    /// Initial or guess value.
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<i32>,
}

/// `ModelStructure`: outputs, derivatives and initial unknowns, each with its dependencies.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelStructure {
    /// All variables with causality "output", in the order of ModelVariables.
    #[serde(
        rename = "Outputs",
        with = "unknown_list",
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub outputs: Vec<Unknown>,
    /// The state derivatives (Model Exchange; optional in Co-Simulation).
    #[serde(
        rename = "Derivatives",
        with = "unknown_list",
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub derivatives: Vec<Unknown>,
    /// The unknowns of initialization mode, sorted by index.
    #[serde(
        rename = "InitialUnknowns",
        with = "unknown_list",
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub initial_unknowns: Vec<Unknown>,
}

/// `Unknown`: a variable of the model structure and what it depends on.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Unknown {
    /// 1-based index of the variable in ModelVariables.
    #[serde(rename = "@index")]
    pub index: u32,
    /// 1-based indices of the knowns it depends on; absent means "depends on all knowns",
    /// empty means "depends on none".
    #[serde(
        rename = "@dependencies",
        default,
        skip_serializing_if = "Option::is_none",
        with = "index_list"
    )]
    pub dependencies: Option<Vec<u32>>,
}

mod index_list {
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(v: &Option<Vec<u32>>, s: S) -> Result<S::Ok, S::Error> {
        match v {
            Some(list) => {
                let text: Vec<String> = list.iter().map(u32::to_string).collect();
                s.serialize_str(&text.join(" "))
            }
            None => s.serialize_none(),
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<Vec<u32>>, D::Error> {
        let text: Option<String> = Option::deserialize(d)?;
        match text {
            None => Ok(None),
            Some(t) => t
                .split_whitespace()
                .map(|w| w.parse::<u32>().map_err(serde::de::Error::custom))
                .collect::<Result<Vec<_>, _>>()
                .map(Some),
        }
    }
}

impl ModelDescription {
    /// Reads a modelDescription.xml.
    ///
    /// Refused with [`Error::Limit`]: a document larger than [`MAX_MODEL_DESCRIPTION_BYTES`] or an
    /// element with more than [`MAX_ATTRIBUTES_PER_ELEMENT`] attributes.
    pub fn from_xml(xml: &str) -> Result<ModelDescription, Error> {
        // The version first: an FMI 1.0 or 3.0 file fails the FMI 2.0 types with a message
        // about a missing field, not about its version.
        if let Some(version) = check_reader_limits(xml)?
            && standard_of(&version)? == 3
        {
            return Err(Error::Fmi3(version));
        }
        let md: ModelDescription =
            quick_xml::de::from_str(xml).map_err(|e| Error::Parse(e.to_string()))?;
        if md.fmi_version != "2.0" {
            return Err(Error::Version(md.fmi_version));
        }
        Ok(md)
    }

    /// Writes the modelDescription.xml (UTF-8, with XML declaration, indented by two spaces).
    pub fn to_xml(&self) -> String {
        let mut body = String::new();
        let mut ser = quick_xml::se::Serializer::new(&mut body);
        ser.indent(' ', 2);
        self.serialize(ser)
            .expect("a ModelDescription always serializes");
        format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
    }

    /// The variable with this name.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.model_variables.iter().find(|v| v.name == name)
    }

    /// The variable of this base type and value reference.
    pub fn variable_by_reference(
        &self,
        base: BaseType,
        value_reference: u32,
    ) -> Option<&ScalarVariable> {
        self.model_variables
            .iter()
            .find(|v| v.value.base_type() == base && v.value_reference == value_reference)
    }

    /// Every problem the standard's rules find in this description, errors and warnings (empty:
    /// valid). For an importer that refuses on every problem (the exporter's own check, `fmu-pack`,
    /// `--strict`); an importer that runs with warnings uses [`ModelDescription::validation`].
    pub fn validate(&self) -> Vec<Problem> {
        validate::validate(self, None)
    }

    /// The problems for an importer that means to use `mode` (None: whichever interface the
    /// description offers), split into errors and warnings (see [`Validation::refuses`]).
    ///
    /// With a mode, its missing interface element is an error, and a `<Derivatives>` that cannot
    /// be mapped onto the continuous states is an error for Model Exchange and a warning for
    /// Co-Simulation. The GUID against the binary, and the binary for the platform, are the
    /// importer's to check.
    pub fn validation(&self, mode: Option<Interface>) -> Validation {
        Validation {
            problems: validate::validate(self, mode),
        }
    }
}

/// The GUID of an interface: a SHA-256 over everything a tool can see of it (model identifier, units,
/// types, variables), printed in the 8-4-4-4-12 form. It changes whenever the interface changes.
pub fn guid_for(model_identifier: &str, md: &ModelDescription) -> String {
    let mut hasher = Sha256::new();
    hasher.update(model_identifier.as_bytes());
    let mut canonical = md.clone();
    canonical.guid = String::new();
    canonical.generation_tool = None;
    canonical.description = None;
    hasher.update(canonical.to_xml().as_bytes());
    let digest = hasher.finalize();
    let hex: String = digest.iter().take(16).map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

#[cfg(test)]
mod tests;

//! The elements of an FMI 3.0 description that this crate writes itself (see the parent module for
//! why), holding `fmi-schema`'s types for everything else.

use hard_xml::{XmlRead, XmlWrite};

use super::schema;
use fmi_schema::utils::AttrList;

/// `fmiModelDescription` of FMI 3.0 (the elements this toolkit writes and reads).
#[derive(Debug, Default, PartialEq, XmlRead, XmlWrite)]
#[xml(
    tag = "fmiModelDescription",
    strict(unknown_attribute, unknown_element)
)]
pub struct Fmi3ModelDescription {
    /// "3.0".
    #[xml(attr = "fmiVersion")]
    pub fmi_version: String,
    /// The name of the model.
    #[xml(attr = "modelName")]
    pub model_name: String,
    /// Checked by fmi3Instantiate*: the FMU and its description belong together.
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
    /// Name of the tool that generated the XML file.
    #[xml(attr = "generationTool")]
    pub generation_tool: Option<String>,
    /// "flat" or "structured".
    #[xml(attr = "variableNamingConvention")]
    pub variable_naming_convention: Option<String>,
    /// Present if the FMU supports Model Exchange.
    #[xml(child = "ModelExchange")]
    pub model_exchange: Option<schema::Fmi3ModelExchange>,
    /// Present if the FMU supports Co-Simulation.
    #[xml(child = "CoSimulation")]
    pub co_simulation: Option<schema::Fmi3CoSimulation>,
    /// Units and display units.
    #[xml(child = "UnitDefinitions")]
    pub unit_definitions: Option<UnitDefinitions>,
    /// Types used by the variables (units of Float64, items of Enumeration).
    #[xml(child = "TypeDefinitions")]
    pub type_definitions: Option<schema::TypeDefinitions>,
    /// Categories for fmi3SetDebugLogging.
    #[xml(child = "LogCategories")]
    pub log_categories: Option<schema::LogCategories>,
    /// Default start, stop and step.
    #[xml(child = "DefaultExperiment")]
    pub default_experiment: Option<schema::DefaultExperiment>,
    /// The variables.
    #[xml(child = "ModelVariables", default)]
    pub model_variables: ModelVariables,
    /// Outputs and initial unknowns with their dependencies (by value reference).
    #[xml(child = "ModelStructure", default)]
    pub model_structure: schema::ModelStructure,
}

/// `UnitDefinitions`.
#[derive(Debug, Default, PartialEq, XmlRead, XmlWrite)]
#[xml(tag = "UnitDefinitions", strict(unknown_attribute, unknown_element))]
pub struct UnitDefinitions {
    /// The units.
    #[xml(child = "Unit")]
    pub units: Vec<Unit>,
}

/// `Unit`: a unit with its SI base-unit exponents and display units.
#[derive(Debug, Default, PartialEq, XmlRead, XmlWrite)]
#[xml(tag = "Unit", strict(unknown_attribute, unknown_element))]
pub struct Unit {
    /// Name of the unit (as used in `unit` attributes).
    #[xml(attr = "name")]
    pub name: String,
    /// The unit in SI base units.
    #[xml(child = "BaseUnit")]
    pub base_unit: Option<BaseUnit>,
    /// Units to show values in.
    #[xml(child = "DisplayUnit")]
    pub display_units: Vec<schema::DisplayUnit>,
}

/// `BaseUnit`: value_SI = factor · value + offset, in kg^kg · m^m · s^s · A^A · K^K · mol^mol · cd^cd ·
/// rad^rad.
#[derive(Debug, Default, PartialEq, XmlRead, XmlWrite)]
#[xml(tag = "BaseUnit", strict(unknown_attribute, unknown_element))]
pub struct BaseUnit {
    /// Exponent of kg.
    #[xml(attr = "kg")]
    pub kg: Option<i32>,
    /// Exponent of m.
    #[xml(attr = "m")]
    pub m: Option<i32>,
    /// Exponent of s.
    #[xml(attr = "s")]
    pub s: Option<i32>,
    /// Exponent of A (ampere).
    #[xml(attr = "A")]
    pub ampere: Option<i32>,
    /// Exponent of K (kelvin).
    #[xml(attr = "K")]
    pub kelvin: Option<i32>,
    /// Exponent of mol.
    #[xml(attr = "mol")]
    pub mol: Option<i32>,
    /// Exponent of cd.
    #[xml(attr = "cd")]
    pub cd: Option<i32>,
    /// Exponent of rad.
    #[xml(attr = "rad")]
    pub rad: Option<i32>,
    /// Factor (default 1).
    #[xml(attr = "factor")]
    pub factor: Option<f64>,
    /// Offset (default 0).
    #[xml(attr = "offset")]
    pub offset: Option<f64>,
}

/// `ModelVariables` of FMI 3.0, with the variable kinds this toolkit uses.
#[derive(Debug, Default, PartialEq, XmlRead, XmlWrite)]
#[xml(tag = "ModelVariables", strict(unknown_attribute, unknown_element))]
pub struct ModelVariables {
    /// The variables, in order.
    #[xml(
        child = "Float64",
        child = "Int32",
        child = "Boolean",
        child = "String",
        child = "Enumeration"
    )]
    pub variables: Vec<Variable>,
}

/// One variable.
#[derive(Debug, PartialEq, XmlRead, XmlWrite)]
pub enum Variable {
    /// `Float64`.
    #[xml(tag = "Float64")]
    Float64(schema::FmiFloat64),
    /// `Int32`.
    #[xml(tag = "Int32")]
    Int32(schema::FmiInt32),
    /// `Boolean`.
    #[xml(tag = "Boolean")]
    Boolean(schema::FmiBoolean),
    /// `String`.
    #[xml(tag = "String")]
    String(schema::FmiString),
    /// `Enumeration` (accessed with fmi3GetInt64/fmi3SetInt64).
    #[xml(tag = "Enumeration")]
    Enumeration(Enumeration),
}

/// `Enumeration`: a variable whose values are the items of its declared `EnumerationType`.
#[derive(Debug, Default, PartialEq, XmlRead, XmlWrite)]
#[xml(tag = "Enumeration", strict(unknown_attribute, unknown_element))]
pub struct Enumeration {
    /// The full, unique name of the variable.
    #[xml(attr = "name")]
    pub name: String,
    /// Its value reference.
    #[xml(attr = "valueReference")]
    pub value_reference: u32,
    /// What it is.
    #[xml(attr = "description")]
    pub description: Option<String>,
    /// Causality (default local).
    #[xml(attr = "causality")]
    pub causality: Option<schema::Causality>,
    /// Variability (default discrete).
    #[xml(attr = "variability")]
    pub variability: Option<schema::Variability>,
    /// The `EnumerationType` with the items.
    #[xml(attr = "declaredType")]
    pub declared_type: String,
    /// Initial.
    #[xml(attr = "initial")]
    pub initial: Option<schema::Initial>,
    /// Smallest item value allowed.
    #[xml(attr = "min")]
    pub min: Option<i64>,
    /// Largest item value allowed.
    #[xml(attr = "max")]
    pub max: Option<i64>,
    /// Start value(s).
    #[xml(attr = "start")]
    pub start: Option<AttrList<i64>>,
}

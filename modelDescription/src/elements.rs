//! The FMI 2.0 schema's elements around the variables (section 2.2): the root
//! `fmiModelDescription`, `ModelExchange` and `CoSimulation`, units, type definitions, log
//! categories and the default experiment. The doc strings quote or paraphrase the standard.

use serde::{Deserialize, Serialize};

use crate::{ModelStructure, ScalarVariable};

xml_element! {
    /// `fmiModelDescription`: the root element.
    #[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
    #[serde(rename = "fmiModelDescription")]
    pub struct ModelDescription {
        req fmi_version: String = "@fmiVersion", "Version of \"FMI for Model Exchange or Co-Simulation\" that was used (\"2.0\").";
        req model_name: String = "@modelName", "The name of the model as used in the modeling environment that generated the XML file.";
        req guid: String = "@guid", "\"Fingerprint\" of the XML file content to verify that XML file and C functions are compatible.";
        opt description: Option<String> = "@description", "Optional string with a brief description of the model.";
        opt author: Option<String> = "@author", "Optional string with the name and organization of the model author.";
        opt version: Option<String> = "@version", "Optional version of the model.";
        opt generation_tool: Option<String> = "@generationTool", "Optional name of the tool that generated the XML file.";
        opt variable_naming_convention: Option<String> = "@variableNamingConvention", "\"flat\" or \"structured\" (default \"flat\").";
        opt number_of_event_indicators: Option<u32> = "@numberOfEventIndicators", "The (fixed) number of event indicators (Model Exchange only).";
        opt model_exchange: Option<ModelExchange> = "ModelExchange", "Present if the FMU supports Model Exchange.";
        opt co_simulation: Option<CoSimulation> = "CoSimulation", "Present if the FMU supports Co-Simulation.";
        many unit_definitions: Vec<Unit> = "UnitDefinitions" with "crate::xml::unit_list", "A global list of unit and display unit definitions.";
        many type_definitions: Vec<SimpleType> = "TypeDefinitions" with "crate::xml::type_list", "A global list of type definitions utilized in ModelVariables.";
        many log_categories: Vec<Category> = "LogCategories" with "crate::xml::category_list", "The log categories the FMU can report, usable in fmi2SetDebugLogging.";
        opt default_experiment: Option<DefaultExperiment> = "DefaultExperiment", "Default experiment settings.";
        dflt model_variables: Vec<ScalarVariable> = "ModelVariables" with "crate::xml::variable_list", "The central FMU data structure defining all variables of the FMU that are visible/accessible.";
        dflt model_structure: ModelStructure = "ModelStructure", "Structure of the model: outputs, derivatives and initial unknowns with their dependencies.";
    }
}

xml_element! {
    /// `ModelExchange`: the capability flags of a Model Exchange FMU (FMI 2.0, section 3.3.1).
    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct ModelExchange {
        ..interface_head;
        flag completed_integrator_step_not_needed: bool = "@completedIntegratorStepNotNeeded", "fmi2CompletedIntegratorStep need not be called (the FMU does nothing in it).";
        ..interface_tail;
    }
}

xml_element! {
    /// `CoSimulation`: the capability flags of a Co-Simulation FMU.
    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct CoSimulation {
        ..interface_head;
        flag can_handle_variable_communication_step_size: bool = "@canHandleVariableCommunicationStepSize", "The slave can handle variable communication step size.";
        flag can_interpolate_inputs: bool = "@canInterpolateInputs", "The slave can interpolate continuous inputs.";
        dflt max_output_derivative_order: u32 = "@maxOutputDerivativeOrder", "The slave can provide derivatives of the outputs up to this order.";
        flag can_run_asynchronuously: bool = "@canRunAsynchronuously", "The slave can run fmi2DoStep asynchronously (the standard's spelling).";
        ..interface_tail;
    }
}

xml_element! {
    /// `Unit`: a unit with its SI base unit exponents and display units.
    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct Unit {
        req name: String = "@name", "Name of the unit, as referenced by `unit` attributes.";
        opt base_unit: Option<BaseUnit> = "BaseUnit", "The unit in SI base units: value_SI = factor * value + offset.";
        many display_units: Vec<DisplayUnit> = "DisplayUnit", "Units in which values may be displayed: value_display = factor * value + offset.";
    }
}

xml_element! {
    /// `BaseUnit`: exponents of the seven SI base units plus rad, and factor/offset.
    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct BaseUnit {
        opt kg: Option<i32> = "@kg", "Exponent of kilogram.";
        opt m: Option<i32> = "@m", "Exponent of metre.";
        opt s: Option<i32> = "@s", "Exponent of second.";
        opt ampere: Option<i32> = "@A", "Exponent of ampere.";
        opt kelvin: Option<i32> = "@K", "Exponent of kelvin.";
        opt mol: Option<i32> = "@mol", "Exponent of mole.";
        opt cd: Option<i32> = "@cd", "Exponent of candela.";
        opt rad: Option<i32> = "@rad", "Exponent of radian.";
        opt factor: Option<f64> = "@factor", "value_SI = factor * value + offset (default 1).";
        opt offset: Option<f64> = "@offset", "value_SI = factor * value + offset (default 0).";
    }
}

xml_element! {
    /// `DisplayUnit`: value_display = factor * value_unit + offset.
    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    #[serde(rename = "DisplayUnit")]
    pub struct DisplayUnit {
        req name: String = "@name", "Name of the display unit, as referenced by `displayUnit` attributes.";
        opt factor: Option<f64> = "@factor", "Factor (default 1).";
        opt offset: Option<f64> = "@offset", "Offset (default 0).";
    }
}

xml_element! {
    /// `SimpleType`: a named type definition that variables refer to with `declaredType`.
    #[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
    pub struct SimpleType {
        req name: String = "@name", "Name of the type, unique among the type definitions.";
        opt description: Option<String> = "@description", "Description of the type.";
        req kind: SimpleTypeKind = "$value", "The base type and its attributes.";
    }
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

xml_element! {
    /// Attributes of a Real type definition.
    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct RealTypeDefinition {
        opt quantity: Option<String> = "@quantity", "Physical quantity of the variable, e.g. \"Angle\".";
        opt unit: Option<String> = "@unit", "Unit of the variable, defined in UnitDefinitions.";
        opt display_unit: Option<String> = "@displayUnit", "Default display unit.";
        opt min: Option<f64> = "@min", "Minimum value.";
        opt max: Option<f64> = "@max", "Maximum value.";
    }
}

xml_element! {
    /// Attributes of an Integer type definition.
    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct IntegerTypeDefinition {
        opt quantity: Option<String> = "@quantity", "Physical quantity.";
        opt min: Option<i32> = "@min", "Minimum value.";
        opt max: Option<i32> = "@max", "Maximum value.";
    }
}

/// Boolean and String type definitions carry no attributes.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EmptyTypeDefinition {}

xml_element! {
    /// An Enumeration type definition: its quantity and items.
    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct EnumerationTypeDefinition {
        opt quantity: Option<String> = "@quantity", "Physical quantity.";
        dflt items: Vec<EnumerationItem> = "Item", "The items; their values are unique.";
    }
}

xml_element! {
    /// One `Item` of an Enumeration.
    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct EnumerationItem {
        req name: String = "@name", "Name of the item, unique within the enumeration.";
        req value: i32 = "@value", "The Integer value of the item.";
        opt description: Option<String> = "@description", "Description of the item.";
    }
}

xml_element! {
    /// `Category`: a log category that fmi2SetDebugLogging accepts.
    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct Category {
        req name: String = "@name", "Name of the category.";
        opt description: Option<String> = "@description", "What the category logs.";
    }
}

xml_element! {
    /// `DefaultExperiment`: default start, stop, tolerance and step size.
    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct DefaultExperiment {
        opt start_time: Option<f64> = "@startTime", "Default start time of the simulation.";
        opt stop_time: Option<f64> = "@stopTime", "Default stop time of the simulation.";
        opt tolerance: Option<f64> = "@tolerance", "Default relative integration tolerance.";
        opt step_size: Option<f64> = "@stepSize", "Default communication step size (Co-Simulation).";
    }
}

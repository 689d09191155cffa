//! The FMI 2.0 schema's variables (section 2.2.7): `ScalarVariable` with its causality,
//! variability and initial, the typed attributes of each base type, and `ModelStructure`
//! (section 2.2.8). The doc strings quote or paraphrase the standard.

use serde::{Deserialize, Serialize};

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

xml_element! {
    /// `ScalarVariable`: one variable of the model.
    #[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
    pub struct ScalarVariable {
        req name: String = "@name", "The full, unique name of the variable.";
        req value_reference: u32 = "@valueReference", "A handle of the variable to efficiently identify the variable value in the C functions.";
        opt description: Option<String> = "@description", "An optional description string.";
        dflt causality: Causality = "@causality", "Causality (default local).";
        dflt variability: Variability = "@variability", "Variability (default continuous).";
        opt initial: Option<Initial> = "@initial", "Initial (default depends on causality and variability, see [`default_initial`]).";
        req value: VariableType = "$value", "The type of the variable and its type-specific attributes.";
    }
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

xml_element! {
    /// Attributes of a `Real` variable.
    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct RealType {
        opt declared_type: Option<String> = "@declaredType", "Name of a type defined in TypeDefinitions.";
        opt quantity: Option<String> = "@quantity", "Physical quantity, e.g. \"Angle\".";
        opt unit: Option<String> = "@unit", "Unit, defined in UnitDefinitions.";
        opt display_unit: Option<String> = "@displayUnit", "Default display unit, defined with the unit.";
        opt min: Option<f64> = "@min", "Minimum value.";
        opt max: Option<f64> = "@max", "Maximum value.";
        opt nominal: Option<f64> = "@nominal", "Nominal value.";
        opt start: Option<f64> = "@start", "Initial or guess value.";
        opt derivative: Option<u32> = "@derivative", "Index (1-based) of the variable whose derivative this is.";
    }
}

xml_element! {
    /// Attributes of an `Integer` variable.
    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct IntegerType {
        opt declared_type: Option<String> = "@declaredType", "Name of a type defined in TypeDefinitions.";
        opt min: Option<i32> = "@min", "Minimum value.";
        opt max: Option<i32> = "@max", "Maximum value.";
        opt start: Option<i32> = "@start", "Initial or guess value.";
    }
}

xml_element! {
    /// Attributes of a `Boolean` variable.
    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct BooleanType {
        opt declared_type: Option<String> = "@declaredType", "Name of a type defined in TypeDefinitions.";
        opt start: Option<bool> = "@start", "Initial or guess value.";
    }
}

xml_element! {
    /// Attributes of a `String` variable.
    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct StringType {
        opt declared_type: Option<String> = "@declaredType", "Name of a type defined in TypeDefinitions.";
        opt start: Option<String> = "@start", "Initial or guess value.";
    }
}

xml_element! {
    /// Attributes of an `Enumeration` variable.
    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct EnumerationType {
        req declared_type: String = "@declaredType", "Name of the Enumeration type defined in TypeDefinitions (required).";
        opt min: Option<i32> = "@min", "Minimum value.";
        opt max: Option<i32> = "@max", "Maximum value.";
        opt start: Option<i32> = "@start", "Initial or guess value.";
    }
}

xml_element! {
    /// `ModelStructure`: outputs, derivatives and initial unknowns, each with its dependencies.
    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct ModelStructure {
        many outputs: Vec<Unknown> = "Outputs" with "crate::xml::unknown_list", "All variables with causality \"output\", in the order of ModelVariables.";
        many derivatives: Vec<Unknown> = "Derivatives" with "crate::xml::unknown_list", "The state derivatives (Model Exchange; optional in Co-Simulation).";
        many initial_unknowns: Vec<Unknown> = "InitialUnknowns" with "crate::xml::unknown_list", "The unknowns of initialization mode, sorted by index.";
    }
}

xml_element! {
    /// `Unknown`: a variable of the model structure and what it depends on.
    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct Unknown {
        req index: u32 = "@index", "1-based index of the variable in ModelVariables.";
        opt dependencies: Option<Vec<u32>> = "@dependencies" with "crate::xml::index_list", "1-based indices of the knowns it depends on; absent means \"depends on all knowns\", empty means \"depends on none\".";
    }
}

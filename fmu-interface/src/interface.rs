//! A model's interface, built: its description, its variable table indexed by value reference, the
//! start values and what the FMI 3.0 glue needs of the same table.

use model_description::fmi3::{Fmi3ModelDescription, Fmi3ValueReferences, from_fmi2};
use model_description::values::{RealVar, Values};
use model_description::{
    BaseType, Category, EnumerationItem, ModelDescription, ScalarVariable, SimpleTypeKind,
};

/// A model's interface: its description and its variable table.
#[derive(Clone, Debug)]
pub struct Interface {
    /// `modelIdentifier`: the name of the shared library.
    pub model_identifier: &'static str,
    /// The complete model description; `model_variables` is the variable table.
    pub(crate) description: ModelDescription,
    /// Index into `model_variables` by (base type, value reference).
    pub(crate) index: [Vec<usize>; 4],
    /// The start values.
    pub(crate) start: Values,
    /// Why FMU states are not offered (when `canGetAndSetFMUstate` is false).
    pub(crate) state_refusal_reason: Option<String>,
    /// What the FMI 3.0 glue needs of the same table: token and value-reference map.
    pub(crate) fmi3: Fmi3Parts,
    /// The value references of the continuous states and of their derivatives, in the order of the
    /// state vector (empty without Model Exchange).
    pub(crate) states: Vec<(RealVar, RealVar)>,
}

pub(crate) fn base_slot(base: BaseType) -> usize {
    match base {
        BaseType::Real => 0,
        BaseType::Integer => 1,
        BaseType::Boolean => 2,
        BaseType::String => 3,
    }
}

impl Interface {
    /// The modelDescription of the FMU (with its GUID).
    pub fn model_description(&self) -> ModelDescription {
        self.description.clone()
    }
    /// The GUID, a hash of the interface.
    pub fn guid(&self) -> &str {
        &self.description.guid
    }
    /// Whether the FMU offers fmi2GetFMUstate/fmi2SetFMUstate (the capability flag of the description).
    pub fn can_get_and_set_fmu_state(&self) -> bool {
        self.description
            .co_simulation
            .as_ref()
            .is_some_and(|c| c.can_get_and_set_fmu_state)
    }
    /// Whether the FMU offers Model Exchange (its description has a `<ModelExchange>` element).
    pub fn model_exchange(&self) -> bool {
        self.description.model_exchange.is_some()
    }
    /// Whether fmi2GetDirectionalDerivative is declared (`providesDirectionalDerivative`).
    pub fn provides_directional_derivative(&self) -> bool {
        self.description
            .model_exchange
            .as_ref()
            .is_some_and(|m| m.provides_directional_derivative)
    }
    /// The number of continuous states (the length of the state vector).
    pub fn continuous_state_count(&self) -> usize {
        self.states.len()
    }
    /// The number of event indicators.
    pub fn event_indicator_count(&self) -> usize {
        self.description.number_of_event_indicators.unwrap_or(0) as usize
    }
    /// The continuous states and their derivatives, in the order of the state vector.
    pub fn states(&self) -> &[(RealVar, RealVar)] {
        &self.states
    }
    /// The reason given to [`InterfaceBuilder::capabilities`] for not offering FMU states.
    pub fn state_refusal_reason(&self) -> &str {
        self.state_refusal_reason
            .as_deref()
            .unwrap_or("the model does not support it")
    }
    /// The start values of every variable (0, false or "" where the start is calculated).
    pub fn start_values(&self) -> &Values {
        &self.start
    }
    /// How many variables of a base type there are: their value references are 0..count.
    pub fn count(&self, base: BaseType) -> usize {
        self.index[base_slot(base)].len()
    }
    /// The variable of a base type and value reference.
    pub fn variable(&self, base: BaseType, value_reference: u32) -> Option<&ScalarVariable> {
        let i = *self.index[base_slot(base)].get(value_reference as usize)?;
        Some(&self.description.model_variables[i])
    }
    /// Every variable, in the order of the table.
    pub fn variables(&self) -> &[ScalarVariable] {
        &self.description.model_variables
    }
    /// The log categories (standard and model's).
    pub fn log_categories(&self) -> &[Category] {
        &self.description.log_categories
    }
    /// Items of an Enumeration type.
    pub fn enumeration_items(&self, declared_type: &str) -> &[EnumerationItem] {
        self.description
            .type_definitions
            .iter()
            .find(|t| t.name == declared_type)
            .and_then(|t| match &t.kind {
                SimpleTypeKind::Enumeration(e) => Some(e.items.as_slice()),
                _ => None,
            })
            .unwrap_or(&[])
    }
}

/// What an [`Interface`] keeps for the FMI 3.0 glue, computed once with the table.
#[derive(Clone, Debug)]
pub(crate) struct Fmi3Parts {
    instantiation_token: String,
    references: Fmi3ValueReferences,
}

impl Fmi3Parts {
    pub(crate) fn new(description: &ModelDescription, model_identifier: &str) -> Fmi3Parts {
        Fmi3Parts {
            instantiation_token: from_fmi2(description, model_identifier).instantiation_token,
            references: Fmi3ValueReferences::new(description),
        }
    }
}

impl Interface {
    /// The FMI 3.0 modelDescription of the FMU (with its instantiation token).
    pub fn fmi3_model_description(&self) -> Fmi3ModelDescription {
        from_fmi2(&self.model_description(), self.model_identifier)
    }
    /// The FMI 3.0 instantiationToken (the GUID scheme over the FMI 3.0 description).
    pub fn instantiation_token(&self) -> &str {
        &self.fmi3.instantiation_token
    }
    /// FMI 3.0 value references mapped to the table's FMI 2.0 ones.
    pub fn fmi3_value_references(&self) -> &Fmi3ValueReferences {
        &self.fmi3.references
    }
}

//! The variable table of a model and the values the glue keeps for it.

use std::path::PathBuf;

pub use model_description::values::{BoolVar, IntVar, RealVar, StrVar, Values};
use model_description::{
    BaseType, BaseUnit, BooleanType, Category, Causality, CoSimulation, DefaultExperiment,
    DisplayUnit, EnumerationItem, EnumerationType, EnumerationTypeDefinition, Initial, IntegerType,
    ModelDescription, ModelStructure, OutputDependencies, RealType, ScalarVariable, SimpleType,
    SimpleTypeKind, StringType, Unit, Variability, VariableType,
};

use crate::CoSimModel;

/// How bad a [`ModelError`] is: the three failing statuses of FMI 2.0 (section 2.1.3). The other two,
/// fmi2OK and fmi2Warning, are not errors: a model returns `Ok` and, for a warning, calls
/// [`Context::warn`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum ModelStatus {
    /// fmi2Discard: the call (a step) was not done, the instance is intact; the importer may retry with
    /// a smaller step, restore an FMU state or stop. After fmi2DoStep the instance is in `StepFailed`.
    Discard,
    /// fmi2Error: the call failed; the instance is in the Error state (reset, free, inspect only).
    Error,
    /// fmi2Fatal: the model's state is corrupted; only fmi2FreeInstance is allowed.
    Fatal,
}

/// An error of the model: the status it is reported with (fmi2Error unless built otherwise), the
/// message the glue logs, and the error it came from, if any, kept for `std::error::Error::source`.
#[derive(Clone, Debug)]
pub struct ModelError {
    status: ModelStatus,
    message: String,
    source: Option<std::sync::Arc<dyn std::error::Error + Send + Sync + 'static>>,
}

impl ModelError {
    /// An fmi2Error with this message.
    pub fn new(message: impl Into<String>) -> ModelError {
        ModelError {
            status: ModelStatus::Error,
            message: message.into(),
            source: None,
        }
    }

    /// An fmi2Discard with this message: the step is refused, the instance stays usable.
    pub fn discard(message: impl Into<String>) -> ModelError {
        ModelError {
            status: ModelStatus::Discard,
            ..ModelError::new(message)
        }
    }

    /// An fmi2Fatal with this message: the instance can only be freed.
    pub fn fatal(message: impl Into<String>) -> ModelError {
        ModelError {
            status: ModelStatus::Fatal,
            ..ModelError::new(message)
        }
    }

    /// An fmi2Error from another error: its text is the message, the error itself is the source.
    pub fn from_error(error: impl std::error::Error + Send + Sync + 'static) -> ModelError {
        ModelError {
            status: ModelStatus::Error,
            message: error.to_string(),
            source: Some(std::sync::Arc::new(error)),
        }
    }

    /// The same error with `source` kept as its cause.
    pub fn with_source(
        mut self,
        source: impl std::error::Error + Send + Sync + 'static,
    ) -> ModelError {
        self.source = Some(std::sync::Arc::new(source));
        self
    }

    /// The same error reported with another status.
    pub fn with_status(mut self, status: ModelStatus) -> ModelError {
        self.status = status;
        self
    }

    /// The status the glue returns for this error.
    pub fn status(&self) -> ModelStatus {
        self.status
    }

    /// The message as the model wrote it.
    pub fn message(&self) -> &str {
        &self.message
    }

    /// The message followed by every cause that it does not already contain, as logged.
    pub fn full_message(&self) -> String {
        let mut text = self.message.clone();
        let mut cause: Option<&(dyn std::error::Error + 'static)> = self
            .source
            .as_deref()
            .map(|e| e as &(dyn std::error::Error + 'static));
        while let Some(error) = cause {
            let part = error.to_string();
            if !text.contains(&part) {
                text.push_str(": ");
                text.push_str(&part);
            }
            cause = error.source();
        }
        text
    }
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ModelError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        self.source
            .as_deref()
            .map(|e| e as &(dyn std::error::Error + 'static))
    }
}

impl PartialEq for ModelError {
    /// Equal status and message (sources are not compared).
    fn eq(&self, other: &ModelError) -> bool {
        self.status == other.status && self.message == other.message
    }
}

/// The log category of warnings; messages in it are always sent, with status fmi2Warning.
pub const WARNING_CATEGORY: &str = "logStatusWarning";

/// A log category the model declares (besides the standard `logStatus*` ones the glue declares).
#[derive(Clone, Debug, PartialEq)]
pub struct LogCategory {
    /// Name, as given to fmi2SetDebugLogging.
    pub name: &'static str,
    /// What it logs.
    pub description: &'static str,
}

/// What the instance knows of its environment.
#[derive(Clone, Debug, Default)]
pub struct Context {
    /// The instance name given to fmi2Instantiate.
    pub instance_name: String,
    /// The FMU's `resources/` folder, from the `file://` fmuResourceLocation, if it was one.
    pub resource_dir: Option<PathBuf>,
    /// Start time of the experiment (fmi2SetupExperiment).
    pub start_time: f64,
    /// Debug messages the model wants logged, with their category; the glue sends the ones whose category
    /// is enabled and clears the list after every call.
    pub messages: std::cell::RefCell<Vec<(&'static str, String)>>,
}

impl Context {
    /// Queues a debug message in `category` (sent only when that category is enabled; a message in
    /// [`WARNING_CATEGORY`] is a warning, see [`Context::warn`]).
    pub fn log(&self, category: &'static str, message: impl Into<String>) {
        self.messages.borrow_mut().push((category, message.into()));
    }

    /// A warning: always logged with status fmi2Warning, whatever the enabled categories, and the
    /// call that raised it returns fmi2Warning instead of fmi2OK (FMI 2.0 section 2.1.3: "things are
    /// not quite right, but the computation can continue").
    pub fn warn(&self, message: impl Into<String>) {
        self.log(WARNING_CATEGORY, message);
    }
}

/// Extra attributes of a Real variable.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RealAttributes {
    /// Unit (from the catalogue of [`si_unit`]).
    pub unit: Option<&'static str>,
    /// Display unit (deg for rad, bar for Pa, ...).
    pub display_unit: Option<&'static str>,
    /// Minimum.
    pub min: Option<f64>,
    /// Maximum.
    pub max: Option<f64>,
    /// Nominal value.
    pub nominal: Option<f64>,
}

impl RealAttributes {
    /// A unit and nothing else.
    pub fn unit(unit: &'static str) -> RealAttributes {
        RealAttributes {
            unit: Some(unit),
            ..Default::default()
        }
    }
    /// With this display unit.
    pub fn display(mut self, display_unit: &'static str) -> RealAttributes {
        self.display_unit = Some(display_unit);
        self
    }
    /// With this range.
    pub fn range(mut self, min: f64, max: f64) -> RealAttributes {
        self.min = Some(min);
        self.max = Some(max);
        self
    }
}

/// A model's interface: its description and its variable table.
#[derive(Clone, Debug)]
pub struct Interface {
    /// `modelIdentifier`: the name of the shared library.
    pub model_identifier: &'static str,
    /// The complete model description; `model_variables` is the variable table.
    description: ModelDescription,
    /// Index into `model_variables` by (base type, value reference).
    index: [Vec<usize>; 4],
    /// The start values.
    start: Values,
    /// Why FMU states are not offered (when `canGetAndSetFMUstate` is false).
    state_refusal_reason: Option<String>,
    /// What the FMI 3.0 glue needs of the same table: token and value-reference map.
    pub(crate) fmi3: crate::fmi3::Fmi3Parts,
    /// The value references of the continuous states and of their derivatives, in the order of the
    /// state vector (empty without Model Exchange).
    states: Vec<(RealVar, RealVar)>,
}

fn base_slot(base: BaseType) -> usize {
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

/// Builds an [`Interface`]: every `add_*` call appends one variable to the table and returns its handle.
/// Value references are given in table order, counted per base type from 0.
#[derive(Debug)]
pub struct InterfaceBuilder {
    model_identifier: &'static str,
    description: ModelDescription,
    units: Vec<&'static str>,
    counts: [u32; 4],
    start: Values,
    state_refusal_reason: Option<String>,
    dependencies: OutputDependencies,
    states: Vec<(RealVar, RealVar)>,
}

/// The log categories every FMU of this glue declares (the names FMI tools expect).
pub const STANDARD_LOG_CATEGORIES: [(&str, &str); 6] = [
    (
        "logEvents",
        "Initialization, steps and other events of the instance",
    ),
    ("logStatusWarning", "Messages with status fmi2Warning"),
    ("logStatusDiscard", "Messages with status fmi2Discard"),
    ("logStatusError", "Messages with status fmi2Error"),
    ("logStatusFatal", "Messages with status fmi2Fatal"),
    ("logAll", "Every message"),
];

impl InterfaceBuilder {
    /// Starts the table of a model.
    pub fn new(
        model_identifier: &'static str,
        model_name: &str,
        description: &str,
    ) -> InterfaceBuilder {
        let log_categories = STANDARD_LOG_CATEGORIES
            .iter()
            .map(|(name, description)| Category {
                name: (*name).into(),
                description: Some((*description).into()),
            })
            .collect();
        InterfaceBuilder {
            model_identifier,
            description: ModelDescription {
                fmi_version: "2.0".into(),
                model_name: model_name.into(),
                guid: String::new(),
                description: Some(description.into()),
                author: Some("PAM arm toolkit".into()),
                version: Some(env!("CARGO_PKG_VERSION").into()),
                generation_tool: Some(concat!("fmi2-export ", env!("CARGO_PKG_VERSION")).into()),
                variable_naming_convention: Some("structured".into()),
                number_of_event_indicators: Some(0),
                model_exchange: None,
                co_simulation: Some(CoSimulation {
                    model_identifier: model_identifier.into(),
                    can_handle_variable_communication_step_size: true,
                    can_get_and_set_fmu_state: true,
                    can_serialize_fmu_state: true,
                    can_not_use_memory_management_functions: true,
                    ..Default::default()
                }),
                unit_definitions: Vec::new(),
                type_definitions: Vec::new(),
                log_categories,
                default_experiment: None,
                model_variables: Vec::new(),
                model_structure: ModelStructure::default(),
            },
            units: Vec::new(),
            state_refusal_reason: None,
            dependencies: OutputDependencies::Undeclared,
            states: Vec::new(),
            counts: [0; 4],
            start: Values {
                reals: vec![],
                integers: vec![],
                booleans: vec![],
                strings: vec![],
            },
        }
    }

    /// Sets the default experiment.
    pub fn default_experiment(&mut self, start: f64, stop: f64, step: f64) -> &mut Self {
        self.description.default_experiment = Some(DefaultExperiment {
            start_time: Some(start),
            stop_time: Some(stop),
            tolerance: None,
            step_size: Some(step),
        });
        self
    }

    /// The FMU state capability flags (default: both true). A model that cannot save its state (it
    /// drives hardware) sets both false with the reason, which the glue logs when a tool calls an FMU
    /// state function anyway. `can_serialize` implies `can_get_and_set`.
    pub fn capabilities(
        &mut self,
        can_get_and_set_fmu_state: bool,
        can_serialize_fmu_state: bool,
        reason: &str,
    ) -> &mut Self {
        assert!(
            can_get_and_set_fmu_state || !can_serialize_fmu_state,
            "canSerializeFMUstate needs canGetAndSetFMUstate"
        );
        if let Some(cs) = self.description.co_simulation.as_mut() {
            cs.can_get_and_set_fmu_state = can_get_and_set_fmu_state;
            cs.can_serialize_fmu_state = can_serialize_fmu_state;
        }
        if let Some(me) = self.description.model_exchange.as_mut() {
            me.can_get_and_set_fmu_state = can_get_and_set_fmu_state;
            me.can_serialize_fmu_state = can_serialize_fmu_state;
        }
        self.state_refusal_reason = (!can_get_and_set_fmu_state).then(|| reason.to_owned());
        self
    }

    /// Offers Model Exchange beside Co-Simulation (one binary carries both interfaces, as the
    /// Modelica Association's Reference FMUs do): a `<ModelExchange>` element with the same
    /// identifier and FMU-state flags as `<CoSimulation>`, and `event_indicators` event indicators.
    /// The model implements [`crate::ModelExchange`]; its continuous states are declared with
    /// [`InterfaceBuilder::derivative`]. Call before [`InterfaceBuilder::capabilities`] or after,
    /// either order gives the same flags.
    pub fn model_exchange(&mut self, event_indicators: u32) -> &mut Self {
        let (can_get_and_set, can_serialize) = self
            .description
            .co_simulation
            .as_ref()
            .map_or((true, true), |cs| {
                (cs.can_get_and_set_fmu_state, cs.can_serialize_fmu_state)
            });
        self.description.model_exchange = Some(model_description::ModelExchange {
            model_identifier: self.model_identifier.into(),
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: can_get_and_set,
            can_serialize_fmu_state: can_serialize,
            ..Default::default()
        });
        self.description.number_of_event_indicators = Some(event_indicators);
        self
    }

    /// Declares `providesDirectionalDerivative="true"` for Model Exchange (after
    /// [`InterfaceBuilder::model_exchange`]): the model answers
    /// [`crate::ModelExchange::directional_derivative`]. (Co-Simulation instances keep refusing it.)
    pub fn provides_directional_derivative(&mut self) -> &mut Self {
        if let Some(me) = self.description.model_exchange.as_mut() {
            me.provides_directional_derivative = true;
        }
        self
    }

    /// Declares `derivative` (a Real declared before) as the time derivative of the continuous
    /// state `state`: its `derivative` attribute names `state`. The order of these calls is the order
    /// of the state vector (fmi2GetContinuousStates, fmi2GetDerivatives, `<Derivatives>`), so the
    /// derivatives must be declared in the table in that order too.
    pub fn derivative(&mut self, derivative: RealVar, state: RealVar) -> &mut Self {
        let index_of = |vars: &[ScalarVariable], v: RealVar| {
            vars.iter()
                .position(|s| s.value.base_type() == BaseType::Real && s.value_reference == v.0)
                .expect("a Real declared in this table")
        };
        let vars = &self.description.model_variables;
        let (d, x) = (index_of(vars, derivative), index_of(vars, state));
        if let Some(&(_, last)) = self.states.last() {
            assert!(
                index_of(vars, last) < d,
                "derivatives are declared in the table in the order of the state vector"
            );
        }
        if let VariableType::Real(r) = &mut self.description.model_variables[d].value {
            r.derivative = Some(x as u32 + 1);
        }
        self.states.push((state, derivative));
        self
    }

    /// Declares that at a communication point every output depends on the model's state only,
    /// not on the current inputs (no direct feed-through): ModelStructure then lists
    /// `dependencies=""` for each output and only parameters for each initial unknown, so that
    /// importers order the FMUs and find no algebraic loop where there is none. Without this
    /// declaration the dependencies are absent: "depends on every known", inputs included.
    pub fn outputs_depend_on_state_only(&mut self) -> &mut Self {
        if self.dependencies == OutputDependencies::Undeclared {
            self.dependencies = OutputDependencies::state_only();
        }
        self
    }

    /// Declares that `output` reads the current values of `inputs` (direct feed-through);
    /// implies [`InterfaceBuilder::outputs_depend_on_state_only`] for every other output. The
    /// names are checked when the table is built.
    pub fn feedthrough(&mut self, output: &str, inputs: &[&str]) -> &mut Self {
        self.outputs_depend_on_state_only();
        if let OutputDependencies::StateOnly { feedthrough } = &mut self.dependencies {
            feedthrough.push((
                output.to_owned(),
                inputs.iter().map(|i| (*i).to_owned()).collect(),
            ));
        }
        self
    }

    /// Declares a log category of the model.
    pub fn log_category(&mut self, category: LogCategory) -> &mut Self {
        self.description.log_categories.push(Category {
            name: category.name.into(),
            description: Some(category.description.into()),
        });
        self
    }

    /// Declares an Enumeration type with items numbered 1, 2, ... in the given order.
    pub fn enumeration(
        &mut self,
        name: &str,
        description: &str,
        items: &[(&str, &str)],
    ) -> &mut Self {
        let items = items
            .iter()
            .enumerate()
            .map(|(i, (item, text))| EnumerationItem {
                name: (*item).into(),
                value: i as i32 + 1,
                description: Some((*text).into()),
            })
            .collect();
        self.description.type_definitions.push(SimpleType {
            name: name.into(),
            description: Some(description.into()),
            kind: SimpleTypeKind::Enumeration(EnumerationTypeDefinition {
                quantity: None,
                items,
            }),
        });
        self
    }

    // One private constructor for every variable kind; its arguments are the columns of the table.
    #[allow(clippy::too_many_arguments)]
    fn push(
        &mut self,
        base: BaseType,
        name: &str,
        description: &str,
        causality: Causality,
        variability: Variability,
        initial: Option<Initial>,
        value: VariableType,
    ) -> u32 {
        assert!(
            self.description
                .model_variables
                .iter()
                .all(|v| v.name != name),
            "variable {name} is declared twice"
        );
        let slot = base_slot(base);
        let value_reference = self.counts[slot];
        self.counts[slot] += 1;
        self.description.model_variables.push(ScalarVariable {
            name: name.into(),
            value_reference,
            description: Some(description.into()),
            causality,
            variability,
            initial,
            value,
        });
        value_reference
    }

    /// A Real variable. `start` is None for calculated variables.
    pub fn real(
        &mut self,
        name: &str,
        description: &str,
        causality: Causality,
        variability: Variability,
        start: Option<f64>,
        attributes: RealAttributes,
    ) -> RealVar {
        if let Some(unit) = attributes.unit
            && !self.units.contains(&unit)
        {
            self.units.push(unit);
        }
        let initial = explicit_initial(causality, start.is_some());
        let value = VariableType::Real(RealType {
            unit: attributes.unit.map(Into::into),
            display_unit: attributes.display_unit.map(Into::into),
            min: attributes.min,
            max: attributes.max,
            nominal: attributes.nominal,
            start,
            ..Default::default()
        });
        self.start.reals.push(start.unwrap_or(0.0));
        RealVar(self.push(
            BaseType::Real,
            name,
            description,
            causality,
            variability,
            initial,
            value,
        ))
    }

    /// An Integer variable.
    pub fn integer(
        &mut self,
        name: &str,
        description: &str,
        causality: Causality,
        variability: Variability,
        start: Option<i32>,
        range: Option<(i32, i32)>,
    ) -> IntVar {
        let initial = explicit_initial(causality, start.is_some());
        let value = VariableType::Integer(IntegerType {
            declared_type: None,
            min: range.map(|r| r.0),
            max: range.map(|r| r.1),
            start,
        });
        self.start.integers.push(start.unwrap_or(0));
        IntVar(self.push(
            BaseType::Integer,
            name,
            description,
            causality,
            variability,
            initial,
            value,
        ))
    }

    /// An Enumeration variable of a type declared with [`InterfaceBuilder::enumeration`].
    pub fn enumeration_variable(
        &mut self,
        name: &str,
        description: &str,
        causality: Causality,
        variability: Variability,
        declared_type: &str,
        start: i32,
    ) -> IntVar {
        assert!(
            self.description
                .type_definitions
                .iter()
                .any(|t| t.name == declared_type),
            "enumeration {declared_type} of {name} is not declared"
        );
        let value = VariableType::Enumeration(EnumerationType {
            declared_type: declared_type.into(),
            min: None,
            max: None,
            start: Some(start),
        });
        self.start.integers.push(start);
        IntVar(self.push(
            BaseType::Integer,
            name,
            description,
            causality,
            variability,
            None,
            value,
        ))
    }

    /// A Boolean variable.
    pub fn boolean(
        &mut self,
        name: &str,
        description: &str,
        causality: Causality,
        variability: Variability,
        start: Option<bool>,
    ) -> BoolVar {
        let initial = explicit_initial(causality, start.is_some());
        let value = VariableType::Boolean(BooleanType {
            declared_type: None,
            start,
        });
        self.start.booleans.push(start.unwrap_or(false));
        BoolVar(self.push(
            BaseType::Boolean,
            name,
            description,
            causality,
            variability,
            initial,
            value,
        ))
    }

    /// A String variable.
    pub fn string(
        &mut self,
        name: &str,
        description: &str,
        causality: Causality,
        variability: Variability,
        start: Option<&str>,
    ) -> StrVar {
        let initial = explicit_initial(causality, start.is_some());
        let value = VariableType::String(StringType {
            declared_type: None,
            start: start.map(Into::into),
        });
        self.start.strings.push(start.unwrap_or("").into());
        StrVar(self.push(
            BaseType::String,
            name,
            description,
            causality,
            variability,
            initial,
            value,
        ))
    }

    /// Finishes the table: unit definitions, ModelStructure by the standard's rules, and the GUID.
    pub fn build(mut self) -> Interface {
        self.description.unit_definitions = self
            .units
            .iter()
            .map(|u| {
                si_unit(u).unwrap_or_else(|| Unit {
                    name: (*u).into(),
                    ..Default::default()
                })
            })
            .collect();
        self.description
            .compute_model_structure_with(&self.dependencies);
        self.description.guid =
            model_description::guid_for(self.model_identifier, &self.description);
        let mut index: [Vec<usize>; 4] = Default::default();
        for (i, v) in self.description.model_variables.iter().enumerate() {
            let slot = base_slot(v.value.base_type());
            debug_assert_eq!(index[slot].len(), v.value_reference as usize);
            index[slot].push(i);
        }
        let problems = self.description.validate();
        assert!(
            problems.is_empty(),
            "the interface of {} breaks the standard: {problems:?}",
            self.model_identifier
        );
        Interface {
            model_identifier: self.model_identifier,
            fmi3: crate::fmi3::Fmi3Parts::new(&self.description, self.model_identifier),
            description: self.description,
            index,
            start: self.start,
            state_refusal_reason: self.state_refusal_reason,
            states: self.states,
        }
    }
}

/// Outputs with a start value are exact (the value before the first step); all other defaults apply.
fn explicit_initial(causality: Causality, has_start: bool) -> Option<Initial> {
    match (causality, has_start) {
        (Causality::Output | Causality::Local, true) => Some(Initial::Exact),
        _ => None,
    }
}

/// The units the project's FMUs use: name, SI base-unit exponents (kg, m, s, A, K, rad), factor
/// (value_SI = factor · value) and display units (name, factor, offset). A unit outside it is declared by
/// name only.
type DisplayUnitEntry = (&'static str, f64, Option<f64>);
type UnitEntry = (
    &'static str,
    [i32; 6],
    Option<f64>,
    &'static [DisplayUnitEntry],
);
const UNIT_CATALOGUE: &[UnitEntry] = {
    const DEG: f64 = 180.0 / std::f64::consts::PI;
    &[
        ("s", [0, 0, 1, 0, 0, 0], None, &[]),
        ("Hz", [0, 0, -1, 0, 0, 0], None, &[]),
        ("m", [0, 1, 0, 0, 0, 0], None, &[("mm", 1000.0, None)]),
        ("m2", [0, 2, 0, 0, 0, 0], None, &[]),
        ("m3", [0, 3, 0, 0, 0, 0], None, &[]),
        ("kg", [1, 0, 0, 0, 0, 0], None, &[]),
        ("kg.m2", [1, 2, 0, 0, 0, 0], None, &[]),
        ("rad", [0, 0, 0, 0, 0, 1], None, &[("deg", DEG, None)]),
        ("rad/s", [0, 0, -1, 0, 0, 1], None, &[("deg/s", DEG, None)]),
        (
            "rad/s2",
            [0, 0, -2, 0, 0, 1],
            None,
            &[("deg/s2", DEG, None)],
        ),
        ("1/s", [0, 0, -1, 0, 0, 0], None, &[]),
        ("Pa/s", [1, -1, -3, 0, 0, 0], None, &[("bar/s", 1e-5, None)]),
        (
            "Pa",
            [1, -1, -2, 0, 0, 0],
            None,
            &[("bar", 1e-5, None), ("kPa", 1e-3, None)],
        ),
        ("N", [1, 1, -2, 0, 0, 0], None, &[]),
        ("N/m", [1, 0, -2, 0, 0, 0], None, &[]),
        ("N.m", [1, 2, -2, 0, 0, 0], None, &[]),
        ("N.m.s/rad", [1, 2, -1, 0, 0, -1], None, &[]),
        ("N.m/rad", [1, 2, -2, 0, 0, -1], None, &[]),
        (
            "K",
            [0, 0, 0, 0, 1, 0],
            None,
            &[("degC", 1.0, Some(-273.15))],
        ),
        ("V", [1, 2, -3, -1, 0, 0], None, &[]),
        ("V/rad", [1, 2, -3, -1, 0, -1], None, &[]),
        ("V/deg", [1, 2, -3, -1, 0, -1], Some(DEG), &[]),
        ("m3/(s.Pa)", [-1, 4, 1, 0, 0, 0], None, &[]),
        ("1", [0, 0, 0, 0, 0, 0], None, &[]),
        ("kg/m3", [1, -3, 0, 0, 0, 0], None, &[]),
        ("J/(kg.K)", [0, 2, -2, 0, -1, 0], None, &[]),
        ("m3/s", [0, 3, -1, 0, 0, 0], None, &[]),
        ("kg/s", [1, 0, -1, 0, 0, 0], None, &[]),
        ("Pa.s/kg", [0, -1, -1, 0, 0, 0], None, &[]),
    ]
};

/// A unit of [`UNIT_CATALOGUE`] with its BaseUnit and DisplayUnits (None outside the catalogue).
pub fn si_unit(name: &str) -> Option<Unit> {
    let (_, exponents, factor, displays) = UNIT_CATALOGUE.iter().find(|(n, ..)| *n == name)?;
    let exponent = |e: i32| (e != 0).then_some(e);
    let [kg, m, s, ampere, kelvin, rad] = exponents.map(exponent);
    let base_unit = BaseUnit {
        kg,
        m,
        s,
        ampere,
        kelvin,
        rad,
        factor: *factor,
        ..Default::default()
    };
    let display_units = displays
        .iter()
        .map(|(name, factor, offset)| DisplayUnit {
            name: (*name).into(),
            factor: Some(*factor),
            offset: *offset,
        })
        .collect();
    Some(Unit {
        name: name.into(),
        base_unit: Some(base_unit),
        display_units,
    })
}

/// What a discrete update (an event) of a [`ModelExchange`] model found: the fields of FMI 2.0's
/// `fmi2EventInfo` (FMI 3.0's `fmi3UpdateDiscreteStates` returns the same facts as out-arguments).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventUpdate {
    /// The update must be repeated at the same time (an event iteration): a discrete state changed
    /// that other discrete equations read.
    pub discrete_states_need_update: bool,
    /// The model asks to end the simulation.
    pub terminate_simulation: bool,
    /// The nominal values of the continuous states changed.
    pub nominals_of_continuous_states_changed: bool,
    /// The values of the continuous states changed (a re-initialization): the importer must read them
    /// again and restart its integrator.
    pub values_of_continuous_states_changed: bool,
    /// The time of the next time event, if one is scheduled (a sample instant).
    pub next_event_time: Option<f64>,
}

/// A model as a system of ordinary differential equations with events, for an importer that
/// integrates it with its own solver: what FMI calls Model Exchange (FMI 2.0 chapter 3; FMI 3.0
/// chapter 3). The trait does not know which standard wraps it: the FMI 2.0 glue
/// ([`crate::export_fmu!`] with `model_exchange`) calls it, and an FMI 3.0 glue can call the same
/// methods for fmi3GetContinuousStates, fmi3GetContinuousStateDerivatives, fmi3GetEventIndicators,
/// fmi3UpdateDiscreteStates and so on.
///
/// The model's part beside Co-Simulation: [`CoSimModel::initialize`] builds it at the start time,
/// [`CoSimModel::interface`] declares the continuous states and their derivatives
/// ([`InterfaceBuilder::derivative`], in the order of the state vector) and the number of event
/// indicators ([`InterfaceBuilder::model_exchange`]); `CoSimModel::do_step` is not called for a
/// Model Exchange instance. The lengths of the slices are those of the interface
/// ([`Interface::continuous_state_count`], [`Interface::event_indicator_count`]); the glue checks them.
///
/// Time and state are set by the importer ([`ModelExchange::set_time`],
/// [`ModelExchange::set_continuous_states`]), inputs through the variable values; the model
/// computes from whatever is set last (it may cache, but must not assume an order of the calls).
pub trait ModelExchange: CoSimModel {
    /// Sets the independent variable, s (fmi2SetTime / fmi3SetTime).
    fn set_time(&mut self, time: f64);

    /// Writes the continuous states x into `x` (fmi2GetContinuousStates).
    fn continuous_states(&self, x: &mut [f64]);

    /// Sets the continuous states (fmi2SetContinuousStates). A value the model cannot take (not
    /// finite) is refused with nothing changed.
    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), ModelError>;

    /// The nominal value of each continuous state, for the importer's absolute tolerances
    /// (fmi2GetNominalsOfContinuousStates). Default 1.
    fn nominals(&self, nominal: &mut [f64]) {
        nominal.fill(1.0);
    }

    /// The state derivatives ẋ at the current time, state and inputs (fmi2GetDerivatives).
    fn derivatives(&mut self, values: &Values, dx: &mut [f64]) -> Result<(), ModelError>;

    /// The event indicators z at the current time, state and inputs (fmi2GetEventIndicators): an
    /// event happens where one changes sign. Default: none.
    fn event_indicators(&mut self, _values: &Values, _z: &mut [f64]) -> Result<(), ModelError> {
        Ok(())
    }

    /// Writes the continuous-time outputs (and the locals the table shows) at the current time,
    /// state and inputs into `values`; the glue calls it before variables are read after the time,
    /// the states or the inputs changed.
    fn outputs(&mut self, values: &mut Values) -> Result<(), ModelError>;

    /// The discrete update at an event (fmi2NewDiscreteStates / fmi3UpdateDiscreteStates): time
    /// events at the sample instants the model scheduled, state events where an indicator changed
    /// sign, step events and the first event after initialization. Returns what changed and the
    /// next time event.
    fn update_discrete_states(
        &mut self,
        values: &mut Values,
        context: &Context,
    ) -> Result<EventUpdate, ModelError>;

    /// The importer accepted an integrator step (fmi2CompletedIntegratorStep). Returns whether the
    /// model asks for an event (a step event). Default: no.
    fn completed_integrator_step(&mut self, _values: &Values) -> Result<bool, ModelError> {
        Ok(false)
    }

    /// The directional derivative Σ_j (∂unknown_i/∂known_j) seed_j into `sensitivity`
    /// (fmi2GetDirectionalDerivative), unknowns and knowns by value reference: only called when the
    /// interface declares `providesDirectionalDerivative`
    /// ([`InterfaceBuilder::provides_directional_derivative`]). Default: refused.
    fn directional_derivative(
        &mut self,
        _values: &Values,
        _unknowns: &[u32],
        _knowns: &[u32],
        _seed: &[f64],
        _sensitivity: &mut [f64],
    ) -> Result<(), ModelError> {
        Err(ModelError::new(
            "directional derivatives are not provided by this model",
        ))
    }
}

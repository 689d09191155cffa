//! [`InterfaceBuilder`]: the variable table of a model, one call per variable, and the
//! description's other declarations (default experiment, capabilities, Model Exchange, states,
//! dependencies, log categories, Enumeration types).

use model_description::values::{BoolVar, IntVar, RealVar, StrVar, Values};
use model_description::{
    BaseType, BooleanType, Category, Causality, CoSimulation, DefaultExperiment, EnumerationItem,
    EnumerationType, EnumerationTypeDefinition, Initial, IntegerType, ModelDescription,
    ModelStructure, OutputDependencies, RealType, ScalarVariable, SimpleType, SimpleTypeKind,
    StringType, Unit, Variability, VariableType,
};

use crate::context::LogCategory;
use crate::interface::{Fmi3Parts, Interface, base_slot};
use crate::units::si_unit;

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
    /// Declared `dependencies` of state derivatives: (derivative, the Reals it reads).
    derivative_dependencies: Vec<(RealVar, Vec<RealVar>)>,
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
                // The exporter's name, as before the table moved out of it: descriptions stay
                // byte-identical (same workspace version).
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
            derivative_dependencies: Vec::new(),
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
        let index_of = real_position;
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

    /// Declares what the state derivative `derivative` (declared with [`InterfaceBuilder::derivative`])
    /// reads: continuous states and inputs (FMI 2.0 `<Derivatives>` `dependencies`, FMI 3.0
    /// `ContinuousStateDerivative`). Without this the list is absent: "depends on every known".
    pub fn derivative_dependencies(&mut self, derivative: RealVar, on: &[RealVar]) -> &mut Self {
        self.derivative_dependencies.push((derivative, on.to_vec()));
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

    // One private constructor for every variable kind: the columns of the table, the base type
    // from the value.
    fn push(&mut self, row: Row<'_>, initial: Option<Initial>, value: VariableType) -> u32 {
        let Row {
            name,
            description,
            causality,
            variability,
        } = row;
        assert!(
            self.description
                .model_variables
                .iter()
                .all(|v| v.name != name),
            "variable {name} is declared twice"
        );
        let slot = base_slot(value.base_type());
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
            Row::new(name, description, causality, variability),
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
            Row::new(name, description, causality, variability),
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
            Row::new(name, description, causality, variability),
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
            Row::new(name, description, causality, variability),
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
            Row::new(name, description, causality, variability),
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
        let index_of = |vars: &[ScalarVariable], v: RealVar| real_position(vars, v) as u32 + 1;
        for (derivative, on) in &self.derivative_dependencies {
            let vars = &self.description.model_variables;
            let on = on.iter().map(|&v| index_of(vars, v)).collect();
            let index = index_of(vars, *derivative);
            self.description.declare_derivative_dependencies(index, on);
        }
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
            fmi3: Fmi3Parts::new(&self.description, self.model_identifier),
            description: self.description,
            index,
            start: self.start,
            state_refusal_reason: self.state_refusal_reason,
            states: self.states,
        }
    }
}

/// The position of a Real of the table in ModelVariables (0-based).
fn real_position(vars: &[ScalarVariable], v: RealVar) -> usize {
    vars.iter()
        .position(|s| s.value.base_type() == BaseType::Real && s.value_reference == v.0)
        .expect("a Real declared in this table")
}

/// The columns every variable of the table has, whatever its type.
struct Row<'a> {
    name: &'a str,
    description: &'a str,
    causality: Causality,
    variability: Variability,
}

impl<'a> Row<'a> {
    fn new(
        name: &'a str,
        description: &'a str,
        causality: Causality,
        variability: Variability,
    ) -> Row<'a> {
        Row {
            name,
            description,
            causality,
            variability,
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

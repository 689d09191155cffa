//! The FMI 3.0 modelDescription.xml of an FMU, generated from its FMI 2.0 description (the same variable
//! table), with the types of the `fmi-schema` crate where they say what the standard says.
//!
//! What is taken from `fmi-schema` 0.8 (rust-fmi): the interface types (`CoSimulation`, `ModelExchange`),
//! the `Float64`, `Int32`, `Boolean` and `String` variables, `TypeDefinitions` (`Float64Type`,
//! `EnumerationType`), `LogCategories`, `DefaultExperiment`, `DisplayUnit` and `ModelStructure`.
//! What `fmi-schema` 0.8 cannot express (the `Enumeration` and float variables, `BaseUnit`, hence
//! the root element and `ModelVariables`; the reasons are in [`crate::fmi3_import`]) is written
//! once, in `fmi3_import`, and serves both directions: the importer reads any exporter's
//! description with those types and this module writes ours with them ([`Fmi3ModelDescription`]
//! is the importer's [`crate::fmi3_import::Fmi3Description`]).
//!
//! Its `Float64` variable has no `unit`, `displayUnit` or `nominal` attribute; units are therefore given
//! the way the Modelica Association's Reference FMUs give them: one `Float64Type` per (unit, display
//! unit, nominal) and `declaredType` on the variable. Tools read the unit through the type.
//!
//! The mapping, one rule each:
//! * value references: FMI 3.0 has one value-reference space for all types; `time` (the independent
//!   variable FMI 3.0 requires) is 0 and the variable at FMI 2.0 ModelStructure `index` i (1-based
//!   position in ModelVariables) is value reference i. So ModelStructure indices become value
//!   references unchanged, and [`Fmi3ValueReferences`] maps back to the FMI 2.0 (base type, value
//!   reference) the shared instance code indexes by.
//! * names, causality, variability, initial, start, min, max: unchanged (scalars; see the exporter
//!   README for why no arrays);
//! * Real → Float64, Integer → Int32, Enumeration → Enumeration, Boolean, String;
//! * `instantiationToken`: the GUID scheme of FMI 2.0 ([`crate::guid_for`]) over the FMI 3.0 text.

use hard_xml::XmlWrite;

pub use fmi_schema::fmi3 as schema;
use fmi_schema::utils::AttrList;

use crate::{
    BaseType, Causality, Initial, ModelDescription, SimpleTypeKind, Variability, VariableType,
};

/// The value reference of the independent variable `time`.
pub const TIME_VALUE_REFERENCE: u32 = 0;

pub use crate::fmi3_import::{
    BaseUnit, EnumerationVariable as Enumeration, Float64Variable, ModelVariables, Unit,
    UnitDefinitions, Variable,
};

/// `fmiModelDescription` of FMI 3.0 as this toolkit writes it: the importer's type.
pub type Fmi3ModelDescription = crate::fmi3_import::Fmi3Description;

/// Errors of reading an FMI 3.0 description: the crate's [`crate::Error`].
pub type Fmi3Error = crate::Error;

/// The FMI 3.0 C type through which a variable is read and written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fmi3Type {
    /// fmi3GetFloat64 / fmi3SetFloat64.
    Float64,
    /// fmi3GetInt32 / fmi3SetInt32.
    Int32,
    /// fmi3GetInt64 / fmi3SetInt64 (Enumeration variables).
    Enumeration,
    /// fmi3GetBoolean / fmi3SetBoolean.
    Boolean,
    /// fmi3GetString / fmi3SetString.
    String,
}

impl Fmi3Type {
    /// The element name, for messages.
    pub fn name(self) -> &'static str {
        match self {
            Fmi3Type::Float64 => "Float64",
            Fmi3Type::Int32 => "Int32",
            Fmi3Type::Enumeration => "Enumeration",
            Fmi3Type::Boolean => "Boolean",
            Fmi3Type::String => "String",
        }
    }
}

/// Where an FMI 3.0 value reference points: `time`, or a variable of the FMI 2.0 table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fmi3Target {
    /// The independent variable (value reference [`TIME_VALUE_REFERENCE`]).
    Time,
    /// A variable: its FMI 3.0 type, its FMI 2.0 base type and value reference.
    Variable {
        /// How FMI 3.0 accesses it.
        kind: Fmi3Type,
        /// The FMI 2.0 base type (the shared values are kept by it).
        base: BaseType,
        /// The FMI 2.0 value reference.
        value_reference: u32,
    },
    /// Event indicator k (0-based) of a Model Exchange FMU: a Float64 local of the FMI 3.0
    /// description only (FMI 3.0 declares event indicators as variables, FMI 2.0 by their number).
    EventIndicator(u32),
}

/// The map from FMI 3.0 value references to the FMI 2.0 table (built once per interface).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Fmi3ValueReferences {
    targets: Vec<Fmi3Target>,
}

impl Fmi3ValueReferences {
    /// The map of a description: 0 is `time`, i is the variable at position i (1-based).
    pub fn new(md: &ModelDescription) -> Fmi3ValueReferences {
        let mut targets = vec![Fmi3Target::Time];
        targets.extend(md.model_variables.iter().map(|v| Fmi3Target::Variable {
            kind: fmi3_type(&v.value),
            base: v.value.base_type(),
            value_reference: v.value_reference,
        }));
        targets.extend((0..event_indicator_count(md)).map(Fmi3Target::EventIndicator));
        Fmi3ValueReferences { targets }
    }
    /// What a value reference points to (None: no such value reference).
    pub fn target(&self, value_reference: u32) -> Option<Fmi3Target> {
        self.targets.get(value_reference as usize).copied()
    }
    /// How many value references there are (time included).
    pub fn len(&self) -> usize {
        self.targets.len()
    }
    /// Never: `time` is always there.
    pub fn is_empty(&self) -> bool {
        self.targets.is_empty()
    }
}

/// The number of event indicators the FMI 3.0 description declares as variables: FMI 2.0's
/// `numberOfEventIndicators` when the FMU offers Model Exchange, else none.
pub fn event_indicator_count(md: &ModelDescription) -> u32 {
    if md.model_exchange.is_some() {
        md.number_of_event_indicators.unwrap_or(0)
    } else {
        0
    }
}

/// The FMI 3.0 value reference of event indicator `k` (0-based): after every variable of the table.
pub fn event_indicator_value_reference(md: &ModelDescription, k: u32) -> u32 {
    md.model_variables.len() as u32 + 1 + k
}

fn fmi3_type(value: &VariableType) -> Fmi3Type {
    match value {
        VariableType::Real(_) => Fmi3Type::Float64,
        VariableType::Integer(_) => Fmi3Type::Int32,
        VariableType::Enumeration(_) => Fmi3Type::Enumeration,
        VariableType::Boolean(_) => Fmi3Type::Boolean,
        VariableType::String(_) => Fmi3Type::String,
    }
}

impl Fmi3ModelDescription {
    /// Writes the modelDescription.xml (UTF-8, with XML declaration, one element per line).
    pub fn to_xml(&self) -> String {
        let body = XmlWrite::to_string(self).expect("an FMI 3.0 description always serializes");
        format!(
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{}",
            indent(&body)
        )
    }

    /// The model identifier of the Co-Simulation interface.
    pub fn co_simulation_identifier(&self) -> Option<&str> {
        self.co_simulation
            .as_ref()
            .map(|c| c.model_identifier.as_str())
    }
}

/// One element per line, indented by two spaces per level. The writer escapes `<` and `>` inside
/// attribute values and no element has text content, so every `<` starts a tag.
fn indent(xml: &str) -> String {
    let mut out = String::with_capacity(xml.len() + xml.len() / 8);
    let mut depth = 0usize;
    for piece in xml.split_inclusive('>') {
        let tag = piece.trim();
        if tag.is_empty() {
            continue;
        }
        let closing = tag.starts_with("</");
        if closing {
            depth = depth.saturating_sub(1);
        }
        out.push_str(&"  ".repeat(depth));
        out.push_str(tag);
        out.push('\n');
        if !closing && !tag.ends_with("/>") && !tag.starts_with("<?") {
            depth += 1;
        }
    }
    out
}

/// The FMI 3.0 description of the same interface as the FMI 2.0 `md`, with its instantiation token.
pub fn from_fmi2(md: &ModelDescription, model_identifier: &str) -> Fmi3ModelDescription {
    let mut types = FloatTypes::default();
    let mut variables = vec![Variable::Float64(Float64Variable {
        name: "time".into(),
        value_reference: TIME_VALUE_REFERENCE,
        description: Some("Simulation time".into()),
        causality: Some(schema::Causality::Independent),
        variability: Some(schema::Variability::Continuous),
        ..Default::default()
    })];
    let with_states = md.model_exchange.is_some();
    for (i, v) in md.model_variables.iter().enumerate() {
        variables.push(variable(v, i as u32 + 1, with_states, &mut types));
    }
    variables.extend(event_indicators(md));
    let mut type_definitions = types.definitions;
    type_definitions.extend(enumeration_types(md));
    let mut fmi3 = Fmi3ModelDescription {
        fmi_version: "3.0".into(),
        model_name: md.model_name.clone(),
        instantiation_token: String::new(),
        description: md.description.clone(),
        author: md.author.clone(),
        version: md.version.clone(),
        generation_tool: md.generation_tool.clone(),
        variable_naming_convention: md.variable_naming_convention.clone(),
        model_exchange: md
            .model_exchange
            .as_ref()
            .map(|me| model_exchange(me, model_identifier)),
        co_simulation: md
            .co_simulation
            .as_ref()
            .map(|cs| co_simulation(cs, model_identifier)),
        unit_definitions: (!md.unit_definitions.is_empty()).then(|| UnitDefinitions {
            units: md.unit_definitions.iter().map(unit).collect(),
        }),
        type_definitions: (!type_definitions.is_empty())
            .then_some(schema::TypeDefinitions { type_definitions }),
        log_categories: (!md.log_categories.is_empty()).then(|| schema::LogCategories {
            categories: md
                .log_categories
                .iter()
                .map(|c| schema::Category {
                    annotations: None,
                    name: c.name.clone(),
                    description: c.description.as_ref().map(|d| d.replace("fmi2", "fmi3")),
                })
                .collect(),
        }),
        default_experiment: md
            .default_experiment
            .as_ref()
            .map(|d| schema::DefaultExperiment {
                annotations: None,
                start_time: d.start_time,
                stop_time: d.stop_time,
                tolerance: d.tolerance,
                step_size: d.step_size,
            }),
        model_variables: ModelVariables { variables },
        model_structure: structure(md),
        ..Default::default()
    };
    fmi3.instantiation_token = instantiation_token(model_identifier, &fmi3);
    fmi3
}

/// The Enumeration types of the FMI 2.0 description as FMI 3.0 `EnumerationType`s.
fn enumeration_types(md: &ModelDescription) -> Vec<schema::TypeDefinition> {
    let mut definitions = Vec::new();
    for t in &md.type_definitions {
        if let SimpleTypeKind::Enumeration(e) = &t.kind {
            definitions.push(schema::TypeDefinition::Enumeration(
                schema::EnumerationType {
                    name: t.name.clone(),
                    description: t.description.clone(),
                    annotations: None,
                    quantity: e.quantity.clone(),
                    items: e
                        .items
                        .iter()
                        .map(|item| schema::EnumerationItem {
                            name: item.name.clone(),
                            value: i64::from(item.value),
                            description: item.description.clone(),
                            annotations: None,
                        })
                        .collect(),
                },
            ));
        }
    }
    definitions
}

/// ModelExchange with the FMI 2.0 interface's capabilities.
fn model_exchange(me: &crate::ModelExchange, model_identifier: &str) -> schema::Fmi3ModelExchange {
    schema::Fmi3ModelExchange {
        model_identifier: model_identifier.into(),
        can_get_and_set_fmu_state: Some(me.can_get_and_set_fmu_state),
        can_serialize_fmu_state: Some(me.can_serialize_fmu_state),
        provides_directional_derivatives: Some(me.provides_directional_derivative),
        needs_completed_integrator_step: Some(!me.completed_integrator_step_not_needed),
        ..Default::default()
    }
}

/// The event indicators of a Model Exchange FMU as Float64 locals (FMI 3.0 section 2.4.8,
/// `EventIndicator`): `event_indicator[k]`, read with fmi3GetEventIndicators or fmi3GetFloat64.
fn event_indicators(md: &ModelDescription) -> impl Iterator<Item = Variable> + '_ {
    (0..event_indicator_count(md)).map(|k| {
        Variable::Float64(Float64Variable {
            name: format!("event_indicator[{}]", k + 1),
            value_reference: event_indicator_value_reference(md, k),
            description: Some(format!(
                "event indicator {} (an event where it changes sign; fmi3GetEventIndicators)",
                k + 1
            )),
            causality: Some(schema::Causality::Local),
            variability: Some(schema::Variability::Continuous),
            ..Default::default()
        })
    })
}

/// CoSimulation without Event Mode, early return or intermediate update.
fn co_simulation(cs: &crate::CoSimulation, model_identifier: &str) -> schema::Fmi3CoSimulation {
    schema::Fmi3CoSimulation {
        model_identifier: model_identifier.into(),
        can_handle_variable_communication_step_size: Some(
            cs.can_handle_variable_communication_step_size,
        ),
        can_get_and_set_fmu_state: Some(cs.can_get_and_set_fmu_state),
        can_serialize_fmu_state: Some(cs.can_serialize_fmu_state),
        provides_intermediate_update: Some(false),
        might_return_early_from_do_step: Some(false),
        can_return_early_after_intermediate_update: Some(false),
        has_event_mode: Some(false),
        ..Default::default()
    }
}

/// The instantiation token: the FMI 2.0 GUID scheme (SHA-256 of the model identifier and the
/// description without token, generation tool and description text) over the FMI 3.0 text.
pub fn instantiation_token(model_identifier: &str, md: &Fmi3ModelDescription) -> String {
    let canonical = Fmi3ModelDescription {
        instantiation_token: String::new(),
        generation_tool: None,
        description: None,
        ..copy(md)
    };
    crate::guid_from_text(model_identifier, &canonical.to_xml())
}

/// A deep copy (the schema types are not Clone): through the text, which round-trips.
fn copy(md: &Fmi3ModelDescription) -> Fmi3ModelDescription {
    Fmi3ModelDescription::from_xml(&md.to_xml()).expect("a written description reads back")
}

/// The Float64Type of each (unit, display unit, nominal) used by a variable.
#[derive(Default)]
struct FloatTypes {
    definitions: Vec<schema::TypeDefinition>,
}

impl FloatTypes {
    fn declared(
        &mut self,
        unit: Option<&str>,
        display: Option<&str>,
        nominal: Option<f64>,
    ) -> Option<String> {
        let unit = unit?;
        let mut name = unit.to_owned();
        if let Some(d) = display {
            name = format!("{name} in {d}");
        }
        if let Some(n) = nominal {
            name = format!("{name}, nominal {n}");
        }
        let known = self.definitions.iter().any(|t| match t {
            schema::TypeDefinition::Float64(f) => f.name == name,
            _ => false,
        });
        if !known {
            self.definitions
                .push(schema::TypeDefinition::Float64(schema::Float64Type {
                    name: name.clone(),
                    unit: Some(unit.into()),
                    display_unit: display.map(Into::into),
                    nominal,
                    ..Default::default()
                }));
        }
        Some(name)
    }
}

fn causality(c: Causality) -> schema::Causality {
    match c {
        Causality::Parameter => schema::Causality::Parameter,
        Causality::CalculatedParameter => schema::Causality::CalculatedParameter,
        Causality::Input => schema::Causality::Input,
        Causality::Output => schema::Causality::Output,
        Causality::Local => schema::Causality::Local,
        Causality::Independent => schema::Causality::Independent,
    }
}

fn variability(v: Variability) -> schema::Variability {
    match v {
        Variability::Constant => schema::Variability::Constant,
        Variability::Fixed => schema::Variability::Fixed,
        Variability::Tunable => schema::Variability::Tunable,
        Variability::Discrete => schema::Variability::Discrete,
        Variability::Continuous => schema::Variability::Continuous,
    }
}

fn initial(i: Option<Initial>) -> Option<schema::Initial> {
    i.map(|i| match i {
        Initial::Exact => schema::Initial::Exact,
        Initial::Approx => schema::Initial::Approx,
        Initial::Calculated => schema::Initial::Calculated,
    })
}

/// One variable of the table; `with_states`: a state derivative keeps its `derivative` (the FMI 2.0
/// index of its state is the state's FMI 3.0 value reference).
fn variable(
    v: &crate::ScalarVariable,
    value_reference: u32,
    with_states: bool,
    types: &mut FloatTypes,
) -> Variable {
    let name = v.name.clone();
    let description = v.description.clone();
    let (cause, vary) = (causality(v.causality), variability(v.variability));
    let (c, var) = (Some(cause), Some(vary));
    let init = initial(v.initial);
    match &v.value {
        VariableType::Real(r) => Variable::Float64(Float64Variable {
            name,
            value_reference,
            description,
            causality: c,
            variability: var,
            declared_type: types.declared(r.unit.as_deref(), r.display_unit.as_deref(), r.nominal),
            start: r.start.map(|s| AttrList(vec![s])),
            initial: init,
            min: r.min,
            max: r.max,
            derivative: r.derivative.filter(|_| with_states),
            ..Default::default()
        }),
        VariableType::Integer(i) => Variable::Int32(schema::FmiInt32 {
            name,
            value_reference,
            description,
            causality: c,
            variability: var,
            start: i.start.map(|s| AttrList(vec![s])),
            initial: init,
            min: i.min,
            max: i.max,
            ..Default::default()
        }),
        VariableType::Enumeration(e) => Variable::Enumeration(Enumeration {
            name,
            value_reference,
            description,
            causality: c,
            variability: var,
            declared_type: e.declared_type.clone(),
            initial: init,
            min: e.min.map(i64::from),
            max: e.max.map(i64::from),
            start: e.start.map(|s| AttrList(vec![i64::from(s)])),
            ..Default::default()
        }),
        VariableType::Boolean(b) => Variable::Boolean(schema::FmiBoolean {
            start: b.start.map(|s| AttrList(vec![s])),
            ..schema::FmiBoolean::new(name, value_reference, description, cause, vary, None, init)
        }),
        VariableType::String(s) => Variable::String(schema::FmiString::new(
            name,
            value_reference,
            description,
            cause,
            vary,
            s.start.clone().map(|s| vec![s]),
            init,
        )),
    }
}

fn unit(u: &crate::Unit) -> Unit {
    Unit {
        name: u.name.clone(),
        base_unit: u.base_unit.as_ref().map(|b| BaseUnit {
            kg: b.kg,
            m: b.m,
            s: b.s,
            ampere: b.ampere,
            kelvin: b.kelvin,
            mol: b.mol,
            cd: b.cd,
            rad: b.rad,
            factor: b.factor,
            offset: b.offset,
        }),
        display_units: u
            .display_units
            .iter()
            .map(|d| schema::DisplayUnit {
                annotations: None,
                name: d.name.clone(),
                factor: d.factor,
                offset: d.offset,
                inverse: None,
            })
            .collect(),
    }
}

/// ModelStructure: FMI 2.0 indices are FMI 3.0 value references (see the module documentation).
/// FMI 3.0 section 2.4.8: the outputs; with Model Exchange the state derivatives as
/// `ContinuousStateDerivative`s (FMI 2.0's `Derivatives`, dependencies included) and the event
/// indicators; InitialUnknowns are the outputs and calculated parameters of FMI 2.0's list, and with
/// Model Exchange also its continuous states and derivatives (the same rule as FMI 2.0 section 2.2.8
/// for Model Exchange, so the whole list). A Co-Simulation-only FMU declares no states.
fn structure(md: &ModelDescription) -> schema::ModelStructure {
    let unknown = |u: &crate::Unknown| schema::Fmi3Unknown {
        annotations: None,
        value_reference: u.index,
        dependencies: u.dependencies.clone().map(AttrList),
        dependencies_kind: None,
    };
    let with_states = md.model_exchange.is_some();
    let initial = |u: &&crate::Unknown| {
        with_states
            || (u.index as usize)
                .checked_sub(1)
                .and_then(|i| md.model_variables.get(i))
                .is_some_and(|v| {
                    matches!(
                        v.causality,
                        crate::Causality::Output | crate::Causality::CalculatedParameter
                    )
                })
    };
    let ms = &md.model_structure;
    let mut unknowns: Vec<schema::VariableDependency> = ms
        .outputs
        .iter()
        .map(|u| schema::VariableDependency::Output(unknown(u)))
        .collect();
    if with_states {
        unknowns.extend(
            (ms.derivatives.iter())
                .map(|u| schema::VariableDependency::ContinuousStateDerivative(unknown(u))),
        );
    }
    unknowns.extend(
        (ms.initial_unknowns.iter())
            .filter(initial)
            .map(|u| schema::VariableDependency::InitialUnknown(unknown(u))),
    );
    unknowns.extend((0..event_indicator_count(md)).map(|k| {
        schema::VariableDependency::EventIndicator(schema::Fmi3Unknown {
            annotations: None,
            value_reference: event_indicator_value_reference(md, k),
            dependencies: None,
            dependencies_kind: None,
        })
    }));
    schema::ModelStructure { unknowns }
}

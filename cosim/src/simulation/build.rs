//! Building a [`Simulation`](super::Simulation): the grid, the components' FMUs (either standard,
//! [`AnyFmu`]), their instances, the slots of their outputs, the sources of their inputs, their
//! parameters, each checked with an error naming what is wrong.

use std::collections::HashMap;

use model_description::{BaseType, Causality, ScalarVariable, VariableType};

use super::network::{Node, Setting, Source, TypedPorts};
use super::{Column, RunOptions};
use crate::algorithms::Grid;
use crate::results::InputTable;
use crate::{Error, Result};
use fmi_import::{Access, AnyFmu, Value};
use ssp::{Component, SspType, System, SystemFile};

/// The run's time grid: the options, else the system's DefaultExperiment, else FMPy's defaults.
pub(super) fn grid_of(system: &System, options: &RunOptions) -> Result<Grid> {
    let start = (options.start_time)
        .or(system.experiment.start_time)
        .unwrap_or(0.0);
    let stop = (options.stop_time)
        .or(system.experiment.stop_time)
        .unwrap_or(1.0);
    let step = (options.step_size)
        .or(system.experiment.step_size)
        .unwrap_or(stop * 1e-2);
    Grid::new(start, stop, step)
}

/// Every parameter override names `component.variable` of a component of the system.
pub(super) fn check_parameter_names(system: &System, options: &RunOptions) -> Result<()> {
    let set_names = options.parameter_set.iter().map(|p| &p.name);
    for name in (options.parameters.iter().map(|(name, _)| name)).chain(set_names) {
        let (target, _) = name.split_once('.').ok_or_else(|| {
            Error::Usage(format!("parameter `{name}` must be component.variable"))
        })?;
        if system.component(target).is_none() {
            // Name the components: a bare FMU's is its model identifier (`pam_arm_plant`), not the
            // `plant` of the systems' parameter sets.
            let names: Vec<&str> = system.components.iter().map(|c| c.name.as_str()).collect();
            return Err(Error::Usage(format!(
                "parameter `{name}`: no component `{target}` (components: {})",
                names.join(", ")
            )));
        }
    }
    Ok(())
}

/// Opens every component's FMU, FMI 2.0 or 3.0, named in errors as the system names it.
pub(super) fn open_fmus(file: &SystemFile) -> Result<Vec<AnyFmu>> {
    Ok((file.system.components.iter())
        .map(|c| AnyFmu::open_as(file.component_path(c), file.component_display_path(c)))
        .collect::<fmi_import::Result<_>>()?)
}

/// Whether a view variable is a numeric output (a slot and a column).
fn is_numeric_output(fmu: &AnyFmu, index: usize, variable: &ScalarVariable) -> bool {
    variable.causality == Causality::Output && fmu.element(index).access.is_numeric()
}

fn column(component: &str, variable: &ScalarVariable, causality: Causality) -> Column {
    Column {
        name: format!("{component}.{}", variable.name),
        component: component.to_string(),
        variable: variable.name.clone(),
        base_type: variable.value.base_type(),
        causality,
        unit: unit_of(&variable.value),
    }
}

/// The output slots: every numeric output of every component, in SSD and variable order, with
/// their columns; `slot_of[(component, variable)]`.
pub(super) struct Slots {
    pub(super) slot_of: HashMap<(String, String), usize>,
    pub(super) columns: Vec<Column>,
}

pub(super) fn output_slots(system: &System, fmus: &[AnyFmu]) -> Slots {
    let mut slots = Slots {
        slot_of: HashMap::new(),
        columns: Vec::new(),
    };
    for (component, fmu) in system.components.iter().zip(fmus) {
        for (index, variable) in fmu.description().model_variables.iter().enumerate() {
            if is_numeric_output(fmu, index, variable) {
                let key = (component.name.clone(), variable.name.clone());
                slots.slot_of.insert(key, slots.columns.len());
                slots
                    .columns
                    .push(column(&component.name, variable, Causality::Output));
            }
        }
    }
    slots
}

/// Where input `variable` of `component` takes its value: a connection, a column of the input
/// table, or nothing (it keeps its start value).
fn input_source(
    system: &System,
    options: &RunOptions,
    slots: &Slots,
    component: &Component,
    variable: &ScalarVariable,
) -> Result<Option<Source>> {
    let full_name = format!("{}.{}", component.name, variable.name);
    let connection = system.connections.iter().find(|c| {
        c.end_element.as_deref() == Some(component.name.as_str())
            && c.end_connector == variable.name
    });
    let Some(c) = connection else {
        return Ok((options.inputs.as_ref())
            .and_then(|t| t.column_index(&full_name))
            .map(Source::Table));
    };
    let start_element = c.start_element.as_ref().ok_or_else(|| {
        Error::System(format!(
            "input `{full_name}` is connected to a system connector; not supported"
        ))
    })?;
    let slot = *(slots.slot_of)
        .get(&(start_element.clone(), c.start_connector.clone()))
        .ok_or_else(|| {
            Error::System(format!(
                "input `{full_name}` is connected to `{start_element}.{}`, which is not a numeric output",
                c.start_connector
            ))
        })?;
    Ok(Some(Source::Slot(slot)))
}

/// The inputs of one component that something feeds: their ports, sources and columns. An
/// array input is fed element by element, but set whole: every element or none.
pub(super) struct Inputs {
    pub(super) ports: TypedPorts,
    pub(super) sources: Vec<Source>,
    pub(super) columns: Vec<(Column, Source)>,
}

pub(super) fn component_inputs(
    system: &System,
    options: &RunOptions,
    slots: &Slots,
    component: &Component,
    fmu: &AnyFmu,
) -> Result<Inputs> {
    let mut inputs = Inputs {
        ports: TypedPorts::default(),
        sources: Vec::new(),
        columns: Vec::new(),
    };
    let variables = &fmu.description().model_variables;
    let mut fed_elements: HashMap<u32, (usize, usize, String)> = HashMap::new();
    for (index, variable) in variables.iter().enumerate() {
        if variable.causality != Causality::Input {
            continue;
        }
        let element = fmu.element(index);
        let Some(source) = input_source(system, options, slots, component, variable)? else {
            continue;
        };
        let full_name = format!("{}.{}", component.name, variable.name);
        if !element.access.is_numeric() {
            return Err(Error::System(format!(
                "input `{full_name}`: {:?} connections are not supported",
                element.access
            )));
        }
        if element.count > 1 {
            let fed = fed_elements.entry(element.value_reference).or_insert((
                0,
                element.count,
                full_name.clone(),
            ));
            fed.0 += 1;
        }
        inputs.ports.push(element, inputs.sources.len());
        inputs.sources.push(source);
        inputs
            .columns
            .push((column(&component.name, variable, Causality::Input), source));
    }
    if let Some((fed, count, name)) = fed_elements.values().find(|(fed, count, _)| fed != count) {
        return Err(Error::System(format!(
            "input `{name}`: {fed} of the array's {count} elements are fed (a connection or an --input column); an array input is set whole: feed every element or none"
        )));
    }
    Ok(inputs)
}

/// The parameters of `component` in the order they apply: the system's, the parameter set's,
/// the overrides. An element of an array parameter is set with the whole array: the start values
/// with the elements given replaced.
pub(super) fn component_parameters(
    system: &System,
    options: &RunOptions,
    component: &Component,
    fmu: &AnyFmu,
) -> Result<Vec<Setting>> {
    let name = component.name.as_str();
    type Typed<'a> = Option<(SspType, Option<&'a model_description::Unit>)>;
    let mut given: Vec<(&str, Typed, &str)> = Vec::new();
    for p in system.parameters.iter().filter(|p| p.component == name) {
        given.push((&p.variable, Some((p.value_type, p.unit.as_ref())), &p.value));
    }
    for p in &options.parameter_set {
        if let Some((target, variable)) = p.name.split_once('.')
            && target == name
        {
            given.push((variable, Some((p.value_type, p.unit.as_ref())), &p.value));
        }
    }
    for (full, text) in &options.parameters {
        if let Some((target, variable)) = full.split_once('.')
            && target == name
        {
            given.push((variable, None, text));
        }
    }
    let mut settings: Vec<Setting> = Vec::new();
    for (variable, typed, text) in given {
        let integer =
            typed.is_none_or(|(t, _)| matches!(t, SspType::Integer | SspType::Enumeration));
        if let Some(setting) = wide_integer(fmu, variable, text).filter(|_| integer) {
            settings.push(setting);
            continue;
        }
        let (index, value) = parameter_value(fmu, name, variable, typed, text)?;
        let element = fmu.element(index);
        if element.count == 1 {
            settings.push(Setting::Scalar(element.value_reference, value));
        } else {
            set_array_element(&mut settings, fmu, index, element, value.as_f64());
        }
    }
    Ok(settings)
}

/// An integer parameter past `Value::Integer`'s 32 bits for a scalar FMI 3.0 Int64, UInt64 or
/// UInt32 variable (the instance checks the type's range); None for anything else.
fn wide_integer(fmu: &AnyFmu, variable: &str, text: &str) -> Option<Setting> {
    let variables = &fmu.description().model_variables;
    let index = variables.iter().position(|v| v.name == variable)?;
    let element = fmu.element(index);
    let wide = matches!(
        element.access,
        Access::Int64 | Access::UInt64 | Access::UInt32
    );
    let text = text.trim();
    if !wide || element.count != 1 || text.parse::<i32>().is_ok() {
        return None;
    }
    Some(Setting::Wide(element.value_reference, text.parse().ok()?))
}

/// Replaces element `element.index` of the array setting of its variable (made from the start
/// values the first time).
fn set_array_element(
    settings: &mut Vec<Setting>,
    fmu: &AnyFmu,
    index: usize,
    element: fmi_import::Element,
    value: f64,
) {
    let existing = settings.iter_mut().find_map(|s| match s {
        Setting::Array(_, reference, values) if *reference == element.value_reference => {
            Some(values)
        }
        _ => None,
    });
    let values = match existing {
        Some(values) => values,
        None => {
            let first = index - element.index;
            let variables = &fmu.description().model_variables[first..first + element.count];
            let starts = variables.iter().map(|v| start_number(&v.value)).collect();
            settings.push(Setting::Array(
                element.access,
                element.value_reference,
                starts,
            ));
            match settings.last_mut() {
                Some(Setting::Array(_, _, values)) => values,
                _ => unreachable!("an array setting was just pushed"),
            }
        }
    };
    values[element.index] = value;
}

/// A view variable's start value as a number (0 without one).
fn start_number(value: &VariableType) -> f64 {
    match value {
        VariableType::Real(r) => r.start.unwrap_or(0.0),
        VariableType::Integer(i) => i.start.map_or(0.0, f64::from),
        VariableType::Enumeration(e) => e.start.map_or(0.0, f64::from),
        VariableType::Boolean(b) => b.start.map_or(0.0, |b| f64::from(u8::from(b))),
        VariableType::String(_) => 0.0,
    }
}

/// Instantiates one component and resolves its ports and parameters.
pub(super) fn component_node(
    system: &System,
    options: &RunOptions,
    slots: &Slots,
    component: &Component,
    fmu: &AnyFmu,
) -> Result<(Node, Vec<(Column, Source)>)> {
    let instance = fmu.instantiate_as(
        &component.name,
        options.logging_on,
        interface_for(fmu, options.mode),
        &options.model_exchange,
    )?;
    let mut outputs = TypedPorts::default();
    for (index, variable) in fmu.description().model_variables.iter().enumerate() {
        if is_numeric_output(fmu, index, variable) {
            let slot = slots.slot_of[&(component.name.clone(), variable.name.clone())];
            outputs.push(fmu.element(index), slot);
        }
    }
    let inputs = component_inputs(system, options, slots, component, fmu)?;
    let parameters = component_parameters(system, options, component, fmu)?;
    let node = Node::new(
        component.name.clone(),
        instance,
        outputs,
        inputs.ports,
        inputs.sources,
        parameters,
    );
    Ok((node, inputs.columns))
}

/// Whether an SSV value of `value_type` may set a variable of `base_type` (SSP 1.0: Real for Real,
/// Integer or Enumeration for Integer and Enumeration variables, Boolean, String; issue 20 finding 2:
/// an Integer or String for a Real was applied as something arbitrary).
fn types_agree(base_type: BaseType, value_type: SspType) -> bool {
    matches!(
        (base_type, value_type),
        (BaseType::Real, SspType::Real)
            | (BaseType::Integer, SspType::Integer | SspType::Enumeration)
            | (BaseType::Boolean, SspType::Boolean)
            | (BaseType::String, SspType::String)
    )
}

/// The value reference and value of a parameter, its SSV type checked against the variable's and
/// its SSV unit converted to the variable's unit (issue 20 finding 3).
fn parameter_value(
    fmu: &AnyFmu,
    component: &str,
    variable: &str,
    typed: Option<(SspType, Option<&model_description::Unit>)>,
    text: &str,
) -> Result<(usize, Value)> {
    let full = format!("{component}.{variable}");
    let variables = &fmu.description().model_variables;
    let index = variables
        .iter()
        .position(|v| v.name == variable)
        .ok_or_else(|| {
            Error::System(format!(
                "parameter `{full}`: `{component}` has no variable `{variable}`"
            ))
        })?;
    let scalar = &variables[index];
    let base_type = scalar.value.base_type();
    if let Some((value_type, _)) = typed
        && !types_agree(base_type, value_type)
    {
        return Err(Error::System(format!(
            "parameter `{full}`: an SSV {} value `{text}` for a {base_type:?} variable",
            value_type.as_str()
        )));
    }
    let mut value = Value::parse(base_type, text)
        .map_err(|e| Error::System(format!("parameter `{full}`: {e}")))?;
    if let (Some((_, Some(unit))), Value::Real(v)) = (typed, &mut value) {
        let to_name = unit_of(&scalar.value);
        let to = to_name.as_deref().and_then(|name| {
            fmu.description()
                .unit_definitions
                .iter()
                .find(|u| u.name == name)
        });
        *v = ssp::convert_unit(*v, unit, to_name.as_deref(), to).map_err(|reason| {
            Error::System(format!(
                "parameter `{full}` = {text} {}: {reason}",
                unit.name
            ))
        })?;
    }
    Ok((index, value))
}

/// `mode` where the FMU offers it, else the interface it has.
pub(super) fn interface_for(fmu: &AnyFmu, mode: fmi_import::Mode) -> fmi_import::Mode {
    use fmi_import::Mode;
    if fmu.supports(mode) {
        mode
    } else if fmu.supports(Mode::CoSimulation) {
        Mode::CoSimulation
    } else {
        Mode::ModelExchange
    }
}

/// Every column of an input table must name an input that no connection feeds, once (issue 20,
/// finding 1: a typo, another component's variable or a parameter was ignored and the run went on
/// with the input's start value).
pub(super) fn check_input_columns(
    system: &System,
    fmus: &[AnyFmu],
    table: &InputTable,
) -> Result<()> {
    let mut seen = std::collections::HashSet::new();
    for (index, name) in table.names().iter().enumerate() {
        let column = index + 2;
        let bad = |reason: String| {
            Error::Usage(format!(
                "{}: column {column} `{name}`: {reason}",
                table.path().display()
            ))
        };
        if !seen.insert(name.as_str()) {
            return Err(bad("appears twice".into()));
        }
        let Some((component, variable)) = name.split_once('.') else {
            return Err(bad("is not `component.variable`".into()));
        };
        let Some(position) = system.components.iter().position(|c| c.name == component) else {
            let names: Vec<&str> = system.components.iter().map(|c| c.name.as_str()).collect();
            return Err(bad(format!(
                "no component `{component}` (components: {})",
                names.join(", ")
            )));
        };
        let Some(scalar) = fmus[position].variable(variable) else {
            return Err(bad(format!("`{component}` has no variable `{variable}`")));
        };
        if scalar.causality != Causality::Input {
            return Err(bad(format!(
                "`{variable}` is not an input (causality {:?})",
                scalar.causality
            )));
        }
        if system
            .connections
            .iter()
            .any(|c| c.end_element.as_deref() == Some(component) && c.end_connector == variable)
        {
            return Err(bad(
                "the input is connected; a connection and a table cannot both feed it".into(),
            ));
        }
        if scalar.value.base_type() == BaseType::String {
            return Err(bad("String inputs cannot be read from a table".into()));
        }
    }
    Ok(())
}

fn unit_of(value: &VariableType) -> Option<String> {
    match value {
        VariableType::Real(real) => real.unit.clone(),
        _ => None,
    }
}

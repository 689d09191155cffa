//! Fixed-step master algorithms over a [`System`]: Jacobi and Gauss-Seidel.
//!
//! **Jacobi** mimics FMPy's `fmpy.ssp.simulation.simulate_ssp` exactly, so that both give the same
//! numbers: components are set up one after the other in SSD order (fmi2Instantiate,
//! fmi2SetupExperiment(startTime, no tolerance, no stop time), parameters, fmi2EnterInitializationMode,
//! fmi2ExitInitializationMode); every connection starts with the value 0; each step sets every
//! component's connected inputs from the values after the previous step, calls fmi2DoStep(t, h) on
//! all components in SSD order, reads their outputs and only then copies outputs to inputs; time is
//! accumulated as `t += h` while `t < stop` (FMPy's loop, including its step count). Default stop
//! time 1 and step stop/100, as FMPy.
//!
//! **Gauss-Seidel** orders the components along the connection graph (a consumer after its
//! producers; a cycle is opened at a component whose outputs do not depend directly on its inputs,
//! by the ModelStructure), initialises them in that order passing outputs to inputs during
//! initialisation mode, and in each step passes a component's new outputs on at once. Its time grid
//! is exact, `t_n = start + n * h`, with `ceil((stop - start) / h - 1e-9)` steps.
//!
//! Rows are recorded at the time the values hold: the first row at the start time (outputs after
//! initialisation), then one row after every `decimation`-th step at `t + h`. FMPy's rows carry the
//! time at the start of the step with the values after it: FMPy row k equals pamsim row k + 1.

mod graph;

use std::time::{Duration, Instant};

use model_description::{BaseType, Causality};

use crate::importer::{Fmu, Instance, Value};
use crate::results::{InputTable, Results};
use crate::system::{SspType, System, SystemFile};
use crate::{Error, Result};

pub use graph::{AlgebraicLoop, algebraic_loop, gauss_seidel_order};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Algorithm {
    /// FMPy-compatible Jacobi (see the module documentation).
    #[default]
    Jacobi,
    GaussSeidel,
}

/// What to run. `None` fields fall back to the system's DefaultExperiment, then to FMPy's defaults.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    pub algorithm: Algorithm,
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub step_size: Option<f64>,
    /// Record every n-th step (0 and 1: every step).
    pub decimation: usize,
    /// Values for unconnected inputs, columns named `component.variable`.
    pub inputs: Option<InputTable>,
    /// Parameter overrides `component.variable` = value text, applied after the system's own.
    pub parameters: Vec<(String, String)>,
    /// fmi2Instantiate's loggingOn.
    pub logging_on: bool,
    /// Show a progress bar on stderr when the run takes longer than a second (and stderr is a terminal).
    pub progress: bool,
}

/// Why a run ended.
#[derive(Debug)]
pub enum Stop {
    Finished,
    /// A component returned fmi2Discard: stopped cleanly; `last_good_time` is the time of the last row.
    Discarded {
        component: String,
        last_good_time: f64,
        message: Option<String>,
    },
    /// A component returned fmi2Error or worse (or another error occurred during the run).
    Failed {
        last_good_time: f64,
        error: Error,
    },
}

/// RMSE per axis per trial, read from an ILC controller's `trial` and `rmse[i]` outputs.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct IlcSummary {
    pub component: String,
    /// Column names, e.g. `rmse[1]`.
    pub axes: Vec<String>,
    /// (finished trial number, RMSE per axis in [`IlcSummary::unit`]) read when `trial` increments.
    pub trials: Vec<(i32, Vec<f64>)>,
    /// Unit of the RMSE values: `deg` when the FMU's `rmse[i]` are in rad (converted), else the FMU's unit.
    pub unit: String,
    /// Factor from the FMU's unit to [`IlcSummary::unit`] (180/pi for rad).
    pub scale: f64,
}

impl IlcSummary {
    pub fn table(&self) -> String {
        let mut text = format!(
            "RMSE per axis per trial ({}; {}):\n{:>6}",
            self.component, self.unit, "trial"
        );
        for axis in &self.axes {
            text.push_str(&format!(" {axis:>12}"));
        }
        text.push('\n');
        for (trial, values) in &self.trials {
            text.push_str(&format!("{trial:>6}"));
            for value in values {
                text.push_str(&format!(" {value:>12.5}"));
            }
            text.push('\n');
        }
        text
    }
}

#[derive(Debug)]
pub struct RunResult {
    pub results: Results,
    pub stop: Stop,
    pub steps: u64,
    pub ilc: Option<IlcSummary>,
    pub wall_time: Duration,
}

impl RunResult {
    /// `Err` for a failed run, `Ok` for finished and discarded runs.
    pub fn into_result(self) -> Result<RunResult> {
        match self.stop {
            Stop::Failed { error, .. } => Err(error),
            _ => Ok(self),
        }
    }
}

#[derive(Debug, Clone, Copy)]
enum Source {
    Slot(usize),
    Table(usize),
}

#[derive(Debug, Default)]
struct TypedPorts {
    real: Vec<u32>,
    real_at: Vec<usize>,
    integer: Vec<u32>,
    integer_at: Vec<usize>,
    boolean: Vec<u32>,
    boolean_at: Vec<usize>,
}

impl TypedPorts {
    fn push(&mut self, base_type: BaseType, reference: u32, position: usize) {
        match base_type {
            BaseType::Real => {
                self.real.push(reference);
                self.real_at.push(position);
            }
            BaseType::Integer => {
                self.integer.push(reference);
                self.integer_at.push(position);
            }
            BaseType::Boolean => {
                self.boolean.push(reference);
                self.boolean_at.push(position);
            }
            BaseType::String => unreachable!("strings are filtered out before"),
        }
    }
}

struct Node {
    name: String,
    instance: Instance,
    /// Outputs: read into `slots[first_slot + k]`.
    outputs: TypedPorts,
    /// Inputs: value `k` of the input buffer goes to the port; `input_sources[k]` says where from.
    inputs: TypedPorts,
    input_sources: Vec<Source>,
    input_buffer: Vec<f64>,
    real_buffer: Vec<f64>,
    integer_buffer: Vec<i32>,
    boolean_buffer: Vec<bool>,
}

impl Node {
    fn read_outputs(&mut self, slots: &mut [f64]) -> Result<()> {
        let ports = &self.outputs;
        self.real_buffer.resize(ports.real.len(), 0.0);
        self.instance.get_real(&ports.real, &mut self.real_buffer)?;
        for (value, &slot) in self.real_buffer.iter().zip(&ports.real_at) {
            slots[slot] = *value;
        }
        self.integer_buffer.resize(ports.integer.len(), 0);
        self.instance
            .get_integer(&ports.integer, &mut self.integer_buffer)?;
        for (value, &slot) in self.integer_buffer.iter().zip(&ports.integer_at) {
            slots[slot] = f64::from(*value);
        }
        self.boolean_buffer.resize(ports.boolean.len(), false);
        self.instance
            .get_boolean(&ports.boolean, &mut self.boolean_buffer)?;
        for (value, &slot) in self.boolean_buffer.iter().zip(&ports.boolean_at) {
            slots[slot] = f64::from(u8::from(*value));
        }
        Ok(())
    }

    fn write_inputs(&mut self, slots: &[f64], table: Option<&InputTable>, time: f64) -> Result<()> {
        if self.input_sources.is_empty() {
            return Ok(());
        }
        for (value, source) in self.input_buffer.iter_mut().zip(&self.input_sources) {
            *value = match *source {
                Source::Slot(slot) => slots[slot],
                Source::Table(column) => table.map(|t| t.value(column, time, true)).unwrap_or(0.0),
            };
        }
        let ports = &self.inputs;
        self.real_buffer.clear();
        self.real_buffer
            .extend(ports.real_at.iter().map(|&k| self.input_buffer[k]));
        self.instance.set_real(&ports.real, &self.real_buffer)?;
        self.integer_buffer.clear();
        self.integer_buffer.extend(
            ports
                .integer_at
                .iter()
                .map(|&k| self.input_buffer[k] as i32),
        );
        self.instance
            .set_integer(&ports.integer, &self.integer_buffer)?;
        self.boolean_buffer.clear();
        self.boolean_buffer.extend(
            ports
                .boolean_at
                .iter()
                .map(|&k| self.input_buffer[k] != 0.0),
        );
        self.instance
            .set_boolean(&ports.boolean, &self.boolean_buffer)
    }
}

/// A prepared run: FMUs opened and instantiated, ports resolved, not yet initialised.
pub struct Simulation {
    nodes: Vec<Node>,
    order: Vec<usize>,
    /// One value per recorded output and connected input: the record columns.
    slots: usize,
    /// Record columns: output slots, then inputs (shown with the value of their source).
    columns: Vec<(String, Source)>,
    parameters: Vec<Vec<(u32, Value)>>,
    options: RunOptions,
    start: f64,
    stop: f64,
    step: f64,
    ilc: Option<IlcPorts>,
    _fmus: Vec<Fmu>,
}

impl std::fmt::Debug for Simulation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Simulation")
            .field(
                "components",
                &self.nodes.iter().map(|n| &n.name).collect::<Vec<_>>(),
            )
            .finish()
    }
}

fn parameter_value(
    fmu: &Fmu,
    component: &str,
    variable: &str,
    value_type: Option<SspType>,
    text: &str,
) -> Result<(u32, Value)> {
    let scalar = fmu.variable(variable).ok_or_else(|| {
        Error::System(format!(
            "parameter `{component}.{variable}`: `{component}` has no variable `{variable}`"
        ))
    })?;
    let base_type = scalar.value.base_type();
    let value = match (base_type, value_type) {
        // SSV Enumeration values may be item names; pamsim writes them as Integers.
        (BaseType::Integer, Some(SspType::Real)) => Value::Integer(
            text.trim()
                .parse::<f64>()
                .map(|v| v as i32)
                .map_err(|_| Error::System(format!("`{text}` is not a number")))?,
        ),
        _ => Value::parse(base_type, text)
            .map_err(|e| Error::System(format!("parameter `{component}.{variable}`: {e}")))?,
    };
    Ok((scalar.value_reference, value))
}

impl Simulation {
    pub fn new(file: &SystemFile, options: RunOptions) -> Result<Simulation> {
        let system: &System = &file.system;
        let fmus: Vec<Fmu> = system
            .components
            .iter()
            .map(|c| file.open_component(c))
            .collect::<Result<_>>()?;
        let start = options
            .start_time
            .or(system.experiment.start_time)
            .unwrap_or(0.0);
        let stop = options
            .stop_time
            .or(system.experiment.stop_time)
            .unwrap_or(1.0);
        let step = options
            .step_size
            .or(system.experiment.step_size)
            .unwrap_or(stop * 1e-2);
        if step.is_nan() || step <= 0.0 || !step.is_finite() {
            return Err(Error::Usage(format!(
                "step size must be positive, got {step}"
            )));
        }
        if stop.is_nan() || start.is_nan() || stop < start {
            return Err(Error::Usage(format!(
                "stop time {stop} is before start time {start}"
            )));
        }
        // Slots: every numeric output of every component.
        let mut slot_of = std::collections::HashMap::new();
        let mut columns = Vec::new();
        for (component, fmu) in system.components.iter().zip(&fmus) {
            for variable in &fmu.description().model_variables {
                if variable.causality == Causality::Output
                    && variable.value.base_type() != BaseType::String
                {
                    slot_of.insert(
                        (component.name.clone(), variable.name.clone()),
                        columns.len(),
                    );
                    columns.push((
                        format!("{}.{}", component.name, variable.name),
                        Source::Slot(columns.len()),
                    ));
                }
            }
        }
        let slots = columns.len();
        let mut nodes = Vec::new();
        let mut parameters = Vec::new();
        let mut input_columns = Vec::new();
        for (component, fmu) in system.components.iter().zip(&fmus) {
            let instance = fmu.instantiate(&component.name, options.logging_on)?;
            let mut outputs = TypedPorts::default();
            let mut inputs = TypedPorts::default();
            let mut input_sources = Vec::new();
            for variable in &fmu.description().model_variables {
                let base_type = variable.value.base_type();
                if variable.causality == Causality::Output && base_type != BaseType::String {
                    outputs.push(
                        base_type,
                        variable.value_reference,
                        slot_of[&(component.name.clone(), variable.name.clone())],
                    );
                }
                if variable.causality != Causality::Input {
                    continue;
                }
                let full_name = format!("{}.{}", component.name, variable.name);
                let connection = system.connections.iter().find(|c| {
                    c.end_element.as_deref() == Some(component.name.as_str())
                        && c.end_connector == variable.name
                });
                let source = match connection {
                    Some(c) => {
                        let start_element = c.start_element.as_ref().ok_or_else(|| Error::System(format!("input `{full_name}` is connected to a system connector; not supported")))?;
                        let slot = *slot_of.get(&(start_element.clone(), c.start_connector.clone())).ok_or_else(|| {
                            Error::System(format!("input `{full_name}` is connected to `{start_element}.{}`, which is not a numeric output", c.start_connector))
                        })?;
                        Some(Source::Slot(slot))
                    }
                    None => options
                        .inputs
                        .as_ref()
                        .and_then(|t| t.column_index(&full_name))
                        .map(Source::Table),
                };
                if let Some(source) = source {
                    if base_type == BaseType::String {
                        return Err(Error::System(format!(
                            "input `{full_name}`: String connections are not supported"
                        )));
                    }
                    inputs.push(base_type, variable.value_reference, input_sources.len());
                    input_sources.push(source);
                    input_columns.push((full_name, source));
                }
            }
            let mut values = Vec::new();
            for parameter in system
                .parameters
                .iter()
                .filter(|p| p.component == component.name)
            {
                values.push(parameter_value(
                    fmu,
                    &component.name,
                    &parameter.variable,
                    Some(parameter.value_type),
                    &parameter.value,
                )?);
            }
            for (name, text) in &options.parameters {
                let (target, variable) = name.split_once('.').ok_or_else(|| {
                    Error::Usage(format!("parameter `{name}` must be component.variable"))
                })?;
                if system.component(target).is_none() {
                    return Err(Error::Usage(format!(
                        "parameter `{name}`: no component `{target}`"
                    )));
                }
                if target == component.name {
                    values.push(parameter_value(fmu, target, variable, None, text)?);
                }
            }
            parameters.push(values);
            let count = input_sources.len();
            nodes.push(Node {
                name: component.name.clone(),
                instance,
                outputs,
                inputs,
                input_sources,
                input_buffer: vec![0.0; count],
                real_buffer: Vec::new(),
                integer_buffer: Vec::new(),
                boolean_buffer: Vec::new(),
            });
        }
        columns.extend(input_columns);
        // Neither algorithm iterates: a true algebraic loop would be broken by a silent delay.
        if let Some(found) = algebraic_loop(system, &fmus) {
            return Err(Error::System(format!(
                "algebraic loop by the FMUs' ModelStructure dependencies: {found}; {:?} does not solve algebraic loops",
                options.algorithm
            )));
        }
        let order = match options.algorithm {
            Algorithm::Jacobi => (0..nodes.len()).collect(),
            Algorithm::GaussSeidel => gauss_seidel_order(system, &fmus),
        };
        let ilc = find_ilc(system, &fmus, &slot_of);
        Ok(Simulation {
            nodes,
            order,
            slots,
            columns,
            parameters,
            options,
            start,
            stop,
            step,
            ilc,
            _fmus: fmus,
        })
    }

    /// The record column names (after `time`).
    pub fn column_names(&self) -> Vec<String> {
        self.columns.iter().map(|(n, _)| n.clone()).collect()
    }

    /// The component names in the order the algorithm steps them.
    pub fn step_order(&self) -> Vec<String> {
        self.order
            .iter()
            .map(|&i| self.nodes[i].name.clone())
            .collect()
    }

    /// Initialises every instance. Returns the outputs after initialisation (the first row) and
    /// leaves in `slots` the values the connections carry into the first step.
    fn initialise(&mut self, slots: &mut [f64]) -> Result<Vec<f64>> {
        let table = self.options.inputs.clone();
        match self.options.algorithm {
            Algorithm::Jacobi => {
                for (node, parameters) in self.nodes.iter_mut().zip(&self.parameters) {
                    node.instance.setup_experiment(None, self.start, None)?;
                    for (reference, value) in parameters {
                        node.instance.set_value(*reference, value)?;
                    }
                    node.instance.enter_initialization_mode()?;
                    node.instance.exit_initialization_mode()?;
                }
                let mut initial = vec![0.0; slots.len()];
                for node in &mut self.nodes {
                    node.read_outputs(&mut initial)?;
                }
                // As in FMPy, connections carry 0 into the first step.
                slots.iter_mut().for_each(|slot| *slot = 0.0);
                Ok(initial)
            }
            Algorithm::GaussSeidel => {
                for (node, parameters) in self.nodes.iter_mut().zip(&self.parameters) {
                    node.instance.setup_experiment(None, self.start, None)?;
                    for (reference, value) in parameters {
                        node.instance.set_value(*reference, value)?;
                    }
                    node.instance.enter_initialization_mode()?;
                }
                for position in 0..self.order.len() {
                    let node = &mut self.nodes[self.order[position]];
                    node.write_inputs(slots, table.as_ref(), self.start)?;
                    node.instance.exit_initialization_mode()?;
                    node.read_outputs(slots)?;
                }
                Ok(slots.to_vec())
            }
        }
    }

    fn record(&self, results: &mut Results, row: &mut Vec<f64>, time: f64, slots: &[f64]) {
        row.clear();
        let table = self.options.inputs.as_ref();
        row.extend(self.columns.iter().map(|(_, source)| match *source {
            Source::Slot(slot) => slots[slot],
            Source::Table(column) => table.map(|t| t.value(column, time, true)).unwrap_or(0.0),
        }));
        results.push_row(time, row);
    }

    /// Runs the simulation to the end (or to the first Discard or Error).
    pub fn run(mut self) -> RunResult {
        let began = Instant::now();
        let mut results = Results::new(self.column_names());
        let mut slots = vec![0.0; self.slots];
        let mut row = Vec::with_capacity(self.columns.len());
        let mut steps = 0u64;
        let mut ilc = self.ilc.as_ref().map(|(_, component, _, axes, unit)| {
            let (unit, scale) = match unit.as_deref() {
                Some("rad") => ("deg".to_string(), 180.0 / std::f64::consts::PI),
                other => (other.unwrap_or("").to_string(), 1.0),
            };
            IlcSummary {
                component: component.clone(),
                axes: axes.iter().map(|(name, _)| name.clone()).collect(),
                trials: Vec::new(),
                unit,
                scale,
            }
        });
        let initial = match self.initialise(&mut slots) {
            Ok(initial) => initial,
            Err(error) => {
                return RunResult {
                    results,
                    stop: Stop::Failed {
                        last_good_time: self.start,
                        error,
                    },
                    steps,
                    ilc,
                    wall_time: began.elapsed(),
                };
            }
        };
        self.record(&mut results, &mut row, self.start, &initial);
        let mut last_trial = self.ilc.as_ref().map(|(_, _, slot, _, _)| initial[*slot]);
        let decimation = self.options.decimation.max(1) as u64;
        let table = self.options.inputs.clone();
        let mut progress = Progress::new(self.options.progress, self.start, self.stop);
        let mut next = slots.clone();
        let mut time = self.start;
        let step = self.step;
        let mut stop = Stop::Finished;
        // Jacobi: FMPy's loop, accumulating `time += step` while `time < stop` (so 0.1 ten times is
        // 0.9999999999999999 and FMPy takes an eleventh step). Gauss-Seidel: the exact grid
        // `start + n * step`, n = 1..=N with N the rounded number of steps.
        let exact_steps = (((self.stop - self.start) / step) - 1e-9).ceil().max(0.0) as u64;
        'steps: while match self.options.algorithm {
            Algorithm::Jacobi => time < self.stop,
            Algorithm::GaussSeidel => steps < exact_steps,
        } {
            match self.options.algorithm {
                Algorithm::Jacobi => {
                    for node in &mut self.nodes {
                        let outcome = node
                            .write_inputs(&slots, table.as_ref(), time)
                            .and_then(|_| node.instance.do_step(time, step, true))
                            .and_then(|_| node.read_outputs(&mut next));
                        if let Err(error) = outcome {
                            stop = stop_reason(&node.name, time, error);
                            break 'steps;
                        }
                    }
                    slots.copy_from_slice(&next);
                }
                Algorithm::GaussSeidel => {
                    for position in 0..self.order.len() {
                        let node = &mut self.nodes[self.order[position]];
                        let outcome = node
                            .write_inputs(&slots, table.as_ref(), time)
                            .and_then(|_| node.instance.do_step(time, step, true))
                            .and_then(|_| node.read_outputs(&mut slots));
                        if let Err(error) = outcome {
                            stop = stop_reason(&node.name, time, error);
                            break 'steps;
                        }
                    }
                }
            }
            steps += 1;
            time = match self.options.algorithm {
                Algorithm::Jacobi => time + step,
                Algorithm::GaussSeidel => self.start + steps as f64 * step,
            };
            if let (Some((_, _, trial_slot, axes, _)), Some(summary)) =
                (self.ilc.as_ref(), ilc.as_mut())
            {
                let trial = slots[*trial_slot];
                if last_trial.is_some_and(|previous| trial > previous) {
                    summary.trials.push((
                        last_trial.unwrap_or(0.0) as i32,
                        axes.iter()
                            .map(|(_, slot)| slots[*slot] * summary.scale)
                            .collect(),
                    ));
                }
                last_trial = Some(trial);
            }
            if steps.is_multiple_of(decimation) {
                self.record(&mut results, &mut row, time, &slots);
            }
            progress.update(time);
        }
        if matches!(stop, Stop::Finished) && !steps.is_multiple_of(decimation) {
            self.record(&mut results, &mut row, time, &slots);
        }
        progress.finish();
        for node in &mut self.nodes {
            if let Err(error) = node.instance.terminate()
                && matches!(stop, Stop::Finished)
            {
                stop = Stop::Failed {
                    last_good_time: time,
                    error,
                };
            }
        }
        RunResult {
            results,
            stop,
            steps,
            ilc,
            wall_time: began.elapsed(),
        }
    }
}

fn stop_reason(component: &str, time: f64, error: Error) -> Stop {
    match error {
        Error::Discard { message, .. } => Stop::Discarded {
            component: component.to_string(),
            last_good_time: time,
            message,
        },
        error => Stop::Failed {
            last_good_time: time,
            error,
        },
    }
}

/// The ILC outputs of a controller: (component index, name, slot of `trial`, (`rmse[i]`, slot), unit of `rmse[1]`).
fn find_ilc(
    system: &System,
    fmus: &[Fmu],
    slot_of: &std::collections::HashMap<(String, String), usize>,
) -> Option<IlcPorts> {
    for (index, (component, fmu)) in system.components.iter().zip(fmus).enumerate() {
        let description = fmu.description();
        let is_integer_output = |name: &str| {
            description.variable(name).is_some_and(|v| {
                v.causality == Causality::Output && v.value.base_type() == BaseType::Integer
            })
        };
        if !is_integer_output("trial") {
            continue;
        }
        let mut axes = Vec::new();
        for axis in 1.. {
            let name = format!("rmse[{axis}]");
            match description.variable(&name) {
                Some(v)
                    if v.causality == Causality::Output
                        && v.value.base_type() == BaseType::Real =>
                {
                    axes.push((name.clone(), slot_of[&(component.name.clone(), name)]));
                }
                _ => break,
            }
        }
        if !axes.is_empty() {
            let unit = match description.variable("rmse[1]").map(|v| &v.value) {
                Some(model_description::VariableType::Real(real)) => real.unit.clone(),
                _ => None,
            };
            return Some((
                index,
                component.name.clone(),
                slot_of[&(component.name.clone(), "trial".to_string())],
                axes,
                unit,
            ));
        }
    }
    None
}

type IlcPorts = (usize, String, usize, Vec<(String, usize)>, Option<String>);

/// A hand-rolled progress bar on stderr, shown only after a second and only on a terminal.
struct Progress {
    enabled: bool,
    began: Instant,
    last_draw: Option<Instant>,
    start: f64,
    stop: f64,
}

impl Progress {
    fn new(enabled: bool, start: f64, stop: f64) -> Progress {
        use std::io::IsTerminal;
        Progress {
            enabled: enabled && std::io::stderr().is_terminal(),
            began: Instant::now(),
            last_draw: None,
            start,
            stop,
        }
    }

    fn update(&mut self, time: f64) {
        if !self.enabled {
            return;
        }
        let now = Instant::now();
        if now.duration_since(self.began) < Duration::from_secs(1)
            || self
                .last_draw
                .is_some_and(|t| now.duration_since(t) < Duration::from_millis(100))
        {
            return;
        }
        self.last_draw = Some(now);
        let fraction = ((time - self.start) / (self.stop - self.start)).clamp(0.0, 1.0);
        let filled = (fraction * 40.0) as usize;
        let elapsed = now.duration_since(self.began).as_secs_f64();
        let remaining = if fraction > 0.0 {
            elapsed * (1.0 - fraction) / fraction
        } else {
            0.0
        };
        eprint!(
            "\r[{}{}] {:5.1}%  t = {time:.3} s  {elapsed:.0} s elapsed, ~{remaining:.0} s left ",
            "#".repeat(filled),
            ".".repeat(40 - filled),
            fraction * 100.0
        );
    }

    fn finish(&mut self) {
        if self.last_draw.is_some() {
            eprintln!();
        }
    }
}

/// Opens a system file and runs it (Failed runs become `Err`).
pub fn run_system(path: impl AsRef<std::path::Path>, options: RunOptions) -> Result<RunResult> {
    let file = SystemFile::open_any(path)?;
    Simulation::new(&file, options)?.run().into_result()
}

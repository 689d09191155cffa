//! A system that a library user drives: [`Simulation`] with OMSimulator's verbs
//! ([`initialize`](Simulation::initialize), [`step`](Simulation::step) /
//! [`step_until`](Simulation::step_until), [`reset`](Simulation::reset),
//! [`terminate`](Simulation::terminate)), an [`Algorithm`] that says what one step does, and
//! [`Observer`]s that watch (CSV recorder, in-memory recorder, ILC summary, progress bar). The
//! loop knows nothing about what its observers do.
//!
//! ```no_run
//! use cosim::simulation::{MemoryRecorder, Observer, RunOptions, Simulation};
//! use ssp::SystemFile;
//! let file = SystemFile::open_any("dist/rehab-ilc.ssp")?;
//! let mut simulation = Simulation::new(&file, RunOptions::default())?;
//! let mut recorder = MemoryRecorder::columns(&["plant.joint[1].angle"]);
//! simulation.initialize()?;
//! simulation.step_until(10.0, &mut [&mut recorder as &mut dyn Observer])?;
//! simulation.terminate()?;
//! # Ok::<(), cosim::Error>(())
//! ```

pub mod interrupt;
mod network;
mod observers;

use std::path::Path;
use std::time::{Duration, Instant};

use model_description::{BaseType, Causality, VariableType};

use crate::algorithms::{Algorithm, AlgorithmKind, Grid};
use crate::results::{InputTable, Results};
use crate::{Error, Result};
use fmi_import::{Fmu, Value};
use ssp::{SspType, System, SystemFile};

pub use network::{Carried, Network};
use network::{Node, Source, TypedPorts};
pub use observers::{
    Column, IlcObserver, IlcSummary, MemoryRecorder, Observer, ProgressObserver, Row,
};

/// What to run. `None` fields fall back to the system's DefaultExperiment, then to FMPy's defaults.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    pub algorithm: AlgorithmKind,
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub step_size: Option<f64>,
    /// Record every n-th step (0 and 1: every step).
    pub decimation: usize,
    /// Values for unconnected inputs, columns named `component.variable`.
    pub inputs: Option<InputTable>,
    /// A parameter set (`--parameter-set`, an SSV read by `ssp::read_ssv`): typed values with
    /// units, applied after the system's own parameters and before `parameters`.
    pub parameter_set: Vec<ssp::SsvParameter>,
    /// Parameter overrides `component.variable` = value text, applied after the system's own.
    pub parameters: Vec<(String, String)>,
    /// fmi2Instantiate's loggingOn.
    pub logging_on: bool,
    /// The interface of FMUs that offer both (default Co-Simulation, as FMPy); an FMU with one
    /// interface runs with that one.
    pub mode: fmi_import::Mode,
    /// The solver of Model Exchange components (each integrated to the communication points on
    /// its own, see `fmi_import::MeSettings`).
    pub model_exchange: fmi_import::MeSettings,
    /// [`Simulation::run`]: show a progress bar on stderr when the run takes longer than a second
    /// (and stderr is a terminal).
    pub progress: bool,
}

/// Why a run ended.
#[derive(Debug)]
pub enum Stop {
    Finished,
    /// A component ended the simulation itself (FMI 2.0: fmi2Discard with fmi2Terminated; FMI
    /// 3.0: terminateSimulation) at `time`: the step was recorded, every component terminated.
    /// A normal end, like [`Stop::Finished`].
    Ended {
        component: String,
        time: f64,
    },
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
    /// A signal (Ctrl-C, SIGTERM) asked the run to stop; `last_good_time` is the time of the last row.
    Interrupted {
        last_good_time: f64,
    },
}

impl Stop {
    /// One line for people: `finished`, `discarded by C at t = ...`, `failed at t = ...: ...`.
    pub fn describe(&self) -> String {
        match self {
            Stop::Finished => "finished".into(),
            Stop::Ended { component, time } => {
                format!("ended by {component} at t = {time} (the FMU ended the simulation)")
            }
            Stop::Discarded {
                component,
                last_good_time,
                message,
            } => format!(
                "discarded by {component} at t = {}{}",
                crate::algorithms::num(*last_good_time),
                message
                    .as_ref()
                    .map(|m| format!(": {m}"))
                    .unwrap_or_default()
            ),
            Stop::Failed {
                last_good_time,
                error,
            } => format!(
                "failed at t = {}: {error}",
                crate::algorithms::num(*last_good_time)
            ),
            Stop::Interrupted { last_good_time } => {
                format!(
                    "interrupted at t = {}",
                    crate::algorithms::num(*last_good_time)
                )
            }
        }
    }

    /// Finished, or ended by a component: the run went as it should.
    pub fn is_normal(&self) -> bool {
        matches!(self, Stop::Finished | Stop::Ended { .. })
    }

    fn from_error(error: Error, last_good_time: f64) -> Stop {
        match error {
            Error::Import(fmi_import::Error::Terminated { instance, time }) => Stop::Ended {
                component: instance,
                time,
            },
            Error::Import(fmi_import::Error::Discard {
                instance, message, ..
            }) => Stop::Discarded {
                component: instance,
                last_good_time,
                message,
            },
            Error::Interrupted => Stop::Interrupted { last_good_time },
            error => Stop::Failed {
                last_good_time,
                error,
            },
        }
    }
}

/// How a run went, without its results (those are with the observers).
#[derive(Debug)]
pub struct Outcome {
    pub stop: Stop,
    pub steps: u64,
    /// The time of the last good values (the last row).
    pub end_time: f64,
    pub wall_time: Duration,
}

/// A run with its results in memory ([`Simulation::run`], [`run_system`]).
#[derive(Debug)]
pub struct RunResult {
    pub results: Results,
    pub stop: Stop,
    pub steps: u64,
    pub ilc: Option<IlcSummary>,
    pub wall_time: Duration,
}

impl RunResult {
    /// `Err` for a failed or interrupted run, `Ok` for finished and discarded runs.
    pub fn into_result(self) -> Result<RunResult> {
        match self.stop {
            Stop::Failed { error, .. } => Err(error),
            Stop::Interrupted { .. } => Err(Error::Interrupted),
            _ => Ok(self),
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    Instantiated,
    StepMode,
    /// A component ended the simulation: only terminate() (and reset()) are left.
    Ended,
    Terminated,
    Failed,
}

/// A system's FMUs opened and instantiated, ports resolved: ready to [`initialize`](Self::initialize).
pub struct Simulation {
    network: Network,
    algorithm: Box<dyn Algorithm>,
    columns: Vec<Column>,
    sources: Vec<Source>,
    options: RunOptions,
    grid: Grid,
    time: f64,
    steps: u64,
    phase: Phase,
    /// Whether the observers were given the columns, and the first row after initialisation.
    columns_given: bool,
    started: bool,
    last_recorded: Option<u64>,
    row: Vec<f64>,
    _fmus: Vec<Fmu>,
}

impl std::fmt::Debug for Simulation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Simulation")
            .field("network", &self.network)
            .field("algorithm", &self.algorithm.name())
            .field("time", &self.time)
            .field("phase", &self.phase)
            .finish()
    }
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
    fmu: &Fmu,
    component: &str,
    variable: &str,
    typed: Option<(SspType, Option<&model_description::Unit>)>,
    text: &str,
) -> Result<(u32, Value)> {
    let full = format!("{component}.{variable}");
    let scalar = fmu.variable(variable).ok_or_else(|| {
        Error::System(format!(
            "parameter `{full}`: `{component}` has no variable `{variable}`"
        ))
    })?;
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
    Ok((scalar.value_reference, value))
}

/// `mode` where the FMU offers it, else the interface it has.
fn interface_for(fmu: &Fmu, mode: fmi_import::Mode) -> fmi_import::Mode {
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
fn check_input_columns(system: &System, fmus: &[Fmu], table: &InputTable) -> Result<()> {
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

impl Simulation {
    /// Opens every component's FMU, instantiates it and resolves connections, inputs and parameters.
    pub fn new(file: &SystemFile, options: RunOptions) -> Result<Simulation> {
        let system: &System = &file.system;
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
        let grid = Grid::new(start, stop, step)?;
        let set_names = options.parameter_set.iter().map(|p| &p.name);
        for name in options
            .parameters
            .iter()
            .map(|(name, _)| name)
            .chain(set_names)
        {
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
        let fmus: Vec<Fmu> = system
            .components
            .iter()
            .map(|c| file.open_component(c))
            .collect::<fmi_import::Result<_>>()?;
        if let Some(table) = &options.inputs {
            check_input_columns(system, &fmus, table)?;
        }
        // Slots: every numeric output of every component, in SSD and variable order.
        let mut slot_of = std::collections::HashMap::new();
        let mut columns = Vec::new();
        let mut sources = Vec::new();
        for (component, fmu) in system.components.iter().zip(&fmus) {
            for variable in &fmu.description().model_variables {
                let base_type = variable.value.base_type();
                if variable.causality == Causality::Output && base_type != BaseType::String {
                    slot_of.insert(
                        (component.name.clone(), variable.name.clone()),
                        columns.len(),
                    );
                    sources.push(Source::Slot(columns.len()));
                    columns.push(Column {
                        name: format!("{}.{}", component.name, variable.name),
                        component: component.name.clone(),
                        variable: variable.name.clone(),
                        base_type,
                        causality: Causality::Output,
                        unit: unit_of(&variable.value),
                    });
                }
            }
        }
        let slots = columns.len();
        let mut nodes = Vec::new();
        let mut input_columns = Vec::new();
        for (component, fmu) in system.components.iter().zip(&fmus) {
            let instance = fmu.instantiate_as(
                &component.name,
                options.logging_on,
                interface_for(fmu, options.mode),
                &options.model_exchange,
            )?;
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
                        let start_element = c.start_element.as_ref().ok_or_else(|| {
                            Error::System(format!(
                                "input `{full_name}` is connected to a system connector; not supported"
                            ))
                        })?;
                        let slot = *slot_of
                            .get(&(start_element.clone(), c.start_connector.clone()))
                            .ok_or_else(|| {
                                Error::System(format!(
                                    "input `{full_name}` is connected to `{start_element}.{}`, which is not a numeric output",
                                    c.start_connector
                                ))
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
                    input_columns.push((
                        Column {
                            name: full_name,
                            component: component.name.clone(),
                            variable: variable.name.clone(),
                            base_type,
                            causality: Causality::Input,
                            unit: unit_of(&variable.value),
                        },
                        source,
                    ));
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
                    Some((parameter.value_type, parameter.unit.as_ref())),
                    &parameter.value,
                )?);
            }
            for parameter in &options.parameter_set {
                if let Some((target, variable)) = parameter.name.split_once('.')
                    && target == component.name
                {
                    values.push(parameter_value(
                        fmu,
                        target,
                        variable,
                        Some((parameter.value_type, parameter.unit.as_ref())),
                        &parameter.value,
                    )?);
                }
            }
            for (name, text) in &options.parameters {
                if let Some((target, variable)) = name.split_once('.')
                    && target == component.name
                {
                    values.push(parameter_value(fmu, target, variable, None, text)?);
                }
            }
            nodes.push(Node::new(
                component.name.clone(),
                instance,
                outputs,
                inputs,
                input_sources,
                values,
            ));
        }
        for (column, source) in input_columns {
            columns.push(column);
            sources.push(source);
        }
        // Neither algorithm iterates: a true algebraic loop would be broken by a silent delay.
        if let Some(found) = crate::algorithms::algebraic_loop(system, &fmus) {
            return Err(Error::System(format!(
                "algebraic loop by the FMUs' ModelStructure dependencies: {found}; {:?} does not solve algebraic loops",
                options.algorithm
            )));
        }
        let algorithm = options.algorithm.algorithm();
        let order = algorithm.order(system, &fmus);
        let network = Network {
            nodes,
            order,
            outputs: vec![0.0; slots],
            carried: vec![0.0; slots],
            table: options.inputs.clone(),
            start,
            ended: None,
        };
        Ok(Simulation {
            network,
            algorithm,
            row: Vec::with_capacity(columns.len()),
            columns,
            sources,
            options,
            grid,
            time: start,
            steps: 0,
            phase: Phase::Instantiated,
            columns_given: false,
            started: false,
            last_recorded: None,
            _fmus: fmus,
        })
    }

    /// The record columns (after `time`): every numeric output, then the connected inputs.
    pub fn columns(&self) -> &[Column] {
        &self.columns
    }

    /// The record column names (after `time`).
    pub fn column_names(&self) -> Vec<String> {
        self.columns.iter().map(|c| c.name.clone()).collect()
    }

    /// The component names in the order the algorithm steps them.
    pub fn step_order(&self) -> Vec<String> {
        self.network
            .order()
            .iter()
            .map(|&i| self.network.name(i).to_string())
            .collect()
    }

    pub fn algorithm(&self) -> &dyn Algorithm {
        &*self.algorithm
    }

    /// The time the current values hold.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Communication steps done since initialisation.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    pub fn start_time(&self) -> f64 {
        self.grid.start
    }

    pub fn stop_time(&self) -> f64 {
        self.grid.stop
    }

    pub fn step_size(&self) -> f64 {
        self.grid.step
    }

    /// The time grid (`start + n h`, the last step ending at the stop time).
    pub fn grid(&self) -> Grid {
        self.grid
    }

    /// The current values of every column, as [`Observer::step`] sees them.
    pub fn row(&self) -> Row<'_> {
        Row {
            sources: &self.sources,
            outputs: &self.network.outputs,
            table: self.network.table.as_ref(),
            time: self.time,
        }
    }

    /// The current value of column `name` (`component.variable`).
    pub fn value(&self, name: &str) -> Option<f64> {
        let index = self.columns.iter().position(|c| c.name == name)?;
        Some(self.row().get(index))
    }

    fn expect_phase(&self, phase: Phase, verb: &str) -> Result<()> {
        if self.phase == phase {
            return Ok(());
        }
        Err(Error::Usage(format!(
            "Simulation::{verb} in phase {:?} (needs {phase:?}{})",
            self.phase,
            match phase {
                Phase::Instantiated => ": call reset() first",
                Phase::StepMode if self.phase == Phase::Ended => {
                    ": a component ended the simulation"
                }
                Phase::StepMode => ": call initialize() first",
                _ => "",
            }
        )))
    }

    /// Sets up, parameterises and initialises every instance (by the algorithm). Afterwards
    /// [`row`](Self::row) holds the outputs after initialisation, at the start time.
    pub fn initialize(&mut self) -> Result<()> {
        self.expect_phase(Phase::Instantiated, "initialize")?;
        self.network.clear();
        self.time = self.grid.start;
        self.steps = 0;
        self.last_recorded = None;
        self.started = false;
        match self.algorithm.initialize(&mut self.network) {
            Ok(()) => {
                self.phase = Phase::StepMode;
                Ok(())
            }
            Err(error) => {
                self.phase = Phase::Failed;
                Err(error)
            }
        }
    }

    /// One communication step of every component. A Discard comes back as `Err(Error::Import(Discard))`
    /// and leaves the values of the last good step.
    pub fn step(&mut self) -> Result<()> {
        self.expect_phase(Phase::StepMode, "step")?;
        if self.steps >= self.grid.steps() {
            return Err(Error::Usage(format!(
                "Simulation::step at the stop time t = {}",
                crate::algorithms::num(self.time)
            )));
        }
        let size = self.grid.step_size(self.steps);
        if let Err(error) = self.algorithm.step(&mut self.network, self.time, size) {
            if !error.is_discard() {
                self.phase = Phase::Failed;
            }
            return Err(error);
        }
        self.steps += 1;
        self.time = self.grid.time(self.steps);
        if let Some((instance, time)) = self.network.ended() {
            // As FMPy's simulate_fmu: the row at the FMU's last successful time.
            self.time = self.time.min(time);
            self.phase = Phase::Ended;
            return Err(fmi_import::Error::Terminated {
                instance,
                time: self.time,
            }
            .into());
        }
        Ok(())
    }

    /// Gives the observers the columns, once.
    fn start_observers(&mut self, observers: &mut [&mut dyn Observer]) -> Result<()> {
        if self.columns_given {
            return Ok(());
        }
        self.columns_given = true;
        for observer in observers.iter_mut() {
            observer.start(&self.columns)?;
        }
        Ok(())
    }

    /// Gives the observers the columns (unless given) and the first row, once after initialisation.
    fn observe_start(&mut self, observers: &mut [&mut dyn Observer]) -> Result<()> {
        self.start_observers(observers)?;
        if self.started {
            return Ok(());
        }
        self.started = true;
        self.observe(observers, true)
    }

    fn observe(&mut self, observers: &mut [&mut dyn Observer], record: bool) -> Result<()> {
        let row = self.row();
        for observer in observers.iter_mut() {
            observer.step(&row)?;
        }
        if record {
            self.record_row(observers)?;
        }
        Ok(())
    }

    /// Gathers the current row and gives it to every observer's `record`.
    fn record_row(&mut self, observers: &mut [&mut dyn Observer]) -> Result<()> {
        // The buffer is taken out while the row borrows the rest (no allocation: the Vec moves).
        let mut buffer = std::mem::take(&mut self.row);
        buffer.clear();
        self.row().extend_into(&mut buffer);
        let recorded = observers
            .iter_mut()
            .try_for_each(|observer| observer.record(self.time, &buffer));
        self.row = buffer;
        recorded?;
        self.last_recorded = Some(self.steps);
        Ok(())
    }

    /// Steps until `until` (clamped to the stop time) by the algorithm's time grid, passing every
    /// step to the observers and every `decimation`-th to their `record`. The first call after
    /// [`initialize`](Self::initialize) also gives them the columns and the first row. Ends early
    /// with `Err(Error::Interrupted)` when a signal asked the process to stop.
    pub fn step_until(&mut self, until: f64, observers: &mut [&mut dyn Observer]) -> Result<()> {
        self.expect_phase(Phase::StepMode, "step_until")?;
        self.observe_start(observers)?;
        let steps = self.grid.steps_until(until);
        let decimation = self.options.decimation.max(1) as u64;
        while self.steps < steps {
            if interrupt::requested() {
                return Err(Error::Interrupted);
            }
            match self.step() {
                Err(ended) if ended.is_terminated() => {
                    // The step a component ended the run with is recorded, then the run ends.
                    self.observe(observers, true)?;
                    return Err(ended);
                }
                other => other?,
            }
            self.observe(observers, self.steps.is_multiple_of(decimation))?;
        }
        Ok(())
    }

    /// Gives the observers the current row as a recorded row unless it was the last one recorded
    /// (the end of a decimated run).
    pub fn record_last(&mut self, observers: &mut [&mut dyn Observer]) -> Result<()> {
        if self.last_recorded == Some(self.steps) {
            return Ok(());
        }
        self.record_row(observers)
    }

    /// fmi2Reset on every instance: back to before [`initialize`](Self::initialize), same
    /// parameters. (Needs every FMU to export fmi2Reset.)
    pub fn reset(&mut self) -> Result<()> {
        for node in &mut self.network.nodes {
            node.instance.reset()?;
        }
        self.phase = Phase::Instantiated;
        self.time = self.grid.start;
        self.steps = 0;
        self.columns_given = false;
        self.started = false;
        self.last_recorded = None;
        Ok(())
    }

    /// fmi2Terminate on every instance that is in step mode (instances that failed, or never
    /// left initialisation, are only freed when the Simulation drops). The first error is returned
    /// after every instance had its call.
    pub fn terminate(&mut self) -> Result<()> {
        let mut first = None;
        for node in &mut self.network.nodes {
            if let Err(error) = node.instance.terminate() {
                first.get_or_insert(error);
            }
        }
        self.phase = Phase::Terminated;
        first.map_or(Ok(()), |error| Err(error.into()))
    }

    /// The whole run: initialise, step to the stop time, record the last row, terminate; the
    /// observers see all of it and [`Observer::finish`] at the end. Never panics on an FMU's
    /// failure: how it ended is in the [`Outcome`].
    pub fn run_with(&mut self, observers: &mut [&mut dyn Observer]) -> Outcome {
        let began = Instant::now();
        // The columns first, so a recorder has its header even when initialisation fails.
        let mut stop = match self
            .start_observers(observers)
            .and_then(|()| self.initialize())
            .and_then(|()| {
                self.observe_start(observers)?;
                self.step_until(self.grid.stop, observers)
            }) {
            Ok(()) => Stop::Finished,
            Err(error) => Stop::from_error(error, self.time),
        };
        if stop.is_normal()
            && let Err(error) = self.record_last(observers)
        {
            stop = Stop::from_error(error, self.time);
        }
        if matches!(self.phase, Phase::StepMode | Phase::Ended)
            && let Err(error) = self.terminate()
            && stop.is_normal()
        {
            stop = Stop::from_error(error, self.time);
        }
        for observer in observers.iter_mut() {
            if let Err(error) = observer.finish(&stop)
                && stop.is_normal()
            {
                stop = Stop::from_error(error, self.time);
            }
        }
        Outcome {
            stop,
            steps: self.steps,
            end_time: self.time,
            wall_time: began.elapsed(),
        }
    }

    /// The whole run with every column in memory, the ILC summary and (if asked in the options)
    /// the progress bar.
    pub fn run(mut self) -> RunResult {
        let mut recorder = MemoryRecorder::all();
        let mut ilc = IlcObserver::new();
        let mut progress =
            ProgressObserver::new(self.grid.start, self.grid.stop, self.options.progress);
        let outcome = self.run_with(&mut [&mut recorder, &mut ilc, &mut progress]);
        let mut results = recorder.into_results();
        if results.names.is_empty() && results.values.is_empty() {
            results.names = self.column_names();
        }
        RunResult {
            results,
            stop: outcome.stop,
            steps: outcome.steps,
            ilc: ilc.into_summary(),
            wall_time: outcome.wall_time,
        }
    }
}

/// Opens a system file and runs it with every column in memory (failed runs become `Err`).
pub fn run_system(path: impl AsRef<Path>, options: RunOptions) -> Result<RunResult> {
    let file = SystemFile::open_any(path)?;
    Simulation::new(&file, options)?.run().into_result()
}

/// Opens a system file, runs it with parameter overrides and returns only the named columns
/// (`component.variable`) in memory, with the ILC summary when there is one. For in-process
/// callers such as calibration: nothing is written to disk.
pub fn run_system_columns(
    path: impl AsRef<Path>,
    options: RunOptions,
    columns: &[impl AsRef<str>],
) -> Result<RunResult> {
    let file = SystemFile::open_any(path)?;
    let mut simulation = Simulation::new(&file, options)?;
    let mut recorder = MemoryRecorder::columns(columns);
    let mut ilc = IlcObserver::new();
    let outcome = simulation.run_with(&mut [&mut recorder, &mut ilc]);
    RunResult {
        results: recorder.into_results(),
        stop: outcome.stop,
        steps: outcome.steps,
        ilc: ilc.into_summary(),
        wall_time: outcome.wall_time,
    }
    .into_result()
}

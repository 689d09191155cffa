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

mod build;
pub mod interrupt;
mod network;
mod observers;
mod outcome;

use std::path::Path;
use std::time::Instant;

use crate::algorithms::{Algorithm, AlgorithmKind, Grid};
use crate::results::InputTable;
use crate::{Error, Result};
use fmi_import::AnyFmu;
use ssp::{System, SystemFile};

use network::Source;
pub use network::{Carried, Network};
pub use observers::{
    Column, IlcObserver, IlcSummary, MemoryRecorder, Observer, ProgressObserver, Row,
};
pub use outcome::{Outcome, RunResult, Stop};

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
    _fmus: Vec<AnyFmu>,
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

impl Simulation {
    /// Opens every component's FMU (FMI 2.0 or 3.0), instantiates it and resolves connections,
    /// inputs and parameters.
    pub fn new(file: &SystemFile, options: RunOptions) -> Result<Simulation> {
        let system: &System = &file.system;
        let grid = build::grid_of(system, &options)?;
        build::check_parameter_names(system, &options)?;
        let fmus = build::open_fmus(file)?;
        if let Some(table) = &options.inputs {
            build::check_input_columns(system, &fmus, table)?;
        }
        let slots = build::output_slots(system, &fmus);
        let mut nodes = Vec::new();
        let mut input_columns = Vec::new();
        for (component, fmu) in system.components.iter().zip(&fmus) {
            let (node, columns) = build::component_node(system, &options, &slots, component, fmu)?;
            nodes.push(node);
            input_columns.extend(columns);
        }
        let count = slots.columns.len();
        let mut sources: Vec<Source> = (0..count).map(Source::Slot).collect();
        let mut columns = slots.columns;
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
            outputs: vec![0.0; count],
            carried: vec![0.0; count],
            table: options.inputs.clone(),
            start: grid.start,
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
            time: grid.start,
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

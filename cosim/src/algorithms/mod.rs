//! Fixed-step master algorithms: one [`Algorithm`] trait, two implementations.
//!
//! **[`Jacobi`]** mimics FMPy's `fmpy.ssp.simulation.simulate_ssp` exactly, so that both give the
//! same numbers: components are set up one after the other in SSD order (fmi2Instantiate,
//! fmi2SetupExperiment(startTime, no tolerance, no stop time), parameters, fmi2EnterInitializationMode,
//! fmi2ExitInitializationMode); every connection starts with the value 0; each step sets every
//! component's connected inputs from the values after the previous step, calls fmi2DoStep(t, h) on
//! all components in SSD order, reads their outputs and only then copies outputs to inputs. Default
//! stop time 1 and step stop/100, as FMPy. (FMPy accumulates time, `t += h` while `t < stop`, and so
//! steps past the stop time: 0.1 ten times is 0.9999999999999999 and it takes an eleventh step;
//! pamsim does not, see [`Grid`].)
//!
//! **[`GaussSeidel`]** orders the components along the connection graph (a consumer after its
//! producers; a cycle is opened at a component whose outputs do not depend directly on its inputs,
//! by the ModelStructure; see `graph.rs`), initialises them in that order passing outputs to inputs
//! during initialisation mode, and in each step passes a component's new outputs on at once.
//!
//! Both run on one time grid ([`Grid`]): `t_n = start + n h`, the last step ending exactly at the
//! stop time.
//!
//! Rows are recorded at the time the values hold: the first row at the start time (outputs after
//! initialisation), then one row after every `decimation`-th step at `t + h`. FMPy's rows carry the
//! time at the start of the step with the values after it: FMPy row k equals pamsim row k + 1.
//!
//! The loop that calls an algorithm, records and observes is [`crate::simulation::Simulation`].

mod graph;
mod grid;

use crate::Result;
use crate::simulation::{Carried, Network};
use fmi_import::AnyFmu;
use ssp::System;

pub use graph::{AlgebraicLoop, algebraic_loop, gauss_seidel_order};
pub use grid::{Grid, MAX_STEPS, num};
// The loop and its options live in `simulation`; re-exported here for existing callers.
pub use crate::simulation::{IlcSummary, RunOptions, RunResult, Simulation, Stop};

/// A fixed-step co-simulation master algorithm: the order of the components, how they are
/// initialised, what one communication step does, and the time grid.
pub trait Algorithm: Send + Sync + std::fmt::Debug {
    /// The name shown to users (`jacobi`, `gauss-seidel`).
    fn name(&self) -> &'static str;

    /// The order in which the components are stepped (indices into the system's components).
    fn order(&self, system: &System, fmus: &[AnyFmu]) -> Vec<usize>;

    /// Initialises every component. Afterwards the network's outputs are the first row and its
    /// connections carry what goes into the first step.
    fn initialize(&self, network: &mut Network) -> Result<()>;

    /// One communication step of every component from `time` over `step`.
    fn step(&self, network: &mut Network, time: f64, step: f64) -> Result<()>;
}

/// FMPy-compatible Jacobi (see the module documentation).
#[derive(Debug, Clone, Copy, Default)]
pub struct Jacobi;

impl Algorithm for Jacobi {
    fn name(&self) -> &'static str {
        "jacobi"
    }

    fn order(&self, system: &System, _fmus: &[AnyFmu]) -> Vec<usize> {
        (0..system.components.len()).collect()
    }

    fn initialize(&self, network: &mut Network) -> Result<()> {
        for component in 0..network.len() {
            network.enter_initialization(component)?;
            network.exit_initialization(component)?;
        }
        for component in 0..network.len() {
            network.get_outputs(component)?;
        }
        // As in FMPy, connections carry 0 into the first step.
        network.carry_zeros();
        Ok(())
    }

    fn step(&self, network: &mut Network, time: f64, step: f64) -> Result<()> {
        for component in 0..network.len() {
            network.set_inputs(component, Carried::Previous, time)?;
            network.do_step(component, time, step)?;
            network.get_outputs(component)?;
        }
        network.carry_outputs();
        Ok(())
    }
}

/// Gauss-Seidel along the connection graph (see the module documentation).
#[derive(Debug, Clone, Copy, Default)]
pub struct GaussSeidel;

impl Algorithm for GaussSeidel {
    fn name(&self) -> &'static str {
        "gauss-seidel"
    }

    fn order(&self, system: &System, fmus: &[AnyFmu]) -> Vec<usize> {
        gauss_seidel_order(system, fmus)
    }

    fn initialize(&self, network: &mut Network) -> Result<()> {
        for component in 0..network.len() {
            network.enter_initialization(component)?;
        }
        for position in 0..network.len() {
            let component = network.order()[position];
            network.set_inputs(component, Carried::Outputs, network.start)?;
            network.exit_initialization(component)?;
            network.get_outputs(component)?;
        }
        network.carry_outputs();
        Ok(())
    }

    fn step(&self, network: &mut Network, time: f64, step: f64) -> Result<()> {
        for position in 0..network.len() {
            let component = network.order()[position];
            network.set_inputs(component, Carried::Outputs, time)?;
            network.do_step(component, time, step)?;
            network.get_outputs(component)?;
        }
        Ok(())
    }
}

/// The algorithms by name, for options and the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AlgorithmKind {
    #[default]
    Jacobi,
    GaussSeidel,
}

impl AlgorithmKind {
    pub fn algorithm(self) -> Box<dyn Algorithm> {
        match self {
            AlgorithmKind::Jacobi => Box::new(Jacobi),
            AlgorithmKind::GaussSeidel => Box::new(GaussSeidel),
        }
    }
}

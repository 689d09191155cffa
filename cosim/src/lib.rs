//! cosim: the co-simulation engine over FMI 2.0 and 3.0 FMUs (Co-Simulation, or Model Exchange
//! integrated by `fmi-import`) and SSP systems.
//!
//! - [`simulation`]: [`Simulation`] (initialize, step, step_until, reset, terminate), the
//!   [`Network`](simulation::Network) of connected instances and the [`Observer`]s that watch a
//!   run; [`interrupt`]: the stop flag a run polls once per step.
//! - [`algorithms`]: the [`Algorithm`] trait, fixed-step Jacobi (FMPy-compatible) and Gauss-Seidel,
//!   the dependency graph and algebraic loops.
//! - [`results`]: CSV results, streamed, memory recorders and input tables.
//! - [`sweep`]: parameter sweeps, sharded.

pub mod algorithms;
pub mod error;
pub mod nonfinite;
pub mod results;
pub mod simulation;
pub mod sweep;

pub use algorithms::{Algorithm, AlgorithmKind, GaussSeidel, Jacobi};
pub use error::{Error, Result};
pub use simulation::interrupt;
pub use simulation::{
    IlcSummary, MemoryRecorder, Observer, Outcome, RunOptions, RunResult, Simulation, Stop,
    run_system, run_system_columns,
};

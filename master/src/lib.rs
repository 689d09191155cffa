//! pamsim: FMI 2.0 Co-Simulation master, SSP systems, experiments.
//!
//! - [`importer`]: open any FMI 2.0 CS `.fmu` safely and drive typed instances (the only `unsafe`).
//! - [`system`]: SSP 1.0 system files (`.ssp` / `.ssd`): read and write.
//! - [`simulation`]: [`Simulation`] (initialize, step, step_until, reset, terminate) and the
//!   [`Observer`]s that watch a run; [`algorithms`]: the [`Algorithm`] trait, fixed-step Jacobi
//!   (FMPy-compatible) and Gauss-Seidel.
//! - [`results`]: CSV results, streamed; [`plot`]: PNG plots; [`sweep`]: parameter sweeps, sharded;
//!   [`cli`]: the `pamsim` command line.

pub mod error;
pub mod importer;

pub use error::{Error, Result, Status};
pub use importer::{Fmu, Instance, Value};
pub mod algorithms;
pub mod calibrate;
pub mod results;
pub mod simulation;
pub mod system;

pub use algorithms::{Algorithm, AlgorithmKind, GaussSeidel, Jacobi};
pub use simulation::{
    IlcSummary, MemoryRecorder, Observer, Outcome, RunOptions, RunResult, Simulation, Stop,
    run_system, run_system_columns,
};
pub use system::{SspWriter, SystemFile};
pub mod cli;
pub mod plot;
pub mod sweep;

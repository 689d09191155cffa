//! pamsim: FMI 2.0 Co-Simulation master, SSP systems, experiments.
//!
//! - [`importer`]: open any FMI 2.0 CS `.fmu` safely and drive typed instances (the only `unsafe`).
//! - [`system`]: SSP 1.0 system files (`.ssp` / `.ssd`): read and write.
//! - [`algorithms`]: fixed-step Jacobi (FMPy-compatible) and Gauss-Seidel masters.
//! - [`results`]: CSV results; [`plot`]: PNG plots; [`cli`]: the `pamsim` command line.

pub mod error;
pub mod importer;

pub use error::{Error, Result, Status};
pub use importer::{Fmu, Instance, Value};
pub mod algorithms;
pub mod calibrate;
pub mod results;
pub mod system;

pub use algorithms::{Algorithm, RunOptions, RunResult, Simulation, Stop, run_system};
pub use system::{SspWriter, SystemFile};
pub mod cli;
pub mod plot;
pub mod sweep;

//! The command line's error type (each crate's error, plus the command line's own usage and file
//! errors) and the one mapping from errors to exit codes, [`exit_code`].

use std::path::{Path, PathBuf};

use crate::interrupt;

#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error(transparent)]
    Import(#[from] fmi_import::Error),
    #[error(transparent)]
    Ssp(#[from] ssp::Error),
    #[error(transparent)]
    Cosim(#[from] cosim::Error),
    #[error(transparent)]
    Plot(#[from] plot::Error),
    #[error(transparent)]
    Calibrate(#[from] calibrate::Error),
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    /// Arguments that do not fit together or do not parse.
    #[error("{0}")]
    Usage(String),
    /// `pamsim validate` found problems.
    #[error("{0}")]
    Validation(String),
}

impl Error {
    pub fn io(path: impl AsRef<Path>, source: std::io::Error) -> Error {
        Error::Io {
            path: path.as_ref().to_path_buf(),
            source,
        }
    }
}

pub type Result<T, E = Error> = std::result::Result<T, E>;

/// The one mapping from errors to exit codes: 2 usage, 3 validation problems, 4 files and archives,
/// 5 FMU loading, 1 a failed simulation (also one ended by fmi2Discard without
/// `--accept-discard`), 130 interrupted by a signal.
pub fn exit_code(error: &Error) -> i32 {
    match error {
        Error::Import(error) => import_code(error),
        Error::Ssp(error) => ssp_code(error),
        Error::Cosim(error) => cosim_exit_code(error),
        Error::Plot(plot::Error::Draw(_)) => 4,
        Error::Calibrate(error) => calibrate_code(error),
        Error::Usage(_) => 2,
        Error::Validation(_) => 3,
        Error::Io { .. } => 4,
    }
}

fn import_code(error: &fmi_import::Error) -> i32 {
    use fmi_import::Error;
    match error {
        Error::Usage(_) => 2,
        Error::Validation(_) => 3,
        Error::Io { .. } | Error::Archive { .. } => 4,
        Error::ModelDescription { .. } | Error::Library { .. } => 5,
        Error::Discard { .. }
        | Error::Terminated { .. }
        | Error::Fmi { .. }
        | Error::Unsupported { .. } => 1,
    }
}

fn ssp_code(error: &ssp::Error) -> i32 {
    use ssp::Error;
    match error {
        Error::Import(error) => import_code(error),
        Error::Usage(_) => 2,
        Error::Validation(_) => 3,
        Error::Io { .. } | Error::System(_) => 4,
    }
}

/// [`exit_code`] of an engine error (a run's outcome).
pub fn cosim_exit_code(error: &cosim::Error) -> i32 {
    use cosim::Error;
    match error {
        Error::Import(error) => import_code(error),
        Error::Ssp(error) => ssp_code(error),
        Error::Usage(_) => 2,
        Error::Io { .. } | Error::System(_) => 4,
        Error::Interrupted => interrupt::EXIT_CODE,
    }
}

fn calibrate_code(error: &calibrate::Error) -> i32 {
    use calibrate::Error;
    match error {
        Error::Import(error) => import_code(error),
        Error::Ssp(error) => ssp_code(error),
        Error::Cosim(error) => cosim_exit_code(error),
        Error::Plot(plot::Error::Draw(_)) => 4,
        Error::Usage(_) => 2,
        Error::Io { .. } | Error::System(_) => 4,
    }
}

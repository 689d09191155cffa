//! The importer's error type: what can go wrong opening an FMU and calling it.

use std::path::{Path, PathBuf};

/// Status codes of FMI 2.0 (`fmi2Status`) as a Rust enum.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
    Pending,
    /// A value outside the enumeration (a broken FMU).
    Unknown(u32),
}

impl std::fmt::Display for Status {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Status::Ok => f.write_str("fmi2OK"),
            Status::Warning => f.write_str("fmi2Warning"),
            Status::Discard => f.write_str("fmi2Discard"),
            Status::Error => f.write_str("fmi2Error"),
            Status::Fatal => f.write_str("fmi2Fatal"),
            Status::Pending => f.write_str("fmi2Pending"),
            Status::Unknown(code) => write!(f, "unknown status {code}"),
        }
    }
}

/// The status as the standard of `function` names it: `fmi3Error` for an `fmi3*` call.
fn status_of(function: &str, status: &Status) -> String {
    let name = status.to_string();
    match function.starts_with("fmi3") {
        true => name.replacen("fmi2", "fmi3", 1),
        false => name,
    }
}

#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: archive refused: {reason}")]
    Archive { path: PathBuf, reason: String },
    #[error("{path}: modelDescription.xml: {reason}")]
    ModelDescription { path: PathBuf, reason: String },
    #[error("{path}: {reason}")]
    Library { path: PathBuf, reason: String },
    /// An FMI call returned fmi2Discard: the step (or call) was not done; the last good state stands.
    #[error("{instance}: {function} returned {}{}", status_of(function, &Status::Discard), message_suffix(.message))]
    Discard {
        instance: String,
        function: &'static str,
        message: Option<String>,
    },
    /// The FMU ended the simulation itself: fmi2DoStep returned fmi2Discard with
    /// `fmi2GetBooleanStatus(fmi2Terminated)` true (FMI 2.0 section 4.2.3), or fmi3DoStep set
    /// `terminateSimulation`. Its values at `time` (fmi2LastSuccessfulTime) are valid; a master
    /// records them and ends the run normally.
    #[error("{instance} ended the simulation at t = {time}")]
    Terminated { instance: String, time: f64 },
    /// An FMI call returned fmi2Error, fmi2Fatal, fmi2Pending or an unknown status.
    #[error("{instance}: {function} returned {}{}", status_of(function, status), message_suffix(.message))]
    Fmi {
        instance: String,
        function: &'static str,
        status: Status,
        message: Option<String>,
    },
    #[error("{instance}: {what} is not supported by this FMU")]
    Unsupported { instance: String, what: String },
    /// The caller asked for something this FMU does not have (an unknown variable, a value that
    /// does not parse as the variable's type).
    #[error("{0}")]
    Usage(String),
    /// The FMU's model description breaks a rule of the standard (the problems, one a line).
    #[error("{0}")]
    Validation(String),
}

fn message_suffix(message: &Option<String>) -> String {
    match message {
        Some(text) => format!(": {text}"),
        None => String::new(),
    }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_status_is_named_in_the_standard_of_the_call() {
        let error = |function| Error::Fmi {
            instance: "x".into(),
            function,
            status: Status::Error,
            message: None,
        };
        assert_eq!(
            error("fmi3SetUInt64").to_string(),
            "x: fmi3SetUInt64 returned fmi3Error"
        );
        assert_eq!(
            error("fmi2DoStep").to_string(),
            "x: fmi2DoStep returned fmi2Error"
        );
    }
}

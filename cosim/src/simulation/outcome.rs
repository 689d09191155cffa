//! How a run ended: [`Stop`], [`Outcome`], [`RunResult`].

use std::time::Duration;

use super::IlcSummary;
use crate::Error;
use crate::Result;
use crate::results::Results;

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

    pub(super) fn from_error(error: Error, last_good_time: f64) -> Stop {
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

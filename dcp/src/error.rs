//! Errors of the master and slave runtimes.

use std::net::SocketAddr;
use std::time::Duration;

use crate::pdu::DecodeError;
use crate::types::{ErrorCode, PduType, StateId};

/// Everything that can go wrong in a DCP session.
#[derive(Debug, thiserror::Error)]
pub enum DcpError {
    /// A socket operation failed.
    #[error("{context}: {source}")]
    Io {
        /// What was being done.
        context: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// No (valid) answer within the bound.
    #[error("timed out after {after:?} waiting for {waiting_for}")]
    Timeout {
        /// What was awaited, e.g. "RSP to STC_do_step (pdu_seq_id 17)".
        waiting_for: String,
        /// How long was waited.
        after: Duration,
    },
    /// The slave refused a request.
    #[error("slave refused {request} with {error_code} (exp_seq_id {exp_seq_id})")]
    Nack {
        /// The refused request.
        request: PduType,
        /// Why.
        error_code: ErrorCode,
        /// The sequence id the slave expects next.
        exp_seq_id: u16,
    },
    /// The slave went to an error state (watchdog, model failure).
    #[error("slave is in {state} (error {error_code})")]
    SlaveFailed {
        /// ERROR_HANDLING or ERROR_RESOLVED.
        state: StateId,
        /// From INF_error, `NONE` when it could not be asked.
        error_code: ErrorCode,
    },
    /// The slave refused a request in a state other than the one it needs, and is not on its
    /// way there.
    #[error(
        "slave refused {request} with {error_code}: it is in {state}, the request needs {expected}"
    )]
    RefusedInState {
        /// The refused request.
        request: PduType,
        /// Why.
        error_code: ErrorCode,
        /// The slave's state (from INF_state).
        state: StateId,
        /// The state the request needs.
        expected: StateId,
    },
    /// The slave refused STC_register because it is not ALIVE: another master holds it.
    #[error(
        "the DCP slave at {slave} refused STC_register with {error_code}: it is registered to another master (it accepts a new one when that master deregisters, or when its watchdog has heard nothing from it for twice the heartbeat interval)"
    )]
    SlaveBusy {
        /// The slave's control address.
        slave: SocketAddr,
        /// The NACK's code.
        error_code: ErrorCode,
    },
    /// The call does not fit the state the master believes the slave is in.
    #[error("{operation} needs the slave in {expected}, it is in {actual}")]
    WrongState {
        /// The master call.
        operation: &'static str,
        /// Required state(s).
        expected: String,
        /// Current state.
        actual: StateId,
    },
    /// The slave answered something that breaks the protocol.
    #[error("protocol violation: {0}")]
    Protocol(String),
    /// A datagram that is not a valid PDU, where one was required.
    #[error(transparent)]
    Decode(#[from] DecodeError),
    /// The slave refused STC_register with PROTOCOL_ERROR_GENERIC, what a slave whose allow
    /// rule excludes the master answers (`pamsim rig --allow`; issue 20 finding 17).
    #[error(
        "the DCP slave at {slave} refused STC_register from this master ({master}) with PROTOCOL_ERROR_GENERIC: the rig admits only the master its allow rule names (`pamsim rig --allow`), check it and this master's address"
    )]
    NotAllowed {
        /// The slave's control address.
        slave: SocketAddr,
        /// This master's address.
        master: SocketAddr,
    },
    /// Invalid arguments or configuration.
    #[error("invalid configuration: {0}")]
    Config(String),
}

impl DcpError {
    pub(crate) fn io(context: impl Into<String>, source: std::io::Error) -> DcpError {
        DcpError::Io {
            context: context.into(),
            source,
        }
    }
}

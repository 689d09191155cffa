//! DCP 1.0 (Distributed Co-Simulation Protocol, Modelica Association) over UDP_IPv4: the part
//! the pneumatic-muscle rehabilitation arm needs.
//!
//! * [`pdu`]: every STC/CFG/INF/RSP/NTF/DAT PDU with `encode`/`decode` (wire layouts of
//!   `shared/DCP.md` §2), all declared once in one table per PDU family.
//! * [`types`]: state ids, op modes, data types, error codes, … with `TryFrom` their wire value.
//! * [`state`]: the slave state machine as one transition table and one guard.
//! * [`master`]: [`DcpMaster`], which registers, configures and steps one slave.
//! * [`slave`]: [`DcpSlave`], which runs a [`SlaveModel`] in NRT or SRT with a watchdog.
//! * [`dcpx`]: the `.dcpx` slave description (serde + quick-xml).
//! * [`transport`]: the UDP link with seeded fault injection for tests.
//!
//! A lock-step session:
//!
//! ```no_run
//! use dcp::{DcpMaster, MasterConfig, Uuid};
//! # fn main() -> Result<(), dcp::DcpError> {
//! let uuid = Uuid::parse("db06d8da-118d-4b0d-a60f-699a090f0677").unwrap();
//! let mut config = MasterConfig::new("127.0.0.1:8091".parse().unwrap(), uuid, vec![1, 2], vec![3, 4]);
//! config.time_resolution = (1, 100);
//! let mut master = DcpMaster::new(config)?;
//! let initial_outputs = master.start(&[0.0, 0.0])?;
//! for _ in 0..100 {
//!     let outputs = master.do_step(&[1.0, 2.0])?;
//! }
//! master.shutdown()?;
//! # Ok(()) }
//! ```
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod dcpx;
pub mod error;
pub mod master;
pub mod pdu;
pub mod slave;
pub mod state;
pub mod transport;
pub mod types;

pub use dcpx::DcpSlaveDescription;
pub use error::DcpError;
pub use master::{DcpMaster, MasterConfig, MasterStats, Outputs};
pub use pdu::{DecodeError, NetworkInfo, Pdu, Uuid};
pub use slave::{
    AllowedMaster, DEFAULT_TRANSITION, DcpSlave, SlaveHandle, SlaveModel, SlaveSetup, SlaveStats,
    StepsRange, Variable,
};
pub use transport::FaultConfig;
pub use types::{DataType, ErrorCode, OpMode, PduType, Scope, StateId, TransportProtocol};

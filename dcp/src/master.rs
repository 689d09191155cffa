//! The master side: [`DcpMaster`] drives one slave over UDP_IPv4.
//!
//! Every request waits for the RSP carrying its `pdu_seq_id`, retransmitting the *same* bytes
//! every `retry_interval` until `timeout` has passed ([`DcpError::Timeout`]). The slave answers
//! a retransmission of the request it last accepted by replaying its answers (RSP, NTF, DAT)
//! instead of NACKing it, so lost or reordered datagrams are repaired without ever executing a
//! request twice. Every DAT_input_output carries its own sequence id; the master accepts only
//! the output DAT whose id matches the step it asked for, so stale data is never returned.
//!
//! DCP 1.0 state machine: PREPARING, CONFIGURING, INITIALIZING, SENDING_I, SYNCHRONIZING,
//! COMPUTING, SENDING_D and STOPPING are states the slave leaves on its own time. After the ACK
//! of a request that enters one, the master waits for the slave's NTF_state_changed to the
//! state that follows it, and asks with INF_state every `retry_interval` while no such
//! notification has come (it may be lost: NTFs are not retransmitted), all within `timeout`
//! (the error names the state waited for and the last one seen). Only then does it send the
//! next request. A request refused with PROTOCOL_ERROR_PDU_NOT_ALLOWED_IN_THIS_STATE or
//! INVALID_STATE_ID (a slave still between states, e.g. a notification that came early out of
//! order) makes the master ask the state, wait for the one the request needs, and send it again;
//! INVALID_SEQUENCE_ID resynchronizes to the `exp_seq_id` the slave names.
//!
//! This file holds the configuration and the state-changing operations; `exchange.rs` the
//! request/response machinery below them, INF_state/INF_error and raw requests.

use std::net::{IpAddr, Ipv4Addr, SocketAddr};
use std::time::{Duration, Instant};

use crate::error::DcpError;
use crate::pdu::{NetworkInfo, Pdu, Uuid};
use crate::transport::{FaultConfig, FaultCounts, Link, MAX_DATAGRAM};
use crate::types::{DataType, ErrorCode, OpMode, PduType, Scope, StateId};

mod exchange;

use exchange::{Transition, check_state};

/// How the master talks to one slave.
#[derive(Debug, Clone)]
pub struct MasterConfig {
    /// The slave's control address (`Control host/port` of its `.dcpx`).
    pub slave: SocketAddr,
    /// Local address to bind; port 0 picks an ephemeral port. Default 127.0.0.1:0.
    pub bind: SocketAddr,
    /// The id given to the slave in `receiver` (default 1).
    pub slave_id: u8,
    /// The slave's UUID (checked by the slave on STC_register).
    pub slave_uuid: Uuid,
    /// NRT (lock-step, [`DcpMaster::do_step`]) or SRT (slave on its own clock).
    pub op_mode: OpMode,
    /// Time resolution numerator/denominator in seconds (default 1/1000).
    pub time_resolution: (u32, u32),
    /// Resolution steps per communication step: STC_do_step's `steps` and CFG_steps of the
    /// output data_id (default 1).
    pub steps: u32,
    /// Value references of the slave inputs, in pos order of the input data_id.
    pub inputs: Vec<u64>,
    /// Value references of the slave outputs, in pos order of the output data_id.
    pub outputs: Vec<u64>,
    /// data_id of the master → slave DAT (default 1).
    pub input_data_id: u16,
    /// data_id of the slave → master DAT (default 1001).
    pub output_data_id: u16,
    /// Port the slave receives inputs on (CFG_source_network_information); `None`: its control
    /// port.
    pub slave_input_port: Option<u16>,
    /// Bound of every wait.
    pub timeout: Duration,
    /// Retransmission interval for unanswered requests.
    pub retry_interval: Duration,
    /// Fault injection on the master's sends (tests).
    pub faults: FaultConfig,
}

impl MasterConfig {
    /// NRT, 1 ms resolution, 1 step, data ids 1 (in) and 1001 (out), 1 s timeout, 20 ms retries.
    pub fn new(
        slave: SocketAddr,
        slave_uuid: Uuid,
        inputs: Vec<u64>,
        outputs: Vec<u64>,
    ) -> MasterConfig {
        MasterConfig {
            slave,
            bind: SocketAddr::new(IpAddr::V4(Ipv4Addr::LOCALHOST), 0),
            slave_id: 1,
            slave_uuid,
            op_mode: OpMode::NRT,
            time_resolution: (1, 1000),
            steps: 1,
            inputs,
            outputs,
            input_data_id: 1,
            output_data_id: 1001,
            slave_input_port: None,
            timeout: Duration::from_secs(1),
            retry_interval: Duration::from_millis(20),
            faults: FaultConfig::none(),
        }
    }

    /// Length of one communication step in seconds.
    pub fn step_size_s(&self) -> f64 {
        self.steps as f64 * self.time_resolution.0 as f64 / self.time_resolution.1 as f64
    }
}

/// Counters of the master's link.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct MasterStats {
    /// Requests sent (first transmissions).
    pub requests: u64,
    /// Retransmissions of unanswered requests.
    pub retransmissions: u64,
    /// Answers to earlier requests (late or replayed) that were discarded.
    pub stale_responses: u64,
    /// Output DATs with an old sequence id, discarded.
    pub stale_outputs: u64,
    /// Output DATs missed (SRT: gaps in the sequence).
    pub missed_outputs: u64,
    /// Datagrams from other addresses than the slave's, ignored.
    pub foreign_ignored: u64,
    /// Datagrams that did not decode, ignored.
    pub invalid_ignored: u64,
    /// STC_do_step refused because the step's inputs had not arrived; inputs resent.
    pub inputs_resent: u64,
    /// Requests sent again after the slave refused them while it was still between states.
    pub resent_after_transition: u64,
    /// INF_state polls sent because the notification of a state change did not come in time.
    pub state_polls: u64,
    /// Completed NRT steps.
    pub steps: u64,
}

/// Output values of one DAT_input_output.
#[derive(Debug, Clone, PartialEq)]
pub struct Outputs {
    /// The DAT's pdu_seq_id.
    pub seq_id: u16,
    /// Values in pos order.
    pub values: Vec<f64>,
}

/// A DCP master for one slave.
#[derive(Debug)]
pub struct DcpMaster {
    config: MasterConfig,
    link: Link,
    next_seq: u16,
    state: StateId,
    input_seq: u16,
    expected_output_seq: u16,
    last_notified: Option<StateId>,
    /// States announced since the last state-changing request was sent.
    notified: Vec<StateId>,
    pending_output: Option<Outputs>,
    stats: MasterStats,
    buf: Vec<u8>,
}

impl DcpMaster {
    /// Binds the master's socket. Nothing is sent yet.
    pub fn new(config: MasterConfig) -> Result<DcpMaster, DcpError> {
        if config.time_resolution.0 == 0 || config.time_resolution.1 == 0 {
            return Err(DcpError::Config(
                "time resolution numerator and denominator must be > 0".into(),
            ));
        }
        if config.steps == 0 {
            return Err(DcpError::Config("steps must be > 0".into()));
        }
        if config.retry_interval.is_zero() || config.timeout.is_zero() {
            return Err(DcpError::Config(
                "timeout and retry_interval must be > 0".into(),
            ));
        }
        let link = Link::bind(config.bind, config.faults.clone())
            .map_err(|e| DcpError::io(format!("binding master socket {}", config.bind), e))?;
        Ok(DcpMaster {
            config,
            link,
            next_seq: 0,
            state: StateId::ALIVE,
            input_seq: 0,
            expected_output_seq: 0,
            last_notified: None,
            notified: Vec::new(),
            pending_output: None,
            stats: MasterStats::default(),
            buf: vec![0; MAX_DATAGRAM],
        })
    }

    /// The master's own address (where the slave sends outputs).
    pub fn local_addr(&self) -> SocketAddr {
        self.link.local_addr().expect("bound socket has an address")
    }

    /// The configuration.
    pub fn config(&self) -> &MasterConfig {
        &self.config
    }

    /// The slave state as the master last established it.
    pub fn state(&self) -> StateId {
        self.state
    }

    /// The last state the slave announced with NTF_state_changed (informational only: NTFs
    /// carry no sequence id, so the master never relies on them).
    pub fn last_notified_state(&self) -> Option<StateId> {
        self.last_notified
    }

    /// Link counters.
    pub fn stats(&self) -> MasterStats {
        self.stats
    }

    /// Faults injected on the master's sends.
    pub fn fault_counts(&self) -> FaultCounts {
        self.link.fault_counts()
    }

    /// The `pdu_seq_id` the next request will carry.
    pub fn next_seq_id(&self) -> u16 {
        self.next_seq
    }

    /// Register, configure, prepare, configure, initialize with `initial_inputs`, run:
    /// returns the initial outputs. NRT only needs [`DcpMaster::do_step`] afterwards.
    pub fn start(&mut self, initial_inputs: &[f64]) -> Result<Vec<f64>, DcpError> {
        self.register()?;
        self.send_configuration()?;
        self.prepare()?;
        self.configure()?;
        let outputs = self.initialize(initial_inputs)?;
        self.run(0)?;
        Ok(outputs)
    }

    /// STC_stop (when running) and STC_deregister, best effort for the stop.
    pub fn shutdown(&mut self) -> Result<(), DcpError> {
        if check_state(self.state, &STOPPABLE).is_ok() {
            self.stop()?;
        }
        if self.state == StateId::ALIVE {
            return Ok(());
        }
        self.deregister()
    }

    /// STC_register: ALIVE → CONFIGURATION. Restarts the sequence ids at 0.
    pub fn register(&mut self) -> Result<(), DcpError> {
        self.expect_state("register", &[StateId::ALIVE])?;
        self.next_seq = 0;
        self.reset_data_counters();
        let (uuid, mode, id) = (
            self.config.slave_uuid,
            self.config.op_mode,
            self.config.slave_id,
        );
        let seq = self.next_seq;
        self.next_seq = self.next_seq.wrapping_add(1);
        let pdu = Pdu::StcRegister {
            pdu_seq_id: seq,
            receiver: id,
            state_id: StateId::ALIVE,
            slave_uuid: uuid,
            op_mode: mode,
            major_version: 1,
            minor_version: 0,
        };
        match self.exchange(&pdu, None, false)?.0 {
            Pdu::RspAck { .. } => {
                self.state = StateId::CONFIGURATION;
                Ok(())
            }
            Pdu::RspNack {
                error_code: error_code @ ErrorCode::PROTOCOL_ERROR_PDU_NOT_ALLOWED_IN_THIS_STATE,
                ..
            } => Err(DcpError::SlaveBusy {
                slave: self.config.slave,
                error_code,
            }),
            Pdu::RspNack {
                error_code: ErrorCode::PROTOCOL_ERROR_GENERIC,
                ..
            } => Err(DcpError::NotAllowed {
                slave: self.config.slave,
                master: self.local_addr(),
            }),
            Pdu::RspNack {
                error_code,
                exp_seq_id,
                ..
            } => Err(DcpError::Nack {
                request: PduType::STC_register,
                error_code,
                exp_seq_id,
            }),
            other => Err(self.unexpected(PduType::STC_register, other)),
        }
    }

    /// The CFG PDUs for time resolution, inputs, outputs, steps, scopes and network
    /// information, in the order DCPLib's master sends them.
    pub fn send_configuration(&mut self) -> Result<(), DcpError> {
        self.expect_state("send_configuration", &[StateId::CONFIGURATION])?;
        let c = self.config.clone();
        let id = c.slave_id;
        let (numerator, denominator) = c.time_resolution;
        self.accepted(|seq| Pdu::CfgTimeRes {
            pdu_seq_id: seq,
            receiver: id,
            numerator,
            denominator,
        })?;
        let slave_ip = match c.slave.ip() {
            IpAddr::V4(ip) => ip,
            IpAddr::V6(_) => {
                return Err(DcpError::Config(
                    "UDP_IPv4 needs an IPv4 slave address".into(),
                ));
            }
        };
        let master_ip = match self.local_addr().ip() {
            IpAddr::V4(ip) if !ip.is_unspecified() => ip,
            _ => slave_ip,
        };
        if !c.inputs.is_empty() {
            let port = c.slave_input_port.unwrap_or(c.slave.port());
            self.configure_inputs(&c, NetworkInfo::udp(slave_ip, port))?;
        }
        if !c.outputs.is_empty() {
            let port = self.local_addr().port();
            self.configure_outputs(&c, NetworkInfo::udp(master_ip, port))?;
        }
        Ok(())
    }

    /// CFG_input for each input, its scope and the slave port it arrives on.
    fn configure_inputs(&mut self, c: &MasterConfig, network: NetworkInfo) -> Result<(), DcpError> {
        let id = c.slave_id;
        for (pos, &vr) in c.inputs.iter().enumerate() {
            self.accepted(|seq| Pdu::CfgInput {
                pdu_seq_id: seq,
                receiver: id,
                data_id: c.input_data_id,
                pos: pos as u16,
                target_vr: vr,
                source_data_type: DataType::float64,
            })?;
        }
        self.accepted(|seq| Pdu::CfgScope {
            pdu_seq_id: seq,
            receiver: id,
            data_id: c.input_data_id,
            scope: Scope::Initialization_Run_NonRealTime,
        })?;
        self.accepted(|seq| Pdu::CfgSourceNetworkInformation {
            pdu_seq_id: seq,
            receiver: id,
            data_id: c.input_data_id,
            network,
        })?;
        Ok(())
    }

    /// CFG_output for each output, its steps, scope and the master port it goes to.
    fn configure_outputs(
        &mut self,
        c: &MasterConfig,
        network: NetworkInfo,
    ) -> Result<(), DcpError> {
        let id = c.slave_id;
        for (pos, &vr) in c.outputs.iter().enumerate() {
            self.accepted(|seq| Pdu::CfgOutput {
                pdu_seq_id: seq,
                receiver: id,
                data_id: c.output_data_id,
                pos: pos as u16,
                source_vr: vr,
            })?;
        }
        self.accepted(|seq| Pdu::CfgSteps {
            pdu_seq_id: seq,
            receiver: id,
            steps: c.steps,
            data_id: c.output_data_id,
        })?;
        self.accepted(|seq| Pdu::CfgScope {
            pdu_seq_id: seq,
            receiver: id,
            data_id: c.output_data_id,
            scope: Scope::Initialization_Run_NonRealTime,
        })?;
        self.accepted(|seq| Pdu::CfgTargetNetworkInformation {
            pdu_seq_id: seq,
            receiver: id,
            data_id: c.output_data_id,
            network,
        })?;
        Ok(())
    }

    /// STC_prepare: CONFIGURATION → PREPARED (the slave checks the configuration is complete).
    pub fn prepare(&mut self) -> Result<(), DcpError> {
        self.expect_state("prepare", &[StateId::CONFIGURATION])?;
        let id = self.config.slave_id;
        self.change_state(
            Transition::via(
                StateId::CONFIGURATION,
                StateId::PREPARING,
                StateId::PREPARED,
            ),
            None,
            false,
            |seq| Pdu::StcPrepare {
                pdu_seq_id: seq,
                receiver: id,
                state_id: StateId::CONFIGURATION,
            },
        )
        .map(drop)
    }

    /// STC_configure: PREPARED → CONFIGURED.
    pub fn configure(&mut self) -> Result<(), DcpError> {
        self.expect_state("configure", &[StateId::PREPARED])?;
        let id = self.config.slave_id;
        self.change_state(
            Transition::via(StateId::PREPARED, StateId::CONFIGURING, StateId::CONFIGURED),
            None,
            false,
            |seq| Pdu::StcConfigure {
                pdu_seq_id: seq,
                receiver: id,
                state_id: StateId::PREPARED,
            },
        )
        .map(drop)
    }

    /// DAT(inputs), STC_initialize, STC_send_outputs: CONFIGURED → … → CONFIGURED, returning
    /// the slave's initial outputs.
    pub fn initialize(&mut self, inputs: &[f64]) -> Result<Vec<f64>, DcpError> {
        self.expect_state("initialize", &[StateId::CONFIGURED])?;
        let dat = self.input_dat(inputs)?;
        let id = self.config.slave_id;
        self.change_state(
            Transition::via(
                StateId::CONFIGURED,
                StateId::INITIALIZING,
                StateId::INITIALIZED,
            ),
            dat.as_deref(),
            false,
            |seq| Pdu::StcInitialize {
                pdu_seq_id: seq,
                receiver: id,
                state_id: StateId::CONFIGURED,
            },
        )?;
        self.send_outputs(Transition::via(
            StateId::INITIALIZED,
            StateId::SENDING_I,
            StateId::CONFIGURED,
        ))
    }

    /// STC_run twice: CONFIGURED → SYNCHRONIZING → SYNCHRONIZED → RUNNING. `start_time` is
    /// Unix seconds (0 = now); the master waits for SYNCHRONIZED until `start_time + timeout`.
    pub fn run(&mut self, start_time: i64) -> Result<(), DcpError> {
        self.expect_state("run", &[StateId::CONFIGURED, StateId::SYNCHRONIZED])?;
        let id = self.config.slave_id;
        if self.state == StateId::CONFIGURED {
            let now_s = std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map(|d| d.as_secs() as i64)
                .unwrap_or(0);
            let mut transition = Transition::via(
                StateId::CONFIGURED,
                StateId::SYNCHRONIZING,
                StateId::SYNCHRONIZED,
            );
            transition.wait =
                Some(Duration::from_secs((start_time - now_s).max(0) as u64) + self.config.timeout);
            self.change_state(transition, None, false, |seq| Pdu::StcRun {
                pdu_seq_id: seq,
                receiver: id,
                state_id: StateId::CONFIGURED,
                start_time,
            })?;
        }
        self.change_state(
            Transition::direct(StateId::SYNCHRONIZED, StateId::RUNNING),
            None,
            false,
            |seq| Pdu::StcRun {
                pdu_seq_id: seq,
                receiver: id,
                state_id: StateId::SYNCHRONIZED,
                start_time: 0,
            },
        )
        .map(drop)
    }

    /// One NRT lock-step: DAT(inputs), STC_do_step, STC_send_outputs, and the output DAT whose
    /// sequence id belongs to this step. Returns the outputs in pos order.
    pub fn do_step(&mut self, inputs: &[f64]) -> Result<Vec<f64>, DcpError> {
        self.do_steps(inputs, self.config.steps)
    }

    /// [`DcpMaster::do_step`] with `steps` resolution steps instead of `MasterConfig::steps`
    /// (a slave whose `.dcpx` allows variable steps, e.g. an importer whose step size changes).
    pub fn do_steps(&mut self, inputs: &[f64], steps: u32) -> Result<Vec<f64>, DcpError> {
        if self.config.op_mode != OpMode::NRT {
            return Err(DcpError::Config(
                "do_step is for NRT; in SRT use send_inputs/receive_outputs".into(),
            ));
        }
        self.expect_state("do_step", &[StateId::RUNNING, StateId::SYNCHRONIZED])?;
        let origin = self.state;
        let dat = self.input_dat(inputs)?;
        let id = self.config.slave_id;
        self.change_state(
            Transition::via(origin, StateId::COMPUTING, StateId::COMPUTED),
            dat.as_deref(),
            false,
            |seq| Pdu::StcDoStep {
                pdu_seq_id: seq,
                receiver: id,
                state_id: origin,
                steps,
            },
        )?;
        let outputs = self.send_outputs(Transition::via(
            StateId::COMPUTED,
            StateId::SENDING_D,
            origin,
        ))?;
        self.stats.steps += 1;
        Ok(outputs)
    }

    /// SRT: sends one DAT with the inputs (no answer is expected).
    pub fn send_inputs(&mut self, inputs: &[f64]) -> Result<(), DcpError> {
        if let Some(dat) = self.input_dat(inputs)? {
            self.send_input(&dat)?;
        }
        Ok(())
    }

    /// SRT: waits up to `wait` for output DATs and returns the newest one received, or `None`.
    /// Older (reordered) DATs are discarded; gaps are counted in [`MasterStats::missed_outputs`].
    pub fn receive_outputs(&mut self, wait: Duration) -> Result<Option<Outputs>, DcpError> {
        let deadline = Instant::now() + wait;
        let mut newest = self.pending_output.take();
        loop {
            // Once an output is in hand, only drain what is already queued.
            let left = if newest.is_some() {
                Duration::ZERO
            } else {
                deadline.saturating_duration_since(Instant::now())
            };
            match self.recv(left)? {
                Some(pdu) => {
                    self.absorb(pdu, true);
                    if let Some(o) = self.pending_output.take() {
                        newest = Some(o);
                    }
                }
                None if newest.is_some() || Instant::now() >= deadline => return Ok(newest),
                None => {}
            }
        }
    }

    /// STC_stop: → STOPPING → STOPPED (the slave puts its model in its safe state).
    pub fn stop(&mut self) -> Result<(), DcpError> {
        self.expect_state("stop", &STOPPABLE)?;
        let id = self.config.slave_id;
        let mut from = self.state;
        let mut attempts = 0;
        loop {
            let result = self.change_state(
                Transition::via(from, StateId::STOPPING, StateId::STOPPED),
                None,
                false,
                |seq| Pdu::StcStop {
                    pdu_seq_id: seq,
                    receiver: id,
                    state_id: from,
                },
            );
            match result {
                Ok(_) => return Ok(()),
                // STC_stop is accepted in every state from PREPARING to SENDING_D, and carries
                // the current one: when the slave had moved on (SRT, or a step in flight), stop
                // it from where it is.
                Err(DcpError::RefusedInState { state, .. })
                    if attempts < 3 && check_state(state, &STOPPABLE).is_ok() =>
                {
                    from = state;
                    attempts += 1;
                }
                Err(e) => return Err(e),
            }
        }
    }

    /// STC_reset: STOPPED or ERROR_RESOLVED → CONFIGURATION (configuration cleared). The
    /// sequence ids of the control link keep counting on both sides.
    pub fn reset(&mut self) -> Result<(), DcpError> {
        self.expect_state("reset", &[StateId::STOPPED, StateId::ERROR_RESOLVED])?;
        self.change_directly(StateId::CONFIGURATION, |pdu_seq_id, receiver, state_id| {
            Pdu::StcReset {
                pdu_seq_id,
                receiver,
                state_id,
            }
        })?;
        self.reset_data_counters();
        Ok(())
    }

    /// A change straight to `to` by the STC PDU `build` makes of the sequence id, the slave id
    /// and the current state.
    fn change_directly(
        &mut self,
        to: StateId,
        build: fn(u16, u8, StateId) -> Pdu,
    ) -> Result<(), DcpError> {
        let (id, state) = (self.config.slave_id, self.state);
        let transition = Transition::direct(state, to);
        self.change_state(transition, None, false, |seq| build(seq, id, state))
            .map(drop)
    }

    /// STC_deregister: STOPPED, CONFIGURATION or ERROR_RESOLVED → ALIVE.
    pub fn deregister(&mut self) -> Result<(), DcpError> {
        if self.state == StateId::ERROR_HANDLING {
            // The slave leaves ERROR_HANDLING on its own; deregister from ERROR_RESOLVED.
            let wait = self.config.timeout;
            self.await_state(
                PduType::INF_state,
                StateId::ERROR_HANDLING,
                StateId::ERROR_RESOLVED,
                wait,
            )?;
        }
        self.expect_state(
            "deregister",
            &[
                StateId::STOPPED,
                StateId::CONFIGURATION,
                StateId::ERROR_RESOLVED,
            ],
        )?;
        self.change_directly(StateId::ALIVE, |pdu_seq_id, receiver, state_id| {
            Pdu::StcDeregister {
                pdu_seq_id,
                receiver,
                state_id,
            }
        })
    }
}

const STOPPABLE: [StateId; 13] = [
    StateId::PREPARING,
    StateId::PREPARED,
    StateId::CONFIGURING,
    StateId::CONFIGURED,
    StateId::INITIALIZING,
    StateId::INITIALIZED,
    StateId::SENDING_I,
    StateId::SYNCHRONIZING,
    StateId::SYNCHRONIZED,
    StateId::RUNNING,
    StateId::COMPUTING,
    StateId::COMPUTED,
    StateId::SENDING_D,
];

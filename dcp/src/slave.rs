//! The slave side: [`DcpSlave`] runs a [`SlaveModel`] behind DCP 1.0 over UDP_IPv4.
//!
//! One thread owns the model and the state machine; one receiver thread per bound socket feeds
//! it datagrams through a channel. Every control PDU goes through [`crate::state::check`].
//! This file holds the public types and the runtime's data; `runtime.rs` its loop and state
//! changes, `request.rs` its answers to control requests.

use std::collections::BTreeMap;
use std::io;
use std::net::{IpAddr, Ipv4Addr, SocketAddr, UdpSocket};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, Receiver, Sender};
use std::sync::{Arc, Mutex, MutexGuard};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crate::dcpx::{self, DcpSlaveDescription};
use crate::error::DcpError;
use crate::pdu::{NetworkInfo, Uuid};
use crate::transport::{FaultConfig, Link, MAX_DATAGRAM};
use crate::types::{ErrorCode, OpMode, Scope, StateId};

mod request;
mod runtime;

/// What the application behind a slave implements (the rig emulator: the arm physics).
///
/// Positions are indices into the slave's input and output variable lists
/// ([`SlaveSetup::inputs`], [`SlaveSetup::outputs`]), not DCP `pos` values.
pub trait SlaveModel: Send {
    /// Number of inputs (must equal `SlaveSetup::inputs.len()`).
    fn inputs(&self) -> usize;
    /// Number of outputs (must equal `SlaveSetup::outputs.len()`).
    fn outputs(&self) -> usize;
    /// Sets input `pos`; an `Err` refuses the value (it is counted, the state does not change).
    fn set_input(&mut self, pos: usize, v: f64) -> Result<(), String>;
    /// Current value of output `pos`.
    fn output(&self, pos: usize) -> f64;
    /// Advances `steps` resolution steps of `step_size_s` seconds each. An `Err` moves the slave
    /// to its error state (after `safe_state`).
    fn do_step(&mut self, steps: u32, step_size_s: f64) -> Result<(), String>;
    /// Puts the hardware (or its emulation) in its safe state. Called on a lost link
    /// (watchdog), on STC_stop, on an error, and when the slave runtime shuts down while the
    /// model was in use.
    fn safe_state(&mut self);
    /// Called in INITIALIZING. Default: nothing.
    fn initialize(&mut self) -> Result<(), String> {
        Ok(())
    }
}

/// A variable of the slave.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Name (structured names welcome: `valve[1].u`).
    pub name: String,
    /// Value reference.
    pub value_reference: u64,
    /// Start value (inputs; written to the `.dcpx`).
    pub start: f64,
    /// Optional description.
    pub description: Option<String>,
}

impl Variable {
    /// A variable with start value 0.
    pub fn new(name: impl Into<String>, value_reference: u64) -> Variable {
        Variable {
            name: name.into(),
            value_reference,
            start: 0.0,
            description: None,
        }
    }
}

/// How many resolution steps a do_step / output may take.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StepsRange {
    /// `defaultSteps`.
    pub default: u32,
    /// `fixedSteps`: only `default` is accepted.
    pub fixed: bool,
    /// `minSteps`.
    pub min: u32,
    /// `maxSteps`.
    pub max: u32,
}

impl StepsRange {
    fn check(&self, steps: u32) -> Result<(), ErrorCode> {
        if steps == 0 || steps < self.min || steps > self.max {
            Err(ErrorCode::INVALID_STEPS)
        } else if self.fixed && steps != self.default {
            Err(ErrorCode::NOT_SUPPORTED_VARIABLE_STEPS)
        } else {
            Ok(())
        }
    }
}

/// Everything a slave needs besides its model.
#[derive(Debug, Clone)]
pub struct SlaveSetup {
    /// `dcpSlaveName`.
    pub name: String,
    /// The slave's UUID; STC_register must carry it.
    pub uuid: Uuid,
    /// Control address; port 0 picks an ephemeral port. Default 127.0.0.1:0.
    pub bind: SocketAddr,
    /// Supported operating modes (NRT and/or SRT; HRT is refused).
    pub op_modes: Vec<OpMode>,
    /// Time resolution (numerator, denominator) in seconds.
    pub time_resolution: (u32, u32),
    /// Whether only `time_resolution` is accepted in CFG_time_res (else any resolution).
    pub fixed_resolution: bool,
    /// Steps accepted in CFG_steps and STC_do_step.
    pub steps: StepsRange,
    /// Input variables; index = position for [`SlaveModel::set_input`].
    pub inputs: Vec<Variable>,
    /// Output variables; index = position for [`SlaveModel::output`].
    pub outputs: Vec<Variable>,
    /// Ports besides the control port that CFG_source_network_information may name.
    pub extra_input_ports: Vec<u16>,
    /// Watchdog: master silence longer than this → `safe_state`, ERROR_HANDLING; silence longer
    /// than twice this in any registered state → back to ALIVE for a new master. `None`: off.
    pub watchdog: Option<Duration>,
    /// How long each intermediate state (PREPARING, CONFIGURING, INITIALIZING, SENDING_I,
    /// SYNCHRONIZING, COMPUTING, SENDING_D, STOPPING, ERROR_HANDLING) lasts before the slave
    /// leaves it on its own and announces the next state with NTF_state_changed, as a
    /// DCPLib-based slave does. Requests that arrive meanwhile are NACKed
    /// PROTOCOL_ERROR_PDU_NOT_ALLOWED_IN_THIS_STATE. Default 2 ms.
    pub transition: Duration,
    /// The only master address that may talk to the slave (an IP, or an IP and port); DCP has
    /// no authentication. Datagrams from elsewhere are dropped and counted
    /// ([`SlaveStats::not_allowed`]). `None`: any address may register.
    pub allow: Option<AllowedMaster>,
    /// Fault injection on the slave's sends (tests).
    pub faults: FaultConfig,
}

impl SlaveSetup {
    /// NRT and SRT, 1 ms fixed resolution, variable steps 1..=1_000_000, watchdog 2 s.
    pub fn new(
        name: impl Into<String>,
        uuid: Uuid,
        inputs: Vec<Variable>,
        outputs: Vec<Variable>,
    ) -> SlaveSetup {
        SlaveSetup {
            name: name.into(),
            uuid,
            bind: SocketAddr::new(IpAddr::V4(Ipv4Addr::LOCALHOST), 0),
            op_modes: vec![OpMode::NRT, OpMode::SRT],
            time_resolution: (1, 1000),
            fixed_resolution: true,
            steps: StepsRange {
                default: 1,
                fixed: false,
                min: 1,
                max: 1_000_000,
            },
            inputs,
            outputs,
            extra_input_ports: Vec::new(),
            watchdog: Some(Duration::from_secs(2)),
            transition: DEFAULT_TRANSITION,
            allow: None,
            faults: FaultConfig::none(),
        }
    }
}

/// Default duration of an intermediate state ([`SlaveSetup::transition`]).
pub const DEFAULT_TRANSITION: Duration = Duration::from_millis(2);

/// The master address a slave is limited to ([`SlaveSetup::allow`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AllowedMaster {
    /// Any port of this IP address.
    Ip(IpAddr),
    /// Exactly this address and port.
    Socket(SocketAddr),
}

impl AllowedMaster {
    /// Parses `IP` or `IP:PORT`.
    pub fn parse(text: &str) -> Option<AllowedMaster> {
        if let Ok(addr) = text.parse::<SocketAddr>() {
            return Some(AllowedMaster::Socket(addr));
        }
        text.parse::<IpAddr>().ok().map(AllowedMaster::Ip)
    }

    /// Whether `from` may talk to the slave.
    pub fn admits(&self, from: SocketAddr) -> bool {
        match *self {
            AllowedMaster::Ip(ip) => from.ip() == ip,
            AllowedMaster::Socket(addr) => from == addr,
        }
    }
}

impl std::fmt::Display for AllowedMaster {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            AllowedMaster::Ip(ip) => write!(f, "{ip}"),
            AllowedMaster::Socket(addr) => write!(f, "{addr}"),
        }
    }
}

/// Counters and lateness figures of a running slave.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlaveStats {
    /// Current state.
    pub state: StateId,
    /// Datagrams from other addresses than the registered master's, ignored (an STC_register
    /// among them is NACKed PROTOCOL_ERROR_PDU_NOT_ALLOWED_IN_THIS_STATE, so that the other
    /// master learns the slave is taken instead of timing out).
    pub ignored_foreign: u64,
    /// Datagrams from addresses that [`SlaveSetup::allow`] excludes, dropped without answer.
    pub not_allowed: u64,
    /// The last address that [`SlaveSetup::allow`] excluded (for the rig's log).
    pub last_not_allowed: Option<SocketAddr>,
    /// Times the slave gave up a silent master and went back to ALIVE.
    pub masters_released: u64,
    /// Datagrams dropped silently: unknown type, not for a slave, wrong receiver, short header,
    /// invalid or unexpected DAT.
    pub dropped_invalid: u64,
    /// RSP_ack sent.
    pub acks: u64,
    /// RSP_nack sent.
    pub nacks: u64,
    /// Retransmitted requests answered by replaying the cached answers.
    pub replayed: u64,
    /// Input DATs older than the newest one already applied, ignored.
    pub stale_inputs: u64,
    /// Input values the model refused.
    pub rejected_inputs: u64,
    /// STC_do_step refused because the step's input DATs had not arrived.
    pub missing_inputs: u64,
    /// Model steps computed (NRT do_steps and SRT ticks).
    pub steps: u64,
    /// Watchdog expiries.
    pub watchdog_trips: u64,
    /// Calls of [`SlaveModel::safe_state`].
    pub safe_state_calls: u64,
    /// The last error (also answered to INF_error).
    pub last_error: ErrorCode,
    /// SRT: ticks run.
    pub srt_ticks: u64,
    /// SRT: ticks that started later than 10 % of the period after their deadline.
    pub srt_late_ticks: u64,
    /// SRT: whole periods skipped because the slave fell more than one period behind.
    pub srt_skipped_ticks: u64,
    /// SRT: largest start lateness of a tick.
    pub srt_max_lateness: Duration,
    /// SRT: sum of tick start lateness (mean = total / ticks).
    pub srt_total_lateness: Duration,
}

impl SlaveStats {
    fn new() -> SlaveStats {
        SlaveStats {
            state: StateId::ALIVE,
            ignored_foreign: 0,
            not_allowed: 0,
            last_not_allowed: None,
            masters_released: 0,
            dropped_invalid: 0,
            acks: 0,
            nacks: 0,
            replayed: 0,
            stale_inputs: 0,
            rejected_inputs: 0,
            missing_inputs: 0,
            steps: 0,
            watchdog_trips: 0,
            safe_state_calls: 0,
            last_error: ErrorCode::NONE,
            srt_ticks: 0,
            srt_late_ticks: 0,
            srt_skipped_ticks: 0,
            srt_max_lateness: Duration::ZERO,
            srt_total_lateness: Duration::ZERO,
        }
    }

    /// SRT: mean start lateness of a tick.
    pub fn srt_mean_lateness(&self) -> Duration {
        if self.srt_ticks == 0 {
            Duration::ZERO
        } else {
            self.srt_total_lateness / self.srt_ticks as u32
        }
    }
}

struct Incoming {
    bytes: Vec<u8>,
    from: SocketAddr,
}

/// A slave bound to its control socket, not yet running.
pub struct DcpSlave<M: SlaveModel> {
    setup: SlaveSetup,
    model: M,
    control: UdpSocket,
    local: SocketAddr,
}

impl<M: SlaveModel> std::fmt::Debug for DcpSlave<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DcpSlave")
            .field("name", &self.setup.name)
            .field("local", &self.local)
            .finish()
    }
}

impl<M: SlaveModel + 'static> DcpSlave<M> {
    /// Binds the control socket and checks that the model matches the variable lists.
    pub fn bind(setup: SlaveSetup, model: M) -> Result<DcpSlave<M>, DcpError> {
        if model.inputs() != setup.inputs.len() || model.outputs() != setup.outputs.len() {
            return Err(DcpError::Config(format!(
                "model has {} inputs and {} outputs, the setup lists {} and {}",
                model.inputs(),
                model.outputs(),
                setup.inputs.len(),
                setup.outputs.len()
            )));
        }
        if setup.time_resolution.0 == 0 || setup.time_resolution.1 == 0 {
            return Err(DcpError::Config("time resolution must be > 0".into()));
        }
        let control = UdpSocket::bind(setup.bind)
            .map_err(|e| DcpError::io(format!("binding slave {}", setup.bind), e))?;
        let local = control
            .local_addr()
            .map_err(|e| DcpError::io("slave address", e))?;
        Ok(DcpSlave {
            setup,
            model,
            control,
            local,
        })
    }

    /// The control address (where the master sends STC_register).
    pub fn local_addr(&self) -> SocketAddr {
        self.local
    }

    /// The slave's own `.dcpx` description, generated from its variable lists.
    pub fn description(&self) -> DcpSlaveDescription {
        dcpx::describe(&self.setup, self.local)
    }

    /// Runs the slave on its own thread until the handle is stopped or dropped.
    pub fn spawn(self) -> Result<SlaveHandle<M>, DcpError> {
        let stop = Arc::new(AtomicBool::new(false));
        let shared = Arc::new(Mutex::new(SlaveStats::new()));
        let (tx, rx) = mpsc::channel();
        let receiver_socket = self
            .control
            .try_clone()
            .map_err(|e| DcpError::io("cloning slave socket", e))?;
        let receiver = spawn_receiver(receiver_socket, tx.clone(), stop.clone())
            .map_err(|e| DcpError::io("starting slave receiver", e))?;
        let local = self.local;
        let link = Link::new(self.control, self.setup.faults.clone());
        let runtime = Runtime {
            setup: self.setup,
            model: self.model,
            link,
            local,
            rx,
            tx,
            stop: stop.clone(),
            shared: shared.clone(),
            receivers: vec![receiver],
            data_ports: Vec::new(),
            state: StateId::ALIVE,
            op_mode: OpMode::NRT,
            slave_id: 0,
            master: None,
            last_seq: 0,
            replay: None,
            config: Configuration::default(),
            step_origin: StateId::RUNNING,
            last_heard: Instant::now(),
            silent_error: false,
            sync_at: None,
            done_at: None,
            clock: None,
            model_in_use: false,
            forget_after_answer: false,
            outbox: Vec::new(),
        };
        let thread = std::thread::Builder::new()
            .name(format!("dcp-slave {local}"))
            .spawn(move || runtime.run())
            .map_err(|e| DcpError::io("starting slave thread", e))?;
        Ok(SlaveHandle {
            local,
            stop,
            shared,
            thread: Some(thread),
        })
    }
}

/// A running slave. Dropping it stops the slave (the model gets `safe_state` if in use).
pub struct SlaveHandle<M: SlaveModel> {
    local: SocketAddr,
    stop: Arc<AtomicBool>,
    shared: Arc<Mutex<SlaveStats>>,
    thread: Option<JoinHandle<M>>,
}

impl<M: SlaveModel> std::fmt::Debug for SlaveHandle<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SlaveHandle")
            .field("local", &self.local)
            .field("stats", &self.stats())
            .finish()
    }
}

impl<M: SlaveModel> SlaveHandle<M> {
    /// The control address.
    pub fn local_addr(&self) -> SocketAddr {
        self.local
    }

    /// Current state.
    pub fn state(&self) -> StateId {
        self.stats().state
    }

    /// Counters and lateness figures.
    pub fn stats(&self) -> SlaveStats {
        *lock(&self.shared)
    }

    /// Stops the slave and returns its model.
    pub fn stop(mut self) -> Result<M, DcpError> {
        self.stop.store(true, Ordering::SeqCst);
        let thread = self.thread.take().expect("joined once");
        thread
            .join()
            .map_err(|_| DcpError::Protocol("slave thread panicked".into()))
    }
}

impl<M: SlaveModel> Drop for SlaveHandle<M> {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::SeqCst);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

fn lock(m: &Mutex<SlaveStats>) -> MutexGuard<'_, SlaveStats> {
    m.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

fn spawn_receiver(
    socket: UdpSocket,
    tx: Sender<Incoming>,
    stop: Arc<AtomicBool>,
) -> io::Result<JoinHandle<()>> {
    socket.set_read_timeout(Some(Duration::from_millis(20)))?;
    std::thread::Builder::new()
        .name("dcp-slave-rx".into())
        .spawn(move || {
            let mut buf = vec![0u8; MAX_DATAGRAM];
            while !stop.load(Ordering::SeqCst) {
                match socket.recv_from(&mut buf) {
                    Ok((n, from)) => {
                        if tx
                            .send(Incoming {
                                bytes: buf[..n].to_vec(),
                                from,
                            })
                            .is_err()
                        {
                            break;
                        }
                    }
                    Err(_) => continue,
                }
            }
        })
}

#[derive(Debug, Default)]
struct InputData {
    /// pos → model input index.
    positions: BTreeMap<u16, usize>,
    last_seq: Option<u16>,
    fresh: bool,
}

#[derive(Debug, Default)]
struct OutputData {
    /// pos → model output index.
    positions: BTreeMap<u16, usize>,
    next_seq: u16,
}

#[derive(Debug, Default)]
struct Configuration {
    time_res: Option<(u32, u32)>,
    inputs: BTreeMap<u16, InputData>,
    outputs: BTreeMap<u16, OutputData>,
    scopes: BTreeMap<u16, Scope>,
    steps: BTreeMap<u16, u32>,
    source_networks: BTreeMap<u16, NetworkInfo>,
    target_networks: BTreeMap<u16, NetworkInfo>,
}

struct Replay {
    seq: u16,
    request: Vec<u8>,
    answers: Vec<(Vec<u8>, SocketAddr)>,
}

struct SrtClock {
    period: Duration,
    next_tick: Instant,
    base_steps: u32,
    tick: u64,
}

struct Runtime<M: SlaveModel> {
    setup: SlaveSetup,
    model: M,
    link: Link,
    local: SocketAddr,
    rx: Receiver<Incoming>,
    tx: Sender<Incoming>,
    stop: Arc<AtomicBool>,
    shared: Arc<Mutex<SlaveStats>>,
    receivers: Vec<JoinHandle<()>>,
    data_ports: Vec<u16>,
    state: StateId,
    op_mode: OpMode,
    slave_id: u8,
    master: Option<SocketAddr>,
    last_seq: u16,
    replay: Option<Replay>,
    config: Configuration,
    step_origin: StateId,
    last_heard: Instant,
    /// The watchdog fired and the master has not been heard since.
    silent_error: bool,
    sync_at: Option<Instant>,
    /// When the current intermediate state ends ([`SlaveSetup::transition`]).
    done_at: Option<Instant>,
    clock: Option<SrtClock>,
    model_in_use: bool,
    forget_after_answer: bool,
    outbox: Vec<(Vec<u8>, SocketAddr)>,
}

type Answer = Result<(), ErrorCode>;

//! The slave side: [`DcpSlave`] runs a [`SlaveModel`] behind DCP 1.0 over UDP_IPv4.
//!
//! One thread owns the model and the state machine; one receiver thread per bound socket feeds
//! it datagrams through a channel. Every control PDU goes through [`crate::state::check`].

use std::collections::BTreeMap;
use std::io;
use std::net::{IpAddr, Ipv4Addr, SocketAddr, UdpSocket};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError, Sender};
use std::sync::{Arc, Mutex, MutexGuard};
use std::thread::JoinHandle;
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

use crate::dcpx::{self, DcpSlaveDescription};
use crate::error::DcpError;
use crate::pdu::{DecodeError, NetworkInfo, Pdu, Uuid, f64_values};
use crate::state::{self, Event, Target, Verdict};
use crate::transport::{FaultConfig, Link, MAX_DATAGRAM};
use crate::types::{
    DataType, ErrorCode, LogMode, OpMode, PduType, Scope, StateId, TransportProtocol,
};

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

impl<M: SlaveModel> Runtime<M> {
    fn run(mut self) -> M {
        while !self.stop.load(Ordering::SeqCst) {
            let wait = self.next_wait();
            match self.rx.recv_timeout(wait) {
                Ok(incoming) => self.on_datagram(incoming),
                Err(RecvTimeoutError::Timeout) => {}
                Err(RecvTimeoutError::Disconnected) => break,
            }
            self.on_time();
            let _ = self.link.flush_due();
        }
        if self.model_in_use {
            self.safe_state();
        }
        self.stop.store(true, Ordering::SeqCst);
        for r in self.receivers.drain(..) {
            let _ = r.join();
        }
        self.model
    }

    fn stats(&self) -> MutexGuard<'_, SlaveStats> {
        lock(&self.shared)
    }

    fn next_wait(&self) -> Duration {
        let now = Instant::now();
        let mut until = now + Duration::from_millis(20);
        if let Some(c) = &self.clock {
            until = until.min(c.next_tick);
        }
        if let Some(s) = self.sync_at {
            until = until.min(s);
        }
        if let Some(d) = self.done_at {
            until = until.min(d);
        }
        if let Some(d) = self.link.next_due() {
            until = until.min(d);
        }
        if let (Some(w), Some(_)) = (self.setup.watchdog, self.master) {
            until = until.min(self.last_heard + w);
        }
        until.saturating_duration_since(now)
    }

    // ----- time-driven work: SRT clock, synchronization, watchdog -----

    fn on_time(&mut self) {
        let now = Instant::now();
        if let Some(at) = self.done_at
            && now >= at
        {
            self.done_at = None;
            self.done();
            self.flush_late();
        }
        if let (Some(at), StateId::SYNCHRONIZING) = (self.sync_at, self.state)
            && now >= at
        {
            self.sync_at = None;
            self.done();
            self.flush_late();
        }
        if self.state == StateId::RUNNING && self.op_mode != OpMode::NRT {
            self.srt_tick(now);
        }
        if let (Some(timeout), Some(_)) = (self.setup.watchdog, self.master) {
            let silent = now.saturating_duration_since(self.last_heard);
            if silent > timeout {
                if !self.silent_error
                    && matches!(
                        state::check(self.state, Event::Error, self.op_mode),
                        Verdict::Change(_)
                    )
                {
                    self.stats().watchdog_trips += 1;
                    self.silent_error = true;
                    self.enter_error(ErrorCode::PROTOCOL_ERROR_HEARTBEAT_MISSED);
                    self.flush(false);
                } else if silent > 2 * timeout {
                    // The master is gone, whatever the state (STOPPED and ERROR_RESOLVED
                    // included: they accept no error event, and once locked the slave refused
                    // every new master for good): make the arm safe and become available.
                    if self.model_in_use {
                        self.safe_state();
                    }
                    self.stats().masters_released += 1;
                    self.set_state(StateId::ALIVE);
                    self.flush(false);
                    self.forget_master(true);
                }
            }
        }
    }

    fn srt_tick(&mut self, now: Instant) {
        let Some(clock) = self.clock.as_mut() else {
            return;
        };
        if now < clock.next_tick {
            return;
        }
        let lateness = now - clock.next_tick;
        let period = clock.period;
        let base_steps = clock.base_steps;
        clock.tick += 1;
        let tick = clock.tick;
        clock.next_tick += period;
        let mut skipped = 0;
        while clock.next_tick + period < now {
            clock.next_tick += period;
            skipped += 1;
        }
        {
            let mut s = self.stats();
            s.srt_ticks += 1;
            s.srt_skipped_ticks += skipped;
            s.srt_total_lateness += lateness;
            s.srt_max_lateness = s.srt_max_lateness.max(lateness);
            if lateness > period / 10 {
                s.srt_late_ticks += 1;
            }
        }
        let step_size = self.step_size_s();
        match self.model.do_step(base_steps, step_size) {
            Ok(()) => {
                self.stats().steps += 1;
                let due: Vec<u16> = self
                    .config
                    .outputs
                    .keys()
                    .copied()
                    .filter(|id| {
                        let steps = self.config.steps.get(id).copied().unwrap_or(base_steps);
                        let every = (steps / base_steps).max(1) as u64;
                        tick % every == 0
                    })
                    .collect();
                for id in due {
                    self.push_output_dat(id, false);
                }
            }
            Err(_) => self.enter_error(ErrorCode::PROTOCOL_ERROR_GENERIC),
        }
        self.flush(false);
    }

    // ----- datagrams -----

    fn on_datagram(&mut self, Incoming { bytes, from }: Incoming) {
        if let Some(allow) = self.setup.allow
            && !allow.admits(from)
        {
            self.stats().not_allowed += 1;
            return;
        }
        if let Some(master) = self.master {
            if from != master {
                self.stats().ignored_foreign += 1;
                self.refuse_foreign_register(&bytes, from);
                return;
            }
            self.last_heard = Instant::now();
            self.silent_error = false;
        }
        let Some(pdu_type) = bytes.first().and_then(|&t| PduType::try_from(t).ok()) else {
            self.stats().dropped_invalid += 1;
            return;
        };
        if pdu_type.is_slave_message() {
            self.stats().dropped_invalid += 1;
            return;
        }
        if pdu_type.is_data() {
            self.on_data(pdu_type, &bytes);
            return;
        }
        if bytes.len() < 4 {
            // Not even a header to answer to.
            self.stats().dropped_invalid += 1;
            return;
        }
        let seq = u16::from_le_bytes([bytes[1], bytes[2]]);
        let receiver = bytes[3];
        let Some(_master) = self.master else {
            self.on_unregistered(pdu_type, &bytes, seq, receiver, from);
            return;
        };
        if receiver != self.slave_id {
            self.stats().dropped_invalid += 1;
            return;
        }
        let expected = self.last_seq.wrapping_add(1);
        if seq != expected {
            if let Some(replay) = self
                .replay
                .as_ref()
                .filter(|r| r.seq == seq && r.request == bytes)
            {
                // A retransmission of the request we last answered: its answers were lost.
                let answers = replay.answers.clone();
                for (datagram, to) in answers {
                    let _ = self.link.send_to(&datagram, to);
                }
                self.stats().replayed += 1;
            } else {
                self.nack_to(seq, expected, ErrorCode::INVALID_SEQUENCE_ID);
                self.flush(false);
            }
            return;
        }
        self.last_seq = seq;
        self.outbox.clear();
        if let Err(code) = self.on_request(pdu_type, &bytes) {
            self.outbox.clear();
            self.nack_to(seq, seq.wrapping_add(1), code);
        }
        let answers = self.flush(true);
        self.replay = Some(Replay {
            seq,
            request: bytes,
            answers,
        });
        if std::mem::take(&mut self.forget_after_answer) {
            // Keep the replay cache: a lost RSP to STC_deregister can still be repeated.
            self.forget_master(false);
        }
    }

    /// Another master tries to register while this one holds the slave: tell it so (NACK
    /// PDU_NOT_ALLOWED_IN_THIS_STATE, `sender` = its `receiver`) rather than leave it to time
    /// out and guess that the slave is not running. Nothing else is answered to strangers.
    fn refuse_foreign_register(&mut self, bytes: &[u8], from: SocketAddr) {
        if bytes.len() != 24 || bytes[0] != PduType::STC_register.value() {
            return;
        }
        let seq = u16::from_le_bytes([bytes[1], bytes[2]]);
        let answer = nack(
            seq,
            bytes[3],
            seq.wrapping_add(1),
            ErrorCode::PROTOCOL_ERROR_PDU_NOT_ALLOWED_IN_THIS_STATE,
        );
        self.stats().nacks += 1;
        let _ = self.link.send_to(&answer.encode(), from);
    }

    /// ALIVE: only STC_register (and INF_state) make sense; answers go to the sender.
    fn on_unregistered(
        &mut self,
        pdu_type: PduType,
        bytes: &[u8],
        seq: u16,
        receiver: u8,
        from: SocketAddr,
    ) {
        if let Some(replay) = self
            .replay
            .as_ref()
            .filter(|r| r.request == bytes && r.answers.iter().all(|a| a.1 == from))
        {
            let answers = replay.answers.clone();
            for (datagram, to) in answers {
                let _ = self.link.send_to(&datagram, to);
            }
            self.stats().replayed += 1;
            return;
        }
        let answer = match pdu_type {
            PduType::STC_register => match self.register(bytes, from) {
                Ok(()) => return,
                Err(code) => nack(seq, receiver, seq.wrapping_add(1), code),
            },
            PduType::INF_state if bytes.len() == 4 => Pdu::RspStateAck {
                resp_seq_id: seq,
                sender: receiver,
                state_id: self.state,
            },
            _ => nack(
                seq,
                receiver,
                seq.wrapping_add(1),
                ErrorCode::PROTOCOL_ERROR_PDU_NOT_ALLOWED_IN_THIS_STATE,
            ),
        };
        if matches!(answer, Pdu::RspNack { .. }) {
            self.stats().nacks += 1;
        }
        let _ = self.link.send_to(&answer.encode(), from);
    }

    fn register(&mut self, bytes: &[u8], from: SocketAddr) -> Answer {
        let pdu = Pdu::decode(bytes).map_err(|e| e.error_code())?;
        let Pdu::StcRegister {
            pdu_seq_id,
            receiver,
            state_id,
            slave_uuid,
            op_mode,
            major_version,
            minor_version,
        } = pdu
        else {
            unreachable!("type checked")
        };
        if state_id != StateId::ALIVE {
            return Err(ErrorCode::INVALID_STATE_ID);
        }
        if slave_uuid != self.setup.uuid {
            return Err(ErrorCode::INVALID_UUID);
        }
        if op_mode == OpMode::HRT || !self.setup.op_modes.contains(&op_mode) {
            return Err(ErrorCode::INVALID_OP_MODE);
        }
        if major_version != 1 {
            return Err(ErrorCode::INVALID_MAJOR_VERSION);
        }
        if minor_version != 0 {
            return Err(ErrorCode::INVALID_MINOR_VERSION);
        }
        self.master = Some(from);
        self.slave_id = receiver;
        self.op_mode = op_mode;
        self.last_seq = pdu_seq_id;
        self.last_heard = Instant::now();
        self.silent_error = false;
        self.config = Configuration::default();
        self.outbox.clear();
        self.ack(pdu_seq_id);
        self.set_state(StateId::CONFIGURATION);
        let answers = self.flush(true);
        self.replay = Some(Replay {
            seq: pdu_seq_id,
            request: bytes.to_vec(),
            answers,
        });
        Ok(())
    }

    /// Checks 3..8 of DCP.md §2 and the effect of an accepted request. Answers go to the outbox.
    fn on_request(&mut self, pdu_type: PduType, bytes: &[u8]) -> Answer {
        use PduType as T;
        let seq = u16::from_le_bytes([bytes[1], bytes[2]]);
        // 3. STC_do_step only in NRT.
        if pdu_type == T::STC_do_step && self.op_mode != OpMode::NRT {
            return Err(ErrorCode::NOT_SUPPORTED_PDU);
        }
        // 4. Logging: this slave keeps no log.
        if pdu_type == T::INF_log {
            return Err(ErrorCode::NOT_SUPPORTED_LOG_ON_REQUEST);
        }
        if pdu_type == T::CFG_logging {
            return Err(
                match bytes.get(6).and_then(|&m| LogMode::try_from(m).ok()) {
                    Some(LogMode::LOG_ON_NOTIFICATION) => {
                        ErrorCode::NOT_SUPPORTED_LOG_ON_NOTIFICATION
                    }
                    _ => ErrorCode::NOT_SUPPORTED_LOG_ON_REQUEST,
                },
            );
        }
        // 5. Length.
        let decoded = Pdu::decode(bytes);
        if let Err(e @ (DecodeError::Truncated { .. } | DecodeError::Oversized { .. })) = &decoded {
            return Err(e.error_code());
        }
        // 6. Allowed in this state.
        let verdict = state::check(self.state, Event::Pdu(pdu_type), self.op_mode);
        if verdict == Verdict::NotAllowed {
            return Err(ErrorCode::PROTOCOL_ERROR_PDU_NOT_ALLOWED_IN_THIS_STATE);
        }
        let pdu = decoded.map_err(|e| e.error_code())?;
        // 7. The STC's state_id is the current state.
        if let Some(state_id) = stc_state_id(&pdu)
            && state_id != self.state
        {
            return Err(ErrorCode::INVALID_STATE_ID);
        }
        // 8. Semantics and effects.
        match pdu {
            Pdu::StcDeregister { .. } => {
                self.ack(seq);
                self.set_state(StateId::ALIVE);
                self.forget_after_answer = true;
            }
            Pdu::StcPrepare { .. } => {
                self.check_complete()?;
                self.bind_input_ports()?;
                self.ack(seq);
                self.change(verdict);
                self.schedule_done();
            }
            Pdu::StcConfigure { .. } => {
                self.ack(seq);
                self.change(verdict);
                self.model_in_use = true;
                self.schedule_done();
            }
            Pdu::StcInitialize { .. } => {
                // Initialization needs its inputs, and uses them up: the first STC_do_step
                // needs inputs of its own.
                if self.config.inputs.values().any(|i| !i.fresh) {
                    self.stats().missing_inputs += 1;
                    return Err(ErrorCode::PROTOCOL_ERROR_GENERIC);
                }
                for input in self.config.inputs.values_mut() {
                    input.fresh = false;
                }
                self.ack(seq);
                self.change(verdict);
                match self.model.initialize() {
                    Ok(()) => self.schedule_done(),
                    Err(_) => self.enter_error(ErrorCode::PROTOCOL_ERROR_GENERIC),
                }
            }
            Pdu::StcRun { start_time, .. } => {
                let start = self.start_instant(start_time)?;
                self.ack(seq);
                let from = self.state;
                self.change(verdict);
                if from == StateId::CONFIGURED {
                    if self.op_mode == OpMode::NRT {
                        self.schedule_done();
                    } else {
                        // SYNCHRONIZING lasts until start_time, and at least one transition.
                        self.sync_at = Some(start.max(Instant::now() + self.setup.transition));
                    }
                } else if self.op_mode != OpMode::NRT {
                    self.start_clock(start);
                }
            }
            Pdu::StcDoStep { steps, .. } => {
                self.setup.steps.check(steps)?;
                if self.config.inputs.values().any(|i| !i.fresh) {
                    self.stats().missing_inputs += 1;
                    return Err(ErrorCode::PROTOCOL_ERROR_GENERIC);
                }
                for input in self.config.inputs.values_mut() {
                    input.fresh = false;
                }
                self.ack(seq);
                self.step_origin = self.state;
                self.change(verdict);
                let step_size = self.step_size_s();
                match self.model.do_step(steps, step_size) {
                    Ok(()) => {
                        self.stats().steps += 1;
                        self.schedule_done();
                    }
                    Err(_) => self.enter_error(ErrorCode::PROTOCOL_ERROR_GENERIC),
                }
            }
            Pdu::StcSendOutputs { .. } => {
                self.ack(seq);
                let initialization = self.state == StateId::INITIALIZED;
                self.change(verdict);
                let ids: Vec<u16> = self.config.outputs.keys().copied().collect();
                for id in ids {
                    self.push_output_dat(id, initialization);
                }
                self.schedule_done();
            }
            Pdu::StcStop { .. } => {
                self.ack(seq);
                self.change(verdict);
                self.clock = None;
                self.sync_at = None;
                self.safe_state();
                self.schedule_done();
            }
            Pdu::StcReset { .. } => {
                self.ack(seq);
                self.config = Configuration::default();
                self.model_in_use = false;
                self.change(verdict);
            }
            Pdu::CfgTimeRes {
                numerator,
                denominator,
                ..
            } => {
                let (n, d) = self.setup.time_resolution;
                let same = numerator as u64 * d as u64 == n as u64 * denominator as u64;
                if numerator == 0 || denominator == 0 || (self.setup.fixed_resolution && !same) {
                    return Err(ErrorCode::INVALID_TIME_RESOLUTION);
                }
                self.config.time_res = Some((numerator, denominator));
                self.ack(seq);
            }
            Pdu::CfgSteps { steps, data_id, .. } => {
                self.setup
                    .steps
                    .check(steps)
                    .map_err(|_| ErrorCode::INVALID_STEPS)?;
                self.config.steps.insert(data_id, steps);
                self.ack(seq);
            }
            Pdu::CfgInput {
                data_id,
                pos,
                target_vr,
                source_data_type,
                ..
            } => {
                let index = self
                    .setup
                    .inputs
                    .iter()
                    .position(|v| v.value_reference == target_vr)
                    .ok_or(ErrorCode::INVALID_VALUE_REFERENCE)?;
                if source_data_type != DataType::float64 {
                    return Err(ErrorCode::INVALID_SOURCE_DATA_TYPE);
                }
                if self.config.outputs.contains_key(&data_id) {
                    return Err(ErrorCode::INVALID_PAYLOAD);
                }
                self.config
                    .inputs
                    .entry(data_id)
                    .or_default()
                    .positions
                    .insert(pos, index);
                self.ack(seq);
            }
            Pdu::CfgOutput {
                data_id,
                pos,
                source_vr,
                ..
            } => {
                let index = self
                    .setup
                    .outputs
                    .iter()
                    .position(|v| v.value_reference == source_vr)
                    .ok_or(ErrorCode::INVALID_VALUE_REFERENCE)?;
                if self.config.inputs.contains_key(&data_id) {
                    return Err(ErrorCode::INVALID_PAYLOAD);
                }
                self.config
                    .outputs
                    .entry(data_id)
                    .or_default()
                    .positions
                    .insert(pos, index);
                self.ack(seq);
            }
            Pdu::CfgClear { .. } => {
                self.config = Configuration::default();
                self.ack(seq);
            }
            Pdu::CfgSourceNetworkInformation {
                data_id, network, ..
            } => {
                if network.transport_protocol != TransportProtocol::UDP_IPv4 {
                    return Err(ErrorCode::NOT_SUPPORTED_TRANSPORT_PROTOCOL);
                }
                let port_ok = network.port == self.local.port()
                    || self.setup.extra_input_ports.contains(&network.port);
                let ip_ok = network.ip_address.is_unspecified()
                    || IpAddr::V4(network.ip_address) == self.local.ip();
                if !port_ok || !ip_ok {
                    return Err(ErrorCode::INVALID_NETWORK_INFORMATION);
                }
                self.config.source_networks.insert(data_id, network);
                self.ack(seq);
            }
            Pdu::CfgTargetNetworkInformation {
                data_id, network, ..
            } => {
                if network.transport_protocol != TransportProtocol::UDP_IPv4 {
                    return Err(ErrorCode::NOT_SUPPORTED_TRANSPORT_PROTOCOL);
                }
                if network.port == 0 || network.ip_address.is_unspecified() {
                    return Err(ErrorCode::INVALID_NETWORK_INFORMATION);
                }
                self.config.target_networks.insert(data_id, network);
                self.ack(seq);
            }
            Pdu::CfgScope { data_id, scope, .. } => {
                self.config.scopes.insert(data_id, scope);
                self.ack(seq);
            }
            Pdu::CfgParameter { .. }
            | Pdu::CfgTunableParameter { .. }
            | Pdu::CfgParamNetworkInformation { .. } => {
                // This slave has no parameters.
                return Err(ErrorCode::NOT_SUPPORTED_PDU);
            }
            Pdu::InfState { .. } => {
                let answer = Pdu::RspStateAck {
                    resp_seq_id: seq,
                    sender: self.slave_id,
                    state_id: self.state,
                };
                self.send_to_master(answer);
            }
            Pdu::InfError { .. } => {
                let error_code = self.stats().last_error;
                let answer = Pdu::RspErrorAck {
                    resp_seq_id: seq,
                    sender: self.slave_id,
                    error_code,
                };
                self.send_to_master(answer);
            }
            other => unreachable!("{:?} filtered before", other.pdu_type()),
        }
        Ok(())
    }

    fn on_data(&mut self, pdu_type: PduType, bytes: &[u8]) {
        let accepted = self.master.is_some()
            && pdu_type == PduType::DAT_input_output
            && state::check(self.state, Event::Pdu(pdu_type), self.op_mode) == Verdict::Stay;
        let Ok(Pdu::DatInputOutput {
            pdu_seq_id,
            data_id,
            payload,
        }) = Pdu::decode(bytes)
        else {
            self.stats().dropped_invalid += 1;
            return;
        };
        let Some(input) = self.config.inputs.get_mut(&data_id).filter(|_| accepted) else {
            self.stats().dropped_invalid += 1;
            return;
        };
        if let Some(last) = input.last_seq
            && (pdu_seq_id.wrapping_sub(last) as i16) <= 0
        {
            self.stats().stale_inputs += 1;
            return;
        }
        let Ok(values) = f64_values(&payload, Some(input.positions.len())) else {
            self.stats().dropped_invalid += 1;
            return;
        };
        input.last_seq = Some(pdu_seq_id);
        input.fresh = true;
        let targets: Vec<usize> = input.positions.values().copied().collect();
        let mut rejected = 0;
        for (index, value) in targets.into_iter().zip(values) {
            if self.model.set_input(index, value).is_err() {
                rejected += 1;
            }
        }
        self.stats().rejected_inputs += rejected;
    }

    // ----- helpers -----

    fn step_size_s(&self) -> f64 {
        let (n, d) = self.config.time_res.unwrap_or(self.setup.time_resolution);
        n as f64 / d as f64
    }

    fn start_instant(&self, start_time: i64) -> Result<Instant, ErrorCode> {
        if start_time == 0 || self.op_mode == OpMode::NRT {
            return Ok(Instant::now());
        }
        let now_s = SystemTime::now()
            .duration_since(UNIX_EPOCH)
            .map(|d| d.as_secs_f64())
            .unwrap_or(0.0);
        let ahead = start_time as f64 - now_s;
        if !(-1.0..=3600.0).contains(&ahead) {
            return Err(ErrorCode::INVALID_START_TIME);
        }
        Ok(Instant::now() + Duration::from_secs_f64(ahead.max(0.0)))
    }

    fn start_clock(&mut self, start: Instant) {
        let base_steps = self
            .config
            .steps
            .values()
            .copied()
            .min()
            .unwrap_or(self.setup.steps.default)
            .max(1);
        let period = Duration::from_secs_f64(self.step_size_s() * base_steps as f64);
        self.clock = Some(SrtClock {
            period,
            next_tick: start + period,
            base_steps,
            tick: 0,
        });
    }

    fn check_complete(&self) -> Answer {
        let c = &self.config;
        let gap = |positions: &BTreeMap<u16, usize>| {
            positions.keys().enumerate().any(|(i, &p)| i != p as usize)
        };
        if c.inputs.values().any(|i| gap(&i.positions)) {
            return Err(ErrorCode::INCOMPLETE_CONFIG_GAP_INPUT_POS);
        }
        if c.outputs.values().any(|o| gap(&o.positions)) {
            return Err(ErrorCode::INCOMPLETE_CONFIG_GAP_OUTPUT_POS);
        }
        if c.inputs
            .keys()
            .any(|id| !c.source_networks.contains_key(id))
        {
            return Err(ErrorCode::INCOMPLETE_CONFIG_NW_INFO_INPUT);
        }
        if c.outputs
            .keys()
            .any(|id| !c.target_networks.contains_key(id))
        {
            return Err(ErrorCode::INCOMPLETE_CONFIG_NW_INFO_OUTPUT);
        }
        if c.outputs.keys().any(|id| !c.steps.contains_key(id)) {
            return Err(ErrorCode::INCOMPLETE_CONFIG_STEPS);
        }
        if c.time_res.is_none() {
            return Err(ErrorCode::INCOMPLETE_CONFIG_TIME_RESOLUTION);
        }
        if c.inputs
            .keys()
            .chain(c.outputs.keys())
            .any(|id| !c.scopes.contains_key(id))
        {
            return Err(ErrorCode::INCOMPLETE_CONFIG_SCOPE);
        }
        Ok(())
    }

    /// Binds the input ports other than the control port (PREPARING: "prepare the transport").
    fn bind_input_ports(&mut self) -> Answer {
        let ports: Vec<u16> = self
            .config
            .source_networks
            .values()
            .map(|n| n.port)
            .collect();
        for port in ports {
            if port == self.local.port() || self.data_ports.contains(&port) {
                continue;
            }
            let addr = SocketAddr::new(self.local.ip(), port);
            let socket =
                UdpSocket::bind(addr).map_err(|_| ErrorCode::INVALID_NETWORK_INFORMATION)?;
            let handle = spawn_receiver(socket, self.tx.clone(), self.stop.clone())
                .map_err(|_| ErrorCode::INVALID_NETWORK_INFORMATION)?;
            self.receivers.push(handle);
            self.data_ports.push(port);
        }
        Ok(())
    }

    fn push_output_dat(&mut self, data_id: u16, initialization: bool) {
        let scope = self
            .config
            .scopes
            .get(&data_id)
            .copied()
            .unwrap_or(Scope::Initialization_Run_NonRealTime);
        let wanted = match scope {
            Scope::Initialization_Run_NonRealTime => true,
            Scope::Initialization => initialization,
            Scope::Run_NonRealTime => !initialization,
        };
        let Some(network) = self.config.target_networks.get(&data_id).copied() else {
            return;
        };
        let Some(output) = self.config.outputs.get_mut(&data_id) else {
            return;
        };
        if !wanted {
            return;
        }
        let values: Vec<f64> = output
            .positions
            .values()
            .map(|&index| self.model.output(index))
            .collect();
        let dat = Pdu::dat_f64(output.next_seq, data_id, &values);
        output.next_seq = output.next_seq.wrapping_add(1);
        let to = SocketAddr::new(IpAddr::V4(network.ip_address), network.port);
        self.outbox.push((dat.encode(), to));
    }

    fn safe_state(&mut self) {
        self.model.safe_state();
        self.stats().safe_state_calls += 1;
    }

    fn enter_error(&mut self, code: ErrorCode) {
        self.stats().last_error = code;
        self.clock = None;
        self.sync_at = None;
        self.set_state(StateId::ERROR_HANDLING);
        self.safe_state();
        self.schedule_done();
    }

    fn forget_master(&mut self, clear_replay: bool) {
        self.master = None;
        if clear_replay {
            self.replay = None;
        }
        self.config = Configuration::default();
        self.clock = None;
        self.sync_at = None;
        self.done_at = None;
        self.silent_error = false;
        if self.model_in_use {
            self.model_in_use = false;
        }
    }

    /// The slave has entered an intermediate state: leave it after [`SlaveSetup::transition`]
    /// (at once when that is zero).
    fn schedule_done(&mut self) {
        if !state::is_transient(self.state, self.op_mode) {
            return;
        }
        if self.setup.transition.is_zero() {
            self.done();
        } else {
            self.done_at = Some(Instant::now() + self.setup.transition);
        }
    }

    /// Sends what a finished intermediate state produced (its NTF_state_changed) and adds it
    /// to the answers of the last request, so that a retransmission of that request replays
    /// the whole sequence.
    fn flush_late(&mut self) {
        let sent = self.flush(true);
        if let Some(replay) = self.replay.as_mut() {
            replay.answers.extend(sent);
        }
    }

    /// Applies a PDU-caused transition.
    fn change(&mut self, verdict: Verdict) {
        if let Verdict::Change(target) = verdict {
            self.go(target);
        }
    }

    /// Applies the automatic transition out of a transient state, if any.
    fn done(&mut self) {
        if let Verdict::Change(target) = state::check(self.state, Event::Done, self.op_mode) {
            self.go(target);
        }
    }

    fn go(&mut self, target: Target) {
        let next = match target {
            Target::To(s) => s,
            Target::StepOrigin => self.step_origin,
        };
        self.set_state(next);
    }

    fn set_state(&mut self, state: StateId) {
        self.state = state;
        self.done_at = None;
        self.stats().state = state;
        self.send_to_master(Pdu::NtfStateChanged {
            sender: self.slave_id,
            state_id: state,
        });
    }

    fn ack(&mut self, seq: u16) {
        self.stats().acks += 1;
        self.send_to_master(Pdu::RspAck {
            resp_seq_id: seq,
            sender: self.slave_id,
        });
    }

    fn nack_to(&mut self, seq: u16, exp: u16, code: ErrorCode) {
        self.stats().nacks += 1;
        self.send_to_master(nack(seq, self.slave_id, exp, code));
    }

    fn send_to_master(&mut self, pdu: Pdu) {
        if let Some(master) = self.master {
            self.outbox.push((pdu.encode(), master));
        }
    }

    /// Sends the outbox; returns what was sent when `keep` (for the replay cache).
    fn flush(&mut self, keep: bool) -> Vec<(Vec<u8>, SocketAddr)> {
        let out = std::mem::take(&mut self.outbox);
        for (datagram, to) in &out {
            let _ = self.link.send_to(datagram, *to);
        }
        if keep { out } else { Vec::new() }
    }
}

fn nack(seq: u16, sender: u8, exp_seq_id: u16, error_code: ErrorCode) -> Pdu {
    Pdu::RspNack {
        resp_seq_id: seq,
        sender,
        exp_seq_id,
        error_code,
    }
}

fn stc_state_id(pdu: &Pdu) -> Option<StateId> {
    match pdu {
        Pdu::StcRegister { state_id, .. }
        | Pdu::StcDeregister { state_id, .. }
        | Pdu::StcPrepare { state_id, .. }
        | Pdu::StcConfigure { state_id, .. }
        | Pdu::StcInitialize { state_id, .. }
        | Pdu::StcRun { state_id, .. }
        | Pdu::StcDoStep { state_id, .. }
        | Pdu::StcSendOutputs { state_id, .. }
        | Pdu::StcStop { state_id, .. }
        | Pdu::StcReset { state_id, .. } => Some(*state_id),
        _ => None,
    }
}

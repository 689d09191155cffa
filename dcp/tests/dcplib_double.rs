//! Our master against a DCPLib-like slave (issue 10, item 1): a test double written apart from
//! `dcp::slave`, on a bare UDP socket, that behaves as DCPLib's `DcpManagerSlave` does where our
//! first master failed: every intermediate state (PREPARING, CONFIGURING, INITIALIZING,
//! SENDING_I, SYNCHRONIZING, COMPUTING, SENDING_D, STOPPING) lasts `DELAY` and is left with an
//! NTF_state_changed, a request that arrives meanwhile is NACKed
//! PROTOCOL_ERROR_PDU_NOT_ALLOWED_IN_THIS_STATE ("It is not allowed to receive STC_configure in
//! state PREPARING"), and the first NTF_state_changed it should send is lost.

use std::net::{SocketAddr, UdpSocket};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use dcp::pdu::f64_values;
use dcp::{DcpError, DcpMaster, ErrorCode, MasterConfig, Pdu, StateId, Uuid};

/// How long each intermediate state lasts: longer than the master's retry interval, so a lost
/// notification is only found by asking.
const DELAY: Duration = Duration::from_millis(30);

#[derive(Debug, Default)]
struct Log {
    /// Requests refused because they came while the slave was between states.
    not_allowed: Vec<String>,
    /// NTF_state_changed sent (the first one is dropped, not counted).
    notifications: Vec<StateId>,
    inf_state: usize,
    steps: usize,
}

struct Double {
    socket: UdpSocket,
    state: StateId,
    master: Option<SocketAddr>,
    /// When the current intermediate state ends, and the state it leads to.
    pending: Option<(Instant, StateId)>,
    step_origin: StateId,
    dropped_first: bool,
    input: f64,
    output: f64,
    out_seq: u16,
    log: Arc<Mutex<Log>>,
}

impl Double {
    fn notify(&mut self, state: StateId) {
        self.state = state;
        if !self.dropped_first {
            self.dropped_first = true;
            return;
        }
        self.log.lock().unwrap().notifications.push(state);
        let pdu = Pdu::NtfStateChanged {
            sender: 1,
            state_id: state,
        };
        self.send(&pdu);
    }

    fn send(&self, pdu: &Pdu) {
        if let Some(m) = self.master {
            self.socket.send_to(&pdu.encode(), m).unwrap();
        }
    }

    fn enter(&mut self, via: StateId, then: StateId) {
        self.notify(via);
        self.pending = Some((Instant::now() + DELAY, then));
    }

    fn on_time(&mut self) {
        if let Some((at, then)) = self.pending
            && Instant::now() >= at
        {
            self.pending = None;
            if then == StateId::COMPUTED {
                self.output += self.input;
                self.log.lock().unwrap().steps += 1;
            }
            self.notify(then);
        }
    }

    fn on_pdu(&mut self, pdu: Pdu, from: SocketAddr) {
        use StateId as S;
        if let Pdu::DatInputOutput { payload, .. } = &pdu {
            self.input = f64_values(payload, Some(1)).unwrap()[0];
            return;
        }
        let Some(seq) = pdu.seq_id() else {
            return;
        };
        if self.master.is_none() {
            self.master = Some(from);
        }
        let ack = Pdu::RspAck {
            resp_seq_id: seq,
            sender: 1,
        };
        if let Pdu::InfState { .. } = pdu {
            self.log.lock().unwrap().inf_state += 1;
            self.send(&Pdu::RspStateAck {
                resp_seq_id: seq,
                sender: 1,
                state_id: self.state,
            });
            return;
        }
        let allowed = allowed(&pdu, self.state);
        if !allowed {
            self.log.lock().unwrap().not_allowed.push(format!(
                "It is not allowed to receive {} in state {}",
                pdu.pdu_type(),
                self.state
            ));
            self.send(&Pdu::RspNack {
                resp_seq_id: seq,
                sender: 1,
                exp_seq_id: seq.wrapping_add(1),
                error_code: ErrorCode::PROTOCOL_ERROR_PDU_NOT_ALLOWED_IN_THIS_STATE,
            });
            return;
        }
        self.send(&ack);
        match pdu {
            Pdu::StcRegister { .. } => self.notify(S::CONFIGURATION),
            Pdu::StcPrepare { .. } => self.enter(S::PREPARING, S::PREPARED),
            Pdu::StcConfigure { .. } => self.enter(S::CONFIGURING, S::CONFIGURED),
            Pdu::StcInitialize { .. } => self.enter(S::INITIALIZING, S::INITIALIZED),
            Pdu::StcSendOutputs { .. } => {
                let (via, then) = if self.state == S::INITIALIZED {
                    (S::SENDING_I, S::CONFIGURED)
                } else {
                    (S::SENDING_D, self.step_origin)
                };
                self.notify(via);
                let dat = Pdu::dat_f64(self.out_seq, 1001, &[self.output]);
                self.out_seq = self.out_seq.wrapping_add(1);
                self.send(&dat);
                self.pending = Some((Instant::now() + DELAY, then));
            }
            Pdu::StcRun { .. } if self.state == S::CONFIGURED => {
                self.enter(S::SYNCHRONIZING, S::SYNCHRONIZED)
            }
            Pdu::StcRun { .. } => self.notify(S::RUNNING),
            Pdu::StcDoStep { .. } => {
                self.step_origin = self.state;
                self.enter(S::COMPUTING, S::COMPUTED);
            }
            Pdu::StcStop { .. } => self.enter(S::STOPPING, S::STOPPED),
            Pdu::StcDeregister { .. } => self.notify(S::ALIVE),
            _ => {}
        }
    }
}

/// Which PDUs DCPLib's slave accepts in which state.
fn allowed(pdu: &Pdu, state: StateId) -> bool {
    use StateId as S;
    match (pdu, state) {
        (Pdu::StcRegister { .. }, S::ALIVE) => true,
        (Pdu::StcPrepare { .. }, S::CONFIGURATION) => true,
        (Pdu::StcConfigure { .. }, S::PREPARED) => true,
        (Pdu::StcInitialize { .. }, S::CONFIGURED) => true,
        (Pdu::StcSendOutputs { .. }, S::INITIALIZED | S::COMPUTED) => true,
        (Pdu::StcRun { .. }, S::CONFIGURED | S::SYNCHRONIZED) => true,
        (Pdu::StcDoStep { .. }, S::SYNCHRONIZED | S::RUNNING) => true,
        (Pdu::StcStop { .. }, s) => s != S::STOPPED && s != S::CONFIGURATION,
        (Pdu::StcDeregister { .. }, S::STOPPED | S::CONFIGURATION) => true,
        (p, S::CONFIGURATION) => p.pdu_type().value() & 0xF0 == 0x20,
        _ => false,
    }
}

fn spawn_double() -> (SocketAddr, Arc<Mutex<Log>>, Arc<AtomicBool>, JoinHandle<()>) {
    let socket = UdpSocket::bind("127.0.0.1:0").unwrap();
    socket
        .set_read_timeout(Some(Duration::from_millis(1)))
        .unwrap();
    let address = socket.local_addr().unwrap();
    let log = Arc::new(Mutex::new(Log::default()));
    let stop = Arc::new(AtomicBool::new(false));
    let mut double = Double {
        socket,
        state: StateId::ALIVE,
        master: None,
        pending: None,
        step_origin: StateId::RUNNING,
        dropped_first: false,
        input: 0.0,
        output: 0.0,
        out_seq: 0,
        log: log.clone(),
    };
    let stopping = stop.clone();
    let thread = std::thread::spawn(move || {
        let mut buf = [0u8; 2048];
        while !stopping.load(Ordering::SeqCst) {
            if let Ok((n, from)) = double.socket.recv_from(&mut buf)
                && let Ok(pdu) = Pdu::decode(&buf[..n])
            {
                double.on_pdu(pdu, from);
            }
            double.on_time();
        }
    });
    (address, log, stop, thread)
}

#[test]
fn master_waits_for_every_announced_state_of_a_slow_slave_that_loses_a_notification() {
    let (address, log, stop, thread) = spawn_double();
    let mut config = MasterConfig::new(address, Uuid::from_seed(1), vec![1], vec![2]);
    config.retry_interval = Duration::from_millis(10);
    let mut master = DcpMaster::new(config).unwrap();
    let y0 = master.start(&[0.5]).unwrap();
    assert_eq!(y0, vec![0.0]);
    assert_eq!(master.state(), StateId::RUNNING);
    for k in 1..=5 {
        let y = master.do_step(&[k as f64]).unwrap();
        assert_eq!(y, vec![(1..=k).sum::<usize>() as f64], "step {k}");
    }
    master.shutdown().unwrap();
    stop.store(true, Ordering::SeqCst);
    thread.join().unwrap();
    let log = log.lock().unwrap();
    assert!(
        log.not_allowed.is_empty(),
        "requests sent while the slave was between states: {:?}",
        log.not_allowed
    );
    assert_eq!(log.steps, 5);
    // The first notification (CONFIGURATION) was lost; every later one came in, and the master
    // also asked with INF_state wherever a notification was slower than its retry interval.
    assert!(log.inf_state >= 1, "the master never asked INF_state");
    assert_eq!(log.notifications.last(), Some(&StateId::ALIVE));
    assert!(master.stats().state_polls >= 1);
}

#[test]
fn a_slave_stuck_between_states_is_a_timeout_naming_both_states() {
    let (address, _log, stop, thread) = spawn_double();
    let mut config = MasterConfig::new(address, Uuid::from_seed(1), vec![1], vec![2]);
    config.retry_interval = Duration::from_millis(5);
    // Shorter than one intermediate state of the double.
    config.timeout = DELAY / 3;
    let mut master = DcpMaster::new(config).unwrap();
    master.register().unwrap();
    master.send_configuration().unwrap();
    let err = master.prepare().unwrap_err();
    stop.store(true, Ordering::SeqCst);
    thread.join().unwrap();
    match &err {
        DcpError::Timeout { waiting_for, .. } => {
            assert!(waiting_for.contains("PREPARED"), "{err}");
            assert!(waiting_for.contains("last seen PREPARING"), "{err}");
        }
        other => panic!("{other}"),
    }
}

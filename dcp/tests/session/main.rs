//! Master ↔ slave sessions on 127.0.0.1 with ephemeral ports. Every wait is bounded.
//! Raw-socket checks of the slave (sequence ids, lengths, states): `raw.rs`.

use std::net::{SocketAddr, UdpSocket};
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use dcp::{
    AllowedMaster, DEFAULT_TRANSITION, DcpError, DcpMaster, DcpSlave, DcpSlaveDescription,
    ErrorCode, FaultConfig, MasterConfig, OpMode, Pdu, SlaveHandle, SlaveModel, SlaveSetup,
    StateId, Uuid, Variable,
};

mod raw;

const INPUTS: usize = 4;

/// Output j integrates input j % 4 with gain j / 4 + 1.
struct Integrator {
    u: [f64; INPUTS],
    y: Vec<f64>,
    safe_states: Arc<AtomicUsize>,
    fail_at_step: Option<u64>,
    steps: u64,
}

impl SlaveModel for Integrator {
    fn inputs(&self) -> usize {
        INPUTS
    }
    fn outputs(&self) -> usize {
        self.y.len()
    }
    fn set_input(&mut self, pos: usize, v: f64) -> Result<(), String> {
        if !v.is_finite() {
            return Err(format!("input {pos} is {v}"));
        }
        self.u[pos] = v;
        Ok(())
    }
    fn output(&self, pos: usize) -> f64 {
        self.y[pos]
    }
    fn do_step(&mut self, steps: u32, step_size_s: f64) -> Result<(), String> {
        self.steps += 1;
        if Some(self.steps) == self.fail_at_step {
            return Err("model failure (test)".into());
        }
        let dt = steps as f64 * step_size_s;
        for (j, y) in self.y.iter_mut().enumerate() {
            *y += (j / INPUTS + 1) as f64 * self.u[j % INPUTS] * dt;
        }
        Ok(())
    }
    fn safe_state(&mut self) {
        self.u = [0.0; INPUTS];
        self.safe_states.fetch_add(1, Ordering::SeqCst);
    }
}

struct Rig {
    slave: SlaveHandle<Integrator>,
    safe_states: Arc<AtomicUsize>,
    description: DcpSlaveDescription,
    uuid: Uuid,
}

fn setup(outputs: usize, seed: u64) -> SlaveSetup {
    SlaveSetup::new(
        "integrator",
        Uuid::from_seed(seed),
        (0..INPUTS)
            .map(|i| Variable::new(format!("valve[{}].u", i + 1), 1 + i as u64))
            .collect(),
        (0..outputs)
            .map(|j| Variable::new(format!("y[{}]", j + 1), 100 + j as u64))
            .collect(),
    )
}

fn spawn(setup: SlaveSetup, fail_at_step: Option<u64>) -> Rig {
    let safe_states = Arc::new(AtomicUsize::new(0));
    let model = Integrator {
        u: [0.0; INPUTS],
        y: vec![0.0; setup.outputs.len()],
        safe_states: safe_states.clone(),
        fail_at_step,
        steps: 0,
    };
    let uuid = setup.uuid;
    let slave = DcpSlave::bind(setup, model).unwrap();
    let description = slave.description();
    Rig {
        slave: slave.spawn().unwrap(),
        safe_states,
        description,
        uuid,
    }
}

/// The master configured from the slave's own `.dcpx`, by variable name.
/// A master of `rig` for `outputs` outputs, started with zero inputs.
fn started_master(rig: &Rig, outputs: usize) -> DcpMaster {
    let mut master = DcpMaster::new(master_config(rig, outputs)).unwrap();
    master.start(&[0.0; INPUTS]).unwrap();
    master
}

fn master_config(rig: &Rig, outputs: usize) -> MasterConfig {
    let xml = rig.description.to_xml().unwrap();
    let d = DcpSlaveDescription::from_xml(&xml).unwrap();
    let inputs = (0..INPUTS)
        .map(|i| d.value_reference(&format!("valve[{}].u", i + 1)).unwrap())
        .collect();
    let outs = (0..outputs)
        .map(|j| d.value_reference(&format!("y[{}]", j + 1)).unwrap())
        .collect();
    let mut c = MasterConfig::new(
        d.udp_control_address().unwrap(),
        d.slave_uuid().unwrap(),
        inputs,
        outs,
    );
    c.time_resolution = (1, 1000);
    c.steps = 10;
    c
}

fn input(k: usize, i: usize) -> f64 {
    (i as f64 + 1.0) * 0.5 + (k as f64 * 0.07).sin()
}

/// Runs `steps` NRT steps and checks every output against the integral computed here.
fn run_and_check(master: &mut DcpMaster, outputs: usize, steps: usize) -> Result<(), DcpError> {
    let dt = master.config().step_size_s();
    let mut expected = vec![0.0; outputs];
    for k in 0..steps {
        let u: Vec<f64> = (0..INPUTS).map(|i| input(k, i)).collect();
        let y = master.do_step(&u)?;
        for (j, e) in expected.iter_mut().enumerate() {
            *e += (j / INPUTS + 1) as f64 * u[j % INPUTS] * dt;
        }
        assert_eq!(y.len(), outputs);
        for j in 0..outputs {
            assert!(
                (y[j] - expected[j]).abs() < 1e-12,
                "step {k} output {j}: {} != {}",
                y[j],
                expected[j]
            );
        }
    }
    Ok(())
}

#[test]
fn nrt_session_100_steps_of_an_integrator() {
    let outputs = 6;
    let rig = spawn(setup(outputs, 1), None);
    let mut master = DcpMaster::new(master_config(&rig, outputs)).unwrap();
    let initial = master.start(&[0.0; INPUTS]).unwrap();
    assert_eq!(initial, vec![0.0; outputs]);
    assert_eq!(master.state(), StateId::RUNNING);
    assert_eq!(rig.slave.state(), StateId::RUNNING);
    run_and_check(&mut master, outputs, 100).unwrap();
    assert_eq!(master.query_state().unwrap(), StateId::RUNNING);
    master.shutdown().unwrap();
    assert_eq!(master.state(), StateId::ALIVE);
    let stats = rig.slave.stats();
    assert_eq!(stats.state, StateId::ALIVE);
    assert_eq!(stats.steps, 100);
    assert_eq!(stats.nacks, 0);
    assert_eq!(stats.replayed, 0);
    assert!(
        rig.safe_states.load(Ordering::SeqCst) >= 1,
        "STC_stop calls safe_state"
    );
    assert_eq!(master.stats().retransmissions, 0);
    assert_eq!(master.stats().steps, 100);
    // The slave is free again: a second session on the same slave.
    let mut again = started_master(&rig, outputs);
    again.do_step(&[1.0; INPUTS]).unwrap();
    again.shutdown().unwrap();
}

#[test]
fn srt_session_runs_on_the_slave_clock_and_reports_lateness() {
    let outputs = 4;
    let rig = spawn(setup(outputs, 2), None);
    let mut config = master_config(&rig, outputs);
    config.op_mode = OpMode::SRT;
    let mut master = DcpMaster::new(config).unwrap();
    master.start(&[0.0; INPUTS]).unwrap();
    let started = Instant::now();
    let mut last_seq = None;
    let mut received = 0;
    while started.elapsed() < Duration::from_millis(600) {
        master.send_inputs(&[1.0, 2.0, 3.0, 4.0]).unwrap();
        if let Some(out) = master.receive_outputs(Duration::from_millis(10)).unwrap() {
            if let Some(last) = last_seq {
                assert!(
                    out.seq_id.wrapping_sub(last) as i16 > 0,
                    "outputs never go back in time"
                );
            }
            last_seq = Some(out.seq_id);
            received += 1;
        }
    }
    master.stop().unwrap();
    master.deregister().unwrap();
    let stats = rig.slave.stats();
    eprintln!(
        "SRT 10 ms: {} ticks, {} late (>1 ms), {} skipped, mean lateness {:?}, max {:?}; master received {received}, missed {}",
        stats.srt_ticks,
        stats.srt_late_ticks,
        stats.srt_skipped_ticks,
        stats.srt_mean_lateness(),
        stats.srt_max_lateness,
        master.stats().missed_outputs
    );
    // 600 ms at 10 ms; generous bounds for a loaded 2-core machine.
    assert!((20..=70).contains(&stats.srt_ticks), "{stats:?}");
    assert!(received >= 10, "{received}");
    assert!(stats.srt_max_lateness >= stats.srt_mean_lateness());
    assert_eq!(stats.state, StateId::ALIVE);
}

#[test]
fn do_step_is_refused_in_srt() {
    let rig = spawn(setup(4, 3), None);
    let mut config = master_config(&rig, 4);
    config.op_mode = OpMode::SRT;
    let mut master = DcpMaster::new(config).unwrap();
    master.start(&[0.0; INPUTS]).unwrap();
    let rsp = master
        .request(|seq| Pdu::StcDoStep {
            pdu_seq_id: seq,
            receiver: 1,
            state_id: StateId::RUNNING,
            steps: 1,
        })
        .unwrap();
    assert!(
        matches!(
            rsp,
            Pdu::RspNack {
                error_code: ErrorCode::NOT_SUPPORTED_PDU,
                ..
            }
        ),
        "{rsp:?}"
    );
    master.shutdown().unwrap();
}

#[test]
fn slave_killed_mid_run_gives_a_timeout_within_the_bound() {
    let rig = spawn(setup(4, 4), None);
    let mut config = master_config(&rig, 4);
    config.timeout = Duration::from_millis(300);
    let mut master = DcpMaster::new(config).unwrap();
    master.start(&[0.0; INPUTS]).unwrap();
    run_and_check(&mut master, 4, 10).unwrap();
    drop(rig); // the slave process "dies": its socket closes
    let t0 = Instant::now();
    let err = master.do_step(&[1.0; INPUTS]).unwrap_err();
    let took = t0.elapsed();
    match &err {
        DcpError::Timeout { waiting_for, after } => {
            assert!(waiting_for.contains("STC_do_step"), "{waiting_for}");
            assert!(*after >= Duration::from_millis(300));
        }
        other => panic!("expected Timeout, got {other}"),
    }
    assert!(took < Duration::from_millis(600), "{took:?}");
    eprintln!("{err}");
}

#[test]
fn five_percent_loss_and_reordering_are_repaired_never_stale() {
    for seed in [77, 1, 2, 3] {
        lossy_session(seed);
    }
}

fn lossy_session(seed: u64) {
    let outputs = 4;
    let faults = |seed| FaultConfig {
        seed,
        drop: 0.05,
        delay: 0.05,
        max_delay: Duration::from_millis(5),
        duplicate: 0.02,
    };
    let mut s = setup(outputs, 5 + seed);
    s.faults = faults(seed);
    let rig = spawn(s, None);
    let mut config = master_config(&rig, outputs);
    config.faults = faults(seed + 1000);
    config.timeout = Duration::from_secs(3);
    config.retry_interval = Duration::from_millis(15);
    let mut master = DcpMaster::new(config).unwrap();
    let outcome = master
        .start(&[0.0; INPUTS])
        .and_then(|_| run_and_check(&mut master, outputs, 100));
    // run_and_check asserts every value: a stale output would fail the test, not pass silently.
    match outcome {
        Ok(()) => {}
        Err(e @ (DcpError::Timeout { .. } | DcpError::Nack { .. })) => {
            panic!("seed {seed}: clean failure, but retries should repair 5 %: {e}")
        }
        Err(e) => panic!("seed {seed}: {e}"),
    }
    let _ = master.shutdown();
    let m = master.stats();
    let mf = master.fault_counts();
    let s = rig.slave.stats();
    eprintln!("seed {seed}: master {m:?}\n  master faults {mf:?}\n  slave {s:?}");
    assert!(mf.dropped > 0 && mf.delayed > 0);
    assert!(
        m.retransmissions > 0,
        "losses were repaired by retransmission"
    );
    assert!(s.replayed > 0 || s.missing_inputs > 0);
    assert_eq!(s.steps, 100, "no step executed twice");
}

/// Regression: the DAT sent for STC_initialize must not count as the inputs of the first step
/// (a lost step DAT would otherwise be computed silently with the initialization inputs).
#[test]
fn do_step_without_its_inputs_is_refused() {
    let rig = spawn(setup(4, 13), None);
    let mut master = DcpMaster::new(master_config(&rig, 4)).unwrap();
    master.start(&[0.0; INPUTS]).unwrap();
    let rsp = master
        .request(|seq| Pdu::StcDoStep {
            pdu_seq_id: seq,
            receiver: 1,
            state_id: StateId::RUNNING,
            steps: 10,
        })
        .unwrap();
    assert!(
        matches!(
            rsp,
            Pdu::RspNack {
                error_code: ErrorCode::PROTOCOL_ERROR_GENERIC,
                ..
            }
        ),
        "{rsp:?}"
    );
    assert_eq!(rig.slave.stats().missing_inputs, 1);
    assert_eq!(rig.slave.stats().steps, 0);
    master.do_step(&[1.0; INPUTS]).unwrap();
    master.shutdown().unwrap();
}

#[test]
fn foreign_datagrams_are_ignored_and_counted() {
    let outputs = 4;
    let rig = spawn(setup(outputs, 6), None);
    let mut master = started_master(&rig, outputs);
    let intruder = UdpSocket::bind("127.0.0.1:0").unwrap();
    intruder
        .set_read_timeout(Some(Duration::from_millis(50)))
        .unwrap();
    let slave_addr = rig.slave.local_addr();
    let seq = master.next_seq_id();
    let hostile = [
        Pdu::StcStop {
            pdu_seq_id: seq,
            receiver: 1,
            state_id: StateId::RUNNING,
        },
        Pdu::InfState {
            pdu_seq_id: seq,
            receiver: 1,
        },
        Pdu::dat_f64(1000, 1, &[9.0; INPUTS]),
    ];
    for pdu in &hostile {
        intruder.send_to(&pdu.encode(), slave_addr).unwrap();
    }
    let mut buf = [0u8; 64];
    assert!(
        intruder.recv_from(&mut buf).is_err(),
        "the slave never answers a foreign address"
    );
    run_and_check(&mut master, outputs, 20).unwrap();
    let stats = rig.slave.stats();
    assert_eq!(stats.ignored_foreign, 3);
    assert_eq!(stats.state, StateId::RUNNING);
    master.shutdown().unwrap();
}

#[test]
fn watchdog_puts_the_model_in_its_safe_state_when_the_master_falls_silent() {
    let outputs = 4;
    let mut s = setup(outputs, 7);
    s.watchdog = Some(Duration::from_millis(200));
    let rig = spawn(s, None);
    let mut master = started_master(&rig, outputs);
    run_and_check(&mut master, outputs, 5).unwrap();
    let before = rig.safe_states.load(Ordering::SeqCst);
    let silent_since = Instant::now();
    let tripped_after = loop {
        if rig.safe_states.load(Ordering::SeqCst) > before {
            break silent_since.elapsed();
        }
        assert!(
            silent_since.elapsed() < Duration::from_secs(2),
            "watchdog never fired"
        );
        std::thread::sleep(Duration::from_millis(5));
    };
    eprintln!("watchdog fired after {tripped_after:?} (timeout 200 ms)");
    assert!(
        tripped_after >= Duration::from_millis(190),
        "{tripped_after:?}"
    );
    assert!(
        tripped_after < Duration::from_millis(400),
        "{tripped_after:?}"
    );
    // ERROR_HANDLING lasts one transition time.
    std::thread::sleep(DEFAULT_TRANSITION * 5);
    let stats = rig.slave.stats();
    assert_eq!(stats.state, StateId::ERROR_RESOLVED);
    assert_eq!(stats.watchdog_trips, 1);
    assert_eq!(stats.last_error, ErrorCode::PROTOCOL_ERROR_HEARTBEAT_MISSED);
    // The master comes back: its next step tells it why the slave refuses.
    match master.do_step(&[1.0; INPUTS]) {
        Err(DcpError::SlaveFailed { state, error_code }) => {
            assert_eq!(state, StateId::ERROR_RESOLVED);
            assert_eq!(error_code, ErrorCode::PROTOCOL_ERROR_HEARTBEAT_MISSED);
        }
        other => panic!("{other:?}"),
    }
    master.reset().unwrap();
    assert_eq!(rig.slave.state(), StateId::CONFIGURATION);
    master.deregister().unwrap();
}

#[test]
fn heartbeat_keeps_the_watchdog_quiet() {
    let mut s = setup(4, 8);
    s.watchdog = Some(Duration::from_millis(150));
    let rig = spawn(s, None);
    let mut master = DcpMaster::new(master_config(&rig, 4)).unwrap();
    master.start(&[0.0; INPUTS]).unwrap();
    for _ in 0..8 {
        std::thread::sleep(Duration::from_millis(50));
        assert_eq!(master.heartbeat().unwrap(), StateId::RUNNING);
    }
    assert_eq!(rig.slave.stats().watchdog_trips, 0);
    master.shutdown().unwrap();
}

#[test]
fn model_failure_moves_the_slave_to_its_error_state() {
    let rig = spawn(setup(4, 9), Some(3));
    let mut master = DcpMaster::new(master_config(&rig, 4)).unwrap();
    master.start(&[0.0; INPUTS]).unwrap();
    master.do_step(&[1.0; INPUTS]).unwrap();
    master.do_step(&[1.0; INPUTS]).unwrap();
    let err = master.do_step(&[1.0; INPUTS]).unwrap_err();
    assert!(
        matches!(
            err,
            DcpError::SlaveFailed {
                state: StateId::ERROR_RESOLVED,
                ..
            }
        ),
        "{err}"
    );
    assert!(rig.safe_states.load(Ordering::SeqCst) >= 1);
    master.deregister().unwrap();
    assert_eq!(rig.slave.state(), StateId::ALIVE);
}

#[test]
fn inputs_on_a_separate_port() {
    let port = {
        let probe = UdpSocket::bind("127.0.0.1:0").unwrap();
        probe.local_addr().unwrap().port()
    };
    let mut s = setup(4, 10);
    s.extra_input_ports = vec![port];
    let rig = spawn(s, None);
    let mut config = master_config(&rig, 4);
    config.slave_input_port = Some(port);
    let mut master = DcpMaster::new(config).unwrap();
    master.start(&[0.0; INPUTS]).unwrap();
    run_and_check(&mut master, 4, 10).unwrap();
    master.shutdown().unwrap();
}

#[test]
fn master_refuses_calls_out_of_order() {
    let rig = spawn(setup(4, 12), None);
    let mut master = DcpMaster::new(master_config(&rig, 4)).unwrap();
    assert!(matches!(
        master.do_step(&[0.0; INPUTS]),
        Err(DcpError::WrongState { .. })
    ));
    master.register().unwrap();
    assert!(matches!(
        master.configure(),
        Err(DcpError::WrongState { .. })
    ));
    // STC_prepare without configuration: the slave names what is missing.
    match master.prepare() {
        Err(DcpError::Nack {
            error_code: ErrorCode::INCOMPLETE_CONFIG_TIME_RESOLUTION,
            ..
        }) => {}
        other => panic!("{other:?}"),
    }
    master.send_configuration().unwrap();
    master.prepare().unwrap();
    master.configure().unwrap();
    assert!(matches!(
        master.initialize(&[0.0; 3]),
        Err(DcpError::Config(_))
    ));
    master.initialize(&[0.0; INPUTS]).unwrap();
    master.run(0).unwrap();
    master.do_step(&[0.0; INPUTS]).unwrap();
    master.stop().unwrap();
    master.reset().unwrap();
    assert_eq!(rig.slave.state(), StateId::CONFIGURATION);
    // After STC_reset the sequence ids keep counting on both sides.
    master.send_configuration().unwrap();
    master.prepare().unwrap();
    master.stop().unwrap();
    master.deregister().unwrap();
}

/// Issue 10, item 2: a master that vanished in STOPPED (or ERROR_RESOLVED, after a model
/// failure) locked the slave for good, and the next master was told nothing and timed out.
/// Now the next master is told the slave is taken, and the watchdog releases the slave after
/// twice its interval whatever the state.
#[test]
fn a_master_vanishing_in_stopped_or_error_resolved_releases_the_slave() {
    for (seed, fail_at_step) in [(21, None), (22, Some(2))] {
        let watchdog = Duration::from_millis(100);
        let mut s = setup(4, seed);
        s.watchdog = Some(watchdog);
        let rig = spawn(s, fail_at_step);
        {
            let mut gone = DcpMaster::new(master_config(&rig, 4)).unwrap();
            gone.start(&[0.0; INPUTS]).unwrap();
            match fail_at_step {
                None => gone.stop().unwrap(),
                Some(_) => {
                    gone.do_step(&[1.0; INPUTS]).unwrap();
                    let err = gone.do_step(&[1.0; INPUTS]).unwrap_err();
                    assert!(matches!(err, DcpError::SlaveFailed { .. }), "{err}");
                }
            }
        }
        let expected = if fail_at_step.is_some() {
            StateId::ERROR_RESOLVED
        } else {
            StateId::STOPPED
        };
        assert_eq!(rig.slave.state(), expected);
        let mut next = DcpMaster::new(master_config(&rig, 4)).unwrap();
        match next.register() {
            Err(DcpError::SlaveBusy { error_code, .. }) => assert_eq!(
                error_code,
                ErrorCode::PROTOCOL_ERROR_PDU_NOT_ALLOWED_IN_THIS_STATE
            ),
            other => panic!("{expected}: {other:?}"),
        }
        let since = Instant::now();
        let mut next = loop {
            let mut m = DcpMaster::new(master_config(&rig, 4)).unwrap();
            match m.register() {
                Ok(()) => break m,
                Err(DcpError::SlaveBusy { .. }) => {}
                Err(e) => panic!("{e}"),
            }
            assert!(since.elapsed() < 10 * watchdog, "never released");
            std::thread::sleep(Duration::from_millis(10));
        };
        assert_eq!(rig.slave.stats().masters_released, 1);
        next.send_configuration().unwrap();
        next.prepare().unwrap();
        next.configure().unwrap();
        next.initialize(&[0.0; INPUTS]).unwrap();
        next.run(0).unwrap();
        next.do_step(&[1.0; INPUTS]).unwrap();
        next.shutdown().unwrap();
        assert_eq!(rig.slave.state(), StateId::ALIVE);
    }
}

#[test]
fn allow_limits_the_slave_to_one_master_address() {
    let mut s = setup(4, 23);
    // Only this (unused) port of localhost may talk to the slave.
    s.allow = Some(AllowedMaster::Socket("127.0.0.1:9".parse().unwrap()));
    let rig = spawn(s, None);
    let mut config = master_config(&rig, 4);
    config.timeout = Duration::from_millis(100);
    let mut stranger = DcpMaster::new(config).unwrap();
    // Told that it is refused (issue 20 finding 17), not left to time out.
    assert!(matches!(
        stranger.register(),
        Err(DcpError::NotAllowed { .. })
    ));
    assert!(rig.slave.stats().not_allowed >= 1);
    assert_eq!(
        rig.slave.stats().last_not_allowed,
        Some(stranger.local_addr())
    );
    assert_eq!(rig.slave.state(), StateId::ALIVE);

    let mut s = setup(4, 24);
    s.allow = AllowedMaster::parse("127.0.0.1");
    let rig = spawn(s, None);
    let mut master = DcpMaster::new(master_config(&rig, 4)).unwrap();
    master.start(&[0.0; INPUTS]).unwrap();
    run_and_check(&mut master, 4, 3).unwrap();
    master.shutdown().unwrap();
    assert_eq!(rig.slave.stats().not_allowed, 0);
}

/// The slave is DCPLib's: an intermediate state lasts its transition time, is announced, and a
/// request that comes meanwhile is refused.
#[test]
fn intermediate_states_last_their_transition_time_and_refuse_requests() {
    let mut s = setup(4, 25);
    s.transition = Duration::from_millis(150);
    let rig = spawn(s, None);
    let mut master = DcpMaster::new(master_config(&rig, 4)).unwrap();
    master.register().unwrap();
    master.send_configuration().unwrap();
    let prepare = master.request(|seq| Pdu::StcPrepare {
        pdu_seq_id: seq,
        receiver: 1,
        state_id: StateId::CONFIGURATION,
    });
    assert!(matches!(prepare, Ok(Pdu::RspAck { .. })), "{prepare:?}");
    assert_eq!(rig.slave.state(), StateId::PREPARING);
    let configure = master.request(|seq| Pdu::StcConfigure {
        pdu_seq_id: seq,
        receiver: 1,
        state_id: StateId::PREPARED,
    });
    match configure {
        Ok(Pdu::RspNack { error_code, .. }) => assert_eq!(
            error_code,
            ErrorCode::PROTOCOL_ERROR_PDU_NOT_ALLOWED_IN_THIS_STATE
        ),
        other => panic!("{other:?}"),
    }
    let since = Instant::now();
    while rig.slave.state() == StateId::PREPARING {
        assert!(since.elapsed() < Duration::from_secs(1));
        std::thread::sleep(Duration::from_millis(5));
    }
    assert!(since.elapsed() >= Duration::from_millis(100));
    assert_eq!(rig.slave.state(), StateId::PREPARED);
}

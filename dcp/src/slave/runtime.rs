//! The slave's thread: the loop over datagrams and timers, registration, DAT inputs and
//! outputs, and the state changes with their answers. Control requests: [`super::request`].

use std::collections::BTreeMap;
use std::net::{IpAddr, SocketAddr, UdpSocket};
use std::sync::MutexGuard;
use std::sync::atomic::Ordering;
use std::sync::mpsc::RecvTimeoutError;
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

use super::{
    Answer, Configuration, Incoming, Replay, Runtime, SlaveModel, SlaveStats, SrtClock, lock,
    spawn_receiver,
};
use crate::pdu::{Pdu, f64_values};
use crate::state::{self, Event, Target, Verdict};
use crate::types::{ErrorCode, OpMode, PduType, Scope, StateId};

impl<M: SlaveModel> Runtime<M> {
    pub(super) fn run(mut self) -> M {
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

    pub(super) fn stats(&self) -> MutexGuard<'_, SlaveStats> {
        lock(&self.shared)
    }

    pub(super) fn next_wait(&self) -> Duration {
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

    pub(super) fn on_time(&mut self) {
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

    pub(super) fn srt_tick(&mut self, now: Instant) {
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

    pub(super) fn on_datagram(&mut self, Incoming { bytes, from }: Incoming) {
        if let Some(allow) = self.setup.allow
            && !allow.admits(from)
        {
            self.stats().not_allowed += 1;
            self.stats().last_not_allowed = Some(from);
            // A master that registers is told it is refused, not left to time out asking
            // whether the rig runs (issue 20 finding 17); nothing else is answered.
            self.refuse_register(&bytes, from, ErrorCode::PROTOCOL_ERROR_GENERIC);
            return;
        }
        if let Some(master) = self.master {
            if from != master {
                self.stats().ignored_foreign += 1;
                self.refuse_register(
                    &bytes,
                    from,
                    ErrorCode::PROTOCOL_ERROR_PDU_NOT_ALLOWED_IN_THIS_STATE,
                );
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
            // A retransmission of the request we last answered: its answers were lost.
            if !self.replay_if(|r| r.seq == seq && r.request == bytes) {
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

    /// Sends the answers of the last request again when `matches` it; whether it did.
    pub(super) fn replay_if(&mut self, matches: impl Fn(&Replay) -> bool) -> bool {
        let Some(replay) = self.replay.as_ref().filter(|r| matches(r)) else {
            return false;
        };
        for (datagram, to) in replay.answers.clone() {
            let _ = self.link.send_to(&datagram, to);
        }
        self.stats().replayed += 1;
        true
    }

    /// Another master tries to register while this one holds the slave: tell it so (NACK
    /// PDU_NOT_ALLOWED_IN_THIS_STATE, `sender` = its `receiver`) rather than leave it to time
    /// out and guess that the slave is not running. Nothing else is answered to strangers.
    pub(super) fn refuse_register(&mut self, bytes: &[u8], from: SocketAddr, code: ErrorCode) {
        if bytes.len() != 24 || bytes[0] != PduType::STC_register.value() {
            return;
        }
        let seq = u16::from_le_bytes([bytes[1], bytes[2]]);
        let answer = nack(seq, bytes[3], seq.wrapping_add(1), code);
        self.stats().nacks += 1;
        let _ = self.link.send_to(&answer.encode(), from);
    }

    /// ALIVE: only STC_register (and INF_state) make sense; answers go to the sender.
    pub(super) fn on_unregistered(
        &mut self,
        pdu_type: PduType,
        bytes: &[u8],
        seq: u16,
        receiver: u8,
        from: SocketAddr,
    ) {
        if self.replay_if(|r| r.request == bytes && r.answers.iter().all(|a| a.1 == from)) {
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

    pub(super) fn register(&mut self, bytes: &[u8], from: SocketAddr) -> Answer {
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

    pub(super) fn on_data(&mut self, pdu_type: PduType, bytes: &[u8]) {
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

    pub(super) fn step_size_s(&self) -> f64 {
        let (n, d) = self.config.time_res.unwrap_or(self.setup.time_resolution);
        n as f64 / d as f64
    }

    pub(super) fn start_instant(&self, start_time: i64) -> Result<Instant, ErrorCode> {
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

    pub(super) fn start_clock(&mut self, start: Instant) {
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

    pub(super) fn check_complete(&self) -> Answer {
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
    pub(super) fn bind_input_ports(&mut self) -> Answer {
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

    pub(super) fn push_output_dat(&mut self, data_id: u16, initialization: bool) {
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

    pub(super) fn safe_state(&mut self) {
        self.model.safe_state();
        self.stats().safe_state_calls += 1;
    }

    pub(super) fn enter_error(&mut self, code: ErrorCode) {
        self.stats().last_error = code;
        self.clock = None;
        self.sync_at = None;
        self.set_state(StateId::ERROR_HANDLING);
        self.safe_state();
        self.schedule_done();
    }

    pub(super) fn forget_master(&mut self, clear_replay: bool) {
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
    pub(super) fn schedule_done(&mut self) {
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
    pub(super) fn flush_late(&mut self) {
        let sent = self.flush(true);
        if let Some(replay) = self.replay.as_mut() {
            replay.answers.extend(sent);
        }
    }

    /// Applies a PDU-caused transition.
    pub(super) fn change(&mut self, verdict: Verdict) {
        if let Verdict::Change(target) = verdict {
            self.go(target);
        }
    }

    /// Applies the automatic transition out of a transient state, if any.
    pub(super) fn done(&mut self) {
        if let Verdict::Change(target) = state::check(self.state, Event::Done, self.op_mode) {
            self.go(target);
        }
    }

    pub(super) fn go(&mut self, target: Target) {
        let next = match target {
            Target::To(s) => s,
            Target::StepOrigin => self.step_origin,
        };
        self.set_state(next);
    }

    pub(super) fn set_state(&mut self, state: StateId) {
        self.state = state;
        self.done_at = None;
        self.stats().state = state;
        self.send_to_master(Pdu::NtfStateChanged {
            sender: self.slave_id,
            state_id: state,
        });
    }

    pub(super) fn ack(&mut self, seq: u16) {
        self.stats().acks += 1;
        self.send_to_master(Pdu::RspAck {
            resp_seq_id: seq,
            sender: self.slave_id,
        });
    }

    pub(super) fn nack_to(&mut self, seq: u16, exp: u16, code: ErrorCode) {
        self.stats().nacks += 1;
        self.send_to_master(nack(seq, self.slave_id, exp, code));
    }

    pub(super) fn send_to_master(&mut self, pdu: Pdu) {
        if let Some(master) = self.master {
            self.outbox.push((pdu.encode(), master));
        }
    }

    /// Sends the outbox; returns what was sent when `keep` (for the replay cache).
    pub(super) fn flush(&mut self, keep: bool) -> Vec<(Vec<u8>, SocketAddr)> {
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

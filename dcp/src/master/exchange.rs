//! The master's request/response machinery: sending a control PDU and waiting for its RSP
//! with retransmission, following the slave through its transient states, and the DAT link;
//! with them the INF queries and [`DcpMaster::request`].

use std::net::SocketAddr;
use std::time::{Duration, Instant};

use super::{DcpMaster, Outputs};
use crate::error::DcpError;
use crate::pdu::{Pdu, f64_values};
use crate::state;
use crate::types::{ErrorCode, OpMode, PduType, StateId};

impl DcpMaster {
    /// INF_state: asks the slave its state (also serves as heartbeat for the slave's
    /// watchdog while the master has nothing else to send).
    pub fn query_state(&mut self) -> Result<StateId, DcpError> {
        match self.inquire(|pdu_seq_id, receiver| Pdu::InfState {
            pdu_seq_id,
            receiver,
        })? {
            Pdu::RspStateAck { state_id, .. } => {
                self.state = state_id;
                Ok(state_id)
            }
            other => Err(self.unexpected(PduType::INF_state, other)),
        }
    }

    /// Alias of [`DcpMaster::query_state`] for keeping the slave's watchdog fed.
    pub fn heartbeat(&mut self) -> Result<StateId, DcpError> {
        self.query_state()
    }

    /// INF_error: the error code of a slave in ERROR_HANDLING or ERROR_RESOLVED.
    pub fn query_error(&mut self) -> Result<ErrorCode, DcpError> {
        match self.inquire(|pdu_seq_id, receiver| Pdu::InfError {
            pdu_seq_id,
            receiver,
        })? {
            Pdu::RspErrorAck { error_code, .. } => Ok(error_code),
            other => Err(self.unexpected(PduType::INF_error, other)),
        }
    }

    /// Sends the INF request built from the next sequence id and the slave id; its RSP.
    fn inquire(&mut self, build: impl FnOnce(u16, u8) -> Pdu) -> Result<Pdu, DcpError> {
        let id = self.config.slave_id;
        self.request(|seq| build(seq, id))
    }

    /// Sends any control PDU built from the next sequence id and returns the slave's RSP
    /// (RSP_ack, RSP_nack, RSP_state_ack, …) without interpreting it. For tests and tools.
    pub fn request(&mut self, build: impl FnOnce(u16) -> Pdu) -> Result<Pdu, DcpError> {
        let seq = self.next_seq;
        let pdu = build(seq);
        self.next_seq = self.next_seq.wrapping_add(1);
        let (rsp, _) = self.exchange(&pdu, None, false)?;
        Ok(rsp)
    }

    pub(super) fn reset_data_counters(&mut self) {
        self.input_seq = 0;
        self.expected_output_seq = 0;
        self.pending_output = None;
    }

    pub(super) fn expect_state(
        &self,
        operation: &'static str,
        allowed: &[StateId],
    ) -> Result<(), DcpError> {
        check_state(self.state, allowed).map_err(|_| DcpError::WrongState {
            operation,
            expected: allowed
                .iter()
                .map(|s| s.name())
                .collect::<Vec<_>>()
                .join(" or "),
            actual: self.state,
        })
    }

    pub(super) fn input_dat(&mut self, inputs: &[f64]) -> Result<Option<Vec<u8>>, DcpError> {
        if inputs.len() != self.config.inputs.len() {
            return Err(DcpError::Config(format!(
                "{} input values given, {} inputs configured",
                inputs.len(),
                self.config.inputs.len()
            )));
        }
        if inputs.is_empty() {
            return Ok(None);
        }
        let dat = Pdu::dat_f64(self.input_seq, self.config.input_data_id, inputs).encode();
        self.input_seq = self.input_seq.wrapping_add(1);
        Ok(Some(dat))
    }

    /// Where input DATs go: the port named in CFG_source_network_information.
    pub(super) fn input_address(&self) -> SocketAddr {
        SocketAddr::new(
            self.config.slave.ip(),
            self.config
                .slave_input_port
                .unwrap_or(self.config.slave.port()),
        )
    }

    pub(super) fn send_input(&mut self, bytes: &[u8]) -> Result<(), DcpError> {
        let to = self.input_address();
        retry_interrupted(|| self.link.send_to(bytes, to))
            .map_err(|e| DcpError::io(format!("sending inputs to slave {to}"), e))
    }

    pub(super) fn send(&mut self, bytes: &[u8]) -> Result<(), DcpError> {
        let to = self.config.slave;
        retry_interrupted(|| self.link.send_to(bytes, to))
            .map_err(|e| DcpError::io(format!("sending to slave {to}"), e))
    }

    /// A CFG request that must be acknowledged (no state change).
    pub(super) fn accepted(&mut self, build: impl Fn(u16) -> Pdu) -> Result<(), DcpError> {
        let state = self.state;
        self.change_state(Transition::direct(state, state), None, false, build)
            .map(drop)
    }

    /// STC_send_outputs and the output DAT it brings.
    pub(super) fn send_outputs(&mut self, transition: Transition) -> Result<Vec<f64>, DcpError> {
        let id = self.config.slave_id;
        let from = transition.from;
        let want = !self.config.outputs.is_empty();
        let outputs = self.change_state(transition, None, want, |seq| Pdu::StcSendOutputs {
            pdu_seq_id: seq,
            receiver: id,
            state_id: from,
        })?;
        Ok(outputs.map(|o| o.values).unwrap_or_default())
    }

    /// Sends a request that moves the slave from `transition.from` (after `inputs`, the DAT it
    /// consumes, if any) until it is acknowledged, then waits for `transition.to`.
    ///
    /// NACKs by their code: PROTOCOL_ERROR_GENERIC with inputs (they had not arrived): the DAT
    /// and a new request again. PDU_NOT_ALLOWED_IN_THIS_STATE, INVALID_STATE_ID or
    /// STATE_TRANSITION_IN_PROGRESS: ask the state; a slave in an error state is
    /// [`DcpError::SlaveFailed`]; one still between states is waited for, then the request is
    /// sent again; any other state is [`DcpError::RefusedInState`]. INVALID_SEQUENCE_ID: continue
    /// from the slave's `exp_seq_id`. Anything else: [`DcpError::Nack`]. All within one timeout.
    pub(super) fn change_state(
        &mut self,
        transition: Transition,
        inputs: Option<&[u8]>,
        want_output: bool,
        build: impl Fn(u16) -> Pdu,
    ) -> Result<Option<Outputs>, DcpError> {
        let deadline = Instant::now() + self.config.timeout;
        let outputs = loop {
            if let Some(dat) = inputs {
                self.send_input(dat)?;
            }
            let seq = self.next_seq;
            let pdu = build(seq);
            let kind = pdu.pdu_type();
            self.next_seq = self.next_seq.wrapping_add(1);
            self.notified.clear();
            let (rsp, outputs) = self.exchange(&pdu, inputs, want_output)?;
            let (error_code, exp_seq_id) = match rsp {
                Pdu::RspAck { .. } => break outputs,
                Pdu::RspNack {
                    error_code,
                    exp_seq_id,
                    ..
                } => (error_code, exp_seq_id),
                other => return Err(self.unexpected(kind, other)),
            };
            let in_time = Instant::now() < deadline;
            match error_code {
                ErrorCode::PROTOCOL_ERROR_GENERIC if inputs.is_some() && in_time => {
                    self.stats.inputs_resent += 1;
                }
                ErrorCode::INVALID_SEQUENCE_ID if in_time && exp_seq_id != seq => {
                    self.next_seq = exp_seq_id;
                }
                ErrorCode::PROTOCOL_ERROR_PDU_NOT_ALLOWED_IN_THIS_STATE
                | ErrorCode::INVALID_STATE_ID
                | ErrorCode::PROTOCOL_ERROR_STATE_TRANSITION_IN_PROGRESS => {
                    let state = self.query_state()?;
                    if is_error_state(state) {
                        return Err(self.failed(state));
                    }
                    let left = deadline.saturating_duration_since(Instant::now());
                    if !left.is_zero() && state == transition.from {
                        // It arrived there meanwhile.
                    } else if !left.is_zero() && state::is_transient(state, self.config.op_mode) {
                        self.await_state(kind, state, transition.from, left)?;
                    } else {
                        return Err(DcpError::RefusedInState {
                            request: kind,
                            error_code,
                            state,
                            expected: transition.from,
                        });
                    }
                    self.stats.resent_after_transition += 1;
                }
                _ => return Err(self.nack_error(kind, error_code, exp_seq_id)),
            }
        };
        match transition.via {
            Some(via) => {
                let kind = build(0).pdu_type();
                let wait = transition.wait.unwrap_or(self.config.timeout);
                self.await_state(kind, via, transition.to, wait)?;
            }
            None => self.state = transition.to,
        }
        Ok(outputs)
    }

    /// After the ACK of `request`, the slave is in the intermediate state `via`: waits until
    /// it announces `to` (NTF_state_changed), asking with INF_state every `retry_interval`
    /// while no such notification has come, for at most `wait`.
    pub(super) fn await_state(
        &mut self,
        request: PduType,
        via: StateId,
        to: StateId,
        wait: Duration,
    ) -> Result<(), DcpError> {
        let start = Instant::now();
        let deadline = start + wait;
        let mut seen = via;
        let mut next_poll = start + self.config.retry_interval;
        self.state = via;
        loop {
            if self.notified.contains(&to) {
                self.state = to;
                return Ok(());
            }
            if let Some(&failed) = self.notified.iter().find(|s| is_error_state(**s)) {
                return Err(self.failed(failed));
            }
            if let Some(&last) = self.notified.last() {
                seen = last;
            }
            let now = Instant::now();
            if now >= deadline {
                return Err(DcpError::Timeout {
                    waiting_for: format!("slave state {to} after {request} (last seen {seen})"),
                    after: now - start,
                });
            }
            if now >= next_poll {
                // The notification is late or was lost (NTFs are not retransmitted): ask.
                self.stats.state_polls += 1;
                let state = match self.query_state() {
                    Ok(state) => state,
                    Err(DcpError::Timeout { after, .. }) => {
                        return Err(DcpError::Timeout {
                            waiting_for: format!(
                                "slave state {to} after {request} (last seen {seen}; no answer to INF_state)"
                            ),
                            after: (now - start) + after,
                        });
                    }
                    Err(e) => return Err(e),
                };
                if state == to {
                    return Ok(());
                }
                if is_error_state(state) {
                    return Err(self.failed(state));
                }
                if !state::is_transient(state, self.config.op_mode) {
                    return Err(DcpError::Protocol(format!(
                        "waited for slave state {to} after {request}, but the slave is in {state}"
                    )));
                }
                seen = state;
                self.state = via;
                next_poll = Instant::now() + self.config.retry_interval;
            }
            let wait = next_poll
                .min(deadline)
                .saturating_duration_since(Instant::now());
            if let Some(pdu) = self.recv(wait)? {
                self.absorb(pdu, self.config.op_mode != OpMode::NRT);
            }
        }
    }

    /// The slave is in an error state: ask why.
    /// ERROR_HANDLING is left on the slave's own time: the error is reported once the slave is
    /// in ERROR_RESOLVED (where it takes STC_reset or STC_deregister), or after the timeout.
    pub(super) fn failed(&mut self, mut state: StateId) -> DcpError {
        let deadline = Instant::now() + self.config.timeout;
        while state == StateId::ERROR_HANDLING && Instant::now() < deadline {
            if self.notified.contains(&StateId::ERROR_RESOLVED) {
                state = StateId::ERROR_RESOLVED;
                break;
            }
            if let Ok(Some(pdu)) = self.recv(self.config.retry_interval) {
                self.absorb(pdu, self.config.op_mode != OpMode::NRT);
                continue;
            }
            match self.query_state() {
                Ok(now) => state = now,
                Err(_) => break,
            }
        }
        self.state = state;
        let error_code = self.query_error().unwrap_or(ErrorCode::NONE);
        DcpError::SlaveFailed { state, error_code }
    }

    pub(super) fn nack_error(
        &mut self,
        request: PduType,
        error_code: ErrorCode,
        exp_seq_id: u16,
    ) -> DcpError {
        DcpError::Nack {
            request,
            error_code,
            exp_seq_id,
        }
    }

    pub(super) fn unexpected(&self, request: PduType, rsp: Pdu) -> DcpError {
        DcpError::Protocol(format!("{} answered to {request}", rsp.pdu_type()))
    }

    /// Sends `pdu` (after `companion`, if any), retransmitting both every retry interval, until
    /// the RSP with its sequence id arrives and, if `want_output`, the output DAT with the
    /// expected sequence id.
    pub(super) fn exchange(
        &mut self,
        pdu: &Pdu,
        companion: Option<&[u8]>,
        want_output: bool,
    ) -> Result<(Pdu, Option<Outputs>), DcpError> {
        let seq = pdu.seq_id().expect("requests carry a sequence id");
        let kind = pdu.pdu_type();
        let bytes = pdu.encode();
        let start = Instant::now();
        let deadline = start + self.config.timeout;
        let mut next_send = start;
        let mut first = true;
        let mut rsp: Option<Pdu> = None;
        self.pending_output = None;
        loop {
            let now = Instant::now();
            if let Some(r) = &rsp {
                let done = !want_output
                    || !matches!(r, Pdu::RspAck { .. })
                    || self.pending_output.is_some();
                if done {
                    let r = rsp.take().expect("checked");
                    return Ok((r, self.pending_output.take()));
                }
            }
            if now >= deadline {
                let waiting_for = match rsp {
                    None => format!(
                        "RSP to {kind} (pdu_seq_id {seq}) from {}",
                        self.config.slave
                    ),
                    Some(_) => format!(
                        "DAT_input_output data_id {} pdu_seq_id {} after {kind}",
                        self.config.output_data_id, self.expected_output_seq
                    ),
                };
                return Err(DcpError::Timeout {
                    waiting_for,
                    after: now - start,
                });
            }
            if now >= next_send {
                if let Some(c) = companion
                    && !first
                {
                    self.send_input(c)?;
                }
                self.send(&bytes)?;
                if first {
                    self.stats.requests += 1;
                    first = false;
                } else {
                    self.stats.retransmissions += 1;
                }
                next_send = now + self.config.retry_interval;
            }
            let wait = next_send
                .min(deadline)
                .saturating_duration_since(Instant::now());
            let Some(incoming) = self.recv(wait)? else {
                continue;
            };
            match incoming {
                Pdu::RspAck { resp_seq_id, .. }
                | Pdu::RspNack { resp_seq_id, .. }
                | Pdu::RspStateAck { resp_seq_id, .. }
                | Pdu::RspErrorAck { resp_seq_id, .. }
                | Pdu::RspLogAck { resp_seq_id, .. } => {
                    if resp_seq_id == seq && rsp.is_none() {
                        rsp = Some(incoming);
                    } else {
                        self.stats.stale_responses += 1;
                    }
                }
                other => self.absorb(other, self.config.op_mode != OpMode::NRT),
            }
        }
    }

    /// Handles an NTF or DAT that arrived while waiting for something else.
    pub(super) fn absorb(&mut self, pdu: Pdu, realtime: bool) {
        match pdu {
            Pdu::NtfStateChanged { state_id, .. } => {
                self.last_notified = Some(state_id);
                self.notified.push(state_id);
            }
            Pdu::DatInputOutput {
                pdu_seq_id,
                data_id,
                payload,
            } if data_id == self.config.output_data_id => {
                let ahead = pdu_seq_id.wrapping_sub(self.expected_output_seq) as i16;
                let accept = if realtime { ahead >= 0 } else { ahead == 0 };
                if !accept {
                    self.stats.stale_outputs += 1;
                    return;
                }
                match f64_values(&payload, Some(self.config.outputs.len())) {
                    Ok(values) => {
                        self.stats.missed_outputs += ahead as u64;
                        self.expected_output_seq = pdu_seq_id.wrapping_add(1);
                        self.pending_output = Some(Outputs {
                            seq_id: pdu_seq_id,
                            values,
                        });
                    }
                    Err(_) => self.stats.invalid_ignored += 1,
                }
            }
            Pdu::RspAck { .. }
            | Pdu::RspNack { .. }
            | Pdu::RspStateAck { .. }
            | Pdu::RspErrorAck { .. }
            | Pdu::RspLogAck { .. } => {
                self.stats.stale_responses += 1;
            }
            _ => self.stats.invalid_ignored += 1,
        }
    }

    /// One datagram from the slave, decoded; `None` when nothing arrived within `wait`.
    pub(super) fn recv(&mut self, wait: Duration) -> Result<Option<Pdu>, DcpError> {
        let deadline = Instant::now() + wait;
        loop {
            let left = deadline.saturating_duration_since(Instant::now());
            // A signal (Ctrl-C, SIGTERM) interrupts a socket wait with a timeout even under
            // SA_RESTART: wait on for the rest of the time, the host sees its stop flag at the
            // step's end (issue 20 finding 15: "Interrupted system call (os error 4)", exit 1).
            let got = match self
                .link
                .recv_timeout(left.max(Duration::from_micros(100)), &mut self.buf)
            {
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                got => got.map_err(|e| DcpError::io("receiving from slave", e))?,
            };
            let Some((n, from)) = got else {
                if Instant::now() >= deadline {
                    return Ok(None);
                }
                continue;
            };
            if from != self.config.slave {
                self.stats.foreign_ignored += 1;
                continue;
            }
            match Pdu::decode(&self.buf[..n]) {
                Ok(pdu) => return Ok(Some(pdu)),
                Err(_) => self.stats.invalid_ignored += 1,
            }
            if Instant::now() >= deadline {
                return Ok(None);
            }
        }
    }
}

/// `io` again while it fails with EINTR (a signal arrived; a datagram not sent is sent again).
fn retry_interrupted<T>(mut io: impl FnMut() -> std::io::Result<T>) -> std::io::Result<T> {
    loop {
        match io() {
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            other => return other,
        }
    }
}

/// How a state-changing request moves the slave.
#[derive(Debug, Clone, Copy)]
pub(super) struct Transition {
    /// The state the request needs (and carries as `state_id`).
    pub(super) from: StateId,
    /// The intermediate state the ACK leaves the slave in, if any.
    pub(super) via: Option<StateId>,
    /// Where the slave ends up.
    pub(super) to: StateId,
    /// How long to wait for `to` after the ACK (`None`: the configured timeout).
    pub(super) wait: Option<Duration>,
}

impl Transition {
    pub(super) fn direct(from: StateId, to: StateId) -> Transition {
        Transition {
            from,
            via: None,
            to,
            wait: None,
        }
    }

    pub(super) fn via(from: StateId, via: StateId, to: StateId) -> Transition {
        Transition {
            from,
            via: Some(via),
            to,
            wait: None,
        }
    }
}

pub(super) fn is_error_state(state: StateId) -> bool {
    matches!(state, StateId::ERROR_HANDLING | StateId::ERROR_RESOLVED)
}

pub(super) fn check_state(state: StateId, allowed: &[StateId]) -> Result<(), ()> {
    if allowed.contains(&state) {
        Ok(())
    } else {
        Err(())
    }
}

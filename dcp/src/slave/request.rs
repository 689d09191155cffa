//! The slave's answer to one control request of its master: the checks 3..7 of DCP.md §2 in
//! [`Runtime::admit`], then one handler per family (STC, CFG, INF) for check 8 and the effect.

use std::net::IpAddr;
use std::time::Instant;

use super::{Answer, Configuration, Runtime, SlaveModel, Variable};
use crate::pdu::{DecodeError, NetworkInfo, Pdu};
use crate::state::{self, Event, Verdict};
use crate::types::{DataType, ErrorCode, LogMode, OpMode, PduType, StateId, TransportProtocol};

impl<M: SlaveModel> Runtime<M> {
    /// Checks 3..8 of DCP.md §2 and the effect of an accepted request. Answers go to the outbox.
    pub(super) fn on_request(&mut self, pdu_type: PduType, bytes: &[u8]) -> Answer {
        let seq = u16::from_le_bytes([bytes[1], bytes[2]]);
        let (pdu, verdict) = self.admit(pdu_type, bytes)?;
        if pdu_type.value() < PduType::CFG_time_res.value() {
            self.on_stc(pdu, seq, verdict)
        } else if pdu_type.value() < PduType::INF_state.value() {
            self.on_cfg(pdu, seq)
        } else {
            self.on_inf(pdu, seq);
            Ok(())
        }
    }

    /// Checks 3..7: the request decodes, is supported and allowed now; with its transition.
    fn admit(&mut self, pdu_type: PduType, bytes: &[u8]) -> Result<(Pdu, Verdict), ErrorCode> {
        use PduType as T;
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
        Ok((pdu, verdict))
    }

    /// 8 for the state changes.
    fn on_stc(&mut self, pdu: Pdu, seq: u16, verdict: Verdict) -> Answer {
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
            Pdu::StcInitialize { .. } => self.initialize(seq, verdict)?,
            Pdu::StcRun { start_time, .. } => self.run_at(start_time, seq, verdict)?,
            Pdu::StcDoStep { steps, .. } => self.do_step(steps, seq, verdict)?,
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
            other => unreachable!("{:?} filtered before", other.pdu_type()),
        }
        Ok(())
    }

    /// Every input data_id has received a DAT since it was last used; uses them up.
    fn use_fresh_inputs(&mut self) -> Answer {
        if self.config.inputs.values().any(|i| !i.fresh) {
            self.stats().missing_inputs += 1;
            return Err(ErrorCode::PROTOCOL_ERROR_GENERIC);
        }
        for input in self.config.inputs.values_mut() {
            input.fresh = false;
        }
        Ok(())
    }

    fn initialize(&mut self, seq: u16, verdict: Verdict) -> Answer {
        // Initialization needs its inputs, and uses them up: the first STC_do_step needs
        // inputs of its own.
        self.use_fresh_inputs()?;
        self.ack(seq);
        self.change(verdict);
        match self.model.initialize() {
            Ok(()) => self.schedule_done(),
            Err(_) => self.enter_error(ErrorCode::PROTOCOL_ERROR_GENERIC),
        }
        Ok(())
    }

    fn run_at(&mut self, start_time: i64, seq: u16, verdict: Verdict) -> Answer {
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
        Ok(())
    }

    fn do_step(&mut self, steps: u32, seq: u16, verdict: Verdict) -> Answer {
        self.setup.steps.check(steps)?;
        self.use_fresh_inputs()?;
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
        Ok(())
    }

    /// 8 for the configuration; every accepted one is acknowledged.
    fn on_cfg(&mut self, pdu: Pdu, seq: u16) -> Answer {
        match pdu {
            Pdu::CfgTimeRes {
                numerator,
                denominator,
                ..
            } => self.cfg_time_res(numerator, denominator)?,
            Pdu::CfgSteps { steps, data_id, .. } => {
                self.setup
                    .steps
                    .check(steps)
                    .map_err(|_| ErrorCode::INVALID_STEPS)?;
                self.config.steps.insert(data_id, steps);
            }
            Pdu::CfgInput {
                data_id,
                pos,
                target_vr,
                source_data_type,
                ..
            } => {
                let index = variable_index(&self.setup.inputs, target_vr)?;
                if source_data_type != DataType::float64 {
                    return Err(ErrorCode::INVALID_SOURCE_DATA_TYPE);
                }
                if self.config.outputs.contains_key(&data_id) {
                    return Err(ErrorCode::INVALID_PAYLOAD);
                }
                let input = self.config.inputs.entry(data_id).or_default();
                input.positions.insert(pos, index);
            }
            Pdu::CfgOutput {
                data_id,
                pos,
                source_vr,
                ..
            } => {
                let index = variable_index(&self.setup.outputs, source_vr)?;
                if self.config.inputs.contains_key(&data_id) {
                    return Err(ErrorCode::INVALID_PAYLOAD);
                }
                let output = self.config.outputs.entry(data_id).or_default();
                output.positions.insert(pos, index);
            }
            Pdu::CfgClear { .. } => self.config = Configuration::default(),
            Pdu::CfgSourceNetworkInformation {
                data_id, network, ..
            } => self.cfg_source_network(data_id, network)?,
            Pdu::CfgTargetNetworkInformation {
                data_id, network, ..
            } => self.cfg_target_network(data_id, network)?,
            Pdu::CfgScope { data_id, scope, .. } => {
                self.config.scopes.insert(data_id, scope);
            }
            // This slave has no parameters.
            _ => return Err(ErrorCode::NOT_SUPPORTED_PDU),
        }
        self.ack(seq);
        Ok(())
    }

    fn cfg_time_res(&mut self, numerator: u32, denominator: u32) -> Answer {
        let (n, d) = self.setup.time_resolution;
        let same = numerator as u64 * d as u64 == n as u64 * denominator as u64;
        if numerator == 0 || denominator == 0 || (self.setup.fixed_resolution && !same) {
            return Err(ErrorCode::INVALID_TIME_RESOLUTION);
        }
        self.config.time_res = Some((numerator, denominator));
        Ok(())
    }

    /// Where the master sends an input data_id: a port this slave receives on.
    fn cfg_source_network(&mut self, data_id: u16, network: NetworkInfo) -> Answer {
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
        Ok(())
    }

    /// Where this slave sends an output data_id.
    fn cfg_target_network(&mut self, data_id: u16, network: NetworkInfo) -> Answer {
        if network.transport_protocol != TransportProtocol::UDP_IPv4 {
            return Err(ErrorCode::NOT_SUPPORTED_TRANSPORT_PROTOCOL);
        }
        if network.port == 0 || network.ip_address.is_unspecified() {
            return Err(ErrorCode::INVALID_NETWORK_INFORMATION);
        }
        self.config.target_networks.insert(data_id, network);
        Ok(())
    }

    /// 8 for the information requests (INF_log was refused by check 4).
    fn on_inf(&mut self, pdu: Pdu, seq: u16) {
        let answer = match pdu {
            Pdu::InfState { .. } => Pdu::RspStateAck {
                resp_seq_id: seq,
                sender: self.slave_id,
                state_id: self.state,
            },
            Pdu::InfError { .. } => Pdu::RspErrorAck {
                resp_seq_id: seq,
                sender: self.slave_id,
                error_code: self.stats().last_error,
            },
            other => unreachable!("{:?} filtered before", other.pdu_type()),
        };
        self.send_to_master(answer);
    }
}

/// The index of the variable with value reference `vr`.
fn variable_index(variables: &[Variable], vr: u64) -> Result<usize, ErrorCode> {
    variables
        .iter()
        .position(|v| v.value_reference == vr)
        .ok_or(ErrorCode::INVALID_VALUE_REFERENCE)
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

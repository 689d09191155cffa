//! A hand-driven master socket against one slave: sequence ids, lengths, states, register.

use super::*;

/// A hand-driven master socket, for sequence-id and length checks that `DcpMaster` never
/// gets wrong.
struct Raw {
    socket: UdpSocket,
    slave: SocketAddr,
}

impl Raw {
    fn new(slave: SocketAddr) -> Raw {
        let socket = UdpSocket::bind("127.0.0.1:0").unwrap();
        socket
            .set_read_timeout(Some(Duration::from_millis(200)))
            .unwrap();
        Raw { socket, slave }
    }
    fn send(&self, bytes: &[u8]) {
        self.socket.send_to(bytes, self.slave).unwrap();
    }
    /// Sends `pdu`; the slave answers RSP_nack with `(exp_seq_id, error_code)`.
    fn expect_nack(&self, pdu: Pdu, expected: (u16, ErrorCode)) {
        self.send(&pdu.encode());
        assert_eq!(nack_code(self.response()), expected, "{pdu:?}");
    }
    /// Sends `pdu`; the slave answers RSP_ack of sequence id `resp_seq_id`.
    fn expect_ack(&self, pdu: Pdu, resp_seq_id: u16) {
        self.send(&pdu.encode());
        let ack = Pdu::RspAck {
            resp_seq_id,
            sender: 1,
        };
        assert_eq!(self.response(), Some(ack), "{pdu:?}");
    }
    /// The next RSP (NTFs skipped); `None` after 200 ms of silence.
    fn response(&self) -> Option<Pdu> {
        let mut buf = [0u8; 1500];
        loop {
            let (n, _) = self.socket.recv_from(&mut buf).ok()?;
            let pdu = Pdu::decode(&buf[..n]).unwrap();
            if !matches!(pdu, Pdu::NtfStateChanged { .. }) {
                return Some(pdu);
            }
        }
    }
}

fn nack_code(pdu: Option<Pdu>) -> (u16, ErrorCode) {
    match pdu {
        Some(Pdu::RspNack {
            exp_seq_id,
            error_code,
            ..
        }) => (exp_seq_id, error_code),
        other => panic!("expected RSP_nack, got {other:?}"),
    }
}

/// One raw session against a slave, section by section (each continues the sequence ids of
/// the one before).
#[test]
fn raw_sequence_length_state_and_register_checks() {
    let rig = spawn(setup(4, 11), None);
    let raw = Raw::new(rig.slave.local_addr());
    register_and_sequence_checks(&rig, &raw);
    length_and_state_checks(&raw);
    incomplete_configuration_checks(&raw);
    cfg_semantic_checks(&rig, &raw);
    dropped_datagrams_and_deregister(&rig, &raw);
}

fn register_and_sequence_checks(rig: &Rig, raw: &Raw) {
    let register = |seq, uuid: Uuid, mode| Pdu::StcRegister {
        pdu_seq_id: seq,
        receiver: 1,
        state_id: StateId::ALIVE,
        slave_uuid: uuid,
        op_mode: mode,
        major_version: 1,
        minor_version: 0,
    };
    // Wrong UUID, HRT: refused, sender = the register's receiver.
    raw.send(&register(0, Uuid::from_seed(999), OpMode::NRT).encode());
    assert_eq!(nack_code(raw.response()), (1, ErrorCode::INVALID_UUID));
    raw.send(&register(0, rig.uuid, OpMode::HRT).encode());
    assert_eq!(nack_code(raw.response()), (1, ErrorCode::INVALID_OP_MODE));
    let mut v2 = register(0, rig.uuid, OpMode::NRT).encode();
    v2[22] = 2;
    raw.send(&v2);
    assert_eq!(
        nack_code(raw.response()),
        (1, ErrorCode::INVALID_MAJOR_VERSION)
    );
    // Accepted.
    raw.send(&register(0, rig.uuid, OpMode::NRT).encode());
    assert_eq!(
        raw.response(),
        Some(Pdu::RspAck {
            resp_seq_id: 0,
            sender: 1
        })
    );
    // A retransmitted register is answered again, not NACKed.
    raw.send(&register(0, rig.uuid, OpMode::NRT).encode());
    assert_eq!(
        raw.response(),
        Some(Pdu::RspAck {
            resp_seq_id: 0,
            sender: 1
        })
    );
    // Sequence id jumps: INVALID_SEQUENCE_ID with exp_seq_id = last + 1.
    raw.expect_nack(
        Pdu::InfState {
            pdu_seq_id: 5,
            receiver: 1,
        },
        (1, ErrorCode::INVALID_SEQUENCE_ID),
    );
    raw.send(
        &Pdu::InfState {
            pdu_seq_id: 1,
            receiver: 1,
        }
        .encode(),
    );
    assert_eq!(
        raw.response(),
        Some(Pdu::RspStateAck {
            resp_seq_id: 1,
            sender: 1,
            state_id: StateId::CONFIGURATION
        })
    );
}

fn length_and_state_checks(raw: &Raw) {
    // Truncated and oversized: INVALID_LENGTH, the sequence id is consumed.
    let time_res = Pdu::CfgTimeRes {
        pdu_seq_id: 2,
        receiver: 1,
        numerator: 1,
        denominator: 1000,
    }
    .encode();
    raw.send(&time_res[..11]);
    assert_eq!(nack_code(raw.response()), (3, ErrorCode::INVALID_LENGTH));
    let mut long = Pdu::CfgTimeRes {
        pdu_seq_id: 3,
        receiver: 1,
        numerator: 1,
        denominator: 1000,
    }
    .encode();
    long.push(0);
    raw.send(&long);
    assert_eq!(nack_code(raw.response()), (4, ErrorCode::INVALID_LENGTH));
    // Not allowed in CONFIGURATION: STC_stop, STC_run, INF_error.
    raw.expect_nack(
        Pdu::StcStop {
            pdu_seq_id: 4,
            receiver: 1,
            state_id: StateId::CONFIGURATION,
        },
        (5, ErrorCode::PROTOCOL_ERROR_PDU_NOT_ALLOWED_IN_THIS_STATE),
    );
    raw.expect_nack(
        Pdu::StcRun {
            pdu_seq_id: 5,
            receiver: 1,
            state_id: StateId::CONFIGURATION,
            start_time: 0,
        },
        (6, ErrorCode::PROTOCOL_ERROR_PDU_NOT_ALLOWED_IN_THIS_STATE),
    );
    raw.expect_nack(
        Pdu::InfError {
            pdu_seq_id: 6,
            receiver: 1,
        },
        (7, ErrorCode::PROTOCOL_ERROR_PDU_NOT_ALLOWED_IN_THIS_STATE),
    );
    // Allowed PDU, wrong state_id.
    raw.expect_nack(
        Pdu::StcPrepare {
            pdu_seq_id: 7,
            receiver: 1,
            state_id: StateId::PREPARED,
        },
        (8, ErrorCode::INVALID_STATE_ID),
    );
}

fn incomplete_configuration_checks(raw: &Raw) {
    // Incomplete configuration: the first missing piece is named.
    raw.expect_ack(
        Pdu::CfgInput {
            pdu_seq_id: 8,
            receiver: 1,
            data_id: 1,
            pos: 1,
            target_vr: 1,
            source_data_type: dcp::DataType::float64,
        },
        8,
    );
    raw.expect_nack(
        Pdu::StcPrepare {
            pdu_seq_id: 9,
            receiver: 1,
            state_id: StateId::CONFIGURATION,
        },
        (10, ErrorCode::INCOMPLETE_CONFIG_GAP_INPUT_POS),
    );
    raw.expect_ack(
        Pdu::CfgClear {
            pdu_seq_id: 10,
            receiver: 1,
        },
        10,
    );
    raw.expect_nack(
        Pdu::StcPrepare {
            pdu_seq_id: 11,
            receiver: 1,
            state_id: StateId::CONFIGURATION,
        },
        (12, ErrorCode::INCOMPLETE_CONFIG_TIME_RESOLUTION),
    );
}

fn cfg_semantic_checks(rig: &Rig, raw: &Raw) {
    // Semantic checks of CFG PDUs.
    raw.expect_nack(
        Pdu::CfgTimeRes {
            pdu_seq_id: 12,
            receiver: 1,
            numerator: 1,
            denominator: 100,
        },
        (13, ErrorCode::INVALID_TIME_RESOLUTION),
    );
    raw.expect_nack(
        Pdu::CfgOutput {
            pdu_seq_id: 13,
            receiver: 1,
            data_id: 2,
            pos: 0,
            source_vr: 4242,
        },
        (14, ErrorCode::INVALID_VALUE_REFERENCE),
    );
    raw.expect_nack(
        Pdu::CfgSteps {
            pdu_seq_id: 14,
            receiver: 1,
            steps: 0,
            data_id: 2,
        },
        (15, ErrorCode::INVALID_STEPS),
    );
    let far_port = Pdu::CfgSourceNetworkInformation {
        pdu_seq_id: 15,
        receiver: 1,
        data_id: 1,
        network: dcp::NetworkInfo::udp(std::net::Ipv4Addr::LOCALHOST, 1),
    };
    raw.send(&far_port.encode());
    assert_eq!(
        nack_code(raw.response()),
        (16, ErrorCode::INVALID_NETWORK_INFORMATION)
    );
    let mut tcp = Pdu::CfgSourceNetworkInformation {
        pdu_seq_id: 16,
        receiver: 1,
        data_id: 1,
        network: dcp::NetworkInfo::udp(
            std::net::Ipv4Addr::LOCALHOST,
            rig.slave.local_addr().port(),
        ),
    }
    .encode();
    tcp[6] = 4;
    raw.send(&tcp);
    assert_eq!(
        nack_code(raw.response()),
        (17, ErrorCode::NOT_SUPPORTED_TRANSPORT_PROTOCOL)
    );
    raw.expect_nack(
        Pdu::InfLog {
            pdu_seq_id: 17,
            receiver: 1,
            log_category: 1,
            log_max_num: 1,
        },
        (18, ErrorCode::NOT_SUPPORTED_LOG_ON_REQUEST),
    );
}

fn dropped_datagrams_and_deregister(rig: &Rig, raw: &Raw) {
    // Unknown type, a response type, wrong receiver and a 3-byte datagram: dropped silently.
    let dropped_before = rig.slave.stats().dropped_invalid;
    raw.send(&[0x42, 18, 0, 1]);
    raw.send(
        &Pdu::RspAck {
            resp_seq_id: 18,
            sender: 1,
        }
        .encode(),
    );
    raw.send(
        &Pdu::InfState {
            pdu_seq_id: 18,
            receiver: 9,
        }
        .encode(),
    );
    raw.send(&[0x80, 18, 0]);
    assert_eq!(raw.response(), None);
    assert_eq!(rig.slave.stats().dropped_invalid, dropped_before + 4);
    // Nothing of that consumed a sequence id.
    let deregister = Pdu::StcDeregister {
        pdu_seq_id: 18,
        receiver: 1,
        state_id: StateId::CONFIGURATION,
    };
    raw.expect_ack(deregister.clone(), 18);
    // A lost RSP to STC_deregister can be asked again.
    raw.expect_ack(deregister, 18);
    assert_eq!(rig.slave.state(), StateId::ALIVE);
}

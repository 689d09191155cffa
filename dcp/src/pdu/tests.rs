use super::*;

fn bytes(hex: &str) -> Vec<u8> {
    hex.split_whitespace()
        .map(|h| u8::from_str_radix(h, 16).unwrap())
        .collect()
}

/// Decodes the DCP.md example, compares with the expected PDU and encodes it back.
fn check(example: &str, expected: Pdu) {
    let wire = bytes(example);
    let decoded = Pdu::decode(&wire).unwrap_or_else(|e| panic!("{example}: {e}"));
    assert_eq!(decoded, expected, "{example}");
    assert_eq!(expected.encode(), wire, "{:?}", expected.pdu_type());
    assert_eq!(
        Some(wire.len()),
        fixed_size(expected.pdu_type()).or(Some(wire.len()))
    );
}

/// One test per example of DCP.md §2: decode, compare with the PDU, encode back.
macro_rules! golden {
    ($($name:ident: $example:literal => $expected:expr),* $(,)?) => {
        $(
            #[test]
            fn $name() {
                check($example, $expected);
            }
        )*
    };
}

golden! {
    example_stc_register: "01 00 00 01 00 37 f1 a4 c3 bb 4a 46 25 97 f8 62 3f 80 f8 8a a9 02 01 00"
        => Pdu::StcRegister {
            pdu_seq_id: 0, receiver: 1, state_id: StateId::ALIVE,
            slave_uuid: Uuid::parse("37f1a4c3-bb4a-4625-97f8-623f80f88aa9").unwrap(),
            op_mode: OpMode::NRT, major_version: 1, minor_version: 0,
        },
    example_stc_deregister: "02 01 00 01 01"
        => Pdu::StcDeregister { pdu_seq_id: 1, receiver: 1, state_id: StateId::CONFIGURATION },
    example_stc_prepare: "03 0c 00 01 01"
        => Pdu::StcPrepare { pdu_seq_id: 12, receiver: 1, state_id: StateId::CONFIGURATION },
    example_stc_initialize: "05 0e 00 01 05"
        => Pdu::StcInitialize { pdu_seq_id: 14, receiver: 1, state_id: StateId::CONFIGURED },
    example_stc_run: "06 10 00 01 05 00 00 00 00 00 00 00 00"
        => Pdu::StcRun {
            pdu_seq_id: 16, receiver: 1, state_id: StateId::CONFIGURED, start_time: 0,
        },
    example_stc_do_step: "07 13 00 01 0b 05 00 00 00"
        => Pdu::StcDoStep { pdu_seq_id: 19, receiver: 1, state_id: StateId::RUNNING, steps: 5 },
    example_stc_send_outputs: "08 0f 00 01 07"
        => Pdu::StcSendOutputs { pdu_seq_id: 15, receiver: 1, state_id: StateId::INITIALIZED },
    example_stc_stop: "09 18 00 01 0b"
        => Pdu::StcStop { pdu_seq_id: 24, receiver: 1, state_id: StateId::RUNNING },
    example_stc_reset: "0a 19 00 01 10"
        => Pdu::StcReset { pdu_seq_id: 25, receiver: 1, state_id: StateId::STOPPED },
    example_cfg_time_res: "20 05 00 01 00 00 00 00 00 00 00 00"
        => Pdu::CfgTimeRes { pdu_seq_id: 5, receiver: 1, numerator: 0, denominator: 0 },
    example_cfg_steps_has_steps_before_data_id: "21 09 00 01 05 00 00 00 e9 03"
        => Pdu::CfgSteps { pdu_seq_id: 9, receiver: 1, steps: 5, data_id: 1001 },
    example_cfg_input: "22 03 00 01 01 00 00 00 01 00 00 00 00 00 00 00 09"
        => Pdu::CfgInput {
            pdu_seq_id: 3, receiver: 1, data_id: 1, pos: 0, target_vr: 1,
            source_data_type: DataType::float64,
        },
    example_cfg_output: "23 07 00 01 e9 03 00 00 03 00 00 00 00 00 00 00"
        => Pdu::CfgOutput { pdu_seq_id: 7, receiver: 1, data_id: 1001, pos: 0, source_vr: 3 },
    example_cfg_clear: "24 07 00 01"
        => Pdu::CfgClear { pdu_seq_id: 7, receiver: 1 },
    example_cfg_target_network_information: "25 0b 00 01 e9 03 00 91 1f 01 00 00 7f"
        => Pdu::CfgTargetNetworkInformation {
            pdu_seq_id: 11, receiver: 1, data_id: 1001,
            network: NetworkInfo::udp(Ipv4Addr::LOCALHOST, 8081),
        },
    example_cfg_source_network_information: "26 06 00 01 01 00 00 9a 1f 01 00 00 7f"
        => Pdu::CfgSourceNetworkInformation {
            pdu_seq_id: 6, receiver: 1, data_id: 1,
            network: NetworkInfo::udp(Ipv4Addr::LOCALHOST, 8090),
        },
    example_cfg_logging: "2a 03 00 01 01 03 02"
        => Pdu::CfgLogging {
            pdu_seq_id: 3, receiver: 1, log_category: 1, log_level: LogLevel::INFORMATION,
            log_mode: LogMode::LOG_ON_NOTIFICATION,
        },
    example_cfg_scope: "2b 05 00 01 01 00 00"
        => Pdu::CfgScope {
            pdu_seq_id: 5, receiver: 1, data_id: 1, scope: Scope::Initialization_Run_NonRealTime,
        },
    example_inf_state: "80 01 00 01"
        => Pdu::InfState { pdu_seq_id: 1, receiver: 1 },
    example_inf_error: "81 02 00 01"
        => Pdu::InfError { pdu_seq_id: 2, receiver: 1 },
    example_inf_log: "82 11 00 01 01 05"
        => Pdu::InfLog { pdu_seq_id: 17, receiver: 1, log_category: 1, log_max_num: 5 },
    example_rsp_ack: "b0 00 00 01"
        => Pdu::RspAck { resp_seq_id: 0, sender: 1 },
    example_rsp_nack: "b1 02 00 01 03 00 03 10"
        => Pdu::RspNack {
            resp_seq_id: 2, sender: 1, exp_seq_id: 3,
            error_code: ErrorCode::PROTOCOL_ERROR_PDU_NOT_ALLOWED_IN_THIS_STATE,
        },
    example_rsp_state_ack: "b2 01 00 01 01"
        => Pdu::RspStateAck { resp_seq_id: 1, sender: 1, state_id: StateId::CONFIGURATION },
    example_ntf_state_changed: "e0 01 0b"
        => Pdu::NtfStateChanged { sender: 1, state_id: StateId::RUNNING },
}

#[test]
fn example_dat_input_output_float64() {
    let example = "f0 00 00 01 00 00 00 00 00 00 00 f8 3f 00 00 00 00 00 00 08 c0";
    let expected = Pdu::dat_f64(0, 1, &[1.5, -3.0]);
    check(example, expected.clone());
    let Pdu::DatInputOutput { payload, .. } = expected else {
        unreachable!()
    };
    assert_eq!(f64_values(&payload, Some(2)).unwrap(), vec![1.5, -3.0]);
    assert!(matches!(
        f64_values(&payload, Some(3)),
        Err(DecodeError::PayloadLength {
            expected: 24,
            actual: 16,
            ..
        })
    ));
    assert!(f64_values(&payload[..15], None).is_err());
}

/// Every PDU type drawn from the table with three sets of field values, and the edge cases a
/// draw may miss: extreme integers, empty and non-empty trailing byte strings.
fn every_variant() -> Vec<Pdu> {
    let mut rng = crate::transport::SplitMix64::new(18);
    let mut all = Vec::new();
    for _ in 0..3 {
        for &pdu in PduType::ALL {
            all.push(Pdu::sample(pdu, &mut rng));
        }
    }
    let (pdu_seq_id, receiver, sender, resp_seq_id) = (0xfffe, 7, 2, 30);
    let state_id = StateId::SYNCHRONIZED;
    all.extend([
        Pdu::StcRun {
            pdu_seq_id,
            receiver,
            state_id,
            start_time: -12345678901,
        },
        Pdu::StcDoStep {
            pdu_seq_id,
            receiver,
            state_id,
            steps: 0xdead_beef,
        },
        Pdu::CfgInput {
            pdu_seq_id,
            receiver,
            data_id: 1,
            pos: 3,
            target_vr: u64::MAX - 1,
            source_data_type: DataType::float64,
        },
        Pdu::CfgParameter {
            pdu_seq_id,
            receiver,
            parameter_vr: 99,
            source_data_type: DataType::float64,
            value: 2.5f64.to_le_bytes().to_vec(),
        },
        Pdu::RspLogAck {
            resp_seq_id,
            sender,
            entries: vec![1, 2, 3, 4, 5, 6, 7, 8, 9, 10],
        },
        Pdu::RspLogAck {
            resp_seq_id,
            sender,
            entries: vec![],
        },
        Pdu::NtfLog {
            sender,
            time: 1_700_000_000,
            template_id: 3,
            args: vec![2, 0, b'o', b'k'],
        },
        Pdu::dat_f64(31, 1001, &[0.0, -1.25, f64::MAX, f64::MIN_POSITIVE]),
        Pdu::DatInputOutput {
            pdu_seq_id: 32,
            data_id: 3,
            payload: vec![],
        },
        Pdu::DatParameter {
            pdu_seq_id: 33,
            param_id: 5,
            payload: vec![9, 9, 9, 9],
        },
    ]);
    all
}

#[test]
fn every_variant_round_trips() {
    let all = every_variant();
    let mut seen: Vec<PduType> = all.iter().map(Pdu::pdu_type).collect();
    seen.sort();
    seen.dedup();
    assert_eq!(seen.len(), PduType::ALL.len(), "every PDU type is covered");
    for pdu in all {
        let wire = pdu.encode();
        assert_eq!(wire[0], pdu.pdu_type().value());
        if let Some(size) = fixed_size(pdu.pdu_type()) {
            assert_eq!(wire.len(), size, "{:?}", pdu.pdu_type());
        }
        assert_eq!(Pdu::decode(&wire).as_ref(), Ok(&pdu));
    }
}

#[test]
fn truncated_datagrams_are_refused_naming_the_field() {
    for pdu in every_variant() {
        let wire = pdu.encode();
        let min = minimum_size(pdu.pdu_type());
        for cut in 1..min {
            match Pdu::decode(&wire[..cut]) {
                Err(DecodeError::Truncated {
                    pdu: t,
                    expected,
                    actual,
                    ..
                }) => {
                    assert_eq!(t, pdu.pdu_type());
                    assert_eq!(expected, min);
                    assert_eq!(actual, cut);
                }
                other => panic!("{:?} cut to {cut}: {other:?}", pdu.pdu_type()),
            }
        }
    }
    let register = bytes("01 00 00 01 00 37 f1 a4 c3 bb 4a 46 25 97 f8 62 3f 80 f8 8a a9 02 01 00");
    let err = Pdu::decode(&register[..21]).unwrap_err();
    assert_eq!(
        err,
        DecodeError::Truncated {
            pdu: PduType::STC_register,
            field: "op_mode",
            expected: 24,
            actual: 21
        }
    );
    assert_eq!(
        err.to_string(),
        "STC_register: truncated at field op_mode: expected 24 bytes, got 21"
    );
    assert_eq!(err.error_code(), ErrorCode::INVALID_LENGTH);
}

#[test]
fn oversized_datagrams_are_refused() {
    for pdu in every_variant() {
        let Some(size) = fixed_size(pdu.pdu_type()) else {
            continue;
        };
        let mut wire = pdu.encode();
        wire.push(0);
        assert_eq!(
            Pdu::decode(&wire),
            Err(DecodeError::Oversized {
                pdu: pdu.pdu_type(),
                expected: size,
                actual: size + 1
            })
        );
    }
}

#[test]
fn unknown_types_and_empty_datagrams_are_refused() {
    assert_eq!(Pdu::decode(&[]), Err(DecodeError::Empty));
    for t in 0u8..=255 {
        if PduType::try_from(t).is_err() {
            assert_eq!(
                Pdu::decode(&[t, 0, 0, 1, 0]),
                Err(DecodeError::UnknownType {
                    type_id: t,
                    actual: 5
                })
            );
        }
    }
}

#[test]
fn out_of_range_enumerations_are_refused_with_their_error_code() {
    let cases: &[(&str, &str, ErrorCode)] = &[
        ("03 01 00 01 13", "state_id", ErrorCode::INVALID_STATE_ID),
        (
            "01 00 00 01 00 37 f1 a4 c3 bb 4a 46 25 97 f8 62 3f 80 f8 8a a9 03 01 00",
            "op_mode",
            ErrorCode::INVALID_OP_MODE,
        ),
        (
            "22 03 00 01 01 00 00 00 01 00 00 00 00 00 00 00 0c",
            "source_data_type",
            ErrorCode::INVALID_SOURCE_DATA_TYPE,
        ),
        (
            "26 06 00 01 01 00 02 9a 1f 01 00 00 7f",
            "transport_protocol",
            ErrorCode::NOT_SUPPORTED_TRANSPORT_PROTOCOL,
        ),
        ("2b 05 00 01 01 00 03", "scope", ErrorCode::INVALID_SCOPE),
        (
            "2a 03 00 01 01 05 01",
            "log_level",
            ErrorCode::INVALID_LOG_LEVEL,
        ),
        (
            "2a 03 00 01 01 03 03",
            "log_mode",
            ErrorCode::INVALID_LOG_MODE,
        ),
        (
            "b1 02 00 01 03 00 04 08",
            "error_code",
            ErrorCode::INVALID_PAYLOAD,
        ),
    ];
    for (wire, field, code) in cases {
        let err = Pdu::decode(&bytes(wire)).unwrap_err();
        match &err {
            DecodeError::InvalidValue { field: f, .. } => assert_eq!(f, field, "{wire}"),
            other => panic!("{wire}: {other:?}"),
        }
        assert_eq!(err.error_code(), *code, "{wire}");
    }
}

#[test]
fn uuid_text_form() {
    let u = Uuid::parse("b5279485-0a3f-4e7e-9c1c-9a8e3f2b1d00").unwrap();
    assert_eq!(u.0[..4], [0xb5, 0x27, 0x94, 0x85]);
    assert_eq!(u.to_string(), "b5279485-0a3f-4e7e-9c1c-9a8e3f2b1d00");
    assert!(Uuid::parse("b5279485-0a3f-4e7e-9c1c-9a8e3f2b1d0").is_none());
    assert!(Uuid::parse("b5279485x0a3f-4e7e-9c1c-9a8e3f2b1d00").is_none());
    assert!(Uuid::parse("g5279485-0a3f-4e7e-9c1c-9a8e3f2b1d00").is_none());
    assert_eq!(
        Uuid::parse(&Uuid::from_seed(9).to_string()),
        Some(Uuid::from_seed(9))
    );
}

#[test]
fn sizes_are_the_size_column_of_dcp_md() {
    use PduType as T;
    // (type, size or minimum size, whether a trailing string follows), DCP.md §2.
    let sizes = [
        (T::STC_register, 24, false),
        (T::STC_deregister, 5, false),
        (T::STC_prepare, 5, false),
        (T::STC_configure, 5, false),
        (T::STC_initialize, 5, false),
        (T::STC_run, 13, false),
        (T::STC_do_step, 9, false),
        (T::STC_send_outputs, 5, false),
        (T::STC_stop, 5, false),
        (T::STC_reset, 5, false),
        (T::CFG_time_res, 12, false),
        (T::CFG_steps, 10, false),
        (T::CFG_input, 17, false),
        (T::CFG_output, 16, false),
        (T::CFG_clear, 4, false),
        (T::CFG_target_network_information, 13, false),
        (T::CFG_source_network_information, 13, false),
        (T::CFG_parameter, 13, true),
        (T::CFG_tunable_parameter, 17, false),
        (T::CFG_param_network_information, 13, false),
        (T::CFG_logging, 7, false),
        (T::CFG_scope, 7, false),
        (T::INF_state, 4, false),
        (T::INF_error, 4, false),
        (T::INF_log, 6, false),
        (T::RSP_ack, 4, false),
        (T::RSP_nack, 8, false),
        (T::RSP_state_ack, 5, false),
        (T::RSP_error_ack, 6, false),
        (T::RSP_log_ack, 4, true),
        (T::NTF_state_changed, 3, false),
        (T::NTF_log, 11, true),
        (T::DAT_input_output, 5, true),
        (T::DAT_parameter, 5, true),
    ];
    assert_eq!(sizes.len(), PduType::ALL.len());
    for (pdu, size, variable) in sizes {
        assert_eq!(minimum_size(pdu), size, "{pdu}");
        assert_eq!(fixed_size(pdu), (!variable).then_some(size), "{pdu}");
    }
}

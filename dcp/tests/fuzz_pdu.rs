//! Fuzz target "DCP PDUs" (issue 9): mutated datagrams, seeded from the encodings of real PDUs,
//! never panic in `Pdu::decode`; what decodes encodes again and decodes to the same PDU.
//! Cases: `PROPTEST_CASES` (default 50 000); see docs/fuzz.md for longer runs.

use dcp::{OpMode, Pdu, StateId, Uuid};
use proptest::prelude::*;

fn seeds() -> Vec<Vec<u8>> {
    let state_id = StateId::ALL[0];
    let pdus = [
        Pdu::StcRegister {
            pdu_seq_id: 1,
            receiver: 1,
            state_id,
            slave_uuid: Uuid([7; 16]),
            op_mode: OpMode::ALL[0],
            major_version: 1,
            minor_version: 0,
        },
        Pdu::StcDoStep {
            pdu_seq_id: 9,
            receiver: 1,
            state_id,
            steps: 10,
        },
        Pdu::StcRun {
            pdu_seq_id: 3,
            receiver: 1,
            state_id,
            start_time: 0,
        },
        Pdu::RspAck {
            resp_seq_id: 4,
            sender: 1,
        },
        Pdu::DatInputOutput {
            pdu_seq_id: 5,
            data_id: 1,
            payload: (0..32).collect(),
        },
        Pdu::DatParameter {
            pdu_seq_id: 6,
            param_id: 2,
            payload: vec![0, 0, 0, 0, 0, 0, 0xf0, 0x3f],
        },
    ];
    pdus.iter().map(Pdu::encode).collect()
}

fn cases() -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(50_000)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    #[test]
    fn fuzz_dcp_pdu(
        seed in any::<prop::sample::Index>(),
        flips in proptest::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 0..6),
        tail in proptest::collection::vec(any::<u8>(), 0..64),
        cut in proptest::option::of(any::<prop::sample::Index>()),
        type_id in proptest::option::of(any::<u8>()),
    ) {
        let seeds = seeds();
        let mut bytes = seeds[seed.index(seeds.len())].clone();
        for (index, value) in flips {
            let i = index.index(bytes.len());
            bytes[i] ^= value;
        }
        if let Some(type_id) = type_id {
            bytes[0] = type_id;
        }
        bytes.extend(tail);
        if let Some(cut) = cut {
            bytes.truncate(cut.index(bytes.len() + 1));
        }
        if let Ok(pdu) = Pdu::decode(&bytes) {
            let again = Pdu::decode(&pdu.encode());
            prop_assert_eq!(again.as_ref(), Ok(&pdu));
        }
    }
}

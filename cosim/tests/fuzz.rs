//! Fuzz targets of pamsim's parsers of outside bytes (issue 9): SSD/SSV (`read_ssd_text`,
//! `read_ssv_text`, and the structural SSP checks) and the input CSV (`InputTable::read` and its
//! interpolation). Seeded from the repository's own systems (`dist/*.ssp` when built, and systems
//! written by `SspWriter`); mutated bytes must never panic. Cases: `PROPTEST_CASES` (default 1000);
//! see docs/fuzz.md for longer runs.

use std::io::Read;

use cosim::results::InputTable;
use proptest::prelude::*;
use ssp::{
    Component, Connection, Connector, ConnectorKind, Experiment, Parameter, SspType, System, check,
    read_ssd_text_with_problems, read_ssv_text, ssd_xml, ssv_xml,
};

fn written_system() -> System {
    let connector = |name: &str, kind| Connector {
        name: name.into(),
        kind,
        value_type: Some(SspType::Real),
    };
    System {
        name: "seed".into(),
        description: None,
        components: vec![
            Component {
                name: "plant".into(),
                source: "resources/plant.fmu".into(),
                connectors: vec![
                    connector("valve[1].u", ConnectorKind::Input),
                    connector("joint[1].angle", ConnectorKind::Output),
                ],
            },
            Component {
                name: "controller".into(),
                source: "resources/controller.fmu".into(),
                connectors: vec![
                    connector("joint[1].angle", ConnectorKind::Input),
                    connector("valve[1].u", ConnectorKind::Output),
                ],
            },
        ],
        connections: vec![
            Connection {
                start_element: Some("plant".into()),
                start_connector: "joint[1].angle".into(),
                end_element: Some("controller".into()),
                end_connector: "joint[1].angle".into(),
            },
            Connection {
                start_element: Some("controller".into()),
                start_connector: "valve[1].u".into(),
                end_element: Some("plant".into()),
                end_connector: "valve[1].u".into(),
            },
        ],
        parameters: vec![Parameter {
            component: "controller".into(),
            variable: "mode".into(),
            value_type: SspType::Integer,
            value: "3".into(),
            unit: None,
        }],
        experiment: Experiment {
            start_time: Some(0.0),
            stop_time: Some(600.0),
            step_size: Some(0.01),
        },
    }
}

/// (SSD, SSV) pairs: the project's built systems and one written here.
fn seeds() -> Vec<(String, String)> {
    let system = written_system();
    let mut seeds = vec![(
        ssd_xml(&system, Some("resources/parameters.ssv")),
        ssv_xml(&system),
    )];
    let dist = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../dist");
    for name in ["rehab-ilc.ssp", "rig-ilc.ssp"] {
        let Ok(file) = std::fs::File::open(dist.join(name)) else {
            continue;
        };
        let Ok(mut zip) = zip::ZipArchive::new(file) else {
            continue;
        };
        let mut entry = |name: &str| {
            let mut text = String::new();
            zip.by_name(name)
                .ok()
                .and_then(|mut e| e.read_to_string(&mut text).ok())
                .map(|_| text)
        };
        if let (Some(ssd), Some(ssv)) = (
            entry("SystemStructure.ssd"),
            entry("resources/parameters.ssv"),
        ) {
            seeds.push((ssd, ssv));
        }
    }
    seeds
}

fn mutate(text: &str, edits: &[(prop::sample::Index, u8, u8)]) -> String {
    let mut bytes = text.as_bytes().to_vec();
    for (index, kind, value) in edits {
        if bytes.is_empty() {
            break;
        }
        let i = index.index(bytes.len());
        match kind % 4 {
            0 => bytes[i] = *value,
            1 => {
                bytes.drain(i..(i + usize::from(*value)).min(bytes.len()));
            }
            2 => {
                let end = (i + usize::from(*value)).min(bytes.len());
                let piece = bytes[i..end].to_vec();
                bytes.splice(i..i, piece);
            }
            _ => {
                let snippets: [&[u8]; 6] =
                    [b"<", b"\"", b"/>", b" stopTime=\"soon\"", b"..", b"&x;"];
                let snippet = snippets[usize::from(*value) % snippets.len()];
                bytes.splice(i..i, snippet.iter().copied());
            }
        }
    }
    String::from_utf8_lossy(&bytes).into_owned()
}

fn cases() -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1000)
}

fn edits() -> impl Strategy<Value = Vec<(prop::sample::Index, u8, u8)>> {
    proptest::collection::vec(
        (any::<prop::sample::Index>(), any::<u8>(), any::<u8>()),
        1..6,
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    #[test]
    fn fuzz_ssd_and_ssv(seed in any::<prop::sample::Index>(), ssd_edits in edits(), ssv_edits in edits()) {
        let seeds = seeds();
        let (ssd, ssv) = &seeds[seed.index(seeds.len())];
        let ssd = mutate(ssd, &ssd_edits);
        let ssv = mutate(ssv, &ssv_edits);
        let _ = read_ssv_text(&ssv);
        let read_source = |_: &str| Ok(ssv.clone());
        if let Ok((system, _problems)) = read_ssd_text_with_problems(&ssd, &read_source) {
            let _ = check::structural_problems(&system, true);
            let _ = check::interface_problems(&system, &vec![None; system.components.len()]);
            let _ = ssd_xml(&system, None);
        }
    }

    #[test]
    fn fuzz_input_csv(
        header in prop::sample::select(vec!["time,a.x,b.y", "\"time\",\"a.x\"", "time", "", "t,,"]),
        rows in proptest::collection::vec(
            proptest::collection::vec(
                prop_oneof![
                    any::<f64>().prop_map(|v| format!("{v}")),
                    Just("NaN".to_string()),
                    Just("inf".to_string()),
                    Just("x".to_string()),
                    Just(String::new()),
                ],
                0..4,
            ),
            0..8,
        ),
        times in proptest::collection::vec(any::<f64>(), 1..4),
    ) {
        let mut text = format!("{header}\n");
        for row in &rows {
            text.push_str(&row.join(","));
            text.push('\n');
        }
        let file = tempfile::NamedTempFile::new().unwrap();
        std::fs::write(file.path(), &text).unwrap();
        if let Ok(table) = InputTable::read(file.path()) {
            for index in 0..table.names().len() {
                for &time in &times {
                    let _ = table.value(index, time, true);
                    let _ = table.value(index, time, false);
                }
            }
        }
    }
}

//! Fuzz target "modelDescription XML" (issue 9): mutations of the repository's own model
//! descriptions (the golden files of the three FMUs and the test FMUs' hand-written XML) never panic
//! the reader; what reads also validates, writes and hashes without a panic, and what it writes
//! reads again. Cases: `PROPTEST_CASES` (default 2000); see docs/fuzz.md for longer runs.

use model_description::{ModelDescription, guid_for};
use proptest::prelude::*;

fn seeds() -> Vec<String> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut seeds = Vec::new();
    for folder in [root.to_path_buf(), root.join("../pamsim/tests/c")] {
        let Ok(entries) = std::fs::read_dir(&folder) else {
            continue;
        };
        let mut paths: Vec<_> = entries.flatten().map(|e| e.path()).collect();
        paths.sort();
        for path in paths {
            if path.extension().is_some_and(|e| e == "xml") {
                seeds.push(std::fs::read_to_string(path).unwrap());
            }
        }
    }
    assert!(
        seeds.len() >= 3,
        "the seed corpus is the repository's XML files"
    );
    seeds
}

/// Text-level mutations that reach the deserializer's corners: cut, duplicate, insert, overwrite.
#[derive(Debug, Clone)]
enum Mutation {
    Cut(prop::sample::Index, prop::sample::Index),
    Duplicate(prop::sample::Index, prop::sample::Index),
    Insert(prop::sample::Index, String),
    Byte(prop::sample::Index, u8),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let snippets = prop::sample::select(vec![
        "<",
        ">",
        "\"",
        "=",
        "/>",
        "</ScalarVariable>",
        "<Real start=\"1e999\"/>",
        " valueReference=\"4294967296\"",
        " causality=\"bogus\"",
        "<Unknown index=\"0\"/>",
        "&amp;",
        "&bogus;",
        "<![CDATA[x]]>",
        " start=\"NaN\"",
        "\u{0}",
        "\u{ffff}",
    ]);
    let index = any::<prop::sample::Index>;
    prop_oneof![
        (index(), index()).prop_map(|(a, b)| Mutation::Cut(a, b)),
        (index(), index()).prop_map(|(a, b)| Mutation::Duplicate(a, b)),
        (index(), snippets).prop_map(|(a, s)| Mutation::Insert(a, s.to_string())),
        (index(), any::<u8>()).prop_map(|(a, b)| Mutation::Byte(a, b)),
    ]
}

fn apply(mut bytes: Vec<u8>, mutation: &Mutation) -> Vec<u8> {
    let n = bytes.len().max(1);
    match mutation {
        Mutation::Cut(a, b) => {
            let (a, b) = (a.index(n), b.index(n));
            let (a, b) = (a.min(b), a.max(b));
            if b <= bytes.len() {
                bytes.drain(a..b.min(a + 200));
            }
        }
        Mutation::Duplicate(a, b) => {
            let (a, b) = (a.index(n), b.index(n));
            let (a, b) = (a.min(b), a.max(b).min(a.min(b) + 400));
            if b <= bytes.len() {
                let piece = bytes[a..b].to_vec();
                bytes.splice(a..a, piece);
            }
        }
        Mutation::Insert(a, text) => {
            let a = a.index(bytes.len() + 1);
            bytes.splice(a..a, text.bytes());
        }
        Mutation::Byte(a, b) => {
            if !bytes.is_empty() {
                let a = a.index(bytes.len());
                bytes[a] = *b;
            }
        }
    }
    bytes
}

fn cases() -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(2000)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    #[test]
    fn fuzz_model_description_xml(
        seed in any::<prop::sample::Index>(),
        mutations in proptest::collection::vec(mutation(), 1..5),
    ) {
        let seeds = seeds();
        let mut bytes = seeds[seed.index(seeds.len())].clone().into_bytes();
        for m in &mutations {
            bytes = apply(bytes, m);
        }
        let text = String::from_utf8_lossy(&bytes);
        if let Ok(description) = ModelDescription::from_xml(&text) {
            let _ = description.validate();
            let written = description.to_xml();
            let _ = guid_for("fuzz", &description);
            prop_assert!(ModelDescription::from_xml(&written).is_ok(), "{}", written);
        }
    }
}

/// The FMI 3.0 descriptions of the Reference FMUs (third-party data beside the repository, see
/// `tests/fmi3_corpus.rs`): the seeds of the FMI 3.0 reader's target.
fn fmi3_seeds() -> Vec<String> {
    let folder = std::env::var_os("FMI_CORPUS")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| {
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/fmi-corpus")
        })
        .join("reference-fmus-0.0.41/fmi3");
    let mut paths: Vec<_> = std::fs::read_dir(&folder)
        .unwrap_or_else(|e| panic!("{}: {e}", folder.display()))
        .flatten()
        .map(|e| e.path().join("modelDescription.xml"))
        .collect();
    paths.sort();
    paths
        .iter()
        .map(|p| std::fs::read_to_string(p).unwrap())
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    /// Fuzz target "FMI 3.0 modelDescription XML" (issue 16): mutations of the Reference FMUs'
    /// FMI 3.0 descriptions never panic the version dispatch, the FMI 3.0 reader (fmi-schema's
    /// types included) or its validation.
    #[test]
    fn fuzz_fmi3_model_description_xml(
        seed in any::<prop::sample::Index>(),
        mutations in proptest::collection::vec(mutation(), 1..5),
    ) {
        let seeds = fmi3_seeds();
        let mut bytes = seeds[seed.index(seeds.len())].clone().into_bytes();
        for m in &mutations {
            bytes = apply(bytes, m);
        }
        let text = String::from_utf8_lossy(&bytes);
        if let Ok(description) = model_description::read(&text) {
            let _ = description.validation(None);
            let _ = description.validation(Some(model_description::Interface::ModelExchange));
        }
    }
}

/// Every prefix of every FMI 3.0 seed (a file cut anywhere, as a truncated archive member would
/// be) is refused or read without a panic: the element readers of fmi-schema unwrap the next
/// XML token, which a cut file may not have.
#[test]
fn every_prefix_of_an_fmi3_description_reads_without_a_panic() {
    for seed in fmi3_seeds() {
        for cut in (0..seed.len()).filter(|&i| seed.is_char_boundary(i)) {
            if let Ok(description) = model_description::read(&seed[..cut]) {
                let _ = description.validation(None);
            }
        }
    }
}

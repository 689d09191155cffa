//! Issue 20, finding 13: a serialized FMU state with a valid checksum but crafted values (a substep
//! of 1e-10 s made one doStep(0.01) run 10.6 s before failing; its message printed a 330-digit
//! number) is refused by fmi2DeSerializeFMUstate, with a message that names the value and its limit
//! in a few digits, and the instance is left as it was.

use fmi2_export::CoSimModel;
use fmi2_export::sys::*;
use fmi2_testkit::Instance;
use fmu_plant as _;

fn guid() -> String {
    pam_arm_fmi::PlantModel::interface().guid().to_string()
}

/// The checksum (the last 16 bytes: the first 16 of a SHA-256 of everything before) made valid.
fn reseal(mut bytes: Vec<u8>) -> Vec<u8> {
    use sha2::{Digest, Sha256};
    let n = bytes.len() - 16;
    let checksum = Sha256::digest(&bytes[..n]);
    bytes[n..].copy_from_slice(&checksum[..16]);
    bytes
}

/// `bytes` with every occurrence of the f64 `from` (little endian, as bincode writes it) replaced.
fn replace_f64(bytes: &[u8], from: f64, to: f64) -> (Vec<u8>, usize) {
    let (from, to) = (from.to_le_bytes(), to.to_le_bytes());
    let mut out = bytes.to_vec();
    let mut count = 0;
    let mut k = 0;
    while k + 8 <= out.len() {
        if out[k..k + 8] == from {
            out[k..k + 8].copy_from_slice(&to);
            count += 1;
            k += 8;
        } else {
            k += 1;
        }
    }
    (out, count)
}

fn longest_digit_run(text: &str) -> usize {
    text.split(|c: char| !c.is_ascii_digit())
        .map(str::len)
        .max()
        .unwrap_or(0)
}

fn vr(name: &str) -> u32 {
    let md = pam_arm_fmi::PlantModel::interface().model_description();
    md.variable(name).unwrap().value_reference
}

fn substep() -> f64 {
    pam_arm::Plant::new(pam_arm::PlantParameters::default())
        .unwrap()
        .substep_limit_s()
}

/// The state of a plant after 0.5 s, one of its values (`from`, read from the instance) crafted,
/// deserialized into a fresh instance.
fn deserialize_crafted(from: impl Fn(&Instance) -> f64, to: f64) -> (fmi2Status, String) {
    let inst = Instance::new("plant", &guid(), None).unwrap();
    assert_eq!(inst.initialize(&[], 100.0), fmi2Status_fmi2OK);
    for k in 0..50 {
        assert_eq!(inst.step(k as f64 * 0.01, 0.01), fmi2Status_fmi2OK);
    }
    let from = from(&inst);
    let state = inst.get_state();
    let bytes: Vec<u8> = inst
        .serialize_state(&state)
        .iter()
        .map(|&b| b as u8)
        .collect();
    inst.free_state(state);
    let (crafted, count) = replace_f64(&bytes, from, to);
    assert!(count >= 1, "{from} is not in the serialized state");
    let fresh = Instance::new("fresh", &guid(), None).unwrap();
    let crafted: Vec<fmi2Byte> = reseal(crafted).iter().map(|&b| b as fmi2Byte).collect();
    let (status, restored) = fresh.deserialize_state(&crafted);
    let text = fresh.recorder.text();
    if status == fmi2Status_fmi2OK {
        fresh.free_state(restored);
    } else {
        assert!(restored.is_null());
    }
    (status, text)
}

#[test]
fn a_crafted_substep_is_refused_at_deserialization_naming_the_value_and_its_limit() {
    // The untouched bytes (resealed) are accepted: the check refuses only the crafted value.
    let (status, text) = deserialize_crafted(|_| substep(), substep());
    assert_eq!(status, fmi2Status_fmi2OK, "{text}");
    let (status, text) = deserialize_crafted(|_| substep(), 1e-10);
    assert_eq!(status, fmi2Status_fmi2Error, "{text}");
    assert!(
        text.contains("restored plant state: substep_limit_s = 1e-10 is not ")
            && text.contains("what its parameters give"),
        "{text}"
    );
    assert!(longest_digit_run(&text) < 20, "{text}");
}

#[test]
fn a_crafted_tiny_huge_or_nan_value_is_refused_in_a_few_digits() {
    for crafted in [5e-324, 1.7e308, f64::NAN] {
        let (status, text) = deserialize_crafted(|_| substep(), crafted);
        assert_eq!(status, fmi2Status_fmi2Error, "{text}");
        assert!(text.contains("substep_limit_s = "), "{text}");
        assert!(longest_digit_run(&text) < 20, "{crafted}: {text}");
    }
}

#[test]
fn a_crafted_chamber_pressure_is_refused_against_twice_the_supply() {
    let pressure = |inst: &Instance| inst.get_reals(&[vr("muscle[2].a.pressure")])[0];
    let (status, text) = deserialize_crafted(pressure, 1e300);
    assert_eq!(status, fmi2Status_fmi2Error, "{text}");
    assert!(
        text.contains("axis 2 ") && text.contains(" = 1e300 is outside [0, 1000000] Pa"),
        "{text}"
    );
}

//! Serialized FMU states: `magic | format version | GUID | payload | checksum`.
//!
//! Layout (little endian): 8 bytes magic `PAMFMUST`, u32 format version, u32 GUID length, the GUID,
//! u64 payload length, the payload (bincode of the instance snapshot), 16 bytes of SHA-256 over all
//! bytes before it. Foreign, truncated or corrupt bytes are refused with the reason.

use sha2::{Digest, Sha256};

use crate::CoSimModel;
use crate::instance::Snapshot;
use crate::state::{Function, State};

const MAGIC: &[u8; 8] = b"PAMFMUST";
/// Version of the byte layout, the envelope's and the models' payloads alike (the GUID changes only
/// with the interface, not with a model's internal state); bump when either changes. 2: the plant's
/// state carries the Rosenbrock-W Jacobian kept while a joint rests in an end stop. 3: Model Exchange
/// (the states EventMode and ContinuousTimeMode; the plant's sampled disturbances and the models'
/// count of sample instants). 4: the plant's drift and wearer's torque are knot processes (pam-arm
/// `disturbances::smooth`: their windows and generators replace the per-call values).
pub(crate) const FORMAT_VERSION: u32 = 4;
const CHECKSUM_LEN: usize = 16;

pub(crate) fn serialize<M: CoSimModel>(snapshot: &Snapshot<M>) -> Result<Vec<u8>, String> {
    let guid = M::interface().guid().as_bytes();
    let payload =
        bincode::serialize(snapshot).map_err(|e| format!("the state does not serialize: {e}"))?;
    let mut bytes = Vec::with_capacity(8 + 4 + 4 + guid.len() + 8 + payload.len() + CHECKSUM_LEN);
    bytes.extend_from_slice(MAGIC);
    bytes.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    bytes.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    bytes.extend_from_slice(guid);
    bytes.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    bytes.extend_from_slice(&payload);
    let checksum = Sha256::digest(&bytes);
    bytes.extend_from_slice(&checksum[..CHECKSUM_LEN]);
    Ok(bytes)
}

fn take<'a>(bytes: &mut &'a [u8], n: usize, what: &str) -> Result<&'a [u8], String> {
    if bytes.len() < n {
        return Err(format!(
            "serialized state is truncated: {what} needs {n} bytes, {} are left",
            bytes.len()
        ));
    }
    let (head, tail) = bytes.split_at(n);
    *bytes = tail;
    Ok(head)
}

pub(crate) fn deserialize<M: CoSimModel>(all: &[u8]) -> Result<Snapshot<M>, String> {
    let mut rest = all;
    if take(&mut rest, 8, "the magic")? != MAGIC {
        return Err(
            "these bytes are not a serialized FMU state of this toolkit (wrong magic)".into(),
        );
    }
    let version = u32::from_le_bytes(
        take(&mut rest, 4, "the format version")?
            .try_into()
            .expect("4 bytes"),
    );
    if version != FORMAT_VERSION {
        return Err(format!(
            "serialized state has format version {version}, this FMU reads version {FORMAT_VERSION}"
        ));
    }
    let guid_len = u32::from_le_bytes(
        take(&mut rest, 4, "the GUID length")?
            .try_into()
            .expect("4 bytes"),
    ) as usize;
    let guid = take(&mut rest, guid_len, "the GUID")?;
    let expected = M::interface().guid();
    if guid != expected.as_bytes() {
        return Err(format!(
            "serialized state belongs to GUID {}, this FMU is {expected}",
            String::from_utf8_lossy(guid)
        ));
    }
    let payload_len = u64::from_le_bytes(
        take(&mut rest, 8, "the payload length")?
            .try_into()
            .expect("8 bytes"),
    );
    let payload_len = usize::try_from(payload_len)
        .map_err(|_| "payload length does not fit in memory".to_string())?;
    let payload = take(&mut rest, payload_len, "the payload")?;
    let checksum = take(&mut rest, CHECKSUM_LEN, "the checksum")?;
    if !rest.is_empty() {
        return Err(format!(
            "serialized state has {} bytes after its checksum",
            rest.len()
        ));
    }
    let covered = &all[..all.len() - CHECKSUM_LEN];
    if Sha256::digest(covered)[..CHECKSUM_LEN] != *checksum {
        return Err("serialized state is corrupt: the checksum does not match".into());
    }
    // bincode::serialize's layout (fixint, little endian), and the payload is the snapshot whole:
    // bytes after it were accepted (issue 20 finding 18).
    use bincode::Options;
    let snapshot: Snapshot<M> = bincode::DefaultOptions::new()
        .with_fixint_encoding()
        .reject_trailing_bytes()
        .deserialize(payload)
        .map_err(|e| format!("serialized state does not decode: {e}"))?;
    check_snapshot::<M>(&snapshot)?;
    Ok(snapshot)
}

/// A state with a valid checksum may still be crafted: it must hold a mode in which an FMU state can
/// be taken (never StepInProgress or Fatal, issue 9 item 11), one value per variable of this
/// interface, finite Reals and a clock with a finite time.
fn check_snapshot<M: CoSimModel>(snapshot: &Snapshot<M>) -> Result<(), String> {
    if !Function::GetFmuState.allowed_in(snapshot.state) {
        return Err(format!(
            "serialized state is in mode {:?}, in which no FMU state can be taken",
            snapshot.state
        ));
    }
    let expected = M::interface().start_values();
    let counts = [
        ("Real", snapshot.values.reals.len(), expected.reals.len()),
        (
            "Integer",
            snapshot.values.integers.len(),
            expected.integers.len(),
        ),
        (
            "Boolean",
            snapshot.values.booleans.len(),
            expected.booleans.len(),
        ),
        (
            "String",
            snapshot.values.strings.len(),
            expected.strings.len(),
        ),
    ];
    for (kind, got, wanted) in counts {
        if got != wanted {
            return Err(format!(
                "serialized state holds {got} {kind} values, this FMU has {wanted}"
            ));
        }
    }
    if let Some(vr) = snapshot.values.reals.iter().position(|v| !v.is_finite()) {
        return Err(format!(
            "serialized state holds a non-finite Real value (value reference {vr})"
        ));
    }
    let clock = &snapshot.clock;
    if !(clock.start_time.is_finite()
        && clock.base_time.is_finite()
        && clock.step.is_finite()
        && clock.step >= 0.0
        && clock.time().is_finite()
        && clock.stop_time.is_none_or(f64::is_finite))
    {
        return Err("serialized state holds a clock with a non-finite time or step".into());
    }
    if matches!(snapshot.state, State::StepComplete | State::StepFailed) && snapshot.model.is_none()
    {
        return Err(format!(
            "serialized state is in mode {:?} without a model",
            snapshot.state
        ));
    }
    Ok(())
}

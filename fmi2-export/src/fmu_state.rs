//! fmi2GetFMUstate / fmi3GetFMUState and their families, written once for both standards: the
//! same [`Snapshot`], the same serialized bytes (format, GUID of the table, checksum), so a state
//! serialized by one standard's FMU of a model restores in the other's. The C signatures of the two
//! standards are the same but for the byte type (`char` / `uint8_t`), which is generic here.

use std::ffi::c_void;

use crate::CoSimModel;
use crate::component::{Component, with_instance};
use crate::ffi::{OK, Status, input_slice, output_slice};
use crate::instance::{Refusal, Snapshot};
use crate::snapshot;
use crate::state::{Function, Standard};

/// FMU state functions of a model whose interface declares `canGetAndSetFMUstate="false"` (see
/// [`crate::InterfaceBuilder::capabilities`]) are refused with the model's reason, before anything
/// is touched.
fn capable<M: CoSimModel>(comp: &Component<M>, function: Function) -> Result<(), Refusal> {
    if M::interface().can_get_and_set_fmu_state() {
        return Ok(());
    }
    let standard = comp.standard();
    let flag = match standard {
        Standard::Fmi2 => "canGetAndSetFMUstate",
        Standard::Fmi3 => "canGetAndSetFMUState",
    };
    Err(Refusal::error(format!(
        "{} is not supported: this FMU declares {flag}=\"false\" ({})",
        function.name_in(standard),
        M::interface().state_refusal_reason()
    )))
}

/// Runs an FMU-state function: the guard, then the capability, then `body`.
///
/// # Safety
/// `c` as in [`with_instance`].
unsafe fn with_states<M: CoSimModel>(
    c: *mut c_void,
    function: Function,
    body: impl FnOnce(&mut Component<M>) -> Result<(), Refusal>,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, function, |comp| {
            capable(comp, function)?;
            body(comp).map(|()| OK)
        })
    }
}

/// The standard's byte pointer (`char*` or `uint8_t*`) as bytes.
fn byte_pointer<B>(bytes: *mut B) -> *mut u8 {
    const { assert!(std::mem::size_of::<B>() == 1) };
    bytes.cast()
}

/// Stores `snapshot` as a new state (when `*state` is NULL) or over the one `*state` points to.
///
/// # Safety
/// `state` NULL or valid.
unsafe fn store<M>(
    comp: &mut Component<M>,
    state: *mut *mut c_void,
    snapshot: Snapshot<M>,
) -> Result<(), Refusal> {
    if state.is_null() {
        return Err(Refusal::error(format!(
            "{} is NULL",
            comp.standard().fmu_state()
        )));
    }
    // SAFETY: non-NULL and valid by the contract.
    unsafe {
        if (*state).is_null() {
            *state = comp.adopt_state(snapshot);
        } else {
            *comp.own_state(*state)? = snapshot;
        }
    }
    Ok(())
}

/// `fmi2GetFMUstate` / `fmi3GetFMUState`: a new state, or the one `*state` points to overwritten.
///
/// # Safety
/// `c` as in [`with_instance`]; `state` NULL or valid, `*state` NULL or a state of this model.
pub unsafe fn get_fmu_state<M: CoSimModel>(c: *mut c_void, state: *mut *mut c_void) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_states::<M>(c, Function::GetFmuState, |comp| {
            let saved = comp.inner.snapshot.clone();
            store(comp, state, saved)
        })
    }
}

/// `fmi2SetFMUstate` / `fmi3SetFMUState`: restores everything, the state of the state machine
/// included; a Model Exchange instance computes its outputs again before they are read.
///
/// # Safety
/// `c` as in [`with_instance`]; `state` NULL or a state of this model.
pub unsafe fn set_fmu_state<M: CoSimModel>(c: *mut c_void, state: *mut c_void) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_states::<M>(c, Function::SetFmuState, |comp| {
            comp.inner.snapshot = comp.own_state(state)?.clone();
            comp.inner.stale = comp.inner.model_exchange();
            Ok(())
        })
    }
}

/// `fmi2FreeFMUstate` / `fmi3FreeFMUState`.
///
/// # Safety
/// `c` as in [`with_instance`]; `state` NULL or valid, `*state` NULL or a state of this model.
pub unsafe fn free_fmu_state<M: CoSimModel>(c: *mut c_void, state: *mut *mut c_void) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_states::<M>(c, Function::FreeFmuState, |comp| {
            if !state.is_null() && !(*state).is_null() {
                comp.release_state(*state)?;
                *state = std::ptr::null_mut();
            }
            Ok(())
        })
    }
}

/// `fmi2SerializedFMUstateSize` / `fmi3SerializedFMUStateSize`.
///
/// # Safety
/// `c` as in [`with_instance`]; `state` NULL or a state of this model; `size` NULL or valid.
pub unsafe fn serialized_fmu_state_size<M: CoSimModel>(
    c: *mut c_void,
    state: *mut c_void,
    size: *mut usize,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_states::<M>(c, Function::SerializedFmuStateSize, |comp| {
            if size.is_null() {
                return Err(Refusal::error("size is NULL"));
            }
            let bytes = snapshot::serialize(&*comp.own_state(state)?).map_err(Refusal::error)?;
            *size = bytes.len();
            Ok(())
        })
    }
}

/// `fmi2SerializeFMUstate` / `fmi3SerializeFMUState`: `size` must be at least the serialized size.
///
/// # Safety
/// `c` as in [`with_instance`]; `state` NULL or a state of this model; `bytes` NULL or `size`
/// writable bytes (of the standard's one-byte type).
pub unsafe fn serialize_fmu_state<M: CoSimModel>(
    c: *mut c_void,
    state: *mut c_void,
    bytes: *mut impl Sized,
    size: usize,
) -> Status {
    let bytes = byte_pointer(bytes);
    // SAFETY: forwarded contract.
    unsafe {
        with_states::<M>(c, Function::SerializeFmuState, |comp| {
            let serialized =
                snapshot::serialize(&*comp.own_state(state)?).map_err(Refusal::error)?;
            if size < serialized.len() {
                return Err(Refusal::error(format!(
                    "the buffer has {size} bytes, the serialized state needs {}",
                    serialized.len()
                )));
            }
            let out = output_slice(bytes, serialized.len(), "serializedState")?;
            out.copy_from_slice(&serialized);
            Ok(())
        })
    }
}

/// `fmi2DeSerializeFMUstate` / `fmi3DeserializeFMUState`: refuses foreign, truncated or corrupt
/// bytes and leaves the instance as it was.
///
/// # Safety
/// `c` as in [`with_instance`]; `bytes` NULL or `size` readable bytes; `state` NULL or valid,
/// `*state` NULL or a state of this model.
pub unsafe fn deserialize_fmu_state<M: CoSimModel>(
    c: *mut c_void,
    bytes: *const impl Sized,
    size: usize,
    state: *mut *mut c_void,
) -> Status {
    let bytes = byte_pointer(bytes.cast_mut()).cast_const();
    // SAFETY: forwarded contract.
    unsafe {
        with_states::<M>(c, Function::DeserializeFmuState, |comp| {
            if state.is_null() {
                return Err(Refusal::error(format!(
                    "{} is NULL",
                    comp.standard().fmu_state()
                )));
            }
            let data = input_slice(bytes, size, "serializedState")?;
            let restored: Snapshot<M> = snapshot::deserialize::<M>(data).map_err(Refusal::error)?;
            store(comp, state, restored)
        })
    }
}

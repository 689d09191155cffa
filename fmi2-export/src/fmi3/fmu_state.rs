//! fmi3GetFMUState and its family over the shared snapshot code: the same [`Snapshot`], the same
//! serialized bytes (format, GUID of the table, checksum) as the FMI 2.0 glue, so a state serialized
//! by one standard's FMU of a model restores in the other's.

use fmi_sys::fmi3::*;

use super::glue::{OK, input_slice, output_slice, with_instance};
use super::state::Function;
use crate::CoSimModel;
use crate::instance::{Refusal, Snapshot};
use crate::snapshot;

/// FMU state functions of a model whose interface declares `canGetAndSetFMUState="false"` are refused
/// with the model's reason, before anything is touched.
fn capable<M: CoSimModel>(function: Function) -> Result<(), Refusal> {
    if M::interface().can_get_and_set_fmu_state() {
        Ok(())
    } else {
        Err(Refusal::error(format!(
            "{} is not supported: this FMU declares canGetAndSetFMUState=\"false\" ({})",
            function.name(),
            M::interface().state_refusal_reason()
        )))
    }
}

/// `fmi3GetFMUState`: a new state, or the one `*state` points to overwritten.
///
/// # Safety
/// `instance` as in [`with_instance`]; `state` NULL or valid, `*state` NULL or a state of this model.
pub unsafe fn get_fmu_state<M: CoSimModel>(
    instance: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(instance, Function::GetFmuState, |comp| {
            capable::<M>(Function::GetFmuState)?;
            if state.is_null() {
                return Err(Refusal::error("FMUState is NULL"));
            }
            let saved = comp.inner.snapshot.clone();
            if (*state).is_null() {
                *state = comp.adopt_state(saved);
            } else {
                *comp.own_state(*state)? = saved;
            }
            Ok(OK)
        })
    }
}

/// `fmi3SetFMUState`: restores everything, the state of the state machine included.
///
/// # Safety
/// `instance` as in [`with_instance`]; `state` NULL or a state of this model.
pub unsafe fn set_fmu_state<M: CoSimModel>(
    instance: fmi3Instance,
    state: fmi3FMUState,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(instance, Function::SetFmuState, |comp| {
            capable::<M>(Function::SetFmuState)?;
            comp.inner.snapshot = comp.own_state(state)?.clone();
            Ok(OK)
        })
    }
}

/// `fmi3FreeFMUState`.
///
/// # Safety
/// `instance` as in [`with_instance`]; `state` NULL or valid, `*state` NULL or a state of this model.
pub unsafe fn free_fmu_state<M: CoSimModel>(
    instance: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(instance, Function::FreeFmuState, |comp| {
            capable::<M>(Function::FreeFmuState)?;
            if !state.is_null() && !(*state).is_null() {
                comp.own_state(*state)?;
                let pointer = (*state).cast::<Snapshot<M>>();
                comp.states.retain(|p| *p != pointer);
                drop(Box::from_raw(pointer));
                *state = std::ptr::null_mut();
            }
            Ok(OK)
        })
    }
}

/// `fmi3SerializedFMUStateSize`.
///
/// # Safety
/// `instance` as in [`with_instance`]; `state` NULL or a state of this model; `size` NULL or valid.
pub unsafe fn serialized_fmu_state_size<M: CoSimModel>(
    instance: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(instance, Function::SerializedFmuStateSize, |comp| {
            capable::<M>(Function::SerializedFmuStateSize)?;
            if size.is_null() {
                return Err(Refusal::error("size is NULL"));
            }
            let bytes = snapshot::serialize(&*comp.own_state(state)?).map_err(Refusal::error)?;
            *size = bytes.len();
            Ok(OK)
        })
    }
}

/// `fmi3SerializeFMUState`: `size` must be at least fmi3SerializedFMUStateSize.
///
/// # Safety
/// `instance` as in [`with_instance`]; `state` NULL or a state of this model; `bytes` NULL or `size`
/// writable bytes.
pub unsafe fn serialize_fmu_state<M: CoSimModel>(
    instance: fmi3Instance,
    state: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(instance, Function::SerializeFmuState, |comp| {
            capable::<M>(Function::SerializeFmuState)?;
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
            Ok(OK)
        })
    }
}

/// `fmi3DeserializeFMUState`: refuses foreign, truncated or corrupt bytes and changes nothing then.
///
/// # Safety
/// `instance` as in [`with_instance`]; `bytes` NULL or `size` readable bytes; `state` NULL or valid,
/// `*state` NULL or a state of this model.
pub unsafe fn deserialize_fmu_state<M: CoSimModel>(
    instance: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(instance, Function::DeserializeFmuState, |comp| {
            capable::<M>(Function::DeserializeFmuState)?;
            if state.is_null() {
                return Err(Refusal::error("FMUState is NULL"));
            }
            let data = input_slice(bytes, size, "serializedState")?;
            let restored: Snapshot<M> = snapshot::deserialize::<M>(data).map_err(Refusal::error)?;
            if (*state).is_null() {
                *state = comp.adopt_state(restored);
            } else {
                *comp.own_state(*state)? = restored;
            }
            Ok(OK)
        })
    }
}

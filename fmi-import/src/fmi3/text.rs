//! FMI 3.0 String and Binary values (fmi3GetString/SetString, fmi3GetBinary/SetBinary with
//! their value sizes) and FMU states (fmi3Get/Set/FreeFMUState, serialisation).

use std::ffi::{CString, c_char};

use fmi_sys::fmi3::fmi3FMUState;

use super::Instance3;
use super::instance::MISSING;
use crate::call::Fmi2Call;
use crate::{Error, Result};

/// A saved FMI 3.0 FMU state, tied to the instance that saved it (only it restores, serialises
/// or frees it; a state not freed is freed with the instance).
#[derive(Debug)]
pub struct Fmu3State {
    pub(crate) pointer: fmi3FMUState,
    pub(crate) owner: u64,
}

// SAFETY: the state is an opaque handle that only its instance (Send, used by one thread at a
// time) dereferences.
unsafe impl Send for Fmu3State {}

impl Instance3 {
    /// fmi3GetString: the values of `references` (an array's elements one after the other),
    /// `count` values in all, copied out of the FMU's buffers at once.
    pub fn get_string(&mut self, references: &[u32], count: usize) -> Result<Vec<String>> {
        if references.is_empty() {
            return Ok(Vec::new());
        }
        let mut raw: Vec<*const c_char> = vec![std::ptr::null(); count];
        let (n, out) = (references.len(), raw.as_mut_ptr());
        // SAFETY: `references` holds `n`, `raw` `count` elements, both passed as such; the FMU
        // fills pointers to strings it owns until the next call into the instance.
        self.call(Fmi2Call::Fmi3Get, "fmi3GetString", |b, i| {
            match &b.fmi3GetString {
                Ok(f) => unsafe { f(i, references.as_ptr(), n, out, count) },
                Err(_) => MISSING,
            }
        })?;
        Ok(raw
            .into_iter()
            // SAFETY: null or NUL-terminated strings of the FMU, valid until the next call; copied now.
            .map(|pointer| unsafe { crate::logging::text(pointer) })
            .collect())
    }

    /// fmi3SetString: one value per element of `references`.
    pub fn set_string(&mut self, references: &[u32], values: &[&str]) -> Result<()> {
        if references.is_empty() {
            return Ok(());
        }
        let owned: Vec<CString> = (values.iter())
            .map(|v| crate::instance::c_string(v, "string value"))
            .collect::<Result<_>>()?;
        let pointers: Vec<*const c_char> = owned.iter().map(|s| s.as_ptr()).collect();
        let (n, count) = (references.len(), pointers.len());
        // SAFETY: `references` holds `n`, `pointers` `count` NUL-terminated strings that outlive
        // the call (the FMU copies them, FMI 3.0 section 2.2.6.2).
        self.call(Fmi2Call::Fmi3Set, "fmi3SetString", |b, i| {
            match &b.fmi3SetString {
                Ok(f) => unsafe { f(i, references.as_ptr(), n, pointers.as_ptr(), count) },
                Err(_) => MISSING,
            }
        })
    }

    /// fmi3GetBinary: the values (with their sizes) of `references`, `count` in all, copied.
    pub fn get_binary(&mut self, references: &[u32], count: usize) -> Result<Vec<Vec<u8>>> {
        if references.is_empty() {
            return Ok(Vec::new());
        }
        let mut sizes = vec![0usize; count];
        let mut raw: Vec<*const u8> = vec![std::ptr::null(); count];
        let (n, sizes_out, out) = (references.len(), sizes.as_mut_ptr(), raw.as_mut_ptr());
        // SAFETY: `references` holds `n`, `sizes` and `raw` `count` elements each, passed as such.
        self.call(Fmi2Call::Fmi3Get, "fmi3GetBinary", |b, i| {
            match &b.fmi3GetBinary {
                Ok(f) => unsafe { f(i, references.as_ptr(), n, sizes_out, out, count) },
                Err(_) => MISSING,
            }
        })?;
        Ok(raw
            .into_iter()
            .zip(sizes)
            .map(|(pointer, size)| {
                if pointer.is_null() || size == 0 {
                    Vec::new()
                } else {
                    // SAFETY: the FMU's buffer of `size` bytes, valid until the next call; copied now.
                    unsafe { std::slice::from_raw_parts(pointer, size) }.to_vec()
                }
            })
            .collect())
    }

    /// fmi3SetBinary: one value per element of `references`, each with its size.
    pub fn set_binary(&mut self, references: &[u32], values: &[&[u8]]) -> Result<()> {
        if references.is_empty() {
            return Ok(());
        }
        let sizes: Vec<usize> = values.iter().map(|v| v.len()).collect();
        let pointers: Vec<*const u8> = values.iter().map(|v| v.as_ptr()).collect();
        let (n, count) = (references.len(), values.len());
        // SAFETY: `references` holds `n`, `sizes` and `pointers` `count` elements; each pointer
        // has its size of readable bytes that outlive the call.
        self.call(Fmi2Call::Fmi3Set, "fmi3SetBinary", |b, i| {
            match &b.fmi3SetBinary {
                Ok(f) => unsafe {
                    f(
                        i,
                        references.as_ptr(),
                        n,
                        sizes.as_ptr(),
                        pointers.as_ptr(),
                        count,
                    )
                },
                Err(_) => MISSING,
            }
        })
    }

    fn require_state_support(&self, serialize: bool) -> Result<()> {
        let cs = self.fmu().description.co_simulation.as_ref();
        let (flag, can) = if serialize {
            (
                "canSerializeFMUState",
                cs.and_then(|c| c.can_serialize_fmu_state),
            )
        } else {
            (
                "canGetAndSetFMUState",
                cs.and_then(|c| c.can_get_and_set_fmu_state),
            )
        };
        if can != Some(true) {
            return Err(Error::Unsupported {
                instance: self.name().to_string(),
                what: format!("the FMU state ({flag} is not true)"),
            });
        }
        Ok(())
    }

    fn require_own_state(&self, state: &Fmu3State, function: &str) -> Result<()> {
        if state.owner != self.id() || !self.states().contains(&state.pointer) {
            return Err(Error::Usage(format!(
                "{}: {function}: the FMU state was not saved by this instance",
                self.name()
            )));
        }
        Ok(())
    }

    /// fmi3GetFMUState: a new saved state.
    pub fn get_fmu_state(&mut self) -> Result<Fmu3State> {
        self.require_state_support(false)?;
        let mut pointer: fmi3FMUState = std::ptr::null_mut();
        let out: *mut fmi3FMUState = &mut pointer;
        // SAFETY: valid instance; a null state asks the FMU for a new one, written to `out`.
        self.call(Fmi2Call::Fmi3State, "fmi3GetFMUState", |b, i| {
            match &b.fmi3GetFMUState {
                Ok(f) => unsafe { f(i, out) },
                Err(_) => MISSING,
            }
        })?;
        self.states_mut().push(pointer);
        Ok(Fmu3State {
            pointer,
            owner: self.id(),
        })
    }

    /// fmi3SetFMUState: restores a state this instance saved.
    pub fn set_fmu_state(&mut self, state: &Fmu3State) -> Result<()> {
        self.require_state_support(false)?;
        self.require_own_state(state, "fmi3SetFMUState")?;
        let pointer = state.pointer;
        // SAFETY: `pointer` came from fmi3GetFMUState of this instance and is not freed.
        self.call(Fmi2Call::Fmi3State, "fmi3SetFMUState", |b, i| {
            match &b.fmi3SetFMUState {
                Ok(f) => unsafe { f(i, pointer) },
                Err(_) => MISSING,
            }
        })
    }

    /// fmi3FreeFMUState.
    pub fn free_fmu_state(&mut self, state: Fmu3State) -> Result<()> {
        self.require_own_state(&state, "fmi3FreeFMUState")?;
        self.states_mut().retain(|p| *p != state.pointer);
        let mut pointer = state.pointer;
        let out: *mut fmi3FMUState = &mut pointer;
        // SAFETY: a state of this instance, freed once (it left the list above).
        self.call(Fmi2Call::Fmi3State, "fmi3FreeFMUState", |b, i| {
            match &b.fmi3FreeFMUState {
                Ok(f) => unsafe { f(i, out) },
                Err(_) => MISSING,
            }
        })
    }

    /// fmi3SerializedFMUStateSize + fmi3SerializeFMUState: the state as bytes.
    pub fn serialize_fmu_state(&mut self, state: &Fmu3State) -> Result<Vec<u8>> {
        self.require_state_support(true)?;
        self.require_own_state(state, "fmi3SerializeFMUState")?;
        let pointer = state.pointer;
        let mut size = 0usize;
        let size_out: *mut usize = &mut size;
        // SAFETY: a state of this instance; `size_out` points to a local.
        self.call(
            Fmi2Call::Fmi3State,
            "fmi3SerializedFMUStateSize",
            |b, i| match &b.fmi3SerializedFMUStateSize {
                Ok(f) => unsafe { f(i, pointer, size_out) },
                Err(_) => MISSING,
            },
        )?;
        let mut bytes = vec![0u8; size];
        let out = bytes.as_mut_ptr();
        // SAFETY: `bytes` holds the `size` bytes the FMU asked for.
        self.call(
            Fmi2Call::Fmi3State,
            "fmi3SerializeFMUState",
            |b, i| match &b.fmi3SerializeFMUState {
                Ok(f) => unsafe { f(i, pointer, out, size) },
                Err(_) => MISSING,
            },
        )?;
        Ok(bytes)
    }

    /// fmi3DeserializeFMUState: a new state of this instance from bytes it serialised.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> Result<Fmu3State> {
        self.require_state_support(true)?;
        let mut pointer: fmi3FMUState = std::ptr::null_mut();
        let out: *mut fmi3FMUState = &mut pointer;
        // SAFETY: `bytes` is readable for its length during the call; the new state goes to `out`.
        self.call(
            Fmi2Call::Fmi3State,
            "fmi3DeserializeFMUState",
            |b, i| match &b.fmi3DeserializeFMUState {
                Ok(f) => unsafe { f(i, bytes.as_ptr(), bytes.len(), out) },
                Err(_) => MISSING,
            },
        )?;
        self.states_mut().push(pointer);
        Ok(Fmu3State {
            pointer,
            owner: self.id(),
        })
    }
}

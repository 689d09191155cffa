//! FMU states of an FMI 2.0 [`Instance`]: fmi2GetFMUstate, fmi2SetFMUstate, fmi2FreeFMUstate,
//! each state tied to the instance that saved it.

use fmi_sys::fmi2::fmi2FMUstate;

use super::{FmuState, Instance};
use crate::call::Fmi2Call;
use crate::{Error, Result};

impl Instance {
    fn require_state_support(&self, function: &'static str) -> Result<()> {
        let exported = match function {
            "fmi2GetFMUstate" => self.fmu.binding.fmi2GetFMUstate.is_ok(),
            "fmi2SetFMUstate" => self.fmu.binding.fmi2SetFMUstate.is_ok(),
            _ => self.fmu.binding.fmi2FreeFMUstate.is_ok(),
        };
        if !self.can_get_and_set_state {
            return Err(Error::Unsupported {
                instance: self.name.clone(),
                what: format!("{function} (canGetAndSetFMUstate is false)"),
            });
        }
        if !exported {
            return Err(Error::Unsupported {
                instance: self.name.clone(),
                what: format!("{function} (not exported by the library)"),
            });
        }
        Ok(())
    }

    /// Refuses a state that this instance did not save, or that was freed: restoring a state of
    /// another instance or library is undefined behaviour in C.
    fn require_own_state(&self, state: &FmuState, function: &'static str) -> Result<()> {
        if state.owner != self.id || !self.states.contains(&state.pointer) {
            return Err(Error::Usage(format!(
                "{}: {function}: the FMU state was not saved by this instance",
                self.name
            )));
        }
        Ok(())
    }

    /// Saves the FMU state; refused cleanly when the FMU declares canGetAndSetFMUstate="false".
    pub fn get_fmu_state(&mut self) -> Result<FmuState> {
        self.require_state_support("fmi2GetFMUstate")?;
        self.refuse_if_failed("fmi2GetFMUstate")?;
        let mut pointer: fmi2FMUstate = std::ptr::null_mut();
        let out = &mut pointer as *mut fmi2FMUstate;
        self.call(
            Fmi2Call::GetFmuState,
            // SAFETY: valid component; a null state asks the FMU to allocate a new one.
            |binding, component| unsafe { binding.fmi2GetFMUstate(component, out) },
            || "FMUstate=NULL".into(),
        )?;
        self.states.push(pointer);
        Ok(FmuState {
            pointer,
            owner: self.id,
        })
    }

    /// Restores a state this instance saved; a state of another instance is refused.
    pub fn set_fmu_state(&mut self, state: &FmuState) -> Result<()> {
        self.require_state_support("fmi2SetFMUstate")?;
        self.refuse_if_failed("fmi2SetFMUstate")?;
        self.require_own_state(state, "fmi2SetFMUstate")?;
        let pointer = state.pointer;
        self.call(
            Fmi2Call::SetFmuState,
            // SAFETY: `pointer` was produced by fmi2GetFMUstate of this instance and not freed
            // (checked by require_own_state).
            |binding, component| unsafe { binding.fmi2SetFMUstate(component, pointer) },
            || format!("FMUstate={pointer:?}"),
        )
    }

    /// Frees a state this instance saved; a state of another instance is refused.
    pub fn free_fmu_state(&mut self, state: FmuState) -> Result<()> {
        self.require_state_support("fmi2FreeFMUstate")?;
        self.require_own_state(&state, "fmi2FreeFMUstate")?;
        self.states.retain(|p| *p != state.pointer);
        let mut pointer = state.pointer;
        let out = &mut pointer as *mut fmi2FMUstate;
        self.call(
            Fmi2Call::FreeFmuState,
            // SAFETY: the pointer came from fmi2GetFMUstate of this instance and is freed once (it
            // left the list above).
            |binding, component| unsafe { binding.fmi2FreeFMUstate(component, out) },
            || format!("FMUstate={:?}", state.pointer),
        )
    }
}

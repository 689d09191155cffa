//! The FMI 3.0 Co-Simulation state machine without Event Mode (standard section 4.2, figure of the
//! Co-Simulation states), as one table over the same [`State`]s as the FMI 2.0 glue: Step Mode is
//! [`State::StepComplete`]; a step that returned fmi3Discard leaves the instance in
//! [`State::StepFailed`], where only inspection, FMU states, fmi3Terminate, fmi3Reset and
//! fmi3FreeInstance are accepted.

use crate::state::State;

/// Every FMI 3.0 function that works on an instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Function {
    SetDebugLogging,
    FreeInstance,
    EnterInitializationMode,
    ExitInitializationMode,
    EnterEventMode,
    Terminate,
    Reset,
    /// Every fmi3Get{type} and fmi3GetClock.
    Get(&'static str),
    /// Every fmi3Set{type} and fmi3SetClock.
    Set(&'static str),
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializedFmuStateSize,
    SerializeFmuState,
    DeserializeFmuState,
    DoStep,
    /// A function of a capability this FMU does not declare (Event Mode, clocks, configuration
    /// mode, derivatives, Model Exchange, Scheduled Execution): refused in every state.
    Unsupported(&'static str),
}

const INSTANTIATED: u16 = State::Instantiated as u16;
const INIT: u16 = State::InitializationMode as u16;
const STEP_MODE: u16 = State::StepComplete as u16;
const FAILED: u16 = State::StepFailed as u16;
const TERMINATED: u16 = State::Terminated as u16;
const ERROR: u16 = State::Error as u16;
const FATAL: u16 = State::Fatal as u16;

/// Where an instance may be freed, reset, logged or have its FMU state read or written.
const SETTLED: u16 = INSTANTIATED | INIT | STEP_MODE | FAILED | TERMINATED | ERROR;
/// Where variables may be read.
const READABLE: u16 = INIT | STEP_MODE | FAILED | TERMINATED | ERROR;

impl Function {
    /// The C name, for log messages.
    pub fn name(self) -> String {
        match self {
            Function::SetDebugLogging => "fmi3SetDebugLogging".into(),
            Function::FreeInstance => "fmi3FreeInstance".into(),
            Function::EnterInitializationMode => "fmi3EnterInitializationMode".into(),
            Function::ExitInitializationMode => "fmi3ExitInitializationMode".into(),
            Function::EnterEventMode => "fmi3EnterEventMode".into(),
            Function::Terminate => "fmi3Terminate".into(),
            Function::Reset => "fmi3Reset".into(),
            Function::Get(kind) => format!("fmi3Get{kind}"),
            Function::Set(kind) => format!("fmi3Set{kind}"),
            Function::GetFmuState => "fmi3GetFMUState".into(),
            Function::SetFmuState => "fmi3SetFMUState".into(),
            Function::FreeFmuState => "fmi3FreeFMUState".into(),
            Function::SerializedFmuStateSize => "fmi3SerializedFMUStateSize".into(),
            Function::SerializeFmuState => "fmi3SerializeFMUState".into(),
            Function::DeserializeFmuState => "fmi3DeserializeFMUState".into(),
            Function::DoStep => "fmi3DoStep".into(),
            Function::Unsupported(name) => name.into(),
        }
    }

    /// The states in which the standard allows this call (for an FMU without Event Mode).
    pub fn allowed_states(self) -> u16 {
        match self {
            Function::SetDebugLogging => SETTLED,
            // Not allowed in Fatal by the standard, but freeing is the only way not to leak.
            Function::FreeInstance => SETTLED | FATAL,
            Function::EnterInitializationMode => INSTANTIATED,
            Function::ExitInitializationMode => INIT,
            // Event Mode is not used (hasEventMode="false"): the glue refuses it with a reason.
            Function::EnterEventMode => 0,
            Function::Terminate => STEP_MODE | FAILED,
            Function::Reset => SETTLED,
            Function::Get(_) => READABLE,
            Function::Set(_) => INSTANTIATED | INIT | STEP_MODE,
            Function::GetFmuState
            | Function::SetFmuState
            | Function::FreeFmuState
            | Function::SerializedFmuStateSize
            | Function::SerializeFmuState
            | Function::DeserializeFmuState => SETTLED,
            Function::DoStep => STEP_MODE,
            Function::Unsupported(_) => 0,
        }
    }

    /// Whether the call is allowed in `state`.
    pub fn allowed_in(self, state: State) -> bool {
        self.allowed_states() & (state as u16) != 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn do_step_only_in_step_mode() {
        assert!(!Function::DoStep.allowed_in(State::Instantiated));
        assert!(!Function::DoStep.allowed_in(State::InitializationMode));
        assert!(Function::DoStep.allowed_in(State::StepComplete));
        assert!(!Function::DoStep.allowed_in(State::StepFailed));
        assert!(!Function::DoStep.allowed_in(State::Error));
    }

    #[test]
    fn after_an_error_only_inspection_states_reset_and_free() {
        assert!(Function::Get("Float64").allowed_in(State::Error));
        assert!(Function::SetFmuState.allowed_in(State::Error));
        assert!(Function::Reset.allowed_in(State::Error));
        assert!(!Function::Set("Float64").allowed_in(State::Error));
        assert!(!Function::Terminate.allowed_in(State::Error));
        assert!(!Function::Reset.allowed_in(State::Fatal));
        assert!(Function::FreeInstance.allowed_in(State::Fatal));
    }

    #[test]
    fn undeclared_capabilities_are_refused_everywhere() {
        for state in [
            State::Instantiated,
            State::InitializationMode,
            State::StepComplete,
            State::Terminated,
        ] {
            assert!(!Function::EnterEventMode.allowed_in(state));
            assert!(!Function::Unsupported("fmi3GetClock").allowed_in(state));
        }
    }
}

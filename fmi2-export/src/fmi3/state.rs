//! The FMI 3.0 state machines of Co-Simulation without Event Mode (standard section 4.2) and Model
//! Exchange (section 3.2), as one table over the same [`Function`]s and states as the FMI 2.0
//! glue: Step Mode is [`crate::state::State::StepComplete`]; a step that returned fmi3Discard leaves the instance
//! in [`crate::state::State::StepFailed`], where only inspection, FMU states, fmi3Terminate, fmi3Reset and
//! fmi3FreeInstance are accepted. A Co-Simulation instance never enters Event Mode or
//! Continuous-Time Mode, a Model Exchange instance never Step Mode, so the two machines share the
//! states they have in common.

use std::borrow::Cow;

pub use crate::state::Function;
use crate::state::{
    COMPLETE, CONTINUOUS, ERROR, EVENT, FAILED, FATAL, INIT, INSTANTIATED, TERMINATED,
};

/// Step Mode is FMI 2.0's StepComplete.
const STEP_MODE: u16 = COMPLETE;

/// Where an instance may be freed, reset, logged or have its FMU state read or written.
const SETTLED: u16 =
    INSTANTIATED | INIT | STEP_MODE | FAILED | TERMINATED | ERROR | EVENT | CONTINUOUS;
/// Where variables and the Model Exchange vectors may be read.
const READABLE: u16 = INIT | STEP_MODE | FAILED | TERMINATED | ERROR | EVENT | CONTINUOUS;

/// The FMI 3.0 C name of a function, for log messages.
pub fn name(function: Function) -> Cow<'static, str> {
    let fmi3 = match function {
        Function::GetFmuState => "fmi3GetFMUState",
        Function::SetFmuState => "fmi3SetFMUState",
        Function::FreeFmuState => "fmi3FreeFMUState",
        Function::SerializedFmuStateSize => "fmi3SerializedFMUStateSize",
        Function::SerializeFmuState => "fmi3SerializeFMUState",
        Function::DeserializeFmuState => "fmi3DeserializeFMUState",
        Function::NewDiscreteStates => "fmi3UpdateDiscreteStates",
        Function::GetDerivatives => "fmi3GetContinuousStateDerivatives",
        Function::SetupExperiment | Function::EnterInitializationMode => {
            "fmi3EnterInitializationMode"
        }
        other => return other.name().replacen("fmi2", "fmi3", 1).into(),
    };
    fmi3.into()
}

/// The states in which FMI 3.0 allows the call (Co-Simulation without Event Mode, Model Exchange).
pub fn allowed_states(function: Function) -> u16 {
    match function {
        Function::SetDebugLogging => SETTLED,
        // Not allowed in Fatal by the standard, but freeing is the only way not to leak.
        Function::FreeInstance => SETTLED | FATAL,
        Function::EnterInitializationMode => INSTANTIATED,
        Function::ExitInitializationMode => INIT,
        // Co-Simulation has no Event Mode (hasEventMode="false"): in Step Mode the glue refuses it
        // with that reason.
        Function::EnterEventMode => STEP_MODE | CONTINUOUS,
        Function::Terminate => STEP_MODE | FAILED | EVENT | CONTINUOUS,
        Function::Reset => SETTLED,
        Function::Get3(_) => READABLE,
        Function::Set3(_) => INSTANTIATED | INIT | STEP_MODE | EVENT | CONTINUOUS,
        Function::GetFmuState
        | Function::SetFmuState
        | Function::FreeFmuState
        | Function::SerializedFmuStateSize
        | Function::SerializeFmuState
        | Function::DeserializeFmuState => SETTLED,
        Function::DoStep => STEP_MODE,
        Function::NewDiscreteStates | Function::EnterContinuousTimeMode => EVENT,
        Function::CompletedIntegratorStep | Function::SetContinuousStates => CONTINUOUS,
        Function::SetTime => EVENT | CONTINUOUS,
        Function::GetDerivatives | Function::GetEventIndicators | Function::GetContinuousStates => {
            INIT | EVENT | CONTINUOUS | TERMINATED | ERROR
        }
        Function::GetNominalsOfContinuousStates => {
            INSTANTIATED | INIT | EVENT | CONTINUOUS | TERMINATED | ERROR
        }
        Function::GetNumberOfContinuousStates | Function::GetNumberOfEventIndicators => SETTLED,
        Function::GetDirectionalDerivative => INIT | EVENT | CONTINUOUS | TERMINATED | ERROR,
        // FMI 2.0 functions FMI 3.0 does not have, and capabilities this FMU does not declare.
        Function::SetupExperiment
        | Function::GetReal
        | Function::GetInteger
        | Function::GetBoolean
        | Function::GetString
        | Function::SetReal
        | Function::SetInteger
        | Function::SetBoolean
        | Function::SetString
        | Function::SetRealInputDerivatives
        | Function::GetRealOutputDerivatives
        | Function::CancelStep
        | Function::GetStatus
        | Function::Unsupported(_) => 0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::Standard::Fmi3;
    use crate::state::State;

    fn allowed(function: Function, state: State) -> bool {
        function.check(Fmi3, state).is_ok()
    }

    #[test]
    fn do_step_only_in_step_mode() {
        assert!(!allowed(Function::DoStep, State::Instantiated));
        assert!(!allowed(Function::DoStep, State::InitializationMode));
        assert!(allowed(Function::DoStep, State::StepComplete));
        assert!(!allowed(Function::DoStep, State::StepFailed));
        assert!(!allowed(Function::DoStep, State::Error));
        assert!(!allowed(Function::DoStep, State::EventMode));
    }

    #[test]
    fn after_an_error_only_inspection_states_reset_and_free() {
        assert!(allowed(Function::Get3("fmi3GetFloat64"), State::Error));
        assert!(allowed(Function::SetFmuState, State::Error));
        assert!(allowed(Function::Reset, State::Error));
        assert!(!allowed(Function::Set3("fmi3SetFloat64"), State::Error));
        assert!(!allowed(Function::Terminate, State::Error));
        assert!(!allowed(Function::Reset, State::Fatal));
        assert!(allowed(Function::FreeInstance, State::Fatal));
    }

    #[test]
    fn model_exchange_modes() {
        assert!(allowed(Function::NewDiscreteStates, State::EventMode));
        assert!(!allowed(
            Function::NewDiscreteStates,
            State::ContinuousTimeMode
        ));
        assert!(allowed(
            Function::SetContinuousStates,
            State::ContinuousTimeMode
        ));
        assert!(!allowed(Function::SetContinuousStates, State::EventMode));
        assert!(!allowed(Function::GetDerivatives, State::Instantiated));
        assert!(allowed(Function::EnterEventMode, State::ContinuousTimeMode));
        assert!(!allowed(
            Function::CompletedIntegratorStep,
            State::StepComplete
        ));
        assert_eq!(
            name(Function::GetDerivatives),
            "fmi3GetContinuousStateDerivatives"
        );
        assert_eq!(name(Function::SetTime), "fmi3SetTime");
    }

    #[test]
    fn undeclared_capabilities_are_refused_everywhere() {
        for state in [
            State::Instantiated,
            State::InitializationMode,
            State::StepComplete,
            State::Terminated,
            State::EventMode,
        ] {
            let refusal = Function::Unsupported("fmi3GetClock")
                .check(Fmi3, state)
                .unwrap_err();
            assert!(refusal.message.starts_with("not supported"));
        }
    }
}

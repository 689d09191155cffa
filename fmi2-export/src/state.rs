//! The FMI 2.0 state machines of Co-Simulation (standard section 4.2.4) and Model Exchange
//! (section 3.2.3) as one table.
//!
//! Each function has a mask of the states in which it may be called; one guard checks it at the top of
//! every exported function. The masks follow the standard's tables of allowed calling sequences (also
//! used by the Modelica Association's Reference FMUs). A Co-Simulation instance never enters
//! `EventMode` or `ContinuousTimeMode`, a Model Exchange instance never `StepComplete`, so the two
//! machines share the states they have in common (Instantiated, InitializationMode, Terminated,
//! Error, Fatal) and nothing else.

/// A state of a Co-Simulation slave.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[repr(u16)]
pub enum State {
    /// After fmi2Instantiate, before fmi2EnterInitializationMode.
    Instantiated = 1 << 0,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode = 1 << 1,
    /// Initialized and ready for the next fmi2DoStep.
    StepComplete = 1 << 2,
    /// An asynchronous fmi2DoStep is running (never entered: this glue computes steps synchronously).
    StepInProgress = 1 << 3,
    /// fmi2DoStep returned fmi2Discard.
    StepFailed = 1 << 4,
    /// fmi2CancelStep was called.
    StepCanceled = 1 << 5,
    /// After fmi2Terminate.
    Terminated = 1 << 6,
    /// A function returned fmi2Error.
    Error = 1 << 7,
    /// A function returned fmi2Fatal: only fmi2FreeInstance is accepted.
    Fatal = 1 << 8,
    /// Model Exchange: after fmi2ExitInitializationMode or fmi2EnterEventMode (discrete updates).
    EventMode = 1 << 9,
    /// Model Exchange: after fmi2EnterContinuousTimeMode (the importer integrates).
    ContinuousTimeMode = 1 << 10,
}

/// Every function that works on an instance, of both standards (FMI 3.0 names in
/// [`crate::fmi3::state::name`]), that the guard checks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Function {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializedFmuStateSize,
    SerializeFmuState,
    DeserializeFmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
    /// FMI 3.0: fmi3GetNumberOfContinuousStates.
    GetNumberOfContinuousStates,
    /// FMI 3.0: fmi3GetNumberOfEventIndicators.
    GetNumberOfEventIndicators,
    /// FMI 3.0: an fmi3Get{type} (its C name).
    Get3(&'static str),
    /// FMI 3.0: an fmi3Set{type} (its C name).
    Set3(&'static str),
    /// FMI 3.0: a function of a capability this FMU does not declare (its C name): refused in
    /// every state.
    Unsupported(&'static str),
}

/// Which standard's C API a call came through: names and tables of allowed states differ.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Standard {
    /// `fmi2*`.
    Fmi2,
    /// `fmi3*`.
    Fmi3,
}

impl Standard {
    /// How the standard spells an FMU state in its messages.
    pub fn fmu_state(self) -> &'static str {
        match self {
            Standard::Fmi2 => "FMUstate",
            Standard::Fmi3 => "FMUState",
        }
    }
}

pub(crate) const INSTANTIATED: u16 = State::Instantiated as u16;
pub(crate) const INIT: u16 = State::InitializationMode as u16;
pub(crate) const COMPLETE: u16 = State::StepComplete as u16;
pub(crate) const IN_PROGRESS: u16 = State::StepInProgress as u16;
pub(crate) const FAILED: u16 = State::StepFailed as u16;
pub(crate) const CANCELED: u16 = State::StepCanceled as u16;
pub(crate) const TERMINATED: u16 = State::Terminated as u16;
pub(crate) const ERROR: u16 = State::Error as u16;
pub(crate) const FATAL: u16 = State::Fatal as u16;
pub(crate) const EVENT: u16 = State::EventMode as u16;
pub(crate) const CONTINUOUS: u16 = State::ContinuousTimeMode as u16;

/// Where an instance may be freed, reset, or have its FMU state read or written.
const SETTLED: u16 =
    INSTANTIATED | INIT | COMPLETE | FAILED | CANCELED | TERMINATED | ERROR | EVENT | CONTINUOUS;
/// Where variables may be read.
const READABLE: u16 = INIT | COMPLETE | FAILED | CANCELED | TERMINATED | ERROR | EVENT | CONTINUOUS;

impl Function {
    /// The C name, for log messages.
    pub fn name(self) -> &'static str {
        match self {
            Function::SetDebugLogging => "fmi2SetDebugLogging",
            Function::FreeInstance => "fmi2FreeInstance",
            Function::SetupExperiment => "fmi2SetupExperiment",
            Function::EnterInitializationMode => "fmi2EnterInitializationMode",
            Function::ExitInitializationMode => "fmi2ExitInitializationMode",
            Function::Terminate => "fmi2Terminate",
            Function::Reset => "fmi2Reset",
            Function::GetReal => "fmi2GetReal",
            Function::GetInteger => "fmi2GetInteger",
            Function::GetBoolean => "fmi2GetBoolean",
            Function::GetString => "fmi2GetString",
            Function::SetReal => "fmi2SetReal",
            Function::SetInteger => "fmi2SetInteger",
            Function::SetBoolean => "fmi2SetBoolean",
            Function::SetString => "fmi2SetString",
            Function::GetFmuState => "fmi2GetFMUstate",
            Function::SetFmuState => "fmi2SetFMUstate",
            Function::FreeFmuState => "fmi2FreeFMUstate",
            Function::SerializedFmuStateSize => "fmi2SerializedFMUstateSize",
            Function::SerializeFmuState => "fmi2SerializeFMUstate",
            Function::DeserializeFmuState => "fmi2DeSerializeFMUstate",
            Function::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Function::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Function::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Function::DoStep => "fmi2DoStep",
            Function::CancelStep => "fmi2CancelStep",
            Function::GetStatus => "fmi2GetStatus",
            Function::EnterEventMode => "fmi2EnterEventMode",
            Function::NewDiscreteStates => "fmi2NewDiscreteStates",
            Function::EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
            Function::CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
            Function::SetTime => "fmi2SetTime",
            Function::SetContinuousStates => "fmi2SetContinuousStates",
            Function::GetDerivatives => "fmi2GetDerivatives",
            Function::GetEventIndicators => "fmi2GetEventIndicators",
            Function::GetContinuousStates => "fmi2GetContinuousStates",
            Function::GetNominalsOfContinuousStates => "fmi2GetNominalsOfContinuousStates",
            Function::GetNumberOfContinuousStates => "fmi3GetNumberOfContinuousStates",
            Function::GetNumberOfEventIndicators => "fmi3GetNumberOfEventIndicators",
            Function::Get3(name) | Function::Set3(name) | Function::Unsupported(name) => name,
        }
    }

    /// The C name in `standard`, for log messages.
    pub fn name_in(self, standard: Standard) -> std::borrow::Cow<'static, str> {
        match standard {
            Standard::Fmi2 => self.name().into(),
            Standard::Fmi3 => crate::fmi3::state::name(self),
        }
    }

    /// The states in which `standard` allows this call.
    pub fn states_in(self, standard: Standard) -> u16 {
        match standard {
            Standard::Fmi2 => self.allowed_states(),
            Standard::Fmi3 => crate::fmi3::state::allowed_states(self),
        }
    }

    /// The guard at the top of every function: a refusal naming the function and the state, or
    /// "not supported" for a function no state allows.
    pub(crate) fn check(
        self,
        standard: Standard,
        state: State,
    ) -> Result<(), crate::instance::Refusal> {
        let allowed = self.states_in(standard);
        if allowed & (state as u16) != 0 {
            Ok(())
        } else if allowed == 0 {
            Err(crate::instance::Refusal::error(
                "not supported by this FMU (see its capability flags in modelDescription.xml)",
            ))
        } else {
            Err(crate::instance::Refusal::error(format!(
                "{} is not allowed in state {state:?}",
                self.name_in(standard)
            )))
        }
    }

    /// The states in which the standard allows this call.
    pub fn allowed_states(self) -> u16 {
        match self {
            Function::SetDebugLogging => SETTLED | IN_PROGRESS,
            // Not in the standard's table for Fatal, but freeing is the only way not to leak the instance.
            Function::FreeInstance => SETTLED | FATAL,
            Function::SetupExperiment | Function::EnterInitializationMode => INSTANTIATED,
            Function::ExitInitializationMode => INIT,
            Function::Terminate => COMPLETE | FAILED | EVENT | CONTINUOUS,
            Function::Reset => SETTLED,
            Function::GetReal
            | Function::GetInteger
            | Function::GetBoolean
            | Function::GetString => READABLE,
            Function::SetReal
            | Function::SetInteger
            | Function::SetBoolean
            | Function::SetString => INSTANTIATED | INIT | COMPLETE | EVENT | CONTINUOUS,
            Function::GetFmuState
            | Function::SetFmuState
            | Function::FreeFmuState
            | Function::SerializedFmuStateSize
            | Function::SerializeFmuState
            | Function::DeserializeFmuState => SETTLED,
            Function::GetDirectionalDerivative => READABLE,
            Function::SetRealInputDerivatives => INSTANTIATED | INIT | COMPLETE,
            Function::GetRealOutputDerivatives => COMPLETE | FAILED | CANCELED | TERMINATED | ERROR,
            Function::DoStep => COMPLETE,
            Function::CancelStep => IN_PROGRESS,
            Function::GetStatus => COMPLETE | IN_PROGRESS | FAILED | TERMINATED,
            Function::EnterEventMode => EVENT | CONTINUOUS,
            Function::NewDiscreteStates | Function::EnterContinuousTimeMode => EVENT,
            Function::CompletedIntegratorStep | Function::SetContinuousStates => CONTINUOUS,
            Function::SetTime => EVENT | CONTINUOUS,
            Function::GetEventIndicators | Function::GetContinuousStates => {
                INIT | EVENT | CONTINUOUS | TERMINATED | ERROR
            }
            Function::GetDerivatives => EVENT | CONTINUOUS | TERMINATED | ERROR,
            Function::GetNominalsOfContinuousStates => {
                INSTANTIATED | EVENT | CONTINUOUS | TERMINATED | ERROR
            }
            // Not FMI 2.0 functions.
            Function::GetNumberOfContinuousStates
            | Function::GetNumberOfEventIndicators
            | Function::Get3(_)
            | Function::Set3(_)
            | Function::Unsupported(_) => 0,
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
    fn do_step_only_after_initialization() {
        assert!(!Function::DoStep.allowed_in(State::Instantiated));
        assert!(!Function::DoStep.allowed_in(State::InitializationMode));
        assert!(Function::DoStep.allowed_in(State::StepComplete));
        assert!(!Function::DoStep.allowed_in(State::Error));
    }

    #[test]
    fn after_an_error_only_inspection_reset_and_free() {
        let allowed: Vec<&str> = ALL
            .iter()
            .filter(|f| f.allowed_in(State::Error))
            .map(|f| f.name())
            .collect();
        assert!(allowed.contains(&"fmi2GetReal"));
        assert!(allowed.contains(&"fmi2Reset"));
        assert!(allowed.contains(&"fmi2SetFMUstate"));
        assert!(!allowed.contains(&"fmi2SetReal"));
        assert!(!allowed.contains(&"fmi2DoStep"));
        assert!(!allowed.contains(&"fmi2Terminate"));
        let fatal: Vec<&str> = ALL
            .iter()
            .filter(|f| f.allowed_in(State::Fatal))
            .map(|f| f.name())
            .collect();
        assert_eq!(fatal, vec!["fmi2FreeInstance"]);
    }

    #[test]
    fn model_exchange_modes() {
        assert!(Function::NewDiscreteStates.allowed_in(State::EventMode));
        assert!(!Function::NewDiscreteStates.allowed_in(State::ContinuousTimeMode));
        assert!(Function::SetContinuousStates.allowed_in(State::ContinuousTimeMode));
        assert!(!Function::SetContinuousStates.allowed_in(State::EventMode));
        assert!(!Function::DoStep.allowed_in(State::EventMode));
        assert!(!Function::DoStep.allowed_in(State::ContinuousTimeMode));
        assert!(!Function::GetDerivatives.allowed_in(State::Instantiated));
        assert!(!Function::SetTime.allowed_in(State::StepComplete));
        assert!(Function::Terminate.allowed_in(State::ContinuousTimeMode));
        assert!(!Function::GetDerivatives.allowed_in(State::InitializationMode));
        assert!(Function::GetEventIndicators.allowed_in(State::InitializationMode));
        assert!(Function::GetNominalsOfContinuousStates.allowed_in(State::Instantiated));
    }

    const ALL: [Function; 37] = [
        Function::SetDebugLogging,
        Function::FreeInstance,
        Function::SetupExperiment,
        Function::EnterInitializationMode,
        Function::ExitInitializationMode,
        Function::Terminate,
        Function::Reset,
        Function::GetReal,
        Function::GetInteger,
        Function::GetBoolean,
        Function::GetString,
        Function::SetReal,
        Function::SetInteger,
        Function::SetBoolean,
        Function::SetString,
        Function::GetFmuState,
        Function::SetFmuState,
        Function::FreeFmuState,
        Function::SerializedFmuStateSize,
        Function::SerializeFmuState,
        Function::DeserializeFmuState,
        Function::GetDirectionalDerivative,
        Function::SetRealInputDerivatives,
        Function::GetRealOutputDerivatives,
        Function::DoStep,
        Function::CancelStep,
        Function::GetStatus,
        Function::EnterEventMode,
        Function::NewDiscreteStates,
        Function::EnterContinuousTimeMode,
        Function::CompletedIntegratorStep,
        Function::SetTime,
        Function::SetContinuousStates,
        Function::GetDerivatives,
        Function::GetEventIndicators,
        Function::GetContinuousStates,
        Function::GetNominalsOfContinuousStates,
    ];
}

//! The one choke point of every FMI call: a per-call time limit (the watchdog) and the `trace` log
//! of every call with its arguments and status (`pamsim -vvv`).
//!
//! An FMU call that does not return cannot be interrupted (a thread cannot be killed), so when a call
//! outlives the limit set by [`set_call_timeout`] the watchdog thread reports which call of which
//! instance of which FMU hung, removes every extraction folder of the process and ends the process
//! with exit code 1. Library users get no limit unless they set one; `pamsim` sets
//! `--call-timeout` (default 60 s).
//!
//! The cost on the calling thread is two relaxed atomic stores per call: the watchdog counts ticks
//! of [`TICK`] and each thread marks the tick at which its current call began.

use std::collections::HashMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex, OnceLock};
use std::time::Duration;

/// Every FMI 2.0 function the importer calls.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum Fmi2Call {
    Instantiate,
    FreeInstance,
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    DoStep,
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
    GetBooleanStatus,
    GetRealStatus,
    /// FMI 3.0 calls (the watchdog names them too).
    Fmi3Instantiate,
    Fmi3FreeInstance,
    Fmi3EnterInitializationMode,
    Fmi3ExitInitializationMode,
    Fmi3DoStep,
    Fmi3Terminate,
    Fmi3Get,
    Fmi3Set,
    Fmi3Reset,
    Fmi3State,
    Fmi3Me,
}

const CALLS: [Fmi2Call; 43] = [
    Fmi2Call::Instantiate,
    Fmi2Call::FreeInstance,
    Fmi2Call::SetDebugLogging,
    Fmi2Call::SetupExperiment,
    Fmi2Call::EnterInitializationMode,
    Fmi2Call::ExitInitializationMode,
    Fmi2Call::Terminate,
    Fmi2Call::Reset,
    Fmi2Call::DoStep,
    Fmi2Call::GetReal,
    Fmi2Call::GetInteger,
    Fmi2Call::GetBoolean,
    Fmi2Call::GetString,
    Fmi2Call::SetReal,
    Fmi2Call::SetInteger,
    Fmi2Call::SetBoolean,
    Fmi2Call::SetString,
    Fmi2Call::GetFmuState,
    Fmi2Call::SetFmuState,
    Fmi2Call::FreeFmuState,
    Fmi2Call::EnterEventMode,
    Fmi2Call::NewDiscreteStates,
    Fmi2Call::EnterContinuousTimeMode,
    Fmi2Call::CompletedIntegratorStep,
    Fmi2Call::SetTime,
    Fmi2Call::SetContinuousStates,
    Fmi2Call::GetDerivatives,
    Fmi2Call::GetEventIndicators,
    Fmi2Call::GetContinuousStates,
    Fmi2Call::GetNominalsOfContinuousStates,
    Fmi2Call::GetBooleanStatus,
    Fmi2Call::GetRealStatus,
    Fmi2Call::Fmi3Instantiate,
    Fmi2Call::Fmi3FreeInstance,
    Fmi2Call::Fmi3EnterInitializationMode,
    Fmi2Call::Fmi3ExitInitializationMode,
    Fmi2Call::Fmi3DoStep,
    Fmi2Call::Fmi3Terminate,
    Fmi2Call::Fmi3Get,
    Fmi2Call::Fmi3Set,
    Fmi2Call::Fmi3Reset,
    Fmi2Call::Fmi3State,
    Fmi2Call::Fmi3Me,
];

impl Fmi2Call {
    /// The C name of the function.
    pub fn name(self) -> &'static str {
        match self {
            Fmi2Call::Instantiate => "fmi2Instantiate",
            Fmi2Call::FreeInstance => "fmi2FreeInstance",
            Fmi2Call::SetDebugLogging => "fmi2SetDebugLogging",
            Fmi2Call::SetupExperiment => "fmi2SetupExperiment",
            Fmi2Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Fmi2Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Fmi2Call::Terminate => "fmi2Terminate",
            Fmi2Call::Reset => "fmi2Reset",
            Fmi2Call::DoStep => "fmi2DoStep",
            Fmi2Call::GetReal => "fmi2GetReal",
            Fmi2Call::GetInteger => "fmi2GetInteger",
            Fmi2Call::GetBoolean => "fmi2GetBoolean",
            Fmi2Call::GetString => "fmi2GetString",
            Fmi2Call::SetReal => "fmi2SetReal",
            Fmi2Call::SetInteger => "fmi2SetInteger",
            Fmi2Call::SetBoolean => "fmi2SetBoolean",
            Fmi2Call::SetString => "fmi2SetString",
            Fmi2Call::GetFmuState => "fmi2GetFMUstate",
            Fmi2Call::SetFmuState => "fmi2SetFMUstate",
            Fmi2Call::FreeFmuState => "fmi2FreeFMUstate",
            Fmi2Call::EnterEventMode => "fmi2EnterEventMode",
            Fmi2Call::NewDiscreteStates => "fmi2NewDiscreteStates",
            Fmi2Call::EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
            Fmi2Call::CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
            Fmi2Call::SetTime => "fmi2SetTime",
            Fmi2Call::SetContinuousStates => "fmi2SetContinuousStates",
            Fmi2Call::GetDerivatives => "fmi2GetDerivatives",
            Fmi2Call::GetEventIndicators => "fmi2GetEventIndicators",
            Fmi2Call::GetContinuousStates => "fmi2GetContinuousStates",
            Fmi2Call::GetNominalsOfContinuousStates => "fmi2GetNominalsOfContinuousStates",
            Fmi2Call::GetBooleanStatus => "fmi2GetBooleanStatus",
            Fmi2Call::GetRealStatus => "fmi2GetRealStatus",
            Fmi2Call::Fmi3Instantiate => "fmi3InstantiateCoSimulation",
            Fmi2Call::Fmi3FreeInstance => "fmi3FreeInstance",
            Fmi2Call::Fmi3EnterInitializationMode => "fmi3EnterInitializationMode",
            Fmi2Call::Fmi3ExitInitializationMode => "fmi3ExitInitializationMode",
            Fmi2Call::Fmi3DoStep => "fmi3DoStep",
            Fmi2Call::Fmi3Terminate => "fmi3Terminate",
            Fmi2Call::Fmi3Get => "fmi3Get*",
            Fmi2Call::Fmi3Set => "fmi3Set*",
            Fmi2Call::Fmi3Reset => "fmi3Reset",
            Fmi2Call::Fmi3State => "fmi3*FMUState",
            Fmi2Call::Fmi3Me => "an fmi3 Model Exchange function",
        }
    }
}

/// Length of one watchdog tick.
const TICK_LENGTH: Duration = Duration::from_millis(50);
/// The per-call limit in ticks; 0: no limit.
static TIMEOUT_TICKS: AtomicU64 = AtomicU64::new(0);
/// Ticks counted by the watchdog, from 1 (0 marks an idle thread).
static TICK: AtomicU64 = AtomicU64::new(1);

/// What one thread is calling: the tick its call began at (0: none), the call and the instance.
#[derive(Default)]
struct CallSlot {
    since: AtomicU64,
    call: AtomicU64,
    instance: AtomicU64,
}

fn slots() -> &'static Mutex<Vec<Arc<CallSlot>>> {
    static SLOTS: OnceLock<Mutex<Vec<Arc<CallSlot>>>> = OnceLock::new();
    SLOTS.get_or_init(Default::default)
}

/// Instance id -> (FMU archive, instance name), for the watchdog's message.
fn names() -> &'static Mutex<HashMap<u64, (String, String)>> {
    static NAMES: OnceLock<Mutex<HashMap<u64, (String, String)>>> = OnceLock::new();
    NAMES.get_or_init(Default::default)
}

thread_local! {
    static SLOT: Arc<CallSlot> = {
        let slot = Arc::new(CallSlot::default());
        if let Ok(mut all) = slots().lock() {
            all.push(Arc::clone(&slot));
        }
        slot
    };
}

/// A fresh instance id, registered with the names the watchdog reports.
pub(crate) fn register_instance(fmu: &str, instance: &str) -> u64 {
    static NEXT: AtomicU64 = AtomicU64::new(1);
    let id = NEXT.fetch_add(1, Ordering::Relaxed);
    if let Ok(mut names) = names().lock() {
        names.insert(id, (fmu.to_string(), instance.to_string()));
    }
    id
}

pub(crate) fn unregister_instance(id: u64) {
    if let Ok(mut names) = names().lock() {
        names.remove(&id);
    }
}

/// Sets the time limit of every FMU call from now on (`None`: no limit) and starts the watchdog.
/// A call that exceeds it ends the process (see the module documentation).
pub fn set_call_timeout(limit: Option<Duration>) {
    let ticks = limit.map_or(0, |limit| {
        (limit.as_millis() / TICK_LENGTH.as_millis()).max(1) as u64
    });
    TIMEOUT_TICKS.store(ticks, Ordering::Relaxed);
    if ticks > 0 {
        static STARTED: OnceLock<()> = OnceLock::new();
        STARTED.get_or_init(|| {
            let _ = std::thread::Builder::new()
                .name("pamsim-watchdog".into())
                .spawn(watchdog);
        });
    }
}

fn watchdog() {
    loop {
        std::thread::sleep(TICK_LENGTH);
        let now = TICK.fetch_add(1, Ordering::Relaxed) + 1;
        let limit = TIMEOUT_TICKS.load(Ordering::Relaxed);
        if limit == 0 {
            continue;
        }
        let hung = slots().lock().ok().and_then(|all| {
            all.iter().find_map(|slot| {
                let since = slot.since.load(Ordering::Acquire);
                (since != 0 && now.saturating_sub(since) > limit).then(|| {
                    (
                        slot.call.load(Ordering::Relaxed),
                        slot.instance.load(Ordering::Relaxed),
                    )
                })
            })
        });
        if let Some((call, instance)) = hung {
            give_up(call, instance, limit);
        }
    }
}

fn give_up(call: u64, instance: u64, limit_ticks: u64) -> ! {
    let function = CALLS
        .get(call as usize)
        .map_or("an FMI function", |c| c.name());
    let (fmu, name) = names()
        .try_lock()
        .ok()
        .and_then(|names| names.get(&instance).cloned())
        .unwrap_or_else(|| ("an FMU".into(), "?".into()));
    let seconds = limit_ticks as f64 * TICK_LENGTH.as_secs_f64();
    eprintln!(
        "error: {fmu}: instance `{name}`: {function} did not return within {seconds} s (--call-timeout); pamsim gives up"
    );
    super::archive::remove_all_temp_folders();
    // SAFETY: _exit ends the process at once without running destructors or atexit handlers, which
    // could wait on the hung thread; the extraction folders were removed just above.
    unsafe { libc::_exit(1) }
}

/// Runs one FMI call under the watchdog (when a limit is set).
pub(crate) fn guarded<R>(call: Fmi2Call, instance: u64, body: impl FnOnce() -> R) -> R {
    if TIMEOUT_TICKS.load(Ordering::Relaxed) == 0 {
        return body();
    }
    SLOT.with(|slot| {
        slot.call.store(call as u64, Ordering::Relaxed);
        slot.instance.store(instance, Ordering::Relaxed);
        slot.since
            .store(TICK.load(Ordering::Relaxed), Ordering::Release);
    });
    let result = body();
    SLOT.with(|slot| slot.since.store(0, Ordering::Release));
    result
}

/// Whether the call trace is on (`trace` level of target `pamsim::fmi`).
pub(crate) fn tracing() -> bool {
    log::log_enabled!(target: "pamsim::fmi", log::Level::Trace)
}

/// Logs one call: `[instance] fmi2DoStep(currentCommunicationPoint=0, ...) -> fmi2OK`.
pub(crate) fn trace(instance: &str, call: Fmi2Call, arguments: &str, status: &str) {
    log::trace!(target: "pamsim::fmi", "[{instance}] {}({arguments}) -> {status}", call.name());
}

/// A list of values for the trace, shortened past 16.
pub(crate) fn list<T: std::fmt::Debug>(values: &[T]) -> String {
    const SHOWN: usize = 16;
    let mut text = values
        .iter()
        .take(SHOWN)
        .map(|v| format!("{v:?}"))
        .collect::<Vec<_>>()
        .join(", ");
    if values.len() > SHOWN {
        text.push_str(&format!(", ... ({} in all)", values.len()));
    }
    format!("[{text}]")
}

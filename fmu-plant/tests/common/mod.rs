//! What the FMI 3.0 tests (and the derivatives bench) of the plant library share: the `fmi3*`
//! exports they call, and a logger that records into the instance's environment.
#![allow(dead_code)] // each test uses a part

use std::ffi::{CStr, c_void};
use std::sync::Mutex;

use fmi2_export::sys3::*;

unsafe extern "C" {
    pub fn fmi3InstantiateModelExchange(
        name: fmi3String,
        token: fmi3String,
        resource_path: fmi3String,
        visible: bool,
        logging_on: bool,
        environment: fmi3InstanceEnvironment,
        log: fmi3LogMessageCallback,
    ) -> fmi3Instance;
    pub fn fmi3FreeInstance(instance: fmi3Instance);
    pub fn fmi3EnterInitializationMode(
        instance: fmi3Instance,
        tolerance_defined: bool,
        tolerance: f64,
        start: f64,
        stop_defined: bool,
        stop: f64,
    ) -> fmi3Status;
    pub fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status;
    pub fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status;
    pub fn fmi3GetFloat64(
        i: fmi3Instance,
        vr: *const u32,
        n: usize,
        v: *mut f64,
        nv: usize,
    ) -> fmi3Status;
    pub fn fmi3SetFloat64(
        i: fmi3Instance,
        vr: *const u32,
        n: usize,
        v: *const f64,
        nv: usize,
    ) -> fmi3Status;
    pub fn fmi3DoStep(
        instance: fmi3Instance,
        t: f64,
        h: f64,
        no_set_prior: bool,
        event_handling_needed: *mut bool,
        terminate: *mut bool,
        early_return: *mut bool,
        last_successful_time: *mut f64,
    ) -> fmi3Status;
    pub fn fmi3UpdateDiscreteStates(
        instance: fmi3Instance,
        needed: *mut bool,
        terminate: *mut bool,
        nominals: *mut bool,
        values: *mut bool,
        next_defined: *mut bool,
        next: *mut f64,
    ) -> fmi3Status;
    pub fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status;
    pub fn fmi3SetTime(instance: fmi3Instance, t: f64) -> fmi3Status;
    pub fn fmi3SetContinuousStates(instance: fmi3Instance, x: *const f64, n: usize) -> fmi3Status;
    pub fn fmi3GetContinuousStateDerivatives(
        instance: fmi3Instance,
        dx: *mut f64,
        n: usize,
    ) -> fmi3Status;
}

/// What the FMU logged: (status, message). The environment pointer is the log of one instance.
pub type Log = Mutex<Vec<(fmi3Status, String)>>;

/// The FMI 3.0 logger over a [`Log`] environment.
///
/// # Safety
/// `environment` is a live `Log`; `message` is NUL-terminated.
pub unsafe extern "C" fn record(
    environment: *mut c_void,
    status: fmi3Status,
    _: fmi3String,
    message: fmi3String,
) {
    // SAFETY: the environment is the `Log` the test passed; the message is NUL-terminated (FMI 3.0).
    let (log, text) = unsafe { (&*(environment as *const Log), CStr::from_ptr(message)) };
    log.lock()
        .unwrap()
        .push((status, text.to_string_lossy().into_owned()));
}

/// The environment pointer of a log.
pub fn environment(log: &Log) -> *mut c_void {
    (log as *const Log).cast_mut().cast()
}

/// Every message of a log, one per line.
pub fn text(log: &Log) -> String {
    let log = log.lock().unwrap();
    log.iter()
        .map(|(_, m)| m.as_str())
        .collect::<Vec<_>>()
        .join("\n")
}

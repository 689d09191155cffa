//! What the FMI 3.0 tests of the plant library share: a logger that records into the instance's
//! environment.

use std::ffi::{CStr, c_void};
use std::sync::Mutex;

use fmi2_export::sys3::*;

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

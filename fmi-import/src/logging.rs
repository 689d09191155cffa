//! Routing of FMU log messages into the `log` ecosystem.
//!
//! The FMU calls the C shim `pamsim_logger` (c/logger_shim.c), which formats the variadic message and
//! calls [`pamsim_log_message`] with the `componentEnvironment` pointer that pamsim gave to
//! `fmi2Instantiate`: a pointer to this instance's [`LogContext`]. Messages are logged with target
//! `pamsim::fmu`, the instance name and the category; the last message of status Warning or worse is
//! kept so that a failing call can report the FMU's own words.
//!
//! Warnings and errors are always logged (level Warn and Error, shown by `pamsim` without `-v`) and
//! counted ([`warning_count`]); a message repeated word for word by the same instance is logged once,
//! then as "repeated N times" when another message comes or the instance is freed.

use std::ffi::{CStr, c_char, c_void};
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

static WARNINGS: AtomicU64 = AtomicU64::new(0);

/// Warnings of every FMU in this process so far: messages logged with fmi2Warning and calls that
/// returned fmi2Warning without a message.
pub fn warning_count() -> u64 {
    WARNINGS.load(Ordering::Relaxed)
}

pub(crate) fn count_warning() {
    WARNINGS.fetch_add(1, Ordering::Relaxed);
}

/// The last message of an instance and how often it came again since.
#[derive(Debug, Default)]
struct Repeats {
    last: Option<(log::Level, String)>,
    count: u64,
}

use fmi_sys::fmi2::{fmi2ComponentEnvironment, fmi2Status};

use crate::Status;

/// Per-instance state shared with the logger callback. Boxed, so its address is stable for the FMU.
#[derive(Debug)]
pub struct LogContext {
    pub instance_name: String,
    last_problem: Mutex<Option<String>>,
    /// A warning was logged since the last [`LogContext::take_warned`].
    warned: AtomicBool,
    repeats: Mutex<Repeats>,
}

impl LogContext {
    pub fn new(instance_name: &str) -> LogContext {
        LogContext {
            instance_name: instance_name.to_string(),
            last_problem: Mutex::new(None),
            warned: AtomicBool::new(false),
            repeats: Mutex::new(Repeats::default()),
        }
    }

    /// Whether a warning was logged since the last call.
    pub fn take_warned(&self) -> bool {
        self.warned.swap(false, Ordering::Relaxed)
    }

    /// Logs "repeated N times" for a message that came again and was not logged.
    pub fn flush_repeats(&self) {
        if let Ok(mut repeats) = self.repeats.lock() {
            Self::report_repeats(&self.instance_name, &mut repeats);
        }
    }

    fn report_repeats(instance_name: &str, repeats: &mut Repeats) {
        if repeats.count > 0
            && let Some((level, _)) = &repeats.last
        {
            log::log!(target: "pamsim::fmu", *level, "[{instance_name}] (the message above repeated {} more times)", repeats.count);
        }
        repeats.count = 0;
    }

    /// The last message logged with status Warning or worse, removed so it is reported once.
    pub fn take_last_problem(&self) -> Option<String> {
        self.last_problem
            .lock()
            .map(|mut guard| guard.take())
            .unwrap_or(None)
    }

    fn record(&self, instance_name: &str, status: Status, category: &str, message: &str) {
        let level = match status {
            Status::Ok => log::Level::Info,
            Status::Warning | Status::Discard | Status::Pending => log::Level::Warn,
            Status::Error | Status::Fatal | Status::Unknown(_) => log::Level::Error,
        };
        if status == Status::Warning {
            count_warning();
            self.warned.store(true, Ordering::Relaxed);
        }
        let repeated = match self.repeats.lock() {
            Ok(mut repeats) => {
                let same = repeats
                    .last
                    .as_ref()
                    .is_some_and(|(l, m)| *l == level && m == message);
                if same {
                    repeats.count += 1;
                } else {
                    Self::report_repeats(instance_name, &mut repeats);
                    repeats.last = Some((level, message.to_string()));
                }
                same
            }
            Err(_) => false,
        };
        if !repeated {
            log::log!(target: "pamsim::fmu", level, "[{instance_name}] [{category}] {message}");
        }
        if status >= Status::Warning
            && let Ok(mut guard) = self.last_problem.lock()
        {
            *guard = Some(message.to_string());
        }
    }
}

pub fn status_from_raw(status: fmi2Status) -> Status {
    use fmi_sys::fmi2::*;
    #[allow(non_upper_case_globals)]
    match status {
        fmi2Status_fmi2OK => Status::Ok,
        fmi2Status_fmi2Warning => Status::Warning,
        fmi2Status_fmi2Discard => Status::Discard,
        fmi2Status_fmi2Error => Status::Error,
        fmi2Status_fmi2Fatal => Status::Fatal,
        fmi2Status_fmi2Pending => Status::Pending,
        other => Status::Unknown(other),
    }
}

/// The text of a C string, empty for null (every C string the importer copies out of an FMU).
///
/// # Safety
/// Pointers must be null or NUL-terminated strings valid for the duration of the call.
pub(crate) unsafe fn text(pointer: *const c_char) -> String {
    if pointer.is_null() {
        String::new()
    } else {
        // SAFETY: non-null, and the caller promises a NUL-terminated string alive for this call.
        unsafe { CStr::from_ptr(pointer) }
            .to_string_lossy()
            .into_owned()
    }
}

/// Called by the C shim with the formatted message. Never unwinds into C.
///
/// # Safety
/// `environment` is null or the `LogContext` pointer pamsim passed to fmi2Instantiate (alive as long
/// as the instance); the strings are null or NUL-terminated and alive for this call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn pamsim_log_message(
    environment: fmi2ComponentEnvironment,
    instance_name: *const c_char,
    status: fmi2Status,
    category: *const c_char,
    message: *const c_char,
) {
    let _ = std::panic::catch_unwind(|| {
        // SAFETY: see the function's contract; strings are copied before returning.
        let (instance, category, message) =
            unsafe { (text(instance_name), text(category), text(message)) };
        let status = status_from_raw(status);
        let context = environment as *const LogContext;
        if context.is_null() {
            log::log!(target: "pamsim::fmu", log::Level::Warn, "[{instance}] [{category}] {message}");
        } else {
            // SAFETY: pamsim only ever passes a pointer to a boxed LogContext that outlives the instance.
            let context = unsafe { &*context };
            let name = if instance.is_empty() {
                context.instance_name.as_str()
            } else {
                instance.as_str()
            };
            context.record(name, status, &category, &message);
        }
    });
}

unsafe extern "C" {
    /// The variadic fmi2CallbackLogger implemented in c/logger_shim.c.
    pub fn pamsim_logger(
        environment: fmi2ComponentEnvironment,
        instance_name: *const c_char,
        status: fmi2Status,
        category: *const c_char,
        message: *const c_char,
        ...
    );
    /// calloc, as fmi2CallbackAllocateMemory.
    pub fn pamsim_allocate_memory(count: usize, size: usize) -> *mut c_void;
    /// free, as fmi2CallbackFreeMemory.
    pub fn pamsim_free_memory(pointer: *mut c_void);
}

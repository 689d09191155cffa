//! Test support for calling an FMU's `fmi2*` exports from Rust tests: a logger that records every
//! message (status, category, text) and the format string it was called with.

use std::ffi::{CStr, c_char};
use std::sync::Mutex;

use fmi_sys::fmi2::*;

/// One logged message.
#[derive(Clone, Debug, PartialEq)]
pub struct Message {
    /// Instance name passed to the logger.
    pub instance: String,
    /// Status of the message.
    pub status: fmi2Status,
    /// Category of the message.
    pub category: String,
    /// The format argument (must be "%s" for this project's FMUs).
    pub format: String,
    /// The formatted message.
    pub text: String,
}

/// Records the messages of the instances whose callbacks it made.
#[derive(Debug, Default)]
pub struct Recorder {
    messages: Mutex<Vec<Message>>,
}

impl Recorder {
    /// A new, empty recorder (boxed, so that its address stays put while instances use it).
    pub fn new() -> Box<Recorder> {
        Box::default()
    }

    /// Callbacks whose logger records into this recorder.
    pub fn callbacks(&self) -> fmi2CallbackFunctions {
        fmi2CallbackFunctions {
            // SAFETY: fmi2_testkit_logger is the C function of logger.c, whose signature is the
            // variadic fmi2CallbackLogger.
            logger: Some(fmi2_testkit_logger),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: (self as *const Recorder).cast_mut().cast(),
        }
    }

    /// Every message so far.
    pub fn messages(&self) -> Vec<Message> {
        self.messages.lock().expect("not poisoned").clone()
    }

    /// Every message text so far, one per line.
    pub fn text(&self) -> String {
        self.messages()
            .iter()
            .map(|m| format!("[{}] {}", m.category, m.text))
            .collect::<Vec<_>>()
            .join("\n")
    }

    /// Forgets the messages so far.
    pub fn clear(&self) {
        self.messages.lock().expect("not poisoned").clear();
    }
}

unsafe extern "C" {
    fn fmi2_testkit_logger(
        env: fmi2ComponentEnvironment,
        instance: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    );
}

fn lossy(p: *const c_char) -> String {
    if p.is_null() {
        "(null)".into()
    } else {
        // SAFETY: non-NULL strings handed to the logger are NUL-terminated.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// Called by logger.c with the formatted message.
#[unsafe(no_mangle)]
extern "C" fn fmi2_testkit_record(
    env: fmi2ComponentEnvironment,
    instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    message: *const c_char,
) {
    if env.is_null() {
        return;
    }
    // SAFETY: env is the Recorder pointer that callbacks() put into componentEnvironment; the recorder
    // outlives the instances that log into it (tests keep it boxed until the end).
    let recorder = unsafe { &*env.cast::<Recorder>() };
    let m = Message {
        instance: lossy(instance),
        status,
        category: lossy(category),
        format: lossy(format),
        text: lossy(message),
    };
    if let Ok(mut list) = recorder.messages.lock() {
        list.push(m);
    }
}

/// The `fmi2*` functions of the FMU crate linked into the test binary (add `use fmu_x as _;`).
pub mod exports {
    use fmi_sys::fmi2::*;
    unsafe extern "C" {
        pub fn fmi2GetVersion() -> fmi2String;
        pub fn fmi2GetTypesPlatform() -> fmi2String;
        pub fn fmi2Instantiate(
            name: fmi2String,
            kind: fmi2Type,
            guid: fmi2String,
            resources: fmi2String,
            functions: *const fmi2CallbackFunctions,
            visible: fmi2Boolean,
            logging_on: fmi2Boolean,
        ) -> fmi2Component;
        pub fn fmi2FreeInstance(c: fmi2Component);
        pub fn fmi2SetupExperiment(
            c: fmi2Component,
            tolerance_defined: fmi2Boolean,
            tolerance: fmi2Real,
            start: fmi2Real,
            stop_defined: fmi2Boolean,
            stop: fmi2Real,
        ) -> fmi2Status;
        pub fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status;
        pub fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status;
        pub fn fmi2Terminate(c: fmi2Component) -> fmi2Status;
        pub fn fmi2Reset(c: fmi2Component) -> fmi2Status;
        pub fn fmi2GetReal(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            n: usize,
            v: *mut fmi2Real,
        ) -> fmi2Status;
        pub fn fmi2SetReal(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            n: usize,
            v: *const fmi2Real,
        ) -> fmi2Status;
        pub fn fmi2GetInteger(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            n: usize,
            v: *mut fmi2Integer,
        ) -> fmi2Status;
        pub fn fmi2SetInteger(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            n: usize,
            v: *const fmi2Integer,
        ) -> fmi2Status;
        pub fn fmi2SetString(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            n: usize,
            v: *const fmi2String,
        ) -> fmi2Status;
        pub fn fmi2DoStep(
            c: fmi2Component,
            t: fmi2Real,
            h: fmi2Real,
            no_prior: fmi2Boolean,
        ) -> fmi2Status;
        pub fn fmi2GetFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status;
        pub fn fmi2SetFMUstate(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status;
        pub fn fmi2FreeFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status;
        pub fn fmi2SerializedFMUstateSize(
            c: fmi2Component,
            s: fmi2FMUstate,
            size: *mut usize,
        ) -> fmi2Status;
        pub fn fmi2SerializeFMUstate(
            c: fmi2Component,
            s: fmi2FMUstate,
            b: *mut fmi2Byte,
            size: usize,
        ) -> fmi2Status;
        pub fn fmi2DeSerializeFMUstate(
            c: fmi2Component,
            b: *const fmi2Byte,
            size: usize,
            s: *mut fmi2FMUstate,
        ) -> fmi2Status;
    }
}

/// An FMU state handed out by an [`Instance`] (`fmi2FMUstate`), to give back to the same instance.
#[derive(Debug)]
pub struct FmuState(fmi2FMUstate);

impl FmuState {
    /// Whether the FMU handed out no state (a refused fmi2DeSerializeFMUstate).
    pub fn is_null(&self) -> bool {
        self.0.is_null()
    }
}

/// One instance of the FMU linked into the test binary, called through its `fmi2*` exports.
pub struct Instance {
    /// The recorder of its log messages.
    pub recorder: Box<Recorder>,
    _callbacks: Box<fmi2CallbackFunctions>,
    /// The component pointer.
    pub c: fmi2Component,
}

// SAFETY: an FMI instance may be used from any one thread at a time; the recorder is Sync.
unsafe impl Send for Instance {}

impl Instance {
    /// fmi2Instantiate as Co-Simulation; None if it returned NULL (the recorder is returned too).
    pub fn new(name: &str, guid: &str, resources: Option<&str>) -> Result<Instance, Box<Recorder>> {
        let recorder = Recorder::new();
        let callbacks = Box::new(recorder.callbacks());
        let name = std::ffi::CString::new(name).expect("no NUL");
        let guid = std::ffi::CString::new(guid).expect("no NUL");
        let resources = resources.map(|r| std::ffi::CString::new(r).expect("no NUL"));
        // SAFETY: valid strings and callbacks that live as long as the instance.
        let c = unsafe {
            exports::fmi2Instantiate(
                name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                resources.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()),
                &*callbacks,
                0,
                0,
            )
        };
        if c.is_null() {
            Err(recorder)
        } else {
            Ok(Instance {
                recorder,
                _callbacks: callbacks,
                c,
            })
        }
    }

    /// SetupExperiment(0, stop), Enter and Exit initialization, after setting `reals` (vr, value).
    pub fn initialize(&self, reals: &[(u32, f64)], stop: f64) -> fmi2Status {
        // SAFETY: live instance.
        unsafe {
            let mut status = exports::fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 1, stop);
            for &(vr, v) in reals {
                status = status.max(exports::fmi2SetReal(self.c, &vr, 1, &v));
            }
            status = status.max(exports::fmi2EnterInitializationMode(self.c));
            status.max(exports::fmi2ExitInitializationMode(self.c))
        }
    }

    /// fmi2SetReal of one value.
    pub fn set_real(&self, vr: u32, v: f64) -> fmi2Status {
        // SAFETY: live instance, one element.
        unsafe { exports::fmi2SetReal(self.c, &vr, 1, &v) }
    }

    /// fmi2GetReal of several values (NaN where the call failed).
    pub fn get_reals(&self, vrs: &[u32]) -> Vec<f64> {
        let mut out = vec![f64::NAN; vrs.len()];
        // SAFETY: live instance, arrays of vrs.len() elements.
        unsafe { exports::fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        out
    }

    /// fmi2GetInteger of one value.
    pub fn get_integer(&self, vr: u32) -> i32 {
        let mut v = i32::MIN;
        // SAFETY: live instance, one element.
        unsafe { exports::fmi2GetInteger(self.c, &vr, 1, &mut v) };
        v
    }

    /// fmi2DoStep.
    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: live instance.
        unsafe { exports::fmi2DoStep(self.c, t, h, 1) }
    }

    /// fmi2GetFMUstate into a new state; panics unless fmi2OK.
    pub fn get_state(&self) -> FmuState {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: live instance, a pointer to write the state to.
        let status = unsafe { exports::fmi2GetFMUstate(self.c, &mut state) };
        assert_eq!(status, fmi2Status_fmi2OK, "{}", self.recorder.text());
        FmuState(state)
    }

    /// fmi2SetFMUstate; panics unless fmi2OK.
    pub fn set_state(&self, state: &FmuState) {
        // SAFETY: live instance; the FMU checks the state it is given.
        let status = unsafe { exports::fmi2SetFMUstate(self.c, state.0) };
        assert_eq!(status, fmi2Status_fmi2OK, "{}", self.recorder.text());
    }

    /// fmi2SerializedFMUstateSize then fmi2SerializeFMUstate; panics unless both are fmi2OK.
    pub fn serialize_state(&self, state: &FmuState) -> Vec<fmi2Byte> {
        let state = state.0;
        let mut size = 0;
        // SAFETY: live instance, a state of this instance, a buffer of `size` bytes.
        unsafe {
            let status = exports::fmi2SerializedFMUstateSize(self.c, state, &mut size);
            assert_eq!(status, fmi2Status_fmi2OK, "{}", self.recorder.text());
            let mut bytes = vec![0 as fmi2Byte; size];
            let status = exports::fmi2SerializeFMUstate(self.c, state, bytes.as_mut_ptr(), size);
            assert_eq!(status, fmi2Status_fmi2OK, "{}", self.recorder.text());
            bytes
        }
    }

    /// fmi2DeSerializeFMUstate: the status and the new state (null unless fmi2OK).
    pub fn deserialize_state(&self, bytes: &[fmi2Byte]) -> (fmi2Status, FmuState) {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: live instance, `bytes.len()` bytes to read.
        let status = unsafe {
            exports::fmi2DeSerializeFMUstate(self.c, bytes.as_ptr(), bytes.len(), &mut state)
        };
        (status, FmuState(state))
    }

    /// fmi2FreeFMUstate of a state of this instance.
    pub fn free_state(&self, mut state: FmuState) {
        // SAFETY: live instance, a state it handed out.
        unsafe { exports::fmi2FreeFMUstate(self.c, &mut state.0) };
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: the instance is freed once, here.
        unsafe { exports::fmi2FreeInstance(self.c) };
    }
}

/// Compares a generated modelDescription.xml with the committed golden file; with `UPDATE_GOLDEN` set
/// in the environment it rewrites the file first. Panics with the regeneration command when stale.
pub fn assert_golden(path: &std::path::Path, generated: &str, package: &str) {
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::write(path, generated).expect("the golden file is writable");
    }
    let committed = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        committed == generated,
        "{} is stale: the interface changed. Review the change and run \
         UPDATE_GOLDEN=1 cargo test -p {package} --test golden",
        path.display()
    );
}

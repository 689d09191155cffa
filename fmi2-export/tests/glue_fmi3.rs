//! The FMI 3.0 glue's guarantees on a small model, through the generic functions its export macro calls:
//! the state table, typed value references, atomic sets, FMU states, and the panic firewall (a panic in
//! the model is fmi3Fatal with a log line, never an unwind across the ABI).

use std::ffi::{CStr, CString, c_void};
use std::sync::{Mutex, OnceLock};

use fmi2_export::fmi3::{fmu_state, glue, values};
use fmi2_export::model_description::{Causality, Variability};
use fmi2_export::sys3::*;
use fmi2_export::{
    CoSimModel, Context, IntVar, Interface, InterfaceBuilder, ModelError, RealAttributes, RealVar,
    StrVar, Values,
};

struct Vars {
    u: RealVar,
    x: RealVar,
    panic_at: RealVar,
    count: IntVar,
    label: StrVar,
}

static INTERFACE: OnceLock<(Interface, Vars)> = OnceLock::new();

/// FMI 3.0 value references: time 0, then the table in order.
const U: u32 = 1;
const X: u32 = 2;
const GAIN: u32 = 3;
const MODE: u32 = 5;
const COUNT: u32 = 6;
const LABEL: u32 = 7;

fn build() -> (Interface, Vars) {
    use Causality::*;
    use Variability::*;
    let mut b = InterfaceBuilder::new("integrator3", "integrator3", "x' = gain * u");
    b.enumeration(
        "Mode",
        "how",
        &[("euler", "explicit Euler"), ("hold", "hold x")],
    );
    let u = b.real(
        "u",
        "input",
        Input,
        Continuous,
        Some(0.0),
        RealAttributes::unit("V").range(-10.0, 10.0),
    );
    let x = b.real(
        "x",
        "state",
        Output,
        Continuous,
        None,
        RealAttributes::unit("V"),
    );
    b.real(
        "gain",
        "gain",
        Parameter,
        Tunable,
        Some(1.0),
        RealAttributes::default().range(0.0, 5.0),
    );
    let panic_at = b.real(
        "panic_at",
        "panic above",
        Parameter,
        Fixed,
        Some(1e9),
        RealAttributes::default(),
    );
    b.enumeration_variable("mode", "mode", Parameter, Fixed, "Mode", 1);
    let count = b.integer("count", "steps", Output, Discrete, Some(0), None);
    let label = b.string("label", "a label", Parameter, Fixed, Some("none"));
    let vars = Vars {
        u,
        x,
        panic_at,
        count,
        label,
    };
    (b.build(), vars)
}

fn vars() -> &'static Vars {
    &INTERFACE.get_or_init(build).1
}

#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
struct Integrator {
    x: f64,
    panic_at: f64,
    count: i32,
}

impl CoSimModel for Integrator {
    fn interface() -> &'static Interface {
        &INTERFACE.get_or_init(build).0
    }
    fn initialize(values: &mut Values, _: &Context) -> Result<Self, ModelError> {
        let _ = values.string(vars().label);
        Ok(Integrator {
            x: 0.0,
            panic_at: values.real(vars().panic_at),
            count: 0,
        })
    }
    fn do_step(
        &mut self,
        values: &mut Values,
        _: f64,
        h: f64,
        _: &Context,
    ) -> Result<(), ModelError> {
        self.x += values.real(vars().u) * h;
        if self.x > self.panic_at {
            panic!("x = {} passed panic_at", self.x);
        }
        self.count += 1;
        values.set_real(vars().x, self.x);
        values.set_integer(vars().count, self.count);
        Ok(())
    }
}

type M = Integrator;
type Log = Mutex<Vec<String>>;

unsafe extern "C" fn record(
    environment: *mut c_void,
    _: fmi3Status,
    _: fmi3String,
    message: fmi3String,
) {
    // SAFETY: the environment is the fixture's `Log`; the message is NUL-terminated.
    let (log, text) = unsafe { (&*(environment as *const Log), CStr::from_ptr(message)) };
    log.lock()
        .unwrap()
        .push(text.to_string_lossy().into_owned());
}

struct Fixture {
    log: Box<Log>,
    instance: fmi3Instance,
}

impl Fixture {
    fn new() -> Fixture {
        let log: Box<Log> = Box::default();
        let name = CString::new("i").unwrap();
        let token = CString::new(M::interface().instantiation_token()).unwrap();
        let args = glue::InstantiateArguments {
            instance_name: name.as_ptr(),
            token: token.as_ptr(),
            resource_path: std::ptr::null(),
            logging_on: false,
            event_mode_used: false,
            required_intermediate: 0,
        };
        let environment = (&*log as *const Log).cast_mut().cast();
        // SAFETY: valid strings, a logger of the right type, an environment that outlives the instance.
        let instance =
            unsafe { glue::instantiate_co_simulation::<M>(args, environment, Some(record)) };
        assert!(!instance.is_null());
        Fixture { log, instance }
    }
    fn initialized(reals: &[(u32, f64)]) -> Fixture {
        let f = Fixture::new();
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(
                glue::enter_initialization_mode::<M>(f.instance, 0.0, Some(10.0)),
                fmi3Status_fmi3OK
            );
            for (vr, v) in reals {
                assert_eq!(f.set(&[*vr], &[*v]), fmi3Status_fmi3OK, "{}", f.text());
            }
            assert_eq!(
                glue::exit_initialization_mode::<M>(f.instance),
                fmi3Status_fmi3OK
            );
        }
        f
    }
    fn text(&self) -> String {
        self.log.lock().unwrap().join("\n")
    }
    fn set(&self, vrs: &[u32], v: &[f64]) -> fmi3Status {
        // SAFETY: slices of the given lengths.
        unsafe {
            values::set_float64::<M>(self.instance, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len())
        }
    }
    fn get(&self, vr: u32) -> (fmi3Status, f64) {
        let mut v = f64::NAN;
        // SAFETY: one value reference, one value.
        (
            unsafe { values::get_float64::<M>(self.instance, &vr, 1, &mut v, 1) },
            v,
        )
    }
    fn step(&self, t: f64, h: f64) -> fmi3Status {
        let report = glue::StepReport {
            event_handling_needed: std::ptr::null_mut(),
            terminate_simulation: std::ptr::null_mut(),
            early_return: std::ptr::null_mut(),
            last_successful_time: std::ptr::null_mut(),
        };
        // SAFETY: a live instance; NULL report pointers are skipped.
        unsafe { glue::do_step::<M>(self.instance, t, h, report) }
    }
}

impl Drop for Fixture {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        unsafe { glue::free_instance::<M>(self.instance) }
    }
}

#[test]
fn a_panic_in_the_model_is_fatal_and_logged_and_then_only_free_is_accepted() {
    let f = Fixture::initialized(&[(4, 0.05), (U, 10.0)]);
    assert_eq!(f.step(0.0, 0.001), fmi3Status_fmi3OK, "{}", f.text());
    assert_eq!(f.step(0.001, 0.01), fmi3Status_fmi3Fatal);
    assert!(f.text().contains("fmi3DoStep: panic: x = "), "{}", f.text());
    assert_eq!(f.get(X).0, fmi3Status_fmi3Error);
    assert!(
        f.text()
            .contains("fmi3GetFloat64 is not allowed in state Fatal"),
        "{}",
        f.text()
    );
}

#[test]
fn a_refused_set_changes_nothing() {
    let f = Fixture::initialized(&[]);
    assert_eq!(f.set(&[U, GAIN], &[3.0, 7.0]), fmi3Status_fmi3Error);
    assert!(
        f.text().contains("gain = 7 refused: above its max 5"),
        "{}",
        f.text()
    );
    let g = Fixture::initialized(&[]);
    assert_eq!(g.set(&[U, X], &[3.0, 1.0]), fmi3Status_fmi3Error);
    assert!(
        g.text()
            .contains("variable x (Output, Continuous) may not be set in state StepComplete"),
        "{}",
        g.text()
    );
    let h = Fixture::initialized(&[]);
    assert_eq!(h.get(U), (fmi3Status_fmi3OK, 0.0));
}

#[test]
fn enumerations_are_int64_items_and_strings_round_trip() {
    let f = Fixture::new();
    // SAFETY: a live instance, one value reference and one value each.
    unsafe {
        assert_eq!(
            glue::enter_initialization_mode::<M>(f.instance, 0.0, None),
            fmi3Status_fmi3OK
        );
        let bad: i64 = 3;
        assert_eq!(
            values::set_int64::<M>(f.instance, &MODE, 1, &bad, 1),
            fmi3Status_fmi3Error
        );
        assert!(
            f.text()
                .contains("mode = 3 refused: not an item of Mode (1=euler, 2=hold)"),
            "{}",
            f.text()
        );
    }
    let g = Fixture::new();
    // SAFETY: as above.
    unsafe {
        assert_eq!(
            glue::enter_initialization_mode::<M>(g.instance, 0.0, None),
            fmi3Status_fmi3OK
        );
        let hold: i64 = 2;
        assert_eq!(
            values::set_int64::<M>(g.instance, &MODE, 1, &hold, 1),
            fmi3Status_fmi3OK
        );
        let mut read = 0i64;
        assert_eq!(
            values::get_int64::<M>(g.instance, &MODE, 1, &mut read, 1),
            fmi3Status_fmi3OK
        );
        assert_eq!(read, 2);
        let text = CString::new("arm 7").unwrap();
        let new = [text.as_ptr()];
        assert_eq!(
            values::set_string::<M>(g.instance, &LABEL, 1, new.as_ptr(), 1),
            fmi3Status_fmi3OK
        );
        let mut out = [std::ptr::null::<std::ffi::c_char>()];
        assert_eq!(
            values::get_string::<M>(g.instance, &LABEL, 1, out.as_mut_ptr(), 1),
            fmi3Status_fmi3OK
        );
        assert_eq!(CStr::from_ptr(out[0]).to_str().unwrap(), "arm 7");
        let mut count = -1i32;
        assert_eq!(
            values::get_int32::<M>(g.instance, &COUNT, 1, &mut count, 1),
            fmi3Status_fmi3OK
        );
        assert_eq!(count, 0);
    }
}

#[test]
fn fmu_states_restore_exactly_and_corrupt_bytes_are_refused() {
    let f = Fixture::initialized(&[(U, 1.0)]);
    let mut state: fmi3FMUState = std::ptr::null_mut();
    // SAFETY: a live instance; states made by it.
    unsafe {
        assert_eq!(
            fmu_state::get_fmu_state::<M>(f.instance, &mut state),
            fmi3Status_fmi3OK
        );
        for k in 0..10 {
            assert_eq!(f.step(k as f64 * 0.1, 0.1), fmi3Status_fmi3OK);
        }
        let after = f.get(X).1;
        let mut size = 0;
        assert_eq!(
            fmu_state::serialized_fmu_state_size::<M>(f.instance, state, &mut size),
            fmi3Status_fmi3OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            fmu_state::serialize_fmu_state::<M>(f.instance, state, bytes.as_mut_ptr(), size),
            fmi3Status_fmi3OK
        );
        assert_eq!(
            fmu_state::set_fmu_state::<M>(f.instance, state),
            fmi3Status_fmi3OK
        );
        assert_eq!(f.get(X).1, 0.0);
        for k in 0..10 {
            assert_eq!(f.step(k as f64 * 0.1, 0.1), fmi3Status_fmi3OK);
        }
        assert_eq!(f.get(X).1.to_bits(), after.to_bits());
        assert_eq!(
            fmu_state::free_fmu_state::<M>(f.instance, &mut state),
            fmi3Status_fmi3OK
        );
        assert!(state.is_null());
        bytes[size / 2] ^= 1;
        let mut restored: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(
            fmu_state::deserialize_fmu_state::<M>(f.instance, bytes.as_ptr(), size, &mut restored),
            fmi3Status_fmi3Error
        );
        assert!(restored.is_null());
        assert!(f.text().contains("checksum does not match"), "{}", f.text());
    }
}

#[test]
fn null_instances_and_calls_in_the_wrong_state_are_errors() {
    // SAFETY: NULL is checked before any use.
    assert_eq!(
        unsafe { glue::exit_initialization_mode::<M>(std::ptr::null_mut()) },
        fmi3Status_fmi3Error
    );
    let f = Fixture::new();
    // SAFETY: a live instance.
    assert_eq!(
        unsafe { glue::terminate::<M>(f.instance) },
        fmi3Status_fmi3Error
    );
    assert!(
        f.text()
            .contains("fmi3Terminate is not allowed in state Instantiated"),
        "{}",
        f.text()
    );
    let g = Fixture::initialized(&[]);
    assert_eq!(g.step(0.0, 9.0), fmi3Status_fmi3OK, "{}", g.text());
    assert_eq!(g.step(9.0, 5.0), fmi3Status_fmi3Error);
    assert!(g.text().contains("past the stopTime 10"), "{}", g.text());
}

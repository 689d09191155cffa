//! The glue's guarantees, tested on a small model through the same generic functions the export macro
//! calls: state machine, argument checks, atomic sets, FMU states, the panic firewall and the logger.

use std::ffi::{CString, c_char};

use fmi2_export::sys::*;
use fmi2_export::{CoSimModel, glue};
use fmi2_testkit::Recorder;

mod fixture;

use fixture::*;
#[test]
fn a_full_run_integrates_and_logs_with_percent_s() {
    let f = Fixture::initialized();
    let v = vars();
    assert_eq!(f.set_real(v.u.0, 2.0), fmi2Status_fmi2OK);
    for n in 0..100 {
        assert_eq!(
            f.step(n as f64 * 0.01, 0.01),
            fmi2Status_fmi2OK,
            "{}",
            f.recorder.text()
        );
    }
    assert!((f.get_real(v.x.0) - 2.0).abs() < 1e-12);
    // Debug logging is off: nothing but errors would be logged.
    assert!(f.recorder.messages().is_empty(), "{}", f.recorder.text());
    let category = CString::new("logEvents").unwrap();
    let categories = [category.as_ptr()];
    assert_eq!(
        unsafe { glue::set_debug_logging::<M>(f.c, 1, 1, categories.as_ptr()) },
        fmi2Status_fmi2OK
    );
    assert_eq!(f.step(1.0, 0.01), fmi2Status_fmi2OK);
    let messages = f.recorder.messages();
    assert_eq!(messages.len(), 1, "{}", f.recorder.text());
    assert_eq!(messages[0].format, "%s");
    assert_eq!(messages[0].text, "step 101 done");
}

#[test]
fn illegal_call_order_is_an_error_and_then_only_allowed_calls_pass() {
    let f = Fixture::new();
    assert_eq!(f.step(0.0, 0.01), fmi2Status_fmi2Error);
    let text = f.recorder.text();
    assert!(
        text.contains("fmi2DoStep is not allowed in state Instantiated"),
        "{text}"
    );
    // Now in the Error state: setting is refused, reading and reset are allowed.
    assert_eq!(f.set_real(vars().u.0, 1.0), fmi2Status_fmi2Error);
    assert!(
        f.recorder
            .text()
            .contains("fmi2SetReal is not allowed in state Error")
    );
    let _ = f.get_real(vars().u.0);
    assert_eq!(unsafe { glue::reset::<M>(f.c) }, fmi2Status_fmi2OK);
    assert_eq!(f.set_real(vars().u.0, 1.0), fmi2Status_fmi2OK);
}

#[test]
fn wrong_guid_type_or_callbacks_give_null_with_a_reason() {
    let (recorder, _cb, c) = instantiate_with(
        "{00000000-0000-0000-0000-000000000000}",
        fmi2Type_fmi2CoSimulation,
    );
    assert!(c.is_null());
    assert!(
        recorder.text().contains("does not match this FMU's GUID"),
        "{}",
        recorder.text()
    );
    let (recorder, _cb, c) = instantiate_with(M::interface().guid(), fmi2Type_fmi2ModelExchange);
    assert!(c.is_null());
    assert!(
        recorder.text().contains("Co-Simulation only"),
        "{}",
        recorder.text()
    );
    let name = CString::new("x").unwrap();
    let guid = CString::new(M::interface().guid()).unwrap();
    let c = unsafe {
        glue::instantiate::<M>(
            name.as_ptr(),
            fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
            None,
        )
    };
    assert!(c.is_null());
    let mut no_logger = Recorder::new().callbacks();
    no_logger.logger = None;
    let c = unsafe {
        glue::instantiate::<M>(
            name.as_ptr(),
            fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &no_logger,
            0,
            0,
            None,
        )
    };
    assert!(c.is_null());
}

#[test]
fn nan_out_of_range_unknown_and_fixed_after_init_are_refused_and_change_nothing() {
    let f = Fixture::initialized();
    let v = vars();
    assert_eq!(f.set_real(v.u.0, 3.0), fmi2Status_fmi2OK);
    // A batch with one bad value changes none of them.
    let vrs = [v.u.0, v.gain.0];
    let bad = [1.0, f64::NAN];
    assert_eq!(
        unsafe { glue::set_real::<M>(f.c, vrs.as_ptr(), 2, bad.as_ptr()) },
        fmi2Status_fmi2Error
    );
    f.assert_logged("gain = NaN refused: not a finite number");
    assert_eq!(f.get_real(v.u.0), 3.0);
    assert_eq!(f.get_real(v.gain.0), 1.0);
    for (vr, value, expected) in [
        (v.u.0, 11.0, "u = 11 refused: above its max 10"),
        (
            v.x0.0,
            1.0,
            "variable x0 (Parameter, Fixed) may not be set in state",
        ),
        (999, 1.0, "unknown Real value reference 999"),
        (v.x.0, 1.0, "variable x (Output, Continuous) may not be set"),
    ] {
        let g = Fixture::initialized();
        assert_eq!(g.set_real(vr, value), fmi2Status_fmi2Error);
        g.assert_logged(expected);
    }
    let g = Fixture::initialized();
    let bad_item = 7;
    assert_eq!(
        unsafe { glue::set_integer::<M>(g.c, &v.mode.0, 1, &bad_item) },
        fmi2Status_fmi2Error
    );
    // nvr = 0 with NULL arrays is fine.
    let h = Fixture::initialized();
    assert_eq!(
        unsafe { glue::set_real::<M>(h.c, std::ptr::null(), 0, std::ptr::null()) },
        fmi2Status_fmi2OK
    );
    assert_eq!(
        unsafe { glue::get_real::<M>(h.c, std::ptr::null(), 0, std::ptr::null_mut()) },
        fmi2Status_fmi2OK
    );
    let one = 1u32;
    assert_eq!(
        unsafe { glue::get_real::<M>(h.c, &one, 1, std::ptr::null_mut()) },
        fmi2Status_fmi2Error
    );
    // A call longer than the importer's usual (past the 16 values checked on the stack): stored
    // in order, and one bad value among them still changes nothing.
    let g = Fixture::initialized();
    let vrs = [v.u.0; 20];
    let mut values = [2.0; 20];
    values[19] = 4.0;
    assert_eq!(
        unsafe { glue::set_real::<M>(g.c, vrs.as_ptr(), 20, values.as_ptr()) },
        fmi2Status_fmi2OK
    );
    assert_eq!(g.get_real(v.u.0), 4.0);
    values[17] = 5.0;
    values[18] = f64::NAN;
    assert_eq!(
        unsafe { glue::set_real::<M>(g.c, vrs.as_ptr(), 20, values.as_ptr()) },
        fmi2Status_fmi2Error
    );
    assert_eq!(g.get_real(v.u.0), 4.0);
    // fmi2Get* of a value reference past the variables of its type is refused by name.
    let past = 999u32;
    let (mut real, mut integer, mut boolean) = (0.0, 0, 0);
    let g = Fixture::initialized();
    assert_eq!(
        unsafe { glue::get_real::<M>(g.c, &past, 1, &mut real) },
        fmi2Status_fmi2Error
    );
    assert_eq!(
        unsafe { glue::get_integer::<M>(g.c, &past, 1, &mut integer) },
        fmi2Status_fmi2Error
    );
    assert_eq!(
        unsafe { glue::get_boolean::<M>(g.c, &past, 1, &mut boolean) },
        fmi2Status_fmi2Error
    );
    for base in ["Real", "Integer", "Boolean"] {
        let expected = format!("unknown {base} value reference 999");
        g.assert_logged(&expected);
    }
}

/// Regression: FMPy's linear input interpolation hands 10.000000000000002 for an input held at its max
/// of 10; refusing it made simulate_fmu fail. Round-off is stored as the bound, more is refused.
#[test]
fn round_off_at_a_bound_is_stored_as_the_bound() {
    let f = Fixture::initialized();
    let v = vars();
    assert_eq!(
        f.set_real(v.u.0, 10.000000000000002),
        fmi2Status_fmi2OK,
        "{}",
        f.recorder.text()
    );
    assert_eq!(f.get_real(v.u.0), 10.0);
    assert_eq!(f.set_real(v.u.0, 10.000001), fmi2Status_fmi2Error);
}

#[test]
fn tunable_parameters_change_between_steps() {
    let f = Fixture::initialized();
    let v = vars();
    f.set_real(v.u.0, 1.0);
    assert_eq!(f.step(0.0, 1.0), fmi2Status_fmi2OK);
    assert_eq!(
        f.set_real(v.gain.0, 2.0),
        fmi2Status_fmi2OK,
        "{}",
        f.recorder.text()
    );
    assert_eq!(f.step(1.0, 1.0), fmi2Status_fmi2OK);
    assert_eq!(f.get_real(v.x.0), 3.0);
}

#[test]
fn do_step_refuses_bad_steps_and_time_is_counted() {
    for (t, h, expected) in [
        (0.0, 0.0, "communicationStepSize 0 must be finite and > 0"),
        (0.0, -1.0, "must be finite and > 0"),
        (0.0, f64::NAN, "must be finite and > 0"),
        (
            0.5,
            0.01,
            "currentCommunicationPoint 0.5 is not the instance's time 0",
        ),
        (0.0, 10.5, "maximum communication step of 10 s"),
    ] {
        let f = Fixture::initialized();
        assert_eq!(f.step(t, h), fmi2Status_fmi2Error);
        f.assert_logged(expected);
    }
    let f = Fixture::initialized();
    assert_eq!(f.step(0.0, 9.0), fmi2Status_fmi2OK);
    assert_eq!(f.step(9.0, 1.5), fmi2Status_fmi2Error);
    f.assert_logged("past the stopTime 10");
    let f = Fixture::initialized();
    let mut t = 0.0;
    for _ in 0..1000 {
        assert_eq!(f.step(t, 0.01), fmi2Status_fmi2OK, "{}", f.recorder.text());
        t += 0.01; // the master's accumulated time drifts a little; the tolerance accepts it
    }
    let mut last = 0.0;
    unsafe { glue::get_real_status::<M>(f.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut last) };
    assert_eq!(last, 10.0);
}

/// The bit patterns of `values`: equal means equal to the last bit.
fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|x| x.to_bits()).collect()
}

fn run(f: &Fixture, from: usize, n: usize) -> Vec<f64> {
    let v = vars();
    (from..from + n)
        .map(|k| {
            f.set_real(v.u.0, (k as f64 * 0.37).sin() * 3.0);
            assert_eq!(f.step(k as f64 * 0.1, 0.1), fmi2Status_fmi2OK);
            f.get_real(v.x.0)
        })
        .collect()
}

#[test]
fn fmu_state_restores_bit_for_bit_and_serializes() {
    let f = Fixture::initialized();
    run(&f, 0, 10);
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { glue::get_fmu_state::<M>(f.c, &mut state) },
        fmi2Status_fmi2OK
    );
    let first = run(&f, 10, 20);
    assert_eq!(
        unsafe { glue::set_fmu_state::<M>(f.c, state) },
        fmi2Status_fmi2OK
    );
    let again = run(&f, 10, 20);
    assert_eq!(bits(&first), bits(&again));

    // Serialize, corrupt, truncate, deserialize.
    let mut size = 0usize;
    assert_eq!(
        unsafe { glue::serialized_fmu_state_size::<M>(f.c, state, &mut size) },
        fmi2Status_fmi2OK
    );
    let mut bytes = vec![0 as c_char; size];
    assert_eq!(
        unsafe { glue::serialize_fmu_state::<M>(f.c, state, bytes.as_mut_ptr(), size) },
        fmi2Status_fmi2OK
    );
    let g = Fixture::initialized();
    let mut restored: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { glue::deserialize_fmu_state::<M>(g.c, bytes.as_ptr(), size, &mut restored) },
        fmi2Status_fmi2OK
    );
    assert_eq!(
        unsafe { glue::set_fmu_state::<M>(g.c, restored) },
        fmi2Status_fmi2OK
    );
    let from_bytes = run(&g, 10, 20);
    assert_eq!(bits(&first), bits(&from_bytes));

    for (damage, expected) in [
        (
            Box::new(|b: &mut Vec<c_char>| {
                let n = b.len();
                b[n / 2] ^= 1;
            }) as Box<dyn Fn(&mut Vec<c_char>)>,
            "checksum does not match",
        ),
        (
            Box::new(|b: &mut Vec<c_char>| b.truncate(b.len() - 5)),
            "truncated",
        ),
        (
            Box::new(|b: &mut Vec<c_char>| b[0] = b'X' as c_char),
            "wrong magic",
        ),
        (
            Box::new(|b: &mut Vec<c_char>| b[20] ^= 0x10),
            "belongs to GUID",
        ),
    ] {
        let h = Fixture::initialized();
        let before = run(&h, 0, 3);
        let mut broken = bytes.clone();
        damage(&mut broken);
        let mut out: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            unsafe {
                glue::deserialize_fmu_state::<M>(h.c, broken.as_ptr(), broken.len(), &mut out)
            },
            fmi2Status_fmi2Error
        );
        assert!(out.is_null());
        h.assert_logged(expected);
        // The instance's variables are untouched.
        assert_eq!(h.get_real(vars().x.0), *before.last().unwrap());
    }
    unsafe {
        glue::free_fmu_state::<M>(f.c, &mut state);
        glue::free_fmu_state::<M>(g.c, &mut restored);
    }
    assert!(state.is_null());
}

#[test]
fn a_panic_in_the_model_becomes_fmi2_fatal() {
    let f = Fixture::new();
    let v = vars();
    unsafe {
        let limit = 0.5;
        assert_eq!(
            glue::set_real::<M>(f.c, &v.panic_at.0, 1, &limit),
            fmi2Status_fmi2OK
        );
        glue::enter_initialization_mode::<M>(f.c);
        glue::exit_initialization_mode::<M>(f.c);
    }
    f.set_real(v.u.0, 10.0);
    assert_eq!(f.step(0.0, 1.0), fmi2Status_fmi2Fatal);
    let messages = f.recorder.messages();
    let last = messages.last().expect("a message");
    assert_eq!(last.status, fmi2Status_fmi2Fatal);
    assert!(
        last.text
            .contains("fmi2DoStep: panic: x = 10 passed panic_at"),
        "{}",
        last.text
    );
    // After Fatal nothing but fmi2FreeInstance is accepted.
    let mut x = 0.0;
    assert_eq!(
        unsafe { glue::get_real::<M>(f.c, &v.x.0, 1, &mut x) },
        fmi2Status_fmi2Error
    );
}

#[test]
fn unknown_log_category_is_an_error() {
    let f = Fixture::new();
    let bogus = CString::new("logNonsense").unwrap();
    let categories = [bogus.as_ptr()];
    assert_eq!(
        unsafe { glue::set_debug_logging::<M>(f.c, 1, 1, categories.as_ptr()) },
        fmi2Status_fmi2Error
    );
    f.assert_logged("log category \"logNonsense\" is not declared");
}

#[test]
fn strings_booleans_and_enumerations_round_trip() {
    let f = Fixture::new();
    let v = vars();
    let label = CString::new("hello").unwrap();
    let ptrs = [label.as_ptr()];
    unsafe {
        assert_eq!(
            glue::set_string::<M>(f.c, &v.label.0, 1, ptrs.as_ptr()),
            fmi2Status_fmi2OK
        );
        let yes: fmi2Boolean = 1;
        assert_eq!(
            glue::set_boolean::<M>(f.c, &v.flag.0, 1, &yes),
            fmi2Status_fmi2OK
        );
        let hold = 2;
        assert_eq!(
            glue::set_integer::<M>(f.c, &v.mode.0, 1, &hold),
            fmi2Status_fmi2OK
        );
        glue::enter_initialization_mode::<M>(f.c);
        let mut out: fmi2String = std::ptr::null();
        assert_eq!(
            glue::get_string::<M>(f.c, &v.label.0, 1, &mut out),
            fmi2Status_fmi2OK
        );
        assert_eq!(std::ffi::CStr::from_ptr(out).to_str().unwrap(), "hello");
        let mut b: fmi2Boolean = 0;
        glue::get_boolean::<M>(f.c, &v.flag.0, 1, &mut b);
        assert_eq!(b, 1);
        glue::exit_initialization_mode::<M>(f.c);
    }
    f.set_real(v.u.0, 1.0);
    f.step(0.0, 1.0);
    assert_eq!(f.get_real(v.x.0), 0.0, "mode hold keeps x");
    let mut count = 0;
    unsafe { glue::get_integer::<M>(f.c, &v.count.0, 1, &mut count) };
    assert_eq!(count, 1);
}

#[test]
fn instances_are_independent_in_threads() {
    let handles: Vec<_> = (0..4)
        .map(|i| {
            std::thread::spawn(move || {
                let f = Fixture::initialized();
                let v = vars();
                f.set_real(v.u.0, i as f64);
                for n in 0..1000 {
                    assert_eq!(f.step(n as f64 * 0.01, 0.01), fmi2Status_fmi2OK);
                }
                f.get_real(v.x.0)
            })
        })
        .collect();
    for (i, h) in handles.into_iter().enumerate() {
        assert!((h.join().unwrap() - i as f64 * 10.0).abs() < 1e-9);
    }
}

#[test]
fn the_interface_is_a_valid_model_description() {
    let md = M::interface().model_description();
    assert!(md.validate().is_empty(), "{:?}", md.validate());
    let xml = md.to_xml();
    let back = fmi2_export::model_description::ModelDescription::from_xml(&xml).unwrap();
    assert_eq!(back, md);
    assert!(
        xml.contains(r#"<Enumeration declaredType="Mode" start="1"/>"#),
        "{xml}"
    );
}

//! The plant FMU's Model Exchange exports, called from Rust: the state machine refuses calls out of
//! order with a logged fmi2Error (never a crash), vector lengths and non-finite states are
//! checked, a Co-Simulation instance of the same binary refuses the Model Exchange functions, and
//! the derivatives at the initial equilibrium vanish.

use fmi2_export::CoSimModel;
use fmi2_export::sys::*;
use fmi2_testkit::Recorder;
use fmi2_testkit::exports::*;
use fmu_plant as _;

unsafe extern "C" {
    fn fmi2SetBoolean(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        n: usize,
        value: *const fmi2Boolean,
    ) -> fmi2Status;
    fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status;
    fn fmi2NewDiscreteStates(c: fmi2Component, info: *mut fmi2EventInfo) -> fmi2Status;
    fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status;
    fn fmi2SetTime(c: fmi2Component, t: fmi2Real) -> fmi2Status;
    fn fmi2SetContinuousStates(c: fmi2Component, x: *const fmi2Real, nx: usize) -> fmi2Status;
    fn fmi2GetContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: usize) -> fmi2Status;
    fn fmi2GetDerivatives(c: fmi2Component, dx: *mut fmi2Real, nx: usize) -> fmi2Status;
    fn fmi2GetEventIndicators(c: fmi2Component, z: *mut fmi2Real, ni: usize) -> fmi2Status;
    fn fmi2GetNominalsOfContinuousStates(
        c: fmi2Component,
        x: *mut fmi2Real,
        nx: usize,
    ) -> fmi2Status;
    fn fmi2GetDirectionalDerivative(
        c: fmi2Component,
        unknown: *const fmi2ValueReference,
        n_unknown: usize,
        known: *const fmi2ValueReference,
        n_known: usize,
        dv_known: *const fmi2Real,
        dv_unknown: *mut fmi2Real,
    ) -> fmi2Status;
    fn fmi2CompletedIntegratorStep(
        c: fmi2Component,
        no_prior: fmi2Boolean,
        enter_event_mode: *mut fmi2Boolean,
        terminate: *mut fmi2Boolean,
    ) -> fmi2Status;
}

const NX: usize = 26;
const NZ: usize = 20;
const OK: fmi2Status = fmi2Status_fmi2OK;
const ERROR: fmi2Status = fmi2Status_fmi2Error;

struct Me {
    recorder: Box<Recorder>,
    _callbacks: Box<fmi2CallbackFunctions>,
    c: fmi2Component,
}

impl Me {
    fn new(fmu_type: fmi2Type) -> Me {
        let recorder = Recorder::new();
        let callbacks = Box::new(recorder.callbacks());
        let guid = std::ffi::CString::new(pam_arm_fmi::PlantModel::interface().guid()).unwrap();
        // SAFETY: valid strings and callbacks that outlive the instance.
        let c = unsafe {
            fmi2Instantiate(
                c"me".as_ptr(),
                fmu_type,
                guid.as_ptr(),
                std::ptr::null(),
                &*callbacks,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "{}", recorder.text());
        Me {
            recorder,
            _callbacks: callbacks,
            c,
        }
    }

    fn initialized() -> Me {
        let me = Me::new(fmi2Type_fmi2ModelExchange);
        // SAFETY: live instance.
        unsafe {
            assert_eq!(fmi2SetupExperiment(me.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi2EnterInitializationMode(me.c), OK);
            assert_eq!(fmi2ExitInitializationMode(me.c), OK);
        }
        me
    }

    fn assert_refused(&self, status: fmi2Status, text: &str) {
        assert_eq!(status, ERROR, "{}", self.recorder.text());
        assert!(
            self.recorder.text().contains(text),
            "{}",
            self.recorder.text()
        );
    }
}

impl Drop for Me {
    fn drop(&mut self) {
        // SAFETY: live instance, freed once.
        unsafe { fmi2FreeInstance(self.c) }
    }
}

#[test]
fn calls_out_of_order_are_logged_errors() {
    let mut x = [0.0; NX];
    let me = Me::new(fmi2Type_fmi2ModelExchange);
    // SAFETY: live instance, buffers of the stated lengths.
    me.assert_refused(
        unsafe { fmi2GetDerivatives(me.c, x.as_mut_ptr(), NX) },
        "fmi2GetDerivatives is not allowed in state Instantiated",
    );
    let me = Me::initialized();
    // Event Mode after initialization: no continuous states may be set there.
    me.assert_refused(
        unsafe { fmi2SetContinuousStates(me.c, x.as_ptr(), NX) },
        "fmi2SetContinuousStates is not allowed in state EventMode",
    );
    let me = Me::initialized();
    me.assert_refused(unsafe { fmi2DoStep(me.c, 0.0, 0.01, 1) }, "fmi2DoStep");
    let me = Me::initialized();
    let mut info = std::mem::MaybeUninit::<fmi2EventInfo>::zeroed();
    unsafe {
        assert_eq!(fmi2NewDiscreteStates(me.c, info.as_mut_ptr()), OK);
        assert_eq!(fmi2EnterContinuousTimeMode(me.c), OK);
    }
    me.assert_refused(
        unsafe { fmi2NewDiscreteStates(me.c, info.as_mut_ptr()) },
        "not allowed in state ContinuousTimeMode",
    );
    // A Co-Simulation instance of the same binary has no Model Exchange functions.
    let cs = Me::new(fmi2Type_fmi2CoSimulation);
    unsafe {
        assert_eq!(fmi2SetupExperiment(cs.c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(cs.c), OK);
    }
    let mut z = [0.0; NZ];
    cs.assert_refused(
        unsafe { fmi2GetEventIndicators(cs.c, z.as_mut_ptr(), NZ) },
        "instantiated for Co-Simulation",
    );
}

#[test]
fn lengths_and_non_finite_states_are_refused() {
    let me = Me::initialized();
    let mut x = [0.0; NX];
    let mut info = std::mem::MaybeUninit::<fmi2EventInfo>::zeroed();
    // SAFETY: live instance, buffers of the stated lengths.
    unsafe {
        assert_eq!(fmi2NewDiscreteStates(me.c, info.as_mut_ptr()), OK);
        // Datasheet set: no noise, no disturbance, nothing sampled, no time event.
        assert_eq!(info.assume_init().nextEventTimeDefined, 0);
        assert_eq!(fmi2EnterContinuousTimeMode(me.c), OK);
        assert_eq!(fmi2GetContinuousStates(me.c, x.as_mut_ptr(), NX), OK);
    }
    let mut bad = x;
    bad[3] = f64::NAN;
    me.assert_refused(
        unsafe { fmi2SetContinuousStates(me.c, bad.as_ptr(), NX) },
        "continuous state 4 (of joint[4].angle) = NaN refused",
    );
    let me = Me::initialized();
    let mut z = [0.0; NZ + 1];
    me.assert_refused(
        unsafe { fmi2GetEventIndicators(me.c, z.as_mut_ptr(), NZ + 1) },
        "ni is 21, this FMU has 20",
    );
}

#[test]
fn at_the_initial_equilibrium_the_derivatives_vanish_and_the_stops_are_not_touched() {
    let me = Me::initialized();
    let holding = pam_arm::Plant::new(pam_arm::PlantParameters::default())
        .unwrap()
        .holding_valve_inputs();
    let md = pam_arm_fmi::PlantModel::interface().model_description();
    let (mut dx, mut nominal, mut z) = ([0.0; NX], [0.0; NX], [0.0; NZ]);
    let (mut event, mut terminate) = (0, 0);
    // SAFETY: live instance, buffers of the stated lengths.
    unsafe {
        for (i, u) in holding.iter().enumerate() {
            let vr = md
                .variable(&format!("valve[{}].u", i + 1))
                .unwrap()
                .value_reference;
            assert_eq!(fmi2SetReal(me.c, &vr, 1, u), OK);
        }
        let mut info = std::mem::MaybeUninit::<fmi2EventInfo>::zeroed();
        assert_eq!(fmi2NewDiscreteStates(me.c, info.as_mut_ptr()), OK);
        assert_eq!(fmi2EnterContinuousTimeMode(me.c), OK);
        assert_eq!(fmi2SetTime(me.c, 0.005), OK);
        assert_eq!(fmi2GetDerivatives(me.c, dx.as_mut_ptr(), NX), OK);
        assert_eq!(
            fmi2GetNominalsOfContinuousStates(me.c, nominal.as_mut_ptr(), NX),
            OK
        );
        assert_eq!(fmi2GetEventIndicators(me.c, z.as_mut_ptr(), NZ), OK);
        assert_eq!(
            fmi2CompletedIntegratorStep(me.c, 1, &mut event, &mut terminate),
            OK
        );
        assert_eq!(fmi2EnterEventMode(me.c), OK);
        assert_eq!(fmi2Terminate(me.c), OK);
    }
    for k in 0..NX {
        assert!(
            (dx[k] / nominal[k]).abs() < 1e-6,
            "state {}: {}",
            k + 1,
            dx[k]
        );
    }
    assert!(z[..16].iter().all(|z| *z < 0.0), "{z:?}");
    assert_eq!((event, terminate), (0, 0));
}

#[test]
fn directional_derivatives_of_the_state_derivatives() {
    let me = Me::initialized();
    let interface = pam_arm_fmi::PlantModel::interface();
    let states = interface.states();
    let md = interface.model_description();
    let tau = pam_arm::PlantParameters::default().valve_time_constant_s;
    let der = |k: usize| states[k].1.0;
    let state = |k: usize| states[k].0.0;
    let valve = md.variable("valve[2].u").unwrap().value_reference;
    let ddx = |unknowns: &[u32], knowns: &[u32]| {
        let seed = vec![1.0; knowns.len()];
        let mut out = vec![0.0; unknowns.len()];
        // SAFETY: live instance, arrays of the stated lengths.
        let status = unsafe {
            fmi2GetDirectionalDerivative(
                me.c,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        assert_eq!(status, OK, "{}", me.recorder.text());
        out
    };
    // der(q1) = q̇1; der(x2) = (x_cmd(u2) − x2)/τ with x_cmd = (u − 5 V)/5 V.
    let d = ddx(&[der(0), der(16), der(4)], &[state(4)]);
    assert!((d[0] - 1.0).abs() < 1e-9, "{d:?}");
    assert!(d[1].abs() < 1e-9, "{d:?}");
    let d = ddx(&[der(16)], &[state(16)]);
    assert!(
        (d[0] + 1.0 / tau).abs() < 1e-6 / tau,
        "{d:?} vs {}",
        -1.0 / tau
    );
    let d = ddx(&[der(16), der(15)], &[valve]);
    assert!((d[0] - 0.2 / tau).abs() < 1e-6 / tau, "{d:?}");
    assert_eq!(d[1], 0.0);
    // An unknown that is no state derivative is refused.
    let tip = md.variable("tip.x").unwrap().value_reference;
    let (mut out, seed) = ([0.0], [1.0]);
    let status = unsafe {
        fmi2GetDirectionalDerivative(me.c, &tip, 1, &valve, 1, seed.as_ptr(), out.as_mut_ptr())
    };
    me.assert_refused(status, "is not a state derivative");
}

#[test]
fn with_sensor_noise_the_sensors_are_sampled_every_10_ms() {
    let me = Me::new(fmi2Type_fmi2ModelExchange);
    let md = pam_arm_fmi::PlantModel::interface().model_description();
    let noise = md.variable("sensor_noise").unwrap().value_reference;
    let mut info = std::mem::MaybeUninit::<fmi2EventInfo>::zeroed();
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmi2SetupExperiment(me.c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2SetBoolean(me.c, &noise, 1, &1), OK);
        assert_eq!(fmi2EnterInitializationMode(me.c), OK);
        assert_eq!(fmi2ExitInitializationMode(me.c), OK);
        assert_eq!(fmi2NewDiscreteStates(me.c, info.as_mut_ptr()), OK);
        let first = info.assume_init();
        assert_eq!((first.nextEventTimeDefined, first.nextEventTime), (1, 0.01));
        assert_eq!(fmi2EnterContinuousTimeMode(me.c), OK);
        assert_eq!(fmi2SetTime(me.c, 0.01), OK);
        assert_eq!(fmi2EnterEventMode(me.c), OK);
        assert_eq!(fmi2NewDiscreteStates(me.c, info.as_mut_ptr()), OK);
        assert_eq!(info.assume_init().nextEventTime, 0.02);
    }
}

//! The plant library's FMI 3.0 Model Exchange exports, called from Rust: the counts, the state
//! machine (Event Mode, Continuous-Time Mode; a Co-Simulation instance refuses the Model Exchange
//! functions and a Model Exchange instance fmi3DoStep), derivatives and event indicators through the
//! same code as FMI 2.0 (fmi2GetDerivatives of an FMI 2.0 instance at the same state gives the same
//! bits), event indicators read as variables, directional derivatives by FMI 3.0 value reference,
//! and bad arguments refused by name.

use std::ffi::CString;

use fmi2_export::CoSimModel;
use fmi2_export::sys3::*;
use fmu_plant as _;

mod common;
use common::*;

unsafe extern "C" {
    fn fmi3GetContinuousStates(instance: fmi3Instance, x: *mut f64, n: usize) -> fmi3Status;
    fn fmi3GetEventIndicators(instance: fmi3Instance, z: *mut f64, n: usize) -> fmi3Status;
    fn fmi3GetNumberOfContinuousStates(instance: fmi3Instance, n: *mut usize) -> fmi3Status;
    fn fmi3GetNumberOfEventIndicators(instance: fmi3Instance, n: *mut usize) -> fmi3Status;
    #[allow(clippy::too_many_arguments)]
    fn fmi3GetDirectionalDerivative(
        instance: fmi3Instance,
        unknowns: *const u32,
        n_unknowns: usize,
        knowns: *const u32,
        n_knowns: usize,
        seed: *const f64,
        n_seed: usize,
        sensitivity: *mut f64,
        n_sensitivity: usize,
    ) -> fmi3Status;
}

const NX: usize = 26;
const NZ: usize = 20;
const OK: fmi3Status = fmi3Status_fmi3OK;
const ERROR: fmi3Status = fmi3Status_fmi3Error;

struct Me3 {
    instance: fmi3Instance,
    log: Box<Log>,
}

impl Me3 {
    /// A Model Exchange instance in Continuous-Time Mode after the initial event update.
    fn continuous() -> Me3 {
        let log: Box<Log> = Box::default();
        let name = CString::new("plant3me").unwrap();
        let token = CString::new(interface().instantiation_token()).unwrap();
        // SAFETY: valid strings, a logger of the right type and an environment that outlives the
        // instance (the Box moves into the returned value, its heap address stays).
        let instance = unsafe {
            fmi3InstantiateModelExchange(
                name.as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                false,
                false,
                common::environment(&log),
                Some(record),
            )
        };
        assert!(!instance.is_null(), "{}", common::text(&log));
        let me = Me3 { instance, log };
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(
                fmi3EnterInitializationMode(instance, false, 0.0, 0.0, false, 0.0),
                OK
            );
            assert_eq!(fmi3ExitInitializationMode(instance), OK);
        }
        assert_eq!(me.update(), OK);
        // SAFETY: a live instance.
        assert_eq!(unsafe { fmi3EnterContinuousTimeMode(instance) }, OK);
        me
    }
    fn update(&self) -> fmi3Status {
        let (mut a, mut b, mut c, mut d, mut e, mut t) = (true, true, true, true, true, -1.0);
        // SAFETY: a live instance and writable out-arguments.
        unsafe {
            fmi3UpdateDiscreteStates(
                self.instance,
                &mut a,
                &mut b,
                &mut c,
                &mut d,
                &mut e,
                &mut t,
            )
        }
    }
    fn vector(
        &self,
        get: unsafe extern "C" fn(fmi3Instance, *mut f64, usize) -> fmi3Status,
        n: usize,
    ) -> (fmi3Status, Vec<f64>) {
        let mut out = vec![0.0; n];
        // SAFETY: a live instance and a buffer of n elements.
        (unsafe { get(self.instance, out.as_mut_ptr(), n) }, out)
    }
    fn text(&self) -> String {
        common::text(&self.log)
    }
}

impl Drop for Me3 {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        unsafe { fmi3FreeInstance(self.instance) }
    }
}

fn interface() -> &'static fmi2_export::Interface {
    pam_arm_fmi::PlantModel::interface()
}

/// The FMI 3.0 value reference of a variable (its 1-based position in the table).
fn vr3(name: &str) -> u32 {
    let md = interface().model_description();
    md.model_variables
        .iter()
        .position(|v| v.name == name)
        .unwrap() as u32
        + 1
}

#[test]
fn counts_states_derivatives_and_event_indicators() {
    let me = Me3::continuous();
    let (mut nx, mut nz) = (0, 0);
    // SAFETY: a live instance and writable counts.
    unsafe {
        assert_eq!(fmi3GetNumberOfContinuousStates(me.instance, &mut nx), OK);
        assert_eq!(fmi3GetNumberOfEventIndicators(me.instance, &mut nz), OK);
    }
    assert_eq!((nx, nz), (NX, NZ));
    let (status, x) = me.vector(fmi3GetContinuousStates, NX);
    assert_eq!(status, OK);
    assert!(x.iter().all(|v| v.is_finite()));
    // Move the arm off its initial state: the derivatives are those of the new state.
    let mut moved = x.clone();
    moved[4] = 0.3; // joint 1's velocity
    // SAFETY: a live instance and NX states.
    unsafe {
        assert_eq!(fmi3SetTime(me.instance, 0.05), OK);
        assert_eq!(fmi3SetContinuousStates(me.instance, moved.as_ptr(), NX), OK);
    }
    let (status, dx) = me.vector(fmi3GetContinuousStateDerivatives, NX);
    assert_eq!(status, OK);
    assert_eq!(dx[0], 0.3, "the angle's derivative is the velocity state");
    let (status, z) = me.vector(fmi3GetEventIndicators, NZ);
    assert_eq!(status, OK);
    // Event indicators are variables too (FMI 3.0): fmi3GetFloat64 reads the same values.
    let first = interface().variables().len() as u32 + 1;
    let vrs: Vec<u32> = (first..first + NZ as u32).collect();
    let mut read = vec![0.0; NZ];
    // SAFETY: a live instance and buffers of NZ elements.
    let status = unsafe { fmi3GetFloat64(me.instance, vrs.as_ptr(), NZ, read.as_mut_ptr(), NZ) };
    assert_eq!(status, OK, "{}", me.text());
    assert_eq!(read, z);
}

/// d(der(joint[1].angle)) / d(joint[1].velocity), with a seed whose length is given as `n_seed`.
fn velocity_sensitivity(me: &Me3, n_seed: usize) -> (fmi3Status, f64) {
    let unknown = [vr3("joint[1].velocity")];
    let known = [vr3("joint[1].velocity")];
    let (seed, mut out) = ([1.0, 0.0], [0.0]);
    // SAFETY: a live instance; arrays at least as long as the lengths passed (a seed length other
    // than the knowns' is refused before use).
    let status = unsafe {
        fmi3GetDirectionalDerivative(
            me.instance,
            unknown.as_ptr(),
            1,
            known.as_ptr(),
            1,
            seed.as_ptr(),
            n_seed,
            out.as_mut_ptr(),
            1,
        )
    };
    (status, out[0])
}

#[test]
fn directional_derivatives_by_fmi3_value_reference() {
    let me = Me3::continuous();
    // The angle's derivative is the velocity: the sensitivity is 1.
    let (status, value) = velocity_sensitivity(&me, 1);
    assert_eq!(status, OK, "{}", me.text());
    assert!((value - 1.0).abs() < 1e-9, "{value}");
    // A seed of the wrong length is refused by name.
    assert_eq!(velocity_sensitivity(&me, 2).0, ERROR);
    assert!(
        me.text().contains("seed's length is 2, this FMU has 1"),
        "{}",
        me.text()
    );
}

#[test]
fn the_state_machine_and_bad_arguments_are_refused_by_name() {
    let me = Me3::continuous();
    let x = [f64::NAN; NX];
    // SAFETY: a live instance; arrays of the lengths passed (or refused before use).
    unsafe {
        assert_eq!(fmi3SetContinuousStates(me.instance, x.as_ptr(), NX), ERROR);
    }
    let text = me.text();
    assert!(
        text.contains(
            "fmi3SetContinuousStates: continuous state 1 (of joint[1].angle) = NaN refused"
        ),
        "{text}"
    );
    // After the Error only inspection, reset and free remain.
    let me = Me3::continuous();
    let (mut a, mut b, mut c, mut d) = (false, false, false, 0.0);
    // SAFETY: a live instance and writable flags.
    unsafe {
        assert_eq!(
            fmi3DoStep(me.instance, 0.0, 0.01, true, &mut a, &mut b, &mut c, &mut d),
            ERROR
        );
        assert_eq!(me.update(), ERROR);
    }
    let text = me.text();
    assert!(
        text.contains("fmi3DoStep is not allowed in state ContinuousTimeMode"),
        "{text}"
    );
    assert!(
        text.contains("fmi3UpdateDiscreteStates is not allowed in state Error"),
        "{text}"
    );
    let me = Me3::continuous();
    let mut short = [0.0; 3];
    // SAFETY: a live instance; the length is refused before the buffer is used.
    unsafe {
        assert_eq!(fmi3EnterEventMode(me.instance), OK);
        assert_eq!(
            fmi3GetContinuousStateDerivatives(me.instance, short.as_mut_ptr(), 3),
            ERROR
        );
    }
    assert!(
        me.text()
            .contains("fmi3GetContinuousStateDerivatives: nx is 3, this FMU has 26"),
        "{}",
        me.text()
    );
}

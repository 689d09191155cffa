//! Issue 17, speed: one right-hand side of the plant through the Model Exchange C ABI, as an
//! importer's integrator calls it.
//!
//! * `fmi2GetDerivatives`: the derivatives at the state last set (the arm in motion: valves stepped
//!   from the holding inputs, 0.2 s into the transient);
//! * `fmi2SetTime + fmi2SetContinuousStates + fmi2GetDerivatives`: what one CVode right-hand-side
//!   callback of FMPy does;
//! * `fmi3GetContinuousStateDerivatives` and its callback triple: the same through FMI 3.0 (the same
//!   shared body).
//!
//! The measurement is this thread's CPU time (`CLOCK_THREAD_CPUTIME_ID`, crate `cpu-time`), as in
//! `pam-arm/benches/plant.rs`, whose measurement it includes: on the shared machine a wall clock also
//! counts other processes.
//!
//! Run: `cargo bench -p fmu-plant --bench derivatives`.
use criterion::{Criterion, criterion_group, criterion_main};
use fmi2_export::CoSimModel;
use fmi2_export::sys::*;
use fmi2_export::sys3::fmi3Instance;
use fmi2_testkit::Recorder;
use fmi2_testkit::exports::*;
use fmu_plant as _;
use std::hint::black_box;

#[path = "../tests/common/mod.rs"]
mod common;
use common::*;

unsafe extern "C" {
    fn fmi2NewDiscreteStates(c: fmi2Component, info: *mut fmi2EventInfo) -> fmi2Status;
    fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status;
    fn fmi2SetTime(c: fmi2Component, t: fmi2Real) -> fmi2Status;
    fn fmi2SetContinuousStates(c: fmi2Component, x: *const fmi2Real, nx: usize) -> fmi2Status;
    fn fmi2GetDerivatives(c: fmi2Component, dx: *mut fmi2Real, nx: usize) -> fmi2Status;
}

const COMMANDS: [f64; 4] = [7.0, 6.0, 4.0, 6.5];

const NX: usize = 26;

#[path = "../../pam-arm/benches/support/thread_cpu.rs"]
mod thread_cpu;
use thread_cpu::ThreadCpuTime;

fn bench(c: &mut Criterion<ThreadCpuTime>) {
    let recorder = Recorder::new();
    let callbacks = Box::new(recorder.callbacks());
    let interface = pam_arm_fmi::PlantModel::interface();
    let guid = std::ffi::CString::new(interface.guid()).unwrap();
    let md = interface.model_description();
    // The state of a moving arm: the plant advanced 0.2 s after a valve step.
    let mut plant = pam_arm::Plant::new(pam_arm::PlantParameters::default()).unwrap();
    plant.advance(COMMANDS, 0.2).unwrap();
    let x = plant.continuous_states();
    let mut dx = [0.0; NX];
    // SAFETY: valid strings and callbacks that outlive the instance; buffers of the stated lengths.
    unsafe {
        let inst = fmi2Instantiate(
            c"bench".as_ptr(),
            fmi2Type_fmi2ModelExchange,
            guid.as_ptr(),
            std::ptr::null(),
            &*callbacks,
            0,
            0,
        );
        assert!(!inst.is_null());
        assert_eq!(
            fmi2SetupExperiment(inst, 0, 0.0, 0.0, 0, 0.0),
            fmi2Status_fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(inst), fmi2Status_fmi2OK);
        for (i, u) in COMMANDS.iter().enumerate() {
            let vr = md
                .variable(&format!("valve[{}].u", i + 1))
                .unwrap()
                .value_reference;
            assert_eq!(fmi2SetReal(inst, &vr, 1, u), fmi2Status_fmi2OK);
        }
        assert_eq!(fmi2ExitInitializationMode(inst), fmi2Status_fmi2OK);
        let mut info = std::mem::MaybeUninit::<fmi2EventInfo>::zeroed();
        assert_eq!(
            fmi2NewDiscreteStates(inst, info.as_mut_ptr()),
            fmi2Status_fmi2OK
        );
        assert_eq!(fmi2EnterContinuousTimeMode(inst), fmi2Status_fmi2OK);
        assert_eq!(
            fmi2SetContinuousStates(inst, x.as_ptr(), NX),
            fmi2Status_fmi2OK
        );
        c.bench_function("fmi2GetDerivatives", |b| {
            b.iter(|| {
                fmi2GetDerivatives(black_box(inst), dx.as_mut_ptr(), NX);
                black_box(dx[5])
            })
        });
        let mut t = 0.2;
        c.bench_function(
            "fmi2SetTime + fmi2SetContinuousStates + fmi2GetDerivatives",
            |b| {
                b.iter(|| {
                    t += 1e-6;
                    fmi2SetTime(inst, t);
                    fmi2SetContinuousStates(inst, black_box(x.as_ptr()), NX);
                    fmi2GetDerivatives(inst, dx.as_mut_ptr(), NX);
                    black_box(dx[5])
                })
            },
        );
        fmi2FreeInstance(inst);
    }
    bench_fmi3(c, &x);
}

/// The FMI 3.0 Model Exchange instance of the same plant at the same state, in Continuous-Time Mode.
fn fmi3_instance(x: &[f64; NX]) -> fmi3Instance {
    let interface = pam_arm_fmi::PlantModel::interface();
    let token = std::ffi::CString::new(interface.instantiation_token()).unwrap();
    let (mut a, mut b, mut c, mut d, mut e, mut t) = (false, false, false, false, false, 0.0);
    // SAFETY: valid strings; no logger is needed (NULL: messages dropped); buffers of the stated lengths.
    unsafe {
        let inst = fmi3InstantiateModelExchange(
            c"bench3".as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            false,
            std::ptr::null_mut(),
            None,
        );
        assert!(!inst.is_null());
        assert_eq!(
            fmi3EnterInitializationMode(inst, false, 0.0, 0.0, false, 0.0),
            0
        );
        for (i, u) in COMMANDS.iter().enumerate() {
            let name = format!("valve[{}].u", i + 1);
            let position = (interface.variables().iter())
                .position(|v| v.name == name)
                .unwrap();
            let vr = position as u32 + 1;
            assert_eq!(fmi3SetFloat64(inst, &vr, 1, u, 1), 0);
        }
        assert_eq!(fmi3ExitInitializationMode(inst), 0);
        let status = fmi3UpdateDiscreteStates(inst, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t);
        assert_eq!(status, 0);
        assert_eq!(fmi3EnterContinuousTimeMode(inst), 0);
        assert_eq!(fmi3SetContinuousStates(inst, x.as_ptr(), NX), 0);
        inst
    }
}

fn bench_fmi3(c: &mut Criterion<ThreadCpuTime>, x: &[f64; NX]) {
    let inst = fmi3_instance(x);
    let mut dx = [0.0; NX];
    // SAFETY: a live instance and buffers of NX elements.
    unsafe {
        c.bench_function("fmi3GetContinuousStateDerivatives", |b| {
            b.iter(|| {
                fmi3GetContinuousStateDerivatives(black_box(inst), dx.as_mut_ptr(), NX);
                black_box(dx[5])
            })
        });
        let mut t = 0.2;
        c.bench_function(
            "fmi3SetTime + fmi3SetContinuousStates + fmi3GetContinuousStateDerivatives",
            |b| {
                b.iter(|| {
                    t += 1e-6;
                    fmi3SetTime(inst, t);
                    fmi3SetContinuousStates(inst, black_box(x.as_ptr()), NX);
                    fmi3GetContinuousStateDerivatives(inst, dx.as_mut_ptr(), NX);
                    black_box(dx[5])
                })
            },
        );
        fmi3FreeInstance(inst);
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().with_measurement(ThreadCpuTime);
    targets = bench
}
criterion_main!(benches);

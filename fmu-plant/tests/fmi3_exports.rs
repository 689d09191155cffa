//! The plant library's own `fmi3*` exports, called from Rust beside its `fmi2*` ones: both standards
//! give the same bits, an FMU state serialized through FMI 2.0 restores through FMI 3.0, and calls out
//! of order or with bad arguments are refused with a logged message naming the function.

use std::ffi::{CStr, CString};

use fmi2_export::CoSimModel;
use fmi2_export::sys::fmi2Status_fmi2OK;
use fmi2_export::sys3::*;
use fmi2_testkit::Instance as Fmi2Instance;
use fmu_plant as _;

mod common;
use common::*;

unsafe extern "C" {
    fn fmi3GetVersion() -> *const std::ffi::c_char;
    fn fmi3InstantiateCoSimulation(
        name: fmi3String,
        token: fmi3String,
        resource_path: fmi3String,
        visible: bool,
        logging_on: bool,
        event_mode_used: bool,
        early_return_allowed: bool,
        required: *const fmi3ValueReference,
        n_required: usize,
        environment: fmi3InstanceEnvironment,
        log: fmi3LogMessageCallback,
        intermediate: fmi3IntermediateUpdateCallback,
    ) -> fmi3Instance;
    fn fmi3GetInt32(
        i: fmi3Instance,
        vr: *const u32,
        n: usize,
        v: *mut i32,
        nv: usize,
    ) -> fmi3Status;
    fn fmi3DeserializeFMUState(
        instance: fmi3Instance,
        bytes: *const u8,
        size: usize,
        state: *mut fmi3FMUState,
    ) -> fmi3Status;
    fn fmi3SetFMUState(instance: fmi3Instance, state: fmi3FMUState) -> fmi3Status;
}

struct Fmu3 {
    instance: fmi3Instance,
    log: Box<Log>,
}

impl Fmu3 {
    fn new(token: &str, event_mode_used: bool) -> (Option<Fmu3>, Box<Log>) {
        let log: Box<Log> = Box::default();
        let name = CString::new("plant3").unwrap();
        let token = CString::new(token).unwrap();
        // SAFETY: valid strings, a logger of the right type and an environment that outlives the call.
        let instance = unsafe {
            fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                false,
                false,
                event_mode_used,
                false,
                std::ptr::null(),
                0,
                common::environment(&log),
                Some(record),
                None,
            )
        };
        if instance.is_null() {
            (None, log)
        } else {
            (Some(Fmu3 { instance, log }), Box::default())
        }
    }
    fn text(&self) -> String {
        common::text(&self.log)
    }
    fn step(&self, t: f64, h: f64) -> fmi3Status {
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, -1.0);
        // SAFETY: a live instance and writable flags.
        let status = unsafe {
            fmi3DoStep(
                self.instance,
                t,
                h,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        if status == fmi3Status_fmi3OK {
            assert!(!event && !terminate && !early);
            assert!((last - (t + h)).abs() < 1e-12, "lastSuccessfulTime {last}");
        }
        status
    }
    fn get(&self, vrs: &[u32]) -> (fmi3Status, Vec<f64>) {
        let mut out = vec![0.0; vrs.len()];
        // SAFETY: a live instance, slices of the given lengths.
        let status = unsafe {
            fmi3GetFloat64(
                self.instance,
                vrs.as_ptr(),
                vrs.len(),
                out.as_mut_ptr(),
                out.len(),
            )
        };
        (status, out)
    }
    fn set(&self, vrs: &[u32], values: &[f64]) -> fmi3Status {
        // SAFETY: a live instance, slices of the given lengths.
        unsafe {
            fmi3SetFloat64(
                self.instance,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        }
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        unsafe { fmi3FreeInstance(self.instance) }
    }
}

fn interface() -> &'static fmi2_export::Interface {
    pam_arm_fmi::PlantModel::interface()
}

/// (FMI 2.0 value reference, FMI 3.0 value reference) of a Real variable.
fn vrs(name: &str) -> (u32, u32) {
    let md = interface().model_description();
    let index = md
        .model_variables
        .iter()
        .position(|v| v.name == name)
        .unwrap();
    (md.model_variables[index].value_reference, index as u32 + 1)
}

fn initialized3() -> Fmu3 {
    let fmu = Fmu3::new(interface().instantiation_token(), false)
        .0
        .expect("instantiated");
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode(fmu.instance, false, 0.0, 0.0, false, 0.0),
            fmi3Status_fmi3OK
        );
        assert_eq!(fmi3ExitInitializationMode(fmu.instance), fmi3Status_fmi3OK);
    }
    fmu
}

const OUTPUTS: [&str; 4] = [
    "joint[1].angle",
    "joint[4].angle",
    "muscle[4].a.pressure",
    "tip.z",
];

#[test]
fn version_is_3_0() {
    // SAFETY: a static string.
    assert_eq!(
        unsafe { CStr::from_ptr(fmi3GetVersion()) }
            .to_str()
            .unwrap(),
        "3.0"
    );
}

#[test]
fn both_standards_step_the_same_bits_and_share_serialized_states() {
    let fmi2 = Fmi2Instance::new("plant2", interface().guid(), None).unwrap();
    assert_eq!(fmi2.initialize(&[], 100.0), fmi2Status_fmi2OK);
    let fmi3 = initialized3();
    let (valve2, valve3) = vrs("valve[4].u");
    let (out2, out3): (Vec<u32>, Vec<u32>) = OUTPUTS.iter().map(|n| vrs(n)).unzip();
    let h = 0.01;
    let u = |k: usize| 5.0 + 2.0 * (k as f64 * 0.05).sin();
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    let mut state = None;
    let mut trace2 = Vec::new();
    for k in 0..300 {
        fmi2.set_real(valve2, u(k));
        assert_eq!(fmi3.set(&[valve3], &[u(k)]), fmi3Status_fmi3OK);
        assert_eq!(fmi2.step(k as f64 * h, h), fmi2Status_fmi2OK);
        assert_eq!(
            fmi3.step(k as f64 * h, h),
            fmi3Status_fmi3OK,
            "{}",
            fmi3.text()
        );
        let (status, values) = fmi3.get(&out3);
        assert_eq!(status, fmi3Status_fmi3OK);
        trace2.push(bits(&fmi2.get_reals(&out2)));
        assert_eq!(trace2[k], bits(&values), "step {k}");
        if k == 149 {
            state = Some(fmi2.serialize_state(&fmi2.get_state()));
        }
    }
    // The FMI 2.0 state at 1.5 s, restored in the FMI 3.0 instance: it continues as FMI 2.0 did.
    let bytes = state.unwrap();
    let mut restored: fmi3FMUState = std::ptr::null_mut();
    // SAFETY: a live instance, the byte slice, a NULL state to be allocated.
    unsafe {
        assert_eq!(
            fmi3DeserializeFMUState(
                fmi3.instance,
                bytes.as_ptr().cast(),
                bytes.len(),
                &mut restored
            ),
            fmi3Status_fmi3OK,
            "{}",
            fmi3.text()
        );
        assert_eq!(fmi3SetFMUState(fmi3.instance, restored), fmi3Status_fmi3OK);
    }
    assert_eq!(fmi3.get(&[0]).1, vec![1.5], "value reference 0 is time");
    for (k, expected) in trace2.iter().enumerate().skip(150) {
        assert_eq!(fmi3.set(&[valve3], &[u(k)]), fmi3Status_fmi3OK);
        assert_eq!(
            fmi3.step(k as f64 * h, h),
            fmi3Status_fmi3OK,
            "{}",
            fmi3.text()
        );
        assert_eq!(
            &bits(&fmi3.get(&out3).1),
            expected,
            "step {k} after the restore"
        );
    }
}

#[test]
fn a_wrong_token_or_event_mode_is_refused_with_the_reason() {
    let (fmu, log) = Fmu3::new("{not-this-fmu}", false);
    assert!(fmu.is_none());
    assert!(
        log.lock().unwrap()[0]
            .1
            .contains("instantiationToken {not-this-fmu} does not match")
    );
    let (fmu, log) = Fmu3::new(interface().instantiation_token(), true);
    assert!(fmu.is_none());
    assert!(log.lock().unwrap()[0].1.contains("hasEventMode=\"false\""));
}

#[test]
fn calls_out_of_order_and_bad_arguments_are_refused_by_name() {
    let (fmu, _) = Fmu3::new(interface().instantiation_token(), false);
    let fmu = fmu.unwrap();
    assert_eq!(fmu.step(0.0, 0.01), fmi3Status_fmi3Error);
    assert!(
        fmu.text()
            .contains("fmi3DoStep is not allowed in state Instantiated"),
        "{}",
        fmu.text()
    );
    let fmu = initialized3();
    let (_, valve) = vrs("valve[1].u");
    assert_eq!(fmu.set(&[valve], &[f64::NAN]), fmi3Status_fmi3Error);
    assert!(
        fmu.text().contains("valve[1].u = NaN refused"),
        "{}",
        fmu.text()
    );
    let fmu = initialized3();
    assert_eq!(fmu.set(&[0], &[1.0]), fmi3Status_fmi3Error);
    assert!(
        fmu.text()
            .contains("time (value reference 0) is the independent variable")
    );
    let fmu = initialized3();
    let mut out = [0i32];
    // SAFETY: a live instance, one value reference, one value.
    let status = unsafe { fmi3GetInt32(fmu.instance, &valve, 1, out.as_mut_ptr(), 1) };
    assert_eq!(status, fmi3Status_fmi3Error);
    assert!(
        fmu.text().contains(&format!(
            "value reference {valve} is the Float64 variable valve[1].u, not Int32"
        )),
        "{}",
        fmu.text()
    );
    let fmu = initialized3();
    let mut two = [0.0; 2];
    // SAFETY: two writable values for one value reference.
    let status = unsafe { fmi3GetFloat64(fmu.instance, &valve, 1, two.as_mut_ptr(), 2) };
    assert_eq!(status, fmi3Status_fmi3Error);
    assert!(fmu.text().contains("nValues 2 is not nValueReferences 1"));
    let fmu = initialized3();
    // SAFETY: a live instance.
    assert_eq!(
        unsafe { fmi3EnterEventMode(fmu.instance) },
        fmi3Status_fmi3Error
    );
    assert!(
        fmu.text().contains("fmi3EnterEventMode: not supported"),
        "{}",
        fmu.text()
    );
    // SAFETY: NULL is refused without a dereference.
    assert_eq!(
        unsafe { fmi3ExitInitializationMode(std::ptr::null_mut()) },
        fmi3Status_fmi3Error
    );
}

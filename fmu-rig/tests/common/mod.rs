//! What the rig FMU's export tests share: value references, the emulator, instantiation and
//! initialization through the fmi2 exports, the simulated reference plant.
#![allow(dead_code)] // each test binary uses a part

use std::ffi::CString;

use fmi2_export::sys::*;
use fmi2_export::{CoSimModel, Context, RealVar};
use fmi2_testkit::{Instance, exports::*};
use rig_emulator::{Emulator, EmulatorHandle, EmulatorOptions};

pub fn vr(name: &str) -> u32 {
    fmu_rig::RigModel::interface()
        .model_description()
        .variable(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

pub fn valve_vrs() -> [u32; 4] {
    std::array::from_fn(|i| vr(&format!("valve[{}].u", i + 1)))
}

pub fn output_vrs() -> Vec<u32> {
    fmu_rig::exchanged_variables()
        .1
        .into_iter()
        .map(|(_, v)| v)
        .collect()
}

pub fn angle_vrs() -> [u32; 4] {
    std::array::from_fn(|i| vr(&format!("joint[{}].angle", i + 1)))
}

pub fn emulator(options: EmulatorOptions) -> EmulatorHandle {
    Emulator::start(options).expect("emulator starts")
}

pub struct Setup<'a> {
    pub address: String,
    pub mode: i32,
    pub timeout_s: f64,
    pub on_link_loss: i32,
    pub name: &'a str,
}

impl Setup<'_> {
    pub fn nrt(address: std::net::SocketAddr) -> Setup<'static> {
        Setup {
            address: address.to_string(),
            mode: 1,
            timeout_s: 0.5,
            on_link_loss: 1,
            name: "rig",
        }
    }
}

/// Instantiate, set the rig parameters, initialize: the status of ExitInitializationMode.
pub fn start(setup: &Setup) -> (Instance, fmi2Status) {
    let guid = fmu_rig::RigModel::interface().guid().to_string();
    let inst = Instance::new(setup.name, &guid, None).unwrap_or_else(|r| panic!("{}", r.text()));
    let address = CString::new(setup.address.as_str()).unwrap();
    let ptr = address.as_ptr();
    // SAFETY: live instance, one element each.
    let status = unsafe {
        let mut s = fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0);
        s = s.max(fmi2SetString(inst.c, &vr("rig.address"), 1, &ptr));
        s = s.max(fmi2SetInteger(inst.c, &vr("rig.mode"), 1, &setup.mode));
        s = s.max(fmi2SetInteger(
            inst.c,
            &vr("rig.on_link_loss"),
            1,
            &setup.on_link_loss,
        ));
        s = s.max(fmi2SetReal(inst.c, &vr("rig.timeout"), 1, &setup.timeout_s));
        s = s.max(fmi2EnterInitializationMode(inst.c));
        s.max(fmi2ExitInitializationMode(inst.c))
    };
    (inst, status)
}

pub fn terminate(inst: &Instance) -> fmi2Status {
    // SAFETY: live instance.
    unsafe { fmi2Terminate(inst.c) }
}

/// [`start`], which must end in fmi2OK (the log is the message otherwise).
pub fn started_ok(setup: &Setup) -> Instance {
    let (inst, status) = start(setup);
    assert_eq!(status, fmi2Status_fmi2OK, "{}", inst.recorder.text());
    inst
}

/// [`terminate`], which must return fmi2OK (the log is the message otherwise).
pub fn terminate_ok(inst: &Instance) {
    assert_eq!(
        terminate(inst),
        fmi2Status_fmi2OK,
        "{}",
        inst.recorder.text()
    );
}

/// The simulated plant, exactly as pam_arm_plant.fmu runs it (its CoSimModel, without the C layer:
/// two FMU crates cannot be linked into one test binary).
pub struct ReferencePlant {
    model: pam_arm_fmi::PlantModel,
    values: fmi2_export::Values,
    context: Context,
    time: f64,
}

impl ReferencePlant {
    pub fn new() -> ReferencePlant {
        let mut values = pam_arm_fmi::PlantModel::interface().start_values().clone();
        let context = Context::default();
        let model = pam_arm_fmi::PlantModel::initialize(&mut values, &context).unwrap();
        ReferencePlant {
            model,
            values,
            context,
            time: 0.0,
        }
    }
    pub fn step(&mut self, u: [f64; 4], h: f64) {
        for (v, x) in valve_vrs().iter().zip(u) {
            self.values.set_real(RealVar(*v), x);
        }
        self.model
            .do_step(&mut self.values, self.time, h, &self.context)
            .unwrap();
        self.time += h;
    }
    pub fn reals(&self, vrs: &[u32]) -> Vec<f64> {
        vrs.iter().map(|v| self.values.reals[*v as usize]).collect()
    }
}

pub fn set_valves(inst: &Instance, u: [f64; 4]) {
    for (v, x) in valve_vrs().iter().zip(u) {
        assert_eq!(
            inst.set_real(*v, x),
            fmi2Status_fmi2OK,
            "{}",
            inst.recorder.text()
        );
    }
}

pub fn test_input(k: usize) -> [f64; 4] {
    std::array::from_fn(|i| 5.0 + 1.5 * ((k as f64) * 0.03 + i as f64).sin())
}

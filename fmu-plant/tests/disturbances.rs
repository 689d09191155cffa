//! The plant's non-repeatable disturbances (pam-arm `disturbances`) through the FMU's own exports: set as
//! parameters, they change the trajectory, and an FMU state (also serialized, into a fresh instance)
//! carries their state so the run continues bit for bit.

use fmi2_export::CoSimModel;
use fmi2_export::sys::*;
use fmi2_testkit::{Instance, exports::*};
use fmu_plant as _;

fn guid() -> String {
    pam_arm_fmi::PlantModel::interface().guid().to_string()
}

fn vr(name: &str) -> u32 {
    pam_arm_fmi::PlantModel::interface()
        .model_description()
        .variable(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

fn run(inst: &Instance, from: usize, n: usize) -> Vec<u64> {
    let outputs = [
        vr("joint[2].angle"),
        vr("joint[4].angle"),
        vr("muscle[3].a.pressure"),
    ];
    let mut trace = Vec::new();
    for k in from..from + n {
        inst.set_real(vr("valve[4].u"), 5.0 + 1.5 * (k as f64 * 0.05).sin());
        assert_eq!(
            inst.step(k as f64 * 0.01, 0.01),
            fmi2Status_fmi2OK,
            "{}",
            inst.recorder.text()
        );
        trace.extend(inst.get_reals(&outputs).iter().map(|x| x.to_bits()));
    }
    trace
}

fn disturbed() -> Vec<(u32, f64)> {
    [
        ("valve.dead_band", 0.1),
        ("valve.hysteresis", 0.2),
        ("supply.ripple_amplitude", 2.0e4),
        ("supply.droop_resistance", 1.0e7),
        ("drift.contraction_std", 0.002),
        ("drift.temperature_std", 2.0),
        ("wearer.torque_std", 0.5),
        ("reset.angle_error_std", 0.005),
    ]
    .map(|(name, value)| (vr(name), value))
    .to_vec()
}

#[test]
fn disturbances_act_and_their_state_is_in_the_fmu_state() {
    let quiet = Instance::new("quiet", &guid(), None).unwrap();
    assert_eq!(quiet.initialize(&[], 100.0), fmi2Status_fmi2OK);
    let inst = Instance::new("plant", &guid(), None).unwrap();
    assert_eq!(
        inst.initialize(&disturbed(), 100.0),
        fmi2Status_fmi2OK,
        "{}",
        inst.recorder.text()
    );
    assert_ne!(run(&quiet, 0, 30), run(&inst, 0, 30));

    let mut state: fmi2FMUstate = std::ptr::null_mut();
    unsafe { assert_eq!(fmi2GetFMUstate(inst.c, &mut state), fmi2Status_fmi2OK) };
    let first = run(&inst, 30, 60);
    unsafe { assert_eq!(fmi2SetFMUstate(inst.c, state), fmi2Status_fmi2OK) };
    assert_eq!(first, run(&inst, 30, 60));

    let mut size = 0;
    unsafe {
        assert_eq!(
            fmi2SerializedFMUstateSize(inst.c, state, &mut size),
            fmi2Status_fmi2OK
        )
    };
    let mut bytes = vec![0 as fmi2Byte; size];
    unsafe {
        assert_eq!(
            fmi2SerializeFMUstate(inst.c, state, bytes.as_mut_ptr(), size),
            fmi2Status_fmi2OK
        )
    };
    let fresh = Instance::new("fresh", &guid(), None).unwrap();
    let mut restored: fmi2FMUstate = std::ptr::null_mut();
    unsafe {
        assert_eq!(
            fmi2DeSerializeFMUstate(fresh.c, bytes.as_ptr(), size, &mut restored),
            fmi2Status_fmi2OK
        );
        assert_eq!(fmi2SetFMUstate(fresh.c, restored), fmi2Status_fmi2OK);
    }
    assert_eq!(first, run(&fresh, 30, 60));
    unsafe {
        fmi2FreeFMUstate(inst.c, &mut state);
        fmi2FreeFMUstate(fresh.c, &mut restored);
    }
}

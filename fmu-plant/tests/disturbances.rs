//! The plant's non-repeatable disturbances (pam-arm `disturbances`) through the FMU's own exports: set as
//! parameters, they change the trajectory, and an FMU state (also serialized, into a fresh instance)
//! carries their state so the run continues bit for bit.

use fmi2_export::CoSimModel;
use fmi2_export::sys::*;
use fmi2_testkit::Instance;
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

    let state = inst.get_state();
    let first = run(&inst, 30, 60);
    inst.set_state(&state);
    assert_eq!(first, run(&inst, 30, 60));

    let bytes = inst.serialize_state(&state);
    let fresh = Instance::new("fresh", &guid(), None).unwrap();
    let (status, restored) = fresh.deserialize_state(&bytes);
    assert_eq!(status, fmi2Status_fmi2OK, "{}", fresh.recorder.text());
    fresh.set_state(&restored);
    assert_eq!(first, run(&fresh, 30, 60));
    inst.free_state(state);
    fresh.free_state(restored);
}

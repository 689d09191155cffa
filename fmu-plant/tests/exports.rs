//! The plant FMU's own `fmi2*` exports, called from Rust: state machine, GUID check, bad input, FMU
//! state save/restore and serialization, instances side by side and in threads.

use fmi2_export::CoSimModel;
use fmi2_export::model_description::BaseType;
use fmi2_export::sys::*;
use fmi2_testkit::{Instance, exports::*};
use fmu_plant as _;

fn guid() -> String {
    pam_arm_fmi::PlantModel::interface().guid().to_string()
}

fn vr(name: &str) -> u32 {
    let md = pam_arm_fmi::PlantModel::interface().model_description();
    let v = md
        .variable(name)
        .unwrap_or_else(|| panic!("no variable {name}"));
    assert_eq!(v.value.base_type(), BaseType::Real);
    v.value_reference
}

fn run(inst: &Instance, from: usize, n: usize, h: f64) -> Vec<u64> {
    let outputs = [
        vr("joint[1].angle"),
        vr("joint[4].angle"),
        vr("muscle[4].a.pressure"),
        vr("tip.z"),
    ];
    let mut trace = Vec::new();
    for k in from..from + n {
        inst.set_real(vr("valve[4].u"), 5.0 + 2.0 * (k as f64 * 0.05).sin());
        assert_eq!(
            inst.step(k as f64 * h, h),
            fmi2Status_fmi2OK,
            "{}",
            inst.recorder.text()
        );
        trace.extend(inst.get_reals(&outputs).iter().map(|x| x.to_bits()));
    }
    trace
}

#[test]
fn version_and_platform() {
    unsafe {
        assert_eq!(
            std::ffi::CStr::from_ptr(fmi2GetVersion()).to_str().unwrap(),
            "2.0"
        );
        assert_eq!(
            std::ffi::CStr::from_ptr(fmi2GetTypesPlatform())
                .to_str()
                .unwrap(),
            "default"
        );
    }
}

#[test]
fn wrong_guid_gives_null_with_a_logged_reason() {
    let Err(recorder) = Instance::new("plant", "{not-the-guid}", None) else {
        panic!("instantiated")
    };
    assert!(
        recorder
            .text()
            .contains("fmuGUID {not-the-guid} does not match"),
        "{}",
        recorder.text()
    );
}

#[test]
fn illegal_call_order_is_refused() {
    let inst = Instance::new("plant", &guid(), None).unwrap();
    assert_eq!(inst.step(0.0, 0.01), fmi2Status_fmi2Error);
    assert!(
        inst.recorder
            .text()
            .contains("fmi2DoStep is not allowed in state Instantiated")
    );
    unsafe {
        assert_eq!(fmi2ExitInitializationMode(inst.c), fmi2Status_fmi2Error);
        assert_eq!(fmi2Reset(inst.c), fmi2Status_fmi2OK);
        assert_eq!(fmi2Terminate(inst.c), fmi2Status_fmi2Error);
    }
}

#[test]
fn nan_and_out_of_range_inputs_are_refused_and_change_nothing() {
    let inst = Instance::new("plant", &guid(), None).unwrap();
    assert_eq!(
        inst.initialize(&[], 10.0),
        fmi2Status_fmi2OK,
        "{}",
        inst.recorder.text()
    );
    let u = vr("valve[2].u");
    assert_eq!(inst.set_real(u, 6.0), fmi2Status_fmi2OK);
    assert_eq!(inst.set_real(u, f64::NAN), fmi2Status_fmi2Error);
    assert!(
        inst.recorder
            .text()
            .contains("valve[2].u = NaN refused: not a finite number"),
        "{}",
        inst.recorder.text()
    );
    assert_eq!(inst.get_reals(&[u]), vec![6.0]);
    let other = Instance::new("plant2", &guid(), None).unwrap();
    other.initialize(&[], 10.0);
    assert_eq!(other.set_real(u, 12.0), fmi2Status_fmi2Error);
    assert!(
        other
            .recorder
            .text()
            .contains("valve[2].u = 12 refused: above its max 10"),
        "{}",
        other.recorder.text()
    );
    let load = vr("load.forearm");
    let bad = Instance::new("plant3", &guid(), None).unwrap();
    assert_eq!(bad.set_real(load, -1.0), fmi2Status_fmi2Error);
    assert!(
        bad.recorder
            .text()
            .contains("load.forearm = -1 refused: below its min 0"),
        "{}",
        bad.recorder.text()
    );
}

#[test]
fn fmu_state_restores_the_trajectory_bit_for_bit_and_serializes() {
    let inst = Instance::new("plant", &guid(), None).unwrap();
    assert_eq!(inst.initialize(&[], 100.0), fmi2Status_fmi2OK);
    run(&inst, 0, 50, 0.01);
    let state = inst.get_state();
    let first = run(&inst, 50, 100, 0.01);
    inst.set_state(&state);
    assert_eq!(first, run(&inst, 50, 100, 0.01));

    let bytes = inst.serialize_state(&state);
    let fresh = Instance::new("fresh", &guid(), None).unwrap();
    let (status, restored) = fresh.deserialize_state(&bytes);
    assert_eq!(status, fmi2Status_fmi2OK, "{}", fresh.recorder.text());
    fresh.set_state(&restored);
    assert_eq!(first, run(&fresh, 50, 100, 0.01));

    let mut corrupt = bytes.clone();
    corrupt[bytes.len() / 2] ^= 0x40;
    let (status, none) = fresh.deserialize_state(&corrupt);
    assert_eq!(status, fmi2Status_fmi2Error);
    assert!(none.is_null());
    assert!(
        fresh.recorder.text().contains("checksum does not match"),
        "{}",
        fresh.recorder.text()
    );
    inst.free_state(state);
    fresh.free_state(restored);
}

/// Issue 12: resting in an end stop the plant keeps a Jacobian for its Rosenbrock-W steps; it is part of
/// the FMU state, so a restored (and a deserialized) instance takes the same steps bit for bit. Valves
/// at their 5 V start values: axis 1 rises into its upper stop at t ≈ 9.5 s.
#[test]
fn fmu_state_in_an_end_stop_restores_the_trajectory_bit_for_bit() {
    let inst = Instance::new("plant", &guid(), None).unwrap();
    assert_eq!(inst.initialize(&[], 100.0), fmi2Status_fmi2OK);
    let axis_1 = vr("joint[1].angle");
    for k in 0..1100 {
        assert_eq!(inst.step(k as f64 * 0.01, 0.01), fmi2Status_fmi2OK);
    }
    assert!(
        inst.get_reals(&[axis_1])[0] > 45.0_f64.to_radians(),
        "in the stop"
    );
    let steps = |inst: &Instance| {
        (1100..1250)
            .flat_map(|k| {
                assert_eq!(inst.step(k as f64 * 0.01, 0.01), fmi2Status_fmi2OK);
                inst.get_reals(&[axis_1, vr("joint[4].angle")])
            })
            .map(f64::to_bits)
            .collect::<Vec<_>>()
    };
    let state = inst.get_state();
    let first = steps(&inst);
    inst.set_state(&state);
    assert_eq!(first, steps(&inst));
    let bytes = inst.serialize_state(&state);
    let fresh = Instance::new("fresh", &guid(), None).unwrap();
    let (status, restored) = fresh.deserialize_state(&bytes);
    assert_eq!(status, fmi2Status_fmi2OK, "{}", fresh.recorder.text());
    fresh.set_state(&restored);
    assert_eq!(first, steps(&fresh));
    inst.free_state(state);
    fresh.free_state(restored);
}

#[test]
fn instances_side_by_side_and_in_threads_are_independent() {
    let a = Instance::new("a", &guid(), None).unwrap();
    let b = Instance::new("b", &guid(), None).unwrap();
    a.initialize(&[], 100.0);
    b.initialize(&[], 100.0);
    let ra = run(&a, 0, 30, 0.01);
    let rb = run(&b, 0, 30, 0.01);
    assert_eq!(ra, rb, "same inputs, same outputs");
    let handles: Vec<_> = (0..2)
        .map(|_| {
            std::thread::spawn(move || {
                let inst = Instance::new("t", &guid(), None).unwrap();
                inst.initialize(&[], 100.0);
                run(&inst, 0, 30, 0.01)
            })
        })
        .collect();
    for h in handles {
        assert_eq!(h.join().unwrap(), ra);
    }
}

#[test]
fn valve_step_raises_the_elbow() {
    let inst = Instance::new("plant", &guid(), None).unwrap();
    inst.initialize(&[], 100.0);
    let elbow = vr("joint[4].angle");
    let before = inst.get_reals(&[elbow])[0];
    inst.set_real(vr("valve[4].u"), 7.0);
    for k in 0..100 {
        assert_eq!(inst.step(k as f64 * 0.01, 0.01), fmi2Status_fmi2OK);
    }
    let after = inst.get_reals(&[elbow])[0];
    assert!(
        after > before + 0.02,
        "7 V on valve 4 must raise joint 4: {before} -> {after}"
    );
}

/// Issue 9 item 5: one fmi2DoStep of 492 883 s was accepted (h = 1000 s took 17.6 s, an
/// uninterruptible hour for the largest); now refused at once with the value and the limit.
#[test]
fn a_step_longer_than_the_declared_maximum_is_refused() {
    let inst = Instance::new("plant", &guid(), None).unwrap_or_else(|r| panic!("{}", r.text()));
    assert_eq!(
        inst.initialize(&[], 1e6),
        fmi2Status_fmi2OK,
        "{}",
        inst.recorder.text()
    );
    assert_eq!(inst.step(0.0, 492_883.0), fmi2Status_fmi2Error);
    let text = inst.recorder.text();
    assert!(text.contains("communicationStepSize 492883 s"), "{text}");
    assert!(
        text.contains("maximum communication step of 10 s"),
        "{text}"
    );
    let inst = Instance::new("plant", &guid(), None).unwrap_or_else(|r| panic!("{}", r.text()));
    assert_eq!(inst.initialize(&[], 10.0), fmi2Status_fmi2OK);
    assert_eq!(
        inst.step(0.0, 0.5),
        fmi2Status_fmi2OK,
        "{}",
        inst.recorder.text()
    );
}

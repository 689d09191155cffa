//! The controller FMU's own `fmi2*` exports: enumerations checked, the trial counter and RMSE outputs,
//! and FMU state save/restore bit for bit (including everything learned).

use fmi2_export::CoSimModel;
use fmi2_export::sys::*;
use fmi2_testkit::{Instance, exports::*};
use fmu_controller::ControllerModel;

fn guid() -> String {
    ControllerModel::interface().guid().to_string()
}

fn vr(name: &str) -> u32 {
    ControllerModel::interface()
        .model_description()
        .variable(name)
        .unwrap_or_else(|| panic!("no {name}"))
        .value_reference
}

/// Drives the controller with a fake first-order "plant" so that it has something to learn.
fn run(inst: &Instance, q: &mut [f64; 4], from: usize, n: usize) -> Vec<u64> {
    let mut trace = Vec::new();
    for k in from..from + n {
        for (i, angle) in q.iter().enumerate() {
            inst.set_real(vr(&format!("joint[{}].angle", i + 1)), *angle);
        }
        assert_eq!(
            inst.step(k as f64 * 0.01, 0.01),
            fmi2Status_fmi2OK,
            "{}",
            inst.recorder.text()
        );
        let u = inst.get_reals(
            &(1..=4)
                .map(|i| vr(&format!("valve[{i}].u")))
                .collect::<Vec<_>>(),
        );
        for i in 0..4 {
            q[i] += 0.002 * (u[i] - 5.0);
        }
        trace.extend(u.iter().map(|x| x.to_bits()));
    }
    trace
}

#[test]
fn wrong_enumeration_value_is_refused_by_name() {
    let inst = Instance::new("ctrl", &guid(), None).unwrap();
    let bad = 9;
    unsafe {
        assert_eq!(
            fmi2SetInteger(inst.c, &vr("mode"), 1, &bad),
            fmi2Status_fmi2Error
        )
    };
    let text = inst.recorder.text();
    assert!(
        text.contains("mode = 9 refused: not an item of Mode (1=pid, 2=lms_pid, 3=ilc)"),
        "{text}"
    );
}

#[test]
fn steps_count_trials_and_state_restores_bit_for_bit() {
    let inst = Instance::new("ctrl", &guid(), None).unwrap();
    // A short external-reference trial keeps the test fast: 1 s = 100 samples per trial.
    unsafe {
        let external = 1;
        assert_eq!(
            fmi2SetInteger(inst.c, &vr("trajectory"), 1, &external),
            fmi2Status_fmi2OK
        );
    }
    assert_eq!(
        inst.initialize(&[(vr("external.period"), 1.0)], 1000.0),
        fmi2Status_fmi2OK,
        "{}",
        inst.recorder.text()
    );
    for i in 1..=4 {
        inst.set_real(vr(&format!("external_reference[{i}].angle")), 0.5);
    }
    let mut q = [0.2, 0.6, 0.1, 1.4];
    run(&inst, &mut q, 0, 250);
    assert_eq!(inst.get_integer(vr("trial")), 3);
    let rmse = inst.get_reals(&[vr("rmse[1]"), vr("rmse[4]")]);
    assert!(rmse.iter().all(|r| *r > 0.0 && r.is_finite()), "{rmse:?}");

    let mut state: fmi2FMUstate = std::ptr::null_mut();
    unsafe { assert_eq!(fmi2GetFMUstate(inst.c, &mut state), fmi2Status_fmi2OK) };
    let q_saved = q;
    let first = run(&inst, &mut q, 250, 150);
    unsafe { assert_eq!(fmi2SetFMUstate(inst.c, state), fmi2Status_fmi2OK) };
    let mut q2 = q_saved;
    assert_eq!(first, run(&inst, &mut q2, 250, 150));
    unsafe { fmi2FreeFMUstate(inst.c, &mut state) };
}

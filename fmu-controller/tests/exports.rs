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

fn set_integer(inst: &Instance, name: &str, value: i32) -> fmi2Status {
    // SAFETY: live instance, one element.
    unsafe { fmi2SetInteger(inst.c, &vr(name), 1, &value) }
}

fn set_string(inst: &Instance, name: &str, value: &str) -> fmi2Status {
    let text = std::ffi::CString::new(value).unwrap();
    let pointer = text.as_ptr();
    // SAFETY: live instance, one element, a NUL-terminated string that outlives the call.
    unsafe { fmi2SetString(inst.c, &vr(name), 1, &pointer) }
}

/// Initializes with trajectory = file and `file` as trajectory_file; returns the status and the log.
fn initialize_with_file(file: &str) -> (fmi2Status, String) {
    let inst = Instance::new("ctrl", &guid(), None).unwrap();
    assert_eq!(
        set_string(&inst, "trajectory_file", file),
        fmi2Status_fmi2OK
    );
    assert_eq!(set_integer(&inst, "trajectory", 5), fmi2Status_fmi2OK);
    let status = inst.initialize(&[], 10.0);
    (status, inst.recorder.text())
}

/// Regression, issue 9 item 1: trajectory = external, external.period = 1e5, sample_period = 1e-4 asked
/// for 10⁹ samples per trial and aborted the host (SIGABRT, a 32 GB allocation). Now an error names
/// the values and the limit.
#[test]
fn a_trial_longer_than_the_sample_limit_is_refused_not_aborted() {
    let inst = Instance::new("ctrl", &guid(), None).unwrap();
    assert_eq!(set_integer(&inst, "trajectory", 1), fmi2Status_fmi2OK);
    let status = inst.initialize(
        &[(vr("external.period"), 1e5), (vr("sample_period"), 1e-4)],
        10.0,
    );
    assert_eq!(status, fmi2Status_fmi2Error);
    let text = inst.recorder.text();
    assert!(
        text.contains("external.period = 100000 s")
            && text.contains("sample_period = 0.0001 s")
            && text.contains("at most 10000000 samples"),
        "{text}"
    );
}

/// Regression, issue 9 item 4: a FIFO as trajectory_file blocked fmi2ExitInitializationMode forever,
/// /dev/zero ate 2.1 GB; now both are refused before they are read, and so is a file over the limit.
#[test]
fn trajectory_file_must_be_a_regular_file_of_bounded_size() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("path.fifo");
    let made = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap();
    assert!(made.success());
    let (status, text) = initialize_with_file(fifo.to_str().unwrap());
    assert_eq!(status, fmi2Status_fmi2Error);
    assert!(
        text.contains("is a FIFO; a trajectory file must be a regular file"),
        "{text}"
    );

    let (status, text) = initialize_with_file("/dev/zero");
    assert_eq!(status, fmi2Status_fmi2Error);
    assert!(text.contains("/dev/zero: is a character device"), "{text}");

    let big = dir.path().join("big.csv");
    // Sparse: no disk space is used.
    std::fs::File::create(&big)
        .unwrap()
        .set_len(pam_control::trajectory::MAX_TRAJECTORY_FILE_BYTES + 1)
        .unwrap();
    let (status, text) = initialize_with_file(big.to_str().unwrap());
    assert_eq!(status, fmi2Status_fmi2Error);
    assert!(
        text.contains("is 67108865 bytes; a trajectory file may hold at most 67108864 bytes"),
        "{text}"
    );
}

/// Regression, issue 9 item 12: trajectory_file = /etc/passwd printed the file's first line in the error.
#[test]
fn a_trajectory_file_that_is_not_a_path_is_not_echoed() {
    let dir = tempfile::tempdir().unwrap();
    let secret = dir.path().join("secret.txt");
    std::fs::write(&secret, "root:x:0:0:root:/root:/bin/bash\nmore\n").unwrap();
    let (status, text) = initialize_with_file(secret.to_str().unwrap());
    assert_eq!(status, fmi2Status_fmi2Error);
    assert!(text.contains("is not a header"), "{text}");
    assert!(!text.contains("root:x"), "{text}");
}

/// Regression, issue 9 item 6: a finite but huge input (1e308) made valve[i].u NaN with fmi2OK, and it
/// stayed NaN after the input was normal again. Now the input is saturated, the outputs stay finite and
/// inside the valve range, and the controller recovers.
#[test]
fn a_huge_input_never_makes_an_output_nan() {
    let inst = Instance::new("ctrl", &guid(), None).unwrap();
    assert_eq!(
        inst.initialize(&[], 10.0),
        fmi2Status_fmi2OK,
        "{}",
        inst.recorder.text()
    );
    let outputs: Vec<u32> = (1..=4)
        .flat_map(|i| {
            [
                vr(&format!("valve[{i}].u")),
                vr(&format!("error[{i}]")),
                vr(&format!("lms[{i}].wp")),
            ]
        })
        .collect();
    let hold = [11.0f64, 33.0, 17.5, 79.0].map(f64::to_radians);
    for k in 0..40 {
        for (i, q) in hold.iter().enumerate() {
            let huge = k < 20 && i == 1;
            let value = if huge { 1e308 } else { *q };
            inst.set_real(vr(&format!("joint[{}].angle", i + 1)), value);
        }
        // A saturated input is a warning: fmi2Warning (issue 9 item 10), fmi2OK once it is normal.
        let expected = if k < 20 {
            fmi2Status_fmi2Warning
        } else {
            fmi2Status_fmi2OK
        };
        assert_eq!(inst.step(k as f64 * 0.01, 0.01), expected);
        let values = inst.get_reals(&outputs);
        assert!(values.iter().all(|v| v.is_finite()), "step {k}: {values:?}");
        for i in 0..4 {
            let u = values[3 * i];
            assert!(
                (0.0..=10.0).contains(&u),
                "step {k}: valve[{}].u = {u}",
                i + 1
            );
        }
    }
}

/// Regression, issue 9 item 12: the `trajectory` description numbered its items 0..4 while the
/// Enumeration counts 1..5; the descriptions now carry the Enumeration's own numbers.
#[test]
fn enumeration_descriptions_number_the_items_as_the_enumeration_does() {
    let md = ControllerModel::interface().model_description();
    let description = |name: &str| md.variable(name).unwrap().description.clone().unwrap();
    let trajectory = description("trajectory");
    assert!(
        trajectory.contains("1 = external") && trajectory.contains("5 = file"),
        "{trajectory}"
    );
    assert!(!trajectory.contains("0 ="), "{trajectory}");
    let mode = description("mode");
    assert!(
        mode.contains("1 = pid") && mode.contains("3 = ilc"),
        "{mode}"
    );
    // The source tag is in front of every parameter's description.
    assert!(
        description("axis[2].kp").starts_with("[P] "),
        "{}",
        description("axis[2].kp")
    );
}

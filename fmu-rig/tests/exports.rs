//! pam_arm_rig through its own `fmi2*` exports against the rig emulator in this process (127.0.0.1,
//! ephemeral ports). Every wait is bounded: `rig.timeout` is short and each test checks its wall time.

use std::ffi::CString;
use std::net::UdpSocket;
use std::time::{Duration, Instant};

use dcp::{FaultConfig, OpMode, Pdu};
use fmi2_export::CoSimModel;
use fmi2_export::sys::*;
use fmi2_testkit::{Instance, exports::*};
use fmu_rig as _;
use pam_control::{ArmController, ControllerConfig};
use rig_emulator::EmulatorOptions;

mod common;
use common::*;

/// The swap: a full 30 s ILC trial of pam-control, once with the simulated plant and once with the rig
/// FMU against the emulator in lock-step. Outputs and commands agree to 1e-9 (in fact bit for bit).
#[test]
fn lock_step_ilc_trial_through_the_rig_equals_the_simulated_plant() {
    let started = Instant::now();
    // Every intermediate DCP state lasts a while (the master must wait for each), but briefly:
    // 3000 steps pass through COMPUTING and SENDING_D.
    let mut emu = emulator(EmulatorOptions {
        transition: Duration::from_micros(200),
        ..Default::default()
    });
    let inst = started_ok(&Setup::nrt(emu.local_addr()));
    let mut reference = ReferencePlant::new();
    let outputs = output_vrs();
    assert_eq!(
        inst.get_reals(&outputs),
        reference.reals(&outputs),
        "initial outputs"
    );
    let config = ControllerConfig::default();
    let h = config.sample_period_s;
    let mut simulated = ArmController::new(config.clone()).unwrap();
    let mut rig = ArmController::new(config).unwrap();
    let samples = simulated.path().len();
    assert_eq!(samples, 3000, "one 30 s trial");
    let mut worst = 0.0f64;
    for k in 0..samples {
        let angles = angle_vrs();
        let measured_sim: [f64; 4] = reference.reals(&angles).try_into().unwrap();
        let measured_rig: [f64; 4] = inst.get_reals(&angles).try_into().unwrap();
        let u_sim = simulated.step(measured_sim, [0.0; 4]).valve_u;
        let u_rig = rig.step(measured_rig, [0.0; 4]).valve_u;
        reference.step(u_sim, h);
        set_valves(&inst, u_rig);
        assert_eq!(
            inst.step(k as f64 * h, h),
            fmi2Status_fmi2OK,
            "step {k}: {}",
            inst.recorder.text()
        );
        for (a, b) in reference
            .reals(&outputs)
            .iter()
            .zip(inst.get_reals(&outputs))
        {
            worst = worst.max((a - b).abs() / a.abs().max(1.0));
        }
        for (a, b) in u_sim.iter().zip(u_rig) {
            worst = worst.max((a - b).abs());
        }
    }
    assert!(worst <= 1e-9, "largest difference {worst}");
    assert_eq!(worst, 0.0, "lock-step is bit for bit");
    assert_eq!(simulated.trial(), 2, "the trial finished and learned");
    terminate_ok(&inst);
    let status = emu.status();
    assert_eq!(status.steps, samples as u64);
    assert_eq!(status.valve_u, [5.0; 4], "stop centres the valves");
    emu.stop().unwrap();
    eprintln!("swap test: {samples} steps in {:?}", started.elapsed());
}

#[test]
fn emulator_killed_mid_run_is_an_error_within_the_timeout_and_the_run_ends_cleanly() {
    let mut emu = emulator(EmulatorOptions::default());
    let inst = started_ok(&Setup::nrt(emu.local_addr()));
    let h = 0.01;
    for k in 0..20 {
        set_valves(&inst, test_input(k));
        assert_eq!(inst.step(k as f64 * h, h), fmi2Status_fmi2OK);
    }
    emu.stop().unwrap();
    let t = Instant::now();
    assert_eq!(inst.step(20.0 * h, h), fmi2Status_fmi2Error);
    let waited = t.elapsed();
    assert!(
        waited < Duration::from_millis(500 + 400),
        "waited {waited:?} for a 0.5 s timeout"
    );
    let log = inst.recorder.text();
    assert!(
        log.contains("the link to the rig at") && log.contains("timed out"),
        "{log}"
    );
    // The run ends cleanly: Terminate and FreeInstance return at once, nothing is sent any more.
    let t = Instant::now();
    terminate(&inst);
    drop(inst);
    assert!(t.elapsed() < Duration::from_millis(100));
}

#[test]
fn hold_last_on_a_lost_link_freezes_the_outputs_and_says_so() {
    let mut emu = emulator(EmulatorOptions::default());
    let mut setup = Setup::nrt(emu.local_addr());
    setup.on_link_loss = 2;
    setup.timeout_s = 0.2;
    let inst = started_ok(&setup);
    for k in 0..5 {
        set_valves(&inst, test_input(k));
        assert_eq!(inst.step(k as f64 * 0.01, 0.01), fmi2Status_fmi2OK);
    }
    let before = inst.get_reals(&output_vrs());
    emu.stop().unwrap();
    inst.recorder.clear();
    // Issue 9 item 10: a lost link with hold_last is fmi2Warning, logged with no category enabled.
    assert_eq!(inst.step(0.05, 0.01), fmi2Status_fmi2Warning);
    assert_eq!(inst.step(0.06, 0.01), fmi2Status_fmi2Warning);
    assert_eq!(inst.get_reals(&output_vrs()), before);
    let warnings: Vec<_> = inst
        .recorder
        .messages()
        .into_iter()
        .filter(|m| m.status == fmi2Status_fmi2Warning)
        .collect();
    assert!(warnings.len() >= 2, "{}", inst.recorder.text());
    assert!(
        warnings[0].text.contains("is lost"),
        "{}",
        inst.recorder.text()
    );
    let mut link_ok = 1;
    // SAFETY: live instance, one element.
    unsafe { fmi2_boolean(&inst, vr("rig.link_ok"), &mut link_ok) };
    assert_eq!(link_ok, 0);
}

/// Issue 9 item 12: a bad rig.period is reported as rig.period, not as communicationStepSize.
#[test]
fn a_bad_rig_period_is_named_rig_period() {
    let emu = emulator(EmulatorOptions::default());
    let setup = Setup::nrt(emu.local_addr());
    let guid = fmu_rig::RigModel::interface().guid().to_string();
    let inst = Instance::new(setup.name, &guid, None).unwrap_or_else(|r| panic!("{}", r.text()));
    let address = CString::new(setup.address.as_str()).unwrap();
    let ptr = address.as_ptr();
    let period = 0.0105;
    // SAFETY: live instance, one element each.
    let status = unsafe {
        fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0);
        fmi2SetString(inst.c, &vr("rig.address"), 1, &ptr);
        assert_eq!(
            fmi2SetReal(inst.c, &vr("rig.period"), 1, &period),
            fmi2Status_fmi2OK,
            "{}",
            inst.recorder.text()
        );
        fmi2EnterInitializationMode(inst.c);
        fmi2ExitInitializationMode(inst.c)
    };
    assert_eq!(status, fmi2Status_fmi2Error);
    let text = inst.recorder.text();
    assert!(text.contains("rig.period 0.0105 s"), "{text}");
    assert!(!text.contains("communicationStepSize"), "{text}");
}

/// Issue 9 item 11: the rig declares no FMU-state support, so fmi2FreeFMUstate refuses any pointer
/// (it freed whatever it was given before).
#[test]
fn the_rig_refuses_to_free_an_fmu_state() {
    let guid = fmu_rig::RigModel::interface().guid().to_string();
    let inst = Instance::new("rig", &guid, None).unwrap_or_else(|r| panic!("{}", r.text()));
    let mut bogus = Box::into_raw(Box::new([0u8; 64])).cast::<std::ffi::c_void>();
    let kept = bogus;
    // SAFETY: live instance; the pointer is ours and must not be freed by the FMU.
    let status = unsafe { fmi2FreeFMUstate(inst.c, &mut bogus) };
    assert_eq!(status, fmi2Status_fmi2Error);
    assert_eq!(bogus, kept, "the pointer is left alone");
    assert!(
        inst.recorder.text().contains("canGetAndSetFMUstate"),
        "{}",
        inst.recorder.text()
    );
    // SAFETY: allocated above by Box::into_raw, not freed by the FMU.
    drop(unsafe { Box::from_raw(kept.cast::<[u8; 64]>()) });
}

unsafe extern "C" {
    fn fmi2FreeFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status;
    fn fmi2GetBoolean(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        n: usize,
        v: *mut fmi2Boolean,
    ) -> fmi2Status;
}

unsafe fn fmi2_boolean(inst: &Instance, vr: u32, out: &mut fmi2Boolean) {
    // SAFETY: the caller passes a live instance.
    unsafe { fmi2GetBoolean(inst.c, &vr, 1, out) };
}

/// 5 % loss, 5 % delay up to 5 ms (reordering) and 2 % duplicates on the rig's sends: the run
/// completes and every output of every step is the simulated plant's (no stale data).
#[test]
fn five_percent_loss_and_reordering_complete_with_fresh_data_only() {
    let options = EmulatorOptions {
        faults: FaultConfig {
            seed: 42,
            drop: 0.05,
            delay: 0.05,
            max_delay: Duration::from_millis(5),
            duplicate: 0.02,
        },
        ..EmulatorOptions::default()
    };
    let mut emu = emulator(options);
    let inst = started_ok(&Setup::nrt(emu.local_addr()));
    let mut reference = ReferencePlant::new();
    let outputs = output_vrs();
    let h = 0.01;
    for k in 0..200 {
        let u = test_input(k);
        set_valves(&inst, u);
        reference.step(u, h);
        assert_eq!(
            inst.step(k as f64 * h, h),
            fmi2Status_fmi2OK,
            "step {k}: {}",
            inst.recorder.text()
        );
        assert_eq!(
            inst.get_reals(&outputs),
            reference.reals(&outputs),
            "step {k}"
        );
    }
    terminate_ok(&inst);
    let stats = emu.stats().unwrap();
    assert!(
        stats.replayed > 0,
        "losses were repaired by replays: {stats:?}"
    );
    emu.stop().unwrap();
}

/// Datagrams from another address (a foreign DAT with a valve at 10 V, a second master trying to
/// register) are ignored and counted; the run goes on unchanged.
#[test]
fn datagrams_from_a_foreign_address_or_another_registration_are_ignored_and_counted() {
    let mut emu = emulator(EmulatorOptions::default());
    let inst = started_ok(&Setup::nrt(emu.local_addr()));
    let mut reference = ReferencePlant::new();
    let outputs = output_vrs();
    let intruder = UdpSocket::bind("127.0.0.1:0").unwrap();
    let foreign = Pdu::dat_f64(1000, 1, &[10.0, 10.0, 10.0, 10.0]).encode();
    let h = 0.01;
    for k in 0..50 {
        if k % 10 == 5 {
            intruder.send_to(&foreign, emu.local_addr()).unwrap();
        }
        let u = test_input(k);
        set_valves(&inst, u);
        reference.step(u, h);
        assert_eq!(inst.step(k as f64 * h, h), fmi2Status_fmi2OK);
        assert_eq!(
            inst.get_reals(&outputs),
            reference.reals(&outputs),
            "step {k}"
        );
    }
    // A second registration while the rig is held by the first master.
    let mut config = dcp::MasterConfig::new(
        emu.local_addr(),
        rig_emulator::default_uuid(),
        vec![0],
        vec![4],
    );
    config.timeout = Duration::from_millis(200);
    let mut second = dcp::DcpMaster::new(config).unwrap();
    // Told that the rig is taken, not left to time out (issue 10, item 2).
    assert!(matches!(
        second.register(),
        Err(dcp::DcpError::SlaveBusy { .. })
    ));
    set_valves(&inst, test_input(50));
    assert_eq!(
        inst.step(0.5, h),
        fmi2Status_fmi2OK,
        "the first master keeps the rig"
    );
    let stats = emu.stats().unwrap();
    assert!(stats.ignored_foreign >= 6, "{stats:?}");
    assert_eq!(terminate(&inst), fmi2Status_fmi2OK);
    emu.stop().unwrap();
}

/// The master falls silent: the emulator's watchdog centres every valve and errors the slave; the
/// next step of the FMU is an error within its timeout.
#[test]
fn the_emulator_centres_the_valves_when_the_master_falls_silent() {
    let options = EmulatorOptions {
        watchdog: Some(Duration::from_millis(150)),
        ..EmulatorOptions::default()
    };
    let mut emu = emulator(options);
    let inst = started_ok(&Setup::nrt(emu.local_addr()));
    for k in 0..5 {
        set_valves(&inst, [8.0, 2.0, 7.0, 3.0]);
        assert_eq!(inst.step(k as f64 * 0.01, 0.01), fmi2Status_fmi2OK);
    }
    assert_eq!(emu.status().valve_u, [8.0, 2.0, 7.0, 3.0]);
    std::thread::sleep(Duration::from_millis(300));
    let status = emu.status();
    assert_eq!(status.valve_u, [5.0; 4], "valves centred");
    assert!(emu.stats().unwrap().watchdog_trips >= 1);
    let t = Instant::now();
    assert_eq!(inst.step(0.05, 0.01), fmi2Status_fmi2Error);
    assert!(t.elapsed() < Duration::from_millis(900));
    drop(inst);
    emu.stop().unwrap();
}

#[test]
fn no_rig_at_the_address_is_a_clear_error_within_the_timeout() {
    let free = UdpSocket::bind("127.0.0.1:0").unwrap();
    let address = free.local_addr().unwrap();
    drop(free);
    let mut setup = Setup::nrt(address);
    setup.timeout_s = 0.3;
    let t = Instant::now();
    let (inst, status) = start(&setup);
    assert_eq!(status, fmi2Status_fmi2Error);
    assert!(
        t.elapsed() < Duration::from_millis(800),
        "{:?}",
        t.elapsed()
    );
    let log = inst.recorder.text();
    assert!(
        log.contains(&format!("cannot start the rig at {address}")) && log.contains("pamsim rig"),
        "{log}"
    );
}

#[test]
fn commands_outside_the_valve_range_are_refused_before_they_are_sent() {
    let mut emu = emulator(EmulatorOptions::default());
    let inst = started_ok(&Setup::nrt(emu.local_addr()));
    assert_eq!(inst.set_real(valve_vrs()[1], 10.5), fmi2Status_fmi2Error);
    assert!(
        inst.recorder.text().contains("valve[2].u = 10.5 refused"),
        "{}",
        inst.recorder.text()
    );
    assert_eq!(emu.status().refused_commands, 0, "nothing reached the rig");
    drop(inst);
    emu.stop().unwrap();
}

#[test]
fn fmu_state_is_refused_because_the_arm_cannot_be_rewound() {
    let mut emu = emulator(EmulatorOptions::default());
    let inst = started_ok(&Setup::nrt(emu.local_addr()));
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: live instance, valid out pointer.
    assert_eq!(
        unsafe { fmi2GetFMUstate(inst.c, &mut state) },
        fmi2Status_fmi2Error
    );
    assert!(state.is_null());
    assert!(
        inst.recorder
            .text()
            .contains("the real arm cannot be rewound"),
        "{}",
        inst.recorder.text()
    );
    drop(inst);
    emu.stop().unwrap();
}

/// Soft real time: the emulator runs on its own 10 ms clock, doStep is paced to wall time, lateness
/// is reported, and the arm moves.
#[test]
fn soft_real_time_is_paced_to_wall_time_and_reports_lateness() {
    let mut emu = emulator(EmulatorOptions::default());
    let mut setup = Setup::nrt(emu.local_addr());
    setup.mode = 2;
    let inst = started_ok(&setup);
    let h = 0.01;
    let t = Instant::now();
    for k in 0..40 {
        set_valves(&inst, [5.0, 5.0, 5.0, 8.0]);
        assert_eq!(
            inst.step(k as f64 * h, h),
            fmi2Status_fmi2OK,
            "step {k}: {}",
            inst.recorder.text()
        );
    }
    let wall = t.elapsed();
    assert!(
        wall >= Duration::from_millis(390) && wall < Duration::from_millis(1500),
        "{wall:?}"
    );
    let lateness = inst.get_reals(&[vr("rig.max_lateness")])[0];
    assert!(
        lateness.is_finite() && (0.0..0.5).contains(&lateness),
        "{lateness}"
    );
    let stats = emu.stats().unwrap();
    assert!(stats.srt_ticks >= 30, "{stats:?}");
    terminate_ok(&inst);
    let _ = OpMode::SRT;
    emu.stop().unwrap();
}

/// Issue 10, item 2: a master that vanished after a refused valve command (ERROR_RESOLVED) or
/// after STC_stop (STOPPED) locked the emulator for good, and the next FMU was told "Is the rig
/// ... running?". Now it is told that another master holds the rig, and after twice the
/// watchdog interval the rig takes the new master.
#[test]
fn a_master_that_vanished_in_stopped_or_error_resolved_does_not_lock_the_rig() {
    for refuse_a_command in [true, false] {
        let watchdog = Duration::from_millis(150);
        let mut emu = emulator(EmulatorOptions {
            watchdog: Some(watchdog),
            ..Default::default()
        });
        {
            let (inputs, outputs) = (valve_vrs(), output_vrs());
            let mut config = dcp::MasterConfig::new(
                emu.local_addr(),
                rig_emulator::default_uuid(),
                inputs.iter().map(|&v| u64::from(v)).collect(),
                outputs.iter().map(|&v| u64::from(v)).collect(),
            );
            config.steps = 10;
            let mut gone = dcp::DcpMaster::new(config).unwrap();
            gone.start(&[5.0; 4]).unwrap();
            if refuse_a_command {
                let err = gone.do_step(&[5.0, 10.5, 5.0, 5.0]).unwrap_err();
                assert!(matches!(err, dcp::DcpError::SlaveFailed { .. }), "{err}");
            } else {
                gone.stop().unwrap();
            }
        }
        let (inst, status) = start(&Setup::nrt(emu.local_addr()));
        assert_eq!(status, fmi2Status_fmi2Error);
        let log = inst.recorder.text();
        assert!(log.contains("registered to another master"), "{log}");
        assert!(!log.contains("running?"), "{log}");
        drop(inst);
        std::thread::sleep(2 * watchdog + Duration::from_millis(100));
        let inst = started_ok(&Setup::nrt(emu.local_addr()));
        set_valves(&inst, [5.0; 4]);
        assert_eq!(inst.step(0.0, 0.01), fmi2Status_fmi2OK);
        assert_eq!(terminate(&inst), fmi2Status_fmi2OK);
        assert_eq!(emu.stats().unwrap().masters_released, 1);
        emu.stop().unwrap();
    }
}

//! Issue 20, finding 14, through the rig FMU's fmi2 exports against the emulator in this process:
//! the steps another master takes (OMSimulator: time as a sum of steps, a last step of 6.2e-14 s
//! at the stop time), and soft real time over a session (bounded lateness, the rig's clock started
//! at the first step). No assertion on a single timing: statistics over a session, with bounds
//! that a busy machine meets as well as an idle one.

use std::time::{Duration, Instant};

use fmi2_export::sys::*;
use fmi2_testkit::{Instance, exports::fmi2GetInteger};
use fmu_rig as _;
use rig_emulator::EmulatorOptions;

mod common;
use common::*;

/// OMSimulator's loop: `while t < stop { h = min(step, stop - t); doStep(t, h); t += h }`.
fn oms_steps(stop: f64, step: f64) -> Vec<(f64, f64)> {
    let mut steps = Vec::new();
    let mut t = 0.0;
    while t < stop {
        let h = step.min(stop - t);
        steps.push((t, h));
        t += h;
    }
    steps
}

fn step_all(inst: &Instance, steps: &[(f64, f64)]) {
    for (k, &(t, h)) in steps.iter().enumerate() {
        set_valves(inst, test_input(k));
        // fmi2Warning: soft real time on a busy machine may say it cannot keep up.
        let status = inst.step(t, h);
        assert!(
            status == fmi2Status_fmi2OK || status == fmi2Status_fmi2Warning,
            "step {k} (t = {t:e}, h = {h:e}): {}",
            inst.recorder.text()
        );
    }
}

/// To 5 s in steps of 10 ms, the sum of steps leaves 6.217248937900877e-14 s for a last step (the
/// very number of the finding): a step of zero ticks, fmi2OK, the outputs those of 5 s, equal to
/// the simulated plant's after 500 steps (lock-step is bit for bit the plant).
#[test]
fn a_sum_of_steps_and_a_last_step_below_one_tick_are_on_the_grid_in_lock_step() {
    let steps = oms_steps(5.0, 0.01);
    let (_, last) = *steps.last().unwrap();
    assert_eq!(steps.len(), 501);
    assert!(
        last > 0.0 && last < 1e-12,
        "the double's last step is {last:e}"
    );
    let mut emu = emulator(EmulatorOptions::default());
    let inst = started_ok(&Setup::nrt(emu.local_addr()));
    step_all(&inst, &steps);
    let mut plant = ReferencePlant::new();
    for k in 0..500 {
        plant.step(test_input(k), 0.01);
    }
    assert_eq!(inst.get_reals(&output_vrs()), plant.reals(&output_vrs()));
    assert_eq!(
        emu.stats().unwrap().steps,
        500,
        "the zero-tick step reached the rig"
    );
    terminate_ok(&inst);
    emu.stop().unwrap();
}

/// The same sequence to 0.1 s (its last step 1.4e-17 s) in soft real time.
#[test]
fn a_last_step_below_one_tick_is_a_step_of_zero_ticks_in_soft_real_time() {
    let steps = oms_steps(0.1, 0.01);
    assert!(steps.last().unwrap().1 < 1e-15);
    let mut emu = emulator(EmulatorOptions::default());
    let mut setup = Setup::nrt(emu.local_addr());
    setup.mode = 2;
    let inst = started_ok(&setup);
    step_all(&inst, &steps);
    terminate_ok(&inst);
    emu.stop().unwrap();
}

/// Below one tick but more than rounding: zero ticks too, with a warning that says so.
#[test]
fn a_step_below_one_tick_is_zero_ticks_with_a_warning() {
    let mut emu = emulator(EmulatorOptions::default());
    let inst = started_ok(&Setup::nrt(emu.local_addr()));
    assert_eq!(inst.step(0.0, 0.0004), fmi2Status_fmi2Warning);
    let text = inst.recorder.text();
    assert!(
        text.contains("communicationStepSize 0.0004 s at t = 0 s is below the rig's 1 ms"),
        "{text}"
    );
    assert_eq!(emu.stats().unwrap().steps, 0);
    assert_eq!(inst.step(0.0004, 0.01), fmi2Status_fmi2OK);
    assert_eq!(emu.stats().unwrap().steps, 1);
    terminate_ok(&inst);
    emu.stop().unwrap();
}

/// Off the grid by more than rounding is still refused, and names the step.
#[test]
fn a_step_off_the_grid_is_refused_with_its_size() {
    let mut emu = emulator(EmulatorOptions::default());
    let inst = started_ok(&Setup::nrt(emu.local_addr()));
    assert_eq!(inst.step(0.0, 0.0105), fmi2Status_fmi2Error);
    let text = inst.recorder.text();
    assert!(
        text.contains("communicationStepSize 0.0105 s is not a whole number of the rig's 1 ms"),
        "{text}"
    );
    let _ = terminate(&inst);
    emu.stop().unwrap();
}

fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
}

/// 300 steps of 10 ms in soft real time, 300 ms after initialization (the importer still
/// starting) and with a 35 ms stall at step 100 (an ILC update at a trial's end). Before the fix
/// every drain of the socket cost a kernel tick and a missed tick a period for good: the lateness
/// grew through the session (14 ms after 1 s on an idle machine, 300 ms a second on a busy one).
/// Now the median lateness, over the session and over its last 100 steps, stays under a step,
/// and the rig's clock started at the first step:
/// it ticked once a period from the first step on, not 30 times more.
#[test]
fn soft_real_time_lateness_stays_bounded_and_the_rigs_clock_starts_at_the_first_step() {
    let mut emu = emulator(EmulatorOptions::default());
    let mut setup = Setup::nrt(emu.local_addr());
    setup.mode = 2;
    setup.timeout_s = 2.0;
    let inst = started_ok(&setup);
    std::thread::sleep(Duration::from_millis(300));
    let h = 0.01;
    let mut lateness = Vec::new();
    let first_step = Instant::now();
    for k in 0..300 {
        set_valves(&inst, test_input(k));
        let status = inst.step(k as f64 * h, h);
        assert!(
            status == fmi2Status_fmi2OK || status == fmi2Status_fmi2Warning,
            "step {k}: {}",
            inst.recorder.text()
        );
        lateness.push(inst.get_reals(&[vr("rig.lateness")])[0]);
        if k == 100 {
            std::thread::sleep(Duration::from_millis(35));
        }
    }
    let ticks = emu.stats().unwrap().srt_ticks as f64;
    // Ticks since the first step (a busy rig skips some); from initialization on, 30 more.
    let since_first = first_step.elapsed().as_secs_f64() / h;
    assert!(
        ticks <= since_first + 15.0 && ticks >= since_first / 2.0,
        "the rig ticked {ticks} times in {since_first:.0} periods since the first step"
    );
    let whole = median(lateness.clone());
    let last = median(lateness[200..].to_vec());
    // A step: the old code was past it within a second on an idle machine (14 ms); the new one
    // stays below the wait for a fresh measurement (0.4 h) plus the importer's own delay, on a
    // busy machine too (medians 1.8 and 3.9 ms at a load of 13 on 2 cores, 0.4 ms when quieter).
    assert!(
        whole < h && last < h,
        "median lateness {whole} s, last 100 steps {last} s"
    );
    let mut late_steps = -1;
    // SAFETY: live instance, one element.
    let status = unsafe { fmi2GetInteger(inst.c, &vr("rig.late_steps"), 1, &mut late_steps) };
    assert_eq!(status, fmi2Status_fmi2OK);
    let counted = lateness.iter().filter(|&&l| l > 0.1 * h).count();
    assert_eq!(
        late_steps as usize, counted,
        "rig.late_steps against rig.lateness"
    );
    // The stall is more than a step: said once, as a warning.
    let text = inst.recorder.text();
    assert_eq!(
        text.matches("soft real time cannot keep up").count(),
        1,
        "{text}"
    );
    terminate_ok(&inst);
    emu.stop().unwrap();
}

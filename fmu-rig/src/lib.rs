//! `pam_arm_rig`: the hardware-connected plant. Its variable table is the plant's
//! (`pam_arm_fmi::declare_plant_variables`: same names, causalities, units and value references as
//! `pam_arm_plant`) plus the `rig.*` variables; each fmi2DoStep is one step exchanged over DCP 1.0 with
//! the arm's real-time target (or `pamsim rig`, the emulator), the FMU being the DCP master.
//!
//! * `rig.mode = lock_step` (DCP NRT): doStep sends the valve commands, STC_do_step for `h`, and waits
//!   (at most `rig.timeout`) for the measurements of that very step.
//! * `rig.mode = soft_real_time` (DCP SRT): the slave runs on its own clock with period `rig.period`,
//!   started at the first doStep (STC_run then); doStep sends the commands, sleeps until the step's
//!   absolute deadline and takes the newest measurements, waiting for a fresh one at most 0.4 of a
//!   period ([`pacing`]). `rig.lateness`, `rig.max_lateness` and `rig.late_steps` report how late
//!   the importer called doStep; a step more than a step late is said once (fmi2Warning).
//! * A step is counted in ticks of the rig's 1 ms: within rounding (1e-6 of a tick) is on the grid,
//!   and a step below one tick (another master's remainder before its stop time) is a step of zero
//!   ticks, which exchanges nothing (fmi2Warning when it is more than rounding).
//! * A timeout is fmi2Error with the reason (`rig.on_link_loss = error`), or, with `hold_last`, the
//!   outputs are frozen at the last measurement, `rig.link_ok` turns false and a warning is logged.
//! * Safety on this side: valve commands outside 0..10 V are refused by the table (fmi2SetReal) and
//!   again before sending; a measured angle beyond Table 1's limits plus [`ANGLE_MARGIN_DEG`] stops the
//!   rig (STC_stop: the slave centres its valves) and is fmi2Error.
//! * FMU state: `canGetAndSetFMUstate="false"`: the real arm cannot be rewound.
//! * Co-Simulation only (issue 17), unlike the plant and the controller: Model Exchange would have the
//!   importer's integrator set states and ask for derivatives of the real arm at times of its
//!   choosing, backwards too; the arm has no state to set and no derivative to give, only
//!   measurements taken on its own real-time clock, which a communication step exchanges.
//! * fmi2Terminate stops and deregisters the slave; fmi2FreeInstance/fmi2Reset do it too if needed.
//!
//! The plant parameters are in the table so that the two FMUs are interchangeable; the rig does not
//! take them (the real arm is what it is; the emulator takes loads from its command line).

use std::collections::HashMap;
use std::net::SocketAddr;
use std::sync::{Arc, Mutex, MutexGuard, OnceLock, Weak};
use std::time::{Duration, Instant};

use dcp::{DcpError, DcpMaster, MasterConfig, OpMode, Uuid};
use fmi2_export::model_description::{Causality, Variability};
use fmi2_export::{
    BoolVar, CoSimModel, Context, IntVar, Interface, InterfaceBuilder, ModelError, RealAttributes,
    RealVar, StrVar, Values,
};
use pam_arm_fmi::{PlantVariables, declare_plant_variables, valve_commands};
use serde::{Deserialize, Serialize};

mod pacing;
use pacing::{Pacing, WallClock};

/// Model identifier.
pub const RIG_IDENTIFIER: &str = "pam_arm_rig";
/// The rig contract (default `rig.address` and `rig.uuid`, the DCP time resolution), written once in
/// `pam_arm_fmi::rig`.
pub use pam_arm_fmi::rig::{DEFAULT_ADDRESS, DEFAULT_UUID, RESOLUTION};
/// Measured angles may exceed Table 1 by this much (end stops are compliant) before the rig is stopped.
pub const ANGLE_MARGIN_DEG: f64 = 5.0;

/// Handles of the rig's variables.
#[derive(Clone, Debug)]
pub struct RigVariables {
    /// The plant's table.
    pub plant: PlantVariables,
    /// `rig.address`.
    pub address: StrVar,
    /// `rig.uuid`.
    pub uuid: StrVar,
    /// `rig.mode` (1 lock_step, 2 soft_real_time).
    pub mode: IntVar,
    /// `rig.timeout`, s.
    pub timeout: RealVar,
    /// `rig.period`, s.
    pub period: RealVar,
    /// `rig.on_link_loss` (1 error, 2 hold_last).
    pub on_link_loss: IntVar,
    /// `rig.lateness`, s.
    pub lateness: RealVar,
    /// `rig.max_lateness`, s.
    pub max_lateness: RealVar,
    /// `rig.late_steps`.
    pub late_steps: IntVar,
    /// `rig.link_ok`.
    pub link_ok: BoolVar,
}

fn rig_interface() -> &'static (Interface, RigVariables) {
    static RIG: OnceLock<(Interface, RigVariables)> = OnceLock::new();
    RIG.get_or_init(|| {
        use Causality::{Output, Parameter};
        use Variability::{Discrete, Fixed};
        let mut b = InterfaceBuilder::new(
            RIG_IDENTIFIER,
            "PAM rehabilitation arm, hardware-connected over DCP (Chu, Lin & Chen 2022)",
            "The variables of pam_arm_plant; every step is exchanged over DCP 1.0 (UDP) with the arm's \
             real-time target or the rig emulator `pamsim rig`. Swap pam_arm_plant.fmu for this file to run \
             a co-simulation against the real arm.",
        );
        b.default_experiment(0.0, 30.0, 0.01);
        b.capabilities(false, false, "the real arm cannot be rewound");
        // The measurements of a step come back from the rig after the step: no direct
        // feed-through from the valve commands (issue 10).
        b.outputs_depend_on_state_only();
        let plant = declare_plant_variables(&mut b);
        b.enumeration(
            "RigMode",
            "how doStep is synchronised with the rig",
            &[
                ("lock_step", "DCP non-real-time: each doStep waits for the rig's data of that step"),
                ("soft_real_time", "DCP soft real time: the rig runs on its own clock, doStep is paced to wall time"),
            ],
        );
        b.enumeration(
            "LinkLoss",
            "what a step does when the rig does not answer within rig.timeout",
            &[
                ("error", "fmi2Error with the reason"),
                ("hold_last", "outputs frozen at the last measurement, rig.link_ok = false, a warning logged"),
            ],
        );
        let address = b.string(
            "rig.address",
            "IPv4 address:port of the rig's DCP control endpoint (its .dcpx, TransportProtocols/UDP_IPv4/Control)",
            Parameter,
            Fixed,
            Some(DEFAULT_ADDRESS),
        );
        let uuid = b.string(
            "rig.uuid",
            "uuid of the rig's DCP slave description (.dcpx); STC_register carries it",
            Parameter,
            Fixed,
            Some(DEFAULT_UUID),
        );
        let mode = b.enumeration_variable(
            "rig.mode",
            "lock-step (DCP NRT) or soft real time (DCP SRT)",
            Parameter,
            Fixed,
            "RigMode",
            1,
        );
        let timeout = b.real(
            "rig.timeout",
            "longest wait for an answer of the rig; a step never blocks longer than this",
            Parameter,
            Fixed,
            Some(2.0),
            RealAttributes::unit("s").range(0.01, 60.0),
        );
        let period = b.real(
            "rig.period",
            "the rig's cycle in soft real time, and the step announced in CFG_steps (a multiple of 1 ms)",
            Parameter,
            Fixed,
            Some(0.01),
            RealAttributes::unit("s").range(0.001, 10.0),
        );
        let on_link_loss = b.enumeration_variable(
            "rig.on_link_loss",
            "error: a lost link is fmi2Error; hold_last: outputs are held and rig.link_ok turns false",
            Parameter,
            Fixed,
            "LinkLoss",
            1,
        );
        let lateness = b.real(
            "rig.lateness",
            "soft real time: how late (wall clock) this doStep was called against t; 0 in lock-step",
            Output,
            Discrete,
            Some(0.0),
            RealAttributes::unit("s"),
        );
        let max_lateness = b.real(
            "rig.max_lateness",
            "largest rig.lateness so far",
            Output,
            Discrete,
            Some(0.0),
            RealAttributes::unit("s"),
        );
        let late_steps = b.integer(
            "rig.late_steps",
            "soft real time: steps called more than 10 % of h late",
            Output,
            Discrete,
            Some(0),
            None,
        );
        let link_ok = b.boolean(
            "rig.link_ok",
            "false once the link to the rig is lost (rig.on_link_loss = hold_last)",
            Output,
            Discrete,
            Some(true),
        );
        let vars = RigVariables {
            plant,
            address,
            uuid,
            mode,
            timeout,
            period,
            on_link_loss,
            lateness,
            max_lateness,
            late_steps,
            link_ok,
        };
        (b.build(), vars)
    })
}

/// The generated modelDescription.xml of this FMU.
pub fn model_description_xml() -> String {
    RigModel::interface().model_description().to_xml()
}

/// `(name, value reference)` of exchanged variables, in table order.
pub type NamedReferences = Vec<(String, u32)>;

/// `(name, value reference)` of the plant inputs and outputs exchanged with the rig, in table order.
pub fn exchanged_variables() -> (NamedReferences, NamedReferences) {
    // The contract's list; the rig declares the plant's variables first, so the references agree.
    let exchange = pam_arm_fmi::rig::exchange();
    (exchange.inputs.clone(), exchange.outputs.clone())
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum LinkLoss {
    Error,
    HoldLast,
}

/// The link to one rig (not clonable, not serializable: it holds a socket).
struct RigLink {
    address: SocketAddr,
    master: Option<DcpMaster>,
    mode: OpMode,
    on_loss: LinkLoss,
    timeout: Duration,
    /// Plant outputs: value references in exchange order, last values.
    output_vrs: Vec<u32>,
    last_outputs: Vec<f64>,
    lost: Option<String>,
    /// Soft real time: the rig's cycle, and the schedule from the first step on.
    period: Duration,
    pacing: Option<Pacing>,
    max_lateness: f64,
    late_steps: i32,
    /// Whether "cannot keep up" was said (once a session).
    behind_said: bool,
}

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// One arm, one master: the live link per rig address in this process, so that an instance that is
/// initialized again (a tool reading outputs in initialization mode, then setting inputs) first
/// releases the registration it holds.
fn links() -> &'static Mutex<HashMap<SocketAddr, Weak<Mutex<RigLink>>>> {
    static LINKS: OnceLock<Mutex<HashMap<SocketAddr, Weak<Mutex<RigLink>>>>> = OnceLock::new();
    LINKS.get_or_init(Default::default)
}

impl RigLink {
    fn shutdown(&mut self) -> Result<(), DcpError> {
        match self.master.take() {
            Some(mut m) if self.lost.is_none() => m.shutdown(),
            _ => Ok(()),
        }
    }

    fn mark_lost(&mut self, why: String) {
        self.lost = Some(why);
        // Nothing more is sent: a slave that cannot be reached centres its valves by its watchdog.
        self.master = None;
    }
}

impl Drop for RigLink {
    fn drop(&mut self) {
        let _ = self.shutdown();
    }
}

/// The hardware-connected plant as an FMU model.
#[derive(Clone)]
pub struct RigModel {
    link: Arc<Mutex<RigLink>>,
}

impl std::fmt::Debug for RigModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RigModel")
            .field("address", &lock(&self.link).address)
            .finish()
    }
}

const NOT_REWINDABLE: &str =
    "pam_arm_rig has no FMU state to save or restore: the real arm cannot be rewound";

impl Serialize for RigModel {
    fn serialize<S: serde::Serializer>(&self, _: S) -> Result<S::Ok, S::Error> {
        Err(serde::ser::Error::custom(NOT_REWINDABLE))
    }
}

impl<'de> Deserialize<'de> for RigModel {
    fn deserialize<D: serde::Deserializer<'de>>(_: D) -> Result<Self, D::Error> {
        Err(serde::de::Error::custom(NOT_REWINDABLE))
    }
}

fn error(message: impl Into<String>) -> ModelError {
    ModelError::new(message)
}

fn closed() -> ModelError {
    error("the link to the rig is closed (fmi2Terminate was called)")
}

/// `h` in ticks of the rig's resolution (1 ms), or `None` when `h` is not a whole number of
/// ticks. Within rounding is on the grid: an importer's time that is a sum of steps drifts off it
/// by a few ulps (OMSimulator's last step before a stop time of 600 s is 6.2e-14 s, zero ticks).
fn ticks(h: f64) -> Option<u32> {
    let per_second = f64::from(RESOLUTION.1) / f64::from(RESOLUTION.0);
    let exact = h * per_second;
    let ticks = exact.round();
    // 1e-6 of a tick is far above the rounding of a sum of steps (1e-9 of a tick after 10^6 steps
    // of 10 ms) and far below any intended step.
    let on_grid = ticks.is_finite()
        && ticks >= 0.0
        && ticks <= f64::from(u32::MAX)
        && (ticks - exact).abs() <= 1e-6;
    on_grid.then_some(ticks as u32)
}

fn off_grid(what: &str, h: f64) -> ModelError {
    error(format!(
        "{what} {} s is not a whole number of the rig's 1 ms resolution",
        fmi2_export::readable(h)
    ))
}

/// `rig.period` in ticks: at least one.
fn period_ticks(h: f64) -> Result<u32, ModelError> {
    ticks(h)
        .filter(|&n| n >= 1)
        .ok_or_else(|| off_grid("rig.period", h))
}

/// A communication step in ticks. Below one tick it is a step of zero ticks, which moves nothing
/// (a master's remainder before its stop time); `Ok(Err(h))` when that remainder is more than
/// rounding, so that the caller says so.
fn step_ticks(h: f64) -> Result<Result<u32, f64>, ModelError> {
    let tick = f64::from(RESOLUTION.0) / f64::from(RESOLUTION.1);
    match ticks(h) {
        Some(n) => Ok(Ok(n)),
        None if h > 0.0 && h < tick => Ok(Err(h)),
        None => Err(off_grid("communicationStepSize", h)),
    }
}

/// Lock-step: everything up to RUNNING. Soft real time: up to CONFIGURED with the initial
/// measurements; STC_run waits for the first doStep (the rig's clock starts then).
fn open_session(master: &mut DcpMaster, mode: OpMode, u0: &[f64]) -> Result<Vec<f64>, DcpError> {
    if mode == OpMode::NRT {
        return master.start(u0);
    }
    master.register()?;
    master.send_configuration()?;
    master.prepare()?;
    master.configure()?;
    master.initialize(u0)
}

impl RigModel {
    fn write(values: &mut Values, link: &RigLink, outputs: &[f64]) {
        let vars = &rig_interface().1;
        for (vr, y) in link.output_vrs.iter().zip(outputs) {
            values.set_real(RealVar(*vr), *y);
        }
        values.set_real(vars.max_lateness, link.max_lateness);
        values.set_integer(vars.late_steps, link.late_steps);
        values.set_boolean(vars.link_ok, link.lost.is_none());
    }

    /// Table 1 limits (plus margin) on the measured angles.
    fn check_angles(values: &Values) -> Result<(), String> {
        let vars = &rig_interface().1;
        for (i, (lo, hi)) in pam_kinematics::JOINT_LIMITS_DEG.iter().enumerate() {
            let deg = values.real(vars.plant.angle[i]).to_degrees();
            if !(deg.is_finite() && deg >= lo - ANGLE_MARGIN_DEG && deg <= hi + ANGLE_MARGIN_DEG) {
                return Err(format!(
                    "joint[{}].angle = {deg:.2} deg is beyond its Table 1 range {lo}..{hi} deg (+/- {ANGLE_MARGIN_DEG} deg): the rig was stopped (valves centred)",
                    i + 1
                ));
            }
        }
        Ok(())
    }

    /// Soft real time: starts the rig's clock at the first step, sends the commands and takes
    /// the measurements at the step's deadline ([`pacing`]); `None` keeps the last measurements.
    fn paced_step(
        link: &mut RigLink,
        values: &mut Values,
        context: &Context,
        u: &[f64],
        time: f64,
        step: f64,
    ) -> Result<Option<Vec<f64>>, DcpError> {
        let vars = &rig_interface().1;
        let Some(master) = link.master.as_mut() else {
            return Err(DcpError::Protocol("the link to the rig is closed".into()));
        };
        if link.pacing.is_none() {
            master.run(0)?;
        }
        let period = link.period;
        let pacing = link
            .pacing
            .get_or_insert_with(|| Pacing::new(Instant::now(), time, period));
        let lateness = pacing.lateness(Instant::now(), time).as_secs_f64();
        values.set_real(vars.lateness, lateness);
        link.max_lateness = link.max_lateness.max(lateness);
        if lateness > 0.1 * step {
            link.late_steps += 1;
        }
        if lateness > step.max(link.period.as_secs_f64()) && !link.behind_said {
            link.behind_said = true;
            context.warn(format!(
                "soft real time cannot keep up: doStep at t = {} s was called {:.1} ms after its \
                 deadline (more than a step); the rig runs on regardless. rig.late_steps counts \
                 the steps called more than 10 % of a step late, rig.max_lateness the worst",
                fmi2_export::readable(time),
                lateness * 1e3
            ));
        }
        master.send_inputs(u)?;
        pacing.measurements(&WallClock, master, time + step, step, link.timeout)
    }

    fn lost_link(
        link: &mut RigLink,
        values: &mut Values,
        context: &Context,
        why: String,
    ) -> Result<(), ModelError> {
        let address = link.address;
        match link.on_loss {
            LinkLoss::Error => {
                link.mark_lost(why.clone());
                Err(error(format!(
                    "the link to the rig at {address} is lost: {why}"
                )))
            }
            LinkLoss::HoldLast => {
                // A warning (fmi2Warning, always logged): the run goes on with frozen outputs.
                context.warn(format!("the link to the rig at {address} is lost ({why}); outputs are held at the last measurement"));
                link.mark_lost(why);
                let last = link.last_outputs.clone();
                Self::write(values, link, &last);
                Ok(())
            }
        }
    }
}

impl CoSimModel for RigModel {
    fn interface() -> &'static Interface {
        &rig_interface().0
    }

    fn initialize(values: &mut Values, context: &Context) -> Result<Self, ModelError> {
        let vars = &rig_interface().1;
        let text = values.string(vars.address);
        let address: SocketAddr = text
            .parse()
            .map_err(|_| error(format!("rig.address `{text}` is not an IPv4 address:port")))?;
        let text = values.string(vars.uuid);
        let uuid = Uuid::parse(text)
            .ok_or_else(|| error(format!("rig.uuid `{text}` is not a UUID (8-4-4-4-12 hex)")))?;
        let mode = match values.integer(vars.mode) {
            1 => OpMode::NRT,
            2 => OpMode::SRT,
            other => return Err(error(format!("rig.mode {other} is not 1 or 2"))),
        };
        let on_loss = match values.integer(vars.on_link_loss) {
            1 => LinkLoss::Error,
            2 => LinkLoss::HoldLast,
            other => return Err(error(format!("rig.on_link_loss {other} is not 1 or 2"))),
        };
        let timeout = Duration::from_secs_f64(values.real(vars.timeout));
        let period_steps = period_ticks(values.real(vars.period))?;
        let (inputs, outputs) = exchanged_variables();
        let mut config = MasterConfig::new(
            address,
            uuid,
            inputs.iter().map(|(_, vr)| u64::from(*vr)).collect(),
            outputs.iter().map(|(_, vr)| u64::from(*vr)).collect(),
        );
        config.op_mode = mode;
        config.time_resolution = RESOLUTION;
        config.steps = period_steps;
        config.timeout = timeout;
        // Release a registration this process still holds on the same rig (a re-initialized instance).
        let previous = lock(links()).remove(&address).and_then(|w| w.upgrade());
        if let Some(previous) = previous {
            let _ = lock(&previous).shutdown();
        }
        let mut master = DcpMaster::new(config)
            .map_err(|e| error(format!("cannot open the link to the rig at {address}: {e}")))?;
        let u0 = valve_commands(values, &vars.plant);
        let y0 = open_session(&mut master, mode, &u0).map_err(|e| {
            // A rig that does not answer may not be running; one that answers and refuses
            // (another master holds it, a wrong uuid, a state it cannot leave) is told why.
            let hint = match e {
                DcpError::Timeout { .. } | DcpError::Io { .. } => {
                    format!(" Is the rig, or `pamsim rig --bind {address}`, running?")
                }
                _ => String::new(),
            };
            let _ = master.shutdown();
            error(format!(
                "cannot start the rig at {address} (uuid {uuid}): {e}.{hint}"
            ))
        })?;
        context.log(
            "logEvents",
            format!(
                "registered the rig at {address} in {mode:?}; {} outputs per step",
                y0.len()
            ),
        );
        let link = RigLink {
            address,
            master: Some(master),
            mode,
            on_loss,
            timeout,
            output_vrs: outputs.iter().map(|(_, vr)| *vr).collect(),
            last_outputs: y0.clone(),
            lost: None,
            period: Duration::from_secs_f64(
                f64::from(period_steps) * f64::from(RESOLUTION.0) / f64::from(RESOLUTION.1),
            ),
            pacing: None,
            max_lateness: 0.0,
            late_steps: 0,
            behind_said: false,
        };
        Self::write(values, &link, &y0);
        if let Err(why) = Self::check_angles(values) {
            let mut link = link;
            let _ = link.shutdown();
            return Err(error(why));
        }
        let link = Arc::new(Mutex::new(link));
        lock(links()).insert(address, Arc::downgrade(&link));
        Ok(RigModel { link })
    }

    fn do_step(
        &mut self,
        values: &mut Values,
        time: f64,
        step: f64,
        context: &Context,
    ) -> Result<(), ModelError> {
        let vars = &rig_interface().1;
        let mut guard = lock(&self.link);
        let link = &mut *guard;
        if link.lost.is_some() {
            // hold_last after a lost link: nothing is sent any more; every such step is fmi2Warning.
            let last = link.last_outputs.clone();
            Self::write(values, link, &last);
            context.warn(format!(
                "the link to the rig at {} is lost: outputs are held at the last measurement",
                link.address
            ));
            return Ok(());
        }
        let u = valve_commands(values, &vars.plant);
        if let Some((i, v)) = u
            .iter()
            .enumerate()
            .find(|(_, v)| !pam_arm_fmi::rig::valve_command_ok(**v))
        {
            return Err(error(format!(
                "valve[{}].u = {v} V is outside 0..10 V: not sent to the rig",
                i + 1
            )));
        }
        let steps = match step_ticks(step)? {
            Ok(n) => n,
            Err(h) => {
                context.warn(format!(
                    "communicationStepSize {} s at t = {} s is below the rig's 1 ms resolution: \
                     a step of zero ticks, the rig does not advance",
                    fmi2_export::readable(h),
                    fmi2_export::readable(time)
                ));
                0
            }
        };
        if link.master.is_none() {
            return Err(closed());
        }
        if steps == 0 {
            // Nothing to advance: the outputs are those of `time`.
            return Ok(());
        }
        let result = match link.mode {
            OpMode::NRT => {
                values.set_real(vars.lateness, 0.0);
                match link.master.as_mut() {
                    Some(master) => master.do_steps(&u, steps).map(Some),
                    None => return Err(closed()),
                }
            }
            _ => Self::paced_step(link, values, context, &u, time, step),
        };
        match result {
            Ok(y) => {
                let y = y.unwrap_or_else(|| link.last_outputs.clone());
                link.last_outputs = y.clone();
                Self::write(values, link, &y);
                if let Err(why) = Self::check_angles(values) {
                    if let Some(m) = link.master.as_mut() {
                        let _ = m.stop();
                    }
                    return Err(error(format!("at t = {time}: {why}")));
                }
                Ok(())
            }
            Err(e @ DcpError::Timeout { .. }) => {
                Self::lost_link(link, values, context, format!("step at t = {time}: {e}"))
            }
            Err(e) => {
                let why = format!("the rig failed the step at t = {time}: {e}");
                // The slave answers but refuses: release it (deregister) so that it is free again.
                if let Some(m) = link.master.as_mut() {
                    let _ = m.shutdown();
                }
                link.mark_lost(why.clone());
                Err(error(why))
            }
        }
    }

    fn terminate(&mut self) -> Result<(), ModelError> {
        let mut link = lock(&self.link);
        let address = link.address;
        link.shutdown().map_err(|e| {
            error(format!(
                "could not stop and deregister the rig at {address}: {e}"
            ))
        })
    }
}

fmi2_export::export_fmu!(RigModel);

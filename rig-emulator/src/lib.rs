//! The rig emulator: a DCP 1.0 slave (crate `dcp`) with the plant physics of `pam-arm` behind it, so
//! that `pam_arm_rig.fmu` can be run, tested and demonstrated without the real arm.
//!
//! * [`plant_io`]: the data the rig exchanges, taken from the plant's FMU variable table
//!   (`pam-arm-fmi`): the four `valve[i].u` in, every plant output out, in table order, with the FMU's
//!   value references as DCP value references. The FMU `pam_arm_rig` uses the same list.
//! * [`ArmSlave`]: the [`SlaveModel`]: each DCP step is one `Plant::advance(valve_u, dt)` and the outputs
//!   are written exactly as `pam_arm_fmi::PlantModel` writes them, so a lock-step run through the rig
//!   equals the simulated plant bit for bit.
//! * [`Emulator::start`]: an emulator in this process (tests: ephemeral port, [`EmulatorHandle`]).
//! * [`run_cli`]: `pamsim rig` / `pam-rig`.
//!
//! Safety duties of the slave (what a real rig must do too, see `docs/rig.md`): on a lost link (the
//! watchdog), on STC_stop, on a model error and on a valve command outside 0..10 V every valve goes to
//! its centre (5 V, no flow); a bad command also moves the slave to its error state, which it leaves
//! only through a new registration (or STC_reset) and initialization.
#![forbid(unsafe_code)]

use std::net::SocketAddr;
use std::path::PathBuf;
use std::sync::{Arc, Mutex, MutexGuard, OnceLock};
use std::time::Duration;

use dcp::{
    AllowedMaster, DcpSlave, DcpSlaveDescription, FaultConfig, OpMode, SlaveHandle, SlaveModel,
    SlaveSetup, SlaveStats, Uuid, Variable,
};
use model_description::values::Values;
use pam_arm::{AXES, Plant, PlantParameters};
use pam_arm_fmi::write_outputs;

mod cli;
pub use cli::{CliOptions, parse_args, run_cli};

/// The rig contract (identity, port, valve range), written once in `pam_arm_fmi::rig`.
pub use pam_arm_fmi::rig::{DEFAULT_PORT, DEFAULT_UUID, SLAVE_NAME, VALVE_CENTRE_V, VALVE_RANGE_V};

/// The rig's data exchange, from the plant's variable table (`pam_arm_fmi::rig::exchange`).
#[derive(Debug)]
pub struct PlantIo {
    /// `(name, value reference)` of every input (`valve[1..4].u`), in table order.
    pub inputs: Vec<(String, u64)>,
    /// `(name, value reference)` of every plant output, in table order.
    pub outputs: Vec<(String, u64)>,
}

/// The data the rig exchanges, built once from `pam_arm_fmi::rig::exchange`.
pub fn plant_io() -> &'static PlantIo {
    static IO: OnceLock<PlantIo> = OnceLock::new();
    IO.get_or_init(|| {
        let exchange = pam_arm_fmi::rig::exchange();
        let wide = |list: &[(String, u32)]| {
            list.iter()
                .map(|(name, vr)| (name.clone(), u64::from(*vr)))
                .collect()
        };
        PlantIo {
            inputs: wide(&exchange.inputs),
            outputs: wide(&exchange.outputs),
        }
    })
}

impl PlantIo {
    /// The output values of a plant, in the order of [`PlantIo::outputs`], written by
    /// `pam_arm_fmi::write_outputs` (the very function of the plant FMU).
    pub fn output_values(&self, plant: &Plant) -> Vec<f64> {
        let exchange = pam_arm_fmi::rig::exchange();
        let mut values: Values = exchange.interface.start_values().clone();
        write_outputs(&mut values, &exchange.variables, &plant.outputs());
        self.outputs
            .iter()
            .map(|(_, vr)| values.reals[*vr as usize])
            .collect()
    }
}

/// What the emulated arm is doing, shared with the [`EmulatorHandle`] (tests read it).
#[derive(Debug, Clone, PartialEq)]
pub struct ArmStatus {
    /// The valve commands the plant is driven with now, V.
    pub valve_u: [f64; AXES],
    /// Calls of `safe_state` (watchdog, stop, errors).
    pub safe_states: u64,
    /// Sessions initialized (STC_initialize), each from the initial plant state.
    pub sessions: u64,
    /// Plant steps taken in the current session.
    pub steps: u64,
    /// Plant time in the current session, s.
    pub time_s: f64,
    /// The refused command that holds the slave in its error state, if any.
    pub fault: Option<String>,
    /// Valve commands refused since the start.
    pub refused_commands: u64,
}

/// The DCP slave model: the plant physics of `pam-arm` behind the valve inputs.
pub struct ArmSlave {
    parameters: PlantParameters,
    plant: Plant,
    valve_u: [f64; AXES],
    outputs: Vec<f64>,
    /// A refused command; `reported` once the slave has gone to its error state for it.
    fault: Option<(String, bool)>,
    status: Arc<Mutex<ArmStatus>>,
}

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

impl ArmSlave {
    /// The arm with these parameters, at its initial state, valves centred.
    pub fn new(parameters: PlantParameters) -> Result<ArmSlave, String> {
        let plant = Plant::new(parameters.clone()).map_err(|e| e.to_string())?;
        let outputs = plant_io().output_values(&plant);
        Ok(ArmSlave {
            parameters,
            plant,
            valve_u: [VALVE_CENTRE_V; AXES],
            outputs,
            fault: None,
            status: Arc::new(Mutex::new(ArmStatus {
                valve_u: [VALVE_CENTRE_V; AXES],
                safe_states: 0,
                sessions: 0,
                steps: 0,
                time_s: 0.0,
                fault: None,
                refused_commands: 0,
            })),
        })
    }

    /// The shared status (for an [`EmulatorHandle`]).
    pub fn status(&self) -> Arc<Mutex<ArmStatus>> {
        self.status.clone()
    }

    fn publish(&self) {
        let mut s = lock(&self.status);
        s.valve_u = self.valve_u;
        s.time_s = self.plant.time();
        s.fault = self.fault.as_ref().map(|(m, _)| m.clone());
    }

    fn centre_valves(&mut self) {
        self.valve_u = [VALVE_CENTRE_V; AXES];
    }
}

/// `dt` of `steps` resolution steps, computed as `steps / (1 / resolution)` when the resolution is
/// 1/n s, so that 10 steps of 1 ms is exactly the `0.01` an importer passes to the plant FMU.
pub fn step_duration_s(steps: u32, step_size_s: f64) -> f64 {
    let per_second = (1.0 / step_size_s).round();
    if per_second >= 1.0 && ((1.0 / per_second) - step_size_s).abs() <= 1e-15 * step_size_s.max(1.0)
    {
        f64::from(steps) / per_second
    } else {
        f64::from(steps) * step_size_s
    }
}

impl SlaveModel for ArmSlave {
    fn inputs(&self) -> usize {
        plant_io().inputs.len()
    }

    fn outputs(&self) -> usize {
        plant_io().outputs.len()
    }

    fn set_input(&mut self, pos: usize, v: f64) -> Result<(), String> {
        let (lo, hi) = VALVE_RANGE_V;
        if !(v.is_finite() && (lo..=hi).contains(&v)) {
            // Safety duty: a command the valve cannot take means the master is broken; centre every
            // valve and refuse to move again until a new session.
            let message = format!(
                "{} = {v} V refused: outside {lo}..{hi} V; valves centred",
                plant_io().inputs[pos].0
            );
            self.centre_valves();
            if self.fault.is_none() {
                self.fault = Some((message.clone(), false));
            }
            lock(&self.status).refused_commands += 1;
            self.publish();
            return Err(message);
        }
        if self.fault.is_none() {
            self.valve_u[pos] = v;
            self.publish();
        }
        Ok(())
    }

    fn output(&self, pos: usize) -> f64 {
        self.outputs[pos]
    }

    fn do_step(&mut self, steps: u32, step_size_s: f64) -> Result<(), String> {
        if let Some((message, _)) = &self.fault {
            return Err(message.clone());
        }
        let dt = step_duration_s(steps, step_size_s);
        self.plant
            .advance(self.valve_u, dt)
            .map_err(|e| e.to_string())?;
        self.outputs = plant_io().output_values(&self.plant);
        lock(&self.status).steps += 1;
        self.publish();
        Ok(())
    }

    fn safe_state(&mut self) {
        self.centre_valves();
        if let Some((_, reported)) = &mut self.fault {
            *reported = true;
        }
        lock(&self.status).safe_states += 1;
        self.publish();
    }

    fn initialize(&mut self) -> Result<(), String> {
        match &self.fault {
            // The slave has been through its error state and a master has set it up again.
            Some((_, true)) => self.fault = None,
            Some((message, false)) => return Err(message.clone()),
            None => {}
        }
        self.plant = Plant::new(self.parameters.clone()).map_err(|e| e.to_string())?;
        self.outputs = plant_io().output_values(&self.plant);
        {
            let mut s = lock(&self.status);
            s.sessions += 1;
            s.steps = 0;
        }
        self.publish();
        Ok(())
    }
}

/// How to run an emulator.
#[derive(Debug, Clone)]
pub struct EmulatorOptions {
    /// Control address (port 0: ephemeral). Default 127.0.0.1:0.
    pub bind: SocketAddr,
    /// Operating modes offered: NRT (lock-step) and/or SRT (own clock). Default both.
    pub op_modes: Vec<OpMode>,
    /// Fault injection on the slave's sends (drop, delay/reorder, duplicate).
    pub faults: FaultConfig,
    /// Master silence after which the valves are centred and the slave errors (and, after
    /// twice as long, the slave forgets the master, in any state). Default 2 s.
    pub watchdog: Option<Duration>,
    /// How long each intermediate DCP state (PREPARING, CONFIGURING, COMPUTING, ...) lasts, as
    /// on a DCPLib-based rig. Default [`dcp::DEFAULT_TRANSITION`].
    pub transition: Duration,
    /// The only master address (IP, or IP:port) the rig talks to. Default: any.
    pub allow: Option<AllowedMaster>,
    /// The emulated arm.
    pub plant: PlantParameters,
    /// The slave's UUID. Default [`DEFAULT_UUID`].
    pub uuid: Uuid,
    /// Where to write the slave's `.dcpx`, if anywhere.
    pub dcpx: Option<PathBuf>,
}

impl Default for EmulatorOptions {
    fn default() -> Self {
        EmulatorOptions {
            bind: SocketAddr::from(([127, 0, 0, 1], 0)),
            op_modes: vec![OpMode::NRT, OpMode::SRT],
            faults: FaultConfig::none(),
            watchdog: Some(Duration::from_secs(2)),
            transition: dcp::DEFAULT_TRANSITION,
            allow: None,
            plant: PlantParameters::default(),
            uuid: default_uuid(),
            dcpx: None,
        }
    }
}

/// [`DEFAULT_UUID`] parsed.
pub fn default_uuid() -> Uuid {
    Uuid::parse(DEFAULT_UUID).expect("DEFAULT_UUID is a valid UUID")
}

/// Why an emulator did not start.
#[derive(Debug, thiserror::Error)]
pub enum EmulatorError {
    /// The plant parameters are invalid.
    #[error("plant: {0}")]
    Plant(String),
    /// The slave could not bind or spawn.
    #[error("DCP slave: {0}")]
    Dcp(#[from] dcp::DcpError),
    /// The `.dcpx` could not be written.
    #[error("writing {path}: {message}")]
    Dcpx {
        /// The file.
        path: PathBuf,
        /// Why.
        message: String,
    },
}

/// The DCP slave setup of the rig (variables from [`plant_io`]).
pub fn slave_setup(options: &EmulatorOptions) -> SlaveSetup {
    let io = plant_io();
    let variable = |(name, vr): &(String, u64), start: f64| {
        let mut v = Variable::new(name.clone(), *vr);
        v.start = start;
        v
    };
    let inputs = io
        .inputs
        .iter()
        .map(|x| variable(x, VALVE_CENTRE_V))
        .collect();
    let outputs = io.outputs.iter().map(|x| variable(x, 0.0)).collect();
    let mut setup = SlaveSetup::new(SLAVE_NAME, options.uuid, inputs, outputs);
    setup.bind = options.bind;
    setup.op_modes = options.op_modes.clone();
    setup.watchdog = options.watchdog;
    setup.transition = options.transition;
    setup.allow = options.allow;
    setup.faults = options.faults.clone();
    setup
}

/// The emulator.
#[derive(Debug)]
pub struct Emulator;

impl Emulator {
    /// Binds, writes the `.dcpx` if asked, and runs the slave on its own threads.
    pub fn start(options: EmulatorOptions) -> Result<EmulatorHandle, EmulatorError> {
        let model = ArmSlave::new(options.plant.clone()).map_err(EmulatorError::Plant)?;
        let status = model.status();
        let slave = DcpSlave::bind(slave_setup(&options), model)?;
        let description = slave.description();
        if let Some(path) = &options.dcpx {
            let xml = description.to_xml().map_err(|e| EmulatorError::Dcpx {
                path: path.clone(),
                message: e.to_string(),
            })?;
            std::fs::write(path, xml).map_err(|e| EmulatorError::Dcpx {
                path: path.clone(),
                message: e.to_string(),
            })?;
        }
        let slave = slave.spawn()?;
        Ok(EmulatorHandle {
            slave: Some(slave),
            status,
            description,
        })
    }
}

/// A running emulator; dropping it stops it (valves centred if a session was active).
pub struct EmulatorHandle {
    slave: Option<SlaveHandle<ArmSlave>>,
    status: Arc<Mutex<ArmStatus>>,
    description: DcpSlaveDescription,
}

impl std::fmt::Debug for EmulatorHandle {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("EmulatorHandle")
            .field("local_addr", &self.local_addr())
            .finish_non_exhaustive()
    }
}

impl EmulatorHandle {
    /// The control address (the `rig.address` of the FMU).
    pub fn local_addr(&self) -> SocketAddr {
        self.slave
            .as_ref()
            .map(|s| s.local_addr())
            .unwrap_or_else(|| SocketAddr::from(([127, 0, 0, 1], 0)))
    }

    /// The DCP counters (ignored foreign datagrams, replays, watchdog trips, SRT lateness, ...).
    pub fn stats(&self) -> Option<SlaveStats> {
        self.slave.as_ref().map(|s| s.stats())
    }

    /// What the emulated arm is doing.
    pub fn status(&self) -> ArmStatus {
        lock(&self.status).clone()
    }

    /// The slave's `.dcpx`.
    pub fn description(&self) -> &DcpSlaveDescription {
        &self.description
    }

    /// Stops the slave (its socket closes: to a master this is a rig that died).
    pub fn stop(&mut self) -> Result<(), dcp::DcpError> {
        match self.slave.take() {
            Some(s) => s.stop().map(|_| ()),
            None => Ok(()),
        }
    }
}

/// Applies an SSP parameter set (`.ssv`) to the plant parameters. A name is looked up as it is,
/// then without its first dotted part (the component name of an SSP, e.g. `plant.`).
pub fn apply_parameter_set(
    plant: &mut PlantParameters,
    path: &std::path::Path,
) -> Result<(), String> {
    let bad = |what: String| format!("--parameter-set {}: {what}", path.display());
    // The one rule for a user's file (a regular file under the size limit; a FIFO is refused, not
    // waited on) and the strict SSV reader of pamsim run (issue 20 findings 2 and 10).
    let text = fmi_import::archive::read_user_text(path, fmi_import::archive::USER_FILE_LIMIT)
        .map_err(|e| e.to_string())?;
    for parameter in ssp::read_ssv(&text).map_err(|e| bad(e.to_string()))? {
        let full = &parameter.name;
        let at = |what: String| bad(format!("line {}: {what}", parameter.line));
        let number = match (parameter.value_type, parameter.value.trim()) {
            (ssp::SspType::Boolean, "true" | "1") => 1.0,
            (ssp::SspType::Boolean, "false" | "0") => 0.0,
            (ssp::SspType::String, _) => {
                return Err(at(format!(
                    "parameter `{full}`: a String for a plant parameter"
                )));
            }
            (_, v) => v
                .parse::<f64>()
                .map_err(|_| at(format!("parameter `{full}`: `{v}` is not a number")))?,
        };
        let target = if PlantParameters::spec(full).is_some() {
            full.clone()
        } else {
            full.split_once('.')
                .map(|(_, rest)| rest.to_string())
                .filter(|rest| PlantParameters::spec(rest).is_some())
                .ok_or_else(|| at(format!("`{full}` is not a plant parameter")))?
        };
        let spec = PlantParameters::spec(&target).expect("looked up above");
        if let Some(unit) = &parameter.unit
            && unit.name != spec.unit
        {
            return Err(at(format!(
                "parameter `{full}` in `{}`: the rig takes `{}` (give the value in `{}`)",
                unit.name, spec.unit, spec.unit
            )));
        }
        plant
            .set(&target, number)
            .map_err(|e| at(format!("`{full}`: {e}")))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_parameter_set_sets_the_hidden_arm_and_names_what_it_refuses() {
        let dir = std::env::temp_dir().join(format!("rig-ssv-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("truth.ssv");
        let ssv = |body: &str| {
            format!(
                "<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"t\"><ssv:Parameters>{body}</ssv:Parameters></ssv:ParameterSet>"
            )
        };
        std::fs::write(
            &path,
            ssv("<ssv:Parameter name=\"plant.valve.time_constant\"><ssv:Real value=\"0.0028\"/></ssv:Parameter><ssv:Parameter name=\"sensor_noise\"><ssv:Boolean value=\"true\"/></ssv:Parameter>"),
        )
        .unwrap();
        let options = parse_args(&["--parameter-set".into(), path.display().to_string()]).unwrap();
        assert_eq!(
            options.emulator.plant.get("valve.time_constant"),
            Some(0.0028)
        );
        assert_eq!(options.emulator.plant.get("sensor_noise"), Some(1.0));
        std::fs::write(
            &path,
            ssv("<ssv:Parameter name=\"plant.valve.no_such\"><ssv:Real value=\"1\"/></ssv:Parameter>"),
        )
        .unwrap();
        let error =
            parse_args(&["--parameter-set".into(), path.display().to_string()]).unwrap_err();
        assert!(error.contains("plant.valve.no_such"), "{error}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn ten_steps_of_one_millisecond_are_exactly_a_hundredth() {
        assert_eq!(
            step_duration_s(10, 1.0 / 1000.0).to_bits(),
            0.01f64.to_bits()
        );
        assert_eq!(step_duration_s(1, 0.001), 0.001);
        assert_eq!(step_duration_s(3, 0.25), 0.75);
    }

    #[test]
    fn exchange_is_the_plant_table() {
        let io = plant_io();
        let names: Vec<&str> = io.inputs.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(
            names,
            ["valve[1].u", "valve[2].u", "valve[3].u", "valve[4].u"]
        );
        assert_eq!(io.outputs[0].0, "joint[1].angle");
        assert!(io.outputs.iter().any(|(n, _)| n == "tip.z"));
        assert!(!io.outputs.iter().any(|(n, _)| n == "muscle[1].b.pressure"));
    }

    #[test]
    fn a_command_outside_the_range_centres_every_valve_and_holds_until_a_new_session() {
        let mut arm = ArmSlave::new(PlantParameters::default()).unwrap();
        arm.initialize().unwrap();
        arm.set_input(0, 7.0).unwrap();
        arm.set_input(2, 3.0).unwrap();
        assert!(
            arm.set_input(1, 10.5)
                .unwrap_err()
                .contains("valve[2].u = 10.5 V refused")
        );
        assert_eq!(arm.status().lock().unwrap().valve_u, [5.0; 4]);
        assert!(arm.set_input(0, 8.0).is_ok());
        assert_eq!(
            arm.status().lock().unwrap().valve_u,
            [5.0; 4],
            "no command is taken"
        );
        assert!(arm.do_step(10, 0.001).is_err());
        // Before the slave went through its error state, initialize refuses too.
        assert!(arm.initialize().is_err());
        arm.safe_state();
        arm.initialize().unwrap();
        arm.set_input(0, 6.0).unwrap();
        arm.do_step(10, 0.001).unwrap();
        assert_eq!(arm.status().lock().unwrap().valve_u[0], 6.0);
    }
}

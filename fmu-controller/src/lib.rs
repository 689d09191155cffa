//! `pam_arm_controller`: PID, LMS-PID and ILC of the four joints with the built-in rehabilitation
//! trajectories (crate `pam-control`) as an FMI 2.0 Co-Simulation FMU.
//!
//! Interface (DESIGN.md): inputs `joint[i].angle` (the plant outputs they read) and
//! `external_reference[i].angle`; outputs `valve[i].u` (the plant inputs they drive),
//! `reference[i].angle`, `error[i]`, `feedforward[i]`, `trial`, `rmse[i]` (last finished trial) and the
//! LMS weights `lms[i].wp/wi/wd`; parameters from [`ControllerConfig::describe`], with `mode` and
//! `trajectory` as Enumerations and the switches as Booleans, plus the String `trajectory_file`.
//!
//! Timing: each fmi2DoStep(t, h) is one control period. It reads `joint[i].angle` as measured at t and
//! sets the outputs to the commands computed from it, which the plant uses from t + h on (one
//! communication step of computation delay, as on the real-time target).
#![forbid(unsafe_code)]

use std::path::PathBuf;
use std::sync::OnceLock;

use fmi2_export::model_description::{Causality, Variability};
use fmi2_export::{
    BoolVar, CoSimModel, Context, IntVar, Interface, InterfaceBuilder, ModelError, RealAttributes,
    RealVar, StrVar, Values,
};
use pam_control::{ArmController, ControlOutput, ControllerConfig};
use pam_kinematics::JOINTS;
use serde::{Deserialize, Serialize};

/// How a configuration parameter appears in the FMU.
#[derive(Clone, Copy, Debug)]
enum Kind {
    Real(RealVar),
    Integer(IntVar),
    Boolean(BoolVar),
    /// An Enumeration whose items are numbered from 1; the configuration counts from 0.
    Enumeration(IntVar),
}

struct Variables {
    measured: [RealVar; JOINTS],
    external_reference: [RealVar; JOINTS],
    valve_u: [RealVar; JOINTS],
    reference: [RealVar; JOINTS],
    error: [RealVar; JOINTS],
    feedforward: [RealVar; JOINTS],
    rmse: [RealVar; JOINTS],
    weights: [[RealVar; 3]; JOINTS],
    trial: IntVar,
    trajectory_file: StrVar,
    parameters: Vec<(String, Kind)>,
}

const BOOLEANS: [&str; 3] = ["ilc.robust", "pid.derivative_per_sample", "lms_enabled"];
const INTEGERS: [&str; 3] = ["ilc.lead", "ilc.max_trials", "sine.axis"];

fn declare(b: &mut InterfaceBuilder) -> Variables {
    use Causality::{Input, Output, Parameter};
    use Variability::{Continuous, Discrete, Fixed, Tunable};
    let defaults = ControllerConfig::default();
    b.enumeration(
        "Mode",
        "controller of the four joints",
        &[
            ("pid", "PID of Eq. 40 with fixed gains"),
            ("lms_pid", "LMS-adaptive PID of Eqs. 41-43 (Widrow-Hoff)"),
            (
                "ilc",
                "iterative learning control (Eq. 46, or its robust form) on top of the PID",
            ),
        ],
    );
    b.enumeration(
        "Trajectory",
        "reference of the joints",
        &[
            ("external", "external_reference[i].angle inputs"),
            ("sine", "the 0.066 Hz sine of section 3.1 on one axis"),
            (
                "rehabilitation_1",
                "Table 7, as a round trip planned by inverse kinematics",
            ),
            (
                "rehabilitation_2",
                "Table 8, circle forward then backward, planned by inverse kinematics",
            ),
            (
                "file",
                "a joint or Cartesian path read from trajectory_file",
            ),
        ],
    );
    let axes =
        |f: &mut dyn FnMut(usize) -> RealVar| -> [RealVar; JOINTS] { std::array::from_fn(f) };
    let hold = defaults.hold_angles_rad;
    let measured = axes(&mut |i| {
        b.real(
            &format!("joint[{}].angle", i + 1),
            &format!("measured angle of joint {} (connect to the plant's joint[{}].angle or sensor[{}].angle)", i + 1, i + 1, i + 1),
            Input,
            Continuous,
            Some(hold[i]),
            RealAttributes::unit("rad").display("deg"),
        )
    });
    let external_reference = axes(&mut |i| {
        b.real(
            &format!("external_reference[{}].angle", i + 1),
            &format!("reference of joint {} when trajectory = external", i + 1),
            Input,
            Continuous,
            Some(hold[i]),
            RealAttributes::unit("rad").display("deg"),
        )
    });
    let valve_u = axes(&mut |i| {
        b.real(
            &format!("valve[{}].u", i + 1),
            &format!(
                "command of the valve of axis {} (Eq. 40: u = u_w + u_PID + u_ILC, clamped)",
                i + 1
            ),
            Output,
            Discrete,
            Some(defaults.valve_centre_v),
            RealAttributes::unit("V").range(0.0, 10.0),
        )
    });
    let reference = axes(&mut |i| {
        b.real(
            &format!("reference[{}].angle", i + 1),
            &format!("reference of joint {} in use", i + 1),
            Output,
            Discrete,
            None,
            RealAttributes::unit("rad").display("deg"),
        )
    });
    let error = axes(&mut |i| {
        b.real(
            &format!("error[{}]", i + 1),
            &format!(
                "tracking error of joint {}: reference - measured (Eq. 45)",
                i + 1
            ),
            Output,
            Discrete,
            Some(0.0),
            RealAttributes::unit("rad").display("deg"),
        )
    });
    let feedforward = axes(&mut |i| {
        b.real(
            &format!("feedforward[{}]", i + 1),
            &format!("learned ILC feed-forward of axis {} at this sample", i + 1),
            Output,
            Discrete,
            Some(0.0),
            RealAttributes::unit("V"),
        )
    });
    let rmse = axes(&mut |i| {
        b.real(
            &format!("rmse[{}]", i + 1),
            &format!(
                "RMSE of joint {} over the last finished trial (0 before the first ends)",
                i + 1
            ),
            Output,
            Discrete,
            Some(0.0),
            RealAttributes::unit("rad").display("deg"),
        )
    });
    let weights = std::array::from_fn(|i| {
        ["wp", "wi", "wd"].map(|w| {
            b.real(
                &format!("lms[{}].{w}", i + 1),
                &format!("LMS-PID weight {w} of axis {} (Eq. 42; the fixed PID gain when the axis does not adapt)", i + 1),
                Output,
                Discrete,
                None,
                RealAttributes::default(),
            )
        })
    });
    let trial = b.integer(
        "trial",
        "number of the trial (period of the reference) in progress, from 1",
        Output,
        Discrete,
        Some(1),
        None,
    );
    let trajectory_file = b.string(
        "trajectory_file",
        "CSV path (absolute, or relative to the FMU's resources/ folder) when trajectory = file",
        Parameter,
        Fixed,
        Some(""),
    );
    let parameters = ControllerConfig::describe()
        .into_iter()
        .map(|info| {
            let variability = if info.structural { Fixed } else { Tunable };
            let start = defaults
                .get(&info.name)
                .expect("described parameters have values");
            let kind = match info.name.as_str() {
                "mode" => Kind::Enumeration(b.enumeration_variable(
                    "mode",
                    &info.description,
                    Parameter,
                    variability,
                    "Mode",
                    start as i32 + 1,
                )),
                "trajectory" => Kind::Enumeration(b.enumeration_variable(
                    "trajectory",
                    &info.description,
                    Parameter,
                    variability,
                    "Trajectory",
                    start as i32 + 1,
                )),
                name if BOOLEANS.iter().any(|s| name.ends_with(s)) => Kind::Boolean(b.boolean(
                    name,
                    &info.description,
                    Parameter,
                    variability,
                    Some(start != 0.0),
                )),
                name if INTEGERS.contains(&name) => Kind::Integer(b.integer(
                    name,
                    &info.description,
                    Parameter,
                    variability,
                    Some(start as i32),
                    Some((info.min as i32, info.max.min(f64::from(i32::MAX)) as i32)),
                )),
                name => Kind::Real(b.real(
                    name,
                    &info.description,
                    Parameter,
                    variability,
                    Some(start),
                    RealAttributes {
                        unit: (!info.unit.is_empty()).then_some(info.unit),
                        display_unit: (info.unit == "rad").then_some("deg"),
                        min: Some(info.min),
                        max: Some(info.max),
                        nominal: None,
                    },
                )),
            };
            (info.name, kind)
        })
        .collect();
    Variables {
        measured,
        external_reference,
        valve_u,
        reference,
        error,
        feedforward,
        rmse,
        weights,
        trial,
        trajectory_file,
        parameters,
    }
}

/// Model identifier of the controller FMU.
pub const IDENTIFIER: &str = "pam_arm_controller";

static INTERFACE: OnceLock<(Interface, Variables)> = OnceLock::new();

fn interface() -> &'static (Interface, Variables) {
    INTERFACE.get_or_init(|| {
        let mut b = InterfaceBuilder::new(
            IDENTIFIER,
            "PAM arm controller: PID, LMS-PID and ILC with rehabilitation trajectories (Chu, Lin & Chen 2022)",
            "Controller of the four joints of the PAM rehabilitation arm: PID (Eq. 40), LMS-adaptive PID (Eqs. 41-43) \
             and iterative learning control (Eqs. 44-46, P-type or robust with zero-phase Q filter and phase lead) \
             on trajectories planned by inverse kinematics (Tables 7-8). The learned feed-forward carries from trial \
             to trial inside the instance.",
        );
        b.default_experiment(0.0, 600.0, 0.01);
        // Outputs are computed in fmi2DoStep from the inputs of that step: none reads the
        // current inputs at a communication point (issue 10).
        b.outputs_depend_on_state_only();
        let vars = declare(&mut b);
        (b.build(), vars)
    })
}

fn value_of(values: &Values, kind: Kind) -> f64 {
    match kind {
        Kind::Real(v) => values.real(v),
        Kind::Integer(v) => f64::from(values.integer(v)),
        Kind::Boolean(v) => f64::from(u8::from(values.boolean(v))),
        Kind::Enumeration(v) => f64::from(values.integer(v) - 1),
    }
}

fn config_from(values: &Values, context: &Context) -> Result<ControllerConfig, ModelError> {
    let vars = &interface().1;
    let mut config = ControllerConfig::default();
    // The file first: setting trajectory = file checks that a file is named.
    let file = values.string(vars.trajectory_file);
    if !file.is_empty() {
        let path = PathBuf::from(file);
        let resolved = match (&context.resource_dir, path.is_relative()) {
            (Some(dir), true) => dir.join(path),
            _ => path,
        };
        config.trajectory_file = Some(resolved);
    }
    for (name, kind) in &vars.parameters {
        config
            .set(name, value_of(values, *kind))
            .map_err(|e| ModelError::new(e.to_string()))?;
    }
    config
        .validate()
        .map_err(|e| ModelError::new(e.to_string()))?;
    Ok(config)
}

/// The controller as an FMU model.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ControllerModel {
    controller: ArmController,
}

impl ControllerModel {
    fn write(&self, values: &mut Values, out: &ControlOutput) {
        let vars = &interface().1;
        let feedforward = self.controller.ilc_feedforward_v();
        let k = self.controller.sample_in_trial();
        for i in 0..JOINTS {
            values.set_real(vars.valve_u[i], out.valve_u[i]);
            values.set_real(vars.reference[i], out.reference_rad[i]);
            values.set_real(vars.error[i], out.error_rad[i]);
            values.set_real(
                vars.rmse[i],
                self.controller.last_trial_rmse_deg()[i].to_radians(),
            );
            values.set_real(
                vars.feedforward[i],
                feedforward.map_or(0.0, |f| f[k % f.len()][i]),
            );
            for (w, handle) in self.controller.lms_weights()[i].iter().zip(vars.weights[i]) {
                values.set_real(handle, *w);
            }
        }
        values.set_integer(
            vars.trial,
            i32::try_from(self.controller.trial()).unwrap_or(i32::MAX),
        );
    }
}

impl CoSimModel for ControllerModel {
    fn interface() -> &'static Interface {
        &interface().0
    }

    fn initialize(values: &mut Values, context: &Context) -> Result<Self, ModelError> {
        let config = config_from(values, context)?;
        let centre = config.valve_centre_v;
        let controller = ArmController::new(config).map_err(|e| ModelError::new(e.to_string()))?;
        let model = ControllerModel { controller };
        let reference = model.controller.path().at(0);
        let initial = ControlOutput {
            valve_u: [centre; JOINTS],
            reference_rad: reference,
            error_rad: [0.0; JOINTS],
        };
        model.write(values, &initial);
        Ok(model)
    }

    fn do_step(
        &mut self,
        values: &mut Values,
        _time: f64,
        _step: f64,
        _context: &Context,
    ) -> Result<(), ModelError> {
        let vars = &interface().1;
        let measured = vars.measured.map(|v| values.real(v));
        let external = vars.external_reference.map(|v| values.real(v));
        let out = self.controller.step(measured, external);
        self.write(values, &out);
        Ok(())
    }

    fn tunable_changed(&mut self, values: &Values) -> Result<(), ModelError> {
        let vars = &interface().1;
        for (name, kind) in &vars.parameters {
            let value = value_of(values, *kind);
            if self.controller.config().get(name) != Some(value) {
                self.controller
                    .set_tunable(name, value)
                    .map_err(|e| ModelError::new(e.to_string()))?;
            }
        }
        Ok(())
    }
}

fmi2_export::export_fmu!(ControllerModel);

/// The generated modelDescription.xml of this FMU.
pub fn model_description_xml() -> String {
    ControllerModel::interface().model_description().to_xml()
}

//! `pam_arm_controller`: PID, LMS-PID and ILC of the four joints with the built-in rehabilitation
//! trajectories (crate `pam-control`) as an FMI 2.0 Co-Simulation FMU.
//!
//! Interface (DESIGN.md): inputs `joint[i].angle` (the plant outputs they read) and
//! `external_reference[i].angle`; outputs `valve[i].u` (the plant inputs they drive),
//! `reference[i].angle`, `error[i]`, `feedforward[i]`, `trial`, `rmse[i]` (last finished trial) and the
//! LMS weights `lms[i].wp/wi/wd`; parameters from the typed table [`ControllerConfig::table`] (declared
//! by kind: `mode` and `trajectory` as Enumerations numbered from 1, the switches as Booleans, counts as
//! Integers, the String `trajectory_file`; each description starts with its source tag).
//!
//! Timing: each fmi2DoStep(t, h) is one control period. It reads `joint[i].angle` as measured at t and
//! sets the outputs to the commands computed from it, which the plant uses from t + h on (one
//! communication step of computation delay, as on the real-time target).
//!
//! Model Exchange (issue 17): the same binary is a discrete-time Model Exchange FMU: no continuous
//! states, no event indicators, a time event at every sample instant t₀ + k·`sample_period`; at
//! each, fmi2NewDiscreteStates does what one fmi2DoStep does (reads the measured angles at that
//! instant, sets the commands held until the next one). An importer then integrates plant and
//! controller together, the controller sampling the plant as the real-time target does.
#![forbid(unsafe_code)]

use std::path::PathBuf;
use std::sync::OnceLock;

use fmu_interface::model_description::{Causality, Variability};
use fmu_interface::parameters::{ParameterVar, declare_table, numeric_value, text_value};
use fmu_interface::{
    CoSimModel, Context, EventUpdate, IntVar, Interface, InterfaceBuilder, ModelError,
    ModelExchange, RealAttributes, RealVar, Values,
};
use pam_control::{
    ANGLE_INPUT_LIMIT_RAD, ArmController, ControlOutput, ControllerConfig, TrajectoryKind,
    usable_angle,
};
use pam_kinematics::JOINTS;
use serde::{Deserialize, Serialize};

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
    /// The table's parameters (the String `trajectory_file` first), in table order.
    parameters: Vec<(String, ParameterVar)>,
}

fn declare(b: &mut InterfaceBuilder) -> Variables {
    use Causality::{Input, Output};
    use Variability::{Continuous, Discrete};
    let defaults = ControllerConfig::default();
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
    let parameters = declare_table(b, ControllerConfig::table());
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
        // Discrete-time Model Exchange beside Co-Simulation: no states, no event indicators.
        b.model_exchange(0);
        let vars = declare(&mut b);
        (b.build(), vars)
    })
}

fn config_from(values: &Values, context: &Context) -> Result<ControllerConfig, ModelError> {
    let vars = &interface().1;
    let mut config = ControllerConfig::default();
    let refused = |e: pam_control::ConfigError| ModelError::new(e.to_string());
    // Table order puts the file first: setting trajectory = file checks that a file is named.
    for (name, var) in &vars.parameters {
        if let Some(file) = text_value(values, *var) {
            let path = PathBuf::from(file);
            let resolved = match (
                &context.resource_dir,
                path.is_relative() && !file.is_empty(),
            ) {
                (Some(dir), true) => dir.join(path),
                _ => path,
            };
            config
                .set_text(name, &resolved.to_string_lossy())
                .map_err(refused)?;
        } else if let Some(value) = numeric_value(values, *var) {
            config.set(name, value).map_err(refused)?;
        }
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
    /// Model Exchange: the time last set, s.
    time: f64,
    /// Model Exchange: the sample instants taken so far.
    samples: u64,
}

impl ControllerModel {
    fn write(&self, values: &mut Values, out: &ControlOutput) {
        let vars = &interface().1;
        let feedforward = self.controller.ilc_feedforward_v();
        let k = self.controller.sample_in_trial();
        // Once per step, not once per axis.
        let rmse_deg = self.controller.last_trial_rmse_deg();
        let weights = self.controller.lms_weights();
        for i in 0..JOINTS {
            values.set_real(vars.valve_u[i], out.valve_u[i]);
            values.set_real(vars.reference[i], out.reference_rad[i]);
            values.set_real(vars.error[i], out.error_rad[i]);
            values.set_real(vars.rmse[i], rmse_deg[i].to_radians());
            values.set_real(
                vars.feedforward[i],
                feedforward.map_or(0.0, |f| f[k % f.len()][i]),
            );
            for (w, handle) in weights[i].iter().zip(vars.weights[i]) {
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
        let model = ControllerModel {
            controller,
            time: context.start_time,
            samples: 0,
        };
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
        context: &Context,
    ) -> Result<(), ModelError> {
        self.sample(values, context);
        Ok(())
    }

    fn tunable_changed(&mut self, values: &Values) -> Result<(), ModelError> {
        let vars = &interface().1;
        for (name, var) in &vars.parameters {
            let Some(value) = numeric_value(values, *var) else {
                continue;
            };
            if self.controller.config().get(name) != Some(value) {
                self.controller
                    .set_tunable(name, value)
                    .map_err(|e| ModelError::new(e.to_string()))?;
            }
        }
        Ok(())
    }
}

impl ControllerModel {
    /// One control period: reads the measured (and external reference) angles, warns about unusable
    /// ones, computes and writes the commands (a Co-Simulation step, a Model Exchange sample).
    fn sample(&mut self, values: &mut Values, context: &Context) {
        let vars = &interface().1;
        let measured = vars.measured.map(|v| values.real(v));
        let external = vars.external_reference.map(|v| values.real(v));
        let external_in_use = self.controller.config().trajectory == TrajectoryKind::External;
        for i in 0..JOINTS {
            let inputs = [
                ("joint", measured[i], true),
                ("external_reference", external[i], external_in_use),
            ];
            for (name, value, used) in inputs {
                if used && usable_angle(value) != Some(value) {
                    let action = if value.is_finite() {
                        format!(
                            "saturated to {}{ANGLE_INPUT_LIMIT_RAD} rad",
                            if value < 0.0 { "-" } else { "" }
                        )
                    } else {
                        "ignored on this step (no control action from it)".to_owned()
                    };
                    context.log(
                        "logStatusWarning",
                        format!(
                            "{name}[{}].angle = {} rad is outside ±{ANGLE_INPUT_LIMIT_RAD} rad: {action}",
                            i + 1,
                            pam_control::short(value)
                        ),
                    );
                }
            }
        }
        let out = self.controller.step(measured, external);
        self.write(values, &out);
    }
}

impl ModelExchange for ControllerModel {
    fn set_time(&mut self, time: f64) {
        self.time = time;
    }

    fn continuous_states(&self, _x: &mut [f64]) {}

    fn set_continuous_states(&mut self, _x: &[f64]) -> Result<(), ModelError> {
        Ok(())
    }

    fn derivatives(&mut self, _values: &Values, _dx: &mut [f64]) -> Result<(), ModelError> {
        Ok(())
    }

    /// The outputs are discrete: they change only in [`ModelExchange::update_discrete_states`].
    fn outputs(&mut self, _values: &mut Values) -> Result<(), ModelError> {
        Ok(())
    }

    /// Takes the sample instants t₀ + k·T reached by now (normally the one the importer stopped at),
    /// in order; the next is the next time event.
    fn update_discrete_states(
        &mut self,
        values: &mut Values,
        context: &Context,
    ) -> Result<EventUpdate, ModelError> {
        let period = self.controller.config().sample_period_s;
        let start = context.start_time;
        let instant = |k: u64| start + k as f64 * period;
        let now = self.time.max(start);
        let tolerance = 1e-9 * now.abs().max(1.0);
        while instant(self.samples) <= now + tolerance {
            self.sample(values, context);
            self.samples += 1;
        }
        Ok(EventUpdate {
            next_event_time: Some(instant(self.samples)),
            ..EventUpdate::default()
        })
    }
}

fmi2_export::export_fmu!(ControllerModel, model_exchange);

/// The generated modelDescription.xml of this FMU.
pub fn model_description_xml() -> String {
    ControllerModel::interface().model_description().to_xml()
}

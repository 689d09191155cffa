//! The FMU interface of the PAM arm plant: one variable table, shared by `pam_arm_plant` (simulated
//! physics) and `pam_arm_rig` (the real arm over DCP), so both have identical names, causalities, units
//! and value references.
//!
//! Names follow DESIGN.md: inputs `valve[i].u`; outputs `joint[i].angle`, `joint[i].velocity`,
//! `muscle[i].a.pressure`, `muscle[i].b.pressure` (axis 1 has only `a`), `muscle[i].a.force`,
//! `muscle[i].b.force`, `sensor[i].angle`, `tip.x/y/z`; parameters from the typed table
//! [`PlantParameters::table`] (Reals, the switches `hysteresis`, `sensor_noise` and the Integer
//! `noise_seed`), declared by [`fmu_interface::parameters::declare_table`].
//!
//! [`rig`] holds the rig contract (UUID, port, time resolution, valve range, the DCP exchange list) that
//! `fmu-rig` and `rig-emulator` both read.
#![forbid(unsafe_code)]

mod exchange;
pub mod rig;

pub use exchange::StateVariables;

use std::sync::OnceLock;

use fmu_interface::model_description::{Causality, Variability};
use fmu_interface::parameters::{self as table, ParameterVar, numeric_value};
use fmu_interface::{
    CoSimModel, Context, Interface, InterfaceBuilder, ModelError, RealAttributes, RealVar, Values,
};
use pam_arm::{AXES, Plant, PlantOutputs, PlantParameters};
use serde::{Deserialize, Serialize};

/// Handles of every plant variable.
#[derive(Clone, Debug)]
pub struct PlantVariables {
    /// `valve[i].u`: valve command, V.
    pub valve_u: [RealVar; AXES],
    /// `joint[i].angle`, rad.
    pub angle: [RealVar; AXES],
    /// `joint[i].velocity`, rad/s.
    pub velocity: [RealVar; AXES],
    /// `muscle[i].a.pressure`, Pa (absolute).
    pub pressure_a: [RealVar; AXES],
    /// `muscle[i].b.pressure`, Pa; None for axis 1.
    pub pressure_b: [Option<RealVar>; AXES],
    /// `muscle[i].a.force`, N.
    pub force_a: [RealVar; AXES],
    /// `muscle[i].b.force`, N; None for axis 1.
    pub force_b: [Option<RealVar>; AXES],
    /// `sensor[i].angle`: encoder reading, rad.
    pub sensor_angle: [RealVar; AXES],
    /// `tip.x`, `tip.y`, `tip.z`, m.
    pub tip: [RealVar; 3],
    /// The parameters, by their name in [`PlantParameters::table`], in table order.
    pub parameters: Vec<(String, ParameterVar)>,
}

fn axes<T>(f: impl FnMut(usize) -> T) -> [T; AXES] {
    std::array::from_fn(f)
}

/// Declares the plant's variables in `b`, in a fixed order (the value references follow from it).
pub fn declare_plant_variables(b: &mut InterfaceBuilder) -> PlantVariables {
    use Causality::{Input, Output};
    use Variability::Continuous;
    let valve_u = axes(|i| {
        b.real(
            &format!("valve[{}].u", i + 1),
            &format!("command of the MPYE proportional valve of axis {}: 5 V closed centre, above 5 V fills muscle a (raises the joint), below fills muscle b / vents a", i + 1),
            Input,
            Continuous,
            Some(5.0),
            RealAttributes::unit("V").range(0.0, 10.0),
        )
    });
    let angle = axes(|i| {
        b.real(
            &format!("joint[{}].angle", i + 1),
            &format!("angle of joint {} (paper's axis numbering)", i + 1),
            Output,
            Continuous,
            None,
            RealAttributes::unit("rad").display("deg"),
        )
    });
    let velocity = axes(|i| {
        b.real(
            &format!("joint[{}].velocity", i + 1),
            &format!("angular velocity of joint {}", i + 1),
            Output,
            Continuous,
            None,
            RealAttributes::unit("rad/s").display("deg/s"),
        )
    });
    let pressure_a = axes(|i| {
        b.real(
            &format!("muscle[{}].a.pressure", i + 1),
            &format!(
                "absolute pressure in muscle a of axis {} (pulls toward +angle)",
                i + 1
            ),
            Output,
            Continuous,
            None,
            RealAttributes::unit("Pa").display("bar"),
        )
    });
    let pressure_b = axes(|i| {
        (i > 0).then(|| {
            b.real(
                &format!("muscle[{}].b.pressure", i + 1),
                &format!(
                    "absolute pressure in muscle b of axis {} (pulls toward -angle)",
                    i + 1
                ),
                Output,
                Continuous,
                None,
                RealAttributes::unit("Pa").display("bar"),
            )
        })
    });
    let force_a = axes(|i| {
        b.real(
            &format!("muscle[{}].a.force", i + 1),
            &format!("tension of muscle a of axis {}", i + 1),
            Output,
            Continuous,
            None,
            RealAttributes::unit("N"),
        )
    });
    let force_b = axes(|i| {
        (i > 0).then(|| {
            b.real(
                &format!("muscle[{}].b.force", i + 1),
                &format!("tension of muscle b of axis {}", i + 1),
                Output,
                Continuous,
                None,
                RealAttributes::unit("N"),
            )
        })
    });
    let sensor_angle = axes(|i| {
        b.real(
            &format!("sensor[{}].angle", i + 1),
            &format!(
                "encoder reading of joint {} (quantized, 10000 counts/rev)",
                i + 1
            ),
            Output,
            // Continuous: in Model Exchange without noise it is the quantization of the state at any
            // time (FMI 2.0: a continuous Real may change without restriction in ME).
            Continuous,
            None,
            RealAttributes::unit("rad").display("deg"),
        )
    });
    let tip = ["x", "y", "z"].map(|c| {
        b.real(
            &format!("tip.{c}"),
            &format!("{c} of the forearm tip, world frame (y forward, z up, origin at the shoulder; forward kinematics of Table 2)"),
            Output,
            Continuous,
            None,
            RealAttributes::unit("m"),
        )
    });
    let parameters = table::declare_table(b, PlantParameters::table());
    PlantVariables {
        valve_u,
        angle,
        velocity,
        pressure_a,
        pressure_b,
        force_a,
        force_b,
        sensor_angle,
        tip,
        parameters,
    }
}

/// The plant parameters from the variable values.
pub fn parameters_from(
    values: &Values,
    vars: &PlantVariables,
) -> Result<PlantParameters, ModelError> {
    let mut params = PlantParameters::default();
    for (name, var) in &vars.parameters {
        if let Some(value) = numeric_value(values, *var) {
            params
                .set(name, value)
                .map_err(|e| ModelError::new(e.to_string()))?;
        }
    }
    params
        .validate()
        .map_err(|e| ModelError::new(e.to_string()))?;
    Ok(params)
}

/// Writes the plant outputs into the variable values.
pub fn write_outputs(values: &mut Values, vars: &PlantVariables, out: &PlantOutputs) {
    for i in 0..AXES {
        values.set_real(vars.angle[i], out.joint_angle_rad[i]);
        values.set_real(vars.velocity[i], out.joint_velocity_rad_s[i]);
        values.set_real(vars.pressure_a[i], out.pressure_a_pa[i]);
        values.set_real(vars.force_a[i], out.force_a_n[i]);
        if let Some(v) = vars.pressure_b[i] {
            values.set_real(v, out.pressure_b_pa[i]);
        }
        if let Some(v) = vars.force_b[i] {
            values.set_real(v, out.force_b_n[i]);
        }
        values.set_real(vars.sensor_angle[i], out.sensor_angle_rad[i]);
    }
    for (handle, x) in vars.tip.iter().zip(out.tip_m) {
        values.set_real(*handle, x);
    }
}

/// The valve commands from the variable values.
pub fn valve_commands(values: &Values, vars: &PlantVariables) -> [f64; AXES] {
    vars.valve_u.map(|v| values.real(v))
}

/// Model identifier of the simulated plant.
pub const PLANT_IDENTIFIER: &str = "pam_arm_plant";

/// The plant's interface: the table, its variables and (Model Exchange) its state variables.
pub(crate) struct PlantInterface {
    pub interface: Interface,
    pub vars: PlantVariables,
    pub states: StateVariables,
}

static PLANT: OnceLock<PlantInterface> = OnceLock::new();

pub(crate) fn plant_interface() -> &'static PlantInterface {
    PLANT.get_or_init(|| {
        let mut b = InterfaceBuilder::new(
            PLANT_IDENTIFIER,
            "PAM rehabilitation arm (Chu, Lin & Chen 2022): 4 joints, 7 Festo PAMs, MPYE valves",
            "The 4-DOF wearable rehabilitation arm driven by pneumatic artificial muscles: Tondu-Lopez muscle force, \
             polytropic chamber pressures, ISO 6358 valve flow, coupled rigid-body dynamics with gravity, loads, \
             friction and joint limits, sensors and forward kinematics.",
        );
        b.default_experiment(0.0, 30.0, 0.01);
        // Outputs after a step are the integrated state: no direct feed-through (issue 10).
        b.outputs_depend_on_state_only();
        // Model Exchange beside Co-Simulation, one binary (issue 17); the rig stays CS only.
        b.model_exchange(pam_arm::EVENT_INDICATORS as u32);
        b.provides_directional_derivative();
        let vars = declare_plant_variables(&mut b);
        let states = exchange::declare_state_variables(&mut b, &vars);
        PlantInterface {
            interface: b.build(),
            vars,
            states,
        }
    })
}

/// The simulated plant as an FMU model (Co-Simulation, and Model Exchange in `exchange`). A
/// deserialized one (fmi2DeSerializeFMUstate) is checked against the plant's physical limits first
/// ([`Plant::check_restored`]).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(try_from = "UncheckedPlantModel")]
pub struct PlantModel {
    plant: Plant,
    /// Model Exchange: the sample instants taken so far.
    samples: u64,
}

/// A [`PlantModel`] as read, before its check.
#[derive(Deserialize)]
struct UncheckedPlantModel {
    plant: Plant,
    samples: u64,
}

impl TryFrom<UncheckedPlantModel> for PlantModel {
    type Error = pam_arm::PlantError;
    fn try_from(read: UncheckedPlantModel) -> Result<Self, Self::Error> {
        read.plant.check_restored()?;
        Ok(PlantModel {
            plant: read.plant,
            samples: read.samples,
        })
    }
}

impl CoSimModel for PlantModel {
    fn interface() -> &'static Interface {
        &plant_interface().interface
    }

    fn initialize(values: &mut Values, context: &Context) -> Result<Self, ModelError> {
        let vars = &plant_interface().vars;
        let plant = Plant::new(parameters_from(values, vars)?)
            .map_err(|e| ModelError::new(e.to_string()))?;
        write_outputs(values, vars, &plant.outputs());
        let _ = context;
        let mut model = PlantModel { plant, samples: 0 };
        exchange::write_states(&mut model, values);
        Ok(model)
    }

    fn do_step(
        &mut self,
        values: &mut Values,
        _time: f64,
        step: f64,
        _context: &Context,
    ) -> Result<(), ModelError> {
        let vars = &plant_interface().vars;
        self.plant
            .advance(valve_commands(values, vars), step)
            .map_err(|e| ModelError::new(e.to_string()))?;
        write_outputs(values, vars, &self.plant.outputs());
        Ok(())
    }

    fn tunable_changed(&mut self, values: &Values) -> Result<(), ModelError> {
        let vars = &plant_interface().vars;
        for (name, var) in &vars.parameters {
            let Some(value) = numeric_value(values, *var) else {
                continue;
            };
            if self.plant.parameters().get(name) != Some(value) {
                self.plant
                    .set_parameter(name, value)
                    .map_err(|e| ModelError::new(e.to_string()))?;
            }
        }
        Ok(())
    }
}

//! The instances of a system and the values on its connections: what an [`Algorithm`] moves.
//!
//! [`Algorithm`]: crate::algorithms::Algorithm

use model_description::BaseType;

use crate::Result;
use crate::results::InputTable;
use fmi_import::{Instance, Value};

/// Where a connected input (or a record column) takes its value from.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Source {
    /// An output: `outputs[slot]` (or `carried[slot]` for an input under Jacobi).
    Slot(usize),
    /// A column of the `--input` table.
    Table(usize),
}

#[derive(Debug, Default)]
pub(crate) struct TypedPorts {
    real: Vec<u32>,
    real_at: Vec<usize>,
    integer: Vec<u32>,
    integer_at: Vec<usize>,
    boolean: Vec<u32>,
    boolean_at: Vec<usize>,
}

impl TypedPorts {
    pub(crate) fn push(&mut self, base_type: BaseType, reference: u32, position: usize) {
        match base_type {
            BaseType::Real => {
                self.real.push(reference);
                self.real_at.push(position);
            }
            BaseType::Integer => {
                self.integer.push(reference);
                self.integer_at.push(position);
            }
            BaseType::Boolean => {
                self.boolean.push(reference);
                self.boolean_at.push(position);
            }
            BaseType::String => unreachable!("strings are filtered out before"),
        }
    }
}

/// One component: its instance, its ports and the buffers of its get/set calls.
pub(crate) struct Node {
    pub(crate) name: String,
    pub(crate) instance: Instance,
    /// Outputs: read into `outputs[slot]`.
    pub(crate) outputs: TypedPorts,
    /// Inputs: value `k` of the input buffer goes to the port; `input_sources[k]` says where from.
    pub(crate) inputs: TypedPorts,
    pub(crate) input_sources: Vec<Source>,
    pub(crate) parameters: Vec<(u32, Value)>,
    input_buffer: Vec<f64>,
    real_buffer: Vec<f64>,
    integer_buffer: Vec<i32>,
    boolean_buffer: Vec<bool>,
    /// The outputs' get buffers, sized once (the set buffers above are refilled every step).
    output_reals: Vec<f64>,
    output_integers: Vec<i32>,
    output_booleans: Vec<bool>,
}

impl Node {
    pub(crate) fn new(
        name: String,
        instance: Instance,
        outputs: TypedPorts,
        inputs: TypedPorts,
        input_sources: Vec<Source>,
        parameters: Vec<(u32, Value)>,
    ) -> Node {
        let count = input_sources.len();
        let (output_reals, output_integers, output_booleans) = (
            vec![0.0; outputs.real.len()],
            vec![0; outputs.integer.len()],
            vec![false; outputs.boolean.len()],
        );
        Node {
            name,
            instance,
            outputs,
            inputs,
            input_sources,
            parameters,
            input_buffer: vec![0.0; count],
            real_buffer: Vec::new(),
            integer_buffer: Vec::new(),
            boolean_buffer: Vec::new(),
            output_reals,
            output_integers,
            output_booleans,
        }
    }

    fn read_outputs(&mut self, slots: &mut [f64]) -> Result<()> {
        let ports = &self.outputs;
        self.instance
            .get_real(&ports.real, &mut self.output_reals)?;
        for (value, &slot) in self.output_reals.iter().zip(&ports.real_at) {
            slots[slot] = *value;
        }
        self.instance
            .get_integer(&ports.integer, &mut self.output_integers)?;
        for (value, &slot) in self.output_integers.iter().zip(&ports.integer_at) {
            slots[slot] = f64::from(*value);
        }
        self.instance
            .get_boolean(&ports.boolean, &mut self.output_booleans)?;
        for (value, &slot) in self.output_booleans.iter().zip(&ports.boolean_at) {
            slots[slot] = f64::from(u8::from(*value));
        }
        Ok(())
    }

    fn write_inputs(&mut self, slots: &[f64], table: Option<&InputTable>, time: f64) -> Result<()> {
        if self.input_sources.is_empty() {
            return Ok(());
        }
        for (value, source) in self.input_buffer.iter_mut().zip(&self.input_sources) {
            *value = match *source {
                Source::Slot(slot) => slots[slot],
                Source::Table(column) => table.map(|t| t.value(column, time, true)).unwrap_or(0.0),
            };
        }
        let ports = &self.inputs;
        self.real_buffer.clear();
        self.real_buffer
            .extend(ports.real_at.iter().map(|&k| self.input_buffer[k]));
        self.instance.set_real(&ports.real, &self.real_buffer)?;
        self.integer_buffer.clear();
        self.integer_buffer.extend(
            ports
                .integer_at
                .iter()
                .map(|&k| self.input_buffer[k] as i32),
        );
        self.instance
            .set_integer(&ports.integer, &self.integer_buffer)?;
        self.boolean_buffer.clear();
        self.boolean_buffer.extend(
            ports
                .boolean_at
                .iter()
                .map(|&k| self.input_buffer[k] != 0.0),
        );
        Ok(self
            .instance
            .set_boolean(&ports.boolean, &self.boolean_buffer)?)
    }
}

/// Which buffer a component's connected inputs are set from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Carried {
    /// The outputs as they are now (Gauss-Seidel: a producer stepped before is already new).
    Outputs,
    /// The values carried over from the previous step ([`Network::carry_outputs`]; Jacobi).
    Previous,
}

/// The components of a running system and the values on its connections. An [`Algorithm`]
/// drives it through these operations, component by component, by index.
///
/// [`Algorithm`]: crate::algorithms::Algorithm
pub struct Network {
    pub(crate) nodes: Vec<Node>,
    pub(crate) order: Vec<usize>,
    /// Every numeric output, as after the last step (or initialisation).
    pub(crate) outputs: Vec<f64>,
    /// The values the connections carry into the next step under [`Carried::Previous`].
    pub(crate) carried: Vec<f64>,
    pub(crate) table: Option<InputTable>,
    pub(crate) start: f64,
    /// The first component that ended the simulation in this step (its name, its last time).
    pub(crate) ended: Option<(String, f64)>,
}

impl std::fmt::Debug for Network {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Network")
            .field(
                "components",
                &self.nodes.iter().map(|n| &n.name).collect::<Vec<_>>(),
            )
            .field("order", &self.order)
            .finish()
    }
}

impl Network {
    /// The number of components.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The components' indices in the order the algorithm chose (SSD order for Jacobi).
    pub fn order(&self) -> &[usize] {
        &self.order
    }

    /// The component's name.
    pub fn name(&self, component: usize) -> &str {
        &self.nodes[component].name
    }

    /// fmi2SetupExperiment(start), the parameters, fmi2EnterInitializationMode.
    pub fn enter_initialization(&mut self, component: usize) -> Result<()> {
        let start = self.start;
        let node = &mut self.nodes[component];
        node.instance.setup_experiment(None, start, None)?;
        for (reference, value) in &node.parameters {
            node.instance.set_value(*reference, value)?;
        }
        Ok(node.instance.enter_initialization_mode()?)
    }

    pub fn exit_initialization(&mut self, component: usize) -> Result<()> {
        Ok(self.nodes[component].instance.exit_initialization_mode()?)
    }

    /// Sets the component's connected inputs (and those fed by the input table at `time`).
    pub fn set_inputs(&mut self, component: usize, from: Carried, time: f64) -> Result<()> {
        let slots = match from {
            Carried::Outputs => &self.outputs,
            Carried::Previous => &self.carried,
        };
        self.nodes[component].write_inputs(slots, self.table.as_ref(), time)
    }

    /// fmi2DoStep(time, step, noSetFMUStatePriorToCurrentPoint = true). A component that ends
    /// the simulation (fmi2Terminated) has done its step: it is noted in [`Network::ended`] and
    /// the step goes on for the others, so the row after it holds every component's values.
    pub fn do_step(&mut self, component: usize, time: f64, step: f64) -> Result<()> {
        match self.nodes[component].instance.do_step(time, step, true) {
            Err(fmi_import::Error::Terminated { instance, time }) => {
                self.ended.get_or_insert((instance, time));
                Ok(())
            }
            other => Ok(other?),
        }
    }

    /// The component that ended the simulation in the last step, with its time (taken: once).
    pub fn ended(&mut self) -> Option<(String, f64)> {
        self.ended.take()
    }

    /// Reads the component's outputs into the output buffer.
    pub fn get_outputs(&mut self, component: usize) -> Result<()> {
        self.nodes[component].read_outputs(&mut self.outputs)
    }

    /// The connections now carry the current outputs.
    pub fn carry_outputs(&mut self) {
        self.carried.copy_from_slice(&self.outputs);
    }

    /// The connections carry 0 (FMPy's start).
    pub fn carry_zeros(&mut self) {
        self.carried.iter_mut().for_each(|v| *v = 0.0);
    }

    /// Every output buffer and carried value back to 0 (before a new initialisation).
    pub(crate) fn clear(&mut self) {
        self.outputs.iter_mut().for_each(|v| *v = 0.0);
        self.carry_zeros();
    }
}

//! The instances of a system and the values on its connections: what an [`Algorithm`] moves.
//!
//! [`Algorithm`]: crate::algorithms::Algorithm

use crate::Result;
use crate::results::InputTable;
use fmi_import::{Access, Component, Element, Value};

/// Where a connected input (or a record column) takes its value from.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Source {
    /// An output: `outputs[slot]` (or `carried[slot]` for an input under Jacobi).
    Slot(usize),
    /// A column of the `--input` table.
    Table(usize),
}

/// A parameter value to set before initialisation.
#[derive(Debug, Clone)]
pub(crate) enum Setting {
    /// A scalar variable: its value reference and value.
    Scalar(u32, Value),
    /// A whole array (an FMI 3.0 variable with dimensions): its type, value reference, values.
    Array(Access, u32, Vec<f64>),
    /// An integer past FMI 2.0's Integer range (FMI 3.0 Int64, UInt64, UInt32).
    Wide(u32, i128),
}

/// The ports of one type of a component: the value references (an array once), the slot (or
/// input-buffer position) of every value, and the buffer of the get/set call.
#[derive(Debug)]
struct Group {
    access: Access,
    references: Vec<u32>,
    positions: Vec<usize>,
    values: Vec<f64>,
}

/// A component's outputs (or inputs), grouped by type: one get (set) call per type and step.
#[derive(Debug, Default)]
pub(crate) struct TypedPorts {
    groups: Vec<Group>,
}

impl TypedPorts {
    /// Adds the port of `element` at `position`. An array's elements come in order, the first
    /// (index 0) brings the value reference.
    pub(crate) fn push(&mut self, element: Element, position: usize) {
        let group = match self.groups.iter().position(|g| g.access == element.access) {
            Some(index) => &mut self.groups[index],
            None => {
                self.groups.push(Group {
                    access: element.access,
                    references: Vec::new(),
                    positions: Vec::new(),
                    values: Vec::new(),
                });
                self.groups.last_mut().expect("just pushed")
            }
        };
        if element.index == 0 {
            group.references.push(element.value_reference);
        }
        group.positions.push(position);
        group.values.push(0.0);
    }
}

/// One component: its instance, its ports and the buffers of its get/set calls.
pub(crate) struct Node {
    pub(crate) name: String,
    pub(crate) instance: Box<dyn Component>,
    /// Outputs: read into `outputs[slot]`.
    pub(crate) outputs: TypedPorts,
    /// Inputs: value `k` of the input buffer goes to the port; `input_sources[k]` says where from.
    pub(crate) inputs: TypedPorts,
    pub(crate) input_sources: Vec<Source>,
    pub(crate) parameters: Vec<Setting>,
    input_buffer: Vec<f64>,
}

impl Node {
    pub(crate) fn new(
        name: String,
        instance: Box<dyn Component>,
        outputs: TypedPorts,
        inputs: TypedPorts,
        input_sources: Vec<Source>,
        parameters: Vec<Setting>,
    ) -> Node {
        let count = input_sources.len();
        Node {
            name,
            instance,
            outputs,
            inputs,
            input_sources,
            parameters,
            input_buffer: vec![0.0; count],
        }
    }

    fn read_outputs(&mut self, slots: &mut [f64]) -> Result<()> {
        for group in &mut self.outputs.groups {
            self.instance
                .get_numbers(group.access, &group.references, &mut group.values)?;
            for (value, &slot) in group.values.iter().zip(&group.positions) {
                slots[slot] = *value;
            }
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
        for group in &mut self.inputs.groups {
            for (value, &k) in group.values.iter_mut().zip(&group.positions) {
                *value = self.input_buffer[k];
            }
            self.instance
                .set_numbers(group.access, &group.references, &group.values)?;
        }
        Ok(())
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
        for setting in &node.parameters {
            match setting {
                Setting::Scalar(reference, value) => node.instance.set_value(*reference, value)?,
                Setting::Array(access, reference, values) => {
                    node.instance.set_numbers(*access, &[*reference], values)?
                }
                Setting::Wide(reference, value) => {
                    node.instance.set_wide_integer(*reference, *value)?
                }
            }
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

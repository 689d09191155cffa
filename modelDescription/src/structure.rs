//! ModelStructure by the rules of the FMI 2.0 standard, section 2.2.8.

use crate::{
    Causality, Initial, ModelDescription, ModelStructure, ScalarVariable, Unknown, Variability,
    VariableType,
};

/// The default of `initial` for a causality/variability pair (FMI 2.0, table in section 2.2.7).
/// `None` where `initial` is not allowed (inputs, the independent variable).
pub fn default_initial(causality: Causality, variability: Variability) -> Option<Initial> {
    use Causality as C;
    use Variability as V;
    match (causality, variability) {
        (C::Input, _) | (C::Independent, _) => None,
        (C::Parameter, _) => Some(Initial::Exact),
        (C::CalculatedParameter, _) => Some(Initial::Calculated),
        (C::Output | C::Local, V::Constant) => Some(Initial::Exact),
        (C::Output | C::Local, _) => Some(Initial::Calculated),
    }
}

/// The `initial` in force for a variable: the declared one or the default.
pub(crate) fn effective_initial(v: &ScalarVariable) -> Option<Initial> {
    v.initial
        .or_else(|| default_initial(v.causality, v.variability))
}

/// What the outputs of a Co-Simulation model depend on, as its variable table declares it
/// (FMI 2.0, section 2.2.8: the `dependencies` of `Outputs` and `InitialUnknowns`).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum OutputDependencies {
    /// Not declared: `dependencies` absent, which the standard reads as "depends on every
    /// known", inputs included, so that every importer sees direct feed-through.
    #[default]
    Undeclared,
    /// At a communication point each output depends on the state only, except the outputs
    /// named here, which also depend on the current values of the inputs named with them
    /// (direct feed-through). Outputs list those inputs (`dependencies=""` for the others);
    /// InitialUnknowns list every parameter and those inputs.
    StateOnly {
        /// Output name → names of the inputs it reads directly.
        feedthrough: Vec<(String, Vec<String>)>,
    },
}

impl OutputDependencies {
    /// Every output depends on the state only.
    pub fn state_only() -> OutputDependencies {
        OutputDependencies::StateOnly {
            feedthrough: Vec::new(),
        }
    }
}

impl ModelStructure {
    /// [`ModelStructure::from_variables`], with the `dependencies` the model declares.
    ///
    /// Panics when a feed-through names an output or input that is not in `variables` (a
    /// mistake in the model's own table).
    pub fn from_variables_with(
        variables: &[ScalarVariable],
        declared: &OutputDependencies,
    ) -> ModelStructure {
        let mut structure = ModelStructure::from_variables(variables);
        let OutputDependencies::StateOnly { feedthrough } = declared else {
            return structure;
        };
        let index_of = |name: &str, causality: Causality| {
            variables
                .iter()
                .position(|v| v.name == name && v.causality == causality)
                .map(|i| i as u32 + 1)
                .unwrap_or_else(|| panic!("feed-through names {name}, which is no {causality:?}"))
        };
        let direct = |unknown: &Unknown| -> Vec<u32> {
            let name = &variables[unknown.index as usize - 1].name;
            let mut inputs: Vec<u32> = feedthrough
                .iter()
                .filter(|(output, _)| output == name)
                .flat_map(|(_, inputs)| inputs.iter().map(|i| index_of(i, Causality::Input)))
                .collect();
            inputs.sort_unstable();
            inputs.dedup();
            inputs
        };
        for (output, _) in feedthrough {
            index_of(output, Causality::Output);
        }
        for unknown in &mut structure.outputs {
            unknown.dependencies = Some(direct(unknown));
        }
        // In Initialization Mode the knowns are the parameters and the inputs: an initial
        // unknown depends on the parameters (all of them, as far as this table knows) and on
        // its feed-through inputs, never on the other inputs.
        let parameters: Vec<u32> = variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Parameter)
            .map(|(i, _)| i as u32 + 1)
            .collect();
        for unknown in &mut structure.initial_unknowns {
            let mut on: Vec<u32> = parameters
                .iter()
                .copied()
                .filter(|&p| p != unknown.index)
                .chain(direct(unknown))
                .collect();
            on.sort_unstable();
            unknown.dependencies = Some(on);
        }
        structure
    }

    /// [`ModelStructure::from_variables_with`] for an FMU that offers Model Exchange too
    /// (`model_exchange`), where the continuous states are knowns (FMI 2.0 section 2.2.8): with
    /// declared dependencies, each output also lists every continuous state (the variables a
    /// `derivative` attribute names; never an input it does not read), and each state derivative
    /// among the InitialUnknowns also lists every input (a derivative may read the inputs: a valve
    /// command sets the spool's rate). Without Model Exchange, or without declared dependencies,
    /// it is `from_variables_with`.
    pub fn for_variables(
        variables: &[ScalarVariable],
        declared: &OutputDependencies,
        model_exchange: bool,
    ) -> ModelStructure {
        let mut structure = ModelStructure::from_variables_with(variables, declared);
        if !model_exchange || *declared == OutputDependencies::Undeclared {
            return structure;
        }
        let mut states: Vec<u32> = (variables.iter())
            .filter_map(|v| match &v.value {
                VariableType::Real(r) => r.derivative,
                _ => None,
            })
            .collect();
        states.sort_unstable();
        states.dedup();
        let inputs: Vec<u32> = (variables.iter().enumerate())
            .filter(|(_, v)| v.causality == Causality::Input)
            .map(|(i, _)| one_based(i))
            .collect();
        let derivatives: Vec<u32> = structure.derivatives.iter().map(|u| u.index).collect();
        let extend = |unknown: &mut Unknown, more: &[u32]| {
            let on = unknown.dependencies.get_or_insert_with(Vec::new);
            on.extend_from_slice(more);
            on.sort_unstable();
            on.dedup();
        };
        for unknown in &mut structure.outputs {
            extend(unknown, &states);
        }
        for unknown in &mut structure.initial_unknowns {
            if derivatives.contains(&unknown.index) {
                extend(unknown, &inputs);
            }
        }
        structure
    }

    /// Computes Outputs, Derivatives and InitialUnknowns from the variables.
    ///
    /// Outputs: every variable with causality "output", in the order of ModelVariables.
    /// Derivatives: every Real variable with a `derivative` attribute (a state derivative), in
    /// the order of ModelVariables; empty for a Co-Simulation model that declares none.
    /// InitialUnknowns: by the rule of FMI 2.0 section 2.2.8 (see [`initial_unknown_indices`]).
    /// Dependencies are left absent, which the standard reads as "may depend on all knowns"
    /// (inputs included); a model that knows better declares it with
    /// [`ModelStructure::from_variables_with`].
    pub fn from_variables(variables: &[ScalarVariable]) -> ModelStructure {
        let unknown = |index: u32| Unknown {
            index,
            dependencies: None,
        };
        let outputs = (variables.iter().enumerate())
            .filter(|(_, v)| v.causality == Causality::Output)
            .map(|(i, _)| unknown(one_based(i)))
            .collect();
        let derivatives: Vec<Unknown> = (variables.iter().enumerate())
            .filter(|(_, v)| matches!(&v.value, VariableType::Real(r) if r.derivative.is_some()))
            .map(|(i, _)| unknown(one_based(i)))
            .collect();
        let initial_unknowns = initial_unknown_indices(variables, &derivatives)
            .into_iter()
            .map(unknown)
            .collect();
        ModelStructure {
            outputs,
            derivatives,
            initial_unknowns,
        }
    }
}

fn one_based(i: usize) -> u32 {
    u32::try_from(i + 1).expect("fewer than 2^32 variables")
}

/// The indices (1-based, ascending, no duplicates) that InitialUnknowns must list, by the rule of
/// FMI 2.0 section 2.2.8, given the `<Derivatives>` the description declares:
///
/// 1. the variables with causality "output" and initial "approx" or "calculated",
/// 2. the variables with causality "calculatedParameter",
/// 3. the continuous-time states and the state derivatives (those of `<Derivatives>` and the
///    variables their `derivative` attribute names) with initial "approx" or "calculated".
///
/// (3) applies whenever `<Derivatives>` is present: always for a Model Exchange FMU, which must
/// list every state derivative there; a Co-Simulation FMU without `<Derivatives>` has none.
/// Indices of `derivatives` outside the variables, and `derivative` attributes out of range, are
/// skipped here (the validator reports them).
pub fn initial_unknown_indices(variables: &[ScalarVariable], derivatives: &[Unknown]) -> Vec<u32> {
    let calculated = |v: &ScalarVariable| {
        matches!(
            effective_initial(v),
            Some(Initial::Approx | Initial::Calculated)
        )
    };
    let variable = |index: u32| {
        (index as usize)
            .checked_sub(1)
            .and_then(|i| variables.get(i))
    };
    let mut indices: Vec<u32> = (variables.iter().enumerate())
        .filter(|(_, v)| {
            (v.causality == Causality::Output && calculated(v))
                || v.causality == Causality::CalculatedParameter
        })
        .map(|(i, _)| one_based(i))
        .collect();
    for d in derivatives {
        let Some(derivative) = variable(d.index) else {
            continue;
        };
        if calculated(derivative) {
            indices.push(d.index);
        }
        if let VariableType::Real(r) = &derivative.value
            && let Some(state) = r.derivative
            && variable(state).is_some_and(calculated)
        {
            indices.push(state);
        }
    }
    indices.sort_unstable();
    indices.dedup();
    indices
}

impl ModelDescription {
    /// Recomputes the ModelStructure from the variables (see [`ModelStructure::from_variables`]).
    pub fn compute_model_structure(&mut self) {
        self.model_structure = ModelStructure::from_variables(&self.model_variables);
    }

    /// Declares the `dependencies` of the state derivative at `index` (1-based, one of
    /// `<Derivatives>`): the 1-based indices of the knowns it reads (FMI 2.0 section 2.2.8: in Model
    /// Exchange the continuous states and the inputs). Call after the structure is computed; the
    /// description's validation then checks the list names only knowns. Panics when `index` is not
    /// a state derivative of the structure (a mistake in the model's own table).
    pub fn declare_derivative_dependencies(&mut self, index: u32, mut on: Vec<u32>) {
        on.sort_unstable();
        on.dedup();
        let derivative = (self.model_structure.derivatives.iter_mut())
            .find(|u| u.index == index)
            .unwrap_or_else(|| panic!("index {index} is not a state derivative of <Derivatives>"));
        derivative.dependencies = Some(on);
    }

    /// Recomputes the ModelStructure with declared dependencies (see
    /// [`ModelStructure::from_variables_with`]).
    /// With `<ModelExchange>` the states are knowns too ([`ModelStructure::for_variables`]).
    pub fn compute_model_structure_with(&mut self, declared: &OutputDependencies) {
        self.model_structure = ModelStructure::for_variables(
            &self.model_variables,
            declared,
            self.model_exchange.is_some(),
        );
    }
}

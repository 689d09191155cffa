//! ModelStructure by the rules of the FMI 2.0 standard, section 2.2.8.

use crate::{
    Causality, Initial, ModelDescription, ModelStructure, ScalarVariable, Unknown, Variability,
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
    /// [`ModelStructure::from_variables`], with the `dependencies` the model declares
    /// (Co-Simulation only; see [`ModelStructure::for_variables`]).
    ///
    /// Panics when a feed-through names an output or input that is not in `variables` (a
    /// mistake in the model's own table).
    pub fn from_variables_with(
        variables: &[ScalarVariable],
        declared: &OutputDependencies,
    ) -> ModelStructure {
        ModelStructure::for_variables(variables, declared, false)
    }

    /// The ModelStructure of an FMU whose variables are `variables`, with the `dependencies` the
    /// model declares, for a Co-Simulation FMU (`model_exchange` false) or one that also (or only)
    /// offers Model Exchange (FMI 2.0, section 2.2.8):
    /// * Outputs: every output, in table order. With declared dependencies they list the inputs
    ///   they read directly; with Model Exchange, where the continuous states are knowns too, they
    ///   also list every continuous state (the variables that a `derivative` attribute names).
    /// * Derivatives: every Real with a `derivative` attribute, in table order: the order of the
    ///   state vector of fmi2GetContinuousStates and fmi2GetDerivatives.
    /// * InitialUnknowns: the outputs with initial "approx" or "calculated", the calculated
    ///   parameters and, with Model Exchange, the continuous states and state derivatives with
    ///   initial "approx" or "calculated", sorted by index. With declared dependencies an initial
    ///   unknown depends on every parameter and its feed-through inputs; a state derivative on
    ///   every parameter and every input (a derivative may read the inputs: a valve command sets
    ///   the spool's rate).
    ///
    /// Panics when a feed-through names an output or input that is not in `variables` (a
    /// mistake in the model's own table).
    pub fn for_variables(
        variables: &[ScalarVariable],
        declared: &OutputDependencies,
        model_exchange: bool,
    ) -> ModelStructure {
        let mut structure = ModelStructure::from_variables_for(variables, model_exchange);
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
        let states = if model_exchange {
            state_indices(variables)
        } else {
            Vec::new()
        };
        for unknown in &mut structure.outputs {
            let mut on: Vec<u32> = direct(unknown)
                .into_iter()
                .chain(states.iter().copied())
                .collect();
            on.sort_unstable();
            on.dedup();
            unknown.dependencies = Some(on);
        }
        // In Initialization Mode the knowns are the parameters and the inputs: an initial
        // unknown depends on the parameters (all of them, as far as this table knows) and on
        // its feed-through inputs, never on the other inputs; a state derivative on all inputs.
        let parameters: Vec<u32> = indices(variables, |v| v.causality == Causality::Parameter);
        let inputs: Vec<u32> = indices(variables, |v| v.causality == Causality::Input);
        let derivatives: Vec<u32> = structure.derivatives.iter().map(|u| u.index).collect();
        for unknown in &mut structure.initial_unknowns {
            let all_inputs = if derivatives.contains(&unknown.index) {
                inputs.clone()
            } else {
                Vec::new()
            };
            let mut on: Vec<u32> = parameters
                .iter()
                .copied()
                .filter(|&p| p != unknown.index)
                .chain(direct(unknown))
                .chain(all_inputs)
                .collect();
            on.sort_unstable();
            on.dedup();
            unknown.dependencies = Some(on);
        }
        structure
    }

    /// Computes Outputs and InitialUnknowns from the variables, for a Co-Simulation FMU.
    ///
    /// Outputs: every variable with causality "output", in the order of ModelVariables.
    /// InitialUnknowns (Co-Simulation): the outputs with initial "approx" or "calculated", and
    /// every calculated parameter, sorted by index. Dependencies are left absent, which the
    /// standard reads as "may depend on all knowns" (inputs included); a model that knows better
    /// declares it with [`ModelStructure::from_variables_with`].
    pub fn from_variables(variables: &[ScalarVariable]) -> ModelStructure {
        ModelStructure::from_variables_for(variables, false)
    }

    /// [`ModelStructure::from_variables`] for an FMU with Model Exchange (`model_exchange`) or
    /// without: with it the continuous states and state derivatives with initial "approx" or
    /// "calculated" are InitialUnknowns too (FMI 2.0, section 2.2.8). Derivatives list every Real
    /// with a `derivative` attribute, in table order, either way.
    pub fn from_variables_for(
        variables: &[ScalarVariable],
        model_exchange: bool,
    ) -> ModelStructure {
        let index = |i: usize| u32::try_from(i + 1).expect("fewer than 2^32 variables");
        let unknown = |i: usize| Unknown {
            index: index(i),
            dependencies: None,
        };
        let outputs = variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
            .map(|(i, _)| unknown(i))
            .collect();
        let derivatives: Vec<Unknown> = variables
            .iter()
            .enumerate()
            .filter(|(_, v)| derivative_of(v).is_some())
            .map(|(i, _)| unknown(i))
            .collect();
        let states = state_indices(variables);
        let not_exact = |v: &ScalarVariable| {
            matches!(
                effective_initial(v),
                Some(Initial::Approx | Initial::Calculated)
            )
        };
        let initial_unknowns = variables
            .iter()
            .enumerate()
            .filter(|&(i, v)| {
                (v.causality == Causality::Output && not_exact(v))
                    || v.causality == Causality::CalculatedParameter
                    || (model_exchange
                        && not_exact(v)
                        && (derivative_of(v).is_some() || states.contains(&index(i))))
            })
            .map(|(i, _)| unknown(i))
            .collect();
        ModelStructure {
            outputs,
            derivatives,
            initial_unknowns,
        }
    }
}

/// The 1-based index of the state whose derivative `v` is (its `derivative` attribute).
fn derivative_of(v: &ScalarVariable) -> Option<u32> {
    match &v.value {
        crate::VariableType::Real(r) => r.derivative,
        _ => None,
    }
}

/// The 1-based indices of the continuous states: the variables that a `derivative` attribute names,
/// sorted.
pub(crate) fn state_indices(variables: &[ScalarVariable]) -> Vec<u32> {
    let mut states: Vec<u32> = variables.iter().filter_map(derivative_of).collect();
    states.sort_unstable();
    states.dedup();
    states
}

/// The 1-based indices of the variables that satisfy `keep`.
fn indices(variables: &[ScalarVariable], keep: impl Fn(&ScalarVariable) -> bool) -> Vec<u32> {
    variables
        .iter()
        .enumerate()
        .filter(|(_, v)| keep(v))
        .map(|(i, _)| i as u32 + 1)
        .collect()
}

impl ModelDescription {
    /// Recomputes the ModelStructure from the variables (see [`ModelStructure::from_variables`]).
    pub fn compute_model_structure(&mut self) {
        self.model_structure = ModelStructure::from_variables_for(
            &self.model_variables,
            self.model_exchange.is_some(),
        );
    }

    /// Recomputes the ModelStructure with declared dependencies (see
    /// [`ModelStructure::from_variables_with`]).
    pub fn compute_model_structure_with(&mut self, declared: &OutputDependencies) {
        self.model_structure = ModelStructure::for_variables(
            &self.model_variables,
            declared,
            self.model_exchange.is_some(),
        );
    }
}

//! ModelStructure by FMI 2.0 section 2.2.8: the lists, their indices and their dependencies.
//!
//! Errors: an index or a dependency outside the variables (the importer would read past its
//! table), and, with the severity the caller gives for Model Exchange, a `<Derivatives>` the
//! importer cannot map onto the continuous states (an entry that is no Real state derivative, a
//! state derivative missing from the list: fmi2GetDerivatives would be called with the wrong
//! number of states). Warnings: Outputs and InitialUnknowns that differ from the standard's
//! lists, and dependencies on variables that are no knowns.

use std::collections::HashSet;

use crate::problem::{Findings, Severity};
use crate::structure::{effective_initial, initial_unknown_indices};
use crate::{Causality, Initial, ModelDescription, ScalarVariable, Unknown, VariableType};

const S228: &str = "FMI 2.0 section 2.2.8";

pub(crate) fn check(md: &ModelDescription, me: Severity, f: &mut Findings) {
    let structure = &md.model_structure;
    let variables = &md.model_variables;
    let count = variables.len();
    let lists = [
        ("Outputs", &structure.outputs),
        ("Derivatives", &structure.derivatives),
        ("InitialUnknowns", &structure.initial_unknowns),
    ];
    for (list, unknowns) in lists {
        for u in unknowns
            .iter()
            .filter(|u| variable(variables, u.index).is_none())
        {
            f.error(
                S228,
                format!("ModelStructure/{list}"),
                format!("index {} is outside 1..={count}", u.index),
            );
        }
    }
    let states = check_derivatives(md, me, f);
    let listed = |u: &[Unknown]| u.iter().map(|x| x.index).collect::<Vec<_>>();
    let outputs: Vec<u32> = (variables.iter().enumerate())
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| i as u32 + 1)
        .collect();
    if listed(&structure.outputs) != outputs {
        f.warn(
            S228,
            "ModelStructure/Outputs",
            format!(
                "lists {:?}, expected {outputs:?} (the variables with causality output, in order)",
                listed(&structure.outputs)
            ),
        );
    }
    let expected = initial_unknown_indices(variables, &structure.derivatives);
    if listed(&structure.initial_unknowns) != expected {
        f.warn(
            S228,
            "ModelStructure/InitialUnknowns",
            format!(
                "lists {:?}, expected {expected:?}",
                listed(&structure.initial_unknowns)
            ),
        );
    }
    check_dependencies(md, &states, f);
}

fn variable(variables: &[ScalarVariable], index: u32) -> Option<&ScalarVariable> {
    (index as usize)
        .checked_sub(1)
        .and_then(|i| variables.get(i))
}

/// The entries of `<Derivatives>` and, for a Model Exchange FMU, that every state derivative is
/// one; returns the states (the indices the `derivative` attributes of the entries name).
fn check_derivatives(md: &ModelDescription, me: Severity, f: &mut Findings) -> HashSet<u32> {
    let variables = &md.model_variables;
    let at = "ModelStructure/Derivatives";
    let mut states = HashSet::new();
    for d in &md.model_structure.derivatives {
        let Some(v) = variable(variables, d.index) else {
            continue;
        };
        let VariableType::Real(r) = &v.value else {
            let message = format!("index {} (\"{}\") is not a Real variable", d.index, v.name);
            f.add(me, S228, at, message);
            continue;
        };
        let Some(state) = r.derivative else {
            let message = format!(
                "index {} (\"{}\") is no state derivative: it has no derivative attribute",
                d.index, v.name
            );
            f.add(me, S228, at, message);
            continue;
        };
        // An index out of range is reported with the variable (section 2.2.7).
        let Some(s) = variable(variables, state) else {
            continue;
        };
        if !matches!(s.value, VariableType::Real(_)) {
            let message = format!(
                "index {} (\"{}\") is the derivative of \"{}\", which is not a Real variable",
                d.index, v.name, s.name
            );
            f.add(me, S228, at, message);
        }
        states.insert(state);
    }
    if md.model_exchange.is_some() {
        let listed: HashSet<u32> = (md.model_structure.derivatives.iter())
            .map(|u| u.index)
            .collect();
        for (i, v) in variables.iter().enumerate() {
            let index = i as u32 + 1;
            let derivative = matches!(&v.value, VariableType::Real(r) if r.derivative.is_some());
            // A warning whatever the mode: a `derivative` attribute need not mark a state
            // derivative, and the importer integrates the states `<Derivatives>` lists.
            if derivative && !listed.contains(&index) {
                f.warn(
                    S228,
                    at,
                    format!(
                        "misses {index} (\"{}\"), which has a derivative attribute: a Model \
                         Exchange FMU lists every state derivative",
                        v.name
                    ),
                );
            }
        }
    }
    states
}

/// Dependencies name knowns (FMI 2.0, section 2.2.8): of an output or a derivative, the inputs,
/// the continuous states and the independent variable; of an initial unknown, the inputs, the
/// variables with initial "exact" and the independent variable.
///
/// Accepted beyond the letter of the standard: an output or a derivative that depends on a
/// parameter. A parameter does not change in Continuous-Time Mode (a tunable one changes only
/// where an input would), so the dependency misleads no importer about the structure, and the
/// Modelica Association's own Reference FMUs declare one (BouncingBall: `der(v)` on `g`, with
/// `dependenciesKind="constant"`); FMPy and the FMU Compliance Checker accept it too, and FMI
/// 3.0 (section 2.4.8) names the parameters among the knowns of outputs and derivatives.
fn check_dependencies(md: &ModelDescription, states: &HashSet<u32>, f: &mut Findings) {
    let structure = &md.model_structure;
    let count = md.model_variables.len() as u32;
    let lists = [
        ("Outputs", &structure.outputs),
        ("Derivatives", &structure.derivatives),
        ("InitialUnknowns", &structure.initial_unknowns),
    ];
    for (list, unknowns) in lists {
        let at = format!("ModelStructure/{list}");
        for unknown in unknowns {
            let on = unknown.dependencies.as_deref().unwrap_or_default();
            if on.windows(2).any(|w| w[0] >= w[1]) {
                f.warn(
                    S228,
                    &at,
                    format!(
                        "unknown {}: dependencies {on:?} are not in ascending order",
                        unknown.index
                    ),
                );
            }
            for &d in on {
                let Some(known) = variable(&md.model_variables, d) else {
                    f.error(
                        S228,
                        &at,
                        format!(
                            "unknown {}: dependency index {d} is outside 1..={count}",
                            unknown.index
                        ),
                    );
                    continue;
                };
                let common = matches!(known.causality, Causality::Input | Causality::Independent);
                let allowed = match list {
                    "InitialUnknowns" => common || effective_initial(known) == Some(Initial::Exact),
                    _ => common || states.contains(&d) || known.causality == Causality::Parameter,
                };
                // A state that is an output may name itself: the output is the state.
                let itself =
                    d == unknown.index && (list == "InitialUnknowns" || !states.contains(&d));
                if !allowed || itself {
                    f.warn(
                        S228,
                        &at,
                        format!(
                            "unknown {} depends on {d} (\"{}\"), which is not a known it may depend on",
                            unknown.index, known.name
                        ),
                    );
                }
            }
        }
    }
}

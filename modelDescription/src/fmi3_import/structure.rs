//! ModelStructure by FMI 3.0 section 2.4.8: Output, ContinuousStateDerivative, ClockedState,
//! InitialUnknown and EventIndicator, their value references and dependencies.
//!
//! Errors: a value reference no variable has, and (with the severity given for Model Exchange)
//! a ContinuousStateDerivative or EventIndicator the importer cannot map onto the C API (no
//! continuous float, no `derivative` attribute). Warnings: lists that differ from the standard's,
//! dependencies on variables that are no knowns, `dependenciesKind` out of shape.

use std::collections::{HashMap, HashSet};

use fmi_schema::fmi3::{
    Causality, DependenciesKind, Fmi3Unknown, Initial, Variability, VariableDependency,
};

use super::checks::effective_initial;
use super::{Fmi3Description, Variable};
use crate::problem::{Findings, Severity};

const S248: &str = "FMI 3.0 section 2.4.8";

fn unknowns<'a>(md: &'a Fmi3Description, list: &str) -> Vec<&'a Fmi3Unknown> {
    (md.model_structure.unknowns.iter())
        .filter_map(|u| match (list, u) {
            ("Output", VariableDependency::Output(x))
            | ("ContinuousStateDerivative", VariableDependency::ContinuousStateDerivative(x))
            | ("ClockedState", VariableDependency::ClockedState(x))
            | ("InitialUnknown", VariableDependency::InitialUnknown(x))
            | ("EventIndicator", VariableDependency::EventIndicator(x)) => Some(x),
            _ => None,
        })
        .collect()
}

const LISTS: [&str; 5] = [
    "Output",
    "ContinuousStateDerivative",
    "ClockedState",
    "InitialUnknown",
    "EventIndicator",
];

pub(super) fn check(
    md: &Fmi3Description,
    by_reference: &HashMap<u32, &Variable>,
    me: Severity,
    f: &mut Findings,
) {
    for list in LISTS {
        for u in unknowns(md, list) {
            if !by_reference.contains_key(&u.value_reference) {
                f.error(
                    S248,
                    format!("ModelStructure/{list}"),
                    format!("valueReference {} is no variable's", u.value_reference),
                );
            }
        }
    }
    let states = check_derivatives(md, by_reference, me, f);
    for u in unknowns(md, "EventIndicator") {
        if let Some(v) = by_reference.get(&u.value_reference)
            && !(v.kind().is_float() && v.variability() == Variability::Continuous)
        {
            let message = format!(
                "valueReference {} (\"{}\") is no continuous Float32 or Float64",
                u.value_reference,
                v.name()
            );
            f.add(me, S248, "ModelStructure/EventIndicator", message);
        }
    }
    for u in unknowns(md, "ClockedState") {
        if let Some(v) = by_reference.get(&u.value_reference)
            && (v.previous().is_none() || v.variability() != Variability::Discrete)
        {
            f.warn(
                S248,
                "ModelStructure/ClockedState",
                format!(
                    "valueReference {} (\"{}\") must be discrete and have previous",
                    u.value_reference,
                    v.name()
                ),
            );
        }
    }
    check_lists(md, &states, f);
    check_dependencies(md, by_reference, &states, f);
}

/// The ContinuousStateDerivative entries; returns the states (what their `derivative` names).
fn check_derivatives(
    md: &Fmi3Description,
    by_reference: &HashMap<u32, &Variable>,
    me: Severity,
    f: &mut Findings,
) -> HashSet<u32> {
    let at = "ModelStructure/ContinuousStateDerivative";
    let mut states = HashSet::new();
    for u in unknowns(md, "ContinuousStateDerivative") {
        let Some(v) = by_reference.get(&u.value_reference) else {
            continue;
        };
        let vr = u.value_reference;
        if !(v.kind().is_float() && v.variability() == Variability::Continuous) {
            let message = format!(
                "valueReference {vr} (\"{}\") is no continuous float",
                v.name()
            );
            f.add(me, S248, at, message);
            continue;
        }
        let Some(state) = v.derivative() else {
            let message = format!(
                "valueReference {vr} (\"{}\") is no state derivative: it has no derivative attribute",
                v.name()
            );
            f.add(me, S248, at, message);
            continue;
        };
        match by_reference.get(&state) {
            // Reported with the variable (section 2.4.7).
            None => {}
            Some(s) if !s.kind().is_float() => {
                let message = format!(
                    "valueReference {vr} (\"{}\") is the derivative of \"{}\", no float",
                    v.name(),
                    s.name()
                );
                f.add(me, S248, at, message);
            }
            Some(_) => {
                states.insert(state);
            }
        }
    }
    states
}

/// Output and InitialUnknown against the standard's lists.
fn check_lists(md: &Fmi3Description, states: &HashSet<u32>, f: &mut Findings) {
    let variables = &md.model_variables.variables;
    let listed = |list: &str| -> Vec<u32> {
        unknowns(md, list)
            .iter()
            .map(|u| u.value_reference)
            .collect()
    };
    let outputs: Vec<u32> = (variables.iter())
        .filter(|v| v.causality() == Causality::Output)
        .map(Variable::value_reference)
        .collect();
    let mut sorted = listed("Output");
    sorted.sort_unstable();
    let mut expected = outputs.clone();
    expected.sort_unstable();
    if sorted != expected {
        f.warn(
            S248,
            "ModelStructure/Output",
            format!(
                "lists {:?}, expected {outputs:?} (every variable with causality output, once)",
                listed("Output")
            ),
        );
    }
    let calculated = |v: &Variable| {
        matches!(
            effective_initial(v),
            Some(Initial::Approx | Initial::Calculated)
        )
    };
    let derivatives: HashSet<u32> = listed("ContinuousStateDerivative").into_iter().collect();
    let mut required: Vec<u32> = (variables.iter())
        .filter(|v| {
            let vr = v.value_reference();
            let clocked = v.clocks().is_some();
            (v.causality() == Causality::Output && calculated(v) && !clocked)
                || v.causality() == Causality::CalculatedParameter
                || ((states.contains(&vr) || derivatives.contains(&vr)) && calculated(v))
        })
        .map(Variable::value_reference)
        .collect();
    required.sort_unstable();
    required.dedup();
    // Clocked variables the FMU wishes to initialize may be listed too.
    let mut given: Vec<u32> = listed("InitialUnknown");
    let count = given.len();
    given.sort_unstable();
    given.dedup();
    if given.len() != count {
        f.warn(
            S248,
            "ModelStructure/InitialUnknown",
            "lists a value reference twice",
        );
    }
    let optional =
        |vr: &u32| (variables.iter()).any(|v| v.value_reference() == *vr && v.clocks().is_some());
    let given: Vec<u32> = given
        .into_iter()
        .filter(|vr| !optional(vr) || required.contains(vr))
        .collect();
    if given != required {
        f.warn(
            S248,
            "ModelStructure/InitialUnknown",
            format!("lists {given:?}, expected {required:?}"),
        );
    }
}

/// Dependencies name knowns (FMI 3.0 section 2.4.8): of an Output or a ContinuousStateDerivative,
/// the inputs, the continuous and discrete-time states, the parameters and the independent
/// variable; of an InitialUnknown, the inputs, the variables with initial "exact" and the
/// independent variable. `dependenciesKind`, where given, has one entry per dependency, and
/// `fixed`, `tunable` and `discrete` are not for InitialUnknown.
fn check_dependencies(
    md: &Fmi3Description,
    by_reference: &HashMap<u32, &Variable>,
    states: &HashSet<u32>,
    f: &mut Findings,
) {
    for list in LISTS {
        let at = format!("ModelStructure/{list}");
        for u in unknowns(md, list) {
            let on = u.dependencies.as_ref().map(|d| &d.0[..]).unwrap_or(&[]);
            if let Some(kinds) = &u.dependencies_kind {
                if u.dependencies.is_none() || kinds.0.len() != on.len() {
                    f.warn(
                        S248,
                        &at,
                        format!(
                            "unknown {}: dependenciesKind needs dependencies, one kind each",
                            u.value_reference
                        ),
                    );
                }
                let timed = |k: &DependenciesKind| {
                    matches!(
                        k,
                        DependenciesKind::Fixed
                            | DependenciesKind::Tunable
                            | DependenciesKind::Discrete
                    )
                };
                if list == "InitialUnknown" && kinds.0.iter().any(timed) {
                    f.warn(
                        S248,
                        &at,
                        format!(
                            "unknown {}: dependenciesKind fixed, tunable or discrete is not for InitialUnknown",
                            u.value_reference
                        ),
                    );
                }
            }
            // The standard names the knowns of these three lists only; the dependencies of an
            // EventIndicator are "for debugging purposes" (Roberts' g2 names the algebraic
            // y3), and a ClockedState's are not defined.
            let knowns_defined = matches!(
                list,
                "Output" | "ContinuousStateDerivative" | "InitialUnknown"
            );
            for &d in on {
                let Some(known) = by_reference.get(&d) else {
                    f.error(
                        S248,
                        &at,
                        format!(
                            "unknown {}: dependency {d} is no variable's value reference",
                            u.value_reference
                        ),
                    );
                    continue;
                };
                let wrong = !is_known(list, known, states.contains(&d))
                    || (d == u.value_reference && !states.contains(&d));
                if knowns_defined && wrong {
                    f.warn(
                        S248,
                        &at,
                        format!(
                            "unknown {} depends on {d} (\"{}\"), which is not a known it may depend on",
                            u.value_reference,
                            known.name()
                        ),
                    );
                }
            }
        }
    }
}

fn is_known(list: &str, known: &Variable, state: bool) -> bool {
    let causality = known.causality();
    if matches!(causality, Causality::Input | Causality::Independent) {
        return true;
    }
    if list == "InitialUnknown" {
        return effective_initial(known) == Some(Initial::Exact);
    }
    state
        || known.variability() == Variability::Discrete
        || matches!(
            causality,
            Causality::Parameter | Causality::StructuralParameter
        )
}

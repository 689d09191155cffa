//! The checks of a modelDescription against the rules of the FMI 2.0 standard that a schema cannot
//! express. Every check adds a [`Problem`]; none stops at the first.

use std::collections::{HashMap, HashSet};

use crate::structure::{effective_initial, initial_unknown_indices};
use crate::{
    BaseType, Causality, Initial, ModelDescription, SimpleTypeKind, Variability, VariableType,
};

/// One violation of the standard, with the variable or element it concerns.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Problem {
    /// The element or variable, e.g. `variable "joint[1].angle"`.
    pub location: String,
    /// What is wrong.
    pub message: String,
}

impl std::fmt::Display for Problem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.location, self.message)
    }
}

fn is_c_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

pub(crate) fn validate(md: &ModelDescription) -> Vec<Problem> {
    let mut problems = Vec::new();
    let mut problem =
        |location: String, message: String| problems.push(Problem { location, message });

    if md.fmi_version != "2.0" {
        problem(
            "fmiModelDescription".into(),
            format!("fmiVersion is \"{}\", expected \"2.0\"", md.fmi_version),
        );
    }
    if md.guid.is_empty() {
        problem("fmiModelDescription".into(), "guid is empty".into());
    }
    if md.model_exchange.is_none() && md.co_simulation.is_none() {
        problem(
            "fmiModelDescription".into(),
            "neither ModelExchange nor CoSimulation: the FMU implements no interface".into(),
        );
    }
    let identifiers = [
        (
            "ModelExchange",
            md.model_exchange.as_ref().map(|m| &m.model_identifier),
        ),
        (
            "CoSimulation",
            md.co_simulation.as_ref().map(|c| &c.model_identifier),
        ),
    ];
    for (element, identifier) in identifiers {
        if let Some(identifier) = identifier
            && !is_c_identifier(identifier)
        {
            problem(
                element.into(),
                format!("modelIdentifier \"{identifier}\" is not a valid C identifier"),
            );
        }
    }

    let units: HashSet<&str> = md
        .unit_definitions
        .iter()
        .map(|u| u.name.as_str())
        .collect();
    let mut display_units: HashMap<&str, HashSet<&str>> = HashMap::new();
    for u in &md.unit_definitions {
        display_units.insert(
            u.name.as_str(),
            u.display_units.iter().map(|d| d.name.as_str()).collect(),
        );
    }
    if units.len() != md.unit_definitions.len() {
        problem("UnitDefinitions".into(), "unit names are not unique".into());
    }
    let types: HashMap<&str, &SimpleTypeKind> = md
        .type_definitions
        .iter()
        .map(|t| (t.name.as_str(), &t.kind))
        .collect();
    if types.len() != md.type_definitions.len() {
        problem("TypeDefinitions".into(), "type names are not unique".into());
    }
    for t in &md.type_definitions {
        if let SimpleTypeKind::Enumeration(e) = &t.kind {
            let values: HashSet<i32> = e.items.iter().map(|i| i.value).collect();
            if e.items.is_empty() || values.len() != e.items.len() {
                problem(
                    format!("SimpleType \"{}\"", t.name),
                    "enumeration items are empty or not unique".into(),
                );
            }
        }
    }
    let categories: HashSet<&str> = md.log_categories.iter().map(|c| c.name.as_str()).collect();
    if categories.len() != md.log_categories.len() {
        problem(
            "LogCategories".into(),
            "category names are not unique".into(),
        );
    }

    let mut names = HashSet::new();
    let mut references: HashSet<(BaseType, u32)> = HashSet::new();
    for v in &md.model_variables {
        let at = format!("variable \"{}\"", v.name);
        if !names.insert(v.name.as_str()) {
            problem(at.clone(), "name is not unique".into());
        }
        if !references.insert((v.value.base_type(), v.value_reference)) {
            problem(
                at.clone(),
                format!(
                    "valueReference {} is used twice for this base type",
                    v.value_reference
                ),
            );
        }
        check_combination(v.causality, v.variability, &v.value, &at, &mut problem);
        let initial = effective_initial(v);
        if v.initial.is_some() && matches!(v.causality, Causality::Input | Causality::Independent) {
            problem(
                at.clone(),
                "initial is not allowed for inputs and the independent variable".into(),
            );
        }
        if v.causality == Causality::Parameter && initial != Some(Initial::Exact) {
            problem(at.clone(), "a parameter must have initial=\"exact\"".into());
        }
        let has_start = v.value.start_string().is_some();
        let needs_start = matches!(initial, Some(Initial::Exact | Initial::Approx))
            || v.causality == Causality::Input
            || v.variability == Variability::Constant;
        if needs_start && !has_start {
            problem(
                at.clone(),
                "start value is required (initial exact/approx, input or constant)".into(),
            );
        }
        if initial == Some(Initial::Calculated) && has_start {
            problem(
                at.clone(),
                "start value is not allowed with initial=\"calculated\"".into(),
            );
        }
        if let Some(declared) = v.value.declared_type() {
            match types.get(declared) {
                None => problem(
                    at.clone(),
                    format!("declaredType \"{declared}\" is not defined"),
                ),
                Some(kind) => {
                    let fits = matches!(
                        (kind, &v.value),
                        (SimpleTypeKind::Real(_), VariableType::Real(_))
                            | (SimpleTypeKind::Integer(_), VariableType::Integer(_))
                            | (SimpleTypeKind::Boolean(_), VariableType::Boolean(_))
                            | (SimpleTypeKind::String(_), VariableType::String(_))
                            | (SimpleTypeKind::Enumeration(_), VariableType::Enumeration(_))
                    );
                    if !fits {
                        problem(
                            at.clone(),
                            format!("declaredType \"{declared}\" is of another base type"),
                        );
                    }
                }
            }
        }
        match &v.value {
            VariableType::Real(r) => {
                if let Some(unit) = &r.unit {
                    if !units.contains(unit.as_str()) {
                        problem(
                            at.clone(),
                            format!("unit \"{unit}\" is not in UnitDefinitions"),
                        );
                    }
                    if let Some(du) = &r.display_unit
                        && !display_units
                            .get(unit.as_str())
                            .is_some_and(|d| d.contains(du.as_str()))
                    {
                        problem(
                            at.clone(),
                            format!("displayUnit \"{du}\" is not defined for unit \"{unit}\""),
                        );
                    }
                } else if r.display_unit.is_some() {
                    problem(at.clone(), "displayUnit without unit".into());
                }
                check_range(r.min, r.max, r.start, &at, &mut problem);
                if r.start.is_some_and(|s| !s.is_finite()) {
                    problem(at.clone(), "start is not finite".into());
                }
            }
            VariableType::Integer(i) => check_range(
                i.min.map(f64::from),
                i.max.map(f64::from),
                i.start.map(f64::from),
                &at,
                &mut problem,
            ),
            VariableType::Enumeration(e) => {
                if let (Some(start), Some(SimpleTypeKind::Enumeration(def))) =
                    (e.start, types.get(e.declared_type.as_str()))
                    && !def.items.iter().any(|item| item.value == start)
                {
                    problem(
                        at.clone(),
                        format!("start {start} is not an item of \"{}\"", e.declared_type),
                    );
                }
            }
            VariableType::Boolean(_) | VariableType::String(_) => {}
        }
    }

    check_model_structure(md, &mut problem);
    problems
}

fn check_combination(
    causality: Causality,
    variability: Variability,
    value: &VariableType,
    at: &str,
    problem: &mut impl FnMut(String, String),
) {
    use Causality as C;
    use Variability as V;
    let allowed = match (causality, variability) {
        (C::Parameter | C::CalculatedParameter, V::Fixed | V::Tunable) => true,
        (C::Parameter | C::CalculatedParameter, _) => false,
        (C::Input, V::Discrete | V::Continuous) => true,
        (C::Input, _) => false,
        (C::Independent, V::Continuous) => true,
        (C::Independent, _) => false,
        (C::Output, V::Constant | V::Discrete | V::Continuous) => true,
        (C::Output, _) => false,
        (C::Local, _) => true,
    };
    if !allowed {
        problem(
            at.to_string(),
            format!("causality {causality:?} with variability {variability:?} is not allowed"),
        );
    }
    if variability == V::Continuous && !matches!(value, VariableType::Real(_)) {
        problem(
            at.to_string(),
            "only Real variables can be continuous".into(),
        );
    }
}

fn check_range(
    min: Option<f64>,
    max: Option<f64>,
    start: Option<f64>,
    at: &str,
    problem: &mut impl FnMut(String, String),
) {
    if let (Some(lo), Some(hi)) = (min, max)
        && lo > hi
    {
        problem(at.to_string(), format!("min {lo} is greater than max {hi}"));
    }
    if let Some(s) = start
        && (min.is_some_and(|lo| s < lo) || max.is_some_and(|hi| s > hi))
    {
        problem(
            at.to_string(),
            format!("start {s} is outside [{min:?}, {max:?}]"),
        );
    }
}

/// ModelStructure by FMI 2.0 section 2.2.8: the lists, their indices and their dependencies.
fn check_model_structure(md: &ModelDescription, problem: &mut impl FnMut(String, String)) {
    let structure = &md.model_structure;
    let variables = &md.model_variables;
    let count = variables.len() as u32;
    let variable = |index: u32| {
        (index as usize)
            .checked_sub(1)
            .and_then(|i| variables.get(i))
    };
    let lists = [
        ("Outputs", &structure.outputs),
        ("Derivatives", &structure.derivatives),
        ("InitialUnknowns", &structure.initial_unknowns),
    ];
    for (list, unknowns) in lists {
        for u in unknowns.iter().filter(|u| variable(u.index).is_none()) {
            problem(
                format!("ModelStructure/{list}"),
                format!("index {} is outside 1..={count}", u.index),
            );
        }
    }
    // The states: the variables the `derivative` attributes of the listed derivatives name.
    let mut states = HashSet::new();
    for d in &structure.derivatives {
        let Some(v) = variable(d.index) else { continue };
        match &v.value {
            VariableType::Real(r) => match r.derivative {
                Some(state) if variable(state).is_some() => {
                    states.insert(state);
                }
                Some(state) => problem(
                    format!("variable \"{}\"", v.name),
                    format!("derivative {state} is outside 1..={count}"),
                ),
                None => problem(
                    "ModelStructure/Derivatives".into(),
                    format!(
                        "index {} (\"{}\") is no state derivative: it has no derivative attribute",
                        d.index, v.name
                    ),
                ),
            },
            _ => problem(
                "ModelStructure/Derivatives".into(),
                format!("index {} (\"{}\") is not a Real variable", d.index, v.name),
            ),
        }
    }
    if md.model_exchange.is_some() {
        let listed: HashSet<u32> = structure.derivatives.iter().map(|u| u.index).collect();
        for (i, v) in variables.iter().enumerate() {
            let index = i as u32 + 1;
            if matches!(&v.value, VariableType::Real(r) if r.derivative.is_some())
                && !listed.contains(&index)
            {
                problem(
                    "ModelStructure/Derivatives".into(),
                    format!(
                        "misses {index} (\"{}\"): a Model Exchange FMU lists every state derivative",
                        v.name
                    ),
                );
            }
        }
    }

    let listed = |u: &[crate::Unknown]| u.iter().map(|x| x.index).collect::<Vec<_>>();
    let outputs: Vec<u32> = (variables.iter().enumerate())
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| i as u32 + 1)
        .collect();
    if listed(&structure.outputs) != outputs {
        problem(
            "ModelStructure/Outputs".into(),
            format!(
                "lists {:?}, FMI 2.0 section 2.2.8 expects {outputs:?} (the variables with causality output)",
                listed(&structure.outputs)
            ),
        );
    }
    let expected = initial_unknown_indices(variables, &structure.derivatives);
    if listed(&structure.initial_unknowns) != expected {
        problem(
            "ModelStructure/InitialUnknowns".into(),
            format!(
                "lists {:?}, FMI 2.0 section 2.2.8 expects {expected:?}",
                listed(&structure.initial_unknowns)
            ),
        );
    }
    check_dependencies(md, &states, problem);
}

/// Dependencies name knowns (FMI 2.0, section 2.2.8): of an output or a derivative, the inputs,
/// the continuous states and the independent variable; of an initial unknown, the inputs, the
/// variables with initial "exact" and the independent variable.
///
/// Accepted beyond the letter of the standard: an output or a derivative that depends on a
/// parameter. A parameter does not change in Continuous-Time Mode (a tunable one changes only
/// where an input would), so the dependency misleads no importer about the structure, and the
/// Modelica Association's own Reference FMUs declare one (BouncingBall: `der(v)` on `g`, with
/// `dependenciesKind="constant"`); FMPy and the FMU Compliance Checker accept it too.
fn check_dependencies(
    md: &ModelDescription,
    states: &HashSet<u32>,
    problem: &mut impl FnMut(String, String),
) {
    let structure = &md.model_structure;
    let count = md.model_variables.len() as u32;
    let lists = [
        ("Outputs", &structure.outputs),
        ("Derivatives", &structure.derivatives),
        ("InitialUnknowns", &structure.initial_unknowns),
    ];
    for (list, unknowns) in lists {
        for unknown in unknowns {
            for &d in unknown.dependencies.iter().flatten() {
                if d == 0 || d > count {
                    problem(
                        format!("ModelStructure/{list}"),
                        format!(
                            "unknown {}: dependency index {d} is outside 1..={count}",
                            unknown.index
                        ),
                    );
                    continue;
                }
                let known = &md.model_variables[d as usize - 1];
                let common = matches!(known.causality, Causality::Input | Causality::Independent);
                let allowed = match list {
                    "InitialUnknowns" => common || effective_initial(known) == Some(Initial::Exact),
                    _ => common || states.contains(&d) || known.causality == Causality::Parameter,
                };
                // A state that is an output may name itself: the output is the state.
                let itself =
                    d == unknown.index && (list == "InitialUnknowns" || !states.contains(&d));
                if !allowed || itself {
                    problem(
                        format!("ModelStructure/{list}"),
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

//! The checks of an FMI 2.0 modelDescription against the rules of the standard that a schema
//! cannot express. Every check adds a [`Problem`]; none stops at the first. Which rule is an
//! error and which a warning: see [`crate::problem`]; each check says why where it is not plain.

use std::collections::{HashMap, HashSet};

use crate::problem::{Findings, Interface, Problem, Severity};
use crate::structure::effective_initial;
use crate::{
    BaseType, Causality, Initial, ModelDescription, SimpleTypeKind, Variability, VariableType,
};

pub(crate) const S221: &str = "FMI 2.0 section 2.2.1";
const S222: &str = "FMI 2.0 section 2.2.2";
const S223: &str = "FMI 2.0 section 2.2.3";
const S224: &str = "FMI 2.0 section 2.2.4";
const S225: &str = "FMI 2.0 section 2.2.5";
pub(crate) const S227: &str = "FMI 2.0 section 2.2.7";
const S331: &str = "FMI 2.0 section 3.3.1";
const S431: &str = "FMI 2.0 section 4.3.1";

pub(crate) fn is_c_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// Whether a model identifier can name a file in `binaries/<platform>/`: not empty, no path
/// separator, no `..`, no NUL. Anything else loads, C identifier or not.
pub(crate) fn names_a_file(s: &str) -> bool {
    !s.is_empty() && !s.contains(['/', '\\', '\0']) && s != "." && !s.contains("..")
}

/// Every problem of `md`, for the interface `mode` (None: whichever the description offers).
pub(crate) fn validate(md: &ModelDescription, mode: Option<Interface>) -> Vec<Problem> {
    let mut f = Findings::new();
    check_interfaces(md, mode, &mut f);
    check_definitions(md, &mut f);
    check_default_experiment(md, &mut f);
    check_variables(md, &mut f);
    check_value_references(md, &mut f);
    // A broken Model Exchange structure makes an ME run impossible, and nothing else.
    let me = match mode {
        Some(Interface::ModelExchange) => Severity::Error,
        Some(_) => Severity::Warning,
        None if md.model_exchange.is_some() => Severity::Error,
        None => Severity::Warning,
    };
    crate::structure_checks::check(md, me, &mut f);
    f.problems
}

fn check_interfaces(md: &ModelDescription, mode: Option<Interface>, f: &mut Findings) {
    let root = "fmiModelDescription";
    if md.model_exchange.is_none() && md.co_simulation.is_none() {
        f.error(
            S221,
            root,
            "neither ModelExchange nor CoSimulation: the FMU implements no interface",
        );
    }
    match mode {
        Some(Interface::ModelExchange) if md.model_exchange.is_none() => f.error(
            S221,
            root,
            "no ModelExchange element: the FMU does not implement Model Exchange",
        ),
        Some(Interface::CoSimulation) if md.co_simulation.is_none() => f.error(
            S221,
            root,
            "no CoSimulation element: the FMU does not implement Co-Simulation",
        ),
        Some(Interface::ScheduledExecution) => f.error(
            S221,
            root,
            "Scheduled Execution is an interface of FMI 3.0, not of FMI 2.0",
        ),
        _ => {}
    }
    if md.guid.trim().is_empty() {
        // fmi2Instantiate receives it and the FMU compares; an empty one may still match.
        f.warn(S221, root, "guid is empty");
    }
    let identifiers = [
        (
            S331,
            "ModelExchange",
            md.model_exchange.as_ref().map(|m| &m.model_identifier),
        ),
        (
            S431,
            "CoSimulation",
            md.co_simulation.as_ref().map(|c| &c.model_identifier),
        ),
    ];
    for (section, element, identifier) in identifiers {
        let Some(identifier) = identifier else {
            continue;
        };
        if !names_a_file(identifier) {
            f.error(
                section,
                element,
                format!("modelIdentifier \"{identifier}\" cannot name the binary of the FMU"),
            );
        } else if !is_c_identifier(identifier) {
            f.warn(
                section,
                element,
                format!("modelIdentifier \"{identifier}\" is not a valid C identifier"),
            );
        }
    }
    if let (Some(me), Some(cs)) = (&md.model_exchange, &md.co_simulation)
        && me.needs_execution_tool != cs.needs_execution_tool
    {
        f.warn(
            S221,
            root,
            "needsExecutionTool differs between ModelExchange and CoSimulation",
        );
    }
}

fn check_definitions(md: &ModelDescription, f: &mut Findings) {
    let units: HashSet<&str> = md
        .unit_definitions
        .iter()
        .map(|u| u.name.as_str())
        .collect();
    if units.len() != md.unit_definitions.len() {
        f.warn(S222, "UnitDefinitions", "unit names are not unique");
    }
    for u in &md.unit_definitions {
        let names: HashSet<&str> = u.display_units.iter().map(|d| d.name.as_str()).collect();
        if names.len() != u.display_units.len() {
            f.warn(
                S222,
                format!("Unit \"{}\"", u.name),
                "display unit names are not unique",
            );
        }
    }
    let types: HashSet<&str> = md
        .type_definitions
        .iter()
        .map(|t| t.name.as_str())
        .collect();
    if types.len() != md.type_definitions.len() {
        f.warn(S223, "TypeDefinitions", "type names are not unique");
    }
    for t in &md.type_definitions {
        let at = format!("SimpleType \"{}\"", t.name);
        match &t.kind {
            SimpleTypeKind::Enumeration(e) => {
                let values: HashSet<i32> = e.items.iter().map(|i| i.value).collect();
                let names: HashSet<&str> = e.items.iter().map(|i| i.name.as_str()).collect();
                if e.items.is_empty() {
                    f.warn(S223, at, "an enumeration needs at least one item");
                } else if values.len() != e.items.len() || names.len() != e.items.len() {
                    f.warn(S223, at, "enumeration item names or values are not unique");
                }
            }
            SimpleTypeKind::Real(r) => {
                check_unit(md, r.unit.as_deref(), r.display_unit.as_deref(), &at, f);
                check_range(r.min, r.max, None, &at, f);
            }
            SimpleTypeKind::Integer(i) => {
                check_range(i.min.map(f64::from), i.max.map(f64::from), None, &at, f);
            }
            SimpleTypeKind::Boolean(_) | SimpleTypeKind::String(_) => {}
        }
    }
    let categories: HashSet<&str> = md.log_categories.iter().map(|c| c.name.as_str()).collect();
    if categories.len() != md.log_categories.len() {
        f.warn(S224, "LogCategories", "category names are not unique");
    }
}

fn check_default_experiment(md: &ModelDescription, f: &mut Findings) {
    if let Some(e) = &md.default_experiment {
        let times = [e.start_time, e.stop_time, e.step_size, e.tolerance];
        check_experiment(times, S225, f);
    }
}

/// The default experiment `[startTime, stopTime, stepSize, tolerance]`, by the rule both
/// standards state alike (FMI 2.0 section 2.2.5, FMI 3.0 section 2.4.6): stopTime is not before
/// startTime, stepSize and tolerance are positive numbers; warnings citing `section`.
pub(crate) fn check_experiment(times: [Option<f64>; 4], section: &'static str, f: &mut Findings) {
    let at = "DefaultExperiment";
    let [start, stop, step_size, tolerance] = times;
    if let (Some(start), Some(stop)) = (start, stop)
        && (stop < start || stop.is_nan() || start.is_nan())
    {
        f.warn(
            section,
            at,
            format!("stopTime {stop} is before startTime {start}"),
        );
    }
    for (name, value) in [("stepSize", step_size), ("tolerance", tolerance)] {
        if let Some(x) = value
            && !(x > 0.0 && x.is_finite())
        {
            f.warn(section, at, format!("{name} {x} is not a positive number"));
        }
    }
}

fn check_unit(
    md: &ModelDescription,
    unit: Option<&str>,
    display_unit: Option<&str>,
    at: &str,
    f: &mut Findings,
) {
    let display_units = |name: &str| {
        (md.unit_definitions.iter().find(|u| u.name == name))
            .map(|u| u.display_units.iter().map(|d| d.name.as_str()).collect())
    };
    check_unit_reference(unit, display_unit, display_units, (S227, S222), at, f);
}

/// The unit references of a variable or type, by the rule both standards state alike (FMI 2.0
/// sections 2.2.2 and 2.2.7, FMI 3.0 sections 2.4.3 and 2.4.4): a `displayUnit` needs a `unit`
/// (a warning citing `no_unit`), the unit is one of UnitDefinitions and the display unit one of
/// its own (warnings citing `undefined`). `display_units` gives the display units of a defined
/// unit, None for a unit that is not defined.
pub(crate) fn check_unit_reference<'a>(
    unit: Option<&str>,
    display_unit: Option<&str>,
    display_units: impl Fn(&str) -> Option<Vec<&'a str>>,
    (no_unit, undefined): (&'static str, &'static str),
    at: &str,
    f: &mut Findings,
) {
    let Some(unit) = unit else {
        if display_unit.is_some() {
            f.warn(no_unit, at, "displayUnit without unit");
        }
        return;
    };
    let Some(defined) = display_units(unit) else {
        f.warn(
            undefined,
            at,
            format!("unit \"{unit}\" is not in UnitDefinitions"),
        );
        return;
    };
    if let Some(du) = display_unit
        && !defined.contains(&du)
    {
        f.warn(
            undefined,
            at,
            format!("displayUnit \"{du}\" is not defined for unit \"{unit}\""),
        );
    }
}

fn check_variables(md: &ModelDescription, f: &mut Findings) {
    let types: HashMap<&str, &SimpleTypeKind> = md
        .type_definitions
        .iter()
        .map(|t| (t.name.as_str(), &t.kind))
        .collect();
    let mut names = HashSet::new();
    let count = md.model_variables.len();
    for v in &md.model_variables {
        let at = format!("variable \"{}\"", v.name);
        if !names.insert(v.name.as_str()) {
            // The master finds variables by name; a duplicate hides the later ones.
            f.warn(S227, &at, "name is not unique");
        }
        check_combination(v.causality, v.variability, &v.value, &at, f);
        check_initial_and_start(v, &at, f);
        let declared = v.value.declared_type().map(|d| (d, types.get(d)));
        match declared {
            Some((name, None)) => {
                f.warn(S223, &at, format!("declaredType \"{name}\" is not defined"))
            }
            Some((name, Some(kind))) if !same_kind(kind, &v.value) => f.warn(
                S223,
                &at,
                format!("declaredType \"{name}\" is of another base type"),
            ),
            _ => {}
        }
        check_value(md, v, &types, count, &at, f);
    }
    let independent = (md.model_variables.iter())
        .filter(|v| v.causality == Causality::Independent)
        .count();
    if independent > 1 {
        f.warn(
            S227,
            "ModelVariables",
            format!("{independent} variables have causality independent, at most one may"),
        );
    }
}

/// The type-specific attributes of a variable: unit, range, start, derivative, items.
fn check_value(
    md: &ModelDescription,
    v: &crate::ScalarVariable,
    types: &HashMap<&str, &SimpleTypeKind>,
    count: usize,
    at: &str,
    f: &mut Findings,
) {
    match &v.value {
        VariableType::Real(r) => {
            // A variable without a unit has the unit of its declared type.
            let inherited = (r.declared_type.as_deref())
                .and_then(|d| types.get(d))
                .and_then(|kind| match kind {
                    SimpleTypeKind::Real(t) => t.unit.as_deref(),
                    _ => None,
                });
            let unit = r.unit.as_deref().or(inherited);
            check_unit(md, unit, r.display_unit.as_deref(), at, f);
            check_range(r.min, r.max, r.start, at, f);
            if r.start.is_some_and(|s| !s.is_finite()) {
                f.warn(S227, at, "start is not finite");
            }
            if let Some(state) = r.derivative
                && (state == 0 || state as usize > count)
            {
                f.error(
                    S227,
                    at,
                    format!("derivative {state} is outside 1..={count}"),
                );
            }
        }
        VariableType::Integer(i) => check_range(
            i.min.map(f64::from),
            i.max.map(f64::from),
            i.start.map(f64::from),
            at,
            f,
        ),
        VariableType::Enumeration(e) => {
            check_range(
                e.min.map(f64::from),
                e.max.map(f64::from),
                e.start.map(f64::from),
                at,
                f,
            );
            if let (Some(start), Some(SimpleTypeKind::Enumeration(def))) =
                (e.start, types.get(e.declared_type.as_str()))
                && !def.items.iter().any(|item| item.value == start)
            {
                f.warn(
                    S227,
                    at,
                    format!("start {start} is not an item of \"{}\"", e.declared_type),
                );
            }
        }
        VariableType::Boolean(_) | VariableType::String(_) => {}
    }
}

fn same_kind(kind: &SimpleTypeKind, value: &VariableType) -> bool {
    matches!(
        (kind, value),
        (SimpleTypeKind::Real(_), VariableType::Real(_))
            | (SimpleTypeKind::Integer(_), VariableType::Integer(_))
            | (SimpleTypeKind::Boolean(_), VariableType::Boolean(_))
            | (SimpleTypeKind::String(_), VariableType::String(_))
            | (SimpleTypeKind::Enumeration(_), VariableType::Enumeration(_))
    )
}

/// `initial` and `start` by the table of section 2.2.7.
fn check_initial_and_start(v: &crate::ScalarVariable, at: &str, f: &mut Findings) {
    let initial = effective_initial(v);
    if v.initial.is_some() && matches!(v.causality, Causality::Input | Causality::Independent) {
        f.warn(
            S227,
            at,
            "initial is not allowed for inputs and the independent variable",
        );
    }
    if v.causality == Causality::Parameter && initial != Some(Initial::Exact) {
        f.warn(S227, at, "a parameter must have initial=\"exact\"");
    }
    if v.causality == Causality::CalculatedParameter && initial == Some(Initial::Exact) {
        f.warn(
            S227,
            at,
            "a calculated parameter cannot have initial=\"exact\"",
        );
    }
    let has_start = v.value.start_string().is_some();
    let needs_start = matches!(initial, Some(Initial::Exact | Initial::Approx))
        || v.causality == Causality::Input
        || v.variability == Variability::Constant;
    if needs_start && !has_start {
        f.warn(
            S227,
            at,
            "start value is required (initial exact/approx, input or constant)",
        );
    }
    if initial == Some(Initial::Calculated) && has_start {
        f.warn(
            S227,
            at,
            "start value is not allowed with initial=\"calculated\"",
        );
    }
    if v.causality == Causality::Independent && has_start {
        f.warn(
            S227,
            at,
            "the independent variable cannot have a start value",
        );
    }
}

/// FMI 2.0 section 2.2.7: value references are unique per base type, except for aliases
/// (variables of the same base type and value reference, which share one value). A C function
/// reads an alias through its base type, so aliases of one base type can always be run; an
/// Integer aliased to an Enumeration reads the same fmi2Integer, and is a warning.
fn check_value_references(md: &ModelDescription, f: &mut Findings) {
    let mut first: HashMap<(BaseType, u32), &crate::ScalarVariable> = HashMap::new();
    for v in &md.model_variables {
        let key = (v.value.base_type(), v.value_reference);
        let Some(alias) = first.get(&key) else {
            first.insert(key, v);
            continue;
        };
        // Legal, but worth a word: an exporter that shares a value reference by mistake makes
        // two variables read one value (the importer's test FMU "collision" does that).
        f.warn(
            S227,
            format!("variable \"{}\"", v.name),
            format!(
                "valueReference {} is used twice for this base type: an alias of \"{}\", one value for both",
                v.value_reference, alias.name
            ),
        );
        let enumeration = |t: &VariableType| matches!(t, VariableType::Enumeration(_));
        if enumeration(&alias.value) != enumeration(&v.value) {
            f.warn(
                S227,
                format!("variable \"{}\"", v.name),
                format!(
                    "valueReference {} is also that of \"{}\", of another type (Integer and \
                     Enumeration aliased)",
                    v.value_reference, alias.name
                ),
            );
        }
    }
}

fn check_combination(
    causality: Causality,
    variability: Variability,
    value: &VariableType,
    at: &str,
    f: &mut Findings,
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
        f.warn(
            S227,
            at,
            format!("causality {causality:?} with variability {variability:?} is not allowed"),
        );
    }
    if variability == V::Continuous && !matches!(value, VariableType::Real(_)) {
        f.warn(S227, at, "only Real variables can be continuous");
    }
}

fn check_range(min: Option<f64>, max: Option<f64>, start: Option<f64>, at: &str, f: &mut Findings) {
    if let (Some(lo), Some(hi)) = (min, max)
        && lo > hi
    {
        f.warn(S227, at, format!("min {lo} is greater than max {hi}"));
    }
    if let Some(s) = start
        && (min.is_some_and(|lo| s < lo) || max.is_some_and(|hi| s > hi))
    {
        f.warn(S227, at, format!("start {s} is outside [{min:?}, {max:?}]"));
    }
}

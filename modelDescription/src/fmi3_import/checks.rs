//! The rules of FMI 3.0 (sections 2.4.1 to 2.4.8) that a schema cannot express, errors and
//! warnings split as for FMI 2.0 (see [`crate::problem`]): an error is what makes a correct run
//! impossible (no interface element for the mode asked, a value reference shared by variables
//! of different types, a reference to a value reference no variable has, an array whose size
//! the importer cannot read); everything else is a warning.

use std::collections::{HashMap, HashSet};

use fmi_schema::fmi3::{Causality, Dimension, Initial, TypeDefinition, Variability};

use super::{Fmi3Description, Variable, VariableKind};
use crate::problem::{Findings, Interface, Problem, Severity};
use crate::validate::{check_experiment, check_unit_reference, is_c_identifier, names_a_file};

const S241: &str = "FMI 3.0 section 2.4.1";
const S242: &str = "FMI 3.0 section 2.4.2";
const S243: &str = "FMI 3.0 section 2.4.3";
const S244: &str = "FMI 3.0 section 2.4.4";
const S245: &str = "FMI 3.0 section 2.4.5";
const S246: &str = "FMI 3.0 section 2.4.6";
pub(super) const S247: &str = "FMI 3.0 section 2.4.7";

pub(super) fn validate(md: &Fmi3Description, mode: Option<Interface>) -> Vec<Problem> {
    let mut f = Findings::new();
    check_interfaces(md, mode, &mut f);
    check_definitions(md, &mut f);
    check_default_experiment(md, &mut f);
    let by_reference = check_value_references(md, &mut f);
    for v in &md.model_variables.variables {
        check_variable(md, v, &by_reference, &mut f);
    }
    let independent = (md.model_variables.variables.iter())
        .filter(|v| v.causality() == Causality::Independent)
        .count();
    if independent != 1 {
        f.warn(
            S247,
            "ModelVariables",
            format!("{independent} variables have causality independent, exactly one must"),
        );
    }
    let me = match mode {
        Some(Interface::ModelExchange) => Severity::Error,
        Some(_) => Severity::Warning,
        None if md.model_exchange.is_some() => Severity::Error,
        None => Severity::Warning,
    };
    super::structure::check(md, &by_reference, me, &mut f);
    f.problems
}

fn check_interfaces(md: &Fmi3Description, mode: Option<Interface>, f: &mut Findings) {
    let root = "fmiModelDescription";
    let offered = [
        Interface::ModelExchange,
        Interface::CoSimulation,
        Interface::ScheduledExecution,
    ]
    .map(|i| (i, md.model_identifier(i)));
    if offered.iter().all(|(_, id)| id.is_none()) {
        f.error(
            S241,
            root,
            "none of ModelExchange, CoSimulation, ScheduledExecution: the FMU implements no interface",
        );
    }
    if let Some(mode) = mode
        && md.model_identifier(mode).is_none()
    {
        f.error(
            S241,
            root,
            format!(
                "no {} element: the FMU does not implement the interface asked for",
                mode.element()
            ),
        );
    }
    if md.instantiation_token.trim().is_empty() {
        f.warn(S241, root, "instantiationToken is empty");
    }
    for (interface, identifier) in offered {
        let Some(identifier) = identifier else {
            continue;
        };
        if !names_a_file(identifier) {
            f.error(
                S242,
                interface.element(),
                format!("modelIdentifier \"{identifier}\" cannot name the binary of the FMU"),
            );
        } else if !is_c_identifier(identifier) {
            f.warn(
                S242,
                interface.element(),
                format!("modelIdentifier \"{identifier}\" is not a valid C identifier"),
            );
        }
    }
    let flags = [
        (
            "ModelExchange",
            md.model_exchange
                .as_ref()
                .map(|m| (m.can_get_and_set_fmu_state, m.can_serialize_fmu_state)),
        ),
        (
            "CoSimulation",
            md.co_simulation
                .as_ref()
                .map(|c| (c.can_get_and_set_fmu_state, c.can_serialize_fmu_state)),
        ),
    ];
    for (element, flags) in flags {
        if let Some((get_set, serialize)) = flags
            && serialize == Some(true)
            && get_set != Some(true)
        {
            f.warn(
                S242,
                element,
                "canSerializeFMUState is true, so canGetAndSetFMUState must be true as well",
            );
        }
    }
}

fn check_definitions(md: &Fmi3Description, f: &mut Findings) {
    let units = md
        .unit_definitions
        .as_ref()
        .map(|u| &u.units[..])
        .unwrap_or(&[]);
    let names: HashSet<&str> = units.iter().map(|u| u.name.as_str()).collect();
    if names.len() != units.len() {
        f.warn(S243, "UnitDefinitions", "unit names are not unique");
    }
    for u in units {
        let at = format!("Unit \"{}\"", u.name);
        let display: HashSet<&str> = u.display_units.iter().map(|d| d.name.as_str()).collect();
        if display.len() != u.display_units.len() {
            f.warn(S243, &at, "display unit names are not unique");
        }
        for d in &u.display_units {
            if d.inverse == Some(true) && d.offset.is_some_and(|o| o != 0.0) {
                f.warn(
                    S243,
                    &at,
                    format!(
                        "display unit \"{}\": inverse is only allowed with offset 0",
                        d.name
                    ),
                );
            }
        }
    }
    let types = type_definitions(md);
    let type_names: HashSet<&str> = types.iter().map(type_name).collect();
    if type_names.len() != types.len() {
        f.warn(S244, "TypeDefinitions", "type names are not unique");
    }
    for t in types {
        let at = format!("TypeDefinition \"{}\"", type_name(t));
        if md.variable(type_name(t)).is_some() {
            f.warn(S244, &at, "a type cannot have the name of a variable");
        }
        match t {
            TypeDefinition::Float64(t) => {
                check_unit(md, t.unit.as_deref(), t.display_unit.as_deref(), &at, f);
            }
            TypeDefinition::Float32(t) => {
                check_unit(md, t.unit.as_deref(), t.display_unit.as_deref(), &at, f);
            }
            TypeDefinition::Enumeration(e) => {
                let values: HashSet<i64> = e.items.iter().map(|i| i.value).collect();
                let names: HashSet<&str> = e.items.iter().map(|i| i.name.as_str()).collect();
                if e.items.is_empty() {
                    f.warn(S244, &at, "an enumeration needs at least one item");
                } else if values.len() != e.items.len() || names.len() != e.items.len() {
                    f.warn(S244, &at, "enumeration item names or values are not unique");
                }
            }
            _ => {}
        }
    }
    if let Some(categories) = &md.log_categories {
        let names: HashSet<&str> = categories
            .categories
            .iter()
            .map(|c| c.name.as_str())
            .collect();
        if names.len() != categories.categories.len() {
            f.warn(S245, "LogCategories", "category names are not unique");
        }
    }
}

pub(super) fn type_definitions(md: &Fmi3Description) -> &[TypeDefinition] {
    md.type_definitions
        .as_ref()
        .map(|t| &t.type_definitions[..])
        .unwrap_or(&[])
}

pub(super) fn type_name(t: &TypeDefinition) -> &str {
    match t {
        TypeDefinition::Float32(t) => &t.name,
        TypeDefinition::Float64(t) => &t.name,
        TypeDefinition::Int8(t) => &t.name,
        TypeDefinition::UInt8(t) => &t.name,
        TypeDefinition::Int16(t) => &t.name,
        TypeDefinition::UInt16(t) => &t.name,
        TypeDefinition::Int32(t) => &t.name,
        TypeDefinition::UInt32(t) => &t.name,
        TypeDefinition::Int64(t) => &t.name,
        TypeDefinition::UInt64(t) => &t.name,
        TypeDefinition::Boolean(t) => &t.name,
        TypeDefinition::String(t) => &t.name,
        TypeDefinition::Binary(t) => &t.name,
        TypeDefinition::Enumeration(t) => &t.name,
        TypeDefinition::Clock(t) => &t.name,
    }
}

/// The variable kind a type definition declares.
fn type_kind(t: &TypeDefinition) -> VariableKind {
    use VariableKind as K;
    match t {
        TypeDefinition::Float32(_) => K::Float32,
        TypeDefinition::Float64(_) => K::Float64,
        TypeDefinition::Int8(_) => K::Int8,
        TypeDefinition::UInt8(_) => K::UInt8,
        TypeDefinition::Int16(_) => K::Int16,
        TypeDefinition::UInt16(_) => K::UInt16,
        TypeDefinition::Int32(_) => K::Int32,
        TypeDefinition::UInt32(_) => K::UInt32,
        TypeDefinition::Int64(_) => K::Int64,
        TypeDefinition::UInt64(_) => K::UInt64,
        TypeDefinition::Boolean(_) => K::Boolean,
        TypeDefinition::String(_) => K::String,
        TypeDefinition::Binary(_) => K::Binary,
        TypeDefinition::Enumeration(_) => K::Enumeration,
        TypeDefinition::Clock(_) => K::Clock,
    }
}

fn check_unit(
    md: &Fmi3Description,
    unit: Option<&str>,
    display_unit: Option<&str>,
    at: &str,
    f: &mut Findings,
) {
    let units = (md.unit_definitions.as_ref()).map_or(&[][..], |u| &u.units[..]);
    let display_units = |name: &str| {
        (units.iter().find(|u| u.name == name))
            .map(|u| u.display_units.iter().map(|d| d.name.as_str()).collect())
    };
    check_unit_reference(unit, display_unit, display_units, (S244, S243), at, f);
}

fn check_default_experiment(md: &Fmi3Description, f: &mut Findings) {
    if let Some(e) = &md.default_experiment {
        let times = [e.start_time, e.stop_time, e.step_size, e.tolerance];
        check_experiment(times, S246, f);
    }
}

/// FMI 3.0 section 2.4.7: a value reference is unique among all variables. Shared by variables
/// of different types, the C API cannot tell them apart (an error); shared by two of one type,
/// both read one value (a warning). Also the names, aliases included, are unique. Returns the
/// variables by value reference (the first of each).
fn check_value_references<'a>(
    md: &'a Fmi3Description,
    f: &mut Findings,
) -> HashMap<u32, &'a Variable> {
    let mut by_reference: HashMap<u32, &Variable> = HashMap::new();
    let mut names = HashSet::new();
    for v in &md.model_variables.variables {
        let at = format!("variable \"{}\"", v.name());
        for name in std::iter::once(v.name()).chain(v.alias_names()) {
            if !names.insert(name) {
                f.warn(
                    S247,
                    &at,
                    format!("name \"{name}\" is not unique (variables and aliases)"),
                );
            }
        }
        let Some(first) = by_reference.get(&v.value_reference()) else {
            by_reference.insert(v.value_reference(), v);
            continue;
        };
        let message = format!(
            "valueReference {} is also that of \"{}\"",
            v.value_reference(),
            first.name()
        );
        if first.kind() == v.kind() {
            f.warn(S247, &at, format!("{message}: value references are unique"));
        } else {
            f.error(
                S247,
                &at,
                format!(
                    "{message}, a {:?}: the C API cannot tell them apart",
                    first.kind()
                ),
            );
        }
    }
    by_reference
}

/// The `initial` in force: declared, or the default of FMI 3.0 section 2.4.7 (Table 22).
pub(super) fn effective_initial(v: &Variable) -> Option<Initial> {
    if let Some(initial) = v.declared_initial() {
        return Some(initial);
    }
    match (v.causality(), v.variability()) {
        (Causality::Independent, _) => None,
        (_, _) if v.kind() == VariableKind::Clock => None,
        (Causality::Parameter | Causality::StructuralParameter | Causality::Input, _) => {
            Some(Initial::Exact)
        }
        (Causality::CalculatedParameter, _) => Some(Initial::Calculated),
        (_, Variability::Constant) => Some(Initial::Exact),
        _ => Some(Initial::Calculated),
    }
}

fn check_variable(
    md: &Fmi3Description,
    v: &Variable,
    by_reference: &HashMap<u32, &Variable>,
    f: &mut Findings,
) {
    let at = format!("variable \"{}\"", v.name());
    check_causality(v, &at, f);
    check_type(md, v, &at, f);
    check_dimensions(v, by_reference, &at, f);
    let (min, max) = v.range();
    if let (Some(lo), Some(hi)) = (min, max)
        && lo > hi
    {
        f.warn(S247, &at, format!("min {lo} is greater than max {hi}"));
    }
    for s in v.numeric_start().unwrap_or_default() {
        if min.is_some_and(|lo| s < lo) || max.is_some_and(|hi| s > hi) {
            f.warn(
                S247,
                &at,
                format!("start {s} is outside [{min:?}, {max:?}]"),
            );
            break;
        }
    }
    let missing = |vr: u32| !by_reference.contains_key(&vr);
    if let Some(state) = v.derivative()
        && missing(state)
    {
        f.error(
            S247,
            &at,
            format!("derivative {state} is no variable's value reference"),
        );
    }
    if let Some(previous) = v.previous() {
        if missing(previous) {
            f.error(
                S247,
                &at,
                format!("previous {previous} is no variable's value reference"),
            );
        } else if v.clocks().is_none() || v.variability() != Variability::Discrete {
            f.warn(
                S247,
                &at,
                "only a discrete clocked variable may have previous",
            );
        }
    }
    for &clock in v.clocks().unwrap_or_default() {
        match by_reference.get(&clock) {
            None => f.error(
                S247,
                &at,
                format!("clocks names {clock}, no variable's value reference"),
            ),
            Some(c) if c.kind() != VariableKind::Clock => {
                f.warn(
                    S247,
                    &at,
                    format!("clocks names {clock} (\"{}\"), which is no Clock", c.name()),
                );
            }
            Some(_) => {}
        }
    }
}

/// Causality, variability, initial and start (FMI 3.0 section 2.4.7 and its tables).
fn check_causality(v: &Variable, at: &str, f: &mut Findings) {
    use Causality as C;
    use Variability as V;
    let (causality, variability) = (v.causality(), v.variability());
    let allowed = matches!(
        (causality, variability),
        (
            C::Parameter | C::CalculatedParameter | C::StructuralParameter,
            V::Fixed | V::Tunable
        ) | (C::Input, V::Discrete | V::Continuous)
            | (C::Output, V::Constant | V::Discrete | V::Continuous)
            | (C::Local, _)
            | (C::Independent, V::Continuous)
    );
    if !allowed {
        f.warn(
            S247,
            at,
            format!("causality {causality} with variability {variability:?} is not allowed"),
        );
    }
    if variability == V::Continuous && !v.kind().is_float() {
        f.warn(
            S247,
            at,
            "only Float32 and Float64 variables can be continuous",
        );
    }
    if v.kind() == VariableKind::Clock && !matches!(causality, C::Input | C::Output | C::Local) {
        f.warn(S247, at, "a Clock must be an input, an output or local");
    }
    check_start(v, at, f);
}

impl Fmi3Description {
    /// `(unit, displayUnit)` of a float variable, each taken from its declared type where the
    /// variable gives none (FMI 3.0 section 2.4.4: a type's attributes are its variables'
    /// defaults).
    pub fn unit_of<'a>(&'a self, v: &'a Variable) -> (Option<&'a str>, Option<&'a str>) {
        let (unit, display_unit) = v.unit();
        let declared = v.declared_type();
        let definition =
            declared.and_then(|d| type_definitions(self).iter().find(|t| type_name(t) == d));
        let (type_unit, type_display) = match definition {
            Some(TypeDefinition::Float64(t)) => (t.unit.as_deref(), t.display_unit.as_deref()),
            Some(TypeDefinition::Float32(t)) => (t.unit.as_deref(), t.display_unit.as_deref()),
            _ => (None, None),
        };
        (unit.or(type_unit), display_unit.or(type_display))
    }
}

fn check_type(md: &Fmi3Description, v: &Variable, at: &str, f: &mut Findings) {
    let declared = v.declared_type();
    let definition = declared.and_then(|d| type_definitions(md).iter().find(|t| type_name(t) == d));
    // A variable without a unit has the unit of its declared type (its displayUnit is checked
    // where it is written: on the variable here, on the type with the type definitions).
    let (unit, _) = md.unit_of(v);
    check_unit(md, unit, v.unit().1, at, f);
    let Some(declared) = declared else {
        return;
    };
    match definition {
        None => f.warn(
            S244,
            at,
            format!("declaredType \"{declared}\" is not defined"),
        ),
        Some(t) if type_kind(t) != v.kind() => f.warn(
            S244,
            at,
            format!(
                "declaredType \"{declared}\" is a {:?} type, the variable a {:?}",
                type_kind(t),
                v.kind()
            ),
        ),
        Some(_) => {}
    }
}

/// Arrays (FMI 3.0 section 2.4.7, "Dimension" and structural parameters): each `<Dimension>`
/// has a fixed `start` or the value reference of a UInt64 structural parameter or constant; the
/// importer reads the size from it, so a reference it cannot read is an error.
fn check_dimensions(
    v: &Variable,
    by_reference: &HashMap<u32, &Variable>,
    at: &str,
    f: &mut Findings,
) {
    if v.causality() == Causality::StructuralParameter && !v.dimensions().is_empty() {
        f.warn(S247, at, "a structural parameter cannot have a Dimension");
    }
    let mut size = Some(1u64);
    for d in v.dimensions() {
        match d {
            Dimension::Fixed(0) => {
                f.warn(
                    S247,
                    at,
                    "a Dimension with start 0: sizes start larger than 0",
                );
                size = size.map(|_| 0);
            }
            Dimension::Fixed(n) => size = size.and_then(|s| s.checked_mul(*n)),
            Dimension::Variable(vr) => {
                // The size the structural parameter starts with.
                let start = (by_reference.get(vr))
                    .filter(|p| p.kind() == VariableKind::UInt64)
                    .and_then(|p| p.numeric_start())
                    .and_then(|s| s.first().copied());
                size = size.zip(start).map(|(s, n)| s.saturating_mul(n as u64));
                check_dimension_reference(*vr, by_reference, at, f);
            }
        }
    }
    if let (Some(size), Some(count)) = (size, v.start_len())
        && count as u64 != size
        && count != 1
    {
        f.warn(
            S247,
            at,
            format!("{count} start values for an array of {size} elements"),
        );
    }
}

/// `initial` and `start` by causality (FMI 3.0 section 2.4.7).
fn check_start(v: &Variable, at: &str, f: &mut Findings) {
    use Causality as C;
    let causality = v.causality();
    let initial = effective_initial(v);
    let has_start = v.start_len().is_some();
    match causality {
        C::Parameter | C::StructuralParameter if initial != Some(Initial::Exact) => {
            f.warn(
                S247,
                at,
                format!("a {causality} must have initial=\"exact\""),
            );
        }
        C::CalculatedParameter if initial == Some(Initial::Exact) => {
            f.warn(
                S247,
                at,
                "a calculatedParameter cannot have initial=\"exact\"",
            );
        }
        C::Independent => {
            if !v.kind().is_float() {
                f.warn(
                    S247,
                    at,
                    "the independent variable must be a floating point variable",
                );
            }
            if has_start || v.declared_initial().is_some() {
                f.warn(
                    S247,
                    at,
                    "the independent variable has neither start nor initial",
                );
            }
        }
        _ => {}
    }
    let needs_start = matches!(initial, Some(Initial::Exact | Initial::Approx))
        || causality == C::Input
        || causality == C::StructuralParameter;
    let clocked = v.clocks().is_some() || v.kind() == VariableKind::Clock;
    if needs_start && !has_start && !clocked && causality != C::Independent {
        f.warn(
            S247,
            at,
            "start value is required (initial exact/approx, input or structural parameter)",
        );
    }
    if initial == Some(Initial::Calculated) && has_start {
        f.warn(
            S247,
            at,
            "start value is not allowed with initial=\"calculated\"",
        );
    }
}

/// A `<Dimension valueReference>`: the UInt64 structural parameter or constant holding a size.
fn check_dimension_reference(
    vr: u32,
    by_reference: &HashMap<u32, &Variable>,
    at: &str,
    f: &mut Findings,
) {
    let Some(p) = by_reference.get(&vr) else {
        f.error(
            S247,
            at,
            format!("Dimension names {vr}, no variable's value reference"),
        );
        return;
    };
    if p.kind() != VariableKind::UInt64 {
        f.error(
            S247,
            at,
            format!(
                "Dimension names {vr} (\"{}\"), a {:?}: a size is a UInt64",
                p.name(),
                p.kind()
            ),
        );
    } else if !(p.causality() == Causality::StructuralParameter
        || p.variability() == Variability::Constant)
    {
        f.warn(
            S247,
            at,
            format!(
                "Dimension names {vr} (\"{}\"), neither a structural parameter nor a constant",
                p.name()
            ),
        );
    } else if p
        .numeric_start()
        .is_none_or(|s| s.first().is_none_or(|&x| x <= 0.0))
    {
        f.warn(
            S247,
            at,
            format!(
                "Dimension names {vr} (\"{}\"), whose start is not larger than 0",
                p.name()
            ),
        );
    }
}

//! The FMI side of a model's [`ParameterTable`]: one variable per [`ParameterSpec`], declared by its kind
//! (Real, Integer, Boolean, Enumeration, String), with its unit, display unit, range, start value,
//! variability and the tagged description (`[E; fittable] ...`, see `parameter_table`). Generic over
//! the table: used by the plant and rig FMUs (through `pam_arm_fmi::declare_plant_variables`) and by the
//! controller FMU. It lived in the plant's interface crate, then in the exporter (issue 18): here
//! every user reaches it without linking the FMU glue.

use crate::{BoolVar, IntVar, InterfaceBuilder, RealAttributes, RealVar, StrVar, Values};
use model_description::{Causality, Variability as FmiVariability};
use parameter_table::{Kind, ParameterSpec, ParameterTable, Variability};

/// The FMU variable of one table parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParameterVar {
    Real(RealVar),
    Integer(IntVar),
    Boolean(BoolVar),
    /// An Enumeration (its value is the 1-based item number, as in the table).
    Enumeration(IntVar),
    String(StrVar),
}

/// Declares the Enumeration types the table uses (each once, in order of first use).
pub fn declare_enumeration_types<C>(b: &mut InterfaceBuilder, table: &ParameterTable<C>) {
    let mut declared: Vec<&str> = Vec::new();
    for spec in table.specs() {
        if let Kind::Enumeration(ty) = spec.kind
            && !declared.contains(&ty.name)
        {
            declared.push(ty.name);
            b.enumeration(ty.name, ty.description, ty.items);
        }
    }
}

/// Declares one parameter (causality `parameter`); `default_text` is the start of a String.
pub fn declare_parameter(
    b: &mut InterfaceBuilder,
    spec: &ParameterSpec,
    default_text: Option<&str>,
) -> ParameterVar {
    let variability = match spec.variability {
        Variability::Fixed => FmiVariability::Fixed,
        Variability::Tunable => FmiVariability::Tunable,
    };
    let description = spec.tagged_description();
    let name = &spec.name;
    let parameter = Causality::Parameter;
    match spec.kind {
        Kind::Real => ParameterVar::Real(b.real(
            name,
            &description,
            parameter,
            variability,
            Some(spec.default),
            RealAttributes {
                unit: (!spec.unit.is_empty()).then_some(spec.unit),
                display_unit: spec.display_unit,
                min: Some(spec.min),
                max: Some(spec.max),
                nominal: None,
            },
        )),
        Kind::Integer => ParameterVar::Integer(b.integer(
            name,
            &description,
            parameter,
            variability,
            Some(spec.default as i32),
            Some((
                spec.min.max(f64::from(i32::MIN)) as i32,
                spec.max.min(f64::from(i32::MAX)) as i32,
            )),
        )),
        Kind::Boolean => ParameterVar::Boolean(b.boolean(
            name,
            &description,
            parameter,
            variability,
            Some(spec.default != 0.0),
        )),
        Kind::Enumeration(ty) => ParameterVar::Enumeration(b.enumeration_variable(
            name,
            &description,
            parameter,
            variability,
            ty.name,
            spec.default as i32,
        )),
        Kind::String => ParameterVar::String(b.string(
            name,
            &description,
            parameter,
            variability,
            Some(default_text.unwrap_or("")),
        )),
    }
}

/// Declares every parameter of `table` (Enumeration types first), in table order.
pub fn declare_table<C>(
    b: &mut InterfaceBuilder,
    table: &ParameterTable<C>,
) -> Vec<(String, ParameterVar)> {
    declare_enumeration_types(b, table);
    table
        .specs()
        .map(|spec| {
            let var = declare_parameter(b, spec, table.default_text(&spec.name));
            (spec.name.to_string(), var)
        })
        .collect()
}

/// The numeric value of a parameter variable as the table counts it (`None` for a String).
pub fn numeric_value(values: &Values, var: ParameterVar) -> Option<f64> {
    Some(match var {
        ParameterVar::Real(v) => values.real(v),
        ParameterVar::Integer(v) | ParameterVar::Enumeration(v) => f64::from(values.integer(v)),
        ParameterVar::Boolean(v) => f64::from(u8::from(values.boolean(v))),
        ParameterVar::String(_) => return None,
    })
}

/// The text of a String parameter variable.
pub fn text_value(values: &Values, var: ParameterVar) -> Option<&str> {
    match var {
        ParameterVar::String(v) => Some(values.string(v)),
        _ => None,
    }
}

//! The units the project's FMUs declare, with their SI base units and display units.

use model_description::{BaseUnit, DisplayUnit, Unit};

/// The units the project's FMUs use: name, SI base-unit exponents (kg, m, s, A, K, rad), factor
/// (value_SI = factor · value) and display units (name, factor, offset). A unit outside it is declared by
/// name only.
type DisplayUnitEntry = (&'static str, f64, Option<f64>);
type UnitEntry = (
    &'static str,
    [i32; 6],
    Option<f64>,
    &'static [DisplayUnitEntry],
);
const UNIT_CATALOGUE: &[UnitEntry] = {
    const DEG: f64 = 180.0 / std::f64::consts::PI;
    &[
        ("s", [0, 0, 1, 0, 0, 0], None, &[]),
        ("Hz", [0, 0, -1, 0, 0, 0], None, &[]),
        ("m", [0, 1, 0, 0, 0, 0], None, &[("mm", 1000.0, None)]),
        ("m2", [0, 2, 0, 0, 0, 0], None, &[]),
        ("m3", [0, 3, 0, 0, 0, 0], None, &[]),
        ("kg", [1, 0, 0, 0, 0, 0], None, &[]),
        ("kg.m2", [1, 2, 0, 0, 0, 0], None, &[]),
        ("rad", [0, 0, 0, 0, 0, 1], None, &[("deg", DEG, None)]),
        ("rad/s", [0, 0, -1, 0, 0, 1], None, &[("deg/s", DEG, None)]),
        (
            "rad/s2",
            [0, 0, -2, 0, 0, 1],
            None,
            &[("deg/s2", DEG, None)],
        ),
        ("1/s", [0, 0, -1, 0, 0, 0], None, &[]),
        ("Pa/s", [1, -1, -3, 0, 0, 0], None, &[("bar/s", 1e-5, None)]),
        (
            "Pa",
            [1, -1, -2, 0, 0, 0],
            None,
            &[("bar", 1e-5, None), ("kPa", 1e-3, None)],
        ),
        ("N", [1, 1, -2, 0, 0, 0], None, &[]),
        ("N/m", [1, 0, -2, 0, 0, 0], None, &[]),
        ("N.m", [1, 2, -2, 0, 0, 0], None, &[]),
        ("N.m.s/rad", [1, 2, -1, 0, 0, -1], None, &[]),
        ("N.m/rad", [1, 2, -2, 0, 0, -1], None, &[]),
        (
            "K",
            [0, 0, 0, 0, 1, 0],
            None,
            &[("degC", 1.0, Some(-273.15))],
        ),
        ("V", [1, 2, -3, -1, 0, 0], None, &[]),
        ("V/rad", [1, 2, -3, -1, 0, -1], None, &[]),
        ("V/deg", [1, 2, -3, -1, 0, -1], Some(DEG), &[]),
        ("m3/(s.Pa)", [-1, 4, 1, 0, 0, 0], None, &[]),
        ("1", [0, 0, 0, 0, 0, 0], None, &[]),
        ("kg/m3", [1, -3, 0, 0, 0, 0], None, &[]),
        ("J/(kg.K)", [0, 2, -2, 0, -1, 0], None, &[]),
        ("m3/s", [0, 3, -1, 0, 0, 0], None, &[]),
        ("kg/s", [1, 0, -1, 0, 0, 0], None, &[]),
        ("Pa.s/kg", [0, -1, -1, 0, 0, 0], None, &[]),
    ]
};

/// A unit of [`UNIT_CATALOGUE`] with its BaseUnit and DisplayUnits (None outside the catalogue).
pub fn si_unit(name: &str) -> Option<Unit> {
    let (_, exponents, factor, displays) = UNIT_CATALOGUE.iter().find(|(n, ..)| *n == name)?;
    let exponent = |e: i32| (e != 0).then_some(e);
    let [kg, m, s, ampere, kelvin, rad] = exponents.map(exponent);
    let base_unit = BaseUnit {
        kg,
        m,
        s,
        ampere,
        kelvin,
        rad,
        factor: *factor,
        ..Default::default()
    };
    let display_units = displays
        .iter()
        .map(|(name, factor, offset)| DisplayUnit {
            name: (*name).into(),
            factor: Some(*factor),
            offset: *offset,
        })
        .collect();
    Some(Unit {
        name: name.into(),
        base_unit: Some(base_unit),
        display_units,
    })
}

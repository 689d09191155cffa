//! SSV parameter sets (SSP 1.0, `SystemStructureParameterValues`), read strictly: nothing in the
//! file is silently ignored (issue 20 findings 2 and 3).
//!
//! Refused, with the line and column: text that is not XML, a root that is not `ParameterSet`, a
//! `Parameter` without a `name`, without a value element or with two, a value element without
//! `value`, the same name twice, an element SSP 1.0 does not define there, and a `unit` that
//! the file's `Units` does not define. A Real's `unit` is resolved to its [`Unit`] (SI base
//! exponents, factor, offset); converting it to the FMU variable's unit is the engine's job
//! ([`convert_unit`]), which refuses different dimensions.

use model_description::{BaseUnit, Unit};
use quick_xml::Reader;
use quick_xml::events::{BytesStart, Event};

use crate::{Error, Result, SspType};

/// One parameter of a parameter set.
#[derive(Debug, Clone, PartialEq)]
pub struct SsvParameter {
    pub name: String,
    pub value_type: SspType,
    pub value: String,
    /// A Real's `unit`, resolved through the file's `Units`.
    pub unit: Option<Unit>,
    /// Line of the `Parameter` element (1-based).
    pub line: usize,
}

fn attribute(element: &BytesStart, name: &str) -> Option<String> {
    element
        .attributes()
        .filter_map(|a| a.ok())
        .find(|a| a.key.local_name().as_ref() == name.as_bytes())
        .and_then(|a| a.unescape_value().ok().map(|v| v.into_owned()))
}

/// Line and column (1-based) of byte `offset` of `text`.
fn position(text: &str, offset: usize) -> (usize, usize) {
    let before = &text.as_bytes()[..offset.min(text.len())];
    let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
    let column = before.iter().rev().take_while(|&&b| b != b'\n').count() + 1;
    (line, column)
}

struct Pending {
    name: String,
    line: usize,
    column: usize,
    value: Option<(SspType, String, Option<String>)>,
}

/// Parses an `.ssv` document (or an inline `ssv:ParameterSet`) strictly; see the module docs.
pub fn read_ssv(xml: &str) -> Result<Vec<SsvParameter>> {
    let mut reader = Reader::from_str(xml);
    let mut stack: Vec<String> = Vec::new();
    let mut parameters: Vec<(SsvParameter, Option<String>, (usize, usize))> = Vec::new();
    let mut pending: Option<Pending> = None;
    let mut units: Vec<Unit> = Vec::new();
    let mut saw_root = false;
    loop {
        let at = reader.buffer_position() as usize;
        let event = reader.read_event().map_err(|e| {
            let (line, column) = position(xml, reader.buffer_position() as usize);
            Error::System(format!(
                "line {line}, column {column}: not a parameter set: {e}"
            ))
        })?;
        let (line, column) = position(xml, at);
        let bad = |reason: String| Error::System(format!("line {line}, column {column}: {reason}"));
        let (element, empty) = match &event {
            Event::Start(e) => (e.clone(), false),
            Event::Empty(e) => (e.clone(), true),
            Event::End(_) => {
                if stack.pop().as_deref() == Some("Parameter") {
                    finish(pending.take(), &mut parameters, &bad)?;
                }
                continue;
            }
            Event::Text(t) if !t.iter().all(u8::is_ascii_whitespace) => {
                return Err(bad("text outside any element".into()));
            }
            Event::Eof => break,
            Event::DocType(_) => return Err(bad(crate::DOCTYPE_REFUSED.into())),
            _ => continue,
        };
        let name = String::from_utf8_lossy(element.local_name().as_ref()).into_owned();
        let attributes = element.attributes().with_checks(false).count();
        if attributes > model_description::MAX_ATTRIBUTES_PER_ELEMENT {
            return Err(bad(format!(
                "element `{name}` has {attributes} attributes, more than the limit of {}",
                model_description::MAX_ATTRIBUTES_PER_ELEMENT
            )));
        }
        let parent = stack.last().map(String::as_str);
        match (parent, name.as_str()) {
            (None, "ParameterSet") => saw_root = true,
            (None, other) => {
                return Err(bad(format!(
                    "the root element is `{other}`, not an SSV `ParameterSet`"
                )));
            }
            (Some("ParameterSet"), "Parameters" | "Units" | "Annotations") => {}
            (Some("Parameters"), "Parameter") => {
                let name = attribute(&element, "name")
                    .ok_or_else(|| bad("a Parameter without a `name`".into()))?;
                pending = Some(Pending {
                    name,
                    line,
                    column,
                    value: None,
                });
            }
            (Some("Parameter"), value_element) => {
                let Some(value_type) = SspType::parse(value_element) else {
                    if value_element == "Annotations" {
                        stack.push(name);
                        skip(&mut reader, empty, &mut stack)?;
                        continue;
                    }
                    return Err(bad(format!("`{value_element}` is not a value of SSP 1.0")));
                };
                let current = pending.as_mut().expect("inside a Parameter");
                if current.value.is_some() {
                    return Err(bad(format!("parameter `{}` has two values", current.name)));
                }
                let value = attribute(&element, "value").ok_or_else(|| {
                    bad(format!(
                        "parameter `{}`: {value_element} without `value`",
                        current.name
                    ))
                })?;
                let unit = attribute(&element, "unit");
                if unit.is_some() && value_type != SspType::Real {
                    return Err(bad(format!(
                        "parameter `{}`: a unit on a {value_element}",
                        current.name
                    )));
                }
                current.value = Some((value_type, value, unit));
            }
            (Some("Units"), "Unit") => {
                let unit_name = attribute(&element, "name")
                    .ok_or_else(|| bad("a Unit without a `name`".into()))?;
                units.push(Unit {
                    name: unit_name,
                    ..Default::default()
                });
            }
            (Some("Unit"), "BaseUnit") => {
                let unit = units.last_mut().expect("inside a Unit");
                unit.base_unit = Some(base_unit(&element).map_err(&bad)?);
            }
            (Some(_), "Annotations" | "Annotation") => {}
            (Some(parent), other) => {
                if stack.iter().any(|s| s == "Annotations") {
                } else {
                    return Err(bad(format!(
                        "`{other}` is not an element of `{parent}` in SSP 1.0"
                    )));
                }
            }
        }
        if empty {
            if name == "Parameter" {
                finish(pending.take(), &mut parameters, &bad)?;
            }
        } else {
            stack.push(name);
        }
    }
    if !saw_root {
        return Err(Error::System(
            "not a parameter set: no `ParameterSet` element".into(),
        ));
    }
    resolve(parameters, &units)
}

/// Skips an element's content (annotations are another tool's business).
fn skip(reader: &mut Reader<&[u8]>, empty: bool, stack: &mut Vec<String>) -> Result<()> {
    if empty {
        stack.pop();
        return Ok(());
    }
    let mut depth = 1;
    while depth > 0 {
        match reader
            .read_event()
            .map_err(|e| Error::System(format!("not a parameter set: {e}")))?
        {
            Event::Start(_) => depth += 1,
            Event::End(_) => depth -= 1,
            Event::Eof => break,
            _ => {}
        }
    }
    stack.pop();
    Ok(())
}

fn finish(
    pending: Option<Pending>,
    parameters: &mut Vec<(SsvParameter, Option<String>, (usize, usize))>,
    bad: &dyn Fn(String) -> Error,
) -> Result<()> {
    let Some(pending) = pending else {
        return Ok(());
    };
    let Some((value_type, value, unit)) = pending.value else {
        let _ = bad;
        return Err(Error::System(format!(
            "line {}, column {}: parameter `{}` has no value",
            pending.line, pending.column, pending.name
        )));
    };
    if let Some((earlier, _, _)) = parameters.iter().find(|(p, _, _)| p.name == pending.name) {
        return Err(Error::System(format!(
            "line {}, column {}: parameter `{}` is given twice (also at line {})",
            pending.line, pending.column, pending.name, earlier.line
        )));
    }
    parameters.push((
        SsvParameter {
            name: pending.name,
            value_type,
            value,
            unit: None,
            line: pending.line,
        },
        unit,
        (pending.line, pending.column),
    ));
    Ok(())
}

fn resolve(
    parameters: Vec<(SsvParameter, Option<String>, (usize, usize))>,
    units: &[Unit],
) -> Result<Vec<SsvParameter>> {
    parameters
        .into_iter()
        .map(|(mut parameter, unit, (line, column))| {
            if let Some(unit) = unit {
                let found = units.iter().find(|u| u.name == unit).ok_or_else(|| {
                    let defined: Vec<&str> = units.iter().map(|u| u.name.as_str()).collect();
                    Error::System(format!(
                        "line {line}, column {column}: parameter `{}`: unit `{unit}` is not defined in the file's Units ({})",
                        parameter.name,
                        if defined.is_empty() { "none".to_string() } else { defined.join(", ") }
                    ))
                })?;
                parameter.unit = Some(found.clone());
            }
            Ok(parameter)
        })
        .collect()
}

fn base_unit(element: &BytesStart) -> std::result::Result<BaseUnit, String> {
    let exponent = |key: &str| -> std::result::Result<Option<i32>, String> {
        attribute(element, key)
            .map(|t| {
                t.trim()
                    .parse::<i32>()
                    .map_err(|_| format!("BaseUnit {key}=\"{t}\" is not an integer"))
            })
            .transpose()
    };
    let number = |key: &str| -> std::result::Result<Option<f64>, String> {
        attribute(element, key)
            .map(|t| match t.trim().parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(format!("BaseUnit {key}=\"{t}\" is not a finite number")),
            })
            .transpose()
    };
    Ok(BaseUnit {
        kg: exponent("kg")?,
        m: exponent("m")?,
        s: exponent("s")?,
        ampere: exponent("A")?,
        kelvin: exponent("K")?,
        mol: exponent("mol")?,
        cd: exponent("cd")?,
        rad: exponent("rad")?,
        factor: number("factor")?,
        offset: number("offset")?,
    })
}

fn exponents(base: &BaseUnit) -> [i32; 8] {
    [
        base.kg,
        base.m,
        base.s,
        base.ampere,
        base.kelvin,
        base.mol,
        base.cd,
        base.rad,
    ]
    .map(|e| e.unwrap_or(0))
}

/// Converts `value` in the SSV's `from` unit to the FMU variable's unit `to` (its name and, when the
/// FMU defines it, its definition): through SI, `v_SI = factor v + offset`. Refused when a unit has
/// no BaseUnit (and the names differ) or the dimensions differ.
pub fn convert_unit(
    value: f64,
    from: &Unit,
    to_name: Option<&str>,
    to: Option<&Unit>,
) -> std::result::Result<f64, String> {
    if to_name == Some(from.name.as_str())
        && to.is_none_or(|t| t.base_unit == from.base_unit || from.base_unit.is_none())
    {
        return Ok(value);
    }
    let Some(to_name) = to_name else {
        return Err(format!(
            "the value is in `{}` but the variable declares no unit",
            from.name
        ));
    };
    let (Some(from_base), Some(to_base)) = (&from.base_unit, to.and_then(|t| t.base_unit.as_ref()))
    else {
        return Err(format!(
            "`{}` cannot be converted to the variable's `{to_name}`: a BaseUnit is missing",
            from.name
        ));
    };
    if exponents(from_base) != exponents(to_base) {
        return Err(format!(
            "`{}` and the variable's `{to_name}` are of different dimensions",
            from.name
        ));
    }
    let si = from_base.factor.unwrap_or(1.0) * value + from_base.offset.unwrap_or(0.0);
    Ok((si - to_base.offset.unwrap_or(0.0)) / to_base.factor.unwrap_or(1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEAD: &str = r#"<?xml version="1.0"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="p">"#;

    fn set(body: &str) -> String {
        format!("{HEAD}\n{body}\n</ssv:ParameterSet>")
    }

    /// Finding 2 of issue 20: files that are not SSVs and malformed parameters were accepted.
    #[test]
    fn bug2_what_is_not_a_parameter_set_is_refused_with_its_place() {
        for (text, needle) in [
            (String::new(), "no `ParameterSet`"),
            ("hello world".to_string(), "text outside any element"),
            ("<foo/>".to_string(), "the root element is `foo`"),
            (
                set(r#"<ssv:Parameters><ssv:Parameter name="a.b"/></ssv:Parameters>"#),
                "line 3, column 17: parameter `a.b` has no value",
            ),
            (
                set(
                    r#"<ssv:Parameters><ssv:Parameter name="a.b"><ssv:Real value="1"/><ssv:Real value="2"/></ssv:Parameter></ssv:Parameters>"#,
                ),
                "has two values",
            ),
            (
                set(
                    "<ssv:Parameters>\n<ssv:Parameter name=\"a.b\"><ssv:Real value=\"1\"/></ssv:Parameter>\n<ssv:Parameter name=\"a.b\"><ssv:Real value=\"2\"/></ssv:Parameter></ssv:Parameters>",
                ),
                "line 5, column 1: parameter `a.b` is given twice (also at line 4)",
            ),
            (
                set(
                    r#"<ssv:Parameters><ssv:Parameter name="a.b"><ssv:Real/></ssv:Parameter></ssv:Parameters>"#,
                ),
                "Real without `value`",
            ),
            (
                set(
                    r#"<ssv:Parameters><ssv:Parameter><ssv:Real value="1"/></ssv:Parameter></ssv:Parameters>"#,
                ),
                "without a `name`",
            ),
            (
                set(
                    r#"<ssv:Parameters><ssv:Parameter name="a.b"><ssv:Float value="1"/></ssv:Parameter></ssv:Parameters>"#,
                ),
                "`Float` is not a value",
            ),
            (
                set(
                    r#"<ssv:Parameters><ssv:Parameter name="a.b"><ssv:Real value="1" unit="deg"/></ssv:Parameter></ssv:Parameters>"#,
                ),
                "unit `deg` is not defined in the file's Units (none)",
            ),
        ] {
            let error = read_ssv(&text).unwrap_err().to_string();
            assert!(error.contains(needle), "{text:?}: {error}");
        }
    }

    /// Finding 12 of issue 20: no limit on attributes (quadratic); refused above 256.
    #[test]
    fn bug12_too_many_attributes_are_refused() {
        let many: String = (0..300).map(|k| format!(" a{k}=\"1\"")).collect();
        let text = set(&format!("<ssv:Parameters{many}/>"));
        let error = read_ssv(&text).unwrap_err().to_string();
        assert!(
            error.contains("has 300 attributes, more than the limit of 256"),
            "{error}"
        );
        let ssd = format!("<ssd:SystemStructureDescription{many} version=\"1.0\"/>");
        let error = crate::read_ssd_text(&ssd, &|_| Ok(String::new()))
            .unwrap_err()
            .to_string();
        assert!(
            error.contains("has 301 attributes, more than the limit of 256"),
            "{error}"
        );
    }

    /// Finding 3 of issue 20: `unit="deg"` was ignored (1 deg set as 1 rad).
    #[test]
    fn bug3_a_unit_is_resolved_and_converted_or_refused() {
        let text = set(
            r#"<ssv:Parameters><ssv:Parameter name="plant.axis[2].initial_angle"><ssv:Real value="90" unit="deg"/></ssv:Parameter></ssv:Parameters>
<ssv:Units><ssv:Unit name="deg"><ssv:BaseUnit rad="1" factor="0.017453292519943295"/></ssv:Unit></ssv:Units>"#,
        );
        let parameters = read_ssv(&text).unwrap();
        let deg = parameters[0].unit.clone().unwrap();
        let rad = Unit {
            name: "rad".into(),
            base_unit: Some(BaseUnit {
                rad: Some(1),
                ..Default::default()
            }),
            ..Default::default()
        };
        let value = convert_unit(90.0, &deg, Some("rad"), Some(&rad)).unwrap();
        assert!((value - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        let metre = Unit {
            name: "m".into(),
            base_unit: Some(BaseUnit {
                m: Some(1),
                ..Default::default()
            }),
            ..Default::default()
        };
        assert!(
            convert_unit(1.0, &deg, Some("m"), Some(&metre))
                .unwrap_err()
                .contains("different dimensions")
        );
        assert!(
            convert_unit(1.0, &deg, None, None)
                .unwrap_err()
                .contains("declares no unit")
        );
        assert!(
            convert_unit(1.0, &deg, Some("rad"), None)
                .unwrap_err()
                .contains("BaseUnit is missing")
        );
        assert_eq!(convert_unit(2.0, &rad, Some("rad"), None).unwrap(), 2.0);
    }
}

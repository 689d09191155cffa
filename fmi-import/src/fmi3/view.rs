//! The scalar view of an FMI 3.0 description: the variables as the engine, the SSP checks and the
//! dependency graph see every FMU, in the shape of an FMI 2.0 [`ModelDescription`] (one
//! `ScalarVariable` per scalar and per array element, `ModelStructure/Outputs` by index), with
//! an [`Element`] per view variable saying which FMI 3.0 variable, type and element it is.
//!
//! Mapping: Float64 and Float32 are Real; Int8..UInt64 and Enumeration are Integer (an FMI 2.0
//! view of the value, the engine keeps every number as f64; the access stays the variable's own
//! type); Boolean is Boolean; String and Binary are String (neither is a numeric port). An array
//! variable `x` of dimensions (n) is `x[1]`..`x[n]`, of (n, m) `x[1,1]`, `x[1,2]`, .. (row major,
//! FMI 3.0 section 2.4.7.6 serialises arrays that way); every element has the array's value
//! reference. A dimension given by a structural parameter (or constant) takes that variable's
//! start value: pamsim does not enter Configuration Mode, so structural parameters keep their
//! start values. Clocks are refused when the FMU is opened and are not in the view.

use std::collections::HashMap;

use model_description::fmi3_import::{Fmi3Description, Variable, VariableKind, schema};
use model_description::{
    BooleanType, Causality, CoSimulation, DefaultExperiment, Initial, IntegerType,
    ModelDescription, ModelExchange, ModelStructure, RealType, ScalarVariable, StringType, Unit,
    Unknown, Variability, VariableType,
};

use crate::component::Access;

/// Which FMI 3.0 variable a view variable is, and which of its elements.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Element {
    /// The fmi3Get/fmi3Set functions of the variable.
    pub access: Access,
    pub value_reference: u32,
    /// The element's position in the array (0 for a scalar), row major.
    pub index: usize,
    /// The array's number of elements (1 for a scalar).
    pub count: usize,
}

/// The access functions of an FMI 3.0 variable kind (None: a Clock).
pub(crate) fn access_of(kind: VariableKind) -> Option<Access> {
    use VariableKind as K;
    Some(match kind {
        K::Float64 => Access::Float64,
        K::Float32 => Access::Float32,
        K::Int8 => Access::Int8,
        K::UInt8 => Access::UInt8,
        K::Int16 => Access::Int16,
        K::UInt16 => Access::UInt16,
        K::Int32 => Access::Int32,
        K::UInt32 => Access::UInt32,
        K::Int64 | K::Enumeration => Access::Int64,
        K::UInt64 => Access::UInt64,
        K::Boolean => Access::Boolean,
        K::String => Access::String,
        K::Binary => Access::Binary,
        K::Clock => return None,
    })
}

/// The sizes of a variable's dimensions; an unknown structural parameter is an error naming it.
fn dimensions(md: &Fmi3Description, variable: &Variable) -> Result<Vec<usize>, String> {
    variable
        .dimensions()
        .iter()
        .map(|dimension| match dimension {
            schema::Dimension::Fixed(size) => Ok(*size as usize),
            schema::Dimension::Variable(reference) => {
                let size = md
                    .variable_by_reference(*reference)
                    .and_then(|v| v.numeric_start())
                    .and_then(|s| s.first().copied());
                match size {
                    Some(size) if size >= 0.0 && size.fract() == 0.0 => Ok(size as usize),
                    _ => Err(format!(
                        "variable `{}`: its Dimension names value reference {reference}, which has no UInt64 start value",
                        variable.name()
                    )),
                }
            }
        })
        .collect()
}

/// The element names of `name` with dimensions `sizes`: `name` for a scalar, `name[i]`,
/// `name[i,j]` (1-based, row major) for arrays.
pub fn element_names(name: &str, sizes: &[usize]) -> Vec<String> {
    if sizes.is_empty() {
        return vec![name.to_string()];
    }
    let count: usize = sizes.iter().product();
    (0..count)
        .map(|flat| {
            let mut rest = flat;
            let mut indices = vec![0; sizes.len()];
            for (slot, size) in indices.iter_mut().zip(sizes).rev() {
                *slot = rest % size + 1;
                rest /= size;
            }
            let text: Vec<String> = indices.iter().map(usize::to_string).collect();
            format!("{name}[{}]", text.join(","))
        })
        .collect()
}

fn causality(causality: schema::Causality) -> Causality {
    use schema::Causality as C;
    match causality {
        C::Parameter | C::StructuralParameter => Causality::Parameter,
        C::CalculatedParameter => Causality::CalculatedParameter,
        C::Input => Causality::Input,
        C::Output => Causality::Output,
        C::Local | C::Dependent => Causality::Local,
        C::Independent => Causality::Independent,
    }
}

fn variability(variability: schema::Variability) -> Variability {
    use schema::Variability as V;
    match variability {
        V::Constant => Variability::Constant,
        V::Fixed => Variability::Fixed,
        V::Tunable => Variability::Tunable,
        V::Discrete => Variability::Discrete,
        V::Continuous => Variability::Continuous,
    }
}

fn initial(initial: schema::Initial) -> Initial {
    match initial {
        schema::Initial::Exact => Initial::Exact,
        schema::Initial::Approx => Initial::Approx,
        schema::Initial::Calculated => Initial::Calculated,
    }
}

/// The FMI 2.0-shaped value of element `k` of `variable`.
fn value_type(md: &Fmi3Description, variable: &Variable, k: usize) -> VariableType {
    let start = variable.numeric_start().and_then(|s| s.get(k).copied());
    let (min, max) = variable.range();
    match variable.kind() {
        VariableKind::Float64 | VariableKind::Float32 => {
            let nominal = match variable {
                Variable::Float64(v) => v.nominal,
                Variable::Float32(v) => v.nominal.map(f64::from),
                _ => None,
            };
            let (unit, display_unit) = md.unit_of(variable);
            VariableType::Real(RealType {
                unit: unit.map(str::to_string),
                display_unit: display_unit.map(str::to_string),
                min,
                max,
                nominal,
                start,
                ..RealType::default()
            })
        }
        VariableKind::Boolean => VariableType::Boolean(BooleanType {
            start: match variable {
                Variable::Boolean(v) => {
                    use model_description::fmi3_import::schema::InitializableVariableTrait;
                    v.start().and_then(|s| s.get(k).copied())
                }
                _ => None,
            },
            ..BooleanType::default()
        }),
        VariableKind::String | VariableKind::Binary => VariableType::String(StringType::default()),
        _ => {
            let int = |x: Option<f64>| {
                x.filter(|x| x.abs() <= f64::from(i32::MAX))
                    .map(|x| x as i32)
            };
            VariableType::Integer(IntegerType {
                min: int(min),
                max: int(max),
                start: int(start),
                ..IntegerType::default()
            })
        }
    }
}

/// The scalar view of `md` and its elements (one per view variable), or the reason it cannot
/// be made (a dimension that names no usable structural parameter).
pub fn scalar_view(md: &Fmi3Description) -> Result<(ModelDescription, Vec<Element>), String> {
    let mut variables = Vec::new();
    let mut elements = Vec::new();
    // The view indices (1-based) of each FMI 3.0 variable's elements, by value reference.
    let mut indices: HashMap<u32, Vec<u32>> = HashMap::new();
    for variable in &md.model_variables.variables {
        let Some(access) = access_of(variable.kind()) else {
            continue;
        };
        let sizes = dimensions(md, variable)?;
        let names = element_names(variable.name(), &sizes);
        let count = names.len();
        let reference = variable.value_reference();
        for (index, name) in names.into_iter().enumerate() {
            variables.push(ScalarVariable {
                name,
                value_reference: reference,
                description: None,
                causality: causality(variable.causality()),
                variability: variability(variable.variability()),
                initial: variable.declared_initial().map(initial),
                value: value_type(md, variable, index),
            });
            elements.push(Element {
                access,
                value_reference: reference,
                index,
                count,
            });
            indices
                .entry(reference)
                .or_default()
                .push(variables.len() as u32);
        }
    }
    let outputs = outputs(md, &indices);
    let view = ModelDescription {
        fmi_version: md.fmi_version.clone(),
        model_name: md.model_name.clone(),
        guid: md.instantiation_token.clone(),
        description: md.description.clone(),
        author: md.author.clone(),
        version: md.version.clone(),
        generation_tool: md.generation_tool.clone(),
        variable_naming_convention: md.variable_naming_convention.clone(),
        number_of_event_indicators: None,
        model_exchange: md.model_exchange.as_ref().map(|me| ModelExchange {
            model_identifier: me.model_identifier.clone(),
            can_get_and_set_fmu_state: me.can_get_and_set_fmu_state.unwrap_or(false),
            can_serialize_fmu_state: me.can_serialize_fmu_state.unwrap_or(false),
            ..ModelExchange::default()
        }),
        co_simulation: md.co_simulation.as_ref().map(|cs| CoSimulation {
            model_identifier: cs.model_identifier.clone(),
            can_get_and_set_fmu_state: cs.can_get_and_set_fmu_state.unwrap_or(false),
            can_serialize_fmu_state: cs.can_serialize_fmu_state.unwrap_or(false),
            can_handle_variable_communication_step_size: cs
                .can_handle_variable_communication_step_size
                .unwrap_or(false),
            ..CoSimulation::default()
        }),
        unit_definitions: units(md),
        type_definitions: Vec::new(),
        log_categories: Vec::new(),
        default_experiment: md.default_experiment.as_ref().map(|d| DefaultExperiment {
            start_time: d.start_time,
            stop_time: d.stop_time,
            tolerance: d.tolerance,
            step_size: d.step_size,
        }),
        model_variables: variables,
        model_structure: ModelStructure {
            outputs,
            ..ModelStructure::default()
        },
    };
    Ok((view, elements))
}

/// `ModelStructure/Output`s by view index, their dependencies (value references in FMI 3.0)
/// as the view indices of every element of each variable named.
fn outputs(md: &Fmi3Description, indices: &HashMap<u32, Vec<u32>>) -> Vec<Unknown> {
    let mut outputs = Vec::new();
    for unknown in &md.model_structure.unknowns {
        let schema::VariableDependency::Output(output) = unknown else {
            continue;
        };
        let dependencies = output.dependencies.as_ref().map(|list| {
            (list.0.iter())
                .flat_map(|r| indices.get(r).into_iter().flatten().copied())
                .collect::<Vec<u32>>()
        });
        for &index in indices.get(&output.value_reference).into_iter().flatten() {
            outputs.push(Unknown {
                index,
                dependencies: dependencies.clone(),
            });
        }
    }
    outputs
}

fn units(md: &Fmi3Description) -> Vec<Unit> {
    let Some(definitions) = &md.unit_definitions else {
        return Vec::new();
    };
    (definitions.units.iter())
        .map(|unit| Unit {
            name: unit.name.clone(),
            base_unit: unit
                .base_unit
                .as_ref()
                .map(|b| model_description::BaseUnit {
                    kg: b.kg,
                    m: b.m,
                    s: b.s,
                    ampere: b.ampere,
                    kelvin: b.kelvin,
                    mol: b.mol,
                    cd: b.cd,
                    rad: b.rad,
                    factor: b.factor,
                    offset: b.offset,
                }),
            // FMI 2.0 has no `inverse` display unit: those are left out of the view.
            display_units: (unit.display_units.iter())
                .filter(|d| d.inverse != Some(true))
                .map(|d| model_description::DisplayUnit {
                    name: d.name.clone(),
                    factor: d.factor,
                    offset: d.offset,
                })
                .collect(),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use model_description::BaseType;

    #[test]
    fn array_elements_are_named_one_based_row_major() {
        assert_eq!(element_names("x", &[]), ["x"]);
        assert_eq!(element_names("x", &[3]), ["x[1]", "x[2]", "x[3]"]);
        assert_eq!(
            element_names("m", &[2, 3]),
            ["m[1,1]", "m[1,2]", "m[1,3]", "m[2,1]", "m[2,2]", "m[2,3]"]
        );
        assert!(element_names("e", &[0]).is_empty());
    }

    #[test]
    fn the_view_flattens_arrays_and_maps_types_and_dependencies() {
        let xml = r#"<?xml version="1.0"?>
<fmiModelDescription fmiVersion="3.0" modelName="m" instantiationToken="{t}">
  <CoSimulation modelIdentifier="m" canGetAndSetFMUState="true"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <UInt64 name="n" valueReference="1" causality="structuralParameter" variability="fixed" start="2"/>
    <Float64 name="u" valueReference="2" causality="input" start="1 2"><Dimension valueReference="1"/></Float64>
    <Int8 name="k" valueReference="3" causality="output" variability="discrete"/>
    <Float32 name="y" valueReference="4" causality="output"><Dimension start="2"/><Dimension start="2"/></Float32>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="4" dependencies="2"/>
  </ModelStructure>
</fmiModelDescription>"#;
        let md = Fmi3Description::from_xml(xml).expect("parses");
        let (view, elements) = scalar_view(&md).expect("view");
        let names: Vec<&str> = view
            .model_variables
            .iter()
            .map(|v| v.name.as_str())
            .collect();
        assert_eq!(
            names,
            [
                "time", "n", "u[1]", "u[2]", "k", "y[1,1]", "y[1,2]", "y[2,1]", "y[2,2]"
            ]
        );
        assert_eq!(view.model_variables[3].value.base_type(), BaseType::Real);
        assert_eq!(view.model_variables[4].value.base_type(), BaseType::Integer);
        assert_eq!(view.model_variables[1].causality, Causality::Parameter);
        assert!(
            matches!(&view.model_variables[3].value, VariableType::Real(r) if r.start == Some(2.0))
        );
        assert_eq!(
            elements[6],
            Element {
                access: Access::Float32,
                value_reference: 4,
                index: 1,
                count: 4
            }
        );
        assert_eq!(elements[4].access, Access::Int8);
        let outputs = &view.model_structure.outputs;
        assert_eq!(outputs.len(), 5);
        assert_eq!(outputs[0].dependencies, Some(vec![]));
        assert_eq!(outputs[1].index, 6);
        assert_eq!(outputs[1].dependencies, Some(vec![3, 4]));
        assert!(view.co_simulation.unwrap().can_get_and_set_fmu_state);
    }

    #[test]
    fn a_variable_takes_unit_and_display_unit_from_its_declared_type() {
        let xml = r#"<?xml version="1.0"?>
<fmiModelDescription fmiVersion="3.0" modelName="m" instantiationToken="{t}">
  <CoSimulation modelIdentifier="m"/>
  <UnitDefinitions>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/><DisplayUnit name="per" inverse="true"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions><Float64Type name="angle" unit="rad" displayUnit="deg"/></TypeDefinitions>
  <ModelVariables>
    <Float64 name="a" valueReference="1" causality="output" declaredType="angle"/>
    <Float64 name="b" valueReference="2" causality="output" declaredType="angle" displayUnit="rad"/>
  </ModelVariables>
  <ModelStructure><Output valueReference="1"/><Output valueReference="2"/></ModelStructure>
</fmiModelDescription>"#;
        let md = Fmi3Description::from_xml(xml).expect("parses");
        let (view, _) = scalar_view(&md).expect("view");
        let units = |k: usize| match &view.model_variables[k].value {
            VariableType::Real(r) => (r.unit.clone(), r.display_unit.clone()),
            other => panic!("{other:?}"),
        };
        assert_eq!(units(0), (Some("rad".into()), Some("deg".into())));
        assert_eq!(units(1), (Some("rad".into()), Some("rad".into())));
        let rad = &view.unit_definitions[0];
        let names: Vec<&str> = rad.display_units.iter().map(|d| d.name.as_str()).collect();
        assert_eq!(
            names,
            ["deg"],
            "the inverse display unit has no FMI 2.0 form"
        );
    }
}

//! fmi3Get{type} and fmi3Set{type}: FMI 3.0 value references are mapped to the FMI 2.0 (base type,
//! value reference) of the shared values ([`model_description::fmi3::Fmi3ValueReferences`]), then
//! the FMI 2.0 instance code reads, checks and stores them. Variables are scalars: `nValues` must
//! equal `nValueReferences`.

use fmi_sys::fmi3::*;
use model_description::BaseType;
use model_description::fmi3::{Fmi3Target, Fmi3Type};

use crate::CoSimModel;
use crate::component::with_instance;
use crate::ffi::{OK, c_string, input_slice, output_slice, texts};
use crate::instance::{Refusal, check_integer, check_real};
use crate::state::Function;

/// Where an FMI 3.0 value reference points, for reading and writing.
#[derive(Clone, Copy)]
enum Slot {
    /// `time` (Float64).
    Time,
    /// The FMI 2.0 value reference of a variable of the table.
    Value(u32),
    /// Event indicator k of a Model Exchange FMU (Float64).
    EventIndicator(usize),
}

/// Where each value reference of `vrs` points. Refuses an unknown value reference or one of another
/// type, naming it.
fn targets<M: CoSimModel>(vrs: &[u32], kind: Fmi3Type) -> Result<Vec<Slot>, Refusal> {
    let references = M::interface().fmi3_value_references();
    vrs.iter()
        .map(|&vr| match references.target(vr) {
            None => Err(Refusal::error(format!(
                "unknown value reference {vr} (this FMU has 0..{})",
                references.len() - 1
            ))),
            Some(Fmi3Target::Time) if kind == Fmi3Type::Float64 => Ok(Slot::Time),
            Some(Fmi3Target::EventIndicator(k)) if kind == Fmi3Type::Float64 => {
                Ok(Slot::EventIndicator(k as usize))
            }
            Some(Fmi3Target::EventIndicator(k)) => Err(Refusal::error(format!(
                "value reference {vr} is the Float64 event indicator {}, not {}",
                k + 1,
                kind.name()
            ))),
            Some(Fmi3Target::Time) => Err(Refusal::error(format!(
                "value reference {vr} is the Float64 time, not {}",
                kind.name()
            ))),
            Some(Fmi3Target::Variable {
                kind: actual,
                base,
                value_reference,
            }) if actual != kind => {
                let name = M::interface()
                    .variable(base, value_reference)
                    .map_or("?", |v| v.name.as_str());
                Err(Refusal::error(format!(
                    "value reference {vr} is the {} variable {name}, not {}",
                    actual.name(),
                    kind.name()
                )))
            }
            Some(Fmi3Target::Variable {
                value_reference, ..
            }) => Ok(Slot::Value(value_reference)),
        })
        .collect()
}

fn scalars(n_vrs: usize, n_values: usize) -> Result<(), Refusal> {
    if n_vrs == n_values {
        Ok(())
    } else {
        Err(Refusal::error(format!(
            "nValues {n_values} is not nValueReferences {n_vrs}: every variable of this FMU is a scalar"
        )))
    }
}

macro_rules! getter {
    ($name:ident, $kind:expr, $label:literal, $c_type:ty, $field:ident, $convert:expr) => {
        /// `fmi3Get*`: values by value reference.
        ///
        /// # Safety
        /// `instance` as in [`with_instance`]; `vr` NULL or valid for `nvr`, `value` for `n_values`.
        pub unsafe fn $name<M: CoSimModel>(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            value: *mut $c_type,
            n_values: usize,
        ) -> fmi3Status {
            // SAFETY: forwarded contract.
            unsafe {
                with_instance::<M>(
                    instance,
                    Function::Get3(concat!("fmi3Get", $label)),
                    |comp| {
                        scalars(nvr, n_values)?;
                        let vrs = input_slice(vr, nvr, "valueReferences")?;
                        let out = output_slice(value, nvr, "values")?;
                        let targets = targets::<M>(vrs, $kind)?;
                        comp.inner.prepare_read()?;
                        let time = comp.inner.snapshot.clock.time();
                        let indicators =
                            if targets.iter().any(|t| matches!(t, Slot::EventIndicator(_))) {
                                comp.inner.event_indicators()?
                            } else {
                                Vec::new()
                            };
                        let values = &comp.inner.snapshot.values.$field;
                        for (slot, target) in out.iter_mut().zip(targets) {
                            *slot = match target {
                                Slot::Value(vr) => $convert(values[vr as usize].clone()),
                                Slot::Time => $convert(float_as(time)),
                                Slot::EventIndicator(k) => $convert(float_as(indicators[k])),
                            };
                        }
                        Ok(OK)
                    },
                )
            }
        }
    };
}

/// Only Float64 reads of `time` and the event indicators reach this (the other types refuse their
/// value references).
fn float_as<T: FromFloat>(value: f64) -> T {
    T::from_float(value)
}

trait FromFloat {
    fn from_float(value: f64) -> Self;
}
impl FromFloat for f64 {
    fn from_float(value: f64) -> f64 {
        value
    }
}
impl FromFloat for i32 {
    fn from_float(_: f64) -> i32 {
        unreachable!("targets() refuses time and event indicators for Int32")
    }
}
impl FromFloat for bool {
    fn from_float(_: f64) -> bool {
        unreachable!("targets() refuses time and event indicators for Boolean")
    }
}

getter!(
    get_float64,
    Fmi3Type::Float64,
    "Float64",
    fmi3Float64,
    reals,
    |v: f64| v
);
getter!(
    get_int32,
    Fmi3Type::Int32,
    "Int32",
    fmi3Int32,
    integers,
    |v: i32| v
);
getter!(
    get_int64,
    Fmi3Type::Enumeration,
    "Int64",
    fmi3Int64,
    integers,
    |v: i32| i64::from(v)
);
getter!(
    get_boolean,
    Fmi3Type::Boolean,
    "Boolean",
    fmi3Boolean,
    booleans,
    |v: bool| v
);

/// `fmi3GetString`: the strings stay valid until the next call on this instance.
///
/// # Safety
/// `instance` as in [`with_instance`]; `vr` NULL or valid for `nvr`, `value` for `n_values`.
pub unsafe fn get_string<M: CoSimModel>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut fmi3String,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(instance, Function::Get3("fmi3GetString"), |comp| {
            scalars(nvr, n_values)?;
            let vrs = input_slice(vr, nvr, "valueReferences")?;
            let out = output_slice(value, nvr, "values")?;
            let fmi2: Vec<u32> = targets::<M>(vrs, Fmi3Type::String)?
                .into_iter()
                .filter_map(|t| match t {
                    Slot::Value(vr) => Some(vr),
                    _ => None,
                })
                .collect();
            let strings = comp.inner.get_strings(&fmi2)?;
            comp.inner.string_buffer = strings.iter().map(|s| c_string(s)).collect();
            for (slot, s) in out.iter_mut().zip(&comp.inner.string_buffer) {
                *slot = s.as_ptr();
            }
            Ok(OK)
        })
    }
}

/// fmi3Get/Set of a type no variable of this FMU has (Float32, Int8, ..., Binary, Clock): any value
/// reference is refused, naming what it is.
///
/// # Safety
/// `instance` as in [`with_instance`]; `vr` NULL or valid for `nvr`.
pub unsafe fn absent_type<M: CoSimModel>(
    instance: fmi3Instance,
    function: Function,
    vr: *const fmi3ValueReference,
    nvr: usize,
) -> fmi3Status {
    let name = function.name();
    let label = name
        .strip_prefix("fmi3Get")
        .or_else(|| name.strip_prefix("fmi3Set"))
        .unwrap_or(name);
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(instance, function, |_| {
            let vrs = input_slice(vr, nvr, "valueReferences")?;
            if let Some(&first) = vrs.first() {
                // Float64 finds every variable and names its type; time is Float64 too.
                let what = match targets::<M>(&[first], Fmi3Type::Float64) {
                    Ok(_) => "a Float64".to_string(),
                    Err(refusal) => refusal.message,
                };
                return Err(Refusal::error(format!(
                    "this FMU has no {label} variable (value reference {first}: {what})"
                )));
            }
            Ok(OK)
        })
    }
}

/// `fmi3SetFloat64`: NaN, infinite and out-of-range values are refused; nothing changes then.
///
/// # Safety
/// `instance` as in [`with_instance`]; `vr` NULL or valid for `nvr`, `value` for `n_values`.
pub unsafe fn set_float64<M: CoSimModel>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(instance, Function::Set3("fmi3SetFloat64"), |comp| {
            scalars(nvr, n_values)?;
            let vrs =
                settable_targets::<M>(input_slice(vr, nvr, "valueReferences")?, Fmi3Type::Float64)?;
            let new = input_slice(value, nvr, "values")?;
            comp.inner
                .set_values(BaseType::Real, &vrs, new, check_real, |values, vr, v| {
                    values.reals[vr as usize] = v
                })?;
            Ok(OK)
        })
    }
}

/// The FMI 2.0 value references to set; `time` is not settable.
fn settable_targets<M: CoSimModel>(vrs: &[u32], kind: Fmi3Type) -> Result<Vec<u32>, Refusal> {
    targets::<M>(vrs, kind)?
        .into_iter()
        .map(|t| match t {
            Slot::Value(vr) => Ok(vr),
            Slot::Time => Err(Refusal::error(
                "time (value reference 0) is the independent variable; it is not set",
            )),
            Slot::EventIndicator(k) => Err(Refusal::error(format!(
                "event indicator {} is computed by the model; it is not set",
                k + 1
            ))),
        })
        .collect()
}

/// `fmi3SetInt32` (Int32 variables).
///
/// # Safety
/// `instance` as in [`with_instance`]; `vr` NULL or valid for `nvr`, `value` for `n_values`.
pub unsafe fn set_int32<M: CoSimModel>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(instance, Function::Set3("fmi3SetInt32"), |comp| {
            scalars(nvr, n_values)?;
            let vrs =
                settable_targets::<M>(input_slice(vr, nvr, "valueReferences")?, Fmi3Type::Int32)?;
            let new = input_slice(value, nvr, "values")?;
            comp.inner.set_values(
                BaseType::Integer,
                &vrs,
                new,
                check_integer::<M>,
                |values, vr, v| values.integers[vr as usize] = v,
            )?;
            Ok(OK)
        })
    }
}

/// `fmi3SetInt64` (Enumeration variables): a value must be an item of the variable's type.
///
/// # Safety
/// `instance` as in [`with_instance`]; `vr` NULL or valid for `nvr`, `value` for `n_values`.
pub unsafe fn set_int64<M: CoSimModel>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const fmi3Int64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(instance, Function::Set3("fmi3SetInt64"), |comp| {
            scalars(nvr, n_values)?;
            let vrs = settable_targets::<M>(
                input_slice(vr, nvr, "valueReferences")?,
                Fmi3Type::Enumeration,
            )?;
            // Items are i32 in the table: a value outside i32 is no item; i32::MIN is not either.
            let new: Vec<i32> = input_slice(value, nvr, "values")?
                .iter()
                .map(|&v| i32::try_from(v).unwrap_or(i32::MIN))
                .collect();
            comp.inner.set_values(
                BaseType::Integer,
                &vrs,
                &new,
                check_integer::<M>,
                |values, vr, v| values.integers[vr as usize] = v,
            )?;
            Ok(OK)
        })
    }
}

/// `fmi3SetBoolean`.
///
/// # Safety
/// `instance` as in [`with_instance`]; `vr` NULL or valid for `nvr`, `value` for `n_values`.
pub unsafe fn set_boolean<M: CoSimModel>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(instance, Function::Set3("fmi3SetBoolean"), |comp| {
            scalars(nvr, n_values)?;
            let vrs =
                settable_targets::<M>(input_slice(vr, nvr, "valueReferences")?, Fmi3Type::Boolean)?;
            let new = input_slice(value, nvr, "values")?;
            comp.inner.set_values(
                BaseType::Boolean,
                &vrs,
                new,
                |_, v| Ok(*v),
                |values, vr, v| values.booleans[vr as usize] = v,
            )?;
            Ok(OK)
        })
    }
}

/// `fmi3SetString`.
///
/// # Safety
/// `instance` as in [`with_instance`]; `vr` NULL or valid for `nvr`, `value` for `n_values`, each
/// string NULL or NUL-terminated.
pub unsafe fn set_string<M: CoSimModel>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(instance, Function::Set3("fmi3SetString"), |comp| {
            scalars(nvr, n_values)?;
            let vrs =
                settable_targets::<M>(input_slice(vr, nvr, "valueReferences")?, Fmi3Type::String)?;
            let new = texts(value, nvr, "values", "a string value")?;
            comp.inner.set_values(
                BaseType::String,
                &vrs,
                &new,
                |_, v| Ok(v.clone()),
                |values, vr, v| values.strings[vr as usize] = v,
            )?;
            Ok(OK)
        })
    }
}

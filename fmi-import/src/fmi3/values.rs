//! The values of an FMI 3.0 instance as the engine moves them: numbers as `f64` converted to the
//! variable's type at the call ([`Instance3::get_numbers`], [`Instance3::set_numbers`]), one
//! typed value of any type ([`Instance3::set_value`]).

use super::Instance3;
use crate::component::{Access, read_via, write_via};
use crate::{Error, Result, Value};

/// `get_numbers`/`set_numbers` for the types that need a buffer of their own: one shape.
macro_rules! converted {
    ($self:ident, $access:ident, $references:ident, $values:ident, get: $($kind:ident $get:ident $t:ty),*) => {
        match $access {
            $(Access::$kind => read_via($values, |raw: &mut [$t]| $self.$get($references, raw), |r| r as f64),)*
            other => Err(not_numeric($self.name(), other)),
        }
    };
    ($self:ident, $access:ident, $references:ident, $values:ident, set: $($kind:ident $set:ident $t:ty),*) => {
        match $access {
            $(Access::$kind => write_via($values, |raw: &[$t]| $self.$set($references, raw), |v| v as $t),)*
            other => Err(not_numeric($self.name(), other)),
        }
    };
}

fn not_numeric(name: &str, access: Access) -> Error {
    Error::Usage(format!(
        "{name}: {access:?} variables do not cross as numbers"
    ))
}

/// An integer `value` for a variable whose type holds `min..=max`, or the error naming both.
fn in_range(name: &str, reference: u32, value: i128, min: i128, max: i128) -> Result<i128> {
    if (min..=max).contains(&value) {
        Ok(value)
    } else {
        Err(Error::Usage(format!(
            "{name}: value {value} for value reference {reference} is outside its type's range {min}..={max}"
        )))
    }
}

impl Instance3 {
    /// Reads variables of type `access` as numbers, one value per element (Booleans 0/1).
    pub fn get_numbers(
        &mut self,
        access: Access,
        references: &[u32],
        values: &mut [f64],
    ) -> Result<()> {
        match access {
            Access::Float64 => self.get_float64(references, values),
            Access::Boolean => read_via(
                values,
                |raw| self.get_boolean(references, raw),
                |b| f64::from(u8::from(b)),
            ),
            _ => converted!(self, access, references, values, get:
                Float32 get_float32 f32, Int8 get_int8 i8, UInt8 get_uint8 u8,
                Int16 get_int16 i16, UInt16 get_uint16 u16, Int32 get_int32 i32,
                UInt32 get_uint32 u32, Int64 get_int64 i64, UInt64 get_uint64 u64),
        }
    }

    /// Writes numbers to variables of type `access` (`as` conversion, Booleans `!= 0`).
    pub fn set_numbers(
        &mut self,
        access: Access,
        references: &[u32],
        values: &[f64],
    ) -> Result<()> {
        match access {
            Access::Float64 => self.set_float64(references, values),
            Access::Boolean => write_via(
                values,
                |raw| self.set_boolean(references, raw),
                |v| v != 0.0,
            ),
            _ => converted!(self, access, references, values, set:
                Float32 set_float32 f32, Int8 set_int8 i8, UInt8 set_uint8 u8,
                Int16 set_int16 i16, UInt16 set_uint16 u16, Int32 set_int32 i32,
                UInt32 set_uint32 u32, Int64 set_int64 i64, UInt64 set_uint64 u64),
        }
    }

    /// The type of the variable with value reference `reference`.
    pub fn access_of(&self, reference: u32) -> Result<Access> {
        self.fmu()
            .description
            .variable_by_reference(reference)
            .and_then(|v| super::view::access_of(v.kind()))
            .ok_or_else(|| {
                Error::Usage(format!(
                    "{}: no variable has value reference {reference}",
                    self.name()
                ))
            })
    }

    /// Refuses to write a structural parameter: pamsim does not enter Configuration Mode (FMI 3.0
    /// section 3.2.3), so an array's size is what the description's start values make it, and
    /// a value the FMU would take only there is refused here, naming the variable.
    fn refuse_structural(&self, reference: u32) -> Result<()> {
        use model_description::fmi3_import::schema::Causality;
        match self.fmu().description.variable_by_reference(reference) {
            Some(v) if v.causality() == Causality::StructuralParameter => {
                Err(Error::Usage(format!(
                    "{}: `{}` is a structural parameter: pamsim keeps structural parameters at their start values (it does not enter FMI 3.0 Configuration Mode), so array sizes are the description's",
                    self.name(),
                    v.name()
                )))
            }
            _ => Ok(()),
        }
    }

    /// Writes one scalar variable: a Real to a float, an Integer to any integer type (refused
    /// outside the type's range, naming it), a Boolean, a String.
    pub fn set_value(&mut self, reference: u32, value: &Value) -> Result<()> {
        self.refuse_structural(reference)?;
        let access = self.access_of(reference)?;
        match (value, access) {
            (Value::Real(v), Access::Float64 | Access::Float32) => {
                self.set_numbers(access, &[reference], &[*v])
            }
            (Value::Integer(v), _) => self.set_wide_integer(reference, i128::from(*v)),
            (Value::Boolean(v), Access::Boolean) => self.set_boolean(&[reference], &[*v]),
            (Value::String(v), Access::String) => self.set_string(&[reference], &[v.as_str()]),
            _ => Err(Error::Usage(format!(
                "{}: a {} value `{value}` for a {access:?} variable (value reference {reference})",
                self.name(),
                match value {
                    Value::Real(_) => "Real",
                    Value::Integer(_) => "Integer",
                    Value::Boolean(_) => "Boolean",
                    Value::String(_) => "String",
                }
            ))),
        }
    }

    /// Writes an integer to a scalar variable of any integer type (Int64, UInt64 and UInt32 take
    /// values past FMI 2.0's Integer), refused outside the type's range, naming it.
    pub fn set_wide_integer(&mut self, reference: u32, value: i128) -> Result<()> {
        self.refuse_structural(reference)?;
        let access = self.access_of(reference)?;
        let name = self.name().to_string();
        let (min, max): (i128, i128) = match access {
            Access::Int8 => (i8::MIN.into(), i8::MAX.into()),
            Access::UInt8 => (0, u8::MAX.into()),
            Access::Int16 => (i16::MIN.into(), i16::MAX.into()),
            Access::UInt16 => (0, u16::MAX.into()),
            Access::Int32 => (i32::MIN.into(), i32::MAX.into()),
            Access::UInt32 => (0, u32::MAX.into()),
            Access::Int64 => (i64::MIN.into(), i64::MAX.into()),
            Access::UInt64 => (0, u64::MAX.into()),
            other => {
                return Err(Error::Usage(format!(
                    "{name}: an integer {value} for a {other:?} variable (value reference {reference})"
                )));
            }
        };
        let value = in_range(&name, reference, value, min, max)?;
        match access {
            Access::Int64 => self.set_int64(&[reference], &[value as i64]),
            Access::UInt64 => self.set_uint64(&[reference], &[value as u64]),
            // Every other integer type is exact in an f64.
            _ => self.set_numbers(access, &[reference], &[value as f64]),
        }
    }
}

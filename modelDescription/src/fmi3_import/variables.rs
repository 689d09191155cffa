//! FMI 3.0 `ModelVariables`: the float and enumeration variables written here (what `fmi-schema`
//! 0.8 lacks, see the module above), the others from `fmi-schema`, and one accessor per property
//! the importer and the checks need, whatever the type.

use fmi_schema::fmi3::{
    Annotations, Causality, Dimension, FloatVariableAlias, FmiBinary, FmiBoolean, FmiClock,
    FmiInt8, FmiInt16, FmiInt32, FmiInt64, FmiString, FmiUInt8, FmiUInt16, FmiUInt32, FmiUInt64,
    Initial, InitializableVariableTrait, TypedVariableTrait, Variability, VariableAlias,
};
use fmi_schema::utils::AttrList;
use hard_xml::{XmlRead, XmlWrite};

/// A variable element of FMI 3.0 written here: the attributes every variable has (section 2.4.7),
/// then `$rest`. Read from any exporter and written by [`crate::fmi3::from_fmi2`]; the fields are
/// in the order the writer puts the attributes (an absent one is not written).
macro_rules! variable_element {
    ($(#[$meta:meta])* $name:ident, $tag:literal, { $($rest:tt)* }) => {
        $(#[$meta])*
        #[derive(Debug, Default, PartialEq, XmlRead, XmlWrite)]
        #[xml(tag = $tag)]
        pub struct $name {
            /// The unique name.
            #[xml(attr = "name")]
            pub name: String,
            /// The handle of the C API, unique among all variables.
            #[xml(attr = "valueReference")]
            pub value_reference: u32,
            /// A description.
            #[xml(attr = "description")]
            pub description: Option<String>,
            /// Causality (default local).
            #[xml(attr = "causality")]
            pub causality: Option<Causality>,
            /// Variability (default continuous for floats, discrete otherwise).
            #[xml(attr = "variability")]
            pub variability: Option<Variability>,
            /// Inputs only: several sets per time instant allowed (default true).
            #[xml(attr = "canHandleMultipleSetPerTimeInstant")]
            pub can_handle_multiple_set_per_time_instant: Option<bool>,
            /// The clocks of a clocked variable.
            #[xml(attr = "clocks")]
            pub clocks: Option<AttrList<u32>>,
            /// The dimensions of an array.
            #[xml(child = "Dimension")]
            pub dimensions: Vec<Dimension>,
            /// Accessible in Intermediate Update Mode.
            #[xml(attr = "intermediateUpdate")]
            pub intermediate_update: Option<bool>,
            /// The value reference of the previous value of a clocked state.
            #[xml(attr = "previous")]
            pub previous: Option<u32>,
            /// Annotations.
            #[xml(child = "Annotations")]
            pub annotations: Option<Annotations>,
            $($rest)*
        }
    };
}

macro_rules! float_variable {
    ($name:ident, $tag:literal, $type:ty) => {
        variable_element!(
            #[doc = concat!("`", $tag, "`: a floating point variable, scalar or array, with the ")]
            #[doc = "attributes of FMI 3.0 section 2.4.7."]
            $name, $tag, {
            /// A type of TypeDefinitions.
            #[xml(attr = "declaredType")]
            pub declared_type: Option<String>,
            /// Initial or guess values, one per element.
            #[xml(attr = "start")]
            pub start: Option<AttrList<$type>>,
            /// Initial (default by causality and variability).
            #[xml(attr = "initial")]
            pub initial: Option<Initial>,
            /// Minimum value.
            #[xml(attr = "min")]
            pub min: Option<$type>,
            /// Maximum value.
            #[xml(attr = "max")]
            pub max: Option<$type>,
            /// The value reference of the variable this is the derivative of.
            #[xml(attr = "derivative")]
            pub derivative: Option<u32>,
            /// The state may be re-initialised at an event.
            #[xml(attr = "reinit")]
            pub reinit: Option<bool>,
            /// Physical quantity.
            #[xml(attr = "quantity")]
            pub quantity: Option<String>,
            /// Unit, of UnitDefinitions.
            #[xml(attr = "unit")]
            pub unit: Option<String>,
            /// Display unit, of the unit.
            #[xml(attr = "displayUnit")]
            pub display_unit: Option<String>,
            /// The offsets of the units do not apply.
            #[xml(attr = "relativeQuantity")]
            pub relative_quantity: Option<bool>,
            /// The value grows far beyond the nominal value.
            #[xml(attr = "unbounded")]
            pub unbounded: Option<bool>,
            /// Nominal value.
            #[xml(attr = "nominal")]
            pub nominal: Option<$type>,
            /// Aliases.
            #[xml(child = "Alias")]
            pub aliases: Vec<FloatVariableAlias>,
        });
    };
}

float_variable!(Float32Variable, "Float32", f32);
float_variable!(Float64Variable, "Float64", f64);

variable_element!(
    /// `Enumeration`: an Int64 variable (fmi3GetInt64) whose values are the items of its
    /// declared type.
    EnumerationVariable, "Enumeration", {
    /// The EnumerationType (required).
    #[xml(attr = "declaredType")]
    pub declared_type: String,
    /// Initial (default by causality and variability).
    #[xml(attr = "initial")]
    pub initial: Option<Initial>,
    /// Minimum value.
    #[xml(attr = "min")]
    pub min: Option<i64>,
    /// Maximum value.
    #[xml(attr = "max")]
    pub max: Option<i64>,
    /// Initial or guess values, one per element.
    #[xml(attr = "start")]
    pub start: Option<AttrList<i64>>,
    /// Physical quantity.
    #[xml(attr = "quantity")]
    pub quantity: Option<String>,
    /// Aliases.
    #[xml(child = "Alias")]
    pub aliases: Vec<VariableAlias>,
});

/// One variable of `ModelVariables`.
#[derive(Debug, PartialEq, XmlRead, XmlWrite)]
pub enum Variable {
    /// `Float32`.
    #[xml(tag = "Float32")]
    Float32(Float32Variable),
    /// `Float64`.
    #[xml(tag = "Float64")]
    Float64(Float64Variable),
    /// `Int8`.
    #[xml(tag = "Int8")]
    Int8(FmiInt8),
    /// `UInt8`.
    #[xml(tag = "UInt8")]
    UInt8(FmiUInt8),
    /// `Int16`.
    #[xml(tag = "Int16")]
    Int16(FmiInt16),
    /// `UInt16`.
    #[xml(tag = "UInt16")]
    UInt16(FmiUInt16),
    /// `Int32`.
    #[xml(tag = "Int32")]
    Int32(FmiInt32),
    /// `UInt32`.
    #[xml(tag = "UInt32")]
    UInt32(FmiUInt32),
    /// `Int64`.
    #[xml(tag = "Int64")]
    Int64(FmiInt64),
    /// `UInt64`.
    #[xml(tag = "UInt64")]
    UInt64(FmiUInt64),
    /// `Boolean`.
    #[xml(tag = "Boolean")]
    Boolean(FmiBoolean),
    /// `String`.
    #[xml(tag = "String")]
    String(FmiString),
    /// `Binary`.
    #[xml(tag = "Binary")]
    Binary(FmiBinary),
    /// `Enumeration`.
    #[xml(tag = "Enumeration")]
    Enumeration(EnumerationVariable),
    /// `Clock`.
    #[xml(tag = "Clock")]
    Clock(FmiClock),
}

/// `ModelVariables`: refuses an element that is no variable of FMI 3.0 rather than drop it.
#[derive(Debug, Default, PartialEq, XmlRead, XmlWrite)]
#[xml(tag = "ModelVariables", strict(unknown_element))]
pub struct ModelVariables {
    /// The variables, in the order of the file.
    #[xml(
        child = "Float32",
        child = "Float64",
        child = "Int8",
        child = "UInt8",
        child = "Int16",
        child = "UInt16",
        child = "Int32",
        child = "UInt32",
        child = "Int64",
        child = "UInt64",
        child = "Boolean",
        child = "String",
        child = "Binary",
        child = "Enumeration",
        child = "Clock"
    )]
    pub variables: Vec<Variable>,
}

/// The type of a variable: which fmi3Get/fmi3Set functions read and write it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VariableKind {
    /// fmi3Float32.
    Float32,
    /// fmi3Float64.
    Float64,
    /// fmi3Int8.
    Int8,
    /// fmi3UInt8.
    UInt8,
    /// fmi3Int16.
    Int16,
    /// fmi3UInt16.
    UInt16,
    /// fmi3Int32.
    Int32,
    /// fmi3UInt32.
    UInt32,
    /// fmi3Int64.
    Int64,
    /// fmi3UInt64.
    UInt64,
    /// fmi3Boolean.
    Boolean,
    /// fmi3String.
    String,
    /// fmi3Binary.
    Binary,
    /// An enumeration, accessed as fmi3Int64.
    Enumeration,
    /// fmi3Clock.
    Clock,
}

impl VariableKind {
    /// Float32 or Float64.
    pub fn is_float(self) -> bool {
        matches!(self, VariableKind::Float32 | VariableKind::Float64)
    }
}

/// Applies `$body` to the inner variable of every arm (`$v` bound to it).
macro_rules! each {
    ($self:expr, $v:ident => $body:expr) => {
        match $self {
            Variable::Float32($v) => $body,
            Variable::Float64($v) => $body,
            Variable::Int8($v) => $body,
            Variable::UInt8($v) => $body,
            Variable::Int16($v) => $body,
            Variable::UInt16($v) => $body,
            Variable::Int32($v) => $body,
            Variable::UInt32($v) => $body,
            Variable::Int64($v) => $body,
            Variable::UInt64($v) => $body,
            Variable::Boolean($v) => $body,
            Variable::String($v) => $body,
            Variable::Binary($v) => $body,
            Variable::Enumeration($v) => $body,
            Variable::Clock($v) => $body,
        }
    };
}

/// Like `each`, for the arrayable (all but Clock) variables; `$clock` for a Clock.
macro_rules! arrayable {
    ($self:expr, $v:ident => $body:expr, $clock:expr) => {
        match $self {
            Variable::Float32($v) => $body,
            Variable::Float64($v) => $body,
            Variable::Int8($v) => $body,
            Variable::UInt8($v) => $body,
            Variable::Int16($v) => $body,
            Variable::UInt16($v) => $body,
            Variable::Int32($v) => $body,
            Variable::UInt32($v) => $body,
            Variable::Int64($v) => $body,
            Variable::UInt64($v) => $body,
            Variable::Boolean($v) => $body,
            Variable::String($v) => $body,
            Variable::Binary($v) => $body,
            Variable::Enumeration($v) => $body,
            Variable::Clock(_) => $clock,
        }
    };
}

impl Variable {
    /// The unique name.
    pub fn name(&self) -> &str {
        each!(self, v => &v.name)
    }

    /// The value reference.
    pub fn value_reference(&self) -> u32 {
        each!(self, v => v.value_reference)
    }

    /// The causality (default local).
    pub fn causality(&self) -> Causality {
        each!(self, v => v.causality.unwrap_or_default())
    }

    /// The variability: declared, or the default (continuous for floats, discrete otherwise).
    pub fn variability(&self) -> Variability {
        let default = if self.kind().is_float() {
            Variability::Continuous
        } else {
            Variability::Discrete
        };
        each!(self, v => v.variability.unwrap_or(default))
    }

    /// The declared `initial`, if any.
    pub fn declared_initial(&self) -> Option<Initial> {
        arrayable!(self, v => v.initial, None)
    }

    /// The type.
    pub fn kind(&self) -> VariableKind {
        use VariableKind as K;
        match self {
            Variable::Float32(_) => K::Float32,
            Variable::Float64(_) => K::Float64,
            Variable::Int8(_) => K::Int8,
            Variable::UInt8(_) => K::UInt8,
            Variable::Int16(_) => K::Int16,
            Variable::UInt16(_) => K::UInt16,
            Variable::Int32(_) => K::Int32,
            Variable::UInt32(_) => K::UInt32,
            Variable::Int64(_) => K::Int64,
            Variable::UInt64(_) => K::UInt64,
            Variable::Boolean(_) => K::Boolean,
            Variable::String(_) => K::String,
            Variable::Binary(_) => K::Binary,
            Variable::Enumeration(_) => K::Enumeration,
            Variable::Clock(_) => K::Clock,
        }
    }

    /// The declared type, if any (always for an Enumeration).
    pub fn declared_type(&self) -> Option<&str> {
        match self {
            Variable::Enumeration(e) => Some(&e.declared_type),
            Variable::Float32(v) => v.declared_type.as_deref(),
            Variable::Float64(v) => v.declared_type.as_deref(),
            other => other.schema_declared_type(),
        }
    }

    fn schema_declared_type(&self) -> Option<&str> {
        match self {
            Variable::Int8(v) => v.declared_type(),
            Variable::UInt8(v) => v.declared_type(),
            Variable::Int16(v) => v.declared_type(),
            Variable::UInt16(v) => v.declared_type(),
            Variable::Int32(v) => v.declared_type(),
            Variable::UInt32(v) => v.declared_type(),
            Variable::Int64(v) => v.declared_type(),
            Variable::UInt64(v) => v.declared_type(),
            Variable::Boolean(v) => v.declared_type(),
            Variable::String(v) => v.declared_type(),
            Variable::Binary(v) => v.declared_type(),
            Variable::Clock(v) => v.declared_type(),
            Variable::Float32(_) | Variable::Float64(_) | Variable::Enumeration(_) => None,
        }
    }

    /// The dimensions (empty: a scalar; a Clock has none).
    pub fn dimensions(&self) -> &[Dimension] {
        arrayable!(self, v => &v.dimensions, &[])
    }

    /// The clocks of a clocked variable.
    pub fn clocks(&self) -> Option<&[u32]> {
        each!(self, v => v.clocks.as_ref().map(|c| c.0.as_slice()))
    }

    /// The value reference of the previous value of a clocked state.
    pub fn previous(&self) -> Option<u32> {
        arrayable!(self, v => v.previous, None)
    }

    /// The number of start values (None: no start attribute or element).
    pub fn start_len(&self) -> Option<usize> {
        match self {
            Variable::Float32(v) => v.start.as_ref().map(|s| s.0.len()),
            Variable::Float64(v) => v.start.as_ref().map(|s| s.0.len()),
            Variable::Enumeration(v) => v.start.as_ref().map(|s| s.0.len()),
            Variable::Int8(v) => v.start().map(<[_]>::len),
            Variable::UInt8(v) => v.start().map(<[_]>::len),
            Variable::Int16(v) => v.start().map(<[_]>::len),
            Variable::UInt16(v) => v.start().map(<[_]>::len),
            Variable::Int32(v) => v.start().map(<[_]>::len),
            Variable::UInt32(v) => v.start().map(<[_]>::len),
            Variable::Int64(v) => v.start().map(<[_]>::len),
            Variable::UInt64(v) => v.start().map(<[_]>::len),
            Variable::Boolean(v) => v.start().map(<[_]>::len),
            Variable::String(v) => v.start().map(<[_]>::len),
            Variable::Binary(v) => v.start().map(<[_]>::len),
            Variable::Clock(_) => None,
        }
    }

    /// The start values as numbers, where the type is numeric (Float, Int, UInt, Enumeration).
    pub fn numeric_start(&self) -> Option<Vec<f64>> {
        fn all<T: Copy + Into<f64>>(s: &[T]) -> Vec<f64> {
            s.iter().map(|&x| x.into()).collect()
        }
        match self {
            Variable::Float32(v) => v.start.as_ref().map(|s| all(&s.0)),
            Variable::Float64(v) => v.start.as_ref().map(|s| all(&s.0)),
            Variable::Enumeration(v) => {
                (v.start.as_ref()).map(|s| s.0.iter().map(|&x| x as f64).collect())
            }
            Variable::Int8(v) => v.start().map(all),
            Variable::UInt8(v) => v.start().map(all),
            Variable::Int16(v) => v.start().map(all),
            Variable::UInt16(v) => v.start().map(all),
            Variable::Int32(v) => v.start().map(all),
            Variable::UInt32(v) => v.start().map(all),
            Variable::Int64(v) => v.start().map(|s| s.iter().map(|&x| x as f64).collect()),
            Variable::UInt64(v) => v.start().map(|s| s.iter().map(|&x| x as f64).collect()),
            _ => None,
        }
    }

    /// `(min, max)` as numbers, where the type has them.
    pub fn range(&self) -> (Option<f64>, Option<f64>) {
        fn pair<T: Copy + Into<f64>>(min: Option<T>, max: Option<T>) -> (Option<f64>, Option<f64>) {
            (min.map(Into::into), max.map(Into::into))
        }
        match self {
            Variable::Float32(v) => pair(v.min, v.max),
            Variable::Float64(v) => pair(v.min, v.max),
            Variable::Enumeration(v) => (v.min.map(|x| x as f64), v.max.map(|x| x as f64)),
            Variable::Int8(v) => pair(v.min, v.max),
            Variable::UInt8(v) => pair(v.min, v.max),
            Variable::Int16(v) => pair(v.min, v.max),
            Variable::UInt16(v) => pair(v.min, v.max),
            Variable::Int32(v) => pair(v.min, v.max),
            Variable::UInt32(v) => pair(v.min, v.max),
            Variable::Int64(v) => (v.min.map(|x| x as f64), v.max.map(|x| x as f64)),
            Variable::UInt64(v) => (v.min.map(|x| x as f64), v.max.map(|x| x as f64)),
            _ => (None, None),
        }
    }

    /// The value reference the `derivative` attribute of a float names.
    pub fn derivative(&self) -> Option<u32> {
        match self {
            Variable::Float32(v) => v.derivative,
            Variable::Float64(v) => v.derivative,
            _ => None,
        }
    }

    /// `(unit, displayUnit)` of a float variable.
    pub fn unit(&self) -> (Option<&str>, Option<&str>) {
        match self {
            Variable::Float32(v) => (v.unit.as_deref(), v.display_unit.as_deref()),
            Variable::Float64(v) => (v.unit.as_deref(), v.display_unit.as_deref()),
            _ => (None, None),
        }
    }

    /// The names of the `<Alias>` elements.
    pub fn alias_names(&self) -> Vec<&str> {
        match self {
            Variable::Float32(v) => v.aliases.iter().map(|a| a.name.as_str()).collect(),
            Variable::Float64(v) => v.aliases.iter().map(|a| a.name.as_str()).collect(),
            Variable::Enumeration(v) => v.aliases.iter().map(|a| a.name.as_str()).collect(),
            other => other.schema_alias_names(),
        }
    }

    fn schema_alias_names(&self) -> Vec<&str> {
        fn names(a: &[VariableAlias]) -> Vec<&str> {
            a.iter().map(|a| a.name.as_str()).collect()
        }
        match self {
            Variable::Int8(v) => names(&v.aliases),
            Variable::UInt8(v) => names(&v.aliases),
            Variable::Int16(v) => names(&v.aliases),
            Variable::UInt16(v) => names(&v.aliases),
            Variable::Int32(v) => names(&v.aliases),
            Variable::UInt32(v) => names(&v.aliases),
            Variable::Int64(v) => names(&v.aliases),
            Variable::UInt64(v) => names(&v.aliases),
            Variable::Boolean(v) => names(&v.aliases),
            Variable::String(v) => names(&v.aliases),
            Variable::Binary(v) => names(&v.aliases),
            Variable::Clock(v) => names(&v.aliases),
            _ => Vec::new(),
        }
    }
}

//! The serde plumbing of the FMI 2.0 types: [`xml_element!`], which declares a schema element as
//! one line per attribute or child (its kind, field, type, XML name and documentation), so the
//! serde attributes of each kind are written once, here; the list wrappers (`<UnitDefinitions>`
//! and the like); the `dependencies` index list.

/// A schema element: `$(#[meta])* pub struct Name { fields }`, each field one line
/// `KIND name: Type = "xml name" [with "module"], "documentation";`, or a group `..name;`.
///
/// Kinds (how the field is read and when it is written):
/// * `req`: required;
/// * `opt`: an `Option`, absent when `None`;
/// * `flag`: a `bool` that defaults to false, absent when false;
/// * `dflt`: defaults when absent, always written;
/// * `many`: a `Vec`, absent when empty.
///
/// Groups: `..interface_head;` and `..interface_tail;`, the attributes `<ModelExchange>` and
/// `<CoSimulation>` share (FMI 2.0 sections 3.3.1 and 4.3.1), before and after their own.
macro_rules! xml_element {
    ($(#[$meta:meta])* pub struct $name:ident { $($body:tt)* }) => {
        xml_element!(@fields [$(#[$meta])* pub struct $name] [] $($body)*);
    };
    (@fields [$($head:tt)*] [$($done:tt)*]) => {
        $($head)* { $($done)* }
    };
    (@fields $head:tt [$($done:tt)*]
        req $f:ident: $ty:ty = $x:literal $(with $w:literal)?, $doc:literal; $($rest:tt)*) => {
        xml_element!(@fields $head [$($done)*
            #[doc = $doc] #[serde(rename = $x $(, with = $w)?)] pub $f: $ty,] $($rest)*);
    };
    (@fields $head:tt [$($done:tt)*]
        opt $f:ident: $ty:ty = $x:literal $(with $w:literal)?, $doc:literal; $($rest:tt)*) => {
        xml_element!(@fields $head [$($done)*
            #[doc = $doc]
            #[serde(rename = $x $(, with = $w)?, default, skip_serializing_if = "Option::is_none")]
            pub $f: $ty,] $($rest)*);
    };
    (@fields $head:tt [$($done:tt)*]
        flag $f:ident: $ty:ty = $x:literal, $doc:literal; $($rest:tt)*) => {
        xml_element!(@fields $head [$($done)*
            #[doc = $doc]
            #[serde(rename = $x, default, skip_serializing_if = "crate::xml::is_false")]
            pub $f: $ty,] $($rest)*);
    };
    (@fields $head:tt [$($done:tt)*]
        dflt $f:ident: $ty:ty = $x:literal $(with $w:literal)?, $doc:literal; $($rest:tt)*) => {
        xml_element!(@fields $head [$($done)*
            #[doc = $doc] #[serde(rename = $x $(, with = $w)?, default)] pub $f: $ty,] $($rest)*);
    };
    (@fields $head:tt [$($done:tt)*]
        many $f:ident: $ty:ty = $x:literal $(with $w:literal)?, $doc:literal; $($rest:tt)*) => {
        xml_element!(@fields $head [$($done)*
            #[doc = $doc]
            #[serde(rename = $x $(, with = $w)?, default, skip_serializing_if = "Vec::is_empty")]
            pub $f: $ty,] $($rest)*);
    };
    (@fields $head:tt $done:tt ..interface_head; $($rest:tt)*) => {
        xml_element!(@fields $head $done
            req model_identifier: String = "@modelIdentifier",
                "Short class name according to C syntax; the name of the shared library (without `lib`).";
            flag needs_execution_tool: bool = "@needsExecutionTool",
                "The FMU needs an external tool to run.";
            $($rest)*);
    };
    (@fields $head:tt $done:tt ..interface_tail; $($rest:tt)*) => {
        xml_element!(@fields $head $done
            flag can_be_instantiated_only_once_per_process: bool = "@canBeInstantiatedOnlyOncePerProcess",
                "The FMU can be instantiated only once per process.";
            flag can_not_use_memory_management_functions: bool = "@canNotUseMemoryManagementFunctions",
                "The FMU uses its own functions for memory allocation and freeing only.";
            dflt can_get_and_set_fmu_state: bool = "@canGetAndSetFMUstate",
                "fmi2GetFMUstate, fmi2SetFMUstate and fmi2FreeFMUstate are supported.";
            dflt can_serialize_fmu_state: bool = "@canSerializeFMUstate",
                "fmi2SerializedFMUstateSize, fmi2SerializeFMUstate and fmi2DeSerializeFMUstate are supported.";
            flag provides_directional_derivative: bool = "@providesDirectionalDerivative",
                "fmi2GetDirectionalDerivative is supported.";
            $($rest)*);
    };
}

/// A list element (`<UnitDefinitions>`, ...) of items `$element`, as a `Vec` field: the serde
/// `with` module `$module`.
macro_rules! xml_list {
    ($module:ident, $element:literal, $item:ty) => {
        pub(crate) mod $module {
            use serde::{Deserialize, Serialize};
            #[derive(Serialize, Deserialize)]
            struct Wrapper {
                #[serde(rename = $element, default)]
                items: Vec<$item>,
            }
            pub fn serialize<S: serde::Serializer>(
                items: &[$item],
                s: S,
            ) -> Result<S::Ok, S::Error> {
                Wrapper {
                    items: items.to_vec(),
                }
                .serialize(s)
            }
            pub fn deserialize<'de, D: serde::Deserializer<'de>>(
                d: D,
            ) -> Result<Vec<$item>, D::Error> {
                Ok(Wrapper::deserialize(d)?.items)
            }
        }
    };
}

xml_list!(unit_list, "Unit", crate::Unit);
xml_list!(type_list, "SimpleType", crate::SimpleType);
xml_list!(category_list, "Category", crate::Category);
xml_list!(variable_list, "ScalarVariable", crate::ScalarVariable);
xml_list!(unknown_list, "Unknown", crate::Unknown);

pub(crate) fn is_false(b: &bool) -> bool {
    !*b
}

/// `dependencies="1 2 3"`: the 1-based indices as one attribute (absent: `None`).
pub(crate) mod index_list {
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(v: &Option<Vec<u32>>, s: S) -> Result<S::Ok, S::Error> {
        match v {
            Some(list) => {
                let text: Vec<String> = list.iter().map(u32::to_string).collect();
                s.serialize_str(&text.join(" "))
            }
            None => s.serialize_none(),
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<Vec<u32>>, D::Error> {
        let text: Option<String> = Option::deserialize(d)?;
        match text {
            None => Ok(None),
            Some(t) => t
                .split_whitespace()
                .map(|w| w.parse::<u32>().map_err(serde::de::Error::custom))
                .collect::<Result<Vec<_>, _>>()
                .map(Some),
        }
    }
}

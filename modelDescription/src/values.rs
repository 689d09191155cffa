//! The values of an FMU instance's variables, indexed by value reference per base type, and the typed
//! handles (value references) models use to read and write them. Plain data, no FMI calls: the
//! exporter keeps an instance's values in it, and a program that runs a model's outputs without any
//! FMU (the rig emulator) fills the same layout.

use serde::{Deserialize, Serialize};

/// Handle of a Real variable: its value reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct RealVar(pub u32);
/// Handle of an Integer or Enumeration variable: its value reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct IntVar(pub u32);
/// Handle of a Boolean variable: its value reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct BoolVar(pub u32);
/// Handle of a String variable: its value reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct StrVar(pub u32);

/// The values of all variables of an instance, indexed by value reference per base type.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Values {
    /// Real values by value reference.
    pub reals: Vec<f64>,
    /// Integer and Enumeration values by value reference.
    pub integers: Vec<i32>,
    /// Boolean values by value reference.
    pub booleans: Vec<bool>,
    /// String values by value reference.
    pub strings: Vec<String>,
}

impl Values {
    /// The value of a Real variable.
    pub fn real(&self, v: RealVar) -> f64 {
        self.reals[v.0 as usize]
    }
    /// Sets a Real variable.
    pub fn set_real(&mut self, v: RealVar, value: f64) {
        self.reals[v.0 as usize] = value;
    }
    /// The value of an Integer or Enumeration variable.
    pub fn integer(&self, v: IntVar) -> i32 {
        self.integers[v.0 as usize]
    }
    /// Sets an Integer or Enumeration variable.
    pub fn set_integer(&mut self, v: IntVar, value: i32) {
        self.integers[v.0 as usize] = value;
    }
    /// The value of a Boolean variable.
    pub fn boolean(&self, v: BoolVar) -> bool {
        self.booleans[v.0 as usize]
    }
    /// Sets a Boolean variable.
    pub fn set_boolean(&mut self, v: BoolVar, value: bool) {
        self.booleans[v.0 as usize] = value;
    }
    /// The value of a String variable.
    pub fn string(&self, v: StrVar) -> &str {
        &self.strings[v.0 as usize]
    }
    /// Sets a String variable.
    pub fn set_string(&mut self, v: StrVar, value: impl Into<String>) {
        self.strings[v.0 as usize] = value.into();
    }
}

//! fmi3GetFMUState and its family: the shared bodies of [`crate::fmu_state`] (the same snapshot and
//! serialized bytes as FMI 2.0, so a state serialized by one standard's FMU of a model restores in
//! the other's), under their FMI 3.0 names.

pub use crate::fmu_state::{
    deserialize_fmu_state, free_fmu_state, get_fmu_state, serialize_fmu_state,
    serialized_fmu_state_size, set_fmu_state,
};

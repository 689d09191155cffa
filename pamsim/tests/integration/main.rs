//! pamsim's integration tests, one binary with modules by theme. Most FMUs under test are small C
//! FMUs written for these tests (tests/c/test_fmu.c); `demo` runs the project's own FMUs from dist/
//! (skipped when they are not built).

mod algorithms;
mod archives;
mod calibrate;
mod calibrate_refusals;
mod cli;
mod demo;
mod dependencies;
mod ending;
mod fmi3;
mod fmi3_types;
mod fmus;
mod hardening;
mod model_exchange;
mod omsimulator;
mod review2;
mod review3;
mod simulation;
mod ssp;
mod support;
mod sweep;

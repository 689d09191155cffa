//! What a model instance knows of its environment ([`Context`]) and the log categories it declares.

use std::path::PathBuf;

/// The log category of warnings; messages in it are always sent, with status fmi2Warning.
pub const WARNING_CATEGORY: &str = "logStatusWarning";

/// A log category the model declares (besides the standard `logStatus*` ones the glue declares).
#[derive(Clone, Debug, PartialEq)]
pub struct LogCategory {
    /// Name, as given to fmi2SetDebugLogging.
    pub name: &'static str,
    /// What it logs.
    pub description: &'static str,
}

/// What the instance knows of its environment.
#[derive(Clone, Debug, Default)]
pub struct Context {
    /// The instance name given to fmi2Instantiate.
    pub instance_name: String,
    /// The FMU's `resources/` folder, from the `file://` fmuResourceLocation, if it was one.
    pub resource_dir: Option<PathBuf>,
    /// Start time of the experiment (fmi2SetupExperiment).
    pub start_time: f64,
    /// Debug messages the model wants logged, with their category; the glue sends the ones whose category
    /// is enabled and clears the list after every call.
    pub messages: std::cell::RefCell<Vec<(&'static str, String)>>,
}

impl Context {
    /// Queues a debug message in `category` (sent only when that category is enabled; a message in
    /// [`WARNING_CATEGORY`] is a warning, see [`Context::warn`]).
    pub fn log(&self, category: &'static str, message: impl Into<String>) {
        self.messages.borrow_mut().push((category, message.into()));
    }

    /// A warning: always logged with status fmi2Warning, whatever the enabled categories, and the
    /// call that raised it returns fmi2Warning instead of fmi2OK (FMI 2.0 section 2.1.3: "things are
    /// not quite right, but the computation can continue").
    pub fn warn(&self, message: impl Into<String>) {
        self.log(WARNING_CATEGORY, message);
    }
}

//! The errors a model reports: [`ModelStatus`] and [`ModelError`].

/// How bad a [`ModelError`] is: the three failing statuses of FMI 2.0 (section 2.1.3). The other two,
/// fmi2OK and fmi2Warning, are not errors: a model returns `Ok` and, for a warning, calls
/// [`Context::warn`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum ModelStatus {
    /// fmi2Discard: the call (a step) was not done, the instance is intact; the importer may retry with
    /// a smaller step, restore an FMU state or stop. After fmi2DoStep the instance is in `StepFailed`.
    Discard,
    /// fmi2Error: the call failed; the instance is in the Error state (reset, free, inspect only).
    Error,
    /// fmi2Fatal: the model's state is corrupted; only fmi2FreeInstance is allowed.
    Fatal,
}

/// An error of the model: the status it is reported with (fmi2Error unless built otherwise), the
/// message the glue logs, and the error it came from, if any, kept for `std::error::Error::source`.
#[derive(Clone, Debug)]
pub struct ModelError {
    status: ModelStatus,
    message: String,
    source: Option<std::sync::Arc<dyn std::error::Error + Send + Sync + 'static>>,
}

impl ModelError {
    /// An fmi2Error with this message.
    pub fn new(message: impl Into<String>) -> ModelError {
        ModelError {
            status: ModelStatus::Error,
            message: message.into(),
            source: None,
        }
    }

    /// An fmi2Discard with this message: the step is refused, the instance stays usable.
    pub fn discard(message: impl Into<String>) -> ModelError {
        ModelError {
            status: ModelStatus::Discard,
            ..ModelError::new(message)
        }
    }

    /// An fmi2Fatal with this message: the instance can only be freed.
    pub fn fatal(message: impl Into<String>) -> ModelError {
        ModelError {
            status: ModelStatus::Fatal,
            ..ModelError::new(message)
        }
    }

    /// An fmi2Error from another error: its text is the message, the error itself is the source.
    pub fn from_error(error: impl std::error::Error + Send + Sync + 'static) -> ModelError {
        ModelError {
            status: ModelStatus::Error,
            message: error.to_string(),
            source: Some(std::sync::Arc::new(error)),
        }
    }

    /// The same error with `source` kept as its cause.
    pub fn with_source(
        mut self,
        source: impl std::error::Error + Send + Sync + 'static,
    ) -> ModelError {
        self.source = Some(std::sync::Arc::new(source));
        self
    }

    /// The same error reported with another status.
    pub fn with_status(mut self, status: ModelStatus) -> ModelError {
        self.status = status;
        self
    }

    /// The status the glue returns for this error.
    pub fn status(&self) -> ModelStatus {
        self.status
    }

    /// The message as the model wrote it.
    pub fn message(&self) -> &str {
        &self.message
    }

    /// The message followed by every cause that it does not already contain, as logged.
    pub fn full_message(&self) -> String {
        let mut text = self.message.clone();
        let mut cause: Option<&(dyn std::error::Error + 'static)> = self
            .source
            .as_deref()
            .map(|e| e as &(dyn std::error::Error + 'static));
        while let Some(error) = cause {
            let part = error.to_string();
            if !text.contains(&part) {
                text.push_str(": ");
                text.push_str(&part);
            }
            cause = error.source();
        }
        text
    }
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ModelError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        self.source
            .as_deref()
            .map(|e| e as &(dyn std::error::Error + 'static))
    }
}

impl PartialEq for ModelError {
    /// Equal status and message (sources are not compared).
    fn eq(&self, other: &ModelError) -> bool {
        self.status == other.status && self.message == other.message
    }
}

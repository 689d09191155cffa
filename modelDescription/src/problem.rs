//! What a validation finds: [`Problem`]s, each an error or a warning naming the rule's standard and
//! section, gathered in a [`Validation`] that answers whether an importer refuses the FMU.
//!
//! The split follows practice (issue 16): an **error** is what makes a correct run impossible
//! (no interface element for the mode asked, value references shared by variables of different
//! types, indices out of range, a Model Exchange structure the importer cannot map onto the C
//! API); a **warning** is every other rule of the standard, the ones exporters get wrong without
//! harm to a run. `--strict` refuses on warnings too ([`Validation::refuses`]).

/// How much a problem matters to an importer.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Severity {
    /// A correct run is impossible: the importer refuses the FMU.
    Error,
    /// The description breaks a rule of the standard, but the FMU can run: the importer reports
    /// it once and goes on (refuses it only when strict).
    Warning,
}

impl std::fmt::Display for Severity {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Severity::Error => "error",
            Severity::Warning => "warning",
        })
    }
}

/// The interface an importer means to use, for [`crate::ModelDescription::validation`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Interface {
    /// Model Exchange: the importer integrates the FMU.
    ModelExchange,
    /// Co-Simulation: the FMU integrates itself between communication points.
    CoSimulation,
    /// Scheduled Execution (FMI 3.0 only).
    ScheduledExecution,
}

impl Interface {
    /// The element of the model description that declares the interface.
    pub fn element(self) -> &'static str {
        match self {
            Interface::ModelExchange => "ModelExchange",
            Interface::CoSimulation => "CoSimulation",
            Interface::ScheduledExecution => "ScheduledExecution",
        }
    }
}

/// One violation of the standard, with the element or variable it concerns.
///
/// Displayed as `location: message (section)`, e.g.
/// `ModelStructure/InitialUnknowns: lists [], expected [3, 4] (FMI 2.0 section 2.2.8)`; the
/// severity is not part of the text (a caller prints `warning: ` or `error: ` before it).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Problem {
    /// Error (refuse) or warning (report and go on).
    pub severity: Severity,
    /// The standard and section of the rule, e.g. `FMI 2.0 section 2.2.8`.
    pub section: &'static str,
    /// The element or variable, e.g. `variable "joint[1].angle"`.
    pub location: String,
    /// What is wrong.
    pub message: String,
}

impl Problem {
    /// Whether this problem makes a correct run impossible.
    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}

impl std::fmt::Display for Problem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {} ({})", self.location, self.message, self.section)
    }
}

/// Everything a validation found, in the order of the description.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Validation {
    /// The problems, errors and warnings mixed, in the order they were found.
    pub problems: Vec<Problem>,
}

impl Validation {
    /// The problems that make a correct run impossible.
    pub fn errors(&self) -> impl Iterator<Item = &Problem> {
        self.problems.iter().filter(|p| p.is_error())
    }

    /// The problems an importer reports and runs with.
    pub fn warnings(&self) -> impl Iterator<Item = &Problem> {
        self.problems.iter().filter(|p| !p.is_error())
    }

    /// No problem at all.
    pub fn is_clean(&self) -> bool {
        self.problems.is_empty()
    }

    /// Whether an importer refuses the FMU: on an error, or on any problem when `strict`.
    pub fn refuses(&self, strict: bool) -> bool {
        self.refusals(strict).next().is_some()
    }

    /// The problems that make an importer refuse the FMU (the errors; every problem when
    /// `strict`).
    pub fn refusals(&self, strict: bool) -> impl Iterator<Item = &Problem> {
        self.problems.iter().filter(move |p| strict || p.is_error())
    }
}

/// Collects problems of one standard.
pub(crate) struct Findings {
    pub(crate) problems: Vec<Problem>,
}

impl Findings {
    pub(crate) fn new() -> Findings {
        Findings {
            problems: Vec::new(),
        }
    }

    pub(crate) fn add(
        &mut self,
        severity: Severity,
        section: &'static str,
        location: impl Into<String>,
        message: impl Into<String>,
    ) {
        self.problems.push(Problem {
            severity,
            section,
            location: location.into(),
            message: message.into(),
        });
    }

    pub(crate) fn error(
        &mut self,
        section: &'static str,
        location: impl Into<String>,
        message: impl Into<String>,
    ) {
        self.add(Severity::Error, section, location, message);
    }

    pub(crate) fn warn(
        &mut self,
        section: &'static str,
        location: impl Into<String>,
        message: impl Into<String>,
    ) {
        self.add(Severity::Warning, section, location, message);
    }
}

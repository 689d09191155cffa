//! What the rule tests of both standards share: one case per rule (a replacement in a valid base
//! description and the problem it must raise), checked the same way.

use model_description::{Problem, Severity};

/// `(from, to, severity, section, part)`: replacing `from` by `to` in the base raises a problem
/// of `severity`, citing `section` of the standard, whose text contains `part`.
pub type Case = (
    &'static str,
    &'static str,
    Severity,
    &'static str,
    &'static str,
);

/// Every case fires with its severity and section (`standard`: "FMI 2.0" or "FMI 3.0"), and the
/// problem's text ends with that section.
pub fn every_case_fires(
    base: &str,
    cases: &[Case],
    standard: &str,
    problems: impl Fn(&str) -> Vec<Problem>,
) {
    for (from, to, severity, section, part) in cases {
        assert!(base.contains(from), "not in the base: {from}");
        let xml = base.replacen(from, to, 1);
        let found = problems(&xml);
        let hit = found.iter().find(|p| p.to_string().contains(part));
        let Some(hit) = hit else {
            panic!("{part:?} not found for {to:?}: {found:#?}");
        };
        let cited = format!("{standard} section {section}");
        assert_eq!(hit.severity, *severity, "{hit}");
        assert_eq!(hit.section, cited, "{hit}");
        assert!(hit.to_string().ends_with(&format!("({cited})")), "{hit}");
    }
}

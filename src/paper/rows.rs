//! The report's rows: a number beside the article's with its tolerance, a claim, or a number
//! of ours alone.

use serde::Serialize;

/// How close a number must be to the article's.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Tolerance {
    /// A fraction of the article's value.
    Relative(f64),
    /// An absolute difference, in the row's unit.
    Absolute(f64),
    /// The article states none, or the row is a yes/no claim.
    None,
}

/// One row of the report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Row {
    pub section: &'static str,
    pub quantity: String,
    pub unit: &'static str,
    pub article: Option<f64>,
    pub ours: Option<f64>,
    /// Ours minus the article's.
    pub difference: Option<f64>,
    pub tolerance: Tolerance,
    /// Inside the tolerance; for a claim, whether ours shows it; `None` where not judged.
    pub within: Option<bool>,
    pub note: String,
}

/// A number of ours beside the article's, judged against the tolerance.
pub(super) fn compare(
    section: &'static str,
    quantity: &str,
    unit: &'static str,
    article: f64,
    ours: f64,
    tolerance: Tolerance,
    note: &str,
) -> Row {
    let difference = ours - article;
    let within = match tolerance {
        Tolerance::Relative(f) => Some(difference.abs() <= f * article.abs()),
        Tolerance::Absolute(a) => Some(difference.abs() <= a + 1e-12),
        Tolerance::None => None,
    };
    Row {
        section,
        quantity: quantity.into(),
        unit,
        article: Some(article),
        ours: Some(ours),
        difference: Some(difference),
        tolerance,
        within,
        note: note.into(),
    }
}

/// A yes/no claim of the article, and whether ours shows it.
pub(super) fn claim(section: &'static str, quantity: &str, holds: bool, note: &str) -> Row {
    Row {
        section,
        quantity: quantity.into(),
        unit: "",
        article: None,
        ours: None,
        difference: None,
        tolerance: Tolerance::None,
        within: Some(holds),
        note: note.into(),
    }
}

/// A number the article does not print: ours alone (`NaN` for a row that is all note).
pub(super) fn ours_only(
    section: &'static str,
    quantity: &str,
    unit: &'static str,
    ours: f64,
    note: &str,
) -> Row {
    Row {
        section,
        quantity: quantity.into(),
        unit,
        article: None,
        ours: ours.is_finite().then_some(ours),
        difference: None,
        tolerance: Tolerance::None,
        within: None,
        note: note.into(),
    }
}

/// The tolerances the report judges by: thresholds within 2 %, grips within 2 cm, heights
/// within 3 cm, velocities within 15 % (`docs/reproduction.md` says why).
pub(super) const THRESHOLD: Tolerance = Tolerance::Relative(0.02);
pub(super) const GRIP_CM: Tolerance = Tolerance::Absolute(2.0);
pub(super) const HEIGHT_CM: Tolerance = Tolerance::Absolute(3.0);
pub(super) const VELOCITY: Tolerance = Tolerance::Relative(0.15);

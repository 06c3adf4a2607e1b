//! Planar chain mechanics: a model description in, its equations out.
//!
//! `derive(&model)` checks the description (all mistakes at once), derives kinematics,
//! Newton–Euler equations of motion in the form `M(q) q̈ = passive + actuation + Aᵀλ`,
//! constraint rows, joint reactions and energies, and — for a one-degree-of-freedom chain
//! whose constraint can be solved for the dependent angle — the article's reduced forms.

mod check;
mod derivation;
mod equations;
mod error;
mod model;
mod reduced;
mod solve;
mod suggest;
mod vector;

pub use derivation::{ConstraintRow, Derivation, JointReaction, LinkMoments, PointKinematics};
pub use equations::Equation;
pub use error::{ModelError, Place};
pub use model::{
    BASE, Branch, Constraint, Joint, Link, Locus, Model, Muscle, Point, PointMass, PointRef, Site,
};
pub use reduced::Reduced;
pub use suggest::{alternatives, did_you_mean, nearest, quoted, suggestion};

/// Checks a description without deriving it: every structural mistake, each naming its
/// element. For a front end that has found mistakes of its own and still wants to report
/// these alongside, before giving up on the derivation.
pub fn check(model: &Model) -> Vec<ModelError> {
    check::check(model).err().unwrap_or_default()
}

/// Checks and derives a model. Structural mistakes come back together, each naming its element;
/// an engine error in the derivation names the element whose step raised it.
pub fn derive(model: &Model) -> Result<Derivation, Vec<ModelError>> {
    let chain = check::check(model)?;
    let mut d = derivation::derive_chain(&chain).map_err(|e| vec![e])?;
    if let Some(i) = chain.independent {
        let positive = model.branch == Branch::Positive;
        d.reduced = Some(
            reduced::reduce(&d, i, positive)
                .map_err(|why| vec![ModelError::new(Place::Independent, why)])?,
        );
    }
    Ok(d)
}

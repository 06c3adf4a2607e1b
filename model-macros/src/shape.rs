//! What the generated items are sized and named by — the counts, the names and the indices —
//! known from the derivation, or, after a mistake, from the lowered description alone, so
//! that the emitted items and the fallback items share one table of signatures (`items`).

use liftchain_derive::mechanics::{Derivation, Place};
use proc_macro2::{Ident, Span};
use quote::format_ident;

use crate::ast::ModelInput;
use crate::lower::Lowered;

/// The model's sizes and names.
pub struct Shape {
    /// The module's name.
    pub name: String,
    /// Where the model is declared: generated code that fails to type-check points here.
    pub span: Span,
    /// The number of coordinates and of scalar constraint conditions.
    pub n: usize,
    pub c: usize,
    /// The fields of `Params` and of `Inputs`, and how many of the latter (the last ones)
    /// are muscle tensions.
    pub params: Vec<Ident>,
    pub inputs: Vec<Ident>,
    pub tensions: usize,
    /// The names of the coordinates, the reaction forces and the points.
    pub coords: Vec<String>,
    pub reactions: Vec<String>,
    pub points: Vec<String>,
    /// The one-degree-of-freedom part, for a model declared with `independent`.
    pub reduced: Option<ReducedShape>,
}

/// The one-degree-of-freedom part: indices and names of the reduced forms.
pub struct ReducedShape {
    /// Where `independent` is declared.
    pub span: Span,
    /// The independent and dependent coordinates, by index and name.
    pub i: usize,
    pub k: usize,
    pub independent: String,
    pub dependent: String,
    /// The joint torques, by index in `INPUTS` and name: the independent link's and the other.
    pub torque: usize,
    pub other: usize,
    pub torque_name: String,
    pub other_name: String,
    /// The constrained point's index in `POINTS`.
    pub point: usize,
}

/// The names as identifiers, each once: after a mistake (a symbol used twice, reported
/// already), so that the fallback module does not add a duplicate-field error.
fn idents<'a>(names: impl Iterator<Item = &'a str>) -> Vec<Ident> {
    let mut seen = std::collections::BTreeSet::new();
    names
        .filter(|n| seen.insert(*n))
        .map(|n| format_ident!("{n}"))
        .collect()
}

impl Shape {
    /// The shape of a derived model.
    pub fn of(input: &ModelInput, lowered: &Lowered, d: &Derivation) -> Shape {
        let index = |v: &[String], name: &str| {
            v.iter()
                .position(|x| x == name)
                .expect("a name the derivation made")
        };
        let coords: Vec<String> = d.coords.iter().map(|s| s.name().to_string()).collect();
        let points: Vec<String> = d.points.iter().map(|p| p.name.clone()).collect();
        let torques: Vec<String> = d.joint_torques().map(|s| s.name().to_string()).collect();
        let reduced = d.reduced.as_ref().map(|r| ReducedShape {
            span: lowered.span(&Place::Independent),
            i: index(&coords, r.independent.name()),
            k: index(&coords, r.dependent.name()),
            independent: r.independent.name().to_string(),
            dependent: r.dependent.name().to_string(),
            torque: index(&torques, r.torque.name()),
            other: index(&torques, r.other_torque.name()),
            torque_name: r.torque.name().to_string(),
            other_name: r.other_torque.name().to_string(),
            point: index(&points, &format!("{}.point", d.constraints[0].constraint)),
        });
        Shape {
            name: input.name.to_string(),
            span: input.name.span(),
            n: coords.len(),
            c: d.constraints.len(),
            params: idents(lowered.params.iter().map(|s| s.name())),
            inputs: idents(lowered.inputs().iter().map(|s| s.name())),
            tensions: lowered.model.muscles.len(),
            coords,
            reactions: d
                .constraints
                .iter()
                .map(|c| c.force.name().to_string())
                .collect(),
            points,
            reduced,
        }
    }

    /// The shape after a mistake, from the description alone: the counts and names that the
    /// declarations give (a missing name is `_`), and placeholder indices, since the crate
    /// does not compile and nothing runs.
    pub fn fallback(input: &ModelInput, lowered: &Lowered) -> Shape {
        let model = &lowered.model;
        let name = |s: Option<&liftchain_derive::Symbol>| s.map_or("_".into(), |s| s.name().into());
        let coords: Vec<String> = model.links.iter().map(|l| name(l.angle.as_ref())).collect();
        let reactions: Vec<String> = model
            .constraints
            .iter()
            .flat_map(|c| (0..c.locus.rank()).map(|r| name(c.forces.get(r))))
            .collect();
        let reduced = model.independent.as_ref().map(|s| ReducedShape {
            span: lowered.span(&Place::Independent),
            i: 0,
            k: 0,
            independent: s.name().to_string(),
            dependent: "_".into(),
            torque: 0,
            other: 0,
            torque_name: "_".into(),
            other_name: "_".into(),
            point: 0,
        });
        Shape {
            name: input.name.to_string(),
            span: input.name.span(),
            n: coords.len(),
            c: reactions.len(),
            params: idents(lowered.params.iter().map(|s| s.name())),
            inputs: idents(lowered.inputs().iter().map(|s| s.name())),
            tensions: lowered.model.muscles.len(),
            coords,
            reactions,
            points: lowered.model.point_names(),
            reduced,
        }
    }
}

//! Emission: the derived equations become the bodies of the generated module's functions,
//! each one straight-line `Program` printed by `liftchain-derive`, so that nothing is
//! computed twice and nothing allocates. The signatures are `items`' table; the numeric
//! algorithms every model shares are `::liftchain::__private`'s; what is left here is what
//! is model-specific: the derived expressions.

mod names;
mod validation;

use liftchain_derive::mechanics::{Derivation, Reduced};
use liftchain_derive::{Expr, Symbol};
use proc_macro2::TokenStream;
use quote::quote;

use crate::ast::ModelInput;
use crate::lower::Lowered;
use crate::shape::Shape;
use names::Names;

/// The derived bodies of the chain's functions: each a block that evaluates to an array.
/// The mass matrix, forcing, constraint rows and power are the general path's forms over
/// shared sines and cosines (`GeneralBodies`), which the plain functions call.
pub struct Bodies {
    pub reactions: TokenStream,
    pub kinetic: TokenStream,
    pub potential: TokenStream,
    pub positions: TokenStream,
    pub velocities: TokenStream,
    pub accelerations: TokenStream,
    /// The body of `Params::validate`.
    pub validate: TokenStream,
    /// The audit table's rows.
    pub equations: Vec<TokenStream>,
    pub reduced: Option<ReducedBodies>,
    /// The general path's bodies over shared sines and cosines.
    pub general: GeneralBodies,
}

/// The chain's residual, Jacobian, mass matrix, forcing, −Ȧq̇ and power over the placeholders
/// `s{i}`, `c{i}` for the sine and cosine of each link angle.
pub struct GeneralBodies {
    pub residual: TokenStream,
    pub jacobian: TokenStream,
    pub mass: TokenStream,
    pub forcing: TokenStream,
    pub velocity: TokenStream,
    pub power: TokenStream,
    /// Each point's position, velocity and acceleration, (x, y) each.
    pub points: Vec<TokenStream>,
    /// What a sample adds to the motion: each joint's reaction (x, y), then the kinetic and
    /// the potential energy.
    pub sample: TokenStream,
}

impl GeneralBodies {
    fn new(d: &Derivation, names: &Names) -> syn::Result<GeneralBodies> {
        let locals: Vec<(Symbol, String)> = (0..d.coords.len())
            .flat_map(|i| [format!("s{i}"), format!("c{i}")])
            .map(|n| (Symbol::placeholder(&n), n))
            .collect();
        let trig: Vec<(Symbol, Expr, Expr)> = d
            .coords
            .iter()
            .enumerate()
            .map(|(i, c)| {
                let [s, k] = [2 * i, 2 * i + 1].map(|j| Expr::symbol(&locals[j].0));
                (c.clone(), s, k)
            })
            .collect();
        let fused = Names {
            locals,
            ..names.clone()
        };
        let body = |exprs: Vec<Expr>| -> syn::Result<TokenStream> {
            let shared = exprs
                .iter()
                .map(|e| {
                    e.with_trig(&trig)
                        .map_err(|e| syn::Error::new(names.span, e))
                })
                .collect::<syn::Result<Vec<_>>>()?;
            fused.body(&shared)
        };
        Ok(GeneralBodies {
            residual: body(d.constraints.iter().map(|c| c.residual.clone()).collect())?,
            jacobian: body(
                d.constraints
                    .iter()
                    .flat_map(|c| c.jacobian.clone())
                    .collect(),
            )?,
            mass: body(d.mass_matrix.iter().flatten().cloned().collect())?,
            forcing: body(
                d.passive
                    .iter()
                    .zip(&d.actuation)
                    .map(|(p, a)| p + a)
                    .collect(),
            )?,
            velocity: body(
                d.constraints
                    .iter()
                    .map(|c| c.velocity_term.clone())
                    .collect(),
            )?,
            power: body(vec![d.actuator_power.clone()])?,
            sample: body(
                flat(&d.joint_reactions, |r| &r.force)
                    .into_iter()
                    .chain([d.kinetic_energy.clone(), d.potential_energy.clone()])
                    .collect(),
            )?,
            points: d
                .points
                .iter()
                .map(|p| {
                    let [x, v, a] = [&p.position, &p.velocity, &p.acceleration];
                    body(x.iter().chain(v).chain(a).cloned().collect())
                })
                .collect::<syn::Result<_>>()?,
        })
    }
}

/// The derived bodies of the one-degree-of-freedom functions.
pub struct ReducedBodies {
    /// cos and sin of the dependent angle (A1), from the independent angle's.
    pub angle: TokenStream,
    /// The dependent rate (3).
    pub rate: TokenStream,
    /// (18) solved for the independent acceleration, and the inputs' power, over shared
    /// sines and cosines.
    pub forward_shared: TokenStream,
    pub power_shared: TokenStream,
    /// Whether those two need the dependent angle itself (outside a sine or cosine).
    pub needs_angle: bool,
    /// The dependent acceleration (4).
    pub accel: TokenStream,
    /// (18) solved for the independent joint's torque, and the reaction (9).
    pub inverse: TokenStream,
    pub reaction: TokenStream,
    /// The statics (19), with τd = k τi, and (21).
    pub statics: TokenStream,
    pub statics_ratio: TokenStream,
    pub statics_other: TokenStream,
    /// The constrained point (25), the angle and height at full extension.
    pub endpoint: TokenStream,
    pub end_angle: TokenStream,
    pub end_height: TokenStream,
}

/// The generated module of a derived model.
pub fn emit(input: &ModelInput, lowered: &Lowered, d: &Derivation) -> syn::Result<TokenStream> {
    let shape = Shape::of(input, lowered, d);
    let names = Names {
        coords: d.coords.clone(),
        reactions: d.constraints.iter().map(|c| c.force.clone()).collect(),
        ratio: d.reduced.as_ref().map(|r| r.ratio_symbol.clone()),
        locals: Vec::new(),
        span: shape.span,
    };
    let bodies = Bodies {
        validate: validation::body(lowered, d, &names)?,
        reduced: match (&d.reduced, &shape.reduced) {
            (Some(r), Some(at)) => Some(ReducedBodies::new(
                r,
                d,
                &Names {
                    span: at.span,
                    ..names.clone()
                },
            )?),
            _ => None,
        },
        equations: equations(d),
        ..Bodies::new(d, &names)?
    };
    Ok(crate::items::module(input, &shape, Some(&bodies)))
}

/// The expressions of each part of the derivation, flattened in row order.
fn flat<'a, T: 'a, const K: usize>(
    v: impl IntoIterator<Item = &'a T>,
    part: impl Fn(&'a T) -> &'a [Expr; K],
) -> Vec<Expr> {
    v.into_iter()
        .flat_map(|x| part(x).iter().cloned())
        .collect()
}

impl Bodies {
    /// The chain's bodies (the reduced ones, the validation and the table are added by `emit`).
    fn new(d: &Derivation, names: &Names) -> syn::Result<Bodies> {
        let one = |e: &Expr| names.body(std::slice::from_ref(e));
        Ok(Bodies {
            reactions: names.body(&flat(&d.joint_reactions, |r| &r.force))?,
            kinetic: one(&d.kinetic_energy)?,
            potential: one(&d.potential_energy)?,
            positions: names.body(&flat(&d.points, |p| &p.position))?,
            velocities: names.body(&flat(&d.points, |p| &p.velocity))?,
            accelerations: names.body(&flat(&d.points, |p| &p.acceleration))?,
            validate: TokenStream::new(),
            equations: Vec::new(),
            reduced: None,
            general: GeneralBodies::new(d, names)?,
        })
    }
}

impl ReducedBodies {
    fn new(r: &Reduced, d: &Derivation, names: &Names) -> syn::Result<ReducedBodies> {
        // The one-degree-of-freedom path computes sin and cos of each angle once: the
        // dependent angle's come from the constraint (A1), and sines and cosines of sums and
        // differences are expanded in them.
        let locals = ["si", "ci", "sd", "cd"].map(|n| (Symbol::placeholder(n), n.to_string()));
        let local = |i: usize| Expr::symbol(&locals[i].0);
        let trig = [
            (r.independent.clone(), local(0), local(1)),
            (r.dependent.clone(), local(2), local(3)),
        ];
        let fused = Names {
            locals: locals.to_vec(),
            ..names.clone()
        };
        let shared = |e: &Expr| -> syn::Result<Expr> {
            e.with_trig(&trig)
                .map_err(|e| syn::Error::new(names.span, e))
        };
        let (forward_t, power_t) = (
            shared(&r.independent_acceleration)?,
            shared(&d.actuator_power)?,
        );
        // The dependent angle itself (an acos or asin) is computed for constant inputs only
        // where the acceleration or the power holds it outside a sine or cosine.
        let needs_angle = forward_t.contains(&r.dependent) || power_t.contains(&r.dependent);
        let one = |e: &Expr| names.body(std::slice::from_ref(e));
        Ok(ReducedBodies {
            angle: fused.body(&[shared(&r.dependent_cos)?, shared(&r.dependent_sin)?])?,
            rate: fused.body(&[shared(&r.rate)?])?,
            forward_shared: fused.body(&[forward_t])?,
            power_shared: fused.body(&[power_t])?,
            needs_angle,
            accel: one(&r.acceleration)?,
            inverse: one(&r.eom_torque)?,
            reaction: one(&r.reaction)?,
            statics: one(&r.static_torque)?,
            statics_ratio: one(&r.static_torque_ratio)?,
            statics_other: one(&r.static_other_alone)?,
            endpoint: names.body(&r.endpoint)?,
            end_angle: one(&r.end_angle)?,
            end_height: one(&r.end_height)?,
        })
    }
}

/// The audit table's rows: every derived equation with its name, number, text and LaTeX.
fn equations(d: &Derivation) -> Vec<TokenStream> {
    d.equations()
        .into_iter()
        .map(|e| {
            let (name, text, latex) = (&e.name, e.text(), e.latex());
            let article = match e.article {
                Some(a) => quote! { ::core::option::Option::Some(#a) },
                None => quote! { ::core::option::Option::None },
            };
            quote! {
                ::liftchain::EquationInfo { name: #name, article: #article, text: #text, latex: #latex }
            }
        })
        .collect()
}

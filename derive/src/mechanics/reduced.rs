//! The reduced forms of a one-degree-of-freedom chain of two links with one scalar
//! constraint (the article's model): the dependent angle in closed form (A1), its
//! derivatives (2)–(4), the scalar equation of motion solved for the independent joint's
//! torque (18), the reaction force (9), the statics (19)–(21) and the endpoint (25).

use super::derivation::Derivation;
use super::solve::{replace, solve_angle, solve_linear};
use crate::error::Result;
use crate::expr::Expr;
use crate::symbol::Symbol;
use crate::zero::Relation;

/// The article's closed forms for a one-degree-of-freedom chain. Expressions use the
/// independent angle and, where the article keeps it, the dependent one.
#[derive(Debug, Clone)]
pub struct Reduced {
    pub independent: Symbol,
    pub dependent: Symbol,
    /// (A1): cos and sin of the dependent angle in terms of the independent one.
    pub dependent_cos: Expr,
    pub dependent_sin: Expr,
    /// The constraint as side relations: cos θd = …, sin θd = …, θ̇d = (3), θ̈d = (4).
    pub relations: Vec<Relation>,
    /// (2) dθd/dθi.
    pub ratio: Expr,
    /// (3) θ̇d.
    pub rate: Expr,
    /// (4) θ̈d.
    pub acceleration: Expr,
    /// The joint torques of the independent and the dependent link (τ1, τ2 in the article).
    pub torque: Symbol,
    pub other_torque: Symbol,
    /// (18): τ_i from the state, θ̈i and τ_d (keeps θd, θ̇d, θ̈d, as the article does).
    pub eom_torque: Expr,
    /// (18) solved for θ̈i, with θ̈d from (4): the one-degree-of-freedom forward dynamics.
    pub independent_acceleration: Expr,
    /// The reduced equation of motion, `Σ_k (∂θ_k/∂θi) · residual_k` (the constraint force
    /// drops out), zero on motions.
    pub eom_residual: Expr,
    /// The constraint's reaction force (9), from the constrained link's balance.
    pub reaction_force: Symbol,
    pub reaction: Expr,
    /// (8): τ_d from the constrained link's balance, with the reaction force as a symbol.
    pub link_torque: Expr,
    /// (19): the static τ_i for a given τ_d.
    pub static_torque: Expr,
    /// (20): the static τ_i with τ_d = 0.
    pub static_torque_alone: Expr,
    /// (21): the static τ_d with τ_i = 0.
    pub static_other_alone: Expr,
    /// The static τ_i when τ_d = k τ_i, with `ratio_symbol` as k.
    pub ratio_symbol: Symbol,
    pub static_torque_ratio: Expr,
    /// (25): the constrained point's (x, y) with the dependent angle eliminated.
    pub endpoint: [Expr; 2],
    /// The angle at full extension (all links aligned), where the lift ends, and the
    /// constrained point's height there.
    pub end_angle: Expr,
    pub end_height: Expr,
}

/// Derives the reduced forms, or explains why the chain has none.
pub(crate) fn reduce(
    d: &Derivation,
    independent: usize,
    positive: bool,
) -> std::result::Result<Reduced, String> {
    if d.coords.len() != 2 || d.constraints.len() != 1 {
        return Err(format!(
            "a reduced form needs two links and one scalar constraint; this chain has {} link(s) and {} constraint condition(s)",
            d.coords.len(),
            d.constraints.len()
        ));
    }
    let (i, k) = (independent, 1 - independent);
    let torques: Vec<Symbol> = d.torques.iter().flatten().cloned().collect();
    if torques.len() != 2 {
        return Err("a reduced form needs a torque on both joints".into());
    }
    reduce_two(d, i, k, positive).map_err(|e| e.to_string())
}

fn reduce_two(d: &Derivation, i: usize, k: usize, positive: bool) -> Result<Reduced> {
    let (ti, tk) = (d.coords[i].clone(), d.coords[k].clone());
    let (rates, accels) = (d.rates(), d.accelerations());
    let c = &d.constraints[0];
    let (cos_k, sin_k) = solve_angle(&c.residual, &tk, positive)?.ok_or_else(|| {
        crate::error::Error::UnsupportedRelation {
            lhs: c.residual.to_string(),
            rhs: format!("not of the form α cos {tk} + β sin {tk} = γ"),
        }
    })?;
    let ratio = (-&c.jacobian[i]).div(&c.jacobian[k])?;
    let rate = &ratio * Expr::symbol(&rates[i]);
    let acceleration = rate.time_derivative()?.subs1(&rates[k], &rate)?;
    let tk_expr = Expr::symbol(&tk);
    let relations = vec![
        Relation::new(&tk_expr.cos(), &cos_k)?,
        Relation::new(&tk_expr.sin(), &sin_k)?,
        Relation::new(&Expr::symbol(&rates[k]), &rate)?,
        Relation::new(&Expr::symbol(&accels[k]), &acceleration)?,
    ];

    // Projected on the constraint's tangent (1, dθd/dθi) the reaction drops out exactly.
    let free = d.unconstrained_residuals();
    let eom_residual = &free[i] + &ratio * &free[k];
    let residuals = d.residuals();
    let torque = d.torques[i].clone().expect("checked");
    let other_torque = d.torques[k].clone().expect("checked");
    let eom_torque = solve_linear(&eom_residual, &torque)?;
    let independent_acceleration =
        solve_linear(&eom_residual.subs1(&accels[k], &acceleration)?, &accels[i])?;
    let reaction = solve_linear(&residuals[k], &c.force)?;
    let link_torque = solve_linear(&residuals[k], &other_torque)?;

    let at_rest: std::collections::BTreeMap<Symbol, Expr> = rates
        .iter()
        .chain(&accels)
        .map(|s| (s.clone(), Expr::int(0)))
        .collect();
    let static_eq = eom_residual.subs(&at_rest)?;
    let static_torque = solve_linear(&static_eq, &torque)?;
    let static_torque_alone = static_torque.subs1(&other_torque, &Expr::int(0))?;
    let static_other_alone =
        solve_linear(&static_eq.subs1(&torque, &Expr::int(0))?, &other_torque)?;
    let ratio_symbol = ["k", "k_ratio", "torque_ratio"]
        .iter()
        .map(|n| Symbol::param(n).expect("valid name"))
        .find(|s| {
            !static_eq.contains(s)
                && !d.kinetic_energy.contains(s)
                && !d.potential_energy.contains(s)
        })
        .expect("one of the names is free");
    let with_ratio = static_eq.subs1(
        &other_torque,
        &(Expr::symbol(&ratio_symbol) * Expr::symbol(&torque)),
    )?;
    let static_torque_ratio = solve_linear(&with_ratio, &torque)?;

    let point = d
        .points
        .iter()
        .find(|p| p.name == format!("{}.point", c.constraint))
        .expect("constraint point");
    let eliminate = |e: &Expr| -> Result<Expr> {
        replace(&replace(e, &tk_expr.cos(), &cos_k)?, &tk_expr.sin(), &sin_k)
    };
    let endpoint = [
        eliminate(&point.position[0])?,
        eliminate(&point.position[1])?,
    ];

    // Full extension: both angles equal; solve the constraint for that common angle.
    let ti_expr = Expr::symbol(&ti);
    let aligned = c.residual.subs1(&tk, &ti_expr)?;
    let (cos_e, sin_e) = solve_angle(&aligned, &ti, positive)?.ok_or_else(|| {
        crate::error::Error::UnsupportedRelation {
            lhs: aligned.to_string(),
            rhs: format!("not of the form α cos {ti} + β sin {ti} = γ"),
        }
    })?;
    let end_angle = if positive {
        cos_e.acos()
    } else {
        -cos_e.acos()
    };
    let straight = point.position[1].subs1(&tk, &ti_expr)?;
    let end_height = replace(
        &replace(&straight, &ti_expr.cos(), &cos_e)?,
        &ti_expr.sin(),
        &sin_e,
    )?;

    Ok(Reduced {
        independent: ti,
        dependent: tk,
        dependent_cos: cos_k,
        dependent_sin: sin_k,
        relations,
        ratio,
        rate,
        acceleration,
        torque,
        other_torque,
        eom_torque,
        independent_acceleration,
        eom_residual,
        reaction_force: c.force.clone(),
        reaction,
        link_torque,
        static_torque,
        static_torque_alone,
        static_other_alone,
        ratio_symbol,
        static_torque_ratio,
        endpoint,
        end_angle,
        end_height,
    })
}

//! Small exact solves the derivation needs: a linear equation for one symbol, and a
//! constraint `α cos θ + β sin θ = γ` for the cosine and sine of θ.

use crate::canon::rat;
use crate::error::{Error, Result};
use crate::expr::Expr;
use crate::symbol::Symbol;
use crate::zero::is_identically_zero;

/// x from `eq = 0`, where `eq` is linear in `x` with a coefficient that is not zero.
pub(crate) fn solve_linear(eq: &Expr, x: &Symbol) -> Result<Expr> {
    let a = eq.diff(x);
    if !is_identically_zero(&a.diff(x)) {
        return Err(Error::UnsupportedRelation {
            lhs: eq.to_string(),
            rhs: format!("not linear in `{x}`"),
        });
    }
    let b = eq.subs1(x, &Expr::int(0))?;
    (-b).div(&a)
}

/// Replaces every occurrence of the node `target` by `by`.
pub(crate) fn replace(e: &Expr, target: &Expr, by: &Expr) -> Result<Expr> {
    e.rewrite(&mut |node, children| {
        if node == target {
            Ok(by.clone())
        } else {
            node.with_children(children)
        }
    })
}

/// cos θ and sin θ from `g = 0`, with g = α cos θ + β sin θ − γ and α, β, γ free of θ, on the
/// branch where the sine (for β = 0) or the cosine (for α = 0) has the sign `positive`;
/// in general θ = atan2(β, α) ± acos(γ/√(α² + β²)), the sign chosen the same way.
/// `None` if g is not of that form.
pub(crate) fn solve_angle(
    g: &Expr,
    theta: &Symbol,
    positive: bool,
) -> Result<Option<(Expr, Expr)>> {
    let t = Expr::symbol(theta);
    let (c_atom, s_atom) = (t.cos(), t.sin());
    let c = Symbol::placeholder("cos");
    let s = Symbol::placeholder("sin");
    let h = replace(
        &replace(g, &c_atom, &Expr::symbol(&c))?,
        &s_atom,
        &Expr::symbol(&s),
    )?;
    if h.contains(theta) {
        return Ok(None);
    }
    let (alpha, beta) = (h.diff(&c), h.diff(&s));
    if alpha.contains(&c) || alpha.contains(&s) || beta.contains(&c) || beta.contains(&s) {
        return Ok(None);
    }
    let gamma = -h.subs1(&c, &Expr::int(0))?.subs1(&s, &Expr::int(0))?;
    let sign = Expr::int(if positive { 1 } else { -1 });
    let root = |x: &Expr| -> Result<Expr> { (1 - x.pow_rational_unchecked(&rat(2))).sqrt() };
    Ok(Some(if is_identically_zero(&beta) {
        let cos = gamma.div(&alpha)?;
        let sin = &sign * root(&cos)?;
        (cos, sin)
    } else if is_identically_zero(&alpha) {
        let sin = gamma.div(&beta)?;
        let cos = &sign * root(&sin)?;
        (cos, sin)
    } else {
        let r2 = alpha.pow_rational_unchecked(&rat(2)) + beta.pow_rational_unchecked(&rat(2));
        let w = (&r2 - gamma.pow_rational_unchecked(&rat(2))).sqrt()?;
        let cos = (&alpha * &gamma - &sign * &beta * &w).div(&r2)?;
        let sin = (&beta * &gamma + &sign * &alpha * &w).div(&r2)?;
        (cos, sin)
    }))
}

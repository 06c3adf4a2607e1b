//! Printing: the text form (which parses back), LaTeX, and what both share: splitting a
//! product into numerator and denominator.

mod latex;
mod text;

use num_traits::{One, Signed, Zero};

use crate::expr::{Expr, ExprKind, Rational};

/// A term as printers show it: `sign · (numer / denom)`, each side a list of
/// (base, positive exponent) with the numeric coefficient split between the two.
struct Fraction {
    negative: bool,
    numer_coeff: Rational,
    denom_coeff: Rational,
    numer: Vec<(Expr, Rational)>,
    denom: Vec<(Expr, Rational)>,
}

impl Fraction {
    /// The fraction form of a product or power; `None` for other kinds.
    fn of(e: &Expr) -> Option<Fraction> {
        let (coeff, factors): (Rational, Vec<Expr>) = match e.kind() {
            ExprKind::Mul { coeff, factors } => (coeff.clone(), factors.clone()),
            ExprKind::Pow { exp, .. } if exp.is_negative() => (Rational::one(), vec![e.clone()]),
            ExprKind::Num(c) if !c.is_integer() => (c.clone(), vec![]),
            _ => return None,
        };
        let mut f = Fraction {
            negative: coeff.is_negative(),
            numer_coeff: Rational::from_integer(coeff.numer().abs()),
            denom_coeff: Rational::from_integer(coeff.denom().clone()),
            numer: vec![],
            denom: vec![],
        };
        for factor in factors {
            let (base, exp) = match factor.kind() {
                ExprKind::Pow { base, exp } => (base.clone(), exp.clone()),
                _ => (factor.clone(), Rational::one()),
            };
            if exp.is_negative() {
                f.denom.push((base, -exp))
            } else {
                f.numer.push((base, exp))
            }
        }
        Some(f)
    }
}

/// The order a sum's terms print in: positive terms, a positive constant, negative terms,
/// a negative constant; each group in canonical order. So `1 - cos(x)^2`, `b - a`, `x - 1`.
fn sum_order(constant: &Rational, terms: &[Expr]) -> Vec<Expr> {
    let (neg, pos): (Vec<&Expr>, Vec<&Expr>) = terms.iter().partition(|t| t.is_negative());
    let c = (!constant.is_zero()).then(|| Expr::num(constant.clone()));
    let (c_pos, c_neg) = if constant.is_negative() {
        (None, c)
    } else {
        (c, None)
    };
    pos.into_iter()
        .cloned()
        .chain(c_pos)
        .chain(neg.into_iter().cloned())
        .chain(c_neg)
        .collect()
}

/// Whether printing `e` as a product factor needs parentheses (sums do).
fn is_sum(e: &Expr) -> bool {
    matches!(e.kind(), ExprKind::Add { .. })
}

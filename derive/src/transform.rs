//! Whole-expression rewrites: the free symbols, substitution, and expansion of products of sums.

use std::collections::{BTreeMap, BTreeSet, HashMap};

use crate::canon::rat;
use crate::error::Result;
use crate::expr::{Expr, ExprKind, Func, Rational};
use crate::symbol::Symbol;

impl Expr {
    /// The symbols this expression depends on, in the canonical symbol order.
    pub fn symbols(&self) -> BTreeSet<Symbol> {
        let mut out = BTreeSet::new();
        let mut seen = std::collections::HashSet::new();
        let mut stack = vec![self.clone()];
        while let Some(e) = stack.pop() {
            if !seen.insert(e.id()) {
                continue;
            }
            if let ExprKind::Sym(s) = e.kind() {
                out.insert(s.clone());
            }
            stack.extend(e.children().iter().cloned());
        }
        out
    }

    /// Whether `s` occurs in this expression.
    pub fn contains(&self, s: &Symbol) -> bool {
        self.symbols().contains(s)
    }

    /// Rebuilds this node from new children through the canonical constructors.
    pub(crate) fn with_children(&self, children: Vec<Expr>) -> Result<Expr> {
        Ok(match self.kind() {
            ExprKind::Num(_) | ExprKind::Sym(_) => self.clone(),
            ExprKind::Add { constant, .. } => {
                Expr::sum(children.into_iter().chain([Expr::num(constant.clone())]))
            }
            ExprKind::Mul { coeff, .. } => {
                Expr::product(children.into_iter().chain([Expr::num(coeff.clone())]))
            }
            ExprKind::Pow { exp, .. } => children[0].pow_rational(exp)?,
            ExprKind::Func { func, .. } => match func {
                Func::Sin => children[0].sin(),
                Func::Cos => children[0].cos(),
                Func::Acos => children[0].acos(),
                Func::Atan2 => Expr::atan2(&children[0], &children[1]),
            },
        })
    }

    /// Bottom-up rewrite: `f` sees each node after its children were rewritten.
    pub(crate) fn rewrite(
        &self,
        f: &mut dyn FnMut(&Expr, Vec<Expr>) -> Result<Expr>,
    ) -> Result<Expr> {
        fn go(
            e: &Expr,
            f: &mut dyn FnMut(&Expr, Vec<Expr>) -> Result<Expr>,
            memo: &mut HashMap<usize, Expr>,
        ) -> Result<Expr> {
            if let Some(r) = memo.get(&e.id()) {
                return Ok(r.clone());
            }
            let children = e
                .children()
                .iter()
                .map(|c| go(c, f, memo))
                .collect::<Result<Vec<_>>>()?;
            let r = f(e, children)?;
            memo.insert(e.id(), r.clone());
            Ok(r)
        }
        go(self, f, &mut HashMap::new())
    }

    /// Replaces symbols by expressions, all at once. Fails if the result divides by zero.
    pub fn subs(&self, map: &BTreeMap<Symbol, Expr>) -> Result<Expr> {
        self.rewrite(&mut |e, children| match e.kind() {
            ExprKind::Sym(s) => Ok(map.get(s).cloned().unwrap_or_else(|| e.clone())),
            _ => e.with_children(children),
        })
    }

    /// Replaces one symbol by an expression.
    pub fn subs1(&self, s: &Symbol, by: &Expr) -> Result<Expr> {
        self.subs(&BTreeMap::from([(s.clone(), by.clone())]))
    }

    /// Names the quantity q = `base`^`exp` (exp ≠ 0) by the symbol `name`, for printing a
    /// shared subexpression once (a muscle's length): every power `base`^r becomes
    /// `name`^(r / exp), and `base` itself `name`^(1 / exp).
    pub(crate) fn name_powers(&self, base: &Expr, exp: &Rational, name: &Symbol) -> Result<Expr> {
        let named = Expr::symbol(name);
        self.rewrite(&mut |e, children| {
            if e == base {
                return named.pow_rational(&exp.recip());
            }
            match e.kind() {
                ExprKind::Pow { base: b, exp: r } if b == base => named.pow_rational(&(r / exp)),
                _ => e.with_children(children),
            }
        })
    }

    /// Replaces the sine and cosine of every integer combination Σ nᵢ θᵢ of the given angles
    /// by its angle-addition expansion in the given sin θᵢ and cos θᵢ (typically placeholders
    /// an emitter computes once): sin(θ1 − θ2) becomes s1 c2 − c1 s2. Other sines and cosines
    /// are kept.
    pub fn with_trig(&self, angles: &[(Symbol, Expr, Expr)]) -> Result<Expr> {
        self.rewrite(&mut |e, children| match e.kind() {
            ExprKind::Func {
                func: func @ (Func::Sin | Func::Cos),
                ..
            } => match combination(&children[0], angles) {
                Some(terms) => {
                    let (mut s, mut c) = (Expr::int(0), Expr::int(1));
                    for (k, n) in terms {
                        let (_, sk, ck) = &angles[k];
                        let sk = if n < 0 { -sk } else { sk.clone() };
                        for _ in 0..n.unsigned_abs() {
                            (s, c) = (&s * ck + &c * &sk, &c * ck - &s * &sk);
                        }
                    }
                    Ok(if *func == Func::Sin { s } else { c })
                }
                None => e.with_children(children),
            },
            _ => e.with_children(children),
        })
    }

    /// Distributes products over sums and expands positive integer powers of sums, everywhere.
    pub fn expand(&self) -> Expr {
        self.rewrite(&mut |e, children| {
            Ok(match e.kind() {
                ExprKind::Mul { coeff, .. } => {
                    children.iter().fold(Expr::num(coeff.clone()), distribute)
                }
                ExprKind::Pow { exp, .. } if exp.is_integer() && *exp > rat(0) => {
                    let n: usize = exp.to_integer().try_into().unwrap_or(0);
                    (0..n).fold(Expr::int(1), |acc, _| distribute(acc, &children[0]))
                }
                // Expansion keeps a base's value, so a base that was not zero still is not.
                ExprKind::Pow { exp, .. } => children[0].pow_rational_unchecked(exp),
                _ => e.with_children(children)?,
            })
        })
        .unwrap_or_else(|_| self.clone())
    }
}

/// `e` as Σ nᵢ θᵢ over the angles (index, integer multiple), or `None` if it is not one.
fn combination(e: &Expr, angles: &[(Symbol, Expr, Expr)]) -> Option<Vec<(usize, i64)>> {
    let term = |t: &Expr| -> Option<(usize, i64)> {
        let (n, sym) = match t.kind() {
            ExprKind::Sym(s) => (1, s),
            ExprKind::Mul { coeff, factors } if coeff.is_integer() && factors.len() == 1 => (
                i64::try_from(coeff.to_integer()).ok()?,
                factors[0].as_symbol()?,
            ),
            _ => return None,
        };
        let k = angles.iter().position(|(a, _, _)| a == sym)?;
        // Beyond a few turns the expansion grows faster than it saves.
        (n.abs() <= 4).then_some((k, n))
    };
    match e.kind() {
        ExprKind::Add { constant, terms } if *constant == rat(0) => {
            terms.iter().map(term).collect()
        }
        ExprKind::Add { .. } => None,
        _ => term(e).map(|t| vec![t]),
    }
}

/// The expanded product of two expanded expressions, like terms collected at once so that
/// a product of k sums never holds more terms than its expansion.
fn distribute(acc: Expr, factor: &Expr) -> Expr {
    let parts = |e: &Expr| -> Vec<Expr> {
        match e.kind() {
            ExprKind::Add { constant, terms } => std::iter::once(Expr::num(constant.clone()))
                .chain(terms.iter().cloned())
                .collect(),
            _ => vec![e.clone()],
        }
    };
    let (left, right) = (parts(&acc), parts(factor));
    Expr::sum(
        left.iter()
            .flat_map(|t| right.iter().map(move |p| expand_again(t * p))),
    )
}

/// A product of expanded terms can hold a new sum (√(a+1)·√(a+1) = a + 1): expand it too.
fn expand_again(product: Expr) -> Expr {
    let has_sum = product.children().iter().any(|f| match f.kind() {
        ExprKind::Add { .. } => true,
        ExprKind::Pow { base, exp } => {
            matches!(base.kind(), ExprKind::Add { .. }) && exp.is_integer() && *exp > rat(0)
        }
        _ => false,
    });
    if has_sum && matches!(product.kind(), ExprKind::Mul { .. }) {
        product.expand()
    } else {
        product
    }
}

//! Differentiation: partial derivatives by any symbol, and total time derivatives by the chain rule.

use std::collections::HashMap;

use crate::canon::{half, rat};
use crate::error::{Error, Result};
use crate::expr::{Expr, ExprKind, Func};
use crate::symbol::{Symbol, SymbolKind};

impl Expr {
    /// ∂self/∂s, treating every other symbol as independent of `s`.
    pub fn diff(&self, s: &Symbol) -> Expr {
        let mut memo = HashMap::new();
        self.diff_memo(s, &mut memo)
    }

    fn diff_memo(&self, s: &Symbol, memo: &mut HashMap<usize, Expr>) -> Expr {
        if let Some(d) = memo.get(&self.id()) {
            return d.clone();
        }
        let d = match self.kind() {
            ExprKind::Num(_) => Expr::int(0),
            ExprKind::Sym(x) => Expr::int(i64::from(x == s)),
            ExprKind::Add { terms, .. } => Expr::sum(terms.iter().map(|t| t.diff_memo(s, memo))),
            ExprKind::Mul { coeff, factors } => {
                let mut terms = Vec::with_capacity(factors.len());
                for (i, f) in factors.iter().enumerate() {
                    let df = f.diff_memo(s, memo);
                    if df.is_zero() {
                        continue;
                    }
                    let others = factors
                        .iter()
                        .enumerate()
                        .filter(|&(j, _)| j != i)
                        .map(|(_, g)| g.clone());
                    terms.push(Expr::product(others.chain([df, Expr::num(coeff.clone())])));
                }
                Expr::sum(terms)
            }
            ExprKind::Pow { base, exp } => {
                let db = base.diff_memo(s, memo);
                if db.is_zero() {
                    Expr::int(0)
                } else {
                    // A base that is a power's base is not identically zero, so the lowered power is valid.
                    let lowered = base.pow_rational_unchecked(&(exp - rat(1)));
                    Expr::product([Expr::num(exp.clone()), lowered, db])
                }
            }
            ExprKind::Func { func, args } => {
                let du = args[0].diff_memo(s, memo);
                let dx = args.get(1).map(|x| x.diff_memo(s, memo));
                if du.is_zero() && dx.as_ref().is_none_or(Expr::is_zero) {
                    memo.insert(self.id(), Expr::int(0));
                    return Expr::int(0);
                }
                match func {
                    Func::Sin => args[0].cos() * du,
                    Func::Cos => -(args[0].sin() * du),
                    Func::Acos => {
                        let root = (1 - args[0].pow_rational_unchecked(&rat(2)))
                            .pow_rational_unchecked(&half(-1));
                        -(du * root)
                    }
                    Func::Atan2 => {
                        let (y, x) = (&args[0], &args[1]);
                        let dx = dx.unwrap_or_else(|| Expr::int(0));
                        let r2 = Expr::sum([
                            y.pow_rational_unchecked(&rat(2)),
                            x.pow_rational_unchecked(&rat(2)),
                        ]);
                        (x * du - y * dx) * r2.pow_rational_unchecked(&rat(-1))
                    }
                }
            }
        };
        memo.insert(self.id(), d.clone());
        d
    }

    /// d/dt of self: Σ ∂self/∂q⁽ᵏ⁾ · q⁽ᵏ⁺¹⁾ over the coordinates q and their derivatives.
    /// Parameters are constant; an input has no known rate, so its presence is an error.
    pub fn time_derivative(&self) -> Result<Expr> {
        let mut terms = Vec::new();
        for s in self.symbols() {
            match s.kind() {
                SymbolKind::Param => {}
                SymbolKind::Input => {
                    return Err(Error::NoTimeDerivative {
                        symbol: s.to_string(),
                    });
                }
                SymbolKind::Coord { .. } => {
                    let next = s.dot().ok_or_else(|| Error::NoTimeDerivative {
                        symbol: s.to_string(),
                    })?;
                    terms.push(self.diff(&s) * Expr::symbol(&next));
                }
            }
        }
        Ok(Expr::sum(terms))
    }
}

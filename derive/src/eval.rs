//! Numeric evaluation in `f64`, for tests, numeric fallbacks and cross-checks.

use std::collections::{BTreeMap, HashMap};

use num_traits::ToPrimitive;

use crate::error::{Error, Result};
use crate::expr::{Expr, ExprKind, Func, Rational};
use crate::symbol::Symbol;

/// The nearest `f64` to an exact rational.
pub fn rational_to_f64(r: &Rational) -> f64 {
    r.to_f64().unwrap_or(f64::NAN)
}

impl Expr {
    /// The value at the point `env` gives; a symbol `env` does not know is an error.
    /// Domain errors (a root of a negative number) give NaN, as `f64` does.
    pub fn eval(&self, env: &dyn Fn(&Symbol) -> Option<f64>) -> Result<f64> {
        let mut memo = HashMap::new();
        self.eval_memo(env, &mut memo)
    }

    /// `eval` at a point given as a map.
    pub fn eval_at(&self, point: &BTreeMap<Symbol, f64>) -> Result<f64> {
        self.eval(&|s| point.get(s).copied())
    }

    fn eval_memo(
        &self,
        env: &dyn Fn(&Symbol) -> Option<f64>,
        memo: &mut HashMap<usize, f64>,
    ) -> Result<f64> {
        if let Some(v) = memo.get(&self.id()) {
            return Ok(*v);
        }
        let v = match self.kind() {
            ExprKind::Num(r) => rational_to_f64(r),
            ExprKind::Sym(s) => env(s).ok_or_else(|| Error::UnknownSymbol {
                name: s.to_string(),
            })?,
            ExprKind::Add { constant, terms } => {
                let mut acc = rational_to_f64(constant);
                for t in terms {
                    acc += t.eval_memo(env, memo)?;
                }
                acc
            }
            ExprKind::Mul { coeff, factors } => {
                let mut acc = rational_to_f64(coeff);
                for f in factors {
                    acc *= f.eval_memo(env, memo)?;
                }
                acc
            }
            ExprKind::Pow { base, exp } => {
                let b = base.eval_memo(env, memo)?;
                if exp.is_integer() {
                    b.powi(exp.to_integer().to_i32().unwrap_or(i32::MAX))
                } else {
                    b.sqrt().powi(
                        (exp * Rational::from_integer(2.into()))
                            .to_integer()
                            .to_i32()
                            .unwrap_or(i32::MAX),
                    )
                }
            }
            ExprKind::Func { func, args } => {
                let a = args[0].eval_memo(env, memo)?;
                match func {
                    Func::Sin => a.sin(),
                    Func::Cos => a.cos(),
                    Func::Acos => a.acos(),
                    Func::Atan2 => a.atan2(args[1].eval_memo(env, memo)?),
                }
            }
        };
        memo.insert(self.id(), v);
        Ok(v)
    }
}

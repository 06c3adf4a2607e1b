//! Straight-line programs: expressions lowered to `f64` operations with common
//! subexpressions shared. The same program is printed as Rust (`rust`), interpreted here,
//! and counted, so the counted and tested form is exactly the emitted one.

use std::collections::{BTreeMap, HashMap};

use num_traits::{One, Signed, Zero};

use crate::error::{Error, Result};
use crate::eval::rational_to_f64;
use crate::expr::{Expr, ExprKind, Func, Rational};
use crate::symbol::Symbol;

/// One operation; operands are indices of earlier operations, so the list is in evaluation order.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum Op {
    /// A non-negative constant (signs are operations, so printing never needs `-literal`).
    Const(Rational),
    Sym(Symbol),
    /// A sum evaluated left to right; `true` marks a subtracted term. Positive terms come first.
    Sum(Vec<(bool, usize)>),
    Neg(usize),
    /// A product evaluated left to right.
    Mul(Vec<usize>),
    Div(usize, usize),
    Powi(usize, i32),
    Sqrt(usize),
    Sin(usize),
    Cos(usize),
    Acos(usize),
    Atan2(usize, usize),
}

impl Op {
    fn operands(&self) -> Vec<usize> {
        match self {
            Op::Const(_) | Op::Sym(_) => vec![],
            Op::Sum(ts) => ts.iter().map(|&(_, i)| i).collect(),
            Op::Mul(fs) => fs.clone(),
            Op::Neg(a) | Op::Powi(a, _) | Op::Sqrt(a) | Op::Sin(a) | Op::Cos(a) | Op::Acos(a) => {
                vec![*a]
            }
            Op::Div(a, b) | Op::Atan2(a, b) => vec![*a, *b],
        }
    }

    /// The operation's own cost: each add, subtract, negate, multiply, divide, power, root
    /// and function call counts one.
    fn cost(&self) -> u64 {
        match self {
            Op::Const(_) | Op::Sym(_) => 0,
            Op::Sum(ts) => ts.len() as u64 - 1 + u64::from(ts[0].0),
            Op::Mul(fs) => fs.len() as u64 - 1,
            _ => 1,
        }
    }

    pub(crate) fn is_leaf(&self) -> bool {
        matches!(self, Op::Const(_) | Op::Sym(_))
    }
}

/// Named outputs computed by a shared list of operations.
#[derive(Debug, Clone)]
pub struct Program {
    pub(crate) ops: Vec<Op>,
    pub(crate) outputs: Vec<(String, usize)>,
    /// Operations used more than once: the ones printed as `let` bindings.
    pub(crate) shared: Vec<bool>,
    /// Operations some output needs.
    live: Vec<bool>,
}

/// Builds a program from expressions, sharing every repeated operation.
#[derive(Default)]
struct Lowering {
    ops: Vec<Op>,
    index: HashMap<Op, usize>,
    memo: HashMap<usize, (bool, usize)>,
}

impl Lowering {
    fn push(&mut self, op: Op) -> usize {
        if let Some(&i) = self.index.get(&op) {
            return i;
        }
        self.ops.push(op.clone());
        self.index.insert(op, self.ops.len() - 1);
        self.ops.len() - 1
    }

    fn constant(&mut self, r: Rational) -> usize {
        self.push(Op::Const(r))
    }

    /// The operation computing `e`.
    fn value(&mut self, e: &Expr) -> Result<usize> {
        let (negative, i) = self.signed(e)?;
        Ok(if negative { self.push(Op::Neg(i)) } else { i })
    }

    /// `e` as (is negative, operation computing |e|'s magnitude form), so sums can subtract.
    fn signed(&mut self, e: &Expr) -> Result<(bool, usize)> {
        if let Some(&r) = self.memo.get(&e.id()) {
            return Ok(r);
        }
        let r = match e.kind() {
            ExprKind::Num(c) => (c.is_negative(), self.constant(c.abs())),
            ExprKind::Sym(s) => (false, self.push(Op::Sym(s.clone()))),
            ExprKind::Add { constant, terms } => {
                let mut parts = Vec::with_capacity(terms.len() + 1);
                for t in terms {
                    parts.push(self.signed(t)?);
                }
                if !constant.is_zero() {
                    parts.push((constant.is_negative(), self.constant(constant.abs())));
                }
                parts.sort_by_key(|&(neg, _)| neg);
                (false, self.push(Op::Sum(parts)))
            }
            ExprKind::Mul { coeff, factors } => {
                let mut numer = Vec::new();
                let mut denom = Vec::new();
                let magnitude = coeff.abs();
                if !magnitude.is_one() {
                    numer.push(self.constant(magnitude));
                }
                for f in factors {
                    let (base, exp) = match f.kind() {
                        ExprKind::Pow { base, exp } => (base, exp.clone()),
                        _ => (f, Rational::one()),
                    };
                    let i = self.power(base, &exp.abs())?;
                    if exp.is_negative() {
                        denom.push(i)
                    } else {
                        numer.push(i)
                    }
                }
                let n = self.product(numer);
                let i = if denom.is_empty() {
                    n
                } else {
                    let d = self.product(denom);
                    self.push(Op::Div(n, d))
                };
                (coeff.is_negative(), i)
            }
            ExprKind::Pow { base, exp } => {
                let i = self.power(base, &exp.abs())?;
                if exp.is_negative() {
                    let one = self.constant(Rational::one());
                    (false, self.push(Op::Div(one, i)))
                } else {
                    (false, i)
                }
            }
            ExprKind::Func { func, args } => {
                let a = self.value(&args[0])?;
                let op = match func {
                    Func::Sin => Op::Sin(a),
                    Func::Cos => Op::Cos(a),
                    Func::Acos => Op::Acos(a),
                    Func::Atan2 => Op::Atan2(a, self.value(&args[1])?),
                };
                (false, self.push(op))
            }
        };
        self.memo.insert(e.id(), r);
        Ok(r)
    }

    fn product(&mut self, factors: Vec<usize>) -> usize {
        match factors.len() {
            0 => self.constant(Rational::one()),
            1 => factors[0],
            _ => self.push(Op::Mul(factors)),
        }
    }

    /// `base^exp` for a positive exponent: `powi` for integers, `sqrt` then `powi` for halves.
    fn power(&mut self, base: &Expr, exp: &Rational) -> Result<usize> {
        let b = self.value(base)?;
        let too_big = || Error::UnsupportedPower {
            base: base.to_string(),
            exponent: exp.to_string(),
        };
        if exp.is_integer() {
            let n: i32 = exp.to_integer().try_into().map_err(|_| too_big())?;
            return Ok(if n == 1 { b } else { self.push(Op::Powi(b, n)) });
        }
        let r = self.push(Op::Sqrt(b));
        let n: i32 = (exp * Rational::from_integer(2.into()))
            .to_integer()
            .try_into()
            .map_err(|_| too_big())?;
        Ok(if n == 1 { r } else { self.push(Op::Powi(r, n)) })
    }
}

impl Program {
    /// Lowers named expressions into one program. Fails only on powers too large for `powi`.
    pub fn new<'a>(outputs: impl IntoIterator<Item = (&'a str, &'a Expr)>) -> Result<Program> {
        let mut l = Lowering::default();
        let mut outs = Vec::new();
        for (name, e) in outputs {
            outs.push((name.to_string(), l.value(e)?));
        }
        let mut uses = vec![0u32; l.ops.len()];
        let mut live = vec![false; l.ops.len()];
        for &(_, i) in &outs {
            live[i] = true;
            uses[i] += 1;
        }
        for i in (0..l.ops.len()).rev() {
            if live[i] {
                for j in l.ops[i].operands() {
                    uses[j] += 1;
                    live[j] = true;
                }
            }
        }
        let shared = l
            .ops
            .iter()
            .zip(&uses)
            .map(|(op, &u)| u >= 2 && !op.is_leaf())
            .collect();
        Ok(Program {
            ops: l.ops,
            outputs: outs,
            shared,
            live,
        })
    }

    /// The number of operations the program performs, each shared operation counted once.
    pub fn op_count(&self) -> u64 {
        self.live
            .iter()
            .zip(&self.ops)
            .filter(|(l, _)| **l)
            .map(|(_, op)| op.cost())
            .sum()
    }

    /// The number of operations the outputs' expression trees hold, with no sharing.
    pub fn tree_op_count(&self) -> u64 {
        let mut tree = vec![0u64; self.ops.len()];
        for (i, op) in self.ops.iter().enumerate() {
            tree[i] = op
                .operands()
                .iter()
                .fold(op.cost(), |acc, &j| acc.saturating_add(tree[j]));
        }
        self.outputs
            .iter()
            .fold(0u64, |acc, &(_, i)| acc.saturating_add(tree[i]))
    }

    /// The output names, in order.
    pub fn output_names(&self) -> impl Iterator<Item = &str> {
        self.outputs.iter().map(|(n, _)| n.as_str())
    }

    /// Runs the program in `f64`, operation by operation as the printed Rust does.
    pub fn eval(&self, env: &dyn Fn(&Symbol) -> Option<f64>) -> Result<Vec<f64>> {
        let live = &self.live;
        let mut v = vec![0.0f64; self.ops.len()];
        for (i, op) in self.ops.iter().enumerate() {
            if !live[i] {
                continue;
            }
            v[i] = match op {
                Op::Const(c) => rational_to_f64(c),
                Op::Sym(s) => env(s).ok_or_else(|| Error::UnknownSymbol {
                    name: s.to_string(),
                })?,
                Op::Sum(ts) => {
                    let first = if ts[0].0 { -v[ts[0].1] } else { v[ts[0].1] };
                    ts[1..].iter().fold(
                        first,
                        |acc, &(neg, j)| if neg { acc - v[j] } else { acc + v[j] },
                    )
                }
                Op::Neg(a) => -v[*a],
                Op::Mul(fs) => fs[1..].iter().fold(v[fs[0]], |acc, &j| acc * v[j]),
                Op::Div(a, b) => v[*a] / v[*b],
                Op::Powi(a, n) => v[*a].powi(*n),
                Op::Sqrt(a) => v[*a].sqrt(),
                Op::Sin(a) => v[*a].sin(),
                Op::Cos(a) => v[*a].cos(),
                Op::Acos(a) => v[*a].acos(),
                Op::Atan2(a, b) => v[*a].atan2(v[*b]),
            };
        }
        Ok(self.outputs.iter().map(|&(_, i)| v[i]).collect())
    }

    /// `eval` at a point given as a map.
    pub fn eval_at(&self, point: &BTreeMap<Symbol, f64>) -> Result<Vec<f64>> {
        self.eval(&|s| point.get(s).copied())
    }
}

impl Expr {
    /// The number of operations in this expression's tree (repeated subexpressions counted
    /// each time): the figure that shows expression swell.
    pub fn op_count(&self) -> u64 {
        Program::new([("e", self)])
            .map(|p| p.tree_op_count())
            .unwrap_or(u64::MAX)
    }

    /// The number of operations once common subexpressions are shared: what emitted code costs.
    pub fn cse_op_count(&self) -> u64 {
        Program::new([("e", self)])
            .map(|p| p.op_count())
            .unwrap_or(u64::MAX)
    }
}

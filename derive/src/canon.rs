//! The canonical-form constructors: every way of building an `Expr` goes through here.
//!
//! Sums collect like terms and fold constants; products collect like bases into powers and
//! fold numeric coefficients; a number times a lone sum is distributed; integer powers of
//! products distribute; sin and cos pull out the sign of their argument. Products of sums
//! are *not* expanded: that is `Expr::expand`, used where asked.

use std::collections::BTreeMap;

use num_integer::Integer;
use num_traits::{One, Signed, Zero};

use crate::error::{Error, Result};
use crate::expr::{Expr, ExprKind, Func, Rational};
use crate::symbol::Symbol;

pub(crate) fn rat(n: i64) -> Rational {
    Rational::from_integer(n.into())
}

/// The rational n/2.
pub(crate) fn half(n: i64) -> Rational {
    Rational::new(n.into(), 2.into())
}

impl Expr {
    /// An exact rational constant.
    pub fn num(r: Rational) -> Expr {
        Expr::intern(ExprKind::Num(r))
    }

    /// An integer constant.
    pub fn int(n: i64) -> Expr {
        Expr::num(rat(n))
    }

    /// The exact rational `numer/denom`.
    pub fn rational(numer: i64, denom: i64) -> Result<Expr> {
        if denom == 0 {
            return Err(Error::DivisionByZero {
                denominator: "0".into(),
            });
        }
        Ok(Expr::num(Rational::new(numer.into(), denom.into())))
    }

    pub fn symbol(s: &Symbol) -> Expr {
        Expr::intern(ExprKind::Sym(s.clone()))
    }

    /// The canonical sum of `terms`.
    pub fn sum(terms: impl IntoIterator<Item = Expr>) -> Expr {
        let mut constant = rat(0);
        let mut like: BTreeMap<Expr, Rational> = BTreeMap::new();
        let push_term = |t: &Expr, like: &mut BTreeMap<Expr, Rational>| {
            let (c, rest) = t.split_coeff();
            *like.entry(rest).or_insert_with(Rational::zero) += c;
        };
        for t in terms {
            match t.kind() {
                ExprKind::Num(c) => constant += c,
                ExprKind::Add { constant: c, terms } => {
                    constant += c;
                    terms.iter().for_each(|t| push_term(t, &mut like));
                }
                _ => push_term(&t, &mut like),
            }
        }
        let terms: Vec<Expr> = like
            .into_iter()
            .filter(|(_, c)| !c.is_zero())
            .map(|(rest, c)| rest.scaled_raw(c))
            .collect();
        match (terms.len(), constant.is_zero()) {
            (0, _) => Expr::num(constant),
            (1, true) => terms.into_iter().next().expect("one term"),
            _ => Expr::intern(ExprKind::Add { constant, terms }),
        }
    }

    /// The canonical product of `factors`.
    pub fn product(factors: impl IntoIterator<Item = Expr>) -> Expr {
        let mut coeff = rat(1);
        let mut bases: BTreeMap<Expr, Rational> = BTreeMap::new();
        // Sums in a product are made primitive, their content moving into the coefficient
        // (under a root only a positive content moves), so 2(a + 1)·x and (2a + 2)·x agree.
        let push_factor = |f: &Expr, bases: &mut BTreeMap<Expr, Rational>| {
            let (b, e) = match f.kind() {
                ExprKind::Pow { base, exp } => (base.clone(), exp.clone()),
                _ => (f.clone(), rat(1)),
            };
            let (content, b) = b.primitive(e.is_integer());
            if !content.is_one() {
                *bases
                    .entry(Expr::num(content))
                    .or_insert_with(Rational::zero) += &e;
            }
            *bases.entry(b).or_insert_with(Rational::zero) += e;
        };
        for f in factors {
            match f.kind() {
                ExprKind::Num(c) => coeff *= c,
                ExprKind::Mul { coeff: c, factors } => {
                    coeff *= c;
                    factors.iter().for_each(|f| push_factor(f, &mut bases));
                }
                _ => push_factor(&f, &mut bases),
            }
        }
        if coeff.is_zero() {
            return Expr::int(0);
        }
        let mut out = Vec::with_capacity(bases.len());
        let mut again = Vec::new();
        let mut radicand = rat(1);
        for (base, exp) in bases {
            if exp.is_zero() {
                continue;
            }
            match base.kind() {
                // Numeric bases come from roots (positive) and contents: fold whole powers.
                ExprKind::Num(c) if exp.is_integer() => coeff *= pow_rational(c, &exp),
                // c^(w + 1/2) = c^w · √c, and all numeric roots multiply into one.
                ExprKind::Num(c) => {
                    let whole = exp.floor();
                    coeff *= pow_rational(c, &whole);
                    radicand *= c;
                }
                ExprKind::Mul { .. } if exp.is_integer() => {
                    again.push(base.pow_rational_unchecked(&exp))
                }
                _ if exp.is_one() => out.push(base),
                _ => out.push(Expr::intern(ExprKind::Pow { base, exp })),
            }
        }
        if !radicand.is_one() {
            // √(p/q) = k·√n with n a square-free integer, the one canonical numeric root.
            let (k, n) = square_free_root(&radicand);
            coeff *= k;
            if !n.is_one() {
                out.insert(
                    0,
                    Expr::intern(ExprKind::Pow {
                        base: Expr::num(Rational::from_integer(n)),
                        exp: half(1),
                    }),
                );
            }
        }
        if !again.is_empty() {
            again.push(Expr::num(coeff));
            again.extend(out);
            return Expr::product(again);
        }
        match out.len() {
            0 => Expr::num(coeff),
            1 if coeff.is_one() => out.pop().expect("one factor"),
            1 if matches!(out[0].kind(), ExprKind::Add { .. }) => {
                // A number times a lone sum is distributed, so that 2(a + b) − 2a cancels.
                let ExprKind::Add { constant, terms } = out[0].kind() else {
                    unreachable!()
                };
                Expr::sum(
                    std::iter::once(Expr::num(constant * &coeff))
                        .chain(terms.iter().map(|t| t.scaled(&coeff))),
                )
            }
            _ => Expr::intern(ExprKind::Mul {
                coeff,
                factors: out,
            }),
        }
    }

    /// Splits a term into its numeric coefficient and the rest: `3·x·y` → (3, `x·y`).
    pub(crate) fn split_coeff(&self) -> (Rational, Expr) {
        match self.kind() {
            ExprKind::Num(c) => (c.clone(), Expr::int(1)),
            ExprKind::Mul { coeff, factors } => {
                let rest = if factors.len() == 1 {
                    factors[0].clone()
                } else {
                    Expr::intern(ExprKind::Mul {
                        coeff: rat(1),
                        factors: factors.clone(),
                    })
                };
                (coeff.clone(), rest)
            }
            _ => (rat(1), self.clone()),
        }
    }

    /// A sum as (content, primitive part): the coefficients' gcd, and the sum divided by it.
    /// With `signed`, the content takes the leading term's sign, so `b − a` is `−(a − b)`.
    /// Anything but a sum is its own primitive part.
    pub(crate) fn primitive(&self, signed: bool) -> (Rational, Expr) {
        let ExprKind::Add { constant, terms } = self.kind() else {
            return (rat(1), self.clone());
        };
        let coeffs = terms
            .iter()
            .map(|t| t.split_coeff().0)
            .chain((!constant.is_zero()).then(|| constant.clone()));
        let (mut numer, mut denom) = (num_bigint::BigInt::zero(), num_bigint::BigInt::one());
        for c in coeffs {
            numer = numer.gcd(c.numer());
            denom = denom.lcm(c.denom());
        }
        let mut content = Rational::new(numer, denom);
        if signed && terms[0].is_negative() {
            content = -content;
        }
        if content.is_one() {
            return (content, self.clone());
        }
        let inv = content.recip();
        let scaled = Expr::sum(std::iter::once(Expr::num(constant * &inv)).chain(
            terms.iter().map(|t| {
                let (c, rest) = t.split_coeff();
                rest.scaled_raw(c * &inv)
            }),
        ));
        (content, scaled)
    }

    /// `c · self` for a non-numeric, non-sum `self` without a coefficient (as `split_coeff` returns).
    fn scaled_raw(&self, c: Rational) -> Expr {
        if c.is_one() {
            return self.clone();
        }
        match self.kind() {
            ExprKind::Mul { factors, .. } => Expr::intern(ExprKind::Mul {
                coeff: c,
                factors: factors.clone(),
            }),
            _ => Expr::intern(ExprKind::Mul {
                coeff: c,
                factors: vec![self.clone()],
            }),
        }
    }

    /// `c · self` for any canonical term.
    pub(crate) fn scaled(&self, c: &Rational) -> Expr {
        Expr::product([Expr::num(c.clone()), self.clone()])
    }

    /// `self^n` for an integer `n`. A negative power of zero is an error.
    pub fn pow(&self, n: i64) -> Result<Expr> {
        self.pow_rational(&rat(n))
    }

    /// `√self`. The square root of a negative constant is an error.
    pub fn sqrt(&self) -> Result<Expr> {
        self.pow_rational(&half(1))
    }

    /// `self^e` for an exponent that is an integer or a half; other exponents are an error,
    /// as are a negative power of an identically zero expression and a root of a negative constant.
    pub fn pow_rational(&self, e: &Rational) -> Result<Expr> {
        let den = e.denom();
        if *den != 1.into() && *den != 2.into() {
            return Err(Error::UnsupportedPower {
                base: self.to_string(),
                exponent: e.to_string(),
            });
        }
        if e.is_negative() && crate::zero::is_identically_zero(self) {
            return Err(Error::DivisionByZero {
                denominator: self.to_string(),
            });
        }
        if !e.is_integer() {
            if let ExprKind::Num(c) = self.kind() {
                if c.is_negative() {
                    return Err(Error::NegativeSqrt {
                        radicand: self.to_string(),
                    });
                }
            }
        }
        Ok(self.pow_rational_unchecked(e))
    }

    /// `self^e` once `pow_rational`'s checks have passed (or cannot fail: a non-zero base).
    pub(crate) fn pow_rational_unchecked(&self, e: &Rational) -> Expr {
        if e.is_zero() {
            return Expr::int(1);
        }
        if e.is_one() {
            return self.clone();
        }
        match self.kind() {
            ExprKind::Num(c) if e.is_integer() => Expr::num(pow_rational(c, e)),
            ExprKind::Num(c) if c.is_zero() => Expr::int(0),
            // A numeric root goes through `product`, which keeps one square-free root.
            ExprKind::Num(_) => Expr::product([Expr::intern(ExprKind::Pow {
                base: self.clone(),
                exp: e.clone(),
            })]),
            ExprKind::Pow { base, exp } if e.is_integer() => {
                base.pow_rational_unchecked(&(exp * e))
            }
            ExprKind::Mul { coeff, factors } if e.is_integer() => Expr::product(
                std::iter::once(Expr::num(pow_rational(coeff, e)))
                    .chain(factors.iter().map(|f| f.pow_rational_unchecked(e))),
            ),
            // √(c·P) = √|c|·√(±P): a root's positive numeric factor comes out.
            ExprKind::Mul { coeff, factors } if !coeff.abs().is_one() => {
                let sign = if coeff.is_negative() { rat(-1) } else { rat(1) };
                let inner =
                    Expr::product(std::iter::once(Expr::num(sign)).chain(factors.iter().cloned()));
                Expr::product([
                    Expr::num(coeff.abs()).pow_rational_unchecked(e),
                    Expr::intern(ExprKind::Pow {
                        base: inner,
                        exp: e.clone(),
                    }),
                ])
            }
            // A power of a sum goes through `product`, which makes the sum primitive.
            ExprKind::Add { .. } => Expr::product([Expr::intern(ExprKind::Pow {
                base: self.clone(),
                exp: e.clone(),
            })]),
            _ => Expr::intern(ExprKind::Pow {
                base: self.clone(),
                exp: e.clone(),
            }),
        }
    }

    /// `self / other`; division by an identically zero expression is an error.
    pub fn div(&self, other: &Expr) -> Result<Expr> {
        Ok(Expr::product([self.clone(), other.pow(-1)?]))
    }

    /// `1 / self`.
    pub fn recip(&self) -> Result<Expr> {
        self.pow(-1)
    }

    pub fn sin(&self) -> Expr {
        if self.is_zero() {
            return Expr::int(0);
        }
        if self.is_negative() {
            return -Expr::func(Func::Sin, vec![-self]);
        }
        Expr::func(Func::Sin, vec![self.clone()])
    }

    pub fn cos(&self) -> Expr {
        if self.is_zero() {
            return Expr::int(1);
        }
        if self.is_negative() {
            return Expr::func(Func::Cos, vec![-self]);
        }
        Expr::func(Func::Cos, vec![self.clone()])
    }

    /// The principal arc cosine; `acos(1) = 0`.
    pub fn acos(&self) -> Expr {
        if self.as_num().is_some_and(|c| c.is_one()) {
            return Expr::int(0);
        }
        Expr::func(Func::Acos, vec![self.clone()])
    }

    /// `atan2(y, x)`: the angle of the point (x, y).
    pub fn atan2(y: &Expr, x: &Expr) -> Expr {
        Expr::func(Func::Atan2, vec![y.clone(), x.clone()])
    }

    fn func(func: Func, args: Vec<Expr>) -> Expr {
        Expr::intern(ExprKind::Func { func, args })
    }

    /// Whether the canonical form's leading coefficient is negative (the sign sin and cos pull out).
    pub(crate) fn is_negative(&self) -> bool {
        match self.kind() {
            ExprKind::Num(c) | ExprKind::Mul { coeff: c, .. } => c.is_negative(),
            ExprKind::Add { terms, .. } => terms[0].is_negative(),
            _ => false,
        }
    }
}

/// `c^e` for an integer exponent (the caller rules out 0 to a negative power).
pub(crate) fn pow_rational(c: &Rational, e: &Rational) -> Rational {
    let n = e.to_integer();
    let mag: u32 = n.magnitude().try_into().unwrap_or(u32::MAX);
    let p = num_traits::pow(c.clone(), mag as usize);
    if n.is_negative() { p.recip() } else { p }
}

/// √(p/q) as k·√n: n = the square-free part of p·q, found by trial division by small
/// numbers (a factor beyond them stays inside the root, which is still exact).
pub(crate) fn square_free_root(r: &Rational) -> (Rational, num_bigint::BigInt) {
    let mut m = r.numer() * r.denom();
    let mut outside = num_bigint::BigInt::one();
    let mut f = num_bigint::BigInt::from(2);
    let limit = num_bigint::BigInt::from(10_000);
    while f <= limit && &f * &f <= m {
        let sq = &f * &f;
        while (&m % &sq).is_zero() {
            m /= &sq;
            outside *= &f;
        }
        f += 1;
    }
    (Rational::new(outside, r.denom().clone()), m)
}

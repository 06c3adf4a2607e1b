//! Multivariate polynomials and rational functions over ℚ: the representation the zero
//! test reduces in. Variables are indices; larger indices are higher in the lex order.

use std::collections::BTreeMap;

use num_integer::Integer;
use num_traits::{One, Zero};

use crate::expr::Rational;

pub(crate) type Var = u32;

/// A monomial: (variable, exponent ≥ 1) pairs sorted by variable.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Default)]
pub(crate) struct Mono(Vec<(Var, u32)>);

impl Mono {
    fn mul(&self, other: &Mono) -> Mono {
        let mut out = Vec::with_capacity(self.0.len() + other.0.len());
        let (mut i, mut j) = (0, 0);
        while i < self.0.len() || j < other.0.len() {
            match (self.0.get(i), other.0.get(j)) {
                (Some(&(a, x)), Some(&(b, y))) if a == b => {
                    out.push((a, x + y));
                    i += 1;
                    j += 1;
                }
                (Some(&(a, x)), Some(&(b, _))) if a < b => {
                    out.push((a, x));
                    i += 1;
                }
                (Some(&(a, x)), None) => {
                    out.push((a, x));
                    i += 1;
                }
                (_, Some(&(b, y))) => {
                    out.push((b, y));
                    j += 1;
                }
                (None, None) => unreachable!("loop condition"),
            }
        }
        Mono(out)
    }

    fn degree_in(&self, v: Var) -> u32 {
        self.0.iter().find(|(w, _)| *w == v).map_or(0, |&(_, e)| e)
    }

    fn with_degree(&self, v: Var, e: u32) -> Mono {
        let mut out: Vec<(Var, u32)> = self.0.iter().copied().filter(|(w, _)| *w != v).collect();
        if e > 0 {
            out.push((v, e));
            out.sort_unstable();
        }
        Mono(out)
    }
}

/// A polynomial: monomials with non-zero rational coefficients.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Default)]
pub(crate) struct Poly(BTreeMap<Mono, Rational>);

impl Poly {
    pub(crate) fn constant(c: Rational) -> Poly {
        let mut m = BTreeMap::new();
        if !c.is_zero() {
            m.insert(Mono::default(), c);
        }
        Poly(m)
    }

    pub(crate) fn one() -> Poly {
        Poly::constant(Rational::one())
    }

    pub(crate) fn var(v: Var) -> Poly {
        Poly(BTreeMap::from([(Mono(vec![(v, 1)]), Rational::one())]))
    }

    pub(crate) fn is_zero(&self) -> bool {
        self.0.is_empty()
    }

    pub(crate) fn len(&self) -> usize {
        self.0.len()
    }

    pub(crate) fn add(&self, other: &Poly) -> Poly {
        let mut m = self.0.clone();
        for (mono, c) in &other.0 {
            let e = m.entry(mono.clone()).or_insert_with(Rational::zero);
            *e += c;
            if e.is_zero() {
                m.remove(mono);
            }
        }
        Poly(m)
    }

    pub(crate) fn scale(&self, c: &Rational) -> Poly {
        if c.is_zero() {
            return Poly::default();
        }
        Poly(self.0.iter().map(|(m, x)| (m.clone(), x * c)).collect())
    }

    pub(crate) fn mul(&self, other: &Poly) -> Poly {
        let mut m: BTreeMap<Mono, Rational> = BTreeMap::new();
        for (a, x) in &self.0 {
            for (b, y) in &other.0 {
                *m.entry(a.mul(b)).or_insert_with(Rational::zero) += x * y;
            }
        }
        m.retain(|_, c| !c.is_zero());
        Poly(m)
    }

    pub(crate) fn pow(&self, n: u32) -> Poly {
        (0..n).fold(Poly::one(), |acc, _| acc.mul(self))
    }

    /// The positive content: the gcd of the coefficients' numerators over the lcm of their
    /// denominators (1 for the zero polynomial).
    pub(crate) fn content(&self) -> Rational {
        let (mut n, mut d) = (num_bigint::BigInt::zero(), num_bigint::BigInt::one());
        for c in self.0.values() {
            n = n.gcd(c.numer());
            d = d.lcm(c.denom());
        }
        if n.is_zero() {
            Rational::one()
        } else {
            Rational::new(n, d)
        }
    }

    /// The leading (largest monomial's) coefficient.
    fn leading(&self) -> Option<&Rational> {
        self.0.values().next_back()
    }

    /// If this is one monomial, its coefficient and variables.
    fn as_monomial(&self) -> Option<(&Rational, &Mono)> {
        match self.0.len() {
            1 => self.0.iter().next().map(|(m, c)| (c, m)),
            _ => None,
        }
    }

    /// The coefficients of `v^0, v^1, …`: polynomials free of `v`.
    fn coeffs_in(&self, v: Var) -> Vec<Poly> {
        let mut out: Vec<Poly> = Vec::new();
        for (m, c) in &self.0 {
            let k = m.degree_in(v) as usize;
            if out.len() <= k {
                out.resize(k + 1, Poly::default());
            }
            out[k].0.insert(m.with_degree(v, 0), c.clone());
        }
        out
    }

    /// Rewrites `v² → p/q` (p, q free of `v`), scaled by q^j to stay a polynomial: returns
    /// (r, j) with r of degree ≤ 1 in `v` and self·q^j ≡ r modulo the rule.
    pub(crate) fn reduce(&self, v: Var, p: &Poly, q: &Poly) -> (Poly, u32) {
        let coeffs = self.coeffs_in(v);
        if coeffs.len() <= 2 {
            return (self.clone(), 0);
        }
        let top = (coeffs.len() - 1) / 2;
        let p_pows: Vec<Poly> = std::iter::successors(Some(Poly::one()), |x| Some(x.mul(p)))
            .take(top + 1)
            .collect();
        let q_pows: Vec<Poly> = std::iter::successors(Some(Poly::one()), |x| Some(x.mul(q)))
            .take(top + 1)
            .collect();
        let v1 = Poly::var(v);
        let mut out = Poly::default();
        for (k, a) in coeffs.iter().enumerate() {
            if a.is_zero() {
                continue;
            }
            let j = k / 2;
            let mut term = a.mul(&p_pows[j]).mul(&q_pows[top - j]);
            if k % 2 == 1 {
                term = term.mul(&v1);
            }
            out = out.add(&term);
        }
        (out, top as u32)
    }
}

/// A rational function `num / Π factor^exp`. Denominator factors are monic, or single
/// variables, so equal denominators are recognised and sums take least common multiples.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct RatFunc {
    pub(crate) num: Poly,
    pub(crate) den: BTreeMap<Poly, u32>,
}

impl RatFunc {
    pub(crate) fn poly(p: Poly) -> RatFunc {
        RatFunc {
            num: p,
            den: BTreeMap::new(),
        }
    }

    pub(crate) fn constant(c: Rational) -> RatFunc {
        RatFunc::poly(Poly::constant(c))
    }

    pub(crate) fn var(v: Var) -> RatFunc {
        RatFunc::poly(Poly::var(v))
    }

    pub(crate) fn add(&self, other: &RatFunc) -> RatFunc {
        if self.num.is_zero() {
            return other.clone();
        }
        if other.num.is_zero() {
            return self.clone();
        }
        let mut den = self.den.clone();
        for (f, &e) in &other.den {
            let x = den.entry(f.clone()).or_insert(0);
            *x = (*x).max(e);
        }
        let lift = |r: &RatFunc| {
            den.iter().fold(r.num.clone(), |acc, (f, &e)| {
                acc.mul(&f.pow(e - r.den.get(f).copied().unwrap_or(0)))
            })
        };
        let num = lift(self).add(&lift(other));
        RatFunc { num, den }
    }

    pub(crate) fn neg(&self) -> RatFunc {
        RatFunc {
            num: self.num.scale(&-Rational::one()),
            den: self.den.clone(),
        }
    }

    pub(crate) fn sub(&self, other: &RatFunc) -> RatFunc {
        self.add(&other.neg())
    }

    pub(crate) fn mul(&self, other: &RatFunc) -> RatFunc {
        let num = self.num.mul(&other.num);
        if num.is_zero() {
            return RatFunc::poly(num);
        }
        let mut den = self.den.clone();
        for (f, &e) in &other.den {
            *den.entry(f.clone()).or_insert(0) += e;
        }
        RatFunc { num, den }
    }

    /// `1 / self`; `None` if the numerator is the zero polynomial.
    pub(crate) fn inv(&self) -> Option<RatFunc> {
        let num = self
            .den
            .iter()
            .fold(Poly::one(), |acc, (f, &e)| acc.mul(&f.pow(e)));
        let mut den = BTreeMap::new();
        let scale = if let Some((c, mono)) = self.num.as_monomial() {
            for &(v, e) in &mono.0 {
                den.insert(Poly::var(v), e);
            }
            c.clone()
        } else {
            let lead = self.num.leading()?.clone();
            den.insert(self.num.scale(&lead.recip()), 1);
            lead
        };
        if scale.is_zero() {
            return None;
        }
        Some(RatFunc {
            num: num.scale(&scale.recip()),
            den,
        })
    }

    pub(crate) fn powi(&self, n: i64) -> Option<RatFunc> {
        let base = if n < 0 { self.inv()? } else { self.clone() };
        let k = n.unsigned_abs();
        let mut den = base.den.clone();
        den.values_mut().for_each(|e| *e *= k as u32);
        Some(RatFunc {
            num: base.num.pow(k as u32),
            den,
        })
    }

    /// `self / q` for a non-zero polynomial `q` (the zero polynomial leaves `self` as it is).
    pub(crate) fn div_poly(&self, q: Poly) -> RatFunc {
        match RatFunc::poly(q).inv() {
            Some(inv) => self.mul(&inv),
            None => self.clone(),
        }
    }

    /// The denominator as one polynomial.
    pub(crate) fn den_poly(&self) -> Poly {
        self.den
            .iter()
            .fold(Poly::one(), |acc, (f, &e)| acc.mul(&f.pow(e)))
    }
}

//! The zero test: does an expression vanish identically, possibly under side relations?
//!
//! The exact part rewrites the expression as a rational function of polynomial variables:
//! each symbol; for each angle, its sine and cosine, with sines and cosines of sums and
//! integer multiples expanded; each square root `r = √b`; each other function call. The
//! numerator is then reduced by the rules `s² → 1 − c²` (and `c² → 1 − s²` or `s² → 1 − E²`
//! under a side relation on one of them) and `r² → b`. Every rule rewrites the square of
//! one variable in terms of lower ones, so the rules form a Gröbner basis (their leading
//! monomials are coprime) and the reduced numerator is zero exactly when the numerator lies
//! in the ideal of the relations: a zero result is a proof. A non-zero result is not a
//! disproof (an identity may hold on one branch of a root only), so the test then evaluates
//! the expression at random points that satisfy the relations and reports what it saw,
//! marked as numerical.

use std::collections::{BTreeMap, HashMap, HashSet};

use num_integer::Integer;
use num_traits::{One, Signed, ToPrimitive, Zero};

use crate::canon::{rat, square_free_root};
use crate::error::{Error, Result};
use crate::expr::{Expr, ExprKind, Func, Rational};
use crate::poly::{Poly, RatFunc, Var};
use crate::symbol::{Symbol, SymbolKind};

/// A side relation `lhs = rhs`, with `lhs` a symbol or the sine or cosine of a symbol.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Relation {
    lhs: Lhs,
    rhs: Expr,
}

#[derive(Debug, Clone, PartialEq, Eq)]
enum Lhs {
    Symbol(Symbol),
    Sin(Symbol),
    Cos(Symbol),
}

impl Relation {
    /// `lhs = rhs`. The left side must be a symbol, `sin(symbol)` or `cos(symbol)`, not in `rhs`.
    pub fn new(lhs: &Expr, rhs: &Expr) -> Result<Relation> {
        let unsupported = || Error::UnsupportedRelation {
            lhs: lhs.to_string(),
            rhs: rhs.to_string(),
        };
        let lhs_kind = match lhs.kind() {
            ExprKind::Sym(s) => Lhs::Symbol(s.clone()),
            ExprKind::Func {
                func: f @ (Func::Sin | Func::Cos),
                args,
            } => {
                let s = args[0].as_symbol().ok_or_else(unsupported)?.clone();
                if *f == Func::Sin {
                    Lhs::Sin(s)
                } else {
                    Lhs::Cos(s)
                }
            }
            _ => return Err(unsupported()),
        };
        if rhs.contains(lhs_kind.symbol()) {
            return Err(Error::InconsistentRelation {
                lhs: lhs.to_string(),
                why: format!("is defined in terms of `{}` itself", lhs_kind.symbol()),
            });
        }
        Ok(Relation {
            lhs: lhs_kind,
            rhs: rhs.clone(),
        })
    }

    /// The left side as an expression.
    pub fn lhs(&self) -> Expr {
        match &self.lhs {
            Lhs::Symbol(s) => Expr::symbol(s),
            Lhs::Sin(s) => Expr::symbol(s).sin(),
            Lhs::Cos(s) => Expr::symbol(s).cos(),
        }
    }

    pub fn rhs(&self) -> &Expr {
        &self.rhs
    }
}

impl Lhs {
    fn symbol(&self) -> &Symbol {
        match self {
            Lhs::Symbol(s) | Lhs::Sin(s) | Lhs::Cos(s) => s,
        }
    }
}

/// What the zero test found.
#[derive(Debug, Clone, PartialEq)]
pub enum Verdict {
    /// Identically zero (under the relations): an exact symbolic proof.
    Proven,
    /// Not zero: at this point, which satisfies the relations, the value is `value`.
    NonZero {
        point: BTreeMap<Symbol, f64>,
        value: f64,
    },
    /// Zero at every one of `points` random points that satisfy the relations, but the exact
    /// reduction did not prove it: probably zero, *not* proven. `why` says why the proof failed.
    NumericallyZero { points: usize, why: String },
    /// No point satisfying the relations was found to evaluate at, and no proof either.
    Undecided { why: String },
}

impl Verdict {
    pub fn is_proven(&self) -> bool {
        matches!(self, Verdict::Proven)
    }
}

/// How many random points the numerical part uses.
const SAMPLES: usize = 24;

/// Decides whether `e` is identically zero given the side relations (each may use symbols
/// that the relations before it define). Errors on relations that conflict.
pub fn zero_test(e: &Expr, relations: &[Relation]) -> Result<Verdict> {
    check_relations(relations)?;
    let e = substitute_symbol_relations(e, relations)?;
    let why = match prove(&e, relations)? {
        Ok(()) => return Ok(Verdict::Proven),
        Err(why) => why,
    };
    Ok(numeric(&e, relations, why))
}

/// Whether `a` and `b` are equal under the relations: the zero test of `a − b`.
pub fn equal(a: &Expr, b: &Expr, relations: &[Relation]) -> Result<Verdict> {
    zero_test(&(a - b), relations)
}

/// The exact part alone, with no relations: true only when proven zero.
pub(crate) fn is_identically_zero(e: &Expr) -> bool {
    e.is_zero() || (e.as_num().is_none() && matches!(prove(e, &[]), Ok(Ok(()))))
}

fn check_relations(relations: &[Relation]) -> Result<()> {
    let mut seen: HashMap<&Symbol, Vec<&Lhs>> = HashMap::new();
    for r in relations {
        let s = r.lhs.symbol();
        let prev = seen.entry(s).or_default();
        let clash = prev.iter().any(|p| {
            std::mem::discriminant(*p) == std::mem::discriminant(&r.lhs)
                || matches!(p, Lhs::Symbol(_))
                || matches!(r.lhs, Lhs::Symbol(_))
        });
        if clash {
            return Err(Error::InconsistentRelation {
                lhs: r.lhs().to_string(),
                why: format!("conflicts with another relation on `{s}`"),
            });
        }
        prev.push(&r.lhs);
    }
    // Relations on both the sine and the cosine of an angle must satisfy sin² + cos² = 1.
    for (i, r) in relations.iter().enumerate() {
        let Lhs::Sin(s) = &r.lhs else { continue };
        let Some(c) = relations.iter().find(|q| q.lhs == Lhs::Cos(s.clone())) else {
            continue;
        };
        let others: Vec<Relation> = relations
            .iter()
            .filter(|q| q.lhs.symbol() != s)
            .cloned()
            .collect();
        let pythagoras =
            r.rhs.pow_rational_unchecked(&rat(2)) + c.rhs.pow_rational_unchecked(&rat(2)) - 1;
        if let Verdict::NonZero { .. } = zero_test(&pythagoras, &others)? {
            return Err(Error::InconsistentRelation {
                lhs: relations[i].lhs().to_string(),
                why: format!("and the one for cos({s}) give sin² + cos² ≠ 1"),
            });
        }
    }
    Ok(())
}

/// Applies the relations that define symbols, last first, so later ones may use earlier ones.
fn substitute_symbol_relations(e: &Expr, relations: &[Relation]) -> Result<Expr> {
    relations
        .iter()
        .rev()
        .try_fold(e.clone(), |acc, r| match &r.lhs {
            Lhs::Symbol(s) => acc.subs1(s, &r.rhs),
            _ => Ok(acc),
        })
}

/// `Ok(Ok(()))` if proven zero, `Ok(Err(why))` if not proven.
fn prove(e: &Expr, relations: &[Relation]) -> Result<std::result::Result<(), String>> {
    let mut trig_rel: HashMap<Symbol, (Option<Expr>, Option<Expr>)> = HashMap::new();
    for (i, r) in relations.iter().enumerate() {
        let rhs = substitute_symbol_relations(&r.rhs, &relations[..i])?;
        match &r.lhs {
            Lhs::Sin(s) => trig_rel.entry(s.clone()).or_default().0 = Some(rhs),
            Lhs::Cos(s) => trig_rel.entry(s.clone()).or_default().1 = Some(rhs),
            Lhs::Symbol(_) => {}
        }
    }
    let mut c = Converter {
        trig_rel,
        ..Converter::default()
    };
    c.collect_units(e);
    for (sin, cos) in c.trig_rel.clone().into_values() {
        sin.iter()
            .chain(cos.iter())
            .for_each(|x| c.collect_units(x));
    }
    let value = match c.convert(e) {
        Ok(v) => v,
        Err(why) => return Ok(Err(why)),
    };
    let reduced = c.reduce(&value.num);
    Ok(if reduced.is_zero() {
        Ok(())
    } else {
        Err(format!(
            "the exact reduction leaves a numerator of {} terms",
            reduced.len()
        ))
    })
}

/// Builds the polynomial form; its errors are reasons the exact test does not apply.
#[derive(Default)]
struct Converter {
    next: Var,
    /// Sine and cosine relations by angle symbol.
    trig_rel: HashMap<Symbol, (Option<Expr>, Option<Expr>)>,
    /// The angle unit of each atom: the rational gcd of its coefficients in trig arguments,
    /// as (gcd of numerators, lcm of denominators); sin and cos of unit·atom are the variables.
    units: HashMap<Expr, (num_bigint::BigInt, num_bigint::BigInt)>,
    symbols: HashMap<Symbol, RatFunc>,
    /// (sin, cos) of atom/unit, by atom.
    pairs: HashMap<Expr, (RatFunc, RatFunc)>,
    /// Root variables with their radicands p/q.
    radicals: Vec<(Poly, Poly, Var)>,
    opaque: HashMap<Expr, Var>,
    /// Rules `var² → num/den`, each in terms of lower variables.
    rules: Vec<(Var, RatFunc)>,
    memo: HashMap<usize, RatFunc>,
    in_progress: HashSet<Symbol>,
}

type Conv<T> = std::result::Result<T, String>;

/// A trig argument, expanded, as Σ coeff · atom; a numeric part is an atom of its own.
fn linear_parts(arg: &Expr) -> Vec<(Rational, Expr)> {
    let arg = arg.expand();
    let mut out = Vec::new();
    let mut push = |t: &Expr| {
        let (c, rest) = t.split_coeff();
        out.push((c, rest));
    };
    match arg.kind() {
        ExprKind::Add { constant, terms } => {
            terms.iter().for_each(&mut push);
            if !constant.is_zero() {
                out.push(constant_part(constant));
            }
        }
        ExprKind::Num(c) => out.push(constant_part(c)),
        _ => push(&arg),
    }
    out
}

/// A numeric angle c as (±1, |c|): its own atom, whatever its sign.
fn constant_part(c: &Rational) -> (Rational, Expr) {
    (
        if c.is_negative() { rat(-1) } else { rat(1) },
        Expr::num(c.abs()),
    )
}

impl Converter {
    fn fresh(&mut self) -> Var {
        self.next += 1;
        self.next
    }

    /// Records, for every atom in a trig argument, the rational gcd of its coefficients.
    fn collect_units(&mut self, e: &Expr) {
        let mut seen = HashSet::new();
        let mut stack = vec![e.clone()];
        while let Some(x) = stack.pop() {
            if !seen.insert(x.id()) {
                continue;
            }
            if let ExprKind::Func {
                func: Func::Sin | Func::Cos,
                args,
            } = x.kind()
            {
                for (c, atom) in linear_parts(&args[0]) {
                    let u = self
                        .units
                        .entry(atom)
                        .or_insert_with(|| (0.into(), 1.into()));
                    *u = (u.0.gcd(c.numer()), u.1.lcm(c.denom()));
                }
            }
            stack.extend(x.children().iter().cloned());
        }
    }

    fn convert(&mut self, e: &Expr) -> Conv<RatFunc> {
        if let Some(r) = self.memo.get(&e.id()) {
            return Ok(r.clone());
        }
        let r = match e.kind() {
            ExprKind::Num(c) => RatFunc::constant(c.clone()),
            ExprKind::Sym(s) => match self.symbols.get(s) {
                Some(r) => r.clone(),
                None => {
                    let r = RatFunc::var(self.fresh());
                    self.symbols.insert(s.clone(), r.clone());
                    r
                }
            },
            ExprKind::Add { constant, terms } => {
                let mut acc = RatFunc::constant(constant.clone());
                for t in terms {
                    acc = acc.add(&self.convert(t)?);
                }
                acc
            }
            ExprKind::Mul { coeff, factors } => {
                let mut acc = RatFunc::constant(coeff.clone());
                for f in factors {
                    acc = acc.mul(&self.convert(f)?);
                }
                acc
            }
            ExprKind::Pow { base, exp } if exp.is_integer() => {
                let n = exp.to_integer().to_i64().ok_or("power too large")?;
                self.convert(base)?
                    .powi(n)
                    .ok_or_else(|| format!("`{base}` reduces to a zero denominator"))?
            }
            ExprKind::Pow { base, exp } => {
                let root = self.radical(base)?;
                let n = (exp * rat(2))
                    .to_integer()
                    .to_i64()
                    .ok_or("power too large")?;
                root.powi(n)
                    .ok_or_else(|| format!("`{base}` reduces to a zero denominator"))?
            }
            ExprKind::Func {
                func: Func::Sin | Func::Cos,
                args,
            } => {
                let (s, c) = self.trig(&args[0])?;
                if matches!(
                    e.kind(),
                    ExprKind::Func {
                        func: Func::Sin,
                        ..
                    }
                ) {
                    s
                } else {
                    c
                }
            }
            ExprKind::Func { .. } => {
                let v = match self.opaque.get(e) {
                    Some(&v) => v,
                    None => {
                        let v = self.fresh();
                        self.opaque.insert(e.clone(), v);
                        v
                    }
                };
                RatFunc::var(v)
            }
        };
        self.memo.insert(e.id(), r.clone());
        Ok(r)
    }

    /// √base as a rational function: the radicand's positive numeric content comes out as
    /// k·√n (n square-free, as a product of prime roots), and the rest is a root variable
    /// shared by every radicand equal to it under the rules, however written.
    fn radical(&mut self, base: &Expr) -> Conv<RatFunc> {
        let b = self.convert(base)?;
        // The radicand as p/q with p reduced: num·m ≡ p, so num/den = p/(den·m).
        let (num, m) = self.reduce_tracked(&b.num);
        if num.is_zero() {
            return Ok(RatFunc::constant(rat(0)));
        }
        if self.reduce(&b.den_poly()).is_zero() {
            return Err(format!(
                "the denominator of `{base}` vanishes under the relations"
            ));
        }
        let den = b.den_poly().mul(&m);
        let (cn, cd) = (num.content(), den.content());
        let (k, n) = square_free_root(&(&cn / &cd));
        let mut value = RatFunc::constant(k);
        // √n is the product of the roots of n's primes, so √10 = √2·√5 is exact.
        for prime in small_prime_factors(n) {
            let p = Poly::constant(Rational::from_integer(prime));
            value = value.mul(&self.root_var(p, Poly::one()));
        }
        let (p, q) = (num.scale(&cn.recip()), den.scale(&cd.recip()));
        if p != q {
            value = value.mul(&self.root_var(p, q));
        }
        Ok(value)
    }

    /// The variable r with r² = p/q: an existing one if its radicand equals p/q under the
    /// rules (p·q' − p'·q reduces to zero), else a new one.
    fn root_var(&mut self, p: Poly, q: Poly) -> RatFunc {
        for (pi, qi, v) in &self.radicals {
            if self
                .reduce(&p.mul(qi).add(&pi.mul(&q).scale(&rat(-1))))
                .is_zero()
            {
                return RatFunc::var(*v);
            }
        }
        let v = self.fresh();
        // q is a non-zero denominator (checked by the caller), so the quotient exists.
        self.rules
            .push((v, RatFunc::poly(p.clone()).div_poly(q.clone())));
        self.radicals.push((p, q, v));
        RatFunc::var(v)
    }

    /// (sin, cos) of a trig argument, expanded over its atoms and their integer multiples.
    fn trig(&mut self, arg: &Expr) -> Conv<(RatFunc, RatFunc)> {
        let mut acc = (RatFunc::constant(rat(0)), RatFunc::constant(rat(1)));
        for (c, atom) in linear_parts(arg) {
            let unit = match self.units.get(&atom) {
                Some((n, d)) if !n.is_zero() => Rational::new(n.clone(), d.clone()),
                _ => rat(1),
            };
            let k = (c / &unit).to_integer();
            let k = k
                .to_i64()
                .filter(|k| k.abs() <= 1024)
                .ok_or("angle multiple too large to expand")?;
            let (s1, c1) = self.pair(&atom, &unit)?;
            let (sk, ck) = multiple(&s1, &c1, k);
            acc = (
                acc.0.mul(&ck).add(&acc.1.mul(&sk)),
                acc.1.mul(&ck).sub(&acc.0.mul(&sk)),
            );
        }
        Ok(acc)
    }

    /// (sin, cos) of unit·atom: variables with `s² + c² = 1`, or a side relation's value.
    fn pair(&mut self, atom: &Expr, unit: &Rational) -> Conv<(RatFunc, RatFunc)> {
        if let Some(p) = self.pairs.get(atom) {
            return Ok(p.clone());
        }
        let relation = atom
            .as_symbol()
            .and_then(|s| self.trig_rel.get(s).cloned().map(|r| (s.clone(), r)));
        let pair = match relation {
            Some((s, _)) if !unit.is_one() => {
                return Err(format!(
                    "`{s}` has a side relation but its angles are all multiples of {unit}·{s}"
                ));
            }
            Some((s, (sin, cos))) => {
                if !self.in_progress.insert(s.clone()) {
                    return Err(format!(
                        "the side relations on `{s}` refer to each other in a cycle"
                    ));
                }
                let sin = sin.map(|x| self.convert(&x)).transpose()?;
                let cos = cos.map(|x| self.convert(&x)).transpose()?;
                self.in_progress.remove(&s);
                match (sin, cos) {
                    (Some(sv), Some(cv)) => {
                        let check = sv
                            .mul(&sv)
                            .add(&cv.mul(&cv))
                            .sub(&RatFunc::constant(rat(1)));
                        if !self.reduce(&check.num).is_zero() {
                            return Err(format!(
                                "the relations for sin({s}) and cos({s}) do not satisfy sin² + cos² = 1"
                            ));
                        }
                        (sv, cv)
                    }
                    (Some(sv), None) => {
                        let v = self.fresh();
                        self.rules
                            .push((v, RatFunc::constant(rat(1)).sub(&sv.mul(&sv))));
                        (sv, RatFunc::var(v))
                    }
                    (None, Some(cv)) => {
                        let v = self.fresh();
                        self.rules
                            .push((v, RatFunc::constant(rat(1)).sub(&cv.mul(&cv))));
                        (RatFunc::var(v), cv)
                    }
                    (None, None) => unreachable!("a relation entry has a sine or a cosine"),
                }
            }
            None => {
                let c = self.fresh();
                let s = self.fresh();
                self.rules.push((
                    s,
                    RatFunc::constant(rat(1)).sub(&RatFunc::var(c).mul(&RatFunc::var(c))),
                ));
                (RatFunc::var(s), RatFunc::var(c))
            }
        };
        self.pairs.insert(atom.clone(), pair.clone());
        Ok(pair)
    }

    /// Reduces a numerator by every rule, highest variable first.
    fn reduce(&self, num: &Poly) -> Poly {
        self.reduce_tracked(num).0
    }

    /// Reduces by every rule, highest variable first: (r, m) with num·m ≡ r, m the product
    /// of the rules' denominators that the reduction multiplied in.
    fn reduce_tracked(&self, num: &Poly) -> (Poly, Poly) {
        let mut rules: Vec<&(Var, RatFunc)> = self.rules.iter().collect();
        rules.sort_by_key(|(v, _)| std::cmp::Reverse(*v));
        rules
            .iter()
            .fold((num.clone(), Poly::one()), |(acc, m), (v, rhs)| {
                let q = rhs.den_poly();
                let (r, j) = acc.reduce(*v, &rhs.num, &q);
                (r, if j == 0 { m } else { m.mul(&q.pow(j)) })
            })
    }
}

/// The prime factors of a square-free n by trial division, with any factor too large to
/// split left as one.
fn small_prime_factors(mut n: num_bigint::BigInt) -> Vec<num_bigint::BigInt> {
    let mut out = Vec::new();
    let mut f = num_bigint::BigInt::from(2);
    while f <= num_bigint::BigInt::from(10_000) && &f * &f <= n {
        if (&n % &f).is_zero() {
            n /= &f;
            out.push(f.clone());
        }
        f += 1;
    }
    if !n.is_one() {
        out.push(n);
    }
    out
}

/// (sin kx, cos kx) from (sin x, cos x) by Chebyshev's recurrences, cos kx = T_k(cos x) and
/// sin kx = sin x · U_{k−1}(cos x): already reduced in sin x, and linear in k to build.
fn multiple(s: &RatFunc, c: &RatFunc, k: i64) -> (RatFunc, RatFunc) {
    let two_c = c.mul(&RatFunc::constant(rat(2)));
    let one = RatFunc::constant(rat(1));
    // (T_{n-1}, T_n) and (U_{n-2}, U_{n-1}), starting at n = 1 with U_{-1} = 0.
    let (mut t, mut u) = ((one.clone(), c.clone()), (RatFunc::constant(rat(0)), one));
    for _ in 1..k.unsigned_abs() {
        t = (t.1.clone(), two_c.mul(&t.1).sub(&t.0));
        u = (u.1.clone(), two_c.mul(&u.1).sub(&u.0));
    }
    let (sin, cos) = if k == 0 {
        (RatFunc::constant(rat(0)), RatFunc::constant(rat(1)))
    } else {
        (s.mul(&u.1), t.1)
    };
    if k < 0 { (sin.neg(), cos) } else { (sin, cos) }
}

/// The numerical part: random points that satisfy the relations, deterministic by seed.
fn numeric(e: &Expr, relations: &[Relation], why: String) -> Verdict {
    let mut rng = fastrand::Rng::with_seed(0x6c69_6674_6368_6169);
    let mut free: Vec<Symbol> = e.symbols().into_iter().collect();
    for r in relations {
        free.extend(r.rhs.symbols());
    }
    let defined: HashSet<&Symbol> = relations.iter().map(|r| r.lhs.symbol()).collect();
    free.retain(|s| !defined.contains(s));
    free.sort();
    free.dedup();
    let mut found = 0;
    for _ in 0..SAMPLES * 50 {
        let mut point = BTreeMap::new();
        for s in &free {
            let v = match s.kind() {
                SymbolKind::Param => 0.5 + 1.5 * rng.f64(),
                SymbolKind::Coord { order: 0 } => std::f64::consts::PI * (2.0 * rng.f64() - 1.0),
                _ => 4.0 * rng.f64() - 2.0,
            };
            point.insert(s.clone(), v);
        }
        if !apply_relations(&mut point, relations, &mut rng) {
            continue;
        }
        let Ok(value) = e.eval_at(&point) else {
            continue;
        };
        if !value.is_finite() {
            continue;
        }
        let scale = term_scale(e, &point);
        if value.abs() > 1e-9 * scale.max(1.0) {
            return Verdict::NonZero { point, value };
        }
        found += 1;
        if found == SAMPLES {
            return Verdict::NumericallyZero { points: found, why };
        }
    }
    Verdict::Undecided {
        why: format!("{why}; and too few points satisfying the relations were found"),
    }
}

/// Sets the symbols the relations define, in order; false if a point cannot satisfy them.
/// An angle with relations on both its sine and cosine is `atan2(sin, cos)`; with one, a
/// random one of the two angles that have that sine or cosine.
fn apply_relations(
    point: &mut BTreeMap<Symbol, f64>,
    relations: &[Relation],
    rng: &mut fastrand::Rng,
) -> bool {
    let mut done: HashSet<Symbol> = HashSet::new();
    for r in relations {
        let Some(v) = r.rhs.eval_at(point).ok().filter(|v| v.is_finite()) else {
            return false;
        };
        let (s, partner) = match &r.lhs {
            Lhs::Symbol(s) => {
                point.insert(s.clone(), v);
                continue;
            }
            Lhs::Sin(s) => (s, Lhs::Cos(s.clone())),
            Lhs::Cos(s) => (s, Lhs::Sin(s.clone())),
        };
        if !done.insert(s.clone()) {
            continue;
        }
        let other = relations
            .iter()
            .find(|q| q.lhs == partner)
            .map(|q| q.rhs.eval_at(point));
        let angle = match (other, &r.lhs) {
            (Some(Ok(o)), Lhs::Sin(_)) if o.is_finite() => v.atan2(o),
            (Some(Ok(o)), _) if o.is_finite() => o.atan2(v),
            (Some(_), _) => return false,
            (None, _) if v.abs() > 1.0 => return false,
            (None, Lhs::Sin(_)) if rng.bool() => std::f64::consts::PI - v.asin(),
            (None, Lhs::Sin(_)) => v.asin(),
            (None, _) if rng.bool() => -v.acos(),
            (None, _) => v.acos(),
        };
        point.insert(s.clone(), angle);
    }
    true
}

/// The size of the values being summed, so "zero" is judged relative to them.
fn term_scale(e: &Expr, point: &BTreeMap<Symbol, f64>) -> f64 {
    match e.kind() {
        ExprKind::Add { terms, .. } => terms
            .iter()
            .filter_map(|t| t.eval_at(point).ok())
            .map(f64::abs)
            .fold(0.0, f64::max),
        _ => 0.0,
    }
}

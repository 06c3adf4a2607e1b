//! The plain text form: infix with `+ - * / ^`, `sqrt`, `sin`, `cos`, `acos`, `atan2`, and
//! `'` for time derivatives. It parses back (`Expr::parse`) to the same expression.

use std::fmt::{self, Display, Write};

use num_traits::{One, Signed};

use super::{Fraction, sum_order};
use crate::canon::half;
use crate::expr::{Expr, ExprKind, Rational};

/// Binding strength of a printed form, loosest first.
#[derive(Clone, Copy, PartialEq, PartialOrd)]
enum Prec {
    Sum,
    Product,
    Power,
}

impl Display for Expr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&text(self, Prec::Sum))
    }
}

fn text(e: &Expr, ctx: Prec) -> String {
    let (s, prec) = text_prec(e);
    if prec < ctx { format!("({s})") } else { s }
}

/// The text of `e` and how tightly it binds.
fn text_prec(e: &Expr) -> (String, Prec) {
    if let Some(fr) = Fraction::of(e) {
        return (
            fraction(&fr),
            if fr.negative {
                Prec::Sum
            } else {
                Prec::Product
            },
        );
    }
    match e.kind() {
        ExprKind::Num(c) => (
            c.to_string(),
            if c.is_negative() {
                Prec::Sum
            } else {
                Prec::Power
            },
        ),
        ExprKind::Sym(s) => (s.to_string(), Prec::Power),
        ExprKind::Add { constant, terms } => {
            let mut out = String::new();
            for (i, t) in sum_order(constant, terms).iter().enumerate() {
                push_term(&mut out, i == 0, t);
            }
            (out, Prec::Sum)
        }
        ExprKind::Pow { base, exp } => (power(base, exp), Prec::Power),
        ExprKind::Func { func, args } => {
            let args: Vec<String> = args.iter().map(|a| text(a, Prec::Sum)).collect();
            (format!("{}({})", func.name(), args.join(", ")), Prec::Power)
        }
        ExprKind::Mul { .. } => unreachable!("products print as fractions"),
    }
}

/// Appends a sum's term with its sign as an operator.
fn push_term(out: &mut String, first: bool, t: &Expr) {
    let negative = t.is_negative();
    let shown = if negative { -t } else { t.clone() };
    let body = text(&shown, Prec::Product);
    match (first, negative) {
        (true, false) => out.push_str(&body),
        (true, true) => write!(out, "-{body}").expect("writing to a String"),
        (false, false) => write!(out, " + {body}").expect("writing to a String"),
        (false, true) => write!(out, " - {body}").expect("writing to a String"),
    }
}

fn power(base: &Expr, exp: &Rational) -> String {
    if *exp == half(1) {
        return format!("sqrt({})", text(base, Prec::Sum));
    }
    let b = text(base, Prec::Power);
    if exp.is_one() {
        b
    } else if exp.is_integer() {
        format!("{b}^{exp}")
    } else {
        format!("{b}^({exp})")
    }
}

fn side(coeff: &Rational, factors: &[(Expr, Rational)]) -> (String, usize) {
    let mut parts: Vec<String> = Vec::new();
    if !coeff.is_one() {
        parts.push(coeff.to_string());
    }
    for (b, e) in factors {
        parts.push(power(b, e));
    }
    let n = parts.len();
    (
        if parts.is_empty() {
            "1".into()
        } else {
            parts.join("*")
        },
        n,
    )
}

fn fraction(fr: &Fraction) -> String {
    let (numer, _) = side(&fr.numer_coeff, &fr.numer);
    let (denom, n) = side(&fr.denom_coeff, &fr.denom);
    let sign = if fr.negative { "-" } else { "" };
    match n {
        0 => format!("{sign}{numer}"),
        1 => format!("{sign}{numer}/{denom}"),
        _ => format!("{sign}{numer}/({denom})"),
    }
}

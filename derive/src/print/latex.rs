//! LaTeX rendering, for documentation and audits of derived equations.

use num_traits::{One, Signed};

use super::{Fraction, is_sum, sum_order};
use crate::canon::half;
use crate::expr::{Expr, ExprKind, Func, Rational};

impl Expr {
    /// The LaTeX form: `\frac` for quotients, `\sqrt`, `\sin^{2}\theta_{1}`, dotted derivatives.
    pub fn to_latex(&self) -> String {
        latex(self)
    }
}

fn latex(e: &Expr) -> String {
    if let Some(fr) = Fraction::of(e) {
        return fraction(&fr);
    }
    match e.kind() {
        ExprKind::Num(c) => c.to_string(),
        ExprKind::Sym(s) => s.latex(),
        ExprKind::Add { constant, terms } => {
            let mut out = String::new();
            for (i, t) in sum_order(constant, terms).iter().enumerate() {
                let negative = t.is_negative();
                let body = latex(&if negative { -t } else { t.clone() });
                out.push_str(match (i == 0, negative) {
                    (true, false) => "",
                    (true, true) => "-",
                    (false, false) => " + ",
                    (false, true) => " - ",
                });
                out.push_str(&body);
            }
            out
        }
        ExprKind::Pow { base, exp } => power(base, exp),
        ExprKind::Func { func, args } => function(*func, args, None),
        ExprKind::Mul { .. } => unreachable!("products print as fractions"),
    }
}

/// `\sin\theta` for a symbol argument, `\sin\left(…\right)` otherwise; `power` goes on the name.
fn function(func: Func, args: &[Expr], power: Option<&Rational>) -> String {
    let name = match func {
        Func::Sin => "\\sin",
        Func::Cos => "\\cos",
        Func::Acos => "\\arccos",
        Func::Atan2 => "\\operatorname{atan2}",
    };
    let name = match power {
        Some(p) => format!("{name}^{{{p}}}"),
        None => name.to_string(),
    };
    match args {
        [a] if a.as_symbol().is_some() => format!("{name}{{{}}}", latex(a)),
        _ => {
            let inner: Vec<String> = args.iter().map(latex).collect();
            format!("{name}\\left({}\\right)", inner.join(", "))
        }
    }
}

fn power(base: &Expr, exp: &Rational) -> String {
    if *exp == half(1) {
        return format!("\\sqrt{{{}}}", latex(base));
    }
    if exp.is_one() {
        return grouped(base);
    }
    if let ExprKind::Func {
        func: f @ (Func::Sin | Func::Cos),
        args,
    } = base.kind()
    {
        if exp.is_integer() && exp.is_positive() {
            return function(*f, args, Some(exp));
        }
    }
    let e = if exp.is_integer() {
        exp.to_string()
    } else {
        format!("{}/{}", exp.numer(), exp.denom())
    };
    let b = match base.kind() {
        ExprKind::Sym(_) => latex(base),
        ExprKind::Num(c) if c.is_integer() => latex(base),
        _ => format!("\\left({}\\right)", latex(base)),
    };
    format!("{b}^{{{e}}}")
}

/// A factor of a product: sums are parenthesised.
fn grouped(e: &Expr) -> String {
    if is_sum(e) {
        format!("\\left({}\\right)", latex(e))
    } else {
        latex(e)
    }
}

fn side(coeff: &Rational, factors: &[(Expr, Rational)]) -> String {
    let mut parts: Vec<String> = Vec::new();
    if !coeff.is_one() {
        parts.push(coeff.to_string());
    }
    parts.extend(factors.iter().map(|(b, e)| power(b, e)));
    if parts.is_empty() {
        "1".into()
    } else {
        parts.join(" ")
    }
}

fn fraction(fr: &Fraction) -> String {
    let sign = if fr.negative { "-" } else { "" };
    // A lone sum over or under the bar needs no parentheses.
    let part = |coeff: &Rational, factors: &[(Expr, Rational)]| match factors {
        [(b, e)] if coeff.is_one() && e.is_one() => latex(b),
        _ => side(coeff, factors),
    };
    let numer = part(&fr.numer_coeff, &fr.numer);
    if fr.denom.is_empty() && fr.denom_coeff.is_one() {
        return format!("{sign}{numer}");
    }
    format!(
        "{sign}\\frac{{{numer}}}{{{}}}",
        part(&fr.denom_coeff, &fr.denom)
    )
}

//! Symbols: named atoms of explicit kinds, and the table that parsing resolves names in.

use std::cmp::Ordering;
use std::collections::BTreeMap;
use std::fmt;
use std::rc::Rc;

use crate::error::{Error, Result};

/// What a symbol stands for. The kind decides how it differentiates in time and how it prints.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum SymbolKind {
    /// A constant of the model: a mass, a length, an inertia, gravity. Its time derivative is zero.
    Param,
    /// A generalized coordinate θ (order 0) or its time derivative of the given order (θ̇ = 1, θ̈ = 2).
    Coord { order: u8 },
    /// An input or unknown of the equations: a joint torque, a muscle tension, a multiplier.
    Input,
}

/// A named symbol. Coordinates share their base name across derivative orders: `theta1`,
/// `theta1'` and `theta1''` are one coordinate at orders 0, 1 and 2.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Symbol {
    name: Rc<str>,
    kind: SymbolKind,
}

impl Symbol {
    fn new(name: &str, kind: SymbolKind) -> Result<Symbol> {
        let mut chars = name.chars();
        let valid = chars.next().is_some_and(char::is_alphabetic)
            && chars.all(|c| c.is_alphanumeric() || c == '_');
        if !valid {
            return Err(Error::InvalidName {
                name: name.to_string(),
            });
        }
        Ok(Symbol {
            name: name.into(),
            kind,
        })
    }

    /// A parameter no model can name (its name is not an identifier): a placeholder for
    /// the engine's own rewrites and for values an emitter computes beforehand.
    pub fn placeholder(name: &str) -> Symbol {
        Symbol {
            name: format!("#{name}").into(),
            kind: SymbolKind::Param,
        }
    }

    /// A model parameter such as `m1` or `l2`.
    pub fn param(name: &str) -> Result<Symbol> {
        Symbol::new(name, SymbolKind::Param)
    }

    /// A generalized coordinate such as `theta1` (order 0).
    pub fn coord(name: &str) -> Result<Symbol> {
        Symbol::new(name, SymbolKind::Coord { order: 0 })
    }

    /// An input or unknown such as `tau1` or `rx`.
    pub fn input(name: &str) -> Result<Symbol> {
        Symbol::new(name, SymbolKind::Input)
    }

    /// The base name, without derivative marks.
    pub fn name(&self) -> &str {
        &self.name
    }

    pub fn kind(&self) -> SymbolKind {
        self.kind
    }

    /// The time derivative of a coordinate (order + 1); `None` for parameters and inputs.
    pub fn dot(&self) -> Option<Symbol> {
        match self.kind {
            SymbolKind::Coord { order } => Some(Symbol {
                name: self.name.clone(),
                kind: SymbolKind::Coord {
                    order: order.checked_add(1)?,
                },
            }),
            _ => None,
        }
    }

    /// The derivative order of a coordinate; 0 for other kinds.
    pub fn order(&self) -> u8 {
        match self.kind {
            SymbolKind::Coord { order } => order,
            _ => 0,
        }
    }

    /// A name that is a valid Rust identifier: `theta1'` becomes `theta1_d`, `theta1''` `theta1_dd`.
    pub fn ident(&self) -> String {
        format!("{}{}", self.name, suffix_d(self.order()))
    }

    /// The LaTeX form: Greek names become letters, a trailing part becomes a subscript,
    /// derivative orders become dots (`theta1''` → `\ddot{\theta}_{1}`).
    /// A Greek letter written as one (`θ1`) prints as its command, `ell` as ℓ, and a
    /// subscript with underscores upright with them escaped (`ell_triceps_long` →
    /// `\ell_{\mathrm{triceps\_long}}`), so that every name compiles in TeX's math mode.
    pub fn latex(&self) -> String {
        let (head, sub) = split_name(&self.name);
        let base = if is_greek_name(head) || head == "ell" {
            format!("\\{head}")
        } else if let Some(command) = greek_command(head) {
            format!("\\{command}")
        } else {
            head.to_string()
        };
        let sub = if sub.contains('_') {
            upright(sub)
        } else {
            sub.to_string()
        };
        let base = match self.order() {
            0 => base,
            1 => format!("\\dot{{{base}}}"),
            2 => format!("\\ddot{{{base}}}"),
            n => format!("{base}^{{({n})}}"),
        };
        if sub.is_empty() {
            base
        } else {
            format!("{base}_{{{sub}}}")
        }
    }

    fn kind_rank(&self) -> u8 {
        match self.kind {
            SymbolKind::Param => 0,
            SymbolKind::Coord { .. } => 1,
            SymbolKind::Input => 2,
        }
    }
}

fn suffix_d(order: u8) -> String {
    if order == 0 {
        String::new()
    } else {
        format!("_{}", "d".repeat(order as usize))
    }
}

/// `name` upright in TeX's math mode, its underscores escaped: `\mathrm{bar\_track}`.
pub(crate) fn upright(name: &str) -> String {
    format!("\\mathrm{{{}}}", name.replace('_', "\\_"))
}

/// The Greek letters TeX names, by name and as the character.
const GREEK: &[(&str, char)] = &[
    ("alpha", 'α'),
    ("beta", 'β'),
    ("gamma", 'γ'),
    ("delta", 'δ'),
    ("epsilon", 'ε'),
    ("zeta", 'ζ'),
    ("eta", 'η'),
    ("theta", 'θ'),
    ("iota", 'ι'),
    ("kappa", 'κ'),
    ("lambda", 'λ'),
    ("mu", 'μ'),
    ("nu", 'ν'),
    ("xi", 'ξ'),
    ("pi", 'π'),
    ("rho", 'ρ'),
    ("sigma", 'σ'),
    ("tau", 'τ'),
    ("upsilon", 'υ'),
    ("phi", 'φ'),
    ("chi", 'χ'),
    ("psi", 'ψ'),
    ("omega", 'ω'),
    ("Gamma", 'Γ'),
    ("Delta", 'Δ'),
    ("Theta", 'Θ'),
    ("Lambda", 'Λ'),
    ("Xi", 'Ξ'),
    ("Pi", 'Π'),
    ("Sigma", 'Σ'),
    ("Phi", 'Φ'),
    ("Psi", 'Ψ'),
    ("Omega", 'Ω'),
];

/// Whether `name` is a Greek letter's name (`theta`).
fn is_greek_name(name: &str) -> bool {
    GREEK.iter().any(|(n, _)| *n == name)
}

/// The command of a Greek letter written as one character (`θ` → `theta`).
fn greek_command(letter: &str) -> Option<&'static str> {
    let mut chars = letter.chars();
    let (c, None) = (chars.next()?, chars.next()) else {
        return None;
    };
    GREEK.iter().find(|(_, g)| *g == c).map(|(n, _)| *n)
}

/// Splits `theta1` into (`theta`, `1`), `l_c2` into (`l`, `c2`), `lc2` into (`l`, `c2`).
fn split_name(name: &str) -> (&str, &str) {
    if let Some((head, sub)) = name.split_once('_') {
        return (head, sub);
    }
    let letters = name
        .find(|c: char| !c.is_alphabetic())
        .unwrap_or(name.len());
    let (alpha, rest) = name.split_at(letters);
    let first = name.chars().next().map_or(0, char::len_utf8);
    if is_greek_name(alpha) || alpha.len() == first {
        (alpha, rest)
    } else {
        name.split_at(first)
    }
}

impl Ord for Symbol {
    /// Parameters before coordinates before inputs; then by name; then by derivative order.
    fn cmp(&self, other: &Self) -> Ordering {
        (self.kind_rank(), &*self.name, self.order()).cmp(&(
            other.kind_rank(),
            &*other.name,
            other.order(),
        ))
    }
}

impl PartialOrd for Symbol {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl fmt::Display for Symbol {
    /// The text form: the name followed by one `'` per derivative order.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}{}", self.name, "'".repeat(self.order() as usize))
    }
}

/// The declared symbols, by base name: what the text parser resolves identifiers in.
#[derive(Debug, Clone, Default)]
pub struct Symbols {
    by_name: BTreeMap<String, Symbol>,
}

impl Symbols {
    pub fn new() -> Symbols {
        Symbols::default()
    }

    /// Declares a symbol; declaring the same symbol twice is harmless, with another kind an error.
    pub fn declare(&mut self, symbol: Symbol) -> Result<Symbol> {
        let base = Symbol {
            name: symbol.name.clone(),
            kind: base_kind(symbol.kind),
        };
        if let Some(old) = self.by_name.get(symbol.name()) {
            if old.kind != base.kind {
                return Err(Error::ConflictingSymbol {
                    name: symbol.name().to_string(),
                    first: kind_word(old.kind).to_string(),
                    second: kind_word(base.kind).to_string(),
                });
            }
        }
        self.by_name.insert(symbol.name().to_string(), base);
        Ok(symbol)
    }

    /// Declares parameters, coordinates and inputs by name in one call.
    pub fn with(mut self, params: &[&str], coords: &[&str], inputs: &[&str]) -> Result<Symbols> {
        for p in params {
            self.declare(Symbol::param(p)?)?;
        }
        for c in coords {
            self.declare(Symbol::coord(c)?)?;
        }
        for i in inputs {
            self.declare(Symbol::input(i)?)?;
        }
        Ok(self)
    }

    /// The symbol of a base name at a derivative order (order > 0 only for coordinates).
    pub fn lookup(&self, name: &str, order: u8) -> Result<Symbol> {
        let base = self.by_name.get(name).ok_or_else(|| Error::UnknownSymbol {
            name: format!("{name}{}", "'".repeat(order as usize)),
        })?;
        match (base.kind, order) {
            (_, 0) => Ok(base.clone()),
            (SymbolKind::Coord { .. }, n) => Ok(Symbol {
                name: base.name.clone(),
                kind: SymbolKind::Coord { order: n },
            }),
            _ => Err(Error::NoTimeDerivative {
                symbol: name.to_string(),
            }),
        }
    }
}

fn base_kind(kind: SymbolKind) -> SymbolKind {
    match kind {
        SymbolKind::Coord { .. } => SymbolKind::Coord { order: 0 },
        k => k,
    }
}

fn kind_word(kind: SymbolKind) -> &'static str {
    match kind {
        SymbolKind::Param => "a parameter",
        SymbolKind::Coord { .. } => "a coordinate",
        SymbolKind::Input => "an input",
    }
}

#[cfg(test)]
mod tests {
    use super::Symbol;

    #[test]
    fn every_name_prints_as_tex_math() {
        let latex = |name: &str| Symbol::param(name).unwrap().latex();
        assert_eq!(latex("theta1"), "\\theta_{1}");
        assert_eq!(latex("θ1"), "\\theta_{1}");
        assert_eq!(latex("Ω"), "\\Omega");
        assert_eq!(latex("lc2"), "l_{c2}");
        assert_eq!(latex("f_tri"), "f_{tri}");
        assert_eq!(
            latex("ell_triceps_long"),
            "\\ell_{\\mathrm{triceps\\_long}}"
        );
        let rate = Symbol::coord("θ2").unwrap().dot().unwrap();
        assert_eq!(rate.latex(), "\\dot{\\theta}_{2}");
    }
}

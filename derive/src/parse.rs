//! The parser of the text form, resolving names in a symbol table.
//!
//! Grammar (`^` binds tightest, then unary minus, then `* /`, then `+ -`):
//! ```text
//! sum     = product (("+" | "-") product)*
//! product = unary (("*" | "/") unary)*
//! unary   = "-" unary | power
//! power   = primary ("^" exponent)?
//! exponent= "-"? integer | "(" "-"? integer ("/" integer)? ")"
//! number  = digits ("." digits)? (("e" | "E") ("+" | "-")? digits)?
//! primary = number | name "'"* | func "(" sum ("," sum)* ")" | "(" sum ")"
//! ```

use num_bigint::BigInt;

use crate::canon::rat;
use crate::error::{Error, Result};
use crate::expr::{Expr, Rational};
use crate::symbol::Symbols;

impl Expr {
    /// Parses the text form. Names resolve in `symbols`; an undeclared name is an error.
    pub fn parse(text: &str, symbols: &Symbols) -> Result<Expr> {
        let mut p = Parser {
            text,
            pos: 0,
            symbols,
        };
        let e = p.sum()?;
        p.skip_space();
        if p.pos < text.len() {
            return Err(p.error("unexpected text after the expression"));
        }
        Ok(e)
    }
}

struct Parser<'a> {
    text: &'a str,
    pos: usize,
    symbols: &'a Symbols,
}

impl Parser<'_> {
    fn error(&self, message: &str) -> Error {
        Error::Parse {
            position: self.pos,
            message: message.to_string(),
        }
    }

    fn skip_space(&mut self) {
        let rest = &self.text[self.pos..];
        self.pos += rest.len() - rest.trim_start().len();
    }

    fn peek(&mut self) -> Option<char> {
        self.skip_space();
        self.text[self.pos..].chars().next()
    }

    fn eat(&mut self, c: char) -> bool {
        if self.peek() == Some(c) {
            self.pos += c.len_utf8();
            true
        } else {
            false
        }
    }

    fn expect(&mut self, c: char) -> Result<()> {
        if self.eat(c) {
            Ok(())
        } else {
            Err(self.error(&format!("expected `{c}`")))
        }
    }

    fn sum(&mut self) -> Result<Expr> {
        let mut terms = vec![self.product()?];
        loop {
            if self.eat('+') {
                terms.push(self.product()?);
            } else if self.eat('-') {
                terms.push(-self.product()?);
            } else {
                return Ok(Expr::sum(terms));
            }
        }
    }

    fn product(&mut self) -> Result<Expr> {
        let mut acc = self.unary()?;
        loop {
            if self.eat('*') {
                acc = acc * self.unary()?;
            } else if self.eat('/') {
                let at = self.pos;
                let d = self.unary()?;
                acc = acc.div(&d).map_err(|e| match e {
                    Error::DivisionByZero { .. } => Error::Parse {
                        position: at,
                        message: e.to_string(),
                    },
                    other => other,
                })?;
            } else {
                return Ok(acc);
            }
        }
    }

    fn unary(&mut self) -> Result<Expr> {
        if self.eat('-') {
            Ok(-self.unary()?)
        } else {
            self.power()
        }
    }

    fn power(&mut self) -> Result<Expr> {
        let base = self.primary()?;
        if !self.eat('^') {
            return Ok(base);
        }
        let exp = if self.eat('(') {
            let e = self.rational()?;
            self.expect(')')?;
            e
        } else {
            let negative = self.eat('-');
            let n = self.integer()?;
            if negative { -n } else { n }
        };
        base.pow_rational(&exp)
    }

    fn rational(&mut self) -> Result<Rational> {
        let negative = self.eat('-');
        let n = self.integer()?;
        let r = if self.eat('/') {
            let d = self.integer()?;
            if d == rat(0) {
                return Err(self.error("zero denominator in an exponent"));
            }
            n / d
        } else {
            n
        };
        Ok(if negative { -r } else { r })
    }

    fn digits(&mut self) -> &str {
        let start = self.pos;
        let len = self.text[start..]
            .find(|c: char| !c.is_ascii_digit())
            .unwrap_or(self.text.len() - start);
        self.pos += len;
        &self.text[start..start + len]
    }

    fn integer(&mut self) -> Result<Rational> {
        self.skip_space();
        let d = self.digits();
        if d.is_empty() {
            return Err(self.error("expected an integer"));
        }
        Ok(Rational::from_integer(
            d.parse::<BigInt>().map_err(|_| self.error("bad integer"))?,
        ))
    }

    /// A decimal literal, read exactly: `0.25` is 1/4, `1.5e-3` is 3/2000.
    fn number(&mut self) -> Result<Expr> {
        let whole = self.digits().to_string();
        let mut value = Rational::from_integer(
            whole
                .parse::<BigInt>()
                .map_err(|_| self.error("bad number"))?,
        );
        if self.text[self.pos..].starts_with('.') {
            self.pos += 1;
            let frac = self.digits().to_string();
            if !frac.is_empty() {
                let scale = num_traits::pow(BigInt::from(10), frac.len());
                let f: BigInt = frac.parse().map_err(|_| self.error("bad number"))?;
                value += Rational::new(f, scale);
            }
        }
        if let Some(e) = self.decimal_exponent()? {
            let scale = Rational::from_integer(num_traits::pow(BigInt::from(10), e.unsigned_abs()));
            value = if e < 0 { value / scale } else { value * scale };
        }
        Ok(Expr::num(value))
    }

    /// The `e-3` of `1.5e-3`, if the number has one: `e` or `E`, a sign, digits. Beyond
    /// f64's range (|e| > 400) it is an error rather than a huge exact number.
    fn decimal_exponent(&mut self) -> Result<Option<isize>> {
        let rest = &self.text[self.pos..];
        let Some(after) = rest.strip_prefix(['e', 'E']) else {
            return Ok(None);
        };
        let unsigned = after.trim_start_matches(['+', '-']);
        let sign_len = after.len() - unsigned.len();
        let digits = unsigned.len()
            - unsigned
                .trim_start_matches(|c: char| c.is_ascii_digit())
                .len();
        if sign_len > 1 || digits == 0 {
            return Ok(None);
        }
        self.pos += 1 + sign_len;
        let magnitude: isize = self
            .digits()
            .parse()
            .ok()
            .filter(|m| *m <= 400)
            .ok_or_else(|| self.error("exponent out of range"))?;
        Ok(Some(if after.starts_with('-') {
            -magnitude
        } else {
            magnitude
        }))
    }

    fn primary(&mut self) -> Result<Expr> {
        match self.peek() {
            Some('(') => {
                self.pos += 1;
                let e = self.sum()?;
                self.expect(')')?;
                Ok(e)
            }
            Some(c) if c.is_ascii_digit() => self.number(),
            Some(c) if c.is_alphabetic() => {
                let start = self.pos;
                let len = self.text[start..]
                    .find(|c: char| !(c.is_alphanumeric() || c == '_'))
                    .unwrap_or(self.text.len() - start);
                self.pos += len;
                let name = &self.text[start..start + len];
                if self.peek() == Some('(') {
                    return self.call(name, start);
                }
                let mut order = 0u8;
                while self.text[self.pos..].starts_with('\'') {
                    self.pos += 1;
                    order = order.saturating_add(1);
                }
                Ok(Expr::symbol(&self.symbols.lookup(name, order)?))
            }
            _ => Err(self.error("expected a number, a name or `(`")),
        }
    }

    fn call(&mut self, name: &str, start: usize) -> Result<Expr> {
        self.expect('(')?;
        let mut args = vec![self.sum()?];
        while self.eat(',') {
            args.push(self.sum()?);
        }
        self.expect(')')?;
        let arity = if name == "atan2" { 2 } else { 1 };
        if args.len() != arity {
            return Err(Error::Parse {
                position: start,
                message: format!("`{name}` takes {arity} argument(s)"),
            });
        }
        match name {
            "sin" => Ok(args[0].sin()),
            "cos" => Ok(args[0].cos()),
            "acos" => Ok(args[0].acos()),
            "sqrt" => args[0].sqrt(),
            "atan2" => Ok(Expr::atan2(&args[0], &args[1])),
            _ => Err(Error::Parse {
                position: start,
                message: format!("unknown function `{name}`; use sin, cos, acos, atan2 or sqrt"),
            }),
        }
    }
}

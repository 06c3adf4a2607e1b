//! Arithmetic operators on `Expr` (owned or borrowed, and with `i64`), all through the
//! canonical constructors. Division is not an operator: it can fail, so it is `Expr::div`.

use std::ops::{Add, Mul, Neg, Sub};

use crate::canon::rat;
use crate::expr::Expr;

macro_rules! binary {
    ($trait:ident, $method:ident, |$a:ident, $b:ident| $body:expr) => {
        impl $trait<&Expr> for &Expr {
            type Output = Expr;
            fn $method(self, $b: &Expr) -> Expr {
                let $a = self;
                $body
            }
        }
        impl $trait<Expr> for Expr {
            type Output = Expr;
            fn $method(self, rhs: Expr) -> Expr {
                $trait::$method(&self, &rhs)
            }
        }
        impl $trait<&Expr> for Expr {
            type Output = Expr;
            fn $method(self, rhs: &Expr) -> Expr {
                $trait::$method(&self, rhs)
            }
        }
        impl $trait<Expr> for &Expr {
            type Output = Expr;
            fn $method(self, rhs: Expr) -> Expr {
                $trait::$method(self, &rhs)
            }
        }
        impl $trait<i64> for Expr {
            type Output = Expr;
            fn $method(self, rhs: i64) -> Expr {
                $trait::$method(&self, &Expr::int(rhs))
            }
        }
        impl $trait<i64> for &Expr {
            type Output = Expr;
            fn $method(self, rhs: i64) -> Expr {
                $trait::$method(self, &Expr::int(rhs))
            }
        }
        impl $trait<Expr> for i64 {
            type Output = Expr;
            fn $method(self, rhs: Expr) -> Expr {
                $trait::$method(&Expr::int(self), &rhs)
            }
        }
        impl $trait<&Expr> for i64 {
            type Output = Expr;
            fn $method(self, rhs: &Expr) -> Expr {
                $trait::$method(&Expr::int(self), rhs)
            }
        }
    };
}

binary!(Add, add, |a, b| Expr::sum([a.clone(), b.clone()]));
binary!(Sub, sub, |a, b| Expr::sum([a.clone(), b.scaled(&rat(-1))]));
binary!(Mul, mul, |a, b| Expr::product([a.clone(), b.clone()]));

impl Neg for &Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        self.scaled(&rat(-1))
    }
}

impl Neg for Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        -&self
    }
}

impl From<i64> for Expr {
    fn from(n: i64) -> Expr {
        Expr::int(n)
    }
}

impl From<&crate::symbol::Symbol> for Expr {
    fn from(s: &crate::symbol::Symbol) -> Expr {
        Expr::symbol(s)
    }
}

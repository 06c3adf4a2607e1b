//! The derivation engine of liftchain: exact symbolic expressions and what the model macro
//! needs of them. No syn, no quote: a plain library that the proc macro calls at compile time.
//!
//! - [`Expr`]: an interned expression DAG, always in canonical form; build it with
//!   [`Symbol`]s, numbers, the operators `+ - *`, [`Expr::div`], [`Expr::pow`], [`Expr::sqrt`],
//!   [`Expr::sin`], [`Expr::cos`]; read it back with [`Expr::view`].
//! - Calculus: [`Expr::diff`], [`Expr::time_derivative`]; rewriting: [`Expr::subs`], [`Expr::expand`].
//! - Deciding equality: [`zero_test`] and [`equal`], exact where they say [`Verdict::Proven`].
//! - Printing: `Display` (text that [`Expr::parse`] reads back), [`Expr::to_latex`], and Rust
//!   through a [`Program`] with common subexpressions shared ([`Program::to_rust`]).

mod canon;
mod diff;
mod error;
mod eval;
mod expr;
pub mod mechanics;
mod ops;
mod parse;
mod poly;
mod print;
mod program;
mod rust;
mod symbol;
mod transform;
mod zero;

pub use error::{Error, Result};
pub use eval::rational_to_f64;
pub use expr::{Expr, Func, Rational, View};
pub use program::{Op, Program};
pub use rust::RustCode;
pub use symbol::{Symbol, SymbolKind, Symbols};
pub use zero::{Relation, Verdict, equal, zero_test};

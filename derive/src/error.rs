//! The engine's error type: everything a model author can cause, each naming what it is about.

use thiserror::Error;

/// An error of the symbolic engine. Every variant names the symbol or expression at fault.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum Error {
    /// A name that is not a valid symbol name (letters, digits and `_`, not starting with a digit).
    #[error(
        "`{name}` is not a valid symbol name; use letters, digits and `_`, starting with a letter"
    )]
    InvalidName { name: String },
    /// A symbol that the symbol table does not declare.
    #[error("unknown symbol `{name}`; declare it before using it")]
    UnknownSymbol { name: String },
    /// Two declarations of one name with different kinds.
    #[error("symbol `{name}` is declared twice, as {first} and as {second}")]
    ConflictingSymbol {
        name: String,
        first: String,
        second: String,
    },
    /// A division whose denominator is identically zero.
    #[error("division by `{denominator}`, which is identically zero")]
    DivisionByZero { denominator: String },
    /// A square root of a negative constant.
    #[error("square root of the negative constant `{radicand}`")]
    NegativeSqrt { radicand: String },
    /// A power the engine does not represent: exponents are integers or halves.
    #[error("unsupported power `({base})^({exponent})`: exponents must be integers or halves")]
    UnsupportedPower { base: String, exponent: String },
    /// A time derivative of a symbol that has none (parameters are constant; inputs have no known rate).
    #[error("`{symbol}` has no time derivative: only coordinates are functions of time here")]
    NoTimeDerivative { symbol: String },
    /// A side relation whose left side is not a symbol or the sine or cosine of a symbol.
    #[error(
        "side relation `{lhs} = {rhs}` is not supported: its left side must be a symbol, sin(symbol) or cos(symbol)"
    )]
    UnsupportedRelation { lhs: String, rhs: String },
    /// Side relations that define one atom twice or in terms of itself.
    #[error("side relation for `{lhs}` {why}")]
    InconsistentRelation { lhs: String, why: String },
    /// Text that does not parse as an expression.
    #[error("cannot parse expression at byte {position}: {message}")]
    Parse { position: usize, message: String },
}

/// The engine's result type.
pub type Result<T> = std::result::Result<T, Error>;

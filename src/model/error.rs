//! The errors generated functions return: a parameter the model cannot use, a state its
//! equations cannot be evaluated at.

use thiserror::Error;

/// A parameter value the model cannot use, with the valid range.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("parameter `{name}` = {value}: {requirement}")]
pub struct ParamError {
    pub name: &'static str,
    pub value: f64,
    /// What the value must satisfy, such as "must be positive".
    pub requirement: String,
}

/// A state the equations cannot be evaluated at.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DynamicsError {
    /// The constraint has no real solution for the dependent angle there.
    #[error("the constraint cannot be met at {coordinate} = {value} rad: {why}")]
    Unreachable {
        coordinate: &'static str,
        value: f64,
        why: &'static str,
    },
    /// The constrained system is singular there (a constraint row vanishes, as at full extension).
    #[error("the equations of motion are singular at this state (constraints degenerate)")]
    Singular,
    /// A slice of the wrong length passed through the trait.
    #[error("`{what}` has {got} values; the model has {expected}")]
    WrongLength {
        what: &'static str,
        expected: usize,
        got: usize,
    },
    /// An analysis the model does not admit, with the reason.
    #[error("not possible for this model: {why}")]
    Unsupported { why: &'static str },
    /// A value that is NaN or infinite.
    #[error("`{name}` is not a finite number")]
    NotFinite { name: &'static str },
    /// A torque law's own state (an elastic tendon's force) that has no value at a posture.
    #[error("{name}: {why}")]
    LawState {
        name: &'static str,
        why: &'static str,
    },
}

//! What every declared model provides: the trait the runtime works through, the audit
//! table's row type, and the errors generated functions return.

use thiserror::Error;

/// One derived equation, as the macro recorded it for audits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EquationInfo {
    /// A stable name, such as `mass_matrix[0][1]` or `eom_torque`.
    pub name: &'static str,
    /// The article's equation number, such as `(18)`, where it is one of the article's.
    pub article: Option<&'static str>,
    /// `lhs = rhs` in the text form.
    pub text: &'static str,
    /// `lhs = rhs` in LaTeX.
    pub latex: &'static str,
    /// Operations in the right side's tree, and once shared subexpressions are reused.
    pub ops: u64,
    pub cse_ops: u64,
}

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
    /// A value that is NaN or infinite.
    #[error("`{name}` is not a finite number")]
    NotFinite { name: &'static str },
}

/// A chain model as the runtime sees it. The macro implements it for each declared model;
/// slices are in the model's coordinate, input and reaction orders.
pub trait ChainModel {
    type Params: Copy + std::fmt::Debug;
    const NAME: &'static str;
    /// The link angles θ_i, in chain order.
    const COORDINATES: &'static [&'static str];
    /// The joint torques, then the muscle tensions.
    const INPUTS: &'static [&'static str];
    /// The constraint reaction forces.
    const REACTIONS: &'static [&'static str];
    fn equations() -> &'static [EquationInfo];
    fn validate(p: &Self::Params) -> Result<(), ParamError>;
    /// q̈ and the reaction forces λ from the state (q, q̇) and inputs u.
    fn forward_dynamics(
        p: &Self::Params,
        q: &[f64],
        qd: &[f64],
        u: &[f64],
        qdd: &mut [f64],
        lambda: &mut [f64],
    ) -> Result<(), DynamicsError>;
    fn kinetic_energy(p: &Self::Params, q: &[f64], qd: &[f64]) -> f64;
    fn potential_energy(p: &Self::Params, q: &[f64]) -> f64;
    /// The power of the joint torques and muscle tensions.
    fn actuator_power(p: &Self::Params, q: &[f64], qd: &[f64], u: &[f64]) -> f64;
    /// The constraint residuals g(q), zero on the constraints.
    fn constraint_residual(p: &Self::Params, q: &[f64], out: &mut [f64]);
}

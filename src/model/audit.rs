//! The audit table's row: one derived equation as the macro recorded it.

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

//! The audit table: every derived equation with its name, the article's equation number
//! where it has one, and its text and LaTeX forms.

use super::derivation::Derivation;
use crate::expr::Expr;
use crate::symbol::Symbol;

/// One derived equation `lhs = rhs`.
#[derive(Debug, Clone)]
pub struct Equation {
    /// A stable name, such as `mass_matrix[0][1]` or `eom_torque`.
    pub name: String,
    /// The article's equation number, such as `(18)`, where the equation is one of its.
    pub article: Option<&'static str>,
    pub lhs: String,
    pub lhs_latex: String,
    pub rhs: Expr,
}

impl Equation {
    fn new(
        name: impl Into<String>,
        article: Option<&'static str>,
        lhs: impl Into<String>,
        lhs_latex: impl Into<String>,
        rhs: &Expr,
    ) -> Equation {
        Equation {
            name: name.into(),
            article,
            lhs: lhs.into(),
            lhs_latex: lhs_latex.into(),
            rhs: rhs.clone(),
        }
    }

    /// `lhs = rhs` in the text form.
    pub fn text(&self) -> String {
        format!("{} = {}", self.lhs, self.rhs)
    }

    pub fn latex(&self) -> String {
        format!("{} = {}", self.lhs_latex, self.rhs.to_latex())
    }
}

impl Derivation {
    /// Every derived equation, in a fixed order: kinematics of the constrained points, the
    /// equations of motion, constraint rows, reactions, energies, then the reduced forms.
    pub fn equations(&self) -> Vec<Equation> {
        let mut out = Vec::new();
        let n = self.coords.len();
        let two_links = n == 2;
        for p in self.points.iter().filter(|p| p.name.ends_with(".point")) {
            for (axis, e) in ["x", "y"].iter().zip(&p.position) {
                out.push(Equation::new(
                    format!("{}.{axis}", p.name),
                    None,
                    format!("{}.{axis}", p.name),
                    format!("{}_{{{axis}}}", p.name),
                    e,
                ));
            }
        }
        for i in 0..n {
            for j in 0..n {
                out.push(Equation::new(
                    format!("mass_matrix[{i}][{j}]"),
                    None,
                    format!("M[{i}][{j}]"),
                    format!("M_{{{}{}}}", i + 1, j + 1),
                    &self.mass_matrix[i][j],
                ));
            }
        }
        for i in 0..n {
            out.push(Equation::new(
                format!("passive[{i}]"),
                None,
                format!("passive[{i}]"),
                format!("Q^{{p}}_{{{}}}", i + 1),
                &self.passive[i],
            ));
            out.push(Equation::new(
                format!("actuation[{i}]"),
                None,
                format!("actuation[{i}]"),
                format!("Q^{{a}}_{{{}}}", i + 1),
                &self.actuation[i],
            ));
        }
        for c in &self.constraints {
            let f = &c.force;
            out.push(Equation::new(
                format!("constraint[{f}].residual"),
                two_links.then_some("(1)"),
                format!("g[{f}]"),
                format!("g_{{{}}}", f.latex()),
                &c.residual,
            ));
            for (i, a) in c.jacobian.iter().enumerate() {
                out.push(Equation::new(
                    format!("constraint[{f}].jacobian[{i}]"),
                    None,
                    format!("A[{f}][{i}]"),
                    format!("A_{{{},{}}}", f.latex(), i + 1),
                    a,
                ));
            }
            out.push(Equation::new(
                format!("constraint[{f}].velocity_term"),
                None,
                format!("b[{f}]"),
                format!("b_{{{}}}", f.latex()),
                &c.velocity_term,
            ));
        }
        for (k, r) in self.joint_reactions.iter().enumerate() {
            let article = match (two_links, k) {
                (true, 0) => Some("(24)"),
                (true, _) => Some("(11)"),
                _ => None,
            };
            for (axis, e) in ["x", "y"].iter().zip(&r.force) {
                out.push(Equation::new(
                    format!("reaction[{}].{axis}", r.joint),
                    article,
                    format!("Phi[{} <- {}].{axis}", r.link, r.parent),
                    format!("\\Phi_{{{},{}}}^{{{axis}}}", k + 1, k),
                    e,
                ));
            }
        }
        for m in &self.link_moments {
            let (a7, a14) = if two_links {
                (Some("(7)"), Some("(14)"))
            } else {
                (None, None)
            };
            out.push(Equation::new(
                format!("moment[{}].proximal", m.link),
                a7,
                format!("(JC x m a(J))[{}]", m.link),
                "(\\vec{J C} \\times m \\vec{a}_{J}) \\cdot \\hat{k}",
                &m.proximal,
            ));
            out.push(Equation::new(
                format!("moment[{}].about_parent", m.link),
                a14,
                format!("(J J x m a(C))[{}]", m.link),
                "(\\vec{J J} \\times m \\vec{a}_{C}) \\cdot \\hat{k}",
                &m.about_parent,
            ));
        }
        out.push(Equation::new(
            "kinetic_energy",
            None,
            "T",
            "T",
            &self.kinetic_energy,
        ));
        out.push(Equation::new(
            "potential_energy",
            None,
            "V",
            "V",
            &self.potential_energy,
        ));
        out.push(Equation::new(
            "actuator_power",
            None,
            "P",
            "P",
            &self.actuator_power,
        ));
        if let Some(r) = &self.reduced {
            let (i, k) = (&r.independent, &r.dependent);
            let (il, kl) = (i.latex(), k.latex());
            let dot = |s: &Symbol, n: u8| {
                let mut x = s.clone();
                for _ in 0..n {
                    x = x.dot().expect("coordinate");
                }
                x
            };
            out.push(Equation::new(
                "dependent_cos",
                Some("(A1)"),
                format!("cos({k})"),
                format!("\\cos{{{kl}}}"),
                &r.dependent_cos,
            ));
            out.push(Equation::new(
                "dependent_sin",
                Some("(A1)"),
                format!("sin({k})"),
                format!("\\sin{{{kl}}}"),
                &r.dependent_sin,
            ));
            out.push(Equation::new(
                "ratio",
                Some("(2)"),
                format!("d{k}/d{i}"),
                format!("\\frac{{d{kl}}}{{d{il}}}"),
                &r.ratio,
            ));
            out.push(Equation::new(
                "rate",
                Some("(3)"),
                dot(k, 1).to_string(),
                dot(k, 1).latex(),
                &r.rate,
            ));
            out.push(Equation::new(
                "acceleration",
                Some("(4)"),
                dot(k, 2).to_string(),
                dot(k, 2).latex(),
                &r.acceleration,
            ));
            out.push(Equation::new(
                "link_torque",
                Some("(8)"),
                r.other_torque.to_string(),
                r.other_torque.latex(),
                &r.link_torque,
            ));
            out.push(Equation::new(
                "reaction",
                Some("(9)"),
                r.reaction_force.to_string(),
                r.reaction_force.latex(),
                &r.reaction,
            ));
            out.push(Equation::new(
                "eom_torque",
                Some("(18)"),
                r.torque.to_string(),
                r.torque.latex(),
                &r.eom_torque,
            ));
            out.push(Equation::new(
                "static_torque",
                Some("(19)"),
                format!("{}_eq", r.torque),
                format!("{}^{{eq}}", r.torque.latex()),
                &r.static_torque,
            ));
            out.push(Equation::new(
                "static_torque_alone",
                Some("(20)"),
                format!("{}_eq({} = 0)", r.torque, r.other_torque),
                format!(
                    "{}^{{eq}}|_{{{}=0}}",
                    r.torque.latex(),
                    r.other_torque.latex()
                ),
                &r.static_torque_alone,
            ));
            out.push(Equation::new(
                "static_other_alone",
                Some("(21)"),
                format!("{}_eq({} = 0)", r.other_torque, r.torque),
                format!(
                    "{}^{{eq}}|_{{{}=0}}",
                    r.other_torque.latex(),
                    r.torque.latex()
                ),
                &r.static_other_alone,
            ));
            out.push(Equation::new(
                "static_torque_ratio",
                None,
                format!(
                    "{}_eq({} = {}*{})",
                    r.torque, r.other_torque, r.ratio_symbol, r.torque
                ),
                format!(
                    "{}^{{eq}}|_{{{}={} {}}}",
                    r.torque.latex(),
                    r.other_torque.latex(),
                    r.ratio_symbol.latex(),
                    r.torque.latex()
                ),
                &r.static_torque_ratio,
            ));
            out.push(Equation::new(
                "endpoint_x",
                None,
                "x_P",
                "x_{P}",
                &r.endpoint[0],
            ));
            out.push(Equation::new(
                "endpoint_y",
                Some("(25)"),
                "y_P",
                "y_{P}",
                &r.endpoint[1],
            ));
            out.push(Equation::new(
                "end_angle",
                None,
                format!("{i}_end"),
                format!("{il}^{{end}}"),
                &r.end_angle,
            ));
            out.push(Equation::new(
                "end_height",
                None,
                "y_P_end",
                "y_{P}^{end}",
                &r.end_height,
            ));
        }
        out
    }
}

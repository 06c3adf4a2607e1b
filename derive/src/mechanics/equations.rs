//! The audit table: every derived equation with its name, the article's equation number
//! where it has one, and its text and LaTeX forms.

use std::collections::BTreeSet;

use super::derivation::Derivation;
use super::reduced::Reduced;
use crate::expr::{Expr, View};
use crate::symbol::{Symbol, upright};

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
    /// equations of motion, constraint rows, reactions, link moments, energies, then the
    /// reduced forms.
    /// Each muscle's length is a row of its own, named `ell_MUSCLE` in every other row.
    pub fn equations(&self) -> Vec<Equation> {
        let rows: Vec<Equation> = [
            self.constrained_point_equations(),
            self.motion_equations(),
            self.constraint_equations(),
            self.reaction_equations(),
            self.moment_equations(),
            self.energy_equations(),
            self.reduced
                .as_ref()
                .map_or_else(Vec::new, reduced_equations),
        ]
        .into_iter()
        .flatten()
        .collect();
        self.with_named_lengths(rows)
    }

    /// The muscles' lengths as rows of their own, then `rows` with each length's powers
    /// written through its name. A length that is not a power, or whose name a model symbol
    /// already has, stays inline.
    fn with_named_lengths(&self, mut rows: Vec<Equation>) -> Vec<Equation> {
        if self.muscle_lengths.is_empty() {
            return rows;
        }
        let taken: BTreeSet<String> = rows
            .iter()
            .flat_map(|r| r.rhs.symbols())
            .map(|s| s.name().to_string())
            .collect();
        let mut lengths = Vec::new();
        for (muscle, length) in &self.muscle_lengths {
            let View::Pow { base, exp } = length.view() else {
                continue;
            };
            let name = format!("ell_{muscle}");
            let Ok(symbol) = Symbol::param(&name) else {
                continue;
            };
            if taken.contains(&name) {
                continue;
            }
            let named: Option<Vec<Expr>> = rows
                .iter()
                .map(|r| r.rhs.name_powers(base, exp, &symbol).ok())
                .collect();
            let Some(named) = named else { continue };
            for (row, rhs) in rows.iter_mut().zip(named) {
                row.rhs = rhs;
            }
            lengths.push(Equation::new(
                format!("muscle_length[{muscle}]"),
                None,
                name,
                symbol.latex(),
                length,
            ));
        }
        lengths.extend(rows);
        lengths
    }

    /// The article numbers its equations for the two-link model only, so only a chain of two
    /// links gets them.
    fn is_two_link(&self) -> bool {
        self.coords.len() == 2
    }

    /// The (x, y) position of each constrained point.
    fn constrained_point_equations(&self) -> Vec<Equation> {
        let mut out = Vec::new();
        for p in self.points.iter().filter(|p| p.name.ends_with(".point")) {
            for (axis, e) in ["x", "y"].iter().zip(&p.position) {
                out.push(Equation::new(
                    format!("{}.{axis}", p.name),
                    None,
                    format!("{}.{axis}", p.name),
                    format!("{}_{{{axis}}}", upright(&p.name)),
                    e,
                ));
            }
        }
        out
    }

    /// M(q) entry by entry, then the passive and actuation forces of each row.
    fn motion_equations(&self) -> Vec<Equation> {
        let n = self.coords.len();
        let mut out = Vec::new();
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
        out
    }

    /// Each constraint row's residual g (the article's (1)), Jacobian A and velocity term b.
    fn constraint_equations(&self) -> Vec<Equation> {
        let mut out = Vec::new();
        for c in &self.constraints {
            let f = &c.force;
            out.push(Equation::new(
                format!("constraint[{f}].residual"),
                self.is_two_link().then_some("(1)"),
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
        out
    }

    /// The (x, y) force of each joint reaction: the article's (24) at the shoulder, (11) after.
    fn reaction_equations(&self) -> Vec<Equation> {
        let mut out = Vec::new();
        for (k, r) in self.joint_reactions.iter().enumerate() {
            let article = match (self.is_two_link(), k) {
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
        out
    }

    /// The two moment terms of each later link's Newton–Euler step, the article's (7) and (14).
    fn moment_equations(&self) -> Vec<Equation> {
        let (a7, a14) = if self.is_two_link() {
            (Some("(7)"), Some("(14)"))
        } else {
            (None, None)
        };
        let mut out = Vec::new();
        for m in &self.link_moments {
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
        out
    }

    /// The kinetic and potential energies and the actuator power.
    fn energy_equations(&self) -> Vec<Equation> {
        [
            ("kinetic_energy", "T", &self.kinetic_energy),
            ("potential_energy", "V", &self.potential_energy),
            ("actuator_power", "P", &self.actuator_power),
        ]
        .into_iter()
        .map(|(name, lhs, rhs)| Equation::new(name, None, lhs, lhs, rhs))
        .collect()
    }
}

/// The reduced forms of a one-degree-of-freedom chain: its dependent angle, torques and
/// statics, and constrained point.
fn reduced_equations(r: &Reduced) -> Vec<Equation> {
    [
        dependent_angle_equations(r),
        torque_equations(r),
        endpoint_equations(r),
    ]
    .into_iter()
    .flatten()
    .collect()
}

/// The dependent angle's cosine and sine (A1), and its derivatives (2)–(4).
fn dependent_angle_equations(r: &Reduced) -> Vec<Equation> {
    let (i, k) = (&r.independent, &r.dependent);
    let (il, kl) = (i.latex(), k.latex());
    let rate = k.dot().expect("coordinate");
    let acceleration = rate.dot().expect("coordinate");
    vec![
        Equation::new(
            "dependent_cos",
            Some("(A1)"),
            format!("cos({k})"),
            format!("\\cos{{{kl}}}"),
            &r.dependent_cos,
        ),
        Equation::new(
            "dependent_sin",
            Some("(A1)"),
            format!("sin({k})"),
            format!("\\sin{{{kl}}}"),
            &r.dependent_sin,
        ),
        Equation::new(
            "ratio",
            Some("(2)"),
            format!("d{k}/d{i}"),
            format!("\\frac{{d{kl}}}{{d{il}}}"),
            &r.ratio,
        ),
        Equation::new("rate", Some("(3)"), rate.to_string(), rate.latex(), &r.rate),
        Equation::new(
            "acceleration",
            Some("(4)"),
            acceleration.to_string(),
            acceleration.latex(),
            &r.acceleration,
        ),
    ]
}

/// The dependent joint's torque (8), the reaction (9), the equation of motion (18) and the
/// statics (19)–(21), with the static torque for a fixed torque ratio.
fn torque_equations(r: &Reduced) -> Vec<Equation> {
    let (t, o) = (&r.torque, &r.other_torque);
    let (tl, ol) = (t.latex(), o.latex());
    let f = &r.reaction_force;
    vec![
        Equation::new(
            "link_torque",
            Some("(8)"),
            o.to_string(),
            &ol,
            &r.link_torque,
        ),
        Equation::new(
            "reaction",
            Some("(9)"),
            f.to_string(),
            f.latex(),
            &r.reaction,
        ),
        Equation::new(
            "eom_torque",
            Some("(18)"),
            t.to_string(),
            &tl,
            &r.eom_torque,
        ),
        Equation::new(
            "static_torque",
            Some("(19)"),
            format!("{t}_eq"),
            format!("{tl}^{{eq}}"),
            &r.static_torque,
        ),
        Equation::new(
            "static_torque_alone",
            Some("(20)"),
            format!("{t}_eq({o} = 0)"),
            format!("{tl}^{{eq}}|_{{{ol}=0}}"),
            &r.static_torque_alone,
        ),
        Equation::new(
            "static_other_alone",
            Some("(21)"),
            format!("{o}_eq({t} = 0)"),
            format!("{ol}^{{eq}}|_{{{tl}=0}}"),
            &r.static_other_alone,
        ),
        Equation::new(
            "static_torque_ratio",
            None,
            format!("{t}_eq({o} = {}*{t})", r.ratio_symbol),
            format!("{tl}^{{eq}}|_{{{ol}={} {tl}}}", r.ratio_symbol.latex()),
            &r.static_torque_ratio,
        ),
    ]
}

/// The constrained point's (x, y) (the article's (25) for y), and the angle and height at
/// full extension.
fn endpoint_equations(r: &Reduced) -> Vec<Equation> {
    let i = &r.independent;
    vec![
        Equation::new("endpoint_x", None, "x_P", "x_{P}", &r.endpoint[0]),
        Equation::new("endpoint_y", Some("(25)"), "y_P", "y_{P}", &r.endpoint[1]),
        Equation::new(
            "end_angle",
            None,
            format!("{i}_end"),
            format!("{}^{{end}}", i.latex()),
            &r.end_angle,
        ),
        Equation::new("end_height", None, "y_P_end", "y_{P}^{end}", &r.end_height),
    ]
}

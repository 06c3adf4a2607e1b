//! The model description: a fixed base and a serial chain of links, with joints, muscles,
//! point masses and holonomic constraints. This is the form the model macro produces.

use crate::expr::Expr;
use crate::symbol::Symbol;

/// The name the base (link 0) goes by in joints, muscles and points.
pub const BASE: &str = "base";

/// A planar chain to derive. Symbols are optional where a description can leave them out by
/// mistake, so that checking can report every omission at once.
#[derive(Debug, Clone, Default)]
pub struct Model {
    pub name: String,
    /// Gravity g (a parameter or a constant, m/s²); gravity acts along −y. `None`: no gravity.
    pub gravity: Option<Expr>,
    pub links: Vec<Link>,
    pub joints: Vec<Joint>,
    pub muscles: Vec<Muscle>,
    pub point_masses: Vec<PointMass>,
    pub constraints: Vec<Constraint>,
    /// The independent coordinate of a one-degree-of-freedom chain (the reduced form's variable).
    pub independent: Option<Symbol>,
    /// Which solution of the constraint the reduced form takes for the dependent angle.
    pub branch: Branch,
}

/// The branch of the dependent angle: the sign of its sine when the constraint fixes its
/// cosine (the article's elbow above the track line is `Positive`), and vice versa.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Branch {
    #[default]
    Positive,
    Negative,
}

/// A rigid link: mass m, length l, centre of mass at l_C along the link from its proximal
/// joint, inertia I about the proximal joint, absolute angle θ from +x. The angle is a
/// coordinate; the other four are expressions in parameters (a parameter, or a constant).
#[derive(Debug, Clone, Default)]
pub struct Link {
    pub name: String,
    pub angle: Option<Symbol>,
    pub mass: Option<Expr>,
    pub length: Option<Expr>,
    pub com: Option<Expr>,
    pub inertia: Option<Expr>,
}

/// A revolute joint from `parent` (a link or the base) to `child`, with net torque τ acting
/// on the child and −τ on the parent (counter-clockwise positive).
#[derive(Debug, Clone)]
pub struct Joint {
    pub name: String,
    pub parent: String,
    pub child: String,
    pub torque: Option<Symbol>,
}

/// A point fixed in a body: `along` the link and `across` it (towards ŵ = k̂ × û) from its
/// proximal joint; on the base, (x, y) in the global frame.
#[derive(Debug, Clone)]
pub struct Point {
    pub body: String,
    pub along: Expr,
    pub across: Expr,
}

/// Where on a body a constraint acts.
#[derive(Debug, Clone)]
pub enum Site {
    /// The proximal joint.
    Start,
    /// The distal end (at the link's length).
    End,
    /// The centre of mass.
    Com,
    /// A point given in the body's frame.
    Local { along: Expr, across: Expr },
}

/// A point of the chain named by body and site.
#[derive(Debug, Clone)]
pub struct PointRef {
    pub body: String,
    pub site: Site,
}

/// A straight line actuator of tension F ≥ 0 between two points on two bodies: it pulls
/// each end towards the other.
#[derive(Debug, Clone)]
pub struct Muscle {
    pub name: String,
    pub from: Point,
    pub to: Point,
    pub tension: Symbol,
}

/// A point mass at the distal end of a link (the article's M, when not folded into link 2).
#[derive(Debug, Clone)]
pub struct PointMass {
    pub name: String,
    pub link: String,
    /// A parameter or a constant.
    pub mass: Expr,
}

/// The locus a constrained point is held on. Each scalar condition has its reaction force.
#[derive(Debug, Clone)]
pub enum Locus {
    /// x = x0: reaction `forces[0]` along +x (the barbell's frictionless vertical track).
    VerticalLine { x: Expr },
    /// y = y0: reaction along +y.
    HorizontalLine { y: Expr },
    /// nx·x + ny·y = c: reaction `forces[0]`·(nx, ny).
    Line { nx: Expr, ny: Expr, c: Expr },
    /// (x, y) = (x0, y0): reactions along +x and +y.
    Fixed { x: Expr, y: Expr },
}

/// A holonomic constraint on a point of the chain, with one reaction force symbol per
/// scalar condition (the Lagrange multipliers, as forces).
#[derive(Debug, Clone)]
pub struct Constraint {
    pub name: String,
    pub point: PointRef,
    pub locus: Locus,
    pub forces: Vec<Symbol>,
}

impl Locus {
    /// How many scalar conditions the locus imposes.
    pub fn rank(&self) -> usize {
        match self {
            Locus::Fixed { .. } => 2,
            _ => 1,
        }
    }
}

impl Model {
    /// The points whose kinematics a derivation records, in its order: each link's start,
    /// centre of mass and end, each muscle's two ends, each constraint's point. Known before
    /// deriving, so that code generated after a mistake still has the right sizes.
    pub fn point_names(&self) -> Vec<String> {
        let links = self
            .links
            .iter()
            .flat_map(|l| ["start", "com", "end"].map(|s| format!("{}.{s}", l.name)));
        let muscles = self
            .muscles
            .iter()
            .flat_map(|m| ["from", "to"].map(|s| format!("{}.{s}", m.name)));
        let constraints = self.constraints.iter().map(|c| format!("{}.point", c.name));
        links.chain(muscles).chain(constraints).collect()
    }
}

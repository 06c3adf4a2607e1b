//! The derivation from first principles: kinematics of every point, Newton–Euler moment
//! balances of each distal subchain (the article's method), constraint rows, joint
//! reactions, energies, and an independent Lagrangian form to cross-check them.

use std::collections::BTreeMap;

use super::check::{BodyPoint, Chain};
use super::error::{ModelError, Place};
use super::model::Locus;
use super::vector::{Frame, Vec2, unit};
use crate::canon::{half, rat};
use crate::error::{Error, Result};
use crate::expr::Expr;
use crate::symbol::Symbol;

/// Position, velocity and acceleration of a point, in global (x, y) components.
#[derive(Debug, Clone)]
pub struct PointKinematics {
    pub name: String,
    pub position: [Expr; 2],
    pub velocity: [Expr; 2],
    pub acceleration: [Expr; 2],
}

/// One scalar holonomic condition g(q) = 0 and its reaction force λ (a multiplier with the
/// units of force): the generalised force is λ ∂g/∂q, and A q̈ = velocity_term.
#[derive(Debug, Clone)]
pub struct ConstraintRow {
    pub constraint: String,
    pub force: Symbol,
    /// g(q), zero on the constraint.
    pub residual: Expr,
    /// ∂g/∂θ_i: the row of the constraint Jacobian A.
    pub jacobian: Vec<Expr>,
    /// −Ȧ q̇, the right side of the acceleration-level constraint A q̈ = −Ȧ q̇.
    pub velocity_term: Expr,
}

/// The force on link `link` from its parent body through joint `joint` (Φ_{i,i−1}).
#[derive(Debug, Clone)]
pub struct JointReaction {
    pub joint: String,
    pub link: String,
    pub parent: String,
    pub force: [Expr; 2],
}

/// Everything derived for a chain. The equations of motion are
/// `M(q) q̈ = passive + actuation + Σ_c λ_c A_cᵀ` with `A q̈ = −Ȧ q̇` for each constraint row.
#[derive(Debug, Clone)]
pub struct Derivation {
    pub name: String,
    /// The link angles θ_i, in chain order.
    pub coords: Vec<Symbol>,
    pub link_names: Vec<String>,
    pub points: Vec<PointKinematics>,
    /// M(q), symmetric positive definite.
    pub mass_matrix: Vec<Vec<Expr>>,
    /// Gravity and velocity (Coriolis, centripetal) generalised forces.
    pub passive: Vec<Expr>,
    /// Generalised forces of the joint torques and muscle tensions.
    pub actuation: Vec<Expr>,
    pub constraints: Vec<ConstraintRow>,
    pub joint_reactions: Vec<JointReaction>,
    /// Relative joint angles φ_i = θ_i − θ_{i−1} (θ_0 = 0): the angles the joint torques work through.
    pub joint_angles: Vec<Expr>,
    pub kinetic_energy: Expr,
    pub potential_energy: Expr,
    /// Power of the joint torques and muscle tensions: Σ actuation_i θ̇_i.
    pub actuator_power: Expr,
    /// Each muscle's length, by name.
    pub muscle_lengths: Vec<(String, Expr)>,
    /// For each link after the first: (J_k C_k × m_k a(J_k))·k̂ (the article's (7) for link 2)
    /// and (J_{k−1} J_k × m_k a(C_k))·k̂ (its (14)), the terms its Newton–Euler steps name.
    pub link_moments: Vec<LinkMoments>,
    /// The reduced forms, for a one-degree-of-freedom chain with an `independent` coordinate.
    pub reduced: Option<super::reduced::Reduced>,
    /// Σ (∂/∂q̈ rows of the Newton–Euler balances), kept to cross-check: the residual
    /// M q̈ − passive − actuation − (constraint forces' generalised forces, from Newton–Euler).
    pub(crate) newton_euler_residual: Vec<Expr>,
    pub(crate) torques: Vec<Option<Symbol>>,
    pub(crate) tensions: Vec<Symbol>,
}

/// Two moment terms of link k's Newton–Euler step.
#[derive(Debug, Clone)]
pub struct LinkMoments {
    pub link: String,
    /// (J_k C_k × m_k a(J_k))·k̂: the moment of the proximal joint's acceleration.
    pub proximal: Expr,
    /// (J_{k−1} J_k × m_k a(C_k))·k̂: the moment about the parent's joint.
    pub about_parent: Expr,
}

/// Moment balance parts of one distal subchain about its proximal joint.
struct Balance {
    inertial: Expr,
    gravity: Expr,
    actuation: Expr,
    constraint: Expr,
}

/// A mass point of the chain: a link's centre of mass or a point mass, on body `body`.
struct Particle {
    body: usize,
    mass: Expr,
    pos: Vec2,
    vel: Vec2,
    acc: Vec2,
}

/// A force applied at a point of body `body`: a muscle's pull on one end, or a constraint force.
struct EndForce {
    body: usize,
    pos: Vec2,
    force: Vec2,
}

/// A point's velocity and acceleration.
type Motion = (Vec2, Vec2);

/// A muscle's length, by name.
type NamedLength = (String, Expr);

/// One scalar constraint condition before its Jacobian: (constraint, reaction force, g(q)).
type Condition = (String, Symbol, Expr);

/// A step's result: an engine error comes back under the element the step was working on.
type Located<T> = std::result::Result<T, ModelError>;

/// Puts an engine error under `place`, so the macro can point at that element's tokens.
fn at(place: Place) -> impl FnOnce(Error) -> ModelError {
    move |e| ModelError::new(place, e.to_string())
}

/// What every step reads: the chain, its rotating frame, the joints J_1 … J_{N+1} (J_{N+1}
/// is the last link's end), the centres of mass, gravity, and the rate and acceleration symbols.
struct Setup<'a> {
    chain: &'a Chain,
    frame: Frame,
    /// The gravity parameter g (0 without gravity) and its force per unit mass, −g ĵ.
    g: Expr,
    gravity: Vec2,
    joints: Vec<Vec2>,
    coms: Vec<Vec2>,
    rates: Vec<Symbol>,
    accels: Vec<Symbol>,
    /// θ̈_i ↦ 0, to split off the velocity terms.
    zero_accels: BTreeMap<Symbol, Expr>,
    /// I − m l_C²: each link's inertia about its centre of mass.
    about_com: Vec<Expr>,
}

impl<'a> Setup<'a> {
    /// The positions and symbols of a checked chain that the steps share.
    fn new(chain: &'a Chain) -> Setup<'a> {
        let frame = Frame {
            angles: chain.links.iter().map(|l| l.angle.clone()).collect(),
        };
        let g = chain.gravity.clone().unwrap_or_else(|| Expr::int(0));
        let gravity = Vec2::global(Expr::int(0), -&g);
        let mut joints = vec![Vec2::default()];
        for (i, l) in chain.links.iter().enumerate() {
            let next = joints[i].plus(&Vec2::along(unit(i, false), l.length.clone()));
            joints.push(next);
        }
        let coms = chain
            .links
            .iter()
            .enumerate()
            .map(|(i, l)| joints[i].plus(&Vec2::along(unit(i, false), l.com.clone())))
            .collect();
        let rates: Vec<Symbol> = frame
            .angles
            .iter()
            .map(|a| a.dot().expect("coordinate"))
            .collect();
        let accels: Vec<Symbol> = rates.iter().map(|a| a.dot().expect("coordinate")).collect();
        let zero_accels = accels.iter().map(|a| (a.clone(), Expr::int(0))).collect();
        let about_com = chain
            .links
            .iter()
            .map(|l| &l.inertia - &l.mass * l.com.pow_rational_unchecked(&rat(2)))
            .collect();
        Setup {
            chain,
            frame,
            g,
            gravity,
            joints,
            coms,
            rates,
            accels,
            zero_accels,
            about_com,
        }
    }

    /// The position of a point fixed in a body (on the base, its global coordinates).
    fn position(&self, p: &BodyPoint) -> Vec2 {
        if p.body == 0 {
            Vec2::global(p.along.clone(), p.across.clone())
        } else {
            let i = p.body - 1;
            self.joints[i]
                .plus(&Vec2::along(unit(i, false), p.along.clone()))
                .plus(&Vec2::along(unit(i, true), p.across.clone()))
        }
    }

    /// Records a point's kinematics in `points`; returns its velocity and acceleration for reuse.
    fn record(&self, points: &mut Vec<PointKinematics>, name: String, v: &Vec2) -> Result<Motion> {
        let velocity = self.frame.time_derivative(v)?;
        let acceleration = self.frame.time_derivative(&velocity)?;
        points.push(PointKinematics {
            name,
            position: self.frame.components(v),
            velocity: self.frame.components(&velocity),
            acceleration: self.frame.components(&acceleration),
        });
        Ok((velocity, acceleration))
    }
}

/// The forces the balances and reactions sum: the particles' inertia and weight, the
/// muscles' end forces and the constraint forces.
struct Loads {
    particles: Vec<Particle>,
    muscle_forces: Vec<[EndForce; 2]>,
    constraint_forces: Vec<EndForce>,
}

impl Loads {
    /// The muscle ends on links j..N whose other end is outside them: outside forces there.
    fn crossing(&self, j: usize) -> impl Iterator<Item = &EndForce> {
        self.muscle_forces.iter().flat_map(move |[a, b]| {
            [(a, b), (b, a)]
                .into_iter()
                .filter(move |(end, other)| end.body > j && other.body <= j)
                .map(|(end, _)| end)
        })
    }
}

/// The Newton–Euler rows: M(q), the passive and actuation forces, and the residuals as balanced.
struct NewtonEuler {
    mass_matrix: Vec<Vec<Expr>>,
    passive: Vec<Expr>,
    actuation: Vec<Expr>,
    residual: Vec<Expr>,
}

/// Derives a checked chain step by step: kinematics, particles, muscles, constraints,
/// Newton–Euler balances, constraint rows, reactions, energies and link moments.
pub(crate) fn derive_chain(chain: &Chain) -> Located<Derivation> {
    let s = Setup::new(chain);
    let mut points = Vec::new();
    let motion = link_kinematics(&s, &mut points)?;
    let particles = particles(&s, &motion);
    let (muscle_forces, muscle_lengths) = muscles(&s, &mut points)?;
    let (constraint_forces, conditions) = constraint_loads(&s, &mut points)?;
    let loads = Loads {
        particles,
        muscle_forces,
        constraint_forces,
    };
    let eom = newton_euler(&s, &loads)?;
    let constraints = constraint_rows(&s, conditions)?;
    let joint_reactions = joint_reactions(&s, &loads);
    let kinetic_energy = kinetic_energy(&s, &loads.particles);
    let potential_energy = potential_energy(&s, &loads.particles);
    let actuator_power = actuator_power(&s, &eom.actuation);
    let joint_angles = joint_angles(&s);
    let link_moments = link_moments(&s, &motion);
    Ok(Derivation {
        name: chain.name.clone(),
        coords: s.frame.angles.clone(),
        link_names: chain.links.iter().map(|l| l.name.clone()).collect(),
        points,
        mass_matrix: eom.mass_matrix,
        passive: eom.passive,
        actuation: eom.actuation,
        constraints,
        joint_reactions,
        joint_angles,
        kinetic_energy,
        potential_energy,
        actuator_power,
        muscle_lengths,
        link_moments,
        reduced: None,
        newton_euler_residual: eom.residual,
        torques: chain.torques.clone(),
        tensions: chain.muscles.iter().map(|m| m.tension.clone()).collect(),
    })
}

/// Each link's start, centre of mass and end, recorded in chain order; returns the motion of
/// each centre of mass and each end.
fn link_kinematics(s: &Setup, points: &mut Vec<PointKinematics>) -> Located<Vec<(Motion, Motion)>> {
    let link_points = |i: usize, name: &str, points: &mut Vec<PointKinematics>| -> Result<_> {
        s.record(points, format!("{name}.start"), &s.joints[i])?;
        let com = s.record(points, format!("{name}.com"), &s.coms[i])?;
        let end = s.record(points, format!("{name}.end"), &s.joints[i + 1])?;
        Ok((com, end))
    };
    let mut motion = Vec::with_capacity(s.chain.links.len());
    for (i, l) in s.chain.links.iter().enumerate() {
        motion.push(link_points(i, &l.name, points).map_err(at(Place::Link {
            name: l.name.clone(),
            field: None,
        }))?);
    }
    Ok(motion)
}

/// The chain's mass points: each link's centre of mass, then each point mass at its link's end.
fn particles(s: &Setup, motion: &[(Motion, Motion)]) -> Vec<Particle> {
    let mut particles = Vec::new();
    for (i, ((c, l), ((v, a), _))) in s.coms.iter().zip(&s.chain.links).zip(motion).enumerate() {
        particles.push(Particle {
            body: i + 1,
            mass: l.mass.clone(),
            pos: c.clone(),
            vel: v.clone(),
            acc: a.clone(),
        });
    }
    for (_, body, m) in &s.chain.point_masses {
        let (_, (v, a)) = motion[*body - 1].clone();
        particles.push(Particle {
            body: *body,
            mass: m.clone(),
            pos: s.joints[*body].clone(),
            vel: v,
            acc: a,
        });
    }
    particles
}

/// Each muscle's end forces and length, its end points recorded; an engine error is the muscle's.
fn muscles(
    s: &Setup,
    points: &mut Vec<PointKinematics>,
) -> Located<(Vec<[EndForce; 2]>, Vec<NamedLength>)> {
    let mut forces = Vec::new();
    let mut lengths = Vec::new();
    for m in &s.chain.muscles {
        let place = |field| {
            at(Place::Muscle {
                name: m.name.clone(),
                field,
            })
        };
        let (a, b) = (s.position(&m.from), s.position(&m.to));
        s.record(points, format!("{}.from", m.name), &a)
            .map_err(place(Some("from")))?;
        s.record(points, format!("{}.to", m.name), &b)
            .map_err(place(Some("to")))?;
        // Each end is pulled towards the other.
        let d = b.minus(&a);
        let length = s.frame.dot(&d, &d).sqrt().map_err(place(None))?;
        if length.is_zero() {
            return Err(ModelError::new(
                Place::Muscle {
                    name: m.name.clone(),
                    field: None,
                },
                format!(
                    "the two ends of muscle `{}` are one point in every posture: it has no \
                     direction to pull in; attach its ends apart",
                    m.name
                ),
            ));
        }
        let f = Expr::symbol(&m.tension).div(&length).map_err(place(None))?;
        forces.push([
            EndForce {
                body: m.from.body,
                pos: a,
                force: d.scale(&f),
            },
            EndForce {
                body: m.to.body,
                pos: b,
                force: d.scale(&-f),
            },
        ]);
        lengths.push((m.name.clone(), length));
    }
    Ok((forces, lengths))
}

/// Each constraint's scalar conditions with their force vectors, its point recorded.
fn constraint_loads(
    s: &Setup,
    points: &mut Vec<PointKinematics>,
) -> Located<(Vec<EndForce>, Vec<Condition>)> {
    let mut forces = Vec::new();
    let mut conditions = Vec::new();
    for c in &s.chain.constraints {
        let p = s.position(&c.point);
        s.record(points, format!("{}.point", c.name), &p)
            .map_err(at(Place::Constraint {
                name: c.name.clone(),
                field: Some("point"),
            }))?;
        let [px, py] = s.frame.components(&p);
        for (residual, dir, k) in locus_rows(&c.locus, &px, &py) {
            forces.push(EndForce {
                body: c.point.body,
                pos: p.clone(),
                force: dir.scale(&Expr::symbol(&c.forces[k])),
            });
            conditions.push((c.name.clone(), c.forces[k].clone(), residual));
        }
    }
    Ok((forces, conditions))
}

/// The conditions a locus puts on the point (px, py): residual g, the direction of its
/// reaction force, and that force's index among the constraint's forces.
fn locus_rows(locus: &Locus, px: &Expr, py: &Expr) -> Vec<(Expr, Vec2, usize)> {
    match locus {
        Locus::VerticalLine { x } => {
            vec![(px - x, Vec2::global(Expr::int(1), Expr::int(0)), 0)]
        }
        Locus::HorizontalLine { y } => {
            vec![(py - y, Vec2::global(Expr::int(0), Expr::int(1)), 0)]
        }
        Locus::Line { nx, ny, c: offset } => {
            vec![(
                nx * px + ny * py - offset,
                Vec2::global(nx.clone(), ny.clone()),
                0,
            )]
        }
        Locus::Fixed { x, y } => vec![
            (px - x, Vec2::global(Expr::int(1), Expr::int(0)), 0),
            (py - y, Vec2::global(Expr::int(0), Expr::int(1)), 1),
        ],
    }
}

/// Newton–Euler: the moment balance about J_j of links j..N, by part.
fn balance(s: &Setup, loads: &Loads, j: usize) -> Balance {
    let inside = |body: usize| body > j;
    let mut inertial = Vec::new();
    let mut grav = Vec::new();
    for p in loads.particles.iter().filter(|p| inside(p.body)) {
        let r = p.pos.minus(&s.joints[j]);
        inertial.push(s.frame.cross(&r, &p.acc.scale(&p.mass)));
        grav.push(s.frame.cross(&r, &s.gravity.scale(&p.mass)));
    }
    for k in j..s.chain.links.len() {
        inertial.push(&s.about_com[k] * Expr::symbol(&s.accels[k]));
    }
    let mut act: Vec<Expr> = s.chain.torques[j].iter().map(Expr::symbol).collect();
    act.extend(
        loads
            .crossing(j)
            .map(|end| s.frame.cross(&end.pos.minus(&s.joints[j]), &end.force)),
    );
    let cons = loads
        .constraint_forces
        .iter()
        .filter(|f| inside(f.body))
        .map(|f| s.frame.cross(&f.pos.minus(&s.joints[j]), &f.force));
    Balance {
        inertial: Expr::sum(inertial),
        gravity: Expr::sum(grav),
        actuation: Expr::sum(act),
        constraint: Expr::sum(cons),
    }
}

/// The equations of motion: row i is the balance about J_i less the one about J_{i+1}, split
/// into M(q) q̈, passive and actuation terms. No single element is at fault in a row.
fn newton_euler(s: &Setup, loads: &Loads) -> Located<NewtonEuler> {
    let n = s.chain.links.len();
    let subs: Vec<Balance> = (0..n).map(|j| balance(s, loads, j)).collect();
    let row = |i: usize, part: fn(&Balance) -> &Expr| -> Expr {
        match subs.get(i + 1) {
            Some(next) => part(&subs[i]) - part(next),
            None => part(&subs[i]).clone(),
        }
    };
    let mut eom = NewtonEuler {
        mass_matrix: Vec::new(),
        passive: Vec::new(),
        actuation: Vec::new(),
        residual: Vec::new(),
    };
    for i in 0..n {
        let inertial = row(i, |b| &b.inertial);
        eom.mass_matrix
            .push(s.accels.iter().map(|a| inertial.diff(a)).collect());
        let p = row(i, |b| &b.gravity) - inertial.subs(&s.zero_accels).map_err(at(Place::Model))?;
        let a = row(i, |b| &b.actuation);
        eom.residual
            .push(&inertial - row(i, |b| &b.gravity) - &a - row(i, |b| &b.constraint));
        eom.passive.push(p);
        eom.actuation.push(a);
    }
    Ok(eom)
}

/// Each condition's Jacobian row A and velocity term −Ȧ q̇ (from A q̈ = −Ȧ q̇).
fn constraint_rows(s: &Setup, conditions: Vec<Condition>) -> Located<Vec<ConstraintRow>> {
    conditions
        .into_iter()
        .map(|(name, force, residual)| {
            let jacobian: Vec<Expr> = s.frame.angles.iter().map(|a| residual.diff(a)).collect();
            let rate = Expr::sum(
                jacobian
                    .iter()
                    .zip(&s.rates)
                    .map(|(j, r)| j * Expr::symbol(r)),
            );
            let velocity_term = -rate
                .time_derivative()
                .and_then(|r| r.subs(&s.zero_accels))
                .map_err(at(Place::Constraint {
                    name: name.clone(),
                    field: None,
                }))?;
            Ok(ConstraintRow {
                constraint: name,
                force,
                residual,
                jacobian,
                velocity_term,
            })
        })
        .collect()
}

/// Φ on link j from its parent: the distal subchain's Σ m(a − g) less the outside forces on it.
fn joint_reactions(s: &Setup, loads: &Loads) -> Vec<JointReaction> {
    let links = &s.chain.links;
    let mut reactions = Vec::new();
    for j in 0..links.len() {
        let inside = |body: usize| body > j;
        let mut total = Vec2::default();
        for p in loads.particles.iter().filter(|p| inside(p.body)) {
            total = total.plus(&p.acc.minus(&s.gravity).scale(&p.mass));
        }
        for end in loads.crossing(j) {
            total = total.minus(&end.force);
        }
        for f in loads.constraint_forces.iter().filter(|f| inside(f.body)) {
            total = total.minus(&f.force);
        }
        reactions.push(JointReaction {
            joint: s.chain.joint_names[j].clone(),
            link: links[j].name.clone(),
            parent: if j == 0 {
                super::model::BASE.to_string()
            } else {
                links[j - 1].name.clone()
            },
            force: s.frame.components(&total),
        });
    }
    reactions
}

/// T: the particles' ½ m v² and the links' ½ (I − m l_C²) θ̇².
fn kinetic_energy(s: &Setup, particles: &[Particle]) -> Expr {
    Expr::sum(
        particles
            .iter()
            .map(|p| Expr::num(half(1)) * &p.mass * s.frame.dot(&p.vel, &p.vel))
            .chain(s.about_com.iter().zip(&s.rates).map(|(i, r)| {
                Expr::num(half(1)) * i * Expr::symbol(r).pow_rational_unchecked(&rat(2))
            })),
    )
}

/// V: Σ m g y over the particles.
fn potential_energy(s: &Setup, particles: &[Particle]) -> Expr {
    Expr::sum(
        particles
            .iter()
            .map(|p| &p.mass * &s.g * s.frame.components(&p.pos)[1].clone()),
    )
}

/// The power of the joint torques and muscle tensions: Σ actuation_i θ̇_i.
fn actuator_power(s: &Setup, actuation: &[Expr]) -> Expr {
    Expr::sum(
        actuation
            .iter()
            .zip(&s.rates)
            .map(|(a, r)| a * Expr::symbol(r)),
    )
}

/// The relative joint angles φ_i = θ_i − θ_{i−1} (θ_0 = 0).
fn joint_angles(s: &Setup) -> Vec<Expr> {
    let angles = &s.frame.angles;
    (0..angles.len())
        .map(|i| {
            let here = Expr::symbol(&angles[i]);
            if i == 0 {
                here
            } else {
                here - Expr::symbol(&angles[i - 1])
            }
        })
        .collect()
}

/// The two moment terms the article names in each later link's Newton–Euler step, from the
/// links' `motion` (each centre of mass's and end's, as `link_kinematics` returns them: the
/// end of link k − 1 is joint k).
fn link_moments(s: &Setup, motion: &[(Motion, Motion)]) -> Vec<LinkMoments> {
    (1..s.chain.links.len())
        .map(|k| {
            let l = &s.chain.links[k];
            let (joint, com) = (&s.joints[k], &s.coms[k]);
            let (joint_acceleration, com_acceleration) = (&motion[k - 1].1.1, &motion[k].0.1);
            LinkMoments {
                link: l.name.clone(),
                proximal: s
                    .frame
                    .cross(&com.minus(joint), &joint_acceleration.scale(&l.mass)),
                about_parent: s.frame.cross(
                    &joint.minus(&s.joints[k - 1]),
                    &com_acceleration.scale(&l.mass),
                ),
            }
        })
        .collect()
}

impl Derivation {
    /// The joint torque symbols, in joint order (joints without one are skipped).
    pub fn joint_torques(&self) -> impl Iterator<Item = &Symbol> {
        self.torques.iter().flatten()
    }

    /// θ̇_i and θ̈_i.
    pub fn rates(&self) -> Vec<Symbol> {
        self.coords
            .iter()
            .map(|c| c.dot().expect("coordinate"))
            .collect()
    }

    pub fn accelerations(&self) -> Vec<Symbol> {
        self.coords
            .iter()
            .map(|c| c.dot().and_then(|s| s.dot()).expect("coordinate"))
            .collect()
    }

    /// The residuals of the assembled equations, `M q̈ − passive − actuation − Σ λ Aᵀ`, zero on motions.
    pub fn residuals(&self) -> Vec<Expr> {
        self.unconstrained_residuals()
            .into_iter()
            .enumerate()
            .map(|(i, r)| {
                r - Expr::sum(
                    self.constraints
                        .iter()
                        .map(|c| Expr::symbol(&c.force) * &c.jacobian[i]),
                )
            })
            .collect()
    }

    /// `M q̈ − passive − actuation`: the residuals without the constraint forces, which any
    /// motion along the constraints (δq with A δq = 0) does not see.
    pub fn unconstrained_residuals(&self) -> Vec<Expr> {
        let accels = self.accelerations();
        (0..self.coords.len())
            .map(|i| {
                let inertia = Expr::sum(
                    self.mass_matrix[i]
                        .iter()
                        .zip(&accels)
                        .map(|(m, a)| m * Expr::symbol(a)),
                );
                inertia - &self.passive[i] - &self.actuation[i]
            })
            .collect()
    }

    /// The residuals as the Newton–Euler balances gave them, constraint forces applied at
    /// their points (before splitting into M, passive and actuation terms).
    pub fn newton_euler_residuals(&self) -> &[Expr] {
        &self.newton_euler_residual
    }

    /// The Lagrangian form, derived independently of Newton–Euler:
    /// d/dt ∂T/∂θ̇ − ∂T/∂θ + ∂V/∂θ − Q − Σ λ ∂g/∂θ, with Q_i = τ_i − τ_{i+1} from the joint
    /// torques and −F ∂ℓ/∂θ_i from each muscle of tension F and length ℓ (virtual work).
    pub fn lagrange_residuals(&self) -> Result<Vec<Expr>> {
        let rates = self.rates();
        let mut out = Vec::with_capacity(rates.len());
        for (i, rate) in rates.iter().enumerate() {
            let momentum = self.kinetic_energy.diff(rate);
            let torque = |k: usize| {
                self.torques
                    .get(k)
                    .cloned()
                    .flatten()
                    .map_or_else(|| Expr::int(0), |t| Expr::symbol(&t))
            };
            let mut q = vec![torque(i) - torque(i + 1)];
            for ((_, length), f) in self.muscle_lengths.iter().zip(&self.tensions) {
                q.push(-(Expr::symbol(f) * length.diff(&self.coords[i])));
            }
            let reactions = Expr::sum(
                self.constraints
                    .iter()
                    .map(|c| Expr::symbol(&c.force) * &c.jacobian[i]),
            );
            out.push(
                momentum.time_derivative()? - self.kinetic_energy.diff(&self.coords[i])
                    + self.potential_energy.diff(&self.coords[i])
                    - Expr::sum(q)
                    - reactions,
            );
        }
        Ok(out)
    }
}

//! The derivation from first principles: kinematics of every point, Newton–Euler moment
//! balances of each distal subchain (the article's method), constraint rows, joint
//! reactions, energies, and an independent Lagrangian form to cross-check them.

use super::check::{BodyPoint, Chain};
use super::model::Locus;
use super::vector::{Frame, Vec2, unit};
use crate::canon::{half, rat};
use crate::error::Result;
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

pub(crate) fn derive_chain(chain: &Chain) -> Result<Derivation> {
    let n = chain.links.len();
    let frame = Frame {
        angles: chain.links.iter().map(|l| l.angle.clone()).collect(),
    };
    let sym = |s: &Symbol| Expr::symbol(s);
    let g = chain.gravity.as_ref().map_or_else(|| Expr::int(0), sym);
    let gravity = Vec2::global(Expr::int(0), -&g);

    // Joints J_1 … J_{N+1} (J_{N+1} is the last link's end).
    let mut joints = vec![Vec2::default()];
    for (i, l) in chain.links.iter().enumerate() {
        let next = joints[i].plus(&Vec2::along(unit(i, false), sym(&l.length)));
        joints.push(next);
    }
    let at = |p: &BodyPoint| -> Vec2 {
        if p.body == 0 {
            Vec2::global(p.along.clone(), p.across.clone())
        } else {
            let i = p.body - 1;
            joints[i]
                .plus(&Vec2::along(unit(i, false), p.along.clone()))
                .plus(&Vec2::along(unit(i, true), p.across.clone()))
        }
    };
    let coms: Vec<Vec2> = (0..n)
        .map(|i| joints[i].plus(&Vec2::along(unit(i, false), sym(&chain.links[i].com))))
        .collect();
    let vel = |v: &Vec2| frame.time_derivative(v);
    let acc = |v: &Vec2| frame.time_derivative(&frame.time_derivative(v)?);

    // Records a point's kinematics and returns its velocity and acceleration for reuse.
    let mut points = Vec::new();
    let mut record = |name: String, v: &Vec2| -> Result<(Vec2, Vec2)> {
        let (velocity, acceleration) = (vel(v)?, acc(v)?);
        points.push(PointKinematics {
            name,
            position: frame.components(v),
            velocity: frame.components(&velocity),
            acceleration: frame.components(&acceleration),
        });
        Ok((velocity, acceleration))
    };
    let mut com_motion = Vec::with_capacity(n);
    let mut end_motion = Vec::with_capacity(n);
    for (i, l) in chain.links.iter().enumerate() {
        record(format!("{}.start", l.name), &joints[i])?;
        com_motion.push(record(format!("{}.com", l.name), &coms[i])?);
        end_motion.push(record(format!("{}.end", l.name), &joints[i + 1])?);
    }

    // Particles: (mass, position, acceleration) of each centre of mass and point mass.
    struct Particle {
        body: usize,
        mass: Expr,
        pos: Vec2,
        vel: Vec2,
        acc: Vec2,
    }
    let mut particles = Vec::new();
    for (i, ((c, l), (v, a))) in coms.iter().zip(&chain.links).zip(&com_motion).enumerate() {
        particles.push(Particle {
            body: i + 1,
            mass: sym(&l.mass),
            pos: c.clone(),
            vel: v.clone(),
            acc: a.clone(),
        });
    }
    for (_, body, m) in &chain.point_masses {
        let (v, a) = end_motion[*body - 1].clone();
        particles.push(Particle {
            body: *body,
            mass: sym(m),
            pos: joints[*body].clone(),
            vel: v,
            acc: a,
        });
    }

    // Muscle end forces: each end is pulled towards the other.
    struct EndForce {
        body: usize,
        pos: Vec2,
        force: Vec2,
    }
    let mut muscle_forces = Vec::new();
    let mut muscle_lengths = Vec::new();
    for m in &chain.muscles {
        let (a, b) = (at(&m.from), at(&m.to));
        record(format!("{}.from", m.name), &a)?;
        record(format!("{}.to", m.name), &b)?;
        let d = b.minus(&a);
        let length = frame.dot(&d, &d).sqrt()?;
        let f = sym(&m.tension).div(&length)?;
        muscle_forces.push([
            EndForce {
                body: m.from.body,
                pos: a.clone(),
                force: d.scale(&f),
            },
            EndForce {
                body: m.to.body,
                pos: b.clone(),
                force: d.scale(&-f),
            },
        ]);
        muscle_lengths.push((m.name.clone(), length));
    }

    // Constraint conditions with their force vectors.
    let mut constraint_forces = Vec::new();
    let mut conditions = Vec::new();
    for c in &chain.constraints {
        let p = at(&c.point);
        record(format!("{}.point", c.name), &p)?;
        let [px, py] = frame.components(&p);
        let lam = |k: usize| sym(&c.forces[k]);
        let rows: Vec<(Expr, Vec2, usize)> = match &c.locus {
            Locus::VerticalLine { x } => {
                vec![(&px - x, Vec2::global(Expr::int(1), Expr::int(0)), 0)]
            }
            Locus::HorizontalLine { y } => {
                vec![(&py - y, Vec2::global(Expr::int(0), Expr::int(1)), 0)]
            }
            Locus::Line { nx, ny, c: offset } => {
                vec![(
                    nx * &px + ny * &py - offset,
                    Vec2::global(nx.clone(), ny.clone()),
                    0,
                )]
            }
            Locus::Fixed { x, y } => vec![
                (&px - x, Vec2::global(Expr::int(1), Expr::int(0)), 0),
                (&py - y, Vec2::global(Expr::int(0), Expr::int(1)), 1),
            ],
        };
        for (residual, dir, k) in rows {
            constraint_forces.push(EndForce {
                body: c.point.body,
                pos: p.clone(),
                force: dir.scale(&lam(k)),
            });
            conditions.push((c.name.clone(), c.forces[k].clone(), residual));
        }
    }

    // The muscle ends on links j..N whose other end is outside them: outside forces there.
    let crossing = |j: usize| {
        muscle_forces.iter().flat_map(move |[a, b]| {
            [(a, b), (b, a)]
                .into_iter()
                .filter(move |(end, other)| end.body > j && other.body <= j)
                .map(|(end, _)| end)
        })
    };
    let rates: Vec<Symbol> = frame
        .angles
        .iter()
        .map(|a| a.dot().expect("coordinate"))
        .collect();
    let accels: Vec<Symbol> = rates.iter().map(|a| a.dot().expect("coordinate")).collect();
    // I − m l_C²: each link's inertia about its centre of mass.
    let about_com: Vec<Expr> = chain
        .links
        .iter()
        .map(|l| sym(&l.inertia) - sym(&l.mass) * sym(&l.com).pow_rational_unchecked(&rat(2)))
        .collect();

    // Newton–Euler: the moment balance about J_j of links j..N, for each j.
    let balance = |j: usize| -> Balance {
        let inside = |body: usize| body > j;
        let mut inertial = Vec::new();
        let mut grav = Vec::new();
        for p in particles.iter().filter(|p| inside(p.body)) {
            let r = p.pos.minus(&joints[j]);
            inertial.push(frame.cross(&r, &p.acc.scale(&p.mass)));
            grav.push(frame.cross(&r, &gravity.scale(&p.mass)));
        }
        for k in j..n {
            inertial.push(&about_com[k] * Expr::symbol(&accels[k]));
        }
        let mut act: Vec<Expr> = chain.torques[j].iter().map(sym).collect();
        act.extend(crossing(j).map(|end| frame.cross(&end.pos.minus(&joints[j]), &end.force)));
        let cons = constraint_forces
            .iter()
            .filter(|f| inside(f.body))
            .map(|f| frame.cross(&f.pos.minus(&joints[j]), &f.force));
        Balance {
            inertial: Expr::sum(inertial),
            gravity: Expr::sum(grav),
            actuation: Expr::sum(act),
            constraint: Expr::sum(cons),
        }
    };
    let subs: Vec<Balance> = (0..n).map(balance).collect();
    let row = |i: usize, part: fn(&Balance) -> &Expr| -> Expr {
        match subs.get(i + 1) {
            Some(next) => part(&subs[i]) - part(next),
            None => part(&subs[i]).clone(),
        }
    };
    let zero_accels: std::collections::BTreeMap<Symbol, Expr> =
        accels.iter().map(|a| (a.clone(), Expr::int(0))).collect();
    let mut mass_matrix = Vec::new();
    let mut passive = Vec::new();
    let mut actuation = Vec::new();
    let mut newton_euler_residual = Vec::new();
    for i in 0..n {
        let inertial = row(i, |b| &b.inertial);
        mass_matrix.push(accels.iter().map(|a| inertial.diff(a)).collect::<Vec<_>>());
        let p = row(i, |b| &b.gravity) - inertial.subs(&zero_accels)?;
        let a = row(i, |b| &b.actuation);
        newton_euler_residual
            .push(&inertial - row(i, |b| &b.gravity) - &a - row(i, |b| &b.constraint));
        passive.push(p);
        actuation.push(a);
    }

    let constraints = conditions
        .into_iter()
        .map(|(name, force, residual)| {
            let jacobian: Vec<Expr> = frame.angles.iter().map(|a| residual.diff(a)).collect();
            let rate = Expr::sum(
                jacobian
                    .iter()
                    .zip(&rates)
                    .map(|(j, r)| j * Expr::symbol(r)),
            );
            let velocity_term = -rate.time_derivative()?.subs(&zero_accels)?;
            Ok(ConstraintRow {
                constraint: name,
                force,
                residual,
                jacobian,
                velocity_term,
            })
        })
        .collect::<Result<Vec<_>>>()?;

    // Φ on link j from its parent: the distal subchain's Σ m(a − g) less the outside forces on it.
    let mut joint_reactions = Vec::new();
    for j in 0..n {
        let inside = |body: usize| body > j;
        let mut total = Vec2::default();
        for p in particles.iter().filter(|p| inside(p.body)) {
            total = total.plus(&p.acc.minus(&gravity).scale(&p.mass));
        }
        for end in crossing(j) {
            total = total.minus(&end.force);
        }
        for f in constraint_forces.iter().filter(|f| inside(f.body)) {
            total = total.minus(&f.force);
        }
        joint_reactions.push(JointReaction {
            joint: chain.joint_names[j].clone(),
            link: chain.links[j].name.clone(),
            parent: if j == 0 {
                super::model::BASE.to_string()
            } else {
                chain.links[j - 1].name.clone()
            },
            force: frame.components(&total),
        });
    }

    let kinetic_energy = Expr::sum(
        particles
            .iter()
            .map(|p| Expr::num(half(1)) * &p.mass * frame.dot(&p.vel, &p.vel))
            .chain(about_com.iter().zip(&rates).map(|(i, r)| {
                Expr::num(half(1)) * i * Expr::symbol(r).pow_rational_unchecked(&rat(2))
            })),
    );
    let potential_energy = Expr::sum(
        particles
            .iter()
            .map(|p| &p.mass * &g * frame.components(&p.pos)[1].clone()),
    );
    let actuator_power = Expr::sum(
        actuation
            .iter()
            .zip(&rates)
            .map(|(a, r)| a * Expr::symbol(r)),
    );
    let joint_angles = (0..n)
        .map(|i| {
            let here = Expr::symbol(&frame.angles[i]);
            if i == 0 {
                here
            } else {
                here - Expr::symbol(&frame.angles[i - 1])
            }
        })
        .collect();

    let mut link_moments = Vec::new();
    for k in 1..n {
        let l = &chain.links[k];
        let m = sym(&l.mass);
        link_moments.push(LinkMoments {
            link: l.name.clone(),
            proximal: frame.cross(&coms[k].minus(&joints[k]), &acc(&joints[k])?.scale(&m)),
            about_parent: frame.cross(&joints[k].minus(&joints[k - 1]), &acc(&coms[k])?.scale(&m)),
        });
    }

    Ok(Derivation {
        name: chain.name.clone(),
        coords: frame.angles.clone(),
        link_names: chain.links.iter().map(|l| l.name.clone()).collect(),
        points,
        mass_matrix,
        passive,
        actuation,
        constraints,
        joint_reactions,
        joint_angles,
        kinetic_energy,
        potential_energy,
        actuator_power,
        muscle_lengths,
        link_moments,
        reduced: None,
        newton_euler_residual,
        torques: chain.torques.clone(),
        tensions: chain.muscles.iter().map(|m| m.tension.clone()).collect(),
    })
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

//! The general path: a lift of any `ChainModel` — any number of links and constraints, the
//! inputs every joint torque and muscle tension — by DOP853 on the generated KKT forward
//! dynamics, kept on the constraints by coordinate partitioning (Wehage & Haug 1982): the
//! integrated state (q, q̇, work) is mapped onto g(q) = 0 and A(q) q̇ = 0 before every
//! evaluation, by Newton's method on the dependent coordinates and the solve of A q̇ = 0 for
//! their rates, so that every equation is evaluated on the constraints and every reported
//! sample lies on them to Newton's tolerance. A law's own states (an elastic tendon's force)
//! are integrated after the work where the law has any. The events, the sampling and the
//! outcome are the one-degree-of-freedom path's (`events`, `integrate`).
//!
//! Reference: R. A. Wehage and E. J. Haug, "Generalized coordinate partitioning for
//! dimension reduction in analysis of constrained dynamic systems", J. Mech. Des.
//! 104(1):247–255, 1982.
//!
//! ```
//! use liftchain::actuation::Constant;
//! use liftchain::models::two_link_press::{self as press, Model};
//! use liftchain::params::{BENCH_PRESS, Overrides};
//! use liftchain::simulate::{End, Options, Outcome, Setup, UserEvent, simulate_chain};
//!
//! let (scenario, p) = Overrides::default().apply(&BENCH_PRESS)?;
//! let mg = scenario.bar_half_mass_kg * p.g;
//! let (l1, l2) = (p.l1, p.l2);
//! let setup = Setup {
//!     // The bar: the track constraint's point.
//!     point: press::POINTS.iter().position(|n| *n == "bar_track.point").unwrap(),
//!     // Elbow lockout: the forearm aligned with the upper arm, θ2 − θ1 = 0.
//!     end: End::RelativeAngle { from: 0, to: 1, angle_rad: 0.0 },
//!     dependent: None,
//!     // When the bar passes 30 cm above the shoulder (a zero of the function).
//!     events: vec![UserEvent {
//!         name: "30 cm".into(),
//!         function: Box::new(move |_t, q: &[f64], _qd| l1 * q[0].sin() + l2 * q[1].sin() - 0.30),
//!         ends: None,
//!     }],
//!     options: Options::default(),
//! };
//! // From rest, θ2 found on the track; τ1 = 0.4 Mg, τ2 = 0.
//! let law = Constant(vec![0.4 * mg, 0.0]);
//! let lift = simulate_chain::<Model, _>(&p, &[scenario.theta1_0_rad, 1.5], &law, &setup)?;
//! assert_eq!(lift.outcome, Outcome::Completed);
//! assert_eq!(lift.events.len(), 1);
//! assert!((lift.events[0].1.point_m[1] - 0.30).abs() < 1e-9);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::cell::{Cell, RefCell};

use differential_equations::prelude::ODE;
use serde::Serialize;

use super::events::{EventKind, Vector, Watched};
use super::integrate::{integrate, with_law_states};
use super::{Instant, Lift, Options, Outcome, SimulationError};
use crate::actuation::{Branches, TorqueLaw};
use crate::model::{ChainModel, DynamicsError};
use crate::numeric::angle::within_half_turn;

/// What ends a lift on the general path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum End {
    /// The watched point reaches this height (m), rising.
    Height(f64),
    /// The angle θ_to − θ_from between two coordinates reaches `angle_rad` from the side it
    /// starts on: two links aligned (`angle_rad` = 0), as the elbow at lockout. The angle is
    /// read modulo a full turn, within half a turn of `angle_rad` at the start (a start given
    /// as θ1 + 2π is the same posture).
    RelativeAngle {
        from: usize,
        to: usize,
        angle_rad: f64,
    },
    /// Full extension, for a chain of one degree of freedom: the constraint Jacobian A(q)
    /// and the watched point's height gradient ∂y/∂q stop being independent, so that the
    /// chain cannot raise the point further (det [A; ∂y/∂q] changes sign, as at the straight
    /// arm whatever the bar's offset on the forearm).
    Extension,
}

/// A function of (t (s), q (rad), q̇ (rad/s)) whose zeros are events.
pub type EventFunction<'a> = Box<dyn Fn(f64, &[f64], &[f64]) -> f64 + 'a>;

/// An event function of the user's, of (t, q, q̇): its zeros are located and reported by
/// name; where `ends` is given, the first one ends the lift with that outcome.
pub struct UserEvent<'a> {
    pub name: String,
    pub function: EventFunction<'a>,
    pub ends: Option<Outcome>,
}

/// A lift on the general path: what to watch, what ends it, and how to integrate.
pub struct Setup<'a> {
    /// The index in `POINTS` of the point the lift is about (the bar): its height and
    /// vertical velocity are the samples' `y_m` and `v_mps`, its stopping is failure, its
    /// velocity's extrema are the landmarks.
    pub point: usize,
    pub end: End,
    /// The dependent coordinates (one per constraint condition), or `None` to choose them
    /// at the start by complete pivoting on the constraint Jacobian.
    pub dependent: Option<Vec<usize>>,
    pub events: Vec<UserEvent<'a>>,
    pub options: Options,
}

/// The index in `POINTS` of the model's first constrained point (the bar on its track).
pub fn constrained_point<M: ChainModel>() -> Option<usize> {
    M::POINTS.iter().position(|p| p.ends_with(".point"))
}

impl Setup<'_> {
    /// A press about the first constrained point (the bar) that ends when coordinates `from`
    /// and `to` align (lockout), otherwise as `new`.
    pub fn lockout<M: ChainModel>(from: usize, to: usize) -> Result<Self, SimulationError> {
        let point = constrained_point::<M>().ok_or(DynamicsError::Unsupported {
            why: "the model has no constrained point to watch",
        })?;
        Ok(Setup::new(
            point,
            End::RelativeAngle {
                from,
                to,
                angle_rad: 0.0,
            },
        ))
    }

    /// A lift about `point` that ends at `end`, the partition chosen at the start, no events
    /// of the user's, the default options.
    pub fn new(point: usize, end: End) -> Self {
        Setup {
            point,
            end,
            dependent: None,
            events: vec![],
            options: Options::default(),
        }
    }
}

/// The lift at one instant, on the constraints (SI units; angles in the model's order).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChainSample {
    pub t_s: f64,
    pub q_rad: Vec<f64>,
    pub qd_rad_s: Vec<f64>,
    pub qdd_rad_s2: Vec<f64>,
    /// The inputs the law gave (N·m, N), in `INPUTS` order.
    pub inputs: Vec<f64>,
    /// The constraint reaction forces (N), in `REACTIONS` order.
    pub lambda_n: Vec<f64>,
    /// The force on each link from its parent body (N), in chain order.
    pub joint_reactions_n: Vec<[f64; 2]>,
    pub kinetic_j: f64,
    pub potential_j: f64,
    /// The work the inputs have done since the start (J).
    pub work_j: f64,
    /// The law's own states, in its order (an elastic tendon's force over F₀); empty for a
    /// law of (t, q, q̇) alone.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub law_states: Vec<f64>,
    /// The watched point's position (m) and velocity (m/s).
    pub point_m: [f64; 2],
    pub point_mps: [f64; 2],
    /// The largest constraint residual |g| of the integrated state at this instant (the
    /// solver's dense output) before it was put on the constraints (m): how far integration
    /// and interpolation alone left it.
    pub drift_m: f64,
}

impl Instant for ChainSample {
    fn t_s(&self) -> f64 {
        self.t_s
    }
    fn y_m(&self) -> f64 {
        self.point_m[1]
    }
    fn v_mps(&self) -> f64 {
        self.point_mps[1]
    }
}

/// The chain on the constraints at one instant, in scratch vectors reused by every call.
#[derive(Clone)]
struct Scratch {
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
    u: Vec<f64>,
    lambda: Vec<f64>,
    /// The inputs' power (W).
    power: f64,
    /// The watched point's kinematics, once an event or the sample has asked for them.
    point: Cell<Option<[[f64; 2]; 3]>>,
    g: Vec<f64>,
    /// The (t, y) whose motion the vectors hold.
    at: Option<f64>,
    /// The state of that instant (valid where `at` is set), kept in place.
    at_y: Vec<f64>,
}

impl Scratch {
    fn holds(&self, t: f64, y: &[f64]) -> bool {
        self.at == Some(t) && self.at_y[..] == *y
    }

    fn record(&mut self, t: f64, y: &[f64]) {
        self.at = Some(t);
        self.at_y.copy_from_slice(y);
    }
}

/// The chain's equations with the torque law, the partition and the first dynamics error
/// met on the way (the solver's callbacks cannot return one).
struct ChainSystem<'a, M: ChainModel, L> {
    p: &'a M::Params,
    law: &'a L,
    setup: &'a Setup<'a>,
    dependent: Vec<usize>,
    /// +1 or −1: the relative-angle end's function is negative at the start.
    end_side: f64,
    /// The relative-angle end's angle, of the turn the start's lies in (within half a
    /// turn of it).
    end_angle_rad: f64,
    /// Two instants' motions: the latest instant evaluated (the step's end, where the event
    /// detectors evaluate after the solver's dense-output stages at earlier instants) is kept
    /// in `slots[keep]`, every other evaluation goes to the other slot.
    slots: RefCell<[Scratch; 2]>,
    keep: Cell<usize>,
    /// The full-extension end's buffer (`extension_buffer`).
    jacobian: RefCell<Vec<f64>>,
    error: RefCell<Option<DynamicsError>>,
    /// The law's branches, while the integration holds them.
    held: Cell<Option<Branches>>,
}

impl<M: ChainModel, L: TorqueLaw> ChainSystem<'_, M, L> {
    /// Puts (t, y) on the constraints, evaluates the law and the forward dynamics into the
    /// scratch, and hands it to `f`; or records the dynamics error.
    fn with_motion<R>(&self, t: f64, y: &[f64], f: impl FnOnce(&Scratch) -> R) -> Option<R> {
        let mut slots = self.slots.borrow_mut();
        match self.ensure(&mut slots, t, y) {
            Ok(i) => Some(f(&slots[i])),
            Err(e) => {
                self.error.borrow_mut().get_or_insert(e);
                None
            }
        }
    }

    /// The slot holding the motion at (t, y), computed into the slot not kept where neither
    /// holds it; it is kept from then on if t is the latest instant evaluated.
    fn ensure(&self, slots: &mut [Scratch; 2], t: f64, y: &[f64]) -> Result<usize, DynamicsError> {
        if let Some(i) = (0..2).find(|&i| slots[i].holds(t, y)) {
            return Ok(i);
        }
        let (keep, free) = (self.keep.get(), 1 - self.keep.get());
        self.motion(t, y, &mut slots[free])?;
        slots[free].record(t, y);
        if slots[keep].at.is_none_or(|at| t >= at) {
            self.keep.set(free);
        }
        Ok(free)
    }

    /// The motion at (t, y) into the scratch, which then holds no cached (t, y) until the
    /// caller records it.
    fn motion(&self, t: f64, y: &[f64], s: &mut Scratch) -> Result<(), DynamicsError> {
        s.at = None;
        s.point.set(None);
        let n = M::COORDINATES.len();
        s.q.copy_from_slice(&y[..n]);
        s.qd.copy_from_slice(&y[n..2 * n]);
        let law = self.law;
        let mut finite = true;
        let states = &y[2 * n + 1..];
        let held = self.held.get();
        let mut inputs = |q: &[f64], qd: &[f64], u: &mut [f64]| {
            match held {
                Some(b) => law.inputs_held(b, t, q, qd, states, u),
                None => law.inputs_with(t, q, qd, states, u),
            }
            finite = u.iter().all(|x| x.is_finite());
        };
        let Scratch {
            q,
            qd,
            qdd,
            u,
            lambda,
            ..
        } = s;
        let power = M::motion(self.p, q, qd, &self.dependent, &mut inputs, u, qdd, lambda);
        // A law that writes NaN is the error, not the singular system it makes.
        if !finite {
            return Err(DynamicsError::NotFinite {
                name: "an input from the torque law",
            });
        }
        s.power = power?;
        Ok(())
    }

    /// det [A(q); ∂y/∂q] of the watched point: zero where the chain is fully extended.
    fn extension(&self, q: &[f64]) -> f64 {
        extension_determinant::<M>(self.p, q, self.setup.point, &mut self.jacobian.borrow_mut())
    }

    /// The watched point's kinematics on the constraints.
    fn point(&self, s: &Scratch) -> [[f64; 2]; 3] {
        if let Some(known) = s.point.get() {
            return known;
        }
        let point = M::point_kinematics(self.p, &s.q, &s.qd, &s.qdd, self.setup.point);
        s.point.set(Some(point));
        point
    }

    fn sample(&self, t: f64, y: &[f64]) -> Result<ChainSample, DynamicsError> {
        let n = M::COORDINATES.len();
        let mut slots = self.slots.borrow_mut();
        let i = self.ensure(&mut slots, t, y)?;
        let s = &mut slots[i];
        M::constraint_residual(self.p, &y[..n], &mut s.g);
        let drift_m = s.g.iter().fold(0.0, |m: f64, g| m.max(g.abs()));
        let mut reactions = vec![[0.0; 2]; n];
        let (kinetic_j, potential_j, point) = M::sample(
            self.p,
            &s.q,
            &s.qd,
            &s.qdd,
            &s.u,
            &s.lambda,
            self.setup.point,
            &mut reactions,
        );
        s.point.set(Some(point));
        let [x, v, _] = point;
        Ok(ChainSample {
            t_s: t,
            q_rad: s.q.clone(),
            qd_rad_s: s.qd.clone(),
            qdd_rad_s2: s.qdd.clone(),
            inputs: s.u.clone(),
            lambda_n: s.lambda.clone(),
            joint_reactions_n: reactions,
            kinetic_j,
            potential_j,
            work_j: y[2 * n],
            law_states: y[2 * n + 1..].to_vec(),
            point_m: x,
            point_mps: v,
            drift_m,
        })
    }
}

impl<M: ChainModel, L: TorqueLaw, Y: Vector> ODE<f64, Y> for ChainSystem<'_, M, L> {
    fn diff(&self, t: f64, y: &Y, dydt: &mut Y) {
        let n = M::COORDINATES.len();
        let (y, out) = (y.as_ref(), dydt.as_mut());
        let done = self.with_motion(t, y, |s| {
            out[..n].copy_from_slice(&s.qd);
            out[n..2 * n].copy_from_slice(&s.qdd);
            out[2 * n] = s.power;
            let rates = &mut out[2 * n + 1..];
            self.law.state_rates(t, &s.q, &s.qd, &y[2 * n + 1..], rates);
            rates.iter().all(|r| r.is_finite())
        });
        // NaN makes the step fail the error test; a recorded dynamics error is reported. A
        // trial state outside the law's states' domain is only the step's rejection (as on
        // the one-degree-of-freedom path).
        if done != Some(true) {
            out.fill(f64::NAN);
        }
    }
}

impl<M: ChainModel, L: TorqueLaw, Y: AsRef<[f64]>> Watched<Y> for ChainSystem<'_, M, L> {
    fn event(&self, kind: EventKind, t: f64, y: &Y) -> f64 {
        self.with_motion(t, y.as_ref(), |s| match kind {
            EventKind::End => match self.setup.end {
                End::Height(h) => self.point(s)[0][1] - h,
                End::RelativeAngle { from, to, .. } => {
                    self.end_side * (s.q[to] - s.q[from] - self.end_angle_rad)
                }
                End::Extension => self.end_side * self.extension(&s.q),
            },
            EventKind::Stop => self.point(s)[1][1],
            EventKind::Extremum => self.point(s)[2][1],
            EventKind::User(i) => (self.setup.events[i].function)(t, &s.q, &s.qd),
        })
        .unwrap_or(f64::NAN)
    }

    fn error(&self) -> Option<DynamicsError> {
        self.error.borrow().clone()
    }

    fn inert(&self) -> Vec<usize> {
        let n = M::COORDINATES.len();
        let rates = self.dependent.iter().map(|&i| n + i);
        self.dependent
            .iter()
            .copied()
            .chain(rates)
            .chain([2 * n])
            .collect()
    }

    fn ends(&self, i: usize) -> Option<Outcome> {
        self.setup.events[i].ends
    }

    fn switches(&self) -> usize {
        self.law.switches()
    }

    fn switching(&self, t: f64, y: &Y, g: &mut [f64]) {
        let on = self.with_motion(t, y.as_ref(), |s| self.law.switching(t, &s.q, &s.qd, g));
        if on.is_none() {
            g.fill(f64::NAN);
        }
    }

    /// The cached motions were evaluated on the branches held before: forgotten.
    fn hold(&self, branches: Option<Branches>) {
        self.held.set(branches);
        for s in self.slots.borrow_mut().iter_mut() {
            s.at = None;
        }
    }
}

/// The buffer `extension_determinant` works in, for a chain of `n` coordinates.
fn extension_buffer(n: usize) -> Vec<f64> {
    vec![0.0; n * (n + 2)]
}

/// det [A(q); ∂y/∂q] for the point at index `point` of a one-degree-of-freedom chain
/// (N = C + 1): the constraints' rows, then the point's height gradient, whose k-th entry is
/// the point's vertical velocity at q̇ = e_k. `buffer` (from `extension_buffer`) holds the
/// matrix (row-major) and the unit and zero rates, so that filling it allocates nothing
/// (nalgebra's determinant copies the matrix for its LU when N > 3).
fn extension_determinant<M: ChainModel>(
    p: &M::Params,
    q: &[f64],
    point: usize,
    buffer: &mut [f64],
) -> f64 {
    let n = M::COORDINATES.len();
    let (m, rates) = buffer.split_at_mut(n * n);
    let (unit, zero) = rates.split_at_mut(n);
    M::constraint_jacobian(p, q, &mut m[..(n - 1) * n]);
    for k in 0..n {
        unit[k] = 1.0;
        m[(n - 1) * n + k] = M::point_kinematics(p, q, unit, zero, point)[1][1];
        unit[k] = 0.0;
    }
    // Read column-major, the rows are the columns: the same determinant.
    nalgebra::DMatrixView::from_slice(m, n, n).determinant()
}

/// The dependent coordinates by complete pivoting on the constraint Jacobian `a` (C rows of
/// N, row-major): the columns of the largest pivots, so that the dependent block is as far
/// from singular as the chain allows at the start.
fn partition(a: &[f64], c: usize, n: usize) -> Result<Vec<usize>, SimulationError> {
    let scale = a.iter().fold(0.0, |m: f64, x| m.max(x.abs()));
    let mut a = a.to_vec();
    let (mut rows, mut cols): (Vec<usize>, Vec<usize>) = ((0..c).collect(), (0..n).collect());
    let mut dependent = Vec::with_capacity(c);
    while !rows.is_empty() {
        let (mut best, mut at) = (-1.0, (0, 0));
        for &r in &rows {
            for &k in &cols {
                if a[r * n + k].abs() > best {
                    (best, at) = (a[r * n + k].abs(), (r, k));
                }
            }
        }
        if best.is_nan() || best <= 1e-12 * scale {
            return Err(SimulationError::SingularStart);
        }
        let (pr, pk) = at;
        // Eliminate the pivot's column from the other rows.
        for &r in rows.iter().filter(|&&r| r != pr) {
            let f = a[r * n + pk] / a[pr * n + pk];
            for k in 0..n {
                a[r * n + k] -= f * a[pr * n + k];
            }
        }
        rows.retain(|&r| r != pr);
        cols.retain(|&k| k != pk);
        dependent.push(pk);
    }
    Ok(dependent)
}

/// A posture of the model's length whose angles are finite numbers.
fn posture<M: ChainModel>(q0: &[f64]) -> Result<(), SimulationError> {
    if q0.len() != M::COORDINATES.len() {
        return Err(DynamicsError::WrongLength {
            what: "the start posture",
            expected: M::COORDINATES.len(),
            got: q0.len(),
        }
        .into());
    }
    if !q0.iter().all(|x| x.is_finite()) {
        return Err(DynamicsError::NotFinite {
            name: "the start posture",
        }
        .into());
    }
    Ok(())
}

/// The setup checked against the model: the options, the point, the end's coordinates (the
/// posture and the partition are `start_on_constraints`').
fn check<M: ChainModel>(setup: &Setup<'_>) -> Result<(), SimulationError> {
    let n = M::COORDINATES.len();
    setup.options.check()?;
    let bad = |why| Err(DynamicsError::Unsupported { why }.into());
    if setup.point >= M::POINTS.len() {
        return bad("the watched point is not one of the model's POINTS");
    }
    match setup.end {
        End::Height(h) if !h.is_finite() => bad("the end height is not a finite number"),
        End::RelativeAngle {
            from,
            to,
            angle_rad,
        } if from >= n || to >= n || from == to || !angle_rad.is_finite() => {
            bad("the end angle needs two different coordinates and a finite angle")
        }
        End::Extension if M::REACTIONS.len() + 1 != n => bad(
            "full extension is defined where the constraints and the point's height fix the posture (one degree of freedom); end the lift at lockout:A,B or height:Y",
        ),
        _ => Ok(()),
    }
}

/// The start posture `q0` on the constraints, and the dependent coordinates: `dependent`,
/// or those of complete pivoting on the constraint Jacobian at `q0`. The others are held;
/// a posture the constraints cannot reach is an error naming its residual.
pub fn start_on_constraints<M: ChainModel>(
    p: &M::Params,
    q0: &[f64],
    dependent: Option<&[usize]>,
) -> Result<(Vec<f64>, Vec<usize>), SimulationError> {
    let (n, c) = (M::COORDINATES.len(), M::REACTIONS.len());
    posture::<M>(q0)?;
    let dependent = match dependent {
        Some(d)
            if d.len() != c
                || d.iter()
                    .enumerate()
                    .any(|(k, &i)| i >= n || d[..k].contains(&i)) =>
        {
            return Err(DynamicsError::Unsupported {
                why: "the dependent coordinates must be distinct indices of the model's coordinates, one per constraint condition",
            }
            .into());
        }
        Some(d) => d.to_vec(),
        None => {
            let mut a = vec![0.0; c * n];
            M::constraint_jacobian(p, q0, &mut a);
            partition(&a, c, n)?
        }
    };
    let (mut q, mut qd) = (q0.to_vec(), vec![0.0; n]);
    M::on_constraints(p, &mut q, &mut qd, &dependent).map_err(|source| {
        let mut g = vec![0.0; c];
        M::constraint_residual(p, q0, &mut g);
        SimulationError::OffConstraints {
            residual_m: g.iter().fold(0.0, |m: f64, g| m.max(g.abs())),
            source,
        }
    })?;
    Ok((q, dependent))
}

/// Simulate a lift of any chain from rest at the posture `q0` (rad, the model's
/// coordinates) under a torque law over all of `INPUTS`. A posture off the constraints is
/// moved onto them, the independent coordinates held; one where they cannot be met is an
/// error naming the residual.
pub fn simulate_chain<M: ChainModel, L: TorqueLaw>(
    p: &M::Params,
    q0: &[f64],
    law: &L,
    setup: &Setup<'_>,
) -> Result<Lift<ChainSample>, SimulationError> {
    check::<M>(setup)?;
    let (n, c) = (M::COORDINATES.len(), M::REACTIONS.len());
    law.check_len(M::INPUTS.len())?;
    let (q, dependent) = start_on_constraints::<M>(p, q0, setup.dependent.as_deref())?;
    let mut jacobian = extension_buffer(n);
    let (end_side, end_angle_rad) = match setup.end {
        // The end's angle a whole number of turns from `angle_rad`, the nearest the start's:
        // a start given a turn away (θ1 + 2π) is the same posture, with the same lockout.
        End::RelativeAngle {
            from,
            to,
            angle_rad,
        } => {
            let relative = q[to] - q[from];
            let target = relative - within_half_turn(relative - angle_rad);
            (if relative > target { -1.0 } else { 1.0 }, target)
        }
        End::Extension if extension_determinant::<M>(p, &q, setup.point, &mut jacobian) > 0.0 => {
            (-1.0, 0.0)
        }
        _ => (1.0, 0.0),
    };
    let states = law.states();
    let scratch = Scratch {
        q: vec![0.0; n],
        qd: vec![0.0; n],
        qdd: vec![0.0; n],
        u: vec![0.0; M::INPUTS.len()],
        lambda: vec![0.0; c],
        power: 0.0,
        point: Cell::new(None),
        g: vec![0.0; c],
        at: None,
        at_y: vec![0.0; 2 * n + 1 + states],
    };
    let system = ChainSystem::<M, L> {
        p,
        law,
        setup,
        dependent,
        end_side,
        end_angle_rad,
        slots: RefCell::new([scratch.clone(), scratch]),
        keep: Cell::new(0),
        jacobian: RefCell::new(jacobian),
        error: RefCell::new(None),
        held: Cell::new(None),
    };
    let mut state = M::State::default();
    state.as_mut()[..n].copy_from_slice(&q);
    if states == 0 {
        return system.lift(state);
    }
    system.lift(with_law_states(law, state.as_ref(), &q)?)
}

impl<M: ChainModel, L: TorqueLaw> ChainSystem<'_, M, L> {
    /// The lift from the state `y0` at rest on the constraints, or none where the watched
    /// point does not rise.
    fn lift<Y: Vector>(&self, y0: Y) -> Result<Lift<ChainSample>, SimulationError> {
        let start = self.sample(0.0, y0.as_ref())?;
        if self.event(EventKind::End, 0.0, &y0) >= 0.0 {
            return Err(SimulationError::StartsAtEnd);
        }
        // Judged at t = 0, as on the one-degree-of-freedom path: the start is a support.
        let rising = self
            .with_motion(0.0, y0.as_ref(), |s| self.point(s)[2][1])
            .ok_or_else(|| {
                Watched::<Y>::error(self).map_or(
                    SimulationError::Solver("the start failed".into()),
                    Into::into,
                )
            })?;
        if !rising.is_finite() {
            return Err(DynamicsError::NotFinite {
                name: "the start's acceleration",
            }
            .into());
        }
        if rising <= 0.0 {
            return Ok(Lift::not_started(start));
        }
        let users: Vec<&str> = self.setup.events.iter().map(|e| e.name.as_str()).collect();
        let states = self.law.states();
        integrate(self, y0, &self.setup.options, &users, states, |t, y: &Y| {
            self.sample(t, y.as_ref())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actuation::{Constant, torques};
    use crate::analysis::work_energy::WorkEnergy;
    use crate::models::two_link_press::{self as press, Model};
    use crate::params::{BENCH_PRESS, SUBJECT, press_params};

    const THETA0: f64 = BENCH_PRESS.theta1_0_rad;

    /// The press's bar, ending at elbow lockout (θ2 − θ1 = 0).
    fn setup<'a>() -> Setup<'a> {
        Setup::lockout::<Model>(0, 1).unwrap()
    }

    #[test]
    fn the_press_on_the_general_path_is_the_work_energy_lift() {
        let p = press_params(&BENCH_PRESS, &SUBJECT).unwrap();
        let exact = WorkEnergy::<Model>::new(&p, THETA0).unwrap();
        // Off the track on purpose: the start is moved onto it, θ1 held.
        let q0 = [THETA0, 1.0];
        for k in [0.0, -0.5] {
            let tau = exact.failure_threshold(k).unwrap() * 1.01;
            let law = Constant(torques::<Model>(tau, k));
            let lift = simulate_chain::<Model, _>(&p, &q0, &law, &setup()).unwrap();
            assert_eq!(lift.outcome, Outcome::Completed, "k = {k}");
            let peak = lift
                .samples
                .iter()
                .map(|s| s.point_mps[1])
                .fold(0.0, f64::max);
            let e0 = lift.samples[0].kinetic_j + lift.samples[0].potential_j;
            for s in &lift.samples {
                let e = exact.at(s.q_rad[0], tau, k).unwrap().unwrap();
                let error = (s.point_mps[1] - e.v).abs();
                assert!(
                    error <= 1e-7 * peak,
                    "t {}: {} vs {}",
                    s.t_s,
                    s.point_mps[1],
                    e.v
                );
                let mut g = [0.0];
                Model::constraint_residual(&p, &s.q_rad, &mut g);
                // On the constraints; the dense output of the integrated state, before it is
                // put on them, is off by its interpolation error.
                assert!(
                    g[0].abs() <= 1e-12 && s.drift_m <= 1e-8,
                    "{g:?}, {}",
                    s.drift_m
                );
                let balance = s.kinetic_j + s.potential_j - e0 - s.work_j;
                assert!(balance.abs() <= 1e-8 * lift.end.work_j, "{balance}");
            }
            let end = press::end_angle(&p).unwrap();
            assert!(
                (lift.end.q_rad[0] - end).abs() <= 1e-9,
                "{}",
                lift.end.q_rad[0]
            );
            let one_dof =
                crate::simulate::simulate::<Model, _>(&p, THETA0, &law, &Options::default())
                    .unwrap();
            assert!((one_dof.duration_s() - lift.duration_s()).abs() <= 1e-8);
            // Just above the failure threshold the bar sticks: both paths find its first peak,
            // the same landmark (dense output interpolates each path to ~1e-9).
            let (Some(a), Some(b)) = (one_dof.first_peak(), lift.first_peak()) else {
                panic!("k = {k}: a first peak on both paths");
            };
            assert!((a.t_s - b.t_s).abs() <= 1e-8, "{} vs {}", a.t_s, b.t_s);
            assert!((a.v_mps - b.point_mps[1]).abs() <= 1e-8 * peak);
        }
    }

    #[test]
    fn a_start_a_whole_turn_away_is_the_same_lift() {
        use std::f64::consts::TAU;
        let p = press_params(&BENCH_PRESS, &SUBJECT).unwrap();
        let exact = WorkEnergy::<Model>::new(&p, THETA0).unwrap();
        let law = Constant(torques::<Model>(
            exact.failure_threshold(0.0).unwrap() * 1.05,
            0.0,
        ));
        let (q0, _) = press::consistent_state(&p, THETA0, 0.0).unwrap();
        let base = simulate_chain::<Model, _>(&p, q0.as_slice(), &law, &setup()).unwrap();
        assert!(base.completed());
        for turns in [[TAU, 0.0], [0.0, -TAU], [-2.0 * TAU, TAU]] {
            let q = [q0[0] + turns[0], q0[1] + turns[1]];
            let lift = simulate_chain::<Model, _>(&p, &q, &law, &setup()).unwrap();
            assert!(lift.completed(), "{turns:?}: {:?}", lift.outcome);
            let (a, b) = (lift.duration_s(), base.duration_s());
            assert!((a - b).abs() <= 1e-9 * b, "{turns:?}: {a} s against {b} s");
        }
    }

    #[test]
    fn bad_starts_laws_and_setups_are_errors_that_say_what() {
        let p = press_params(&BENCH_PRESS, &SUBJECT).unwrap();
        let law = Constant(torques::<Model>(200.0, 0.0));
        // The track out of reach of any θ2 with θ1 held.
        let far = press::Params { d: 2.0, ..p };
        let e = simulate_chain::<Model, _>(&far, &[THETA0, 1.0], &law, &setup()).unwrap_err();
        assert!(
            e.to_string().contains("cannot be put on the constraints"),
            "{e}"
        );
        assert!(e.to_string().contains("residual 1.6"), "{e}");
        let e = simulate_chain::<Model, _>(&p, &[THETA0, f64::NAN], &law, &setup()).unwrap_err();
        assert!(e.to_string().contains("not a finite number"), "{e}");
        let e = simulate_chain::<Model, _>(&p, &[THETA0], &law, &setup()).unwrap_err();
        assert!(e.to_string().contains("has 1 values"), "{e}");
        // A law that writes NaN part-way is an error naming the law.
        let nan = |t: f64, _q: &[f64], _qd: &[f64], u: &mut [f64]| {
            u[0] = if t < 0.1 { 200.0 } else { f64::NAN };
            u[1] = 0.0;
        };
        let e = simulate_chain::<Model, _>(&p, &[THETA0, 1.5], &nan, &setup()).unwrap_err();
        assert!(e.to_string().contains("torque law"), "{e}");
        // A start above the end's height, and a setup that names no point.
        let low = Setup {
            end: End::Height(0.05),
            ..setup()
        };
        let e = simulate_chain::<Model, _>(&p, &[THETA0, 1.5], &law, &low).unwrap_err();
        assert!(e.to_string().contains("at or past its end"), "{e}");
        // Both links horizontal: the track's Jacobian vanishes, no coordinate is dependent.
        let e = simulate_chain::<Model, _>(&p, &[0.0, 0.0], &law, &setup()).unwrap_err();
        assert!(
            e.to_string().contains("Jacobian is singular at the start"),
            "{e}"
        );
        let nowhere = Setup {
            point: 99,
            ..setup()
        };
        let e = simulate_chain::<Model, _>(&p, &[THETA0, 1.5], &law, &nowhere).unwrap_err();
        assert!(e.to_string().contains("POINTS"), "{e}");
    }
}

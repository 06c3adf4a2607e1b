//! Hill-type muscles on a declared chain's line actuators: each muscle's tension from its
//! activation, its length and its lengthening speed (De Groote et al. 2016 curves, a rigid
//! tendon, or an elastic one whose force is a state of the lift), put on the straight
//! segments of its path that the model declares as muscles.
//!
//! A muscle's path is a chain of the model's muscle lines (straight segments between bodies)
//! and fixed lengths along one body between via points. The paths come from a
//! three-dimensional model whose joints turn about the plane's normal, so each segment's ends
//! keep a constant out-of-plane offset Δz: its length is √(L² + Δz²), L the in-plane one, and
//! its in-plane pull is the tension times L/√(L² + Δz²).

pub mod curves;
mod muscle;
pub mod press;

pub use muscle::{Fibre, HillMuscle, MIN_ELASTIC_ACTIVATION, Tendon};

use std::marker::PhantomData;

use crate::actuation::{Activation, Clock, TorqueLaw, lift_off};
use crate::model::support::check_len;
use crate::model::{ChainModel, DynamicsError, OneDofModel};

/// The most coordinates a chain under a Hill law may have (the zero accelerations its point
/// kinematics are asked at live on the stack).
pub const MAX_COORDINATES: usize = 32;

/// One straight segment of a path: a muscle line of the model (its name and its tension's),
/// and the constant out-of-plane offset of its two ends (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    pub line: &'static str,
    pub tension: &'static str,
    pub out_of_plane_m: f64,
}

/// A muscle and its path: its segments across joints, the fixed length of its parts along
/// one body, between via points on it, and its tendon.
#[derive(Debug, Clone, PartialEq)]
pub struct MusclePath {
    pub muscle: HillMuscle,
    pub segments: Vec<Segment>,
    pub fixed_m: f64,
    pub tendon: Tendon,
}

/// A segment with the model's point and input indices.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Resolved {
    from: usize,
    to: usize,
    input: usize,
    dz: f64,
}

/// The law that pulls each muscle of a chain `M` with its Hill tension at an activation.
#[derive(Debug, Clone, PartialEq)]
pub struct Hill<M> {
    paths: Vec<(MusclePath, Vec<Resolved>)>,
    clock: Clock,
    model: PhantomData<fn() -> M>,
}

impl<M: ChainModel> Hill<M> {
    /// The law of these muscles on `M`, each segment found among its muscle lines.
    pub fn new(paths: Vec<MusclePath>, activation: Activation) -> Result<Hill<M>, String> {
        activation.check()?;
        if M::COORDINATES.len() > MAX_COORDINATES {
            return Err(format!(
                "{} has {} coordinates; the Hill law takes chains of up to {MAX_COORDINATES}",
                M::NAME,
                M::COORDINATES.len()
            ));
        }
        let resolve = |s: &Segment| -> Result<Resolved, String> {
            let point = |end: &str| {
                let name = format!("{}.{end}", s.line);
                M::POINTS
                    .iter()
                    .position(|p| *p == name)
                    .ok_or_else(|| format!("{} has no muscle line `{}`", M::NAME, s.line))
            };
            let input = M::INPUTS
                .iter()
                .position(|i| *i == s.tension)
                .ok_or_else(|| {
                    format!(
                        "{} has no input `{}` for line `{}`",
                        M::NAME,
                        s.tension,
                        s.line
                    )
                })?;
            if !s.out_of_plane_m.is_finite() {
                return Err(format!(
                    "line `{}`: the out-of-plane offset must be finite",
                    s.line
                ));
            }
            Ok(Resolved {
                from: point("from")?,
                to: point("to")?,
                input,
                dz: s.out_of_plane_m,
            })
        };
        let mut resolved = Vec::with_capacity(paths.len());
        for path in paths {
            path.muscle.check()?;
            if !(path.fixed_m >= 0.0 && path.fixed_m.is_finite()) {
                return Err(format!(
                    "{}: a fixed path length must be finite and ≥ 0",
                    path.muscle.name
                ));
            }
            let segments = path
                .segments
                .iter()
                .map(resolve)
                .collect::<Result<Vec<_>, _>>()?;
            resolved.push((path, segments));
        }
        Ok(Hill {
            paths: resolved,
            clock: Clock::new(activation),
            model: PhantomData,
        })
    }

    /// The activation on the law's clock (its lead 0 unless found by `lifting_off`).
    pub fn clock(&self) -> &Clock {
        &self.clock
    }

    /// The muscles, in the law's order.
    pub fn muscles(&self) -> impl Iterator<Item = &MusclePath> {
        self.paths.iter().map(|(p, _)| p)
    }

    /// A segment's in-plane length and rate (m, m/s).
    fn measure(p: &M::Params, q: &[f64], qd: &[f64], s: &Resolved) -> (f64, f64) {
        let qdd = &[0.0; MAX_COORDINATES][..q.len()];
        let [a, va, _] = M::point_kinematics(p, q, qd, qdd, s.from);
        let [b, vb, _] = M::point_kinematics(p, q, qd, qdd, s.to);
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let planar = dx.hypot(dy);
        let rate = if planar > 0.0 {
            (dx * (vb[0] - va[0]) + dy * (vb[1] - va[1])) / planar
        } else {
            0.0
        };
        (planar, rate)
    }

    /// How many muscles have an elastic tendon: the law's states, their tendon forces over
    /// F₀, in the law's order.
    pub fn elastic(&self) -> usize {
        self.muscles()
            .filter(|m| m.tendon == Tendon::Elastic)
            .count()
    }

    /// Each muscle's length (m), lengthening speed (m/s), the segments it pulls on, each
    /// with its share L/√(L² + Δz²) of the tension (0 where a segment's ends meet in the
    /// plane and its pull there has no direction in it), and for an elastic tendon the index
    /// of its state.
    fn routes(
        &self,
        p: &M::Params,
        q: &[f64],
        qd: &[f64],
        mut each: impl FnMut(&MusclePath, f64, f64, &[(usize, f64)], Option<usize>),
    ) {
        let mut pulls: Vec<(usize, f64)> = Vec::with_capacity(4);
        let mut state = 0;
        for (path, segments) in &self.paths {
            pulls.clear();
            let (mut length, mut rate) = (path.fixed_m, 0.0);
            for s in segments {
                let (planar, planar_rate) = Self::measure(p, q, qd, s);
                let full = planar.hypot(s.dz);
                let share = if full > 0.0 { planar / full } else { 0.0 };
                length += full;
                rate += share * planar_rate;
                pulls.push((s.input, share));
            }
            let elastic = (path.tendon == Tendon::Elastic).then(|| {
                state += 1;
                state - 1
            });
            each(path, length, rate, &pulls, elastic);
        }
    }

    /// Each muscle's length (m) and lengthening speed (m/s) at the state.
    pub fn lengths(&self, p: &M::Params, q: &[f64], qd: &[f64]) -> Vec<(f64, f64)> {
        let mut out = Vec::with_capacity(self.paths.len());
        self.routes(p, q, qd, |_, l, v, _, _| out.push((l, v)));
        out
    }

    /// The inputs at activation `a`: every muscle's tension on its segments, the rest 0; an
    /// elastic tendon's at its isometric balance at the posture (NaN where it has none).
    pub fn write(&self, p: &M::Params, a: f64, q: &[f64], qd: &[f64], u: &mut [f64]) {
        self.pull(p, q, qd, u, |path, l, v, _| match path.tendon {
            Tendon::Rigid => path.muscle.tension(l, v, a),
            Tendon::Elastic => path
                .muscle
                .isometric_tendon_force(l, a)
                .map_or(f64::NAN, |f_t| f_t * path.muscle.max_force_n),
        });
    }

    /// The inputs at activation `a` with the elastic tendons' forces over F₀ in `s`
    /// (`elastic()` of them).
    pub fn write_with(
        &self,
        p: &M::Params,
        a: f64,
        q: &[f64],
        qd: &[f64],
        s: &[f64],
        u: &mut [f64],
    ) -> Result<(), DynamicsError> {
        self.check_states("the elastic tendons' forces", s.len())?;
        self.pull(p, q, qd, u, |path, l, v, state| match state {
            None => path.muscle.tension(l, v, a),
            Some(k) => s[k] * path.muscle.max_force_n,
        });
        Ok(())
    }

    /// A slice of the law's states is `elastic()` long.
    fn check_states(&self, what: &'static str, got: usize) -> Result<(), DynamicsError> {
        check_len(what, got, self.elastic())
    }

    /// Every muscle's `tension` on its segments into `u`, the rest 0.
    fn pull(
        &self,
        p: &M::Params,
        q: &[f64],
        qd: &[f64],
        u: &mut [f64],
        tension: impl Fn(&MusclePath, f64, f64, Option<usize>) -> f64,
    ) {
        u.fill(0.0);
        self.routes(p, q, qd, |path, l, v, pulls, state| {
            let f = tension(path, l, v, state);
            for &(input, share) in pulls {
                u[input] += f * share;
            }
        });
    }

    /// The elastic tendons' force rates (1/s) at activation `a`, the state (q, q̇) and their
    /// forces over F₀ in `s`, into `ds` (both `elastic()` long).
    pub fn tendon_rates(
        &self,
        p: &M::Params,
        a: f64,
        q: &[f64],
        qd: &[f64],
        s: &[f64],
        ds: &mut [f64],
    ) -> Result<(), DynamicsError> {
        self.check_states("the elastic tendons' forces", s.len())?;
        self.check_states("the elastic tendons' force rates", ds.len())?;
        self.routes(p, q, qd, |path, l, v, _, state| {
            if let Some(k) = state {
                ds[k] = path.muscle.tendon_force_rate(l, v, a, s[k]);
            }
        });
        Ok(())
    }

    /// The elastic tendons' forces over F₀ at their isometric balance at activation `a`,
    /// the chain at rest at `q`, into `s`; an error naming the first muscle without one.
    pub fn balanced_tendons(
        &self,
        p: &M::Params,
        a: f64,
        q: &[f64],
        s: &mut [f64],
    ) -> Result<(), DynamicsError> {
        self.check_states("the elastic tendons' forces", s.len())?;
        let mut missing = None;
        let rest = &[0.0; MAX_COORDINATES][..q.len()];
        self.routes(p, q, rest, |path, l, _, _, state| {
            if let Some(k) = state {
                match path.muscle.isometric_tendon_force(l, a) {
                    Some(f_t) => s[k] = f_t,
                    None => {
                        missing.get_or_insert(path.muscle.name);
                    }
                }
            }
        });
        missing.map_or(Ok(()), |name| {
            Err(DynamicsError::LawState {
                name,
                why: "its fibre and elastic tendon balance at no force in this posture (the unit is too short for its tendon)",
            })
        })
    }

    /// The law for parameters `p`: `Hill` itself holds none, so that one law serves any lift.
    pub fn on<'a>(&'a self, p: &'a M::Params) -> OnParams<'a, M> {
        OnParams { law: self, p }
    }
}

impl<M: OneDofModel> Hill<M> {
    /// This law started where the bar, at rest at `theta0`, first leaves its support
    /// (`actuation::lift_off`).
    pub fn lifting_off(mut self, p: &M::Params, theta0: f64) -> Result<Hill<M>, DynamicsError> {
        self.clock.lead_s = lift_off::<M>(p, theta0, &self.clock.activation, |a, q, qd, u| {
            self.write(p, a, q, qd, u)
        })?;
        Ok(self)
    }
}

/// A Hill law on one set of parameters: the torque law the simulators take.
pub struct OnParams<'a, M: ChainModel> {
    law: &'a Hill<M>,
    p: &'a M::Params,
}

impl<M: ChainModel> TorqueLaw for OnParams<'_, M> {
    fn inputs(&self, t: f64, q: &[f64], qd: &[f64], u: &mut [f64]) {
        self.law.write(self.p, self.law.clock.at(t), q, qd, u);
    }

    fn states(&self) -> usize {
        self.law.elastic()
    }

    fn start_states(&self, t: f64, q: &[f64], s: &mut [f64]) -> Result<(), DynamicsError> {
        self.law
            .balanced_tendons(self.p, self.law.clock.at(t), q, s)
    }

    // The simulators hand slices of the right lengths; a wrong one writes NaN, which they
    // report as the law's.
    fn inputs_with(&self, t: f64, q: &[f64], qd: &[f64], s: &[f64], u: &mut [f64]) {
        let a = self.law.clock.at(t);
        if self.law.write_with(self.p, a, q, qd, s, u).is_err() {
            u.fill(f64::NAN);
        }
    }

    fn state_rates(&self, t: f64, q: &[f64], qd: &[f64], s: &[f64], ds: &mut [f64]) {
        let a = self.law.clock.at(t);
        if self.law.tendon_rates(self.p, a, q, qd, s, ds).is_err() {
            ds.fill(f64::NAN);
        }
    }
}

//! Simulated lifts of a one-degree-of-freedom chain, generic over `OneDofModel`: the reduced
//! equation θ̈ = f(θ, θ̇, u(t, q, q̇)) integrated by DOP853 (the `differential-equations`
//! crate) with error control, and the lift's events located by that crate's Brent–Dekker
//! search on the solver's dense output: full extension (the end), the bar stopping (failure)
//! and the bar velocity's extrema (zeros of the bar's acceleration).
//!
//! ```
//! use liftchain::models::two_link_press::Model;
//! use liftchain::parameters::{BENCH_PRESS, Overrides};
//! use liftchain::simulate::{Options, Outcome, simulate};
//!
//! let (scenario, p) = Overrides::default().apply(&BENCH_PRESS)?;
//! let mg = scenario.bar_half_mass_kg * p.g;
//! // A shoulder torque that fades, an elbow extensor that grows (N·m).
//! let law = |t: f64, _q: &[f64], _qd: &[f64], u: &mut [f64]| {
//!     u[0] = 0.45 * mg * (1.0 - 0.3 * t);
//!     u[1] = -0.1 * mg * (1.0 + t);
//! };
//! let lift = simulate::<Model, _>(&p, scenario.theta1_0_rad, &law, &Options::default())
//!     .map_err(|e| e.to_string())?;
//! assert_eq!(lift.outcome, Outcome::Completed);
//! assert!((lift.end.y_m - 0.59).abs() < 1e-9);
//! # Ok::<(), String>(())
//! ```

use std::cell::RefCell;

use differential_equations::prelude::{
    ControlFlag, ExplicitRungeKutta, IVP, Interpolation, ODE, Status,
};
use differential_equations::solout::{CrossingDirection, Event, EventConfig, EventSolout, Solout};
use differential_equations::solution::Solution;
use serde::Serialize;
use thiserror::Error;

use crate::model::{DynamicsError, OneDofModel};

/// The integrated state: the independent angle (rad), its rate (rad/s) and the work the
/// inputs have done since the start (J), integrated from their power.
type State = [f64; 3];

/// A torque law: writes the inputs (in the model's `INPUTS` order, N·m and N) at time `t`
/// (s) and the chain's coordinates `q` (rad) and rates `qd` (rad/s) into `u`.
pub trait TorqueLaw {
    fn inputs(&self, t: f64, q: &[f64], qd: &[f64], u: &mut [f64]);
    /// The inputs, where they do not depend on time or state: the simulator then takes the
    /// model's faster path that skips the state the law would otherwise be handed.
    fn constant(&self) -> Option<&[f64]> {
        None
    }
}

impl<F: Fn(f64, &[f64], &[f64], &mut [f64])> TorqueLaw for F {
    fn inputs(&self, t: f64, q: &[f64], qd: &[f64], u: &mut [f64]) {
        self(t, q, qd, u)
    }
}

/// Inputs held constant over the lift.
#[derive(Debug, Clone, PartialEq)]
pub struct Constant(pub Vec<f64>);

impl TorqueLaw for Constant {
    fn inputs(&self, _t: f64, _q: &[f64], _qd: &[f64], u: &mut [f64]) {
        u.copy_from_slice(&self.0)
    }

    fn constant(&self) -> Option<&[f64]> {
        Some(&self.0)
    }
}

/// Integration settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// DOP853's relative and absolute tolerances on (θ, θ̇, work).
    pub rtol: f64,
    pub atol: f64,
    /// The spacing of the dense-output samples (s).
    pub sample_dt_s: f64,
    /// The longest lift simulated (s): a lift that neither ends nor fails by then is an error.
    pub max_duration_s: f64,
}

/// The most samples one lift may record (over `max_duration_s`), so that a tiny spacing is
/// an error rather than an exhausted memory.
pub const MAX_SAMPLES: f64 = 1e6;

impl Options {
    /// Positive finite tolerances, spacing and duration, and at most `MAX_SAMPLES` samples
    /// over the longest lift.
    pub fn check(&self) -> Result<(), SimulationError> {
        let positive = |name, value: f64| {
            if value.is_finite() && value > 0.0 {
                Ok(())
            } else {
                Err(SimulationError::BadOption {
                    name,
                    value,
                    requirement: "must be a positive finite number",
                })
            }
        };
        positive("rtol", self.rtol)?;
        positive("atol", self.atol)?;
        positive("sample_dt_s", self.sample_dt_s)?;
        positive("max_duration_s", self.max_duration_s)?;
        if self.max_duration_s / self.sample_dt_s > MAX_SAMPLES {
            return Err(SimulationError::BadOption {
                name: "sample_dt_s",
                value: self.sample_dt_s,
                requirement: "must be at least 1e-6 of max_duration_s (60 s by default): a million samples at most",
            });
        }
        Ok(())
    }
}

impl Default for Options {
    fn default() -> Self {
        Options {
            rtol: 1e-13,
            atol: 1e-13,
            sample_dt_s: 0.005,
            max_duration_s: 60.0,
        }
    }
}

/// How a lift ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// The bar reached full extension.
    Completed,
    /// The bar stopped on the way up.
    Failed,
    /// The torques cannot lift the bar off its start. Judged at t = 0: the start is a
    /// support (the chest, the rack) that holds the bar until the torques lift it.
    DoesNotStart,
}

impl Outcome {
    /// The name the command line and the report print.
    pub fn as_str(self) -> &'static str {
        match self {
            Outcome::Completed => "completed",
            Outcome::Failed => "failed",
            Outcome::DoesNotStart => "does-not-start",
        }
    }
}

/// Serialized as its printed name, so that there is one spelling.
impl Serialize for Outcome {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.as_str())
    }
}

/// The lift at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sample {
    pub t_s: f64,
    /// The independent angle (rad) and its rate (rad/s).
    pub theta_rad: f64,
    pub omega_rad_s: f64,
    /// The bar's height above the shoulder (m) and its vertical velocity (m/s).
    pub y_m: f64,
    pub v_mps: f64,
    /// The work the inputs have done since the start (J).
    pub work_j: f64,
}

/// A simulated lift: its outcome, the located events and the dense-output samples.
#[derive(Debug, Clone, PartialEq)]
pub struct Lift {
    pub outcome: Outcome,
    /// The located end: full extension, the bar stopping, or the start (does not start).
    pub end: Sample,
    /// Every located local maximum and minimum of the bar velocity, in time order.
    pub maxima: Vec<Sample>,
    pub minima: Vec<Sample>,
    /// Samples every `sample_dt_s` from the start, and the end.
    pub samples: Vec<Sample>,
    /// The solver's accepted steps and right-hand-side evaluations.
    pub steps: usize,
    pub evaluations: usize,
}

impl Lift {
    pub fn duration_s(&self) -> f64 {
        self.end.t_s
    }

    pub fn completed(&self) -> bool {
        self.outcome == Outcome::Completed
    }

    /// The velocity peak before the sticking region: the first maximum that a minimum
    /// follows, or, in a failed lift, the maximum before the bar stops. `None` where the
    /// velocity rises to a single peak just before lockout (no sticking region).
    pub fn first_peak(&self) -> Option<Sample> {
        let first = *self.maxima.first()?;
        let dips = self.minima.iter().any(|m| m.t_s > first.t_s);
        (dips || self.outcome == Outcome::Failed).then_some(first)
    }

    /// The sticking region's velocity minimum: the first minimum after the first peak.
    pub fn sticking_min(&self) -> Option<Sample> {
        let peak = self.first_peak()?;
        self.minima.iter().find(|m| m.t_s > peak.t_s).copied()
    }

    /// The last velocity peak of a completed lift, just before lockout: at full extension
    /// the straight arm cannot move the hand along the track, so the velocity falls to zero.
    pub fn final_peak(&self) -> Option<Sample> {
        match self.outcome {
            Outcome::Completed => self.maxima.last().copied(),
            _ => None,
        }
    }
}

/// Why a lift could not be simulated.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SimulationError {
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
    #[error("the ODE solver stopped: {0}")]
    Solver(String),
    #[error("the lift neither reached full extension nor stopped within {0} s")]
    TooLong(f64),
    #[error("option `{name}` = {value}: {requirement}")]
    BadOption {
        name: &'static str,
        value: f64,
        requirement: &'static str,
    },
}

/// The reduced equation with its torque law, and the first dynamics error met on the way
/// (the solver's callbacks cannot return one).
struct Reduced<'a, M: OneDofModel, L> {
    p: &'a M::Params,
    law: &'a L,
    theta_end: f64,
    scratch: RefCell<Scratch>,
    error: RefCell<Option<DynamicsError>>,
}

struct Scratch {
    q: Vec<f64>,
    qd: Vec<f64>,
    u: Vec<f64>,
}

impl<M: OneDofModel, L: TorqueLaw> Reduced<'_, M, L> {
    /// The independent acceleration at (t, y) through the model's shared-trigonometry path,
    /// then `f` on it with the chain's state and inputs; or the dynamics error, recorded.
    fn with_motion<R>(
        &self,
        t: f64,
        y: &State,
        f: impl FnOnce(f64, &[f64], &[f64], &[f64]) -> R,
    ) -> Option<R> {
        let mut s = self.scratch.borrow_mut();
        let Scratch { q, qd, u } = &mut *s;
        let law = self.law;
        let mut inputs = |q: &[f64], qd: &[f64], u: &mut [f64]| law.inputs(t, q, qd, u);
        let alpha = match M::reduced_motion(self.p, y[0], y[1], q, qd, u, &mut inputs) {
            Ok(alpha) => alpha,
            Err(e) => {
                self.error.borrow_mut().get_or_insert(e);
                return None;
            }
        };
        if !u.iter().all(|x| x.is_finite()) {
            self.error
                .borrow_mut()
                .get_or_insert(DynamicsError::NotFinite {
                    name: "an input from the torque law",
                });
            return None;
        }
        Some(f(alpha, q, qd, u))
    }

    /// The bar's vertical acceleration (m/s²): zero at the velocity's extrema.
    fn bar_acceleration(&self, t: f64, y: &State) -> f64 {
        self.with_motion(t, y, |alpha, q, qd, _| {
            M::endpoint_acceleration(self.p, q, qd, alpha)[1]
        })
        .unwrap_or(f64::NAN)
    }

    fn sample(&self, t: f64, y: &State) -> Result<Sample, DynamicsError> {
        let mut s = self.scratch.borrow_mut();
        let Scratch { q, qd, .. } = &mut *s;
        M::consistent_state(self.p, y[0], y[1], q, qd)?;
        let (x, v) = M::endpoint_motion(self.p, q, qd);
        Ok(Sample {
            t_s: t,
            theta_rad: y[0],
            omega_rad_s: y[1],
            y_m: x[1],
            v_mps: v[1],
            work_j: y[2],
        })
    }
}

impl<M: OneDofModel, L: TorqueLaw> ODE<f64, State> for Reduced<'_, M, L> {
    fn diff(&self, t: f64, y: &State, dydt: &mut State) {
        let rates = match self.law.constant() {
            Some(u) => M::reduced_rates(self.p, y[0], y[1], u)
                .map_err(|e| {
                    self.error.borrow_mut().get_or_insert(e);
                })
                .ok(),
            None => self.with_motion(t, y, |alpha, q, qd, u| {
                [alpha, M::actuator_power(self.p, q, qd, u)]
            }),
        };
        // NaN makes the step fail the error test; the recorded error is reported.
        let [alpha, power] = rates.unwrap_or([f64::NAN; 2]);
        *dydt = [y[1], alpha, power];
    }
}

/// The lift's events, each a function whose zero the solver locates.
#[derive(Clone, Copy)]
enum Kind {
    /// θ − θ_end, rising: full extension.
    End,
    /// θ̇, falling: the bar stops.
    Stop,
    /// The bar's acceleration, either way: a velocity maximum where it falls through zero,
    /// a minimum where it rises (one detector, so it is evaluated once per step).
    Extremum,
}

struct Watch<'r, 'a, M: OneDofModel, L> {
    system: &'r Reduced<'a, M, L>,
    kind: Kind,
}

impl<M: OneDofModel, L: TorqueLaw> Event<f64, State> for Watch<'_, '_, M, L> {
    fn config(&self) -> EventConfig {
        match self.kind {
            Kind::End => EventConfig::new(CrossingDirection::Positive, None),
            Kind::Stop => EventConfig::new(CrossingDirection::Negative, None),
            Kind::Extremum => EventConfig::new(CrossingDirection::Both, None),
        }
    }

    fn event(&self, t: f64, y: &State) -> f64 {
        match self.kind {
            Kind::End => y[0] - self.system.theta_end,
            Kind::Stop => y[1],
            Kind::Extremum => self.system.bar_acceleration(t, y),
        }
    }
}

/// One event: the crate's detector, the event function, and the points located so far.
struct Detector<'w, 'r, 'a, M: OneDofModel, L: TorqueLaw> {
    search: EventSolout<'w, f64, State, Watch<'r, 'a, M, L>>,
    watch: &'w Watch<'r, 'a, M, L>,
    found: Solution<f64, State>,
}

/// The output: dense samples, and each event's located points in its own list (the crate's
/// event search appends to a `Solution`).
struct Recorder<'w, 'r, 'a, M: OneDofModel, L: TorqueLaw> {
    detectors: Vec<Detector<'w, 'r, 'a, M, L>>,
    /// The next sample's index: it falls at index × dt, without summing rounding errors.
    next_sample: usize,
    dt: f64,
    samples: Vec<(f64, State)>,
    /// The terminal event that ended the lift, and when.
    ended: Option<(Kind, f64, State)>,
    /// For each located extremum, whether it is a maximum.
    maximum: Vec<bool>,
}

// By reference, so that the recorder is read after the solve.
impl<M: OneDofModel, L: TorqueLaw> Solout<f64, State> for &mut Recorder<'_, '_, '_, M, L> {
    fn solout<I>(
        &mut self,
        t_curr: f64,
        t_prev: f64,
        y_curr: &State,
        y_prev: &State,
        interpolator: &mut I,
        _solution: &mut Solution<f64, State>,
    ) -> ControlFlag<f64, State>
    where
        I: Interpolation<f64, State> + ?Sized,
    {
        // A dynamics error met in any trial step ends the integration: the solver would
        // otherwise creep towards where it occurs with ever smaller accepted steps.
        let failed = self
            .detectors
            .first()
            .is_some_and(|d| d.watch.system.error.borrow().is_some());
        if failed || !y_curr.iter().all(|x| x.is_finite()) {
            return ControlFlag::Terminate;
        }
        for d in &mut self.detectors {
            // Non-terminal by configuration: each list collects every crossing.
            let before = d.found.t.len();
            let _ = d
                .search
                .solout(t_curr, t_prev, y_curr, y_prev, interpolator, &mut d.found);
            if d.found.t.len() > before
                && let Some((t, y)) = d.found.t.last_mut().zip(d.found.y.last_mut())
            {
                (*t, *y) = polish(d.watch, interpolator, (t_prev, t_curr), (*t, *y));
                if let Kind::Extremum = d.watch.kind {
                    // Falling through zero from the step's start: a maximum.
                    self.maximum.push(d.watch.event(t_prev, y_prev) > 0.0);
                }
            }
        }
        // The earliest terminal crossing in this step ends the lift.
        let mut stop = t_curr;
        for (i, kind) in [(0, Kind::End), (1, Kind::Stop)] {
            let found = &self.detectors[i].found;
            if let Some((&t, y)) = found.t.last().zip(found.y.last())
                && t > t_prev
                && t <= stop
                && self.ended.is_none_or(|(_, te, _)| t < te)
            {
                stop = t;
                self.ended = Some((kind, t, *y));
            }
        }
        while self.next_sample as f64 * self.dt <= stop {
            let t = self.next_sample as f64 * self.dt;
            let y = if t == t_curr {
                *y_curr
            } else {
                match interpolator.interpolate(t) {
                    Ok(y) => y,
                    Err(_) => break,
                }
            };
            self.samples.push((t, y));
            self.next_sample += 1;
        }
        if self.ended.is_some() {
            ControlFlag::Terminate
        } else {
            ControlFlag::Continue
        }
    }
}

/// Refines a located zero of an event function on the step's dense output by the secant
/// method. The crate's Brent–Dekker search stops on the length of its last step, which can
/// leave the event function at ~1e-6 of its scale (θ off full extension by a microradian);
/// a few secant steps on the same interpolant bring it to rounding.
fn polish<M: OneDofModel, L: TorqueLaw, I: Interpolation<f64, State> + ?Sized>(
    watch: &Watch<'_, '_, M, L>,
    interpolator: &mut I,
    (t_prev, t_curr): (f64, f64),
    (t, y): (f64, State),
) -> (f64, State) {
    let g = |t: f64, i: &mut I| i.interpolate(t).ok().map(|y| (watch.event(t, &y), y));
    let (mut best, mut gb) = ((t, y), watch.event(t, &y));
    let (mut t0, mut g0) = (t, gb);
    let mut t1 = (t + 1e-6 * (t_curr - t_prev)).min(t_curr);
    let Some((mut g1, _)) = g(t1, interpolator) else {
        return best;
    };
    for _ in 0..8 {
        if g1 == g0 || !g1.is_finite() {
            break;
        }
        let t2 = (t1 - g1 * (t1 - t0) / (g1 - g0)).clamp(t_prev, t_curr);
        let Some((g2, y2)) = g(t2, interpolator) else {
            break;
        };
        if g2.abs() < gb.abs() {
            (best, gb) = ((t2, y2), g2);
        }
        if (t2 - t1).abs() <= 4.0 * f64::EPSILON * t2.abs().max(1.0) || g2 == 0.0 {
            break;
        }
        (t0, g0, t1, g1) = (t1, g1, t2, g2);
    }
    best
}

/// Simulate a lift from rest at the independent angle `theta0` (rad) under a torque law.
pub fn simulate<M: OneDofModel, L: TorqueLaw>(
    p: &M::Params,
    theta0: f64,
    law: &L,
    options: &Options,
) -> Result<Lift, SimulationError> {
    options.check()?;
    if let Some(u) = law.constant()
        && u.len() != M::INPUTS.len()
    {
        return Err(DynamicsError::WrongLength {
            what: "the constant inputs",
            expected: M::INPUTS.len(),
            got: u.len(),
        }
        .into());
    }
    let n = M::COORDINATES.len();
    let system = Reduced::<M, L> {
        p,
        law,
        theta_end: M::end_angle(p)?,
        scratch: RefCell::new(Scratch {
            q: vec![0.0; n],
            qd: vec![0.0; n],
            u: vec![0.0; M::INPUTS.len()],
        }),
        error: RefCell::new(None),
    };
    if theta0.is_nan() || theta0 >= system.theta_end {
        return Err(DynamicsError::Unreachable {
            coordinate: M::COORDINATES[M::INDEPENDENT],
            value: theta0,
            why: "the start must lie below full extension",
        }
        .into());
    }
    let y0: State = [theta0, 0.0, 0.0];
    let start = system.sample(0.0, &y0)?;
    // A law that fails at the start says why (its recorded error), before the solver runs.
    let Some(alpha0) = system.with_motion(0.0, &y0, |alpha, _, _, _| alpha) else {
        let e = system.error.borrow_mut().take();
        return Err(e.map_or(
            SimulationError::Solver("the start failed".into()),
            Into::into,
        ));
    };
    if !alpha0.is_finite() {
        return Err(DynamicsError::NotFinite {
            name: "the start's acceleration",
        }
        .into());
    }
    if alpha0 <= 0.0 {
        return Ok(Lift {
            outcome: Outcome::DoesNotStart,
            end: start,
            maxima: vec![],
            minima: vec![],
            samples: vec![start],
            steps: 0,
            evaluations: 1,
        });
    }

    let watches = [Kind::End, Kind::Stop, Kind::Extremum].map(|kind| Watch {
        system: &system,
        kind,
    });
    let tf = options.max_duration_s;
    let mut recorder = Recorder {
        detectors: watches
            .iter()
            .map(|watch| Detector {
                search: EventSolout::new(watch, 0.0, tf),
                watch,
                found: Solution::new(),
            })
            .collect(),
        next_sample: 0,
        dt: options.sample_dt_s,
        samples: Vec::new(),
        ended: None,
        maximum: Vec::new(),
    };
    let method = ExplicitRungeKutta::dop853()
        .rtol(options.rtol)
        .atol(options.atol)
        .max_steps(1_000_000);
    let solved = IVP::ode(&system, 0.0, tf, y0)
        .solout(&mut recorder)
        .method(method)
        .solve();
    if let Some(e) = system.error.borrow().clone() {
        return Err(e.into());
    }
    let solution = solved.map_err(|e| SimulationError::Solver(format!("{e:?}")))?;
    let Some((kind, t_end, y_end)) = recorder.ended else {
        return Err(match solution.status {
            Status::Complete => SimulationError::TooLong(tf),
            _ => SimulationError::Solver("the solver ended without reaching an event".into()),
        });
    };
    // The extrema before the end, maxima or minima.
    let extrema = &recorder.detectors[2].found;
    let to_samples = |maximum: bool| -> Result<Vec<Sample>, DynamicsError> {
        extrema
            .iter()
            .zip(&recorder.maximum)
            .filter(|((t, _), is_max)| **t < t_end && **is_max == maximum)
            .map(|((t, y), _)| system.sample(*t, y))
            .collect()
    };
    let end = system.sample(t_end, &y_end)?;
    let mut samples: Vec<Sample> = recorder
        .samples
        .iter()
        .filter(|(t, _)| *t < t_end)
        .map(|(t, y)| system.sample(*t, y))
        .collect::<Result<_, _>>()?;
    samples.push(end);
    Ok(Lift {
        outcome: match kind {
            Kind::End => Outcome::Completed,
            _ => Outcome::Failed,
        },
        end,
        maxima: to_samples(true)?,
        minima: to_samples(false)?,
        samples,
        steps: solution.steps.accepted,
        evaluations: solution.evals.function,
    })
}

/// The least constant torque τ on the independent joint (the other joint k·τ) with which the
/// simulated bar reaches full extension, by bisection on the simulated outcome to a relative
/// width `rel_tol`. Independent of the exact route; the tests hold the two together.
pub fn failure_threshold<M: OneDofModel>(
    p: &M::Params,
    theta0: f64,
    k: f64,
    options: &Options,
    rel_tol: f64,
) -> Result<f64, SimulationError> {
    let completes = |tau: f64| -> Result<bool, SimulationError> {
        let law = Constant(crate::exact::torques::<M>(tau, k));
        Ok(simulate::<M, _>(p, theta0, &law, options)?.completed())
    };
    // Below the static torque at the start the bar does not start: a lower bound.
    let n = M::COORDINATES.len();
    let (mut q, mut qd) = (vec![0.0; n], vec![0.0; n]);
    M::consistent_state(p, theta0, 0.0, &mut q, &mut qd)?;
    let mut lo = M::static_torque_ratio(p, &q, k);
    if !(lo.is_finite() && lo > 0.0) {
        return Err(SimulationError::Dynamics(DynamicsError::Unsupported {
            why: "the static torque at the start is not positive for this torque ratio",
        }));
    }
    let start = lo;
    let mut hi = 2.0 * lo;
    while !completes(hi)? {
        lo = hi;
        hi *= 2.0;
        if hi > 1e6 * start {
            return Err(SimulationError::Dynamics(DynamicsError::Unsupported {
                why: "no torque completes the lift",
            }));
        }
    }
    while hi - lo > rel_tol * hi {
        let mid = 0.5 * (lo + hi);
        if completes(mid)? { hi = mid } else { lo = mid }
    }
    Ok(hi)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::{self, torques};
    use crate::models::two_link_press::{self as press, Model};
    use crate::parameters::{BENCH_PRESS, SUBJECT, press_params};

    const THETA0: f64 = BENCH_PRESS.theta1_0_rad;

    fn params() -> press::Params {
        press_params(&BENCH_PRESS, &SUBJECT).unwrap()
    }

    fn run(p: &press::Params, tau: f64, k: f64) -> Lift {
        simulate::<Model, _>(
            p,
            THETA0,
            &Constant(torques::<Model>(tau, k)),
            &Options::default(),
        )
        .unwrap()
    }

    #[test]
    fn the_simulated_velocity_is_the_work_energy_velocity() {
        let p = params();
        let exact = exact::Lift::<Model>::new(&p, THETA0).unwrap();
        for k in [0.0, -0.5] {
            let f = exact.failure_threshold(k).unwrap();
            for tau in [f * 1.0005, f * 1.2] {
                let lift = run(&p, tau, k);
                assert!(lift.completed() && lift.samples.len() > 50);
                let peak = lift.samples.iter().map(|s| s.v_mps).fold(0.0, f64::max);
                for s in &lift.samples {
                    let e = exact.at(s.theta_rad, tau, k).unwrap().unwrap();
                    let error = (s.v_mps - e.v).abs();
                    assert!(
                        error <= 1e-7 * peak,
                        "k {k}, t {}: {} vs {}",
                        s.t_s,
                        s.v_mps,
                        e.v
                    );
                    if e.v > 0.01 * peak {
                        assert!(
                            error <= 1e-7 * e.v,
                            "k {k}, t {}: {} vs {}",
                            s.t_s,
                            s.v_mps,
                            e.v
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn the_simulated_failure_threshold_is_the_exact_one() {
        let p = params();
        let exact = exact::Lift::<Model>::new(&p, THETA0).unwrap();
        for k in [0.0, -0.5] {
            let sim = failure_threshold::<Model>(&p, THETA0, k, &Options::default(), 1e-8).unwrap();
            let e = exact.failure_threshold(k).unwrap();
            assert!(
                (sim - e).abs() <= 1e-6 * e,
                "k {k}: simulated {sim}, exact {e}"
            );
        }
    }

    #[test]
    fn energy_is_balanced_by_the_work_of_a_time_varying_torque_law() {
        let p = params();
        let mg = BENCH_PRESS.bar_half_mass_kg * p.g;
        // A shoulder torque that fades and an elbow extensor that grows, as a closure.
        let law = |t: f64, _q: &[f64], qd: &[f64], u: &mut [f64]| {
            u[0] = 0.45 * mg * (1.0 - 0.3 * t) + 2.0 * qd[0];
            u[1] = -0.1 * mg * (1.0 + t);
        };
        let lift = simulate::<Model, _>(&p, THETA0, &law, &Options::default()).unwrap();
        assert!(lift.samples.len() > 20, "{:?}", lift.outcome);
        let energy = |s: &Sample| {
            let (q, qd) = press::consistent_state(&p, s.theta_rad, s.omega_rad_s).unwrap();
            press::kinetic_energy(&p, &q, &qd) + press::potential_energy(&p, &q)
        };
        let e0 = energy(&lift.samples[0]);
        let scale = lift
            .samples
            .iter()
            .map(|s| s.work_j.abs())
            .fold(0.0, f64::max);
        assert!(scale > 10.0);
        let worst = lift
            .samples
            .iter()
            .map(|s| (energy(s) - e0 - s.work_j).abs())
            .fold(0.0, f64::max);
        assert!(worst <= 1e-8 * scale, "{worst} J of {scale} J");
    }

    #[test]
    fn constant_torques_do_the_work_of_the_joint_rotations() {
        let p = params();
        let (tau, k) = (0.4 * 50.0 * p.g, -0.5);
        let lift = run(&p, tau, k);
        let (q0, _) = press::consistent_state(&p, THETA0, 0.0).unwrap();
        let end = lift.end;
        let (q, _) = press::consistent_state(&p, end.theta_rad, 0.0).unwrap();
        // τ1 Δθ1 + τ2 Δ(θ2 − θ1).
        let work = tau * (q[0] - q0[0]) + k * tau * ((q[1] - q[0]) - (q0[1] - q0[0]));
        assert!(
            (end.work_j - work).abs() <= 1e-9 * work.abs(),
            "{} vs {work}",
            end.work_j
        );
    }

    #[test]
    fn located_events_lie_on_the_curve() {
        let p = params();
        let exact = exact::Lift::<Model>::new(&p, THETA0).unwrap();
        let k = 0.0;
        let tau = exact.failure_threshold(k).unwrap() * 1.001;
        let lift = run(&p, tau, k);
        let u = press::Inputs::from_slice(&torques::<Model>(tau, k));
        let accel = |s: &Sample| {
            let (q, qd) = press::consistent_state(&p, s.theta_rad, s.omega_rad_s).unwrap();
            let alpha = press::independent_acceleration(&p, &q, &qd, &u);
            Model::endpoint_acceleration(&p, q.as_slice(), qd.as_slice(), alpha)[1]
        };
        // The bar's acceleration at the start sets the scale.
        let scale = accel(&lift.samples[0]).abs();
        let (peak, min) = (lift.first_peak().unwrap(), lift.sticking_min().unwrap());
        for s in [peak, min, lift.final_peak().unwrap()] {
            assert!(accel(&s).abs() <= 1e-9 * scale, "{s:?}: {}", accel(&s));
        }
        assert!(peak.v_mps > min.v_mps && min.y_m > peak.y_m);
        // Each extremum is one of the sampled curve's: no sample beats the located peak.
        let near = |s: Sample| {
            lift.samples
                .iter()
                .filter(move |x| (x.t_s - s.t_s).abs() < 0.05)
        };
        assert!(near(peak).all(|x| x.v_mps <= peak.v_mps + 1e-12));
        assert!(near(min).all(|x| x.v_mps >= min.v_mps - 1e-12));
        // The end is full extension.
        let end = press::end_angle(&p).unwrap();
        assert!((lift.end.theta_rad - end).abs() <= 1e-12);
        assert!((lift.end.y_m - press::end_height(&p).unwrap()).abs() <= 1e-12);
    }

    #[test]
    fn a_lift_that_fails_stops_where_the_balance_runs_out() {
        let p = params();
        let exact = exact::Lift::<Model>::new(&p, THETA0).unwrap();
        let tau = exact.failure_threshold(0.0).unwrap() * 0.999;
        let lift = run(&p, tau, 0.0);
        assert_eq!(lift.outcome, Outcome::Failed);
        assert!(lift.end.omega_rad_s.abs() <= 1e-12);
        assert!(
            exact
                .omega_squared(lift.end.theta_rad, tau, 0.0)
                .unwrap()
                .abs()
                <= 1e-8
        );
        assert!(lift.first_peak().is_some() && lift.sticking_min().is_none());
    }

    #[test]
    fn a_torque_below_the_start_s_static_torque_does_not_start() {
        let p = params();
        let exact = exact::Lift::<Model>::new(&p, THETA0).unwrap();
        let lift = run(&p, exact.start_torque(0.0) * 0.99, 0.0);
        assert_eq!(lift.outcome, Outcome::DoesNotStart);
        assert_eq!(lift.duration_s(), 0.0);
        assert!(lift.first_peak().is_none() && lift.sticking_min().is_none());
        let started = run(&p, exact.start_torque(0.0) * 1.01, 0.0);
        assert_ne!(started.outcome, Outcome::DoesNotStart);
    }

    #[test]
    fn a_strong_lift_has_no_sticking_region() {
        let p = params();
        let lift = run(&p, 0.6 * 50.0 * p.g, 0.0);
        assert!(lift.completed());
        assert!(lift.first_peak().is_none() && lift.sticking_min().is_none());
        assert!(lift.final_peak().is_some());
        assert!(crate::phases::phases(&lift).is_none());
    }

    #[test]
    fn a_torque_law_that_gives_nan_is_an_error_not_a_result() {
        let p = params();
        let law = |t: f64, _q: &[f64], _qd: &[f64], u: &mut [f64]| {
            u[0] = if t < 0.1 { 300.0 } else { f64::NAN };
            u[1] = 0.0;
        };
        let e = simulate::<Model, _>(&p, THETA0, &law, &Options::default()).unwrap_err();
        assert!(e.to_string().contains("torque law"), "{e}");
        // At the start, and as constants (the path without the law's state).
        let at_start = |_: f64, _: &[f64], _: &[f64], u: &mut [f64]| u.fill(f64::INFINITY);
        let e = simulate::<Model, _>(&p, THETA0, &at_start, &Options::default()).unwrap_err();
        assert!(e.to_string().contains("torque law"), "{e}");
        let constant = Constant(vec![f64::NAN, 0.0]);
        let e = simulate::<Model, _>(&p, THETA0, &constant, &Options::default()).unwrap_err();
        assert!(e.to_string().contains("torque law"), "{e}");
        let short = Constant(vec![300.0]);
        let e = simulate::<Model, _>(&p, THETA0, &short, &Options::default()).unwrap_err();
        assert!(
            e.to_string().contains("has 1 values; the model has 2"),
            "{e}"
        );
    }

    #[test]
    fn bad_options_and_starts_are_errors() {
        let p = params();
        let law = Constant(torques::<Model>(200.0, 0.0));
        let bad = Options {
            rtol: f64::NAN,
            ..Options::default()
        };
        let e = simulate::<Model, _>(&p, THETA0, &law, &bad).unwrap_err();
        assert!(e.to_string().contains("rtol"), "{e}");
        // A spacing that would record more than a million samples over the longest lift.
        let dense = Options {
            sample_dt_s: 1e-9,
            ..Options::default()
        };
        let e = simulate::<Model, _>(&p, THETA0, &law, &dense).unwrap_err();
        assert!(e.to_string().contains("a million samples"), "{e}");
        let fine = Options {
            sample_dt_s: 1e-4,
            ..Options::default()
        };
        assert!(fine.check().is_ok());
        let past = press::end_angle(&p).unwrap() + 0.01;
        let e = simulate::<Model, _>(&p, past, &law, &Options::default()).unwrap_err();
        assert!(e.to_string().contains("full extension"), "{e}");
    }
}

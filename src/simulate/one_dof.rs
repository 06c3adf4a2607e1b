//! The one-degree-of-freedom path: the reduced equation θ̈ = f(θ, θ̇, u(t, q, q̇)) of a
//! `OneDofModel`, integrated by DOP853 with the lift's events located on the way, and the
//! law's own states (an elastic tendon's force) beside it where the law has any.

use std::cell::{Cell, RefCell};

use differential_equations::prelude::ODE;

use super::events::{EventKind, Vector, Watched};
use super::integrate::{integrate, with_law_states};
use super::{Lift, Options, Sample, SimulationError};
use crate::actuation::{Branches, TorqueLaw};
use crate::model::{DynamicsError, OneDofModel};

/// The motion's components of the integrated state: the independent angle (rad), its rate
/// (rad/s) and the work the inputs have done since the start (J), integrated from their
/// power; a law's own states follow these in a vector.
const MOTION: usize = 3;

/// The integrated state of a law without states of its own.
type State = [f64; MOTION];

/// The reduced equation with its torque law, and the first dynamics error met on the way
/// (the solver's callbacks cannot return one).
struct ReducedSystem<'a, M: OneDofModel, L> {
    p: &'a M::Params,
    law: &'a L,
    theta_end: f64,
    scratch: RefCell<Scratch>,
    error: RefCell<Option<DynamicsError>>,
    /// The law's branches, while the integration holds them.
    held: Cell<Option<Branches>>,
}

struct Scratch {
    q: Vec<f64>,
    qd: Vec<f64>,
    u: Vec<f64>,
}

impl<M: OneDofModel, L: TorqueLaw> ReducedSystem<'_, M, L> {
    /// The independent acceleration and the inputs' power at (t, y) through the model's
    /// shared-trigonometry path, then `f` on them with the chain's state; or the dynamics
    /// error, recorded.
    fn with_motion<R>(
        &self,
        t: f64,
        y: &[f64],
        f: impl FnOnce([f64; 2], &[f64], &[f64]) -> R,
    ) -> Option<R> {
        let mut s = self.scratch.borrow_mut();
        let Scratch { q, qd, u } = &mut *s;
        let law = self.law;
        let states = &y[MOTION..];
        let held = self.held.get();
        let mut inputs = |q: &[f64], qd: &[f64], u: &mut [f64]| match held {
            Some(b) => law.inputs_held(b, t, q, qd, states, u),
            None => law.inputs_with(t, q, qd, states, u),
        };
        let rates = match M::reduced_motion(self.p, y[0], y[1], q, qd, u, &mut inputs) {
            Ok(rates) => rates,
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
        Some(f(rates, q, qd))
    }

    /// The bar's vertical acceleration (m/s²): zero at the velocity's extrema.
    fn bar_acceleration(&self, t: f64, y: &[f64]) -> f64 {
        self.with_motion(t, y, |[alpha, _], q, qd| {
            M::endpoint_acceleration(self.p, q, qd, alpha)[1]
        })
        .unwrap_or(f64::NAN)
    }

    fn sample(&self, t: f64, y: &[f64]) -> Result<Sample, DynamicsError> {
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
            law_states: y[MOTION..].to_vec(),
        })
    }
}

impl<M: OneDofModel, L: TorqueLaw, Y: AsRef<[f64]>> Watched<Y> for ReducedSystem<'_, M, L> {
    fn event(&self, kind: EventKind, t: f64, y: &Y) -> f64 {
        let y = y.as_ref();
        match kind {
            // θ − θ_end, rising: full extension.
            EventKind::End => y[0] - self.theta_end,
            // θ̇, falling: the bar stops.
            EventKind::Stop => y[1],
            EventKind::Extremum => self.bar_acceleration(t, y),
            EventKind::User(_) => f64::NAN,
        }
    }

    fn error(&self) -> Option<DynamicsError> {
        self.error.borrow().clone()
    }

    fn inert(&self) -> Vec<usize> {
        vec![2]
    }

    fn switches(&self) -> usize {
        self.law.switches()
    }

    fn switching(&self, t: f64, y: &Y, g: &mut [f64]) {
        let y = y.as_ref();
        let mut s = self.scratch.borrow_mut();
        let Scratch { q, qd, .. } = &mut *s;
        match M::consistent_state(self.p, y[0], y[1], q, qd) {
            Ok(()) => self.law.switching(t, q, qd, g),
            Err(_) => g.fill(f64::NAN),
        }
    }

    fn hold(&self, branches: Option<Branches>) {
        self.held.set(branches);
    }
}

impl<M: OneDofModel, L: TorqueLaw, Y: Vector> ODE<f64, Y> for ReducedSystem<'_, M, L> {
    fn diff(&self, t: f64, y: &Y, dydt: &mut Y) {
        let (y, out) = (y.as_ref(), dydt.as_mut());
        let (motion, law_rates) = out.split_at_mut(MOTION);
        let constant = self.law.constant().filter(|_| law_rates.is_empty());
        let rates = match constant {
            Some(u) => M::reduced_rates(self.p, y[0], y[1], u)
                .map_err(|e| {
                    self.error.borrow_mut().get_or_insert(e);
                })
                .ok(),
            None => self
                .with_motion(t, y, |rates, q, qd| {
                    self.law.state_rates(t, q, qd, &y[MOTION..], law_rates);
                    rates
                })
                // A trial state outside the law's states' domain (a trial step overshooting a
                // stiff tendon) is the step's rejection, not the lift's error: the solver
                // shrinks its step, and stalls with an error where the lift itself goes there.
                .filter(|_| law_rates.iter().all(|r| r.is_finite())),
        };
        // NaN makes the step fail the error test; the recorded error is reported.
        let [alpha, power] = rates.unwrap_or([f64::NAN; 2]);
        motion.copy_from_slice(&[y[1], alpha, power]);
    }
}

impl<'a, M: OneDofModel, L: TorqueLaw> ReducedSystem<'a, M, L> {
    fn new(p: &'a M::Params, law: &'a L) -> Result<Self, DynamicsError> {
        let n = M::COORDINATES.len();
        Ok(ReducedSystem {
            p,
            law,
            theta_end: M::end_angle(p)?,
            scratch: RefCell::new(Scratch {
                q: vec![0.0; n],
                qd: vec![0.0; n],
                u: vec![0.0; M::INPUTS.len()],
            }),
            error: RefCell::new(None),
            held: Cell::new(None),
        })
    }

    /// The independent acceleration at the start, checked: a law that fails there says why
    /// (its recorded error) before the solver runs.
    fn start_acceleration(&self, y0: &[f64]) -> Result<f64, SimulationError> {
        let Some(alpha0) = self.with_motion(0.0, y0, |[alpha, _], _, _| alpha) else {
            let e = self.error.borrow_mut().take();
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
        Ok(alpha0)
    }
}

/// Simulate a lift from rest at the independent angle `theta0` (rad) under a torque law.
pub fn simulate<M: OneDofModel, L: TorqueLaw>(
    p: &M::Params,
    theta0: f64,
    law: &L,
    options: &Options,
) -> Result<Lift, SimulationError> {
    options.check()?;
    law.check_len(M::INPUTS.len())?;
    let system = ReducedSystem::<M, L>::new(p, law)?;
    if theta0.is_nan() || theta0 >= system.theta_end {
        return Err(DynamicsError::Unreachable {
            coordinate: M::COORDINATES[M::INDEPENDENT],
            value: theta0,
            why: "the start must lie below full extension",
        }
        .into());
    }
    let y0: State = [theta0, 0.0, 0.0];
    match law.states() {
        0 => system.lift(y0, options),
        _ => {
            let (q, _) = M::state_at(p, theta0, 0.0)?;
            system.lift(with_law_states(law, &y0, &q)?, options)
        }
    }
}

impl<M: OneDofModel, L: TorqueLaw> ReducedSystem<'_, M, L> {
    /// The lift from the state `y0` at rest, or none where the bar does not rise.
    fn lift<Y: Vector>(&self, y0: Y, options: &Options) -> Result<Lift, SimulationError> {
        let start = self.sample(0.0, y0.as_ref())?;
        if self.start_acceleration(y0.as_ref())? <= 0.0 {
            return Ok(Lift::not_started(start));
        }
        integrate(self, y0, options, &[], self.law.states(), |t, y: &Y| {
            self.sample(t, y.as_ref())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actuation::{Branches, Constant, torques};
    use crate::analysis::work_energy::WorkEnergy;
    use crate::models::two_link_press::{self as press, Model};
    use crate::params::{BENCH_PRESS, SUBJECT, press_params};
    use crate::simulate::Outcome;

    const THETA0: f64 = BENCH_PRESS.theta1_0_rad;

    fn params() -> press::Params {
        press_params(&BENCH_PRESS, &SUBJECT).unwrap()
    }

    /// A shoulder torque of 0.45 M g, the elbow's none: a lift that completes.
    fn lifting(p: &press::Params) -> Vec<f64> {
        torques::<Model>(0.45 * BENCH_PRESS.bar_half_mass_kg * p.g, 0.0)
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
        let exact = WorkEnergy::<Model>::new(&p, THETA0).unwrap();
        for k in [0.0, -0.5] {
            let f = exact.failure_threshold(k).unwrap();
            for tau in [f * 1.0005, f * 1.2] {
                let lift = run(&p, tau, k);
                assert!(lift.completed() && lift.samples.len() > 50);
                on_the_exact_curve(&lift, &exact, tau, k);
            }
        }
    }

    /// Constant torques `u` with `extra(t, θ̇)` added to the shoulder's wherever one
    /// switching function `g(t, θ̇)` is on its positive side; `inputs` on the branch each
    /// state falls on.
    struct OneSwitch<G, E> {
        u: Vec<f64>,
        g: G,
        extra: E,
    }

    impl<G: Fn(f64, &[f64]) -> f64, E: Fn(f64, &[f64]) -> f64> TorqueLaw for OneSwitch<G, E> {
        fn inputs(&self, t: f64, q: &[f64], qd: &[f64], u: &mut [f64]) {
            let b = Branches::of(&[(self.g)(t, qd)]);
            self.inputs_held(b, t, q, qd, &[], u)
        }
        fn switches(&self) -> usize {
            1
        }
        fn switching(&self, t: f64, _q: &[f64], qd: &[f64], g: &mut [f64]) {
            g[0] = (self.g)(t, qd);
        }
        fn inputs_held(
            &self,
            b: Branches,
            t: f64,
            _: &[f64],
            qd: &[f64],
            _: &[f64],
            u: &mut [f64],
        ) {
            u.copy_from_slice(&self.u);
            if b.positive(0) {
                u[Model::TORQUE] += (self.extra)(t, qd);
            }
        }
    }

    /// Each sample's bar velocity on the exact work–energy curve of constant torques (τ, kτ),
    /// within 1e-7 of the peak everywhere and of the velocity itself above a hundredth of it.
    fn on_the_exact_curve(lift: &Lift, exact: &WorkEnergy<Model>, tau: f64, k: f64) {
        let peak = lift.samples.iter().map(|s| s.v_mps).fold(0.0, f64::max);
        for s in &lift.samples {
            let e = exact.at(s.theta_rad, tau, k).unwrap().unwrap();
            let error = (s.v_mps - e.v).abs();
            let off = format!("k {k}, t {}: {} vs {}", s.t_s, s.v_mps, e.v);
            assert!(error <= 1e-7 * peak, "{off}");
            assert!(e.v <= 0.01 * peak || error <= 1e-7 * e.v, "{off}");
        }
    }

    #[test]
    fn a_branch_the_motion_leaves_at_the_start_is_left_there() {
        // Constant torques, and at θ̇1 = 0 a switch: on its positive side (θ̇1 ≤ 0) a damper
        // −c θ̇1 joins the shoulder's torque. The start, at rest, is held on that side, which
        // the lift leaves at once; the damper, held past the start, would slow the bar by a
        // tenth and more.
        let p = params();
        let exact = WorkEnergy::<Model>::new(&p, THETA0).unwrap();
        let tau = 1.2 * exact.failure_threshold(0.0).unwrap();
        let law = OneSwitch {
            u: torques::<Model>(tau, 0.0),
            g: |_: f64, qd: &[f64]| -qd[0],
            extra: |_: f64, qd: &[f64]| -50.0 * qd[0],
        };
        let lift = simulate::<Model, _>(&p, THETA0, &law, &Options::default()).unwrap();
        assert!(lift.completed());
        on_the_exact_curve(&lift, &exact, tau, 0.0);
    }

    /// A shoulder torque pulsing at `hz` hertz on its positive half-waves, one switch per
    /// zero of the sine: a switching function of time alone, faster than the motion.
    fn pulsed(u: Vec<f64>, hz: f64) -> impl TorqueLaw {
        let wave = move |t: f64| (std::f64::consts::TAU * hz * t).sin();
        OneSwitch {
            u,
            g: move |t: f64, _: &[f64]| wave(t),
            extra: move |t: f64, _: &[f64]| 20.0 * wave(t),
        }
    }

    #[test]
    fn a_law_with_more_switches_than_branches_hold_is_an_error() {
        struct Many(Vec<f64>);
        impl TorqueLaw for Many {
            fn inputs(&self, _: f64, _: &[f64], _: &[f64], u: &mut [f64]) {
                u.copy_from_slice(&self.0);
            }
            fn switches(&self) -> usize {
                Branches::MAX + 1
            }
        }
        let p = params();
        let law = Many(lifting(&p));
        let e = simulate::<Model, _>(&p, THETA0, &law, &Options::default()).unwrap_err();
        assert!(
            e.to_string().contains("at most 64 switching functions"),
            "{e}"
        );
    }

    #[test]
    fn a_switch_at_the_longest_lift_ends_it_as_too_long() {
        // A torque that steps up just before t = T, the lift's longest duration: the restart
        // on the other branch starts where less than a step, or next to nothing, is left.
        let p = params();
        let methods = [
            crate::simulate::Method::Dop853,
            crate::simulate::Method::Radau5,
        ];
        for (method, before_s) in methods
            .into_iter()
            .flat_map(|m| [1e-15, 1e-11, 1e-3].map(|b| (m, b)))
        {
            let options = Options {
                method,
                max_duration_s: 0.25,
                ..Options::default()
            };
            let at_s = options.max_duration_s - before_s;
            let law = OneSwitch {
                u: lifting(&p),
                g: move |t: f64, _: &[f64]| t - at_s,
                extra: |_: f64, _: &[f64]| 5.0,
            };
            let e = simulate::<Model, _>(&p, THETA0, &law, &options).unwrap_err();
            assert!(
                matches!(e, SimulationError::TooLong(t) if t == 0.25),
                "{method:?}, {before_s} s before the end: {e:?}"
            );
        }
    }

    #[test]
    fn a_switch_that_comes_back_within_a_step_is_seen() {
        // At 500 Hz Radau5's held steps span whole half-waves; read at its ends alone, a
        // step would integrate the pulse's sine through its negative half-wave unseen (the
        // lift then ends 6e-4 of its duration late).
        let p = params();
        let law = pulsed(lifting(&p), 500.0);
        let plain = |t: f64, q: &[f64], qd: &[f64], u: &mut [f64]| law.inputs(t, q, qd, u);
        let options = Options {
            method: crate::simulate::Method::Radau5,
            ..Options::default()
        };
        let held = simulate::<Model, _>(&p, THETA0, &law, &options).unwrap();
        let followed = simulate::<Model, _>(&p, THETA0, &plain, &options).unwrap();
        assert!(held.completed() && followed.completed());
        let (a, b) = (held.duration_s(), followed.duration_s());
        assert!((a - b).abs() <= 1e-7 * b, "held {a} s, plain {b} s");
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
        let exact = WorkEnergy::<Model>::new(&p, THETA0).unwrap();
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
        for s in [&peak, &min, &lift.final_peak().unwrap()] {
            assert!(accel(s).abs() <= 1e-9 * scale, "{s:?}: {}", accel(s));
        }
        assert!(peak.v_mps > min.v_mps && min.y_m > peak.y_m);
        // Each extremum is one of the sampled curve's: no sample beats the located peak.
        let near = |s: &Sample| {
            let t = s.t_s;
            lift.samples
                .iter()
                .filter(move |x| (x.t_s - t).abs() < 0.05)
        };
        assert!(near(&peak).all(|x| x.v_mps <= peak.v_mps + 1e-12));
        assert!(near(&min).all(|x| x.v_mps >= min.v_mps - 1e-12));
        // The end is full extension.
        let end = press::end_angle(&p).unwrap();
        assert!((lift.end.theta_rad - end).abs() <= 1e-12);
        assert!((lift.end.y_m - press::end_height(&p).unwrap()).abs() <= 1e-12);
    }

    #[test]
    fn a_lift_that_fails_stops_where_the_balance_runs_out() {
        let p = params();
        let exact = WorkEnergy::<Model>::new(&p, THETA0).unwrap();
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
        let exact = WorkEnergy::<Model>::new(&p, THETA0).unwrap();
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
        assert!(crate::analysis::phases::phases(&lift).is_none());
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

//! The thresholds of a lift: the failure threshold (the least constant torque that
//! completes it) and the sticking threshold (the least above which the bar velocity rises
//! all the way to its last peak), by the exact work–energy route, and the failure threshold
//! again by simulation, independent of it.

use super::work_energy::WorkEnergy;
use crate::actuation::{Branches, Constant, TorqueLaw, torques};
use crate::model::{ChainModel, DynamicsError, OneDofModel};
use crate::numeric::search::{Growth, Stop, Width, bisect, grow, maximise, maximise_on};
use crate::simulate::{Options, Setup, SimulationError, simulate, simulate_chain};

impl<M: OneDofModel> WorkEnergy<'_, M> {
    /// The failure threshold: the smallest torque τ with ω² > 0 over the whole lift,
    /// max over θ of (V(θ) − V(θ0)) / W₁(θ), located by a grid and golden-section search.
    /// At the start the ratio tends to the static torque there, which is included: below it
    /// the bar does not start.
    pub fn failure_threshold(&self, k: f64) -> Result<f64, DynamicsError> {
        // The maximum is the threshold only where a positive torque does positive work at
        // every stage; where it works against the lift (an elbow share k > 0 large enough
        // that the extending elbow absorbs it), no positive torque completes the lift.
        let e = torques::<M>(1.0, k);
        let ratio = |t: f64| -> Result<f64, DynamicsError> {
            let stage = self.stage(t, &e)?;
            let work = stage.work;
            if work.is_nan() || work <= 0.0 {
                return Err(DynamicsError::Unsupported {
                    why: "with this torque ratio a positive torque does negative work over part \
                          of the lift (the elbow term works against it), so no positive torque \
                          completes the lift",
                });
            }
            Ok(stage.lifted / work)
        };
        let span = self.theta_end - self.theta0;
        let along = maximise(|s| ratio(self.theta0 + span * s), 1e-4, 1.0)?;
        Ok(along.value.max(self.start_torque(k)))
    }

    /// The static torque at the start: below it the bar does not leave the start.
    pub fn start_torque(&self, k: f64) -> f64 {
        M::static_torque_ratio(self.p, &self.q0, &torques::<M>(0.0, 0.0), k)
    }

    /// v² = τ A(θ) − B(θ) along the lift for the torque ratio k (e = the torques per unit
    /// τ): the bar velocity's square is linear in τ, with A = 2 (dy/dθ)² W₁ / J and
    /// B = 2 (dy/dθ)² ΔV / J.
    fn velocity_terms(&self, theta: f64, e: &[f64]) -> Result<(f64, f64), DynamicsError> {
        let s = self.stage(theta, e)?;
        let c = 2.0 * s.dy * s.dy / s.inertia;
        Ok((c * s.work, c * s.lifted))
    }

    /// (A′, B′) at θ, by central differences over 1e-5 of the lift's angle.
    fn velocity_term_slopes(&self, theta: f64, e: &[f64]) -> Result<(f64, f64), DynamicsError> {
        let h = 1e-5 * (self.theta_end - self.theta0);
        let (a1, b1) = self.velocity_terms(theta + h, e)?;
        let (a0, b0) = self.velocity_terms(theta - h, e)?;
        Ok(((a1 - a0) / (2.0 * h), (b1 - b0) / (2.0 * h)))
    }

    /// The sticking threshold: the smallest torque τ above which the bar velocity rises
    /// with height all the way to its last peak (no dip). Since v² = τA − B, the velocity
    /// rises at θ where τA′ > B′; where A′ > 0 that is τ > B′/A′, so the threshold is the
    /// largest B′/A′ up to the final stretch where A′ ≤ 0 (there the straight arm slows
    /// the bar for every τ, after its last peak) — one maximisation, no search over τ — and
    /// never below the failure threshold. A′ ≤ 0 before that stretch leaves a dip that no
    /// torque removes: an error.
    pub fn sticking_threshold(&self, k: f64) -> Result<f64, DynamicsError> {
        self.sticking_threshold_above(k, self.failure_threshold(k)?)
    }

    /// `sticking_threshold` where the failure threshold for k, `failure_nm`, is known.
    pub fn sticking_threshold_above(&self, k: f64, failure_nm: f64) -> Result<f64, DynamicsError> {
        const N: usize = 400;
        let e = torques::<M>(1.0, k);
        let span = self.theta_end - self.theta0;
        let at = |i: usize| self.theta0 + span * i as f64 / N as f64;
        let rising =
            |i: usize| Ok::<_, DynamicsError>(self.velocity_term_slopes(at(i), &e)?.0 > 0.0);
        let mut last = N - 1;
        while last > 1 && !rising(last)? {
            last -= 1;
        }
        for i in 1..last {
            if !rising(i)? {
                return Err(DynamicsError::Unsupported {
                    why: "the bar velocity dips before its last peak however large the torque (A′ ≤ 0 there): no torque removes the dip",
                });
            }
        }
        let ratio = |s: f64| -> Result<f64, DynamicsError> {
            let (a, b) = self.velocity_term_slopes(self.theta0 + span * s, &e)?;
            Ok(if a > 0.0 { b / a } else { f64::NEG_INFINITY })
        };
        let largest = maximise(ratio, 1e-4, (last + 1) as f64 / N as f64)?;
        Ok(largest.value.max(failure_nm))
    }
}

/// The least constant torque τ on the independent joint (the other joint k·τ) with which the
/// simulated bar reaches full extension, to a bracket of relative width `rel_tol` between a
/// simulated lift that fails and one that completes. Independent of the exact route; the
/// tests hold the two together.
///
/// Each completed lift also gives its slowest bar velocity in the sticking region, whose
/// square v_min² = min over θ of (τA − B) (`sticking_threshold`) is concave in τ and zero at
/// the threshold: the secant through the two completed lifts nearest the threshold finds it
/// from above, and a bracket of `rel_tol` around that estimate ends the search — about ten
/// lifts where bisection takes thirty. Lifts without a sticking region (a threshold set by
/// the start) fall back to bisection. The lifts record no samples: only the outcome and the
/// located minima are read.
pub fn simulated_failure_threshold<M: OneDofModel>(
    p: &M::Params,
    theta0: f64,
    k: f64,
    options: &Options,
    rel_tol: f64,
) -> Result<f64, SimulationError> {
    let quiet = options.landmarks_only();
    // Some(v_min²) for a completed lift (infinite without a minimum), None for one that fails.
    let run = |tau: f64| -> Result<Option<f64>, SimulationError> {
        let law = Constant(torques::<M>(tau, k));
        let lift = simulate::<M, _>(p, theta0, &law, &quiet)?;
        Ok(lift.completed().then(|| {
            lift.minima
                .iter()
                .map(|m| m.v_mps * m.v_mps)
                .fold(f64::INFINITY, f64::min)
        }))
    };
    // Below the static torque at the start the bar does not start: a lower bound. Above the
    // largest static torque along the lift the bar accelerates all the way: an upper bound,
    // tried first (from the statics alone, not the work–energy route).
    let slack = torques::<M>(0.0, 0.0);
    let static_torque = |theta: f64| -> Result<f64, DynamicsError> {
        let (q, _) = M::state_at(p, theta, 0.0)?;
        Ok(M::static_torque_ratio(p, &q, &slack, k))
    };
    let start = static_torque(theta0)?;
    if !(start.is_finite() && start > 0.0) {
        return Err(SimulationError::Dynamics(DynamicsError::Unsupported {
            why: "the static torque at the start is not positive for this torque ratio",
        }));
    }
    // The static curve is smooth on the scale of the lift: a 100-cell grid finds its peak.
    let largest = maximise_on(static_torque, theta0, M::end_angle(p)?, 100)?.value;
    let mut lo = start;
    let mut completed: Vec<(f64, f64)> = Vec::new();
    if largest.is_finite() && largest > start {
        let bound = largest * (1.0 + rel_tol);
        if let Some(v2) = run(bound)? {
            completed.push((bound, v2));
        }
    }
    // Else doublings up to 2^19 ≈ 5·10^5 times the start's torque.
    if completed.is_empty() {
        let mut found = None;
        let doubled = grow(lo, 2.0, 19, |tau| {
            found = run(tau)?.map(|v2| (tau, v2));
            Ok::<_, SimulationError>(found.is_some())
        })?;
        match (doubled, found) {
            (Growth::Found { lo: failed, .. }, Some(first)) => {
                lo = failed;
                completed.push(first);
            }
            _ => {
                return Err(SimulationError::Dynamics(DynamicsError::Unsupported {
                    why: "no torque completes the lift",
                }));
            }
        }
    }
    let hi = |c: &[(f64, f64)]| c.last().map_or(f64::INFINITY, |x| x.0);
    let mut estimate: Option<f64> = None;
    while hi(&completed) - lo > rel_tol * hi(&completed) {
        let h = hi(&completed);
        let secant = match completed.as_slice() {
            [.., (t1, f1), (t2, f2)] if f1.is_finite() && f2.is_finite() && f1 > f2 => {
                Some(t2 - f2 * (t1 - t2) / (f1 - f2))
            }
            _ => None,
        };
        let trial = match secant {
            // Close enough: the two lifts just around the estimate end the search.
            Some(x) if x > lo && h - x <= 0.25 * rel_tol * h => {
                let below = x * (1.0 - 0.25 * rel_tol);
                if below > lo {
                    match run(below)? {
                        Some(v2) => {
                            completed.push((below, v2));
                            continue;
                        }
                        None => lo = below,
                    }
                }
                (x * (1.0 + 0.25 * rel_tol)).min(h)
            }
            // Above the estimate by twice its last change (the secant converges faster than
            // that shrinks), at most a tenth of the way back to the nearest completed lift:
            // a lift that most likely completes, much nearer the threshold.
            Some(x) if x > lo && x < h => {
                let change = estimate.map_or(f64::INFINITY, |e| 2.0 * (x - e).abs());
                estimate = Some(x);
                let most = 0.1 * (h - x);
                x + change.clamp((0.25 * rel_tol * h).min(most), most)
            }
            _ => 0.5 * (lo + h),
        };
        if !(trial > lo && trial < h) {
            break;
        }
        match run(trial)? {
            Some(v2) => completed.push((trial, v2)),
            None => lo = trial,
        }
    }
    let h = hi(&completed);
    if h - lo > rel_tol * h {
        return Err(SimulationError::Dynamics(DynamicsError::Unsupported {
            why: "the simulated failure threshold cannot be located to the tolerance in f64",
        }));
    }
    Ok(h)
}

/// The least factor s by which every input of a torque law (joint torques and muscle
/// tensions alike) must be scaled for the simulated lift of any chain (the general path) to
/// complete, by bisection on the simulated outcome to a relative width `rel_tol`; the
/// bracket grows from s = 1 by halving or doubling, up to 2^±30.
pub fn scaled_failure_threshold<M: ChainModel, L: TorqueLaw>(
    p: &M::Params,
    q0: &[f64],
    law: &L,
    setup: &Setup<'_>,
    rel_tol: f64,
) -> Result<f64, SimulationError> {
    law.check_len(M::INPUTS.len())?;
    let unsupported = |why| SimulationError::Dynamics(DynamicsError::Unsupported { why });
    if law.states() > 0 {
        // Scaling the outputs of a law whose states follow from them (an elastic tendon's
        // force) would leave the states unscaled: scale its parameters (F₀) instead.
        return Err(unsupported(
            "a law with states of its own (elastic tendons) cannot be scaled by its inputs: scale its forces' parameters instead",
        ));
    }
    let completes = |s: f64| -> Result<bool, SimulationError> {
        let scaled = Scaled::new(law, s);
        Ok(simulate_chain::<M, _>(p, q0, &scaled, setup)?.completed())
    };
    let (lo, hi) = if completes(1.0)? {
        // Halve until the lift fails: that factor and the last that completed.
        match grow(1.0, 0.5, 30, |s| Ok::<_, SimulationError>(!completes(s)?))? {
            Growth::Found { lo, hi } => (hi, lo),
            Growth::Exhausted { .. } => {
                return Err(unsupported(
                    "the lift completes even with the law scaled by 2^-30",
                ));
            }
        }
    } else {
        match grow(1.0, 2.0, 30, completes)? {
            Growth::Found { lo, hi } => (lo, hi),
            Growth::Exhausted { .. } => {
                return Err(unsupported(
                    "no scale of the law up to 2^30 completes the lift",
                ));
            }
        }
    };
    let b = bisect((lo, hi), Width::Relative(rel_tol), completes)?;
    if b.stop == Stop::Resolution {
        return Err(unsupported(
            "the scaled failure threshold cannot be located to the tolerance in f64",
        ));
    }
    Ok(b.hi)
}

/// A law's inputs scaled by a factor, its switches kept (a closure around the law would hide
/// them: correct, but slower).
struct Scaled<'a, L> {
    law: &'a L,
    by: f64,
}

impl<'a, L: TorqueLaw> Scaled<'a, L> {
    fn new(law: &'a L, by: f64) -> Self {
        Scaled { law, by }
    }

    fn scale(&self, u: &mut [f64]) {
        u.iter_mut().for_each(|x| *x *= self.by);
    }
}

impl<L: TorqueLaw> TorqueLaw for Scaled<'_, L> {
    fn inputs(&self, t: f64, q: &[f64], qd: &[f64], u: &mut [f64]) {
        self.law.inputs(t, q, qd, u);
        self.scale(u);
    }

    fn switches(&self) -> usize {
        self.law.switches()
    }

    fn switching(&self, t: f64, q: &[f64], qd: &[f64], g: &mut [f64]) {
        self.law.switching(t, q, qd, g)
    }

    fn inputs_held(&self, b: Branches, t: f64, q: &[f64], qd: &[f64], s: &[f64], u: &mut [f64]) {
        self.law.inputs_held(b, t, q, qd, s, u);
        self.scale(u);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::work_energy::WorkEnergy;
    use crate::analysis::work_energy::tests::{grid, lift};
    use crate::models::two_link_press::{self as press, Model};
    use crate::params::{BENCH_PRESS, OVERHEAD_PRESS, SUBJECT, press_params};

    const THETA0: f64 = BENCH_PRESS.theta1_0_rad;

    fn params() -> press::Params {
        press_params(&BENCH_PRESS, &SUBJECT).unwrap()
    }

    #[test]
    fn the_failure_threshold_separates_lifts_that_stop_from_lifts_that_finish() {
        let p = press_params(&BENCH_PRESS, &SUBJECT).unwrap();
        let l = lift(&p);
        for k in [0.0, -0.5, -1.0] {
            let f = l.failure_threshold(k).unwrap();
            // Just below, the bar stops on the way, or does not start at all.
            let below = f * (1.0 - 1e-6);
            let (q0, qd0) = press::consistent_state(&p, l.theta0, 0.0).unwrap();
            let u = press::Inputs::from_slice(&torques::<Model>(below, k));
            let starts = press::independent_acceleration(&p, &q0, &qd0, &u) > 0.0;
            let stops = !starts || grid(&l).any(|t| l.omega_squared(t, below, k).unwrap() < 0.0);
            let finishes = grid(&l).all(|t| l.omega_squared(t, f * (1.0 + 1e-6), k).unwrap() > 0.0);
            assert!(stops && finishes, "k = {k}: threshold {f}");
        }
        // An elbow flexor share so large that a positive torque works against the lift:
        // no positive threshold, and no torque of either sign passes for one.
        let e = l.failure_threshold(1e6).unwrap_err();
        assert!(e.to_string().contains("negative work"), "{e}");
        assert!(l.work_per_torque(l.theta_end, 1e6).unwrap() < 0.0);
    }

    #[test]
    fn the_sticking_threshold_is_where_the_dip_disappears() {
        // The overhead press's first peak is its highest: the dip lies beyond it.
        for scenario in [BENCH_PRESS, OVERHEAD_PRESS] {
            let p = press_params(&scenario, &SUBJECT).unwrap();
            let l = WorkEnergy::<Model>::new(&p, scenario.theta1_0_rad).unwrap();
            let k = 0.0;
            let s = l.sticking_threshold(k).unwrap();
            assert!(s > l.failure_threshold(k).unwrap() * 1.01, "{s}");
            // Just below: a local minimum before the last peak; above: rising to it.
            let dips = |tau: f64| {
                let v: Vec<f64> = grid(&l)
                    .filter_map(|t| l.at(t, tau, k).unwrap())
                    .map(|pt| pt.v)
                    .collect();
                v.windows(3).any(|w| w[1] < w[0] && w[1] < w[2])
            };
            assert!(dips(s * 0.999), "d = {}", scenario.d_m);
            assert!(!dips(s * 1.001), "d = {}", scenario.d_m);
        }
    }

    #[test]
    fn the_simulated_failure_threshold_is_the_exact_one() {
        let p = params();
        let exact = WorkEnergy::<Model>::new(&p, THETA0).unwrap();
        // At k = −1 the static torque is largest at the start and the lifts just above the
        // threshold have no velocity minimum: no secant, the search bisects.
        for k in [0.0, -0.5, -1.0] {
            let sim =
                simulated_failure_threshold::<Model>(&p, THETA0, k, &Options::default(), 1e-8)
                    .unwrap();
            let e = exact.failure_threshold(k).unwrap();
            assert!(
                (sim - e).abs() <= 1e-6 * e,
                "k {k}: simulated {sim}, exact {e}"
            );
        }
        let law = Constant(torques::<Model>(
            exact.failure_threshold(-1.0).unwrap() * 1.01,
            -1.0,
        ));
        let lift = simulate::<Model, _>(&p, THETA0, &law, &Options::default()).unwrap();
        assert!(
            lift.completed() && lift.minima.is_empty(),
            "{:?}",
            lift.minima
        );
    }

    #[test]
    fn the_scaled_threshold_of_a_constant_pair_is_the_failure_threshold() {
        let p = params();
        let exact = WorkEnergy::<Model>::new(&p, THETA0).unwrap();
        let k = -0.5;
        let e = exact.failure_threshold(k).unwrap();
        // A law of twice the threshold's torques: the factor is one half.
        let law = Constant(torques::<Model>(2.0 * e, k));
        let setup = Setup::lockout::<Model>(0, 1).unwrap();
        let (q0, _) = press::consistent_state(&p, THETA0, 0.0).unwrap();
        let s =
            scaled_failure_threshold::<Model, _>(&p, q0.as_slice(), &law, &setup, 1e-8).unwrap();
        assert!((s - 0.5).abs() <= 1e-6, "{s}");
    }

    #[test]
    fn a_scaled_law_keeps_its_switches_and_its_lift() {
        // The capacity law at 30 kg crosses several joins of its curves: scaled, it still
        // holds them (fewer right-hand sides) and lifts as the plain scaled closure does.
        let (scenario, p) = crate::params::Overrides {
            bar_half_mass_kg: Some(30.0),
            ..Default::default()
        }
        .apply(&BENCH_PRESS)
        .unwrap();
        let law = crate::effort::Effort {
            press: crate::capacity::Press::Bench,
            law: crate::effort::LawKind::Capacity,
            activation: crate::actuation::Activation::Held(1.0),
            strength: [1.0, 1.0],
            rows: None,
        }
        .capacity()
        .unwrap()
        .lifting_off::<Model>(&p, scenario.theta1_0_rad)
        .unwrap();
        let by = 1.05;
        let scaled = Scaled::new(&law, by);
        assert_eq!(scaled.switches(), law.switches());
        assert!(law.switches() > 0);
        let plain = |t: f64, q: &[f64], qd: &[f64], u: &mut [f64]| {
            law.inputs(t, q, qd, u);
            u.iter_mut().for_each(|x| *x *= by);
        };
        let setup = Setup::lockout::<Model>(0, 1).unwrap();
        let (q0, _) = press::consistent_state(&p, scenario.theta1_0_rad, 0.0).unwrap();
        let held = simulate_chain::<Model, _>(&p, q0.as_slice(), &scaled, &setup).unwrap();
        let followed = simulate_chain::<Model, _>(&p, q0.as_slice(), &plain, &setup).unwrap();
        assert!(held.completed() && followed.completed());
        assert!(
            (held.duration_s() - followed.duration_s()).abs() <= 1e-9,
            "{} {}",
            held.duration_s(),
            followed.duration_s()
        );
        assert!(
            (held.evaluations as f64) < 0.8 * followed.evaluations as f64,
            "{} held, {} plain",
            held.evaluations,
            followed.evaluations
        );
    }
}

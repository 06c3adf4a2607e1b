//! The thresholds of a lift: the failure threshold (the least constant torque that
//! completes it) and the sticking threshold (the least above which the bar velocity rises
//! all the way to its last peak), by the exact work–energy route, and the failure threshold
//! again by simulation, independent of it.

use super::work_energy::WorkEnergy;
use crate::actuation::{Constant, TorqueLaw, torques};
use crate::model::{ChainModel, DynamicsError, OneDofModel};
use crate::numeric::search::{Growth, Stop, Width, bisect, grow, maximise};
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
        let ratio = |t: f64| -> Result<f64, DynamicsError> {
            let work = self.work_per_torque(t, k)?;
            if work.is_nan() || work <= 0.0 {
                return Err(DynamicsError::Unsupported {
                    why: "with this torque ratio a positive torque does negative work over part \
                          of the lift (the elbow term works against it), so no positive torque \
                          completes the lift",
                });
            }
            Ok(self.lifted_energy(t)? / work)
        };
        let span = self.theta_end - self.theta0;
        let along = maximise(|s| ratio(self.theta0 + span * s), 1e-4, 1.0)?;
        Ok(along.value.max(self.start_torque(k)))
    }

    /// The static torque at the start: below it the bar does not leave the start.
    pub fn start_torque(&self, k: f64) -> f64 {
        M::static_torque_ratio(self.p, &self.q0, &torques::<M>(0.0, 0.0), k)
    }

    /// Where the bar velocity has its last peak, as a fraction of the lift's angle span: at
    /// full extension the straight arm cannot move the hand along the track, so the velocity
    /// falls to zero at the very end, after that peak. Walks back from the end while the
    /// velocity keeps rising.
    fn last_peak_fraction(&self, tau: f64, k: f64) -> Result<f64, DynamicsError> {
        const N: usize = 2000;
        let span = self.theta_end - self.theta0;
        let v = |i: usize| -> Result<f64, DynamicsError> {
            let s = i as f64 / N as f64;
            Ok(self
                .at(self.theta0 + span * s, tau, k)?
                .map_or(f64::NEG_INFINITY, |pt| pt.v))
        };
        let mut i = N - 1;
        let mut here = v(i)?;
        while i > 1 {
            let before = v(i - 1)?;
            if before <= here {
                break;
            }
            (i, here) = (i - 1, before);
        }
        Ok(i as f64 / N as f64)
    }

    /// The least d(bar velocity)/dθ between the start and the velocity's last peak, for
    /// torque τ: negative when the velocity dips on the way (a sticking region); from a grid
    /// and golden-section search on central differences of the exact velocity.
    pub fn least_velocity_slope(&self, tau: f64, k: f64) -> Result<f64, DynamicsError> {
        let span = self.theta_end - self.theta0;
        let h = span * 1e-6;
        let slope = |s: f64| -> Result<f64, DynamicsError> {
            let t = self.theta0 + span * s;
            match (self.at(t - h, tau, k)?, self.at(t + h, tau, k)?) {
                (Some(a), Some(b)) => Ok((b.v - a.v) / (2.0 * h)),
                _ => Ok(f64::NEG_INFINITY),
            }
        };
        let peak = self.last_peak_fraction(tau, k)?;
        Ok(-maximise(|s| Ok(-slope(s)?), 1e-3, peak - 2e-3)?.value)
    }

    /// The sticking threshold: the smallest torque τ above which the bar velocity rises
    /// with height all the way to its peak (no dip), by bisection between the failure
    /// threshold and a torque with no dip, to `tolerance` (N·m).
    pub fn sticking_threshold(&self, k: f64, tolerance: f64) -> Result<f64, DynamicsError> {
        let failure = self.failure_threshold(k)?;
        let no_dip = |tau: f64| Ok(self.least_velocity_slope(tau, k)? >= 0.0);
        let Growth::Found { lo, hi } = grow(failure, 1.25, 41, no_dip)? else {
            return Err(DynamicsError::Unsupported {
                why: "no torque up to 1.25^41 times the failure threshold removes the velocity dip",
            });
        };
        // In the bisection a slope that is not a number counts as no dip, as before the move.
        let not_dipping = |tau: f64| {
            let slope = self.least_velocity_slope(tau, k)?;
            Ok(slope.is_nan() || slope >= 0.0)
        };
        let b = bisect((lo, hi), Width::Absolute(tolerance), not_dipping)?;
        if b.stop == Stop::Resolution {
            return Err(DynamicsError::Unsupported {
                why: "the sticking threshold cannot be located to the tolerance in f64 at this torque scale",
            });
        }
        Ok(b.hi)
    }
}

/// The least constant torque τ on the independent joint (the other joint k·τ) with which the
/// simulated bar reaches full extension, by bisection on the simulated outcome to a relative
/// width `rel_tol`. Independent of the exact route; the tests hold the two together.
pub fn simulated_failure_threshold<M: OneDofModel>(
    p: &M::Params,
    theta0: f64,
    k: f64,
    options: &Options,
    rel_tol: f64,
) -> Result<f64, SimulationError> {
    let completes = |tau: f64| -> Result<bool, SimulationError> {
        let law = Constant(torques::<M>(tau, k));
        Ok(simulate::<M, _>(p, theta0, &law, options)?.completed())
    };
    // Below the static torque at the start the bar does not start: a lower bound.
    let (q, _) = M::state_at(p, theta0, 0.0)?;
    let start = M::static_torque_ratio(p, &q, &torques::<M>(0.0, 0.0), k);
    if !(start.is_finite() && start > 0.0) {
        return Err(SimulationError::Dynamics(DynamicsError::Unsupported {
            why: "the static torque at the start is not positive for this torque ratio",
        }));
    }
    // Doublings up to 2^19 ≈ 5·10^5 times the start's torque.
    let Growth::Found { lo, hi } = grow(start, 2.0, 19, completes)? else {
        return Err(SimulationError::Dynamics(DynamicsError::Unsupported {
            why: "no torque completes the lift",
        }));
    };
    let b = bisect((lo, hi), Width::Relative(rel_tol), completes)?;
    if b.stop == Stop::Resolution {
        return Err(SimulationError::Dynamics(DynamicsError::Unsupported {
            why: "the simulated failure threshold cannot be located to the tolerance in f64",
        }));
    }
    Ok(b.hi)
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
    let completes = |s: f64| -> Result<bool, SimulationError> {
        let scaled = |t: f64, q: &[f64], qd: &[f64], u: &mut [f64]| {
            law.inputs(t, q, qd, u);
            u.iter_mut().for_each(|x| *x *= s);
        };
        Ok(simulate_chain::<M, _>(p, q0, &scaled, setup)?.completed())
    };
    let unsupported = |why| SimulationError::Dynamics(DynamicsError::Unsupported { why });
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
            let s = l.sticking_threshold(k, 1e-6).unwrap();
            assert!(s > l.failure_threshold(k).unwrap() * 1.01, "{s}");
            // Just below: a local minimum before the last peak; above: rising to it.
            let dips = |tau: f64| {
                let v: Vec<f64> = grid(&l)
                    .filter_map(|t| l.at(t, tau, k).unwrap())
                    .map(|pt| pt.v)
                    .collect();
                v.windows(3).any(|w| w[1] < w[0] && w[1] < w[2])
            };
            assert!(dips(s * 0.99), "d = {}", scenario.d_m);
            assert!(!dips(s * 1.01), "d = {}", scenario.d_m);
        }
    }

    #[test]
    fn the_simulated_failure_threshold_is_the_exact_one() {
        let p = params();
        let exact = WorkEnergy::<Model>::new(&p, THETA0).unwrap();
        for k in [0.0, -0.5] {
            let sim =
                simulated_failure_threshold::<Model>(&p, THETA0, k, &Options::default(), 1e-8)
                    .unwrap();
            let e = exact.failure_threshold(k).unwrap();
            assert!(
                (sim - e).abs() <= 1e-6 * e,
                "k {k}: simulated {sim}, exact {e}"
            );
        }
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
}

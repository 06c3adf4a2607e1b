//! The exact route for constant joint torques: along the constraint the kinetic energy is
//! ½ J(θ) ω² (θ the independent angle), so the work–energy balance
//! ½ J(θ) ω² = W(θ) − (V(θ) − V(θ0)) gives the speed at every angle without integrating,
//! and the failure threshold is a one-dimensional maximisation. Generic over any
//! `OneDofModel` whose inputs are its joint torques.

use crate::model::{DynamicsError, OneDofModel};

/// The joint torques for a torque τ on the independent joint and k·τ on the other.
pub fn torques<M: OneDofModel>(tau: f64, k: f64) -> Vec<f64> {
    let mut u = vec![0.0; M::INPUTS.len()];
    u[M::TORQUE] = tau;
    u[M::OTHER_TORQUE] = k * tau;
    u
}

/// A point of the lift, from the balance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    /// Independent angle (rad) and its rate (rad/s).
    pub theta: f64,
    pub omega: f64,
    /// The bar's height (m) and vertical velocity (m/s).
    pub y: f64,
    pub v: f64,
}

/// Constant-torque lifts of one model from one start.
pub struct Lift<'a, M: OneDofModel> {
    pub p: &'a M::Params,
    pub theta0: f64,
    pub theta_end: f64,
    q0: Vec<f64>,
    v0: f64,
}

impl<'a, M: OneDofModel> Lift<'a, M> {
    /// A lift from rest at `theta0` to full extension. Only torque-driven models qualify:
    /// the work of a muscle of constant tension is not a function of the joint angles alone.
    pub fn new(p: &'a M::Params, theta0: f64) -> Result<Lift<'a, M>, DynamicsError> {
        if M::INPUTS.len() != M::COORDINATES.len() {
            return Err(DynamicsError::Unsupported {
                why: "the exact route needs a model driven by joint torques alone (a muscle of constant tension does work that the joint angles alone do not give)",
            });
        }
        let theta_end = M::end_angle(p)?;
        let (q0, _) = state::<M>(p, theta0, 0.0)?;
        let v0 = M::potential_energy(p, &q0);
        Ok(Lift {
            p,
            theta0,
            theta_end,
            q0,
            v0,
        })
    }

    /// J(θ) = 2 T at unit independent rate: the lift's inertia seen from θ.
    pub fn inertia(&self, theta: f64) -> Result<f64, DynamicsError> {
        let (q, qd) = state::<M>(self.p, theta, 1.0)?;
        Ok(2.0 * M::kinetic_energy(self.p, &q, &qd))
    }

    /// W(θ) per unit torque: Σ_j e_j Δφ_j with the relative joint angles φ_j = θ_j − θ_{j−1}.
    pub fn work_per_torque(&self, theta: f64, k: f64) -> Result<f64, DynamicsError> {
        let (q, _) = state::<M>(self.p, theta, 0.0)?;
        let e = torques::<M>(1.0, k);
        let phi = |q: &[f64], j: usize| if j == 0 { q[0] } else { q[j] - q[j - 1] };
        Ok((0..q.len())
            .map(|j| e[j] * (phi(&q, j) - phi(&self.q0, j)))
            .sum())
    }

    /// V(θ) − V(θ0).
    pub fn lifted_energy(&self, theta: f64) -> Result<f64, DynamicsError> {
        let (q, _) = state::<M>(self.p, theta, 0.0)?;
        Ok(M::potential_energy(self.p, &q) - self.v0)
    }

    /// The speed ω² at θ for torque τ (ratio k); negative where the lift cannot reach θ.
    pub fn omega_squared(&self, theta: f64, tau: f64, k: f64) -> Result<f64, DynamicsError> {
        let balance = tau * self.work_per_torque(theta, k)? - self.lifted_energy(theta)?;
        Ok(2.0 * balance / self.inertia(theta)?)
    }

    /// The lift's state at θ, or `None` where the bar would already have stopped.
    pub fn at(&self, theta: f64, tau: f64, k: f64) -> Result<Option<Point>, DynamicsError> {
        let w2 = self.omega_squared(theta, tau, k)?;
        if w2 < 0.0 {
            return Ok(None);
        }
        let omega = w2.sqrt();
        let (q, qd) = state::<M>(self.p, theta, omega)?;
        let (x, v) = M::endpoint_motion(self.p, &q, &qd);
        Ok(Some(Point {
            theta,
            omega,
            y: x[1],
            v: v[1],
        }))
    }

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
        Ok(along.max(self.start_torque(k)))
    }

    /// The static torque at the start: below it the bar does not leave the start.
    pub fn start_torque(&self, k: f64) -> f64 {
        M::static_torque_ratio(self.p, &self.q0, k)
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
        Ok(-maximise(|s| Ok(-slope(s)?), 1e-3, peak - 2e-3)?)
    }

    /// The sticking threshold: the smallest torque τ above which the bar velocity rises
    /// with height all the way to its peak (no dip), by bisection between the failure
    /// threshold and a torque with no dip, to `tolerance` (N·m).
    pub fn sticking_threshold(&self, k: f64, tolerance: f64) -> Result<f64, DynamicsError> {
        let mut lo = self.failure_threshold(k)?;
        let mut hi = lo * 1.25;
        for _ in 0..40 {
            if self.least_velocity_slope(hi, k)? >= 0.0 {
                break;
            }
            lo = hi;
            hi *= 1.25;
        }
        if self.least_velocity_slope(hi, k)? < 0.0 {
            return Err(DynamicsError::Unsupported {
                why: "no torque up to 1.25^40 times the failure threshold removes the velocity dip",
            });
        }
        while hi - lo > tolerance {
            let mid = 0.5 * (lo + hi);
            if self.least_velocity_slope(mid, k)? < 0.0 {
                lo = mid
            } else {
                hi = mid
            }
        }
        Ok(hi)
    }
}

fn state<M: OneDofModel>(
    p: &M::Params,
    theta: f64,
    omega: f64,
) -> Result<(Vec<f64>, Vec<f64>), DynamicsError> {
    let n = M::COORDINATES.len();
    let (mut q, mut qd) = (vec![0.0; n], vec![0.0; n]);
    M::consistent_state(p, theta, omega, &mut q, &mut qd)?;
    Ok((q, qd))
}

/// The maximum of f on [a, b]: the best of 2000 grid points, then golden-section search in
/// the two cells around it, to 1e-12 of the interval.
pub fn maximise(
    f: impl Fn(f64) -> Result<f64, DynamicsError>,
    a: f64,
    b: f64,
) -> Result<f64, DynamicsError> {
    const N: usize = 2000;
    let step = (b - a) / N as f64;
    let mut best = (a, f(a)?);
    for i in 1..=N {
        let x = a + step * i as f64;
        let y = f(x)?;
        if y > best.1 {
            best = (x, y);
        }
    }
    let (mut lo, mut hi) = ((best.0 - step).max(a), (best.0 + step).min(b));
    let phi = (5f64.sqrt() - 1.0) / 2.0;
    let (mut x1, mut x2) = (hi - phi * (hi - lo), lo + phi * (hi - lo));
    let (mut f1, mut f2) = (f(x1)?, f(x2)?);
    while hi - lo > 1e-12 * (b - a) {
        if f1 > f2 {
            hi = x2;
            (x2, f2) = (x1, f1);
            x1 = hi - phi * (hi - lo);
            f1 = f(x1)?;
        } else {
            lo = x1;
            (x1, f1) = (x2, f2);
            x2 = lo + phi * (hi - lo);
            f2 = f(x2)?;
        }
    }
    Ok(best.1.max(f1).max(f2))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::two_link_press::{self as press, Model};
    use crate::parameters::{BENCH_PRESS, OVERHEAD_PRESS, SUBJECT, press_params};

    fn lift(p: &press::Params) -> Lift<'_, Model> {
        Lift::<Model>::new(p, BENCH_PRESS.theta1_0_rad).unwrap()
    }

    fn grid<'a>(l: &'a Lift<'_, Model>) -> impl Iterator<Item = f64> + 'a {
        (1..=4000).map(move |i| l.theta0 + (l.theta_end - l.theta0) * i as f64 / 4000.0)
    }

    #[test]
    fn the_balance_agrees_with_the_generated_dynamics() {
        // d(ω²/2)/dθ = θ̈: the speed from the balance and the acceleration from (18) agree.
        let p = press_params(&BENCH_PRESS, &SUBJECT).unwrap();
        let l = lift(&p);
        for k in [0.0, -0.5] {
            let tau = 1.2 * l.failure_threshold(k).unwrap();
            let u = torques::<Model>(tau, k);
            for theta in grid(&l).step_by(97).take(30) {
                let h = 1e-6;
                let d = (l.omega_squared(theta + h, tau, k).unwrap()
                    - l.omega_squared(theta - h, tau, k).unwrap())
                    / (4.0 * h);
                let pt = l.at(theta, tau, k).unwrap().unwrap();
                let (q, qd) = press::consistent_state(&p, theta, pt.omega).unwrap();
                let alpha =
                    press::independent_acceleration(&p, &q, &qd, &press::Inputs::from_slice(&u));
                assert!(
                    (d - alpha).abs() <= 1e-5 * (1.0 + alpha.abs()),
                    "θ = {theta}: {d} vs {alpha}"
                );
            }
        }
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
            let l = Lift::<Model>::new(&p, scenario.theta1_0_rad).unwrap();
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
}

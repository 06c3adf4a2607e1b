//! The exact route for constant joint torques: along the constraint the kinetic energy is
//! ½ J(θ) ω² (θ the independent angle), so the work–energy balance
//! ½ J(θ) ω² = W(θ) − (V(θ) − V(θ0)) gives the speed at every angle without integrating,
//! and the failure threshold is a one-dimensional maximisation. Generic over any
//! `OneDofModel` whose inputs are its joint torques. The thresholds on it are in
//! `thresholds`.

use crate::actuation::torques;
use crate::model::{DynamicsError, OneDofModel};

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

/// The most coordinates a model may have for the exact route, whose states live on the
/// stack (a one-degree-of-freedom chain has one more than it has constraints).
pub(super) const MAX_COORDINATES: usize = 8;

/// The balance at one angle, read off one consistent state at unit independent rate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stage {
    /// The inputs' work since the start, W(θ) (J), and the lifted energy V(θ) − V(θ0) (J).
    pub work: f64,
    pub lifted: f64,
    /// J(θ) = 2 T at unit rate (kg·m²): the lift's inertia seen from θ.
    pub inertia: f64,
    /// The bar's height (m) and dy/dθ (m/rad): its velocity is dy/dθ · ω.
    pub y: f64,
    pub dy: f64,
}

impl Stage {
    /// ω² from the balance ½ J ω² = W − ΔV; negative where the lift cannot reach θ.
    pub fn omega_squared(&self) -> f64 {
        2.0 * (self.work - self.lifted) / self.inertia
    }
}

/// Constant-torque lifts of one model from one start.
pub struct WorkEnergy<'a, M: OneDofModel> {
    pub p: &'a M::Params,
    pub theta0: f64,
    pub theta_end: f64,
    pub(super) q0: Vec<f64>,
    /// The relative joint angles φ_j = θ_j − θ_{j−1} at the start (rad).
    phi0: [f64; MAX_COORDINATES],
    v0: f64,
}

/// The relative joint angle φ_j = θ_j − θ_{j−1} (θ_{−1} = 0): the angle a joint torque
/// turns through.
fn relative(q: &[f64], j: usize) -> f64 {
    if j == 0 { q[0] } else { q[j] - q[j - 1] }
}

impl<'a, M: OneDofModel> WorkEnergy<'a, M> {
    /// A lift from rest at `theta0` to full extension. Only torque-driven models qualify:
    /// the work of a muscle of constant tension is not a function of the joint angles alone.
    pub fn new(p: &'a M::Params, theta0: f64) -> Result<WorkEnergy<'a, M>, DynamicsError> {
        let n = M::COORDINATES.len();
        if M::INPUTS.len() != n {
            return Err(DynamicsError::Unsupported {
                why: "the exact route's work is that of joint torques on every joint; a muscle's (−f ΔL(q)) or a free joint is not in it",
            });
        }
        if n > MAX_COORDINATES {
            return Err(DynamicsError::Unsupported {
                why: "the exact route takes chains of at most eight coordinates",
            });
        }
        let theta_end = M::end_angle(p)?;
        let (q0, _) = M::state_at(p, theta0, 0.0)?;
        let v0 = M::potential_energy(p, &q0);
        let mut phi0 = [0.0; MAX_COORDINATES];
        for (j, phi) in phi0.iter_mut().take(n).enumerate() {
            *phi = relative(&q0, j);
        }
        Ok(WorkEnergy {
            p,
            theta0,
            theta_end,
            q0,
            phi0,
            v0,
        })
    }

    /// The work of constant joint torques `u` from the start to the posture `q` (J):
    /// Σ_j u_j Δφ_j.
    fn work(&self, q: &[f64], u: &[f64]) -> f64 {
        (0..q.len())
            .map(|j| u[j] * (relative(q, j) - self.phi0[j]))
            .sum()
    }

    /// The balance at θ under constant joint torques `u` (N·m, in the model's order).
    pub fn stage(&self, theta: f64, u: &[f64]) -> Result<Stage, DynamicsError> {
        let n = M::COORDINATES.len();
        let (mut q, mut qd) = ([0.0; MAX_COORDINATES], [0.0; MAX_COORDINATES]);
        let (q, qd) = (&mut q[..n], &mut qd[..n]);
        M::consistent_state(self.p, theta, 1.0, q, qd)?;
        let work = self.work(q, u);
        let (x, v) = M::endpoint_motion(self.p, q, qd);
        Ok(Stage {
            work,
            lifted: M::potential_energy(self.p, q) - self.v0,
            inertia: 2.0 * M::kinetic_energy(self.p, q, qd),
            y: x[1],
            dy: v[1],
        })
    }

    /// W(θ) − (V(θ) − V(θ0)) under constant joint torques `u` (J): the balance's surplus,
    /// negative where the bar cannot get; `stage` without the inertia and the bar's motion.
    pub fn surplus(&self, theta: f64, u: &[f64]) -> Result<f64, DynamicsError> {
        let n = M::COORDINATES.len();
        let (mut q, mut qd) = ([0.0; MAX_COORDINATES], [0.0; MAX_COORDINATES]);
        let (q, qd) = (&mut q[..n], &mut qd[..n]);
        M::consistent_state(self.p, theta, 0.0, q, qd)?;
        Ok(self.work(q, u) - (M::potential_energy(self.p, q) - self.v0))
    }

    /// W(θ) per unit torque: Σ_j e_j Δφ_j with the relative joint angles φ_j = θ_j − θ_{j−1}.
    pub fn work_per_torque(&self, theta: f64, k: f64) -> Result<f64, DynamicsError> {
        Ok(self.stage(theta, &torques::<M>(1.0, k))?.work)
    }

    /// The speed ω² at θ for torque τ (ratio k); negative where the lift cannot reach θ.
    pub fn omega_squared(&self, theta: f64, tau: f64, k: f64) -> Result<f64, DynamicsError> {
        Ok(self.stage(theta, &torques::<M>(tau, k))?.omega_squared())
    }

    /// The lift's state at θ, or `None` where the bar would already have stopped.
    pub fn at(&self, theta: f64, tau: f64, k: f64) -> Result<Option<Point>, DynamicsError> {
        let stage = self.stage(theta, &torques::<M>(tau, k))?;
        let w2 = stage.omega_squared();
        if w2 < 0.0 {
            return Ok(None);
        }
        let omega = w2.sqrt();
        Ok(Some(Point {
            theta,
            omega,
            y: stage.y,
            v: stage.dy * omega,
        }))
    }
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;
    use crate::models::two_link_press::{self as press, Model};
    use crate::params::{BENCH_PRESS, SUBJECT, press_params};

    /// The bench press's lift, for the tests of this room.
    pub(in crate::analysis) fn lift(p: &press::Params) -> WorkEnergy<'_, Model> {
        WorkEnergy::<Model>::new(p, BENCH_PRESS.theta1_0_rad).unwrap()
    }

    /// 4000 angles from the start to full extension.
    pub(in crate::analysis) fn grid<'a>(
        l: &'a WorkEnergy<'_, Model>,
    ) -> impl Iterator<Item = f64> + 'a {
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
}

//! Activation: the level s in [0, 1] that scales a joint's active torque, held, or rising
//! from rest by first-order dynamics ds/dt = (S − s) / (τ_a (0.5 + 1.5 s)) towards the
//! excitation S (Winters 1995, as in De Groote et al. 2016, whose τ_a = 15 ms is the
//! default; `docs/parameters.md`).

use crate::model::{DynamicsError, OneDofModel};

/// The activation time constant τ_a of De Groote et al. 2016 (s).
pub const ACTIVATION_TIME_CONSTANT_S: f64 = 0.015;

/// How the activation evolves over a lift.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Activation {
    /// s held at the level from the start.
    Held(f64),
    /// s rising from 0 at t = 0 towards the excitation `level`, with time constant `tau_s`.
    FromRest { level: f64, tau_s: f64 },
}

impl Activation {
    /// The activation at `level`, held from the start or, `from_rest`, rising to it from rest
    /// with De Groote et al. 2016's time constant.
    pub fn at_level(level: f64, from_rest: bool) -> Activation {
        if from_rest {
            Activation::FromRest {
                level,
                tau_s: ACTIVATION_TIME_CONSTANT_S,
            }
        } else {
            Activation::Held(level)
        }
    }

    /// The excitation level, which must be in [0, 1] (and the time constant positive).
    pub fn check(&self) -> Result<(), String> {
        let level = match *self {
            Activation::Held(level) => level,
            Activation::FromRest { level, tau_s } => {
                if !(tau_s > 0.0 && tau_s.is_finite()) {
                    return Err(format!(
                        "the activation time constant must be a positive number of seconds, not {tau_s}"
                    ));
                }
                level
            }
        };
        if (0.0..=1.0).contains(&level) {
            Ok(())
        } else {
            Err(format!(
                "an activation level is a fraction of full effort in [0, 1], not {level}"
            ))
        }
    }

    /// The level the activation tends to.
    pub fn level(&self) -> f64 {
        match *self {
            Activation::Held(level) | Activation::FromRest { level, .. } => level,
        }
    }

    /// The time (s) the dynamics take from rest to s < S: with y = −ln(1 − s/S),
    /// t = τ_a ((0.5 + 1.5 S) y − 1.5 s), the exact integral of dt = τ_a (0.5 + 1.5 s)/(S − s) ds.
    pub fn time_to(&self, s: f64) -> f64 {
        match *self {
            Activation::Held(_) => 0.0,
            // No activation takes no time (and a level of 0 stays at 0).
            Activation::FromRest { .. } if s <= 0.0 => 0.0,
            Activation::FromRest { level, tau_s } => {
                let y = -(-s / level).ln_1p();
                tau_s * ((0.5 + 1.5 * level) * y - 1.5 * s)
            }
        }
    }

    /// s at time `t_s` (s) from rest.
    pub fn at(&self, t_s: f64) -> f64 {
        self.solve(t_s, None).s
    }

    /// s at `t_s`, with the y = −ln(1 − s/S) it solved for, by Newton's method on y from the
    /// `near` solution's tangent (or from the lower bound t/(τ (0.5 + 1.5 S))). The rise's
    /// time t(y) = τ ((0.5 + 1.5 S) y − 1.5 S (1 − e^{−y})) is increasing and convex, so
    /// Newton's steps from any start not below the bound land right of the root after at
    /// most one and then fall monotonically on it. A step δ leaves an error of about
    /// t''/(2t') δ², which ends the iteration once it is below rounding.
    fn solve(&self, t_s: f64, near: Option<Rise>) -> Rise {
        match *self {
            Activation::Held(level) => Rise::at_rest(level),
            Activation::FromRest { level, tau_s } => {
                if level == 0.0 || t_s <= 0.0 {
                    return Rise::at_rest(0.0);
                }
                let a = 0.5 + 1.5 * level;
                let target = t_s / tau_s;
                // Past y = 40, e^{−y} < 5e-18: the rise is complete to rounding, and the root
                // of t(y) is where its linear part meets the target.
                let saturated = (target + 1.5 * level) / a;
                if saturated > 40.0 {
                    return Rise {
                        t_s,
                        s: level,
                        y: saturated,
                        dy_dt: 1.0 / (a * tau_s),
                    };
                }
                // The root lies in [t/(τ a), the saturated root] (t ≤ τ a y, and t(y) lies above
                // its linear asymptote), at most 0.75 wide. The last instant's tangent of the
                // concave y(t) lies above the root, but a long step forward can take it far past
                // the asymptote, where the curvature the stop rule reads is nothing: clamped.
                let below = target / a;
                let tangent = |r: Rise| r.y + (t_s - r.t_s) * r.dy_dt;
                let mut y = near.map_or(below, |r| tangent(r).clamp(below, saturated));
                let mut slope = a;
                for _ in 0..60 {
                    let curvature = 1.5 * level * (-y).exp();
                    let g = a * y - (1.5 * level - curvature) - target;
                    slope = a - curvature;
                    let step = g / slope;
                    y -= step;
                    let scale = y.abs().max(1e-300);
                    if step.abs() <= 1e-15 * scale
                        || 0.5 * curvature * step * step / slope <= 1e-17 * scale
                    {
                        break;
                    }
                }
                Rise {
                    t_s,
                    s: -level * (-y).exp_m1(),
                    y,
                    dy_dt: 1.0 / (slope * tau_s),
                }
            }
        }
    }
}

/// One solved instant of a rise: the time (s), the activation, y = −ln(1 − s/S) and dy/dt
/// (1/s) there, the tangent the next instant's solve starts from.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Rise {
    t_s: f64,
    s: f64,
    y: f64,
    dy_dt: f64,
}

impl Rise {
    /// A level that does not change (held, or zero).
    fn at_rest(s: f64) -> Rise {
        Rise {
            t_s: 0.0,
            s,
            y: 0.0,
            dy_dt: 0.0,
        }
    }
}

/// An activation on a lift's clock: the rise's time at the lift's t = 0 (`lead_s`), and the
/// last instant solved, from whose tangent the next solve starts (a solver's right-hand
/// sides come at nearby times, so that one or two Newton steps do; the same instant again,
/// as a step's end and its events ask, takes none). The instant is kept with the activation
/// it was solved for, so that a clock whose activation is replaced solves afresh. Two clocks
/// are equal when their activation and lead are: the cache is not part of what they are.
#[derive(Debug, Clone)]
pub struct Clock {
    pub activation: Activation,
    pub lead_s: f64,
    last: std::cell::Cell<Option<(Activation, Rise)>>,
}

impl PartialEq for Clock {
    fn eq(&self, other: &Clock) -> bool {
        self.activation == other.activation && self.lead_s == other.lead_s
    }
}

impl Clock {
    pub fn new(activation: Activation) -> Clock {
        Clock {
            activation,
            lead_s: 0.0,
            last: std::cell::Cell::new(None),
        }
    }

    /// The activation at the lift's time `t_s` (s).
    pub fn at(&self, t_s: f64) -> f64 {
        if let Activation::Held(level) = self.activation {
            return level;
        }
        let t = t_s + self.lead_s;
        let last = (self.last.get())
            .filter(|(a, _)| *a == self.activation)
            .map(|(_, r)| r);
        if let Some(r) = last.filter(|r| r.t_s == t) {
            return r.s;
        }
        let r = self.activation.solve(t, last);
        self.last.set(Some((self.activation, r)));
        r.s
    }
}

/// The activation's time (s) at which the bar of a one-degree-of-freedom chain, at rest at
/// `theta0`, first leaves its support under the law `inputs(s, q, q̇, u)` at activation s:
/// the least s at which the bar's acceleration at rest is upward (bisection on s), and the
/// rise's time to it. Until then the support (the chest, the rack) carries the bar. Where even
/// the excitation's level does not lift it, the time at which s is within 10⁻¹² of the level:
/// the bar then falls, a failed lift. A held activation starts at once (0).
pub fn lift_off<M: OneDofModel>(
    p: &M::Params,
    theta0: f64,
    activation: &Activation,
    inputs: impl Fn(f64, &[f64], &[f64], &mut [f64]),
) -> Result<f64, DynamicsError> {
    if let Activation::Held(_) = activation {
        return Ok(0.0);
    }
    let (q, qd) = M::state_at(p, theta0, 0.0)?;
    let mut u = vec![0.0; M::INPUTS.len()];
    let mut rises = |s: f64| {
        inputs(s, &q, &qd, &mut u);
        let alpha = M::independent_acceleration(p, &q, &qd, &u);
        M::endpoint_acceleration(p, &q, &qd, alpha)[1] >= 0.0
    };
    let level = activation.level();
    let s = if !rises(level) {
        level * (1.0 - 1e-12)
    } else if rises(0.0) {
        0.0
    } else {
        let (mut lo, mut hi) = (0.0, level);
        while hi - lo > 1e-13 * level {
            let mid = 0.5 * (lo + hi);
            if rises(mid) { hi = mid } else { lo = mid }
        }
        hi
    };
    Ok(activation.time_to(s))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_clock_agrees_with_a_cold_solve() {
        let a = Activation::FromRest {
            level: 0.8,
            tau_s: 0.02,
        };
        let mut clock = Clock::new(a);
        clock.lead_s = 0.01;
        for t in [
            0.0, 0.3, 1e-4, 0.05, 0.049, 2.0, 0.0005, 0.0005, -0.02, 1e-9,
        ] {
            assert!((clock.at(t) - a.at(t + 0.01)).abs() < 1e-15, "at {t}");
        }
        // A long step forward from the rise's steepest part, past where the tangent leaves
        // the root's bracket; and a clock whose activation is replaced.
        let steep = Clock::new(Activation::FromRest {
            level: 1.0,
            tau_s: 0.015,
        });
        for t in [1e-9, 21.3 * 0.015, 1e-9, 25.0 * 0.015] {
            let cold = steep.activation.at(t);
            assert!((steep.at(t) - cold).abs() <= 1e-16, "at {t}");
        }
        let mut replaced = steep.clone();
        replaced.activation = Activation::Held(0.3);
        assert_eq!(replaced.at(25.0 * 0.015), 0.3);
        // A solver's times: nearby, mostly forward, each asked again at a step's end.
        for i in 0..2000 {
            let t = 1e-4 * i as f64 + 3e-5 * ((i % 7) as f64);
            for _ in 0..2 {
                assert!((clock.at(t) - a.at(t + 0.01)).abs() < 1e-15, "at {t}");
            }
        }
    }

    #[test]
    fn the_rise_solves_its_own_equation() {
        let a = Activation::FromRest {
            level: 0.9,
            tau_s: ACTIVATION_TIME_CONSTANT_S,
        };
        // s(t) inverts t(s), and ds/dt is the dynamics' right-hand side.
        for i in 1..200 {
            let t = i as f64 * 1e-3;
            let s = a.at(t);
            assert!((a.time_to(s) - t).abs() < 1e-13, "at {t}: {s}");
            let h = 1e-7;
            let rate = (a.at(t + h) - a.at(t - h)) / (2.0 * h);
            let rhs = (0.9 - s) / (ACTIVATION_TIME_CONSTANT_S * (0.5 + 1.5 * s));
            assert!(
                (rate - rhs).abs() < 1e-5 * rhs.max(1e-3),
                "at {t}: {rate} vs {rhs}"
            );
        }
        assert_eq!(a.at(0.0), 0.0);
        assert!(a.at(1.0) < 0.9 && a.at(1.0) > 0.9 - 1e-12);
        // Past y = 40 the rise is complete to rounding, on either side of that switch, and
        // the solve's y is its linear root there.
        let switch = ACTIVATION_TIME_CONSTANT_S * (40.0 * (0.5 + 1.5 * 0.9) - 1.5 * 0.9);
        for t in [switch * (1.0 - 1e-9), switch * (1.0 + 1e-9), 5.0] {
            assert_eq!(a.at(t), 0.9, "at {t}");
        }
        let y = a.solve(switch * (1.0 + 1e-9), None).y;
        assert!((y - 40.0).abs() < 1e-6, "{y}");
        assert!(Activation::Held(1.2).check().is_err());
        let off = Activation::FromRest {
            level: 0.0,
            tau_s: 0.015,
        };
        assert_eq!((off.at(0.3), off.time_to(0.0)), (0.0, 0.0));
        assert!(
            Activation::FromRest {
                level: 0.5,
                tau_s: 0.0
            }
            .check()
            .is_err()
        );
    }
}

//! Activation: the level s in [0, 1] that scales a joint's active torque, held, or rising
//! from rest by first-order dynamics ds/dt = (S − s) / (τ_a (0.5 + 1.5 s)) towards the
//! excitation S (Winters 1995, as in De Groote et al. 2016, whose τ_a = 15 ms is the
//! default; `docs/parameters.md`).

use std::cell::Cell;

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

    /// s at `t_s`, with the y = −ln(1 − s/S) it solved for, by Halley's method on
    /// g(y) = t(y)/τ − t/τ = a y − 1.5 S (1 − e^{−y}) − t/τ (a = 0.5 + 1.5 S), from the
    /// `near` solution's second-order Taylor polynomial (or from the lower bound t/(τ a)).
    /// g is increasing and convex; each step needs one exponential, which also gives g′ and
    /// g″, and leaves an error of about K δ³ for a step δ (K = g″²/(4g′²) + g″/(6g′)),
    /// which ends the iteration once it is below rounding: from a solver's nearby instant,
    /// one step.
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
                        d2y_dt2: 0.0,
                    };
                }
                // The root lies in [t/(τ a), the saturated root] (t ≤ τ a y, and t(y) lies above
                // its linear asymptote), at most 0.75 wide; a prediction from far off (a long
                // step forward from the rise's steep start) is clamped into it.
                let below = target / a;
                let predict = |r: Rise| {
                    let d = t_s - r.t_s;
                    r.y + d * (r.dy_dt + 0.5 * d * r.d2y_dt2)
                };
                let mut y = near.map_or(below, |r| predict(r).clamp(below, saturated));
                // e^{−y} − 1 by exp_m1 early in the rise, which keeps g and s accurate there;
                // past y = 1/2 (e^{−y} < 0.61) the cheaper exp loses nothing.
                let (mut slope, mut curvature, mut em1, mut step) = (a, 0.0, 0.0, f64::INFINITY);
                for _ in 0..60 {
                    em1 = if y > 0.5 {
                        (-y).exp() - 1.0
                    } else {
                        (-y).exp_m1()
                    };
                    curvature = 1.5 * level * (1.0 + em1);
                    let g = a * y + 1.5 * level * em1 - target;
                    slope = a - curvature;
                    let halley = 2.0 * slope * slope - g * curvature;
                    step = if halley > 0.0 {
                        2.0 * g * slope / halley
                    } else {
                        g / slope
                    };
                    y -= step;
                    let scale = y.abs().max(1e-300);
                    let k = curvature * (curvature / (4.0 * slope * slope) + 1.0 / (6.0 * slope));
                    if step.abs() <= 1e-15 * scale || k * step.abs().powi(3) <= 1e-17 * scale {
                        break;
                    }
                }
                // e^{−y} − 1 at the root from the last step's, e^{−y} having grown by e^δ − 1
                // (a series to δ³, below 4e-18 off for |δ| < 1e-4).
                let s = if step.abs() < 1e-4 {
                    let grown = step * (1.0 + step * (0.5 + step / 6.0));
                    -level * (em1 + (1.0 + em1) * grown)
                } else {
                    -level * (-y).exp_m1()
                };
                let dy_dt = 1.0 / (slope * tau_s);
                Rise {
                    t_s,
                    s,
                    y,
                    dy_dt,
                    d2y_dt2: -curvature * dy_dt * dy_dt / slope,
                }
            }
        }
    }
}

/// One solved instant of a rise: the time (s), the activation, y = −ln(1 − s/S), dy/dt
/// (1/s) and d²y/dt² (1/s²) there, the Taylor polynomial the next instant's solve starts
/// from.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Rise {
    t_s: f64,
    s: f64,
    y: f64,
    dy_dt: f64,
    d2y_dt2: f64,
}

impl Rise {
    /// A level that does not change (held, or zero).
    fn at_rest(s: f64) -> Rise {
        Rise {
            t_s: 0.0,
            s,
            y: 0.0,
            dy_dt: 0.0,
            d2y_dt2: 0.0,
        }
    }
}

/// An activation on a lift's clock: the rise's time at the lift's t = 0 (`lead_s`), and the
/// last instant solved, from whose Taylor polynomial the next solve starts (a solver's
/// right-hand sides come at nearby times, so that one Halley step does; the same instant again,
/// as a step's end and its events ask, takes none). The instant is kept with the activation
/// it was solved for, so that a clock whose activation is replaced solves afresh. Two clocks
/// are equal when their activation and lead are: the cache is not part of what they are.
#[derive(Debug, Clone)]
pub struct Clock {
    pub activation: Activation,
    pub lead_s: f64,
    last: Last,
}

/// The last instant solved and the excitation and time constant it was solved for, each in a
/// cell of its own: read and written a right-hand side at a time, a struct copied whole
/// through a cell was a tenth of a lift from rest, its stores and loads of unequal widths
/// stalling the processor (`docs/performance.md`). An empty cache has a NaN level.
#[derive(Debug, Clone)]
struct Last {
    level: Cell<f64>,
    tau_s: Cell<f64>,
    t_s: Cell<f64>,
    s: Cell<f64>,
    y: Cell<f64>,
    dy_dt: Cell<f64>,
    d2y_dt2: Cell<f64>,
}

impl Last {
    fn empty() -> Last {
        Last {
            level: Cell::new(f64::NAN),
            tau_s: Cell::new(f64::NAN),
            t_s: Cell::new(0.0),
            s: Cell::new(0.0),
            y: Cell::new(0.0),
            dy_dt: Cell::new(0.0),
            d2y_dt2: Cell::new(0.0),
        }
    }

    /// The instant, where it was solved for the rise of `level` and `tau_s`.
    fn of(&self, level: f64, tau_s: f64) -> Option<Rise> {
        (self.level.get() == level && self.tau_s.get() == tau_s).then(|| Rise {
            t_s: self.t_s.get(),
            s: self.s.get(),
            y: self.y.get(),
            dy_dt: self.dy_dt.get(),
            d2y_dt2: self.d2y_dt2.get(),
        })
    }

    fn set(&self, level: f64, tau_s: f64, r: Rise) {
        self.level.set(level);
        self.tau_s.set(tau_s);
        self.t_s.set(r.t_s);
        self.s.set(r.s);
        self.y.set(r.y);
        self.dy_dt.set(r.dy_dt);
        self.d2y_dt2.set(r.d2y_dt2);
    }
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
            last: Last::empty(),
        }
    }

    /// The activation at the lift's time `t_s` (s).
    pub fn at(&self, t_s: f64) -> f64 {
        let Activation::FromRest { level, tau_s } = self.activation else {
            return self.activation.level();
        };
        let t = t_s + self.lead_s;
        let last = self.last.of(level, tau_s);
        if let Some(r) = last.filter(|r| r.t_s == t) {
            return r.s;
        }
        let r = self.activation.solve(t, last);
        self.last.set(level, tau_s, r);
        r.s
    }
}

/// The activation's time (s) at which the bar of a one-degree-of-freedom chain, at rest at
/// `theta0`, first leaves its support under the law `inputs(s, q, q̇, u)` at activation s:
/// the least s at which the bar's acceleration at rest is upward (bisection on s), taken 1e-9
/// of it higher, and the rise's time to it. The margin makes the lift's first instant, which
/// recomputes s from that time and the acceleration along the simulator's own path, each to
/// rounding, find the bar lifting rather than balanced to rounding (which had the lift not
/// start, or start with a vanishing acceleration and a first trial step of 10¹¹ s, at a few
/// loads). Until then the support (the chest, the rack) carries the bar. Where even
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
        M::endpoint_acceleration(p, &q, &qd, alpha)[1] > 0.0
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
        (hi * (1.0 + 1e-9)).min(level * (1.0 - 1e-12))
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
        // Early in the rise, to rounding of s itself: for S = 1, t/τ = 2y − 1.5 s is
        // 0.5 s + s² + (2/3) s³ + s⁴/2 + …, where y = −ln(1 − s).
        let full = Activation::FromRest {
            level: 1.0,
            tau_s: 0.015,
        };
        for t in [1e-12, 1e-9, 1e-7] {
            let s = full.at(t);
            let series = s * (0.5 + s * (1.0 + s * (2.0 / 3.0 + 0.5 * s)));
            let x = t / 0.015;
            assert!((series - x).abs() <= 1e-15 * x, "at {t}: {s}");
        }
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

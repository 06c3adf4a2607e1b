//! Statics along the lift: the equilibrium torques (19)–(21) against the bar's height, and
//! the critical grip d* below which τ1,eq has a local maximum on the way up (the static
//! origin of the sticking region). Generic over any `OneDofModel`.

use thiserror::Error;

use crate::actuation::torques;
use crate::model::{DynamicsError, OneDofModel};
use crate::numeric::search::{Width, bisect, golden, illinois};

/// One point of a statics curve: torques in N·m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticPoint {
    pub theta: f64,
    /// The bar's height (m).
    pub y: f64,
    /// τ1,eq with τ2 = k τ1, and that τ2.
    pub tau1: f64,
    pub tau2: f64,
    /// τ2,eq with τ1 = 0 (21).
    pub tau2_alone: f64,
}

/// The curve at `n` angles from `theta0` to full extension (both included), with any
/// muscles slack (zero tension).
pub fn curve<M: OneDofModel>(
    p: &M::Params,
    theta0: f64,
    k: f64,
    n: usize,
) -> Result<Vec<StaticPoint>, DynamicsError> {
    let end = M::end_angle(p)?;
    let slack = vec![0.0; M::INPUTS.len()];
    let points = (0..n)
        .map(|i| {
            let theta = theta0 + (end - theta0) * i as f64 / (n - 1).max(1) as f64;
            let (q, qd) = M::state_at(p, theta, 0.0)?;
            let (x, _) = M::endpoint_motion(p, &q, &qd);
            let tau1 = M::static_torque_ratio(p, &q, &slack, k);
            Ok(StaticPoint {
                theta,
                y: x[1],
                tau1,
                tau2: k * tau1,
                tau2_alone: M::static_other_alone(p, &q, &slack),
            })
        })
        .collect::<Result<Vec<_>, DynamicsError>>()?;
    let mut lever = Lever::<M>::new(p, k);
    for pt in &points {
        lever.check(pt.theta, pt.tau1)?;
    }
    Ok(points)
}

/// The sign of the lever along a curve: by virtual work τ1,eq = (dV/dθ) / (dW₁/dθ), with
/// dW₁/dθ the power of the unit torques (1, k) at unit rate; where that lever changes sign,
/// τ1,eq passes through infinity and no equilibrium holds the bar there.
struct Lever<'p, M: OneDofModel> {
    p: &'p M::Params,
    unit: Vec<f64>,
    sign: Option<f64>,
}

impl<'p, M: OneDofModel> Lever<'p, M> {
    fn new(p: &'p M::Params, k: f64) -> Self {
        Lever {
            p,
            unit: torques::<M>(1.0, k),
            sign: None,
        }
    }

    /// The next point of the curve, at θ, where a value of it (τ1,eq or its slope) is
    /// `value`: an error where the lever's sign changes or the value is not finite.
    fn check(&mut self, theta: f64, value: f64) -> Result<(), DynamicsError> {
        let (q, qd) = M::state_at(self.p, theta, 1.0)?;
        let sign = M::actuator_power(self.p, &q, &qd, &self.unit).signum();
        if self.sign.is_some_and(|s| s != sign) || !value.is_finite() {
            return Err(DynamicsError::Unsupported {
                why: "with this torque ratio no static equilibrium holds the bar at some \
                      height: there the two torques' effects on the bar cancel and τ1,eq \
                      passes through infinity",
            });
        }
        self.sign = Some(sign);
        Ok(())
    }
}

/// Whether τ1,eq rises to an interior local maximum and falls again on the way up.
pub fn has_local_maximum<M: OneDofModel>(
    p: &M::Params,
    theta0: f64,
    k: f64,
) -> Result<bool, DynamicsError> {
    let c = curve::<M>(p, theta0, k, 4001)?;
    Ok(interior_maxima(&c).next().is_some())
}

/// The points of a curve where τ1,eq is above both neighbours.
pub fn interior_maxima(c: &[StaticPoint]) -> impl Iterator<Item = &StaticPoint> {
    c.windows(3)
        .filter(|w| w[1].tau1 > w[0].tau1 && w[1].tau1 > w[2].tau1)
        .map(|w| &w[1])
}

/// Why no critical grip was found; `E` is the error of the parameters at a grip.
#[derive(Debug, Error)]
pub enum GripError<E: std::error::Error + 'static> {
    /// The parameters at a grip of the search could not be built.
    #[error(transparent)]
    Params(E),
    /// The statics at a grip of the search could not be evaluated.
    #[error("at d = {d_m} m: {source}")]
    Statics { d_m: f64, source: DynamicsError },
    /// The lower end of the search has no local maximum.
    #[error("τ1,eq has no local maximum even at d = {0} m; no critical grip in range")]
    NoMaximum(f64),
    /// The upper end of the search still has one.
    #[error("τ1,eq still has a local maximum at d = {0} m; no critical grip in range")]
    StillMaximum(f64),
    /// The statics gave a value that is not a number inside the search.
    #[error("the statics are not a number at a grip inside the search; no critical grip found")]
    NotANumber,
}

/// How plainly τ1,eq has an interior local maximum on the way up (N·m/rad): over every rise
/// followed later by a fall, the largest min(rise slope, −fall slope). Positive exactly
/// where there is such a maximum, and continuous in the parameters, so that the critical
/// grip is its root. From a 200-point grid of central differences, the best pair's two
/// slopes refined by golden section.
pub fn maximum_strength<M: OneDofModel>(
    p: &M::Params,
    theta0: f64,
    k: f64,
) -> Result<f64, DynamicsError> {
    const N: usize = 200;
    let end = M::end_angle(p)?;
    let slack = vec![0.0; M::INPUTS.len()];
    let (from, to) = (theta0 + 1e-4 * (end - theta0), end - 1e-4 * (end - theta0));
    let h = 1e-6 * (end - theta0);
    let at = |i: usize| from + (to - from) * i as f64 / N as f64;
    let torque = |theta: f64| -> Result<f64, DynamicsError> {
        let (q, _) = M::state_at(p, theta, 0.0)?;
        Ok(M::static_torque_ratio(p, &q, &slack, k))
    };
    let slope =
        |theta: f64| Ok::<_, DynamicsError>((torque(theta + h)? - torque(theta - h)?) / (2.0 * h));
    let mut lever = Lever::<M>::new(p, k);
    let mut slopes = Vec::with_capacity(N + 1);
    for i in 0..=N {
        let s = slope(at(i))?;
        lever.check(at(i), s)?;
        slopes.push(s);
    }
    // The steepest fall from each point on, then the best rise–fall pair.
    let mut fall_after = vec![(N, f64::INFINITY); N + 1];
    for j in (0..N).rev() {
        let next = (j + 1, slopes[j + 1]);
        fall_after[j] = if next.1 < fall_after[j + 1].1 {
            next
        } else {
            fall_after[j + 1]
        };
    }
    let (rise, fall) = (0..N)
        .map(|i| (i, fall_after[i].0))
        .max_by(|a, b| {
            let strength = |(i, j): (usize, usize)| slopes[i].min(-slopes[j]);
            strength(*a).total_cmp(&strength(*b))
        })
        .unwrap_or((0, N));
    let step = (to - from) / N as f64;
    let cells = |i: usize| ((at(i) - step).max(from), (at(i) + step).min(to));
    let width = 1e-9 * (end - theta0);
    let steepest_rise = golden(slope, cells(rise), (at(rise), slopes[rise]), width)?.value;
    let fall_slope = |t: f64| Ok::<_, DynamicsError>(-slope(t)?);
    let steepest_fall = golden(fall_slope, cells(fall), (at(fall), -slopes[fall]), width)?.value;
    Ok(steepest_rise.min(steepest_fall))
}

/// The grips the critical grip is searched between (m): from a hand beside the shoulder to
/// wider than any lifter's, as `liftchain critical-grip`, the sweeps and `paper` search.
pub const GRIPS: (f64, f64) = (0.05, 0.5);

/// The critical grip d*: the grip where the strength of τ1,eq's local maximum
/// (`maximum_strength`) crosses zero — below it τ1,eq has a local maximum on the way up — by
/// the Illinois method on d to 1e-9 m, between `lo` and `hi`. Where the statics are not
/// defined at `hi` (the start posture cannot reach the track, or τ1,eq passes through
/// infinity), the search ends instead at the widest grip, to 1e-6 m, where they are.
/// `with_d` gives the model's parameters at a grip.
pub fn critical_grip<M: OneDofModel, E: std::error::Error + 'static>(
    with_d: impl Fn(f64) -> Result<M::Params, E>,
    theta0: f64,
    k: f64,
    (lo, hi): (f64, f64),
) -> Result<f64, GripError<E>> {
    let strength = |d_m: f64| -> Result<f64, GripError<E>> {
        let p = with_d(d_m).map_err(GripError::Params)?;
        maximum_strength::<M>(&p, theta0, k).map_err(|source| GripError::Statics { d_m, source })
    };
    let at_lo = strength(lo)?;
    if at_lo <= 0.0 {
        return Err(GripError::NoMaximum(lo));
    }
    let (hi, at_hi) = match strength(hi) {
        Ok(s) => (hi, s),
        // Undefined at `hi` (the statics, or the grip itself out of the chain's reach): the
        // widest grip where the strength is defined, kept from the probe that found it.
        Err(_) => {
            let mut widest = (lo, at_lo);
            let defined = bisect((lo, hi), Width::Absolute(1e-6), |d| {
                let s = strength(d);
                if let Ok(s) = s {
                    widest = (d, s);
                }
                Ok::<_, GripError<E>>(s.is_err())
            })?;
            debug_assert_eq!(widest.0, defined.lo);
            widest
        }
    };
    if at_hi > 0.0 {
        return Err(GripError::StillMaximum(hi));
    }
    illinois(strength, (lo, hi), (at_lo, at_hi), 1e-9)?.ok_or(GripError::NotANumber)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::two_link_press::{self as press, Model};
    use crate::params::{BENCH_PRESS, ParamsError, SUBJECT, Scenario, press_params};

    fn at_d(d: f64) -> Result<press::Params, ParamsError> {
        press_params(
            &Scenario {
                d_m: d,
                ..BENCH_PRESS
            },
            &SUBJECT,
        )
    }

    #[test]
    fn the_curve_is_the_static_torque_along_the_track() {
        let p = at_d(0.25).unwrap();
        let c = curve::<Model>(&p, BENCH_PRESS.theta1_0_rad, -0.5, 50).unwrap();
        assert_eq!(c.len(), 50);
        assert!(
            c.windows(2).all(|w| w[1].y > w[0].y),
            "heights rise along the lift"
        );
        for s in &c {
            let (q, _) = press::consistent_state(&p, s.theta, 0.0).unwrap();
            // (19) with τ2 = kτ1 is satisfied by the pair.
            let u = press::Inputs {
                tau1: 0.0,
                tau2: s.tau2,
            };
            assert!(
                (press::static_torque(&p, &q, &u) - s.tau1).abs() < 1e-9 * s.tau1.abs().max(1.0)
            );
        }
    }

    #[test]
    fn a_ratio_whose_torques_cancel_at_some_height_has_no_curve() {
        // τ2 = 2τ1: the elbow flexor's effect on the bar cancels the shoulder's on the way
        // up, where τ1,eq flips sign through infinity; τ2 = 4τ1 never cancels (both
        // extensors, τ1,eq negative all the way).
        let p = at_d(0.25).unwrap();
        let theta0 = BENCH_PRESS.theta1_0_rad;
        let e = curve::<Model>(&p, theta0, 2.0, 400).unwrap_err();
        assert!(e.to_string().contains("passes through infinity"), "{e}");
        let c = curve::<Model>(&p, theta0, 4.0, 400).unwrap();
        assert!(c.iter().all(|pt| pt.tau1 < 0.0 && pt.tau1.is_finite()));
    }

    #[test]
    fn the_critical_grip_separates_grips_with_and_without_a_maximum() {
        let theta0 = BENCH_PRESS.theta1_0_rad;
        for k in [0.0, -0.5] {
            let d = critical_grip::<Model, _>(at_d, theta0, k, (0.05, 0.5)).unwrap();
            assert!(has_local_maximum::<Model>(&at_d(d - 1e-4).unwrap(), theta0, k).unwrap());
            assert!(!has_local_maximum::<Model>(&at_d(d + 1e-4).unwrap(), theta0, k).unwrap());
        }
        // A search reaching past the track's reach (0.9 m) ends where the start can reach it,
        // and finds the same grip.
        let wide = critical_grip::<Model, _>(at_d, theta0, 0.0, (0.05, 0.9)).unwrap();
        let narrow = critical_grip::<Model, _>(at_d, theta0, 0.0, (0.05, 0.5)).unwrap();
        assert!((wide - narrow).abs() <= 1e-8, "{wide} vs {narrow}");
        // The elbow's share lowers d*.
        let d0 = critical_grip::<Model, _>(at_d, theta0, 0.0, (0.05, 0.5)).unwrap();
        let d5 = critical_grip::<Model, _>(at_d, theta0, -0.5, (0.05, 0.5)).unwrap();
        assert!(d5 < d0, "{d5} vs {d0}");
    }
}

//! The lift under constant joint torques without step-by-step integration: the work–energy
//! balance gives ω(θ) at every angle, the time is the quadrature t(θ) = ∫ dθ/ω, and the
//! events are roots of known functions of θ. The result is the same `Lift` the ODE path
//! gives, samples every `sample_dt_s` and the located events included.
//!
//! The quadrature runs in σ = √(θ − θ0), which takes the start's 1/√ singularity (ω² grows
//! linearly from rest) into a smooth integrand 2σ/ω; a lift that stops is split at its
//! middle and its second half runs in √(θ_stop − θ), for the same singularity at the stop.
//! Each half is covered by adaptive panels of 16-point Chebyshev interpolants
//! (`numeric::chebyshev`), split until the series' tail is below `TIME_RTOL` of its scale;
//! the interpolants' antiderivatives give t(σ) anywhere, inverted by safeguarded Newton
//! steps at the sample times, where the panel's interpolants of the bar's velocity and height
//! and of the work give the sample; the start, the end and the extrema are the balance's own.

use super::work_energy::{MAX_COORDINATES, Stage, WorkEnergy};
use crate::actuation::check_constant;
use crate::model::{DynamicsError, OneDofModel};
use crate::numeric::chebyshev::{POINTS, Series, points};
use crate::numeric::search::{golden, illinois};
use crate::simulate::{Lift, Options, Outcome, Sample, SimulationError};

/// The panels' accuracy: the last coefficients of the integrand's series below this fraction
/// of its scale, or the panel's time below `TIME_ATOL_S` off. The time is then right to
/// ~1e-12 s over a lift, far below what moves a sample's velocity by 1e-7.
const TIME_RTOL: f64 = 1e-11;

/// The absolute bound on a panel's time error (s): near the start, where W − ΔV is a
/// difference of energies ~10⁴ times larger, rounding keeps the series' tail above
/// `TIME_RTOL`, but the panels there are so short that their time is right regardless.
const TIME_ATOL_S: f64 = 1e-13;

/// The narrowest panel, as a fraction of its half's σ-length.
const FLOOR: f64 = 1e-6;

/// The most panels one lift may take; a lift needing more runs into a posture the balance
/// cannot follow smoothly (it does not happen in a lift that starts).
const MAX_PANELS: usize = 2000;

/// Within this fraction of the lift's angle of the start or the stop, W − ΔV is taken as
/// the integral of its slope (`Quadrature::surplus_from`) rather than the difference.
const NEAR: f64 = 1e-3;

/// The grid in σ on which the balance W − ΔV is scanned for the bar stopping, every local
/// minimum refined by golden section: a dip narrower than a cell (at most 3 % of the lift's
/// angle) is not physical for links of arm length.
const STOP_GRID: usize = 64;

/// The points per panel at which the derivative of the bar velocity's interpolant is read
/// for the velocity's extrema.
const EXTREMA_READS: usize = 64;

/// How θ runs over one half of the lift as σ increases with time.
#[derive(Debug, Clone, Copy)]
enum Half {
    /// θ = θ0 + σ², σ ∈ [0, length].
    FromStart { theta0: f64, length: f64 },
    /// θ = θ_stop − (length − σ)², σ ∈ [0, length]: to the angle where the bar stops.
    ToStop { theta_stop: f64, length: f64 },
}

impl Half {
    /// The end where ω = 0 and W − ΔV vanishes: the start or the stop.
    fn singular_end(self) -> f64 {
        match self {
            Half::FromStart { theta0, .. } => theta0,
            Half::ToStop { theta_stop, .. } => theta_stop,
        }
    }

    /// θ(σ) − the singular end, exactly: σ² or −(length − σ)².
    fn offset(self, sigma: f64) -> f64 {
        match self {
            Half::FromStart { .. } => sigma * sigma,
            Half::ToStop { length, .. } => -(length - sigma) * (length - sigma),
        }
    }

    fn length(self) -> f64 {
        match self {
            Half::FromStart { length, .. } | Half::ToStop { length, .. } => length,
        }
    }

    /// θ(σ) and dθ/dσ.
    fn theta(self, sigma: f64) -> (f64, f64) {
        match self {
            Half::FromStart { theta0, .. } => (theta0 + sigma * sigma, 2.0 * sigma),
            Half::ToStop { theta_stop, length } => {
                let r = length - sigma;
                (theta_stop - r * r, 2.0 * r)
            }
        }
    }

    /// σ(θ), the inverse of `theta`, clamped to the half.
    fn sigma(self, theta: f64) -> f64 {
        let s = match self {
            Half::FromStart { theta0, .. } => (theta - theta0).max(0.0).sqrt(),
            Half::ToStop { theta_stop, length } => length - (theta_stop - theta).max(0.0).sqrt(),
        };
        s.clamp(0.0, self.length())
    }
}

/// The balance at one point of a panel.
#[derive(Debug, Clone, Copy, Default)]
struct Node {
    /// dt/dσ (s), the bar's velocity (m/s) and height (m), the inputs' work (J).
    rate: f64,
    speed: f64,
    height: f64,
    work: f64,
}

/// One accepted panel: σ ∈ [a, b] of a half, the time at its start, and the interpolants of
/// dt/dσ (and its antiderivative), the bar's velocity and height and the inputs' work over
/// x ∈ [−1, 1].
struct Panel {
    half: Half,
    a: f64,
    b: f64,
    t0: f64,
    time: Series,
    rate: Series,
    speed: Series,
    height: Series,
    work: Series,
}

impl Panel {
    fn sigma(&self, x: f64) -> f64 {
        0.5 * (self.a + self.b) + 0.5 * (self.b - self.a) * x
    }

    fn x(&self, sigma: f64) -> f64 {
        ((2.0 * sigma - self.a - self.b) / (self.b - self.a)).clamp(-1.0, 1.0)
    }

    /// The lift's sample at x, at the time t there, from the interpolants (each as accurate
    /// as the panel's time, ~1e-11 of its scale): ω = (dθ/dσ) / (dt/dσ).
    fn sample(&self, x: f64, t: f64) -> Sample {
        let (theta, dtheta) = self.half.theta(self.sigma(x));
        Sample {
            t_s: t,
            theta_rad: theta,
            omega_rad_s: dtheta / self.rate.at(x),
            y_m: self.height.at(x),
            v_mps: self.speed.at(x),
            work_j: self.work.at(x),
            law_states: Vec::new(),
        }
    }

    /// The time at x.
    fn t(&self, x: f64) -> f64 {
        self.t0 + 0.5 * (self.b - self.a) * self.time.at(x)
    }

    /// The x ∈ [−1, 1] where the time is t (t within the panel), by Newton steps on the
    /// interpolant from `guess`, kept inside a bracket that each step narrows.
    fn solve(&self, t: f64, guess: f64) -> f64 {
        let h = 0.5 * (self.b - self.a);
        let (mut lo, mut hi) = (-1.0, 1.0);
        let mut x = guess.clamp(lo, hi);
        // Newton converges quadratically on the smooth, increasing interpolant: a handful of
        // steps; the bound only guards against a step that bounces.
        for _ in 0..50 {
            let r = self.t(x) - t;
            if r.abs() <= 2.0 * f64::EPSILON * t {
                return x;
            }
            if r > 0.0 {
                hi = x
            } else {
                lo = x
            }
            let mut next = x - r / (h * self.rate.at(x));
            if !(next > lo && next < hi) {
                next = 0.5 * (lo + hi);
            }
            // 1e-13 of the panel in x: the time off by ~1e-14 s.
            if (next - x).abs() <= 1e-13 {
                return next;
            }
            x = next;
        }
        x
    }
}

/// The rest the lift is built from: the balance, the inputs and the panels.
struct Quadrature<'w, 'a, M: OneDofModel> {
    balance: &'w WorkEnergy<'a, M>,
    u: &'w [f64],
    panels: Vec<Panel>,
    evaluations: usize,
}

impl<M: OneDofModel> Quadrature<'_, '_, M> {
    fn stage(&mut self, theta: f64) -> Result<Stage, DynamicsError> {
        self.evaluations += 1;
        self.balance.stage(theta, self.u)
    }

    /// The balance's surplus W − ΔV (J) at θ: negative where the bar cannot get.
    fn surplus(&mut self, theta: f64) -> Result<f64, DynamicsError> {
        self.evaluations += 1;
        self.balance.surplus(theta, self.u)
    }

    /// W − ΔV (J) at θ0 + `offset`: near the start as the integral of its slope
    /// (`surplus_from`), which keeps its relative accuracy where the difference does not.
    fn surplus_after_start(&mut self, offset: f64) -> Result<f64, DynamicsError> {
        let theta0 = self.balance.theta0;
        if self.near(offset) {
            self.surplus_from(theta0, offset)
        } else {
            self.surplus(theta0 + offset)
        }
    }

    /// Whether θ, `offset` from the start or the stop, is within `NEAR` of it, where
    /// `surplus_from` replaces the difference of energies.
    fn near(&self, offset: f64) -> bool {
        offset.abs() < NEAR * (self.balance.theta_end - self.balance.theta0)
    }

    /// Where the bar stops on the way up, as the offset θ_stop − θ0 (rad), or `None` where it
    /// reaches full extension: the first root of the surplus, bracketed on the grid (a
    /// negative point, or a local minimum whose golden-section refinement is negative) and
    /// narrowed by the Illinois method. A root in the first cell is bracketed from a point
    /// just after the start where the surplus is positive (it is, since the bar starts).
    fn stop_offset(&mut self) -> Result<Option<f64>, SimulationError> {
        let span = self.balance.theta_end - self.balance.theta0;
        let offset = |i: usize| {
            if i == STOP_GRID {
                span
            } else {
                span * (i as f64 / STOP_GRID as f64).powi(2)
            }
        };
        let mut grid = vec![(0.0, 0.0)];
        for i in 1..=STOP_GRID {
            grid.push((offset(i), self.surplus_after_start(offset(i))?));
        }
        let mut bracket = None;
        for i in 1..=STOP_GRID {
            if grid[i].1 < 0.0 {
                bracket = Some((grid[i - 1].0, grid[i].0));
                break;
            }
            if i < STOP_GRID && grid[i].1 <= grid[i - 1].1 && grid[i].1 <= grid[i + 1].1 {
                let theta0 = self.balance.theta0;
                let cells = (theta0 + grid[i - 1].0, theta0 + grid[i + 1].0);
                let evaluations = std::cell::Cell::new(0);
                let least = golden(
                    |t| {
                        evaluations.set(evaluations.get() + 1);
                        Ok::<_, DynamicsError>(-self.balance.surplus(t, self.u)?)
                    },
                    cells,
                    (theta0 + grid[i].0, -grid[i].1),
                    1e-9 * span,
                )?;
                self.evaluations += evaluations.get();
                if least.value > 0.0 {
                    bracket = Some((grid[i - 1].0, least.at - theta0));
                    break;
                }
            }
        }
        let Some((mut lo, hi)) = bracket else {
            return Ok(None);
        };
        let quadrature = |why: &str| SimulationError::Quadrature(why.into());
        let mut at_lo = self.surplus_after_start(lo)?;
        for _ in 0..12 {
            if at_lo > 0.0 {
                break;
            }
            lo = if lo == 0.0 { 1e-3 * hi } else { 1e-3 * lo };
            at_lo = self.surplus_after_start(lo)?;
        }
        if at_lo <= 0.0 {
            return Err(quadrature(
                "the bar stops within 1e-36 of its lift's angle after the start",
            ));
        }
        let at_hi = self.surplus_after_start(hi)?;
        let stop = illinois(
            |o| self.surplus_after_start(o),
            (lo, hi),
            (at_lo, at_hi),
            1e-15 * span,
        )?
        .ok_or_else(|| quadrature("the work–energy balance is not a number inside the lift"))?;
        if stop <= 0.0 {
            return Err(quadrature("the bar stops at its start"));
        }
        Ok(Some(stop))
    }

    /// W − ΔV at θ as the integral of its slope from `from`, where it is zero (the start or
    /// the stop): dW/dθ − dV/dθ = J(θ) θ̈ at rest, from the reduced equation, by 3-point
    /// Gauss–Legendre. Near `from` this keeps the relative accuracy that the difference of
    /// two energies ~10⁴ times larger loses.
    /// `offset` is θ − `from`, given exactly: next to the start θ0 + σ² rounds to θ0.
    fn surplus_from(&mut self, from: f64, offset: f64) -> Result<f64, DynamicsError> {
        let (mid, half) = (from + 0.5 * offset, 0.5 * offset);
        let r = (0.6f64).sqrt();
        let mut sum = 0.0;
        for (x, w) in [(-r, 5.0 / 9.0), (0.0, 8.0 / 9.0), (r, 5.0 / 9.0)] {
            let s = mid + half * x;
            let inertia = self.stage(s)?.inertia;
            let [alpha, _] = M::reduced_rates(self.balance.p, s, 0.0, self.u)?;
            sum += w * inertia * alpha;
        }
        Ok(half * sum)
    }

    /// dt/dσ, the bar's velocity and height and the inputs' work at σ of a half.
    fn rates(&mut self, half: Half, sigma: f64) -> Result<Node, SimulationError> {
        let (theta, dtheta) = half.theta(sigma);
        let s = self.stage(theta)?;
        let offset = half.offset(sigma);
        let surplus = if self.near(offset) {
            self.surplus_from(half.singular_end(), offset)?
        } else {
            s.work - s.lifted
        };
        let w2 = 2.0 * surplus / s.inertia;
        if w2.is_nan() || w2 <= 0.0 {
            return Err(SimulationError::Quadrature(format!(
                "ω² = {w2:.3e} inside the lift at θ = {theta} rad"
            )));
        }
        let omega = w2.sqrt();
        Ok(Node {
            rate: dtheta / omega,
            speed: s.dy * omega,
            height: s.y,
            work: s.work,
        })
    }

    /// Covers a half with panels, left to right, from the time `t0`; returns its end time.
    fn cover(&mut self, half: Half, t0: f64) -> Result<f64, SimulationError> {
        let x = points();
        // Four panels to begin with: most are then taken at once.
        let l = half.length();
        let mut pending: Vec<_> = (0..4)
            .rev()
            .map(|i| (l * i as f64 / 4.0, l * (i + 1) as f64 / 4.0))
            .collect();
        let mut t = t0;
        while let Some((a, b)) = pending.pop() {
            let mut nodes = [Node::default(); POINTS];
            for (node, xk) in nodes.iter_mut().zip(x) {
                *node = self.rates(half, 0.5 * (a + b) + 0.5 * (b - a) * xk)?;
            }
            let series = |f: fn(&Node) -> f64| Series::interpolate(&nodes.each_ref().map(f));
            let rate = series(|n| n.rate);
            let error_s = 0.5 * (b - a) * rate.tail();
            // A panel at `FLOOR` of the half is taken as it is: there, next to a near-stop
            // inside a lift just above its failure threshold, rounding in W − ΔV is what
            // keeps the tail up, and a finer panel would not lower it.
            let floor = b - a <= FLOOR * half.length();
            if rate.tail() > TIME_RTOL * rate.scale() && error_s > TIME_ATOL_S && !floor {
                let mid = 0.5 * (a + b);
                pending.push((mid, b));
                pending.push((a, mid));
                if self.panels.len() + pending.len() > MAX_PANELS {
                    return Err(SimulationError::Quadrature(format!(
                        "more than {MAX_PANELS} panels by t = {t:.4} s"
                    )));
                }
                continue;
            }
            let panel = Panel {
                half,
                a,
                b,
                t0: t,
                time: rate.integral(),
                rate,
                speed: series(|n| n.speed),
                height: series(|n| n.height),
                work: series(|n| n.work),
            };
            t = panel.t(1.0);
            self.panels.push(panel);
        }
        Ok(t)
    }

    /// The panel holding the time t, from `from` on (the sample times rise).
    fn panel_at(&self, t: f64, from: usize) -> usize {
        let mut i = from;
        while i + 1 < self.panels.len() && self.panels[i + 1].t0 <= t {
            i += 1;
        }
        i
    }

    /// The time at θ: on the panel whose angles hold it.
    fn time_at(&self, theta: f64) -> f64 {
        let holds = |p: &&Panel| p.half.theta(p.a).0 <= theta && theta <= p.half.theta(p.b).0;
        let p = self
            .panels
            .iter()
            .find(holds)
            .unwrap_or(&self.panels[self.panels.len() - 1]);
        p.t(p.x(p.half.sigma(theta)))
    }

    /// The sample at θ and time t: the balance's exact state.
    fn sample(&mut self, t: f64, theta: f64) -> Result<Sample, DynamicsError> {
        let s = self.stage(theta)?;
        let omega = s.omega_squared().max(0.0).sqrt();
        Ok(Sample {
            t_s: t,
            theta_rad: theta,
            omega_rad_s: omega,
            y_m: s.y,
            v_mps: s.dy * omega,
            work_j: s.work,
            law_states: Vec::new(),
        })
    }

    /// The bar's vertical acceleration (m/s²) at θ on the lift: zero at its velocity's
    /// extrema.
    fn bar_acceleration(&mut self, theta: f64) -> Result<f64, DynamicsError> {
        let p = self.balance.p;
        let omega = self.stage(theta)?.omega_squared().max(0.0).sqrt();
        let n = M::COORDINATES.len();
        let (mut q, mut qd) = ([0.0; MAX_COORDINATES], [0.0; MAX_COORDINATES]);
        let (q, qd) = (&mut q[..n], &mut qd[..n]);
        M::consistent_state(p, theta, omega, q, qd)?;
        let [alpha, _] = M::reduced_rates(p, theta, omega, self.u)?;
        Ok(M::endpoint_acceleration(p, q, qd, alpha)[1])
    }

    /// The velocity's interior extrema (maxima, minima): sign changes of the derivative of
    /// the panels' velocity interpolants, read at `EXTREMA_READS` points a panel (so that a
    /// shallow dip just below the sticking threshold, its peak and minimum close together,
    /// is seen), each narrowed to a root of the exact bar acceleration.
    fn extrema(&mut self) -> Result<(Vec<Sample>, Vec<Sample>), DynamicsError> {
        let mut samples = Vec::with_capacity(self.panels.len() * EXTREMA_READS + 1);
        for p in &self.panels {
            let slope = p.speed.derivative();
            // A panel whose slope keeps its sign holds no extremum: its ends suffice.
            let reads = if slope.keeps_sign() { 1 } else { EXTREMA_READS };
            for m in 0..reads {
                let x = -1.0 + 2.0 * m as f64 / reads as f64;
                samples.push((p.half.theta(p.sigma(x)).0, slope.at(x)));
            }
        }
        if let Some(p) = self.panels.last() {
            samples.push((p.half.theta(p.b).0, p.speed.derivative().at(1.0)));
        }
        let (mut maxima, mut minima) = (vec![], vec![]);
        for w in samples.windows(2) {
            let ((lo, s0), (hi, s1)) = (w[0], w[1]);
            let maximum = s0 > 0.0 && s1 <= 0.0;
            if !(maximum || (s0 < 0.0 && s1 >= 0.0)) {
                continue;
            }
            // A maximum where the acceleration falls through zero, a minimum where it rises.
            let (a_lo, a_hi) = (self.bar_acceleration(lo)?, self.bar_acceleration(hi)?);
            let bracketed = if maximum {
                a_lo > 0.0 && a_hi <= 0.0
            } else {
                a_lo < 0.0 && a_hi >= 0.0
            };
            if !bracketed {
                continue;
            }
            let Some(theta) =
                illinois(|t| self.bar_acceleration(t), (lo, hi), (a_lo, a_hi), 1e-15)?
            else {
                return Err(DynamicsError::NotFinite {
                    name: "the bar's acceleration",
                });
            };
            let t = self.time_at(theta);
            let s = self.sample(t, theta)?;
            if maximum { &mut maxima } else { &mut minima }.push(s);
        }
        Ok((maxima, minima))
    }
}

impl<M: OneDofModel> WorkEnergy<'_, M> {
    /// The lift from rest under constant joint torques `u` (N·m, in the model's `INPUTS`
    /// order), to full extension or to where the bar stops: the same `Lift` as
    /// `simulate::simulate` gives, by quadrature instead of integration. Of `options` it
    /// reads the sample spacing and the longest duration; the time's accuracy is fixed
    /// (`TIME_RTOL`).
    ///
    /// ```
    /// use liftchain::actuation::torques;
    /// use liftchain::analysis::work_energy::WorkEnergy;
    /// use liftchain::models::two_link_press::Model;
    /// use liftchain::params::{BENCH_PRESS, Overrides};
    /// use liftchain::simulate::{Options, Outcome};
    ///
    /// let (scenario, p) = Overrides::default().apply(&BENCH_PRESS)?;
    /// let balance = WorkEnergy::<Model>::new(&p, scenario.theta1_0_rad)?;
    /// let tau1 = 1.01 * balance.failure_threshold(-0.5)?;
    /// let lift = balance.lift(&torques::<Model>(tau1, -0.5), &Options::default())?;
    /// assert_eq!(lift.outcome, Outcome::Completed);
    /// assert!(lift.sticking_min().is_some());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn lift(&self, u: &[f64], options: &Options) -> Result<Lift, SimulationError> {
        options.check()?;
        check_constant(u, M::INPUTS.len())?;
        if !u.iter().all(|x| x.is_finite()) {
            return Err(DynamicsError::NotFinite {
                name: "an input from the torque law",
            }
            .into());
        }
        let mut quad = Quadrature {
            balance: self,
            u,
            panels: Vec::new(),
            evaluations: 0,
        };
        let start = quad.sample(0.0, self.theta0)?;
        let [alpha0, _] = M::reduced_rates(self.p, self.theta0, 0.0, u)?;
        if alpha0.is_nan() {
            return Err(DynamicsError::NotFinite {
                name: "the start's acceleration",
            }
            .into());
        }
        if alpha0 <= 0.0 {
            return Ok(Lift::not_started(start));
        }
        // The bar stopping within 1e-9 rad of full extension is the end, as on the ODE path:
        // the quadrature runs to the stop, the lift is complete.
        let stop = quad.stop_offset()?;
        let span = self.theta_end - self.theta0;
        let outcome = match stop {
            Some(offset) if span - offset > 1e-9 => Outcome::Failed,
            _ => Outcome::Completed,
        };
        let (theta_end, t_end) = match stop {
            None => {
                let rising = Half::FromStart {
                    theta0: self.theta0,
                    length: span.sqrt(),
                };
                (self.theta_end, quad.cover(rising, 0.0)?)
            }
            Some(offset) => {
                let theta_stop = self.theta0 + offset;
                let rising = Half::FromStart {
                    theta0: self.theta0,
                    length: (0.5 * offset).sqrt(),
                };
                let t_mid = quad.cover(rising, 0.0)?;
                let stopping = Half::ToStop {
                    theta_stop,
                    length: (0.5 * offset).sqrt(),
                };
                (theta_stop, quad.cover(stopping, t_mid)?)
            }
        };
        if t_end.is_nan() || t_end > options.max_duration_s {
            return Err(SimulationError::TooLong(options.max_duration_s));
        }
        let mut end = quad.sample(t_end, theta_end)?;
        if stop.is_some() {
            (end.omega_rad_s, end.v_mps) = (0.0, 0.0);
        }
        let mut samples = Vec::with_capacity((t_end / options.sample_dt_s) as usize + 2);
        samples.push(start);
        let (mut panel, mut x) = (0, -1.0);
        for i in 1.. {
            let t = i as f64 * options.sample_dt_s;
            if t >= t_end {
                break;
            }
            let next = quad.panel_at(t, panel);
            if next != panel {
                (panel, x) = (next, -1.0);
            }
            let p = &quad.panels[panel];
            // From the last sample's x, one step of dt/dx ahead.
            let ahead = x + 2.0 * options.sample_dt_s / ((p.b - p.a) * p.rate.at(x));
            x = p.solve(t, ahead);
            samples.push(p.sample(x, t));
        }
        samples.push(end.clone());
        let (maxima, minima) = quad.extrema()?;
        Ok(Lift {
            outcome,
            end,
            maxima,
            minima,
            events: vec![],
            samples,
            steps: quad.panels.len(),
            evaluations: quad.evaluations,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actuation::{Constant, torques};
    use crate::models::two_link_press::{Model, Params};
    use crate::params::{BENCH_PRESS, OVERHEAD_PRESS, SUBJECT, Scenario, press_params};
    use crate::simulate::simulate;

    fn cases() -> Vec<(Scenario, Params, f64, f64)> {
        let mut cases = vec![];
        for scenario in [BENCH_PRESS, OVERHEAD_PRESS] {
            let p = press_params(&scenario, &SUBJECT).unwrap();
            let l = WorkEnergy::<Model>::new(&p, scenario.theta1_0_rad).unwrap();
            let mg = scenario.bar_half_mass_kg * p.g;
            for k in [0.0, -0.5] {
                let f = l.failure_threshold(k).unwrap();
                for tau in [f * 0.999, f * 1.0005, f * 1.01, f * 1.2, 0.6 * mg] {
                    cases.push((scenario, p, tau, k));
                }
            }
        }
        cases
    }

    #[test]
    fn the_exact_lift_is_the_integrated_one() {
        for (scenario, p, tau, k) in cases() {
            let theta0 = scenario.theta1_0_rad;
            let u = torques::<Model>(tau, k);
            let options = Options::default();
            let exact = WorkEnergy::<Model>::new(&p, theta0)
                .unwrap()
                .lift(&u, &options)
                .unwrap();
            let ode = simulate::<Model, _>(&p, theta0, &Constant(u.clone()), &options).unwrap();
            let case = format!("d {}, τ {tau}, k {k}", scenario.d_m);
            assert_eq!(exact.outcome, ode.outcome, "{case}");
            let off = |l: &Lift| (exact.duration_s() - l.duration_s()).abs();
            if exact.completed() {
                assert!(
                    off(&ode) <= 1e-9 * ode.duration_s(),
                    "{case}: {}",
                    off(&ode)
                );
            } else {
                // The integrated stop is the less accurate of the two: it moves towards the
                // exact one as the tolerances tighten.
                let looser = Options {
                    rtol: 1e-11,
                    atol: 1e-11,
                    ..options
                };
                let loose = simulate::<Model, _>(&p, theta0, &Constant(u.clone()), &looser);
                assert!(
                    off(&ode) <= 1e-8 * ode.duration_s(),
                    "{case}: {}",
                    off(&ode)
                );
                assert!(off(&ode) < off(&loose.unwrap()), "{case}");
            }
            assert_eq!(exact.samples.len(), ode.samples.len(), "{case}");
            let peak = ode.samples.iter().map(|s| s.v_mps).fold(0.0, f64::max);
            let n = exact.samples.len() - 1;
            for (e, o) in exact.samples[..n].iter().zip(&ode.samples) {
                assert!((e.t_s - o.t_s).abs() <= 1e-12, "{case}");
                assert!(
                    (e.v_mps - o.v_mps).abs() <= 1e-7 * peak,
                    "{case}, t {}: {} vs {}",
                    e.t_s,
                    e.v_mps,
                    o.v_mps
                );
            }
            let landmarks = |l: &Lift| [l.first_peak(), l.sticking_min(), l.final_peak()];
            for (e, o) in landmarks(&exact).iter().zip(&landmarks(&ode)) {
                match (e, o) {
                    (Some(e), Some(o)) => {
                        assert!((e.t_s - o.t_s).abs() <= 1e-7, "{case}: {e:?} vs {o:?}");
                        assert!(
                            (e.v_mps - o.v_mps).abs() <= 1e-8 * peak,
                            "{case}: {e:?} vs {o:?}"
                        );
                    }
                    (None, None) => {}
                    _ => panic!("{case}: {e:?} vs {o:?}"),
                }
            }
            assert_eq!(exact.maxima.len(), ode.maxima.len(), "{case}");
            assert_eq!(exact.minima.len(), ode.minima.len(), "{case}");
            // Each sample, read off the panels' interpolants, is on the work–energy curve to
            // 1e-7 of the velocity (or of a hundredth of the peak: within a hair of the start
            // or a stop the balance's difference of energies itself loses digits).
            let balance = WorkEnergy::<Model>::new(&p, theta0).unwrap();
            let fastest = exact
                .samples
                .iter()
                .map(|s| s.omega_rad_s)
                .fold(0.0, f64::max);
            for s in &exact.samples[1..n] {
                let on = balance.at(s.theta_rad, tau, k).unwrap().unwrap();
                let speed = on.v.max(0.01 * peak);
                assert!(
                    (s.v_mps - on.v).abs() <= 1e-7 * speed,
                    "{case}: {s:?} {on:?}"
                );
                assert!((s.y_m - on.y).abs() <= 1e-11, "{case}: {s:?}");
                let rate = on.omega.max(0.01 * fastest);
                assert!(
                    (s.omega_rad_s - on.omega).abs() <= 1e-7 * rate,
                    "{case}: {s:?} {on:?}"
                );
            }
        }
    }

    #[test]
    fn a_lift_that_cannot_start_or_be_computed_says_so() {
        let p = press_params(&BENCH_PRESS, &SUBJECT).unwrap();
        let l = WorkEnergy::<Model>::new(&p, BENCH_PRESS.theta1_0_rad).unwrap();
        let options = Options::default();
        let weak = l.lift(&torques::<Model>(l.start_torque(0.0) * 0.99, 0.0), &options);
        let weak = weak.unwrap();
        assert_eq!(weak.outcome, Outcome::DoesNotStart);
        assert_eq!((weak.samples.len(), weak.duration_s()), (1, 0.0));
        let e = l.lift(&[f64::NAN, 0.0], &options).unwrap_err();
        assert!(e.to_string().contains("torque law"), "{e}");
        let e = l.lift(&[300.0], &options).unwrap_err();
        assert!(
            e.to_string().contains("has 1 values; the model has 2"),
            "{e}"
        );
        let short = Options {
            max_duration_s: 0.1,
            ..options
        };
        let e = l.lift(&torques::<Model>(300.0, 0.0), &short).unwrap_err();
        assert_eq!(e, SimulationError::TooLong(0.1));
    }

    #[test]
    fn a_stopped_lift_ends_where_the_balance_runs_out() {
        let p = press_params(&BENCH_PRESS, &SUBJECT).unwrap();
        let l = WorkEnergy::<Model>::new(&p, BENCH_PRESS.theta1_0_rad).unwrap();
        let tau = l.failure_threshold(0.0).unwrap() * 0.99;
        let lift = l
            .lift(&torques::<Model>(tau, 0.0), &Options::default())
            .unwrap();
        assert_eq!(lift.outcome, Outcome::Failed);
        let surplus = l
            .surplus(lift.end.theta_rad, &torques::<Model>(tau, 0.0))
            .unwrap();
        assert!(surplus.abs() <= 1e-12, "{surplus}");
        assert!(lift.end.theta_rad < l.theta_end && lift.end.v_mps == 0.0);
        // Time rises through the samples, and the bar rises with it.
        assert!(
            lift.samples
                .windows(2)
                .all(|w| w[1].t_s > w[0].t_s && w[1].y_m > w[0].y_m)
        );
    }

    #[test]
    fn lifts_at_the_edges_agree_with_the_integrated_ones() {
        // Just above the failure threshold (a near-stop inside a completed lift), just below
        // the sticking threshold (a shallow dip), and just above the start's torque (a
        // creeping start, then a stop).
        let p = press_params(&BENCH_PRESS, &SUBJECT).unwrap();
        let theta0 = BENCH_PRESS.theta1_0_rad;
        let l = WorkEnergy::<Model>::new(&p, theta0).unwrap();
        let f = l.failure_threshold(0.0).unwrap();
        let st = l.sticking_threshold(0.0).unwrap();
        let start = l.start_torque(0.0);
        for tau in [
            f * (1.0 + 1e-7),
            st * (1.0 - 1e-4),
            start * (1.0 + 1e-6),
            start * (1.0 + 1e-5),
        ] {
            let u = torques::<Model>(tau, 0.0);
            let exact = l.lift(&u, &Options::default()).unwrap();
            let ode = simulate::<Model, _>(&p, theta0, &Constant(u), &Options::default()).unwrap();
            assert_eq!(exact.outcome, ode.outcome, "τ {tau}");
            let off = (exact.duration_s() - ode.duration_s()).abs() / ode.duration_s();
            assert!(off <= 1e-7, "τ {tau}: {off}");
            for (e, o) in [
                (exact.first_peak(), ode.first_peak()),
                (exact.sticking_min(), ode.sticking_min()),
            ] {
                assert_eq!(e.is_some(), o.is_some(), "τ {tau}: {e:?} vs {o:?}");
                if let (Some(e), Some(o)) = (e, o) {
                    assert!((e.t_s - o.t_s).abs() <= 1e-6, "τ {tau}: {e:?} vs {o:?}");
                }
            }
        }
        // Closer still below the sticking threshold the dip's peak and minimum lie within
        // one step of the integrator, which sees neither; the exact lift finds both, and the
        // balance's velocity on a fine grid of angles has that minimum.
        let tau = st * (1.0 - 3e-5);
        let lift = l
            .lift(&torques::<Model>(tau, 0.0), &Options::default())
            .unwrap();
        let (peak, min) = (lift.first_peak().unwrap(), lift.sticking_min().unwrap());
        assert!(peak.v_mps > min.v_mps && min.t_s > peak.t_s);
        let v = |theta: f64| l.at(theta, tau, 0.0).unwrap().unwrap().v;
        let h = 1e-4;
        assert!(v(min.theta_rad - h) > min.v_mps && v(min.theta_rad + h) > min.v_mps);
        assert!(v(peak.theta_rad - h) < peak.v_mps && v(peak.theta_rad + h) < peak.v_mps);
    }
}

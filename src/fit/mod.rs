//! Fitting the lifter to a measured rep: the constant torques (τ1 in units of Mg, and the
//! ratio k of τ2 = k τ1) whose lift's bar velocity best matches the measured one against the
//! bar's height, by Levenberg–Marquardt least squares (the `levenberg-marquardt` crate), with
//! standard errors from the Jacobian and a warning where a parameter is not identifiable.
//!
//! The axis is the bar's height above the start, not time: the start of a measured rep is
//! ill-defined by a few samples, its height is not. The measured height is its velocity
//! integrated (trapezoids) from the model's start; the model's velocity at a height comes
//! from the exact work–energy route, v = (dy/dθ) √(2 (τ W(θ; k) − ΔV(θ)) / J(θ)), 0 where the
//! bar would have stopped below it. The fit uses the first 95 % of the model's rise
//! (`FITTED_RANGE`): near full extension the velocity falls to zero within millimetres, and
//! a trace's integrated height is least sure there. The model's range should be the
//! lifter's: set the link lengths (`--l1-m`, `--l2-m`) or the grip where it is not.

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra::{DMatrix, DVector, Dyn, Owned};
use serde::{Deserialize, Serialize};

use crate::actuation::torques;
use crate::analysis::work_energy::WorkEnergy;
use crate::model::{ChainModel, DynamicsError, OneDofModel};
use crate::models::two_link_press::{Model, Params};
use crate::numeric::linear::interpolate;

/// The lift's functions of the independent angle on a grid from the start to full
/// extension: the bar's height, dy/dθ, J, ΔV and the work per unit torque of each joint.
struct Grid {
    y: Vec<f64>,
    dy: Vec<f64>,
    inertia: Vec<f64>,
    lifted: Vec<f64>,
    work_1: Vec<f64>,
    work_2: Vec<f64>,
}

/// Angles on the grid: fine enough that interpolation is far below the measurement's noise.
const GRID: usize = 4000;

impl Grid {
    fn new(p: &Params, theta0: f64) -> Result<Grid, DynamicsError> {
        let we = WorkEnergy::<Model>::new(p, theta0)?;
        let mut g = Grid {
            y: Vec::with_capacity(GRID),
            dy: Vec::with_capacity(GRID),
            inertia: Vec::with_capacity(GRID),
            lifted: Vec::with_capacity(GRID),
            work_1: Vec::with_capacity(GRID),
            work_2: Vec::with_capacity(GRID),
        };
        // Per unit torque on each joint: the shoulder's, and the elbow's on its own.
        let shoulder = torques::<Model>(1.0, 0.0);
        let mut elbow = vec![0.0; Model::INPUTS.len()];
        elbow[Model::OTHER_TORQUE] = 1.0;
        for i in 0..GRID {
            let theta = theta0 + (we.theta_end - theta0) * i as f64 / (GRID - 1) as f64;
            let stage = we.stage(theta, &shoulder)?;
            g.y.push(stage.y);
            g.dy.push(stage.dy);
            g.inertia.push(stage.inertia);
            g.lifted.push(stage.lifted);
            g.work_1.push(stage.work);
            g.work_2.push(we.stage(theta, &elbow)?.work);
        }
        if g.y.windows(2).any(|w| w[1] <= w[0]) {
            return Err(DynamicsError::Unsupported {
                why: "the bar's height does not rise monotonically over the lift, so velocity against height is not one curve",
            });
        }
        Ok(g)
    }

    /// The model's bar velocity (m/s) at height `y` for τ (N·m) and k; 0 where the bar
    /// would have stopped at or below `y`.
    fn velocity(&self, y: f64, tau: f64, k: f64) -> f64 {
        let n = self.y.len();
        let hi = self.y.partition_point(|&h| h < y).clamp(1, n - 1);
        // The bar must get past every grid point below y.
        let omega2 = |i: usize| {
            2.0 * (tau * (self.work_1[i] + k * self.work_2[i]) - self.lifted[i]) / self.inertia[i]
        };
        if (1..hi).any(|i| omega2(i) <= 0.0) {
            return 0.0;
        }
        let f = ((y - self.y[hi - 1]) / (self.y[hi] - self.y[hi - 1])).clamp(0.0, 1.0);
        let at = |i: usize| self.dy[i] * omega2(i).max(0.0).sqrt();
        at(hi - 1) + f * (at(hi) - at(hi - 1))
    }
}

/// The part of the model's rise (0 at the start, 1 at full extension) the fit uses: the
/// last 5 %, where the velocity falls to zero within millimetres and a height error of one
/// of them is a large velocity error, is left out.
pub const FITTED_RANGE: (f64, f64) = (0.0, 0.95);

/// What the constant-torque fit found.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Fit {
    pub tau1_over_mg: f64,
    pub tau2_ratio: f64,
    pub tau1_nm: f64,
    pub tau2_nm: f64,
    /// Standard errors, from σ² (JᵀJ)⁻¹ at the optimum, σ² = RSS/(n − p).
    pub se_tau1_over_mg: f64,
    pub se_tau2_ratio: f64,
    /// The residuals' root mean square (m/s) and their number.
    pub rms_mps: f64,
    pub n: usize,
    pub warnings: Vec<String>,
}

/// A least-squares problem over parameters x: the residuals `f(x)` and their Jacobian by
/// central differences (steps relative to each parameter).
struct Problem<F: Fn(&DVector<f64>) -> DVector<f64>> {
    f: F,
    x: DVector<f64>,
}

impl<F: Fn(&DVector<f64>) -> DVector<f64>> Problem<F> {
    fn jacobian_at(&self, x: &DVector<f64>) -> DMatrix<f64> {
        let columns: Vec<DVector<f64>> = (0..x.len())
            .map(|c| {
                let h = 1e-6 * x[c].abs().max(1e-2);
                let (mut up, mut down) = (x.clone(), x.clone());
                up[c] += h;
                down[c] -= h;
                ((self.f)(&up) - (self.f)(&down)) / (2.0 * h)
            })
            .collect();
        DMatrix::from_columns(&columns)
    }
}

impl<F: Fn(&DVector<f64>) -> DVector<f64>> LeastSquaresProblem<f64, Dyn, Dyn> for Problem<F> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, x: &DVector<f64>) {
        self.x.copy_from(x);
    }

    fn params(&self) -> DVector<f64> {
        self.x.clone()
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        Some((self.f)(&self.x))
    }

    fn jacobian(&self) -> Option<DMatrix<f64>> {
        Some(self.jacobian_at(&self.x))
    }
}

/// A solved least-squares problem: the parameters, their standard errors (σ² (JᵀJ)⁻¹,
/// σ² = RSS/(n − p)), the residuals' RMS and number, and the identifiability warnings.
struct Solution {
    x: DVector<f64>,
    se: Vec<f64>,
    rms: f64,
    n: usize,
    warnings: Vec<String>,
}

/// Levenberg–Marquardt from the best of `starts`; `names` for the warnings.
fn solve(
    f: impl Fn(&DVector<f64>) -> DVector<f64>,
    starts: impl Iterator<Item = DVector<f64>>,
    names: &[&str],
) -> Result<Solution, FitError> {
    let start = starts
        .map(|x| ((f)(&x).norm_squared(), x))
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .ok_or_else(|| FitError::Data("no starting point".into()))?
        .1;
    let (solved, report) = LevenbergMarquardt::new().minimize(Problem { f, x: start });
    if !report.termination.was_successful() {
        let last = (solved.f)(&solved.x);
        return Err(FitError::Data(format!(
            "the least-squares search did not converge ({:?}); its last residuals' RMS is {:.4} m/s at {}",
            report.termination,
            (last.norm_squared() / last.len().max(1) as f64).sqrt(),
            names
                .iter()
                .zip(solved.x.iter())
                .map(|(n, x)| format!("{n} = {x:.4}"))
                .collect::<Vec<_>>()
                .join(", ")
        )));
    }
    let x = solved.x.clone();
    let r = (solved.f)(&x);
    let j = solved.jacobian_at(&x);
    let (n, p) = (r.len(), x.len());
    let rss = r.norm_squared();
    let sigma2 = rss / n.saturating_sub(p).max(1) as f64;
    let normal = j.transpose() * &j;
    let mut warnings = Vec::new();
    // A singular JᵀJ leaves no standard errors: the parameters cannot be told apart, and a
    // fit file without its errors would be no fit (JSON has no infinity).
    let se: Vec<f64> = normal
        .clone()
        .try_inverse()
        .map(|inv| (0..p).map(|c| (sigma2 * inv[(c, c)]).sqrt()).collect())
        .filter(|se: &Vec<f64>| se.iter().all(|e| e.is_finite()))
        .ok_or_else(|| {
            FitError::Data(format!(
                "the parameters {} cannot be told apart from this trace: JᵀJ is singular, so the fit has no standard errors",
                names.join(", ")
            ))
        })?;
    let eig = normal.symmetric_eigenvalues();
    let (lo, hi) = (eig.min(), eig.max());
    if lo <= 1e-8 * hi {
        warnings.push(format!(
            "the fit is ill-conditioned (eigenvalues of JᵀJ {lo:.3e} and {hi:.3e}): {} trade off along this trace",
            names.join(", ")
        ));
    }
    for (c, name) in names.iter().enumerate() {
        if se[c] >= 0.5 * x[c].abs().max(0.1) {
            warnings.push(format!(
                "{name} = {:.4} ± {:.4} is not identifiable from this trace (its standard error is more than half of it)",
                x[c], se[c]
            ));
        }
    }
    Ok(Solution {
        x,
        se,
        rms: (rss / n as f64).sqrt(),
        n,
        warnings,
    })
}

/// A warning where the measured rep rises more than 10 % less or more than the model's range.
fn rise_warning(measured: &[(f64, f64)], model_rise: f64) -> Option<String> {
    let rise = crate::trace::rise(measured);
    ((rise - model_rise).abs() > 0.1 * model_rise).then(|| {
        format!(
            "the rep rises {:.3} m and the model's bar {:.3} m: set the lifter's link lengths or grip (--l1-m, --l2-m, --d) so that the ranges agree",
            rise, model_rise
        )
    })
}

/// The measured rep's (height, velocity) points: its velocity integrated (trapezoids) from
/// the model's start height `y0`, those inside `FITTED_RANGE` of the rise to `y_end`.
fn measured_points(
    measured: &[(f64, f64)],
    y0: f64,
    y_end: f64,
) -> Result<Vec<(f64, f64)>, FitError> {
    let points = crate::trace::heights(measured, y0);
    let y = points.last().map_or(f64::NAN, |p| p.0);
    if y.is_nan() || y <= y0 {
        return Err(FitError::Data("the measured rep does not rise".into()));
    }
    let (lo, hi) = FITTED_RANGE;
    let points: Vec<(f64, f64)> = points
        .into_iter()
        .filter(|&(h, _)| h > y0 + lo * (y_end - y0) && h < y0 + hi * (y_end - y0))
        .collect();
    if points.len() < 5 {
        return Err(FitError::Data(format!(
            "{} samples inside the lift: a fit needs at least 5",
            points.len()
        )));
    }
    Ok(points)
}

/// Why no fit was found.
#[derive(Debug, thiserror::Error)]
pub enum FitError {
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
    #[error("{0}")]
    Data(String),
}

/// The constant torques whose lift of the press `p` from `theta0` best matches the measured
/// concentric phase (t, v), against the bar's height; `mg` (N) is the half bar's weight, the
/// torques' unit.
pub fn fit_constant(
    p: &Params,
    theta0: f64,
    mg: f64,
    measured: &[(f64, f64)],
) -> Result<Fit, FitError> {
    let grid = Grid::new(p, theta0)?;
    let points = measured_points(measured, grid.y[0], grid.y[grid.y.len() - 1])?;
    let range_warning = rise_warning(measured, grid.y[grid.y.len() - 1] - grid.y[0]);
    let residuals = |x: &DVector<f64>| {
        DVector::from_iterator(
            points.len(),
            points
                .iter()
                .map(|&(y, v)| grid.velocity(y, x[0] * mg, x[1]) - v),
        )
    };
    // A coarse grid of starting points, then Levenberg–Marquardt from the best.
    let starts = [-1.0, -0.5, -0.25, 0.0, 0.25]
        .into_iter()
        .flat_map(|k| [0.2, 0.3, 0.4, 0.6, 0.8, 1.2].map(|t| DVector::from_vec(vec![t, k])));
    let mut s = solve(residuals, starts, &["tau1_over_mg", "tau2_ratio"])?;
    s.warnings.extend(range_warning);
    // The fitted lift must reach full extension, or the fit explains a lift that failed.
    let (tau, k) = (s.x[0] * mg, s.x[1]);
    if (1..grid.y.len())
        .any(|i| tau * (grid.work_1[i] + k * grid.work_2[i]) - grid.lifted[i] <= 0.0)
    {
        s.warnings.push(
            "the fitted torques do not carry the model's bar to full extension: the model's range or load is not the lifter's".into(),
        );
    }
    let peak = measured.iter().map(|m| m.1).fold(0.0, f64::max);
    if s.rms > 0.05 * peak {
        s.warnings.push(format!(
            "the residuals' RMS, {:.3} m/s, is more than 5 % of the rep's peak {peak:.3} m/s: the law does not describe this rep well",
            s.rms
        ));
    }
    Ok(Fit {
        tau1_over_mg: s.x[0],
        tau2_ratio: s.x[1],
        tau1_nm: s.x[0] * mg,
        tau2_nm: s.x[1] * s.x[0] * mg,
        se_tau1_over_mg: s.se[0],
        se_tau2_ratio: s.se[1],
        rms_mps: s.rms,
        n: s.n,
        warnings: s.warnings,
    })
}

/// What the capacity-law fit found: the two joints' strength factors on the source's τ_max
/// and the activation's time constant (s), with their standard errors.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CapacityFit {
    pub shoulder_strength: f64,
    pub elbow_strength: f64,
    pub activation_time_constant_s: f64,
    pub se_shoulder_strength: f64,
    pub se_elbow_strength: f64,
    pub se_activation_time_constant_s: f64,
    pub rms_mps: f64,
    pub n: usize,
    pub warnings: Vec<String>,
}

/// The capacity law (activation rising from rest) whose lift best matches the measured
/// concentric phase against the bar's height: each residual a simulated lift's velocity,
/// interpolated at the measured height (0 above where the lift stopped).
pub fn fit_capacity(
    s: &crate::params::Scenario,
    p: &Params,
    press: crate::capacity::Press,
    measured: &[(f64, f64)],
) -> Result<CapacityFit, FitError> {
    use crate::actuation::Activation;
    use crate::effort::{Effort, LawKind};
    let grid = Grid::new(p, s.theta1_0_rad)?;
    let points = measured_points(measured, grid.y[0], grid.y[grid.y.len() - 1])?;
    let options = crate::simulate::Options {
        sample_dt_s: 0.005,
        ..crate::simulate::Options::default()
    };
    let residuals = |x: &DVector<f64>| {
        let effort = Effort {
            press,
            law: LawKind::Capacity,
            activation: Activation::FromRest {
                level: 1.0,
                tau_s: x[2].exp(),
            },
            strength: [x[0], x[1]],
            rows: None,
        };
        // A lift that cannot be simulated (a factor pushed through zero) moves nothing.
        let curve: Vec<(f64, f64)> = effort
            .lift(s, p, &options)
            .map(|e| e.lift.samples.iter().map(|x| (x.y_m, x.v_mps)).collect())
            .unwrap_or_default();
        DVector::from_iterator(
            points.len(),
            points.iter().map(|&(y, v)| rising_velocity(&curve, y) - v),
        )
    };
    let starts = [0.7, 1.0, 1.4].into_iter().flat_map(|a| {
        [0.7, 1.0, 1.4].map(|b| {
            DVector::from_vec(vec![
                a,
                b,
                crate::actuation::ACTIVATION_TIME_CONSTANT_S.ln(),
            ])
        })
    });
    let sol = solve(
        residuals,
        starts,
        &[
            "shoulder_strength",
            "elbow_strength",
            "ln activation_time_constant_s",
        ],
    )?;
    let tau = sol.x[2].exp();
    Ok(CapacityFit {
        shoulder_strength: sol.x[0],
        elbow_strength: sol.x[1],
        activation_time_constant_s: tau,
        se_shoulder_strength: sol.se[0],
        se_elbow_strength: sol.se[1],
        // d τ = τ d(ln τ).
        se_activation_time_constant_s: tau * sol.se[2],
        rms_mps: sol.rms,
        n: sol.n,
        warnings: sol.warnings,
    })
}

/// The velocity of a lift's (height, velocity) samples at height `y` on its way up, by
/// linear interpolation; 0 above the highest height it reached.
fn rising_velocity(curve: &[(f64, f64)], y: f64) -> f64 {
    let top = curve.iter().position(|s| s.1 < 0.0).unwrap_or(curve.len());
    let rising = &curve[..top];
    if rising.len() < 2 || y > rising[rising.len() - 1].0 {
        return 0.0;
    }
    interpolate(rising, y)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parameters_that_cannot_be_told_apart_are_an_error_not_a_fit() {
        // Residuals that do not depend on x1 at all: JᵀJ is singular.
        let f = |x: &DVector<f64>| DVector::from_vec(vec![x[0] - 1.0, 2.0 * x[0] + 0.5, x[0]]);
        let starts = [DVector::from_vec(vec![0.2, 0.3])].into_iter();
        let e = solve(f, starts, &["a", "b"]).err().unwrap();
        assert!(e.to_string().contains("a, b cannot be told apart"), "{e}");
        // Told apart, the same machinery fits and gives finite standard errors.
        let g = |x: &DVector<f64>| {
            DVector::from_vec(vec![
                x[0] - 1.0,
                x[1] + 2.0,
                x[0] + x[1] + 1.05,
                x[0] - x[1] - 3.0,
            ])
        };
        let s = solve(
            g,
            [DVector::from_vec(vec![0.0, 0.0])].into_iter(),
            &["a", "b"],
        )
        .unwrap();
        assert!(
            (s.x[0] - 1.0).abs() < 0.05 && (s.x[1] + 2.0).abs() < 0.05,
            "{}",
            s.x
        );
        assert!(s.se.iter().all(|e| e.is_finite() && *e > 0.0), "{:?}", s.se);
    }
}

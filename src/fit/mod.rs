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
use nalgebra::{Dyn, Matrix2, OMatrix, OVector, Owned, U2, Vector2};
use serde::Serialize;

use crate::analysis::work_energy::WorkEnergy;
use crate::model::{DynamicsError, OneDofModel};
use crate::models::two_link_press::{Model, Params};

/// The lift's functions of the independent angle on a grid from the start to full
/// extension: the bar's height, dy/dθ, J, ΔV and the work per unit torque of each joint.
struct Grid {
    theta: Vec<f64>,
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
            theta: Vec::with_capacity(GRID),
            y: Vec::with_capacity(GRID),
            dy: Vec::with_capacity(GRID),
            inertia: Vec::with_capacity(GRID),
            lifted: Vec::with_capacity(GRID),
            work_1: Vec::with_capacity(GRID),
            work_2: Vec::with_capacity(GRID),
        };
        for i in 0..GRID {
            let theta = theta0 + (we.theta_end - theta0) * i as f64 / (GRID - 1) as f64;
            let (q, qd) = Model::state_at(p, theta, 1.0)?;
            let (x, v) = Model::endpoint_motion(p, &q, &qd);
            let w0 = we.work_per_torque(theta, 0.0)?;
            g.theta.push(theta);
            g.y.push(x[1]);
            g.dy.push(v[1]);
            g.inertia.push(we.inertia(theta)?);
            g.lifted.push(we.lifted_energy(theta)?);
            g.work_1.push(w0);
            g.work_2.push(we.work_per_torque(theta, 1.0)? - w0);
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

/// What the fit found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fit {
    pub tau1_over_mg: f64,
    pub tau2_ratio: f64,
    pub tau1_nm: f64,
    pub tau2_nm: f64,
    /// Standard errors, from σ² (JᵀJ)⁻¹ at the optimum, σ² = RSS/(n − 2).
    pub se_tau1_over_mg: f64,
    pub se_tau2_ratio: f64,
    /// The residuals' root mean square (m/s) and their number.
    pub rms_mps: f64,
    pub n: usize,
    pub warnings: Vec<String>,
}

/// The least-squares problem: parameters (τ1/Mg, k), residuals v_model(yᵢ) − vᵢ.
struct Problem<'a> {
    grid: &'a Grid,
    points: &'a [(f64, f64)],
    mg: f64,
    x: Vector2<f64>,
}

impl Problem<'_> {
    fn residuals_at(&self, x: &Vector2<f64>) -> OVector<f64, Dyn> {
        OVector::<f64, Dyn>::from_iterator(
            self.points.len(),
            self.points
                .iter()
                .map(|&(y, v)| self.grid.velocity(y, x[0] * self.mg, x[1]) - v),
        )
    }

    /// Central differences: the work–energy curve is smooth in both parameters wherever the
    /// lift completes.
    fn jacobian_at(&self, x: &Vector2<f64>) -> OMatrix<f64, Dyn, U2> {
        let mut j = OMatrix::<f64, Dyn, U2>::zeros(self.points.len());
        for c in 0..2 {
            let h = 1e-6 * x[c].abs().max(1e-2);
            let (mut up, mut down) = (*x, *x);
            up[c] += h;
            down[c] -= h;
            let d = (self.residuals_at(&up) - self.residuals_at(&down)) / (2.0 * h);
            j.set_column(c, &d);
        }
        j
    }
}

impl LeastSquaresProblem<f64, Dyn, U2> for Problem<'_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, U2>;
    type ParameterStorage = Owned<f64, U2>;

    fn set_params(&mut self, x: &Vector2<f64>) {
        self.x = *x;
    }

    fn params(&self) -> Vector2<f64> {
        self.x
    }

    fn residuals(&self) -> Option<OVector<f64, Dyn>> {
        Some(self.residuals_at(&self.x))
    }

    fn jacobian(&self) -> Option<OMatrix<f64, Dyn, U2>> {
        Some(self.jacobian_at(&self.x))
    }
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
    // The measured heights, integrated from the model's start.
    let (y0, y_end) = (grid.y[0], grid.y[grid.y.len() - 1]);
    let mut y = y0;
    let mut points = vec![(y0, measured[0].1)];
    for w in measured.windows(2) {
        y += 0.5 * (w[0].1 + w[1].1) * (w[1].0 - w[0].0);
        points.push((y, w[1].1));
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
    // A coarse grid of starting points, then Levenberg–Marquardt from the best.
    let mut best: Option<(f64, Vector2<f64>)> = None;
    for k in [-1.0, -0.5, -0.25, 0.0, 0.25] {
        for t in [0.2, 0.3, 0.4, 0.6, 0.8, 1.2] {
            let x = Vector2::new(t, k);
            let probe = Problem {
                grid: &grid,
                points: &points,
                mg,
                x,
            };
            let rss = probe.residuals_at(&x).norm_squared();
            if best.as_ref().is_none_or(|b| rss < b.0) {
                best = Some((rss, x));
            }
        }
    }
    let (_, start) = best.expect("the grid is not empty");
    let problem = Problem {
        grid: &grid,
        points: &points,
        mg,
        x: start,
    };
    let (solved, report) = LevenbergMarquardt::new().minimize(problem);
    if !report.termination.was_successful() {
        return Err(FitError::Data(format!(
            "the least-squares search did not converge ({:?})",
            report.termination
        )));
    }
    let x = solved.x;
    let r = solved.residuals_at(&x);
    let j = solved.jacobian_at(&x);
    let n = points.len();
    let rss = r.norm_squared();
    let sigma2 = rss / (n.saturating_sub(2).max(1)) as f64;
    let normal: Matrix2<f64> = j.transpose() * &j;
    let mut warnings = Vec::new();
    let (se1, se2) = match normal.try_inverse() {
        Some(inv) => ((sigma2 * inv[(0, 0)]).sqrt(), (sigma2 * inv[(1, 1)]).sqrt()),
        None => {
            warnings.push(
                "the two torques cannot be told apart from this trace: JᵀJ is singular".into(),
            );
            (f64::INFINITY, f64::INFINITY)
        }
    };
    let eig = normal.symmetric_eigenvalues();
    let (lo, hi) = (eig.min(), eig.max());
    if lo <= 1e-8 * hi {
        warnings.push(format!(
            "the fit is ill-conditioned (eigenvalues of JᵀJ {lo:.3e} and {hi:.3e}): τ1 and k trade off along this trace"
        ));
    }
    for (name, value, se) in [("tau1_over_mg", x[0], se1), ("tau2_ratio", x[1], se2)] {
        // An infinite or NaN error counts as unidentifiable too.
        if se.is_nan() || se >= 0.5 * value.abs().max(0.1) {
            warnings.push(format!(
                "{name} = {value:.4} ± {se:.4} is not identifiable from this trace (its standard error is more than half of it)"
            ));
        }
    }
    Ok(Fit {
        tau1_over_mg: x[0],
        tau2_ratio: x[1],
        tau1_nm: x[0] * mg,
        tau2_nm: x[1] * x[0] * mg,
        se_tau1_over_mg: se1,
        se_tau2_ratio: se2,
        rms_mps: (rss / n as f64).sqrt(),
        n,
        warnings,
    })
}

//! One Hill-type muscle–tendon unit: its published parameters; with a rigid tendon, the
//! tension it transmits at a length, a lengthening speed and an activation; with an elastic
//! tendon, the rate of its tendon force, the state of De Groote et al. 2016's
//! tendon-force-explicit formulation (as `sympy.physics.biomechanics` writes it).

use serde::Serialize;

use super::curves::{
    active_length, passive_length, tendon_length, tendon_length_inverse, tendon_stiffness,
    velocity, velocity_inverse,
};
use crate::numeric::search::illinois;

/// The least activation an elastic-tendon fibre works at: the explicit formulation divides
/// by a f_L(l̃), so the activation is held at or above OpenSim's `minimum_activation` of its
/// equilibrium muscle (Millard et al. 2013, J Biomech Eng 135:021005).
pub const MIN_ELASTIC_ACTIVATION: f64 = 0.01;

/// The activation an elastic-tendon fibre works at: `a` held at `MIN_ELASTIC_ACTIVATION` or
/// above, or `None` for one outside [0, 1] (NaN included).
fn fibre_activation(a: f64) -> Option<f64> {
    (0.0..=1.0)
        .contains(&a)
        .then(|| a.max(MIN_ELASTIC_ACTIVATION))
}

/// Whether a muscle's tendon stays at its slack length or stretches under its force.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tendon {
    Rigid,
    /// Stretching along the tendon curve; the normalised tendon force is a state of the lift.
    Elastic,
}

/// A muscle's parameters (SI units; the maximal velocity in optimal fibre lengths per second).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HillMuscle {
    pub name: &'static str,
    /// F₀, the maximal isometric force (N).
    pub max_force_n: f64,
    /// The optimal fibre length and the tendon slack length (m).
    pub optimal_fibre_m: f64,
    pub tendon_slack_m: f64,
    /// The pennation angle at the optimal fibre length (rad).
    pub pennation_rad: f64,
    /// The maximal shortening velocity (optimal lengths per second).
    pub max_velocity_per_s: f64,
}

/// A muscle's fibre state with a rigid tendon.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fibre {
    /// l̃, the fibre length over the optimal one.
    pub length: f64,
    /// ṽ, the lengthening velocity over the maximal shortening one.
    pub velocity: f64,
    /// cos α, the fibre's alignment with the tendon.
    pub cos_pennation: f64,
}

impl HillMuscle {
    /// Positive finite forces, lengths and velocity, a pennation in [0, π/2).
    pub fn check(&self) -> Result<(), String> {
        for (what, v) in [
            ("the maximal isometric force", self.max_force_n),
            ("the optimal fibre length", self.optimal_fibre_m),
            ("the tendon slack length", self.tendon_slack_m),
            ("the maximal shortening velocity", self.max_velocity_per_s),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(format!("{}: {what} must be positive, not {v}", self.name));
            }
        }
        if !(0.0..std::f64::consts::FRAC_PI_2).contains(&self.pennation_rad) {
            return Err(format!(
                "{}: the pennation angle must be in [0, π/2) rad, not {}",
                self.name, self.pennation_rad
            ));
        }
        Ok(())
    }

    /// The fibre at the muscle–tendon length `l_m` (m) and its rate `v_mps` (m/s), with the
    /// fibre at constant thickness (l_M sin α = l_opt sin α_opt) and the tendon rigid at its
    /// slack length; `None` where the unit is shorter than the tendon (slack: no force).
    pub fn fibre(&self, l_m: f64, v_mps: f64) -> Option<Fibre> {
        let (length, cos) = self.fibre_along(l_m - self.tendon_slack_m)?;
        Some(Fibre {
            length,
            velocity: v_mps * cos / (self.max_velocity_per_s * self.optimal_fibre_m),
            cos_pennation: cos,
        })
    }

    /// The fibre at constant thickness whose length along the tendon is `along` (m): (l̃,
    /// cos α), or `None` where it has none (along ≤ 0).
    fn fibre_along(&self, along: f64) -> Option<(f64, f64)> {
        if along.is_nan() || along <= 0.0 {
            return None;
        }
        let fibre = along.hypot(self.optimal_fibre_m * self.pennation_rad.sin());
        Some((fibre / self.optimal_fibre_m, along / fibre))
    }

    /// The tendon's tension (N, ≥ 0) at length `l_m`, rate `v_mps` and activation `a`:
    /// F₀ (a f_L(l̃) f_V(ṽ) + f_PE(l̃)) cos α.
    pub fn tension(&self, l_m: f64, v_mps: f64, a: f64) -> f64 {
        self.fibre(l_m, v_mps).map_or(0.0, |f| {
            let fibre =
                a * active_length(f.length) * velocity(f.velocity) + passive_length(f.length);
            (self.max_force_n * fibre * f.cos_pennation).max(0.0)
        })
    }

    /// The fibre behind a tendon carrying the normalised force `f_t` = F_T/F₀: the tendon at
    /// the length that force stretches it to, the fibre the rest of the unit's length `l_m`
    /// (m), at constant thickness; (l̃, cos α), or `None` where no tendon length carries the
    /// force (f_t ≤ −0.25) or the tendon takes the whole unit.
    pub fn fibre_behind(&self, l_m: f64, f_t: f64) -> Option<(f64, f64)> {
        self.fibre_along(l_m - tendon_length_inverse(f_t) * self.tendon_slack_m)
    }

    /// dF̃_T/dt (1/s) of an elastic tendon carrying `f_t` = F_T/F₀ in a unit of length `l_m`
    /// (m) lengthening at `v_mps` (m/s), at activation `a` in [0, 1] (held ≥
    /// `MIN_ELASTIC_ACTIVATION`): the fibre's velocity from its force balance
    /// F̃_T / cos α = a f_L f_V + f_PE through the inverse of f_V, the tendon's lengthening
    /// what the fibre leaves of the unit's, times the tendon's stiffness. NaN where the fibre
    /// is undefined (`fibre_behind`) or the activation is not in [0, 1].
    pub fn tendon_force_rate(&self, l_m: f64, v_mps: f64, a: f64, f_t: f64) -> f64 {
        let (Some((l, cos)), Some(a)) = (self.fibre_behind(l_m, f_t), fibre_activation(a)) else {
            return f64::NAN;
        };
        let f_v = (f_t / cos - passive_length(l)) / (a * active_length(l));
        let fibre_mps = velocity_inverse(f_v) * self.max_velocity_per_s * self.optimal_fibre_m;
        let tendon_mps = v_mps - fibre_mps / cos;
        tendon_stiffness(f_t) * tendon_mps / self.tendon_slack_m
    }

    /// The normalised tendon force at which the fibre, at rest in a unit of length `l_m` (m)
    /// at activation `a` in [0, 1], balances its tendon (the start of a lift from rest);
    /// `None` where the unit is too short for any, or the activation is not in [0, 1]. The
    /// balance rises from the slack tendon (a long fibre) to the tendon that takes the whole
    /// unit (cos α → 0), and its root is bracketed there.
    pub fn isometric_tendon_force(&self, l_m: f64, a: f64) -> Option<f64> {
        let a = fibre_activation(a)?;
        let balance = |f_t: f64| -> Result<f64, ()> {
            let (l, cos) = self.fibre_behind(l_m, f_t).ok_or(())?;
            Ok(f_t / cos - (a * active_length(l) * velocity(0.0) + passive_length(l)))
        };
        // Just inside the tendon curve's range, and just short of the whole unit (or, for a
        // unit far longer than its tendon, a force no fibre reaches: f_T overflows there).
        let lo = -0.25 + 1e-9;
        let hi = tendon_length(l_m / self.tendon_slack_m * (1.0 - 1e-9)).min(1e6);
        let (b_lo, b_hi) = (balance(lo).ok()?, balance(hi).ok()?);
        if !(lo < hi && b_lo < 0.0 && b_hi > 0.0) {
            return None;
        }
        illinois(balance, (lo, hi), (b_lo, b_hi), 1e-14)
            .ok()
            .flatten()
    }

    /// These parameters with the lengths scaled by `s` (a subject larger or smaller than the
    /// source's; the force and the velocity in optimal lengths per second unchanged).
    pub fn scaled(&self, s: f64) -> HillMuscle {
        HillMuscle {
            optimal_fibre_m: self.optimal_fibre_m * s,
            tendon_slack_m: self.tendon_slack_m * s,
            ..*self
        }
    }
}

//! One Hill-type muscle–tendon unit with a rigid tendon: its published parameters and the
//! tension it transmits at a length, a lengthening speed and an activation.

use serde::Serialize;

use super::curves::{active_length, passive_length, velocity};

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
        let along = l_m - self.tendon_slack_m;
        if along <= 0.0 {
            return None;
        }
        let h = self.optimal_fibre_m * self.pennation_rad.sin();
        let fibre = along.hypot(h);
        let cos = along / fibre;
        Some(Fibre {
            length: fibre / self.optimal_fibre_m,
            velocity: v_mps * cos / (self.max_velocity_per_s * self.optimal_fibre_m),
            cos_pennation: cos,
        })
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

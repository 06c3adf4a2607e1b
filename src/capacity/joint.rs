//! One joint's torque capacity: the published parameters of one direction of one joint, and
//! how the model's coordinates map onto the anatomical angle the parameters are given in.

use std::borrow::Cow;

use serde::Serialize;

use crate::actuation::Branches;

use super::curves::{PassiveBranch, VelocityBranch, VelocityShape, active_angle, passive_on};

/// A joint's curves made ready to evaluate: its torque–velocity shape and the reciprocals of
/// the widths its angle and velocity are normalised by, computed once instead of divided by
/// at every evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Curves {
    pub shape: VelocityShape,
    /// 1/σ, 1/(φ_one − φ_zero) (1/rad) and 1/ω_max (s/rad).
    pub per_width: f64,
    pub per_passive_span: f64,
    pub per_omega_max: f64,
}

/// The capacity parameters of one joint and direction, in the source's anatomical angle
/// (rad) and with concentric (shortening) velocities positive (rad/s).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JointCapacity {
    /// The source's name of the row (or of the file that changed it).
    pub source: Cow<'static, str>,
    /// τ_max, the maximal active isometric torque (N·m).
    pub tau_max_nm: f64,
    /// ω_max, the maximal concentric angular velocity (rad/s).
    pub omega_max_rad_s: f64,
    /// The angle of peak active torque (rad) and the active curve's width σ (rad).
    pub angle_opt_rad: f64,
    pub width_rad: f64,
    /// f_V at the maximal eccentric velocity, and at half the maximal concentric one.
    pub eccentric_plateau: f64,
    pub tv_at_half_omega_max: f64,
    /// The angles where the passive torque is 0 and where it is τ_max (rad).
    pub passive_zero_rad: f64,
    pub passive_one_rad: f64,
}

/// The rows of the "gymnast" set of rbdl's `Millard2016TorqueMuscle.cc` (Millard, zlib
/// licence): one elite male gymnast, 69.6 kg, 1.732 m (Jackson 2010; Kentel et al. 2011,
/// scaled to Jackson's subject). Angles are the source's anatomical ones (`docs/parameters.md`).
// The source's digits as printed, though some are near π/2, π/3 or π/6.
#[allow(clippy::approx_constant)]
pub const GYMNAST_SHOULDER_HORIZONTAL_ADDUCTION: JointCapacity = JointCapacity {
    source: Cow::Borrowed("gymnast ShoulderHorizontalAdduction"),
    tau_max_nm: 128.496,
    omega_max_rad_s: 18.05,
    angle_opt_rad: 0.839204,
    width_rad: 1.28041,
    eccentric_plateau: 1.25856,
    tv_at_half_omega_max: 0.214179,
    passive_zero_rad: 1.5708,
    passive_one_rad: 2.26893,
};

/// Shoulder flexion of the same set (the set has no shoulder abduction row).
// The source's digits as printed, though some are near π/2, π/3 or π/6.
#[allow(clippy::approx_constant)]
pub const GYMNAST_SHOULDER_FLEXION: JointCapacity = JointCapacity {
    source: Cow::Borrowed("gymnast ShoulderFlexion"),
    tau_max_nm: 91.1388,
    omega_max_rad_s: 19.0764,
    angle_opt_rad: 0.890118,
    width_rad: 1.2898,
    eccentric_plateau: 1.23011,
    tv_at_half_omega_max: 0.249656,
    passive_zero_rad: -0.523599,
    passive_one_rad: -1.0472,
};

/// Elbow extension of the same set.
pub const GYMNAST_ELBOW_EXTENSION: JointCapacity = JointCapacity {
    source: Cow::Borrowed("gymnast ElbowExtension"),
    tau_max_nm: 69.8728,
    omega_max_rad_s: 18.45,
    angle_opt_rad: 1.64319,
    width_rad: 1.30795,
    eccentric_plateau: 1.31709,
    tv_at_half_omega_max: 0.189676,
    passive_zero_rad: 2.0944,
    passive_one_rad: 2.61799,
};

/// How far past the angle of peak torque the source's active curve reaches (in σ): rbdl's
/// curve ends where the Gaussian falls to 10⁻³, √(2 ln 1000) σ.
pub const ACTIVE_REACH_SIGMAS: f64 = 3.716_922_188_849_838;

impl JointCapacity {
    /// The curves ready to evaluate, or the reason the parameters have no torque–velocity
    /// shape.
    pub fn curves(&self) -> Result<Curves, String> {
        let shape = VelocityShape::new(self.tv_at_half_omega_max, self.eccentric_plateau)
            .ok_or_else(|| {
                format!(
                    "{}: f_V(½ ω_max) = {} (tv_at_half_omega_max) and the eccentric plateau {} (eccentric_plateau) give no torque–velocity curve: the first must be in (0, 0.5), the second above 1",
                    self.source, self.tv_at_half_omega_max, self.eccentric_plateau
                )
            })?;
        Ok(Curves {
            shape,
            per_width: 1.0 / self.width_rad,
            per_passive_span: 1.0 / (self.passive_one_rad - self.passive_zero_rad),
            per_omega_max: 1.0 / self.omega_max_rad_s,
        })
    }

    /// Positive finite τ_max, ω_max and width, distinct passive angles and a velocity shape.
    pub fn check(&self) -> Result<(), String> {
        for (name, value, unit) in [
            ("tau_max_nm", self.tau_max_nm, "N·m"),
            ("omega_max_rad_s", self.omega_max_rad_s, "rad/s"),
            (
                "width_rad (the active curve's width)",
                self.width_rad,
                "rad",
            ),
        ] {
            if !(value > 0.0 && value.is_finite()) {
                return Err(format!(
                    "{}: {name} must be a positive number of {unit}, not {value}",
                    self.source
                ));
            }
        }
        let angles = [
            self.angle_opt_rad,
            self.passive_zero_rad,
            self.passive_one_rad,
        ];
        if !angles.iter().all(|a| a.is_finite()) || self.passive_zero_rad == self.passive_one_rad {
            return Err(format!(
                "{}: the angles angle_opt_rad, passive_zero_rad and passive_one_rad must be finite, and the two passive angles distinct",
                self.source
            ));
        }
        self.curves().map(|_| ())
    }

    /// The capacity (N·m, ≥ 0) at the anatomical angle `phi` (rad), the concentric velocity
    /// `omega` (rad/s) and the activation `s`: τ_max (s f_A f_V + f_P), each term
    /// non-negative on the branch its value falls on (a muscle pulls, it does not push).
    pub fn torque(&self, c: &Curves, phi: f64, omega: f64, s: f64) -> f64 {
        self.torque_held(c, phi, omega, s, None)
    }

    /// The capacity with f_V and f_P on the branches the state falls on or, `held`, on those
    /// whose joins it says are passed (the sides of `JointLaw::switching`'s functions),
    /// continued past them.
    // Inlined into `JointLaw::input`, every right-hand side's: out of line it cost 1 %.
    #[inline(always)]
    fn torque_held(&self, c: &Curves, phi: f64, omega: f64, s: f64, held: Option<Branches>) -> f64 {
        let (w, x) = self.normalised(c, phi, omega);
        let (velocity, passive) = branches_of((w, x), held);
        self.active_on(c, phi, w, s, velocity) + self.tau_max_nm * passive_on(passive, x)
    }

    /// The curves' variables at φ and ω: w = ω/ω_max and x = (φ − φ_zero)/(φ_one − φ_zero).
    fn normalised(&self, c: &Curves, phi: f64, omega: f64) -> (f64, f64) {
        (
            omega * c.per_omega_max,
            (phi - self.passive_zero_rad) * c.per_passive_span,
        )
    }

    /// The active part alone, s τ_max f_A(φ) f_V(ω/ω_max) (N·m).
    pub fn active(&self, c: &Curves, phi: f64, omega: f64, s: f64) -> f64 {
        let w = omega * c.per_omega_max;
        self.active_on(c, phi, w, s, VelocityBranch::of(w))
    }

    /// s τ_max f_A(φ) f_V(w), f_V on `branch`.
    fn active_on(&self, c: &Curves, phi: f64, w: f64, s: f64, branch: VelocityBranch) -> f64 {
        let f_a = active_angle((phi - self.angle_opt_rad) * c.per_width);
        self.tau_max_nm * s * f_a * c.shape.on(branch, w)
    }

    /// The active curve's range, φ_opt ± `ACTIVE_REACH_SIGMAS` σ (rad): what the source's
    /// curve covers.
    pub fn active_range_rad(&self) -> (f64, f64) {
        let reach = ACTIVE_REACH_SIGMAS * self.width_rad;
        (self.angle_opt_rad - reach, self.angle_opt_rad + reach)
    }

    /// Whether `phi` is inside the active curve's range.
    pub fn active_covers(&self, phi: f64) -> bool {
        let (low, high) = self.active_range_rad();
        (low..=high).contains(&phi)
    }

    /// Whether `phi` is on the passive curve's side of its one-norm angle (beyond which the
    /// passive torque is held at τ_max), on whichever side of its zero angle the curve runs.
    pub fn passive_covers(&self, phi: f64) -> bool {
        (phi - self.passive_zero_rad) / (self.passive_one_rad - self.passive_zero_rad) <= 1.0
    }
}

/// How many switching functions one joint's law has: the velocity curve's three joins and
/// the passive curve's two.
pub const SWITCHES: usize = VelocityBranch::JOINS.len() + PassiveBranch::JOINS.len();

/// The curves' branches at (w, x), or those whose joins `held` says are passed.
fn branches_of((w, x): (f64, f64), held: Option<Branches>) -> (VelocityBranch, PassiveBranch) {
    match held {
        Some(b) => (
            VelocityBranch::above([b.positive(0), b.positive(1), b.positive(2)]),
            PassiveBranch::above([b.positive(3), b.positive(4)]),
        ),
        None => (VelocityBranch::of(w), PassiveBranch::of(x)),
    }
}

/// A capacity law on one joint of a chain: which input it drives, and the map from the
/// model's absolute angles to the anatomical angle, φ = sign (Σ cᵢ qᵢ − offset), with the
/// model torque `torque_sign` × the capacity.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JointLaw {
    /// The joint's name in messages (`shoulder`, `elbow`).
    pub joint: &'static str,
    pub capacity: JointCapacity,
    /// The input (index in the model's `INPUTS`) the torque goes to.
    pub input: usize,
    /// The joint coordinate as (coordinate index, coefficient) terms: θ2 − θ1 is
    /// [(1, 1), (0, −1)].
    pub terms: Vec<(usize, f64)>,
    pub angle_sign: f64,
    pub offset_rad: f64,
    /// +1 where the capacity drives the input positive, −1 where negative (an extensor τ2).
    pub torque_sign: f64,
    /// A factor on τ_max (1 for the source's lifter).
    pub strength_scale: f64,
}

impl JointLaw {
    /// The joint coordinate Σ cᵢ xᵢ of positions or rates.
    fn combine(&self, x: &[f64]) -> f64 {
        self.terms.iter().map(|&(i, c)| c * x[i]).sum()
    }

    /// The anatomical angle (rad) at the chain's coordinates `q`.
    pub fn angle(&self, q: &[f64]) -> f64 {
        self.angle_sign * (self.combine(q) - self.offset_rad)
    }

    /// The concentric angular velocity (rad/s): the joint turning the way its torque acts.
    pub fn concentric_velocity(&self, qd: &[f64]) -> f64 {
        self.torque_sign * self.combine(qd)
    }

    /// The model's input (N·m) at the state and activation, the curves on the branches the
    /// state falls on or, `held`, on those whose joins it says the joint is past (the sides
    /// of `switching`'s functions).
    #[inline]
    pub fn input(&self, c: &Curves, q: &[f64], qd: &[f64], s: f64, held: Option<Branches>) -> f64 {
        let capacity =
            self.capacity
                .torque_held(c, self.angle(q), self.concentric_velocity(qd), s, held);
        self.torque_sign * self.strength_scale * capacity
    }

    /// The joint's switching functions, `SWITCHES` of them: w minus each of the velocity
    /// curve's joins, then x minus each of the passive curve's.
    pub fn switching(&self, c: &Curves, q: &[f64], qd: &[f64], g: &mut [f64]) {
        let (w, x) = self
            .capacity
            .normalised(c, self.angle(q), self.concentric_velocity(qd));
        let joins = VelocityBranch::JOINS.iter().map(|j| w - j);
        let passive = PassiveBranch::JOINS.iter().map(|j| x - j);
        for (g, v) in g.iter_mut().zip(joins.chain(passive)) {
            *g = v;
        }
    }

    /// The model's input (N·m) of the active part alone, isometric, at the posture.
    pub fn active_isometric(&self, c: &Curves, q: &[f64], s: f64) -> f64 {
        let active = self.capacity.active(c, self.angle(q), 0.0, s);
        self.torque_sign * self.strength_scale * active
    }
}

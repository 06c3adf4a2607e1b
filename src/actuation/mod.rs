//! Torque laws: what the joints and muscles do over a lift, as the simulator asks for it;
//! and the activation that scales a full-effort law, with the instant its bar lifts off.

mod activation;

pub use activation::{ACTIVATION_TIME_CONSTANT_S, Activation, Clock, lift_off};

use crate::model::{DynamicsError, OneDofModel};

/// A torque law: writes the inputs (in the model's `INPUTS` order, N·m and N) at time `t`
/// (s) and the chain's coordinates `q` (rad) and rates `qd` (rad/s) into `u`.
///
/// A law may carry states of its own (an elastic tendon's force per muscle), integrated with
/// the motion: it says how many (`states`), where they start (`start_states`), what inputs
/// they give (`inputs_with`) and how fast they change (`state_rates`). A law of (t, q, q̇)
/// alone keeps the defaults. A shoulder torque that builds up to its target with a 50 ms lag,
/// the torque itself the law's state:
///
/// ```
/// use liftchain::actuation::TorqueLaw;
/// use liftchain::model::DynamicsError;
/// use liftchain::models::two_link_press::Model;
/// use liftchain::params::{BENCH_PRESS, Overrides};
/// use liftchain::simulate::{Options, simulate};
///
/// struct Lagged { target_nm: f64, lag_s: f64 }
///
/// impl TorqueLaw for Lagged {
///     // Without its state (the statics, the lift-off): the torque at its start.
///     fn inputs(&self, _t: f64, _q: &[f64], _qd: &[f64], u: &mut [f64]) {
///         u.copy_from_slice(&[0.8 * self.target_nm, 0.0]);
///     }
///     fn states(&self) -> usize { 1 }
///     fn start_states(&self, _t: f64, _q: &[f64], s: &mut [f64]) -> Result<(), DynamicsError> {
///         s[0] = 0.8 * self.target_nm; // enough to lift the bar off its support
///         Ok(())
///     }
///     fn inputs_with(&self, _t: f64, _q: &[f64], _qd: &[f64], s: &[f64], u: &mut [f64]) {
///         u.copy_from_slice(&[s[0], 0.0]);
///     }
///     fn state_rates(&self, _t: f64, _q: &[f64], _qd: &[f64], s: &[f64], ds: &mut [f64]) {
///         ds[0] = (self.target_nm - s[0]) / self.lag_s;
///     }
/// }
///
/// let (scenario, p) = Overrides::default().apply(&BENCH_PRESS)?;
/// let law = Lagged { target_nm: 0.45 * scenario.bar_half_mass_kg * p.g, lag_s: 0.05 };
/// let lift = simulate::<Model, _>(&p, scenario.theta1_0_rad, &law, &Options::default())?;
/// assert!(lift.completed());
/// // Each sample carries the state: the torque, on its way to the target.
/// let early = &lift.samples[1];
/// assert!(early.law_states[0] > 0.8 * law.target_nm && early.law_states[0] < law.target_nm);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub trait TorqueLaw {
    /// The inputs at (t, q, q̇); for a law with states, at the states `start_states` would
    /// give for the posture at rest (what the statics and the lift-off read).
    fn inputs(&self, t: f64, q: &[f64], qd: &[f64], u: &mut [f64]);

    /// How many states the law integrates beside the motion.
    fn states(&self) -> usize {
        0
    }

    /// The law's states at time `t` with the chain at rest at `q`, into `s` (`states()`
    /// long); an error where the posture gives none.
    fn start_states(&self, _t: f64, _q: &[f64], _s: &mut [f64]) -> Result<(), DynamicsError> {
        Ok(())
    }

    /// The inputs at (t, q, q̇) and the law's states `s`.
    fn inputs_with(&self, t: f64, q: &[f64], qd: &[f64], _s: &[f64], u: &mut [f64]) {
        self.inputs(t, q, qd, u)
    }

    /// The rates of the law's states at (t, q, q̇, s), into `ds`.
    fn state_rates(&self, _t: f64, _q: &[f64], _qd: &[f64], _s: &[f64], _ds: &mut [f64]) {}

    /// How many switching functions the law has: smooth functions of (t, q, q̇) whose zeros
    /// are where its formula changes branch (a kink, a jump in a derivative), at most
    /// `Branches::MAX`. An integrator stepping across such a join shrinks its steps to follow
    /// it; the simulator instead holds each branch over a step (`inputs_held`), locates the
    /// switch on the dense output and restarts the integration there. A shoulder torque
    /// with a spring that pushes until the upper arm passes an angle, a kink there:
    ///
    /// ```
    /// use liftchain::actuation::{Branches, TorqueLaw};
    /// use liftchain::models::two_link_press::Model;
    /// use liftchain::params::{BENCH_PRESS, Overrides};
    /// use liftchain::simulate::{Options, simulate};
    ///
    /// struct Sprung { base_nm: f64, k_nm_per_rad: f64, theta_k_rad: f64 }
    ///
    /// impl TorqueLaw for Sprung {
    ///     // Each state on the branch it falls on (the statics, the samples).
    ///     fn inputs(&self, t: f64, q: &[f64], qd: &[f64], u: &mut [f64]) {
    ///         let mut g = [0.0];
    ///         self.switching(t, q, qd, &mut g);
    ///         self.inputs_held(Branches::of(&g), t, q, qd, &[], u)
    ///     }
    ///     fn switches(&self) -> usize { 1 }
    ///     fn switching(&self, _t: f64, q: &[f64], _qd: &[f64], g: &mut [f64]) {
    ///         g[0] = q[0] - self.theta_k_rad; // θ1 past the spring's end
    ///     }
    ///     // Below θk the spring's formula, continued past θk while a step crosses it.
    ///     fn inputs_held(&self, b: Branches, _t: f64, q: &[f64], _qd: &[f64], _s: &[f64],
    ///                    u: &mut [f64]) {
    ///         let spring = if b.positive(0) { 0.0 } else { self.k_nm_per_rad * (self.theta_k_rad - q[0]) };
    ///         u.copy_from_slice(&[self.base_nm + spring, 0.0]);
    ///     }
    /// }
    ///
    /// let (scenario, p) = Overrides::default().apply(&BENCH_PRESS)?;
    /// let theta0 = scenario.theta1_0_rad;
    /// let law = Sprung { base_nm: 0.45 * scenario.bar_half_mass_kg * p.g, k_nm_per_rad: 50.0,
    ///                    theta_k_rad: theta0 + 0.3 };
    /// let options = Options::default();
    /// let held = simulate::<Model, _>(&p, theta0, &law, &options)?;
    /// // The same torques as a closure, without the switch.
    /// let plain = |t: f64, q: &[f64], qd: &[f64], u: &mut [f64]| law.inputs(t, q, qd, u);
    /// let followed = simulate::<Model, _>(&p, theta0, &plain, &options)?;
    /// assert!(held.completed() && followed.completed());
    /// assert!((held.duration_s() - followed.duration_s()).abs() < 1e-9);
    /// assert!(held.evaluations < followed.evaluations);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    fn switches(&self) -> usize {
        0
    }

    /// The switching functions at (t, q, q̇), into `g` (`switches()` long).
    fn switching(&self, _t: f64, _q: &[f64], _qd: &[f64], _g: &mut [f64]) {}

    /// The inputs with each switch's branch held on its side in `branches`, each branch's
    /// formula continued smoothly past its switch (and kept finite far from it).
    fn inputs_held(
        &self,
        _branches: Branches,
        t: f64,
        q: &[f64],
        qd: &[f64],
        s: &[f64],
        u: &mut [f64],
    ) {
        self.inputs_with(t, q, qd, s, u)
    }

    /// The inputs, where they do not depend on time or state: the simulator then takes the
    /// model's faster path that skips the state the law would otherwise be handed.
    fn constant(&self) -> Option<&[f64]> {
        None
    }

    /// Constant inputs, where the law has them, are as many as the model's `inputs`.
    fn check_len(&self, inputs: usize) -> Result<(), DynamicsError> {
        self.constant()
            .map_or(Ok(()), |u| check_constant(u, inputs))
    }
}

/// Constant inputs `u` are as many as the model's `inputs`.
pub fn check_constant(u: &[f64], inputs: usize) -> Result<(), DynamicsError> {
    if u.len() == inputs {
        Ok(())
    } else {
        Err(DynamicsError::WrongLength {
            what: "the constant inputs",
            expected: inputs,
            got: u.len(),
        })
    }
}

impl<F: Fn(f64, &[f64], &[f64], &mut [f64])> TorqueLaw for F {
    fn inputs(&self, t: f64, q: &[f64], qd: &[f64], u: &mut [f64]) {
        self(t, q, qd, u)
    }
}

/// The side of each of a law's switches, held over an integration step: bit k set where
/// switching function k is on its positive side (zero counts as positive).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Branches(u64);

impl Branches {
    /// The most switches a law may have.
    pub const MAX: usize = 64;

    /// The sides of the switching functions' values `g`.
    pub fn of(g: &[f64]) -> Branches {
        Branches(
            g.iter()
                .take(Self::MAX)
                .enumerate()
                .filter(|(_, v)| **v >= 0.0)
                .fold(0, |bits, (k, _)| bits | (1 << k)),
        )
    }

    /// Whether switch `k` is held on its positive side.
    pub fn positive(self, k: usize) -> bool {
        k < Self::MAX && self.0 & (1 << k) != 0
    }

    /// The sides of the switches from `start` on, renumbered from 0: a part of a law's
    /// switches, as one of its joints reads them.
    pub fn starting_at(self, start: usize) -> Branches {
        Branches(self.0.checked_shr(start as u32).unwrap_or(0))
    }

    /// These sides with switch `k` moved to the other side.
    pub fn flipped(self, k: usize) -> Branches {
        Branches(if k < Self::MAX {
            self.0 ^ (1 << k)
        } else {
            self.0
        })
    }
}

/// Inputs held constant over the lift.
#[derive(Debug, Clone, PartialEq)]
pub struct Constant(pub Vec<f64>);

impl TorqueLaw for Constant {
    fn inputs(&self, _t: f64, _q: &[f64], _qd: &[f64], u: &mut [f64]) {
        u.copy_from_slice(&self.0)
    }

    fn constant(&self) -> Option<&[f64]> {
        Some(&self.0)
    }
}

/// The torque ratios k = τ2/τ1 the commands and sweeps accept.
pub const TORQUE_RATIO: (f64, f64) = (-100.0, 100.0);

/// The joint torques for a torque τ on the independent joint and k·τ on the other (N·m),
/// in the model's `INPUTS` order: the article's constant-ratio pair τ2 = k τ1.
pub fn torques<M: OneDofModel>(tau: f64, k: f64) -> Vec<f64> {
    let mut u = vec![0.0; M::INPUTS.len()];
    u[M::TORQUE] = tau;
    u[M::OTHER_TORQUE] = k * tau;
    u
}

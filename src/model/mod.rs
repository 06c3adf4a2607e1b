//! What every declared model provides: the traits the runtime works through, the audit
//! table's row type, the errors generated functions return, and the support code the
//! generated functions call.

mod audit;
mod error;
#[doc(hidden)]
pub mod support;

pub use audit::{EquationFormat, EquationInfo, latex_document, listing};
pub use error::{DynamicsError, ParamError};

/// A chain model as the runtime sees it. The macro implements it for each declared model;
/// slices are in the model's coordinate, input and reaction orders, and of the model's
/// lengths: the methods that return a `Result` say `WrongLength`, the others (the hot paths)
/// panic on a wrong length, as `point_kinematics` does on a point past `POINTS`.
pub trait ChainModel {
    type Params: Copy + std::fmt::Debug;
    const NAME: &'static str;
    /// The link angles θ_i, in chain order.
    const COORDINATES: &'static [&'static str];
    /// The joint torques, then the muscle tensions.
    const INPUTS: &'static [&'static str];
    /// How many of `INPUTS`, the last ones, are muscle tensions (N): a muscle pulls, so
    /// none is negative.
    const TENSIONS: usize;
    /// The constraint reaction forces.
    const REACTIONS: &'static [&'static str];
    fn equations() -> &'static [EquationInfo];
    fn validate(p: &Self::Params) -> Result<(), ParamError>;
    /// q̈ and the reaction forces λ from the state (q, q̇) and inputs u.
    fn forward_dynamics(
        p: &Self::Params,
        q: &[f64],
        qd: &[f64],
        u: &[f64],
        qdd: &mut [f64],
        lambda: &mut [f64],
    ) -> Result<(), DynamicsError>;
    fn kinetic_energy(p: &Self::Params, q: &[f64], qd: &[f64]) -> f64;
    fn potential_energy(p: &Self::Params, q: &[f64]) -> f64;
    /// The power of the joint torques and muscle tensions.
    fn actuator_power(p: &Self::Params, q: &[f64], qd: &[f64], u: &[f64]) -> f64;
    /// The constraint residuals g(q), zero on the constraints.
    fn constraint_residual(p: &Self::Params, q: &[f64], out: &mut [f64]);

    /// The points whose kinematics `point_kinematics` gives: each link's start, centre of
    /// mass and end, each muscle's ends, each constraint's point.
    const POINTS: &'static [&'static str];
    /// The parameters' names, in the order of `params_from` and `params_values`.
    const PARAMS: &'static [&'static str];
    /// The parameters from their values in `PARAMS` order (as many as `PARAMS` has).
    fn params_from(values: &[f64]) -> Self::Params;
    /// The parameters' values in `PARAMS` order.
    fn params_values(p: &Self::Params) -> Vec<f64>;
    /// The state the general simulator integrates, (q, q̇, work): a fixed-size array of
    /// 2N + 1 values.
    type State: differential_equations::traits::State<f64>
        + Copy
        + Default
        + AsRef<[f64]>
        + AsMut<[f64]>;
    /// The general path's right-hand side: (q, q̇) moved onto the constraints (Newton's method
    /// on `dependent`, then their rates), the inputs `inputs(q, q̇, u)` writes there, q̈ and
    /// λ from the KKT system; returns the inputs' power (W). Each sine and cosine of the final
    /// configuration is computed once.
    #[allow(clippy::too_many_arguments)]
    fn motion(
        p: &Self::Params,
        q: &mut [f64],
        qd: &mut [f64],
        dependent: &[usize],
        inputs: &mut InputsAt<'_>,
        u: &mut [f64],
        qdd: &mut [f64],
        lambda: &mut [f64],
    ) -> Result<f64, DynamicsError>;
    /// The generalised forces of gravity, the velocities and the inputs, so that
    /// M q̈ = forcing + Aᵀλ (N·m per coordinate).
    fn forcing(p: &Self::Params, q: &[f64], qd: &[f64], u: &[f64], out: &mut [f64]);
    /// The constraint Jacobian A = ∂g/∂q, row-major (C rows of N).
    fn constraint_jacobian(p: &Self::Params, q: &[f64], out: &mut [f64]);
    /// Position (m), velocity (m/s) and acceleration (m/s²) of `POINTS[point]`.
    fn point_kinematics(
        p: &Self::Params,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
        point: usize,
    ) -> [[f64; 2]; 3];
    /// The force on each link from its parent body (N), in chain order.
    fn joint_reactions(
        p: &Self::Params,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
        u: &[f64],
        lambda: &[f64],
        out: &mut [[f64; 2]],
    );
    /// What a sample of a lift adds to the motion at (q, q̇, q̈, u, λ): each link's joint
    /// reaction into `reactions` (N, as `joint_reactions`), the kinetic and the potential
    /// energy (J) and the kinematics of `POINTS[point]` (as `point_kinematics`), the angles'
    /// sines and cosines computed once for all of them.
    #[allow(clippy::too_many_arguments)]
    fn sample(
        p: &Self::Params,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
        u: &[f64],
        lambda: &[f64],
        point: usize,
        reactions: &mut [[f64; 2]],
    ) -> (f64, f64, [[f64; 2]; 3]);
    /// Moves (q, q̇) onto the constraints: Newton's method on the coordinates `dependent`
    /// (one per constraint condition) until g(q) = 0, then their rates so that A q̇ = 0, the
    /// other coordinates and rates held.
    fn on_constraints(
        p: &Self::Params,
        q: &mut [f64],
        qd: &mut [f64],
        dependent: &[usize],
    ) -> Result<(), DynamicsError>;
}

/// Writes the inputs for a state (q, q̇) into `u`: a torque law at one instant.
pub type InputsAt<'a> = dyn FnMut(&[f64], &[f64], &mut [f64]) + 'a;

/// A one-degree-of-freedom chain with the reduced forms (declared with `independent`): what
/// the exact work–energy route, the statics and the thresholds work through. Slices are in
/// the model's coordinate and input orders.
pub trait OneDofModel: ChainModel {
    /// The index of the independent coordinate in `COORDINATES`.
    const INDEPENDENT: usize;
    /// The indices in `INPUTS` of the independent link's joint torque and the other one.
    const TORQUE: usize;
    const OTHER_TORQUE: usize;
    /// The independent angle at full extension, where the lift ends (rad).
    fn end_angle(p: &Self::Params) -> Result<f64, DynamicsError>;
    /// (q, q̇) on the constraint for the independent angle and rate.
    fn consistent_state(
        p: &Self::Params,
        theta: f64,
        omega: f64,
        q: &mut [f64],
        qd: &mut [f64],
    ) -> Result<(), DynamicsError>;
    /// The constrained point's position (m) and velocity (m/s).
    fn endpoint_motion(p: &Self::Params, q: &[f64], qd: &[f64]) -> ([f64; 2], [f64; 2]);
    /// The independent acceleration (rad/s²) and the inputs' power (W) at the independent
    /// angle and rate, with the inputs `inputs(q, q̇, u)` writes for the consistent state:
    /// the simulator's right-hand side, every sine and cosine computed once. Writes the
    /// state into `q`, `qd`, the inputs into `u`.
    #[allow(clippy::too_many_arguments)]
    fn reduced_motion(
        p: &Self::Params,
        theta: f64,
        omega: f64,
        q: &mut [f64],
        qd: &mut [f64],
        u: &mut [f64],
        inputs: &mut InputsAt<'_>,
    ) -> Result<[f64; 2], DynamicsError>;
    /// The independent acceleration (rad/s²) and the inputs' power (W) at the independent
    /// angle and rate for inputs `u` that do not depend on the state (constant torques):
    /// `reduced_motion` without the dependent angle itself (an inverse cosine or sine) where
    /// no equation needs it.
    fn reduced_rates(
        p: &Self::Params,
        theta: f64,
        omega: f64,
        u: &[f64],
    ) -> Result<[f64; 2], DynamicsError>;
    /// The constrained point's acceleration (m/s²) on the constraint for the independent
    /// acceleration `alpha`: the bar's d(velocity)/dt, whose zeros are the velocity's extrema.
    fn endpoint_acceleration(p: &Self::Params, q: &[f64], qd: &[f64], alpha: f64) -> [f64; 2];
    /// The independent acceleration from a consistent state and the inputs (rad/s²).
    fn independent_acceleration(p: &Self::Params, q: &[f64], qd: &[f64], u: &[f64]) -> f64;
    /// The static independent-joint torque when the other is k times it (N·m), holding the
    /// chain still against gravity together with the muscle tensions in `u` (its joint
    /// torques are not read).
    fn static_torque_ratio(p: &Self::Params, q: &[f64], u: &[f64], k: f64) -> f64;
    /// The static other-joint torque when the independent one is zero (N·m), with the muscle
    /// tensions in `u`.
    fn static_other_alone(p: &Self::Params, q: &[f64], u: &[f64]) -> f64;

    /// (q, q̇) on the constraint for the independent angle and rate, as new vectors: the one
    /// helper the analyses use where they need a state of their own.
    fn state_at(
        p: &Self::Params,
        theta: f64,
        omega: f64,
    ) -> Result<(Vec<f64>, Vec<f64>), DynamicsError> {
        let n = Self::COORDINATES.len();
        let (mut q, mut qd) = (vec![0.0; n], vec![0.0; n]);
        Self::consistent_state(p, theta, omega, &mut q, &mut qd)?;
        Ok((q, qd))
    }
}

//! Simulated lifts of a one-degree-of-freedom chain, generic over `OneDofModel`: the reduced
//! equation θ̈ = f(θ, θ̇, u(t, q, q̇)) integrated by DOP853 (the `differential-equations`
//! crate) with error control, and the lift's events located by the Illinois method on the
//! solver's dense output: full extension (the end), the bar stopping (failure) and the bar
//! velocity's extrema (zeros of the bar's acceleration).
//!
//! ```
//! use liftchain::models::two_link_press::Model;
//! use liftchain::params::{BENCH_PRESS, Overrides};
//! use liftchain::simulate::{Options, Outcome, simulate};
//!
//! let (scenario, p) = Overrides::default().apply(&BENCH_PRESS)?;
//! let mg = scenario.bar_half_mass_kg * p.g;
//! // A shoulder torque that fades, an elbow extensor that grows (N·m).
//! let law = |t: f64, _q: &[f64], _qd: &[f64], u: &mut [f64]| {
//!     u[0] = 0.45 * mg * (1.0 - 0.3 * t);
//!     u[1] = -0.1 * mg * (1.0 + t);
//! };
//! let lift = simulate::<Model, _>(&p, scenario.theta1_0_rad, &law, &Options::default())?;
//! assert_eq!(lift.outcome, Outcome::Completed);
//! assert!((lift.end.y_m - 0.59).abs() < 1e-9);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod chain;
mod events;
mod integrate;
mod lift;
mod newton;
mod one_dof;
mod options;
mod radau;

pub use chain::{
    ChainSample, End, EventFunction, Setup, UserEvent, constrained_point, simulate_chain,
    start_on_constraints,
};
pub use lift::{Instant, Lift, Outcome, Sample, SimulationError};
pub use one_dof::simulate;
pub use options::{MAX_SAMPLES, Method, Options};

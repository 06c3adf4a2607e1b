//! liftchain: planar link-chain models whose equations are derived at compile time.
//!
//! Declare a chain with [`model!`]; the macro derives its equations with `liftchain-derive`
//! and emits a module of plain Rust functions and a [`ChainModel`] implementation that the
//! runtime simulates and analyses generically.
//!
//! The rooms: [`model`](mod@model) (the traits, errors and audit row every model provides), [`models`]
//! (the shipped models), [`article`] (the article's numbers, once), [`params`] (scenarios,
//! anthropometry, overrides), [`actuation`]
//! (torque laws), [`simulate`] (ODE lifts with located events), [`analysis`] (work–energy,
//! thresholds, statics, phases, the exact lift), [`numeric`] (shared searches, Chebyshev
//! series), [`sweep`] (populations of lifters), [`paper`] (the article's reproduction),
//! [`plot`] (charts) and [`app`] (a command line for any declared model).

// Generated code names `::liftchain::…`; this makes those paths work inside this crate too.
extern crate self as liftchain;

pub mod actuation;
pub mod analysis;
pub mod app;
pub mod article;
pub mod capacity;
pub mod effort;
pub mod files;
pub mod fit;
pub mod hill;
pub mod model;
pub mod models;
pub mod numeric;
pub mod paper;
pub mod params;
pub mod plot;
pub mod similarity;
pub mod simulate;
pub mod sweep;
pub mod trace;

pub use liftchain_macros::model;
pub use model::{ChainModel, DynamicsError, EquationInfo, InputsAt, OneDofModel, ParamError};
pub use nalgebra;

/// The support code generated models call (`src/model/support.rs`); not part of the API.
#[doc(hidden)]
pub use model::support as __private;

//! liftchain: planar link-chain models whose equations are derived at compile time.
//!
//! Declare a chain with [`model!`]; the macro derives its equations with `liftchain-derive`
//! and emits a module of plain Rust functions and a [`ChainModel`] implementation that the
//! runtime simulates and analyses generically.

// Generated code names `::liftchain::…`; this makes those paths work inside this crate too.
extern crate self as liftchain;

pub mod exact;
mod model;
pub mod models;
pub mod paper;
pub mod parameters;
pub mod phases;
pub mod plot;
pub mod simulate;
pub mod statics;

pub use liftchain_macros::model;
pub use model::{ChainModel, DynamicsError, EquationInfo, InputsAt, OneDofModel, ParamError};
pub use nalgebra;

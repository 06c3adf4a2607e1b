//! Numerical methods the analyses share, written once.

pub mod angle;
pub mod chebyshev;
pub mod linear;
pub mod search;

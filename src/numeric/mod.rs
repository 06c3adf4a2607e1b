//! Numerical methods the analyses share, written once.

pub mod chebyshev;
pub mod search;

//! Numerical methods the analyses share, written once.

pub mod search;

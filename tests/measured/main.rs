//! Measured lifts, one test binary (one link, not six): reading traces, the article's
//! similarity, comparing, fitting, what-if and the load–velocity profile, and the shipped
//! synthetic trace.

mod compare;
mod fit;
mod similarity;
mod synthetic_data;
mod trace;
mod what_if;

//! The press's parameters: the article's scenarios (their grip, start, load and reported bar
//! range, which fixes the link lengths), segment masses, centres of mass and inertias from
//! de Leva's (1996) table for a stated subject, and overrides from flags or a TOML file.
//! Every number and its source is in `docs/parameters.md`.

mod anthropometry;
mod error;
mod overrides;
mod scenario;

pub use anthropometry::{
    FOREARM, HAND, REFERENCE_STATURE_M, SUBJECT, Segment, Subject, UPPER_ARM, segment_params,
};
pub use error::{ParamsError, short};
pub use overrides::{Overrides, Range, check_start, given_into, read_parameter_file};
pub use scenario::{BENCH_PRESS, OVERHEAD_PRESS, Scenario, link_lengths, press_params, scenario};

/// Gravity (m/s²), standard value.
pub const G: f64 = 9.806_65;

//! Why a set of parameters cannot be used: each message names the value and what to give
//! instead.

use std::path::PathBuf;

use thiserror::Error;

use super::Subject;
use crate::model::{DynamicsError, ParamError};

/// A number as a message shows it: as written where it is of a usual size, in exponent form
/// where it is huge or tiny (1e308, not 309 digits).
pub fn short(x: f64) -> String {
    let a = x.abs();
    if a != 0.0 && !(1e-4..1e7).contains(&a) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// A scenario, subject, parameter file or override that gives no usable press.
#[derive(Debug, Error)]
pub enum ParamsError {
    #[error("unknown scenario `{0}`; use `bench-press` or `overhead-press`")]
    UnknownScenario(String),
    #[error("the bar heights {start_m} m and {end_m} m with d = {d_m} m fit no two-link arm")]
    NoArm { start_m: f64, end_m: f64, d_m: f64 },
    #[error(
        "body mass {} kg and stature {} m must both be positive and finite",
        .0.body_mass_kg,
        .0.stature_m
    )]
    Subject(Subject),
    #[error("the bar's half mass {0} kg must be a finite number, not negative")]
    BarMass(f64),
    #[error(
        "m2 = {m2_kg} kg is link 2 with the half bar at the hand, so it cannot be lighter than \
         the half bar's {bar_half_mass_kg} kg: give link 2's mass with the bar in it"
    )]
    LinkTwoLighterThanBar { m2_kg: f64, bar_half_mass_kg: f64 },
    #[error(
        "link lengths l1 = {l1_m} m, l2 = {l2_m} m: l1 must be positive and l2 longer than the \
         wrist-to-grip distance {grip_m:.4} m"
    )]
    Lengths { l1_m: f64, l2_m: f64, grip_m: f64 },
    /// A value the model's own rules reject.
    #[error(transparent)]
    Model(#[from] ParamError),
    /// Missing, not a regular file or too large.
    #[error(transparent)]
    File(#[from] crate::files::ReadError),
    #[error("the parameter file {} is not valid: {source}", .path.display())]
    Invalid {
        path: PathBuf,
        source: toml::de::Error,
    },
    #[error("`{name}` (--{}) = {value}: must be a finite number", .name.replace('_', "-"))]
    NotFinite { name: &'static str, value: f64 },
    #[error(
        "`{name}` (--{}) = {}: {what} must be between {lo} and {hi} {unit}",
        .name.replace('_', "-"),
        short(*.value)
    )]
    OutOfRange {
        name: &'static str,
        value: f64,
        lo: f64,
        hi: f64,
        unit: &'static str,
        what: &'static str,
    },
    #[error("`g_m_s2` = {0}: gravity must be positive")]
    Gravity(f64),
    #[error(
        "`theta1_0_deg` = {start_deg:.3}: {source}; choose a start the track can take, from \
         {lowest_deg:.3}° to below full extension at {end_deg:.3}°"
    )]
    StartOffTrack {
        start_deg: f64,
        lowest_deg: f64,
        end_deg: f64,
        source: DynamicsError,
    },
    #[error(
        "`theta1_0_deg` = {start_deg:.3} is at or past full extension ({end_deg:.3}°); start \
         below it"
    )]
    StartPastEnd { start_deg: f64, end_deg: f64 },
    #[error(
        "`d` = {d_m} m: the hand cannot stay on the track from θ1(0) = {start_deg:.3}° to full \
         extension; with the upper arm horizontal it is {gap_m:.4} m from the elbow, beyond \
         l2 = {l2_m:.4} m; widen the grip or lengthen l2"
    )]
    TrackLost {
        d_m: f64,
        start_deg: f64,
        gap_m: f64,
        l2_m: f64,
    },
    /// The full extension the start is checked against cannot be found.
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
}

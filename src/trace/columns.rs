//! A trace file's columns: which one is time, which the bar's velocity or position, which the
//! repetition, and their units — from the header's names, or as the flags say.

use serde::Serialize;

/// What the value column measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum Quantity {
    Velocity,
    Position,
}

/// A unit of time, velocity or position, with its factor to SI.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, clap::ValueEnum)]
pub enum Unit {
    #[value(name = "s")]
    #[serde(rename = "s")]
    Seconds,
    #[value(name = "ms")]
    #[serde(rename = "ms")]
    Milliseconds,
    #[value(name = "m/s")]
    #[serde(rename = "m/s")]
    MetresPerSecond,
    #[value(name = "cm/s")]
    #[serde(rename = "cm/s")]
    CentimetresPerSecond,
    #[value(name = "mm/s")]
    #[serde(rename = "mm/s")]
    MillimetresPerSecond,
    #[value(name = "m")]
    #[serde(rename = "m")]
    Metres,
    #[value(name = "cm")]
    #[serde(rename = "cm")]
    Centimetres,
    #[value(name = "mm")]
    #[serde(rename = "mm")]
    Millimetres,
}

impl Unit {
    /// The factor to SI (s, m/s, m).
    pub fn to_si(self) -> f64 {
        match self {
            Unit::Seconds | Unit::MetresPerSecond | Unit::Metres => 1.0,
            Unit::Milliseconds | Unit::MillimetresPerSecond | Unit::Millimetres => 1e-3,
            Unit::CentimetresPerSecond | Unit::Centimetres => 1e-2,
        }
    }

    /// The quantity a value unit measures (`None` for a unit of time).
    pub fn quantity(self) -> Option<Quantity> {
        match self {
            Unit::Seconds | Unit::Milliseconds => None,
            Unit::MetresPerSecond | Unit::CentimetresPerSecond | Unit::MillimetresPerSecond => {
                Some(Quantity::Velocity)
            }
            Unit::Metres | Unit::Centimetres | Unit::Millimetres => Some(Quantity::Position),
        }
    }

    /// How the unit is written.
    pub fn name(self) -> &'static str {
        match self {
            Unit::Seconds => "s",
            Unit::Milliseconds => "ms",
            Unit::MetresPerSecond => "m/s",
            Unit::CentimetresPerSecond => "cm/s",
            Unit::MillimetresPerSecond => "mm/s",
            Unit::Metres => "m",
            Unit::Centimetres => "cm",
            Unit::Millimetres => "mm",
        }
    }
}

/// A header name split into its word and its unit: `time (ms)`, `t_ms`, `v [cm/s]`,
/// `velocity_mps`, `Position cm`.
pub fn parse_header(name: &str) -> (String, Option<Unit>) {
    let lower = name.trim().to_lowercase();
    let units: [(&str, Unit); 13] = [
        ("m/s", Unit::MetresPerSecond),
        ("mps", Unit::MetresPerSecond),
        ("cm/s", Unit::CentimetresPerSecond),
        ("cmps", Unit::CentimetresPerSecond),
        ("mm/s", Unit::MillimetresPerSecond),
        ("mmps", Unit::MillimetresPerSecond),
        ("ms", Unit::Milliseconds),
        ("s", Unit::Seconds),
        ("sec", Unit::Seconds),
        ("mm", Unit::Millimetres),
        ("cm", Unit::Centimetres),
        ("m", Unit::Metres),
        ("msec", Unit::Milliseconds),
    ];
    // A unit in brackets, or after the last separator.
    let (word, unit_text) = if let Some(open) = lower.find(['(', '[']) {
        let close = lower[open..]
            .find([')', ']'])
            .map_or(lower.len(), |c| open + c);
        (
            lower[..open].trim().to_string(),
            lower[open + 1..close].trim().to_string(),
        )
    } else if let Some(cut) = lower.rfind(['_', ' ']) {
        (
            lower[..cut].trim().to_string(),
            lower[cut + 1..].trim().to_string(),
        )
    } else {
        (lower.clone(), String::new())
    };
    match units.iter().find(|(u, _)| *u == unit_text) {
        Some((_, unit)) => (word, Some(*unit)),
        None => (lower, None),
    }
}

/// What a header word names.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    Time,
    Value(Quantity),
    Rep,
    /// The bar's load (kg), where a file holds lifts at several.
    Load,
}

/// The role of a header word, if it is one liftchain knows.
pub fn role(word: &str) -> Option<Role> {
    const TIME: &[&str] = &["t", "time", "timestamp", "elapsed"];
    const VELOCITY: &[&str] = &[
        "v",
        "vel",
        "velocity",
        "speed",
        "bar velocity",
        "bar_velocity",
        "vy",
    ];
    const POSITION: &[&str] = &[
        "y",
        "pos",
        "position",
        "height",
        "displacement",
        "bar position",
        "bar_position",
        "bar height",
    ];
    const REP: &[&str] = &["rep", "reps", "repetition", "rep_no", "rep number"];
    const LOAD: &[&str] = &[
        "load",
        "load_kg",
        "load (kg)",
        "bar load",
        "bar_load_kg",
        "mass_kg",
    ];
    let w = word.trim();
    if TIME.contains(&w) {
        Some(Role::Time)
    } else if VELOCITY.contains(&w) {
        Some(Role::Value(Quantity::Velocity))
    } else if POSITION.contains(&w) {
        Some(Role::Value(Quantity::Position))
    } else if REP.contains(&w) {
        Some(Role::Rep)
    } else if LOAD.contains(&w) {
        Some(Role::Load)
    } else {
        None
    }
}

//! The article's scenarios: the grip, the start and the load of each press, the bar range it
//! reports, and the link lengths that range fixes.

use serde::{Deserialize, Serialize};

use super::{ParamsError, Subject, segment_params};
use crate::article;
use crate::models::two_link_press::Params;

/// A scenario of the article: the grip, the start and the load, and the bar heights it
/// reports (which, with d, fix l1 and l2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Scenario {
    /// Horizontal distance from the shoulder to the bar's track (m).
    pub d_m: f64,
    /// The upper arm's angle at the start (rad, from +x, counter-clockwise positive).
    pub theta1_0_rad: f64,
    /// Half the loaded bar's mass, at each hand (kg).
    pub bar_half_mass_kg: f64,
    /// The bar's height at the start and at full extension reported by the article (m),
    /// used to set the link lengths.
    pub reported_start_height_m: f64,
    pub reported_end_height_m: f64,
}

/// A scenario from the article's row, in SI units, with the start angle in radians given
/// exactly: −45° and −60° are −π/4 and −π/3 correctly rounded, which no f64 product of the
/// degrees gives for −60° (the tests hold the two forms together).
const fn from_article(row: &article::ScenarioRow, theta1_0_rad: f64) -> Scenario {
    Scenario {
        d_m: row.d_cm / 100.0,
        theta1_0_rad,
        bar_half_mass_kg: row.bar_half_mass_kg,
        reported_start_height_m: row.start_cm / 100.0,
        reported_end_height_m: row.end_cm / 100.0,
    }
}

/// The bench press: d = 25 cm, θ1(0) = −45°, M = 50 kg, bar from 9 to 59 cm.
pub const BENCH_PRESS: Scenario = from_article(&article::BENCH_PRESS, -std::f64::consts::FRAC_PI_4);

/// The overhead press: d = 10 cm, θ1(0) = −60°, M = 33.3 kg, bar from 4 to 63 cm. Its link
/// lengths are the bench press's: one subject does both lifts.
pub const OVERHEAD_PRESS: Scenario =
    from_article(&article::OVERHEAD_PRESS, -std::f64::consts::FRAC_PI_3);

/// The scenarios by name, as the command line spells them.
pub fn scenario(name: &str) -> Result<Scenario, ParamsError> {
    match name {
        "bench-press" => Ok(BENCH_PRESS),
        "overhead-press" => Ok(OVERHEAD_PRESS),
        other => Err(ParamsError::UnknownScenario(other.into())),
    }
}

/// l1 and l2 from a start height y0 at θ1(0) and the height at full extension, with the
/// track at d: l1 + l2 = √(y_max² + d²), and the start on the track puts the elbow where
/// l2² = (d − l1 cos θ1)² + (y0 − l1 sin θ1)², which is linear in l1 once squared out.
pub fn link_lengths(s: &Scenario) -> Result<(f64, f64), ParamsError> {
    let total = (s.reported_end_height_m.powi(2) + s.d_m.powi(2)).sqrt();
    let (c, sn) = (s.theta1_0_rad.cos(), s.theta1_0_rad.sin());
    let (d, y0) = (s.d_m, s.reported_start_height_m);
    // (total − l1)² = (d − l1 c)² + (y0 − l1 s)²  ⇒  l1 = (total² − d² − y0²) / (2 (total − d c − y0 s)).
    let denominator = 2.0 * (total - d * c - y0 * sn);
    let l1 = (total * total - d * d - y0 * y0) / denominator;
    let l2 = total - l1;
    if !(l1 > 0.0 && l2 > 0.0 && l1.is_finite()) {
        return Err(ParamsError::NoArm {
            start_m: y0,
            end_m: s.reported_end_height_m,
            d_m: d,
        });
    }
    Ok((l1, l2))
}

/// The press's parameters for the bench press's link lengths, a subject and a scenario's
/// grip and load.
pub fn press_params(scenario: &Scenario, subject: &Subject) -> Result<Params, ParamsError> {
    let (l1, l2) = link_lengths(&BENCH_PRESS)?;
    segment_params((l1, l2), scenario, subject)
}

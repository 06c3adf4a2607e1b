//! Values that replace a scenario's, the subject's or the table's, from flags or a TOML file,
//! and the checks that the result is a lift the model can start.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::{BENCH_PRESS, ParamsError, SUBJECT, Scenario, link_lengths, segment_params};
use crate::models::two_link_press::Params;

/// Values that replace a scenario's, the subject's or the table's, from flags or a TOML
/// file whose keys are the flags' names with `_` for `-` (SI units, degrees where named).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize, clap::Args)]
#[serde(deny_unknown_fields)]
pub struct Overrides {
    /// The track's distance from the shoulder (m).
    #[arg(long = "d", allow_hyphen_values = true)]
    pub d: Option<f64>,
    /// The upper arm's start angle (degrees from +x, counter-clockwise positive).
    #[arg(long, allow_hyphen_values = true)]
    pub theta1_0_deg: Option<f64>,
    /// Half the loaded bar's mass, at each hand (kg).
    #[arg(long, allow_hyphen_values = true)]
    pub bar_half_mass_kg: Option<f64>,
    /// The subject's body mass (kg), which scales the segment masses.
    #[arg(long, allow_hyphen_values = true)]
    pub body_mass_kg: Option<f64>,
    /// The subject's stature (m), which scales the hand.
    #[arg(long, allow_hyphen_values = true)]
    pub stature_m: Option<f64>,
    /// Link lengths (m); the table's centres of mass and inertias follow them.
    #[arg(long, allow_hyphen_values = true)]
    pub l1_m: Option<f64>,
    #[arg(long, allow_hyphen_values = true)]
    pub l2_m: Option<f64>,
    /// Link masses (kg), centres of mass from the proximal joints (m) and inertias about the
    /// proximal joints (kg·m²), replacing the table's; link 2's include M.
    #[arg(long, allow_hyphen_values = true)]
    pub m1_kg: Option<f64>,
    #[arg(long, allow_hyphen_values = true)]
    pub m2_kg: Option<f64>,
    #[arg(long, allow_hyphen_values = true)]
    pub lc1_m: Option<f64>,
    #[arg(long, allow_hyphen_values = true)]
    pub lc2_m: Option<f64>,
    #[arg(long, allow_hyphen_values = true)]
    pub i1_kg_m2: Option<f64>,
    #[arg(long, allow_hyphen_values = true)]
    pub i2_kg_m2: Option<f64>,
    /// Gravity (m/s²).
    #[arg(long, allow_hyphen_values = true)]
    pub g_m_s2: Option<f64>,
}

impl Overrides {
    /// Every field by its name, with the physically meaningful range of its value (the unit
    /// and what it is, for the message), in declaration order: the one list `or` and
    /// `apply` walk. The ranges are wide enough for any lifter and bar on Earth-like gravity,
    /// narrow enough that a typo (1e308 kg) is an error rather than a result without meaning.
    fn fields_mut(&mut self) -> [(&'static str, &mut Option<f64>, Range); 14] {
        [
            (
                "d",
                &mut self.d,
                (-1.0, 1.0, "m", "the track's distance from the shoulder"),
            ),
            (
                "theta1_0_deg",
                &mut self.theta1_0_deg,
                (
                    -3600.0,
                    3600.0,
                    "°",
                    "the start angle (within ten turns, then taken modulo 360°)",
                ),
            ),
            (
                "bar_half_mass_kg",
                &mut self.bar_half_mass_kg,
                (0.5, 300.0, "kg", "half the loaded bar"),
            ),
            (
                "body_mass_kg",
                &mut self.body_mass_kg,
                (20.0, 300.0, "kg", "the body mass"),
            ),
            (
                "stature_m",
                &mut self.stature_m,
                (1.0, 2.5, "m", "the stature"),
            ),
            ("l1_m", &mut self.l1_m, LENGTH),
            ("l2_m", &mut self.l2_m, LENGTH),
            ("m1_kg", &mut self.m1_kg, MASS),
            ("m2_kg", &mut self.m2_kg, MASS),
            ("lc1_m", &mut self.lc1_m, COM),
            ("lc2_m", &mut self.lc2_m, COM),
            ("i1_kg_m2", &mut self.i1_kg_m2, INERTIA),
            ("i2_kg_m2", &mut self.i2_kg_m2, INERTIA),
            ("g_m_s2", &mut self.g_m_s2, (1.0, 30.0, "m/s²", "gravity")),
        ]
    }

    /// The range a field's value must lie in (least, greatest, unit, what it is), by the
    /// field's name: the check `apply` makes, for inputs that produce these values.
    pub fn range(name: &str) -> Option<Range> {
        Overrides::default()
            .fields_mut()
            .into_iter()
            .find(|(field, _, _)| *field == name)
            .map(|(_, _, range)| range)
    }

    /// These values with the grip `d` (m) in place of any given: a point of a search over d.
    pub fn with_d(self, d: f64) -> Overrides {
        Overrides { d: Some(d), ..self }
    }

    /// These values where given, else `other`'s.
    pub fn or(mut self, mut other: Overrides) -> Overrides {
        for ((_, mine, _), (_, theirs, _)) in self.fields_mut().into_iter().zip(other.fields_mut())
        {
            if mine.is_none() {
                *mine = *theirs;
            }
        }
        self
    }

    /// Reads a TOML parameter file; unknown keys are errors, so a misspelt name is not lost.
    pub fn from_toml_file(path: &Path) -> Result<Overrides, ParamsError> {
        let text = read_parameter_file(path)?;
        toml::from_str(&text).map_err(|source| ParamsError::Invalid {
            path: path.to_owned(),
            source,
        })
    }

    /// The scenario and the model's parameters with these values applied, checked: finite
    /// values, physical parameters, a start on the track short of full extension.
    pub fn apply(&self, base: &Scenario) -> Result<(Scenario, Params), ParamsError> {
        let mut given = *self;
        for (name, v, (lo, hi, unit, what)) in given.fields_mut() {
            if let Some(x) = *v {
                if !x.is_finite() {
                    return Err(ParamsError::NotFinite { name, value: x });
                }
                if !(lo..=hi).contains(&x) {
                    return Err(ParamsError::OutOfRange {
                        name,
                        value: x,
                        lo,
                        hi,
                        unit,
                        what,
                    });
                }
            }
        }
        let mut s = *base;
        let mut subject = SUBJECT;
        if let Some(d) = self.d {
            s.d_m = d;
        }
        if let Some(a) = self.theta1_0_deg {
            // An angle and that angle plus turns are one posture: (−180°, 180°].
            let turned = a - 360.0 * ((a + 180.0) / 360.0).ceil() + 360.0;
            s.theta1_0_rad = if turned == -180.0 { 180.0f64 } else { turned }.to_radians();
        }
        if let Some(m) = self.bar_half_mass_kg {
            s.bar_half_mass_kg = m;
        }
        if let Some(m) = self.body_mass_kg {
            subject.body_mass_kg = m;
        }
        if let Some(h) = self.stature_m {
            subject.stature_m = h;
        }
        let (l1, l2) = link_lengths(&BENCH_PRESS)?;
        let mut p = segment_params(
            (self.l1_m.unwrap_or(l1), self.l2_m.unwrap_or(l2)),
            &s,
            &subject,
        )?;
        given_into([
            (&mut p.m1, self.m1_kg),
            (&mut p.m2, self.m2_kg),
            (&mut p.lc1, self.lc1_m),
            (&mut p.lc2, self.lc2_m),
            (&mut p.i1, self.i1_kg_m2),
            (&mut p.i2, self.i2_kg_m2),
            (&mut p.g, self.g_m_s2),
        ]);
        p.validate()?;
        if p.m2 < s.bar_half_mass_kg {
            return Err(ParamsError::LinkTwoLighterThanBar {
                m2_kg: p.m2,
                bar_half_mass_kg: s.bar_half_mass_kg,
            });
        }
        if p.g.is_nan() || p.g <= 0.0 {
            return Err(ParamsError::Gravity(p.g));
        }
        check_start(&p, s.theta1_0_rad)?;
        Ok((s, p))
    }
}

/// Each given value into its slot, the others left as they are; whether any was given.
pub fn given_into<'a>(slots: impl IntoIterator<Item = (&'a mut f64, Option<f64>)>) -> bool {
    let mut any = false;
    for (slot, given) in slots {
        if let Some(x) = given {
            *slot = x;
            any = true;
        }
    }
    any
}

/// A value's range: its least and greatest value, its unit and what it is.
pub type Range = (f64, f64, &'static str, &'static str);

const LENGTH: Range = (0.05, 1.0, "m", "a link length");
const MASS: Range = (0.01, 500.0, "kg", "a link mass (link 2's includes the bar)");
const COM: Range = (0.0, 1.0, "m", "a centre of mass from its proximal joint");
const INERTIA: Range = (0.0, 500.0, "kg·m²", "an inertia about the proximal joint");

/// A parameter file's text (`files::read_input`: a regular file of at most 1 MiB).
pub fn read_parameter_file(path: &Path) -> Result<String, ParamsError> {
    Ok(crate::files::read_input(path, "the parameter file")?)
}

/// The start must be on the track and short of full extension.
pub fn check_start(p: &Params, theta1_0: f64) -> Result<(), ParamsError> {
    use crate::models::two_link_press as press;
    let end = press::end_angle(p)?;
    press::dependent_angle(p, theta1_0).map_err(|source| ParamsError::StartOffTrack {
        start_deg: theta1_0.to_degrees(),
        lowest_deg: lowest_start(p).to_degrees(),
        end_deg: end.to_degrees(),
        source,
    })?;
    if theta1_0 >= end {
        return Err(ParamsError::StartPastEnd {
            start_deg: theta1_0.to_degrees(),
            end_deg: end.to_degrees(),
        });
    }
    // On the way up the elbow must reach the track too: |d − l1 cos θ1| ≤ l2 is hardest
    // where cos θ1 is largest, at θ1 = 0 when the lift passes it (upper arm horizontal).
    if theta1_0 < 0.0 && 0.0 < end && press::dependent_angle(p, 0.0).is_err() {
        return Err(ParamsError::TrackLost {
            d_m: p.d,
            start_deg: theta1_0.to_degrees(),
            gap_m: (p.l1 - p.d).abs(),
            l2_m: p.l2,
        });
    }
    Ok(())
}

/// The lowest start (rad) from which the hand stays on the track up to full extension: the
/// elbow reaches the track where |d − l1 cos θ1| ≤ l2, for |θ1| between acos((d + l2)/l1)
/// and acos((d − l2)/l1); the start lies in the part of that range that holds full
/// extension (in [0, π]: the positive part wherever the range has two).
fn lowest_start(p: &Params) -> f64 {
    let nearest = ((p.d + p.l2) / p.l1).clamp(-1.0, 1.0).acos();
    let farthest = ((p.d - p.l2) / p.l1).clamp(-1.0, 1.0).acos();
    if nearest > 0.0 { nearest } else { -farthest }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::two_link_press as press;
    use crate::params::*;

    #[test]
    fn the_scenarios_start_at_the_article_s_angles() {
        for (s, row) in [
            (BENCH_PRESS, crate::article::BENCH_PRESS),
            (OVERHEAD_PRESS, crate::article::OVERHEAD_PRESS),
        ] {
            // The exact radians are the article's degrees.
            assert!((s.theta1_0_rad.to_degrees() - row.theta1_0_deg).abs() < 1e-12);
        }
    }

    #[test]
    fn the_link_lengths_reproduce_the_bench_press_range() {
        let (l1, l2) = link_lengths(&BENCH_PRESS).unwrap();
        let p = press_params(&BENCH_PRESS, &SUBJECT).unwrap();
        assert_eq!((p.l1, p.l2), (l1, l2));
        let start = press::endpoint(&p, BENCH_PRESS.theta1_0_rad).unwrap();
        assert!((start.x - 0.25).abs() < 1e-12);
        assert!((start.y - 0.09).abs() < 1e-12, "{}", start.y);
        assert!((press::end_height(&p).unwrap() - 0.59).abs() < 1e-12);
    }

    #[test]
    fn the_overhead_range_follows_from_the_same_arm_within_the_articles_rounding() {
        let p = press_params(&OVERHEAD_PRESS, &SUBJECT).unwrap();
        let start = press::endpoint(&p, OVERHEAD_PRESS.theta1_0_rad).unwrap().y;
        let end = press::end_height(&p).unwrap();
        // The article prints whole centimetres.
        assert!((start - 0.04).abs() < 0.01, "{start}");
        assert!((end - 0.63).abs() < 0.005, "{end}");
    }

    #[test]
    fn a_given_m2_holds_at_least_the_half_bar() {
        let with = |m2: f64, bar: f64| {
            Overrides {
                m2_kg: Some(m2),
                bar_half_mass_kg: Some(bar),
                i2_kg_m2: Some(50.0),
                ..Overrides::default()
            }
            .apply(&BENCH_PRESS)
        };
        // Link 2 of the half bar alone, and the lightest bar with a light forearm, are link 2s.
        assert!(with(40.0, 40.0).is_ok());
        assert!(with(2.0, 0.5).is_ok());
        let e = with(39.9, 40.0).unwrap_err();
        assert!(
            matches!(e, ParamsError::LinkTwoLighterThanBar { m2_kg, bar_half_mass_kg }
                if m2_kg == 39.9 && bar_half_mass_kg == 40.0),
            "{e}"
        );
    }

    #[test]
    fn link_two_carries_half_the_bar_at_the_hand() {
        let p = press_params(&BENCH_PRESS, &SUBJECT).unwrap();
        let body = UPPER_ARM.mass_fraction * 80.0;
        assert!((p.m1 - body).abs() < 1e-12);
        assert!((p.m2 - (0.0162 + 0.0061) * 80.0 - 50.0).abs() < 1e-12);
        // The centre of mass sits just inside the hand, the inertia is dominated by M l2².
        assert!(p.lc2 < p.l2 && p.lc2 > 0.95 * p.l2, "{}", p.lc2);
        assert!(p.i2 > 50.0 * p.l2 * p.l2 && p.i2 < 1.05 * p.m2 * p.l2 * p.l2);
    }

    #[test]
    fn a_start_off_the_track_is_told_the_range_of_starts_on_it() {
        // Grips behind the shoulder and far out: the default start is off the track on the
        // low side, and the range named is where the hand reaches it, up to full extension.
        for d in [-0.25, 0.6, 0.64] {
            let e = Overrides {
                d: Some(d),
                ..Overrides::default()
            }
            .apply(&BENCH_PRESS)
            .unwrap_err();
            let ParamsError::StartOffTrack {
                start_deg,
                lowest_deg,
                end_deg,
                ..
            } = e
            else {
                panic!("d = {d}: {e}");
            };
            assert!(
                start_deg < lowest_deg && lowest_deg < end_deg,
                "d = {d}: {e}"
            );
            let p = Params {
                d,
                ..press_params(&BENCH_PRESS, &SUBJECT).unwrap()
            };
            let on = |deg: f64| press::dependent_angle(&p, deg.to_radians()).is_ok();
            assert!(on(lowest_deg + 1e-6) && on(end_deg - 1e-6), "d = {d}: {e}");
            assert!(!on(lowest_deg - 1e-3), "d = {d}: {e}");
            assert!(
                e.to_string().contains(&format!("from {lowest_deg:.3}°")),
                "{e}"
            );
        }
    }

    #[test]
    fn bad_subjects_and_scenarios_are_errors() {
        assert!(
            press_params(
                &BENCH_PRESS,
                &Subject {
                    body_mass_kg: -1.0,
                    stature_m: 1.8
                }
            )
            .is_err()
        );
        let far = Scenario {
            d_m: 0.9,
            ..BENCH_PRESS
        };
        let e = press_params(&far, &SUBJECT).unwrap_err();
        assert!(e.to_string().contains("`d`"), "{e}");
        // A track the elbow cannot follow past the horizontal upper arm (l1 > l2 here).
        let narrow = Overrides {
            d: Some(0.0),
            ..Overrides::default()
        };
        let e = narrow.apply(&BENCH_PRESS).unwrap_err();
        assert!(e.to_string().contains("cannot stay on the track"), "{e}");
        let start = Overrides {
            d: Some(0.0),
            theta1_0_deg: Some(10.0),
            ..Overrides::default()
        };
        assert!(start.apply(&BENCH_PRESS).is_ok());
        assert!(
            scenario("deadlift")
                .unwrap_err()
                .to_string()
                .contains("bench-press")
        );
    }
}

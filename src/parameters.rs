//! The article's scenarios and the press's parameters: link lengths from the bar ranges the
//! article reports (its inputs), segment masses, centres of mass and inertias from de Leva's
//! (1996) adjusted Zatsiorsky–Seluyanov table for a stated subject, with half the bar (M)
//! added to link 2 as the model defines. Every number and its source is in `docs/parameters.md`.

use serde::{Deserialize, Serialize};

use crate::models::two_link_press::Params;

/// Gravity (m/s²), standard value.
pub const G: f64 = 9.806_65;

/// One body segment in de Leva (1996), Table 4, males: mass as a fraction of body mass,
/// centre of mass and radius of gyration (sagittal axis) as fractions of segment length
/// from the proximal endpoint, and the mean segment length of the sample (stature 1.741 m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    pub mass_fraction: f64,
    pub com_fraction: f64,
    pub gyration_fraction: f64,
    pub mean_length_m: f64,
}

/// Reference: P. de Leva, "Adjustments to Zatsiorsky–Seluyanov's segment inertia parameters",
/// J. Biomech. 29(9):1223–1230, 1996, Table 4 (males). Upper arm: shoulder → elbow joint
/// centres; forearm: elbow → wrist; hand: wrist → 3rd metacarpale.
pub const UPPER_ARM: Segment = Segment {
    mass_fraction: 0.0271,
    com_fraction: 0.5772,
    gyration_fraction: 0.285,
    mean_length_m: 0.2817,
};
pub const FOREARM: Segment = Segment {
    mass_fraction: 0.0162,
    com_fraction: 0.4574,
    gyration_fraction: 0.276,
    mean_length_m: 0.2689,
};
pub const HAND: Segment = Segment {
    mass_fraction: 0.0061,
    com_fraction: 0.7900,
    gyration_fraction: 0.628,
    mean_length_m: 0.0862,
};
/// The stature of de Leva's male sample (m), which his mean segment lengths belong to.
pub const REFERENCE_STATURE_M: f64 = 1.741;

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

/// The stated subject whose segment masses and inertias the table gives.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Subject {
    pub body_mass_kg: f64,
    pub stature_m: f64,
}

/// An 80 kg, 1.80 m adult male: a trained recreational lifter (an assumption of this
/// project, stated in `docs/parameters.md`; the article does not print its subject).
pub const SUBJECT: Subject = Subject {
    body_mass_kg: 80.0,
    stature_m: 1.80,
};

/// The bench press: d = 25 cm, θ1(0) = −45°, M = 50 kg, bar from 9 to 59 cm.
pub const BENCH_PRESS: Scenario = Scenario {
    d_m: 0.25,
    theta1_0_rad: -std::f64::consts::FRAC_PI_4,
    bar_half_mass_kg: 50.0,
    reported_start_height_m: 0.09,
    reported_end_height_m: 0.59,
};

/// The overhead press: d = 10 cm, θ1(0) = −60°, M = 33.3 kg, bar from 4 to 63 cm. Its link
/// lengths are the bench press's: one subject does both lifts.
pub const OVERHEAD_PRESS: Scenario = Scenario {
    d_m: 0.10,
    theta1_0_rad: -std::f64::consts::FRAC_PI_3,
    bar_half_mass_kg: 33.3,
    reported_start_height_m: 0.04,
    reported_end_height_m: 0.63,
};

/// The scenarios by name, as the command line spells them.
pub fn scenario(name: &str) -> Result<Scenario, String> {
    match name {
        "bench-press" => Ok(BENCH_PRESS),
        "overhead-press" => Ok(OVERHEAD_PRESS),
        other => Err(format!(
            "unknown scenario `{other}`; use `bench-press` or `overhead-press`"
        )),
    }
}

/// l1 and l2 from a start height y0 at θ1(0) and the height at full extension, with the
/// track at d: l1 + l2 = √(y_max² + d²), and the start on the track puts the elbow where
/// l2² = (d − l1 cos θ1)² + (y0 − l1 sin θ1)², which is linear in l1 once squared out.
pub fn link_lengths(s: &Scenario) -> Result<(f64, f64), String> {
    let total = (s.reported_end_height_m.powi(2) + s.d_m.powi(2)).sqrt();
    let (c, sn) = (s.theta1_0_rad.cos(), s.theta1_0_rad.sin());
    let (d, y0) = (s.d_m, s.reported_start_height_m);
    // (total − l1)² = (d − l1 c)² + (y0 − l1 s)²  ⇒  l1 = (total² − d² − y0²) / (2 (total − d c − y0 s)).
    let denominator = 2.0 * (total - d * c - y0 * sn);
    let l1 = (total * total - d * d - y0 * y0) / denominator;
    let l2 = total - l1;
    if !(l1 > 0.0 && l2 > 0.0 && l1.is_finite()) {
        return Err(format!(
            "the bar heights {y0} m and {} m with d = {d} m fit no two-link arm",
            s.reported_end_height_m
        ));
    }
    Ok((l1, l2))
}

/// The press's parameters for the bench press's link lengths, a subject and a scenario's
/// grip and load.
pub fn press_params(scenario: &Scenario, subject: &Subject) -> Result<Params, String> {
    let (l1, l2) = link_lengths(&BENCH_PRESS)?;
    segment_params((l1, l2), scenario, subject)
}

/// The press's parameters for given link lengths (m): segment masses, centres of mass and
/// inertias from the table, scaled to the subject. Link 2 is forearm + hand + M, the bar at
/// the hand's centre of mass (the grip in the palm), so the forearm is l2 less the
/// wrist-to-hand-centre distance.
pub fn segment_params(
    (l1, l2): (f64, f64),
    scenario: &Scenario,
    subject: &Subject,
) -> Result<Params, String> {
    let positive = |x: f64| x > 0.0 && x.is_finite();
    if !(positive(subject.body_mass_kg) && positive(subject.stature_m)) {
        return Err(format!(
            "body mass {} kg and stature {} m must both be positive and finite",
            subject.body_mass_kg, subject.stature_m
        ));
    }
    if !(scenario.bar_half_mass_kg >= 0.0 && scenario.bar_half_mass_kg.is_finite()) {
        return Err(format!(
            "the bar's half mass {} kg must be a finite number, not negative",
            scenario.bar_half_mass_kg
        ));
    }
    let scale = subject.stature_m / REFERENCE_STATURE_M;
    let hand_length = HAND.mean_length_m * scale;
    let grip = HAND.com_fraction * hand_length;
    let forearm_length = l2 - grip;
    if !(l1 > 0.0 && forearm_length > 0.0) {
        return Err(format!(
            "link lengths l1 = {l1} m, l2 = {l2} m: l1 must be positive and l2 longer than the \
             wrist-to-grip distance {grip:.4} m"
        ));
    }
    let mass = |s: &Segment| s.mass_fraction * subject.body_mass_kg;
    let (m_upper, m_fore, m_hand, m_bar) = (
        mass(&UPPER_ARM),
        mass(&FOREARM),
        mass(&HAND),
        scenario.bar_half_mass_kg,
    );
    let lc1 = UPPER_ARM.com_fraction * l1;
    let i1 = m_upper * (UPPER_ARM.gyration_fraction * l1).powi(2) + m_upper * lc1 * lc1;
    let fore_com = FOREARM.com_fraction * forearm_length;
    let m2 = m_fore + m_hand + m_bar;
    let lc2 = (m_fore * fore_com + (m_hand + m_bar) * l2) / m2;
    let i2 = m_fore * ((FOREARM.gyration_fraction * forearm_length).powi(2) + fore_com * fore_com)
        + m_hand * ((HAND.gyration_fraction * hand_length).powi(2) + l2 * l2)
        + m_bar * l2 * l2;
    let p = Params {
        g: G,
        m1: m_upper,
        l1,
        lc1,
        i1,
        m2,
        l2,
        lc2,
        i2,
        d: scenario.d_m,
    };
    p.validate().map_err(|e| e.to_string())?;
    Ok(p)
}

/// Values that replace a scenario's, the subject's or the table's, from flags or a TOML
/// file whose keys are the flags' names with `_` for `-` (SI units, degrees where named).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize, clap::Args)]
#[serde(deny_unknown_fields)]
pub struct Overrides {
    /// The track's distance from the shoulder (m).
    #[arg(long = "d", allow_negative_numbers = true)]
    pub d: Option<f64>,
    /// The upper arm's start angle (degrees from +x, counter-clockwise positive).
    #[arg(long, allow_negative_numbers = true)]
    pub theta1_0_deg: Option<f64>,
    /// Half the loaded bar's mass, at each hand (kg).
    #[arg(long, allow_negative_numbers = true)]
    pub bar_half_mass_kg: Option<f64>,
    /// The subject's body mass (kg), which scales the segment masses.
    #[arg(long, allow_negative_numbers = true)]
    pub body_mass_kg: Option<f64>,
    /// The subject's stature (m), which scales the hand.
    #[arg(long, allow_negative_numbers = true)]
    pub stature_m: Option<f64>,
    /// Link lengths (m); the table's centres of mass and inertias follow them.
    #[arg(long, allow_negative_numbers = true)]
    pub l1_m: Option<f64>,
    #[arg(long, allow_negative_numbers = true)]
    pub l2_m: Option<f64>,
    /// Link masses (kg), centres of mass from the proximal joints (m) and inertias about the
    /// proximal joints (kg·m²), replacing the table's; link 2's include M.
    #[arg(long, allow_negative_numbers = true)]
    pub m1_kg: Option<f64>,
    #[arg(long, allow_negative_numbers = true)]
    pub m2_kg: Option<f64>,
    #[arg(long, allow_negative_numbers = true)]
    pub lc1_m: Option<f64>,
    #[arg(long, allow_negative_numbers = true)]
    pub lc2_m: Option<f64>,
    #[arg(long, allow_negative_numbers = true)]
    pub i1_kg_m2: Option<f64>,
    #[arg(long, allow_negative_numbers = true)]
    pub i2_kg_m2: Option<f64>,
    /// Gravity (m/s²).
    #[arg(long, allow_negative_numbers = true)]
    pub g_m_s2: Option<f64>,
}

impl Overrides {
    /// Every field by its name, in declaration order: the one list `or` and `apply` walk.
    fn fields_mut(&mut self) -> [(&'static str, &mut Option<f64>); 14] {
        [
            ("d", &mut self.d),
            ("theta1_0_deg", &mut self.theta1_0_deg),
            ("bar_half_mass_kg", &mut self.bar_half_mass_kg),
            ("body_mass_kg", &mut self.body_mass_kg),
            ("stature_m", &mut self.stature_m),
            ("l1_m", &mut self.l1_m),
            ("l2_m", &mut self.l2_m),
            ("m1_kg", &mut self.m1_kg),
            ("m2_kg", &mut self.m2_kg),
            ("lc1_m", &mut self.lc1_m),
            ("lc2_m", &mut self.lc2_m),
            ("i1_kg_m2", &mut self.i1_kg_m2),
            ("i2_kg_m2", &mut self.i2_kg_m2),
            ("g_m_s2", &mut self.g_m_s2),
        ]
    }

    /// These values where given, else `other`'s.
    pub fn or(mut self, mut other: Overrides) -> Overrides {
        for ((_, mine), (_, theirs)) in self.fields_mut().into_iter().zip(other.fields_mut()) {
            if mine.is_none() {
                *mine = *theirs;
            }
        }
        self
    }

    /// Reads a TOML parameter file; unknown keys are errors, so a misspelt name is not lost.
    pub fn from_toml_file(path: &std::path::Path) -> Result<Overrides, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read the parameter file {}: {e}", path.display()))?;
        toml::from_str(&text)
            .map_err(|e| format!("the parameter file {} is not valid: {e}", path.display()))
    }

    /// The scenario and the model's parameters with these values applied, checked: finite
    /// values, physical parameters, a start on the track short of full extension.
    pub fn apply(&self, base: &Scenario) -> Result<(Scenario, Params), String> {
        let mut given = *self;
        for (name, v) in given.fields_mut() {
            if let Some(x) = *v
                && !x.is_finite()
            {
                return Err(format!(
                    "`{name}` (--{}) = {x}: must be a finite number",
                    name.replace('_', "-")
                ));
            }
        }
        let mut s = *base;
        let mut subject = SUBJECT;
        if let Some(d) = self.d {
            s.d_m = d;
        }
        if let Some(a) = self.theta1_0_deg {
            s.theta1_0_rad = a.to_radians();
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
        for (slot, v) in [
            (&mut p.m1, self.m1_kg),
            (&mut p.m2, self.m2_kg),
            (&mut p.lc1, self.lc1_m),
            (&mut p.lc2, self.lc2_m),
            (&mut p.i1, self.i1_kg_m2),
            (&mut p.i2, self.i2_kg_m2),
            (&mut p.g, self.g_m_s2),
        ] {
            if let Some(x) = v {
                *slot = x;
            }
        }
        p.validate().map_err(|e| e.to_string())?;
        if p.g.is_nan() || p.g <= 0.0 {
            return Err(format!("`g_m_s2` = {}: gravity must be positive", p.g));
        }
        check_start(&p, s.theta1_0_rad)?;
        Ok((s, p))
    }
}

/// The start must be on the track and short of full extension.
pub fn check_start(p: &Params, theta1_0: f64) -> Result<(), String> {
    use crate::models::two_link_press as press;
    let end = press::end_angle(p).map_err(|e| e.to_string())?;
    press::dependent_angle(p, theta1_0).map_err(|e| {
        format!(
            "`theta1_0_deg` = {:.3}: {e}; choose a start the track can take (below {:.3}°)",
            theta1_0.to_degrees(),
            end.to_degrees()
        )
    })?;
    if theta1_0 >= end {
        return Err(format!(
            "`theta1_0_deg` = {:.3} is at or past full extension ({:.3}°); start below it",
            theta1_0.to_degrees(),
            end.to_degrees()
        ));
    }
    // On the way up the elbow must reach the track too: |d − l1 cos θ1| ≤ l2 is hardest
    // where cos θ1 is largest, at θ1 = 0 when the lift passes it (upper arm horizontal).
    if theta1_0 < 0.0 && 0.0 < end && press::dependent_angle(p, 0.0).is_err() {
        return Err(format!(
            "`d` = {} m: the hand cannot stay on the track from θ1(0) = {:.3}° to full \
             extension; with the upper arm horizontal it is {:.4} m from the elbow, beyond \
             l2 = {:.4} m; widen the grip or lengthen l2",
            p.d,
            theta1_0.to_degrees(),
            (p.l1 - p.d).abs(),
            p.l2
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::two_link_press as press;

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
        assert!(e.contains("`d`"), "{e}");
        // A track the elbow cannot follow past the horizontal upper arm (l1 > l2 here).
        let narrow = Overrides {
            d: Some(0.0),
            ..Overrides::default()
        };
        let e = narrow.apply(&BENCH_PRESS).unwrap_err();
        assert!(e.contains("cannot stay on the track"), "{e}");
        let start = Overrides {
            d: Some(0.0),
            theta1_0_deg: Some(10.0),
            ..Overrides::default()
        };
        assert!(start.apply(&BENCH_PRESS).is_ok());
        assert!(scenario("deadlift").unwrap_err().contains("bench-press"));
    }
}

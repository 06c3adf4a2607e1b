//! Populations of lifters and their lifts or thresholds, row by row: a population is every
//! combination of its grid dimensions, each drawn `draws` times over its random ones; lifter
//! i depends on i and the seed alone (its random values from the ChaCha8 stream i of the
//! seed), so that any thread count, and any split into shards, gives the same rows.
//!
//! A lifter is the project's subject scaled: body mass as given, link lengths and the hand
//! in proportion to stature (the article's links belong to the 1.80 m subject), the
//! scenario's start posture, and the given grip and load; it presses with constant torques
//! (τ1 and the ratio τ2/τ1) or at its joints' capacity scaled by its strength factors.

mod rows;
mod run;
mod spec;
mod summary;

pub use rows::{ABOVE_THRESHOLD, Quantity, Row, What};
pub use run::{Interrupted, Shard, run};
pub use spec::Dimension;

use crate::actuation::{Activation, TORQUE_RATIO};
use crate::capacity::Press;
use crate::effort::STRENGTH;
use crate::params::Range;
pub use summary::Summary;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use thiserror::Error;

use crate::params::{BENCH_PRESS, Overrides, ParamsError, SUBJECT, Scenario, link_lengths};

/// Why a sweep cannot start.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SweepError {
    #[error("--{} (`{name}` in a config file): {why}", name.replace('_', "-"))]
    Dimension { name: &'static str, why: String },
    #[error("--shard {0}: give K/N with 1 ≤ K ≤ N, such as 3/8")]
    Shard(String),
    #[error("the population has {0} lifters, more than the 2^48 a sweep may have")]
    TooLarge(u128),
    #[error("{0}")]
    Missing(&'static str),
}

/// The torque ratio's admissible values (τ2 = k τ1).
pub const RATIO: Range = (TORQUE_RATIO.0, TORQUE_RATIO.1, "", "the torque ratio τ2/τ1");
/// τ1's admissible values (N·m): positive, and far above any lifter's shoulder at 5 kN·m.
pub const TORQUE: Range = (0.0, 5000.0, "N·m", "the shoulder torque τ1");

/// A dimension a population varies, by which its summary bins; serialised as its name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dim {
    BodyMass,
    Stature,
    Grip,
    Ratio,
    Load,
    Tau1,
    ShoulderStrength,
    ElbowStrength,
}

impl serde::Serialize for Dim {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

impl Dim {
    /// Its name in a config file (and, with dashes, its flag).
    pub fn name(self) -> &'static str {
        self.names().0
    }

    /// The figures' axis label, with its unit.
    pub fn label(self) -> &'static str {
        self.names().1
    }

    /// Its word in the figures' file names (`failure-threshold-by-grip`).
    pub fn slug(self) -> &'static str {
        self.names().2
    }

    fn names(self) -> (&'static str, &'static str, &'static str) {
        match self {
            Dim::BodyMass => ("body_mass_kg", "body mass (kg)", "body-mass"),
            Dim::Stature => ("stature_m", "stature (m)", "stature"),
            Dim::Grip => ("d", "grip d (m)", "grip"),
            Dim::Ratio => ("tau2_ratio", "torque ratio τ2/τ1", "ratio"),
            Dim::Load => ("bar_half_mass_kg", "half bar (kg)", "load"),
            Dim::Tau1 => ("tau1_nm", "τ1 (N·m)", "tau1"),
            Dim::ShoulderStrength => (
                "shoulder_strength",
                "shoulder strength factor",
                "shoulder-strength",
            ),
            Dim::ElbowStrength => ("elbow_strength", "elbow strength factor", "elbow-strength"),
        }
    }
}

/// How the lifters press.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Law {
    /// Constant joint torques: τ1 (for lifts) and τ2 = k τ1.
    Torques,
    /// Each joint at its torque capacity (`LawKind::Capacity`: angle, angular velocity and
    /// this activation), scaled by the lifter's shoulder and elbow strength factors.
    Capacity(Activation),
}

/// A population of lifters.
#[derive(Debug, Clone, PartialEq)]
pub struct Population {
    /// The scenario whose start posture the lifters share, and its press (whose joint
    /// angles the capacity laws map).
    pub scenario: Scenario,
    pub press: Press,
    pub law: Law,
    pub body_mass_kg: Dimension,
    pub stature_m: Dimension,
    /// The grip: the track's distance from the shoulder (m).
    pub d_m: Dimension,
    /// τ2 = k τ1 (constant torques).
    pub tau2_ratio: Dimension,
    pub bar_half_mass_kg: Dimension,
    /// τ1 (N·m), for lifts with constant torques; thresholds have none.
    pub tau1_nm: Option<Dimension>,
    /// The strength factors of the capacity law (shoulder, elbow).
    pub shoulder_strength: Dimension,
    pub elbow_strength: Dimension,
    /// Lifters per combination of the grid dimensions.
    pub draws: u64,
    pub seed: u64,
}

/// The most lifters a population may have.
const MOST: u128 = 1 << 48;

/// One lifter of a population: its index and values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lifter {
    pub index: u64,
    pub body_mass_kg: f64,
    pub stature_m: f64,
    pub d_m: f64,
    pub tau2_ratio: f64,
    pub bar_half_mass_kg: f64,
    pub tau1_nm: Option<f64>,
    /// The capacity law's strength factors (shoulder, elbow).
    pub strength: Option<[f64; 2]>,
}

impl Population {
    /// The dimensions in the order the index runs through them (the last fastest), with
    /// their admissible values.
    fn dimensions(&self) -> Vec<(Dim, Dimension, Range)> {
        let bounds = |d: Dim| Overrides::range(d.name()).expect("a field of Overrides");
        let mut d = vec![
            (Dim::BodyMass, self.body_mass_kg, bounds(Dim::BodyMass)),
            (Dim::Stature, self.stature_m, bounds(Dim::Stature)),
            (Dim::Grip, self.d_m, bounds(Dim::Grip)),
            (Dim::Ratio, self.tau2_ratio, RATIO),
            (Dim::Load, self.bar_half_mass_kg, bounds(Dim::Load)),
        ];
        if let Some(t) = self.tau1_nm {
            d.push((Dim::Tau1, t, TORQUE));
        }
        if let Law::Capacity(_) = self.law {
            let strength = (STRENGTH.0, STRENGTH.1, "", "a strength factor");
            d.push((Dim::ShoulderStrength, self.shoulder_strength, strength));
            d.push((Dim::ElbowStrength, self.elbow_strength, strength));
        }
        d
    }

    /// Every dimension checked, and the size within bounds: the number of lifters.
    pub fn check(&self) -> Result<u64, SweepError> {
        if let Law::Capacity(a) = self.law {
            a.check().map_err(|why| SweepError::Dimension {
                name: "activation",
                why,
            })?;
        }
        let mut size = u128::from(self.draws);
        if self.draws == 0 {
            return Err(SweepError::Dimension {
                name: "draws",
                why: "0 lifters per combination: give at least 1".into(),
            });
        }
        for (dim, d, bounds) in self.dimensions() {
            d.check(dim.name(), bounds)?;
            size = size.saturating_mul(d.count() as u128);
        }
        if size > MOST {
            return Err(SweepError::TooLarge(size));
        }
        Ok(size as u64)
    }

    /// Whether any dimension is drawn (then the seed matters).
    pub fn is_random(&self) -> bool {
        self.dimensions().iter().any(|(_, d, _)| d.is_random())
    }

    /// Lifter `index`: its grid point from the index in mixed radix (the draw fastest), its
    /// random values from the seed's stream `index`.
    pub fn lifter(&self, index: u64) -> Lifter {
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        rng.set_stream(index);
        let dimensions = self.dimensions();
        let mut rest = index / self.draws;
        let mut grid = vec![0; dimensions.len()];
        for (slot, (_, d, _)) in grid.iter_mut().zip(&dimensions).rev() {
            let n = d.count() as u64;
            *slot = (rest % n) as usize;
            rest /= n;
        }
        let values: Vec<(Dim, f64)> = dimensions
            .iter()
            .zip(&grid)
            .map(|((dim, d, _), &i)| (*dim, d.value(i, &mut rng)))
            .collect();
        let of = |dim: Dim| values.iter().find(|(d, _)| *d == dim).map(|(_, v)| *v);
        let given = |dim: Dim| of(dim).expect("a dimension of every population");
        Lifter {
            index,
            body_mass_kg: given(Dim::BodyMass),
            stature_m: given(Dim::Stature),
            d_m: given(Dim::Grip),
            tau2_ratio: given(Dim::Ratio),
            bar_half_mass_kg: given(Dim::Load),
            tau1_nm: of(Dim::Tau1),
            strength: of(Dim::ShoulderStrength)
                .zip(of(Dim::ElbowStrength))
                .map(|(s, e)| [s, e]),
        }
    }
}

impl Population {
    /// Why a lifter's drawn values cannot be used: a value outside its dimension's
    /// admissible range (a normal's tail), named. The build's own values are checked again
    /// when the lifter's parameters are made.
    pub fn out_of_range(&self, lifter: &Lifter) -> Option<String> {
        self.dimensions()
            .into_iter()
            .find_map(|(dim, _, (lo, hi, unit, what))| {
                let x = lifter.value(dim)?;
                (!(lo..=hi).contains(&x)).then(|| {
                    format!(
                        "{} drawn as {x}: {what} must lie in {}",
                        dim.name(),
                        spec::interval(lo, hi, unit)
                    )
                })
            })
    }
}

impl Lifter {
    /// The lifter's value of the dimension, where its population has it.
    pub(crate) fn value(&self, dim: Dim) -> Option<f64> {
        match dim {
            Dim::BodyMass => Some(self.body_mass_kg),
            Dim::Stature => Some(self.stature_m),
            Dim::Grip => Some(self.d_m),
            Dim::Ratio => Some(self.tau2_ratio),
            Dim::Load => Some(self.bar_half_mass_kg),
            Dim::Tau1 => self.tau1_nm,
            Dim::ShoulderStrength => self.strength.map(|s| s[0]),
            Dim::ElbowStrength => self.strength.map(|s| s[1]),
        }
    }

    /// The values that make this lifter of the project's subject: links and hand scaled by
    /// stature, body mass, grip and load.
    pub fn overrides(&self) -> Result<Overrides, ParamsError> {
        let (l1, l2) = link_lengths(&BENCH_PRESS)?;
        let scale = self.stature_m / SUBJECT.stature_m;
        Ok(Overrides {
            d: Some(self.d_m),
            bar_half_mass_kg: Some(self.bar_half_mass_kg),
            body_mass_kg: Some(self.body_mass_kg),
            stature_m: Some(self.stature_m),
            l1_m: Some(l1 * scale),
            l2_m: Some(l2 * scale),
            ..Overrides::default()
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    pub(super) fn population() -> Population {
        Population {
            scenario: BENCH_PRESS,
            press: Press::Bench,
            law: Law::Torques,
            body_mass_kg: "normal(80, 12.6)".parse().unwrap(),
            stature_m: "grid(1.65, 1.95, 3)".parse().unwrap(),
            d_m: "grid(0.15, 0.35, 5)".parse().unwrap(),
            tau2_ratio: Dimension::Fixed(0.0),
            bar_half_mass_kg: Dimension::Fixed(50.0),
            tau1_nm: None,
            shoulder_strength: Dimension::Fixed(1.0),
            elbow_strength: Dimension::Fixed(1.0),
            draws: 4,
            seed: 7,
        }
    }

    #[test]
    fn a_lifter_is_its_index_and_the_seed_alone() {
        let p = population();
        assert_eq!(p.check().unwrap(), 3 * 5 * 4);
        assert_eq!(p.lifter(13), p.lifter(13));
        // The draw runs fastest, then the grip, then the stature.
        let l = p.lifter(4 * 5 + 4 * 2 + 1);
        assert!(
            (l.stature_m - 1.8).abs() < 1e-15 && (l.d_m - 0.25).abs() < 1e-15,
            "{l:?}"
        );
        // Another seed draws other body masses over the same grid.
        let other = Population {
            seed: 8,
            ..p.clone()
        };
        assert_ne!(p.lifter(5).body_mass_kg, other.lifter(5).body_mass_kg);
        assert_eq!(p.lifter(5).d_m, other.lifter(5).d_m);
        let masses: Vec<f64> = (0..60).map(|i| p.lifter(i).body_mass_kg).collect();
        let mean = masses.iter().sum::<f64>() / 60.0;
        assert!((mean - 80.0).abs() < 5.0, "{mean}");
    }

    #[test]
    fn an_empty_or_oversized_population_is_refused() {
        let p = Population {
            draws: 0,
            ..population()
        };
        assert!(p.check().unwrap_err().to_string().contains("at least 1"));
        let huge = Population {
            draws: 1 << 47,
            ..population()
        };
        assert!(matches!(huge.check(), Err(SweepError::TooLarge(_))));
    }
}

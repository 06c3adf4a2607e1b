//! One row of a sweep: a lifter's values, then its lift (`lifts`) or its thresholds and the
//! lift just above its failure threshold (`thresholds`), or the reason a value could not be
//! had. Every lift is the exact route's (`WorkEnergy::lift`), without samples.

use serde::Deserialize;

use super::{Lifter, Population};
use crate::actuation::torques;
use crate::analysis::statics::critical_grip;
use crate::analysis::work_energy::WorkEnergy;
use crate::models::two_link_press::Model;
use crate::simulate::{Lift, Options, Sample};

/// What each row holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum What {
    /// Each lifter's lift at the given torques: outcome, landmarks, duration.
    Lifts,
    /// Each lifter's failure and sticking thresholds, critical grip d*, and the landmarks of
    /// the lift 0.1 % above the failure threshold.
    Thresholds,
}

/// The lift just above the failure threshold, as a multiple of it.
pub const ABOVE_THRESHOLD: f64 = 1.001;

/// The grips the critical grip is searched between (m), as `liftchain critical-grip` does.
const GRIPS: (f64, f64) = (0.05, 0.5);

/// A row: the lifter and what was found, each value `None` where it could not be had (the
/// reasons say why).
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    pub lifter: Lifter,
    pub failure_threshold_nm: Option<f64>,
    pub sticking_threshold_nm: Option<f64>,
    pub d_star_m: Option<f64>,
    /// The τ1 the lift ran at (N·m): the given one, or just above the failure threshold.
    pub lift_tau1_nm: Option<f64>,
    pub lift: Option<Lift>,
    pub reasons: Vec<String>,
}

/// A lift's landmarks in a row: time (s), height (m), velocity (m/s).
fn landmark(s: Option<Sample>) -> [Option<f64>; 3] {
    s.map_or([None; 3], |s| [Some(s.t_s), Some(s.y_m), Some(s.v_mps)])
}

impl Row {
    /// The column names of a sweep's CSV, in order.
    pub fn header(what: What) -> Vec<&'static str> {
        let mut h = vec![
            "index",
            "body_mass_kg",
            "stature_m",
            "d_m",
            "tau2_ratio",
            "bar_half_mass_kg",
        ];
        if what == What::Thresholds {
            h.extend(["failure_threshold_nm", "sticking_threshold_nm", "d_star_m"]);
        }
        h.extend([
            "tau1_nm",
            "outcome",
            "duration_s",
            "mean_velocity_mps",
            "first_peak_t_s",
            "first_peak_y_m",
            "first_peak_v_mps",
            "sticking_min_t_s",
            "sticking_min_y_m",
            "sticking_min_v_mps",
            "reason",
        ]);
        h
    }

    /// Lifter `index` of the population, computed.
    pub fn compute(population: &Population, what: What, index: u64) -> Row {
        let lifter = population.lifter(index);
        let mut row = Row {
            lifter,
            failure_threshold_nm: None,
            sticking_threshold_nm: None,
            d_star_m: None,
            lift_tau1_nm: None,
            lift: None,
            reasons: vec![],
        };
        let k = lifter.tau2_ratio;
        let built = lifter
            .overrides()
            .and_then(|o| Ok((o, o.apply(&population.scenario)?)));
        let (overrides, (scenario, p)) = match built {
            Ok(b) => b,
            Err(e) => {
                row.reasons.push(e.to_string());
                return row;
            }
        };
        let balance = match WorkEnergy::<Model>::new(&p, scenario.theta1_0_rad) {
            Ok(b) => b,
            Err(e) => {
                row.reasons.push(e.to_string());
                return row;
            }
        };
        let mut note =
            |what: &str, e: &dyn std::fmt::Display| row.reasons.push(format!("{what}: {e}"));
        match what {
            What::Lifts => row.lift_tau1_nm = lifter.tau1_nm,
            What::Thresholds => {
                match balance.failure_threshold(k) {
                    Ok(f) => {
                        row.failure_threshold_nm = Some(f);
                        row.lift_tau1_nm = Some(f * ABOVE_THRESHOLD);
                    }
                    Err(e) => note("failure threshold", &e),
                }
                match balance.sticking_threshold(k) {
                    Ok(s) => row.sticking_threshold_nm = Some(s),
                    Err(e) => note("sticking threshold", &e),
                }
                let at_d = |d: f64| {
                    overrides
                        .with_d(d)
                        .apply(&population.scenario)
                        .map(|(_, p)| p)
                };
                match critical_grip::<Model, _>(at_d, scenario.theta1_0_rad, k, GRIPS) {
                    Ok(d) => row.d_star_m = Some(d),
                    Err(e) => note("d*", &e),
                }
            }
        }
        // Landmarks only: one sample at the start and the end.
        let options = Options {
            sample_dt_s: Options::default().max_duration_s,
            ..Options::default()
        };
        if let Some(tau) = row.lift_tau1_nm {
            match balance.lift(&torques::<Model>(tau, k), &options) {
                Ok(lift) => row.lift = Some(lift),
                Err(e) => note("lift", &e),
            }
        }
        row
    }

    /// The row's fields, in `header`'s order; an empty field where a value is missing.
    pub fn fields(&self, what: What) -> Vec<String> {
        let text = |x: Option<f64>| x.map_or(String::new(), |x| x.to_string());
        let l = &self.lifter;
        let mut f = vec![l.index.to_string()];
        f.extend(
            [
                l.body_mass_kg,
                l.stature_m,
                l.d_m,
                l.tau2_ratio,
                l.bar_half_mass_kg,
            ]
            .map(|x| x.to_string()),
        );
        if what == What::Thresholds {
            f.extend(
                [
                    self.failure_threshold_nm,
                    self.sticking_threshold_nm,
                    self.d_star_m,
                ]
                .map(text),
            );
        }
        f.push(text(self.lift_tau1_nm));
        let lift = self.lift.as_ref();
        f.push(lift.map_or(String::new(), |l| l.outcome.as_str().into()));
        f.push(text(lift.map(|l| l.duration_s())));
        f.push(text(lift.and_then(|l| {
            let rise = l.end.y_m - l.samples.first()?.y_m;
            (l.duration_s() > 0.0).then(|| rise / l.duration_s())
        })));
        for s in [
            lift.and_then(Lift::first_peak),
            lift.and_then(Lift::sticking_min),
        ] {
            f.extend(landmark(s).map(text));
        }
        f.push(self.reasons.join("; "));
        f
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::population;
    use super::*;
    use crate::params::BENCH_PRESS;
    use crate::simulate::Outcome;

    #[test]
    fn a_threshold_row_holds_the_lifter_s_thresholds_and_the_lift_above() {
        let p = population();
        let row = Row::compute(&p, What::Thresholds, 9);
        assert!(row.reasons.is_empty(), "{:?}", row.reasons);
        let (f, s) = (
            row.failure_threshold_nm.unwrap(),
            row.sticking_threshold_nm.unwrap(),
        );
        assert!(s > f, "{s} vs {f}");
        let lift = row.lift.as_ref().unwrap();
        assert_eq!(lift.outcome, Outcome::Completed);
        assert!(
            lift.sticking_min().is_some(),
            "just above the threshold, the bar sticks"
        );
        let fields = row.fields(What::Thresholds);
        assert_eq!(fields.len(), Row::header(What::Thresholds).len());
        assert_eq!(fields[0], "9");
        // The same lifter through the scenario's own route: the same threshold.
        let l = p.lifter(9);
        let (sc, params) = l.overrides().unwrap().apply(&BENCH_PRESS).unwrap();
        let direct = WorkEnergy::<Model>::new(&params, sc.theta1_0_rad)
            .unwrap()
            .failure_threshold(l.tau2_ratio)
            .unwrap();
        assert_eq!(direct, f);
    }

    #[test]
    fn an_impossible_lifter_is_a_row_with_its_reason() {
        // A grip the start posture cannot take: the arm does not reach the track.
        let p = Population {
            d_m: super::super::Dimension::Fixed(0.9),
            ..population()
        };
        let row = Row::compute(&p, What::Thresholds, 0);
        assert!(row.lift.is_none() && row.failure_threshold_nm.is_none());
        let fields = row.fields(What::Thresholds);
        let reason = fields.last().unwrap();
        assert!(!reason.is_empty(), "{fields:?}");
    }
}

//! One row of a sweep: a lifter's values, then its lift (`lifts`) or its thresholds and a
//! lift at them (`thresholds`), or the reason a value could not be had. With constant
//! torques every lift is the exact route's (`WorkEnergy::lift`); with the capacity law the
//! ODE's, and its threshold is the heaviest bar it presses (`effort::max_lift`). No lift
//! records samples: only its outcome and landmarks are read.

use serde::Deserialize;

use super::{Law, Lifter, Population};
use crate::actuation::torques;
use crate::analysis::statics::{GRIPS, critical_grip};
use crate::analysis::work_energy::WorkEnergy;
use crate::effort::{Effort, LawKind, max_lift};
use crate::models::two_link_press::{Model, Params};
use crate::params::{Overrides, Scenario};
use crate::simulate::{Lift, Options, Outcome, Sample};

/// What each row holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum What {
    /// Each lifter's lift: at the given torques, or at full effort with the lifter's load.
    Lifts,
    /// With constant torques, each lifter's failure and sticking thresholds, critical grip
    /// d*, and the landmarks of the lift 0.1 % above the failure threshold; with the
    /// capacity law, the heaviest bar it presses and that lift's landmarks.
    Thresholds,
}

/// A quantity of a row that a sweep's summary bins (and that a threshold sweep's CSV
/// carries): its name, its value in a row, and the figure it is drawn in, if any (file, title,
/// y label). Serialised as its name.
pub struct Quantity {
    pub name: &'static str,
    pub of: fn(&Row) -> Option<f64>,
    pub figure: Option<(&'static str, &'static str, &'static str)>,
}

impl serde::Serialize for Quantity {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name)
    }
}

impl std::fmt::Debug for Quantity {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name)
    }
}

impl PartialEq for Quantity {
    fn eq(&self, other: &Quantity) -> bool {
        self.name == other.name
    }
}

const TORQUE_THRESHOLDS: [Quantity; 3] = [
    Quantity {
        name: "failure_threshold_nm",
        of: |r| r.failure_threshold_nm,
        figure: Some(("failure-threshold", "failure threshold", "τ1 (N·m)")),
    },
    Quantity {
        name: "sticking_threshold_nm",
        of: |r| r.sticking_threshold_nm,
        figure: Some(("sticking-threshold", "sticking threshold", "τ1 (N·m)")),
    },
    Quantity {
        name: "d_star_m",
        of: |r| r.d_star_m,
        figure: Some(("critical-grip", "critical grip d*", "d* (m)")),
    },
];

const CAPACITY_THRESHOLDS: [Quantity; 1] = [Quantity {
    name: "max_bar_half_mass_kg",
    of: |r| r.max_bar_half_mass_kg,
    figure: Some(("max-bar", "heaviest half bar", "half bar (kg)")),
}];

const LIFTS: [Quantity; 2] = [
    Quantity {
        name: "completed",
        of: |r| {
            r.lift
                .as_ref()
                .map(|l| f64::from(u8::from(l.outcome == Outcome::Completed)))
        },
        figure: Some(("completed", "lifts completed", "share of lifters")),
    },
    Quantity {
        name: "duration_s",
        of: |r| r.lift.as_ref().map(Lift::duration_s),
        figure: None,
    },
];

/// The quantities of a sweep of `what` under `law`.
pub(crate) fn quantities(what: What, law: Law) -> &'static [Quantity] {
    match (what, law) {
        (What::Thresholds, Law::Torques) => &TORQUE_THRESHOLDS,
        (What::Thresholds, Law::Capacity(_)) => &CAPACITY_THRESHOLDS,
        (What::Lifts, _) => &LIFTS,
    }
}

/// The lift just above the failure threshold, as a multiple of it.
pub const ABOVE_THRESHOLD: f64 = 1.001;

/// A row: the lifter and what was found, each value `None` where it could not be had (the
/// reasons say why).
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    pub lifter: Lifter,
    pub failure_threshold_nm: Option<f64>,
    pub sticking_threshold_nm: Option<f64>,
    pub d_star_m: Option<f64>,
    /// The heaviest half bar the capacity law presses (kg).
    pub max_bar_half_mass_kg: Option<f64>,
    /// The τ1 the lift ran at (N·m): the given one, or just above the failure threshold.
    pub lift_tau1_nm: Option<f64>,
    pub lift: Option<Lift>,
    pub reasons: Vec<String>,
}

impl Row {
    fn empty(lifter: Lifter) -> Row {
        Row {
            lifter,
            failure_threshold_nm: None,
            sticking_threshold_nm: None,
            d_star_m: None,
            max_bar_half_mass_kg: None,
            lift_tau1_nm: None,
            lift: None,
            reasons: vec![],
        }
    }

    /// The column names of a sweep's CSV, in order.
    pub fn header(population: &Population, what: What) -> Vec<&'static str> {
        let blank = Row::empty(population.lifter(0));
        blank
            .columns(population.law, what)
            .into_iter()
            .map(|(name, _)| name)
            .collect()
    }

    /// The row's fields, in `header`'s order; an empty field where a value is missing.
    pub fn fields(&self, population: &Population, what: What) -> Vec<String> {
        self.columns(population.law, what)
            .into_iter()
            .map(|(_, value)| value)
            .collect()
    }

    /// Every column of the row, by name: the one list `header` and `fields` read.
    fn columns(&self, law: Law, what: What) -> Vec<(&'static str, String)> {
        let text = |x: Option<f64>| x.map_or(String::new(), |x| x.to_string());
        let l = &self.lifter;
        let torques = law == Law::Torques;
        let mut c = vec![
            ("index", l.index.to_string()),
            ("body_mass_kg", l.body_mass_kg.to_string()),
            ("stature_m", l.stature_m.to_string()),
            ("d_m", l.d_m.to_string()),
        ];
        if torques {
            c.push(("tau2_ratio", l.tau2_ratio.to_string()));
        }
        // The capacity law's threshold is the bar itself.
        if torques || what == What::Lifts {
            c.push(("bar_half_mass_kg", l.bar_half_mass_kg.to_string()));
        }
        if let Some([shoulder, elbow]) = l.strength {
            c.push(("shoulder_strength", shoulder.to_string()));
            c.push(("elbow_strength", elbow.to_string()));
        }
        if what == What::Thresholds {
            c.extend(
                quantities(what, law)
                    .iter()
                    .map(|q| (q.name, text((q.of)(self)))),
            );
        }
        if torques {
            c.push(("tau1_nm", text(self.lift_tau1_nm)));
        }
        let lift = self.lift.as_ref();
        let mean_velocity = lift.and_then(Lift::mean_velocity_mps);
        c.extend([
            (
                "outcome",
                lift.map_or(String::new(), |l| l.outcome.as_str().into()),
            ),
            ("duration_s", text(lift.map(Lift::duration_s))),
            ("mean_velocity_mps", text(mean_velocity)),
        ]);
        let landmark =
            |s: Option<Sample>| s.map_or([None; 3], |s| [Some(s.t_s), Some(s.y_m), Some(s.v_mps)]);
        let [t, y, v] = landmark(lift.and_then(Lift::first_peak)).map(text);
        c.extend([
            ("first_peak_t_s", t),
            ("first_peak_y_m", y),
            ("first_peak_v_mps", v),
        ]);
        let [t, y, v] = landmark(lift.and_then(Lift::sticking_min)).map(text);
        c.extend([
            ("sticking_min_t_s", t),
            ("sticking_min_y_m", y),
            ("sticking_min_v_mps", v),
        ]);
        c.push(("reason", self.reasons.join("; ")));
        c
    }

    /// Lifter `index` of the population, computed.
    pub fn compute(population: &Population, what: What, index: u64) -> Row {
        let mut row = Row::empty(population.lifter(index));
        if let Some(why) = population.out_of_range(&row.lifter) {
            row.reasons.push(why);
            return row;
        }
        let built = row
            .lifter
            .overrides()
            .and_then(|o| Ok((o, o.apply(&population.scenario)?)));
        match built {
            Ok((overrides, (scenario, p))) => match population.law {
                Law::Torques => row.with_torques(population, what, &overrides, &scenario, &p),
                Law::Capacity(activation) => {
                    let effort = Effort {
                        press: population.press,
                        law: LawKind::Capacity,
                        activation,
                        strength: row.lifter.strength.unwrap_or([1.0; 2]),
                        rows: None,
                    };
                    row.with_capacity(population, what, &effort, &overrides, &scenario, &p)
                }
            },
            Err(e) => row.reasons.push(e.to_string()),
        }
        row
    }

    fn note(&mut self, what: &str, e: &dyn std::fmt::Display) {
        self.reasons.push(format!("{what}: {e}"));
    }

    /// Constant torques: the lift at τ1, or the thresholds, d* and the lift above.
    fn with_torques(
        &mut self,
        population: &Population,
        what: What,
        overrides: &Overrides,
        scenario: &Scenario,
        p: &Params,
    ) {
        let balance = match WorkEnergy::<Model>::new(p, scenario.theta1_0_rad) {
            Ok(b) => b,
            Err(e) => return self.reasons.push(e.to_string()),
        };
        let k = self.lifter.tau2_ratio;
        match what {
            What::Lifts => self.lift_tau1_nm = self.lifter.tau1_nm,
            What::Thresholds => {
                match balance.failure_threshold(k) {
                    Ok(f) => {
                        self.failure_threshold_nm = Some(f);
                        self.lift_tau1_nm = Some(f * ABOVE_THRESHOLD);
                        match balance.sticking_threshold_above(k, f) {
                            Ok(s) => self.sticking_threshold_nm = Some(s),
                            Err(e) => self.note("sticking threshold", &e),
                        }
                    }
                    Err(e) => {
                        self.note("failure threshold", &e);
                        self.note("sticking threshold", &e);
                    }
                }
                let at_d = |d: f64| {
                    overrides
                        .with_d(d)
                        .apply(&population.scenario)
                        .map(|(_, p)| p)
                };
                match critical_grip::<Model, _>(at_d, scenario.theta1_0_rad, k, GRIPS) {
                    Ok(d) => self.d_star_m = Some(d),
                    Err(e) => self.note("d*", &e),
                }
            }
        }
        if let Some(tau) = self.lift_tau1_nm {
            match balance.lift(
                &torques::<Model>(tau, k),
                &Options::default().landmarks_only(),
            ) {
                Ok(lift) => self.lift = Some(lift),
                Err(e) => self.note("lift", &e),
            }
        }
    }

    /// The capacity law: the lift at the lifter's load, or the heaviest bar and its lift.
    fn with_capacity(
        &mut self,
        population: &Population,
        what: What,
        effort: &Effort,
        overrides: &Overrides,
        scenario: &Scenario,
        p: &Params,
    ) {
        let options = Options::default().landmarks_only();
        match what {
            What::Lifts => match effort.lift(scenario, p, &options) {
                Ok(e) => self.lift = Some(e.lift),
                Err(e) => self.note("lift", &e),
            },
            What::Thresholds => {
                match max_lift(&population.scenario, overrides, |s, p| {
                    effort.lift(s, p, &options)
                }) {
                    Ok(found) => {
                        self.max_bar_half_mass_kg = Some(found.bar_half_mass_kg);
                        self.lift = Some(found.lift.lift);
                    }
                    Err(e) => self.note("maximal lift", &e),
                }
            }
        }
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
        let fields = row.fields(&p, What::Thresholds);
        assert_eq!(fields.len(), Row::header(&p, What::Thresholds).len());
        assert_eq!(fields[0], "9");
        // The same lifter through the scenario's own route: the same threshold.
        let l = p.lifter(9);
        let (sc, params) = l.overrides().unwrap().apply(&BENCH_PRESS).unwrap();
        let direct = WorkEnergy::<Model>::new(&params, sc.theta1_0_rad)
            .unwrap()
            .failure_threshold(l.tau2_ratio)
            .unwrap();
        assert_eq!(direct, f);
        // And it is the threshold of that lifter's simulated lifts, independently of the route.
        let law = |tau: f64| crate::actuation::Constant(torques::<Model>(tau, l.tau2_ratio));
        let sim = |tau: f64| {
            crate::simulate::simulate::<Model, _>(
                &params,
                sc.theta1_0_rad,
                &law(tau),
                &Options::default().landmarks_only(),
            )
            .unwrap()
            .outcome
        };
        assert_eq!(sim(f * 1.001), Outcome::Completed);
        assert_eq!(sim(f * 0.999), Outcome::Failed);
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
        let fields = row.fields(&p, What::Thresholds);
        let reason = fields.last().unwrap();
        assert!(!reason.is_empty(), "{fields:?}");
    }
}

//! One press of the article as the reproduction runs it: its scenario and parameters, its
//! thresholds, and the lifts of its dynamics figures.

use super::PaperError;
use crate::actuation::{Constant, torques};
use crate::analysis::work_energy::WorkEnergy;
use crate::article::ScenarioRow;
use crate::models::two_link_press::{self as press, Model};
use crate::params::{Overrides, Scenario};
use crate::simulate::{self, Lift, Options};

/// One press of the article: its scenario, parameters and second torque ratio.
pub(super) struct Press {
    pub name: &'static str,
    /// The article's scenario row for it.
    pub reported: ScenarioRow,
    pub scenario: Scenario,
    pub p: press::Params,
    /// Mg (N).
    pub mg: f64,
    /// The article's elbow-assisted ratio τ2 = k τ1 (−1/2 bench, −2/3 overhead).
    pub k: f64,
}

impl Press {
    pub fn new(
        name: &'static str,
        reported: ScenarioRow,
        scenario: Scenario,
    ) -> Result<Press, PaperError> {
        let (scenario, p) = Overrides::default().apply(&scenario)?;
        Ok(Press {
            name,
            reported,
            mg: scenario.bar_half_mass_kg * p.g,
            scenario,
            p,
            k: reported.assisted_ratio,
        })
    }

    pub fn theta0(&self) -> f64 {
        self.scenario.theta1_0_rad
    }

    /// The label of the elbow-assisted ratio, as the article prints it.
    pub fn k_label(&self) -> &'static str {
        self.reported.assisted_label
    }

    /// The parameters at another grip `d` (m).
    pub fn at_d(&self, d: f64) -> Result<press::Params, crate::params::ParamsError> {
        Overrides::default()
            .with_d(d)
            .apply(&self.scenario)
            .map(|(_, p)| p)
    }

    /// The exact work–energy route of this press's lift.
    pub fn exact(&self) -> Result<WorkEnergy<'_, Model>, PaperError> {
        WorkEnergy::<Model>::new(&self.p, self.theta0()).map_err(PaperError::at(format!(
            "{}: the work–energy route",
            self.name
        )))
    }

    /// A simulated lift with τ1 (units of Mg) and τ2 = k τ1.
    pub fn simulate(&self, tau1_over_mg: f64, k: f64) -> Result<Lift, PaperError> {
        let law = Constant(torques::<Model>(tau1_over_mg * self.mg, k));
        simulate::simulate::<Model, _>(&self.p, self.theta0(), &law, &Options::default()).map_err(
            |source| PaperError::Simulation {
                press: self.name,
                tau1_over_mg,
                source,
            },
        )
    }
}

/// The thresholds of one press and torque ratio, in units of Mg.
pub(super) struct Thresholds {
    pub failure: f64,
    pub sticking: f64,
}

/// The failure and sticking thresholds of a press for τ2 = k τ1, by the exact route.
pub(super) fn thresholds(press: &Press, k: f64) -> Result<Thresholds, PaperError> {
    let lift = press.exact()?;
    let at = |what: &str| PaperError::at(format!("{}, k = {k}: the {what} threshold", press.name));
    let failure = lift.failure_threshold(k).map_err(at("failure"))?;
    let sticking = lift
        .sticking_threshold_above(k, failure)
        .map_err(at("sticking"))?;
    Ok(Thresholds {
        failure: failure / press.mg,
        sticking: sticking / press.mg,
    })
}

/// The lifts of a dynamics figure: just above the failure threshold, between it and the
/// sticking threshold, at the sticking threshold, and above it.
pub(super) struct Lifts {
    /// τ1 (units of Mg), what it is, and the lift.
    pub all: Vec<(f64, &'static str, Lift)>,
}

impl Lifts {
    /// The lift just above the failure threshold, whose extrema the article reports.
    pub fn near_failure(&self) -> &Lift {
        &self.all[0].2
    }
}

/// The four lifts of a dynamics figure, simulated.
pub(super) fn dynamics_lifts(press: &Press, k: f64, t: &Thresholds) -> Result<Lifts, PaperError> {
    let levels = [
        (t.failure * 1.001, "1.001 × failure threshold"),
        (0.5 * (t.failure + t.sticking), "midway"),
        (t.sticking, "τ1*"),
        (t.sticking * 1.15, "1.15 τ1*"),
    ];
    let all = levels
        .iter()
        .map(|&(tau, what)| press.simulate(tau, k).map(|l| (tau, what, l)))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Lifts { all })
}

//! Full-effort lifts of the article's press: the laws a lifter can press with (constant
//! torques, the joints' torque capacity, Hill-type muscles), one lift at a load, and the
//! maximal lift.

mod max_lift;

pub use max_lift::{LOAD_RANGE_KG, LOAD_RELATIVE_WIDTH, MaxLift, MaxLiftError, bar_free, max_lift};

use crate::actuation::{Activation, Constant, TorqueLaw};
use crate::capacity::{Capacity, CapacityError, JointCapacity, Press, uncovered};
use crate::hill::{self, Hill, Tendon};
use crate::model::{ChainModel, DynamicsError, OneDofModel};
use crate::models::hill_press;
use crate::models::two_link_press::{Model, Params};
use crate::params::Scenario;
use crate::simulate::{Lift, Method, Options, Sample, SimulationError, simulate};

/// How the joints' torques follow the lift.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum LawKind {
    /// Each joint held at its active isometric capacity at the start posture: the same
    /// lifter's muscular strength at the bottom, kept constant (the article's assumption;
    /// the passive torque, which fades as the joints leave their stretched range, left out).
    Constant,
    /// Each joint at its capacity along the lift: angle, angular velocity and activation.
    Capacity,
    /// Hill-type line muscles (`models::hill_press`, the overhead press's sagittal plane):
    /// each muscle's tension from its length, lengthening speed and activation, through a
    /// rigid tendon.
    Hill,
    /// The Hill muscles with elastic tendons: each tendon's force a state of the lift, which
    /// starts at the fibre's isometric balance (De Groote et al. 2016's tendon curve),
    /// integrated by Radau5 (the tendons are stiff).
    HillElastic,
}

/// The strength factors a lifter may have: a thousandth to ten times the source's lifter
/// (a factor of 0 would be a τ_max of 0, which no capacity curve has).
pub const STRENGTH: (f64, f64) = (0.001, 10.0);

/// A full-effort lifter: the law, the activation and the strength factors (shoulder, elbow;
/// for the Hill law, on the shoulder's and the elbow's muscles' F₀), and for the capacity
/// and constant laws the capacity rows (shoulder, elbow): `None` for the gymnast set's.
#[derive(Debug, Clone, PartialEq)]
pub struct Effort {
    pub press: Press,
    pub law: LawKind,
    pub activation: Activation,
    pub strength: [f64; 2],
    pub rows: Option<[JointCapacity; 2]>,
}

/// The law a full-effort lift was driven by.
pub enum EffortLaw {
    /// Constant torques (N·m, in the press's `INPUTS` order), the active capacity at the start.
    Constant {
        nm: Vec<f64>,
        capacity: Capacity,
    },
    Capacity(Capacity),
    Hill {
        law: Hill<hill_press::Model>,
        params: Box<hill_press::Params>,
    },
}

/// One lift at full effort, with its law and the press's parameters.
pub struct EffortLift {
    pub lift: Lift,
    pub law: EffortLaw,
    pub params: Params,
}

/// Why a full-effort lift cannot be simulated.
#[derive(Debug, thiserror::Error)]
pub enum EffortError {
    #[error(transparent)]
    Capacity(#[from] CapacityError),
    #[error(transparent)]
    Simulation(#[from] SimulationError),
    #[error("{0}")]
    Law(String),
}

impl From<DynamicsError> for EffortError {
    fn from(e: DynamicsError) -> EffortError {
        EffortError::Simulation(e.into())
    }
}

impl Effort {
    /// The lifter's own capacity rows (shoulder, elbow), else the gymnast set's.
    fn rows_or_source(&self) -> [JointCapacity; 2] {
        self.rows
            .clone()
            .unwrap_or_else(|| self.press.source_rows())
    }

    /// The capacity rows the capacity and constant laws read; `None` for the Hill laws,
    /// which read muscles.
    pub fn capacity_rows(&self) -> Option<[JointCapacity; 2]> {
        match self.law {
            LawKind::Hill | LawKind::HillElastic => None,
            LawKind::Capacity | LawKind::Constant => Some(self.rows_or_source()),
        }
    }

    /// The capacity law of this lifter for the press.
    pub fn capacity(&self) -> Result<Capacity, CapacityError> {
        Capacity::press_with(
            self.press,
            self.rows_or_source(),
            self.activation,
            self.strength,
        )
    }

    /// The lift of the scenario `s` with parameters `p`, from rest.
    pub fn lift(
        &self,
        s: &Scenario,
        p: &Params,
        options: &Options,
    ) -> Result<EffortLift, EffortError> {
        let theta0 = s.theta1_0_rad;
        let (lift, law) = match self.law {
            LawKind::Capacity => {
                let capacity = self.capacity()?.lifting_off::<Model>(p, theta0)?;
                let lift = simulate::<Model, _>(p, theta0, &capacity, options)?;
                (lift, EffortLaw::Capacity(capacity))
            }
            LawKind::Constant => {
                let capacity = self.capacity()?;
                let (q, _) = Model::state_at(p, theta0, 0.0)?;
                let mut nm = vec![0.0; Model::INPUTS.len()];
                for (j, x) in capacity.active_isometric(self.activation.level(), &q) {
                    nm[j.input] = x;
                }
                let lift = simulate::<Model, _>(p, theta0, &Constant(nm.clone()), options)?;
                (lift, EffortLaw::Constant { nm, capacity })
            }
            LawKind::Hill | LawKind::HillElastic => {
                if self.press != Press::Overhead {
                    return Err(EffortError::Law(
                        "the Hill press is the overhead press's sagittal plane (its muscles' paths come from a sagittal shoulder model, docs/parameters.md): use --scenario overhead-press".into(),
                    ));
                }
                let params = hill::press::params(p);
                // The elastic tendons are stiff (they relax within a millisecond): the implicit
                // Radau5 integrates them in a quarter of DOP853's right-hand sides.
                let (tendon, options) = match self.law {
                    LawKind::HillElastic => (
                        Tendon::Elastic,
                        Options {
                            method: Method::Radau5,
                            ..*options
                        },
                    ),
                    _ => (Tendon::Rigid, *options),
                };
                let law = hill::press::law(p.l1, self.activation, self.strength, tendon)
                    .map_err(EffortError::Law)?
                    .lifting_off(&params, theta0)?;
                let lift =
                    simulate::<hill_press::Model, _>(&params, theta0, &law.on(&params), &options)?;
                let params = Box::new(params);
                (lift, EffortLaw::Hill { law, params })
            }
        };
        Ok(EffortLift {
            lift,
            law,
            params: *p,
        })
    }
}

impl AsRef<Lift> for EffortLift {
    fn as_ref(&self) -> &Lift {
        &self.lift
    }
}

impl EffortLift {
    /// The constant torques (N·m), for the constant law.
    pub fn constant_nm(&self) -> Option<&[f64]> {
        match &self.law {
            EffortLaw::Constant { nm, .. } => Some(nm),
            _ => None,
        }
    }

    /// The activation at the lift's t (s), and the activation's time at the start (s).
    pub fn activation_at(&self, t_s: f64) -> f64 {
        match &self.law {
            EffortLaw::Constant { capacity, .. } => capacity.clock().activation.level(),
            EffortLaw::Capacity(c) => c.clock().at(t_s),
            EffortLaw::Hill { law, .. } => law.clock().at(t_s),
        }
    }

    pub fn lead_s(&self) -> f64 {
        match &self.law {
            EffortLaw::Constant { .. } => 0.0,
            EffortLaw::Capacity(c) => c.clock().lead_s,
            EffortLaw::Hill { law, .. } => law.clock().lead_s,
        }
    }

    /// The shoulder's and the elbow's torques (N·m) at a sample: the joint torques, or for
    /// the Hill law the joint torques equivalent to the muscles' pull (τ2 = Q_θ2,
    /// τ1 = Q_θ1 + Q_θ2 of their generalised forces Q on the absolute angles), through the
    /// sample's elastic tendon forces (a sample without them, of another lift, is an
    /// error).
    pub fn torques_nm(&self, x: &Sample) -> Result<[f64; 2], DynamicsError> {
        let (q, qd) = Model::state_at(&self.params, x.theta_rad, x.omega_rad_s)?;
        let mut u = [0.0; 2];
        match &self.law {
            EffortLaw::Constant { nm, .. } => u.copy_from_slice(nm),
            EffortLaw::Capacity(c) => c.inputs(x.t_s, &q, &qd, &mut u),
            EffortLaw::Hill { law, params } => {
                let mut inputs = vec![0.0; hill_press::Model::INPUTS.len()];
                let a = law.clock().at(x.t_s);
                law.write_with(params, a, &q, &qd, &x.law_states, &mut inputs)?;
                let (mut with, mut without) = ([0.0; 2], [0.0; 2]);
                hill_press::Model::forcing(params, &q, &qd, &inputs, &mut with);
                inputs.fill(0.0);
                hill_press::Model::forcing(params, &q, &qd, &inputs, &mut without);
                let generalised = [with[0] - without[0], with[1] - without[1]];
                u = [generalised[0] + generalised[1], generalised[1]];
            }
        }
        Ok(u)
    }

    /// The postures of the lift the law's source does not cover, one message per joint, and
    /// an elastic-tendon lift's activation below what its fibres work at.
    pub fn warnings(&self) -> Vec<String> {
        let postures: Vec<Vec<f64>> = self
            .lift
            .samples
            .iter()
            .chain([&self.lift.end])
            .filter_map(|x| {
                Model::state_at(&self.params, x.theta_rad, 0.0)
                    .ok()
                    .map(|(q, _)| q)
            })
            .collect();
        match &self.law {
            // The constant law's torques are the active curve's at the start posture alone.
            EffortLaw::Constant { capacity, .. } => {
                uncovered(capacity, postures.iter().take(1).map(Vec::as_slice), false)
            }
            EffortLaw::Capacity(capacity) => {
                uncovered(capacity, postures.iter().map(Vec::as_slice), true)
            }
            EffortLaw::Hill { law, .. } => {
                let mut w = hill::press::uncovered(postures.iter().map(Vec::as_slice));
                let start = law.clock().at(0.0);
                if law.elastic() > 0 && start < hill::MIN_ELASTIC_ACTIVATION {
                    w.push(format!(
                        "the activation starts at {start:.3}, but the elastic tendons' fibres work at {} or more (docs/parameters.md)",
                        hill::MIN_ELASTIC_ACTIVATION
                    ));
                }
                w
            }
        }
    }
}

//! Full-effort lifts of the article's press: the laws a lifter can press with (constant
//! torques, the joints' torque capacity), one lift at a load, and the maximal lift.

mod max_lift;

pub use max_lift::{LOAD_RANGE_KG, LOAD_RELATIVE_WIDTH, MaxLift, MaxLiftError, max_lift};

use crate::actuation::Constant;
use crate::capacity::{Activation, Capacity, CapacityError, Press};
use crate::model::OneDofModel;
use crate::models::two_link_press::{Model, Params};
use crate::params::Scenario;
use crate::simulate::{Lift, Options, SimulationError, simulate};

/// How the joints' torques follow the lift.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum LawKind {
    /// Each joint held at its capacity at the start posture, isometric: the same lifter's
    /// strength at the bottom, kept constant (the article's assumption).
    Constant,
    /// Each joint at its capacity along the lift: angle, angular velocity and activation.
    Capacity,
}

/// A full-effort lifter: the law, the activation and the strength factors (shoulder, elbow).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Effort {
    pub press: Press,
    pub law: LawKind,
    pub activation: Activation,
    pub strength: [f64; 2],
}

/// One lift at full effort, with the capacity law it was driven by (or, for constant
/// torques, the one they were taken from).
pub struct EffortLift {
    pub lift: Lift,
    pub capacity: Capacity,
    /// The inputs of a constant law (N·m), in the model's `INPUTS` order.
    pub constant_nm: Option<Vec<f64>>,
}

/// Why a full-effort lift cannot be simulated.
#[derive(Debug, thiserror::Error)]
pub enum EffortError {
    #[error(transparent)]
    Capacity(#[from] CapacityError),
    #[error(transparent)]
    Simulation(#[from] SimulationError),
}

impl From<crate::model::DynamicsError> for EffortError {
    fn from(e: crate::model::DynamicsError) -> EffortError {
        EffortError::Simulation(e.into())
    }
}

impl Effort {
    /// The capacity law of this lifter for the press.
    pub fn capacity(&self) -> Result<Capacity, CapacityError> {
        Capacity::press(self.press, self.activation, self.strength)
    }

    /// The lift of the scenario `s` with parameters `p`, from rest.
    pub fn lift(
        &self,
        s: &Scenario,
        p: &Params,
        options: &Options,
    ) -> Result<EffortLift, EffortError> {
        let theta0 = s.theta1_0_rad;
        let capacity = self.capacity()?;
        match self.law {
            LawKind::Capacity => {
                let capacity = capacity.lifting_off::<Model>(p, theta0)?;
                let lift = simulate::<Model, _>(p, theta0, &capacity, options)?;
                Ok(EffortLift {
                    lift,
                    capacity,
                    constant_nm: None,
                })
            }
            LawKind::Constant => {
                let (q, qd) = Model::state_at(p, theta0, 0.0)?;
                let mut u = vec![0.0; 2];
                for (j, x) in capacity.joint_inputs(self.activation.level(), &q, &qd) {
                    u[j.input] = x;
                }
                let lift = simulate::<Model, _>(p, theta0, &Constant(u.clone()), options)?;
                Ok(EffortLift {
                    lift,
                    capacity,
                    constant_nm: Some(u),
                })
            }
        }
    }
}

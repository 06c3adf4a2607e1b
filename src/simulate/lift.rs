//! What a simulated lift gives: its outcome, the located events, the samples, and why a
//! lift could not be simulated.

use serde::Serialize;
use thiserror::Error;

use crate::model::DynamicsError;

/// How a lift ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// The bar reached full extension.
    Completed,
    /// The bar stopped on the way up.
    Failed,
    /// The torques cannot lift the bar off its start. Judged at t = 0: the start is a
    /// support (the chest, the rack) that holds the bar until the torques lift it.
    DoesNotStart,
}

impl Outcome {
    /// The name the command line and the report print.
    pub fn as_str(self) -> &'static str {
        match self {
            Outcome::Completed => "completed",
            Outcome::Failed => "failed",
            Outcome::DoesNotStart => "does-not-start",
        }
    }
}

/// Serialized as its printed name, so that there is one spelling.
impl Serialize for Outcome {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.as_str())
    }
}

/// The lift at one instant.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sample {
    pub t_s: f64,
    /// The independent angle (rad) and its rate (rad/s).
    pub theta_rad: f64,
    pub omega_rad_s: f64,
    /// The bar's height above the shoulder (m) and its vertical velocity (m/s).
    pub y_m: f64,
    pub v_mps: f64,
    /// The work the inputs have done since the start (J).
    pub work_j: f64,
    /// The law's own states, in its order (an elastic tendon's force over F₀); empty for a
    /// law of (t, q, q̇) alone.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub law_states: Vec<f64>,
}

/// An instant of a lift, as its landmarks and phases read it.
pub trait Instant: Clone {
    /// The time since the start (s).
    fn t_s(&self) -> f64;
    /// The watched point's (the bar's) height (m) and vertical velocity (m/s).
    fn y_m(&self) -> f64;
    fn v_mps(&self) -> f64;
}

impl Instant for Sample {
    fn t_s(&self) -> f64 {
        self.t_s
    }
    fn y_m(&self) -> f64 {
        self.y_m
    }
    fn v_mps(&self) -> f64 {
        self.v_mps
    }
}

/// A simulated lift: its outcome, the located events and the dense-output samples, of
/// either path (`Sample` on the one-degree-of-freedom path, `ChainSample` on the general).
#[derive(Debug, Clone, PartialEq)]
pub struct Lift<S = Sample> {
    pub outcome: Outcome,
    /// The located end: full extension, the bar stopping, or the start (does not start).
    pub end: S,
    /// Every located local maximum and minimum of the bar velocity, in time order.
    pub maxima: Vec<S>,
    pub minima: Vec<S>,
    /// The user's events located up to the end, by name, in time order (general path).
    pub events: Vec<(String, S)>,
    /// Samples every `sample_dt_s` from the start, and the end.
    pub samples: Vec<S>,
    /// The solver's accepted steps and right-hand-side evaluations (a step that crossed a
    /// switch of the law's is counted with the step taken again to land on the switch).
    pub steps: usize,
    pub evaluations: usize,
}

impl<S: Instant> Lift<S> {
    /// A lift that does not leave its start.
    pub(crate) fn not_started(start: S) -> Lift<S> {
        Lift {
            outcome: Outcome::DoesNotStart,
            end: start.clone(),
            maxima: vec![],
            minima: vec![],
            events: vec![],
            samples: vec![start],
            steps: 0,
            evaluations: 1,
        }
    }

    pub fn duration_s(&self) -> f64 {
        self.end.t_s()
    }

    /// The bar's rise over the lift's duration (m/s), where the lift lasted.
    pub fn mean_velocity_mps(&self) -> Option<f64> {
        let rise = self.end.y_m() - self.samples.first()?.y_m();
        (self.duration_s() > 0.0).then(|| rise / self.duration_s())
    }

    pub fn completed(&self) -> bool {
        self.outcome == Outcome::Completed
    }

    /// The velocity peak before the sticking region: the first maximum that a minimum
    /// follows, or, in a failed lift, the maximum before the bar stops. `None` where the
    /// velocity rises to a single peak just before lockout (no sticking region).
    pub fn first_peak(&self) -> Option<S> {
        let first = self.maxima.first()?;
        let dips = self.minima.iter().any(|m| m.t_s() > first.t_s());
        (dips || self.outcome == Outcome::Failed).then(|| first.clone())
    }

    /// The sticking region's velocity minimum: the first minimum after the first peak.
    pub fn sticking_min(&self) -> Option<S> {
        let peak = self.first_peak()?;
        self.minima.iter().find(|m| m.t_s() > peak.t_s()).cloned()
    }

    /// The last velocity peak of a completed lift, just before lockout: at full extension
    /// the straight arm cannot move the hand along the track, so the velocity falls to zero.
    pub fn final_peak(&self) -> Option<S> {
        match self.outcome {
            Outcome::Completed => self.maxima.last().cloned(),
            _ => None,
        }
    }

    /// The outcome, the landmarks, the user's events and the phases as the comment lines
    /// (`# …`) that head a CSV table of the samples, so that the table keeps what the JSON
    /// says.
    pub fn csv_comments(&self) -> Vec<String> {
        let mut lines = vec![format!(
            "# outcome: {}, duration_s: {}",
            self.outcome.as_str(),
            self.duration_s()
        )];
        let landmarks = [
            ("first_peak", self.first_peak()),
            ("sticking_min", self.sticking_min()),
            ("final_peak", self.final_peak()),
        ];
        let located = landmarks
            .iter()
            .filter_map(|(name, at)| Some((*name, at.as_ref()?)))
            .chain(self.events.iter().map(|(name, at)| (name.as_str(), at)));
        for (name, at) in located {
            lines.push(format!(
                "# {name}: t_s {}, y_m {}, v_mps {}",
                at.t_s(),
                at.y_m(),
                at.v_mps()
            ));
        }
        for ph in crate::analysis::phases::phases(self).unwrap_or_default() {
            lines.push(format!(
                "# phase {}: t_s {} to {}, duration_s {}, rise_m {}",
                ph.name,
                ph.start.t_s(),
                ph.end.t_s(),
                ph.duration_s(),
                ph.rise_m()
            ));
        }
        lines
    }
}

impl<S> AsRef<Lift<S>> for Lift<S> {
    fn as_ref(&self) -> &Lift<S> {
        self
    }
}

/// Why a lift could not be simulated.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SimulationError {
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
    #[error("the ODE solver stopped: {0}")]
    Solver(String),
    #[error(
        "the exact lift's quadrature failed ({0}); the ODE path (`simulate`) computes this lift"
    )]
    Quadrature(String),
    #[error(
        "the integration stalled at t = {t_s:.4} s ({why}): the motion is running into a \
         posture where the chain cannot follow its constraints, such as an arm folded flat or \
         straight at the edge of the track's reach; choose a grip or start posture farther \
         from it"
    )]
    Stalled { t_s: f64, why: &'static str },
    #[error("the lift neither reached full extension nor stopped within {0} s")]
    TooLong(f64),
    #[error(
        "the start posture cannot be put on the constraints (largest residual {residual_m:.3e} m): {source}"
    )]
    OffConstraints {
        residual_m: f64,
        source: DynamicsError,
    },
    #[error("the lift starts at or past its end; start below it")]
    StartsAtEnd,
    #[error(
        "the constraint Jacobian is singular at the start posture (the constraints do not fix \
         a set of dependent coordinates there); choose another posture"
    )]
    SingularStart,
    #[error("option `{name}` = {}: {requirement}", crate::params::short(*.value))]
    BadOption {
        name: &'static str,
        value: f64,
        requirement: &'static str,
    },
}

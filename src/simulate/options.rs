//! Integration settings of a simulated lift.

use super::SimulationError;

/// The integration method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// Dormand–Prince 8(5,3), explicit: the fastest for lifts without fast damped modes.
    #[default]
    Dop853,
    /// Radau IIA of order 5, implicit and L-stable (Hairer & Wanner, *Solving Ordinary
    /// Differential Equations II*, 2nd ed., Springer 1996, §IV.8): for stiff laws, such as a
    /// damper on a light link, where an explicit method's step is held by stability.
    Radau5,
}

/// Integration settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    pub method: Method,
    /// The relative and absolute tolerances on (θ, θ̇, work).
    pub rtol: f64,
    pub atol: f64,
    /// The spacing of the dense-output samples (s).
    pub sample_dt_s: f64,
    /// The longest lift simulated (s): a lift that neither ends nor fails by then is an error.
    pub max_duration_s: f64,
}

/// The most samples one lift may record (over `max_duration_s`), so that a tiny spacing is
/// an error rather than an exhausted memory.
pub const MAX_SAMPLES: f64 = 1e6;

impl Options {
    /// These options recording no samples but the start and the end: for lifts read only
    /// for their outcome and landmarks.
    pub fn landmarks_only(self) -> Options {
        Options {
            sample_dt_s: self.max_duration_s,
            ..self
        }
    }

    /// Positive finite tolerances, spacing and duration, and at most `MAX_SAMPLES` samples
    /// over the longest lift.
    pub fn check(&self) -> Result<(), SimulationError> {
        let positive = |name, value: f64| {
            if value.is_finite() && value > 0.0 {
                Ok(())
            } else {
                Err(SimulationError::BadOption {
                    name,
                    value,
                    requirement: "must be a positive finite number",
                })
            }
        };
        positive("rtol", self.rtol)?;
        positive("atol", self.atol)?;
        positive("sample_dt_s", self.sample_dt_s)?;
        positive("max_duration_s", self.max_duration_s)?;
        if self.max_duration_s / self.sample_dt_s > MAX_SAMPLES {
            return Err(SimulationError::BadOption {
                name: "sample_dt_s",
                value: self.sample_dt_s,
                requirement: "must be at least 1e-6 of max_duration_s: 6e-5 s for the default 60 s (a million samples at most)",
            });
        }
        Ok(())
    }
}

impl Default for Options {
    fn default() -> Self {
        Options {
            method: Method::default(),
            rtol: 1e-13,
            atol: 1e-13,
            sample_dt_s: 0.005,
            max_duration_s: 60.0,
        }
    }
}

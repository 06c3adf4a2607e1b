//! The three phases of a lift with a sticking region (Lander et al. 1985; van den Tillaar &
//! Ettema 2010): pre-sticking from the start to the first velocity peak, sticking from that
//! peak to the velocity's minimum, post-sticking from the minimum to the end.

use serde::Serialize;

use crate::simulate::{Instant, Lift, Sample};

/// One phase, between two located instants of the lift (of either simulation path).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Phase<S = Sample> {
    pub name: &'static str,
    pub start: S,
    pub end: S,
}

impl<S: Instant> Phase<S> {
    pub fn duration_s(&self) -> f64 {
        self.end.t_s() - self.start.t_s()
    }

    /// How far the bar rises in the phase (m).
    pub fn rise_m(&self) -> f64 {
        self.end.y_m() - self.start.y_m()
    }
}

/// The phases, where the lift has a sticking region. A lift that fails in the sticking
/// region has no post-sticking phase: its sticking phase ends where the bar stops.
pub fn phases<S: Instant>(lift: &Lift<S>) -> Option<Vec<Phase<S>>> {
    let start = lift.samples.first()?.clone();
    let peak = lift.first_peak()?;
    let mut out = vec![Phase {
        name: "pre-sticking",
        start,
        end: peak.clone(),
    }];
    match lift.sticking_min() {
        Some(min) => {
            out.push(Phase {
                name: "sticking",
                start: peak,
                end: min.clone(),
            });
            out.push(Phase {
                name: "post-sticking",
                start: min,
                end: lift.end.clone(),
            });
        }
        None => out.push(Phase {
            name: "sticking",
            start: peak,
            end: lift.end.clone(),
        }),
    }
    Some(out)
}

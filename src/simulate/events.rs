//! The lift's events, located on the solver's dense output: full extension (the end), the
//! bar stopping (failure) and the bar velocity's extrema (zeros of the bar's acceleration).

use differential_equations::prelude::{ControlFlag, Interpolation};
use differential_equations::solout::{CrossingDirection, Event, EventConfig, EventSolout, Solout};
use differential_equations::solution::Solution;

use super::one_dof::{ReducedSystem, State};
use crate::actuation::TorqueLaw;
use crate::model::OneDofModel;

/// The lift's events, each a function whose zero the solver locates.
#[derive(Clone, Copy)]
pub(super) enum EventKind {
    /// θ − θ_end, rising: full extension.
    End,
    /// θ̇, falling: the bar stops.
    Stop,
    /// The bar's acceleration, either way: a velocity maximum where it falls through zero,
    /// a minimum where it rises (one detector, so it is evaluated once per step).
    Extremum,
}

/// One event function of one lift.
pub(super) struct Watch<'r, 'a, M: OneDofModel, L> {
    system: &'r ReducedSystem<'a, M, L>,
    kind: EventKind,
}

impl<'r, 'a, M: OneDofModel, L: TorqueLaw> Watch<'r, 'a, M, L> {
    /// The end, the stop and the extremum detectors, in that order.
    pub(super) fn all(system: &'r ReducedSystem<'a, M, L>) -> [Self; 3] {
        [EventKind::End, EventKind::Stop, EventKind::Extremum].map(|kind| Watch { system, kind })
    }
}

impl<M: OneDofModel, L: TorqueLaw> Event<f64, State> for Watch<'_, '_, M, L> {
    fn config(&self) -> EventConfig {
        match self.kind {
            EventKind::End => EventConfig::new(CrossingDirection::Positive, None),
            EventKind::Stop => EventConfig::new(CrossingDirection::Negative, None),
            EventKind::Extremum => EventConfig::new(CrossingDirection::Both, None),
        }
    }

    fn event(&self, t: f64, y: &State) -> f64 {
        match self.kind {
            EventKind::End => y[0] - self.system.theta_end,
            EventKind::Stop => y[1],
            EventKind::Extremum => self.system.bar_acceleration(t, y),
        }
    }
}

/// One event: the crate's detector, the event function, and the points located so far.
struct Detector<'w, 'r, 'a, M: OneDofModel, L: TorqueLaw> {
    search: EventSolout<'w, f64, State, Watch<'r, 'a, M, L>>,
    watch: &'w Watch<'r, 'a, M, L>,
    found: Solution<f64, State>,
}

/// The output: dense samples, and each event's located points in its own list (the crate's
/// event search appends to a `Solution`).
pub(super) struct Recorder<'w, 'r, 'a, M: OneDofModel, L: TorqueLaw> {
    detectors: Vec<Detector<'w, 'r, 'a, M, L>>,
    /// The next sample's index: it falls at index × dt, without summing rounding errors.
    next_sample: usize,
    dt: f64,
    samples: Vec<(f64, State)>,
    /// The terminal event that ended the lift, and when.
    ended: Option<(EventKind, f64, State)>,
    /// For each located extremum, whether it is a maximum.
    maximum: Vec<bool>,
}

impl<'w, 'r, 'a, M: OneDofModel, L: TorqueLaw> Recorder<'w, 'r, 'a, M, L> {
    /// A recorder of `watches` (from `Watch::all`) over [0, tf], sampling every `dt`.
    pub(super) fn new(watches: &'w [Watch<'r, 'a, M, L>; 3], tf: f64, dt: f64) -> Self {
        Recorder {
            detectors: watches
                .iter()
                .map(|watch| Detector {
                    search: EventSolout::new(watch, 0.0, tf),
                    watch,
                    found: Solution::new(),
                })
                .collect(),
            next_sample: 0,
            dt,
            samples: Vec::new(),
            ended: None,
            maximum: Vec::new(),
        }
    }

    /// The terminal event that ended the lift, when and where.
    pub(super) fn ended(&self) -> Option<(EventKind, f64, State)> {
        self.ended
    }

    /// Every located extremum: its time, state, and whether it is a maximum.
    pub(super) fn extrema(&self) -> impl Iterator<Item = (f64, &State, bool)> {
        self.detectors[2]
            .found
            .iter()
            .zip(&self.maximum)
            .map(|((t, y), is_max)| (*t, y, *is_max))
    }

    /// The dense-output samples, every `dt` from the start.
    pub(super) fn samples(&self) -> &[(f64, State)] {
        &self.samples
    }
}

// By reference, so that the recorder is read after the solve.
impl<M: OneDofModel, L: TorqueLaw> Solout<f64, State> for &mut Recorder<'_, '_, '_, M, L> {
    fn solout<I>(
        &mut self,
        t_curr: f64,
        t_prev: f64,
        y_curr: &State,
        y_prev: &State,
        interpolator: &mut I,
        _solution: &mut Solution<f64, State>,
    ) -> ControlFlag<f64, State>
    where
        I: Interpolation<f64, State> + ?Sized,
    {
        // A dynamics error met in any trial step ends the integration: the solver would
        // otherwise creep towards where it occurs with ever smaller accepted steps.
        let failed = self
            .detectors
            .first()
            .is_some_and(|d| d.watch.system.error.borrow().is_some());
        if failed || !y_curr.iter().all(|x| x.is_finite()) {
            return ControlFlag::Terminate;
        }
        for d in &mut self.detectors {
            // Non-terminal by configuration: each list collects every crossing.
            let before = d.found.t.len();
            let _ = d
                .search
                .solout(t_curr, t_prev, y_curr, y_prev, interpolator, &mut d.found);
            if d.found.t.len() > before
                && let Some((t, y)) = d.found.t.last_mut().zip(d.found.y.last_mut())
            {
                (*t, *y) = polish(d.watch, interpolator, (t_prev, t_curr), (*t, *y));
                if let EventKind::Extremum = d.watch.kind {
                    // Falling through zero from the step's start: a maximum.
                    self.maximum.push(d.watch.event(t_prev, y_prev) > 0.0);
                }
            }
        }
        // The earliest terminal crossing in this step ends the lift.
        let mut stop = t_curr;
        for (i, kind) in [(0, EventKind::End), (1, EventKind::Stop)] {
            let found = &self.detectors[i].found;
            if let Some((&t, y)) = found.t.last().zip(found.y.last())
                && t > t_prev
                && t <= stop
                && self.ended.is_none_or(|(_, te, _)| t < te)
            {
                stop = t;
                self.ended = Some((kind, t, *y));
            }
        }
        while self.next_sample as f64 * self.dt <= stop {
            let t = self.next_sample as f64 * self.dt;
            let y = if t == t_curr {
                *y_curr
            } else {
                match interpolator.interpolate(t) {
                    Ok(y) => y,
                    Err(_) => break,
                }
            };
            self.samples.push((t, y));
            self.next_sample += 1;
        }
        if self.ended.is_some() {
            ControlFlag::Terminate
        } else {
            ControlFlag::Continue
        }
    }
}

/// Refines a located zero of an event function on the step's dense output by the secant
/// method. The crate's Brent–Dekker search stops on the length of its last step, which can
/// leave the event function at ~1e-6 of its scale (θ off full extension by a microradian);
/// a few secant steps on the same interpolant bring it to rounding.
fn polish<M: OneDofModel, L: TorqueLaw, I: Interpolation<f64, State> + ?Sized>(
    watch: &Watch<'_, '_, M, L>,
    interpolator: &mut I,
    (t_prev, t_curr): (f64, f64),
    (t, y): (f64, State),
) -> (f64, State) {
    let g = |t: f64, i: &mut I| i.interpolate(t).ok().map(|y| (watch.event(t, &y), y));
    let (mut best, mut gb) = ((t, y), watch.event(t, &y));
    let (mut t0, mut g0) = (t, gb);
    let mut t1 = (t + 1e-6 * (t_curr - t_prev)).min(t_curr);
    let Some((mut g1, _)) = g(t1, interpolator) else {
        return best;
    };
    for _ in 0..8 {
        if g1 == g0 || !g1.is_finite() {
            break;
        }
        let t2 = (t1 - g1 * (t1 - t0) / (g1 - g0)).clamp(t_prev, t_curr);
        let Some((g2, y2)) = g(t2, interpolator) else {
            break;
        };
        if g2.abs() < gb.abs() {
            (best, gb) = ((t2, y2), g2);
        }
        if (t2 - t1).abs() <= 4.0 * f64::EPSILON * t2.abs().max(1.0) || g2 == 0.0 {
            break;
        }
        (t0, g0, t1, g1) = (t1, g1, t2, g2);
    }
    best
}

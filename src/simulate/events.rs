//! The lift's events, located on the solver's dense output, for either path (the
//! one-degree-of-freedom one and the general one): the end of the lift, the bar stopping
//! (failure), the bar velocity's extrema (zeros of the bar's acceleration) and, on the
//! general path, events of the user's. The sampling of the dense output lives here too, so
//! that both paths record a lift the same way.

use differential_equations::prelude::{ControlFlag, Interpolation};
use differential_equations::solout::{CrossingDirection, Event, EventConfig, EventSolout, Solout};
use differential_equations::solution::Solution;
use differential_equations::traits::State;

use crate::numeric::search::illinois;

/// An integrated state, read as a slice: a fixed-size array of the solver's, or a vector
/// where a law's own states lengthen it.
pub(super) trait Vector: State<f64> + Clone + AsRef<[f64]> + AsMut<[f64]> {}

impl<Y: State<f64> + Clone + AsRef<[f64]> + AsMut<[f64]>> Vector for Y {}

/// The lift's events, each a function whose zero the solver locates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum EventKind {
    /// The end of the lift (full extension, a height reached), rising through zero.
    End,
    /// The bar stops, falling through zero: the lift fails.
    Stop,
    /// The bar's acceleration, either way: a velocity maximum where it falls through zero,
    /// a minimum where it rises (one detector, so it is evaluated once per step).
    Extremum,
    /// The user's event function with this index, either way.
    User(usize),
}

impl EventKind {
    fn direction(self) -> CrossingDirection {
        match self {
            EventKind::End => CrossingDirection::Positive,
            EventKind::Stop => CrossingDirection::Negative,
            EventKind::Extremum | EventKind::User(_) => CrossingDirection::Both,
        }
    }
}

/// A system whose lift is watched: its event functions, and whether a dynamics error was
/// met (the solver's callbacks cannot return one, so the system records it).
pub(super) trait Watched<Y> {
    /// The event function of `kind` at (t, y).
    fn event(&self, kind: EventKind, t: f64, y: &Y) -> f64;
    /// The first dynamics error met, which ends the integration.
    fn error(&self) -> Option<crate::model::DynamicsError>;
    /// The outcome the user's event `i` ends the lift with, where it ends it.
    fn ends(&self, _i: usize) -> Option<super::Outcome> {
        None
    }
    /// The state's components no rate depends on (the work; on the general path the
    /// dependent coordinates and rates too, which every evaluation recomputes from the
    /// others): the columns of the Jacobian that are zero.
    fn inert(&self) -> Vec<usize>;
}

/// One event function of one lift.
pub(super) struct Watch<'r, S> {
    system: &'r S,
    kind: EventKind,
}

impl<'r, S> Watch<'r, S> {
    /// The detectors of a lift: the end, the stop, the extremum, then `users` of the user's.
    pub(super) fn all(system: &'r S, users: usize) -> Vec<Self> {
        [EventKind::End, EventKind::Stop, EventKind::Extremum]
            .into_iter()
            .chain((0..users).map(EventKind::User))
            .map(|kind| Watch { system, kind })
            .collect()
    }
}

impl<Y: Vector, S: Watched<Y>> Event<f64, Y> for Watch<'_, S> {
    fn config(&self) -> EventConfig {
        EventConfig::new(self.kind.direction(), None)
    }

    fn event(&self, t: f64, y: &Y) -> f64 {
        self.system.event(self.kind, t, y)
    }
}

/// One event: the crate's detector, the event function, and the points located so far.
struct Detector<'w, 'r, S: Watched<Y>, Y: Vector> {
    search: EventSolout<'w, f64, Y, Watch<'r, S>>,
    watch: &'w Watch<'r, S>,
    found: Solution<f64, Y>,
    /// For each located point, whether the function fell through zero there (for an
    /// extremum: a maximum).
    falling: Vec<bool>,
}

/// A located event: its kind, when, the state, and whether its function fell through zero.
pub(super) type Located<Y> = (EventKind, f64, Y, bool);

/// The output: dense samples, and each event's located points in its own list (the crate's
/// event search appends to a `Solution`).
pub(super) struct Recorder<'w, 'r, S: Watched<Y>, Y: Vector> {
    detectors: Vec<Detector<'w, 'r, S, Y>>,
    /// The next sample's index: it falls at index × dt, without summing rounding errors.
    next_sample: usize,
    dt: f64,
    samples: Vec<(f64, Y)>,
    /// The terminal event that ended the lift, and when.
    ended: Option<(EventKind, f64, Y)>,
}

impl<'w, 'r, S: Watched<Y>, Y: Vector> Recorder<'w, 'r, S, Y> {
    /// A recorder of `watches` (from `Watch::all`) over [0, tf], sampling every `dt`.
    pub(super) fn new(watches: &'w [Watch<'r, S>], tf: f64, dt: f64) -> Self {
        Recorder {
            detectors: watches
                .iter()
                .map(|watch| Detector {
                    search: EventSolout::new(watch, 0.0, tf),
                    watch,
                    found: Solution::new(),
                    falling: Vec::new(),
                })
                .collect(),
            next_sample: 0,
            dt,
            samples: Vec::new(),
            ended: None,
        }
    }

    /// The terminal event that ended the lift, when and where.
    pub(super) fn ended(&self) -> Option<(EventKind, f64, Y)> {
        self.ended.clone()
    }

    /// Every located point of every detector (the terminal ones' too), in time order per
    /// kind.
    pub(super) fn located(&self) -> impl Iterator<Item = Located<Y>> + '_ {
        self.detectors.iter().flat_map(|d| {
            d.found
                .iter()
                .zip(&d.falling)
                .map(move |((t, y), falling)| (d.watch.kind, *t, y.clone(), *falling))
        })
    }

    /// The dense-output samples, every `dt` from the start.
    pub(super) fn samples(&self) -> &[(f64, Y)] {
        &self.samples
    }

    fn is_terminal(&self, kind: EventKind) -> bool {
        match kind {
            EventKind::End | EventKind::Stop => true,
            EventKind::Extremum => false,
            EventKind::User(i) => self.detectors[0].watch.system.ends(i).is_some(),
        }
    }
}

// By reference, so that the recorder is read after the solve.
impl<S: Watched<Y>, Y: Vector> Solout<f64, Y> for &mut Recorder<'_, '_, S, Y> {
    fn solout<I>(
        &mut self,
        t_curr: f64,
        t_prev: f64,
        y_curr: &Y,
        y_prev: &Y,
        interpolator: &mut I,
        _solution: &mut Solution<f64, Y>,
    ) -> ControlFlag<f64, Y>
    where
        I: Interpolation<f64, Y> + ?Sized,
    {
        // A dynamics error met in any trial step ends the integration: the solver would
        // otherwise creep towards where it occurs with ever smaller accepted steps.
        let failed = self
            .detectors
            .first()
            .is_some_and(|d| d.watch.system.error().is_some());
        if failed || !y_curr.as_ref().iter().all(|x| x.is_finite()) {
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
                (*t, *y) = polish(d.watch, interpolator, (t_prev, t_curr), (*t, y.clone()));
                // Falling through zero from the step's start.
                d.falling.push(d.watch.event(t_prev, y_prev) > 0.0);
            }
        }
        let stop = self.earliest_terminal(t_prev, t_curr);
        while self.next_sample as f64 * self.dt <= stop {
            let t = self.next_sample as f64 * self.dt;
            let y = if t == t_curr {
                y_curr.clone()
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

impl<S: Watched<Y>, Y: Vector> Recorder<'_, '_, S, Y> {
    /// The earliest terminal crossing in the step (t_prev, t_curr] ends the lift; returns
    /// where sampling stops. The end wins a tie with the bar stopping: where the bar's
    /// velocity reaches zero exactly at full extension, the lift is complete.
    fn earliest_terminal(&mut self, t_prev: f64, t_curr: f64) -> f64 {
        let mut stop = t_curr;
        for i in 0..self.detectors.len() {
            let kind = self.detectors[i].watch.kind;
            if !self.is_terminal(kind) {
                continue;
            }
            let found = &self.detectors[i].found;
            let Some((&t, y)) = found.t.last().zip(found.y.last()) else {
                continue;
            };
            // The bar stopping where the end's function is zero to within 1e-9 (rad or m) is
            // the end: at full extension the bar's velocity reaches zero with it, in this
            // step or the next.
            let system = self.detectors[i].watch.system;
            let kind = if kind == EventKind::Stop && system.event(EventKind::End, t, y) >= -1e-9 {
                EventKind::End
            } else {
                kind
            };
            let tie = 1e-9 * t.abs().max(1.0);
            let beats = |(k, te, _): &(EventKind, f64, Y)| {
                t < *te && !(*k == EventKind::End && kind == EventKind::Stop && *te - t <= tie)
            };
            if t > t_prev && t <= stop && self.ended.as_ref().is_none_or(beats) {
                stop = t;
                self.ended = Some((kind, t, y.clone()));
            }
        }
        stop
    }
}

/// Refines a located zero of an event function on the step's dense output. The crate's
/// Brent–Dekker search stops on the length of its last step, which can leave the event
/// function at ~1e-6 of its scale (θ off full extension by a microradian), or, where the
/// function is nearly flat (a shallow velocity dip, its peak and minimum close together),
/// milliseconds from its root. Where the function changes sign over the step, the Illinois
/// method on the same interpolant brackets the root to rounding; otherwise a few secant
/// steps from the located point.
fn polish<Y: Vector, S: Watched<Y>, I: Interpolation<f64, Y> + ?Sized>(
    watch: &Watch<'_, S>,
    interpolator: &mut I,
    (t_prev, t_curr): (f64, f64),
    (t, y): (f64, Y),
) -> (f64, Y) {
    let g = |t: f64, i: &mut I| i.interpolate(t).ok().map(|y| (watch.event(t, &y), y));
    let ends = (g(t_prev, interpolator), g(t_curr, interpolator));
    if let (Some((g0, _)), Some((g1, _))) = ends
        && g0 * g1 < 0.0
    {
        let width = 4.0 * f64::EPSILON * t_curr.abs().max(1.0);
        let root = illinois(
            |t| Ok::<_, ()>(g(t, interpolator).map_or(f64::NAN, |(v, _)| v)),
            (t_prev, t_curr),
            (g0, g1),
            width,
        );
        if let Ok(Some(r)) = root
            && let Some((_, y)) = g(r, interpolator)
        {
            return (r, y);
        }
    }
    let gb = watch.event(t, &y);
    let (mut best, mut gb) = ((t, y), gb);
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

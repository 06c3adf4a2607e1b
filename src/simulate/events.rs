//! The lift's events, located on the solver's dense output, for either path (the
//! one-degree-of-freedom one and the general one): the end of the lift, the bar stopping
//! (failure), the bar velocity's extrema (zeros of the bar's acceleration) and, on the
//! general path, events of the user's. The sampling of the dense output lives here too, so
//! that both paths record a lift the same way, and the handling of a piecewise law's
//! switches: its branches held between them, each step that crosses one taken again to end
//! on it, and the integration restarted there on the other branch.

use std::cell::Cell;

use differential_equations::prelude::{ControlFlag, Interpolation};
use differential_equations::solout::Solout;
use differential_equations::solution::Solution;
use differential_equations::traits::State;

use crate::actuation::Branches;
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
    /// Whether a change of the function from `before` to `after` is this event's crossing:
    /// rising to zero or past it for the end, falling to zero or past it for the stop (a
    /// step ending at zero, of either sign, is the event: the next step, starting there, no
    /// longer sees it), a change of sign either way for the others.
    fn crosses(self, before: f64, after: f64) -> bool {
        match self {
            EventKind::End => before < 0.0 && after >= 0.0,
            EventKind::Stop => before > 0.0 && after <= 0.0,
            EventKind::Extremum | EventKind::User(_) => before.signum() != after.signum(),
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
    /// How many switching functions the law has (`TorqueLaw::switches`).
    fn switches(&self) -> usize {
        0
    }
    /// The law's switching functions at (t, y), into `g`; NaN where the state gives none.
    fn switching(&self, _t: f64, _y: &Y, g: &mut [f64]) {
        g.fill(f64::NAN);
    }
    /// Holds the law's branches on the sides given from now on (`None`: each evaluation on
    /// the branches its own state falls on).
    fn hold(&self, _branches: Option<Branches>) {}
}

/// How far apart (s) two instants near `t` may be and still be one: a step asked to land on
/// a switch, and the switch, within rounding of the step's sum.
pub(super) fn instant_tolerance(t: f64) -> f64 {
    1e-12 * t.abs().max(1.0)
}

/// The most restarts at a switch of the law's one lift may take: past them (a switching
/// function that hovers at zero), the branches are no longer held, and the solver follows
/// each join with its step size as it would without them.
const MAX_SWITCH_RESTARTS: usize = 200;

/// One event's detector: its function's value at the last step's end, the points located
/// so far, each with whether the function fell through zero there (for an extremum: a
/// maximum), and whether the last of them was located in the step at hand.
struct Detector<Y> {
    kind: EventKind,
    last: Option<f64>,
    found: Vec<(f64, Y, bool)>,
    fresh: bool,
}

/// A located event: its kind, when, the state, and whether its function fell through zero.
pub(super) type Located<Y> = (EventKind, f64, Y, bool);

/// The law's switches while the integration holds its branches: the sides held, the
/// switching functions at the last step's end, the restarts so far, and the switch the
/// solver is stepping to (its index and time).
struct Switches {
    held: Branches,
    last: Vec<f64>,
    now: Vec<f64>,
    /// The functions at the middle of the step at hand, and at the trial points of a
    /// switch's search.
    mid: Vec<f64>,
    trial: Vec<f64>,
    restarts: usize,
    landing: Option<(usize, f64)>,
}

/// The output: dense samples and each event's located points, the law's branches held
/// between its switches.
pub(super) struct Recorder<'r, S, Y> {
    system: &'r S,
    detectors: Vec<Detector<Y>>,
    switches: Option<Switches>,
    /// The step the solver is to take from a restart (read by `Restarting`).
    next_step: &'r Cell<Option<f64>>,
    /// The next sample's index: it falls at index × dt, without summing rounding errors.
    next_sample: usize,
    dt: f64,
    samples: Vec<(f64, Y)>,
    /// The terminal event that ended the lift, and when.
    ended: Option<(EventKind, f64, Y)>,
}

impl<'r, S: Watched<Y>, Y: Vector> Recorder<'r, S, Y> {
    /// A recorder of the end, the stop, the extremum and `users` events of the user's,
    /// sampling every `dt` from the start. Where the law has switches, their branches are held
    /// from the start state `y0`'s sides (a switching function at zero on its positive
    /// side: the first step moves it to the side the motion takes).
    pub(super) fn new(
        system: &'r S,
        users: usize,
        y0: &Y,
        dt: f64,
        next_step: &'r Cell<Option<f64>>,
    ) -> Self {
        let detectors = [EventKind::End, EventKind::Stop, EventKind::Extremum]
            .into_iter()
            .chain((0..users).map(EventKind::User))
            .map(|kind| Detector {
                kind,
                last: None,
                found: Vec::new(),
                fresh: false,
            })
            .collect();
        let n = system.switches();
        let switches = (n > 0).then(|| {
            let mut last = vec![0.0; n];
            system.switching(0.0, y0, &mut last);
            Switches {
                held: Branches::of(&last),
                mid: last.clone(),
                trial: last.clone(),
                now: last.clone(),
                last,
                restarts: 0,
                landing: None,
            }
        });
        system.hold(switches.as_ref().map(|s| s.held));
        Recorder {
            system,
            detectors,
            switches,
            next_step,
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
                .map(move |(t, y, falling)| (d.kind, *t, y.clone(), *falling))
        })
    }

    /// The dense-output samples, every `dt` from the start.
    pub(super) fn samples(&self) -> &[(f64, Y)] {
        &self.samples
    }

    /// The branches are no longer held: the system evaluates each state on its own.
    pub(super) fn release(&mut self) {
        self.switches = None;
        self.system.hold(None);
    }

    fn is_terminal(&self, kind: EventKind) -> bool {
        match kind {
            EventKind::End | EventKind::Stop => true,
            EventKind::Extremum => false,
            EventKind::User(i) => self.system.ends(i).is_some(),
        }
    }

    /// The earliest switch the step (t_prev, t_curr] crosses, the switching function that
    /// left its held side, located on the dense output: its index and time. Each function
    /// is read at the step's end and its middle, and where the parabola through its values
    /// at the start, the middle and the end dips across zero, at the dip too: one that
    /// leaves its side and comes back within the step would otherwise go unseen, its
    /// branch's formula integrated past its join with nothing to show for it.
    fn switch_in<I: Interpolation<f64, Y> + ?Sized>(
        &mut self,
        (t_prev, t_curr): (f64, f64),
        y_curr: &Y,
        interpolator: &mut I,
    ) -> Option<(usize, f64)> {
        let sw = self.switches.as_mut()?;
        let system = self.system;
        let (h, t_mid) = (t_curr - t_prev, 0.5 * (t_prev + t_curr));
        match interpolator.interpolate(t_mid) {
            Ok(y) => system.switching(t_mid, &y, &mut sw.mid),
            Err(_) => sw.mid.fill(f64::NAN),
        }
        system.switching(t_curr, y_curr, &mut sw.now);
        let mut first: Option<(usize, f64)> = None;
        let g = &mut sw.trial;
        for k in 0..sw.now.len() {
            let (g0, gm, g1) = (sw.last[k], sw.mid[k], sw.now[k]);
            // Which side of zero the branch held is on, and whether a value is off it.
            let side = if sw.held.positive(k) { 1.0 } else { -1.0 };
            let off = |v: f64| side * v < 0.0;
            if g0.is_nan() {
                continue;
            }
            let mut at = |t: f64, y: &Y| {
                system.switching(t, y, g);
                g[k]
            };
            // The first point seen off the held side, and a point before it on the side.
            let start = (t_prev, g0);
            let middle = if gm.is_finite() { (t_mid, gm) } else { start };
            let (before, after) = if off(gm) {
                (start, (t_mid, gm))
            } else if off(g1) {
                (middle, (t_curr, g1))
            } else if let Some(s) = dip(g0, gm, g1, side) {
                let t = t_prev + s * h;
                let v = interpolator.interpolate(t).map_or(f64::NAN, |y| at(t, &y));
                if !off(v) {
                    continue;
                }
                (if s > 0.5 { middle } else { start }, (t, v))
            } else {
                continue;
            };
            // Not strictly on its held side at the step's start already (at zero there, or
            // back across after touching zero at a restart): the other branch from the start.
            if !off(-g0) {
                return Some((k, t_prev));
            }
            if first.is_some_and(|f| f.1 <= before.0) {
                continue;
            }
            let root = dense_root(interpolator, (before.0, after.0), (before.1, after.1), at);
            if let Some(t) = root
                && first.is_none_or(|f| t < f.1)
            {
                first = Some((k, t));
            }
        }
        first
    }

    /// Switch `k` crossed at (t, y): its branch flipped there, the switching functions
    /// read afresh. Past `MAX_SWITCH_RESTARTS`, the branches are released instead.
    fn flip(&mut self, k: usize, t: f64, y: &Y) {
        let Some(sw) = self.switches.as_mut() else {
            return;
        };
        sw.restarts += 1;
        if sw.restarts > MAX_SWITCH_RESTARTS {
            self.release();
            return;
        }
        sw.held = sw.held.flipped(k);
        self.system.switching(t, y, &mut sw.last);
        self.system.hold(Some(sw.held));
    }
}

// By reference, so that the recorder is read after the solve.
impl<S: Watched<Y>, Y: Vector> Solout<f64, Y> for &mut Recorder<'_, S, Y> {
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
        if self.system.error().is_some() || !y_curr.as_ref().iter().all(|x| x.is_finite()) {
            return ControlFlag::Terminate;
        }
        // The solver's call at the start (or at a restart) has no step to look at.
        if t_curr <= t_prev {
            for d in &mut self.detectors {
                d.last = Some(self.system.event(d.kind, t_curr, y_curr));
            }
            return ControlFlag::Continue;
        }
        // A step that crossed a switch followed the branch it left past it: it is taken again
        // from its start, to end at the switch, and the integration restarts there on the
        // other branch (the dense output alone would carry its lower order into the state).
        let landed = match self.switches.as_mut().and_then(|sw| sw.landing.take()) {
            Some((k, t)) if t_curr >= t - instant_tolerance(t) => Some(k),
            _ => None,
        };
        if landed.is_none()
            && let Some((k, t)) = self.switch_in((t_prev, t_curr), y_curr, interpolator)
        {
            if t - t_prev <= instant_tolerance(t) {
                // At the step's start already (a function at zero there, held on the side
                // the motion does not take): the other branch from the start.
                self.flip(k, t_prev, y_prev);
            } else if let Some(sw) = self.switches.as_mut() {
                sw.landing = Some((k, t));
                self.next_step.set(Some(t - t_prev));
            }
            return ControlFlag::ModifyState(t_prev, y_prev.clone());
        }
        let system = self.system;
        for d in &mut self.detectors {
            let before = d
                .last
                .unwrap_or_else(|| system.event(d.kind, t_prev, y_prev));
            let after = system.event(d.kind, t_curr, y_curr);
            d.last = Some(after);
            d.fresh = false;
            if !d.kind.crosses(before, after) {
                continue;
            }
            if let Some(point) = locate(
                system,
                d.kind,
                interpolator,
                (t_prev, t_curr),
                (before, after),
            ) {
                d.found.push((point.0, point.1, before > 0.0));
                d.fresh = true;
            }
        }
        let stop = self.earliest_terminal(t_curr);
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
            return ControlFlag::Terminate;
        }
        if let Some(k) = landed {
            self.flip(k, t_curr, y_curr);
            return ControlFlag::ModifyState(t_curr, y_curr.clone());
        }
        if let Some(sw) = self.switches.as_mut() {
            std::mem::swap(&mut sw.last, &mut sw.now);
        }
        ControlFlag::Continue
    }
}

impl<S: Watched<Y>, Y: Vector> Recorder<'_, S, Y> {
    /// The earliest terminal crossing located in the step [t_prev, t_curr] ends the lift (one
    /// at t_prev itself too: the bar stopping at a switch, where the step that landed there
    /// left its function within rounding of zero); returns where sampling stops. The end
    /// wins a tie with the bar stopping: where the bar's velocity reaches zero exactly at
    /// full extension, the lift is complete.
    fn earliest_terminal(&mut self, t_curr: f64) -> f64 {
        let mut stop = t_curr;
        for i in 0..self.detectors.len() {
            let kind = self.detectors[i].kind;
            if !self.is_terminal(kind) {
                continue;
            }
            let d = &self.detectors[i];
            let Some((t, y, _)) = d.found.last().filter(|_| d.fresh) else {
                continue;
            };
            let t = *t;
            // The bar stopping where the end's function is zero to within 1e-9 (rad or m) is
            // the end: at full extension the bar's velocity reaches zero with it, in this
            // step or the next.
            let kind =
                if kind == EventKind::Stop && self.system.event(EventKind::End, t, y) >= -1e-9 {
                    EventKind::End
                } else {
                    kind
                };
            let tie = 1e-9 * t.abs().max(1.0);
            let beats = |(k, te, _): &(EventKind, f64, Y)| {
                t < *te && !(*k == EventKind::End && kind == EventKind::Stop && *te - t <= tie)
            };
            if t <= stop && self.ended.as_ref().is_none_or(beats) {
                stop = t;
                self.ended = Some((kind, t, y.clone()));
            }
        }
        stop
    }
}

/// Where, as a fraction of the step, the parabola through a switching function's values
/// `g0`, `gm` and `g1` at the step's start, middle and end dips across zero from the `side`
/// (+1 or −1) the three lie on, if it does.
fn dip(g0: f64, gm: f64, g1: f64, side: f64) -> Option<f64> {
    let (a, b) = (2.0 * g0 - 4.0 * gm + 2.0 * g1, -3.0 * g0 + 4.0 * gm - g1);
    // Curving back towards zero, with its extremum inside the step and across zero.
    (side * a > 0.0)
        .then(|| -b / (2.0 * a))
        .filter(|s| *s > 0.0 && *s < 1.0 && side * (g0 - b * b / (4.0 * a)) < 0.0)
}

/// The zero of the event function of `kind` in the step (t_prev, t_end), over which it
/// changes sign from `before` to `after`, and the state there.
fn locate<S: Watched<Y>, Y: Vector, I: Interpolation<f64, Y> + ?Sized>(
    system: &S,
    kind: EventKind,
    interpolator: &mut I,
    (t_prev, t_end): (f64, f64),
    (before, after): (f64, f64),
) -> Option<(f64, Y)> {
    let t = dense_root(interpolator, (t_prev, t_end), (before, after), |t, y| {
        system.event(kind, t, y)
    })?;
    interpolator.interpolate(t).ok().map(|y| (t, y))
}

/// The zero of `g` in (a, b), over which it changes sign from `ga` to `gb`, read on the
/// state the step's dense output gives at each trial instant (NaN where it gives none), by
/// the Illinois method to rounding: the function's scale does not matter, the bracket always
/// holds the root.
fn dense_root<Y: Vector, I: Interpolation<f64, Y> + ?Sized>(
    interpolator: &mut I,
    (a, b): (f64, f64),
    (ga, gb): (f64, f64),
    mut g: impl FnMut(f64, &Y) -> f64,
) -> Option<f64> {
    let width = 4.0 * f64::EPSILON * b.abs().max(1.0);
    let at = |t: f64| {
        let y = interpolator.interpolate(t);
        Ok::<_, ()>(y.map_or(f64::NAN, |y| g(t, &y)))
    };
    illinois(at, (a, b), (ga, gb), width).ok().flatten()
}

#[cfg(test)]
mod tests {
    use super::EventKind;

    #[test]
    fn a_step_ending_at_zero_is_the_end_or_the_stop() {
        assert!(EventKind::Stop.crosses(0.3, 0.0) && EventKind::Stop.crosses(0.3, -0.0));
        assert!(EventKind::Stop.crosses(0.3, -0.1));
        assert!(!EventKind::Stop.crosses(0.0, -0.1) && !EventKind::Stop.crosses(-0.1, 0.3));
        assert!(EventKind::End.crosses(-0.3, -0.0) && EventKind::End.crosses(-0.3, 0.0));
        assert!(!EventKind::End.crosses(0.0, 0.2) && !EventKind::End.crosses(0.2, -0.1));
        assert!(EventKind::Extremum.crosses(0.2, -0.1) && EventKind::User(0).crosses(-0.2, 0.1));
        assert!(!EventKind::Extremum.crosses(0.2, 0.0));
    }
}

//! The integration both paths share: DOP853 or Radau5 with the event detectors on its dense
//! output, then the lift assembled from the located events and the samples, each path
//! turning its integrated states into its own kind of sample.

use std::cell::Cell;

use differential_equations::interpolate::Interpolation;
use differential_equations::ode::OrdinaryNumericalMethod;
use differential_equations::prelude::{
    Error, Evals, ExplicitRungeKutta, IVP, ODE, Solution, Status,
};

use super::events::{EventKind, Recorder, Vector, Watched, instant_tolerance};
use super::radau::Radau5;
use super::{Instant, Lift, Method, Options, Outcome, SimulationError};
use crate::actuation::{Branches, TorqueLaw};
use crate::model::DynamicsError;

/// The most steps one lift may take: ten times the stiff three-link lift's by DOP853, so
/// that a lift running into a singular posture stops in a fraction of a second.
const MAX_STEPS: usize = 100_000;

/// `system` from `y0` at t = 0 towards `tf` by `method`, the recorder watching every step.
fn solve<S, Y, T>(
    system: &S,
    y0: &Y,
    tf: f64,
    recorder: &mut Recorder<'_, S, Y>,
    next_step: &Cell<Option<f64>>,
    method: T,
) -> Result<Solution<f64, Y>, Error<f64, Y>>
where
    S: ODE<f64, Y> + Watched<Y>,
    Y: Vector,
    T: OrdinaryNumericalMethod<f64, Y> + Interpolation<f64, Y>,
{
    IVP::ode(system, 0.0, tf, y0.clone())
        .solout(recorder)
        .method(Restarting {
            method,
            first_h: None,
            next_step,
            resume: None,
        })
        .solve()
}

/// A method whose integration the recorder may restart part-way, at a switch of the law's:
/// a restart steps by what the recorder asks (`next_step`: to land on the switch), or else
/// goes on with the step size the method had reached before, instead of the first step's.
struct Restarting<'c, T> {
    method: T,
    /// The step the method chose at its first start (none before it). The crate's DOP853
    /// keeps it as its first step for every later start and refuses a start nearer the end
    /// than that, so a restart is started towards twice that far, past rounding (the solve
    /// still stops every step at the end).
    first_h: Option<f64>,
    next_step: &'c Cell<Option<f64>>,
    /// The step size reached before a step the recorder asked for, and where that step
    /// was to end: the restart there goes on with it.
    resume: Option<(f64, f64)>,
}

impl<Y: Vector, T: OrdinaryNumericalMethod<f64, Y>> OrdinaryNumericalMethod<f64, Y>
    for Restarting<'_, T>
{
    fn init<F>(&mut self, ode: &F, t0: f64, tf: f64, y0: &Y) -> Result<Evals, Error<f64, Y>>
    where
        F: ODE<f64, Y> + ?Sized,
    {
        let reached = self.first_h.is_some().then(|| self.method.h());
        let towards = self.first_h.map_or(tf, |h| tf.max(t0 + 2.0 * h));
        let evals = self.method.init(ode, t0, towards, y0)?;
        self.first_h.get_or_insert(self.method.h());
        let asked = self.next_step.take();
        // A restart where the asked step was to end (it may have fallen short of there).
        let resumed = self
            .resume
            .take()
            .filter(|(end, _)| (t0 - end).abs() <= instant_tolerance(t0))
            .map(|(_, h)| h);
        if let (Some(step), Some(h)) = (asked, reached) {
            self.resume = Some((t0 + step, h));
        }
        let h = asked.or(resumed).or(reached);
        if let Some(h) = h.filter(|h| *h > 0.0) {
            self.method.set_h(h.min(tf - t0));
        }
        Ok(evals)
    }

    fn step<F>(&mut self, ode: &F) -> Result<Evals, Error<f64, Y>>
    where
        F: ODE<f64, Y> + ?Sized,
    {
        self.method.step(ode)
    }

    fn t(&self) -> f64 {
        self.method.t()
    }

    fn y(&self) -> &Y {
        self.method.y()
    }

    fn t_prev(&self) -> f64 {
        self.method.t_prev()
    }

    fn y_prev(&self) -> &Y {
        self.method.y_prev()
    }

    fn h(&self) -> f64 {
        self.method.h()
    }

    fn set_h(&mut self, h: f64) {
        self.method.set_h(h)
    }

    fn status(&self) -> &Status<f64, Y> {
        self.method.status()
    }

    fn set_status(&mut self, status: Status<f64, Y>) {
        self.method.set_status(status)
    }
}

impl<Y: Vector, T: Interpolation<f64, Y>> Interpolation<f64, Y> for Restarting<'_, T> {
    fn interpolate(&mut self, t: f64) -> Result<Y, Error<f64, Y>> {
        self.method.interpolate(t)
    }
}

/// The first step of a lift whose law has states of its own (s): their rates at the start
/// say little of how fast they change once the chain moves (an elastic tendon starts in
/// balance, its rate zero), so the solver's own guess from the start's derivative could step
/// far past the fast dynamics of the first instants.
const FIRST_STEP_WITH_LAW_STATES_S: f64 = 1e-5;

/// The state a lift starts from: the motion's components, then the law's own states at the
/// start's rest at the posture `q`.
pub(super) fn with_law_states<L: TorqueLaw>(
    law: &L,
    motion: &[f64],
    q: &[f64],
) -> Result<Vec<f64>, DynamicsError> {
    let mut y0 = motion.to_vec();
    y0.resize(motion.len() + law.states(), 0.0);
    law.start_states(0.0, q, &mut y0[motion.len()..])?;
    Ok(y0)
}

/// The lift from `y0` to its terminal event. `users` are the user's event functions' names
/// (the system says which end the lift, and how); `law_states` how many of the state's
/// components are the law's own; `sample` turns a state into the path's sample.
pub(super) fn integrate<S, Y, I>(
    system: &S,
    y0: Y,
    options: &Options,
    users: &[&str],
    law_states: usize,
    sample: impl Fn(f64, &Y) -> Result<I, DynamicsError>,
) -> Result<Lift<I>, SimulationError>
where
    S: ODE<f64, Y> + Watched<Y>,
    Y: Vector,
    I: Instant,
{
    let h0 = if law_states > 0 {
        FIRST_STEP_WITH_LAW_STATES_S
    } else {
        0.0
    };
    if system.switches() > Branches::MAX {
        return Err(DynamicsError::Unsupported {
            why: "a torque law has at most 64 switching functions (actuation::Branches::MAX)",
        }
        .into());
    }
    let tf = options.max_duration_s;
    let next_step = Cell::new(None);
    let mut recorder = Recorder::new(system, users.len(), &y0, options.sample_dt_s, &next_step);
    let solved = match options.method {
        Method::Dop853 => solve(
            system,
            &y0,
            tf,
            &mut recorder,
            &next_step,
            ExplicitRungeKutta::dop853()
                .rtol(options.rtol)
                .atol(options.atol)
                .h0(h0)
                .max_steps(MAX_STEPS),
        ),
        Method::Radau5 => solve(
            system,
            &y0,
            tf,
            &mut recorder,
            &next_step,
            Radau5::new(options.rtol, options.atol, h0, MAX_STEPS, &y0).ignoring(system.inert()),
        ),
    };
    // The samples and events are read on the branches their own states fall on.
    recorder.release();
    if let Some(e) = system.error() {
        return Err(e.into());
    }
    let solution = solved.map_err(|e| match e {
        Error::MaxSteps { t, .. } => SimulationError::Stalled {
            t_s: t,
            why: "no progress in the most steps a lift may take",
        },
        Error::StepSize { t, .. } => SimulationError::Stalled {
            t_s: t,
            why: "the step shrank to nothing",
        },
        e => SimulationError::Solver(format!("{e:?}")),
    })?;
    let Some((kind, t_end, y_end)) = recorder.ended() else {
        return Err(match solution.status {
            Status::Complete => SimulationError::TooLong(tf),
            _ => SimulationError::Solver("the solver ended without reaching an event".into()),
        });
    };
    let before_end = |t: f64| t < t_end;
    // The extrema before the end, maxima or minima.
    let extrema = |maximum: bool| -> Result<Vec<I>, DynamicsError> {
        recorder
            .located()
            .filter(|&(k, t, _, falling)| {
                k == EventKind::Extremum && before_end(t) && falling == maximum
            })
            .map(|(_, t, y, _)| sample(t, &y))
            .collect()
    };
    let mut events: Vec<(String, I)> = Vec::new();
    for (k, t, y, _) in recorder.located() {
        if let EventKind::User(i) = k
            && (t <= t_end)
        {
            events.push((users[i].to_string(), sample(t, &y)?));
        }
    }
    events.sort_by(|a, b| a.1.t_s().total_cmp(&b.1.t_s()));
    let end = sample(t_end, &y_end)?;
    let mut samples: Vec<I> = recorder
        .samples()
        .iter()
        .filter(|(t, _)| before_end(*t))
        .map(|(t, y)| sample(*t, y))
        .collect::<Result<_, _>>()?;
    samples.push(end.clone());
    Ok(Lift {
        outcome: match kind {
            EventKind::End => Outcome::Completed,
            // Only a user's event that ends the lift is terminal.
            EventKind::User(i) => system.ends(i).unwrap_or(Outcome::Failed),
            _ => Outcome::Failed,
        },
        end,
        maxima: extrema(true)?,
        minima: extrema(false)?,
        events,
        samples,
        steps: solution.steps.accepted,
        evaluations: solution.evals.function,
    })
}

//! The maximal lift: the heaviest bar a torque law at full effort still presses to full
//! extension, by bisection on the bar's mass over simulated lifts.

use thiserror::Error;

use crate::models::two_link_press::Params;
use crate::numeric::search::{Stop, Width, bisect};
use crate::params::{Overrides, ParamsError, Scenario, short};
use crate::simulate::{Lift, SimulationError};

/// The least and greatest half-bar masses searched (kg): the range `Overrides` accepts.
pub const LOAD_RANGE_KG: (f64, f64) = (0.5, 300.0);

/// The bisection's relative width: the found mass completes and one 0.05 % heavier fails,
/// so the boundary is known to better than the 0.1 % the tests hold it to.
pub const LOAD_RELATIVE_WIDTH: f64 = 5e-4;

/// The heaviest half bar that completes, with its lift (a `Lift`, or whatever the search's
/// lifts are), and the lightest one found to fail.
#[derive(Debug, Clone, PartialEq)]
pub struct MaxLift<T = Lift> {
    pub bar_half_mass_kg: f64,
    pub fails_from_kg: f64,
    pub lift: T,
}

/// Why no maximal lift was found.
#[derive(Debug, Error)]
pub enum MaxLiftError {
    #[error(transparent)]
    Params(#[from] ParamsError),
    #[error(transparent)]
    Simulation(#[from] SimulationError),
    #[error(transparent)]
    Effort(#[from] super::EffortError),
    #[error(
        "even a half bar of {} kg does not complete ({outcome}): the law is too weak for this posture and grip",
        short(LOAD_RANGE_KG.0)
    )]
    TooWeak { outcome: &'static str },
    #[error(
        "a half bar of {} kg still completes: the law is stronger than any load searched",
        short(LOAD_RANGE_KG.1)
    )]
    TooStrong,
    #[error("the boundary cannot be located to {LOAD_RELATIVE_WIDTH} in f64")]
    Resolution,
    #[error(
        "`{name}` (--{flag} or a --params file) is link 2's {what} with the half bar in it, and \
         the search for the heaviest bar varies the bar: leave link 2's mass, centre of mass \
         and inertia to the anthropometry (--body-mass-kg, --stature-m, --l2-m), which adds \
         each bar tried",
        flag = .name.replace('_', "-")
    )]
    LinkTwoGiven {
        name: &'static str,
        what: &'static str,
    },
}

/// Whether the search can vary the bar under `overrides`: not if they give link 2's mass,
/// centre of mass or inertia, which hold the half bar and would stay fixed as it changes.
pub fn bar_free(overrides: &Overrides) -> Result<(), MaxLiftError> {
    let given = [
        ("m2_kg", "mass", overrides.m2_kg),
        ("lc2_m", "centre of mass", overrides.lc2_m),
        ("i2_kg_m2", "inertia", overrides.i2_kg_m2),
    ];
    match given.into_iter().find(|(_, _, v)| v.is_some()) {
        Some((name, what, _)) => Err(MaxLiftError::LinkTwoGiven { name, what }),
        None => Ok(()),
    }
}

impl MaxLiftError {
    /// Whether the lift neither completed nor stopped within the longest duration.
    fn too_long(&self) -> bool {
        matches!(
            self,
            MaxLiftError::Simulation(SimulationError::TooLong(_))
                | MaxLiftError::Effort(super::EffortError::Simulation(SimulationError::TooLong(_)))
        )
    }
}

/// The maximal lift of the scenario under `overrides` (whose bar mass is the variable), with
/// `lift_at(scenario, params)` the lift at one load; a lift that takes longer than its
/// longest duration counts as not completing. Completing is taken to be monotone in
/// the load (heavier never completes where lighter failed); both ends of the final bracket
/// are simulated, so the answer completes and the next heavier mass fails, and the answer's
/// lift is the one the search ran.
pub fn max_lift<T: AsRef<Lift>, E>(
    base: &Scenario,
    overrides: &Overrides,
    lift_at: impl Fn(&Scenario, &Params) -> Result<T, E>,
) -> Result<MaxLift<T>, MaxLiftError>
where
    MaxLiftError: From<E>,
{
    bar_free(overrides)?;
    // The heaviest lift that completed so far: the bracket's lower end at the finish.
    let best: std::cell::RefCell<Option<(f64, T)>> = std::cell::RefCell::new(None);
    let completes = |m: f64| -> Result<bool, MaxLiftError> {
        let o = Overrides {
            bar_half_mass_kg: Some(m),
            ..*overrides
        };
        let (s, p) = o.apply(base)?;
        // A lift still on its way up at the longest duration (a bar creeping through its
        // sticking region, just short of stalling) has not completed.
        let lift = match lift_at(&s, &p).map_err(MaxLiftError::from) {
            Err(e) if e.too_long() && m == LOAD_RANGE_KG.0 => {
                return Err(MaxLiftError::TooWeak {
                    outcome: "still rising at the longest duration",
                });
            }
            Err(e) if e.too_long() => return Ok(false),
            r => r?,
        };
        let lift_ref = lift.as_ref();
        let done = lift_ref.completed();
        if !done && m == LOAD_RANGE_KG.0 {
            return Err(MaxLiftError::TooWeak {
                outcome: lift_ref.outcome.as_str(),
            });
        }
        let mut b = best.borrow_mut();
        if done && b.as_ref().is_none_or(|(kg, _)| m > *kg) {
            *b = Some((m, lift));
        }
        Ok(done)
    };
    let (lo_kg, hi_kg) = LOAD_RANGE_KG;
    completes(lo_kg)?;
    // Doubling from the lightest, to the heaviest searched.
    let mut lo = lo_kg;
    let mut hi = lo_kg;
    loop {
        hi = (2.0 * hi).min(hi_kg);
        if !completes(hi)? {
            break;
        }
        if hi == hi_kg {
            return Err(MaxLiftError::TooStrong);
        }
        lo = hi;
    }
    let b = bisect((lo, hi), Width::Relative(LOAD_RELATIVE_WIDTH), |m| {
        Ok::<_, MaxLiftError>(!completes(m)?)
    })?;
    if b.stop == Stop::Resolution {
        return Err(MaxLiftError::Resolution);
    }
    let (kg, lift) = best.into_inner().expect("the lightest load completed");
    debug_assert_eq!(kg, b.lo);
    Ok(MaxLift {
        bar_half_mass_kg: b.lo,
        fails_from_kg: b.hi,
        lift,
    })
}

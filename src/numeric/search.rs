//! One-dimensional searches: bisection on a yes/no test, growing a bracket until the test
//! passes, and the maximum of a function on an interval. Each reports why it stopped, and
//! none can loop forever: a bracket that floating point cannot narrow further ends the
//! search with `Stop::Resolution` instead of repeating the same midpoint.

/// Why a search stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stop {
    /// The bracket is as narrow as asked.
    Converged,
    /// The interval cannot be narrowed in f64 before it is as narrow as asked (a bisection's
    /// midpoint is one of its ends; a golden-section step does not shrink it): the answer is
    /// as good as the arithmetic allows, but not as good as asked.
    Resolution,
}

/// How narrow a bisection's bracket must get.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Width {
    /// hi − lo ≤ the value.
    Absolute(f64),
    /// hi − lo ≤ the value × hi.
    Relative(f64),
}

impl Width {
    fn wider(self, lo: f64, hi: f64) -> bool {
        match self {
            Width::Absolute(a) => hi - lo > a,
            Width::Relative(r) => hi - lo > r * hi,
        }
    }
}

/// A bracket of a yes/no test, and why the search stopped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bracket {
    /// Where the test fails.
    pub lo: f64,
    /// Where the test passes.
    pub hi: f64,
    /// Whether the bracket is as narrow as asked.
    pub stop: Stop,
}

/// Bisection of [lo, hi], where `passes` is false at `lo` and true at `hi` (not checked: the
/// caller knows its ends), until the bracket is as narrow as `width` asks.
pub fn bisect<E>(
    (mut lo, mut hi): (f64, f64),
    width: Width,
    mut passes: impl FnMut(f64) -> Result<bool, E>,
) -> Result<Bracket, E> {
    while width.wider(lo, hi) {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            return Ok(Bracket {
                lo,
                hi,
                stop: Stop::Resolution,
            });
        }
        if passes(mid)? { hi = mid } else { lo = mid }
    }
    Ok(Bracket {
        lo,
        hi,
        stop: Stop::Converged,
    })
}

/// A root of f in [a, b], where f(a) and f(b) have opposite signs (not checked: the caller
/// knows its ends; a zero end is a root), by the Illinois variant of regula falsi (Dowell &
/// Jarratt, BIT 11:168, 1971): superlinear on a smooth function, and the bracket always
/// holds the root. Stops where the bracket is `width` wide or f is zero; returns the point
/// with the smaller |f|, or `None` where f is not a number at an end or a trial point.
pub fn illinois<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    (mut a, mut b): (f64, f64),
    (mut fa, mut fb): (f64, f64),
    width: f64,
) -> Result<Option<f64>, E> {
    if fa.is_nan() || fb.is_nan() {
        return Ok(None);
    }
    // Which end the last two steps replaced: an end kept twice has its value halved.
    let mut side = 0i8;
    for _ in 0..100 {
        if fa == 0.0 || (b - a).abs() <= width {
            break;
        }
        if fb == 0.0 {
            return Ok(Some(b));
        }
        let c = (a * fb - b * fa) / (fb - fa);
        let c = if c > a.min(b) && c < a.max(b) {
            c
        } else {
            0.5 * (a + b)
        };
        let fc = f(c)?;
        if fc.is_nan() {
            return Ok(None);
        }
        if (fc > 0.0) == (fb > 0.0) {
            (b, fb) = (c, fc);
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else {
            (a, fa) = (c, fc);
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        }
    }
    Ok(Some(if fa.abs() <= fb.abs() { a } else { b }))
}

/// What growing a bracket found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Growth {
    /// The test fails at `lo` (the start or the last point that failed) and passes at `hi`.
    Found { lo: f64, hi: f64 },
    /// The test failed at every point tried, the last being `last`.
    Exhausted { last: f64 },
}

/// Tries `start·factor`, `start·factor²`, … (at most `tries` points) until `passes`: the
/// upper end of a bracket for `bisect`, with the last failing point (or `start`) as its
/// lower end.
pub fn grow<E>(
    start: f64,
    factor: f64,
    tries: usize,
    mut passes: impl FnMut(f64) -> Result<bool, E>,
) -> Result<Growth, E> {
    let (mut lo, mut hi) = (start, start * factor);
    for _ in 0..tries {
        if passes(hi)? {
            return Ok(Growth::Found { lo, hi });
        }
        lo = hi;
        hi *= factor;
    }
    Ok(Growth::Exhausted { last: lo })
}

/// The grid points `maximise` samples before refining.
pub const GRID: usize = 2000;

/// A located maximum, and why the search stopped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Maximum {
    /// Where it is.
    pub at: f64,
    /// The function's value there.
    pub value: f64,
    /// Whether the golden-section search narrowed as far as asked; either way `value` is the
    /// best the search saw.
    pub stop: Stop,
}

/// The maximum of f on [a, b]: the best of `GRID` + 1 grid points, then golden-section
/// search in the two cells around it, to 1e-12 of the interval. A maximum narrower than a
/// grid cell can be missed; the analyses' functions are smooth on that scale.
pub fn maximise<E>(f: impl Fn(f64) -> Result<f64, E>, a: f64, b: f64) -> Result<Maximum, E> {
    maximise_on(f, a, b, GRID)
}

/// `maximise` on a grid of `cells` + 1 points, for a function known to be smoother than
/// `GRID` assumes.
pub fn maximise_on<E>(
    f: impl Fn(f64) -> Result<f64, E>,
    a: f64,
    b: f64,
    cells: usize,
) -> Result<Maximum, E> {
    let step = (b - a) / cells as f64;
    let mut best = (a, f(a)?);
    for i in 1..=cells {
        let x = a + step * i as f64;
        let y = f(x)?;
        if y > best.1 {
            best = (x, y);
        }
    }
    let cells = ((best.0 - step).max(a), (best.0 + step).min(b));
    golden(f, cells, best, 1e-12 * (b - a))
}

/// Golden-section search for the maximum of f in (lo, hi) down to a bracket of `width`,
/// `best` being the best point seen so far (a grid point inside), which wins where the
/// search finds nothing higher.
pub fn golden<E>(
    f: impl Fn(f64) -> Result<f64, E>,
    (mut lo, mut hi): (f64, f64),
    best: (f64, f64),
    width: f64,
) -> Result<Maximum, E> {
    let phi = (5f64.sqrt() - 1.0) / 2.0;
    let (mut x1, mut x2) = (hi - phi * (hi - lo), lo + phi * (hi - lo));
    let (mut f1, mut f2) = (f(x1)?, f(x2)?);
    let mut stop = Stop::Converged;
    while hi - lo > width {
        let before = hi - lo;
        if f1 > f2 {
            hi = x2;
            (x2, f2) = (x1, f1);
            x1 = hi - phi * (hi - lo);
            f1 = f(x1)?;
        } else {
            lo = x1;
            (x1, f1) = (x2, f2);
            x2 = lo + phi * (hi - lo);
            f2 = f(x2)?;
        }
        if hi - lo >= before {
            stop = Stop::Resolution;
            break;
        }
    }
    // The value as `f64::max` of the three, so that a NaN never wins.
    let value = best.1.max(f1).max(f2);
    let at = [(x1, f1), (x2, f2)]
        .into_iter()
        .find(|(_, y)| *y == value && *y > best.1)
        .map_or(best.0, |(x, _)| x);
    Ok(Maximum { at, value, stop })
}

#[cfg(test)]
mod tests {
    use std::convert::Infallible;

    use super::*;

    fn ok<T>(x: T) -> Result<T, Infallible> {
        Ok(x)
    }

    #[test]
    fn bisection_brackets_the_switch_of_the_test() {
        let mut tests = 0;
        let b = bisect((0.0, 4.0), Width::Absolute(1e-9), |x| {
            tests += 1;
            ok(x * x >= 2.0)
        })
        .unwrap();
        assert!(b.lo * b.lo < 2.0 && b.hi * b.hi >= 2.0);
        assert!(b.hi - b.lo <= 1e-9 && b.stop == Stop::Converged);
        // Each test halves the bracket: 4 / 2^32 < 1e-9.
        assert_eq!(tests, 32);
        let r = bisect((1.0, 3.0), Width::Relative(1e-6), |x| ok(x >= 2.5)).unwrap();
        assert!(r.hi - r.lo <= 1e-6 * r.hi && r.lo < 2.5 && r.hi >= 2.5);
    }

    #[test]
    fn a_width_below_the_arithmetic_s_resolution_stops_instead_of_looping() {
        let b = bisect((1e6, 1e6 + 1.0), Width::Absolute(1e-20), |x| {
            ok(x > 1e6 + 0.3)
        })
        .unwrap();
        assert_eq!(b.stop, Stop::Resolution);
        assert!(b.lo <= 1e6 + 0.3 && b.hi > 1e6 + 0.3);
    }

    #[test]
    fn errors_of_the_test_end_the_search() {
        let e = bisect((0.0, 1.0), Width::Absolute(1e-3), |x| {
            if x < 0.3 { Err("too small") } else { Ok(true) }
        });
        assert_eq!(e, Err("too small"));
    }

    #[test]
    fn the_illinois_search_finds_a_root_in_few_steps() {
        let mut calls = 0;
        let f = |x: f64| x.powi(3) - 2.0;
        let root = illinois(
            |x| {
                calls += 1;
                ok(f(x))
            },
            (0.0, 3.0),
            (f(0.0), f(3.0)),
            1e-15,
        )
        .unwrap()
        .unwrap();
        assert!((root - 2f64.cbrt()).abs() <= 1e-14, "{root}");
        assert!(calls <= 20, "{calls} calls");
        // Either orientation of the bracket.
        let g = |x: f64| 1.0 - x;
        let r = illinois(|x| ok(g(x)), (3.0, 0.0), (g(3.0), g(0.0)), 1e-15).unwrap();
        assert!((r.unwrap() - 1.0).abs() <= 1e-15);
        // A function that is not a number inside the bracket gives no root.
        let hole = |x: f64| if x > 0.5 { f64::NAN } else { x - 1.0 };
        let r = illinois(|x| ok(hole(x)), (0.0, 3.0), (-1.0, 2.0), 1e-15).unwrap();
        assert_eq!(r, None);
    }

    #[test]
    fn growth_finds_the_first_passing_power_or_says_it_ran_out() {
        let g = grow(1.0, 2.0, 10, |x| ok(x > 20.0)).unwrap();
        assert_eq!(g, Growth::Found { lo: 16.0, hi: 32.0 });
        let g = grow(1.0, 2.0, 3, |x| ok(x > 20.0)).unwrap();
        assert_eq!(g, Growth::Exhausted { last: 8.0 });
        let mut tried = Vec::new();
        grow(1.0, 2.0, 3, |x| {
            tried.push(x);
            ok(false)
        })
        .unwrap();
        assert_eq!(tried, [2.0, 4.0, 8.0]);
    }

    #[test]
    fn the_maximum_of_a_smooth_function_is_found_to_the_interval_s_precision() {
        let m = maximise(|x: f64| ok(-(x - 0.3).powi(2) + 2.0), 0.0, 1.0).unwrap();
        assert!((m.value - 2.0).abs() <= 1e-15, "{}", m.value);
        assert!((m.at - 0.3).abs() <= 1e-7, "{}", m.at);
        assert_eq!(m.stop, Stop::Converged);
        // At an end.
        let m = maximise(|x: f64| ok(x), 0.0, 1.0).unwrap();
        assert_eq!((m.at, m.value), (1.0, 1.0));
    }
}

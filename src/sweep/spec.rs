//! One dimension of a population, as a flag or a TOML value spells it: a value (`80`), a
//! grid (`grid(60, 100, 5)`: five values from 60 to 100), or a distribution the lifters are
//! drawn from (`uniform(60, 100)`, `normal(80, 12.6)`).

use std::fmt;
use std::str::FromStr;

use rand::Rng;
use rand_distr::{Distribution, Normal, Uniform};

use super::SweepError;
use crate::params::Range;

/// One dimension of a population.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Dimension {
    Fixed(f64),
    /// `count` values evenly from `from` to `to`, both included.
    Grid {
        from: f64,
        to: f64,
        count: usize,
    },
    /// Drawn uniformly from [lo, hi).
    Uniform {
        lo: f64,
        hi: f64,
    },
    /// Drawn from a normal distribution.
    Normal {
        mean: f64,
        sd: f64,
    },
}

impl FromStr for Dimension {
    type Err = String;

    fn from_str(text: &str) -> Result<Dimension, String> {
        let text = text.trim();
        let number = |s: &str| -> Result<f64, String> {
            s.trim()
                .parse::<f64>()
                .map_err(|_| format!("`{}` is not a number", s.trim()))
        };
        let Some((name, rest)) = text.split_once('(') else {
            return number(text).map(Dimension::Fixed).map_err(|e| {
                format!(
                    "{e}: give a value, grid(FROM, TO, COUNT), uniform(LO, HI) or normal(MEAN, SD)"
                )
            });
        };
        let Some(args) = rest.strip_suffix(')') else {
            return Err(format!("`{text}` lacks its closing parenthesis"));
        };
        let args: Vec<&str> = args.split(',').collect();
        let wanted = |n: usize| {
            if args.len() == n {
                Ok(())
            } else {
                Err(format!(
                    "{}(…) takes {n} values, not {}",
                    name.trim(),
                    args.len()
                ))
            }
        };
        match name.trim() {
            "grid" => {
                wanted(3)?;
                let count = args[2].trim().parse::<usize>().map_err(|_| {
                    format!("grid's COUNT `{}` is not a whole number", args[2].trim())
                })?;
                Ok(Dimension::Grid {
                    from: number(args[0])?,
                    to: number(args[1])?,
                    count,
                })
            }
            "uniform" => {
                wanted(2)?;
                Ok(Dimension::Uniform {
                    lo: number(args[0])?,
                    hi: number(args[1])?,
                })
            }
            "normal" => {
                wanted(2)?;
                Ok(Dimension::Normal {
                    mean: number(args[0])?,
                    sd: number(args[1])?,
                })
            }
            other => Err(format!(
                "unknown kind `{other}`: give a value, grid(FROM, TO, COUNT), uniform(LO, HI) or normal(MEAN, SD)"
            )),
        }
    }
}

impl fmt::Display for Dimension {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Dimension::Fixed(x) => write!(f, "{x}"),
            Dimension::Grid { from, to, count } => write!(f, "grid({from}, {to}, {count})"),
            Dimension::Uniform { lo, hi } => write!(f, "uniform({lo}, {hi})"),
            Dimension::Normal { mean, sd } => write!(f, "normal({mean}, {sd})"),
        }
    }
}

/// An admissible range as the messages print it: `[lo, hi] unit`, or `[lo, hi]` unitless.
pub(super) fn interval(lo: f64, hi: f64, unit: &str) -> String {
    if unit.is_empty() {
        format!("[{lo}, {hi}]")
    } else {
        format!("[{lo}, {hi}] {unit}")
    }
}

/// A grid's value rounded to 15 significant digits, so that grid(0.15, 0.35, 9) gives 0.2
/// rather than 0.19999999999999998: the grid points a user means, written as such.
fn tidy(x: f64) -> f64 {
    format!("{x:.14e}").parse().unwrap_or(x)
}

impl Dimension {
    /// Checked against its admissible values before any work: a grid or range that is empty
    /// or inverted, a distribution parameter out of range, a value outside `bounds`. A
    /// normal's draws may still fall outside; those lifters are rows with their reason.
    pub fn check(&self, name: &'static str, (lo, hi, unit, what): Range) -> Result<(), SweepError> {
        let bad = |why: String| Err(SweepError::Dimension { name, why });
        let inside = |x: f64| x.is_finite() && (lo..=hi).contains(&x);
        let range = format!("{what} must lie in {}", interval(lo, hi, unit));
        match *self {
            Dimension::Fixed(x) if !inside(x) => bad(format!("{x}: {range}")),
            Dimension::Grid { count: 0, .. } => bad("a grid of 0 values is empty".into()),
            Dimension::Grid { from, to, count } => {
                if !(inside(from) && inside(to)) {
                    bad(format!("grid({from}, {to}, {count}): {range}"))
                } else if count == 1 && from != to {
                    bad(format!(
                        "grid({from}, {to}, 1) has one value and two ends: give {from} alone, or a COUNT of 2 or more"
                    ))
                } else if count > 1 && from >= to {
                    bad(format!(
                        "grid({from}, {to}, {count}) is {}: FROM must be below TO",
                        if from == to { "empty" } else { "inverted" }
                    ))
                } else {
                    Ok(())
                }
            }
            Dimension::Uniform { lo: a, hi: b } => {
                if !(inside(a) && inside(b)) {
                    bad(format!("uniform({a}, {b}): {range}"))
                } else if a >= b {
                    bad(format!(
                        "uniform({a}, {b}) is {}: LO must be below HI",
                        if a == b { "empty" } else { "inverted" }
                    ))
                } else {
                    Ok(())
                }
            }
            Dimension::Normal { mean, sd } => {
                if !inside(mean) {
                    bad(format!(
                        "normal({mean}, {sd}): the mean is out of range; {range}"
                    ))
                } else if !(sd.is_finite() && sd > 0.0 && sd <= hi - lo) {
                    bad(format!(
                        "normal({mean}, {sd}): the standard deviation must be positive and at most the range's width, {}",
                        hi - lo
                    ))
                } else {
                    Ok(())
                }
            }
            Dimension::Fixed(_) => Ok(()),
        }
    }

    /// The values a grid takes (1 for the others).
    pub fn count(&self) -> usize {
        match self {
            Dimension::Grid { count, .. } => *count,
            _ => 1,
        }
    }

    /// Whether the lifters draw it.
    pub fn is_random(&self) -> bool {
        matches!(self, Dimension::Uniform { .. } | Dimension::Normal { .. })
    }

    /// The value for the grid index `i` (< `count`), drawing from `rng` where random.
    pub fn value(&self, i: usize, rng: &mut impl Rng) -> f64 {
        match *self {
            Dimension::Uniform { lo, hi } => Uniform::new(lo, hi).map_or(lo, |u| u.sample(rng)),
            Dimension::Normal { mean, sd } => Normal::new(mean, sd).map_or(mean, |n| n.sample(rng)),
            _ => self.grid_value(i).unwrap_or(f64::NAN),
        }
    }

    /// A grid's i-th value (a fixed value's one), without drawing.
    pub fn grid_value(&self, i: usize) -> Option<f64> {
        match *self {
            Dimension::Fixed(x)
            | Dimension::Grid {
                from: x, count: 1, ..
            } => Some(x),
            Dimension::Grid { from, to, count } => {
                let t = i as f64 / (count - 1) as f64;
                Some(tidy((1.0 - t) * from + t * to))
            }
            Dimension::Uniform { .. } | Dimension::Normal { .. } => None,
        }
    }

    /// The span the summary figures bin it over: a grid's ends, a uniform's, a normal's
    /// mean ± 3 SD; `None` for a single value.
    pub fn span(&self) -> Option<(f64, f64)> {
        match *self {
            Dimension::Fixed(_) | Dimension::Grid { count: 1, .. } => None,
            Dimension::Grid { from, to, .. } => Some((from, to)),
            Dimension::Uniform { lo, hi } => Some((lo, hi)),
            Dimension::Normal { mean, sd } => Some((mean - 3.0 * sd, mean + 3.0 * sd)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MASS: Range = (20.0, 300.0, "kg", "the body mass");

    #[test]
    fn each_kind_reads_back_as_written() {
        for text in [
            "80",
            "grid(60, 100, 5)",
            "uniform(60, 100)",
            "normal(80, 12.6)",
        ] {
            let d: Dimension = text.parse().unwrap();
            assert_eq!(d.to_string(), text);
            assert!(d.check("body_mass_kg", MASS).is_ok(), "{text}");
        }
        let g: Dimension = "grid(60,100,5)".parse().unwrap();
        let mut rng = rand::rng();
        let values: Vec<f64> = (0..5).map(|i| g.value(i, &mut rng)).collect();
        assert_eq!(values, [60.0, 70.0, 80.0, 90.0, 100.0]);
        let grips: Vec<f64> = (0..9)
            .map(|i| {
                "grid(0.15, 0.35, 9)"
                    .parse::<Dimension>()
                    .unwrap()
                    .grid_value(i)
                    .unwrap()
            })
            .collect();
        assert_eq!(grips[2], 0.2);
        assert_eq!(grips[6], 0.3);
    }

    #[test]
    fn mistakes_are_named() {
        let parse = |t: &str| t.parse::<Dimension>().unwrap_err();
        assert!(parse("eighty").contains("`eighty` is not a number"));
        assert!(parse("grid(1, 2)").contains("takes 3 values, not 2"));
        assert!(parse("grid(1, 2, 2.5)").contains("not a whole number"));
        assert!(parse("normal(80, 12").contains("closing parenthesis"));
        assert!(parse("gamma(2, 3)").contains("unknown kind `gamma`"));
        let check = |t: &str| {
            t.parse::<Dimension>()
                .unwrap()
                .check("body_mass_kg", MASS)
                .unwrap_err()
                .to_string()
        };
        assert!(
            check("grid(100, 60, 5)").contains("inverted"),
            "{}",
            check("grid(100, 60, 5)")
        );
        assert!(check("grid(60, 60, 5)").contains("empty"));
        assert!(check("grid(60, 100, 0)").contains("empty"));
        assert!(check("grid(60, 100, 1)").contains("give 60 alone"));
        assert!(check("uniform(90, 60)").contains("inverted"));
        assert!(check("normal(80, -1)").contains("standard deviation must be positive"));
        assert!(check("normal(500, 10)").contains("mean is out of range"));
        assert!(check("1000").contains("must lie in [20, 300] kg"));
        assert!(check("uniform(10, 60)").contains("must lie in"));
    }
}

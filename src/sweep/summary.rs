//! What a sweep's rows add up to, kept as they stream past in bounded memory: along each
//! dimension the population varies (grip, stature, body mass, load, ratio, τ1, strength), in
//! bins, the count, mean and standard deviation of each lifter's thresholds or heaviest bar
//! (`thresholds`) or of whether and how fast the lift completed (`lifts`), by Welford's
//! running sums; the outcomes' counts; and the figures of them.

use std::path::{Path, PathBuf};

use serde::Serialize;

use super::rows::{Quantity, quantities};
use super::{Dim, Dimension, Population, Row, What};
use crate::plot::{self, Chart, Corner, PlotError, Series};

/// Bins along a drawn dimension (a grid has one per value).
const BINS: usize = 20;

/// Count, mean and the sum of squared deviations, updated one value at a time (Welford,
/// Technometrics 4:419, 1962).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct Spread {
    pub n: u64,
    pub mean: f64,
    #[serde(skip)]
    m2: f64,
    pub sd: f64,
}

impl Spread {
    fn add(&mut self, x: f64) {
        self.n += 1;
        let delta = x - self.mean;
        self.mean += delta / self.n as f64;
        self.m2 += delta * (x - self.mean);
        self.sd = if self.n > 1 {
            (self.m2 / (self.n - 1) as f64).sqrt()
        } else {
            0.0
        };
    }
}

/// One bin of an axis: its centre and the spreads of the quantities.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Bin {
    pub x: f64,
    pub spreads: Vec<Spread>,
}

/// One axis the population varies: its bins.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Axis {
    #[serde(rename = "name")]
    pub dim: Dim,
    #[serde(skip)]
    span: (f64, f64),
    /// One bin per grid value, rather than equal bins over a drawn span.
    #[serde(skip)]
    grid: bool,
    pub bins: Vec<Bin>,
}

/// The summary of a sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// The quantities each bin's spreads are of, in order.
    pub quantities: &'static [Quantity],
    pub axes: Vec<Axis>,
    /// The rows with a reason (a value that could not be had).
    #[serde(skip)]
    pub with_reasons: u64,
    /// The lifts by outcome (`completed`, `failed`, `does-not-start`).
    #[serde(skip)]
    pub outcomes: std::collections::BTreeMap<&'static str, u64>,
}

impl Summary {
    pub fn new(population: &Population, what: What) -> Summary {
        let quantities = quantities(what, population.law);
        let axes = population
            .dimensions()
            .into_iter()
            .filter_map(|(dim, d, _)| {
                let span = d.span()?;
                let n = match d {
                    Dimension::Grid { count, .. } => count,
                    _ => BINS,
                };
                let width = (span.1 - span.0) / n as f64;
                let bins = (0..n)
                    .map(|i| Bin {
                        x: d.grid_value(i).unwrap_or(span.0 + width * (i as f64 + 0.5)),
                        spreads: vec![Spread::default(); quantities.len()],
                    })
                    .collect();
                let grid = matches!(d, Dimension::Grid { .. });
                Some(Axis {
                    dim,
                    span,
                    grid,
                    bins,
                })
            })
            .collect();
        Summary {
            quantities,
            axes,
            with_reasons: 0,
            outcomes: Default::default(),
        }
    }

    /// A row's values into the bins it falls in (the end bins take what lies beyond).
    pub fn add(&mut self, row: &Row) {
        self.with_reasons += u64::from(!row.reasons.is_empty());
        if let Some(l) = &row.lift {
            *self.outcomes.entry(l.outcome.as_str()).or_default() += 1;
        }
        let values: Vec<Option<f64>> = self.quantities.iter().map(|q| (q.of)(row)).collect();
        for axis in &mut self.axes {
            let Some(x) = row.lifter.value(axis.dim) else {
                continue;
            };
            let n = axis.bins.len();
            let (lo, hi) = axis.span;
            let at = if axis.grid {
                ((x - lo) / (hi - lo) * (n - 1) as f64).round()
            } else {
                ((x - lo) / (hi - lo) * n as f64).floor()
            };
            let i = (at.max(0.0) as usize).min(n - 1);
            for (spread, v) in axis.bins[i].spreads.iter_mut().zip(&values) {
                if let Some(v) = v.filter(|v| v.is_finite()) {
                    spread.add(v);
                }
            }
        }
    }

    /// The figures into `folder`: for each quantity against each varied dimension, its mean
    /// with ±1 SD guides (thresholds in N·m, d* in m but not against the grip, the heaviest
    /// half bar in kg, lifts as the share completed).
    pub fn figures(&self, folder: &Path) -> Result<Vec<PathBuf>, PlotError> {
        let mut written = vec![];
        let shown: Vec<(usize, (&str, &str, &str))> = (self.quantities.iter().enumerate())
            .filter_map(|(q, quantity)| Some((q, quantity.figure?)))
            .collect();
        for axis in &self.axes {
            let (x_label, by) = (axis.dim.label(), axis.dim.slug());
            for &(q, (file, title, y_label)) in &shown {
                // d* is the grip where the sticking region's static origin vanishes: it does
                // not depend on the grip the lifter takes.
                if file == "critical-grip" && axis.dim == Dim::Grip {
                    continue;
                }
                let points = |f: fn(&Spread) -> f64| -> Vec<(f64, f64)> {
                    axis.bins
                        .iter()
                        .filter(|b| b.spreads[q].n > 0)
                        .map(|b| (b.x, f(&b.spreads[q])))
                        .collect()
                };
                let mean = points(|s| s.mean);
                if mean.is_empty() {
                    continue;
                }
                let series = vec![
                    Series::line("mean", mean),
                    Series::guide("± 1 SD", points(|s| s.mean + s.sd)),
                    Series::guide("", points(|s| s.mean - s.sd)),
                ];
                let title = format!("{title} of the population, by {by}");
                let chart =
                    Chart::fit(&title, x_label, y_label, series)?.with_legend(Corner::UpperRight);
                written.extend(plot::draw(&chart, &folder.join(format!("{file}-by-{by}")))?);
            }
        }
        Ok(written)
    }
}

//! `liftchain trace`: a measured bar trace as liftchain reads it — the columns, units and
//! separator found, the differentiator for a position trace, and each repetition's concentric
//! phase with its landmarks; or one rep's concentric velocity as CSV (for `cdtw`).

use std::path::PathBuf;

use liftchain::trace::{
    DIP, Landmarks, Phases, Quantity, Rep, TraceOptions, Unit, landmarks, read_trace,
};
use serde_json::json;

use super::args::{TableFormat, finite};
use super::{Failure, out};

/// How to read a trace file: the flags `trace` and `compare` share.
#[derive(clap::Args)]
pub struct TraceArgs {
    /// The time column's header, where the header's names do not say.
    #[arg(long)]
    time_column: Option<String>,
    /// The velocity or position column's header.
    #[arg(long)]
    value_column: Option<String>,
    /// The repetition column's header (without one, every concentric phase is a rep).
    #[arg(long)]
    rep_column: Option<String>,
    /// What the value column measures, where its name and unit do not say.
    #[arg(long, value_enum)]
    quantity: Option<Quantity>,
    /// The time column's unit: s or ms.
    #[arg(long, value_enum)]
    time_unit: Option<Unit>,
    /// The value column's unit: m/s, cm/s, mm/s, m, cm or mm.
    #[arg(long, value_enum)]
    value_unit: Option<Unit>,
    /// A position trace's differentiator: the Savitzky–Golay window (s) and order.
    #[arg(long, default_value_t = 0.1, allow_hyphen_values = true)]
    window_s: f64,
    #[arg(long, default_value_t = 2)]
    order: usize,
    /// The moving average (s) the phases are found on.
    #[arg(long, default_value_t = 0.05, allow_hyphen_values = true)]
    smooth_s: f64,
    /// The least rise of a rep (m): smaller upward runs are twitches, not reps.
    #[arg(long, default_value_t = 0.05, allow_hyphen_values = true)]
    min_rise_m: f64,
}

impl TraceArgs {
    /// The reading options, each value checked.
    pub fn options(&self) -> Result<TraceOptions, Failure> {
        Ok(TraceOptions {
            time_column: self.time_column.clone(),
            value_column: self.value_column.clone(),
            rep_column: self.rep_column.clone(),
            quantity: self.quantity,
            time_unit: self.time_unit,
            value_unit: self.value_unit,
            window_s: positive("window-s", self.window_s)?,
            order: self.order,
            phases: Phases {
                smooth_s: positive("smooth-s", self.smooth_s)?,
                min_rise_m: positive("min-rise-m", self.min_rise_m)?,
            },
        })
    }
}

/// The reps numbered `rep`, or all of them; an unknown number is named with the ones there are.
pub fn pick(reps: &[Rep], rep: Option<i64>) -> Result<Vec<&Rep>, Failure> {
    let Some(n) = rep else {
        return Ok(reps.iter().collect());
    };
    let found: Vec<&Rep> = reps.iter().filter(|r| r.number == n).collect();
    if found.is_empty() {
        let numbers: Vec<String> = reps.iter().map(|r| r.number.to_string()).collect();
        return Err(Failure(format!(
            "--rep {n}: the trace's reps are {}",
            numbers.join(", ")
        )));
    }
    Ok(found)
}

/// The one rep numbered `rep` (the first rep without one); a number that several reps share
/// (sets numbered 1…n at each load) is a mistake that names their loads.
pub fn pick_one(reps: &[Rep], rep: Option<i64>) -> Result<&Rep, Failure> {
    let found = pick(reps, Some(rep.unwrap_or(reps[0].number)))?;
    match found.as_slice() {
        [one] => Ok(one),
        many => Err(Failure(format!(
            "--rep {}: {} reps have this number (loads {}); number the reps once across the file",
            many[0].number,
            many.len(),
            many.iter()
                .map(|r| r.load_kg.map_or("none".into(), |l| format!("{l} kg")))
                .collect::<Vec<_>>()
                .join(", ")
        ))),
    }
}

#[derive(clap::Args)]
pub struct Args {
    /// The trace: a CSV file with a header, comma, semicolon or tab separated.
    #[arg(long, value_name = "FILE.csv")]
    file: PathBuf,
    #[command(flatten)]
    read: TraceArgs,
    /// One rep's concentric phase only, by its number.
    #[arg(long)]
    rep: Option<i64>,
    #[arg(long, value_enum, default_value = "json")]
    format: TableFormat,
}

fn positive(name: &str, v: f64) -> Result<f64, Failure> {
    if finite(name, v)? > 0.0 {
        Ok(v)
    } else {
        Err(Failure(format!("--{name} {v}: must be positive")))
    }
}

fn rep_json(r: &Rep) -> serde_json::Value {
    let l: Landmarks = landmarks(&r.concentric);
    json!({
        "rep": r.number,
        "start_s": r.start_s,
        "duration_s": r.duration_s(),
        "peak_mps": r.peak_mps(),
        "samples": r.concentric.len(),
        "landmarks": l,
        "sticking_region": if l.sticking_min.is_some() { "found".to_string() } else { format!("not applicable: no dip of {} % of the peak", 100.0 * DIP) },
    })
}

/// Runs `liftchain trace`, its output into `o`.
pub fn run(a: Args, o: &mut String) -> Result<(), Failure> {
    let trace = read_trace(&a.file, &a.read.options()?)?;
    let reps = pick(&trace.reps, a.rep)?;
    match a.format {
        TableFormat::Json => {
            let v = json!({
                "time": trace.time,
                "value": trace.value,
                "quantity": trace.quantity,
                "rep_column": trace.rep_column,
                "delimiter": trace.delimiter.to_string(),
                "decimal_comma": trace.decimal_comma,
                "differentiator": trace.differentiator.map(|d| json!({
                    "method": "Savitzky–Golay",
                    "window_samples": d.window,
                    "order": d.order,
                })),
                "reps": reps.iter().map(|r| rep_json(r)).collect::<Vec<_>>(),
            });
            out!(o, "{v}");
        }
        TableFormat::Csv => {
            let [r] = reps.as_slice() else {
                return Err(Failure(format!(
                    "--format csv prints one rep's concentric phase: choose it with --rep (the trace has {})",
                    reps.len()
                )));
            };
            out!(o, "t_s,v_mps");
            for (t, v) in &r.concentric {
                out!(o, "{t},{v}");
            }
        }
    }
    Ok(())
}

//! Measured bar traces: a CSV file of time and the bar's velocity or position, its columns
//! and units found from the header or named by flags, comma, semicolon or tab separated (a
//! decimal comma with the latter two), one or several repetitions (a rep column, or split
//! where the bar rests), position turned into velocity by a Savitzky–Golay differentiator,
//! and each repetition's concentric phase with its landmarks.
//!
//! Velocity is positive upward (m/s), times in seconds from each concentric phase's start.

mod columns;
mod filter;
mod landmarks;
mod reps;

pub use columns::{Quantity, Unit, parse_header};
pub use filter::SavitzkyGolay;
pub use landmarks::{DIP, Landmarks, Point, landmarks};
pub use reps::{PHASES, Phases, concentric_phases, heights, rise};

use std::path::{Path, PathBuf};

use serde::Serialize;
use thiserror::Error;

use columns::{Role, role};

/// Why a trace cannot be used, with where and what to do.
#[derive(Debug, Error)]
pub enum TraceError {
    #[error(transparent)]
    Read(#[from] crate::files::ReadError),
    #[error("{}: {source}", .path.display())]
    Csv { path: PathBuf, source: csv::Error },
    #[error("{}: {what}", .path.display())]
    Columns { path: PathBuf, what: String },
    #[error("{}: line {line}: {what}", .path.display())]
    Row {
        path: PathBuf,
        line: u64,
        what: String,
    },
    #[error("{}: {what}", .path.display())]
    Content { path: PathBuf, what: String },
}

/// How to read a trace: columns and units where the header does not say, the
/// differentiator's window and order for a position trace, and how phases are found.
#[derive(Debug, Clone, PartialEq)]
pub struct TraceOptions {
    pub time_column: Option<String>,
    pub value_column: Option<String>,
    pub rep_column: Option<String>,
    pub quantity: Option<Quantity>,
    pub time_unit: Option<Unit>,
    pub value_unit: Option<Unit>,
    pub window_s: f64,
    pub order: usize,
    pub phases: Phases,
}

impl Default for TraceOptions {
    fn default() -> TraceOptions {
        TraceOptions {
            time_column: None,
            value_column: None,
            rep_column: None,
            quantity: None,
            time_unit: None,
            value_unit: None,
            window_s: 0.1,
            order: 2,
            phases: PHASES,
        }
    }
}

/// A column as read: its header, and the unit its values were taken in.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Column {
    pub name: String,
    pub unit: Unit,
}

/// One repetition: its number (the rep column's, or its order), when its concentric phase
/// starts in the file's time (s), and that phase's (t, v) samples, t from its start.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Rep {
    pub number: i64,
    /// The bar's load (kg), from a load column.
    pub load_kg: Option<f64>,
    pub start_s: f64,
    pub concentric: Vec<(f64, f64)>,
}

impl Rep {
    pub fn duration_s(&self) -> f64 {
        self.concentric.last().map_or(0.0, |s| s.0)
    }

    /// The mean concentric velocity (m/s): the rise over the duration.
    pub fn mean_velocity_mps(&self) -> f64 {
        rise(&self.concentric) / self.duration_s()
    }

    pub fn peak_mps(&self) -> f64 {
        self.concentric
            .iter()
            .map(|s| s.1)
            .fold(f64::NEG_INFINITY, f64::max)
    }
}

/// A trace as read, with how it was read.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Trace {
    pub time: Column,
    pub value: Column,
    pub quantity: Quantity,
    pub rep_column: Option<String>,
    /// The load column (kg), where the file holds lifts at several loads.
    pub load_column: Option<String>,
    pub delimiter: char,
    pub decimal_comma: bool,
    /// The differentiator, for a position trace.
    pub differentiator: Option<SavitzkyGolay>,
    pub reps: Vec<Rep>,
}

/// The separator: a tab or a semicolon where the header has one (and then a decimal comma
/// is allowed in the numbers), else a comma.
fn sniff(header: &str) -> (u8, bool) {
    if header.contains('\t') {
        (b'\t', true)
    } else if header.contains(';') {
        (b';', true)
    } else {
        (b',', false)
    }
}

/// The columns: each named by its flag, else the first header whose word has the role.
fn find_columns(headers: &[String], o: &TraceOptions) -> Result<Columns, String> {
    let by_name = |flag: &str, name: &str| {
        headers
            .iter()
            .position(|h| h.trim().eq_ignore_ascii_case(name.trim()))
            .ok_or_else(|| {
                format!(
                    "--{flag} `{name}` is not a column; the header has {}",
                    headers.join(", ")
                )
            })
    };
    let by_role = |want: fn(Role) -> bool| {
        headers
            .iter()
            .position(|h| role(&parse_header(h).0).is_some_and(want))
    };
    let time = match &o.time_column {
        Some(n) => by_name("time-column", n)?,
        None => by_role(|r| r == Role::Time).ok_or_else(|| {
            format!(
                "no time column among {}: name one with --time-column",
                headers.join(", ")
            )
        })?,
    };
    let value = match &o.value_column {
        Some(n) => by_name("value-column", n)?,
        None => by_role(|r| r == Role::Value(Quantity::Velocity))
            .or_else(|| by_role(|r| r == Role::Value(Quantity::Position)))
            .ok_or_else(|| {
                format!(
                    "no velocity or position column among {}: name one with --value-column",
                    headers.join(", ")
                )
            })?,
    };
    let rep = match &o.rep_column {
        Some(n) => Some(by_name("rep-column", n)?),
        None => by_role(|r| r == Role::Rep),
    };
    Ok(Columns {
        time,
        value,
        rep,
        load: by_role(|r| r == Role::Load),
    })
}

/// The columns' indices in the header.
#[derive(Debug, Clone, Copy)]
struct Columns {
    time: usize,
    value: usize,
    rep: Option<usize>,
    load: Option<usize>,
}

/// The unit of a column: the flag's, else the header's; and the value's quantity.
fn units(
    headers: &[String],
    (time, value): (usize, usize),
    o: &TraceOptions,
) -> Result<(Unit, Unit, Quantity), String> {
    let (time_word, time_unit) = parse_header(&headers[time]);
    let time_unit = o.time_unit.or(time_unit).ok_or_else(|| {
        format!(
            "the time column `{}` carries no unit: name it like `t_s` or `time (ms)`, or give --time-unit s|ms",
            headers[time]
        )
    })?;
    if time_unit.quantity().is_some() {
        return Err(format!(
            "`{}` ({time_word}) is not a unit of time: s or ms",
            time_unit.name()
        ));
    }
    let (word, header_unit) = parse_header(&headers[value]);
    let unit = o.value_unit.or(header_unit).ok_or_else(|| {
        format!(
            "the value column `{}` carries no unit: name it like `v_mps`, `velocity (cm/s)` or `y_mm`, or give --value-unit",
            headers[value]
        )
    })?;
    let Some(measured) = unit.quantity() else {
        return Err(format!(
            "--value-unit {}: a velocity (m/s, cm/s, mm/s) or a position (m, cm, mm)",
            unit.name()
        ));
    };
    let named = o.quantity.or(match role(&word) {
        Some(Role::Value(q)) => Some(q),
        _ => None,
    });
    if let Some(q) = named.filter(|q| *q != measured) {
        return Err(format!(
            "the column `{}` is a {q:?} by its name or --quantity, but its unit {} is a {measured:?}'s",
            headers[value],
            unit.name()
        ));
    }
    Ok((time_unit, unit, measured))
}

/// Reads a trace file.
pub fn read_trace(path: &Path, o: &TraceOptions) -> Result<Trace, TraceError> {
    let text = crate::files::read_input(path, "the trace file")?;
    let Some(header_line) = text.lines().find(|l| !l.trim().is_empty()) else {
        return Err(TraceError::Content {
            path: path.to_owned(),
            what: "the file is empty: a trace is a header row, then one row per sample".into(),
        });
    };
    let (delimiter, decimal_comma) = sniff(header_line);
    let mut reader = csv::ReaderBuilder::new()
        .delimiter(delimiter)
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let columns_error = |what| TraceError::Columns {
        path: path.to_owned(),
        what,
    };
    let headers: Vec<String> = reader
        .headers()
        .map_err(|source| TraceError::Csv {
            path: path.to_owned(),
            source,
        })?
        .iter()
        .map(String::from)
        .collect();
    let columns = find_columns(&headers, o).map_err(columns_error)?;
    let (time, value, rep) = (columns.time, columns.value, columns.rep);
    let (time_unit, value_unit, quantity) =
        units(&headers, (time, value), o).map_err(columns_error)?;
    let layout = Layout {
        headers: &headers,
        columns,
        scale: (time_unit.to_si(), value_unit.to_si()),
        quantity,
        decimal_comma,
    };
    let groups = groups(reader, &layout, path)?;
    let content_error = |what| TraceError::Content {
        path: path.to_owned(),
        what,
    };
    let differentiator = (quantity == Quantity::Position)
        .then(|| {
            uniform_spacing(&groups).map(|dt| SavitzkyGolay::for_spacing(o.window_s, dt, o.order))
        })
        .transpose()
        .map_err(content_error)?;
    let reps = reps_of(groups, differentiator, rep.is_some(), o.phases).map_err(content_error)?;
    Ok(Trace {
        time: Column {
            name: headers[time].clone(),
            unit: time_unit,
        },
        value: Column {
            name: headers[value].clone(),
            unit: value_unit,
        },
        quantity,
        rep_column: rep.map(|k| headers[k].clone()),
        load_column: columns.load.map(|k| headers[k].clone()),
        delimiter: delimiter as char,
        decimal_comma,
        differentiator,
        reps,
    })
}

/// Where a trace's numbers are: the header, the time, value and rep columns, the factors to
/// SI of the first two, and whether a decimal comma is allowed.
struct Layout<'a> {
    headers: &'a [String],
    columns: Columns,
    scale: (f64, f64),
    quantity: Quantity,
    decimal_comma: bool,
}

/// The longest a trace may span from its first time (s; the times themselves may be a
/// clock's, such as seconds since 1970) and the largest bar velocity (m/s) or position (m)
/// it may hold: a day, and several times what any lift reaches (a bar moves at most ~3 m/s,
/// over less than 2 m). A value beyond is a mistake in the file (a unit, a sentinel), not a
/// lift.
const MOST_TIME_S: f64 = 86_400.0;
const MOST_VELOCITY_MPS: f64 = 20.0;
const MOST_POSITION_M: f64 = 10.0;

/// A repetition's number, its load (kg) where the file gives one, and its (t, value) rows
/// in SI units.
type Group = (i64, Option<f64>, Vec<(f64, f64)>);

/// The rows in SI units, grouped by rep number (a new group where it changes); times must
/// increase within a group.
fn groups(
    mut reader: csv::Reader<&[u8]>,
    l: &Layout,
    path: &Path,
) -> Result<Vec<Group>, TraceError> {
    let Columns {
        time,
        value,
        rep,
        load,
    } = l.columns;
    let mut groups: Vec<Group> = Vec::new();
    let mut first_s = None;
    for record in reader.records() {
        let record = record.map_err(|source| TraceError::Csv {
            path: path.to_owned(),
            source,
        })?;
        let line = record.position().map_or(0, |p| p.line());
        let row_error = |what: String| TraceError::Row {
            path: path.to_owned(),
            line,
            what,
        };
        let number = |k: usize| -> Result<f64, TraceError> {
            let field = record.get(k).unwrap_or("");
            let normal = if l.decimal_comma {
                field.replace(',', ".")
            } else {
                field.to_string()
            };
            match normal.parse::<f64>() {
                Ok(x) if x.is_finite() => Ok(x),
                _ => Err(row_error(format!(
                    "`{field}` in column `{}` is not a finite number",
                    l.headers[k]
                ))),
            }
        };
        let (t, v) = (number(time)? * l.scale.0, number(value)? * l.scale.1);
        let (most, unit) = match l.quantity {
            Quantity::Velocity => (MOST_VELOCITY_MPS, "m/s"),
            Quantity::Position => (MOST_POSITION_M, "m"),
        };
        let span = t - *first_s.get_or_insert(t);
        let beyond = [
            (span, time, MOST_TIME_S, "s after the first time"),
            (v, value, most, unit),
        ]
        .into_iter()
        .find(|(x, _, most, _)| x.abs() > *most);
        if let Some((x, k, most, unit)) = beyond {
            return Err(row_error(format!(
                "`{}` in column `{}` is {} {unit}, beyond the {most} {} a bar's trace can hold: check the column's unit",
                record.get(k).unwrap_or(""),
                l.headers[k],
                crate::params::short(x),
                unit.split(' ').next().unwrap_or(unit)
            )));
        }
        let rep_no = match rep {
            Some(k) => {
                let r = number(k)?;
                if r.fract() != 0.0 {
                    return Err(row_error(format!("the rep `{r}` is not a whole number")));
                }
                r as i64
            }
            None => 1,
        };
        let load_kg = load.map(&number).transpose()?;
        match groups.last_mut() {
            Some((n, kg, rows)) if *n == rep_no && *kg == load_kg => {
                if let Some(&(last, _)) = rows.last() {
                    if t <= last {
                        return Err(row_error(format!(
                            "the time {} s does not follow {} s: times must increase within a rep",
                            crate::params::short(t),
                            crate::params::short(last)
                        )));
                    }
                }
                rows.push((t, v));
            }
            _ => groups.push((rep_no, load_kg, vec![(t, v)])),
        }
    }
    Ok(groups)
}

/// Each group's velocity (differentiated where it is a position) and its concentric phases:
/// with a rep column the group's largest one is its rep, without one every phase is a rep,
/// numbered in order; times from each phase's start.
fn reps_of(
    groups: Vec<Group>,
    differentiator: Option<SavitzkyGolay>,
    by_column: bool,
    phases: Phases,
) -> Result<Vec<Rep>, String> {
    let mut reps = Vec::new();
    if groups.is_empty() {
        return Err("the file has a header but no samples".into());
    }
    for (number, load_kg, rows) in groups {
        if rows.len() < 2 {
            return Err(format!(
                "rep {number} has one sample: a velocity curve needs at least two"
            ));
        }
        let velocity: Vec<(f64, f64)> = match differentiator {
            Some(sg) => {
                let y: Vec<f64> = rows.iter().map(|r| r.1).collect();
                let dt = (rows[rows.len() - 1].0 - rows[0].0) / (rows.len() - 1) as f64;
                let v = sg
                    .derivative(&y, dt)
                    .map_err(|e| format!("rep {number}: {e}"))?;
                rows.iter().zip(v).map(|(r, v)| (r.0, v)).collect()
            }
            None => rows,
        };
        let mut found = concentric_phases(&velocity, phases);
        if by_column {
            found.sort_by(|a, b| rise(b).total_cmp(&rise(a)));
            found.truncate(1);
        }
        for phase in found {
            let start = phase[0].0;
            reps.push(Rep {
                number: if by_column {
                    number
                } else {
                    reps.len() as i64 + 1
                },
                load_kg,
                start_s: start,
                concentric: phase.iter().map(|&(t, v)| (t - start, v)).collect(),
            });
        }
    }
    if reps.is_empty() {
        return Err(format!(
            "no repetition raises the bar by {} m or more (velocity positive upward): check the column, its unit and its sign",
            phases.min_rise_m
        ));
    }
    Ok(reps)
}

/// The sampling interval of a position trace, which the differentiator needs uniform (each
/// step within 1 % of the median).
fn uniform_spacing(groups: &[Group]) -> Result<f64, String> {
    let mut steps: Vec<f64> = groups
        .iter()
        .flat_map(|(_, _, rows)| rows.windows(2).map(|w| w[1].0 - w[0].0))
        .collect();
    if steps.is_empty() {
        return Err("a position trace needs at least two samples".into());
    }
    steps.sort_by(f64::total_cmp);
    let median = steps[steps.len() / 2];
    let worst = steps.iter().map(|s| (s - median).abs()).fold(0.0, f64::max);
    if worst > 0.01 * median {
        return Err(format!(
            "a position trace must be sampled evenly to be differentiated: steps range from {} to {} s around {median} s; resample it first",
            steps[0],
            steps[steps.len() - 1]
        ));
    }
    Ok(median)
}

//! A two-column series from a CSV file with a header — time (s) and a value — read with the
//! `csv` crate and checked: finite numbers, strictly increasing times, at least two rows.

use std::path::{Path, PathBuf};

use thiserror::Error;

/// Why a series file cannot be used, with where.
#[derive(Debug, Error)]
pub enum SeriesError {
    /// Missing, not a regular file or too large.
    #[error(transparent)]
    Read(#[from] crate::files::ReadError),
    #[error("{}: {source}", .path.display())]
    Csv { path: PathBuf, source: csv::Error },
    #[error("{}: line {line}: {what}", .path.display())]
    Row {
        path: PathBuf,
        line: u64,
        what: String,
    },
    #[error("{}: {what}", .path.display())]
    Shape { path: PathBuf, what: String },
}

/// The (time, value) rows of a CSV file with a header row and two columns.
pub fn read_series(path: &Path) -> Result<Vec<(f64, f64)>, SeriesError> {
    let text = crate::files::read_input(path, "the series file")?;
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(true)
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let csv_error = |source| SeriesError::Csv {
        path: path.to_owned(),
        source,
    };
    let columns = reader.headers().map_err(csv_error)?.len();
    if columns != 2 {
        return Err(SeriesError::Shape {
            path: path.to_owned(),
            what: format!("the header has {columns} columns; a series has two: time (s), value"),
        });
    }
    let mut rows: Vec<(f64, f64)> = Vec::new();
    for record in reader.records() {
        let record = record.map_err(csv_error)?;
        let line = record.position().map_or(0, |p| p.line());
        let row_error = |what: String| SeriesError::Row {
            path: path.to_owned(),
            line,
            what,
        };
        let number = |k: usize, name: &str| -> Result<f64, SeriesError> {
            let field = &record[k];
            match field.parse::<f64>() {
                Ok(x) if x.is_finite() => Ok(x),
                _ => Err(row_error(format!(
                    "the {name} `{field}` is not a finite number"
                ))),
            }
        };
        let (t, v) = (number(0, "time")?, number(1, "value")?);
        if let Some(&(last, _)) = rows.last() {
            if t <= last {
                return Err(row_error(format!(
                    "the time {t} does not follow {last}: times must increase"
                )));
            }
        }
        rows.push((t, v));
    }
    if rows.len() < 2 {
        return Err(SeriesError::Shape {
            path: path.to_owned(),
            what: format!("{} rows: a series needs at least two", rows.len()),
        });
    }
    Ok(rows)
}

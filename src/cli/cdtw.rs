//! `liftchain cdtw`: the article's similarity of two series — both resampled to `points`
//! samples over normalised time, cDTW in a Sakoe–Chiba band, SI = N/(D + N) — and, with
//! `--shuffles`, its permutation test (`liftchain::similarity` pins every definition).

use std::path::PathBuf;

use liftchain::similarity::{Settings, read_series, score};
use serde_json::json;

use super::args::{Format, finite};
use super::{Failure, out};

#[derive(clap::Args)]
pub struct Args {
    /// The first series: a CSV file with a header and two columns, time (s) and value.
    #[arg(long, value_name = "A.csv")]
    a: PathBuf,
    /// The second series, the same way.
    #[arg(long, value_name = "B.csv")]
    b: PathBuf,
    /// The band's half-width as a fraction of the resampled length: |i − j| ≤ ⌊window · points⌋.
    #[arg(long, default_value_t = 0.2, allow_hyphen_values = true)]
    window: f64,
    /// The samples each series is resampled to, over its normalised time.
    #[arg(long, default_value_t = 101)]
    points: usize,
    /// The permutation test's shuffles of the second series (0: no test).
    #[arg(long, default_value_t = 0)]
    shuffles: usize,
    /// The shuffles' seed (ChaCha8).
    #[arg(long, default_value_t = 0)]
    seed: u64,
    #[arg(long, value_enum, default_value = "json")]
    format: Format,
}

/// The most points and shuffles: far past what a velocity curve needs, short of a
/// computation that would not end.
const MAX_POINTS: usize = 100_000;
const MAX_SHUFFLES: usize = 100_000;

/// The similarity's settings from the flags `cdtw` and `compare` share, each checked.
pub fn settings(
    window: f64,
    points: usize,
    shuffles: usize,
    seed: u64,
) -> Result<Settings, Failure> {
    let window = finite("window", window)?;
    if !(0.0..=1.0).contains(&window) {
        return Err(Failure(format!(
            "--window {window}: the band's half-width is a fraction of the series' length, in [0, 1]"
        )));
    }
    if !(2..=MAX_POINTS).contains(&points) {
        return Err(Failure(format!(
            "--points {points}: resample to between 2 and {MAX_POINTS} points"
        )));
    }
    if shuffles > MAX_SHUFFLES {
        return Err(Failure(format!(
            "--shuffles {shuffles}: at most {MAX_SHUFFLES}"
        )));
    }
    Ok(Settings {
        window,
        points,
        shuffles,
        seed,
    })
}

/// Runs `liftchain cdtw`, its output into `o`.
pub fn run(a: Args, o: &mut String) -> Result<(), Failure> {
    let Format::Json = a.format;
    let settings = settings(a.window, a.points, a.shuffles, a.seed)?;
    let (sa, sb) = (read_series(&a.a)?, read_series(&a.b)?);
    let scored = score("series", &sa, &sb, &settings);
    let mut v = json!({
        "distance": scored.distance,
        "path_length": scored.path_length,
        "si": scored.si,
    });
    if let Some(test) = scored.permutation {
        v["p"] = json!(test.p);
        v["shuffles"] = json!(test.shuffles);
        v["seed"] = json!(test.seed);
        v["shuffles_at_least_observed"] = json!(test.at_least);
    }
    out!(o, "{v}");
    Ok(())
}

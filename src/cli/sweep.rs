//! `liftchain sweep`: a population of lifters, each a row of a CSV streamed as it is
//! computed on every core, with a progress bar on a terminal, a deterministic shard of the
//! population for batch schedulers, and summary figures.

use std::io::{BufWriter, IsTerminal as _};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};
use liftchain::actuation::Activation;
use liftchain::analysis::work_energy::WorkEnergy;
use liftchain::capacity::Press;
use liftchain::models::two_link_press::Model;
use liftchain::params::{self, SUBJECT};
use liftchain::sweep::{self, Dimension, Law, Population, Shard, Summary, What};
use serde::Deserialize;
use serde_json::json;

use super::{Failure, out};

/// Set by Ctrl-C (or SIGTERM, SIGHUP); the sweep stops after the chunk it is computing.
static STOP: AtomicBool = AtomicBool::new(false);

/// The most worker threads a sweep may start: far more than any machine's cores, far fewer
/// than would exhaust its memory for stacks.
const MOST_THREADS: usize = 1024;

/// The dimensions' help: how each is spelt.
const SPEC: &str = "a value, grid(FROM, TO, COUNT), uniform(LO, HI) or normal(MEAN, SD)";

#[derive(clap::Args)]
pub struct Args {
    /// What each row holds: `lifts` at the given torques (or at full effort), or each
    /// lifter's `thresholds` (or heaviest bar). Needed, here or in the config file.
    #[arg(long, value_enum)]
    what: Option<What>,
    /// A TOML file describing the population (keys as the flags, with `_` for `-`, for
    /// --what, --scenario, --law, the dimensions, --activation-dynamics, --draws and --seed;
    /// dimensions as numbers or as the flags spell them); the flags override it. The output
    /// flags (--out, --figures, --shard, --threads) are flags only.
    #[arg(long, value_name = "FILE.toml")]
    config: Option<PathBuf>,
    /// The scenario whose start posture every lifter takes. Default bench-press.
    #[arg(long, value_parser = ["bench-press", "overhead-press"])]
    scenario: Option<String>,
    /// How the lifters press: constant `torques` (τ1 and --tau2-ratio), or each joint at its
    /// `capacity` (torque–angle–velocity, `docs/parameters.md`) scaled by the strength
    /// factors. Default torques.
    #[arg(long, value_enum)]
    law: Option<SweepLaw>,
    /// The capacity law's shoulder strength factor (1: the source's lifter; 0.001 to 10),
    /// spelt as --body-mass-kg. Default 1.
    #[arg(long, allow_hyphen_values = true)]
    shoulder_strength: Option<Dimension>,
    /// The capacity law's elbow strength factor (0.001 to 10), spelt as --body-mass-kg.
    /// Default 1.
    #[arg(long, allow_hyphen_values = true)]
    elbow_strength: Option<Dimension>,
    /// With the capacity law, the activation rises from rest (time constant 15 ms) instead
    /// of being full from the start.
    #[arg(long)]
    activation_dynamics: bool,
    /// Body mass (kg, 20 to 300): a value, grid(FROM, TO, COUNT), uniform(LO, HI) or
    /// normal(MEAN, SD). Default 80.
    #[arg(long, allow_hyphen_values = true)]
    body_mass_kg: Option<Dimension>,
    /// Stature (m, 1 to 2.5), which scales the links and the hand; spelt as --body-mass-kg.
    /// Default 1.80.
    #[arg(long, allow_hyphen_values = true)]
    stature_m: Option<Dimension>,
    /// The grip: the track's distance from the shoulder (m, −1 to 1), spelt as
    /// --body-mass-kg. Default the scenario's.
    #[arg(long = "d", allow_hyphen_values = true)]
    d: Option<Dimension>,
    /// τ2 = K·τ1 (negative: an elbow extensor; −100 to 100), spelt as --body-mass-kg.
    /// Default 0.
    #[arg(long, allow_hyphen_values = true)]
    tau2_ratio: Option<Dimension>,
    /// Half the loaded bar, at each hand (kg, 0.5 to 300), spelt as --body-mass-kg. Default
    /// the scenario's.
    #[arg(long, allow_hyphen_values = true)]
    bar_half_mass_kg: Option<Dimension>,
    /// The shoulder torque τ1 for --what lifts, in N·m (0 to 5000; not in units of Mg as
    /// `simulate`'s --tau1-over-mg), spelt as --body-mass-kg.
    #[arg(long, allow_hyphen_values = true)]
    tau1_nm: Option<Dimension>,
    /// Lifters drawn per combination of the grid values (with no drawn dimension, each
    /// lifter repeated). Default 1.
    #[arg(long)]
    draws: Option<u64>,
    /// The seed of the drawn values (a whole number from 0). Default 0.
    #[arg(long)]
    seed: Option<u64>,
    /// The CSV to write, row by row as the lifters are done.
    #[arg(long, value_name = "FILE.csv")]
    out: PathBuf,
    /// Only the K-th of N equal, deterministic parts of the population (1 ≤ K ≤ N).
    #[arg(long, value_name = "K/N")]
    shard: Option<Shard>,
    /// Worker threads. Default: every core.
    #[arg(long)]
    threads: Option<usize>,
    /// Also write the summary figures (each threshold, the heaviest bar or the share of
    /// lifts completed against each dimension the population varies) into this folder.
    #[arg(long, value_name = "DIR")]
    figures: Option<PathBuf>,
}

/// How a sweep's lifters press.
#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum, Deserialize)]
#[serde(rename_all = "lowercase")]
enum SweepLaw {
    Torques,
    Capacity,
}

/// A dimension in a TOML file: a number, or text as the flags spell it.
#[derive(Deserialize)]
#[serde(
    untagged,
    expecting = "a number, or text such as \"grid(0.2, 0.3, 3)\", \"uniform(60, 100)\" or \"normal(80, 12.6)\""
)]
enum Value {
    Number(f64),
    Text(String),
}

/// A sweep's TOML file.
#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct File {
    what: Option<What>,
    scenario: Option<String>,
    law: Option<SweepLaw>,
    shoulder_strength: Option<Value>,
    elbow_strength: Option<Value>,
    activation_dynamics: Option<bool>,
    body_mass_kg: Option<Value>,
    stature_m: Option<Value>,
    d: Option<Value>,
    tau2_ratio: Option<Value>,
    bar_half_mass_kg: Option<Value>,
    tau1_nm: Option<Value>,
    draws: Option<u64>,
    seed: Option<u64>,
}

impl File {
    fn read(path: &Path) -> Result<File, Failure> {
        let text = params::read_parameter_file(path)?;
        toml::from_str(&text).map_err(|e| Failure(format!("{}: {e}", path.display())))
    }
}

/// The flag's dimension, else the file's, else `default`.
fn dimension(
    name: &str,
    flag: Option<Dimension>,
    file: Option<Value>,
    default: Option<f64>,
) -> Result<Option<Dimension>, Failure> {
    match (flag, file) {
        (Some(d), _) => Ok(Some(d)),
        (None, Some(Value::Number(x))) => Ok(Some(Dimension::Fixed(x))),
        (None, Some(Value::Text(t))) => t
            .parse()
            .map(Some)
            .map_err(|e| Failure(format!("`{name}` in the config file: {e}; give {SPEC}"))),
        (None, None) => Ok(default.map(Dimension::Fixed)),
    }
}

/// Checks that `folder` exists (made if missing) and takes a file.
fn writable_folder(folder: &Path) -> Result<(), Failure> {
    std::fs::create_dir_all(folder)
        .and_then(|()| tempfile::tempfile_in(folder).map(drop))
        .map_err(|e| {
            Failure(format!(
                "cannot write figures into {}: {e}",
                folder.display()
            ))
        })
}

/// Runs `liftchain sweep`, its summary (JSON) into `o`.
pub fn run(a: Args, o: &mut String) -> Result<(), Failure> {
    let file = match &a.config {
        Some(path) => File::read(path)?,
        None => File::default(),
    };
    let what = a.what.or(file.what).ok_or_else(|| {
        Failure("--what is needed: `lifts` (at given torques) or `thresholds`".into())
    })?;
    let name = a
        .scenario
        .as_deref()
        .or(file.scenario.as_deref())
        .unwrap_or("bench-press");
    let scenario = params::scenario(name)?;
    let press = Press::of_scenario(name).expect("a scenario `params::scenario` knows");
    let law = match a.law.or(file.law).unwrap_or(SweepLaw::Torques) {
        SweepLaw::Torques => Law::Torques,
        SweepLaw::Capacity => Law::Capacity(Activation::at_level(
            1.0,
            a.activation_dynamics || file.activation_dynamics == Some(true),
        )),
    };
    let fixed = |name, flag, value, default: f64| {
        dimension(name, flag, value, Some(default)).map(|d| d.expect("a default"))
    };
    let tau1_nm = dimension("tau1_nm", a.tau1_nm, file.tau1_nm, None)?;
    let tau2_ratio = dimension("tau2_ratio", a.tau2_ratio, file.tau2_ratio, None)?;
    let shoulder = dimension(
        "shoulder_strength",
        a.shoulder_strength,
        file.shoulder_strength,
        None,
    )?;
    let elbow = dimension(
        "elbow_strength",
        a.elbow_strength,
        file.elbow_strength,
        None,
    )?;
    let dynamics = a.activation_dynamics || file.activation_dynamics == Some(true);
    let no_effect =
        |flag: &str, why: &str| Err(Failure(format!("{flag} has no effect {why}; leave it out")));
    match (law, what, tau1_nm) {
        (Law::Torques, What::Lifts, None) => {
            return Err(Failure(format!(
                "--what lifts needs --tau1-nm (the shoulder torque, N·m): {SPEC}"
            )));
        }
        (Law::Torques, What::Thresholds, Some(_)) => {
            return no_effect(
                "--tau1-nm",
                "with --what thresholds (each lifter's threshold is found)",
            );
        }
        (Law::Capacity(_), _, Some(_)) => {
            return no_effect(
                "--tau1-nm",
                "with --law capacity (the joints press at capacity)",
            );
        }
        _ => {}
    }
    if law == Law::Torques {
        let given: Vec<&str> = [
            ("--shoulder-strength", shoulder.is_some()),
            ("--elbow-strength", elbow.is_some()),
            ("--activation-dynamics", dynamics),
        ]
        .into_iter()
        .filter_map(|(flag, given)| given.then_some(flag))
        .collect();
        if !given.is_empty() {
            return Err(Failure(format!(
                "{} {} no effect with constant torques (the capacity law's: give --law capacity, or leave {} out)",
                given.join(" and "),
                if given.len() == 1 { "has" } else { "have" },
                if given.len() == 1 { "it" } else { "them" },
            )));
        }
    } else if what == What::Thresholds
        && (a.bar_half_mass_kg.is_some() || file.bar_half_mass_kg.is_some())
    {
        return no_effect(
            "--bar-half-mass-kg",
            "with --law capacity --what thresholds (the heaviest bar is what is found)",
        );
    } else if tau2_ratio.is_some() {
        return no_effect(
            "--tau2-ratio",
            "with --law capacity (each joint presses at its own capacity)",
        );
    }
    let population = Population {
        scenario,
        press,
        law,
        body_mass_kg: fixed(
            "body_mass_kg",
            a.body_mass_kg,
            file.body_mass_kg,
            SUBJECT.body_mass_kg,
        )?,
        stature_m: fixed("stature_m", a.stature_m, file.stature_m, SUBJECT.stature_m)?,
        d_m: fixed("d", a.d, file.d, scenario.d_m)?,
        tau2_ratio: tau2_ratio.unwrap_or(Dimension::Fixed(0.0)),
        bar_half_mass_kg: fixed(
            "bar_half_mass_kg",
            a.bar_half_mass_kg,
            file.bar_half_mass_kg,
            scenario.bar_half_mass_kg,
        )?,
        tau1_nm,
        shoulder_strength: shoulder.unwrap_or(Dimension::Fixed(1.0)),
        elbow_strength: elbow.unwrap_or(Dimension::Fixed(1.0)),
        draws: a.draws.or(file.draws).unwrap_or(1),
        seed: a.seed.or(file.seed).unwrap_or(0),
    };
    let size = population.check()?;
    let shard = a.shard.unwrap_or(Shard::WHOLE);
    let range = shard.range(size);
    if let Some(n) = a.threads.filter(|n| !(1..=MOST_THREADS).contains(n)) {
        return Err(Failure(format!(
            "--threads {n}: give 1 to {MOST_THREADS} (or leave it out for every core)"
        )));
    }
    // Every output checked before any work, the figures' folder before the CSV is made.
    if let Some(folder) = &a.figures {
        writable_folder(folder)?;
    }
    let csv = std::fs::File::create(&a.out)
        .map_err(|e| Failure(format!("cannot write {}: {e}", a.out.display())))?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(a.threads.unwrap_or(0))
        .build()
        .map_err(|e| Failure(format!("cannot start the worker threads: {e}")))?;
    // Ctrl-C, and SIGTERM and SIGHUP (a batch scheduler's stop, a closed terminal). A second
    // handler (a second sweep in one process) is refused; the first still stops it.
    let _ = ctrlc::set_handler(|| STOP.store(true, Ordering::SeqCst));
    let total = range.end - range.start;
    let bar = if std::io::stderr().is_terminal() {
        let style = ProgressStyle::with_template(
            "{bar:40} {pos}/{len} lifters  {per_sec}  {elapsed} done, {eta} to go",
        )
        .map_err(|e| Failure(e.to_string()))?;
        ProgressBar::new(total).with_style(style)
    } else {
        ProgressBar::hidden()
    };
    let mut summary = Summary::new(&population, what);
    let started = Instant::now();
    let done = pool
        .install(|| {
            sweep::run(
                &population,
                what,
                range.clone(),
                BufWriter::new(csv),
                &STOP,
                &mut summary,
                |n| bar.set_position(n),
            )
        })
        .map_err(|e| Failure(format!("cannot write {}: {e}", a.out.display())))?;
    bar.finish_and_clear();
    let seconds = started.elapsed().as_secs_f64();
    let done = done.map_err(|i| {
        let rows = match i.done {
            0 => "no rows (the header only)".to_string(),
            n => format!(
                "the complete rows of the first {n} of this sweep's {total} lifters (indices {} to {})",
                range.start,
                range.start + n - 1
            ),
        };
        Failure(format!("interrupted: {} holds {rows}", a.out.display()))
    })?;
    let figures = match &a.figures {
        Some(folder) => summary.figures(folder)?,
        None => vec![],
    };
    let mut warnings = vec![];
    if population.draws > 1 && !population.is_random() {
        warnings.push(format!(
            "--draws {} with no drawn dimension: each lifter is repeated {0} times",
            population.draws
        ));
    }
    if a.figures.is_some() && figures.is_empty() {
        warnings.push(
            "no figures: the population varies no dimension (give a grid or a distribution)"
                .to_string(),
        );
    }
    let lifts: u64 = summary.outcomes.values().sum();
    if lifts > 0 && summary.outcomes.get("does-not-start") == Some(&lifts) {
        let (s, p) = params::Overrides::default().apply(&scenario)?;
        let start = WorkEnergy::<Model>::new(&p, s.theta1_0_rad)?.start_torque(0.0);
        warnings.push(format!(
            "no lift left its start: are the torques too small? --tau1-nm is in N·m (the project's subject needs {start:.0} N·m to start this scenario with τ2 = 0)"
        ));
    }
    let v = json!({
        "out": a.out,
        "lifters": done,
        "population": size,
        "shard": format!("{}/{}", shard.k, shard.n),
        "indices": [range.start, range.end],
        "seed": population.seed,
        "random": population.is_random(),
        "threads": pool.current_num_threads(),
        "seconds": seconds,
        "lifters_per_second": done as f64 / seconds,
        "with_reasons": summary.with_reasons,
        "outcomes": summary.outcomes,
        "warnings": warnings,
        "figures": figures,
        "summary": summary,
    });
    out!(o, "{v}");
    Ok(())
}

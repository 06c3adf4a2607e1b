//! The command line: the subcommands, one module each, over the shared argument and output
//! types of `args`. A run-time mistake is a `Failure`: one `error:` line and exit code 2.

mod args;
mod cdtw;
mod compare;
mod critical_grip;
mod equations;
mod eval;
mod fit;
mod lift_out;
mod max_lift;
mod paper;
mod params;
mod profile;
mod simulate;
mod statics;
mod sweep;
mod threshold;
mod trace;
mod what_if;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Planar link-chain models of the bench and overhead press.
#[derive(Parser)]
#[command(name = "liftchain", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Reproduce the article's figures (SVG and PNG) and numbers into report.md and
    /// report.json, each number beside the article's with its tolerance.
    Paper(paper::Args),
    /// The model's parameters for a scenario (SI units, radians; link 2 includes M).
    Params(params::Args),
    /// Simulate one lift from rest, with constant torques (τ1 in units of Mg, τ2 = K·τ1 or
    /// given in units of Mg) or a full-effort law (--law capacity|constant|hill|hill-elastic):
    /// the lift's outcome, located velocity extrema and samples.
    Simulate(simulate::Args),
    /// The heaviest bar a full-effort law (--law capacity|constant|hill|hill-elastic) still
    /// presses to full extension, by bisection on its mass, and that lift.
    // The bar's mass is what it finds: the flag is refused, so its help is left out.
    #[command(mut_arg("bar_half_mass_kg", |a| a.hide(true)))]
    MaxLift(max_lift::Args),
    /// A torque threshold for a fixed elbow-to-shoulder torque ratio, from the exact
    /// work–energy route (τ1 in units of Mg, M half the loaded bar).
    Threshold(threshold::Args),
    /// The critical grip d* for a torque ratio: below it τ1,eq has a local maximum on the
    /// way up (searched between 5 cm and 50 cm).
    CriticalGrip(critical_grip::Args),
    /// The equilibrium torques (in units of Mg) against the bar's height, from the start to
    /// full extension: τ1,eq and τ2,eq = K·τ1,eq, and τ2,eq with τ1 = 0.
    Statics(statics::Args),
    /// The equations at one state: theta2 (rad), omega2 (rad/s) and alpha2 (rad/s²) on the
    /// track, the bar height y_p (m), the reaction rx (9, N), tau1 from (18) and the static
    /// tau1_eq (19, N·m), and the joint reactions phi21, phi10 ([x, y], N).
    Eval(eval::Args),
    /// The derived equations of a model, for audits.
    Equations(equations::Args),
    /// The similarity of two series (CSV: time, value) as the article measures it: each
    /// resampled over normalised time, cDTW in a Sakoe–Chiba band, SI = N/(D + N); with
    /// --shuffles, the permutation test's p.
    Cdtw(cdtw::Args),
    /// A measured bar trace as read: columns, units, each repetition's concentric phase and
    /// landmarks; with --rep N --format csv, that rep's concentric velocity.
    Trace(trace::Args),
    /// A measured rep beside the model's lift: both curves' landmarks, SI and p per region
    /// and over the whole lift, into --out as compare.json, compare.md and overlay figures.
    Compare(compare::Args),
    /// The constant torques, or the capacity law's strengths and activation time, that best
    /// explain a measured rep (least squares on its velocity against height), with standard
    /// errors, into a JSON file `compare --fit` reads.
    Fit(fit::Args),
    /// The fitted lifter with another grip, load or strength: completes or not, its sticking
    /// region, the heaviest bar it would complete, and a figure beside the fitted lift.
    WhatIf(what_if::Args),
    /// Lifts at several loads: the linear load–velocity profile's 1RM at the minimal
    /// velocity threshold, beside the fitted lifter's heaviest bar, in one figure.
    Profile(profile::Args),
    /// A population of lifters (body mass, stature, grip, load, and the torque ratio or,
    /// with --law capacity, the strength factors: values, grids or seeded draws): each
    /// lifter's lift (--what lifts) or thresholds and critical grip, or heaviest bar (--what
    /// thresholds), as a CSV row streamed on every core; --shard K/N for one part.
    Sweep(sweep::Args),
}

pub use liftchain::app::Failure;

/// Appends a line to the command's output, which `main` writes once at the end.
macro_rules! out {
    ($o:ident, $($t:tt)*) => {{
        use std::fmt::Write as _;
        let _ = writeln!($o, $($t)*);
    }};
}
pub(crate) use out;

/// Runs one subcommand, its output into `o`.
fn run(command: Command, o: &mut String) -> Result<(), Failure> {
    match command {
        Command::Paper(a) => paper::run(a, o),
        Command::Params(a) => params::run(a, o),
        Command::Simulate(a) => simulate::run(a, o),
        Command::MaxLift(a) => max_lift::run(a, o),
        Command::Threshold(a) => threshold::run(a, o),
        Command::CriticalGrip(a) => critical_grip::run(a, o),
        Command::Statics(a) => statics::run(a, o),
        Command::Eval(a) => eval::run(a, o),
        Command::Equations(a) => equations::run(a, o),
        Command::Cdtw(a) => cdtw::run(a, o),
        Command::Trace(a) => trace::run(a, o),
        Command::Compare(a) => compare::run(a, o),
        Command::Fit(a) => fit::run(a, o),
        Command::WhatIf(a) => what_if::run(a, o),
        Command::Profile(a) => profile::run(a, o),
        Command::Sweep(a) => sweep::run(a, o),
    }
}

pub fn main() -> ExitCode {
    let mut o = String::new();
    let result = run(Cli::parse().command, &mut o).map(|()| o);
    liftchain::app::finish(result)
}

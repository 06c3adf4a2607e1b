//! `liftchain paper`: the article's figures and report, and a summary of how many rows hold.

use std::path::PathBuf;

use super::{Failure, out};

#[derive(clap::Args)]
pub struct Args {
    /// Where the figures and the report go.
    #[arg(long, default_value = "out/paper")]
    out: PathBuf,
}

/// Runs `liftchain paper`, its output into `o`.
pub fn run(Args { out }: Args, o: &mut String) -> Result<(), Failure> {
    let started = std::time::Instant::now();
    let report = liftchain::paper::run(&out)?;
    let judged: Vec<bool> = report.rows.iter().filter_map(|r| r.within).collect();
    let inside = judged.iter().filter(|w| **w).count();
    let pngs = report
        .figures
        .iter()
        .filter(|f| f.extension().is_some_and(|e| e == "png"))
        .count();
    out!(
        o,
        "wrote {pngs} figures (SVG and PNG), report.md and report.json to {} in {:.1} s",
        out.display(),
        started.elapsed().as_secs_f64()
    );
    out!(
        o,
        "{inside} of {} judged rows inside the article's tolerance or holding; {} rows not judged",
        judged.len(),
        report.rows.len() - judged.len()
    );
    for r in report.rows.iter().filter(|r| r.within == Some(false)) {
        out!(o, "  outside: {} ({})", r.quantity, r.note);
    }
    Ok(())
}

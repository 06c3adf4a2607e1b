//! `liftchain paper`: the article's figures and numbers, recomputed from the declared model
//! with the documented parameters, and a report that puts every number the article prints
//! (`article`) beside ours with its tolerance.

mod beyond;
mod dynamics;
mod error;
mod geometry;
mod press;
mod report;
mod rows;
mod statics;

use std::path::{Path, PathBuf};

use indicatif::{ProgressBar, ProgressStyle};

pub use error::PaperError;
pub use report::Report;
pub use rows::{Row, Tolerance};

use crate::article;
use crate::params::{BENCH_PRESS, OVERHEAD_PRESS};
use crate::plot::{Chart, draw};
use press::{Press, Thresholds, dynamics_lifts, thresholds};

/// The figures drawn so far and the rows found so far.
struct Output<'a> {
    out: &'a Path,
    figures: Vec<PathBuf>,
    rows: Vec<rows::Row>,
}

impl Output<'_> {
    fn figure(&mut self, name: &str, chart: Chart) -> Result<(), PaperError> {
        self.figures.extend(draw(&chart, &self.out.join(name))?);
        Ok(())
    }
}

/// Everything: figures into `out`, then `report.md` and `report.json`.
pub fn run(out: &Path) -> Result<Report, PaperError> {
    std::fs::create_dir_all(out).map_err(|source| PaperError::CreateFolder {
        path: out.to_owned(),
        source,
    })?;
    let bench = Press::new("bench press", article::BENCH_PRESS, BENCH_PRESS)?;
    let overhead = Press::new("overhead press", article::OVERHEAD_PRESS, OVERHEAD_PRESS)?;
    let bar = ProgressBar::new(12);
    bar.set_style(ProgressStyle::with_template(
        "{msg:28} [{bar:30}] {pos}/{len} {elapsed}",
    )?);
    let mut o = Output {
        out,
        figures: Vec::new(),
        rows: Vec::new(),
    };

    bar.set_message("geometry (Fig. 2)");
    o.figure("fig2a", geometry::figure(&bench, "2a")?)?;
    o.figure("fig2b", geometry::figure(&overhead, "2b")?)?;
    o.rows.extend(geometry::ranges(&bench)?);
    o.rows.extend(geometry::ranges(&overhead)?);
    bar.inc(1);

    bar.set_message("statics (Fig. 3)");
    let (charts, statics_rows) = statics::figures(&bench)?;
    for (name, chart) in ["fig3a", "fig3b", "fig3c", "fig3d"].into_iter().zip(charts) {
        o.figure(name, chart)?;
    }
    o.rows.extend(statics_rows);
    bar.inc(1);

    bar.set_message("critical grip (Fig. 4)");
    let (chart, grip_rows) = statics::critical_grips(&bench, &bar)?;
    o.figure("fig4", chart)?;
    o.rows.extend(grip_rows);
    bar.inc(1);

    // The bench press's lifts for τ2 = 0 and its second ratio, which the validation rows
    // read again.
    let names = ["fig5a", "fig5b", "fig5c", "fig5d"];
    let (_, plain) = dynamics_pair(&mut o, &bar, &bench, 0.0, "τ2 = 0", &names[..2])?;
    let (assisted_t, assisted) =
        dynamics_pair(&mut o, &bar, &bench, bench.k, bench.k_label(), &names[2..])?;
    let names = ["fig6a", "fig6b", "fig6c", "fig6d"];
    dynamics_pair(&mut o, &bar, &overhead, 0.0, "τ2 = 0", &names[..2])?;
    dynamics_pair(
        &mut o,
        &bar,
        &overhead,
        overhead.k,
        overhead.k_label(),
        &names[2..],
    )?;

    bar.set_message("beyond the article");
    for (press, kind) in [
        (&bench, crate::capacity::Press::Bench),
        (&overhead, crate::capacity::Press::Overhead),
    ] {
        let (charts, rows) = beyond::press_figures(press, kind)?;
        for (name, chart) in charts {
            o.figure(&name, chart)?;
        }
        o.rows.extend(rows);
    }
    bar.inc(1);

    bar.set_message("validation and report");
    o.rows.extend(dynamics::validation_rows(
        &bench,
        plain.near_failure(),
        &assisted_t,
        assisted.near_failure(),
    )?);
    o.rows.extend(dynamics::similarity_rows());
    // Rows of one section together, in the order the sections first appear.
    let first: Vec<&str> = o.rows.iter().map(|r| r.section).collect();
    o.rows
        .sort_by_key(|r| first.iter().position(|s| *s == r.section));
    let report = Report {
        rows: o.rows,
        figures: o.figures,
    };
    report::write(out, &report)?;
    bar.inc(1);
    bar.finish_and_clear();
    Ok(report)
}

/// One press and ratio: its thresholds, its four lifts, their two figures (`names`) and
/// their rows; the thresholds and lifts for the validation rows.
fn dynamics_pair(
    o: &mut Output<'_>,
    bar: &ProgressBar,
    press: &Press,
    k: f64,
    label: &str,
    names: &[&str],
) -> Result<(Thresholds, press::Lifts), PaperError> {
    bar.set_message(format!("{} {label}", press.name));
    let t = thresholds(press, k)?;
    let lifts = dynamics_lifts(press, k, &t)?;
    let [by_height, by_time] = dynamics::figures(press, label, &lifts, names)?;
    o.figure(names[0], by_height)?;
    o.figure(names[1], by_time)?;
    if press.reported.dynamics_printed {
        o.rows.extend(dynamics::bench_rows(press, k, &t, &lifts)?);
    } else {
        o.rows.extend(dynamics::overhead_rows(k, label, &t, &lifts));
    }
    bar.inc(1);
    Ok((t, lifts))
}

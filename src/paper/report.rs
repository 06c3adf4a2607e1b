//! The report `paper` writes: its rows and figures, as JSON and as Markdown.

use std::path::{Path, PathBuf};

use serde::Serialize;

use super::PaperError;
use super::rows::{Row, Tolerance};

/// What `paper` wrote and found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    pub rows: Vec<Row>,
    pub figures: Vec<PathBuf>,
}

/// Writes `report.json` and `report.md` into `out`.
pub(super) fn write(out: &Path, report: &Report) -> Result<(), PaperError> {
    let json = serde_json::to_string_pretty(report)?;
    let write = |name: &str, text: &str| {
        let path = out.join(name);
        crate::files::write_text(&path, text).map_err(|source| PaperError::Write { path, source })
    };
    write("report.json", &json)?;
    write("report.md", &markdown(report))
}

/// The report as a Markdown table per section, then the figures.
fn markdown(report: &Report) -> String {
    let mut md = String::from(
        "# liftchain paper: the article's numbers beside ours\n\n\
         Parameters: de Leva (1996) segments for an 80 kg, 1.80 m subject, link lengths from the \
         bench press's bar range (docs/parameters.md). Nothing is fitted to the article's results.\n\n",
    );
    let number = |x: Option<f64>| x.map_or(String::new(), |x| format!("{x:.4}"));
    let mut section = "";
    for r in &report.rows {
        if r.section != section {
            section = r.section;
            md.push_str(&format!("\n## {section}\n\n"));
            if section == super::beyond::SECTION {
                md.push_str(super::beyond::INTRO);
                md.push_str("\n\n");
            }
            md.push_str(
                "| quantity | unit | article | ours | difference | tolerance | within | note |\n|---|---|---|---|---|---|---|---|\n",
            );
        }
        // A relative tolerance beside a relative difference; an input, used as given, with
        // no tolerance digits of its own.
        let (tolerance, difference) = match (r.tolerance, r.difference, r.article) {
            (Tolerance::Relative(f), Some(d), Some(a)) if a != 0.0 => (
                format!("±{:.0} %", 100.0 * f),
                format!("{:+.2} %", 100.0 * d / a.abs()),
            ),
            (Tolerance::Absolute(a), d, _) if a < 1e-6 => ("as given".into(), number(d)),
            (Tolerance::Absolute(a), d, _) => (format!("±{a} {}", r.unit), number(d)),
            (_, d, _) => ("—".into(), number(d)),
        };
        let within = match r.within {
            Some(true) => "yes",
            Some(false) => "**no**",
            None => "not judged",
        };
        md.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} |\n",
            r.quantity,
            r.unit,
            number(r.article),
            number(r.ours),
            difference,
            tolerance,
            within,
            r.note
        ));
    }
    md.push_str("\n## Figures\n\n");
    for f in report
        .figures
        .iter()
        .filter(|f| f.extension().is_some_and(|e| e == "png"))
    {
        let name = f
            .file_name()
            .map(|n| n.to_string_lossy())
            .unwrap_or_default();
        md.push_str(&format!("![{name}]({name})\n"));
    }
    md
}

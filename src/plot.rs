//! Line charts of the paper's figures, drawn by plotters to SVG and PNG from one
//! description. PNG text uses DejaVu Sans, embedded (the `dejavu` crate), so the figures do
//! not depend on the machine's fonts.

use std::ops::Range;
use std::path::{Path, PathBuf};
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;
use thiserror::Error;

/// Why a chart cannot be drawn.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PlotError {
    #[error("a chart point ({x}, {y}) is not finite")]
    NotFinite { x: f64, y: f64 },
    #[error("a chart has no points")]
    Empty,
    /// The backend failed to draw or write the file.
    #[error("{}: {message}", .path.display())]
    Draw { path: PathBuf, message: String },
}

/// One curve of a chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    /// Drawn as points instead of a line (located events, markers).
    pub markers: bool,
    /// A guide (a track, a reference line): dashed, grey and behind the curves, so that a
    /// curve lying along it stays visible.
    pub guide: bool,
}

impl Series {
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>) -> Series {
        Series {
            label: label.into(),
            points,
            markers: false,
            guide: false,
        }
    }

    /// A guide line: dashed, grey, behind the curves.
    pub fn guide(label: impl Into<String>, points: Vec<(f64, f64)>) -> Series {
        Series {
            guide: true,
            ..Series::line(label, points)
        }
    }

    pub fn markers(label: impl Into<String>, points: Vec<(f64, f64)>) -> Series {
        Series {
            label: label.into(),
            points,
            markers: true,
            guide: false,
        }
    }
}

/// A chart: axes with units in their labels, the ranges shown and the curves.
#[derive(Debug, Clone, PartialEq)]
pub struct Chart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub x_range: Range<f64>,
    pub y_range: Range<f64>,
    pub series: Vec<Series>,
    /// Pixel size; a square one for the geometry figures.
    pub size: (u32, u32),
    /// Where the legend goes: the corner the curves leave empty.
    pub legend: Corner,
}

/// A corner of the plotting area.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Corner {
    UpperLeft,
    UpperRight,
    LowerLeft,
    LowerRight,
}

impl Chart {
    pub fn with_legend(self, legend: Corner) -> Chart {
        Chart { legend, ..self }
    }

    pub fn with_y_range(self, y_range: Range<f64>) -> Chart {
        Chart { y_range, ..self }
    }
}

impl Chart {
    /// The ranges that hold every point, with a margin.
    pub fn fit(
        title: &str,
        x_label: &str,
        y_label: &str,
        series: Vec<Series>,
    ) -> Result<Chart, PlotError> {
        let (x_range, y_range) = bounds(&series)?;
        Ok(Chart {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            x_range,
            y_range,
            series,
            size: (900, 620),
            legend: Corner::UpperLeft,
        })
    }
}

fn bounds(series: &[Series]) -> Result<(Range<f64>, Range<f64>), PlotError> {
    let points = series.iter().flat_map(|s| s.points.iter());
    let (mut x, mut y) = (
        (f64::INFINITY, f64::NEG_INFINITY),
        (f64::INFINITY, f64::NEG_INFINITY),
    );
    for &(a, b) in points {
        if !(a.is_finite() && b.is_finite()) {
            return Err(PlotError::NotFinite { x: a, y: b });
        }
        x = (x.0.min(a), x.1.max(a));
        y = (y.0.min(b), y.1.max(b));
    }
    if x.0 > x.1 {
        return Err(PlotError::Empty);
    }
    let pad = |(lo, hi): (f64, f64)| {
        let m = 0.05 * (hi - lo).max(1e-9);
        (lo - m)..(hi + m)
    };
    Ok((pad(x), pad(y)))
}

const FONT: &str = "sans-serif";

fn register_fonts() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The embedded font is a valid TrueType file; failure would leave PNG text blank.
        let _ = plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
    });
}

/// Writes `<stem>.svg` and `<stem>.png`, each whole or not at all; returns both paths.
pub fn draw(chart: &Chart, stem: &Path) -> Result<[PathBuf; 2], PlotError> {
    register_fonts();
    let svg = stem.with_extension("svg");
    let png = stem.with_extension("png");
    // Each drawn to a temporary file and renamed into place: a reader never sees half a
    // figure, a failed drawing leaves none.
    let whole = |path: &Path, draw: &dyn Fn(&Path) -> Result<(), PlotError>| {
        crate::files::write_with(path, draw).map_err(|e| match e {
            crate::files::WriteError::Writer(e) => e,
            crate::files::WriteError::Io { path, source } => PlotError::Draw {
                path,
                message: source.to_string(),
            },
        })
    };
    whole(&svg, &|t| {
        render(
            SVGBackend::new(t, chart.size).into_drawing_area(),
            chart,
            &svg,
        )
    })?;
    whole(&png, &|t| {
        render(
            BitMapBackend::new(t, chart.size).into_drawing_area(),
            chart,
            &png,
        )
    })?;
    Ok([svg, png])
}

/// Draws the chart on a backend that writes `path`; the backend's error names the file.
fn render<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    c: &Chart,
    path: &Path,
) -> Result<(), PlotError>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| PlotError::Draw {
        path: path.to_owned(),
        message: e.to_string(),
    };
    root.fill(&WHITE).map_err(e)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(&c.title, (FONT, 22))
        .margin(18)
        .x_label_area_size(50)
        .y_label_area_size(70)
        .build_cartesian_2d(c.x_range.clone(), c.y_range.clone())
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc(&c.x_label)
        .y_desc(&c.y_label)
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 17))
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(e)?;
    let grey = BLACK.mix(0.45);
    for s in c.series.iter().filter(|s| s.guide) {
        let a = chart
            .draw_series(DashedLineSeries::new(
                s.points.iter().copied(),
                8,
                6,
                grey.stroke_width(2),
            ))
            .map_err(e)?;
        if !s.label.is_empty() {
            a.label(&s.label).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 22, y)], grey.stroke_width(2))
            });
        }
    }
    for (i, s) in c.series.iter().enumerate().filter(|(_, s)| !s.guide) {
        let colour = Palette99::pick(i).to_rgba();
        // The legend shows a marker series by its dot and a curve by its line.
        if s.markers {
            let a = chart
                .draw_series(s.points.iter().map(|&p| Circle::new(p, 5, colour.filled())))
                .map_err(e)?;
            if !s.label.is_empty() {
                a.label(&s.label)
                    .legend(move |(x, y)| Circle::new((x + 11, y), 5, colour.filled()));
            }
        } else {
            let a = chart
                .draw_series(LineSeries::new(
                    s.points.iter().copied(),
                    colour.stroke_width(2),
                ))
                .map_err(e)?;
            if !s.label.is_empty() {
                a.label(&s.label).legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 22, y)], colour.stroke_width(3))
                });
            }
        }
    }
    chart
        .configure_series_labels()
        .label_font((FONT, 15))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(match c.legend {
            Corner::UpperLeft => SeriesLabelPosition::UpperLeft,
            Corner::UpperRight => SeriesLabelPosition::UpperRight,
            Corner::LowerLeft => SeriesLabelPosition::LowerLeft,
            Corner::LowerRight => SeriesLabelPosition::LowerRight,
        })
        .draw()
        .map_err(e)?;
    root.present().map_err(e)
}

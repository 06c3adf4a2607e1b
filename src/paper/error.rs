//! Why `paper` could not finish.

use std::path::PathBuf;

use thiserror::Error;

use crate::analysis::statics::GripError;
use crate::model::DynamicsError;
use crate::params::ParamsError;
use crate::plot::PlotError;
use crate::simulate::SimulationError;

/// A step of the reproduction that failed, with what it was computing.
#[derive(Debug, Error)]
pub enum PaperError {
    #[error("cannot create the output folder {}: {source}", .path.display())]
    CreateFolder {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("cannot write {}: {source}", .path.display())]
    Write {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error(transparent)]
    Params(#[from] ParamsError),
    #[error(transparent)]
    Plot(#[from] PlotError),
    #[error(transparent)]
    Grip(#[from] GripError<ParamsError>),
    #[error("{press} at τ1 = {tau1_over_mg} Mg: {source}")]
    Simulation {
        press: &'static str,
        tau1_over_mg: f64,
        source: SimulationError,
    },
    #[error("{press}: the simulated failure threshold: {source}")]
    SimulatedThreshold {
        press: &'static str,
        source: SimulationError,
    },
    /// An equation that cannot be evaluated where a figure or row needs it.
    #[error("{what}: {source}")]
    Dynamics { what: String, source: DynamicsError },
    #[error("{press}: a maximal lift: {source}")]
    Effort {
        press: &'static str,
        source: Box<crate::effort::MaxLiftError>,
    },
    #[error("the report as JSON: {0}")]
    Json(#[from] serde_json::Error),
    #[error("the progress bar's template: {0}")]
    Progress(#[from] indicatif::style::TemplateError),
}

impl PaperError {
    /// A dynamics error, said to be about `what`.
    pub(crate) fn at(what: impl Into<String>) -> impl FnOnce(DynamicsError) -> PaperError {
        let what = what.into();
        move |source| PaperError::Dynamics { what, source }
    }
}

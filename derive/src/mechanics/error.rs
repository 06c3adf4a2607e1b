//! Mistakes in a model description, each naming the element (and field) it is about, so the
//! macro can point at the token and a reader knows what to write instead.

use thiserror::Error;

/// Which element of a description an error is about (ordered, so that it can key a map).
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
pub enum Place {
    Model,
    Gravity,
    Link {
        name: String,
        field: Option<&'static str>,
    },
    Joint {
        name: String,
        field: Option<&'static str>,
    },
    Muscle {
        name: String,
        field: Option<&'static str>,
    },
    PointMass {
        name: String,
        field: Option<&'static str>,
    },
    Constraint {
        name: String,
        field: Option<&'static str>,
    },
    Independent,
}

/// A mistake in a model description.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("{message}")]
pub struct ModelError {
    pub place: Place,
    pub message: String,
}

impl ModelError {
    pub(crate) fn new(place: Place, message: impl Into<String>) -> ModelError {
        ModelError {
            place,
            message: message.into(),
        }
    }
}

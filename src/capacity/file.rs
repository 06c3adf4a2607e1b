//! A lifter's own capacity rows, from a TOML file: each value the file gives replaces the
//! source row's (a τ_max measured on one's own dynamometer, say), the rest stay the source's.

use std::borrow::Cow;
use std::path::Path;

use serde::Deserialize;

use super::{CapacityError, JointCapacity, Press};
use crate::files::read_input;
use crate::params::given_into;

/// The values of one joint's row that a file changes (SI units, as `JointCapacity` names
/// them); `source` names the changed row (else the file and the source row do).
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RowChanges {
    pub source: Option<String>,
    pub tau_max_nm: Option<f64>,
    pub omega_max_rad_s: Option<f64>,
    pub angle_opt_rad: Option<f64>,
    pub width_rad: Option<f64>,
    pub eccentric_plateau: Option<f64>,
    pub tv_at_half_omega_max: Option<f64>,
    pub passive_zero_rad: Option<f64>,
    pub passive_one_rad: Option<f64>,
}

/// A capacity file: a `[shoulder]` and an `[elbow]` table, each optional.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CapacityFile {
    pub shoulder: Option<RowChanges>,
    pub elbow: Option<RowChanges>,
}

impl CapacityFile {
    /// Reads and parses the file; unknown tables and keys are errors, so a misspelt name
    /// is not lost.
    pub fn read(path: &Path) -> Result<CapacityFile, CapacityError> {
        let text =
            read_input(path, "the capacity file").map_err(|e| CapacityError(e.to_string()))?;
        toml::from_str(&text).map_err(|e| {
            CapacityError(format!(
                "the capacity file {} is not valid: {e}",
                path.display()
            ))
        })
    }

    /// The press's source rows (shoulder, elbow) with this file's values, each row checked;
    /// `label` (the file's name) names a changed row that gives no `source` of its own.
    pub fn rows(&self, press: Press, label: &str) -> Result<[JointCapacity; 2], CapacityError> {
        let [shoulder, elbow] = press.source_rows();
        let rows = [
            changed(shoulder, self.shoulder.as_ref(), label),
            changed(elbow, self.elbow.as_ref(), label),
        ];
        for (row, table) in rows.iter().zip(["shoulder", "elbow"]) {
            row.check()
                .map_err(|e| CapacityError(format!("{label} [{table}]: {e}")))?;
        }
        Ok(rows)
    }
}

/// `row` with the values `changes` gives.
fn changed(mut row: JointCapacity, changes: Option<&RowChanges>, label: &str) -> JointCapacity {
    let Some(c) = changes else { return row };
    let any = given_into([
        (&mut row.tau_max_nm, c.tau_max_nm),
        (&mut row.omega_max_rad_s, c.omega_max_rad_s),
        (&mut row.angle_opt_rad, c.angle_opt_rad),
        (&mut row.width_rad, c.width_rad),
        (&mut row.eccentric_plateau, c.eccentric_plateau),
        (&mut row.tv_at_half_omega_max, c.tv_at_half_omega_max),
        (&mut row.passive_zero_rad, c.passive_zero_rad),
        (&mut row.passive_one_rad, c.passive_one_rad),
    ]);
    row.source = match &c.source {
        Some(name) => Cow::Owned(name.clone()),
        None if any => Cow::Owned(format!("{} as {label} changes it", row.source)),
        None => row.source,
    };
    row
}

//! The Savitzky–Golay differentiator that turns a bar's position into its velocity: at each
//! sample, the least-squares polynomial of `order` through the `window` samples around it
//! (fewer-sided at the ends), differentiated there (Savitzky & Golay 1964, Anal Chem 36:1627).

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

/// The differentiator's settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SavitzkyGolay {
    /// Samples in each fit, odd.
    pub window: usize,
    /// The fitted polynomial's degree.
    pub order: usize,
}

impl SavitzkyGolay {
    /// A window of `window_s` seconds at the spacing `dt_s` (odd, at least order + 2 samples).
    pub fn for_spacing(window_s: f64, dt_s: f64, order: usize) -> SavitzkyGolay {
        let n = ((window_s / dt_s).round() as usize).max(order + 2);
        SavitzkyGolay {
            window: n | 1,
            order,
        }
    }

    /// The first derivative of `y`, sampled every `dt` (s), at every sample.
    pub fn derivative(&self, y: &[f64], dt: f64) -> Result<Vec<f64>, String> {
        if self.order < 1 || self.window <= self.order || self.window % 2 == 0 {
            return Err(format!(
                "a Savitzky–Golay differentiator needs an odd window above its order ≥ 1 (window {}, order {})",
                self.window, self.order
            ));
        }
        if y.len() < self.window {
            return Err(format!(
                "{} samples are fewer than the differentiator's window of {}",
                y.len(),
                self.window
            ));
        }
        let half = self.window / 2;
        // The weights for the derivative at offset `at` of a window starting at the sample's
        // index minus `at`: row 1 of (JᵀJ)⁻¹Jᵀ, J the Vandermonde matrix of the offsets.
        let weights = |at: usize| -> Result<DVector<f64>, String> {
            let j = DMatrix::from_fn(self.window, self.order + 1, |k, p| {
                (k as f64 - at as f64).powi(p as i32)
            });
            let normal = (j.transpose() * &j)
                .try_inverse()
                .ok_or("the differentiator's normal equations are singular")?;
            Ok((normal * j.transpose()).row(1).transpose())
        };
        let centre = weights(half)?;
        let mut out = Vec::with_capacity(y.len());
        let last_start = y.len() - self.window;
        for i in 0..y.len() {
            let edge;
            let (start, w) = if i < half {
                edge = weights(i)?;
                (0, &edge)
            } else if i > last_start + half {
                edge = weights(i - last_start)?;
                (last_start, &edge)
            } else {
                (i - half, &centre)
            };
            let d: f64 = w
                .iter()
                .zip(&y[start..start + self.window])
                .map(|(a, b)| a * b)
                .sum();
            out.push(d / dt);
        }
        Ok(out)
    }
}

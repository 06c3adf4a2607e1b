//! Linear interpolation in a series of (x, y) points.

/// The value at `x` of the series `curve` (at least two points, x strictly increasing), by
/// linear interpolation between its two points around `x`, held at the end values outside
/// their span.
pub fn interpolate(curve: &[(f64, f64)], x: f64) -> f64 {
    let k = curve.partition_point(|s| s.0 < x).clamp(1, curve.len() - 1);
    let ((xa, ya), (xb, yb)) = (curve[k - 1], curve[k]);
    ya + (yb - ya) * ((x - xa) / (xb - xa)).clamp(0.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn between_points_the_line_outside_the_ends() {
        let curve = [(0.0, 1.0), (1.0, 3.0), (3.0, -1.0)];
        assert_eq!(interpolate(&curve, 0.5), 2.0);
        assert_eq!(interpolate(&curve, 2.0), 1.0);
        assert_eq!(interpolate(&curve, 1.0), 3.0);
        assert_eq!(interpolate(&curve, -1.0), 1.0);
        assert_eq!(interpolate(&curve, 5.0), -1.0);
    }
}

//! Angles read modulo a full turn.

use std::f64::consts::TAU;

/// The angle `x` (rad) less the whole turns that bring it within half a turn of zero, into
/// [−π, π].
pub fn within_half_turn(x: f64) -> f64 {
    x - TAU * (x / TAU).round()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn whole_turns_are_taken_off_and_nothing_else() {
        for (x, want) in [
            (0.3, 0.3),
            (0.3 + TAU, 0.3),
            (-0.3 - 3.0 * TAU, -0.3),
            (3.0, 3.0),
        ] {
            assert!((within_half_turn(x) - want).abs() <= 1e-12, "{x}");
        }
        assert!((within_half_turn(PI + 0.1) - (0.1 - PI)).abs() <= 1e-12);
    }
}

//! Chebyshev series on one panel [−1, 1]: the series through a function's values at the
//! first-kind points, its antiderivative, and its value anywhere by Clenshaw's recurrence
//! (Trefethen, *Approximation Theory and Approximation Practice*, SIAM 2013, ch. 3 and 19).
//! The exact lift's time quadrature and its inversion at the sample times run on these.

use std::sync::LazyLock;

/// The points of one panel: a series of degree `POINTS − 1`.
pub const POINTS: usize = 16;

/// cos(π j (k + ½) / n) for j, k < n: the discrete cosine transform from the values at the
/// points to the coefficients, computed once.
static COSINES: LazyLock<[[f64; POINTS]; POINTS]> = LazyLock::new(|| {
    let mut c = [[0.0; POINTS]; POINTS];
    for (j, row) in c.iter_mut().enumerate() {
        for (k, x) in row.iter_mut().enumerate() {
            *x = (std::f64::consts::PI * j as f64 * (k as f64 + 0.5) / POINTS as f64).cos();
        }
    }
    c
});

/// The first-kind points x_k = cos(π (k + ½) / n), k = 0 … n − 1, in descending order: none
/// is an end of the panel, so a function singular there (0/0) is never evaluated at it.
pub fn points() -> [f64; POINTS] {
    std::array::from_fn(|k| COSINES[1][k])
}

/// f(x) ≈ Σ a_j T_j(x) on [−1, 1]; one coefficient more than an interpolant has, for the
/// antiderivative.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Series {
    a: [f64; POINTS + 1],
}

impl Series {
    /// The interpolant through `values` at `points()`.
    pub fn interpolate(values: &[f64; POINTS]) -> Series {
        let mut a = [0.0; POINTS + 1];
        for (j, aj) in a.iter_mut().take(POINTS).enumerate() {
            let sum: f64 = values.iter().zip(&COSINES[j]).map(|(f, c)| f * c).sum();
            *aj = sum * if j == 0 { 1.0 } else { 2.0 } / POINTS as f64;
        }
        Series { a }
    }

    /// Whether the series keeps one sign on [−1, 1]: |a_0| > Σ_{j≥1} |a_j|, since
    /// |T_j| ≤ 1 there. (A series may keep its sign without passing this test.)
    pub fn keeps_sign(&self) -> bool {
        self.a[0].abs() > self.a[1..].iter().map(|x| x.abs()).sum::<f64>()
    }

    /// The size of the last two coefficients: the interpolant's error, where the series
    /// converges geometrically.
    pub fn tail(&self) -> f64 {
        self.a[POINTS - 1].abs() + self.a[POINTS - 2].abs()
    }

    /// The largest coefficient's size: the function's scale on the panel.
    pub fn scale(&self) -> f64 {
        self.a.iter().fold(0.0, |m, x| m.max(x.abs()))
    }

    /// The antiderivative F with F(−1) = 0: b_1 = a_0 − a_2/2, b_j = (a_{j−1} − a_{j+1})/(2j).
    pub fn integral(&self) -> Series {
        let a = |j: usize| if j <= POINTS { self.a[j] } else { 0.0 };
        let mut b = [0.0; POINTS + 1];
        b[1] = a(0) - a(2) / 2.0;
        for (j, bj) in b.iter_mut().enumerate().skip(2) {
            *bj = (a(j - 1) - a(j + 1)) / (2.0 * j as f64);
        }
        // T_j(−1) = (−1)^j.
        b[0] = -b
            .iter()
            .enumerate()
            .skip(1)
            .map(|(j, x)| if j % 2 == 0 { *x } else { -x })
            .sum::<f64>();
        Series { a: b }
    }

    /// The derivative: b_{j−1} = b_{j+1} + 2 j a_j from the top, b_0 halved.
    pub fn derivative(&self) -> Series {
        let mut b = [0.0; POINTS + 1];
        for j in (1..=POINTS).rev() {
            let above = if j < POINTS { b[j + 1] } else { 0.0 };
            b[j - 1] = above + 2.0 * j as f64 * self.a[j];
        }
        b[0] /= 2.0;
        Series { a: b }
    }

    /// The series at x, by Clenshaw's recurrence.
    pub fn at(&self, x: f64) -> f64 {
        let (mut b1, mut b2) = (0.0, 0.0);
        for &aj in self.a[1..].iter().rev() {
            (b1, b2) = (2.0 * x * b1 - b2 + aj, b1);
        }
        x * b1 - b2 + self.a[0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn series_of(f: impl Fn(f64) -> f64) -> Series {
        Series::interpolate(&points().map(f))
    }

    #[test]
    fn the_interpolant_of_a_smooth_function_is_it_to_rounding() {
        let s = series_of(|x| (2.0 * x).exp());
        for i in 0..=40 {
            let x = -1.0 + i as f64 / 20.0;
            assert!((s.at(x) - (2.0 * x).exp()).abs() <= 1e-12, "x {x}");
        }
        // a_j ≈ 2 I_j(2): the tail is a_14 + a_15 ≈ 2.6e-11.
        assert!(s.tail() <= 5e-11, "{}", s.tail());
        // A polynomial of lower degree is reproduced with a zero tail.
        let p = series_of(|x| 3.0 * x * x - x + 0.5);
        assert!(p.tail() <= 1e-14, "{}", p.tail());
        assert!(
            (p.at(0.3) - (0.27 - 0.3 + 0.5)).abs() <= 1e-14,
            "{}",
            p.at(0.3)
        );
    }

    #[test]
    fn the_integral_is_the_antiderivative_from_the_left_end() {
        let s = series_of(|x| (2.0 * x).exp()).integral();
        for i in 0..=40 {
            let x = -1.0 + i as f64 / 20.0;
            let exact = ((2.0 * x).exp() - (-2.0f64).exp()) / 2.0;
            assert!((s.at(x) - exact).abs() <= 1e-12, "x {x}: {}", s.at(x));
        }
        assert!(s.at(-1.0).abs() <= 1e-15);
    }

    #[test]
    fn the_derivative_is_the_function_s() {
        let s = series_of(|x| (2.0 * x).exp()).derivative();
        for i in 0..=40 {
            let x = -1.0 + i as f64 / 20.0;
            assert!(
                (s.at(x) - 2.0 * (2.0 * x).exp()).abs() <= 1e-9,
                "x {x}: {}",
                s.at(x)
            );
        }
        let p = series_of(|x| 3.0 * x * x - x + 0.5).derivative();
        assert!((p.at(0.3) - (1.8 - 1.0)).abs() <= 1e-13, "{}", p.at(0.3));
        // 6x − 1 changes sign on the panel; 2x + 3 does not, and says so.
        let q = series_of(|x| x * x + 3.0 * x).derivative();
        assert!(!p.keeps_sign() && q.keeps_sign());
    }

    #[test]
    fn a_function_with_a_near_singularity_shows_in_the_tail() {
        // 1/(x − 1.01): a pole just off the panel; sixteen points cannot follow it.
        let s = series_of(|x| 1.0 / (x - 1.01));
        assert!(s.tail() > 1e-3 * s.scale(), "{}", s.tail());
    }
}

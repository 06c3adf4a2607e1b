//! The fibre curves of De Groote et al. 2016 (Ann Biomed Eng 44:2922, with the constants
//! `sympy.physics.biomechanics` has): active and passive force–length and force–velocity,
//! each normalised by the maximal isometric force. (Their tendon curve goes with an elastic
//! tendon, which liftchain does not build.)

/// The active force–length curve's constants: three Gaussian-like terms
/// b₁ exp(−½ ((l̃ − b₂)/(b₃ + b₄ l̃))²).
const ACTIVE: [[f64; 4]; 3] = [
    [0.814, 1.06, 0.162, 0.0633],
    [0.433, 0.717, -0.0299, 0.2],
    [0.1, 1.0, 0.354, 0.0],
];

/// f_L(l̃), l̃ the fibre length over the optimal one.
pub fn active_length(l: f64) -> f64 {
    ACTIVE
        .iter()
        .map(|[b1, b2, b3, b4]| {
            let z = (l - b2) / (b3 + b4 * l);
            b1 * (-0.5 * z * z).exp()
        })
        .sum()
}

/// The passive curve's strain at one isometric force and its shape factor.
const PASSIVE: (f64, f64) = (0.6, 4.0);

/// f_PE(l̃) = (exp(k (l̃ − 1)/e₀) − 1)/(exp(k) − 1): 0 at the optimal length, 1 at 1 + e₀.
pub fn passive_length(l: f64) -> f64 {
    let (e0, k) = PASSIVE;
    (k * (l - 1.0) / e0).exp_m1() / k.exp_m1()
}

/// The force–velocity curve's constants d₁…d₄ (−0.318 is the paper's, not −1/π).
#[allow(clippy::approx_constant)]
const VELOCITY: [f64; 4] = [-0.318, -8.149, -0.374, 0.886];

/// f_V(ṽ) = d₁ ln(d₂ ṽ + d₃ + √((d₂ ṽ + d₃)² + 1)) + d₄, ṽ the fibre's lengthening
/// velocity over its maximal shortening one (negative shortening): 0 near ṽ = −1, 1.0023
/// at 0, rising to about 1.8 when lengthening.
pub fn velocity(v: f64) -> f64 {
    let [d1, d2, d3, d4] = VELOCITY;
    d1 * (d2 * v + d3).asinh() + d4
}

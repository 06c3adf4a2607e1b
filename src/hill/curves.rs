//! The fibre curves of De Groote et al. 2016 (Ann Biomed Eng 44:2922, with the constants
//! `sympy.physics.biomechanics` has): active and passive force–length and force–velocity,
//! each normalised by the maximal isometric force, and the tendon's force–length curve of the
//! elastic tendon, with the inverses the tendon-force-explicit formulation needs.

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

/// ṽ at which f_V(ṽ) = `f`, the inverse of `velocity` (defined for every f: the curve is an
/// inverse hyperbolic sine).
pub fn velocity_inverse(f: f64) -> f64 {
    let [d1, d2, d3, d4] = VELOCITY;
    (((f - d4) / d1).sinh() - d3) / d2
}

/// The tendon curve's constants c₀ … c₃: f_T(l̃_T) = c₀ exp(c₃ (l̃_T − c₁)) − c₂, 1 at a
/// strain of 4.9 % (c₃ to SymPy's digits).
#[allow(clippy::excessive_precision)]
const TENDON: [f64; 4] = [0.2, 0.995, 0.25, 33.936_693_773_116_89];

/// f_T(l̃_T), l̃_T the tendon's length over its slack length: the tendon force over the
/// maximal isometric force (−0.013 at l̃_T = 1 and zero at 1.0016, as published).
pub fn tendon_length(l: f64) -> f64 {
    let [c0, c1, c2, c3] = TENDON;
    c0 * (c3 * (l - c1)).exp() - c2
}

/// l̃_T at which f_T(l̃_T) = `f`, the inverse of `tendon_length`: defined for f > −c₂ = −0.25
/// (NaN below, where no tendon length gives the force).
pub fn tendon_length_inverse(f: f64) -> f64 {
    let [c0, c1, c2, c3] = TENDON;
    c1 + ((f + c2) / c0).ln() / c3
}

/// df_T/dl̃_T where the tendon force is `f` = f_T(l̃_T): c₃ (f + c₂).
pub fn tendon_stiffness(f: f64) -> f64 {
    let [_, _, c2, c3] = TENDON;
    c3 * (f + c2)
}

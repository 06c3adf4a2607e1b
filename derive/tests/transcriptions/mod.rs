//! The article's printed equations (Evangelista et al. 2025, doi:10.3390/jfmk10030322),
//! transcribed by hand. This is the one place where formulas of the source are written out
//! by hand; everything else derives them.
#![allow(dead_code)]

use liftchain_derive::{Expr, Symbols};

/// The article's symbols. M is folded into link 2, as the article defines.
pub fn symbols() -> Symbols {
    Symbols::new()
        .with(
            &[
                "m1", "m2", "l1", "l2", "lc1", "lc2", "I1", "I2", "g", "d", "k",
            ],
            &["theta1", "theta2"],
            &["tau1", "tau2", "rx"],
        )
        .unwrap()
}

/// One of the article's symbols, at a derivative order.
pub fn s(name: &str, order: u8) -> liftchain_derive::Symbol {
    symbols().lookup(name, order).unwrap()
}

pub fn parse(text: &str) -> Expr {
    Expr::parse(text, &symbols()).unwrap_or_else(|e| panic!("transcription `{text}`: {e}"))
}

/// (1) as a residual: l1 cos θ1 + l2 cos θ2 − d = 0.
pub const EQ1: &str = "l1*cos(theta1) + l2*cos(theta2) - d";
/// (A1) cos θ2.
pub const A1_COS: &str = "d/l2 - (l1/l2)*cos(theta1)";
/// (A1) sin θ2, elbow above the track line.
pub const A1_SIN: &str = "sqrt(1 - (d/l2 - (l1/l2)*cos(theta1))^2)";
/// (A1) sin(θ2 − θ1) and cos(θ2 − θ1).
pub const A1_SIN_DIFF: &str = "cos(theta1)*sin(theta2) - sin(theta1)*cos(theta2)";
pub const A1_COS_DIFF: &str = "cos(theta1)*cos(theta2) + sin(theta1)*sin(theta2)";
/// (2) dθ2/dθ1.
pub const EQ2: &str = "-(l1*sin(theta1))/(l2*sin(theta2))";
/// (3) θ̇2.
pub const EQ3: &str = "-(l1*sin(theta1))/(l2*sin(theta2)) * theta1'";
/// (4) θ̈2.
pub const EQ4: &str = "-(l1*sin(theta1))/(l2*sin(theta2))*theta1'' - (l1*cos(theta1))/(l2*sin(theta2))*theta1'^2 \
                       - (l1*sin(theta1))^2*l2*cos(theta2)/(l2*sin(theta2))^3*theta1'^2";
/// (7) (J2C2 × m2 a(J2))·k̂.
pub const EQ7: &str = "m2*lc2*l1*(theta1''*cos(theta2 - theta1) + theta1'^2*sin(theta2 - theta1))";
/// (8) τ2.
pub const EQ8: &str = "m2*g*lc2*cos(theta2) + rx*l2*sin(theta2) + I2*theta2'' \
                       + m2*lc2*l1*(theta1''*cos(theta2 - theta1) + theta1'^2*sin(theta2 - theta1))";
/// (9) R_x.
pub const EQ9: &str = "1/(l2*sin(theta2)) * (tau2 - m2*g*lc2*cos(theta2) - I2*theta2'' \
                       - m2*lc2*l1*(theta1''*cos(theta2 - theta1) + theta1'^2*sin(theta2 - theta1)))";
/// (A2) a(C2) and a(C1), by components (a(J2) = θ̈1 l1 ŵ1 − θ̇1² l1 û1; a(C2) = a(J2) + θ̈2 lC2 ŵ2 − θ̇2² lC2 û2).
pub const A2_C2_X: &str = "-theta1''*l1*sin(theta1) - theta1'^2*l1*cos(theta1) - theta2''*lc2*sin(theta2) - theta2'^2*lc2*cos(theta2)";
pub const A2_C2_Y: &str = "theta1''*l1*cos(theta1) - theta1'^2*l1*sin(theta1) + theta2''*lc2*cos(theta2) - theta2'^2*lc2*sin(theta2)";
pub const A2_C1_X: &str = "-theta1''*lc1*sin(theta1) - theta1'^2*lc1*cos(theta1)";
pub const A2_C1_Y: &str = "theta1''*lc1*cos(theta1) - theta1'^2*lc1*sin(theta1)";
/// (11) Φ21 = m2 a(C2) − m2 g⃗ − R_x î (no muscles), by components, with g⃗ = −g ĵ.
pub fn eq11() -> [Expr; 2] {
    let m2 = parse("m2");
    [
        &m2 * parse(A2_C2_X) - parse("rx"),
        &m2 * parse(A2_C2_Y) + &m2 * parse("g"),
    ]
}
/// (14) (J1J2 × m2 a(C2))·k̂.
pub const EQ14: &str =
    "m2*l1^2*theta1'' + m2*l1*lc2*(theta2''*cos(theta2 - theta1) - theta2'^2*sin(theta2 - theta1))";
/// (18) τ1, with R_x from (9).
pub const EQ18: &str = "tau2*(1 + (l1*sin(theta1))/(l2*sin(theta2))) + m1*g*lc1*cos(theta1) + m2*g*l1*cos(theta1) \
                        + (I1 + m2*l1^2)*theta1'' + m2*l1*lc2*(theta2''*cos(theta2 - theta1) - theta2'^2*sin(theta2 - theta1)) \
                        - (l1*sin(theta1))/(l2*sin(theta2))*(m2*g*lc2*cos(theta2) + I2*theta2'' \
                        + m2*lc2*l1*(theta1''*cos(theta2 - theta1) + theta1'^2*sin(theta2 - theta1)))";
/// (19) τ1 at equilibrium.
pub const EQ19: &str = "tau2*(1 + (l1*sin(theta1))/(l2*sin(theta2))) + m1*g*lc1*cos(theta1) + m2*g*l1*cos(theta1) \
                        - m2*g*lc2*(l1*sin(theta1))/(l2*sin(theta2))*cos(theta2)";
/// (20) τ1,eq with τ2 = 0.
pub const EQ20: &str = "m1*g*lc1*cos(theta1) + m2*g*l1*cos(theta1) - m2*g*lc2*(l1*sin(theta1))/(l2*sin(theta2))*cos(theta2)";
/// (21) −τ2,eq with τ1 = 0: τ1,eq / (1 + l1 sin θ1 / (l2 sin θ2)).
pub fn eq21_minus_tau2() -> Expr {
    parse(EQ20)
        .div(&parse("1 + (l1*sin(theta1))/(l2*sin(theta2))"))
        .unwrap()
}
/// The fixed-ratio form τ2 = k τ1 of (19).
pub fn eq19_ratio() -> Expr {
    parse(EQ20)
        .div(&parse("1 - k*(1 + (l1*sin(theta1))/(l2*sin(theta2)))"))
        .unwrap()
}
/// (24) Φ10 = m1 a(C1) + m2 a(C2) − (m1 + m2) g⃗ − R_x î (no muscles), by components.
pub fn eq24() -> [Expr; 2] {
    let (m1, m2) = (parse("m1"), parse("m2"));
    [
        &m1 * parse(A2_C1_X) + &m2 * parse(A2_C2_X) - parse("rx"),
        &m1 * parse(A2_C1_Y) + &m2 * parse(A2_C2_Y) + (&m1 + &m2) * parse("g"),
    ]
}
/// (25) y_P with θ2 eliminated.
pub const EQ25: &str = "l1*sin(theta1) + l2*sqrt(1 - (d/l2 - (l1/l2)*cos(theta1))^2)";
/// The end of the lift at full elbow extension: θ1 = θ2 = arccos(d/(l1 + l2)), y_P,max.
pub const END_ANGLE: &str = "acos(d/(l1 + l2))";
pub const END_HEIGHT: &str = "sqrt((l1 + l2)^2 - d^2)";

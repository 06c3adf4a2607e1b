//! Planar vectors as combinations of the links' unit vectors û_i, ŵ_i = k̂ × û_i and the
//! global î, ĵ. Cross and dot products of two unit vectors are sines and cosines of angle
//! differences, so kinematics and moments come out in the article's compact form
//! (cos(θ2 − θ1) rather than cos θ1 cos θ2 + sin θ1 sin θ2).

use std::collections::BTreeMap;

use crate::error::Result;
use crate::expr::Expr;
use crate::symbol::Symbol;

/// A unit vector: û of link `angle` (`None`: î, angle 0), or ŵ = k̂ × û when `perp`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) struct Dir {
    pub angle: Option<usize>,
    pub perp: bool,
}

/// Σ coefficient · unit vector.
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct Vec2(BTreeMap<Dir, Expr>);

/// The angles the unit vectors turn with, and their rates.
pub(crate) struct Frame {
    pub angles: Vec<Symbol>,
}

impl Frame {
    fn angle(&self, a: Option<usize>) -> Expr {
        a.map_or_else(|| Expr::int(0), |i| Expr::symbol(&self.angles[i]))
    }

    fn rate(&self, a: Option<usize>) -> Expr {
        a.map_or_else(
            || Expr::int(0),
            |i| Expr::symbol(&self.angles[i].dot().expect("angles are coordinates")),
        )
    }

    /// (e_a × e_b)·k̂.
    fn cross_dirs(&self, a: Dir, b: Dir) -> Expr {
        let diff = self.angle(b.angle) - self.angle(a.angle);
        match (a.perp, b.perp) {
            (false, false) | (true, true) => diff.sin(),
            (false, true) => diff.cos(),
            (true, false) => -diff.cos(),
        }
    }

    /// e_a · e_b.
    fn dot_dirs(&self, a: Dir, b: Dir) -> Expr {
        let diff = self.angle(b.angle) - self.angle(a.angle);
        match (a.perp, b.perp) {
            (false, false) | (true, true) => diff.cos(),
            (false, true) => -diff.sin(),
            (true, false) => diff.sin(),
        }
    }

    pub fn cross(&self, u: &Vec2, v: &Vec2) -> Expr {
        Expr::sum(u.0.iter().flat_map(|(a, x)| {
            v.0.iter()
                .map(move |(b, y)| x * y * self.cross_dirs(*a, *b))
        }))
    }

    pub fn dot(&self, u: &Vec2, v: &Vec2) -> Expr {
        Expr::sum(
            u.0.iter()
                .flat_map(|(a, x)| v.0.iter().map(move |(b, y)| x * y * self.dot_dirs(*a, *b))),
        )
    }

    /// d/dt: coefficients by the chain rule, dû/dt = θ̇ ŵ, dŵ/dt = −θ̇ û.
    pub fn time_derivative(&self, u: &Vec2) -> Result<Vec2> {
        let mut out = Vec2::default();
        for (d, c) in &u.0 {
            out.add_term(*d, c.time_derivative()?);
            let turned = Dir {
                angle: d.angle,
                perp: !d.perp,
            };
            let sign = if d.perp { -1 } else { 1 };
            out.add_term(turned, c * self.rate(d.angle) * sign);
        }
        Ok(out)
    }

    /// The global (x, y) components.
    pub fn components(&self, u: &Vec2) -> [Expr; 2] {
        let (mut x, mut y) = (Vec::new(), Vec::new());
        for (d, c) in &u.0 {
            let a = self.angle(d.angle);
            if d.perp {
                x.push(-(c * a.sin()));
                y.push(c * a.cos());
            } else {
                x.push(c * a.cos());
                y.push(c * a.sin());
            }
        }
        [Expr::sum(x), Expr::sum(y)]
    }
}

impl Vec2 {
    pub fn along(d: Dir, c: Expr) -> Vec2 {
        let mut v = Vec2::default();
        v.add_term(d, c);
        v
    }

    /// c·î + e·ĵ.
    pub fn global(x: Expr, y: Expr) -> Vec2 {
        let mut v = Vec2::along(
            Dir {
                angle: None,
                perp: false,
            },
            x,
        );
        v.add_term(
            Dir {
                angle: None,
                perp: true,
            },
            y,
        );
        v
    }

    fn add_term(&mut self, d: Dir, c: Expr) {
        let sum = self.0.get(&d).map_or_else(|| c.clone(), |old| old + &c);
        if sum.is_zero() {
            self.0.remove(&d);
        } else {
            self.0.insert(d, sum);
        }
    }

    pub fn plus(&self, other: &Vec2) -> Vec2 {
        let mut out = self.clone();
        for (d, c) in &other.0 {
            out.add_term(*d, c.clone());
        }
        out
    }

    pub fn minus(&self, other: &Vec2) -> Vec2 {
        self.plus(&other.scale(&Expr::int(-1)))
    }

    pub fn scale(&self, s: &Expr) -> Vec2 {
        let mut out = Vec2::default();
        for (d, c) in &self.0 {
            out.add_term(*d, c * s);
        }
        out
    }
}

/// û_i (or ŵ_i) of link index i.
pub(crate) fn unit(i: usize, perp: bool) -> Dir {
    Dir {
        angle: Some(i),
        perp,
    }
}

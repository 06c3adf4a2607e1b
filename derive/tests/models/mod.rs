//! Model descriptions the mechanics tests share: the article's two-link press, and serial
//! chains of any length with a vertical track at the tip.
#![allow(dead_code)]

use liftchain_derive::mechanics::{
    Branch, Constraint, Joint, Link, Locus, Model, Muscle, Point, PointRef, Site,
};
use liftchain_derive::{Expr, Symbol};

pub fn param(name: &str) -> Symbol {
    Symbol::param(name).unwrap()
}

pub fn input(name: &str) -> Symbol {
    Symbol::input(name).unwrap()
}

pub fn link(name: &str, i: usize) -> Link {
    Link {
        name: name.into(),
        angle: Some(Symbol::coord(&format!("theta{i}")).unwrap()),
        mass: Some(Expr::symbol(&param(&format!("m{i}")))),
        length: Some(Expr::symbol(&param(&format!("l{i}")))),
        com: Some(Expr::symbol(&param(&format!("lc{i}")))),
        inertia: Some(Expr::symbol(&param(&format!("I{i}")))),
    }
}

pub fn joint(name: &str, parent: &str, child: &str, torque: &str) -> Joint {
    Joint {
        name: name.into(),
        parent: parent.into(),
        child: child.into(),
        torque: Some(input(torque)),
    }
}

/// A chain of `n` links (`link1` … `linkN`) with joint torques `tau1` … `tauN`, gravity `g`,
/// and, if `track`, the tip on the vertical line x = d with reaction `rx`.
pub fn chain(n: usize, track: bool) -> Model {
    let names: Vec<String> = (1..=n).map(|i| format!("link{i}")).collect();
    Model {
        name: format!("chain{n}"),
        gravity: Some(Expr::symbol(&param("g"))),
        links: (1..=n).map(|i| link(&names[i - 1], i)).collect(),
        joints: (1..=n)
            .map(|i| {
                let parent = if i == 1 {
                    "base".to_string()
                } else {
                    names[i - 2].clone()
                };
                joint(
                    &format!("joint{i}"),
                    &parent,
                    &names[i - 1],
                    &format!("tau{i}"),
                )
            })
            .collect(),
        constraints: if track {
            vec![bar_track(&names[n - 1])]
        } else {
            vec![]
        },
        ..Model::default()
    }
}

pub fn bar_track(link: &str) -> Constraint {
    Constraint {
        name: "bar_track".into(),
        point: PointRef {
            body: link.into(),
            site: Site::End,
        },
        locus: Locus::VerticalLine {
            x: Expr::symbol(&param("d")),
        },
        forces: vec![input("rx")],
    }
}

/// The article's model: upper arm and forearm (with half the bar folded into link 2), the
/// hand on the vertical track x = d, constant shoulder and elbow torques, θ1 independent.
pub fn press() -> Model {
    Model {
        name: "two_link_press".into(),
        gravity: Some(Expr::symbol(&param("g"))),
        links: vec![link("upper_arm", 1), link("forearm", 2)],
        joints: vec![
            joint("shoulder", "base", "upper_arm", "tau1"),
            joint("elbow", "upper_arm", "forearm", "tau2"),
        ],
        constraints: vec![bar_track("forearm")],
        independent: Some(Symbol::coord("theta1").unwrap()),
        branch: Branch::Positive,
        ..Model::default()
    }
}

/// A muscle from (along, across) on one body to (along, across) on another, with parameter
/// symbols named after the muscle.
pub fn muscle(name: &str, from: &str, to: &str) -> Muscle {
    let p = |suffix: &str| Expr::symbol(&param(&format!("{name}_{suffix}")));
    Muscle {
        name: name.into(),
        from: Point {
            body: from.into(),
            along: p("a1"),
            across: p("b1"),
        },
        to: Point {
            body: to.into(),
            along: p("a2"),
            across: p("b2"),
        },
        tension: input(&format!("f_{name}")),
    }
}

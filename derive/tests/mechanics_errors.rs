//! Structural mistakes in a description: all reported at once, each naming its element
//! and saying what to write instead; never a panic. An engine error in the derivation
//! names the element whose step raised it.

mod models;

use liftchain_derive::mechanics::{Locus, Model, ModelError, Place, PointRef, Site, derive};
use liftchain_derive::{Expr, Symbol};

fn errors(model: &Model) -> Vec<ModelError> {
    derive(model).expect_err("the description is wrong")
}

fn one(model: &Model) -> ModelError {
    let e = errors(model);
    assert_eq!(e.len(), 1, "{e:?}");
    e.into_iter().next().unwrap()
}

#[test]
fn a_link_without_a_property() {
    let mut m = models::press();
    m.links[1].mass = None;
    let e = one(&m);
    assert_eq!(
        e.place,
        Place::Link {
            name: "forearm".into(),
            field: Some("mass")
        }
    );
    assert_eq!(e.message, "link `forearm` has no `mass`; add `mass: m2`");
}

#[test]
fn duplicate_names() {
    let mut m = models::press();
    m.joints[1].name = "shoulder".into();
    let e = one(&m);
    assert!(e.message.contains("duplicate name `shoulder`"), "{e}");
    let mut m = models::press();
    m.links[0].name = "base".into();
    assert!(
        errors(&m)
            .iter()
            .any(|e| e.message.contains("`base` is the fixed base"))
    );
}

#[test]
fn dangling_references() {
    let mut m = models::press();
    m.joints[1].parent = "humerus".into();
    let e = one(&m);
    assert_eq!(
        e.place,
        Place::Joint {
            name: "elbow".into(),
            field: Some("parent")
        }
    );
    assert!(e.message.contains("`humerus`"), "{e}");

    let mut m = models::press();
    m.muscles.push(models::muscle("biceps", "base", "radius"));
    let e = one(&m);
    assert_eq!(
        e.place,
        Place::Muscle {
            name: "biceps".into(),
            field: Some("to")
        }
    );

    let mut m = models::press();
    m.constraints[0].point = PointRef {
        body: "hand".into(),
        site: Site::End,
    };
    let e = one(&m);
    assert_eq!(
        e.place,
        Place::Constraint {
            name: "bar_track".into(),
            field: Some("point")
        }
    );
    assert!(e.message.contains("`hand`, which is not a link"), "{e}");
}

#[test]
fn a_muscle_with_both_ends_on_one_body() {
    let mut m = models::press();
    m.muscles.push(models::muscle("knot", "forearm", "forearm"));
    let e = one(&m);
    assert!(e.message.contains("both ends on `forearm`"), "{e}");
}

#[test]
fn constraints_that_remove_every_degree_of_freedom() {
    let mut m = models::press();
    m.independent = None;
    m.constraints[0].locus = Locus::Fixed {
        x: Expr::symbol(&models::param("d")),
        y: Expr::int(0),
    };
    m.constraints[0].forces = vec![models::input("rx"), models::input("ry")];
    let e = one(&m);
    assert!(e.message.contains("leaving no degree of freedom"), "{e}");
}

#[test]
fn a_constraint_with_the_wrong_number_of_forces_or_on_the_base() {
    let mut m = models::press();
    m.constraints[0].forces.push(models::input("ry"));
    assert!(one(&m).message.contains("needs 1 reaction force"));
    let mut m = models::press();
    m.constraints[0].point.body = "base".into();
    assert!(one(&m).message.contains("never moves"));
}

#[test]
fn an_independent_coordinate_that_is_not_one() {
    let mut m = models::press();
    m.independent = Some(Symbol::coord("phi").unwrap());
    let e = one(&m);
    assert_eq!(e.place, Place::Independent);
    assert!(e.message.contains("`theta1`, `theta2`"), "{e}");
}

#[test]
fn a_misspelt_name_gets_the_nearest_known_one() {
    let mut m = models::press();
    m.joints[1].parent = "upper_am".into();
    m.constraints[0].point.body = "froearm".into();
    m.independent = Some(Symbol::coord("theta3").unwrap());
    let messages: Vec<String> = errors(&m).into_iter().map(|e| e.message).collect();
    for want in [
        "joint `elbow` names `upper_am`, which is not `base` or a link; did you mean `upper_arm`?",
        "constraint `bar_track` is on `froearm`, which is not a link of the chain; did you mean `forearm`?",
        "`theta3` is not a coordinate of the chain; did you mean `theta1`?",
    ] {
        assert!(
            messages.iter().any(|m| m == want),
            "{want} not in {messages:#?}"
        );
    }
}

#[test]
fn a_broken_serial_chain() {
    let mut m = models::press();
    m.joints[1].parent = "base".into();
    let e = one(&m);
    assert!(e.message.contains("write `upper_arm -> forearm`"), "{e}");
    let mut m = models::press();
    m.joints.pop();
    assert!(one(&m).message.contains("link `forearm` has no joint"));
}

#[test]
fn symbols_of_the_wrong_kind_or_in_two_roles() {
    let mut m = models::press();
    m.links[0].mass = Some(Expr::symbol(&Symbol::coord("m1").unwrap()));
    assert!(one(&m).message.contains("must be a parameter or a number"));
    let mut m = models::press();
    m.links[1].angle = m.links[0].angle.clone();
    assert!(
        one(&m)
            .message
            .contains("is already the angle of `upper_arm`")
    );
}

#[test]
fn every_mistake_at_once() {
    let mut m = models::press();
    m.links[0].length = None;
    m.links[1].inertia = None;
    m.joints[0].child = "ulna".into();
    m.muscles.push(models::muscle("knot", "forearm", "forearm"));
    m.independent = Some(Symbol::coord("phi").unwrap());
    let e = errors(&m);
    let places: Vec<&Place> = e.iter().map(|e| &e.place).collect();
    assert!(e.len() >= 5, "{e:#?}");
    for want in [
        Place::Link {
            name: "upper_arm".into(),
            field: Some("length"),
        },
        Place::Link {
            name: "forearm".into(),
            field: Some("inertia"),
        },
        Place::Joint {
            name: "shoulder".into(),
            field: Some("child"),
        },
        Place::Muscle {
            name: "knot".into(),
            field: Some("to"),
        },
        Place::Independent,
    ] {
        assert!(places.contains(&&want), "{want:?} missing from {places:?}");
    }
}

#[test]
fn an_empty_model() {
    let e = one(&Model {
        name: "nothing".into(),
        ..Model::default()
    });
    assert!(e.message.contains("has no links"));
}

#[test]
fn a_muscle_whose_ends_coincide_is_the_muscles_error() {
    // Both ends at the shoulder: the length is identically zero, so the muscle has no
    // direction to pull in; the error is the muscle's, not the whole model's, and says so.
    let mut m = models::press();
    let mut knot = models::muscle("knot", "base", "upper_arm");
    for end in [&mut knot.from, &mut knot.to] {
        end.along = Expr::int(0);
        end.across = Expr::int(0);
    }
    m.muscles.push(knot);
    let e = one(&m);
    assert_eq!(
        e.place,
        Place::Muscle {
            name: "knot".into(),
            field: None
        }
    );
    assert_eq!(
        e.message,
        "the two ends of muscle `knot` are one point in every posture: it has no direction to \
         pull in; attach its ends apart"
    );
}

#[test]
fn a_constraint_line_turned_by_an_input_is_the_constraints_error() {
    // An input has no time derivative, so the row's velocity term −Ȧ q̇ cannot be formed.
    let mut m = models::press();
    m.constraints[0].locus = Locus::Line {
        nx: Expr::symbol(&models::input("u")),
        ny: Expr::int(0),
        c: Expr::symbol(&models::param("d")),
    };
    let e = one(&m);
    assert_eq!(
        e.place,
        Place::Constraint {
            name: "bar_track".into(),
            field: None
        }
    );
    assert!(e.message.contains("`u` has no time derivative"), "{e}");
}

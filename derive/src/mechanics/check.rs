//! Checking a description: every rule is a small function, every mistake is collected, and
//! a description that passes becomes a `Chain` with bodies resolved to indices.

use std::collections::BTreeMap;

use super::error::{ModelError, Place};
use super::model::{BASE, Locus, Model, Site};
use super::suggest::{did_you_mean, quoted, suggestion};
use crate::expr::Expr;
use crate::symbol::{Symbol, SymbolKind};

/// A body by index: 0 is the base, i ≥ 1 is link i.
pub(crate) type Body = usize;

/// A checked link with all its properties.
#[derive(Debug, Clone)]
pub(crate) struct LinkSyms {
    pub name: String,
    pub angle: Symbol,
    pub mass: Expr,
    pub length: Expr,
    pub com: Expr,
    pub inertia: Expr,
}

#[derive(Debug, Clone)]
pub(crate) struct BodyPoint {
    pub body: Body,
    pub along: Expr,
    pub across: Expr,
}

#[derive(Debug, Clone)]
pub(crate) struct CheckedMuscle {
    pub name: String,
    pub from: BodyPoint,
    pub to: BodyPoint,
    pub tension: Symbol,
}

#[derive(Debug, Clone)]
pub(crate) struct CheckedConstraint {
    pub name: String,
    pub point: BodyPoint,
    pub locus: Locus,
    pub forces: Vec<Symbol>,
}

/// A description that passed every check: links in chain order, joint i between body i − 1
/// and link i.
#[derive(Debug, Clone)]
pub(crate) struct Chain {
    pub name: String,
    pub gravity: Option<Expr>,
    pub links: Vec<LinkSyms>,
    pub joint_names: Vec<String>,
    pub torques: Vec<Option<Symbol>>,
    pub muscles: Vec<CheckedMuscle>,
    /// (name, link, mass) of each point mass at a link's end.
    pub point_masses: Vec<(String, Body, Expr)>,
    pub constraints: Vec<CheckedConstraint>,
    pub independent: Option<usize>,
}

/// Collects errors; the checks go on after one fails, so the user sees all mistakes at once.
#[derive(Default)]
struct Errors(Vec<ModelError>);

impl Errors {
    fn push(&mut self, place: Place, message: impl Into<String>) {
        self.0.push(ModelError::new(place, message));
    }
}

/// Checks a description; returns the resolved chain or every mistake found.
pub(crate) fn check(model: &Model) -> Result<Chain, Vec<ModelError>> {
    let mut errors = Errors::default();
    let bodies = body_index(model, &mut errors);
    check_unique_names(model, &mut errors);
    let links = check_links(model, &mut errors);
    let (joint_names, torques) = check_joints(model, &bodies, &mut errors);
    let muscles = check_muscles(model, &bodies, &mut errors);
    let point_masses = check_point_masses(model, &bodies, &mut errors);
    let constraints = check_constraints(model, &bodies, &mut errors);
    check_degrees_of_freedom(model, &mut errors);
    let independent = check_independent(model, &mut errors);
    check_symbol_roles(model, &mut errors);
    if let Some(g) = &model.gravity {
        expect_params(g, Place::Gravity, "gravity", &mut errors);
    }
    if !errors.0.is_empty() {
        return Err(errors.0);
    }
    Ok(Chain {
        name: model.name.clone(),
        gravity: model.gravity.clone(),
        links: links.into_iter().map(|l| l.expect("checked")).collect(),
        joint_names,
        torques,
        muscles,
        point_masses,
        constraints,
        independent,
    })
}

/// Body names to indices: the base is 0, links count from 1 in declaration order.
fn body_index(model: &Model, errors: &mut Errors) -> BTreeMap<String, Body> {
    // A chain has at least one link.
    if model.links.is_empty() {
        errors.push(
            Place::Model,
            format!(
                "model `{}` has no links; declare at least one `link`",
                model.name
            ),
        );
    }
    let mut map = BTreeMap::from([(BASE.to_string(), 0)]);
    for (i, l) in model.links.iter().enumerate() {
        map.entry(l.name.clone()).or_insert(i + 1);
    }
    map
}

/// Every element has its own name, and no link is called `base`.
fn check_unique_names(model: &Model, errors: &mut Errors) {
    let mut seen: BTreeMap<String, &str> = BTreeMap::new();
    let mut visit = |name: &str, kind: &'static str, place: Place, errors: &mut Errors| {
        if name == BASE && kind == "link" {
            errors.push(
                place,
                "`base` is the fixed base; give the link another name",
            );
        } else if let Some(first) = seen.insert(name.to_string(), kind) {
            errors.push(
                place,
                format!(
                    "duplicate name `{name}`: a {first} is already called that; rename this {kind}"
                ),
            );
        }
    };
    for l in &model.links {
        visit(
            &l.name,
            "link",
            Place::Link {
                name: l.name.clone(),
                field: None,
            },
            errors,
        );
    }
    for j in &model.joints {
        visit(
            &j.name,
            "joint",
            Place::Joint {
                name: j.name.clone(),
                field: None,
            },
            errors,
        );
    }
    for m in &model.muscles {
        visit(
            &m.name,
            "muscle",
            Place::Muscle {
                name: m.name.clone(),
                field: None,
            },
            errors,
        );
    }
    for p in &model.point_masses {
        visit(
            &p.name,
            "point mass",
            Place::PointMass {
                name: p.name.clone(),
                field: None,
            },
            errors,
        );
    }
    for c in &model.constraints {
        visit(
            &c.name,
            "constraint",
            Place::Constraint {
                name: c.name.clone(),
                field: None,
            },
            errors,
        );
    }
}

fn expect_kind(s: &Symbol, kind: SymbolKind, place: Place, role: &str, errors: &mut Errors) {
    let ok = match kind {
        SymbolKind::Coord { .. } => matches!(s.kind(), SymbolKind::Coord { order: 0 }),
        k => s.kind() == k,
    };
    if !ok {
        let want = match kind {
            SymbolKind::Param => "a parameter",
            SymbolKind::Coord { .. } => "a coordinate",
            SymbolKind::Input => "an input",
        };
        errors.push(
            place,
            format!("`{s}` is used as {role}, which must be {want}"),
        );
    }
}

/// Every symbol of `e` is a parameter: a mass, length or inertia is a constant of the model.
fn expect_params(e: &Expr, place: Place, role: &str, errors: &mut Errors) {
    if let Some(s) = e
        .symbols()
        .into_iter()
        .find(|s| s.kind() != SymbolKind::Param)
    {
        errors.push(
            place,
            format!("`{s}` is used in {role}, which must be a parameter or a number"),
        );
    }
}

/// A link declares all five of its properties: an angle coordinate and four expressions in
/// parameters.
fn check_links(model: &Model, errors: &mut Errors) -> Vec<Option<LinkSyms>> {
    const STEMS: [(&str, &str); 4] = [
        ("mass", "m"),
        ("length", "l"),
        ("com", "lc"),
        ("inertia", "i"),
    ];
    model
        .links
        .iter()
        .enumerate()
        .map(|(k, l)| {
            let place = |field| Place::Link {
                name: l.name.clone(),
                field: Some(field),
            };
            let missing = |field: &'static str, stem: &str, errors: &mut Errors| {
                let message = format!(
                    "link `{}` has no `{field}`; add `{field}: {stem}{}`",
                    l.name,
                    k + 1
                );
                errors.push(place(field), message);
            };
            let angle = match &l.angle {
                None => {
                    missing("angle", "theta", errors);
                    None
                }
                Some(a) => {
                    let role = format!("the angle of link `{}`", l.name);
                    expect_kind(
                        a,
                        SymbolKind::Coord { order: 0 },
                        place("angle"),
                        &role,
                        errors,
                    );
                    Some(a.clone())
                }
            };
            let values = [&l.mass, &l.length, &l.com, &l.inertia];
            let mut props = Vec::new();
            for ((field, stem), v) in STEMS.iter().zip(values) {
                match v {
                    None => missing(field, stem, errors),
                    Some(e) => {
                        let role = format!("the {field} of link `{}`", l.name);
                        expect_params(e, place(field), &role, errors);
                        props.push(e.clone());
                    }
                }
            }
            let angle = angle.filter(|_| props.len() == 4)?;
            let [mass, length, com, inertia] = <[Expr; 4]>::try_from(props).ok()?;
            Some(LinkSyms {
                name: l.name.clone(),
                angle,
                mass,
                length,
                com,
                inertia,
            })
        })
        .collect()
}

/// Joints name existing bodies and make a serial chain: link i hangs from body i − 1.
fn check_joints(
    model: &Model,
    bodies: &BTreeMap<String, Body>,
    errors: &mut Errors,
) -> (Vec<String>, Vec<Option<Symbol>>) {
    let n = model.links.len();
    let mut by_child: Vec<Option<usize>> = vec![None; n + 1];
    for (k, j) in model.joints.iter().enumerate() {
        let place = |field| Place::Joint {
            name: j.name.clone(),
            field: Some(field),
        };
        let parent = bodies.get(&j.parent);
        let child = bodies.get(&j.child);
        if parent.is_none() {
            errors.push(
                place("parent"),
                format!(
                    "joint `{}` names `{}`, which is not `base` or a link{}",
                    j.name,
                    j.parent,
                    did_you_mean(&j.parent, bodies.keys())
                ),
            );
        }
        match child {
            None => errors.push(
                place("child"),
                format!(
                    "joint `{}` names `{}`, which is not a link{}",
                    j.name,
                    j.child,
                    did_you_mean(&j.child, model.links.iter().map(|l| &l.name))
                ),
            ),
            Some(0) => errors.push(
                place("child"),
                format!(
                    "joint `{}` cannot move the base; name a link after `->`",
                    j.name
                ),
            ),
            Some(&c) => {
                if by_child[c].is_some() {
                    errors.push(
                        place("child"),
                        format!(
                            "link `{}` already has a joint; a serial chain gives each link one",
                            j.child
                        ),
                    );
                } else {
                    by_child[c] = Some(k);
                }
                if let Some(&p) = parent {
                    if p + 1 != c {
                        let want = if c == 1 {
                            BASE.to_string()
                        } else {
                            model.links[c - 2].name.clone()
                        };
                        errors.push(
                            place("parent"),
                            format!(
                                "joint `{}` hangs `{}` from `{}`, but in the serial chain it hangs from `{want}`; write `{want} -> {}` or reorder the links",
                                j.name, j.child, j.parent, j.child
                            ),
                        );
                    }
                }
            }
        }
        if let Some(t) = &j.torque {
            expect_kind(
                t,
                SymbolKind::Input,
                place("torque"),
                &format!("the torque of joint `{}`", j.name),
                errors,
            );
        }
    }
    let mut names = Vec::new();
    let mut torques = Vec::new();
    for (i, l) in model.links.iter().enumerate() {
        match by_child[i + 1] {
            Some(k) => {
                names.push(model.joints[k].name.clone());
                torques.push(model.joints[k].torque.clone());
            }
            None => {
                let parent = if i == 0 {
                    BASE
                } else {
                    &model.links[i - 1].name
                };
                errors.push(
                    Place::Link {
                        name: l.name.clone(),
                        field: None,
                    },
                    format!(
                        "link `{}` has no joint; add `joint <name>: {parent} -> {};`",
                        l.name, l.name
                    ),
                );
            }
        }
    }
    (names, torques)
}

fn resolve(body: &str, bodies: &BTreeMap<String, Body>) -> Option<Body> {
    bodies.get(body).copied()
}

/// Muscles join two different existing bodies.
fn check_muscles(
    model: &Model,
    bodies: &BTreeMap<String, Body>,
    errors: &mut Errors,
) -> Vec<CheckedMuscle> {
    let mut out = Vec::new();
    for m in &model.muscles {
        let place = |field| Place::Muscle {
            name: m.name.clone(),
            field: Some(field),
        };
        let from = resolve(&m.from.body, bodies);
        let to = resolve(&m.to.body, bodies);
        for (end, body, field) in [(&m.from, from, "from"), (&m.to, to, "to")] {
            if body.is_none() {
                errors.push(
                    place(field),
                    format!(
                        "muscle `{}` is attached to `{}`, which is not `base` or a link{}",
                        m.name,
                        end.body,
                        did_you_mean(&end.body, bodies.keys())
                    ),
                );
            }
        }
        if let (Some(a), Some(b)) = (from, to) {
            if a == b {
                errors.push(place("to"), format!("muscle `{}` has both ends on `{}`; attach its ends to two different bodies", m.name, m.from.body));
            }
            expect_kind(
                &m.tension,
                SymbolKind::Input,
                place("tension"),
                &format!("the tension of muscle `{}`", m.name),
                errors,
            );
            out.push(CheckedMuscle {
                name: m.name.clone(),
                from: BodyPoint {
                    body: a,
                    along: m.from.along.clone(),
                    across: m.from.across.clone(),
                },
                to: BodyPoint {
                    body: b,
                    along: m.to.along.clone(),
                    across: m.to.across.clone(),
                },
                tension: m.tension.clone(),
            });
        }
    }
    out
}

fn check_point_masses(
    model: &Model,
    bodies: &BTreeMap<String, Body>,
    errors: &mut Errors,
) -> Vec<(String, Body, Expr)> {
    let mut out = Vec::new();
    for p in &model.point_masses {
        let place = |field| Place::PointMass {
            name: p.name.clone(),
            field: Some(field),
        };
        expect_params(
            &p.mass,
            place("mass"),
            &format!("the mass of `{}`", p.name),
            errors,
        );
        match resolve(&p.link, bodies) {
            Some(b) if b > 0 => out.push((p.name.clone(), b, p.mass.clone())),
            _ => errors.push(
                place("link"),
                format!(
                    "point mass `{}` is on `{}`, which is not a link{}",
                    p.name,
                    p.link,
                    did_you_mean(&p.link, model.links.iter().map(|l| &l.name))
                ),
            ),
        }
    }
    out
}

/// Constraints hold a point of a link, with one reaction force per scalar condition.
fn check_constraints(
    model: &Model,
    bodies: &BTreeMap<String, Body>,
    errors: &mut Errors,
) -> Vec<CheckedConstraint> {
    let mut out = Vec::new();
    for c in &model.constraints {
        let place = |field| Place::Constraint {
            name: c.name.clone(),
            field: Some(field),
        };
        let rank = c.locus.rank();
        if c.forces.len() != rank {
            errors.push(
                place("force"),
                format!("constraint `{}` imposes {rank} condition(s) and so needs {rank} reaction force symbol(s), not {}", c.name, c.forces.len()),
            );
        }
        for f in &c.forces {
            expect_kind(
                f,
                SymbolKind::Input,
                place("force"),
                &format!("a reaction force of `{}`", c.name),
                errors,
            );
        }
        let body = match resolve(&c.point.body, bodies) {
            None => {
                errors.push(
                    place("point"),
                    format!(
                        "constraint `{}` is on `{}`, which is not a link of the chain{}",
                        c.name,
                        c.point.body,
                        did_you_mean(&c.point.body, model.links.iter().map(|l| &l.name))
                    ),
                );
                continue;
            }
            Some(0) => {
                errors.push(place("point"), format!("constraint `{}` holds a point of the base, which never moves; constrain a point of a link", c.name));
                continue;
            }
            Some(b) => b,
        };
        let link = &model.links[body - 1];
        let given = |e: &Option<Expr>| e.clone().unwrap_or_else(|| Expr::int(0));
        let (along, across) = match &c.point.site {
            Site::Start => (Expr::int(0), Expr::int(0)),
            Site::End => (given(&link.length), Expr::int(0)),
            Site::Com => (given(&link.com), Expr::int(0)),
            Site::Local { along, across } => (along.clone(), across.clone()),
        };
        out.push(CheckedConstraint {
            name: c.name.clone(),
            point: BodyPoint {
                body,
                along,
                across,
            },
            locus: c.locus.clone(),
            forces: c.forces.clone(),
        });
    }
    out
}

/// Constraints leave at least one degree of freedom.
fn check_degrees_of_freedom(model: &Model, errors: &mut Errors) {
    let rank: usize = model.constraints.iter().map(|c| c.locus.rank()).sum();
    let n = model.links.len();
    if n > 0 && rank >= n {
        let place = model
            .constraints
            .last()
            .map(|c| Place::Constraint {
                name: c.name.clone(),
                field: None,
            })
            .unwrap_or(Place::Model);
        errors.push(
            place,
            format!("the constraints impose {rank} condition(s) on {n} coordinate(s), leaving no degree of freedom; remove a constraint or add a link"),
        );
    }
}

/// The independent coordinate is one of the link angles.
fn check_independent(model: &Model, errors: &mut Errors) -> Option<usize> {
    let s = model.independent.as_ref()?;
    let found = model.links.iter().position(|l| l.angle.as_ref() == Some(s));
    if found.is_none() {
        let angles: Vec<&str> = model
            .links
            .iter()
            .filter_map(|l| l.angle.as_ref().map(Symbol::name))
            .collect();
        let hint = suggestion(s.name(), &angles, || {
            format!("name one of {}", quoted(&angles))
        });
        errors.push(
            Place::Independent,
            format!("`{s}` is not a coordinate of the chain; {hint}"),
        );
    }
    found
}

/// One symbol plays one role: two links cannot share an angle, a torque is not a tension.
fn check_symbol_roles(model: &Model, errors: &mut Errors) {
    let mut roles: BTreeMap<Symbol, String> = BTreeMap::new();
    let mut claim = |s: &Symbol, role: String, place: Place, errors: &mut Errors| {
        if let Some(first) = roles.get(s) {
            if *first != role {
                errors.push(
                    place,
                    format!("`{s}` is already {first}; use another symbol for {role}"),
                );
            }
        } else {
            roles.insert(s.clone(), role);
        }
    };
    for l in &model.links {
        let place = |f| Place::Link {
            name: l.name.clone(),
            field: Some(f),
        };
        if let Some(a) = &l.angle {
            claim(
                a,
                format!("the angle of `{}`", l.name),
                place("angle"),
                errors,
            );
        }
    }
    for j in &model.joints {
        if let Some(t) = &j.torque {
            claim(
                t,
                format!("the torque of `{}`", j.name),
                Place::Joint {
                    name: j.name.clone(),
                    field: Some("torque"),
                },
                errors,
            );
        }
    }
    for m in &model.muscles {
        claim(
            &m.tension,
            format!("the tension of `{}`", m.name),
            Place::Muscle {
                name: m.name.clone(),
                field: Some("tension"),
            },
            errors,
        );
    }
    for c in &model.constraints {
        for f in &c.forces {
            claim(
                f,
                format!("a reaction of `{}`", c.name),
                Place::Constraint {
                    name: c.name.clone(),
                    field: Some("force"),
                },
                errors,
            );
        }
    }
}

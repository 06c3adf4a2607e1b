//! From the syntax tree to `liftchain_derive`'s model description: symbols get their kinds
//! from where they appear, and every element's tokens are remembered so that the
//! derivation's errors can be put under the right one.

use std::collections::BTreeMap;

use liftchain_derive::mechanics::{
    Branch, Constraint, Joint, Link, Locus, Model, Muscle, Place, Point, PointMass, PointRef, Site,
};
use liftchain_derive::{Expr, Symbol, SymbolKind, Symbols};
use proc_macro2::Span;
use syn::Ident;

use crate::ast::{
    ConstraintDecl, Item, JointDecl, LinkDecl, LocusDecl, ModelInput, MuscleDecl, PointDecl,
    PointMassDecl, SiteDecl, Value,
};
use crate::ctxt::Ctxt;

/// The lowered model, with where each of its elements was written.
pub struct Lowered {
    pub model: Model,
    /// Parameters in order of first appearance: the fields of the generated `Params`.
    pub params: Vec<Symbol>,
    spans: BTreeMap<String, Span>,
    whole: Span,
}

fn key(place: &Place) -> String {
    format!("{place:?}")
}

impl Lowered {
    /// The inputs, in the order of the generated `Inputs`: joint torques, then muscle tensions.
    pub fn inputs(&self) -> Vec<Symbol> {
        let torques = self.model.joints.iter().filter_map(|j| j.torque.clone());
        torques
            .chain(self.model.muscles.iter().map(|m| m.tension.clone()))
            .collect()
    }

    /// The token a derivation error is about.
    pub fn span(&self, place: &Place) -> Span {
        let fallback = match place {
            Place::Link { name, .. } => Place::Link {
                name: name.clone(),
                field: None,
            },
            Place::Joint { name, .. } => Place::Joint {
                name: name.clone(),
                field: None,
            },
            Place::Muscle { name, .. } => Place::Muscle {
                name: name.clone(),
                field: None,
            },
            Place::PointMass { name, .. } => Place::PointMass {
                name: name.clone(),
                field: None,
            },
            Place::Constraint { name, .. } => Place::Constraint {
                name: name.clone(),
                field: None,
            },
            other => other.clone(),
        };
        self.spans
            .get(&key(place))
            .or_else(|| self.spans.get(&key(&fallback)))
            .copied()
            .unwrap_or(self.whole)
    }
}

/// Symbols by name with the kind their first use gave them.
struct SymbolTable {
    kinds: BTreeMap<String, (SymbolKind, &'static str)>,
    params: Vec<Symbol>,
}

impl SymbolTable {
    /// The symbol `ident` names as a `role` of the given kind; a name used as two kinds is an error.
    fn get(
        &mut self,
        ident: &Ident,
        kind: SymbolKind,
        role: &'static str,
        cx: &mut Ctxt,
    ) -> Option<Symbol> {
        let name = ident.to_string();
        if let Some((k, first)) = self.kinds.get(&name) {
            if *k != kind {
                cx.error(
                    ident.span(),
                    format!("`{name}` is already used as {first}; use another name for {role}"),
                );
                return None;
            }
        }
        let made = match kind {
            SymbolKind::Param => Symbol::param(&name),
            SymbolKind::Coord { .. } => Symbol::coord(&name),
            SymbolKind::Input => Symbol::input(&name),
        };
        match made {
            Ok(s) => {
                if let std::collections::btree_map::Entry::Vacant(slot) = self.kinds.entry(name) {
                    slot.insert((kind, role));
                    if kind == SymbolKind::Param {
                        self.params.push(s.clone());
                    }
                }
                Some(s)
            }
            Err(e) => {
                cx.error(ident.span(), e);
                None
            }
        }
    }

    fn value(&mut self, v: &Value, role: &'static str, cx: &mut Ctxt) -> Expr {
        match v {
            Value::Symbol(i) => self
                .get(i, SymbolKind::Param, role, cx)
                .map_or_else(|| Expr::int(0), |s| Expr::symbol(&s)),
            Value::Number { text, span } => {
                Expr::parse(text, &Symbols::new()).unwrap_or_else(|e| {
                    cx.error(*span, e);
                    Expr::int(0)
                })
            }
        }
    }
}

const LINK_FIELDS: [&str; 5] = ["angle", "mass", "length", "com", "inertia"];

/// Lowers a parsed model item by item, in the order written, collecting every mistake in `cx`.
pub fn lower(input: &ModelInput, cx: &mut Ctxt) -> Lowered {
    let mut l = Lowering {
        t: SymbolTable {
            kinds: BTreeMap::new(),
            params: Vec::new(),
        },
        model: Model {
            name: input.name.to_string(),
            ..Model::default()
        },
        spans: BTreeMap::new(),
    };
    for item in &input.items {
        match item {
            Item::Gravity(g) => l.gravity(g, cx),
            Item::Link(link) => l.link(link, cx),
            Item::Joint(j) => l.joint(j, cx),
            Item::Muscle(m) => l.muscle(m, cx),
            Item::PointMass(pm) => l.point_mass(pm, cx),
            Item::Constraint(c) => l.constraint(c, cx),
            Item::Independent { symbol, branch } => l.independent(symbol, branch.as_ref(), cx),
        }
    }
    Lowered {
        model: l.model,
        params: l.t.params,
        spans: l.spans,
        whole: input.name.span(),
    }
}

/// A lowering under way: the symbols seen so far, the model built so far, and the token each
/// element and field was written at.
struct Lowering {
    t: SymbolTable,
    model: Model,
    spans: BTreeMap<String, Span>,
}

impl Lowering {
    /// Remembers where `place` was written, for the derivation's errors about it.
    fn at(&mut self, place: Place, span: Span) {
        self.spans.insert(key(&place), span);
    }

    /// `gravity g;`: the gravity parameter.
    fn gravity(&mut self, g: &Ident, cx: &mut Ctxt) {
        self.at(Place::Gravity, g.span());
        self.model.gravity = self.t.get(g, SymbolKind::Param, "gravity", cx);
    }

    /// `link name { angle: …, mass: …, … }`: each known property once, as a symbol of its kind.
    fn link(&mut self, l: &LinkDecl, cx: &mut Ctxt) {
        let name = l.name.to_string();
        let place = |field| Place::Link {
            name: name.clone(),
            field,
        };
        self.at(place(None), l.name.span());
        let mut link = Link {
            name: name.clone(),
            ..Link::default()
        };
        let mut seen = BTreeMap::new();
        for (k, v) in &l.props {
            let field = k.to_string();
            let Some(&f) = LINK_FIELDS.iter().find(|f| **f == field) else {
                cx.error(k.span(), format!("unknown property `{field}` of link `{name}`; expected one of angle, mass, length, com, inertia"));
                continue;
            };
            if seen.insert(f, ()).is_some() {
                cx.error(
                    k.span(),
                    format!("link `{name}` gives `{f}` twice; keep one"),
                );
                continue;
            }
            self.at(place(Some(f)), v.span());
            let (kind, role) = if f == "angle" {
                (SymbolKind::Coord { order: 0 }, "a link angle")
            } else {
                (SymbolKind::Param, "a parameter")
            };
            let s = self.t.get(v, kind, role, cx);
            match f {
                "angle" => link.angle = s,
                "mass" => link.mass = s,
                "length" => link.length = s,
                "com" => link.com = s,
                _ => link.inertia = s,
            }
        }
        self.model.links.push(link);
    }

    /// `joint name: parent -> child, torque tau;`: the bodies by name, the torque an input.
    fn joint(&mut self, j: &JointDecl, cx: &mut Ctxt) {
        let name = j.name.to_string();
        let place = |field| Place::Joint {
            name: name.clone(),
            field,
        };
        self.at(place(None), j.name.span());
        self.at(place(Some("parent")), j.parent.span());
        self.at(place(Some("child")), j.child.span());
        let torque = j.torque.as_ref().and_then(|tq| {
            self.at(place(Some("torque")), tq.span());
            self.t.get(tq, SymbolKind::Input, "a joint torque", cx)
        });
        self.model.joints.push(Joint {
            name,
            parent: j.parent.to_string(),
            child: j.child.to_string(),
            torque,
        });
    }

    /// `muscle name: body(a, b) -> body(a, b), tension F;`: kept if its ends and tension lower.
    fn muscle(&mut self, m: &MuscleDecl, cx: &mut Ctxt) {
        let name = m.name.to_string();
        let place = |field| Place::Muscle {
            name: name.clone(),
            field,
        };
        self.at(place(None), m.name.span());
        self.at(place(Some("from")), m.from.body.span());
        self.at(place(Some("to")), m.to.body.span());
        self.at(place(Some("tension")), m.tension.span());
        let from = point(&m.from, &mut self.t, cx);
        let to = point(&m.to, &mut self.t, cx);
        if let (Some(from), Some(to), Some(tension)) = (
            from,
            to,
            self.t
                .get(&m.tension, SymbolKind::Input, "a muscle tension", cx),
        ) {
            self.model.muscles.push(Muscle {
                name,
                from,
                to,
                tension,
            });
        }
    }

    /// `point_mass name: link.end, mass M;`: a mass parameter at a link's end.
    fn point_mass(&mut self, pm: &PointMassDecl, cx: &mut Ctxt) {
        let name = pm.name.to_string();
        let place = |field| Place::PointMass {
            name: name.clone(),
            field,
        };
        self.at(place(None), pm.name.span());
        self.at(place(Some("link")), pm.point.body.span());
        let misplaced = match &pm.point.site {
            SiteDecl::Named(s) if s == "end" => None,
            SiteDecl::Named(s) => Some(s.span()),
            SiteDecl::Local(..) => Some(pm.point.body.span()),
        };
        if let Some(span) = misplaced {
            cx.error(
                span,
                format!(
                    "a point mass sits at a link's end; write `{}.end`",
                    pm.point.body
                ),
            );
        }
        if let Some(mass) = self.t.get(&pm.mass, SymbolKind::Param, "a parameter", cx) {
            self.model.point_masses.push(PointMass {
                name,
                link: pm.point.body.to_string(),
                mass,
            });
        }
    }

    /// `constraint name: POINT <locus>, force R;`: kept if its site and locus lower.
    fn constraint(&mut self, c: &ConstraintDecl, cx: &mut Ctxt) {
        let name = c.name.to_string();
        let place = |field| Place::Constraint {
            name: name.clone(),
            field,
        };
        self.at(place(None), c.name.span());
        self.at(place(Some("point")), c.point.body.span());
        if let Some(f) = c.forces.first() {
            self.at(place(Some("force")), f.span());
        }
        let site = site(&c.point, &mut self.t, cx);
        let locus = locus(&c.locus, &mut self.t, cx);
        let forces: Vec<Symbol> = c
            .forces
            .iter()
            .filter_map(|f| self.t.get(f, SymbolKind::Input, "a reaction force", cx))
            .collect();
        if let (Some(site), Some(locus)) = (site, locus) {
            self.model.constraints.push(Constraint {
                name,
                point: PointRef {
                    body: c.point.body.to_string(),
                    site,
                },
                locus,
                forces,
            });
        }
    }

    /// `independent θ, branch b;`: a link angle (or a name not yet used) and the branch.
    fn independent(&mut self, symbol: &Ident, branch: Option<&Ident>, cx: &mut Ctxt) {
        self.at(Place::Independent, symbol.span());
        let known = self.t.kinds.get(&symbol.to_string()).map(|(k, _)| *k);
        self.model.independent = match known {
            Some(SymbolKind::Coord { .. }) | None => Symbol::coord(&symbol.to_string()).ok(),
            Some(_) => {
                cx.error(
                    symbol.span(),
                    format!("`{symbol}` is not a link angle; name the `angle` of a link"),
                );
                None
            }
        };
        if let Some(b) = branch {
            match b.to_string().as_str() {
                "positive" => self.model.branch = Branch::Positive,
                "negative" => self.model.branch = Branch::Negative,
                other => cx.error(
                    b.span(),
                    format!(
                        "unknown branch `{other}`; write `branch positive` or `branch negative`"
                    ),
                ),
            }
        }
    }
}

/// A constraint's point on its body: a named site or a local point.
fn site(p: &PointDecl, t: &mut SymbolTable, cx: &mut Ctxt) -> Option<Site> {
    match &p.site {
        SiteDecl::Named(s) => match s.to_string().as_str() {
            "start" => Some(Site::Start),
            "end" => Some(Site::End),
            "com" => Some(Site::Com),
            other => {
                cx.error(s.span(), format!("`{other}` is not a point of a link; write `start`, `end`, `com` or `{}(along, across)`", p.body));
                None
            }
        },
        SiteDecl::Local(a, b) => Some(Site::Local {
            along: t.value(a, "a point coordinate", cx),
            across: t.value(b, "a point coordinate", cx),
        }),
    }
}

/// The locus a constraint holds its point on: `.x == v`, `.y == v`, a line or a fixed point.
fn locus(l: &LocusDecl, t: &mut SymbolTable, cx: &mut Ctxt) -> Option<Locus> {
    match l {
        LocusDecl::Axis(axis, v) => match axis.to_string().as_str() {
            "x" => Some(Locus::VerticalLine {
                x: t.value(v, "a parameter", cx),
            }),
            "y" => Some(Locus::HorizontalLine {
                y: t.value(v, "a parameter", cx),
            }),
            other => {
                cx.error(
                    axis.span(),
                    format!("`{other}` is not a coordinate of a point; write `.x` or `.y`"),
                );
                None
            }
        },
        LocusDecl::Line(nx, ny, v) => Some(Locus::Line {
            nx: t.value(nx, "a parameter", cx),
            ny: t.value(ny, "a parameter", cx),
            c: t.value(v, "a parameter", cx),
        }),
        LocusDecl::Fixed(x, y) => Some(Locus::Fixed {
            x: t.value(x, "a parameter", cx),
            y: t.value(y, "a parameter", cx),
        }),
    }
}

/// A muscle attachment: a named site or a local point.
fn point(p: &PointDecl, t: &mut SymbolTable, cx: &mut Ctxt) -> Option<Point> {
    let body = p.body.to_string();
    match &p.site {
        SiteDecl::Local(a, b) => Some(Point {
            body,
            along: t.value(a, "a point coordinate", cx),
            across: t.value(b, "a point coordinate", cx),
        }),
        SiteDecl::Named(s) => {
            cx.error(s.span(), format!("a muscle attaches at a point given in its body's frame; write `{body}(along, across)`"));
            None
        }
    }
}

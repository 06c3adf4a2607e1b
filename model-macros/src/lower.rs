//! From the syntax tree to `liftchain_derive`'s model description: symbols get their kinds
//! from where they appear, and every element's tokens are remembered so that the
//! derivation's errors can be put under the right one.

use std::collections::{BTreeMap, BTreeSet};

use liftchain_derive::mechanics::{
    Branch, Constraint, Joint, Link, Locus, Model, Muscle, Place, Point, PointMass, PointRef, Site,
    nearest, quoted, suggestion,
};
use liftchain_derive::{Expr, Symbol, SymbolKind, Symbols, rational_to_f64};
use proc_macro2::Span;
use syn::Ident;

use crate::ast::{
    ConstraintDecl, Item, JointDecl, LINK_FIELDS, LinkDecl, LocusDecl, ModelInput, MuscleDecl,
    PointDecl, PointMassDecl, SITES, SiteDecl, Value,
};
use crate::ctxt::Ctxt;

/// The lowered model, with where each of its elements was written.
pub struct Lowered {
    pub model: Model,
    /// Parameters in order of first appearance: the fields of the generated `Params`.
    pub params: Vec<Symbol>,
    spans: BTreeMap<Place, Span>,
    /// Places whose value was a mistake already reported: the derivation's checks find them
    /// empty, and what they would say about that is not news.
    reported: BTreeSet<Place>,
    whole: Span,
}

impl Lowered {
    /// The inputs, in the order of the generated `Inputs`: joint torques, then muscle tensions.
    pub fn inputs(&self) -> Vec<Symbol> {
        let torques = self.model.joints.iter().filter_map(|j| j.torque.clone());
        torques
            .chain(self.model.muscles.iter().map(|m| m.tension.clone()))
            .collect()
    }

    /// Whether a mistake at `place` was reported while lowering, so the checks' error about
    /// the same place would repeat it.
    pub fn reported(&self, place: &Place) -> bool {
        self.reported.contains(place)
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
            .get(place)
            .or_else(|| self.spans.get(&fallback))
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

    /// The symbol at a place that takes a name only.
    fn name(&mut self, v: &Value, role: &NameRole, cx: &mut Ctxt) -> Option<Symbol> {
        let ident = only_name(v, role).map_err(|e| cx.push(e)).ok()?;
        self.get(ident, role.kind, role.what, cx)
    }

    /// The expression at a place that takes a parameter: a parameter, a number the sign rule
    /// allows, or, where any sign goes, a negated parameter.
    fn param(&mut self, v: &Value, role: &ParamRole, cx: &mut Ctxt) -> Option<Expr> {
        let (what, sign) = (role.what, role.sign);
        match v {
            Value::Symbol(i) => self
                .get(i, SymbolKind::Param, what, cx)
                .map(|s| Expr::symbol(&s)),
            Value::Negated { name, .. } if sign == Sign::Any => self
                .get(name, SymbolKind::Param, what, cx)
                .map(|s| -Expr::symbol(&s)),
            Value::Negated { .. } => {
                let numbers = sign.numbers();
                let message = format!(
                    "{what} is a parameter name or {numbers}; write a new parameter for `{}`",
                    v.text()
                );
                cx.push(v.error(message));
                None
            }
            Value::Number { text, .. } => {
                let e = Expr::parse(text, &Symbols::new())
                    .map_err(|e| cx.push(v.error(e)))
                    .ok()?;
                let value = e.as_num().map_or(f64::NAN, rational_to_f64);
                match sign.broken_by(value) {
                    None => Some(e),
                    Some(rule) => {
                        cx.push(v.error(format!("{what} {rule}, not `{text}`")));
                        None
                    }
                }
            }
            Value::Invalid(e) => {
                cx.push(e.clone());
                None
            }
        }
    }
}

/// A place that takes a name: what it is, the kind of symbol, and what the name becomes.
struct NameRole {
    what: &'static str,
    kind: SymbolKind,
    becomes: &'static str,
}

/// A place that takes a parameter: what it is, and which numbers it may be.
struct ParamRole {
    what: &'static str,
    sign: Sign,
}

/// The numbers a parameter place allows: the sign its physical quantity has.
#[derive(Clone, Copy, PartialEq)]
enum Sign {
    /// A mass, a length, an inertia: greater than zero, in the given unit.
    Positive(&'static str),
    /// Gravity, which acts along −y: zero or more.
    NonNegative,
    /// A coordinate, a locus, a centre-of-mass offset.
    Any,
}

impl Sign {
    /// The numbers allowed, for a message.
    fn numbers(self) -> &'static str {
        match self {
            Sign::Positive(_) => "a positive number",
            Sign::NonNegative => "a number of at least 0",
            Sign::Any => "a number",
        }
    }

    /// The rule `value` breaks, if it breaks one.
    fn broken_by(self, value: f64) -> Option<String> {
        match self {
            Sign::Positive(unit)
                if value.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) =>
            {
                Some(format!("must be positive ({unit})"))
            }
            Sign::NonNegative if value.is_nan() || value < 0.0 => {
                Some("must not be negative (it acts along −y)".into())
            }
            _ => None,
        }
    }
}

const ANGLE: NameRole = NameRole {
    what: "a link angle",
    kind: SymbolKind::Coord { order: 0 },
    becomes: "the link's coordinate",
};
const INDEPENDENT: NameRole = NameRole {
    what: "the independent angle",
    kind: SymbolKind::Coord { order: 0 },
    becomes: "the `angle` of a link",
};
const TORQUE: NameRole = NameRole {
    what: "a joint torque",
    kind: SymbolKind::Input,
    becomes: "a field of `Inputs`",
};
const TENSION: NameRole = NameRole {
    what: "a muscle tension",
    kind: SymbolKind::Input,
    becomes: "a field of `Inputs`",
};
const FORCE: NameRole = NameRole {
    what: "a reaction force",
    kind: SymbolKind::Input,
    becomes: "a component of `Reactions`",
};
const GRAVITY: ParamRole = ParamRole {
    what: "gravity",
    sign: Sign::NonNegative,
};
const POINT_MASS: ParamRole = ParamRole {
    what: "a point mass",
    sign: Sign::Positive("kg"),
};
const COORDINATE: ParamRole = ParamRole {
    what: "a point coordinate",
    sign: Sign::Any,
};
const LOCUS: ParamRole = ParamRole {
    what: "a constraint's value",
    sign: Sign::Any,
};
/// A link's properties after its angle, each with its role.
const LINK_PARAMS: [(&str, ParamRole); 4] = [
    (
        "mass",
        ParamRole {
            what: "a link mass",
            sign: Sign::Positive("kg"),
        },
    ),
    (
        "length",
        ParamRole {
            what: "a link length",
            sign: Sign::Positive("m"),
        },
    ),
    (
        "com",
        ParamRole {
            what: "a link's centre of mass",
            sign: Sign::Any,
        },
    ),
    (
        "inertia",
        ParamRole {
            what: "a link inertia",
            sign: Sign::Positive("kg·m²"),
        },
    ),
];

/// The name at a place that takes one, or why a number or `-name` cannot go there.
fn only_name<'v>(v: &'v Value, role: &NameRole) -> syn::Result<&'v Ident> {
    match v {
        Value::Symbol(i) => Ok(i),
        Value::Invalid(e) => Err(e.clone()),
        _ => Err(v.error(format!(
            "{} is a name (it becomes {}), not `{}`",
            role.what,
            role.becomes,
            v.text()
        ))),
    }
}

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
        reported: BTreeSet::new(),
        declared: BTreeMap::new(),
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
        reported: l.reported,
        whole: input.name.span(),
    }
}

/// A lowering under way: the symbols seen so far, the model built so far, and the token each
/// element and field was written at.
struct Lowering {
    t: SymbolTable,
    model: Model,
    spans: BTreeMap<Place, Span>,
    reported: BTreeSet<Place>,
    /// What each once-only declaration (`gravity`, `independent`) first said.
    declared: BTreeMap<&'static str, String>,
}

impl Lowering {
    /// Remembers where `place` was written, for the derivation's errors about it.
    fn at(&mut self, place: Place, span: Span) {
        self.spans.insert(place, span);
    }

    /// `value`, remembering `place` as reported when lowering it found a mistake.
    fn settle<T>(&mut self, place: Place, value: Option<T>) -> Option<T> {
        if value.is_none() {
            self.reported.insert(place);
        }
        value
    }

    /// Whether this is the first `keyword` declaration; a second one is an error naming the first.
    fn first(&mut self, keyword: &'static str, v: &Value, cx: &mut Ctxt) -> bool {
        if let Some(first) = self.declared.get(keyword) {
            cx.push(v.error(format!(
                "a second `{keyword}` declaration; the model already has `{keyword} {first};`, keep one of the two"
            )));
            return false;
        }
        self.declared.insert(keyword, v.text());
        true
    }

    /// `gravity g;`: the gravity parameter, or a number (m/s²), declared once.
    fn gravity(&mut self, g: &Value, cx: &mut Ctxt) {
        if !self.first("gravity", g, cx) {
            return;
        }
        self.at(Place::Gravity, g.span());
        let value = self.t.param(g, &GRAVITY, cx);
        self.model.gravity = self.settle(Place::Gravity, value);
    }

    /// `link name { angle: …, mass: …, … }`: each known property once; the angle a
    /// coordinate, the rest parameters or numbers.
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
        for e in &l.broken {
            cx.push(e.clone());
        }
        let mut seen = BTreeSet::new();
        for (k, v) in &l.props {
            let field = k.to_string();
            let Some(&f) = LINK_FIELDS.iter().find(|f| **f == field) else {
                let hint = match nearest(&field, &LINK_FIELDS) {
                    Some(near) => {
                        // The misspelt property is the one missing: say so once.
                        self.reported.insert(place(Some(near)));
                        format!("; did you mean `{near}`?")
                    }
                    None => format!("; expected one of {}", quoted(&LINK_FIELDS)),
                };
                cx.error(
                    k.span(),
                    format!("unknown property `{field}` of link `{name}`{hint}"),
                );
                continue;
            };
            if !seen.insert(f) {
                cx.error(
                    k.span(),
                    format!("link `{name}` gives `{f}` twice; keep one"),
                );
                continue;
            }
            self.at(place(Some(f)), v.span());
            if f == "angle" {
                let angle = self.t.name(v, &ANGLE, cx);
                link.angle = self.settle(place(Some(f)), angle);
                continue;
            }
            let (_, role) = LINK_PARAMS
                .iter()
                .find(|(p, _)| *p == f)
                .expect("a link field");
            let value = self.t.param(v, role, cx);
            let value = self.settle(place(Some(f)), value);
            match f {
                "mass" => link.mass = value,
                "length" => link.length = value,
                "com" => link.com = value,
                _ => link.inertia = value,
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
            let torque = self.t.name(tq, &TORQUE, cx);
            self.settle(place(Some("torque")), torque)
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
        let tension = self.t.name(&m.tension, &TENSION, cx);
        if let (Some(from), Some(to), Some(tension)) = (from, to, tension) {
            self.model.muscles.push(Muscle {
                name,
                from,
                to,
                tension,
            });
        }
    }

    /// `point_mass name: link.end, mass M;`: a mass, a parameter or a number, at a link's end.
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
        if let Some(mass) = self.t.param(&pm.mass, &POINT_MASS, cx) {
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
        let forces: Vec<Option<Symbol>> = c
            .forces
            .iter()
            .map(|f| self.t.name(f, &FORCE, cx))
            .collect();
        if forces.iter().any(Option::is_none) {
            self.reported.insert(place(Some("force")));
        }
        if let (Some(site), Some(locus)) = (site, locus) {
            self.model.constraints.push(Constraint {
                name,
                point: PointRef {
                    body: c.point.body.to_string(),
                    site,
                },
                locus,
                forces: forces.into_iter().flatten().collect(),
            });
        }
    }

    /// `independent θ, branch b;`: a link angle (or a name not yet used) and the branch,
    /// declared once.
    fn independent(&mut self, symbol: &Value, branch: Option<&Ident>, cx: &mut Ctxt) {
        if !self.first("independent", symbol, cx) {
            return;
        }
        self.at(Place::Independent, symbol.span());
        let angle = only_name(symbol, &INDEPENDENT)
            .map_err(|e| cx.push(e))
            .ok()
            .and_then(|s| self.independent_angle(s, cx));
        self.model.independent = self.settle(Place::Independent, angle);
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

    /// The coordinate `independent` names: a link angle, or a name not yet used (which the
    /// checks then find is not one).
    fn independent_angle(&mut self, symbol: &Ident, cx: &mut Ctxt) -> Option<Symbol> {
        match self.t.kinds.get(&symbol.to_string()).map(|(k, _)| *k) {
            Some(SymbolKind::Coord { .. }) | None => Symbol::coord(&symbol.to_string())
                .map_err(|e| cx.error(symbol.span(), e))
                .ok(),
            Some(_) => {
                cx.error(
                    symbol.span(),
                    format!("`{symbol}` is not a link angle; name the `angle` of a link"),
                );
                None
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
                let hint = suggestion(other, &SITES, || {
                    format!("write {} or `{}(along, across)`", quoted(&SITES), p.body)
                });
                cx.error(
                    s.span(),
                    format!("`{other}` is not a point of a link; {hint}"),
                );
                None
            }
        },
        SiteDecl::Local(a, b) => {
            local(a, b, t, cx).map(|(along, across)| Site::Local { along, across })
        }
    }
}

/// A point's `(along, across)` in its body's frame: both, or `None` after reporting why not.
fn local(a: &Value, b: &Value, t: &mut SymbolTable, cx: &mut Ctxt) -> Option<(Expr, Expr)> {
    let along = t.param(a, &COORDINATE, cx);
    let across = t.param(b, &COORDINATE, cx);
    along.zip(across)
}

/// The locus a constraint holds its point on: `.x == v`, `.y == v`, a line or a fixed point.
fn locus(l: &LocusDecl, t: &mut SymbolTable, cx: &mut Ctxt) -> Option<Locus> {
    let mut value = |v: &Value| t.param(v, &LOCUS, cx);
    match l {
        LocusDecl::Axis(axis, v) => match axis.to_string().as_str() {
            "x" => Some(Locus::VerticalLine { x: value(v)? }),
            "y" => Some(Locus::HorizontalLine { y: value(v)? }),
            other => {
                cx.error(
                    axis.span(),
                    format!("`{other}` is not a coordinate of a point; write `.x` or `.y`"),
                );
                None
            }
        },
        LocusDecl::Line(nx, ny, c) => {
            let (nx, ny, c) = (value(nx), value(ny), value(c));
            Some(Locus::Line {
                nx: nx?,
                ny: ny?,
                c: c?,
            })
        }
        LocusDecl::Fixed(x, y) => {
            let (x, y) = (value(x), value(y));
            Some(Locus::Fixed { x: x?, y: y? })
        }
    }
}

/// A muscle attachment: a local point on its body.
fn point(p: &PointDecl, t: &mut SymbolTable, cx: &mut Ctxt) -> Option<Point> {
    match &p.site {
        SiteDecl::Local(a, b) => local(a, b, t, cx).map(|(along, across)| Point {
            body: p.body.to_string(),
            along,
            across,
        }),
        SiteDecl::Named(s) => {
            cx.error(s.span(), format!("a muscle attaches at a point given in its body's frame; write `{}(along, across)`", p.body));
            None
        }
    }
}

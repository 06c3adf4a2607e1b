//! The model language's syntax tree, parsed with syn. Nodes keep their tokens, so every
//! later check can point at the offending one.

use syn::parse::discouraged::Speculative;
use syn::parse::{Parse, ParseStream};
use syn::{Attribute, Ident, Token, Visibility, braced, parenthesized};

pub mod kw {
    syn::custom_keyword!(gravity);
    syn::custom_keyword!(link);
    syn::custom_keyword!(joint);
    syn::custom_keyword!(muscle);
    syn::custom_keyword!(point_mass);
    syn::custom_keyword!(constraint);
    syn::custom_keyword!(independent);
    syn::custom_keyword!(torque);
    syn::custom_keyword!(tension);
    syn::custom_keyword!(force);
    syn::custom_keyword!(mass);
    syn::custom_keyword!(on);
    syn::custom_keyword!(branch);
}

/// `model! { /// docs  pub mod name { items… } }`.
pub struct ModelInput {
    pub attrs: Vec<Attribute>,
    pub vis: Visibility,
    pub name: Ident,
    pub items: Vec<Item>,
    /// Items that did not parse; the rest of the model still did.
    pub errors: Vec<syn::Error>,
}

pub enum Item {
    Gravity(Ident),
    Link(LinkDecl),
    Joint(JointDecl),
    Muscle(MuscleDecl),
    PointMass(PointMassDecl),
    Constraint(ConstraintDecl),
    Independent {
        symbol: Ident,
        branch: Option<Ident>,
    },
}

pub struct LinkDecl {
    pub name: Ident,
    pub props: Vec<(Ident, Ident)>,
}

pub struct JointDecl {
    pub name: Ident,
    pub parent: Ident,
    pub child: Ident,
    pub torque: Option<Ident>,
}

/// A number or a parameter symbol, as a coordinate of a point or a locus.
pub enum Value {
    Symbol(Ident),
    Number {
        text: String,
        span: proc_macro2::Span,
    },
}

/// A body and a point on it: `body.start`, `body.end`, `body.com` or `body(along, across)`.
pub struct PointDecl {
    pub body: Ident,
    pub site: SiteDecl,
}

pub enum SiteDecl {
    Named(Ident),
    Local(Value, Value),
}

pub struct MuscleDecl {
    pub name: Ident,
    pub from: PointDecl,
    pub to: PointDecl,
    pub tension: Ident,
}

pub struct PointMassDecl {
    pub name: Ident,
    pub point: PointDecl,
    pub mass: Ident,
}

pub enum LocusDecl {
    /// `point.x == v` or `point.y == v`.
    Axis(Ident, Value),
    /// `point on (nx, ny) == c`.
    Line(Value, Value, Value),
    /// `point == (x, y)`.
    Fixed(Value, Value),
}

pub struct ConstraintDecl {
    pub name: Ident,
    pub point: PointDecl,
    pub locus: LocusDecl,
    pub forces: Vec<Ident>,
}

const KEYWORDS: &str =
    "`gravity`, `link`, `joint`, `muscle`, `point_mass`, `constraint` or `independent`";

impl Parse for ModelInput {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let attrs = input.call(Attribute::parse_outer)?;
        let vis: Visibility = input.parse()?;
        input.parse::<Token![mod]>()?;
        let name: Ident = input.parse()?;
        let content;
        braced!(content in input);
        let mut items = Vec::new();
        let mut errors = Vec::new();
        while !content.is_empty() {
            let fork = content.fork();
            match Item::parse(&fork) {
                Ok(item) => {
                    content.advance_to(&fork);
                    items.push(item);
                }
                Err(e) => {
                    errors.push(e);
                    skip_item(&content)?;
                }
            }
        }
        Ok(ModelInput {
            attrs,
            vis,
            name,
            items,
            errors,
        })
    }
}

/// Skips to the end of a malformed item: past its `;`, or past its braced body.
fn skip_item(input: ParseStream) -> syn::Result<()> {
    while !input.is_empty() {
        if input.peek(Token![;]) {
            input.parse::<Token![;]>()?;
            return Ok(());
        }
        let tt: proc_macro2::TokenTree = input.parse()?;
        if let proc_macro2::TokenTree::Group(g) = tt {
            if g.delimiter() == proc_macro2::Delimiter::Brace {
                return Ok(());
            }
        }
    }
    Ok(())
}

impl Parse for Item {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        // Doc comments on items are allowed and ignored.
        input.call(Attribute::parse_outer)?;
        let l = input.lookahead1();
        if l.peek(kw::gravity) {
            input.parse::<kw::gravity>()?;
            let g = input.parse()?;
            input.parse::<Token![;]>()?;
            Ok(Item::Gravity(g))
        } else if l.peek(kw::link) {
            input.parse::<kw::link>()?;
            let name = input.parse()?;
            let body;
            braced!(body in input);
            let mut props = Vec::new();
            while !body.is_empty() {
                let key: Ident = body.parse()?;
                body.parse::<Token![:]>()?;
                let value: Ident = body.parse()?;
                props.push((key, value));
                if !body.is_empty() {
                    body.parse::<Token![,]>()?;
                }
            }
            Ok(Item::Link(LinkDecl { name, props }))
        } else if l.peek(kw::joint) {
            input.parse::<kw::joint>()?;
            let name = input.parse()?;
            input.parse::<Token![:]>()?;
            let parent = input.parse()?;
            input.parse::<Token![->]>()?;
            let child = input.parse()?;
            let torque = if input.peek(Token![,]) {
                input.parse::<Token![,]>()?;
                input.parse::<kw::torque>()?;
                Some(input.parse()?)
            } else {
                None
            };
            input.parse::<Token![;]>()?;
            Ok(Item::Joint(JointDecl {
                name,
                parent,
                child,
                torque,
            }))
        } else if l.peek(kw::muscle) {
            input.parse::<kw::muscle>()?;
            let name = input.parse()?;
            input.parse::<Token![:]>()?;
            let from = input.parse()?;
            input.parse::<Token![->]>()?;
            let to = input.parse()?;
            input.parse::<Token![,]>()?;
            input.parse::<kw::tension>()?;
            let tension = input.parse()?;
            input.parse::<Token![;]>()?;
            Ok(Item::Muscle(MuscleDecl {
                name,
                from,
                to,
                tension,
            }))
        } else if l.peek(kw::point_mass) {
            input.parse::<kw::point_mass>()?;
            let name = input.parse()?;
            input.parse::<Token![:]>()?;
            let point = input.parse()?;
            input.parse::<Token![,]>()?;
            input.parse::<kw::mass>()?;
            let mass = input.parse()?;
            input.parse::<Token![;]>()?;
            Ok(Item::PointMass(PointMassDecl { name, point, mass }))
        } else if l.peek(kw::constraint) {
            input.parse::<kw::constraint>()?;
            parse_constraint(input).map(Item::Constraint)
        } else if l.peek(kw::independent) {
            input.parse::<kw::independent>()?;
            let symbol = input.parse()?;
            let branch = if input.peek(Token![,]) {
                input.parse::<Token![,]>()?;
                input.parse::<kw::branch>()?;
                Some(input.parse()?)
            } else {
                None
            };
            input.parse::<Token![;]>()?;
            Ok(Item::Independent { symbol, branch })
        } else if input.peek(Ident) {
            let word: Ident = input.parse()?;
            Err(syn::Error::new(
                word.span(),
                format!("unknown keyword `{word}`; expected {KEYWORDS}"),
            ))
        } else {
            Err(l.error())
        }
    }
}

fn parse_constraint(input: ParseStream) -> syn::Result<ConstraintDecl> {
    let name = input.parse()?;
    input.parse::<Token![:]>()?;
    let point = input.parse()?;
    let locus = if input.peek(Token![.]) {
        input.parse::<Token![.]>()?;
        let axis: Ident = input.parse()?;
        input.parse::<Token![==]>()?;
        LocusDecl::Axis(axis, input.parse()?)
    } else if input.peek(kw::on) {
        input.parse::<kw::on>()?;
        let (nx, ny) = pair(input)?;
        input.parse::<Token![==]>()?;
        LocusDecl::Line(nx, ny, input.parse()?)
    } else {
        input.parse::<Token![==]>()?;
        let (x, y) = pair(input)?;
        LocusDecl::Fixed(x, y)
    };
    input.parse::<Token![,]>()?;
    input.parse::<kw::force>()?;
    let forces = if input.peek(syn::token::Paren) {
        let inner;
        parenthesized!(inner in input);
        inner
            .parse_terminated(Ident::parse, Token![,])?
            .into_iter()
            .collect()
    } else {
        vec![input.parse()?]
    };
    input.parse::<Token![;]>()?;
    Ok(ConstraintDecl {
        name,
        point,
        locus,
        forces,
    })
}

/// `(a, b)`.
fn pair(input: ParseStream) -> syn::Result<(Value, Value)> {
    let inner;
    parenthesized!(inner in input);
    let a = inner.parse()?;
    inner.parse::<Token![,]>()?;
    let b = inner.parse()?;
    Ok((a, b))
}

impl Parse for PointDecl {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let body: Ident = input.parse()?;
        let site = if input.peek(syn::token::Paren) {
            let (a, b) = pair(input)?;
            SiteDecl::Local(a, b)
        } else {
            input.parse::<Token![.]>()?;
            SiteDecl::Named(input.parse()?)
        };
        Ok(PointDecl { body, site })
    }
}

impl Parse for Value {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let negative = input.peek(Token![-]);
        let span = input.span();
        if negative {
            input.parse::<Token![-]>()?;
        }
        let sign = if negative { "-" } else { "" };
        if input.peek(syn::LitInt) {
            let lit: syn::LitInt = input.parse()?;
            Ok(Value::Number {
                text: format!("{sign}{}", lit.base10_digits()),
                span,
            })
        } else if input.peek(syn::LitFloat) {
            let lit: syn::LitFloat = input.parse()?;
            Ok(Value::Number {
                text: format!("{sign}{}", lit.base10_digits()),
                span,
            })
        } else if negative {
            Err(syn::Error::new(
                span,
                "a negative coordinate must be a number; declare a parameter for a symbolic one",
            ))
        } else {
            Ok(Value::Symbol(input.parse()?))
        }
    }
}

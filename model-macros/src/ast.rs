//! The model language's syntax tree, parsed with syn. Nodes keep their tokens, so every
//! later check can point at the offending one.

use liftchain_derive::mechanics::{alternatives, suggestion};
use proc_macro2::{Span, TokenStream, TokenTree};
use quote::ToTokens;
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
    Gravity(Value),
    Link(LinkDecl),
    Joint(JointDecl),
    Muscle(MuscleDecl),
    PointMass(PointMassDecl),
    Constraint(ConstraintDecl),
    Independent {
        symbol: Value,
        branch: Option<Ident>,
    },
}

pub struct LinkDecl {
    pub name: Ident,
    pub props: Vec<(Ident, Value)>,
    /// Properties too malformed to have a name (`3: m1`); the others still parsed.
    pub broken: Vec<syn::Error>,
}

pub struct JointDecl {
    pub name: Ident,
    pub parent: Ident,
    pub child: Ident,
    pub torque: Option<Value>,
}

/// What is written where a symbol or a number goes: one name or one number, optionally
/// negated. Which of them a place accepts is the lowering's to say, under the role the place
/// has; anything else is kept as its error, so that the item around it still parses.
pub enum Value {
    Symbol(Ident),
    /// `-name`.
    Negated {
        tokens: TokenStream,
        name: Ident,
    },
    /// A number literal, its text in the engine's form (`-0.02`, `1e-3`, `16` for `0x10`).
    Number {
        tokens: TokenStream,
        text: String,
    },
    /// Not a name or a plain number: why, at the offending tokens.
    Invalid(syn::Error),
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
    pub tension: Value,
}

pub struct PointMassDecl {
    pub name: Ident,
    pub point: PointDecl,
    pub mass: Value,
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
    pub forces: Vec<Value>,
}

/// A link's properties, in the order the documents list them.
pub(crate) const LINK_FIELDS: [&str; 5] = ["angle", "mass", "length", "com", "inertia"];

/// The named points of a link.
pub(crate) const SITES: [&str; 3] = ["start", "end", "com"];

const KEYWORDS: [&str; 7] = [
    "gravity",
    "link",
    "joint",
    "muscle",
    "point_mass",
    "constraint",
    "independent",
];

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
            let (props, broken) = link_properties(&body);
            Ok(Item::Link(LinkDecl {
                name,
                props,
                broken,
            }))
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
            let hint = suggestion(&word.to_string(), &KEYWORDS, || {
                format!("expected {}", alternatives(&KEYWORDS))
            });
            Err(syn::Error::new(
                word.span(),
                format!("unknown keyword `{word}`; {hint}"),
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
            .parse_terminated(Value::parse, Token![,])?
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

/// A link's `key: value, …`, each property on its own: a malformed one is reported and
/// skipped to the next `,`, so one mistake does not lose the link (and bury its joint under
/// "not a link").
fn link_properties(body: ParseStream) -> (Vec<(Ident, Value)>, Vec<syn::Error>) {
    let (mut props, mut broken) = (Vec::new(), Vec::new());
    while !body.is_empty() {
        match body.parse::<Ident>() {
            Ok(key) => {
                let value = match body.parse::<Token![:]>() {
                    Ok(_) => body.parse().unwrap_or_else(Value::Invalid),
                    Err(e) => Value::Invalid(e),
                };
                props.push((key, value));
            }
            Err(_) => broken.push(syn::Error::new(
                body.span(),
                format!("expected a property: {}", alternatives(&LINK_FIELDS)),
            )),
        }
        skip_to_separator(body);
        let _ = body.parse::<Option<Token![,]>>();
    }
    (props, broken)
}

/// Skips what is left of a value, up to the `,` or `;` that ends it or the end of its group.
fn skip_to_separator(input: ParseStream) {
    while !at_separator(input) {
        let _ = input.parse::<TokenTree>();
    }
}

fn at_separator(input: ParseStream) -> bool {
    input.is_empty() || input.peek(Token![,]) || input.peek(Token![;])
}

impl Parse for Value {
    /// Never an error: what is not a value becomes `Value::Invalid`, and the tokens up to the
    /// value's end are consumed, so the item's `,` or `;` comes next.
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let value = one_value(input);
        if at_separator(input) {
            return Ok(value);
        }
        let extra = input.span();
        skip_to_separator(input);
        Ok(match value {
            Value::Invalid(e) => Value::Invalid(e),
            _ => Value::Invalid(syn::Error::new(
                extra,
                "expected `,` or `;`: a value here is one name or one number, not an expression",
            )),
        })
    }
}

/// `name`, `-name`, a number or a negative number, or why the next tokens are none of these.
fn one_value(input: ParseStream) -> Value {
    let minus: Option<Token![-]> = input.parse().unwrap_or_default();
    if input.peek(syn::Lit) {
        let lit: syn::Lit = input.parse().expect("peeked a literal");
        let mut tokens = minus.to_token_stream();
        lit.to_tokens(&mut tokens);
        return match number(&lit) {
            Ok(digits) => Value::Number {
                text: format!("{}{digits}", if minus.is_some() { "-" } else { "" }),
                tokens,
            },
            Err(why) => Value::Invalid(syn::Error::new_spanned(lit, why)),
        };
    }
    if input.peek(Ident) {
        let name: Ident = input.parse().expect("peeked an identifier");
        return match minus {
            Some(m) => Value::Negated {
                tokens: quote::quote!(#m #name),
                name,
            },
            None => Value::Symbol(name),
        };
    }
    let found = input
        .cursor()
        .token_tree()
        .map_or_else(|| "nothing".to_string(), |(tt, _)| format!("`{tt}`"));
    Value::Invalid(syn::Error::new(
        input.span(),
        format!("expected a name or a number, found {found}"),
    ))
}

/// The digits of a number literal in the engine's text form, or why it is not a plain one.
fn number(lit: &syn::Lit) -> Result<String, String> {
    let (digits, suffix) = match lit {
        syn::Lit::Int(i) => (i.base10_digits(), i.suffix()),
        syn::Lit::Float(f) => (f.base10_digits(), f.suffix()),
        other => {
            let found = other.to_token_stream();
            return Err(format!("expected a name or a number, found `{found}`"));
        }
    };
    if suffix.is_empty() {
        Ok(digits.to_string())
    } else {
        Err(format!(
            "a number here is a plain f64 with no type suffix; write `{digits}`, not `{}`",
            lit.to_token_stream()
        ))
    }
}

impl Value {
    /// Where the value is written: its first token.
    pub fn span(&self) -> Span {
        match self {
            Value::Symbol(name) => name.span(),
            Value::Negated { tokens, .. } | Value::Number { tokens, .. } => tokens
                .clone()
                .into_iter()
                .next()
                .map_or_else(Span::call_site, |t| t.span()),
            Value::Invalid(e) => e.span(),
        }
    }

    /// The value as written, for messages: `l2`, `-l2`, `-0.02`.
    pub fn text(&self) -> String {
        match self {
            Value::Symbol(name) => name.to_string(),
            Value::Negated { name, .. } => format!("-{name}"),
            Value::Number { text, .. } => text.clone(),
            Value::Invalid(_) => String::new(),
        }
    }

    /// An error under the whole value (`-0.02`, not only its `-`); an invalid value's own error.
    pub fn error(&self, message: impl std::fmt::Display) -> syn::Error {
        match self {
            Value::Symbol(name) => syn::Error::new(name.span(), message),
            Value::Negated { tokens, .. } | Value::Number { tokens, .. } => {
                syn::Error::new_spanned(tokens, message)
            }
            Value::Invalid(e) => e.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use liftchain_derive::{Expr, Symbols, rational_to_f64};

    use super::Value;

    /// Every way of writing a plain number reads as its exact value.
    #[test]
    fn numbers_reach_the_engine_exactly() {
        for (written, want) in [
            ("3", 3.0),
            ("0.25", 0.25),
            ("-0.02", -0.02),
            ("1e-3", 1e-3),
            ("1.5E+2", 150.0),
            ("0x10", 16.0),
            ("1_000.5", 1000.5),
        ] {
            let Ok(Value::Number { text, .. }) = syn::parse_str::<Value>(written) else {
                panic!("`{written}` is not read as a number");
            };
            let e = Expr::parse(&text, &Symbols::new()).unwrap();
            assert_eq!(e.as_num().map(rational_to_f64), Some(want), "{written}");
        }
        for suffixed in ["2.5f32", "3u8", "-1f64"] {
            let v = syn::parse_str::<Value>(suffixed).unwrap();
            assert!(matches!(v, Value::Invalid(_)), "{suffixed}");
        }
    }
}

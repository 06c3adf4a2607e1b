//! `Params::validate`: the parameter rules of `::liftchain::__private` applied to this
//! model's parameters — finite values, positive masses and lengths, inertias about the
//! proximal joints of at least m·l_C², a non-negative gravity and (for a reduced model) a
//! reachable full extension — each link's checks located at its declaration. A value
//! written as a number had its sign checked at compile time, so the sign rules apply to
//! parameters only; the rules that combine values read a number as itself.

use liftchain_derive::mechanics::{Derivation, Place};
use liftchain_derive::{Expr, SymbolKind, rational_to_f64};
use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use super::names::Names;
use crate::lower::Lowered;
use crate::span::located;

/// The body of `validate`: the first rule a value breaks is the error.
pub fn body(lowered: &Lowered, d: &Derivation, names: &Names) -> syn::Result<TokenStream> {
    let finite = lowered.params.iter().map(|s| {
        let (n, i) = (s.name(), format_ident!("{}", s.name()));
        quote! { ::liftchain::__private::finite(#n, self.#i)?; }
    });
    let mut links = Vec::new();
    for l in &lowered.model.links {
        let (Some(m), Some(len), Some(com), Some(inertia)) =
            (&l.mass, &l.length, &l.com, &l.inertia)
        else {
            continue;
        };
        let positive = [(m, "kg"), (len, "m")].map(|(e, unit)| {
            e.as_symbol().map(|s| {
                let (n, i) = (s.name(), format_ident!("{}", s.name()));
                quote! { ::liftchain::__private::positive(#n, self.#i, #unit)?; }
            })
        });
        let [(mn, mv), (cn, cv), (inn, iv)] = [m, com, inertia].map(|e| operand(e, names));
        let (mv, cv, iv) = (mv?, cv?, iv?);
        let link = &l.name;
        let checks = quote! {
            #(#positive)*
            ::liftchain::__private::inertia_about_joint(#link, (#inn, #iv), (#mn, #mv), (#cn, #cv))?;
        };
        let place = Place::Link {
            name: l.name.clone(),
            field: None,
        };
        links.push(located(checks, lowered.span(&place)));
    }
    let attachments = attachments(lowered, names)?;
    let gravity = lowered
        .model
        .gravity
        .as_ref()
        .and_then(Expr::as_symbol)
        .map(|g| {
            let (gn, gi) = (g.name(), format_ident!("{}", g.name()));
            quote! { ::liftchain::__private::gravity(#gn, self.#gi)?; }
        });
    let reach = match &d.reduced {
        Some(r) => {
            let end = names.body(std::slice::from_ref(&r.end_angle))?;
            let (name, value) = reach_param(d, lowered, names)?;
            let lengths = link_lengths(lowered)
                .into_iter()
                .map(|e| {
                    let (n, v) = operand(e, names);
                    v.map(|v| quote! { (#n, #v) })
                })
                .collect::<syn::Result<Vec<_>>>()?;
            Some(quote! {
                let p = self;
                let end: [f64; 1] = #end;
                ::liftchain::__private::reachable((#name, #value), end[0], &[#(#lengths),*])?;
            })
        }
        None => None,
    };
    Ok(quote! {
        #(#finite)*
        #(#links)*
        #(#attachments)*
        #gravity
        #reach
        Ok(())
    })
}

/// Each muscle end on a link lies within the link's length of its proximal joint.
fn attachments(lowered: &Lowered, names: &Names) -> syn::Result<Vec<TokenStream>> {
    let mut checks = Vec::new();
    for m in &lowered.model.muscles {
        for (end, point) in [("from", &m.from), ("to", &m.to)] {
            let Some(length) = lowered
                .model
                .links
                .iter()
                .find(|l| l.name == point.body)
                .and_then(|l| l.length.as_ref())
            else {
                continue;
            };
            let at = names.body(&[point.along.clone(), point.across.clone()])?;
            let (muscle, link) = (&m.name, &point.body);
            let (ln, lv) = operand(length, names);
            let lv = lv?;
            let place = Place::Muscle {
                name: m.name.clone(),
                field: None,
            };
            checks.push(located(
                quote! {
                    {
                        let p = self;
                        let at: [f64; 2] = #at;
                        ::liftchain::__private::attachment(#muscle, #end, #link, (#ln, #lv), at)?;
                    }
                },
                lowered.span(&place),
            ));
        }
    }
    Ok(checks)
}

/// What to blame when the constraint is out of reach: a parameter in the constraint's locus
/// if there is one, else the first link's length.
fn reach_param(
    d: &Derivation,
    lowered: &Lowered,
    names: &Names,
) -> syn::Result<(String, TokenStream)> {
    let c = &d.constraints[0];
    let lengths = link_lengths(lowered);
    let locus = c.residual.symbols().into_iter().find(|s| {
        s.kind() == SymbolKind::Param && !lengths.iter().any(|l| l.as_symbol() == Some(s))
    });
    let blamed = locus.map_or_else(|| lengths[0].clone(), |s| Expr::symbol(&s));
    let (name, value) = operand(&blamed, names);
    Ok((name, value?))
}

/// The links' lengths, in chain order.
fn link_lengths(lowered: &Lowered) -> Vec<&Expr> {
    lowered
        .model
        .links
        .iter()
        .filter_map(|l| l.length.as_ref())
        .collect()
}

/// A value as `validate` names and reads it: a parameter as itself (`"l1"`, `self.l1`), a
/// number by its value (`"0.3"`), anything else by its text, computed from the parameters.
fn operand(e: &Expr, names: &Names) -> (String, syn::Result<TokenStream>) {
    if let Some(s) = e.as_symbol() {
        let i = format_ident!("{}", s.name());
        return (s.name().to_string(), Ok(quote! { self.#i }));
    }
    let name = e
        .as_num()
        .map_or_else(|| e.to_string(), |r| rational_to_f64(r).to_string());
    let value = names.body(std::slice::from_ref(e)).map(|v| {
        quote! { { let p = self; let v: [f64; 1] = #v; v[0] } }
    });
    (name, value)
}

//! `Params::validate`: the parameter rules of `::liftchain::__private` applied to this
//! model's parameters — finite values, positive masses and lengths, inertias about the
//! proximal joints of at least m·l_C², a non-negative gravity and (for a reduced model) a
//! reachable full extension — each link's checks located at its declaration.

use liftchain_derive::mechanics::{Derivation, Place};
use liftchain_derive::{Symbol, SymbolKind};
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
    let links = lowered.model.links.iter().filter_map(|l| {
        let (Some(m), Some(len), Some(com), Some(inertia)) =
            (&l.mass, &l.length, &l.com, &l.inertia)
        else {
            return None;
        };
        let (mn, ln, cn, inn) = (m.name(), len.name(), com.name(), inertia.name());
        let [mi, li, ci, ii] = [mn, ln, cn, inn].map(|n| format_ident!("{n}"));
        let link = &l.name;
        let checks = quote! {
            ::liftchain::__private::positive(#mn, self.#mi, "kg")?;
            ::liftchain::__private::positive(#ln, self.#li, "m")?;
            ::liftchain::__private::inertia_about_joint(#link, (#inn, self.#ii), (#mn, self.#mi), (#cn, self.#ci))?;
        };
        let place = Place::Link {
            name: l.name.clone(),
            field: None,
        };
        Some(located(checks, lowered.span(&place)))
    });
    let attachments = attachments(lowered, names)?;
    let gravity = lowered.model.gravity.as_ref().map(|g| {
        let (gn, gi) = (g.name(), format_ident!("{}", g.name()));
        quote! { ::liftchain::__private::gravity(#gn, self.#gi)?; }
    });
    let reach = match &d.reduced {
        Some(r) => {
            let end = names.body(std::slice::from_ref(&r.end_angle))?;
            let name = reach_param(d, lowered);
            let vi = format_ident!("{name}");
            let lengths = link_lengths(lowered).into_iter().map(|s| {
                let (n, i) = (s.name(), format_ident!("{}", s.name()));
                quote! { (#n, self.#i) }
            });
            Some(quote! {
                let p = self;
                let end: [f64; 1] = #end;
                ::liftchain::__private::reachable((#name, self.#vi), end[0], &[#(#lengths),*])?;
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
            let (ln, li) = (length.name(), format_ident!("{}", length.name()));
            let place = Place::Muscle {
                name: m.name.clone(),
                field: None,
            };
            checks.push(located(
                quote! {
                    {
                        let p = self;
                        let at: [f64; 2] = #at;
                        ::liftchain::__private::attachment(#muscle, #end, #link, (#ln, self.#li), at)?;
                    }
                },
                lowered.span(&place),
            ));
        }
    }
    Ok(checks)
}

/// The parameter to name when the constraint is out of reach: one in the constraint's
/// locus if there is one, else the first link's length.
fn reach_param(d: &Derivation, lowered: &Lowered) -> String {
    let c = &d.constraints[0];
    let lengths = link_lengths(lowered);
    let candidate = c
        .residual
        .symbols()
        .into_iter()
        .find(|s| s.kind() == SymbolKind::Param && !lengths.contains(&s))
        .or_else(|| lengths.first().map(|s| (*s).clone()));
    candidate.map(|s| s.name().to_string()).unwrap_or_default()
}

/// The links' length parameters, in chain order.
fn link_lengths(lowered: &Lowered) -> Vec<&Symbol> {
    lowered
        .model
        .links
        .iter()
        .filter_map(|l| l.length.as_ref())
        .collect()
}

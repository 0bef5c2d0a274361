//! The code `#[derive(Variables)]` writes for one struct.

use proc_macro2::{Span, TokenStream};
use quote::{format_ident, quote, ToTokens};
use syn::{Data, DeriveInput, Expr, Fields, Ident, LitStr, Type};

use crate::attrs::{field_attrs, has_start, struct_attrs, FieldAttrs};

/// One field with what the generated code needs of it.
struct Field<'a> {
    ident: &'a Ident,
    vis: &'a syn::Visibility,
    ty: &'a Type,
    /// The type the field is declared through (`with`, `choice`), if not its own.
    via: Option<Type>,
    spec: Ident,
    kind: &'static str,
    attrs: FieldAttrs,
}

impl Field<'_> {
    /// The type whose `Variables` impl declares the field.
    fn declared_type(&self) -> TokenStream {
        match &self.via {
            Some(w) => w.to_token_stream(),
            None => self.ty.to_token_stream(),
        }
    }

    fn spec_static(&self) -> TokenStream {
        let spec = &self.spec;
        let a = &self.attrs;
        let name = match &a.name {
            Some(n) => n.to_token_stream(),
            None => LitStr::new(&self.ident.to_string(), self.ident.span()).to_token_stream(),
        };
        let kind = Ident::new(self.kind, Span::call_site());
        let mut set = Vec::new();
        if let Some(u) = &a.unit {
            set.push(quote!(unit: ::core::option::Option::Some(#u)));
        }
        if let Some(d) = &a.description {
            set.push(quote!(description: #d));
        }
        for (field, value) in [
            ("suffixes", &a.suffixes),
            ("names", &a.names),
            ("table", &a.table),
            ("units", &a.units),
            ("descriptions", &a.descriptions),
            ("depends", &a.depends),
        ] {
            if let Some(v) = value {
                let field = Ident::new(field, Span::call_site());
                set.push(quote!(#field: &#v));
            }
        }
        if let (Some(min), Some(max)) = (&a.min, &a.max) {
            set.push(quote!(range: ::core::option::Option::Some((#min, #max))));
        }
        if a.tunable {
            set.push(quote!(tunable: true));
        }
        quote! {
            static #spec: ::fmi_export::Spec = ::fmi_export::Spec {
                #(#set,)*
                ..::fmi_export::Spec::new(#name, ::fmi_export::Kind::#kind)
            };
        }
    }

    fn declare(&self) -> TokenStream {
        let (f, ty, spec) = (self.ident, self.ty, &self.spec);
        let w = self.declared_type();
        match &self.via {
            None => quote!(d.field::<#w>(&#spec, start.map(|s| &s.#f))),
            Some(_) => quote! {
                d.field::<#w>(
                    &#spec,
                    start.map(|s| <#w as ::fmi_export::Via<#ty>>::from_value(&s.#f)).as_ref(),
                )
            },
        }
    }

    fn read(&self) -> TokenStream {
        let (f, ty, spec) = (self.ident, self.ty, &self.spec);
        let w = self.declared_type();
        let value = quote! {
            ::fmi_export::Handles::read(&self.#f, v).map_err(|e| e.at(&#spec, None))?
        };
        let value = match &self.via {
            None => value,
            Some(_) => quote!(<#w as ::fmi_export::Via<#ty>>::into_value(#value)),
        };
        if self.attrs.min.is_some() {
            quote!({
                let x = #value;
                ::fmi_export::fields::check_range(&#spec, &x)?;
                x
            })
        } else {
            value
        }
    }

    fn write(&self) -> TokenStream {
        let (f, ty) = (self.ident, self.ty);
        let w = self.declared_type();
        match &self.via {
            None => quote!(::fmi_export::Handles::write(&self.#f, &value.#f, v)),
            Some(_) => quote! {
                ::fmi_export::Handles::write(
                    &self.#f,
                    &<#w as ::fmi_export::Via<#ty>>::from_value(&value.#f),
                    v,
                )
            },
        }
    }
}

fn named_fields(input: &DeriveInput) -> syn::Result<&syn::FieldsNamed> {
    if !input.generics.params.is_empty() {
        return Err(syn::Error::new_spanned(
            &input.generics,
            "derive(Variables) does not take generic structs",
        ));
    }
    match &input.data {
        Data::Struct(s) => match &s.fields {
            Fields::Named(named) => Ok(named),
            _ => Err(syn::Error::new_spanned(
                &input.ident,
                "derive(Variables) needs a struct with named fields",
            )),
        },
        _ => Err(syn::Error::new_spanned(
            &input.ident,
            "derive(Variables) needs a struct",
        )),
    }
}

fn check(field: &syn::Field, a: &FieldAttrs) -> syn::Result<()> {
    if a.min.is_some() != a.max.is_some() {
        return Err(syn::Error::new_spanned(field, "give both `min` and `max`"));
    }
    if a.choice && a.with.is_some() {
        return Err(syn::Error::new_spanned(
            field,
            "`choice` already declares the field through `fmi_export::ByName`; drop `with`",
        ));
    }
    if let Some(d) = &a.depends {
        if !matches!(d, Expr::Array(_)) {
            return Err(syn::Error::new_spanned(
                d,
                "`depends` takes a list of names: depends = [\"x_A\", \"tau\"]",
            ));
        }
    }
    Ok(())
}

pub fn expand(input: &DeriveInput) -> syn::Result<TokenStream> {
    let named = named_fields(input)?;
    let outer = struct_attrs(&input.attrs)?;
    let name = &input.ident;
    let refs = format_ident!("{}Refs", name);
    let mut fields = Vec::new();
    for field in &named.named {
        let ident = field.ident.as_ref().ok_or_else(|| {
            syn::Error::new_spanned(field, "derive(Variables) needs named fields")
        })?;
        let attrs = field_attrs(&field.attrs)?;
        check(field, &attrs)?;
        let kind = attrs.kind.or(outer.kind).ok_or_else(|| {
            syn::Error::new_spanned(
                field,
                "no kind: put #[fmi(parameter)] (or input, output, ...) on the struct or field",
            )
        })?;
        let ty = &field.ty;
        let via = match (&attrs.with, attrs.choice) {
            (Some(w), _) => Some(w.clone()),
            (None, true) => Some(syn::parse_quote!(::fmi_export::ByName<#ty>)),
            (None, false) => None,
        };
        let spec = format_ident!(
            "__FMI_{}_{}",
            name.to_string().to_uppercase(),
            ident.to_string().to_uppercase()
        );
        fields.push(Field {
            ident,
            vis: &field.vis,
            ty,
            via,
            spec,
            kind,
            attrs,
        });
    }
    let vis = &input.vis;
    let refs_doc = format!("Handles of the FMU variables of [`{name}`], field by field.");
    let refs_fields = fields.iter().map(|f| {
        let (fvis, ident, w) = (f.vis, f.ident, f.declared_type());
        let doc = format!("Handles of `{ident}`.");
        quote!(#[doc = #doc] #fvis #ident: <#w as ::fmi_export::Variables>::Refs)
    });
    let statics = fields.iter().map(Field::spec_static);
    let idents: Vec<&Ident> = fields.iter().map(|f| f.ident).collect();
    let declares = fields.iter().map(Field::declare);
    let reads = fields.iter().map(Field::read);
    let writes = fields.iter().map(Field::write);
    let start = if fields.iter().any(|f| has_start(f.kind)) {
        quote! {
            let default;
            let start: ::core::option::Option<&Self> = match start {
                ::core::option::Option::Some(s) => ::core::option::Option::Some(s),
                ::core::option::Option::None => {
                    default = <Self as ::core::default::Default>::default();
                    ::core::option::Option::Some(&default)
                }
            };
        }
    } else {
        TokenStream::new()
    };
    let remote = outer.remote.as_ref().map(|remote| {
        quote! {
            impl ::fmi_export::Via<#remote> for #name {
                fn from_value(value: &#remote) -> Self {
                    #name { #(#idents: ::core::clone::Clone::clone(&value.#idents),)* }
                }
                fn into_value(self) -> #remote {
                    #remote { #(#idents: self.#idents,)* }
                }
            }

            impl ::core::default::Default for #name {
                fn default() -> Self {
                    <Self as ::fmi_export::Via<#remote>>::from_value(
                        &<#remote as ::core::default::Default>::default(),
                    )
                }
            }
        }
    });
    Ok(quote! {
        #[doc = #refs_doc]
        #[derive(
            ::core::clone::Clone,
            ::core::marker::Copy,
            ::core::fmt::Debug,
            ::fmi_export::__private::serde::Serialize,
            ::fmi_export::__private::serde::Deserialize,
        )]
        #[serde(crate = "::fmi_export::__private::serde")]
        #vis struct #refs {
            #(#refs_fields,)*
        }

        const _: () = {
            #(#statics)*

            impl ::fmi_export::Variables for #name {
                type Refs = #refs;

                fn declare(
                    d: &mut ::fmi_export::Declare,
                    _spec: &'static ::fmi_export::Spec,
                    start: ::core::option::Option<&Self>,
                ) -> #refs {
                    #start
                    #refs { #(#idents: #declares,)* }
                }
            }

            impl ::fmi_export::Handles for #refs {
                type Value = #name;

                fn read(
                    &self,
                    v: &::fmi_export::Values,
                ) -> ::core::result::Result<#name, ::fmi_export::VarError> {
                    ::core::result::Result::Ok(#name { #(#idents: #reads,)* })
                }

                fn write(&self, value: &#name, v: &mut ::fmi_export::Values) {
                    #(#writes;)*
                }
            }

            #remote
        };
    })
}

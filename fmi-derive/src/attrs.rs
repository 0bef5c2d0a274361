//! The `#[fmi(...)]` attributes of a struct and of its fields, parsed.

use syn::{Attribute, Expr, Ident, Path, Type};

/// The kind keywords and the `fmi_export::Kind` variant each stands for.
const KINDS: [(&str, &str); 5] = [
    ("parameter", "Parameter"),
    ("calculated_parameter", "CalculatedParameter"),
    ("input", "Input"),
    ("output", "Output"),
    ("local", "Local"),
];

/// Whether variables of the kind (a `fmi_export::Kind` variant name) carry a start value.
pub fn has_start(kind: &str) -> bool {
    matches!(kind, "Parameter" | "Input")
}

/// Attributes of the struct.
#[derive(Default)]
pub struct StructAttrs {
    /// Default kind of the fields.
    pub kind: Option<&'static str>,
    /// The other crate's struct this one mirrors.
    pub remote: Option<Path>,
}

/// Attributes of one field.
#[derive(Default)]
pub struct FieldAttrs {
    pub kind: Option<&'static str>,
    pub name: Option<Expr>,
    pub unit: Option<Expr>,
    pub description: Option<Expr>,
    pub suffixes: Option<Expr>,
    pub names: Option<Expr>,
    pub table: Option<Expr>,
    pub units: Option<Expr>,
    pub descriptions: Option<Expr>,
    pub min: Option<Expr>,
    pub max: Option<Expr>,
    pub depends: Option<Expr>,
    pub tunable: bool,
    pub with: Option<Type>,
    pub choice: bool,
}

fn kind_of(ident: &Ident) -> Option<&'static str> {
    KINDS
        .iter()
        .find(|(word, _)| ident == word)
        .map(|(_, variant)| *variant)
}

fn fmi_attrs(attrs: &[Attribute]) -> impl Iterator<Item = &Attribute> {
    attrs.iter().filter(|a| a.path().is_ident("fmi"))
}

pub fn struct_attrs(attrs: &[Attribute]) -> syn::Result<StructAttrs> {
    let mut out = StructAttrs::default();
    for attr in fmi_attrs(attrs) {
        attr.parse_nested_meta(|meta| {
            if let Some(kind) = meta.path.get_ident().and_then(kind_of) {
                out.kind = Some(kind);
            } else if meta.path.is_ident("remote") {
                out.remote = Some(meta.value()?.parse()?);
            } else {
                return Err(meta.error("expected a kind (parameter, calculated_parameter, input, output, local) or `remote = Type`"));
            }
            Ok(())
        })?;
    }
    Ok(out)
}

pub fn field_attrs(attrs: &[Attribute]) -> syn::Result<FieldAttrs> {
    let mut out = FieldAttrs::default();
    for attr in fmi_attrs(attrs) {
        attr.parse_nested_meta(|meta| {
            let path = &meta.path;
            if let Some(kind) = path.get_ident().and_then(kind_of) {
                out.kind = Some(kind);
                return Ok(());
            }
            if path.is_ident("tunable") {
                out.tunable = true;
                return Ok(());
            }
            if path.is_ident("choice") {
                out.choice = true;
                return Ok(());
            }
            if path.is_ident("with") {
                out.with = Some(meta.value()?.parse()?);
                return Ok(());
            }
            let slot = match path.get_ident().map(Ident::to_string).as_deref() {
                Some("name") => &mut out.name,
                Some("unit") => &mut out.unit,
                Some("description") => &mut out.description,
                Some("suffixes") => &mut out.suffixes,
                Some("names") => &mut out.names,
                Some("table") => &mut out.table,
                Some("units") => &mut out.units,
                Some("descriptions") => &mut out.descriptions,
                Some("min") => &mut out.min,
                Some("max") => &mut out.max,
                Some("depends") => &mut out.depends,
                _ => return Err(meta.error("unknown fmi attribute")),
            };
            *slot = Some(meta.value()?.parse()?);
            Ok(())
        })?;
    }
    Ok(out)
}

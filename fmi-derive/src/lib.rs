//! `#[derive(Variables)]`: each FMU variable declared once, on the field that holds it.
//!
//! In the plant-controller loop every FMU (coarse plant, fine plant, controller) exchanges
//! its inputs, outputs and parameters through FMI variables. This derive turns an FMU's
//! `Params` / `Inputs` / `Outputs` structs into those variables: for a struct `S` it writes a
//! struct `SRefs` of handles beside it and implements `fmi_export::Variables` for `S` and
//! `fmi_export::Handles` for `SRefs` (declaration, reading, writing, range checks). The runtime
//! and the meaning of every attribute are documented in `fmi_export::fields`.
//!
//! Attributes, all inside `#[fmi(...)]`:
//! - on the struct: its fields' kind (`parameter`, `calculated_parameter`, `input`, `output`,
//!   `local`); `remote = Type` on a local mirror of another crate's struct;
//! - on a field: `name`, `unit`, `description` (`{i}`: an element's label), a kind that
//!   overrides the struct's, `tunable`, `min` and `max`, `depends = ["input", ...]`; for
//!   arrays `suffixes`, `names`, `table`, `units`, `descriptions`; `with = Mirror` for a field
//!   of another crate's type; `choice` for an enum chosen by name.

mod attrs;
mod expand;

use proc_macro::TokenStream;
use syn::{parse_macro_input, DeriveInput};

/// Implements `fmi_export::Variables` for a struct with named fields; see the crate docs.
#[proc_macro_derive(Variables, attributes(fmi))]
pub fn derive_variables(input: TokenStream) -> TokenStream {
    let input = parse_macro_input!(input as DeriveInput);
    expand::expand(&input)
        .unwrap_or_else(syn::Error::into_compile_error)
        .into()
}

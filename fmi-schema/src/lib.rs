//! FMI 2.0 and SSP 1.0 as Rust types: the one place the project spells the standards.
//!
//! In the plant-controller loop the FMUs (coarse plant, fine plant, controller) and the master
//! that steps them meet only through these standards. The export layer (`fmi-export`) writes
//! each FMU's modelDescription.xml from [`fmi2::ModelDescription`] and takes its C types from
//! [`fmi2::c`]; the packaging task writes the printer system as [`ssp::SystemStructureDescription`]; the
//! importer reads both back with the same structures. Every document serializes and
//! deserializes with quick-xml ([`xml`]), and third-party tools (fmpy, libcosim) read what it
//! writes.
//!
//! Attributes an importer must validate are [`Attr`]s: kept as text, parsed where the caller
//! can name the element at fault. FMI 3.0 gets its own module beside [`fmi2`] when needed.
//!
//! ```
//! use fmi_schema::fmi2::{Causality, ModelDescription};
//! let md = ModelDescription::from_xml(
//!     r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{1}">
//!          <ModelVariables>
//!            <ScalarVariable name="u" valueReference="0" causality="input"><Real start="1"/></ScalarVariable>
//!          </ModelVariables>
//!        </fmiModelDescription>"#,
//! ).unwrap();
//! let u = &md.model_variables.variables[0];
//! assert_eq!(u.causality.as_ref().unwrap().parse(), Ok(Causality::Input));
//! assert_eq!(u.type_element().unwrap().start(), Some("1"));
//! assert_eq!(ModelDescription::from_xml(&md.to_xml().unwrap()).unwrap(), md);
//! ```

#[macro_use]
mod element;
#[macro_use]
pub mod xml;

mod attr;
pub mod fmi2;
pub mod ssp;

pub use attr::{Attr, AttrError, AttrValue, Indices};
pub use element::OfType;

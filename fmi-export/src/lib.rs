//! The one FMI 2.0 co-simulation export layer of the printer's FMUs.
//!
//! The coarse plant, the fine plant and the controller each implement the small, FMI-free
//! [`Model`] trait and call [`export_fmu!`] once in a `cdylib` crate. Everything FMI-specific
//! lives here: the state machine ([`Instance`], with the allowed-call table in [`rules`]), the
//! value store, the variable table that also writes the model description and the GUID
//! ([`description`], through `fmi-schema`'s serde structures), the check of each FMU's
//! committed copy of that description, which packaging reads ([`committed`]), and the C ABI
//! ([`ffi`], the only `unsafe` code of the FMUs).
//!
//! A model's variables are the fields of plain structs, each declared once, beside its field,
//! by `#[derive(Variables)]` ([`fields`]). A minimal model:
//! ```
//! use fmi_export::{Context, Declare, Handles, Model, ModelError, ModelInfo, Values, Variables};
//!
//! #[derive(Clone, Debug, Default, Variables)]
//! #[fmi(input)]
//! struct Inputs {
//!     #[fmi(unit = "1", description = "input")]
//!     u: f64,
//! }
//!
//! #[derive(Clone, Debug, Default, Variables)]
//! #[fmi(output)]
//! struct Outputs {
//!     #[fmi(unit = "1", description = "output", depends = ["u"])]
//!     y: f64,
//! }
//!
//! #[derive(Clone, Debug, Variables)]
//! #[fmi(parameter)]
//! struct Params {
//!     #[fmi(unit = "1", min = 0.0, max = 10.0, description = "gain")]
//!     k: f64,
//! }
//!
//! impl Default for Params {
//!     fn default() -> Self {
//!         Params { k: 2.0 }
//!     }
//! }
//!
//! #[derive(Clone, serde::Serialize, serde::Deserialize)]
//! struct Gain { u: InputsRefs, y: OutputsRefs, p: ParamsRefs }
//!
//! impl Model for Gain {
//!     const INFO: ModelInfo = ModelInfo {
//!         model_name: "Gain", model_identifier: "Gain", description: "y = k u",
//!         version: "1", default_stop_time: 1.0, default_step: 0.01,
//!     };
//!     fn declare(d: &mut Declare) -> Self {
//!         Gain { u: d.group::<Inputs>(), y: d.group::<Outputs>(), p: d.group::<Params>() }
//!     }
//!     fn initialize(&mut self, _t: f64, _v: &mut Values, _cx: &mut Context) -> Result<(), ModelError> {
//!         Ok(())
//!     }
//!     fn outputs(&mut self, _t: f64, v: &mut Values, _cx: &mut Context) -> Result<(), ModelError> {
//!         let (u, p) = (v.read(&self.u)?, v.read(&self.p)?);
//!         v.write(&self.y, &Outputs { y: p.k * u.u });
//!         Ok(())
//!     }
//!     fn step(&mut self, _t: f64, _h: f64, _v: &mut Values, _cx: &mut Context) -> Result<(), ModelError> {
//!         Ok(())
//!     }
//! }
//!
//! let mut i = fmi_export::Instance::<Gain>::new("g", None, Box::new(fmi_export::MemorySink::default()), false).unwrap();
//! i.enter_initialization_mode();
//! i.exit_initialization_mode();
//! i.set_real(&[0], &[3.0]);
//! let mut y = [0.0];
//! i.get_real(&[1], &mut y);
//! assert_eq!(y[0], 6.0);
//! // The range is the layer's to enforce, naming the variable.
//! assert_eq!(i.set_real(&[2], &[11.0]), fmi_export::Status::Error);
//! ```

// The derive's code names this crate `::fmi_export`, also in this crate's own tests.
extern crate self as fmi_export;

pub mod committed;
mod declare;
pub mod description;
mod export;
pub mod ffi;
pub mod fields;
mod instance;
mod model;
pub mod rules;
pub mod units;
mod values;
mod variable;

pub use declare::{Declare, DeclareError};
pub use fields::{ByName, Choice, Handles, Kind, Spec, VarError, Variables, Via};
pub use fmi_derive::Variables;
pub use instance::{Instance, Snapshot, Status};
pub use model::{
    Context, LogLevel, LogSink, MemorySink, Model, ModelError, ModelInfo, Outcome, Severity,
};
pub use rules::Mode;
pub use values::Values;
pub use variable::{
    BoolRef, Causality, Initial, IntRef, RealRef, Start, StrRef, Table, VarType, Variability,
    Variable,
};

/// What the derive's generated code names; not part of the API.
#[doc(hidden)]
pub mod __private {
    pub use serde;
}

//! The C ABI: the 34 functions of the FMI 2.0 co-simulation headers, generic over the model.
//!
//! This is the only module of the project (besides the orchestrator's dlopen wrapper) with
//! `unsafe` code. Every entry point has the same shape: null check, `catch_unwind`, state check
//! (in [`Instance`]), call, status. A panic becomes a logged `fmi2Fatal`; it never unwinds into
//! the importer. [`crate::export_fmu!`] emits thin `#[no_mangle]` forwarders into these
//! functions, which tests can also call in-process.
#![allow(unsafe_code)]

mod lifecycle;
mod logger;
mod state;
mod status;
mod values;
pub use lifecycle::*;
pub use state::*;
pub use status::*;
pub use values::*;

/// The C type names the entry points of [`crate::export_fmu!`] use.
pub mod types {
    pub use super::{
        CallbackFunctions, Component, FmiBoolean, FmiStatus, FmuState, ValueReference,
    };
    pub use std::ffi::{c_char, c_int};
}

use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

pub use fmi_schema::fmi2::c::{
    CallbackFunctions, Component, FmiBoolean, FmiStatus, FmuState, Logger, ValueReference,
};

use crate::instance::{Instance, Snapshot, Status};
use crate::model::Model;

pub(crate) const MAGIC: u64 = 0x464d_4932_5253_4655; // "FMI2RSFU"
pub(crate) const STATE_MAGIC: u64 = 0x464d_4932_5354_4154; // "FMI2STAT"

pub(crate) fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

/// The heap object behind an `fmi2Component`.
#[repr(C)]
pub(crate) struct Comp<M: Model> {
    magic: u64,
    pub(crate) instance: Instance<M>,
    pub(crate) strings: Vec<CString>,
}

/// The heap object behind an `fmi2FMUstate`.
#[repr(C)]
pub(crate) struct StateBox<M> {
    pub(crate) magic: u64,
    pub(crate) snapshot: Snapshot<M>,
}

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown".to_string()
    }
}

/// Runs `body` on the instance behind `c`, turning a panic into a logged fmi2Fatal.
///
/// # Safety
/// `c` must be null or a component returned by [`instantiate`] for the same `M`, not freed.
pub(crate) unsafe fn with<M: Model>(
    c: Component,
    f: &str,
    body: impl FnOnce(&mut Comp<M>) -> Status,
) -> FmiStatus {
    if c.is_null() {
        return Status::Error as FmiStatus;
    }
    // SAFETY: per this function's contract, c points to a live Comp<M>; the magic number
    // catches the common misuse of passing another FMU's or a freed component.
    let comp = unsafe { &mut *(c as *mut Comp<M>) };
    if comp.magic != MAGIC {
        return Status::Error as FmiStatus;
    }
    match catch_unwind(AssertUnwindSafe(|| body(&mut *comp))) {
        Ok(s) => s as FmiStatus,
        Err(p) => comp.instance.panicked(f, &panic_text(&*p)) as FmiStatus,
    }
}

/// An array argument of the C API: a pointer that the importer passes with a length, read
/// (`*const T`) or written (`*mut T`).
pub(crate) trait CArray<'a> {
    /// The Rust view of the array.
    type Slice;

    /// The view of `n` elements; `None` if the pointer is null but `n` is not 0.
    ///
    /// # Safety
    /// The pointer, when not null, points to `n` valid elements (writable for `*mut T`).
    unsafe fn view(self, n: usize) -> Option<Self::Slice>;
}

impl<'a, T: 'a> CArray<'a> for *const T {
    type Slice = &'a [T];

    unsafe fn view(self, n: usize) -> Option<&'a [T]> {
        match (n, self.is_null()) {
            (0, _) => Some(&[]),
            (_, true) => None,
            // SAFETY: the importer passes n valid elements (FMI calling convention).
            (_, false) => Some(unsafe { std::slice::from_raw_parts(self, n) }),
        }
    }
}

impl<'a, T: 'a> CArray<'a> for *mut T {
    type Slice = &'a mut [T];

    unsafe fn view(self, n: usize) -> Option<&'a mut [T]> {
        match (n, self.is_null()) {
            (0, _) => Some(&mut []),
            (_, true) => None,
            // SAFETY: the importer passes n valid, writable elements.
            (_, false) => Some(unsafe { std::slice::from_raw_parts_mut(self, n) }),
        }
    }
}

/// The slice behind array argument `what` of function `f`; `None` (logged) if it is null but
/// not empty.
///
/// # Safety
/// As [`CArray::view`].
pub(crate) unsafe fn slice<'a, P: CArray<'a>>(
    inst: &mut Instance<impl Model>,
    f: &str,
    what: &str,
    p: P,
    n: usize,
) -> Option<P::Slice> {
    // SAFETY: per this function's contract.
    let view = unsafe { p.view(n) };
    if view.is_none() {
        inst.error(&format!("{f}: argument {what} is a null pointer"));
    }
    view
}

/// # Safety
/// `p` must be null or a NUL-terminated string.
pub(crate) unsafe fn str_arg<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        return None;
    }
    // SAFETY: per the contract, p is NUL-terminated.
    unsafe { CStr::from_ptr(p) }.to_str().ok()
}

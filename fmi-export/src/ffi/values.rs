//! `fmi2Get*` / `fmi2Set*` for the four FMI types.
//!
//! All eight have one shape, kept in [`access`]: the arrays are checked for null before the
//! instance sees them, so a type's function only says what to do with them.
#![allow(unsafe_code)]

use std::ffi::{c_char, CString};

use super::ValueReference;
use super::{c_string, slice, str_arg, with, CArray, Comp, Component, FmiBoolean, FmiStatus};
use crate::instance::Status;
use crate::model::Model;

/// `fmi2Get<T>` or `fmi2Set<T>` named `f`: `body` fills (`*mut T`) or applies (`*const T`)
/// `value` for the references in `vr`.
///
/// # Safety
/// `c` per the FMI contract; `vr` and `value` point to `n` elements.
unsafe fn access<'a, M: Model, P: CArray<'a>>(
    c: Component,
    f: &str,
    (vr, n, value): (*const ValueReference, usize, P),
    body: impl FnOnce(&mut Comp<M>, &'a [ValueReference], P::Slice) -> Status,
) -> FmiStatus {
    // SAFETY: pointers per the FMI contract, checked for null in `slice`.
    unsafe {
        with::<M>(c, f, |comp| {
            let i = &mut comp.instance;
            match (slice(i, f, "vr", vr, n), slice(i, f, "value", value, n)) {
                (Some(vr), Some(v)) => body(comp, vr, v),
                _ => Status::Error,
            }
        })
    }
}

/// The `fmi2Get*` / `fmi2Set*` of the numeric types: each is [`access`] with the instance's
/// method of that type.
macro_rules! numeric {
    ($($(#[$doc:meta])* $name:ident = ($f:literal, $value:ty, $method:ident);)*) => {
        $(
            $(#[$doc])*
            ///
            /// # Safety
            /// FMI 2.0 arguments: `vr` and `value` point to `n` elements.
            pub unsafe extern "C" fn $name<M: Model>(
                c: Component,
                vr: *const ValueReference,
                n: usize,
                value: $value,
            ) -> FmiStatus {
                // SAFETY: as this function's contract.
                unsafe {
                    access::<M, _>(c, $f, (vr, n, value), |c, vr, v| c.instance.$method(vr, v))
                }
            }
        )*
    };
}

numeric! {
    /// `fmi2GetReal`.
    get_real = ("fmi2GetReal", *mut f64, get_real);
    /// `fmi2GetInteger`.
    get_integer = ("fmi2GetInteger", *mut i32, get_integer);
    /// `fmi2GetBoolean`.
    get_boolean = ("fmi2GetBoolean", *mut FmiBoolean, get_boolean);
    /// `fmi2SetReal`.
    set_real = ("fmi2SetReal", *const f64, set_real);
    /// `fmi2SetInteger`.
    set_integer = ("fmi2SetInteger", *const i32, set_integer);
    /// `fmi2SetBoolean`.
    set_boolean = ("fmi2SetBoolean", *const FmiBoolean, set_boolean);
}

/// `fmi2GetString`: the strings stay valid until the next call on this instance.
///
/// # Safety
/// FMI 2.0 arguments: `vr` and `value` point to `n` elements.
pub unsafe extern "C" fn get_string<M: Model>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut *const c_char,
) -> FmiStatus {
    // SAFETY: as this function's contract.
    unsafe {
        access::<M, _>(c, "fmi2GetString", (vr, n, value), |comp, vr, out| {
            let strings: Vec<CString> = match comp.instance.get_string(vr) {
                Ok(s) => s.into_iter().map(c_string).collect(),
                Err(s) => return s,
            };
            comp.strings = strings;
            for (o, s) in out.iter_mut().zip(&comp.strings) {
                *o = s.as_ptr();
            }
            Status::Ok
        })
    }
}

/// `fmi2SetString`.
///
/// # Safety
/// FMI 2.0 arguments: `vr` and `value` point to `n` elements; every string is NUL-terminated.
pub unsafe extern "C" fn set_string<M: Model>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *const *const c_char,
) -> FmiStatus {
    // SAFETY: as this function's contract; each string pointer is checked for null in str_arg.
    unsafe {
        access::<M, _>(c, "fmi2SetString", (vr, n, value), |comp, vr, v| {
            let strs: Option<Vec<&str>> = v.iter().map(|p| str_arg(*p)).collect();
            match strs {
                Some(s) => comp.instance.set_string(vr, &s),
                None => comp
                    .instance
                    .error("fmi2SetString: a value is null or not UTF-8"),
            }
        })
    }
}

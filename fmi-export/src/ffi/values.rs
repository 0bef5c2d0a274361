//! `fmi2Get*` / `fmi2Set*` for the four FMI types.
//!
//! All eight have one shape, kept in [`get`] and [`set`]: the arrays are checked for null
//! before the instance sees them, so a type's function only says what to do with them.
#![allow(unsafe_code)]

use std::ffi::{c_char, CString};

use super::ValueReference;
use super::{c_string, slice, slice_mut, str_arg, with, Comp, Component, FmiBoolean, FmiStatus};
use crate::instance::Status;
use crate::model::Model;

/// `fmi2Get<T>` named `f`: `body` fills `value` for the references in `vr`.
///
/// # Safety
/// `c` per the FMI contract; `vr` and `value` point to `n` elements.
unsafe fn get<M: Model, T>(
    c: Component,
    f: &str,
    (vr, n, value): (*const ValueReference, usize, *mut T),
    body: impl FnOnce(&mut Comp<M>, &[ValueReference], &mut [T]) -> Status,
) -> FmiStatus {
    // SAFETY: pointers per the FMI contract, checked for null in `slice`.
    unsafe {
        with::<M>(c, f, |comp| {
            let i = &mut comp.instance;
            match (slice(i, f, "vr", vr, n), slice_mut(i, f, "value", value, n)) {
                (Some(vr), Some(out)) => body(comp, vr, out),
                _ => Status::Error,
            }
        })
    }
}

/// `fmi2Set<T>` named `f`: `body` applies `value` to the references in `vr`.
///
/// # Safety
/// As [`get`], `value` for reading.
unsafe fn set<M: Model, T>(
    c: Component,
    f: &str,
    (vr, n, value): (*const ValueReference, usize, *const T),
    body: impl FnOnce(&mut Comp<M>, &[ValueReference], &[T]) -> Status,
) -> FmiStatus {
    // SAFETY: as in get.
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

/// The `fmi2Get*` / `fmi2Set*` of the numeric types: each is [`get`] or [`set`] with the
/// instance's method of that type.
macro_rules! numeric {
    ($($(#[$doc:meta])* $name:ident = $shape:ident($f:literal, $value:ty, $method:ident);)*) => {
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
                    $shape::<M, _>(c, $f, (vr, n, value), |c, vr, v| c.instance.$method(vr, v))
                }
            }
        )*
    };
}

numeric! {
    /// `fmi2GetReal`.
    get_real = get("fmi2GetReal", *mut f64, get_real);
    /// `fmi2GetInteger`.
    get_integer = get("fmi2GetInteger", *mut i32, get_integer);
    /// `fmi2GetBoolean`.
    get_boolean = get("fmi2GetBoolean", *mut FmiBoolean, get_boolean);
    /// `fmi2SetReal`.
    set_real = set("fmi2SetReal", *const f64, set_real);
    /// `fmi2SetInteger`.
    set_integer = set("fmi2SetInteger", *const i32, set_integer);
    /// `fmi2SetBoolean`.
    set_boolean = set("fmi2SetBoolean", *const FmiBoolean, set_boolean);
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
        get::<M, _>(c, "fmi2GetString", (vr, n, value), |comp, vr, out| {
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
        set::<M, _>(c, "fmi2SetString", (vr, n, value), |comp, vr, v| {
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

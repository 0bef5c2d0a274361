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

/// `fmi2GetReal`.
///
/// # Safety
/// FMI 2.0 arguments: `vr` and `value` point to `n` elements.
pub unsafe extern "C" fn get_real<M: Model>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut f64,
) -> FmiStatus {
    // SAFETY: as this function's contract.
    unsafe {
        get::<M, _>(c, "fmi2GetReal", (vr, n, value), |c, vr, out| {
            c.instance.get_real(vr, out)
        })
    }
}

/// `fmi2GetInteger`.
///
/// # Safety
/// As [`get_real`].
pub unsafe extern "C" fn get_integer<M: Model>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut i32,
) -> FmiStatus {
    // SAFETY: as in get_real.
    unsafe {
        get::<M, _>(c, "fmi2GetInteger", (vr, n, value), |c, vr, out| {
            c.instance.get_integer(vr, out)
        })
    }
}

/// `fmi2GetBoolean`.
///
/// # Safety
/// As [`get_real`].
pub unsafe extern "C" fn get_boolean<M: Model>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut FmiBoolean,
) -> FmiStatus {
    // SAFETY: as in get_real.
    unsafe {
        get::<M, _>(c, "fmi2GetBoolean", (vr, n, value), |c, vr, out| {
            c.instance.get_boolean(vr, out)
        })
    }
}

/// `fmi2GetString`: the strings stay valid until the next call on this instance.
///
/// # Safety
/// As [`get_real`].
pub unsafe extern "C" fn get_string<M: Model>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut *const c_char,
) -> FmiStatus {
    // SAFETY: as in get_real.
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

/// `fmi2SetReal`.
///
/// # Safety
/// As [`get_real`].
pub unsafe extern "C" fn set_real<M: Model>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *const f64,
) -> FmiStatus {
    // SAFETY: as in get_real.
    unsafe {
        set::<M, _>(c, "fmi2SetReal", (vr, n, value), |c, vr, v| {
            c.instance.set_real(vr, v)
        })
    }
}

/// `fmi2SetInteger`.
///
/// # Safety
/// As [`get_real`].
pub unsafe extern "C" fn set_integer<M: Model>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *const i32,
) -> FmiStatus {
    // SAFETY: as in get_real.
    unsafe {
        set::<M, _>(c, "fmi2SetInteger", (vr, n, value), |c, vr, v| {
            c.instance.set_integer(vr, v)
        })
    }
}

/// `fmi2SetBoolean`.
///
/// # Safety
/// As [`get_real`].
pub unsafe extern "C" fn set_boolean<M: Model>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *const FmiBoolean,
) -> FmiStatus {
    // SAFETY: as in get_real.
    unsafe {
        set::<M, _>(c, "fmi2SetBoolean", (vr, n, value), |c, vr, v| {
            c.instance.set_boolean(vr, v)
        })
    }
}

/// `fmi2SetString`.
///
/// # Safety
/// As [`get_real`]; every string is NUL-terminated.
pub unsafe extern "C" fn set_string<M: Model>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *const *const c_char,
) -> FmiStatus {
    // SAFETY: as in get_real; each string pointer is checked for null in str_arg.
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

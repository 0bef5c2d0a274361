//! The status queries, and the optional functions this layer refuses: each refusal is a logged
//! `fmi2Error` saying which capability flag of the model description rules the call out.
#![allow(unsafe_code)]

use std::ffi::{c_char, c_int};

use super::{with, Component, FmiBoolean, FmiStatus, ValueReference};
use crate::instance::{Instance, Status};
use crate::model::Model;

/// Logs that optional function `f` is not supported (`fmi2Error`), after the state check.
///
/// # Safety
/// `c` per the FMI contract.
unsafe fn unsupported<M: Model>(c: Component, f: &str, why: &str) -> FmiStatus {
    // SAFETY: per the FMI contract.
    unsafe {
        with::<M>(c, f, |comp| {
            if comp.instance.allowed(f) {
                comp.instance.error(&format!("{f}: not supported: {why}"));
            }
            Status::Error
        })
    }
}

/// The refused functions: their C signatures and why each is refused.
macro_rules! refused {
    ($($(#[$doc:meta])* fn $name:ident($($arg:ident: $t:ty),*) = $f:literal, $why:literal;)*) => {
        $(
            $(#[$doc])*
            ///
            /// # Safety
            /// `c` per the FMI contract; no other argument is read.
            pub unsafe extern "C" fn $name<M: Model>(c: Component, $($arg: $t),*) -> FmiStatus {
                // SAFETY: per the FMI contract.
                unsafe { unsupported::<M>(c, $f, $why) }
            }
        )*
    };
}

refused! {
    /// `fmi2GetDirectionalDerivative`: not provided (`providesDirectionalDerivative="false"`).
    fn get_directional_derivative(
        _unknown: *const ValueReference,
        _n_unknown: usize,
        _known: *const ValueReference,
        _n_known: usize,
        _dv_known: *const f64,
        _dv_unknown: *mut f64
    ) = "fmi2GetDirectionalDerivative", "providesDirectionalDerivative is false";
    /// `fmi2SetRealInputDerivatives`: inputs are held constant over a step.
    fn set_real_input_derivatives(
        _vr: *const ValueReference,
        _n: usize,
        _order: *const c_int,
        _value: *const f64
    ) = "fmi2SetRealInputDerivatives", "canInterpolateInputs is false";
    /// `fmi2GetRealOutputDerivatives`: not provided (`maxOutputDerivativeOrder="0"`).
    fn get_real_output_derivatives(
        _vr: *const ValueReference,
        _n: usize,
        _order: *const c_int,
        _value: *mut f64
    ) = "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder is 0";
    /// `fmi2CancelStep`: steps are synchronous, so there is never one to cancel.
    fn cancel_step()
        = "fmi2CancelStep", "fmi2DoStep never returns fmi2Pending";
    /// `fmi2GetStatus`: only meaningful after fmi2Pending, which this layer never returns.
    fn get_status(_k: c_int, _v: *mut c_int)
        = "fmi2GetStatus", "fmi2DoStep never returns fmi2Pending";
    /// `fmi2GetIntegerStatus`: FMI 2.0 defines no integer status kind.
    fn get_integer_status(_k: c_int, _v: *mut c_int)
        = "fmi2GetIntegerStatus", "no integer status is defined";
    /// `fmi2GetStringStatus`: only fmi2PendingStatus exists, and steps never pend.
    fn get_string_status(_k: c_int, _v: *mut *const c_char)
        = "fmi2GetStringStatus", "fmi2DoStep never returns fmi2Pending";
}

const LAST_SUCCESSFUL_TIME: c_int = 2;
const TERMINATED: c_int = 3;

/// A status query `f` that answers only `kind == known`, with `answer`.
///
/// # Safety
/// `c` per the FMI contract; `value` is null or writable.
unsafe fn status<M: Model, T>(
    c: Component,
    f: &str,
    (kind, known): (c_int, c_int),
    value: *mut T,
    answer: impl FnOnce(&Instance<M>) -> T,
) -> FmiStatus {
    // SAFETY: per this function's contract; `value` is checked for null.
    unsafe {
        with::<M>(c, f, |comp| {
            let i = &mut comp.instance;
            if !i.allowed(f) {
                return Status::Error;
            }
            if kind != known || value.is_null() {
                return i.error(&format!(
                    "{f}: status kind {kind} or its pointer is invalid"
                ));
            }
            *value = answer(i);
            Status::Ok
        })
    }
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` is the current communication point.
///
/// # Safety
/// `value` is writable.
pub unsafe extern "C" fn get_real_status<M: Model>(
    c: Component,
    kind: c_int,
    value: *mut f64,
) -> FmiStatus {
    let known = (kind, LAST_SUCCESSFUL_TIME);
    // SAFETY: per the FMI contract.
    unsafe { status::<M, _>(c, "fmi2GetRealStatus", known, value, Instance::time) }
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` is always false (the model never ends a run).
///
/// # Safety
/// `value` is writable.
pub unsafe extern "C" fn get_boolean_status<M: Model>(
    c: Component,
    kind: c_int,
    value: *mut FmiBoolean,
) -> FmiStatus {
    let known = (kind, TERMINATED);
    // SAFETY: per the FMI contract.
    unsafe { status::<M, _>(c, "fmi2GetBooleanStatus", known, value, |_| 0) }
}

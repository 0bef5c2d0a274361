//! The C types of the FMI 2.0 headers (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`), for an
//! exporter's entry points and an importer's calls alike.
//!
//! Only types live here: the calls themselves, and the `unsafe` they need, stay in the export
//! layer's and the importer's FFI modules.

use std::ffi::{c_char, c_int, c_uint, c_void};

/// `fmi2Component`: the instance handle `fmi2Instantiate` returns.
pub type Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the importer's pointer, passed back to its logger.
pub type ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: a saved FMU state.
pub type FmuState = *mut c_void;
/// `fmi2ValueReference`.
pub type ValueReference = c_uint;
/// `fmi2Status` as the C functions return it (see [`super::Status`] for the values).
pub type FmiStatus = c_int;
/// `fmi2Boolean`: [`FMI_TRUE`] or [`FMI_FALSE`].
pub type FmiBoolean = c_int;
/// `fmi2Integer`.
pub type FmiInteger = c_int;
/// `fmi2Real`.
pub type FmiReal = f64;
/// `fmi2String`: a NUL-terminated text.
pub type FmiString = *const c_char;

/// `fmi2True`.
pub const FMI_TRUE: FmiBoolean = 1;
/// `fmi2False`.
pub const FMI_FALSE: FmiBoolean = 0;

/// `fmi2CallbackLogger`: environment, instance name, status, category, printf-style message.
pub type Logger =
    unsafe extern "C" fn(ComponentEnvironment, FmiString, FmiStatus, FmiString, FmiString, ...);
/// `fmi2CallbackAllocateMemory`: calloc-like (count, size).
pub type AllocateMemory = unsafe extern "C" fn(usize, usize) -> *mut c_void;
/// `fmi2CallbackFreeMemory`.
pub type FreeMemory = unsafe extern "C" fn(*mut c_void);
/// `fmi2StepFinished`: the end of an asynchronous step.
pub type StepFinished = unsafe extern "C" fn(ComponentEnvironment, FmiStatus);

/// `fmi2CallbackFunctions`, which the importer passes to `fmi2Instantiate`.
///
/// Every function is an `Option` (a nullable pointer of the same layout): the standard
/// requires the logger and the memory functions, yet a robust FMU checks for null.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct CallbackFunctions {
    /// The logger.
    pub logger: Option<Logger>,
    /// calloc-like allocation.
    pub allocate_memory: Option<AllocateMemory>,
    /// Frees what `allocate_memory` returned.
    pub free_memory: Option<FreeMemory>,
    /// Called when an asynchronous step ends (null: the importer does not run them).
    pub step_finished: Option<StepFinished>,
    /// Passed back to `logger` and `step_finished`.
    pub component_environment: ComponentEnvironment,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_callback_struct_has_the_c_layout() {
        let p = std::mem::size_of::<*const c_void>();
        assert_eq!(std::mem::size_of::<CallbackFunctions>(), 5 * p);
        assert_eq!(std::mem::align_of::<CallbackFunctions>(), p);
    }
}

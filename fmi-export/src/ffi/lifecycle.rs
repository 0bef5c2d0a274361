//! Instantiation, the state transitions and the step: the entry points that move an
//! instance through the FMI 2.0 state machine.
#![allow(unsafe_code)]

use std::ffi::{c_char, c_int};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

use super::logger::CallbackSink;
use super::{c_string, slice, str_arg, with};
use super::{CallbackFunctions, Comp, Component, FmiBoolean, FmiStatus, MAGIC};
use crate::description::guid;
use crate::instance::{Instance, Status};
use crate::model::{LogLevel, LogSink, Model};

/// Decodes `file:` URIs (`file:///a/b`, `file:/a/b`, `file://localhost/a/b`) with %XX escapes.
pub fn resource_path(uri: &str) -> Option<PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let rest = rest
        .strip_prefix("//localhost")
        .or_else(|| rest.strip_prefix("//"))
        .unwrap_or(rest);
    if !rest.starts_with('/') {
        return None;
    }
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            let hex = std::str::from_utf8(&bytes[i + 1..i + 3]).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    Some(PathBuf::from(String::from_utf8(out).ok()?))
}

/// `fmi2GetTypesPlatform`.
pub extern "C" fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`.
pub extern "C" fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`: NULL (after logging why) for a wrong type, GUID or resource location.
///
/// # Safety
/// Arguments as the FMI 2.0 standard defines them.
pub unsafe extern "C" fn instantiate<M: Model>(
    instance_name: *const c_char,
    fmu_type: c_int,
    guid_arg: *const c_char,
    resources: *const c_char,
    functions: *const CallbackFunctions,
    _visible: FmiBoolean,
    logging_on: FmiBoolean,
) -> Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: checked non-null; the importer passes a valid struct, copied here.
    let cb = unsafe { &*functions };
    // SAFETY: the FMI contract: strings are null or NUL-terminated.
    let name = unsafe { str_arg(instance_name) }.unwrap_or("");
    let mut sink = CallbackSink {
        logger: cb.logger,
        env: cb.component_environment,
        name: c_string(name),
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        let fail = |sink: &mut CallbackSink, msg: String| {
            sink.log(
                LogLevel::Error,
                "logStatusError",
                &format!("fmi2Instantiate: {msg}"),
            );
            None
        };
        if name.is_empty() {
            return fail(&mut sink, "the instance name is missing".into());
        }
        if fmu_type != 1 {
            let msg = format!("fmuType {fmu_type}: this FMU supports co-simulation (1) only");
            return fail(&mut sink, msg);
        }
        let expected = match crate::description::table_of::<M>().and_then(|t| guid(&M::INFO, &t)) {
            Ok(g) => g,
            Err(e) => return fail(&mut sink, e.to_string()),
        };
        // SAFETY: as above.
        let given = unsafe { str_arg(guid_arg) }.unwrap_or("");
        if given != expected {
            let msg = format!("GUID `{given}` does not match this binary's `{expected}`");
            return fail(&mut sink, msg);
        }
        // SAFETY: as above.
        let uri = unsafe { str_arg(resources) }.unwrap_or("");
        let path = match resource_path(uri) {
            Some(p) if p.is_dir() => p,
            _ => {
                let msg = format!("resource location `{uri}` is not a file URI of a folder");
                return fail(&mut sink, msg);
            }
        };
        let instance = Instance::<M>::new(name, Some(path), Box::new(sink), logging_on != 0)?;
        Some(Box::new(Comp {
            magic: MAGIC,
            instance,
            strings: Vec::new(),
        }))
    }));
    match result {
        Ok(Some(b)) => Box::into_raw(b) as Component,
        _ => std::ptr::null_mut(),
    }
}

/// `fmi2FreeInstance`.
///
/// # Safety
/// `c` is null or a live component of model `M`; it must not be used afterwards.
pub unsafe extern "C" fn free_instance<M: Model>(c: Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: per the contract, c is a live Comp<M> created by Box::into_raw in instantiate.
    let comp = unsafe { &mut *(c as *mut Comp<M>) };
    if comp.magic != MAGIC {
        return;
    }
    comp.magic = 0;
    // SAFETY: as above; ownership returns to Rust exactly once.
    let b = unsafe { Box::from_raw(c as *mut Comp<M>) };
    let _ = catch_unwind(AssertUnwindSafe(move || drop(b)));
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// FMI 2.0 arguments.
pub unsafe extern "C" fn set_debug_logging<M: Model>(
    c: Component,
    logging_on: FmiBoolean,
    n: usize,
    categories: *const *const c_char,
) -> FmiStatus {
    let f = "fmi2SetDebugLogging";
    // SAFETY: c per the FMI contract.
    unsafe {
        with::<M>(c, f, |comp| {
            let Some(cats) = slice(&mut comp.instance, f, "categories", categories, n) else {
                return Status::Error;
            };
            let names: Option<Vec<&str>> = cats.iter().map(|p| str_arg(*p)).collect();
            match names {
                Some(names) => comp.instance.set_debug_logging(logging_on != 0, &names),
                None => comp
                    .instance
                    .error("fmi2SetDebugLogging: a category is not a string"),
            }
        })
    }
}

/// `fmi2SetupExperiment`.
///
/// # Safety
/// FMI 2.0 arguments.
pub unsafe extern "C" fn setup_experiment<M: Model>(
    c: Component,
    _tolerance_defined: FmiBoolean,
    _tolerance: f64,
    start_time: f64,
    _stop_time_defined: FmiBoolean,
    _stop_time: f64,
) -> FmiStatus {
    // SAFETY: c per the FMI contract.
    unsafe {
        with::<M>(c, "fmi2SetupExperiment", |comp| {
            comp.instance.setup_experiment(start_time)
        })
    }
}

macro_rules! simple {
    ($(#[$d:meta])* $name:ident, $f:literal, $method:ident) => {
        $(#[$d])*
        ///
        /// # Safety
        /// `c` per the FMI 2.0 contract.
        pub unsafe extern "C" fn $name<M: Model>(c: Component) -> FmiStatus {
            // SAFETY: c per the FMI contract.
            unsafe { with::<M>(c, $f, |comp| comp.instance.$method()) }
        }
    };
}

simple!(
    /// `fmi2EnterInitializationMode`.
    enter_initialization_mode,
    "fmi2EnterInitializationMode",
    enter_initialization_mode
);
simple!(
    /// `fmi2ExitInitializationMode`.
    exit_initialization_mode,
    "fmi2ExitInitializationMode",
    exit_initialization_mode
);
simple!(
    /// `fmi2Terminate`.
    terminate,
    "fmi2Terminate",
    terminate
);
simple!(
    /// `fmi2Reset`.
    reset,
    "fmi2Reset",
    reset
);

/// `fmi2DoStep`.
///
/// # Safety
/// `c` per the FMI 2.0 contract.
pub unsafe extern "C" fn do_step<M: Model>(
    c: Component,
    t: f64,
    h: f64,
    _no_set_state_prior: FmiBoolean,
) -> FmiStatus {
    // SAFETY: c per the FMI contract.
    unsafe { with::<M>(c, "fmi2DoStep", |comp| comp.instance.do_step(t, h)) }
}

//! The FMU state functions: get, set and free a state, and its serialized form.
#![allow(unsafe_code)]

use std::ffi::c_char;

use super::STATE_MAGIC;
use super::{slice, with, Component, FmiStatus, FmuState, StateBox};
use crate::instance::{Instance, Snapshot, Status};
use crate::model::Model;

/// # Safety
/// `s` is null or a state made by this module for model `M`.
unsafe fn state_ref<'a, M: Model>(s: FmuState) -> Option<&'a StateBox<M>> {
    if s.is_null() {
        return None;
    }
    // SAFETY: per the contract s points to a StateBox<M>; the magic catches foreign pointers.
    let b = unsafe { &*(s as *const StateBox<M>) };
    (b.magic == STATE_MAGIC).then_some(b)
}

/// Stores `snapshot` in `*state`: over the state there if it is one of this FMU's, else in a
/// new one.
///
/// # Safety
/// `state` is writable; `*state` is null or a state made by this module for model `M`.
unsafe fn put<M: Model>(state: *mut FmuState, snapshot: Snapshot<M>) {
    // SAFETY: per this function's contract.
    unsafe {
        if state_ref::<M>(*state).is_some() {
            (*(*state as *mut StateBox<M>)).snapshot = snapshot;
        } else {
            let b = Box::new(StateBox {
                magic: STATE_MAGIC,
                snapshot,
            });
            *state = Box::into_raw(b) as FmuState;
        }
    }
}

/// `fmi2GetFMUstate`: a new state, or the given one overwritten.
///
/// # Safety
/// `state` points to null or to a state of this FMU.
pub unsafe extern "C" fn get_fmu_state<M: Model>(c: Component, state: *mut FmuState) -> FmiStatus {
    let f = "fmi2GetFMUstate";
    // SAFETY: c and state per the FMI contract.
    unsafe {
        with::<M>(c, f, |comp| {
            if state.is_null() {
                return comp
                    .instance
                    .error("fmi2GetFMUstate: argument FMUstate is null");
            }
            let snapshot = match comp.instance.snapshot() {
                Ok(s) => s,
                Err(s) => return s,
            };
            if !(*state).is_null() && state_ref::<M>(*state).is_none() {
                return comp
                    .instance
                    .error("fmi2GetFMUstate: not a state of this FMU");
            }
            put(state, snapshot);
            Status::Ok
        })
    }
}

/// `fmi2SetFMUstate`.
///
/// # Safety
/// `state` is a state of this FMU.
pub unsafe extern "C" fn set_fmu_state<M: Model>(c: Component, state: FmuState) -> FmiStatus {
    // SAFETY: per the FMI contract.
    unsafe {
        with::<M>(c, "fmi2SetFMUstate", |comp| match state_ref::<M>(state) {
            Some(b) => comp.instance.restore(&b.snapshot),
            None => comp
                .instance
                .error("fmi2SetFMUstate: not a state of this FMU"),
        })
    }
}

/// `fmi2FreeFMUstate`.
///
/// # Safety
/// `state` points to a state of this FMU or to null.
pub unsafe extern "C" fn free_fmu_state<M: Model>(c: Component, state: *mut FmuState) -> FmiStatus {
    // SAFETY: per the FMI contract.
    unsafe {
        with::<M>(c, "fmi2FreeFMUstate", |comp| {
            if !comp.instance.allowed("fmi2FreeFMUstate") {
                return Status::Error;
            }
            if state.is_null() || (*state).is_null() {
                return Status::Ok;
            }
            if state_ref::<M>(*state).is_none() {
                return comp
                    .instance
                    .error("fmi2FreeFMUstate: not a state of this FMU");
            }
            let mut b = Box::from_raw(*state as *mut StateBox<M>);
            b.magic = 0;
            drop(b);
            *state = std::ptr::null_mut();
            Status::Ok
        })
    }
}

/// The serialized bytes of `state` for function `f`, after the state check; `why` is logged
/// when `state` is `None`.
fn serialized<M: Model>(
    i: &mut Instance<M>,
    f: &str,
    state: Option<&StateBox<M>>,
    why: &str,
) -> Result<Vec<u8>, Status> {
    if !i.allowed(f) {
        return Err(Status::Error);
    }
    match state {
        Some(b) => i.serialize(&b.snapshot),
        None => Err(i.error(&format!("{f}: {why}"))),
    }
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `state` is a state of this FMU; `size` is writable.
pub unsafe extern "C" fn serialized_fmu_state_size<M: Model>(
    c: Component,
    state: FmuState,
    size: *mut usize,
) -> FmiStatus {
    let f = "fmi2SerializedFMUstateSize";
    // SAFETY: per the FMI contract.
    unsafe {
        with::<M>(c, f, |comp| {
            let b = state_ref::<M>(state).filter(|_| !size.is_null());
            match serialized(&mut comp.instance, f, b, "invalid state or size pointer") {
                Ok(bytes) => {
                    *size = bytes.len();
                    Status::Ok
                }
                Err(s) => s,
            }
        })
    }
}

/// `fmi2SerializeFMUstate`.
///
/// # Safety
/// `bytes` points to `size` writable bytes.
pub unsafe extern "C" fn serialize_fmu_state<M: Model>(
    c: Component,
    state: FmuState,
    bytes: *mut c_char,
    size: usize,
) -> FmiStatus {
    let f = "fmi2SerializeFMUstate";
    // SAFETY: per the FMI contract.
    unsafe {
        with::<M>(c, f, |comp| {
            let i = &mut comp.instance;
            let data = match serialized(i, f, state_ref::<M>(state), "not a state of this FMU") {
                Ok(d) => d,
                Err(s) => return s,
            };
            if data.len() != size {
                let msg = format!(
                    "{f}: buffer of {size} bytes, the state needs {}",
                    data.len()
                );
                return i.error(&msg);
            }
            let Some(out) = slice(i, f, "serializedState", bytes as *mut u8, size) else {
                return Status::Error;
            };
            out.copy_from_slice(&data);
            Status::Ok
        })
    }
}

/// `fmi2DeSerializeFMUstate`.
///
/// # Safety
/// `bytes` points to `size` readable bytes; `state` is writable.
pub unsafe extern "C" fn deserialize_fmu_state<M: Model>(
    c: Component,
    bytes: *const c_char,
    size: usize,
    state: *mut FmuState,
) -> FmiStatus {
    let f = "fmi2DeSerializeFMUstate";
    // SAFETY: per the FMI contract.
    unsafe {
        with::<M>(c, f, |comp| {
            let i = &mut comp.instance;
            let Some(data) = slice(i, f, "serializedState", bytes as *const u8, size) else {
                return Status::Error;
            };
            if state.is_null() {
                return i.error("fmi2DeSerializeFMUstate: argument FMUstate is null");
            }
            let snapshot = match i.deserialize(data) {
                Ok(s) => s,
                Err(s) => return s,
            };
            put(state, snapshot);
            Status::Ok
        })
    }
}

//! [`FmuInstance`]: one fmi2Component behind the safe [`Slave`] trait.

use std::ffi::{c_void, CString};
use std::ptr::NonNull;
use std::rc::Rc;

use fmi_schema::fmi2::c::{FmiBoolean, FmiStatus, FmiString, FmuState, FMI_FALSE};
use fmi_schema::fmi2::Status as FmiStatusCode;

use super::callbacks::Callbacks;
use super::library::{Fmu, StateFunctions};
use crate::master::{Slave, SlaveDescription, SlaveError, SlaveResult, StateIndex, Status};

/// One fmi2Component. Dropping it frees the states it saved, then calls fmi2FreeInstance
/// (except after fmi2Fatal, when the standard forbids any further call).
pub struct FmuInstance {
    fmu: Rc<Fmu>,
    component: NonNull<c_void>,
    callbacks: Callbacks,
    fatal: bool,
    terminated: bool,
    /// Saved FMU states by [`StateIndex`]; `None` once released.
    states: Vec<Option<NonNull<c_void>>>,
}

impl FmuInstance {
    pub(super) fn new(fmu: Rc<Fmu>, component: NonNull<c_void>, callbacks: Callbacks) -> Self {
        FmuInstance {
            fmu,
            component,
            callbacks,
            fatal: false,
            terminated: false,
            states: Vec::new(),
        }
    }

    /// The FMU this is an instance of.
    pub fn fmu(&self) -> &Rc<Fmu> {
        &self.fmu
    }

    fn check(&mut self, call: &'static str, status: FmiStatus) -> SlaveResult {
        let status = match FmiStatusCode::from_code(status) {
            Some(FmiStatusCode::Ok | FmiStatusCode::Warning) => return Ok(()),
            Some(FmiStatusCode::Discard) => Status::Discard,
            Some(FmiStatusCode::Error) => Status::Error,
            Some(FmiStatusCode::Pending) => Status::Pending,
            Some(FmiStatusCode::Fatal) | None => Status::Fatal,
        };
        self.fatal |= status == Status::Fatal;
        let message = self.callbacks.take_last_problem();
        Err(SlaveError {
            call,
            status,
            message,
        })
    }

    /// The state functions, if the FMU declares canGetAndSetFMUstate and exports them.
    fn state_functions(&self, call: &'static str) -> Result<&StateFunctions, SlaveError> {
        let refused = |why: &str| SlaveError {
            call,
            status: Status::Error,
            message: Some(why.to_string()),
        };
        if !self.fmu.model().co_simulation.can_get_and_set_state {
            return Err(refused("the FMU does not declare canGetAndSetFMUstate"));
        }
        self.fmu
            .state_functions
            .as_ref()
            .ok_or_else(|| refused("the FMU does not export the FMU state functions"))
    }

    /// The saved state at `state`, if it was not released.
    fn saved(&self, call: &'static str, state: StateIndex) -> Result<NonNull<c_void>, SlaveError> {
        self.states
            .get(state.0)
            .copied()
            .flatten()
            .ok_or_else(|| SlaveError {
                call,
                status: Status::Error,
                message: Some(format!("no saved state {}", state.0)),
            })
    }
}

impl Drop for FmuInstance {
    fn drop(&mut self) {
        if self.fatal {
            return;
        }
        if let Some(f) = &self.fmu.state_functions {
            for state in self.states.iter_mut().filter_map(Option::take) {
                let mut raw: FmuState = state.as_ptr();
                // SAFETY: live component; raw is a state it returned and nothing freed yet.
                unsafe { (f.free)(self.component.as_ptr(), &mut raw) };
            }
        }
        // SAFETY: the component is live and freed exactly once, here.
        unsafe { (self.fmu.functions.free_instance)(self.component.as_ptr()) };
    }
}

/// The get and set functions of numbers, which differ only in the C function and the type.
macro_rules! numbers {
    ($($method:ident($values:ty, $pointer:ident) => $call:literal;)*) => {$(
        fn $method(&mut self, vrs: &[u32], values: $values) -> SlaveResult {
            assert_eq!(vrs.len(), values.len());
            // SAFETY: both slices hold vrs.len() elements; a get writes only that many.
            let s = unsafe {
                (self.fmu.functions.$method)(
                    self.component.as_ptr(),
                    vrs.as_ptr(),
                    vrs.len(),
                    values.$pointer(),
                )
            };
            self.check($call, s)
        }
    )*};
}

/// The get/set functions panic if `vrs` and `values` differ in length: the C call would
/// otherwise read or write out of bounds. The master always passes matching slices.
impl Slave for FmuInstance {
    fn description(&self) -> &SlaveDescription {
        self.fmu.description()
    }
    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> SlaveResult {
        // SAFETY: live component; scalar arguments only.
        let s = unsafe {
            (self.fmu.functions.setup_experiment)(
                self.component.as_ptr(),
                FMI_FALSE,
                0.0,
                start_time,
                FmiBoolean::from(stop_time.is_some()),
                stop_time.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", s)
    }
    fn enter_initialization_mode(&mut self) -> SlaveResult {
        // SAFETY: live component.
        let s = unsafe { (self.fmu.functions.enter_initialization_mode)(self.component.as_ptr()) };
        self.check("fmi2EnterInitializationMode", s)
    }
    fn exit_initialization_mode(&mut self) -> SlaveResult {
        // SAFETY: live component.
        let s = unsafe { (self.fmu.functions.exit_initialization_mode)(self.component.as_ptr()) };
        self.check("fmi2ExitInitializationMode", s)
    }
    numbers! {
        set_real(&[f64], as_ptr) => "fmi2SetReal";
        get_real(&mut [f64], as_mut_ptr) => "fmi2GetReal";
        set_integer(&[i32], as_ptr) => "fmi2SetInteger";
        get_integer(&mut [i32], as_mut_ptr) => "fmi2GetInteger";
        set_boolean(&[i32], as_ptr) => "fmi2SetBoolean";
        get_boolean(&mut [i32], as_mut_ptr) => "fmi2GetBoolean";
    }
    fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> SlaveResult {
        assert_eq!(vrs.len(), values.len());
        // Interior NULs cannot cross the C API; they are dropped so every value still gets a pointer.
        let owned: Vec<CString> = values
            .iter()
            .map(|v| CString::new(v.replace('\0', "")).unwrap_or_default())
            .collect();
        let ptrs: Vec<FmiString> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: ptrs holds vrs.len() NUL-terminated strings that outlive the call.
        let s = unsafe {
            (self.fmu.functions.set_string)(
                self.component.as_ptr(),
                vrs.as_ptr(),
                vrs.len(),
                ptrs.as_ptr(),
            )
        };
        self.check("fmi2SetString", s)
    }
    fn do_step(&mut self, time: f64, step: f64) -> SlaveResult {
        // While a state is saved the master may go back to it: the FMU must keep what that needs.
        let no_earlier_state = FmiBoolean::from(self.states.iter().all(Option::is_none));
        // SAFETY: live component; scalar arguments only.
        let s = unsafe {
            (self.fmu.functions.do_step)(self.component.as_ptr(), time, step, no_earlier_state)
        };
        self.check("fmi2DoStep", s)
    }
    fn terminate(&mut self) -> SlaveResult {
        if self.terminated {
            return Ok(());
        }
        self.terminated = true;
        // SAFETY: live component.
        let s = unsafe { (self.fmu.functions.terminate)(self.component.as_ptr()) };
        self.check("fmi2Terminate", s)
    }
    fn save_state(&mut self) -> Result<StateIndex, SlaveError> {
        let call = "fmi2GetFMUstate";
        let get = self.state_functions(call)?.get;
        let mut raw: FmuState = std::ptr::null_mut();
        // SAFETY: live component; raw is null, so the FMU allocates a new state into it.
        let s = unsafe { get(self.component.as_ptr(), &mut raw) };
        self.check(call, s)?;
        let state = NonNull::new(raw).ok_or(SlaveError {
            call,
            status: Status::Error,
            message: Some("the FMU returned no state".into()),
        })?;
        self.states.push(Some(state));
        Ok(StateIndex(self.states.len() - 1))
    }
    fn restore_state(&mut self, state: StateIndex) -> SlaveResult {
        let call = "fmi2SetFMUstate";
        let set = self.state_functions(call)?.set;
        let saved = self.saved(call, state)?;
        // SAFETY: live component; saved is a state it returned and has not freed.
        let s = unsafe { set(self.component.as_ptr(), saved.as_ptr()) };
        self.check(call, s)
    }
    fn release_state(&mut self, state: StateIndex) -> SlaveResult {
        let call = "fmi2FreeFMUstate";
        let free = self.state_functions(call)?.free;
        let mut raw: FmuState = self.saved(call, state)?.as_ptr();
        self.states[state.0] = None;
        // SAFETY: live component; raw is a state it returned, freed once (its slot is cleared).
        let s = unsafe { free(self.component.as_ptr(), &mut raw) };
        self.check(call, s)
    }
}

//! The fmi2CallbackFunctions an instance is given: the C logger (logger.c) formats each message
//! and hands it to [`log_sink`], which keeps the last warning-or-worse line so a failed call can
//! quote it; memory comes from the C heap.

use std::ffi::{c_void, CStr};
use std::sync::Mutex;

use fmi_schema::fmi2::c::{CallbackFunctions, ComponentEnvironment, FmiStatus, FmiString};

/// Mirrors `cosim_log_sink` in logger.c.
#[repr(C)]
struct LogSink {
    sink: extern "C" fn(*mut c_void, FmiString, FmiStatus, FmiString, FmiString),
    context: *mut c_void,
}

extern "C" {
    /// The variadic logger compiled from logger.c by build.rs.
    fn cosim_fmi2_logger(
        env: ComponentEnvironment,
        instance: FmiString,
        status: FmiStatus,
        category: FmiString,
        message: FmiString,
        ...
    );
}

/// What an instance logged; the last warning-or-worse message explains a failed call.
#[derive(Default)]
struct LogState {
    last_problem: Option<String>,
    echo: bool,
}

extern "C" fn log_sink(
    context: *mut c_void,
    instance: FmiString,
    status: FmiStatus,
    category: FmiString,
    message: FmiString,
) {
    let text = |p: FmiString| {
        if p.is_null() {
            String::new()
        } else {
            // SAFETY: logger.c passes NUL-terminated strings (or NULL, handled above) that live for this call.
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    // SAFETY: context is the Box<Mutex<LogState>> owned by the FmuInstance, which outlives the component.
    let state = unsafe { &*(context as *const Mutex<LogState>) };
    if let Ok(mut state) = state.lock() {
        let line = format!("[{}] {}: {}", text(instance), text(category), text(message));
        if state.echo {
            eprintln!("{line}");
        }
        if status >= 1 {
            state.last_problem = Some(line);
        }
    }
}

/// The callback struct and what it points to, boxed so their addresses stay fixed for the
/// component's whole life (FMI lets the FMU keep the pointer to the callbacks).
pub(super) struct Callbacks {
    log: Box<Mutex<LogState>>,
    _sink: Box<LogSink>,
    functions: Box<CallbackFunctions>,
}

impl Callbacks {
    /// Callbacks whose log echoes every message to stderr when `echo` is set.
    pub(super) fn new(echo: bool) -> Self {
        let log = Box::new(Mutex::new(LogState {
            last_problem: None,
            echo,
        }));
        let mut sink = Box::new(LogSink {
            sink: log_sink,
            context: (&*log as *const Mutex<LogState>).cast_mut().cast(),
        });
        let functions = Box::new(CallbackFunctions {
            logger: Some(cosim_fmi2_logger),
            allocate_memory: Some(libc::calloc),
            free_memory: Some(libc::free),
            step_finished: None,
            component_environment: (&mut *sink as *mut LogSink).cast(),
        });
        Callbacks {
            log,
            _sink: sink,
            functions,
        }
    }

    /// The pointer passed to fmi2Instantiate.
    pub(super) fn as_ptr(&self) -> *const CallbackFunctions {
        &*self.functions
    }

    /// Takes the last warning-or-worse message logged since the previous call.
    pub(super) fn take_last_problem(&self) -> Option<String> {
        self.log.lock().ok().and_then(|mut l| l.last_problem.take())
    }
}

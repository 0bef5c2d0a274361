//! Loading the shared library and resolving every fmi2 function the master calls.

use std::ffi::{c_int, c_void, CStr, CString};
use std::path::Path;
use std::ptr::NonNull;
use std::rc::Rc;

use fmi_schema::fmi2::c::{
    CallbackFunctions, Component, FmiBoolean, FmiInteger, FmiReal, FmiStatus, FmiString, FmuState,
    ValueReference, FMI_FALSE,
};
use fmi_schema::fmi2::FmuType;

use super::callbacks::Callbacks;
use super::instance::FmuInstance;
use crate::fmu::adapt::slave_description;
use crate::fmu::archive::FmuArchive;
use crate::fmu::error::FmuError;
use crate::fmu::model::ModelDescription;
use crate::master::SlaveDescription;

macro_rules! fmi_functions {
    ($($field:ident: $symbol:literal => $ty:ty,)*) => {
        /// Every fmi2 function the master calls, resolved once at load time.
        pub(super) struct Functions { $(pub(super) $field: $ty,)* }

        impl Functions {
            fn resolve(handle: *mut c_void, file: &Path) -> Result<Self, FmuError> {
                Ok(Functions { $($field: {
                    let name = concat!($symbol, "\0");
                    // SAFETY: handle is a live dlopen handle and name is NUL-terminated.
                    let ptr = unsafe { libc::dlsym(handle, name.as_ptr().cast()) };
                    if ptr.is_null() {
                        return Err(FmuError::MissingSymbol { file: file.to_path_buf(), symbol: $symbol });
                    }
                    // SAFETY: the FMI 2.0 standard fixes this symbol's C signature to $ty.
                    unsafe { std::mem::transmute::<*mut c_void, $ty>(ptr) }
                },)* })
            }
        }
    };
}

fmi_functions! {
    get_version: "fmi2GetVersion" => unsafe extern "C" fn() -> FmiString,
    get_types_platform: "fmi2GetTypesPlatform" => unsafe extern "C" fn() -> FmiString,
    instantiate: "fmi2Instantiate" => unsafe extern "C" fn(FmiString, c_int, FmiString, FmiString, *const CallbackFunctions, FmiBoolean, FmiBoolean) -> Component,
    free_instance: "fmi2FreeInstance" => unsafe extern "C" fn(Component),
    setup_experiment: "fmi2SetupExperiment" => unsafe extern "C" fn(Component, FmiBoolean, FmiReal, FmiReal, FmiBoolean, FmiReal) -> FmiStatus,
    enter_initialization_mode: "fmi2EnterInitializationMode" => unsafe extern "C" fn(Component) -> FmiStatus,
    exit_initialization_mode: "fmi2ExitInitializationMode" => unsafe extern "C" fn(Component) -> FmiStatus,
    terminate: "fmi2Terminate" => unsafe extern "C" fn(Component) -> FmiStatus,
    get_real: "fmi2GetReal" => unsafe extern "C" fn(Component, *const ValueReference, usize, *mut FmiReal) -> FmiStatus,
    set_real: "fmi2SetReal" => unsafe extern "C" fn(Component, *const ValueReference, usize, *const FmiReal) -> FmiStatus,
    get_integer: "fmi2GetInteger" => unsafe extern "C" fn(Component, *const ValueReference, usize, *mut FmiInteger) -> FmiStatus,
    set_integer: "fmi2SetInteger" => unsafe extern "C" fn(Component, *const ValueReference, usize, *const FmiInteger) -> FmiStatus,
    get_boolean: "fmi2GetBoolean" => unsafe extern "C" fn(Component, *const ValueReference, usize, *mut FmiBoolean) -> FmiStatus,
    set_boolean: "fmi2SetBoolean" => unsafe extern "C" fn(Component, *const ValueReference, usize, *const FmiBoolean) -> FmiStatus,
    set_string: "fmi2SetString" => unsafe extern "C" fn(Component, *const ValueReference, usize, *const FmiString) -> FmiStatus,
    do_step: "fmi2DoStep" => unsafe extern "C" fn(Component, FmiReal, FmiReal, FmiBoolean) -> FmiStatus,
}

/// fmi2GetFMUstate and fmi2FreeFMUstate.
type StateOut = unsafe extern "C" fn(Component, *mut FmuState) -> FmiStatus;
/// fmi2SetFMUstate.
type StateIn = unsafe extern "C" fn(Component, FmuState) -> FmiStatus;

/// The FMU state functions, resolved only if the binary exports them: an FMU that cannot save
/// its state still loads, and [`crate::master::Slave::save_state`] then says why it fails.
pub(super) struct StateFunctions {
    pub(super) get: StateOut,
    pub(super) set: StateIn,
    pub(super) free: StateOut,
}

impl StateFunctions {
    fn resolve(handle: *mut c_void) -> Option<Self> {
        let find = |name: &str| {
            // SAFETY: handle is a live dlopen handle and name is NUL-terminated.
            let ptr = unsafe { libc::dlsym(handle, name.as_ptr().cast()) };
            (!ptr.is_null()).then_some(ptr)
        };
        let get = find("fmi2GetFMUstate\0")?;
        let set = find("fmi2SetFMUstate\0")?;
        let free = find("fmi2FreeFMUstate\0")?;
        // SAFETY: the FMI 2.0 standard fixes these symbols' C signatures to the field types.
        unsafe {
            Some(StateFunctions {
                get: std::mem::transmute::<*mut c_void, StateOut>(get),
                set: std::mem::transmute::<*mut c_void, StateIn>(set),
                free: std::mem::transmute::<*mut c_void, StateOut>(free),
            })
        }
    }
}

/// A loaded FMU: its unpacked archive, the dlopen handle and the resolved functions. Shared by
/// all its instances through an `Rc` (the master is single-threaded), so the library stays loaded while any instance lives.
pub struct Fmu {
    pub(super) functions: Functions,
    pub(super) state_functions: Option<StateFunctions>,
    handle: NonNull<c_void>,
    archive: FmuArchive,
    description: SlaveDescription,
}

impl std::fmt::Debug for Fmu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fmu")
            .field("file", &self.archive.file())
            .finish()
    }
}

impl Fmu {
    /// Unpacks `file`, loads its linux64 binary and checks the version it reports.
    pub fn load(file: &Path) -> Result<Rc<Fmu>, FmuError> {
        let archive = FmuArchive::open(file)?;
        let library = archive.library_path();
        if !library.is_file() {
            return Err(FmuError::MissingEntry {
                file: file.to_path_buf(),
                entry: archive.library_entry(),
            });
        }
        let c_path = CString::new(library.as_os_str().as_encoded_bytes()).map_err(|_| {
            FmuError::MissingEntry {
                file: file.to_path_buf(),
                entry: archive.library_entry(),
            }
        })?;
        // SAFETY: c_path is NUL-terminated; loading runs the library's initializers, which is what loading an FMU means.
        let raw = unsafe { libc::dlopen(c_path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        let Some(handle) = NonNull::new(raw) else {
            // SAFETY: dlerror returns NULL or a NUL-terminated string valid until the next dl* call.
            let err = unsafe { libc::dlerror() };
            let message = if err.is_null() {
                String::from("unknown error")
            } else {
                // SAFETY: checked non-null above; copied before any other dl* call.
                unsafe { CStr::from_ptr(err) }
                    .to_string_lossy()
                    .into_owned()
            };
            return Err(FmuError::Load {
                file: file.to_path_buf(),
                library: archive.library_entry(),
                message,
            });
        };
        let fmu = Fmu {
            functions: Functions::resolve(handle.as_ptr(), file)?,
            state_functions: StateFunctions::resolve(handle.as_ptr()),
            handle,
            description: slave_description(archive.model()),
            archive,
        };
        for (function, getter, expected) in [
            ("fmi2GetVersion", fmu.functions.get_version, "2.0"),
            (
                "fmi2GetTypesPlatform",
                fmu.functions.get_types_platform,
                "default",
            ),
        ] {
            // SAFETY: both functions take no arguments and return a static NUL-terminated string.
            let ptr = unsafe { getter() };
            let found = if ptr.is_null() {
                String::new()
            } else {
                // SAFETY: non-null static string per the standard.
                unsafe { CStr::from_ptr(ptr) }
                    .to_string_lossy()
                    .into_owned()
            };
            if found != expected {
                return Err(FmuError::Incompatible {
                    file: file.to_path_buf(),
                    function,
                    found,
                    expected,
                });
            }
        }
        Ok(Rc::new(fmu))
    }

    /// The FMU's model description.
    pub fn model(&self) -> &ModelDescription {
        self.archive.model()
    }

    /// What the master sees of it.
    pub fn description(&self) -> &SlaveDescription {
        &self.description
    }

    /// The `.fmu` file.
    pub fn file(&self) -> &Path {
        self.archive.file()
    }

    /// Creates a co-simulation instance called `name`; `logging` turns on the FMU's debug log.
    pub fn instantiate(
        self: &Rc<Self>,
        name: &str,
        logging: bool,
    ) -> Result<FmuInstance, FmuError> {
        let fail = |message| FmuError::Instantiate {
            file: self.file().to_path_buf(),
            instance: name.to_string(),
            message,
        };
        let c =
            |s: &str| CString::new(s).map_err(|_| fail(Some(format!("'{s}' contains a NUL byte"))));
        let (c_name, c_guid, c_uri) = (
            c(name)?,
            c(&self.model().guid)?,
            c(&self.archive.resource_uri())?,
        );
        let callbacks = Callbacks::new(logging);
        // SAFETY: every pointer is valid for the call; the callbacks are boxed and moved into the instance, so they outlive the component.
        let raw = unsafe {
            (self.functions.instantiate)(
                c_name.as_ptr(),
                FmuType::CoSimulation as c_int,
                c_guid.as_ptr(),
                c_uri.as_ptr(),
                callbacks.as_ptr(),
                FMI_FALSE,
                FmiBoolean::from(logging),
            )
        };
        let component = NonNull::new(raw).ok_or_else(|| fail(callbacks.take_last_problem()))?;
        Ok(FmuInstance::new(Rc::clone(self), component, callbacks))
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        // SAFETY: the handle came from dlopen; every instance holds an Rc<Fmu>, so none is alive.
        unsafe { libc::dlclose(self.handle.as_ptr()) };
    }
}

//! [`export_fmu!`]: the 34 `#[no_mangle]` entry points of one FMU.

/// Exports model `$model` as an FMI 2.0 co-simulation FMU: invoke once, in a `cdylib` crate
/// named after the model's `modelIdentifier`.
///
/// Emits exactly the 34 functions of the FMI 2.0 headers' common and co-simulation parts, each
/// a one-line forwarder into [`crate::ffi`], and, for the crate's tests only, the check of its
/// committed model description ([`crate::committed`]): packaging reads that file, so every FMU
/// gets the check by being exported, and the library exports nothing else.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        /// The FMI 2.0 entry points of this FMU.
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub mod fmi2_entry_points {
            use $crate::ffi::types::*;
            $crate::__forward! {
                    fn fmi2GetTypesPlatform() -> *const c_char = get_types_platform;
                    fn fmi2GetVersion() -> *const c_char = get_version;
            }
            $crate::__forward_unsafe! { $model;
                fn fmi2SetDebugLogging(c: Component, on: FmiBoolean, n: usize, cat: *const *const c_char) -> FmiStatus = set_debug_logging;
                fn fmi2Instantiate(name: *const c_char, ty: c_int, guid: *const c_char, res: *const c_char, cb: *const CallbackFunctions, visible: FmiBoolean, logging: FmiBoolean) -> Component = instantiate;
                fn fmi2FreeInstance(c: Component) -> () = free_instance;
                fn fmi2SetupExperiment(c: Component, td: FmiBoolean, tol: f64, t0: f64, sd: FmiBoolean, t1: f64) -> FmiStatus = setup_experiment;
                fn fmi2EnterInitializationMode(c: Component) -> FmiStatus = enter_initialization_mode;
                fn fmi2ExitInitializationMode(c: Component) -> FmiStatus = exit_initialization_mode;
                fn fmi2Terminate(c: Component) -> FmiStatus = terminate;
                fn fmi2Reset(c: Component) -> FmiStatus = reset;
                fn fmi2GetReal(c: Component, vr: *const ValueReference, n: usize, v: *mut f64) -> FmiStatus = get_real;
                fn fmi2GetInteger(c: Component, vr: *const ValueReference, n: usize, v: *mut c_int) -> FmiStatus = get_integer;
                fn fmi2GetBoolean(c: Component, vr: *const ValueReference, n: usize, v: *mut FmiBoolean) -> FmiStatus = get_boolean;
                fn fmi2GetString(c: Component, vr: *const ValueReference, n: usize, v: *mut *const c_char) -> FmiStatus = get_string;
                fn fmi2SetReal(c: Component, vr: *const ValueReference, n: usize, v: *const f64) -> FmiStatus = set_real;
                fn fmi2SetInteger(c: Component, vr: *const ValueReference, n: usize, v: *const c_int) -> FmiStatus = set_integer;
                fn fmi2SetBoolean(c: Component, vr: *const ValueReference, n: usize, v: *const FmiBoolean) -> FmiStatus = set_boolean;
                fn fmi2SetString(c: Component, vr: *const ValueReference, n: usize, v: *const *const c_char) -> FmiStatus = set_string;
                fn fmi2GetFMUstate(c: Component, s: *mut FmuState) -> FmiStatus = get_fmu_state;
                fn fmi2SetFMUstate(c: Component, s: FmuState) -> FmiStatus = set_fmu_state;
                fn fmi2FreeFMUstate(c: Component, s: *mut FmuState) -> FmiStatus = free_fmu_state;
                fn fmi2SerializedFMUstateSize(c: Component, s: FmuState, n: *mut usize) -> FmiStatus = serialized_fmu_state_size;
                fn fmi2SerializeFMUstate(c: Component, s: FmuState, b: *mut c_char, n: usize) -> FmiStatus = serialize_fmu_state;
                fn fmi2DeSerializeFMUstate(c: Component, b: *const c_char, n: usize, s: *mut FmuState) -> FmiStatus = deserialize_fmu_state;
                fn fmi2GetDirectionalDerivative(c: Component, u: *const ValueReference, nu: usize, k: *const ValueReference, nk: usize, dk: *const f64, du: *mut f64) -> FmiStatus = get_directional_derivative;
                fn fmi2SetRealInputDerivatives(c: Component, vr: *const ValueReference, n: usize, o: *const c_int, v: *const f64) -> FmiStatus = set_real_input_derivatives;
                fn fmi2GetRealOutputDerivatives(c: Component, vr: *const ValueReference, n: usize, o: *const c_int, v: *mut f64) -> FmiStatus = get_real_output_derivatives;
                fn fmi2DoStep(c: Component, t: f64, h: f64, no_prior: FmiBoolean) -> FmiStatus = do_step;
                fn fmi2CancelStep(c: Component) -> FmiStatus = cancel_step;
                fn fmi2GetStatus(c: Component, k: c_int, v: *mut c_int) -> FmiStatus = get_status;
                fn fmi2GetRealStatus(c: Component, k: c_int, v: *mut f64) -> FmiStatus = get_real_status;
                fn fmi2GetIntegerStatus(c: Component, k: c_int, v: *mut c_int) -> FmiStatus = get_integer_status;
                fn fmi2GetBooleanStatus(c: Component, k: c_int, v: *mut FmiBoolean) -> FmiStatus = get_boolean_status;
                fn fmi2GetStringStatus(c: Component, k: c_int, v: *mut *const c_char) -> FmiStatus = get_string_status;
            }
        }

        #[cfg(test)]
        mod committed_model_description {
            #[test]
            fn committed_model_description_matches_the_code() {
                let dir = ::std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
                if let Err(e) = $crate::committed::check::<$model>(env!("CARGO_CRATE_NAME"), dir) {
                    panic!("{e}");
                }
            }
        }
    };
}

/// Implementation detail of [`export_fmu!`]: forwarders without arguments.
#[doc(hidden)]
#[macro_export]
macro_rules! __forward {
    ($(fn $name:ident() -> $ret:ty = $target:ident;)*) => {
        $(
            /// FMI 2.0 entry point.
            #[no_mangle]
            pub extern "C" fn $name() -> $ret {
                $crate::ffi::$target()
            }
        )*
    };
}

/// Implementation detail of [`export_fmu!`]: forwarders into the generic `unsafe` functions.
#[doc(hidden)]
#[macro_export]
macro_rules! __forward_unsafe {
    ($model:ty; $(fn $name:ident($($arg:ident: $t:ty),*) -> $ret:ty = $target:ident;)*) => {
        $(
            /// FMI 2.0 entry point.
            #[no_mangle]
            pub unsafe extern "C" fn $name($($arg: $t),*) -> $ret {
                // SAFETY: the importer's arguments follow the FMI 2.0 contract, which is the
                // contract of the forwarded function.
                unsafe { $crate::ffi::$target::<$model>($($arg),*) }
            }
        )*
    };
}

//! `<fmiModelDescription>` and its elements other than the variables and the model structure.
//!
//! Field order is the order the standard's schema gives the attributes and elements, which is
//! the order they are written in. Elements an importer of co-simulation FMUs does not use
//! (`ModelExchange`, `VendorAnnotations`, `SourceFiles`, `DisplayUnit`) are skipped on reading,
//! and the required names of units and log categories, which it does not look up, read as
//! empty when missing: a reader is as strict as its importer needs, no stricter.

use super::structure::ModelStructure;
use super::variables::{Boolean, EnumerationType, Integer, ModelVariables, Real, StringType};
use crate::attr::Attr;

element! {
    /// `<fmiModelDescription>`, the root of modelDescription.xml.
    pub struct ModelDescription {
        /// `fmiVersion`: "2.0" for the FMUs this module describes.
        "@fmiVersion" fmi_version: String,
        /// `modelName`.
        "@modelName" model_name: String,
        /// `guid`: the fingerprint `fmi2Instantiate` is given and checks.
        "@guid" guid: String,
        /// `description`.
        "@description" description: Option<String>,
        /// `author`.
        "@author" author: Option<String>,
        /// `version` of the model.
        "@version" version: Option<String>,
        /// `copyright`.
        "@copyright" copyright: Option<String>,
        /// `license`.
        "@license" license: Option<String>,
        /// `generationTool`.
        "@generationTool" generation_tool: Option<String>,
        /// `generationDateAndTime`.
        "@generationDateAndTime" generation_date_and_time: Option<String>,
        /// `variableNamingConvention`: "flat" or "structured".
        "@variableNamingConvention" variable_naming_convention: Option<String>,
        /// `numberOfEventIndicators` (model exchange).
        "@numberOfEventIndicators" number_of_event_indicators: Option<Attr<u32>>,
        /// `<CoSimulation>`: absent if the FMU does not support co-simulation.
        "CoSimulation" co_simulation: Option<CoSimulation>,
        /// `<UnitDefinitions>`.
        "UnitDefinitions" unit_definitions: Option<UnitDefinitions>,
        /// `<TypeDefinitions>`.
        "TypeDefinitions" type_definitions: Option<TypeDefinitions>,
        /// `<LogCategories>`.
        "LogCategories" log_categories: Option<LogCategories>,
        /// `<DefaultExperiment>`.
        "DefaultExperiment" default_experiment: Option<DefaultExperiment>,
        /// `<ModelVariables>`.
        "ModelVariables" model_variables: ModelVariables,
        /// `<ModelStructure>`: required by the standard, optional here so that an importer
        /// can report its absence itself.
        "ModelStructure" model_structure: Option<ModelStructure>,
    }
}

document!(
    ModelDescription,
    "fmiModelDescription",
    "a modelDescription.xml"
);

element! {
    /// `<CoSimulation>`: the identifier of the binary and the capability flags.
    pub struct CoSimulation {
        /// `modelIdentifier`: the shared library's name in `binaries/<platform>/`.
        "@modelIdentifier" model_identifier: String,
        /// `needsExecutionTool`.
        "@needsExecutionTool" needs_execution_tool: Option<Attr<bool>>,
        /// `canHandleVariableCommunicationStepSize`.
        "@canHandleVariableCommunicationStepSize"
            can_handle_variable_communication_step_size: Option<Attr<bool>>,
        /// `canInterpolateInputs`.
        "@canInterpolateInputs" can_interpolate_inputs: Option<Attr<bool>>,
        /// `maxOutputDerivativeOrder`.
        "@maxOutputDerivativeOrder" max_output_derivative_order: Option<Attr<u32>>,
        /// `canRunAsynchronuously` (sic: the standard's spelling).
        "@canRunAsynchronuously" can_run_asynchronuously: Option<Attr<bool>>,
        /// `canBeInstantiatedOnlyOncePerProcess`.
        "@canBeInstantiatedOnlyOncePerProcess"
            can_be_instantiated_only_once_per_process: Option<Attr<bool>>,
        /// `canNotUseMemoryManagementFunctions`.
        "@canNotUseMemoryManagementFunctions"
            can_not_use_memory_management_functions: Option<Attr<bool>>,
        /// `canGetAndSetFMUstate`.
        "@canGetAndSetFMUstate" can_get_and_set_fmu_state: Option<Attr<bool>>,
        /// `canSerializeFMUstate`.
        "@canSerializeFMUstate" can_serialize_fmu_state: Option<Attr<bool>>,
        /// `providesDirectionalDerivative`.
        "@providesDirectionalDerivative" provides_directional_derivative: Option<Attr<bool>>,
    }

    /// `<UnitDefinitions>`.
    pub struct UnitDefinitions {
        /// `<Unit>` elements.
        "Unit" units: Vec<Unit>,
    }

    /// `<Unit>`: a unit's name and its SI base-unit exponents.
    pub struct Unit {
        /// `name`, as variables' `unit` attributes refer to it.
        #[serde(default)]
        "@name" name: String,
        /// `<BaseUnit>`.
        "BaseUnit" base_unit: Option<BaseUnit>,
    }

    /// `<BaseUnit>`: value in SI = factor * value + offset, dimension kg^kg m^m s^s ... rad^rad.
    pub struct BaseUnit {
        /// Exponent of the kilogram.
        "@kg" kg: Option<Attr<i32>>,
        /// Exponent of the metre.
        "@m" m: Option<Attr<i32>>,
        /// Exponent of the second.
        "@s" s: Option<Attr<i32>>,
        /// Exponent of the ampere.
        "@A" a: Option<Attr<i32>>,
        /// Exponent of the kelvin.
        "@K" k: Option<Attr<i32>>,
        /// Exponent of the mole.
        "@mol" mol: Option<Attr<i32>>,
        /// Exponent of the candela.
        "@cd" cd: Option<Attr<i32>>,
        /// Exponent of the radian.
        "@rad" rad: Option<Attr<i32>>,
        /// `factor` (default 1).
        "@factor" factor: Option<Attr<f64>>,
        /// `offset` (default 0).
        "@offset" offset: Option<Attr<f64>>,
    }

    /// `<TypeDefinitions>`.
    pub struct TypeDefinitions {
        /// `<SimpleType>` elements.
        "SimpleType" simple_types: Vec<SimpleType>,
    }

    /// `<SimpleType>`: a named type that variables refer to with `declaredType`.
    ///
    /// Its one type element uses the variables' element structures; a type definition leaves
    /// their `start` and `declaredType` out.
    pub struct SimpleType {
        /// `name`.
        "@name" name: String,
        /// `description`.
        "@description" description: Option<String>,
        /// `<Real>`.
        "Real" real: Option<Real>,
        /// `<Integer>`.
        "Integer" integer: Option<Integer>,
        /// `<Boolean>`.
        "Boolean" boolean: Option<Boolean>,
        /// `<String>`.
        "String" string: Option<StringType>,
        /// `<Enumeration>`, with its items.
        "Enumeration" enumeration: Option<EnumerationType>,
    }

    /// `<LogCategories>`.
    pub struct LogCategories {
        /// `<Category>` elements.
        "Category" categories: Vec<Category>,
    }

    /// `<Category>`: a log category `fmi2SetDebugLogging` accepts.
    pub struct Category {
        /// `name`.
        #[serde(default)]
        "@name" name: String,
        /// `description`.
        "@description" description: Option<String>,
    }

    /// `<DefaultExperiment>`: the experiment the FMU suggests.
    pub struct DefaultExperiment {
        /// `startTime` (s).
        "@startTime" start_time: Option<Attr<f64>>,
        /// `stopTime` (s).
        "@stopTime" stop_time: Option<Attr<f64>>,
        /// `tolerance`.
        "@tolerance" tolerance: Option<Attr<f64>>,
        /// `stepSize` (s): the suggested communication step.
        "@stepSize" step_size: Option<Attr<f64>>,
    }
}

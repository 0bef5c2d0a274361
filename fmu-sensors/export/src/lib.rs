//! The instruments as an FMU binary (`Sensors.so`); the FMI layer owns all of the C ABI.
#![allow(non_snake_case)] // the crate is named after the FMU's modelIdentifier
fmi_export::export_fmu!(fmu_sensors::Sensors);

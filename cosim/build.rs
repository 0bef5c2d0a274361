//! Compiles the FMI logger callback, the one piece of the importer that must be written in C:
//! `fmi2CallbackLogger` is variadic and stable Rust cannot define a variadic function.

fn main() {
    println!("cargo:rerun-if-changed=src/fmu/logger.c");
    cc::Build::new()
        .file("src/fmu/logger.c")
        .warnings(true)
        .extra_warnings(true)
        .compile("cosim_fmi_logger");
}

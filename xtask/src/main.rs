//! Project tasks, run as `cargo xtask <task>`.
//!
//! `package` builds every FMU's shared library in release mode and zips it with its model
//! description, documentation and resources, then zips the printer system; `descriptions`
//! only rewrites `modelDescription/` and completes `systems/printer.ssd`. The FMUs are the
//! workspace's export crates ([`workspace`]), described by their own tests
//! ([`descriptions`]), so this tool links no model and a new FMU needs no line here: only its
//! crates, and a component line in the system file if the printer system uses it ([`system`]).

mod descriptions;
mod documentation;
mod package;
mod system;
mod workspace;

use std::path::PathBuf;
use std::process::ExitCode;

use workspace::Workspace;

fn usage() -> ExitCode {
    eprintln!(
        "usage: cargo xtask package [--out DIR]   build and zip every FMU (default DIR: target/fmu)\n\
         \x20      cargo xtask descriptions        rewrite modelDescription/*.xml and systems/printer.ssd"
    );
    ExitCode::from(2)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let task = args.first().map(String::as_str);
    let out = match (task, args.get(1).map(String::as_str), args.get(2)) {
        (Some("package"), None, _) => None,
        (Some("package"), Some("--out"), Some(d)) if args.len() == 3 => Some(PathBuf::from(d)),
        (Some("descriptions"), None, _) => None,
        _ => return usage(),
    };
    let result = Workspace::load().and_then(|ws| match task {
        Some("package") => {
            let out = out.unwrap_or_else(|| ws.root.join("target").join("fmu"));
            package::package_all(&ws, &out)
        }
        _ => package::write_descriptions(&ws),
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e:#}");
            ExitCode::FAILURE
        }
    }
}

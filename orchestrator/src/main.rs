//! The `orchestrator` command: the co-simulation of the dual-stage printer from the shell. It
//! closes the plant-controller loop through the `cosim` engine (`run`, `inspect`) and the
//! printer lab (`run`'s scenario, summary and plots; `campaign`). This binary is a thin shell:
//! it parses the flags ([`cli`]), maps errors to exit codes (0 success, 1 run failed, 2 bad
//! input, 130 interrupted) and prints the whole error chain on one line.

mod cli;

use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use anyhow::Context;
use clap::Parser;
use cli::{CampaignArgs, Cli, Command, UsageError};
use cosim::execution::ExecutionError;
use cosim::fmu::FmuError;
use cosim::master::RunError;
use printer_lab::campaign::{self as camp, CampaignError, Probe, CAMPAIGNS};
use printer_lab::run;

fn main() -> ExitCode {
    let cli = Cli::parse();
    match execute(cli) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("orchestrator: {e:#}");
            ExitCode::from(exit_code(&e))
        }
    }
}

/// 2 for bad input (flags, files, systems), 1 for anything else.
fn exit_code(e: &anyhow::Error) -> u8 {
    if let Some(e) = e.downcast_ref::<run::Error>() {
        e.exit_code()
    } else if let Some(e) = e.downcast_ref::<CampaignError>() {
        e.exit_code()
    } else if e.is::<UsageError>() || e.is::<FmuError>() || e.is::<ExecutionError>() {
        2
    } else {
        1
    }
}

/// A flag set by Ctrl-C, polled by the runs.
fn cancel_on_ctrl_c() -> anyhow::Result<Arc<AtomicBool>> {
    let cancel = Arc::new(AtomicBool::new(false));
    let flag = Arc::clone(&cancel);
    ctrlc::set_handler(move || flag.store(true, Ordering::Relaxed))
        .context("installing the Ctrl-C handler")?;
    Ok(cancel)
}

fn execute(cli: Cli) -> anyhow::Result<ExitCode> {
    match cli.command {
        Command::Inspect { fmu } => {
            print!("{}", cosim::inspect::inspect(&fmu)?);
            Ok(ExitCode::SUCCESS)
        }
        Command::Campaign(args) => campaign(args),
        Command::Run(args) => {
            let config = args.validate()?;
            let cancel = cancel_on_ctrl_c()?;
            let outcome = run::run(&config, &cancel)?;
            print!("{}", outcome.report.to_markdown());
            println!(
                "\nresults: {}\nsummary: {}",
                outcome.csv.display(),
                outcome.summary_file.display()
            );
            for plot in &outcome.plots {
                println!("plot: {}", plot.display());
            }
            match outcome.result {
                Ok(_) => Ok(ExitCode::SUCCESS),
                Err(e) => {
                    eprintln!("orchestrator: run stopped: {e}");
                    Ok(ExitCode::from(
                        if matches!(e, RunError::Interrupted { .. }) {
                            130
                        } else {
                            1
                        },
                    ))
                }
            }
        }
    }
}

/// `orchestrator campaign NAME`: exit code 0 when every run succeeded, 1 when some failed (the
/// report lists them), 2 for an unknown name or a printer system the plan cannot read, 130
/// when interrupted.
fn campaign(args: CampaignArgs) -> anyhow::Result<ExitCode> {
    let campaign = camp::find(&args.name).ok_or_else(|| UsageError {
        flag: "campaign",
        value: args.name.clone(),
        message: format!(
            "unknown campaign; known: {}",
            cli::known(CAMPAIGNS.iter().map(|c| c.name))
        ),
    })?;
    let cancel = cancel_on_ctrl_c()?;
    let (runs, gallery) = campaign.plan(&mut Probe::new(&args.ssp))?;
    let (results, wall) =
        camp::run_campaign(&args.ssp, runs, args.jobs.map(|j| j as usize), &cancel)?;
    let report = camp::write_report(&args.out, campaign.name, &results, &gallery, wall)?;
    let failed = results.iter().filter(|r| r.outcome.is_err()).count();
    println!(
        "{} runs, {failed} failed, {:.1} s; report: {}",
        results.len(),
        wall.as_secs_f64(),
        report.display()
    );
    Ok(ExitCode::from(if cancel.load(Ordering::Relaxed) {
        130
    } else {
        u8::from(failed > 0)
    }))
}

//! The `orchestrator` command: a thin shell over the library that maps errors to exit codes
//! (0 success, 1 run failed, 2 bad input, 130 interrupted) and prints the whole error chain
//! on one line.

use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use anyhow::Context;
use clap::Parser;
use orchestrator::campaign::{self as camp, CAMPAIGNS};
use orchestrator::cli::{CampaignArgs, Cli, Command, UsageError};
use orchestrator::master::RunError;
use orchestrator::run;

fn main() -> ExitCode {
    let cli = Cli::parse();
    match execute(cli) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("orchestrator: {e:#}");
            let code = e
                .downcast_ref::<run::Error>()
                .map_or(1, run::Error::exit_code);
            ExitCode::from(code)
        }
    }
}

fn execute(cli: Cli) -> anyhow::Result<ExitCode> {
    match cli.command {
        Command::Inspect { fmu } => {
            print!("{}", orchestrator::inspect::inspect(&fmu)?);
            Ok(ExitCode::SUCCESS)
        }
        Command::Campaign(args) => campaign(args),
        Command::Run(args) => {
            let config = args.validate().map_err(run::Error::from)?;
            let cancel = Arc::new(AtomicBool::new(false));
            let flag = Arc::clone(&cancel);
            ctrlc::set_handler(move || flag.store(true, Ordering::Relaxed))
                .context("installing the Ctrl-C handler")?;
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
/// report lists them), 2 for an unknown name, 130 when interrupted.
fn campaign(args: CampaignArgs) -> anyhow::Result<ExitCode> {
    let campaign = camp::find(&args.name).ok_or_else(|| {
        run::Error::from(UsageError {
            flag: "campaign",
            value: args.name.clone(),
            message: format!(
                "unknown campaign; known: {}",
                CAMPAIGNS
                    .iter()
                    .map(|c| c.name)
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        })
    })?;
    let cancel = Arc::new(AtomicBool::new(false));
    let flag = Arc::clone(&cancel);
    ctrlc::set_handler(move || flag.store(true, Ordering::Relaxed))
        .context("installing the Ctrl-C handler")?;
    let (runs, gallery) = campaign.plan()?;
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

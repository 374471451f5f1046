//! `rccs backends`: every backend of the registry, whether this build has it, and what it can do.

use crate::exit::{CliError, Exit};
use clap::Args;
use rccs::backends::registry::{Capabilities, BACKENDS};
use serde::Serialize;

/// Arguments of `rccs backends`.
#[derive(Debug, Clone, Args)]
pub struct BackendsArgs {
    /// Print the registry as JSON.
    #[arg(long)]
    pub json: bool,
}

/// One registry entry as `rccs backends --json` prints it.
#[derive(Debug, Serialize)]
struct Entry {
    name: &'static str,
    feature: &'static str,
    compiled: bool,
    summary: &'static str,
    needs: &'static str,
    capabilities: Capabilities,
}

/// The capability columns of the text table: header and value.
fn columns(c: &Capabilities) -> [(&'static str, bool); 7] {
    [
        ("stop", c.stops_on_request),
        ("zero-obj", c.zero_objective_speeds_feasibility),
        ("start", c.mip_start),
        ("bound", c.reports_bound),
        ("nodes", c.reports_nodes),
        ("live", c.live_incumbents),
        ("threads", c.parallel_threads),
    ]
}

/// Runs `rccs backends`.
pub fn run(args: &BackendsArgs) -> Result<Exit, CliError> {
    let entries: Vec<Entry> = BACKENDS
        .iter()
        .map(|b| Entry {
            name: b.name,
            feature: b.feature,
            compiled: b.is_compiled(),
            summary: b.summary,
            needs: b.needs,
            capabilities: b.capabilities,
        })
        .collect();
    if args.json {
        let text = serde_json::to_string_pretty(&entries)
            .map_err(|e| CliError::internal(format!("cannot write JSON: {e}")))?;
        println!("{text}");
        return Ok(Exit::Success);
    }
    let heads: Vec<&str> = columns(&entries[0].capabilities)
        .iter()
        .map(|c| c.0)
        .collect();
    println!(
        "{:<8} {:<8} {:<9} {}",
        "backend",
        "feature",
        "compiled",
        heads.join(" ")
    );
    for e in &entries {
        let caps: Vec<String> = columns(&e.capabilities)
            .iter()
            .map(|(h, v)| format!("{:<w$}", if *v { "yes" } else { "-" }, w = h.len()))
            .collect();
        let line = format!(
            "{:<8} {:<8} {:<9} {}",
            e.name,
            e.feature,
            if e.compiled { "yes" } else { "no" },
            caps.join(" ")
        );
        println!("{}", line.trim_end());
    }
    println!();
    println!(
        "stop: honours stop requests while solving; zero-obj: a zero objective speeds up finding"
    );
    println!(
        "a first plan; start: uses a MIP start; bound / nodes: reports a dual bound / node count;"
    );
    println!("live: hands incumbents over while solving; threads: runs --threads > 1 in parallel.");
    for e in &entries {
        println!("{}: {} (needs {})", e.name, e.summary, e.needs);
    }
    Ok(Exit::Success)
}

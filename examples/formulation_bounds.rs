//! Compares formulation encodings side by side: model size, LP-relaxation bound and (optionally) a HiGHS solve.
//!
//! ```text
//! cargo run --release --example formulation_bounds -- [--mip SECONDS] [--repeat R] [--chain free|fixed|both]
//!     [--start PLAN.json] [--seeds S] [--first-seed F] [--reach off|on|both]
//!     [--variants wrap:big_m,flow:hull,flow:hull:hull:log,...] [SCENARIO.toml ...]
//! ```
//!
//! For every scenario (default: the valid files of `scenarios/`), chain mode and heading × dynamics
//! encoding (default: wrap, adjacency and flow, each with big_m and hull; a third part of a
//! `--variants` item picks the light-cone encoding, big_m by default, a fourth the heading binaries,
//! one_hot by default; `--reach` with or without reach bounds), it formulates the model,
//! prints its size and solves its LP relaxation (every integer column made continuous) with HiGHS on
//! one thread: the root LP bound, deterministic. With `--mip S` it also solves the MILP with HiGHS
//! (one thread, seed 0, relative gap 1e-6, no MIP start, limit S seconds), decodes and verifies the
//! plan, and prints status, objective, bound (in parentheses the last bound of the trace when the
//! solve ended without a plan), nodes, wall and CPU seconds (CPU of this process,
//! from `/proc/self/stat`, which is less disturbed by other jobs on a shared machine than wall
//! time). `--start PLAN.json` hands that plan (of the first scenario), encoded in each formulation,
//! to every MILP solve as its MIP start. `--seeds S` solves each MILP with HiGHS seeds F..F+S−1 (F = 0 unless given) (the
//! spread over seeds is HiGHS's performance variability). `--repeat R` runs the MILP solves R times, every variant once per round (so a slow drift
//! of the machine hits every variant alike). The output is a Markdown table.

use std::error::Error;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use rccs::backends::{BackendKind, MipStart, SolveOptions};
use rccs::formulation::cone::ConeEncoding;
use rccs::formulation::{
    formulate, ChainMode, DynamicsEncoding, Formulation, FormulationOptions, HeadingBinaries,
    HeadingEncoding,
};
use rccs::ir::{MilpModel, ModelBuilder, VarId, VarKind};
use rccs::plan::Plan;
use rccs::scenario::Scenario;
use rccs::verify::{verify_plan, VerifyOptions};

/// The model with every integer column made continuous (same bounds, rows and objective).
fn relaxed(m: &MilpModel) -> Result<MilpModel, Box<dyn Error>> {
    let mut b = ModelBuilder::new(format!("{}-lp", m.name()));
    let f = b.family("all");
    for v in m.vars() {
        b.add_var(v.name.clone(), v.lower, v.upper, VarKind::Continuous, f);
    }
    for (r, row) in m.rows().iter().enumerate() {
        let coefs: Vec<(VarId, f64)> = m.csr().row(r).map(|(c, a)| (VarId(c), a)).collect();
        b.add_row(row.name.clone(), f, &coefs, row.lower, row.upper);
    }
    let obj = m.objective();
    let coefs: Vec<(VarId, f64)> = obj
        .coefficients
        .iter()
        .enumerate()
        .filter(|(_, c)| **c != 0.0)
        .map(|(j, c)| (VarId(j), *c))
        .collect();
    b.set_objective(obj.sense, &coefs, obj.constant);
    Ok(b.build()?)
}

/// CPU seconds (user + system) of this process so far.
fn cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the command name in parentheses: state is field 3, utime 14, stime 15.
    let rest = &stat[stat.rfind(')')? + 2..];
    let fields: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = fields.get(11)?.parse::<f64>().ok()? + fields.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

struct Variant {
    chain: ChainMode,
    heading: HeadingEncoding,
    dynamics: DynamicsEncoding,
    cone: ConeEncoding,
    binaries: HeadingBinaries,
    reach: bool,
}

impl Variant {
    fn options(&self) -> FormulationOptions {
        FormulationOptions {
            chain: self.chain,
            heading: self.heading,
            dynamics: self.dynamics,
            cone: self.cone,
            heading_binaries: self.binaries,
            reach_bounds: self.reach,
            ..FormulationOptions::default()
        }
    }
    fn label(&self) -> String {
        let h = match self.heading {
            HeadingEncoding::Wrap => "wrap",
            HeadingEncoding::Adjacency => "adjacency",
            HeadingEncoding::Flow => "flow",
        };
        let c = match self.chain {
            ChainMode::Free => "free",
            ChainMode::Fixed => "fixed",
        };
        let cone = match self.cone {
            ConeEncoding::BigM => String::new(),
            other => format!(", cone {other}"),
        };
        let bin = match self.binaries {
            HeadingBinaries::OneHot => String::new(),
            other => format!(", {other} binaries"),
        };
        let reach = if self.reach { ", reach bounds" } else { "" };
        format!("{c} {h} + {}{cone}{bin}{reach}", self.dynamics)
    }
}

fn parse_heading(s: &str) -> Result<HeadingEncoding, String> {
    match s {
        "wrap" => Ok(HeadingEncoding::Wrap),
        "adjacency" => Ok(HeadingEncoding::Adjacency),
        "flow" => Ok(HeadingEncoding::Flow),
        _ => Err(format!("unknown heading encoding '{s}'")),
    }
}

fn mip_row(
    s: &Scenario,
    f: &Formulation,
    limit: f64,
    start: Option<&Plan>,
    seed: u64,
) -> Result<String, Box<dyn Error>> {
    let backend = BackendKind::Highs.backend();
    let mip_start = match start {
        Some(plan) => Some(MipStart::Full(f.encode(plan)?)),
        None => None,
    };
    let options = SolveOptions {
        time_limit: Some(Duration::from_secs_f64(limit)),
        mip_start,
        seed,
        ..SolveOptions::default()
    };
    let (cpu0, t0) = (cpu_seconds(), Instant::now());
    let r = backend.solve(&f.model, &options, &mut ())?;
    let wall = t0.elapsed().as_secs_f64();
    let cpu = cpu_seconds().zip(cpu0).map(|(a, b)| a - b);
    let verified = match r.x.as_deref() {
        Some(x) => {
            let plan = f.decode(s, x);
            if verify_plan(s, &plan, &VerifyOptions::default()).is_valid() {
                "yes"
            } else {
                "REJECTED"
            }
        }
        None => "–",
    };
    let fmt = |v: Option<f64>| v.map_or("–".to_string(), |v| format!("{v:.6}"));
    // Without a solution the report has no bound; the trace keeps the last one HiGHS reported.
    let bound = r.bound.map(|b| format!("{b:.6}")).unwrap_or_else(|| {
        r.trace
            .iter()
            .rev()
            .find_map(|p| p.bound)
            .map_or("–".to_string(), |b| format!("({b:.6})"))
    });
    Ok(format!(
        "{:?} | {} | {bound} | {} | {} | {wall:.1} | {} | {verified}",
        r.status,
        fmt(r.objective),
        r.gap
            .map_or("–".to_string(), |g| format!("{:.2} %", 100.0 * g)),
        r.nodes.map_or("–".to_string(), |n| n.to_string()),
        cpu.map_or("–".to_string(), |c| format!("{c:.1}")),
    ))
}

fn main() -> Result<(), Box<dyn Error>> {
    let mut args = std::env::args().skip(1);
    let (mut mip, mut repeat, mut chains) = (None, 1usize, vec![ChainMode::Free]);
    type Spec = (
        HeadingEncoding,
        DynamicsEncoding,
        ConeEncoding,
        HeadingBinaries,
    );
    let mut pairs: Option<Vec<Spec>> = None;
    let mut files = Vec::new();
    let mut start = None;
    let mut seeds = 1u64;
    let mut first_seed = 0u64;
    let mut reaches = vec![false];
    while let Some(a) = args.next() {
        match a.as_str() {
            "--start" => start = Some(Plan::from_file(args.next().ok_or("--start needs a plan")?)?),
            "--mip" => mip = Some(args.next().ok_or("--mip needs seconds")?.parse::<f64>()?),
            "--reach" => {
                reaches = match args.next().as_deref() {
                    Some("off") => vec![false],
                    Some("on") => vec![true],
                    Some("both") => vec![false, true],
                    other => return Err(format!("--reach off|on|both, got {other:?}").into()),
                }
            }
            "--first-seed" => {
                first_seed = args.next().ok_or("--first-seed needs a seed")?.parse()?
            }
            "--seeds" => seeds = args.next().ok_or("--seeds needs a count")?.parse()?,
            "--repeat" => repeat = args.next().ok_or("--repeat needs a count")?.parse()?,
            "--chain" => {
                chains = match args.next().as_deref() {
                    Some("free") => vec![ChainMode::Free],
                    Some("fixed") => vec![ChainMode::Fixed],
                    Some("both") => vec![ChainMode::Free, ChainMode::Fixed],
                    other => return Err(format!("--chain free|fixed|both, got {other:?}").into()),
                }
            }
            "--variants" => {
                let list = args.next().ok_or("--variants needs a list")?;
                let mut v = Vec::new();
                for item in list.split(',') {
                    let parts: Vec<&str> = item.split(':').collect();
                    if !(2..=4).contains(&parts.len()) {
                        return Err(format!(
                            "'{item}': expected HEADING:DYNAMICS[:CONE[:BINARIES]]"
                        )
                        .into());
                    }
                    let binaries = match parts.get(3) {
                        Some(c) => c.parse::<HeadingBinaries>()?,
                        None => HeadingBinaries::OneHot,
                    };
                    let cone = match parts.get(2) {
                        Some(c) => c.parse::<ConeEncoding>()?,
                        None => ConeEncoding::BigM,
                    };
                    v.push((parse_heading(parts[0])?, parts[1].parse()?, cone, binaries));
                }
                pairs = Some(v);
            }
            _ => files.push(PathBuf::from(a)),
        }
    }
    if files.is_empty() {
        let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios");
        for name in [
            "no_relay.toml",
            "one_relay_wall.toml",
            "open_far_target.toml",
            "three_relays.toml",
            "unreachable_target.toml",
            "paper_4x3.toml",
        ] {
            files.push(dir.join(name));
        }
    }
    let pairs = pairs.unwrap_or_else(|| {
        let mut v = Vec::new();
        for h in [
            HeadingEncoding::Wrap,
            HeadingEncoding::Adjacency,
            HeadingEncoding::Flow,
        ] {
            for d in DynamicsEncoding::ALL {
                v.push((h, d, ConeEncoding::BigM, HeadingBinaries::OneHot));
            }
        }
        v
    });
    let mut cases = Vec::new();
    for file in &files {
        let s = Scenario::from_file(file)?;
        for &chain in &chains {
            for &(heading, dynamics, cone, binaries) in &pairs {
                for &reach in &reaches {
                    let v = Variant {
                        chain,
                        heading,
                        dynamics,
                        cone,
                        binaries,
                        reach,
                    };
                    let f = formulate(&s, &v.options())?;
                    cases.push((s.clone(), v, f));
                }
            }
        }
    }
    println!("| scenario | formulation | columns | integer | rows | nonzeros | root LP bound |");
    println!("|---|---|---:|---:|---:|---:|---:|");
    let backend = BackendKind::Highs.backend();
    for (s, v, f) in &cases {
        let st = f.statistics().total;
        let lp = relaxed(&f.model)?;
        let r = backend.solve(&lp, &SolveOptions::default(), &mut ())?;
        let bound = r
            .objective
            .map_or_else(|| format!("{:?}", r.status), |o| format!("{o:.6}"));
        println!(
            "| {} | {} | {} | {} | {} | {} | {bound} |",
            s.name,
            v.label(),
            st.continuous + st.integer + st.binary,
            st.binary + st.integer,
            st.rows,
            st.nonzeros
        );
    }
    if let Some(limit) = mip {
        println!();
        println!("| round | seed | scenario | formulation | status | objective | bound | gap | nodes | wall s | CPU s | verified |");
        println!("|---:|---:|---|---|---|---:|---:|---:|---:|---:|---:|---|");
        for round in 1..=repeat {
            for seed in first_seed..first_seed + seeds {
                for (s, v, f) in &cases {
                    let plan = start.as_ref().filter(|p| p.scenario == s.name);
                    let row = mip_row(s, f, limit, plan, seed)?;
                    println!("| {round} | {seed} | {} | {} | {row} |", s.name, v.label());
                }
            }
        }
    }
    Ok(())
}

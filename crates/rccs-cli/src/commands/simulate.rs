//! `rccs simulate`: drives a plan with closed-loop unicycles (rccs-sim) and writes `sim.json`, `sim.md`, `tracking.svg`, `chain.svg` and, for Monte-Carlo runs, `error_histogram.svg`.

use crate::commands::{load_scenario, safe_dir_name};
use crate::exit::{CliError, Exit, OrExit};
use clap::Args;
use rccs::files::write_atomic;
use rccs::plan::Plan;
use rccs::render::{chain_svg, error_histogram_svg, tracking_svg};
use rccs::scenario::Scenario;
use rccs::sim::{simulate, Noise, SimError, SimOptions, SimReport};
use std::path::{Path, PathBuf};

/// Arguments of `rccs simulate`.
#[derive(Debug, Clone, Args)]
pub struct SimulateArgs {
    /// The scenario file (TOML) the plan was made for.
    #[arg(value_name = "SCENARIO")]
    pub scenario: PathBuf,
    /// The plan (`plan.json` as written by `rccs plan`).
    #[arg(value_name = "PLAN.json")]
    pub plan: PathBuf,
    /// Simulation settings.
    #[command(flatten)]
    pub sim: SimArgs,
    /// Output directory (default `out/<scenario name>/`).
    #[arg(long, short = 'o', value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// The simulation settings.
#[derive(Debug, Clone, Args)]
pub struct SimArgs {
    /// Gain K_p of the heading controller ω = K_p·wrap(ψ_ref − θ), 1/s (> 0).
    #[arg(long, value_name = "K", default_value_t = SimOptions::default().kp, allow_negative_numbers = true)]
    pub kp: f64,
    /// Saturation of the turning rate, rad/s (> 0; the Turtlebot3's 2.84).
    #[arg(long, value_name = "RAD_S", default_value_t = SimOptions::default().max_turn_rate, allow_negative_numbers = true)]
    pub max_turn_rate: f64,
    /// RK4 integration step, s (> 0).
    #[arg(long, value_name = "S", default_value_t = SimOptions::default().dt, allow_negative_numbers = true)]
    pub dt: f64,
    /// Disturbances: SPEED[,TURN] standard deviations of the speed (m/s) and of the turning rate
    /// (rad/s), each redrawn every 0.1 s (default none).
    #[arg(long, value_name = "SPEED[,TURN]", allow_negative_numbers = true)]
    pub noise: Option<String>,
    /// Number of runs (Monte Carlo with seeds SEED, SEED+1, …).
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub runs: usize,
    /// Seed of the disturbances.
    #[arg(long, value_name = "N", default_value_t = 0)]
    pub seed: u64,
}

impl SimArgs {
    /// The options these flags select, or a bad-input error naming the flag.
    pub fn options(&self) -> Result<SimOptions, CliError> {
        let noise = match &self.noise {
            None => Noise::default(),
            Some(text) => parse_noise(text).map_err(CliError::bad_input)?,
        };
        let o = SimOptions {
            kp: self.kp,
            max_turn_rate: self.max_turn_rate,
            dt: self.dt,
            noise,
            seed: self.seed,
            runs: self.runs,
            ..SimOptions::default()
        };
        o.validate().map_err(|e| option_error(&e))?;
        Ok(o)
    }
}

/// Parses `SPEED` or `SPEED,TURN` (finite numbers ≥ 0).
fn parse_noise(text: &str) -> Result<Noise, String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if parts.is_empty() || parts.len() > 2 {
        return Err(format!(
            "--noise: expected SPEED or SPEED,TURN (standard deviations in m/s and rad/s), got '{text}'"
        ));
    }
    let mut vals = [0.0; 2];
    for (slot, p) in vals.iter_mut().zip(&parts) {
        let v: f64 = p
            .parse()
            .map_err(|_| format!("--noise: '{p}' is not a number (in '{text}')"))?;
        if !(v.is_finite() && v >= 0.0) {
            return Err(format!(
                "--noise: standard deviations must be finite and >= 0, got {v}"
            ));
        }
        *slot = v;
    }
    Ok(Noise {
        speed_std: vals[0],
        turn_rate_std: vals[1],
        ..Noise::default()
    })
}

/// A simulation error for people: the flag of an option, the file and field of a plan.
fn option_error(e: &SimError) -> CliError {
    match e {
        SimError::Option { field, .. } => {
            let flag = match *field {
                "kp" => "--kp",
                "max_turn_rate" => "--max-turn-rate",
                "dt" => "--dt",
                "runs" => "--runs",
                f if f.starts_with("noise") => "--noise",
                f => f,
            };
            CliError::bad_input(format!("{flag}: {e}"))
        }
        SimError::PlanMismatch { .. } => CliError::bad_input(e),
    }
}

/// Every file `simulate` may write; stale copies from an earlier run are removed first.
pub const OUTPUT_FILES: [&str; 5] = [
    "sim.json",
    "sim.md",
    "tracking.svg",
    "chain.svg",
    "error_histogram.svg",
];

/// Writes one output file atomically ([`write_atomic`]: a temporary file renamed into place).
fn write_file(path: &Path, text: &str) -> Result<(), CliError> {
    write_atomic(path, text.as_bytes()).or_exit_with(Exit::Internal, || {
        format!("cannot write {}", path.display())
    })
}

/// Simulates `plan`, writes the files into `out` (which must exist) and prints a summary;
/// returns the report and the files written. `plan_file` names the plan in errors.
pub fn simulate_into(
    scenario: &Scenario,
    plan: &Plan,
    plan_file: &str,
    options: &SimOptions,
    out: &Path,
) -> Result<(SimReport, Vec<&'static str>), CliError> {
    for f in OUTPUT_FILES {
        let p = out.join(f);
        if p.is_file() {
            std::fs::remove_file(&p).or_exit_with(Exit::BadInput, || {
                format!("cannot replace {} from an earlier run", p.display())
            })?;
        }
    }
    let report = simulate(scenario, plan, options).map_err(|e| match e {
        SimError::PlanMismatch { .. } => CliError::bad_input(format!("{plan_file}: {e}")),
        other => option_error(&other),
    })?;
    write_file(&out.join("sim.json"), &report.to_json())?;
    write_file(&out.join("sim.md"), &report.to_markdown(scenario))?;
    let mut files = vec!["sim.json", "sim.md"];
    let mut problems = Vec::new();
    match tracking_svg(scenario, plan, &report) {
        Ok(svg) => {
            write_file(&out.join("tracking.svg"), &svg)?;
            files.push("tracking.svg");
        }
        Err(e) => problems.push(format!("cannot draw tracking.svg: {e}")),
    }
    match chain_svg(scenario, &report) {
        Ok(svg) => {
            write_file(&out.join("chain.svg"), &svg)?;
            files.push("chain.svg");
        }
        Err(e) => problems.push(format!("cannot draw chain.svg: {e}")),
    }
    if report.monte_carlo.is_some() {
        match error_histogram_svg(&report) {
            Ok(svg) => {
                write_file(&out.join("error_histogram.svg"), &svg)?;
                files.push("error_histogram.svg");
            }
            Err(e) => problems.push(format!("cannot draw error_histogram.svg: {e}")),
        }
    }
    print_summary(scenario, &report, out, &files);
    if !problems.is_empty() {
        return Err(CliError::internal(problems.join("; ")));
    }
    Ok((report, files))
}

fn print_summary(scenario: &Scenario, r: &SimReport, out: &Path, files: &[&str]) {
    let run = &r.first;
    println!(
        "{}: simulated {} s (K_p = {}, dt = {} s{}): max tracking error {:.4} m (paper, Gazebo: {} m)",
        scenario.name,
        run.duration_s,
        r.options.kp,
        r.options.dt,
        if r.options.runs > 1 {
            format!(", {} runs", r.options.runs)
        } else {
            String::new()
        },
        run.max_error_m,
        r.paper_max_tracking_error_m
    );
    println!(
        "  collisions {}, margin intrusions {}; chain held {:.1} % of the time, at {} of {} kT + Δt; longest rotation {} (Δt = {} s)",
        run.collisions.len(),
        run.margin_intrusions.len(),
        100.0 * run.chain.fraction_held,
        run.chain.at_kt_plus_dt.iter().filter(|&&b| b).count(),
        run.chain.at_kt_plus_dt.len(),
        run.max_rotation_time_s
            .map_or("–".to_string(), |t| format!("{t:.3} s")),
        r.rotation_delay_s
    );
    if let Some(mc) = &r.monte_carlo {
        println!(
            "  Monte Carlo: max error median {:.4} m, p95 {:.4} m, max {:.4} m; {} of {} runs with a collision",
            mc.max_error_m.median,
            mc.max_error_m.p95,
            mc.max_error_m.max,
            mc.runs_with_collisions,
            mc.runs.len()
        );
    }
    println!("  files    {}/{}", out.display(), files.join(", "));
}

/// Runs `rccs simulate`.
pub fn run(args: &SimulateArgs) -> Result<Exit, CliError> {
    let options = args.sim.options()?;
    let scenario = load_scenario(&args.scenario)?;
    let plan = Plan::from_file(&args.plan).or_exit(Exit::BadInput)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(safe_dir_name(&scenario.name)));
    std::fs::create_dir_all(&out).or_exit_with(Exit::BadInput, || {
        format!("cannot create the output directory {}", out.display())
    })?;
    simulate_into(
        &scenario,
        &plan,
        &args.plan.display().to_string(),
        &options,
        &out,
    )?;
    Ok(Exit::Success)
}

#[cfg(test)]
mod tests {
    use super::parse_noise;

    #[test]
    fn parses_noise() {
        let n = parse_noise("0.02").unwrap();
        assert_eq!((n.speed_std, n.turn_rate_std), (0.02, 0.0));
        let n = parse_noise("0.02, 0.1").unwrap();
        assert_eq!((n.speed_std, n.turn_rate_std), (0.02, 0.1));
        assert!(parse_noise("-0.1").unwrap_err().contains("--noise"));
        assert!(parse_noise("x").unwrap_err().contains("'x'"));
        assert!(parse_noise("1,2,3").is_err());
        assert!(parse_noise("nan").is_err());
    }
}

//! `rccs plan`: validate, formulate, solve (staged pipeline), decode, verify, and write the plan,
//! the reports and the figures.

use crate::args::{describe_formulation, FormulationArgs, SolverArgs};
use crate::commands::{load_scenario, pipeline_error, safe_dir_name};
use crate::exit::{CliError, Exit, OrExit};
use crate::interrupt::Interrupt;
use crate::progress::{stopping_note, Progress, ProgressMode};
use crate::report::{plan_markdown, PlanReport};
use clap::builder::TypedValueParser;
use clap::Args;
use rccs::backends::{BackendKind, SolveStatus};
use rccs::files::{remove_stale_temporaries, write_atomic};
use rccs::model::fmt::{num, opt_num, opt_pct};
use rccs::pipeline::receding::RecedingOptions;
use rccs::pipeline::{
    check_share, run_pipeline, DecompositionEncodings, PipelineOptions, PlanOutcome, PlanSettings,
    Strategy, ViolationRecord,
};
use rccs::plan::Plan;
use rccs::render::{headings_svg, snapshots_svg, trace_svg, trajectories_svg, RenderError};
use rccs::scenario::Scenario;
use rccs::verify::VerifyReport;
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::time::Duration;

/// Arguments of `rccs plan`.
#[derive(Debug, Clone, Args)]
pub struct PlanArgs {
    /// The scenario file (TOML).
    #[arg(value_name = "SCENARIO")]
    pub scenario: PathBuf,
    /// Solver settings.
    #[command(flatten)]
    pub solver: SolverArgs,
    /// plain: one solve of the full model; staged: a quick fixed-chain phase first, whose plan
    /// warm-starts the full model; feasibility_first: staged, preceded by the fixed-chain model
    /// with a zero objective (ends at its first plan, found much sooner), whose plan warm-starts
    /// the fixed-chain phase; probe_first: the full model first, and feasibility_first's phases
    /// only if it has no plan after the probe share of the limit; receding: the receding-horizon
    /// planner alone (windows of a few steps, the first ones committed); receding_first: the
    /// receding-horizon planner and a fixed-chain search (the whole restriction when N̄ is at
    /// most two windows, else fixed-chain windows) race for the first plan on two cores, then
    /// strategy horizon starts from it (a full model of at most 1000 binaries gets probe_first
    /// instead); horizon: feasibility at fixed horizons N from
    /// the earliest up, then the effort at the least feasible N, with the proof (which horizons
    /// are infeasible) in the report.
    #[arg(long, value_name = "S", default_value = "receding_first")]
    pub strategy: Strategy,
    /// The backend of the phases that only look for a first plan (the zero-objective fixed-chain
    /// model, the fixed-chain side of the first-plan race), e.g. `highs` with `--backend cbc`:
    /// its first plan, verified, is the MIP start of the backend's own phases, whose bound and
    /// gap are reported. Default: the --backend.
    #[arg(long, value_name = "B")]
    pub first_plan_backend: Option<BackendKind>,
    /// Receding horizon: the steps of a window.
    #[arg(long, value_name = "H", default_value_t = PipelineOptions::default().receding.window,
          value_parser = clap::value_parser!(u32).range(1..=1000).map(|v| v as usize))]
    pub receding_window: usize,
    /// Receding horizon: the steps committed from each window (at most the window's).
    #[arg(long, value_name = "C", default_value_t = PipelineOptions::default().receding.commit,
          value_parser = clap::value_parser!(u32).range(1..=1000).map(|v| v as usize))]
    pub receding_commit: usize,
    /// Receding horizon: let the plan run to N steps, past the scenario's N̄ (the one-shot MILP's
    /// size); such a plan is checked over all of its steps (`rccs verify --max-steps N`), and the
    /// bound reported is then at most N̄ + 1. Default: N̄.
    #[arg(long, value_name = "N",
          value_parser = clap::value_parser!(u32).range(1..=100_000).map(|v| v as usize))]
    pub max_steps: Option<usize>,
    /// Receding horizon: the longest a window's solve may run (seconds, > 0).
    #[arg(long, value_name = "S",
          default_value_t = PipelineOptions::default().receding.window_time_limit.as_secs_f64())]
    pub receding_window_time: f64,
    /// Receding horizon: the relative gap at which a window's solve stops (>= 0).
    #[arg(long, value_name = "G", default_value_t = PipelineOptions::default().receding.window_gap)]
    pub receding_gap: f64,
    /// probe_first: the share of the time limit (at least 1 s) the full model may run without a
    /// plan before the restricted phases take over. In (0, 1).
    #[arg(long, value_name = "F", default_value_t = PipelineOptions::default().probe_share)]
    pub probe_share: f64,
    /// Staged strategies: run the restricted phases as N single-threaded solves side by side with seeds
    /// SEED, SEED+1, … (the first plan's time varies much with the seed); 2 uses both cores of a
    /// 2-core machine.
    #[arg(long, value_name = "N", default_value_t = 1,
          value_parser = clap::value_parser!(u32).range(1..=64))]
    pub portfolio: u32,
    /// Strategy horizon: solves side by side in the split of the least feasible horizon by visit
    /// schedule (each single-threaded). Default: the machine's cores.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=256))]
    pub workers: Option<u32>,
    /// Encodings of the horizon decomposition's models (strategy horizon, and receding_first on
    /// models of more than 1000 binaries): tight (heading flow, dynamics hull; where the bound is
    /// proven they pay) or requested (the formulation as given). Default: requested when
    /// --heading, --dynamics or the scenario's `[formulation]` chose encodings, else tight.
    #[arg(long, value_name = "ENC")]
    pub decomposition: Option<DecompositionEncodings>,
    /// Staged strategies: the share of the time limit after which the fixed-chain phase hands its
    /// plan to the full model (once it has one); the rest goes to the full model, whose bound is
    /// the one reported. In (0, 1).
    #[arg(long, value_name = "F", default_value_t = PipelineOptions::default().restricted_share)]
    pub restricted_share: f64,
    /// Formulation choices.
    #[command(flatten)]
    pub formulation: FormulationArgs,
    /// Output directory (default `out/<scenario name>/`).
    #[arg(long, short = 'o', value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Also write every model handed to the solver (each phase's, receding window's and
    /// decomposition item's) as free MPS into DIR, numbered in the order the solves start: solve
    /// one with `rccs solve-mps`, or compare backends on all with `scripts/cross-check-models.py
    /// DIR`. MIP starts and cutoffs are not written.
    #[arg(long, value_name = "DIR")]
    pub write_models: Option<PathBuf>,
    /// Print only the final summary (no live progress).
    #[arg(long, short = 'q')]
    pub quiet: bool,
    /// Also simulate the verified plan (`rccs simulate` with its defaults: K_p = 6.5, dt = 5 ms,
    /// no noise) and write its files into the same directory.
    #[arg(long)]
    pub simulate: bool,
    /// Seconds between progress lines when stdout is not a terminal.
    #[arg(long, value_name = "S", default_value_t = 5.0, hide = true)]
    pub progress_interval: f64,
}

/// Every file `plan` may write. Before solving, the copies an earlier run left in the output
/// directory (and the temporary files of a run killed while writing) are removed, so the
/// directory never mixes two runs; each file is then written atomically, `report.json` last.
const OUTPUT_FILES: [&str; 9] = [
    "plan.json",
    "plan.csv",
    "plan.rejected.json",
    "report.json",
    "report.md",
    "trajectories.svg",
    "snapshots.svg",
    "headings.svg",
    "trace.svg",
];

/// The figures of a verified plan: file, title, renderer.
type Renderer = fn(&Scenario, &Plan) -> Result<String, RenderError>;
const FIGURES: [(&str, &str, Renderer); 3] = [
    ("trajectories.svg", "Trajectories", trajectories_svg),
    ("snapshots.svg", "Snapshots per step", snapshots_svg),
    ("headings.svg", "Headings over time", headings_svg),
];

/// `plan.rejected.json`: the plan a backend returned and why the verifier rejected it.
#[derive(Serialize)]
struct RejectedPlan<'a> {
    verified: bool,
    note: &'static str,
    recomputed_objective: f64,
    violations: Vec<ViolationRecord>,
    plan: &'a Plan,
}

/// Writes one output file atomically ([`write_atomic`]: a temporary file renamed into place).
fn write_file(path: &Path, text: &str) -> Result<(), CliError> {
    write_atomic(path, text.as_bytes()).or_exit_with(Exit::Internal, || {
        format!("cannot write {}", path.display())
    })
}

/// A share of the time limit ([`check_share`]); the error names the flag.
fn share_flag(flag: &str, value: f64) -> Result<(), CliError> {
    check_share(value).map_err(|e| CliError::bad_input(format!("{flag} {e}")))
}

/// Runs `rccs plan`.
pub fn run(args: &PlanArgs) -> Result<Exit, CliError> {
    share_flag("--restricted-share", args.restricted_share)?;
    share_flag("--probe-share", args.probe_share)?;
    args.solver.check_limits().map_err(CliError::bad_input)?;
    if args.receding_commit > args.receding_window {
        return Err(CliError::bad_input(format!(
            "--receding-commit {} exceeds --receding-window {}",
            args.receding_commit, args.receding_window
        )));
    }
    if !(args.receding_window_time.is_finite() && args.receding_window_time > 0.0) {
        return Err(CliError::bad_input(format!(
            "--receding-window-time must be a positive number of seconds, got {}",
            args.receding_window_time
        )));
    }
    if !(args.receding_gap.is_finite() && args.receding_gap >= 0.0) {
        return Err(CliError::bad_input(format!(
            "--receding-gap must be a finite number >= 0, got {}",
            args.receding_gap
        )));
    }
    let scenario = load_scenario(&args.scenario)?;
    let formulation = args.formulation.options(&scenario);
    formulation.validate().or_exit(Exit::BadInput)?;
    let defaults = PipelineOptions::default();
    let options = PipelineOptions {
        backend: args.solver.backend,
        first_plan_backend: args.first_plan_backend,
        time_limit: args.solver.time_limit,
        relative_gap: args.solver.gap,
        threads: args.solver.threads as usize,
        seed: args.solver.seed,
        formulation,
        strategy: args.strategy,
        restricted_portfolio: args.portfolio as usize,
        workers: args.workers.map_or(defaults.workers, |w| w as usize),
        decomposition: args.decomposition.unwrap_or(
            if args.formulation.chooses_encodings(&scenario) {
                DecompositionEncodings::Requested
            } else {
                DecompositionEncodings::Tight
            },
        ),
        restricted_share: args.restricted_share,
        probe_share: args.probe_share,
        verbosity: args.solver.solver_log,
        receding: RecedingOptions {
            window: args.receding_window,
            commit: args.receding_commit,
            longest_window: defaults.receding.longest_window.max(args.receding_window),
            max_steps: args.max_steps,
            window_time_limit: std::time::Duration::from_secs_f64(args.receding_window_time),
            window_gap: args.receding_gap,
            ..defaults.receding
        },
        node_limit: args.solver.node_limit,
        memory_limit: args.solver.memory_limit,
        model_limit: args.formulation.model_limit,
        write_models: args.write_models.clone(),
        ..defaults
    };
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(safe_dir_name(&scenario.name)));
    // Fail before solving if the results could not be written.
    std::fs::create_dir_all(&out).or_exit_with(Exit::BadInput, || {
        format!("cannot create the output directory {}", out.display())
    })?;
    if let Some(dir) = &args.write_models {
        std::fs::create_dir_all(dir).or_exit_with(Exit::BadInput, || {
            format!(
                "--write-models: cannot create the directory {}",
                dir.display()
            )
        })?;
    }
    clear_earlier_run(&out)?;

    let mode = ProgressMode::detect(args.quiet);
    if mode != ProgressMode::Quiet {
        println!(
            "planning {} ({}): {} agents, {} obstacles, {} targets, N̄ = {}; backend {}{}, time limit {} s, strategy {}, {}{}",
            scenario.name,
            args.scenario.display(),
            scenario.n_agents(),
            scenario.obstacles.len(),
            scenario.targets.len(),
            scenario.params.max_horizon,
            args.solver.backend,
            options
                .distinct_first_plan_backend()
                .map_or(String::new(), |k| format!(" (first plans: {k})")),
            num(args.solver.time_limit.as_secs_f64(), 3),
            match (args.strategy, args.portfolio) {
                (s, n) if s.is_staged() && n > 1 =>
                    format!("{s} (restricted phases: {n} seeds side by side)"),
                (s, _) => s.to_string(),
            },
            describe_formulation(&formulation),
            if matches!(args.strategy, Strategy::Horizon | Strategy::RecedingFirst) {
                format!("; decomposition {}", options.decomposition)
            } else {
                String::new()
            },
        );
    }
    let interval = Duration::try_from_secs_f64(args.progress_interval.max(0.05))
        .unwrap_or(Duration::from_secs(5));
    let interrupt = Interrupt::install(mode == ProgressMode::Quiet).map_err(CliError::internal)?;
    let mut progress = Progress::start(mode, interval, true);
    progress.watch_interrupts(
        interrupt.clone(),
        stopping_note(waiting_note(args).as_deref()),
    );
    let result = run_pipeline(&scenario, &options, &mut progress);
    progress.finish();
    let outcome = result.map_err(|e| pipeline_error(e, &args.scenario))?;

    let settings = PlanSettings::new(&scenario.name, &options);
    let scenario_file = args.scenario.display().to_string();
    let exit = write_outputs(&scenario, &outcome, &settings, scenario_file, &out)?;
    if let (true, Some(plan)) = (args.simulate, &outcome.plan) {
        let options = rccs::sim::SimOptions::default();
        crate::commands::simulate::simulate_into(&scenario, plan, "plan.json", &options, &out)?;
    }
    // Interrupted without a verified plan: 130, as the shell reports a command Ctrl-C ended.
    Ok(match exit {
        Exit::NoPlan if interrupt.requested() => Exit::Interrupted,
        other => other,
    })
}

/// What an interrupted run still waits for, on a backend that cannot stop a running solve.
fn waiting_note(args: &PlanArgs) -> Option<String> {
    let backend = args.solver.backend;
    (!backend.capabilities().stops_on_request).then(|| {
        format!(
            "{backend} cannot stop a running solve, waiting for the current phase to end (at most the {} s time limit)",
            num(args.solver.time_limit.as_secs_f64(), 3)
        )
    })
}

/// Removes the files of an earlier run from `out` ([`OUTPUT_FILES`] and those of
/// `--simulate`) and the temporary files of a run killed while writing them.
fn clear_earlier_run(out: &Path) -> Result<(), CliError> {
    let sim_files = &crate::commands::simulate::OUTPUT_FILES;
    for f in OUTPUT_FILES.iter().chain(sim_files) {
        let p = out.join(f);
        if p.is_file() {
            std::fs::remove_file(&p).or_exit_with(Exit::BadInput, || {
                format!("cannot replace {} from an earlier run", p.display())
            })?;
        }
    }
    let all: Vec<&str> = OUTPUT_FILES.iter().chain(sim_files).copied().collect();
    remove_stale_temporaries(out, &all).or_exit_with(Exit::BadInput, || {
        format!("cannot clear the temporary files in {}", out.display())
    })?;
    Ok(())
}

/// Writes every output file, prints the summary and picks the exit code.
fn write_outputs(
    scenario: &Scenario,
    outcome: &PlanOutcome,
    settings: &PlanSettings,
    scenario_file: String,
    out: &Path,
) -> Result<Exit, CliError> {
    let mut files: Vec<String> = Vec::new();
    let mut figures: Vec<(&str, &str)> = Vec::new();
    let mut problems: Vec<String> = Vec::new();

    if let Some(plan) = &outcome.plan {
        plan.write_json(out.join("plan.json"))
            .or_exit(Exit::Internal)?;
        plan.write_csv(out.join("plan.csv"))
            .or_exit(Exit::Internal)?;
        files.extend(["plan.json".to_string(), "plan.csv".to_string()]);
        for (file, title, render) in FIGURES {
            match render(scenario, plan) {
                Ok(svg) => {
                    write_file(&out.join(file), &svg)?;
                    files.push(file.to_string());
                    figures.push((file, title));
                }
                Err(e) => problems.push(format!("cannot draw {file}: {e}")),
            }
        }
    }
    if let Some((plan, report)) = &outcome.rejected {
        write_rejected(&out.join("plan.rejected.json"), plan, report)?;
        files.push("plan.rejected.json".to_string());
    }
    let samples: Vec<_> = outcome
        .trace
        .iter()
        .map(|p| (p.time_s, p.incumbent, p.bound))
        .collect();
    let title = format!("{} — {}", scenario.name, outcome.backend);
    let trace_written = match trace_svg(&samples, &title) {
        Ok(svg) => {
            write_file(&out.join("trace.svg"), &svg)?;
            files.push("trace.svg".to_string());
            true
        }
        // Nothing to draw (no incumbent, no bound): not a failure.
        Err(RenderError::EmptyTrace) => false,
        Err(e) => {
            problems.push(format!("cannot draw trace.svg: {e}"));
            false
        }
    };
    files.extend(["report.json".to_string(), "report.md".to_string()]);
    let report = PlanReport::new(outcome, settings, scenario_file, files);
    let md = plan_markdown(
        &report,
        scenario,
        outcome.plan.as_ref(),
        &figures,
        trace_written,
    );
    write_file(&out.join("report.md"), &md)?;
    // Last: the report lists the files of the run, so it is only there once they all are.
    write_file(&out.join("report.json"), &report.to_json())?;

    print_summary(outcome, settings, out, &figures, trace_written);

    for p in &problems {
        eprintln!("error: {p}");
    }
    if outcome.plan.is_some() {
        if let Some((_, r)) = &outcome.rejected {
            eprintln!(
                "warning: a later solve returned a plan that failed verification ({} violation(s), see {}); the verified plan was kept",
                r.violations.len(),
                out.join("plan.rejected.json").display()
            );
        }
        return Ok(if problems.is_empty() {
            Exit::Success
        } else {
            Exit::Internal
        });
    }
    if let Some((_, r)) = &outcome.rejected {
        let mut msg = format!(
            "the solver's plan failed verification with {} violation(s); it was written to {}, not as plan.json",
            r.violations.len(),
            out.join("plan.rejected.json").display()
        );
        for v in r.violations.iter().take(10) {
            msg.push_str(&format!("\n  {v}"));
        }
        if r.violations.len() > 10 {
            msg.push_str(&format!("\n  ... and {} more", r.violations.len() - 10));
        }
        return Err(CliError::internal(msg));
    }
    Ok(Exit::NoPlan)
}

fn write_rejected(path: &Path, plan: &Plan, report: &VerifyReport) -> Result<(), CliError> {
    let doc = RejectedPlan {
        verified: false,
        note: "this plan FAILED verification; it is not a valid plan",
        recomputed_objective: report.recomputed_objective,
        violations: ViolationRecord::list(report),
        plan,
    };
    let text = serde_json::to_string_pretty(&doc).or_exit(Exit::Internal)?;
    write_file(path, &text)
}

/// The final summary (printed even with `--quiet`): result, where the files and figures are.
fn print_summary(
    outcome: &PlanOutcome,
    settings: &PlanSettings,
    out: &Path,
    figures: &[(&str, &str)],
    trace_written: bool,
) {
    let dir = out.display();
    let head = match (outcome.verified, outcome.horizon, outcome.mission_time_s) {
        (true, Some(n), Some(t)) => format!(
            "{} plan, objective {} (bound {}, gap {}), N = {n} steps ({} s), verified",
            outcome.status,
            opt_num(outcome.objective, 6),
            opt_num(outcome.bound, 6),
            opt_pct(outcome.gap),
            num(t, 3)
        ),
        _ if outcome.has_rejected_plan() => format!(
            "{}: the solver's plan FAILED verification ({} violation(s))",
            outcome.status,
            outcome.violations.len()
        ),
        _ => format!("{}: no plan", outcome.status),
    };
    let stopped = outcome
        .stop_reason
        .map_or(String::new(), |r| format!(" (stopped: {r})"));
    println!("{}: {head}{stopped}", settings.scenario);
    let phases: Vec<String> = outcome
        .phases
        .iter()
        .map(|p| {
            // A phase on another backend (the first-plan backend) says which.
            let on = if p.report.backend == outcome.backend {
                String::new()
            } else {
                format!(" on {}", p.report.backend)
            };
            format!(
                "{}{on} {} in {} s",
                p.name,
                p.report.status,
                num(p.report.time_s, 2)
            )
        })
        .collect();
    println!(
        "  {} in {} s{}{}; phases: {}",
        outcome.backend,
        num(outcome.time_s, 2),
        outcome.time_to_first_s.map_or(String::new(), |t| format!(
            " (first verified plan after {} s)",
            num(t, 2)
        )),
        outcome
            .nodes
            .map_or(String::new(), |n| format!(", {n} nodes")),
        if phases.is_empty() {
            "none".to_string()
        } else {
            phases.join(", ")
        }
    );
    if outcome.verified {
        println!("  plan     {dir}/plan.json, plan.csv");
    } else if outcome.status == SolveStatus::NoSolution
        && settings.first_plan_backend.is_none()
        && settings.backend != "highs"
        && "highs".parse::<BackendKind>().is_ok()
    {
        println!(
            "  hint     --first-plan-backend highs starts {} from HiGHS's first plan",
            settings.backend
        );
    }
    if outcome.has_rejected_plan() {
        println!("  rejected {dir}/plan.rejected.json");
    }
    println!("  report   {dir}/report.md, report.json");
    let mut figs: Vec<&str> = figures.iter().map(|(f, _)| *f).collect();
    if trace_written {
        figs.push("trace.svg");
    }
    if !figs.is_empty() {
        println!("  figures  {dir}/{}", figs.join(", "));
    }
}

//! The solve reports `rccs` writes: `report.json` (machines) and `report.md` (people) for `plan`,
//! and the JSON of `solve-mps --json`.
//!
//! Figures a backend or the pipeline cannot give are `null` in JSON and `–` in Markdown, never
//! invented. Non-finite numbers (an infinite gap) are written as `null` too.

use crate::args::describe_formulation;
use rccs::backends::{SolveReport, SolveStatus};
use rccs::ir::ModelStatistics;
use rccs::model::fmt::{num, opt_num, opt_pct};
use rccs::pipeline::horizon::{GroupBound, HorizonProof};
use rccs::pipeline::{IncumbentRecord, PlanOutcome, PlanSettings, Strategy};
use rccs::plan::Plan;
use rccs::scenario::Scenario;
use serde::Serialize;
use std::fmt::Write as _;

pub use rccs::pipeline::ModelSummary;

fn finite(v: Option<f64>) -> Option<f64> {
    v.filter(|x| x.is_finite())
}

/// `report.json` of `rccs plan`: the pipeline's [`PlanOutcome`] (its keys at the top level: `status`,
/// `objective`, `bound`, `gap`, `nodes`, `time_s`, `time_to_first_s`, `horizon`, `verified`,
/// `backend`, `model`, `phases`, `incumbents`, `trace`, `violations`, ...), the [`PlanSettings`]
/// it ran with (`settings`), and what only the CLI knows: the scenario file, the files written and
/// the version.
#[derive(Debug, Clone, Serialize)]
pub struct PlanReport<'a> {
    /// The outcome, flattened into the report.
    #[serde(flatten)]
    pub outcome: &'a PlanOutcome,
    /// The settings of the run.
    pub settings: &'a PlanSettings,
    /// Scenario file as given.
    pub scenario_file: String,
    /// The files written next to this report.
    pub files: Vec<String>,
    /// rccs version.
    pub rccs_version: &'static str,
}

impl<'a> PlanReport<'a> {
    /// The report of a pipeline outcome.
    pub fn new(
        outcome: &'a PlanOutcome,
        settings: &'a PlanSettings,
        scenario_file: String,
        files: Vec<String>,
    ) -> PlanReport<'a> {
        PlanReport {
            outcome,
            settings,
            scenario_file,
            files,
            rccs_version: env!("CARGO_PKG_VERSION"),
        }
    }

    /// The report as pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_else(|e| format!("{{\"error\":\"{e}\"}}"))
    }
}

/// The per-family statistics as a Markdown table.
pub fn statistics_table(model: &ModelSummary) -> String {
    let mut s = String::from(
        "| family | continuous | integer | binary | rows | nonzeros | big-M rows |\n|---|---:|---:|---:|---:|---:|---:|\n",
    );
    for f in &model.families {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} |",
            f.family, f.continuous, f.integer, f.binary, f.rows, f.nonzeros, f.big_m_rows
        );
    }
    let _ = writeln!(
        s,
        "| **total** | **{}** | **{}** | **{}** | **{}** | **{}** | **{}** |",
        model.continuous,
        model.integers,
        model.binaries,
        model.rows,
        model.nonzeros,
        model.big_m_rows
    );
    s
}

/// The scenario's label of agent `i` (`base`, `relays[r]`, `leader`), or `agent i` if unknown.
fn agent_label(scenario: &Scenario, i: usize) -> String {
    if i < scenario.n_agents() {
        scenario.agent_label(i)
    } else {
        format!("agent {i}")
    }
}

/// The `### Horizon proof` section of strategy `horizon`: every group of horizons, how it was
/// settled, and the combined bound.
fn horizon_proof_markdown(proof: &HorizonProof) -> String {
    let mut s = String::new();
    let infeasible = proof.infeasible_horizons();
    let _ =
        writeln!(
        s,
        "\n### Horizon proof\n\nHorizons N in [{}, {}] (the earliest from the targets' reach); \
         least effort over the column bounds {}. Proven infeasible: {}. The bound is the least \
         of the groups' bounds (+∞ for an infeasible group, at least N_from + least effort for \
         the others): **{}**.\n",
        proof.earliest,
        proof.max_horizon,
        num(proof.effort_lower_bound, 6),
        if infeasible.is_empty() {
            "none".to_string()
        } else {
            infeasible
                .iter()
                .map(|n| format!("N = {n}"))
                .collect::<Vec<_>>()
                .join(", ")
        },
        proof.bound.map_or("+∞ (no plan exists)".to_string(), |b| num(b, 6)),
    );
    s.push_str("| horizons | settled by | status | bound | nodes | at [s] |\n|---|---|---|---:|---:|---:|\n");
    for g in &proof.groups {
        let range = if g.from == g.to {
            format!("N = {}", g.from)
        } else {
            format!("N = {}..{}", g.from, g.to)
        };
        let bound = match g.bound {
            GroupBound::Infeasible => "+∞ (infeasible)".to_string(),
            GroupBound::Solved(_) | GroupBound::Unsolved => {
                num(g.lower_bound(proof.effort_lower_bound), 6)
            }
        };
        let _ = writeln!(
            s,
            "| {range} | {} | {} | {bound} | {} | {} |",
            g.phase,
            g.status.map_or("–".to_string(), |st| st.to_string()),
            g.nodes.map_or("–".into(), |n| n.to_string()),
            num(g.time_s, 2),
        );
    }
    if !proof.schedules.is_empty() {
        let _ = writeln!(
            s,
            "\nThe least feasible horizon split by visit schedule (the visit step of each target; \
             a schedule whose latest visit is earlier belongs to a shorter, infeasible horizon, and \
             one whose targets lie farther apart than the leader drives between their steps is not \
             listed). Its group's bound is the least schedule bound; a schedule solved under a cutoff \
             and ended infeasible has no plan better than that cutoff.\n\n\
             | visits | status | cutoff | objective | bound | nodes |\n|---|---|---:|---:|---:|---:|"
        );
        for r in &proof.schedules {
            let visits = r
                .visits
                .iter()
                .map(|v| v.to_string())
                .collect::<Vec<_>>()
                .join(", ");
            let bound = match r.bound {
                GroupBound::Infeasible => "+∞ (infeasible)".to_string(),
                GroupBound::Solved(b) => num(b, 6),
                GroupBound::Unsolved => "– (not settled)".to_string(),
            };
            let _ = writeln!(
                s,
                "| ({visits}) | {} | {} | {} | {bound} | {} |",
                r.status.map_or("not run".to_string(), |st| st.to_string()),
                opt_num(r.cutoff, 6),
                opt_num(r.objective, 6),
                r.nodes.map_or("–".into(), |n| n.to_string()),
            );
        }
    }
    s
}

/// `report.md` of `rccs plan`: the same facts as `report.json`, for people.
pub fn plan_markdown(
    report: &PlanReport<'_>,
    scenario: &Scenario,
    plan: Option<&Plan>,
    figures: &[(&str, &str)],
    trace_written: bool,
) -> String {
    let outcome = report.outcome;
    let settings = report.settings;
    let mut s = String::new();
    let _ = writeln!(s, "# rccs plan: {}\n", settings.scenario);
    let verdict = if outcome.verified {
        "a verified plan was written to [`plan.json`](plan.json) ([`plan.csv`](plan.csv))"
    } else if outcome.has_rejected_plan() {
        "the backend's plan FAILED verification; it is in [`plan.rejected.json`](plan.rejected.json), no `plan.json` was written"
    } else {
        "no plan was found"
    };
    let _ = writeln!(s, "Status **{}**: {verdict}.\n", outcome.status);

    s.push_str("## Result\n\n| | |\n|---|---|\n");
    let rows: Vec<(&str, String)> = vec![
        ("status", outcome.status.to_string()),
        (
            "stopped early",
            outcome.stop_reason.map_or("no".into(), |r| r.to_string()),
        ),
        ("objective", opt_num(outcome.objective, 6)),
        ("dual bound", opt_num(outcome.bound, 6)),
        ("gap", opt_pct(outcome.gap)),
        (
            "mission horizon N",
            match (outcome.horizon, outcome.mission_time_s) {
                (Some(n), Some(t)) => format!("{n} steps ({} s)", num(t, 3)),
                _ => "–".to_string(),
            },
        ),
        (
            "target visits (step per target)",
            outcome
                .target_visits
                .as_ref()
                .map_or("–".to_string(), |v| format!("{v:?}")),
        ),
        ("verified", outcome.verified.to_string()),
        ("nodes", outcome.nodes.map_or("–".into(), |n| n.to_string())),
        ("wall time", format!("{} s", num(outcome.time_s, 2))),
        (
            "time to first verified plan",
            outcome
                .time_to_first_s
                .map_or("–".into(), |t| format!("{} s", num(t, 2))),
        ),
        ("backend", outcome.backend.clone()),
    ];
    for (k, v) in rows {
        let _ = writeln!(s, "| {k} | {v} |");
    }

    s.push_str("\n## Inputs\n\n| | |\n|---|---|\n");
    let _ = writeln!(
        s,
        "| scenario | {} (`{}`) |",
        settings.scenario, report.scenario_file
    );
    let _ = writeln!(s, "| time limit | {} s |", num(settings.time_limit_s, 3));
    let _ = writeln!(s, "| relative gap | {} |", settings.relative_gap);
    let _ = writeln!(s, "| strategy | {} |", settings.strategy.as_str());
    if settings.strategy == Strategy::ProbeFirst {
        let _ = writeln!(
            s,
            "| probe | the full model first; the restricted phases only if it has no plan after {} % of the limit (at least {} s) |",
            num(100.0 * settings.probe_share, 3),
            num(settings.probe_at_least_s, 3)
        );
    }
    if settings.strategy.is_staged() {
        let _ = writeln!(
            s,
            "| fixed-chain hand-over | after {} % of the limit (once it has a plan) |",
            num(100.0 * settings.restricted_share, 3)
        );
    }
    if let Some(first) = &settings.first_plan_backend {
        let _ = writeln!(
            s,
            "| first-plan backend | {first} (the first-plan phases; its plan is the MIP start of the {} phases) |",
            settings.backend
        );
    }
    if settings.strategy.is_staged() && settings.restricted_portfolio > 1 {
        let _ = writeln!(
            s,
            "| restricted-phase portfolio | {} solves side by side (seeds {}–{}) |",
            settings.restricted_portfolio,
            settings.seed,
            settings.seed + settings.restricted_portfolio as u64 - 1
        );
    }
    let _ = writeln!(
        s,
        "| formulation | {} |",
        describe_formulation(&settings.formulation)
    );
    // Only runs that decomposed by horizon built models with these encodings.
    if let Some(d) = settings
        .decomposition
        .filter(|_| outcome.horizon_proof.is_some())
    {
        let _ = writeln!(
            s,
            "| decomposition encodings | {} ({}) |",
            d,
            describe_formulation(&d.apply(&settings.formulation))
        );
    }
    let _ = writeln!(
        s,
        "| threads, seed, workers | {}, {}, {} |",
        settings.threads, settings.seed, settings.workers
    );

    s.push_str("\n## Solve trace\n\n");
    if trace_written {
        s.push_str("![incumbent and dual bound over time](trace.svg)\n\n");
    } else {
        s.push_str("No incumbent and no bound were reported, so there is no trace chart.\n\n");
    }

    s.push_str("### Phases\n\n| phase | start [s] | MIP start | status | objective | bound | gap | nodes | time [s] | verified |\n|---|---:|---|---|---:|---:|---:|---:|---:|---|\n");
    for p in &outcome.phases {
        let r = &p.report;
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            p.name,
            num(p.start_s, 2),
            if p.mip_start { "yes" } else { "no" },
            r.status,
            opt_num(r.objective, 6),
            opt_num(r.bound, 6),
            opt_pct(r.gap),
            r.nodes.map_or("–".into(), |n| n.to_string()),
            num(r.time_s, 2),
            p.verified.map_or("–".into(), |v| v.to_string()),
        );
    }

    if let Some(proof) = &outcome.horizon_proof {
        s.push_str(&horizon_proof_markdown(proof));
    }

    s.push_str("\n### Incumbents\n\n");
    if outcome.incumbents.is_empty() {
        s.push_str("None.\n");
    } else {
        s.push_str("| time [s] | objective | found by phase |\n|---:|---:|---|\n");
        for i in &outcome.incumbents {
            let _ = writeln!(
                s,
                "| {} | {} | {} |",
                num(i.time_s, 3),
                num(i.objective, 6),
                i.phase
            );
        }
    }

    if let Some(plan) = plan {
        if !figures.is_empty() {
            s.push_str("\n## Figures\n\n");
            for (file, title) in figures {
                let _ = writeln!(s, "### {title}\n\n![{title}]({file})\n");
            }
        }
        s.push_str("## Links per step\n\n| step | links (transmitter → receiver) |\n|---:|---|\n");
        for (k, links) in plan.links.iter().enumerate() {
            let l: Vec<String> = links
                .iter()
                .map(|l| {
                    format!(
                        "{} → {}",
                        agent_label(scenario, l.from),
                        agent_label(scenario, l.to)
                    )
                })
                .collect();
            let _ = writeln!(s, "| {k} | {} |", l.join(", "));
        }
    }

    if !outcome.violations.is_empty() {
        s.push_str("\n## Violations of the rejected plan\n\n");
        for v in &outcome.violations {
            let mut where_ = String::new();
            if let Some(a) = v.agent {
                let _ = write!(where_, " agent {a}");
            }
            if let Some(k) = v.step {
                let _ = write!(where_, " step {k}");
            }
            let _ = writeln!(s, "- `{}`{where_}: {}", v.kind, v.message);
        }
    }

    s.push_str("\n## Model statistics (full model, per constraint family)\n\n");
    s.push_str(&statistics_table(&outcome.model));
    s
}

/// The JSON of `rccs solve-mps --json`.
#[derive(Debug, Clone, Serialize)]
pub struct MpsReport {
    /// optimal | feasible | infeasible | unbounded | no_solution.
    pub status: SolveStatus,
    /// Objective (model sense, constant included).
    pub objective: Option<f64>,
    /// Dual bound.
    pub bound: Option<f64>,
    /// Relative gap.
    pub gap: Option<f64>,
    /// Nodes.
    pub nodes: Option<u64>,
    /// Wall time [s].
    pub time_s: f64,
    /// Seconds until the first incumbent.
    pub time_to_first_s: Option<f64>,
    /// Backend name.
    pub backend: String,
    /// Model size.
    pub model: ModelSummary,
    /// Incumbents over time (phase `solve`).
    pub incumbents: Vec<IncumbentRecord>,
    /// Incumbent and bound over time.
    pub trace: Vec<rccs::backends::TracePoint>,
    /// The MPS file as given.
    pub file: String,
    /// Model name (from `NAME`).
    pub name: String,
    /// Time limit [s].
    pub time_limit_s: f64,
    /// Requested relative gap.
    pub relative_gap: f64,
    /// Threads.
    pub threads: usize,
    /// Seed.
    pub seed: u64,
    /// rccs version.
    pub rccs_version: &'static str,
}

impl MpsReport {
    /// The report of one solve of an MPS model.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        report: &SolveReport,
        stats: &ModelStatistics,
        file: String,
        name: String,
        time_limit_s: f64,
        relative_gap: f64,
        threads: usize,
        seed: u64,
    ) -> MpsReport {
        let mut incumbents: Vec<IncumbentRecord> = Vec::new();
        for t in &report.trace {
            if let Some(o) = t.incumbent {
                if incumbents.last().is_none_or(|l| l.objective != o) {
                    incumbents.push(IncumbentRecord {
                        time_s: t.time_s,
                        objective: o,
                        phase: "solve".to_string(),
                    });
                }
            }
        }
        MpsReport {
            status: report.status,
            objective: finite(report.objective),
            bound: finite(report.bound),
            gap: finite(report.gap),
            nodes: report.nodes,
            time_s: report.time_s,
            time_to_first_s: report.time_to_first_s,
            backend: report.backend.clone(),
            model: ModelSummary::new(stats),
            incumbents,
            trace: report.trace.clone(),
            file,
            name,
            time_limit_s,
            relative_gap,
            threads,
            seed,
            rccs_version: env!("CARGO_PKG_VERSION"),
        }
    }

    /// The report as pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_else(|e| format!("{{\"error\":\"{e}\"}}"))
    }
}

//! `summary.md`: the machine and date, then per scenario one table backend × variant (× formulation).
//!
//! Per cell (scenario, formulation, variant, backend) over its repetitions: median [min–max] of the
//! time to the first incumbent and to the first verified plan, the gap at 10/60/120/300 s read
//! off the trace ("—" beyond the run's limit), the final statuses, the objective and the nodes.
//! Ratios against HiGHS are paired: for each repetition the backend's figure divided by HiGHS's
//! figure of the same scenario, formulation, variant and repetition of this experiment, then the
//! median [min–max] of those ratios.

use crate::experiment::strategy_name;
use crate::output::charts::ChartFile;
use crate::output::csv::GAP_TIMES_S;
use crate::record::{median_min_max, GapAt, Results, RunRecord};
use rccs::backends::SolveStatus;
use rccs::pipeline::{PipelineOptions, Strategy};
use std::fmt::Write as _;

/// The reference backend of the ratio columns.
pub const REFERENCE_BACKEND: &str = "highs";

/// Seconds with 3 significant digits at most 3 decimals (`0.0123`, `1.23`, `123`).
fn secs(v: f64) -> String {
    if v >= 100.0 {
        format!("{v:.0}")
    } else if v >= 10.0 {
        format!("{v:.1}")
    } else if v >= 1.0 {
        format!("{v:.2}")
    } else {
        format!("{v:.3}")
    }
}

fn pct(v: f64) -> String {
    if !v.is_finite() {
        "∞".into()
    } else if v == 0.0 {
        "0%".into()
    } else if v < 1e-5 {
        "<0.001%".into()
    } else if v < 0.001 {
        format!("{:.3}%", 100.0 * v)
    } else {
        format!("{:.2}%", 100.0 * v)
    }
}

fn ratio(v: f64) -> String {
    if v >= 10.0 {
        format!("{v:.1}×")
    } else {
        format!("{v:.2}×")
    }
}

/// `median [min–max]` of `values` formatted with `f`, `(k/n)` appended when only k of n runs have
/// the figure; `none` when no run has it.
fn spread(values: &[Option<f64>], f: impl Fn(f64) -> String, none: &str) -> String {
    let present: Vec<f64> = values.iter().flatten().copied().collect();
    let Some((m, lo, hi)) = median_min_max(&present) else {
        return none.to_string();
    };
    let mut s = f(m);
    if present.len() > 1 && lo != hi {
        s.push_str(&format!(" [{}–{}]", f(lo), f(hi)));
    }
    if present.len() < values.len() {
        s.push_str(&format!(" ({}/{})", present.len(), values.len()));
    }
    s
}

/// The gap cell at time `t` for the runs of a cell.
fn gap_cell(runs: &[&RunRecord], t: f64) -> String {
    let states: Vec<GapAt> = runs.iter().map(|r| r.gap_at(t)).collect();
    if states.iter().all(|s| *s == GapAt::BeyondLimit) {
        return "—".into();
    }
    let gaps: Vec<Option<f64>> = states
        .iter()
        .filter(|s| **s != GapAt::BeyondLimit)
        .map(|s| s.value())
        .collect();
    if gaps.iter().any(|g| g.is_some()) {
        return spread(&gaps, pct, "");
    }
    if states.contains(&GapAt::NoBound) {
        "no bound".into()
    } else if runs
        .iter()
        .all(|r| r.status() == Some(SolveStatus::Infeasible) && r.time_s().is_some_and(|s| s <= t))
    {
        "infeasible".into()
    } else {
        "no plan".into()
    }
}

fn status_cell(runs: &[&RunRecord]) -> String {
    let mut counts: Vec<(String, usize)> = Vec::new();
    for r in runs {
        let s = r.status().map_or("error", |s| s.as_str()).to_string();
        match counts.iter_mut().find(|(k, _)| *k == s) {
            Some((_, n)) => *n += 1,
            None => counts.push((s, 1)),
        }
    }
    if counts.len() == 1 && runs.len() == 1 {
        return counts[0].0.clone();
    }
    counts
        .iter()
        .map(|(s, n)| format!("{s} ×{n}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Paired ratios of `figure` of `runs` against the reference runs of the same repetition.
fn paired_ratio(
    runs: &[&RunRecord],
    reference: &[&RunRecord],
    figure: impl Fn(&RunRecord) -> Option<f64>,
) -> String {
    let ratios: Vec<Option<f64>> = runs
        .iter()
        .map(|r| {
            let base = reference.iter().find(|h| h.repetition == r.repetition)?;
            let (a, b) = (figure(r)?, figure(base)?);
            (b > 0.0 && a.is_finite()).then(|| a / b)
        })
        .collect();
    spread(&ratios, ratio, "—")
}

/// The cells of a scenario: (formulation, variant, backend) in experiment order.
/// The cells of `scenario`'s runs: formulation, variant, backend and time limit (one
/// combination may run at several limits).
fn cells_of<'a>(results: &'a Results, scenario: &str) -> Vec<(&'a str, Strategy, &'a str, f64)> {
    let mut cells: Vec<(&str, Strategy, &str, f64)> = Vec::new();
    for r in results.runs.iter().filter(|r| r.scenario() == scenario) {
        let c = (
            r.formulation.as_str(),
            r.variant(),
            r.backend(),
            r.time_limit_s(),
        );
        if !cells.contains(&c) {
            cells.push(c);
        }
    }
    // Group by formulation, then variant (in `Strategy::ALL` order), then limit; keep the
    // backend order.
    let backends = results.backends();
    cells.sort_by(|(f, v, b, t), (g, w, c, u)| {
        let key = |f: &str, v: &Strategy, b: &str| {
            (
                f.to_string(),
                Strategy::ALL.iter().position(|s| s == v),
                backends.iter().position(|x| *x == b).unwrap_or(usize::MAX),
            )
        };
        let (k1, k2) = (key(f, v, b), key(g, w, c));
        (k1.0, k1.1)
            .cmp(&(k2.0, k2.1))
            .then(t.total_cmp(u))
            .then(k1.2.cmp(&k2.2))
    });
    cells
}

/// The Markdown summary of `results`; `charts` are linked under their scenario.
pub fn summary_markdown(results: &Results, charts: &[ChartFile]) -> String {
    let env = &results.environment;
    let e = &results.experiment;
    let mut md = String::new();
    let _ = writeln!(md, "# rccs-bench: {}\n", e.name);
    if !e.description.trim().is_empty() {
        let _ = writeln!(md, "{}\n", e.description.trim());
    }
    let _ = writeln!(md, "- **Machine:** {}", env.machine.describe());
    let _ = writeln!(
        md,
        "- **Date:** {} → {} (UTC), {:.0} s wall-clock",
        env.started_utc, env.finished_utc, env.wall_s
    );
    let _ = writeln!(
        md,
        "- **Build:** {} profile, rccs-bench {}{}; backends compiled in: {}",
        env.build.profile,
        env.build.rccs_bench_version,
        env.build
            .git_commit
            .as_deref()
            .map(|c| format!(" (commit {c})"))
            .unwrap_or_default(),
        env.build.backends_compiled_in.join(", ")
    );
    if !results.is_complete() {
        let ids = |v: Vec<usize>| {
            if v.is_empty() {
                "none".to_string()
            } else {
                v.iter()
                    .map(usize::to_string)
                    .collect::<Vec<_>>()
                    .join(", ")
            }
        };
        let _ = writeln!(
            md,
            "- **Interrupted:** {} run(s) finished; cut short (kept, stop reason `interrupted`): {}; not run: {}. `rccs-bench run EXPERIMENT --resume` continues it.",
            results.runs.iter().filter(|r| !r.interrupted()).count(),
            ids(results.cut_runs()),
            ids(results.not_run.clone())
        );
    }
    if env.build.profile != "release" {
        let _ = writeln!(
            md,
            "- **Warning:** a debug build; its times are not comparable with release builds."
        );
    }
    let solvers: Vec<String> = env
        .solvers
        .iter()
        .map(|(b, v)| format!("{b} {}", v.as_deref().unwrap_or("(version unknown)")))
        .collect();
    let _ = writeln!(md, "- **Solvers:** {}", solvers.join("; "));
    let crates: Vec<String> = env
        .build
        .crates
        .iter()
        .map(|(k, v)| format!("{k} {v}"))
        .collect();
    if !crates.is_empty() {
        let _ = writeln!(md, "- **Crates:** {}", crates.join(", "));
    }
    let max_reps = results.runs.iter().map(|r| r.repetition).max().unwrap_or(0);
    let _ = writeln!(
        md,
        "- **Runs:** {} from `{}`; {} thread(s) per run, relative gap {}, seed {}{}; staged: fixed-chain phase stops after {}% of the limit once it has a plan, {}% always left to the full phase, {} restricted solve(s) side by side; feasibility_first: the feasibility phase (fixed-chain model, zero objective) ends at its first plan or after {}% of the limit; probe_first: the full model first, stopped without a plan after {}% of the limit (at least {} s), then feasibility_first's phases; up to {} repetition(s), run one after the other, repetition-major",
        results.runs.len(),
        results.experiment_origin,
        e.threads,
        e.relative_gap,
        e.seed,
        if e.seed_per_repetition { " + repetition − 1" } else { "" },
        100.0 * e.restricted_share,
        100.0 * e.full_reserve,
        e.restricted_portfolio,
        100.0 * e.feasibility_share,
        100.0 * e.probe_share,
        PipelineOptions::default().probe_at_least.as_secs_f64(),
        max_reps
    );
    if let Some(first) = &e.first_plan_backend {
        let _ = writeln!(
            md,
            "- **First-plan backend:** {first}: every run's first-plan phases (the zero-objective \
             fixed-chain model, the first-plan race's side) ran on {first}, whose verified plan \
             was the MIP start of the run's own backend; bounds and gaps are that backend's"
        );
    }
    let _ = writeln!(
        md,
        "\nTimes are wall-clock seconds on the machine above, from the start of a run (formulation \
         included). Figures are medians over the repetitions, with [min–max] when they differ and \
         (k/n) when only k of n runs have the figure. *first verified plan*: the first plan the independent \
         verifier accepted; HiGHS and bnb hand their incumbents over while solving and the \
         pipeline verifies them as they arrive, CBC and microlp only at the end of a phase (so for \
         them, and `plain`, it is the end of the solve). *gap@t*: `|incumbent − bound| / |incumbent|` read off the trace at t \
         (bounds of the full model only; \"no plan\": no incumbent yet; \"no bound\": no bound of \
         the full model yet; \"infeasible\": proved infeasible by then; \"—\": t is beyond the run's time limit). *×{REFERENCE_BACKEND}*: ratio \
         to {REFERENCE_BACKEND} on the same scenario, formulation, variant and repetition of this \
         experiment (paired), median [min–max]. *×plain*: ratio to the same backend's `plain` run \
         on the same scenario, formulation, time limit and repetition (paired; the slowdown or \
         speed-up of a pipeline variant), of the first verified plan's time and of the run's \
         wall-clock *time* (which ends at the proof of optimality, or at the limit)."
    );
    if !results.skipped_backends.is_empty() {
        let _ = writeln!(
            md,
            "\nNot compiled into this build, left out: {} (build rccs-bench with their features to include them).",
            results.skipped_backends.join(", ")
        );
    }
    let has_reference = results
        .runs
        .iter()
        .any(|r| r.backend() == REFERENCE_BACKEND);
    if !has_reference {
        let _ = writeln!(
            md,
            "\n{REFERENCE_BACKEND} is not part of this experiment: no ratios."
        );
    }

    for scenario in results.scenarios() {
        let runs_of: Vec<&RunRecord> = results
            .runs
            .iter()
            .filter(|r| r.scenario() == scenario)
            .collect();
        let file = runs_of
            .first()
            .map(|r| r.scenario_file.as_str())
            .unwrap_or("");
        let _ = writeln!(md, "\n## {scenario} (`{file}`)\n");
        if let Some(m) = runs_of.iter().find_map(|r| r.model()) {
            let _ = writeln!(
                md,
                "Full model: {} continuous, {} integer, {} binary variables; {} rows, {} nonzeros, {} big-M rows.\n",
                m.continuous, m.integers, m.binaries, m.rows, m.nonzeros, m.big_m_rows
            );
        }
        let _ = writeln!(
            md,
            "| backend | variant | formulation | limit [s] | runs | verified | first incumbent [s] | first verified plan [s] | ×{REFERENCE_BACKEND} | ×plain | gap@10s | gap@60s | gap@120s | gap@300s | final status | time [s] | time ×plain | objective | objective ×{REFERENCE_BACKEND} | nodes |"
        );
        let _ = writeln!(
            md,
            "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|"
        );
        for (f, v, b, t) in cells_of(results, scenario) {
            let runs: Vec<&RunRecord> = runs_of
                .iter()
                .copied()
                .filter(|r| {
                    r.formulation == f
                        && r.variant() == v
                        && r.backend() == b
                        && r.time_limit_s() == t
                })
                .collect();
            let reference: Vec<&RunRecord> = runs_of
                .iter()
                .copied()
                .filter(|r| {
                    r.formulation == f
                        && r.variant() == v
                        && r.backend() == REFERENCE_BACKEND
                        && r.time_limit_s() == t
                })
                .collect();
            let limits: Vec<f64> = runs.iter().map(|r| r.time_limit_s()).collect();
            let limit = median_min_max(&limits).map_or(String::new(), |m| secs(m.0));
            let verified = runs.iter().filter(|r| r.verified()).count();
            let (ttf_ratio, obj_ratio) = if b == REFERENCE_BACKEND {
                ("ref".to_string(), "ref".to_string())
            } else if reference.is_empty() {
                ("—".to_string(), "—".to_string())
            } else {
                (
                    paired_ratio(&runs, &reference, |r| r.time_to_first_verified_s()),
                    paired_ratio(&runs, &reference, |r| r.objective()),
                )
            };
            // The same backend's plain runs at the same limit: the baseline of a pipeline variant.
            let plain: Vec<&RunRecord> = runs_of
                .iter()
                .copied()
                .filter(|r| {
                    r.formulation == f
                        && r.variant() == Strategy::Plain
                        && r.backend() == b
                        && runs
                            .first()
                            .is_some_and(|x| x.time_limit_s() == r.time_limit_s())
                })
                .collect();
            let (ttf_plain, time_plain) = if v == Strategy::Plain {
                ("ref".to_string(), "ref".to_string())
            } else if plain.is_empty() {
                ("—".to_string(), "—".to_string())
            } else {
                (
                    paired_ratio(&runs, &plain, |r| r.time_to_first_verified_s()),
                    paired_ratio(&runs, &plain, |r| r.time_s()),
                )
            };
            let gaps: Vec<String> = GAP_TIMES_S.iter().map(|&t| gap_cell(&runs, t)).collect();
            let nodes: Vec<Option<f64>> =
                runs.iter().map(|r| r.nodes().map(|n| n as f64)).collect();
            let _ = writeln!(
                md,
                "| {b} | {} | {f} | {limit} | {} | {verified}/{} | {} | {} | {ttf_ratio} | {ttf_plain} | {} | {} | {} | {} | {} | {} | {time_plain} | {} | {obj_ratio} | {} |",
                strategy_name(v),
                runs.len(),
                runs.len(),
                spread(
                    &runs.iter().map(|r| r.time_to_first_incumbent_s()).collect::<Vec<_>>(),
                    secs,
                    "none"
                ),
                spread(
                    &runs.iter().map(|r| r.time_to_first_verified_s()).collect::<Vec<_>>(),
                    secs,
                    "none"
                ),
                gaps[0],
                gaps[1],
                gaps[2],
                gaps[3],
                status_cell(&runs),
                spread(
                    &runs.iter().map(|r| r.time_s()).collect::<Vec<_>>(),
                    secs,
                    "—"
                ),
                spread(
                    &runs.iter().map(|r| r.objective()).collect::<Vec<_>>(),
                    |x| format!("{x:.4}"),
                    "—"
                ),
                spread(&nodes, |x| format!("{x:.0}"), "—"),
            );
        }
        let failures: Vec<&RunRecord> = runs_of
            .iter()
            .copied()
            .filter(|r| r.error.is_some() || r.rejected_plan())
            .collect();
        for r in failures {
            if let Some(err) = &r.error {
                let _ = writeln!(
                    md,
                    "\n- run {} ({} {} #{}) failed: {err}",
                    r.id,
                    r.backend(),
                    strategy_name(r.variant()),
                    r.repetition
                );
            } else {
                let _ = writeln!(
                    md,
                    "\n- run {} ({} {} #{}): a backend returned a plan the verifier rejected (not counted as a plan)",
                    r.id,
                    r.backend(),
                    strategy_name(r.variant()),
                    r.repetition
                );
            }
        }
        let mine: Vec<&ChartFile> = charts.iter().filter(|c| c.scenario == scenario).collect();
        if !mine.is_empty() {
            let _ = writeln!(md);
            for c in mine {
                let _ = writeln!(md, "![{}]({})", c.title, c.path);
            }
        }
    }
    if !results.experiment.generated.is_empty() {
        md.push_str(&crate::output::scaling::scaling_markdown(results, charts));
    }
    md
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spreads() {
        assert_eq!(
            spread(&[Some(1.0), Some(2.0), Some(3.0)], secs, "none"),
            "2.00 [1.00–3.00]"
        );
        assert_eq!(spread(&[Some(1.0), None], secs, "none"), "1.00 (1/2)");
        assert_eq!(spread(&[None], secs, "none"), "none");
        assert_eq!(pct(0.0421), "4.21%");
        assert_eq!(secs(0.01234), "0.012");
    }
}

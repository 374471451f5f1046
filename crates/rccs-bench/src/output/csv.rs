//! `results.csv`: one row per run, flat columns (RFC 4180 quoting; empty cell = no figure).
//!
//! Numbers are written in Rust's shortest round-trip form, so a cell parses back to exactly the
//! value in `results.json`. The `gap_at_*` columns are read off the trace ([`RunRecord::gap_at`]);
//! they are empty beyond the run's limit and where there is no gap yet. The `objective_at_*`
//! columns are the best incumbent of the trace by then (empty beyond the limit and before the
//! first), and `binaries`, `rows`, `nonzeros` the size of the full model (empty for a failed run).

use crate::experiment::strategy_name;
use crate::record::RunRecord;

/// The times of the `gap_at_<t>s` columns (and of the summary's gap columns).
pub const GAP_TIMES_S: [f64; 4] = [10.0, 60.0, 120.0, 300.0];

/// The header row.
pub fn header() -> Vec<String> {
    let mut h: Vec<String> = [
        "id",
        "group",
        "repetition",
        "scenario",
        "scenario_file",
        "formulation",
        "backend",
        "variant",
        "time_limit_s",
        "threads",
        "seed",
        "relative_gap",
        "status",
        "error",
        "verified",
        "rejected_plan",
        "objective",
        "bound",
        "gap",
        "nodes",
        "time_s",
        "time_to_first_incumbent_s",
        "time_to_first_verified_s",
        "time_to_proof_s",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    for t in GAP_TIMES_S {
        h.push(format!("gap_at_{t}s"));
    }
    h.extend(
        [
            "phases",
            "trace_points",
            "plan_file",
            "binaries",
            "rows",
            "nonzeros",
        ]
        .iter()
        .map(|s| s.to_string()),
    );
    for t in GAP_TIMES_S {
        h.push(format!("objective_at_{t}s"));
    }
    h
}

fn opt<T: ToString>(v: Option<T>) -> String {
    v.map(|x| x.to_string()).unwrap_or_default()
}

/// The cells of one run, in [`header`] order.
pub fn row(r: &RunRecord) -> Vec<String> {
    let mut cells = vec![
        r.id.to_string(),
        r.group.to_string(),
        r.repetition.to_string(),
        r.scenario().to_string(),
        r.scenario_file.clone(),
        r.formulation.clone(),
        r.backend().to_string(),
        strategy_name(r.variant()).to_string(),
        r.time_limit_s().to_string(),
        r.settings.threads.to_string(),
        r.settings.seed.to_string(),
        r.settings.relative_gap.to_string(),
        opt(r.status().map(|s| s.as_str())),
        r.error.clone().unwrap_or_default(),
        r.verified().to_string(),
        r.rejected_plan().to_string(),
        opt(r.objective()),
        opt(r.bound()),
        opt(r.gap()),
        opt(r.nodes()),
        opt(r.time_s()),
        opt(r.time_to_first_incumbent_s()),
        opt(r.time_to_first_verified_s()),
        opt(r.time_to_proof_s()),
    ];
    for t in GAP_TIMES_S {
        cells.push(opt(r.gap_at(t).value()));
    }
    cells.push(
        r.phases()
            .iter()
            .map(|p| p.name.as_str())
            .collect::<Vec<_>>()
            .join("+"),
    );
    cells.push(r.trace().len().to_string());
    cells.push(r.plan_file.clone().unwrap_or_default());
    let model = r.model();
    cells.push(opt(model.map(|m| m.binaries)));
    cells.push(opt(model.map(|m| m.rows)));
    cells.push(opt(model.map(|m| m.nonzeros)));
    for t in GAP_TIMES_S {
        // The best incumbent by t (none beyond the run's limit), as gap_at reads it.
        let within = t <= r.time_limit_s() * (1.0 + 1e-9);
        cells.push(opt(within
            .then(|| crate::record::state_at(r.trace(), t).0)
            .flatten()));
    }
    cells
}

/// Quotes a cell if it needs it (comma, quote, CR or LF).
pub fn quote(cell: &str) -> String {
    if cell.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", cell.replace('"', "\"\""))
    } else {
        cell.to_string()
    }
}

/// The whole CSV text: header and one row per run.
pub fn to_csv(runs: &[RunRecord]) -> String {
    let mut out = String::new();
    let line = |cells: Vec<String>| -> String {
        let mut l = cells.iter().map(|c| quote(c)).collect::<Vec<_>>().join(",");
        l.push('\n');
        l
    };
    out.push_str(&line(header()));
    for r in runs {
        out.push_str(&line(row(r)));
    }
    out
}

/// Parses CSV text written by [`to_csv`] (RFC 4180: quoted cells, doubled quotes, line breaks in
/// quotes) into rows of cells.
pub fn parse_csv(text: &str) -> Vec<Vec<String>> {
    let mut rows = Vec::new();
    let mut row = Vec::new();
    let mut cell = String::new();
    let mut quoted = false;
    let mut chars = text.chars().peekable();
    let mut any = false;
    while let Some(c) = chars.next() {
        any = true;
        if quoted {
            match c {
                '"' if chars.peek() == Some(&'"') => {
                    chars.next();
                    cell.push('"');
                }
                '"' => quoted = false,
                _ => cell.push(c),
            }
        } else {
            match c {
                '"' => quoted = true,
                ',' => row.push(std::mem::take(&mut cell)),
                '\r' => {}
                '\n' => {
                    row.push(std::mem::take(&mut cell));
                    rows.push(std::mem::take(&mut row));
                    any = false;
                }
                _ => cell.push(c),
            }
        }
    }
    if any {
        row.push(cell);
        rows.push(row);
    }
    rows
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quoting_round_trips() {
        let rows = vec![
            vec!["a".to_string(), "b,c".into(), "say \"hi\"".into()],
            vec!["line\nbreak".into(), String::new(), "x".into()],
        ];
        let text: String = rows
            .iter()
            .map(|r| r.iter().map(|c| quote(c)).collect::<Vec<_>>().join(",") + "\n")
            .collect();
        assert_eq!(parse_csv(&text), rows);
    }
}

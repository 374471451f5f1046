//! The scaling chart of an experiment over generated missions: time to the first verified plan
//! against model size (binaries of the full model), both on log axes, one colour per backend ×
//! strategy; a run without a verified plan is a cross at its time limit (`no plan`).
//!
//! Every point is one run, so seeds and repetitions show as a spread. The figures come from the
//! records only ([`RunRecord::model`], [`RunRecord::time_to_first_verified_s`]); a run that failed
//! with an error has no model size and is left out (the summary lists its error).

use super::charts::{safe_name, ChartError, ChartFile, ChartKind};
use crate::experiment::strategy_name;
use crate::record::{Results, RunRecord};
use plotters::prelude::*;

/// Width of the chart [px].
const W: u32 = 900;
/// Height of the chart [px].
const H: u32 = 560;

/// Series colours (tab10 without grey), in order of first appearance of backend × strategy.
const PALETTE: [RGBColor; 9] = [
    RGBColor(0x1F, 0x77, 0xB4),
    RGBColor(0xD6, 0x27, 0x28),
    RGBColor(0x2C, 0xA0, 0x2C),
    RGBColor(0x94, 0x67, 0xBD),
    RGBColor(0xFF, 0x7F, 0x0E),
    RGBColor(0x8C, 0x56, 0x4B),
    RGBColor(0xE3, 0x77, 0xC2),
    RGBColor(0xBC, 0xBD, 0x22),
    RGBColor(0x17, 0xBE, 0xCF),
];

/// One point of the chart.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScalingPoint {
    /// Run id.
    pub run: usize,
    /// Binaries of the full model.
    pub binaries: usize,
    /// Rows of the full model.
    pub rows: usize,
    /// Seconds to the first verified plan; `None`: no verified plan within the limit.
    pub time_to_first_verified_s: Option<f64>,
    /// The run's limit.
    pub time_limit_s: f64,
}

/// The points of one backend × strategy.
#[derive(Debug, Clone, PartialEq)]
pub struct ScalingSeries {
    /// `backend/strategy` (with `/formulation` when the experiment has several).
    pub label: String,
    /// Its runs, by run id.
    pub points: Vec<ScalingPoint>,
}

/// The series of `results`: every run with a model (a run that failed has none), grouped by
/// backend × strategy (× formulation when there are several), in order of first appearance.
pub fn scaling_series(results: &Results) -> Vec<ScalingSeries> {
    let several_formulations = results
        .runs
        .iter()
        .any(|r| r.formulation != results.runs[0].formulation);
    let mut out: Vec<ScalingSeries> = Vec::new();
    for r in &results.runs {
        let Some(model) = r.model() else { continue };
        let mut label = format!("{}/{}", r.backend(), strategy_name(r.variant()));
        if several_formulations {
            label.push_str(&format!("/{}", r.formulation));
        }
        let point = ScalingPoint {
            run: r.id,
            binaries: model.binaries,
            rows: model.rows,
            time_to_first_verified_s: first_verified(r),
            time_limit_s: r.time_limit_s(),
        };
        match out.iter_mut().find(|s| s.label == label) {
            Some(s) => s.points.push(point),
            None => out.push(ScalingSeries {
                label,
                points: vec![point],
            }),
        }
    }
    out
}

/// The time to the first verified plan, when the run ended with a verified plan.
fn first_verified(r: &RunRecord) -> Option<f64> {
    if r.verified() {
        r.time_to_first_verified_s()
    } else {
        None
    }
}

fn err(file: &str) -> impl Fn(String) -> ChartError + '_ {
    move |message| ChartError {
        chart: file.to_string(),
        message,
    }
}

/// The chart `charts/<experiment>-scaling.svg`, or `None` when no run has a model.
pub fn scaling_chart(results: &Results) -> Result<Option<ChartFile>, ChartError> {
    let series = scaling_series(results);
    let points: Vec<&ScalingPoint> = series.iter().flat_map(|s| &s.points).collect();
    if points.is_empty() {
        return Ok(None);
    }
    let name = format!("{}-scaling", safe_name(&results.experiment.name));
    let file = format!("charts/{name}.svg");
    let x_min = points.iter().map(|p| p.binaries.max(1)).min().unwrap_or(1) as f64;
    let x_max = points.iter().map(|p| p.binaries.max(1)).max().unwrap_or(1) as f64;
    let (x_lo, x_hi) = (x_min / 1.5, x_max * 1.5);
    let limit_max = points
        .iter()
        .map(|p| p.time_limit_s)
        .fold(0.0_f64, f64::max);
    let t_min = points
        .iter()
        .filter_map(|p| p.time_to_first_verified_s)
        .fold(f64::INFINITY, f64::min);
    let y_lo = if t_min.is_finite() {
        (t_min / 2.0).clamp(1e-3, limit_max.max(1e-3))
    } else {
        1e-2
    };
    let y_hi = limit_max.max(y_lo * 10.0) * 2.0;
    let title = format!(
        "{}: time to the first verified plan against model size",
        results.experiment.name
    );
    let mut backends = Vec::new();
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (W, H)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(&name)(e.to_string()))?;
        let draw = || -> Result<(), String> {
            let mut chart = ChartBuilder::on(&root)
                .caption(
                    &title,
                    ("sans-serif", 18).into_font().style(FontStyle::Bold),
                )
                .margin(14)
                .x_label_area_size(44)
                .y_label_area_size(80)
                .build_cartesian_2d((x_lo..x_hi).log_scale(), (y_lo..y_hi).log_scale())
                .map_err(|e| e.to_string())?;
            chart
                .configure_mesh()
                .x_desc("binaries of the full model (log scale)")
                .y_desc("seconds to the first verified plan (log scale); × no plan, at the limit")
                .x_label_formatter(&|v| format!("{v:.0}"))
                .y_label_formatter(&|v| {
                    if *v >= 1.0 {
                        format!("{v:.0}")
                    } else {
                        format!("{v:.3}")
                    }
                })
                .light_line_style(WHITE.mix(0.0))
                .bold_line_style(BLACK.mix(0.12))
                .label_style(("sans-serif", 12))
                .axis_desc_style(("sans-serif", 13))
                .draw()
                .map_err(|e| e.to_string())?;
            for (i, s) in series.iter().enumerate() {
                let c = PALETTE[i % PALETTE.len()];
                let plans = s.points.iter().filter_map(|p| {
                    p.time_to_first_verified_s
                        .map(|t| (p.binaries.max(1) as f64, t.max(y_lo)))
                });
                chart
                    .draw_series(plans.map(|xy| Circle::new(xy, 4, c.filled())))
                    .map_err(|e| e.to_string())?
                    .label(s.label.as_str())
                    .legend(move |(x, y)| Circle::new((x + 7, y), 4, c.filled()));
                let none = s
                    .points
                    .iter()
                    .filter(|p| p.time_to_first_verified_s.is_none())
                    .map(|p| (p.binaries.max(1) as f64, p.time_limit_s.max(y_lo)));
                chart
                    .draw_series(none.map(|xy| Cross::new(xy, 5, c.stroke_width(2))))
                    .map_err(|e| e.to_string())?;
            }
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperLeft)
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK.mix(0.4))
                .label_font(("sans-serif", 13))
                .draw()
                .map_err(|e| e.to_string())?;
            Ok(())
        };
        draw().map_err(err(&name))?;
        root.present().map_err(|e| err(&name)(e.to_string()))?;
    }
    for s in &series {
        if let Some(b) = s.label.split('/').next() {
            if !backends.iter().any(|x: &String| x == b) {
                backends.push(b.to_string());
            }
        }
    }
    Ok(Some(ChartFile {
        scenario: String::new(),
        kind: ChartKind::Scaling,
        path: file,
        title,
        backends,
        svg: buf,
    }))
}

/// The budgets of the scaling table (seconds): whether a run had a verified plan by then.
pub const SCALING_BUDGETS_S: [f64; 2] = [10.0, 60.0];

/// The summary's section on generated missions: per backend × strategy, how many runs got a
/// verified plan within each of [`SCALING_BUDGETS_S`] (of the runs whose limit reaches the budget;
/// "—" when none does) and the largest model (binaries, rows) that did, then the chart.
pub fn scaling_markdown(results: &Results, charts: &[ChartFile]) -> String {
    use std::fmt::Write as _;
    let mut md = String::new();
    let _ = writeln!(md, "\n## Scaling over generated missions\n");
    let series = scaling_series(results);
    if series.is_empty() {
        let _ = writeln!(md, "No run has a model (every run failed).");
        return md;
    }
    let mut head = String::from("| backend/strategy | runs | verified plan |");
    let mut rule = String::from("|---|---|---|");
    for b in SCALING_BUDGETS_S {
        let _ = write!(
            head,
            " ≤ {b:.0} s | largest model ≤ {b:.0} s (binaries / rows) |"
        );
        rule.push_str("---|---|");
    }
    let _ = writeln!(md, "{head}\n{rule}");
    for s in &series {
        let verified = s
            .points
            .iter()
            .filter(|p| p.time_to_first_verified_s.is_some())
            .count();
        let mut row = format!("| {} | {} | {verified} |", s.label, s.points.len());
        for b in SCALING_BUDGETS_S {
            let eligible: Vec<&ScalingPoint> = s
                .points
                .iter()
                .filter(|p| p.time_limit_s + 1e-9 >= b)
                .collect();
            if eligible.is_empty() {
                let _ = write!(row, " — | — |");
                continue;
            }
            let within: Vec<&ScalingPoint> = eligible
                .iter()
                .copied()
                .filter(|p| p.time_to_first_verified_s.is_some_and(|t| t <= b))
                .collect();
            let largest = within
                .iter()
                .max_by_key(|p| (p.binaries, p.rows))
                .map_or("—".to_string(), |p| {
                    format!("{} / {}", p.binaries, p.rows)
                });
            let _ = write!(row, " {}/{} | {largest} |", within.len(), eligible.len());
        }
        let _ = writeln!(md, "{row}");
    }
    let _ = writeln!(
        md,
        "\nA budget counts the runs whose time limit reaches it (\"—\": no run's limit does); the model size is the full model's (its binaries and rows), whatever the strategy solved."
    );
    for c in charts.iter().filter(|c| c.kind == ChartKind::Scaling) {
        let _ = writeln!(md, "\n![{}]({})", c.title, c.path);
    }
    if !results.experiment.generated.is_empty() {
        let _ = writeln!(
            md,
            "\nEvery generated mission is reproducible: its name `gen-r<R>-t<M>-o<O>-<W>x<H>[-n<N̄>]-s<seed>` is the `rccs generate` command that writes it."
        );
    }
    md
}

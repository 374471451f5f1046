//! SVG charts drawn by plotters' SVG backend: incumbent and bound over time per backend (log time
//! axis), gap over time, and time-to-first-verified-plan bars.
//!
//! plotters writes no ids or classes, so after drawing every series element is tagged by its
//! colour (each backend has its own incumbent and bound colours, used by nothing else in the
//! chart): a series polyline or bar gets `class="series <kind>"`, `data-backend="<name>"` and a
//! unique `id`. Count the series of a backend with a selector such as
//! `polyline.series.incumbent[data-backend=highs]`. Every repetition of a backend is one polyline;
//! a chart holds one series (colour, class) per backend.

use crate::experiment::strategy_name;
use crate::record::{median_min_max, trace_steps, Results, RunRecord};
use plotters::coord::ranged1d::SegmentValue;
use plotters::coord::Shift;
use plotters::prelude::*;
use rccs::pipeline::Strategy;
use std::ops::Range;

/// Width of every chart [px].
const W: u32 = 900;
/// Height of every chart [px].
const H: u32 = 500;

/// What a chart shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ChartKind {
    /// Incumbent (solid) and bound (light) over time, log time axis.
    Trace,
    /// Relative gap over time, log time axis.
    Gap,
    /// Median time to the first verified plan per backend × variant, with min–max whiskers.
    TimeToFirstPlan,
    /// Experiments with generated missions: time to the first verified plan against model size,
    /// log–log, every run a point ([`super::scaling`]; `scenario` is empty).
    Scaling,
}

/// A chart written to the output directory.
#[derive(Debug, Clone, PartialEq)]
pub struct ChartFile {
    /// The scenario it belongs to.
    pub scenario: String,
    /// What it shows.
    pub kind: ChartKind,
    /// Path relative to the output directory (`charts/<file>.svg`).
    pub path: String,
    /// Its title.
    pub title: String,
    /// The backends that have a series in it (trace charts: an incumbent series; a backend with
    /// a bound but no plan has its bound line only and is not listed).
    pub backends: Vec<String>,
    /// The SVG text.
    pub svg: String,
}

/// Errors while drawing a chart.
#[derive(Debug, thiserror::Error)]
#[error("cannot draw chart {chart}: {message}")]
pub struct ChartError {
    /// The chart's file name.
    pub chart: String,
    /// plotters' message.
    pub message: String,
}

/// The incumbent and bound colours of a backend (`#RRGGBB`, as plotters writes them).
pub fn backend_colours(backend: &str, index: usize) -> (RGBColor, RGBColor) {
    const FALLBACK: [(RGBColor, RGBColor); 3] = [
        (RGBColor(0xFF, 0x7F, 0x0E), RGBColor(0xFF, 0xC8, 0x91)),
        (RGBColor(0x8C, 0x56, 0x4B), RGBColor(0xD2, 0xB5, 0xAC)),
        (RGBColor(0x17, 0xBE, 0xCF), RGBColor(0x9E, 0xDA, 0xE5)),
    ];
    match backend {
        "highs" => (RGBColor(0x1F, 0x77, 0xB4), RGBColor(0x9E, 0xCA, 0xE9)),
        "cbc" => (RGBColor(0xD6, 0x27, 0x28), RGBColor(0xF4, 0xA6, 0xA6)),
        "microlp" => (RGBColor(0x2C, 0xA0, 0x2C), RGBColor(0xA6, 0xDB, 0xA0)),
        "bnb" => (RGBColor(0x94, 0x67, 0xBD), RGBColor(0xCD, 0xB5, 0xE8)),
        _ => FALLBACK[index % FALLBACK.len()],
    }
}

fn hex(c: RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
}

/// Keeps `[A-Za-z0-9_-]`, replaces everything else by `_`.
pub fn safe_name(s: &str) -> String {
    s.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// One colour → series tag rule.
struct Tag {
    element: &'static str,
    attribute: &'static str,
    colour: String,
    kind: &'static str,
    backend: String,
}

/// Adds `id`, `class` and `data-backend` to every element matching a tag rule.
fn tag_series(svg: &str, tags: &[Tag], prefix: &str) -> String {
    let mut out = String::with_capacity(svg.len() + 64 * tags.len());
    let mut counters: Vec<usize> = vec![0; tags.len()];
    let mut rest = svg;
    while let Some(pos) = rest.find('<') {
        out.push_str(&rest[..pos]);
        rest = &rest[pos..];
        let end = rest.find('>').map_or(rest.len(), |e| e + 1);
        let element = &rest[..end];
        let name_end = element[1..]
            .find(|c: char| c.is_whitespace() || c == '/' || c == '>')
            .map_or(element.len(), |i| i + 1);
        let name = &element[1..name_end];
        let matched = tags.iter().position(|t| {
            t.element == name && element.contains(&format!("{}=\"{}\"", t.attribute, t.colour))
        });
        match matched {
            Some(i) => {
                let t = &tags[i];
                counters[i] += 1;
                out.push_str(&element[..name_end]);
                out.push_str(&format!(
                    " id=\"{prefix}-{}-{}-{}\" class=\"series {}\" data-backend=\"{}\"",
                    t.kind,
                    safe_name(&t.backend),
                    counters[i],
                    t.kind,
                    t.backend
                ));
                out.push_str(&element[name_end..]);
            }
            None => out.push_str(element),
        }
        rest = &rest[end..];
    }
    out.push_str(rest);
    out
}

fn err(chart: &str) -> impl Fn(String) -> ChartError + '_ {
    move |message| ChartError {
        chart: chart.to_string(),
        message,
    }
}

/// The runs of one chart group, by backend in experiment order.
struct Group<'a> {
    scenario: &'a str,
    formulation: &'a str,
    variant: Strategy,
    by_backend: Vec<(&'a str, Vec<&'a RunRecord>)>,
}

fn groups(results: &Results) -> Vec<Group<'_>> {
    let backends = results.backends();
    let mut out: Vec<Group<'_>> = Vec::new();
    for r in &results.runs {
        let g = match out.iter_mut().find(|g| {
            g.scenario == r.scenario() && g.formulation == r.formulation && g.variant == r.variant()
        }) {
            Some(g) => g,
            None => {
                out.push(Group {
                    scenario: r.scenario(),
                    formulation: &r.formulation,
                    variant: r.variant(),
                    by_backend: Vec::new(),
                });
                let last = out.len() - 1;
                &mut out[last]
            }
        };
        match g.by_backend.iter_mut().find(|(b, _)| *b == r.backend()) {
            Some((_, v)) => v.push(r),
            None => g.by_backend.push((r.backend(), vec![r])),
        }
    }
    for g in &mut out {
        g.by_backend
            .sort_by_key(|(b, _)| backends.iter().position(|x| x == b).unwrap_or(usize::MAX));
    }
    out
}

/// Step-line points of `(time, value)` samples held until `t_end`, times clamped to `floor`.
fn steps(samples: &[(f64, f64)], t_end: f64, floor: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(2 * samples.len());
    for (k, &(t, v)) in samples.iter().enumerate() {
        out.push((t.max(floor), v));
        let next = samples.get(k + 1).map_or(t_end, |s| s.0);
        out.push((next.max(t).max(floor), v));
    }
    out
}

/// One drawn line of a time chart.
struct Line {
    points: Vec<(f64, f64)>,
    colour: RGBColor,
    width: u32,
}

impl Line {
    /// Where a line starts and ends: marked, so that a run of a few milliseconds stays visible.
    fn marks(&self) -> Vec<(f64, f64)> {
        self.points
            .first()
            .into_iter()
            .chain(self.points.last())
            .copied()
            .collect()
    }
}

/// Draws a log-time line chart with a legend of backend colours.
#[allow(clippy::too_many_arguments)]
fn draw_time_chart(
    root: &DrawingArea<SVGBackend<'_>, Shift>,
    title: &str,
    y_desc: &str,
    x: Range<f64>,
    y: Range<f64>,
    lines: &[Line],
    legend: &[(String, RGBColor)],
    y_fmt: &dyn Fn(&f64) -> String,
) -> Result<(), String> {
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 18).into_font().style(FontStyle::Bold))
        .margin(14)
        .x_label_area_size(44)
        .y_label_area_size(80)
        .build_cartesian_2d(x.log_scale(), y)
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .x_desc("time since the run started [s] (log scale)")
        .y_desc(y_desc)
        .x_label_formatter(&|v| {
            if *v >= 1.0 {
                format!("{v:.0}")
            } else {
                format!("{v:.3}")
            }
        })
        .y_label_formatter(y_fmt)
        .light_line_style(WHITE.mix(0.0))
        .bold_line_style(BLACK.mix(0.12))
        .label_style(("sans-serif", 12))
        .axis_desc_style(("sans-serif", 13))
        .draw()
        .map_err(|e| e.to_string())?;
    for l in lines {
        chart
            .draw_series(LineSeries::new(
                l.points.iter().copied(),
                l.colour.stroke_width(l.width),
            ))
            .map_err(|e| e.to_string())?;
        chart
            .draw_series(
                l.marks()
                    .into_iter()
                    .map(|p| Circle::new(p, 4, l.colour.filled())),
            )
            .map_err(|e| e.to_string())?;
    }
    // Legend: filled squares (never polylines, so they are not tagged as series).
    for (label, colour) in legend {
        let c = *colour;
        chart
            .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
            .map_err(|e| e.to_string())?
            .label(label.as_str())
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 14, y + 5)], c.filled()));
    }
    if !legend.is_empty() {
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.4))
            .label_font(("sans-serif", 13))
            .draw()
            .map_err(|e| e.to_string())?;
    }
    Ok(())
}

/// When a run ended: its wall time, or `last` (its last trace time) if that is later or the run
/// failed without an outcome.
fn run_end(r: &RunRecord, last: f64) -> f64 {
    r.time_s().map_or(last, |t| t.max(last))
}

/// The time range of a group: from a floor below the first positive time to the longest run.
fn time_range(runs: &[&RunRecord]) -> Range<f64> {
    let first_pos = runs
        .iter()
        .flat_map(|r| r.trace().iter().map(|p| p.time_s))
        .filter(|t| *t > 0.0)
        .fold(f64::INFINITY, f64::min);
    let floor = if first_pos.is_finite() {
        10f64.powf(first_pos.log10().floor()).max(1e-3)
    } else {
        1e-3
    };
    let t_max = runs
        .iter()
        .map(|r| run_end(r, r.trace().last().map_or(0.0, |p| p.time_s)))
        .fold(0.0, f64::max);
    floor..t_max.max(floor * 10.0)
}

fn trace_chart(g: &Group<'_>, file: &str) -> Result<(String, Vec<String>), ChartError> {
    let all: Vec<&RunRecord> = g
        .by_backend
        .iter()
        .flat_map(|(_, v)| v.iter().copied())
        .collect();
    let x = time_range(&all);
    let mut inc_lines = Vec::new();
    let mut bound_lines = Vec::new();
    let mut tags = Vec::new();
    let mut legend = Vec::new();
    let mut with_series = Vec::new();
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for (i, (backend, runs)) in g.by_backend.iter().enumerate() {
        let (inc_c, bnd_c) = backend_colours(backend, i);
        let mut any = false;
        let mut any_bound = false;
        for r in runs {
            let st = trace_steps(r.trace());
            let inc: Vec<(f64, f64)> = st
                .iter()
                .filter_map(|s| s.incumbent.map(|v| (s.time_s, v)))
                .collect();
            let bnd: Vec<(f64, f64)> = st
                .iter()
                .filter_map(|s| s.bound.map(|v| (s.time_s, v)))
                .collect();
            for &(_, v) in inc.iter().chain(&bnd) {
                lo = lo.min(v);
                hi = hi.max(v);
            }
            let t_end = run_end(r, st.last().map_or(0.0, |s| s.time_s));
            if !inc.is_empty() {
                any = true;
                inc_lines.push(Line {
                    points: steps(&inc, t_end, x.start),
                    colour: inc_c,
                    width: 2,
                });
            }
            if !bnd.is_empty() {
                any_bound = true;
                bound_lines.push(Line {
                    points: steps(&bnd, t_end, x.start),
                    colour: bnd_c,
                    width: 2,
                });
            }
        }
        // A backend is listed when it has an incumbent line; one with a bound only (no plan within
        // its limit) still gets its bound line and legend entry.
        if any {
            with_series.push(backend.to_string());
            legend.push((format!("{backend} incumbent"), inc_c));
            tags.push(Tag {
                element: "polyline",
                attribute: "stroke",
                colour: hex(inc_c),
                kind: "incumbent",
                backend: backend.to_string(),
            });
        }
        if any_bound {
            legend.push((format!("{backend} bound"), bnd_c));
            tags.push(Tag {
                element: "polyline",
                attribute: "stroke",
                colour: hex(bnd_c),
                kind: "bound",
                backend: backend.to_string(),
            });
        }
    }
    // Bounds under incumbents; the first backend (HiGHS) drawn last, on top.
    inc_lines.reverse();
    let mut lines = bound_lines;
    lines.extend(inc_lines);
    if !(lo.is_finite() && hi.is_finite()) {
        lo = 0.0;
        hi = 1.0;
    }
    let pad = ((hi - lo) * 0.08).max(0.02 * lo.abs().max(hi.abs()).max(1.0));
    let title = format!(
        "{}: incumbent and bound over time ({}, {}){}",
        g.scenario,
        strategy_name(g.variant),
        g.formulation,
        if lines.is_empty() {
            " — no incumbent or bound"
        } else {
            ""
        }
    );
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (W, H)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(file)(e.to_string()))?;
        draw_time_chart(
            &root,
            &title,
            "objective",
            x,
            (lo - pad)..(hi + pad),
            &lines,
            &legend,
            &|v| format!("{v:.3}"),
        )
        .map_err(err(file))?;
        root.present().map_err(|e| err(file)(e.to_string()))?;
    }
    Ok((tag_series(&buf, &tags, &safe_name(file)), with_series))
}

fn gap_chart(g: &Group<'_>, file: &str) -> Result<(String, Vec<String>), ChartError> {
    let all: Vec<&RunRecord> = g
        .by_backend
        .iter()
        .flat_map(|(_, v)| v.iter().copied())
        .collect();
    let x = time_range(&all);
    let mut lines = Vec::new();
    let mut tags = Vec::new();
    let mut legend = Vec::new();
    let mut with_series = Vec::new();
    let mut y_max: f64 = 1.0;
    for (i, (backend, runs)) in g.by_backend.iter().enumerate() {
        let (c, _) = backend_colours(backend, i);
        let mut any = false;
        for r in runs {
            let st = trace_steps(r.trace());
            let gaps: Vec<(f64, f64)> = st
                .iter()
                .filter_map(|s| s.gap.map(|v| (s.time_s, (100.0 * v).min(100.0))))
                .collect();
            if gaps.is_empty() {
                continue;
            }
            any = true;
            y_max = y_max.max(gaps.iter().map(|p| p.1).fold(0.0, f64::max));
            let t_end = run_end(r, st.last().map_or(0.0, |s| s.time_s));
            lines.push(Line {
                points: steps(&gaps, t_end, x.start),
                colour: c,
                width: 2,
            });
        }
        if any {
            with_series.push(backend.to_string());
            legend.push((backend.to_string(), c));
            tags.push(Tag {
                element: "polyline",
                attribute: "stroke",
                colour: hex(c),
                kind: "gap",
                backend: backend.to_string(),
            });
        }
    }
    let title = format!(
        "{}: relative gap over time ({}, {}; clipped at 100%){}",
        g.scenario,
        strategy_name(g.variant),
        g.formulation,
        if with_series.is_empty() {
            " — no gap"
        } else {
            ""
        }
    );
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (W, H)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(file)(e.to_string()))?;
        draw_time_chart(
            &root,
            &title,
            "gap |incumbent − bound| / |incumbent| [%]",
            x,
            0.0..(y_max * 1.05).min(105.0),
            &lines,
            &legend,
            &|v| format!("{v:.1}%"),
        )
        .map_err(err(file))?;
        root.present().map_err(|e| err(file)(e.to_string()))?;
    }
    Ok((tag_series(&buf, &tags, &safe_name(file)), with_series))
}

/// One bar of the time-to-first-plan chart.
struct Bar {
    label: String,
    backend: String,
    colour: RGBColor,
    /// (median, min, max) over the runs with a verified plan.
    value: Option<(f64, f64, f64)>,
}

fn ttf_chart(
    scenario: &str,
    groups: &[&Group<'_>],
    backends: &[&str],
    file: &str,
) -> Result<(String, Vec<String>), ChartError> {
    let mut bars = Vec::new();
    for g in groups {
        for (backend, runs) in &g.by_backend {
            let i = backends.iter().position(|b| b == backend).unwrap_or(0);
            let times: Vec<f64> = runs
                .iter()
                .filter_map(|r| r.time_to_first_verified_s())
                .collect();
            let mut label = format!("{backend}/{}", strategy_name(g.variant));
            if groups.iter().any(|h| h.formulation != g.formulation) {
                label.push_str(&format!("/{}", g.formulation));
            }
            let value = median_min_max(&times);
            if value.is_none() {
                label.push_str(" (none)");
            }
            bars.push(Bar {
                label,
                backend: backend.to_string(),
                colour: backend_colours(backend, i).0,
                value,
            });
        }
    }
    let y_max = bars
        .iter()
        .filter_map(|b| b.value.map(|v| v.2))
        .fold(0.0, f64::max)
        .max(1e-3)
        * 1.15;
    let mut tags: Vec<Tag> = Vec::new();
    let mut with_series: Vec<String> = Vec::new();
    for b in &bars {
        if b.value.is_some() && !with_series.contains(&b.backend) {
            with_series.push(b.backend.clone());
            tags.push(Tag {
                element: "rect",
                attribute: "fill",
                colour: hex(b.colour),
                kind: "time-to-first-plan",
                backend: b.backend.clone(),
            });
        }
    }
    let n = bars.len().max(1);
    let labels: Vec<String> = bars.iter().map(|b| b.label.clone()).collect();
    let title = format!(
        "{scenario}: time to the first verified plan (median, whiskers min–max){}",
        if with_series.is_empty() {
            " — no verified plan"
        } else {
            ""
        }
    );
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (W, H)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(file)(e.to_string()))?;
        let draw = || -> Result<(), String> {
            let mut chart = ChartBuilder::on(&root)
                .caption(
                    &title,
                    ("sans-serif", 18).into_font().style(FontStyle::Bold),
                )
                .margin(14)
                .x_label_area_size(44)
                .y_label_area_size(80)
                .build_cartesian_2d((0..n - 1).into_segmented(), 0.0..y_max)
                .map_err(|e| e.to_string())?;
            chart
                .configure_mesh()
                .disable_x_mesh()
                .x_labels(n)
                .x_desc("backend / variant")
                .y_desc("seconds since the run started")
                .x_label_formatter(&|v| match v {
                    SegmentValue::CenterOf(i) | SegmentValue::Exact(i) => {
                        labels.get(*i).cloned().unwrap_or_default()
                    }
                    SegmentValue::Last => String::new(),
                })
                .y_label_formatter(&|v| format!("{v:.2}"))
                .light_line_style(WHITE.mix(0.0))
                .bold_line_style(BLACK.mix(0.12))
                .label_style(("sans-serif", 12))
                .axis_desc_style(("sans-serif", 13))
                .draw()
                .map_err(|e| e.to_string())?;
            for (i, b) in bars.iter().enumerate() {
                let Some((m, lo, hi)) = b.value else { continue };
                // A bar with a margin on each side, drawn in pixels on the root area.
                let area = chart.plotting_area();
                let (x0, y_top) = area.map_coordinate(&(SegmentValue::Exact(i), m));
                let (x1, y_base) = area.map_coordinate(&(SegmentValue::Exact(i + 1), 0.0));
                let margin = ((x1 - x0) / 6).max(1);
                root.draw(&Rectangle::new(
                    [(x0 + margin, y_top), (x1 - margin, y_base)],
                    b.colour.filled(),
                ))
                .map_err(|e| e.to_string())?;
                if hi > lo {
                    chart
                        .draw_series(std::iter::once(PathElement::new(
                            vec![
                                (SegmentValue::CenterOf(i), lo),
                                (SegmentValue::CenterOf(i), hi),
                            ],
                            BLACK.stroke_width(2),
                        )))
                        .map_err(|e| e.to_string())?;
                }
            }
            Ok(())
        };
        draw().map_err(err(file))?;
        root.present().map_err(|e| err(file)(e.to_string()))?;
    }
    Ok((tag_series(&buf, &tags, &safe_name(file)), with_series))
}

/// Every chart of `results`: per scenario, formulation and variant a trace chart and a gap chart,
/// per scenario a time-to-first-plan chart. Paths are `charts/<name>.svg`.
pub fn charts(results: &Results) -> Result<Vec<ChartFile>, ChartError> {
    let backends = results.backends();
    let gs = groups(results);
    let several_formulations = {
        let mut f: Vec<&str> = results
            .runs
            .iter()
            .map(|r| r.formulation.as_str())
            .collect();
        f.sort();
        f.dedup();
        f.len() > 1
    };
    let mut out = Vec::new();
    for scenario in results.scenarios() {
        let mine: Vec<&Group<'_>> = gs.iter().filter(|g| g.scenario == scenario).collect();
        for g in &mine {
            let suffix = if several_formulations {
                format!("{}-{}", strategy_name(g.variant), safe_name(g.formulation))
            } else {
                strategy_name(g.variant).to_string()
            };
            let name = format!("{}-trace-{suffix}", safe_name(scenario));
            let (svg, b) = trace_chart(g, &name)?;
            out.push(ChartFile {
                scenario: scenario.to_string(),
                kind: ChartKind::Trace,
                path: format!("charts/{name}.svg"),
                title: format!("{scenario}: incumbent and bound ({suffix})"),
                backends: b,
                svg,
            });
            let name = format!("{}-gap-{suffix}", safe_name(scenario));
            let (svg, b) = gap_chart(g, &name)?;
            out.push(ChartFile {
                scenario: scenario.to_string(),
                kind: ChartKind::Gap,
                path: format!("charts/{name}.svg"),
                title: format!("{scenario}: gap over time ({suffix})"),
                backends: b,
                svg,
            });
        }
        let name = format!("{}-time-to-first-plan", safe_name(scenario));
        let (svg, b) = ttf_chart(scenario, &mine, &backends, &name)?;
        out.push(ChartFile {
            scenario: scenario.to_string(),
            kind: ChartKind::TimeToFirstPlan,
            path: format!("charts/{name}.svg"),
            title: format!("{scenario}: time to the first verified plan"),
            backends: b,
            svg,
        });
    }
    if !results.experiment.generated.is_empty() {
        out.extend(super::scaling::scaling_chart(results)?);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tagging_adds_class_by_colour() {
        let svg = "<svg>\n<polyline fill=\"none\" stroke=\"#1F77B4\" points=\"0,0 1,1\"/>\n<polyline stroke=\"#000000\"/>\n<rect fill=\"#1F77B4\"/>\n</svg>";
        let tags = [Tag {
            element: "polyline",
            attribute: "stroke",
            colour: "#1F77B4".into(),
            kind: "incumbent",
            backend: "highs".into(),
        }];
        let out = tag_series(svg, &tags, "c");
        assert!(out.contains(
            "<polyline id=\"c-incumbent-highs-1\" class=\"series incumbent\" data-backend=\"highs\" fill="
        ));
        assert_eq!(out.matches("class=").count(), 1);
    }

    #[test]
    fn colours_are_distinct() {
        let mut all: Vec<String> = ["highs", "cbc", "microlp", "bnb", "x"]
            .iter()
            .enumerate()
            .flat_map(|(i, b)| {
                let (a, c) = backend_colours(b, i);
                [hex(a), hex(c)]
            })
            .collect();
        let n = all.len();
        all.sort();
        all.dedup();
        assert_eq!(all.len(), n);
    }
}

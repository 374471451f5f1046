//! The charts, drawn by plotters' SVG backend: headings over time (the paper's Fig. 4) and solve traces.

use std::ops::Range;

use plotters::coord::ranged1d::{
    AsRangedCoord, DefaultFormatting, KeyPointHint, Ranged, ValueFormatter,
};
use plotters::coord::Shift;
use plotters::prelude::*;
use rccs_model::plan::{wrap_angle, Plan};
use rccs_model::scenario::Scenario;

use super::{agent_colour, Checked, RenderError};
use rccs_model::fmt::num;

/// Width of the charts [px].
const CHART_W: u32 = 820;
/// Height of one robot's heading chart [px].
const HEADING_H: u32 = 190;

fn chart_err<E: std::fmt::Display>(e: E) -> RenderError {
    RenderError::Chart(e.to_string())
}

/// A `#rrggbb` colour of the palette as a plotters colour (black if it does not parse).
fn rgb(hex: &str) -> RGBColor {
    if hex.len() != 7 || !hex.starts_with('#') {
        return BLACK;
    }
    let byte = |r: Range<usize>| {
        hex.get(r)
            .and_then(|s| u8::from_str_radix(s, 16).ok())
            .unwrap_or(0)
    };
    RGBColor(byte(1..3), byte(3..5), byte(5..7))
}

/// The heading of every step of agent `i` in degrees, unwrapped: it moves by the wrapped
/// increments (a turn from 330° to 0° is +30°, drawn as 330° → 360°), and the whole curve is
/// shifted by a multiple of 360° so that the middle of its range lies in (−180°, 180°].
fn unwrapped_headings_deg(plan: &Plan, i: usize) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::new();
    let mut prev: Option<f64> = None;
    for s in plan
        .agents
        .get(i)
        .map(|a| a.states.as_slice())
        .unwrap_or(&[])
    {
        let deg = match (prev, out.last()) {
            (Some(p), Some(d)) => d + wrap_angle(s.heading - p).to_degrees(),
            _ => s
                .heading
                .rem_euclid(2.0 * std::f64::consts::PI)
                .to_degrees(),
        };
        out.push(deg);
        prev = Some(s.heading);
    }
    let lo = out.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = out.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if lo.is_finite() && hi.is_finite() {
        let mid = (lo + hi) / 2.0;
        let shift = -360.0 * ((mid - 180.0) / 360.0).ceil();
        for d in &mut out {
            *d += shift;
        }
    }
    out
}

/// A linear f64 axis whose ticks are the given values (multiples of the heading grid step).
#[derive(Debug, Clone)]
struct GridAxis {
    lo: f64,
    hi: f64,
    keys: Vec<f64>,
}

impl Ranged for GridAxis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        let f = (value - self.lo) / (self.hi - self.lo);
        (f64::from(limit.0) + f * f64::from(limit.1 - limit.0)).round() as i32
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            return Vec::new();
        }
        let n = hint.max_num_points().max(1);
        let every = self.keys.len().div_ceil(n).max(1);
        self.keys.iter().copied().step_by(every).collect()
    }

    fn range(&self) -> Range<f64> {
        self.lo..self.hi
    }
}

/// The commanded heading of every robot over time, like the paper's Fig. 4, as SVG text.
///
/// One chart per robot (stacked, titled with the agent label): the heading of step k holds
/// from t = kT to t = (k+1)T, drawn as a step line with a marker at every commanded step,
/// in degrees on the orientation grid (y ticks every 360°/n_ψ when that gives at most 13 ticks)
/// and unwrapped (a turn from 330° to 0° goes up to 360°, it does not jump down; each curve is
/// shifted by a multiple of 360° to be centred in (−180°, 180°]); a dashed vertical line marks
/// the mission end t = N·T (explained in the figure title). Drawn by plotters (see the [module
/// docs](crate::render)); the series carry no `class` attributes, the chart titles are the
/// agent labels.
///
/// Errors: see [`RenderError`].
pub fn headings_svg(scenario: &Scenario, plan: &Plan) -> Result<String, RenderError> {
    let c = Checked::new(scenario, plan)?;
    let n = c.n_agents();
    let times: Vec<f64> = (0..c.steps).map(|k| c.time(k)).collect();
    let t_last = times.last().copied().unwrap_or(0.0);
    let t_max = if t_last > 0.0 {
        t_last
    } else {
        scenario.params.sampling_period.max(1.0)
    };
    let t_end = plan.horizon as f64 * scenario.params.sampling_period;
    let grid = 360.0 / scenario.params.orientations.max(1) as f64;
    let height = HEADING_H * n as u32 + 40;
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (CHART_W, height)).into_drawing_area();
        root.fill(&WHITE).map_err(chart_err)?;
        let root = root
            .titled(
                &if t_end > 0.0 && t_end <= t_max {
                    format!(
                        "{}: commanded headings (step lines; dashed: mission end t = N·T = {} s)",
                        scenario.name,
                        num(t_end, 2)
                    )
                } else {
                    format!("{}: commanded headings (step lines)", scenario.name)
                },
                ("sans-serif", 20).into_font().style(FontStyle::Bold),
            )
            .map_err(chart_err)?;
        let areas = root.split_evenly((n, 1));
        for (i, area) in areas.iter().enumerate() {
            let deg = unwrapped_headings_deg(plan, i);
            let lo_v = deg.iter().copied().fold(f64::INFINITY, f64::min);
            let hi_v = deg.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let lo = ((lo_v - grid / 2.0) / grid).floor() * grid;
            let hi = ((hi_v + grid / 2.0) / grid).ceil() * grid;
            let mut tick = grid;
            while (hi - lo) / tick > 12.0 {
                tick *= 2.0;
            }
            let keys: Vec<f64> = super::scene::ticks(lo, hi, tick);
            let colour = rgb(agent_colour(scenario, i));
            let mut chart = ChartBuilder::on(area)
                .caption(scenario.agent_label(i), ("sans-serif", 15))
                .margin_left(10)
                .margin_right(20)
                .margin_bottom(4)
                .x_label_area_size(36)
                .y_label_area_size(62)
                .build_cartesian_2d(0.0..t_max, GridAxis { lo, hi, keys })
                .map_err(chart_err)?;
            chart
                .configure_mesh()
                .x_desc("time [s]")
                .y_desc("heading [°]")
                .x_labels(12)
                .x_label_formatter(&|v| num(*v, 1))
                .y_label_formatter(&|v| format!("{}°", num(*v, 0)))
                .light_line_style(WHITE.mix(0.0))
                .bold_line_style(BLACK.mix(0.12))
                .label_style(("sans-serif", 12))
                .axis_desc_style(("sans-serif", 13))
                .draw()
                .map_err(chart_err)?;
            let mut steps: Vec<(f64, f64)> = Vec::with_capacity(2 * deg.len());
            for (k, d) in deg.iter().enumerate() {
                steps.push((times[k], *d));
                if let Some(t_next) = times.get(k + 1) {
                    steps.push((*t_next, *d));
                }
            }
            chart
                .draw_series(LineSeries::new(steps, colour.stroke_width(2)))
                .map_err(chart_err)?;
            chart
                .draw_series(
                    times
                        .iter()
                        .zip(&deg)
                        .map(|(t, d)| Circle::new((*t, *d), 3, colour.filled())),
                )
                .map_err(chart_err)?;
            if t_end > 0.0 && t_end <= t_max {
                chart
                    .draw_series(DashedLineSeries::new(
                        vec![(t_end, lo), (t_end, hi)],
                        6,
                        4,
                        BLACK.mix(0.6).stroke_width(1),
                    ))
                    .map_err(chart_err)?;
            }
        }
        root.present().map_err(chart_err)?;
    }
    Ok(buf)
}

/// The time axis of [`trace_svg_with_axis`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TimeAxis {
    /// Linear seconds from 0.
    Linear,
    /// Logarithmic seconds; times at or below the floor (a tenth of the first positive time,
    /// at least 1 ms) are drawn at the floor.
    Log,
    /// Logarithmic when the positive times span at least two decades, else linear.
    #[default]
    Auto,
}

/// One point of a solve trace: `(time_s, incumbent, bound)`, the fields of
/// `rccs_backends::TracePoint` (convert with `trace.iter().map(|p| (p.time_s, p.incumbent, p.bound))`).
pub type TraceSample = (f64, Option<f64>, Option<f64>);

/// The incumbent and bound of a solve over time, as SVG text, with [`TimeAxis::Auto`].
///
/// See [`trace_svg_with_axis`].
pub fn trace_svg(points: &[TraceSample], title: &str) -> Result<String, RenderError> {
    trace_svg_with_axis(points, title, TimeAxis::Auto)
}

/// The incumbent (red) and best dual bound (blue) of a solve over time, as SVG text.
///
/// Both are drawn as step lines (a value holds until the next report) with a marker at every
/// report, from the time of their first finite value to the last time of the trace; the legend
/// gives the final values and the gap `|incumbent − bound| / |incumbent|`. Non-finite values
/// (an infinite bound before the root) count as missing. Points need not be sorted.
///
/// Errors: [`RenderError::InvalidTraceTime`] for a NaN, infinite or negative time,
/// [`RenderError::EmptyTrace`] if no point has a finite incumbent or bound.
pub fn trace_svg_with_axis(
    points: &[TraceSample],
    title: &str,
    axis: TimeAxis,
) -> Result<String, RenderError> {
    for (index, p) in points.iter().enumerate() {
        if !(p.0.is_finite() && p.0 >= 0.0) {
            return Err(RenderError::InvalidTraceTime { index, time: p.0 });
        }
    }
    let mut sorted: Vec<TraceSample> = points.to_vec();
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
    let finite = |v: Option<f64>| v.filter(|x| x.is_finite());
    let inc: Vec<(f64, f64)> = sorted
        .iter()
        .filter_map(|p| finite(p.1).map(|v| (p.0, v)))
        .collect();
    let bnd: Vec<(f64, f64)> = sorted
        .iter()
        .filter_map(|p| finite(p.2).map(|v| (p.0, v)))
        .collect();
    if inc.is_empty() && bnd.is_empty() {
        return Err(RenderError::EmptyTrace);
    }
    let t_last = sorted.last().map(|p| p.0).unwrap_or(0.0);
    let first_pos = sorted.iter().map(|p| p.0).find(|t| *t > 0.0);
    let log = match axis {
        TimeAxis::Linear => false,
        TimeAxis::Log => first_pos.is_some(),
        TimeAxis::Auto => first_pos.is_some_and(|t0| t_last / t0 >= 100.0),
    };
    let values = inc.iter().chain(&bnd).map(|p| p.1);
    let lo_v = values.clone().fold(f64::INFINITY, f64::min);
    let hi_v = values.fold(f64::NEG_INFINITY, f64::max);
    // At least ±2% of the magnitude, so a flat trace does not zoom into rounding noise.
    let pad = ((hi_v - lo_v) * 0.08).max(0.02 * lo_v.abs().max(hi_v.abs()).max(1.0));
    let y = (lo_v - pad)..(hi_v + pad);

    let steps = |pts: &[(f64, f64)]| -> Vec<(f64, f64)> {
        let mut out = Vec::with_capacity(2 * pts.len() + 1);
        for (k, p) in pts.iter().enumerate() {
            out.push(*p);
            let t_next = pts.get(k + 1).map(|q| q.0).unwrap_or(t_last);
            out.push((t_next, p.1));
        }
        out
    };
    let inc_final = inc.last().map(|p| p.1);
    let bnd_final = bnd.last().map(|p| p.1);
    let gap = match (inc_final, bnd_final) {
        (Some(i), Some(b)) if i != 0.0 => Some((i - b).abs() / i.abs()),
        (Some(i), Some(b)) if i == b => Some(0.0),
        _ => None,
    };
    let series = TraceSeries {
        incumbent: steps(&inc),
        incumbent_marks: inc,
        bound: steps(&bnd),
        bound_marks: bnd,
        incumbent_label: match inc_final {
            Some(v) => format!("incumbent (final {})", num(v, 4)),
            None => "incumbent (none)".into(),
        },
        bound_label: match (bnd_final, gap) {
            (Some(v), Some(g)) => {
                format!("bound (final {}, gap {}%)", num(v, 4), num(100.0 * g, 2))
            }
            (Some(v), None) => format!("bound (final {})", num(v, 4)),
            (None, _) => "bound (none)".into(),
        },
    };

    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (CHART_W, 460)).into_drawing_area();
        root.fill(&WHITE).map_err(chart_err)?;
        if log {
            let floor = (first_pos.unwrap_or(1.0) / 10.0).max(1e-3);
            let hi = t_last.max(floor * 10.0);
            let clamp = |v: Vec<(f64, f64)>| -> Vec<(f64, f64)> {
                v.into_iter().map(|(t, y)| (t.max(floor), y)).collect()
            };
            let s = TraceSeries {
                incumbent: clamp(series.incumbent),
                incumbent_marks: clamp(series.incumbent_marks),
                bound: clamp(series.bound),
                bound_marks: clamp(series.bound_marks),
                ..series
            };
            draw_trace(
                &root,
                (floor..hi).log_scale(),
                y,
                title,
                "time [s] (log scale)",
                &s,
            )?;
        } else {
            let hi = if t_last > 0.0 { t_last * 1.02 } else { 1.0 };
            draw_trace(&root, 0.0..hi, y, title, "time [s]", &series)?;
        }
        root.present().map_err(chart_err)?;
    }
    Ok(buf)
}

/// The data of a trace chart.
struct TraceSeries {
    incumbent: Vec<(f64, f64)>,
    incumbent_marks: Vec<(f64, f64)>,
    bound: Vec<(f64, f64)>,
    bound_marks: Vec<(f64, f64)>,
    incumbent_label: String,
    bound_label: String,
}

/// Draws a trace chart on `root` with the time coordinate `x`.
fn draw_trace<X>(
    root: &DrawingArea<SVGBackend<'_>, Shift>,
    x: X,
    y: Range<f64>,
    title: &str,
    x_desc: &str,
    s: &TraceSeries,
) -> Result<(), RenderError>
where
    X: AsRangedCoord<Value = f64>,
    X::CoordDescType: ValueFormatter<f64>,
{
    // Enough decimals to tell ticks about a tenth of the range apart.
    let y_decimals = (-((y.end - y.start) / 10.0).log10()).ceil().clamp(0.0, 6.0) as usize;
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 20).into_font().style(FontStyle::Bold))
        .margin(14)
        .x_label_area_size(44)
        .y_label_area_size(80)
        .build_cartesian_2d(x, y)
        .map_err(chart_err)?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc("objective")
        .x_label_formatter(&|v| num(*v, 3))
        .y_label_formatter(&|v| num(*v, y_decimals))
        .light_line_style(WHITE.mix(0.0))
        .bold_line_style(BLACK.mix(0.12))
        .label_style(("sans-serif", 12))
        .axis_desc_style(("sans-serif", 14))
        .draw()
        .map_err(chart_err)?;
    let red = RGBColor(0xd6, 0x27, 0x28);
    let blue = RGBColor(0x1f, 0x77, 0xb4);
    for (line, marks, colour, label) in [
        (&s.incumbent, &s.incumbent_marks, red, &s.incumbent_label),
        (&s.bound, &s.bound_marks, blue, &s.bound_label),
    ] {
        chart
            .draw_series(LineSeries::new(
                line.iter().copied(),
                colour.stroke_width(2),
            ))
            .map_err(chart_err)?
            .label(label.as_str())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
            });
        chart
            .draw_series(marks.iter().map(|p| Circle::new(*p, 3, colour.filled())))
            .map_err(chart_err)?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.4))
        .label_font(("sans-serif", 13))
        .draw()
        .map_err(chart_err)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn palette_colours_parse() {
        assert_eq!(rgb("#1f77b4"), RGBColor(0x1f, 0x77, 0xb4));
        assert_eq!(rgb("bad"), RGBColor(0, 0, 0));
    }
}

//! The figures of a closed-loop simulation (`rccs simulate`): planned against simulated paths, each light link's state over time, and the Monte-Carlo error histogram.

use plotters::prelude::*;
use rccs_model::geometry::Vec2;
use rccs_model::plan::Plan;
use rccs_model::scenario::Scenario;
use rccs_sim::report::{Contact, Trace};
use rccs_sim::SimReport;
use svg::node::element::{Circle as SvgCircle, Group, Line, Rectangle, Title};
use svg::Document;

use super::scene::{self, Frame, RobotStyle};
use super::{agent_colour, Checked, RenderError};
use rccs_model::fmt::num as fmt_num;

/// Font size of labels [px].
const FONT: f64 = 13.0;
/// Width of the legend column [px].
const LEGEND_W: f64 = 230.0;

/// The first run's trace, checked against the scenario's agent count.
fn trace<'a>(scenario: &Scenario, report: &'a SimReport) -> Result<&'a Trace, RenderError> {
    let t = report
        .first
        .trace
        .as_ref()
        .ok_or(RenderError::NoSimulationTrace)?;
    let n = scenario.n_agents();
    if t.position.len() != n || t.time_s.is_empty() {
        return Err(RenderError::AgentCountMismatch {
            plan: t.position.len(),
            scenario: n,
        });
    }
    for (i, p) in t.position.iter().enumerate() {
        if p.len() != t.time_s.len() || p.iter().any(|q| !(q[0].is_finite() && q[1].is_finite())) {
            return Err(RenderError::NonFinite {
                what: format!("the simulated positions of {}", scenario.agent_label(i)),
            });
        }
    }
    Ok(t)
}

/// The trace sample closest to time `t`.
fn sample_at(tr: &Trace, t: f64) -> usize {
    tr.time_s
        .iter()
        .enumerate()
        .min_by(|a, b| (a.1 - t).abs().total_cmp(&(b.1 - t).abs()))
        .map_or(0, |(i, _)| i)
}

/// Planned against simulated paths, as SVG text: the plan's straight segments (dashed, a marker
/// per step) and the path the closed loop drove (solid) for every robot, over the region with
/// the obstacles, their grown outlines and the targets; the simulated end poses; a ring where a
/// physical body collided (class `collision-marker`, at the deepest instant) or the padded body
/// entered the safety margin (`margin-marker`); the maximum tracking error beside the paper's
/// 0.078 m in the title.
///
/// Classes and ids: `planned-path` / `planned-path-{i}`, `sim-path` / `sim-path-{i}`,
/// `pose-end` / `pose-end-{i}` (simulated), `obstacle`, `obstacle-grown`, `target` as in
/// [`super::trajectories_svg`], `legend`.
///
/// Errors: the plan's ([`RenderError`]), and [`RenderError::NoSimulationTrace`] for a report
/// without the first run's trace.
pub fn tracking_svg(
    scenario: &Scenario,
    plan: &Plan,
    report: &SimReport,
) -> Result<String, RenderError> {
    let c = Checked::new(scenario, plan)?;
    let tr = trace(scenario, report)?;
    let region = &scenario.region;
    let (left, top) = (70.0, 60.0);
    let frame = Frame::new(region, 720.0, left, top);
    let n = c.n_agents();
    let legend_h = (n + 8) as f64 * (FONT + 9.0);
    let width = (left + frame.width + 30.0 + LEGEND_W).round();
    let height = (top + frame.height + 60.0)
        .max(top + legend_h + 20.0)
        .round();
    let run = &report.first;

    let mut doc = Document::new()
        .set("width", width)
        .set("height", height)
        .set("viewBox", (0, 0, width, height))
        .set("font-family", "sans-serif")
        .set("class", "rccs-tracking")
        .add(Title::new(format!(
            "{}: planned and simulated paths",
            scenario.name
        )))
        .add(scene::arrow_markers(scenario).add(scene::region_clip(&frame, "clip-region")))
        .add(scene::page(width, height))
        .add(
            scene::text(
                format!(
                    "{}: planned (dashed) and simulated (solid) paths",
                    scenario.name
                ),
                left,
                top - 30.0,
                FONT + 3.0,
            )
            .set("class", "figure-title")
            .set("font-weight", "bold"),
        )
        .add(
            scene::text(
                format!(
                    "K_p = {}, dt = {} s: max tracking error {} m (paper, Gazebo: {} m); {} \
                     collision(s), {} margin intrusion(s)",
                    fmt_num(report.options.kp, 3),
                    fmt_num(report.options.dt, 4),
                    fmt_num(run.max_error_m, 3),
                    fmt_num(report.paper_max_tracking_error_m, 3),
                    run.collisions.len(),
                    run.margin_intrusions.len()
                ),
                left,
                top - 10.0,
                FONT,
            )
            .set("class", "figure-subtitle"),
        )
        .add(scene::region_ground(&frame))
        .add(scene::axes(&frame, region, FONT - 1.0, true));

    let mut world =
        scene::world_with_obstacles(&frame, "clip-region", &c.grown, &scenario.obstacles);
    for (e, t) in scenario.targets.iter().enumerate() {
        world = world.add(scene::target(
            &frame,
            t,
            format!("target-{e}"),
            Some(format!("target {e}")),
            FONT - 2.0,
        ));
    }
    doc = doc.add(world).add(scene::region_border(&frame, 1.2));

    let marker_r = (frame.len(scenario.params.robot_size) / 10.0).clamp(1.5, 3.5);
    let mut paths = Group::new().set("class", "paths");
    for i in 0..n {
        let colour = agent_colour(scenario, i);
        let label = scenario.agent_label(i);
        let planned: Vec<Vec2> = (0..c.steps)
            .filter_map(|k| scene::position(plan, i, k).map(|p| p.0))
            .collect();
        paths = paths.add(
            scene::path_through(&frame, planned.iter().copied())
                .set("class", "planned-path")
                .set("id", format!("planned-path-{i}"))
                .set("data-agent", label.clone())
                .set("fill", "none")
                .set("stroke", colour)
                .set("stroke-width", 1.6)
                .set("stroke-opacity", 0.7)
                .set("stroke-dasharray", "6 4"),
        );
        for (k, p) in planned.iter().enumerate() {
            paths = paths.add(scene::step_marker(&frame, *p, k, colour, marker_r));
        }
        let sim: Vec<Vec2> = tr.position[i]
            .iter()
            .map(|p| Vec2::new(p[0], p[1]))
            .collect();
        paths = paths.add(
            scene::path_through(&frame, sim.iter().copied())
                .set("class", "sim-path")
                .set("id", format!("sim-path-{i}"))
                .set("data-agent", label)
                .set("fill", "none")
                .set("stroke", colour)
                .set("stroke-width", 2.2)
                .set("stroke-linejoin", "round")
                .set("stroke-linecap", "round"),
        );
    }
    doc = doc.add(paths);

    let mut poses = Group::new().set("class", "poses");
    let last = tr.time_s.len() - 1;
    for i in 0..n {
        let p = tr.position[i][last];
        let psi = tr.heading[i].get(last).copied().unwrap_or(0.0);
        poses = poses.add(scene::robot(
            &frame,
            scenario,
            i,
            Vec2::new(p[0], p[1]),
            psi,
            RobotStyle {
                fill_opacity: 0.45,
                dashed: false,
                stroke_width: 1.5,
            },
            "pose-end",
            format!("pose-end-{i}"),
        ));
    }
    doc = doc.add(poses);

    let mut marks = Group::new().set("class", "contacts");
    let ring = |class: &str, colour: &str, e: &rccs_sim::report::ContactEvent| {
        let at = sample_at(tr, e.max_depth_time_s);
        let p = tr.position[e.agent.min(n - 1)][at];
        let (x, y) = frame.px(p[0], p[1]);
        let with = match e.contact {
            Contact::Obstacle { obstacle } => format!("obstacles[{obstacle}]"),
            Contact::Robot { other } => scenario.agent_label(other.min(n - 1)),
            Contact::Region => "the area's edge".to_string(),
        };
        SvgCircle::new()
            .set("class", class)
            .set("cx", x)
            .set("cy", y)
            .set("r", frame.len(scenario.body_side()) * 0.6)
            .set("fill", "none")
            .set("stroke", colour)
            .set("stroke-width", 2.5)
            .add(Title::new(format!(
                "{} and {with}, {}–{} s, {} m deep",
                scenario.agent_label(e.agent.min(n - 1)),
                fmt_num(e.start_s, 2),
                fmt_num(e.end_s, 2),
                fmt_num(e.max_depth_m, 3)
            )))
    };
    for e in &run.margin_intrusions {
        marks = marks.add(ring("margin-marker", "#ff9f1c", e));
    }
    for e in &run.collisions {
        marks = marks.add(ring("collision-marker", "#d62728", e));
    }
    doc = doc.add(marks);
    doc = doc.add(tracking_legend(
        scenario,
        left + frame.width + 30.0,
        top,
        legend_h,
    ));
    Ok(doc.to_string())
}

fn tracking_legend(s: &Scenario, x: f64, y: f64, h: f64) -> Group {
    let row = FONT + 9.0;
    let mut g = Group::new().set("class", "legend").set("id", "legend").add(
        Rectangle::new()
            .set("x", x - 8.0)
            .set("y", y - 6.0)
            .set("width", LEGEND_W - 10.0)
            .set("height", h)
            .set("fill", "#fff")
            .set("stroke", "#999"),
    );
    let mut ty = y + row / 2.0;
    for i in 0..s.n_agents() {
        g = g.add(
            Group::new()
                .set("class", "legend-entry")
                .set("id", format!("legend-{i}"))
                .add(
                    Line::new()
                        .set("x1", x)
                        .set("y1", ty)
                        .set("x2", x + 28.0)
                        .set("y2", ty)
                        .set("stroke", agent_colour(s, i))
                        .set("stroke-width", 2.5),
                )
                .add(scene::text(
                    s.agent_label(i),
                    x + 36.0,
                    ty + FONT * 0.35,
                    FONT,
                )),
        );
        ty += row;
    }
    ty += row * 0.3;
    let line = |dash: Option<&str>| {
        let mut l = Line::new()
            .set("x1", x)
            .set("y1", 0)
            .set("x2", x + 28.0)
            .set("y2", 0)
            .set("stroke", "#404040")
            .set("stroke-width", 2);
        if let Some(d) = dash {
            l = l.set("stroke-dasharray", d);
        }
        l
    };
    let entries: Vec<(&str, String, Box<dyn svg::Node>)> = vec![
        (
            "planned",
            "planned (straight steps)".into(),
            Box::new(line(Some("6 4"))),
        ),
        (
            "simulated",
            "simulated (closed loop)".into(),
            Box::new(line(None)),
        ),
        (
            "collision",
            "collision (physical body)".into(),
            Box::new(
                SvgCircle::new()
                    .set("cx", x + 14.0)
                    .set("cy", 0)
                    .set("r", 7)
                    .set("fill", "none")
                    .set("stroke", "#d62728")
                    .set("stroke-width", 2.5),
            ),
        ),
        (
            "margin",
            "inside the safety margin".into(),
            Box::new(
                SvgCircle::new()
                    .set("cx", x + 14.0)
                    .set("cy", 0)
                    .set("r", 7)
                    .set("fill", "none")
                    .set("stroke", "#ff9f1c")
                    .set("stroke-width", 2.5),
            ),
        ),
        (
            "obstacle",
            "obstacle (grown: dashed)".into(),
            Box::new(
                Rectangle::new()
                    .set("x", x + 4.0)
                    .set("y", -7)
                    .set("width", 20)
                    .set("height", 14)
                    .set("fill", "#2b2b2b"),
            ),
        ),
        (
            "target",
            "target".into(),
            Box::new(
                Rectangle::new()
                    .set("x", x + 4.0)
                    .set("y", -7)
                    .set("width", 20)
                    .set("height", 14)
                    .set("fill", "#2ca02c"),
            ),
        ),
    ];
    for (id, label, node) in entries {
        g = g.add(
            Group::new()
                .set("class", "legend-entry")
                .set("id", format!("legend-{id}"))
                .add(
                    Group::new()
                        .set("transform", format!("translate(0 {})", fmt_num(ty, 2)))
                        .add(node),
                )
                .add(scene::text(label, x + 36.0, ty + FONT * 0.35, FONT)),
        );
        ty += row;
    }
    g
}

/// Each planned link's state over time and the chain's, as SVG text: one row per distinct link
/// of the plan (`link-row`, id `link-row-{from}-{to}`), green where it held (true circular
/// cone, exact line of sight, no facing; class `link-held`), red where it was planned and did
/// not (`link-failed`), blank where that step does not plan it; a last row for the chain base →
/// leader over the links that held (`chain-row`, its runs `chain-held` / `chain-broken`). The
/// sample instants kT are solid lines (`sample-instant`), the rotation windows [kT, kT + Δt)
/// shaded (`rotation-window`).
///
/// Errors: [`RenderError::NoSimulationTrace`] without the first run's trace.
pub fn chain_svg(scenario: &Scenario, report: &SimReport) -> Result<String, RenderError> {
    let tr = trace(scenario, report)?;
    let run = &report.first;
    let (label_w, left_pad, top): (f64, f64, f64) = (170.0, 20.0, 70.0);
    let plot_w: f64 = 760.0;
    let row_h: f64 = 24.0;
    let rows = tr.links.len() + 1;
    let x0 = left_pad + label_w;
    let height = (top + rows as f64 * row_h + 70.0).round();
    let width = (x0 + plot_w + 30.0).round();
    let t_end = run.duration_s.max(*tr.time_s.last().unwrap_or(&0.0));
    if !(t_end.is_finite() && t_end > 0.0) {
        return Err(RenderError::NonFinite {
            what: "the simulated duration".into(),
        });
    }
    let px = |t: f64| x0 + plot_w * (t / t_end).clamp(0.0, 1.0);
    let round = |v: f64| (v * 100.0).round() / 100.0;
    let period = scenario.params.sampling_period;
    let delay = report.rotation_delay_s;

    let mut doc = Document::new()
        .set("width", width)
        .set("height", height)
        .set("viewBox", (0, 0, width, height))
        .set("font-family", "sans-serif")
        .set("class", "rccs-chain")
        .add(Title::new(format!(
            "{}: light links over time",
            scenario.name
        )))
        .add(scene::page(width, height))
        .add(
            scene::text(
                format!(
                    "{}: planned links over time (true cones, exact line of sight, no facing)",
                    scenario.name
                ),
                left_pad,
                26.0,
                FONT + 3.0,
            )
            .set("class", "figure-title")
            .set("font-weight", "bold"),
        )
        .add(
            scene::text(
                format!(
                    "chain held {} % of the time, at {} of {} instants kT + Δt (Δt = {} s, shaded: \
                     rotation windows; lines: kT)",
                    fmt_num(100.0 * run.chain.fraction_held, 1),
                    run.chain.at_kt_plus_dt.iter().filter(|&&b| b).count(),
                    run.chain.at_kt_plus_dt.len(),
                    fmt_num(delay, 2)
                ),
                left_pad,
                48.0,
                FONT,
            )
            .set("class", "figure-subtitle"),
        );

    // One row per link, then the chain.
    let runs_of = |states: &[Option<bool>]| {
        let mut out: Vec<(f64, f64, Option<bool>)> = Vec::new();
        for (idx, s) in states.iter().enumerate() {
            let t0 = tr.time_s[idx];
            let t1 = tr.time_s.get(idx + 1).copied().unwrap_or(t_end);
            match out.last_mut() {
                Some(last) if last.2 == *s && (last.1 - t0).abs() < 1e-9 => last.1 = t1,
                _ => out.push((t0, t1, *s)),
            }
        }
        out
    };
    let bar = |class: &str, fill: &str, t0: f64, t1: f64, y: f64| {
        Rectangle::new()
            .set("class", class)
            .set("x", round(px(t0)))
            .set("y", round(y + 4.0))
            .set("width", round((px(t1) - px(t0)).max(0.5)))
            .set("height", round(row_h - 8.0))
            .set("fill", fill)
            .add(Title::new(format!(
                "{}–{} s",
                fmt_num(t0, 2),
                fmt_num(t1, 2)
            )))
    };
    let n = scenario.n_agents();
    for (r, &(from, to)) in tr.links.iter().enumerate() {
        let y = top + r as f64 * row_h;
        let name = format!(
            "{} → {}",
            scenario.agent_label(from.min(n - 1)),
            scenario.agent_label(to.min(n - 1))
        );
        let mut g = Group::new()
            .set("class", "link-row")
            .set("id", format!("link-row-{from}-{to}"))
            .add(scene::text(
                name,
                left_pad,
                y + row_h / 2.0 + FONT * 0.35,
                FONT,
            ));
        let states = tr.link_state.get(r).map(Vec::as_slice).unwrap_or(&[]);
        for (t0, t1, s) in runs_of(states) {
            match s {
                Some(true) => g = g.add(bar("link-held", "#2ca02c", t0, t1, y)),
                Some(false) => g = g.add(bar("link-failed", "#d62728", t0, t1, y)),
                None => {}
            }
        }
        doc = doc.add(g);
    }
    let y = top + tr.links.len() as f64 * row_h;
    let mut g = Group::new()
        .set("class", "chain-row")
        .set("id", "chain-row")
        .add(
            scene::text(
                "chain base → leader",
                left_pad,
                y + row_h / 2.0 + FONT * 0.35,
                FONT,
            )
            .set("font-weight", "bold"),
        );
    let chain: Vec<Option<bool>> = tr.chain.iter().map(|&b| Some(b)).collect();
    for (t0, t1, s) in runs_of(&chain) {
        g = if s == Some(true) {
            g.add(bar("chain-held", "#1a6e1a", t0, t1, y))
        } else {
            g.add(bar("chain-broken", "#8b0000", t0, t1, y))
        };
    }
    // Rotation windows and sample instants.
    let bottom = top + rows as f64 * row_h;
    let mut grid = Group::new().set("class", "time-grid");
    let steps = (t_end / period).round() as usize;
    for k in 0..=steps {
        let t = k as f64 * period;
        if delay > 0.0 && t < t_end {
            grid = grid.add(
                Rectangle::new()
                    .set("class", "rotation-window")
                    .set("x", round(px(t)))
                    .set("y", top)
                    .set("width", round(px((t + delay).min(t_end)) - px(t)))
                    .set("height", round(bottom - top))
                    .set("fill", "#f2c200")
                    .set("fill-opacity", 0.3),
            );
        }
        grid = grid
            .add(
                Line::new()
                    .set("class", "sample-instant")
                    .set("x1", round(px(t)))
                    .set("y1", top - 4.0)
                    .set("x2", round(px(t)))
                    .set("y2", bottom + 4.0)
                    .set("stroke", "#606060")
                    .set("stroke-width", 1),
            )
            .add(
                scene::text(fmt_num(t, 1), px(t), bottom + 4.0 + FONT + 2.0, FONT - 2.0)
                    .set("text-anchor", "middle"),
            );
        if k < steps {
            grid = grid.add(
                scene::text(
                    format!("k={k}"),
                    px(t + period / 2.0),
                    top - 8.0,
                    FONT - 3.0,
                )
                .set("text-anchor", "middle")
                .set("fill", "#606060"),
            );
        }
    }
    grid = grid.add(
        scene::text(
            "time [s]",
            px(t_end / 2.0),
            bottom + 2.0 * FONT + 14.0,
            FONT,
        )
        .set("text-anchor", "middle"),
    );
    doc = doc.add(grid);

    doc = doc.add(g).add(
        Rectangle::new()
            .set("x", x0)
            .set("y", top)
            .set("width", plot_w)
            .set("height", round(bottom - top))
            .set("fill", "none")
            .set("stroke", "#000"),
    );
    Ok(doc.to_string())
}

/// The histogram of the Monte-Carlo runs' maximum tracking errors, with the paper's 0.078 m
/// marked (dashed), as SVG text, drawn by plotters (bars and the mark carry no classes; the
/// caption names the number of runs).
///
/// Errors: [`RenderError::SingleRun`] without a Monte-Carlo summary.
pub fn error_histogram_svg(report: &SimReport) -> Result<String, RenderError> {
    let mc = report.monte_carlo.as_ref().ok_or(RenderError::SingleRun)?;
    let errors: Vec<f64> = mc.runs.iter().map(|r| r.max_error_m).collect();
    if errors.iter().any(|e| !e.is_finite()) {
        return Err(RenderError::NonFinite {
            what: "a run's maximum tracking error".into(),
        });
    }
    let paper = report.paper_max_tracking_error_m;
    let hi_data = errors.iter().copied().fold(0.0, f64::max);
    let hi = (hi_data.max(paper) * 1.1).max(1e-3);
    let lo_data = errors.iter().copied().fold(f64::INFINITY, f64::min);
    let bins = ((errors.len() as f64).sqrt().ceil() as usize).clamp(5, 40);
    // Bins over the data's range (a single value gets a narrow bin around it).
    let (b0, b1) = if hi_data - lo_data > 1e-12 {
        (lo_data, hi_data)
    } else {
        (lo_data - 5e-4, hi_data + 5e-4)
    };
    let w = (b1 - b0) / bins as f64;
    let mut counts = vec![0usize; bins];
    for e in &errors {
        let b = (((e - b0) / w).floor() as usize).min(bins - 1);
        counts[b] += 1;
    }
    let top = counts.iter().copied().max().unwrap_or(1).max(1) as f64 * 1.15;
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (820, 420)).into_drawing_area();
        let err = |e: &dyn std::fmt::Display| RenderError::Chart(e.to_string());
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                format!(
                    "{}: maximum tracking error of {} runs (K_p = {}, speed σ = {} m/s, turn σ = {} rad/s)",
                    report.scenario,
                    errors.len(),
                    fmt_num(report.options.kp, 3),
                    fmt_num(report.options.noise.speed_std, 4),
                    fmt_num(report.options.noise.turn_rate_std, 4)
                ),
                ("sans-serif", 16),
            )
            .margin(16)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(0.0..hi.max(b1 * 1.05), 0.0..top)
            .map_err(|e| err(&e))?;
        chart
            .configure_mesh()
            .x_desc("maximum tracking error of a run [m]")
            .y_desc("runs")
            .x_label_formatter(&|v| fmt_num(*v, 3))
            .y_label_formatter(&|v| fmt_num(*v, 0))
            .light_line_style(WHITE.mix(0.0))
            .bold_line_style(BLACK.mix(0.12))
            .label_style(("sans-serif", 12))
            .axis_desc_style(("sans-serif", 13))
            .draw()
            .map_err(|e| err(&e))?;
        chart
            .draw_series(counts.iter().enumerate().map(|(b, &c)| {
                let x0 = b0 + b as f64 * w;
                // A hair narrower than the bin, so neighbouring bars stay apart.
                plotters::element::Rectangle::new(
                    [(x0 + 0.03 * w, 0.0), (x0 + 0.97 * w, c as f64)],
                    RGBColor(31, 119, 180).filled(),
                )
            }))
            .map_err(|e| err(&e))?
            .label("runs")
            .legend(|(x, y)| {
                plotters::element::Rectangle::new(
                    [(x, y - 5), (x + 14, y + 5)],
                    RGBColor(31, 119, 180).filled(),
                )
            });
        chart
            .draw_series(DashedLineSeries::new(
                vec![(paper, 0.0), (paper, top)],
                6,
                4,
                RED.stroke_width(2),
            ))
            .map_err(|e| err(&e))?
            .label(format!("paper, Gazebo: {} m", fmt_num(paper, 3)))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 14, y)], RED.stroke_width(2)));
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK.mix(0.4))
            .label_font(("sans-serif", 12))
            .draw()
            .map_err(|e| err(&e))?;
        root.present().map_err(|e| err(&e))?;
    }
    Ok(buf)
}

//! The trajectories figure (the paper's Fig. 2a): paths, start and end poses, final links, legend.

use rccs_model::plan::Plan;
use rccs_model::scenario::Scenario;
use svg::node::element::{Group, Line, Rectangle, Title};
use svg::Document;

use super::scene::{self, Frame, RobotStyle};
use super::{agent_colour, Checked, RenderError};
use rccs_model::fmt::num;

/// Font size of labels [px].
const FONT: f64 = 13.0;
/// Width of the legend column [px].
const LEGEND_W: f64 = 220.0;

/// The trajectories of a plan over its scenario, like the paper's Fig. 2a, as SVG text.
///
/// Draws the region with axes in metres (equal scales on x and y), the obstacles (filled) and
/// their outlines grown by the padded body (dashed), the targets (green with a white x,
/// labelled with the step of their visit), one `robot-path` per robot through all its
/// positions with a `step-marker` per step, the start pose (dashed oriented square) and end
/// pose (filled) of every robot, the links of the last step as arrows in the transmitter's
/// colour, and a legend with the agent labels. Classes and ids: see the [module
/// docs](crate::render).
///
/// Errors: see [`RenderError`] (empty plan, agent or step count mismatch, non-finite values,
/// invalid links or scenario geometry).
pub fn trajectories_svg(scenario: &Scenario, plan: &Plan) -> Result<String, RenderError> {
    let c = Checked::new(scenario, plan)?;
    let region = &scenario.region;
    let (left, top) = (70.0, 50.0);
    let frame = Frame::new(region, 720.0, left, top);
    let width = (left + frame.width + 30.0 + LEGEND_W).round();
    let height = (top + frame.height + 60.0)
        .max(top + legend_height(&c) + 20.0)
        .round();
    let last = c.steps - 1;

    let mut doc = Document::new()
        .set("width", width)
        .set("height", height)
        .set("viewBox", (0, 0, width, height))
        .set("font-family", "sans-serif")
        .set("class", "rccs-trajectories")
        .add(Title::new(format!("{}: trajectories", scenario.name)))
        .add(scene::arrow_markers(scenario).add(scene::region_clip(&frame, "clip-region")))
        .add(scene::page(width, height))
        .add(
            scene::text(
                format!(
                    "{}: trajectories (N = {}, N̄ = {}, T = {} s)",
                    scenario.name,
                    plan.horizon,
                    last,
                    num(scenario.params.sampling_period, 2)
                ),
                left,
                top - 22.0,
                FONT + 3.0,
            )
            .set("class", "figure-title")
            .set("font-weight", "bold"),
        )
        .add(scene::region_ground(&frame))
        .add(scene::axes(&frame, region, FONT - 1.0, true));

    // Obstacles, grown outlines and targets, clipped to the region.
    let mut world =
        scene::world_with_obstacles(&frame, "clip-region", &c.grown, &scenario.obstacles);
    for (e, t) in scenario.targets.iter().enumerate() {
        let label = match plan.target_visits.get(e) {
            Some(k) => format!("target {e} (k = {k})"),
            None => format!("target {e}"),
        };
        world = world.add(scene::target(
            &frame,
            t,
            format!("target-{e}"),
            Some(label),
            FONT - 2.0,
        ));
    }
    doc = doc.add(world).add(scene::region_border(&frame, 1.2));

    // Paths with step markers.
    let marker_r = (frame.len(scenario.params.robot_size) / 9.0).clamp(2.0, 4.0);
    let mut paths = Group::new().set("class", "robot-paths");
    for i in 0..c.n_agents() {
        let colour = agent_colour(scenario, i);
        let label = scenario.agent_label(i);
        let pts: Vec<_> = (0..c.steps)
            .filter_map(|k| scene::position(plan, i, k).map(|p| p.0))
            .collect();
        paths = paths.add(
            scene::path_through(&frame, pts.iter().copied())
                .set("class", "robot-path")
                .set("id", format!("robot-path-{i}"))
                .set("data-agent", label.clone())
                .set("fill", "none")
                .set("stroke", colour)
                .set("stroke-width", 2)
                .set("stroke-linejoin", "round")
                .set("stroke-linecap", "round"),
        );
        let mut steps = Group::new()
            .set("class", "robot-steps")
            .set("id", format!("robot-steps-{i}"))
            .set("data-agent", label);
        for (k, p) in pts.iter().enumerate() {
            steps = steps.add(scene::step_marker(&frame, *p, k, colour, marker_r));
        }
        paths = paths.add(steps);
    }
    doc = doc.add(paths);

    // Start and end poses.
    let mut poses = Group::new().set("class", "poses");
    for i in 0..c.n_agents() {
        if let Some((p, psi)) = scene::position(plan, i, 0) {
            poses = poses.add(scene::robot(
                &frame,
                scenario,
                i,
                p,
                psi,
                RobotStyle {
                    fill_opacity: 0.08,
                    dashed: true,
                    stroke_width: 1.3,
                },
                "pose-start",
                format!("pose-start-{i}"),
            ));
        }
        if let Some((p, psi)) = scene::position(plan, i, last) {
            poses = poses.add(scene::robot(
                &frame,
                scenario,
                i,
                p,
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
    }
    doc = doc.add(poses);

    // Links of the last step.
    let mut links = Group::new().set("class", "links").set("data-step", last);
    for l in plan.links_at(last) {
        if let (Some((a, _)), Some((b, _))) = (
            scene::position(plan, l.from, last),
            scene::position(plan, l.to, last),
        ) {
            links = links.add(
                scene::link_arrow(&frame, scenario, l.from, a, b, 2.0)
                    .set("id", format!("link-{}-{}", l.from, l.to))
                    .set("stroke-dasharray", "8 3"),
            );
        }
    }
    doc = doc.add(links);

    doc = doc.add(legend(&c, left + frame.width + 30.0, top, last));
    Ok(doc.to_string())
}

/// Height of the legend [px].
fn legend_height(c: &Checked<'_>) -> f64 {
    (c.n_agents() + 7) as f64 * (FONT + 9.0)
}

/// The legend: one entry per agent (path colour, label), then the symbols.
fn legend(c: &Checked<'_>, x: f64, y: f64, last: usize) -> Group {
    let s = c.scenario;
    let row = FONT + 9.0;
    let mut g = Group::new().set("class", "legend").set("id", "legend");
    g = g.add(
        Rectangle::new()
            .set("x", x - 8.0)
            .set("y", y - 6.0)
            .set("width", LEGEND_W - 10.0)
            .set("height", legend_height(c))
            .set("fill", "#fff")
            .set("stroke", "#999"),
    );
    let mut ty = y + row / 2.0;
    for i in 0..c.n_agents() {
        let colour = agent_colour(s, i);
        g = g.add(
            Group::new()
                .set("class", "legend-entry")
                .set("id", format!("legend-{i}"))
                .set("data-agent", s.agent_label(i))
                .add(
                    Line::new()
                        .set("x1", x)
                        .set("y1", ty)
                        .set("x2", x + 28.0)
                        .set("y2", ty)
                        .set("stroke", colour)
                        .set("stroke-width", 2.5),
                )
                .add(
                    svg::node::element::Circle::new()
                        .set("cx", x + 14.0)
                        .set("cy", ty)
                        .set("r", 3)
                        .set("fill", colour),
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
    let sym = |id: &str, label: String, node: Box<dyn svg::Node>, ty: f64| {
        let mut e = Group::new()
            .set("class", "legend-entry")
            .set("id", format!("legend-{id}"));
        e = e.add(node);
        e.add(scene::text(label, x + 36.0, ty + FONT * 0.35, FONT))
    };
    let rect = |fill: &str, stroke: &str, dash: Option<&str>, ty: f64| {
        let mut r = Rectangle::new()
            .set("x", x + 4.0)
            .set("y", ty - 7.0)
            .set("width", 20)
            .set("height", 14)
            .set("fill", fill)
            .set("stroke", stroke)
            .set("stroke-width", 1.2);
        if let Some(d) = dash {
            r = r.set("stroke-dasharray", d);
        }
        r
    };
    ty += row * 0.3;
    g = g.add(sym(
        "obstacle",
        "obstacle".into(),
        Box::new(rect("#2b2b2b", "#000", None, ty)),
        ty,
    ));
    ty += row;
    g = g.add(sym(
        "obstacle-grown",
        "grown by body + ε".into(),
        Box::new(rect("none", "#606060", Some("4 3"), ty)),
        ty,
    ));
    ty += row;
    g = g.add(sym(
        "target",
        "target".into(),
        Box::new(rect("#2ca02c", "#1a6e1a", None, ty)),
        ty,
    ));
    ty += row;
    g = g.add(sym(
        "pose-start",
        "start pose (k = 0)".into(),
        Box::new(rect("none", "#404040", Some("3 2"), ty)),
        ty,
    ));
    ty += row;
    g = g.add(sym(
        "pose-end",
        format!("end pose (k = {last})"),
        Box::new(rect("#a0a0a0", "#404040", None, ty)),
        ty,
    ));
    ty += row;
    g = g.add(sym(
        "link",
        format!("link at k = {last}"),
        Box::new(
            Line::new()
                .set("x1", x)
                .set("y1", ty)
                .set("x2", x + 26.0)
                .set("y2", ty)
                .set("stroke", "#404040")
                .set("stroke-width", 2)
                .set("stroke-dasharray", "8 3")
                .set("marker-end", "url(#arrow-0)"),
        ),
        ty,
    ));
    g
}

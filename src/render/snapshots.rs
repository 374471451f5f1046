//! The snapshots figure (the paper's Fig. 3): one panel per step with robots, light cones and links.

use rccs_model::geometry::{GeometryError, Vec2};
use rccs_model::plan::Plan;
use rccs_model::scenario::Scenario;
use svg::node::element::{Group, Line, Polygon, Rectangle, Title};
use svg::Document;

use super::scene::{self, Frame, RobotStyle};
use super::{agent_colour, Checked, RenderError};
use rccs_model::fmt::num;

/// Longer side of the region in one panel [px].
const PANEL_LONG: f64 = 340.0;
/// Font size of tick labels [px].
const FONT: f64 = 10.0;
/// Space around a panel's region: left (tick labels), top (title), right, bottom (ticks).
const PAD_L: f64 = 34.0;
const PAD_T: f64 = 26.0;
const PAD_R: f64 = 14.0;
const PAD_B: f64 = 26.0;
/// Height of the figure title and legend rows above the panels [px].
const HEADER: f64 = 64.0;

/// One panel per step k = 0..=N̄ of a plan, like the paper's Fig. 3, as SVG text.
///
/// Panels sit in a grid (⌈√(N̄+1)⌉ columns), each titled `k = …, t = … s` and drawn with equal
/// scales on x and y: the obstacles and targets, every transmitter's (base and relays) full
/// light-cone polytope for its heading at step k (filled, in its colour) and the polytope shrunk
/// by d = ξ_max·Δt (dashed), the robots as oriented squares, the links of step k as arrows and
/// each robot's path up to k (dotted). Cones are clipped to the region. A legend of the agent
/// colours and symbols heads the figure. Classes and ids: see the [module docs](crate::render).
///
/// Errors: see [`RenderError`].
pub fn snapshots_svg(scenario: &Scenario, plan: &Plan) -> Result<String, RenderError> {
    let c = Checked::new(scenario, plan)?;
    let region = &scenario.region;
    let n_panels = c.steps;
    let cols = ((n_panels as f64).sqrt().ceil() as usize).max(1);
    let rows = n_panels.div_ceil(cols);
    let probe = Frame::new(region, PANEL_LONG, 0.0, 0.0);
    let cell_w = PAD_L + probe.width + PAD_R;
    let cell_h = PAD_T + probe.height + PAD_B;
    let width = (cols as f64 * cell_w + 20.0).max(760.0).round();
    let height = (HEADER + rows as f64 * cell_h + 10.0).round();

    let mut doc = Document::new()
        .set("width", width)
        .set("height", height)
        .set("viewBox", (0.0, 0.0, width, height))
        .set("font-family", "sans-serif")
        .set("class", "rccs-snapshots")
        .add(Title::new(format!("{}: snapshots", scenario.name)))
        .add(scene::page(width, height))
        .add(
            scene::text(
                format!(
                    "{}: snapshots, light cones (full: filled; shrunk by d = {} m: dashed) and links",
                    scenario.name,
                    num(c.shrink, 3)
                ),
                10.0,
                20.0,
                15.0,
            )
            .set("class", "figure-title")
            .set("font-weight", "bold"),
        )
        .add(legend(&c, 10.0, 44.0));

    let mut defs = scene::arrow_markers(scenario);
    let mut panels = Vec::with_capacity(n_panels);
    for k in 0..n_panels {
        let (col, row) = (k % cols, k / cols);
        let x0 = 10.0 + col as f64 * cell_w;
        let y0 = HEADER + row as f64 * cell_h;
        let frame = Frame::new(region, PANEL_LONG, x0 + PAD_L, y0 + PAD_T);
        let clip = format!("clip-panel-{k}");
        defs = defs.add(scene::region_clip(&frame, &clip));
        panels.push(panel(&c, &frame, k, &clip)?);
    }
    doc = doc.add(defs);
    for p in panels {
        doc = doc.add(p);
    }
    Ok(doc.to_string())
}

/// The panel of step `k`.
fn panel(c: &Checked<'_>, frame: &Frame, k: usize, clip: &str) -> Result<Group, RenderError> {
    let s = c.scenario;
    let plan = c.plan;
    let mut g = Group::new()
        .set("class", "panel")
        .set("id", format!("panel-{k}"))
        .set("data-step", k)
        .add(
            scene::text(
                format!("k = {k}, t = {} s", num(c.time(k), 2)),
                frame.left + frame.width / 2.0,
                frame.top - 8.0,
                FONT + 3.0,
            )
            .set("class", "panel-title")
            .set("text-anchor", "middle")
            .set("font-weight", "bold"),
        )
        .add(
            frame
                .region_rect()
                .set("class", "region")
                .set("fill", "#fff"),
        )
        .add(scene::axes(frame, &s.region, FONT, false));

    let mut world = Group::new()
        .set("class", "world")
        .set("clip-path", format!("url(#{clip})"));
    // Cones of every transmitter: full polytope then the shrunk one.
    for i in (0..c.n_agents()).filter(|&i| c.is_transmitter(i)) {
        let Some((p, psi)) = scene::position(plan, i, k) else {
            continue;
        };
        let colour = agent_colour(s, i);
        let full = c.cone.polytope(psi).translate(p);
        world = world.add(
            frame
                .polygon(&full)
                .set("class", "cone-full")
                .set("id", format!("cone-full-{k}-{i}"))
                .set("data-agent", s.agent_label(i))
                .set("fill", colour)
                .set("fill-opacity", 0.12)
                .set("stroke", colour)
                .set("stroke-opacity", 0.7)
                .set("stroke-width", 1),
        );
        let shrunk = Polygon::new()
            .set("class", "cone-shrunk")
            .set("id", format!("cone-shrunk-{k}-{i}"))
            .set("data-agent", s.agent_label(i))
            .set("fill", "none")
            .set("stroke", colour)
            .set("stroke-width", 1.2)
            .set("stroke-dasharray", "5 3");
        world = world.add(match c.cone.shrunk_polytope(psi, c.shrink) {
            Ok(poly) => shrunk.set(
                "points",
                frame.points(poly.translate(p).vertices().iter().copied()),
            ),
            Err(GeometryError::Empty) => shrunk.set("points", "").set("data-empty", "true"),
            Err(e) => return Err(e.into()),
        });
    }
    // Obstacles and targets over the cones.
    for (j, o) in s.obstacles.iter().enumerate() {
        world = world.add(scene::obstacle(frame, o, format!("obstacle-{k}-{j}")));
    }
    for (e, t) in s.targets.iter().enumerate() {
        world = world.add(scene::target(
            frame,
            t,
            format!("target-{k}-{e}"),
            None,
            FONT,
        ));
    }
    // Paths so far.
    for i in 0..c.n_agents() {
        let pts: Vec<Vec2> = (0..=k)
            .filter_map(|q| scene::position(plan, i, q).map(|p| p.0))
            .collect();
        world = world.add(
            scene::path_through(frame, pts)
                .set("class", "trail")
                .set("id", format!("trail-{k}-{i}"))
                .set("data-agent", s.agent_label(i))
                .set("fill", "none")
                .set("stroke", agent_colour(s, i))
                .set("stroke-width", 1.2)
                .set("stroke-dasharray", "1 3")
                .set("stroke-linecap", "round"),
        );
    }
    g = g.add(world).add(scene::region_border(frame, 1.0));
    // Links of step k.
    for l in plan.links_at(k) {
        if let (Some((a, _)), Some((b, _))) = (
            scene::position(plan, l.from, k),
            scene::position(plan, l.to, k),
        ) {
            g = g.add(
                scene::link_arrow(frame, s, l.from, a, b, 1.6)
                    .set("id", format!("link-{k}-{}-{}", l.from, l.to)),
            );
        }
    }
    // Robots on top.
    for i in 0..c.n_agents() {
        if let Some((p, psi)) = scene::position(plan, i, k) {
            g = g.add(scene::robot(
                frame,
                s,
                i,
                p,
                psi,
                RobotStyle {
                    fill_opacity: 0.55,
                    dashed: false,
                    stroke_width: 1.2,
                },
                "robot",
                format!("robot-{k}-{i}"),
            ));
        }
    }
    Ok(g)
}

/// A one-row legend: agent colours, then the cone, link, obstacle and target symbols.
fn legend(c: &Checked<'_>, x: f64, y: f64) -> Group {
    let s = c.scenario;
    let mut g = Group::new().set("class", "legend").set("id", "legend");
    let mut x = x;
    let font = 12.0;
    let advance = |label: &str| 34.0 + 7.0 * label.chars().count() as f64 + 14.0;
    for i in 0..c.n_agents() {
        let colour = agent_colour(s, i);
        let label = s.agent_label(i);
        g = g.add(
            Group::new()
                .set("class", "legend-entry")
                .set("id", format!("legend-{i}"))
                .set("data-agent", label.clone())
                .add(
                    Rectangle::new()
                        .set("x", x)
                        .set("y", y - 6.0)
                        .set("width", 12)
                        .set("height", 12)
                        .set("fill", colour)
                        .set("fill-opacity", 0.55)
                        .set("stroke", colour),
                )
                .add(scene::text(label.clone(), x + 18.0, y + 4.0, font)),
        );
        x += advance(&label) - 14.0;
    }
    let swatch = |x: f64| {
        Rectangle::new()
            .set("x", x)
            .set("y", y - 6.0)
            .set("width", 22)
            .set("height", 12)
    };
    for (id, label) in [
        ("cone-full", "cone"),
        ("cone-shrunk", "shrunk cone"),
        ("link", "link"),
        ("obstacle", "obstacle"),
        ("target", "target"),
    ] {
        let node: Box<dyn svg::Node> = match id {
            "cone-full" => Box::new(
                swatch(x)
                    .set("fill", "#404040")
                    .set("fill-opacity", 0.12)
                    .set("stroke", "#404040"),
            ),
            "cone-shrunk" => Box::new(
                swatch(x)
                    .set("fill", "none")
                    .set("stroke", "#404040")
                    .set("stroke-dasharray", "5 3"),
            ),
            "link" => Box::new(
                Line::new()
                    .set("x1", x)
                    .set("y1", y)
                    .set("x2", x + 24.0)
                    .set("y2", y)
                    .set("stroke", "#404040")
                    .set("stroke-width", 1.6)
                    .set("marker-end", "url(#arrow-0)"),
            ),
            "obstacle" => Box::new(swatch(x).set("fill", "#2b2b2b")),
            _ => Box::new(swatch(x).set("fill", "#2ca02c")),
        };
        g = g.add(
            Group::new()
                .set("class", "legend-entry")
                .set("id", format!("legend-{id}"))
                .add(node)
                .add(scene::text(label, x + 30.0, y + 4.0, font)),
        );
        x += advance(label);
    }
    g
}

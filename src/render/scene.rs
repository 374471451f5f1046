//! Building blocks of the geometric figures: the world-to-pixel frame, axes, obstacles, targets, robots, arrows.

use rccs_model::geometry::{ConvexPolygon, Vec2};
use rccs_model::scenario::{Region, Scenario};
use svg::node::element::path::Data;
use svg::node::element::{
    Circle, ClipPath, Definitions, Group, Line, Marker, Path, Polygon, Rectangle, Text, Title,
};

use rccs_model::fmt::num;

/// Pixels are rounded to this many decimals.
const PX_DECIMALS: f64 = 100.0;

fn round_px(v: f64) -> f64 {
    (v * PX_DECIMALS).round() / PX_DECIMALS
}

/// Maps world coordinates (metres, y up) to pixels (y down) with one scale for x and y.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Frame {
    /// Pixel position of the region's top-left corner (xmin, ymax).
    pub left: f64,
    pub top: f64,
    pub xmin: f64,
    pub ymax: f64,
    /// Pixels per metre, on both axes.
    pub scale: f64,
    /// Region size in pixels.
    pub width: f64,
    pub height: f64,
}

impl Frame {
    /// The frame that draws `region` with its longer side `long_px` pixels long, its top-left
    /// corner at (`left`, `top`).
    pub fn new(region: &Region, long_px: f64, left: f64, top: f64) -> Frame {
        let (w, h) = (region.width(), region.height());
        let scale = long_px / w.max(h);
        Frame {
            left,
            top,
            xmin: region.min.x,
            ymax: region.max.y,
            scale,
            width: w * scale,
            height: h * scale,
        }
    }

    /// The pixel position of a world point.
    pub fn px(&self, x: f64, y: f64) -> (f64, f64) {
        (
            round_px(self.left + (x - self.xmin) * self.scale),
            round_px(self.top + (self.ymax - y) * self.scale),
        )
    }

    /// The pixel position of a world vector.
    pub fn pv(&self, v: Vec2) -> (f64, f64) {
        self.px(v.x, v.y)
    }

    /// A length in pixels.
    pub fn len(&self, metres: f64) -> f64 {
        round_px(metres * self.scale)
    }

    /// The `points` attribute of a polygon through world points.
    pub fn points<I: IntoIterator<Item = Vec2>>(&self, pts: I) -> String {
        pts.into_iter()
            .map(|p| {
                let (x, y) = self.pv(p);
                format!("{x},{y}")
            })
            .collect::<Vec<_>>()
            .join(" ")
    }

    /// A polygon element through the polygon's vertices.
    pub fn polygon(&self, poly: &ConvexPolygon) -> Polygon {
        Polygon::new().set("points", self.points(poly.vertices().iter().copied()))
    }

    /// The region's rectangle.
    pub fn region_rect(&self) -> Rectangle {
        Rectangle::new()
            .set("x", round_px(self.left))
            .set("y", round_px(self.top))
            .set("width", round_px(self.width))
            .set("height", round_px(self.height))
    }
}

/// A "nice" tick step (1, 2, 2.5 or 5 times a power of ten) giving about `target` ticks over
/// `span`.
pub(crate) fn nice_step(span: f64, target: f64) -> f64 {
    let raw = (span / target.max(1.0)).max(1e-9);
    let mag = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag)
}

/// The tick values of `[lo, hi]` with the given step (at most 200).
pub(crate) fn ticks(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let first = (lo / step - 1e-9).ceil() as i64;
    (0..200)
        .map(|t| (first + t) as f64 * step)
        .take_while(|v| *v <= hi + step * 1e-9)
        .collect()
}

/// Axes of a region: faint grid lines inside, ticks and labels on the bottom and left sides,
/// and (optionally) axis titles.
pub(crate) fn axes(frame: &Frame, region: &Region, font: f64, titles: bool) -> Group {
    let mut g = Group::new().set("class", "axes");
    let span = region.width().max(region.height());
    let step = nice_step(span, 8.0);
    let tick = font * 0.5;
    let decimals = if step >= 1.0 { 0 } else { 2 };
    for x in ticks(region.min.x, region.max.x, step) {
        let (px, _) = frame.px(x, region.min.y);
        let bottom = round_px(frame.top + frame.height);
        g = g
            .add(
                Line::new()
                    .set("class", "grid")
                    .set("x1", px)
                    .set("y1", round_px(frame.top))
                    .set("x2", px)
                    .set("y2", bottom)
                    .set("stroke", "#e4e4e4")
                    .set("stroke-width", 1),
            )
            .add(
                Line::new()
                    .set("x1", px)
                    .set("y1", bottom)
                    .set("x2", px)
                    .set("y2", bottom + tick)
                    .set("stroke", "#000")
                    .set("stroke-width", 1),
            )
            .add(
                Text::new(num(x, decimals))
                    .set("class", "tick-label")
                    .set("x", px)
                    .set("y", round_px(bottom + tick + font))
                    .set("text-anchor", "middle")
                    .set("font-size", font),
            );
    }
    for y in ticks(region.min.y, region.max.y, step) {
        let (_, py) = frame.px(region.min.x, y);
        let left = round_px(frame.left);
        g = g
            .add(
                Line::new()
                    .set("class", "grid")
                    .set("x1", left)
                    .set("y1", py)
                    .set("x2", round_px(frame.left + frame.width))
                    .set("y2", py)
                    .set("stroke", "#e4e4e4")
                    .set("stroke-width", 1),
            )
            .add(
                Line::new()
                    .set("x1", left - tick)
                    .set("y1", py)
                    .set("x2", left)
                    .set("y2", py)
                    .set("stroke", "#000")
                    .set("stroke-width", 1),
            )
            .add(
                Text::new(num(y, decimals))
                    .set("class", "tick-label")
                    .set("x", round_px(left - tick - 2.0))
                    .set("y", round_px(py + font * 0.35))
                    .set("text-anchor", "end")
                    .set("font-size", font),
            );
    }
    if titles {
        let cx = round_px(frame.left + frame.width / 2.0);
        let bottom = frame.top + frame.height;
        g = g.add(
            Text::new("x [m]")
                .set("class", "axis-title")
                .set("x", cx)
                .set("y", round_px(bottom + tick + 2.6 * font))
                .set("text-anchor", "middle")
                .set("font-size", font),
        );
        let cy = round_px(frame.top + frame.height / 2.0);
        let x = round_px(frame.left - tick - 3.2 * font);
        g = g.add(
            Text::new("y [m]")
                .set("class", "axis-title")
                .set("x", x)
                .set("y", cy)
                .set("text-anchor", "middle")
                .set("font-size", font)
                .set("transform", format!("rotate(-90 {x} {cy})")),
        );
    }
    g
}

/// The clip path that keeps drawings inside the region.
pub(crate) fn region_clip(frame: &Frame, id: &str) -> ClipPath {
    ClipPath::new().set("id", id).add(frame.region_rect())
}

/// One arrowhead marker per agent colour, ids `arrow-{i}`.
pub(crate) fn arrow_markers(scenario: &Scenario) -> Definitions {
    let mut defs = Definitions::new();
    for i in 0..scenario.n_agents() {
        let colour = super::agent_colour(scenario, i);
        defs = defs.add(
            Marker::new()
                .set("id", format!("arrow-{i}"))
                .set("viewBox", "0 0 10 10")
                .set("refX", 9)
                .set("refY", 5)
                .set("markerWidth", 5)
                .set("markerHeight", 5)
                .set("orient", "auto")
                .add(
                    Path::new().set("fill", colour).set(
                        "d",
                        Data::new()
                            .move_to((0, 0))
                            .line_to((10, 5))
                            .line_to((0, 10))
                            .close(),
                    ),
                ),
        );
    }
    defs
}

/// An arrow (line with the transmitter's arrowhead) from agent `from` at `a` to the receiver
/// at `b`, shortened so it starts and ends at the robots' bodies.
pub(crate) fn link_arrow(
    frame: &Frame,
    scenario: &Scenario,
    from: usize,
    a: Vec2,
    b: Vec2,
    width: f64,
) -> Line {
    let body = scenario.params.robot_size;
    let d = b - a;
    let len = d.norm();
    let (start, end) = if len > 1.5 * body {
        let u = d / len;
        (a + u * (0.55 * body), b - u * (0.6 * body))
    } else {
        (a, b)
    };
    let (x1, y1) = frame.pv(start);
    let (x2, y2) = frame.pv(end);
    Line::new()
        .set("class", "link")
        .set("x1", x1)
        .set("y1", y1)
        .set("x2", x2)
        .set("y2", y2)
        .set("stroke", super::agent_colour(scenario, from))
        .set("stroke-width", width)
        .set("marker-end", format!("url(#arrow-{from})"))
}

/// The corners of the oriented square of side `side` centred at `c` with heading `psi`.
pub(crate) fn oriented_square(c: Vec2, psi: f64, side: f64) -> [Vec2; 4] {
    let (s, co) = psi.sin_cos();
    let h = side / 2.0;
    let f = Vec2::new(co, s) * h;
    let l = Vec2::new(-s, co) * h;
    [c + f - l, c + f + l, c - f + l, c - f - l]
}

/// Styles of a robot drawing.
#[derive(Debug, Clone, Copy)]
pub(crate) struct RobotStyle {
    pub fill_opacity: f64,
    pub dashed: bool,
    pub stroke_width: f64,
}

/// A robot as an oriented square with a heading line from its centre to its front, in the
/// agent's colour; `class` and `id` go on the group.
#[allow(clippy::too_many_arguments)]
pub(crate) fn robot(
    frame: &Frame,
    scenario: &Scenario,
    i: usize,
    c: Vec2,
    psi: f64,
    style: RobotStyle,
    class: &str,
    id: String,
) -> Group {
    let colour = super::agent_colour(scenario, i);
    let side = scenario.params.robot_size;
    let mut body = Polygon::new()
        .set("class", "robot-body")
        .set("points", frame.points(oriented_square(c, psi, side)))
        .set("fill", colour)
        .set("fill-opacity", style.fill_opacity)
        .set("stroke", colour)
        .set("stroke-width", style.stroke_width);
    if style.dashed {
        body = body.set("stroke-dasharray", "3 2");
    }
    let nose = c + Vec2::new(psi.cos(), psi.sin()) * (0.75 * side);
    let (x1, y1) = frame.pv(c);
    let (x2, y2) = frame.pv(nose);
    Group::new()
        .set("class", class)
        .set("id", id)
        .set("data-agent", scenario.agent_label(i))
        .add(body)
        .add(
            Line::new()
                .set("class", "robot-heading")
                .set("x1", x1)
                .set("y1", y1)
                .set("x2", x2)
                .set("y2", y2)
                .set("stroke", colour)
                .set("stroke-width", style.stroke_width * 1.5)
                .set("stroke-linecap", "round"),
        )
}

/// The figure's white page of `width` × `height` pixels, drawn first.
pub(crate) fn page(width: f64, height: f64) -> Rectangle {
    Rectangle::new()
        .set("width", width)
        .set("height", height)
        .set("fill", "#fff")
}

/// The region as the white ground of the world (`class="region"`, `id="region"`).
pub(crate) fn region_ground(frame: &Frame) -> Rectangle {
    frame
        .region_rect()
        .set("class", "region")
        .set("id", "region")
        .set("fill", "#fff")
        .set("stroke", "none")
}

/// The region's black border, `width` pixels wide, drawn over the world.
pub(crate) fn region_border(frame: &Frame, width: f64) -> Rectangle {
    frame
        .region_rect()
        .set("fill", "none")
        .set("stroke", "#000")
        .set("stroke-width", width)
}

/// The world group, clipped to the region (`clip_id` names the clip path), holding every grown
/// obstacle's dashed outline and then every obstacle: what each figure of a scenario draws first.
pub(crate) fn world_with_obstacles(
    frame: &Frame,
    clip_id: &str,
    grown: &[ConvexPolygon],
    obstacles: &[ConvexPolygon],
) -> Group {
    let mut world = Group::new()
        .set("class", "world")
        .set("clip-path", format!("url(#{clip_id})"));
    for (j, g) in grown.iter().enumerate() {
        world = world.add(grown_obstacle(frame, g, format!("obstacle-grown-{j}")));
    }
    for (j, o) in obstacles.iter().enumerate() {
        world = world.add(obstacle(frame, o, format!("obstacle-{j}")));
    }
    world
}

/// An obstacle, filled dark.
pub(crate) fn obstacle(frame: &Frame, poly: &ConvexPolygon, id: String) -> Polygon {
    frame
        .polygon(poly)
        .set("class", "obstacle")
        .set("id", id)
        .set("fill", "#2b2b2b")
        .set("stroke", "#000")
        .set("stroke-width", 1)
}

/// The outline of a grown obstacle, dashed.
pub(crate) fn grown_obstacle(frame: &Frame, poly: &ConvexPolygon, id: String) -> Polygon {
    frame
        .polygon(poly)
        .set("class", "obstacle-grown")
        .set("id", id)
        .set("fill", "none")
        .set("stroke", "#606060")
        .set("stroke-width", 1.2)
        .set("stroke-dasharray", "6 4")
}

/// A target: green polygon with a white x at its centroid and, if `label` is given, a label
/// above it.
pub(crate) fn target(
    frame: &Frame,
    poly: &ConvexPolygon,
    id: String,
    label: Option<String>,
    font: f64,
) -> Group {
    let (lo, hi) = poly.bounding_box();
    let c = poly.centroid();
    let arm = 0.3 * (hi.x - lo.x).min(hi.y - lo.y);
    let (ax, ay) = frame.px(c.x - arm, c.y - arm);
    let (bx, by) = frame.px(c.x + arm, c.y + arm);
    let cross = Data::new()
        .move_to((ax, ay))
        .line_to((bx, by))
        .move_to((ax, by))
        .line_to((bx, ay));
    let mut g = Group::new()
        .set("class", "target")
        .set("id", id)
        .add(
            frame
                .polygon(poly)
                .set("fill", "#2ca02c")
                .set("stroke", "#1a6e1a")
                .set("stroke-width", 1),
        )
        .add(
            Path::new()
                .set("class", "target-x")
                .set("d", cross)
                .set("stroke", "#fff")
                .set("stroke-width", (frame.len(arm) / 5.0).clamp(1.0, 3.0))
                .set("stroke-linecap", "round"),
        );
    if let Some(label) = label {
        let (tx, ty) = frame.px(c.x, hi.y);
        g = g.add(
            Text::new(label)
                .set("class", "target-label")
                .set("x", tx)
                .set("y", round_px(ty - 0.4 * font))
                .set("text-anchor", "middle")
                .set("font-size", font)
                .set("fill", "#1a6e1a"),
        );
    }
    g
}

/// A path element through world points (a single point gives a zero-length path).
pub(crate) fn path_through<I: IntoIterator<Item = Vec2>>(frame: &Frame, pts: I) -> Path {
    let mut data = Data::new();
    for (k, p) in pts.into_iter().enumerate() {
        let xy = frame.pv(p);
        data = if k == 0 {
            data.move_to(xy)
        } else {
            data.line_to(xy)
        };
    }
    Path::new().set("d", data)
}

/// A step marker (circle) with a tooltip.
pub(crate) fn step_marker(frame: &Frame, p: Vec2, k: usize, colour: &str, r: f64) -> Circle {
    let (x, y) = frame.pv(p);
    Circle::new()
        .set("class", "step-marker")
        .set("data-step", k)
        .set("cx", x)
        .set("cy", y)
        .set("r", r)
        .set("fill", colour)
        .add(Title::new(format!("k = {k}")))
}

/// A text element.
pub(crate) fn text(content: impl Into<String>, x: f64, y: f64, font: f64) -> Text {
    Text::new(content)
        .set("x", round_px(x))
        .set("y", round_px(y))
        .set("font-size", font)
}

/// The position of agent `i` at step `k` (checked plans only).
pub(crate) fn position(plan: &rccs_model::plan::Plan, i: usize, k: usize) -> Option<(Vec2, f64)> {
    plan.state(i, k)
        .map(|s| (Vec2::new(s.position[0], s.position[1]), s.heading))
}

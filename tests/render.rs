//! Tests of the SVG figures (`rccs::render`): parsed as XML, counted by their stable classes and ids.

use rccs::model::plan::{AgentControls, Link, Plan};
use rccs::render::{
    headings_svg, snapshots_svg, trace_svg, trace_svg_with_axis, trajectories_svg, RenderError,
    TimeAxis,
};
use rccs::scenario::Scenario;

fn scenario(name: &str) -> Scenario {
    let path = format!("{}/scenarios/{name}", env!("CARGO_MANIFEST_DIR"));
    Scenario::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// Static robots with their initial headings and the chain i → i+1 at every step.
fn idle_plan(s: &Scenario) -> Plan {
    let n = s.params.max_horizon;
    let controls: Vec<_> = s
        .agents
        .iter()
        .map(|a| AgentControls::idle(n, a.heading_index))
        .collect();
    let chain: Vec<Link> = (1..s.n_agents()).map(|j| Link::new(j - 1, j)).collect();
    let visits = vec![n.min(1); s.targets.len()];
    Plan::from_controls(s, &controls, vec![chain; n + 1], visits).expect("idle plan")
}

/// The one-relay-wall mission with a moving leader (300°, accelerate then brake) and a relay
/// turning to 330° and back; links: the chain, with the relay link dropped at the last step.
fn moving_plan() -> (Scenario, Plan) {
    let s = scenario("one_relay_wall.toml");
    let n = s.params.max_horizon;
    assert_eq!(n, 4);
    let controls = vec![
        AgentControls::idle(n, 0),
        AgentControls {
            accel: vec![0.0; n],
            heading_index: vec![0, 11, 11, 0, 0],
        },
        AgentControls {
            accel: vec![0.04, 0.0, -0.04, 0.0],
            heading_index: vec![10; n + 1],
        },
    ];
    let chain = vec![Link::new(0, 1), Link::new(1, 2)];
    let mut links = vec![chain; n + 1];
    links[n] = vec![Link::new(0, 1)];
    let plan = Plan::from_controls(&s, &controls, links, vec![3]).expect("moving plan");
    (s, plan)
}

/// Parses an SVG document and checks its root.
fn parse(svg: &str) -> roxmltree::Document<'_> {
    let doc = roxmltree::Document::parse(svg).unwrap_or_else(|e| panic!("not XML: {e}"));
    let root = doc.root_element();
    assert_eq!(root.tag_name().name(), "svg");
    assert_eq!(
        root.tag_name().namespace(),
        Some("http://www.w3.org/2000/svg")
    );
    for attr in ["width", "height"] {
        let v: f64 = root
            .attribute(attr)
            .unwrap_or_else(|| panic!("root has no {attr}"))
            .trim_end_matches("px")
            .parse()
            .unwrap_or_else(|e| panic!("{attr}: {e}"));
        assert!(v > 100.0, "{attr} = {v}");
    }
    doc
}

fn has_class(n: &roxmltree::Node<'_, '_>, class: &str) -> bool {
    n.attribute("class")
        .is_some_and(|c| c.split_whitespace().any(|x| x == class))
}

fn with_class<'a, 'i>(
    doc: &'a roxmltree::Document<'i>,
    class: &str,
) -> Vec<roxmltree::Node<'a, 'i>> {
    doc.descendants()
        .filter(|n| n.is_element() && has_class(n, class))
        .collect()
}

fn by_id<'a, 'i>(doc: &'a roxmltree::Document<'i>, id: &str) -> Option<roxmltree::Node<'a, 'i>> {
    doc.descendants().find(|n| n.attribute("id") == Some(id))
}

fn texts(doc: &roxmltree::Document<'_>) -> Vec<String> {
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| {
            n.descendants()
                .filter(|t| t.is_text())
                .filter_map(|t| t.text())
                .collect::<String>()
                .trim()
                .to_string()
        })
        .collect()
}

fn points(n: &roxmltree::Node<'_, '_>) -> Vec<(f64, f64)> {
    n.attribute("points")
        .unwrap_or("")
        .split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',').expect("x,y");
            (x.parse().expect("x"), y.parse().expect("y"))
        })
        .collect()
}

#[test]
fn trajectories_have_one_path_per_robot_and_every_scene_item() {
    for name in ["one_relay_wall.toml", "no_relay.toml", "paper_4x3.toml"] {
        let s = scenario(name);
        let plan = idle_plan(&s);
        let svg = trajectories_svg(&s, &plan).unwrap();
        let doc = parse(&svg);
        let n = s.n_agents();
        let steps = s.params.max_horizon + 1;
        let paths = with_class(&doc, "robot-path");
        assert_eq!(paths.len(), n, "{name}");
        for (i, p) in paths.iter().enumerate() {
            assert_eq!(p.tag_name().name(), "path");
            assert_eq!(p.attribute("id"), Some(format!("robot-path-{i}").as_str()));
            assert_eq!(p.attribute("data-agent"), Some(s.agent_label(i).as_str()));
            // One move-to and one line-to per further step.
            let d = p.attribute("d").unwrap();
            assert_eq!(d.matches('M').count(), 1);
            assert_eq!(d.matches('L').count(), steps - 1);
            let markers = by_id(&doc, &format!("robot-steps-{i}"))
                .unwrap()
                .children()
                .filter(|c| has_class(c, "step-marker"))
                .count();
            assert_eq!(markers, steps, "{name}: markers of agent {i}");
        }
        assert_eq!(with_class(&doc, "step-marker").len(), n * steps);
        assert_eq!(with_class(&doc, "pose-start").len(), n);
        assert_eq!(with_class(&doc, "pose-end").len(), n);
        assert_eq!(with_class(&doc, "obstacle").len(), s.obstacles.len());
        assert_eq!(with_class(&doc, "obstacle-grown").len(), s.obstacles.len());
        assert_eq!(with_class(&doc, "target").len(), s.targets.len());
        assert_eq!(with_class(&doc, "link").len(), n - 1);
        for i in 0..n {
            let entry = by_id(&doc, &format!("legend-{i}")).expect("legend entry");
            assert!(has_class(&entry, "legend-entry"));
            assert_eq!(
                entry.attribute("data-agent"),
                Some(s.agent_label(i).as_str())
            );
        }
        let all = texts(&doc);
        for i in 0..n {
            assert!(all.contains(&s.agent_label(i)), "{name}: legend label {i}");
        }
    }
}

#[test]
fn trajectories_keep_equal_scales_on_x_and_y() {
    for name in ["one_relay_wall.toml", "no_relay.toml", "paper_4x3.toml"] {
        let s = scenario(name);
        let svg = trajectories_svg(&s, &idle_plan(&s)).unwrap();
        let doc = parse(&svg);
        let region = by_id(&doc, "region").unwrap();
        let w: f64 = region.attribute("width").unwrap().parse().unwrap();
        let h: f64 = region.attribute("height").unwrap().parse().unwrap();
        let ratio = s.region.width() / s.region.height();
        assert!((w / h - ratio).abs() < 1e-3, "{name}: {w} x {h}");
        // The grown obstacle is the obstacle padded by s/2 on every side, at the same scale.
        let scale = w / s.region.width();
        for (j, o) in s.obstacles.iter().enumerate() {
            let a = points(&by_id(&doc, &format!("obstacle-{j}")).unwrap());
            let g = points(&by_id(&doc, &format!("obstacle-grown-{j}")).unwrap());
            let span = |p: &[(f64, f64)]| {
                let xs = p.iter().map(|v| v.0);
                xs.clone().fold(f64::MIN, f64::max) - xs.fold(f64::MAX, f64::min)
            };
            let (lo, hi) = o.bounding_box();
            assert!((span(&a) - (hi.x - lo.x) * scale).abs() < 0.05);
            assert!((span(&g) - span(&a) - s.body_side() * scale).abs() < 0.05);
        }
    }
}

#[test]
fn trajectories_show_the_last_links_and_the_motion() {
    let (s, plan) = moving_plan();
    let doc_text = trajectories_svg(&s, &plan).unwrap();
    let doc = parse(&doc_text);
    let links = with_class(&doc, "link");
    assert_eq!(links.len(), 1, "only 0 -> 1 at the last step");
    assert_eq!(links[0].attribute("id"), Some("link-0-1"));
    assert_eq!(links[0].attribute("marker-end"), Some("url(#arrow-0)"));
    assert!(by_id(&doc, "arrow-0").is_some_and(|m| m.has_tag_name("marker")));
    // The leader's start and end markers are 1.28 m apart at 300°.
    let steps = by_id(&doc, "robot-steps-2").unwrap();
    let c: Vec<(f64, f64)> = steps
        .children()
        .filter(|n| n.is_element())
        .map(|n| {
            (
                n.attribute("cx").unwrap().parse().unwrap(),
                n.attribute("cy").unwrap().parse().unwrap(),
            )
        })
        .collect();
    let region = by_id(&doc, "region").unwrap();
    let scale = region.attribute("width").unwrap().parse::<f64>().unwrap() / s.region.width();
    let (dx, dy) = (c[4].0 - c[0].0, c[4].1 - c[0].1);
    assert!(((dx * dx + dy * dy).sqrt() / scale - 1.28).abs() < 1e-3);
    assert!(dx > 0.0 && dy > 0.0, "down and right on screen (y flipped)");
    let all = texts(&doc);
    assert!(all.iter().any(|t| t == "target 0 (k = 3)"), "{all:?}");
}

#[test]
fn snapshots_have_one_panel_per_step_and_cones_per_transmitter() {
    for name in ["one_relay_wall.toml", "no_relay.toml", "paper_4x3.toml"] {
        let s = scenario(name);
        let plan = idle_plan(&s);
        let svg = snapshots_svg(&s, &plan).unwrap();
        let doc = parse(&svg);
        let n = s.n_agents();
        let transmitters = n - 1;
        let steps = s.params.max_horizon + 1;
        let panels = with_class(&doc, "panel");
        assert_eq!(panels.len(), steps, "{name}");
        for (k, panel) in panels.iter().enumerate() {
            assert_eq!(panel.attribute("id"), Some(format!("panel-{k}").as_str()));
            let count = |class: &str| {
                panel
                    .descendants()
                    .filter(|d| d.is_element() && has_class(d, class))
                    .count()
            };
            assert_eq!(count("cone-full"), transmitters, "{name} k = {k}");
            assert_eq!(count("cone-shrunk"), transmitters, "{name} k = {k}");
            assert_eq!(count("robot"), n);
            assert_eq!(count("link"), n - 1);
            assert_eq!(count("obstacle"), s.obstacles.len());
            assert_eq!(count("target"), s.targets.len());
            let title = panel
                .descendants()
                .find(|d| has_class(d, "panel-title"))
                .and_then(|t| t.text())
                .unwrap()
                .trim();
            let t = s.time_of_step(k);
            assert_eq!(title, format!("k = {k}, t = {t} s"));
            for i in 0..transmitters {
                let full = by_id(&doc, &format!("cone-full-{k}-{i}")).unwrap();
                let shrunk = by_id(&doc, &format!("cone-shrunk-{k}-{i}")).unwrap();
                assert!(full.has_tag_name("polygon") && shrunk.has_tag_name("polygon"));
                assert_eq!(points(&full).len(), s.params.cone_sides);
                assert!(!points(&shrunk).is_empty());
            }
            // The leader transmits nothing.
            assert!(by_id(&doc, &format!("cone-full-{k}-{}", n - 1)).is_none());
        }
        assert_eq!(with_class(&doc, "cone-full").len(), transmitters * steps);
        assert_eq!(with_class(&doc, "cone-shrunk").len(), transmitters * steps);
    }
}

#[test]
fn snapshot_cones_follow_the_headings_and_shrink_inside() {
    let (s, plan) = moving_plan();
    let doc_text = snapshots_svg(&s, &plan).unwrap();
    let doc = parse(&doc_text);
    // The relay turns to 330° at step 1: its cone's far vertices lie right of and below it.
    let robot = plan.agents[1].states[1].position;
    let full = points(&by_id(&doc, "cone-full-1-1").unwrap());
    let apex = full[0];
    let far: Vec<_> = full[1..]
        .iter()
        .map(|p| (p.0 - apex.0, p.1 - apex.1))
        .collect();
    let mean_dx = far.iter().map(|d| d.0).sum::<f64>() / far.len() as f64;
    let mean_dy = far.iter().map(|d| d.1).sum::<f64>() / far.len() as f64;
    let angle = (-mean_dy).atan2(mean_dx).to_degrees(); // screen y points down
    assert!(
        (angle + 30.0).abs() < 1.0,
        "cone axis at {angle}° (robot at {robot:?})"
    );
    // Every shrunk vertex is inside the full polygon (convex, counter-clockwise in world
    // coordinates, hence clockwise on screen).
    for k in 0..=s.params.max_horizon {
        for i in 0..2 {
            let full = points(&by_id(&doc, &format!("cone-full-{k}-{i}")).unwrap());
            let shrunk = points(&by_id(&doc, &format!("cone-shrunk-{k}-{i}")).unwrap());
            for p in &shrunk {
                for e in 0..full.len() {
                    let (a, b) = (full[e], full[(e + 1) % full.len()]);
                    let cross = (b.0 - a.0) * (p.1 - a.1) - (b.1 - a.1) * (p.0 - a.0);
                    assert!(cross <= 1e-6, "k = {k}, agent {i}: {p:?} outside edge {e}");
                }
            }
        }
    }
    // Links per step: the chain, then only 0 -> 1 at the last step.
    let links = |k: usize| {
        by_id(&doc, &format!("panel-{k}"))
            .unwrap()
            .descendants()
            .filter(|d| has_class(d, "link"))
            .count()
    };
    assert_eq!(links(0), 2);
    assert_eq!(links(4), 1);
    assert!(by_id(&doc, "link-4-0-1").is_some());
}

#[test]
fn an_empty_shrunk_cone_is_still_one_polygon() {
    let mut s = scenario("no_relay.toml");
    // d larger than the cone's inradius: nothing is left after shrinking.
    s.params.rotation_delay = 100.0;
    let plan = idle_plan(&s);
    let doc_text = snapshots_svg(&s, &plan).unwrap();
    let doc = parse(&doc_text);
    let shrunk = with_class(&doc, "cone-shrunk");
    assert_eq!(shrunk.len(), s.params.max_horizon + 1);
    assert!(shrunk
        .iter()
        .all(|p| p.attribute("data-empty") == Some("true") && points(p).is_empty()));
}

#[test]
fn headings_chart_has_one_chart_per_robot() {
    let (s, plan) = moving_plan();
    let svg = headings_svg(&s, &plan).unwrap();
    let doc = parse(&svg);
    let all = texts(&doc);
    for i in 0..s.n_agents() {
        assert!(all.contains(&s.agent_label(i)), "chart title {i}: {all:?}");
    }
    assert!(all.iter().any(|t| t.contains("commanded headings")));
    assert!(all.iter().any(|t| t == "time [s]"));
    assert!(all.iter().any(|t| t == "heading [°]"));
    // The relay's 330° is drawn as −30° (unwrapped around its start at 0°); the leader's 300°
    // as −60° (centred in (−180°, 180°]).
    assert!(all.iter().any(|t| t == "-30°"), "{all:?}");
    assert!(all.iter().any(|t| t == "-60°"), "{all:?}");
    // At least one polyline (step line) per robot.
    let lines = doc
        .descendants()
        .filter(|n| n.has_tag_name("polyline"))
        .count();
    assert!(lines >= s.n_agents(), "{lines} polylines");
}

#[test]
fn trace_chart_draws_incumbent_and_bound() {
    let trace = vec![
        (0.0, None, Some(f64::NEG_INFINITY)),
        (0.01, None, Some(2.0)),
        (0.5, Some(9.0), Some(3.0)),
        (30.0, Some(7.0), Some(6.5)),
        (120.0, Some(7.0), Some(6.5)),
    ];
    let svg = trace_svg(&trace, "no-relay: HiGHS").unwrap();
    let doc = parse(&svg);
    let all = texts(&doc);
    assert!(all.iter().any(|t| t == "no-relay: HiGHS"));
    assert!(all.iter().any(|t| t == "time [s] (log scale)"), "{all:?}");
    assert!(all.iter().any(|t| t == "objective"));
    assert!(all.iter().any(|t| t.starts_with("incumbent (final 7")));
    assert!(all
        .iter()
        .any(|t| t.starts_with("bound (final 6.5, gap 7.14%")));
    let linear = trace_svg_with_axis(&trace, "linear", TimeAxis::Linear).unwrap();
    assert!(texts(&parse(&linear)).iter().any(|t| t == "time [s]"));
    // A short trace stays linear under Auto; an incumbent alone is fine.
    let short = trace_svg(&[(0.5, Some(3.0), None), (2.0, Some(2.0), None)], "short").unwrap();
    let short_texts = texts(&parse(&short));
    assert!(short_texts.iter().any(|t| t == "time [s]"));
    assert!(short_texts.iter().any(|t| t == "bound (none)"));
}

#[test]
fn trace_errors() {
    assert_eq!(trace_svg(&[], "t"), Err(RenderError::EmptyTrace));
    assert_eq!(
        trace_svg(&[(1.0, None, Some(f64::INFINITY))], "t"),
        Err(RenderError::EmptyTrace)
    );
    assert!(matches!(
        trace_svg(&[(f64::NAN, Some(1.0), None)], "t"),
        Err(RenderError::InvalidTraceTime { index: 0, .. })
    ));
    assert!(matches!(
        trace_svg(&[(1.0, Some(1.0), None), (-1.0, Some(1.0), None)], "t"),
        Err(RenderError::InvalidTraceTime { index: 1, .. })
    ));
}

/// Every figure of a plan, for the error tests.
fn all_figures(s: &Scenario, plan: &Plan) -> Vec<Result<String, RenderError>> {
    vec![
        trajectories_svg(s, plan),
        snapshots_svg(s, plan),
        headings_svg(s, plan),
    ]
}

#[test]
fn plans_that_do_not_fit_the_scenario_are_errors() {
    let s = scenario("one_relay_wall.toml");
    let good = idle_plan(&s);

    let mut empty = good.clone();
    empty.agents.clear();
    for r in all_figures(&s, &empty) {
        assert_eq!(r, Err(RenderError::EmptyPlan));
    }
    let mut no_steps = good.clone();
    for a in &mut no_steps.agents {
        a.states.clear();
    }
    for r in all_figures(&s, &no_steps) {
        assert_eq!(r, Err(RenderError::EmptyPlan));
    }
    let other = idle_plan(&scenario("no_relay.toml"));
    for r in all_figures(&s, &other) {
        assert_eq!(
            r,
            Err(RenderError::AgentCountMismatch {
                plan: 2,
                scenario: 3
            })
        );
    }
    let mut short = good.clone();
    short.agents[2].states.pop();
    for r in all_figures(&s, &short) {
        assert!(
            matches!(&r, Err(RenderError::StepCountMismatch { agent, got: 4, expected: 5 }) if agent == "leader"),
            "{r:?}"
        );
    }
    let mut nan = good.clone();
    nan.agents[1].states[2].position[0] = f64::NAN;
    for r in all_figures(&s, &nan) {
        let e = r.unwrap_err();
        assert!(matches!(e, RenderError::NonFinite { .. }));
        assert!(e.to_string().contains("relays[0]"), "{e}");
    }
    let mut bad_heading = good.clone();
    bad_heading.agents[0].states[0].heading = f64::INFINITY;
    for r in all_figures(&s, &bad_heading) {
        assert!(matches!(r, Err(RenderError::NonFinite { .. })));
    }
    let mut bad_link = good.clone();
    bad_link.links[1].push(Link::new(2, 7));
    for r in all_figures(&s, &bad_link) {
        assert!(matches!(
            r,
            Err(RenderError::InvalidLink {
                step: 1,
                from: 2,
                to: 7,
                ..
            })
        ));
    }
    let mut self_link = good.clone();
    self_link.links[0].push(Link::new(1, 1));
    for r in all_figures(&s, &self_link) {
        assert!(matches!(r, Err(RenderError::InvalidLink { .. })));
    }
    // Invalid scenario geometry (a hand-edited scenario) is an error, not a panic.
    let mut bad = s.clone();
    bad.params.cone_sides = 1;
    for r in all_figures(&bad, &good) {
        assert!(matches!(r, Err(RenderError::Geometry(_))), "{r:?}");
    }
    let mut flat = s.clone();
    flat.region.max.y = flat.region.min.y;
    for r in all_figures(&flat, &good) {
        assert!(matches!(r, Err(RenderError::InvalidScenario(_))), "{r:?}");
    }
}

#[test]
fn a_plan_with_fewer_link_lists_or_one_step_still_renders() {
    let s = scenario("no_relay.toml");
    let mut plan = idle_plan(&s);
    plan.links.truncate(1);
    for r in all_figures(&s, &plan) {
        parse(&r.unwrap());
    }
    for a in &mut plan.agents {
        a.states.truncate(1);
    }
    let snaps = snapshots_svg(&s, &plan).unwrap();
    assert_eq!(with_class(&parse(&snaps), "panel").len(), 1);
    parse(&trajectories_svg(&s, &plan).unwrap());
    parse(&headings_svg(&s, &plan).unwrap());
}

#[test]
fn names_with_markup_are_escaped() {
    let mut s = scenario("no_relay.toml");
    s.name = "a <b> & \"c\"".into();
    let plan = idle_plan(&s);
    for r in all_figures(&s, &plan) {
        parse(&r.unwrap());
    }
    parse(&trace_svg(&[(1.0, Some(1.0), Some(0.5))], "x < y & \"z\"").unwrap());
}

//! The simulation figures (`tracking_svg`, `chain_svg`, `error_histogram_svg`) on a simulated hand-built plan: valid SVG with the documented classes, and the errors for reports without a trace or with a single run.

use rccs::plan::{AgentControls, Link, Plan};
use rccs::render::{chain_svg, error_histogram_svg, tracking_svg, RenderError};
use rccs::scenario::Scenario;
use rccs::sim::{simulate, Noise, SimOptions};

fn classes(svg: &str, class: &str) -> usize {
    let doc = roxmltree::Document::parse(svg).expect("SVG is XML");
    assert_eq!(doc.root_element().tag_name().name(), "svg");
    doc.descendants()
        .filter(|n| n.attribute("class") == Some(class))
        .count()
}

/// The paper mission with everyone idle but the leader, which drives 0.88 m down and turns.
fn plan(s: &Scenario) -> Plan {
    let n = s.params.max_horizon;
    let mut c: Vec<AgentControls> = s
        .agents
        .iter()
        .map(|a| AgentControls::idle(n, a.heading_index))
        .collect();
    c[3].accel[0] = 0.055;
    c[3].accel[1] = -0.055;
    c[3].heading_index = vec![0, 11, 11, 11, 11, 11, 11, 11, 11];
    let chain: Vec<Link> = (1..s.n_agents()).map(|j| Link::new(j - 1, j)).collect();
    Plan::from_controls(s, &c, vec![chain; n + 1], vec![3, 5]).expect("plan")
}

#[test]
fn simulation_figures_draw_with_their_classes() {
    let s = Scenario::paper_4x3();
    let p = plan(&s);
    let o = SimOptions {
        runs: 3,
        noise: Noise {
            speed_std: 0.01,
            turn_rate_std: 0.05,
            ..Noise::default()
        },
        ..SimOptions::default()
    };
    let r = simulate(&s, &p, &o).expect("simulate");
    let t = tracking_svg(&s, &p, &r).expect("tracking");
    assert_eq!(classes(&t, "sim-path"), 4);
    assert_eq!(classes(&t, "planned-path"), 4);
    assert_eq!(classes(&t, "obstacle"), 2);
    assert_eq!(classes(&t, "pose-end"), 4);
    assert!(t.contains("0.078"));
    let c = chain_svg(&s, &r).expect("chain");
    assert_eq!(classes(&c, "link-row"), 3);
    assert_eq!(classes(&c, "chain-row"), 1);
    assert_eq!(classes(&c, "sample-instant"), 10);
    assert_eq!(classes(&c, "rotation-window"), 9);
    assert!(classes(&c, "link-held") >= 3);
    let h = error_histogram_svg(&r).expect("histogram");
    assert!(h.starts_with("<svg") && h.contains("3 runs"));

    let single = simulate(&s, &p, &SimOptions::default()).expect("one run");
    assert_eq!(error_histogram_svg(&single), Err(RenderError::SingleRun));
    let mut bare = single.clone();
    bare.first.trace = None;
    assert_eq!(
        tracking_svg(&s, &p, &bare),
        Err(RenderError::NoSimulationTrace)
    );
    assert_eq!(chain_svg(&s, &bare), Err(RenderError::NoSimulationTrace));
}

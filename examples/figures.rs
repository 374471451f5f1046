//! Renders the figures of a plan (trajectories, snapshots, headings) and a solve trace to SVG files.
//!
//! ```text
//! cargo run --example figures -- [OUT_DIR] [SCENARIO.toml PLAN.json]
//! ```
//!
//! With a scenario and a plan JSON file (as written by `Plan::write_json`) it draws that plan;
//! without, it draws hand-built demonstration plans of `scenarios/paper_4x3.toml` and
//! `scenarios/one_relay_wall.toml` (positions given per step, transmitters turned towards
//! their receivers: for looking at the figures, not a solved or verified plan) and a made-up
//! solve trace. `OUT_DIR` defaults to `/tmp/rccs-figures`.

use std::error::Error;
use std::path::{Path, PathBuf};

use rccs::model::plan::{AgentState, AgentTrajectory, Link, Plan};
use rccs::render::{headings_svg, snapshots_svg, trace_svg, trajectories_svg};
use rccs::scenario::Scenario;

/// A plan through the given positions (one per step and agent), at rest, with the chain
/// `i → i+1` at every step: transmitters face their receiver, the leader its direction of
/// travel (both snapped to the orientation grid).
fn demo_plan(s: &Scenario, positions: &[Vec<[f64; 2]>], visits: Vec<usize>) -> Plan {
    let n_psi = s.params.orientations;
    let steps = positions.first().map_or(0, Vec::len);
    let snap = |dx: f64, dy: f64| -> usize {
        let a = dy.atan2(dx).rem_euclid(std::f64::consts::TAU);
        ((a / std::f64::consts::TAU * n_psi as f64).round() as usize) % n_psi
    };
    let mut agents = Vec::new();
    for (i, pos) in positions.iter().enumerate() {
        let mut g = s.agents[i].heading_index;
        let mut states = Vec::new();
        for k in 0..steps {
            let p = pos[k];
            if i + 1 < positions.len() {
                let q = positions[i + 1][k];
                g = snap(q[0] - p[0], q[1] - p[1]);
            } else if let Some(q) = pos.get(k + 1) {
                if (q[0] - p[0]).hypot(q[1] - p[1]) > 1e-9 {
                    g = snap(q[0] - p[0], q[1] - p[1]);
                }
            }
            states.push(AgentState {
                step: k,
                time: s.time_of_step(k),
                position: p,
                heading_index: g,
                heading: s.heading_angle(g),
                speed: 0.0,
                accel: 0.0,
                displacement: 0.0,
                heading_increment: 0.0,
            });
        }
        agents.push(AgentTrajectory {
            role: s.agents[i].role,
            states,
        });
    }
    let chain: Vec<Link> = (1..positions.len()).map(|j| Link::new(j - 1, j)).collect();
    Plan {
        scenario: s.name.clone(),
        sampling_period: s.params.sampling_period,
        horizon: visits.iter().copied().max().unwrap_or(0),
        max_horizon: steps.saturating_sub(1),
        objective: 0.0,
        agents,
        links: vec![chain; steps],
        target_visits: visits,
    }
}

fn write_figures(dir: &Path, stem: &str, s: &Scenario, plan: &Plan) -> Result<(), Box<dyn Error>> {
    for (name, svg) in [
        ("trajectories", trajectories_svg(s, plan)?),
        ("snapshots", snapshots_svg(s, plan)?),
        ("headings", headings_svg(s, plan)?),
    ] {
        let path = dir.join(format!("{stem}-{name}.svg"));
        std::fs::write(&path, svg)?;
        println!("{}", path.display());
    }
    Ok(())
}

fn main() -> Result<(), Box<dyn Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let dir = PathBuf::from(args.first().map_or("/tmp/rccs-figures", String::as_str));
    std::fs::create_dir_all(&dir)?;
    if let [_, scenario, plan] = args.as_slice() {
        let s = Scenario::from_file(scenario)?;
        let plan = Plan::from_file(plan)?;
        return write_figures(&dir, "plan", &s, &plan);
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");

    let paper = Scenario::from_file(root.join("paper_4x3.toml"))?;
    let paper_plan = demo_plan(
        &paper,
        &[
            vec![[0.3, 2.2]; 9],
            vec![
                [0.9, 2.2],
                [1.1, 2.2],
                [1.3, 2.1],
                [1.5, 2.0],
                [1.6, 1.9],
                [1.7, 1.8],
                [1.7, 1.8],
                [1.7, 1.8],
                [1.7, 1.8],
            ],
            vec![
                [1.5, 2.2],
                [1.8, 2.0],
                [2.0, 1.7],
                [2.1, 1.5],
                [2.2, 1.3],
                [2.3, 1.2],
                [2.4, 1.2],
                [2.4, 1.2],
                [2.4, 1.2],
            ],
            vec![
                [2.1, 2.2],
                [2.2, 1.6],
                [2.2, 1.0],
                [2.2, 0.4],
                [2.8, 0.9],
                [3.3, 1.4],
                [3.5, 2.0],
                [3.5, 2.5],
                [3.5, 2.5],
            ],
        ],
        vec![3, 7],
    );
    write_figures(&dir, "paper_4x3", &paper, &paper_plan)?;

    let wall = Scenario::from_file(root.join("one_relay_wall.toml"))?;
    let wall_plan = demo_plan(
        &wall,
        &[
            vec![[0.3, 1.5]; 5],
            vec![
                [0.9, 1.5],
                [1.1, 1.6],
                [1.25, 1.6],
                [1.25, 1.6],
                [1.25, 1.6],
            ],
            vec![
                [1.5, 1.5],
                [1.7, 1.15],
                [1.9, 0.8],
                [2.1, 0.45],
                [2.1, 0.45],
            ],
        ],
        vec![3],
    );
    write_figures(&dir, "one_relay_wall", &wall, &wall_plan)?;

    let trace: Vec<(f64, Option<f64>, Option<f64>)> = vec![
        (0.0, None, Some(-f64::INFINITY)),
        (0.02, None, Some(3.1)),
        (0.4, Some(11.8), Some(3.9)),
        (1.5, Some(9.6), Some(5.2)),
        (7.0, Some(8.4), Some(6.6)),
        (40.0, Some(7.9), Some(7.2)),
        (180.0, Some(7.74), Some(7.42)),
        (360.0, Some(7.74), Some(7.42)),
    ];
    let path = dir.join("trace.svg");
    std::fs::write(
        &path,
        trace_svg(&trace, "paper-4x3: incumbent and bound (HiGHS)")?,
    )?;
    println!("{}", path.display());
    Ok(())
}

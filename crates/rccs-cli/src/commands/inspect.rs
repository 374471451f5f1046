//! `rccs inspect`: a scenario summary, the initial-chain check and the model statistics per
//! constraint family.

use crate::args::{describe_formulation, FormulationArgs};
use crate::commands::{formulation_exit, load_scenario};
use crate::exit::{CliError, Exit};
use crate::report::ModelSummary;
use clap::Args;
use rccs::formulation::{formulate_within, FormulationOptions};
use rccs::geometry::{ConvexPolygon, Vec2};
use rccs::model::fmt::num;
use rccs::scenario::links::{link_geometry, LinkEnd};
use rccs::scenario::{Role, Scenario};
use serde::Serialize;
use std::path::PathBuf;

/// Arguments of `rccs inspect`.
#[derive(Debug, Clone, Args)]
pub struct InspectArgs {
    /// The scenario file (TOML).
    #[arg(value_name = "SCENARIO")]
    pub scenario: PathBuf,
    /// Print everything as JSON (SI units and radians, as inside the planner).
    #[arg(long)]
    pub json: bool,
    /// Formulation choices (for the model statistics).
    #[command(flatten)]
    pub formulation: FormulationArgs,
}

/// One link of the initial chain (file order) at k = 0.
#[derive(Debug, Clone, Serialize)]
struct LinkCheck {
    from: usize,
    to: usize,
    from_label: String,
    to_label: String,
    /// Centre distance [m].
    distance: f64,
    /// Margin of the receiver in the transmitter's true sector shrunk by d [m] (>= 0: inside).
    sector_margin: f64,
    /// Whether the receiver lies in the transmitter's cone polytope shrunk by d (what the MILP uses).
    in_shrunk_polytope: bool,
    /// Obstacles the line of sight crosses.
    blocked_by: Vec<usize>,
    /// For a relay receiver: whether the transmitter is inside the receiver's own cone (forbidden).
    facing: bool,
    ok: bool,
    /// Why the link fails (the first rule it breaks), as the scenario validation says it.
    failure: Option<String>,
}

/// The initial-chain section.
#[derive(Debug, Clone, Serialize)]
struct ChainCheck {
    /// Every link of the file-order chain holds.
    connected: bool,
    links: Vec<LinkCheck>,
    /// Whether the formulation's encodings accept the data at k = 0.
    formulation_accepts: bool,
    /// The formulation's message when it does not.
    formulation_message: Option<String>,
}

/// Derived quantities.
#[derive(Debug, Clone, Serialize)]
struct Derived {
    /// d = ξ_max·Δt [m].
    shrink_distance: f64,
    /// s = robot_size + 2ε [m].
    body_side: f64,
    /// ξ_max·T [m].
    max_step_displacement: f64,
    /// N̄·T [s].
    max_mission_time: f64,
}

/// `rccs inspect --json`.
#[derive(Debug, Clone, Serialize)]
struct Inspection<'a> {
    file: String,
    scenario: &'a Scenario,
    derived: Derived,
    initial_chain: ChainCheck,
    formulation: FormulationOptions,
    model: Option<ModelSummary>,
}

fn pt(v: Vec2) -> String {
    format!("({}, {})", num(v.x, 3), num(v.y, 3))
}

fn poly(p: &ConvexPolygon) -> String {
    let v = p.vertices();
    let (lo, hi) = p.bounding_box();
    let is_box = v.len() == 4
        && v.iter().all(|q| {
            ((q.x - lo.x).abs() < 1e-12 || (q.x - hi.x).abs() < 1e-12)
                && ((q.y - lo.y).abs() < 1e-12 || (q.y - hi.y).abs() < 1e-12)
        });
    if is_box {
        format!(
            "box [{}, {}, {}, {}]",
            num(lo.x, 3),
            num(lo.y, 3),
            num(hi.x, 3),
            num(hi.y, 3)
        )
    } else {
        let pts: Vec<String> = v.iter().map(|q| pt(*q)).collect();
        format!("vertices {}", pts.join(" "))
    }
}

fn check_chain(s: &Scenario) -> Vec<LinkCheck> {
    (0..s.n_agents().saturating_sub(1))
        .map(|i| {
            let j = i + 1;
            let g = link_geometry(s, LinkEnd::initial(s, i), LinkEnd::initial(s, j));
            let failure = g.check(s).err();
            LinkCheck {
                from: i,
                to: j,
                from_label: s.agent_label(i),
                to_label: s.agent_label(j),
                distance: g.distance,
                sector_margin: g.sector_margin,
                in_shrunk_polytope: g.in_shrunk_polytope(),
                blocked_by: g.blocked_by.iter().map(|b| b.obstacle).collect(),
                facing: g.facing(),
                ok: failure.is_none(),
                failure: failure.map(|f| f.to_string()),
            }
        })
        .collect()
}

/// Runs `rccs inspect`.
pub fn run(args: &InspectArgs) -> Result<Exit, CliError> {
    let s = load_scenario(&args.scenario)?;
    let options = args.formulation.options(&s);
    let links = check_chain(&s);
    let (model, formulation_err) =
        match formulate_within(&s, &options, &args.formulation.model_limit) {
            Ok(f) => (Some(f.statistics()), None),
            Err(e) => (None, Some(e)),
        };
    let p = &s.params;
    let derived = Derived {
        shrink_distance: s.shrink_distance(),
        body_side: s.body_side(),
        max_step_displacement: s.max_step_displacement(),
        max_mission_time: s.time_of_step(p.max_horizon),
    };
    let chain = ChainCheck {
        connected: links.iter().all(|l| l.ok),
        links,
        formulation_accepts: formulation_err.is_none(),
        formulation_message: formulation_err.as_ref().map(|e| e.to_string()),
    };

    if args.json {
        let doc = Inspection {
            file: args.scenario.display().to_string(),
            scenario: &s,
            derived,
            initial_chain: chain,
            formulation: options,
            model: model.as_ref().map(ModelSummary::new),
        };
        println!(
            "{}",
            serde_json::to_string_pretty(&doc)
                .map_err(|e| CliError::internal(format!("cannot write JSON: {e}")))?
        );
    } else {
        print_text(args, &s, &derived, &chain, &options, model.as_ref());
    }
    match formulation_err {
        None => Ok(Exit::Success),
        Some(e) => {
            let exit = formulation_exit(&e);
            Err(CliError {
                exit,
                error: anyhow::Error::new(e).context(format!(
                    "{}: cannot formulate the scenario with {}",
                    args.scenario.display(),
                    describe_formulation(&options)
                )),
            })
        }
    }
}

fn print_text(
    args: &InspectArgs,
    s: &Scenario,
    derived: &Derived,
    chain: &ChainCheck,
    options: &FormulationOptions,
    model: Option<&rccs::ir::ModelStatistics>,
) {
    let p = &s.params;
    let deg = |r: f64| num(r.to_degrees(), 3);
    println!("scenario {} ({})", s.name, args.scenario.display());
    println!(
        "  region     {} – {} ({} m x {} m)",
        pt(s.region.min),
        pt(s.region.max),
        num(s.region.width(), 3),
        num(s.region.height(), 3)
    );
    println!("  agents     {}", s.n_agents());
    for (i, a) in s.agents.iter().enumerate() {
        let extra = if a.role == Role::Base {
            if s.base_rotates {
                " (static, may rotate)"
            } else {
                " (static, heading fixed)"
            }
        } else {
            ""
        };
        println!(
            "    {:<10} at {} heading {}°{extra}",
            s.agent_label(i),
            pt(a.position),
            deg(s.agent_heading(i))
        );
    }
    println!("  obstacles  {}", s.obstacles.len());
    for (e, o) in s.obstacles.iter().enumerate() {
        println!("    obstacles[{e}] {}", poly(o));
    }
    println!("  targets    {}", s.targets.len());
    for (e, t) in s.targets.iter().enumerate() {
        println!("    targets[{e}] {}", poly(t));
    }
    println!("params");
    println!(
        "  T = {} s, N̄ = {} steps (at most {} s), n_ψ = {} ({}° grid)",
        num(p.sampling_period, 3),
        p.max_horizon,
        num(derived.max_mission_time, 3),
        p.orientations,
        num(360.0 / p.orientations.max(1) as f64, 3)
    );
    println!(
        "  light cone: n_s = {} sides, θ = {}°, h = {} m; rotation delay Δt = {} s, shrink d = {} m",
        p.cone_sides,
        deg(p.cone_aperture),
        num(p.cone_range, 3),
        num(p.rotation_delay, 3),
        num(derived.shrink_distance, 4)
    );
    println!(
        "  speed [{}, {}] m/s (at most {} m per step), accel [{}, {}] m/s², heading step [{}°, {}°]",
        num(p.speed_min, 4),
        num(p.speed_max, 4),
        num(derived.max_step_displacement, 4),
        num(p.accel_min, 4),
        num(p.accel_max, 4),
        deg(p.heading_step_min),
        deg(p.heading_step_max)
    );
    println!(
        "  body {} m + safety margin ε = {} m (padded side s = {} m); cost γ_a = {}, γ_Δψ = {} per rad",
        num(p.robot_size, 4),
        num(p.safety_margin, 4),
        num(derived.body_side, 4),
        num(p.gamma_accel, 4),
        num(p.gamma_heading, 4)
    );
    println!(
        "initial chain (k = 0): {}",
        if chain.connected {
            "connected"
        } else {
            "BROKEN"
        }
    );
    for l in &chain.links {
        let los = if l.blocked_by.is_empty() {
            "line of sight clear".to_string()
        } else {
            let names: Vec<String> = l
                .blocked_by
                .iter()
                .map(|e| format!("obstacles[{e}]"))
                .collect();
            format!("line of sight BLOCKED by {}", names.join(", "))
        };
        println!(
            "  {} -> {}: {}, distance {} m, margin in the cone shrunk by d {} m{}, {los}{}",
            l.from_label,
            l.to_label,
            if l.ok { "ok" } else { "FAILS" },
            num(l.distance, 3),
            num(l.sector_margin, 3),
            if l.in_shrunk_polytope {
                ""
            } else {
                " (outside the shrunk polytope)"
            },
            if l.facing {
                ", the receiver faces the transmitter"
            } else {
                ""
            }
        );
    }
    match &chain.formulation_message {
        None => println!(
            "  the formulation ({}) accepts the data at k = 0",
            describe_formulation(options)
        ),
        Some(m) => println!(
            "  the formulation ({}) rejects it: {m}",
            describe_formulation(options)
        ),
    }
    if let Some(stats) = model {
        let t = &stats.total;
        println!(
            "model statistics ({}): {} variables ({} binary, {} integer), {} rows, {} nonzeros, {} big-M rows",
            describe_formulation(options),
            t.continuous + t.integer + t.binary,
            t.binary,
            t.integer,
            t.rows,
            t.nonzeros,
            t.big_m_rows
        );
        print!("{stats}");
    }
}

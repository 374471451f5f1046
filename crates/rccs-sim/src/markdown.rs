//! The simulation report for people, as Markdown (`sim.md`).

use std::fmt::Write;

use rccs_model::scenario::Scenario;

use crate::report::{Contact, ContactEvent, SimReport};

/// `v` as [`rccs_model::fmt::num`] prints it, with `–` for a value that is not finite.
fn num(v: f64, decimals: usize) -> String {
    if v.is_finite() {
        rccs_model::fmt::num(v, decimals)
    } else {
        "–".to_string()
    }
}

fn label(scenario: &Scenario, i: usize) -> String {
    if i < scenario.n_agents() {
        scenario.agent_label(i)
    } else {
        format!("agent {i}")
    }
}

fn contact_table(out: &mut String, scenario: &Scenario, events: &[ContactEvent]) {
    let _ = writeln!(
        out,
        "| agent | with | from [s] | to [s] | deepest [m] | at [s] |"
    );
    let _ = writeln!(out, "|---|---|---|---|---|---|");
    for e in events {
        let with = match e.contact {
            Contact::Obstacle { obstacle } => format!("obstacles[{obstacle}]"),
            Contact::Robot { other } => label(scenario, other),
            Contact::Region => "the area's edge".to_string(),
        };
        let _ = writeln!(
            out,
            "| {} | {with} | {} | {} | {} | {} |",
            label(scenario, e.agent),
            num(e.start_s, 3),
            num(e.end_s, 3),
            num(e.max_depth_m, 4),
            num(e.max_depth_time_s, 3)
        );
    }
}

impl SimReport {
    /// The report as Markdown: settings, tracking errors beside the paper's 0.078 m, collisions
    /// and margin intrusions, the chain and the links that failed at kT + Δt, the rotation
    /// times against Δt, and the Monte-Carlo statistics.
    pub fn to_markdown(&self, scenario: &Scenario) -> String {
        let o = &self.options;
        let r = &self.first;
        let mut s = String::new();
        let _ = writeln!(s, "# Simulation of {}\n", self.scenario);
        let _ = writeln!(
            s,
            "Closed-loop unicycles tracking the plan: heading ω = K_p·wrap(ψ(k) − θ) with \
             K_p = {}, saturated at {} rad/s; speed feed-forward of the plan; RK4 with \
             dt = {} s over {} s ({} steps). Disturbances: speed σ = {} m/s, turning rate \
             σ = {} rad/s, held {} s; {} run(s) from seed {}. Rotation delay of the plan \
             Δt = {} s.\n",
            num(o.kp, 4),
            num(o.max_turn_rate, 4),
            num(o.dt, 6),
            num(r.duration_s, 3),
            r.steps,
            num(o.noise.speed_std, 4),
            num(o.noise.turn_rate_std, 4),
            num(o.noise.hold, 4),
            o.runs,
            o.seed,
            num(self.rotation_delay_s, 3)
        );
        let _ = writeln!(s, "## Tracking error\n");
        let _ = writeln!(
            s,
            "Maximum **{} m** (paper, Gazebo with Turtlebot3: {} m).\n",
            num(r.max_error_m, 4),
            num(self.paper_max_tracking_error_m, 3)
        );
        let _ = writeln!(s, "| agent | max [m] | at [s] | RMS [m] |");
        let _ = writeln!(s, "|---|---|---|---|");
        for t in &r.robots {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} |",
                t.label,
                num(t.max_error_m, 4),
                num(t.max_error_time_s, 3),
                num(t.rms_error_m, 4)
            );
        }
        let _ = writeln!(s, "\n## Collisions\n");
        if r.collisions.is_empty() {
            let _ = writeln!(
                s,
                "None: no physical body (square of side {} m) overlapped an obstacle, another \
                 robot or the area's edge.\n",
                num(scenario.params.robot_size, 4)
            );
        } else {
            let _ = writeln!(
                s,
                "**{}** overlap(s) of the physical bodies (square of side {} m):\n",
                r.collisions.len(),
                num(scenario.params.robot_size, 4)
            );
            contact_table(&mut s, scenario, &r.collisions);
            s.push('\n');
        }
        if r.margin_intrusions.is_empty() {
            let _ = writeln!(
                s,
                "The padded bodies (side {} m, safety margin ε = {} m) stayed clear too.\n",
                num(scenario.body_side(), 4),
                num(scenario.params.safety_margin, 4)
            );
        } else {
            let _ = writeln!(
                s,
                "Intrusions into the safety margin (padded bodies of side {} m):\n",
                num(scenario.body_side(), 4)
            );
            contact_table(&mut s, scenario, &r.margin_intrusions);
            s.push('\n');
        }
        let c = &r.chain;
        let _ = writeln!(s, "## Chain\n");
        let _ = writeln!(
            s,
            "Over the planned links with true circular cones, exact line of sight and no facing: \
             the chain base → leader held **{} %** of the time ({} % outside the rotation \
             windows [kT, kT + Δt)), and at {} of {} instants kT + Δt{}.\n",
            num(100.0 * c.fraction_held, 2),
            num(100.0 * c.fraction_held_outside_rotation, 2),
            c.at_kt_plus_dt.iter().filter(|&&b| b).count(),
            c.at_kt_plus_dt.len(),
            if c.held_at_every_kt_plus_dt {
                " (all)"
            } else {
                ""
            }
        );
        let failed: Vec<_> = r.links.iter().filter(|l| !l.holds_at_kt_plus_dt).collect();
        if !failed.is_empty() {
            let _ = writeln!(s, "Links that failed at kT + Δt:\n");
            let _ = writeln!(s, "| k | link | why |");
            let _ = writeln!(s, "|---|---|---|");
            for l in failed {
                let _ = writeln!(
                    s,
                    "| {} | {} → {} | {} |",
                    l.step,
                    label(scenario, l.from),
                    label(scenario, l.to),
                    l.failure_at_kt_plus_dt.as_deref().unwrap_or("–")
                );
            }
            s.push('\n');
        }
        let _ = writeln!(s, "## Rotations\n");
        if r.rotations.is_empty() {
            let _ = writeln!(s, "No heading steps.\n");
        } else {
            let late = r.rotations.iter().filter(|t| !t.within_delay).count();
            let _ = writeln!(
                s,
                "{} heading step(s); the longest settled (to {}°) in {} s against Δt = {} s; {} \
                 did not settle within Δt.\n",
                r.rotations.len(),
                num(o.settle_tolerance.to_degrees(), 3),
                r.max_rotation_time_s.map_or("–".to_string(), |t| num(t, 3)),
                num(self.rotation_delay_s, 3),
                late
            );
            let _ = writeln!(
                s,
                "| agent | k | turn [°] | rotation time [s] | within Δt | error at kT + Δt [°] |"
            );
            let _ = writeln!(s, "|---|---|---|---|---|---|");
            for t in &r.rotations {
                let _ = writeln!(
                    s,
                    "| {} | {} | {} | {} | {} | {} |",
                    label(scenario, t.agent),
                    t.step,
                    num(t.turn_deg, 1),
                    t.rotation_time_s.map_or("–".to_string(), |x| num(x, 3)),
                    if t.within_delay { "yes" } else { "**no**" },
                    num(t.error_at_delay_deg, 3)
                );
            }
            s.push('\n');
        }
        if let Some(mc) = &self.monte_carlo {
            let _ = writeln!(s, "## Monte Carlo ({} runs)\n", mc.runs.len());
            let _ = writeln!(s, "| figure | min | mean | median | p95 | max |");
            let _ = writeln!(s, "|---|---|---|---|---|---|");
            for (name, st, d) in [
                ("max tracking error [m]", &mc.max_error_m, 4),
                ("share of time the chain held", &mc.chain_fraction_held, 4),
            ] {
                let _ = writeln!(
                    s,
                    "| {name} | {} | {} | {} | {} | {} |",
                    num(st.min, d),
                    num(st.mean, d),
                    num(st.median, d),
                    num(st.p95, d),
                    num(st.max, d)
                );
            }
            let _ = writeln!(
                s,
                "\nRuns with a collision: {}; runs whose chain held at every kT + Δt: {} of {}.",
                mc.runs_with_collisions,
                mc.runs_chain_held_at_every_kt_plus_dt,
                mc.runs.len()
            );
        }
        s
    }
}

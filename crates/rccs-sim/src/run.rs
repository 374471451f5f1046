//! The closed loop: every robot tracks its planned trajectory (heading P-control with saturation, speed feed-forward, optional disturbances), integrated by fixed-step RK4, watched at every instant; one run or a Monte-Carlo series.

use rccs_model::geometry::Vec2;
use rccs_model::plan::{wrap_angle, Plan};
use rccs_model::scenario::Scenario;

use crate::monitor::{Bodies, ContactLog, Links};
use crate::reference::Reference;
use crate::report::{
    ChainRecord, LinkRecord, MonteCarlo, RobotTracking, RotationRecord, RunReport, RunSummary,
    SimReport, Stats, Trace, PAPER_MAX_TRACKING_ERROR_M,
};
use crate::rng::SplitMix64;
use crate::{SimError, SimOptions, Unicycle};

/// Two instants closer than this are the same (s).
const SAME_TIME: f64 = 1e-9;

fn mismatch(field: impl Into<String>, reason: impl Into<String>) -> SimError {
    SimError::PlanMismatch {
        field: field.into(),
        reason: reason.into(),
    }
}

/// Checks that `plan` is a plan of `scenario` the simulation can follow (its verification is
/// another matter: an invalid plan can be simulated to see what it does).
pub fn check_plan(scenario: &Scenario, plan: &Plan) -> Result<(), SimError> {
    let p = &scenario.params;
    if plan.scenario != scenario.name {
        return Err(mismatch(
            "scenario",
            format!(
                "the plan is for scenario '{}', not '{}'",
                plan.scenario, scenario.name
            ),
        ));
    }
    if !(plan.sampling_period.is_finite()
        && (plan.sampling_period - p.sampling_period).abs() <= 1e-9)
    {
        return Err(mismatch(
            "sampling_period",
            format!(
                "{} s, the scenario has T = {} s",
                plan.sampling_period, p.sampling_period
            ),
        ));
    }
    if plan.max_horizon != p.max_horizon {
        return Err(mismatch(
            "max_horizon",
            format!(
                "{}, the scenario has N̄ = {}",
                plan.max_horizon, p.max_horizon
            ),
        ));
    }
    if plan.agents.len() != scenario.n_agents() {
        return Err(mismatch(
            "agents",
            format!(
                "{} agents, the scenario has {}",
                plan.agents.len(),
                scenario.n_agents()
            ),
        ));
    }
    for (i, (traj, agent)) in plan.agents.iter().zip(&scenario.agents).enumerate() {
        if traj.role != agent.role {
            return Err(mismatch(
                format!("agents[{i}].role"),
                format!(
                    "{} in the plan, {} in the scenario",
                    traj.role.as_str(),
                    agent.role.as_str()
                ),
            ));
        }
        if traj.states.len() != p.max_horizon + 1 {
            return Err(mismatch(
                format!("agents[{i}].states"),
                format!(
                    "{} states, expected N̄ + 1 = {}",
                    traj.states.len(),
                    p.max_horizon + 1
                ),
            ));
        }
        for (k, st) in traj.states.iter().enumerate() {
            let nums = [
                st.position[0],
                st.position[1],
                st.heading,
                st.speed,
                st.accel,
            ];
            if nums.iter().any(|x| !x.is_finite()) {
                return Err(mismatch(
                    format!("agents[{i}].states[{k}]"),
                    "a non-finite position, heading, speed or acceleration",
                ));
            }
        }
        let start = Vec2::new(traj.states[0].position[0], traj.states[0].position[1]);
        if (start - agent.position).norm() > 1e-6 {
            return Err(mismatch(
                format!("agents[{i}].states[0].position"),
                format!(
                    "({}, {}), the scenario starts {} at ({}, {})",
                    start.x,
                    start.y,
                    scenario.agent_label(i),
                    agent.position.x,
                    agent.position.y
                ),
            ));
        }
    }
    Ok(())
}

/// Simulates `plan` in closed loop, `options.runs` times (seeds `seed`, `seed + 1`, …).
///
/// Each robot starts at its planned pose at rest; over step k its heading reference is ψ(k)
/// and its speed the plan's ξ(k) + a(k)τ (feed-forward), the turning rate
/// ω = sat(K_p·wrap(ψ(k) − θ), ±`max_turn_rate`) plus the disturbance; the static base only
/// turns. The run covers the plan's N̄ steps and one more period T at rest (the last turn and the
/// chain after it). Errors: invalid options or a plan that does not fit the scenario
/// ([`SimError`], naming the field).
///
/// ```
/// use rccs_model::plan::{AgentControls, Link, Plan};
/// use rccs_model::scenario::Scenario;
/// use rccs_sim::{simulate, SimOptions};
/// let s = Scenario::paper_4x3();
/// let n = s.params.max_horizon;
/// let controls: Vec<_> = s.agents.iter().map(|a| AgentControls::idle(n, a.heading_index)).collect();
/// let chain: Vec<Link> = (1..s.n_agents()).map(|j| Link::new(j - 1, j)).collect();
/// let plan = Plan::from_controls(&s, &controls, vec![chain; n + 1], vec![3, 5]).unwrap();
/// let report = simulate(&s, &plan, &SimOptions::default()).unwrap();
/// assert_eq!(report.first.max_error_m, 0.0); // nobody moves
/// assert!(report.first.chain.held_at_every_kt_plus_dt);
/// ```
pub fn simulate(
    scenario: &Scenario,
    plan: &Plan,
    options: &SimOptions,
) -> Result<SimReport, SimError> {
    options.validate()?;
    check_plan(scenario, plan)?;
    let runs: Vec<RunReport> = (0..options.runs)
        .map(|r| {
            run_once(
                scenario,
                plan,
                options,
                options.seed.wrapping_add(r as u64),
                r == 0,
            )
        })
        .collect();
    let monte_carlo = (runs.len() > 1).then(|| {
        let summaries: Vec<RunSummary> = runs
            .iter()
            .map(|r| RunSummary {
                seed: r.seed,
                max_error_m: r.max_error_m,
                collisions: r.collisions.len(),
                margin_intrusions: r.margin_intrusions.len(),
                chain_fraction_held: r.chain.fraction_held,
                chain_held_at_every_kt_plus_dt: r.chain.held_at_every_kt_plus_dt,
                max_rotation_time_s: r.max_rotation_time_s,
            })
            .collect();
        let errors: Vec<f64> = summaries.iter().map(|r| r.max_error_m).collect();
        let chain: Vec<f64> = summaries.iter().map(|r| r.chain_fraction_held).collect();
        MonteCarlo {
            max_error_m: Stats::of(&errors),
            chain_fraction_held: Stats::of(&chain),
            runs_with_collisions: summaries.iter().filter(|r| r.collisions > 0).count(),
            runs_chain_held_at_every_kt_plus_dt: summaries
                .iter()
                .filter(|r| r.chain_held_at_every_kt_plus_dt)
                .count(),
            runs: summaries,
        }
    });
    let first = runs.into_iter().next().ok_or_else(|| SimError::Option {
        field: "runs",
        reason: "must be at least 1".to_string(),
    })?;
    log::info!(
        "simulated {} ({} run(s)): max tracking error {:.4} m, chain held {:.1} % of the time",
        scenario.name,
        options.runs,
        first.max_error_m,
        100.0 * first.chain.fraction_held
    );
    Ok(SimReport {
        scenario: scenario.name.clone(),
        options: *options,
        rotation_delay_s: scenario.params.rotation_delay,
        paper_max_tracking_error_m: PAPER_MAX_TRACKING_ERROR_M,
        first,
        monte_carlo,
    })
}

/// Per agent, per step: the link records being accumulated.
struct LinkAcc {
    step: usize,
    from: usize,
    to: usize,
    held_time: f64,
    at_dt: Option<Result<(), String>>,
}

/// A heading step being measured.
struct RotationAcc {
    agent: usize,
    step: usize,
    target: f64,
    turn: f64,
    start: f64,
    settled: Option<f64>,
    error_at_delay: Option<f64>,
    previous_error: f64,
    previous_time: f64,
}

fn run_once(scenario: &Scenario, plan: &Plan, o: &SimOptions, seed: u64, trace: bool) -> RunReport {
    let p = &scenario.params;
    let period = p.sampling_period;
    let delay = p.rotation_delay;
    let reference = Reference::new(plan);
    let nbar = reference.last_step();
    let n = scenario.n_agents();
    let base = scenario.base_index();
    let end = (nbar + 1) as f64 * period;

    // Instants the integration must hit: every kT and every kT + Δt.
    let mut marks: Vec<(f64, Option<usize>)> = Vec::new();
    for k in 0..=nbar + 1 {
        marks.push((k as f64 * period, None));
        let at = k as f64 * period + delay;
        if k <= nbar && at < end - SAME_TIME && delay > SAME_TIME {
            marks.push((at, Some(k)));
        }
    }
    marks.sort_by(|a, b| a.0.total_cmp(&b.0));

    let mut robots: Vec<Unicycle> = plan
        .agents
        .iter()
        .map(|a| Unicycle {
            x: a.states[0].position[0],
            y: a.states[0].position[1],
            theta: a.states[0].heading,
        })
        .collect();
    let bodies = Bodies::new(scenario, p.robot_size);
    let padded = Bodies::new(scenario, scenario.body_side());
    let links = Links::new(scenario);
    let (mut collisions, mut intrusions) = (ContactLog::default(), ContactLog::default());

    let mut link_acc: Vec<LinkAcc> = Vec::new();
    let mut link_index: Vec<Vec<usize>> = Vec::new();
    for k in 0..=nbar {
        let mut idx = Vec::new();
        for l in plan.links_at(k) {
            if l.from < n && l.to < n && l.from != l.to {
                idx.push(link_acc.len());
                link_acc.push(LinkAcc {
                    step: k,
                    from: l.from,
                    to: l.to,
                    held_time: 0.0,
                    at_dt: None,
                });
            }
        }
        link_index.push(idx);
    }
    let mut distinct: Vec<(usize, usize)> = link_acc.iter().map(|l| (l.from, l.to)).collect();
    distinct.sort_unstable();
    distinct.dedup();

    let mut rotations: Vec<RotationAcc> = Vec::new();
    let mut active_rotation: Vec<Option<usize>> = vec![None; n];

    let mut rng = SplitMix64::new(seed);
    let mut noise = vec![(0.0, 0.0); n];
    let mut next_draw = 0.0;

    let mut max_err = vec![(0.0f64, 0.0f64); n];
    let mut sq_err = vec![0.0f64; n];
    let (mut chain_time, mut chain_time_out, mut time_out) = (0.0, 0.0, 0.0);
    let mut chain_at_dt = vec![true; nbar + 1];
    let mut broken: Vec<[f64; 2]> = Vec::new();
    let mut open_break: Option<f64> = None;

    let mut tr = Trace {
        time_s: Vec::new(),
        position: vec![Vec::new(); n],
        heading: vec![Vec::new(); n],
        planned: vec![Vec::new(); n],
        error_m: vec![Vec::new(); n],
        links: distinct.clone(),
        link_state: vec![Vec::new(); distinct.len()],
        chain: Vec::new(),
    };
    let mut next_record = 0.0;

    let mut t = 0.0f64;
    let (mut last_mark, mut since_mark) = (0.0f64, 0usize);
    let mut steps = 0usize;
    let mut mark = 0usize;
    loop {
        // -- observe the instant t; what holds now is counted for the step to t + h (left
        // rectangle rule: the marks make every interval lie inside one step and on one side of
        // kT + Δt) ---------------------------------------------------------------------------
        let k_now = reference.step_at(t);
        let pos: Vec<Vec2> = robots.iter().map(|r| Vec2::new(r.x, r.y)).collect();
        let head: Vec<f64> = robots.iter().map(|r| r.theta).collect();
        let mut errors = vec![0.0; n];
        for i in 0..n {
            let planned = reference.at(i, t).position;
            let e = (pos[i] - planned).norm();
            errors[i] = e;
            if e > max_err[i].0 {
                max_err[i] = (e, t);
            }
        }
        collisions.observe(t, bodies.contacts(&pos));
        intrusions.observe(t, padded.contacts(&pos));
        let at_mark = marks
            .get(mark)
            .filter(|m| (m.0 - t).abs() <= SAME_TIME)
            .copied();
        let delay_step = at_mark.and_then(|m| m.1);
        let mut holding = Vec::new();
        let mut held_links = Vec::new();
        let mut state_now: Vec<Option<bool>> = vec![None; distinct.len()];
        for &li in &link_index[k_now] {
            let l = &mut link_acc[li];
            let ok = links.check(&pos, &head, l.from, l.to);
            if ok.is_ok() {
                holding.push((l.from, l.to));
                held_links.push(li);
            }
            if delay_step == Some(k_now) {
                l.at_dt = Some(ok.map_err(|f| f.describe()));
            }
            if let Ok(d) = distinct.binary_search(&(l.from, l.to)) {
                state_now[d] = Some(ok.is_ok());
            }
        }
        let chain_ok = links.chain(n, &holding);
        let in_window = t - (k_now as f64) * period < delay - SAME_TIME;
        if let Some(k) = delay_step {
            chain_at_dt[k] = chain_ok;
        }
        match (chain_ok, open_break) {
            (false, None) => open_break = Some(t),
            (true, Some(s)) => {
                broken.push([s, t]);
                open_break = None;
            }
            _ => {}
        }
        // Heading steps: a new one starts at each kT where the commanded index changes.
        let is_sample = at_mark.is_some_and(|m| m.1.is_none());
        if is_sample && k_now >= 1 && (t - k_now as f64 * period).abs() <= SAME_TIME {
            for i in 0..n {
                let (prev, cur) = (
                    &plan.agents[i].states[k_now - 1],
                    &plan.agents[i].states[k_now],
                );
                if prev.heading_index != cur.heading_index {
                    let error = wrap_angle(cur.heading - robots[i].theta).abs();
                    rotations.push(RotationAcc {
                        agent: i,
                        step: k_now,
                        target: cur.heading,
                        turn: wrap_angle(cur.heading - prev.heading),
                        start: t,
                        settled: (error <= o.settle_tolerance).then_some(0.0),
                        error_at_delay: None,
                        previous_error: error,
                        previous_time: t,
                    });
                    active_rotation[i] = Some(rotations.len() - 1);
                } else {
                    active_rotation[i] = None;
                }
            }
        } else {
            for i in 0..n {
                if let Some(r) = active_rotation[i] {
                    let rot = &mut rotations[r];
                    let error = wrap_angle(rot.target - robots[i].theta).abs();
                    if rot.settled.is_none() && error <= o.settle_tolerance {
                        // Linear interpolation of the error between the two instants.
                        let (e0, t0) = (rot.previous_error, rot.previous_time);
                        let frac = if e0 > error {
                            ((e0 - o.settle_tolerance) / (e0 - error)).clamp(0.0, 1.0)
                        } else {
                            1.0
                        };
                        rot.settled = Some(t0 + frac * (t - t0) - rot.start);
                    }
                    rot.previous_error = error;
                    rot.previous_time = t;
                }
            }
        }
        if let Some(k) = delay_step {
            for rot in rotations.iter_mut().filter(|r| r.step == k) {
                let error = wrap_angle(rot.target - robots[rot.agent].theta);
                rot.error_at_delay = Some(error.abs());
            }
        }
        if trace && (t >= next_record - SAME_TIME || at_mark.is_some()) {
            tr.time_s.push(t);
            for i in 0..n {
                let planned = reference.at(i, t).position;
                tr.position[i].push([pos[i].x, pos[i].y]);
                tr.heading[i].push(head[i].rem_euclid(std::f64::consts::TAU));
                tr.planned[i].push([planned.x, planned.y]);
                tr.error_m[i].push(errors[i]);
            }
            for (d, s) in state_now.iter().enumerate() {
                tr.link_state[d].push(*s);
            }
            tr.chain.push(chain_ok);
            if t >= next_record - SAME_TIME {
                next_record += o.record_interval;
            }
        }
        if at_mark.is_some() {
            mark += 1;
        }
        if t >= end - SAME_TIME {
            break;
        }

        // -- integrate one step ------------------------------------------------------------------
        let target = marks.get(mark).map_or(end, |m| m.0);
        let h = o.dt.min(target - t);
        if o.noise.is_active() && t >= next_draw - SAME_TIME {
            for (i, slot) in noise.iter_mut().enumerate() {
                if i != base {
                    *slot = (
                        o.noise.speed_std * rng.normal(),
                        o.noise.turn_rate_std * rng.normal(),
                    );
                }
            }
            next_draw += o.noise.hold;
        }
        for (i, e) in errors.iter().enumerate() {
            sq_err[i] += e * e * h;
        }
        for &li in &held_links {
            link_acc[li].held_time += h;
        }
        if chain_ok {
            chain_time += h;
        }
        if !in_window {
            time_out += h;
            if chain_ok {
                chain_time_out += h;
            }
        }
        let k = k_now;
        let tau0 = t - k as f64 * period;
        for (i, robot) in robots.iter_mut().enumerate() {
            let (dv, dw) = noise[i];
            let psi = reference.in_step(i, k, tau0).heading;
            let (kp, wmax) = (o.kp, o.max_turn_rate);
            let is_base = i == base;
            *robot = robot.rk4(
                tau0,
                h,
                |tau| {
                    if is_base {
                        0.0
                    } else {
                        reference.in_step(i, k, tau).speed + dv
                    }
                },
                |_, theta| (kp * wrap_angle(psi - theta)).clamp(-wmax, wmax) + dw,
            );
        }
        // Times as (last instant hit exactly) + j·dt, so that rounding does not accumulate.
        since_mark += 1;
        t = last_mark + since_mark as f64 * o.dt;
        if marks.get(mark).is_some_and(|m| m.0 - t <= 1e-7) {
            t = marks[mark].0; // land exactly on the instant
            last_mark = t;
            since_mark = 0;
        }
        steps += 1;
    }
    if let Some(s) = open_break {
        broken.push([s, end]);
    }

    let duration = end;
    let robots_report: Vec<RobotTracking> = (0..n)
        .map(|i| RobotTracking {
            agent: i,
            label: scenario.agent_label(i),
            max_error_m: max_err[i].0,
            max_error_time_s: max_err[i].1,
            rms_error_m: (sq_err[i] / duration).sqrt(),
        })
        .collect();
    let max_error_m = robots_report
        .iter()
        .map(|r| r.max_error_m)
        .fold(0.0, f64::max);
    let step_time = |k: usize| {
        if k < nbar {
            period
        } else {
            end - nbar as f64 * period
        }
    };
    let links_report: Vec<LinkRecord> = link_acc
        .into_iter()
        .map(|l| LinkRecord {
            step: l.step,
            from: l.from,
            to: l.to,
            fraction_held: l.held_time / step_time(l.step),
            holds_at_kt_plus_dt: matches!(l.at_dt, Some(Ok(()))),
            failure_at_kt_plus_dt: match l.at_dt {
                Some(Err(why)) => Some(why),
                Some(Ok(())) => None,
                None => Some("not observed".to_string()),
            },
        })
        .collect();
    let rotations_report: Vec<RotationRecord> = rotations
        .into_iter()
        .map(|r| RotationRecord {
            agent: r.agent,
            step: r.step,
            turn_deg: r.turn.to_degrees(),
            rotation_time_s: r.settled,
            within_delay: r.settled.is_some_and(|s| s <= delay + SAME_TIME),
            error_at_delay_deg: r.error_at_delay.unwrap_or(f64::NAN).to_degrees(),
        })
        .collect();
    let max_rotation_time_s = if rotations_report.iter().all(|r| r.rotation_time_s.is_some()) {
        rotations_report
            .iter()
            .filter_map(|r| r.rotation_time_s)
            .reduce(f64::max)
    } else {
        None
    };
    RunReport {
        seed,
        duration_s: duration,
        steps,
        robots: robots_report,
        max_error_m,
        collisions: collisions.finish(),
        margin_intrusions: intrusions.finish(),
        links: links_report,
        chain: ChainRecord {
            fraction_held: chain_time / duration,
            fraction_held_outside_rotation: if time_out > 0.0 {
                chain_time_out / time_out
            } else {
                f64::NAN
            },
            held_at_every_kt_plus_dt: chain_at_dt.iter().all(|&b| b),
            at_kt_plus_dt: chain_at_dt,
            broken,
        },
        rotations: rotations_report,
        max_rotation_time_s,
        trace: trace.then_some(tr),
    }
}

//! Unit tests of the formulation: hand-computed rows per family, big-M validity and tightness, Theorem 1.

use super::*;
use crate::ir::{MilpModel, VarKind};
use proptest::prelude::*;
use std::collections::HashMap;
use std::f64::consts::PI;

/// Two agents (base + leader), two steps, four headings, no obstacles.
const TWO_AGENTS: &str = r#"
name = "two-agents"
[region]
min = [0.0, 0.0]
max = [3.0, 2.0]
[params]
max_horizon = 2
orientations = 4
[base]
position = [0.5, 1.0]
heading_deg = 0.0
[leader]
position = [1.2, 1.0]
heading_deg = 0.0
[[targets]]
box = [1.8, 0.8, 2.2, 1.2]
"#;

fn two_agents() -> Scenario {
    Scenario::from_toml_str(TWO_AGENTS, "two_agents.toml").expect("valid test scenario")
}

fn paper() -> Scenario {
    Scenario::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../scenarios/paper_4x3.toml"
    ))
    .expect("paper scenario")
}

/// Row `name` as (variable name → coefficient, lower, upper).
fn row(model: &MilpModel, name: &str) -> (HashMap<String, f64>, f64, f64) {
    let r = model
        .rows()
        .iter()
        .position(|r| r.name == name)
        .unwrap_or_else(|| panic!("row {name} missing"));
    let coefs = model
        .csr()
        .row(r)
        .map(|(c, v)| (model.vars()[c].name.clone(), v))
        .collect();
    (coefs, model.rows()[r].lower, model.rows()[r].upper)
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9
}

#[test]
fn dynamics_rows_by_hand() {
    let f = formulate(&two_agents(), &FormulationOptions::default()).unwrap();
    let m = &f.model;
    // σ(k) = ξ(k)T + a(k)T²/2 with T = 4.
    let (c, lo, hi) = row(m, "sigma_def_1_0");
    assert!(close(c["sigma_1_0"], 1.0) && close(c["xi_1_0"], -4.0) && close(c["a_1_0"], -8.0));
    assert!(close(lo, 0.0) && close(hi, 0.0));
    // ξ(k+1) = ξ(k) + a(k)T.
    let (c, _, _) = row(m, "speed_update_1_1");
    assert!(close(c["xi_1_2"], 1.0) && close(c["xi_1_1"], -1.0) && close(c["a_1_1"], -4.0));
    // Heading g = 0 (cos = 1): dx − σ ≤ 0 when b = 1; M = max dx − min σ = 0.88 − 0.
    let (c, _, hi) = row(m, "dyn_x_up_1_1_0");
    assert!(close(c["dx_1_1"], 1.0) && close(c["sigma_1_1"], -1.0));
    assert!(close(c["bori_1_1_0"], 0.88) && close(hi, 0.88));
    // Heading g = 2 (cos = −1): dx + σ ≤ 0; M = 0.88 + 0.88.
    let (c, _, hi) = row(m, "dyn_x_up_1_1_2");
    assert!(close(c["sigma_1_1"], 1.0) && close(c["bori_1_1_2"], 1.76) && close(hi, 1.76));
    // Heading g = 1 (cos = 0 exactly): dx ≤ 0 when b = 1.
    let (c, _, _) = row(m, "dyn_x_up_1_1_1");
    assert!(!c.contains_key("sigma_1_1"));
    // One-hot headings, fixed at k = 0.
    let (c, lo, hi) = row(m, "ori_onehot_1_2");
    assert_eq!(c.len(), 4);
    assert!(close(lo, 1.0) && close(hi, 1.0));
    let b00 = m.var_by_name("bori_1_0_0").unwrap();
    assert_eq!(m.vars()[b00.0].lower, 1.0);
    // The base is static: no dynamics rows, fixed position.
    assert!(m.rows().iter().all(|r| !r.name.starts_with("dyn_x_up_0_")));
    let bx = m.var_by_name("rx_0_2").unwrap();
    assert_eq!((m.vars()[bx.0].lower, m.vars()[bx.0].upper), (0.5, 0.5));
    // Every robot starts at rest.
    let xi0 = m.var_by_name("xi_1_0").unwrap();
    assert_eq!((m.vars()[xi0.0].lower, m.vars()[xi0.0].upper), (0.0, 0.0));
}

#[test]
fn heading_rows_by_hand() {
    let f = formulate(&two_agents(), &FormulationOptions::default()).unwrap();
    let m = &f.model;
    // ψ = Σ_g ψ̂_g b_g with ψ̂ = 0, π/2, π, 3π/2.
    let (c, _, _) = row(m, "psi_def_1_1");
    assert!(close(c["psi_1_1"], 1.0) && close(c["bori_1_1_1"], -PI / 2.0));
    assert!(close(c["bori_1_1_3"], -1.5 * PI) && !c.contains_key("bori_1_1_0"));
    // disc_1: Δψ − M b1 ≤ π with M = 3π/2 − π.
    let (c, _, hi) = row(m, "disc1_1_1");
    assert!(close(c["bdisc1_1_1"], -PI / 2.0) && close(hi, PI));
    // disc_3 (corrected sign): Δψ̄ − Δψ + 2π b1 − 2π b2 = 0.
    let (c, _, _) = row(m, "disc3_1_0");
    assert!(close(c["bdisc1_1_0"], 2.0 * PI) && close(c["bdisc2_1_0"], -2.0 * PI));
    let d = m.var_by_name("dpsibar_1_0").unwrap();
    assert!(close(m.vars()[d.0].upper, PI / 3.0) && close(m.vars()[d.0].lower, -PI / 3.0));
}

#[test]
fn wrap_330_to_0_is_plus_30() {
    assert!(close(
        crate::plan::wrap_angle(0.0 - 330f64.to_radians()),
        30f64.to_radians()
    ));
    assert!(close(
        crate::plan::wrap_angle(330f64.to_radians()),
        -30f64.to_radians()
    ));
    // In the model: ψ(k) = 330° (g = 11 of 12), ψ(k+1) = 0 forces b2 = 1 and Δψ̄ = +30°.
    let psi_k = 330f64.to_radians();
    let (b1, b2) = (0.0, 1.0);
    let dpsibar = (0.0 - psi_k) - 2.0 * PI * b1 + 2.0 * PI * b2;
    assert!(close(dpsibar, 30f64.to_radians()));
}

#[test]
fn chain_cone_targets_cost_rows_by_hand() {
    let s = two_agents();
    let f = formulate(&s, &FormulationOptions::default()).unwrap();
    let m = &f.model;
    // Only base → leader can link; degree rows force it.
    assert_eq!(f.vars.link.len(), 1);
    let (c, lo, hi) = row(m, "indeg_1_1");
    assert!(close(c["bcon_0_1_1"], 1.0) && close(lo, 1.0) && close(hi, 1.0));
    // Light cone side 0 of heading 0 (the radial side at −30°): normal (−sin(−30°)... ) as the polytope says.
    let cone = s.light_cone();
    let shrunk = cone.shrunk_polytope(0.0, s.shrink_distance()).unwrap();
    let h0 = shrunk.half_spaces()[0];
    let (c, _, hi) = row(m, "cone_0_1_1_0_0");
    assert!(close(c["ry_1_1"], h0.normal.y));
    // M from the region: max of n·(r_leader − r_base) over the leader's box.
    let free = s.free_region();
    let maxact = h0.normal.x.max(0.0) * free.max.x
        + h0.normal.x.min(0.0) * free.min.x
        + h0.normal.y.max(0.0) * free.max.y
        + h0.normal.y.min(0.0) * free.min.y
        - h0.normal.x * 0.5
        - h0.normal.y * 1.0;
    let mm = maxact - h0.offset;
    assert!(close(c["bori_0_1_0"], mm) && close(c["bcon_0_1_1"], mm));
    assert!(close(hi, h0.offset + 2.0 * mm));
    // Targets: the target at x >= 1.8 is 0.6 m away; from rest the leader covers at most
    // T·(0 + 0.22)/2 = 0.44 m in one step (speed capped at 0.22) and 1.32 m in two.
    assert!(f.vars.target[0][0].is_none() && f.vars.target[0][1].is_none());
    assert!(f.vars.target[0][2].is_some());
    let (c, lo, _) = row(m, "horizon_0");
    assert!(close(c["N"], 1.0) && close(c["btar_0_2"], -2.0) && !c.contains_key("btar_0_1"));
    let nv = m.var_by_name("N").unwrap();
    assert_eq!(
        m.vars()[nv.0].lower,
        2.0,
        "N is at least the earliest possible visit"
    );
    assert!(close(lo, 0.0));
    // Cost: N + 0.1|a| + 0.1|Δψ̄| over k = 0..N̄−1.
    let obj = &m.objective().coefficients;
    let n = m.var_by_name("N").unwrap();
    assert_eq!(obj[n.0], 1.0);
    assert_eq!(obj[m.var_by_name("aabs_1_1").unwrap().0], 0.1);
    assert_eq!(obj[m.var_by_name("dpsiabs_0_0").unwrap().0], 0.1);
    assert!(
        m.var_by_name("aabs_0_0").is_none(),
        "the base never accelerates"
    );
    assert!(m.var_by_name("aabs_1_2").is_none(), "no input at k = N̄");
}

#[test]
fn collision_rows_by_hand() {
    let text = TWO_AGENTS.replace(
        "[[targets]]",
        "[[obstacles]]\nbox = [1.0, 0.0, 1.3, 0.5]\n[[targets]]",
    );
    let s = Scenario::from_toml_str(&text, "t.toml").unwrap();
    // The paper's rows at the sample instants (no longer the default, see segment_rows_by_hand).
    let samples = FormulationOptions {
        collision: CollisionEncoding::Samples,
        ..FormulationOptions::default()
    };
    let f = formulate(&s, &samples).unwrap();
    let m = &f.model;
    // Pairwise separation: rx_1 − rx_0 ≥ s = 0.338 when the binary is 1.
    let (c, _, hi) = row(m, "sep_0_1_1_xn");
    let mm = c["bsep_0_1_1_xn"];
    assert!(close(c["rx_1_1"], -1.0));
    // Written as −(rx1 − rx0) + M b ≤ −s + M with M = s − min(rx1 − rx0) = s − (0.169 − 0.5).
    assert!(close(mm, 0.338 - (0.169 - 0.5)));
    assert!(close(hi, -0.338 + mm));
    // Grown obstacle faces: [1.0 − 0.169, 1.3 + 0.169] × [0 − 0.169, 0.5 + 0.169]; the bottom face is
    // outside the free region (y ≥ 0.169 is always above −0.169... but below the face is impossible).
    let faces: Vec<_> = m
        .vars()
        .iter()
        .filter(|v| v.name.starts_with("bobs_1_0_1_"))
        .collect();
    assert_eq!(
        faces.len(),
        3,
        "the face below the floor cannot be chosen and is not created"
    );
    let (_, lo, _) = row(m, "obs_any_1_0_1");
    assert_eq!(lo, 1.0);
}

#[test]
fn segment_rows_by_hand() {
    let text = TWO_AGENTS.replace(
        "[[targets]]",
        "[[obstacles]]\nbox = [1.0, 0.0, 1.3, 0.5]\n[[targets]]",
    );
    let s = Scenario::from_toml_str(&text, "t.toml").unwrap();
    let f = formulate(&s, &FormulationOptions::default()).unwrap();
    let m = &f.model;
    assert_eq!(f.options.collision, CollisionEncoding::Segments);
    // No sample rows: the segment rows imply them.
    assert!(m
        .rows()
        .iter()
        .all(|r| !r.name.starts_with("obs_") && !r.name.starts_with("sep_")));
    // The leader's step 1 segment beyond the grown obstacle's left face x ≤ 0.831 (outward normal
    // −x): −rx(1) ≥ −0.831 and −rx(2) ≥ −0.831 when the binary is 1. Faces are in the grown box's
    // order (bottom, right, top, left); the bottom face cannot be chosen (below the floor).
    let faces: Vec<_> = m
        .vars()
        .iter()
        .filter(|v| v.name.starts_with("bseg_1_0_1_"))
        .map(|v| v.name.clone())
        .collect();
    assert_eq!(faces, ["bseg_1_0_1_1", "bseg_1_0_1_2", "bseg_1_0_1_3"]);
    for (e, var) in [(0, "rx_1_1"), (1, "rx_1_2")] {
        let (c, _, hi) = row(m, &format!("seg_1_0_1_3_{e}"));
        // Written as rx + M b ≤ 0.831 + M, M = max rx − 0.831 = (3 − 0.169) − 0.831.
        let mm = c["bseg_1_0_1_3"];
        assert!(close(c[var], 1.0) && close(mm, 2.831 - 0.831), "{c:?}");
        assert!(close(hi, 0.831 + mm));
    }
    let (c, lo, _) = row(m, "seg_any_1_0_1");
    assert_eq!(lo, 1.0);
    assert_eq!(c.len(), 3);
    // Leads of step 1: lead_x − (T/2)·cos ψ_g·ξ(1) = 0 when b_ori(1,1,g) = 1; heading g = 0:
    // lead_x − 2 ξ ≤ 0 with M = max(lead_x − 2ξ) = 0.44 (|lead| ≤ (T/2)·ξ_max = 0.44).
    let (c, _, hi) = row(m, "lead_x_up_1_1_0");
    assert!(close(c["lead_x_1_1"], 1.0) && close(c["xi_1_1"], -2.0));
    assert!(close(c["bori_1_1_0"], 0.44) && close(hi, 0.44));
    let lead = m.vars().iter().find(|v| v.name == "lead_x_1_0").unwrap();
    assert_eq!((lead.lower, lead.upper), (0.0, 0.0), "at rest at k = 0");
    // The pair base–leader over step 1, side "xn" (rx_1 − rx_0 ≥ s): at k = 1, at the middle
    // control point rx_1(1) + lead_x_1(1) (the base's lead is 0) and at k = 2.
    let (c, _, _) = row(m, "sweep_0_1_1_xn_1");
    assert!(
        close(c["rx_1_1"], -1.0) && close(c["lead_x_1_1"], -1.0),
        "{c:?}"
    );
    assert!(close(c["lead_x_0_1"], 1.0), "{c:?}");
    let base_lead = m.vars().iter().find(|v| v.name == "lead_x_0_1").unwrap();
    assert_eq!(
        (base_lead.lower, base_lead.upper),
        (0.0, 0.0),
        "the base never moves"
    );
    let (c, _, _) = row(m, "sweep_0_1_1_xn_2");
    assert!(close(c["rx_1_2"], -1.0));
    let (_, lo, _) = row(m, "sweep_any_0_1_1");
    assert_eq!(lo, 1.0);
}

#[test]
fn rotation_window_rows_by_hand() {
    // Base, a relay and the leader in a row, facing +x.
    let text = TWO_AGENTS
        .replace(
            "[leader]\nposition = [1.2, 1.0]",
            "[[relays]]\nposition = [1.1, 1.0]\nheading_deg = 0.0\n[leader]\nposition = [1.7, 1.0]",
        )
        .replace("box = [1.8, 0.8, 2.2, 1.2]", "box = [2.2, 0.8, 2.6, 1.2]");
    let s = Scenario::from_toml_str(&text, "t.toml").unwrap();
    let f = formulate(&s, &FormulationOptions::default()).unwrap();
    let m = &f.model;
    assert_eq!(f.options.links, LinkWindow::Rotation);
    // λ = Δt/T = 1/4: a robot's position at 1T + Δt is
    // (1 − λ²)·r(1) + 2λ(1 − λ)·lead(1) + λ²·r(2) = 0.9375 r(1) + 0.375 lead(1) + 0.0625 r(2).
    // Cone of the relay (heading 0, unshrunk) at k = 1, its right radial side (outward normal
    // (sin(−30°), −cos(−30°)) = (−0.5, −0.866)): −0.5·x_rel − 0.866·y_rel ≤ 0, with
    // rel = leader − relay.
    let (c, _, _) = row(m, "cone_dt_1_2_1_0_0");
    assert!(close(c["rx_2_1"], -0.5 * 0.9375), "{c:?}");
    assert!(close(c["lead_x_2_1"], -0.5 * 0.375), "{c:?}");
    assert!(close(c["rx_2_2"], -0.5 * 0.0625), "{c:?}");
    assert!(close(c["ry_2_1"], -(3f64.sqrt() / 2.0) * 0.9375), "{c:?}");
    assert!(close(c["rx_1_1"], 0.5 * 0.9375), "{c:?}");
    assert!(close(c["lead_x_1_1"], 0.5 * 0.375), "{c:?}");
    // None where the shrunk cone at kT implies them: the base's links (it does not move) and
    // k = 0 (from rest both move at most 0.1 m < d); none at k = N̄ (no step after it).
    let dt_rows: Vec<&str> = m
        .rows()
        .iter()
        .map(|r| r.name.as_str())
        .filter(|n| n.starts_with("cone_dt_"))
        .collect();
    assert!(!dt_rows.is_empty());
    assert!(
        dt_rows.iter().all(|n| !n.starts_with("cone_dt_0_")),
        "{dt_rows:?}"
    );
    assert!(dt_rows.iter().all(|n| !n.starts_with("cone_dt_1_2_0_")));
    assert!(dt_rows.iter().all(|n| !n.starts_with("cone_dt_1_2_2_")));
    // No facing of the relay receiving from the base at k = 1, its right radial side: the margin
    // of the window is the base's reach (0) plus the relay's (ξ_max·Δt = 0.22) times
    // max(0, n·u) = max(0, −0.5) = 0, so the row asks n·(r_0 − r_1) ≥ 0 as at kT; a chord side
    // (normal at 0° − 30° + 30°/4·… with n·u > 0) asks 0.22·(n·u) more.
    let cone = s.light_cone().polytope(0.0).half_spaces();
    let radial = &cone[0];
    assert!(close(facing::window_margin(&s, 0, 1, 1, 0, radial), 0.0));
    let chord = &cone[2];
    let along = chord.normal.x; // heading 0: u = (1, 0)
    assert!(along > 0.0);
    assert!(close(
        facing::window_margin(&s, 0, 1, 1, 0, chord),
        0.22 * along
    ));
    // From rest (k = 0) a relay moves at most a_max·Δt²/2 = 0.05 m; the base never.
    assert!(close(facing::window_reach(&s, 1, 0), 0.05));
    assert!(close(facing::window_reach(&s, 1, 1), 0.22));
    assert!(close(facing::window_reach(&s, 0, 1), 0.0));
    // The rows: the base behind the relay can only be beyond a radial side of the relay's cone
    // (the chords are not created), whose margin is the base's reach, 0: the same row as at kT.
    let (c2, _, hi) = row(m, "front_0_1_1_0_0");
    assert!(c2.contains_key("bfro_0_1_1_0"), "{c2:?}");
    // With the paper's window none of this.
    let paper_links = FormulationOptions {
        links: LinkWindow::Samples,
        collision: CollisionEncoding::Samples,
        ..FormulationOptions::default()
    };
    let g = formulate(&s, &paper_links).unwrap();
    assert!(g.model.rows().iter().all(|r| !r.name.contains("_dt_")));
    assert!(g.vars.lead.is_empty());
    assert!(g.model.var_by_name("lead_x_1_1").is_none());
    let (_, _, hi3) = row(&g.model, "front_0_1_1_0_0");
    assert!(close(hi3, hi), "{hi3} {hi}");
}

/// Every indicator row of the paper mission: M valid (redundant when that binary is off) and tight.
#[test]
fn big_m_valid_and_tight_on_paper_mission() {
    let f = formulate(&paper(), &FormulationOptions::default()).unwrap();
    let m = &f.model;
    let mut checked = 0;
    for (r, rowdef) in m.rows().iter().enumerate() {
        let Some(bm) = &rowdef.big_m else { continue };
        let ind: HashMap<usize, f64> = bm.terms.iter().map(|&(v, mv)| (v.0, mv)).collect();
        let entries: Vec<(usize, f64)> = m.csr().row(r).collect();
        // Max activity of the non-indicator part over the variable bounds (a box; exact).
        let rest: f64 = entries
            .iter()
            .filter(|(c, _)| !ind.contains_key(c))
            .map(|&(c, v)| {
                let var = &m.vars()[c];
                if v >= 0.0 {
                    v * var.upper
                } else {
                    v * var.lower
                }
            })
            .sum();
        assert!(
            rest.is_finite(),
            "row {} has an unbounded variable",
            rowdef.name
        );
        for &(off, _) in &bm.terms {
            // Indicator contributions: the one switched off at its inactive value, the others active.
            let mut act = rest;
            for &(c, coef) in entries.iter().filter(|(c, _)| ind.contains_key(c)) {
                let var = &m.vars()[c];
                assert_eq!(var.kind, VarKind::Binary);
                let active_at_one = coef > 0.0;
                let value = if c == off.0 {
                    if active_at_one {
                        0.0
                    } else {
                        1.0
                    }
                } else if active_at_one {
                    1.0
                } else {
                    0.0
                };
                act += coef * value;
            }
            let slack = rowdef.upper - act;
            assert!(
                slack >= -1e-9,
                "row {}: M too small by {}",
                rowdef.name,
                -slack
            );
            assert!(
                slack <= 1e-6,
                "row {}: M larger than needed by {slack}",
                rowdef.name
            );
            checked += 1;
        }
    }
    assert!(checked > 5000, "only {checked} indicator checks");
}

/// Base (fixed heading), leader; four headings with ±90° increments, so the leader can turn.
const TURNING: &str = r#"
name = "turning"
[region]
min = [0.0, 0.0]
max = [3.0, 2.0]
[params]
max_horizon = 2
orientations = 4
heading_step_deg = [-90.0, 90.0]
[base]
position = [0.5, 1.0]
heading_deg = 0.0
rotates = false
[leader]
position = [1.2, 1.0]
heading_deg = 0.0
[[targets]]
box = [1.8, 0.8, 2.2, 1.2]
"#;

#[test]
fn hull_dynamics_rows_by_hand() {
    // Rows at the samples only: no leads, whose indicator rows (one pair per heading) the
    // dynamics family writes in every encoding; the hull rows themselves have no big M.
    let o = FormulationOptions {
        dynamics: DynamicsEncoding::Hull,
        collision: CollisionEncoding::Samples,
        links: LinkWindow::Samples,
        ..FormulationOptions::default()
    };
    let f = formulate(&two_agents(), &o).unwrap();
    let m = &f.model;
    // σ_g ≤ ξ_max·T·b_ori(g) = 0.88·b_ori(g); no lower row (ξ_min = 0).
    let (c, lo, hi) = row(m, "dyn_hull_up_1_1_2");
    assert!(close(c["sigma_1_1_2"], 1.0) && close(c["bori_1_1_2"], -0.88));
    assert!(lo == f64::NEG_INFINITY && close(hi, 0.0));
    assert!(m.rows().iter().all(|r| !r.name.starts_with("dyn_hull_lo_")));
    let sg = m.var_by_name("sigma_1_1_2").unwrap();
    assert_eq!((m.vars()[sg.0].lower, m.vars()[sg.0].upper), (0.0, 0.88));
    // σ = Σ_g σ_g.
    let (c, lo, hi) = row(m, "dyn_hull_sigma_1_1");
    assert_eq!(c.len(), 5);
    assert!(
        close(c["sigma_1_1"], -1.0) && (0..4).all(|g| close(c[&format!("sigma_1_1_{g}")], 1.0))
    );
    assert!(close(lo, 0.0) && close(hi, 0.0));
    // dx = Σ cos ψ_g σ_g: +1 for 0°, −1 for 180°, nothing for 90° and 270° (cos = 0 exactly).
    let (c, _, _) = row(m, "dyn_hull_x_1_1");
    assert_eq!(c.len(), 3);
    assert!(
        close(c["dx_1_1"], -1.0) && close(c["sigma_1_1_0"], 1.0) && close(c["sigma_1_1_2"], -1.0)
    );
    let (c, _, _) = row(m, "dyn_hull_y_1_1");
    assert!(
        close(c["dy_1_1"], -1.0) && close(c["sigma_1_1_1"], 1.0) && close(c["sigma_1_1_3"], -1.0)
    );
    // At k = 0 the heading is fixed: only its σ_g exists.
    assert!(m.var_by_name("sigma_1_0_0").is_some() && m.var_by_name("sigma_1_0_1").is_none());
    assert_eq!(f.vars.disp_heading[1][0].len(), 1);
    assert_eq!(f.vars.disp_heading[1][1].len(), 4);
    // No indicator rows in the family, no rows for the static base, the shared rows unchanged.
    let st = f.statistics();
    let dynamics = st
        .per_family
        .iter()
        .find(|s| s.family == "dynamics")
        .unwrap();
    assert_eq!(dynamics.big_m_rows, 0);
    assert!(m
        .rows()
        .iter()
        .all(|r| !r.name.starts_with("dyn_hull_sigma_0_")));
    assert_eq!(f.vars.disp_heading.len(), 2);
    assert!(
        f.vars.disp_heading[0].is_empty(),
        "the base has no displacement per heading"
    );
    let (c, _, _) = row(m, "sigma_def_1_0");
    assert!(close(c["xi_1_0"], -4.0) && close(c["a_1_0"], -8.0));
}

#[test]
fn flow_heading_rows_by_hand() {
    let s = Scenario::from_toml_str(TURNING, "turning.toml").unwrap();
    let o = FormulationOptions {
        heading: HeadingEncoding::Flow,
        ..FormulationOptions::default()
    };
    let f = formulate(&s, &o).unwrap();
    let m = &f.model;
    let has = |name: &str| m.var_by_name(name).is_some();
    // k = 0: from the fixed heading 0° to 0°, 90° and 270° (−90°); 180° is not an allowed increment.
    assert!(has("zhead_1_0_0_0") && has("zhead_1_0_0_1") && has("zhead_1_0_0_3"));
    assert!(!has("zhead_1_0_0_2") && !has("zhead_1_0_1_1"));
    assert_eq!(f.vars.heading_arcs[1][0].len(), 3);
    assert_eq!(f.vars.heading_arcs[1][1].len(), 12);
    // Flow conservation: out of heading 1 at k = 1 into 0, 1, 2; into heading 3 at k = 2 from 2, 3, 0.
    let (c, lo, hi) = row(m, "flow_out_1_1_1");
    assert_eq!(c.len(), 4);
    assert!(
        close(c["bori_1_1_1"], -1.0) && (0..3).all(|g| close(c[&format!("zhead_1_1_1_{g}")], 1.0))
    );
    assert!(close(lo, 0.0) && close(hi, 0.0));
    let (c, _, _) = row(m, "flow_in_1_1_3");
    assert!(
        close(c["bori_1_2_3"], -1.0)
            && ["2", "3", "0"]
                .iter()
                .all(|g| close(c[&format!("zhead_1_1_{g}_3")], 1.0))
    );
    // |Δψ̄| = Σ |Δψ̄(g,g')|·z: π/2 on every turning arc, nothing on the straight ones.
    let (c, lo, hi) = row(m, "flow_cost_1_1");
    assert!(
        close(c["dpsiabs_1_1"], 1.0)
            && close(c["zhead_1_1_0_1"], -PI / 2.0)
            && close(c["zhead_1_1_0_3"], -PI / 2.0)
    );
    assert!(!c.contains_key("zhead_1_1_0_0") && close(lo, 0.0) && close(hi, 0.0));
    assert_eq!(
        m.objective().coefficients[m.var_by_name("dpsiabs_1_1").unwrap().0],
        0.1
    );
    // No ψ, Δψ̄ or wrap columns; the base does not rotate: one straight arc per step and no |Δψ̄|.
    assert!(!has("psi_1_1") && !has("dpsibar_1_0") && !has("bdisc1_1_0"));
    assert_eq!(f.vars.heading_arcs[0][1].len(), 1);
    assert!(f.vars.dpsi_abs[0].iter().all(Option::is_none));
    assert!(!has("dpsiabs_0_0"));
    // A rotating base gets arcs and pays for turning like the robots.
    let rotating = formulate(&two_agents(), &o).unwrap();
    assert!(
        rotating.vars.dpsi_abs[0].iter().all(Option::is_none),
        "±60° on a 90° grid: no turn"
    );
    let mut s2 = s.clone();
    s2.base_rotates = true;
    let f2 = formulate(&s2, &o).unwrap();
    assert_eq!(f2.vars.heading_arcs[0][1].len(), 12);
    assert!(f2.vars.dpsi_abs[0].iter().all(Option::is_some));
}

#[test]
fn options_parse_and_validate() {
    let o: FormulationOptions = toml::from_str("los = \"faces\"\nno_facing = \"paper\"").unwrap();
    assert_eq!(o.los, LosEncoding::Faces);
    assert_eq!(o.no_facing, NoFacingEncoding::Paper);
    let o: FormulationOptions = toml::from_str("heading = \"flow\"\ndynamics = \"hull\"").unwrap();
    assert_eq!(o.heading, HeadingEncoding::Flow);
    assert_eq!(o.dynamics, DynamicsEncoding::Hull);
    assert!(toml::from_str::<FormulationOptions>("dynamics = \"convex\"").is_err());
    for d in DynamicsEncoding::ALL {
        assert_eq!(d.to_string().parse::<DynamicsEncoding>(), Ok(d));
    }
    assert_eq!(
        " Big-M ".parse::<DynamicsEncoding>(),
        Ok(DynamicsEncoding::BigM)
    );
    assert!(toml::from_str::<FormulationOptions>("lso = \"faces\"").is_err());
    let bad = FormulationOptions {
        los: LosEncoding::Sampled { points: 0 },
        ..FormulationOptions::default()
    };
    assert!(bad.validate().is_err());
}

#[test]
fn fixed_chain_has_only_file_order_links() {
    let o = FormulationOptions {
        chain: ChainMode::Fixed,
        ..FormulationOptions::default()
    };
    let f = formulate(&paper(), &o).unwrap();
    let keys: Vec<_> = f.vars.link.keys().copied().collect();
    assert_eq!(keys, vec![(0, 1), (1, 2), (2, 3)]);
    let v = f.vars.link_var(1, 2, 3).unwrap();
    assert_eq!(f.model.vars()[v.0].lower, 1.0);
}

#[test]
fn unreachable_target_gives_an_infeasible_row_not_an_error() {
    let s = Scenario::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../scenarios/unreachable_target.toml"
    ))
    .unwrap();
    let f = formulate(&s, &FormulationOptions::default()).unwrap();
    assert!(f
        .vars
        .target
        .iter()
        .any(|cols| cols.iter().all(Option::is_none)));
}

#[test]
fn statistics_name_every_family() {
    let f = formulate(&paper(), &FormulationOptions::default()).unwrap();
    let st = f.statistics();
    let names: Vec<&str> = st.per_family.iter().map(|s| s.family.as_str()).collect();
    assert_eq!(
        names,
        [
            "dynamics",
            "heading_increments",
            "chain_connectivity",
            "light_cone",
            "line_of_sight",
            "no_facing",
            "collision",
            "targets",
            "cost"
        ]
    );
    assert_eq!(st.total.integer, 1);
}

/// A family that delegates every hook to a built-in one under the same name (a "variant" that
/// changes nothing): formulating with it must give the same model, plans and errors.
struct Delegate<F: ConstraintFamily>(F);

impl<F: ConstraintFamily> ConstraintFamily for Delegate<F> {
    fn name(&self) -> &str {
        self.0.name()
    }
    fn add_to(&self, ctx: &mut FormulationContext<'_>) -> Result<(), FormulationError> {
        self.0.add_to(ctx)
    }
    fn check_initial_data(&self, check: &InitialCheck<'_>) -> Result<(), FormulationError> {
        self.0.check_initial_data(check)
    }
    fn check_initial_link(
        &self,
        check: &InitialCheck<'_>,
        from: usize,
        to: usize,
    ) -> Result<(), String> {
        self.0.check_initial_link(check, from, to)
    }
    fn decode(&self, ctx: &DecodeContext<'_>, plan: &mut crate::plan::Plan) {
        self.0.decode(ctx, plan)
    }
    fn encode(
        &self,
        plan: &crate::plan::Plan,
        out: &mut Assignment<'_>,
    ) -> Result<(), EncodeError> {
        self.0.encode(plan, out)
    }
}

fn same_model(a: &MilpModel, b: &MilpModel) {
    assert_eq!(a.vars(), b.vars());
    assert_eq!(a.rows(), b.rows());
    assert_eq!(a.families(), b.families());
    let (ca, cb): (Vec<_>, Vec<_>) = (
        (0..a.num_rows())
            .map(|r| a.csr().row(r).collect::<Vec<_>>())
            .collect(),
        (0..b.num_rows())
            .map(|r| b.csr().row(r).collect::<Vec<_>>())
            .collect(),
    );
    assert_eq!(ca, cb);
    assert_eq!(a.objective(), b.objective());
}

#[test]
fn replacing_every_family_by_an_identical_variant_changes_nothing() {
    let s = paper();
    let o = FormulationOptions::default();
    let reference = formulate(&s, &o).unwrap();
    let families = FamilySet::builtin()
        .replace("dynamics", Delegate(dynamics::Dynamics))
        .and_then(|f| f.replace("heading_increments", Delegate(heading::HeadingIncrements)))
        .and_then(|f| f.replace("chain_connectivity", Delegate(chain::ChainConnectivity)))
        .and_then(|f| f.replace("light_cone", Delegate(cone::LightConeFamily)))
        .and_then(|f| f.replace("line_of_sight", Delegate(los::LineOfSight)))
        .and_then(|f| f.replace("no_facing", Delegate(facing::NoFacing)))
        .and_then(|f| f.replace("collision", Delegate(collision::Collision)))
        .and_then(|f| f.replace("targets", Delegate(targets::Targets)))
        .and_then(|f| f.replace("cost", Delegate(cost::Cost)))
        .unwrap();
    let variant = formulate_with(&s, &o, &families).unwrap();
    same_model(&reference.model, &variant.model);
    assert_eq!(reference.vars, variant.vars);
    // Decoding and encoding go through the families too: a point of the reference decodes to the
    // same plan in both, and encodes to the same vector.
    let x: Vec<f64> = reference
        .model
        .vars()
        .iter()
        .enumerate()
        .map(|(j, v)| {
            if j % 3 == 0 {
                v.upper.min(1.0)
            } else {
                v.lower.max(0.0)
            }
        })
        .collect();
    let plan = reference.decode(&s, &x);
    assert_eq!(plan, variant.decode(&s, &x));
    assert_eq!(
        reference.assign(&plan).unwrap(),
        variant.assign(&plan).unwrap()
    );
}

#[test]
fn a_family_switched_off_leaves_no_rows() {
    let s = paper();
    let o = FormulationOptions::default();
    let all = formulate(&s, &o).unwrap();
    let set = FamilySet::builtin().without("no_facing").unwrap();
    let f = set.formulate(&s, &o).unwrap();
    assert!(!f.model.families().iter().any(|n| n == "no_facing"));
    let facing_rows = all
        .statistics()
        .per_family
        .iter()
        .find(|st| st.family == "no_facing")
        .map(|st| st.rows)
        .unwrap();
    assert!(facing_rows > 0);
    assert_eq!(f.model.num_rows() + facing_rows, all.model.num_rows());
    // The others are unchanged: the same collision rows.
    let names = |m: &MilpModel, fam: &str| -> Vec<String> {
        m.rows()
            .iter()
            .filter(|r| m.family_name(r.family) == fam)
            .map(|r| r.name.clone())
            .collect()
    };
    assert_eq!(names(&f.model, "collision"), names(&all.model, "collision"));
}

/// A user family whose initial-link check refuses one link: the chain family's k = 0 check sees it.
struct NoLink(usize, usize);

impl ConstraintFamily for NoLink {
    fn name(&self) -> &str {
        "no_link"
    }
    fn add_to(&self, _: &mut FormulationContext<'_>) -> Result<(), FormulationError> {
        Ok(())
    }
    fn check_initial_link(
        &self,
        _: &InitialCheck<'_>,
        from: usize,
        to: usize,
    ) -> Result<(), String> {
        if (from, to) == (self.0, self.1) {
            Err("refused by the test family".to_string())
        } else {
            Ok(())
        }
    }
}

#[test]
fn user_initial_checks_join_the_chain_check() {
    let s = paper();
    // Free chain: base -> relays[0] refused, but base must transmit to someone at k = 0 and the
    // other receivers are out of its reach, so no chain is left; the message names the link.
    let set = FamilySet::builtin().with(NoLink(0, 1)).unwrap();
    let err = set
        .formulate(&s, &FormulationOptions::default())
        .unwrap_err();
    let FormulationError::InitialDataRejected(msg) = &err else {
        panic!("expected InitialDataRejected, got {err:?}");
    };
    assert_eq!(
        msg,
        "at k = 0 the link base -> relays[0]: refused by the test family; no other chain satisfies the encodings at k = 0 either"
    );
    // A link no chain needs is no obstacle.
    let set = FamilySet::builtin().with(NoLink(1, 3)).unwrap();
    assert!(set.formulate(&s, &FormulationOptions::default()).is_ok());
    // The dynamics family's own check still runs first.
    let mut slow = s.clone();
    slow.params.speed_min = 0.01;
    let err = set
        .formulate(&slow, &FormulationOptions::default())
        .unwrap_err();
    assert!(
        err.to_string().contains("every robot starts at rest"),
        "{err}"
    );
}

fn has_path(n_agents: usize, links: &[(usize, usize)]) -> bool {
    let leader = n_agents - 1;
    let mut seen = vec![false; n_agents];
    let mut stack = vec![0];
    while let Some(a) = stack.pop() {
        if a == leader {
            return true;
        }
        if std::mem::replace(&mut seen[a], true) {
            continue;
        }
        stack.extend(links.iter().filter(|l| l.0 == a).map(|l| l.1));
    }
    false
}

proptest! {
    /// Theorem 1: any 0/1 link assignment satisfying the model's degree rows has a path base → leader.
    #[test]
    fn theorem_1_degree_rows_imply_a_path(relays in 0usize..4, bits in proptest::collection::vec(any::<bool>(), 20), perm in Just(()).prop_perturb(|_, mut rng| {
        let mut p: Vec<usize> = (0..5).collect();
        for i in (1..p.len()).rev() { p.swap(i, (rng.next_u32() as usize) % (i + 1)); }
        p
    })) {
        let n_agents = relays + 2;
        let mut b = crate::ir::ModelBuilder::new("chain");
        let fam = b.family("x");
        let s = two_agents();
        let mut vars = Variables { n_agents, steps: 0, ..Variables::default() };
        let mut ctx = FormulationContext {
            scenario: &s, options: &FormulationOptions::default(), builder: &mut b, vars: &mut vars, grown_obstacles: &[],
        };
        let _ = fam;
        chain::ChainConnectivity.add_to(&mut ctx).unwrap();
        let model = b.build().unwrap();
        // Candidate assignments: a random bijection transmitters → receivers, and random bits.
        let keys: Vec<(usize, usize)> = vars.link.keys().copied().collect();
        let receivers: Vec<usize> = perm.iter().copied().filter(|&r| r >= 1 && r < n_agents).collect();
        let from_perm: Vec<f64> = keys.iter().map(|&(i, j)| if receivers.get(i) == Some(&j) { 1.0 } else { 0.0 }).collect();
        let from_bits: Vec<f64> = keys.iter().enumerate().map(|(t, _)| if bits[t % bits.len()] { 1.0 } else { 0.0 }).collect();
        for assign in [from_perm, from_bits] {
            let mut x = vec![0.0; model.num_vars()];
            for (t, k) in keys.iter().enumerate() { x[vars.link[k][0].0] = assign[t]; }
            let act = model.row_activities(&x);
            let ok = model.rows().iter().zip(&act).all(|(r, a)| *a >= r.lower - 1e-9 && *a <= r.upper + 1e-9);
            if ok {
                let active: Vec<(usize, usize)> = keys.iter().zip(&assign).filter(|(_, v)| **v > 0.5).map(|(k, _)| *k).collect();
                prop_assert!(has_path(n_agents, &active), "degree rows hold but no path: {active:?}");
            }
        }
    }
}

//! Unit tests of the scenario module: defaults, units, derived quantities, error fields.

use std::f64::consts::PI;

use proptest::prelude::*;

use super::*;

const TINY: &str = r#"[region]
min = [0.0, 0.0]
max = [3.0, 2.0]
[base]
position = [0.3, 1.0]
[[relays]]
position = [0.9, 1.0]
[leader]
position = [1.5, 1.0]
[[obstacles]]
box = [1.0, 1.6, 1.3, 2.0]
[[targets]]
box = [2.2, 0.8, 2.6, 1.2]
"#;

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * (1.0 + a.abs().max(b.abs()))
}

fn parse(text: &str) -> Result<Scenario, ScenarioError> {
    Scenario::from_toml_str(text, "test.toml")
}

/// `TINY` with `[params]` entries added.
fn with_params(lines: &str) -> String {
    format!("[params]\n{lines}\n{TINY}")
}

#[test]
fn defaults_are_the_papers_values() {
    let s = parse(TINY).expect("tiny scenario");
    let p = s.params;
    assert_eq!(p, Params::default());
    assert_eq!(p.sampling_period, 4.0);
    assert_eq!(p.max_horizon, 8);
    assert_eq!(p.orientations, 12);
    assert_eq!(p.cone_sides, 6);
    assert!(close(p.cone_aperture, PI / 3.0));
    assert_eq!(p.cone_range, 2.8);
    assert_eq!((p.speed_min, p.speed_max), (0.0, 0.22));
    assert_eq!((p.accel_min, p.accel_max), (-0.1, 0.1));
    assert!(close(p.heading_step_min, -PI / 3.0));
    assert!(close(p.heading_step_max, PI / 3.0));
    assert_eq!(p.rotation_delay, 1.0);
    assert_eq!(p.safety_margin, 0.08);
    assert_eq!(p.robot_size, 0.178);
    assert_eq!(p.gamma_accel, 0.1);
    assert_eq!(p.gamma_heading, 0.1);
    // Other defaults: base turns, headings 0, name from the origin.
    assert!(s.base_rotates);
    assert!(s.agents.iter().all(|a| a.heading_index == 0));
    assert_eq!(s.name, "test");
    // The paper file spells every default out: same values.
    assert_eq!(Scenario::paper_4x3().params, Params::default());
}

#[test]
fn degrees_become_radians() {
    let s = parse(&with_params(
        "cone_aperture_deg = 90.0\nheading_step_deg = [-45.0, 30.0]\norientations = 8",
    ))
    .expect("valid");
    assert!(close(s.params.cone_aperture, PI / 2.0));
    assert!(close(s.params.heading_step_min, -PI / 4.0));
    assert!(close(s.params.heading_step_max, PI / 6.0));
    assert!(close(s.heading_angle(2), PI / 2.0));
    assert!(close(s.heading_angle(7), 7.0 * PI / 4.0));

    // Headings normalise into 0..360 and map to the grid index.
    assert_eq!(validate::heading_index(-30.0, 12), Some(11));
    assert_eq!(validate::heading_index(390.0, 12), Some(1));
    assert_eq!(validate::heading_index(90.0, 12), Some(3));
    let s = parse(&TINY.replace(
        "[leader]\nposition = [1.5, 1.0]",
        "[leader]\nposition = [1.5, 1.0]\nheading_deg = -90.0",
    ))
    .expect("leader heading is free");
    assert_eq!(s.agents[2].heading_index, 9);
    assert!(close(s.agent_heading(2), 1.5 * PI));
}

#[test]
fn derived_quantities_of_the_paper() {
    let s = Scenario::paper_4x3();
    assert!(close(s.shrink_distance(), 0.22));
    assert!(close(s.body_side(), 0.338));
    assert!(close(s.max_step_displacement(), 0.88));
    assert_eq!(s.time_of_step(7), 28.0);
    let free = s.free_region();
    assert!(close(free.min.x, 0.169) && close(free.min.y, 0.169));
    assert!(close(free.max.x, 3.831) && close(free.max.y, 2.831));
    assert_eq!(s.n_agents(), 4);
    assert_eq!(s.base_index(), 0);
    assert_eq!(s.leader_index(), 3);
    assert_eq!(s.relay_indices(), 1..3);
    let roles: Vec<Role> = s.agents.iter().map(|a| a.role).collect();
    assert_eq!(roles, [Role::Base, Role::Relay, Role::Relay, Role::Leader]);
    let labels: Vec<String> = (0..4).map(|i| s.agent_label(i)).collect();
    assert_eq!(labels, ["base", "relays[0]", "relays[1]", "leader"]);
    assert_eq!(s.agents[2].position, Vec2::new(1.5, 2.2));
    let cone = s.light_cone();
    assert!(close(cone.aperture, PI / 3.0));
    assert_eq!((cone.range, cone.sides), (2.8, 6));

    let grown = s.grown_obstacles();
    assert_eq!(grown.len(), 2);
    let (lo, hi) = grown[0].bounding_box();
    assert!((lo - Vec2::new(1.231, -0.169)).norm() < 1e-12);
    assert!((hi - Vec2::new(1.869, 1.469)).norm() < 1e-12);
    assert!(close(s.padded_body().area(), 0.338 * 0.338));
    assert_eq!(s.obstacles[1].vertices()[0], Vec2::new(2.6, 1.7));
    assert!(s.targets[1].contains(Vec2::new(3.5, 2.5), 0.0));
}

#[test]
fn no_relay_chain() {
    let text = TINY.replace("[[relays]]\nposition = [0.9, 1.0]\n", "");
    let s = parse(&text).expect("base + leader");
    assert_eq!(s.n_agents(), 2);
    assert_eq!(s.relay_indices(), 1..1);
    assert!(s.relay_indices().is_empty());
    assert_eq!(s.leader_index(), 1);
    assert_eq!(s.agent_label(1), "leader");
}

#[test]
fn region_helpers() {
    let r = Region {
        min: Vec2::new(0.0, 0.0),
        max: Vec2::new(4.0, 3.0),
    };
    assert_eq!((r.width(), r.height()), (4.0, 3.0));
    assert!(r.contains(Vec2::new(4.0, 0.0), 0.0));
    assert!(!r.contains(Vec2::new(4.1, 0.0), 0.0));
    assert!(r.is_proper());
    assert!(!r.shrunk(2.0).is_proper());
    assert!(r.to_polygon().is_some());
    assert!(r.shrunk(1.5).to_polygon().is_none());
}

/// Every error names its field (and, when it has one, the line) in its Display.
#[test]
fn each_error_names_its_field() {
    let cases: Vec<(String, &str, Option<usize>)> = vec![
        (
            with_params("sampling_period = -1.0"),
            "params.sampling_period",
            Some(2),
        ),
        (
            with_params("max_horizon = 0"),
            "params.max_horizon",
            Some(2),
        ),
        (
            with_params("orientations = 0"),
            "params.orientations",
            Some(2),
        ),
        (with_params("cone_sides = 1"), "params.cone_sides", Some(2)),
        (
            with_params("cone_aperture_deg = 180.0"),
            "params.cone_aperture_deg",
            Some(2),
        ),
        (
            with_params("cone_range = 0.0"),
            "params.cone_range",
            Some(2),
        ),
        (
            with_params("speed = [0.0, -1.0]"),
            "params.speed[1]",
            Some(2),
        ),
        (
            with_params("speed = [0.1, nan]"),
            "params.speed[1]",
            Some(2),
        ),
        (
            with_params("accel = [-0.1, -0.05]"),
            "params.accel[1]",
            Some(2),
        ),
        (
            with_params("heading_step_deg = [-60.0, 270.0]"),
            "params.heading_step_deg[1]",
            Some(2),
        ),
        (
            with_params("heading_step_deg = [-60.0, -10.0]"),
            "params.heading_step_deg[1]",
            Some(2),
        ),
        (
            with_params("rotation_delay = -0.5"),
            "params.rotation_delay",
            Some(2),
        ),
        (
            with_params("rotation_delay = 13.0"),
            "params.rotation_delay",
            Some(2),
        ),
        (
            with_params("safety_margin = -0.5"),
            "params.safety_margin",
            Some(2),
        ),
        (
            with_params("robot_size = -0.5"),
            "params.robot_size",
            Some(2),
        ),
        (
            with_params("gamma_accel = -1.0"),
            "params.gamma_accel",
            Some(2),
        ),
        (
            with_params("gamma_heading = -1.0"),
            "params.gamma_heading",
            Some(2),
        ),
        (
            with_params("max_horizon = \"8\""),
            "params.max_horizon",
            Some(2),
        ),
        (with_params("speeed = [0.0, 0.2]"), "params.speeed", Some(2)),
        (
            TINY.replace("max = [3.0, 2.0]", "max = [3.0, -1.0]"),
            "region",
            Some(3),
        ),
        (
            TINY.replace("min = [0.0, 0.0]", "min = [inf, 0.0]"),
            "region.min[0]",
            Some(2),
        ),
        (
            TINY.replace("max = [3.0, 2.0]\n", ""),
            "region.max",
            Some(1),
        ),
        (
            TINY.replace("[base]\nposition = [0.3, 1.0]\n", ""),
            "base",
            None,
        ),
        (
            TINY.replace(
                "position = [0.3, 1.0]",
                "position = [0.3, 1.0]\nheading_deg = 10.0",
            ),
            "base.heading_deg",
            Some(6),
        ),
        (
            TINY.replace("position = [0.9, 1.0]", "position = [0.9, 0.1]"),
            "relays[0].position",
            Some(7),
        ),
        (
            TINY.replace("position = [0.9, 1.0]", "position = [0.5, 1.0]"),
            "relays[0].position",
            Some(7),
        ),
        (
            TINY.replace("position = [1.5, 1.0]", "position = [1.5, 1.6]"),
            "relays[0] -> leader",
            Some(9),
        ),
        (
            TINY.replace("box = [1.0, 1.6, 1.3, 2.0]", "box = [1.0, 1.6, 1.3]"),
            "obstacles[0].box",
            Some(11),
        ),
        (
            TINY.replace("box = [1.0, 1.6, 1.3, 2.0]", "box = [1.0, 2.0, 1.3, 1.6]"),
            "obstacles[0].box",
            Some(11),
        ),
        (
            TINY.replace(
                "box = [2.2, 0.8, 2.6, 1.2]",
                "vertices = [[2.2, 0.8], [2.2, 1.2], [2.6, 1.2]]",
            ),
            "targets[0].vertices",
            Some(13),
        ),
        (
            TINY.replace("box = [2.2, 0.8, 2.6, 1.2]", "box = [2.2, 1.9, 2.6, 3.0]"),
            "targets[0]",
            Some(13),
        ),
        (
            TINY.replace("[[targets]]\nbox = [2.2, 0.8, 2.6, 1.2]\n", ""),
            "targets",
            None,
        ),
        (format!("name = 3\n{TINY}"), "name", Some(1)),
        (format!("leaders = 3\n{TINY}"), "leaders", Some(1)),
    ];
    let mut failures = Vec::new();
    for (text, field, line) in &cases {
        match parse(text) {
            Ok(_) => failures.push(format!("{field}: accepted")),
            Err(e) => {
                let shown = e.to_string();
                if e.field() != Some(*field) {
                    failures.push(format!("{field}: field() = {:?} ({shown})", e.field()));
                }
                if !shown.contains(&format!("`{field}`")) && !shown.contains(field) {
                    failures.push(format!("{field}: Display lacks the field: {shown}"));
                }
                if e.line() != *line {
                    failures.push(format!(
                        "{field}: line {:?}, expected {line:?} ({shown})",
                        e.line()
                    ));
                }
                if let Some(l) = line {
                    if !shown.starts_with(&format!("test.toml:{l}:")) {
                        failures.push(format!("{field}: Display lacks the line: {shown}"));
                    }
                }
                // Deterministic: the same input gives the same message.
                if parse(text).map_err(|e| e.to_string()).err() != Some(shown.clone()) {
                    failures.push(format!("{field}: not deterministic"));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn unknown_key_lists_the_expected_ones() {
    let err = parse(&TINY.replace("[[relays]]", "[[realys]]")).unwrap_err();
    let shown = err.to_string();
    assert!(shown.contains("unknown field `realys`"), "{shown}");
    assert!(
        shown.contains("`relays`") && shown.contains("`leader`"),
        "{shown}"
    );
    assert_eq!(err.line(), Some(6));
    assert!(
        matches!(
            err,
            ScenarioError::Parse {
                column: Some(3),
                ..
            }
        ),
        "{err:?}"
    );
}

#[test]
fn validation_without_source_has_no_lines() {
    let file = ScenarioFile::from_toml_str(&with_params("max_horizon = 0"), "x").expect("shape ok");
    let err = Scenario::from_scenario_file(&file, None, "built").unwrap_err();
    assert_eq!(err.line(), None);
    assert_eq!(err.to_string(), "built: invalid `params.max_horizon`: must be >= 1 (a mission needs at least one step), got 0");
    let with_lines =
        Scenario::from_scenario_file(&file, Some(&with_params("max_horizon = 0")), "x")
            .unwrap_err();
    assert_eq!(with_lines.line(), Some(2));
}

#[test]
fn file_round_trip() {
    let paper = Scenario::paper_4x3();
    let text = paper.to_toml_string().expect("serialises");
    let back = parse(&text).expect("re-parses");
    assert_eq!(back.name, paper.name);
    assert_eq!(back.agents, paper.agents);
    assert_eq!(back.obstacles, paper.obstacles);
    assert_eq!(back.targets, paper.targets);
    assert_eq!(back.region, paper.region);
    assert_eq!(back.base_rotates, paper.base_rotates);
    assert!(close(back.params.cone_aperture, paper.params.cone_aperture));
    assert!(close(
        back.params.heading_step_max,
        paper.params.heading_step_max
    ));
    assert_eq!(back.params.max_horizon, paper.params.max_horizon);
}

#[test]
fn scenario_serialises_to_json() {
    let json = serde_json::to_value(Scenario::paper_4x3()).expect("json");
    assert_eq!(json["name"], "paper-4x3");
    assert_eq!(json["agents"][0]["role"], "base");
    assert_eq!(json["agents"][3]["position"][0], 2.1);
    assert_eq!(json["region"]["max"][1], 3.0);
    assert_eq!(json["obstacles"][0]["vertices"][0][0], 1.4);
    assert_eq!(json["params"]["max_horizon"], 8);
}

#[test]
fn raw_file_keeps_spans_and_defaults() {
    let file = ScenarioFile::from_toml_str(PAPER_4X3_TOML, "paper").expect("parses");
    let params = file.params.as_ref().expect("params").get_ref();
    assert_eq!(params.max_horizon.as_ref().map(|v| *v.get_ref()), Some(8));
    assert_eq!(file.relays.len(), 2);
    let empty = ScenarioFile::from_toml_str("", "empty").expect("an empty file has the shape");
    assert_eq!(empty, ScenarioFile::default());
    let err = Scenario::from_scenario_file(&empty, Some(""), "empty").unwrap_err();
    assert_eq!(err.field(), Some("region"));
}

#[test]
fn formulation_table_is_parsed_validated_and_kept() {
    use crate::formulation::{ChainMode, FormulationOptions, HeadingEncoding, LosEncoding};
    // No table: no options; the helper gives the defaults.
    let s = parse(TINY).unwrap();
    assert_eq!(s.formulation, None);
    assert_eq!(s.formulation_options(), FormulationOptions::default());
    // A table: given entries, defaults for the rest; both spellings of `sampled`.
    for los in ["\"sampled:4\"", "{ sampled = { points = 4 } }"] {
        let text = format!("{TINY}[formulation]\nlos = {los}\nchain = \"fixed\"\n");
        let s = parse(&text).unwrap_or_else(|e| panic!("{los}: {e}"));
        let o = s.formulation.expect("the table is kept");
        assert_eq!(o.los, LosEncoding::Sampled { points: 4 });
        assert_eq!(o.chain, ChainMode::Fixed);
        assert_eq!(o.heading, HeadingEncoding::Wrap);
        // ... and written back by to_toml_string.
        let back = parse(&s.to_toml_string().unwrap()).unwrap();
        assert_eq!(back.formulation, Some(o));
    }
    let s = parse(&format!("{TINY}[formulation]\n")).unwrap();
    assert_eq!(s.formulation, Some(FormulationOptions::default()));
    // Errors name the field and the line.
    let line = TINY.lines().count() + 2;
    let cases = [
        (
            "chain = \"loose\"",
            "formulation.chain",
            "unknown chain mode 'loose' (expected free or fixed)",
        ),
        (
            "los = \"rays\"",
            "formulation.los",
            "(expected separating_lines, faces or sampled:N)",
        ),
        (
            "los = \"sampled:0\"",
            "formulation.los",
            "sampled needs at least 1 point",
        ),
        (
            "los = { sampled = { points = 0 } }",
            "formulation.los.sampled.points",
            "must be at least 1",
        ),
        ("lso = \"faces\"", "formulation.lso", "unknown field `lso`"),
    ];
    for (entry, field, message) in cases {
        let text = format!("{TINY}[formulation]\n{entry}\n");
        let err = parse(&text).unwrap_err();
        assert_eq!(err.field(), Some(field), "{entry}: {err}");
        assert_eq!(err.line(), Some(line), "{entry}: {err}");
        assert!(err.to_string().contains(message), "{entry}: {err}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Replacing any number of the paper file by an arbitrary token never panics.
    #[test]
    fn arbitrary_numbers_never_panic(which in 0usize..80, token in prop_oneof![
        Just("nan".to_string()),
        Just("-inf".to_string()),
        Just("\"x\"".to_string()),
        Just("[]".to_string()),
        (-1e3f64..1e3).prop_map(|x| format!("{x:?}")),
        (-5i64..20).prop_map(|x| x.to_string()),
    ]) {
        let mut count = 0;
        let mut out = String::new();
        let mut rest = PAPER_4X3_TOML;
        while let Some(pos) = rest.find(|c: char| c.is_ascii_digit()) {
            let end = rest[pos..]
                .find(|c: char| !(c.is_ascii_digit() || c == '.'))
                .map_or(rest.len(), |e| pos + e);
            out.push_str(&rest[..pos]);
            if count == which { out.push_str(&token) } else { out.push_str(&rest[pos..end]) }
            count += 1;
            rest = &rest[end..];
        }
        out.push_str(rest);
        let _ = parse(&out).map(|s| s.n_agents());
    }

    /// Arbitrary text never panics either.
    #[test]
    fn arbitrary_text_never_panics(text in "[\\[\\]a-z_=0-9., \\n\"#-]{0,200}") {
        let _ = parse(&text);
    }
}

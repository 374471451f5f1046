//! The oversized-model guard: every file of `scenarios/` and a mission of the generator's largest
//! size pass the default limit comfortably, the estimate is close to the built model, and a huge
//! scenario is refused before its model is built with its size and the limit.

use std::path::{Path, PathBuf};

use rccs_model::formulation::{
    formulate, FamilySet, FormulationError, FormulationOptions, ModelSize, ModelSizeLimit,
};
use rccs_model::scenario::Scenario;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn load(path: &Path) -> Scenario {
    Scenario::from_file(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Every scenario file of `scenarios/` (not `expected.toml`, not `invalid/`).
fn scenario_files() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(repo().join("scenarios"))
        .expect("scenarios/")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .filter(|p| p.file_name().is_some_and(|n| n != "expected.toml"))
        .collect();
    files.sort();
    assert!(files.len() >= 5, "{files:?}");
    files
}

/// The estimate is within 1 % of the built model and never more than 0.5 % above it.
fn assert_close(name: &str, estimate: ModelSize, built: ModelSize) {
    for (what, e, b) in [
        ("rows", estimate.rows, built.rows),
        ("variables", estimate.variables, built.variables),
        ("nonzeros", estimate.nonzeros, built.nonzeros),
    ] {
        let rel = (e as f64 - b as f64) / b as f64;
        assert!(
            (-0.01..=0.005).contains(&rel),
            "{name}: estimated {e} {what}, built {b} ({:+.3} %)",
            100.0 * rel
        );
    }
}

#[test]
fn every_scenario_passes_the_default_limit_by_far_and_is_estimated_closely() {
    let families = FamilySet::builtin();
    let limit = ModelSizeLimit::default();
    for path in scenario_files() {
        let s = load(&path);
        let options = FormulationOptions::default();
        let estimate = families.estimate_size(&s, &options).expect("estimate");
        let f = families
            .formulate_within(&s, &options, &limit)
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let built = ModelSize::of(&f.statistics());
        assert_close(&s.name, estimate, built);
        // 100 times below the limit: the default leaves room for much larger missions.
        let hundredfold = ModelSize {
            rows: built.rows * 100,
            variables: built.variables * 100,
            nonzeros: built.nonzeros * 100,
        };
        assert!(
            limit.exceeded(&hundredfold).is_empty(),
            "{}: {built}",
            path.display()
        );
    }
}

#[test]
fn the_largest_generated_mission_passes_with_room_to_spare() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/mission_6r_5t_8o.toml");
    let s = load(&path);
    assert_eq!(
        (s.relay_indices().len(), s.targets.len(), s.obstacles.len()),
        (6, 5, 8)
    );
    assert_eq!(s.params.max_horizon, 24);
    let options = FormulationOptions::default();
    let estimate = FamilySet::builtin()
        .estimate_size(&s, &options)
        .expect("estimate");
    let quadruple = ModelSize {
        rows: estimate.rows * 4,
        variables: estimate.variables * 4,
        nonzeros: estimate.nonzeros * 4,
    };
    assert!(
        ModelSizeLimit::default().exceeded(&quadruple).is_empty(),
        "{estimate}"
    );
    // The estimate against the built model, at a horizon a debug test can afford.
    let mut shorter = s.clone();
    shorter.params.max_horizon = 6;
    let built = ModelSize::of(
        &formulate(&shorter, &options)
            .expect("formulates")
            .statistics(),
    );
    let estimate = FamilySet::builtin()
        .estimate_size(&shorter, &options)
        .expect("estimate");
    assert_close("mission at N̄ = 6", estimate, built);
}

#[test]
fn a_huge_scenario_is_refused_before_it_is_built_with_its_size_and_the_limit() {
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/huge_500_steps_10_relays.toml");
    let s = load(&path);
    assert_eq!((s.params.max_horizon, s.relay_indices().len()), (500, 10));
    let limit = ModelSizeLimit::default();
    let err = FamilySet::builtin()
        .formulate_within(&s, &FormulationOptions::default(), &limit)
        .expect_err("refused");
    let FormulationError::TooLarge {
        estimate,
        limit: l,
        ref message,
    } = err
    else {
        panic!("{err:?}");
    };
    assert_eq!(l, limit);
    // Tens of millions of rows would have been built.
    assert!(estimate.rows > 10_000_000, "{estimate}");
    let text = err.to_string();
    assert_eq!(&text, message);
    for fragment in [
        format!("about {} rows", estimate.rows),
        format!("{} rows (limit 2000000)", estimate.rows),
        format!("{} nonzeros (limit 20000000)", estimate.nonzeros),
        "params.max_horizon = 500".to_string(),
        "10 relays".to_string(),
        "--model-limit".to_string(),
    ] {
        assert!(text.contains(&fragment), "{fragment:?} not in {text}");
    }
}

#[test]
fn a_one_step_model_over_the_limit_is_refused_as_a_lower_bound() {
    let s = Scenario::paper_4x3();
    let tiny = ModelSizeLimit {
        rows: 10,
        variables: 1_000_000,
        nonzeros: 1_000_000,
    };
    let err = FamilySet::builtin()
        .formulate_within(&s, &FormulationOptions::default(), &tiny)
        .expect_err("refused");
    let text = err.to_string();
    assert!(text.contains("at least"), "{text}");
    assert!(text.contains("rows (limit 10)"), "{text}");
    assert!(
        !text.contains("variables (limit"),
        "only the rows are over: {text}"
    );
    // Without a limit the same scenario formulates.
    assert!(FamilySet::builtin()
        .formulate_within(&s, &FormulationOptions::default(), &ModelSizeLimit::NONE)
        .is_ok());
}

/// A scenario with `relays` relays in a row along a corridor, N̄ = `steps`, one target.
fn relays_in_a_row(relays: usize, steps: usize) -> Scenario {
    let mut t = format!(
        "name = \"row-{relays}\"\n[region]\nmin = [0.0, 0.0]\nmax = [{:.1}, 3.0]\n\
         [params]\nmax_horizon = {steps}\n[base]\nposition = [0.3, 1.5]\nheading_deg = 0.0\n",
        0.6 + 0.5 * (relays + 1) as f64
    );
    for i in 0..=relays {
        let table = if i < relays { "[[relays]]" } else { "[leader]" };
        t.push_str(&format!(
            "{table}\nposition = [{:.1}, 1.5]\nheading_deg = 0.0\n",
            0.3 + 0.5 * (i + 1) as f64
        ));
    }
    t.push_str("[[targets]]\nbox = [1.0, 2.4, 1.4, 2.8]\n");
    Scenario::from_toml_str(&t, "row.toml").unwrap_or_else(|e| panic!("{e}\n{t}"))
}

#[test]
fn the_one_step_size_of_many_relays_is_predicted_from_few() {
    let options = FormulationOptions::default();
    let families = FamilySet::builtin();
    let few = relays_in_a_row(12, 1);
    assert_eq!(families.predicted_size(&few, &options), Ok(None));
    let s = relays_in_a_row(20, 1);
    let predicted = families
        .predicted_size(&s, &options)
        .expect("sub-scenarios build")
        .expect("predicted above 12 relays");
    let built = ModelSize::of(&formulate(&s, &options).expect("formulates").statistics());
    // Rows and nonzeros come from the pairs of agents; a few variables do not.
    for (what, p, b, tolerance) in [
        ("rows", predicted.rows, built.rows, 0.05),
        ("nonzeros", predicted.nonzeros, built.nonzeros, 0.05),
        ("variables", predicted.variables, built.variables, 0.25),
    ] {
        let rel = (p as f64 - b as f64) / b as f64;
        assert!(rel.abs() < tolerance, "{what}: predicted {p}, built {b}");
    }
}

/// 300 relays: the model (one step alone has about 13 million rows) is refused from the
/// prediction, without building any large model.
#[test]
fn hundreds_of_relays_are_refused_before_a_large_model_is_built() {
    let s = relays_in_a_row(300, 8);
    let err = FamilySet::builtin()
        .formulate_within(
            &s,
            &FormulationOptions::default(),
            &ModelSizeLimit::default(),
        )
        .expect_err("refused");
    let text = err.to_string();
    assert!(
        text.contains("predicted from its first relays and obstacles"),
        "{text}"
    );
    assert!(text.contains("300 relays"), "{text}");
    let FormulationError::TooLarge { estimate, .. } = err else {
        panic!("{err:?}")
    };
    assert!(estimate.rows > 5_000_000, "{estimate}");
}

/// The paper mission with `n` more small obstacles in a grid beside its area.
fn paper_with_obstacles(n: usize) -> Scenario {
    let mut s = Scenario::paper_4x3();
    s.region.max.x = 4.0 + 2.0 * (n / 5 + 1) as f64;
    for i in 0..n {
        let (x, y) = (4.5 + 2.0 * (i / 5) as f64, 0.3 + 0.6 * (i % 5) as f64);
        s.obstacles.push(
            rccs_model::geometry::ConvexPolygon::from_box(x, y, x + 0.2, y + 0.2).expect("box"),
        );
    }
    s
}

#[test]
fn the_size_with_many_obstacles_is_predicted_from_few() {
    let options = FormulationOptions::default();
    let families = FamilySet::builtin();
    assert_eq!(
        families.predicted_size(&paper_with_obstacles(38), &options),
        Ok(None),
        "40 obstacles"
    );
    let s = paper_with_obstacles(58);
    let predicted = families
        .predicted_size(&s, &options)
        .expect("sub-scenarios build")
        .expect("predicted above 40 obstacles");
    let estimate = families.estimate_size(&s, &options).expect("estimate");
    for (what, p, e) in [
        ("rows", predicted.rows, estimate.rows),
        ("nonzeros", predicted.nonzeros, estimate.nonzeros),
        ("variables", predicted.variables, estimate.variables),
    ] {
        let rel = (p as f64 - e as f64) / e as f64;
        assert!(rel.abs() < 0.05, "{what}: predicted {p}, estimated {e}");
    }
}

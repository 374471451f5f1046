//! Unit tests of the generator: determinism, the estimates in the file, and the errors that name
//! their argument.

use super::*;

fn spec(relays: usize, targets: usize, obstacles: usize, region: &str, seed: u64) -> GenerateSpec {
    GenerateSpec {
        relays,
        targets,
        obstacles,
        region: region.parse().expect("region"),
        seed,
        max_horizon: None,
    }
}

#[test]
fn same_seed_same_file_other_seed_other_file() {
    let a = spec(2, 3, 3, "6x4", 11);
    let g1 = generate(&a).expect("generates");
    let g2 = generate(&a).expect("generates");
    assert_eq!(g1.toml, g2.toml);
    assert_eq!(g1.scenario, g2.scenario);
    let g3 = generate(&GenerateSpec { seed: 12, ..a }).expect("generates");
    assert_ne!(g1.toml, g3.toml);
}

#[test]
fn the_file_says_how_it_was_made() {
    let s = GenerateSpec {
        max_horizon: Some(14),
        ..spec(1, 2, 2, "5x3.5", 3)
    };
    let g = generate(&s).expect("generates");
    assert!(g.toml.contains(
        "#   rccs generate --relays 1 --targets 2 --obstacles 2 --region 5x3.5 --seed 3 --max-horizon 14"
    ));
    assert_eq!(g.scenario.name, "gen-r1-t2-o2-5x3.5-n14-s3");
    assert_eq!(g.scenario.params.max_horizon, 14);
    assert_eq!(g.max_horizon, 14);
    // The tour estimate fits the horizon with the generator's slack, and bounds hold.
    assert!(default_horizon(g.tour.steps) <= 14, "{:?}", g.tour);
    assert!(g.tour.lower_bound_m <= g.tour.length_m + 1e-9);
    assert!(g.tour.lower_bound_steps <= g.tour.steps);
    let mut order = g.tour.order.clone();
    order.sort_unstable();
    assert_eq!(order, vec![0, 1]);
}

#[test]
fn the_chosen_horizon_follows_the_tour() {
    let g = generate(&spec(0, 1, 0, "4x3", 5)).expect("generates");
    assert_eq!(g.max_horizon, default_horizon(g.tour.steps));
    assert_eq!(g.scenario.params.max_horizon, g.max_horizon);
    assert!(g.toml.contains(&format!(
        "# N̄ = {}: ceil(1.5 × {}) + 2",
        g.max_horizon, g.tour.steps
    )));
    assert_eq!(default_horizon(0), 2);
    assert_eq!(default_horizon(3), 7);
}

fn invalid(s: &GenerateSpec) -> (Parameter, String) {
    match generate(s) {
        Err(GenerateError::Invalid { parameter, message }) => (parameter, message),
        other => panic!("{s:?}: expected an invalid-argument error, got {other:?}"),
    }
}

#[test]
fn bad_requests_name_their_argument() {
    let (p, m) = invalid(&spec(0, 0, 0, "4x3", 1));
    assert_eq!(p, Parameter::Targets);
    assert!(m.contains("at least 1 target"), "{m}");
    let (p, m) = invalid(&spec(2, 1, 0, "0.3x0.3", 1));
    assert_eq!(p, Parameter::Region);
    assert!(m.contains("too small for the robots"), "{m}");
    let (p, m) = invalid(&spec(6, 1, 0, "1.5x1", 1));
    assert_eq!(p, Parameter::Region);
    assert!(
        m.contains("too small for the robots") && m.contains("--relays"),
        "{m}"
    );
    let (p, _) = invalid(&spec(31, 1, 0, "40x40", 1));
    assert_eq!(p, Parameter::Relays);
    let (p, _) = invalid(&spec(0, 31, 0, "40x40", 1));
    assert_eq!(p, Parameter::Targets);
    let (p, _) = invalid(&spec(0, 1, 61, "40x40", 1));
    assert_eq!(p, Parameter::Obstacles);
    let (p, m) = invalid(&spec(0, 1, 0, "51x4", 1));
    assert_eq!(p, Parameter::Region);
    assert!(m.contains("at most 50"), "{m}");
    let (p, _) = invalid(&GenerateSpec {
        max_horizon: Some(0),
        ..spec(0, 1, 0, "4x3", 1)
    });
    assert_eq!(p, Parameter::MaxHorizon);
    // Five targets cannot be visited in 3 steps (the budget leaves the leader no room).
    let (p, m) = invalid(&GenerateSpec {
        max_horizon: Some(3),
        ..spec(1, 5, 0, "4x3", 1)
    });
    assert_eq!(p, Parameter::MaxHorizon);
    assert!(m.contains("--max-horizon"), "{m}");
    // Forty obstacles do not fit a 3 × 2 m room.
    let (p, m) = invalid(&spec(0, 1, 40, "3x2", 1));
    assert_eq!(p, Parameter::Obstacles);
    assert!(m.contains("--obstacles"), "{m}");
}

#[test]
fn region_sizes_parse_and_print() {
    let r: RegionSize = " 6.5 x 4 ".parse().unwrap();
    assert_eq!((r.width, r.height), (6.5, 4.0));
    assert_eq!(r.to_string(), "6.5x4");
    for bad in ["", "6", "6x", "x4", "ax4", "6x-1", "6xinf", "6x0"] {
        assert!(bad.parse::<RegionSize>().is_err(), "{bad}");
    }
    let json = serde_json::to_string(&r).unwrap();
    assert_eq!(json, "\"6.5x4\"");
    assert_eq!(serde_json::from_str::<RegionSize>(&json).unwrap(), r);
}

//! Property test of the scenario generator: every generated mission validates (the file is
//! parsed and validated again here, independently of the generator's own check), its initial
//! chain passes the formulation's k = 0 checks, and the same spec gives the same bytes.
//!
//! Generation only, no solving: each case builds the file, parses it and formulates it cut to
//! N̄ = 1 (the initial checks do not look beyond k = 0).

use proptest::prelude::*;
use rccs_model::formulation::formulate;
use rccs_model::scenario::generate::{checked_options, generate, GenerateError, GenerateSpec};
use rccs_model::scenario::Scenario;
use std::sync::atomic::{AtomicUsize, Ordering};

/// How many cases generated a scenario (the others were refused with a named argument).
static GENERATED: AtomicUsize = AtomicUsize::new(0);

/// A region that holds the chain: the longer side grows with the relays.
fn region_for(relays: usize, extra_w: f64, extra_h: f64) -> String {
    let w = 3.0 + 0.5 * relays as f64 + extra_w;
    let h = 2.5 + 0.25 * relays as f64 + extra_h;
    format!("{w:.1}x{h:.1}")
}

fn spec_strategy() -> impl Strategy<Value = GenerateSpec> {
    (
        0usize..=6,
        1usize..=5,
        0usize..=8,
        0.0f64..3.0,
        0.0f64..2.0,
        any::<u64>(),
        prop::option::of(8usize..=24),
    )
        .prop_map(
            |(relays, targets, obstacles, ew, eh, seed, max_horizon)| GenerateSpec {
                relays,
                targets,
                obstacles,
                region: region_for(relays, ew, eh).parse().expect("a valid region"),
                seed,
                max_horizon,
            },
        )
}

/// The 1000 cases, then: most of them must have generated a scenario (a generator that refused
/// everything would pass the property vacuously).
#[test]
fn generated_scenarios_validate() {
    generated_scenarios_validate_cases();
    let n = GENERATED.load(Ordering::Relaxed);
    assert!(n >= 800, "only {n} of 1000 specs generated a scenario");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1000, ..ProptestConfig::default() })]

    /// A spec either generates a scenario that validates, passes the initial checks and is
    /// reproduced byte for byte, or is refused with an error naming its argument; never an
    /// internal error.
    fn generated_scenarios_validate_cases(spec in spec_strategy()) {
        match generate(&spec) {
            Ok(g) => {
                let again = Scenario::from_toml_str(&g.toml, "generated.toml");
                prop_assert!(again.is_ok(), "{spec:?}: {:?}", again.err());
                let s = again.expect("checked above");
                prop_assert_eq!(&s, &g.scenario);
                prop_assert_eq!(s.n_agents(), spec.relays + 2);
                prop_assert_eq!(s.targets.len(), spec.targets);
                prop_assert_eq!(s.obstacles.len(), spec.obstacles);
                if let Some(n) = spec.max_horizon {
                    prop_assert_eq!(s.params.max_horizon, n);
                }
                // The generator formulated these itself; one in eight cases checks it again here,
                // and that the spec reproduces the file byte for byte (kept cheap: no solving).
                if spec.seed % 8 == 0 {
                    let mut short = s.clone();
                    short.params.max_horizon = 1;
                    for o in checked_options() {
                        let f = formulate(&short, &o);
                        prop_assert!(f.is_ok(), "{spec:?} ({o}): {:?}", f.err());
                    }
                    let twice = generate(&spec);
                    prop_assert!(
                        twice.as_ref().is_ok_and(|t| t.toml == g.toml),
                        "{spec:?}: not reproduced"
                    );
                }
                GENERATED.fetch_add(1, Ordering::Relaxed);
            }
            Err(e @ GenerateError::Internal(_)) => {
                prop_assert!(false, "{spec:?}: {e}");
            }
            Err(e) => {
                // A refusal must name an argument and say what to change.
                prop_assert!(e.parameter().is_some());
                prop_assert!(e.to_string().contains("--"), "{spec:?}: {e}");
            }
        }
    }
}

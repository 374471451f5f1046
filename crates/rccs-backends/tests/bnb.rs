//! Tests of the in-house branch-and-bound: the generic backend tests, MIPLIB, determinism, limits and
//! a proptest against a brute-force enumeration oracle.
#![cfg(feature = "bnb")]

mod common;

use proptest::prelude::*;
use rccs_backends::bnb::{BnbBackend, BnbSettings, Branching};
use rccs_backends::{Backend, SolveOptions, SolveStatus};
use rccs_ir::{MilpModel, ModelBuilder, Sense, VarId, VarKind};
use std::time::Duration;

backend_tests! {
    make: BnbBackend::default(),
    name: "bnb",
    progress: true,
    skip: [],
}

fn two_threads() -> BnbBackend {
    BnbBackend::new(BnbSettings {
        threads: Some(2),
        ..BnbSettings::default()
    })
}

/// Solves one MIPLIB instance with the given backend and limit and checks it against the table.
fn miplib_with(backend: &BnbBackend, file: &str, limit: Duration) -> rccs_backends::SolveReport {
    let model = common::load(file);
    let options = SolveOptions {
        time_limit: Some(limit),
        ..SolveOptions::default()
    };
    let report = backend.solve(&model, &options, &mut ()).expect("solve");
    eprintln!(
        "bnb {file}: {} obj {:?} bound {:?} gap {:?} nodes {:?} in {:.3} s",
        report.status, report.objective, report.bound, report.gap, report.nodes, report.time_s
    );
    common::check_report(&model, &report);
    report
}

fn assert_optimal(report: &rccs_backends::SolveReport, expected: f64) {
    assert_eq!(report.status, SolveStatus::Optimal, "{report:?}");
    let got = report.objective.expect("objective");
    assert!(
        (got - expected).abs() <= 1e-6 * expected.abs().max(1.0),
        "objective {got}, expected {expected}"
    );
}

#[test]
fn miplib_two_threads_and_most_fractional() {
    let two = two_threads();
    for (file, obj) in [("small_mip.mps", 3.2368421), ("flugpl.mps", 1201500.0)] {
        assert_optimal(&miplib_with(&two, file, Duration::from_secs(60)), obj);
    }
    let mf = BnbBackend::new(BnbSettings {
        branching: Branching::MostFractional,
        ..BnbSettings::default()
    });
    assert_optimal(
        &miplib_with(&mf, "small_mip.mps", Duration::from_secs(60)),
        3.2368421,
    );
    let r = miplib_with(&two, "infeasible-mip0.mps", Duration::from_secs(60));
    assert_eq!(r.status, SolveStatus::Infeasible);
}

/// Presolve, root probing, the cut loop and the restarts change the tree, not the answer:
/// switched off, egout and p01 reach the same optima with at least as many nodes, and the
/// infeasible instance stays infeasible.
#[test]
fn without_presolve_probing_and_cuts_the_same_answers() {
    let plain = BnbBackend::new(BnbSettings {
        presolve: false,
        probing: false,
        cut_rounds: 0,
        ..BnbSettings::default()
    });
    let with = BnbBackend::default();
    for (file, obj) in [("p01.mps", 263.0), ("egout.mps", 568.1007)] {
        let a = miplib_with(&plain, file, Duration::from_secs(120));
        let b = miplib_with(&with, file, Duration::from_secs(120));
        assert_optimal(&a, obj);
        assert_optimal(&b, obj);
        assert!(
            b.nodes <= a.nodes,
            "{file}: {:?} nodes with presolve, probing and cuts, {:?} without",
            b.nodes,
            a.nodes
        );
    }
    let r = miplib_with(&plain, "infeasible-mip0.mps", Duration::from_secs(60));
    assert_eq!(r.status, SolveStatus::Infeasible);
}

/// Each part on its own (presolve only, separation without probing, probing without
/// separation) gives the same optima on the MIPLIB fixtures.
#[test]
fn each_root_component_alone_keeps_the_optima() {
    let variants = [
        BnbSettings {
            probing: false,
            cut_rounds: 0,
            ..BnbSettings::default()
        },
        BnbSettings {
            presolve: false,
            probing: false,
            ..BnbSettings::default()
        },
        BnbSettings {
            presolve: false,
            separation: false,
            ..BnbSettings::default()
        },
    ];
    for settings in variants {
        let backend = BnbBackend::new(settings.clone());
        for (file, obj) in [
            ("flugpl.mps", 1201500.0),
            ("p01.mps", 263.0),
            ("gt2.mps", 21166.0),
        ] {
            let r = miplib_with(&backend, file, Duration::from_secs(120));
            assert_optimal(&r, obj);
        }
        let r = miplib_with(&backend, "infeasible-mip0.mps", Duration::from_secs(60));
        assert_eq!(r.status, SolveStatus::Infeasible, "{settings:?}");
    }
}

/// Deterministic mode: one worker and two give the same tree, optimum and point (flugpl: a tree of
/// about a thousand nodes with dives; rgn: restarts, a root RINS and tree dives).
#[test]
fn deterministic_mode_repeats_node_counts() {
    for file in ["flugpl.mps", "rgn.mps"] {
        let model = common::load(file);
        let options = SolveOptions::default();
        let mut runs = Vec::new();
        for threads in [1, 2, 2] {
            let backend = BnbBackend::new(BnbSettings {
                threads: Some(threads),
                ..BnbSettings::default()
            });
            let r = backend.solve(&model, &options, &mut ()).expect("solve");
            assert_eq!(r.status, SolveStatus::Optimal, "{file}");
            runs.push((r.nodes, r.objective, r.x));
        }
        assert_eq!(runs[0], runs[1], "{file}: 1 vs 2 threads");
        assert_eq!(runs[1], runs[2], "{file}: two runs with 2 threads");
    }
}

#[test]
fn asynchronous_mode_solves() {
    let backend = BnbBackend::new(BnbSettings {
        threads: Some(2),
        deterministic: false,
        ..BnbSettings::default()
    });
    assert_optimal(
        &miplib_with(&backend, "flugpl.mps", Duration::from_secs(60)),
        1201500.0,
    );
}

#[test]
fn one_second_limit_with_two_threads() {
    let model = common::market_split(5, 7);
    let options = SolveOptions {
        time_limit: Some(Duration::from_secs(1)),
        ..SolveOptions::default()
    };
    let r = two_threads()
        .solve(&model, &options, &mut ())
        .expect("solve");
    // A generous bound: the limit is honoured, not how promptly (that is machine-dependent).
    assert!(r.time_s < 30.0, "{} s for a 1 s limit", r.time_s);
    assert!(matches!(
        r.status,
        SolveStatus::Feasible | SolveStatus::NoSolution
    ));
    common::check_report(&model, &r);
}

#[test]
fn node_limit_gives_feasible() {
    let model = common::market_split(4, 3);
    let backend = BnbBackend::new(BnbSettings {
        node_limit: Some(5),
        ..BnbSettings::default()
    });
    let r = backend
        .solve(&model, &SolveOptions::default(), &mut ())
        .expect("solve");
    assert!(matches!(
        r.status,
        SolveStatus::Feasible | SolveStatus::NoSolution | SolveStatus::Optimal
    ));
    // The limit is exact: a deterministic batch is cut to what the limit leaves.
    assert!(r.nodes.expect("nodes") <= 5, "{:?} nodes", r.nodes);
    common::check_report(&model, &r);
}

#[test]
fn general_integers_without_finite_bounds() {
    // x, z integer with no upper (z: no bound at all); the LP optimum is fractional, so branching
    // gives them finite bounds that the root LP had no rows for (another bound pattern).
    let mut b = ModelBuilder::new("free_ints");
    let f = b.family("f");
    let x = b.add_var("x", 0.0, f64::INFINITY, VarKind::Integer, f);
    let z = b.add_var("z", f64::NEG_INFINITY, f64::INFINITY, VarKind::Integer, f);
    let y = b.add_var("y", 0.0, 10.0, VarKind::Continuous, f);
    b.add_row("r1", f, &[(x, 2.0), (z, 1.0)], 5.5, f64::INFINITY);
    b.add_row("r2", f, &[(z, 2.0), (y, -1.0)], f64::NEG_INFINITY, -1.5);
    b.add_row(
        "r3",
        f,
        &[(x, 1.0), (z, -1.0), (y, 1.0)],
        f64::NEG_INFINITY,
        9.0,
    );
    b.set_objective(Sense::Minimize, &[(x, 3.0), (z, 1.0), (y, 0.25)], 0.0);
    let model = b.build().expect("valid");
    for backend in [BnbBackend::default(), two_threads()] {
        let r = backend
            .solve(&model, &SolveOptions::default(), &mut ())
            .expect("solve");
        common::check_report(&model, &r);
        assert_eq!(r.status, SolveStatus::Optimal, "{r:?}");
        // Enumerate: z <= (y - 1.5) / 2 with y <= 10; x >= (5.5 - z) / 2.
        let mut best = f64::INFINITY;
        for xv in 0..20 {
            for zv in -20..5 {
                let (xf, zf) = (f64::from(xv), f64::from(zv));
                if 2.0 * xf + zf < 5.5 {
                    continue;
                }
                // y >= 2z + 1.5, y >= 0, y <= 10, y <= 9 - x + z; minimise 0.25 y.
                let lo = (2.0 * zf + 1.5).max(0.0);
                let hi = (9.0 - xf + zf).min(10.0);
                if lo <= hi {
                    best = best.min(3.0 * xf + zf + 0.25 * lo);
                }
            }
        }
        let got = r.objective.expect("objective");
        assert!(
            (got - best).abs() <= 1e-6 * best.abs().max(1.0),
            "{got} vs {best}"
        );
    }
}

// ---------------------------------------------------------------- brute-force oracle

/// A random small MILP: integer variables with small boxes, at most one continuous variable.
#[derive(Debug, Clone)]
struct Small {
    ints: Vec<(i64, i64)>,
    cont: Option<(f64, f64)>,
    rows: Vec<(Vec<i64>, f64, f64, f64)>, // (int coefficients, continuous coefficient, lo, up)
    obj: Vec<i64>,
    obj_cont: f64,
    maximize: bool,
}

impl Small {
    fn model(&self) -> MilpModel {
        let mut b = ModelBuilder::new("small");
        let f = b.family("f");
        let mut vars: Vec<VarId> = self
            .ints
            .iter()
            .enumerate()
            .map(|(j, &(l, u))| {
                let kind = if l == 0 && u == 1 {
                    VarKind::Binary
                } else {
                    VarKind::Integer
                };
                b.add_var(format!("x{j}"), l as f64, u as f64, kind, f)
            })
            .collect();
        if let Some((l, u)) = self.cont {
            vars.push(b.add_var("y", l, u, VarKind::Continuous, f));
        }
        for (i, (a, ay, lo, up)) in self.rows.iter().enumerate() {
            let mut coefs: Vec<(VarId, f64)> = a
                .iter()
                .enumerate()
                .map(|(j, &v)| (vars[j], v as f64))
                .collect();
            if self.cont.is_some() {
                coefs.push((vars[self.ints.len()], *ay));
            }
            b.add_row(format!("r{i}"), f, &coefs, *lo, *up);
        }
        let mut obj: Vec<(VarId, f64)> = self
            .obj
            .iter()
            .enumerate()
            .map(|(j, &c)| (vars[j], c as f64))
            .collect();
        if self.cont.is_some() {
            obj.push((vars[self.ints.len()], self.obj_cont));
        }
        let sense = if self.maximize {
            Sense::Maximize
        } else {
            Sense::Minimize
        };
        b.set_objective(sense, &obj, 0.5);
        b.build().expect("valid small model")
    }

    /// Optimal objective by enumeration (`None`: infeasible).
    fn oracle(&self) -> Option<f64> {
        let n = self.ints.len();
        let mut x: Vec<i64> = self.ints.iter().map(|b| b.0).collect();
        let sgn = if self.maximize { -1.0 } else { 1.0 };
        let mut best: Option<f64> = None;
        loop {
            // Feasible interval of y for this integer point.
            let (mut yl, mut yu) = self.cont.unwrap_or((0.0, 0.0));
            let mut ok = true;
            for (a, ay, lo, up) in &self.rows {
                let act: f64 = a.iter().zip(&x).map(|(c, v)| (c * v) as f64).sum();
                let ay = if self.cont.is_some() { *ay } else { 0.0 };
                if ay == 0.0 {
                    if act < lo - 1e-9 || act > up + 1e-9 {
                        ok = false;
                    }
                } else {
                    // lo <= act + ay*y <= up
                    let (p, q) = ((lo - act) / ay, (up - act) / ay);
                    let (l, u) = if ay > 0.0 { (p, q) } else { (q, p) };
                    yl = yl.max(l);
                    yu = yu.min(u);
                }
            }
            if ok && yl <= yu + 1e-9 {
                let base: f64 = 0.5
                    + self
                        .obj
                        .iter()
                        .zip(&x)
                        .map(|(c, v)| (c * v) as f64)
                        .sum::<f64>();
                let val = if self.cont.is_some() {
                    let c = sgn * self.obj_cont;
                    let y = if c > 0.0 { yl } else { yu.max(yl) };
                    sgn * base + c * y
                } else {
                    sgn * base
                };
                if best.is_none_or(|b| val < b) {
                    best = Some(val);
                }
            }
            // Next point.
            let mut k = 0;
            loop {
                if k == n {
                    return best.map(|b| sgn * b);
                }
                if x[k] < self.ints[k].1 {
                    x[k] += 1;
                    break;
                }
                x[k] = self.ints[k].0;
                k += 1;
            }
        }
    }
}

fn small_strategy() -> impl Strategy<Value = Small> {
    sized_strategy(8, 4)
}

/// Random small MILPs with 1..=`max_ints` integer variables and 1..=`max_rows` rows.
fn sized_strategy(max_ints: usize, max_rows: usize) -> impl Strategy<Value = Small> {
    (
        1usize..=max_ints,
        1usize..=max_rows,
        any::<bool>(),
        any::<bool>(),
    )
        .prop_flat_map(|(n, m, cont, max)| {
            let bounds = prop::collection::vec((-2i64..=1, 0i64..=2), n);
            let rows = prop::collection::vec(
                (
                    prop::collection::vec(-4i64..=4, n),
                    -3i64..=3,
                    -6i64..=6,
                    0i64..=6,
                    0u8..3,
                ),
                m,
            );
            let obj = prop::collection::vec(-5i64..=5, n);
            (bounds, rows, obj, -4i64..=4, Just(cont), Just(max)).prop_map(
                |(bounds, rows, obj, oc, cont, maximize)| {
                    let ints: Vec<(i64, i64)> = bounds
                        .into_iter()
                        .map(|(l, w)| if w == 1 && l == 0 { (0, 1) } else { (l, l + w) })
                        .collect();
                    let rows = rows
                        .into_iter()
                        .map(|(a, ay, lo, w, kind)| {
                            let lo = lo as f64;
                            let (l, u) = match kind {
                                0 => (f64::NEG_INFINITY, lo + w as f64),
                                1 => (lo, lo),
                                _ => (lo, lo + w as f64),
                            };
                            (a, ay as f64 / 2.0, l, u)
                        })
                        .collect();
                    Small {
                        ints,
                        cont: cont.then_some((-1.5, 2.5)),
                        rows,
                        obj,
                        obj_cont: oc as f64 / 3.0,
                        maximize,
                    }
                },
            )
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 30, .. ProptestConfig::default() })]

    #[test]
    fn matches_enumeration_oracle(small in small_strategy(), pick in 0u8..3) {
        let model = small.model();
        let backend = BnbBackend::new(BnbSettings {
            branching: if pick == 0 { Branching::MostFractional } else { Branching::Pseudocost },
            threads: Some(if pick == 2 { 2 } else { 1 }),
            ..BnbSettings::default()
        });
        let options = SolveOptions { time_limit: Some(Duration::from_secs(30)), ..SolveOptions::default() };
        let report = backend.solve(&model, &options, &mut ()).expect("solve");
        common::check_report(&model, &report);
        match small.oracle() {
            None => prop_assert_eq!(report.status, SolveStatus::Infeasible, "{:?}", report),
            Some(best) => {
                prop_assert_eq!(report.status, SolveStatus::Optimal, "{:?}", report);
                let got = report.objective.expect("objective");
                prop_assert!((got - best).abs() <= 1e-6 * best.abs().max(1.0), "got {} oracle {}", got, best);
            }
        }
    }
}

/// Random small MILPs with sparse rows (one to three entries, sometimes repeated scaled by 2 with
/// sides of their own), where presolve's reductions fire: singleton rows, doubleton equations,
/// parallel rows, forcing rows, fixed and dual-fixed columns.
fn sparse_strategy() -> impl Strategy<Value = Small> {
    (
        sized_strategy(7, 5),
        prop::collection::vec((0usize..7, 0usize..7, any::<bool>()), 5),
    )
        .prop_map(|(mut small, picks)| {
            let n = small.ints.len();
            let mut rows = Vec::new();
            for ((mut a, ay, lo, up), &(p, q, dup)) in small.rows.drain(..).zip(&picks) {
                // Keep at most two integer entries (and the continuous one).
                for (j, v) in a.iter_mut().enumerate() {
                    if j != p % n && j != q % n {
                        *v = 0;
                    }
                }
                if dup {
                    let a2: Vec<i64> = a.iter().map(|v| 2 * v).collect();
                    rows.push((a2, 2.0 * ay, 2.0 * lo - 1.0, 2.0 * up));
                }
                rows.push((a, ay, lo, up));
            }
            small.rows = rows;
            small
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 60, .. ProptestConfig::default() })]

    /// Presolve changes the model solved, not the answer: with and without it, the same status
    /// and optimum as the enumeration oracle, and a solution the checker accepts on the original
    /// model.
    #[test]
    fn presolve_keeps_the_optimum(small in sparse_strategy(), pick in 0u8..2) {
        let model = small.model();
        let options = SolveOptions { time_limit: Some(Duration::from_secs(30)), ..SolveOptions::default() };
        let oracle = small.oracle();
        for presolve in [true, false] {
            let backend = BnbBackend::new(BnbSettings {
                presolve,
                threads: Some(1 + usize::from(pick)),
                ..BnbSettings::default()
            });
            let report = backend.solve(&model, &options, &mut ()).expect("solve");
            common::check_report(&model, &report);
            match oracle {
                None => prop_assert_eq!(report.status, SolveStatus::Infeasible, "presolve {}: {:?}", presolve, report),
                Some(best) => {
                    prop_assert_eq!(report.status, SolveStatus::Optimal, "presolve {}: {:?}", presolve, report);
                    let got = report.objective.expect("objective");
                    prop_assert!((got - best).abs() <= 1e-6 * best.abs().max(1.0), "presolve {}: got {} oracle {}", presolve, got, best);
                }
            }
        }
    }
}

/// bnb (with presolve, probing and cuts, its defaults) against HiGHS on random bounded MILPs with
/// up to 12 integer variables (beyond what the enumeration oracle above can afford), dense rows and
/// sparse ones: same status, same optimal objective (1e-6 relative).
/// Needs both features: `cargo test -p rccs-backends --all-features --test bnb` (scripts/test.sh).
#[cfg(feature = "highs")]
mod against_highs {
    use super::*;
    use rccs_backends::highs_backend::HighsBackend;

    proptest! {
        #![proptest_config(ProptestConfig { cases: 40, .. ProptestConfig::default() })]

        #[test]
        fn bnb_and_highs_agree(dense in sized_strategy(12, 6), sparse in sparse_strategy(), pick in 0u8..4) {
            let model = if pick < 2 { dense.model() } else { sparse.model() };
            let pick = pick % 2;
            let options = SolveOptions { time_limit: Some(Duration::from_secs(30)), ..SolveOptions::default() };
            let bnb = BnbBackend::new(BnbSettings {
                branching: if pick == 0 { Branching::MostFractional } else { Branching::Pseudocost },
                ..BnbSettings::default()
            });
            let ours = bnb.solve(&model, &options, &mut ()).expect("bnb solve");
            let reference = HighsBackend.solve(&model, &options, &mut ()).expect("highs solve");
            common::check_report(&model, &ours);
            common::check_report(&model, &reference);
            prop_assert_eq!(ours.status, reference.status, "bnb {:?} vs highs {:?}", ours, reference);
            if ours.status == SolveStatus::Optimal {
                let (a, b) = (ours.objective.expect("objective"), reference.objective.expect("objective"));
                prop_assert!((a - b).abs() <= 1e-6 * b.abs().max(1.0), "bnb {} highs {}", a, b);
            }
        }
    }
}

/// bnb hands its incumbents over with the `Incumbent` events; each is feasible and has the
/// announced objective.
#[test]
fn incumbents_carry_their_solutions() {
    common::solutions_in_events(&BnbBackend::default(), "flugpl.mps");
}

/// netlib's STANDATA (an LP, copied from HiGHS's `check/instances`; optimum 1257.6995): clarabel's
/// point, clamped to the bounds, violates a row by 1.2e-6, above the checker's 1e-6; the completion
/// then tries the point with values within half the checker's tolerance of their bounds left as
/// they are, and solves again at tighter tolerances. Before both, bnb reported `no_solution`.
#[test]
fn lp_points_are_polished_until_the_checker_accepts_them() {
    let model = common::load_fixture("standata.mps");
    let report = common::solve_checked(&BnbBackend::default(), &model, &SolveOptions::default());
    assert_optimal(&report, 1257.6995);
}

/// HiGHS's test LP ex72a is infeasible; clarabel's Farkas ray has coefficients of about 1e-11 with
/// the wrong sign on columns without upper bound, so the exact re-check gives `-inf`. Without them
/// the ray proves that no point within a radius of at least 1e9 satisfies the rows, which bnb
/// accepts (see `LpWorker::farkas`); before, it reported `no_solution`.
#[test]
fn farkas_rays_with_tiny_wrong_signs_prove_infeasibility() {
    let model = common::load_fixture("ex72a.mps");
    let report = common::solve_checked(&BnbBackend::default(), &model, &SolveOptions::default());
    assert_eq!(report.status, SolveStatus::Infeasible, "{report:?}");
}

/// A random MILP of five columns (one free, one binary, three continuous with one-sided bounds)
/// and six rows, three of them ranged, of the kind `scripts/random-milps.py` writes; HiGHS proves
/// it infeasible. Node propagation raised two bounds geometrically, pass after pass, to about
/// 1e308, and every node LP with those bound rows failed in clarabel (NumericalError at its first
/// iteration): bnb reported `no_solution`. Bounds derived beyond `1e9` in magnitude are no longer
/// applied (`bnb::domain`).
#[test]
fn bounds_propagated_without_end_leave_the_lps_solvable() {
    let model = common::load_fixture("propagation_runaway.mps");
    let report = common::solve_checked(&BnbBackend::default(), &model, &SolveOptions::default());
    assert_eq!(report.status, SolveStatus::Infeasible, "{report:?}");
}

/// `python3 scripts/random-milps.py DIR --seeds 920..921`: seven columns (two free), ten rows;
/// HiGHS proves it infeasible. clarabel reports every node LP primal infeasible, but its rays
/// carry coefficients on the free columns too large for the exact re-check over the box, so no
/// node was ever proven infeasible: bnb branched for the whole limit (23486 nodes in 5 s) and
/// reported `no_solution`. An unverified certificate is now solved again at the precise
/// tolerances, whose ray passes the check.
#[test]
fn an_unverified_farkas_ray_is_solved_again_precisely() {
    let model = common::load_fixture("farkas_retry.mps");
    let options = SolveOptions {
        time_limit: Some(Duration::from_secs(30)),
        ..SolveOptions::default()
    };
    let report = common::solve_checked(&BnbBackend::default(), &model, &options);
    assert_eq!(report.status, SolveStatus::Infeasible, "{report:?}");
}

/// An LP of five columns (three free) and six rows, three ranged, that HiGHS proves infeasible.
/// clarabel's ray keeps coefficients on the free columns too large for the exact re-check, at its
/// default tolerances and at the precise ones, so bnb reported `no_solution`. The ray's
/// multipliers are now changed by the least amount that zeroes those coefficients (a projection)
/// and the result checked again exactly: it proves infeasibility.
#[test]
fn a_farkas_ray_projected_off_the_free_columns_proves_infeasibility() {
    let model = common::load_fixture("farkas_projection.mps");
    let report = common::solve_checked(&BnbBackend::default(), &model, &SolveOptions::default());
    assert_eq!(report.status, SolveStatus::Infeasible, "{report:?}");
}

/// `python3 scripts/random-milps.py DIR --seeds 1496..1497`: min x1 subject to
/// x0 − 1.5 x1 − 2 x2 = −1 with x0 ≥ 2, x1 ∈ [−5, 2] and the integer x2 ≥ 3, both bounded on one
/// side only; HiGHS proves −5 at once. The equation's multiplier must be exactly 0 for a finite
/// Lagrangian bound (x0 and x2 push it both ways), clarabel's is ±1e-10, and the padded fallback
/// never met the 1e-6 gap: bnb branched until the limit (`feasible`, 19484 nodes in 5 s). The dual
/// projected off those columns now bounds the node (within the Farkas check's radius), and the
/// root proves the optimum.
#[test]
fn a_dual_projected_off_one_sided_columns_bounds_the_node() {
    let model = common::load_fixture("one_sided_dual.mps");
    let options = SolveOptions {
        time_limit: Some(Duration::from_secs(30)),
        ..SolveOptions::default()
    };
    let report = common::solve_checked(&BnbBackend::default(), &model, &options);
    assert_optimal(&report, -5.0);
}

/// A receding window of a generated mission (`rccs generate --relays 1 --targets 2 --obstacles 3
/// --seed 1`, `--strategy receding --receding-window 3 --receding-commit 1`, the fourth window,
/// exported as free MPS). Its row `x + 0.22000000000005282·b ≤ 0.2718202296123191` with `x` at
/// least `0.0518202296123191` holds at `b = 1` only within 5e-14, and HiGHS's optimum 5.037615621
/// (every row within 5.3e-14, checked outside this project with highspy) has `b = 1`. bnb proved
/// 5.063726 "optimal": a c-MIR of that row whose only coefficient was the rounding noise
/// `f_b − f₀ = 1.06e-13`, scaled to 1 by the cut's normalisation, read `b ≤ 0`. Without its root
/// cuts bnb proved 5.037615591 then as well.
#[test]
fn a_row_held_within_rounding_is_not_cut_off_by_a_mir() {
    let model = common::load_fixture("window_mir_noise.mps");
    let options = SolveOptions {
        time_limit: Some(Duration::from_secs(120)),
        ..SolveOptions::default()
    };
    let report = BnbBackend::default()
        .solve(&model, &options, &mut ())
        .expect("solve");
    common::check_report(&model, &report);
    assert_optimal(&report, 5.037615621);
}

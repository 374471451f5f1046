//! Backend-generic test bodies and the `backend_tests!` macro that instantiates them for one backend.
//!
//! Shape borrowed from good_lp's `tests/shadow_price.rs`: each backend's test file (`tests/highs.rs`,
//! `tests/cbc.rs`, `tests/microlp.rs`, `tests/bnb.rs`) calls `backend_tests!` with a constructor
//! expression, its registry name, whether it hands incumbents over during the solve, and a skip list
//! (test name → measured reason). A skipped test is generated with `#[ignore = "<reason>"]`: it shows
//! as ignored, with its reason, in every test run, and `cargo test -- --ignored` runs it. No test
//! returns early and passes.
//!
//! What a backend declares about itself is checked against the backend registry
//! (`capabilities_match_the_registry`), so a skip list cannot hide a capability the backend claims.

#![allow(dead_code)]

use rccs_backends::{
    relative_gap, Backend, BackendKind, MipStart, SolveEvent, SolveObserver, SolveOptions,
    SolveReport, SolveStatus,
};
use rccs_ir::check::{check_solution, Tolerances};
use rccs_ir::mps::read_mps_file;
use rccs_ir::{MilpModel, ModelBuilder, Sense, VarId, VarKind};
use std::path::PathBuf;
use std::str::FromStr;
use std::time::{Duration, Instant};

/// The repository's MIPLIB fixtures (`tests/data/miplib`).
pub const MIPLIB_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/data/miplib");

/// Expected outcome of one instance.
#[derive(Debug, Clone, Copy)]
pub enum Expected {
    /// Optimal with this objective (relative tolerance 1e-6).
    Optimal(f64),
    /// Infeasible.
    Infeasible,
}

/// The table of `tests/data/miplib/README.md` — the specification every backend is held to.
pub const MIPLIB: &[(&str, Expected)] = &[
    ("flugpl.mps", Expected::Optimal(1201500.0)),
    ("egout.mps", Expected::Optimal(568.1007)),
    ("gt2.mps", Expected::Optimal(21166.0)),
    ("rgn.mps", Expected::Optimal(82.2)),
    ("p01.mps", Expected::Optimal(263.0)),
    ("small_mip.mps", Expected::Optimal(3.2368421)),
    ("infeasible-mip0.mps", Expected::Infeasible),
];

/// Time limit of every MIPLIB solve (an instance a backend cannot finish in it goes on its skip list).
pub const INSTANCE_LIMIT: Duration = Duration::from_secs(60);

/// Every name on a skip list must be a test the macro generates.
pub fn check_skip_names(skip: &[(&str, &str)], tests: &[&str]) {
    for (name, reason) in skip {
        assert!(
            tests.contains(name),
            "skip list names unknown test {name} ({reason})"
        );
        assert!(!reason.trim().is_empty(), "skip of {name} needs a reason");
    }
}

/// Test models copied from HiGHS's `check/instances` (netlib LPs that exposed backend faults).
pub const FIXTURE_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data");

/// Reads one MIPLIB instance through the IR's MPS reader.
pub fn load(file: &str) -> MilpModel {
    read_from(MIPLIB_DIR, file)
}

/// Reads one file of [`FIXTURE_DIR`] through the IR's MPS reader.
pub fn load_fixture(file: &str) -> MilpModel {
    read_from(FIXTURE_DIR, file)
}

fn read_from(dir: &str, file: &str) -> MilpModel {
    let path = PathBuf::from(dir).join(file);
    read_mps_file(&path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
}

fn expected(file: &str) -> Expected {
    MIPLIB
        .iter()
        .find(|(f, _)| *f == file)
        .map(|&(_, e)| e)
        .unwrap_or_else(|| panic!("{file} is not in the README table"))
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1.0)
}

/// Solves `model` with `backend` (no observer), panicking on a backend error, and checks the
/// report's invariants ([`check_report`]).
pub fn solve_checked(
    backend: &dyn Backend,
    model: &MilpModel,
    options: &SolveOptions,
) -> SolveReport {
    let report = backend
        .solve(model, options, &mut ())
        .unwrap_or_else(|e| panic!("{}: {e}", model.name()));
    check_report(model, &report);
    report
}

/// Checks the invariants every report must satisfy, whatever the status.
pub fn check_report(model: &MilpModel, report: &SolveReport) {
    assert_eq!(
        report.x.is_some(),
        report.status.has_solution(),
        "x must come exactly with optimal/feasible: {:?}",
        report.status
    );
    if let Some(x) = &report.x {
        assert_eq!(x.len(), model.num_vars());
        let tol = Tolerances::default();
        let check = check_solution(model, x, &tol);
        assert!(
            check.is_feasible(&tol),
            "solution violates the model: {check}"
        );
        let obj = report
            .objective
            .expect("a solution comes with its objective");
        assert!(
            close(obj, model.objective_value(x), 1e-9),
            "reported objective {obj} differs from c·x = {}",
            model.objective_value(x)
        );
    }
    if let (Some(obj), Some(bound)) = (report.objective, report.bound) {
        let slack = 1e-6 * obj.abs().max(1.0);
        match model.objective().sense {
            Sense::Minimize => assert!(bound <= obj + slack, "bound {bound} above objective {obj}"),
            Sense::Maximize => assert!(bound >= obj - slack, "bound {bound} below objective {obj}"),
        }
        let gap = report.gap.expect("objective and bound give a gap");
        assert_eq!(Some(gap), relative_gap(Some(obj), Some(bound)));
        if obj != 0.0 {
            let by_hand = (obj - bound).abs() / obj.abs();
            assert!(
                (gap - by_hand).abs() <= 1e-12 * by_hand.max(1.0),
                "gap {gap} vs {by_hand}"
            );
        }
    } else {
        assert_eq!(report.gap, None, "no gap without objective and bound");
    }
    check_trace(report);
}

/// The trace starts at 0, is ordered in time and ends at the report's time.
pub fn check_trace(report: &SolveReport) {
    let trace = &report.trace;
    assert!(trace.len() >= 2, "trace has a start and an end point");
    assert_eq!(trace[0].time_s, 0.0);
    for w in trace.windows(2) {
        assert!(
            w[0].time_s <= w[1].time_s,
            "trace not time-ordered: {trace:?}"
        );
    }
    let last = trace[trace.len() - 1];
    assert!((last.time_s - report.time_s).abs() < 1e-9);
    assert_eq!(last.incumbent, report.objective);
}

/// Solves one MIPLIB instance and checks status, objective, solution, bound, gap and trace.
pub fn miplib(backend: &dyn Backend, file: &str) {
    let model = load(file);
    let options = SolveOptions {
        time_limit: Some(INSTANCE_LIMIT),
        ..SolveOptions::default()
    };
    let report = backend
        .solve(&model, &options, &mut ())
        .unwrap_or_else(|e| panic!("{} on {file}: {e}", backend.name()));
    eprintln!(
        "{} {file}: {} obj {:?} bound {:?} nodes {:?} in {:.3} s",
        backend.name(),
        report.status,
        report.objective,
        report.bound,
        report.nodes,
        report.time_s
    );
    match expected(file) {
        Expected::Optimal(obj) => {
            assert_eq!(report.status, SolveStatus::Optimal, "{file}: {report:?}");
            let got = report.objective.expect("optimal has an objective");
            assert!(
                (got - obj).abs() <= 1e-6 * obj.abs(),
                "{file}: objective {got}, expected {obj}"
            );
        }
        Expected::Infeasible => {
            assert_eq!(report.status, SolveStatus::Infeasible, "{file}");
            assert!(report.objective.is_none() && report.bound.is_none());
        }
    }
    check_report(&model, &report);
}

/// SplitMix64, so synthetic models are the same on every machine.
pub struct Rng(u64);

impl Rng {
    /// A generator from `seed`.
    pub fn new(seed: u64) -> Self {
        Rng(seed)
    }
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in `0..n`.
    pub fn below(&mut self, n: u64) -> u64 {
        self.next_u64() % n
    }
}

/// A market-split instance (Cornuéjols–Dawande): `m` rows `Σ_j a_ij x_j + s⁺_i − s⁻_i = ⌊Σ_j a_ij / 2⌋`
/// with `a_ij ∈ 0..100`, `n = 10(m − 1)` binaries, minimising the total slack. `x = 0` is feasible, so
/// solvers find incumbents at once, but closing the gap takes branch-and-bound far beyond a second.
pub fn market_split(m: usize, seed: u64) -> MilpModel {
    let n = 10 * (m - 1);
    let mut rng = Rng::new(seed);
    let mut b = ModelBuilder::new(format!("market_split_{m}_{seed}"));
    let f = b.family("market_split");
    let x: Vec<VarId> = (0..n)
        .map(|j| b.add_var(format!("x{j}"), 0.0, 1.0, VarKind::Binary, f))
        .collect();
    let mut objective = Vec::new();
    for i in 0..m {
        let a: Vec<f64> = (0..n).map(|_| rng.below(100) as f64).collect();
        let d = (a.iter().sum::<f64>() / 2.0).floor();
        let sp = b.add_var(format!("sp{i}"), 0.0, f64::INFINITY, VarKind::Continuous, f);
        let sm = b.add_var(format!("sm{i}"), 0.0, f64::INFINITY, VarKind::Continuous, f);
        let mut row: Vec<(VarId, f64)> = x.iter().copied().zip(a).collect();
        row.push((sp, 1.0));
        row.push((sm, -1.0));
        b.add_row(format!("split{i}"), f, &row, d, d);
        objective.push((sp, 1.0));
        objective.push((sm, 1.0));
    }
    b.set_objective(Sense::Minimize, &objective, 0.0);
    b.build().expect("market split model is valid")
}

/// A small maximisation knapsack with known optimum 10 (x = 2, y = 1).
pub fn small_knapsack(name: &str) -> MilpModel {
    let mut b = ModelBuilder::new(name);
    let f = b.family("example");
    let x = b.add_var("x", 0.0, 3.0, VarKind::Integer, f);
    let y = b.add_var("y", 0.0, 3.0, VarKind::Integer, f);
    b.add_row("cap", f, &[(x, 2.0), (y, 3.0)], f64::NEG_INFINITY, 7.0);
    b.set_objective(Sense::Maximize, &[(x, 3.0), (y, 4.0)], 0.0);
    b.build().expect("knapsack is valid")
}

/// A time limit of 1 s on a model that needs far longer ends the solve at the limit: the status says
/// so (feasible or no solution, never optimal), and the solve returns within a generous bound (30 s,
/// for a loaded machine; a backend that ignored its limit would run on for minutes).
pub fn time_limit(backend: &dyn Backend) {
    let model = market_split(5, 7);
    let options = SolveOptions {
        time_limit: Some(Duration::from_secs(1)),
        ..SolveOptions::default()
    };
    let t0 = Instant::now();
    let report = backend.solve(&model, &options, &mut ()).expect("solve");
    let wall = t0.elapsed();
    eprintln!(
        "{} market_split(5): {} obj {:?} bound {:?} returned after {:.3} s (report {:.3} s)",
        backend.name(),
        report.status,
        report.objective,
        report.bound,
        wall.as_secs_f64(),
        report.time_s
    );
    assert!(
        matches!(
            report.status,
            SolveStatus::Feasible | SolveStatus::NoSolution
        ),
        "status {} (the model should not be solvable within 1 s)",
        report.status
    );
    assert!(
        wall < GENEROUS,
        "returned after {wall:?}: the 1 s limit did not hold"
    );
    check_report(&model, &report);
}

/// The generous bound of the limit tests: far above any limit they set, far below the time a
/// backend that ignores the limit (or a stop request) would run on their models.
pub const GENEROUS: Duration = Duration::from_secs(30);

/// What [`Recorder`] saw.
#[derive(Debug, Clone, PartialEq)]
pub enum Seen {
    /// `Started`.
    Started(String),
    /// `Incumbent` at time with objective.
    Incumbent(f64, f64),
    /// `Bound` at time with bound.
    Bound(f64, f64),
    /// `Tick` at time.
    Tick(f64),
    /// `Finished` with the report's status.
    Finished(SolveStatus),
}

/// An observer that records every event; optionally asks to stop after `stop_after` polls.
#[derive(Debug, Default)]
pub struct Recorder {
    /// Events in order.
    pub events: Vec<Seen>,
    /// Ask to stop once this many polls have happened.
    pub stop_after: Option<usize>,
    /// Polls so far.
    pub polls: usize,
    /// The solutions handed over with `Incumbent` events: (objective, x).
    pub solutions: Vec<(f64, Vec<f64>)>,
}

impl SolveObserver for Recorder {
    fn observe(&mut self, event: &SolveEvent<'_>) {
        if let SolveEvent::Incumbent {
            objective,
            x: Some(x),
            ..
        } = *event
        {
            self.solutions.push((objective, x.to_vec()));
        }
        self.events.push(match *event {
            SolveEvent::Started { backend } => Seen::Started(backend.to_string()),
            SolveEvent::Incumbent {
                time_s, objective, ..
            } => Seen::Incumbent(time_s, objective),
            SolveEvent::Bound { time_s, bound } => Seen::Bound(time_s, bound),
            SolveEvent::Tick { time_s, .. } => Seen::Tick(time_s),
            SolveEvent::Finished { report } => Seen::Finished(report.status),
        });
    }
    fn stop_requested(&mut self) -> bool {
        self.polls += 1;
        self.stop_after.is_some_and(|n| self.polls > n)
    }
}

fn event_time(e: &Seen) -> Option<f64> {
    match *e {
        Seen::Incumbent(t, _) | Seen::Bound(t, _) | Seen::Tick(t) => Some(t),
        _ => None,
    }
}

/// Every solution handed over with an `Incumbent` event is feasible for `model` (the IR's checker at
/// its default tolerances) and has the objective the event announced (relative 1e-6).
pub fn check_handed_over_solutions(model: &MilpModel, rec: &Recorder) {
    let tol = Tolerances::default();
    for (objective, x) in &rec.solutions {
        assert_eq!(x.len(), model.num_vars(), "handed-over solution length");
        let check = check_solution(model, x, &tol);
        assert!(
            check.is_feasible(&tol),
            "handed-over solution infeasible: {check:?}"
        );
        let value = model.objective_value(x);
        assert!(
            (value - objective).abs() <= 1e-6 * objective.abs().max(1.0),
            "event objective {objective}, solution's {value}"
        );
    }
}

/// HiGHS (improving-solution callback) and bnb hand their incumbents over while solving: on
/// `file`, at least one `Incumbent` event carries its solution, and every one checks out.
pub fn solutions_in_events(backend: &dyn Backend, file: &str) {
    let model = load(file);
    let mut rec = Recorder::default();
    let options = SolveOptions {
        time_limit: Some(INSTANCE_LIMIT),
        ..SolveOptions::default()
    };
    let report = backend.solve(&model, &options, &mut rec).expect("solve");
    assert!(report.objective.is_some(), "{:?}", report.status);
    assert!(
        !rec.solutions.is_empty(),
        "{}: no incumbent event carried its solution on {file}",
        backend.name()
    );
    check_handed_over_solutions(&model, &rec);
}

/// The observer sees `Started`, at least one `Incumbent` and `Finished`, in time order.
pub fn observer_events(backend: &dyn Backend) {
    let model = load("p01.mps");
    let mut rec = Recorder::default();
    let options = SolveOptions {
        time_limit: Some(INSTANCE_LIMIT),
        tick_interval: Duration::from_millis(1),
        ..SolveOptions::default()
    };
    let report = backend.solve(&model, &options, &mut rec).expect("solve");
    assert_eq!(report.status, SolveStatus::Optimal);
    let ev = &rec.events;
    assert_eq!(ev.first(), Some(&Seen::Started(backend.name().to_string())));
    assert_eq!(ev.last(), Some(&Seen::Finished(SolveStatus::Optimal)));
    assert_eq!(
        ev.iter()
            .filter(|e| matches!(e, Seen::Started(_) | Seen::Finished(_)))
            .count(),
        2
    );
    let incumbents: Vec<f64> = ev
        .iter()
        .filter_map(|e| match *e {
            Seen::Incumbent(_, o) => Some(o),
            _ => None,
        })
        .collect();
    assert!(!incumbents.is_empty(), "no incumbent event: {ev:?}");
    for w in incumbents.windows(2) {
        assert!(
            w[1] < w[0],
            "incumbents must improve (minimisation): {incumbents:?}"
        );
    }
    assert_eq!(incumbents.last().copied(), report.objective);
    check_handed_over_solutions(&model, &rec);
    let times: Vec<f64> = ev.iter().filter_map(event_time).collect();
    for w in times.windows(2) {
        assert!(w[0] <= w[1], "events not time-ordered: {ev:?}");
    }
    check_report(&model, &report);
}

/// An observer's stop request ends the solve early: `feasible` or `no_solution`, and long before the
/// solve's own time limit (60 s; the generous bound is [`GENEROUS`]) would have ended it.
pub fn observer_stop(backend: &dyn Backend) {
    let model = market_split(5, 11);
    let mut rec = Recorder {
        stop_after: Some(3),
        ..Recorder::default()
    };
    let options = SolveOptions {
        time_limit: Some(Duration::from_secs(60)),
        ..SolveOptions::default()
    };
    let t0 = Instant::now();
    let report = backend.solve(&model, &options, &mut rec).expect("solve");
    let wall = t0.elapsed();
    eprintln!("{} stopped by the observer after {wall:?}", backend.name());
    assert!(matches!(
        report.status,
        SolveStatus::Feasible | SolveStatus::NoSolution
    ));
    assert!(
        wall < GENEROUS,
        "ran for {wall:?} of its 60 s limit: the stop request was ignored"
    );
    check_report(&model, &report);
}

/// What the backend says about itself is its registry entry's data: `honours_stop_requests` and
/// `zero_objective_speeds_feasibility` are the registry's capabilities, `progress` (the macro's) is
/// `live_incumbents`, and `observer_can_stop` is on the skip list exactly when the backend cannot stop.
pub fn capabilities_match_the_registry(
    backend: &dyn Backend,
    name: &str,
    progress: bool,
    skip: &[(&str, &str)],
) {
    let info = rccs_backends::registry::find(name).expect("the backend is registered");
    let caps = info.capabilities;
    assert!(info.is_compiled(), "{name} is compiled in");
    assert_eq!(
        backend.honours_stop_requests(),
        caps.stops_on_request,
        "{name}"
    );
    assert_eq!(
        backend.zero_objective_speeds_feasibility(),
        caps.zero_objective_speeds_feasibility,
        "{name}"
    );
    assert_eq!(
        progress, caps.live_incumbents,
        "{name}: progress vs live_incumbents"
    );
    let skips_stop = skip.iter().any(|(test, _)| *test == "observer_can_stop");
    assert_eq!(
        caps.stops_on_request, !skips_stop,
        "{name}: the skip list of observer_can_stop disagrees with its stop capability"
    );
}

/// The incumbent events match the declared capability: a backend with live incumbents hands over
/// at least one solution with its `Incumbent` events (each feasible, with the announced objective);
/// one without never attaches a solution to an event.
pub fn incumbent_solutions(backend: &dyn Backend, live: bool) {
    if live {
        solutions_in_events(backend, "flugpl.mps");
        return;
    }
    let model = load("flugpl.mps");
    let mut rec = Recorder::default();
    let report = backend
        .solve(&model, &SolveOptions::default(), &mut rec)
        .expect("solve");
    assert_eq!(report.status, SolveStatus::Optimal);
    assert!(
        rec.solutions.is_empty(),
        "{} claims no live incumbents but handed {} solutions over",
        backend.name(),
        rec.solutions.len()
    );
}

/// Re-solving with the optimum as a MIP start gives the same optimum, and (when the backend reports
/// progress during the solve) the start is its first incumbent.
///
/// With progress, egout: without a start HiGHS's first incumbent there is 666.6 (optimum 568.1), so a
/// first incumbent at the optimum shows the start was used. Without progress only the final optimum
/// can be compared, and gt2 is used (microlp is far slower on egout).
pub fn mip_start(backend: &dyn Backend, progress: bool) {
    let model = load(if progress { "egout.mps" } else { "gt2.mps" });
    let options = SolveOptions {
        time_limit: Some(INSTANCE_LIMIT),
        ..SolveOptions::default()
    };
    let first = backend
        .solve(&model, &options, &mut ())
        .expect("first solve");
    assert_eq!(first.status, SolveStatus::Optimal);
    let x = first.x.clone().expect("optimal has x");
    let with_start = SolveOptions {
        mip_start: Some(MipStart::Full(x)),
        ..options.clone()
    };
    let mut rec = Recorder::default();
    let second = backend
        .solve(&model, &with_start, &mut rec)
        .expect("solve with start");
    eprintln!(
        "{}: time to first {:?} without start, {:?} with start (totals {:.3} s, {:.3} s); \
         with start: status {:?}, objective {:?}, bound {:?}, nodes {:?}",
        backend.name(),
        first.time_to_first_s,
        second.time_to_first_s,
        first.time_s,
        second.time_s,
        second.status,
        second.objective,
        second.bound,
        second.nodes
    );
    assert_eq!(second.status, SolveStatus::Optimal);
    assert!(close(
        second.objective.expect("objective"),
        first.objective.expect("objective"),
        1e-9
    ));
    check_report(&model, &second);
    if progress {
        // The first incumbent is the start itself: already optimal.
        let first_incumbent = rec.events.iter().find_map(|e| match *e {
            Seen::Incumbent(_, o) => Some(o),
            _ => None,
        });
        assert!(close(
            first_incumbent.expect("incumbent event"),
            first.objective.expect("objective"),
            1e-9
        ));
    }
}

/// A partial start (the integer variables only) is completed by the backend.
pub fn partial_mip_start(backend: &dyn Backend) {
    let model = load("flugpl.mps");
    let first = backend
        .solve(&model, &SolveOptions::default(), &mut ())
        .expect("solve");
    let x = first.x.expect("optimal has x");
    let partial: Vec<(VarId, f64)> = model
        .vars()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.kind.is_integral())
        .map(|(j, _)| (VarId(j), x[j]))
        .collect();
    let options = SolveOptions {
        mip_start: Some(MipStart::Partial(partial)),
        ..SolveOptions::default()
    };
    let report = backend
        .solve(&model, &options, &mut ())
        .expect("solve with start");
    assert_eq!(report.status, SolveStatus::Optimal);
    assert!(close(report.objective.expect("objective"), 1201500.0, 1e-6));
    check_report(&model, &report);
}

/// A maximisation MIP: objective 10 and, when reported, a bound at or above it.
pub fn maximisation(backend: &dyn Backend) {
    let model = small_knapsack("knap");
    let report = backend
        .solve(&model, &SolveOptions::default(), &mut ())
        .expect("solve");
    assert_eq!(report.status, SolveStatus::Optimal);
    assert!(close(report.objective.expect("objective"), 10.0, 1e-9));
    check_report(&model, &report);
}

/// An objective cutoff never makes a solve wrong. Minimising 3x + 4y with 2x + 3y ≥ 7 (optimum
/// 10 at x = 2, y = 1): a cutoff above the optimum leaves it optimal with the same objective; a cutoff
/// below it gives either `infeasible` (no solution better than the cutoff: the backend prunes with
/// it) or the optimum (the backend ignores the hint). `prunes`: the backend must prune with it.
pub fn objective_cutoff(backend: &dyn Backend, prunes: bool) {
    let mut b = ModelBuilder::new("cutoff");
    let f = b.family("example");
    let x = b.add_var("x", 0.0, 3.0, VarKind::Integer, f);
    let y = b.add_var("y", 0.0, 3.0, VarKind::Integer, f);
    b.add_row("cover", f, &[(x, 2.0), (y, 3.0)], 7.0, f64::INFINITY);
    b.set_objective(Sense::Minimize, &[(x, 3.0), (y, 4.0)], 0.0);
    let model = b.build().expect("model is valid");
    let with = |cutoff: f64| SolveOptions {
        objective_cutoff: Some(cutoff),
        ..SolveOptions::default()
    };
    let above = backend.solve(&model, &with(10.5), &mut ()).expect("solve");
    assert_eq!(above.status, SolveStatus::Optimal);
    assert!(close(above.objective.expect("objective"), 10.0, 1e-9));
    check_report(&model, &above);
    let below = backend.solve(&model, &with(9.5), &mut ()).expect("solve");
    match below.status {
        SolveStatus::Infeasible => assert!(below.objective.is_none()),
        SolveStatus::Optimal if !prunes => {
            assert!(close(below.objective.expect("objective"), 10.0, 1e-9));
            check_report(&model, &below);
        }
        other => panic!("cutoff 9.5 below the optimum 10 gave {other:?}"),
    }
    if prunes {
        assert_eq!(below.status, SolveStatus::Infeasible);
    }
}

/// A pure LP: optimal objective and, when reported, a bound equal to it.
pub fn pure_lp(backend: &dyn Backend) {
    let mut b = ModelBuilder::new("lp");
    let f = b.family("lp");
    let x = b.add_var("x", 0.0, f64::INFINITY, VarKind::Continuous, f);
    let y = b.add_var("y", 0.0, 10.0, VarKind::Continuous, f);
    b.add_row("c1", f, &[(x, 1.0), (y, 2.0)], 4.0, f64::INFINITY);
    b.add_row("c2", f, &[(x, 3.0), (y, 1.0)], 6.0, 30.0);
    b.set_objective(Sense::Minimize, &[(x, 1.0), (y, 1.0)], 1.0);
    let model = b.build().expect("lp is valid");
    let report = backend
        .solve(&model, &SolveOptions::default(), &mut ())
        .expect("solve");
    assert_eq!(report.status, SolveStatus::Optimal);
    assert!(close(report.objective.expect("objective"), 3.8, 1e-9));
    if let Some(bound) = report.bound {
        assert!(close(bound, 3.8, 1e-7), "LP bound {bound}");
    }
    check_report(&model, &report);
}

/// An unbounded MIP is reported as unbounded (not as an error).
pub fn unbounded(backend: &dyn Backend) {
    let mut b = ModelBuilder::new("unbounded");
    let f = b.family("f");
    let x = b.add_var("x", 0.0, f64::INFINITY, VarKind::Integer, f);
    let y = b.add_var("y", 0.0, 1.0, VarKind::Binary, f);
    b.add_row("c", f, &[(x, 1.0), (y, -1.0)], 0.0, f64::INFINITY);
    b.set_objective(Sense::Maximize, &[(x, 1.0), (y, 1.0)], 0.0);
    let model = b.build().expect("valid");
    let report = backend
        .solve(&model, &SolveOptions::default(), &mut ())
        .expect("solve");
    assert_eq!(report.status, SolveStatus::Unbounded);
    check_report(&model, &report);
}

/// `BackendKind::from_str` names every compiled-in backend in its error and round-trips each name.
pub fn from_str_error(expected_name: &str) {
    let err = BackendKind::from_str("nope").expect_err("'nope' is no backend");
    let msg = err.to_string();
    assert!(msg.contains("'nope'"), "{msg}");
    for kind in BackendKind::ALL {
        assert!(msg.contains(kind.as_str()), "{msg} misses {kind}");
        assert_eq!(BackendKind::from_str(kind.as_str()), Ok(*kind));
    }
    assert!(msg.contains(expected_name), "{msg} misses {expected_name}");
    let kind = BackendKind::from_str(expected_name).expect("compiled in");
    assert_eq!(kind.as_str(), expected_name);
}

/// Models built and solved on separate threads, each with its own backend, give correct results.
pub fn separate_threads(make: fn() -> Box<dyn Backend>) {
    let jobs: Vec<std::thread::JoinHandle<()>> = (0..3)
        .map(|i| {
            std::thread::spawn(move || {
                let backend = make();
                let (model, expected) = match i {
                    0 => (load("flugpl.mps"), 1201500.0),
                    1 => (load("small_mip.mps"), 3.2368421),
                    _ => (small_knapsack("threaded"), 10.0),
                };
                for _ in 0..2 {
                    let report = backend
                        .solve(&model, &SolveOptions::default(), &mut ())
                        .expect("solve");
                    assert_eq!(report.status, SolveStatus::Optimal);
                    assert!(close(report.objective.expect("objective"), expected, 1e-6));
                    check_report(&model, &report);
                }
            })
        })
        .collect();
    for j in jobs {
        j.join().expect("solver thread panicked");
    }
}

/// LP statuses: optimal (minimising and maximising, with a constant), infeasible, unbounded.
pub fn lp_statuses(backend: &dyn Backend) {
    let lp = |lower_c1: f64, sense: Sense| {
        let mut b = ModelBuilder::new("lp");
        let f = b.family("lp");
        let x = b.add_var("x", 0.0, f64::INFINITY, VarKind::Continuous, f);
        let y = b.add_var("y", 0.0, 10.0, VarKind::Continuous, f);
        b.add_row("c1", f, &[(x, 1.0), (y, 2.0)], lower_c1, f64::INFINITY);
        b.add_row("c2", f, &[(x, 1.0)], f64::NEG_INFINITY, 5.0);
        b.set_objective(sense, &[(x, 1.0), (y, 1.0)], 2.0);
        b.build().expect("valid")
    };
    // min x + y + 2 with x + 2y >= 4: y = 2 → 4.
    let report = solve_checked(backend, &lp(4.0, Sense::Minimize), &SolveOptions::default());
    assert_eq!(report.status, SolveStatus::Optimal);
    assert!(close(report.objective.expect("objective"), 4.0, 1e-9));
    // max x + y + 2 with x <= 5, y <= 10 → 17.
    let report = solve_checked(backend, &lp(4.0, Sense::Maximize), &SolveOptions::default());
    assert_eq!(report.status, SolveStatus::Optimal);
    assert!(close(report.objective.expect("objective"), 17.0, 1e-9));
    // x + 2y >= 30 cannot hold with x <= 5, y <= 10.
    let report = solve_checked(
        backend,
        &lp(30.0, Sense::Minimize),
        &SolveOptions::default(),
    );
    assert_eq!(report.status, SolveStatus::Infeasible);
    // max x with x >= y, x free above.
    let mut b = ModelBuilder::new("unbounded_lp");
    let f = b.family("lp");
    let x = b.add_var("x", 0.0, f64::INFINITY, VarKind::Continuous, f);
    let y = b.add_var("y", 0.0, 1.0, VarKind::Continuous, f);
    b.add_row("c", f, &[(x, 1.0), (y, -1.0)], 0.0, f64::INFINITY);
    b.set_objective(Sense::Maximize, &[(x, 1.0)], 0.0);
    let model = b.build().expect("valid");
    let report = solve_checked(backend, &model, &SolveOptions::default());
    assert_eq!(report.status, SolveStatus::Unbounded);
}

/// The unbounded netlib LP gas11 (copied from HiGHS's `check/instances`) is unbounded, with no
/// point in the report (Clp's dual simplex calls it infeasible, HiGHS used to hand its last simplex
/// point over). Called by `tests/highs.rs`, `tests/cbc.rs` and `tests/microlp.rs`; not in
/// `backend_tests!` because bnb answers `no_solution` on it.
pub fn gas11_unbounded(backend: &dyn Backend) {
    let model = load_fixture("gas11.mps");
    let report = solve_checked(backend, &model, &SolveOptions::default());
    assert_eq!(report.status, SolveStatus::Unbounded, "{report:?}");
    assert!(report.x.is_none() && report.objective.is_none());
}

/// An infeasible MIP (parity) is infeasible without a bound; a model without variables is optimal
/// at its constant.
pub fn infeasible_mip_and_empty_model(backend: &dyn Backend) {
    let mut b = ModelBuilder::new("parity");
    let f = b.family("f");
    let x = b.add_var("x", 0.0, 5.0, VarKind::Integer, f);
    let y = b.add_var("y", 0.0, 5.0, VarKind::Integer, f);
    b.add_row("odd", f, &[(x, 2.0), (y, 2.0)], 3.0, 3.0);
    b.set_objective(Sense::Minimize, &[(x, 1.0), (y, 1.0)], 0.0);
    let report = solve_checked(
        backend,
        &b.build().expect("valid"),
        &SolveOptions::default(),
    );
    assert_eq!(report.status, SolveStatus::Infeasible);
    assert!(report.bound.is_none());

    let mut b = ModelBuilder::new("empty");
    b.set_objective(Sense::Minimize, &[], 4.5);
    let report = solve_checked(
        backend,
        &b.build().expect("valid"),
        &SolveOptions::default(),
    );
    assert_eq!(report.status, SolveStatus::Optimal);
    assert_eq!(report.objective, Some(4.5));
}

/// A full MIP start that violates a row does not spoil the solve: the optimum is still found.
pub fn infeasible_full_start(backend: &dyn Backend) {
    let model = small_knapsack("bad_start");
    let report = solve_checked(
        backend,
        &model,
        &SolveOptions {
            mip_start: Some(MipStart::Full(vec![3.0, 3.0])), // 2·3 + 3·3 > 7
            ..SolveOptions::default()
        },
    );
    assert_eq!(report.status, SolveStatus::Optimal);
    assert!(close(report.objective.expect("objective"), 10.0, 1e-9));
}

/// A maximisation with an objective constant and a continuous variable, with and without a (poor)
/// start: optimal at 110.25 within the requested relative gap (the default 1e-6; the continuous
/// part of an interior-point relaxation is not exact), and the bound where the registry says the
/// backend reports one. `tests/cbc.rs` holds CBC to 1e-9.
pub fn maximisation_with_start_and_constant(backend: &dyn Backend, name: &str) {
    let reports_bound = rccs_backends::registry::find(name)
        .expect("registered")
        .capabilities
        .reports_bound;
    let mut b = ModelBuilder::new("max_const");
    let f = b.family("f");
    let x = b.add_var("x", 0.0, 3.0, VarKind::Integer, f);
    let y = b.add_var("y", 0.0, 3.0, VarKind::Integer, f);
    let z = b.add_var("z", 0.0, 2.5, VarKind::Continuous, f);
    b.add_row(
        "cap",
        f,
        &[(x, 2.0), (y, 3.0), (z, 1.0)],
        f64::NEG_INFINITY,
        7.5,
    );
    b.set_objective(Sense::Maximize, &[(x, 3.0), (y, 4.0), (z, 0.5)], 100.0);
    let model = b.build().expect("valid");
    // Optimum: x = 2, y = 1, z = 0.5 → 6 + 4 + 0.25 + 100.
    for start in [None, Some(MipStart::Full(vec![0.0, 0.0, 0.0]))] {
        let report = solve_checked(
            backend,
            &model,
            &SolveOptions {
                mip_start: start,
                ..SolveOptions::default()
            },
        );
        assert_eq!(report.status, SolveStatus::Optimal);
        let obj = report.objective.expect("objective");
        let gap = SolveOptions::default().relative_gap;
        assert!((obj - 110.25).abs() <= gap * 110.25, "{obj}");
        if reports_bound {
            let bound = report.bound.expect("the backend reports a bound");
            assert!((bound - 110.25).abs() <= gap * 110.25, "{bound}");
        }
    }
}

/// Changing `threads` between solves on one OS thread gives the same optimum each time.
pub fn thread_count_changes(backend: &dyn Backend) {
    let model = load("p01.mps");
    for threads in [1, 2, 1] {
        let options = SolveOptions {
            threads,
            time_limit: Some(INSTANCE_LIMIT),
            ..SolveOptions::default()
        };
        let report = solve_checked(backend, &model, &options);
        assert_eq!(report.status, SolveStatus::Optimal, "threads = {threads}");
        assert!(close(report.objective.expect("objective"), 263.0, 1e-9));
    }
}

/// Instantiates every generic test for one backend.
///
/// ```ignore
/// backend_tests! {
///     make: HighsBackend,            // an expression building the backend
///     name: "highs",                 // its registry name
///     progress: true,                // hands incumbents over during the solve (registry: live_incumbents)
///     skip: [ miplib_rgn => "why" ], // test name => measured reason: generated with #[ignore = "why"]
/// }
/// ```
#[macro_export]
macro_rules! backend_tests {
    (
        make: $make:expr,
        name: $name:expr,
        progress: $progress:expr,
        skip: [$($skip:ident => $reason:literal),* $(,)?] $(,)?
    ) => {
        const SKIP: &[(&str, &str)] = &[$((stringify!($skip), $reason)),*];

        fn make() -> Box<dyn rccs_backends::Backend> {
            Box::new($make)
        }

        $crate::backend_tests!(@all [$($skip => $reason),*]
            miplib_flugpl => |b| common::miplib(b, "flugpl.mps"),
            miplib_egout => |b| common::miplib(b, "egout.mps"),
            miplib_gt2 => |b| common::miplib(b, "gt2.mps"),
            miplib_rgn => |b| common::miplib(b, "rgn.mps"),
            miplib_p01 => |b| common::miplib(b, "p01.mps"),
            miplib_small_mip => |b| common::miplib(b, "small_mip.mps"),
            miplib_infeasible_mip0 => |b| common::miplib(b, "infeasible-mip0.mps"),
            time_limit_holds => |b| common::time_limit(b),
            observer_sees_events => |b| common::observer_events(b),
            observer_can_stop => |b| common::observer_stop(b),
            stop_capability_is_declared => |b| common::capabilities_match_the_registry(b, $name, $progress, SKIP),
            incumbent_events_match_the_capability => |b| common::incumbent_solutions(b, $progress),
            mip_start_is_accepted => |b| common::mip_start(b, $progress),
            partial_mip_start => |b| common::partial_mip_start(b),
            infeasible_full_start_is_ignored => |b| common::infeasible_full_start(b),
            maximisation => |b| common::maximisation(b),
            maximisation_with_start_and_constant => |b| common::maximisation_with_start_and_constant(b, $name),
            pure_lp => |b| common::pure_lp(b),
            objective_cutoff_is_sound => |b| common::objective_cutoff(b, $name == "highs"),
            lp_statuses => |b| common::lp_statuses(b),
            unbounded => |b| common::unbounded(b),
            infeasible_mip_and_empty_model => |b| common::infeasible_mip_and_empty_model(b),
            thread_count_may_change_between_solves => |b| common::thread_count_changes(b),
            from_str_lists_backends => |_b| common::from_str_error($name),
            separate_threads => |_b| common::separate_threads(make),
        );
    };
    // Every test of the list, and the check that the skip list names only tests of it.
    (@all [$($skip:ident => $reason:literal),*] $($test:ident => $body:expr),* $(,)?) => {
        $crate::backend_tests!(@each [$($skip => $reason),*] $($test => $body),*);

        #[test]
        fn skip_list_names_real_tests() {
            common::check_skip_names(SKIP, &[$(stringify!($test)),*]);
        }
    };
    // One test after the other: each looks itself up in the skip list.
    (@each [$($skip:ident => $reason:literal),*] $test:ident => $body:expr $(, $rest:ident => $rbody:expr)* $(,)?) => {
        $crate::backend_tests!(@find $test, $body, [$($skip => $reason),*]);
        $crate::backend_tests!(@each [$($skip => $reason),*] $($rest => $rbody),*);
    };
    (@each [$($skip:ident => $reason:literal),*] $(,)?) => {};
    // Not on the skip list: a plain test.
    (@find $test:ident, $body:expr, []) => {
        #[test]
        fn $test() {
            let backend = make();
            let body: fn(&dyn rccs_backends::Backend) = $body;
            body(&*backend);
        }
    };
    // Compare `$test` with the first skip entry (a local macro whose only literal arm is `$test`):
    // equal → an ignored test with the reason; else look further down the list.
    (@find $test:ident, $body:expr, [$skip:ident => $reason:literal $(, $more:ident => $why:literal)*]) => {
        macro_rules! __backend_tests_is_skipped {
            ($test) => {
                #[test]
                #[ignore = $reason]
                fn $test() {
                    let backend = make();
                    let body: fn(&dyn rccs_backends::Backend) = $body;
                    body(&*backend);
                }
            };
            ($other:ident) => {
                $crate::backend_tests!(@find $test, $body, [$($more => $why),*]);
            };
        }
        __backend_tests_is_skipped!($skip);
    };
}

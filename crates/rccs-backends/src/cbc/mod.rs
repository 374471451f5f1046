//! CBC backend (feature `cbc`): COIN-OR CBC 2.10 (the system `libCbcSolver`) through the `coin_cbc`
//! crate's raw layer.
//!
//! - `ffi.rs`: the CBC C functions `coin_cbc` does not wrap, and the raw model pointer;
//! - `lock.rs`: the process-wide lock every CBC call of this backend holds (CBC is not thread-safe);
//! - `status.rs`: what a finished CBC solve means (status, bound, solution, nodes).
//!
//! # Loading and parameters
//!
//! The model goes to CBC in one call, `coin_cbc::raw::Model::load_problem`, with the IR's CSC arrays (row
//! indices sorted per column), column bounds, objective and row bounds; integrality is set per column
//! with `set_integer`. CBC always minimises here: for a maximisation the objective is negated on the way
//! in and every objective figure (incumbent, bound) is negated back on the way out, so CBC's objective
//! sense — whose handling in the C interface interacts with MIP starts and bounds — is never touched.
//! The objective constant never reaches CBC; it is added back to every reported figure.
//!
//! Parameters (CBC command-line parameters, `Cbc_setParameter`): `log` (and `slog` for the LP solver)
//! from [`Verbosity`] (quiet → 0, normal → 1, verbose → 3), `timeMode elapsed` and `sec` = the
//! recorder's remaining wall-clock time (measured just before the solve, after waiting for the CBC
//! lock), `ratioGap` = `g / (1 + g)` for a requested gap `g` (CBC measures the gap against
//! `max(|objective|, |bound|)`, the shared convention against `|objective|`; this choice makes CBC's stop
//! imply the shared gap is at most `g`), and `randomSeed`/`randomCbcSeed` = `1 + seed mod (2³¹ − 2)`
//! (CBC reads 0 as "seed from the time of day", so 0 is never passed); `maxNodes` =
//! [`SolveOptions::node_limit`] where one is given.
//!
//! **Threads.** CBC always runs its serial search; [`SolveOptions::threads`] is not honoured. Measured
//! with this CBC 2.10.8 build: `threads 1` does not mean "serial" but starts CBC's threaded tree search
//! with one worker thread, which explored far fewer nodes in the same time than the serial search on a
//! market-split instance (4 rows, 30 binaries); with more threads CBC 2.10's parallel search has open
//! reports of rare segmentation faults and hangs (coin-or/Cbc issues #511 and #640). Running serially
//! is the safe choice.
//!
//! # Models without integer variables
//!
//! CBC 2.10's `Cbc_solve` hands a model without integer columns straight to Clp's `initialSolve`,
//! ignoring every parameter above (no time limit, Clp prints its log even at `log 0`) and reporting
//! primal and dual infeasibility alike as "infeasible". So a pure LP gets one extra column, integer and
//! fixed at 0 with no matrix entries and no cost, which sends it through CBC's normal path (parameters
//! honoured, "linear relaxation unbounded" reported as such); the column is dropped from the solution.
//! A side effect: a pure LP gets CBC's bound too (its root LP bound, equal to the optimum).
//!
//! # What CBC reports, and what it does not (details in `status.rs`)
//!
//! - **Bound**: `best_possible_value()`, reported only when it is finite and below `1e30` in magnitude
//!   (CBC gives `COIN_DBL_MAX` or `-1e10` when it has none) and only for optimal, feasible and
//!   no-solution outcomes. A bound on the wrong side of the objective by at most `1e-9` relative
//!   (round-off) is clamped to the objective; further off it is dropped (`None`).
//! - **Node count**: `Cbc_getNodeCount`, which `coin_cbc` 0.1.9 does not wrap (declared in `ffi.rs`
//!   and called on the raw `Cbc_Model*`).
//! - **Progress**: only the final point. CBC 2.10.8's C interface (`Cbc_C_Interface.h`) has no incumbent
//!   or progress callback (`Cbc_addIncCallback` / `Cbc_addProgrCallback` exist only in later CBC
//!   versions); it has a message callback (`Cbc_registerCallBack`) and a cut callback
//!   (`Cbc_addCutCallback`). Measured with CBC 2.10.8, the message callback is unusable: registering it
//!   makes CBC print its log to stdout even at `log 0`, and it falls silent (together with CBC's own log)
//!   after the first mini branch-and-bound heuristic, whose sub-model shares the handler and sets its log
//!   level to 0. The cut callback only sees node LPs, is not called at every node (on a market-split
//!   run its calls stopped well before the end) and halved the node throughput; using it to stop CBC (an
//!   infeasible cut) made CBC report a false "optimal". So the trace holds the
//!   start and the end, `time_to_first_s` is the end of the solve, and observers get no incumbent events
//!   during the solve. CBC cannot be interrupted either: [`ProgressRecorder::should_stop`] is honoured
//!   only before the solve starts; the time limit is CBC's own `sec`.
//! - **Solution**: `Cbc_bestSolution` (null when CBC has none); the objective is recomputed from `x`
//!   with the IR's constant.
//! - **MIP start**: a full start goes through `set_initial_solution` (CBC checks it by fixing the integer
//!   variables and solving the LP, and ignores it when infeasible); a partial one through
//!   `Cbc_setMIPStartI`, which CBC completes by fixing the given integers and solving the LP.
//!
//! CBC is not thread-safe: every CBC call of this backend holds one process-wide lock (`lock.rs`).

use self::ffi::{raw_ptr, Cbc_setMIPStartI};
use self::lock::wait_for_lock;
use crate::{Backend, BackendError, MipStart, ProgressRecorder, RawOutcome, SolveOptions};
use crate::{SolveStatus, Verbosity};
use coin_cbc::raw::Model;
use rccs_ir::check::{check_solution, Tolerances};
use rccs_ir::{MilpModel, Sense};
use std::ffi::{c_int, CString};

mod ffi;
mod lock;
mod status;

const NAME: &str = "cbc";

/// Magnitude from which CBC's figures mean "none" (CBC uses `COIN_DBL_MAX`, `1e50` and `-1e10`-style
/// sentinels; genuine objectives of the models here are far smaller).
const CBC_INFINITY: f64 = 1e30;

/// Absolute tolerance (relative to `max(1, |objective|)`) under which objective and bound are equal.
const ABS_GAP_TOL: f64 = 1e-9;

/// Shortest time limit handed to CBC; with less time left the solve is not started.
const MIN_SECONDS: f64 = 1e-3;

/// The CBC backend (feature `cbc`). Stateless: every solve creates and destroys its own CBC model.
///
/// ```
/// use rccs_backends::cbc::CbcBackend;
/// use rccs_backends::Backend;
/// assert!(CbcBackend.solver_version().unwrap().starts_with("2."));
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash)]
pub struct CbcBackend;

impl CbcBackend {
    /// The linked CBC version, e.g. `2.10.8`.
    pub fn version() -> String {
        ffi::version()
    }
}

impl Backend for CbcBackend {
    fn name(&self) -> &'static str {
        NAME
    }

    fn solver_version(&self) -> Option<String> {
        Some(Self::version())
    }

    fn supports_node_limit(&self) -> bool {
        true
    }

    fn run(
        &self,
        model: &MilpModel,
        options: &SolveOptions,
        recorder: &mut ProgressRecorder<'_>,
    ) -> Result<RawOutcome, BackendError> {
        if model.num_vars() == 0 {
            return Ok(solve_without_variables(model));
        }
        let problem = Problem::new(model)?;
        let Some(_guard) = wait_for_lock(recorder) else {
            return Ok(stopped_before_start(model, options));
        };
        let seconds = recorder.remaining_s();
        if seconds.is_some_and(|s| s < MIN_SECONDS) || recorder.should_stop() {
            return Ok(stopped_before_start(model, options));
        }
        let mut cbc = Model::new();
        problem.load(&mut cbc);
        configure(&mut cbc, options, seconds)?;
        if let Some(start) = &options.mip_start {
            set_start(&mut cbc, &problem, start)?;
        }
        cbc.solve();
        let outcome = problem.outcome(&cbc, options.relative_gap)?;
        drop(cbc);
        if outcome.status == SolveStatus::Infeasible {
            return confirm_infeasible(model, options, recorder, outcome);
        }
        Ok(outcome)
    }
}

/// Re-checks CBC's "infeasible" on the LP relaxation, solved again without scaling and presolve:
/// Clp's dual simplex can end an *unbounded* LP as "primal infeasible" (HiGHS's test LP gas11:
/// objective −8e24 and "Problem is infeasible" with scaling, "Problem is unbounded" without).
/// An unbounded relaxation makes the model unbounded or infeasible, so the outcome becomes
/// [`SolveStatus::Unbounded`] (whose documented meaning covers "infeasible or unbounded, the
/// solver could not tell"); an infeasible or optimal relaxation, a limit or a failed re-check keeps
/// CBC's "infeasible" (a feasible relaxation says nothing against an infeasible MILP). Costs one
/// LP per infeasible result; called with the CBC lock held.
fn confirm_infeasible(
    model: &MilpModel,
    options: &SolveOptions,
    recorder: &mut ProgressRecorder<'_>,
    infeasible: RawOutcome,
) -> Result<RawOutcome, BackendError> {
    let seconds = recorder.remaining_s();
    if seconds.is_some_and(|s| s < MIN_SECONDS) || recorder.should_stop() {
        return Ok(infeasible);
    }
    let relaxed = Problem::relaxation(model)?;
    let mut cbc = Model::new();
    relaxed.load(&mut cbc);
    configure(&mut cbc, options, seconds)?;
    cbc.set_parameter(c"scaling", c"off");
    cbc.set_parameter(c"presolve", c"off");
    cbc.solve();
    let check = relaxed.outcome(&cbc, options.relative_gap);
    drop(cbc);
    Ok(match check {
        Ok(r) if r.status == SolveStatus::Unbounded => RawOutcome {
            nodes: infeasible.nodes,
            ..r
        },
        _ => infeasible,
    })
}

/// The outcome when the solve never started (deadline passed while waiting, or a stop request).
///
/// A full MIP start that passes the IR checker is reported as a feasible solution; anything else is
/// "no solution".
fn stopped_before_start(model: &MilpModel, options: &SolveOptions) -> RawOutcome {
    let start = options
        .mip_start
        .as_ref()
        .and_then(MipStart::as_full)
        .filter(|x| {
            let tol = Tolerances::default();
            check_solution(model, x, &tol).is_feasible(&tol)
        });
    match start {
        Some(x) => RawOutcome {
            status: SolveStatus::Feasible,
            objective: Some(model.objective_value(x)),
            x: Some(x.to_vec()),
            bound: None,
            nodes: None,
        },
        None => RawOutcome {
            status: SolveStatus::NoSolution,
            x: None,
            objective: None,
            bound: None,
            nodes: None,
        },
    }
}

/// A model without variables: every row is `lower <= 0 <= upper` or the model is infeasible.
fn solve_without_variables(model: &MilpModel) -> RawOutcome {
    let tol = Tolerances::default();
    let feasible = check_solution(model, &[], &tol).is_feasible(&tol);
    let constant = model.objective().constant;
    if feasible {
        RawOutcome {
            status: SolveStatus::Optimal,
            x: Some(Vec::new()),
            objective: Some(constant),
            bound: Some(constant),
            nodes: None,
        }
    } else {
        RawOutcome {
            status: SolveStatus::Infeasible,
            x: None,
            objective: None,
            bound: None,
            nodes: None,
        }
    }
}

/// Sets CBC's parameters from the options (see the module documentation).
fn configure(
    cbc: &mut Model,
    options: &SolveOptions,
    seconds: Option<f64>,
) -> Result<(), BackendError> {
    let log = match options.verbosity {
        Verbosity::Quiet => "0",
        Verbosity::Normal => "1",
        Verbosity::Verbose => "3",
    };
    let g = options.relative_gap;
    let seed = (1 + options.seed % (i32::MAX as u64 - 1)).to_string();
    let mut params: Vec<(&str, String)> = vec![
        ("log", log.to_string()),
        ("slog", log.to_string()),
        ("timeMode", "elapsed".to_string()),
        ("ratioGap", format!("{:e}", g / (1.0 + g))),
        ("randomSeed", seed.clone()),
        ("randomCbcSeed", seed),
    ];
    if let Some(s) = seconds {
        params.push(("sec", format!("{s:.6}")));
    }
    if let Some(nodes) = options.node_limit {
        // CBC reads an int; a larger limit is no limit in practice.
        params.push(("maxNodes", nodes.min(i32::MAX as u64).to_string()));
    }
    for (name, value) in params {
        let (Ok(n), Ok(v)) = (CString::new(name), CString::new(value.as_str())) else {
            return Err(rejected(format!(
                "parameter {name} = {value:?} contains a NUL byte"
            )));
        };
        cbc.set_parameter(&n, &v);
    }
    cbc.set_log_level(if options.verbosity == Verbosity::Quiet {
        0
    } else {
        1
    });
    Ok(())
}

/// Hands the MIP start to CBC: a full start as CBC's initial solution, a partial one as a CBC MIP start.
///
/// The start is checked against the model here too, because CBC would read out of bounds on a bad
/// column index ([`Backend::run`] may be called without [`SolveOptions::validate`]).
fn set_start(cbc: &mut Model, problem: &Problem, start: &MipStart) -> Result<(), BackendError> {
    let n = problem.model.num_vars();
    match start {
        MipStart::Full(x) => {
            if x.len() != n {
                return Err(rejected(format!(
                    "MIP start has {} values for {n} variables",
                    x.len()
                )));
            }
            let mut full = x.clone();
            full.resize(problem.num_cols, 0.0); // the fixed extra column of a pure LP, if any
            cbc.set_initial_solution(&full);
        }
        MipStart::Partial(pairs) => {
            let mut idx = Vec::with_capacity(pairs.len());
            let mut val = Vec::with_capacity(pairs.len());
            for &(v, value) in pairs {
                if v.0 >= n {
                    return Err(rejected(format!("MIP start names variable {} of {n}", v.0)));
                }
                idx.push(to_c_int(v.0, "MIP start index")?);
                val.push(value);
            }
            let count = to_c_int(idx.len(), "MIP start length")?;
            // SAFETY: the pointer is the live model's; `idx` and `val` hold `count` entries each, every
            // index is a column of the loaded model (checked above), and CBC copies the data (as column
            // names and values) before returning.
            unsafe { Cbc_setMIPStartI(raw_ptr(cbc), count, idx.as_ptr(), val.as_ptr()) };
        }
    }
    Ok(())
}

fn rejected(message: String) -> BackendError {
    BackendError::Rejected {
        backend: NAME,
        message,
    }
}

fn to_c_int(value: usize, what: &str) -> Result<c_int, BackendError> {
    c_int::try_from(value)
        .map_err(|_| rejected(format!("{what} {value} exceeds CBC's 32-bit index range")))
}

/// The model in CBC's arrays (objective in minimisation form, an extra fixed integer column for LPs).
struct Problem<'m> {
    model: &'m MilpModel,
    /// -1 for a maximisation (CBC minimises `-c·x`), +1 otherwise.
    sign: f64,
    has_integers: bool,
    /// Columns handed to CBC (the model's plus the extra one of a pure LP).
    num_cols: usize,
    start: Vec<c_int>,
    index: Vec<c_int>,
    collb: Vec<f64>,
    colub: Vec<f64>,
    obj: Vec<f64>,
    rowlb: Vec<f64>,
    rowub: Vec<f64>,
}

impl<'m> Problem<'m> {
    fn new(model: &'m MilpModel) -> Result<Self, BackendError> {
        Self::with_integrality(model, true)
    }

    /// The LP relaxation of `model`, loaded like a pure LP (see [`confirm_infeasible`]).
    fn relaxation(model: &'m MilpModel) -> Result<Self, BackendError> {
        Self::with_integrality(model, false)
    }

    fn with_integrality(model: &'m MilpModel, integral: bool) -> Result<Self, BackendError> {
        let csc = model.csc();
        let sign = match model.objective().sense {
            Sense::Minimize => 1.0,
            Sense::Maximize => -1.0,
        };
        let has_integers = integral && model.has_integers();
        let mut start = csc
            .starts
            .iter()
            .map(|&s| to_c_int(s, "matrix entry count"))
            .collect::<Result<Vec<_>, _>>()?;
        let index = csc
            .indices
            .iter()
            .map(|&r| to_c_int(r, "row index"))
            .collect::<Result<Vec<_>, _>>()?;
        let mut collb: Vec<f64> = model.vars().iter().map(|v| v.lower).collect();
        let mut colub: Vec<f64> = model.vars().iter().map(|v| v.upper).collect();
        let mut obj: Vec<f64> = model
            .objective()
            .coefficients
            .iter()
            .map(|c| sign * c)
            .collect();
        if !has_integers {
            let end = start.last().copied().unwrap_or(0);
            start.push(end);
            collb.push(0.0);
            colub.push(0.0);
            obj.push(0.0);
        }
        let num_cols = collb.len();
        to_c_int(num_cols, "column count")?;
        to_c_int(model.num_rows(), "row count")?;
        Ok(Problem {
            model,
            sign,
            has_integers,
            num_cols,
            start,
            index,
            collb,
            colub,
            obj,
            rowlb: model.rows().iter().map(|r| r.lower).collect(),
            rowub: model.rows().iter().map(|r| r.upper).collect(),
        })
    }

    /// Loads the arrays into `cbc` and marks the integer columns.
    fn load(&self, cbc: &mut Model) {
        cbc.load_problem(
            self.num_cols,
            self.model.num_rows(),
            &self.start,
            &self.index,
            &self.model.csc().values,
            Some(&self.collb),
            Some(&self.colub),
            Some(&self.obj),
            Some(&self.rowlb),
            Some(&self.rowub),
        );
        if self.has_integers {
            for (j, v) in self.model.vars().iter().enumerate() {
                if v.kind.is_integral() {
                    cbc.set_integer(j);
                }
            }
        }
        if !self.has_integers {
            cbc.set_integer(self.num_cols - 1);
        }
    }

    /// A CBC objective figure (minimisation form, no constant) in the model's terms.
    fn to_model(&self, value: f64) -> f64 {
        self.sign * value + self.model.objective().constant
    }
}

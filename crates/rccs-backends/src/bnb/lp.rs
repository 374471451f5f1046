//! LP relaxations in clarabel's standard form, re-solved per node by changing only `b`, with safe bounds.
//!
//! # Standard form
//!
//! clarabel solves `min q·x` s.t. `A x + s = b`, `s ∈ K`. Each solve builds the LP of one node's
//! box afresh, reduced to what can still matter there: a variable fixed by the box (`lb == ub`,
//! by branching, propagation or reduced-cost fixing) is a constant, not a column; a row side that
//! no point of the box can violate (its activity range over the box lies within it — the typical
//! big-M row once its binary is fixed the relaxing way) gets no row, nor does a row without free
//! variables (checked once against its sides). The remaining rows become, in this order: equality
//! rows `a·x + s = rhs`, `s ∈ {0}` (one [`ZeroConeT`] block); `a·x + s = upper` and
//! `-a·x + s = -lower` for the finite sides that can bind; then the free variables' bounds
//! `x_j + s = u_j` and `-x_j + s = -l_j` for finite sides (all in one [`NonnegativeConeT`] block).
//!
//! Building per node costs a symbolic factorisation each time, but deep in the tree the LP is a
//! fraction of the model, and a fixed variable kept as the pair of rows `x_j ≤ v`, `-x_j ≤ -v` is
//! a slab without interior: interior-point iterations there end `AlmostSolved` or stall. The
//! one_relay_wall model measured both ways in the README.
//!
//! # Safe bounds
//!
//! clarabel's objective is only accurate to its tolerances, so it is never used as a bound by itself.
//! For any dual vector `z` (`z ≥ 0` on the nonnegative rows, free on the equality rows) and every
//! `x` in the node box that satisfies the rows, `c·x ≥ (c + Aᵀz)·x - b·z ≥ min over the box of
//! (c + Aᵀz)·x - b·z` (weak duality), where `A`, `b` are the *constraint* rows only; the minimum over
//! the box is separable and exact. This Lagrangian bound ([`LpResult::bound`]) is valid whatever the
//! accuracy of `z`; it is `-inf` when a reduced cost pushes towards an infinite bound. Then the
//! dual is first projected off those columns (the least change of `z` that zeroes their reduced
//! costs, as for Farkas rays below), and the projected dual's bound, with the rounding left on
//! those columns counted over the Farkas check's radius, is taken where it is finite. Only then,
//! for a
//! `Solved`/`AlmostSolved` LP whose reduced costs towards infinite bounds are at most
//! `FALLBACK_DUAL_TOL` of the largest cost (dual feasible up to rounding; the LP is then solved
//! again with clarabel's iterative refinement if it was off), the bound falls back to
//! `min(primal, dual objective)` padded by `1e-6 · (1 + |objective|)` (then
//! [`LpResult::lagrangian`] is `-inf` and no reduced-cost fixing is done); otherwise there is no
//! bound (`-inf`). Infeasibility is accepted only through
//! a Farkas ray that we re-check over the node box ([`LpStatus::Infeasible`]; where the ray's tiny
//! coefficients on columns without bound have the wrong sign, as infeasibility of every point
//! within a radius of 1e9 on those columns: see `LpWorker::farkas`); unboundedness only
//! through a re-checked recession direction ([`LpStatus::Unbounded`]). Everything else —
//! `MaxIterations`, `NumericalError`, `InsufficientProgress`, an unverified `Almost*Infeasible` — is
//! [`LpStatus::Failed`], which never prunes a node. (An infeasibility certificate that fails the
//! re-check is first solved again at the precise tolerances (`LpWorker::solve_precise`): an
//! interior-point ray is only nearly zero on columns without bound, and a tighter solve often
//! gets it close enough.)

use super::domain::Domain;
use super::problem::Problem;
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSolver, IPSolver, SolverStatus,
    SupportedConeT::{NonnegativeConeT, ZeroConeT},
};
use std::cmp::Ordering as Cmp;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;

/// What an LP solve proved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum LpStatus {
    /// Solved (also with reduced accuracy): `x` and a bound are available.
    Optimal,
    /// A re-checked Farkas ray proves the node infeasible.
    Infeasible,
    /// A re-checked recession direction proves the relaxation unbounded.
    Unbounded,
    /// Nothing proven (iteration limit, numerical trouble, unverified certificate).
    Failed,
    /// Stopped by the time limit or a stop request.
    Aborted,
}

/// The result of one LP solve.
#[derive(Debug, Clone)]
pub(crate) struct LpResult {
    /// What was proven.
    pub status: LpStatus,
    /// Primal solution (with [`LpStatus::Optimal`]).
    pub x: Option<Vec<f64>>,
    /// Internal objective of `x` (offset included), `NaN` without `x`.
    pub obj: f64,
    /// Safe lower bound on the internal objective over the node (offset included; `-inf` if none).
    pub bound: f64,
    /// The raw Lagrangian bound (offset included) that `reduced` belongs to, `-inf` if not finite.
    pub lagrangian: f64,
    /// Reduced costs `c + Aᵀz` of the Lagrangian bound, with [`LpStatus::Optimal`].
    pub reduced: Option<Vec<f64>>,
    /// Interior-point iterations.
    pub iterations: u32,
}

impl LpResult {
    fn nothing(status: LpStatus) -> Self {
        LpResult {
            status,
            x: None,
            obj: f64::NAN,
            bound: f64::NEG_INFINITY,
            lagrangian: f64::NEG_INFINITY,
            reduced: None,
            iterations: 0,
        }
    }
}

/// Which side of a model row an LP constraint row stands for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Side {
    /// `a·x = rhs` (zero cone).
    Eq,
    /// `a·x <= upper`.
    Up,
    /// `a·x >= lower`, written `-a·x <= -lower`.
    Lo,
}

/// One node's LP in clarabel's form: the free columns and the rows that can still bind.
struct Reduced {
    /// Model variable of each LP column.
    cols: Vec<usize>,
    /// Model row and side of each constraint row, equalities first.
    rows: Vec<(usize, Side)>,
    solver: DefaultSolver<f64>,
}

/// Relative size (to the largest) below which a Farkas coefficient pushing towards an infinite
/// bound is taken as zero (see [`LpWorker::farkas`]).
const FARKAS_DROP: f64 = 1e-8;

/// The least radius (times the largest finite bound magnitude, at least 1) within which a Farkas
/// ray with dropped coefficients must prove infeasibility (see [`LpWorker::farkas`]). A chosen
/// figure: the inverse of the IR checker's relative tolerance 1e-9.
const FARKAS_RADIUS: f64 = 1e9;

/// Largest reduced cost towards an infinite bound, relative to the largest cost, with which a
/// solved LP's objective still serves as its (padded) bound (see [`LpWorker::solve`]): clarabel's
/// own feasibility tolerance (1e-8, on residuals relative to the data's norms).
const FALLBACK_DUAL_TOL: f64 = 1e-8;

/// clarabel's feasibility and gap tolerances of [`LpWorker::solve_precise`] (default 1e-8).
const PRECISE_TOL: f64 = 1e-11;

/// The least iteration limit of [`LpWorker::solve_precise`].
const PRECISE_MAX_ITER: u32 = 200;

/// One thread's LP machinery: builds and solves the reduced relaxation of a node's box.
pub(crate) struct LpWorker<'p> {
    problem: &'p Problem,
    stop: Arc<AtomicBool>,
    deadline: Option<Instant>,
    max_iter: u32,
    /// Solve with [`PRECISE_TOL`] (see [`LpWorker::solve_precise`]).
    precise: bool,
    /// Refine the KKT solves (clarabel's iterative refinement): always for precise solves and
    /// pure LPs, and for the re-solve of an LP whose bound would otherwise rest on clarabel's
    /// objective (see [`LpWorker::solve`]).
    refine: bool,
    /// [`LpWorker::refined`]: refinement is never switched off again.
    refine_always: bool,
    /// LP solves so far.
    pub solves: u64,
    /// Interior-point iterations so far.
    pub iterations: u64,
    /// Seconds spent in clarabel so far (setup included).
    pub seconds: f64,
    /// Seconds spent building the reduced LPs and setting up clarabel.
    setup_seconds: f64,
    /// Solves that did not end `Solved`.
    pub failures: u64,
    /// Solves per clarabel status (debug statistics).
    statuses: [u64; 12],
    /// Infeasibility certificates that did not re-check.
    unverified: u64,
    /// LP columns and constraint rows summed over all solves (debug statistics).
    size: (u64, u64),
}

impl Drop for LpWorker<'_> {
    fn drop(&mut self) {
        if log::log_enabled!(log::Level::Debug) {
            let per = self.solves.max(1);
            log::debug!(
                "bnb lp worker: {} solves, {} iterations, {:.3} s ({:.3} s setup), {} not solved, \
                 statuses {:?}, {} unverified certificates, mean size {} columns x {} rows",
                self.solves,
                self.iterations,
                self.seconds,
                self.setup_seconds,
                self.failures,
                self.statuses,
                self.unverified,
                self.size.0 / per,
                self.size.1 / per,
            );
        }
    }
}

/// What [`LpWorker::build`] made of a box.
enum Built {
    /// An LP to solve.
    Lp(Box<Reduced>),
    /// Every variable is fixed: the box is this single point, which satisfies every row.
    Point,
    /// The box is empty, or a row is violated by every point of it.
    Empty,
}

impl<'p> LpWorker<'p> {
    /// A worker for `problem`; LPs stop when `stop` is set or at `deadline`.
    pub fn new(
        problem: &'p Problem,
        stop: Arc<AtomicBool>,
        deadline: Option<Instant>,
        max_iter: u32,
    ) -> Self {
        LpWorker {
            problem,
            stop,
            deadline,
            max_iter,
            precise: false,
            refine: problem.int_vars.is_empty(),
            refine_always: false,
            solves: 0,
            iterations: 0,
            seconds: 0.0,
            setup_seconds: 0.0,
            failures: 0,
            statuses: [0; 12],
            unverified: 0,
            size: (0, 0),
        }
    }

    /// This worker with clarabel's iterative refinement on for every solve (the root's LPs,
    /// whose points the cut separators and heuristics read).
    pub fn refined(mut self) -> Self {
        self.refine = true;
        self.refine_always = true;
        self
    }

    fn settings(&self) -> DefaultSettings<f64> {
        let default = DefaultSettings::<f64>::default();
        let (tol, max_iter) = if self.precise {
            (PRECISE_TOL, self.max_iter.max(PRECISE_MAX_ITER))
        } else {
            (default.tol_feas, self.max_iter)
        };
        DefaultSettings::<f64> {
            // Iterative refinement of the KKT solves (up to 10 steps each): off in the tree,
            // whose bounds are Lagrangian ones valid whatever the accuracy (docs/bnb.md has the
            // measurement); on where the solution's accuracy is the result — the precise solves
            // of completions, pure LPs, the root's cut loop, and a bound that cannot be a
            // Lagrangian one (see `solve`).
            iterative_refinement_enable: self.precise || self.refine,
            input_sparse_dropzeros: false,
            verbose: false,
            presolve_enable: false,
            max_iter,
            max_threads: 1,
            tol_feas: tol,
            tol_gap_abs: tol.min(default.tol_gap_abs),
            tol_gap_rel: tol.min(default.tol_gap_rel),
            ..default
        }
    }

    fn interrupted(&self) -> bool {
        self.stop.load(Ordering::Relaxed) || self.deadline.is_some_and(|t| Instant::now() >= t)
    }

    /// Builds the relaxation of the box `d` with objective `q` (internal form, one entry per model
    /// variable): fixed variables (`lb == ub`) become constants, a row side that no point of the
    /// box can violate (by its activity range over the box) is left out, and so is a row without
    /// free variables. Leaving rows out never weakens what is proven: every point of the box
    /// satisfies them, so the LP's optimum is the same, and the bounds and certificates are
    /// re-derived over the full rows (with multiplier zero on the rows left out).
    fn build(&mut self, d: &Domain, q: &[f64]) -> Result<Built, LpStatus> {
        let p = self.problem;
        if (0..p.n).any(|j| d.lb[j] > d.ub[j]) {
            return Ok(Built::Empty);
        }
        let mut col_of = vec![usize::MAX; p.n];
        let mut cols = Vec::new();
        for (j, slot) in col_of.iter_mut().enumerate() {
            if d.lb[j] < d.ub[j] {
                *slot = cols.len();
                cols.push(j);
            }
        }
        // Per row: the fixed part of the activity, and whether each side can bind.
        let mut eq_rows = Vec::new();
        let mut up_rows = Vec::new();
        let mut lo_rows = Vec::new();
        let mut fixed_act = vec![0.0; p.m];
        for (i, fixed_i) in fixed_act.iter_mut().enumerate() {
            let (mut fixed, mut lo_act, mut up_act, mut free) = (0.0, 0.0, 0.0, 0usize);
            let mut scale = 0.0f64;
            for (j, v) in p.row(i) {
                if col_of[j] == usize::MAX {
                    fixed += v * d.lb[j];
                    scale += (v * d.lb[j]).abs();
                } else {
                    free += 1;
                    let (a, b) = (v * d.lb[j], v * d.ub[j]);
                    lo_act += a.min(b);
                    up_act += a.max(b);
                }
            }
            *fixed_i = fixed;
            let (lo, up) = (p.row_lo[i], p.row_up[i]);
            if free == 0 {
                // A constant row: the box is empty if it is violated beyond rounding noise.
                let t = 1e-9 * (1.0 + scale + lo.abs().min(up.abs()));
                if (up.is_finite() && fixed > up + t) || (lo.is_finite() && fixed < lo - t) {
                    return Ok(Built::Empty);
                }
                continue;
            }
            if lo == up {
                eq_rows.push(i);
                continue;
            }
            if up.is_finite() && !within(fixed + up_act, up, Cmp::Less) {
                up_rows.push(i);
            }
            if lo.is_finite() && !within(fixed + lo_act, lo, Cmp::Greater) {
                lo_rows.push(i);
            }
        }
        if cols.is_empty() {
            return Ok(Built::Point);
        }
        let mut rows: Vec<(usize, Side)> =
            Vec::with_capacity(eq_rows.len() + up_rows.len() + lo_rows.len());
        rows.extend(eq_rows.iter().map(|&i| (i, Side::Eq)));
        rows.extend(up_rows.iter().map(|&i| (i, Side::Up)));
        rows.extend(lo_rows.iter().map(|&i| (i, Side::Lo)));
        let mut pos = vec![[usize::MAX; 3]; p.m];
        let mut b = Vec::with_capacity(rows.len() + 2 * cols.len());
        for (k, &(i, side)) in rows.iter().enumerate() {
            match side {
                Side::Eq => {
                    pos[i][0] = k;
                    b.push(p.row_up[i] - fixed_act[i]);
                }
                Side::Up => {
                    pos[i][1] = k;
                    b.push(p.row_up[i] - fixed_act[i]);
                }
                Side::Lo => {
                    pos[i][2] = k;
                    b.push(fixed_act[i] - p.row_lo[i]);
                }
            }
        }
        // Bound rows after the constraint rows: upper then lower side per free column.
        let mut bound_pos = vec![[usize::MAX; 2]; cols.len()];
        for (k, &j) in cols.iter().enumerate() {
            if d.ub[j].is_finite() {
                bound_pos[k][1] = b.len();
                b.push(d.ub[j]);
            }
            if d.lb[j].is_finite() {
                bound_pos[k][0] = b.len();
                b.push(-d.lb[j]);
            }
        }
        let m = b.len();
        let mut colptr = Vec::with_capacity(cols.len() + 1);
        let mut rowval = Vec::new();
        let mut nzval = Vec::new();
        let mut col: Vec<(usize, f64)> = Vec::new();
        colptr.push(0);
        for (k, &j) in cols.iter().enumerate() {
            col.clear();
            for (i, v) in p.col(j) {
                let [e, u, l] = pos[i];
                if e != usize::MAX {
                    col.push((e, v));
                }
                if u != usize::MAX {
                    col.push((u, v));
                }
                if l != usize::MAX {
                    col.push((l, -v));
                }
            }
            if bound_pos[k][1] != usize::MAX {
                col.push((bound_pos[k][1], 1.0));
            }
            if bound_pos[k][0] != usize::MAX {
                col.push((bound_pos[k][0], -1.0));
            }
            col.sort_unstable_by_key(|e| e.0);
            for &(r, v) in &col {
                rowval.push(r);
                nzval.push(v);
            }
            colptr.push(rowval.len());
        }
        let nc = cols.len();
        let a = CscMatrix::new(m, nc, colptr, rowval, nzval);
        let pm = CscMatrix::<f64>::zeros((nc, nc));
        let qr: Vec<f64> = cols.iter().map(|&j| q[j]).collect();
        let mut cones = Vec::new();
        if !eq_rows.is_empty() {
            cones.push(ZeroConeT(eq_rows.len()));
        }
        if m > eq_rows.len() {
            cones.push(NonnegativeConeT(m - eq_rows.len()));
        }
        let Ok(mut solver) = DefaultSolver::new(&pm, &qr, &a, &b, &cones, self.settings()) else {
            return Err(LpStatus::Failed);
        };
        let stop = Arc::clone(&self.stop);
        let deadline = self.deadline;
        solver.set_termination_callback(move |_info: &clarabel::solver::DefaultInfo<f64>| {
            stop.load(Ordering::Relaxed) || deadline.is_some_and(|d| Instant::now() >= d)
        });
        self.size.0 += nc as u64;
        self.size.1 += rows.len() as u64;
        Ok(Built::Lp(Box::new(Reduced { cols, rows, solver })))
    }

    /// Builds the relaxation of `d` with objective `q`, timing the setup; `Err` for an interrupted
    /// or failed setup.
    fn prepare(&mut self, d: &Domain, q: &[f64]) -> Result<Built, LpStatus> {
        if self.interrupted() {
            return Err(LpStatus::Aborted);
        }
        let t0 = Instant::now();
        let built = self.build(d, q);
        let dt = t0.elapsed().as_secs_f64();
        self.setup_seconds += dt;
        self.seconds += dt;
        built
    }

    /// The full vector of an LP point: the free columns' values and the fixed variables' values.
    fn expand(&self, red: &Reduced, d: &Domain, xr: &[f64]) -> Vec<f64> {
        let mut x = d.lb.clone();
        for (k, &j) in red.cols.iter().enumerate() {
            x[j] = xr[k];
        }
        x
    }

    /// Solves the relaxation of `d` with the objective `q` (internal form, one entry per variable)
    /// instead of the problem's, and returns its point if clarabel solved it (no bound: `q` is not
    /// the objective). Used by the feasibility pump.
    pub fn solve_point(&mut self, d: &Domain, q: Vec<f64>) -> Option<Vec<f64>> {
        match self.prepare(d, &q).ok()? {
            Built::Empty => None,
            Built::Point => Some(d.lb.clone()),
            Built::Lp(mut red) => {
                let status = self.run(&mut red);
                let x = matches!(status, SolverStatus::Solved | SolverStatus::AlmostSolved)
                    .then(|| self.expand(&red, d, &red.solver.solution.x))
                    .filter(|x| x.iter().all(|v| v.is_finite()));
                x
            }
        }
    }

    /// Runs a built solver and books its time, iterations and status.
    fn run(&mut self, red: &mut Reduced) -> SolverStatus {
        let t0 = Instant::now();
        red.solver.solve();
        self.seconds += t0.elapsed().as_secs_f64();
        self.solves += 1;
        let sol = &red.solver.solution;
        let status = sol.status;
        self.iterations += u64::from(sol.iterations);
        if !matches!(status, SolverStatus::Solved) {
            self.failures += 1;
        }
        self.statuses[(status as usize).min(11)] += 1;
        status
    }

    /// Like [`LpWorker::solve`], with clarabel's feasibility and gap tolerances at [`PRECISE_TOL`]
    /// instead of 1e-8 (and at least [`PRECISE_MAX_ITER`] iterations). For completing a solution
    /// whose first LP point failed the IR's checker: clarabel's tolerances are relative to the
    /// data's norms, so on LPs with right-hand sides of 1e3..1e5 its points violate rows by
    /// 1e-6..6e-5 (HiGHS's test LPs standata, shell, 80bau3b), above the checker's 1e-6.
    pub fn solve_precise(&mut self, d: &Domain) -> LpResult {
        self.precise = true;
        let r = self.solve(d);
        self.precise = false;
        r
    }

    /// Solves the LP relaxation over the box `d`.
    ///
    /// Without refinement, a solve whose Lagrangian bound is infinite (its bound would be
    /// clarabel's objective, padded) is solved again with refinement: that fallback is only as
    /// good as the solution's accuracy.
    pub fn solve(&mut self, d: &Domain) -> LpResult {
        let unverified = self.unverified;
        let r = self.solve_once(d);
        if r.status == LpStatus::Failed && self.unverified > unverified && !self.precise {
            // An infeasibility certificate that does not survive the exact re-check (its
            // coefficients on columns without bound are not small enough): the same LP at
            // tighter tolerances, with refinement, gives a cleaner ray or a solution.
            return self.solve_precise(d);
        }
        if !self.refine && r.status == LpStatus::Optimal && !r.lagrangian.is_finite() {
            self.refine = true;
            let again = self.solve_once(d);
            self.refine = self.refine_always;
            return again;
        }
        r
    }

    fn solve_once(&mut self, d: &Domain) -> LpResult {
        let p = self.problem;
        let mut red = match self.prepare(d, &p.c) {
            Ok(Built::Lp(red)) => red,
            Ok(Built::Empty) => return LpResult::nothing(LpStatus::Infeasible),
            Ok(Built::Point) => {
                // The single point of the box: its objective is exact, and so is the bound.
                let x = d.lb.clone();
                let obj = p.objective(&x);
                return LpResult {
                    status: LpStatus::Optimal,
                    x: Some(x),
                    obj,
                    bound: obj,
                    lagrangian: obj,
                    reduced: Some(p.c.clone()),
                    iterations: 0,
                };
            }
            Err(status) => return LpResult::nothing(status),
        };
        let status = self.run(&mut red);
        let sol = &red.solver.solution;
        let iterations = sol.iterations;
        let (obj, obj_dual) = (sol.obj_val, sol.obj_val_dual);
        let finite = sol.x.iter().chain(&sol.z).all(|v| v.is_finite());
        let mut res = match status {
            SolverStatus::Solved | SolverStatus::AlmostSolved if finite => {
                let x = self.expand(&red, d, &red.solver.solution.x);
                let y = self.row_multipliers(&red, &red.solver.solution.z);
                // clarabel's objective lacks the fixed variables' part.
                let fixed_part: f64 = (0..p.n)
                    .filter(|&j| d.lb[j] == d.ub[j])
                    .map(|j| p.c[j] * d.lb[j])
                    .sum();
                self.optimal(d, x, &y, obj + fixed_part, obj_dual + fixed_part)
            }
            SolverStatus::Solved | SolverStatus::AlmostSolved => {
                LpResult::nothing(LpStatus::Failed)
            }
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
                let y = self.row_multipliers(&red, &red.solver.solution.z);
                if self.farkas(d, &y) {
                    LpResult::nothing(LpStatus::Infeasible)
                } else {
                    self.unverified += 1;
                    LpResult::nothing(LpStatus::Failed)
                }
            }
            SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => {
                let mut dx = vec![0.0; p.n];
                for (k, &j) in red.cols.iter().enumerate() {
                    dx[j] = red.solver.solution.x[k];
                }
                if self.recession(d, &dx) {
                    LpResult::nothing(LpStatus::Unbounded)
                } else {
                    LpResult::nothing(LpStatus::Failed)
                }
            }
            SolverStatus::CallbackTerminated | SolverStatus::MaxTime => {
                LpResult::nothing(LpStatus::Aborted)
            }
            SolverStatus::MaxIterations
            | SolverStatus::NumericalError
            | SolverStatus::InsufficientProgress
            | SolverStatus::Unsolved => LpResult::nothing(LpStatus::Failed),
        };
        res.iterations = iterations;
        res
    }

    /// Multipliers `y` per model row (so that `r = c + Aᵀy`) from the constraint-row part of a
    /// dual vector `z` of the reduced LP (rows left out get zero), with the constant `-b·z` over
    /// the *model's* right-hand sides and the scale of its terms.
    fn row_multipliers(&self, red: &Reduced, z: &[f64]) -> Multipliers {
        let p = self.problem;
        let mut y = vec![0.0; p.m];
        let mut constant = 0.0;
        let mut scale = 0.0;
        for (&(i, side), &zk) in red.rows.iter().zip(z) {
            let (w, rhs) = match side {
                Side::Eq => (zk, p.row_up[i]),
                Side::Up => (zk.max(0.0), p.row_up[i]),
                Side::Lo => (-zk.max(0.0), p.row_lo[i]),
            };
            y[i] += w;
            constant -= w * rhs;
            scale += (w * rhs).abs();
        }
        Multipliers { y, constant, scale }
    }

    /// `min over the box of r·x` with `r = base + Aᵀy`; returns (value, r, scale of the terms).
    fn box_min(&self, d: &Domain, y: &[f64], base: Option<&[f64]>) -> (f64, Vec<f64>, f64) {
        let p = self.problem;
        let mut r: Vec<f64> = match base {
            Some(c) => c.to_vec(),
            None => vec![0.0; p.n],
        };
        for (j, rj) in r.iter_mut().enumerate() {
            for (i, v) in p.col(j) {
                *rj += v * y[i];
            }
        }
        let (total, scale) = min_over_box(d, &r);
        (total, r, scale)
    }

    fn optimal(
        &self,
        d: &Domain,
        x: Vec<f64>,
        m: &Multipliers,
        obj: f64,
        obj_dual: f64,
    ) -> LpResult {
        let p = self.problem;
        let (boxmin, r, _) = self.box_min(d, &m.y, Some(&p.c));
        let lag = m.constant + boxmin + p.offset;
        let objective = p.objective(&x);
        let bound = if lag.is_finite() {
            lag
        } else {
            // Tolerance-padded fallback (see the module docs), only where the multipliers are
            // dual feasible within clarabel's tolerance: the reduced costs pushing towards an
            // infinite bound (what makes the Lagrangian bound infinite) at most
            // FALLBACK_DUAL_TOL of the largest cost. HiGHS's greenbea, presolved, came back
            // `Solved` 0.13 % above its optimum with such reduced costs at 4e-8 of the largest
            // cost; perold's, 80bau3b's and test's, whose fallback bounds are right, are at most
            // 1.2e-9.
            let bad = (0..p.n)
                .filter(|&j| towards_infinity(d, j, r[j]))
                .map(|j| r[j].abs())
                .fold(0.0f64, f64::max);
            let cmax = p.c.iter().fold(1.0f64, |a, v| a.max(v.abs()));
            let raw = obj.min(obj_dual) + p.offset;
            let padded = if raw.is_finite() && bad <= FALLBACK_DUAL_TOL * cmax {
                raw - 1e-6 * (1.0 + raw.abs())
            } else {
                f64::NEG_INFINITY
            };
            // The dual projected off the columns whose reduced cost points towards an infinite
            // bound gives a Lagrangian bound within the Farkas check's radius.
            let projected = self
                .projected_multipliers(d, m, &r)
                .map_or(f64::NEG_INFINITY, |m2| {
                    self.lagrangian_within_radius(d, &m2)
                });
            if padded == f64::NEG_INFINITY && projected == f64::NEG_INFINITY {
                log::debug!(
                    "bnb lp: no bound; reduced cost {bad:e} towards an infinite bound (max |c| {cmax:e})"
                );
            }
            padded.max(projected)
        };
        LpResult {
            status: LpStatus::Optimal,
            x: Some(x),
            obj: objective,
            bound,
            lagrangian: if lag.is_finite() {
                lag
            } else {
                f64::NEG_INFINITY
            },
            reduced: Some(r),
            iterations: 0,
        }
    }

    /// Re-checks a Farkas ray given as row multipliers: `min over the box of (Aᵀy)·x - b·z > 0`
    /// proves infeasibility.
    ///
    /// An interior-point ray is approximate, so a column with an infinite bound can get a tiny
    /// coefficient `r_j` of the wrong sign (HiGHS's test LPs box1, ex72a, klein1: `|r_j|` about
    /// 1e-11 where `max |r| = 0.2`), which makes the minimum `-inf`. Such coefficients, at most
    /// [`FARKAS_DROP`] · `max |r|`, are then taken as 0: with `v > 0` the minimum without them and `e`
    /// the sum of their sizes, the ray proves that no point with `|x_j| < v / e` on those columns
    /// satisfies the rows. That is accepted as infeasibility when `v / e` is at least
    /// [`FARKAS_RADIUS`] (and `max(1, |finite bounds|)` times it), far beyond the magnitudes a
    /// model's solution can have within the checker's tolerances.
    ///
    /// A ray that fails is projected once ([`LpWorker::projected_multipliers`]) and checked again.
    fn farkas(&self, d: &Domain, m: &Multipliers) -> bool {
        self.farkas_once(d, m) || {
            let (_, r, _) = self.box_min(d, &m.y, None);
            self.projected_multipliers(d, m, &r)
                .is_some_and(|projected| self.farkas_once(d, &projected))
        }
    }

    /// The multipliers `m` (a Farkas ray, or a dual vector), whose coefficients `r` (`Aᵀy`, or
    /// `c + Aᵀy`) point towards infinite bounds on some columns, changed the least to make those
    /// coefficients zero: with `F` those columns and `S` the rows whose multiplier is nonzero (and
    /// the equations), `δ = M (MᵀM)⁻¹ (−r_F)` with `M = A[S, F]` is the least `δ` on `S` with
    /// `(Aᵀ(y + δ))_F = 0`. The new multipliers must keep the sides they use (a positive one an
    /// upper side, a negative one a lower side); the constant `-b·z` is recomputed from those
    /// sides. `None` when there is nothing to project, `F` has more than [`PROJECT_MAX_COLUMNS`]
    /// columns, `MᵀM` is singular, or a side is lost. Whatever it returns is only a candidate: the
    /// exact check (or bound) decides.
    fn projected_multipliers(&self, d: &Domain, m: &Multipliers, r: &[f64]) -> Option<Multipliers> {
        let p = self.problem;
        let cols: Vec<usize> = (0..p.n).filter(|&j| towards_infinity(d, j, r[j])).collect();
        if cols.is_empty() || cols.len() > PROJECT_MAX_COLUMNS {
            return None;
        }
        let in_s = |i: usize| m.y[i] != 0.0 || p.row_lo[i] == p.row_up[i];
        // Gram matrix G = MᵀM over the rows of S.
        let k = cols.len();
        let mut g = vec![vec![0.0; k]; k];
        let mut entries: Vec<Vec<(usize, f64)>> = Vec::with_capacity(k);
        for &j in &cols {
            entries.push(p.col(j).filter(|&(i, _)| in_s(i)).collect());
        }
        for a in 0..k {
            for b in a..k {
                let mut dot = 0.0;
                let (ea, eb) = (&entries[a], &entries[b]);
                let (mut x, mut y) = (0, 0);
                while x < ea.len() && y < eb.len() {
                    match ea[x].0.cmp(&eb[y].0) {
                        Cmp::Less => x += 1,
                        Cmp::Greater => y += 1,
                        Cmp::Equal => {
                            dot += ea[x].1 * eb[y].1;
                            x += 1;
                            y += 1;
                        }
                    }
                }
                g[a][b] = dot;
                g[b][a] = dot;
            }
        }
        let rhs: Vec<f64> = cols.iter().map(|&j| -r[j]).collect();
        let w = solve_dense(g, rhs)?;
        let mut y = m.y.clone();
        for (e, &wj) in entries.iter().zip(&w) {
            for &(i, v) in e {
                y[i] += v * wj;
            }
        }
        let (mut constant, mut scale) = (0.0, 0.0);
        for (i, &yi) in y.iter().enumerate() {
            if yi == 0.0 {
                continue;
            }
            let side = if yi > 0.0 { p.row_up[i] } else { p.row_lo[i] };
            if !side.is_finite() || !yi.is_finite() {
                return None;
            }
            constant -= yi * side;
            scale += (yi * side).abs();
        }
        Some(Multipliers { y, constant, scale })
    }

    /// The Lagrangian bound `-b·z + min over the box of (c + Aᵀy)·x + offset` of dual multipliers
    /// `m`, where reduced costs towards an infinite bound of at most [`FARKAS_DROP`] · `max |r|`
    /// count as `-|r_j| · R` with `R` = [`FARKAS_RADIUS`] · `max(1, |finite bounds|)`: a bound of
    /// every point within that radius on those columns, the convention of the Farkas check.
    /// `-inf` when a larger one is left.
    fn lagrangian_within_radius(&self, d: &Domain, m: &Multipliers) -> f64 {
        let p = self.problem;
        if m.y.iter().any(|v| !v.is_finite()) || !m.constant.is_finite() {
            return f64::NEG_INFINITY;
        }
        let (_, mut r, _) = self.box_min(d, &m.y, Some(&p.c));
        let Some((dropped, magnitude)) = drop_tiny_towards_infinity(d, &mut r) else {
            return f64::NEG_INFINITY;
        };
        let (total, _) = min_over_box(d, &r);
        m.constant + total + p.offset - dropped * FARKAS_RADIUS * magnitude
    }

    fn farkas_once(&self, d: &Domain, m: &Multipliers) -> bool {
        if m.y.iter().any(|v| !v.is_finite()) || !m.constant.is_finite() {
            return false;
        }
        let (boxmin, r, s2) = self.box_min(d, &m.y, None);
        let margin = |value: f64, s2: f64| {
            value.is_finite() && value > 1e-9 * (1.0 + m.scale + s2) && value > 0.0
        };
        let value = m.constant + boxmin;
        if value.is_finite() {
            return margin(value, s2);
        }
        let mut kept = r;
        let Some((dropped, magnitude)) = drop_tiny_towards_infinity(d, &mut kept) else {
            return false;
        };
        let (total, scale) = min_over_box(d, &kept);
        let value = m.constant + total;
        margin(value, scale) && value / dropped >= FARKAS_RADIUS * magnitude
    }

    /// Re-checks a recession direction `dx` (clarabel's dual-infeasibility certificate): `c·dx < 0`,
    /// `A dx` within the rows' recession cone and `dx` within the bounds' recession cone.
    fn recession(&self, d: &Domain, dx: &[f64]) -> bool {
        let p = self.problem;
        let norm = dx.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        if !norm.is_finite() || norm == 0.0 {
            return false;
        }
        let dir: Vec<f64> = dx.iter().map(|v| v / norm).collect();
        let tol = 1e-7;
        let cd: f64 = p.c.iter().zip(&dir).map(|(c, v)| c * v).sum();
        let cnorm = p.c.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        if cd >= -1e-6 * cnorm.max(1e-12) {
            return false;
        }
        for (j, &dj) in dir.iter().enumerate() {
            if (d.lb[j].is_finite() && dj < -tol) || (d.ub[j].is_finite() && dj > tol) {
                return false;
            }
        }
        for i in 0..p.m {
            let mut act = 0.0;
            let mut scale = 0.0f64;
            for (j, v) in p.row(i) {
                act += v * dir[j];
                scale = scale.max(v.abs());
            }
            let t = tol * scale.max(1.0);
            if (p.row_up[i].is_finite() && act > t) || (p.row_lo[i].is_finite() && act < -t) {
                return false;
            }
        }
        true
    }
}

/// Whether a coefficient `rj` of column `j` in `min over the box d` pushes it towards an infinite
/// bound (the minimum is then `-inf`): positive with no lower bound, negative with no upper one.
fn towards_infinity(d: &Domain, j: usize, rj: f64) -> bool {
    (rj > 0.0 && !d.lb[j].is_finite()) || (rj < 0.0 && !d.ub[j].is_finite())
}

/// Sets to zero the coefficients of `r` that push towards an infinite bound of the box `d` and are
/// at most [`FARKAS_DROP`] · `max |r|`; returns the sum of their sizes and `max(1, |b|)` over the
/// finite bounds `b` the other coefficients point to, or `None` when a larger such coefficient is
/// left (the minimum over the box is then `-inf` whatever the radius).
fn drop_tiny_towards_infinity(d: &Domain, r: &mut [f64]) -> Option<(f64, f64)> {
    let rmax = r.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let (mut dropped, mut magnitude) = (0.0, 1.0f64);
    for (j, rj) in r.iter_mut().enumerate() {
        if *rj == 0.0 {
            continue;
        }
        if !towards_infinity(d, j, *rj) {
            magnitude = magnitude.max(if *rj > 0.0 { d.lb[j] } else { d.ub[j] }.abs());
        } else if rj.abs() <= FARKAS_DROP * rmax {
            dropped += rj.abs();
            *rj = 0.0;
        } else {
            return None;
        }
    }
    Some((dropped, magnitude))
}

/// Most columns a Farkas ray or a dual is projected on (`LpWorker::projected_multipliers`): the projection solves a
/// dense system of that size.
const PROJECT_MAX_COLUMNS: usize = 64;

/// The solution of the dense system `g w = rhs` by Gaussian elimination with partial pivoting;
/// `None` when a pivot is below 1e-12 of the largest entry (singular for this purpose).
fn solve_dense(mut g: Vec<Vec<f64>>, mut rhs: Vec<f64>) -> Option<Vec<f64>> {
    let k = rhs.len();
    let big = g.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
    if big == 0.0 || !big.is_finite() {
        return None;
    }
    for c in 0..k {
        let piv = (c..k).max_by(|&a, &b| g[a][c].abs().total_cmp(&g[b][c].abs()))?;
        if g[piv][c].abs() <= 1e-12 * big {
            return None;
        }
        g.swap(c, piv);
        rhs.swap(c, piv);
        let (done, rest) = g.split_at_mut(c + 1);
        let pivot_row = &done[c];
        for (offset, row) in rest.iter_mut().enumerate() {
            let f = row[c] / pivot_row[c];
            if f != 0.0 {
                for (v, &pv) in row[c..].iter_mut().zip(&pivot_row[c..]) {
                    *v -= f * pv;
                }
                rhs[c + 1 + offset] -= f * rhs[c];
            }
        }
    }
    let mut w = vec![0.0; k];
    for c in (0..k).rev() {
        let tail: f64 = (c + 1..k).map(|j| g[c][j] * w[j]).sum();
        w[c] = (rhs[c] - tail) / g[c][c];
    }
    w.iter().all(|v| v.is_finite()).then_some(w)
}

/// `min over the box d of r·x` and the sum of its terms' sizes (a zero coefficient adds nothing,
/// also against an infinite bound).
fn min_over_box(d: &Domain, r: &[f64]) -> (f64, f64) {
    let mut total = 0.0;
    let mut scale = 0.0;
    for (j, &rj) in r.iter().enumerate() {
        if rj == 0.0 {
            continue;
        }
        let t = if rj > 0.0 { rj * d.lb[j] } else { rj * d.ub[j] };
        if t.is_nan() {
            continue;
        }
        total += t;
        scale += t.abs();
    }
    (total, scale)
}

/// Row multipliers of a dual vector, with `-b·z` and the scale of its terms.
struct Multipliers {
    y: Vec<f64>,
    constant: f64,
    scale: f64,
}

/// Whether the extreme activity `act` stays on the `side` of (or at) the row side `rhs`; `false` for
/// a NaN activity (an infinite bound times a zero), which never makes a row redundant.
fn within(act: f64, rhs: f64, side: Cmp) -> bool {
    matches!(act.partial_cmp(&rhs), Some(o) if o == side || o == Cmp::Equal)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dense_systems_are_solved_and_singular_ones_refused() {
        // 2a + b = 3, a + 3b + c = 5, b + 4c = 5: a = b = c = 1 (a pivot swap on the way).
        let g = vec![
            vec![0.0, 1.0, 4.0],
            vec![2.0, 1.0, 0.0],
            vec![1.0, 3.0, 1.0],
        ];
        let w = solve_dense(g, vec![5.0, 3.0, 5.0]).expect("regular");
        for v in w {
            assert!((v - 1.0).abs() < 1e-12, "{v}");
        }
        let singular = vec![vec![1.0, 2.0], vec![2.0, 4.0]];
        assert!(solve_dense(singular, vec![1.0, 2.0]).is_none());
        assert!(solve_dense(vec![vec![0.0]], vec![1.0]).is_none());
    }
}

//! LP relaxations in clarabel's standard form, re-solved per node by changing only `b`, with safe bounds.
//!
//! # Standard form
//!
//! clarabel solves `min q·x` s.t. `A x + s = b`, `s ∈ K`. The IR's rows become, in this order:
//! equality rows `a·x + s = rhs`, `s ∈ {0}` (one [`ZeroConeT`] block); then, for every other row,
//! `a·x + s = upper` and `-a·x + s = -lower` for its finite sides; then the variable bounds
//! `x_j + s = u_j` and `-x_j + s = -l_j` for finite sides (all in one [`NonnegativeConeT`] block).
//! Free sides get no row. The matrix and the cones are built once per *bound pattern* (which bound
//! sides are finite); a node changes only bound values through [`DefaultSolver::update_b`], which
//! needs `presolve_enable = false` (presolve may remove rows and then refuses data updates) and keeps
//! the symbolic factorisation and equilibration of the setup. Continuous variables keep the bound
//! pattern of the root; an integer variable whose infinite bound becomes finite at a node (general
//! integers branched on) switches to another pattern, and [`LpWorker`] keeps a small cache of solvers
//! per pattern.
//!
//! # Safe bounds
//!
//! clarabel's objective is only accurate to its tolerances, so it is never used as a bound by itself.
//! For any dual vector `z` (`z ≥ 0` on the nonnegative rows, free on the equality rows) and every
//! `x` in the node box that satisfies the rows, `c·x ≥ (c + Aᵀz)·x - b·z ≥ min over the box of
//! (c + Aᵀz)·x - b·z` (weak duality), where `A`, `b` are the *constraint* rows only; the minimum over
//! the box is separable and exact. This Lagrangian bound ([`LpResult::bound`]) is valid whatever the
//! accuracy of `z`; it is `-inf` when a reduced cost pushes towards an infinite bound. Only then, for a
//! `Solved`/`AlmostSolved` LP, the bound falls back to `min(primal, dual objective)` padded by
//! `1e-6 · (1 + |objective|)` (then [`LpResult::lagrangian`] is `-inf` and no reduced-cost fixing is
//! done). Infeasibility is accepted only through
//! a Farkas ray that we re-check over the node box ([`LpStatus::Infeasible`]); unboundedness only
//! through a re-checked recession direction ([`LpStatus::Unbounded`]). Everything else —
//! `MaxIterations`, `NumericalError`, `InsufficientProgress`, an unverified `Almost*Infeasible` — is
//! [`LpStatus::Failed`], which never prunes a node.

use super::domain::Domain;
use super::problem::Problem;
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSolver, IPSolver, SolverStatus,
    SupportedConeT::{NonnegativeConeT, ZeroConeT},
};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;

/// How many bound patterns (solver instances) one worker keeps.
const CACHE_SIZE: usize = 4;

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

/// Where each model row sits in clarabel's constraint block (built once per solve).
#[derive(Debug, Clone)]
pub(crate) struct LpLayout {
    /// Equality rows (model row indices).
    eq: Vec<usize>,
    /// Rows with a finite upper side (not equalities).
    up: Vec<usize>,
    /// Rows with a finite lower side (not equalities).
    lo: Vec<usize>,
    /// The constant part of `b` (constraint rows).
    b_rows: Vec<f64>,
    /// Per model row: (eq position, up position, lo position), `usize::MAX` if absent.
    pos: Vec<[usize; 3]>,
}

impl LpLayout {
    /// The layout of `problem`'s rows.
    pub fn new(p: &Problem) -> Self {
        let mut eq = Vec::new();
        let mut up = Vec::new();
        let mut lo = Vec::new();
        for i in 0..p.m {
            let (l, u) = (p.row_lo[i], p.row_up[i]);
            if l == u {
                eq.push(i);
            } else {
                if u.is_finite() {
                    up.push(i);
                }
                if l.is_finite() {
                    lo.push(i);
                }
            }
        }
        let mut pos = vec![[usize::MAX; 3]; p.m];
        let mut b_rows = Vec::with_capacity(eq.len() + up.len() + lo.len());
        for &i in &eq {
            pos[i][0] = b_rows.len();
            b_rows.push(p.row_up[i]);
        }
        for &i in &up {
            pos[i][1] = b_rows.len();
            b_rows.push(p.row_up[i]);
        }
        for &i in &lo {
            pos[i][2] = b_rows.len();
            b_rows.push(-p.row_lo[i]);
        }
        LpLayout {
            eq,
            up,
            lo,
            b_rows,
            pos,
        }
    }

    fn n_rows(&self) -> usize {
        self.b_rows.len()
    }
}

/// Which bound sides get a row: `pattern[2j]` lower, `pattern[2j + 1]` upper.
pub(crate) type Pattern = Vec<bool>;

struct Entry {
    pattern: Pattern,
    /// Bound rows in order: (variable, is upper).
    bound_rows: Vec<(usize, bool)>,
    solver: DefaultSolver<f64>,
    last_used: u64,
}

/// One thread's LP machinery: clarabel solvers per bound pattern, reused from node to node.
pub(crate) struct LpWorker<'p> {
    problem: &'p Problem,
    layout: &'p LpLayout,
    /// Finite sides of the root domain for continuous variables (they keep them at every node).
    root_pattern: &'p [bool],
    cache: Vec<Entry>,
    stop: Arc<AtomicBool>,
    deadline: Option<Instant>,
    clock: u64,
    max_iter: u32,
    /// LP solves so far.
    pub solves: u64,
    /// Interior-point iterations so far.
    pub iterations: u64,
    /// Seconds spent in clarabel so far.
    pub seconds: f64,
    /// Solves that did not end `Solved`.
    pub failures: u64,
    /// Solves per clarabel status (debug statistics).
    statuses: [u64; 12],
    /// Infeasibility certificates that did not re-check.
    unverified: u64,
}

impl Drop for LpWorker<'_> {
    fn drop(&mut self) {
        if std::env::var_os("RCCS_BNB_DEBUG").is_some() {
            eprintln!(
                "bnb lp worker: {} solves, {} iterations, {:.3} s, {} not solved, {} patterns, \
                 statuses {:?}, {} unverified certificates",
                self.solves,
                self.iterations,
                self.seconds,
                self.failures,
                self.cache.len(),
                self.statuses,
                self.unverified
            );
        }
    }
}

/// The bound pattern of the continuous variables, taken from a (root) domain.
pub(crate) fn root_pattern(p: &Problem, d: &Domain) -> Pattern {
    let mut pat = vec![false; 2 * p.n];
    for j in 0..p.n {
        pat[2 * j] = d.lb[j].is_finite();
        pat[2 * j + 1] = d.ub[j].is_finite();
    }
    pat
}

impl<'p> LpWorker<'p> {
    /// A worker without solvers yet; they are built on first use.
    pub fn new(
        problem: &'p Problem,
        layout: &'p LpLayout,
        root_pattern: &'p [bool],
        stop: Arc<AtomicBool>,
        deadline: Option<Instant>,
        max_iter: u32,
    ) -> Self {
        LpWorker {
            problem,
            layout,
            root_pattern,
            cache: Vec::new(),
            stop,
            deadline,
            clock: 0,
            max_iter,
            solves: 0,
            iterations: 0,
            seconds: 0.0,
            failures: 0,
            statuses: [0; 12],
            unverified: 0,
        }
    }

    fn pattern_of(&self, d: &Domain) -> Pattern {
        let p = self.problem;
        let mut pat = self.root_pattern.to_vec();
        for &j in &p.int_vars {
            pat[2 * j] = d.lb[j].is_finite();
            pat[2 * j + 1] = d.ub[j].is_finite();
        }
        for j in 0..p.n {
            // A continuous side kept from the root but infinite here cannot happen (bounds only
            // tighten); guard anyway.
            pat[2 * j] &= d.lb[j].is_finite();
            pat[2 * j + 1] &= d.ub[j].is_finite();
        }
        pat
    }

    fn settings(&self) -> DefaultSettings<f64> {
        DefaultSettings::<f64> {
            input_sparse_dropzeros: false,
            verbose: false,
            presolve_enable: false,
            max_iter: self.max_iter,
            max_threads: 1,
            ..DefaultSettings::default()
        }
    }

    fn build(&self, pattern: &Pattern, b: &[f64]) -> Option<Entry> {
        let p = self.problem;
        let lay = self.layout;
        let nr = lay.n_rows();
        let bound_rows = bound_rows_of(p.n, pattern);
        let m = nr + bound_rows.len();
        let mut bound_pos = vec![[usize::MAX; 2]; p.n];
        for (k, &(j, upper)) in bound_rows.iter().enumerate() {
            bound_pos[j][usize::from(upper)] = nr + k;
        }
        let mut colptr = Vec::with_capacity(p.n + 1);
        let mut rowval = Vec::new();
        let mut nzval = Vec::new();
        let mut col: Vec<(usize, f64)> = Vec::new();
        colptr.push(0);
        for (j, bpos) in bound_pos.iter().enumerate() {
            col.clear();
            for (i, v) in p.col(j) {
                let [e, u, l] = lay.pos[i];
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
            if bpos[1] != usize::MAX {
                col.push((bpos[1], 1.0));
            }
            if bpos[0] != usize::MAX {
                col.push((bpos[0], -1.0));
            }
            col.sort_unstable_by_key(|e| e.0);
            for &(r, v) in &col {
                rowval.push(r);
                nzval.push(v);
            }
            colptr.push(rowval.len());
        }
        let a = CscMatrix::new(m, p.n, colptr, rowval, nzval);
        let pm = CscMatrix::<f64>::zeros((p.n, p.n));
        let mut cones = Vec::new();
        if !lay.eq.is_empty() {
            cones.push(ZeroConeT(lay.eq.len()));
        }
        if m > lay.eq.len() {
            cones.push(NonnegativeConeT(m - lay.eq.len()));
        }
        let mut full_b = lay.b_rows.clone();
        full_b.extend_from_slice(&b[nr..]);
        let mut solver =
            DefaultSolver::new(&pm, &p.c, &a, &full_b, &cones, self.settings()).ok()?;
        let stop = Arc::clone(&self.stop);
        let deadline = self.deadline;
        solver.set_termination_callback(move |_info: &clarabel::solver::DefaultInfo<f64>| {
            stop.load(Ordering::Relaxed) || deadline.is_some_and(|d| Instant::now() >= d)
        });
        Some(Entry {
            pattern: pattern.clone(),
            bound_rows,
            solver,
            last_used: 0,
        })
    }

    /// Solves the LP relaxation over the box `d`.
    /// Finds (or builds) the solver of `d`'s bound pattern and loads `d`'s bounds into it.
    fn prepare(&mut self, d: &Domain) -> Result<usize, LpStatus> {
        if self.stop.load(Ordering::Relaxed) || self.deadline.is_some_and(|t| Instant::now() >= t) {
            return Err(LpStatus::Aborted);
        }
        let pattern = self.pattern_of(d);
        self.clock += 1;
        let idx = match self.cache.iter().position(|e| e.pattern == pattern) {
            Some(i) => i,
            None => {
                let b = self.b_for(&bound_rows_of(self.problem.n, &pattern), d);
                let Some(entry) = self.build(&pattern, &b) else {
                    return Err(LpStatus::Failed);
                };
                if self.cache.len() >= CACHE_SIZE {
                    if let Some((oldest, _)) = self
                        .cache
                        .iter()
                        .enumerate()
                        .min_by_key(|(_, e)| e.last_used)
                    {
                        self.cache.swap_remove(oldest);
                    }
                }
                self.cache.push(entry);
                self.cache.len() - 1
            }
        };
        let b = self.b_for(&self.cache[idx].bound_rows, d);
        let entry = &mut self.cache[idx];
        entry.last_used = self.clock;
        if entry.solver.update_b(&b).is_err() {
            return Err(LpStatus::Failed);
        }
        Ok(idx)
    }

    /// Solves the relaxation of `d` with the objective `q` (internal form, one entry per variable)
    /// instead of the problem's, and returns its point if clarabel solved it (no bound: `q` is not
    /// the objective). Used by the feasibility pump; the problem's objective is restored after.
    pub fn solve_point(&mut self, d: &Domain, q: Vec<f64>) -> Option<Vec<f64>> {
        let idx = self.prepare(d).ok()?;
        self.cache[idx].solver.update_q(&q).ok()?;
        let status = self.run(idx);
        let entry = &mut self.cache[idx];
        let x = matches!(status, SolverStatus::Solved | SolverStatus::AlmostSolved)
            .then(|| entry.solver.solution.x.clone())
            .filter(|x| x.iter().all(|v| v.is_finite()));
        // Restore the objective; if that fails the solver must not be used again.
        let problem = self.problem;
        if entry.solver.update_q(&problem.c).is_err() {
            self.cache.swap_remove(idx);
        }
        x
    }

    /// Runs the prepared solver `idx` and books its time, iterations and status.
    fn run(&mut self, idx: usize) -> SolverStatus {
        let t0 = Instant::now();
        self.cache[idx].solver.solve();
        self.seconds += t0.elapsed().as_secs_f64();
        self.solves += 1;
        let sol = &self.cache[idx].solver.solution;
        let status = sol.status;
        self.iterations += u64::from(sol.iterations);
        if !matches!(status, SolverStatus::Solved) {
            self.failures += 1;
        }
        self.statuses[(status as usize).min(11)] += 1;
        status
    }

    pub fn solve(&mut self, d: &Domain) -> LpResult {
        let idx = match self.prepare(d) {
            Ok(idx) => idx,
            Err(status) => return LpResult::nothing(status),
        };
        let status = self.run(idx);
        let sol = &self.cache[idx].solver.solution;
        let iterations = sol.iterations;
        let (obj, obj_dual) = (sol.obj_val, sol.obj_val_dual);
        let x = sol.x.clone();
        let z = sol.z.clone();
        let mut res = match status {
            SolverStatus::Solved | SolverStatus::AlmostSolved
                if x.iter().chain(&z).all(|v| v.is_finite()) =>
            {
                self.optimal(d, &x, &z, obj, obj_dual)
            }
            SolverStatus::Solved | SolverStatus::AlmostSolved => {
                LpResult::nothing(LpStatus::Failed)
            }
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
                if self.farkas(d, &z) {
                    LpResult::nothing(LpStatus::Infeasible)
                } else {
                    self.unverified += 1;
                    LpResult::nothing(LpStatus::Failed)
                }
            }
            SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => {
                if self.recession(d, &x) {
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

    fn b_for(&self, bound_rows: &[(usize, bool)], d: &Domain) -> Vec<f64> {
        let mut b = self.layout.b_rows.clone();
        b.extend(
            bound_rows
                .iter()
                .map(|&(j, upper)| if upper { d.ub[j] } else { -d.lb[j] }),
        );
        b
    }

    /// Multipliers `y` per model row (so that `r = c + Aᵀy`) and the constant `-b·z`.
    fn row_multipliers(&self, z: &[f64], ray: bool) -> (Vec<f64>, f64, f64) {
        let p = self.problem;
        let lay = self.layout;
        let mut y = vec![0.0; p.m];
        let mut constant = 0.0;
        let mut scale = 0.0;
        for &i in &lay.eq {
            let k = lay.pos[i][0];
            y[i] += z[k];
            constant -= z[k] * lay.b_rows[k];
            scale += (z[k] * lay.b_rows[k]).abs();
        }
        for &i in &lay.up {
            let k = lay.pos[i][1];
            let zk = z[k].max(0.0);
            y[i] += zk;
            constant -= zk * lay.b_rows[k];
            scale += (zk * lay.b_rows[k]).abs();
        }
        for &i in &lay.lo {
            let k = lay.pos[i][2];
            let zk = z[k].max(0.0);
            y[i] -= zk;
            constant -= zk * lay.b_rows[k];
            scale += (zk * lay.b_rows[k]).abs();
        }
        let _ = ray;
        (y, constant, scale)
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
        (total, r, scale)
    }

    fn optimal(&self, d: &Domain, x: &[f64], z: &[f64], obj: f64, obj_dual: f64) -> LpResult {
        let p = self.problem;
        let (y, constant, _) = self.row_multipliers(z, false);
        let (boxmin, r, _) = self.box_min(d, &y, Some(&p.c));
        let lag = constant + boxmin + p.offset;
        let objective = p.objective(x);
        let bound = if lag.is_finite() {
            lag
        } else {
            // Tolerance-padded fallback (see the module docs).
            let raw = obj.min(obj_dual) + p.offset;
            if raw.is_finite() {
                raw - 1e-6 * (1.0 + raw.abs())
            } else {
                f64::NEG_INFINITY
            }
        };
        LpResult {
            status: LpStatus::Optimal,
            x: Some(x.to_vec()),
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

    /// Re-checks a Farkas ray `z`: `min over the box of (Aᵀz)·x - b·z > 0` proves infeasibility.
    fn farkas(&self, d: &Domain, z: &[f64]) -> bool {
        if z.iter().any(|v| !v.is_finite()) {
            return false;
        }
        let (y, constant, s1) = self.row_multipliers(z, true);
        let (boxmin, _, s2) = self.box_min(d, &y, None);
        let value = constant + boxmin;
        value.is_finite() && value > 1e-9 * (1.0 + s1 + s2) && value > 0.0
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

fn bound_rows_of(n: usize, pattern: &Pattern) -> Vec<(usize, bool)> {
    let mut rows = Vec::new();
    for j in 0..n {
        if pattern[2 * j + 1] {
            rows.push((j, true));
        }
        if pattern[2 * j] {
            rows.push((j, false));
        }
    }
    rows
}

//! Presolve on the IR: a smaller, tighter model with the same optimal value, and the postsolve stack.
//!
//! | module       | concern |
//! |--------------|---------|
//! | `reductions` | the reductions, each on the working copy [`Work`] |
//! | `postsolve`  | the stack that maps a presolved solution back ([`Postsolve`]) |
//!
//! [`presolve`] copies the model into [`Work`] (rows and columns as entry lists, costs in the
//! minimisation sense) and applies reductions in rounds until a round changes nothing (in the
//! style of HiGHS's `HPresolve`, much reduced):
//!
//! - empty rows (checked, removed), singleton rows (turned into bounds), forcing rows (every
//!   variable at the bound its activity needs), row sides the bounds make redundant;
//! - fixed columns and empty columns (removed with their value); dual fixing of columns whose
//!   cost and rows all push one way (a weak form of dominated columns);
//! - bound tightening of integer columns from row activities, and coefficient tightening of
//!   binaries in one-sided rows (a coefficient larger than the row can use is reduced with the
//!   side, which keeps the integer points and shrinks the relaxation);
//! - doubleton equations and implied-free column singletons (the column is substituted out; a
//!   free column alone in an inequality first makes it an equation at the side its cost favours);
//! - parallel rows (merged into the tightest sides) and parallel columns (merged, split back by
//!   postsolve), set-packing rows dominated by another clique row.
//!
//! Every reduction keeps at least one optimal solution and maps every presolved solution to an
//! original one of the same objective ([`Postsolve::solution`]); infeasibility found by presolve
//! is infeasibility of the model. The branch-and-bound solves the presolved model and checks each
//! mapped-back solution against the original model with `rccs_ir::check` before it accepts it.

mod postsolve;
mod reductions;

pub(crate) use postsolve::Postsolve;

use postsolve::Step;
use rccs_ir::{MilpModel, ModelBuilder, Sense, VarId, VarKind};

/// Rounds of reductions at most.
const MAX_ROUNDS: usize = 50;

/// What the presolve did, for the log and the tests.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub(crate) struct Stats {
    pub rounds: usize,
    pub rows_removed: usize,
    pub cols_removed: usize,
    pub bounds_tightened: usize,
    pub coefs_tightened: usize,
    pub substituted: usize,
    pub parallel_rows: usize,
    pub parallel_cols: usize,
    pub dominated_rows: usize,
    pub dual_fixed: usize,
}

/// The outcome of [`presolve`].
#[derive(Debug, Clone)]
pub(crate) enum Presolved {
    /// The model has no feasible point.
    Infeasible,
    /// The presolved model and the way back.
    Reduced {
        model: Box<MilpModel>,
        postsolve: Postsolve,
        stats: Stats,
    },
}

/// The working copy of the model the reductions change.
#[derive(Debug, Clone)]
pub(crate) struct Work {
    /// Minimisation costs.
    pub c: Vec<f64>,
    /// Minimisation objective constant.
    pub offset: f64,
    pub lb: Vec<f64>,
    pub ub: Vec<f64>,
    pub kind: Vec<VarKind>,
    pub lo: Vec<f64>,
    pub up: Vec<f64>,
    /// Entries `(column, value)` of each row.
    pub rows: Vec<Vec<(usize, f64)>>,
    /// Entries `(row, value)` of each column.
    pub cols: Vec<Vec<(usize, f64)>>,
    pub row_alive: Vec<bool>,
    pub col_alive: Vec<bool>,
    pub steps: Vec<Step>,
    pub infeasible: bool,
    /// Why [`Work::infeasible`] was set: the reduction, the row or column and the amounts (logged
    /// at debug level).
    pub infeasible_reason: Option<String>,
    pub stats: Stats,
    /// Something changed in the current round.
    pub changed: bool,
}

impl Work {
    fn new(model: &MilpModel) -> Self {
        let sign = match model.objective().sense {
            Sense::Minimize => 1.0,
            Sense::Maximize => -1.0,
        };
        let n = model.num_vars();
        let m = model.num_rows();
        let mut lb = Vec::with_capacity(n);
        let mut ub = Vec::with_capacity(n);
        let mut kind = Vec::with_capacity(n);
        for v in model.vars() {
            kind.push(v.kind);
            if v.kind.is_integral() {
                lb.push((v.lower - 1e-9).ceil());
                ub.push((v.upper + 1e-9).floor());
            } else {
                lb.push(v.lower);
                ub.push(v.upper);
            }
        }
        let csr = model.csr();
        let mut rows = vec![Vec::new(); m];
        let mut cols = vec![Vec::new(); n];
        for (i, row) in rows.iter_mut().enumerate() {
            for k in csr.starts[i]..csr.starts[i + 1] {
                let (j, v) = (csr.indices[k], csr.values[k]);
                if v != 0.0 {
                    row.push((j, v));
                    cols[j].push((i, v));
                }
            }
        }
        Work {
            c: model
                .objective()
                .coefficients
                .iter()
                .map(|v| sign * v)
                .collect(),
            offset: sign * model.objective().constant,
            lb,
            ub,
            kind,
            lo: model.rows().iter().map(|r| r.lower).collect(),
            up: model.rows().iter().map(|r| r.upper).collect(),
            rows,
            cols,
            row_alive: vec![true; m],
            col_alive: vec![true; n],
            steps: Vec::new(),
            infeasible: false,
            infeasible_reason: None,
            stats: Stats::default(),
            changed: false,
        }
    }

    /// True for an integer (or binary) column.
    pub fn integer(&self, j: usize) -> bool {
        self.kind[j].is_integral()
    }

    /// True for a column with domain `{0, 1}`.
    pub fn binary(&self, j: usize) -> bool {
        self.integer(j) && self.lb[j] == 0.0 && self.ub[j] == 1.0
    }

    /// Removes row `i` from the columns' entry lists.
    pub fn remove_row(&mut self, i: usize) {
        if !self.row_alive[i] {
            return;
        }
        self.row_alive[i] = false;
        for &(j, _) in &self.rows[i] {
            self.cols[j].retain(|e| e.0 != i);
        }
        self.rows[i].clear();
        self.stats.rows_removed += 1;
        self.changed = true;
    }

    /// Removes column `j` from the rows' entry lists (the caller has moved its contribution into
    /// the row sides and recorded the postsolve step).
    fn drop_col(&mut self, j: usize) {
        self.col_alive[j] = false;
        for &(i, _) in &self.cols[j] {
            self.rows[i].retain(|e| e.0 != j);
        }
        self.cols[j].clear();
        self.stats.cols_removed += 1;
        self.changed = true;
    }

    /// Fixes column `j` at `value` and removes it.
    pub fn fix_col(&mut self, j: usize, value: f64) {
        if !self.col_alive[j] {
            return;
        }
        for &(i, v) in &self.cols[j] {
            self.lo[i] -= v * value;
            self.up[i] -= v * value;
        }
        self.offset += self.c[j] * value;
        self.c[j] = 0.0;
        self.steps.push(Step::Fixed { col: j, value });
        self.drop_col(j);
    }

    /// Sets the coefficient of column `j` in row `i` (0 removes the entry).
    pub fn set_coef(&mut self, i: usize, j: usize, v: f64) {
        let in_row = self.rows[i].iter().position(|e| e.0 == j);
        let in_col = self.cols[j].iter().position(|e| e.0 == i);
        if v == 0.0 {
            if let Some(k) = in_row {
                self.rows[i].swap_remove(k);
            }
            if let Some(k) = in_col {
                self.cols[j].swap_remove(k);
            }
        } else {
            match in_row {
                Some(k) => self.rows[i][k].1 = v,
                None => self.rows[i].push((j, v)),
            }
            match in_col {
                Some(k) => self.cols[j][k].1 = v,
                None => self.cols[j].push((i, v)),
            }
        }
        self.changed = true;
    }

    /// Substitutes `x_j = constant + Σ terms` into every row but `row` and the objective, removes
    /// `row` and column `j`, and records the step.
    pub fn substitute(&mut self, j: usize, row: usize, constant: f64, terms: &[(usize, f64)]) {
        let entries: Vec<(usize, f64)> = self.cols[j].clone();
        for (i, a) in entries {
            if i == row {
                continue;
            }
            self.lo[i] -= a * constant;
            self.up[i] -= a * constant;
            for &(k, t) in terms {
                let old = self.rows[i].iter().find(|e| e.0 == k).map_or(0.0, |e| e.1);
                let new = old + a * t;
                // Cancellation to rounding noise removes the entry.
                let v = if new.abs() <= 1e-12 * (old.abs() + (a * t).abs()) {
                    0.0
                } else {
                    new
                };
                self.set_coef(i, k, v);
            }
        }
        self.offset += self.c[j] * constant;
        for &(k, t) in terms {
            self.c[k] += self.c[j] * t;
        }
        self.c[j] = 0.0;
        self.steps.push(Step::Substituted {
            col: j,
            constant,
            terms: terms.to_vec(),
        });
        self.remove_row(row);
        self.drop_col(j);
        self.stats.substituted += 1;
    }

    /// Activity range of row `i` over the bounds: `(min, max, number of -inf terms in min, number
    /// of +inf terms in max)`.
    pub fn activity(&self, i: usize) -> (f64, f64, usize, usize) {
        let (mut min, mut max, mut min_inf, mut max_inf) = (0.0, 0.0, 0, 0);
        for &(j, a) in &self.rows[i] {
            let (l, u) = if a > 0.0 {
                (a * self.lb[j], a * self.ub[j])
            } else {
                (a * self.ub[j], a * self.lb[j])
            };
            if l.is_finite() {
                min += l;
            } else {
                min_inf += 1;
            }
            if u.is_finite() {
                max += u;
            } else {
                max_inf += 1;
            }
        }
        (min, max, min_inf, max_inf)
    }

    /// Tightens the bounds of column `j` to `[l, u]` (within the current ones); an empty domain
    /// marks the model infeasible.
    pub fn tighten(&mut self, j: usize, l: f64, u: f64) {
        let (mut l, mut u) = (l, u);
        if self.integer(j) {
            l = (l - 1e-6 - 1e-9 * l.abs()).ceil();
            u = (u + 1e-6 + 1e-9 * u.abs()).floor();
        }
        let mut moved = false;
        if l > self.lb[j] {
            self.lb[j] = l;
            moved = true;
        }
        if u < self.ub[j] {
            self.ub[j] = u;
            moved = true;
        }
        if moved {
            self.stats.bounds_tightened += 1;
            self.changed = true;
        }
        self.settle_crossed_bounds(j);
    }

    /// Column `j`'s bounds, if crossed: within [`reductions::INFEAS_TOL`] (a continuous column)
    /// they become their middle point; beyond it, or on an integer column, the model is
    /// infeasible.
    fn settle_crossed_bounds(&mut self, j: usize) {
        let (lb, ub) = (self.lb[j], self.ub[j]);
        if lb <= ub {
            return;
        }
        if self.integer(j) || lb - ub > reductions::INFEAS_TOL * ub.abs().max(1.0) {
            self.mark_infeasible(|| format!("column {j}: bounds [{lb:e}, {ub:e}] empty"));
        } else {
            let mid = 0.5 * (lb + ub);
            self.lb[j] = mid;
            self.ub[j] = mid;
        }
    }

    /// Marks the model infeasible; `why` names the reduction's row or column and amounts.
    pub fn mark_infeasible(&mut self, why: impl FnOnce() -> String) {
        if !self.infeasible {
            self.infeasible = true;
            self.infeasible_reason = Some(why());
        }
    }

    /// The presolved model (kept rows and columns, with the original names) and the map back.
    fn finish(self, model: &MilpModel) -> (MilpModel, Postsolve) {
        let sign = match model.objective().sense {
            Sense::Minimize => 1.0,
            Sense::Maximize => -1.0,
        };
        let mut b = ModelBuilder::new(model.name());
        let f = b.family("presolved");
        let mut pos = vec![usize::MAX; self.lb.len()];
        let mut kept = Vec::new();
        for (j, v) in model.vars().iter().enumerate() {
            if !self.col_alive[j] {
                continue;
            }
            pos[j] = kept.len();
            kept.push(j);
            b.add_var(v.name.clone(), self.lb[j], self.ub[j], self.kind[j], f);
        }
        for (i, r) in model.rows().iter().enumerate() {
            if !self.row_alive[i] || self.rows[i].is_empty() {
                continue;
            }
            let mut entries: Vec<(VarId, f64)> = self.rows[i]
                .iter()
                .map(|&(j, v)| (VarId(pos[j]), v))
                .collect();
            entries.sort_by_key(|e| e.0 .0);
            b.add_row(r.name.clone(), f, &entries, self.lo[i], self.up[i]);
        }
        let obj: Vec<(VarId, f64)> = kept
            .iter()
            .enumerate()
            .filter(|(_, &j)| self.c[j] != 0.0)
            .map(|(k, &j)| (VarId(k), sign * self.c[j]))
            .collect();
        b.set_objective(model.objective().sense, &obj, sign * self.offset);
        let reduced = b
            .build()
            .expect("the presolved model keeps valid names, bounds and entries");
        let postsolve = Postsolve {
            n: model.num_vars(),
            kept,
            steps: self.steps,
        };
        (reduced, postsolve)
    }
}

/// Presolves `model` (see the module docs).
pub(crate) fn presolve(model: &MilpModel) -> Presolved {
    let mut w = Work::new(model);
    let infeasible = |w: &Work, when: &str| {
        log::debug!(
            "bnb presolve: infeasible {when}: {}",
            w.infeasible_reason
                .as_deref()
                .unwrap_or("no reason recorded")
        );
        Presolved::Infeasible
    };
    for j in 0..w.lb.len() {
        w.settle_crossed_bounds(j);
    }
    if w.infeasible {
        return infeasible(&w, "in the model's bounds");
    }
    for round in 0..MAX_ROUNDS {
        w.changed = false;
        w.stats.rounds = round + 1;
        reductions::round(&mut w);
        if w.infeasible {
            return infeasible(&w, &format!("in round {}", round + 1));
        }
        if !w.changed {
            break;
        }
    }
    // Rows emptied by the last round's reductions: checked like the empty rows of a round.
    for i in 0..w.rows.len() {
        if w.row_alive[i] && w.rows[i].is_empty() {
            let t = |s: f64| 1e-6 * s.abs().max(1.0);
            if w.up[i] < -t(w.up[i]) || w.lo[i] > t(w.lo[i]) {
                log::debug!(
                    "bnb presolve: infeasible: emptied row {i}'s sides [{:e}, {:e}]",
                    w.lo[i],
                    w.up[i]
                );
                return Presolved::Infeasible;
            }
        }
    }
    let stats = w.stats;
    let (model, postsolve) = w.finish(model);
    Presolved::Reduced {
        model: Box::new(model),
        postsolve,
        stats,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use rccs_ir::check::{check_solution, Tolerances};

    /// Optimal objective (model sense) and one optimal point of a pure-integer model with finite
    /// bounds, by enumeration; `None` when infeasible.
    fn enumerate(model: &MilpModel) -> Option<(f64, Vec<f64>)> {
        let tol = Tolerances::default();
        let n = model.num_vars();
        let lb: Vec<f64> = model.vars().iter().map(|v| v.lower.ceil()).collect();
        let ub: Vec<f64> = model.vars().iter().map(|v| v.upper.floor()).collect();
        let sign = match model.objective().sense {
            Sense::Minimize => 1.0,
            Sense::Maximize => -1.0,
        };
        let mut x = lb.clone();
        let mut best: Option<(f64, Vec<f64>)> = None;
        loop {
            if check_solution(model, &x, &tol).is_feasible(&tol) {
                let v = model.objective_value(&x);
                if best.as_ref().is_none_or(|b| sign * v < sign * b.0 - 1e-9) {
                    best = Some((v, x.clone()));
                }
            }
            let mut k = 0;
            loop {
                if k == n {
                    return best;
                }
                if x[k] < ub[k] {
                    x[k] += 1.0;
                    break;
                }
                x[k] = lb[k];
                k += 1;
            }
        }
    }

    /// The presolved model, its postsolve and statistics of a model presolve must not call
    /// infeasible.
    fn reduced(model: &MilpModel) -> (MilpModel, Postsolve, Stats) {
        match presolve(model) {
            Presolved::Reduced {
                model,
                postsolve,
                stats,
            } => (*model, postsolve, stats),
            Presolved::Infeasible => panic!("presolve called a feasible model infeasible"),
        }
    }

    /// A random small pure-integer model: `(bounds, rows as (coefficients, lo, up), costs, max)`.
    type Spec = (Vec<(i32, i32)>, Vec<(Vec<i32>, f64, f64)>, Vec<i32>, bool);

    fn build(spec: &Spec) -> MilpModel {
        let (bounds, rows, costs, maximize) = spec;
        let mut b = ModelBuilder::new("random");
        let f = b.family("f");
        let vars: Vec<VarId> = bounds
            .iter()
            .enumerate()
            .map(|(j, &(l, w))| {
                let kind = if l == 0 && w == 1 {
                    VarKind::Binary
                } else {
                    VarKind::Integer
                };
                b.add_var(format!("x{j}"), f64::from(l), f64::from(l + w), kind, f)
            })
            .collect();
        for (i, (a, lo, up)) in rows.iter().enumerate() {
            let entries: Vec<(VarId, f64)> = vars
                .iter()
                .zip(a)
                .filter(|(_, &v)| v != 0)
                .map(|(&x, &v)| (x, f64::from(v)))
                .collect();
            b.add_row(format!("r{i}"), f, &entries, *lo, *up);
        }
        let obj: Vec<(VarId, f64)> = vars
            .iter()
            .zip(costs)
            .map(|(&x, &c)| (x, f64::from(c)))
            .collect();
        let sense = if *maximize {
            Sense::Maximize
        } else {
            Sense::Minimize
        };
        b.set_objective(sense, &obj, 1.5);
        b.build().expect("valid random model")
    }

    fn spec() -> impl Strategy<Value = Spec> {
        (2usize..=5, 1usize..=5).prop_flat_map(|(n, m)| {
            let bounds = prop::collection::vec((-1i32..=1, 0i32..=3), n);
            // Coefficients from a set that makes set-packing, parallel and doubleton rows likely.
            let coef = prop::sample::select(vec![0, 0, 1, 1, -1, 2, 3, -2, 5]);
            let row = (
                prop::collection::vec(coef, n),
                -4i32..=4,
                0i32..=4,
                0u8..4,
                any::<bool>(),
            );
            let rows = prop::collection::vec(row, m).prop_map(|rows| {
                let mut out: Vec<(Vec<i32>, f64, f64)> = Vec::new();
                for (a, lo, w, kind, dup) in rows {
                    let (lo, up) = (f64::from(lo), f64::from(lo + w));
                    let (l, u) = match kind {
                        0 => (f64::NEG_INFINITY, up),
                        1 => (lo, f64::INFINITY),
                        2 => (lo, lo),
                        _ => (lo, up),
                    };
                    if dup {
                        // A parallel copy (scaled by 2) with its own sides.
                        let a2: Vec<i32> = a.iter().map(|v| 2 * v).collect();
                        out.push((a2, 2.0 * l - 2.0, 2.0 * u));
                    }
                    out.push((a, l, u));
                }
                out
            });
            (
                bounds,
                rows,
                prop::collection::vec(-3i32..=3, n),
                any::<bool>(),
            )
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 400, .. ProptestConfig::default() })]

        /// Presolve keeps the optimal value and status, and every optimal point of the presolved
        /// model maps back to a feasible point of the original with the same objective.
        #[test]
        fn presolve_keeps_the_optimum(spec in spec()) {
            let model = build(&spec);
            let expected = enumerate(&model);
            match presolve(&model) {
                Presolved::Infeasible => prop_assert!(expected.is_none(), "presolve said infeasible, optimum {expected:?}"),
                Presolved::Reduced { model: reduced, postsolve, .. } => {
                    let got = enumerate(&reduced);
                    match (&expected, &got) {
                        (None, None) => {}
                        (Some((e, _)), Some((g, y))) => {
                            prop_assert!((e - g).abs() <= 1e-9 * e.abs().max(1.0), "optimum {e}, presolved {g}");
                            let x = postsolve.solution(y);
                            let tol = Tolerances::default();
                            let check = check_solution(&model, &x, &tol);
                            prop_assert!(check.is_feasible(&tol), "mapped-back point {x:?} infeasible: {check}");
                            let v = model.objective_value(&x);
                            prop_assert!((v - e).abs() <= 1e-9 * e.abs().max(1.0), "mapped-back objective {v}, optimum {e}");
                        }
                        _ => prop_assert!(false, "optimum {expected:?}, presolved {got:?}"),
                    }
                }
            }
        }
    }

    #[test]
    fn coefficient_tightening_shrinks_a_big_coefficient() {
        // 10·b + x ≤ 12 with x ∈ [0, 5] integer: at b = 0 the row is slack (5 < 12), so the
        // coefficient drops to 10 − 7 = 3 with the side 12 − 7 = 5: 3·b + x ≤ 5.
        let mut m = ModelBuilder::new("coef");
        let f = m.family("f");
        let b = m.add_var("b", 0.0, 1.0, VarKind::Binary, f);
        let x = m.add_var("x", 0.0, 5.0, VarKind::Integer, f);
        m.add_row("r", f, &[(b, 10.0), (x, 1.0)], f64::NEG_INFINITY, 12.0);
        m.set_objective(Sense::Maximize, &[(b, 1.0), (x, 1.0)], 0.0);
        let model = m.build().expect("valid");
        let (r, _, stats) = reduced(&model);
        assert_eq!(stats.coefs_tightened, 1);
        assert_eq!(r.rows()[0].upper, 5.0);
        assert_eq!(r.csr().values, vec![3.0, 1.0]);
    }

    #[test]
    fn dual_bound_strengthening_caps_a_column_its_cost_pushes_down() {
        // min x + y + 5·z with x integer in [0, 10]: the only row that stops x from moving down,
        // x + y + z ≥ 3 (y, z binaries), holds for every x ≥ 3 whatever y and z are, so a point
        // with x > 3 can lower x to 3 and stay feasible at no higher cost: x ≤ 3. The upper side
        // of x − 2·w ≤ 9 (w integer in [0, 4]) does not lock x downwards.
        let mut m = ModelBuilder::new("dual-bound");
        let f = m.family("f");
        let x = m.add_var("x", 0.0, 10.0, VarKind::Integer, f);
        let y = m.add_var("y", 0.0, 1.0, VarKind::Binary, f);
        let z = m.add_var("z", 0.0, 1.0, VarKind::Binary, f);
        let w = m.add_var("w", 0.0, 4.0, VarKind::Integer, f);
        m.add_row(
            "cover",
            f,
            &[(x, 1.0), (y, 1.0), (z, 1.0)],
            3.0,
            f64::INFINITY,
        );
        m.add_row("link", f, &[(x, 1.0), (w, -2.0)], f64::NEG_INFINITY, 9.0);
        m.set_objective(
            Sense::Minimize,
            &[(x, 1.0), (y, 1.0), (z, 5.0), (w, 1.0)],
            0.0,
        );
        let model = m.build().expect("valid");
        let stats = match presolve(&model) {
            Presolved::Reduced {
                model: r, stats, ..
            } => {
                let v = r.vars().iter().find(|v| v.name == "x").expect("x stays");
                assert!(v.upper <= 3.0, "x ≤ {} after presolve", v.upper);
                stats
            }
            _ => panic!("feasible"),
        };
        assert!(stats.dual_fixed >= 1, "{stats:?}");
    }

    #[test]
    fn a_doubleton_equation_substitutes_a_continuous_column() {
        // y = 2 − x (x + y = 2), y ∈ [0, 1.5] continuous, x integer in [0, 3]: y goes, x ∈ [1, 2].
        let mut m = ModelBuilder::new("doubleton");
        let f = m.family("f");
        let x = m.add_var("x", 0.0, 3.0, VarKind::Integer, f);
        let y = m.add_var("y", 0.0, 1.5, VarKind::Continuous, f);
        m.add_row("eq", f, &[(x, 1.0), (y, 1.0)], 2.0, 2.0);
        m.add_row("other", f, &[(x, 1.0), (y, 3.0)], f64::NEG_INFINITY, 4.0);
        m.set_objective(Sense::Minimize, &[(x, 1.0), (y, 2.0)], 0.0);
        let model = m.build().expect("valid");
        let (r, postsolve, stats) = reduced(&model);
        assert!(stats.substituted >= 1, "{stats:?}");
        assert!(r.num_vars() <= 1);
        // The presolved optimum maps back: x = 2, y = 0 (cost 2) beats x = 1, y = 1 (cost 3).
        let best = enumerate(&r).expect("feasible");
        let full = postsolve.solution(&best.1);
        assert_eq!(full, vec![2.0, 0.0]);
        assert!((model.objective_value(&full) - 2.0).abs() < 1e-12);
    }

    #[test]
    fn a_free_column_alone_in_an_inequality_is_substituted_at_its_tight_side() {
        // min y − x over y free and x ∈ [0, 4] integer with y − 2x ≥ −3: y's cost pushes it down
        // to the row's lower side, y = 2x − 3, so the objective is x − 3, least at x = 0, y = −3.
        // No other reduction applies (the row and the costs pull x and y both ways), and only
        // equations were solved for their free columns before: y stayed, a free column that
        // left the node LPs without a Lagrangian bound (seed 609 of scripts/random-milps.py had
        // one in an equation, seed 210 in an inequality).
        let mut m = ModelBuilder::new("free-singleton");
        let f = m.family("f");
        let y = m.add_var(
            "y",
            f64::NEG_INFINITY,
            f64::INFINITY,
            VarKind::Continuous,
            f,
        );
        let x = m.add_var("x", 0.0, 4.0, VarKind::Integer, f);
        m.add_row("free-row", f, &[(y, 1.0), (x, -2.0)], -3.0, f64::INFINITY);
        m.set_objective(Sense::Minimize, &[(y, 1.0), (x, -1.0)], 0.0);
        let model = m.build().expect("valid");
        let (r, postsolve, stats) = reduced(&model);
        assert!(stats.substituted >= 1, "{stats:?}");
        assert!(r
            .vars()
            .iter()
            .all(|v| v.lower.is_finite() && v.upper.is_finite()));
        let best = enumerate(&r).expect("feasible");
        let full = postsolve.solution(&best.1);
        assert!((full[0] + 3.0).abs() < 1e-12 && full[1] == 0.0, "{full:?}");
        assert!((model.objective_value(&full) + 3.0).abs() < 1e-12);
        // The side follows the cost; a cost towards an infinite side leaves the row alone.
        use super::reductions::tight_side_for_free_singleton as side;
        assert_eq!(side(1.0, 1.0, -3.0, f64::INFINITY), Some(-3.0));
        assert_eq!(side(-1.0, 1.0, -3.0, f64::INFINITY), None);
        assert_eq!(side(-1.0, -2.0, -3.0, 5.0), Some(-3.0));
        assert_eq!(side(1.0, -2.0, -3.0, 5.0), Some(5.0));
        assert_eq!(side(0.0, 1.0, f64::NEG_INFINITY, 5.0), Some(5.0));
    }

    #[test]
    fn bounds_crossed_by_rounding_are_a_point_not_an_infeasible_model() {
        // A receding window's start fixed from an interior-point solve: x's bounds implied by two
        // rows cross by 1.7e-9 (HiGHS's and the checker's tolerances accept it). Presolve used to
        // call that infeasible; it is the point x = 0.1103333330 within 1e-6, while bounds
        // crossed by 1e-4 stay infeasible.
        for (gap, feasible) in [(1.7e-9, true), (1e-4, false)] {
            let mut m = ModelBuilder::new("crossed");
            let f = m.family("f");
            let x = m.add_var("x", 0.0, 1.0, VarKind::Continuous, f);
            let b = m.add_var("b", 0.0, 1.0, VarKind::Binary, f);
            let at = 0.110333332;
            m.add_row("floor", f, &[(x, 2.0)], 2.0 * (at + gap), f64::INFINITY);
            m.add_row("ceiling", f, &[(x, 1.0)], f64::NEG_INFINITY, at);
            m.add_row("pick", f, &[(x, 1.0), (b, 1.0)], 1.0, f64::INFINITY);
            m.set_objective(Sense::Minimize, &[(b, 1.0)], 0.0);
            let model = m.build().expect("valid");
            match presolve(&model) {
                Presolved::Infeasible => assert!(!feasible, "gap {gap}: called infeasible"),
                Presolved::Reduced {
                    model: r,
                    postsolve,
                    ..
                } => {
                    assert!(feasible, "gap {gap}: not found infeasible");
                    let best = enumerate(&r).expect("the presolved model is feasible");
                    let full = postsolve.solution(&best.1);
                    let tol = Tolerances::default();
                    assert!(
                        check_solution(&model, &full, &tol).is_feasible(&tol),
                        "{full:?}"
                    );
                    assert_eq!(full[1], 1.0);
                }
            }
        }
    }

    #[test]
    fn a_set_packing_row_inside_another_is_dropped() {
        let mut m = ModelBuilder::new("packing");
        let f = m.family("f");
        let b: Vec<VarId> = (0..3)
            .map(|i| m.add_var(format!("b{i}"), 0.0, 1.0, VarKind::Binary, f))
            .collect();
        m.add_row(
            "pair",
            f,
            &[(b[0], 1.0), (b[1], 1.0)],
            f64::NEG_INFINITY,
            1.0,
        );
        m.add_row(
            "triple",
            f,
            &[(b[0], 1.0), (b[1], 1.0), (b[2], 1.0)],
            f64::NEG_INFINITY,
            1.0,
        );
        m.set_objective(
            Sense::Maximize,
            &[(b[0], 2.0), (b[1], 3.0), (b[2], 1.0)],
            0.0,
        );
        let model = m.build().expect("valid");
        let (r, _, stats) = reduced(&model);
        assert_eq!(stats.dominated_rows, 1, "{stats:?}");
        assert_eq!(r.num_rows(), 1);
        assert_eq!(r.rows()[0].name, "triple");
    }
}

//! Per-node variable bounds, activity-based bound propagation on the rows, and reduced-cost fixing.
//!
//! A node stores only the bound changes made on the way from the root ([`BoundChange`]); its full
//! [`Domain`] is rebuilt from the root domain when the node is evaluated and then propagated:
//! for every row `lo <= a·x <= up` the minimum and maximum activity over the current box prove
//! the node infeasible (`min > up` or `max < lo`, beyond a tolerance) or tighten a variable's bound
//! by the residual activity of the others. Integer bounds are rounded (with [`INT_TOL`] slack);
//! continuous bounds are only tightened by a significant amount and padded outward, so that
//! propagation never cuts off a point the LP would accept within its tolerance.

use super::problem::{Problem, INT_TOL};

/// Feasibility tolerance of propagation (relative to `max(1, |rhs|)`).
const FEAS_TOL: f64 = 1e-6;

/// One bound change on the way from the root to a node: the new bounds of `var`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct BoundChange {
    /// Variable index.
    pub var: usize,
    /// New lower bound.
    pub lower: f64,
    /// New upper bound.
    pub upper: f64,
}

/// The bounds of every variable at one node.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Domain {
    /// Lower bounds.
    pub lb: Vec<f64>,
    /// Upper bounds.
    pub ub: Vec<f64>,
}

impl Domain {
    /// The problem's own bounds.
    pub fn root(problem: &Problem) -> Self {
        Domain {
            lb: problem.lb.clone(),
            ub: problem.ub.clone(),
        }
    }

    /// Applies bound changes (intersecting with the current bounds).
    pub fn apply(&mut self, changes: &[BoundChange]) {
        for ch in changes {
            self.lb[ch.var] = self.lb[ch.var].max(ch.lower);
            self.ub[ch.var] = self.ub[ch.var].min(ch.upper);
        }
    }

    /// True when every integer variable is fixed.
    pub fn integers_fixed(&self, problem: &Problem) -> bool {
        problem.int_vars.iter().all(|&j| self.lb[j] == self.ub[j])
    }

    /// True when some bound is crossed.
    pub fn is_empty(&self) -> bool {
        self.lb.iter().zip(&self.ub).any(|(l, u)| l > u)
    }

    /// This box with variable `j` fixed to `value` and the fixing propagated from `j`'s rows
    /// (see [`propagate_from`]), or `None` when propagation refutes it.
    pub fn fixed(&self, problem: &Problem, j: usize, value: f64, budget: usize) -> Option<Domain> {
        let mut trial = self.clone();
        trial.lb[j] = value;
        trial.ub[j] = value;
        propagate_from(problem, &mut trial, &[j], budget).then_some(trial)
    }
}

/// Activity bounds of one row: finite parts and counts of infinite contributions.
#[derive(Debug, Clone, Copy, Default)]
struct Activity {
    min: f64,
    max: f64,
    min_inf: usize,
    max_inf: usize,
}

fn activity(problem: &Problem, d: &Domain, i: usize) -> Activity {
    let mut a = Activity::default();
    for (j, v) in problem.row(i) {
        let (lo, hi) = if v > 0.0 {
            (v * d.lb[j], v * d.ub[j])
        } else {
            (v * d.ub[j], v * d.lb[j])
        };
        if lo.is_finite() {
            a.min += lo;
        } else {
            a.min_inf += 1;
        }
        if hi.is_finite() {
            a.max += hi;
        } else {
            a.max_inf += 1;
        }
    }
    a
}

/// Bound propagation over the rows, with a work list of rows touched by changed variables.
///
/// Returns `false` when the domain is proven empty. `budget` caps the number of row visits.
pub(crate) fn propagate(problem: &Problem, d: &mut Domain, budget: usize) -> bool {
    let mut queued = vec![true; problem.m];
    let mut work: std::collections::VecDeque<usize> = (0..problem.m).collect();
    propagate_rows(problem, d, &mut work, &mut queued, budget)
}

/// Propagation starting from the rows of the variables in `vars` only.
pub(crate) fn propagate_from(
    problem: &Problem,
    d: &mut Domain,
    vars: &[usize],
    budget: usize,
) -> bool {
    let mut queued = vec![false; problem.m];
    let mut work = std::collections::VecDeque::new();
    for &j in vars {
        for (i, _) in problem.col(j) {
            if !queued[i] {
                queued[i] = true;
                work.push_back(i);
            }
        }
    }
    propagate_rows(problem, d, &mut work, &mut queued, budget)
}

fn propagate_rows(
    problem: &Problem,
    d: &mut Domain,
    work: &mut std::collections::VecDeque<usize>,
    queued: &mut [bool],
    budget: usize,
) -> bool {
    if d.is_empty() {
        return false;
    }
    let mut visits = 0usize;
    let mut changed: Vec<usize> = Vec::new();
    while let Some(i) = work.pop_front() {
        queued[i] = false;
        visits += 1;
        if visits > budget {
            break;
        }
        let (lo, up) = (problem.row_lo[i], problem.row_up[i]);
        let act = activity(problem, d, i);
        if act.min_inf == 0 && up.is_finite() && act.min > up + FEAS_TOL * up.abs().max(1.0) {
            return false;
        }
        if act.max_inf == 0 && lo.is_finite() && act.max < lo - FEAS_TOL * lo.abs().max(1.0) {
            return false;
        }
        changed.clear();
        for (j, v) in problem.row(i) {
            // Residual activity of the other entries.
            let (own_min, own_max) = if v > 0.0 {
                (v * d.lb[j], v * d.ub[j])
            } else {
                (v * d.ub[j], v * d.lb[j])
            };
            let rest_min = residual(act.min, act.min_inf, own_min);
            let rest_max = residual(act.max, act.max_inf, own_max);
            let mut new_lb = d.lb[j];
            let mut new_ub = d.ub[j];
            // v x_j <= up - rest_min and v x_j >= lo - rest_max.
            if up.is_finite() {
                if let Some(rm) = rest_min {
                    let t = (up - rm) / v;
                    if v > 0.0 {
                        new_ub = new_ub.min(t);
                    } else {
                        new_lb = new_lb.max(t);
                    }
                }
            }
            if lo.is_finite() {
                if let Some(rm) = rest_max {
                    let t = (lo - rm) / v;
                    if v > 0.0 {
                        new_lb = new_lb.max(t);
                    } else {
                        new_ub = new_ub.min(t);
                    }
                }
            }
            let (old_lb, old_ub) = (d.lb[j], d.ub[j]);
            if problem.integer[j] {
                new_lb = (new_lb - INT_TOL).ceil();
                new_ub = (new_ub + INT_TOL).floor();
            } else {
                // Only significant tightenings, padded outward against rounding.
                let min_step = 1e-3 * (old_ub - old_lb).clamp(1e-6, 1.0) + 1e-6;
                new_lb = if new_lb > old_lb + min_step {
                    new_lb - 1e-9 * new_lb.abs().max(1.0)
                } else {
                    old_lb
                };
                new_ub = if new_ub < old_ub - min_step {
                    new_ub + 1e-9 * new_ub.abs().max(1.0)
                } else {
                    old_ub
                };
            }
            let mut moved = false;
            if new_lb > old_lb {
                d.lb[j] = new_lb;
                moved = true;
            }
            if new_ub < old_ub {
                d.ub[j] = new_ub;
                moved = true;
            }
            if d.lb[j] > d.ub[j] {
                if problem.integer[j] || d.lb[j] > d.ub[j] + FEAS_TOL * d.ub[j].abs().max(1.0) {
                    return false;
                }
                let mid = 0.5 * (d.lb[j] + d.ub[j]);
                d.lb[j] = mid;
                d.ub[j] = mid;
            }
            if moved {
                changed.push(j);
            }
        }
        for &j in &changed {
            for (r, _) in problem.col(j) {
                if !queued[r] && r != i {
                    queued[r] = true;
                    work.push_back(r);
                }
            }
        }
    }
    true
}

/// Activity of a row without one entry whose contribution is `own` (`None` when still infinite).
fn residual(total: f64, infinite: usize, own: f64) -> Option<f64> {
    match (infinite, own.is_finite()) {
        (0, _) => Some(total - own),
        (1, false) => Some(total),
        _ => None,
    }
}

/// Reduced-cost fixing: with a Lagrangian node bound `bound` (valid over the box `d`), reduced costs
/// `r` and an objective cutoff, every integer variable whose move away from its cheap bound would
/// push the bound past the cutoff gets its far bound tightened. Returns the changes made.
pub(crate) fn reduced_cost_fixing(
    problem: &Problem,
    d: &Domain,
    r: &[f64],
    bound: f64,
    cutoff: f64,
) -> Vec<BoundChange> {
    let mut out = Vec::new();
    let slack = cutoff - bound;
    if !slack.is_finite() || slack < 0.0 {
        return out;
    }
    for &j in &problem.int_vars {
        let (l, u) = (d.lb[j], d.ub[j]);
        if l == u {
            continue;
        }
        let rj = r[j];
        if rj > 1e-9 && l.is_finite() {
            let new_u = (l + slack / rj + INT_TOL).floor();
            if new_u < u {
                out.push(BoundChange {
                    var: j,
                    lower: l,
                    upper: new_u.max(l),
                });
            }
        } else if rj < -1e-9 && u.is_finite() {
            let new_l = (u + slack / rj - INT_TOL).ceil();
            if new_l > l {
                out.push(BoundChange {
                    var: j,
                    lower: new_l.min(u),
                    upper: u,
                });
            }
        }
    }
    out
}

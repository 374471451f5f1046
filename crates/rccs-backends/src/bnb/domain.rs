//! Per-node variable bounds, activity-based bound propagation on the rows, and reduced-cost fixing.
//!
//! A node stores only the bound changes made on the way from the root ([`BoundChange`]); its full
//! [`Domain`] is rebuilt from the root domain when the node is evaluated and then propagated:
//! for every row `lo <= a·x <= up` the minimum and maximum activity over the current box prove
//! the node infeasible (`min > up` or `max < lo`, beyond a tolerance) or tighten a variable's bound
//! by the residual activity of the others. Integer bounds are rounded (with [`INT_TOL`] slack);
//! continuous bounds are only tightened by a significant amount and padded outward, so that
//! propagation never cuts off a point the LP would accept within its tolerance. A bound derived
//! beyond [`MAX_PROPAGATED_BOUND`] in magnitude is not applied (the old one stays, which is always
//! valid): on rows that push a variable without bound ever further (an infeasible cycle such as
//! `x ≥ 2y + 1, y ≥ 2x`), each pass would grow it geometrically towards 1e308, and such bounds made
//! every LP of the node fail in clarabel (NumericalError at its first iteration).

use super::problem::{Problem, INT_TOL};

/// Feasibility tolerance of propagation (relative to `max(1, |rhs|)`).
const FEAS_TOL: f64 = 1e-6;

/// Largest magnitude of a bound that propagation derives and applies; beyond it the variable
/// keeps the bound it had (see the module docs). Bounds given by the model are not affected.
pub(crate) const MAX_PROPAGATED_BOUND: f64 = 1e9;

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
    /// The largest `|a_j| · (u_j − l_j)` of the row's entries (infinite for an unbounded one): no
    /// bound can move unless a side's slack over the activity is below it.
    max_span: f64,
}

impl Activity {
    /// True when some bound of the row's variables can move: a finite side whose slack against the
    /// activity is below the widest entry's span, or with exactly one infinite contribution (whose
    /// variable the others bound).
    fn can_tighten(&self, lo: f64, up: f64) -> bool {
        let by_up = up.is_finite()
            && match self.min_inf {
                0 => up - self.min < self.max_span,
                1 => true,
                _ => false,
            };
        let by_lo = lo.is_finite()
            && match self.max_inf {
                0 => self.max - lo < self.max_span,
                1 => true,
                _ => false,
            };
        by_up || by_lo
    }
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
        // `hi - lo` is NaN only for an entry whose bounds are both infinite on one side.
        let span = hi - lo;
        a.max_span = a
            .max_span
            .max(if span.is_nan() { f64::INFINITY } else { span });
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
        if !act.can_tighten(lo, up) {
            continue;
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
            if new_lb.abs() > MAX_PROPAGATED_BOUND {
                new_lb = old_lb;
            }
            if new_ub.abs() > MAX_PROPAGATED_BOUND {
                new_ub = old_ub;
            }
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

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use rccs_ir::{ModelBuilder, Sense, VarKind};

    /// A row `lo <= a·x <= up` as `(a, lo, up)`.
    type TestRow = (Vec<f64>, f64, f64);

    /// A model with integer variables in `[0, ub_j]` and rows `lo <= a·x <= up`.
    fn integer_model(ubs: &[f64], rows: &[TestRow]) -> Problem {
        let mut m = ModelBuilder::new("rows");
        let f = m.family("test");
        let vars: Vec<_> = ubs
            .iter()
            .enumerate()
            .map(|(j, &u)| m.add_var(format!("x{j}"), 0.0, u, VarKind::Integer, f))
            .collect();
        for (i, (a, lo, up)) in rows.iter().enumerate() {
            let entries: Vec<_> = vars
                .iter()
                .zip(a)
                .filter(|(_, &v)| v != 0.0)
                .map(|(&x, &v)| (x, v))
                .collect();
            m.add_row(format!("r{i}"), f, &entries, *lo, *up);
        }
        m.set_objective(Sense::Minimize, &[(vars[0], 1.0)], 0.0);
        Problem::new(&m.build().expect("valid model"))
    }

    #[test]
    fn a_row_tightens_both_variables_and_rounds_integers() {
        // x + 2y <= 5 over [0, 10]²: x <= 5 and y <= 2 (2.5 rounded down).
        let p = integer_model(&[10.0, 10.0], &[(vec![1.0, 2.0], f64::NEG_INFINITY, 5.0)]);
        let mut d = Domain::root(&p);
        assert!(propagate(&p, &mut d, 100));
        assert_eq!((d.ub[0], d.ub[1]), (5.0, 2.0));
        assert_eq!((d.lb[0], d.lb[1]), (0.0, 0.0));
    }

    #[test]
    fn bounds_pushed_ever_further_stop_below_the_cap() {
        // x - 2y >= 1 and y - 2x >= 0 over x, y >= 0 without upper bounds has no point; each pass
        // raises both lower bounds (x >= 1, y >= 2, x >= 5, y >= 10, ...), about fourfold per
        // pair of rows: past 1e300 within the budget without the cap.
        let p = integer_model(
            &[f64::INFINITY, f64::INFINITY],
            &[
                (vec![1.0, -2.0], 1.0, f64::INFINITY),
                (vec![-2.0, 1.0], 0.0, f64::INFINITY),
            ],
        );
        let mut d = Domain::root(&p);
        let _ = propagate(&p, &mut d, 10_000);
        for j in 0..2 {
            // Tightened, and far from the 1e308 it reached without the cap.
            assert!(d.lb[j] >= 1.0 && d.lb[j] <= 1e12, "x{j} >= {}", d.lb[j]);
            assert_eq!(d.ub[j], f64::INFINITY);
        }
    }

    #[test]
    fn a_row_no_point_of_the_box_can_meet_proves_it_empty() {
        let p = integer_model(&[3.0, 3.0], &[(vec![1.0, 1.0], 7.0, f64::INFINITY)]);
        let mut d = Domain::root(&p);
        assert!(!propagate(&p, &mut d, 100));
    }

    #[test]
    fn a_row_with_slack_beyond_every_span_cannot_tighten() {
        // x + y <= 30 over [0, 10]²: slack 30 against spans of 10.
        let a = Activity {
            min: 0.0,
            max: 20.0,
            min_inf: 0,
            max_inf: 0,
            max_span: 10.0,
        };
        assert!(!a.can_tighten(f64::NEG_INFINITY, 30.0));
        // A slack of 5 is below the span: x <= 5 follows.
        assert!(a.can_tighten(f64::NEG_INFINITY, 5.0));
        // The lower side: x + y >= 15 leaves a slack of 5 under the maximum.
        assert!(a.can_tighten(15.0, f64::INFINITY));
        assert!(!a.can_tighten(-5.0, f64::INFINITY));
        // One unbounded entry: the others bound it.
        let one_inf = Activity {
            min_inf: 1,
            max_span: f64::INFINITY,
            ..a
        };
        assert!(one_inf.can_tighten(f64::NEG_INFINITY, 1e9));
        let two_inf = Activity {
            min_inf: 2,
            ..one_inf
        };
        assert!(!two_inf.can_tighten(f64::NEG_INFINITY, 1e9));
    }

    /// Every integer point of the box `ubs` that satisfies every row.
    fn feasible_points(ubs: &[f64], rows: &[TestRow]) -> Vec<Vec<f64>> {
        let mut out = Vec::new();
        let mut x = vec![0.0; ubs.len()];
        loop {
            let ok = rows.iter().all(|(a, lo, up)| {
                let act: f64 = a.iter().zip(&x).map(|(v, x)| v * x).sum();
                act >= *lo - 1e-9 && act <= *up + 1e-9
            });
            if ok {
                out.push(x.clone());
            }
            // Next point, odometer order.
            let mut k = 0;
            loop {
                if k == x.len() {
                    return out;
                }
                if x[k] < ubs[k] {
                    x[k] += 1.0;
                    break;
                }
                x[k] = 0.0;
                k += 1;
            }
        }
    }

    fn small_rows() -> impl Strategy<Value = (Vec<f64>, Vec<TestRow>)> {
        (2usize..=4).prop_flat_map(|n| {
            let ubs = prop::collection::vec(1u8..=4, n);
            let row = (
                prop::collection::vec(-3i8..=3, n),
                -6i8..=6,
                0u8..=6,
                0u8..3,
            );
            (ubs, prop::collection::vec(row, 1..=4)).prop_map(|(ubs, rows)| {
                let rows = rows
                    .into_iter()
                    .map(|(a, lo, width, sides)| {
                        let a: Vec<f64> = a.into_iter().map(f64::from).collect();
                        let (lo, up) = (f64::from(lo), f64::from(lo) + f64::from(width));
                        match sides {
                            0 => (a, lo, up),
                            1 => (a, f64::NEG_INFINITY, up),
                            _ => (a, lo, f64::INFINITY),
                        }
                    })
                    .collect();
                (ubs.into_iter().map(f64::from).collect(), rows)
            })
        })
    }

    proptest! {
        /// Propagation never removes a feasible integer point, and proves the box empty only when
        /// it has none.
        #[test]
        fn propagation_keeps_every_feasible_point((ubs, rows) in small_rows()) {
            let p = integer_model(&ubs, &rows);
            let points = feasible_points(&ubs, &rows);
            let mut d = Domain::root(&p);
            let kept = propagate(&p, &mut d, 10_000);
            if !kept {
                prop_assert!(points.is_empty(), "emptied a box with {points:?}");
            }
            for x in &points {
                for (j, v) in x.iter().enumerate() {
                    prop_assert!(d.lb[j] <= *v && *v <= d.ub[j], "{x:?} cut off by {d:?}");
                }
            }
        }
    }
}

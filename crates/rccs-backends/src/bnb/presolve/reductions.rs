//! The presolve reductions, each a pass over the working copy [`Work`].
//!
//! Tolerances: a row or bound counts as violated (the model infeasible) only beyond
//! `1e-6 · max(1, |side|)`, the checker's own tolerance scale, so presolve never declares
//! infeasible what the checker would accept; a row side counts as redundant only when the bounds
//! keep it within `1e-12` relative, so that removing it can never let a mapped-back solution
//! violate it beyond rounding.

use super::postsolve::Step;
use super::Work;
use std::collections::HashMap;

/// Relative tolerance of infeasibility decisions.
pub(super) const INFEAS_TOL: f64 = 1e-6;

/// Relative tolerance of redundancy decisions.
const REDUNDANT_TOL: f64 = 1e-12;

/// Largest ratio of coefficients a substitution may introduce.
const MAX_SUBST_RATIO: f64 = 1e3;

fn violated(value: f64, side: f64) -> bool {
    value > side + INFEAS_TOL * side.abs().max(1.0)
}

fn redundant(value: f64, side: f64) -> bool {
    value <= side + REDUNDANT_TOL * side.abs().max(1.0)
}

/// One round of every reduction.
pub(crate) fn round(w: &mut Work) {
    rows(w);
    if w.infeasible {
        return;
    }
    columns(w);
    if w.infeasible {
        return;
    }
    integer_bounds(w);
    if w.infeasible {
        return;
    }
    coefficients(w);
    doubleton_equations(w);
    if w.infeasible {
        return;
    }
    free_column_singletons(w);
    parallel_rows(w);
    if w.infeasible {
        return;
    }
    parallel_columns(w);
    dominated_set_packing(w);
}

/// Empty, singleton and forcing rows, redundant sides.
fn rows(w: &mut Work) {
    for i in 0..w.rows.len() {
        if !w.row_alive[i] || w.infeasible {
            continue;
        }
        match w.rows[i].len() {
            0 => {
                if violated(0.0, w.up[i]) || violated(-0.0, -w.lo[i]) {
                    let (lo, up) = (w.lo[i], w.up[i]);
                    w.mark_infeasible(|| format!("empty row {i} with sides [{lo:e}, {up:e}]"));
                    return;
                }
                w.remove_row(i);
                continue;
            }
            1 => {
                let (j, a) = w.rows[i][0];
                let (l, u) = if a > 0.0 {
                    (w.lo[i] / a, w.up[i] / a)
                } else {
                    (w.up[i] / a, w.lo[i] / a)
                };
                w.tighten(j, l, u);
                w.remove_row(i);
                continue;
            }
            _ => {}
        }
        let (min, max, min_inf, max_inf) = w.activity(i);
        let (lo, up) = (w.lo[i], w.up[i]);
        if (min_inf == 0 && violated(min, up)) || (max_inf == 0 && violated(-max, -lo)) {
            w.mark_infeasible(|| {
                format!("row {i}: activity [{min:e}, {max:e}] misses its sides [{lo:e}, {up:e}]")
            });
            return;
        }
        // Forcing rows: the activity can only meet the side at its extreme.
        if min_inf == 0 && up.is_finite() && min >= up - REDUNDANT_TOL * up.abs().max(1.0) {
            let fix: Vec<(usize, f64)> = w.rows[i]
                .iter()
                .map(|&(j, a)| (j, if a > 0.0 { w.lb[j] } else { w.ub[j] }))
                .collect();
            for (j, v) in fix {
                w.fix_col(j, v);
            }
            w.remove_row(i);
            continue;
        }
        if max_inf == 0 && lo.is_finite() && max <= lo + REDUNDANT_TOL * lo.abs().max(1.0) {
            let fix: Vec<(usize, f64)> = w.rows[i]
                .iter()
                .map(|&(j, a)| (j, if a > 0.0 { w.ub[j] } else { w.lb[j] }))
                .collect();
            for (j, v) in fix {
                w.fix_col(j, v);
            }
            w.remove_row(i);
            continue;
        }
        if up.is_finite() && max_inf == 0 && redundant(max, up) {
            w.up[i] = f64::INFINITY;
            w.changed = true;
        }
        if lo.is_finite() && min_inf == 0 && redundant(-min, -lo) {
            w.lo[i] = f64::NEG_INFINITY;
            w.changed = true;
        }
        if !w.lo[i].is_finite() && !w.up[i].is_finite() {
            w.remove_row(i);
        }
    }
}

/// Fixed and empty columns, dual fixing.
fn columns(w: &mut Work) {
    for j in 0..w.cols.len() {
        if !w.col_alive[j] {
            continue;
        }
        let (l, u) = (w.lb[j], w.ub[j]);
        if l == u {
            w.fix_col(j, l);
            continue;
        }
        // Locks: can x_j move down (up) without any row getting violated?
        let mut down_locked = false;
        let mut up_locked = false;
        for &(i, a) in &w.cols[j] {
            let (lo, up) = (w.lo[i].is_finite(), w.up[i].is_finite());
            if a > 0.0 {
                down_locked |= lo;
                up_locked |= up;
            } else {
                down_locked |= up;
                up_locked |= lo;
            }
        }
        let c = w.c[j];
        let target = if c > 0.0 && !down_locked {
            Some(l)
        } else if c < 0.0 && !up_locked {
            Some(u)
        } else if c == 0.0 && !down_locked && l.is_finite() {
            Some(l)
        } else if c == 0.0 && !up_locked && u.is_finite() {
            Some(u)
        } else if c == 0.0 && !down_locked && !up_locked {
            // A free column in no binding row: any value in its bounds.
            Some(0.0f64.clamp(l, u))
        } else {
            None
        };
        // An infinite target is an unbounded direction (or an unused free column): left to the
        // solver.
        if let Some(v) = target.filter(|v| v.is_finite()) {
            w.fix_col(j, v);
            w.stats.dual_fixed += 1;
            continue;
        }
        dual_bound(w, j);
    }
}

/// Dual bound strengthening (Achterberg et al., "Presolve reductions in mixed integer
/// programming", section 4.4; HiGHS's `dualFixing`): for a column whose cost does not oppose
/// moving it down (`c_j ≥ 0`), the rows that lock it downwards are satisfied by every value
/// above some `L` whatever the other columns do; a solution above `L` can move down to it
/// (keeping every row, not raising the cost), so `L` is a valid upper bound. The same upwards for
/// `c_j ≤ 0`. Applied to integer columns (rounded), and to continuous ones only when it fixes
/// them.
fn dual_bound(w: &mut Work, j: usize) {
    let c = w.c[j];
    'direction: for down in [true, false] {
        if (down && c < 0.0) || (!down && c > 0.0) {
            continue;
        }
        // The least (down) or largest (up) value the locking rows need in the worst case.
        let mut need = if down {
            f64::NEG_INFINITY
        } else {
            f64::INFINITY
        };
        for &(i, a) in &w.cols[j] {
            let (min, max, min_inf, max_inf) = w.activity(i);
            let (own_min, own_max) = if a > 0.0 {
                (a * w.lb[j], a * w.ub[j])
            } else {
                (a * w.ub[j], a * w.lb[j])
            };
            let rest = |total: f64, inf: usize, own: f64| match (inf, own.is_finite()) {
                (0, _) => Some(total - own),
                (1, false) => Some(total),
                _ => None,
            };
            // Rows where moving x_j (down or up) can violate a side: a > 0 with a finite lower
            // side locks it downwards, a < 0 with a finite upper side too; the mirror for up.
            let lo_side = w.lo[i].is_finite() && ((a > 0.0) == down);
            let up_side = w.up[i].is_finite() && ((a < 0.0) == down);
            if lo_side {
                // a·x_j + rest ≥ lo for every rest: a·x_j ≥ lo − min(rest).
                let Some(r) = rest(min, min_inf, own_min) else {
                    continue 'direction;
                };
                let t = (w.lo[i] - r) / a;
                need = if down { need.max(t) } else { need.min(t) };
            }
            if up_side {
                // a·x_j + rest ≤ up for every rest: a·x_j ≤ up − max(rest).
                let Some(r) = rest(max, max_inf, own_max) else {
                    continue 'direction;
                };
                let t = (w.up[i] - r) / a;
                need = if down { need.max(t) } else { need.min(t) };
            }
        }
        if !need.is_finite() {
            continue;
        }
        let (l, u) = (w.lb[j], w.ub[j]);
        if w.integer(j) {
            if down {
                let nu = (need - 1e-9 * need.abs().max(1.0)).ceil().max(l);
                if nu < u {
                    w.tighten(j, l, nu);
                    w.stats.dual_fixed += 1;
                    return;
                }
            } else {
                let nl = (need + 1e-9 * need.abs().max(1.0)).floor().min(u);
                if nl > l {
                    w.tighten(j, nl, u);
                    w.stats.dual_fixed += 1;
                    return;
                }
            }
        } else if down && need <= l {
            w.fix_col(j, l);
            w.stats.dual_fixed += 1;
            return;
        } else if !down && need >= u {
            w.fix_col(j, u);
            w.stats.dual_fixed += 1;
            return;
        }
    }
}

/// Bounds of integer columns from the activity of each row.
fn integer_bounds(w: &mut Work) {
    for i in 0..w.rows.len() {
        if !w.row_alive[i] || w.infeasible {
            continue;
        }
        let (min, max, min_inf, max_inf) = w.activity(i);
        let (lo, up) = (w.lo[i], w.up[i]);
        let entries = w.rows[i].clone();
        for (j, a) in entries {
            if !w.integer(j) || !w.col_alive[j] {
                continue;
            }
            let (own_min, own_max) = if a > 0.0 {
                (a * w.lb[j], a * w.ub[j])
            } else {
                (a * w.ub[j], a * w.lb[j])
            };
            let rest = |total: f64, inf: usize, own: f64| match (inf, own.is_finite()) {
                (0, _) => Some(total - own),
                (1, false) => Some(total),
                _ => None,
            };
            let (mut l, mut u) = (f64::NEG_INFINITY, f64::INFINITY);
            if up.is_finite() {
                if let Some(r) = rest(min, min_inf, own_min) {
                    let t = (up - r) / a;
                    if a > 0.0 {
                        u = u.min(t);
                    } else {
                        l = l.max(t);
                    }
                }
            }
            if lo.is_finite() {
                if let Some(r) = rest(max, max_inf, own_max) {
                    let t = (lo - r) / a;
                    if a > 0.0 {
                        l = l.max(t);
                    } else {
                        u = u.min(t);
                    }
                }
            }
            if l > w.lb[j] || u < w.ub[j] {
                w.tighten(j, l, u);
                if w.infeasible {
                    return;
                }
            }
        }
    }
}

/// Feasibility tolerance of [`coefficients`] (HiGHS's `primal_feastol`).
const STRENGTHEN_TOL: f64 = 1e-7;

/// Coefficient strengthening of the integer columns of one-sided rows: HiGHS's
/// `HPresolve::strengthenInequalities`, a generalisation of Savelsbergh's reduction.
///
/// With every column written as its distance to the bound that maximises the activity
/// (`z_j = u_j − x_j` for `a_j > 0`, `x_j − l_j` for `a_j < 0`, in `[0, U_j]`), the row
/// `Σ a·x ≤ b` reads `Σ w_j z_j ≥ V` with `w_j = |a_j|` and `V` the activity's excess over `b` at
/// its maximum. A weight above `V` can drop to `V`: one unit of `z_j` already satisfies the row,
/// so the integer points stay, and the relaxation shrinks. HiGHS's loop also peels off cover
/// inequalities `Σ_C c_j z_j ≥ r` of the covering row (each with a slack item), which lowers `V`
/// for the remaining weights; the reduction of `w_j` by `w'_j − V'` (reduced weight over the
/// reduced excess) is valid for the original row.
fn coefficients(w: &mut Work) {
    for i in 0..w.rows.len() {
        if !w.row_alive[i] || w.rows[i].len() < 2 {
            continue;
        }
        let (lo, up) = (w.lo[i], w.up[i]);
        // As a `≤` row: sign·a·x ≤ rhs.
        let (sign, rhs) = match (lo.is_finite(), up.is_finite()) {
            (false, true) => (1.0, up),
            (true, false) => (-1.0, -lo),
            _ => continue,
        };
        // (position in the row, weight, upper of z) of the integer items.
        let mut weight: Vec<f64> = Vec::new();
        let mut upper: Vec<f64> = Vec::new();
        let mut pos: Vec<usize> = Vec::new();
        let mut violation = -rhs;
        let (mut continuous, mut small) = (0.0, 0.0);
        let mut skip = false;
        for (k, &(j, v)) in w.rows[i].iter().enumerate() {
            let (l, u) = (w.lb[j], w.ub[j]);
            if !l.is_finite() || !u.is_finite() {
                skip = true;
                break;
            }
            let a = sign * v;
            violation += if a > 0.0 { a * u } else { a * l };
            let (wt, range) = (a.abs(), u - l);
            if !w.integer(j) {
                continuous += wt * range;
            } else if wt * range <= STRENGTHEN_TOL {
                small += wt * range;
            } else {
                pos.push(k);
                weight.push(wt);
                upper.push(range);
            }
        }
        if skip || violation <= STRENGTHEN_TOL {
            continue;
        }
        let items = weight.len();
        let small_val = (100.0 * STRENGTHEN_TOL).max(STRENGTHEN_TOL * violation);
        let mut indices: Vec<usize> = (0..items).collect();
        loop {
            if violation - continuous - small <= small_val || indices.is_empty() {
                break;
            }
            indices.sort_by(|&a, &b| weight[b].total_cmp(&weight[a]).then(b.cmp(&a)));
            let mut lambda = violation - continuous - small;
            let mut cover: Vec<usize> = Vec::new();
            for &k in indices.iter().rev() {
                let delta = upper[k] * weight[k];
                if upper[k] <= 1000.0 && weight[k] > small_val && lambda - delta <= small_val {
                    cover.push(k);
                } else {
                    lambda -= delta;
                }
            }
            if cover.is_empty() || lambda <= small_val {
                break;
            }
            let Some(&al_pos) = cover.iter().min_by(|&&a, &&b| {
                if weight[a] <= 1e-3 || weight[b] <= 1e-3 {
                    weight[b].total_cmp(&weight[a])
                } else {
                    weight[a].total_cmp(&weight[b])
                }
            }) else {
                break;
            };
            let al = weight[al_pos];
            let cover_rhs = (lambda / al - STRENGTHEN_TOL).ceil().max(1.0);
            let mut slack_upper = -cover_rhs;
            let mut step = f64::INFINITY;
            let coefs: Vec<f64> = cover
                .iter()
                .map(|&k| (weight[k].min(lambda) / al - 1e-9).ceil())
                .collect();
            for (&k, &c) in cover.iter().zip(&coefs) {
                slack_upper += upper[k] * c;
                step = step.min(weight[k] / c);
            }
            step = step.min(violation / cover_rhs);
            violation -= step * cover_rhs;
            for (&k, &c) in cover.iter().zip(&coefs) {
                weight[k] -= step * c;
                if weight[k] * upper[k] <= STRENGTHEN_TOL {
                    if weight[k] > 0.0 {
                        small += weight[k] * upper[k];
                    }
                    weight[k] = 0.0;
                }
            }
            indices.retain(|&k| weight[k] > 0.0);
            if step * slack_upper <= STRENGTHEN_TOL {
                small += step * slack_upper;
            } else {
                indices.push(weight.len());
                weight.push(step);
                upper.push(slack_upper);
            }
        }
        let threshold = violation + STRENGTHEN_TOL;
        let reduce: Vec<(usize, f64)> = indices
            .iter()
            .filter(|&&k| k < items && weight[k].abs() > threshold)
            .map(|&k| (pos[k], weight[k] - violation))
            .collect();
        if reduce.is_empty() {
            continue;
        }
        let mut side = rhs;
        let entries = w.rows[i].clone();
        for (k, delta) in reduce {
            let (j, v) = entries[k];
            let a = sign * v;
            // w~ = |a| − δ: for a > 0 the coefficient drops by δ and the side by δ·u; for a < 0
            // the coefficient rises by δ and the side by δ·l.
            let a_new = if a > 0.0 {
                side -= delta * w.ub[j];
                a - delta
            } else {
                side += delta * w.lb[j];
                a + delta
            };
            w.set_coef(i, j, sign * a_new);
        }
        if sign > 0.0 {
            w.up[i] = side;
        } else {
            w.lo[i] = -side;
        }
        w.stats.coefs_tightened += 1;
    }
}

/// Equations with two columns: one column is substituted out.
fn doubleton_equations(w: &mut Work) {
    for i in 0..w.rows.len() {
        if !w.row_alive[i] || w.rows[i].len() != 2 || w.lo[i] != w.up[i] {
            continue;
        }
        let rhs = w.up[i];
        let [(j0, a0), (j1, a1)] = [w.rows[i][0], w.rows[i][1]];
        // Eliminate a continuous column if there is one; two integers only when the
        // substitution keeps integrality (x_j = c/a − (b/a)·x_k with integral ratios).
        let integral = |v: f64| (v - v.round()).abs() <= 1e-9 * v.abs().max(1.0);
        let pick =
            |(j, a): (usize, f64), (k, b): (usize, f64)| -> Option<(usize, f64, usize, f64)> {
                if !w.integer(j) || (w.integer(k) && integral(rhs / a) && integral(b / a)) {
                    Some((j, a, k, b))
                } else {
                    None
                }
            };
        let Some((j, a, k, b)) = pick((j0, a0), (j1, a1)).or_else(|| pick((j1, a1), (j0, a0)))
        else {
            continue;
        };
        let ratio = (b / a).abs();
        if !(1.0 / MAX_SUBST_RATIO..=MAX_SUBST_RATIO).contains(&ratio) {
            continue;
        }
        // x_j = rhs/a − (b/a)·x_k; x_j's bounds become bounds of x_k.
        let (c0, t) = (rhs / a, -b / a);
        let (l, u) = (w.lb[j], w.ub[j]);
        // l ≤ c0 + t·x_k ≤ u.
        let (kl, ku) = if t > 0.0 {
            ((l - c0) / t, (u - c0) / t)
        } else {
            ((u - c0) / t, (l - c0) / t)
        };
        w.tighten(k, kl, ku);
        if w.infeasible {
            return;
        }
        w.substitute(j, i, c0, &[(k, t)]);
    }
}

/// Continuous columns in a single equation whose row implies their bounds: solved from the row.
/// A free column needs no implied bound, so the rest of its row may be unbounded too; and a free
/// column whose only row is an inequality makes that row an equation first
/// ([`tight_side_for_free_singleton`]).
fn free_column_singletons(w: &mut Work) {
    for j in 0..w.cols.len() {
        if !w.col_alive[j] || w.integer(j) || w.cols[j].len() != 1 {
            continue;
        }
        let (i, a) = w.cols[j][0];
        if !w.row_alive[i] || w.rows[i].len() < 2 {
            continue;
        }
        // The equation's side, or the side an inequality is tight at (the substitution removes
        // the row, so its sides need no change).
        let rhs = if w.lo[i] == w.up[i] {
            w.up[i]
        } else {
            let free = w.lb[j] == f64::NEG_INFINITY && w.ub[j] == f64::INFINITY;
            match tight_side_for_free_singleton(w.c[j], a, w.lo[i], w.up[i]) {
                Some(side) if free => side,
                _ => continue,
            }
        };
        // Activity range of the rest of the row.
        let (mut rmin, mut rmax) = (0.0, 0.0);
        let mut max_ratio = 0.0f64;
        for &(k, v) in &w.rows[i] {
            if k == j {
                continue;
            }
            let (lo, hi) = if v > 0.0 {
                (v * w.lb[k], v * w.ub[k])
            } else {
                (v * w.ub[k], v * w.lb[k])
            };
            rmin += lo;
            rmax += hi;
            max_ratio = max_ratio.max((v / a).abs());
        }
        if max_ratio > MAX_SUBST_RATIO {
            continue;
        }
        // x_j = (rhs − rest)/a lies in this range (infinite where the rest is unbounded; then
        // only a side without bound passes the check below).
        let (p, q) = ((rhs - rmax) / a, (rhs - rmin) / a);
        let (il, iu) = (p.min(q), p.max(q));
        let tol = |v: f64| 1e-9 * v.abs().max(1.0);
        if il < w.lb[j] - tol(w.lb[j]) || iu > w.ub[j] + tol(w.ub[j]) {
            continue;
        }
        let terms: Vec<(usize, f64)> = w.rows[i]
            .iter()
            .filter(|e| e.0 != j)
            .map(|&(k, v)| (k, -v / a))
            .collect();
        w.substitute(j, i, rhs / a, &terms);
    }
}

/// The side `lo` or `up` at which the row `lo ≤ a·x_j + rest ≤ up` holds with equality in some
/// optimal solution, for a free continuous column `x_j` of minimisation cost `c` whose only row it
/// is: moving `x_j` alone keeps every other row and, towards the side its cost favours, never
/// raises the objective, so every feasible point has one at least as good with the row tight
/// there. `None` when that side is infinite (the model is then unbounded if feasible; left to the
/// LP). With `c = 0` either finite side serves.
pub(super) fn tight_side_for_free_singleton(c: f64, a: f64, lo: f64, up: f64) -> Option<f64> {
    // Lowering a·x_j lowers the cost when c·a > 0: the row goes to its lower side.
    let side = if c * a > 0.0 {
        lo
    } else if c * a < 0.0 {
        up
    } else if lo.is_finite() {
        lo
    } else {
        up
    };
    side.is_finite().then_some(side)
}

/// A row's entries scaled so that the first (by column) is 1, as a hashable key, with the scale.
fn normalized(entries: &[(usize, f64)]) -> Option<(Vec<(usize, u64)>, f64)> {
    let mut e = entries.to_vec();
    e.sort_unstable_by_key(|x| x.0);
    let s = e.first()?.1;
    // Rounded to 1e-10 relative so that equal ratios from different rows meet.
    let key = e
        .iter()
        .map(|&(j, v)| {
            let r = v / s;
            (j, ((r * 1e10).round() as i64) as u64)
        })
        .collect();
    Some((key, s))
}

/// Parallel rows: kept once, with the tightest sides.
fn parallel_rows(w: &mut Work) {
    let mut seen: HashMap<Vec<(usize, u64)>, (usize, f64)> = HashMap::new();
    for i in 0..w.rows.len() {
        if !w.row_alive[i] || w.rows[i].len() < 2 {
            continue;
        }
        let Some((key, s)) = normalized(&w.rows[i]) else {
            continue;
        };
        match seen.get(&key).copied() {
            None => {
                seen.insert(key, (i, s));
            }
            Some((k, sk)) => {
                // row_i = (s/sk)·row_k: its sides in row k's scale.
                let r = s / sk;
                let (l, u) = if r > 0.0 {
                    (w.lo[i] / r, w.up[i] / r)
                } else {
                    (w.up[i] / r, w.lo[i] / r)
                };
                let lo = w.lo[k].max(l);
                let up = w.up[k].min(u);
                if lo > up {
                    if violated(lo, up) {
                        w.mark_infeasible(|| {
                            format!("rows {k} and {i} are parallel with sides {lo:e} > {up:e}")
                        });
                        return;
                    }
                    let mid = 0.5 * (lo + up);
                    (w.lo[k], w.up[k]) = (mid, mid);
                } else {
                    (w.lo[k], w.up[k]) = (lo, up);
                }
                w.remove_row(i);
                w.stats.parallel_rows += 1;
            }
        }
    }
}

/// Parallel columns with proportional costs: merged (continuous pairs, or integer pairs with
/// scale 1), split back by postsolve.
fn parallel_columns(w: &mut Work) {
    let mut seen: HashMap<Vec<(usize, u64)>, (usize, f64)> = HashMap::new();
    for j in 0..w.cols.len() {
        if !w.col_alive[j] || w.cols[j].is_empty() {
            continue;
        }
        let Some((key, s)) = normalized(&w.cols[j]) else {
            continue;
        };
        let Some((k, sk)) = seen.get(&key).copied() else {
            seen.insert(key, (j, s));
            continue;
        };
        if !w.col_alive[k] {
            seen.insert(key, (j, s));
            continue;
        }
        // col_j = r·col_k.
        let r = s / sk;
        let cost_ok = (w.c[j] - r * w.c[k]).abs()
            <= 1e-12 * (w.c[j].abs() + w.c[k].abs()).max(1e-300)
            || (w.c[j] == 0.0 && w.c[k] == 0.0);
        let both_int = w.integer(j) && w.integer(k);
        let both_cont = !w.integer(j) && !w.integer(k);
        if !cost_ok || !(both_cont || (both_int && r == 1.0)) {
            continue;
        }
        // y = x_k + r·x_j takes column k's entries and cost.
        let (lk, uk, lj, uj) = (w.lb[k], w.ub[k], w.lb[j], w.ub[j]);
        let (yl, yu) = if r > 0.0 {
            (lk + r * lj, uk + r * uj)
        } else {
            (lk + r * uj, uk + r * lj)
        };
        w.steps.push(Step::Merged {
            col: k,
            other: j,
            scale: r,
            col_bounds: (lk, uk),
            other_bounds: (lj, uj),
            integral: both_int,
        });
        if both_int {
            w.kind[k] = rccs_ir::VarKind::Integer;
        }
        w.lb[k] = if yl.is_nan() { f64::NEG_INFINITY } else { yl };
        w.ub[k] = if yu.is_nan() { f64::INFINITY } else { yu };
        w.c[j] = 0.0;
        w.col_alive[j] = false;
        let entries = std::mem::take(&mut w.cols[j]);
        for (i, _) in entries {
            w.rows[i].retain(|e| e.0 != j);
        }
        w.stats.cols_removed += 1;
        w.stats.parallel_cols += 1;
        w.changed = true;
    }
}

/// The set-packing form of row `i`: `Σ_{S} x_j ≤ 1` over binaries with equal coefficients, as
/// (columns sorted, is an equation).
fn set_packing(w: &Work, i: usize) -> Option<(Vec<usize>, bool)> {
    let e = &w.rows[i];
    let a = e.first()?.1;
    if e.len() < 2 || e.iter().any(|&(j, v)| v != a || !w.binary(j)) {
        return None;
    }
    let (lo, up) = if a > 0.0 {
        (w.lo[i] / a, w.up[i] / a)
    } else {
        (w.up[i] / a, w.lo[i] / a)
    };
    if !(1.0..2.0).contains(&up) || lo > 1.0 {
        return None;
    }
    let mut cols: Vec<usize> = e.iter().map(|x| x.0).collect();
    cols.sort_unstable();
    Some((cols, (1.0 - 1e-9..=1.0).contains(&lo)))
}

/// Set-packing inequalities whose clique lies in another set-packing row (inequality or
/// equation): removed.
fn dominated_set_packing(w: &mut Work) {
    let packs: Vec<Option<(Vec<usize>, bool)>> = (0..w.rows.len())
        .map(|i| {
            if w.row_alive[i] {
                set_packing(w, i)
            } else {
                None
            }
        })
        .collect();
    let mut mark = vec![false; w.cols.len()];
    for i in 0..w.rows.len() {
        let Some((cols, eq)) = &packs[i] else {
            continue;
        };
        if *eq || !w.row_alive[i] {
            continue;
        }
        // Candidate supersets share the member with the fewest rows.
        let Some(&pivot) = cols.iter().min_by_key(|&&j| w.cols[j].len()) else {
            continue;
        };
        for &j in cols {
            mark[j] = true;
        }
        let dominated = w.cols[pivot].iter().any(|&(k, _)| {
            k != i
                && w.row_alive[k]
                && packs[k].as_ref().is_some_and(|(ck, _)| {
                    ck.len() >= cols.len()
                        && (ck.len() > cols.len()
                            || k < i
                            || packs[k].as_ref().is_some_and(|p| p.1))
                        && ck.iter().filter(|&&c| mark[c]).count() == cols.len()
                })
        });
        for &j in cols {
            mark[j] = false;
        }
        if dominated {
            w.remove_row(i);
            w.stats.dominated_rows += 1;
        }
    }
}

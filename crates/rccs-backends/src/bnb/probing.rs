//! Root probing on the binary variables: fixings, tightened root bounds and implied-bound cuts.
//!
//! Each free binary `b` of the root box is fixed to 0 and to 1 in turn and the fixing propagated
//! over the rows ([`Domain::fixed`]). What the two boxes say:
//!
//! - one side refuted: `b` takes the other value at the root (and the root is propagated again);
//!   both refuted: the root is infeasible;
//! - every variable `x_j` lies in the union of its two boxes, so its root bounds tighten to
//!   `[min(l⁰, l¹), max(u⁰, u¹)]`;
//! - an *implication* `b = 0 ⇒ x_j ≤ u⁰`, `b = 1 ⇒ x_j ≤ u¹` gives the implied-bound cut
//!   `x_j ≤ u⁰ + (u¹ − u⁰)·b` (and the same for lower bounds). It is valid for every point of
//!   the root box with `b` binary, and it is what a big-M row's LP relaxation lacks: with `b` at
//!   0.5 the row lets `x_j` reach far beyond what either value of `b` allows. Between two
//!   binaries the cut is a clique edge (`b = 1 ⇒ b' = 0` gives `b' ≤ 1 − b`).
//!
//! The implications are kept ([`Probing`]), and [`Probing::separate`] returns the cuts the LP
//! point violates, so that the root cut loop adds rows only where they bind. Everything here
//! works on counts (propagation budgets), not time, so that deterministic mode stays
//! deterministic; a stop request or deadline ends probing early with what it has (still valid).

use super::cuts::base::VarBound;
use super::cuts::clique::literal;
use super::domain::{propagate_from, Domain};
use super::problem::{CutRow, Problem};

/// Row visits allowed to the propagation of one probe.
const PROBE_BUDGET: usize = 4000;

/// A cut is reported only if the LP point violates it by more than this (relative to
/// `max(1, |rhs|)`).
const MIN_VIOLATION: f64 = 1e-6;

/// One implication of probing `bin`: the bounds of `var` with `bin = 0` and with `bin = 1`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Implication {
    bin: usize,
    var: usize,
    zero: (f64, f64),
    one: (f64, f64),
}

/// What probing found.
#[derive(Debug, Clone)]
pub(crate) struct Probing {
    /// The root box after fixings and tightenings.
    pub root: Domain,
    /// Binaries fixed because one value was refuted.
    pub fixed: usize,
    /// Bounds tightened (beyond the fixings).
    pub tightened: usize,
    /// Binaries probed.
    pub probed: usize,
    implications: Vec<Implication>,
    /// Which cuts were already handed out: `[upper, lower]` per implication.
    used: Vec<[bool; 2]>,
}

impl Probing {
    /// Probes every free binary of `root`, in index order, until `keep_going` says stop. `None`
    /// when probing proves the root infeasible.
    pub fn run(p: &Problem, root: &Domain, keep_going: &mut dyn FnMut() -> bool) -> Option<Self> {
        let mut d = root.clone();
        let (mut fixed, mut tightened, mut probed) = (0, 0, 0);
        let mut implications = Vec::new();
        for &b in &p.int_vars {
            if d.lb[b] != 0.0 || d.ub[b] != 1.0 {
                continue;
            }
            if !keep_going() {
                break;
            }
            probed += 1;
            match (
                d.fixed(p, b, 0.0, PROBE_BUDGET),
                d.fixed(p, b, 1.0, PROBE_BUDGET),
            ) {
                (None, None) => return None,
                (None, Some(o)) | (Some(o), None) => {
                    // The surviving side's box is the root's from now on: it holds every
                    // feasible point.
                    tightened += count_tightened(&d, &o).saturating_sub(1);
                    fixed += 1;
                    d = o;
                }
                (Some(z), Some(o)) => {
                    for j in 0..p.n {
                        if j == b {
                            continue;
                        }
                        let lo = z.lb[j].min(o.lb[j]);
                        let hi = z.ub[j].max(o.ub[j]);
                        if lo > d.lb[j] {
                            d.lb[j] = lo;
                            tightened += 1;
                        }
                        if hi < d.ub[j] {
                            d.ub[j] = hi;
                            tightened += 1;
                        }
                        let implied = z.lb[j] > d.lb[j]
                            || o.lb[j] > d.lb[j]
                            || z.ub[j] < d.ub[j]
                            || o.ub[j] < d.ub[j];
                        if implied {
                            implications.push(Implication {
                                bin: b,
                                var: j,
                                zero: (z.lb[j], z.ub[j]),
                                one: (o.lb[j], o.ub[j]),
                            });
                        }
                    }
                }
            }
        }
        // Tightened bounds feed back into the rows once more.
        let changed: Vec<usize> = (0..p.n)
            .filter(|&j| d.lb[j] != root.lb[j] || d.ub[j] != root.ub[j])
            .collect();
        if !changed.is_empty() && !propagate_from(p, &mut d, &changed, 20 * p.m.max(1) + 1000) {
            return None;
        }
        let used = vec![[false; 2]; implications.len()];
        Some(Probing {
            root: d,
            fixed,
            tightened,
            probed,
            implications,
            used,
        })
    }

    /// Number of implications kept.
    pub fn implication_count(&self) -> usize {
        self.implications.len()
    }

    /// The variable bounds of the continuous variables that the implications give, `(lower,
    /// upper)` per column: `b = 0 ⇒ x_j ≤ u⁰` and `b = 1 ⇒ x_j ≤ u¹` give `x_j ≤ u⁰ + (u¹ −
    /// u⁰)·b` (and the same for lower bounds), valid for every feasible point of the root box.
    /// Only bounds tighter than the root box at one value of `b` are returned.
    pub fn variable_bounds(&self, p: &Problem) -> (Vec<Vec<VarBound>>, Vec<Vec<VarBound>>) {
        let mut vlb = vec![Vec::new(); p.n];
        let mut vub = vec![Vec::new(); p.n];
        for imp in &self.implications {
            let (b, j) = (imp.bin, imp.var);
            if p.integer[j] || self.root.lb[b] == self.root.ub[b] {
                continue;
            }
            let (l0, u0) = imp.zero;
            let (l1, u1) = imp.one;
            if u0.is_finite() && u1.is_finite() && u0.min(u1) < self.root.ub[j] {
                vub[j].push(VarBound {
                    bin: b,
                    coef: u1 - u0,
                    constant: u0,
                });
            }
            if l0.is_finite() && l1.is_finite() && l0.max(l1) > self.root.lb[j] {
                vlb[j].push(VarBound {
                    bin: b,
                    coef: l1 - l0,
                    constant: l0,
                });
            }
        }
        (vlb, vub)
    }

    /// The conflicts between binaries that probing found: `b = v ⇒ b' = w` as the pair of
    /// literals `(b = v, b' = 1 − w)` (see [`super::cuts::clique`]).
    pub fn conflicts(&self, p: &Problem) -> Vec<(usize, usize)> {
        let mut out = Vec::new();
        for imp in &self.implications {
            let (b, j) = (imp.bin, imp.var);
            if !p.integer[j] || self.root.lb[j] != 0.0 || self.root.ub[j] != 1.0 {
                continue;
            }
            for (value, (lo, hi)) in [(false, imp.zero), (true, imp.one)] {
                // b = value forces j to lo == hi.
                if lo == hi {
                    out.push((literal(b, value), literal(j, lo < 0.5)));
                }
            }
        }
        out
    }

    /// Implied-bound cuts violated by the LP point `x`, most violated first, at most `max`; each
    /// cut is handed out once.
    pub fn separate(&mut self, x: &[f64], max: usize) -> Vec<CutRow> {
        let mut found: Vec<(f64, usize, usize)> = Vec::new();
        for (k, imp) in self.implications.iter().enumerate() {
            let (b, j) = (imp.bin, imp.var);
            if self.root.lb[b] == self.root.ub[b] {
                continue;
            }
            for side in 0..2 {
                if self.used[k][side] {
                    continue;
                }
                let Some((coef, rhs)) = imp.cut(side, &self.root) else {
                    continue;
                };
                // side 0: x_j - coef·b <= rhs; side 1: x_j - coef·b >= rhs.
                let act = x[j] - coef * x[b];
                let viol = if side == 0 { act - rhs } else { rhs - act };
                let scaled = viol / (1.0 + coef * coef).sqrt();
                if viol > MIN_VIOLATION * rhs.abs().max(1.0) {
                    found.push((scaled, k, side));
                }
            }
        }
        found.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
        found.truncate(max);
        found
            .into_iter()
            .map(|(_, k, side)| {
                self.used[k][side] = true;
                let imp = self.implications[k];
                let (coef, rhs) = imp.cut(side, &self.root).unwrap_or((0.0, 0.0));
                let entries = vec![(imp.var, 1.0), (imp.bin, -coef)];
                if side == 0 {
                    CutRow {
                        entries,
                        lower: f64::NEG_INFINITY,
                        upper: rhs,
                    }
                } else {
                    CutRow {
                        entries,
                        lower: rhs,
                        upper: f64::INFINITY,
                    }
                }
            })
            .collect()
    }
}

impl Implication {
    /// The cut of one side as `(coef, rhs)`: side 0 `x_j − coef·b ≤ rhs` (from the upper
    /// bounds), side 1 `x_j − coef·b ≥ rhs` (from the lower bounds). `None` when that side implies
    /// nothing beyond the root box or has an infinite bound.
    fn cut(&self, side: usize, root: &Domain) -> Option<(f64, f64)> {
        let j = self.var;
        let (v0, v1, global) = if side == 0 {
            (self.zero.1, self.one.1, root.ub[j])
        } else {
            (self.zero.0, self.one.0, root.lb[j])
        };
        let implies = if side == 0 {
            v0 < global || v1 < global
        } else {
            v0 > global || v1 > global
        };
        (implies && v0.is_finite() && v1.is_finite()).then_some((v1 - v0, v0))
    }
}

/// Bounds of `after` tighter than those of `before`.
fn count_tightened(before: &Domain, after: &Domain) -> usize {
    before
        .lb
        .iter()
        .zip(&after.lb)
        .filter(|(b, a)| a > b)
        .count()
        + before
            .ub
            .iter()
            .zip(&after.ub)
            .filter(|(b, a)| a < b)
            .count()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bnb::heuristics::propagated_root;
    use rccs_ir::{ModelBuilder, Sense, VarKind};

    fn probed(p: &Problem) -> Probing {
        let root = propagated_root(p, 1000).expect("propagation alone keeps the root");
        Probing::run(p, &root, &mut || true).expect("probing finds the model feasible")
    }

    fn activity(c: &CutRow, x: &[f64]) -> f64 {
        c.entries.iter().map(|&(j, v)| v * x[j]).sum()
    }

    /// `x ≤ 10·b` (a big-M row), `x ≤ 6`, `x ∈ [0, 10]`, `b` binary.
    fn big_m() -> Problem {
        let mut m = ModelBuilder::new("big_m");
        let f = m.family("test");
        let x = m.add_var("x", 0.0, 10.0, VarKind::Continuous, f);
        let b = m.add_var("b", 0.0, 1.0, VarKind::Binary, f);
        m.add_row("big_m", f, &[(x, 1.0), (b, -10.0)], f64::NEG_INFINITY, 0.0);
        m.add_row("cap", f, &[(x, 1.0)], f64::NEG_INFINITY, 6.0);
        m.set_objective(Sense::Minimize, &[(x, -1.0)], 0.0);
        Problem::new(&m.build().expect("valid model"))
    }

    #[test]
    fn implied_bound_cut_is_violated_by_the_big_m_relaxation() {
        let p = big_m();
        let mut pr = probed(&p);
        // The relaxation's point b = 0.3, x = 3 satisfies the big-M row, but b = 0 ⇒ x ≤ 0 and
        // b = 1 ⇒ x ≤ 6 give x ≤ 6·b.
        let point = [3.0, 0.3];
        let cuts = pr.separate(&point, 10);
        assert_eq!(cuts.len(), 1, "{cuts:?}");
        let cut = &cuts[0];
        assert_eq!(cut.entries[0], (0, 1.0));
        assert_eq!(cut.entries[1].0, 1);
        // 6, padded outward by propagation's 1e-9 (relative) against rounding.
        assert!((cut.entries[1].1 + 6.0).abs() < 1e-8, "{cut:?}");
        assert_eq!(cut.lower, f64::NEG_INFINITY);
        assert!(cut.upper.abs() < 1e-8, "{cut:?}");
        assert!(activity(cut, &point) > cut.upper + 1.0);
        // It holds at the integer-feasible points.
        for x in [[0.0, 0.0], [6.0, 1.0], [2.5, 1.0]] {
            assert!(activity(cut, &x) <= cut.upper + 1e-9, "{x:?}");
        }
        // Each cut is handed out once.
        assert!(pr.separate(&point, 10).is_empty());
    }

    #[test]
    fn a_value_refuted_through_two_rows_fixes_the_binary() {
        // z = 1 forces x1 ≥ 8 and x2 ≥ 8, and x1 + x2 ≤ 10: no single row refutes z = 1.
        let mut m = ModelBuilder::new("refuted");
        let f = m.family("test");
        let x1 = m.add_var("x1", 0.0, 10.0, VarKind::Continuous, f);
        let x2 = m.add_var("x2", 0.0, 10.0, VarKind::Continuous, f);
        let z = m.add_var("z", 0.0, 1.0, VarKind::Binary, f);
        m.add_row("x1", f, &[(x1, 1.0), (z, -8.0)], 0.0, f64::INFINITY);
        m.add_row("x2", f, &[(x2, 1.0), (z, -8.0)], 0.0, f64::INFINITY);
        m.add_row("sum", f, &[(x1, 1.0), (x2, 1.0)], f64::NEG_INFINITY, 10.0);
        m.set_objective(Sense::Minimize, &[(z, -1.0)], 0.0);
        let p = Problem::new(&m.build().expect("valid model"));
        let root = propagated_root(&p, 1000).expect("root feasible");
        assert_eq!(
            (root.lb[2], root.ub[2]),
            (0.0, 1.0),
            "propagation alone leaves z free"
        );
        let pr = probed(&p);
        assert_eq!((pr.root.lb[2], pr.root.ub[2]), (0.0, 0.0));
        assert_eq!((pr.probed, pr.fixed), (1, 1));
    }

    #[test]
    fn binaries_in_conflict_give_a_clique_cut() {
        // b = 1 ⇒ x ≥ 6 ⇒ (x + 7y ≤ 10) y = 0; no row says so directly.
        let mut m = ModelBuilder::new("clique");
        let f = m.family("test");
        let x = m.add_var("x", 0.0, 10.0, VarKind::Continuous, f);
        let b = m.add_var("b", 0.0, 1.0, VarKind::Binary, f);
        let y = m.add_var("y", 0.0, 1.0, VarKind::Binary, f);
        m.add_row("b_pushes", f, &[(x, 1.0), (b, -6.0)], 0.0, f64::INFINITY);
        m.add_row("y_caps", f, &[(x, 1.0), (y, 7.0)], f64::NEG_INFINITY, 10.0);
        m.set_objective(Sense::Minimize, &[(b, -1.0), (y, -1.0)], 0.0);
        let p = Problem::new(&m.build().expect("valid model"));
        let mut pr = probed(&p);
        // x = 4, b = y = 0.6 satisfies both rows; the clique y + b ≤ 1 cuts it off.
        let point = [4.0, 0.6, 0.6];
        let cuts = pr.separate(&point, 10);
        let clique = cuts
            .iter()
            .find(|c| {
                c.entries.iter().map(|e| e.0).eq([1, 2]) || c.entries.iter().map(|e| e.0).eq([2, 1])
            })
            .expect("a cut on b and y");
        assert!(activity(clique, &point) > clique.upper);
        for x in [
            [0.0, 0.0, 1.0],
            [6.0, 1.0, 0.0],
            [3.0, 0.0, 1.0],
            [0.0, 0.0, 0.0],
        ] {
            assert!(activity(clique, &x) <= clique.upper + 1e-9, "{x:?}");
            assert!(activity(clique, &x) >= clique.lower - 1e-9, "{x:?}");
        }
    }

    #[test]
    fn both_values_refuted_is_infeasible() {
        // b = 0 and b = 1 both force x1, x2 ≥ 6 (through different rows), and x1 + x2 ≤ 10.
        let mut m = ModelBuilder::new("clash");
        let f = m.family("test");
        let x1 = m.add_var("x1", 0.0, 10.0, VarKind::Continuous, f);
        let x2 = m.add_var("x2", 0.0, 10.0, VarKind::Continuous, f);
        let b = m.add_var("b", 0.0, 1.0, VarKind::Binary, f);
        for (name, x) in [("x1", x1), ("x2", x2)] {
            m.add_row(
                format!("{name}_zero"),
                f,
                &[(x, 1.0), (b, 6.0)],
                6.0,
                f64::INFINITY,
            );
            m.add_row(
                format!("{name}_one"),
                f,
                &[(x, 1.0), (b, -6.0)],
                0.0,
                f64::INFINITY,
            );
        }
        m.add_row("sum", f, &[(x1, 1.0), (x2, 1.0)], f64::NEG_INFINITY, 10.0);
        m.set_objective(Sense::Minimize, &[(x1, 1.0)], 0.0);
        let p = Problem::new(&m.build().expect("valid model"));
        let root = propagated_root(&p, 1000).expect("propagation alone does not refute the root");
        assert!(Probing::run(&p, &root, &mut || true).is_none());
    }

    #[test]
    fn the_objective_cutoff_refutes_values_too_expensive() {
        // min x + 1 with b = 1 forcing x ≥ 5 (x − 5b ≥ 0): against a cutoff of 4 (objective
        // 3 + 1 beaten), b = 1 is refuted; without the cutoff it is not.
        let mut m = ModelBuilder::new("cutoff");
        let f = m.family("test");
        let x = m.add_var("x", 0.0, 10.0, VarKind::Continuous, f);
        let b = m.add_var("b", 0.0, 1.0, VarKind::Binary, f);
        m.add_row("b_costs", f, &[(x, 1.0), (b, -5.0)], 0.0, f64::INFINITY);
        m.set_objective(Sense::Minimize, &[(x, 1.0)], 1.0);
        let p = Problem::new(&m.build().expect("valid model"));
        let root = propagated_root(&p, 1000).expect("root feasible");
        let plain = Probing::run(&p, &root, &mut || true).expect("feasible");
        assert_eq!((plain.root.lb[1], plain.root.ub[1]), (0.0, 1.0));
        let with_cutoff = p.with_objective_cutoff(4.0);
        assert_eq!(with_cutoff.m, p.m + 1);
        let pr = Probing::run(&with_cutoff, &root, &mut || true).expect("b = 0 survives");
        assert_eq!((pr.root.lb[1], pr.root.ub[1]), (0.0, 0.0));
    }

    #[test]
    fn a_stop_request_ends_probing_with_a_valid_result() {
        let p = big_m();
        let root = propagated_root(&p, 1000).expect("root feasible");
        let pr = Probing::run(&p, &root, &mut || false).expect("nothing refuted");
        assert_eq!(pr.probed, 0);
        assert_eq!(pr.root, root);
    }
}

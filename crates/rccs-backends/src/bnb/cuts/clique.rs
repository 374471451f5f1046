//! The conflict graph of the binaries and clique cuts.
//!
//! A *literal* is a binary `x_j` (`2j`) or its complement `1 − x_j` (`2j + 1`). Two literals are in
//! conflict when no feasible point of the root box has both at 1. Conflicts come as cliques:
//!
//! - from rows: in `Σ a_j x_j ≤ β` (a side of any row, the other variables at their least
//!   contribution), the binaries whose coefficients exceed half the slack `β − min activity` are
//!   pairwise in conflict (each with the literal that raises the activity: `x_j` for `a_j > 0`,
//!   `1 − x_j` for `a_j < 0`) — the set-packing rows `Σ x_j ≤ 1`, the one-hot rows of the plan
//!   models, big-M disjunctions between binaries;
//! - from probing: `b = v ⇒ b' = w` is the conflict of `b = v` with `b' = 1 − w`.
//!
//! A clique `K` gives the valid inequality `Σ_{l ∈ K} l ≤ 1`. Separation grows cliques greedily
//! over the literals with a positive LP value (largest first), keeps those whose LP sum exceeds 1,
//! and extends them with further literals in conflict with every member (value 0 at the LP point,
//! so the cut is stronger at no cost in violation).

use super::super::domain::Domain;
use super::super::problem::{CutRow, Problem};
use std::collections::HashSet;

/// Rows longer than this are not scanned for cliques (their pairs would be many).
const MAX_ROW_LEN: usize = 500;

/// Cliques larger than this are kept whole but not expanded into pairwise adjacency.
const MAX_CLIQUE: usize = 5000;

/// Literals whose greedy clique is tried per separation call.
const MAX_STARTS: usize = 200;

/// The conflict graph, as a list of cliques over literals.
#[derive(Debug, Clone, Default)]
pub(crate) struct CliqueTable {
    cliques: Vec<Vec<usize>>,
    /// Cliques containing each literal.
    of: Vec<Vec<usize>>,
    /// Pairs already recorded (as cliques of two).
    pairs: HashSet<(usize, usize)>,
    /// Cliques (sorted) already recorded.
    seen: HashSet<Vec<usize>>,
}

/// The literal of binary `j` at value `value` (1: `x_j`, 0: `1 − x_j`).
pub(crate) fn literal(j: usize, value: bool) -> usize {
    2 * j + usize::from(!value)
}

impl CliqueTable {
    /// The cliques of the rows of `p` over the binaries of the box `d`.
    pub fn from_rows(p: &Problem, d: &Domain) -> Self {
        let mut t = CliqueTable {
            of: vec![Vec::new(); 2 * p.n],
            ..CliqueTable::default()
        };
        let binary = |j: usize| p.integer[j] && d.lb[j] == 0.0 && d.ub[j] == 1.0;
        for i in 0..p.m {
            if p.row_start[i + 1] - p.row_start[i] > MAX_ROW_LEN {
                continue;
            }
            for sign in [1.0, -1.0] {
                let rhs = if sign > 0.0 {
                    p.row_up[i]
                } else {
                    -p.row_lo[i]
                };
                if !rhs.is_finite() {
                    continue;
                }
                // min activity of sign·a·x over the box.
                let mut min_act = 0.0;
                let mut bins: Vec<(f64, usize)> = Vec::new();
                let mut bounded = true;
                for (j, v) in p.row(i) {
                    let a = sign * v;
                    let lo = if a > 0.0 { a * d.lb[j] } else { a * d.ub[j] };
                    if !lo.is_finite() {
                        bounded = false;
                        break;
                    }
                    min_act += lo;
                    if binary(j) {
                        // The literal that raises the activity, and by how much.
                        bins.push((a.abs(), literal(j, a > 0.0)));
                    }
                }
                if !bounded || bins.len() < 2 {
                    continue;
                }
                let slack = rhs - min_act;
                let tol = 1e-9 * (1.0 + rhs.abs());
                bins.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
                // The leading run of pairwise conflicting literals.
                let mut k = 1;
                while k < bins.len() && bins[k - 1].0 + bins[k].0 > slack + tol {
                    k += 1;
                }
                if k >= 2 {
                    let clique: Vec<usize> = bins[..k].iter().map(|b| b.1).collect();
                    t.add(clique);
                }
                // Each later literal with the leading ones it conflicts with.
                for &(w, l) in &bins[k..] {
                    let mut c: Vec<usize> = bins[..k]
                        .iter()
                        .take_while(|b| b.0 + w > slack + tol)
                        .map(|b| b.1)
                        .collect();
                    if c.is_empty() {
                        break;
                    }
                    c.push(l);
                    t.add(c);
                }
            }
        }
        t
    }

    /// Records a clique (at least two literals; a literal and its complement make no sense
    /// together, and such a clique is ignored).
    pub fn add(&mut self, mut clique: Vec<usize>) {
        clique.sort_unstable();
        clique.dedup();
        if clique.len() < 2 || clique.windows(2).any(|w| w[0] / 2 == w[1] / 2) {
            return;
        }
        if clique.len() == 2 {
            if !self.pairs.insert((clique[0], clique[1])) {
                return;
            }
        } else if !self.seen.insert(clique.clone()) {
            return;
        }
        let id = self.cliques.len();
        for &l in &clique {
            if l >= self.of.len() {
                self.of.resize(l + 1, Vec::new());
            }
            self.of[l].push(id);
        }
        self.cliques.push(clique);
    }

    /// Number of cliques.
    pub fn len(&self) -> usize {
        self.cliques.len()
    }

    /// True when the literals `a` and `b` are in conflict.
    pub fn conflict(&self, a: usize, b: usize) -> bool {
        let (x, y) = (a.min(b), a.max(b));
        if self.pairs.contains(&(x, y)) {
            return true;
        }
        let (Some(ca), Some(cb)) = (self.of.get(a), self.of.get(b)) else {
            return false;
        };
        // Both lists ascend: a merge finds a common clique.
        let (mut i, mut k) = (0, 0);
        while i < ca.len() && k < cb.len() {
            match ca[i].cmp(&cb[k]) {
                std::cmp::Ordering::Equal => return true,
                std::cmp::Ordering::Less => i += 1,
                std::cmp::Ordering::Greater => k += 1,
            }
        }
        false
    }

    /// Clique cuts violated by the LP point `x` over the binaries of the box `d`, at most `max`.
    pub fn separate(&self, p: &Problem, d: &Domain, x: &[f64], max: usize) -> Vec<CutRow> {
        let value = |l: usize| {
            let v = x[l / 2];
            if l.is_multiple_of(2) {
                v
            } else {
                1.0 - v
            }
        };
        let free = |j: usize| p.integer[j] && d.lb[j] == 0.0 && d.ub[j] == 1.0;
        // Literals with a positive LP value that take part in some conflict.
        let mut cands: Vec<usize> = (0..self.of.len())
            .filter(|&l| l / 2 < p.n && free(l / 2) && !self.of[l].is_empty())
            .filter(|&l| value(l) > 1e-6)
            .collect();
        cands.sort_by(|&a, &b| value(b).total_cmp(&value(a)).then(a.cmp(&b)));
        let mut out: Vec<CutRow> = Vec::new();
        let mut found: HashSet<Vec<usize>> = HashSet::new();
        for &start in cands.iter().take(MAX_STARTS) {
            if out.len() >= max {
                break;
            }
            let mut clique = vec![start];
            let mut sum = value(start);
            for &l in &cands {
                if l == start || l / 2 == start / 2 {
                    continue;
                }
                if clique
                    .iter()
                    .all(|&m| m / 2 != l / 2 && self.conflict(m, l))
                {
                    clique.push(l);
                    sum += value(l);
                }
            }
            if sum <= 1.0 + 1e-6 || clique.len() < 2 {
                continue;
            }
            // Extend with literals at 0 in conflict with every member: from the cliques of the
            // start literal, which hold its neighbours.
            let mut extra: Vec<usize> = Vec::new();
            for &c in &self.of[start] {
                if self.cliques[c].len() > MAX_CLIQUE {
                    continue;
                }
                for &l in &self.cliques[c] {
                    if l / 2 < p.n
                        && free(l / 2)
                        && !clique.contains(&l)
                        && !extra.contains(&l)
                        && clique
                            .iter()
                            .chain(&extra)
                            .all(|&m| m / 2 != l / 2 && self.conflict(m, l))
                    {
                        extra.push(l);
                    }
                }
            }
            clique.extend(extra);
            clique.sort_unstable();
            if !found.insert(clique.clone()) {
                continue;
            }
            // Σ_{x_j} x_j + Σ_{1−x_j} (1 − x_j) ≤ 1.
            let mut rhs = 1.0;
            let entries: Vec<(usize, f64)> = clique
                .iter()
                .map(|&l| {
                    if l.is_multiple_of(2) {
                        (l / 2, 1.0)
                    } else {
                        rhs -= 1.0;
                        (l / 2, -1.0)
                    }
                })
                .collect();
            out.push(CutRow {
                entries,
                lower: f64::NEG_INFINITY,
                upper: rhs,
            });
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rccs_ir::{ModelBuilder, Sense, VarKind};

    #[test]
    fn pairwise_conflicts_of_rows_give_a_clique_cut() {
        // x0 + x1 ≤ 1, x1 + x2 ≤ 1, x0 + x2 ≤ 1: no row holds x0 + x1 + x2 ≤ 1, the clique does.
        let mut m = ModelBuilder::new("triangle");
        let f = m.family("test");
        let x: Vec<_> = (0..3)
            .map(|i| m.add_var(format!("x{i}"), 0.0, 1.0, VarKind::Binary, f))
            .collect();
        for (a, b) in [(0, 1), (1, 2), (0, 2)] {
            m.add_row(
                format!("r{a}{b}"),
                f,
                &[(x[a], 1.0), (x[b], 1.0)],
                f64::NEG_INFINITY,
                1.0,
            );
        }
        let obj: Vec<_> = x.iter().map(|&v| (v, -1.0)).collect();
        m.set_objective(Sense::Minimize, &obj, 0.0);
        let p = Problem::new(&m.build().expect("valid"));
        let d = Domain::root(&p);
        let t = CliqueTable::from_rows(&p, &d);
        assert!(t.conflict(literal(0, true), literal(1, true)));
        assert!(!t.conflict(literal(0, false), literal(1, true)));
        let cuts = t.separate(&p, &d, &[0.5, 0.5, 0.5], 10);
        assert_eq!(cuts.len(), 1, "{cuts:?}");
        assert_eq!(cuts[0].entries, vec![(0, 1.0), (1, 1.0), (2, 1.0)]);
        assert_eq!(cuts[0].upper, 1.0);
    }

    #[test]
    fn a_big_m_row_between_binaries_is_a_conflict_of_literals() {
        // 4·b0 − 3·b1 ≤ 2: b0 = 1 forces b1 = 1, the conflict of b0 with 1 − b1.
        let mut m = ModelBuilder::new("implication");
        let f = m.family("test");
        let b0 = m.add_var("b0", 0.0, 1.0, VarKind::Binary, f);
        let b1 = m.add_var("b1", 0.0, 1.0, VarKind::Binary, f);
        m.add_row("r", f, &[(b0, 4.0), (b1, -3.0)], f64::NEG_INFINITY, 2.0);
        m.set_objective(Sense::Minimize, &[(b0, -1.0)], 0.0);
        let p = Problem::new(&m.build().expect("valid"));
        let t = CliqueTable::from_rows(&p, &Domain::root(&p));
        assert!(t.conflict(literal(0, true), literal(1, false)));
        assert!(!t.conflict(literal(0, true), literal(1, true)));
    }
}

//! Cutting planes that need no simplex basis: c-MIR and lifted covers of rows and row aggregations,
//! and clique cuts of the conflict graph.
//!
//! | module     | concern |
//! |------------|---------|
//! | `base`     | base inequalities in nonnegative variables (bound and variable-bound substitution) and back |
//! | `cmir`     | complemented mixed-integer rounding |
//! | `knapsack` | lifted knapsack covers and lifted mixed-binary (flow) covers |
//! | `clique`   | the conflict graph of the binaries (rows and probing) and clique cuts |
//!
//! [`Separator::separate`] takes the root LP point and returns violated cuts, each valid for every
//! integer-feasible point of the root box. Base inequalities are every row side, and aggregations
//! of rows along a path (Marchand and Wolsey; HiGHS's `HighsPathSeparator`): starting from a row
//! side tight at the LP point, the continuous variable of the aggregation farthest from its bounds
//! is eliminated with another tight row that holds it, up to [`MAX_PATH`] rows, trying a cut at
//! every step. Each base inequality gives a lifted cover (when its integers are binaries) and a
//! c-MIR; the one of larger efficacy is kept. Only the LP point is used, which is why these cuts
//! suit interior-point relaxations; the Gomory cuts of a simplex tableau do not.

pub(crate) mod base;
pub(crate) mod clique;
pub(crate) mod cmir;
pub(crate) mod knapsack;

use super::domain::Domain;
use super::probing::Probing;
use super::problem::{CutRow, Problem};
use base::{as_row, finish, violation, Accumulator, ContTerm, CutContext, Subst, Transformed};
use base::{VarBound, FEAS_TOL};
use clique::CliqueTable;

/// Rows in one aggregation path, at most.
pub(crate) const MAX_PATH: usize = 6;

/// A cut (in the model's variables) whose largest coefficient is below this share of its base
/// row's largest is rejected as rounding noise.
const NOISE_RATIO: f64 = 1e-9;

/// Least efficacy (violation over the Euclidean norm, cut scaled to a largest coefficient of 1)
/// of a cut that is kept.
pub(crate) const MIN_EFFICACY: f64 = 1e-5;

/// Rows longer than this are not used as base inequalities.
const MAX_BASE_LEN: usize = 1000;

/// What kind of cut a separated row is (statistics).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum CutKind {
    /// Implied-bound cut of probing.
    Implied,
    /// c-MIR of a base inequality.
    Mir,
    /// Lifted (knapsack or mixed-binary) cover.
    Cover,
    /// Clique of the conflict graph.
    Clique,
}

/// A separated cut with its efficacy at the LP point.
#[derive(Debug, Clone)]
pub(crate) struct Cut {
    pub row: CutRow,
    pub efficacy: f64,
    pub kind: CutKind,
}

/// The separators of the root cut loop, with what they keep from round to round.
pub(crate) struct Separator {
    vlb: Vec<Vec<VarBound>>,
    vub: Vec<Vec<VarBound>>,
    cliques: CliqueTable,
    acc: Accumulator,
}

impl Separator {
    /// Separators for `p` over the root box `root`, with the variable bounds and conflicts that
    /// probing found.
    pub fn new(p: &Problem, root: &Domain, probing: Option<&Probing>) -> Self {
        let (vlb, vub) = match probing {
            Some(pr) => pr.variable_bounds(p),
            None => (vec![Vec::new(); p.n], vec![Vec::new(); p.n]),
        };
        let mut cliques = CliqueTable::from_rows(p, root);
        if let Some(pr) = probing {
            for (a, b) in pr.conflicts(p) {
                cliques.add(vec![a, b]);
            }
        }
        Separator {
            vlb,
            vub,
            cliques,
            acc: Accumulator::new(p.n),
        }
    }

    /// Number of cliques of the conflict graph.
    pub fn clique_count(&self) -> usize {
        self.cliques.len()
    }

    /// Cuts violated by the LP point `x` (sorted by efficacy, largest first), from the rows of
    /// `p` (cuts added before included) over the root box `root`.
    pub fn separate(&mut self, p: &Problem, root: &Domain, x: &[f64]) -> Vec<Cut> {
        let mut acc = std::mem::replace(&mut self.acc, Accumulator::new(0));
        let ctx = CutContext {
            p,
            root,
            x,
            vlb: &self.vlb,
            vub: &self.vub,
        };
        let mut out = Vec::new();
        // Row sides as `s·a·x ≤ s·rhs`, with their slack at x.
        let act: Vec<f64> = (0..p.m)
            .map(|i| p.row(i).map(|(j, v)| v * x[j]).sum())
            .collect();
        let tight = |i: usize, sign: f64| {
            let rhs = if sign > 0.0 {
                p.row_up[i]
            } else {
                -p.row_lo[i]
            };
            rhs.is_finite() && rhs - sign * act[i] <= FEAS_TOL * (1.0 + rhs.abs())
        };
        // Tight row sides holding each continuous column (for the aggregation paths).
        let mut col_rows: Vec<Vec<(usize, f64)>> = vec![Vec::new(); p.n];
        for i in 0..p.m {
            if p.row_start[i + 1] - p.row_start[i] > MAX_BASE_LEN {
                continue;
            }
            for sign in [1.0, -1.0] {
                if !tight(i, sign) || (sign < 0.0 && p.row_lo[i] == p.row_up[i]) {
                    continue;
                }
                for (j, _) in p.row(i) {
                    if !p.integer[j] {
                        col_rows[j].push((i, sign));
                    }
                }
            }
        }
        let dist: Vec<f64> = (0..p.n)
            .map(|j| {
                if p.integer[j] || root.ub[j] - root.lb[j] <= 1e-9 {
                    0.0
                } else {
                    ctx.bound_distance(j)
                }
            })
            .collect();
        let mut path: Vec<usize> = Vec::with_capacity(MAX_PATH);
        for i in 0..p.m {
            if p.row_start[i + 1] - p.row_start[i] > MAX_BASE_LEN {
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
                // The single row side first.
                let entries: Vec<(usize, f64)> = p.row(i).map(|(j, v)| (j, sign * v)).collect();
                if let Some(c) = generate(&ctx, &entries, rhs, &mut acc) {
                    out.push(c);
                    continue;
                }
                if !tight(i, sign) {
                    continue;
                }
                // The aggregation path from this tight side.
                path.clear();
                path.push(i);
                for (j, v) in &entries {
                    acc.add(*j, *v);
                }
                let mut agg = acc.take(0.0);
                let mut agg_rhs = rhs;
                while path.len() < MAX_PATH {
                    // The continuous column farthest from its bounds.
                    let Some(&(col, coef)) = agg
                        .iter()
                        .filter(|&&(j, v)| dist[j] > 0.0 && v != 0.0)
                        .max_by(|a, b| dist[a.0].total_cmp(&dist[b.0]).then(b.0.cmp(&a.0)))
                    else {
                        break;
                    };
                    // A tight side with a weight λ ≥ 0 that cancels it (equalities: either
                    // sign).
                    let next = col_rows[col].iter().find_map(|&(r, s)| {
                        if path.contains(&r) {
                            return None;
                        }
                        let a = p.row(r).find(|e| e.0 == col).map_or(0.0, |e| e.1);
                        if a == 0.0 {
                            return None;
                        }
                        let eq = p.row_lo[r] == p.row_up[r];
                        let s = if eq { -(coef * a).signum() } else { s };
                        let w = -coef / (s * a);
                        (w > 0.0 && (1e-6..=1e6).contains(&w)).then_some((r, s, w))
                    });
                    let Some((r, s, w)) = next else {
                        break;
                    };
                    path.push(r);
                    for &(j, v) in &agg {
                        acc.add(j, v);
                    }
                    for (j, v) in p.row(r) {
                        acc.add(j, w * s * v);
                    }
                    // λ·(s·a_r·x ≤ s·side).
                    let side = if s > 0.0 { p.row_up[r] } else { p.row_lo[r] };
                    agg_rhs += w * s * side;
                    agg = acc.take(0.0);
                    // The eliminated column is cancelled up to rounding: relax what is left of
                    // it with its bound.
                    if let Some(k) = agg.iter().position(|e| e.0 == col) {
                        let v = agg[k].1;
                        let b = if v > 0.0 { root.lb[col] } else { root.ub[col] };
                        if b.is_finite() {
                            agg_rhs -= v * b;
                            agg.swap_remove(k);
                            agg.sort_unstable_by_key(|e| e.0);
                        }
                    }
                    if let Some(c) = generate(&ctx, &agg, agg_rhs, &mut acc) {
                        out.push(c);
                        break;
                    }
                }
            }
        }
        let cliques = self.cliques.separate(p, root, x, 2 * p.n.max(50));
        for row in cliques {
            let (_, eff) = violation(&row.entries, row.upper, x);
            if eff > MIN_EFFICACY {
                out.push(Cut {
                    row,
                    efficacy: eff,
                    kind: CutKind::Clique,
                });
            }
        }
        self.acc = acc;
        out.sort_by(|a, b| b.efficacy.total_cmp(&a.efficacy));
        out
    }
}

/// The best cut (lifted cover or c-MIR) of the base inequality `Σ entries ≤ rhs` violated at the
/// LP point, in the model's variables.
fn generate(
    ctx: &CutContext<'_>,
    entries: &[(usize, f64)],
    rhs: f64,
    acc: &mut Accumulator,
) -> Option<Cut> {
    // Integers are needed, directly or through a variable bound of a continuous column.
    let integers = |j: usize| ctx.p.integer[j] || !ctx.vub[j].is_empty() || !ctx.vlb[j].is_empty();
    if !entries.iter().any(|e| integers(e.0)) {
        return None;
    }
    let t = ctx.transform(entries, rhs, acc)?;
    let (t, scale) = preprocess(t)?;
    let unbounded = t.ints.iter().any(|k| !k.upper.is_finite());
    let cover = if unbounded {
        None
    } else {
        knapsack::lifted_cover(&t).filter(|c| c.1 > MIN_EFFICACY)
    };
    let min_mir = MIN_EFFICACY + cover.as_ref().map_or(0.0, |c| c.1);
    let (cut, kind) = match cmir::cmir(&t, min_mir, scale) {
        Some((c, _)) => (c, CutKind::Mir),
        None => (cover?.0, CutKind::Cover),
    };
    let base_max = entries.iter().fold(0.0f64, |m, e| m.max(e.1.abs()));
    let (entries, rhs) = cut.untransform(acc);
    // A cut whose coefficients are all far below the base row's is made of cancellations:
    // scaled up by `finish`, its rounding noise would become a coefficient of 1.
    let cut_max = entries.iter().fold(0.0f64, |m, e| m.max(e.1.abs()));
    if cut_max < NOISE_RATIO * base_max {
        return None;
    }
    let (entries, rhs) = finish(ctx.root, entries, rhs)?;
    let (viol, eff) = violation(&entries, rhs, ctx.x);
    (viol > FEAS_TOL && eff > MIN_EFFICACY).then(|| Cut {
        row: as_row(entries, rhs),
        efficacy: eff,
        kind,
    })
}

/// Scales a transformed base inequality to a largest coefficient near 1 (a power of two, at most
/// 1024), turns integers with tiny coefficients into continuous terms, and rejects inequalities
/// without integers or that no point of the box can violate. Returns the scale applied.
fn preprocess(mut t: Transformed) -> Option<(Transformed, f64)> {
    let max_abs = t
        .ints
        .iter()
        .map(|k| k.coef.abs())
        .chain(t.conts.iter().map(|c| c.coef.abs()))
        .fold(0.0f64, f64::max);
    if max_abs == 0.0 || !max_abs.is_finite() {
        return None;
    }
    let exp = max_abs.log2().floor() as i32 + 1;
    let scale = 2f64.powi((-exp).min(10));
    t.rhs *= scale;
    for k in &mut t.ints {
        k.coef *= scale;
    }
    for c in &mut t.conts {
        c.coef *= scale;
    }
    let mut ints = Vec::with_capacity(t.ints.len());
    for k in t.ints {
        if k.coef.abs() > 10.0 * FEAS_TOL {
            ints.push(k);
            continue;
        }
        if k.coef > 0.0 {
            continue;
        }
        let subst = if k.complemented {
            Subst::Upper(k.ub)
        } else {
            Subst::Lower(k.lb)
        };
        t.conts.push(ContTerm {
            col: k.col,
            coef: k.coef,
            value: k.value,
            subst,
        });
    }
    t.ints = ints;
    if t.ints.is_empty() {
        return None;
    }
    let max_act: f64 = t
        .ints
        .iter()
        .filter(|k| k.coef > 0.0)
        .map(|k| k.coef * k.upper)
        .sum();
    if max_act <= t.rhs + FEAS_TOL {
        return None;
    }
    Some((t, scale))
}

#[cfg(all(test, feature = "highs"))]
mod tests {
    use super::*;
    use crate::bnb::heuristics::propagated_root;
    use crate::bnb::lp::{LpStatus, LpWorker};
    use crate::highs_backend::HighsBackend;
    use crate::{Backend, SolveOptions};
    use rccs_ir::mps::read_mps_file;
    use std::sync::atomic::AtomicBool;
    use std::sync::Arc;

    /// Runs `rounds` rounds of separation on `file` (a MIPLIB fixture) and checks every cut at the
    /// optimum HiGHS finds; returns the number of cuts.
    fn cuts_keep_the_optimum(file: &str, rounds: usize) -> usize {
        let dir = if std::path::Path::new(file)
            .extension()
            .is_some_and(|e| e == "mps")
            && ["lseu.mps", "sp150x300d.mps"].contains(&file)
        {
            "../../benches/data/miplib"
        } else {
            "../../tests/data/miplib"
        };
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join(dir)
            .join(file);
        let model = read_mps_file(&path).expect("fixture");
        let report = HighsBackend
            .solve(&model, &SolveOptions::default(), &mut ())
            .expect("highs");
        let opt = report.x.expect("an optimum");
        let mut p = Problem::new(&model);
        let root = propagated_root(&p, 100_000).expect("feasible root");
        let probing = Probing::run(&p, &root, &mut || true).expect("feasible");
        let root = probing.root.clone();
        for (j, &v) in opt.iter().enumerate() {
            assert!(
                root.lb[j] - 1e-6 <= v && v <= root.ub[j] + 1e-6,
                "probing cut off the optimum at {j}"
            );
        }
        let mut sep = Separator::new(&p, &root, Some(&probing));
        let stop = Arc::new(AtomicBool::new(false));
        let mut total = 0;
        for round in 0..rounds {
            let mut lp = LpWorker::new(&p, Arc::clone(&stop), None, 100);
            let r = lp.solve(&root);
            drop(lp);
            let (LpStatus::Optimal, Some(x)) = (r.status, r.x) else {
                break;
            };
            let cuts = sep.separate(&p, &root, &x);
            if cuts.is_empty() {
                break;
            }
            for c in &cuts {
                let act: f64 = c.row.entries.iter().map(|&(j, v)| v * opt[j]).sum();
                let scale: f64 = c.row.entries.iter().map(|&(j, v)| (v * opt[j]).abs()).sum();
                let tol = 1e-6 * (1.0 + scale + c.row.upper.abs());
                assert!(
                    act <= c.row.upper + tol,
                    "{file} round {round}: {:?} cut {:?} violated at the optimum: {act} > {}",
                    c.kind,
                    c.row,
                    c.row.upper
                );
            }
            total += cuts.len();
            let rows: Vec<CutRow> = cuts.into_iter().map(|c| c.row).collect();
            p = p.with_rows(&rows);
        }
        total
    }

    #[test]
    fn cuts_keep_the_optimum_of_rgn() {
        assert!(cuts_keep_the_optimum("rgn.mps", 10) > 0);
    }

    #[test]
    fn cuts_keep_the_optimum_of_egout() {
        assert!(cuts_keep_the_optimum("egout.mps", 10) > 0);
    }

    /// Knapsack covers (lseu) and flow covers of aggregated flow rows with variable upper bounds
    /// (sp150x300d, a fixed-charge network).
    #[test]
    fn cuts_keep_the_optimum_of_lseu_and_sp150x300d() {
        assert!(cuts_keep_the_optimum("lseu.mps", 10) > 0);
        assert!(cuts_keep_the_optimum("sp150x300d.mps", 10) > 0);
    }

    #[test]
    fn cuts_keep_the_optimum_of_gt2_and_p01() {
        assert!(cuts_keep_the_optimum("gt2.mps", 10) > 0);
        // p01's root LP is integral after probing: no cut, and nothing to check.
        cuts_keep_the_optimum("p01.mps", 10);
    }
}

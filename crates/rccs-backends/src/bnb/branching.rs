//! Branching variable selection: most-fractional, or pseudocost with reliability (strong-branching init).
//!
//! Pseudocosts are the average bound gain per unit of fractionality observed when branching down or
//! up on a variable. With [`Branching::Pseudocost`], a candidate whose pseudocosts rest on fewer than
//! `reliability` observations in a direction is evaluated by strong branching (two LP solves with the
//! bound changed) first, at most `strong_candidates` per node; the observations go into the shared
//! pseudocost table when the node's result is merged (in node order, so the table is deterministic).
//! The score of a candidate is the product `max(ψ⁻f⁻, ε) · max(ψ⁺f⁺, ε)`.

use super::domain::Domain;
use super::lp::{LpStatus, LpWorker};
use super::problem::{Problem, INT_TOL};

/// How the branching variable is chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Branching {
    /// The integer variable whose LP value is farthest from an integer.
    MostFractional,
    /// Pseudocost branching; unreliable pseudocosts are initialised by strong branching.
    #[default]
    Pseudocost,
}

/// One observed bound gain per unit change of a variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Observation {
    /// Variable.
    pub var: usize,
    /// Up branch (else down).
    pub up: bool,
    /// Bound gain divided by the distance moved.
    pub per_unit: f64,
}

/// Pseudocost sums and counts per variable and direction.
#[derive(Debug, Clone, Default)]
pub(crate) struct Pseudocosts {
    sum: [Vec<f64>; 2],
    count: [Vec<u32>; 2],
    total: [f64; 2],
    total_count: [u32; 2],
}

impl Pseudocosts {
    /// Empty pseudocosts for `n` variables.
    pub fn new(n: usize) -> Self {
        Pseudocosts {
            sum: [vec![0.0; n], vec![0.0; n]],
            count: [vec![0; n], vec![0; n]],
            total: [0.0; 2],
            total_count: [0; 2],
        }
    }

    /// Records one observation.
    pub fn record(&mut self, o: &Observation) {
        if !o.per_unit.is_finite() || o.per_unit < 0.0 {
            return;
        }
        let k = usize::from(o.up);
        self.sum[k][o.var] += o.per_unit;
        self.count[k][o.var] += 1;
        self.total[k] += o.per_unit;
        self.total_count[k] += 1;
    }

    fn value(&self, j: usize, up: bool) -> f64 {
        let k = usize::from(up);
        if self.count[k][j] > 0 {
            self.sum[k][j] / f64::from(self.count[k][j])
        } else if self.total_count[k] > 0 {
            self.total[k] / f64::from(self.total_count[k])
        } else {
            1.0
        }
    }

    fn reliable(&self, j: usize, reliability: u32) -> bool {
        self.count[0][j] >= reliability && self.count[1][j] >= reliability
    }
}

/// Settings of variable selection that the node evaluation needs.
#[derive(Debug, Clone, Copy)]
pub(crate) struct SelectParams {
    pub rule: Branching,
    pub reliability: u32,
    pub strong_candidates: usize,
    pub strong_max_depth: u32,
}

/// The chosen branching: variable, its LP value, and strong-branching child bounds if computed.
#[derive(Debug, Clone)]
pub(crate) struct Choice {
    pub var: usize,
    pub value: f64,
    /// Safe bounds of the (down, up) children from strong branching; `None` if not computed.
    pub child_bounds: Option<(f64, f64)>,
    /// Down / up child proven infeasible by strong branching.
    pub infeasible: (bool, bool),
}

fn score(down: f64, up: f64) -> f64 {
    const EPS: f64 = 1e-6;
    down.max(EPS) * up.max(EPS)
}

/// Fractional integer candidates of `x` (variables not fixed in `d`), ascending index.
pub(crate) fn candidates(p: &Problem, d: &Domain, x: &[f64]) -> Vec<usize> {
    p.int_vars
        .iter()
        .copied()
        .filter(|&j| d.lb[j] < d.ub[j] && Problem::frac(x[j]) > INT_TOL)
        .collect()
}

/// Chooses the branching variable among `cands` (non-empty). Strong-branching LPs go through `lp`;
/// their observations are appended to `obs`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn select(
    d: &Domain,
    x: &[f64],
    node_obj: f64,
    depth: u32,
    cands: &[usize],
    pc: &Pseudocosts,
    params: &SelectParams,
    lp: &mut LpWorker<'_>,
    obs: &mut Vec<Observation>,
) -> Choice {
    let most_fractional = || {
        let mut best = cands[0];
        let mut best_f = -1.0;
        for &j in cands {
            let f = x[j] - x[j].floor();
            let m = f.min(1.0 - f);
            if m > best_f + 1e-12 {
                best_f = m;
                best = j;
            }
        }
        best
    };
    match params.rule {
        Branching::MostFractional => Choice {
            var: most_fractional(),
            value: x[most_fractional()],
            child_bounds: None,
            infeasible: (false, false),
        },
        Branching::Pseudocost => {
            // Strong branching on unreliable candidates, most fractional first.
            let mut strong: Vec<(usize, f64, f64, bool, bool)> = Vec::new();
            if depth <= params.strong_max_depth && params.strong_candidates > 0 {
                let mut unreliable: Vec<usize> = cands
                    .iter()
                    .copied()
                    .filter(|&j| !pc.reliable(j, params.reliability))
                    .collect();
                unreliable.sort_by(|&a, &b| {
                    let fa = Problem::frac(x[a]);
                    let fb = Problem::frac(x[b]);
                    fb.total_cmp(&fa).then(a.cmp(&b))
                });
                unreliable.truncate(params.strong_candidates);
                let mut child = d.clone();
                for &j in &unreliable {
                    let (l, u) = (d.lb[j], d.ub[j]);
                    let fl = x[j].floor();
                    let mut gains = [0.0f64; 2];
                    let mut bounds = [f64::NEG_INFINITY; 2];
                    let mut infeasible = [false; 2];
                    let mut aborted = false;
                    for (k, up) in [false, true].into_iter().enumerate() {
                        if up {
                            child.lb[j] = fl + 1.0;
                            child.ub[j] = u;
                        } else {
                            child.lb[j] = l;
                            child.ub[j] = fl;
                        }
                        let r = lp.solve(&child);
                        let dist = if up { fl + 1.0 - x[j] } else { x[j] - fl };
                        match r.status {
                            LpStatus::Optimal => {
                                bounds[k] = r.bound;
                                let gain = (r.obj - node_obj).max(0.0);
                                gains[k] = gain;
                                obs.push(Observation {
                                    var: j,
                                    up,
                                    per_unit: gain / dist.max(1e-9),
                                });
                            }
                            LpStatus::Infeasible => {
                                infeasible[k] = true;
                                bounds[k] = f64::INFINITY;
                                gains[k] = f64::INFINITY;
                            }
                            LpStatus::Aborted => aborted = true,
                            _ => {}
                        }
                    }
                    child.lb[j] = l;
                    child.ub[j] = u;
                    if aborted {
                        break;
                    }
                    strong.push((j, bounds[0], bounds[1], infeasible[0], infeasible[1]));
                    let _ = gains;
                }
            }
            // Any strong-branched candidate with an infeasible side is the best choice at once.
            if let Some(&(j, bd, bu, id, iu)) = strong.iter().find(|s| s.3 || s.4) {
                return Choice {
                    var: j,
                    value: x[j],
                    child_bounds: Some((bd, bu)),
                    infeasible: (id, iu),
                };
            }
            let mut best = cands[0];
            let mut best_score = f64::NEG_INFINITY;
            for &j in cands {
                let f = x[j] - x[j].floor();
                let (down, up) = match strong.iter().find(|s| s.0 == j) {
                    Some(&(_, bd, bu, _, _)) if bd.is_finite() && bu.is_finite() => {
                        ((bd - node_obj).max(0.0), (bu - node_obj).max(0.0))
                    }
                    _ => (pc.value(j, false) * f, pc.value(j, true) * (1.0 - f)),
                };
                let s = score(down, up);
                if s > best_score * (1.0 + 1e-9) {
                    best_score = s;
                    best = j;
                }
            }
            let child_bounds = strong
                .iter()
                .find(|s| s.0 == best)
                .map(|&(_, bd, bu, _, _)| (bd, bu));
            Choice {
                var: best,
                value: x[best],
                child_bounds,
                infeasible: (false, false),
            }
        }
    }
}

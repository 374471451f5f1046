//! Primal heuristics: completion of integer assignments, rounding with propagation, fractional
//! diving, the feasibility pump, and the MIP start.
//!
//! Every solution they return has passed the IR's exact checker at the default tolerances, so an
//! incumbent is never a point that only looks feasible to the interior-point solver: integer values
//! are set exactly, the continuous part comes from an LP with the integers fixed, clamped into the
//! variable bounds, and the whole vector is checked.

use super::domain::{propagate, propagate_from, Domain};
use super::lp::{LpResult, LpStatus, LpWorker};
use super::presolve::Postsolve;
use super::problem::{Problem, INT_TOL};
use crate::MipStart;
use rccs_ir::check::{check_solution, Tolerances};
use rccs_ir::MilpModel;

/// The original model and the way back to it, when the solve runs on a presolved model.
#[derive(Clone, Copy)]
pub(crate) struct Original<'a> {
    /// The model as given.
    pub model: &'a MilpModel,
    /// Maps a solution of the presolved model back.
    pub postsolve: &'a Postsolve,
}

/// What the heuristics need to see of the solve.
pub(crate) struct Context<'a> {
    /// The model solved (for the exact checker): the presolved one when [`Context::original`]
    /// is set.
    pub model: &'a MilpModel,
    /// The original model, when `model` is presolved.
    pub original: Option<Original<'a>>,
    /// Its internal form.
    pub problem: &'a Problem,
    /// The root domain after propagation.
    pub root: &'a Domain,
    /// Row visits allowed per propagation call.
    pub prop_budget: usize,
}

/// Rounds without a rounding 1 % closer to its LP point after which the feasibility pump stops.
const PUMP_STALL: usize = 5;

/// A checked solution: internal objective and the full vector.
pub(crate) type Solution = (f64, Vec<f64>);

impl Context<'_> {
    fn has_continuous(&self) -> bool {
        self.problem.int_vars.len() < self.problem.n
    }

    /// Checks `x` with the IR's checker (and, after presolve, its mapped-back point against the
    /// original model); returns it with its internal objective if feasible.
    pub fn accept(&self, x: Vec<f64>) -> Option<Solution> {
        let tol = Tolerances::default();
        if !check_solution(self.model, &x, &tol).is_feasible(&tol) {
            return None;
        }
        if let Some(o) = self.original {
            let full = o.postsolve.solution(&x);
            let check = check_solution(o.model, &full, &tol);
            if !check.is_feasible(&tol) {
                log::debug!("bnb: a presolved solution fails the original model: {check}");
                return None;
            }
        }
        Some((self.problem.objective(&x), x))
    }

    /// A solution in the original model's columns with its objective there (model sense): what
    /// the recorder and the report get.
    pub fn original_solution(&self, s: &Solution) -> (f64, Vec<f64>) {
        match self.original {
            Some(o) => {
                let x = o.postsolve.solution(&s.1);
                (o.model.objective_value(&x), x)
            }
            None => (self.problem.to_model(s.0), s.1.clone()),
        }
    }

    /// Completes a domain in which every integer variable is fixed: the continuous part by one LP.
    pub fn complete(&self, lp: &mut LpWorker<'_>, d: &Domain) -> Option<Solution> {
        let p = self.problem;
        if !self.has_continuous() {
            return self.accept(d.lb.clone());
        }
        // How far outside its bounds a continuous value may stay: half the checker's tolerance.
        let slack = 0.5 * Tolerances::default().absolute;
        // The LP point with the integers at their fixed values and the continuous values clamped
        // to their bounds; then, if different, the point with only the values farther than
        // `slack` outside clamped (clamping a value 1e-10 below 0 moves a row with coefficient
        // 1e4 by 1e-6: netlib's perold).
        let points = |r: LpResult| -> Vec<Vec<f64>> {
            let Some(mut x) = r.x.filter(|_| r.status == LpStatus::Optimal) else {
                return Vec::new();
            };
            for (j, xj) in x.iter_mut().enumerate() {
                if p.integer[j] {
                    *xj = d.lb[j];
                }
            }
            let mut loose = x.clone();
            for (j, xj) in loose.iter_mut().enumerate() {
                if *xj < p.lb[j] - slack || *xj > p.ub[j] + slack {
                    *xj = xj.clamp(p.lb[j], p.ub[j]);
                }
            }
            let clamped: Vec<f64> = x
                .iter()
                .enumerate()
                .map(|(j, v)| v.clamp(p.lb[j], p.ub[j]))
                .collect();
            if loose == clamped {
                vec![clamped]
            } else {
                vec![clamped, loose]
            }
        };
        // An interior-point solution meets clarabel's tolerances, which are relative to the
        // data's norms; when that is not within the checker's, solve again more precisely.
        points(lp.solve(d))
            .into_iter()
            .find_map(|x| self.accept(x))
            .or_else(|| {
                points(lp.solve_precise(d))
                    .into_iter()
                    .find_map(|x| self.accept(x))
            })
    }

    /// Rounds the integer variables of `x`, most nearly integral first, propagating after each
    /// fixing (trying the other rounding when one fails), then completes the continuous part.
    pub fn round(&self, lp: &mut LpWorker<'_>, d: &Domain, x: &[f64]) -> Option<Solution> {
        let p = self.problem;
        let mut dom = d.clone();
        let mut order: Vec<usize> = p
            .int_vars
            .iter()
            .copied()
            .filter(|&j| dom.lb[j] < dom.ub[j])
            .collect();
        order.sort_by(|&a, &b| {
            Problem::frac(x[a])
                .total_cmp(&Problem::frac(x[b]))
                .then(a.cmp(&b))
        });
        for j in order {
            if dom.lb[j] == dom.ub[j] {
                continue;
            }
            let v = x[j].clamp(dom.lb[j], dom.ub[j]);
            let first = v.round();
            let second = if first > v { first - 1.0 } else { first + 1.0 };
            dom = [first, second]
                .into_iter()
                .filter(|&t| t >= dom.lb[j] && t <= dom.ub[j])
                .find_map(|t| dom.fixed(p, j, t, self.prop_budget))?;
        }
        if !dom.integers_fixed(p) {
            return None;
        }
        self.complete(lp, &dom)
    }

    /// Fractional diving from the LP solution `x` of domain `d`: bound the least fractional
    /// variable towards its nearest integer, propagate, re-solve; at most `max_lps` LP solves.
    /// A direction whose LP bound reaches `cutoff` (internal objective; the incumbent's pruning
    /// threshold, or infinity) holds nothing better than the incumbent and counts as failed, like
    /// an infeasible one. `keep_going` is asked before every LP; `false` abandons the dive (a stop
    /// request).
    pub fn dive(
        &self,
        lp: &mut LpWorker<'_>,
        d: &Domain,
        x: &[f64],
        max_lps: usize,
        cutoff: f64,
        keep_going: &mut dyn FnMut() -> bool,
    ) -> Option<Solution> {
        let p = self.problem;
        let mut dom = d.clone();
        let mut x = x.to_vec();
        for _ in 0..max_lps {
            if !keep_going() {
                return None;
            }
            let cands: Vec<usize> = p
                .int_vars
                .iter()
                .copied()
                .filter(|&j| dom.lb[j] < dom.ub[j] && Problem::frac(x[j]) > INT_TOL)
                .collect();
            if cands.is_empty() {
                let mut fixed = dom.clone();
                for &j in &p.int_vars {
                    let v = x[j].round().clamp(fixed.lb[j], fixed.ub[j]);
                    fixed.lb[j] = v;
                    fixed.ub[j] = v;
                }
                return self.complete(lp, &fixed);
            }
            let mut best = cands[0];
            for &j in &cands {
                if Problem::frac(x[j]) < Problem::frac(x[best]) {
                    best = j;
                }
            }
            let j = best;
            let v = x[j];
            let down = v - v.floor() < 0.5;
            let mut moved = false;
            for dir_down in [down, !down] {
                let mut trial = dom.clone();
                if dir_down {
                    trial.ub[j] = v.floor();
                } else {
                    trial.lb[j] = v.floor() + 1.0;
                }
                if trial.lb[j] > trial.ub[j]
                    || !propagate_from(p, &mut trial, &[j], self.prop_budget)
                {
                    continue;
                }
                let r = lp.solve(&trial);
                match r.status {
                    LpStatus::Optimal if r.bound >= cutoff => {}
                    LpStatus::Optimal => {
                        if let Some(nx) = r.x {
                            x = nx;
                            dom = trial;
                            moved = true;
                            break;
                        }
                    }
                    LpStatus::Aborted => return None,
                    _ => {}
                }
            }
            if !moved {
                return None;
            }
            // Cheap completion attempt on the way down.
            if let Some(s) = self.round_no_lp(&dom, &x) {
                return Some(s);
            }
        }
        None
    }

    /// The (objective) feasibility pump of Fischetti, Glover and Lodi, with the objective scheme of
    /// Achterberg and Berthold: from the LP point `x`, round the integers to `x̃`; try to fix
    /// them to `x̃` one at a time with propagation (the other value where one fails, as
    /// [`Context::round`]) and complete the continuous part (one LP); otherwise solve the LP
    /// whose objective is the L1 distance to `x̃` over the integers at a bound of their domain
    /// (blended with the problem's objective at a weight `α = 0.9^round`), and
    /// round its point again. A rounding seen before (a cycle) flips the integers whose LP values
    /// lie farthest from it. At most `max_rounds` rounds; `keep_going` is asked before each.
    ///
    /// The interior-point relaxations give no vertices, so a distance LP's point is often the
    /// centre of an optimal face; the flips and the completion attempts of every round are what
    /// make the pump converge here, not integrality of the LP points.
    pub fn feasibility_pump(
        &self,
        lp: &mut LpWorker<'_>,
        d: &Domain,
        x: &[f64],
        max_rounds: usize,
        keep_going: &mut dyn FnMut() -> bool,
    ) -> Option<Solution> {
        let p = self.problem;
        let free: Vec<usize> = p
            .int_vars
            .iter()
            .copied()
            .filter(|&j| d.lb[j] < d.ub[j])
            .collect();
        if free.is_empty() {
            return None;
        }
        let c_norm = p.c.iter().map(|v| v * v).sum::<f64>().sqrt();
        // The distance objective has norm about √|free|; scale c to it.
        let c_scale = if c_norm > 0.0 {
            (free.len() as f64).sqrt() / c_norm
        } else {
            0.0
        };
        let mut alpha = 1.0_f64;
        let mut x = x.to_vec();
        let mut seen: Vec<Vec<f64>> = Vec::new();
        // A small deterministic generator for the number of flips.
        let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
        // The pump gives up after PUMP_STALL rounds without a closer rounding (three_relays: the
        // best distance came at round 3 of 20, and the other 17 rounds found nothing).
        let (mut best_dist, mut stalled) = (f64::INFINITY, 0usize);
        for _ in 0..max_rounds {
            if !keep_going() {
                return None;
            }
            let mut target: Vec<f64> = free
                .iter()
                .map(|&j| x[j].round().clamp(d.lb[j], d.ub[j]))
                .collect();
            if seen.contains(&target) {
                // Cycle: flip the integers farthest from their rounding (at least 10, up to 30).
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                let flips = 10 + (state % 21) as usize;
                let mut by_distance: Vec<usize> = (0..free.len()).collect();
                by_distance.sort_by(|&a, &b| {
                    let da = (x[free[a]] - target[a]).abs();
                    let db = (x[free[b]] - target[b]).abs();
                    db.total_cmp(&da).then(a.cmp(&b))
                });
                for &k in by_distance.iter().take(flips) {
                    let j = free[k];
                    let t = target[k];
                    target[k] = if t + 1.0 <= d.ub[j] && (x[j] >= t || t - 1.0 < d.lb[j]) {
                        t + 1.0
                    } else if t - 1.0 >= d.lb[j] {
                        t - 1.0
                    } else {
                        t
                    };
                }
            }
            // Completion attempt: the rounding fixed one variable at a time with propagation
            // (the other value where a fixing fails), the continuous part by one LP.
            let mut y = x.clone();
            for (k, &j) in free.iter().enumerate() {
                y[j] = target[k];
            }
            let found = self.round(lp, d, &y);
            let dist: f64 = free
                .iter()
                .zip(&target)
                .map(|(&j, t)| (x[j] - t).abs())
                .sum();
            if log::log_enabled!(log::Level::Debug) {
                log::debug!(
                    "bnb pump: distance {dist:.3}, rounding completes: {}",
                    found.is_some()
                );
            }
            if found.is_some() {
                return found;
            }
            if dist < 0.99 * best_dist {
                (best_dist, stalled) = (dist, 0);
            } else {
                stalled += 1;
                if stalled >= PUMP_STALL {
                    return None;
                }
            }
            // The distance LP.
            alpha *= 0.9;
            let mut q: Vec<f64> = p.c.iter().map(|v| alpha * c_scale * v).collect();
            for (k, &j) in free.iter().enumerate() {
                if target[k] <= d.lb[j] {
                    q[j] += 1.0 - alpha;
                } else if target[k] >= d.ub[j] {
                    q[j] -= 1.0 - alpha;
                }
            }
            seen.push(target);
            if seen.len() > 50 {
                seen.remove(0);
            }
            x = lp.solve_point(d, q)?;
        }
        None
    }

    /// Rounding without any LP (pure-integer models only).
    fn round_no_lp(&self, d: &Domain, x: &[f64]) -> Option<Solution> {
        if self.has_continuous() {
            return None;
        }
        let p = self.problem;
        let mut y = d.lb.clone();
        for &j in &p.int_vars {
            y[j] = x[j].round().clamp(d.lb[j], d.ub[j]);
        }
        self.accept(y)
    }

    /// Turns a MIP start into a checked solution: a full start as given (integers rounded), else
    /// the given integer values fixed and the rest completed by propagation, LP and rounding.
    pub fn mip_start(&self, lp: &mut LpWorker<'_>, start: &MipStart) -> Option<Solution> {
        let p = self.problem;
        if let Some(x) = start.as_full() {
            let mut y = x.to_vec();
            for &j in &p.int_vars {
                y[j] = y[j].round();
            }
            if let Some(s) = self.accept(y) {
                return Some(s);
            }
        }
        let mut dom = self.root.clone();
        let mut fixed = Vec::new();
        for (v, value) in start.pairs() {
            let j = v.0;
            if j < p.n && p.integer[j] {
                let t = value.round().clamp(dom.lb[j], dom.ub[j]);
                dom.lb[j] = t;
                dom.ub[j] = t;
                fixed.push(j);
            }
        }
        if !propagate_from(p, &mut dom, &fixed, self.prop_budget) {
            return None;
        }
        if dom.integers_fixed(p) {
            return self.complete(lp, &dom);
        }
        let r = lp.solve(&dom);
        let x = r.x?;
        self.round(lp, &dom, &x).or_else(|| {
            let lps = 2 * p.int_vars.len() + 10;
            self.dive(lp, &dom, &x, lps, f64::INFINITY, &mut || true)
        })
    }
}

/// Propagates a fresh copy of the root domain (used by the search's setup).
pub(crate) fn propagated_root(p: &Problem, budget: usize) -> Option<Domain> {
    let mut d = Domain::root(p);
    if propagate(p, &mut d, budget) {
        Some(d)
    } else {
        None
    }
}

//! Indicator (big-M) rows with the smallest valid M per row, computed from the bounds of the row's variables.
//!
//! An indicator row is "`Σ c·x ≤ rhs` whenever every indicator binary takes its active value". It is
//! written as `Σ c·x + Σ_b M·(b − active_b)·sign ≤ rhs + …`, i.e. each indicator adds `M` of slack when it
//! is off. `M` is the maximal activity of `Σ c·x` over the variables' bounds (interval arithmetic, exact
//! because every continuous variable appears once and the bounds form a box) minus `rhs`: the smallest
//! number that makes the row redundant when any one indicator is off. Rows whose maximal activity is
//! already `≤ rhs` are never written (they can never be violated); rows with an indicator fixed at its
//! inactive value are vacuous and also skipped; indicators fixed at their active value are dropped.

use super::FormulationError;
use crate::ir::{FamilyId, ModelBuilder, RowId, VarId};

/// An indicator binary and the value at which it enforces the row.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Indicator {
    /// The binary variable.
    pub var: VarId,
    /// `true`: the row holds when `var = 1`; `false`: when `var = 0`.
    pub active_when: bool,
}

impl Indicator {
    /// Row enforced when `var = 1`.
    pub fn on(var: VarId) -> Self {
        Indicator {
            var,
            active_when: true,
        }
    }
    /// Row enforced when `var = 0`.
    pub fn off(var: VarId) -> Self {
        Indicator {
            var,
            active_when: false,
        }
    }
}

/// How far (in the row's units, metres for the geometric rows) a choice's row may stay out of
/// reach over the bounds and the choice still be kept. A window of the receding planner starts
/// from states committed from an earlier solve, exact only to that solver's tolerance: a leader
/// left on a grown obstacle's edge sits `1e-10` inside it, and a strict test would prune every
/// line of that obstacle, making the window infeasible. A kept row is then violated by at most
/// this much, which every backend's feasibility tolerance (1e-7 for HiGHS, 1e-6 for the IR
/// checker and the verifier) accepts.
pub const PRUNE_TOL: f64 = 1e-7;

/// Whether `Σ c·x ≥ side` cannot hold within [`PRUNE_TOL`] for any point within the current
/// variable bounds of `b` (a choice that can be left out of the model).
pub fn out_of_reach(b: &ModelBuilder, terms: &[(VarId, f64)], side: f64) -> bool {
    max_activity(b, terms) < side - PRUNE_TOL
}

/// Maximal activity of `Σ c·x` over the current variable bounds of `b`.
pub fn max_activity(b: &ModelBuilder, terms: &[(VarId, f64)]) -> f64 {
    terms
        .iter()
        .map(|&(v, c)| {
            let var = b.var(v).expect("formulation uses its own variable ids");
            if c >= 0.0 {
                c * var.upper
            } else {
                c * var.lower
            }
        })
        .sum()
}

/// Adds `Σ c·x ≤ rhs`, enforced when every indicator is at its active value, with the smallest valid M.
///
/// Returns the row id, or `None` when no row is needed (always redundant, or vacuous because an
/// indicator is fixed inactive). An infinite maximal activity is an error: every variable in an
/// indicator row must be bounded.
pub fn add_indicator_le(
    b: &mut ModelBuilder,
    name: String,
    family: FamilyId,
    terms: &[(VarId, f64)],
    rhs: f64,
    indicators: &[Indicator],
) -> Result<Option<RowId>, FormulationError> {
    let mut live = Vec::with_capacity(indicators.len());
    for ind in indicators {
        let var = b
            .var(ind.var)
            .expect("formulation uses its own variable ids");
        let (lo, hi) = (var.lower, var.upper);
        let fixed_active = if ind.active_when {
            lo >= 0.5
        } else {
            hi <= 0.5
        };
        let fixed_inactive = if ind.active_when {
            hi <= 0.5
        } else {
            lo >= 0.5
        };
        if fixed_inactive {
            return Ok(None);
        }
        if !fixed_active {
            live.push(*ind);
        }
    }
    let act = max_activity(b, terms);
    if !act.is_finite() {
        return Err(FormulationError::UnboundedIndicatorRow { row: name });
    }
    let m = act - rhs;
    // Held within `PRUNE_TOL` at every point of the bounds: no row. A tinier M would only add a
    // row that holds exactly for one value of the binary and within tolerance for both (a start
    // state committed `1e-9` past a line), which a presolve reads as forcing the binary.
    if m <= PRUNE_TOL {
        return Ok(None);
    }
    // Each live indicator contributes M when off:
    //   active_when = 1:  Σcx ≤ rhs + M(1 − b)  ⇔  Σcx + M b ≤ rhs + M
    //   active_when = 0:  Σcx ≤ rhs + M b       ⇔  Σcx − M b ≤ rhs
    let mut row: Vec<(VarId, f64)> = terms.to_vec();
    let mut upper = rhs;
    for ind in &live {
        if ind.active_when {
            row.push((ind.var, m));
            upper += m;
        } else {
            row.push((ind.var, -m));
        }
    }
    let id = b.add_row(name, family, &row, f64::NEG_INFINITY, upper);
    if !live.is_empty() {
        b.mark_big_m(id, live.iter().map(|i| (i.var, m)).collect());
    }
    Ok(Some(id))
}

/// Adds `Σ c·x ≥ rhs` under indicators (written as `Σ (−c)·x ≤ −rhs`); see [`add_indicator_le`].
pub fn add_indicator_ge(
    b: &mut ModelBuilder,
    name: String,
    family: FamilyId,
    terms: &[(VarId, f64)],
    rhs: f64,
    indicators: &[Indicator],
) -> Result<Option<RowId>, FormulationError> {
    let neg: Vec<(VarId, f64)> = terms.iter().map(|&(v, c)| (v, -c)).collect();
    add_indicator_le(b, name, family, &neg, -rhs, indicators)
}

/// Coefficients this close to zero (e.g. `cos(π/2)`) are written as exact zeros.
pub fn clean(c: f64) -> f64 {
    if c.abs() < 1e-12 {
        0.0
    } else {
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ir::VarKind;

    #[test]
    fn a_row_held_within_the_tolerance_over_the_bounds_is_not_written() {
        // A start x fixed 1.7e-9 past the line x ≤ 2.431 (a state committed from an interior-point
        // solve): the row would be x + 1.7e-9·b ≤ 2.431 + 1.7e-9, which holds exactly only at b = 0
        // and which a presolve reads as forcing b = 0; within the tolerance it holds for both.
        let mut b = ModelBuilder::new("m");
        let f = b.family("f");
        let x = b.add_var("x", 2.431 + 1.7e-9, 2.431 + 1.7e-9, VarKind::Continuous, f);
        let on = b.add_var("on", 0.0, 1.0, VarKind::Binary, f);
        let row = add_indicator_le(
            &mut b,
            "past".into(),
            f,
            &[(x, 1.0)],
            2.431,
            &[Indicator::on(on)],
        );
        assert!(matches!(row, Ok(None)), "{row:?}");
        assert!(!out_of_reach(&b, &[(x, -1.0)], -2.431));
        // 1e-3 past it: a row with M = 1e-3 is written, and the choice is out of reach.
        let y = b.add_var("y", 2.432, 2.432, VarKind::Continuous, f);
        let row = add_indicator_le(
            &mut b,
            "far".into(),
            f,
            &[(y, 1.0)],
            2.431,
            &[Indicator::on(on)],
        );
        assert!(matches!(row, Ok(Some(_))), "{row:?}");
        assert!(out_of_reach(&b, &[(y, -1.0)], -2.431));
    }
}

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
    if m <= 1e-12 {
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

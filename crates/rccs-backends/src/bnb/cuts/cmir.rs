//! Complemented mixed-integer rounding (c-MIR) of a transformed base inequality.
//!
//! For `Σ a_k x'_k + Σ c_k y_k ≤ β` with `x'` integer in `[0, u]`, `y ≥ 0` and `c < 0`, and a
//! divisor `δ > 0` with `f₀ = frac(β/δ)`, the MIR inequality
//!
//! `Σ (⌊a_k/δ⌋ + max(0, f_k − f₀)/(1 − f₀))·δ·x'_k + Σ c_k/(1 − f₀)·y_k ≤ ⌊β/δ⌋·δ`
//!
//! (`f_k = frac(a_k/δ)`) is valid. The heuristic of Marchand and Wolsey, as in HiGHS's
//! `HighsCutGeneration::cmirCutGenerationHeuristic`, tries the divisors `|a_k|` of the integers
//! strictly inside their bounds (and 1 and `max |a_k| + 1`), keeps the one of best efficacy
//! (violation over the norm at the LP point), tries it doubled up to three times, and then flips
//! the complementation of each integer in turn, keeping the flips that improve the efficacy.

use super::base::{Transformed, FEAS_TOL};

/// Largest `1/(1 − f₀)` allowed (larger ones give badly scaled cuts).
const MAX_SCALE: f64 = 1e6;
/// `f₀` must lie in `[F0_MIN, 1 − F0_MIN]`.
const F0_MIN: f64 = 0.005;
/// A fractional part `f_k` raises its coefficient only when it exceeds `f₀` by more than this
/// (SCIP's `SCIPisSumGT`). A smaller excess is rounding noise: on a window model (row
/// `x + 0.22000000000005282·b ≤ 0.2718202296123191` with `x ≥ 0.0518202296123191`) `f_b − f₀` was
/// `1.06e-13`, the MIR `1.9e-13·b ≤ 0`, and scaled to a largest coefficient of 1 it read `b ≤ 0`,
/// cutting off the optimum, which holds the row within `5e-14`.
const F_EXCESS_TOL: f64 = 1e-6;

/// The coefficient `⌊a⌋ + max(0, f − f₀)/(1 − f₀)` of an integer term `a = a_k/δ` in the MIR.
fn mir_coef(a: f64, f0: f64, inv: f64) -> f64 {
    let fl = (a + 1e-12).floor();
    let f = a - fl;
    if f > f0 + F_EXCESS_TOL {
        fl + (f - f0) * inv
    } else {
        fl
    }
}

/// Adds `coef · value` to the violation and `coef²` to the squared norm, except for a term at the
/// bound that makes it harmless (HiGHS's `updateViolationAndNorm`).
pub(crate) fn add_term(coef: f64, value: f64, upper: f64, viol: &mut f64, sqr: &mut f64) {
    *viol += coef * value;
    if coef > 0.0 && value <= FEAS_TOL {
        return;
    }
    if coef < 0.0 && value >= upper - FEAS_TOL {
        return;
    }
    *sqr += coef * coef;
}

/// Efficacy of the MIR with divisor `delta`, `None` when `f₀` is out of range.
fn efficacy(t: &Transformed, cont: (f64, f64), delta: f64) -> Option<f64> {
    let scale = 1.0 / delta;
    let b = t.rhs * scale;
    let down = b.floor();
    let f0 = b - down;
    if !(F0_MIN..=1.0 - F0_MIN).contains(&f0) {
        return None;
    }
    let inv = 1.0 / (1.0 - f0);
    if inv > MAX_SCALE {
        return None;
    }
    let cs = scale * inv;
    let mut sqr = cs * cs * cont.1;
    let mut viol = cs * cont.0 - down;
    for k in &t.ints {
        let coef = mir_coef(k.coef * scale, f0, inv);
        add_term(coef, k.value, k.upper, &mut viol, &mut sqr);
    }
    (sqr > 0.0).then(|| viol / sqr.sqrt())
}

/// The best c-MIR of `t` with efficacy above `min_efficacy`, as a cut in the transformed space
/// (same terms and substitutions, new coefficients) with its efficacy. `initial_scale` is the
/// factor the base row was scaled by (the divisor `min(1, initial_scale)` stands for 1 in the
/// model's units).
pub(crate) fn cmir(
    t: &Transformed,
    min_efficacy: f64,
    initial_scale: f64,
) -> Option<(Transformed, f64)> {
    let mut t = t.clone();
    // Complement integers closer to their upper bound.
    let mut rhs = t.rhs;
    for k in &mut t.ints {
        if k.upper.is_finite() && k.upper < 2.0 * k.value {
            k.flip(&mut rhs);
        }
    }
    t.rhs = rhs;
    let mut cont = (0.0, 0.0);
    for c in &t.conts {
        let (mut v, mut s) = cont;
        add_term(c.coef, c.value, f64::INFINITY, &mut v, &mut s);
        cont = (v, s);
    }
    let mut deltas: Vec<f64> = Vec::new();
    let mut max_abs = 0.0f64;
    for k in &t.ints {
        if k.value > FEAS_TOL {
            let d = k.coef.abs();
            if d <= 1e-4 || d == max_abs {
                continue;
            }
            max_abs = max_abs.max(d);
            deltas.push(d);
        }
    }
    deltas.push(initial_scale.min(1.0));
    deltas.push(max_abs + initial_scale.min(1.0));
    deltas.sort_by(f64::total_cmp);
    deltas.dedup_by(|a, b| (*a - *b).abs() <= 10.0 * FEAS_TOL);
    let mut best: Option<(f64, f64)> = None;
    for &d in &deltas {
        if let Some(e) = efficacy(&t, cont, d) {
            if e > min_efficacy && best.is_none_or(|b| e > b.1) {
                best = Some((d, e));
            }
        }
    }
    let (mut delta, mut eff) = best?;
    let base = delta;
    for k in 1..=3 {
        let d = base * f64::from(1u32 << k);
        if let Some(e) = efficacy(&t, cont, d) {
            if e > eff {
                (delta, eff) = (d, e);
            }
        }
    }
    // Flip complementations that improve the efficacy.
    for i in 0..t.ints.len() {
        let k = t.ints[i];
        if !k.upper.is_finite() || k.value <= FEAS_TOL {
            continue;
        }
        let mut rhs = t.rhs;
        t.ints[i].flip(&mut rhs);
        let saved = t.rhs;
        t.rhs = rhs;
        match efficacy(&t, cont, delta) {
            Some(e) if e > eff => eff = e,
            _ => {
                t.rhs = saved;
                t.ints[i] = k;
            }
        }
    }
    // The cut itself.
    let scale = 1.0 / delta;
    let b = t.rhs * scale;
    let down = b.floor();
    let f0 = b - down;
    let inv = 1.0 / (1.0 - f0);
    for k in &mut t.ints {
        k.coef = mir_coef(k.coef * scale, f0, inv) * delta;
    }
    for c in &mut t.conts {
        c.coef *= inv;
    }
    t.rhs = down * delta;
    Some((t, eff))
}

#[cfg(test)]
mod tests {
    use super::super::base::{ContTerm, IntTerm, Subst};
    use super::*;

    fn int(col: usize, coef: f64, upper: f64, value: f64) -> IntTerm {
        IntTerm {
            col,
            coef,
            lb: 0.0,
            ub: upper,
            upper,
            value,
            complemented: false,
        }
    }

    /// A one-integer cut in its variable x: `coef·x ≤ rhs`, after undoing a complementation.
    fn in_x(cut: &Transformed) -> (f64, f64) {
        let k = cut.ints[0];
        if k.complemented {
            (-k.coef, cut.rhs - k.coef * k.ub)
        } else {
            (k.coef, cut.rhs)
        }
    }

    #[test]
    fn mir_of_a_single_integer_row_is_the_rounded_row() {
        // 2x ≤ 3 with x integer in [0, 5] at x = 1.5: the MIR with δ = 2 is x ≤ 1.
        let t = Transformed {
            ints: vec![int(0, 2.0, 5.0, 1.5)],
            conts: vec![],
            rhs: 3.0,
        };
        let (cut, eff) = cmir(&t, 1e-6, 1.0).expect("a violated MIR");
        assert!(eff > 0.0);
        let (coef, rhs) = in_x(&cut);
        assert!((rhs / coef - 1.0).abs() < 1e-9, "{coef} x <= {rhs}");
    }

    #[test]
    fn a_fractional_part_above_f0_by_rounding_only_adds_nothing() {
        // 0.44000000000010564·b ≤ 0.44000000000000004 (b binary at 0.1077, scaled by 2 from a
        // window model's row): with δ = 1, f_b − f₀ = 1.06e-13. Exactly, b = 1 violates the row
        // by 1e-13, which every tolerance accepts; the MIR must not read "b ≤ 0".
        let t = Transformed {
            ints: vec![int(0, 0.44000000000010564, 1.0, 0.1077)],
            conts: vec![],
            rhs: 0.44000000000000004,
        };
        if let Some((cut, _)) = cmir(&t, 0.0, 2.0) {
            let (coef, rhs) = in_x(&cut);
            // As `finish` will: scaled to a largest coefficient of 1.
            assert!(
                coef <= 0.0 || (coef - rhs) / coef <= 1e-9,
                "b = 1 cut off: {coef}·b ≤ {rhs}"
            );
        }
        assert_eq!(
            mir_coef(0.44000000000010564, 0.44000000000000004, 1.0 / 0.56),
            0.0
        );
        assert!((mir_coef(0.75, 0.5, 2.0) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn mixed_mir_keeps_the_continuous_part() {
        // x − y ≤ 0.5, x integer in [0, 1], y ≥ 0 at x = 0.5, y = 0: MIR x − 2y ≤ 0.
        let t = Transformed {
            ints: vec![int(0, 1.0, 1.0, 0.5)],
            conts: vec![ContTerm {
                col: 1,
                coef: -1.0,
                value: 0.0,
                subst: Subst::Lower(0.0),
            }],
            rhs: 0.5,
        };
        let (cut, _) = cmir(&t, 1e-6, 1.0).expect("a violated MIR");
        // Valid at (x, y) = (0, 0), (1, 0.5); violated at (0.5, 0).
        let eval = |x: f64, y: f64| {
            let k = cut.ints[0];
            let xv = if k.complemented { k.ub - x } else { x };
            k.coef * xv + cut.conts[0].coef * y - cut.rhs
        };
        assert!(eval(0.0, 0.0) <= 1e-9);
        assert!(eval(1.0, 0.5) <= 1e-9);
        assert!(eval(0.5, 0.0) > 1e-3);
    }
}

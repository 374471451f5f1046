//! Lifted cover inequalities of a transformed base inequality over binaries.
//!
//! With every integer of the base inequality binary and complemented to a positive coefficient,
//! `Σ a_j x_j (+ Σ c_k y_k) ≤ β`, a *cover* `C` is a set with `λ = Σ_C a_j − β > 0`. Two lifted
//! forms, both from HiGHS's `HighsCutGeneration` (superadditive lifting, so every coefficient is
//! computed at once and no LP or knapsack has to be solved per variable):
//!
//! - without continuous terms, the lifted knapsack cover `Σ g(a_j) x_j ≤ |C| − 1`, with the
//!   lifting function of Letchford and Souli (halves where it is half-integral, then doubled);
//! - with continuous terms (a mixed-binary knapsack, the shape of a flow row after variable upper
//!   bounds are substituted), the lifted mixed-binary cover of Marchand and Wolsey:
//!   `Σ_C min(a_j, λ) x_j + Σ_{not C} φ(a_j) x_j + Σ c_k y_k ≤ Σ_C min(a_j, λ) − λ`.
//!
//! The cover is chosen at the LP point: the variables at 1 first, then by `a_j·x_j`.

use super::base::{Transformed, FEAS_TOL};
use super::cmir::add_term;

/// Tolerance of the lifting functions' breakpoints.
const EPS: f64 = 1e-9;

/// `t` with every integer complemented to a positive coefficient; `None` unless every integer is
/// binary (`upper == 1`).
fn positive_binaries(t: &Transformed) -> Option<Transformed> {
    let mut t = t.clone();
    let mut rhs = t.rhs;
    for k in &mut t.ints {
        if k.upper != 1.0 {
            return None;
        }
        if k.coef < 0.0 {
            k.flip(&mut rhs);
        }
    }
    t.rhs = rhs;
    Some(t)
}

/// The cover at the LP point (indices into `t.ints`) and its excess `λ`.
fn cover(t: &Transformed) -> Option<(Vec<usize>, f64)> {
    let rhs = t.rhs;
    if rhs <= 10.0 * FEAS_TOL {
        return None;
    }
    let mut at_one: Vec<usize> = Vec::new();
    let mut rest: Vec<usize> = Vec::new();
    for (i, k) in t.ints.iter().enumerate() {
        if k.value <= FEAS_TOL {
            continue;
        }
        if k.value >= 1.0 - FEAS_TOL {
            at_one.push(i);
        } else {
            rest.push(i);
        }
    }
    rest.sort_by(|&a, &b| {
        let (ka, kb) = (&t.ints[a], &t.ints[b]);
        (kb.coef * kb.value)
            .total_cmp(&(ka.coef * ka.value))
            .then(kb.coef.total_cmp(&ka.coef))
            .then(ka.col.cmp(&kb.col))
    });
    let min_lambda = (10.0 * FEAS_TOL).max(FEAS_TOL * rhs.abs());
    let mut weight: f64 = at_one.iter().map(|&i| t.ints[i].coef).sum();
    let mut c = at_one;
    for i in rest {
        if weight - rhs > min_lambda {
            break;
        }
        weight += t.ints[i].coef;
        c.push(i);
    }
    let lambda = weight - rhs;
    (!c.is_empty() && lambda > min_lambda).then_some((c, lambda))
}

/// Efficacy of a transformed cut at the LP point.
pub(crate) fn efficacy(t: &Transformed) -> f64 {
    let (mut viol, mut sqr) = (-t.rhs, 0.0);
    for k in &t.ints {
        add_term(k.coef, k.value, k.upper, &mut viol, &mut sqr);
    }
    for c in &t.conts {
        add_term(c.coef, c.value, f64::INFINITY, &mut viol, &mut sqr);
    }
    if sqr > 0.0 {
        viol / sqr.sqrt()
    } else {
        0.0
    }
}

/// The lifted knapsack cover (no continuous terms) of `t`, in the transformed space.
fn lifted_knapsack_cover(mut t: Transformed, mut cover: Vec<usize>, lambda: f64) -> Transformed {
    let a = |t: &Transformed, i: usize| t.ints[i].coef;
    cover.sort_by(|&x, &y| a(&t, y).total_cmp(&a(&t, x)).then(x.cmp(&y)));
    let size = cover.len();
    let mut abar = a(&t, cover[0]);
    let mut sigma = lambda;
    for (i, &ci) in cover.iter().enumerate().skip(1) {
        let delta = abar - a(&t, ci);
        let kdelta = i as f64 * delta;
        if kdelta < sigma {
            abar = a(&t, ci);
            sigma -= kdelta;
        } else {
            abar -= sigma / i as f64;
            sigma = 0.0;
            break;
        }
    }
    if sigma > 0.0 {
        abar = t.rhs / size as f64;
    }
    let mut partial = vec![0.0; size];
    let mut sum = 0.0;
    let mut cplus = 0usize;
    // 1: cover member with a_j <= abar (coefficient 1); 2: other cover member.
    let mut flag = vec![0u8; t.ints.len()];
    for (h, &i) in cover.iter().enumerate() {
        sum += abar.min(a(&t, i));
        partial[h] = sum;
        if a(&t, i) > abar + FEAS_TOL {
            cplus += 1;
            flag[i] = 2;
        } else {
            flag[i] = 1;
        }
    }
    let mut half = false;
    let mut g = |z: f64| -> f64 {
        let hfrac = z / abar;
        let mut coef = 0.0;
        let mut h = (hfrac + 0.5).floor() as i64;
        if h != 0 && (hfrac - h as f64).abs() * abar.max(1.0) <= EPS && h < cplus as i64 {
            half = true;
            coef = 0.5;
        }
        h = (h - 1).max(0);
        let mut h = h as usize;
        while h < size && z > partial[h] + FEAS_TOL {
            h += 1;
        }
        coef + h as f64
    };
    for (i, k) in t.ints.iter_mut().enumerate() {
        if k.coef == 0.0 {
            continue;
        }
        k.coef = if flag[i] == 1 { 1.0 } else { g(k.coef) };
    }
    t.rhs = (size - 1) as f64;
    if half {
        t.rhs *= 2.0;
        for k in &mut t.ints {
            k.coef *= 2.0;
        }
    }
    t
}

/// The lifted mixed-binary cover (continuous terms present) of `t`, in the transformed space.
fn lifted_mixed_binary_cover(
    mut t: Transformed,
    mut cover: Vec<usize>,
    lambda: f64,
) -> Option<Transformed> {
    let a = |t: &Transformed, i: usize| t.ints[i].coef;
    cover.sort_by(|&x, &y| a(&t, y).total_cmp(&a(&t, x)).then(x.cmp(&y)));
    let mut partial = Vec::new();
    let mut sum = 0.0;
    for &i in &cover {
        if a(&t, i) - lambda <= EPS {
            break;
        }
        sum += a(&t, i);
        partial.push(sum);
    }
    let p = partial.len();
    if p == 0 {
        return None;
    }
    let phi = |z: f64| -> f64 {
        for (i, &s) in partial.iter().enumerate() {
            if z <= s - lambda {
                return i as f64 * lambda;
            }
            if z <= s {
                return (i + 1) as f64 * lambda + (z - s);
            }
        }
        p as f64 * lambda + (z - partial[p - 1])
    };
    let mut in_cover = vec![false; t.ints.len()];
    for &i in &cover {
        in_cover[i] = true;
    }
    let mut rhs = -lambda;
    for (i, k) in t.ints.iter_mut().enumerate() {
        if in_cover[i] {
            k.coef = k.coef.min(lambda);
            rhs += k.coef;
        } else {
            k.coef = phi(k.coef);
        }
    }
    t.rhs = rhs;
    Some(t)
}

/// The lifted cover cut of `t` (binaries only), in the transformed space, with its efficacy.
pub(crate) fn lifted_cover(t: &Transformed) -> Option<(Transformed, f64)> {
    let t = positive_binaries(t)?;
    let (c, lambda) = cover(&t)?;
    let cut = if t.conts.is_empty() {
        lifted_knapsack_cover(t, c, lambda)
    } else {
        lifted_mixed_binary_cover(t, c, lambda)?
    };
    let e = efficacy(&cut);
    Some((cut, e))
}

#[cfg(test)]
mod tests {
    use super::super::base::IntTerm;
    use super::*;

    fn bin(col: usize, coef: f64, value: f64) -> IntTerm {
        IntTerm {
            col,
            coef,
            lb: 0.0,
            ub: 1.0,
            upper: 1.0,
            value,
            complemented: false,
        }
    }

    /// Every 0/1 point that satisfies `base` satisfies `cut` (both in the transformed space).
    fn valid_on_all_points(base: &Transformed, cut: &Transformed) {
        let n = base.ints.len();
        for mask in 0u32..(1 << n) {
            let val = |t: &Transformed, i: usize| {
                let bit = f64::from((mask >> i) & 1);
                // The cut's complementation may differ from the base's.
                let k = &t.ints[i];
                if k.complemented != base.ints[i].complemented {
                    1.0 - bit
                } else {
                    bit
                }
            };
            let lhs = |t: &Transformed| -> f64 {
                t.ints
                    .iter()
                    .enumerate()
                    .map(|(i, k)| k.coef * val(t, i))
                    .sum()
            };
            if lhs(base) <= base.rhs + 1e-9 {
                assert!(lhs(cut) <= cut.rhs + 1e-9, "point {mask:b}: {cut:?}");
            }
        }
    }

    #[test]
    fn a_knapsack_gives_a_violated_lifted_cover() {
        // 5x1 + 5x2 + 5x3 + 3x4 ≤ 11 at (0.8, 0.8, 0.8, 0): the cover {1,2,3} gives
        // x1 + x2 + x3 (+ lifted x4) ≤ 2.
        let base = Transformed {
            ints: vec![
                bin(0, 5.0, 0.8),
                bin(1, 5.0, 0.8),
                bin(2, 5.0, 0.8),
                bin(3, 3.0, 0.0),
            ],
            conts: vec![],
            rhs: 11.0,
        };
        let (cut, eff) = lifted_cover(&base).expect("a cover");
        assert!(eff > 0.1, "{eff}");
        valid_on_all_points(&base, &cut);
    }

    #[test]
    fn lifted_covers_are_valid_on_random_knapsacks() {
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut found = 0;
        for _ in 0..300 {
            let n = 3 + (next() % 6) as usize;
            let ints: Vec<IntTerm> = (0..n)
                .map(|j| {
                    let coef = 1.0 + (next() % 20) as f64;
                    let value = (next() % 11) as f64 / 10.0;
                    bin(j, coef, value)
                })
                .collect();
            let total: f64 = ints.iter().map(|k| k.coef).sum();
            let rhs = 1.0 + (next() % (total as u64).max(2)) as f64;
            let base = Transformed {
                ints,
                conts: vec![],
                rhs,
            };
            if let Some((cut, _)) = lifted_cover(&base) {
                found += 1;
                valid_on_all_points(&base, &cut);
            }
        }
        assert!(found > 50, "{found} covers");
    }
}

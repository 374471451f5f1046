//! Base inequalities for cut generation: bound substitution into nonnegative variables and back.
//!
//! A base inequality `Σ a_j x_j ≤ β` (one row side, or an aggregation of rows) is valid for every
//! integer-feasible point of the root box. Before a cut formula (c-MIR, lifted cover) can be
//! applied, every variable is written as a nonnegative one ([`Transformed`]):
//!
//! - an integer `x_j` as `x_j − l_j` or, complemented, `u_j − x_j` (in `[0, u_j − l_j]`);
//! - a continuous `x_j` by the bound closest to its LP value: `x_j − l_j`, `u_j − x_j`, or a
//!   *variable bound* from probing, `x_j ≤ c·b + d` (then `s = c·b + d − x_j ≥ 0` and the
//!   binary `b` takes over `a_j·c`) or `x_j ≥ c·b + d`. A continuous term whose coefficient is
//!   then nonnegative is dropped (a relaxation of a `≤` row); the others stay.
//!
//! The cut found in the transformed space is mapped back by the same substitutions
//! ([`Transformed::untransform`]). This is the scheme of Marchand and Wolsey's c-MIR and of
//! HiGHS's `HighsTransformedLp`; with variable upper bounds substituted, the c-MIR of an
//! aggregated flow row is a flow cover.

use super::super::domain::Domain;
use super::super::problem::{CutRow, Problem};

/// Values within this of a bound count as at the bound.
pub(crate) const FEAS_TOL: f64 = 1e-6;

/// A variable bound `x ≤ coef·bin + constant` (upper) or `x ≥ coef·bin + constant` (lower), valid
/// for every feasible point of the root box with `bin` binary.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct VarBound {
    /// The binary.
    pub bin: usize,
    /// Coefficient of the binary.
    pub coef: f64,
    /// The constant.
    pub constant: f64,
}

impl VarBound {
    fn value(&self, x: &[f64]) -> f64 {
        self.coef * x[self.bin] + self.constant
    }
}

/// How a continuous variable was made nonnegative.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Subst {
    /// `y = x − l`.
    Lower(f64),
    /// `y = u − x`.
    Upper(f64),
    /// `y = x − (coef·bin + constant)`.
    VarLower(VarBound),
    /// `y = coef·bin + constant − x`.
    VarUpper(VarBound),
}

/// An integer term `coef · x'` with `x' = x − lb` (or `ub − x` when complemented), `x' ∈ [0, upper]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct IntTerm {
    pub col: usize,
    pub coef: f64,
    pub lb: f64,
    pub ub: f64,
    /// `ub − lb` (may be infinite).
    pub upper: f64,
    /// The LP value of `x'`.
    pub value: f64,
    pub complemented: bool,
}

impl IntTerm {
    /// Switches between `x − lb` and `ub − x` (needs a finite `upper`); the row's right-hand side
    /// changes by `−coef·upper`.
    pub fn flip(&mut self, rhs: &mut f64) {
        *rhs -= self.coef * self.upper;
        self.coef = -self.coef;
        self.value = self.upper - self.value;
        self.complemented = !self.complemented;
    }
}

/// A continuous term `coef · y`, `y ≥ 0` (only negative coefficients are kept).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ContTerm {
    pub col: usize,
    pub coef: f64,
    /// The LP value of `y`.
    pub value: f64,
    pub subst: Subst,
}

/// A base inequality in nonnegative variables: `Σ ints + Σ conts ≤ rhs`.
#[derive(Debug, Clone, Default)]
pub(crate) struct Transformed {
    pub ints: Vec<IntTerm>,
    pub conts: Vec<ContTerm>,
    pub rhs: f64,
}

/// Dense scratch accumulator over the columns (cleared after each use).
#[derive(Debug, Clone)]
pub(crate) struct Accumulator {
    val: Vec<f64>,
    used: Vec<bool>,
    touched: Vec<usize>,
}

impl Accumulator {
    pub fn new(n: usize) -> Self {
        Accumulator {
            val: vec![0.0; n],
            used: vec![false; n],
            touched: Vec::new(),
        }
    }

    pub fn add(&mut self, j: usize, v: f64) {
        if !self.used[j] {
            self.used[j] = true;
            self.touched.push(j);
        }
        self.val[j] += v;
    }

    /// The entries (ascending column), cleared afterwards; entries at most `drop` in size are left
    /// out.
    pub fn take(&mut self, drop: f64) -> Vec<(usize, f64)> {
        self.touched.sort_unstable();
        let mut out = Vec::with_capacity(self.touched.len());
        for &j in &self.touched {
            let v = self.val[j];
            if v.abs() > drop {
                out.push((j, v));
            }
            self.val[j] = 0.0;
            self.used[j] = false;
        }
        self.touched.clear();
        out
    }
}

/// What cut generation sees of the root: box, LP point and variable bounds.
pub(crate) struct CutContext<'a> {
    pub p: &'a Problem,
    pub root: &'a Domain,
    pub x: &'a [f64],
    /// Variable lower bounds per continuous column.
    pub vlb: &'a [Vec<VarBound>],
    /// Variable upper bounds per continuous column.
    pub vub: &'a [Vec<VarBound>],
}

impl CutContext<'_> {
    /// The variable upper bound closest to `x_j` (and its distance), if it beats `simple`.
    fn best_vub(&self, j: usize, simple: f64) -> Option<(VarBound, f64)> {
        let mut best: Option<(VarBound, f64)> = None;
        for vb in &self.vub[j] {
            let dist = (vb.value(self.x) - self.x[j]).max(0.0);
            if dist < simple - FEAS_TOL && best.is_none_or(|b| dist < b.1) {
                best = Some((*vb, dist));
            }
        }
        best
    }

    fn best_vlb(&self, j: usize, simple: f64) -> Option<(VarBound, f64)> {
        let mut best: Option<(VarBound, f64)> = None;
        for vb in &self.vlb[j] {
            let dist = (self.x[j] - vb.value(self.x)).max(0.0);
            if dist < simple - FEAS_TOL && best.is_none_or(|b| dist < b.1) {
                best = Some((*vb, dist));
            }
        }
        best
    }

    /// Distance of a continuous column's LP value to its closest (simple or variable) bound.
    pub fn bound_distance(&self, j: usize) -> f64 {
        let (l, u) = (self.root.lb[j], self.root.ub[j]);
        let xj = self.x[j];
        let lo = (xj - l).max(0.0);
        let hi = (u - xj).max(0.0);
        let lo = self.best_vlb(j, lo).map_or(lo, |b| b.1);
        let hi = self.best_vub(j, hi).map_or(hi, |b| b.1);
        let d = lo.min(hi);
        if d <= FEAS_TOL {
            0.0
        } else {
            d
        }
    }

    /// Writes `Σ entries ≤ rhs` in nonnegative variables. `None` when a variable without any
    /// finite bound on the side needed remains.
    pub fn transform(
        &self,
        entries: &[(usize, f64)],
        rhs: f64,
        acc: &mut Accumulator,
    ) -> Option<Transformed> {
        let p = self.p;
        let mut rhs = rhs;
        let mut conts: Vec<ContTerm> = Vec::new();
        for &(j, a) in entries {
            if a == 0.0 {
                continue;
            }
            let (l, u) = (self.root.lb[j], self.root.ub[j]);
            if u - l <= 1e-9 {
                rhs -= a * l;
                continue;
            }
            if p.integer[j] {
                acc.add(j, a);
                continue;
            }
            let xj = self.x[j];
            let lo_simple = if l.is_finite() {
                (xj - l).max(0.0)
            } else {
                f64::INFINITY
            };
            let hi_simple = if u.is_finite() {
                (u - xj).max(0.0)
            } else {
                f64::INFINITY
            };
            let vlb = self.best_vlb(j, lo_simple);
            let vub = self.best_vub(j, hi_simple);
            let lo = vlb.map_or(lo_simple, |b| b.1);
            let hi = vub.map_or(hi_simple, |b| b.1);
            if !lo.is_finite() && !hi.is_finite() {
                acc.take(0.0);
                return None;
            }
            // The side closest to the LP value; on a tie, the one that relaxes the term away.
            let lower_side = if !lo.is_finite() {
                false
            } else if !hi.is_finite() || lo < hi - FEAS_TOL {
                true
            } else if hi < lo - FEAS_TOL {
                false
            } else {
                a > 0.0
            };
            if lower_side {
                match vlb {
                    Some((vb, dist)) => {
                        // x = c·b + d + y: a·x = a·c·b + a·d + a·y.
                        rhs -= a * vb.constant;
                        acc.add(vb.bin, a * vb.coef);
                        if a < 0.0 {
                            conts.push(ContTerm {
                                col: j,
                                coef: a,
                                value: dist,
                                subst: Subst::VarLower(vb),
                            });
                        }
                    }
                    None => {
                        rhs -= a * l;
                        if a < 0.0 {
                            conts.push(ContTerm {
                                col: j,
                                coef: a,
                                value: lo,
                                subst: Subst::Lower(l),
                            });
                        }
                    }
                }
            } else {
                match vub {
                    Some((vb, dist)) => {
                        // x = c·b + d − y: a·x = a·c·b + a·d − a·y.
                        rhs -= a * vb.constant;
                        acc.add(vb.bin, a * vb.coef);
                        if a > 0.0 {
                            conts.push(ContTerm {
                                col: j,
                                coef: -a,
                                value: dist,
                                subst: Subst::VarUpper(vb),
                            });
                        }
                    }
                    None => {
                        rhs -= a * u;
                        if a > 0.0 {
                            conts.push(ContTerm {
                                col: j,
                                coef: -a,
                                value: hi,
                                subst: Subst::Upper(u),
                            });
                        }
                    }
                }
            }
        }
        let mut ints = Vec::new();
        let tiny = 1e-12 * acc_max(acc);
        for (j, a) in acc.take(0.0) {
            let (l, u) = (self.root.lb[j], self.root.ub[j]);
            if u - l <= 1e-9 {
                rhs -= a * l;
                continue;
            }
            // A coefficient that is rounding noise (a substituted variable bound cancelling an
            // entry) is relaxed with the bound that keeps the row valid.
            if a.abs() <= tiny {
                let b = if a > 0.0 { l } else { u };
                if b.is_finite() {
                    rhs -= a * b;
                    continue;
                }
            }
            let xj = self.x[j].clamp(l, u);
            let upper = u - l;
            let mut t = IntTerm {
                col: j,
                coef: a,
                lb: l,
                ub: u,
                upper,
                value: xj - l,
                complemented: false,
            };
            if !l.is_finite() {
                if !u.is_finite() {
                    return None;
                }
                // x' = u − x.
                t.coef = -a;
                t.value = u - xj;
                t.complemented = true;
                rhs -= a * u;
            } else {
                rhs -= a * l;
            }
            ints.push(t);
        }
        Some(Transformed { ints, conts, rhs })
    }
}

fn acc_max(acc: &Accumulator) -> f64 {
    acc.touched
        .iter()
        .fold(0.0f64, |m, &j| m.max(acc.val[j].abs()))
}

impl Transformed {
    /// The inequality `Σ int coefs · x' + Σ cont coefs · y ≤ rhs` (coefficients as stored in the
    /// terms) in the model's variables.
    pub fn untransform(&self, acc: &mut Accumulator) -> (Vec<(usize, f64)>, f64) {
        let mut rhs = self.rhs;
        for t in &self.ints {
            if t.coef == 0.0 {
                continue;
            }
            if t.complemented {
                // coef·(ub − x)
                rhs -= t.coef * t.ub;
                acc.add(t.col, -t.coef);
            } else {
                rhs += t.coef * t.lb;
                acc.add(t.col, t.coef);
            }
        }
        for t in &self.conts {
            let g = t.coef;
            if g == 0.0 {
                continue;
            }
            match t.subst {
                Subst::Lower(l) => {
                    rhs += g * l;
                    acc.add(t.col, g);
                }
                Subst::Upper(u) => {
                    rhs -= g * u;
                    acc.add(t.col, -g);
                }
                Subst::VarLower(vb) => {
                    // g·(x − c·b − d)
                    rhs += g * vb.constant;
                    acc.add(t.col, g);
                    acc.add(vb.bin, -g * vb.coef);
                }
                Subst::VarUpper(vb) => {
                    // g·(c·b + d − x)
                    rhs -= g * vb.constant;
                    acc.add(t.col, -g);
                    acc.add(vb.bin, g * vb.coef);
                }
            }
        }
        (acc.take(0.0), rhs)
    }
}

/// Cleans a cut `Σ entries ≤ rhs` in the model's variables: coefficients tiny against the largest
/// are cancelled with a bound of their variable (relaxing the cut), the cut is scaled so that its
/// largest coefficient is 1, and the right-hand side is padded against rounding. `None` when a
/// tiny coefficient sits on a variable without the bound needed, or nothing is left.
pub(crate) fn finish(
    root: &Domain,
    entries: Vec<(usize, f64)>,
    rhs: f64,
) -> Option<(Vec<(usize, f64)>, f64)> {
    let max_abs = entries.iter().fold(0.0f64, |m, e| m.max(e.1.abs()));
    if max_abs == 0.0 || !max_abs.is_finite() || !rhs.is_finite() {
        return None;
    }
    let tiny = 1e-9 * max_abs;
    let mut rhs = rhs;
    let mut kept = Vec::with_capacity(entries.len());
    for (j, v) in entries {
        if v.abs() <= tiny {
            let b = if v > 0.0 { root.lb[j] } else { root.ub[j] };
            if !b.is_finite() {
                return None;
            }
            rhs -= v * b;
        } else {
            kept.push((j, v));
        }
    }
    if kept.is_empty() {
        return None;
    }
    let scale = 1.0 / max_abs;
    let mut mag = rhs.abs() * scale;
    for e in &mut kept {
        e.1 *= scale;
        let (l, u) = (root.lb[e.0], root.ub[e.0]);
        let b = l.abs().max(u.abs());
        if b.is_finite() {
            mag += e.1.abs() * b;
        }
    }
    let rhs = rhs * scale + 1e-12 * (1.0 + mag);
    Some((kept, rhs))
}

/// `(violation, efficacy)` of `Σ entries ≤ rhs` at `x`: `a·x − rhs` and that over `‖a‖`.
pub(crate) fn violation(entries: &[(usize, f64)], rhs: f64, x: &[f64]) -> (f64, f64) {
    let act: f64 = entries.iter().map(|&(j, v)| v * x[j]).sum();
    let norm = entries.iter().map(|e| e.1 * e.1).sum::<f64>().sqrt();
    let viol = act - rhs;
    (viol, if norm > 0.0 { viol / norm } else { 0.0 })
}

/// Efficacy at `x` of a one-sided cut row (its finite side).
pub(crate) fn row_efficacy(row: &CutRow, x: &[f64]) -> f64 {
    if row.upper.is_finite() {
        violation(&row.entries, row.upper, x).1
    } else {
        let neg: Vec<(usize, f64)> = row.entries.iter().map(|&(j, v)| (j, -v)).collect();
        violation(&neg, -row.lower, x).1
    }
}

/// A `≤` cut as a [`CutRow`].
pub(crate) fn as_row(entries: Vec<(usize, f64)>, rhs: f64) -> CutRow {
    CutRow {
        entries,
        lower: f64::NEG_INFINITY,
        upper: rhs,
    }
}

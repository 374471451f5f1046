//! The model in the solver's internal form: minimisation, integer bounds rounded, rows in CSR and CSC.
//!
//! Every other `bnb` module works on [`Problem`]: the objective is always minimised (a maximisation
//! model is negated once here and its values are mapped back with [`Problem::to_model`]), integer
//! variables have integral bounds, and the constraint rows keep the IR's `lower <= a·x <= upper` form.

use rccs_ir::{CompressedMatrix, MilpModel, Sense};

/// Tolerance within which an integer variable counts as integral.
pub(crate) const INT_TOL: f64 = 1e-6;

/// A cut row `lower <= Σ coef·x <= upper`, valid for every integer-feasible point of the root box.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct CutRow {
    /// Entries `(column, coefficient)`.
    pub entries: Vec<(usize, f64)>,
    /// Lower side (`-inf` for none).
    pub lower: f64,
    /// Upper side (`+inf` for none).
    pub upper: f64,
}

/// The MILP `min c·x + offset` s.t. `row_lo <= A x <= row_up`, `lb <= x <= ub`, some `x` integer.
#[derive(Debug, Clone)]
pub(crate) struct Problem {
    /// Number of variables.
    pub n: usize,
    /// Number of rows.
    pub m: usize,
    /// Minimisation costs (the model's, negated for a maximisation).
    pub c: Vec<f64>,
    /// Constant of the minimisation objective.
    pub offset: f64,
    /// `+1` for a minimisation model, `-1` for a maximisation (model objective = sign · internal).
    pub sign: f64,
    /// Lower bounds (`-inf` allowed).
    pub lb: Vec<f64>,
    /// Upper bounds (`+inf` allowed).
    pub ub: Vec<f64>,
    /// Integer (or binary) variables.
    pub integer: Vec<bool>,
    /// Indices of the integer variables, ascending.
    pub int_vars: Vec<usize>,
    /// Row lower bounds.
    pub row_lo: Vec<f64>,
    /// Row upper bounds.
    pub row_up: Vec<f64>,
    /// CSR starts (m + 1).
    pub row_start: Vec<usize>,
    /// CSR column indices.
    pub row_idx: Vec<usize>,
    /// CSR values.
    pub row_val: Vec<f64>,
    /// CSC starts (n + 1).
    pub col_start: Vec<usize>,
    /// CSC row indices (sorted per column).
    pub col_idx: Vec<usize>,
    /// CSC values.
    pub col_val: Vec<f64>,
    /// True when `c·x` is an integer for every integral point: integer costs on integer variables
    /// and zero costs on continuous ones. Then node bounds can be rounded up.
    pub integral_objective: bool,
}

impl Problem {
    /// The internal form of `model`.
    pub fn new(model: &MilpModel) -> Self {
        let sign = match model.objective().sense {
            Sense::Minimize => 1.0,
            Sense::Maximize => -1.0,
        };
        let c: Vec<f64> = model
            .objective()
            .coefficients
            .iter()
            .map(|v| sign * v)
            .collect();
        let offset = sign * model.objective().constant;
        let mut lb = Vec::with_capacity(model.num_vars());
        let mut ub = Vec::with_capacity(model.num_vars());
        let mut integer = Vec::with_capacity(model.num_vars());
        for v in model.vars() {
            let int = v.kind.is_integral();
            integer.push(int);
            if int {
                lb.push(v.lower.ceil());
                ub.push(v.upper.floor());
            } else {
                lb.push(v.lower);
                ub.push(v.upper);
            }
        }
        let int_vars = (0..model.num_vars()).filter(|&j| integer[j]).collect();
        let integral_objective =
            c.iter().zip(&integer).all(
                |(&cj, &int)| {
                    if int {
                        cj == cj.round()
                    } else {
                        cj == 0.0
                    }
                },
            );
        let csr = model.csr();
        let csc = model.csc();
        Problem {
            n: model.num_vars(),
            m: model.num_rows(),
            c,
            offset,
            sign,
            lb,
            ub,
            integer,
            int_vars,
            row_lo: model.rows().iter().map(|r| r.lower).collect(),
            row_up: model.rows().iter().map(|r| r.upper).collect(),
            row_start: csr.starts.clone(),
            row_idx: csr.indices.clone(),
            row_val: csr.values.clone(),
            col_start: csc.starts.clone(),
            col_idx: csc.indices.clone(),
            col_val: csc.values.clone(),
            integral_objective,
        }
    }

    /// This problem with `rows` appended: the root cut loop's cuts, which every integer-feasible
    /// point of the root box satisfies. CSR and CSC are rebuilt.
    pub fn with_rows(&self, rows: &[CutRow]) -> Problem {
        let mut p = self.clone();
        for row in rows {
            let mut entries = row.entries.clone();
            entries.sort_by_key(|e| e.0);
            for (j, v) in entries {
                p.row_idx.push(j);
                p.row_val.push(v);
            }
            p.row_start.push(p.row_idx.len());
            p.row_lo.push(row.lower);
            p.row_up.push(row.upper);
        }
        p.m = p.row_lo.len();
        let csr = CompressedMatrix {
            starts: std::mem::take(&mut p.row_start),
            indices: std::mem::take(&mut p.row_idx),
            values: std::mem::take(&mut p.row_val),
        };
        let csc = csr.transpose(p.n);
        (p.row_start, p.row_idx, p.row_val) = (csr.starts, csr.indices, csr.values);
        (p.col_start, p.col_idx, p.col_val) = (csc.starts, csc.indices, csc.values);
        p
    }

    /// This problem without the rows from `first` on whose slack at `x` exceeds `1e-6 · (1 +
    /// |side|)` on every finite side: cuts the LP point does not need (they are valid, so dropping
    /// them only weakens the relaxation where they do not bind).
    pub fn without_slack_rows(&self, first: usize, x: &[f64]) -> Problem {
        let keep: Vec<bool> = (0..self.m)
            .map(|i| {
                if i < first {
                    return true;
                }
                let act: f64 = self.row(i).map(|(j, v)| v * x[j]).sum();
                let (lo, up) = (self.row_lo[i], self.row_up[i]);
                let tight =
                    |side: f64, slack: f64| side.is_finite() && slack <= 1e-6 * (1.0 + side.abs());
                tight(up, up - act) || tight(lo, act - lo)
            })
            .collect();
        if keep.iter().all(|&k| k) {
            return self.clone();
        }
        let rows: Vec<CutRow> = (first..self.m)
            .filter(|&i| keep[i])
            .map(|i| CutRow {
                entries: self.row(i).collect(),
                lower: self.row_lo[i],
                upper: self.row_up[i],
            })
            .collect();
        let mut base = self.clone();
        base.m = first;
        base.row_lo.truncate(first);
        base.row_up.truncate(first);
        let nnz = base.row_start[first];
        base.row_start.truncate(first + 1);
        base.row_idx.truncate(nnz);
        base.row_val.truncate(nnz);
        base.with_rows(&rows)
    }

    /// This problem with the objective cutoff row `c·x + offset <= cutoff` appended: for
    /// propagation and probing only (in an LP a row parallel to the objective leaves no interior
    /// to the optimal face). Every point better than `cutoff` satisfies it.
    pub fn with_objective_cutoff(&self, cutoff: f64) -> Problem {
        let entries: Vec<(usize, f64)> = self
            .c
            .iter()
            .enumerate()
            .filter(|(_, &v)| v != 0.0)
            .map(|(j, &v)| (j, v))
            .collect();
        self.with_rows(&[CutRow {
            entries,
            lower: f64::NEG_INFINITY,
            upper: cutoff - self.offset,
        }])
    }

    /// Entries `(column, value)` of row `i`.
    pub fn row(&self, i: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        let r = self.row_start[i]..self.row_start[i + 1];
        self.row_idx[r.clone()]
            .iter()
            .copied()
            .zip(self.row_val[r].iter().copied())
    }

    /// Entries `(row, value)` of column `j`.
    pub fn col(&self, j: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        let r = self.col_start[j]..self.col_start[j + 1];
        self.col_idx[r.clone()]
            .iter()
            .copied()
            .zip(self.col_val[r].iter().copied())
    }

    /// Internal (minimisation) objective of `x`, offset included.
    pub fn objective(&self, x: &[f64]) -> f64 {
        self.offset + self.c.iter().zip(x).map(|(c, v)| c * v).sum::<f64>()
    }

    /// A model-sense objective value from an internal one (or back: the map is its own inverse).
    pub fn to_model(&self, internal: f64) -> f64 {
        self.sign * internal
    }

    /// A bound on `c·x + offset` rounded up to the next attainable value when the objective is integral.
    pub fn round_bound(&self, bound: f64) -> f64 {
        if self.integral_objective && bound.is_finite() {
            let core = bound - self.offset;
            (core - 1e-6 - 1e-9 * core.abs()).ceil() + self.offset
        } else {
            bound
        }
    }

    /// Distance of `v` to the nearest integer.
    pub fn frac(v: f64) -> f64 {
        (v - v.round()).abs()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rccs_ir::{ModelBuilder, Sense, VarKind};

    #[test]
    fn appended_rows_appear_in_rows_and_columns() {
        let mut m = ModelBuilder::new("rows");
        let f = m.family("test");
        let x = m.add_var("x", 0.0, 4.0, VarKind::Continuous, f);
        let _y = m.add_var("y", 0.0, 1.0, VarKind::Binary, f);
        let z = m.add_var("z", 0.0, 1.0, VarKind::Binary, f);
        m.add_row("r0", f, &[(x, 1.0), (z, 2.0)], f64::NEG_INFINITY, 3.0);
        m.set_objective(Sense::Minimize, &[(x, 1.0)], 0.0);
        let p = Problem::new(&m.build().expect("valid model"));
        let cuts = [
            CutRow {
                entries: vec![(2, -1.0), (0, 1.0)],
                lower: f64::NEG_INFINITY,
                upper: 0.5,
            },
            CutRow {
                entries: vec![(1, 1.0)],
                lower: 0.0,
                upper: f64::INFINITY,
            },
        ];
        let q = p.with_rows(&cuts);
        assert_eq!((q.n, q.m), (3, 3));
        assert_eq!(q.row(0).collect::<Vec<_>>(), p.row(0).collect::<Vec<_>>());
        // Entries sorted by column within a row.
        assert_eq!(q.row(1).collect::<Vec<_>>(), vec![(0, 1.0), (2, -1.0)]);
        assert_eq!(q.row(2).collect::<Vec<_>>(), vec![(1, 1.0)]);
        assert_eq!((q.row_lo[1], q.row_up[1]), (f64::NEG_INFINITY, 0.5));
        assert_eq!((q.row_lo[2], q.row_up[2]), (0.0, f64::INFINITY));
        // The columns see the same entries, rows ascending.
        assert_eq!(q.col(0).collect::<Vec<_>>(), vec![(0, 1.0), (1, 1.0)]);
        assert_eq!(q.col(1).collect::<Vec<_>>(), vec![(2, 1.0)]);
        assert_eq!(q.col(2).collect::<Vec<_>>(), vec![(0, 2.0), (1, -1.0)]);
    }
}

//! The postsolve stack: maps a solution of the presolved model back to the original model.
//!
//! Every reduction that removes a column records how to recover its value ([`Step`]); reductions
//! that only change rows (removed rows, tightened bounds or coefficients) need no step, since the
//! columns they leave keep their values. [`Postsolve::solution`] starts from the presolved
//! solution on the kept columns and undoes the steps in reverse order. The result is checked
//! against the original model by the caller (`rccs_ir::check`), never trusted.

/// How to recover the value of one removed column.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Step {
    /// The column was fixed at this value.
    Fixed { col: usize, value: f64 },
    /// The column was substituted out: `x_col = constant + Σ coef·x_k` (a doubleton equation, or a
    /// free column singleton solved from its row).
    Substituted {
        col: usize,
        constant: f64,
        terms: Vec<(usize, f64)>,
    },
    /// Two parallel columns merged: the kept column `col` stood for `x_col + scale·x_other`, with
    /// `x_col ∈ [col_lb, col_ub]`, `x_other ∈ [other_lb, other_ub]`.
    Merged {
        col: usize,
        other: usize,
        scale: f64,
        col_bounds: (f64, f64),
        other_bounds: (f64, f64),
        integral: bool,
    },
}

/// The presolve's map back to the original columns.
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct Postsolve {
    /// Columns of the original model.
    pub n: usize,
    /// Original column of each presolved column.
    pub kept: Vec<usize>,
    /// The reductions that removed columns, in the order they were made.
    pub steps: Vec<Step>,
}

impl Postsolve {
    /// The original-model point of the presolved point `reduced` (one value per kept column).
    pub fn solution(&self, reduced: &[f64]) -> Vec<f64> {
        let mut x = vec![0.0; self.n];
        for (k, &j) in self.kept.iter().enumerate() {
            x[j] = reduced[k];
        }
        for step in self.steps.iter().rev() {
            match step {
                Step::Fixed { col, value } => x[*col] = *value,
                Step::Substituted {
                    col,
                    constant,
                    terms,
                } => {
                    x[*col] = constant + terms.iter().map(|&(k, c)| c * x[k]).sum::<f64>();
                }
                Step::Merged {
                    col,
                    other,
                    scale,
                    col_bounds,
                    other_bounds,
                    integral,
                } => {
                    // y = x_col + s·x_other: put as much as fits into x_col, the rest into x_other.
                    let y = x[*col];
                    let (ol, ou) = *other_bounds;
                    // x_other's range that keeps x_col = y − s·x_other within its bounds.
                    let (cl, cu) = *col_bounds;
                    let (a, b) = ((y - cu) / scale, (y - cl) / scale);
                    let (lo, hi) = (a.min(b).max(ol), a.max(b).min(ou));
                    let mut xo = if lo <= 0.0 && 0.0 <= hi {
                        0.0
                    } else if lo > 0.0 {
                        lo
                    } else {
                        hi
                    };
                    if *integral {
                        xo = xo.round().clamp(ol, ou);
                    }
                    x[*other] = xo;
                    x[*col] = y - scale * xo;
                }
            }
        }
        x
    }

    /// The presolved point of an original one (the kept columns' values; what a merged column
    /// stands for is summed), for MIP starts.
    pub fn reduce(&self, original: &[f64]) -> Vec<f64> {
        let mut pos = vec![usize::MAX; self.n];
        for (k, &j) in self.kept.iter().enumerate() {
            pos[j] = k;
        }
        let mut y: Vec<f64> = self.kept.iter().map(|&j| original[j]).collect();
        for step in &self.steps {
            if let Step::Merged {
                col, other, scale, ..
            } = step
            {
                if pos[*col] != usize::MAX {
                    y[pos[*col]] += scale * original[*other];
                }
            }
        }
        y
    }

    /// The presolved column of an original one, if it was kept.
    pub fn reduced_column(&self, original: usize) -> Option<usize> {
        self.kept.iter().position(|&j| j == original)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_are_undone_in_reverse_order() {
        // x0 kept; x1 = 2 + 3·x2 where x2 was fixed at 1 later.
        let ps = Postsolve {
            n: 3,
            kept: vec![0],
            steps: vec![
                Step::Substituted {
                    col: 1,
                    constant: 2.0,
                    terms: vec![(2, 3.0)],
                },
                Step::Fixed { col: 2, value: 1.0 },
            ],
        };
        assert_eq!(ps.solution(&[7.0]), vec![7.0, 5.0, 1.0]);
    }

    #[test]
    fn a_merged_column_splits_within_both_boxes() {
        // y = x0 + x1 with x0, x1 ∈ [0, 3] integer, y = 5: x0 = 3, x1 = 2 or similar.
        let ps = Postsolve {
            n: 2,
            kept: vec![0],
            steps: vec![Step::Merged {
                col: 0,
                other: 1,
                scale: 1.0,
                col_bounds: (0.0, 3.0),
                other_bounds: (0.0, 3.0),
                integral: true,
            }],
        };
        let x = ps.solution(&[5.0]);
        assert_eq!(x[0] + x[1], 5.0);
        assert!(
            (0.0..=3.0).contains(&x[0]) && (0.0..=3.0).contains(&x[1]),
            "{x:?}"
        );
        assert_eq!(ps.reduce(&x), vec![5.0]);
    }
}

//! The validated MILP: variables, rows, objective, family tags, the matrix in CSR and CSC form, statistics.

use crate::error::IrError;
use crate::matrix::CompressedMatrix;
use serde::{Deserialize, Serialize};
use std::fmt;

/// Index of a variable (a column) in a model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct VarId(pub usize);

/// Index of a row (a linear constraint) in a model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct RowId(pub usize);

/// Index of a constraint family (see [`crate::ModelBuilder::family`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct FamilyId(pub usize);

/// Domain of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum VarKind {
    /// Any real value within the bounds.
    Continuous,
    /// Any integer value within the bounds.
    Integer,
    /// An integer in `{0, 1}` (the bounds are intersected with `[0, 1]` at validation).
    Binary,
}

impl VarKind {
    /// True for [`VarKind::Integer`] and [`VarKind::Binary`].
    pub fn is_integral(self) -> bool {
        !matches!(self, VarKind::Continuous)
    }
}

/// Optimisation sense of the objective.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Sense {
    /// Minimise the objective (the default).
    #[default]
    Minimize,
    /// Maximise the objective.
    Maximize,
}

/// A variable (a column of the model).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Variable {
    /// Unique name (also used in MPS files).
    pub name: String,
    /// Lower bound (`-inf` allowed).
    pub lower: f64,
    /// Upper bound (`+inf` allowed).
    pub upper: f64,
    /// Continuous, integer or binary.
    pub kind: VarKind,
    /// The family that created the variable.
    pub family: FamilyId,
}

/// Big-M bookkeeping of an indicator row: which binaries switch the row off, and with which M each.
///
/// Each entry `(b, M)` means: the row was written as `a·x <= upper + M·(1 - b)` (or the mirrored form for a
/// lower bound), so it is enforced when `b = 1` and made redundant by `M` when `b = 0`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BigM {
    /// The indicator binaries and their M values.
    pub terms: Vec<(VarId, f64)>,
}

/// A linear row `lower <= a·x <= upper` (coefficients live in the model's sparse matrix).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// Unique name (also used in MPS files).
    pub name: String,
    /// Lower bound (`-inf` for none).
    pub lower: f64,
    /// Upper bound (`+inf` for none).
    pub upper: f64,
    /// The family that created the row.
    pub family: FamilyId,
    /// Set when the row is a big-M (indicator) row.
    pub big_m: Option<BigM>,
}

/// Linear objective `constant + c·x`, minimised or maximised.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct Objective {
    /// Minimise or maximise.
    pub sense: Sense,
    /// Dense objective coefficients, one per variable.
    pub coefficients: Vec<f64>,
    /// Constant term.
    pub constant: f64,
}

/// A validated MILP with its constraint matrix in CSR and CSC form.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MilpModel {
    pub(crate) name: String,
    pub(crate) families: Vec<String>,
    pub(crate) vars: Vec<Variable>,
    pub(crate) rows: Vec<Row>,
    pub(crate) objective: Objective,
    pub(crate) csr: CompressedMatrix,
    pub(crate) csc: CompressedMatrix,
}

impl MilpModel {
    /// Model name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Family names, indexed by [`FamilyId`].
    pub fn families(&self) -> &[String] {
        &self.families
    }
    /// Name of family `f` (`"?"` for an unknown id).
    pub fn family_name(&self, f: FamilyId) -> &str {
        self.families.get(f.0).map_or("?", String::as_str)
    }
    /// All variables (columns).
    pub fn vars(&self) -> &[Variable] {
        &self.vars
    }
    /// All rows.
    pub fn rows(&self) -> &[Row] {
        &self.rows
    }
    /// Number of variables.
    pub fn num_vars(&self) -> usize {
        self.vars.len()
    }
    /// Number of rows.
    pub fn num_rows(&self) -> usize {
        self.rows.len()
    }
    /// Number of nonzero matrix entries.
    pub fn nnz(&self) -> usize {
        self.csr.nnz()
    }
    /// The objective.
    pub fn objective(&self) -> &Objective {
        &self.objective
    }
    /// The same variables and rows with a zero objective (same sense, no constant): the
    /// feasibility version of the model, for which every feasible point is optimal — a MIP solver
    /// then ends at its first feasible point, and its search is guided by feasibility alone.
    ///
    /// ```
    /// use rccs_ir::{ModelBuilder, Sense, VarKind};
    /// let mut b = ModelBuilder::new("m");
    /// let f = b.family("f");
    /// let x = b.add_var("x", 0.0, 1.0, VarKind::Binary, f);
    /// b.set_objective(Sense::Minimize, &[(x, 3.0)], 1.0);
    /// let model = b.build().unwrap();
    /// let feasibility = model.with_zero_objective();
    /// assert_eq!(feasibility.objective_value(&[1.0]), 0.0);
    /// assert_eq!(feasibility.num_rows(), model.num_rows());
    /// ```
    pub fn with_zero_objective(&self) -> MilpModel {
        let mut m = self.clone();
        m.objective.coefficients.iter_mut().for_each(|c| *c = 0.0);
        m.objective.constant = 0.0;
        m
    }
    /// A copy with the bounds of some variables tightened to `[lower, upper]` (each intersected
    /// with the variable's own bounds, so the result is a restriction of the model). An empty
    /// intersection is an error naming the variable: the restriction is empty, no solve needed.
    ///
    /// ```
    /// use rccs_ir::{ModelBuilder, Sense, VarKind};
    /// let mut b = ModelBuilder::new("m");
    /// let f = b.family("f");
    /// let x = b.add_var("x", 0.0, 5.0, VarKind::Integer, f);
    /// b.set_objective(Sense::Minimize, &[(x, 1.0)], 0.0);
    /// let m = b.build().unwrap();
    /// let r = m.with_tightened_bounds(&[(x, 2.0, 9.0)]).unwrap();
    /// assert_eq!((r.vars()[0].lower, r.vars()[0].upper), (2.0, 5.0));
    /// assert!(m.with_tightened_bounds(&[(x, 6.0, 7.0)]).is_err());
    /// ```
    pub fn with_tightened_bounds(
        &self,
        changes: &[(VarId, f64, f64)],
    ) -> Result<MilpModel, IrError> {
        let mut m = self.clone();
        let count = m.vars.len();
        for &(id, lower, upper) in changes {
            let v = m.vars.get_mut(id.0).ok_or(IrError::IndexOutOfRange {
                place: "a bound change".to_string(),
                index: id.0,
                count,
            })?;
            if lower.is_nan() || upper.is_nan() {
                return Err(IrError::InvalidBound {
                    what: "variable",
                    name: v.name.clone(),
                    lower,
                    upper,
                });
            }
            let (lo, up) = (v.lower.max(lower), v.upper.min(upper));
            if lo > up {
                return Err(IrError::InvertedBounds {
                    what: "variable",
                    name: v.name.clone(),
                    lower: lo,
                    upper: up,
                });
            }
            v.lower = lo;
            v.upper = up;
        }
        Ok(m)
    }
    /// The matrix, row-major.
    pub fn csr(&self) -> &CompressedMatrix {
        &self.csr
    }
    /// The matrix, column-major (row indices sorted within each column).
    pub fn csc(&self) -> &CompressedMatrix {
        &self.csc
    }
    /// Index of the variable called `name`, by linear search.
    pub fn var_by_name(&self, name: &str) -> Option<VarId> {
        self.vars.iter().position(|v| v.name == name).map(VarId)
    }
    /// True if any variable is integer or binary.
    pub fn has_integers(&self) -> bool {
        self.vars.iter().any(|v| v.kind.is_integral())
    }
    /// Objective value `constant + c·x` of a full assignment.
    pub fn objective_value(&self, x: &[f64]) -> f64 {
        self.objective.constant
            + self
                .objective
                .coefficients
                .iter()
                .zip(x)
                .map(|(c, v)| c * v)
                .sum::<f64>()
    }
    /// Row activities `A x`.
    pub fn row_activities(&self, x: &[f64]) -> Vec<f64> {
        (0..self.num_rows())
            .map(|r| self.csr.row(r).map(|(c, v)| v * x[c]).sum())
            .collect()
    }
    /// Counts of variables, rows and nonzeros, in total and per family.
    pub fn statistics(&self) -> ModelStatistics {
        let mut per_family: Vec<FamilyStatistics> = self
            .families
            .iter()
            .map(|f| FamilyStatistics {
                family: f.clone(),
                ..FamilyStatistics::default()
            })
            .collect();
        let mut total = FamilyStatistics {
            family: "total".to_string(),
            ..FamilyStatistics::default()
        };
        for v in &self.vars {
            for s in [&mut per_family[v.family.0], &mut total] {
                match v.kind {
                    VarKind::Continuous => s.continuous += 1,
                    VarKind::Integer => s.integer += 1,
                    VarKind::Binary => s.binary += 1,
                }
            }
        }
        for (r, row) in self.rows.iter().enumerate() {
            let nz = self.csr.starts[r + 1] - self.csr.starts[r];
            for s in [&mut per_family[row.family.0], &mut total] {
                s.rows += 1;
                s.nonzeros += nz;
                if row.big_m.is_some() {
                    s.big_m_rows += 1;
                }
            }
        }
        ModelStatistics { per_family, total }
    }
}

/// Counts for one family (or the whole model).
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct FamilyStatistics {
    /// Family name (`"total"` for the whole model).
    pub family: String,
    /// Continuous variables.
    pub continuous: usize,
    /// General integer variables.
    pub integer: usize,
    /// Binary variables.
    pub binary: usize,
    /// Rows.
    pub rows: usize,
    /// Nonzeros in the family's rows.
    pub nonzeros: usize,
    /// Big-M (indicator) rows.
    pub big_m_rows: usize,
}

/// Model statistics, per family and in total.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct ModelStatistics {
    /// One entry per family, in creation order.
    pub per_family: Vec<FamilyStatistics>,
    /// Totals over the model.
    pub total: FamilyStatistics,
}

impl fmt::Display for ModelStatistics {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{:<22} {:>8} {:>8} {:>8} {:>8} {:>10} {:>8}",
            "family", "cont", "int", "binary", "rows", "nonzeros", "big-M"
        )?;
        for s in self.per_family.iter().chain(std::iter::once(&self.total)) {
            writeln!(
                f,
                "{:<22} {:>8} {:>8} {:>8} {:>8} {:>10} {:>8}",
                s.family, s.continuous, s.integer, s.binary, s.rows, s.nonzeros, s.big_m_rows
            )?;
        }
        Ok(())
    }
}

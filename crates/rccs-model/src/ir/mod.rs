//! The solver-agnostic sparse MILP intermediate representation: variables, rows, objective, family tags, CSR/CSC.
//!
//! A model is built with a [`ModelBuilder`] (variables and rows are added one at a time, coefficients as
//! sparse `(variable, value)` pairs), then [`ModelBuilder::build`] validates it and assembles the constraint
//! matrix once into compressed sparse row ([`MilpModel::csr`]) and compressed sparse column
//! ([`MilpModel::csc`]) form. Backends only ever see a validated [`MilpModel`].
//!
//! Conventions:
//! - a row is `lower <= a·x <= upper`; `-inf`/`+inf` bounds mean "no bound" (an equality has `lower == upper`);
//! - duplicate `(row, column)` entries are **merged** by summing them; entries that are exactly zero after
//!   merging are dropped;
//! - every variable and row carries a [`FamilyId`] naming the constraint family that created it
//!   (e.g. `"dynamics"`, `"light_cone"`), so statistics and inspection can be given per family;
//! - a row created by a big-M construction records its indicator binaries and their M ([`BigM`]).
//!
//! ```
//! use rccs_model::ir::{ModelBuilder, Sense, VarKind};
//! let mut b = ModelBuilder::new("tiny");
//! let f = b.family("example");
//! let x = b.add_var("x", 0.0, 4.0, VarKind::Continuous, f);
//! let y = b.add_var("y", 0.0, 1.0, VarKind::Binary, f);
//! b.add_row("cap", f, &[(x, 1.0), (y, -4.0)], f64::NEG_INFINITY, 0.0);
//! b.set_objective(Sense::Maximize, &[(x, 1.0), (y, -0.5)], 0.0);
//! let model = b.build().unwrap();
//! assert_eq!(model.num_vars(), 2);
//! assert_eq!(model.csr().row(0).count(), 2);
//! ```

pub mod check;
pub mod mps;

use serde::{Deserialize, Serialize};
use std::collections::HashSet;
use std::fmt;
use std::hash::{BuildHasherDefault, Hasher};

/// Index of a variable (a column) in a model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct VarId(pub usize);

/// Index of a row (a linear constraint) in a model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct RowId(pub usize);

/// Index of a constraint family (see [`ModelBuilder::family`]).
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

/// A compressed sparse matrix, row- or column-major (see [`MilpModel::csr`] / [`MilpModel::csc`]).
///
/// For CSR, `starts[r]..starts[r + 1]` indexes the entries of row `r` and `indices` holds column numbers;
/// for CSC the roles are swapped. Indices are strictly increasing within each major slice.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct CompressedMatrix {
    /// Number of major slices plus one offsets into `indices`/`values`.
    pub starts: Vec<usize>,
    /// Minor index of each entry.
    pub indices: Vec<usize>,
    /// Value of each entry.
    pub values: Vec<f64>,
}

impl CompressedMatrix {
    /// Number of major slices (rows for CSR, columns for CSC).
    pub fn major_len(&self) -> usize {
        self.starts.len().saturating_sub(1)
    }

    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.values.len()
    }

    /// The entries `(minor index, value)` of major slice `i`.
    pub fn row(&self, i: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        let range = self.starts[i]..self.starts[i + 1];
        self.indices[range.clone()]
            .iter()
            .copied()
            .zip(self.values[range].iter().copied())
    }

    /// Alias of [`CompressedMatrix::row`] for column-major matrices.
    pub fn col(&self, j: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        self.row(j)
    }

    /// The other orientation, with `minor_len` major slices: CSR (m rows) to CSC over
    /// `minor_len` columns or back; indices come out sorted within each slice.
    ///
    /// ```
    /// use rccs_model::ir::CompressedMatrix;
    /// // Rows [1 0 2] and [0 3 0].
    /// let csr = CompressedMatrix { starts: vec![0, 2, 3], indices: vec![0, 2, 1], values: vec![1.0, 2.0, 3.0] };
    /// let csc = csr.transpose(3);
    /// assert_eq!(csc.col(2).collect::<Vec<_>>(), vec![(0, 2.0)]);
    /// assert_eq!(csc.col(1).collect::<Vec<_>>(), vec![(1, 3.0)]);
    /// ```
    pub fn transpose(&self, minor_len: usize) -> CompressedMatrix {
        let mut starts = vec![0usize; minor_len + 1];
        for &c in &self.indices {
            starts[c + 1] += 1;
        }
        for j in 0..minor_len {
            starts[j + 1] += starts[j];
        }
        let mut next = starts.clone();
        let mut indices = vec![0usize; self.nnz()];
        let mut values = vec![0.0; self.nnz()];
        for r in 0..self.major_len() {
            for (c, v) in self.row(r) {
                let p = next[c];
                indices[p] = r;
                values[p] = v;
                next[c] += 1;
            }
        }
        CompressedMatrix {
            starts,
            indices,
            values,
        }
    }
}

/// Errors found while validating a model in [`ModelBuilder::build`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum IrError {
    /// A coefficient (matrix, objective or big-M) is NaN or infinite.
    #[error("non-finite coefficient {value} in {place}")]
    NonFiniteCoefficient {
        /// Where the coefficient sits, e.g. `row 'dyn_x_1' column 'rx_1_0'`.
        place: String,
        /// The offending value.
        value: f64,
    },
    /// A bound is NaN, or a lower bound is `+inf`, or an upper bound is `-inf`.
    #[error("invalid bound on {what} '{name}': lower {lower}, upper {upper}")]
    InvalidBound {
        /// `"variable"` or `"row"`.
        what: &'static str,
        /// Name of the variable or row.
        name: String,
        /// Lower bound as given.
        lower: f64,
        /// Upper bound as given.
        upper: f64,
    },
    /// Lower bound above upper bound.
    #[error("{what} '{name}' has lower bound {lower} above upper bound {upper}")]
    InvertedBounds {
        /// `"variable"` or `"row"`.
        what: &'static str,
        /// Name of the variable or row.
        name: String,
        /// Lower bound.
        lower: f64,
        /// Upper bound.
        upper: f64,
    },
    /// A row or the objective refers to a variable that does not exist.
    #[error("{place} refers to variable index {index}, but the model has {count} variables")]
    IndexOutOfRange {
        /// Where the bad index sits.
        place: String,
        /// The bad index.
        index: usize,
        /// Number of variables.
        count: usize,
    },
    /// A family id that was not created by [`ModelBuilder::family`].
    #[error("{place} uses unknown family id {family}")]
    UnknownFamily {
        /// Where the family id sits.
        place: String,
        /// The bad id.
        family: usize,
    },
    /// Two variables or two rows share a name.
    #[error("duplicate {what} name '{name}'")]
    DuplicateName {
        /// `"variable"` or `"row"`.
        what: &'static str,
        /// The repeated name.
        name: String,
    },
    /// A name is empty or contains white space (MPS cannot carry it).
    #[error("invalid {what} name {name:?}: names must be non-empty and free of white space")]
    InvalidName {
        /// `"variable"` or `"row"`.
        what: &'static str,
        /// The bad name.
        name: String,
    },
    /// An integer variable whose bounds contain no integer.
    #[error("integer variable '{name}' has no integer value in [{lower}, {upper}]")]
    EmptyIntegerDomain {
        /// Variable name.
        name: String,
        /// Lower bound.
        lower: f64,
        /// Upper bound.
        upper: f64,
    },
}

/// Incrementally builds a [`MilpModel`].
#[derive(Debug, Clone, Default)]
pub struct ModelBuilder {
    name: String,
    families: Vec<String>,
    vars: Vec<Variable>,
    rows: Vec<Row>,
    /// Triplets `(row, column, value)` in insertion order.
    triplets: Vec<(usize, usize, f64)>,
    objective: Vec<(usize, f64)>,
    sense: Sense,
    constant: f64,
}

impl ModelBuilder {
    /// An empty model called `name`.
    pub fn new(name: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            ..Self::default()
        }
    }

    /// The id of family `name`, created on first use.
    pub fn family(&mut self, name: &str) -> FamilyId {
        if let Some(i) = self.families.iter().position(|f| f == name) {
            return FamilyId(i);
        }
        self.families.push(name.to_string());
        FamilyId(self.families.len() - 1)
    }

    /// Adds a variable and returns its id. Bounds are checked in [`ModelBuilder::build`].
    pub fn add_var(
        &mut self,
        name: impl Into<String>,
        lower: f64,
        upper: f64,
        kind: VarKind,
        family: FamilyId,
    ) -> VarId {
        self.vars.push(Variable {
            name: name.into(),
            lower,
            upper,
            kind,
            family,
        });
        VarId(self.vars.len() - 1)
    }

    /// Adds the row `lower <= Σ coef·x <= upper` and returns its id.
    pub fn add_row(
        &mut self,
        name: impl Into<String>,
        family: FamilyId,
        coefficients: &[(VarId, f64)],
        lower: f64,
        upper: f64,
    ) -> RowId {
        let r = self.rows.len();
        self.rows.push(Row {
            name: name.into(),
            lower,
            upper,
            family,
            big_m: None,
        });
        self.triplets
            .extend(coefficients.iter().map(|&(v, c)| (r, v.0, c)));
        RowId(r)
    }

    /// Marks row `row` as a big-M row switched off by the given binaries with the given M values.
    pub fn mark_big_m(&mut self, row: RowId, terms: Vec<(VarId, f64)>) {
        if let Some(r) = self.rows.get_mut(row.0) {
            r.big_m = Some(BigM { terms });
        }
    }

    /// Sets the objective `constant + Σ coef·x` with its sense (replacing any previous one).
    pub fn set_objective(&mut self, sense: Sense, coefficients: &[(VarId, f64)], constant: f64) {
        self.sense = sense;
        self.constant = constant;
        self.objective = coefficients.iter().map(|&(v, c)| (v.0, c)).collect();
    }

    /// Adds `coef` to the objective coefficient of `var` (the sense is left as it is).
    pub fn add_objective_term(&mut self, var: VarId, coef: f64) {
        self.objective.push((var.0, coef));
    }

    /// Adds `value` to the objective's constant term.
    pub fn add_objective_constant(&mut self, value: f64) {
        self.constant += value;
    }

    /// Number of variables added so far.
    pub fn num_vars(&self) -> usize {
        self.vars.len()
    }

    /// Number of rows added so far.
    pub fn num_rows(&self) -> usize {
        self.rows.len()
    }

    /// The variable `v` as added so far.
    pub fn var(&self, v: VarId) -> Option<&Variable> {
        self.vars.get(v.0)
    }

    /// Changes the bounds of variable `v` (no effect on an unknown id).
    pub fn set_var_bounds(&mut self, v: VarId, lower: f64, upper: f64) {
        if let Some(var) = self.vars.get_mut(v.0) {
            var.lower = lower;
            var.upper = upper;
        }
    }

    /// Validates the model and assembles CSR and CSC once (duplicate entries are summed, zeros dropped).
    pub fn build(self) -> Result<MilpModel, IrError> {
        let ModelBuilder {
            name,
            families,
            mut vars,
            rows,
            triplets,
            objective,
            sense,
            constant,
        } = self;
        let n = vars.len();
        let m = rows.len();

        let mut names: HashSet<&str, BuildHasherDefault<NameHasher>> =
            HashSet::with_capacity_and_hasher(n.max(m), BuildHasherDefault::default());
        for v in &mut vars {
            check_name("variable", &v.name)?;
            if !names.insert(v.name.as_str()) {
                return Err(IrError::DuplicateName {
                    what: "variable",
                    name: v.name.clone(),
                });
            }
            if v.family.0 >= families.len() {
                return Err(IrError::UnknownFamily {
                    place: format!("variable '{}'", v.name),
                    family: v.family.0,
                });
            }
            check_bounds("variable", &v.name, v.lower, v.upper)?;
            if v.kind == VarKind::Binary {
                v.lower = v.lower.max(0.0);
                v.upper = v.upper.min(1.0);
            }
            if v.kind.is_integral() && v.lower.ceil() > v.upper.floor() {
                return Err(IrError::EmptyIntegerDomain {
                    name: v.name.clone(),
                    lower: v.lower,
                    upper: v.upper,
                });
            }
        }
        names.clear();
        for r in &rows {
            check_name("row", &r.name)?;
            if !names.insert(r.name.as_str()) {
                return Err(IrError::DuplicateName {
                    what: "row",
                    name: r.name.clone(),
                });
            }
            if r.family.0 >= families.len() {
                return Err(IrError::UnknownFamily {
                    place: format!("row '{}'", r.name),
                    family: r.family.0,
                });
            }
            check_bounds("row", &r.name, r.lower, r.upper)?;
            if let Some(bm) = &r.big_m {
                for &(b, mv) in &bm.terms {
                    if b.0 >= n {
                        return Err(IrError::IndexOutOfRange {
                            place: format!("big-M of row '{}'", r.name),
                            index: b.0,
                            count: n,
                        });
                    }
                    if !mv.is_finite() {
                        return Err(IrError::NonFiniteCoefficient {
                            place: format!("big-M of row '{}'", r.name),
                            value: mv,
                        });
                    }
                }
            }
        }
        drop(names);

        for &(r, c, v) in &triplets {
            if c >= n {
                return Err(IrError::IndexOutOfRange {
                    place: format!("row '{}'", rows[r].name),
                    index: c,
                    count: n,
                });
            }
            if !v.is_finite() {
                return Err(IrError::NonFiniteCoefficient {
                    place: format!("row '{}' column '{}'", rows[r].name, vars[c].name),
                    value: v,
                });
            }
        }
        let mut obj = vec![0.0; n];
        for &(c, v) in &objective {
            if c >= n {
                return Err(IrError::IndexOutOfRange {
                    place: "objective".to_string(),
                    index: c,
                    count: n,
                });
            }
            if !v.is_finite() {
                return Err(IrError::NonFiniteCoefficient {
                    place: format!("objective column '{}'", vars[c].name),
                    value: v,
                });
            }
            obj[c] += v;
        }
        if !constant.is_finite() {
            return Err(IrError::NonFiniteCoefficient {
                place: "objective constant".to_string(),
                value: constant,
            });
        }

        let csr = assemble_csr(m, n, &triplets);
        let csc = csr.transpose(n);
        Ok(MilpModel {
            name,
            families,
            vars,
            rows,
            objective: Objective {
                sense,
                coefficients: obj,
                constant,
            },
            csr,
            csc,
        })
    }
}

/// A fast multiplicative hasher (FxHash's mixing) for the name-uniqueness check of
/// [`ModelBuilder::build`]: names are short and not adversarial, and SipHash was a sixth of the
/// build time of the paper mission's model.
#[derive(Default)]
struct NameHasher(u64);

impl Hasher for NameHasher {
    fn write(&mut self, bytes: &[u8]) {
        const K: u64 = 0x517c_c1b7_2722_0a95;
        let mut chunks = bytes.chunks_exact(8);
        for c in &mut chunks {
            let mut word = [0u8; 8];
            word.copy_from_slice(c);
            self.0 = (self.0.rotate_left(5) ^ u64::from_le_bytes(word)).wrapping_mul(K);
        }
        for &b in chunks.remainder() {
            self.0 = (self.0.rotate_left(5) ^ u64::from(b)).wrapping_mul(K);
        }
    }
    fn finish(&self) -> u64 {
        self.0
    }
}

fn check_name(what: &'static str, name: &str) -> Result<(), IrError> {
    let has_space = if name.is_ascii() {
        // The ASCII White_Space characters of `char::is_whitespace`: U+0009–U+000D and U+0020.
        name.bytes().any(|b| matches!(b, 9..=13 | 32))
    } else {
        name.chars().any(char::is_whitespace)
    };
    if name.is_empty() || has_space {
        return Err(IrError::InvalidName {
            what,
            name: name.to_string(),
        });
    }
    Ok(())
}

fn check_bounds(what: &'static str, name: &str, lower: f64, upper: f64) -> Result<(), IrError> {
    if lower.is_nan() || upper.is_nan() || lower == f64::INFINITY || upper == f64::NEG_INFINITY {
        return Err(IrError::InvalidBound {
            what,
            name: name.to_string(),
            lower,
            upper,
        });
    }
    if lower > upper {
        return Err(IrError::InvertedBounds {
            what,
            name: name.to_string(),
            lower,
            upper,
        });
    }
    Ok(())
}

/// Counting sort of triplets by row, then per row by column, merging duplicates and dropping zeros.
fn assemble_csr(m: usize, n: usize, triplets: &[(usize, usize, f64)]) -> CompressedMatrix {
    let mut counts = vec![0usize; m + 1];
    for &(r, _, _) in triplets {
        counts[r + 1] += 1;
    }
    for i in 0..m {
        counts[i + 1] += counts[i];
    }
    let mut next = counts.clone();
    let mut cols = vec![0usize; triplets.len()];
    let mut vals = vec![0.0f64; triplets.len()];
    for &(r, c, v) in triplets {
        let p = next[r];
        cols[p] = c;
        vals[p] = v;
        next[r] += 1;
    }
    // Per row: sort by column, merge duplicates, drop zeros; compact in place.
    let mut starts = Vec::with_capacity(m + 1);
    starts.push(0);
    let mut order: Vec<(usize, f64)> = Vec::new();
    let mut seen = vec![usize::MAX; n];
    let mut out = 0usize;
    for r in 0..m {
        order.clear();
        let (lo, hi) = (counts[r], counts[r + 1]);
        for p in lo..hi {
            let c = cols[p];
            if seen[c] == r {
                if let Some(e) = order.iter_mut().rev().find(|e| e.0 == c) {
                    e.1 += vals[p];
                }
            } else {
                seen[c] = r;
                order.push((c, vals[p]));
            }
        }
        order.sort_unstable_by_key(|e| e.0);
        for &(c, v) in &order {
            if v != 0.0 {
                cols[out] = c;
                vals[out] = v;
                out += 1;
            }
        }
        starts.push(out);
    }
    cols.truncate(out);
    vals.truncate(out);
    CompressedMatrix {
        starts,
        indices: cols,
        values: vals,
    }
}

/// A validated MILP with its constraint matrix in CSR and CSC form.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MilpModel {
    name: String,
    families: Vec<String>,
    vars: Vec<Variable>,
    rows: Vec<Row>,
    objective: Objective,
    csr: CompressedMatrix,
    csc: CompressedMatrix,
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
    /// use rccs_model::ir::{ModelBuilder, Sense, VarKind};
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

#[cfg(test)]
mod tests {
    use super::*;

    fn small() -> ModelBuilder {
        let mut b = ModelBuilder::new("t");
        let f = b.family("f");
        let x = b.add_var("x", 0.0, 10.0, VarKind::Continuous, f);
        let y = b.add_var("y", -1.0, 5.0, VarKind::Integer, f);
        let z = b.add_var("z", 0.0, 1.0, VarKind::Binary, f);
        b.add_row("r0", f, &[(z, 1.0), (x, 2.0), (x, 1.0)], 1.0, 8.0);
        b.add_row(
            "r1",
            f,
            &[(y, 1.0), (y, -1.0), (z, 3.0)],
            f64::NEG_INFINITY,
            2.0,
        );
        b.set_objective(Sense::Minimize, &[(x, 1.0), (y, 2.0), (x, 0.5)], 3.0);
        b
    }

    #[test]
    fn assembles_merging_duplicates_and_dropping_zeros() {
        let m = small().build().unwrap();
        let r0: Vec<_> = m.csr().row(0).collect();
        assert_eq!(r0, vec![(0, 3.0), (2, 1.0)]);
        let r1: Vec<_> = m.csr().row(1).collect();
        assert_eq!(r1, vec![(2, 3.0)]);
        let c2: Vec<_> = m.csc().col(2).collect();
        assert_eq!(c2, vec![(0, 1.0), (1, 3.0)]);
        assert_eq!(m.csc().col(1).count(), 0);
        assert_eq!(m.objective().coefficients, vec![1.5, 2.0, 0.0]);
        assert_eq!(m.nnz(), 3);
        assert_eq!(m.objective_value(&[1.0, 1.0, 0.0]), 6.5);
    }

    #[test]
    fn rejects_bad_models_with_names() {
        let mut b = small();
        let f = b.family("f");
        b.add_var("x", 0.0, 1.0, VarKind::Continuous, f);
        assert!(matches!(b.build(), Err(IrError::DuplicateName { .. })));

        let mut b = small();
        let f = b.family("f");
        b.add_var("w", 2.0, 1.0, VarKind::Continuous, f);
        let e = b.build().unwrap_err();
        assert!(e.to_string().contains("'w'"), "{e}");

        let mut b = small();
        let f = b.family("f");
        b.add_row("bad", f, &[(VarId(0), f64::NAN)], 0.0, 1.0);
        let e = b.build().unwrap_err();
        assert!(e.to_string().contains("'bad'"), "{e}");

        let mut b = small();
        let f = b.family("f");
        b.add_row("oob", f, &[(VarId(99), 1.0)], 0.0, 1.0);
        assert!(matches!(b.build(), Err(IrError::IndexOutOfRange { .. })));

        let mut b = small();
        let f = b.family("f");
        b.add_var("i", 0.2, 0.8, VarKind::Integer, f);
        assert!(matches!(b.build(), Err(IrError::EmptyIntegerDomain { .. })));

        let mut b = small();
        let f = b.family("f");
        b.add_var("has space", 0.0, 1.0, VarKind::Continuous, f);
        assert!(matches!(b.build(), Err(IrError::InvalidName { .. })));
    }

    #[test]
    fn statistics_per_family() {
        let mut b = small();
        let g = b.family("g");
        let x = VarId(0);
        let r = b.add_row(
            "bm",
            g,
            &[(x, 1.0), (VarId(2), 4.0)],
            f64::NEG_INFINITY,
            9.0,
        );
        b.mark_big_m(r, vec![(VarId(2), 4.0)]);
        let s = b.build().unwrap().statistics();
        assert_eq!(s.total.rows, 3);
        assert_eq!(s.total.binary, 1);
        assert_eq!(s.per_family[1].big_m_rows, 1);
        assert_eq!(s.per_family[1].nonzeros, 2);
        assert!(s.to_string().contains("total"));
    }
}

//! Free-MPS writer and reader for [`MilpModel`], with file-and-line errors.
//!
//! # Why our own reader and writer
//!
//! The MPS dialects in circulation disagree on details that change the model (integer columns
//! without bounds, negative upper bounds, RHS on the objective, signs of RANGES on equalities),
//! and existing crates neither document which convention they follow nor report *where* a file
//! is malformed. MPS is small enough that owning ~1k lines buys exact control: every convention
//! below is pinned (and matches HiGHS where HiGHS has one), every error names the file, the line
//! and what was expected, and the writer is the exact inverse of the reader (read → write → read
//! is the identity on the IR), which is what comparing against external solvers needs.
//!
//! # Reader conventions
//!
//! - **Lines.** A line whose first character is `*` is a comment, blank lines are skipped. A line
//!   starting in column 1 is a section header (`NAME`, `OBJSENSE`, `ROWS`, `COLUMNS`, `RHS`,
//!   `RANGES`, `BOUNDS`, `ENDATA`); data lines start with white space and are split on white
//!   space (free MPS: names contain no spaces). A field that starts with `$` or `*` begins a
//!   trailing comment (`C0 R1 -1.0 $ note`, as in HiGHS's test files) unless it is the line's
//!   first field, the row name a ROWS line declares, or an already declared row or column name:
//!   models whose names start with these characters read as before. Anything after `ENDATA` is
//!   ignored.
//! - **Sections.** `NAME` must come first (its rest of line, trimmed, is the model name, possibly
//!   empty); `OBJSENSE` (either `OBJSENSE MAX` on one line or `OBJSENSE` followed by a data line
//!   `MAX`/`MIN`/`MAXIMIZE`/`MINIMIZE`) may appear anywhere after it; `ROWS` then `COLUMNS` are
//!   required, then `RHS`, `RANGES`, `BOUNDS` in any order, each at most once; `ENDATA` is
//!   required. Sections we know but do not support (`QUADOBJ`, `SOS`, `INDICATORS`, ...) are errors.
//! - **ROWS.** Types `N`, `E`, `L`, `G`. The first `N` row is the objective; later `N` rows are
//!   dropped together with their COLUMNS/RHS/RANGES entries. Row names must be unique.
//! - **COLUMNS.** `column row value [row value]`; a column's entries must be contiguous; a
//!   repeated `(row, column)` entry is an error; zero values declare the column but store nothing.
//!   `'MARKER' 'INTORG'` / `'MARKER' 'INTEND'` delimit integer columns; the end of COLUMNS
//!   closes a block without `INTEND` (as HiGHS does).
//! - **Integer columns without bounds.** Following HiGHS's free-MPS reader (`src/io/HMpsFF.cpp`,
//!   ERGO-Code/HiGHS): a column created inside `INTORG`/`INTEND` is flagged binary
//!   (`col_binary.push_back(integral_cols && kintegerVarsInColumnsAreBinary);` with
//!   `kintegerVarsInColumnsAreBinary = true` in `HMpsFF.h`), *any* entry for it in BOUNDS clears
//!   the flag (`// Column is not binary by default` / `col_binary[colidx] = false;`, and the same
//!   for `MI`/`PL`/`FR`), and after parsing the columns still flagged get `[0, 1]` ("Assign bounds
//!   to columns that remain binary by default"). Here such a column becomes [`VarKind::Binary`]
//!   with bounds `[0, 1]`; a marker column with any explicit bound is [`VarKind::Integer`] with the
//!   default lower bound 0 and upper bound `+inf` overridden only by what BOUNDS says.
//! - **RHS.** The objective row's RHS gives the objective constant `-value` (HiGHS's convention).
//!   Default RHS is 0. The first field is the RHS vector name when a line has an odd number of
//!   fields; only one vector is supported.
//! - **RANGES.** With `R` the range: `E` row with `R > 0` → `[rhs, rhs + |R|]`, `R < 0` →
//!   `[rhs - |R|, rhs]`; `L` row → `[rhs - |R|, rhs]`; `G` row → `[rhs, rhs + |R|]`.
//! - **BOUNDS.** `UP LO FX FR MI PL BV LI UI` (`SC`/`SI` are rejected). `LI`/`UI` make the column
//!   integer, `BV` makes it binary `[0, 1]`. An `UP`/`UI` bound below zero on a column whose lower
//!   bound is still the default 0 sets the lower bound to `-inf` (the usual MPS convention of CPLEX
//!   and SCIP; HiGHS's reader has no such rule). Setting the same side of a column twice is an
//!   error. Numbers are Rust `f64` literals (`inf`/`infinity` allowed where a bound may be
//!   infinite, NaN never) or Fortran-style exponents (`1.0D3`); `1e30` stays `1e30`.
//! - Every variable and row goes into one family, `"mps"`.
//!
//! # Writer
//!
//! [`write_mps`] writes free MPS with the shortest round-trip representation of every `f64`,
//! explicit bounds for integer columns (so the binary default never applies), `BV` for binaries
//! with bounds `[0, 1]`, integer markers, RANGES for two-sided rows, the objective constant as
//! `-RHS` of the objective row and `OBJSENSE`/`MAX` for maximisation. Reading its output gives back
//! an identical model, except that families and big-M bookkeeping are not carried (everything is
//! family `"mps"`), a [`VarKind::Binary`] whose bounds are tighter than `[0, 1]` comes back as
//! [`VarKind::Integer`] with the same bounds, and a two-sided row whose bounds cannot be
//! represented exactly as `rhs ± |R|` in `f64` (rare; needs wildly different magnitudes) may move
//! by one ulp.
//!
//! ```
//! use rccs_ir::mps::{read_mps_str, write_mps};
//! let text = "NAME t\nROWS\n N obj\n L c\nCOLUMNS\n x obj 1 c 2\nRHS\n rhs c 4\nBOUNDS\n UP bnd x 3\nENDATA\n";
//! let model = read_mps_str(text, "t.mps").unwrap();
//! assert_eq!(model.rows()[0].upper, 4.0);
//! assert_eq!(read_mps_str(&write_mps(&model), "again").unwrap(), model);
//! ```

mod reader;
mod writer;

pub use writer::write_mps;

use crate::{IrError, MilpModel};
use reader::Reader;
use std::path::{Path, PathBuf};

/// Errors from reading or writing an MPS file.
#[derive(Debug, thiserror::Error)]
pub enum MpsError {
    /// The file could not be read or written.
    #[error("cannot access MPS file '{}': {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
    /// The text is not valid free MPS (or uses a feature we do not support).
    #[error("{origin}:{line}: {message}")]
    Syntax {
        /// File name (or other origin) of the text.
        origin: String,
        /// 1-based line number (one past the last line for "unexpected end of file").
        line: usize,
        /// What was wrong and what was expected.
        message: String,
    },
    /// The text parsed but the model it describes is invalid.
    #[error("invalid model: {0}")]
    Model(#[from] IrError),
}

impl MpsError {
    /// The line number of a [`MpsError::Syntax`] error.
    pub fn line(&self) -> Option<usize> {
        match self {
            MpsError::Syntax { line, .. } => Some(*line),
            _ => None,
        }
    }
}

/// Reads a free-MPS file (see the [module docs](self) for the conventions); a file over
/// [`crate::files::limits::MPS`] is refused before it is read.
pub fn read_mps_file(path: impl AsRef<Path>) -> Result<MilpModel, MpsError> {
    let path = path.as_ref();
    let text =
        crate::files::read_to_string_capped(path, crate::files::limits::MPS).map_err(|source| {
            MpsError::Io {
                path: path.to_path_buf(),
                source,
            }
        })?;
    read_mps_str(&text, &path.display().to_string())
}

/// Writes `model` to `path` as free MPS (see [`write_mps`]), atomically
/// ([`crate::files::write_atomic`]).
pub fn write_mps_file(model: &MilpModel, path: impl AsRef<Path>) -> Result<(), MpsError> {
    let path = path.as_ref();
    crate::files::write_atomic(path, write_mps(model).as_bytes()).map_err(|source| MpsError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// Parses free-MPS `text`; `origin` (usually the file name) is used in error messages.
pub fn read_mps_str(text: &str, origin: &str) -> Result<MilpModel, MpsError> {
    Reader::new(origin).run(text)
}

#[cfg(test)]
mod tests {
    use super::reader::fortran_number;
    use super::writer::{num, ranged_row};
    use super::*;
    use crate::{ModelBuilder, Sense, VarId, VarKind};

    const INF: f64 = f64::INFINITY;

    fn read(text: &str) -> Result<MilpModel, MpsError> {
        read_mps_str(text, "test.mps")
    }

    /// Asserts that `text` fails at `line` with a message containing `needle`.
    #[track_caller]
    fn fails_at(text: &str, line: usize, needle: &str) {
        match read(text) {
            Ok(_) => panic!("expected an error at line {line}, the text parsed"),
            Err(e) => {
                let msg = e.to_string();
                assert_eq!(e.line(), Some(line), "{msg}");
                assert!(msg.starts_with(&format!("test.mps:{line}: ")), "{msg}");
                assert!(msg.contains(needle), "'{msg}' does not mention '{needle}'");
            }
        }
    }

    /// A small valid model, lines numbered in comments.
    const BASE: &str = "\
NAME base
ROWS
 N obj
 L c1
 G c2
COLUMNS
 x obj 1 c1 1
 y c1 1 c2 1
RHS
 rhs c1 4 c2 1
BOUNDS
 UP bnd x 3
ENDATA
";

    #[test]
    fn reads_base() {
        let m = read(BASE).unwrap();
        assert_eq!(m.name(), "base");
        assert_eq!(m.families(), &["mps".to_string()]);
        assert_eq!(m.num_vars(), 2);
        assert_eq!(m.num_rows(), 2);
        assert_eq!((m.rows()[0].lower, m.rows()[0].upper), (-INF, 4.0));
        assert_eq!((m.rows()[1].lower, m.rows()[1].upper), (1.0, INF));
        assert_eq!((m.vars()[0].lower, m.vars()[0].upper), (0.0, 3.0));
        assert_eq!((m.vars()[1].lower, m.vars()[1].upper), (0.0, INF));
        assert_eq!(m.objective().coefficients, vec![1.0, 0.0]);
        assert_eq!(m.objective().sense, Sense::Minimize);
        assert_eq!(m.nnz(), 3);
    }

    #[test]
    fn malformed_inputs_name_the_line() {
        // Unknown section.
        fails_at(
            &BASE.replace("RHS\n", "RHSS\n"),
            9,
            "unknown section 'RHSS'",
        );
        // Unknown row in COLUMNS.
        fails_at(
            &BASE.replace(" y c1 1 c2 1", " y c1 1 c3 1"),
            8,
            "unknown row 'c3'",
        );
        // Bad number.
        fails_at(
            &BASE.replace("obj 1 c1 1", "obj 1 c1 1.2.3"),
            7,
            "bad number '1.2.3'",
        );
        fails_at(
            &BASE.replace("rhs c1 4", "rhs c1 four"),
            10,
            "bad number 'four'",
        );
        fails_at(
            &BASE.replace("obj 1 c1 1", "obj 1 c1 NaN"),
            7,
            "bad number 'NaN'",
        );
        fails_at(
            &BASE.replace("obj 1 c1 1", "obj 1 c1 inf"),
            7,
            "must be finite",
        );
        // Unknown bound type.
        fails_at(
            &BASE.replace(" UP bnd x 3", " XX bnd x 3"),
            12,
            "unknown bound type 'XX'",
        );
        fails_at(
            &BASE.replace(" UP bnd x 3", " SC bnd x 3"),
            12,
            "not supported",
        );
        // Duplicate row.
        fails_at(
            &BASE.replace(" G c2", " G c1"),
            5,
            "duplicate row name 'c1' (first declared on line 4)",
        );
        // Unknown row type.
        fails_at(&BASE.replace(" G c2", " Q c2"), 5, "unknown row type 'Q'");
        // Missing NAME.
        fails_at(
            &BASE.replace("NAME base\n", ""),
            1,
            "expected the NAME section first",
        );
        fails_at(
            &BASE.replace("NAME base\n", " x y\n"),
            1,
            "before the NAME section",
        );
        // Missing ROWS (COLUMNS before ROWS).
        let no_rows = "NAME t\nCOLUMNS\n x obj 1\nENDATA\n";
        fails_at(no_rows, 2, "before ROWS");
        fails_at("NAME t\nENDATA\n", 2, "missing ROWS");
        fails_at("NAME t\nROWS\n N obj\nENDATA\n", 4, "missing COLUMNS");
        // Missing ENDATA: one past the last line.
        fails_at(&BASE.replace("ENDATA\n", ""), 13, "expected ENDATA");
        // Wrong number of fields.
        fails_at(
            &BASE.replace(" y c1 1 c2 1", " y c1 1 c2"),
            8,
            "found 4 fields",
        );
        fails_at(
            &BASE.replace(" G c2", " G c2 extra"),
            5,
            "expected 'type name'",
        );
        // Markers.
        fails_at(
            &BASE.replace(" y c1 1 c2 1", " M 'MARKER' 'INTEND'\n y c1 1 c2 1"),
            8,
            "'INTEND' without",
        );
        fails_at(
            &BASE.replace(" y c1 1 c2 1", " M 'MARKER' 'INTXXX'"),
            8,
            "unknown marker 'INTXXX'",
        );
        // Unknown column in BOUNDS.
        fails_at(
            &BASE.replace(" UP bnd x 3", " UP bnd z 3"),
            12,
            "unknown column 'z'",
        );
        // Duplicates in COLUMNS, RHS, RANGES, BOUNDS.
        fails_at(
            &BASE.replace(" y c1 1 c2 1", " y c1 1 c1 2"),
            8,
            "duplicate entry for row 'c1'",
        );
        fails_at(
            &BASE.replace(" y c1 1 c2 1", " y c1 1 c2 1\n x c2 1"),
            9,
            "its entries started on line 7",
        );
        fails_at(
            &BASE.replace("rhs c1 4 c2 1", "rhs c1 4 c1 1"),
            10,
            "duplicate RHS for row 'c1' (first on line 10)",
        );
        fails_at(
            &BASE.replace(" UP bnd x 3", " UP bnd x 3\n FR bnd x"),
            13,
            "upper bound of column 'x' is set twice (first on line 12)",
        );
        fails_at(
            &BASE.replace("BOUNDS\n", "RANGES\n r c1 1\n r c1 2\nBOUNDS\n"),
            13,
            "duplicate RANGES entry for row 'c1'",
        );
        // Inverted bounds: reported at the last bound line of the column.
        fails_at(
            &BASE.replace(" UP bnd x 3", " UP bnd x 3\n LO bnd x 5"),
            13,
            "invalid bounds [5, 3]",
        );
        fails_at(
            &BASE.replace(" UP bnd x 3", " LI bnd x 0.2\n UI bnd x 0.8"),
            13,
            "no integer value",
        );
        // Sections out of order / duplicated / unsupported.
        fails_at(
            &BASE.replace("BOUNDS\n UP bnd x 3\n", "RHS\n"),
            11,
            "duplicate RHS section",
        );
        fails_at(
            &BASE.replace("BOUNDS\n", "QUADOBJ\n"),
            11,
            "section QUADOBJ is not supported",
        );
        fails_at(
            &BASE.replace("ROWS\n", "ROWS extra\n"),
            2,
            "unexpected text 'extra'",
        );
        // Objective sense.
        fails_at(
            &BASE.replace("ROWS\n", "OBJSENSE\n    UP\nROWS\n"),
            3,
            "unknown objective sense 'UP'",
        );
        fails_at(
            &BASE.replace("ROWS\n", "OBJSENSE\nROWS\n"),
            3,
            "OBJSENSE section has no sense",
        );
        // RANGES on the objective, second RHS vector.
        fails_at(
            &BASE.replace("BOUNDS\n", "RANGES\n r obj 1\nBOUNDS\n"),
            12,
            "objective row",
        );
        fails_at(
            &BASE.replace("rhs c1 4 c2 1", "rhs c1 4\n other c2 1"),
            11,
            "only one is supported",
        );
        // Infinite RHS on an equality.
        fails_at(
            &BASE
                .replace(" G c2", " E c2")
                .replace("rhs c1 4 c2 1", "rhs c1 4 c2 inf"),
            10,
            "finite",
        );
    }

    fn one_col(bounds: &str, int: bool) -> (f64, f64, VarKind) {
        let cols = if int {
            " m 'MARKER' 'INTORG'\n x c 1\n m 'MARKER' 'INTEND'\n"
        } else {
            " x c 1\n"
        };
        let text = format!("NAME t\nROWS\n N obj\n L c\nCOLUMNS\n{cols}BOUNDS\n{bounds}ENDATA\n");
        let m = read(&text).unwrap_or_else(|e| panic!("{e}"));
        let v = &m.vars()[0];
        (v.lower, v.upper, v.kind)
    }

    #[test]
    fn every_bound_type() {
        use VarKind::*;
        assert_eq!(one_col("", false), (0.0, INF, Continuous));
        assert_eq!(one_col(" UP b x 4\n", false), (0.0, 4.0, Continuous));
        assert_eq!(one_col(" LO b x -2.5\n", false), (-2.5, INF, Continuous));
        assert_eq!(
            one_col(" LO b x -2\n UP b x 7\n", false),
            (-2.0, 7.0, Continuous)
        );
        assert_eq!(one_col(" FX b x 1.5\n", false), (1.5, 1.5, Continuous));
        assert_eq!(one_col(" FR b x\n", false), (-INF, INF, Continuous));
        assert_eq!(one_col(" MI b x\n", false), (-INF, INF, Continuous));
        assert_eq!(
            one_col(" MI b x\n UP b x 3\n", false),
            (-INF, 3.0, Continuous)
        );
        assert_eq!(one_col(" PL b x\n", false), (0.0, INF, Continuous));
        assert_eq!(one_col(" BV b x\n", false), (0.0, 1.0, Binary));
        assert_eq!(one_col(" BV x\n", false), (0.0, 1.0, Binary));
        assert_eq!(one_col(" BV b x 1\n", false), (0.0, 1.0, Binary));
        assert_eq!(one_col(" LI b x -3\n", false), (-3.0, INF, Integer));
        assert_eq!(one_col(" UI b x 9\n", false), (0.0, 9.0, Integer));
        assert_eq!(one_col(" UP x 4\n", false), (0.0, 4.0, Continuous)); // no set name
                                                                         // Negative upper bound with the default lower bound: lower becomes -inf ...
        assert_eq!(one_col(" UP b x -4\n", false), (-INF, -4.0, Continuous));
        assert_eq!(one_col(" UI b x -4\n", false), (-INF, -4.0, Integer));
        // ... but not when the lower bound was given explicitly.
        assert_eq!(
            one_col(" LO b x -9\n UP b x -4\n", false),
            (-9.0, -4.0, Continuous)
        );
        assert_eq!(
            one_col(" UP b x -4\n LO b x -9\n", false),
            (-9.0, -4.0, Continuous)
        );
        assert_eq!(one_col(" UP b x inf\n", false), (0.0, INF, Continuous));
        assert_eq!(
            one_col(" LO b x -Infinity\n", false),
            (-INF, INF, Continuous)
        );
    }

    #[test]
    fn integer_marker_columns_follow_highs() {
        use VarKind::*;
        // No bound at all: binary [0, 1].
        assert_eq!(one_col("", true), (0.0, 1.0, Binary));
        // Any explicit bound clears the binary default; the other side keeps its default.
        assert_eq!(one_col(" UP b x 5\n", true), (0.0, 5.0, Integer));
        assert_eq!(one_col(" UP b x 1\n", true), (0.0, 1.0, Integer));
        assert_eq!(one_col(" LO b x -100\n", true), (-100.0, INF, Integer));
        assert_eq!(one_col(" PL b x\n", true), (0.0, INF, Integer));
        assert_eq!(one_col(" MI b x\n", true), (-INF, INF, Integer));
        assert_eq!(one_col(" FR b x\n", true), (-INF, INF, Integer));
        assert_eq!(one_col(" FX b x 3\n", true), (3.0, 3.0, Integer));
        assert_eq!(one_col(" BV b x\n", true), (0.0, 1.0, Binary));
    }

    fn one_row(kind: &str, rhs: &str, range: &str) -> (f64, f64) {
        let text = format!(
            "NAME t\nROWS\n N obj\n {kind} c\nCOLUMNS\n x c 1\nRHS\n rhs c {rhs}\nRANGES\n rng c {range}\nENDATA\n"
        );
        let m = read(&text).unwrap_or_else(|e| panic!("{e}"));
        (m.rows()[0].lower, m.rows()[0].upper)
    }

    #[test]
    fn ranges_signs() {
        assert_eq!(one_row("E", "2", "3"), (2.0, 5.0));
        assert_eq!(one_row("E", "2", "-3"), (-1.0, 2.0));
        assert_eq!(one_row("E", "2", "0"), (2.0, 2.0));
        assert_eq!(one_row("L", "2", "3"), (-1.0, 2.0));
        assert_eq!(one_row("L", "2", "-3"), (-1.0, 2.0));
        assert_eq!(one_row("G", "2", "3"), (2.0, 5.0));
        assert_eq!(one_row("G", "2", "-3"), (2.0, 5.0));
        // RANGES before RHS is fine too.
        let text = "NAME t\nROWS\n N obj\n L c\nCOLUMNS\n x c 1\nRANGES\n rng c 3\nRHS\n rhs c 2\nENDATA\n";
        assert_eq!(read(text).unwrap().rows()[0].lower, -1.0);
        // Without RHS the range is around 0.
        let text = "NAME t\nROWS\n N obj\n G c\nCOLUMNS\n x c 1\nRANGES\n c 3\nENDATA\n";
        assert_eq!(read(text).unwrap().rows()[0].upper, 3.0);
    }

    #[test]
    fn objective_constant_and_sense() {
        let text = BASE.replace("rhs c1 4 c2 1", "rhs c1 4 c2 1\n rhs obj 2.5");
        let m = read(&text).unwrap();
        assert_eq!(m.objective().constant, -2.5);
        assert_eq!(m.objective_value(&[1.0, 0.0]), -1.5);
        assert_eq!(m.objective().sense, Sense::Minimize);
        for header in [
            "OBJSENSE MAX\n",
            "OBJSENSE\n    MAX\n",
            "OBJSENSE\n  MAXIMIZE\n",
        ] {
            let m = read(&BASE.replace("ROWS\n", &format!("{header}ROWS\n"))).unwrap();
            assert_eq!(m.objective().sense, Sense::Maximize, "{header}");
        }
        let m = read(&BASE.replace("ROWS\n", "OBJSENSE MIN\nROWS\n")).unwrap();
        assert_eq!(m.objective().sense, Sense::Minimize);
        // OBJSENSE after ROWS is accepted too.
        let m = read(&BASE.replace("COLUMNS\n", "OBJSENSE\n MAX\nCOLUMNS\n")).unwrap();
        assert_eq!(m.objective().sense, Sense::Maximize);
    }

    #[test]
    fn later_n_rows_are_dropped_and_no_objective_is_fine() {
        let text = BASE
            .replace(" G c2\n", " G c2\n N free\n")
            .replace(" y c1 1 c2 1", " y c1 1 c2 1\n y free 7")
            .replace("rhs c1 4 c2 1", "rhs c1 4 c2 1\n rhs free 3");
        let m = read(&text).unwrap();
        assert_eq!(m.num_rows(), 2);
        assert_eq!(m.nnz(), 3);
        let text = "NAME t\nROWS\n E c\nCOLUMNS\n x c 1\nENDATA\n";
        let m = read(text).unwrap();
        assert_eq!(m.objective().coefficients, vec![0.0]);
        assert_eq!(m.name(), "t");
    }

    #[test]
    fn names_tabs_comments_and_zeros() {
        let text = "* comment\nNAME   my model  \nROWS\n\tN obj\n E c\n* another\nCOLUMNS\n    x\tobj\t0\n    y c 0\n    z c 2\nENDATA\n";
        let m = read(text).unwrap();
        assert_eq!(m.name(), "my model");
        assert_eq!(m.num_vars(), 3);
        assert_eq!(m.nnz(), 1);
        let m = read("NAME\nROWS\nCOLUMNS\nENDATA\ntrailing junk\n").unwrap();
        assert_eq!(m.name(), "");
        assert_eq!(m.num_vars(), 0);
        let m = read("\u{feff}NAME bom\nROWS\nCOLUMNS\nENDATA\n").unwrap();
        assert_eq!(m.name(), "bom");
    }

    #[test]
    fn trailing_comments_and_fortran_exponents() {
        // HiGHS's check/instances/comment.mps and dD2e.mps.
        let text = "NAME c\nROWS\n N  COST $Comment\n G  R0\n G  R1 *Comment\nCOLUMNS\n    C0 R0 1.0 COST -1.0 $Comment\n    C0 R1 -1.0 $Comment\n    C1 R0 1.0 COST -2.0 *Comment\nRHS\n    DEMANDS R0 1.0 R1 -2.0 $Comment\nBOUNDS\n UP SERVINGS C0 1.0D3 $Comment\n UP SERVINGS C1 2.5d-1\nENDATA\n";
        let m = read(text).unwrap();
        assert_eq!(m.num_rows(), 2);
        assert_eq!(m.nnz(), 3);
        assert_eq!(m.objective().coefficients, vec![-1.0, -2.0]);
        assert_eq!(m.vars()[0].upper, 1000.0);
        assert_eq!(m.vars()[1].upper, 0.25);
        assert_eq!(m.rows()[1].lower, -2.0);
        // Declared names starting with '$' or '*' are names, not comments.
        let text = "NAME\nROWS\n N $obj\n L *r $c\nCOLUMNS\n $x $obj 1 *r 2 * c\n *y *r 1\nRHS\n $rhs *r 4\nBOUNDS\n UP BND $x 3 $c\nENDATA\n";
        let m = read(text).unwrap();
        assert_eq!(m.rows()[0].name, "*r");
        assert_eq!(m.rows()[0].upper, 4.0);
        assert_eq!(m.nnz(), 2);
        assert_eq!(m.objective().coefficients, vec![1.0, 0.0]);
        assert_eq!(m.vars()[0].name, "$x");
        assert_eq!(m.vars()[0].upper, 3.0);
        assert_eq!(read(&write_mps(&m)).unwrap(), m);
        for bad in ["1.0D", "D3", "1.0Dx", ".D3", "1.0D3.5"] {
            assert!(fortran_number(bad).is_none(), "{bad}");
        }
        assert_eq!(fortran_number("-.5D+2"), Some(-50.0));
    }

    #[test]
    fn an_unclosed_integer_block_ends_with_columns() {
        // As in HiGHS (its check/instances/infeasible-mip1.mps has no INTEND).
        let m = read(&BASE.replace(" y c1 1 c2 1", " M 'MARKER' 'INTORG'\n y c1 1 c2 1")).unwrap();
        assert_eq!(m.vars()[1].kind, VarKind::Binary);
        assert_eq!(m.vars()[0].kind, VarKind::Continuous);
    }

    fn rich_model() -> MilpModel {
        let mut b = ModelBuilder::new("rich model");
        let f = b.family("a");
        let g = b.family("b");
        let x = b.add_var("x", -INF, INF, VarKind::Continuous, f);
        let y = b.add_var("y", 0.1, 1.0 / 3.0, VarKind::Continuous, f);
        let z = b.add_var("z", 0.0, 1.0, VarKind::Binary, g);
        let w = b.add_var("w", -7.0, INF, VarKind::Integer, g);
        let v = b.add_var("v", 0.0, INF, VarKind::Integer, g);
        let u = b.add_var("u", 0.0, 1.0, VarKind::Integer, g);
        let _e = b.add_var("empty", -INF, -1e-300, VarKind::Continuous, g);
        let k = b.add_var("k", 2.0, 2.0, VarKind::Integer, g);
        let n = b.add_var("neg", -5.0, -2.0, VarKind::Continuous, g);
        b.add_row("obj", f, &[(x, 1.0), (y, 0.1)], 0.1, 1.0); // name clash with the writer's default
        b.add_row("eq", f, &[(z, 2.0), (w, -3.5)], 4.25, 4.25);
        b.add_row("le", g, &[(v, 1e-12), (u, 6.02e23)], -INF, -3.0);
        b.add_row("ge", g, &[(k, 1.0), (n, 1.0)], -1e-3, INF);
        b.add_row("free", g, &[(x, 1.0)], -INF, INF);
        b.add_row("rng", g, &[(w, 1.0), (v, 1.0)], -1e-3, 1e5);
        b.add_row("rng2", g, &[(y, 1.0)], 1.0 / 3.0, 0.7);
        b.add_row("zero", g, &[], 0.0, 0.0);
        b.set_objective(
            Sense::Maximize,
            &[(x, 1.5), (z, -2.0), (k, 1.0 / 7.0)],
            12.75,
        );
        b.build().unwrap()
    }

    #[test]
    fn write_then_read_is_identity() {
        let m = rich_model();
        let text = write_mps(&m);
        let back = read_mps_str(&text, "written").unwrap_or_else(|e| panic!("{e}\n{text}"));
        assert_eq!(back.vars(), rebased(&m).vars(), "{text}");
        assert_eq!(back.rows(), rebased(&m).rows(), "{text}");
        assert_eq!(back, rebased(&m), "{text}");
        assert!(text.contains("OBJSENSE\n    MAX\n"), "{text}");
        assert!(text.contains(" N  obj_1\n"), "{text}");
        // And once more: write(read(write(m))) == write(m).
        assert_eq!(write_mps(&back), text);
    }

    /// `m` with every variable and row moved to the single family "mps" (what the reader does).
    fn rebased(m: &MilpModel) -> MilpModel {
        let mut b = ModelBuilder::new(m.name());
        let f = b.family("mps");
        for v in m.vars() {
            b.add_var(v.name.clone(), v.lower, v.upper, v.kind, f);
        }
        for (i, r) in m.rows().iter().enumerate() {
            let coefs: Vec<_> = m.csr().row(i).map(|(j, a)| (VarId(j), a)).collect();
            b.add_row(r.name.clone(), f, &coefs, r.lower, r.upper);
        }
        let o = m.objective();
        let terms: Vec<_> = o
            .coefficients
            .iter()
            .enumerate()
            .map(|(j, &c)| (VarId(j), c))
            .collect();
        b.set_objective(o.sense, &terms, o.constant);
        b.build().unwrap()
    }

    #[test]
    fn ranged_rows_are_exact() {
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut inexact = 0;
        for _ in 0..10_000 {
            let a = (next() - 0.5) * 10f64.powi((next() * 8.0) as i32 - 3);
            let w = next() * 10f64.powi((next() * 8.0) as i32 - 3);
            let (l, u) = (a, a + w);
            if l >= u {
                continue;
            }
            let (kind, rhs, r) = ranged_row(l, u);
            let (l2, u2) = match kind {
                'L' => (rhs - r.abs(), rhs),
                _ => (rhs, rhs + r.abs()),
            };
            if (l2, u2) != (l, u) {
                inexact += 1;
            }
        }
        assert_eq!(inexact, 0);
    }

    #[test]
    fn numbers_are_shortest_round_trip() {
        for v in [
            1.0,
            -3.0,
            0.1,
            1.0 / 3.0,
            1e-300,
            6.02e23,
            1e16,
            -0.0,
            123456789.125,
        ] {
            let s = num(v).to_string();
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), v.to_bits(), "{s}");
        }
        assert_eq!(num(1.0).to_string(), "1");
        assert_eq!(num(2.5).to_string(), "2.5");
        assert_eq!(num(-0.0).to_string(), "-0");
        assert_eq!(num(f64::INFINITY).to_string(), "inf");
        assert_eq!(
            num(-2.2250738585072014e-308).to_string(),
            "-2.2250738585072014e-308"
        );
    }

    #[test]
    fn io_errors_name_the_path() {
        let e = read_mps_file("/nonexistent/dir/x.mps").unwrap_err();
        assert!(matches!(e, MpsError::Io { .. }));
        assert!(e.to_string().contains("/nonexistent/dir/x.mps"), "{e}");
        assert_eq!(e.line(), None);
    }
}

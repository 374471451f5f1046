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
//! use rccs_model::ir::mps::{read_mps_str, write_mps};
//! let text = "NAME t\nROWS\n N obj\n L c\nCOLUMNS\n x obj 1 c 2\nRHS\n rhs c 4\nBOUNDS\n UP bnd x 3\nENDATA\n";
//! let model = read_mps_str(text, "t.mps").unwrap();
//! assert_eq!(model.rows()[0].upper, 4.0);
//! assert_eq!(read_mps_str(&write_mps(&model), "again").unwrap(), model);
//! ```

use super::{IrError, MilpModel, ModelBuilder, Sense, VarId, VarKind};
use std::collections::HashMap;
use std::fmt::Write as _;
use std::hash::{BuildHasherDefault, Hasher};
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

/// Reads a free-MPS file (see the [module docs](self) for the conventions).
pub fn read_mps_file(path: impl AsRef<Path>) -> Result<MilpModel, MpsError> {
    let path = path.as_ref();
    let text = std::fs::read_to_string(path).map_err(|source| MpsError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    read_mps_str(&text, &path.display().to_string())
}

/// Writes `model` to `path` as free MPS (see [`write_mps`]).
pub fn write_mps_file(model: &MilpModel, path: impl AsRef<Path>) -> Result<(), MpsError> {
    let path = path.as_ref();
    std::fs::write(path, write_mps(model)).map_err(|source| MpsError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// Parses free-MPS `text`; `origin` (usually the file name) is used in error messages.
pub fn read_mps_str(text: &str, origin: &str) -> Result<MilpModel, MpsError> {
    Reader::new(origin).run(text)
}

// ---------------------------------------------------------------------------------------------
// Reader
// ---------------------------------------------------------------------------------------------

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Section {
    Start,
    Name,
    ObjSense,
    Rows,
    Columns,
    Rhs,
    Ranges,
    Bounds,
}

impl Section {
    fn label(self) -> &'static str {
        match self {
            Section::Start => "the start of the file",
            Section::Name => "NAME",
            Section::ObjSense => "OBJSENSE",
            Section::Rows => "ROWS",
            Section::Columns => "COLUMNS",
            Section::Rhs => "RHS",
            Section::Ranges => "RANGES",
            Section::Bounds => "BOUNDS",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum RowType {
    E,
    L,
    G,
}

/// What a row name refers to.
#[derive(Debug, Clone, Copy)]
enum RowRef {
    Objective,
    /// A later `N` row: ignored.
    Dropped,
    Row(usize),
}

struct RowInfo<'a> {
    name: &'a str,
    kind: RowType,
    rhs: Option<(f64, usize)>,
    range: Option<(f64, usize)>,
}

struct ColInfo<'a> {
    name: &'a str,
    lower: f64,
    upper: f64,
    kind: VarKind,
    /// Created inside INTORG/INTEND and not (yet) given any bound: becomes binary.
    binary_default: bool,
    /// Line where the lower / upper bound was set in BOUNDS.
    lower_line: Option<usize>,
    upper_line: Option<usize>,
    first_line: usize,
}

const KNOWN_SECTIONS: &str = "NAME, OBJSENSE, ROWS, COLUMNS, RHS, RANGES, BOUNDS or ENDATA";
const UNSUPPORTED_SECTIONS: &[&str] = &[
    "OBJNAME",
    "QUADOBJ",
    "QMATRIX",
    "QSECTION",
    "QCMATRIX",
    "CSECTION",
    "SOS",
    "SETS",
    "INDICATORS",
    "GENCONS",
    "PWLOBJ",
    "PWLNAM",
    "PWLCON",
    "DELAYEDROWS",
    "LAZYCONS",
    "USERCUTS",
    "MODELCUTS",
    "BRANCH",
];

/// FNV-1a: names are short, and SipHash's DoS resistance buys nothing for a local file.
#[derive(Default)]
struct Fnv(u64);

impl Hasher for Fnv {
    fn finish(&self) -> u64 {
        self.0
    }

    fn write(&mut self, bytes: &[u8]) {
        let mut h = if self.0 == 0 {
            0xcbf2_9ce4_8422_2325
        } else {
            self.0
        };
        for &b in bytes {
            h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
        }
        self.0 = h;
    }
}

type NameMap<'a, V> = HashMap<&'a str, V, BuildHasherDefault<Fnv>>;

struct Reader<'a> {
    origin: &'a str,
    line: usize,
    section: Section,
    seen_name: bool,
    seen_objsense: bool,
    seen_rows: bool,
    seen_columns: bool,
    seen_rhs: bool,
    seen_ranges: bool,
    seen_bounds: bool,
    name: String,
    sense: Sense,
    /// Line of the objective-sense data line seen in the current OBJSENSE section.
    objsense_data: bool,
    row_index: NameMap<'a, (RowRef, usize)>,
    has_objective: bool,
    rows: Vec<RowInfo<'a>>,
    col_index: NameMap<'a, usize>,
    cols: Vec<ColInfo<'a>>,
    /// Matrix triplets `(row, column, value)`.
    triplets: Vec<(usize, usize, f64)>,
    /// Per row: the last column that has an entry in it (duplicate detection).
    last_col_in_row: Vec<usize>,
    objective: Vec<f64>,
    /// Per column: line of its objective entry (duplicate detection).
    obj_line: Vec<Option<usize>>,
    constant: Option<usize>,
    constant_value: f64,
    /// Open integer block: line of its `'INTORG'` marker.
    int_block: Option<usize>,
    rhs_set: Option<&'a str>,
    ranges_set: Option<&'a str>,
    bounds_set: Option<&'a str>,
}

impl<'a> Reader<'a> {
    fn new(origin: &'a str) -> Self {
        Reader {
            origin,
            line: 0,
            section: Section::Start,
            seen_name: false,
            seen_objsense: false,
            seen_rows: false,
            seen_columns: false,
            seen_rhs: false,
            seen_ranges: false,
            seen_bounds: false,
            name: String::new(),
            sense: Sense::Minimize,
            objsense_data: false,
            row_index: NameMap::default(),
            has_objective: false,
            rows: Vec::new(),
            col_index: NameMap::default(),
            cols: Vec::new(),
            triplets: Vec::new(),
            last_col_in_row: Vec::new(),
            objective: Vec::new(),
            obj_line: Vec::new(),
            constant: None,
            constant_value: 0.0,
            int_block: None,
            rhs_set: None,
            ranges_set: None,
            bounds_set: None,
        }
    }

    fn err<T>(&self, message: impl Into<String>) -> Result<T, MpsError> {
        self.err_at(self.line, message)
    }

    fn err_at<T>(&self, line: usize, message: impl Into<String>) -> Result<T, MpsError> {
        Err(MpsError::Syntax {
            origin: self.origin.to_string(),
            line,
            message: message.into(),
        })
    }

    fn run(mut self, text: &'a str) -> Result<MilpModel, MpsError> {
        // A UTF-8 byte-order mark is not part of the first line.
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let mut ended = false;
        let mut last_line = 0;
        for (i, raw) in text.lines().enumerate() {
            self.line = i + 1;
            last_line = i + 1;
            if raw.starts_with('*') || raw.trim().is_empty() {
                continue;
            }
            let starts_with_space = raw.starts_with(|c: char| c.is_whitespace());
            if !starts_with_space {
                if self.header(raw)? {
                    ended = true;
                    break;
                }
            } else {
                // Data lines have at most 5 fields: split into a stack buffer, falling back to a
                // vector only for (malformed) longer lines, so error messages see every field.
                let mut buf = [""; 8];
                let mut n = 0;
                for t in raw.split_whitespace() {
                    if n == buf.len() {
                        n += 1;
                        break;
                    }
                    buf[n] = t;
                    n += 1;
                }
                if n <= buf.len() {
                    let n = self.comment_start(&buf[..n]);
                    self.data(&buf[..n])?;
                } else {
                    let fields: Vec<&'a str> = raw.split_whitespace().collect();
                    let n = self.comment_start(&fields);
                    self.data(&fields[..n])?;
                }
            }
        }
        if !ended {
            return self.err_at(
                last_line + 1,
                format!(
                    "unexpected end of file in {}: expected ENDATA",
                    self.section.label()
                ),
            );
        }
        self.finish()
    }

    /// The number of fields of a data line before its trailing comment, if any: the first field
    /// that starts with `$` or `*` and is neither the line's first field (nor, in ROWS, the name
    /// being declared) nor a declared row or column name. Declared names always win, so a model
    /// whose names start with these characters reads as before.
    fn comment_start(&self, f: &[&str]) -> usize {
        let first = if self.section == Section::Rows { 2 } else { 1 };
        (first..f.len())
            .find(|&k| {
                let t = f[k];
                (t.starts_with('$') || t.starts_with('*'))
                    && !self.row_index.contains_key(t)
                    && !self.col_index.contains_key(t)
            })
            .unwrap_or(f.len())
    }

    /// Handles a section header; returns `true` at ENDATA.
    fn header(&mut self, raw: &'a str) -> Result<bool, MpsError> {
        let mut words = raw.split_whitespace();
        let keyword = words.next().unwrap_or("");
        let rest: Vec<&str> = words.collect();
        if keyword != "NAME" && !self.seen_name {
            return self.err(format!(
                "expected the NAME section first, found '{keyword}'"
            ));
        }
        // Leaving COLUMNS ends an integer block that 'INTEND' did not close (as in HiGHS).
        if self.section == Section::Columns {
            self.int_block = None;
        }
        if self.section == Section::ObjSense && !self.objsense_data && keyword != "ENDATA" {
            // `OBJSENSE` alone followed directly by another section: allowed only if the sense
            // was given on the OBJSENSE line itself.
            return self.err(format!(
                "OBJSENSE section has no sense: expected a line 'MAX' or 'MIN' before {keyword}"
            ));
        }
        let no_args = |this: &Self| -> Result<(), MpsError> {
            if rest.is_empty() {
                Ok(())
            } else {
                this.err(format!(
                    "unexpected text '{}' after section name {keyword}",
                    rest.join(" ")
                ))
            }
        };
        match keyword {
            "NAME" => {
                if self.seen_name {
                    return self.err("duplicate NAME section");
                }
                self.seen_name = true;
                self.name = raw.get(4..).unwrap_or("").trim().to_string();
                self.section = Section::Name;
            }
            "OBJSENSE" => {
                if self.seen_objsense {
                    return self.err("duplicate OBJSENSE section");
                }
                self.seen_objsense = true;
                match rest.as_slice() {
                    [] => self.objsense_data = false,
                    [word] => {
                        self.sense = self.parse_sense(word)?;
                        self.objsense_data = true;
                    }
                    _ => {
                        return self.err(format!(
                            "expected 'OBJSENSE', 'OBJSENSE MAX' or 'OBJSENSE MIN', found \
                             'OBJSENSE {}'",
                            rest.join(" ")
                        ))
                    }
                }
                self.section = Section::ObjSense;
            }
            "ROWS" => {
                no_args(self)?;
                if self.seen_rows {
                    return self.err("duplicate ROWS section");
                }
                self.seen_rows = true;
                self.section = Section::Rows;
            }
            "COLUMNS" => {
                no_args(self)?;
                if !self.seen_rows {
                    return self.err("COLUMNS section before ROWS: expected ROWS first");
                }
                if self.seen_columns {
                    return self.err("duplicate COLUMNS section");
                }
                self.seen_columns = true;
                self.last_col_in_row = vec![usize::MAX; self.rows.len()];
                self.section = Section::Columns;
            }
            "RHS" | "RANGES" | "BOUNDS" => {
                no_args(self)?;
                if !self.seen_columns {
                    return self.err(format!(
                        "{keyword} section before COLUMNS: expected ROWS and COLUMNS first"
                    ));
                }
                let (seen, section) = match keyword {
                    "RHS" => (&mut self.seen_rhs, Section::Rhs),
                    "RANGES" => (&mut self.seen_ranges, Section::Ranges),
                    _ => (&mut self.seen_bounds, Section::Bounds),
                };
                if *seen {
                    return self.err(format!("duplicate {keyword} section"));
                }
                *seen = true;
                self.section = section;
            }
            "ENDATA" => {
                if !self.seen_rows {
                    return self.err("missing ROWS section before ENDATA");
                }
                if !self.seen_columns {
                    return self.err("missing COLUMNS section before ENDATA");
                }
                return Ok(true);
            }
            other if UNSUPPORTED_SECTIONS.contains(&other) => {
                return self.err(format!("section {other} is not supported"));
            }
            other => {
                return self.err(format!(
                    "unknown section '{other}' (expected {KNOWN_SECTIONS}; data lines must \
                     start with white space)"
                ));
            }
        }
        Ok(false)
    }

    fn parse_sense(&self, word: &str) -> Result<Sense, MpsError> {
        match word {
            "MAX" | "MAXIMIZE" | "MAXIMISE" => Ok(Sense::Maximize),
            "MIN" | "MINIMIZE" | "MINIMISE" => Ok(Sense::Minimize),
            _ => self.err(format!(
                "unknown objective sense '{word}' (expected MAX or MIN)"
            )),
        }
    }

    fn data(&mut self, f: &[&'a str]) -> Result<(), MpsError> {
        match self.section {
            Section::Start => self.err("data line before the NAME section"),
            Section::Name => self.err(format!(
                "unexpected data line '{}' in NAME section (expected OBJSENSE or ROWS)",
                f.join(" ")
            )),
            Section::ObjSense => {
                if self.objsense_data {
                    return self.err("OBJSENSE already given: expected only one MAX or MIN");
                }
                match f {
                    [word] => {
                        self.sense = self.parse_sense(word)?;
                        self.objsense_data = true;
                        Ok(())
                    }
                    _ => self.err(format!(
                        "expected MAX or MIN in OBJSENSE, found '{}'",
                        f.join(" ")
                    )),
                }
            }
            Section::Rows => self.row_line(f),
            Section::Columns => self.column_line(f),
            Section::Rhs => self.rhs_line(f, false),
            Section::Ranges => self.rhs_line(f, true),
            Section::Bounds => self.bound_line(f),
        }
    }

    fn row_line(&mut self, f: &[&'a str]) -> Result<(), MpsError> {
        let &[kind, name] = f else {
            return self.err(format!(
                "expected 'type name' in ROWS, found {} fields '{}'",
                f.len(),
                f.join(" ")
            ));
        };
        let kind = match kind {
            "N" => None,
            "E" => Some(RowType::E),
            "L" => Some(RowType::L),
            "G" => Some(RowType::G),
            other => {
                return self.err(format!(
                    "unknown row type '{other}' for row '{name}' (expected N, E, L or G)"
                ))
            }
        };
        if let Some(&(_, first)) = self.row_index.get(name) {
            return self.err(format!(
                "duplicate row name '{name}' (first declared on line {first})"
            ));
        }
        let r = match kind {
            None if !self.has_objective => {
                self.has_objective = true;
                RowRef::Objective
            }
            None => RowRef::Dropped,
            Some(kind) => {
                self.rows.push(RowInfo {
                    name,
                    kind,
                    rhs: None,
                    range: None,
                });
                RowRef::Row(self.rows.len() - 1)
            }
        };
        self.row_index.insert(name, (r, self.line));
        Ok(())
    }

    /// Parses a number; `what` (built only on error) says what the number is.
    fn number(&self, token: &str, what: &dyn Fn() -> String) -> Result<f64, MpsError> {
        match token.parse::<f64>().ok().or_else(|| fortran_number(token)) {
            Some(v) if !v.is_nan() => Ok(v),
            _ => self.err(format!(
                "bad number '{token}' for {}: expected a number",
                what()
            )),
        }
    }

    /// Like [`Reader::number`], and the number must be finite.
    fn finite(&self, token: &str, what: &dyn Fn() -> String) -> Result<f64, MpsError> {
        let v = self.number(token, what)?;
        if v.is_finite() {
            Ok(v)
        } else {
            self.err(format!("{} must be finite, found '{token}'", what()))
        }
    }

    fn lookup_row(&self, name: &str, section: &str) -> Result<RowRef, MpsError> {
        match self.row_index.get(name) {
            Some(&(r, _)) => Ok(r),
            None => self.err(format!(
                "unknown row '{name}' in {section} (rows must be declared in ROWS)"
            )),
        }
    }

    fn column_line(&mut self, f: &[&'a str]) -> Result<(), MpsError> {
        if f.get(1) == Some(&"'MARKER'") {
            let [_, _, marker] = f else {
                return self.err(format!(
                    "expected 'name 'MARKER' 'INTORG'|'INTEND'', found '{}'",
                    f.join(" ")
                ));
            };
            return match (*marker, self.int_block) {
                ("'INTORG'", None) => {
                    self.int_block = Some(self.line);
                    Ok(())
                }
                ("'INTORG'", Some(open)) => self.err(format!(
                    "'INTORG' inside the integer block already opened on line {open}: expected \
                     'INTEND'"
                )),
                ("'INTEND'", Some(_)) => {
                    self.int_block = None;
                    Ok(())
                }
                ("'INTEND'", None) => self.err("'INTEND' without a preceding 'INTORG'"),
                (other, _) => self.err(format!(
                    "unknown marker {other} (expected 'INTORG' or 'INTEND')"
                )),
            };
        }
        if f.len() != 3 && f.len() != 5 {
            return self.err(format!(
                "expected 'column row value [row value]' in COLUMNS, found {} fields '{}'",
                f.len(),
                f.join(" ")
            ));
        }
        let name = f[0];
        let col = match self.cols.last() {
            Some(c) if c.name == name => self.cols.len() - 1,
            _ => {
                if let Some(&j) = self.col_index.get(name) {
                    return self.err(format!(
                        "column '{name}' reappears; its entries started on line {} and must be \
                         contiguous",
                        self.cols[j].first_line
                    ));
                }
                let integral = self.int_block.is_some();
                self.cols.push(ColInfo {
                    name,
                    lower: 0.0,
                    upper: f64::INFINITY,
                    kind: if integral {
                        VarKind::Integer
                    } else {
                        VarKind::Continuous
                    },
                    binary_default: integral,
                    lower_line: None,
                    upper_line: None,
                    first_line: self.line,
                });
                self.objective.push(0.0);
                self.obj_line.push(None);
                let j = self.cols.len() - 1;
                self.col_index.insert(name, j);
                j
            }
        };
        for pair in f[1..].chunks(2) {
            let (row, value) = (pair[0], pair[1]);
            let what = || format!("the coefficient of column '{name}' in row '{row}'");
            let r = self.lookup_row(row, "COLUMNS")?;
            let v = self.finite(value, &what)?;
            match r {
                RowRef::Objective => {
                    if let Some(first) = self.obj_line[col] {
                        return self.err(format!(
                            "duplicate objective entry for column '{name}' (first on line {first})"
                        ));
                    }
                    self.obj_line[col] = Some(self.line);
                    self.objective[col] = v;
                }
                RowRef::Dropped => {}
                RowRef::Row(r) => {
                    if self.last_col_in_row[r] == col {
                        return self.err(format!(
                            "duplicate entry for row '{row}' in column '{name}'"
                        ));
                    }
                    self.last_col_in_row[r] = col;
                    self.triplets.push((r, col, v));
                }
            }
        }
        Ok(())
    }

    /// A line of RHS (`ranges == false`) or RANGES.
    fn rhs_line(&mut self, f: &[&'a str], ranges: bool) -> Result<(), MpsError> {
        let section = if ranges { "RANGES" } else { "RHS" };
        let pairs = match f.len() {
            3 | 5 => {
                let set = if ranges {
                    &mut self.ranges_set
                } else {
                    &mut self.rhs_set
                };
                match *set {
                    None => *set = Some(f[0]),
                    Some(first) if first == f[0] => {}
                    Some(first) => {
                        return self.err(format!(
                            "second {section} vector '{}' (the first is '{first}'): only one is \
                             supported",
                            f[0]
                        ))
                    }
                }
                &f[1..]
            }
            2 | 4 => f,
            n => {
                return self.err(format!(
                    "expected '[set] row value [row value]' in {section}, found {n} fields '{}'",
                    f.join(" ")
                ))
            }
        };
        for pair in pairs.chunks(2) {
            let (row, value) = (pair[0], pair[1]);
            let r = self.lookup_row(row, section)?;
            let what = || format!("the {section} value of row '{row}'");
            match (r, ranges) {
                (RowRef::Dropped, _) => {
                    self.number(value, &what)?;
                }
                (RowRef::Objective, false) => {
                    let v = self.finite(value, &what)?;
                    if let Some(first) = self.constant {
                        return self.err(format!(
                            "duplicate RHS for the objective row '{row}' (first on line {first})"
                        ));
                    }
                    self.constant = Some(self.line);
                    self.constant_value = -v;
                }
                (RowRef::Objective, true) => {
                    return self.err(format!(
                        "RANGES entry for the objective row '{row}': expected a constraint row"
                    ))
                }
                (RowRef::Row(r), false) => {
                    let v = self.number(value, &what)?;
                    let info = &self.rows[r];
                    let ok = match info.kind {
                        RowType::E => v.is_finite(),
                        RowType::L => v != f64::NEG_INFINITY,
                        RowType::G => v != f64::INFINITY,
                    };
                    if !ok {
                        return self.err(format!(
                            "RHS '{value}' of row '{row}' makes the row infeasible: expected a \
                             finite value"
                        ));
                    }
                    if let Some((_, first)) = info.rhs {
                        return self.err(format!(
                            "duplicate RHS for row '{row}' (first on line {first})"
                        ));
                    }
                    self.rows[r].rhs = Some((v, self.line));
                }
                (RowRef::Row(r), true) => {
                    let v = self.finite(value, &what)?;
                    if let Some((_, first)) = self.rows[r].range {
                        return self.err(format!(
                            "duplicate RANGES entry for row '{row}' (first on line {first})"
                        ));
                    }
                    self.rows[r].range = Some((v, self.line));
                }
            }
        }
        Ok(())
    }

    fn bound_line(&mut self, f: &[&'a str]) -> Result<(), MpsError> {
        let Some(&kind) = f.first() else {
            return Ok(());
        };
        let valued = match kind {
            "UP" | "LO" | "FX" | "LI" | "UI" => true,
            "MI" | "PL" | "BV" | "FR" => false,
            "SC" | "SI" => {
                return self.err(format!(
                    "bound type {kind} (semi-continuous / semi-integer) is not supported"
                ))
            }
            other => {
                return self.err(format!(
                    "unknown bound type '{other}' (expected UP, LO, FX, FR, MI, PL, BV, LI or UI)"
                ))
            }
        };
        let known = |name: &str| self.col_index.contains_key(name);
        // (bound set name, column, value token)
        let (set, col, value): (Option<&'a str>, &'a str, Option<&'a str>) = match (valued, f) {
            (_, &[_, set, col, v]) => (Some(set), col, Some(v)),
            (true, &[_, col, v]) => (None, col, Some(v)),
            (false, &[_, a, b]) if known(b) => (Some(a), b, None),
            (false, &[_, a, b]) if known(a) => (None, a, Some(b)),
            (false, &[_, _, b]) => (None, b, None),
            (false, &[_, col]) => (None, col, None),
            _ => {
                return self.err(format!(
                    "expected '{kind} [set] column{}' in BOUNDS, found {} fields '{}'",
                    if valued { " value" } else { "" },
                    f.len(),
                    f.join(" ")
                ))
            }
        };
        if let Some(set) = set {
            match self.bounds_set {
                None => self.bounds_set = Some(set),
                Some(first) if first == set => {}
                Some(first) => {
                    return self.err(format!(
                        "second BOUNDS vector '{set}' (the first is '{first}'): only one is \
                         supported"
                    ))
                }
            }
        }
        let Some(&j) = self.col_index.get(col) else {
            return self.err(format!(
                "unknown column '{col}' in BOUNDS (columns must be declared in COLUMNS)"
            ));
        };
        let what = || format!("the {kind} bound of column '{col}'");
        let v = match value {
            Some(token) => self.number(token, &what)?,
            None => 0.0,
        };
        let (sets_lower, sets_upper) = match kind {
            "UP" | "UI" | "PL" => (false, true),
            "LO" | "LI" | "MI" => (true, false),
            _ => (true, true),
        };
        let line = self.line;
        let c = &self.cols[j];
        for (sets, prev, side) in [
            (sets_lower, c.lower_line, "lower"),
            (sets_upper, c.upper_line, "upper"),
        ] {
            if let (true, Some(first)) = (sets, prev) {
                return self.err(format!(
                    "the {side} bound of column '{col}' is set twice (first on line {first})"
                ));
            }
        }
        let c = &mut self.cols[j];
        c.binary_default = false;
        match kind {
            "UP" | "UI" => {
                if v < 0.0 && c.lower == 0.0 && c.lower_line.is_none() {
                    c.lower = f64::NEG_INFINITY;
                }
                c.upper = v;
            }
            "LO" | "LI" => c.lower = v,
            "FX" => {
                c.lower = v;
                c.upper = v;
            }
            "MI" => c.lower = f64::NEG_INFINITY,
            "PL" => c.upper = f64::INFINITY,
            "FR" => {
                c.lower = f64::NEG_INFINITY;
                c.upper = f64::INFINITY;
            }
            _ => {
                // BV
                c.lower = 0.0;
                c.upper = 1.0;
                c.kind = VarKind::Binary;
            }
        }
        if matches!(kind, "LI" | "UI") {
            c.kind = VarKind::Integer;
        }
        if sets_lower {
            c.lower_line = Some(line);
        }
        if sets_upper {
            c.upper_line = Some(line);
        }
        Ok(())
    }

    fn finish(self) -> Result<MilpModel, MpsError> {
        let mut b = ModelBuilder::new(self.name.clone());
        let family = b.family("mps");
        for c in &self.cols {
            let (mut lower, mut upper, mut kind) = (c.lower, c.upper, c.kind);
            if c.binary_default {
                (lower, upper, kind) = (0.0, 1.0, VarKind::Binary);
            }
            let line = c.lower_line.max(c.upper_line).unwrap_or(c.first_line);
            if lower == f64::INFINITY || upper == f64::NEG_INFINITY || lower > upper {
                return self.err_at(
                    line,
                    format!(
                        "column '{}' ends up with invalid bounds [{lower}, {upper}]",
                        c.name
                    ),
                );
            }
            if kind.is_integral() && lower.ceil() > upper.floor() {
                return self.err_at(
                    line,
                    format!(
                        "integer column '{}' has no integer value in its bounds [{lower}, {upper}]",
                        c.name
                    ),
                );
            }
            b.add_var(c.name, lower, upper, kind, family);
        }
        // Bucket the triplets by row (they arrive column by column).
        let m = self.rows.len();
        let mut starts = vec![0usize; m + 1];
        for &(r, _, _) in &self.triplets {
            starts[r + 1] += 1;
        }
        for i in 0..m {
            starts[i + 1] += starts[i];
        }
        let mut next = starts.clone();
        let mut entries = vec![(VarId(0), 0.0); self.triplets.len()];
        for &(r, c, v) in &self.triplets {
            entries[next[r]] = (VarId(c), v);
            next[r] += 1;
        }
        for (r, row) in self.rows.iter().enumerate() {
            let (rhs, rhs_line) = row.rhs.unwrap_or((0.0, 0));
            let (mut lower, mut upper) = match row.kind {
                RowType::E => (rhs, rhs),
                RowType::L => (f64::NEG_INFINITY, rhs),
                RowType::G => (rhs, f64::INFINITY),
            };
            if let Some((range, range_line)) = row.range {
                match row.kind {
                    RowType::E if range < 0.0 => lower = rhs - range.abs(),
                    RowType::E => upper = rhs + range.abs(),
                    RowType::L => lower = rhs - range.abs(),
                    RowType::G => upper = rhs + range.abs(),
                }
                if lower == f64::INFINITY || upper == f64::NEG_INFINITY || lower.is_nan() {
                    return self.err_at(
                        range_line.max(rhs_line),
                        format!(
                            "row '{}' ends up with invalid bounds [{lower}, {upper}] from RHS \
                             {rhs} and range {range}",
                            row.name
                        ),
                    );
                }
            }
            b.add_row(
                row.name,
                family,
                &entries[starts[r]..starts[r + 1]],
                lower,
                upper,
            );
        }
        let terms: Vec<(VarId, f64)> = self
            .objective
            .iter()
            .enumerate()
            .filter(|&(_, &c)| c != 0.0)
            .map(|(j, &c)| (VarId(j), c))
            .collect();
        b.set_objective(self.sense, &terms, self.constant_value);
        Ok(b.build()?)
    }
}

// ---------------------------------------------------------------------------------------------
// Writer
// ---------------------------------------------------------------------------------------------

/// A number written with a Fortran exponent (`1.0D3`, `2d-1`): the `D` read as `e`, if that
/// makes a number.
fn fortran_number(token: &str) -> Option<f64> {
    let k = token.find(['d', 'D'])?;
    format!("{}e{}", &token[..k], &token[k + 1..]).parse().ok()
}

/// Shortest representation of `v` that parses back to the same `f64` (`1.0` is written `1`).
fn num(v: f64) -> Num {
    Num(v)
}

/// Displays an `f64` as [`num`] describes, without allocating.
struct Num(f64);

/// A fixed buffer for one formatted `f64` (Debug output is at most 24 bytes).
struct NumBuf {
    bytes: [u8; 40],
    len: usize,
}

impl std::fmt::Write for NumBuf {
    fn write_str(&mut self, s: &str) -> std::fmt::Result {
        let end = self.len + s.len();
        let dst = self.bytes.get_mut(self.len..end).ok_or(std::fmt::Error)?;
        dst.copy_from_slice(s.as_bytes());
        self.len = end;
        Ok(())
    }
}

impl std::fmt::Display for Num {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let mut buf = NumBuf {
            bytes: [0; 40],
            len: 0,
        };
        if write!(buf, "{:?}", self.0).is_err() {
            return write!(f, "{:?}", self.0);
        }
        let text = std::str::from_utf8(&buf.bytes[..buf.len]).map_err(|_| std::fmt::Error)?;
        f.write_str(text.strip_suffix(".0").unwrap_or(text))
    }
}

/// Represents a two-sided row `[lower, upper]` as `(type, rhs, range)` such that the reader's
/// reconstruction gives back exactly `lower` and `upper` whenever `f64` allows it.
fn ranged_row(lower: f64, upper: f64) -> (char, f64, f64) {
    let width = upper - lower;
    let candidates = |w: f64| {
        let mut out = vec![w];
        let (mut up, mut down) = (w, w);
        for _ in 0..4 {
            up = up.next_up();
            down = down.next_down();
            out.push(up);
            out.push(down);
        }
        out.into_iter().filter(|r| r.is_finite() && *r > 0.0)
    };
    // L row: [rhs - |R|, rhs] with rhs = upper.
    if let Some(r) = candidates(width).find(|r| upper - r.abs() == lower) {
        return ('L', upper, r);
    }
    // G row: [rhs, rhs + |R|] with rhs = lower.
    if let Some(r) = candidates(width).find(|r| lower + r.abs() == upper) {
        return ('G', lower, r);
    }
    ('L', upper, width)
}

/// Writes `model` as free MPS (see the [module docs](self) for what round-trips exactly).
pub fn write_mps(model: &MilpModel) -> String {
    let mut out = String::with_capacity(64 * (model.nnz() + model.num_vars() + model.num_rows()));
    // `write!` into a `String` cannot fail.
    let name: String = model
        .name()
        .chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect();
    let name = name.trim();
    if name.is_empty() {
        out.push_str("NAME\n");
    } else {
        let _ = writeln!(out, "NAME          {name}");
    }
    if model.objective().sense == Sense::Maximize {
        out.push_str("OBJSENSE\n    MAX\n");
    }
    // The objective row needs a name that no constraint row uses.
    let mut obj = String::from("obj");
    let mut k = 0;
    while model.rows().iter().any(|r| r.name == obj) {
        k += 1;
        obj = format!("obj_{k}");
    }

    out.push_str("ROWS\n");
    let _ = writeln!(out, " N  {obj}");
    let mut rhs: Vec<(usize, f64)> = Vec::new();
    let mut ranges: Vec<(usize, f64)> = Vec::new();
    for (i, r) in model.rows().iter().enumerate() {
        let (l, u) = (r.lower, r.upper);
        let (kind, value) = if l == u {
            ('E', l)
        } else if l == f64::NEG_INFINITY {
            ('L', u) // covers the free row: L with RHS +inf
        } else if u == f64::INFINITY {
            ('G', l)
        } else {
            let (kind, value, range) = ranged_row(l, u);
            ranges.push((i, range));
            (kind, value)
        };
        if value != 0.0 {
            rhs.push((i, value));
        }
        let _ = writeln!(out, " {kind}  {}", r.name);
    }

    out.push_str("COLUMNS\n");
    let coefficients = &model.objective().coefficients;
    let mut in_int = false;
    let mut markers = 0usize;
    for (j, v) in model.vars().iter().enumerate() {
        if v.kind.is_integral() != in_int {
            in_int = !in_int;
            let tag = if in_int { "'INTORG'" } else { "'INTEND'" };
            let _ = writeln!(out, "    MARKER{markers:04}  'MARKER'  {tag}");
            markers += 1;
        }
        let mut any = false;
        let c = coefficients.get(j).copied().unwrap_or(0.0);
        if c != 0.0 {
            let _ = writeln!(out, "    {:<8}  {:<8}  {}", v.name, obj, num(c));
            any = true;
        }
        for (r, a) in model.csc().col(j) {
            let _ = writeln!(
                out,
                "    {:<8}  {:<8}  {}",
                v.name,
                model.rows()[r].name,
                num(a)
            );
            any = true;
        }
        if !any {
            let _ = writeln!(out, "    {:<8}  {:<8}  0", v.name, obj);
        }
    }
    if in_int {
        let _ = writeln!(out, "    MARKER{markers:04}  'MARKER'  'INTEND'");
    }

    let constant = model.objective().constant;
    if constant != 0.0 || !rhs.is_empty() {
        out.push_str("RHS\n");
        if constant != 0.0 {
            let _ = writeln!(out, "    RHS       {:<8}  {}", obj, num(-constant));
        }
        for (i, v) in rhs {
            let _ = writeln!(out, "    RHS       {:<8}  {}", model.rows()[i].name, num(v));
        }
    }
    if !ranges.is_empty() {
        out.push_str("RANGES\n");
        for (i, v) in ranges {
            let _ = writeln!(out, "    RNG       {:<8}  {}", model.rows()[i].name, num(v));
        }
    }

    let mut bounds = String::new();
    for v in model.vars() {
        let (l, u, name) = (v.lower, v.upper, &v.name);
        if v.kind == VarKind::Binary && l == 0.0 && u == 1.0 {
            let _ = writeln!(bounds, " BV BND       {name}");
            continue;
        }
        let integral = v.kind.is_integral();
        if l == u {
            let _ = writeln!(bounds, " FX BND       {name:<8}  {}", num(l));
        } else if l == f64::NEG_INFINITY && u == f64::INFINITY {
            let _ = writeln!(bounds, " FR BND       {name}");
        } else {
            // Lower before upper, so a negative upper bound never triggers the MPS rule that
            // turns a default lower bound of 0 into -inf.
            if l == f64::NEG_INFINITY {
                let _ = writeln!(bounds, " MI BND       {name}");
            } else if l != 0.0 {
                let _ = writeln!(bounds, " LO BND       {name:<8}  {}", num(l));
            }
            if u != f64::INFINITY {
                let _ = writeln!(bounds, " UP BND       {name:<8}  {}", num(u));
            } else if integral {
                // An explicit bound line clears the "integer without bounds is binary" default.
                let _ = writeln!(bounds, " PL BND       {name}");
            }
        }
    }
    if !bounds.is_empty() {
        out.push_str("BOUNDS\n");
        out.push_str(&bounds);
    }
    out.push_str("ENDATA\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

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

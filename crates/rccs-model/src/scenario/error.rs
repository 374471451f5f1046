//! [`ScenarioError`]: everything that can be wrong with a scenario file, with its origin, the
//! field (dotted path with indices) and, where known, the line.

use std::ops::Range;
use std::path::PathBuf;

/// An error while reading, parsing or validating a scenario file.
///
/// Every variant names where the problem is: the origin (file name), the field as a dotted path
/// with indices (`params.speed[1]`, `obstacles[0].box`, `relays[2].heading_deg`) and, where the
/// file gives one, the 1-based line. The [`Display`](std::fmt::Display) form is one human-readable
/// line that starts `origin:line:`.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// The file could not be read.
    #[error("{}: cannot read scenario file: {source}", path.display())]
    Io {
        /// The path that was opened.
        path: PathBuf,
        /// The underlying I/O error.
        #[source]
        source: std::io::Error,
    },
    /// The text is not TOML, or does not have the shape of a scenario (unknown key, wrong type).
    #[error("{origin}{}: TOML error{}: {message}", at_line_col(*line, *column), in_field(field.as_deref()))]
    Parse {
        /// The file name (or any label) given to the parser.
        origin: String,
        /// 1-based line of the offending text, when the TOML parser reports a position.
        line: Option<usize>,
        /// 1-based column (in characters) of the offending text, when known.
        column: Option<usize>,
        /// Dotted path of the key whose value is wrong, when it can be located.
        field: Option<String>,
        /// The parser's message (for an unknown key it lists the expected ones).
        message: String,
    },
    /// A field has a value the planner cannot accept.
    #[error("{origin}{}: invalid `{field}`: {message}", at_line(*line))]
    Invalid {
        /// The file name (or any label) given to the parser.
        origin: String,
        /// Dotted path with indices of the field, e.g. `obstacles[1].box`.
        field: String,
        /// 1-based line of the field's value, when known.
        line: Option<usize>,
        /// What is wrong, with the values involved.
        message: String,
    },
    /// The initial configuration (k = 0) is not a connected chain base → relays → leader.
    #[error("{origin}{}: initial chain broken at link {link}: {reason}", at_line(*line))]
    InitialChain {
        /// The file name (or any label) given to the parser.
        origin: String,
        /// The failing link, e.g. `relays[0] -> relays[1]` (transmitter -> receiver).
        link: String,
        /// 1-based line of the receiver's table, when known.
        line: Option<usize>,
        /// Why the link fails, with the measured margin.
        reason: String,
    },
}

fn at_line(line: Option<usize>) -> String {
    match line {
        Some(l) => format!(":{l}"),
        None => String::new(),
    }
}

fn at_line_col(line: Option<usize>, column: Option<usize>) -> String {
    match (line, column) {
        (Some(l), Some(c)) => format!(":{l}:{c}"),
        (Some(l), None) => format!(":{l}"),
        _ => String::new(),
    }
}

fn in_field(field: Option<&str>) -> String {
    match field {
        Some(f) => format!(" in `{f}`"),
        None => String::new(),
    }
}

impl ScenarioError {
    /// The 1-based line the error points at, if any.
    pub fn line(&self) -> Option<usize> {
        match self {
            ScenarioError::Io { .. } => None,
            ScenarioError::Parse { line, .. }
            | ScenarioError::Invalid { line, .. }
            | ScenarioError::InitialChain { line, .. } => *line,
        }
    }

    /// The field (dotted path) the error is about, if any. For [`ScenarioError::InitialChain`]
    /// this is the link (`base -> relays[0]`).
    pub fn field(&self) -> Option<&str> {
        match self {
            ScenarioError::Io { .. } => None,
            ScenarioError::Parse { field, .. } => field.as_deref(),
            ScenarioError::Invalid { field, .. } => Some(field),
            ScenarioError::InitialChain { link, .. } => Some(link),
        }
    }

    /// The origin (file name) the error is about.
    pub fn origin(&self) -> String {
        match self {
            ScenarioError::Io { path, .. } => path.display().to_string(),
            ScenarioError::Parse { origin, .. }
            | ScenarioError::Invalid { origin, .. }
            | ScenarioError::InitialChain { origin, .. } => origin.clone(),
        }
    }
}

/// Maps byte offsets of a source text to 1-based lines and columns.
#[derive(Debug, Clone, Copy)]
pub(crate) struct SourceMap<'a> {
    text: Option<&'a str>,
}

impl<'a> SourceMap<'a> {
    /// A map over `text`; with `None` every position is unknown.
    pub(crate) fn new(text: Option<&'a str>) -> Self {
        SourceMap { text }
    }

    /// 1-based (line, column) of byte `offset`; `None` without a text or past its end
    /// ([`crate::toml_error::line_col`]).
    pub(crate) fn line_col(&self, offset: usize) -> Option<(usize, usize)> {
        crate::toml_error::line_col(self.text?, offset)
    }

    /// 1-based line of the start of `span`; `None` without a text or for an empty span at 0
    /// (the parser's "somewhere in the document").
    pub(crate) fn line(&self, span: &Range<usize>) -> Option<usize> {
        self.line_col(span.start).map(|(l, _)| l)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_col_counts_lines_and_chars() {
        let text = "a = 1\nbé = 2\n";
        let map = SourceMap::new(Some(text));
        assert_eq!(map.line_col(0), Some((1, 1)));
        assert_eq!(map.line_col(6), Some((2, 1)));
        // 'é' is two bytes: "= 2" starts at column 4 in characters.
        assert_eq!(map.line_col(10), Some((2, 4)));
        assert_eq!(map.line_col(100), None);
        assert_eq!(SourceMap::new(None).line_col(0), None);
    }

    #[test]
    fn display_names_origin_line_and_field() {
        let e = ScenarioError::Invalid {
            origin: "a.toml".into(),
            field: "params.speed[1]".into(),
            line: Some(7),
            message: "must be > 0".into(),
        };
        assert_eq!(
            e.to_string(),
            "a.toml:7: invalid `params.speed[1]`: must be > 0"
        );
        assert_eq!(e.line(), Some(7));
        assert_eq!(e.field(), Some("params.speed[1]"));

        let e = ScenarioError::Invalid {
            origin: "a.toml".into(),
            field: "targets".into(),
            line: None,
            message: "at least one target is required".into(),
        };
        assert_eq!(
            e.to_string(),
            "a.toml: invalid `targets`: at least one target is required"
        );

        let e = ScenarioError::Parse {
            origin: "b.toml".into(),
            line: Some(3),
            column: Some(19),
            field: Some("params.sampling_period".into()),
            message: "invalid type: string \"fast\", expected f64".into(),
        };
        assert_eq!(
            e.to_string(),
            "b.toml:3:19: TOML error in `params.sampling_period`: invalid type: string \"fast\", expected f64"
        );

        let e = ScenarioError::InitialChain {
            origin: "c.toml".into(),
            link: "relays[0] -> relays[1]".into(),
            line: Some(12),
            reason: "blocked".into(),
        };
        assert_eq!(
            e.to_string(),
            "c.toml:12: initial chain broken at link relays[0] -> relays[1]: blocked"
        );
        assert_eq!(e.field(), Some("relays[0] -> relays[1]"));

        let e = ScenarioError::Io {
            path: PathBuf::from("missing.toml"),
            source: std::io::Error::new(std::io::ErrorKind::NotFound, "not found"),
        };
        assert!(e
            .to_string()
            .starts_with("missing.toml: cannot read scenario file"));
        assert_eq!(e.line(), None);
    }
}

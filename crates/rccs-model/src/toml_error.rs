//! Locating a TOML deserialisation error in its document, for the errors of every TOML file rccs
//! reads (scenario files in `rccs-model`, experiment files in `rccs-bench`): the line and column,
//! the dotted path of the key there, and the parser's message.
//!
//! ```
//! use rccs_model::toml_error::locate;
//! #[derive(serde::Deserialize)]
//! struct Run { time_limit_s: f64 }
//! #[derive(serde::Deserialize)]
//! struct File { runs: Vec<Run> }
//! let text = "[[runs]]\ntime_limit_s = \"five\"\n";
//! let e = toml::from_str::<File>(text).err().unwrap();
//! let at = locate(&e, text);
//! assert_eq!(at.field.as_deref(), Some("runs[0].time_limit_s"));
//! assert_eq!((at.line, at.column), (Some(2), Some(16)));
//! ```

use std::ops::Range;

use toml::de::{DeTable, DeValue};
use toml::Spanned;

/// Where a TOML deserialisation error points.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TomlErrorAt {
    /// 1-based line, when the parser reports a position.
    pub line: Option<usize>,
    /// 1-based column in characters, when known.
    pub column: Option<usize>,
    /// Dotted path (with array indices) of the key there, when the position falls on one; for a
    /// missing key, the path of the table that lacks it with the key appended.
    pub field: Option<String>,
    /// The parser's message; a duplicate key is named (``duplicate key `max_horizon` ``).
    pub message: String,
}

/// Locates `e`, an error of deserialising `text`.
pub fn locate(e: &toml::de::Error, text: &str) -> TomlErrorAt {
    let span = e.span();
    let (line, column) = match span.as_ref().and_then(|s| line_col(text, s.start)) {
        Some((l, c)) => (Some(l), Some(c)),
        None => (None, None),
    };
    let mut message = e.message().trim().to_string();
    if message == "duplicate key" {
        let key = span
            .as_ref()
            .and_then(|s| text.get(s.clone()))
            .map(str::trim);
        if let Some(key) = key.filter(|k| !k.is_empty()) {
            message = format!("duplicate key `{key}`");
        }
    }
    let missing = message
        .strip_prefix("missing field `")
        .and_then(|m| m.split('`').next());
    let field = match missing {
        // A missing key is reported on the table that lacks it (the whole document for a
        // top-level key): name the key in that table.
        Some(missing) => Some(match span.and_then(|s| key_path_covering(text, s)) {
            Some(table) if !table.is_empty() => format!("{table}.{missing}"),
            _ => missing.to_string(),
        }),
        None => span.and_then(|s| toml_key_path_at(text, s.start)),
    };
    TomlErrorAt {
        line,
        column,
        field,
        message,
    }
}

/// 1-based (line, column in characters) of byte `offset` of `text`; `None` past its end. An
/// offset inside a character counts from that character's start.
///
/// ```
/// use rccs_model::toml_error::line_col;
/// assert_eq!(line_col("a = 1\nbé = 2\n", 10), Some((2, 4)));
/// ```
pub fn line_col(text: &str, offset: usize) -> Option<(usize, usize)> {
    if offset > text.len() {
        return None;
    }
    // Step back to a char boundary so slicing can never panic.
    let mut cut = offset;
    while cut > 0 && !text.is_char_boundary(cut) {
        cut -= 1;
    }
    let before = &text[..cut];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let column = before[line_start..].chars().count() + 1;
    Some((line, column))
}

/// The dotted path (with array indices, e.g. `relays[1].position`) of the innermost key or value
/// of the TOML document `text` covering byte `offset`; `None` if `text` does not parse or no key
/// covers it. Used to name the field of a serde error that only carries a span.
///
/// ```
/// use rccs_model::toml_error::toml_key_path_at;
/// let text = "[[relays]]\nposition = [0.9, 2.2]\n";
/// let at = text.find("0.9").unwrap();
/// assert_eq!(toml_key_path_at(text, at).as_deref(), Some("relays[0].position[0]"));
/// ```
pub fn toml_key_path_at(text: &str, offset: usize) -> Option<String> {
    key_path_covering(text, offset..offset + 1)
}

/// The dotted path of the innermost key or value of `text` whose span covers all of `range`;
/// `None` if none does, and for an empty range (the parser's span of the whole document).
fn key_path_covering(text: &str, range: Range<usize>) -> Option<String> {
    if range.is_empty() {
        return None;
    }
    let doc = DeTable::parse(text).ok()?;
    let mut best: Option<(usize, String)> = None;
    walk_table(doc.get_ref(), "", &range, &mut best);
    best.map(|(_, p)| p)
}

fn consider(
    span: Range<usize>,
    path: &str,
    range: &Range<usize>,
    best: &mut Option<(usize, String)>,
) {
    if span.start <= range.start && range.end <= span.end.max(span.start + 1) {
        let len = span.end.saturating_sub(span.start);
        if best.as_ref().is_none_or(|(l, _)| len <= *l) {
            *best = Some((len, path.to_string()));
        }
    }
}

fn walk_table(
    t: &DeTable<'_>,
    prefix: &str,
    range: &Range<usize>,
    best: &mut Option<(usize, String)>,
) {
    for (k, v) in t.iter() {
        let path = if prefix.is_empty() {
            k.get_ref().to_string()
        } else {
            format!("{prefix}.{}", k.get_ref())
        };
        consider(k.span(), &path, range, best);
        walk_value(v, &path, range, best);
    }
}

fn walk_value(
    v: &Spanned<DeValue<'_>>,
    path: &str,
    range: &Range<usize>,
    best: &mut Option<(usize, String)>,
) {
    consider(v.span(), path, range, best);
    match v.get_ref() {
        DeValue::Table(t) => walk_table(t, path, range, best),
        DeValue::Array(a) => {
            for (i, item) in a.iter().enumerate() {
                walk_value(item, &format!("{path}[{i}]"), range, best);
            }
        }
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Group {
        time_limit_s: f64,
        repetitions: Option<u32>,
    }

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Doc {
        name: String,
        limit: Option<u32>,
        #[serde(default)]
        runs: Vec<Group>,
    }

    fn at(text: &str) -> TomlErrorAt {
        let e = toml::from_str::<Doc>(text).expect_err("an error");
        locate(&e, text)
    }

    #[test]
    fn key_paths() {
        let text = "[params]\nspeed = [0.0, \"x\"]\n[[relays]]\nposition = [1, 2]\n[[relays]]\nheadng = 3\n";
        let at = |needle: &str| toml_key_path_at(text, text.find(needle).unwrap());
        assert_eq!(at("\"x\"").as_deref(), Some("params.speed[1]"));
        assert_eq!(at("headng").as_deref(), Some("relays[1].headng"));
        assert_eq!(at("position").as_deref(), Some("relays[0].position"));
    }

    #[test]
    fn a_wrong_type_names_its_key_and_position() {
        let text = "name = \"t\"\n[[runs]]\ntime_limit_s = \"five\"\n";
        let a = at(text);
        assert_eq!(a.field.as_deref(), Some("runs[0].time_limit_s"));
        assert_eq!(a.line, Some(3));
        assert_eq!(a.column, Some(16));
    }

    #[test]
    fn a_missing_key_is_appended_to_its_table() {
        let a = at("name = \"t\"\n[[runs]]\nrepetitions = 2\n");
        assert!(
            a.message.starts_with("missing field `time_limit_s`"),
            "{a:?}"
        );
        assert_eq!(a.field.as_deref(), Some("runs[0].time_limit_s"));
        let a = at("limit = 3\n");
        assert!(a.message.starts_with("missing field `name`"), "{a:?}");
        assert_eq!(a.field.as_deref(), Some("name"), "{a:?}");
    }

    #[test]
    fn a_duplicate_key_is_named() {
        let a = at("name = \"t\"\nlimit = 1\nlimit = 2\n");
        assert_eq!(a.message, "duplicate key `limit`");
        assert_eq!(a.line, Some(3));
    }

    #[test]
    fn an_unknown_key_names_itself() {
        let a = at("name = \"t\"\nlimt = 1\n");
        assert_eq!(a.field.as_deref(), Some("limt"));
        assert!(a.message.contains("unknown field `limt`"), "{a:?}");
    }

    #[test]
    fn line_col_counts_lines_and_chars() {
        let text = "a = 1\nbé = 2\n";
        assert_eq!(line_col(text, 0), Some((1, 1)));
        assert_eq!(line_col(text, 6), Some((2, 1)));
        // 'é' is two bytes: "= 2" starts at column 4 in characters; inside it counts from its start.
        assert_eq!(line_col(text, 10), Some((2, 4)));
        assert_eq!(line_col(text, 8), Some((2, 2)));
        assert_eq!(line_col(text, 100), None);
    }
}

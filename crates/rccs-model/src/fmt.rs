//! Numbers for people: the one number formatter of the workspace's messages, reports, progress
//! lines and figures.
//!
//! ```
//! use rccs_model::fmt::{num, opt_num, opt_pct};
//! assert_eq!(num(8.0, 3), "8");
//! assert_eq!(num(0.22000000000000003, 6), "0.22");
//! assert_eq!(opt_num(None, 2), "–");
//! assert_eq!(opt_pct(Some(0.042)), "4.20 %");
//! ```

/// `v` with at most `decimals` decimals, trailing zeros (and a trailing point) removed, `-0` as
/// `0` (`8`, `0.5`, `2.25`); a non-finite value as Rust prints it (`NaN`, `inf`, `-inf`).
pub fn num(v: f64, decimals: usize) -> String {
    if !v.is_finite() {
        return v.to_string();
    }
    let s = format!("{v:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" {
        "0".to_string()
    } else {
        s
    }
}

/// A figure that may be missing: [`num`], or `–` when it is `None` or not finite.
pub fn opt_num(v: Option<f64>, decimals: usize) -> String {
    v.filter(|x| x.is_finite())
        .map_or_else(|| "–".to_string(), |x| num(x, decimals))
}

/// A relative gap as a percentage with two decimals (`4.20 %`), `–` when it is `None` or not
/// finite (an infinite gap: objective 0, bound not).
pub fn opt_pct(v: Option<f64>) -> String {
    v.filter(|x| x.is_finite())
        .map_or_else(|| "–".to_string(), |g| format!("{:.2} %", 100.0 * g))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_drop_trailing_zeros() {
        assert_eq!(num(8.0, 3), "8");
        assert_eq!(num(0.5, 2), "0.5");
        assert_eq!(num(2.2504, 3), "2.25");
        assert_eq!(num(2.254, 2), "2.25");
        assert_eq!(num(12.0, 0), "12");
        assert_eq!(num(-1.5, 6), "-1.5");
        assert_eq!(num(0.22000000000000003, 6), "0.22");
    }

    #[test]
    fn negative_zero_is_zero() {
        assert_eq!(num(-0.0001, 2), "0");
        assert_eq!(num(-0.0000001, 6), "0");
        assert_eq!(num(-0.0, 0), "0");
    }

    #[test]
    fn non_finite_numbers_are_named() {
        assert_eq!(num(f64::NAN, 6), "NaN");
        assert_eq!(num(f64::INFINITY, 2), "inf");
        assert_eq!(num(f64::NEG_INFINITY, 2), "-inf");
    }

    #[test]
    fn missing_figures_are_dashes() {
        assert_eq!(opt_num(None, 2), "–");
        assert_eq!(opt_num(Some(f64::NAN), 2), "–");
        assert_eq!(opt_num(Some(2.5), 2), "2.5");
        assert_eq!(opt_pct(Some(0.042)), "4.20 %");
        assert_eq!(opt_pct(Some(0.0)), "0.00 %");
        assert_eq!(opt_pct(Some(f64::INFINITY)), "–");
        assert_eq!(opt_pct(None), "–");
    }
}

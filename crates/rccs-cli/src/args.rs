//! Command-line arguments shared by several commands: solver settings and formulation choices.

use clap::Args;
use rccs::backends::{BackendKind, Verbosity};
use rccs::formulation::cone::ConeEncoding;
use rccs::formulation::{
    ChainMode, DynamicsEncoding, FormulationOptions, HeadingBinaries, HeadingEncoding, LosEncoding,
    NoFacingEncoding,
};
use std::time::Duration;

/// The compiled-in backend names, for help texts.
pub fn backend_names() -> String {
    BackendKind::ALL
        .iter()
        .map(|k| k.as_str())
        .collect::<Vec<_>>()
        .join(", ")
}

/// Help text of `--backend`.
fn backend_help() -> String {
    format!("Solver backend; this build has: {}", backend_names())
}

/// Parses a backend name; the error lists the compiled-in choices.
fn parse_backend(s: &str) -> Result<BackendKind, String> {
    s.parse::<BackendKind>().map_err(|e| e.to_string())
}

/// Parses a time limit in seconds (finite, > 0).
fn parse_seconds(s: &str) -> Result<Duration, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("'{s}' is not a number of seconds"))?;
    if !(v.is_finite() && v > 0.0) {
        return Err(format!("must be a positive number of seconds, got {s}"));
    }
    Duration::try_from_secs_f64(v).map_err(|e| format!("'{s}': {e}"))
}

/// Parses a relative gap (finite, >= 0).
fn parse_gap(s: &str) -> Result<f64, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("'{s}' is not a number"))?;
    if !(v.is_finite() && v >= 0.0) {
        return Err(format!(
            "must be a finite relative gap >= 0 (e.g. 0.01 for 1 %), got {s}"
        ));
    }
    Ok(v)
}

/// Solver settings shared by `plan` and `solve-mps`.
#[derive(Debug, Clone, Args)]
pub struct SolverArgs {
    // Help text from `backend_help` (it lists the compiled-in backends).
    #[arg(long, short = 'b', value_name = "B", value_parser = parse_backend,
          default_value_t = BackendKind::default(), help = backend_help())]
    pub backend: BackendKind,
    /// Wall-clock limit in seconds (the whole run, all phases).
    #[arg(long, short = 't', value_name = "S", value_parser = parse_seconds, default_value = "60")]
    pub time_limit: Duration,
    /// Stop at this relative gap |objective − bound| / |objective|.
    #[arg(long, short = 'g', value_name = "G", value_parser = parse_gap, default_value = "1e-6")]
    pub gap: f64,
    /// Solver threads.
    #[arg(long, value_name = "N", default_value_t = 1,
          value_parser = clap::value_parser!(u32).range(1..=1024))]
    pub threads: u32,
    /// Random seed handed to the solver.
    #[arg(long, value_name = "N", default_value_t = 0)]
    pub seed: u64,
    /// The solver's own log, in its own format on stdout/stderr: quiet, normal or verbose (HiGHS
    /// and CBC; microlp and bnb print none).
    #[arg(long, value_name = "LEVEL", value_parser = parse_verbosity, default_value = "quiet")]
    pub solver_log: Verbosity,
}

/// Parses `quiet`, `normal` or `verbose`.
fn parse_verbosity(s: &str) -> Result<Verbosity, String> {
    match s.trim().to_ascii_lowercase().as_str() {
        "quiet" => Ok(Verbosity::Quiet),
        "normal" => Ok(Verbosity::Normal),
        "verbose" => Ok(Verbosity::Verbose),
        other => Err(format!(
            "unknown solver log level '{other}' (expected quiet, normal or verbose)"
        )),
    }
}

/// Parses `separating_lines`, `faces` or `sampled:N` (N ≥ 1).
fn parse_los(s: &str) -> Result<LosEncoding, String> {
    let t = s.trim().to_ascii_lowercase().replace('-', "_");
    match t.as_str() {
        "separating_lines" => Ok(LosEncoding::SeparatingLines),
        "faces" => Ok(LosEncoding::Faces),
        _ => {
            if let Some(n) = t.strip_prefix("sampled:") {
                let points: usize = n.trim().parse().map_err(|_| {
                    format!("'{s}': the number of points after 'sampled:' must be an integer >= 1")
                })?;
                if points == 0 {
                    return Err(format!("'{s}': sampled needs at least 1 point"));
                }
                Ok(LosEncoding::Sampled { points })
            } else {
                Err(format!(
                    "unknown line-of-sight encoding '{s}' (expected separating_lines, faces or sampled:N)"
                ))
            }
        }
    }
}

/// Parses `free` or `fixed`.
fn parse_chain(s: &str) -> Result<ChainMode, String> {
    match s.trim().to_ascii_lowercase().as_str() {
        "free" => Ok(ChainMode::Free),
        "fixed" => Ok(ChainMode::Fixed),
        _ => Err(format!("unknown chain mode '{s}' (expected free or fixed)")),
    }
}

/// Parses `wrap` or `adjacency`.
fn parse_heading(s: &str) -> Result<HeadingEncoding, String> {
    match s.trim().to_ascii_lowercase().as_str() {
        "wrap" => Ok(HeadingEncoding::Wrap),
        "adjacency" => Ok(HeadingEncoding::Adjacency),
        "flow" => Ok(HeadingEncoding::Flow),
        _ => Err(format!(
            "unknown heading encoding '{s}' (expected wrap, adjacency or flow)"
        )),
    }
}

/// Parses `compact` or `paper`.
fn parse_no_facing(s: &str) -> Result<NoFacingEncoding, String> {
    match s.trim().to_ascii_lowercase().as_str() {
        "compact" => Ok(NoFacingEncoding::Compact),
        "paper" => Ok(NoFacingEncoding::Paper),
        _ => Err(format!(
            "unknown no-facing encoding '{s}' (expected compact or paper)"
        )),
    }
}

/// Formulation choices (one per swappable constraint family encoding).
#[derive(Debug, Clone, Args)]
pub struct FormulationArgs {
    /// Line-of-sight encoding: separating_lines (safe, default), faces (safe, fewest binaries)
    /// or sampled:N (N points along each link; unsafe, the verifier judges).
    #[arg(long, value_name = "ENC", value_parser = parse_los, default_value = "separating_lines")]
    pub los: LosEncoding,
    /// Chain: free (any relay order at any step) or fixed (the file order at every step).
    #[arg(long, value_name = "MODE", value_parser = parse_chain, default_value = "free")]
    pub chain: ChainMode,
    /// Heading increments: wrap (the paper's), adjacency (tighter, no wrap binaries) or flow
    /// (transitions as a network flow: the ideal formulation of the heading sequence).
    #[arg(long, value_name = "ENC", value_parser = parse_heading, default_value = "wrap")]
    pub heading: HeadingEncoding,
    /// Position update per heading: big_m (indicator rows) or hull (one displacement per heading).
    #[arg(long, value_name = "ENC", default_value_t = DynamicsEncoding::default())]
    pub dynamics: DynamicsEncoding,
    /// Light-cone rows: big_m (indicator rows) or hull (receiver position split per heading).
    #[arg(long, value_name = "ENC", default_value_t = ConeEncoding::default())]
    pub cone: ConeEncoding,
    /// Heading binaries: one_hot (n_ψ per robot and step) or log (⌈log₂ n_ψ⌉, Gray code).
    #[arg(long, value_name = "ENC", default_value_t = HeadingBinaries::default())]
    pub heading_binaries: HeadingBinaries,
    /// No-facing rule: compact (default) or paper (one set of binaries per heading).
    #[arg(long = "no-facing", value_name = "ENC", value_parser = parse_no_facing, default_value = "compact")]
    pub no_facing: NoFacingEncoding,
}

impl FormulationArgs {
    /// The formulation options these flags select.
    pub fn options(&self) -> FormulationOptions {
        FormulationOptions {
            los: self.los,
            no_facing: self.no_facing,
            chain: self.chain,
            heading: self.heading,
            dynamics: self.dynamics,
            cone: self.cone,
            heading_binaries: self.heading_binaries,
            ..FormulationOptions::default()
        }
    }
}

/// A short human description of formulation options (`los separating_lines, chain free, ...`).
pub fn describe_formulation(o: &FormulationOptions) -> String {
    let los = match o.los {
        LosEncoding::SeparatingLines => "separating_lines".to_string(),
        LosEncoding::Faces => "faces".to_string(),
        LosEncoding::Sampled { points } => format!("sampled:{points}"),
    };
    let chain = match o.chain {
        ChainMode::Free => "free",
        ChainMode::Fixed => "fixed",
    };
    let heading = match o.heading {
        HeadingEncoding::Wrap => "wrap",
        HeadingEncoding::Adjacency => "adjacency",
        HeadingEncoding::Flow => "flow",
    };
    let facing = match o.no_facing {
        NoFacingEncoding::Compact => "compact",
        NoFacingEncoding::Paper => "paper",
    };
    format!(
        "los {los}, chain {chain}, heading {heading}, dynamics {}, cone {}, no-facing {facing}",
        o.dynamics, o.cone
    )
}

/// A number for people: up to `decimals` decimals, no trailing zeros (`8`, `0.5`, `2.25`).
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

/// An optional number for people (`–` when unknown).
pub fn opt_num(v: Option<f64>, decimals: usize) -> String {
    v.filter(|x| x.is_finite())
        .map_or_else(|| "–".to_string(), |x| num(x, decimals))
}

/// An optional relative gap as a percentage (`–` when unknown).
pub fn opt_pct(v: Option<f64>) -> String {
    v.filter(|x| x.is_finite())
        .map_or_else(|| "–".to_string(), |g| format!("{:.2} %", 100.0 * g))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_los() {
        assert_eq!(parse_los("faces"), Ok(LosEncoding::Faces));
        assert_eq!(
            parse_los("separating-lines"),
            Ok(LosEncoding::SeparatingLines)
        );
        assert_eq!(
            parse_los("sampled:3"),
            Ok(LosEncoding::Sampled { points: 3 })
        );
        assert!(parse_los("sampled:0").is_err());
        assert!(parse_los("sampled:x").is_err());
        assert!(parse_los("rays").is_err());
    }

    #[test]
    fn parses_limits() {
        assert_eq!(parse_seconds("2.5"), Ok(Duration::from_millis(2500)));
        assert!(parse_seconds("0").is_err());
        assert!(parse_seconds("inf").is_err());
        assert!(parse_gap("-0.1").is_err());
        assert_eq!(parse_gap("0.05"), Ok(0.05));
    }

    #[test]
    fn formats_numbers() {
        assert_eq!(num(8.0, 3), "8");
        assert_eq!(num(2.2504, 3), "2.25");
        assert_eq!(num(-0.0001, 2), "0");
        assert_eq!(opt_num(None, 2), "–");
        assert_eq!(opt_pct(Some(0.042)), "4.20 %");
    }
}

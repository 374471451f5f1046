//! Command-line arguments shared by several commands: solver settings and formulation choices.

use clap::Args;
use rccs::backends::{BackendKind, Verbosity};
use rccs::formulation::cone::ConeEncoding;
use rccs::formulation::{
    ChainMode, CollisionEncoding, DynamicsEncoding, FormulationOptions, HeadingBinaries,
    HeadingEncoding, LinkWindow, LosEncoding, ModelSizeLimit, NoFacingEncoding,
};
use rccs::scenario::Scenario;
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
    #[arg(long, short = 'b', value_name = "B", default_value_t = BackendKind::default(), help = backend_help())]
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
    #[arg(long, value_name = "LEVEL", default_value = "quiet")]
    pub solver_log: Verbosity,
    /// Stop after N branch-and-bound nodes (`plan`: over all phases) with the best plan so far:
    /// status feasible or no_solution, never an error. HiGHS, CBC and bnb; other backends refuse
    /// the flag.
    #[arg(long, value_name = "N")]
    pub node_limit: Option<u64>,
    /// Bound on the search's memory, e.g. 512M or 2G (bytes without a suffix; K, M, G, T are
    /// powers of 1024): bnb stops once its open nodes hold more, with the best plan so far. Only
    /// bnb has one; other backends refuse the flag.
    #[arg(long, value_name = "SIZE", value_parser = parse_bytes)]
    pub memory_limit: Option<u64>,
}

impl SolverArgs {
    /// Refuses `--node-limit` and `--memory-limit` on a backend that cannot honour them (from the
    /// backend registry's capabilities), naming the backend and those that can.
    pub fn check_limits(&self) -> Result<(), String> {
        let check = |given: bool, flag: &str, has: fn(&BackendKind) -> bool| {
            if !given || has(&self.backend) {
                return Ok(());
            }
            let can: Vec<&str> = BackendKind::ALL
                .iter()
                .filter(|k| has(k))
                .map(|k| k.as_str())
                .collect();
            Err(format!(
                "backend {} does not support {flag}{}",
                self.backend,
                if can.is_empty() {
                    " (no backend of this build does)".to_string()
                } else {
                    format!("; backends of this build that do: {}", can.join(", "))
                }
            ))
        };
        check(self.node_limit.is_some(), "--node-limit", |k| {
            k.capabilities().node_limit
        })?;
        check(self.memory_limit.is_some(), "--memory-limit", |k| {
            k.capabilities().memory_limit
        })
    }
}

/// Parses a memory size: bytes, or a number with K, M, G or T (powers of 1024, an optional
/// trailing `B` or `iB`); at least 1 byte.
pub fn parse_bytes(s: &str) -> Result<u64, String> {
    let t = s.trim();
    let upper = t.to_ascii_uppercase();
    let digits_end = upper
        .find(|c: char| !(c.is_ascii_digit() || c == '.'))
        .unwrap_or(upper.len());
    let (number, unit) = upper.split_at(digits_end);
    let unit = unit.trim();
    let unit = unit
        .strip_suffix("IB")
        .or_else(|| unit.strip_suffix('B'))
        .unwrap_or(unit);
    let scale: u64 = match unit {
        "" => 1,
        "K" => 1 << 10,
        "M" => 1 << 20,
        "G" => 1 << 30,
        "T" => 1 << 40,
        _ => {
            return Err(format!(
                "'{s}' is not a size (e.g. 512M, 2G or a number of bytes)"
            ))
        }
    };
    let value: f64 = number
        .parse()
        .map_err(|_| format!("'{s}' is not a size (e.g. 512M, 2G or a number of bytes)"))?;
    let bytes = value * scale as f64;
    if !(bytes.is_finite() && bytes >= 1.0 && bytes < u64::MAX as f64) {
        return Err(format!("the size must be at least 1 byte, got {s}"));
    }
    Ok(bytes as u64)
}

/// Formulation choices (one per swappable constraint family encoding). A flag that is not given
/// takes the scenario file's `[formulation]` entry, else the default encoding.
#[derive(Debug, Clone, Args)]
pub struct FormulationArgs {
    /// Line-of-sight encoding: separating_lines (safe, default), faces (safe, fewest binaries)
    /// or sampled:N (N points along each link; unsafe, the verifier judges). Default: the
    /// scenario's `[formulation]`, else separating_lines.
    #[arg(long, value_name = "ENC")]
    pub los: Option<LosEncoding>,
    /// Chain: free (any relay order at any step) or fixed (the file order at every step).
    /// Default: the scenario's `[formulation]`, else free.
    #[arg(long, value_name = "MODE")]
    pub chain: Option<ChainMode>,
    /// Heading increments: wrap (the paper's), adjacency (tighter, no wrap binaries) or flow
    /// (transitions as a network flow: the ideal formulation of the heading sequence).
    /// Default: the scenario's `[formulation]`, else wrap.
    #[arg(long, value_name = "ENC")]
    pub heading: Option<HeadingEncoding>,
    /// Position update per heading: big_m (indicator rows) or hull (one displacement per heading).
    /// Default: the scenario's `[formulation]`, else big_m.
    #[arg(long, value_name = "ENC")]
    pub dynamics: Option<DynamicsEncoding>,
    /// Light-cone rows: big_m (indicator rows) or hull (receiver position split per heading).
    /// Default: the scenario's `[formulation]`, else big_m.
    #[arg(long, value_name = "ENC")]
    pub cone: Option<ConeEncoding>,
    /// Heading binaries: one_hot (n_ψ per robot and step) or log (⌈log₂ n_ψ⌉, Gray code).
    /// Default: the scenario's `[formulation]`, else one_hot.
    #[arg(long, value_name = "ENC")]
    pub heading_binaries: Option<HeadingBinaries>,
    /// Bound positions, speeds and step lengths by what a robot starting at rest can reach
    /// (valid bounds, no plan is cut). Default: the scenario's `[formulation]`, else off.
    #[arg(long)]
    pub reach_bounds: bool,
    /// No-facing rule: compact (default) or paper (one set of binaries per heading).
    /// Default: the scenario's `[formulation]`, else compact.
    #[arg(long = "no-facing", value_name = "ENC")]
    pub no_facing: Option<NoFacingEncoding>,
    /// Collision rows: segments (every step's segment and every pair over the whole step kept
    /// clear), segment_lines (the same with more separating directions per obstacle) or samples
    /// (the paper's: positions at kT only; plans may cut through thin walls). Default: the
    /// scenario's `[formulation]`, else segments.
    #[arg(long, value_name = "ENC")]
    pub collision: Option<CollisionEncoding>,
    /// When the light links must hold: rotation (at kT and at kT + Δt, after the rotation window,
    /// with both robots moved) or samples (the paper's: at kT only). Default: the scenario's
    /// `[formulation]`, else rotation.
    #[arg(long, value_name = "WHEN")]
    pub links: Option<LinkWindow>,
    /// The largest model to build, ROWS,VARIABLES,NONZEROS: a scenario whose model would be
    /// larger (estimated from its one- and two-step models) is refused before it is built.
    #[arg(long, value_name = "ROWS,VARS,NONZEROS", default_value_t = ModelSizeLimit::default())]
    pub model_limit: ModelSizeLimit,
}

impl FormulationArgs {
    /// The formulation options for `scenario`: its `[formulation]` table (or the defaults), with
    /// every flag that was given overriding its entry.
    pub fn options(&self, scenario: &Scenario) -> FormulationOptions {
        let file = scenario.formulation_options();
        FormulationOptions {
            los: self.los.unwrap_or(file.los),
            no_facing: self.no_facing.unwrap_or(file.no_facing),
            chain: self.chain.unwrap_or(file.chain),
            heading: self.heading.unwrap_or(file.heading),
            collision: self.collision.unwrap_or(file.collision),
            links: self.links.unwrap_or(file.links),
            dynamics: self.dynamics.unwrap_or(file.dynamics),
            cone: self.cone.unwrap_or(file.cone),
            heading_binaries: self.heading_binaries.unwrap_or(file.heading_binaries),
            reach_bounds: self.reach_bounds || file.reach_bounds,
        }
    }
}

impl FormulationArgs {
    /// Whether the heading or dynamics encodings were chosen (by `--heading`, `--dynamics` or a
    /// `[formulation]` table in the scenario), so that the horizon decomposition must use them
    /// rather than its tight default (`rccs plan --decomposition`).
    pub fn chooses_encodings(&self, scenario: &Scenario) -> bool {
        self.heading.is_some() || self.dynamics.is_some() || scenario.formulation.is_some()
    }
}

/// A short human description of formulation options (`los separating_lines, chain free, ...`):
/// their `Display`.
pub fn describe_formulation(o: &FormulationOptions) -> String {
    o.to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formulation_flags_parse_through_from_str() {
        use clap::Parser;
        #[derive(Parser)]
        struct Cli {
            #[command(flatten)]
            f: FormulationArgs,
        }
        let cli = Cli::try_parse_from([
            "rccs",
            "--los",
            "separating-lines",
            "--chain",
            "FIXED",
            "--heading",
            "adjacency",
            "--no-facing",
            "paper",
        ])
        .expect("valid flags");
        let paper = Scenario::paper_4x3();
        assert_eq!(cli.f.los, Some(LosEncoding::SeparatingLines));
        assert_eq!(
            describe_formulation(&cli.f.options(&paper)),
            "los separating_lines, chain fixed, heading adjacency, no-facing paper, collision segments, links rotation, dynamics big_m, cone big_m, heading binaries one_hot"
        );
        // The paper's rows at the sample instants only.
        let cli = Cli::try_parse_from(["rccs", "--collision", "samples", "--links", "Samples"])
            .expect("valid flags");
        let o = cli.f.options(&paper);
        assert_eq!(
            (o.collision, o.links),
            (CollisionEncoding::Samples, LinkWindow::Samples)
        );
        assert!(Cli::try_parse_from(["rccs", "--collision", "swept"]).is_err());
        assert!(Cli::try_parse_from(["rccs", "--links", "always"]).is_err());
        let cli = Cli::try_parse_from([
            "rccs",
            "--heading",
            "flow",
            "--dynamics",
            "hull",
            "--cone",
            "hull",
            "--heading-binaries",
            "log",
            "--reach-bounds",
        ])
        .expect("ideal-formulation flags");
        assert_eq!(
            cli.f.options(&paper).to_string(),
            "los separating_lines, chain free, heading flow, no-facing compact, collision segments, \
             links rotation, dynamics hull, cone hull, heading binaries log, reach bounds"
        );
        assert!(Cli::try_parse_from(["rccs", "--dynamics", "convex"]).is_err());
        let cli = Cli::try_parse_from(["rccs", "--los", "sampled:3"]).expect("sampled:3");
        assert_eq!(cli.f.los, Some(LosEncoding::Sampled { points: 3 }));
        // Flags override the scenario's [formulation] entry by entry.
        let mut carrying = paper.clone();
        carrying.formulation = Some(FormulationOptions {
            los: LosEncoding::Faces,
            chain: ChainMode::Fixed,
            ..FormulationOptions::default()
        });
        assert_eq!(
            cli.f.options(&carrying).to_string(),
            "los sampled:3, chain fixed, heading wrap, no-facing compact, collision segments, links rotation, dynamics big_m, cone big_m, heading binaries one_hot"
        );
        let none = Cli::try_parse_from(["rccs"]).expect("no flags");
        assert_eq!(none.f.options(&carrying), carrying.formulation.unwrap());
        assert_eq!(none.f.options(&paper), FormulationOptions::default());
        // Heading or dynamics chosen by a flag or by the file's table: the decomposition keeps
        // them; other flags leave it its tight default.
        assert!(!none.f.chooses_encodings(&paper));
        assert!(none.f.chooses_encodings(&carrying));
        assert!(!cli.f.chooses_encodings(&paper), "--los only");
        for flags in [
            ["rccs", "--heading", "wrap"],
            ["rccs", "--dynamics", "hull"],
        ] {
            let chosen = Cli::try_parse_from(flags).expect("valid flags");
            assert!(chosen.f.chooses_encodings(&paper), "{flags:?}");
        }
        for (flag, value, message) in [
            ("--los", "sampled:0", "sampled needs at least 1 point"),
            (
                "--los",
                "rays",
                "(expected separating_lines, faces or sampled:N)",
            ),
            ("--chain", "loose", "(expected free or fixed)"),
            ("--heading", "north", "(expected wrap, adjacency or flow)"),
            ("--dynamics", "convex", "(expected big_m or hull)"),
            ("--no-facing", "front", "(expected compact or paper)"),
        ] {
            let err = Cli::try_parse_from(["rccs", flag, value])
                .err()
                .expect(value);
            assert!(err.to_string().contains(message), "{flag} {value}: {err}");
        }
    }

    #[test]
    fn parses_sizes() {
        assert_eq!(parse_bytes("1024"), Ok(1024));
        assert_eq!(parse_bytes("512M"), Ok(512 << 20));
        assert_eq!(parse_bytes("2GiB"), Ok(2 << 30));
        assert_eq!(parse_bytes("1.5k"), Ok(1536));
        assert_eq!(parse_bytes(" 3 MB "), Ok(3 << 20));
        for bad in ["0", "-1M", "lots", "5X", "", "1e400"] {
            assert!(parse_bytes(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn limits_follow_the_registry() {
        use clap::Parser;
        #[derive(Parser)]
        struct Cli {
            #[command(flatten)]
            s: SolverArgs,
        }
        for kind in BackendKind::ALL {
            let caps = kind.capabilities();
            let cli = Cli::try_parse_from(["rccs", "-b", kind.as_str(), "--node-limit", "5"])
                .expect("flags");
            assert_eq!(cli.s.check_limits().is_ok(), caps.node_limit, "{kind}");
            let cli = Cli::try_parse_from(["rccs", "-b", kind.as_str(), "--memory-limit", "1G"])
                .expect("flags");
            match cli.s.check_limits() {
                Ok(()) => assert!(caps.memory_limit, "{kind}"),
                Err(e) => {
                    assert!(!caps.memory_limit, "{kind}");
                    assert!(
                        e.starts_with(&format!("backend {kind} does not support --memory-limit")),
                        "{e}"
                    );
                }
            }
        }
    }

    #[test]
    fn parses_limits() {
        assert_eq!(parse_seconds("2.5"), Ok(Duration::from_millis(2500)));
        assert!(parse_seconds("0").is_err());
        assert!(parse_seconds("inf").is_err());
        assert!(parse_gap("-0.1").is_err());
        assert_eq!(parse_gap("0.05"), Ok(0.05));
    }
}

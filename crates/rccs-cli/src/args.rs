//! Command-line arguments shared by several commands: solver settings and formulation choices.

use clap::Args;
use rccs::backends::{BackendKind, Verbosity};
use rccs::formulation::cone::ConeEncoding;
use rccs::formulation::{
    ChainMode, CollisionEncoding, DynamicsEncoding, FormulationOptions, HeadingBinaries,
    HeadingEncoding, LinkWindow, LosEncoding, NoFacingEncoding,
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
    fn parses_limits() {
        assert_eq!(parse_seconds("2.5"), Ok(Duration::from_millis(2500)));
        assert!(parse_seconds("0").is_err());
        assert!(parse_seconds("inf").is_err());
        assert!(parse_gap("-0.1").is_err());
        assert_eq!(parse_gap("0.05"), Ok(0.05));
    }
}

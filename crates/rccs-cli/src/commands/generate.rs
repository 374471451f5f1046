//! `rccs generate`: writes a random, valid scenario file of a given size, reproducible from its
//! seed (the generator: `rccs::scenario::generate`).

use crate::exit::{CliError, Exit, OrExit};
use clap::Args;
use rccs::scenario::generate::{generate, GenerateError, GenerateSpec, RegionSize};
use std::io::Write as _;
use std::path::PathBuf;

/// Arguments of `rccs generate`.
#[derive(Debug, Clone, Args)]
pub struct GenerateArgs {
    /// Relays R between the base and the leader (0 to 30).
    #[arg(long, value_name = "R")]
    pub relays: usize,
    /// Targets M the leader must visit (1 to 30).
    #[arg(long, value_name = "M")]
    pub targets: usize,
    /// Obstacles O (walls, blocks and convex polygons; 0 to 60).
    #[arg(long, value_name = "O", default_value_t = 0)]
    pub obstacles: usize,
    /// The region [0, W] × [0, H] in metres, as WxH (e.g. 6x4; each side at most 50).
    #[arg(long, value_name = "WxH")]
    pub region: RegionSize,
    /// Seed of the random numbers: the same arguments and seed give the same file, byte for byte.
    #[arg(long, value_name = "S", default_value_t = 0)]
    pub seed: u64,
    /// The horizon N̄ (steps). Default: chosen from the leader's shortest tour, with slack.
    #[arg(long, value_name = "N")]
    pub max_horizon: Option<usize>,
    /// Write the scenario to FILE (its directory is created) instead of stdout.
    #[arg(long, short = 'o', value_name = "FILE")]
    pub out: Option<PathBuf>,
}

impl GenerateArgs {
    /// The generator's spec of these arguments.
    pub fn spec(&self) -> GenerateSpec {
        GenerateSpec {
            relays: self.relays,
            targets: self.targets,
            obstacles: self.obstacles,
            region: self.region,
            seed: self.seed,
            max_horizon: self.max_horizon,
        }
    }
}

/// Runs `rccs generate`: a refused request is bad input (exit 2) naming its flag; a generated
/// file that does not validate is a bug (exit 3).
pub fn run(args: &GenerateArgs) -> Result<Exit, CliError> {
    let spec = args.spec();
    let g = generate(&spec).map_err(|e| match &e {
        GenerateError::Invalid { parameter, .. } => {
            CliError::bad_input(format!("{}: {e}", parameter.flag()))
        }
        GenerateError::Internal(_) => CliError::internal(e),
    })?;
    match &args.out {
        Some(path) => {
            if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
                std::fs::create_dir_all(dir).or_exit_with(Exit::BadInput, || {
                    format!("--out: cannot create the directory {}", dir.display())
                })?;
            }
            std::fs::write(path, &g.toml).or_exit_with(Exit::BadInput, || {
                format!("--out: cannot write {}", path.display())
            })?;
            eprintln!(
                "{}: {} ({} robots, {} target(s), {} obstacle(s), N̄ = {}; leader's tour about {:.2} m)",
                path.display(),
                g.scenario.name,
                g.scenario.n_agents(),
                g.scenario.targets.len(),
                g.scenario.obstacles.len(),
                g.max_horizon,
                g.tour.length_m
            );
        }
        None => {
            let mut out = std::io::stdout().lock();
            out.write_all(g.toml.as_bytes())
                .and_then(|()| out.flush())
                .or_exit_with(Exit::Internal, || "cannot write the scenario to stdout")?;
        }
    }
    Ok(Exit::Success)
}

//! The paper's MILP: one module per constraint family, assembled into the IR, with plan decoding and encoding.
//!
//! [`formulate`] turns a validated [`Scenario`] into a [`Formulation`]: the [`MilpModel`] plus the
//! [`Variables`] index that maps every robot, step, heading and link to its columns. The families run
//! in a fixed order, each adding its own named, family-tagged variables and rows:
//!
//! | family | module | paper |
//! |---|---|---|
//! | `dynamics` | [`dynamics`] | `eq:dyn_sigma`, `eq:lin_vel`, `const:dyn_1a`–`const:ori_binary` |
//! | `heading_increments` | [`heading`] | `const:disc_1`–`const:ori_increment2` |
//! | `chain_connectivity` | [`chain`] | `const:indeg`–`const:gen_outdeg` (Theorem 1) |
//! | `light_cone` | [`cone`] | `const:cone` + rotation compensation |
//! | `line_of_sight` | [`los`] | `const:LOS` |
//! | `no_facing` | [`facing`] | `const:front_1`, `const:front_2` |
//! | `collision` | [`collision`] | `eq:freeSpace`, `const:freeSpace` |
//! | `targets` | [`targets`] | `const:target_1`, `const:target_2` |
//! | `cost` | [`cost`] | `eq:cost` |
//!
//! Every big-M row gets its own smallest valid M ([`bigm`]); no global M exists.
//!
//! # Adding a constraint family
//!
//! A researcher adds a family by implementing [`ConstraintFamily`] and passing it to
//! [`formulate_with`]; it runs after the built-in families and can use every shared variable. This one
//! keeps the leader at least 0.5 m from the base at every step (a polygonal keep-out: the leader must
//! be beyond one side of a square around the base):
//!
//! ```
//! use rccs_model::formulation::{bigm, formulate_with, ConstraintFamily, FormulationContext,
//!     FormulationError, FormulationOptions};
//! use rccs_model::ir::VarKind;
//! use rccs_model::scenario::Scenario;
//!
//! struct LeaderKeepOut { half_side: f64 }
//!
//! impl ConstraintFamily for LeaderKeepOut {
//!     fn name(&self) -> &str { "leader_keep_out" }
//!     fn add_to(&self, ctx: &mut FormulationContext<'_>) -> Result<(), FormulationError> {
//!         let f = ctx.builder.family(self.name());
//!         let (leader, base) = (ctx.scenario.leader_index(), ctx.scenario.agents[0].position);
//!         for k in 1..=ctx.vars.steps {
//!             let (x, y) = (ctx.vars.rx[leader][k], ctx.vars.ry[leader][k]);
//!             // four sides: x >= bx + h, x <= bx - h, y >= by + h, y <= by - h
//!             let sides = [(x, 1.0, base.x + self.half_side), (x, -1.0, -(base.x - self.half_side)),
//!                          (y, 1.0, base.y + self.half_side), (y, -1.0, -(base.y - self.half_side))];
//!             let mut any = Vec::new();
//!             for (s, &(v, sign, rhs)) in sides.iter().enumerate() {
//!                 let b = ctx.builder.add_var(format!("keepout_{k}_{s}"), 0.0, 1.0, VarKind::Binary, f);
//!                 bigm::add_indicator_ge(ctx.builder, format!("keepout_{k}_{s}_row"), f,
//!                     &[(v, sign)], rhs, &[bigm::Indicator::on(b)])?;
//!                 any.push((b, 1.0));
//!             }
//!             ctx.builder.add_row(format!("keepout_{k}_any"), f, &any, 1.0, f64::INFINITY);
//!         }
//!         Ok(())
//!     }
//! }
//!
//! let scenario = Scenario::from_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios/paper_4x3.toml")).unwrap();
//! let extra = LeaderKeepOut { half_side: 0.5 };
//! let f = formulate_with(&scenario, &FormulationOptions::default(), &[&extra]).unwrap();
//! assert!(f.model.families().iter().any(|n| n == "leader_keep_out"));
//! ```

pub mod bigm;
pub mod chain;
pub mod collision;
pub mod cone;
pub mod cost;
mod decode;
pub mod dynamics;
pub mod facing;
pub mod heading;
pub mod los;
pub mod targets;

pub use decode::EncodeError;

use crate::geometry::ConvexPolygon;
use crate::ir::{IrError, MilpModel, ModelBuilder, ModelStatistics, VarId};
use crate::scenario::Scenario;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// How line of sight is encoded (see [`los`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum LosEncoding {
    /// Safe (default): for each obstacle, both endpoints beyond one line of a fixed direction set (the
    /// n_ψ grid directions plus the obstacle's face normals) with the obstacle on its other side.
    #[default]
    SeparatingLines,
    /// Safe, fewest binaries: like `separating_lines` with the obstacle's face normals only.
    Faces,
    /// Unsafe (the paper's reference \[EJC\]): `points` points along the segment kept outside the
    /// obstacle. A thin wall or a corner can fall between points; the verifier catches such plans.
    Sampled {
        /// Number of interior points (at λ = t/(points+1)).
        points: usize,
    },
}

/// How the no-facing rule is encoded (see [`facing`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum NoFacingEncoding {
    /// n_s binaries per pair and step; the receiver's heading is selected through its b_ori (default).
    #[default]
    Compact,
    /// The paper's `const:front_1/2`: n_s binaries per pair, step and heading.
    Paper,
}

/// Which links the chain may use (see [`chain`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ChainMode {
    /// The paper's degree rules: any chain at any step (default).
    #[default]
    Free,
    /// The file order of the relays is the chain at every step (a restriction: fewer binaries).
    Fixed,
}

/// How heading increments are encoded (see [`heading`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum HeadingEncoding {
    /// The paper's `const:disc_1`–`const:ori_increment2`: ψ = Ψᵀb, wrap binaries, bounds on Δψ̄ (default).
    #[default]
    Wrap,
    /// Tighter: transitions as adjacency on the one-hot headings,
    /// `b_ori(k+1, g') ≤ Σ_{g within the increment bounds of g'} b_ori(k, g)`, and |Δψ̄| from the
    /// active pair (`τ ≥ |Δψ̄(g,g')|·(b_ori(k,g) + b_ori(k+1,g') − 1)`); no wrap binaries.
    Adjacency,
}

/// Options of the formulation; serde so a scenario file may carry them in a `[formulation]` table.
///
/// ```
/// use rccs_model::formulation::{FormulationOptions, LosEncoding};
/// let o: FormulationOptions = toml::from_str("los = { sampled = { points = 3 } }\nchain = \"fixed\"").unwrap();
/// assert_eq!(o.los, LosEncoding::Sampled { points: 3 });
/// o.validate().unwrap();
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct FormulationOptions {
    /// Line-of-sight encoding.
    pub los: LosEncoding,
    /// No-facing encoding.
    pub no_facing: NoFacingEncoding,
    /// Free or fixed chain.
    pub chain: ChainMode,
    /// Heading-increment encoding.
    pub heading: HeadingEncoding,
}

impl FormulationOptions {
    /// Checks the options (e.g. `sampled` needs at least one point).
    pub fn validate(&self) -> Result<(), FormulationError> {
        if let LosEncoding::Sampled { points } = self.los {
            if points == 0 {
                return Err(FormulationError::Options(
                    "formulation.los.sampled.points must be at least 1".to_string(),
                ));
            }
        }
        Ok(())
    }
}

/// Errors while formulating.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FormulationError {
    /// Invalid formulation options.
    #[error("invalid formulation options: {0}")]
    Options(String),
    /// The fixed data at k = 0 contradicts the chosen encodings (the MILP would be infeasible for a
    /// reason no solver would report).
    #[error("the initial configuration is valid, but the chosen encodings reject it: {0}")]
    InitialDataRejected(String),
    /// An indicator row over an unbounded variable (a bug in a family).
    #[error("indicator row '{row}' involves an unbounded variable")]
    UnboundedIndicatorRow {
        /// Row name.
        row: String,
    },
    /// Geometry failed (e.g. an empty shrunk cone).
    #[error("geometry: {0}")]
    Geometry(String),
    /// The assembled model failed IR validation (a bug in a family).
    #[error("the formulated model is invalid: {0}")]
    Ir(#[from] IrError),
}

/// Column indices of the shared variables, by agent `i`, step `k`, heading `g`, link `(i, j)`, target `e`.
///
/// State vectors have `steps + 1` entries (k = 0..=N̄), inputs `steps` entries (k = 0..N̄−1).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Variables {
    /// Number of agents.
    pub n_agents: usize,
    /// Maximum horizon N̄.
    pub steps: usize,
    /// Positions x, `[i][k]`.
    pub rx: Vec<Vec<VarId>>,
    /// Positions y, `[i][k]`.
    pub ry: Vec<Vec<VarId>>,
    /// Speeds ξ, `[i][k]`.
    pub speed: Vec<Vec<VarId>>,
    /// Accelerations a, `[i][k]` (inputs).
    pub accel: Vec<Vec<VarId>>,
    /// Displacements σ, `[i][k]` (inputs).
    pub disp: Vec<Vec<VarId>>,
    /// Position increments x(k+1) − x(k), `[i][k]`.
    pub dx: Vec<Vec<VarId>>,
    /// Position increments y(k+1) − y(k), `[i][k]`.
    pub dy: Vec<Vec<VarId>>,
    /// Heading one-hot binaries b_ori, `[i][k][g]`.
    pub heading: Vec<Vec<Vec<VarId>>>,
    /// Heading angles ψ = Ψᵀ b_ori, `[i][k]` (empty with [`HeadingEncoding::Adjacency`]).
    pub psi: Vec<Vec<VarId>>,
    /// Wrapped heading increments Δψ̄, `[i][k]` (inputs; empty with [`HeadingEncoding::Adjacency`]).
    pub dpsi: Vec<Vec<VarId>>,
    /// Wrap binaries (b_disc1, b_disc2), `[i][k]` (empty with [`HeadingEncoding::Adjacency`]).
    pub wrap: Vec<Vec<(VarId, VarId)>>,
    /// Link binaries b_con(i→j), per step, keyed by `(transmitter, receiver)`.
    pub link: BTreeMap<(usize, usize), Vec<VarId>>,
    /// Target visit binaries b_tar, `[e][k]` (`None` where a visit is impossible and no column exists).
    pub target: Vec<Vec<Option<VarId>>>,
    /// Mission horizon N.
    pub horizon: Option<VarId>,
    /// |a|, `[i][k]` (cost auxiliaries; `None` for the static base).
    pub accel_abs: Vec<Vec<Option<VarId>>>,
    /// |Δψ̄|, `[i][k]` (cost auxiliaries; `None` where the heading cannot change).
    pub dpsi_abs: Vec<Vec<Option<VarId>>>,
}

impl Variables {
    /// The link binary of `i → j` at step `k`, if the link can exist.
    pub fn link_var(&self, i: usize, j: usize, k: usize) -> Option<VarId> {
        self.link.get(&(i, j)).and_then(|v| v.get(k)).copied()
    }
}

/// What a family sees while it adds itself: the scenario, options, the builder and the shared variables.
pub struct FormulationContext<'a> {
    /// The validated scenario.
    pub scenario: &'a Scenario,
    /// Formulation options.
    pub options: &'a FormulationOptions,
    /// The model under construction.
    pub builder: &'a mut ModelBuilder,
    /// Shared variables created so far (complete for user families, which run last).
    pub vars: &'a mut Variables,
    /// Obstacles grown by the padded body (cached).
    pub grown_obstacles: &'a [ConvexPolygon],
}

/// A constraint family: adds its named, family-tagged variables and rows to the model.
pub trait ConstraintFamily {
    /// The family's name, used as its tag in the IR and in statistics.
    fn name(&self) -> &str;
    /// Adds the family's variables and rows.
    fn add_to(&self, ctx: &mut FormulationContext<'_>) -> Result<(), FormulationError>;
}

/// A formulated scenario: the MILP and the map from robots/steps to its columns.
#[derive(Debug, Clone)]
pub struct Formulation {
    /// The MILP.
    pub model: MilpModel,
    /// Column indices of the shared variables.
    pub vars: Variables,
    /// The options it was built with.
    pub options: FormulationOptions,
}

impl Formulation {
    /// Model statistics per family (variables by kind, rows, nonzeros, big-M rows).
    pub fn statistics(&self) -> ModelStatistics {
        self.model.statistics()
    }
}

/// The built-in families, in the order they run.
pub fn builtin_families() -> Vec<Box<dyn ConstraintFamily>> {
    vec![
        Box::new(dynamics::Dynamics),
        Box::new(heading::HeadingIncrements),
        Box::new(chain::ChainConnectivity),
        Box::new(cone::LightConeFamily),
        Box::new(los::LineOfSight),
        Box::new(facing::NoFacing),
        Box::new(collision::Collision),
        Box::new(targets::Targets),
        Box::new(cost::Cost),
    ]
}

/// Formulates `scenario` with the built-in families.
pub fn formulate(
    scenario: &Scenario,
    options: &FormulationOptions,
) -> Result<Formulation, FormulationError> {
    formulate_with(scenario, options, &[])
}

/// Formulates `scenario` with the built-in families followed by `extra` families.
pub fn formulate_with(
    scenario: &Scenario,
    options: &FormulationOptions,
    extra: &[&dyn ConstraintFamily],
) -> Result<Formulation, FormulationError> {
    options.validate()?;
    decode::check_initial_data(scenario, options)?;
    let mut builder = ModelBuilder::new(scenario.name.clone());
    let mut vars = Variables {
        n_agents: scenario.n_agents(),
        steps: scenario.params.max_horizon,
        ..Variables::default()
    };
    let grown = scenario.grown_obstacles();
    let builtin = builtin_families();
    let families = builtin
        .iter()
        .map(|f| f.as_ref())
        .chain(extra.iter().copied());
    for family in families {
        let mut ctx = FormulationContext {
            scenario,
            options,
            builder: &mut builder,
            vars: &mut vars,
            grown_obstacles: &grown,
        };
        family.add_to(&mut ctx)?;
    }
    let model = builder.build()?;
    Ok(Formulation {
        model,
        vars,
        options: *options,
    })
}

/// Headings on the grid: `(cos, sin)` of `2πg/n_ψ` with near-zero values cleaned to exact zeros.
pub(crate) fn grid_directions(scenario: &Scenario) -> Vec<(f64, f64)> {
    (0..scenario.params.orientations)
        .map(|g| {
            let a = scenario.heading_angle(g);
            (bigm::clean(a.cos()), bigm::clean(a.sin()))
        })
        .collect()
}

#[cfg(test)]
mod tests;

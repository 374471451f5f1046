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
//! | `collision` | [`collision`], [`segments`] | `eq:freeSpace`, `const:freeSpace`; by default over every step's segment, not only at kT (issue 20) |
//! | `targets` | [`targets`] | `const:target_1`, `const:target_2` |
//! | `cost` | [`cost`] | `eq:cost` |
//!
//! Every big-M row gets its own smallest valid M ([`bigm`]); no global M exists.
//!
//! # Changing the formulation: the families are the extension point
//!
//! A [`ConstraintFamily`] owns everything about its constraints: the variables and rows it adds, the
//! check that the fixed k = 0 data is representable by its rows, and its part of decoding a solution
//! into a [`Plan`](crate::plan::Plan) and encoding a plan into a solution. A [`FamilySet`] is the
//! ordered list [`formulate_with`] (or [`FamilySet::formulate`]) runs: [`FamilySet::builtin`] is the
//! table above; [`FamilySet::replace`] swaps a family for a variant in the same position,
//! [`FamilySet::without`] switches one off (`without("no_facing")`) and [`FamilySet::with`] appends a
//! new one, which runs last and can use every shared [`Variables`] column.
//!
//! A researcher's new family (relays never enter a convex keep-out zone, and may not start in it) and
//! a built-in family swapped for a variant (collision rows with 5 cm more safety margin):
//!
//! ```
//! use rccs_model::formulation::{bigm::*, collision::Collision, *};
//! use rccs_model::{geometry::ConvexPolygon, ir::VarKind, scenario::Scenario};
//!
//! struct RelayKeepOut(ConvexPolygon); // a new family
//! impl ConstraintFamily for RelayKeepOut {
//!     fn name(&self) -> &str { "relay_keep_out" }
//!     fn check_initial_data(&self, c: &InitialCheck<'_>) -> Result<(), FormulationError> {
//!         c.scenario.relay_indices().find(|&i| self.0.contains(c.scenario.agents[i].position, 0.0)).map_or(Ok(()),
//!             |i| Err(FormulationError::InitialDataRejected(format!("{} starts in the zone", c.scenario.agent_label(i)))))
//!     }
//!     fn add_to(&self, ctx: &mut FormulationContext<'_>) -> Result<(), FormulationError> {
//!         let f = ctx.builder.family(self.name());
//!         for (i, k) in ctx.scenario.relay_indices().flat_map(|i| (1..=ctx.vars.steps).map(move |k| (i, k))) {
//!             let mut any = Vec::new(); // beyond at least one side h of the zone: n·r ≥ offset
//!             for (e, h) in self.0.half_spaces().iter().enumerate() {
//!                 let b = ctx.builder.add_var(format!("bkeep_{i}_{k}_{e}"), 0.0, 1.0, VarKind::Binary, f);
//!                 let terms = [(ctx.vars.rx[i][k], h.normal.x), (ctx.vars.ry[i][k], h.normal.y)];
//!                 add_indicator_ge(ctx.builder, format!("keep_{i}_{k}_{e}"), f, &terms, h.offset, &[Indicator::on(b)])?;
//!                 any.push((b, 1.0));
//!             }
//!             ctx.builder.add_row(format!("keep_any_{i}_{k}"), f, &any, 1.0, f64::INFINITY);
//!         }
//!         Ok(())
//!     }
//! }
//! struct WideCollision; // a variant of a built-in: its rows for a 5 cm wider safety margin
//! impl ConstraintFamily for WideCollision {
//!     fn name(&self) -> &str { "collision" }
//!     fn add_to(&self, ctx: &mut FormulationContext<'_>) -> Result<(), FormulationError> {
//!         let mut wide = ctx.scenario.clone();
//!         wide.params.safety_margin += 0.05;
//!         Collision.add_to(&mut FormulationContext { scenario: &wide, grown_obstacles: &wide.grown_obstacles(),
//!             options: ctx.options, builder: ctx.builder, vars: ctx.vars })
//!     }
//! }
//! let zone = RelayKeepOut(ConvexPolygon::from_box(1.8, 1.0, 2.4, 1.6)?); // relays keep out of this box
//! let families = FamilySet::builtin().replace("collision", WideCollision)?.with(zone)?;
//! let f = families.formulate(&Scenario::paper_4x3(), &FormulationOptions::default())?;
//! assert!(f.families.names().ends_with(&["cost", "relay_keep_out"]) && f.model.var_by_name("bkeep_1_8_3").is_some());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! A family that only adds rows implements `name` and `add_to`; the other hooks default to
//! accepting every initial configuration and to leaving decoding and encoding to the others (its
//! auxiliary binaries are then set from their indicator rows by [`Formulation::encode`]).

pub mod bigm;
pub mod chain;
pub mod collision;
pub mod cone;
pub mod cost;
mod decode;
pub mod dynamics;
pub mod facing;
mod family;
pub mod heading;
mod initial;
pub mod los;
mod options;
pub mod segments;
pub mod size;
pub mod targets;
pub mod window;

pub use decode::EncodeError;
pub use dynamics::{DynamicsEncoding, HeadingBinaries};
pub use family::{
    Assignment, ConstraintFamily, DecodeContext, FamilySet, FamilySetError, FormulationContext,
    InitialCheck,
};
pub use initial::InitialState;
pub use options::{
    ChainMode, CollisionEncoding, FormulationOptions, HeadingEncoding, LinkWindow, LosEncoding,
    NoFacingEncoding, ParseOptionError,
};
pub use size::{ModelSize, ModelSizeLimit};

use crate::ir::{IrError, MilpModel, ModelStatistics, VarId};
use crate::scenario::Scenario;
use std::collections::BTreeMap;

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
    /// The model would exceed the size limit ([`FamilySet::formulate_within`]); it was not built.
    #[error("{message}")]
    TooLarge {
        /// The estimated size ([`FamilySet::estimate_size`]; a lower bound when the one-step model
        /// alone exceeds the limit).
        estimate: ModelSize,
        /// The limit.
        limit: ModelSizeLimit,
        /// What is too large, the limit and the scenario fields the size grows with.
        message: String,
    },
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
    /// Speed ξ_i(0) of every agent at k = 0, `[i]` (all 0 for a scenario, which starts at rest;
    /// a receding-horizon window starts from the speeds of an [`InitialState`]).
    pub initial_speed: Vec<f64>,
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
    /// Displacements per heading `(g, σ_g)`, `[i][k]` ([`DynamicsEncoding::Hull`] only: empty with
    /// big-M dynamics; an empty list for the static base).
    pub disp_heading: Vec<Vec<Vec<(usize, VarId)>>>,
    /// Position increments x(k+1) − x(k), `[i][k]`.
    pub dx: Vec<Vec<VarId>>,
    /// Position increments y(k+1) − y(k), `[i][k]`.
    pub dy: Vec<Vec<VarId>>,
    /// Heading one-hot binaries b_ori, `[i][k][g]` (continuous with [`HeadingBinaries::Log`], except
    /// where the heading is fixed).
    pub heading: Vec<Vec<Vec<VarId>>>,
    /// Gray-code bits of the heading, `[i][k][l]` ([`HeadingBinaries::Log`] only; empty where the
    /// heading is fixed).
    pub heading_code: Vec<Vec<Vec<VarId>>>,
    /// Heading angles ψ = Ψᵀ b_ori, `[i][k]` (empty with [`HeadingEncoding::Adjacency`] and [`HeadingEncoding::Flow`]).
    pub psi: Vec<Vec<VarId>>,
    /// Wrapped heading increments Δψ̄, `[i][k]` (inputs; empty with [`HeadingEncoding::Adjacency`] and [`HeadingEncoding::Flow`]).
    pub dpsi: Vec<Vec<VarId>>,
    /// Wrap binaries (b_disc1, b_disc2), `[i][k]` (empty with [`HeadingEncoding::Adjacency`] and [`HeadingEncoding::Flow`]).
    pub wrap: Vec<Vec<(VarId, VarId)>>,
    /// Heading transitions `(g, g', z(k,g,g'))`, `[i][k]` ([`HeadingEncoding::Flow`] only).
    pub heading_arcs: Vec<Vec<Vec<(usize, usize, VarId)>>>,
    /// The split receiver positions per link ([`cone::ConeEncoding::Hull`] only), keyed like `link`.
    pub cone_split: BTreeMap<(usize, usize), Vec<cone::ConeSplit>>,
    /// Link binaries b_con(i→j), per step, keyed by `(transmitter, receiver)`.
    pub link: BTreeMap<(usize, usize), Vec<VarId>>,
    /// Target visit binaries b_tar, `[e][k]` (`None` where a visit is impossible and no column exists).
    pub target: Vec<Vec<Option<VarId>>>,
    /// Mission horizon N.
    pub horizon: Option<VarId>,
    /// A receding-horizon window's binary q_m, "the window visits every target it aims at"
    /// (created by [`window::WindowTargets`]; `None` in every other formulation).
    pub all_visited: Option<VarId>,
    /// |a|, `[i][k]` (cost auxiliaries; `None` for the static base).
    pub accel_abs: Vec<Vec<Option<VarId>>>,
    /// |Δψ̄|, `[i][k]` (cost auxiliaries; `None` where the heading cannot change).
    pub dpsi_abs: Vec<Vec<Option<VarId>>>,
    /// Leads ℓ = (T/2)·ξ(k)·(cos ψ(k), sin ψ(k)) as `(x, y)`, `[i][k]` for k in 0..N̄: r(k) + ℓ(k) is
    /// the middle Bézier control point of step k (created by `dynamics` when
    /// [`FormulationOptions::needs_leads`], see [`segments`]; empty otherwise).
    pub lead: Vec<Vec<(VarId, VarId)>>,
}

impl Variables {
    /// The link binary of `i → j` at step `k`, if the link can exist.
    pub fn link_var(&self, i: usize, j: usize, k: usize) -> Option<VarId> {
        self.link.get(&(i, j)).and_then(|v| v.get(k)).copied()
    }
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
    /// The families it was built with (they decode and encode plans).
    pub families: FamilySet,
}

impl Formulation {
    /// Model statistics per family (variables by kind, rows, nonzeros, big-M rows).
    pub fn statistics(&self) -> ModelStatistics {
        self.model.statistics()
    }
}

/// Formulates `scenario` with the built-in families ([`FamilySet::builtin`]).
pub fn formulate(
    scenario: &Scenario,
    options: &FormulationOptions,
) -> Result<Formulation, FormulationError> {
    FamilySet::builtin().formulate(scenario, options)
}

/// Formulates `scenario` with the built-in families after the size guard
/// ([`FamilySet::formulate_within`]): a model whose estimated size exceeds `limit` is refused
/// with [`FormulationError::TooLarge`] before it is built.
pub fn formulate_within(
    scenario: &Scenario,
    options: &FormulationOptions,
    limit: &ModelSizeLimit,
) -> Result<Formulation, FormulationError> {
    FamilySet::builtin().formulate_within(scenario, options, limit)
}

/// Formulates `scenario` with the families of `families` (built-in ones replaced, removed or
/// extended, see [`FamilySet`]); the same as [`FamilySet::formulate`].
pub fn formulate_with(
    scenario: &Scenario,
    options: &FormulationOptions,
    families: &FamilySet,
) -> Result<Formulation, FormulationError> {
    families.formulate(scenario, options)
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

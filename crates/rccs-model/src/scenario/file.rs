//! Raw serde types of the scenario TOML format: what the file says, with source spans, before
//! any validation (degrees, unchecked numbers, optional fields).
//!
//! Every table denies unknown keys, so a typo such as `realys` is an error that names the key
//! and lists the expected ones. Every field is optional at this level (a missing required field
//! is reported by validation with its dotted path); missing optional fields take the paper's
//! values ([`Params::default`](super::Params::default)). Values are wrapped in
//! [`toml::Spanned`] so validation errors can report the line.

use serde::{Deserialize, Serialize};
use toml::Spanned;

use super::ScenarioError;
use crate::formulation::cone::ConeEncoding;
use crate::formulation::{
    ChainMode, CollisionEncoding, DynamicsEncoding, HeadingBinaries, HeadingEncoding, LinkWindow,
    LosEncoding, NoFacingEncoding,
};

/// A whole scenario file, as written (the format: `docs/design.md`, "Scenario file (TOML)";
/// [`PAPER_4X3_TOML`](super::PAPER_4X3_TOML) shows every table and key).
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Scenario name; defaults to the origin's file stem.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<Spanned<String>>,
    /// The operation area A (required).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub region: Option<Spanned<RegionFile>>,
    /// Planner and robot parameters; every missing entry takes the paper's value.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub params: Option<Spanned<ParamsFile>>,
    /// The static base (required).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub base: Option<Spanned<BaseFile>>,
    /// The relays, in chain order at k = 0 (zero or more).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub relays: Vec<Spanned<AgentFile>>,
    /// The leader (required).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub leader: Option<Spanned<AgentFile>>,
    /// Convex obstacles (zero or more).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub obstacles: Vec<Spanned<PolygonFile>>,
    /// Convex targets the leader's centre must enter (at least one).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub targets: Vec<Spanned<PolygonFile>>,
    /// The formulation the scenario is meant to be solved with (optional; `rccs` uses it unless a
    /// formulation flag overrides an entry).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub formulation: Option<Spanned<FormulationFile>>,
}

/// `[formulation]`: [`FormulationOptions`](crate::formulation::FormulationOptions) in a scenario
/// file; every entry optional, a missing one takes the default encoding.
///
/// ```toml
/// [formulation]
/// los = "faces"             # separating_lines | faces | "sampled:N" | { sampled = { points = N } }
/// chain = "fixed"           # free | fixed
/// heading = "adjacency"     # wrap | adjacency
/// no_facing = "compact"     # compact | paper
/// collision = "segments"    # segments | segment_lines | samples
/// links = "rotation"        # rotation | samples
/// ```
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct FormulationFile {
    /// Line-of-sight encoding (default `separating_lines`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub los: Option<Spanned<LosEncoding>>,
    /// No-facing encoding (default `compact`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub no_facing: Option<Spanned<NoFacingEncoding>>,
    /// Free or fixed chain (default `free`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub chain: Option<Spanned<ChainMode>>,
    /// Heading-increment encoding (default `wrap`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heading: Option<Spanned<HeadingEncoding>>,
    /// Collision rows (default `segments`: safe between the samples).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub collision: Option<Spanned<CollisionEncoding>>,
    /// When the links must hold (default `rotation`: at kT and at kT + Δt).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub links: Option<Spanned<LinkWindow>>,
    /// Position-update encoding (default `big_m`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dynamics: Option<Spanned<DynamicsEncoding>>,
    /// Light-cone encoding (default `big_m`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cone: Option<Spanned<ConeEncoding>>,
    /// Heading binaries (default `one_hot`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heading_binaries: Option<Spanned<HeadingBinaries>>,
    /// Reach bounds (default `false`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reach_bounds: Option<Spanned<bool>>,
}

/// `[region]`: an axis-aligned box.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RegionFile {
    /// Lower-left corner `[x, y]` (required).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min: Option<Spanned<[f64; 2]>>,
    /// Upper-right corner `[x, y]` (required).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max: Option<Spanned<[f64; 2]>>,
}

/// `[params]`: every entry optional, defaults are the paper's Section IV values.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ParamsFile {
    /// T (s) (default 4.0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sampling_period: Option<Spanned<f64>>,
    /// N̄, the maximum horizon in steps (default 8).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_horizon: Option<Spanned<i64>>,
    /// n_ψ, the number of grid headings (default 12: a 30° grid).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub orientations: Option<Spanned<i64>>,
    /// n_s, the sides of the light-cone polytope (default 6).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cone_sides: Option<Spanned<i64>>,
    /// θ in degrees (default 60).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cone_aperture_deg: Option<Spanned<f64>>,
    /// h (m) (default 2.8).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cone_range: Option<Spanned<f64>>,
    /// `[ξ_min, ξ_max]` (m/s) (default `[0.0, 0.22]`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed: Option<Spanned<[f64; 2]>>,
    /// `[a_min, a_max]` (m/s²) (default `[-0.1, 0.1]`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub accel: Option<Spanned<[f64; 2]>>,
    /// `[Δψ_min, Δψ_max]` in degrees (default `[-60, 60]`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heading_step_deg: Option<Spanned<[f64; 2]>>,
    /// Δt (s) (default 1.0); cones shrink by d = ξ_max·Δt.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotation_delay: Option<Spanned<f64>>,
    /// ε (m) (default 0.08).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub safety_margin: Option<Spanned<f64>>,
    /// Side of the square body (m) (default 0.178).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub robot_size: Option<Spanned<f64>>,
    /// γ_a (default 0.1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gamma_accel: Option<Spanned<f64>>,
    /// γ_Δψ per radian (default 0.1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gamma_heading: Option<Spanned<f64>>,
}

/// `[base]`: the static base.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct BaseFile {
    /// Centre `[x, y]` (required).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub position: Option<Spanned<[f64; 2]>>,
    /// Heading in degrees, on the orientation grid (default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heading_deg: Option<Spanned<f64>>,
    /// Whether the base may turn in place (default `true`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotates: Option<Spanned<bool>>,
}

/// `[[relays]]` and `[leader]`: a mobile robot's initial pose.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct AgentFile {
    /// Centre `[x, y]` (required).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub position: Option<Spanned<[f64; 2]>>,
    /// Heading in degrees, on the orientation grid (default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heading_deg: Option<Spanned<f64>>,
}

/// `[[obstacles]]` and `[[targets]]`: a convex polygon, given by exactly one of two forms.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct PolygonFile {
    /// `box = [xmin, ymin, xmax, ymax]`.
    #[serde(rename = "box", default, skip_serializing_if = "Option::is_none")]
    pub bbox: Option<Spanned<[f64; 4]>>,
    /// `vertices = [[x, y], ...]`, counter-clockwise, strictly convex.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vertices: Option<Spanned<Vec<[f64; 2]>>>,
}

impl ScenarioFile {
    /// Parses TOML text into the raw file structure (no validation beyond the TOML shape).
    ///
    /// `origin` labels the text in error messages (usually the file name). A syntax error, an
    /// unknown key or a value of the wrong type gives [`ScenarioError::Parse`] with the line,
    /// the column and, when it can be located, the dotted path of the offending key.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<ScenarioFile, ScenarioError> {
        toml::from_str::<ScenarioFile>(text)
            .map_err(|e| super::validate::parse_error(&e, text, origin))
    }

    /// Writes the file structure back as TOML (spans are ignored).
    pub fn to_toml_string(&self) -> Result<String, toml::ser::Error> {
        toml::to_string(self)
    }
}

/// Wraps a value in a [`Spanned`] with an empty span (for files built in code).
pub fn unspanned<T>(value: T) -> Spanned<T> {
    Spanned::new(0..0, value)
}

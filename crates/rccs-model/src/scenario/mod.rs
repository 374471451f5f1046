//! Scenario files: the TOML format, parsed and validated into a [`Scenario`] whose invariants
//! later code can trust.
//!
//! The format is described in `docs/design.md` ("Scenario file (TOML)") and shown in full by
//! [`PAPER_4X3_TOML`] (every table and key, with units): metres, seconds and degrees in the file; inside a [`Scenario`] everything is SI and **radians**. Parsing goes in
//! two stages:
//!
//! 1. [`ScenarioFile`] (module [`mod@file`]): the raw serde types, every table with
//!    `deny_unknown_fields`, every value wrapped in [`toml::Spanned`] so errors know their line;
//! 2. validation (module `validate`): every number finite and in range, boxes and polygons
//!    well formed, headings on the grid, robots inside the free region and clear of obstacles
//!    and of each other, every target reachable in principle, the light cone still non-empty
//!    after the rotation shrink, and the initial chain base → relays → leader connected at
//!    k = 0.
//!
//! Every failure is a [`ScenarioError`] naming the field (dotted path with indices) and, where
//! the file gives one, the line. Nothing here panics on user data.
//!
//! ```
//! use rccs_model::scenario::Scenario;
//! let paper = Scenario::paper_4x3();
//! assert_eq!(paper.n_agents(), 4);
//! assert!((paper.shrink_distance() - 0.22).abs() < 1e-12);
//! assert!((paper.body_side() - 0.338).abs() < 1e-12);
//! ```

pub mod error;
pub mod file;
pub mod generate;
pub mod links;
mod validate;

use std::f64::consts::PI;
use std::ops::Range;
use std::path::Path;

use serde::Serialize;

use crate::formulation::FormulationOptions;
use crate::geometry::{padded_square, serde_vec2, ConvexPolygon, LightCone, Vec2};

pub use crate::toml_error::toml_key_path_at;
pub use error::ScenarioError;
pub use file::{
    AgentFile, BaseFile, FormulationFile, ParamsFile, PolygonFile, RegionFile, ScenarioFile,
};

/// The paper's mission (`scenarios/paper_4x3.toml`, kept identical to this text by a test): the
/// reference example of the format, every table and key with its unit and default.
pub const PAPER_4X3_TOML: &str = r#"name = "paper-4x3"
[region]                       # operation area A (axis-aligned box)
min = [0.0, 0.0]
max = [4.0, 3.0]
[params]                       # defaults = the paper's Section IV values
sampling_period = 4.0          # T [s]
max_horizon = 8                # N̄ (steps)
orientations = 12              # n_ψ (30° grid)
cone_sides = 6                 # n_s (polytope sides of the light cone)
cone_aperture_deg = 60.0       # θ
cone_range = 2.8               # h [m]
speed = [0.0, 0.22]            # [ξ_min, ξ_max] [m/s]
accel = [-0.1, 0.1]            # [a_min, a_max] [m/s²] (not given by the paper; this is the default)
heading_step_deg = [-60.0, 60.0]   # [Δψ_min, Δψ_max]
rotation_delay = 1.0           # Δt [s]; cones shrink by d = ξ_max·Δt
safety_margin = 0.08           # ε [m], added to every polytope
robot_size = 0.178             # side of the square body [m]
gamma_accel = 0.1              # γ_a
gamma_heading = 0.1            # γ_Δψ (per radian)
[base]
position = [0.3, 2.2]
heading_deg = 0.0              # must lie on the orientation grid
rotates = true                 # static base may turn in place (false: heading fixed)
[[relays]]                     # 0..n relays, in chain order at k = 0
position = [0.9, 2.2]
heading_deg = 0.0
[[relays]]
position = [1.5, 2.2]
heading_deg = 0.0
[leader]
position = [2.1, 2.2]
heading_deg = 0.0
[[obstacles]]                  # convex polygons: box = [xmin, ymin, xmax, ymax] or vertices = [[x, y], ...] (counter-clockwise)
box = [1.4, 0.0, 1.7, 1.3]
[[obstacles]]
box = [2.6, 1.7, 2.9, 3.0]
[[targets]]                    # convex polygons, same two forms; the leader's centre must enter each
box = [2.0, 0.2, 2.4, 0.6]
[[targets]]
box = [3.3, 2.3, 3.7, 2.7]
"#;

/// The operation area A: an axis-aligned box with `min < max` on both axes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Region {
    /// Lower-left corner (m).
    #[serde(with = "serde_vec2")]
    pub min: Vec2,
    /// Upper-right corner (m).
    #[serde(with = "serde_vec2")]
    pub max: Vec2,
}

impl Region {
    /// Width (x extent) (m).
    pub fn width(&self) -> f64 {
        self.max.x - self.min.x
    }

    /// Height (y extent) (m).
    pub fn height(&self) -> f64 {
        self.max.y - self.min.y
    }

    /// Whether `p` lies in the closed box grown by `tol` on every side.
    pub fn contains(&self, p: Vec2, tol: f64) -> bool {
        p.x >= self.min.x - tol
            && p.x <= self.max.x + tol
            && p.y >= self.min.y - tol
            && p.y <= self.max.y + tol
    }

    /// The box shrunk by `margin` on every side (it may come out empty or inverted).
    pub fn shrunk(&self, margin: f64) -> Region {
        let m = Vec2::new(margin, margin);
        Region {
            min: self.min + m,
            max: self.max - m,
        }
    }

    /// Whether the box has a positive area (`min < max` on both axes).
    pub fn is_proper(&self) -> bool {
        self.min.x < self.max.x && self.min.y < self.max.y
    }

    /// The box as a polygon; `None` when it has no interior.
    pub fn to_polygon(&self) -> Option<ConvexPolygon> {
        ConvexPolygon::from_box(self.min.x, self.min.y, self.max.x, self.max.y).ok()
    }
}

/// Planner and robot parameters, in SI units and **radians**.
///
/// [`Params::default`] gives the paper's Section IV values (the `[params]` block of
/// [`PAPER_4X3_TOML`]). A validated [`Scenario`] guarantees every invariant listed on the fields.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Params {
    /// T (s), `> 0`.
    pub sampling_period: f64,
    /// N̄ (steps), `1..=10_000`.
    pub max_horizon: usize,
    /// n_ψ, the number of grid headings `2πg/n_ψ`, `1..=3_600`.
    pub orientations: usize,
    /// n_s, the sides of the light-cone polytope, `3..=1_000`; the polytope shrunk by
    /// d = ξ_max·Δt is non-empty for every grid heading.
    pub cone_sides: usize,
    /// θ (rad), in `(0, π)`.
    pub cone_aperture: f64,
    /// h (m), `> 0` and `> ξ_max·Δt`.
    pub cone_range: f64,
    /// ξ_min (m/s), `0 <= speed_min <= speed_max`.
    pub speed_min: f64,
    /// ξ_max (m/s), `> 0`.
    pub speed_max: f64,
    /// a_min (m/s²), `<= 0`.
    pub accel_min: f64,
    /// a_max (m/s²), `>= 0`.
    pub accel_max: f64,
    /// Δψ_min (rad), in `[-π, 0]`.
    pub heading_step_min: f64,
    /// Δψ_max (rad), in `[0, π]`.
    pub heading_step_max: f64,
    /// Δt (s), `>= 0`.
    pub rotation_delay: f64,
    /// ε (m), `>= 0`.
    pub safety_margin: f64,
    /// Side of the square robot body (m), `> 0`.
    pub robot_size: f64,
    /// γ_a, `>= 0`.
    pub gamma_accel: f64,
    /// γ_Δψ (per radian), `>= 0`.
    pub gamma_heading: f64,
}

impl Default for Params {
    /// The paper's values: T = 4 s, N̄ = 8, n_ψ = 12, n_s = 6, θ = 60°, h = 2.8 m,
    /// ξ ∈ [0, 0.22] m/s, a ∈ [-0.1, 0.1] m/s², Δψ ∈ [-60°, 60°], Δt = 1 s, ε = 0.08 m,
    /// body 0.178 m, γ_a = γ_Δψ = 0.1.
    fn default() -> Self {
        Params {
            sampling_period: 4.0,
            max_horizon: 8,
            orientations: 12,
            cone_sides: 6,
            cone_aperture: 60.0_f64.to_radians(),
            cone_range: 2.8,
            speed_min: 0.0,
            speed_max: 0.22,
            accel_min: -0.1,
            accel_max: 0.1,
            heading_step_min: (-60.0_f64).to_radians(),
            heading_step_max: 60.0_f64.to_radians(),
            rotation_delay: 1.0,
            safety_margin: 0.08,
            robot_size: 0.178,
            gamma_accel: 0.1,
            gamma_heading: 0.1,
        }
    }
}

/// The role of an agent in the chain.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Role {
    /// The static base (index 0): transmits, never receives, never moves.
    Base,
    /// A relay: receives from one agent and transmits to one agent.
    Relay,
    /// The leader (last index): receives, never transmits; it visits the targets.
    Leader,
}

impl Role {
    /// The lowercase name used in files: `"base"`, `"relay"` or `"leader"`.
    pub fn as_str(&self) -> &'static str {
        match self {
            Role::Base => "base",
            Role::Relay => "relay",
            Role::Leader => "leader",
        }
    }
}

impl std::fmt::Display for Role {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl std::str::FromStr for Role {
    type Err = crate::formulation::ParseOptionError;
    /// `base`, `relay` or `leader`, ignoring case and surrounding blanks.
    ///
    /// ```
    /// use rccs_model::scenario::Role;
    /// assert_eq!("Relay".parse::<Role>(), Ok(Role::Relay));
    /// assert_eq!(Role::Leader.to_string(), "leader");
    /// assert!("rover".parse::<Role>().is_err());
    /// ```
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().as_str() {
            "base" => Ok(Role::Base),
            "relay" => Ok(Role::Relay),
            "leader" => Ok(Role::Leader),
            _ => Err(crate::formulation::ParseOptionError::Unknown {
                what: "role",
                given: s.to_string(),
                expected: "base, relay or leader",
            }),
        }
    }
}

/// One agent's initial state (at k = 0 every robot is at rest).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Agent {
    /// Base, relay or leader.
    pub role: Role,
    /// Centre of the body at k = 0 (m).
    #[serde(with = "serde_vec2")]
    pub position: Vec2,
    /// Grid heading index `g` in `0..orientations`; the heading is `2πg/n_ψ`.
    pub heading_index: usize,
}

/// A validated scenario: SI units and radians, every invariant of the format checked.
///
/// Build it with [`Scenario::from_toml_str`] or [`Scenario::from_file`]. The fields are public
/// for reading; a value built by hand is not validated (the derived helpers assume a validated
/// scenario and document where they would panic otherwise).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Scenario {
    /// The scenario's name (the file's `name`, or the origin's file stem).
    pub name: String,
    /// The operation area A.
    pub region: Region,
    /// Parameters in SI units and radians.
    pub params: Params,
    /// Chain order at k = 0: `[base, relays in file order..., leader]`.
    pub agents: Vec<Agent>,
    /// Whether the static base may turn in place.
    pub base_rotates: bool,
    /// Obstacles as given (not grown), counter-clockwise convex polygons.
    pub obstacles: Vec<ConvexPolygon>,
    /// Targets as given; the leader's centre must enter each.
    pub targets: Vec<ConvexPolygon>,
    /// The file's `[formulation]` table, when it has one (validated; missing entries are the
    /// default encodings). `rccs` formulates with it unless a flag overrides an entry.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub formulation: Option<FormulationOptions>,
}

impl Scenario {
    /// Parses and validates TOML text; `origin` (usually the file name) labels error messages.
    ///
    /// ```
    /// use rccs_model::scenario::{Role, Scenario};
    /// let text = r#"
    /// name = "tiny"
    /// [region]
    /// min = [0.0, 0.0]
    /// max = [3.0, 2.0]
    /// [base]
    /// position = [0.3, 1.0]
    /// [leader]
    /// position = [0.9, 1.0]
    /// [[targets]]
    /// box = [1.6, 0.8, 2.0, 1.2]
    /// "#;
    /// let s = Scenario::from_toml_str(text, "tiny.toml")?;
    /// assert_eq!(s.agents.len(), 2);
    /// assert_eq!(s.agents[1].role, Role::Leader);
    /// assert_eq!(s.params.max_horizon, 8); // the paper's default
    ///
    /// // A typo is an error naming the key, with its line.
    /// let err = Scenario::from_toml_str(&text.replace("[leader]", "[laeder]"), "tiny.toml")
    ///     .unwrap_err();
    /// assert!(err.to_string().contains("unknown field `laeder`"));
    /// assert_eq!(err.line(), Some(8));
    /// # Ok::<(), rccs_model::scenario::ScenarioError>(())
    /// ```
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Scenario, ScenarioError> {
        let file = ScenarioFile::from_toml_str(text, origin)?;
        validate::validate(&file, Some(text), origin)
    }

    /// Reads, parses and validates a scenario file; the path's display form is the origin. A file
    /// over [`crate::files::limits::SCENARIO`] is refused before it is read.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Scenario, ScenarioError> {
        let path = path.as_ref();
        let text = crate::files::read_to_string_capped(path, crate::files::limits::SCENARIO)
            .map_err(|source| ScenarioError::Io {
                path: path.to_path_buf(),
                source,
            })?;
        Scenario::from_toml_str(&text, &path.display().to_string())
    }

    /// Validates an already parsed file. With `source` (the text it was parsed from) errors
    /// carry line numbers; without, they name the field only.
    pub fn from_scenario_file(
        file: &ScenarioFile,
        source: Option<&str>,
        origin: &str,
    ) -> Result<Scenario, ScenarioError> {
        validate::validate(file, source, origin)
    }

    /// The paper's mission ([`PAPER_4X3_TOML`]).
    pub fn paper_4x3() -> Scenario {
        // The text is a constant checked by the unit tests; an error here is a bug of this crate.
        Scenario::from_toml_str(PAPER_4X3_TOML, "paper_4x3.toml")
            .unwrap_or_else(|e| panic!("built-in paper scenario is invalid: {e}"))
    }

    /// Number of agents n_a (base + relays + leader).
    pub fn n_agents(&self) -> usize {
        self.agents.len()
    }

    /// Index of the base (always 0).
    pub fn base_index(&self) -> usize {
        0
    }

    /// Index of the leader (always `n_agents() - 1`).
    pub fn leader_index(&self) -> usize {
        self.agents.len().saturating_sub(1)
    }

    /// Indices of the relays (`1..n_agents() - 1`, possibly empty).
    pub fn relay_indices(&self) -> Range<usize> {
        1..self.leader_index().max(1)
    }

    /// The grid heading `2πg/n_ψ` (rad) of index `g`.
    pub fn heading_angle(&self, g: usize) -> f64 {
        2.0 * PI * g as f64 / self.params.orientations.max(1) as f64
    }

    /// The initial heading of agent `i` (rad).
    ///
    /// # Panics
    /// If `i >= n_agents()`.
    pub fn agent_heading(&self, i: usize) -> f64 {
        self.heading_angle(self.agents[i].heading_index)
    }

    /// A label of agent `i` matching the file's field paths: `base`, `relays[r]`, `leader`.
    pub fn agent_label(&self, i: usize) -> String {
        if i == self.base_index() {
            "base".to_string()
        } else if i == self.leader_index() {
            "leader".to_string()
        } else {
            format!("relays[{}]", i - 1)
        }
    }

    /// The rotation allowance d = ξ_max·Δt by which the light cones shrink (m).
    pub fn shrink_distance(&self) -> f64 {
        self.params.speed_max * self.params.rotation_delay
    }

    /// The side s = robot_size + 2·safety_margin of the padded square body (m).
    pub fn body_side(&self) -> f64 {
        self.params.robot_size + 2.0 * self.params.safety_margin
    }

    /// The padded body: the axis-aligned square of side [`Scenario::body_side`] at the origin.
    ///
    /// # Panics
    /// Only for a hand-built scenario with a non-positive or non-finite body side.
    pub fn padded_body(&self) -> ConvexPolygon {
        padded_square(self.body_side())
            .unwrap_or_else(|e| panic!("scenario not validated: padded body: {e}"))
    }

    /// Every obstacle grown by the padded body (Minkowski sum with the square of side s): a
    /// robot centre outside all of them keeps its padded body clear of every obstacle.
    ///
    /// # Panics
    /// Only for a hand-built scenario with a non-positive or non-finite body side.
    pub fn grown_obstacles(&self) -> Vec<ConvexPolygon> {
        let body = self.padded_body();
        self.obstacles
            .iter()
            .map(|o| o.minkowski_sum(&body))
            .collect()
    }

    /// The region shrunk by s/2 on every side: where a robot centre may be.
    pub fn free_region(&self) -> Region {
        self.region.shrunk(self.body_side() / 2.0)
    }

    /// The light cone (θ, h, n_s) of every transmitter.
    ///
    /// # Panics
    /// Only for a hand-built scenario with invalid cone parameters.
    pub fn light_cone(&self) -> LightCone {
        let p = &self.params;
        LightCone::new(p.cone_aperture, p.cone_range, p.cone_sides)
            .unwrap_or_else(|e| panic!("scenario not validated: light cone: {e}"))
    }

    /// The formulation options the file asks for ([`Scenario::formulation`]), else the defaults.
    pub fn formulation_options(&self) -> FormulationOptions {
        self.formulation.unwrap_or_default()
    }

    /// The largest displacement of one step, ξ_max·T (m).
    pub fn max_step_displacement(&self) -> f64 {
        self.params.speed_max * self.params.sampling_period
    }

    /// The time of step `k` (s) (`k·T`).
    pub fn time_of_step(&self, k: usize) -> f64 {
        k as f64 * self.params.sampling_period
    }

    /// The same mission with N̄ = `steps`. A plan that runs past the scenario's N̄ (a
    /// receding-horizon plan allowed more steps than the one-shot MILP has, see
    /// `rccs::pipeline::receding`) is verified against this scenario, so that every step it has is
    /// checked. A larger N̄ keeps every invariant of a validated scenario.
    ///
    /// ```
    /// use rccs_model::scenario::Scenario;
    /// let longer = Scenario::paper_4x3().with_max_horizon(12);
    /// assert_eq!(longer.params.max_horizon, 12);
    /// ```
    pub fn with_max_horizon(&self, steps: usize) -> Scenario {
        let mut s = self.clone();
        s.params.max_horizon = steps;
        s
    }

    /// Writes the scenario back as a TOML scenario file (degrees in the file) that parses to an
    /// equal scenario up to degree/radian rounding.
    pub fn to_toml_string(&self) -> Result<String, toml::ser::Error> {
        validate::to_file(self).to_toml_string()
    }
}

#[cfg(test)]
mod tests;

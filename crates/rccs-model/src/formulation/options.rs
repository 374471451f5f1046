//! [`FormulationOptions`] and its encoding choices, each with one parser (`FromStr`, also used by
//! serde and by the `rccs` command line) and one spelling (`Display`, also serde's).
//!
//! | option | choices |
//! |---|---|
//! | `los` ([`LosEncoding`]) | `separating_lines` (default), `faces`, `sampled:N` |
//! | `no_facing` ([`NoFacingEncoding`]) | `compact` (default), `paper` |
//! | `chain` ([`ChainMode`]) | `free` (default), `fixed` |
//! | `heading` ([`HeadingEncoding`]) | `wrap` (default), `adjacency`, `flow` |
//! | `dynamics` ([`DynamicsEncoding`]) | `big_m` (default), `hull` |
//! | `cone` ([`ConeEncoding`]) | `big_m` (default), `hull` |
//! | `heading_binaries` ([`HeadingBinaries`]) | `one_hot` (default), `log` |
//! | `reach_bounds` (bool) | `false` (default), `true` |
//! | `collision` ([`CollisionEncoding`]) | `segments` (default), `segment_lines`, `samples` |
//! | `links` ([`LinkWindow`]) | `rotation` (default), `samples` |
//!
//! Parsing ignores surrounding blanks and case; in a line-of-sight or collision name `-` may stand
//! for `_` (`separating-lines`, `segment-lines`). An unknown name is an error that lists the valid choices.
//!
//! ```
//! use rccs_model::formulation::{ChainMode, LosEncoding};
//! assert_eq!("sampled:3".parse::<LosEncoding>(), Ok(LosEncoding::Sampled { points: 3 }));
//! assert_eq!(LosEncoding::Sampled { points: 3 }.to_string(), "sampled:3");
//! assert_eq!("Fixed".parse::<ChainMode>(), Ok(ChainMode::Fixed));
//! let err = "loose".parse::<ChainMode>().unwrap_err();
//! assert_eq!(err.to_string(), "unknown chain mode 'loose' (expected free or fixed)");
//! ```

use std::fmt;
use std::str::FromStr;

use serde::de::{self, MapAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize};

use super::cone::ConeEncoding;
use super::{DynamicsEncoding, FormulationError, HeadingBinaries};

/// A formulation choice that could not be parsed; the message lists the valid choices.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ParseOptionError {
    /// Not one of the names.
    #[error("unknown {what} '{given}' (expected {expected})")]
    Unknown {
        /// What was being parsed (`chain mode`, `line-of-sight encoding`, …).
        what: &'static str,
        /// The text given.
        given: String,
        /// The valid choices, as a sentence (`free or fixed`).
        expected: &'static str,
    },
    /// `sampled:N` with an `N` that is not an integer >= 1.
    #[error("'{given}': {why}")]
    SampledPoints {
        /// The text given.
        given: String,
        /// What is wrong with the number.
        why: &'static str,
    },
}

/// `Deserialize` through `FromStr`: the same spellings and messages in files as on the command line.
macro_rules! deserialize_from_str {
    ($ty:ty, $expecting:literal) => {
        impl<'de> Deserialize<'de> for $ty {
            fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                struct V;
                impl Visitor<'_> for V {
                    type Value = $ty;
                    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                        f.write_str($expecting)
                    }
                    fn visit_str<E: de::Error>(self, s: &str) -> Result<$ty, E> {
                        s.parse().map_err(E::custom)
                    }
                }
                d.deserialize_str(V)
            }
        }
    };
}

/// `Display` as the lower-case name, which `FromStr` and serde read back.
macro_rules! display_as_str {
    ($ty:ty) => {
        impl fmt::Display for $ty {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.as_str())
            }
        }
    };
}

/// How line of sight is encoded (see [`los`](super::los)).
///
/// Written `separating_lines`, `faces` or `sampled:N`; serde reads these names or the table form
/// `{ sampled = { points = N } }`, and writes the table form for `sampled`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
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

impl fmt::Display for LosEncoding {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LosEncoding::SeparatingLines => f.write_str("separating_lines"),
            LosEncoding::Faces => f.write_str("faces"),
            LosEncoding::Sampled { points } => write!(f, "sampled:{points}"),
        }
    }
}

impl FromStr for LosEncoding {
    type Err = ParseOptionError;
    /// `separating_lines`, `faces` or `sampled:N` with N ≥ 1.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let t = s.trim().to_ascii_lowercase().replace('-', "_");
        match t.as_str() {
            "separating_lines" => Ok(LosEncoding::SeparatingLines),
            "faces" => Ok(LosEncoding::Faces),
            _ => match t.strip_prefix("sampled:") {
                Some(n) => match n.trim().parse::<usize>() {
                    Ok(0) => Err(ParseOptionError::SampledPoints {
                        given: s.to_string(),
                        why: "sampled needs at least 1 point",
                    }),
                    Ok(points) => Ok(LosEncoding::Sampled { points }),
                    Err(_) => Err(ParseOptionError::SampledPoints {
                        given: s.to_string(),
                        why: "the number of points after 'sampled:' must be an integer >= 1",
                    }),
                },
                None => Err(ParseOptionError::Unknown {
                    what: "line-of-sight encoding",
                    given: s.to_string(),
                    expected: "separating_lines, faces or sampled:N",
                }),
            },
        }
    }
}

impl<'de> Deserialize<'de> for LosEncoding {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        /// The table form's inner table `{ points = N }`.
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Sampled {
            points: usize,
        }
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = LosEncoding;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(
                    "a line-of-sight encoding: separating_lines, faces, sampled:N or { sampled = { points = N } }",
                )
            }
            fn visit_str<E: de::Error>(self, s: &str) -> Result<LosEncoding, E> {
                s.parse().map_err(E::custom)
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<LosEncoding, A::Error> {
                let key: String = map
                    .next_key()?
                    .ok_or_else(|| de::Error::custom("expected `sampled = { points = N }`"))?;
                if key != "sampled" {
                    return Err(de::Error::unknown_variant(&key, &["sampled"]));
                }
                let Sampled { points } = map.next_value()?;
                if let Some(extra) = map.next_key::<String>()? {
                    return Err(de::Error::custom(format!(
                        "a line-of-sight table has one key, `sampled`; found `{extra}` as well"
                    )));
                }
                Ok(LosEncoding::Sampled { points })
            }
        }
        d.deserialize_any(V)
    }
}

/// How the no-facing rule is encoded (see [`facing`](super::facing)): `compact` or `paper`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum NoFacingEncoding {
    /// n_s binaries per pair and step; the receiver's heading is selected through its b_ori (default).
    #[default]
    Compact,
    /// The paper's `const:front_1/2`: n_s binaries per pair, step and heading.
    Paper,
}

impl NoFacingEncoding {
    /// The name `FromStr` accepts and `Display` prints.
    pub fn as_str(self) -> &'static str {
        match self {
            NoFacingEncoding::Compact => "compact",
            NoFacingEncoding::Paper => "paper",
        }
    }
}

impl FromStr for NoFacingEncoding {
    type Err = ParseOptionError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().as_str() {
            "compact" => Ok(NoFacingEncoding::Compact),
            "paper" => Ok(NoFacingEncoding::Paper),
            _ => Err(ParseOptionError::Unknown {
                what: "no-facing encoding",
                given: s.to_string(),
                expected: "compact or paper",
            }),
        }
    }
}

display_as_str!(NoFacingEncoding);
deserialize_from_str!(NoFacingEncoding, "a no-facing encoding: compact or paper");

/// Which links the chain may use (see [`chain`](super::chain)): `free` or `fixed`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ChainMode {
    /// The paper's degree rules: any chain at any step (default).
    #[default]
    Free,
    /// The file order of the relays is the chain at every step (a restriction: fewer binaries).
    Fixed,
}

impl ChainMode {
    /// The name `FromStr` accepts and `Display` prints.
    pub fn as_str(self) -> &'static str {
        match self {
            ChainMode::Free => "free",
            ChainMode::Fixed => "fixed",
        }
    }
}

impl FromStr for ChainMode {
    type Err = ParseOptionError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().as_str() {
            "free" => Ok(ChainMode::Free),
            "fixed" => Ok(ChainMode::Fixed),
            _ => Err(ParseOptionError::Unknown {
                what: "chain mode",
                given: s.to_string(),
                expected: "free or fixed",
            }),
        }
    }
}

display_as_str!(ChainMode);
deserialize_from_str!(ChainMode, "a chain mode: free or fixed");

/// How heading increments are encoded (see [`heading`](super::heading)): `wrap`, `adjacency` or
/// `flow`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum HeadingEncoding {
    /// The paper's `const:disc_1`–`const:ori_increment2`: ψ = Ψᵀb, wrap binaries, bounds on Δψ̄ (default).
    #[default]
    Wrap,
    /// Tighter: transitions as adjacency on the one-hot headings,
    /// `b_ori(k+1, g') ≤ Σ_{g within the increment bounds of g'} b_ori(k, g)`, and |Δψ̄| from the
    /// active pair (`τ ≥ |Δψ̄(g,g')|·(b_ori(k,g) + b_ori(k+1,g') − 1)`); no wrap binaries.
    Adjacency,
    /// Ideal: the heading sequence as a network flow, one continuous z(k,g,g') ≥ 0 per allowed
    /// transition with `Σ_g' z(k,g,g') = b_ori(k,g)`, `Σ_g z(k,g,g') = b_ori(k+1,g')`, and
    /// |Δψ̄| = Σ |Δψ̄(g,g')|·z(k,g,g'); no wrap binaries. With `dynamics = "hull"` and the
    /// visit-schedule split of strategy horizon it proves the paper mission's optimum
    /// (docs/formulations.md); `scenarios/paper_4x3.toml` asks for both in its `[formulation]`.
    Flow,
}

impl HeadingEncoding {
    /// The name `FromStr` accepts and `Display` prints.
    pub fn as_str(self) -> &'static str {
        match self {
            HeadingEncoding::Wrap => "wrap",
            HeadingEncoding::Adjacency => "adjacency",
            HeadingEncoding::Flow => "flow",
        }
    }
}

impl FromStr for HeadingEncoding {
    type Err = ParseOptionError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().as_str() {
            "wrap" => Ok(HeadingEncoding::Wrap),
            "adjacency" => Ok(HeadingEncoding::Adjacency),
            "flow" => Ok(HeadingEncoding::Flow),
            _ => Err(ParseOptionError::Unknown {
                what: "heading encoding",
                given: s.to_string(),
                expected: "wrap, adjacency or flow",
            }),
        }
    }
}

display_as_str!(HeadingEncoding);
deserialize_from_str!(
    HeadingEncoding,
    "a heading encoding: wrap, adjacency or flow"
);

/// How bodies are kept clear of obstacles and of each other (see [`collision`](super::collision)
/// and [`segments`](super::segments)): `segments`, `segment_lines` or `samples`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum CollisionEncoding {
    /// The paper's `eq:freeSpace`: positions at the sample instants kT only. A robot drives up to
    /// ξ_max·T between them, so such plans can cut through thin walls, across corners and through
    /// each other (the verifier's continuous checks reject them).
    Samples,
    /// Safe between the samples (default): both ends of every step's segment beyond one face of
    /// each grown obstacle, and every pair apart over the whole step (see
    /// [`segments`](super::segments)).
    #[default]
    Segments,
    /// Like `segments` with more separating directions per obstacle (the n_ψ grid directions and
    /// the grown obstacle's face normals): safe, fewer segments refused near corners, more binaries.
    SegmentLines,
}

impl CollisionEncoding {
    /// The name `FromStr` accepts and `Display` prints.
    pub fn as_str(self) -> &'static str {
        match self {
            CollisionEncoding::Samples => "samples",
            CollisionEncoding::Segments => "segments",
            CollisionEncoding::SegmentLines => "segment_lines",
        }
    }
}

impl FromStr for CollisionEncoding {
    type Err = ParseOptionError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().replace('-', "_").as_str() {
            "samples" => Ok(CollisionEncoding::Samples),
            "segments" => Ok(CollisionEncoding::Segments),
            "segment_lines" => Ok(CollisionEncoding::SegmentLines),
            _ => Err(ParseOptionError::Unknown {
                what: "collision encoding",
                given: s.to_string(),
                expected: "segments, segment_lines or samples",
            }),
        }
    }
}

display_as_str!(CollisionEncoding);
deserialize_from_str!(
    CollisionEncoding,
    "a collision encoding: segments, segment_lines or samples"
);

/// When the light links must hold (see [`cone`](super::cone), [`los`](super::los),
/// [`facing`](super::facing)): `rotation` or `samples`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum LinkWindow {
    /// The paper's: at the sample instants kT, with the cones shrunk by d = ξ_max·Δt for the
    /// receiver's motion during the rotation window. The transmitter moves too, so a link can fail
    /// at kT + Δt (the verifier's continuous checks reject such plans).
    Samples,
    /// Also at kT + Δt, after the rotation window (default): the receiver in the transmitter's
    /// unshrunk cone polytope and the line of sight beyond the link's separating line, at the
    /// positions reached at kT + Δt (exact through the step's Bézier lead, see
    /// [`segments`](super::segments)), and the no-facing side with the margin of both robots'
    /// motion in the window ([`window_margin`](super::facing::window_margin)), all with the
    /// headings ψ(k).
    #[default]
    Rotation,
}

impl LinkWindow {
    /// The name `FromStr` accepts and `Display` prints.
    pub fn as_str(self) -> &'static str {
        match self {
            LinkWindow::Samples => "samples",
            LinkWindow::Rotation => "rotation",
        }
    }
}

impl FromStr for LinkWindow {
    type Err = ParseOptionError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().as_str() {
            "samples" => Ok(LinkWindow::Samples),
            "rotation" => Ok(LinkWindow::Rotation),
            _ => Err(ParseOptionError::Unknown {
                what: "link window",
                given: s.to_string(),
                expected: "rotation or samples",
            }),
        }
    }
}

display_as_str!(LinkWindow);
deserialize_from_str!(LinkWindow, "a link window: rotation or samples");

/// Options of the formulation; serde so a scenario file may carry them in a `[formulation]` table.
///
/// `Display` is a short description: `los separating_lines, chain free, heading wrap, no-facing
/// compact, collision segments, links rotation, dynamics big_m, cone big_m, heading binaries
/// one_hot` (`, reach bounds` appended when they are on).
///
/// ```
/// use rccs_model::formulation::{FormulationOptions, LosEncoding};
/// let o: FormulationOptions = toml::from_str("los = { sampled = { points = 3 } }\nchain = \"fixed\"").unwrap();
/// assert_eq!(o.los, LosEncoding::Sampled { points: 3 });
/// o.validate().unwrap();
/// let same: FormulationOptions = toml::from_str("los = \"sampled:3\"\nchain = \"fixed\"").unwrap();
/// assert_eq!(o, same);
/// assert_eq!(o.to_string(), "los sampled:3, chain fixed, heading wrap, no-facing compact, collision segments, links rotation, dynamics big_m, cone big_m, heading binaries one_hot");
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
    /// Collision rows: safe between the samples (default) or at the samples only.
    pub collision: CollisionEncoding,
    /// When the links must hold: at kT and at kT + Δt (default), or at kT only.
    pub links: LinkWindow,
    /// Position-update encoding (see [`dynamics`](super::dynamics)).
    pub dynamics: DynamicsEncoding,
    /// Light-cone encoding (see [`cone`](super::cone)).
    pub cone: ConeEncoding,
    /// One-hot or logarithmic heading binaries (see [`dynamics`](super::dynamics)).
    pub heading_binaries: HeadingBinaries,
    /// Bound positions, speeds and displacements by what a robot can reach by each step from its
    /// initial speed (valid bounds: no plan is cut; they shrink the big-M constants of early
    /// steps).
    pub reach_bounds: bool,
}

impl FormulationOptions {
    /// Whether these options need the leads of every step
    /// ([`Variables::lead`](super::Variables::lead)): the rows that hold between the samples and
    /// those at kT + Δt use them.
    pub fn needs_leads(&self) -> bool {
        self.collision != CollisionEncoding::Samples || self.links == LinkWindow::Rotation
    }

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

impl fmt::Display for FormulationOptions {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "los {}, chain {}, heading {}, no-facing {}, collision {}, links {}, dynamics {}, cone {}, \
             heading binaries {}",
            self.los,
            self.chain,
            self.heading,
            self.no_facing,
            self.collision,
            self.links,
            self.dynamics,
            self.cone,
            self.heading_binaries
        )?;
        if self.reach_bounds {
            f.write_str(", reach bounds")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_choice_round_trips_through_its_name() {
        for los in [
            LosEncoding::SeparatingLines,
            LosEncoding::Faces,
            LosEncoding::Sampled { points: 7 },
        ] {
            assert_eq!(los.to_string().parse::<LosEncoding>(), Ok(los));
        }
        for c in [ChainMode::Free, ChainMode::Fixed] {
            assert_eq!(c.to_string().parse::<ChainMode>(), Ok(c));
        }
        for h in [
            HeadingEncoding::Wrap,
            HeadingEncoding::Adjacency,
            HeadingEncoding::Flow,
        ] {
            assert_eq!(h.to_string().parse::<HeadingEncoding>(), Ok(h));
        }
        for n in [NoFacingEncoding::Compact, NoFacingEncoding::Paper] {
            assert_eq!(n.to_string().parse::<NoFacingEncoding>(), Ok(n));
        }
        for c in [
            CollisionEncoding::Samples,
            CollisionEncoding::Segments,
            CollisionEncoding::SegmentLines,
        ] {
            assert_eq!(c.to_string().parse::<CollisionEncoding>(), Ok(c));
        }
        for w in [LinkWindow::Samples, LinkWindow::Rotation] {
            assert_eq!(w.to_string().parse::<LinkWindow>(), Ok(w));
        }
        assert_eq!("Segment-Lines".parse(), Ok(CollisionEncoding::SegmentLines));
        assert_eq!(
            "swept"
                .parse::<CollisionEncoding>()
                .unwrap_err()
                .to_string(),
            "unknown collision encoding 'swept' (expected segments, segment_lines or samples)"
        );
        let o: FormulationOptions =
            toml::from_str("collision = \"samples\"\nlinks = \"samples\"").unwrap();
        assert_eq!(
            (o.collision, o.links),
            (CollisionEncoding::Samples, LinkWindow::Samples)
        );
        assert!(!o.needs_leads());
        assert!(FormulationOptions::default().needs_leads());
    }

    #[test]
    fn spellings_and_errors() {
        assert_eq!("faces".parse(), Ok(LosEncoding::Faces));
        assert_eq!(
            " Separating-Lines ".parse(),
            Ok(LosEncoding::SeparatingLines)
        );
        assert_eq!("sampled: 3".parse(), Ok(LosEncoding::Sampled { points: 3 }));
        assert_eq!(
            "sampled:0".parse::<LosEncoding>().unwrap_err().to_string(),
            "'sampled:0': sampled needs at least 1 point"
        );
        assert_eq!(
            "sampled:x".parse::<LosEncoding>().unwrap_err().to_string(),
            "'sampled:x': the number of points after 'sampled:' must be an integer >= 1"
        );
        assert_eq!(
            "rays".parse::<LosEncoding>().unwrap_err().to_string(),
            "unknown line-of-sight encoding 'rays' (expected separating_lines, faces or sampled:N)"
        );
        assert_eq!(
            "north".parse::<HeadingEncoding>().unwrap_err().to_string(),
            "unknown heading encoding 'north' (expected wrap, adjacency or flow)"
        );
        assert_eq!(
            "front".parse::<NoFacingEncoding>().unwrap_err().to_string(),
            "unknown no-facing encoding 'front' (expected compact or paper)"
        );
        assert_eq!(" PAPER".parse(), Ok(NoFacingEncoding::Paper));
    }

    #[test]
    fn serde_reads_names_and_tables_and_writes_what_it_reads() {
        let o: FormulationOptions =
            toml::from_str("los = \"faces\"\nno_facing = \"paper\"\nheading = \"adjacency\"")
                .unwrap();
        assert_eq!(o.los, LosEncoding::Faces);
        assert_eq!(o.no_facing, NoFacingEncoding::Paper);
        assert_eq!(o.heading, HeadingEncoding::Adjacency);
        for o in [
            o,
            FormulationOptions {
                los: LosEncoding::Sampled { points: 2 },
                chain: ChainMode::Fixed,
                ..FormulationOptions::default()
            },
        ] {
            let text = toml::to_string(&o).unwrap();
            assert_eq!(toml::from_str::<FormulationOptions>(&text).unwrap(), o);
            let json = serde_json::to_string(&o).unwrap();
            assert_eq!(
                serde_json::from_str::<FormulationOptions>(&json).unwrap(),
                o
            );
        }
        let err = toml::from_str::<FormulationOptions>("chain = \"loose\"").unwrap_err();
        assert!(err
            .to_string()
            .contains("unknown chain mode 'loose' (expected free or fixed)"));
        for bad in [
            "los = { sampled = { points = 3, step = 1 } }",
            "los = { sampled = {} }",
            "los = { rays = { points = 3 } }",
            "los = 3",
            "lso = \"faces\"",
        ] {
            assert!(toml::from_str::<FormulationOptions>(bad).is_err(), "{bad}");
        }
    }
}

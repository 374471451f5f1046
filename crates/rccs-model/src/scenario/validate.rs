//! Validation of a parsed [`ScenarioFile`] into a [`Scenario`]: every check of the format, in a
//! fixed order, stopping at the first failure (deterministic), with field paths and lines.
//!
//! Order: `name`, `params` (each entry, then the shrunk light cone), `formulation`, `region`, `base`,
//! `relays[..]`, `leader`, `obstacles[..]`, `targets[..]` (presence and form), the free region,
//! robots inside the free region, clear of (grown) obstacles and of each other, targets
//! reachable in principle, and finally the initial chain base → relays → leader.

use std::ops::Range;

use toml::Spanned;

use super::error::SourceMap;
use super::file::{
    unspanned, AgentFile, BaseFile, FormulationFile, ParamsFile, PolygonFile, RegionFile,
    ScenarioFile,
};
use super::links::{link_validity, LinkEnd};
use super::{Agent, Params, Region, Role, Scenario, ScenarioError};
use crate::formulation::{FormulationOptions, LosEncoding};
use crate::geometry::{padded_square, ConvexPolygon, GeometryError, LightCone, Vec2};
use crate::toml_error::locate;

/// Tolerance (in degrees) of the orientation-grid test of `heading_deg`.
pub(crate) const HEADING_GRID_TOL_DEG: f64 = 1e-9;
/// Geometric tolerance (m) of the start-configuration checks (region, obstacles, overlaps).
const GEOM_TOL: f64 = 1e-9;
/// Largest accepted `max_horizon` (a guard against absurd model sizes).
pub(crate) const MAX_HORIZON_LIMIT: i64 = 10_000;
/// Largest accepted `orientations`.
pub(crate) const MAX_ORIENTATIONS: i64 = 3_600;
/// Largest accepted `cone_sides`: the cone polytopes are built by intersecting every pair of
/// sides (cubic in the sides), so a thousand sides made validation hang for minutes
/// (`docs/robustness.md` has the measurements); 64 approximate the 60° sector far below any
/// robot's size.
pub(crate) const MAX_CONE_SIDES: i64 = 64;

type Res<T> = Result<T, ScenarioError>;

/// A number for messages: at most 6 decimals, trailing zeros removed ([`crate::fmt::num`]).
pub(crate) fn num(x: f64) -> String {
    crate::fmt::num(x, 6)
}

fn point(p: Vec2) -> String {
    format!("({}, {})", num(p.x), num(p.y))
}

// ---------------------------------------------------------------------------------------------
// TOML errors
// ---------------------------------------------------------------------------------------------

/// Converts a TOML deserialisation error into [`ScenarioError::Parse`], located by
/// [`crate::toml_error::locate`].
pub(crate) fn parse_error(e: &toml::de::Error, text: &str, origin: &str) -> ScenarioError {
    let at = locate(e, text);
    ScenarioError::Parse {
        origin: origin.to_string(),
        line: at.line,
        column: at.column,
        field: at.field,
        message: at.message,
    }
}

// ---------------------------------------------------------------------------------------------
// Validation context
// ---------------------------------------------------------------------------------------------

struct Ctx<'a> {
    map: SourceMap<'a>,
    origin: &'a str,
}

impl Ctx<'_> {
    fn line(&self, span: Option<&Range<usize>>) -> Option<usize> {
        span.and_then(|s| self.map.line(s))
    }

    fn err(&self, field: &str, span: Option<&Range<usize>>, message: String) -> ScenarioError {
        ScenarioError::Invalid {
            origin: self.origin.to_string(),
            field: field.to_string(),
            line: self.line(span),
            message,
        }
    }

    fn fail<T>(&self, field: &str, span: Option<&Range<usize>>, message: String) -> Res<T> {
        Err(self.err(field, span, message))
    }

    fn finite(&self, field: &str, span: &Range<usize>, x: f64) -> Res<f64> {
        if x.is_finite() {
            Ok(x)
        } else {
            self.fail(
                field,
                Some(span),
                format!("must be a finite number, got {x}"),
            )
        }
    }

    fn scalar(&self, field: &str, v: &Spanned<f64>) -> Res<f64> {
        self.finite(field, &v.span(), *v.get_ref())
    }

    fn array<const N: usize>(&self, field: &str, v: &Spanned<[f64; N]>) -> Res<[f64; N]> {
        let span = v.span();
        let arr = *v.get_ref();
        for (i, x) in arr.iter().enumerate() {
            self.finite(&format!("{field}[{i}]"), &span, *x)?;
        }
        Ok(arr)
    }

    fn required<'v, T>(
        &self,
        field: &str,
        v: Option<&'v Spanned<T>>,
        parent: Option<&Range<usize>>,
        what: &str,
    ) -> Res<&'v Spanned<T>> {
        match v {
            Some(v) => Ok(v),
            None => self.fail(field, parent, format!("missing: {what}")),
        }
    }
}

/// Source information of one agent, kept for the start-configuration and chain checks.
struct AgentSrc {
    label: String,
    role: Role,
    position: Vec2,
    heading_index: usize,
    position_span: Range<usize>,
}

/// A parsed polygon with the span of its defining value.
struct PolySrc {
    poly: ConvexPolygon,
    span: Range<usize>,
}

/// Validates `file` (parsed from `source`, if given) into a [`Scenario`].
pub(crate) fn validate(file: &ScenarioFile, source: Option<&str>, origin: &str) -> Res<Scenario> {
    let cx = Ctx {
        map: SourceMap::new(source),
        origin,
    };

    // -- name ---------------------------------------------------------------------------------
    let name = match &file.name {
        Some(n) => {
            let s = n.get_ref().trim();
            if s.is_empty() {
                return cx.fail("name", Some(&n.span()), "must not be empty".into());
            }
            s.to_string()
        }
        None => default_name(origin),
    };

    // -- params -------------------------------------------------------------------------------
    let params = validate_params(&cx, file.params.as_ref())?;
    validate_cone(&cx, file.params.as_ref(), &params)?;

    // -- formulation --------------------------------------------------------------------------
    let formulation = validate_formulation(&cx, file.formulation.as_ref())?;

    // -- region -------------------------------------------------------------------------------
    let region = validate_region(&cx, file.region.as_ref())?;

    // -- agents -------------------------------------------------------------------------------
    let mut agents = Vec::with_capacity(file.relays.len() + 2);
    let base = cx.required(
        "base",
        file.base.as_ref(),
        None,
        "the `[base]` table (position, heading_deg, rotates)",
    )?;
    let BaseFile {
        position,
        heading_deg,
        rotates,
    } = base.get_ref();
    agents.push(validate_agent(
        &cx,
        "base",
        Role::Base,
        &base.span(),
        position.as_ref(),
        heading_deg.as_ref(),
        &params,
    )?);
    let base_rotates = rotates.as_ref().is_none_or(|r| *r.get_ref());
    for (r, relay) in file.relays.iter().enumerate() {
        let label = format!("relays[{r}]");
        let AgentFile {
            position,
            heading_deg,
        } = relay.get_ref();
        agents.push(validate_agent(
            &cx,
            &label,
            Role::Relay,
            &relay.span(),
            position.as_ref(),
            heading_deg.as_ref(),
            &params,
        )?);
    }
    let leader = cx.required(
        "leader",
        file.leader.as_ref(),
        None,
        "the `[leader]` table (position, heading_deg)",
    )?;
    let AgentFile {
        position,
        heading_deg,
    } = leader.get_ref();
    agents.push(validate_agent(
        &cx,
        "leader",
        Role::Leader,
        &leader.span(),
        position.as_ref(),
        heading_deg.as_ref(),
        &params,
    )?);

    // -- polygons -----------------------------------------------------------------------------
    let mut obstacles = Vec::with_capacity(file.obstacles.len());
    for (c, o) in file.obstacles.iter().enumerate() {
        obstacles.push(validate_polygon(&cx, &format!("obstacles[{c}]"), o)?);
    }
    if file.targets.is_empty() {
        return cx.fail(
            "targets",
            None,
            "at least one target is required (`[[targets]]` with `box` or `vertices`)".into(),
        );
    }
    let mut targets = Vec::with_capacity(file.targets.len());
    for (e, t) in file.targets.iter().enumerate() {
        targets.push(validate_polygon(&cx, &format!("targets[{e}]"), t)?);
    }

    // -- free region and bodies ---------------------------------------------------------------
    let s = params.robot_size + 2.0 * params.safety_margin;
    let free = region.shrunk(s / 2.0);
    let region_span = file.region.as_ref().map(|r| r.span());
    if !free.is_proper() {
        return cx.fail(
            "region",
            region_span.as_ref(),
            format!(
                "too small for the robot body: width {} m and height {} m must both exceed the padded body side s = robot_size + 2·safety_margin = {} m",
                num(region.width()),
                num(region.height()),
                num(s)
            ),
        );
    }
    let body = padded_square(s)
        .map_err(|e| cx.err("params.robot_size", None, format!("padded body: {e}")))?;
    let grown: Vec<ConvexPolygon> = obstacles
        .iter()
        .map(|o| o.poly.minkowski_sum(&body))
        .collect();

    for a in &agents {
        let field = format!("{}.position", a.label);
        if !free.contains(a.position, GEOM_TOL) {
            return cx.fail(
                &field,
                Some(&a.position_span),
                format!(
                    "centre {} is outside the free region [{}, {}] x [{}, {}] (the region shrunk by s/2 = {} m so the padded body fits)",
                    point(a.position),
                    num(free.min.x),
                    num(free.max.x),
                    num(free.min.y),
                    num(free.max.y),
                    num(s / 2.0)
                ),
            );
        }
        for (c, g) in grown.iter().enumerate() {
            let depth = -g.signed_distance(a.position);
            if depth > GEOM_TOL {
                return cx.fail(
                    &field,
                    Some(&a.position_span),
                    format!(
                        "the padded body (side s = {} m) at {} overlaps obstacles[{c}]: the centre is {} m inside the obstacle grown by the body",
                        num(s),
                        point(a.position),
                        num(depth)
                    ),
                );
            }
        }
    }
    for j in 1..agents.len() {
        for i in 0..j {
            let d = agents[j].position - agents[i].position;
            if d.x.abs() < s - GEOM_TOL && d.y.abs() < s - GEOM_TOL {
                return cx.fail(
                    &format!("{}.position", agents[j].label),
                    Some(&agents[j].position_span),
                    format!(
                        "the padded body overlaps the one of {}: |dx| = {} m and |dy| = {} m are both < s = {} m",
                        agents[i].label,
                        num(d.x.abs()),
                        num(d.y.abs()),
                        num(s)
                    ),
                );
            }
        }
    }

    // -- targets reachable in principle -------------------------------------------------------
    let free_poly = free.to_polygon().ok_or_else(|| {
        cx.err(
            "region",
            region_span.as_ref(),
            "the free region has no interior".into(),
        )
    })?;
    for (e, t) in targets.iter().enumerate() {
        let field = format!("targets[{e}]");
        let Some(inside) = t.poly.intersection(&free_poly) else {
            return cx.fail(
                &field,
                Some(&t.span),
                format!(
                    "target unreachable: no point of it lies in the free region [{}, {}] x [{}, {}] (the region shrunk by s/2 = {} m), so the leader's centre can never enter it",
                    num(free.min.x),
                    num(free.max.x),
                    num(free.min.y),
                    num(free.max.y),
                    num(s / 2.0)
                ),
            );
        };
        for (c, g) in grown.iter().enumerate() {
            if inside.is_subset_of(g, GEOM_TOL) {
                return cx.fail(
                    &field,
                    Some(&t.span),
                    format!(
                        "target unreachable: its part in the free region lies inside obstacles[{c}] grown by the padded body (side s = {} m)",
                        num(s)
                    ),
                );
            }
        }
    }

    let scenario = Scenario {
        name,
        region,
        params,
        agents: agents
            .iter()
            .map(|a| Agent {
                role: a.role,
                position: a.position,
                heading_index: a.heading_index,
            })
            .collect(),
        base_rotates,
        obstacles: obstacles.into_iter().map(|o| o.poly).collect(),
        targets: targets.into_iter().map(|t| t.poly).collect(),
        formulation,
    };

    // -- initial chain ------------------------------------------------------------------------
    validate_chain(&cx, &scenario, &agents)?;
    Ok(scenario)
}

fn default_name(origin: &str) -> String {
    std::path::Path::new(origin)
        .file_stem()
        .and_then(|s| s.to_str())
        .filter(|s| !s.is_empty())
        .unwrap_or("scenario")
        .to_string()
}

// ---------------------------------------------------------------------------------------------
// Parameters
// ---------------------------------------------------------------------------------------------

/// How a number of `[params]` must compare (checked once it is known to be finite).
#[derive(Debug, Clone, Copy)]
enum Rule {
    /// `> 0`.
    Positive,
    /// `>= 0`.
    NonNegative,
    /// `<= 0`.
    NonPositive,
    /// In the open interval `(a, b)`.
    Open(f64, f64),
    /// In the closed interval `[a, b]`.
    Closed(f64, f64),
}

impl Rule {
    fn holds(self, x: f64) -> bool {
        match self {
            Rule::Positive => x > 0.0,
            Rule::NonNegative => x >= 0.0,
            Rule::NonPositive => x <= 0.0,
            Rule::Open(a, b) => x > a && x < b,
            Rule::Closed(a, b) => (a..=b).contains(&x),
        }
    }
}

/// One check of a `[params]` number: element `element` of the entry (0 for a scalar) obeys
/// `rule`, else the error is `"{text}, got {value}"` on the element's field.
#[derive(Debug, Clone, Copy)]
struct Check {
    element: usize,
    rule: Rule,
    text: &'static str,
}

const fn check(element: usize, rule: Rule, text: &'static str) -> Check {
    Check {
        element,
        rule,
        text,
    }
}

/// The shape of a `[params]` entry, how to read it from the file and how to store it.
enum Shape {
    /// An integer in `[min, max]` (`why` says why the minimum).
    Integer {
        get: fn(&ParamsFile) -> Option<&Spanned<i64>>,
        default: fn(&Params) -> usize,
        min: i64,
        max: i64,
        why: &'static str,
        set: fn(&mut Params, usize),
    },
    /// A number (in the file's units).
    Scalar {
        get: fn(&ParamsFile) -> Option<&Spanned<f64>>,
        default: fn(&Params) -> f64,
        set: fn(&mut Params, f64),
    },
    /// A pair `[lo, hi]` (in the file's units); with `ordered`, `lo <= hi` is required too, the
    /// error naming the two elements.
    Pair {
        get: fn(&ParamsFile) -> Option<&Spanned<[f64; 2]>>,
        default: fn(&Params) -> [f64; 2],
        ordered: Option<[&'static str; 2]>,
        set: fn(&mut Params, [f64; 2]),
    },
}

/// One `[params]` entry: its key, shape, default and checks, in the order they are checked.
struct ParamEntry {
    key: &'static str,
    shape: Shape,
    checks: &'static [Check],
}

/// Every `[params]` entry, in the order validation checks them (the first failure is reported).
const PARAMS: [ParamEntry; 14] = {
    use Rule::*;
    [
        ParamEntry {
            key: "sampling_period",
            shape: Shape::Scalar {
                get: |f| f.sampling_period.as_ref(),
                default: |d| d.sampling_period,
                set: |p, x| p.sampling_period = x,
            },
            checks: &[check(0, Positive, "must be > 0 s")],
        },
        ParamEntry {
            key: "max_horizon",
            shape: Shape::Integer {
                get: |f| f.max_horizon.as_ref(),
                default: |d| d.max_horizon,
                min: 1,
                max: MAX_HORIZON_LIMIT,
                why: "a mission needs at least one step",
                set: |p, n| p.max_horizon = n,
            },
            checks: &[],
        },
        ParamEntry {
            key: "orientations",
            shape: Shape::Integer {
                get: |f| f.orientations.as_ref(),
                default: |d| d.orientations,
                min: 1,
                max: MAX_ORIENTATIONS,
                why: "the heading grid needs at least one heading",
                set: |p, n| p.orientations = n,
            },
            checks: &[],
        },
        ParamEntry {
            key: "cone_sides",
            shape: Shape::Integer {
                get: |f| f.cone_sides.as_ref(),
                default: |d| d.cone_sides,
                min: 3,
                max: MAX_CONE_SIDES,
                why: "two radial sides and at least one chord",
                set: |p, n| p.cone_sides = n,
            },
            checks: &[],
        },
        ParamEntry {
            key: "cone_aperture_deg",
            shape: Shape::Scalar {
                get: |f| f.cone_aperture_deg.as_ref(),
                default: |d| d.cone_aperture.to_degrees(),
                set: |p, x| p.cone_aperture = x.to_radians(),
            },
            checks: &[check(0, Open(0.0, 180.0), "must be in (0, 180) degrees")],
        },
        ParamEntry {
            key: "cone_range",
            shape: Shape::Scalar {
                get: |f| f.cone_range.as_ref(),
                default: |d| d.cone_range,
                set: |p, x| p.cone_range = x,
            },
            checks: &[check(0, Positive, "must be > 0 m")],
        },
        ParamEntry {
            key: "speed",
            shape: Shape::Pair {
                get: |f| f.speed.as_ref(),
                default: |d| [d.speed_min, d.speed_max],
                ordered: Some(["speed_min", "speed_max"]),
                set: |p, [lo, hi]| (p.speed_min, p.speed_max) = (lo, hi),
            },
            checks: &[
                check(
                    0,
                    NonNegative,
                    "speed_min must be >= 0 m/s (robots do not reverse)",
                ),
                check(1, Positive, "speed_max must be > 0 m/s"),
            ],
        },
        ParamEntry {
            key: "accel",
            shape: Shape::Pair {
                get: |f| f.accel.as_ref(),
                default: |d| [d.accel_min, d.accel_max],
                ordered: None,
                set: |p, [lo, hi]| (p.accel_min, p.accel_max) = (lo, hi),
            },
            checks: &[
                check(
                    0,
                    NonPositive,
                    "accel_min must be <= 0 m/s² (robots start at rest and must be able to hold speed)",
                ),
                check(1, NonNegative, "accel_max must be >= 0 m/s²"),
            ],
        },
        ParamEntry {
            key: "heading_step_deg",
            shape: Shape::Pair {
                get: |f| f.heading_step_deg.as_ref(),
                default: |d| {
                    [
                        d.heading_step_min.to_degrees(),
                        d.heading_step_max.to_degrees(),
                    ]
                },
                ordered: None,
                set: |p, [lo, hi]| {
                    (p.heading_step_min, p.heading_step_max) = (lo.to_radians(), hi.to_radians())
                },
            },
            checks: &[
                check(
                    0,
                    Closed(-180.0, 180.0),
                    "heading_step_min must lie in [-180, 180] degrees",
                ),
                check(
                    1,
                    Closed(-180.0, 180.0),
                    "heading_step_max must lie in [-180, 180] degrees",
                ),
                check(
                    0,
                    NonPositive,
                    "heading_step_min must be <= 0 degrees (keeping the heading must be allowed)",
                ),
                check(
                    1,
                    NonNegative,
                    "heading_step_max must be >= 0 degrees (keeping the heading must be allowed)",
                ),
            ],
        },
        ParamEntry {
            key: "rotation_delay",
            shape: Shape::Scalar {
                get: |f| f.rotation_delay.as_ref(),
                default: |d| d.rotation_delay,
                set: |p, x| p.rotation_delay = x,
            },
            checks: &[check(0, NonNegative, "must be >= 0 s")],
        },
        ParamEntry {
            key: "safety_margin",
            shape: Shape::Scalar {
                get: |f| f.safety_margin.as_ref(),
                default: |d| d.safety_margin,
                set: |p, x| p.safety_margin = x,
            },
            checks: &[check(0, NonNegative, "must be >= 0 m")],
        },
        ParamEntry {
            key: "robot_size",
            shape: Shape::Scalar {
                get: |f| f.robot_size.as_ref(),
                default: |d| d.robot_size,
                set: |p, x| p.robot_size = x,
            },
            checks: &[check(0, Positive, "must be > 0 m")],
        },
        ParamEntry {
            key: "gamma_accel",
            shape: Shape::Scalar {
                get: |f| f.gamma_accel.as_ref(),
                default: |d| d.gamma_accel,
                set: |p, x| p.gamma_accel = x,
            },
            checks: &[check(0, NonNegative, "must be >= 0")],
        },
        ParamEntry {
            key: "gamma_heading",
            shape: Shape::Scalar {
                get: |f| f.gamma_heading.as_ref(),
                default: |d| d.gamma_heading,
                set: |p, x| p.gamma_heading = x,
            },
            checks: &[check(0, NonNegative, "must be >= 0")],
        },
    ]
};

/// Validates `[params]` entry by entry with [`PARAMS`]; missing entries take the paper's values.
fn validate_params(cx: &Ctx<'_>, file: Option<&Spanned<ParamsFile>>) -> Res<Params> {
    let d = Params::default();
    let empty = ParamsFile::default();
    let f = file.map_or(&empty, |p| p.get_ref());
    let mut params = d;
    for entry in &PARAMS {
        let field = format!("params.{}", entry.key);
        match entry.shape {
            Shape::Integer {
                get,
                default,
                min,
                max,
                why,
                set,
            } => {
                let n = match get(f) {
                    None => default(&d),
                    Some(v) => {
                        let (x, span) = (*v.get_ref(), v.span());
                        if x < min {
                            return cx.fail(
                                &field,
                                Some(&span),
                                format!("must be >= {min} ({why}), got {x}"),
                            );
                        }
                        if x > max {
                            return cx.fail(
                                &field,
                                Some(&span),
                                format!("must be <= {max}, got {x}"),
                            );
                        }
                        usize::try_from(x).map_err(|_| {
                            cx.err(&field, Some(&span), format!("out of range: {x}"))
                        })?
                    }
                };
                set(&mut params, n);
            }
            Shape::Scalar { get, default, set } => {
                let (x, span) = match get(f) {
                    Some(v) => (cx.scalar(&field, v)?, Some(v.span())),
                    None => (default(&d), None),
                };
                run_checks(cx, span.as_ref(), entry.checks, &[x], |_| field.clone())?;
                set(&mut params, x);
            }
            Shape::Pair {
                get,
                default,
                ordered,
                set,
            } => {
                let (v, span) = match get(f) {
                    Some(v) => (cx.array(&field, v)?, Some(v.span())),
                    None => (default(&d), None),
                };
                run_checks(cx, span.as_ref(), entry.checks, &v, |i| {
                    format!("{field}[{i}]")
                })?;
                if let Some([lo, hi]) = ordered {
                    if v[0] > v[1] {
                        return cx.fail(
                            &field,
                            span.as_ref(),
                            format!("{lo} {} must be <= {hi} {}", num(v[0]), num(v[1])),
                        );
                    }
                }
                set(&mut params, v);
            }
        }
    }
    Ok(params)
}

/// Runs `checks` on `values`; the first failure is an error on `field_of(element)`.
fn run_checks(
    cx: &Ctx<'_>,
    span: Option<&Range<usize>>,
    checks: &[Check],
    values: &[f64],
    field_of: impl Fn(usize) -> String,
) -> Res<()> {
    for c in checks {
        let x = values[c.element];
        if !c.rule.holds(x) {
            return cx.fail(
                &field_of(c.element),
                span,
                format!("{}, got {}", c.text, num(x)),
            );
        }
    }
    Ok(())
}

/// The light cone is valid and still non-empty once shrunk by d.
fn validate_cone(cx: &Ctx<'_>, file: Option<&Spanned<ParamsFile>>, p: &Params) -> Res<()> {
    let f = file.map(|f| f.get_ref());
    let span_of = |pick: fn(&ParamsFile) -> Option<Range<usize>>| f.and_then(pick);
    let cone = LightCone::new(p.cone_aperture, p.cone_range, p.cone_sides).map_err(|e| {
        cx.err(
            "params.cone_aperture_deg",
            span_of(|f| f.cone_aperture_deg.as_ref().map(|v| v.span())).as_ref(),
            format!("{e}"),
        )
    })?;
    let d = p.speed_max * p.rotation_delay;
    let delay_span = span_of(|f| f.rotation_delay.as_ref().map(|v| v.span()))
        .or_else(|| span_of(|f| f.speed.as_ref().map(|v| v.span())));
    if d >= p.cone_range {
        return cx.fail(
            "params.rotation_delay",
            delay_span.as_ref(),
            format!(
                "shrink distance d = speed_max·rotation_delay = {} m must be < cone_range = {} m (the shrunk light cone would be empty)",
                num(d),
                num(p.cone_range)
            ),
        );
    }
    for g in 0..p.orientations {
        let heading = 2.0 * std::f64::consts::PI * g as f64 / p.orientations as f64;
        if cone.shrunk_polytope(heading, d).is_err() {
            return cx.fail(
                "params.cone_aperture_deg",
                span_of(|f| f.cone_aperture_deg.as_ref().map(|v| v.span()))
                    .or(delay_span.clone())
                    .as_ref(),
                format!(
                    "the light-cone polytope (aperture {}°, range {} m, {} sides) shrunk by d = {} m is empty: widen the aperture, extend the range or reduce speed_max·rotation_delay",
                    num(p.cone_aperture.to_degrees()),
                    num(p.cone_range),
                    p.cone_sides,
                    num(d)
                ),
            );
        }
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Formulation
// ---------------------------------------------------------------------------------------------

/// The `[formulation]` table (names were checked while parsing; here the numbers).
fn validate_formulation(
    cx: &Ctx<'_>,
    file: Option<&Spanned<FormulationFile>>,
) -> Res<Option<FormulationOptions>> {
    let Some(f) = file else { return Ok(None) };
    let FormulationFile {
        los,
        no_facing,
        chain,
        heading,
        collision,
        links,
        dynamics,
        cone,
        heading_binaries,
        reach_bounds,
    } = f.get_ref();
    let d = FormulationOptions::default();
    let o = FormulationOptions {
        los: los.as_ref().map_or(d.los, |v| *v.get_ref()),
        no_facing: no_facing.as_ref().map_or(d.no_facing, |v| *v.get_ref()),
        chain: chain.as_ref().map_or(d.chain, |v| *v.get_ref()),
        heading: heading.as_ref().map_or(d.heading, |v| *v.get_ref()),
        collision: collision.as_ref().map_or(d.collision, |v| *v.get_ref()),
        links: links.as_ref().map_or(d.links, |v| *v.get_ref()),
        dynamics: dynamics.as_ref().map_or(d.dynamics, |v| *v.get_ref()),
        cone: cone.as_ref().map_or(d.cone, |v| *v.get_ref()),
        heading_binaries: heading_binaries
            .as_ref()
            .map_or(d.heading_binaries, |v| *v.get_ref()),
        reach_bounds: reach_bounds
            .as_ref()
            .map_or(d.reach_bounds, |v| *v.get_ref()),
    };
    if let (LosEncoding::Sampled { points: 0 }, Some(v)) = (o.los, los) {
        return cx.fail(
            "formulation.los.sampled.points",
            Some(&v.span()),
            "must be at least 1 (the points sampled along each link), got 0".into(),
        );
    }
    Ok(Some(o))
}

// ---------------------------------------------------------------------------------------------
// Region, agents, polygons
// ---------------------------------------------------------------------------------------------

fn validate_region(cx: &Ctx<'_>, file: Option<&Spanned<RegionFile>>) -> Res<Region> {
    let r = cx.required(
        "region",
        file,
        None,
        "the `[region]` table (min = [x, y], max = [x, y])",
    )?;
    let rs = r.span();
    let RegionFile { min, max } = r.get_ref();
    let min = cx.required(
        "region.min",
        min.as_ref(),
        Some(&rs),
        "the lower-left corner `min = [x, y]`",
    )?;
    let max = cx.required(
        "region.max",
        max.as_ref(),
        Some(&rs),
        "the upper-right corner `max = [x, y]`",
    )?;
    let [x0, y0] = cx.array("region.min", min)?;
    let [x1, y1] = cx.array("region.max", max)?;
    check_box(
        cx,
        "region",
        &max.span(),
        [x0, y0, x1, y1],
        ["min.x", "min.y", "max.x", "max.y"],
    )?;
    Ok(Region {
        min: Vec2::new(x0, y0),
        max: Vec2::new(x1, y1),
    })
}

/// Rejects inverted (`min > max`) and empty (`min == max`) boxes `[x0, y0, x1, y1]`; `names`
/// are how the file calls the four numbers.
fn check_box(
    cx: &Ctx<'_>,
    field: &str,
    span: &Range<usize>,
    b: [f64; 4],
    names: [&str; 4],
) -> Res<()> {
    let [x0, y0, x1, y1] = b;
    for (lo, hi, a, z) in [(names[0], names[2], x0, x1), (names[1], names[3], y0, y1)] {
        if a > z {
            return cx.fail(
                field,
                Some(span),
                format!(
                    "box is inverted: {lo} = {} > {hi} = {} (need {lo} < {hi})",
                    num(a),
                    num(z)
                ),
            );
        }
        if a == z {
            return cx.fail(
                field,
                Some(span),
                format!("box is empty: {lo} = {hi} = {} (need {lo} < {hi})", num(a)),
            );
        }
    }
    Ok(())
}

fn validate_agent(
    cx: &Ctx<'_>,
    label: &str,
    role: Role,
    table_span: &Range<usize>,
    position: Option<&Spanned<[f64; 2]>>,
    heading_deg: Option<&Spanned<f64>>,
    p: &Params,
) -> Res<AgentSrc> {
    let pos_field = format!("{label}.position");
    let pos = cx.required(
        &pos_field,
        position,
        Some(table_span),
        "the centre `position = [x, y]`",
    )?;
    let [x, y] = cx.array(&pos_field, pos)?;
    let heading_index = match heading_deg {
        None => 0,
        Some(h) => {
            let field = format!("{label}.heading_deg");
            let deg = cx.scalar(&field, h)?;
            heading_index(deg, p.orientations).ok_or_else(|| {
                cx.err(
                    &field,
                    Some(&h.span()),
                    format!(
                        "heading {}° is off the orientation grid: it must be a multiple of 360/orientations = {}° (within {:e}°)",
                        num(deg),
                        num(360.0 / p.orientations as f64),
                        HEADING_GRID_TOL_DEG
                    ),
                )
            })?
        }
    };
    Ok(AgentSrc {
        label: label.to_string(),
        role,
        position: Vec2::new(x, y),
        heading_index,
        position_span: pos.span(),
    })
}

/// The grid index of `deg` (normalised into `0..360`), or `None` when it is off the grid.
pub(crate) fn heading_index(deg: f64, orientations: usize) -> Option<usize> {
    if !deg.is_finite() || orientations == 0 {
        return None;
    }
    let step = 360.0 / orientations as f64;
    let norm = deg.rem_euclid(360.0);
    let q = (norm / step).round();
    if (norm - q * step).abs() > HEADING_GRID_TOL_DEG {
        return None;
    }
    // `q` is in 0..=orientations (360 - tiny rounds up to `orientations`): wrap it.
    let q = q as usize; // finite, in range: `norm < 360`
    Some(q % orientations)
}

fn validate_polygon(cx: &Ctx<'_>, field: &str, p: &Spanned<PolygonFile>) -> Res<PolySrc> {
    let ps = p.span();
    let PolygonFile { bbox, vertices } = p.get_ref();
    match (bbox, vertices) {
        (Some(_), Some(_)) => cx.fail(
            field,
            Some(&ps),
            "give either `box` or `vertices`, not both".into(),
        ),
        (None, None) => cx.fail(
            field,
            Some(&ps),
            "missing polygon: give `box = [xmin, ymin, xmax, ymax]` or `vertices = [[x, y], ...]` (counter-clockwise)".into(),
        ),
        (Some(b), None) => {
            let f = format!("{field}.box");
            let arr = cx.array(&f, b)?;
            let span = b.span();
            check_box(cx, &f, &span, arr, ["xmin", "ymin", "xmax", "ymax"])?;
            let [x0, y0, x1, y1] = arr;
            let poly = ConvexPolygon::from_box(x0, y0, x1, y1).map_err(|e| cx.err(&f, Some(&span), format!("{e}")))?;
            Ok(PolySrc { poly, span })
        }
        (None, Some(v)) => {
            let f = format!("{field}.vertices");
            let span = v.span();
            let mut pts = Vec::with_capacity(v.get_ref().len());
            for (i, [x, y]) in v.get_ref().iter().enumerate() {
                cx.finite(&format!("{f}[{i}][0]"), &span, *x)?;
                cx.finite(&format!("{f}[{i}][1]"), &span, *y)?;
                pts.push(Vec2::new(*x, *y));
            }
            let poly = ConvexPolygon::from_vertices(pts).map_err(|e| {
                let msg = match e {
                    GeometryError::Clockwise => {
                        "vertices are listed clockwise; they must be counter-clockwise".to_string()
                    }
                    GeometryError::TooFewVertices { count } => {
                        format!("a polygon needs at least 3 vertices, got {count}")
                    }
                    other => format!(
                        "not a strictly convex counter-clockwise polygon: {other}"
                    ),
                };
                cx.err(&f, Some(&span), msg)
            })?;
            Ok(PolySrc { poly, span })
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Initial chain
// ---------------------------------------------------------------------------------------------

/// The file-order chain base → relays → leader at k = 0, link by link ([`link_validity`]).
fn validate_chain(cx: &Ctx<'_>, scenario: &Scenario, agents: &[AgentSrc]) -> Res<()> {
    for (i, pair) in agents.windows(2).enumerate() {
        let (tx, rx) = (&pair[0], &pair[1]);
        let ends = (
            LinkEnd::initial(scenario, i),
            LinkEnd::initial(scenario, i + 1),
        );
        if let Err(failure) = link_validity(scenario, ends.0, ends.1) {
            return Err(ScenarioError::InitialChain {
                origin: cx.origin.to_string(),
                link: format!("{} -> {}", tx.label, rx.label),
                line: cx.line(Some(&rx.position_span)),
                reason: failure.to_string(),
            });
        }
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Back to a file
// ---------------------------------------------------------------------------------------------

/// The file form of a validated scenario (degrees, every parameter explicit, polygons as
/// `vertices`).
pub(crate) fn to_file(s: &Scenario) -> ScenarioFile {
    let p = &s.params;
    let xy = |v: Vec2| Some(unspanned([v.x, v.y]));
    let heading = |g: usize| Some(unspanned(360.0 * g as f64 / p.orientations.max(1) as f64));
    let poly = |c: &ConvexPolygon| {
        unspanned(PolygonFile {
            bbox: None,
            vertices: Some(unspanned(c.vertices().iter().map(|v| [v.x, v.y]).collect())),
        })
    };
    let agent = |a: &Agent| {
        unspanned(AgentFile {
            position: xy(a.position),
            heading_deg: heading(a.heading_index),
        })
    };
    let count = |n: usize| Some(unspanned(i64::try_from(n).unwrap_or(i64::MAX)));
    let base = s.agents.first();
    ScenarioFile {
        name: Some(unspanned(s.name.clone())),
        region: Some(unspanned(RegionFile {
            min: xy(s.region.min),
            max: xy(s.region.max),
        })),
        params: Some(unspanned(ParamsFile {
            sampling_period: Some(unspanned(p.sampling_period)),
            max_horizon: count(p.max_horizon),
            orientations: count(p.orientations),
            cone_sides: count(p.cone_sides),
            cone_aperture_deg: Some(unspanned(p.cone_aperture.to_degrees())),
            cone_range: Some(unspanned(p.cone_range)),
            speed: Some(unspanned([p.speed_min, p.speed_max])),
            accel: Some(unspanned([p.accel_min, p.accel_max])),
            heading_step_deg: Some(unspanned([
                p.heading_step_min.to_degrees(),
                p.heading_step_max.to_degrees(),
            ])),
            rotation_delay: Some(unspanned(p.rotation_delay)),
            safety_margin: Some(unspanned(p.safety_margin)),
            robot_size: Some(unspanned(p.robot_size)),
            gamma_accel: Some(unspanned(p.gamma_accel)),
            gamma_heading: Some(unspanned(p.gamma_heading)),
        })),
        base: base.map(|b| {
            unspanned(BaseFile {
                position: xy(b.position),
                heading_deg: heading(b.heading_index),
                rotates: Some(unspanned(s.base_rotates)),
            })
        }),
        relays: s
            .agents
            .iter()
            .filter(|a| a.role == Role::Relay)
            .map(agent)
            .collect(),
        leader: s.agents.iter().rfind(|a| a.role == Role::Leader).map(agent),
        obstacles: s.obstacles.iter().map(poly).collect(),
        targets: s.targets.iter().map(poly).collect(),
        formulation: s.formulation.map(|o| {
            unspanned(FormulationFile {
                los: Some(unspanned(o.los)),
                no_facing: Some(unspanned(o.no_facing)),
                chain: Some(unspanned(o.chain)),
                heading: Some(unspanned(o.heading)),
                collision: Some(unspanned(o.collision)),
                links: Some(unspanned(o.links)),
                dynamics: Some(unspanned(o.dynamics)),
                cone: Some(unspanned(o.cone)),
                heading_binaries: Some(unspanned(o.heading_binaries)),
                reach_bounds: Some(unspanned(o.reach_bounds)),
            })
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heading_grid() {
        assert_eq!(heading_index(0.0, 12), Some(0));
        assert_eq!(heading_index(30.0, 12), Some(1));
        assert_eq!(heading_index(-30.0, 12), Some(11));
        assert_eq!(heading_index(360.0, 12), Some(0));
        assert_eq!(heading_index(750.0, 12), Some(1));
        assert_eq!(heading_index(-1e-12, 12), Some(0));
        assert_eq!(heading_index(30.0 + 5e-10, 12), Some(1));
        assert_eq!(heading_index(30.0 + 1e-6, 12), None);
        assert_eq!(heading_index(45.0, 12), None);
        assert_eq!(heading_index(45.0, 8), Some(1));
        assert_eq!(heading_index(f64::NAN, 8), None);
        assert_eq!(heading_index(123.0, 1), None);
        assert_eq!(heading_index(720.0, 1), Some(0));
    }

    /// Every check of the table fires on a value that breaks it, naming its field and saying its
    /// text (the table's keys, getters and field names are wired to the file).
    #[test]
    fn every_params_check_names_its_field() {
        let tail = "[region]\nmin = [0.0, 0.0]\nmax = [3.0, 2.0]\n[base]\nposition = [0.3, 1.0]\n\
                    [leader]\nposition = [0.9, 1.0]\n[[targets]]\nbox = [1.6, 0.8, 2.0, 1.2]\n";
        let breaking = |rule: Rule| match rule {
            Rule::Positive => 0.0,
            Rule::NonNegative => -1.0,
            Rule::NonPositive => 1.0,
            Rule::Open(_, b) => b,
            Rule::Closed(_, b) => b + 1.0,
        };
        let mut checked = 0;
        for entry in &PARAMS {
            for c in entry.checks {
                let x = breaking(c.rule);
                let (value, field) = match entry.shape {
                    Shape::Scalar { .. } => (format!("{x:?}"), format!("params.{}", entry.key)),
                    Shape::Pair { default, .. } => {
                        let mut v = default(&Params::default());
                        v[c.element] = x;
                        (
                            format!("[{:?}, {:?}]", v[0], v[1]),
                            format!("params.{}[{}]", entry.key, c.element),
                        )
                    }
                    Shape::Integer { .. } => unreachable!("integers have no checks"),
                };
                let text = format!("[params]\n{} = {value}\n{tail}", entry.key);
                let err = validate(
                    &ScenarioFile::from_toml_str(&text, "t.toml").unwrap(),
                    Some(&text),
                    "t.toml",
                )
                .unwrap_err();
                assert_eq!(err.field(), Some(field.as_str()), "{text}: {err}");
                assert_eq!(err.line(), Some(2), "{err}");
                assert!(err.to_string().contains(c.text), "{err}");
                checked += 1;
            }
        }
        assert_eq!(checked, 16);
    }

    #[test]
    fn numbers_in_messages() {
        assert_eq!(num(0.22000000000000003), "0.22");
        assert_eq!(num(2.0), "2");
        assert_eq!(num(-0.0000001), "0");
        assert_eq!(num(f64::NAN), "NaN");
        assert_eq!(num(-1.5), "-1.5");
    }
}

//! Family `collision`: bodies avoid obstacles, each other and the region's edge (`eq:freeSpace`, `const:freeSpace`).
//!
//! With [`CollisionEncoding::Segments`] (the default) and [`CollisionEncoding::SegmentLines`] the
//! family adds the rows of [`super::segments`], which hold over every step's motion. With
//! [`CollisionEncoding::Samples`] it adds the paper's rows at the sample instants only, below.
//!
//! Bodies are the axis-aligned square of side `robot_size` padded by `safety_margin`
//! (side s = robot_size + 2ε). For steps k ≥ 1 (k = 0 is fixed data, checked by validation):
//! - obstacles grown by the padded square (Minkowski sum): for each mobile robot and grown obstacle, one
//!   binary per face, the centre beyond the face when it is 1, at least one face chosen;
//! - pairwise: |Δx| ≥ s or |Δy| ≥ s through 4 binaries per pair, at least one chosen;
//! - the region shrunk by s/2 is the bound of every position variable (set by `dynamics`).
//!
//! Faces that no position within the bounds can be beyond are not created.

use super::bigm::{add_indicator_ge, clean, out_of_reach, Indicator};
use super::segments::SweptCollision;
use super::{CollisionEncoding, ConstraintFamily, FormulationContext, FormulationError};
use crate::ir::VarKind;

/// The `collision` family.
#[derive(Debug, Clone, Copy, Default)]
pub struct Collision;

impl ConstraintFamily for Collision {
    fn name(&self) -> &str {
        "collision"
    }

    fn add_to(&self, ctx: &mut FormulationContext<'_>) -> Result<(), FormulationError> {
        if ctx.options.collision != CollisionEncoding::Samples {
            return SweptCollision {
                encoding: ctx.options.collision,
            }
            .add_to(ctx);
        }
        let s = ctx.scenario;
        let side = s.body_side();
        let f = ctx.builder.family(self.name());
        let b = &mut *ctx.builder;
        let v = &*ctx.vars;
        let base = s.base_index();
        for k in 1..=v.steps {
            for i in 0..v.n_agents {
                if i == base {
                    continue;
                }
                for (c, grown) in ctx.grown_obstacles.iter().enumerate() {
                    let mut chosen = Vec::new();
                    for (fi, h) in grown.half_spaces().iter().enumerate() {
                        let terms: Vec<_> = [
                            (v.rx[i][k], clean(h.normal.x)),
                            (v.ry[i][k], clean(h.normal.y)),
                        ]
                        .into_iter()
                        .filter(|t| t.1 != 0.0)
                        .collect();
                        if out_of_reach(b, &terms, h.offset) {
                            continue;
                        }
                        let bf = b.add_var(
                            format!("bobs_{i}_{c}_{k}_{fi}"),
                            0.0,
                            1.0,
                            VarKind::Binary,
                            f,
                        );
                        add_indicator_ge(
                            b,
                            format!("obs_{i}_{c}_{k}_{fi}"),
                            f,
                            &terms,
                            h.offset,
                            &[Indicator::on(bf)],
                        )?;
                        chosen.push((bf, 1.0));
                    }
                    b.add_row(
                        format!("obs_any_{i}_{c}_{k}"),
                        f,
                        &chosen,
                        1.0,
                        f64::INFINITY,
                    );
                }
            }
            for i in 0..v.n_agents {
                for j in (i + 1)..v.n_agents {
                    let mut chosen = Vec::new();
                    let sides = [
                        ("xp", v.rx[i][k], v.rx[j][k]),
                        ("xn", v.rx[j][k], v.rx[i][k]),
                        ("yp", v.ry[i][k], v.ry[j][k]),
                        ("yn", v.ry[j][k], v.ry[i][k]),
                    ];
                    for (tag, p, q) in sides {
                        let terms = [(p, 1.0), (q, -1.0)];
                        if out_of_reach(b, &terms, side) {
                            continue;
                        }
                        let bs = b.add_var(
                            format!("bsep_{i}_{j}_{k}_{tag}"),
                            0.0,
                            1.0,
                            VarKind::Binary,
                            f,
                        );
                        add_indicator_ge(
                            b,
                            format!("sep_{i}_{j}_{k}_{tag}"),
                            f,
                            &terms,
                            side,
                            &[Indicator::on(bs)],
                        )?;
                        chosen.push((bs, 1.0));
                    }
                    b.add_row(
                        format!("sep_any_{i}_{j}_{k}"),
                        f,
                        &chosen,
                        1.0,
                        f64::INFINITY,
                    );
                }
            }
        }
        Ok(())
    }
}

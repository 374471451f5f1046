//! Per-agent checks over the steps: heading grid, speed and acceleration bounds, dynamics, heading increments, the static base.

use super::{fmt_point, outside, pos, Verifier, ViolationKind};
use crate::geometry::Vec2;
use crate::plan::wrap_angle;

impl Verifier<'_> {
    // -- one agent's trajectory: grid, bounds, dynamics, increments, base ----------------------

    pub(super) fn agent_trajectory(&mut self, i: usize) {
        let (scn, tol, nbar) = (self.scn, self.tol, self.nbar);
        let p = &scn.params;
        let t = p.sampling_period;
        let label = self.label(i);
        let is_base = i == scn.base_index();
        let init = scn.agents[i];
        for k in 0..=nbar {
            let Some(st) = self.state(i, k) else { continue };
            // Heading on the grid.
            if st.heading_index >= p.orientations {
                self.push(
                    ViolationKind::HeadingOffGrid,
                    Some(i),
                    Some(k),
                    st.heading_index as f64,
                    format!(
                        "{label}: heading index {} is off the grid of {} orientations",
                        st.heading_index, p.orientations
                    ),
                );
            } else {
                let grid = scn.heading_angle(st.heading_index);
                let diff = (st.heading - grid).abs();
                if diff > tol {
                    self.push(
                        ViolationKind::HeadingOffGrid,
                        Some(i),
                        Some(k),
                        diff,
                        format!(
                            "{label}: heading {} rad but index {} means {} rad",
                            st.heading, st.heading_index, grid
                        ),
                    );
                }
            }
            // Speed bound at every k.
            let over = outside(st.speed, p.speed_min, p.speed_max);
            if over > tol {
                self.push(
                    ViolationKind::SpeedBound,
                    Some(i),
                    Some(k),
                    over,
                    format!(
                        "{label}: speed {} m/s outside [{}, {}]",
                        st.speed, p.speed_min, p.speed_max
                    ),
                );
            }
            // The base stays put.
            if is_base {
                let moved = (pos(st) - init.position).norm();
                if k > 0 && moved > tol {
                    self.push(
                        ViolationKind::BaseMoved,
                        Some(i),
                        Some(k),
                        moved,
                        format!(
                            "the base is at {}, {moved:.3e} m from its position",
                            fmt_point(pos(st))
                        ),
                    );
                }
                if k > 0 && st.speed.abs() > tol {
                    self.push(
                        ViolationKind::BaseMoved,
                        Some(i),
                        Some(k),
                        st.speed.abs(),
                        format!("the base has speed {} m/s", st.speed),
                    );
                }
                if k < nbar && st.accel.abs() > tol {
                    self.push(
                        ViolationKind::BaseMoved,
                        Some(i),
                        Some(k),
                        st.accel.abs(),
                        format!("the base accelerates ({} m/s²)", st.accel),
                    );
                }
                if !scn.base_rotates && k > 0 {
                    let turned =
                        wrap_angle(st.heading - scn.heading_angle(init.heading_index)).abs();
                    if st.heading_index != init.heading_index || turned > tol {
                        self.push(
                            ViolationKind::BaseMoved,
                            Some(i),
                            Some(k),
                            turned,
                            format!(
                                "the base turns to heading index {} although it may not rotate",
                                st.heading_index
                            ),
                        );
                    }
                }
            }
            if k == nbar {
                continue;
            }
            // Input bound.
            let over = outside(st.accel, p.accel_min, p.accel_max);
            if over > tol {
                self.push(
                    ViolationKind::AccelBound,
                    Some(i),
                    Some(k),
                    over,
                    format!(
                        "{label}: acceleration {} m/s² outside [{}, {}]",
                        st.accel, p.accel_min, p.accel_max
                    ),
                );
            }
            // Dynamics of step k.
            let sigma = st.speed * t + st.accel * t * t / 2.0;
            let e = (st.displacement - sigma).abs();
            if e > tol {
                self.push(
                    ViolationKind::Dynamics,
                    Some(i),
                    Some(k),
                    e,
                    format!(
                        "{label}: displacement {} m but ξT + aT²/2 = {sigma} m",
                        st.displacement
                    ),
                );
            }
            let Some(next) = self.state(i, k + 1) else {
                continue;
            };
            let xi = st.speed + st.accel * t;
            let e = (next.speed - xi).abs();
            if e > tol {
                self.push(
                    ViolationKind::Dynamics,
                    Some(i),
                    Some(k + 1),
                    e,
                    format!(
                        "{label}: speed {} m/s but ξ(k) + a(k)T = {xi} m/s",
                        next.speed
                    ),
                );
            }
            let expected = pos(st) + Vec2::new(st.heading.cos(), st.heading.sin()) * sigma;
            let e = (pos(next) - expected).norm();
            if e > tol {
                self.push(
                    ViolationKind::Dynamics,
                    Some(i),
                    Some(k + 1),
                    e,
                    format!(
                        "{label}: position {} but r(k) + σ(k)(cos ψ(k), sin ψ(k)) = {}",
                        fmt_point(pos(next)),
                        fmt_point(expected)
                    ),
                );
            }
            // Heading increment.
            let inc = wrap_angle(next.heading - st.heading);
            let over = outside(inc, p.heading_step_min, p.heading_step_max);
            if over > tol {
                self.push(
                    ViolationKind::HeadingIncrement,
                    Some(i),
                    Some(k),
                    over,
                    format!(
                        "{label}: turns {:.2}° from step {k} to {}, outside [{:.2}°, {:.2}°]",
                        inc.to_degrees(),
                        k + 1,
                        p.heading_step_min.to_degrees(),
                        p.heading_step_max.to_degrees()
                    ),
                );
            }
            let field = st.heading_increment;
            let mut e = (field - inc).abs();
            // ±π are the same turn; the design lets the MILP pick either sign.
            if (inc.abs() - std::f64::consts::PI).abs() <= tol {
                e = e.min((field + inc).abs());
            }
            if e > tol {
                self.push(ViolationKind::HeadingIncrement, Some(i), Some(k), e, format!("{label}: heading_increment field {} rad but the headings turn by {inc} rad", field));
            }
        }
    }
}

//! The unicycle ẋ = v cos θ, ẏ = v sin θ, θ̇ = ω and one classical fourth-order Runge–Kutta step of it.

/// The pose of a unicycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unicycle {
    /// Position x, m.
    pub x: f64,
    /// Position y, m.
    pub y: f64,
    /// Heading θ, rad (not wrapped).
    pub theta: f64,
}

impl Unicycle {
    fn derivative(&self, v: f64, omega: f64) -> [f64; 3] {
        [v * self.theta.cos(), v * self.theta.sin(), omega]
    }

    fn plus(&self, d: [f64; 3], h: f64) -> Unicycle {
        Unicycle {
            x: self.x + h * d[0],
            y: self.y + h * d[1],
            theta: self.theta + h * d[2],
        }
    }

    /// One RK4 step of length `h` from time offset `tau` with the speed `v(τ)` and the turning
    /// rate `omega(τ, θ)` (a feedback law may use the heading of each stage).
    ///
    /// ```
    /// use rccs_sim::Unicycle;
    /// // Driving straight at a speed growing linearly: RK4 is exact for it.
    /// let u = Unicycle { x: 0.0, y: 0.0, theta: 0.0 };
    /// let u = u.rk4(0.0, 2.0, |t| 0.1 * t, |_, _| 0.0);
    /// assert!((u.x - 0.2).abs() < 1e-15);
    /// ```
    pub fn rk4(
        &self,
        tau: f64,
        h: f64,
        v: impl Fn(f64) -> f64,
        omega: impl Fn(f64, f64) -> f64,
    ) -> Unicycle {
        let f = |s: &Unicycle, t: f64| s.derivative(v(t), omega(t, s.theta));
        let k1 = f(self, tau);
        let k2 = f(&self.plus(k1, h / 2.0), tau + h / 2.0);
        let k3 = f(&self.plus(k2, h / 2.0), tau + h / 2.0);
        let k4 = f(&self.plus(k3, h), tau + h);
        let mut d = [0.0; 3];
        for (c, slot) in d.iter_mut().enumerate() {
            *slot = (k1[c] + 2.0 * k2[c] + 2.0 * k3[c] + k4[c]) / 6.0;
        }
        self.plus(d, h)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_circle_at_constant_rates_is_integrated_to_high_order() {
        // v = 0.2 m/s, ω = 1 rad/s: a circle of radius 0.2 m; after 2π s back at the start.
        let mut u = Unicycle {
            x: 0.0,
            y: 0.0,
            theta: 0.0,
        };
        let n = 1000;
        let h = std::f64::consts::TAU / n as f64;
        for step in 0..n {
            u = u.rk4(step as f64 * h, h, |_| 0.2, |_, _| 1.0);
        }
        // RK4's global error is O(h⁴): about 1e-12 here.
        assert!(u.x.abs() < 1e-10 && u.y.abs() < 1e-10, "{u:?}");
        assert!((u.theta - std::f64::consts::TAU).abs() < 1e-12);
    }

    #[test]
    fn proportional_heading_control_decays_exponentially() {
        // θ̇ = −k θ without saturation: θ(t) = θ0·e^{−kt}.
        let mut u = Unicycle {
            x: 0.0,
            y: 0.0,
            theta: 0.3,
        };
        let (k, h) = (6.5, 0.005);
        for step in 0..200 {
            u = u.rk4(step as f64 * h, h, |_| 0.0, |_, th| -k * th);
        }
        let exact = 0.3 * (-k * 1.0f64).exp();
        assert!((u.theta - exact).abs() < 1e-9, "{} vs {exact}", u.theta);
    }
}

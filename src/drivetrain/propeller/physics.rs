//! Marine propeller in open water: Q = K_Q(J)·ρ·n²·D⁵ with the advance ratio J = V_a/(n D),
//! V_a = V_s(1 − w), and a quadratic open-water curve K_Q(J) = k₀ + k₁J + k₂J².

use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// Parameters of the propeller load.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PropellerParams {
    /// Propeller diameter D (m).
    pub diameter: f64,
    /// Water density ρ (kg/m³).
    pub water_density: f64,
    /// Coefficients [k₀, k₁, k₂] of the torque coefficient K_Q(J) = k₀ + k₁J + k₂J² (-).
    pub kq: [f64; 3],
    /// Wake fraction w: advance speed V_a = V_s(1 − w) (-).
    pub wake_fraction: f64,
    /// Ship speed V_s (m/s); the start value of the `ship.speed` input.
    pub ship_speed: f64,
}

impl Default for PropellerParams {
    /// A 0.57 m four-bladed fixed-pitch propeller (K_Q curve of a Wageningen B4-70, P/D ≈ 1) that
    /// absorbs about 1250 N·m at 1600 rpm and 10 m/s ship speed: the gear pair's default load.
    fn default() -> Self {
        Self {
            diameter: 0.57,
            water_density: 1025.0,
            kq: [0.045, -0.015, -0.020],
            wake_fraction: 0.1,
            ship_speed: 10.0,
        }
    }
}

/// The propeller as a static map from shaft speed and ship speed to torque.
impl PropellerParams {
    /// Torque coefficient K_Q(J), floored at 0 (no turbining in ahead running).
    pub fn kq(&self, j: f64) -> f64 {
        let k = &self.kq;
        (k[0] + j * (k[1] + j * k[2])).max(0.0)
    }

    /// Advance ratio J = V_a/(|n| D) for shaft speed ω (rad/s); infinite at standstill.
    pub fn advance_ratio(&self, omega: f64, ship_speed: f64) -> f64 {
        let n = omega.abs() / TAU;
        let va = ship_speed * (1.0 - self.wake_fraction);
        if n == 0.0 {
            f64::INFINITY
        } else {
            va / (n * self.diameter)
        }
    }

    /// Shaft torque Q = K_Q(J)·ρ·n²·D⁵ (N·m) absorbed at shaft speed ω (rad/s), with the sign of
    /// ω (it opposes the rotation).
    pub fn torque(&self, omega: f64, ship_speed: f64) -> f64 {
        let n = omega / TAU;
        let j = self.advance_ratio(omega, ship_speed);
        let kq = if j.is_finite() { self.kq(j) } else { 0.0 };
        kq * self.water_density * n * n.abs() * self.diameter.powi(5)
    }
}

impl PropellerParams {
    /// The gradient (∂/∂ω (per rad/s), ∂/∂V_s (per m/s)) of the torque coefficient K_Q in use
    /// at shaft speed ω and ship speed V_s: (dK_Q/dJ)(∂J/∂ω, ∂J/∂V_s) with ∂J/∂ω = −J/ω and
    /// ∂J/∂V_s = (1 − w)/(|n| D); 0 where K_Q is floored at 0 and at standstill.
    pub fn kq_gradient(&self, omega: f64, ship_speed: f64) -> [f64; 2] {
        let j = self.advance_ratio(omega, ship_speed);
        let k = &self.kq;
        if !j.is_finite() || k[0] + j * (k[1] + j * k[2]) <= 0.0 {
            return [0.0, 0.0];
        }
        let slope = k[1] + 2.0 * k[2] * j;
        let n = omega.abs() / TAU;
        [
            slope * (-j / omega),
            slope * (1.0 - self.wake_fraction) / (n * self.diameter),
        ]
    }

    /// The gradient (∂Q/∂ω (N·m·s/rad), ∂Q/∂V_s (N·s)) of [`PropellerParams::torque`]:
    /// Q = K_Q ρ n|n| D⁵ with n = ω/2π, so ∂Q/∂ω = ρ D⁵ (∂K_Q/∂ω n|n| + K_Q 2|n|/2π).
    pub fn torque_gradient(&self, omega: f64, ship_speed: f64) -> [f64; 2] {
        let n = omega / TAU;
        let j = self.advance_ratio(omega, ship_speed);
        let kq = if j.is_finite() { self.kq(j) } else { 0.0 };
        let [dw, dv] = self.kq_gradient(omega, ship_speed);
        let scale = self.water_density * self.diameter.powi(5);
        [
            scale * (dw * n * n.abs() + kq * 2.0 * n.abs() / TAU),
            scale * dv * n * n.abs(),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn torque_follows_the_open_water_formula_by_hand() {
        let prop = PropellerParams::default();
        // 1600 rpm = 26.667 rev/s; V_a = 9 m/s; J = 9/(26.667·0.57) = 0.59211.
        let omega = 1600.0 * TAU / 60.0;
        let j = 9.0 / (1600.0 / 60.0 * 0.57);
        let kq = 0.045 - 0.015 * j - 0.020 * j * j;
        let by_hand = kq * 1025.0 * (1600.0f64 / 60.0).powi(2) * 0.57f64.powi(5);
        assert!((prop.torque(omega, 10.0) - by_hand).abs() < 1e-9 * by_hand);
        assert!(
            (by_hand - 1250.0).abs() < 60.0,
            "default sized for ~1250 N·m: {by_hand}"
        );
        assert_eq!(prop.torque(-omega, 10.0), -prop.torque(omega, 10.0));
        assert_eq!(prop.torque(0.0, 10.0), 0.0);
        // Bollard pull (V_s = 0): K_Q(0).
        let bollard = 0.045 * 1025.0 * (1600.0f64 / 60.0).powi(2) * 0.57f64.powi(5);
        assert!((prop.torque(omega, 0.0) - bollard).abs() < 1e-9 * bollard);
    }
}

//! Electric drive motor with a PI speed controller: torque command T_c = K_p e + K_i ∫e (e the
//! speed error), limited by the torque–speed characteristic |T| ≤ min(T_rated, P_rated/|ω|), with
//! conditional-integration anti-windup and a first-order torque response of time constant τ.
//! Inputs are constant over a communication step, so each step is integrated exactly.

use serde::{Deserialize, Serialize};

/// Parameters of the drive motor.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MotorParams {
    /// Rated (maximum) torque T_rated (N·m).
    pub rated_torque: f64,
    /// Rated power P_rated (W): above the base speed P_rated/T_rated the torque limit is P/ω.
    pub rated_power: f64,
    /// Proportional gain K_p (N·m·s/rad).
    pub kp: f64,
    /// Integral gain K_i (N·m/rad).
    pub ki: f64,
    /// Torque response time constant τ (s).
    pub time_constant: f64,
    /// Speed set-point ω_ref start value (rad/s).
    pub speed_setpoint: f64,
}

impl Default for MotorParams {
    /// A 250 kW, 1200 N·m motor (base speed ≈ 2000 rpm) that drives the default gear pair at
    /// 2500 rpm, 800 N·m.
    fn default() -> Self {
        Self {
            rated_torque: 1200.0,
            rated_power: 250e3,
            kp: 20.0,
            ki: 400.0,
            time_constant: 2e-3,
            speed_setpoint: 2500.0 * std::f64::consts::PI / 30.0,
        }
    }
}

/// The controller and torque-response state of the motor (its parameters are a
/// [`MotorParams`], passed to each call: stored once, in the FMU's parameter set).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct MotorState {
    /// Integral of the speed error ∫e dt (rad).
    pub integral: f64,
    /// Delivered torque T (N·m).
    pub torque: f64,
}

impl MotorParams {
    /// Torque limit min(T_rated, P_rated/|ω|) at shaft speed ω (N·m).
    pub fn torque_limit(&self, omega: f64) -> f64 {
        if omega.abs() * self.rated_torque > self.rated_power {
            self.rated_power / omega.abs()
        } else {
            self.rated_torque
        }
    }
}

impl MotorParams {
    /// dT_limit/dω, the slope of [`MotorParams::torque_limit`] at shaft speed ω (N·m·s/rad):
    /// −P_rated/(ω|ω|) above the base speed, 0 below it.
    pub fn torque_limit_slope(&self, omega: f64) -> f64 {
        if omega.abs() * self.rated_torque > self.rated_power {
            -self.rated_power / (omega * omega.abs())
        } else {
            0.0
        }
    }
}

impl MotorState {
    /// The state that delivers `torque` (N·m) at zero speed error: the integral at T/K_i, so
    /// that the controller starts without a bump.
    pub fn holding(p: &MotorParams, torque: f64) -> Self {
        Self {
            integral: if p.ki > 0.0 { torque / p.ki } else { 0.0 },
            torque,
        }
    }

    /// Advances the controller and torque response by h (s) with set-point ω_ref and measured
    /// shaft speed ω (rad/s) held constant over the step.
    pub fn step(&mut self, p: &MotorParams, h: f64, setpoint: f64, omega: f64) {
        let e = setpoint - omega;
        let limit = p.torque_limit(omega);
        let unclamped = p.kp * e + p.ki * (self.integral + e * h);
        // Conditional integration: do not integrate further into saturation.
        if unclamped.abs() <= limit || unclamped.signum() != e.signum() {
            self.integral += e * h;
        }
        let command = (p.kp * e + p.ki * self.integral).clamp(-limit, limit);
        self.torque += (command - self.torque) * (1.0 - libm::exp(-h / p.time_constant));
    }
}

impl MotorState {
    /// The unclamped command u = K_p e + K_i ∫e (N·m) at set-point ω_ref and speed ω (rad/s).
    pub fn command(&self, p: &MotorParams, setpoint: f64, omega: f64) -> f64 {
        p.kp * (setpoint - omega) + p.ki * self.integral
    }

    /// The conditional-integration relation of [`MotorState::step`]: the controller integrates
    /// unless the command u is beyond the limit and the error e drives it further.
    pub fn integrates(&self, p: &MotorParams, setpoint: f64, omega: f64) -> bool {
        let e = setpoint - omega;
        let u = self.command(p, setpoint, omega);
        u.abs() <= p.torque_limit(omega) || u.signum() != e.signum()
    }

    /// The continuous-time equations of [`MotorState::step`] (Model Exchange), with the
    /// relation [`MotorState::integrates`] given (frozen between events, as FMI's
    /// continuous-time mode requires: evaluated afresh it would chatter on the limit):
    /// d∫e/dt = e while integrating, else 0; dT/dt = (clamp(u, ±T_limit) − T)/τ.
    /// Returns [d∫e/dt (rad/s), dT/dt (N·m/s)].
    pub fn rates(&self, p: &MotorParams, setpoint: f64, omega: f64, integrating: bool) -> [f64; 2] {
        let e = setpoint - omega;
        let limit = p.torque_limit(omega);
        let u = self.command(p, setpoint, omega);
        [
            if integrating { e } else { 0.0 },
            (u.clamp(-limit, limit) - self.torque) / p.time_constant,
        ]
    }

    /// The directional derivative of [`MotorState::rates`] along `d_state` = (d∫e (rad),
    /// dT (N·m)) and the input derivatives `d_setpoint`, `d_omega` (rad/s), on the branch of the
    /// point: the frozen relation `integrating`, the side of the torque limit the command is
    /// on. Returns [d(d∫e/dt) (rad/s), d(dT/dt) (N·m/s)].
    #[allow(clippy::too_many_arguments)]
    pub fn rates_tangent(
        &self,
        p: &MotorParams,
        setpoint: f64,
        omega: f64,
        integrating: bool,
        d_state: [f64; 2],
        d_setpoint: f64,
        d_omega: f64,
    ) -> [f64; 2] {
        let de = d_setpoint - d_omega;
        let limit = p.torque_limit(omega);
        let d_limit = p.torque_limit_slope(omega) * d_omega;
        let u = self.command(p, setpoint, omega);
        let du = p.kp * de + p.ki * d_state[0];
        let d_command = if u > limit {
            d_limit
        } else if u < -limit {
            -d_limit
        } else {
            du
        };
        [
            if integrating { de } else { 0.0 },
            (d_command - d_state[1]) / p.time_constant,
        ]
    }

    /// The command's margins to the two limits [T_limit − u, T_limit + u] (N·m): the right-hand
    /// side of [`MotorState::rates`] switches where one of them changes sign.
    pub fn limit_margins(&self, p: &MotorParams, setpoint: f64, omega: f64) -> [f64; 2] {
        let (limit, u) = (p.torque_limit(omega), self.command(p, setpoint, omega));
        [limit - u, limit + u]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A rotor of inertia J under the motor against a linear load T_L = c ω reaches the
    /// set-point exactly (integral action), with the motor torque equal to c ω_ref.
    #[test]
    fn reaches_the_set_point_with_the_load_torque_by_hand() {
        let p = MotorParams::default();
        let mut m = MotorState::default();
        let (j, c, h) = (0.5, 3.0, 1e-4);
        let setpoint = 200.0;
        let mut omega = 0.0;
        for _ in 0..200_000 {
            m.step(&p, h, setpoint, omega);
            omega += h * (m.torque - c * omega) / j;
        }
        assert!((omega - setpoint).abs() < 1e-6 * setpoint, "speed {omega}");
        assert!(
            (m.torque - c * setpoint).abs() < 1e-3,
            "torque {}",
            m.torque
        );
    }

    #[test]
    fn torque_is_limited_by_the_characteristic() {
        let p = MotorParams::default();
        let mut m = MotorState::default();
        for _ in 0..1000 {
            m.step(&p, 1e-3, 1000.0, 300.0);
        }
        let limit = 250e3 / 300.0;
        assert!(
            (m.torque - limit).abs() < 1e-6 * limit,
            "torque {} vs {limit}",
            m.torque
        );
        assert_eq!(p.torque_limit(10.0), 1200.0);
    }
}

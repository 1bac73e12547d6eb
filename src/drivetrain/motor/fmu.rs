//! The electric drive motor as an [`FmuModel`]: PI speed controller, torque–speed limit and
//! first-order torque response ([`MotorState`]). Its variables are [`super::variables`]; the
//! cdylib that exports it is the workspace member `fmus/drive_motor`.
//!
//! The torque output is a state (no direct feedthrough from the inputs): it changes only in
//! `fmi2DoStep`. Inputs are held over a communication step; the step is integrated in sub-steps
//! of at most τ/20 so that the result does not depend on the communication step beyond the
//! holding of the inputs.

use super::physics::{MotorParams, MotorState};
use super::variables;
use crate::drivetrain::fmu::drivetrain_fmu_items;
use crate::drivetrain::DrivetrainFmuError;
use crate::variables::check_all;
use crate::variables::DependencyKind::{self, Constant, Dependent, Discrete, Fixed};
use beveloid_fmi::fmi::{DefaultExperiment, FmuModel, ModelInfo, StepError};
use serde::{Deserialize, Serialize};

/// Parameters and inputs of the motor FMU.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MotorFmuParams {
    /// The motor (its `speed_setpoint` is the `speed.setpoint` input).
    pub motor: MotorParams,
    /// Torque at the start time (N·m).
    pub initial_torque: f64,
    /// Measured shaft speed ω (rad/s), the `shaft.speed` input.
    pub shaft_speed: f64,
}

impl Default for MotorFmuParams {
    /// The default motor at its set-point (2500 rpm), starting from zero torque.
    fn default() -> Self {
        let motor = MotorParams::default();
        Self {
            shaft_speed: motor.speed_setpoint,
            motor,
            initial_torque: 0.0,
        }
    }
}

/// Outputs of the motor FMU.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotorOutputs {
    /// Delivered torque T (N·m).
    pub torque: f64,
    /// Torque limit at the measured speed (N·m).
    pub torque_limit: f64,
    /// Speed error ω_ref − ω (rad/s).
    pub speed_error: f64,
    /// Mechanical power T ω (W).
    pub power: f64,
}

/// The drive-motor FMU.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MotorFmu {
    params: MotorFmuParams,
    state: MotorState,
    time: f64,
    /// Model Exchange: the conditional-integration relation ([`MotorState::integrates`]) as
    /// evaluated at the last event, frozen in continuous-time mode.
    integrating: bool,
}

static INFO: ModelInfo = ModelInfo {
    model_name: "DriveMotor",
    model_identifier: "drive_motor",
    description: "Electric drive motor: PI speed controller with anti-windup, torque-speed limit \
                  min(T_rated, P_rated/|omega|), first-order torque response",
    generation_tool: "beveloid-gear-fmu (Rust)",
    default_experiment: DefaultExperiment {
        start_time: 0.0,
        stop_time: 1.0,
        tolerance: 1e-7,
        step_size: 1e-4,
    },
    user_guide: &[(
        "Connections",
        &[
            "speed.setpoint [rad/s] and shaft.speed [rad/s] (from the gear's pinion.speed); \
             motor.torque [N.m] to the gear's drive.torque. The torque is a state (PI \
             controller with anti-windup and a first-order lag) and changes only in a DoStep; \
             motor.speed_error, motor.torque_limit and motor.power follow the speed inputs at \
             once.",
        ],
    )],
};

const MAGIC: &[u8; 8] = b"BVMOTOR\0";
/// Version 2: the state no longer carries a second copy of the motor's parameters; 3: the
/// CRC-64 frame checksum; 4: the frozen Model Exchange relation.
const FORMAT_VERSION: u32 = 4;

impl MotorFmu {
    /// The controller and torque-response state.
    pub fn state(&self) -> &MotorState {
        &self.state
    }
}

/// Most sub-steps of τ/20 one `fmi2DoStep` of the motor takes (a fraction of a second of CPU);
/// a longer step fails at once, before any work, with `fmi2Discard` (retryable).
pub const MAX_SUBSTEPS_PER_CALL: u64 = 20_000_000;

impl FmuModel for MotorFmu {
    drivetrain_fmu_items!(MotorFmuParams, MotorOutputs);

    fn exit_initialization(
        params: MotorFmuParams,
        start_time: f64,
        _stop_time: Option<f64>,
    ) -> Result<Self, DrivetrainFmuError> {
        check_all(Self::variables(), &params)?;
        let state = MotorState::holding(&params.motor, params.initial_torque);
        let motor = &params.motor;
        Ok(Self {
            integrating: state.integrates(motor, motor.speed_setpoint, params.shaft_speed),
            state,
            params,
            time: start_time,
        })
    }

    fn set_inputs(&mut self, params: &MotorFmuParams) -> Result<(), DrivetrainFmuError> {
        self.params.shaft_speed = params.shaft_speed;
        self.params.motor.speed_setpoint = params.motor.speed_setpoint;
        Ok(())
    }

    fn outputs(&self) -> MotorOutputs {
        let omega = self.params.shaft_speed;
        MotorOutputs {
            torque: self.state.torque,
            torque_limit: self.params.motor.torque_limit(omega),
            speed_error: self.params.motor.speed_setpoint - omega,
            power: self.state.torque * omega,
        }
    }

    /// The only failure of a step is the work budget ([`MAX_SUBSTEPS_PER_CALL`]), which a
    /// shorter communication step meets: it is retryable.
    fn do_step(&mut self, t_end: f64) -> Result<(), StepError> {
        let h = t_end - self.time;
        if h > 0.0 {
            // The sub-step count must not depend on the rounding of the communication points
            // (a master's t + h may come out an ulp above a multiple of τ/20).
            let max_sub = self.params.motor.time_constant / 20.0;
            let n = (h / max_sub * (1.0 - 1e-9)).ceil().max(1.0);
            if n.is_nan() || n > MAX_SUBSTEPS_PER_CALL as f64 {
                return Err(StepError::retryable(DrivetrainFmuError::SubStepBudget {
                    h,
                    n,
                    sub_step: max_sub,
                    budget: MAX_SUBSTEPS_PER_CALL,
                }));
            }
            let (motor, omega) = (&self.params.motor, self.params.shaft_speed);
            for _ in 0..n as u64 {
                self.state.step(motor, h / n, motor.speed_setpoint, omega);
            }
        }
        self.time = t_end;
        Ok(())
    }

    /// [∫e (rad), T (N·m)].
    fn continuous_states(&self, x: &mut [f64]) {
        x.copy_from_slice(&[self.state.integral, self.state.torque]);
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), DrivetrainFmuError> {
        self.state.integral = x[0];
        self.state.torque = x[1];
        Ok(())
    }

    /// [`MotorState::rates`] with the current inputs and the frozen relation.
    fn derivatives(&self, dx: &mut [f64]) {
        let (motor, omega) = (&self.params.motor, self.params.shaft_speed);
        let rates = self
            .state
            .rates(motor, motor.speed_setpoint, omega, self.integrating);
        dx.copy_from_slice(&rates);
    }

    const PROVIDES_DERIVATIVES: bool = true;

    /// The exact derivatives ([`MotorState::rates_tangent`], [`MotorParams::torque_limit_slope`])
    /// along the states (∫e, T) and the inputs (speed.setpoint, shaft.speed).
    fn directional_derivative(
        &self,
        dx: &[f64],
        du: &[f64],
        d_derivatives: &mut [f64],
    ) -> Option<MotorOutputs> {
        let (&[di, dt], &[d_setpoint, d_omega]) = (dx, du) else {
            return None;
        };
        let (motor, omega) = (&self.params.motor, self.params.shaft_speed);
        let rates = self.state.rates_tangent(
            motor,
            motor.speed_setpoint,
            omega,
            self.integrating,
            [di, dt],
            d_setpoint,
            d_omega,
        );
        d_derivatives.copy_from_slice(&rates);
        Some(MotorOutputs {
            torque: dt,
            torque_limit: motor.torque_limit_slope(omega) * d_omega,
            speed_error: d_setpoint - d_omega,
            power: dt * omega + self.state.torque * d_omega,
        })
    }

    /// The integral's rate is the speed error or 0, as the relation frozen at the last event
    /// says (`discrete`); the torque's rate follows the command inside the limits and the limit
    /// beyond them.
    fn dependencies(unknown: &str) -> Option<Vec<(&'static str, DependencyKind)>> {
        Some(match unknown {
            "der(motor.integral)" => vec![("speed.setpoint", Discrete), ("shaft.speed", Discrete)],
            "der(motor.torque)" => vec![
                ("motor.integral", Dependent),
                ("motor.torque", Fixed),
                ("speed.setpoint", Dependent),
                ("shaft.speed", Dependent),
            ],
            "motor.torque" => vec![("motor.torque", Constant)],
            "motor.torque_limit" => vec![("shaft.speed", Dependent)],
            "motor.speed_error" => vec![("speed.setpoint", Constant), ("shaft.speed", Constant)],
            "motor.power" => vec![("motor.torque", Dependent), ("shaft.speed", Dependent)],
            _ => return None,
        })
    }

    /// Re-evaluates the conditional-integration relation at the event.
    fn update_discrete_states(&mut self) {
        let (motor, omega) = (&self.params.motor, self.params.shaft_speed);
        self.integrating = self.state.integrates(motor, motor.speed_setpoint, omega);
    }

    /// [`MotorState::limit_margins`] with the current inputs.
    fn event_indicators(&self, z: &mut [f64]) {
        let (motor, omega) = (&self.params.motor, self.params.shaft_speed);
        z.copy_from_slice(&self.state.limit_margins(motor, motor.speed_setpoint, omega));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The FMU driving a rotor J against a linear load c ω, stepped like a master would
    /// (inputs held over each communication step), settles at the set-point with T = c ω_ref;
    /// with a set-point above what the rated power can hold, at ω = sqrt(P_rated/c).
    #[test]
    fn steady_speed_under_a_linear_load_by_hand() {
        for (setpoint, expect_speed) in [(200.0, 200.0), (400.0, (250e3f64 / 3.0).sqrt())] {
            let mut p = MotorFmuParams::default();
            p.motor.speed_setpoint = setpoint;
            p.shaft_speed = 0.0;
            let mut fmu = MotorFmu::exit_initialization(p.clone(), 0.0, None).unwrap();
            let (j, c, h) = (0.5, 3.0, 1e-4);
            let mut omega = 0.0;
            for k in 0..100_000 {
                let torque = fmu.outputs().torque;
                fmu.do_step((k + 1) as f64 * h).unwrap();
                omega += h * (torque - c * omega) / j;
                p.shaft_speed = omega;
                fmu.set_inputs(&p).unwrap();
            }
            assert!(
                (omega - expect_speed).abs() < 1e-6 * expect_speed,
                "set-point {setpoint}: speed {omega} vs {expect_speed}"
            );
            let torque = fmu.outputs().torque;
            assert!(
                (torque - c * expect_speed).abs() < 1e-4 * c * expect_speed,
                "torque {torque}"
            );
        }
    }

    #[test]
    fn initial_torque_starts_without_a_bump_and_state_round_trips() {
        let p = MotorFmuParams {
            initial_torque: 500.0,
            ..MotorFmuParams::default()
        };
        let mut fmu = MotorFmu::exit_initialization(p, 0.0, None).unwrap();
        assert_eq!(fmu.outputs().torque, 500.0);
        fmu.do_step(0.01).unwrap();
        // Zero speed error: the command stays at the initial torque.
        assert!((fmu.outputs().torque - 500.0).abs() < 1e-9);
        let bytes = MotorFmu::snapshot_to_bytes(&fmu.snapshot());
        let back = MotorFmu::snapshot_from_bytes(&bytes).unwrap();
        assert_eq!(back, fmu);
    }
}

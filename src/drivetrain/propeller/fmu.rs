//! The marine propeller load as an [`FmuModel`]: a static open-water map
//! ([`PropellerParams::torque`]) from shaft speed and ship speed to shaft torque. Its variables
//! are [`super::variables`]; the cdylib that exports it is the workspace member
//! `fmus/marine_propeller`.
//!
//! The torque is a direct function of the inputs (direct feedthrough): after `fmi2SetReal` of
//! `shaft.speed`, `fmi2GetReal` of `shaft.torque` already gives the new value. There is no
//! state besides the time.

use super::physics::PropellerParams;
use super::variables;
use crate::drivetrain::fmu::drivetrain_fmu_items;
use crate::drivetrain::DrivetrainFmuError;
use crate::variables::check_all;
use crate::variables::DependencyKind::{self, Dependent};
use beveloid_fmi::fmi::{DefaultExperiment, FmuModel, ModelInfo, StepError};
use serde::{Deserialize, Serialize};

/// Parameters and inputs of the propeller FMU.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PropellerFmuParams {
    /// The propeller (its `ship_speed` is the `ship.speed` input).
    pub propeller: PropellerParams,
    /// Shaft speed ω (rad/s), the `shaft.speed` input.
    pub shaft_speed: f64,
}

impl Default for PropellerFmuParams {
    /// The default propeller at 1600 rpm: the gear-side speed of the default gear pair at
    /// 2500 rpm (32/50 teeth).
    fn default() -> Self {
        Self {
            propeller: PropellerParams::default(),
            shaft_speed: 1600.0 * std::f64::consts::PI / 30.0,
        }
    }
}

/// Outputs of the propeller FMU.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PropellerOutputs {
    /// Shaft torque Q (N·m), with the sign of ω.
    pub torque: f64,
    /// Torque coefficient K_Q(J) in use (-).
    pub kq: f64,
    /// Absorbed power Q ω (W).
    pub power: f64,
}

/// The marine propeller FMU; its state (parameters with the current inputs, and the time) is
/// itself.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PropellerFmu {
    params: PropellerFmuParams,
    time: f64,
}

static INFO: ModelInfo = ModelInfo {
    model_name: "MarinePropeller",
    model_identifier: "marine_propeller",
    description:
        "Marine propeller load in open water: Q = K_Q(J) rho n^2 D^5, J = V_s(1 - w)/(n D), \
                  quadratic K_Q(J)",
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
            "shaft.speed [rad/s] from the gear's gear.speed (or a shaft's flange_b.speed), \
             ship.speed [m/s]; shaft.torque [N.m] to the gear's load.torque. The torque follows \
             its inputs at once (direct feedthrough, no state): it depends on shaft.speed and \
             ship.speed at every communication point.",
        ],
    )],
};

const MAGIC: &[u8; 8] = b"BVPROPS\0";
/// Version 2: the CRC-64 frame checksum.
const FORMAT_VERSION: u32 = 2;

impl FmuModel for PropellerFmu {
    drivetrain_fmu_items!(PropellerFmuParams, PropellerOutputs);

    fn exit_initialization(
        params: PropellerFmuParams,
        start_time: f64,
        _stop_time: Option<f64>,
    ) -> Result<Self, DrivetrainFmuError> {
        check_all(Self::variables(), &params)?;
        Ok(Self {
            params,
            time: start_time,
        })
    }

    fn set_inputs(&mut self, params: &PropellerFmuParams) -> Result<(), DrivetrainFmuError> {
        self.params.shaft_speed = params.shaft_speed;
        self.params.propeller.ship_speed = params.propeller.ship_speed;
        Ok(())
    }

    fn outputs(&self) -> PropellerOutputs {
        let (omega, vs) = (self.params.shaft_speed, self.params.propeller.ship_speed);
        let propeller = &self.params.propeller;
        let j = propeller.advance_ratio(omega, vs);
        let torque = propeller.torque(omega, vs);
        PropellerOutputs {
            torque,
            kq: if j.is_finite() { propeller.kq(j) } else { 0.0 },
            power: torque * omega,
        }
    }

    fn do_step(&mut self, t_end: f64) -> Result<(), StepError> {
        self.time = t_end;
        Ok(())
    }

    /// The propeller has no continuous state.
    fn continuous_states(&self, _x: &mut [f64]) {}

    fn set_continuous_states(&mut self, _x: &[f64]) -> Result<(), DrivetrainFmuError> {
        Ok(())
    }

    fn derivatives(&self, _dx: &mut [f64]) {}

    const PROVIDES_DERIVATIVES: bool = true;

    /// The exact derivatives of the outputs along the inputs (shaft.speed, ship.speed):
    /// [`PropellerParams::torque_gradient`], [`PropellerParams::kq_gradient`].
    fn directional_derivative(
        &self,
        _dx: &[f64],
        du: &[f64],
        _d_derivatives: &mut [f64],
    ) -> Option<PropellerOutputs> {
        let &[d_omega, d_ship] = du else {
            return None;
        };
        let (omega, vs) = (self.params.shaft_speed, self.params.propeller.ship_speed);
        let propeller = &self.params.propeller;
        let along = |[a, b]: [f64; 2]| a * d_omega + b * d_ship;
        let d_torque = along(propeller.torque_gradient(omega, vs));
        Some(PropellerOutputs {
            torque: d_torque,
            kq: along(propeller.kq_gradient(omega, vs)),
            power: d_torque * omega + propeller.torque(omega, vs) * d_omega,
        })
    }

    /// Every output is a function of both inputs.
    fn dependencies(unknown: &str) -> Option<Vec<(&'static str, DependencyKind)>> {
        match unknown {
            "shaft.torque" | "propeller.kq" | "shaft.power" => {
                Some(vec![("shaft.speed", Dependent), ("ship.speed", Dependent)])
            }
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    #[test]
    fn torque_at_a_given_speed_by_hand() {
        let mut p = PropellerFmuParams::default();
        p.propeller.diameter = 0.5;
        p.propeller.kq = [0.05, -0.02, -0.01];
        p.propeller.wake_fraction = 0.2;
        let mut fmu = PropellerFmu::exit_initialization(p.clone(), 0.0, None).unwrap();
        // 1200 rpm = 20 rev/s, V_s = 8 m/s: V_a = 6.4 m/s, J = 6.4/(20·0.5) = 0.64,
        // K_Q = 0.05 − 0.0128 − 0.004096 = 0.033104, Q = K_Q·1025·20²·0.5⁵ = 424.145 N·m.
        p.shaft_speed = 1200.0 * TAU / 60.0;
        p.propeller.ship_speed = 8.0;
        fmu.set_inputs(&p).unwrap();
        let o = fmu.outputs();
        let by_hand = 0.033104 * 1025.0 * 400.0 * 0.03125;
        assert!((o.torque - by_hand).abs() < 1e-9 * by_hand, "{o:?}");
        assert!((o.kq - 0.033104).abs() < 1e-15);
        assert!((o.power - by_hand * p.shaft_speed).abs() < 1e-6);
        fmu.do_step(0.1).unwrap();
        assert_eq!(fmu.time(), 0.1);
        let bytes = PropellerFmu::snapshot_to_bytes(&fmu.snapshot());
        let back = PropellerFmu::snapshot_from_bytes(&bytes).unwrap();
        let restored = PropellerFmu::from_snapshot(&back).unwrap();
        assert_eq!(restored.outputs(), o);
        assert_eq!(restored.time(), 0.1);
    }

    #[test]
    fn invalid_parameters_are_named() {
        let mut p = PropellerFmuParams::default();
        p.propeller.diameter = -1.0;
        let e = PropellerFmu::exit_initialization(p, 0.0, None).unwrap_err();
        let DrivetrainFmuError::Value(v) = &e else {
            panic!("not a value error: {e:?}");
        };
        assert_eq!((v.name.as_str(), v.value), ("propeller.diameter", -1.0));
        assert!(
            e.to_string()
                .starts_with("propeller.diameter = -1: out of range"),
            "{e}"
        );
    }
}

//! The flexible shaft ([`super`]) as an [`FmuModel`]. Its variables are [`super::variables`];
//! the cdylib that exports it is the workspace member `fmus/flexible_shaft`.

use super::physics::propagator;
use super::variables;
use crate::drivetrain::fmu::drivetrain_fmu_items;
use crate::drivetrain::DrivetrainFmuError;
use crate::variables::check_all;
use crate::variables::DependencyKind::{self, Constant, Fixed};
use beveloid_fmi::fmi::{DefaultExperiment, FmuModel, ModelInfo, StepError};
use serde::{Deserialize, Serialize};

/// Parameters and inputs of the shaft FMU.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShaftFmuParams {
    /// Torsional stiffness k (N·m/rad).
    pub stiffness: f64,
    /// Torsional damping c (N·m·s/rad).
    pub damping: f64,
    /// Inertia J at the driven end (kg·m²).
    pub inertia: f64,
    /// Driven-end speed ω_b at the start time (rad/s).
    pub initial_speed: f64,
    /// Spring torque k φ at the start time (N·m): the initial twist is this over k.
    pub initial_torque: f64,
    /// Driving-flange speed ω_a (rad/s), the `flange_a.speed` input.
    pub speed_a: f64,
    /// Load torque T_b on the driven end, opposing its rotation (N·m), the `flange_b.torque`
    /// input.
    pub torque_b: f64,
    /// What is at the driven end (`shaft.driven_end`): 1 the lumped inertia J, 2 nothing (a
    /// massless coupling whose driven-end speed is the input `flange_b.speed_input`).
    pub driven_end: i32,
    /// Speed of the driven component (rad/s), the `flange_b.speed_input` input (used with
    /// `driven_end = 2`).
    pub speed_b_input: f64,
}

/// `shaft.driven_end` of a massless coupling between two inertia-type components.
pub const DRIVEN_END_COUPLING: i32 = 2;

impl ShaftFmuParams {
    /// The driven end is a massless coupling to an inertia-type component (`driven_end = 2`).
    pub fn is_coupling(&self) -> bool {
        self.driven_end == DRIVEN_END_COUPLING
    }
}

impl Default for ShaftFmuParams {
    /// A flexible coupling and propeller shaft: k = 2·10⁴ N·m/rad, c = 20 N·m·s/rad, 0.5 kg·m²
    /// at the propeller; at rest at the default chain's propeller speed (1600 rpm) with no
    /// twist. Behind the default gear pair (0.055 kg·m² at the gear) its torsional mode is
    /// about 100 Hz with a damping ratio of about 0.3.
    fn default() -> Self {
        let speed = 1600.0 * std::f64::consts::PI / 30.0;
        Self {
            stiffness: 2e4,
            damping: 20.0,
            inertia: 0.5,
            initial_speed: speed,
            initial_torque: 0.0,
            speed_a: speed,
            torque_b: 0.0,
            driven_end: 1,
            speed_b_input: speed,
        }
    }
}

/// Outputs of the shaft FMU.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShaftOutputs {
    /// Torque at flange `a` T_s = k φ + c (ω_a − ω_b), a load opposing the driving side's
    /// rotation (N·m).
    pub torque_a: f64,
    /// Driven-end speed ω_b (rad/s).
    pub speed_b: f64,
    /// Twist φ (rad).
    pub twist: f64,
    /// Spring torque k φ (N·m).
    pub spring_torque: f64,
    /// Torque the shaft applies to its driven end in the direction of rotation,
    /// k φ + c (ω_a − ω_b) (N·m): the same as `torque_a` (no inertia between the spring and
    /// flange `b` in either mode).
    pub drive_torque_b: f64,
}

/// The flexible-shaft FMU.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShaftFmu {
    params: ShaftFmuParams,
    /// Twist φ (rad).
    twist: f64,
    /// Driven-end speed ω_b (rad/s).
    speed_b: f64,
    time: f64,
}

static INFO: ModelInfo = ModelInfo {
    model_name: "FlexibleShaft",
    model_identifier: "flexible_shaft",
    description: "Torsionally flexible shaft: spring-damper from the driving flange (speed in, \
                  torque out) to a lumped inertia at the driven end (torque in, speed out), or \
                  (shaft.driven_end = 2) to a driven inertia-type component (speed in, torque \
                  out)",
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
            "flange_a.speed [rad/s] from the gear's gear.speed, flange_b.torque [N.m] from the \
             propeller's shaft.torque; flange_a.torque to the gear's load.torque (it follows \
             flange_a.speed at once through the damper), flange_b.speed to the propeller's \
             shaft.speed (a state).",
            "Between two gear pairs (shaft.driven_end = 2): flange_a.speed from the first \
             pair's gear.speed, flange_a.torque to its load.torque; flange_b.speed_input from \
             the second pair's pinion.speed, flange_b.drive_torque to its drive.torque. The \
             shaft is then massless (its inertia belongs to the gears): only the twist is a \
             state.",
        ],
    )],
};

const MAGIC: &[u8; 8] = b"BVSHAFT\0";
/// Version 2: the CRC-64 frame checksum; 3: `driven_end` and `speed_b_input`.
const FORMAT_VERSION: u32 = 3;

impl ShaftFmu {
    /// Twist φ (rad) and driven-end speed ω_b (rad/s).
    pub fn state(&self) -> (f64, f64) {
        (self.twist, self.speed_b)
    }
}

impl FmuModel for ShaftFmu {
    drivetrain_fmu_items!(ShaftFmuParams, ShaftOutputs);

    fn exit_initialization(
        params: ShaftFmuParams,
        start_time: f64,
        _stop_time: Option<f64>,
    ) -> Result<Self, DrivetrainFmuError> {
        check_all(Self::variables(), &params)?;
        Ok(Self {
            twist: params.initial_torque / params.stiffness,
            speed_b: if params.is_coupling() {
                params.speed_b_input
            } else {
                params.initial_speed
            },
            params,
            time: start_time,
        })
    }

    fn set_inputs(&mut self, params: &ShaftFmuParams) -> Result<(), DrivetrainFmuError> {
        self.params.speed_a = params.speed_a;
        self.params.torque_b = params.torque_b;
        self.params.speed_b_input = params.speed_b_input;
        if self.params.is_coupling() {
            self.speed_b = params.speed_b_input;
        }
        Ok(())
    }

    fn outputs(&self) -> ShaftOutputs {
        let p = &self.params;
        let spring = p.stiffness * self.twist;
        let torque = spring + p.damping * (p.speed_a - self.speed_b);
        ShaftOutputs {
            torque_a: torque,
            speed_b: self.speed_b,
            twist: self.twist,
            spring_torque: spring,
            drive_torque_b: torque,
        }
    }

    fn do_step(&mut self, t_end: f64) -> Result<(), StepError> {
        let h = t_end - self.time;
        if h > 0.0 && self.params.is_coupling() {
            // Both flange speeds are inputs, held over the step: the twist grows linearly.
            self.twist += (self.params.speed_a - self.speed_b) * h;
            if !self.twist.is_finite() {
                return Err(StepError::fatal(DrivetrainFmuError::NotFinite {
                    what: "shaft twist",
                }));
            }
        } else if h > 0.0 {
            let p = &self.params;
            let (phi_eq, w_eq) = (p.torque_b / p.stiffness, p.speed_a);
            let e = propagator(p.stiffness, p.damping, p.inertia, h);
            let (d0, d1) = (self.twist - phi_eq, self.speed_b - w_eq);
            self.twist = phi_eq + e[0][0] * d0 + e[0][1] * d1;
            self.speed_b = w_eq + e[1][0] * d0 + e[1][1] * d1;
            if !(self.twist.is_finite() && self.speed_b.is_finite()) {
                return Err(StepError::fatal(DrivetrainFmuError::NotFinite {
                    what: "shaft state",
                }));
            }
        }
        self.time = t_end;
        Ok(())
    }

    /// [φ (rad), ω_b (rad/s)].
    fn continuous_states(&self, x: &mut [f64]) {
        x.copy_from_slice(&[self.twist, self.speed_b]);
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), DrivetrainFmuError> {
        self.twist = x[0];
        // As a coupling the second state is the input flange_b.speed_input, not integrated.
        self.speed_b = if self.params.is_coupling() {
            self.params.speed_b_input
        } else {
            x[1]
        };
        Ok(())
    }

    /// dφ/dt = ω_a − ω_b, dω_b/dt = (k φ + c (ω_a − ω_b) − T_b)/J: the equations
    /// [`propagator`] integrates exactly over a Co-Simulation step.
    fn derivatives(&self, dx: &mut [f64]) {
        let p = &self.params;
        let slip = p.speed_a - self.speed_b;
        dx[0] = slip;
        dx[1] = if p.is_coupling() {
            0.0
        } else {
            (p.stiffness * self.twist + p.damping * slip - p.torque_b) / p.inertia
        };
    }

    const PROVIDES_DERIVATIVES: bool = true;

    /// The exact derivatives of the linear equations along the states (φ, ω_b) and the inputs
    /// (flange_a.speed, flange_b.torque, flange_b.speed_input). As a coupling
    /// (`shaft.driven_end = 2`) ω_b is the input flange_b.speed_input, and the second state
    /// neither moves nor matters.
    fn directional_derivative(
        &self,
        dx: &[f64],
        du: &[f64],
        d_derivatives: &mut [f64],
    ) -> Option<ShaftOutputs> {
        let (&[d_twist, d_state_b], &[d_speed_a, d_torque_b, d_speed_b_input]) = (dx, du) else {
            return None;
        };
        let p = &self.params;
        let d_speed_b = if p.is_coupling() {
            d_speed_b_input
        } else {
            d_state_b
        };
        let d_slip = d_speed_a - d_speed_b;
        let d_spring = p.stiffness * d_twist;
        let d_torque = d_spring + p.damping * d_slip;
        d_derivatives[0] = d_slip;
        d_derivatives[1] = if p.is_coupling() {
            0.0
        } else {
            (d_torque - d_torque_b) / p.inertia
        };
        Some(ShaftOutputs {
            torque_a: d_torque,
            speed_b: d_speed_b,
            twist: d_twist,
            spring_torque: d_spring,
            drive_torque_b: d_torque,
        })
    }

    /// Linear equations: every factor is a parameter (`fixed`) or 1 (`constant`); a factor
    /// that is 1 in one mode of `shaft.driven_end` and 0 in the other (the driven-end speed is
    /// the state flange_b.speed or the input flange_b.speed_input) is `fixed`.
    fn dependencies(unknown: &str) -> Option<Vec<(&'static str, DependencyKind)>> {
        let torque = || {
            vec![
                ("shaft.twist", Fixed),
                ("flange_b.speed", Fixed),
                ("flange_a.speed", Fixed),
                ("flange_b.speed_input", Fixed),
            ]
        };
        Some(match unknown {
            "der(shaft.twist)" => vec![
                ("flange_a.speed", Constant),
                ("flange_b.speed", Fixed),
                ("flange_b.speed_input", Fixed),
            ],
            "der(flange_b.speed)" => vec![
                ("shaft.twist", Fixed),
                ("flange_b.speed", Fixed),
                ("flange_a.speed", Fixed),
                ("flange_b.torque", Fixed),
            ],
            "flange_a.torque" | "flange_b.drive_torque" => torque(),
            "flange_b.speed" => vec![("flange_b.speed", Fixed), ("flange_b.speed_input", Fixed)],
            "shaft.twist" => vec![("shaft.twist", Constant)],
            "shaft.spring_torque" => vec![("shaft.twist", Fixed)],
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shaft(k: f64, c: f64, j: f64) -> ShaftFmu {
        let p = ShaftFmuParams {
            stiffness: k,
            damping: c,
            inertia: j,
            initial_speed: 0.0,
            initial_torque: 0.0,
            speed_a: 0.0,
            torque_b: 0.0,
            driven_end: 1,
            speed_b_input: 0.0,
        };
        ShaftFmu::exit_initialization(p, 0.0, None).unwrap()
    }

    /// As a coupling (`driven_end = 2`) between two speeds held over each step, the twist
    /// grows by (ω_a − ω_b) h per step, whatever the inertia; both flange torques are
    /// k φ + c (ω_a − ω_b), and the driven-end speed is the input.
    #[test]
    fn coupling_twists_by_the_speed_difference() {
        let mut s = shaft(2e4, 20.0, 0.5);
        let mut p = s.params().clone();
        p.driven_end = DRIVEN_END_COUPLING;
        s = ShaftFmu::exit_initialization(p.clone(), 0.0, None).unwrap();
        p.speed_a = 100.0;
        p.speed_b_input = 99.0;
        s.set_inputs(&p).unwrap();
        for i in 1..=100 {
            s.do_step(f64::from(i) * 1e-3).unwrap();
        }
        let o = s.outputs();
        assert!((o.twist - 0.1).abs() < 1e-12, "{o:?}");
        assert_eq!(o.speed_b, 99.0);
        let torque = 2e4 * o.twist + 20.0 * 1.0;
        assert!((o.torque_a - torque).abs() < 1e-9, "{o:?}");
        assert_eq!(o.drive_torque_b, o.torque_a);
        let mut dx = [f64::NAN; 2];
        s.derivatives(&mut dx);
        assert_eq!(dx, [1.0, 0.0]);
        let bytes = ShaftFmu::snapshot_to_bytes(&s.snapshot());
        assert_eq!(ShaftFmu::snapshot_from_bytes(&bytes).unwrap(), s);
        // A driven end that is neither 1 nor 2 is refused.
        let mut bad = p.clone();
        bad.driven_end = 3;
        assert!(ShaftFmu::exit_initialization(bad, 0.0, None).is_err());
    }

    /// Flange a held still, the far end released from a twist: a damped oscillator
    /// J φ'' + c φ' + k φ = 0 with the closed-form solution, whatever the step.
    #[test]
    fn free_vibration_matches_the_closed_form_for_any_step() {
        let (k, c, j): (f64, f64, f64) = (2e4, 20.0, 0.5);
        let wn = (k / j).sqrt();
        let zeta = c / (2.0 * (k * j).sqrt());
        let wd = wn * (1.0 - zeta * zeta).sqrt();
        let phi0 = 1e-3;
        let exact = |t: f64| {
            phi0 * libm::exp(-zeta * wn * t)
                * (libm::cos(wd * t) + zeta * wn / wd * libm::sin(wd * t))
        };
        for h in [1e-5f64, 1e-4, 3.7e-3] {
            let mut s = shaft(k, c, j);
            s.twist = phi0;
            let n = (0.1 / h).round() as usize;
            for i in 1..=n {
                s.do_step(i as f64 * h).unwrap();
            }
            let t = n as f64 * h;
            let err = (s.twist - exact(t)).abs();
            assert!(err < 1e-12, "h {h}: twist {} vs {}", s.twist, exact(t));
        }
        // Overdamped and critically damped cases decay monotonically to zero twist.
        for c in [2.0 * (k * j).sqrt(), 10.0 * (k * j).sqrt()] {
            let mut s = shaft(k, c, j);
            s.twist = phi0;
            s.do_step(1.0).unwrap();
            assert!(s.twist.abs() < 1e-6 * phi0, "c {c}: {}", s.twist);
        }
    }

    /// Driven at a constant speed against a constant load torque, the shaft settles at the
    /// twist T_b/k and the far end at the flange speed; the flange torque is then T_b.
    #[test]
    fn steady_twist_by_hand() {
        let mut s = shaft(2e4, 20.0, 0.5);
        let mut p = s.params().clone();
        p.speed_a = 150.0;
        p.torque_b = 1200.0;
        s.set_inputs(&p).unwrap();
        s.do_step(2.0).unwrap();
        let o = s.outputs();
        assert!((o.twist - 0.06).abs() < 1e-12, "{o:?}");
        assert!((o.speed_b - 150.0).abs() < 1e-9);
        assert!((o.torque_a - 1200.0).abs() < 1e-8);
        let bytes = ShaftFmu::snapshot_to_bytes(&s.snapshot());
        assert_eq!(ShaftFmu::snapshot_from_bytes(&bytes).unwrap(), s);
    }
}

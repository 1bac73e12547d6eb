//! The gear pair as an [`FmuModel`]: a thin wrapper of [`Simulation`], exported by the FMU crate
//! `fmus/beveloid_gear`. Its variables are [`super::variables`]; its generated model
//! description is committed beside this file (`modelDescription.xml`, `variables.md`).

use super::variables::{self, Variable};
use super::{SimError, Simulation, Snapshot, SnapshotError};
use crate::dynamics::{Inputs, Outputs, State, NSTATE};
use crate::params::{DriveMode, Params};
use crate::solver::SolverError;
use crate::text::Number;
use crate::variables::{DependencyKind, ValueError};
use beveloid_fmi::fmi::{DefaultExperiment, FmuModel, ModelInfo};
use beveloid_fmi::fmi::{StepError, StepFailure, StepMessage};
use std::fmt;

/// Why the gear FMU refuses a parameter set, an input, a snapshot or states (its
/// [`FmuModel::Error`]); the FMI layer logs its message.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GearFmuError {
    /// A value its variable refuses: the tolerance of `fmi2SetupExperiment` as
    /// `solver.rel_tol` or `solver.abs_tol`.
    #[error(transparent)]
    Value(#[from] ValueError),
    /// The simulation cannot be built, take the inputs or restore the snapshot.
    #[error(transparent)]
    Simulation(#[from] SimError),
    /// Bytes that are not a snapshot of the gear pair.
    #[error(transparent)]
    Snapshot(#[from] SnapshotError),
    /// A step ran out of the work budget of one call: a shorter one can get past it. The
    /// message names the step function ([`StepFailure`]; FMI 2.0's in this `Display`).
    #[error("{}", StepMessage::fmi2(self))]
    WorkBudget {
        /// The budget ([`GearFmu::set_evaluation_budget`]).
        evaluations: u64,
        /// The solver's error.
        #[source]
        error: SimError,
    },
    /// The tolerance cannot be made absolute: the pair has neither backlash nor anything that
    /// moves its mesh ([`Params::tolerance_length`] is 0) and `solver.abs_tol` is not set.
    #[error(
        "mesh.backlash0 = 0 and nothing loads or excites the mesh (no torque, STE or \
         roughness): the tolerance has no length to become solver.abs_tol; set solver.abs_tol"
    )]
    NoToleranceLength,
    /// Continuous states of another length than [`NSTATE`].
    #[error("the gear pair has {NSTATE} states")]
    StateCount {
        /// The number given.
        len: usize,
    },
}

/// [`GearFmuError::WorkBudget`] names the step function.
impl StepFailure for GearFmuError {
    fn fmt_in(&self, do_step: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::WorkBudget { evaluations, error } => write!(
                f,
                "the work budget of one {do_step} ({evaluations} evaluations of the equations \
                 of motion, about 10 s of CPU) is not enough: {error}"
            ),
            e => fmt::Display::fmt(e, f),
        }
    }
}

/// The crossed beveloid gear-pair FMU.
#[derive(Debug, Clone)]
pub struct GearFmu {
    sim: Simulation,
    /// The nominal-speed mode's input warning was given (once per instance).
    warned_nominal_inputs: bool,
    /// Warnings for the importer, taken one by one by the FMI layer.
    warnings: Vec<String>,
}

impl GearFmu {
    fn wrap(sim: Simulation) -> Self {
        Self {
            sim,
            warned_nominal_inputs: false,
            warnings: Vec::new(),
        }
    }

    /// The wrapped simulation.
    pub fn simulation(&self) -> &Simulation {
        &self.sim
    }

    /// Sets the work budget of one step ([`Simulation::set_evaluation_budget`]; default
    /// [`crate::simulation::MAX_EVALUATIONS_PER_CALL`]), e.g. a small one to test the limit.
    pub fn set_evaluation_budget(&mut self, evaluations: u64) {
        self.sim.set_evaluation_budget(evaluations);
    }
}

static INFO: ModelInfo = ModelInfo {
    model_name: "BeveloidGearPair",
    model_identifier: "beveloid_gear",
    description: "Crossed beveloid gear pair: 8-DOF nonlinear dynamics with time-varying mesh \
                  stiffness, backlash, fractal tooth roughness and EHL friction",
    generation_tool: "beveloid-gear-fmu (Rust)",
    default_experiment: DefaultExperiment {
        start_time: 0.0,
        stop_time: 0.1,
        tolerance: 1e-7,
        step_size: 1e-5,
    },
    user_guide: &[
        (
            "Drive modes",
            &[
                "model.drive_mode = 1 (nominal speed, the default): the pinion turns at \
                 operating.speed; the mesh phase follows time and the torsional coordinates are \
                 vibratory. For gear-dynamics studies at an operating point (spectra, Poincare \
                 maps, bifurcations). drive.holding_torque is the torque the speed-holding \
                 drive adds at the pinion: the imbalance of drive.torque and load.torque through \
                 the ratio, friction losses included. Set load.torque = drive.torque * \
                 gear.teeth / pinion.teeth for a balanced operating point: initialization warns \
                 (a log line of status Warning) when the two differ by more than 1 %. A change of \
                 drive.torque or load.torque during the run changes the mesh load but not the \
                 speed; the FMU warns once when that happens.",
                "model.drive_mode = 2 (drivetrain): the speeds follow from the torques and the \
                 inertias; operating.speed is the initial pinion speed (0 starts from rest). Use \
                 it in any chain with a motor and a load.",
            ],
        ),
        (
            "Connections: torques in, speeds out",
            &[
                "Inputs drive.torque [N.m] (on the pinion, positive in its direction of \
                 rotation; from a motor's torque) and load.torque [N.m] (on the gear, positive \
                 opposing its rotation; from a propeller's or a shaft's torque).",
                "Outputs pinion.speed and gear.speed [rad/s] (to the speed inputs of the motor \
                 controller and of the load), pinion.theta and gear.theta (absolute angles in \
                 the drivetrain mode). The speeds are states: no output depends on an input at \
                 a communication point except drive.holding_torque, so a chain with \
                 feedthrough loads has no algebraic loop (see ModelStructure).",
            ],
        ),
        (
            "Communication step",
            &[
                "The FMU integrates the mesh with its own adaptive Dormand-Prince solver and \
                 dense output: the step need not resolve the mesh period nor the mesh and \
                 bearing modes. Inputs are held over a step, so choose the step for the \
                 coupling loops the gear is in: about 1/10 of their fastest time constant, and \
                 a phase lag omega h below about 0.1 rad (100 us for the project's motor -> gear \
                 -> propeller chain).",
                "A step is refused with Discard (fmi2Discard, fmi3Discard) when the solver fails \
                 or needs more than its per-call budget of 2e7 evaluations of the equations of \
                 motion (rejected solver steps included; about 5 to 10 s of CPU on a current \
                 x86_64 core); roll back with fmi2SetFMUstate / fmi3SetFMUState and retry \
                 shorter (fmi2Terminated / terminateSimulation of fmi3DoStep is then false), or \
                 terminate. A communication point must equal the FMU's time within \
                 max(1e-6 h, 1e-12 s, 8 ulp of t); a step too short to change the time at a \
                 large t is a Discard.",
            ],
        ),
        (
            "Outputs are point values",
            &[
                "mesh.dte, mesh.force and the bearing forces are values at the communication \
                 points: content above the Nyquist frequency of the output interval aliases. \
                 The fractal roughness puts energy up to about 160 kHz into mesh.dte (which \
                 contains the static transmission error directly); the bearing forces are \
                 filtered by the supports and alias far less.",
            ],
        ),
    ],
};

impl FmuModel for GearFmu {
    type Params = Params;
    type Outputs = Outputs;
    type Snapshot = Snapshot;
    type Error = GearFmuError;

    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn variables() -> &'static [Variable] {
        variables::variables()
    }

    beveloid_fmi::fmu_guid!(include_str!("modelDescription.xml"));

    /// The tolerance of `fmi2SetupExperiment` becomes `solver.rel_tol` and, times the pair's
    /// [`Params::tolerance_length`] (2·`mesh.backlash0`, at most 10 mesh displacement scales),
    /// `solver.abs_tol` (the angles and rates are held to the absolute tolerance only, so a
    /// relative tolerance alone would not tighten them); either one the importer sets itself,
    /// before or after, is kept. The FMI layer applies it again to the final parameters when
    /// it builds the model, so `abs_tol` follows a backlash set after the tolerance.
    fn apply_tolerance(
        params: &mut Params,
        tolerance: f64,
        explicit: &dyn Fn(&str) -> bool,
    ) -> Result<(), GearFmuError> {
        let length = params.tolerance_length();
        if length <= 0.0 && !explicit("solver.abs_tol") {
            return Err(GearFmuError::NoToleranceLength);
        }
        // Both values are checked, also where an explicit one is kept.
        let mut applied = params.clone();
        variables::set_by_name(&mut applied, "solver.rel_tol", tolerance)?;
        if length > 0.0 {
            variables::set_by_name(&mut applied, "solver.abs_tol", tolerance * length)?;
        }
        if !explicit("solver.rel_tol") {
            params.solver.rel_tol = applied.solver.rel_tol;
        }
        if !explicit("solver.abs_tol") {
            params.solver.abs_tol = applied.solver.abs_tol;
        }
        Ok(())
    }

    fn exit_initialization(
        params: Params,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<Self, GearFmuError> {
        let warnings = variables::initialization_warnings(&params);
        let mut sim = Simulation::with_start_time(params, start_time)?;
        if let Some(stop) = stop_time {
            sim.set_time_limit(stop);
        }
        Ok(Self {
            warnings,
            ..Self::wrap(sim)
        })
    }

    /// Reuses the mesh table of `previous` when no parameter it depends on changed
    /// ([`Simulation::rebuild`]): an input set in initialization mode costs no table build.
    /// The rest of `previous` carries nothing over: before initialization it is as built.
    fn rebuild(
        mut previous: Self,
        params: Params,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<Self, GearFmuError> {
        let warnings = variables::initialization_warnings(&params);
        previous.sim.rebuild(params, start_time)?;
        if let Some(stop) = stop_time {
            previous.sim.set_time_limit(stop);
        }
        previous.warnings = warnings;
        Ok(previous)
    }

    fn params(&self) -> &Params {
        self.sim.params()
    }

    /// In the nominal-speed mode a change of the input torques during the run changes the
    /// mesh load but not the speed (the holding drive absorbs the imbalance): the first such
    /// change gives a warning that names the drivetrain mode, which chains want.
    fn set_inputs(&mut self, params: &Params) -> Result<(), GearFmuError> {
        let inputs = Inputs {
            drive_torque: params.operating.drive_torque,
            load_torque: params.operating.load_torque,
        };
        let before = &self.sim.params().operating;
        let changed =
            (before.drive_torque, before.load_torque) != (inputs.drive_torque, inputs.load_torque);
        let (speed, nominal) = (
            before.speed,
            self.sim.params().model.drive_mode == DriveMode::NominalSpeed,
        );
        self.sim.set_inputs(inputs)?;
        if changed && nominal && !self.warned_nominal_inputs {
            self.warned_nominal_inputs = true;
            self.warnings.push(format!(
                "drive.torque = {} N.m, load.torque = {} N.m set at t = {} s in the nominal-speed \
                 mode (model.drive_mode = 1): the speed stays at operating.speed = {} rad/s and \
                 the torques change only the mesh load (drive.holding_torque absorbs the \
                 imbalance). For speeds that follow the torques, as in a drivetrain chain, set \
                 model.drive_mode = 2. (Reported once.)",
                Number(inputs.drive_torque),
                Number(inputs.load_torque),
                Number(self.sim.time()),
                Number(speed)
            ));
        }
        Ok(())
    }

    fn take_warning(&mut self) -> Option<String> {
        (!self.warnings.is_empty()).then(|| self.warnings.remove(0))
    }

    fn outputs(&self) -> Outputs {
        self.sim.outputs()
    }

    fn time(&self) -> f64 {
        self.sim.time()
    }

    /// Only a step that exhausted the work budget of one call
    /// ([`crate::simulation::MAX_EVALUATIONS_PER_CALL`]) can succeed when retried shorter;
    /// divergence, non-finite values and step-size underflow are final.
    fn do_step(&mut self, t_end: f64) -> Result<(), StepError> {
        self.sim.advance_to(t_end).map_err(|e| match e {
            SimError::Solver(SolverError::TooManySteps { .. }) => {
                StepError::retryable(GearFmuError::WorkBudget {
                    evaluations: self.sim.evaluation_budget(),
                    error: e,
                })
            }
            e => StepError::fatal(GearFmuError::Simulation(e)),
        })
    }

    fn snapshot(&self) -> Snapshot {
        self.sim.snapshot()
    }

    fn restore(&mut self, snapshot: &Snapshot) -> Result<(), GearFmuError> {
        Ok(self.sim.restore(snapshot)?)
    }

    fn from_snapshot(snapshot: &Snapshot) -> Result<Self, GearFmuError> {
        let mut sim = Simulation::with_start_time(snapshot.params.clone(), snapshot.time)?;
        sim.restore(snapshot)?;
        Ok(Self::wrap(sim))
    }

    fn snapshot_to_bytes(snapshot: &Snapshot) -> Vec<u8> {
        snapshot.to_bytes()
    }

    fn snapshot_from_bytes(bytes: &[u8]) -> Result<Snapshot, GearFmuError> {
        Ok(Snapshot::from_bytes(bytes)?)
    }

    fn set_time(&mut self, t: f64) {
        let y = *self.sim.state();
        self.sim.place(t, y);
    }

    /// [q, q̇] (m, rad, m/s, rad/s), the states of [`crate::dynamics::State`].
    fn continuous_states(&self, x: &mut [f64]) {
        x.copy_from_slice(self.sim.state());
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), GearFmuError> {
        let y: State = x
            .try_into()
            .map_err(|_| GearFmuError::StateCount { len: x.len() })?;
        self.sim.place(self.sim.time(), y);
        Ok(())
    }

    /// The equations of motion at (t, x) ([`Simulation::derivatives`]).
    fn derivatives(&self, dx: &mut [f64]) {
        dx.copy_from_slice(&self.sim.derivatives());
    }

    /// [δ − δ_d, δ − δ_c] (m): the drive flanks touch where the first becomes positive, the
    /// coast flanks where the second becomes negative; in between is the dead zone, where the
    /// mesh force (and, with `mesh.damping_in_contact_only`, the mesh damping) is switched off.
    fn event_indicators(&self, z: &mut [f64]) {
        let m = self
            .sim
            .system()
            .mesh_state(self.sim.time(), self.sim.state());
        z[0] = m.delta - m.sample.drive_threshold();
        z[1] = m.delta - m.sample.coast_threshold();
    }

    const PROVIDES_DERIVATIVES: bool = true;

    /// The exact derivative of the equations of motion and the outputs
    /// ([`crate::dynamics::GearPair::directional_derivative`]); the inputs are drive.torque and
    /// load.torque, in that order.
    fn directional_derivative(
        &self,
        dx: &[f64],
        du: &[f64],
        d_derivatives: &mut [f64],
    ) -> Option<Outputs> {
        let seed: State = dx.try_into().ok()?;
        let d_inputs: [f64; 2] = du.try_into().ok()?;
        let (dy, outputs) = self.sim.system().directional_derivative(
            self.sim.time(),
            self.sim.state(),
            &seed,
            d_inputs,
        );
        d_derivatives.copy_from_slice(&dy);
        Some(outputs)
    }

    /// [`variables::dependencies`].
    fn dependencies(unknown: &str) -> Option<Vec<(&'static str, DependencyKind)>> {
        variables::dependencies(unknown)
    }
}

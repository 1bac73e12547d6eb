//! The gear pair's simulation, the API its FMU adapter, the command line and Python wrap: create
//! from parameters, advance to a time, read the outputs, change the inputs, and snapshot/restore
//! the whole state as plain data.
//!
//! The adaptive integrator takes its natural steps and the state at a requested time comes from
//! its dense output, so communication points cost no extra steps; when an input changes, the
//! integrator restarts from the interpolated state at the current time.

#[cfg(feature = "fmu")]
pub mod fmu;
mod snapshot;
pub mod variables;

pub use crate::framing::{fnv1a, frame, unframe};
pub use snapshot::{PayloadError, Snapshot, SnapshotError};

use crate::dynamics::{
    FrictionLaw, GearPair, Inputs, Outputs, State, TorsionalPair, NDOF, NSTATE, THETA_G, THETA_P,
    TRANSLATIONS,
};
use crate::friction::{composite_roughness, XuKahraman, XuKahramanSpec};
use crate::mesh::{self, HarmonicMesh, MeshExcitation};
use crate::params::{Params, SolverMethod};
use crate::solver::{
    Active, Dopri5, Dopri5Options, Integrator, Norm, Restricted, Rk4, SolverError, Tolerances,
};
use crate::text::Number;

/// Why a simulation could not be created or advanced.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    /// A parameter or input value was rejected.
    #[error(transparent)]
    Invalid(#[from] crate::variables::ValueError),
    /// The parameter set describes a gear pair whose mesh cannot be built (e.g. cannot mesh);
    /// the message names the shared mesh parameters by their variable names
    /// ([`variable_names`]).
    #[error("{}", variable_names(&.0.to_string()))]
    Mesh(#[source] mesh::MeshError),
    /// The friction law refuses a value.
    #[error(transparent)]
    Friction(#[from] crate::params::RangeError),
    /// A state to start from has a value that is not finite.
    #[error("the state must be finite")]
    NonFiniteState,
    /// A snapshot that does not fit the model (its vectors, its integrator).
    #[error(transparent)]
    Snapshot(#[from] SnapshotError),
    /// The integrator failed; the simulation stays at the last good time.
    #[error(transparent)]
    Solver(SolverError),
    /// A requested time lies before the current time.
    #[error("requested time {} s lies before the current time {} s", Number(*.requested), Number(*.now))]
    Backwards {
        /// Current time (s).
        now: f64,
        /// Requested time (s).
        requested: f64,
    },
}

/// The integrator in use.
#[derive(Debug, Clone, PartialEq)]
#[allow(clippy::large_enum_variant)] // one per simulation, kept inline for speed
pub enum Method {
    /// Adaptive Dormand–Prince 5(4).
    Dopri5(Dopri5<NSTATE>),
    /// Fixed-step RK4.
    Rk4(Rk4<NSTATE>),
    /// Adaptive Dormand–Prince 5(4) of the torsional states only (`model.translational_dofs`
    /// off: the translations stay at rest), with the error norm over them.
    TorsionalDopri5(Restricted<Dopri5<TORSIONAL_STATES>, NSTATE, TORSIONAL_STATES>),
    /// Fixed-step RK4 of the torsional states only.
    TorsionalRk4(Restricted<Rk4<TORSIONAL_STATES>, NSTATE, TORSIONAL_STATES>),
}

/// Number of torsional states: θ_p, θ_g and their rates.
pub const TORSIONAL_STATES: usize = 4;

/// The torsional states' indices in the full state.
pub const TORSIONAL: [usize; TORSIONAL_STATES] = [THETA_P, THETA_G, NDOF + THETA_P, NDOF + THETA_G];

macro_rules! with_integrator {
    ($m:expr, $i:ident => $body:expr) => {
        match $m {
            Method::Dopri5($i) => $body,
            Method::Rk4($i) => $body,
            Method::TorsionalDopri5($i) => $body,
            Method::TorsionalRk4($i) => $body,
        }
    };
}

/// One integration step of the gear pair: the full integrators step the 16-state system, the
/// torsional ones the 4-state [`TorsionalPair`].
trait GearStep {
    fn step_gear(&mut self, system: &GearPair, t_limit: f64) -> Result<(), SolverError>;
}

impl GearStep for Dopri5<NSTATE> {
    #[inline]
    fn step_gear(&mut self, system: &GearPair, t_limit: f64) -> Result<(), SolverError> {
        self.step(system, t_limit)
    }
}

impl GearStep for Rk4<NSTATE> {
    #[inline]
    fn step_gear(&mut self, system: &GearPair, t_limit: f64) -> Result<(), SolverError> {
        self.step(system, t_limit)
    }
}

impl<I: Integrator<TORSIONAL_STATES>> GearStep for Restricted<I, NSTATE, TORSIONAL_STATES> {
    #[inline]
    fn step_gear(&mut self, system: &GearPair, t_limit: f64) -> Result<(), SolverError> {
        let result = self.inner.step(&TorsionalPair(system), t_limit);
        self.full = self.expand(self.inner.state());
        result
    }
}

/// A running simulation of the gear pair.
#[derive(Debug, Clone)]
pub struct Simulation {
    params: Params,
    system: GearPair,
    method: Method,
    t: f64,
    y: State,
    t_limit: f64,
    evaluation_budget: u64,
    mesh_builds: u64,
    /// (t, y) were set by [`Simulation::place`]: the integrator is not at them.
    placed: bool,
}

/// Per-component tolerances: displacements get `abs_tol`, angles `abs_tol/r`, rates those times a
/// characteristic mesh frequency; angles and angular rates are absolute-only, because in the
/// drivetrain mode they grow without bound while only their difference matters.
fn tolerances(params: &Params, system: &GearPair) -> Tolerances<NSTATE> {
    let s = &params.solver;
    let omega = params.operating.speed.max(10.0) * params.pinion.teeth as f64;
    let mut tol = Tolerances::uniform(s.rel_tol, s.abs_tol);
    for &i in &TRANSLATIONS {
        tol.atol[NDOF + i] = s.abs_tol * omega;
    }
    for i in [THETA_P, THETA_G] {
        let arm = system.normal()[i].abs();
        tol.rtol[i] = 0.0;
        tol.rtol[NDOF + i] = 0.0;
        tol.atol[i] = s.abs_tol / arm;
        tol.atol[NDOF + i] = s.abs_tol * omega / arm;
    }
    tol
}

/// Tolerances of the torsional-only model's four states [θ_p, θ_g, θ̇_p, θ̇_g], measured in the
/// pair's relative coordinates z = [δ_q, ρ, δ̇_q, ρ̇] with the max norm, so that `abs_tol` and
/// `rel_tol` mean for the mesh what they mean for a single-coordinate model of it (e.g. the
/// Kahraman–Singh equation):
///
/// - δ_q = V_θp θ_p + V_θg θ_g (m), the flanks' relative displacement along the line of action
///   (the dynamic transmission error plus the STE), to `abs_tol` + `rel_tol`·|δ_q|, and its rate
///   to `abs_tol`·ω + `rel_tol`·|δ̇_q| (ω the characteristic mesh frequency of [`tolerances`]);
/// - ρ = (m_p a_p + m_g a_g)/(m_p + m_g) (m), the rigid-body rotation as the mass-weighted mean of
///   the arcs a_p = V_θp θ_p, a_g = −V_θg θ_g at the mesh (m_i = J_i/V_θi², so that the kinetic
///   energy is ½(m_p + m_g)ρ̇² + ½m_e δ̇_q²), absolute-only to `abs_tol` and its rate to
///   `abs_tol`·ω, as the angles are in the full model (in the drivetrain mode it grows without
///   bound; at nominal speed it does not move).
///
/// The absolute angles themselves would hold δ_q to `abs_tol` alone whatever `rel_tol` asks
/// for: at `abs_tol` = 10⁻⁴ · `rel_tol` · b₀ that is 10⁴ times tighter than a relative
/// coordinate with the same tolerances, 2.6× the evaluations of the C solver of
/// `benches/c/dp5_ks.c` for 340× its accuracy (docs/benchmarks.md).
fn torsional_tolerances(params: &Params, system: &GearPair) -> Tolerances<TORSIONAL_STATES> {
    let s = &params.solver;
    let omega = params.operating.speed.max(10.0) * params.pinion.teeth as f64;
    let (vp, vg) = (system.normal()[THETA_P], system.normal()[THETA_G]);
    let mp = params.pinion.body(&params.mesh).inertia / (vp * vp);
    let mg = params.gear.body(&params.mesh).inertia / (vg * vg);
    let (wp, wg) = (mp / (mp + mg) * vp, -mg / (mp + mg) * vg);
    Tolerances {
        rtol: [s.rel_tol, 0.0, s.rel_tol, 0.0],
        atol: [s.abs_tol, s.abs_tol, s.abs_tol * omega, s.abs_tol * omega],
        coordinates: Some(Box::new([
            [vp, vg, 0.0, 0.0],
            [wp, wg, 0.0, 0.0],
            [0.0, 0.0, vp, vg],
            [0.0, 0.0, wp, wg],
        ])),
        norm: Norm::Max,
    }
}

/// The friction law of a parameter set: Xu & Kahraman with the pair's materials, oil and
/// composite roughness S = (Ra_p + Ra_g)/2, or none when `model.friction` is off.
fn friction_law(params: &Params) -> Result<FrictionLaw, crate::params::RangeError> {
    if !params.model.friction {
        return Ok(FrictionLaw::None);
    }
    let (p, g) = (&params.pinion, &params.gear);
    let mut spec =
        XuKahramanSpec::steel(params.lubricant.viscosity, composite_roughness(p.ra, g.ra));
    spec.young_modulus_pinion = p.young_modulus;
    spec.poisson_ratio_pinion = p.poisson_ratio;
    spec.young_modulus_gear = g.young_modulus;
    spec.poisson_ratio_gear = g.poisson_ratio;
    spec.mu_max = params.lubricant.friction_limit;
    Ok(FrictionLaw::XuKahraman(XuKahraman::new(&spec)?))
}

/// The part of a parameter set the mesh excitation ([`mesh::build`]: the tabulated stiffness,
/// STE, backlash and contact data) depends on: the parameter set with every field the mesh does
/// not read reset to its default (inputs and the rest of the operating point, lubricant, solver,
/// masses, inertias, densities, supports, mesh damping, degrees of freedom, drive mode). Fields added later
/// count as mesh parameters until excluded here (`tests/init_rebuild.rs` checks the exclusions
/// against fresh builds).
fn mesh_key(params: &Params) -> Params {
    let d = Params::default();
    let mut k = params.clone();
    k.operating = d.operating.clone();
    k.lubricant = d.lubricant.clone();
    k.solver = d.solver.clone();
    k.model.translational_dofs = d.model.translational_dofs;
    k.model.drive_mode = d.model.drive_mode;
    k.mesh.damping_ratio = d.mesh.damping_ratio;
    k.mesh.damping_in_contact_only = d.mesh.damping_in_contact_only;
    for (g, dg) in [(&mut k.pinion, &d.pinion), (&mut k.gear, &d.gear)] {
        g.mass = dg.mass;
        g.inertia = dg.inertia;
        g.density = dg.density;
        g.support_stiffness = dg.support_stiffness;
        g.support_damping = dg.support_damping;
    }
    k
}

/// Whether two parameter sets describe the same model (they may differ in the inputs).
fn same_model(a: &Params, b: &Params) -> bool {
    let strip = |p: &Params| {
        let mut p = p.clone();
        p.operating.drive_torque = 0.0;
        p.operating.load_torque = 0.0;
        p
    };
    strip(a) == strip(b)
}

/// Fields of [`crate::geometry::GearSpec`] that the parameter set holds once for both gears, as
/// the `mesh.*` variables of the same name.
pub const SHARED_GEAR_FIELDS: [&str; 5] = [
    "normal_module",
    "normal_pressure_angle",
    "face_width",
    "addendum_coefficient",
    "tip_clearance_coefficient",
];

/// A geometry message in the variable names of the parameter set: the geometry names every
/// field after its gear ("pinion.tip_clearance_coefficient"), the fields both gears share are
/// the variables `mesh.*` ("mesh.tip_clearance_coefficient").
pub fn variable_names(message: &str) -> String {
    let mut out = message.to_string();
    for field in SHARED_GEAR_FIELDS {
        for gear in ["pinion", "gear"] {
            out = out.replace(&format!("{gear}.{field}"), &format!("mesh.{field}"));
        }
    }
    out
}

/// Smallest adaptive step relative to the largest one; a smaller required step ends the
/// integration with a step-size underflow instead of crawling on.
const MIN_STEP_RATIO: f64 = 1e-9;
/// Most evaluations of the equations of motion one call of [`Simulation::advance_to`] may make
/// (the default of [`Simulation::evaluation_budget`]); beyond it the call returns
/// [`SolverError::TooManySteps`] at the time reached (a solver step starts only while fewer
/// have been made, so one step at most goes over). An evaluation costs 0.25 µs (harmonic or
/// default table) to 0.45 µs (the largest table) on the reference machine, so a call takes at
/// most about 10 s of CPU (5 to 9 s measured). Counting evaluations, not steps, includes the
/// rejected attempts of the adaptive solver, and keeps the limit deterministic.
pub const MAX_EVALUATIONS_PER_CALL: u64 = 20_000_000;
/// Displacement beyond which the pair counts as diverged (m): teeth are millimetres high.
const DIVERGED_DISPLACEMENT: f64 = 0.1;
/// Speed beyond which the pair counts as diverged (rad/s, about 10⁶ rpm).
const DIVERGED_SPEED: f64 = 1e5;

fn divergence_bounds(system: &GearPair) -> [f64; NSTATE] {
    let mut b = [f64::INFINITY; NSTATE];
    for &i in &TRANSLATIONS {
        b[i] = DIVERGED_DISPLACEMENT;
        b[NDOF + i] = DIVERGED_SPEED * DIVERGED_DISPLACEMENT;
    }
    for i in [THETA_P, THETA_G] {
        if !system.is_drivetrain() {
            b[i] = DIVERGED_DISPLACEMENT / system.normal()[i].abs();
        }
        b[NDOF + i] = DIVERGED_SPEED;
    }
    b
}

impl Simulation {
    /// Validates the parameters, builds the model and starts at t = 0 from static equilibrium.
    pub fn new(params: Params) -> Result<Self, SimError> {
        Self::with_start_time(params, 0.0)
    }

    /// As [`Simulation::new`], starting at `t0` (s).
    pub fn with_start_time(params: Params, t0: f64) -> Result<Self, SimError> {
        let system = Self::build_system(&params)?;
        Ok(Self::start(params, system, t0, 1))
    }

    /// Restarts this simulation as [`Simulation::with_start_time`]`(params, t0)` would build
    /// it, reusing its mesh excitation (the expensive part: up to seconds for the largest table)
    /// when none of the parameters the mesh depends on changed; otherwise the mesh is built
    /// anew. The result is the same as that of [`Simulation::with_start_time`]; on an error the
    /// simulation is unchanged.
    pub fn rebuild(&mut self, params: Params, t0: f64) -> Result<(), SimError> {
        if mesh_key(&params) != mesh_key(&self.params) {
            let system = Self::build_system(&params)?;
            *self = Self::start(params, system, t0, self.mesh_builds + 1);
            return Ok(());
        }
        variables::validate(&params)?;
        let friction = friction_law(&params)?;
        // Nothing fails from here on: the mesh moves to the new system.
        let placeholder = MeshExcitation::Harmonic(HarmonicMesh::from_params(&params));
        let mesh = self.system.take_mesh(placeholder);
        let system = GearPair::new(&params, mesh, friction);
        *self = Self::start(params, system, t0, self.mesh_builds);
        Ok(())
    }

    fn start(params: Params, system: GearPair, t0: f64, mesh_builds: u64) -> Self {
        let y0 = system.initial_state(t0);
        let method = Self::build_method(&params, &system, t0, y0);
        Self {
            params,
            system,
            method,
            t: t0,
            y: y0,
            t_limit: f64::INFINITY,
            evaluation_budget: MAX_EVALUATIONS_PER_CALL,
            mesh_builds,
            placed: false,
        }
    }

    /// How many times the mesh excitation was built for this simulation and those it was
    /// rebuilt from ([`Simulation::rebuild`], [`Simulation::restore`] with other mesh
    /// parameters).
    pub fn mesh_builds(&self) -> u64 {
        self.mesh_builds
    }

    fn build_system(params: &Params) -> Result<GearPair, SimError> {
        variables::validate(params)?;
        let mesh = mesh::build(params).map_err(SimError::Mesh)?;
        let friction = friction_law(params)?;
        Ok(GearPair::new(params, mesh, friction))
    }

    /// The integrator of a parameter set: DOPRI5 or RK4 (`solver.method`), of all 16 states or,
    /// with `model.translational_dofs` off, of the four torsional ones only.
    fn build_method(params: &Params, system: &GearPair, t0: f64, y0: State) -> Method {
        let torsional = !params.model.translational_dofs;
        if params.solver.method == SolverMethod::Rk4 {
            let h = params.solver.fixed_step;
            if torsional {
                let view = Restricted::<Rk4<TORSIONAL_STATES>, NSTATE, TORSIONAL_STATES>::restrict;
                let active = Active::new(system, &TORSIONAL, &y0);
                let inner = Rk4::new(&active, t0, view(&TORSIONAL, &y0), h);
                Method::TorsionalRk4(Restricted::new(inner, TORSIONAL, y0))
            } else {
                Method::Rk4(Rk4::new(system, t0, y0, h))
            }
        } else {
            let mut opts = Dopri5Options::new(
                params.solver.rel_tol,
                params.solver.abs_tol,
                params.solver.max_step,
            );
            opts.tol = tolerances(params, system);
            opts.min_step = params.solver.max_step * MIN_STEP_RATIO;
            opts.divergence_bound = divergence_bounds(system);
            if torsional {
                let pick = |v: &[f64; NSTATE]| TORSIONAL.map(|i| v[i]);
                let reduced = Dopri5Options {
                    tol: torsional_tolerances(params, system),
                    max_step: opts.max_step,
                    max_attempts: opts.max_attempts,
                    divergence_bound: pick(&opts.divergence_bound),
                    min_step: opts.min_step,
                };
                let active = Active::new(system, &TORSIONAL, &y0);
                let inner = Dopri5::new(&active, t0, pick(&y0), reduced);
                Method::TorsionalDopri5(Restricted::new(inner, TORSIONAL, y0))
            } else {
                Method::Dopri5(Dopri5::new(system, t0, y0, opts))
            }
        }
    }

    /// The parameter set (inputs included, at their current values).
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The equations of motion.
    pub fn system(&self) -> &GearPair {
        &self.system
    }

    /// Current time t (s).
    pub fn time(&self) -> f64 {
        self.t
    }

    /// State [q, q̇] at the current time.
    pub fn state(&self) -> &State {
        &self.y
    }

    /// The integrator and its state.
    pub fn method(&self) -> &Method {
        &self.method
    }

    /// Right-hand-side evaluations so far.
    pub fn evaluations(&self) -> u64 {
        with_integrator!(&self.method, i => i.evaluations())
    }

    /// Most right-hand-side evaluations one [`Simulation::advance_to`] may make (default
    /// [`MAX_EVALUATIONS_PER_CALL`]).
    pub fn evaluation_budget(&self) -> u64 {
        self.evaluation_budget
    }

    /// Sets [`Simulation::evaluation_budget`] (at least 1), e.g. a small one to test the limit.
    pub fn set_evaluation_budget(&mut self, evaluations: u64) {
        self.evaluation_budget = evaluations.max(1);
    }

    /// Never integrate beyond this time (s), e.g. the experiment's stop time.
    pub fn set_time_limit(&mut self, t_limit: f64) {
        self.t_limit = t_limit;
    }

    /// Sets the external torques; if they change, the integrator restarts at the current time.
    pub fn set_inputs(&mut self, inputs: Inputs) -> Result<(), SimError> {
        for (name, v) in [
            ("drive.torque", inputs.drive_torque),
            ("load.torque", inputs.load_torque),
        ] {
            if let Some((_, var)) = variables::by_name(name) {
                var.check(v)?;
            }
        }
        if inputs == self.system.inputs {
            return Ok(());
        }
        self.params.operating.drive_torque = inputs.drive_torque;
        self.params.operating.load_torque = inputs.load_torque;
        self.system.inputs = inputs;
        let (system, t, y) = (&self.system, self.t, self.y);
        with_integrator!(&mut self.method, i => i.restart(system, t, y));
        Ok(())
    }

    /// Replaces the state at the current time (initial conditions) and restarts the integrator.
    pub fn set_state(&mut self, y: State) -> Result<(), SimError> {
        if y.iter().any(|v| !v.is_finite()) {
            return Err(SimError::NonFiniteState);
        }
        self.y = y;
        let (system, t) = (&self.system, self.t);
        with_integrator!(&mut self.method, i => i.restart(system, t, y));
        Ok(())
    }

    /// Puts the simulation at time `t` (s) and state `y` without integrating and without
    /// restarting the integrator: Model Exchange, where the importer's solver owns both. The
    /// outputs are then those at (t, y); [`Simulation::advance_to`] must not follow (the
    /// integrator's own time is not moved).
    pub fn place(&mut self, t: f64, y: State) {
        self.t = t;
        self.y = y;
        self.placed = true;
    }

    /// The right-hand side dy/dt of the equations of motion at the current time and state.
    pub fn derivatives(&self) -> State {
        let mut dy = [0.0; NSTATE];
        crate::solver::OdeSystem::rhs(&self.system, self.t, &self.y, &mut dy);
        dy
    }

    /// The current external torques.
    pub fn inputs(&self) -> Inputs {
        self.system.inputs
    }

    /// Integrates up to `t_end` (s). On a solver failure the simulation stays at the last
    /// accepted time, which [`Simulation::time`] reports.
    pub fn advance_to(&mut self, t_end: f64) -> Result<(), SimError> {
        if t_end < self.t || t_end.is_nan() {
            return Err(SimError::Backwards {
                now: self.t,
                requested: t_end,
            });
        }
        let limit = self.t_limit.max(t_end);
        let system = &self.system;
        // A step that needs more than the budget even at the longest solver step fails at once
        // (the simulation stays where it is) instead of after the budget is spent.
        let reached = with_integrator!(&self.method, i => i.time());
        let budget = self.evaluation_budget;
        let fewest = (t_end - reached) / self.longest_step() * self.evaluations_per_step();
        if fewest > budget as f64 {
            return Err(SimError::Solver(SolverError::TooManySteps { t: self.t }));
        }
        let result = with_integrator!(&mut self.method, i => {
            let mut r = Ok(());
            let start = i.evaluations();
            while i.time() < t_end {
                if i.evaluations() - start >= budget {
                    r = Err(SolverError::TooManySteps { t: i.time() });
                    break;
                }
                if let Err(e) = i.step_gear(system, limit) {
                    r = Err(e);
                    break;
                }
            }
            match r {
                Ok(()) => {
                    self.y = if i.time() == t_end { *i.state() } else { i.interpolate(t_end) };
                    self.t = t_end;
                    Ok(())
                }
                Err(e) => {
                    self.t = i.time();
                    self.y = *i.state();
                    Err(e)
                }
            }
        });
        result.map_err(SimError::Solver)
    }

    /// The fewest right-hand-side evaluations of one step (Dormand–Prince: 6 with the first
    /// stage reused, RK4: 4).
    fn evaluations_per_step(&self) -> f64 {
        match &self.method {
            Method::Dopri5(_) | Method::TorsionalDopri5(_) => 6.0,
            Method::Rk4(_) | Method::TorsionalRk4(_) => 4.0,
        }
    }

    /// The longest step the integrator takes (s): `solver.max_step` or `solver.fixed_step`.
    fn longest_step(&self) -> f64 {
        match &self.method {
            Method::Dopri5(_) | Method::TorsionalDopri5(_) => self.params.solver.max_step,
            Method::Rk4(r) => r.h,
            Method::TorsionalRk4(r) => r.inner.h,
        }
    }

    /// Every output at the current time.
    pub fn outputs(&self) -> Outputs {
        self.system.outputs(self.t, &self.y)
    }

    /// A snapshot of the whole simulation state (plain data).
    pub fn snapshot(&self) -> Snapshot {
        if self.placed {
            // The integrator is elsewhere: save one restarted at (t, y), as restoring builds it.
            let mut method = self.method.clone();
            let (system, t, y) = (&self.system, self.t, self.y);
            with_integrator!(&mut method, i => i.restart(system, t, y));
            return Snapshot::capture(&self.params, t, &y, self.t_limit, &method);
        }
        Snapshot::capture(&self.params, self.t, &self.y, self.t_limit, &self.method)
    }

    /// Restores a snapshot; the model is rebuilt if its parameters differ from the current ones
    /// (keeping the mesh excitation unless a parameter it depends on differs).
    pub fn restore(&mut self, snap: &Snapshot) -> Result<(), SimError> {
        variables::validate(&snap.params)?;
        let mut mesh_builds = self.mesh_builds;
        let system = if mesh_key(&snap.params) != mesh_key(&self.params) {
            mesh_builds += 1;
            Self::build_system(&snap.params)?
        } else if !same_model(&snap.params, &self.params) {
            // Other parameters, the same mesh: no table build.
            let friction = friction_law(&snap.params)?;
            GearPair::new(&snap.params, self.system.mesh().clone(), friction)
        } else {
            let mut s = self.system.clone();
            s.inputs = Inputs {
                drive_torque: snap.params.operating.drive_torque,
                load_torque: snap.params.operating.load_torque,
            };
            s
        };
        let mut method = Self::build_method(&snap.params, &system, snap.time, snap.y()?);
        snap.apply_to(&mut method)?;
        self.params = snap.params.clone();
        self.system = system;
        self.method = method;
        self.t = snap.time;
        self.y = snap.y()?;
        self.t_limit = snap.t_limit;
        self.mesh_builds = mesh_builds;
        self.placed = false;
        Ok(())
    }
}

//! The variable table itself. The order of entries is the order of value references: appending
//! keeps existing references; any change of the table changes the GUID.

use super::Variable;
use crate::dynamics::Outputs;
use crate::params::StiffnessModel;
use crate::params::{ranges, Range};
use crate::params::{ContactModel, DriveMode, ModelOption, Params, RootFillet, SolverMethod};
use crate::variables::{inline_table, Access, Bounds, Causality, Feedthrough, InlineTable};
use crate::variables::{Unit, VarType};

/// The FMI bounds of a parameter: its one declared range ([`crate::params::ranges`]), which the
/// physics checks as well.
const fn b(r: Range) -> Bounds {
    r.bounds()
}

/// The gear pair's outputs are functions of its state: no input changes them at a
/// communication point. The initial state is the static deflection under the driving torque
/// (`GearPair::initial_state`), so in initialization mode they depend on `drive.torque`.
const STATE_OUTPUT: Feedthrough = Feedthrough {
    step: &[],
    initial: &["drive.torque"],
    states: true,
};

macro_rules! param {
    ($ty:ident, $cau:ident, $name:expr, $unit:ident, $disp:expr, $bounds:expr, $desc:expr, $($f:tt)+) => {
        Variable {
            name: $name,
            description: $desc,
            ty: VarType::$ty,
            causality: Causality::$cau,
            unit: Unit::$unit,
            display_unit: $disp,
            access: Access::Param {
                get: |p: &Params| p.$($f)+ as f64,
                set: |p: &mut Params, v: f64| p.$($f)+ = v as _,
                bounds: $bounds,
            },
        }
    };
}

macro_rules! flag {
    ($name:expr, $desc:expr, $($f:tt)+) => {
        Variable {
            name: $name,
            description: $desc,
            ty: VarType::Boolean,
            causality: Causality::Parameter,
            unit: Unit::One,
            display_unit: None,
            access: Access::Param {
                get: |p: &Params| if p.$($f)+ { 1.0 } else { 0.0 },
                set: |p: &mut Params, v: f64| p.$($f)+ = v != 0.0,
                bounds: Bounds::closed(0.0, 1.0),
            },
        }
    };
}

/// A model option ([`ModelOption`]): an Integer parameter holding the enum's code, bounded by its
/// first and last code. The setter runs only on checked values, which always name a setting.
macro_rules! option {
    ($name:expr, $desc:expr, $option:ty, $($f:tt)+) => {
        Variable {
            name: $name,
            description: $desc,
            ty: VarType::Integer,
            causality: Causality::Parameter,
            unit: Unit::One,
            display_unit: None,
            access: Access::Param {
                get: |p: &Params| f64::from(p.$($f)+.code()),
                set: |p: &mut Params, v: f64| {
                    if let Some(o) = <$option>::from_code(v as i32) {
                        p.$($f)+ = o;
                    }
                },
                bounds: Bounds::closed(1.0, <$option>::ALL.len() as f64),
            },
        }
    };
}

macro_rules! output {
    // A rate or speed: the static equilibrium the model starts from has the same rates and
    // speeds whatever the input torques, so its initial value depends on parameters only.
    (kinematic $ty:ident, $name:expr, $unit:ident, $disp:expr, $desc:expr, $($f:tt)+) => {
        Variable {
            access: Access::Output {
                get: |o: &Outputs| o.$($f)+ as f64,
                feedthrough: Feedthrough::NONE,
            },
            ..output!($ty, $name, $unit, $disp, $desc, $($f)+)
        }
    };
    ($ty:ident, $name:expr, $unit:ident, $disp:expr, $desc:expr, $($f:tt)+) => {
        Variable {
            name: $name,
            description: $desc,
            ty: VarType::$ty,
            causality: Causality::Output,
            unit: Unit::$unit,
            display_unit: $disp,
            access: Access::Output {
                get: |o: &Outputs| o.$($f)+ as f64,
                feedthrough: STATE_OUTPUT,
            },
        }
    };
}

macro_rules! gear_params {
    ($g:ident, $prefix:literal) => {
        vec![
            param!(
                Integer,
                Parameter,
                concat!($prefix, ".teeth"),
                One,
                None,
                b(ranges::TEETH),
                "Number of teeth N",
                $g.teeth
            ),
            param!(
                Real,
                Parameter,
                concat!($prefix, ".helix_angle"),
                Radian,
                Some("deg"),
                b(ranges::HELIX_ANGLE),
                "Helix angle beta at the pitch cylinder (sign = hand)",
                $g.helix_angle
            ),
            param!(
                Real,
                Parameter,
                concat!($prefix, ".cone_angle"),
                Radian,
                Some("deg"),
                b(ranges::CONE_ANGLE),
                "Beveloid cone angle delta (sign = cone orientation)",
                $g.cone_angle
            ),
            param!(
                Real,
                Parameter,
                concat!($prefix, ".profile_shift"),
                One,
                None,
                b(ranges::PROFILE_SHIFT),
                "Profile shift coefficient x0 at mid face width",
                $g.profile_shift
            ),
            param!(
                Real,
                Parameter,
                concat!($prefix, ".mass"),
                Kilogram,
                None,
                b(ranges::MASS),
                "Lumped mass m; 0 (default): from the geometry, a disc of the reference diameter over the face width less the bore, of the body density (the value in use is body_mass)",
                $g.mass
            ),
            param!(
                Real,
                Parameter,
                concat!($prefix, ".inertia"),
                KilogramSquareMetre,
                None,
                b(ranges::INERTIA),
                "Polar moment of inertia J; 0 (default): from the geometry as the mass (the value in use is body_inertia)",
                $g.inertia
            ),
            param!(
                Real,
                Parameter,
                concat!($prefix, ".bore_radius"),
                Metre,
                Some("mm"),
                b(ranges::BORE_RADIUS),
                "Bore radius r_int (fillet-foundation stiffness)",
                $g.bore_radius
            ),
            param!(
                Real,
                Parameter,
                concat!($prefix, ".young_modulus"),
                Pascal,
                Some("GPa"),
                b(ranges::YOUNG_MODULUS),
                "Young's modulus E",
                $g.young_modulus
            ),
            param!(
                Real,
                Parameter,
                concat!($prefix, ".poisson_ratio"),
                One,
                None,
                b(ranges::POISSON_RATIO),
                "Poisson's ratio nu",
                $g.poisson_ratio
            ),
            param!(
                Real,
                Parameter,
                concat!($prefix, ".support_stiffness_x"),
                NewtonPerMetre,
                None,
                b(ranges::SUPPORT_STIFFNESS),
                "Bearing support stiffness k_x (radial, towards the mesh)",
                $g.support_stiffness[0]
            ),
            param!(
                Real,
                Parameter,
                concat!($prefix, ".support_stiffness_y"),
                NewtonPerMetre,
                None,
                b(ranges::SUPPORT_STIFFNESS),
                "Bearing support stiffness k_y (tangential)",
                $g.support_stiffness[1]
            ),
            param!(
                Real,
                Parameter,
                concat!($prefix, ".support_stiffness_z"),
                NewtonPerMetre,
                None,
                b(ranges::SUPPORT_STIFFNESS),
                "Bearing support stiffness k_z (axial)",
                $g.support_stiffness[2]
            ),
            param!(
                Real,
                Parameter,
                concat!($prefix, ".support_damping_x"),
                NewtonSecondPerMetre,
                None,
                b(ranges::SUPPORT_DAMPING),
                "Bearing support damping c_x",
                $g.support_damping[0]
            ),
            param!(
                Real,
                Parameter,
                concat!($prefix, ".support_damping_y"),
                NewtonSecondPerMetre,
                None,
                b(ranges::SUPPORT_DAMPING),
                "Bearing support damping c_y",
                $g.support_damping[1]
            ),
            param!(
                Real,
                Parameter,
                concat!($prefix, ".support_damping_z"),
                NewtonSecondPerMetre,
                None,
                b(ranges::SUPPORT_DAMPING),
                "Bearing support damping c_z",
                $g.support_damping[2]
            ),
            param!(
                Real,
                Parameter,
                concat!($prefix, ".Ra"),
                Metre,
                Some("um"),
                b(ranges::RA),
                "Arithmetic mean roughness Ra of the flanks",
                $g.ra
            ),
            param!(
                Real,
                Parameter,
                concat!($prefix, ".fractal_dimension"),
                One,
                None,
                b(ranges::FRACTAL_DIMENSION),
                "Fractal dimension D (used when surface.calibrate_from_ra is false)",
                $g.fractal_dimension
            ),
            param!(
                Real,
                Parameter,
                concat!($prefix, ".fractal_roughness"),
                Metre,
                None,
                b(ranges::FRACTAL_ROUGHNESS),
                "Fractal roughness scale G (used when surface.calibrate_from_ra is false)",
                $g.fractal_roughness
            ),
        ]
    };
}

#[rustfmt::skip]
fn model_params() -> Vec<Variable> {
    vec![
        param!(Real, Parameter, "mesh.normal_module", Metre, Some("mm"), b(ranges::NORMAL_MODULE), "Normal module m_n", mesh.normal_module),
        param!(Real, Parameter, "mesh.normal_pressure_angle", Radian, Some("deg"), b(ranges::NORMAL_PRESSURE_ANGLE), "Normal pressure angle alpha_n", mesh.normal_pressure_angle),
        param!(Real, Parameter, "mesh.face_width", Metre, Some("mm"), b(ranges::FACE_WIDTH), "Face width of the contact b", mesh.face_width),
        param!(Real, Parameter, "mesh.addendum_coefficient", One, None, b(ranges::ADDENDUM_COEFFICIENT), "Addendum coefficient h_a*", mesh.addendum_coefficient),
        param!(Real, Parameter, "mesh.tip_clearance_coefficient", One, None, b(ranges::TIP_CLEARANCE_COEFFICIENT), "Tip clearance coefficient c*", mesh.tip_clearance_coefficient),
        param!(Real, Parameter, "mesh.backlash0", Metre, Some("um"), b(ranges::BACKLASH0), "Half backlash b0 along the mesh normal between the highest asperities", mesh.backlash0),
        param!(Real, Parameter, "mesh.damping_ratio", One, None, b(ranges::DAMPING_RATIO), "Mesh damping ratio zeta_m (c_m = 2 zeta_m sqrt(k_mean m_e))", mesh.damping_ratio),
        flag!("mesh.damping_in_contact_only", "Mesh damping acts only while the teeth are in contact", mesh.damping_in_contact_only),
        option!("mesh.stiffness_model", "Mesh stiffness model: 1 potential energy (slice method), 2 harmonic series", StiffnessModel, mesh.stiffness_model),
        param!(Real, Parameter, "mesh.k_mean", NewtonPerMetre, Some("N/um"), b(ranges::K_MEAN), "Mean mesh stiffness k_m of the harmonic model", mesh.k_mean),
        param!(Real, Parameter, "mesh.k_amp1", One, None, b(ranges::K_AMP), "Relative 1st harmonic k_1 of k(t) = k_m(1 - sum k_j cos(j w_m t + phi_j))", mesh.k_amp[0]),
        param!(Real, Parameter, "mesh.k_amp2", One, None, b(ranges::K_AMP), "Relative 2nd harmonic k_2 of the harmonic stiffness", mesh.k_amp[1]),
        param!(Real, Parameter, "mesh.k_amp3", One, None, b(ranges::K_AMP), "Relative 3rd harmonic k_3 of the harmonic stiffness", mesh.k_amp[2]),
        param!(Real, Parameter, "mesh.k_phase1", Radian, Some("deg"), b(ranges::PHASE), "Phase phi_1 of the 1st stiffness harmonic", mesh.k_phase[0]),
        param!(Real, Parameter, "mesh.k_phase2", Radian, Some("deg"), b(ranges::PHASE), "Phase phi_2 of the 2nd stiffness harmonic", mesh.k_phase[1]),
        param!(Real, Parameter, "mesh.k_phase3", Radian, Some("deg"), b(ranges::PHASE), "Phase phi_3 of the 3rd stiffness harmonic", mesh.k_phase[2]),
        param!(Real, Parameter, "mesh.ste_amplitude", Metre, Some("um"), b(ranges::STE_AMPLITUDE), "Amplitude e_a of the harmonic static transmission error e_a sin(w_m t + phi_e)", mesh.ste_amplitude),
        param!(Real, Parameter, "mesh.ste_phase", Radian, Some("deg"), b(ranges::PHASE), "Phase phi_e of the harmonic static transmission error", mesh.ste_phase),
        param!(Integer, Parameter, "mesh.slices", One, None, b(ranges::SLICES), "Face-width slices of the potential-energy stiffness", mesh.slices),
        param!(Integer, Parameter, "mesh.table_resolution", One, None, b(ranges::TABLE_RESOLUTION), "Points per mesh cycle of the tabulated mesh data", mesh.table_resolution),
        param!(Real, Parameter, "operating.speed", RadianPerSecond, Some("rpm"), b(ranges::SPEED), "Nominal pinion speed n (nominal-speed mode) or initial pinion speed (drivetrain mode)", operating.speed),
        param!(Real, Parameter, "drive.torque_fluctuation", NewtonMetre, None, b(ranges::TORQUE_FLUCTUATION), "Amplitude T_pv of the once-per-revolution driving-torque fluctuation", operating.torque_fluctuation),
        param!(Real, Parameter, "lubricant.viscosity", PascalSecond, Some("mPa.s"), b(ranges::VISCOSITY), "Absolute inlet viscosity nu_0 of the oil", lubricant.viscosity),
        param!(Real, Parameter, "lubricant.friction_limit", One, None, b(ranges::FRICTION_LIMIT), "Upper bound applied to the EHL friction coefficient mu", lubricant.friction_limit),
        flag!("surface.calibrate_from_ra", "Derive D from Ra and calibrate G to Ra (else use D and G given)", surface.calibrate_from_ra),
        param!(Real, Parameter, "surface.cutoff_wavelength", Metre, Some("um"), b(ranges::CUTOFF_WAVELENGTH), "Shortest wavelength lambda_c of the Weierstrass-Mandelbrot sum", surface.cutoff_wavelength),
        param!(Integer, Parameter, "surface.seed", One, None, b(ranges::SEED), "Seed of the random W-M phases (0: deterministic phases, the paper's form)", surface.seed),
        flag!("model.friction", "Time-varying EHL friction on the flanks", model.friction),
        flag!("model.roughness", "Fractal roughness in backlash and static transmission error", model.roughness),
        flag!("model.translational_dofs", "Transverse and axial DOFs active (false: torsional only)", model.translational_dofs),
        option!("model.drive_mode", "Drive mode: 1 nominal speed, 2 drivetrain (mesh phase from the pinion angle)", DriveMode, model.drive_mode),
        option!("solver.method", "Integrator: 1 adaptive Dormand-Prince 5(4), 2 fixed-step RK4", SolverMethod, solver.method),
        param!(Real, Parameter, "solver.rel_tol", One, None, b(ranges::REL_TOL), "Relative tolerance of the adaptive integrator", solver.rel_tol),
        param!(Real, Parameter, "solver.abs_tol", Metre, None, b(ranges::ABS_TOL), "Absolute tolerance on displacements (angles and rates scaled from it); the importer's tolerance (fmi2SetupExperiment, fmi3EnterInitializationMode) sets it to tolerance x L_tol, L_tol = 2 x mesh.backlash0 but at most 10 x the mesh deflection under load plus STE and roughness (1e-4 m for the default pair)", solver.abs_tol),
        param!(Real, Parameter, "solver.max_step", Second, None, b(ranges::STEP), "Largest step of the adaptive integrator", solver.max_step),
        param!(Real, Parameter, "solver.fixed_step", Second, None, b(ranges::STEP), "Step of the fixed-step RK4 integrator", solver.fixed_step),
    ]
}

#[rustfmt::skip]
fn inputs() -> Vec<Variable> {
    vec![
        param!(Real, Input, "drive.torque", NewtonMetre, None, b(ranges::TORQUE), "Mean driving torque T_pm on the pinion", operating.drive_torque),
        param!(Real, Input, "load.torque", NewtonMetre, None, b(ranges::TORQUE), "Load torque T_g on the gear (opposes the driven rotation)", operating.load_torque),
    ]
}

/// The outputs of one body; `$theta_initial` is the initial dependency of its torsional angle
/// (the static equilibrium turns the pinion against the gear held at θ_g = 0).
macro_rules! body_outputs {
    ($b:ident, $prefix:literal, $theta_initial:expr) => {
        vec![
            output!(Real, concat!($prefix, ".x"), Metre, Some("um"), "Radial displacement x (towards the mesh)", $b.displacement[0]),
            output!(Real, concat!($prefix, ".y"), Metre, Some("um"), "Tangential displacement y", $b.displacement[1]),
            output!(Real, concat!($prefix, ".z"), Metre, Some("um"), "Axial displacement z", $b.displacement[2]),
            Variable {
                access: Access::Output { get: |o: &Outputs| o.$b.theta, feedthrough: $theta_initial },
                ..output!(Real, concat!($prefix, ".theta"), Radian, None, "Torsional vibratory displacement theta (nominal-speed mode) or absolute angle (drivetrain mode)", $b.theta)
            },
            output!(kinematic Real, concat!($prefix, ".vx"), MetrePerSecond, None, "Radial velocity dx/dt", $b.velocity[0]),
            output!(kinematic Real, concat!($prefix, ".vy"), MetrePerSecond, None, "Tangential velocity dy/dt", $b.velocity[1]),
            output!(kinematic Real, concat!($prefix, ".vz"), MetrePerSecond, None, "Axial velocity dz/dt", $b.velocity[2]),
            output!(kinematic Real, concat!($prefix, ".theta_rate"), RadianPerSecond, None, "Rate of theta", $b.theta_rate),
            output!(kinematic Real, concat!($prefix, ".speed"), RadianPerSecond, Some("rpm"), "Absolute shaft speed", $b.speed),
            output!(Real, concat!($prefix, ".bearing_force_x"), Newton, None, "Bearing force k_x x + c_x dx/dt", $b.bearing_force[0]),
            output!(Real, concat!($prefix, ".bearing_force_y"), Newton, None, "Bearing force k_y y + c_y dy/dt", $b.bearing_force[1]),
            output!(Real, concat!($prefix, ".bearing_force_z"), Newton, None, "Bearing force k_z z + c_z dz/dt", $b.bearing_force[2]),
        ]
    };
}

#[rustfmt::skip]
fn outputs() -> Vec<Variable> {
    let mut v = vec![
        output!(Real, "mesh.dte", Metre, Some("um"), "Dynamic transmission error delta = V.q - e(t) along the mesh normal", mesh.dte),
        output!(Real, "mesh.dte_rate", MetrePerSecond, None, "Rate of the dynamic transmission error", mesh.dte_rate),
        output!(Real, "mesh.force", Newton, None, "Normal mesh force F_m = k f(delta) + c_m d(delta)/dt", mesh.force),
        output!(Real, "mesh.stiffness", NewtonPerMetre, Some("N/um"), "Time-varying mesh stiffness k(t)", mesh.stiffness),
        output!(Real, "mesh.ste", Metre, Some("um"), "Static transmission error e(t)", mesh.ste),
        output!(Real, "mesh.backlash", Metre, Some("um"), "Coast-side clearance b_c(t): b0 plus the coast flanks' roughness gaps (half backlash of smooth flanks)", mesh.backlash),
        output!(Integer, "mesh.contact", One, None, "Contact state: 1 drive flank, 0 separated, -1 coast flank", mesh.contact),
        output!(Real, "mesh.friction_coefficient", One, None, "Load-weighted mean friction coefficient mu", mesh.friction_coefficient),
        output!(Real, "mesh.friction_force", Newton, None, "Total friction force F_f = sum lambda_i mu_i F_i", mesh.friction_force),
        output!(Real, "mesh.contact_position", Metre, Some("mm"), "Load-weighted contact position along the line of action from the pitch point", mesh.contact_position),
        output!(Real, "mesh.phase", One, None, "Mesh phase in mesh cycles (fractional part)", mesh.phase),
        output!(Real, "mesh.pair1.friction_coefficient", One, None, "Friction coefficient of the 1st tooth-pair slot", mesh.pair_friction[0]),
        output!(Real, "mesh.pair2.friction_coefficient", One, None, "Friction coefficient of the 2nd tooth-pair slot", mesh.pair_friction[1]),
        output!(Real, "mesh.pair3.friction_coefficient", One, None, "Friction coefficient of the 3rd tooth-pair slot", mesh.pair_friction[2]),
    ];
    v.extend(body_outputs!(pinion, "pinion", STATE_OUTPUT));
    v.extend(body_outputs!(gear, "gear", Feedthrough::NONE));
    v.push(Variable {
        // Computed from the input torques: it follows them at once.
        access: Access::Output {
            get: |o: &Outputs| o.holding_torque,
            feedthrough: Feedthrough::on(&["drive.torque", "load.torque"]),
        },
        ..output!(
            Real,
            "drive.holding_torque",
            NewtonMetre,
            None,
            "Torque the speed-holding drive adds at the pinion in the nominal-speed mode (net torque imbalance, friction losses included; 0 in drivetrain mode)",
            holding_torque
        )
    });
    // Appended after the existing outputs so that their value references stay unchanged.
    v.extend([
        output!(Real, "mesh.deflection", Metre, Some("um"), "Elastic mesh deflection f(delta) that the stiffness multiplies: delta - delta_d in drive contact, delta - delta_c in coast contact, 0 in the dead zone", mesh.deflection),
        Variable {
            // b0 (a parameter): no input moves it, not even through the initial state.
            access: Access::Output {
                get: |o: &Outputs| o.mesh.drive_threshold,
                feedthrough: Feedthrough::NONE,
            },
            ..output!(
                Real,
                "mesh.drive_threshold",
                Metre,
                Some("um"),
                "Drive threshold delta_d = b0: drive-flank contact for delta > delta_d",
                mesh.drive_threshold
            )
        },
        output!(Real, "mesh.coast_threshold", Metre, Some("um"), "Coast threshold delta_c = -(b_c + e_r), e_r the drive flanks' roughness in the STE: coast-flank contact for delta < delta_c", mesh.coast_threshold),
    ]);
    v
}

/// Parameters added after the first release of the interface: appended after the outputs so that
/// every earlier value reference stays unchanged.
#[rustfmt::skip]
fn appended_params() -> Vec<Variable> {
    vec![
        option!("surface.contact_model", "Flank heights at the contacts: 1 line average over the contact lines (stiffness-weighted), 2 pointwise (the paper's e_n = Z_p(x) + Z_g(x) at the mid-face contact point of each pair, pairs weighted by pair stiffness)", ContactModel, surface.contact_model),
        option!("mesh.root_fillet", "Tooth root in the potential-energy stiffness: 1 straight cantilever of the base-circle width below the base circle, 2 rack-generated trochoid fillet below the form circle", RootFillet, mesh.root_fillet),
    ]
}

/// The continuous states [q, q̇] of the equations of motion, their derivatives and the two
/// event indicators of the dead zone, for Model Exchange (appended after everything else).
/// State i is `STATES[i]`, in the order of [`crate::dynamics::State`].
#[rustfmt::skip]
fn continuous() -> Vec<Variable> {
    use crate::dynamics::NSTATE;
    use crate::variables::{local_var, Depends};
    /// (state name, unit, derivative name, derivative unit, nominal, description)
    const STATES: [(&str, Unit, &str, Unit, f64, &str); NSTATE] = [
        ("state.pinion.x", Unit::Metre, "der(state.pinion.x)", Unit::MetrePerSecond, 1e-5, "Pinion radial displacement x_p (towards the mesh)"),
        ("state.pinion.y", Unit::Metre, "der(state.pinion.y)", Unit::MetrePerSecond, 1e-5, "Pinion tangential displacement y_p"),
        ("state.pinion.z", Unit::Metre, "der(state.pinion.z)", Unit::MetrePerSecond, 1e-5, "Pinion axial displacement z_p"),
        ("state.pinion.theta", Unit::Radian, "der(state.pinion.theta)", Unit::RadianPerSecond, 1e-4, "Pinion rotation theta_p: vibratory (about the nominal rotation) in the nominal-speed mode, absolute in the drivetrain mode"),
        ("state.gear.x", Unit::Metre, "der(state.gear.x)", Unit::MetrePerSecond, 1e-5, "Gear radial displacement x_g (towards the mesh)"),
        ("state.gear.y", Unit::Metre, "der(state.gear.y)", Unit::MetrePerSecond, 1e-5, "Gear tangential displacement y_g"),
        ("state.gear.z", Unit::Metre, "der(state.gear.z)", Unit::MetrePerSecond, 1e-5, "Gear axial displacement z_g"),
        ("state.gear.theta", Unit::Radian, "der(state.gear.theta)", Unit::RadianPerSecond, 1e-4, "Gear rotation theta_g: vibratory in the nominal-speed mode, absolute in the drivetrain mode"),
        ("state.pinion.vx", Unit::MetrePerSecond, "der(state.pinion.vx)", Unit::MetrePerSecondSquared, 0.1, "Rate of x_p"),
        ("state.pinion.vy", Unit::MetrePerSecond, "der(state.pinion.vy)", Unit::MetrePerSecondSquared, 0.1, "Rate of y_p"),
        ("state.pinion.vz", Unit::MetrePerSecond, "der(state.pinion.vz)", Unit::MetrePerSecondSquared, 0.1, "Rate of z_p"),
        ("state.pinion.omega", Unit::RadianPerSecond, "der(state.pinion.omega)", Unit::RadianPerSecondSquared, 1.0, "Rate of theta_p (vibratory in the nominal-speed mode, the pinion speed in the drivetrain mode)"),
        ("state.gear.vx", Unit::MetrePerSecond, "der(state.gear.vx)", Unit::MetrePerSecondSquared, 0.1, "Rate of x_g"),
        ("state.gear.vy", Unit::MetrePerSecond, "der(state.gear.vy)", Unit::MetrePerSecondSquared, 0.1, "Rate of y_g"),
        ("state.gear.vz", Unit::MetrePerSecond, "der(state.gear.vz)", Unit::MetrePerSecondSquared, 0.1, "Rate of z_g"),
        ("state.gear.omega", Unit::RadianPerSecond, "der(state.gear.omega)", Unit::RadianPerSecondSquared, 1.0, "Rate of theta_g (vibratory in the nominal-speed mode, the gear speed in the drivetrain mode)"),
    ];
    const NDOF: usize = NSTATE / 2;
    /// A position's derivative is its rate: state i + NDOF.
    const RATE_OF: [&[&str]; NDOF] = [
        &[STATES[8].0], &[STATES[9].0], &[STATES[10].0], &[STATES[11].0],
        &[STATES[12].0], &[STATES[13].0], &[STATES[14].0], &[STATES[15].0],
    ];
    const TORQUES: &[&str] = &["drive.torque", "load.torque"];
    let mut v = Vec::new();
    for (i, (name, unit, _, _, _, desc)) in STATES.iter().enumerate() {
        v.push(Variable { unit: *unit, ..local_var!(Params, Outputs, name, One, desc, Access::State { index: i }) });
    }
    for (i, (name, _, der, unit, nominal, _)) in STATES.iter().enumerate() {
        let depends = if i < NDOF { Depends::Only(RATE_OF[i]) } else { Depends::StatesAnd(TORQUES) };
        let desc = if i < NDOF { "Time derivative of the state (its rate)" } else { "Time derivative of the rate: the equations of motion M q'' = F(t, q, q')" };
        v.push(Variable { unit: *unit, ..local_var!(Params, Outputs, der, One, desc, Access::Derivative { index: i, of: name, nominal: *nominal, depends }) });
    }
    v.extend([
        local_var!(Params, Outputs, "mesh.drive_indicator", Metre, "Event indicator delta - delta_d: the drive flanks come into contact where it becomes positive", Access::EventIndicator { index: 0 }),
        local_var!(Params, Outputs, "mesh.coast_indicator", Metre, "Event indicator delta - delta_c: the coast flanks come into contact where it becomes negative", Access::EventIndicator { index: 1 }),
    ]);
    v
}

/// The bodies' density and the masses and inertias in use (appended after everything else):
/// `pinion.mass` = 0 takes the mass from the geometry (`crate::params::Body`), so the value the
/// equations of motion use is readable as the calculated parameter `pinion.body_mass`.
#[rustfmt::skip]
fn bodies() -> Vec<Variable> {
    use crate::variables::Causality::CalculatedParameter;
    macro_rules! calculated {
        ($name:expr, $unit:ident, $desc:expr, $get:expr) => {
            Variable {
                name: $name,
                description: $desc,
                ty: VarType::Real,
                causality: CalculatedParameter,
                unit: Unit::$unit,
                display_unit: None,
                access: Access::Calculated { get: $get },
            }
        };
    }
    vec![
        param!(Real, Parameter, "pinion.density", KilogramPerCubicMetre, None, b(ranges::DENSITY), "Density rho of the pinion body, for its mass and inertia from the geometry (7850: steel; a hub or a share of the shaft lumped into the body raises it)", pinion.density),
        param!(Real, Parameter, "gear.density", KilogramPerCubicMetre, None, b(ranges::DENSITY), "Density rho of the gear body, for its mass and inertia from the geometry", gear.density),
        calculated!("pinion.body_mass", Kilogram, "Pinion mass m_p in use: pinion.mass, or from the geometry where it is 0", |p: &Params| p.pinion.body(&p.mesh).mass),
        calculated!("pinion.body_inertia", KilogramSquareMetre, "Pinion polar inertia J_p in use: pinion.inertia, or from the geometry where it is 0", |p: &Params| p.pinion.body(&p.mesh).inertia),
        calculated!("gear.body_mass", Kilogram, "Gear mass m_g in use: gear.mass, or from the geometry where it is 0", |p: &Params| p.gear.body(&p.mesh).mass),
        calculated!("gear.body_inertia", KilogramSquareMetre, "Gear polar inertia J_g in use: gear.inertia, or from the geometry where it is 0", |p: &Params| p.gear.body(&p.mesh).inertia),
    ]
}

/// Every variable, in value-reference order: parameters, inputs, outputs, the parameters
/// appended later (`appended_params`), the continuous states, their derivatives and the
/// event indicators (`continuous`), then the bodies' density and calculated masses
/// (`bodies`).
///
/// The table is kept inline in static memory, not on the heap: unloading the FMU library
/// (`dlclose`, as fmpy does after every run) then leaves no allocation behind.
pub fn variables() -> &'static [Variable] {
    static TABLE: InlineTable<Params, Outputs> = InlineTable::new();
    inline_table(&TABLE, || {
        let mut v = gear_params!(pinion, "pinion");
        v.extend(gear_params!(gear, "gear"));
        v.extend(model_params());
        v.extend(inputs());
        v.extend(outputs());
        v.extend(appended_params());
        v.extend(continuous());
        v.extend(bodies());
        v
    })
}

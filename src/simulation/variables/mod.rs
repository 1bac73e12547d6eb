//! The gear pair's variable table: the single source of its FMI value references, its
//! `modelDescription.xml`, get/set dispatch, parameter validation and the variable list in
//! [`variables.md`](../variables.md). Entries are [`crate::variables::Variable`]s over the
//! gear's [`Params`] and [`Outputs`].

mod dependencies;
mod table;

pub use dependencies::dependencies;
pub use table::variables;

use crate::dynamics::Outputs;
use crate::params::{DriveMode, GearParams, MeshParams, Params, StiffnessModel};
use crate::text::Number;
use crate::variables::{self as generic, Rejection, ValueError};

/// One variable of the gear pair.
pub type Variable = generic::Variable<Params, Outputs>;

/// Looks a variable of the gear pair up by its structured name: value reference and entry.
pub fn by_name(name: &str) -> Option<(usize, &'static Variable)> {
    generic::by_name(variables(), name)
}

/// Sets a parameter or input of the gear pair by name after checking it.
pub fn set_by_name(params: &mut Params, name: &str, value: f64) -> Result<(), ValueError> {
    generic::set_by_name(variables(), params, name, value)
}

/// Checks every parameter and input of a parameter set against the table, then the conditions
/// that involve several parameters.
pub fn validate(params: &Params) -> Result<(), ValueError> {
    generic::check_all(variables(), params)?;
    let k_sum: f64 = params.mesh.k_amp.iter().map(|k| k.abs()).sum();
    if params.mesh.stiffness_model == StiffnessModel::Harmonic && k_sum >= 1.0 {
        return Err(ValueError {
            name: "mesh.k_amp1 + mesh.k_amp2 + mesh.k_amp3".into(),
            value: k_sum,
            reason: Rejection::Combination(
                "the sum of |k_j| must stay below 1 so that k(t) > 0, allowed [0, 1)".into(),
            ),
        });
    }
    for (name, gear) in [("pinion", &params.pinion), ("gear", &params.gear)] {
        check_body(name, gear, &params.mesh)?;
    }
    if params.model.drive_mode == DriveMode::NominalSpeed && params.operating.speed == 0.0 {
        // At standstill the nominal-speed mode has no mesh frequency and the sliding speed
        // stays at zero, where friction switches sign every step: hours of wall time.
        return Err(ValueError {
            name: "operating.speed".into(),
            value: 0.0,
            reason: Rejection::Combination(
                "the nominal-speed mode (model.drive_mode = 1) needs a speed above 0; to start \
                 from rest use the drivetrain mode (model.drive_mode = 2)"
                    .into(),
            ),
        });
    }
    Ok(())
}

/// A body taken from the geometry needs a bore inside the reference circle.
fn check_body(name: &str, gear: &GearParams, mesh: &MeshParams) -> Result<(), ValueError> {
    let radius = gear.reference_radius(mesh.normal_module);
    if gear.body_from_geometry() && gear.bore_radius >= radius {
        return Err(ValueError {
            name: format!("{name}.bore_radius"),
            value: gear.bore_radius,
            reason: Rejection::Combination(format!(
                "the bore must lie inside the reference radius m_n N / (2 cos beta) = {} m \
                 for the body from the geometry ({name}.mass or {name}.inertia = 0); give \
                 {name}.mass and {name}.inertia, or a smaller bore",
                Number(radius)
            )),
        });
    }
    Ok(())
}

/// The load torque that balances the driving torque through the ratio, T_g = T_p·N_g/N_p (N·m).
pub fn balanced_load_torque(params: &Params) -> f64 {
    params.operating.drive_torque * params.gear.teeth as f64 / params.pinion.teeth as f64
}

/// Relative imbalance of the input torques beyond which the nominal-speed mode warns.
pub const LOAD_IMBALANCE_TOLERANCE: f64 = 0.01;

/// In the nominal-speed mode a warning when `load.torque` differs from the balanced value
/// ([`balanced_load_torque`]) by more than 1 %: the speed is held, so the imbalance goes into
/// `drive.holding_torque` and the mean mesh force follows the larger torque, silently.
pub fn load_balance_warning(params: &Params) -> Option<String> {
    if params.model.drive_mode != DriveMode::NominalSpeed {
        return None;
    }
    let (drive, load) = (params.operating.drive_torque, params.operating.load_torque);
    let balanced = balanced_load_torque(params);
    if (load - balanced).abs() <= LOAD_IMBALANCE_TOLERANCE * balanced.abs() {
        return None;
    }
    Some(format!(
        "drive.torque = {} N.m and load.torque = {} N.m do not balance through the ratio \
         gear.teeth / pinion.teeth = {}/{}: the balanced load is {} N.m. In the nominal-speed \
         mode (model.drive_mode = 1) the speed is held at operating.speed, so \
         drive.holding_torque absorbs the difference and the mesh load follows the larger \
         torque; set load.torque = {} N.m for a balanced operating point",
        Number(drive),
        Number(load),
        params.gear.teeth,
        params.pinion.teeth,
        Number(balanced),
        Number(balanced),
    ))
}

/// A warning when `solver.abs_tol` is looser than `solver.rel_tol` asks for: more than 10 times
/// rel_tol · L_tol, L_tol the pair's [`Params::tolerance_length`] (none when that is 0). The
/// angles and rates are held to the absolute tolerance only (in the drivetrain mode they grow
/// without bound), so there the absolute tolerance, not the relative one, bounds the accuracy:
/// a tighter `rel_tol` alone buys no accuracy, and the default 1e-11 m fits the default pair's
/// L_tol = 1e-4 m only.
pub fn tolerance_warning(params: &Params) -> Option<String> {
    let (rel, abs) = (params.solver.rel_tol, params.solver.abs_tol);
    let length = params.tolerance_length();
    let matching = rel * length;
    if length <= 0.0 || abs <= 10.0 * matching {
        return None;
    }
    Some(format!(
        "solver.abs_tol = {} m is looser than solver.rel_tol = {} asks for on this pair: the \
         angles and rates are held to the absolute tolerance only, so it bounds the accuracy. \
         Set solver.abs_tol = {} m (rel_tol x {} m, the pair's tolerance length: the smaller \
         positive one of 2 x mesh.backlash0 = {} m and 10 x its mesh displacement scale = {} m, \
         as the importer's tolerance does: fmi2SetupExperiment, fmi3EnterInitializationMode)",
        Number(abs),
        Number(rel),
        Number(three_digits(matching)),
        format_args!("{:e}", three_digits(length)),
        format_args!("{:e}", 2.0 * params.mesh.backlash0),
        format_args!(
            "{:e}",
            three_digits(10.0 * params.mesh_displacement_scale())
        ),
    ))
}

/// `x` rounded to three significant digits (for a suggested value: 1e-14, not
/// 1.0000000000000002e-14).
fn three_digits(x: f64) -> f64 {
    format!("{x:.2e}").parse().unwrap_or(x)
}

/// Every warning the FMU logs at initialization for `params`, in order: the input torques'
/// balance ([`load_balance_warning`]), the tolerances ([`tolerance_warning`]).
pub fn initialization_warnings(params: &Params) -> Vec<String> {
    [load_balance_warning(params), tolerance_warning(params)]
        .into_iter()
        .flatten()
        .collect()
}

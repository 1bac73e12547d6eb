//! The gear pair's variable table: the single source of its FMI value references, its
//! `modelDescription.xml`, get/set dispatch, parameter validation and the variable list in
//! [`variables.md`](../variables.md). Entries are [`crate::fmi::variables::Variable`]s over the
//! gear's [`Params`] and [`Outputs`].

mod table;

pub use table::variables;

use crate::dynamics::Outputs;
use crate::fmi::variables::{self as generic, ValueError};
use crate::params::{DriveMode, Params, StiffnessModel};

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
            reason: "the sum of |k_j| must stay below 1 so that k(t) > 0, allowed [0, 1)".into(),
        });
    }
    if params.model.drive_mode == DriveMode::NominalSpeed && params.operating.speed == 0.0 {
        // At standstill the nominal-speed mode has no mesh frequency and the sliding speed
        // stays at zero, where friction switches sign every step: hours of wall time.
        return Err(ValueError {
            name: "operating.speed".into(),
            value: 0.0,
            reason: "the nominal-speed mode (model.drive_mode = 1) needs a speed above 0; to \
                     start from rest use the drivetrain mode (model.drive_mode = 2)"
                .into(),
        });
    }
    Ok(())
}

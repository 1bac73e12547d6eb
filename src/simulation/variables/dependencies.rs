//! The true dependencies of the gear pair's outputs and state derivatives on its continuous
//! states, inputs and time, with their kinds: `<ModelStructure>`'s `dependencies` and
//! `dependenciesKind`, over every parameter set (the union of the drive modes, with and without
//! translations, friction and a tabulated mesh). `tests/model_structure.rs` checks them against
//! the exact Jacobian and finite differences both ways.

use crate::variables::DependencyKind::{self, Constant, Dependent, Fixed};

/// The positions q (state order), then their rates.
const POSITIONS: [&str; 8] = [
    "state.pinion.x",
    "state.pinion.y",
    "state.pinion.z",
    "state.pinion.theta",
    "state.gear.x",
    "state.gear.y",
    "state.gear.z",
    "state.gear.theta",
];
const RATES: [&str; 8] = [
    "state.pinion.vx",
    "state.pinion.vy",
    "state.pinion.vz",
    "state.pinion.omega",
    "state.gear.vx",
    "state.gear.vy",
    "state.gear.vz",
    "state.gear.omega",
];
/// The pinion's rotation: the mesh phase in the drivetrain mode, so every tabulated quantity
/// depends on it.
const PHASE: &str = "state.pinion.theta";
/// The independent variable: the mesh phase in the nominal-speed mode (n·Ω·t).
const TIME: &str = "time";
/// The input torques.
const TORQUES: [&str; 2] = ["drive.torque", "load.torque"];

type Dependencies = Vec<(&'static str, DependencyKind)>;

fn all_states() -> Dependencies {
    POSITIONS
        .iter()
        .chain(&RATES)
        .map(|&s| (s, Dependent))
        .collect()
}

/// The knowns of the output or state derivative `unknown` with their kinds (None for a name
/// that is neither). The mesh phase is the pinion's rotation in the drivetrain mode and the
/// nominal rotation, a function of time, in the nominal-speed mode: what depends on
/// `PHASE` beyond a factor depends on `TIME` too (FMI 3.0 lists it; FMI 2.0 cannot).
pub fn dependencies(unknown: &str) -> Option<Dependencies> {
    let mut d = on_states_and_inputs(unknown)?;
    if d.contains(&(PHASE, Dependent)) {
        d.push((TIME, Dependent));
    }
    Some(d)
}

/// [`dependencies`] on the continuous states and inputs.
fn on_states_and_inputs(unknown: &str) -> Option<Dependencies> {
    if let Some(of) = unknown
        .strip_prefix("der(")
        .and_then(|s| s.strip_suffix(')'))
    {
        if let Some(i) = POSITIONS.iter().position(|&p| p == of) {
            // dq/dt = q̇.
            return Some(vec![(RATES[i], Constant)]);
        }
        let i = RATES.iter().position(|&r| r == of)?;
        let mut d = all_states();
        if i == 3 || i == 7 {
            // The torques act on the rotations only (and, in the nominal-speed mode, on both
            // through the speed-holding drive), with the inertias as factors.
            d.extend(TORQUES.map(|t| (t, Fixed)));
        }
        return Some(d);
    }
    let body = |offset: usize, field: &str| -> Option<Dependencies> {
        let axis = |a: &str| ["x", "y", "z"].iter().position(|&x| x == a);
        if let Some(j) = axis(field) {
            return Some(vec![(POSITIONS[offset + j], Constant)]);
        }
        if let Some(j) = field.strip_prefix('v').and_then(axis) {
            return Some(vec![(RATES[offset + j], Constant)]);
        }
        if let Some(j) = field.strip_prefix("bearing_force_").and_then(axis) {
            return Some(vec![
                (POSITIONS[offset + j], Fixed),
                (RATES[offset + j], Fixed),
            ]);
        }
        match field {
            "theta" => Some(vec![(POSITIONS[offset + 3], Constant)]),
            "theta_rate" | "speed" => Some(vec![(RATES[offset + 3], Constant)]),
            _ => None,
        }
    };
    if let Some(field) = unknown.strip_prefix("pinion.") {
        return body(0, field);
    }
    if let Some(field) = unknown.strip_prefix("gear.") {
        return body(4, field);
    }
    let positions = || -> Dependencies {
        POSITIONS
            .iter()
            .map(|&p| (p, if p == PHASE { Dependent } else { Fixed }))
            .collect()
    };
    Some(match unknown {
        // δ = V·q − e(φ).
        "mesh.dte" => positions(),
        // δ̇ = V·q̇ − e'(φ) φ̇.
        "mesh.dte_rate" => {
            let mut d: Dependencies = RATES
                .iter()
                .map(|&r| {
                    (
                        r,
                        if r == "state.pinion.omega" {
                            Dependent
                        } else {
                            Fixed
                        },
                    )
                })
                .collect();
            d.push((PHASE, Dependent));
            d
        }
        // Functions of the mesh phase alone.
        "mesh.stiffness"
        | "mesh.ste"
        | "mesh.backlash"
        | "mesh.contact_position"
        | "mesh.phase"
        | "mesh.coast_threshold" => vec![(PHASE, Dependent)],
        // Functions of δ: of the positions.
        "mesh.contact" | "mesh.deflection" => POSITIONS.iter().map(|&p| (p, Dependent)).collect(),
        "mesh.force"
        | "mesh.friction_coefficient"
        | "mesh.friction_force"
        | "mesh.pair1.friction_coefficient"
        | "mesh.pair2.friction_coefficient"
        | "mesh.pair3.friction_coefficient" => all_states(),
        "drive.holding_torque" => {
            let mut d = all_states();
            d.extend(TORQUES.map(|t| (t, Fixed)));
            d
        }
        // b₀, a parameter.
        "mesh.drive_threshold" => vec![],
        _ => return None,
    })
}

//! The variable table of the flexible-shaft FMU ([`super::ShaftFmu`]): the single
//! source of its value references, `modelDescription.xml`, get/set and documentation. The order
//! of entries is the order of value references.

use super::fmu::{ShaftFmuParams as P, ShaftOutputs as O};
use crate::variables::{inline_table, local_var, real_output, real_param};
use crate::variables::{Access, Bounds, Causality, Depends, InlineTable, Unit, VarType, Variable};

/// The table, in value-reference order.
pub fn variables() -> &'static [Variable<P, O>] {
    static TABLE: InlineTable<P, O> = InlineTable::new();
    inline_table(&TABLE, || {
        vec![
            real_param!(P, O, Parameter, "shaft.stiffness", NewtonMetrePerRadian, None, Bounds::above(0.0, 1e10), "Torsional stiffness k between flange a and the driven-end inertia", stiffness),
            real_param!(P, O, Parameter, "shaft.damping", NewtonMetreSecondPerRadian, None, Bounds::closed(0.0, 1e7), "Torsional damping c in parallel with k", damping),
            real_param!(P, O, Parameter, "shaft.inertia", KilogramSquareMetre, None, Bounds::above(0.0, 1e5), "Inertia J lumped at the driven end b (propeller, entrained water, shaft)", inertia),
            real_param!(P, O, Parameter, "shaft.initial_speed", RadianPerSecond, Some("rpm"), Bounds::closed(-1e4, 1e4), "Driven-end speed omega_b at the start time", initial_speed),
            real_param!(P, O, Parameter, "shaft.initial_torque", NewtonMetre, None, Bounds::closed(-1e7, 1e7), "Spring torque k phi at the start time (initial twist = this / k)", initial_torque),
            real_param!(P, O, Input, "flange_a.speed", RadianPerSecond, Some("rpm"), Bounds::closed(-1e4, 1e4), "Speed omega_a of the driving flange (connect the gear's gear.speed)", speed_a),
            real_param!(P, O, Input, "flange_b.torque", NewtonMetre, None, Bounds::closed(-1e7, 1e7), "Load torque T_b on the driven end, opposing its rotation (connect the propeller's shaft.torque)", torque_b),
            real_output!(P, O, feeds ["flange_a.speed", "flange_b.speed_input"], "flange_a.torque", NewtonMetre, None, "Torque k phi + c (omega_a - omega_b) at flange a, opposing the driving side's rotation (connect to the gear's load.torque)", torque_a),
            real_output!(P, O, feeds ["flange_b.speed_input"], "flange_b.speed", RadianPerSecond, Some("rpm"), "Driven-end speed omega_b (connect to the propeller's shaft.speed); with shaft.driven_end = 2 the input flange_b.speed_input", speed_b),
            real_output!(P, O, "shaft.twist", Radian, Some("deg"), "Twist phi = theta_a - theta_b", twist),
            real_output!(P, O, "shaft.spring_torque", NewtonMetre, None, "Spring torque k phi", spring_torque),
            local_var!(P, O, "der(shaft.twist)", RadianPerSecond, "d phi/dt = omega_a - omega_b (continuous state 0: shaft.twist)", Access::Derivative { index: 0, of: "shaft.twist", nominal: 0.01, depends: Depends::Only(&["flange_a.speed", "flange_b.speed", "flange_b.speed_input"]) }),
            local_var!(P, O, "der(flange_b.speed)", RadianPerSecondSquared, "d omega_b/dt = (k phi + c (omega_a - omega_b) - T_b)/J (continuous state 1: flange_b.speed; 0 with shaft.driven_end = 2, where the state is the input flange_b.speed_input)", Access::Derivative { index: 1, of: "flange_b.speed", nominal: 100.0, depends: Depends::StatesAnd(&["flange_a.speed", "flange_b.torque"]) }),
            // Appended after the first table (issue 29), so that no value reference moved: the
            // massless coupling between two inertia-type components (two gear stages).
            Variable {
                name: "shaft.driven_end",
                description: "Driven end: 1 the lumped inertia J (flange_b.torque in, flange_b.speed out: before a load such as the propeller), 2 none: a massless coupling to an inertia-type component such as a second gear pair (flange_b.speed_input in, flange_b.drive_torque out to its drive.torque; shaft.inertia, shaft.initial_speed and flange_b.torque unused)",
                ty: VarType::Integer,
                causality: Causality::Parameter,
                unit: Unit::One,
                display_unit: None,
                access: Access::Param {
                    get: |p: &P| f64::from(p.driven_end),
                    set: |p: &mut P, v: f64| p.driven_end = v as i32,
                    bounds: Bounds::closed(1.0, 2.0),
                },
            },
            real_param!(P, O, Input, "flange_b.speed_input", RadianPerSecond, Some("rpm"), Bounds::closed(-1e4, 1e4), "Speed omega_b of the driven component with shaft.driven_end = 2 (connect the driven gear pair's pinion.speed); unused with shaft.driven_end = 1", speed_b_input),
            real_output!(P, O, feeds ["flange_a.speed", "flange_b.speed_input"], "flange_b.drive_torque", NewtonMetre, None, "Torque k phi + c (omega_a - omega_b) the shaft applies to its driven end, in the direction of rotation (shaft.driven_end = 2: connect to the driven gear pair's drive.torque)", drive_torque_b),
        ]
    })
}

//! The variable table of the drive-motor FMU ([`super::MotorFmu`]): the single
//! source of its value references, `modelDescription.xml`, get/set and documentation. The order
//! of entries is the order of value references.

use super::fmu::{MotorFmuParams as P, MotorOutputs as O};
use crate::fmi::variables::{inline_table, real_output, real_param, Bounds, InlineTable, Variable};

/// The table, in value-reference order.
pub fn variables() -> &'static [Variable<P, O>] {
    static TABLE: InlineTable<P, O> = InlineTable::new();
    inline_table(&TABLE, || {
        vec![
            real_param!(P, O, Parameter, "motor.rated_torque", NewtonMetre, None, Bounds::above(0.0, 1e6), "Rated (maximum) torque T_rated", motor.rated_torque),
            real_param!(P, O, Parameter, "motor.rated_power", Watt, Some("kW"), Bounds::above(0.0, 1e9), "Rated power P_rated: above the base speed P_rated/T_rated the torque limit is P_rated/|omega|", motor.rated_power),
            real_param!(P, O, Parameter, "motor.kp", NewtonMetreSecondPerRadian, None, Bounds::closed(0.0, 1e6), "Proportional gain K_p of the PI speed controller", motor.kp),
            real_param!(P, O, Parameter, "motor.ki", NewtonMetrePerRadian, None, Bounds::closed(0.0, 1e8), "Integral gain K_i of the PI speed controller", motor.ki),
            real_param!(P, O, Parameter, "motor.time_constant", Second, None, Bounds::above(0.0, 10.0), "Time constant tau of the first-order torque response", motor.time_constant),
            real_param!(P, O, Parameter, "motor.initial_torque", NewtonMetre, None, Bounds::closed(-1e6, 1e6), "Torque T at the start time; the controller's integral starts at T/K_i (no bump at zero speed error)", initial_torque),
            real_param!(P, O, Input, "speed.setpoint", RadianPerSecond, Some("rpm"), Bounds::closed(-1e4, 1e4), "Speed set-point omega_ref", motor.speed_setpoint),
            real_param!(P, O, Input, "shaft.speed", RadianPerSecond, Some("rpm"), Bounds::closed(-1e4, 1e4), "Measured shaft speed omega (connect the gear's pinion.speed)", shaft_speed),
            real_output!(P, O, "motor.torque", NewtonMetre, None, "Delivered torque T (connect to the gear's drive.torque)", torque),
            real_output!(P, O, feeds ["shaft.speed"], "motor.torque_limit", NewtonMetre, None, "Torque limit min(T_rated, P_rated/|omega|) at the measured speed", torque_limit),
            real_output!(P, O, feeds ["speed.setpoint", "shaft.speed"], "motor.speed_error", RadianPerSecond, Some("rpm"), "Speed error omega_ref - omega", speed_error),
            real_output!(P, O, feeds ["shaft.speed"], "motor.power", Watt, Some("kW"), "Mechanical power T omega", power),
        ]
    })
}

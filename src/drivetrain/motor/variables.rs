//! The variable table of the drive-motor FMU ([`super::MotorFmu`]): the single
//! source of its value references, `modelDescription.xml`, get/set and documentation. The order
//! of entries is the order of value references.

use super::fmu::{MotorFmuParams as P, MotorOutputs as O};
use crate::variables::{inline_table, local_var, real_output, real_param};
use crate::variables::{Access, Bounds, Depends, InlineTable, Variable};

/// The inputs the motor's equations read.
const SPEEDS: &[&str] = &["speed.setpoint", "shaft.speed"];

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
            real_output!(P, O, only ["shaft.speed"], "motor.torque_limit", NewtonMetre, None, "Torque limit min(T_rated, P_rated/|omega|) at the measured speed", torque_limit),
            real_output!(P, O, only ["speed.setpoint", "shaft.speed"], "motor.speed_error", RadianPerSecond, Some("rpm"), "Speed error omega_ref - omega", speed_error),
            real_output!(P, O, feeds ["shaft.speed"], "motor.power", Watt, Some("kW"), "Mechanical power T omega", power),
            local_var!(P, O, "motor.integral", Radian, "Integral of the speed error, int e dt (the PI controller's state; continuous state 0)", Access::State { index: 0 }),
            local_var!(P, O, "der(motor.integral)", RadianPerSecond, "d/dt of the integral: the speed error e, or 0 while the command is saturated and e drives it further (conditional integration)", Access::Derivative { index: 0, of: "motor.integral", nominal: 1.0, depends: Depends::StatesAnd(SPEEDS) }),
            local_var!(P, O, "der(motor.torque)", NewtonMetrePerSecond, "dT/dt = (clamp(K_p e + K_i int e, +-T_limit) - T)/tau (continuous state 1: motor.torque)", Access::Derivative { index: 1, of: "motor.torque", nominal: 1000.0, depends: Depends::StatesAnd(SPEEDS) }),
            local_var!(P, O, "motor.upper_limit_margin", NewtonMetre, "Event indicator T_limit - u: the command u = K_p e + K_i int e reaches the upper torque limit where it changes sign", Access::EventIndicator { index: 0 }),
            local_var!(P, O, "motor.lower_limit_margin", NewtonMetre, "Event indicator T_limit + u: the command reaches the lower torque limit where it changes sign", Access::EventIndicator { index: 1 }),
        ]
    })
}

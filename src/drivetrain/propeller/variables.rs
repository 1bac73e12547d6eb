//! The variable table of the marine propeller FMU ([`super::PropellerFmu`]): the
//! single source of its value references, `modelDescription.xml`, get/set and documentation.
//! The order of entries is the order of value references.

use super::fmu::{PropellerFmuParams as P, PropellerOutputs as O};
use crate::variables::{inline_table, real_output, real_param, Bounds, InlineTable, Variable};

/// The table, in value-reference order.
pub fn variables() -> &'static [Variable<P, O>] {
    static TABLE: InlineTable<P, O> = InlineTable::new();
    inline_table(&TABLE, || {
        vec![
            real_param!(P, O, Parameter, "propeller.diameter", Metre, None, Bounds::open(0.0, 50.0), "Propeller diameter D", propeller.diameter),
            real_param!(P, O, Parameter, "propeller.water_density", KilogramPerCubicMetre, None, Bounds::open(0.0, 2000.0), "Water density rho", propeller.water_density),
            real_param!(P, O, Parameter, "propeller.kq0", One, None, Bounds::open(0.0, 1.0), "Open-water torque coefficient K_Q(J) = kq0 + kq1 J + kq2 J^2: constant term (K_Q at J = 0)", propeller.kq[0]),
            real_param!(P, O, Parameter, "propeller.kq1", One, None, Bounds::closed(-1.0, 1.0), "K_Q(J): linear coefficient", propeller.kq[1]),
            real_param!(P, O, Parameter, "propeller.kq2", One, None, Bounds::closed(-1.0, 1.0), "K_Q(J): quadratic coefficient", propeller.kq[2]),
            real_param!(P, O, Parameter, "propeller.wake_fraction", One, None, Bounds::below(0.0, 1.0), "Wake fraction w: advance speed V_a = V_s (1 - w)", propeller.wake_fraction),
            real_param!(P, O, Input, "shaft.speed", RadianPerSecond, Some("rpm"), Bounds::closed(-1e4, 1e4), "Propeller shaft speed omega (connect the gear's gear.speed)", shaft_speed),
            real_param!(P, O, Input, "ship.speed", MetrePerSecond, None, Bounds::below(0.0, 100.0), "Ship speed V_s", propeller.ship_speed),
            real_output!(P, O, feeds ["shaft.speed", "ship.speed"], "shaft.torque", NewtonMetre, None, "Shaft torque Q = K_Q(J) rho n|n| D^5 absorbed by the propeller, with the sign of omega (connect to the gear's load.torque)", torque),
            real_output!(P, O, feeds ["shaft.speed", "ship.speed"], "propeller.kq", One, None, "Torque coefficient K_Q(J) in use, J = V_a/(|n| D) (0 at standstill)", kq),
            real_output!(P, O, feeds ["shaft.speed", "ship.speed"], "shaft.power", Watt, Some("kW"), "Power absorbed Q omega", power),
        ]
    })
}

//! The flexible shaft FMU (`modelIdentifier` `flexible_shaft`): the FMI 2.0 Co-Simulation
//! functions of [`beveloid_gear::drivetrain::shaft::ShaftFmu`], exported by
//! [`beveloid_gear::export_fmi2!`].

beveloid_gear::export_fmi2!(beveloid_gear::drivetrain::shaft::ShaftFmu);

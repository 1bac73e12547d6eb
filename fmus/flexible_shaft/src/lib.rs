//! The flexible shaft FMU (`modelIdentifier` `flexible_shaft`): the FMI 2.0 and FMI 3.0
//! Co-Simulation functions of [`beveloid::drivetrain::shaft::ShaftFmu`], exported by
//! [`beveloid_fmi::export_fmi2!`] and [`beveloid_fmi::export_fmi3!`].

beveloid_fmi::export_fmi2!(beveloid::drivetrain::shaft::ShaftFmu);
beveloid_fmi::export_fmi3!(beveloid::drivetrain::shaft::ShaftFmu);

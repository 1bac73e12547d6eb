//! The electric drive motor FMU (`modelIdentifier` `drive_motor`): the FMI 2.0 and FMI 3.0 Co-Simulation functions of
//! [`beveloid::drivetrain::motor::MotorFmu`], exported by [`beveloid_fmi::export_fmi2!`] and
//! [`beveloid_fmi::export_fmi3!`].

beveloid_fmi::export_fmi2!(beveloid::drivetrain::motor::MotorFmu);
beveloid_fmi::export_fmi3!(beveloid::drivetrain::motor::MotorFmu);

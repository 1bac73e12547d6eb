//! The marine propeller load FMU (`modelIdentifier` `marine_propeller`): the FMI 2.0 and FMI 3.0 Co-Simulation functions of
//! [`beveloid::drivetrain::propeller::PropellerFmu`], exported by [`beveloid_fmi::export_fmi2!`] and
//! [`beveloid_fmi::export_fmi3!`].

beveloid_fmi::export_fmi2!(beveloid::drivetrain::propeller::PropellerFmu);
beveloid_fmi::export_fmi3!(beveloid::drivetrain::propeller::PropellerFmu);

//! The marine propeller load FMU (`modelIdentifier` `marine_propeller`): the FMI 2.0 and FMI 3.0 Co-Simulation functions of
//! [`beveloid_gear::drivetrain::propeller::PropellerFmu`], exported by [`beveloid_gear::export_fmi2!`] and
//! [`beveloid_gear::export_fmi3!`].

beveloid_gear::export_fmi2!(beveloid_gear::drivetrain::propeller::PropellerFmu);
beveloid_gear::export_fmi3!(beveloid_gear::drivetrain::propeller::PropellerFmu);

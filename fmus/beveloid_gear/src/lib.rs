//! The crossed beveloid gear pair FMU (`modelIdentifier` `beveloid_gear`): the FMI 2.0 and FMI
//! 3.0 functions (Co-Simulation and Model Exchange) of [`beveloid::simulation::fmu::GearFmu`],
//! exported by [`beveloid_fmi::export_fmi2!`] and [`beveloid_fmi::export_fmi3!`].

beveloid_fmi::export_fmi2!(beveloid::simulation::fmu::GearFmu);
beveloid_fmi::export_fmi3!(beveloid::simulation::fmu::GearFmu);

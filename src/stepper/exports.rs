//! The C ABI of this library: the FMI 2.0 and FMI 3.0 functions of the gear-pair FMU (feature
//! `export`, on by default; turn it off when linking this crate into another FMU library).

crate::export_fmi2!(crate::stepper::fmu::GearFmu);
crate::export_fmi3!(crate::stepper::fmu::GearFmu);

//! The model-free FMI layer: [`fmi`] (FMI 2.0, Co-Simulation and Model Exchange: C ABI, instance
//! state machine, model description, packer) and [`fmi3`] (FMI 3.0 over the same instance),
//! generic over [`fmi::FmuModel`]. A model implements `FmuModel` in the simulation library; its
//! FMU crate (`fmus/<model>`) exports the C functions with [`export_fmi2!`] and [`export_fmi3!`].
//! The variable table's types, the state framing and the message number text come from
//! `beveloid-interface`, re-exported here as [`fmi::variables`], [`framing`] and [`text`].

pub use beveloid_interface::{framing, text};

pub mod fmi;
pub mod fmi3;

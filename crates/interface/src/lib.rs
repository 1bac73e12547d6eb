//! What a model shows of itself, independent of any FMI version and of the physics: the types of
//! a variable table ([`variables`]: causality, variability, units, bounds and the errors of a
//! value), the checked byte framing of saved states ([`framing`]) and the round-trip number text
//! of messages ([`text`]). The simulation library declares its models' tables with these types;
//! the FMI layer renders them.

pub mod framing;
pub mod text;
pub mod variables;

//! Friction law used by the equations of motion.

use crate::friction::{ContactKinematics, XuKahraman};

/// How the flank friction coefficient μ is obtained for a tooth pair.
#[derive(Debug, Clone, PartialEq)]
#[allow(clippy::large_enum_variant)] // one per gear pair, read in every right-hand side: kept inline
pub enum FrictionLaw {
    /// Frictionless flanks.
    None,
    /// Xu & Kahraman's EHL regression (docs/model.md §6), clamped.
    XuKahraman(XuKahraman),
}

impl FrictionLaw {
    /// Friction coefficient μ ≥ 0 of one contact.
    #[inline]
    pub fn mu(&self, contact: &ContactKinematics) -> f64 {
        match self {
            FrictionLaw::None => 0.0,
            FrictionLaw::XuKahraman(law) => law.mu(contact),
        }
    }
}

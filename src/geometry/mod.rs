//! Gear geometry (docs/model.md §2): direction cosines of the mesh normal force and, per face-width
//! slice, the involute geometry of a beveloid (conical involute) gear.
//!
//! [`GearSpec`]/[`PairSpec`] are the inputs, [`GearSlice`] one gear's transverse section at
//! axial position z, [`SlicePair`] the mesh of one slice (centre distance, line of action, path
//! of contact), [`PairGeometry`] the sliced pair and [`ContactKinematics`] rolling and sliding
//! at one contact point.

mod contact;
mod error;
mod involute;
mod pair;
mod slice;
mod spec;

pub use contact::ContactKinematics;
pub use error::GeometryError;
pub use involute::{inv, inv_inverse};
pub use pair::{PairGeometry, SlicePair, BASE_PITCH_TOLERANCE};
pub use slice::GearSlice;
pub use spec::{GearSpec, PairSpec, RootFillet};

/// Direction cosines of the normal mesh force in one gear's local frame (docs/model.md §2).
///
/// Components: tangential `a_t`, radial `a_r` and axial `a_a` (dimensionless, unit vector).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DirectionCosines {
    /// Radial component a_r (along the gear's x axis, towards the mesh).
    pub radial: f64,
    /// Tangential component a_t (along the gear's y axis, the pitch-line direction).
    pub tangential: f64,
    /// Axial component a_a (along the gear's own axis z).
    pub axial: f64,
}

impl DirectionCosines {
    /// Direction cosines from the normal pressure angle α_n, helix angle β and cone angle δ
    /// (all rad). The signs of β and δ carry the gear's hand and cone orientation:
    ///
    /// a_t = cos α_n cos β,
    /// a_r = sin α_n cos δ + cos α_n sin β sin δ,
    /// a_a = cos α_n sin β cos δ − sin α_n sin δ.
    pub fn new(normal_pressure_angle: f64, helix_angle: f64, cone_angle: f64) -> Self {
        let (sa, ca) = libm::sincos(normal_pressure_angle);
        let (sb, cb) = libm::sincos(helix_angle);
        let (sd, cd) = libm::sincos(cone_angle);
        Self {
            tangential: ca * cb,
            radial: sa * cd + ca * sb * sd,
            axial: ca * sb * cd - sa * sd,
        }
    }

    /// Euclidean norm (1 for any angles; kept for checks).
    pub fn norm(&self) -> f64 {
        (self.radial.powi(2) + self.tangential.powi(2) + self.axial.powi(2)).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cosines_are_a_unit_vector_and_reduce_to_spur() {
        let spur = DirectionCosines::new(20f64.to_radians(), 0.0, 0.0);
        assert!((spur.tangential - libm::cos(20f64.to_radians())).abs() < 1e-15);
        assert!((spur.radial - libm::sin(20f64.to_radians())).abs() < 1e-15);
        assert_eq!(spur.axial, 0.0);
        for &(a, b, d) in &[(0.35, 0.2, 0.1), (0.3, -0.4, 0.25), (0.2, 0.5, -0.3)] {
            let c = DirectionCosines::new(a, b, d);
            assert!((c.norm() - 1.0).abs() < 1e-14, "{c:?}");
        }
    }
}

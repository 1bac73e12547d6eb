//! The lumped bodies of the two gears: the mass m and the polar moment of inertia J each gear
//! contributes to the equations of motion (docs/model.md §3, "Bodies").
//!
//! Unless given (a positive `pinion.mass`, `pinion.inertia`, ...), both follow from the
//! geometry: a disc of the reference radius r = m_n·N / (2 cos β) over the face width b, less
//! the bore r_i, of density ρ,
//!
//!   m = ρ π (r² − r_i²) b,    J = m (r² + r_i²) / 2.
//!
//! A hub, or a share of the shaft lumped into the body, is expressed through ρ (e.g. 1.3 ×
//! steel's for the reconstructed paper case, `params/paper-reconstruction.toml`).

use super::{GearParams, MeshParams};

/// Density ρ of steel (kg/m³): the default of `pinion.density` and `gear.density`.
pub const STEEL_DENSITY: f64 = 7850.0;

/// The lumped body of one gear in the equations of motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Body {
    /// Mass m (kg) of the three translations.
    pub mass: f64,
    /// Polar moment of inertia J about the gear axis (kg·m²).
    pub inertia: f64,
}

/// The disc body of density ρ (kg/m³), outer radius r (m), width b (m) and bore radius r_i (m):
/// m = ρπ(r² − r_i²)b, J = m(r² + r_i²)/2.
pub fn disc(density: f64, radius: f64, width: f64, bore: f64) -> Body {
    let mass = density * std::f64::consts::PI * (radius * radius - bore * bore) * width;
    Body {
        mass,
        inertia: 0.5 * mass * (radius * radius + bore * bore),
    }
}

impl GearParams {
    /// Reference (pitch) radius r = m_n·N / (2 cos β) (m) for the normal module m_n (m).
    pub fn reference_radius(&self, normal_module: f64) -> f64 {
        normal_module * self.teeth as f64 / (2.0 * libm::cos(self.helix_angle))
    }

    /// The body computed from the geometry ([`disc`] of the reference radius over the face
    /// width less the bore, of `density`), whatever `mass` and `inertia` say.
    pub fn geometric_body(&self, mesh: &MeshParams) -> Body {
        disc(
            self.density,
            self.reference_radius(mesh.normal_module),
            mesh.face_width,
            self.bore_radius,
        )
    }

    /// The body in use: `mass` and `inertia` as given where positive, each from the geometry
    /// ([`GearParams::geometric_body`]) where 0.
    pub fn body(&self, mesh: &MeshParams) -> Body {
        let geometric = self.geometric_body(mesh);
        let given = |v: f64, derived: f64| if v > 0.0 { v } else { derived };
        Body {
            mass: given(self.mass, geometric.mass),
            inertia: given(self.inertia, geometric.inertia),
        }
    }

    /// Whether the body takes anything from the geometry (`mass` or `inertia` left at 0).
    pub fn body_from_geometry(&self) -> bool {
        self.mass <= 0.0 || self.inertia <= 0.0
    }
}

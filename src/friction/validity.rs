//! Input ranges of the Xu & Kahraman regression, and what the model does outside them.
//!
//! # Range of validity (issue 11)
//!
//! The regression (Xu, Kahraman, Anderson & Maddock, J. Mech. Des. 129 (2007) 58–68) is a fit
//! to thermal EHL line-contact solutions for one lubricant over a finite grid of P_h, SR, V_e, R,
//! ν0 and the composite roughness S; it says nothing beyond that grid. **Not verified here**: the
//! 2007 paper's own table of the fitted ranges was not available to this project (the seed
//! paper lost its tables, and the original could not be consulted), so no claim is made that the
//! box below coincides with the fitted data range; it is this project's choice, made from the
//! formula's behaviour.
//!
//! What the model does outside:
//! - P_h, |SR|, |V_e| and R: clamped to the [`ValidityBox`] (μ is held at its value on the box
//!   edge, a constant extrapolation, no warning).
//! - S (from `pinion.Ra`, `gear.Ra`): not clamped. The term b9·exp(S[µm]) makes μ grow as
//!   exp(exp(S)): at the check-value conditions (P_h = 1 GPa, SR = 0.3, V_e = 10 m/s,
//!   ν0 = 10 cP, R = 10 mm) μ = 0.0175 at S = 0.3 µm, 0.1 at S* = 1.43 µm and about 200 at
//!   2.8 µm. Such values are not lubricated friction, so μ is bounded by
//!   `lubricant.friction_limit` (default 0.1, boundary-lubricated steel): above S* the regression
//!   is cut, not extrapolated, and μ sits at the bound wherever the sliding is large enough.
//!   [`super::XuKahraman::saturating_roughness`] gives S* for any contact. On the default pair
//!   (2500 rpm, 800 N·m) no pair contact reaches the bound at Ra = 0.8 µm, 24 % of the loaded
//!   pair samples do at 1.4 µm and 97 % at 2.0 µm (`tests/mesh_physics.rs`): above Ra ≈ 1.4 µm
//!   friction no longer depends on the roughness, which matters for any Ra sweep through that
//!   range. No run-time warning is issued (the FMU's logger belongs to the FMI layer); the
//!   per-pair outputs `mesh.pairN.friction_coefficient` show the bound.

use crate::params::{Range, RangeError};

/// Ranges the regression inputs are clamped to before evaluation (SI units).
///
/// **Choice** (defaults): the regression was fitted to thermal EHL line-contact solutions over a
/// finite window of gear operating conditions; outside it the power laws are extrapolations and
/// two of them diverge: V_e^b6 (b6 < 0) as V_e → 0 and R^b8 (b8 < 0) as R → 0 (contact near a
/// base circle, where P_h → ∞ too). The defaults cut exactly those divergences and keep the rest
/// of the gear operating range untouched:
/// - P_h ∈ [0, 3 GPa]: P_h^b2 → 0 smoothly with the load, so no lower clamp is needed and μ stays
///   continuous down to μ = 0 at zero load; 3 GPa is above the contact stress of hardened steel
///   flanks and only bites where R → 0.
/// - |V_e| ∈ [0.5, 50] m/s: below 0.5 m/s the film collapses towards boundary friction that the
///   EHL fit does not describe (there V_e^b6 would rise without bound).
/// - R ∈ [1 mm, 1 m]: below 1 mm the contact is within a fraction of a module of the base circle.
/// - |SR| ≤ 2: the kinematic maximum for rolling speeds of one sign (one surface at rest); larger
///   values only arise for V_e → 0 with counter-sliding.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ValidityBox {
    /// Lowest maximum Hertzian pressure P_h used (Pa), ≥ 0.
    pub pressure_min: f64,
    /// Highest maximum Hertzian pressure P_h used (Pa).
    pub pressure_max: f64,
    /// Lowest entrainment speed |V_e| used (m/s), > 0.
    pub entrainment_speed_min: f64,
    /// Highest entrainment speed |V_e| used (m/s).
    pub entrainment_speed_max: f64,
    /// Lowest effective radius R used (m), > 0.
    pub radius_min: f64,
    /// Highest effective radius R used (m).
    pub radius_max: f64,
    /// Highest slide-to-roll ratio |SR| used (dimensionless), > 0.
    pub slide_to_roll_max: f64,
}

impl Default for ValidityBox {
    fn default() -> Self {
        Self {
            pressure_min: 0.0,
            pressure_max: 3e9,
            entrainment_speed_min: 0.5,
            entrainment_speed_max: 50.0,
            radius_min: 1e-3,
            radius_max: 1.0,
            slide_to_roll_max: 2.0,
        }
    }
}

impl ValidityBox {
    /// Checks 0 ≤ min ≤ max < ∞ for every range (minimum > 0 where the regression takes a log).
    pub(super) fn check(&self) -> Result<(), RangeError> {
        let ranges = [
            (
                "pressure",
                "Pa",
                self.pressure_min,
                self.pressure_max,
                false,
            ),
            (
                "entrainment_speed",
                "m/s",
                self.entrainment_speed_min,
                self.entrainment_speed_max,
                true,
            ),
            ("radius", "m", self.radius_min, self.radius_max, true),
        ];
        for (name, unit, lo, hi, strict) in ranges {
            let from_zero = if strict {
                Range::open(0.0, f64::INFINITY, unit)
            } else {
                Range::below(0.0, f64::INFINITY, unit)
            };
            from_zero.check(format!("validity.{name}_min"), lo)?;
            Range::below(lo, f64::INFINITY, unit).check(format!("validity.{name}_max"), hi)?;
        }
        Range::open(0.0, f64::INFINITY, "")
            .check("validity.slide_to_roll_max", self.slide_to_roll_max)?;
        Ok(())
    }
}

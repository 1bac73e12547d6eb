//! The allowed range of every parameter, declared once.
//!
//! Each parameter of [`super::Params`] has one [`Range`] here: its ends, whether each end is
//! included, and its SI unit. The same declaration is used by
//! - the single-value checks of the physics (`GearSpec::validate`, the surface and friction
//!   laws), which answer with a [`RangeError`],
//! - the gear FMU's variable table, which builds each parameter's `Bounds` (and so the
//!   advertised `min`/`max` of `modelDescription.xml`) from it,
//! - the messages, which all read "`name = value: out of range, allowed [min, max] unit`" (the
//!   unit after the range applies to the value as well; none for dimensionless parameters).
//!
//! Every end is admissible for the default parameter set when set alone
//! (`fmus/beveloid_gear/tests/parameter_bounds.rs`); a few ends are refused in combination with other parameters
//! (e.g. a pinion helix angle the gear's does not mirror), and those messages name the other
//! parameters.

use crate::text::Number;
use crate::variables::Bounds;

const DEG: f64 = std::f64::consts::PI / 180.0;

/// An interval of allowed values with its unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Lower end.
    pub min: f64,
    /// Upper end.
    pub max: f64,
    /// The lower end itself is excluded.
    pub min_open: bool,
    /// The upper end itself is excluded.
    pub max_open: bool,
    /// SI unit of the value ("" for a dimensionless one), as the FMI unit names write it.
    pub unit: &'static str,
}

impl Range {
    /// min ≤ v ≤ max.
    pub const fn closed(min: f64, max: f64, unit: &'static str) -> Self {
        Self {
            min,
            max,
            min_open: false,
            max_open: false,
            unit,
        }
    }
    /// min < v ≤ max.
    pub const fn above(min: f64, max: f64, unit: &'static str) -> Self {
        Self {
            min_open: true,
            ..Self::closed(min, max, unit)
        }
    }
    /// min ≤ v < max.
    pub const fn below(min: f64, max: f64, unit: &'static str) -> Self {
        Self {
            max_open: true,
            ..Self::closed(min, max, unit)
        }
    }
    /// min < v < max.
    pub const fn open(min: f64, max: f64, unit: &'static str) -> Self {
        Self {
            min_open: true,
            max_open: true,
            ..Self::closed(min, max, unit)
        }
    }

    /// The interval without its unit, as the variable tables declare it (the advertised
    /// `min`/`max` and the FMI layer's checks come from it).
    pub const fn bounds(&self) -> Bounds {
        Bounds {
            min: self.min,
            max: self.max,
            min_open: self.min_open,
            max_open: self.max_open,
        }
    }

    /// Whether `v` lies inside (NaN never does).
    pub fn contains(&self, v: f64) -> bool {
        self.bounds().contains(v)
    }

    /// `Ok` when `value` lies inside, else the [`RangeError`] naming `name`.
    pub fn check(&self, name: impl Into<String>, value: f64) -> Result<(), RangeError> {
        if self.contains(value) {
            Ok(())
        } else {
            Err(RangeError {
                name: name.into(),
                value,
                range: *self,
            })
        }
    }

    /// The range in interval notation with its unit, e.g. "(0, 0.00005] m", "[5, 500]".
    pub fn describe(&self) -> String {
        let space = if self.unit.is_empty() { "" } else { " " };
        format!("{}{space}{}", self.bounds().describe(), self.unit)
    }
}

/// A value outside its parameter's declared [`Range`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{name} = {}: {}, allowed {}", Number(*.value), verdict(*.value), .range.describe())]
pub struct RangeError {
    /// The parameter, by its variable name (`pinion.teeth`, `mesh.face_width`, ...).
    pub name: String,
    /// The rejected value (SI units).
    pub value: f64,
    /// The allowed range.
    pub range: Range,
}

/// What is wrong with a value outside its range, as the FMI layer's checks say it.
fn verdict(value: f64) -> &'static str {
    if value.is_finite() {
        "out of range"
    } else {
        "must be finite"
    }
}

/// The declared ranges, by field of the parameter set (the same for the pinion and the gear).
pub mod ranges {
    use super::{Range, DEG};

    /// `*.teeth`: few enough for a pinion with profile shift, many enough for a large wheel.
    pub const TEETH: Range = Range::closed(5.0, 500.0, "");
    /// `*.helix_angle` β: up to 45° either hand (beyond it the axial force exceeds the
    /// tangential and helical gears are not made).
    pub const HELIX_ANGLE: Range = Range::closed(-45.0 * DEG, 45.0 * DEG, "rad");
    /// `*.cone_angle` δ: beveloids are made with small cone angles (the profile shift changes
    /// by b·tan δ / m_n across the face); 30° either way.
    pub const CONE_ANGLE: Range = Range::closed(-30.0 * DEG, 30.0 * DEG, "rad");
    /// `*.profile_shift` x₀: the range of ISO 21771's practical shifts.
    pub const PROFILE_SHIFT: Range = Range::closed(-1.0, 1.5, "");
    /// `*.mass` (0: from the geometry).
    pub const MASS: Range = Range::closed(0.0, 1e6, "kg");
    /// `*.inertia` (0: from the geometry).
    pub const INERTIA: Range = Range::closed(0.0, 1e6, "kg.m2");
    /// `*.density` of the body.
    pub const DENSITY: Range = Range::closed(500.0, 1e5, "kg/m3");
    /// `*.bore_radius` r_int: from 1 mm (a solid body has no fillet foundation ratio
    /// r_f / r_int) to 10 m; it must also lie inside the root circle, which the geometry checks.
    pub const BORE_RADIUS: Range = Range::closed(1e-3, 10.0, "m");
    /// `*.young_modulus` E: polymers (1 GPa) to diamond.
    pub const YOUNG_MODULUS: Range = Range::above(1e9, 1e13, "Pa");
    /// `*.poisson_ratio` ν: ordinary (non-auxetic) solids.
    pub const POISSON_RATIO: Range = Range::open(0.0, 0.5, "");
    /// `*.support_stiffness_*`.
    pub const SUPPORT_STIFFNESS: Range = Range::closed(0.0, 1e13, "N/m");
    /// `*.support_damping_*`.
    pub const SUPPORT_DAMPING: Range = Range::closed(0.0, 1e9, "N.s/m");
    /// `*.Ra`: from super-finished (0.01 µm) to rough-cast flanks (50 µm). The lower end keeps
    /// the default fractal dimension D = 1.528/Ra\[µm\]^0.042 below 2 (it reaches 2 at
    /// Ra = 1.7e-9 m).
    pub const RA: Range = Range::closed(1e-8, 50e-6, "m");
    /// `*.fractal_dimension` D of a profile.
    pub const FRACTAL_DIMENSION: Range = Range::open(1.0, 2.0, "");
    /// `*.fractal_roughness` G.
    pub const FRACTAL_ROUGHNESS: Range = Range::above(0.0, 1e-3, "m");

    /// `mesh.normal_module` m_n.
    pub const NORMAL_MODULE: Range = Range::above(1e-4, 0.1, "m");
    /// `mesh.normal_pressure_angle` α_n.
    pub const NORMAL_PRESSURE_ANGLE: Range = Range::open(5.0 * DEG, 40.0 * DEG, "rad");
    /// `mesh.face_width` b: from 1 mm (thinner, the slices lose the contact between them).
    pub const FACE_WIDTH: Range = Range::closed(1e-3, 2.0, "m");
    /// `mesh.addendum_coefficient` h_a*: stub (0.5) to high-addendum (2) teeth.
    pub const ADDENDUM_COEFFICIENT: Range = Range::closed(0.5, 2.0, "");
    /// `mesh.tip_clearance_coefficient` c*: the basic racks' 0.1 to 0.5 (ISO 53: 0.25 to 0.4).
    pub const TIP_CLEARANCE_COEFFICIENT: Range = Range::closed(0.1, 0.5, "");
    /// `mesh.backlash0` b₀.
    pub const BACKLASH0: Range = Range::closed(0.0, 1e-2, "m");
    /// `mesh.damping_ratio` ζ_m.
    pub const DAMPING_RATIO: Range = Range::closed(0.0, 1.0, "");
    /// `mesh.k_mean` k_m.
    pub const K_MEAN: Range = Range::above(0.0, 1e13, "N/m");
    /// `mesh.k_amp*`: each below 1 in magnitude (their sum too, checked with the stiffness
    /// model).
    pub const K_AMP: Range = Range::open(-1.0, 1.0, "");
    /// `mesh.k_phase*` and `mesh.ste_phase`.
    pub const PHASE: Range = Range::closed(-10.0, 10.0, "rad");
    /// `mesh.ste_amplitude` e_a.
    pub const STE_AMPLITUDE: Range = Range::closed(0.0, 1e-3, "m");
    /// `mesh.slices` of the potential-energy stiffness.
    pub const SLICES: Range = Range::closed(1.0, 400.0, "");
    /// `mesh.table_resolution`, points per mesh cycle.
    pub const TABLE_RESOLUTION: Range = Range::closed(16.0, 262144.0, "");

    /// `operating.speed` n (0 only in the drivetrain mode, checked with it).
    pub const SPEED: Range = Range::closed(0.0, 2e4, "rad/s");
    /// `drive.torque` and `load.torque`.
    pub const TORQUE: Range = Range::closed(-1e7, 1e7, "N.m");
    /// `drive.torque_fluctuation` T_pv.
    pub const TORQUE_FLUCTUATION: Range = Range::closed(0.0, 1e7, "N.m");

    /// `lubricant.viscosity` ν₀.
    pub const VISCOSITY: Range = Range::above(0.0, 10.0, "Pa.s");
    /// `lubricant.friction_limit` μ_max.
    pub const FRICTION_LIMIT: Range = Range::closed(0.0, 1.0, "");

    /// `surface.cutoff_wavelength` λ_c: from 1 µm (a profilometer's stylus radius) to 1 cm.
    pub const CUTOFF_WAVELENGTH: Range = Range::closed(1e-6, 1e-2, "m");
    /// `surface.seed` (what an FMI Integer holds).
    pub const SEED: Range = Range::closed(0.0, 2147483647.0, "");

    /// `solver.rel_tol`.
    pub const REL_TOL: Range = Range::open(0.0, 1.0, "");
    /// `solver.abs_tol`.
    pub const ABS_TOL: Range = Range::above(0.0, 1.0, "m");
    /// `solver.max_step` and `solver.fixed_step`.
    pub const STEP: Range = Range::above(0.0, 1.0, "s");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ends_follow_their_kind_and_the_message_names_value_range_and_unit() {
        let r = Range::above(0.0, 1e-4, "m");
        assert!(!r.contains(0.0) && r.contains(1e-4) && !r.contains(f64::NAN));
        assert!(Range::below(0.0, 1.0, "").contains(0.0));
        assert!(!Range::below(0.0, 1.0, "").contains(1.0));
        let e = r.check("pinion.Ra", -2e-7).unwrap_err();
        assert_eq!(
            e.to_string(),
            "pinion.Ra = -0.0000002: out of range, allowed (0, 0.0001] m"
        );
        assert_eq!((e.value, e.range), (-2e-7, r));
        let e = ranges::TEETH.check("gear.teeth", 3.0).unwrap_err();
        assert_eq!(
            e.to_string(),
            "gear.teeth = 3: out of range, allowed [5, 500]"
        );
    }
}

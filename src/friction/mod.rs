//! Time-varying tooth friction: the Xu & Kahraman (2007) EHL regression (docs/model.md §6).
//!
//! μ = exp(f)·P_h^b2·|SR|^b3·V_e^b6·ν0^b7·R^b8,
//! f = b1 + b4·|SR|·P_h·log10(ν0) + b5·exp(−|SR|·P_h·log10(ν0)) + b9·exp(S),
//!
//! in the regression's units: P_h GPa, V_e m/s, ν0 mPa·s (cP), R m, S µm. The API takes SI
//! (Pa, m/s, Pa·s, m, m) and converts. The returned μ is a magnitude in [0, μ_max]; the sliding
//! direction (λ_i = ±1 about the pitch point) is the caller's, e.g. the sign of
//! [`ContactKinematics::slide_to_roll`].
//!
//! Contact pressure: Hertz line contact, P_h = sqrt(w E*/(π R)) with
//! 1/E* = (1−ν_p²)/E_p + (1−ν_g²)/E_g as in docs/model.md §6. That is Johnson's E*, for which the
//! half-width is a = sqrt(4 w R/(π E*)) and P_h = 2w/(π a); with the plane-strain modulus
//! E' = 2E* of EHL texts the same pressure reads sqrt(w E'/(2π R)). No factor is lost either way.

mod tables;
mod tangent;
mod validity;

use crate::params::{ranges, Range, RangeError};
use tables::{ExpTable, LnTable};
pub use validity::ValidityBox;

/// Regression coefficients b1..b9 of Xu & Kahraman (docs/model.md §6 table), dimensionless in the
/// regression's units.
pub const XU_KAHRAMAN_B: [f64; 9] = [
    -8.916465, 1.03303, 1.036077, -0.354068, 2.812084, -0.100601, 0.752755, -0.390958, 0.620305,
];

/// Default upper bound μ_max on the friction coefficient (dimensionless).
///
/// **Choice**: 0.1, about the boundary-lubricated steel-on-steel level; a full-film or
/// mixed EHL tooth contact stays below it. The regression exceeds it only by extrapolation, chiefly
/// in roughness: at the check-value conditions μ reaches 0.1 near S = 1.4 µm and 200 at 2.8 µm.
pub const DEFAULT_MU_MAX: f64 = 0.1;

/// Composite roughness S = (Ra_p + Ra_g)/2 (m) from the pinion and gear Ra (m) (docs/model.md §6
/// **choice**).
pub fn composite_roughness(ra_pinion: f64, ra_gear: f64) -> f64 {
    0.5 * (ra_pinion + ra_gear)
}

/// Lubricant, surface and material data of one gear pair for the regression (SI units).
#[derive(Debug, Clone, PartialEq)]
pub struct XuKahramanSpec {
    /// Absolute inlet viscosity ν0 (Pa·s), > 0; 0.01 Pa·s = 10 cP.
    pub inlet_viscosity: f64,
    /// Composite roughness S (m), ≥ 0; see [`composite_roughness`].
    pub composite_roughness: f64,
    /// Young's modulus E_p of the pinion (Pa).
    pub young_modulus_pinion: f64,
    /// Poisson's ratio ν_p of the pinion (dimensionless).
    pub poisson_ratio_pinion: f64,
    /// Young's modulus E_g of the gear (Pa).
    pub young_modulus_gear: f64,
    /// Poisson's ratio ν_g of the gear (dimensionless).
    pub poisson_ratio_gear: f64,
    /// Upper bound μ_max on the returned μ (dimensionless), ≥ 0.
    pub mu_max: f64,
    /// Ranges the regression inputs are clamped to.
    pub validity: ValidityBox,
}

impl XuKahramanSpec {
    /// Steel pair (E = 206 GPa, ν = 0.3), [`DEFAULT_MU_MAX`], default [`ValidityBox`]; ν0 in Pa·s,
    /// S in m.
    pub fn steel(inlet_viscosity: f64, composite_roughness: f64) -> Self {
        Self {
            inlet_viscosity,
            composite_roughness,
            young_modulus_pinion: 206e9,
            poisson_ratio_pinion: 0.3,
            young_modulus_gear: 206e9,
            poisson_ratio_gear: 0.3,
            mu_max: DEFAULT_MU_MAX,
            validity: ValidityBox::default(),
        }
    }
}

/// Instantaneous kinematics and load of one tooth-pair contact (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactKinematics {
    /// Rolling (surface) speed of the pinion flank V_p = ω_p ρ_p (m/s).
    pub rolling_speed_pinion: f64,
    /// Rolling (surface) speed of the gear flank V_g = ω_g ρ_g (m/s).
    pub rolling_speed_gear: f64,
    /// Radius of curvature ρ_p of the pinion involute at the contact (m).
    pub curvature_radius_pinion: f64,
    /// Radius of curvature ρ_g of the gear involute at the contact (m).
    pub curvature_radius_gear: f64,
    /// Normal load per unit contact length w (N/m).
    pub load_per_length: f64,
}

impl ContactKinematics {
    /// Kinematics from the gear speeds ω_p, ω_g (rad/s), the involute radii of curvature
    /// ρ_p, ρ_g (m) and the load per unit length w (N/m): V_i = ω_i ρ_i.
    pub fn from_rotation(omega_p: f64, rho_p: f64, omega_g: f64, rho_g: f64, w: f64) -> Self {
        Self {
            rolling_speed_pinion: omega_p * rho_p,
            rolling_speed_gear: omega_g * rho_g,
            curvature_radius_pinion: rho_p,
            curvature_radius_gear: rho_g,
            load_per_length: w,
        }
    }

    /// Entrainment velocity V_e = (V_p + V_g)/2 (m/s).
    pub fn entrainment_speed(&self) -> f64 {
        0.5 * (self.rolling_speed_pinion + self.rolling_speed_gear)
    }

    /// Slide-to-roll ratio SR = (V_p − V_g)/V_e (dimensionless, signed: > 0 where the pinion
    /// surface is faster). Zero at the pitch point; ±∞ if V_e = 0 with sliding.
    pub fn slide_to_roll(&self) -> f64 {
        let slide = self.rolling_speed_pinion - self.rolling_speed_gear;
        if slide == 0.0 {
            0.0
        } else {
            slide / self.entrainment_speed()
        }
    }

    /// Effective radius of curvature R = ρ_p ρ_g/(ρ_p + ρ_g) (m); 0 if either radius is ≤ 0
    /// (contact at or below a base circle), the other radius if one is infinite.
    pub fn effective_radius(&self) -> f64 {
        let (a, b) = (self.curvature_radius_pinion, self.curvature_radius_gear);
        if a > 0.0 && b > 0.0 {
            1.0 / (1.0 / a + 1.0 / b)
        } else {
            0.0
        }
    }
}

/// The Xu & Kahraman friction law with its constants precomputed; cheap and allocation-free to
/// evaluate in the ODE right-hand side.
#[derive(Debug, Clone)]
pub struct XuKahraman {
    /// b1 + b9·exp(S[µm]) + b7·ln(ν0[cP]).
    ln_constant: f64,
    /// b9·exp(S[µm]), the roughness part of `ln_constant`.
    roughness_term: f64,
    /// log10(ν0[cP]).
    log10_viscosity: f64,
    /// E*/π (Pa).
    e_star_over_pi: f64,
    e_star: f64,
    mu_max: f64,
    validity: ValidityBox,
    /// e^y for y = −x of the pressure–viscosity term over the x the validity box admits.
    neg_exp: ExpTable,
    /// e^y for y = ln μ over the 40 units of ln μ below ln μ_max (smaller μ from libm).
    mu_exp: ExpTable,
    /// ln μ_max, above which μ = μ_max without evaluating e^(ln μ).
    ln_mu_max: f64,
    /// ln x of the split form's |F_m|, |SR| and V_e.
    ln: LnTable,
}

/// The load- and speed-independent part of the regression for one tooth-pair contact, to be
/// tabulated over the mesh cycle ([`XuKahraman::contact_terms`]). NaN fields mark a contact
/// outside the split form (no load share, no contact length, R ≤ 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactTerms {
    /// q = sqrt(a E*/(π R)), a = w/|F_m| the contact's load per length per newton of mesh force
    /// (1/m): the Hertz pressure is P_h = sqrt(|F_m|)·q (Pa/N^½).
    pub pressure_factor: f64,
    /// b2·ln(q·1e-9) + b8·ln(R) with R clamped to the validity box (the regression's units:
    /// GPa, m).
    pub ln_geometry: f64,
}

impl ContactTerms {
    /// Outside the split form: the caller evaluates [`XuKahraman::mu`] instead.
    pub const NONE: ContactTerms = ContactTerms {
        pressure_factor: f64::NAN,
        ln_geometry: f64::NAN,
    };

    /// Linear interpolation a + t(b − a) of both terms (t dimensionless).
    #[inline]
    pub fn lerp(a: &ContactTerms, b: &ContactTerms, t: f64) -> ContactTerms {
        ContactTerms {
            pressure_factor: a.pressure_factor + t * (b.pressure_factor - a.pressure_factor),
            ln_geometry: a.ln_geometry + t * (b.ln_geometry - a.ln_geometry),
        }
    }
}

/// The mesh-force part of the regression shared by every pair of one evaluation
/// ([`XuKahraman::force_terms`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForceTerms {
    /// sqrt(|F_m|) (N^½).
    pub sqrt_force: f64,
    /// (b2/2)·ln|F_m| (ln N).
    pub ln_force: f64,
}

/// Two laws are equal when their constants are: the e^x and ln tables are functions of them, so
/// they are not compared.
impl PartialEq for XuKahraman {
    fn eq(&self, other: &Self) -> bool {
        self.ln_constant == other.ln_constant
            && self.roughness_term == other.roughness_term
            && self.log10_viscosity == other.log10_viscosity
            && self.e_star_over_pi == other.e_star_over_pi
            && self.e_star == other.e_star
            && self.mu_max == other.mu_max
            && self.validity == other.validity
    }
}

/// The composite roughness S (m) the regression takes: any finite value from smooth up.
pub const COMPOSITE_ROUGHNESS: Range = Range::below(0.0, f64::INFINITY, "m");

impl XuKahraman {
    /// Builds the law; `Err` names the offending parameter, its value and the allowed range:
    /// the parameter set's declared ranges ([`crate::params::ranges`]) for the oil, the
    /// materials and the bound μ_max.
    pub fn new(spec: &XuKahramanSpec) -> Result<Self, RangeError> {
        ranges::VISCOSITY.check("inlet_viscosity", spec.inlet_viscosity)?;
        ranges::YOUNG_MODULUS.check("young_modulus_pinion", spec.young_modulus_pinion)?;
        ranges::YOUNG_MODULUS.check("young_modulus_gear", spec.young_modulus_gear)?;
        let s = spec.composite_roughness;
        COMPOSITE_ROUGHNESS.check("composite_roughness", s)?;
        ranges::POISSON_RATIO.check("poisson_ratio_pinion", spec.poisson_ratio_pinion)?;
        ranges::POISSON_RATIO.check("poisson_ratio_gear", spec.poisson_ratio_gear)?;
        let mu_max = spec.mu_max;
        ranges::FRICTION_LIMIT.check("mu_max", mu_max)?;
        spec.validity.check()?;
        let b = XU_KAHRAMAN_B;
        let nu0_cp = spec.inlet_viscosity * 1e3;
        let compliance = (1.0 - spec.poisson_ratio_pinion.powi(2)) / spec.young_modulus_pinion
            + (1.0 - spec.poisson_ratio_gear.powi(2)) / spec.young_modulus_gear;
        let e_star = 1.0 / compliance;
        let roughness_term = b[8] * libm::exp(s * 1e6);
        let log10_viscosity = libm::log10(nu0_cp);
        // x = |SR|·P_h·log10(ν0) within the box: between 0 and SR_max·P_max·log10(ν0).
        let x_end =
            spec.validity.slide_to_roll_max * spec.validity.pressure_max * 1e-9 * log10_viscosity;
        Ok(Self {
            ln_constant: b[0] + roughness_term + b[6] * libm::log(nu0_cp),
            roughness_term,
            log10_viscosity,
            e_star_over_pi: e_star / std::f64::consts::PI,
            e_star,
            mu_max,
            validity: spec.validity,
            neg_exp: ExpTable::new(-x_end.max(0.0), -x_end.min(0.0)),
            mu_exp: ExpTable::new(libm::log(mu_max) - 40.0, libm::log(mu_max)),
            ln_mu_max: libm::log(mu_max),
            ln: LnTable::new(),
        })
    }

    /// Reduced modulus E*, 1/E* = (1−ν_p²)/E_p + (1−ν_g²)/E_g (Pa).
    pub fn reduced_modulus(&self) -> f64 {
        self.e_star
    }

    /// Upper bound μ_max (dimensionless).
    pub fn mu_max(&self) -> f64 {
        self.mu_max
    }

    /// Maximum Hertzian pressure P_h = sqrt(w E*/(π R)) (Pa) of a line contact with load per
    /// unit length w (N/m) and effective radius R (m); +∞ for R ≤ 0, 0 for w ≤ 0.
    pub fn hertz_pressure(&self, load_per_length: f64, effective_radius: f64) -> f64 {
        if load_per_length.is_nan() || load_per_length <= 0.0 {
            0.0
        } else if effective_radius > 0.0 {
            (load_per_length * self.e_star_over_pi / effective_radius).sqrt()
        } else {
            f64::INFINITY
        }
    }

    /// Friction coefficient μ (dimensionless, in [0, μ_max]) of one contact. 0 for zero,
    /// negative or NaN load and at the pitch point (SR = 0). P_h is computed from the actual R,
    /// then P_h, |SR|, |V_e| and R are clamped to the [`ValidityBox`] before the regression.
    pub fn mu(&self, c: &ContactKinematics) -> f64 {
        let w = c.load_per_length;
        if w.is_nan() || w <= 0.0 {
            return 0.0;
        }
        let r = c.effective_radius();
        let ph = self.hertz_pressure(w, r);
        self.mu_at(ph, c.slide_to_roll(), c.entrainment_speed(), r)
    }

    /// The regression at given P_h (Pa), SR (dimensionless, sign ignored), V_e (m/s, sign
    /// ignored) and R (m), inputs clamped to the [`ValidityBox`], result clamped to [0, μ_max].
    /// Returns 0 for SR = 0, P_h ≤ 0 or any NaN input.
    pub fn mu_at(&self, ph: f64, slide_to_roll: f64, entrainment_speed: f64, radius: f64) -> f64 {
        match self.ln_mu(ph, slide_to_roll, entrainment_speed, radius) {
            Some(ln_mu) => libm::exp(ln_mu).min(self.mu_max),
            None => 0.0,
        }
    }

    /// The load- and speed-independent terms of a contact with load share per contact length
    /// a = share/ℓ (1/m) and involute radii of curvature ρ_p, ρ_g (m), for tabulation over the
    /// mesh cycle; [`ContactTerms::NONE`] where the split form does not apply (a ≤ 0, R ≤ 0).
    pub fn contact_terms(&self, share_per_length: f64, rho_p: f64, rho_g: f64) -> ContactTerms {
        let r = ContactKinematics::from_rotation(0.0, rho_p, 0.0, rho_g, 0.0).effective_radius();
        if !(share_per_length > 0.0 && share_per_length.is_finite() && r > 0.0) {
            return ContactTerms::NONE;
        }
        let b = XU_KAHRAMAN_B;
        let q = (share_per_length * self.e_star_over_pi / r).sqrt();
        let r_clamped = r.clamp(self.validity.radius_min, self.validity.radius_max);
        ContactTerms {
            pressure_factor: q,
            ln_geometry: b[1] * libm::log(q * 1e-9) + b[7] * libm::log(r_clamped),
        }
    }

    /// The mesh-force terms of one evaluation for |F_m| > 0 (N).
    #[inline]
    pub fn force_terms(&self, force: f64) -> ForceTerms {
        let f = force.abs();
        ForceTerms {
            sqrt_force: f.sqrt(),
            ln_force: 0.5 * XU_KAHRAMAN_B[1] * self.ln.eval(f),
        }
    }

    /// μ (dimensionless, in [0, μ_max]) of a contact from its tabulated terms, the mesh-force
    /// terms and the rolling speeds V_p, V_g (m/s): the regression of [`XuKahraman::mu`] with
    /// ln P_h = ½ln|F_m| + ln q, and ln R from the table. None where an input of the regression
    /// would be clamped by the validity box or the terms are [`ContactTerms::NONE`]: the caller
    /// evaluates [`XuKahraman::mu`] there.
    #[inline]
    pub fn mu_split(
        &self,
        c: ContactTerms,
        f: &ForceTerms,
        rolling_speed_pinion: f64,
        rolling_speed_gear: f64,
    ) -> Option<f64> {
        let v = &self.validity;
        let ph = f.sqrt_force * c.pressure_factor;
        if !(ph > 0.0 && ph >= v.pressure_min && ph <= v.pressure_max) || c.ln_geometry.is_nan() {
            return None;
        }
        let slide = rolling_speed_pinion - rolling_speed_gear;
        if slide == 0.0 {
            return Some(0.0);
        }
        let ve = 0.5 * (rolling_speed_pinion + rolling_speed_gear);
        let sr = (slide / ve).abs();
        let ve = ve.abs();
        if !(sr <= v.slide_to_roll_max
            && ve >= v.entrainment_speed_min
            && ve <= v.entrainment_speed_max)
        {
            return None;
        }
        let b = XU_KAHRAMAN_B;
        let x = sr * (ph * 1e-9) * self.log10_viscosity;
        let ln_mu = (self.ln_constant + c.ln_geometry + f.ln_force)
            + (b[2] * self.ln.eval(sr) + b[5] * self.ln.eval(ve))
            + (b[3] * x + b[4] * self.neg_exp.eval(-x));
        // Beyond ln μ_max (with a margin far above the table's error) μ is at the bound.
        if ln_mu > self.ln_mu_max + 1e-12 {
            return Some(self.mu_max);
        }
        Some(self.mu_exp.eval(ln_mu).min(self.mu_max))
    }

    /// The composite roughness S* (m) at and above which the regression reaches the bound μ_max
    /// at these conditions (inputs clamped as in [`XuKahraman::mu_at`]; the law's own S is not
    /// used): ln μ = A + b9·exp(S/µm) gives S* = ln((ln μ_max − A)/b9) µm, 0 when the bound is
    /// reached already at S = 0, None where μ = 0 (pitch point, no load).
    pub fn saturating_roughness(
        &self,
        ph: f64,
        slide_to_roll: f64,
        entrainment_speed: f64,
        radius: f64,
    ) -> Option<f64> {
        let a = self.ln_mu(ph, slide_to_roll, entrainment_speed, radius)? - self.roughness_term;
        let e = (libm::log(self.mu_max) - a) / XU_KAHRAMAN_B[8];
        Some(if e > 1.0 { libm::log(e) * 1e-6 } else { 0.0 })
    }

    /// ln μ of the regression before the bound, inputs clamped to the [`ValidityBox`]; None for
    /// SR = 0, P_h ≤ 0 or any NaN input.
    fn ln_mu(
        &self,
        ph: f64,
        slide_to_roll: f64,
        entrainment_speed: f64,
        radius: f64,
    ) -> Option<f64> {
        let sr = slide_to_roll.abs();
        if !(sr > 0.0 && ph > 0.0) || entrainment_speed.is_nan() || radius.is_nan() {
            return None;
        }
        let v = &self.validity;
        let b = XU_KAHRAMAN_B;
        let sr = sr.min(v.slide_to_roll_max);
        let ph_gpa = ph.clamp(v.pressure_min, v.pressure_max) * 1e-9;
        let ve = entrainment_speed
            .abs()
            .clamp(v.entrainment_speed_min, v.entrainment_speed_max);
        let r = radius.clamp(v.radius_min, v.radius_max);
        let x = sr * ph_gpa * self.log10_viscosity;
        Some(
            self.ln_constant
                + b[3] * x
                + b[4] * libm::exp(-x)
                + b[1] * libm::log(ph_gpa)
                + b[2] * libm::log(sr)
                + b[5] * libm::log(ve)
                + b[7] * libm::log(r),
        )
    }
}

#[cfg(test)]
mod tests;

//! Directional derivatives of the friction law (for the FMUs' exact Jacobians): μ and its
//! derivative along a direction of its inputs, by the chain rule through the regression, on the
//! branch the value takes (a clamped input or a μ at the bound μ_max contributes nothing).

use super::{ContactKinematics, ContactTerms, XuKahraman, XU_KAHRAMAN_B};

/// ∂ clamp(v, lo, hi)/∂v: 1 inside the closed interval, 0 where the clamp acts.
fn clamp_slope(v: f64, lo: f64, hi: f64) -> f64 {
    if v < lo || v > hi {
        0.0
    } else {
        1.0
    }
}

/// ∂|v|/∂v = sign v (1 at 0).
fn abs_slope(v: f64) -> f64 {
    if v < 0.0 {
        -1.0
    } else {
        1.0
    }
}

impl XuKahraman {
    /// [`XuKahraman::mu_split`] with the mesh force F_m (N, signed) instead of its terms, and
    /// the derivative dμ along the direction given by the derivatives `dc` of the tabulated
    /// terms, `d_force` of F_m (N) and `d_rolling_speed_pinion`, `d_rolling_speed_gear` of V_p,
    /// V_g (m/s): (μ, dμ), dimensionless per unit of the direction. None where `mu_split` is
    /// None.
    #[allow(clippy::too_many_arguments)]
    pub fn mu_split_tangent(
        &self,
        c: ContactTerms,
        dc: ContactTerms,
        force: f64,
        d_force: f64,
        rolling_speed_pinion: f64,
        d_rolling_speed_pinion: f64,
        rolling_speed_gear: f64,
        d_rolling_speed_gear: f64,
    ) -> Option<(f64, f64)> {
        let terms = self.force_terms(force);
        let mu = self.mu_split(c, &terms, rolling_speed_pinion, rolling_speed_gear)?;
        if !(mu > 0.0 && mu < self.mu_max) {
            return Some((mu, 0.0));
        }
        let b = XU_KAHRAMAN_B;
        let f = force.abs();
        let df = abs_slope(force) * d_force;
        // P_h = sqrt|F| q.
        let ph = terms.sqrt_force * c.pressure_factor;
        let dph =
            0.5 * df / terms.sqrt_force * c.pressure_factor + terms.sqrt_force * dc.pressure_factor;
        let (vp, vg) = (rolling_speed_pinion, rolling_speed_gear);
        let (dvp, dvg) = (d_rolling_speed_pinion, d_rolling_speed_gear);
        let (slide, d_slide) = (vp - vg, dvp - dvg);
        let (ve, d_ve) = (0.5 * (vp + vg), 0.5 * (dvp + dvg));
        let ratio = slide / ve;
        let d_ratio = (d_slide * ve - slide * d_ve) / (ve * ve);
        let (sr, d_sr) = (ratio.abs(), abs_slope(ratio) * d_ratio);
        let (ve_abs, d_ve_abs) = (ve.abs(), abs_slope(ve) * d_ve);
        let k = 1e-9 * self.log10_viscosity;
        let x = sr * ph * k;
        let dx = (d_sr * ph + sr * dph) * k;
        let d_ln_mu = dc.ln_geometry
            + 0.5 * b[1] * df / f
            + b[2] * d_sr / sr
            + b[5] * d_ve_abs / ve_abs
            + (b[3] - b[4] * libm::exp(-x)) * dx;
        Some((mu, mu * d_ln_mu))
    }

    /// [`XuKahraman::mu`] and its derivative dμ along `d`, the derivatives of the contact's
    /// kinematics and load (each field of `d` the derivative of the same field of `c`): (μ,
    /// dμ), dimensionless per unit of the direction.
    pub fn mu_tangent(&self, c: &ContactKinematics, d: &ContactKinematics) -> (f64, f64) {
        let mu = self.mu(c);
        if !(mu > 0.0 && mu < self.mu_max) {
            return (mu, 0.0);
        }
        let b = XU_KAHRAMAN_B;
        let v = &self.validity;
        let (w, dw) = (c.load_per_length, d.load_per_length);
        let (a, da) = (c.curvature_radius_pinion, d.curvature_radius_pinion);
        let (g, dg) = (c.curvature_radius_gear, d.curvature_radius_gear);
        // R = 1/(1/a + 1/g) > 0 here (μ > 0 needs a finite P_h... or a clamped one).
        let r = c.effective_radius();
        let dr = if a > 0.0 && g > 0.0 {
            r * r * (da / (a * a) + dg / (g * g))
        } else {
            0.0
        };
        let ph = self.hertz_pressure(w, r);
        let dph = if ph.is_finite() && ph > 0.0 {
            0.5 * ph * (dw / w - dr / r)
        } else {
            0.0
        };
        let (vp, vg) = (c.rolling_speed_pinion, c.rolling_speed_gear);
        let (dvp, dvg) = (d.rolling_speed_pinion, d.rolling_speed_gear);
        let (slide, d_slide) = (vp - vg, dvp - dvg);
        let (ve, d_ve) = (0.5 * (vp + vg), 0.5 * (dvp + dvg));
        let ratio = slide / ve;
        let d_ratio = (d_slide * ve - slide * d_ve) / (ve * ve);
        let sr_raw = ratio.abs();
        let sr = sr_raw.min(v.slide_to_roll_max);
        let d_sr = abs_slope(ratio) * d_ratio * clamp_slope(sr_raw, 0.0, v.slide_to_roll_max);
        let ph_gpa = ph.clamp(v.pressure_min, v.pressure_max) * 1e-9;
        let d_ph_gpa = dph * clamp_slope(ph, v.pressure_min, v.pressure_max) * 1e-9;
        let ve_raw = ve.abs();
        let ve_c = ve_raw.clamp(v.entrainment_speed_min, v.entrainment_speed_max);
        let d_ve_c = abs_slope(ve)
            * d_ve
            * clamp_slope(ve_raw, v.entrainment_speed_min, v.entrainment_speed_max);
        let r_c = r.clamp(v.radius_min, v.radius_max);
        let d_r_c = dr * clamp_slope(r, v.radius_min, v.radius_max);
        let x = sr * ph_gpa * self.log10_viscosity;
        let dx = (d_sr * ph_gpa + sr * d_ph_gpa) * self.log10_viscosity;
        let d_ln_mu = (b[3] - b[4] * libm::exp(-x)) * dx
            + b[1] * d_ph_gpa / ph_gpa
            + b[2] * d_sr / sr
            + b[5] * d_ve_c / ve_c
            + b[7] * d_r_c / r_c;
        (mu, mu * d_ln_mu)
    }
}

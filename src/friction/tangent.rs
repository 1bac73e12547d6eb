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

#[cfg(test)]
mod tests {
    use super::super::XuKahramanSpec;
    use super::*;

    fn law() -> XuKahraman {
        XuKahraman::new(&XuKahramanSpec::steel(10e-3, 0.3e-6)).unwrap()
    }

    /// A contact's kinematics moved along the direction `d` by `h`.
    fn moved(c: &ContactKinematics, d: &ContactKinematics, h: f64) -> ContactKinematics {
        ContactKinematics {
            rolling_speed_pinion: c.rolling_speed_pinion + h * d.rolling_speed_pinion,
            rolling_speed_gear: c.rolling_speed_gear + h * d.rolling_speed_gear,
            curvature_radius_pinion: c.curvature_radius_pinion + h * d.curvature_radius_pinion,
            curvature_radius_gear: c.curvature_radius_gear + h * d.curvature_radius_gear,
            load_per_length: c.load_per_length + h * d.load_per_length,
        }
    }

    /// dμ of the full law against central differences along a direction that moves every
    /// input: inside the validity box, with the slide-to-roll ratio, the effective radius and
    /// the entrainment speed clamped by the box (the clamped input's derivative 0), at a light
    /// load, and near the pitch point.
    #[test]
    fn the_full_law_derivative_matches_central_differences() {
        let k = law();
        let d = ContactKinematics {
            rolling_speed_pinion: 0.7,
            rolling_speed_gear: -0.4,
            curvature_radius_pinion: 1e-4,
            curvature_radius_gear: -2e-4,
            load_per_length: 3e3,
        };
        for c in [
            ContactKinematics::from_rotation(250.0, 0.025, 160.0, 0.02625, 2e5),
            ContactKinematics::from_rotation(-40.0, 0.025, 160.0, 0.05, 2e5),
            ContactKinematics::from_rotation(250.0, 0.0012, 160.0, 0.002, 2e5),
            ContactKinematics::from_rotation(10.0, 0.025, 6.0, 0.02625, 2e5),
            ContactKinematics::from_rotation(250.0, 0.025, 160.0, 0.02625, 1e2),
            ContactKinematics::from_rotation(250.0, 0.0203, 160.0, 0.03112, 2e5),
        ] {
            let (mu, dmu) = k.mu_tangent(&c, &d);
            assert!(mu > 0.0 && mu < k.mu_max() && dmu != 0.0, "{c:?}");
            assert_eq!(mu, k.mu(&c));
            let h = 1e-7;
            let fd = (k.mu(&moved(&c, &d, h)) - k.mu(&moved(&c, &d, -h))) / (2.0 * h);
            assert!(
                (dmu - fd).abs() <= 1e-6 * dmu.abs().max(fd.abs()) + 1e-12,
                "{c:?}: {dmu:e} vs {fd:e}"
            );
        }
    }

    /// dμ of the split form (tabulated terms, mesh force) against central differences, and its
    /// value equals `mu_split`'s.
    #[test]
    fn the_split_form_derivative_matches_central_differences() {
        let k = law();
        let (rho_p, rho_g, a) = (0.025, 0.02625, 1.0 / 0.02);
        let c = k.contact_terms(a, rho_p, rho_g);
        let dc = ContactTerms {
            pressure_factor: 0.01 * c.pressure_factor,
            ln_geometry: 0.3,
        };
        let at = |h: f64, f: f64, vp: f64, vg: f64| {
            let terms = ContactTerms {
                pressure_factor: c.pressure_factor + h * dc.pressure_factor,
                ln_geometry: c.ln_geometry + h * dc.ln_geometry,
            };
            k.mu_split(
                terms,
                &k.force_terms(f + h * 40.0),
                vp + h * 0.3,
                vg - h * 0.2,
            )
            .unwrap()
        };
        for (f, vp, vg) in [(4e3, 6.25, 4.2), (-4e3, 6.25, 4.2), (4e3, 4.0, 4.1)] {
            let (mu, dmu) = k
                .mu_split_tangent(c, dc, f, 40.0, vp, 0.3, vg, -0.2)
                .unwrap();
            assert_eq!(mu, at(0.0, f, vp, vg));
            let h = 1e-6;
            let fd = (at(h, f, vp, vg) - at(-h, f, vp, vg)) / (2.0 * h);
            assert!(
                (dmu - fd).abs() <= 1e-6 * dmu.abs().max(fd.abs()),
                "{f} {vp} {vg}: {dmu:e} vs {fd:e}"
            );
        }
    }
}

//! One gear's transverse section (a thin spur disk) at axial position z (docs/model.md §2).

use super::involute::inv;
use super::spec::GearSpec;
use super::{DirectionCosines, GeometryError};
use std::f64::consts::PI;

/// Where the profile shift x(z) = x₀ + z·tan δ / m_n of a slice off mid face comes from, for
/// the messages: "" at mid face.
fn along_face(name: &str, spec: &GearSpec, z: f64) -> String {
    if z == 0.0 || spec.cone_angle == 0.0 {
        return String::new();
    }
    format!(
        "; off mid face x = {name}.profile_shift + z tan({name}.cone_angle) / m_n with \
         {name}.profile_shift = {}, {name}.cone_angle = {} rad over the face width {} mm",
        spec.profile_shift,
        spec.cone_angle,
        spec.face_width * 1e3
    )
}

/// Transverse geometry of one gear at one face-width slice.
///
/// Conventions: the transverse pressure angle is tan α_t = a_r / a_t from the direction
/// cosines of docs/model.md §2, i.e. tan α_t = (tan α_n cos δ + sin β sin δ) / cos β. It reduces to
/// tan α_n·cos δ (docs/model.md §2, straight beveloid) and to the usual helical tan α_n / cos β; the
/// signs of β and δ select the flank. The base cylinder is the same in every slice of a
/// beveloid; only the profile shift, hence tooth thickness, tip and root radii, vary with z.
/// Radial heights use m_n, the transverse tooth thickness at the pitch circle is
/// s_t = π m_n /(2 cos β) + 2 x m_n tan α_t (ISO 21771 for δ = 0). Lengths in m, angles in rad.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GearSlice {
    /// Axial position z of the slice centre from mid face (m).
    pub z: f64,
    /// Number of teeth N as a real (–).
    pub teeth: f64,
    /// Local profile shift x(z) = x_0 + z tan δ / m_n (–).
    pub profile_shift: f64,
    /// Transverse pressure angle α_t at the pitch circle (rad).
    pub transverse_pressure_angle: f64,
    /// Base helix angle β_b, tan β_b = tan β cos α_t (rad, signed like β).
    pub base_helix_angle: f64,
    /// Stagger slope dρ/dz of the drive flank at a fixed gear rotation (–): how far along the
    /// transverse line of action the flank lies per unit axial position. From the flank normal
    /// of docs/model.md §2, dρ/dz = −cos α_t · a_a / a_t = cos α_t (tan α_n sin δ − sin β cos δ)/cos β:
    /// the cone term is z tan δ sin α_t for β = 0 (thicker teeth where x is larger), the helix
    /// term is −tan β_b for δ = 0 (with docs/model.md's signs, β > 0 makes the flank lag at +z).
    pub stagger_slope: f64,
    /// Pitch radius r = m_n N / (2 cos β) (m).
    pub pitch_radius: f64,
    /// Base radius r_b = r cos α_t (m).
    pub base_radius: f64,
    /// Tip radius r_a = r + (h_a* + x) m_n (m); no tip shortening.
    pub tip_radius: f64,
    /// Root radius r_f = r + (x − h_a* − c*) m_n (m).
    pub root_radius: f64,
    /// Half tooth angle at the base circle α_2 = s_t/(2r) + inv α_t (rad); docs/model.md §3's
    /// π/(2N) + inv α_0 for x = 0.
    pub base_half_angle: f64,
    /// Radius of curvature (roll distance from the base tangent point) where the rack-generated
    /// involute begins, ρ_F = r sin α_t − (h_a* − x) m_n / sin α_t (m, ≥ 0 without undercut).
    pub form_roll: f64,
    /// Transverse tooth thickness at the tip circle s_a (m).
    pub tip_thickness: f64,
}

impl GearSlice {
    /// Section of gear `spec` at axial position `z` (m). `name` prefixes parameters in errors.
    /// Rejects undercut, a pointed tip and a root circle at or below the bore.
    pub fn new(spec: &GearSpec, name: &str, z: f64) -> Result<Self, GeometryError> {
        let field = |f: &str| format!("{name}.{f}");
        let m = spec.normal_module;
        let n = spec.teeth as f64;
        let (ha, c) = (spec.addendum_coefficient, spec.tip_clearance_coefficient);
        let x = spec.profile_shift + z * libm::tan(spec.cone_angle) / m;
        let dc = DirectionCosines::new(
            spec.normal_pressure_angle,
            spec.helix_angle,
            spec.cone_angle,
        );
        let alpha_t = libm::atan(dc.radial / dc.tangential);
        if alpha_t.is_nan() || alpha_t <= 1e-3 {
            return Err(GeometryError::combination(
                &field("cone_angle"),
                spec.cone_angle,
                &[&field("helix_angle"), &field("normal_pressure_angle")],
                format!(
                    "{name}.cone_angle = {} rad with {name}.helix_angle = {} rad gives a \
                     transverse pressure angle α_t = {alpha_t} rad; allowed α_t > 0 (reduce \
                     |δ·β|)",
                    spec.cone_angle, spec.helix_angle
                ),
            ));
        }
        let cos_b = libm::cos(spec.helix_angle);
        let r = m * n / (2.0 * cos_b);
        let rb = r * libm::cos(alpha_t);
        let beta_b = libm::atan(libm::tan(spec.helix_angle) * libm::cos(alpha_t));
        let half = |x: f64| (PI * m / (2.0 * cos_b) + 2.0 * x * m * libm::tan(alpha_t)) / (2.0 * r);
        let alpha2 = half(x) + inv(alpha_t);
        let ra = r + (ha + x) * m;
        let rf = r + (x - ha - c) * m;
        let form_roll = r * libm::sin(alpha_t) - (ha - x) * m / libm::sin(alpha_t);
        let zmm = z * 1e3;
        if form_roll < -1e-12 * r {
            let x_min = ha - n * libm::sin(alpha_t).powi(2) / (2.0 * cos_b);
            return Err(GeometryError::combination(
                &field("profile_shift"),
                x,
                &[
                    &field("teeth"),
                    &field("cone_angle"),
                    &field("addendum_coefficient"),
                ],
                format!(
                    "{name}.profile_shift: x = {x:.4} at z = {zmm:.3} mm undercuts {name}.teeth = \
                     {}; allowed x ≥ x_min = {x_min:.4} (x_min = h_a* − N sin²α_t /(2 cos β)){}",
                    spec.teeth,
                    along_face(name, spec, z)
                ),
            ));
        }
        let tip_thickness = thickness(ra, rb, alpha2);
        if tip_thickness.is_nan() || tip_thickness <= 0.0 {
            // Largest shift with a positive tip thickness, by bisection on x.
            let s_at = |x: f64| thickness(r + (ha + x) * m, rb, half(x) + inv(alpha_t));
            let (mut lo, mut hi) = (x - 5.0, x);
            for _ in 0..80 {
                let mid = 0.5 * (lo + hi);
                if s_at(mid) > 0.0 {
                    lo = mid
                } else {
                    hi = mid
                }
            }
            return Err(GeometryError::combination(
                &field("profile_shift"),
                x,
                &[
                    &field("addendum_coefficient"),
                    &field("normal_pressure_angle"),
                    &field("teeth"),
                ],
                format!(
                    "{name}.profile_shift: x = {x:.4} at z = {zmm:.3} mm gives a pointed tip (tip \
                     thickness s_a = {:.4} mm ≤ 0); allowed x < x_max = {lo:.4} for \
                     {name}.addendum_coefficient = {ha}, {name}.normal_pressure_angle = {} rad{}",
                    tip_thickness * 1e3,
                    spec.normal_pressure_angle,
                    along_face(name, spec, z)
                ),
            ));
        }
        if rf.is_nan() || rf <= spec.bore_radius {
            return Err(GeometryError::combination(
                &field("bore_radius"),
                spec.bore_radius,
                &[
                    &field("teeth"),
                    &field("normal_module"),
                    &field("profile_shift"),
                ],
                format!(
                    "{name}.bore_radius = {} m must lie inside the root radius r_f = {rf} m at \
                     z = {zmm:.3} mm of {name}.teeth = {}, {name}.normal_module = {} m and \
                     {name}.profile_shift = {}",
                    spec.bore_radius, spec.teeth, spec.normal_module, spec.profile_shift
                ),
            ));
        }
        Ok(Self {
            z,
            teeth: n,
            profile_shift: x,
            transverse_pressure_angle: alpha_t,
            base_helix_angle: beta_b,
            stagger_slope: -libm::cos(alpha_t) * dc.axial / dc.tangential,
            pitch_radius: r,
            base_radius: rb,
            tip_radius: ra,
            root_radius: rf,
            base_half_angle: alpha2,
            form_roll: form_roll.max(0.0),
            tip_thickness,
        })
    }

    /// Transverse base pitch p_bt = 2π r_b / N (m).
    pub fn base_pitch(&self) -> f64 {
        2.0 * PI * self.base_radius / self.teeth
    }

    /// Roll distance (radius of curvature) at the tip circle, √(r_a² − r_b²) (m).
    pub fn tip_roll(&self) -> f64 {
        (self.tip_radius.powi(2) - self.base_radius.powi(2)).sqrt()
    }

    /// Transverse tooth thickness at radius `radius` ≥ r_b (m).
    pub fn thickness_at(&self, radius: f64) -> f64 {
        thickness(radius, self.base_radius, self.base_half_angle)
    }
}

/// Tooth thickness 2 r (α_2 − inv α_r) at radius r with cos α_r = r_b / r.
fn thickness(r: f64, rb: f64, alpha2: f64) -> f64 {
    2.0 * r * (alpha2 - inv(libm::acos((rb / r).min(1.0))))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spur_section_matches_textbook_values() {
        let g = GearSpec::new(32, 3e-3, 20e-3);
        let s = GearSlice::new(&g, "pinion", 0.0).unwrap();
        let a = 20f64.to_radians();
        assert!((s.pitch_radius - 0.048).abs() < 1e-15);
        assert!((s.base_radius - 0.048 * libm::cos(a)).abs() < 1e-15);
        assert!((s.tip_radius - 0.051).abs() < 1e-15);
        assert!((s.root_radius - 0.04425).abs() < 1e-15);
        // Thickness at the pitch circle is half the pitch, π m / 2.
        assert!((s.thickness_at(0.048) - PI * 3e-3 / 2.0).abs() < 1e-12);
        assert!((s.base_pitch() - PI * 3e-3 * libm::cos(a)).abs() < 1e-15);
    }

    #[test]
    fn helical_and_beveloid_sections() {
        let mut g = GearSpec::new(32, 3e-3, 20e-3);
        g.helix_angle = 15f64.to_radians();
        let s = GearSlice::new(&g, "pinion", 0.0).unwrap();
        let (an, b) = (20f64.to_radians(), 15f64.to_radians());
        assert!(
            (libm::tan(s.transverse_pressure_angle) - libm::tan(an) / libm::cos(b)).abs() < 1e-14
        );
        // sin β_b = sin β cos α_n (ISO 21771).
        assert!((libm::sin(s.base_helix_angle) - libm::sin(b) * libm::cos(an)).abs() < 1e-14);
        // Helix stagger along the line of action: −tan β_b per unit z.
        assert!((s.stagger_slope + libm::tan(s.base_helix_angle)).abs() < 1e-14);
        // Normal thickness at the pitch circle is π m_n / 2.
        assert!((s.thickness_at(s.pitch_radius) * libm::cos(b) - PI * 3e-3 / 2.0).abs() < 1e-12);

        let mut g = GearSpec::new(32, 3e-3, 20e-3);
        g.cone_angle = 5f64.to_radians();
        let s = GearSlice::new(&g, "pinion", 0.01).unwrap();
        assert!((s.profile_shift - 0.01 * libm::tan(5f64.to_radians()) / 3e-3).abs() < 1e-15);
        assert!(
            (libm::tan(s.transverse_pressure_angle) - libm::tan(an) * libm::cos(5f64.to_radians()))
                .abs()
                < 1e-15
        );
        // Cone stagger: the drive flank advances by half the thickness growth, measured on the
        // base circle: r_b Δα_2 per unit z.
        let slope = s.base_radius
            * (s.base_half_angle - GearSlice::new(&g, "p", 0.0).unwrap().base_half_angle)
            / 0.01;
        assert!(
            (s.stagger_slope - slope).abs() < 1e-12,
            "{} {slope}",
            s.stagger_slope
        );
        // Same base circle across the face, tip radius grows with the shift.
        let s0 = GearSlice::new(&g, "pinion", 0.0).unwrap();
        assert_eq!(s.base_radius, s0.base_radius);
        assert!((s.tip_radius - s0.tip_radius - 0.01 * libm::tan(5f64.to_radians())).abs() < 1e-15);
    }

    #[test]
    fn undercut_and_pointed_tip_are_rejected() {
        let g = GearSpec::new(12, 3e-3, 20e-3);
        let e = GearSlice::new(&g, "pinion", 0.0).unwrap_err().to_string();
        // x_min = 1 − 12 sin²20°/2 = 0.29813.
        assert!(
            e.contains("pinion.profile_shift") && e.contains("0.2981"),
            "{e}"
        );
        let mut g = GearSpec::new(12, 3e-3, 20e-3);
        g.profile_shift = 1.5;
        let e = GearSlice::new(&g, "gear", 0.0).unwrap_err().to_string();
        assert!(
            e.contains("gear.profile_shift") && e.contains("pointed tip"),
            "{e}"
        );
    }
}

//! Mesh of the two spur disks of one slice, and the whole sliced pair.

use super::involute::inv_inverse;
use super::slice::GearSlice;
use super::spec::PairSpec;
use super::{DirectionCosines, GeometryError};

/// Largest relative mismatch of the two gears' transverse base pitches that the spur-disk
/// slice model accepts (–). Cone-angle differences of crossed beveloids stay well below it.
pub const BASE_PITCH_TOLERANCE: f64 = 0.01;

/// Mesh of one slice: two spur disks on the line of action T1–T2.
///
/// Roll distances ρ are measured along the transverse line of action from the pinion's base
/// tangent point T1 (m); the contact position s = ρ − ρ_C is measured from the pitch point C,
/// negative in approach (gear tip on pinion root), positive in recess.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlicePair {
    /// Axial position z of the slice centre from mid face (m).
    pub z: f64,
    /// Axial slice width Δz (m).
    pub width: f64,
    /// The pinion's section.
    pub pinion: GearSlice,
    /// The gear's section.
    pub gear: GearSlice,
    /// Working centre distance a_w of this slice (m).
    pub center_distance: f64,
    /// Working transverse pressure angle α_w, cos α_w = (r_b,p + r_b,g)/a_w (rad).
    pub working_pressure_angle: f64,
    /// Length of the line of action between the base tangent points, T1T2 = a_w sin α_w (m).
    pub line_of_action: f64,
    /// Roll distance of the pitch point from T1, ρ_C = r_b,p tan α_w (m).
    pub pitch_roll: f64,
    /// Roll distance from T1 where contact starts (gear tip circle), ρ_A (m).
    pub start_roll: f64,
    /// Roll distance from T1 where contact ends (pinion tip circle), ρ_E (m).
    pub end_roll: f64,
    /// Helix/cone stagger o(z) = z · dρ/dz (m, [`GearSlice::stagger_slope`] of the pinion): at a
    /// given pinion rotation the contact of this slice lies o(z) further along the line of
    /// action than at mid face. As a mesh-phase shift it is o/p_b cycles, as a pinion angle
    /// o/r_b,p rad (Δφ = Δz tan β_b / r_b for a cylindrical helical gear, up to the sign).
    pub stagger: f64,
}

impl SlicePair {
    /// Transverse contact ratio ε_α of this slice, (ρ_E − ρ_A)/p_bt,p (–).
    pub fn contact_ratio(&self) -> f64 {
        (self.end_roll - self.start_roll) / self.pinion.base_pitch()
    }

    /// Path of contact (s_A, s_E) from the pitch point (m): s_A = ρ_A − ρ_C < 0 where the gear
    /// tip starts the contact, s_E = ρ_E − ρ_C > 0 where the pinion tip ends it.
    pub fn path_of_contact(&self) -> (f64, f64) {
        (
            self.start_roll - self.pitch_roll,
            self.end_roll - self.pitch_roll,
        )
    }

    /// Radii of curvature (ρ_p, ρ_g) of the two flanks at contact position `s` (m from the
    /// pitch point): the distances from the contact to the base tangent points T1 and T2.
    pub fn radii_of_curvature(&self, s: f64) -> (f64, f64) {
        let rho_p = self.pitch_roll + s;
        (rho_p, self.line_of_action - rho_p)
    }
}

/// The sliced pair: geometry of every slice and the pair-level mesh quantities.
#[derive(Debug, Clone, PartialEq)]
pub struct PairGeometry {
    /// The specification it was built from.
    pub spec: PairSpec,
    /// Slices from z = −b/2 to +b/2, each of width b / slices.
    pub slices: Vec<SlicePair>,
    /// Common face width b = min(b_p, b_g) (m).
    pub face_width: f64,
    /// Transverse base pitch p_b = 2π r_b,p / N_p (m): the roll advance per mesh cycle.
    pub base_pitch: f64,
    /// Inclination β_c of the contact lines in the plane of action (rad),
    /// tan β_c = dρ/dz of the pinion's drive flank (= ∓β_b for a cylindrical helical pair).
    pub contact_line_angle: f64,
    /// Ratio c = a_t,p / cos α_t,p between a normal and a transverse line-of-action
    /// displacement (cos β_b for a helical gear, 1 for spur): k_normal = k_transverse / c².
    pub normal_factor: f64,
    /// Smallest transverse contact ratio over the slices, min ε_α(z) (–).
    pub transverse_contact_ratio: f64,
    /// Overlap ratio ε_β = b |tan β_c| / p_b (–); b sin β /(π m_n) for a helical pair.
    pub overlap_ratio: f64,
    /// Mid-face roll ρ_0 = min_z (ρ_A(z) − o(z)) at which a tooth pair first touches (m).
    pub roll_start: f64,
    /// Mid-face roll ρ_1 = max_z (ρ_E(z) − o(z)) at which it last touches (m).
    pub roll_end: f64,
}

impl PairGeometry {
    /// Slice the pair and check that it can mesh.
    ///
    /// Centre distance model: with `center_distance = None` each slice works at the
    /// backlash-free centre distance of its own shifts,
    /// (N_p + N_g) inv α_w = N_p α_2,p + N_g α_2,g − π (ISO 21771's
    /// inv α_w = inv α_t + 2 tan α_n (x_p + x_g)/(N_p + N_g) for helical gears). For a
    /// parallel-axis beveloid pair (δ_g = −δ_p) x_p + x_g is the same in every slice, so this is
    /// one common centre distance; for crossed axes it lets every slice be a backlash-free spur
    /// pair. With `Some(a)` all slices work at a (rejected if a is below any slice's
    /// backlash-free distance). The contact follows the pinion's drive flank; the gear's
    /// flank is assumed conjugate to it in every slice (no gap or preload between slices).
    pub fn new(spec: &PairSpec) -> Result<Self, GeometryError> {
        spec.validate()?;
        let b = spec.pinion.face_width.min(spec.gear.face_width);
        let n = spec.slices;
        let dz = b / n as f64;
        let mid_p = GearSlice::new(&spec.pinion, "pinion", 0.0)?;
        let mid_g = GearSlice::new(&spec.gear, "gear", 0.0)?;
        let pb = mid_p.base_pitch();
        let mismatch = (mid_g.base_pitch() - pb).abs() / pb;
        if mismatch > BASE_PITCH_TOLERANCE {
            return Err(GeometryError::combination(
                "gear.helix_angle",
                spec.gear.helix_angle,
                &["pinion.helix_angle", "gear.cone_angle", "pinion.cone_angle"],
                format!(
                    "gear.helix_angle = {} rad / gear.cone_angle = {} rad with \
                     pinion.helix_angle = {} rad / pinion.cone_angle = {} rad: the gear's \
                     transverse base pitch {:.6} mm differs from the pinion's {:.6} mm by \
                     {:.2}%; the spur-disk slice model allows at most {}% (use matching helix \
                     angles of opposite hand)",
                    spec.gear.helix_angle,
                    spec.gear.cone_angle,
                    spec.pinion.helix_angle,
                    spec.pinion.cone_angle,
                    mid_g.base_pitch() * 1e3,
                    pb * 1e3,
                    mismatch * 100.0,
                    BASE_PITCH_TOLERANCE * 100.0
                ),
            ));
        }
        let mut slices = Vec::with_capacity(n);
        for k in 0..n {
            let z = -0.5 * b + (k as f64 + 0.5) * dz;
            let p = GearSlice::new(&spec.pinion, "pinion", z)?;
            let g = GearSlice::new(&spec.gear, "gear", z)?;
            slices.push(slice_pair(spec, z, dz, p, g, &mid_p)?);
        }
        // A slice's contact line spans ρ ± |dρ/dz|Δz/2 across its width, and the stiffness table
        // spreads each slice over a window of twice that span (see `coverage` in the stiffness
        // table), so its first touch and last release lie |dρ/dz|Δz beyond its centre's.
        let half_span = |s: &SlicePair| (s.pinion.stagger_slope * s.width).abs();
        let roll_start = slices
            .iter()
            .map(|s| s.start_roll - s.stagger - half_span(s))
            .fold(f64::INFINITY, f64::min);
        let roll_end = slices
            .iter()
            .map(|s| s.end_roll - s.stagger + half_span(s))
            .fold(f64::NEG_INFINITY, f64::max);
        let transverse = slices
            .iter()
            .map(SlicePair::contact_ratio)
            .fold(f64::INFINITY, f64::min);
        let geo = Self {
            spec: spec.clone(),
            slices,
            face_width: b,
            base_pitch: pb,
            contact_line_angle: libm::atan(mid_p.stagger_slope),
            normal_factor: DirectionCosines::new(
                spec.pinion.normal_pressure_angle,
                spec.pinion.helix_angle,
                spec.pinion.cone_angle,
            )
            .tangential
                / libm::cos(mid_p.transverse_pressure_angle),
            transverse_contact_ratio: transverse,
            overlap_ratio: b * mid_p.stagger_slope.abs() / pb,
            roll_start,
            roll_end,
        };
        let eps = geo.total_contact_ratio();
        if eps.is_nan() || eps < 1.0 {
            return Err(GeometryError::combination(
                "mesh.addendum_coefficient",
                spec.pinion.addendum_coefficient,
                &[
                    "pinion.teeth",
                    "gear.teeth",
                    "mesh.face_width",
                    "pinion.helix_angle",
                ],
                format!(
                    "contact ratio ε_γ = {eps:.4} (transverse ε_α = {transverse:.4}, overlap \
                     ε_β = {:.4}) is below the allowed range ε_γ ≥ 1: raise the \
                     addendum_coefficient (pinion {}, gear {}), the teeth or face_width·tan β",
                    geo.overlap_ratio,
                    spec.pinion.addendum_coefficient,
                    spec.gear.addendum_coefficient
                ),
            ));
        }
        Ok(geo)
    }

    /// Total contact ratio ε_γ = (ρ_1 − ρ_0)/p_b: mesh cycles during which one tooth pair is in
    /// contact somewhere on the face (–), including the half-slice reach of the end slices'
    /// coverage windows: for a cylindrical pair with n slices it is ε_α + ε_β (1 + 1/n).
    pub fn total_contact_ratio(&self) -> f64 {
        (self.roll_end - self.roll_start) / self.base_pitch
    }
}

/// Mesh of the slice at `z` between sections `p` and `g`; `mid_p` is the pinion's mid-face
/// section (reference of the stagger).
fn slice_pair(
    spec: &PairSpec,
    z: f64,
    width: f64,
    p: GearSlice,
    g: GearSlice,
    mid_p: &GearSlice,
) -> Result<SlicePair, GeometryError> {
    let zmm = z * 1e3;
    let (np, ng) = (p.teeth, g.teeth);
    let v = (np * p.base_half_angle + ng * g.base_half_angle - std::f64::consts::PI) / (np + ng);
    let rbs = p.base_radius + g.base_radius;
    let alpha_free = inv_inverse(v);
    if alpha_free.is_nan() || alpha_free <= 0.0 {
        return Err(GeometryError::combination(
            "pinion.profile_shift",
            p.profile_shift,
            &["gear.profile_shift"],
            format!(
                "pinion.profile_shift + gear.profile_shift = {:.4} at z = {zmm:.3} mm gives no \
                 backlash-free working pressure angle (inv α_w = {v:.3e}); allowed: inv α_w > 0 \
                 (raise the profile shifts)",
                p.profile_shift + g.profile_shift
            ),
        ));
    }
    let a_free = rbs / libm::cos(alpha_free);
    let (a, alpha_w) = match spec.center_distance {
        None => (a_free, alpha_free),
        Some(a) => {
            if a < a_free * (1.0 - 1e-12) {
                return Err(GeometryError::combination(
                    "pair.center_distance",
                    a,
                    &["pinion.profile_shift", "gear.profile_shift"],
                    format!(
                        "center_distance = {a} m is below the backlash-free centre distance \
                         {a_free} m of the slice at z = {zmm:.3} mm; allowed a ≥ {a_free} m"
                    ),
                ));
            }
            (a, libm::acos(rbs / a))
        }
    };
    let loa = a * libm::sin(alpha_w);
    let start = loa - g.tip_roll();
    let end = p.tip_roll();
    let clearance_p = a - p.tip_radius - g.root_radius;
    let clearance_g = a - g.tip_radius - p.root_radius;
    if clearance_p < 0.0 || clearance_g < 0.0 {
        return Err(GeometryError::combination(
            "pinion.profile_shift",
            p.profile_shift,
            &[
                "gear.profile_shift",
                "mesh.tip_clearance_coefficient",
                "mesh.addendum_coefficient",
            ],
            format!(
                "pinion.profile_shift = {:.4} / gear.profile_shift = {:.4} at z = {zmm:.3} mm: \
                 a tip runs into the mating root circle (tip clearances {:.4} / {:.4} mm); \
                 allowed clearance ≥ 0 (raise mesh.tip_clearance_coefficient = {} or lower \
                 mesh.addendum_coefficient = {})",
                p.profile_shift,
                g.profile_shift,
                clearance_p * 1e3,
                clearance_g * 1e3,
                spec.pinion.tip_clearance_coefficient,
                spec.pinion.addendum_coefficient
            ),
        ));
    }
    if start < p.form_roll {
        return Err(GeometryError::combination(
            "pinion.profile_shift",
            p.profile_shift,
            &["gear.addendum_coefficient", "gear.profile_shift"],
            format!(
                "pinion.profile_shift = {:.4} / gear.addendum_coefficient = {} / \
                 gear.profile_shift = {:.4}: at z = {zmm:.3} mm the gear tip meets the pinion \
                 below its involute (start roll {:.4} mm < form roll {:.4} mm); allowed: start \
                 roll ≥ form roll (raise the pinion shift)",
                p.profile_shift,
                spec.gear.addendum_coefficient,
                g.profile_shift,
                start * 1e3,
                p.form_roll * 1e3
            ),
        ));
    }
    if loa - end < g.form_roll {
        return Err(GeometryError::combination(
            "gear.profile_shift",
            g.profile_shift,
            &["pinion.addendum_coefficient", "pinion.profile_shift"],
            format!(
                "gear.profile_shift = {:.4} / pinion.addendum_coefficient = {} / \
                 pinion.profile_shift = {:.4}: at z = {zmm:.3} mm the pinion tip meets the gear \
                 below its involute (roll {:.4} mm < form roll {:.4} mm); allowed: roll ≥ form \
                 roll (raise the gear shift)",
                g.profile_shift,
                spec.pinion.addendum_coefficient,
                p.profile_shift,
                (loa - end) * 1e3,
                g.form_roll * 1e3
            ),
        ));
    }
    let stagger = z * mid_p.stagger_slope;
    Ok(SlicePair {
        z,
        width,
        pinion: p,
        gear: g,
        center_distance: a,
        working_pressure_angle: alpha_w,
        line_of_action: loa,
        pitch_roll: p.base_radius * libm::tan(alpha_w),
        start_roll: start,
        end_roll: end,
        stagger,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{inv, GearSpec};
    use std::f64::consts::PI;

    fn spur(zp: u32, zg: u32) -> PairSpec {
        PairSpec::new(
            GearSpec::new(zp, 3e-3, 0.02),
            GearSpec::new(zg, 3e-3, 0.02),
            4,
        )
    }

    #[test]
    fn shifted_pair_is_backlash_free_at_its_working_circles() {
        let mut spec = spur(18, 40);
        spec.pinion.profile_shift = 0.4;
        spec.gear.profile_shift = 0.1;
        let geo = PairGeometry::new(&spec).unwrap();
        let sl = &geo.slices[0];
        let aw = sl.working_pressure_angle;
        let (rwp, rwg) = (
            sl.pinion.base_radius / libm::cos(aw),
            sl.gear.base_radius / libm::cos(aw),
        );
        assert!((rwp + rwg - sl.center_distance).abs() < 1e-15);
        // Independent: tooth thicknesses at the working circles fill the working pitch.
        let a = 20f64.to_radians();
        let s = |x: f64| PI * 3e-3 / 2.0 + 2.0 * x * 3e-3 * libm::tan(a);
        let sw = |r: f64, rw: f64, x: f64| 2.0 * rw * (s(x) / (2.0 * r) + inv(a) - inv(aw));
        let sum = sw(0.027, rwp, 0.4) + sw(0.060, rwg, 0.1);
        assert!((sum - 2.0 * PI * rwp / 18.0).abs() < 1e-12, "{sum}");
        assert!(sl.center_distance > 0.087 && aw > a);
        // Path of contact from the tip circles, independently: √(r_a² − r_b²) − r_b tan α_w.
        let (sa, se) = sl.path_of_contact();
        let rb = |r: f64| r * libm::cos(a);
        let ra_g = 0.060 + 1.1 * 3e-3;
        let ra_p = 0.027 + 1.4 * 3e-3;
        let se_ref = (ra_p * ra_p - rb(0.027).powi(2)).sqrt() - rb(0.027) * libm::tan(aw);
        let sa_ref = rb(0.060) * libm::tan(aw) - (ra_g * ra_g - rb(0.060).powi(2)).sqrt();
        assert!(
            (se - se_ref).abs() < 1e-14 && (sa - sa_ref).abs() < 1e-14,
            "{sa} {se}"
        );
    }

    #[test]
    fn beveloid_centre_distance_per_slice() {
        let mut spec = spur(32, 50);
        spec.slices = 5;
        spec.pinion.cone_angle = 4f64.to_radians();
        spec.gear.cone_angle = -4f64.to_radians();
        let geo = PairGeometry::new(&spec).unwrap();
        let a0 = geo.slices[0].center_distance;
        assert!(geo
            .slices
            .iter()
            .all(|s| (s.center_distance - a0).abs() < 1e-12));
        assert!(
            (a0 - 0.123).abs() < 1e-5,
            "x_p + x_g = 0 keeps the standard distance"
        );
        // Cone stagger z tan δ sin α_t of the pinion flank.
        let s = geo.slices[4];
        let at = s.pinion.transverse_pressure_angle;
        assert!((s.stagger - s.z * libm::tan(4f64.to_radians()) * libm::sin(at)).abs() < 1e-12);
        spec.gear.cone_angle = 4f64.to_radians();
        let geo = PairGeometry::new(&spec).unwrap();
        let (first, last) = (geo.slices[0], geo.slices[4]);
        assert!(last.center_distance > first.center_distance + 1e-4);
    }

    #[test]
    fn helical_overlap_and_rejections() {
        let mut spec = spur(32, 50);
        spec.pinion.helix_angle = 15f64.to_radians();
        spec.gear.helix_angle = -15f64.to_radians();
        let geo = PairGeometry::new(&spec).unwrap();
        let eb = 0.02 * libm::sin(15f64.to_radians()) / (PI * 3e-3);
        assert!((geo.overlap_ratio - eb).abs() < 1e-12);
        // The coverage windows of the two end slices reach half a slice beyond the faces.
        let eps = geo.transverse_contact_ratio + eb * (1.0 + 1.0 / 4.0);
        assert!((geo.total_contact_ratio() - eps).abs() < 1e-9);

        // Normal/transverse displacement ratio is cos β_b (sin β_b = sin β cos α_n).
        let bb = libm::asin(libm::sin(15f64.to_radians()) * libm::cos(20f64.to_radians()));
        assert!((geo.normal_factor - libm::cos(bb)).abs() < 1e-14);
        assert!((geo.contact_line_angle.abs() - bb).abs() < 1e-14);
        // With a cone the hand matters: the tip boundaries of the zone of action tilt with
        // the cone, so the contact lines' helix either adds to or cancels against them.
        let mut bev = spec.clone();
        bev.slices = 10;
        bev.pinion.cone_angle = 5f64.to_radians();
        bev.gear.cone_angle = -5f64.to_radians();
        let e1 = PairGeometry::new(&bev).unwrap().total_contact_ratio();
        (bev.pinion.helix_angle, bev.gear.helix_angle) =
            (spec.gear.helix_angle, spec.pinion.helix_angle);
        let e2 = PairGeometry::new(&bev).unwrap().total_contact_ratio();
        assert!((e1 - e2).abs() > 0.2, "{e1} {e2}");

        spec.gear.helix_angle = 25f64.to_radians();
        let e = PairGeometry::new(&spec).unwrap_err().to_string();
        assert!(
            e.contains("gear.helix_angle") && e.contains("base pitch"),
            "{e}"
        );

        let mut spec = spur(32, 50);
        spec.pinion.addendum_coefficient = 0.5;
        spec.gear.addendum_coefficient = 0.5;
        let e = PairGeometry::new(&spec).unwrap_err().to_string();
        assert!(e.contains("contact ratio") && e.contains("ε_γ ≥ 1"), "{e}");

        let mut spec = spur(32, 50);
        spec.center_distance = Some(0.1225);
        let e = PairGeometry::new(&spec).unwrap_err().to_string();
        assert!(e.contains("center_distance = 0.1225"), "{e}");
    }
}

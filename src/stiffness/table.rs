//! Mesh stiffness over one mesh cycle, tabulated once and interpolated while stepping.

use super::chebyshev::ChebyshevSeries;
use super::pair::SliceStiffness;
use super::quadrature::GaussLegendre;
use crate::geometry::{GeometryError, PairGeometry, PairSpec};
use crate::params::Range;

/// Grid points per mesh cycle a table can have (`mesh.table_resolution` declares the narrower
/// range the FMU offers).
pub const RESOLUTION: Range = Range::closed(2.0, (1u32 << 20) as f64, "");

/// Capacity of the per-slot arrays of [`StiffnessSample`]: the most tooth-pair slots J a table
/// may have (J = ⌈ε_γ⌉ + 1 ≤ 8, i.e. ε_γ ≤ 7).
pub const MAX_PAIRS: usize = 8;

/// One slice of one tooth pair at one grid phase.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SliceContact {
    /// Axial position z of the slice from mid face (m).
    pub z: f64,
    /// Slice stiffness k (N/m); 0 when this slice of the pair is not in contact.
    pub k: f64,
    /// Contact position s from the slice's pitch point along the line of action (m, < 0 in
    /// approach); the kinematic (unloaded) position also when k = 0.
    pub s: f64,
    /// Pinion radius of curvature ρ_p (m).
    pub rho_p: f64,
    /// Gear radius of curvature ρ_g (m).
    pub rho_g: f64,
    /// Axial slice width Δz (m).
    pub width: f64,
    /// Contact line length of the slice in the plane of action, Δz / cos β_c (m).
    pub length: f64,
}

/// Interpolated mesh state at one phase: the total and every tooth-pair slot.
///
/// Slots j ≥ `pairs` are zero. Where `k_pair[j] = 0` the positions are the kinematic positions of
/// the slice that enters first (before contact) or leaves last (after contact), so they are
/// continuous in the phase; gate per-contact physics on `k_pair[j] > 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StiffnessSample {
    /// Total mesh stiffness k = Σ_j k_j (N/m).
    pub k: f64,
    /// Number J of tooth-pair slots of the table.
    pub pairs: usize,
    /// Stiffness k_j of tooth pair j, all its slices in parallel (N/m); 0 out of contact.
    pub k_pair: [f64; MAX_PAIRS],
    /// Stiffness-weighted mean contact position s_j from the pitch point (m, < 0 approach).
    pub s: [f64; MAX_PAIRS],
    /// Stiffness-weighted pinion radius of curvature ρ_p,j (m).
    pub rho_p: [f64; MAX_PAIRS],
    /// Stiffness-weighted gear radius of curvature ρ_g,j (m).
    pub rho_g: [f64; MAX_PAIRS],
    /// Total contact line length ℓ_j = Σ Δz / cos β_c over the slices in contact (m), β_c the
    /// contact-line inclination ([`PairGeometry::contact_line_angle`]; β_b for helical gears).
    pub length: [f64; MAX_PAIRS],
}

/// How [`MeshCycleTable::build_with`] evaluates the slice stiffness k(ρ) at the contacts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum StiffnessEvaluation {
    /// Per slice, the compliance L/k(ρ) on [ρ_A, ρ_E] as an adaptive Chebyshev interpolant
    /// ([`ChebyshevSeries`], relative error ~1e-14), built from a few dozen exact evaluations;
    /// exact evaluation for a slice the interpolant cannot resolve.
    #[default]
    Interpolated,
    /// The full potential-energy integrals at every contact (the reference).
    Exact,
}

/// The stiffness k(ρ) of every slice's tooth pair, evaluated for all slices of a slot at once.
///
/// Interpolated slices run their Clenshaw recurrences side by side (coefficient k of slice c at
/// `coefficients[k·n + c]`, zero-padded to the common degree, which leaves each recurrence
/// unchanged bit for bit), so the n independent recurrences pipeline and vectorise instead of
/// waiting on one another; slices without an interpolant are integrated exactly.
struct SliceStiffnesses<'a> {
    models: &'a [SliceStiffness],
    /// Per slice: the interval [a, b] of its interpolant, or None (exact).
    intervals: Vec<Option<(f64, f64)>>,
    degree: usize,
    coefficients: Vec<f64>,
}

impl<'a> SliceStiffnesses<'a> {
    /// Interpolants cover the contact range [ρ_A − tol, ρ_E + tol] that [`coverage`] can
    /// return; a slice equal to the previous one (all slices of a spur pair) shares its fit.
    fn new(
        slices: &[crate::geometry::SlicePair],
        models: &'a [SliceStiffness],
        evaluation: StiffnessEvaluation,
        tol: f64,
        gl: &GaussLegendre,
    ) -> Self {
        let mut fits: Vec<Option<ChebyshevSeries>> = Vec::with_capacity(models.len());
        for (c, (slice, model)) in slices.iter().zip(models).enumerate() {
            let fit = match evaluation {
                StiffnessEvaluation::Exact => None,
                StiffnessEvaluation::Interpolated => {
                    let same = c > 0
                        && models[c - 1] == *model
                        && (slices[c - 1].start_roll, slices[c - 1].end_roll)
                            == (slice.start_roll, slice.end_roll);
                    match fits.last() {
                        Some(Some(previous)) if same => Some(previous.clone()),
                        _ => ChebyshevSeries::fit(
                            slice.start_roll - tol,
                            slice.end_roll + tol,
                            |rho| model.compliance(rho, gl).total(),
                        ),
                    }
                }
            };
            fits.push(fit);
        }
        let n = models.len();
        let degree = fits.iter().flatten().map(|f| f.degree()).max().unwrap_or(0);
        let mut coefficients = vec![0.0; (degree + 1) * n];
        for (c, fit) in fits.iter().enumerate() {
            for (k, &ck) in fit.iter().flat_map(|f| f.coefficients()).enumerate() {
                coefficients[k * n + c] = ck;
            }
        }
        Self {
            models,
            intervals: fits
                .iter()
                .map(|f| f.as_ref().map(|f| f.interval()))
                .collect(),
            degree,
            coefficients,
        }
    }

    /// out[c] = fraction[c] · k_c(ρ[c]) for the slices with fraction[c] > 0, else 0; `t`, `b1`
    /// and `b2` are scratch of the slice count.
    #[allow(clippy::too_many_arguments)]
    fn evaluate(
        &self,
        rho: &[f64],
        fraction: &[f64],
        out: &mut [f64],
        t: &mut [f64],
        b1: &mut [f64],
        b2: &mut [f64],
        gl: &GaussLegendre,
    ) {
        let n = self.models.len();
        out.fill(0.0);
        // Only the run of slices from the first to the last one in contact.
        let Some(first) = fraction.iter().position(|&f| f > 0.0) else {
            return;
        };
        let last = n - 1 - fraction.iter().rev().position(|&f| f > 0.0).unwrap_or(0);
        let run = first..last + 1;
        for c in run.clone() {
            t[c] = self.intervals[c].map_or(0.0, |(a, b)| ChebyshevSeries::map(a, b, rho[c]));
            b1[c] = 0.0;
            b2[c] = 0.0;
        }
        for k in (1..=self.degree).rev() {
            let ck = &self.coefficients[k * n..(k + 1) * n];
            for c in run.clone() {
                let next = 2.0 * t[c] * b1[c] - b2[c] + ck[c];
                b2[c] = b1[c];
                b1[c] = next;
            }
        }
        for c in run {
            out[c] = if fraction[c] <= 0.0 {
                0.0
            } else if self.intervals[c].is_some() {
                let compliance = t[c] * b1[c] - b2[c] + self.coefficients[c];
                fraction[c] * (self.models[c].width / compliance)
            } else {
                fraction[c] * self.models[c].stiffness(rho[c], gl)
            };
        }
    }
}

/// Fraction of a slice's contact line inside the zone of action, and the roll distance of the
/// load centre of the covered part (m).
///
/// Across its width Δz a slice's contact line spans the roll distances ρ ± h, h = |dρ/dz|Δz/2
/// (helix and cone stagger), so a staggered pair's contact line enters and leaves the zone
/// continuously instead of one slice at a time. Each slice stands for its neighbourhood with a
/// raised-cosine window w(x) = (1 + cos(πx/2h))/2 on |x| ≤ 2h: the windows of neighbouring slices
/// (2h apart) overlap by half and sum to one, so the slices together still cover the contact line
/// exactly once, while the covered fraction is twice continuously differentiable in ρ. A box
/// window would leave a slope kink in k(φ) at every slice boundary, and each kink costs the
/// adaptive integrator rejected steps and accuracy. Without stagger (spur) the slice is either in
/// contact or not, as the physics says.
fn coverage(rho: f64, slice: &crate::geometry::SlicePair, tol: f64) -> (f64, f64) {
    let (a, e) = (slice.start_roll - tol, slice.end_roll + tol);
    let h = 0.5 * (slice.pinion.stagger_slope * slice.width).abs();
    if h <= tol {
        return if rho >= a && rho <= e {
            (1.0, rho)
        } else {
            (0.0, rho)
        };
    }
    let k = std::f64::consts::PI / (2.0 * h);
    // W(x) = ∫_{-2h}^{x} w, M(x) = ∫_{-2h}^{x} x' w(x') dx', for x in [-2h, 2h].
    let big_w = |x: f64| 0.5 * (x + 2.0 * h) + 0.5 * libm::sin(k * x) / k;
    let big_m = |x: f64| {
        0.25 * x * x - h * h + 0.5 * (x * libm::sin(k * x) / k + (libm::cos(k * x) + 1.0) / (k * k))
    };
    let lo = (a - rho).clamp(-2.0 * h, 2.0 * h);
    let hi = (e - rho).clamp(-2.0 * h, 2.0 * h);
    let covered = big_w(hi) - big_w(lo);
    if hi <= lo || covered <= 0.0 {
        return (0.0, rho);
    }
    let centre = (big_m(hi) - big_m(lo)) / covered;
    ((covered / (2.0 * h)).min(1.0), (rho + centre).clamp(a, e))
}

/// Mid-face pinion roll ρ_mid = ρ_0 + (φ_i + j)·p_b of slot `j` at grid point `i` (m).
fn slot_roll(geometry: &PairGeometry, resolution: usize, i: usize, j: usize) -> f64 {
    let phi = i as f64 / resolution as f64;
    geometry.roll_start + (phi + j as f64) * geometry.base_pitch
}

/// The contact of `slice` at pinion roll ρ with covered `fraction` and stiffness `k`.
fn slice_contact(
    slice: &crate::geometry::SlicePair,
    rho: f64,
    fraction: f64,
    k: f64,
    cos_bb: f64,
) -> SliceContact {
    SliceContact {
        z: slice.z,
        k,
        s: rho - slice.pitch_roll,
        rho_p: rho,
        rho_g: slice.line_of_action - rho,
        width: slice.width,
        length: fraction * slice.width / cos_bb,
    }
}

/// Time-varying mesh stiffness over one mesh cycle (potential-energy method, docs/model.md §3).
///
/// Conventions:
/// - phase φ is in mesh cycles; it advances by 1 when the pinion turns one tooth (2π/N_p),
///   i.e. when the pinion's roll along the transverse line of action advances one base pitch
///   p_b = 2π r_b,p / N_p. Grid points φ_i = i/resolution, i = 0..resolution.
/// - slot j at phase φ is the tooth pair whose mid-face pinion roll distance (from T1) is
///   ρ_mid = ρ_0 + (φ + j)·p_b, with ρ_0 = min_z(ρ_A(z) − o(z)) the roll at which a pair first
///   touches anywhere on the face; its slice at z touches at ρ = ρ_mid + o(z) if
///   ρ_A(z) ≤ ρ ≤ ρ_E(z). So slot 0 has just entered at φ = 0, and slot j at φ → 1 continues
///   as slot j + 1 at φ = 0 (the labels shift by one at every wrap; s is continuous per pair).
/// - J = ⌈ε_γ⌉ + 1 slots, fixed for the table; the last one is spare (always empty unless ε_γ
///   is an integer).
/// - s is measured along the transverse line of action from each slice's pitch point, negative
///   in approach (before the pitch point: docs/model.md's λ = +1), positive in recess.
/// - k is the stiffness of the transverse spur-disk model (force and deflection along the
///   transverse line of action, N/m, the ISO 6336 convention); along the mesh normal of
///   docs/model.md §1 it is k / c², c = [`PairGeometry::normal_factor`] (cos β_b for helical gears).
#[derive(Debug, Clone, PartialEq)]
pub struct MeshCycleTable {
    geometry: PairGeometry,
    resolution: usize,
    pairs: usize,
    stride: usize,
    /// (resolution + 1) rows of [k, (k_j, s_j, ρ_p,j, ρ_g,j, ℓ_j) × J]; the closing row is φ = 1.
    rows: Vec<f64>,
    /// resolution × J × slices slice stiffnesses k (N/m), in that order; the rest of each
    /// [`SliceContact`] is recomputed on demand, bit for bit as built (it is a cheap function of
    /// the grid point, the slot and the slice, and storing it would take 7× the memory).
    slice_k: Vec<f64>,
    /// Contact tolerance of [`coverage`] (m).
    tol: f64,
    /// cos β_c of the contact-line angle.
    cos_bb: f64,
    mean: f64,
    min: f64,
    max: f64,
}

impl MeshCycleTable {
    /// Build the table for `spec` with `resolution` grid points per mesh cycle (≥ 2), the slice
    /// stiffness interpolated ([`StiffnessEvaluation::Interpolated`]).
    pub fn build(spec: &PairSpec, resolution: usize) -> Result<Self, GeometryError> {
        Self::build_with(spec, resolution, StiffnessEvaluation::Interpolated)
    }

    /// As [`MeshCycleTable::build`], evaluating the slice stiffness as `evaluation` says.
    pub fn build_with(
        spec: &PairSpec,
        resolution: usize,
        evaluation: StiffnessEvaluation,
    ) -> Result<Self, GeometryError> {
        RESOLUTION.check("mesh.table_resolution", resolution as f64)?;
        let geometry = PairGeometry::new(spec)?;
        let eps = geometry.total_contact_ratio();
        let pairs = eps.ceil() as usize + 1;
        if pairs > MAX_PAIRS {
            return Err(GeometryError::combination(
                "mesh.face_width",
                spec.pinion.face_width,
                &[
                    "pinion.helix_angle",
                    "pinion.teeth",
                    "mesh.addendum_coefficient",
                ],
                format!(
                    "contact ratio ε_γ = {eps:.3} needs {pairs} tooth-pair slots, more than \
                     MAX_PAIRS = {MAX_PAIRS}; allowed ε_γ ≤ {} (reduce mesh.face_width = {} m · \
                     tan(pinion.helix_angle = {} rad))",
                    MAX_PAIRS - 1,
                    spec.pinion.face_width,
                    spec.pinion.helix_angle
                ),
            ));
        }
        let gl = GaussLegendre::new();
        let models: Vec<_> = geometry
            .slices
            .iter()
            .map(|s| SliceStiffness::new(s, spec))
            .collect();
        let sl = &geometry.slices;
        let (pb, n) = (geometry.base_pitch, sl.len());
        let tol = 1e-12 * pb;
        let stiffnesses = SliceStiffnesses::new(sl, &models, evaluation, tol, &gl);
        // Per slice of the current slot: roll ρ, covered fraction, ρ of the covered part,
        // stiffness; Clenshaw scratch.
        let mut scratch = vec![0.0; 7 * n];
        let (rhos, rest) = scratch.split_at_mut(n);
        let (fractions, rest) = rest.split_at_mut(n);
        let (effective, rest) = rest.split_at_mut(n);
        let (kcs, rest) = rest.split_at_mut(n);
        let (t, rest) = rest.split_at_mut(n);
        let (b1, b2) = rest.split_at_mut(n);
        let argbest = |f: &dyn Fn(usize) -> f64| {
            (0..sl.len()).fold(0, |best, k| if f(k) < f(best) { k } else { best })
        };
        let entry = argbest(&|k| sl[k].start_roll - sl[k].stagger);
        let exit = argbest(&|k| sl[k].stagger - sl[k].end_roll);
        let mid_roll = 0.5 * (geometry.roll_start + geometry.roll_end);
        let cos_bb = libm::cos(geometry.contact_line_angle);
        let stride = 1 + 5 * pairs;
        let mut rows = vec![0.0; (resolution + 1) * stride];
        // Filled in order (grid point, slot, slice).
        let mut slice_k = Vec::with_capacity(resolution * pairs * n);
        for i in 0..=resolution {
            let phi = i as f64 / resolution as f64;
            let row = &mut rows[i * stride..(i + 1) * stride];
            for j in 0..pairs {
                let rho_mid = slot_roll(&geometry, resolution, i, j);
                let (mut k, mut ks, mut kp, mut kg, mut len) = (0.0, 0.0, 0.0, 0.0, 0.0);
                for (c, slice) in sl.iter().enumerate() {
                    rhos[c] = rho_mid + slice.stagger;
                    (fractions[c], effective[c]) = coverage(rhos[c], slice, tol);
                }
                stiffnesses.evaluate(effective, fractions, kcs, t, b1, b2, &gl);
                for (c, slice) in sl.iter().enumerate() {
                    let (rho, fraction, kc) = (rhos[c], fractions[c], kcs[c]);
                    if fraction > 0.0 {
                        let contact = slice_contact(slice, rho, fraction, kc, cos_bb);
                        k += kc;
                        ks += kc * contact.s;
                        kp += kc * rho;
                        kg += kc * contact.rho_g;
                        len += contact.length;
                    }
                    if i < resolution {
                        slice_k.push(kc);
                    }
                }
                let slot = &mut row[1 + 5 * j..1 + 5 * (j + 1)];
                if k > 0.0 {
                    slot.copy_from_slice(&[k, ks / k, kp / k, kg / k, len]);
                } else {
                    let c = &sl[if rho_mid < mid_roll { entry } else { exit }];
                    let rho = rho_mid + c.stagger;
                    slot.copy_from_slice(&[
                        0.0,
                        rho - c.pitch_roll,
                        rho,
                        c.line_of_action - rho,
                        0.0,
                    ]);
                }
                row[0] += k;
            }
            if row[0] <= 0.0 {
                return Err(GeometryError::combination(
                    "mesh.face_width",
                    spec.pinion.face_width,
                    &[
                        "mesh.slices",
                        "pinion.helix_angle",
                        "mesh.addendum_coefficient",
                    ],
                    format!(
                        "contact is lost at mesh phase φ = {phi:.4} (contact ratio ε_γ = \
                         {eps:.4}) with mesh.face_width = {} m in mesh.slices = {}; allowed: \
                         ε_γ ≥ 1 in every part of the face",
                        spec.pinion.face_width, spec.slices
                    ),
                ));
            }
        }
        let ks = (0..resolution).map(|i| rows[i * stride]);
        let mean = ks.clone().sum::<f64>() / resolution as f64;
        let min = ks.clone().fold(f64::INFINITY, f64::min);
        let max = ks.fold(f64::NEG_INFINITY, f64::max);
        Ok(Self {
            geometry,
            resolution,
            pairs,
            stride,
            rows,
            slice_k,
            tol,
            cos_bb,
            mean,
            min,
            max,
        })
    }

    /// Interpolated state at mesh phase `phase` (cycles, any real; wrapped into [0, 1)).
    /// Linear in φ between grid points; allocation-free.
    pub fn sample(&self, phase: f64) -> StiffnessSample {
        let f = phase - phase.floor();
        let x = f * self.resolution as f64;
        let i = (x as usize).min(self.resolution - 1);
        self.blend(i, x - i as f64)
    }

    /// The exact table state at grid point `i` ≤ resolution (phase i/resolution; row
    /// `resolution` is φ = 1⁻ with the slot labels of the ending cycle).
    pub fn grid_sample(&self, i: usize) -> StiffnessSample {
        if i < self.resolution {
            self.blend(i, 0.0)
        } else {
            self.blend(self.resolution - 1, 1.0)
        }
    }

    /// Rows i and i + 1 blended with weight t ∈ [0, 1] on the second.
    fn blend(&self, i: usize, t: f64) -> StiffnessSample {
        let a = &self.rows[i * self.stride..(i + 1) * self.stride];
        let b = &self.rows[(i + 1) * self.stride..(i + 2) * self.stride];
        let lerp = |q: usize| a[q] + t * (b[q] - a[q]);
        let mut out = StiffnessSample {
            k: lerp(0),
            pairs: self.pairs,
            k_pair: [0.0; MAX_PAIRS],
            s: [0.0; MAX_PAIRS],
            rho_p: [0.0; MAX_PAIRS],
            rho_g: [0.0; MAX_PAIRS],
            length: [0.0; MAX_PAIRS],
        };
        for j in 0..self.pairs {
            let q = 1 + 5 * j;
            out.k_pair[j] = lerp(q);
            out.s[j] = lerp(q + 1);
            out.rho_p[j] = lerp(q + 2);
            out.rho_g[j] = lerp(q + 3);
            out.length[j] = lerp(q + 4);
        }
        out
    }

    /// Total stiffness k (N/m) at grid point `i` < resolution.
    pub fn stiffness_at(&self, i: usize) -> f64 {
        self.rows[i * self.stride]
    }

    /// Contact of slice `c` (ordered by z) in slot `j` at grid point `i` < resolution.
    /// Allocation-free.
    pub fn slice_contact(&self, i: usize, j: usize, c: usize) -> SliceContact {
        let slice = &self.geometry.slices[c];
        let rho = slot_roll(&self.geometry, self.resolution, i, j) + slice.stagger;
        let (fraction, _) = coverage(rho, slice, self.tol);
        slice_contact(
            slice,
            rho,
            fraction,
            self.slice_stiffness(i, j, c),
            self.cos_bb,
        )
    }

    /// Stiffness k (N/m) of slice `c` in slot `j` at grid point `i` < resolution, as in
    /// [`MeshCycleTable::slice_contact`].
    pub fn slice_stiffness(&self, i: usize, j: usize, c: usize) -> f64 {
        self.slice_k[(i * self.pairs + j) * self.geometry.slices.len() + c]
    }

    /// Per-slice contacts of slot `j` at grid point `i` < resolution, ordered by z (allocates;
    /// see [`MeshCycleTable::slice_contact`]).
    pub fn slice_contacts(&self, i: usize, j: usize) -> Vec<SliceContact> {
        (0..self.geometry.slices.len())
            .map(|c| self.slice_contact(i, j, c))
            .collect()
    }

    /// The range of pinion roll distance ρ (m from T1) over which slice `c` can carry load:
    /// [ρ_A − |dρ/dz|Δz, ρ_E + |dρ/dz|Δz] widened by the contact tolerance (the support of the
    /// slice's coverage window); every contact with k > 0 has its ρ inside it.
    pub fn contact_roll_range(&self, c: usize) -> (f64, f64) {
        let slice = &self.geometry.slices[c];
        let tol = 1e-12 * self.geometry.base_pitch;
        let half = 0.5 * (slice.pinion.stagger_slope * slice.width).abs();
        let pad = tol + if half <= tol { 0.0 } else { 2.0 * half };
        (slice.start_roll - pad, slice.end_roll + pad)
    }

    /// Mean mesh stiffness k̄ over the cycle (N/m).
    pub fn mean_stiffness(&self) -> f64 {
        self.mean
    }

    /// Smallest grid value of k (N/m).
    pub fn min_stiffness(&self) -> f64 {
        self.min
    }

    /// Largest grid value of k (N/m).
    pub fn max_stiffness(&self) -> f64 {
        self.max
    }

    /// Total contact ratio ε_γ of the sliced pair (–), see [`PairGeometry::total_contact_ratio`].
    pub fn contact_ratio(&self) -> f64 {
        self.geometry.total_contact_ratio()
    }

    /// Number J of tooth-pair slots.
    pub fn pairs(&self) -> usize {
        self.pairs
    }

    /// Number of grid points per mesh cycle.
    pub fn resolution(&self) -> usize {
        self.resolution
    }

    /// The sliced geometry the table was built on.
    pub fn geometry(&self) -> &PairGeometry {
        &self.geometry
    }
}

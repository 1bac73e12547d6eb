//! Mesh excitation tabulated over one mesh cycle from the beveloid geometry (docs/model.md §2, §3, §5):
//! potential-energy stiffness (or the harmonic series), fractal drive-flank STE and coast-flank
//! clearance averaged over the contact lines (each used on its own side of the dead zone, see
//! [`crate::mesh`]), and the tooth-pair contact data for friction. Built once per parameter set;
//! sampling is allocation-free.
//!
//! The flank heights at the contacts combine as parallel springs with offsets (Σk_i e_i / Σk_i),
//! `surface.contact_model` choosing the contacts: 1 every loaded slice contact weighted by its
//! slice stiffness (line average over the contact lines), 2 one contact per loaded pair at
//! mid-face weighted by the pair stiffness (pointwise, the paper's e_n = Z_p(x) + Z_g(x)). The
//! profile coordinate is the roll distance u = s − s_A(z) from the start of the path of contact.
//!
//! Every tooth carries the same flank profiles, so the roughness excitation is periodic in the mesh
//! cycle. The STE is the periodic cubic spline of the grid values (a cubic Hermite interpolant
//! with the spline's slopes) and its slope is that interpolant's derivative, so e is C² and ė is
//! continuous, without kinks, and consistent with e; the stiffness, the backlash and the pair
//! data are interpolated linearly.

use super::{HarmonicMesh, MeshSample, MeshScalars, PairSample};
use crate::geometry::{GearSpec, PairSpec};
use crate::params::{ContactModel, GearParams, Params, StiffnessModel};
use crate::stiffness::{MeshCycleTable, StiffnessEvaluation};
use crate::surface::{Phases, SurfaceSpec, SurfaceTables, ToothSurfaces};

/// Interpolation tolerance of the flank-profile tables relative to each flank's Ra.
const PROFILE_TOLERANCE: f64 = 1e-6;

/// How [`TabulatedMesh::build_with`] evaluates the slice stiffness and the flank profiles at the
/// contacts of the grid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Evaluation {
    /// Slice stiffness from per-slice Chebyshev interpolants (relative error ~1e-14,
    /// [`StiffnessEvaluation::Interpolated`]), flank heights from cubic Hermite tables within
    /// 1e-6 Ra of the W–M sums ([`SurfaceTables`]).
    #[default]
    Interpolated,
    /// Full potential-energy integrals and W–M sums at every contact (the reference).
    Exact,
}

/// The flank excitations as evaluated for the table.
enum Flanks {
    Exact(ToothSurfaces),
    Tables(SurfaceTables),
}

impl Flanks {
    /// (e(u), b(u)) (m).
    fn ste_and_backlash(&self, b0: f64, u: f64) -> (f64, f64) {
        match self {
            Flanks::Exact(f) => (f.ste(u), f.backlash(b0, u)),
            Flanks::Tables(f) => f.ste_and_backlash(b0, u),
        }
    }
}

/// Columns of a row: k_n, e_f, b, then (share, s, ρ_p, ρ_g, ℓ) per slot.
const FIXED: usize = 3;
const PER_PAIR: usize = 5;

/// A phase's place in the table: the cell (grid interval) `index` and the fraction `t` ∈ [0, 1]
/// of the way through it (dimensionless).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cell {
    /// Grid interval i (the phase lies between grid points i and i + 1).
    pub index: usize,
    /// Fraction t of the interval (-).
    pub t: f64,
}

/// The tabulated mesh of one parameter set.
#[derive(Debug, Clone)]
pub struct TabulatedMesh {
    resolution: usize,
    slots: usize,
    stride: usize,
    /// (resolution + 1) rows; the last is φ = 1⁻ with the ending cycle's slot labels.
    rows: Vec<f64>,
    /// Periodic cubic spline slopes de_f/dφ of the fractal STE at the grid points (m per cycle).
    ste_slopes: Vec<f64>,
    /// Harmonic STE (always) and harmonic stiffness (when it replaces the tabulated one).
    harmonic: HarmonicMesh,
    harmonic_stiffness: bool,
    mean_stiffness: f64,
    contact_ratio: f64,
    /// Drive-side clearance b_d = b₀ (m).
    drive_clearance: f64,
}

fn gear_spec(params: &Params, g: &GearParams) -> GearSpec {
    let m = &params.mesh;
    GearSpec {
        teeth: g.teeth,
        normal_module: m.normal_module,
        normal_pressure_angle: m.normal_pressure_angle,
        helix_angle: g.helix_angle,
        cone_angle: g.cone_angle,
        face_width: m.face_width,
        profile_shift: g.profile_shift,
        addendum_coefficient: m.addendum_coefficient,
        tip_clearance_coefficient: m.tip_clearance_coefficient,
        bore_radius: g.bore_radius,
        young_modulus: g.young_modulus,
        poisson_ratio: g.poisson_ratio,
        root_fillet: m.root_fillet,
    }
}

/// The pair specification of the slice model for a parameter set.
pub fn pair_spec(params: &Params) -> PairSpec {
    PairSpec::new(
        gear_spec(params, &params.pinion),
        gear_spec(params, &params.gear),
        params.mesh.slices as usize,
    )
}

fn surfaces(params: &Params, sampling_length: f64) -> Result<ToothSurfaces, String> {
    if !params.model.roughness {
        return Ok(ToothSurfaces::smooth());
    }
    let s = &params.surface;
    let spec = |g: &GearParams| SurfaceSpec {
        ra: g.ra,
        fractal_dimension: (!s.calibrate_from_ra).then_some(g.fractal_dimension),
        roughness_scale: (!s.calibrate_from_ra).then_some(g.fractal_roughness),
        sampling_length,
        cutoff_wavelength: s.cutoff_wavelength,
        phases: Phases::Deterministic,
    };
    let phases = if s.seed == 0 {
        Phases::Deterministic
    } else {
        Phases::Seeded(s.seed)
    };
    ToothSurfaces::new(&spec(&params.pinion), &spec(&params.gear), phases)
}

/// The slopes m_i (per cycle) of the periodic cubic spline through the values e(i) at the `n`
/// grid points of one cycle: m_(i-1) + 4 m_i + m_(i+1) = 3n (e(i+1) - e(i-1)), indices modulo n.
/// With these slopes the cubic Hermite interpolant is C² (its derivative has no kink at the grid
/// points, which the Catmull–Rom slopes (e(i+1) - e(i-1)) n/2 leave: in the mesh damping force
/// they broke the solver's order once its steps came down to a grid cell, e.g. at rtol 1e-10).
/// Solved by Gauss–Seidel sweeps from the Catmull–Rom slopes (the system is diagonally dominant,
/// each sweep shrinks the error by 4 or more) until a sweep changes nothing.
fn periodic_spline_slopes(e: &impl Fn(usize) -> f64, n: usize) -> Vec<f64> {
    let rhs: Vec<f64> = (0..n)
        .map(|i| 3.0 * (e(i + 1) - e(i + n - 1)) * n as f64)
        .collect();
    let mut m: Vec<f64> = rhs.iter().map(|r| r / 6.0).collect();
    for _ in 0..200 {
        let mut change = 0.0f64;
        for i in 0..n {
            let next = (rhs[i] - m[(i + n - 1) % n] - m[(i + 1) % n]) / 4.0;
            change = change.max((next - m[i]).abs());
            m[i] = next;
        }
        if change == 0.0 {
            break;
        }
    }
    m
}

impl TabulatedMesh {
    /// Builds the table of a validated parameter set; geometry that cannot mesh is an error
    /// naming the parameter.
    pub fn build(params: &Params, harmonic: HarmonicMesh) -> Result<Self, String> {
        Self::build_with(params, harmonic, Evaluation::Interpolated)
    }

    /// As [`TabulatedMesh::build`], evaluating stiffness and flanks as `evaluation` says.
    pub fn build_with(
        params: &Params,
        harmonic: HarmonicMesh,
        evaluation: Evaluation,
    ) -> Result<Self, String> {
        let resolution = params.mesh.table_resolution as usize;
        let table = MeshCycleTable::build_with(
            &pair_spec(params),
            resolution,
            match evaluation {
                Evaluation::Interpolated => StiffnessEvaluation::Interpolated,
                Evaluation::Exact => StiffnessEvaluation::Exact,
            },
        )?;
        let geometry = table.geometry();
        let nf2 = geometry.normal_factor.powi(2);
        let mid = &geometry.slices[geometry.slices.len() / 2];
        let (s_a, s_e) = mid.path_of_contact();
        let surf = surfaces(params, s_e - s_a)?;
        let slots = table.pairs();
        // Flank position u = s − s_A(z) of a contact, from the start of its slice's path of
        // contact (the contacts of a slot are ordered like the slices).
        let starts: Vec<f64> = geometry
            .slices
            .iter()
            .map(|s| s.path_of_contact().0)
            .collect();
        let flanks = match evaluation {
            Evaluation::Exact => Flanks::Exact(surf),
            Evaluation::Interpolated => {
                // Positions u of the contacts in load (others fall back to the exact sums).
                let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
                for (c, slice) in geometry.slices.iter().enumerate() {
                    let (a, e) = table.contact_roll_range(c);
                    lo = lo.min(a - slice.start_roll);
                    hi = hi.max(e - slice.start_roll);
                }
                let count = resolution * slots * geometry.slices.len();
                Flanks::Tables(SurfaceTables::new(&surf, lo, hi, PROFILE_TOLERANCE, count))
            }
        };
        let pointwise = params.surface.contact_model == ContactModel::Pointwise;
        // The slices at mid-face (z = 0): the middle one, or the two either side of it.
        let n_slices = geometry.slices.len();
        let mid_face: Vec<usize> = if n_slices % 2 == 1 {
            vec![n_slices / 2]
        } else {
            vec![n_slices / 2 - 1, n_slices / 2]
        };
        let stride = FIXED + PER_PAIR * slots;
        let mut rows = vec![0.0; (resolution + 1) * stride];
        let b0 = params.mesh.backlash0;
        for i in 0..=resolution {
            let smp = table.grid_sample(i);
            let row = &mut rows[i * stride..(i + 1) * stride];
            row[0] = smp.k / nf2;
            // Parallel springs with offsets e_i act as one spring with offset Σk_i e_i / Σk_i.
            // Line average: every loaded slice contact, weighted by its slice stiffness.
            // Pointwise: one contact per loaded pair, at mid-face, weighted by the pair stiffness.
            let grid = i % resolution;
            // The pair stiffnesses at the grid point whose contacts are evaluated: the closing
            // row i = resolution (φ = 1) takes the contacts of φ = 0, whose slot labels are
            // shifted by one against those of `smp` there, so it takes the stiffnesses of φ = 0
            // too (with the closing row's own, the last cell of the cycle interpolated towards a
            // mismatched value and the STE stepped at every integer phase).
            let pair_k = if pointwise && i == resolution {
                table.grid_sample(grid).k_pair
            } else {
                smp.k_pair
            };
            let (mut kw, mut ew, mut bw) = (0.0, 0.0, 0.0);
            for j in 0..slots {
                if pointwise {
                    let k = pair_k[j];
                    if k > 0.0 {
                        let u = mid_face
                            .iter()
                            .map(|&c| table.slice_contact(grid, j, c).s - starts[c])
                            .sum::<f64>()
                            / mid_face.len() as f64;
                        let (e, b) = flanks.ste_and_backlash(b0, u);
                        kw += k;
                        ew += k * e;
                        bw += k * (b - b0);
                    }
                    continue;
                }
                for (c, start) in starts.iter().enumerate() {
                    let k = table.slice_stiffness(grid, j, c);
                    if k > 0.0 {
                        let u = table.slice_contact(grid, j, c).s - start;
                        let (e, b) = flanks.ste_and_backlash(b0, u);
                        kw += k;
                        ew += k * e;
                        bw += k * (b - b0);
                    }
                }
            }
            (row[1], row[2]) = if kw > 0.0 {
                (ew / kw, b0 + bw / kw)
            } else {
                (0.0, b0)
            };
            for j in 0..slots {
                let q = FIXED + PER_PAIR * j;
                let share = if smp.k > 0.0 {
                    smp.k_pair[j] / smp.k
                } else {
                    0.0
                };
                row[q..q + PER_PAIR].copy_from_slice(&[
                    share,
                    smp.s[j],
                    smp.rho_p[j],
                    smp.rho_g[j],
                    smp.length[j],
                ]);
            }
        }
        let ste_at = |i: usize| rows[(i % resolution) * stride + 1];
        let ste_slopes = periodic_spline_slopes(&ste_at, resolution);
        let harmonic_stiffness = params.mesh.stiffness_model == StiffnessModel::Harmonic;
        let mean_stiffness = if harmonic_stiffness {
            harmonic.k_mean
        } else {
            table.mean_stiffness() / nf2
        };
        Ok(Self {
            resolution,
            slots,
            stride,
            rows,
            ste_slopes,
            harmonic,
            harmonic_stiffness,
            mean_stiffness,
            contact_ratio: table.contact_ratio(),
            drive_clearance: b0,
        })
    }

    /// Mean mesh stiffness k̄ along the mesh normal (N/m).
    pub fn mean_stiffness(&self) -> f64 {
        self.mean_stiffness
    }

    /// Total contact ratio ε_γ of the pair (-).
    pub fn contact_ratio(&self) -> f64 {
        self.contact_ratio
    }

    /// Number of grid points per mesh cycle.
    pub fn resolution(&self) -> usize {
        self.resolution
    }

    /// Samples the mesh at phase φ (mesh cycles, any real).
    pub fn sample(&self, phase: f64) -> MeshSample {
        let cell = self.cell(phase);
        let mut out = MeshSample::from_scalars(self.scalars(phase, cell));
        self.for_each_pair(cell, |_, pair| {
            out.pairs[out.pairs_in_contact] = pair;
            out.pairs_in_contact += 1;
        });
        out
    }

    /// The table cell of phase φ (mesh cycles, any real).
    #[inline]
    pub fn cell(&self, phase: f64) -> Cell {
        let f = phase - phase.floor();
        let x = f * self.resolution as f64;
        let index = (x as usize).min(self.resolution - 1);
        Cell {
            index,
            t: x - index as f64,
        }
    }

    /// The scalars of [`TabulatedMesh::sample`] at phase φ in its cell (the same bits).
    #[inline]
    pub fn scalars(&self, phase: f64, cell: Cell) -> MeshScalars {
        let (harmonic_ste, harmonic_slope) = self.harmonic.ste(phase);
        let Cell { index: i, t } = cell;
        let a = &self.rows[i * self.stride..(i + 1) * self.stride];
        let b = &self.rows[(i + 1) * self.stride..(i + 2) * self.stride];
        let lerp = |q: usize| a[q] + t * (b[q] - a[q]);
        // Cubic Hermite on the cell with slopes m0, m1 (per cycle); h = 1/resolution.
        let h = 1.0 / self.resolution as f64;
        let (e0, e1) = (a[1], b[1]);
        let (m0, m1) = (
            self.ste_slopes[i],
            self.ste_slopes[(i + 1) % self.resolution],
        );
        let (t2, t3) = (t * t, t * t * t);
        let ste = (2.0 * t3 - 3.0 * t2 + 1.0) * e0
            + (t3 - 2.0 * t2 + t) * h * m0
            + (-2.0 * t3 + 3.0 * t2) * e1
            + (t3 - t2) * h * m1;
        let ste_slope = ((6.0 * t2 - 6.0 * t) * (e0 - e1)) / h
            + (3.0 * t2 - 4.0 * t + 1.0) * m0
            + (3.0 * t2 - 2.0 * t) * m1;
        MeshScalars {
            stiffness: if self.harmonic_stiffness {
                self.harmonic.stiffness(phase)
            } else {
                lerp(0)
            },
            ste: ste + harmonic_ste,
            ste_slope: ste_slope + harmonic_slope,
            backlash: lerp(2),
            drive_clearance: self.drive_clearance,
            roughness_ste: ste,
        }
    }

    /// Calls `f(slot, pair)` for every tooth pair in contact (share > 0) in the cell, in the
    /// order of [`TabulatedMesh::sample`]'s pairs (the same bits); `slot` is the pair's column
    /// in the table (see [`TabulatedMesh::grid_pair`]).
    #[inline]
    pub fn for_each_pair(&self, cell: Cell, mut f: impl FnMut(usize, PairSample)) {
        let Cell { index: i, t } = cell;
        let a = &self.rows[i * self.stride..(i + 1) * self.stride];
        let b = &self.rows[(i + 1) * self.stride..(i + 2) * self.stride];
        let lerp = |q: usize| a[q] + t * (b[q] - a[q]);
        for j in 0..self.slots {
            let q = FIXED + PER_PAIR * j;
            let share = lerp(q);
            if share > 0.0 {
                f(
                    j,
                    PairSample {
                        share,
                        position: lerp(q + 1),
                        rho_pinion: lerp(q + 2),
                        rho_gear: lerp(q + 3),
                        length: lerp(q + 4),
                    },
                );
            }
        }
    }

    /// Number of tooth-pair columns (slots) of the table.
    pub fn slots(&self) -> usize {
        self.slots
    }

    /// The tabulated data of pair slot `slot` at grid point `row` (0..=resolution; the last row
    /// is φ = 1⁻), share 0 where the slot is not in contact.
    pub fn grid_pair(&self, row: usize, slot: usize) -> PairSample {
        let q = row * self.stride + FIXED + PER_PAIR * slot;
        let r = &self.rows[q..q + PER_PAIR];
        PairSample {
            share: r[0],
            position: r[1],
            rho_pinion: r[2],
            rho_gear: r[3],
            length: r[4],
        }
    }
}

#[cfg(test)]
mod spline_tests {
    use super::periodic_spline_slopes;
    use std::f64::consts::TAU;

    /// The slopes solve the spline's equations to rounding, and on a smooth periodic function
    /// they are its derivative to O(h⁴), where the Catmull–Rom slopes are O(h²) off.
    #[test]
    fn periodic_spline_slopes_solve_the_spline_equations() {
        let n = 256;
        let e = |i: usize| libm::sin(TAU * 3.0 * (i % n) as f64 / n as f64) + 0.2;
        let m = periodic_spline_slopes(&e, n);
        let (mut residual, mut spline_err, mut cr_err) = (0.0f64, 0.0f64, 0.0f64);
        for i in 0..n {
            let r = m[(i + n - 1) % n] + 4.0 * m[i] + m[(i + 1) % n]
                - 3.0 * (e(i + 1) - e(i + n - 1)) * n as f64;
            residual = residual.max(r.abs());
            let exact = TAU * 3.0 * libm::cos(TAU * 3.0 * i as f64 / n as f64);
            spline_err = spline_err.max((m[i] - exact).abs());
            let cr = 0.5 * (e(i + 1) - e(i + n - 1)) * n as f64;
            cr_err = cr_err.max((cr - exact).abs());
        }
        assert!(residual < 1e-9, "residual {residual}");
        assert!(
            spline_err < 1e-5 * TAU * 3.0,
            "spline slope error {spline_err}"
        );
        assert!(cr_err > 100.0 * spline_err, "{cr_err} vs {spline_err}");
    }
}

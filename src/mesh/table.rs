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
//! cycle. The fractal STE is the periodic cubic spline of the grid values (a cubic Hermite
//! interpolant with the spline's slopes) and its slope is that interpolant's derivative, so e is
//! C² and ė is continuous, without kinks, and consistent with e; the harmonic STE is added on the
//! same grid as its cubic Hermite interpolant with exact slopes (within ~1e-20 m of the sinusoid,
//! no sincos per evaluation); the stiffness, the backlash and the pair data are interpolated
//! linearly.

use super::{HarmonicMesh, MeshError, MeshSample, MeshScalars, PairSample};
use crate::geometry::{GearSpec, PairSpec};
use crate::params::{ContactModel, GearParams, Params, StiffnessModel};
use crate::stiffness::{MeshCycleTable, StiffnessEvaluation};
use crate::surface::{Phases, SurfaceError, SurfaceSpec, SurfaceTables, ToothSurfaces};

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
    /// The resolution n as f64, for the right-hand side.
    resolution_f64: f64,
    slots: usize,
    stride: usize,
    /// (resolution + 1) rows; the last is φ = 1⁻ with the ending cycle's slot labels.
    rows: Vec<f64>,
    /// Per cell, the cubic in the cell fraction t of the fractal STE e_r and of the whole STE
    /// e = e_r + e_h ([`SteCubics`]).
    ste_cubics: Vec<SteCubics>,
    /// Harmonic stiffness and STE (when the harmonic series replaces the tabulated stiffness;
    /// otherwise its STE is in `ste_cubics`).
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

fn surfaces(params: &Params, sampling_length: f64) -> Result<ToothSurfaces, SurfaceError> {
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

/// The STE on one cell as cubics in the cell fraction t ∈ [0, 1], c₀ + t(c₁ + t(c₂ + t c₃)) (m):
/// the cubic Hermite interpolant of the grid values with the periodic spline's slopes for the
/// fractal part e_r and, for the whole STE, that plus the harmonic e_h's with its exact slopes
/// (e_h to ~1e-20 m at 4096 points per cycle, so that the right-hand side needs no sincos). With
/// the harmonic stiffness model e_h is left out of `whole` and evaluated exactly, as the harmonic
/// mesh does (the two models then agree bit for bit without roughness).
#[derive(Debug, Clone, Copy, PartialEq)]
struct SteCubics {
    roughness: [f64; 4],
    whole: [f64; 4],
}

/// The cubic in t of the Hermite interpolant from (e₀, m₀) to (e₁, m₁), slopes per cycle, on a
/// cell of h cycles.
fn hermite_cubic(e0: f64, e1: f64, m0: f64, m1: f64, h: f64) -> [f64; 4] {
    let (d0, d1) = (h * m0, h * m1);
    [
        e0,
        d0,
        3.0 * (e1 - e0) - (2.0 * d0 + d1),
        2.0 * (e0 - e1) + (d0 + d1),
    ]
}

/// [`SteCubics`] of every cell from the table rows (fractal STE in column 1, the closing row
/// included), the fractal spline's slopes and the harmonic STE to include.
fn ste_cubics(
    rows: &[f64],
    stride: usize,
    slopes: &[f64],
    harmonic: Option<&HarmonicMesh>,
) -> Vec<SteCubics> {
    let n = slopes.len();
    let h = 1.0 / n as f64;
    let harmonic_at = |i: usize| harmonic.map_or((0.0, 0.0), |m| m.ste((i % n) as f64 / n as f64));
    (0..n)
        .map(|i| {
            let (e0, e1) = (rows[i * stride + 1], rows[(i + 1) * stride + 1]);
            let (m0, m1) = (slopes[i], slopes[(i + 1) % n]);
            let ((h0, g0), (h1, g1)) = (harmonic_at(i), harmonic_at(i + 1));
            SteCubics {
                roughness: hermite_cubic(e0, e1, m0, m1, h),
                whole: hermite_cubic(e0 + h0, e1 + h1, m0 + g0, m1 + g1, h),
            }
        })
        .collect()
}

impl TabulatedMesh {
    /// Builds the table of a validated parameter set; geometry that cannot mesh is an error
    /// naming the parameter.
    pub fn build(params: &Params, harmonic: HarmonicMesh) -> Result<Self, MeshError> {
        Self::build_with(params, harmonic, Evaluation::Interpolated)
    }

    /// As [`TabulatedMesh::build`], evaluating stiffness and flanks as `evaluation` says.
    pub fn build_with(
        params: &Params,
        harmonic: HarmonicMesh,
        evaluation: Evaluation,
    ) -> Result<Self, MeshError> {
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
        let harmonic_stiffness = params.mesh.stiffness_model == StiffnessModel::Harmonic;
        let ste_cubics = ste_cubics(
            &rows,
            stride,
            &periodic_spline_slopes(&ste_at, resolution),
            (!harmonic_stiffness).then_some(&harmonic),
        );
        let mean_stiffness = if harmonic_stiffness {
            harmonic.k_mean
        } else {
            table.mean_stiffness() / nf2
        };
        Ok(Self {
            resolution,
            resolution_f64: resolution as f64,
            slots,
            stride,
            rows,
            ste_cubics,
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
        // φ − ⌊φ⌋ without a floor call (baseline x86-64 has no rounding instruction): the
        // fraction after truncation, exact below 2⁵², and one added where φ < 0 (the same bits).
        let f = if phase.abs() < 4.0e15 {
            let fraction = phase - (phase as i64) as f64;
            if fraction < 0.0 {
                fraction + 1.0
            } else {
                fraction
            }
        } else {
            phase - phase.floor()
        };
        let x = f * self.resolution_f64;
        // x ∈ [0, n] (NaN gives 0 and a NaN t): signed conversions, cheaper than unsigned ones.
        let index = ((x as i64).max(0) as usize).min(self.resolution - 1);
        Cell {
            index,
            t: x - index as i64 as f64,
        }
    }

    /// The scalars of [`TabulatedMesh::sample`] at phase φ in its cell (the same bits).
    #[inline]
    pub fn scalars(&self, phase: f64, cell: Cell) -> MeshScalars {
        let Cell { index: i, t } = cell;
        let a = &self.rows[i * self.stride..(i + 1) * self.stride];
        let b = &self.rows[(i + 1) * self.stride..(i + 2) * self.stride];
        let lerp = |q: usize| a[q] + t * (b[q] - a[q]);
        let SteCubics {
            roughness: r,
            whole: e,
        } = &self.ste_cubics[i];
        let roughness_ste = r[0] + t * (r[1] + t * (r[2] + t * r[3]));
        let mut ste = e[0] + t * (e[1] + t * (e[2] + t * e[3]));
        // de/dφ = (de/dt)/h.
        let mut ste_slope = (e[1] + t * (2.0 * e[2] + t * (3.0 * e[3]))) * self.resolution_f64;
        if self.harmonic_stiffness {
            let (harmonic_ste, harmonic_slope) = self.harmonic.ste(phase);
            ste += harmonic_ste;
            ste_slope += harmonic_slope;
        }
        MeshScalars {
            stiffness: if self.harmonic_stiffness {
                self.harmonic.stiffness(phase)
            } else {
                lerp(0)
            },
            ste,
            ste_slope,
            backlash: lerp(2),
            drive_clearance: self.drive_clearance,
            roughness_ste,
        }
    }

    /// d/dφ of [`TabulatedMesh::scalars`] at phase φ in its cell (each field per mesh cycle):
    /// the slope of the linear interpolant of the cell for the stiffness and the backlash, the
    /// derivative of the STE cubics (the second derivative in `ste_slope`), the harmonic
    /// series' derivatives where it gives the stiffness: the exact derivative of what
    /// [`TabulatedMesh::scalars`] evaluates inside the cell.
    pub fn scalar_slopes(&self, phase: f64, cell: Cell) -> MeshScalars {
        let Cell { index: i, t } = cell;
        let n = self.resolution_f64;
        let a = &self.rows[i * self.stride..(i + 1) * self.stride];
        let b = &self.rows[(i + 1) * self.stride..(i + 2) * self.stride];
        let slope = |q: usize| (b[q] - a[q]) * n;
        let SteCubics {
            roughness: r,
            whole: e,
        } = &self.ste_cubics[i];
        let mut ste = (e[1] + t * (2.0 * e[2] + t * (3.0 * e[3]))) * n;
        let mut curvature = (2.0 * e[2] + 6.0 * e[3] * t) * n * n;
        let mut stiffness = slope(0);
        if self.harmonic_stiffness {
            let h = self.harmonic.scalar_slopes(phase);
            ste += h.ste;
            curvature += h.ste_slope;
            stiffness = h.stiffness;
        }
        MeshScalars {
            stiffness,
            ste,
            ste_slope: curvature,
            backlash: slope(2),
            drive_clearance: 0.0,
            roughness_ste: (r[1] + t * (2.0 * r[2] + t * (3.0 * r[3]))) * n,
        }
    }

    /// As [`TabulatedMesh::for_each_pair`], with the d/dφ of each pair's data (the slope of
    /// the cell's linear interpolant, per mesh cycle): `f(slot, pair, slope)`.
    pub fn for_each_pair_with_slopes(
        &self,
        cell: Cell,
        mut f: impl FnMut(usize, PairSample, PairSample),
    ) {
        let n = self.resolution_f64;
        let (a, b) = (cell.index * self.stride, (cell.index + 1) * self.stride);
        self.for_each_pair(cell, |j, pair| {
            let q = FIXED + PER_PAIR * j;
            let slope = |k: usize| (self.rows[b + q + k] - self.rows[a + q + k]) * n;
            f(
                j,
                pair,
                PairSample {
                    share: slope(0),
                    position: slope(1),
                    rho_pinion: slope(2),
                    rho_gear: slope(3),
                    length: slope(4),
                },
            );
        });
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

#[cfg(test)]
mod harmonic_ste_tests {
    use super::{HarmonicMesh, TabulatedMesh};
    use crate::params::Params;

    /// With smooth flanks the tabulated STE is the harmonic STE alone: its value within 1e-19 m
    /// and its slope within 5e-11 of its amplitude (the interpolant's O(h³), 1.9e-11 at 4096
    /// points per cycle) of the exact sinusoid at any phase (mid-cell
    /// and at grid points, large phases included), and none of it counts as drive-flank
    /// roughness (the coast threshold must not see it).
    #[test]
    fn the_tabulated_harmonic_ste_is_the_sinusoid() {
        let mut params = Params::default();
        params.model.roughness = false;
        params.mesh.ste_phase = 0.7;
        let harmonic = HarmonicMesh::from_params(&params);
        let table = TabulatedMesh::build(&params, harmonic.clone()).unwrap();
        let slope_amplitude = std::f64::consts::TAU * params.mesh.ste_amplitude;
        let (mut worst_e, mut worst_slope) = (0.0f64, 0.0f64);
        for i in 0..20_000 {
            let phase = 1e4 * (i as f64 / 20_000.0) + 1e-3 * (i % 7) as f64;
            let s = table.scalars(phase, table.cell(phase));
            let (e, slope) = harmonic.ste(phase);
            worst_e = worst_e.max((s.ste - e).abs());
            worst_slope = worst_slope.max((s.ste_slope - slope).abs() / slope_amplitude);
            assert_eq!(s.roughness_ste, 0.0);
        }
        assert!(worst_e <= 1e-19, "{worst_e:e} m");
        assert!(worst_slope <= 5e-11, "{worst_slope:e}");
    }
}

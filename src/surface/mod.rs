//! Fractal tooth-flank topography (docs/model.md §5): Weierstrass–Mandelbrot (W–M) profiles along the
//! line of action, the fractal backlash of the coast flanks and the static transmission error (STE)
//! of the drive flanks.
//!
//! Profile, with s the contact position along the line of action (m) and γ = 1.5:
//!
//! z(s) = G^(D−1) Σ_{n=n1}^{n_max} cos(2π γ^n s + φ_n) / γ^((2−D) n) − z̄
//!
//! where z̄ is the mean line of the sampled profile (so heights are measured from the mean line,
//! as Ra is). The band of harmonics is set by the sampling length L and the cut-off wavelength
//! λ_c: n1 = ⌈log_γ(1/L)⌉ (the longest wavelength fits in L), n_max = ⌊log_γ(1/λ_c)⌋ (no
//! wavelength shorter than λ_c). Heights are meant to be tabulated when the mesh tables are built;
//! [`FractalProfile::height`] is allocation-free all the same.

mod flanks;
mod profile;
mod rng;
mod table;

pub use flanks::ToothSurfaces;
pub use profile::SurfaceError;
pub use profile::{FractalProfile, Harmonic};
pub use rng::SplitMix64;
pub use table::{ProfileTable, SurfaceTables};

/// Frequency ratio γ of successive W–M harmonics (dimensionless; 1.5 as in docs/model.md §5).
pub const GAMMA: f64 = 1.5;

/// Largest ratio sampling_length / cutoff_wavelength accepted (dimensionless): bounds the number
/// of harmonics (≤ 29) and the calibration grid (≤ 10⁶ points) built per profile.
pub const MAX_BANDWIDTH_RATIO: f64 = 1e5;

/// Phases φ_n of the W–M harmonics (rad).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phases {
    /// φ_n = 0 for every n: the paper's deterministic form (the highest asperity sits at s = 0).
    Deterministic,
    /// φ_n uniform in [0, 2π), drawn in order n1..n_max from SplitMix64 seeded with this value:
    /// the same seed gives a bit-identical profile.
    Seeded(u64),
}

/// Specification of one W–M flank profile (docs/model.md §5). All lengths in m.
#[derive(Debug, Clone, PartialEq)]
pub struct SurfaceSpec {
    /// Arithmetic mean deviation Ra of the profile about its mean line (m), > 0.
    pub ra: f64,
    /// Fractal dimension D in (1, 2) (dimensionless); `None` uses D = 1.528 / Ra^0.042, Ra in µm.
    pub fractal_dimension: Option<f64>,
    /// Fractal roughness scale G (m), > 0; `None` calibrates G in closed form so that the Ra of
    /// the profile on its calibration grid equals `ra`. When given, `ra` only sets the default D.
    pub roughness_scale: Option<f64>,
    /// Sampling length L (m): the length of flank the profile covers, typically the length of the
    /// path of contact, s ∈ [0, L]. Sets the lowest harmonic, γ^n1 ≈ 1/L.
    pub sampling_length: f64,
    /// Cut-off wavelength λ_c (m), 0 < λ_c < L: the shortest roughness wavelength kept,
    /// γ^n_max ≈ 1/λ_c. Finer roughness means faster excitation and smaller time steps.
    pub cutoff_wavelength: f64,
    /// Phases φ_n of the harmonics.
    pub phases: Phases,
}

impl SurfaceSpec {
    /// A spec with the default D (from Ra) and calibrated G: `ra`, L and λ_c in m.
    pub fn from_ra(ra: f64, sampling_length: f64, cutoff_wavelength: f64, phases: Phases) -> Self {
        Self {
            ra,
            fractal_dimension: None,
            roughness_scale: None,
            sampling_length,
            cutoff_wavelength,
            phases,
        }
    }
}

/// Default fractal dimension D = 1.528 / Ra^0.042 with Ra in µm (docs/model.md §5 **choice**);
/// `ra` is given in m. Lies in (1, 2) for Ra between about 1.7 nm and 24 mm.
pub fn default_fractal_dimension(ra: f64) -> f64 {
    1.528 / libm::pow(ra * 1e6, 0.042)
}

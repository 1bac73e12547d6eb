//! One Weierstrass–Mandelbrot flank profile: construction, validation, Ra calibration.

use super::{
    default_fractal_dimension, Phases, SplitMix64, SurfaceSpec, GAMMA, MAX_BANDWIDTH_RATIO,
};
use crate::params::{ranges, Range, RangeError};
use std::f64::consts::TAU;

/// Fewest points of the Ra calibration grid.
const MIN_GRID_POINTS: usize = 2048;
/// Calibration grid points per shortest wavelength present.
const POINTS_PER_SHORTEST_WAVELENGTH: f64 = 10.0;

/// One W–M harmonic a·cos(2π f s + φ) of a profile.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Harmonic {
    /// Harmonic index n (dimensionless): frequency γ^n.
    pub index: i32,
    /// Spatial frequency f = γ^n (1/m).
    pub frequency: f64,
    /// Amplitude a = G^(D−1) γ^(−(2−D) n) (m).
    pub amplitude: f64,
    /// Phase φ_n (rad).
    pub phase: f64,
}

/// A W–M tooth-flank profile z(s) (m) along the line of action, s in m (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct FractalProfile {
    harmonics: Vec<Harmonic>,
    mean_line: f64,
    fractal_dimension: f64,
    amplitude_scale: f64,
    ra: f64,
    max_height: f64,
    sampling_length: f64,
    cutoff_wavelength: f64,
    grid_points: usize,
}

/// A flank profile that cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SurfaceError {
    /// One value outside its declared range. A gear's own fields are named without the gear
    /// (`Ra`, `fractal_dimension`, `fractal_roughness`) by [`FractalProfile::new`] and with it
    /// (`pinion.Ra`) by [`super::ToothSurfaces::new`].
    #[error(transparent)]
    Range(#[from] RangeError),
    /// Values each inside its range that make no profile together (the cutoff wavelength and the
    /// sampling length, i.e. the path of contact of the gear geometry): the message names them.
    #[error("{message}")]
    Combination {
        /// The parameter reported.
        parameter: String,
        /// Its value (SI units).
        value: f64,
        /// The other parameters involved.
        with: Vec<String>,
        /// What is wrong and what is allowed.
        message: String,
    },
}

/// The sampling length L (m): the path of contact, from the gear geometry.
const SAMPLING_LENGTH: Range = Range::open(0.0, f64::INFINITY, "m");

fn combination(parameter: &str, value: f64, with: &[&str], message: String) -> SurfaceError {
    SurfaceError::Combination {
        parameter: parameter.to_string(),
        value,
        with: with.iter().map(|w| w.to_string()).collect(),
        message,
    }
}

impl FractalProfile {
    /// Builds and calibrates the profile; `Err` names the offending parameter, its value and the
    /// allowed range.
    ///
    /// Calibration grid (for Ra, the mean line and the maximum): N uniform midpoints
    /// s_k = (k + ½)L/N, k = 0..N−1, with N = max(2048, ⌈10 L/λ_min⌉) and λ_min = γ^(−n_max) the
    /// shortest wavelength present. With G calibrated, G^(D−1) = Ra / Ra_1, Ra_1 the arithmetic
    /// mean deviation of the G = 1 profile on that grid (z scales as G^(D−1)).
    pub fn new(spec: &SurfaceSpec) -> Result<Self, SurfaceError> {
        let (ra, l, lc) = (spec.ra, spec.sampling_length, spec.cutoff_wavelength);
        ranges::RA.check("Ra", ra)?;
        SAMPLING_LENGTH.check("sampling_length", l)?;
        ranges::CUTOFF_WAVELENGTH.check("surface.cutoff_wavelength", lc)?;
        if !(lc < l && l / lc <= MAX_BANDWIDTH_RATIO) {
            return Err(combination(
                "surface.cutoff_wavelength",
                lc,
                &["sampling_length"],
                format!(
                    "surface.cutoff_wavelength = {lc:e} m with the sampling length (the path of \
                     contact of the gear geometry) {l:e} m: allowed sampling_length / \
                     {MAX_BANDWIDTH_RATIO:e} <= cutoff_wavelength < sampling_length"
                ),
            ));
        }
        let d = match spec.fractal_dimension {
            Some(d) => d,
            // Inside the declared range of Ra, D = 1.528/Ra^0.042 lies in (1, 2).
            None => default_fractal_dimension(ra),
        };
        ranges::FRACTAL_DIMENSION.check("fractal_dimension", d)?;
        if let Some(g) = spec.roughness_scale {
            ranges::FRACTAL_ROUGHNESS.check("fractal_roughness", g)?;
        }
        let ln_g = libm::log(GAMMA);
        let n1 = (libm::log(1.0 / l) / ln_g - 1e-9).ceil() as i32;
        let n_max = (libm::log(1.0 / lc) / ln_g + 1e-9).floor() as i32;
        if n_max < n1 {
            return Err(combination(
                "sampling_length",
                l,
                &["surface.cutoff_wavelength"],
                format!(
                    "sampling_length = {l:e} m (the path of contact) with \
                     surface.cutoff_wavelength = {lc:e} m leaves no W-M harmonic: allowed a \
                     harmonic gamma^n with 1/sampling_length <= gamma^n <= 1/cutoff_wavelength"
                ),
            ));
        }

        let mut rng = match spec.phases {
            Phases::Deterministic => None,
            Phases::Seeded(seed) => Some(SplitMix64::new(seed)),
        };
        let harmonics = (n1..=n_max)
            .map(|n| Harmonic {
                index: n,
                frequency: GAMMA.powi(n),
                amplitude: libm::exp(-(2.0 - d) * f64::from(n) * ln_g),
                phase: rng.as_mut().map_or(0.0, SplitMix64::next_phase),
            })
            .collect();
        let lambda_min = GAMMA.powi(-n_max);
        let grid = ((POINTS_PER_SHORTEST_WAVELENGTH * l / lambda_min).ceil() as usize)
            .max(MIN_GRID_POINTS);
        let mut p = Self {
            harmonics,
            mean_line: 0.0,
            fractal_dimension: d,
            amplitude_scale: 1.0,
            ra: 0.0,
            max_height: 0.0,
            sampling_length: l,
            cutoff_wavelength: lc,
            grid_points: grid,
        };
        // Unit-scale (G = 1) statistics on the calibration grid.
        let (mean1, ra1, top) = p.grid_statistics();
        if !(ra1 > 0.0 && ra1.is_finite()) {
            return Err(combination(
                "sampling_length",
                l,
                &["surface.cutoff_wavelength", "fractal_dimension"],
                format!(
                    "the W-M profile of sampling_length = {l:e} m, cutoff_wavelength = {lc:e} m \
                     and D = {d} has Ra = {ra1:e} at unit scale; allowed: a profile with a \
                     nonzero, finite Ra"
                ),
            ));
        }
        let scale = match spec.roughness_scale {
            Some(g) => libm::pow(g, d - 1.0),
            None => ra / ra1,
        };
        if !(scale.is_finite() && scale > 0.0) {
            return Err(combination(
                "fractal_roughness",
                spec.roughness_scale.unwrap_or(f64::NAN),
                &["fractal_dimension", "Ra"],
                format!(
                    "the amplitude scale G^(D-1) = {scale:e} of Ra = {ra:e} m, D = {d}; \
                     allowed: G^(D-1) finite and above 0"
                ),
            ));
        }
        for h in &mut p.harmonics {
            h.amplitude *= scale;
        }
        p.amplitude_scale = scale;
        p.mean_line = mean1 * scale;
        p.ra = ra1 * scale;
        p.max_height = p.find_max_height(top);
        Ok(p)
    }

    /// Profile height z(s) above the mean line (m) at contact position s (m). Allocation-free.
    pub fn height(&self, s: f64) -> f64 {
        self.raw(s) - self.mean_line
    }

    /// Flank slope dz/ds (dimensionless) at s (m); dz/dt = (dz/ds)·(ds/dt) for the STE rate.
    pub fn slope(&self, s: f64) -> f64 {
        -self
            .harmonics
            .iter()
            .map(|h| h.amplitude * TAU * h.frequency * libm::sin(TAU * h.frequency * s + h.phase))
            .sum::<f64>()
    }

    fn raw(&self, s: f64) -> f64 {
        self.harmonics
            .iter()
            .map(|h| h.amplitude * libm::cos(TAU * h.frequency * s + h.phase))
            .sum()
    }

    fn curvature(&self, s: f64) -> f64 {
        -self
            .harmonics
            .iter()
            .map(|h| {
                h.amplitude
                    * (TAU * h.frequency).powi(2)
                    * libm::cos(TAU * h.frequency * s + h.phase)
            })
            .sum::<f64>()
    }

    fn grid_s(&self, k: usize) -> f64 {
        (k as f64 + 0.5) * self.sampling_length / self.grid_points as f64
    }

    /// (mean, arithmetic mean deviation, index of the highest point) of the current raw sum on
    /// the calibration grid, from one evaluation per grid point.
    fn grid_statistics(&self) -> (f64, f64, usize) {
        let z: Vec<f64> = (0..self.grid_points)
            .map(|k| self.raw(self.grid_s(k)))
            .collect();
        let n = z.len() as f64;
        let mean = z.iter().sum::<f64>() / n;
        let dev = z.iter().map(|v| (v - mean).abs()).sum::<f64>() / n;
        let top = (0..z.len()).fold(0, |best, k| if z[k] > z[best] { k } else { best });
        (mean, dev, top)
    }

    /// Highest asperity on [0, L]: the best of the grid's highest point `top` and both ends,
    /// refined by a bracketed Newton search on dz/ds = 0 around that grid point.
    fn find_max_height(&self, top: usize) -> f64 {
        let (l, h) = (
            self.sampling_length,
            self.sampling_length / self.grid_points as f64,
        );
        let (mut best_s, mut best) = (0.0, self.height(0.0));
        for s in [self.grid_s(top), l] {
            let z = self.height(s);
            if z > best {
                (best_s, best) = (s, z);
            }
        }
        let (lo, hi) = ((best_s - h).max(0.0), (best_s + h).min(l));
        let mut s = best_s;
        for _ in 0..30 {
            let c = self.curvature(s);
            if c >= 0.0 {
                break;
            }
            let next = (s - self.slope(s) / c).clamp(lo, hi);
            let done = (next - s).abs() <= 1e-15 * l;
            s = next;
            best = best.max(self.height(s));
            if done {
                break;
            }
        }
        best
    }

    /// Highest asperity max z over s ∈ [0, L] (m), above the mean line.
    pub fn max_height(&self) -> f64 {
        self.max_height
    }

    /// Fractal dimension D (dimensionless, 1 < D < 2).
    pub fn fractal_dimension(&self) -> f64 {
        self.fractal_dimension
    }

    /// Fractal roughness scale G (m) = (G^(D−1))^(1/(D−1)); may underflow to 0 as D → 1.
    pub fn roughness_scale(&self) -> f64 {
        libm::pow(self.amplitude_scale, 1.0 / (self.fractal_dimension - 1.0))
    }

    /// Amplitude prefactor G^(D−1) (m^(D−1)).
    pub fn amplitude_scale(&self) -> f64 {
        self.amplitude_scale
    }

    /// Arithmetic mean deviation Ra measured on the calibration grid (m).
    pub fn ra(&self) -> f64 {
        self.ra
    }

    /// Mean line z̄ subtracted from the W–M sum (m).
    pub fn mean_line(&self) -> f64 {
        self.mean_line
    }

    /// Sampling length L (m).
    pub fn sampling_length(&self) -> f64 {
        self.sampling_length
    }

    /// Cut-off wavelength λ_c (m) requested.
    pub fn cutoff_wavelength(&self) -> f64 {
        self.cutoff_wavelength
    }

    /// Shortest wavelength present, γ^(−n_max) ≥ λ_c (m): tables of z(s) need a finer step.
    pub fn shortest_wavelength(&self) -> f64 {
        self.harmonics
            .last()
            .map_or(f64::INFINITY, |h| 1.0 / h.frequency)
    }

    /// Number N of points of the calibration grid (dimensionless).
    pub fn calibration_grid_points(&self) -> usize {
        self.grid_points
    }

    /// The harmonics n1..=n_max, lowest frequency first.
    pub fn harmonics(&self) -> &[Harmonic] {
        &self.harmonics
    }
}

#[cfg(test)]
#[path = "profile_tests.rs"]
mod tests;

//! Harmonic mesh excitation: k(φ) = k_m(1 − Σ_j k_j cos(2πjφ + φ_j)), e(φ) = e_a sin(2πφ + φ_e),
//! constant half backlash b₀ (Kahraman & Singh's model).

use super::{MeshSample, MeshScalars};
use std::f64::consts::TAU;

/// Harmonic stiffness and transmission error with a fixed backlash. Built by
/// [`HarmonicMesh::new`] or [`HarmonicMesh::from_params`], which precompute the rotations of
/// the constant phases so that an evaluation costs one sincos.
#[derive(Debug, Clone, PartialEq)]
pub struct HarmonicMesh {
    /// Mean mesh stiffness k_m (N/m).
    pub k_mean: f64,
    /// Relative amplitudes k_j of the stiffness harmonics (-).
    pub k_amp: [f64; 3],
    /// Phases φ_j of the stiffness harmonics (rad).
    k_phase: [f64; 3],
    /// STE amplitude e_a (m).
    pub ste_amplitude: f64,
    /// STE phase φ_e (rad).
    ste_phase: f64,
    /// Half backlash b₀ (m).
    pub backlash: f64,
    /// (sin φ_j, cos φ_j) of the stiffness harmonics.
    k_rotation: [(f64, f64); 3],
    /// (sin φ_e, cos φ_e).
    ste_rotation: (f64, f64),
}

impl HarmonicMesh {
    /// The harmonic mesh k(φ) = k_m(1 − Σ_j k_j cos(2πjφ + φ_j)), e(φ) = e_a sin(2πφ + φ_e),
    /// half backlash b₀: k_m (N/m), k_j (-), φ_j (rad), e_a (m), φ_e (rad), b₀ (m).
    pub fn new(
        k_mean: f64,
        k_amp: [f64; 3],
        k_phase: [f64; 3],
        ste_amplitude: f64,
        ste_phase: f64,
        backlash: f64,
    ) -> Self {
        Self {
            k_mean,
            k_amp,
            k_phase,
            ste_amplitude,
            ste_phase,
            backlash,
            k_rotation: k_phase.map(libm::sincos),
            ste_rotation: libm::sincos(ste_phase),
        }
    }

    /// The harmonic stiffness, STE and fixed backlash of a parameter set (`mesh.k_mean`,
    /// `mesh.k_amp*`, `mesh.k_phase*`, `mesh.ste_amplitude`, `mesh.ste_phase`, `mesh.backlash0`).
    pub fn from_params(params: &crate::params::Params) -> Self {
        let m = &params.mesh;
        Self::new(
            m.k_mean,
            m.k_amp,
            m.k_phase,
            m.ste_amplitude,
            m.ste_phase,
            m.backlash0,
        )
    }

    /// The same mesh without its harmonic STE (e_a = 0).
    pub fn without_ste(self) -> Self {
        Self {
            ste_amplitude: 0.0,
            ..self
        }
    }

    /// Phases φ_j of the stiffness harmonics (rad).
    pub fn k_phase(&self) -> [f64; 3] {
        self.k_phase
    }

    /// STE phase φ_e (rad).
    pub fn ste_phase(&self) -> f64 {
        self.ste_phase
    }

    /// Stiffness k(φ) = k_m(1 − Σ_j k_j cos(2πjφ + φ_j)) (N/m).
    #[inline]
    pub fn stiffness(&self, phase: f64) -> f64 {
        self.stiffness_at(&Angle::of_phase(phase))
    }

    fn stiffness_at(&self, a: &Angle) -> f64 {
        let mut k = 1.0;
        // cos jθ and sin jθ by angle addition from the one sincos of θ.
        let (mut cj, mut sj) = (a.cos, a.sin);
        for j in 0..3 {
            if self.k_amp[j] != 0.0 {
                let (sp, cp) = self.k_rotation[j];
                let c = if self.k_phase[j] == 0.0 {
                    cj
                } else {
                    cj * cp - sj * sp
                };
                k -= self.k_amp[j] * c;
            }
            (cj, sj) = (cj * a.cos - sj * a.sin, sj * a.cos + cj * a.sin);
        }
        self.k_mean * k
    }

    /// STE e(φ) = e_a sin(2πφ + φ_e) (m) and its slope de/dφ (m per cycle).
    #[inline]
    pub fn ste(&self, phase: f64) -> (f64, f64) {
        if self.ste_amplitude == 0.0 {
            return (0.0, 0.0);
        }
        self.ste_at(&Angle::of_phase(phase))
    }

    fn ste_at(&self, a: &Angle) -> (f64, f64) {
        if self.ste_amplitude == 0.0 {
            return (0.0, 0.0);
        }
        let (sp, cp) = self.ste_rotation;
        let (s, c) = if self.ste_phase == 0.0 {
            (a.sin, a.cos)
        } else {
            (a.sin * cp + a.cos * sp, a.cos * cp - a.sin * sp)
        };
        (self.ste_amplitude * s, self.ste_amplitude * TAU * c)
    }

    /// Samples the harmonic mesh at phase φ (mesh cycles).
    #[inline]
    pub fn sample(&self, phase: f64) -> MeshSample {
        MeshSample::from_scalars(self.scalars(phase))
    }

    /// The scalars of [`HarmonicMesh::sample`] (the harmonic mesh carries no tooth pairs).
    #[inline]
    pub fn scalars(&self, phase: f64) -> MeshScalars {
        let angle = Angle::of_phase(phase);
        let (ste, ste_slope) = self.ste_at(&angle);
        MeshScalars {
            stiffness: self.stiffness_at(&angle),
            ste,
            ste_slope,
            backlash: self.backlash,
            drive_clearance: self.backlash,
            roughness_ste: 0.0,
        }
    }
}

impl HarmonicMesh {
    /// d/dφ of [`HarmonicMesh::scalars`] at phase φ (each field per mesh cycle): dk/dφ =
    /// k_m Σ_j k_j 2πj sin(2πjφ + φ_j) (N/m), de/dφ (m) and, in `ste_slope`, d²e/dφ² =
    /// −e_a (2π)² sin(2πφ + φ_e) (m); the clearances are constant (0).
    pub fn scalar_slopes(&self, phase: f64) -> MeshScalars {
        let a = Angle::of_phase(phase);
        let mut dk = 0.0;
        let (mut cj, mut sj) = (a.cos, a.sin);
        for j in 0..3 {
            if self.k_amp[j] != 0.0 {
                let (sp, cp) = self.k_rotation[j];
                let sine = if self.k_phase[j] == 0.0 {
                    sj
                } else {
                    sj * cp + cj * sp
                };
                dk += self.k_amp[j] * TAU * (j + 1) as f64 * sine;
            }
            (cj, sj) = (cj * a.cos - sj * a.sin, sj * a.cos + cj * a.sin);
        }
        let (ste, slope) = self.ste_at(&a);
        MeshScalars {
            stiffness: self.k_mean * dk,
            ste: slope,
            ste_slope: -TAU * TAU * ste,
            backlash: 0.0,
            drive_clearance: 0.0,
            roughness_ste: 0.0,
        }
    }
}

/// The mesh angle θ = 2π·frac(φ) of a phase φ (cycles) with its sine and cosine: one sincos
/// per evaluation, of an argument in [0, 2π) (the phase grows without bound in a run, and a
/// large argument costs libm a long argument reduction).
struct Angle {
    sin: f64,
    cos: f64,
}

impl Angle {
    #[inline]
    fn of_phase(phase: f64) -> Self {
        let (sin, cos) = libm::sincos(TAU * (phase - phase.floor()));
        Self { sin, cos }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The one-sincos evaluation equals the series term by term, at small and large phases and
    /// with non-zero phases of the harmonics.
    #[test]
    fn one_sincos_equals_the_series_term_by_term() {
        for phases in [[0.0; 4], [0.3, -1.2, 2.5, std::f64::consts::FRAC_PI_2]] {
            let h = HarmonicMesh::new(
                6e8,
                [0.2, 0.05, 0.02],
                [phases[0], phases[1], phases[2]],
                2e-6,
                phases[3],
                5e-5,
            );
            for phase in [0.0, 0.137, 0.5, 0.999, 7.25, 1234.567, 3.3e6 + 0.4] {
                let theta = TAU * (phase - f64::floor(phase));
                let k_series = h.k_mean
                    * (1.0
                        - (0..3)
                            .map(|j| h.k_amp[j] * libm::cos((j + 1) as f64 * theta + h.k_phase[j]))
                            .sum::<f64>());
                let e_series = h.ste_amplitude * libm::sin(theta + h.ste_phase);
                let slope_series = h.ste_amplitude * TAU * libm::cos(theta + h.ste_phase);
                let s = h.sample(phase);
                assert!((s.stiffness - k_series).abs() < 1e-14 * h.k_mean, "{phase}");
                assert!(
                    (s.ste - e_series).abs() < 1e-14 * h.ste_amplitude,
                    "{phase}"
                );
                assert!((s.ste_slope - slope_series).abs() < 1e-13 * h.ste_amplitude);
                assert_eq!(s.stiffness, h.stiffness(phase));
                assert_eq!((s.ste, s.ste_slope), h.ste(phase));
            }
        }
    }
}

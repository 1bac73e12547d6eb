//! The gear pair in the setting of Kahraman & Singh's spur-pair oscillator: the dimensionless
//! numbers of the oscillator ([`KahramanSingh`]) and the parameter set that realizes them
//! ([`Params::kahraman_singh`]).

use super::Params;
use std::f64::consts::PI;

/// Kahraman–Singh spur-pair oscillator (J. Sound Vib. 142 (1990) 49–75), dimensionless:
/// x'' + 2ζx' + (1 − k₁cos Ωτ)·g(x) = F_m + F_a Ω² cos Ωτ, g the unit backlash function
/// (x − 1 for x > 1, 0 for |x| ≤ 1, x + 1 for x < −1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KahramanSingh {
    /// Damping ratio ζ (-).
    pub zeta: f64,
    /// Stiffness modulation k₁ (-).
    pub k1: f64,
    /// Mean force F_m (-).
    pub mean_force: f64,
    /// Alternating (transmission-error) force amplitude F_a (-).
    pub alt_force: f64,
    /// Excitation frequency Ω (-).
    pub omega: f64,
}

impl KahramanSingh {
    /// The setting of the reduced-model benchmark (`fmus/beveloid_gear/benches/reduced_models.rs`)
    /// and of the tolerance test (`tests/relative_tolerance.rs`): the mesh excited at the
    /// natural frequency of the relative coordinate (Ω = 1), lightly damped (ζ), with a stiffness
    /// modulation k₁, a mean force F_m and an alternating force F_a that are fractions of the
    /// mesh stiffness times the half backlash.
    pub const REDUCED_MODEL: Self = Self {
        zeta: 0.05,
        k1: 0.2,
        mean_force: 0.1,
        alt_force: 0.05,
        omega: 1.0,
    };
}

impl Params {
    /// [`Params::spur_harmonic`] as the oscillator `ks` in its dimensional form, with the half
    /// backlash b₀ = `half_backlash` (m): torsional DOFs only, x = δ/b₀ the dynamic transmission
    /// error over b₀ and τ = ω_n t, ω_n = √(k_m/m_e) (rad/s) the natural frequency of the
    /// relative coordinate, m_e = 1/(r_bp²/J_p + r_bg²/J_g) (kg) its effective mass from the
    /// base radii r_b (m) and the inertias J (kg·m²). The mesh stiffness k_m (N/m) is modulated
    /// by k₁ (`mesh.k_amp`), the damping ratio is ζ, the STE e_a sin(Ωω_n t + π/2) has
    /// e_a = F_a b₀ (m) (its −ë is the forcing F_a Ω² cos Ωτ), the mesh frequency Ω ω_n sets the
    /// pinion speed (rad/s), and the balanced torques T_p = F r_bp, T_g = F r_bg (N·m) carry the
    /// mean mesh force F = F_m k_m b₀ (N). Returns the set and ω_n; the solver's tolerances are
    /// those of [`Params::spur_harmonic`], for the caller to set.
    pub fn kahraman_singh(ks: &KahramanSingh, half_backlash: f64) -> (Params, f64) {
        let mut p = Params::spur_harmonic();
        p.model.translational_dofs = false;
        p.mesh.backlash0 = half_backlash;
        p.mesh.k_amp = [ks.k1, 0.0, 0.0];
        p.mesh.damping_ratio = ks.zeta;
        p.mesh.ste_amplitude = ks.alt_force * half_backlash;
        p.mesh.ste_phase = PI / 2.0;
        let rb = |teeth: u32| {
            p.mesh.normal_module * teeth as f64 / 2.0 * libm::cos(p.mesh.normal_pressure_angle)
        };
        let (rbp, rbg) = (rb(p.pinion.teeth), rb(p.gear.teeth));
        let m_e = 1.0 / (rbp * rbp / p.pinion.inertia + rbg * rbg / p.gear.inertia);
        let omega_n = (p.mesh.k_mean / m_e).sqrt();
        p.operating.speed = ks.omega * omega_n / p.pinion.teeth as f64;
        let force = ks.mean_force * p.mesh.k_mean * half_backlash;
        p.operating.drive_torque = force * rbp;
        p.operating.load_torque = force * rbg;
        (p, omega_n)
    }
}

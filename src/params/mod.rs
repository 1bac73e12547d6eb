//! The parameter set of the gear pair, in SI units, with its documented default and validation.
//!
//! Field names follow the FMU's structured variable names (`pinion.teeth`, `mesh.normal_module`,
//! ...). Every default and the reason for it is listed in docs/physics.md (Default parameter set).

mod body;
mod kahraman_singh;
mod options;
pub mod range;

pub use body::{disc, Body, STEEL_DENSITY};
pub use kahraman_singh::KahramanSingh;
pub use options::{
    code_serde, ContactModel, DriveMode, ModelOption, RootFillet, SolverMethod, StiffnessModel,
};
pub use range::{ranges, Range, RangeError};
use serde::{Deserialize, Serialize};

/// Parameters of one gear (pinion or gear) of the pair.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GearParams {
    /// Number of teeth N (-).
    pub teeth: u32,
    /// Helix angle β at the pitch cylinder (rad); the sign carries the hand.
    pub helix_angle: f64,
    /// Cone angle δ of the beveloid (rad); the sign carries the cone orientation.
    pub cone_angle: f64,
    /// Profile shift coefficient x₀ at mid face width (-).
    pub profile_shift: f64,
    /// Lumped mass m (kg); 0 (the default): from the geometry ([`GearParams::body`]).
    pub mass: f64,
    /// Polar moment of inertia J about the gear axis (kg·m²); 0 (the default): from the
    /// geometry ([`GearParams::body`]).
    pub inertia: f64,
    /// Density ρ of the gear body (kg/m³), for the mass and inertia from the geometry.
    pub density: f64,
    /// Bore (shaft) radius r_int used by the fillet-foundation stiffness (m).
    pub bore_radius: f64,
    /// Young's modulus E (Pa).
    pub young_modulus: f64,
    /// Poisson's ratio ν (-).
    pub poisson_ratio: f64,
    /// Support stiffness [k_x, k_y, k_z] of the bearings (N/m).
    pub support_stiffness: [f64; 3],
    /// Support damping [c_x, c_y, c_z] of the bearings (N·s/m).
    pub support_damping: [f64; 3],
    /// Arithmetic mean roughness Ra of the flanks (m).
    pub ra: f64,
    /// Fractal dimension D of the flanks (-); used when `surface.calibrate_from_ra` is false.
    pub fractal_dimension: f64,
    /// Fractal roughness scale G (m); used when `surface.calibrate_from_ra` is false.
    pub fractal_roughness: f64,
}

/// Parameters of the mesh (shared by both gears).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MeshParams {
    /// Normal module m_n (m).
    pub normal_module: f64,
    /// Normal pressure angle α_n (rad).
    pub normal_pressure_angle: f64,
    /// Face width of the contact b (m).
    pub face_width: f64,
    /// Addendum coefficient h_a* (-).
    pub addendum_coefficient: f64,
    /// Tip clearance (dedendum excess) coefficient c* (-).
    pub tip_clearance_coefficient: f64,
    /// Half backlash b₀ along the mesh normal between the highest asperities (m).
    pub backlash0: f64,
    /// Mesh damping ratio ζ_m (-), giving c_m = 2ζ_m·sqrt(k̄·m_e).
    pub damping_ratio: f64,
    /// Mesh damping acts only while the teeth are in contact (true) or always (false).
    pub damping_in_contact_only: bool,
    /// Stiffness model: 1 potential energy (slice method), 2 harmonic series.
    #[serde(with = "code_serde")]
    pub stiffness_model: StiffnessModel,
    /// Tooth root in the potential-energy stiffness (-): 1 straight cantilever of the base-circle
    /// width below the base circle (default), 2 the rack-generated trochoid fillet below the
    /// form circle.
    #[serde(with = "code_serde")]
    pub root_fillet: RootFillet,
    /// Mean mesh stiffness k_m of the harmonic model (N/m).
    pub k_mean: f64,
    /// Relative harmonic amplitudes [k₁, k₂, k₃] of k(t) = k_m(1 − Σ k_j cos(jω_m t)) (-).
    pub k_amp: [f64; 3],
    /// Phases of the stiffness harmonics (rad), added to jω_m t.
    pub k_phase: [f64; 3],
    /// Amplitude e_a of the harmonic static transmission error e_a·sin(ω_m t + φ_e) (m).
    pub ste_amplitude: f64,
    /// Phase φ_e of the harmonic static transmission error (rad).
    pub ste_phase: f64,
    /// Number of face-width slices of the potential-energy stiffness (-).
    pub slices: u32,
    /// Points per mesh cycle of the tabulated mesh stiffness, surfaces and contact data (-).
    pub table_resolution: u32,
}

/// Operating point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OperatingParams {
    /// Nominal pinion speed n (rad/s) of the nominal-speed drive mode; initial speed otherwise.
    pub speed: f64,
    /// Mean driving torque T_pm on the pinion (N·m); the start value of the `drive.torque` input.
    pub drive_torque: f64,
    /// Amplitude T_pv of the once-per-revolution driving-torque fluctuation (N·m).
    pub torque_fluctuation: f64,
    /// Load torque T_gm on the gear (N·m); the start value of the `load.torque` input.
    pub load_torque: f64,
}

/// Lubricant and friction model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LubricantParams {
    /// Absolute inlet viscosity ν₀ of the oil (Pa·s).
    pub viscosity: f64,
    /// Upper bound applied to the EHL friction coefficient μ (-).
    pub friction_limit: f64,
}

/// Fractal surface generation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SurfaceParams {
    /// Derive D from Ra (D = 1.528/Ra^0.042) and calibrate G to Ra (true), or use D and G given.
    pub calibrate_from_ra: bool,
    /// Shortest wavelength λ_c kept in the Weierstrass–Mandelbrot sum (m).
    pub cutoff_wavelength: f64,
    /// Seed of the random W–M phases; 0 gives the deterministic form φ_n = 0.
    pub seed: u64,
    /// How the flank heights at the contacts combine into e_r and b_c (-): 1 line average (the
    /// stiffness-weighted mean over every contact line, default), 2 pointwise (the paper's
    /// e_n = Z_p(x) + Z_g(x): one W–M value per flank at the mid-face contact point of each tooth
    /// pair, pairs combined by pair stiffness).
    #[serde(with = "code_serde")]
    pub contact_model: ContactModel,
}

/// Model switches.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ModelSwitches {
    /// Time-varying EHL friction on the flanks.
    pub friction: bool,
    /// Fractal roughness in backlash and static transmission error.
    pub roughness: bool,
    /// Transverse and axial degrees of freedom active (false: torsional only).
    pub translational_dofs: bool,
    /// Drive mode: 1 nominal speed (mesh phase from the nominal speed), 2 drivetrain (mesh phase
    /// from the pinion angle, speeds from the torques).
    #[serde(with = "code_serde")]
    pub drive_mode: DriveMode,
}

/// Integrator settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SolverParams {
    /// Method: 1 adaptive Dormand–Prince 5(4) with dense output, 2 fixed-step classical RK4.
    #[serde(with = "code_serde")]
    pub method: SolverMethod,
    /// Relative tolerance of the adaptive method (-).
    pub rel_tol: f64,
    /// Absolute tolerance on displacements (m); angles and rates are scaled from it.
    pub abs_tol: f64,
    /// Largest step of the adaptive method (s).
    pub max_step: f64,
    /// Step of the fixed-step method (s).
    pub fixed_step: f64,
}

/// c_γ (N/m²): the mean mesh stiffness per face width of solid steel gears along the normal,
/// about 20 N/(mm·µm) (ISO 6336; this model's default pair has 18.9, `tests/tolerance.rs`),
/// for E = [`ISO_STEEL_MODULUS`]; the estimate of [`Params::mesh_displacement_scale`].
pub const ISO_MESH_STIFFNESS_PER_WIDTH: f64 = 20e9;

/// E (Pa): the Young's modulus of steel that ISO 6336's [`ISO_MESH_STIFFNESS_PER_WIDTH`] is for.
pub const ISO_STEEL_MODULUS: f64 = 206e9;

/// How many mesh displacement scales ([`Params::mesh_displacement_scale`]) the tolerance
/// length may reach at most ([`Params::tolerance_length`]): 10, so that the default pair's
/// (24.6 µm × 10 = 246 µm) stays above its full backlash of 100 µm.
pub const TOLERANCE_DISPLACEMENTS: f64 = 10.0;

/// The complete parameter set of the gear-pair model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Params {
    /// Driving gear.
    pub pinion: GearParams,
    /// Driven gear.
    pub gear: GearParams,
    /// Mesh data.
    pub mesh: MeshParams,
    /// Operating point.
    pub operating: OperatingParams,
    /// Lubricant.
    pub lubricant: LubricantParams,
    /// Fractal surface generation.
    pub surface: SurfaceParams,
    /// Model switches.
    pub model: ModelSwitches,
    /// Integrator settings.
    pub solver: SolverParams,
}

impl GearParams {
    fn default_for(teeth: u32, helix_deg: f64, cone_deg: f64, bore: f64) -> Self {
        Self {
            teeth,
            helix_angle: helix_deg.to_radians(),
            cone_angle: cone_deg.to_radians(),
            profile_shift: 0.0,
            mass: 0.0,
            inertia: 0.0,
            density: STEEL_DENSITY,
            bore_radius: bore,
            young_modulus: 206e9,
            poisson_ratio: 0.3,
            support_stiffness: [5e8, 5e8, 2e8],
            support_damping: [3e3, 3e3, 2e3],
            ra: 0.2e-6,
            fractal_dimension: 1.5,
            fractal_roughness: 1e-10,
        }
    }
}

impl Default for GearParams {
    fn default() -> Self {
        Self::default_for(32, 10.0, 4.0, 20e-3)
    }
}

impl Default for MeshParams {
    fn default() -> Self {
        Self {
            normal_module: 4e-3,
            normal_pressure_angle: 20f64.to_radians(),
            face_width: 30e-3,
            addendum_coefficient: 1.0,
            tip_clearance_coefficient: 0.25,
            backlash0: 50e-6,
            damping_ratio: 0.07,
            damping_in_contact_only: false,
            stiffness_model: StiffnessModel::PotentialEnergy,
            root_fillet: RootFillet::Straight,
            k_mean: 6e8,
            k_amp: [0.2, 0.05, 0.02],
            k_phase: [0.0; 3],
            ste_amplitude: 2e-6,
            ste_phase: 0.0,
            slices: 20,
            table_resolution: 4096,
        }
    }
}

impl Default for OperatingParams {
    fn default() -> Self {
        Self {
            speed: 2500.0 * std::f64::consts::PI / 30.0,
            drive_torque: 800.0,
            torque_fluctuation: 0.0,
            load_torque: 1250.0,
        }
    }
}

impl Default for LubricantParams {
    fn default() -> Self {
        Self {
            viscosity: 0.01,
            friction_limit: 0.1,
        }
    }
}

impl Default for SurfaceParams {
    fn default() -> Self {
        Self {
            calibrate_from_ra: true,
            cutoff_wavelength: 100e-6,
            seed: 0,
            contact_model: ContactModel::LineAverage,
        }
    }
}

impl Default for ModelSwitches {
    fn default() -> Self {
        Self {
            friction: true,
            roughness: true,
            translational_dofs: true,
            drive_mode: DriveMode::NominalSpeed,
        }
    }
}

impl Default for SolverParams {
    fn default() -> Self {
        Self {
            method: SolverMethod::Dopri5,
            rel_tol: 1e-7,
            abs_tol: 1e-11,
            max_step: 5e-5,
            fixed_step: 1e-6,
        }
    }
}

impl Default for Params {
    /// The project's default crossed-beveloid pair: 32/50 teeth (torque ratio 1250/800), m_n = 4 mm,
    /// α_n = 20°, β = ±10°, δ = 4°/6°, b = 30 mm, steel, at 2500 rpm, 800 N·m.
    fn default() -> Self {
        Self {
            pinion: GearParams::default_for(32, 10.0, 4.0, 20e-3),
            gear: GearParams::default_for(50, -10.0, -6.0, 30e-3),
            mesh: MeshParams::default(),
            operating: OperatingParams::default(),
            lubricant: LubricantParams::default(),
            surface: SurfaceParams::default(),
            model: ModelSwitches::default(),
            solver: SolverParams::default(),
        }
    }
}

impl Params {
    /// D (m): an estimate, from the parameters alone, of how far the mesh moves in contact:
    /// the static deflection F_n / k̄ under the larger of the two torques (F_n = T / (r cos α_n
    /// cos β) at the pinion's reference radius r; k̄ = `mesh.k_mean` for the harmonic stiffness,
    /// else [`ISO_MESH_STIFFNESS_PER_WIDTH`] × b × E/[`ISO_STEEL_MODULUS`], E the two moduli's
    /// harmonic mean), plus the STE amplitude e_a and, with roughness on, Ra_p + Ra_g. The
    /// default pair's: 22.2 µm + 2 µm + 0.4 µm = 24.6 µm (over the first 2 ms of its run the mean
    /// force over the mean stiffness is 23.6 µm, `tests/tolerance.rs`).
    pub fn mesh_displacement_scale(&self) -> f64 {
        let (p, g, m, o) = (&self.pinion, &self.gear, &self.mesh, &self.operating);
        let beta = p.helix_angle;
        let radius = p.reference_radius(m.normal_module);
        let ratio = p.teeth as f64 / g.teeth as f64;
        let torque =
            (o.drive_torque.abs() + o.torque_fluctuation.abs()).max(o.load_torque.abs() * ratio);
        let force = torque / (radius * libm::cos(m.normal_pressure_angle) * libm::cos(beta));
        let stiffness = match m.stiffness_model {
            StiffnessModel::Harmonic => m.k_mean,
            StiffnessModel::PotentialEnergy => {
                let e =
                    2.0 * p.young_modulus * g.young_modulus / (p.young_modulus + g.young_modulus);
                ISO_MESH_STIFFNESS_PER_WIDTH * m.face_width * e / ISO_STEEL_MODULUS
            }
        };
        let roughness = if self.model.roughness {
            p.ra + g.ra
        } else {
            0.0
        };
        force / stiffness + m.ste_amplitude.abs() + roughness
    }

    /// L_tol (m): the length that turns a relative tolerance into the absolute one on the
    /// displacements, abs_tol = rel_tol · L_tol, as the tolerance of `fmi2SetupExperiment` (and
    /// of `fmi3EnterInitializationMode`) sets them: the full backlash 2·b₀ (the rattle's
    /// travel), but at most [`TOLERANCE_DISPLACEMENTS`] × [`Params::mesh_displacement_scale`]
    /// (the elastic response, which a wide backlash in contact does not widen), whichever of
    /// the two is positive when one is 0; 0 when both are (a pair with nothing to move it).
    /// Exactly 1e-4 m for the default pair (2 × 50 µm, 246 µm the bound), so that
    /// abs_tol = 1e-11 m goes with rel_tol = 1e-7 there.
    pub fn tolerance_length(&self) -> f64 {
        let backlash = 2.0 * self.mesh.backlash0;
        let elastic = TOLERANCE_DISPLACEMENTS * self.mesh_displacement_scale();
        match (backlash > 0.0, elastic > 0.0) {
            (true, true) => backlash.min(elastic),
            (true, false) => backlash,
            (false, true) => elastic,
            (false, false) => 0.0,
        }
    }

    /// The default pair made a spur pair (β = δ = 0) with the harmonic stiffness and STE, no
    /// friction, no roughness and a constant driving torque: the setting of the single-DOF
    /// (Kahraman–Singh) and linear analytic limits, with the default's bodies (the masses and
    /// inertias of its helical pair, given explicitly: β = 0 would change those from the
    /// geometry) and bearings.
    pub fn spur_harmonic() -> Self {
        let mut p = Params::default();
        for g in [&mut p.pinion, &mut p.gear] {
            let body = g.body(&p.mesh);
            (g.mass, g.inertia) = (body.mass, body.inertia);
            g.helix_angle = 0.0;
            g.cone_angle = 0.0;
        }
        p.model.friction = false;
        p.model.roughness = false;
        p.mesh.stiffness_model = StiffnessModel::Harmonic;
        p.operating.torque_fluctuation = 0.0;
        p
    }
}

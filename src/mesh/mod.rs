//! The mesh excitation seen by the equations of motion: at mesh phase φ (mesh cycles) it gives
//! the mesh stiffness k(φ), the static transmission error e(φ) and its slope, the clearances of
//! the drive and coast flanks, and the tooth pairs in contact with their load shares and contact
//! data for friction.
//!
//! # The dead zone (issue 11)
//!
//! With x = V·q the relative displacement along the mesh normal and δ = x − e the dynamic
//! transmission error (e = e_h + e_r: the harmonic manufacturing error e_h, which moves the whole
//! tooth and so both flanks, plus the drive flanks' roughness e_r = z_p,d + z_g,d), each flank's
//! roughness enters once, on its own side:
//!
//! - drive contact when δ > b_d, with b_d = b₀ (the drive flanks' roughness is in e, not in b_d);
//! - coast contact when x − e_h < −b_c, i.e. δ < −(b_c + e_r), with the coast clearance
//!   b_c = b₀ + [max z_p,c − z_p,c] + [max z_g,c − z_g,c] carrying the coast flanks' roughness
//!   only;
//! - the elastic deflection that the stiffness multiplies is f = δ − b_d (drive), δ + b_c + e_r
//!   (coast), 0 in between ([`MeshSample::deflection`]).
//!
//! Sign conventions are the paper's: a positive drive-flank height delays the drive contact (e is a
//! transmission error), a positive coast-flank height closes the coast gap (fractal backlash). With
//! smooth flanks (e_r = 0, b_c = b₀) this is the symmetric backlash function f(δ, b₀) of
//! Kahraman & Singh.

mod harmonic;
mod table;

pub use harmonic::HarmonicMesh;
pub use table::{pair_spec, Cell, Evaluation, TabulatedMesh};

/// Largest number of tooth-pair slots carried per sample.
pub const MAX_PAIRS: usize = crate::stiffness::MAX_PAIRS;

/// Contact data of one tooth pair at one mesh phase.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PairSample {
    /// Share w_i = k_i/k of the mesh force carried by this pair (-).
    pub share: f64,
    /// Contact position s along the line of action from the pitch point (m; < 0 in approach).
    pub position: f64,
    /// Radius of curvature of the pinion flank at the contact ρ_p (m).
    pub rho_pinion: f64,
    /// Radius of curvature of the gear flank at the contact ρ_g (m).
    pub rho_gear: f64,
    /// Length of the pair's contact line ℓ_i (m).
    pub length: f64,
}

/// Everything the equations of motion need from the mesh at one phase.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshSample {
    /// Mesh stiffness k (N/m).
    pub stiffness: f64,
    /// Static transmission error e (m).
    pub ste: f64,
    /// de/dφ, slope of the STE per mesh cycle (m).
    pub ste_slope: f64,
    /// Coast-side clearance b_c (m): b₀ plus the coast flanks' roughness gaps (the half backlash
    /// of the harmonic model).
    pub backlash: f64,
    /// Drive-side clearance b_d (m): the δ above which the drive flanks are in contact.
    pub drive_clearance: f64,
    /// Drive flanks' roughness part e_r of `ste` (m), the part that does not move the coast flanks.
    pub roughness_ste: f64,
    /// Tooth pairs in contact (only the first `pairs_in_contact` are meaningful).
    pub pairs: [PairSample; MAX_PAIRS],
    /// Number of meaningful entries in `pairs` (0 when the mesh model carries no pair data).
    pub pairs_in_contact: usize,
}

impl Default for MeshSample {
    fn default() -> Self {
        Self {
            stiffness: 0.0,
            ste: 0.0,
            ste_slope: 0.0,
            backlash: 0.0,
            drive_clearance: 0.0,
            roughness_ste: 0.0,
            pairs: [PairSample::default(); MAX_PAIRS],
            pairs_in_contact: 0,
        }
    }
}

impl MeshSample {
    /// The scalar part of the sample (everything but the tooth pairs).
    #[inline]
    pub fn scalars(&self) -> MeshScalars {
        MeshScalars {
            stiffness: self.stiffness,
            ste: self.ste,
            ste_slope: self.ste_slope,
            backlash: self.backlash,
            drive_clearance: self.drive_clearance,
            roughness_ste: self.roughness_ste,
        }
    }

    /// A sample with the scalars `s` and no tooth pairs.
    #[inline]
    pub fn from_scalars(s: MeshScalars) -> Self {
        Self {
            stiffness: s.stiffness,
            ste: s.ste,
            ste_slope: s.ste_slope,
            backlash: s.backlash,
            drive_clearance: s.drive_clearance,
            roughness_ste: s.roughness_ste,
            ..Self::default()
        }
    }

    /// Drive threshold δ_d = b_d (m): drive contact for δ > δ_d.
    #[inline]
    pub fn drive_threshold(&self) -> f64 {
        self.scalars().drive_threshold()
    }

    /// Coast threshold δ_c = −(b_c + e_r) (m): coast contact for δ < δ_c.
    #[inline]
    pub fn coast_threshold(&self) -> f64 {
        self.scalars().coast_threshold()
    }

    /// Elastic mesh deflection f(δ) (m) that the stiffness multiplies: δ − δ_d above the drive
    /// threshold, δ − δ_c below the coast threshold, 0 in the dead zone between.
    #[inline]
    pub fn deflection(&self, delta: f64) -> f64 {
        self.scalars().deflection(delta)
    }
}

/// The scalar part of a [`MeshSample`]: what the equations of motion need from the mesh at one
/// phase besides the tooth pairs (a small value, cheap to pass in the right-hand side).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct MeshScalars {
    /// Mesh stiffness k (N/m).
    pub stiffness: f64,
    /// Static transmission error e (m).
    pub ste: f64,
    /// de/dφ, slope of the STE per mesh cycle (m).
    pub ste_slope: f64,
    /// Coast-side clearance b_c (m).
    pub backlash: f64,
    /// Drive-side clearance b_d (m).
    pub drive_clearance: f64,
    /// Drive flanks' roughness part e_r of `ste` (m).
    pub roughness_ste: f64,
}

impl MeshScalars {
    /// Drive threshold δ_d = b_d (m): drive contact for δ > δ_d.
    #[inline]
    pub fn drive_threshold(&self) -> f64 {
        self.drive_clearance
    }

    /// Coast threshold δ_c = −(b_c + e_r) (m): coast contact for δ < δ_c.
    #[inline]
    pub fn coast_threshold(&self) -> f64 {
        -(self.backlash + self.roughness_ste)
    }

    /// Elastic mesh deflection f(δ) (m), as [`MeshSample::deflection`].
    #[inline]
    pub fn deflection(&self, delta: f64) -> f64 {
        let (d, c) = (self.drive_threshold(), self.coast_threshold());
        if delta > d {
            delta - d
        } else if delta < c {
            delta - c
        } else {
            0.0
        }
    }
}

/// A source of mesh excitation over the mesh phase φ (periodic with period 1).
#[derive(Debug, Clone)]
pub enum MeshExcitation {
    /// Harmonic stiffness and STE, fixed backlash (the classic literature's model).
    Harmonic(HarmonicMesh),
    /// Tabulated from the beveloid geometry: potential-energy (or harmonic) stiffness, fractal
    /// STE and backlash, tooth-pair contact data.
    Tabulated(Box<TabulatedMesh>),
}

impl MeshExcitation {
    /// Samples the mesh at phase φ (any real; periodic).
    #[inline]
    pub fn sample(&self, phase: f64) -> MeshSample {
        match self {
            MeshExcitation::Harmonic(h) => h.sample(phase),
            MeshExcitation::Tabulated(t) => t.sample(phase),
        }
    }

    /// The scalar part of [`MeshExcitation::sample`] at phase φ (the same bits), with the table
    /// cell of φ for the tooth pairs ([`TabulatedMesh::for_each_pair`]; None for the harmonic
    /// mesh, which carries no pairs).
    #[inline]
    pub fn scalars(&self, phase: f64) -> (MeshScalars, Option<Cell>) {
        match self {
            MeshExcitation::Harmonic(h) => (h.scalars(phase), None),
            MeshExcitation::Tabulated(t) => {
                let cell = t.cell(phase);
                (t.scalars(phase, cell), Some(cell))
            }
        }
    }

    /// d/dφ of the scalars of [`MeshExcitation::scalars`] at phase φ in `cell` (the cell
    /// [`MeshExcitation::scalars`] gave; None for the harmonic mesh): the exact derivative of
    /// what the right-hand side evaluates ([`HarmonicMesh::scalar_slopes`],
    /// [`TabulatedMesh::scalar_slopes`]).
    pub fn scalar_slopes(&self, phase: f64, cell: Option<Cell>) -> MeshScalars {
        match (self, cell) {
            (MeshExcitation::Tabulated(t), Some(cell)) => t.scalar_slopes(phase, cell),
            (MeshExcitation::Tabulated(t), None) => t.scalar_slopes(phase, t.cell(phase)),
            (MeshExcitation::Harmonic(h), _) => h.scalar_slopes(phase),
        }
    }

    /// Mean mesh stiffness k̄ over one cycle (N/m).
    pub fn mean_stiffness(&self) -> f64 {
        match self {
            MeshExcitation::Harmonic(h) => h.k_mean,
            MeshExcitation::Tabulated(t) => t.mean_stiffness(),
        }
    }
}

/// Why the mesh excitation of a parameter set cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MeshError {
    /// The gear geometry (and its stiffness table) refuses the pair.
    #[error(transparent)]
    Geometry(#[from] crate::geometry::GeometryError),
    /// A flank profile cannot be built.
    #[error(transparent)]
    Surface(#[from] crate::surface::SurfaceError),
}

/// Builds the mesh excitation of a validated parameter set: the pure harmonic model when neither
/// the potential-energy stiffness, the roughness nor the friction needs the gear geometry,
/// otherwise the table built from the geometry.
pub fn build(params: &crate::params::Params) -> Result<MeshExcitation, MeshError> {
    let m = &params.mesh;
    let harmonic = HarmonicMesh::from_params(params);
    let needs_geometry = m.stiffness_model == crate::params::StiffnessModel::PotentialEnergy
        || params.model.roughness
        || params.model.friction;
    if needs_geometry {
        Ok(MeshExcitation::Tabulated(Box::new(TabulatedMesh::build(
            params, harmonic,
        )?)))
    } else {
        Ok(MeshExcitation::Harmonic(harmonic))
    }
}

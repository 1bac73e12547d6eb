//! The model's switches with more than two settings, as Rust enums. Integers appear only at the
//! FMI boundary: each option's FMI variable holds its [`ModelOption::code`] (1, 2, …, in the
//! order of [`ModelOption::ALL`]), and the parameter set's serialized form (FMU states) keeps
//! those codes ([`code_serde`]).

pub use crate::geometry::RootFillet;

/// A model option whose FMI variable is an integer code.
pub trait ModelOption: Copy + PartialEq + Sized + 'static {
    /// Every setting, in code order: the first has code 1.
    const ALL: &'static [Self];

    /// The FMI variable's integer code of this setting.
    fn code(self) -> i32 {
        let index = Self::ALL.iter().position(|o| *o == self).unwrap_or(0);
        index as i32 + 1
    }

    /// The setting with `code`, if there is one.
    fn from_code(code: i32) -> Option<Self> {
        let index = usize::try_from(code.checked_sub(1)?).ok()?;
        Self::ALL.get(index).copied()
    }

    /// The largest code.
    fn max_code() -> i32 {
        Self::ALL.len() as i32
    }
}

/// Mesh stiffness k(t) and static transmission error e(t) of the dynamics (`mesh.stiffness_model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum StiffnessModel {
    /// Potential-energy slice method over the face width, tabulated over the mesh cycle (1).
    #[default]
    PotentialEnergy,
    /// Harmonic series k(t) = k_m(1 − Σ k_j cos(jω_m t)) with a harmonic STE (2).
    Harmonic,
}

impl ModelOption for StiffnessModel {
    const ALL: &'static [Self] = &[Self::PotentialEnergy, Self::Harmonic];
}

impl ModelOption for RootFillet {
    const ALL: &'static [Self] = &[Self::Straight, Self::Trochoid];
}

/// How the flank heights at the contacts combine into the roughness STE e_r and the coast
/// clearance b_c (`surface.contact_model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ContactModel {
    /// Stiffness-weighted mean over every contact line of the face width (1).
    #[default]
    LineAverage,
    /// The paper's e_n = Z_p(x) + Z_g(x): one W–M value per flank at the mid-face contact
    /// point of each tooth pair, pairs combined by pair stiffness (2).
    Pointwise,
}

impl ModelOption for ContactModel {
    const ALL: &'static [Self] = &[Self::LineAverage, Self::Pointwise];
}

/// What sets the mesh phase and the speeds (`model.drive_mode`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DriveMode {
    /// The pinion turns at the nominal speed; the torsional coordinates are vibratory (1).
    #[default]
    NominalSpeed,
    /// The speeds follow from the torques and inertias; the mesh phase from the pinion angle (2).
    Drivetrain,
}

impl ModelOption for DriveMode {
    const ALL: &'static [Self] = &[Self::NominalSpeed, Self::Drivetrain];
}

/// The integrator (`solver.method`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SolverMethod {
    /// Adaptive Dormand–Prince 5(4) with dense output (1).
    #[default]
    Dopri5,
    /// Fixed-step classical fourth-order Runge–Kutta (2).
    Rk4,
}

impl ModelOption for SolverMethod {
    const ALL: &'static [Self] = &[Self::Dopri5, Self::Rk4];
}

/// `#[serde(with = "code_serde")]`: a [`ModelOption`] as its integer code, so that serialized
/// parameter sets keep the FMI variables' form.
pub mod code_serde {
    use super::ModelOption;
    use serde::{de::Error, Deserialize, Deserializer, Serializer};

    /// Writes the option's code.
    pub fn serialize<T: ModelOption, S: Serializer>(o: &T, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_i32(o.code())
    }

    /// Reads a code; one that names no setting is an error.
    pub fn deserialize<'de, T: ModelOption, D: Deserializer<'de>>(d: D) -> Result<T, D::Error> {
        let code = i32::deserialize(d)?;
        T::from_code(code).ok_or_else(|| {
            D::Error::custom(format!("option code {code} outside 1..={}", T::max_code()))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn round_trip<T: ModelOption + std::fmt::Debug>() {
        for (i, o) in T::ALL.iter().enumerate() {
            assert_eq!(o.code(), i as i32 + 1);
            assert_eq!(T::from_code(o.code()), Some(*o));
        }
        for bad in [0, -1, T::max_code() + 1, i32::MIN, i32::MAX] {
            assert_eq!(T::from_code(bad), None, "{bad}");
        }
    }

    #[test]
    fn codes_round_trip_and_outside_codes_name_nothing() {
        round_trip::<StiffnessModel>();
        round_trip::<RootFillet>();
        round_trip::<ContactModel>();
        round_trip::<DriveMode>();
        round_trip::<SolverMethod>();
    }
}

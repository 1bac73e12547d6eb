//! Physical units of the model's variables, with their SI base-unit exponents and display units.

/// A unit of a model variable (always SI; display units are offered for convenience).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Unit {
    /// Dimensionless (1).
    One,
    /// Metre (m).
    Metre,
    /// Radian (rad).
    Radian,
    /// Radian per second (rad/s).
    RadianPerSecond,
    /// Metre per second (m/s).
    MetrePerSecond,
    /// Second (s).
    Second,
    /// Kilogram (kg).
    Kilogram,
    /// Kilogram square metre (kg.m2).
    KilogramSquareMetre,
    /// Newton (N).
    Newton,
    /// Newton metre (N.m).
    NewtonMetre,
    /// Newton per metre (N/m).
    NewtonPerMetre,
    /// Newton second per metre (N.s/m).
    NewtonSecondPerMetre,
    /// Pascal (Pa).
    Pascal,
    /// Pascal second (Pa.s).
    PascalSecond,
    /// Kilogram per cubic metre (kg/m3).
    KilogramPerCubicMetre,
    /// Watt (W).
    Watt,
    /// Newton metre second per radian (N.m.s/rad): a torque per speed (controller gain).
    NewtonMetreSecondPerRadian,
    /// Newton metre per radian (N.m/rad): a torque per angle (integral gain, torsional stiffness).
    NewtonMetrePerRadian,
    /// Metre per second squared (m/s2): a translational acceleration.
    MetrePerSecondSquared,
    /// Radian per second squared (rad/s2): an angular acceleration.
    RadianPerSecondSquared,
    /// Newton metre per second (N.m/s): a torque rate.
    NewtonMetrePerSecond,
}

/// A display unit: display value = factor · SI value + offset.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DisplayUnit {
    /// Name of the display unit as written in the XML (e.g. "rpm").
    pub name: &'static str,
    /// Factor from the SI value to the display value.
    pub factor: f64,
    /// Offset added after the factor.
    pub offset: f64,
}

const fn display(name: &'static str, factor: f64) -> DisplayUnit {
    DisplayUnit {
        name,
        factor,
        offset: 0.0,
    }
}

impl Unit {
    /// Every unit, in a fixed order (used for the XML unit definitions).
    pub const ALL: [Unit; 21] = [
        Unit::One,
        Unit::Metre,
        Unit::Radian,
        Unit::RadianPerSecond,
        Unit::MetrePerSecond,
        Unit::Second,
        Unit::Kilogram,
        Unit::KilogramSquareMetre,
        Unit::Newton,
        Unit::NewtonMetre,
        Unit::NewtonPerMetre,
        Unit::NewtonSecondPerMetre,
        Unit::Pascal,
        Unit::PascalSecond,
        Unit::KilogramPerCubicMetre,
        Unit::Watt,
        Unit::NewtonMetreSecondPerRadian,
        Unit::NewtonMetrePerRadian,
        Unit::MetrePerSecondSquared,
        Unit::RadianPerSecondSquared,
        Unit::NewtonMetrePerSecond,
    ];

    /// The unit's name in the FMI XML (FMI convention: "." for products, "/" for quotients).
    pub fn name(self) -> &'static str {
        match self {
            Unit::One => "1",
            Unit::Metre => "m",
            Unit::Radian => "rad",
            Unit::RadianPerSecond => "rad/s",
            Unit::MetrePerSecond => "m/s",
            Unit::Second => "s",
            Unit::Kilogram => "kg",
            Unit::KilogramSquareMetre => "kg.m2",
            Unit::Newton => "N",
            Unit::NewtonMetre => "N.m",
            Unit::NewtonPerMetre => "N/m",
            Unit::NewtonSecondPerMetre => "N.s/m",
            Unit::Pascal => "Pa",
            Unit::PascalSecond => "Pa.s",
            Unit::KilogramPerCubicMetre => "kg/m3",
            Unit::Watt => "W",
            Unit::NewtonMetreSecondPerRadian => "N.m.s/rad",
            Unit::NewtonMetrePerRadian => "N.m/rad",
            Unit::MetrePerSecondSquared => "m/s2",
            Unit::RadianPerSecondSquared => "rad/s2",
            Unit::NewtonMetrePerSecond => "N.m/s",
        }
    }

    /// Exponents of the SI base units [kg, m, s, A, K, mol, cd, rad].
    pub fn base_exponents(self) -> [i32; 8] {
        match self {
            Unit::One => [0; 8],
            Unit::Metre => [0, 1, 0, 0, 0, 0, 0, 0],
            Unit::Radian => [0, 0, 0, 0, 0, 0, 0, 1],
            Unit::RadianPerSecond => [0, 0, -1, 0, 0, 0, 0, 1],
            Unit::MetrePerSecond => [0, 1, -1, 0, 0, 0, 0, 0],
            Unit::Second => [0, 0, 1, 0, 0, 0, 0, 0],
            Unit::Kilogram => [1, 0, 0, 0, 0, 0, 0, 0],
            Unit::KilogramSquareMetre => [1, 2, 0, 0, 0, 0, 0, 0],
            Unit::Newton => [1, 1, -2, 0, 0, 0, 0, 0],
            Unit::NewtonMetre => [1, 2, -2, 0, 0, 0, 0, 0],
            Unit::NewtonPerMetre => [1, 0, -2, 0, 0, 0, 0, 0],
            Unit::NewtonSecondPerMetre => [1, 0, -1, 0, 0, 0, 0, 0],
            Unit::Pascal => [1, -1, -2, 0, 0, 0, 0, 0],
            Unit::PascalSecond => [1, -1, -1, 0, 0, 0, 0, 0],
            Unit::KilogramPerCubicMetre => [1, -3, 0, 0, 0, 0, 0, 0],
            Unit::Watt => [1, 2, -3, 0, 0, 0, 0, 0],
            Unit::NewtonMetreSecondPerRadian => [1, 2, -1, 0, 0, 0, 0, -1],
            Unit::NewtonMetrePerRadian => [1, 2, -2, 0, 0, 0, 0, -1],
            Unit::MetrePerSecondSquared => [0, 1, -2, 0, 0, 0, 0, 0],
            Unit::RadianPerSecondSquared => [0, 0, -2, 0, 0, 0, 0, 1],
            Unit::NewtonMetrePerSecond => [1, 2, -3, 0, 0, 0, 0, 0],
        }
    }

    /// Display units offered for this unit.
    pub fn display_units(self) -> &'static [DisplayUnit] {
        const MM: DisplayUnit = display("mm", 1e3);
        const UM: DisplayUnit = display("um", 1e6);
        const DEG: DisplayUnit = display("deg", 180.0 / std::f64::consts::PI);
        const RPM: DisplayUnit = display("rpm", 30.0 / std::f64::consts::PI);
        // N/m shown per micrometre (N/(mm.um) would be a stiffness per face width, N/m2).
        const N_PER_UM: DisplayUnit = display("N/um", 1e-6);
        const MPA: DisplayUnit = display("MPa", 1e-6);
        const GPA: DisplayUnit = display("GPa", 1e-9);
        const MPA_S: DisplayUnit = display("mPa.s", 1e3);
        const KW: DisplayUnit = display("kW", 1e-3);
        match self {
            Unit::Metre => &[MM, UM],
            Unit::Radian => &[DEG],
            Unit::RadianPerSecond => &[RPM],
            Unit::NewtonPerMetre => &[N_PER_UM],
            Unit::Pascal => &[MPA, GPA],
            Unit::PascalSecond => &[MPA_S],
            Unit::Watt => &[KW],
            _ => &[],
        }
    }
}

//! Table-entry macros for models whose variables are all Real (the drivetrain FMUs): a
//! parameter or input stored in a field of the parameter set, and an output read from a field
//! of the outputs. `$p`/`$o` name the parameter-set and output types.

/// A Real parameter or input: `real_param!(P, O, Parameter|Input, "name", Unit, display,
/// bounds, "description", field.path)`.
#[macro_export]
macro_rules! real_param {
    ($p:ty, $o:ty, $cau:ident, $name:expr, $unit:ident, $disp:expr, $bounds:expr, $desc:expr, $($f:tt)+) => {
        $crate::variables::Variable::<$p, $o> {
            name: $name,
            description: $desc,
            ty: $crate::variables::VarType::Real,
            causality: $crate::variables::Causality::$cau,
            unit: $crate::variables::Unit::$unit,
            display_unit: $disp,
            access: $crate::variables::Access::Param {
                get: |p: &$p| p.$($f)+,
                set: |p: &mut $p, v: f64| p.$($f)+ = v,
                bounds: $bounds,
            },
        }
    };
}

/// A Real output: `real_output!(P, O, "name", Unit, display, "description", field.path)` for
/// a function of the state alone, `real_output!(P, O, feeds [inputs...], "name", ...)` for one
/// computed with those inputs ([`Feedthrough::on`](crate::variables::Feedthrough::on)),
/// `real_output!(P, O, only [inputs...], "name", ...)` for one of those inputs alone
/// ([`Feedthrough::inputs_only`](crate::variables::Feedthrough::inputs_only)).
#[macro_export]
macro_rules! real_output {
    (@feedthrough $feedthrough:expr, $p:ty, $o:ty, $name:expr, $unit:ident, $disp:expr, $desc:expr, $($f:tt)+) => {
        $crate::variables::Variable::<$p, $o> {
            name: $name,
            description: $desc,
            ty: $crate::variables::VarType::Real,
            causality: $crate::variables::Causality::Output,
            unit: $crate::variables::Unit::$unit,
            display_unit: $disp,
            access: $crate::variables::Access::Output {
                get: |o: &$o| o.$($f)+,
                feedthrough: $feedthrough,
            },
        }
    };
    ($p:ty, $o:ty, feeds [$($input:literal),*], $($rest:tt)+) => {
        real_output!(@feedthrough $crate::variables::Feedthrough::on(&[$($input),*]), $p, $o, $($rest)+)
    };
    ($p:ty, $o:ty, only [$($input:literal),*], $($rest:tt)+) => {
        real_output!(@feedthrough $crate::variables::Feedthrough::inputs_only(&[$($input),*]), $p, $o, $($rest)+)
    };
    ($p:ty, $o:ty, $name:expr, $unit:ident, $disp:expr, $desc:expr, $($f:tt)+) => {
        real_output!($p, $o, feeds [], $name, $unit, $disp, $desc, $($f)+)
    };
}

/// A local variable computed by the model (causality local, Real): `local_var!(P, O, "name",
/// Unit, "description", access)` with an [`Access::State`](crate::variables::Access::State),
/// [`Access::Derivative`](crate::variables::Access::Derivative) or
/// [`Access::EventIndicator`](crate::variables::Access::EventIndicator).
#[macro_export]
macro_rules! local_var {
    ($p:ty, $o:ty, $name:expr, $unit:ident, $desc:expr, $access:expr) => {
        $crate::variables::Variable::<$p, $o> {
            name: $name,
            description: $desc,
            ty: $crate::variables::VarType::Real,
            causality: $crate::variables::Causality::Local,
            unit: $crate::variables::Unit::$unit,
            display_unit: None,
            access: $access,
        }
    };
}

//! `modelDescription.xml` of either standard, generated from the variable table with `quick-xml`
//! by one writer: the same units, start values, bounds, categories, default experiment and
//! dependency graph ([`ModelStructure`]), rendered as FMI 2.0 (`ScalarVariable` + type child,
//! `guid`, 1-based indices) or FMI 3.0 (`Float64`/`Int32`/`Boolean` elements, the independent
//! variable `time`, `instantiationToken`, value references, units and nominals through
//! `<TypeDefinitions>` and `declaredType` ([`Float64Type`]); [`crate::fmi3::model_description`]).
//!
//! Numbers are written locale-free in their shortest form that parses back to the same f64
//! ([`format_real`]). The GUID is a hash of the document written without it, so it changes
//! exactly when the interface does.

use super::logger::CATEGORIES;
use super::{FmuModel, Standard};
use crate::fmi::variables::{
    event_indicator_count, Access, Causality, DependencyKind, Depends, Unit, VarType, Variable,
};
use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use std::io;

/// The shortest decimal form of `v` that parses back to exactly `v`: plain (`0.2`) or with an
/// exponent (`1e-11`), whichever is shorter. Non-finite values use the XML Schema spelling.
pub fn format_real(v: f64) -> String {
    if v.is_nan() {
        return "NaN".into();
    }
    if v.is_infinite() {
        return if v > 0.0 { "INF" } else { "-INF" }.into();
    }
    let plain = format!("{v}");
    let exp = format!("{v:e}");
    if exp.len() < plain.len() {
        exp
    } else {
        plain
    }
}

/// `fixed` for parameters, `continuous` for Real inputs, outputs and locals, `discrete`
/// otherwise.
pub fn variability<P, O>(var: &Variable<P, O>) -> &'static str {
    match (var.causality, var.ty) {
        (Causality::Parameter | Causality::CalculatedParameter, _) => "fixed",
        (_, VarType::Real) => "continuous",
        _ => "discrete",
    }
}

/// The causality attribute.
pub fn causality<P, O>(var: &Variable<P, O>) -> &'static str {
    match var.causality {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

/// A value of the variable's type as written in the XML.
pub fn format_value<P, O>(var: &Variable<P, O>, v: f64) -> String {
    match var.ty {
        VarType::Real => format_real(v),
        VarType::Integer => format!("{}", v as i64),
        VarType::Boolean => if v != 0.0 { "true" } else { "false" }.into(),
    }
}

/// The start value (parameters and inputs, from `Params::default()`); outputs have none.
pub fn start_value<M: FmuModel>(var: &Variable<M::Params, M::Outputs>) -> Option<String> {
    match var.access {
        Access::Param { get, .. } => Some(format_value(var, get(&M::Params::default()))),
        _ => None,
    }
}

/// The model description with its GUID, as committed under `model_description/` (without
/// `generationDateAndTime`, so that it changes only with the interface).
pub fn model_description<M: FmuModel>() -> String {
    model_description_in::<M>(Standard::Fmi2)
}

/// [`model_description`] of `standard`.
pub fn model_description_in<M: FmuModel>(standard: Standard) -> String {
    render::<M>(standard, M::guid(), None)
}

/// The model description as packed into the `.fmu`: [`model_description`] with
/// `generationDateAndTime` from `SOURCE_DATE_EPOCH` (seconds since 1970, UTC; the packer's
/// callers set it from the commit, so a rebuild gives the same FMU). Without the variable, or
/// with an unreadable one, the attribute is left out.
pub fn packed_model_description<M: FmuModel>() -> String {
    packed_model_description_in::<M>(Standard::Fmi2)
}

/// [`packed_model_description`] of `standard`.
pub fn packed_model_description_in<M: FmuModel>(standard: Standard) -> String {
    let epoch = std::env::var("SOURCE_DATE_EPOCH")
        .ok()
        .and_then(|s| s.trim().parse::<i64>().ok());
    render::<M>(standard, M::guid(), epoch.map(xml_date_time).as_deref())
}

/// `xs:dateTime` in UTC (`2026-12-16T03:00:00Z`) of a Unix time.
pub fn xml_date_time(unix_seconds: i64) -> String {
    let (days, secs) = (
        unix_seconds.div_euclid(86_400),
        unix_seconds.rem_euclid(86_400),
    );
    // Civil date from days since 1970-01-01 (proleptic Gregorian; Howard Hinnant's algorithm).
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}Z",
        secs / 3600,
        secs / 60 % 60,
        secs % 60
    )
}

/// The FMU's `version` attribute: the crate's version.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
/// The `author` attribute.
pub const AUTHOR: &str = "the beveloid-gear-fmu developers";
/// The `copyright` attribute.
pub const COPYRIGHT: &str = "Copyright 2026 the beveloid-gear-fmu developers";
/// The `license` attribute (the crate's licence, SPDX).
pub const LICENSE: &str = "MIT OR Apache-2.0";

/// The `guid` attribute of a model description, evaluated at compile time: [`fmu_guid!`](crate::fmu_guid)
/// reads it from the committed `modelDescription.xml` beside the model's code
/// (`include_str!`), so the GUID an FMU checks in `fmi2Instantiate` (and `fmi3Instantiate...`)
/// is a constant of the binary, never recomputed under the importer's floating-point
/// environment (rendering the description under another rounding mode gave other start values,
/// so another hash). A document without a `guid="{...}"` of 38 characters does not compile.
pub const fn guid_in(xml: &str) -> &str {
    const KEY: &[u8] = b" guid=\"";
    let b = xml.as_bytes();
    let mut i = 0;
    while i + KEY.len() + 39 <= b.len() {
        let mut j = 0;
        while j < KEY.len() && b[i + j] == KEY[j] {
            j += 1;
        }
        if j == KEY.len() {
            let (_, rest) = b.split_at(i + KEY.len());
            let (guid, after) = rest.split_at(38);
            assert!(
                guid[0] == b'{' && guid[37] == b'}' && after[0] == b'"',
                "the guid attribute is not 8-4-4-4-12 hex digits in braces"
            );
            return match std::str::from_utf8(guid) {
                Ok(s) => s,
                Err(_) => panic!("the guid attribute is not ASCII"),
            };
        }
        i += 1;
    }
    panic!("the model description has no guid attribute")
}

/// [`FmuModel::guid`] and [`FmuModel::tag`] of a model as constants read from its committed
/// model description ([`guid_in`], [`tag_of_guid`]): `fmu_guid!(include_str!("modelDescription.xml"));`
/// inside the impl. After an interface change `UPDATE_MODEL_DESCRIPTION=1 cargo test --test
/// model_description --test fmi3_model_description` commits the new description with its new
/// GUID ([`regenerated_model_description`]), and the next build compiles that GUID in.
#[macro_export]
macro_rules! fmu_guid {
    ($xml:expr) => {
        fn guid() -> &'static str {
            const GUID: &str = $crate::fmi::model_description::guid_in($xml);
            GUID
        }
        fn tag() -> u64 {
            const TAG: u64 = $crate::fmi::model_description::tag_of_guid(
                $crate::fmi::model_description::guid_in($xml),
            );
            TAG
        }
    };
}

/// The tag of model `M`'s instances and FMU states ([`FmuModel::tag`]): FNV-1a-64 of its GUID,
/// never 0.
pub fn tag_of<M: FmuModel>() -> u64 {
    tag_of_guid(M::guid())
}

/// FNV-1a-64 of `guid` ([`crate::framing::fnv1a`] as a `const fn`), never 0.
pub const fn tag_of_guid(guid: &str) -> u64 {
    let b = guid.as_bytes();
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut i = 0;
    while i < b.len() {
        h ^= b[i] as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
        i += 1;
    }
    if h == 0 {
        1
    } else {
        h
    }
}

/// The model description with the GUID its contents hash to now ([`guid_of`]): what
/// `UPDATE_MODEL_DESCRIPTION=1` commits after an interface change. It equals
/// [`model_description`] exactly when the GUID compiled in ([`FmuModel::guid`], read from the
/// committed file) is current.
pub fn regenerated_model_description<M: FmuModel>() -> String {
    regenerated_model_description_in::<M>(Standard::Fmi2)
}

/// [`regenerated_model_description`] of `standard` (the FMI 3.0 `instantiationToken` is the
/// FMI 2.0 GUID: both documents describe the same variable table).
pub fn regenerated_model_description_in<M: FmuModel>(standard: Standard) -> String {
    render::<M>(standard, &guid_of::<M>(), None)
}

/// The GUID: FNV-1a-128 of the model description written with an empty GUID, as
/// `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`.
pub fn guid_of<M: FmuModel>() -> String {
    let mut h: u128 = 0x6c62_272e_07bb_0142_62b8_2175_6295_c58d;
    for &b in render::<M>(Standard::Fmi2, "", None).as_bytes() {
        h ^= b as u128;
        h = h.wrapping_mul(0x0000_0000_0100_0000_0000_0000_0000_013b);
    }
    let x = format!("{h:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &x[..8],
        &x[8..12],
        &x[12..16],
        &x[16..20],
        &x[20..]
    )
}

/// The units used by Real variables (dimensionless ones carry no unit), in [`Unit::ALL`] order;
/// in FMI 3.0 also `s`, the unit of `time`.
fn used_units<P, O>(standard: Standard, vars: &[Variable<P, O>]) -> Vec<Unit> {
    let time = |u: Unit| standard == Standard::Fmi3 && u == Unit::Second;
    Unit::ALL
        .into_iter()
        .filter(|&u| {
            u != Unit::One && (time(u) || vars.iter().any(|v| v.ty == VarType::Real && v.unit == u))
        })
        .collect()
}

fn render<M: FmuModel>(standard: Standard, token: &str, generated: Option<&str>) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    write_document::<M>(&mut w, standard, token, generated).expect("writing to a Vec cannot fail");
    let mut xml = String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8");
    xml.push('\n');
    xml
}

/// The capability flags of `<ModelExchange>` and `<CoSimulation>` (after `modelIdentifier`) in
/// each standard's words: the same FMU (FMU states, variable steps, no intermediate update or
/// event mode) described twice; `derivatives`: the model provides exact directional (and, in
/// FMI 3.0, adjoint) derivatives ([`FmuModel::PROVIDES_DERIVATIVES`]). Each interface's list
/// is the flags the standard's two interfaces share before (`head`) and after (`tail`) its own.
fn interfaces(standard: Standard, derivatives: bool) -> [Vec<(&'static str, &'static str)>; 2] {
    type Flags = &'static [(&'static str, &'static str)];
    let (head, me, cs, tail): (Flags, Flags, Flags, Flags) = match standard {
        Standard::Fmi2 => (
            &[("needsExecutionTool", "false")],
            &[("completedIntegratorStepNotNeeded", "true")],
            &[
                ("canHandleVariableCommunicationStepSize", "true"),
                ("canInterpolateInputs", "false"),
                ("maxOutputDerivativeOrder", "0"),
                ("canRunAsynchronuously", "false"),
            ],
            &[
                ("canBeInstantiatedOnlyOncePerProcess", "false"),
                ("canNotUseMemoryManagementFunctions", "true"),
                ("canGetAndSetFMUstate", "true"),
                ("canSerializeFMUstate", "true"),
                ("providesDirectionalDerivative", "false"),
            ],
        ),
        Standard::Fmi3 => (
            &[
                ("needsExecutionTool", "false"),
                ("canBeInstantiatedOnlyOncePerProcess", "false"),
                ("canGetAndSetFMUState", "true"),
                ("canSerializeFMUState", "true"),
                ("providesDirectionalDerivatives", "false"),
                ("providesAdjointDerivatives", "false"),
                ("providesPerElementDependencies", "false"),
            ],
            &[("needsCompletedIntegratorStep", "false")],
            &[
                ("canHandleVariableCommunicationStepSize", "true"),
                ("maxOutputDerivativeOrder", "0"),
                ("providesIntermediateUpdate", "false"),
                ("mightReturnEarlyFromDoStep", "false"),
                ("canReturnEarlyAfterIntermediateUpdate", "false"),
                ("hasEventMode", "false"),
            ],
            &[("providesEvaluateDiscreteStates", "false")],
        ),
    };
    let derivative_flags = [
        "providesDirectionalDerivative",
        "providesDirectionalDerivatives",
        "providesAdjointDerivatives",
    ];
    let mut flags = [me, cs].map(|own| [head, own, tail].concat());
    for (name, value) in flags.iter_mut().flatten() {
        if derivatives && derivative_flags.contains(name) {
            *value = "true";
        }
    }
    flags
}

fn write_document<M: FmuModel>(
    w: &mut Writer<Vec<u8>>,
    standard: Standard,
    token: &str,
    generated: Option<&str>,
) -> io::Result<()> {
    let info = M::info();
    let vars = M::variables();
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let (version, token_name) = match standard {
        Standard::Fmi2 => ("2.0", "guid"),
        Standard::Fmi3 => ("3.0", "instantiationToken"),
    };
    let mut attrs = vec![
        ("fmiVersion", version),
        ("modelName", info.model_name),
        (token_name, token),
        ("description", info.description),
        ("author", AUTHOR),
        ("version", VERSION),
        ("copyright", COPYRIGHT),
        ("license", LICENSE),
        ("generationTool", info.generation_tool),
    ];
    if let Some(date) = generated {
        attrs.push(("generationDateAndTime", date));
    }
    attrs.push(("variableNamingConvention", "structured"));
    let indicators = event_indicator_count(vars).to_string();
    if standard == Standard::Fmi2 {
        attrs.push(("numberOfEventIndicators", &indicators));
    }
    w.create_element("fmiModelDescription")
        .with_attributes(attrs)
        .write_inner_content(|w| {
            let [exchange, cosimulation] = interfaces(standard, M::PROVIDES_DERIVATIVES);
            for (element, flags) in [("ModelExchange", exchange), ("CoSimulation", cosimulation)] {
                w.create_element(element)
                    .with_attribute(("modelIdentifier", info.model_identifier))
                    .with_attributes(flags.iter().copied())
                    .write_empty()?;
            }
            write_units(w, &used_units(standard, vars))?;
            if standard == Standard::Fmi3 {
                write_types(w, &float64_types(vars))?;
            }
            w.create_element("LogCategories").write_inner_content(|w| {
                for (category, name) in CATEGORIES {
                    let description = category.description(standard);
                    w.create_element("Category")
                        .with_attributes([("name", name), ("description", description.as_str())])
                        .write_empty()?;
                }
                Ok(())
            })?;
            let e = info.default_experiment;
            w.create_element("DefaultExperiment")
                .with_attributes([
                    ("startTime", format_real(e.start_time).as_str()),
                    ("stopTime", &format_real(e.stop_time)),
                    ("tolerance", &format_real(e.tolerance)),
                    ("stepSize", &format_real(e.step_size)),
                ])
                .write_empty()?;
            w.create_element("ModelVariables")
                .write_inner_content(|w| {
                    if standard == Standard::Fmi3 {
                        w.create_element("Float64")
                            .with_attributes([
                                ("name", "time"),
                                ("valueReference", vars.len().to_string().as_str()),
                                ("description", "Simulation time"),
                                ("causality", "independent"),
                                ("variability", "continuous"),
                                ("declaredType", TIME_TYPE.name().as_str()),
                            ])
                            .write_empty()?;
                    }
                    for (vr, var) in vars.iter().enumerate() {
                        write_variable::<M>(w, standard, vr, var)?;
                    }
                    Ok(())
                })?;
            write_structure(w, standard, &ModelStructure::of_model::<M>())
        })?;
    Ok(())
}

/// `<UnitDefinitions>`: each unit with its SI base-unit exponents and display units (the same
/// element in FMI 2.0 and 3.0).
fn write_units(w: &mut Writer<Vec<u8>>, units: &[Unit]) -> io::Result<()> {
    const BASE: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];
    w.create_element("UnitDefinitions")
        .write_inner_content(|w| {
            for &unit in units {
                w.create_element("Unit")
                    .with_attribute(("name", unit.name()))
                    .write_inner_content(|w| {
                        let exps: Vec<(&str, String)> = BASE
                            .iter()
                            .zip(unit.base_exponents())
                            .filter(|(_, e)| *e != 0)
                            .map(|(b, e)| (*b, e.to_string()))
                            .collect();
                        w.create_element("BaseUnit")
                            .with_attributes(exps.iter().map(|(b, e)| (*b, e.as_str())))
                            .write_empty()?;
                        for d in unit.display_units() {
                            let mut el = w
                                .create_element("DisplayUnit")
                                .with_attribute(("name", d.name))
                                .with_attribute(("factor", format_real(d.factor).as_str()));
                            if d.offset != 0.0 {
                                el = el.with_attribute(("offset", format_real(d.offset).as_str()));
                            }
                            el.write_empty()?;
                        }
                        Ok(())
                    })?;
            }
            Ok(())
        })?;
    Ok(())
}

/// A `<Float64Type>` of an FMI 3.0 description: the unit, display unit and nominal of its
/// variables, which refer to it by `declaredType` (the Reference-FMUs' form; strict importers
/// such as rust-fmi's `fmi-sim` read no `unit`, `displayUnit` or `nominal` on a variable). One
/// type per combination the table uses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Float64Type {
    /// The unit ([`Unit::One`]: none).
    pub unit: Unit,
    /// The display unit, one of the unit's.
    pub display_unit: Option<&'static str>,
    /// The nominal value (continuous states).
    pub nominal: Option<f64>,
}

/// The type of `time`, the independent variable: seconds.
pub const TIME_TYPE: Float64Type = Float64Type {
    unit: Unit::Second,
    display_unit: None,
    nominal: None,
};

impl Float64Type {
    /// The type's name: the unit (`Dimensionless` for none), then `_` and the display unit and
    /// `_nominal` and the nominal when it has them: `rad/s`, `rad/s_rpm`, `N.m_nominal1e3`.
    pub fn name(&self) -> String {
        let mut name = match self.unit {
            Unit::One => "Dimensionless".to_string(),
            u => u.name().to_string(),
        };
        if let Some(d) = self.display_unit {
            name.push('_');
            name.push_str(d);
        }
        if let Some(n) = self.nominal {
            name.push_str("_nominal");
            name.push_str(&format_real(n));
        }
        name
    }

    /// The type a variable of the table declares (Real variables with a unit or a nominal;
    /// `None` for the others).
    pub fn of<P, O>(vars: &[Variable<P, O>], var: &Variable<P, O>) -> Option<Self> {
        if var.ty != VarType::Real {
            return None;
        }
        let ty = Self {
            unit: var.unit,
            display_unit: if var.unit == Unit::One {
                None
            } else {
                var.display_unit
            },
            nominal: nominal_of(vars, var),
        };
        (ty.unit != Unit::One || ty.nominal.is_some()).then_some(ty)
    }
}

/// The `<Float64Type>`s of an FMI 3.0 description: `time`'s, then each other one in the order
/// of its first variable.
pub fn float64_types<P, O>(vars: &[Variable<P, O>]) -> Vec<Float64Type> {
    let mut types = vec![TIME_TYPE];
    for ty in vars.iter().filter_map(|v| Float64Type::of(vars, v)) {
        if !types.contains(&ty) {
            types.push(ty);
        }
    }
    types
}

/// The nominal of a continuous state: the one its derivative's entry gives.
fn nominal_of<P, O>(vars: &[Variable<P, O>], var: &Variable<P, O>) -> Option<f64> {
    vars.iter().find_map(|v| match v.access {
        Access::Derivative { of, nominal, .. } if of == var.name => Some(nominal),
        _ => None,
    })
}

/// `<TypeDefinitions>` of FMI 3.0: each `<Float64Type>` with its name, unit, display unit and
/// nominal.
fn write_types(w: &mut Writer<Vec<u8>>, types: &[Float64Type]) -> io::Result<()> {
    w.create_element("TypeDefinitions")
        .write_inner_content(|w| {
            for ty in types {
                let mut attrs = vec![("name", ty.name())];
                if ty.unit != Unit::One {
                    attrs.push(("unit", ty.unit.name().into()));
                }
                if let Some(d) = ty.display_unit {
                    attrs.push(("displayUnit", d.into()));
                }
                if let Some(n) = ty.nominal {
                    attrs.push(("nominal", format_real(n)));
                }
                w.create_element("Float64Type")
                    .with_attributes(attrs.iter().map(|(k, v)| (*k, v.as_str())))
                    .write_empty()?;
            }
            Ok(())
        })?;
    Ok(())
}

/// How `standard` refers to the variable of value reference `vr`: FMI 2.0 by its 1-based index
/// in `<ModelVariables>` (vr + 1), FMI 3.0 by its value reference.
fn reference(standard: Standard, vr: usize) -> String {
    match standard {
        Standard::Fmi2 => (vr + 1).to_string(),
        Standard::Fmi3 => vr.to_string(),
    }
}

fn write_variable<M: FmuModel>(
    w: &mut Writer<Vec<u8>>,
    standard: Standard,
    vr: usize,
    var: &Variable<M::Params, M::Outputs>,
) -> io::Result<()> {
    let mut attrs: Vec<(&str, String)> = vec![
        ("name", var.name.into()),
        ("valueReference", vr.to_string()),
        ("description", var.description.into()),
        ("causality", causality(var).into()),
        ("variability", variability(var).into()),
    ];
    match var.causality {
        Causality::Parameter => attrs.push(("initial", "exact".into())),
        Causality::Local | Causality::CalculatedParameter => {
            attrs.push(("initial", "calculated".into()))
        }
        _ => {}
    }
    // The type's attributes, each once; each standard writes them in its own order.
    let mut typed: Vec<(&str, String)> = Vec::new();
    if let Some(start) = start_value::<M>(var) {
        typed.push(("start", start));
    }
    if let (Access::Param { bounds, .. }, false) = (var.access, var.ty == VarType::Boolean) {
        // The XML's bounds are inclusive: advertise the admissible values nearest to an open
        // bound, so that a master may set exactly what it reads.
        let (min, max) = bounds.admissible(var.ty == VarType::Integer);
        typed.push(("min", format_value(var, min)));
        typed.push(("max", format_value(var, max)));
    }
    if var.ty == VarType::Real && var.unit != Unit::One {
        typed.push(("unit", var.unit.name().into()));
        if let Some(d) = var.display_unit {
            assert!(
                var.unit.display_units().iter().any(|u| u.name == d),
                "{}: display unit {d} is not one of {}'s",
                var.name,
                var.unit.name()
            );
            typed.push(("displayUnit", d.into()));
        }
    }
    let vars = M::variables();
    if let Access::Derivative { of, .. } = var.access {
        typed.push(("derivative", reference(standard, vr_of(vars, of))));
    }
    if let Some(nominal) = nominal_of(vars, var) {
        typed.push(("nominal", format_real(nominal)));
    }
    let element = standard.type_name(var.ty);
    match standard {
        Standard::Fmi2 => {
            w.create_element("ScalarVariable")
                .with_attributes(attrs.iter().map(|(k, v)| (*k, v.as_str())))
                .write_inner_content(|w| {
                    w.create_element(element)
                        .with_attributes(typed.iter().map(|(k, v)| (*k, v.as_str())))
                        .write_empty()?;
                    Ok(())
                })?;
        }
        Standard::Fmi3 => {
            // Unit, display unit and nominal through the declared type ([`Float64Type`]).
            if let Some(ty) = Float64Type::of(vars, var) {
                let at = attrs.len() - usize::from(attrs.last().is_some_and(|a| a.0 == "initial"));
                attrs.insert(at, ("declaredType", ty.name()));
            }
            const ORDER: [&str; 4] = ["min", "max", "start", "derivative"];
            for key in ORDER {
                attrs.extend(typed.iter().filter(|(k, _)| *k == key).cloned());
            }
            w.create_element(element)
                .with_attributes(attrs.iter().map(|(k, v)| (*k, v.as_str())))
                .write_empty()?;
        }
    }
    Ok(())
}

/// The value reference (position in the table) of the variable called `name`.
fn vr_of<P, O>(vars: &[Variable<P, O>], name: &str) -> usize {
    vars.iter()
        .position(|v| v.name == name)
        .unwrap_or_else(|| panic!("the variable table names {name}, which it does not have"))
}

/// The dependency graph of `<ModelStructure>`, by value reference, each list in increasing
/// order (the same graph in both standards):
/// - `outputs`: every output, on the inputs of its
///   [`Feedthrough`](crate::fmi::variables::Feedthrough) (at communication points and in
///   continuous-time mode) and, when it depends on the state, every continuous state;
/// - `derivatives`: every state derivative in state order, with the knowns of its [`Depends`];
/// - `initial`: the outputs (on their feedthrough's initial inputs), the calculated parameters,
///   the continuous states and their derivatives (computed at initialization: on every input),
///   each also on every parameter (all are `initial="exact"` knowns there) and, for a model
///   whose unknowns depend on `time`, on `time` (the start time);
/// - `indicators`: every event indicator, in index order (FMI 3.0 lists them, without
///   dependencies: they may depend on everything; FMI 2.0 only counts them).
///
/// The independent variable `time` is a known at [`ModelStructure::time`], the value reference
/// FMI 3.0 gives it: its knowns include it ("the independent variable should be treated as any
/// other variable when it comes to dependencies"), so an output or derivative whose model
/// declares a dependency on `"time"` ([`FmuModel::dependencies`]) lists it. FMI 2.0's indices
/// name `ScalarVariable`s, and `time` is none: its rendering leaves `time` out.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ModelStructure {
    /// (output, knowns).
    pub outputs: Vec<(usize, Vec<usize>)>,
    /// (derivative, knowns).
    pub derivatives: Vec<(usize, Vec<usize>)>,
    /// (initial unknown, knowns).
    pub initial: Vec<(usize, Vec<usize>)>,
    /// The event indicators.
    pub indicators: Vec<usize>,
    /// The `dependenciesKind` of the outputs and derivatives whose model declares them
    /// ([`FmuModel::dependencies`]): (unknown, the kind of each of its knowns, in their order).
    pub kinds: Vec<(usize, Vec<DependencyKind>)>,
    /// The value reference of `time` (one past the table's).
    pub time: usize,
}

impl ModelStructure {
    /// The graph of a variable table.
    pub fn of<P, O>(vars: &[Variable<P, O>]) -> Self {
        let input = |name: &str| {
            let vr = vr_of(vars, name);
            assert!(
                matches!(vars[vr].causality, Causality::Input),
                "a dependency names {name}, which is not an input"
            );
            vr
        };
        let of_causality = |c: Causality| -> Vec<usize> {
            vars.iter()
                .enumerate()
                .filter(|(_, v)| v.causality == c)
                .map(|(i, _)| i)
                .collect()
        };
        let (parameters, inputs) = (
            of_causality(Causality::Parameter),
            of_causality(Causality::Input),
        );
        let mut derivatives: Vec<(usize, usize, Depends)> = Vec::new();
        let mut indicators: Vec<(usize, usize)> = Vec::new();
        for (vr, var) in vars.iter().enumerate() {
            match var.access {
                Access::Derivative {
                    index, of, depends, ..
                } => {
                    assert_eq!(index, derivatives.len(), "{}: out of state order", var.name);
                    derivatives.push((vr, vr_of(vars, of), depends));
                }
                Access::EventIndicator { index } => indicators.push((index, vr)),
                _ => {}
            }
        }
        indicators.sort_unstable();
        let states: Vec<usize> = derivatives.iter().map(|d| d.1).collect();
        let set = |mut vrs: Vec<usize>| {
            vrs.sort_unstable();
            vrs.dedup();
            vrs
        };
        let with = |a: &[usize], b: &[usize]| a.iter().chain(b).copied().collect::<Vec<_>>();
        let mut outputs = Vec::new();
        let mut initial = Vec::new();
        for (vr, var) in vars.iter().enumerate() {
            if let Access::Output { feedthrough, .. } = var.access {
                let mut knowns: Vec<usize> = feedthrough.step.iter().map(|n| input(n)).collect();
                if feedthrough.states {
                    knowns.extend(&states);
                }
                outputs.push((vr, set(knowns)));
                let inputs: Vec<usize> = feedthrough.initial.iter().map(|n| input(n)).collect();
                initial.push((vr, set(with(&parameters, &inputs))));
            }
            if let Access::Calculated { .. } = var.access {
                initial.push((vr, set(parameters.clone())));
            }
        }
        let derivative_unknowns = derivatives
            .iter()
            .map(|&(vr, _, depends)| {
                let knowns = match depends {
                    Depends::StatesAnd(names) => {
                        with(&states, &names.iter().map(|n| input(n)).collect::<Vec<_>>())
                    }
                    Depends::Only(names) => names.iter().map(|n| vr_of(vars, n)).collect(),
                };
                (vr, set(knowns))
            })
            .collect();
        for &(vr, state, _) in &derivatives {
            for unknown in [state, vr] {
                if initial.iter().all(|(j, _)| *j != unknown) {
                    initial.push((unknown, set(with(&parameters, &inputs))));
                }
            }
        }
        initial.sort_by_key(|(vr, _)| *vr);
        Self {
            outputs,
            derivatives: derivative_unknowns,
            initial,
            indicators: indicators.into_iter().map(|(_, vr)| vr).collect(),
            kinds: Vec::new(),
            time: vars.len(),
        }
    }

    /// The graph of model `M`: [`ModelStructure::of`] its table, with the outputs' and
    /// derivatives' dependencies (and kinds) the model declares ([`FmuModel::dependencies`])
    /// in place of the table's.
    pub fn of_model<M: FmuModel>() -> Self {
        let vars = M::variables();
        let mut graph = Self::of(vars);
        let states: Vec<usize> = vars
            .iter()
            .filter_map(|v| match v.access {
                Access::Derivative { of, .. } => Some(vr_of(vars, of)),
                _ => None,
            })
            .collect();
        let mut kinds = Vec::new();
        let time = graph.time;
        for (vr, knowns) in graph.outputs.iter_mut().chain(graph.derivatives.iter_mut()) {
            let Some(mut declared) = M::dependencies(vars[*vr].name) else {
                continue;
            };
            let mut pairs: Vec<(usize, DependencyKind)> = declared
                .drain(..)
                .map(|(name, kind)| {
                    if name == "time" {
                        return (time, kind);
                    }
                    let known = vr_of(vars, name);
                    assert!(
                        states.contains(&known) || vars[known].causality == Causality::Input,
                        "{}: a dependency on {name}, neither time, a continuous state nor an input",
                        vars[*vr].name
                    );
                    (known, kind)
                })
                .collect();
            pairs.sort_by_key(|p| p.0);
            pairs.dedup_by_key(|p| p.0);
            *knowns = pairs.iter().map(|p| p.0).collect();
            kinds.push((*vr, pairs.into_iter().map(|p| p.1).collect()));
        }
        graph.kinds = kinds;
        if graph
            .outputs
            .iter()
            .chain(&graph.derivatives)
            .any(|(_, k)| k.contains(&time))
        {
            for (_, knowns) in &mut graph.initial {
                knowns.push(time);
            }
        }
        graph
    }

    /// The declared kinds of `unknown`'s dependencies, if the model declares them.
    pub fn kinds_of(&self, unknown: usize) -> Option<&[DependencyKind]> {
        self.kinds
            .iter()
            .find(|(vr, _)| *vr == unknown)
            .map(|(_, k)| k.as_slice())
    }
}

/// The `dependenciesKind` attribute of a list of kinds.
fn kind_list(kinds: &[DependencyKind]) -> String {
    kinds.iter().map(|k| k.name()).collect::<Vec<_>>().join(" ")
}

/// `<ModelStructure>` of `graph`: FMI 2.0's `<Outputs>`, `<Derivatives>`, `<InitialUnknowns>`
/// of `<Unknown index dependencies>` (1-based indices; an empty list is left out), or FMI
/// 3.0's `<Output>`, `<ContinuousStateDerivative>`, `<InitialUnknown>`, `<EventIndicator>` by
/// value reference; the declared kinds of the outputs' and derivatives' dependencies.
fn write_structure(
    w: &mut Writer<Vec<u8>>,
    standard: Standard,
    graph: &ModelStructure,
) -> io::Result<()> {
    let fmi2 = standard == Standard::Fmi2;
    let indicators: Vec<(usize, Vec<usize>)> =
        graph.indicators.iter().map(|&vr| (vr, vec![])).collect();
    // (FMI 2.0 section, FMI 3.0 element, unknowns, with dependencies, with kinds): FMI 2.0 only
    // counts the event indicators (no section), FMI 3.0 lists them without dependencies.
    let sections = [
        (Some("Outputs"), "Output", &graph.outputs, true, true),
        (
            Some("Derivatives"),
            "ContinuousStateDerivative",
            &graph.derivatives,
            true,
            true,
        ),
        (
            Some("InitialUnknowns"),
            "InitialUnknown",
            &graph.initial,
            true,
            false,
        ),
        (None, "EventIndicator", &indicators, false, false),
    ];
    // One unknown; FMI 2.0 leaves out `time`, which is no ScalarVariable, and its kind.
    let unknown = |w: &mut Writer<Vec<u8>>, element, vr: usize, knowns: &[usize], deps, kinds| {
        let keep: Vec<bool> = knowns.iter().map(|&k| !fmi2 || k != graph.time).collect();
        let kept = |(x, &keep): (&usize, &bool)| keep.then(|| reference(standard, *x));
        let list: Vec<String> = knowns.iter().zip(&keep).filter_map(kept).collect();
        let (key, element) = match fmi2 {
            true => ("index", "Unknown"),
            false => ("valueReference", element),
        };
        let mut el = w
            .create_element(element)
            .with_attribute((key, reference(standard, vr).as_str()));
        if deps {
            el = el.with_attribute(("dependencies", list.join(" ").as_str()));
        }
        if let (true, Some(k)) = (kinds, graph.kinds_of(vr)) {
            let k: Vec<DependencyKind> = k
                .iter()
                .zip(&keep)
                .filter(|(_, &keep)| keep)
                .map(|(k, _)| *k)
                .collect();
            el = el.with_attribute(("dependenciesKind", kind_list(&k).as_str()));
        }
        el.write_empty().map(|_| ())
    };
    w.create_element("ModelStructure")
        .write_inner_content(|w| {
            for (section, element, unknowns, dependencies, kinds) in sections {
                let all = |w: &mut Writer<Vec<u8>>| -> io::Result<()> {
                    for (vr, knowns) in unknowns {
                        unknown(w, element, *vr, knowns, dependencies, kinds)?;
                    }
                    Ok(())
                };
                match (fmi2, section) {
                    (false, _) => all(w)?,
                    (true, Some(section)) if !unknowns.is_empty() => {
                        w.create_element(section).write_inner_content(all)?;
                    }
                    (true, _) => {}
                }
            }
            Ok(())
        })?;
    Ok(())
}

//! The FMI 3.0 `modelDescription.xml`, generated from the same variable table as the FMI 2.0
//! one (`crate::fmi::model_description`), with the same number formatting (locale-free,
//! shortest round-tripping form), the same units, start values, bounds and dependencies:
//!
//! - `fmiVersion="3.0"`, `instantiationToken` = the model's GUID (the FMI 2.0 `guid`: both
//!   documents describe the same variable table);
//! - `Float64`/`Int32`/`Boolean` elements with their attributes in place of FMI 2.0's
//!   `ScalarVariable` + type child; `time` as the independent variable (FMI 3.0 requires one),
//!   value reference [`time_vr`];
//! - the Model Exchange entries of the table (continuous states, their derivatives with
//!   `derivative` = the state's value reference, nominals, event indicators) as local variables;
//! - `<ModelStructure>` with `<Output>`, `<ContinuousStateDerivative>`, `<InitialUnknown>` and
//!   `<EventIndicator>` by value reference (FMI 3.0 does not use indices), the same dependencies
//!   as FMI 2.0's;
//! - `<ModelExchange>` and `<CoSimulation>` (`hasEventMode="false"`, no intermediate update),
//!   FMU states in both.

use super::instance::time_vr;
use crate::fmi::logger::CATEGORIES;
use crate::fmi::model_description::{
    causality, format_real, start_value, variability, write_units, xml_date_time, AUTHOR,
    COPYRIGHT, LICENSE, VERSION,
};
use crate::fmi::variables::{Access, Causality, Depends, Unit, VarType, Variable};
use crate::fmi::FmuModel;
use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use std::io;

/// The FMI 3.0 model description as committed beside the model (without
/// `generationDateAndTime`, so that it changes only with the interface).
pub fn model_description<M: FmuModel>() -> String {
    render::<M>(M::guid(), None)
}

/// [`model_description`] with the token the variable table hashes to now
/// ([`guid_of`](crate::fmi::model_description::guid_of)): what `UPDATE_MODEL_DESCRIPTION=1`
/// commits after an interface change (the build then compiles that token in).
pub fn regenerated_model_description<M: FmuModel>() -> String {
    render::<M>(&crate::fmi::model_description::guid_of::<M>(), None)
}

/// The FMI 3.0 model description as packed into the `.fmu`: [`model_description`] with
/// `generationDateAndTime` from `SOURCE_DATE_EPOCH`, as for FMI 2.0.
pub fn packed_model_description<M: FmuModel>() -> String {
    let epoch = std::env::var("SOURCE_DATE_EPOCH")
        .ok()
        .and_then(|s| s.trim().parse::<i64>().ok());
    render::<M>(M::guid(), epoch.map(xml_date_time).as_deref())
}

/// The FMI 3.0 element name of a variable type.
pub fn element_name(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
    }
}

fn render<M: FmuModel>(token: &str, generated: Option<&str>) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    write_document::<M>(&mut w, token, generated).expect("writing to a Vec cannot fail");
    let mut xml = String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8");
    xml.push('\n');
    xml
}

/// The units used by Float64 variables (dimensionless ones carry no unit), in [`Unit::ALL`]
/// order, and `s` for `time`.
fn used_units<P, O>(vars: &[Variable<P, O>]) -> Vec<Unit> {
    Unit::ALL
        .into_iter()
        .filter(|&u| {
            u != Unit::One
                && (u.name() == "s" || vars.iter().any(|v| v.ty == VarType::Real && v.unit == u))
        })
        .collect()
}

fn write_document<M: FmuModel>(
    w: &mut Writer<Vec<u8>>,
    token: &str,
    generated: Option<&str>,
) -> io::Result<()> {
    let info = M::info();
    let vars = M::variables();
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let mut attrs = vec![
        ("fmiVersion", "3.0"),
        ("modelName", info.model_name),
        ("instantiationToken", token),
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
    w.create_element("fmiModelDescription")
        .with_attributes(attrs)
        .write_inner_content(|w| {
            w.create_element("ModelExchange")
                .with_attributes([
                    ("modelIdentifier", info.model_identifier),
                    ("needsExecutionTool", "false"),
                    ("canBeInstantiatedOnlyOncePerProcess", "false"),
                    ("canGetAndSetFMUState", "true"),
                    ("canSerializeFMUState", "true"),
                    ("providesDirectionalDerivatives", "false"),
                    ("providesAdjointDerivatives", "false"),
                    ("providesPerElementDependencies", "false"),
                    ("needsCompletedIntegratorStep", "false"),
                    ("providesEvaluateDiscreteStates", "false"),
                ])
                .write_empty()?;
            w.create_element("CoSimulation")
                .with_attributes([
                    ("modelIdentifier", info.model_identifier),
                    ("needsExecutionTool", "false"),
                    ("canBeInstantiatedOnlyOncePerProcess", "false"),
                    ("canGetAndSetFMUState", "true"),
                    ("canSerializeFMUState", "true"),
                    ("providesDirectionalDerivatives", "false"),
                    ("providesAdjointDerivatives", "false"),
                    ("providesPerElementDependencies", "false"),
                    ("canHandleVariableCommunicationStepSize", "true"),
                    ("maxOutputDerivativeOrder", "0"),
                    ("providesIntermediateUpdate", "false"),
                    ("mightReturnEarlyFromDoStep", "false"),
                    ("canReturnEarlyAfterIntermediateUpdate", "false"),
                    ("hasEventMode", "false"),
                    ("providesEvaluateDiscreteStates", "false"),
                ])
                .write_empty()?;
            write_units(w, &used_units(vars))?;
            w.create_element("LogCategories").write_inner_content(|w| {
                for (_, name, description) in CATEGORIES {
                    let description = description.replace("fmi2", "fmi3");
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
                    w.create_element("Float64")
                        .with_attributes([
                            ("name", "time"),
                            ("valueReference", time_vr::<M>().to_string().as_str()),
                            ("description", "Simulation time"),
                            ("causality", "independent"),
                            ("variability", "continuous"),
                            ("unit", "s"),
                        ])
                        .write_empty()?;
                    for (vr, var) in vars.iter().enumerate() {
                        write_variable::<M>(w, vr, var)?;
                    }
                    Ok(())
                })?;
            write_structure(w, vars)
        })?;
    Ok(())
}

fn write_variable<M: FmuModel>(
    w: &mut Writer<Vec<u8>>,
    vr: usize,
    var: &Variable<M::Params, M::Outputs>,
) -> io::Result<()> {
    let vr = vr.to_string();
    let mut attrs: Vec<(&str, String)> = vec![
        ("name", var.name.into()),
        ("valueReference", vr),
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
    if var.ty == VarType::Real && var.unit != Unit::One {
        attrs.push(("unit", var.unit.name().into()));
        if let Some(d) = var.display_unit {
            assert!(
                var.unit.display_units().iter().any(|u| u.name == d),
                "{}: display unit {d} is not one of {}'s",
                var.name,
                var.unit.name()
            );
            attrs.push(("displayUnit", d.into()));
        }
    }
    if let (Access::Param { bounds, .. }, false) = (var.access, var.ty == VarType::Boolean) {
        // The XML's bounds are inclusive: the admissible values nearest to an open bound.
        let (min, max) = bounds.admissible(var.ty == VarType::Integer);
        attrs.push(("min", crate::fmi::model_description::format_value(var, min)));
        attrs.push(("max", crate::fmi::model_description::format_value(var, max)));
    }
    if let Some(start) = start_value::<M>(var) {
        attrs.push(("start", start));
    }
    let vars = M::variables();
    if let Access::Derivative { of, .. } = var.access {
        attrs.push(("derivative", vr_of(vars, of).to_string()));
    }
    if let Some(nominal) = vars.iter().find_map(|v| match v.access {
        Access::Derivative { of, nominal, .. } if of == var.name => Some(nominal),
        _ => None,
    }) {
        attrs.push(("nominal", format_real(nominal)));
    }
    w.create_element(element_name(var.ty))
        .with_attributes(attrs.iter().map(|(k, v)| (*k, v.as_str())))
        .write_empty()?;
    Ok(())
}

/// The value reference (position in the table) of the variable called `name`.
fn vr_of<P, O>(vars: &[Variable<P, O>], name: &str) -> usize {
    vars.iter()
        .position(|v| v.name == name)
        .unwrap_or_else(|| panic!("the variable table names {name}, which it does not have"))
}

/// `<ModelStructure>` by value reference, each list in increasing order, with FMI 2.0's
/// dependencies (`crate::fmi::model_description`):
/// - `<Output>`: every output, on the inputs of its
///   [`Feedthrough`](crate::fmi::variables::Feedthrough) and, when it depends on the state,
///   every continuous state;
/// - `<ContinuousStateDerivative>`: every state derivative in state order, with the knowns of
///   its [`Depends`];
/// - `<InitialUnknown>`: the outputs (on their feedthrough's initial inputs), the calculated
///   parameters, the continuous states and their derivatives (on every input), each also on
///   every parameter;
/// - `<EventIndicator>`: every event indicator, in index order (no `dependencies`: it may
///   depend on everything).
fn write_structure<P, O>(w: &mut Writer<Vec<u8>>, vars: &[Variable<P, O>]) -> io::Result<()> {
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
    let list = |mut vrs: Vec<usize>| {
        vrs.sort_unstable();
        vrs.dedup();
        vrs.iter()
            .map(usize::to_string)
            .collect::<Vec<_>>()
            .join(" ")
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
            outputs.push((vr, Some(list(knowns))));
            let inputs: Vec<usize> = feedthrough.initial.iter().map(|n| input(n)).collect();
            initial.push((vr, Some(list(with(&parameters, &inputs)))));
        }
        if let Access::Calculated { .. } = var.access {
            initial.push((vr, Some(list(parameters.clone()))));
        }
    }
    let derivative_unknowns: Vec<(usize, Option<String>)> = derivatives
        .iter()
        .map(|&(vr, _, depends)| {
            let knowns = match depends {
                Depends::StatesAnd(names) => {
                    with(&states, &names.iter().map(|n| input(n)).collect::<Vec<_>>())
                }
                Depends::Only(names) => names.iter().map(|n| vr_of(vars, n)).collect(),
            };
            (vr, Some(list(knowns)))
        })
        .collect();
    for &(vr, state, _) in &derivatives {
        for unknown in [state, vr] {
            if initial.iter().all(|(j, _)| *j != unknown) {
                initial.push((unknown, Some(list(with(&parameters, &inputs)))));
            }
        }
    }
    initial.sort_by_key(|(vr, _)| *vr);
    let indicators: Vec<(usize, Option<String>)> =
        indicators.into_iter().map(|(_, vr)| (vr, None)).collect();
    w.create_element("ModelStructure")
        .write_inner_content(|w| {
            let sections = [
                ("Output", &outputs),
                ("ContinuousStateDerivative", &derivative_unknowns),
                ("InitialUnknown", &initial),
                ("EventIndicator", &indicators),
            ];
            for (element, unknowns) in sections {
                for (vr, dependencies) in unknowns {
                    let vr = vr.to_string();
                    let mut el = w
                        .create_element(element)
                        .with_attribute(("valueReference", vr.as_str()));
                    if let Some(d) = dependencies {
                        el = el.with_attribute(("dependencies", d.as_str()));
                    }
                    el.write_empty()?;
                }
            }
            Ok(())
        })?;
    Ok(())
}

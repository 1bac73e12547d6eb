//! The FMI 3.0 model descriptions of every FMU, against the FMI 2.0 ones of the same variable
//! table (which tests/model_description.rs checks against the table bit for bit): every
//! variable has the same name, value reference, description, causality, variability, initial,
//! unit, display unit, nominal, start, min and max, as a `Float64`/`Int32`/`Boolean` element,
//! where unit, display unit and nominal come through the variable's `declaredType` from its
//! `<Float64Type>` in `<TypeDefinitions>` (the Reference-FMUs' form: no variable carries them
//! itself; each type is used, distinct, and names a defined unit and one of its display
//! units); the unit definitions are the same (plus `s` for time); `time` is the one independent
//! variable, of unit `s`, at the value reference after the table; `<Output>`/`<InitialUnknown>` list the same unknowns with
//! the same dependencies, by value reference where FMI 2.0 uses indices; the
//! `instantiationToken` is the GUID. The committed `modelDescription3.xml` beside each model is
//! the generator's (regenerate with `UPDATE_MODEL_DESCRIPTION=1 cargo test --test
//! model_description --test fmi3_model_description`).

use beveloid::drivetrain::motor::MotorFmu;
use beveloid::drivetrain::propeller::PropellerFmu;
use beveloid::drivetrain::shaft::ShaftFmu;
use beveloid::simulation::fmu::GearFmu;
use beveloid_fmi::fmi::{model_description as md2, FmuModel};
use beveloid_fmi::fmi3::abi::time_vr;
use beveloid_fmi::fmi3::model_description::model_description;
use std::collections::HashMap;

mod generated;
use generated::{elements, Element};

const REGENERATE: &str =
    "UPDATE_MODEL_DESCRIPTION=1 cargo test --test model_description --test fmi3_model_description";

macro_rules! every_fmu {
    ($check:ident) => {
        $check::<GearFmu>();
        $check::<PropellerFmu>();
        $check::<MotorFmu>();
        $check::<ShaftFmu>();
    };
}

fn first<'a>(els: &'a [Element], name: &str) -> &'a HashMap<String, String> {
    &els.iter()
        .find(|(n, _)| n == name)
        .unwrap_or_else(|| panic!("no <{name}>"))
        .1
}

fn check_against_fmi2<M: FmuModel>() {
    let id = M::info().model_identifier;
    let (xml2, xml3) = (md2::model_description::<M>(), model_description::<M>());
    let (e2, e3) = (elements(&xml2), elements(&xml3));
    let root = first(&e3, "fmiModelDescription");
    assert_eq!(root["fmiVersion"], "3.0");
    assert_eq!(root["instantiationToken"], M::guid(), "{id}");
    assert_eq!(
        root["modelName"],
        first(&e2, "fmiModelDescription")["modelName"]
    );
    let cs = first(&e3, "CoSimulation");
    assert_eq!(cs["modelIdentifier"], id);
    assert_eq!(cs["hasEventMode"], "false");
    assert_eq!(cs["canGetAndSetFMUState"], "true");
    assert_eq!(cs["canSerializeFMUState"], "true");
    assert_eq!(
        first(&e3, "DefaultExperiment"),
        first(&e2, "DefaultExperiment")
    );

    // Variables: FMI 2.0's ScalarVariable + type child against FMI 3.0's one element.
    let vars2: Vec<(&Element, &Element)> = e2
        .windows(2)
        .filter(|w| w[0].0 == "ScalarVariable")
        .map(|w| (&w[0], &w[1]))
        .collect();
    let vars3: Vec<&Element> = e3
        .iter()
        .skip_while(|(n, _)| n != "ModelVariables")
        .skip(1)
        .take_while(|(n, _)| n != "ModelStructure")
        .collect();
    assert_eq!(vars2.len(), M::variables().len(), "{id}");
    assert_eq!(vars3.len(), vars2.len() + 1, "{id}: the table and time");
    // The type definitions, by name, and the variables with their types resolved.
    let types: Vec<&HashMap<String, String>> = e3
        .iter()
        .skip_while(|(n, _)| n != "TypeDefinitions")
        .skip(1)
        .take_while(|(n, _)| n == "Float64Type")
        .map(|(_, a)| a)
        .collect();
    assert!(!types.is_empty(), "{id}: no <Float64Type>");
    let by_name: HashMap<&str, &HashMap<String, String>> =
        types.iter().map(|t| (t["name"].as_str(), *t)).collect();
    assert_eq!(by_name.len(), types.len(), "{id}: two types of one name");
    let contents = |t: &HashMap<String, String>| {
        let mut c = t.clone();
        c.remove("name");
        let mut c: Vec<(String, String)> = c.into_iter().collect();
        c.sort();
        c
    };
    for (i, a) in types.iter().enumerate() {
        for b in &types[..i] {
            assert_ne!(
                contents(a),
                contents(b),
                "{id}: {} and {} are one type",
                a["name"],
                b["name"]
            );
        }
    }
    let mut used: Vec<String> = Vec::new();
    let mut resolved: Vec<(String, HashMap<String, String>)> = Vec::new();
    for (n, a) in &vars3 {
        for key in ["unit", "displayUnit", "nominal", "quantity"] {
            assert!(
                !a.contains_key(key),
                "{id} {}: {key} on the variable",
                a["name"]
            );
        }
        let mut a = a.clone();
        if let Some(name) = a.remove("declaredType") {
            let ty = by_name
                .get(name.as_str())
                .unwrap_or_else(|| panic!("{id} {}: no type {name}", a["name"]));
            for (k, v) in ty.iter().filter(|(k, _)| *k != "name") {
                a.insert(k.clone(), v.clone());
            }
            used.push(name);
        }
        resolved.push((n.clone(), a));
    }
    let vars3 = resolved;
    for name in by_name.keys() {
        assert!(
            used.iter().any(|u| u == name),
            "{id}: type {name} is not used"
        );
    }
    // Each type's unit is defined, with its display unit.
    let mut display_units: HashMap<String, Vec<String>> = HashMap::new();
    let mut unit = String::new();
    for (n, a) in e3
        .iter()
        .skip_while(|(n, _)| n != "UnitDefinitions")
        .take_while(|(n, _)| n != "TypeDefinitions")
    {
        match n.as_str() {
            "Unit" => {
                unit = a["name"].clone();
                display_units.insert(unit.clone(), vec![]);
            }
            "DisplayUnit" => display_units
                .get_mut(&unit)
                .unwrap()
                .push(a["name"].clone()),
            _ => {}
        }
    }
    for t in &types {
        if let Some(u) = t.get("unit") {
            let displays = display_units
                .get(u)
                .unwrap_or_else(|| panic!("{id} {}: unit {u} is not defined", t["name"]));
            if let Some(d) = t.get("displayUnit") {
                assert!(
                    displays.contains(d),
                    "{id} {}: {d} is not a display unit of {u}",
                    t["name"]
                );
            }
        } else {
            assert!(!t.contains_key("displayUnit"), "{id} {}", t["name"]);
        }
    }
    let (time_el, time) = &vars3[0];
    assert_eq!(time_el, "Float64");
    assert_eq!(time["name"], "time");
    assert_eq!(time["unit"], "s");
    assert_eq!(time["causality"], "independent");
    assert_eq!(time["valueReference"], time_vr::<M>().to_string());
    assert!(!time.contains_key("start") && !time.contains_key("initial"));
    for (((sv, (ty2, typed)), (ty3, a3)), var) in vars2.iter().zip(&vars3[1..]).zip(M::variables())
    {
        let what = format!("{id} {}", sv.1["name"]);
        let expected = match ty2.as_str() {
            "Real" => "Float64",
            "Integer" => "Int32",
            "Boolean" => "Boolean",
            other => panic!("{what}: type {other}"),
        };
        assert_eq!(ty3, &expected, "{what}");
        let mut a2 = sv.1.clone();
        a2.extend(typed.clone());
        // FMI 2.0's derivative is the state's 1-based index, FMI 3.0's its value reference.
        if let Some(d) = a2.get_mut("derivative") {
            *d = (d.parse::<usize>().unwrap() - 1).to_string();
        }
        assert_eq!(&a2, a3, "{what}: the attributes differ");
        if let (Some(min), Some(max)) = (a3.get("min"), a3.get("max")) {
            generated::assert_advertised_bounds(var, (min.parse().unwrap(), max.parse().unwrap()));
        }
    }

    // Unit definitions: the same, plus s for time if no variable used it.
    let units = |els: &[Element]| -> Vec<Element> {
        els.iter()
            .skip_while(|(n, _)| n != "UnitDefinitions")
            .skip(1)
            .take_while(|(n, _)| n == "Unit" || n == "BaseUnit" || n == "DisplayUnit")
            .cloned()
            .collect()
    };
    let (u2, u3) = (units(&e2), units(&e3));
    let without_s = |u: &[Element]| -> Vec<Element> {
        let mut out = Vec::new();
        let mut skip = false;
        for e in u {
            if e.0 == "Unit" {
                skip = e.1["name"] == "s";
            }
            if !skip {
                out.push(e.clone());
            }
        }
        out
    };
    assert_eq!(without_s(&u2), without_s(&u3), "{id}");
    assert!(
        u3.iter().any(|(n, a)| n == "Unit" && a["name"] == "s"),
        "{id}"
    );

    // ModelStructure: index (1-based, FMI 2.0) -> value reference (FMI 3.0).
    let to_vrs = |deps: &str| -> String {
        deps.split_whitespace()
            .map(|i| (i.parse::<usize>().unwrap() - 1).to_string())
            .collect::<Vec<_>>()
            .join(" ")
    };
    let mut unknowns2 = Vec::new();
    let mut section = "";
    for (n, a) in &e2 {
        match n.as_str() {
            "Outputs" => section = "Output",
            "Derivatives" => section = "ContinuousStateDerivative",
            "InitialUnknowns" => section = "InitialUnknown",
            "Unknown" => unknowns2.push((
                section.to_string(),
                to_vrs(&a["index"]),
                to_vrs(&a["dependencies"]),
            )),
            _ => {}
        }
    }
    let time = M::variables().len().to_string();
    let without_time = |deps: &str| -> String {
        deps.split_whitespace()
            .filter(|d| *d != time)
            .collect::<Vec<_>>()
            .join(" ")
    };
    let unknowns3: Vec<(String, String, String)> = e3
        .iter()
        .filter(|(n, _)| {
            ["Output", "ContinuousStateDerivative", "InitialUnknown"].contains(&n.as_str())
        })
        .map(|(n, a)| {
            (
                n.clone(),
                a["valueReference"].clone(),
                without_time(&a["dependencies"]),
            )
        })
        .collect();
    assert!(!unknowns3.is_empty());
    // FMI 2.0 lists Outputs, Derivatives, InitialUnknowns in this order, FMI 3.0 the same
    // (and `time`, which FMI 2.0's indices cannot name: no ScalarVariable).
    assert_eq!(unknowns2, unknowns3, "{id}");
    // Event indicators: the table's, in index order, without dependencies (all).
    let mut indicators: Vec<(usize, usize)> = M::variables()
        .iter()
        .enumerate()
        .filter_map(|(vr, v)| match v.access {
            beveloid::variables::Access::EventIndicator { index } => Some((index, vr)),
            _ => None,
        })
        .collect();
    indicators.sort_unstable();
    let listed: Vec<String> = e3
        .iter()
        .filter(|(n, _)| n == "EventIndicator")
        .map(|(_, a)| {
            assert!(!a.contains_key("dependencies"));
            a["valueReference"].clone()
        })
        .collect();
    let expected: Vec<String> = indicators.iter().map(|(_, vr)| vr.to_string()).collect();
    assert_eq!(listed, expected, "{id}");
    assert_eq!(
        first(&e2, "fmiModelDescription")["numberOfEventIndicators"],
        listed.len().to_string()
    );
    let me = first(&e3, "ModelExchange");
    assert_eq!(me["modelIdentifier"], id);
    assert_eq!(me["needsCompletedIntegratorStep"], "false");
}

#[test]
fn every_fmi3_model_description_matches_its_fmi2_one() {
    every_fmu!(check_against_fmi2);
}

fn check_committed<M: FmuModel>() {
    let dir = generated::model_folder(M::info().model_identifier);
    generated::check_committed(
        &format!("{dir}/modelDescription3.xml"),
        &beveloid_fmi::fmi3::model_description::regenerated_model_description::<M>(),
        REGENERATE,
    );
}

#[test]
fn every_committed_fmi3_model_description_is_current() {
    every_fmu!(check_committed);
}

#[test]
fn the_packed_description_adds_only_the_generation_time() {
    let packed = std::env::var("SOURCE_DATE_EPOCH").map_or_else(
        |_| model_description::<GearFmu>(),
        |_| beveloid_fmi::fmi3::model_description::packed_model_description::<GearFmu>(),
    );
    let plain = model_description::<GearFmu>();
    let stripped: String = packed
        .split(" generationDateAndTime=\"")
        .enumerate()
        .map(|(i, part)| match i {
            0 => part.to_string(),
            _ => part
                .split_once('"')
                .map_or("", |(_, rest)| rest)
                .to_string(),
        })
        .collect();
    assert_eq!(stripped, plain);
}

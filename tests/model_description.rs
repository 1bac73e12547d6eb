//! The generated model descriptions and variable tables of every FMU of the crate (the gear
//! pair, the marine propeller, the drive motor, the flexible shaft), by one generic round trip:
//! the XML parses, every variable of the Rust table appears with its value reference, type,
//! causality, variability, start, min, max and unit, bit for bit; Outputs and InitialUnknowns
//! list exactly the outputs; every committed `modelDescription.xml` of the source folders (and
//! the `variables.md` beside it) is the generator's output for one of the FMUs, in the folder of
//! that FMU's code, and each FMU has one; the GUID is the hash of the interface, stable, and
//! each FMU's own. Also: the gear pair's variable table in docs/fmu.md, and the connectors of
//! the co-simulation chain.

use beveloid::drivetrain::motor::MotorFmu;
use beveloid::drivetrain::propeller::PropellerFmu;
use beveloid::drivetrain::shaft::ShaftFmu;
use beveloid::simulation::fmu::GearFmu;
use beveloid::variables::{Access, Causality, Unit, VarType, Variable};
use beveloid_fmi::fmi::model_description::{
    format_real, guid_of, model_description, regenerated_model_description,
};
use beveloid_fmi::fmi::{docs, FmuModel};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

mod generated;
use generated::{elements, Element};

const REGENERATE: &str =
    "UPDATE_MODEL_DESCRIPTION=1 cargo test --test model_description --test fmi3_model_description";

/// Runs a generic check for every FMU of the crate.
macro_rules! every_fmu {
    ($check:ident $(, $arg:expr)*) => {
        $check::<GearFmu>($($arg),*);
        $check::<PropellerFmu>($($arg),*);
        $check::<MotorFmu>($($arg),*);
        $check::<ShaftFmu>($($arg),*);
    };
}

fn id<M: FmuModel>() -> &'static str {
    M::info().model_identifier
}

/// The first element named `name` and its attributes.
fn element<'a>(els: &'a [Element], name: &str) -> &'a std::collections::HashMap<String, String> {
    &els.iter()
        .find(|(n, _)| n == name)
        .unwrap_or_else(|| panic!("no <{name}>"))
        .1
}

/// Every committed `modelDescription.xml` in the source folders (`src/`, `fmus/`): its
/// modelIdentifier -> its folder, relative to the repository root.
fn committed_model_descriptions() -> BTreeMap<String, String> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(&path, out);
            } else if path
                .file_name()
                .is_some_and(|n| n == "modelDescription.xml")
            {
                out.push(path);
            }
        }
    }
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    for dir in ["src", "fmus"] {
        walk(&root.join(dir), &mut files);
    }
    let mut found = BTreeMap::new();
    for file in files {
        let rel = file.parent().unwrap().strip_prefix(&root).unwrap();
        let rel = rel
            .components()
            .map(|c| c.as_os_str().to_str().unwrap())
            .collect::<Vec<_>>()
            .join("/");
        let xml = std::fs::read_to_string(&file).unwrap();
        let id = element(&elements(&xml), "CoSimulation")["modelIdentifier"].clone();
        if let Some(other) = found.insert(id.clone(), rel.clone()) {
            panic!("{rel} and {other} both hold a model description of {id}");
        }
    }
    found
}

/// The FMU's committed model description and variable table are the generator's, in the folder
/// of its code, and no other folder holds one of it.
fn check_committed_files<M: FmuModel>(found: &mut BTreeMap<String, String>) {
    let dir = generated::model_folder(id::<M>());
    let at = found.remove(id::<M>());
    generated::check_committed(
        &format!("{dir}/modelDescription.xml"),
        &regenerated_model_description::<M>(),
        REGENERATE,
    );
    generated::check_committed(
        &format!("{dir}/variables.md"),
        &docs::variables_markdown::<M>(),
        REGENERATE,
    );
    if std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_none() {
        assert_eq!(at.as_deref(), Some(dir), "{}", id::<M>());
        // Stable: the GUID in the committed file is the one computed now.
        let committed = std::fs::read_to_string(
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("{dir}/modelDescription.xml")),
        )
        .unwrap();
        assert_eq!(
            element(&elements(&committed), "fmiModelDescription")["guid"],
            M::guid(),
            "{dir}"
        );
    }
}

#[test]
fn every_committed_model_description_and_variable_table_is_current() {
    let mut found = committed_model_descriptions();
    every_fmu!(check_committed_files, &mut found);
    assert!(
        found.is_empty(),
        "model descriptions of no FMU of the crate: {found:?}"
    );
}

/// Names, value references, types, causalities, variabilities, start values, bounds and units
/// in the XML are those of the table, numbers bit for bit; the states' `derivative=` and
/// `nominal=`; Outputs, Derivatives and InitialUnknowns list exactly the outputs, derivatives
/// and states; the number of event indicators; every unit used is defined, with its display units' factors exact; the
/// default parameter set builds a model.
fn check_round_trip<M: FmuModel>() {
    let fmu = id::<M>();
    let xml = model_description::<M>();
    let els = elements(&xml);
    let vars = M::variables();
    let defaults = M::Params::default();
    assert_eq!(element(&els, "CoSimulation")["modelIdentifier"], fmu);
    assert_eq!(element(&els, "ModelExchange")["modelIdentifier"], fmu);
    let root = element(&els, "fmiModelDescription");
    assert_eq!(root["modelName"], M::info().model_name);
    let pairs: Vec<(&Element, &Element)> = els
        .windows(2)
        .filter(|w| w[0].0 == "ScalarVariable")
        .map(|w| (&w[0], &w[1]))
        .collect();
    assert_eq!(pairs.len(), vars.len(), "{fmu}");
    assert_eq!(
        els.iter().filter(|(n, _)| n == "ScalarVariable").count(),
        vars.len(),
        "{fmu}"
    );
    // Unit name -> its display units (name -> factor, offset).
    let mut units: BTreeMap<&str, BTreeMap<&str, (f64, f64)>> = BTreeMap::new();
    let mut unit = "";
    for (name, a) in &els {
        match name.as_str() {
            "Unit" => {
                unit = a["name"].as_str();
                units.insert(unit, BTreeMap::new());
            }
            "DisplayUnit" => {
                // FMI's defaults: factor 1, offset 0.
                let number = |k: &str, default| a.get(k).map_or(default, |v| v.parse().unwrap());
                let d = (number("factor", 1.0), number("offset", 0.0));
                units.get_mut(unit).unwrap().insert(a["name"].as_str(), d);
            }
            _ => {}
        }
    }
    for (vr, (((_, sv), (ty, attrs)), var)) in pairs.iter().zip(vars).enumerate() {
        let what = format!("{fmu} {}", var.name);
        assert_eq!(sv["name"], var.name, "{fmu} vr {vr}");
        assert_eq!(sv["valueReference"], vr.to_string(), "{what}");
        assert_eq!(sv["description"], var.description, "{what}");
        let expected_ty = match var.ty {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
        };
        assert_eq!(ty, expected_ty, "{what}");
        let (causality, variability) = match (var.causality, var.ty) {
            (Causality::Parameter, _) => ("parameter", "fixed"),
            (Causality::CalculatedParameter, _) => ("calculatedParameter", "fixed"),
            (Causality::Input, VarType::Real) => ("input", "continuous"),
            (Causality::Input, _) => ("input", "discrete"),
            (Causality::Output, VarType::Real) => ("output", "continuous"),
            (Causality::Output, _) => ("output", "discrete"),
            (Causality::Local, VarType::Real) => ("local", "continuous"),
            (Causality::Local, _) => panic!("{what}: a local variable is Real"),
        };
        assert_eq!(sv["causality"], causality, "{what}");
        assert_eq!(sv["variability"], variability, "{what}");
        let initial = match var.causality {
            Causality::Parameter => Some("exact"),
            Causality::Local | Causality::CalculatedParameter => Some("calculated"),
            _ => None,
        };
        assert_eq!(sv.get("initial").map(String::as_str), initial, "{what}");
        // derivative= names the state's 1-based index; nominal= sits on the state.
        let state_of = |v: &Variable<M::Params, M::Outputs>| match v.access {
            Access::Derivative { of, nominal, .. } => Some((of, nominal)),
            _ => None,
        };
        let derivative = state_of(var).map(|(of, _)| {
            let i = vars
                .iter()
                .position(|v| v.name == of)
                .expect("the state's variable");
            (i + 1).to_string()
        });
        assert_eq!(attrs.get("derivative"), derivative.as_ref(), "{what}");
        let nominal = vars
            .iter()
            .filter_map(state_of)
            .find(|(of, _)| *of == var.name)
            .map(|(_, n)| n);
        assert_eq!(
            attrs
                .get("nominal")
                .map(|n| n.parse::<f64>().unwrap().to_bits()),
            nominal.map(f64::to_bits),
            "{what}"
        );
        // The unit: SI, defined in UnitDefinitions, with the display unit one of its own.
        if var.ty == VarType::Real && var.unit != Unit::One {
            assert_eq!(attrs["unit"], var.unit.name(), "{what}");
            let defined = units
                .get(var.unit.name())
                .unwrap_or_else(|| panic!("{what}: unit {} undefined", var.unit.name()));
            for d in var.unit.display_units() {
                let (factor, offset) = defined[d.name];
                assert_eq!(factor.to_bits(), d.factor.to_bits(), "{what}: {}", d.name);
                assert_eq!(offset.to_bits(), d.offset.to_bits(), "{what}: {}", d.name);
            }
            assert_eq!(
                attrs.get("displayUnit").map(String::as_str),
                var.display_unit,
                "{what}"
            );
        } else {
            assert!(!attrs.contains_key("unit"), "{what}");
            assert!(!attrs.contains_key("displayUnit"), "{what}");
        }
        let parse = |key: &str| -> f64 {
            match attrs[key].as_str() {
                "true" => 1.0,
                "false" => 0.0,
                s => s.parse().unwrap(),
            }
        };
        match var.access {
            Access::Param { get, bounds, .. } => {
                assert_eq!(
                    parse("start").to_bits(),
                    get(&defaults).to_bits(),
                    "{what} start"
                );
                assert!(bounds.contains(get(&defaults)), "{what} start");
                if var.ty == VarType::Boolean {
                    assert!(!attrs.contains_key("min") && !attrs.contains_key("max"));
                } else {
                    generated::assert_advertised_bounds(var, (parse("min"), parse("max")));
                }
            }
            Access::Calculated { get } => {
                assert_eq!(var.causality, Causality::CalculatedParameter, "{what}");
                for key in ["start", "min", "max"] {
                    assert!(!attrs.contains_key(key), "{what} {key}");
                }
                let v = get(&defaults);
                assert!(v.is_finite() && v > 0.0, "{what}: {v} for the defaults");
            }
            Access::Output { .. } => {
                assert_eq!(var.causality, Causality::Output, "{what}");
                for key in ["start", "min", "max"] {
                    assert!(!attrs.contains_key(key), "{what} {key}");
                }
            }
            Access::State { .. } | Access::Derivative { .. } | Access::EventIndicator { .. } => {
                assert_eq!(var.causality, Causality::Local, "{what}");
                for key in ["start", "min", "max"] {
                    assert!(!attrs.contains_key(key), "{what} {key}");
                }
            }
        }
    }
    // Every unit defined is used.
    for name in units.keys() {
        assert!(
            vars.iter()
                .any(|v| v.ty == VarType::Real && v.unit.name() == *name),
            "{fmu}: unit {name} defined but unused"
        );
    }
    // Unknown indices are 1-based positions: the outputs in Outputs, the derivatives in state
    // order in Derivatives, and in InitialUnknowns, in increasing order, the outputs, the
    // calculated parameters, the states and the derivatives.
    let outputs: Vec<usize> = (0..vars.len())
        .filter(|&i| vars[i].causality == Causality::Output)
        .map(|i| i + 1)
        .collect();
    let mut derivatives: Vec<(usize, usize, usize)> = vars
        .iter()
        .enumerate()
        .filter_map(|(i, v)| match v.access {
            Access::Derivative { index, of, .. } => {
                let state = vars.iter().position(|s| s.name == of).unwrap() + 1;
                Some((index, i + 1, state))
            }
            _ => None,
        })
        .collect();
    derivatives.sort_unstable();
    assert!(
        derivatives.iter().enumerate().all(|(k, d)| d.0 == k),
        "{fmu}: state indices"
    );
    let calculated = (0..vars.len())
        .filter(|&i| vars[i].causality == Causality::CalculatedParameter)
        .map(|i| i + 1);
    let mut initial: Vec<usize> = outputs
        .iter()
        .copied()
        .chain(calculated)
        .chain(derivatives.iter().flat_map(|d| [d.1, d.2]))
        .collect();
    initial.sort_unstable();
    initial.dedup();
    let expected: Vec<String> = outputs
        .iter()
        .chain(derivatives.iter().map(|d| &d.1))
        .chain(&initial)
        .map(usize::to_string)
        .collect();
    let unknowns: Vec<String> = els
        .iter()
        .filter(|(n, _)| n == "Unknown")
        .map(|(_, a)| a["index"].clone())
        .collect();
    assert_eq!(unknowns, expected, "{fmu}");
    let count = |access: fn(&Access<M::Params, M::Outputs>) -> bool| {
        vars.iter().filter(|v| access(&v.access)).count()
    };
    assert_eq!(
        root["numberOfEventIndicators"],
        count(|a| matches!(a, Access::EventIndicator { .. })).to_string(),
        "{fmu}"
    );
    // The default parameter set builds a model.
    M::exit_initialization(defaults, 0.0, None)
        .unwrap_or_else(|e| panic!("{fmu}: the default parameters: {e}"));
}

#[test]
fn every_variable_round_trips_exactly() {
    every_fmu!(check_round_trip);
}

#[test]
fn real_formatting_is_shortest_round_trip() {
    for v in [
        0.0,
        0.2,
        1e-11,
        206e9,
        83.775_804_095_727_82,
        -1e7,
        2.0f64.sqrt(),
        5e-324,
    ] {
        let s = format_real(v);
        assert_eq!(s.parse::<f64>().unwrap().to_bits(), v.to_bits(), "{s}");
        assert!(!s.contains(','), "{s}");
    }
    assert_eq!(format_real(0.2), "0.2");
    assert_eq!(format_real(1e-11), "1e-11");
}

/// The GUID compiled in (a constant read from the committed description) is the hash of the
/// interface rendered now, given in the XML, the same on every call: the committed file and
/// the rendering cannot drift apart.
fn check_guid<M: FmuModel>() {
    let guid = M::guid();
    if std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_none() {
        assert_eq!(
            guid,
            guid_of::<M>(),
            "{}: the GUID compiled in is not the hash of the current interface; regenerate \
             with `{REGENERATE}`",
            id::<M>()
        );
        assert_eq!(
            model_description::<M>(),
            regenerated_model_description::<M>()
        );
    }
    assert_eq!(guid, M::guid());
    assert_eq!(guid.len(), 38, "{guid}");
    assert!(guid.starts_with('{') && guid.ends_with('}'), "{guid}");
    assert!(model_description::<M>().contains(&format!("guid=\"{guid}\"")));
}

#[test]
fn guids_are_hashes_of_the_interface_and_each_fmu_has_its_own_identifier_and_guid() {
    every_fmu!(check_guid);
    let ids = [
        (id::<GearFmu>(), GearFmu::guid()),
        (id::<PropellerFmu>(), PropellerFmu::guid()),
        (id::<MotorFmu>(), MotorFmu::guid()),
        (id::<ShaftFmu>(), ShaftFmu::guid()),
    ];
    assert_eq!(
        ids.map(|(id, _)| id),
        [
            "beveloid_gear",
            "marine_propeller",
            "drive_motor",
            "flexible_shaft"
        ]
    );
    for (i, a) in ids.iter().enumerate() {
        for b in &ids[i + 1..] {
            assert_ne!(a.1, b.1, "{} and {} share a GUID", a.0, b.0);
        }
    }
}

const GUIDE_BEGIN: &str = "<!-- variables:begin (generated: do not edit) -->\n";
const GUIDE_END: &str = "<!-- variables:end -->\n";

/// docs/fmu.md carries the gear pair's variable table, between markers, generated from the same
/// table.
#[test]
fn fmu_guide_variable_table_is_current() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("docs/fmu.md");
    let guide = std::fs::read_to_string(&path).unwrap();
    let markdown = docs::variables_markdown::<GearFmu>();
    // The generated page without its title: the table and its legend.
    let body = markdown
        .split_once('\n')
        .map(|(_, rest)| rest.trim_start())
        .unwrap_or("");
    let block = format!("{GUIDE_BEGIN}{body}{GUIDE_END}");
    let (Some(a), Some(b)) = (guide.find(GUIDE_BEGIN), guide.find(GUIDE_END)) else {
        panic!("docs/fmu.md lacks the variable-table markers");
    };
    let current = &guide[a..b + GUIDE_END.len()];
    if std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some() {
        std::fs::write(&path, guide.replace(current, &block)).unwrap();
        return;
    }
    assert!(
        current == block,
        "docs/fmu.md's variable table differs from the generator; regenerate it with `{REGENERATE}`"
    );
}

/// The chain's connectors exist with the causalities and units the chain needs.
#[test]
fn chain_connectors_match() {
    fn find<M: FmuModel>(name: &str) -> (Causality, &'static str) {
        let v = M::variables()
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("{} has no {name}", id::<M>()));
        (v.causality, v.unit.name())
    }
    use Causality::{Input, Output};
    assert_eq!(find::<MotorFmu>("motor.torque"), (Output, "N.m"));
    assert_eq!(find::<GearFmu>("drive.torque"), (Input, "N.m"));
    assert_eq!(find::<GearFmu>("pinion.speed"), (Output, "rad/s"));
    assert_eq!(find::<MotorFmu>("shaft.speed"), (Input, "rad/s"));
    assert_eq!(find::<GearFmu>("gear.speed"), (Output, "rad/s"));
    assert_eq!(find::<PropellerFmu>("shaft.speed"), (Input, "rad/s"));
    assert_eq!(find::<PropellerFmu>("shaft.torque"), (Output, "N.m"));
    assert_eq!(find::<GearFmu>("load.torque"), (Input, "N.m"));
    // With the flexible shaft between the gear and the propeller.
    assert_eq!(find::<ShaftFmu>("flange_a.speed"), (Input, "rad/s"));
    assert_eq!(find::<ShaftFmu>("flange_a.torque"), (Output, "N.m"));
    assert_eq!(find::<ShaftFmu>("flange_b.speed"), (Output, "rad/s"));
    assert_eq!(find::<ShaftFmu>("flange_b.torque"), (Input, "N.m"));
}

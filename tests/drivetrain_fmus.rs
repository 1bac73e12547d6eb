//! The drivetrain FMUs built by the same layer as the gear pair (marine propeller, drive motor,
//! flexible shaft):
//! their generated model descriptions and variable tables are committed beside each model's
//! code (`src/drivetrain/<model>/`) and must stay current; start values and bounds
//! round-trip; each FMU has its own identifier and GUID. Their physics is checked against hand
//! calculations in `src/drivetrain/*/` and, packed, in `tests/python/test_chain.py`.

use beveloid_gear::drivetrain::motor::MotorFmu;
use beveloid_gear::drivetrain::propeller::PropellerFmu;
use beveloid_gear::drivetrain::shaft::ShaftFmu;
use beveloid_gear::fmi::model_description::{guid_of, model_description};
use beveloid_gear::fmi::variables::{Access, Causality, VarType};
use beveloid_gear::fmi::{docs, FmuModel};
use beveloid_gear::stepper::fmu::GearFmu;
mod generated;
use generated::{elements, Element};

const REGENERATE: &str = "UPDATE_MODEL_DESCRIPTION=1 cargo test --test drivetrain_fmus";

fn check_committed_files<M: FmuModel>() {
    let id = M::info().model_identifier;
    generated::check_committed(
        &format!("{}/modelDescription.xml", generated::model_folder(id)),
        &model_description::<M>(),
        REGENERATE,
    );
    generated::check_committed(
        &format!("{}/variables.md", generated::model_folder(id)),
        &docs::variables_markdown::<M>(),
        REGENERATE,
    );
}

#[test]
fn committed_propeller_model_description_is_current() {
    check_committed_files::<PropellerFmu>();
}

#[test]
fn committed_motor_model_description_is_current() {
    check_committed_files::<MotorFmu>();
}

#[test]
fn committed_shaft_model_description_is_current() {
    check_committed_files::<ShaftFmu>();
}

/// Names, value references, start values and bounds in the XML are those of the table, bit for
/// bit; Outputs and InitialUnknowns list exactly the outputs; every unit used is defined.
fn check_round_trip<M: FmuModel>() {
    let xml = model_description::<M>();
    let els = elements(&xml);
    let vars = M::variables();
    let defaults = M::Params::default();
    let pairs: Vec<(&Element, &Element)> = els
        .windows(2)
        .filter(|w| w[0].0 == "ScalarVariable")
        .map(|w| (&w[0], &w[1]))
        .collect();
    assert_eq!(pairs.len(), vars.len());
    let units: Vec<&str> = els
        .iter()
        .filter(|(n, _)| n == "Unit")
        .map(|(_, a)| a["name"].as_str())
        .collect();
    for (vr, (((_, sv), (ty, attrs)), var)) in pairs.iter().zip(vars).enumerate() {
        assert_eq!(sv["name"], var.name);
        assert_eq!(sv["valueReference"], vr.to_string());
        assert_eq!(ty, "Real", "{}", var.name);
        assert_eq!(var.ty, VarType::Real);
        if let Some(unit) = attrs.get("unit") {
            assert!(units.contains(&unit.as_str()), "{}: unit {unit}", var.name);
        }
        let parse = |key: &str| attrs[key].parse::<f64>().unwrap();
        match var.access {
            Access::Param { get, bounds, .. } => {
                assert_eq!(
                    parse("start").to_bits(),
                    get(&defaults).to_bits(),
                    "{}",
                    var.name
                );
                generated::assert_advertised_bounds(var, (parse("min"), parse("max")));
                assert!(bounds.contains(get(&defaults)), "{} start", var.name);
            }
            Access::Output { .. } => {
                assert!(!attrs.contains_key("start"), "{}", var.name);
                assert_eq!(sv["causality"], "output");
            }
        }
    }
    let outputs: Vec<String> = (0..vars.len())
        .filter(|&i| vars[i].causality == Causality::Output)
        .map(|i| (i + 1).to_string())
        .collect();
    let unknowns: Vec<String> = els
        .iter()
        .filter(|(n, _)| n == "Unknown")
        .map(|(_, a)| a["index"].clone())
        .collect();
    assert_eq!(unknowns, [outputs.clone(), outputs].concat());
    // The default parameter set builds a model.
    M::exit_initialization(defaults, 0.0, None).unwrap_or_else(|e| panic!("default: {e}"));
}

#[test]
fn propeller_variables_round_trip_exactly() {
    check_round_trip::<PropellerFmu>();
}

#[test]
fn motor_variables_round_trip_exactly() {
    check_round_trip::<MotorFmu>();
}

#[test]
fn shaft_variables_round_trip_exactly() {
    check_round_trip::<ShaftFmu>();
}

#[test]
fn each_fmu_has_its_own_identifier_and_guid() {
    let ids = [
        (GearFmu::info().model_identifier, GearFmu::guid()),
        (PropellerFmu::info().model_identifier, PropellerFmu::guid()),
        (MotorFmu::info().model_identifier, MotorFmu::guid()),
        (ShaftFmu::info().model_identifier, ShaftFmu::guid()),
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
    assert_eq!(PropellerFmu::guid(), guid_of::<PropellerFmu>());
    assert_eq!(MotorFmu::guid(), guid_of::<MotorFmu>());
    assert_eq!(ShaftFmu::guid(), guid_of::<ShaftFmu>());
}

/// The chain's connectors exist with the causalities and units the chain needs.
#[test]
fn chain_connectors_match() {
    fn find<M: FmuModel>(name: &str) -> (Causality, &'static str) {
        let v = M::variables()
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("{} has no {name}", M::info().model_identifier));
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

//! The generated model description and variable table: committed copies are current, numbers
//! round-trip exactly, references and indices are consistent.

use beveloid_gear::fmi::model_description::{format_real, guid_of, model_description};
use beveloid_gear::fmi::variables::{Access, Causality, VarType};
use beveloid_gear::fmi::{docs, FmuModel};
use beveloid_gear::params::Params;
use beveloid_gear::stepper::fmu::GearFmu;
use beveloid_gear::stepper::variables::variables;
use std::path::PathBuf;

mod generated;
use generated::elements;

const REGENERATE: &str = "UPDATE_MODEL_DESCRIPTION=1 cargo test --test model_description";

#[test]
fn committed_model_description_is_current() {
    generated::check_committed(
        &format!(
            "{}/modelDescription.xml",
            generated::model_folder(GearFmu::info().model_identifier)
        ),
        &model_description::<GearFmu>(),
        REGENERATE,
    );
}

#[test]
fn committed_variable_table_is_current() {
    generated::check_committed(
        &format!(
            "{}/variables.md",
            generated::model_folder(GearFmu::info().model_identifier)
        ),
        &docs::variables_markdown::<GearFmu>(),
        REGENERATE,
    );
}

#[test]
fn variables_start_values_and_bounds_round_trip_exactly() {
    let xml = model_description::<GearFmu>();
    let els = elements(&xml);
    let defaults = Params::default();
    let scalars: Vec<_> = els.iter().filter(|(n, _)| n == "ScalarVariable").collect();
    assert_eq!(scalars.len(), variables().len());
    let typed: Vec<_> = els
        .windows(2)
        .filter(|w| w[0].0 == "ScalarVariable")
        .map(|w| &w[1])
        .collect();
    for (vr, ((_, sv), (ty, attrs))) in scalars.iter().zip(typed).enumerate() {
        let var = &variables()[vr];
        assert_eq!(sv["name"], var.name);
        assert_eq!(sv["valueReference"], vr.to_string());
        let expected_ty = match var.ty {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
        };
        assert_eq!(ty, expected_ty, "{}", var.name);
        let parse = |key: &str| -> f64 {
            match attrs[key].as_str() {
                "true" => 1.0,
                "false" => 0.0,
                s => s.parse().unwrap(),
            }
        };
        match var.access {
            Access::Param { get, .. } => {
                assert_eq!(
                    parse("start").to_bits(),
                    get(&defaults).to_bits(),
                    "{}",
                    var.name
                );
                if var.ty != VarType::Boolean {
                    generated::assert_advertised_bounds(var, (parse("min"), parse("max")));
                }
            }
            Access::Output { .. } => {
                assert!(!attrs.contains_key("start"), "{}", var.name);
                assert_eq!(sv["causality"], "output");
            }
        }
    }
    // Unknown indices are 1-based positions of outputs, listed in Outputs and InitialUnknowns.
    let outputs: Vec<String> = (0..variables().len())
        .filter(|&i| variables()[i].causality == Causality::Output)
        .map(|i| (i + 1).to_string())
        .collect();
    let unknowns: Vec<String> = els
        .iter()
        .filter(|(n, _)| n == "Unknown")
        .map(|(_, a)| a["index"].clone())
        .collect();
    assert_eq!(unknowns, [outputs.clone(), outputs].concat());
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

#[test]
fn guid_is_a_hash_of_the_interface() {
    let guid = GearFmu::guid();
    assert_eq!(guid, guid_of::<GearFmu>());
    assert_eq!(guid.len(), 38);
    assert!(guid.starts_with('{') && guid.ends_with('}'));
    assert!(model_description::<GearFmu>().contains(&format!("guid=\"{guid}\"")));
}

const GUIDE_BEGIN: &str = "<!-- variables:begin (generated: do not edit) -->\n";
const GUIDE_END: &str = "<!-- variables:end -->\n";

/// docs/fmu.md carries the same variable table, between markers, generated from the same table.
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

//! Shared by the tests of generated, committed files (model descriptions, variable tables):
//! comparing a committed copy with the generator, and reading an XML document's elements.

use quick_xml::events::Event;
use quick_xml::{Reader, XmlVersion};
use std::collections::HashMap;
use std::path::PathBuf;

/// An element's name and attributes.
pub type Element = (String, HashMap<String, String>);

/// The folder of an FMU's code, where its generated `modelDescription.xml` and `variables.md`
/// are committed beside it.
pub fn model_folder(model_identifier: &str) -> &'static str {
    match model_identifier {
        "beveloid_gear" => "src/simulation",
        "drive_motor" => "src/drivetrain/motor",
        "marine_propeller" => "src/drivetrain/propeller",
        "flexible_shaft" => "src/drivetrain/shaft",
        other => panic!("no folder known for the FMU {other}"),
    }
}

/// Compares a committed generated file with the generator's output, or rewrites it when
/// `UPDATE_MODEL_DESCRIPTION=1`; `regenerate` is the command named in the failure message.
pub fn check_committed(relative: &str, generated: &str, regenerate: &str) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(relative);
    if std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, generated).unwrap();
        return;
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == generated,
        "{relative} differs from the generator (the variable table or the FMI layer changed); \
         regenerate it with `{regenerate}` and commit it"
    );
}

/// Every element with its attributes, in document order.
pub fn elements(xml: &str) -> Vec<Element> {
    let mut reader = Reader::from_str(xml);
    let mut out = Vec::new();
    loop {
        match reader.read_event().unwrap() {
            Event::Start(e) | Event::Empty(e) => {
                let attrs = e
                    .attributes()
                    .map(|a| {
                        let a = a.unwrap();
                        let v = a
                            .normalized_value(XmlVersion::default())
                            .unwrap()
                            .into_owned();
                        (String::from_utf8(a.key.as_ref().to_vec()).unwrap(), v)
                    })
                    .collect();
                out.push((
                    String::from_utf8(e.name().as_ref().to_vec()).unwrap(),
                    attrs,
                ));
            }
            Event::Eof => break,
            _ => {}
        }
    }
    out
}

/// The `min`/`max` a model description advertises for a parameter or input are its admissible
/// bounds (an open bound of the table as the nearest admissible value: the XML's are inclusive),
/// and the variable accepts both.
pub fn assert_advertised_bounds<P, O>(
    var: &beveloid::variables::Variable<P, O>,
    advertised: (f64, f64),
) {
    use beveloid::variables::{Access, VarType};
    let Access::Param { bounds, .. } = var.access else {
        panic!("{} has no bounds", var.name)
    };
    let (min, max) = bounds.admissible(var.ty == VarType::Integer);
    assert_eq!(advertised.0.to_bits(), min.to_bits(), "{} min", var.name);
    assert_eq!(advertised.1.to_bits(), max.to_bits(), "{} max", var.name);
    for v in [min, max] {
        var.check(v)
            .unwrap_or_else(|e| panic!("advertised bound refused: {e}"));
    }
}

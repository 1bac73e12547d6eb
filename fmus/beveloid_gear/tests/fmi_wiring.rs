//! What an importer is told when it wires the gear FMU in a way that gives other physics than
//! it likely wants, through the C ABI: input torques changed during a run in the nominal-speed
//! mode get one warning naming `model.drive_mode = 2`; a standstill in that mode is refused at
//! initialization with a message that says why and what to use instead.

mod common;

use common::*;

fn warnings(inst: &Inst) -> Vec<Message> {
    inst.log
        .messages()
        .into_iter()
        .filter(|m| m.status == 1) // fmi2Warning
        .collect()
}

#[test]
fn a_torque_change_in_the_nominal_speed_mode_is_warned_about_once() {
    let fmu = Fmu::load();
    // Logging off: the warning is reported all the same.
    let inst = fmu.instance("nominal", false);
    cheap(&inst);
    inst.initialize(None);
    // Setting the value the input already has changes nothing and warns of nothing.
    assert_eq!(inst.set_real("drive.torque", 800.0), OK);
    assert_eq!(inst.do_step(0.0, 1e-4), OK);
    assert!(warnings(&inst).is_empty(), "{:?}", inst.log.messages());
    assert_eq!(inst.set_real("drive.torque", 2000.0), OK);
    let w = warnings(&inst);
    assert_eq!(w.len(), 1, "{:?}", inst.log.messages());
    assert_eq!(w[0].category, "logStatusWarning");
    for part in [
        "drive.torque = 2000",
        "model.drive_mode = 1",
        "model.drive_mode = 2",
    ] {
        assert!(w[0].text.contains(part), "{part} in {}", w[0].text);
    }
    // The speed is held, as the warning says.
    assert_eq!(inst.do_step(1e-4, 1e-3), OK);
    let speed = inst.get_real("pinion.speed");
    assert!(
        (speed - 2500.0 * std::f64::consts::PI / 30.0).abs() < 1.0,
        "{speed}"
    );
    // Once per instance.
    assert_eq!(inst.set_real("load.torque", 3000.0), OK);
    assert_eq!(inst.do_step(1.1e-3, 1e-4), OK);
    assert_eq!(warnings(&inst).len(), 1);
}

#[test]
fn the_drivetrain_mode_takes_torque_changes_without_a_warning() {
    let fmu = Fmu::load();
    let inst = fmu.instance("drivetrain", true);
    cheap(&inst);
    assert_eq!(inst.set_integer("model.drive_mode", 2), OK);
    inst.initialize(None);
    assert_eq!(inst.do_step(0.0, 1e-4), OK);
    assert_eq!(inst.set_real("drive.torque", 2000.0), OK);
    assert_eq!(inst.do_step(1e-4, 1e-3), OK);
    assert!(warnings(&inst).is_empty(), "{:?}", inst.log.messages());
    // The pinion accelerates under the torque surplus.
    assert!(inst.get_real("pinion.speed") > 2500.0 * std::f64::consts::PI / 30.0 + 1.0);
}

#[test]
fn standstill_is_refused_in_the_nominal_speed_mode_and_accepted_in_the_drivetrain_mode() {
    let fmu = Fmu::load();
    let inst = fmu.instance("standstill", false);
    cheap(&inst);
    assert_eq!(inst.set_real("operating.speed", 0.0), OK);
    assert_eq!(inst.setup(Some(0.1)), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.exit(), 3); // fmi2Error
    assert!(
        inst.logged(&["operating.speed", "model.drive_mode = 2"]),
        "{:?}",
        inst.log.messages()
    );
    // Still in initialization mode: the drivetrain mode starts from rest.
    assert_eq!(inst.set_integer("model.drive_mode", 2), OK);
    assert_eq!(inst.exit(), OK, "{:?}", inst.log.messages());
    assert_eq!(inst.do_step(0.0, 1e-3), OK);
    assert!(inst.get_real("pinion.speed").abs() < 10.0);
}

/// The documentation packed into the FMU states the per-call work budget the stepper enforces.
#[test]
fn the_packed_documentation_states_the_step_budget() {
    use beveloid::simulation::fmu::GearFmu;
    use beveloid_fmi::fmi::docs;
    let xml = beveloid_fmi::fmi::model_description::model_description::<GearFmu>();
    let packing = docs::Packing {
        standard: beveloid_fmi::fmi::Standard::Fmi2,
        model_description: &xml,
        binaries: vec![],
    };
    let html = docs::index_html::<GearFmu>(&packing);
    let budget = beveloid::simulation::MAX_EVALUATIONS_PER_CALL;
    assert_eq!(
        budget, 20_000_000,
        "update the user guide in src/simulation/fmu.rs"
    );
    assert!(
        html.contains("per-call budget of 2e7 evaluations"),
        "{html}"
    );
}

/// The packed documentation names the standard, the interfaces of the model description it is
/// packed with and exactly the binaries given, with the glibc a Linux library's version strings
/// need (the newest of them; none named for a library without).
#[test]
fn the_packed_documentation_lists_the_standard_interfaces_and_binaries() {
    use beveloid::simulation::fmu::GearFmu;
    use beveloid_fmi::fmi::docs::{self, glibc_requirement};
    let so = b"\x7fELF..GLIBC_2.2.5\0GLIBC_2.17\0GLIBC_2.3\0libc.so.6\0GLIBC_PRIVATE\0".to_vec();
    assert_eq!(glibc_requirement(&so).as_deref(), Some("2.17"));
    assert_eq!(glibc_requirement(b"MZ no glibc here GLIBC_x"), None);
    // A DLL may carry such a string among its data: not ELF, no glibc.
    assert_eq!(glibc_requirement(b"MZ\0\0GLIBC_2.1\0"), None);
    let xml = "<fmiModelDescription><CoSimulation/></fmiModelDescription>";
    let dll = b"MZ".to_vec();
    let packing = docs::Packing {
        standard: beveloid_fmi::fmi::Standard::Fmi3,
        model_description: xml,
        binaries: vec![
            (
                "binaries/x86_64-linux/beveloid_gear.so",
                "Linux, x86_64",
                &so,
            ),
            (
                "binaries/x86_64-windows/beveloid_gear.dll",
                "Windows, x86_64",
                &dll,
            ),
        ],
    };
    let html = docs::index_html::<GearFmu>(&packing);
    assert!(
        html.contains("<p>FMI 3.0: Co-Simulation; model version"),
        "{html}"
    );
    assert!(!html.contains("Model Exchange;"), "{html}");
    assert!(html.contains(
        "<li><code>binaries/x86_64-linux/beveloid_gear.so</code>: Linux, x86_64, needs glibc \
         2.17 or later</li>"
    ));
    assert!(html.contains(
        "<li><code>binaries/x86_64-windows/beveloid_gear.dll</code>: Windows, x86_64</li>"
    ));
    assert_eq!(html.matches("<li>").count(), 2);
    assert!(
        !html.contains("linux64") && !html.contains("FMI 2.0"),
        "{html}"
    );
    assert!(html.contains("<td>Float64</td>"));
}

//! The gears' lumped bodies follow the geometry (issue 23 item 1) and the nominal-speed mode
//! warns about input torques that do not balance through the ratio (item 2).
//!
//! Independent references: the disc formulas m = ρπ(r² − r_i²)b, J = m(r² + r_i²)/2 written out
//! here with the reference radius r = m_n N / (2 cos β); the default pair's values of the
//! former hard-wired defaults (2.83 kg, 6.54e-3 kg·m² for the pinion); the same simulation with
//! the body given explicitly; the FMU through its C ABI as an importer reads it.

mod common;

use beveloid::params::{DriveMode, Params};
use beveloid::simulation::variables::{load_balance_warning, validate};
use beveloid::simulation::Simulation;
use common::{Fmu, OK};

/// m and J of the disc body written out from the geometry, in the order the former defaults
/// computed them (so the default pair must match them bit for bit).
fn disc(rho: f64, module: f64, teeth: u32, helix: f64, width: f64, bore: f64) -> (f64, f64) {
    let r = module * teeth as f64 / (2.0 * libm::cos(helix));
    let m = rho * std::f64::consts::PI * (r * r - bore * bore) * width;
    (m, 0.5 * m * (r * r + bore * bore))
}

#[test]
fn the_default_pair_keeps_its_bodies_to_the_bit() {
    let p = Params::default();
    let (bp, bg) = (p.pinion.body(&p.mesh), p.gear.body(&p.mesh));
    let want_p = disc(7850.0, 4e-3, 32, 10f64.to_radians(), 30e-3, 20e-3);
    let want_g = disc(7850.0, 4e-3, 50, (-10f64).to_radians(), 30e-3, 30e-3);
    assert_eq!((bp.mass, bp.inertia), want_p);
    assert_eq!((bg.mass, bg.inertia), want_g);
    // The former documented defaults (docs/physics.md): 2.83 kg, 6.54e-3 kg·m².
    assert!((bp.mass - 2.83).abs() < 0.005, "{}", bp.mass);
    assert!((bp.inertia - 6.54e-3).abs() < 0.005e-3, "{}", bp.inertia);
    assert_eq!((p.pinion.mass, p.pinion.inertia), (0.0, 0.0));
}

#[test]
fn bodies_follow_module_teeth_width_helix_bore_and_density() {
    let base = Params::default();
    type Change = fn(&mut Params);
    let changes: [(&str, Change); 7] = [
        ("module", |p| p.mesh.normal_module = 6e-3),
        ("teeth", |p| p.pinion.teeth = 25),
        ("face width", |p| p.mesh.face_width = 45e-3),
        ("helix", |p| p.pinion.helix_angle = 20f64.to_radians()),
        ("bore", |p| p.pinion.bore_radius = 10e-3),
        ("density", |p| p.pinion.density = 7200.0),
        ("cone (no effect)", |p| {
            p.pinion.cone_angle = 8f64.to_radians()
        }),
    ];
    for (what, change) in changes {
        let mut p = base.clone();
        change(&mut p);
        let g = &p.pinion;
        let want = disc(
            g.density,
            p.mesh.normal_module,
            g.teeth,
            g.helix_angle,
            p.mesh.face_width,
            g.bore_radius,
        );
        let body = g.body(&p.mesh);
        assert_eq!((body.mass, body.inertia), want, "{what}");
        let moved = body != base.pinion.body(&base.mesh);
        assert_eq!(moved, what != "cone (no effect)", "{what}");
    }
    // Doubling the module quadruples r²: a solid disc's mass ×4, its inertia ×16.
    let mut p = base.clone();
    (p.pinion.bore_radius, p.mesh.normal_module) = (0.0, 8e-3);
    let mut q = p.clone();
    q.mesh.normal_module = 4e-3;
    let (big, small) = (p.pinion.body(&p.mesh), q.pinion.body(&q.mesh));
    assert!((big.mass / small.mass - 4.0).abs() < 1e-12);
    assert!((big.inertia / small.inertia - 16.0).abs() < 1e-12);
}

#[test]
fn bodies_set_explicitly_are_used_as_given() {
    let mut p = Params::default();
    p.pinion.mass = 3.5;
    let b = p.pinion.body(&p.mesh);
    let geometric = p.pinion.geometric_body(&p.mesh);
    assert_eq!((b.mass, b.inertia), (3.5, geometric.inertia));
    p.pinion.inertia = 0.01;
    p.pinion.teeth = 40;
    assert_eq!(p.pinion.body(&p.mesh).mass, 3.5);
    assert_eq!(p.pinion.body(&p.mesh).inertia, 0.01);
}

/// The equations of motion use the bodies from the geometry: a pair with other teeth gives the
/// same bits as the same pair with those bodies set explicitly, and its torsional equivalent
/// mass is the one of the written-out inertias (not the default pair's).
#[test]
fn the_equations_of_motion_use_the_geometric_bodies() {
    let mut p = Params::default();
    (p.pinion.teeth, p.gear.teeth) = (25, 60);
    p.operating.load_torque = p.operating.drive_torque * 60.0 / 25.0;
    let mut explicit = p.clone();
    for g in [&mut explicit.pinion, &mut explicit.gear] {
        let b = g.body(&p.mesh);
        (g.mass, g.inertia) = (b.mass, b.inertia);
    }
    let mut a = Simulation::new(p.clone()).unwrap();
    let mut b = Simulation::new(explicit).unwrap();
    a.advance_to(2e-3).unwrap();
    b.advance_to(2e-3).unwrap();
    assert_eq!(a.state(), b.state());
    let jp = disc(7850.0, 4e-3, 25, p.pinion.helix_angle, 30e-3, 20e-3).1;
    let jg = disc(7850.0, 4e-3, 60, p.gear.helix_angle, 30e-3, 30e-3).1;
    let n = a.system().normal();
    let want = 1.0 / (n[3] * n[3] / jp + n[7] * n[7] / jg);
    let got = a.system().equivalent_mass();
    assert!((got / want - 1.0).abs() < 1e-12, "{got} against {want}");
    let default = Simulation::new(Params::default()).unwrap();
    assert!((default.system().equivalent_mass() / got - 1.0).abs() > 0.05);
}

#[test]
fn a_bore_outside_the_reference_circle_is_refused_for_a_geometric_body_only() {
    let mut p = Params::default();
    p.pinion.bore_radius = 0.07; // the pinion's reference radius is 65 mm
    let e = validate(&p).unwrap_err().to_string();
    assert!(
        e.contains("pinion.bore_radius") && e.contains("reference radius"),
        "{e}"
    );
    (p.pinion.mass, p.pinion.inertia) = (3.0, 7e-3);
    validate(&p).unwrap();
}

#[test]
fn unbalanced_loads_warn_in_the_nominal_speed_mode_only() {
    let mut p = Params::default();
    assert_eq!(load_balance_warning(&p), None); // 800 · 50/32 = 1250
    (p.pinion.teeth, p.gear.teeth) = (25, 60);
    p.operating.drive_torque = 300.0;
    let w = load_balance_warning(&p).expect("1250 against the balanced 720");
    for part in [
        "drive.torque = 300",
        "load.torque = 1250",
        "720 N.m",
        "holding_torque",
    ] {
        assert!(w.contains(part), "{part}: {w}");
    }
    p.operating.load_torque = 720.0 * 1.009;
    assert_eq!(load_balance_warning(&p), None);
    p.operating.load_torque = 720.0 * 1.011;
    assert!(load_balance_warning(&p).is_some());
    p.model.drive_mode = DriveMode::Drivetrain;
    assert_eq!(load_balance_warning(&p), None);
}

/// Through the C ABI: the calculated parameters carry the bodies in use after a change of the
/// geometry, and initialization logs the unbalanced loads as fmi2Warning.
#[test]
fn the_fmu_reads_out_its_bodies_and_warns_about_unbalanced_loads() {
    let fmu = Fmu::load();
    let inst = fmu.instance("bodies", true);
    assert_eq!(inst.set_integer("pinion.teeth", 25), OK);
    assert_eq!(inst.set_integer("gear.teeth", 60), OK);
    assert_eq!(inst.set_real("drive.torque", 300.0), OK);
    inst.initialize(Some(0.01));
    let (m, j) = disc(7850.0, 4e-3, 25, 10f64.to_radians(), 30e-3, 20e-3);
    assert_eq!(inst.get_real("pinion.body_mass"), m);
    assert_eq!(inst.get_real("pinion.body_inertia"), j);
    let (m, j) = disc(7850.0, 4e-3, 60, (-10f64).to_radians(), 30e-3, 30e-3);
    assert_eq!(inst.get_real("gear.body_mass"), m);
    assert_eq!(inst.get_real("gear.body_inertia"), j);
    let warned = inst
        .log
        .messages()
        .into_iter()
        .find(|m| m.text.contains("balanced load"));
    let w = warned.unwrap_or_else(|| panic!("no warning: {:?}", inst.log.messages()));
    assert_eq!(w.status, 1, "fmi2Warning");
    assert!(w.text.contains("720 N.m"), "{}", w.text);
    // Balanced: no warning.
    let inst = fmu.instance("balanced", true);
    inst.initialize(Some(0.01));
    assert!(
        !inst.logged(&["balanced load"]),
        "{:?}",
        inst.log.messages()
    );
    assert_eq!(
        inst.get_real("pinion.body_mass"),
        Params::default().pinion.body(&Params::default().mesh).mass
    );
}

//! Parameter and input changes before initialization rebuild the gear's mesh table only when a
//! parameter the table depends on changed (the largest table takes seconds to build):
//!
//! - through the FMI layer's instance (in initialization mode, outputs read after each change),
//!   the count of mesh builds (`Simulation::mesh_builds`) rises only for mesh parameters, and the
//!   outputs equal those of a fresh instance with the same values, bit for bit;
//! - for every parameter of the table, a rebuild from the default model after changing it equals
//!   a fresh build (mesh samples over a whole cycle, initial outputs), and reuses the mesh exactly
//!   when the parameter is not one the mesh reads.

use beveloid::params::Params;
use beveloid::simulation::fmu::GearFmu;
use beveloid::simulation::variables::{self, by_name, set_by_name};
use beveloid::simulation::Simulation;
use beveloid::variables::{Access, VarType};
use beveloid_fmi::fmi::instance::Instance;
use beveloid_fmi::fmi::logger::Logger;

fn vr(name: &str) -> u32 {
    by_name(name).unwrap().0 as u32
}

fn new_instance() -> Instance<GearFmu> {
    let mut inst = Instance::<GearFmu>::new(
        "rebuild",
        Logger::new(None, std::ptr::null_mut(), "rebuild", false),
        beveloid_fmi::fmi::mode::Interface::CoSimulation,
    );
    // A small table keeps the test quick; the mechanism does not depend on its size.
    set(&mut inst, "mesh.table_resolution", 64.0);
    inst
}

fn set(inst: &mut Instance<GearFmu>, name: &str, v: f64) {
    let ty = variables::variables()[vr(name) as usize].ty;
    inst.set(ty, &[vr(name)], &[v]).unwrap();
}

fn output(inst: &mut Instance<GearFmu>, name: &str) -> f64 {
    let mut out = f64::NAN;
    inst.get(VarType::Real, &[vr(name)], |_, v| out = v)
        .unwrap();
    out
}

fn builds(inst: &Instance<GearFmu>) -> u64 {
    inst.model().unwrap().simulation().mesh_builds()
}

#[test]
fn inputs_in_initialization_mode_do_not_rebuild_the_table() {
    let mut inst = new_instance();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    let _ = output(&mut inst, "mesh.force");
    assert_eq!(builds(&inst), 1);
    // Inputs, and parameters the table does not depend on: no new table.
    for (k, (name, v)) in [
        ("drive.torque", 120.0),
        ("load.torque", 150.0),
        ("drive.torque", 130.0),
        ("mesh.damping_ratio", 0.05),
        ("pinion.mass", 3.0),
        ("solver.rel_tol", 1e-8),
    ]
    .into_iter()
    .enumerate()
    {
        set(&mut inst, name, v);
        let _ = output(&mut inst, "mesh.force");
        assert_eq!(builds(&inst), 1, "after {name} (change {k})");
    }
    // A parameter of the table: one new table. (The count runs over the models rebuilt from
    // one another: 2 here also shows that the models above were rebuilt from the first, not
    // built afresh, which would have started the count at 1 again.)
    set(&mut inst, "mesh.tip_clearance_coefficient", 0.3);
    let force = output(&mut inst, "mesh.force");
    assert_eq!(builds(&inst), 2);
    set(&mut inst, "drive.torque", 140.0);
    let force_after_input = output(&mut inst, "mesh.force");
    inst.exit_initialization_mode().unwrap();
    assert_eq!(builds(&inst), 2);
    inst.do_step(0.0, 1e-4).unwrap();
    let after_step = output(&mut inst, "pinion.speed");

    // A fresh instance given the final values at once: the same outputs, bit for bit.
    let mut fresh = new_instance();
    for (name, v) in [
        ("load.torque", 150.0),
        ("mesh.damping_ratio", 0.05),
        ("pinion.mass", 3.0),
        ("solver.rel_tol", 1e-8),
        ("mesh.tip_clearance_coefficient", 0.3),
        ("drive.torque", 140.0),
    ] {
        set(&mut fresh, name, v);
    }
    fresh.setup_experiment(None, 0.0, None).unwrap();
    fresh.enter_initialization_mode().unwrap();
    assert_eq!(
        output(&mut fresh, "mesh.force").to_bits(),
        force_after_input.to_bits()
    );
    fresh.exit_initialization_mode().unwrap();
    assert_eq!(builds(&fresh), 1);
    fresh.do_step(0.0, 1e-4).unwrap();
    assert_eq!(
        output(&mut fresh, "pinion.speed").to_bits(),
        after_step.to_bits()
    );
    assert!(force.is_finite());
}

/// Another valid value of a parameter (its default nudged inside the range, a boolean flipped).
fn other_value(var: &variables::Variable, default: f64) -> Option<f64> {
    let Access::Param { bounds, .. } = var.access else {
        return None;
    };
    let candidates = match var.ty {
        VarType::Boolean => vec![1.0 - default],
        VarType::Integer => vec![default + 1.0, default - 1.0],
        VarType::Real if default == 0.0 => {
            vec![0.01 * bounds.max.min(1.0), 0.01 * bounds.min.max(-1.0)]
        }
        VarType::Real => vec![default * 1.05, default * 0.95],
    };
    candidates
        .into_iter()
        .find(|&v| v != default && bounds.contains(v))
}

fn same_mesh(a: &Simulation, b: &Simulation) -> bool {
    (0..=100).all(|i| {
        let phase = i as f64 / 100.0;
        a.system().mesh().sample(phase) == b.system().mesh().sample(phase)
    })
}

#[test]
fn a_rebuild_equals_a_fresh_build_for_every_parameter() {
    let mut base = Params::default();
    set_by_name(&mut base, "mesh.table_resolution", 64.0).unwrap();
    let reference = Simulation::new(base.clone()).unwrap();
    let (mut reused, mut rebuilt) = (Vec::new(), Vec::new());
    for var in variables::variables() {
        let Access::Param { get, .. } = var.access else {
            continue;
        };
        let Some(v) = other_value(var, get(&base)) else {
            continue;
        };
        let mut p = base.clone();
        set_by_name(&mut p, var.name, v).unwrap();
        let Ok(fresh) = Simulation::new(p.clone()) else {
            let mut again = reference.clone();
            assert!(again.rebuild(p, 0.0).is_err(), "{}", var.name);
            // Refused: unchanged.
            assert_eq!(again.params(), reference.params(), "{}", var.name);
            assert!(same_mesh(&again, &reference), "{}", var.name);
            continue;
        };
        let mut again = reference.clone();
        again.rebuild(p, 0.0).unwrap();
        assert!(
            same_mesh(&again, &fresh),
            "{} = {v}: the reused mesh differs",
            var.name
        );
        assert_eq!(again.state(), fresh.state(), "{}", var.name);
        assert_eq!(again.outputs(), fresh.outputs(), "{}", var.name);
        match again.mesh_builds() {
            1 => reused.push(var.name),
            2 => rebuilt.push(var.name),
            n => panic!("{}: {n} builds", var.name),
        }
        // A mesh parameter that changes the mesh must never be reused.
        if !same_mesh(&reference, &fresh) {
            assert_eq!(again.mesh_builds(), 2, "{}: stale mesh reused", var.name);
        }
    }
    for name in [
        "drive.torque",
        "load.torque",
        "pinion.mass",
        "mesh.damping_ratio",
        "solver.rel_tol",
    ] {
        assert!(
            reused.contains(&name),
            "{name} rebuilt the mesh: {reused:?}"
        );
    }
    for name in [
        "mesh.tip_clearance_coefficient",
        "pinion.teeth",
        "mesh.table_resolution",
    ] {
        assert!(
            rebuilt.contains(&name),
            "{name} did not rebuild the mesh: {rebuilt:?}"
        );
    }
}

/// `fmi2SetFMUstate` to a state with other parameters (`Simulation::restore`) keeps the mesh
/// unless a mesh parameter differs, and ends where a fresh simulation restored from the same
/// snapshot ends.
#[test]
fn restoring_a_snapshot_with_other_non_mesh_parameters_keeps_the_mesh() {
    let mut base = Params::default();
    set_by_name(&mut base, "mesh.table_resolution", 64.0).unwrap();
    let mut damped = base.clone();
    set_by_name(&mut damped, "mesh.damping_ratio", 0.05).unwrap();
    let mut other_mesh = base.clone();
    set_by_name(&mut other_mesh, "mesh.tip_clearance_coefficient", 0.3).unwrap();
    let mut saved = Simulation::new(damped.clone()).unwrap();
    saved.advance_to(1e-4).unwrap();
    let snap = saved.snapshot();

    let mut sim = Simulation::new(base.clone()).unwrap();
    sim.restore(&snap).unwrap();
    assert_eq!(
        sim.mesh_builds(),
        1,
        "the mesh was rebuilt for mesh.damping_ratio"
    );
    assert!(same_mesh(&sim, &saved));
    sim.advance_to(2e-4).unwrap();
    saved.advance_to(2e-4).unwrap();
    assert_eq!(sim.state(), saved.state());
    assert_eq!(sim.outputs(), saved.outputs());

    let mut sim = Simulation::new(other_mesh).unwrap();
    sim.restore(&snap).unwrap();
    assert_eq!(sim.mesh_builds(), 2, "a mesh of other parameters was kept");
    assert!(same_mesh(&sim, &saved));
}

//! The drivetrain drive mode against analytic rigid-body dynamics and against the nominal-speed
//! mode.

use beveloid::params::DriveMode;
use beveloid::params::Params;
use beveloid::simulation::Simulation;
use std::f64::consts::TAU;

fn base() -> Params {
    let mut p = Params::default();
    p.operating.torque_fluctuation = 0.0;
    p.model.roughness = false;
    p.model.friction = false;
    p
}

/// An unbalanced torque accelerates the pair as one rigid body:
/// ω̇_p = (T_p − T_g·N_p/N_g) / (J_p + J_g·(N_p/N_g)²).
#[test]
fn unbalanced_torque_accelerates_the_pair_as_a_rigid_body() {
    let mut p = base();
    p.model.drive_mode = DriveMode::Drivetrain;
    p.operating.speed = 1000.0 * TAU / 60.0;
    p.operating.drive_torque = 900.0;
    p.operating.load_torque = 1250.0;
    let ratio = p.pinion.teeth as f64 / p.gear.teeth as f64;
    let (jp, jg) = (p.pinion.body(&p.mesh).inertia, p.gear.body(&p.mesh).inertia);
    let j_eq = jp + jg * ratio * ratio;
    let accel = (p.operating.drive_torque - p.operating.load_torque * ratio) / j_eq;
    let mut sim = Simulation::new(p.clone()).unwrap();
    // Average the speed over whole mesh periods to remove the mesh vibration.
    let mean_speed = |sim: &mut Simulation, t0: f64, span: f64| {
        let n = 400;
        (1..=n)
            .map(|i| {
                sim.advance_to(t0 + span * i as f64 / n as f64).unwrap();
                sim.outputs().pinion.speed
            })
            .sum::<f64>()
            / n as f64
    };
    let span = 0.02;
    let w1 = mean_speed(&mut sim, 0.05, span);
    let w2 = mean_speed(&mut sim, 0.25, span);
    let measured = (w2 - w1) / 0.2;
    assert!(
        (measured - accel).abs() < 0.01 * accel.abs(),
        "ω̇ = {measured}, rigid body {accel}"
    );
    let o = sim.outputs();
    assert!(
        (o.gear.speed / o.pinion.speed - ratio).abs() < 1e-3,
        "speed ratio"
    );
}

/// With balanced torques at constant speed both drive modes give the same mesh response.
#[test]
fn drivetrain_mode_matches_the_nominal_speed_mode_at_constant_speed() {
    let stats = |mode: DriveMode| {
        let mut p = base();
        p.model.drive_mode = mode;
        let t_mesh = TAU / (p.operating.speed * p.pinion.teeth as f64);
        let mut sim = Simulation::new(p).unwrap();
        sim.advance_to(200.0 * t_mesh).unwrap();
        let n = 32 * 50;
        let v: Vec<f64> = (1..=n)
            .map(|i| {
                sim.advance_to((200.0 + i as f64 / 32.0) * t_mesh).unwrap();
                sim.outputs().mesh.dte
            })
            .collect();
        let mean = v.iter().sum::<f64>() / n as f64;
        let rms = (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64).sqrt();
        (mean, rms)
    };
    let (m1, r1) = stats(DriveMode::NominalSpeed);
    let (m2, r2) = stats(DriveMode::Drivetrain);
    assert!((m1 - m2).abs() < 1e-3 * m1, "mean dte {m1} vs {m2}");
    assert!((r1 - r2).abs() < 0.05 * r1, "rms dte {r1} vs {r2}");
}

/// In the nominal-speed mode the rigid rotation is imposed: friction losses make the paper's
/// torques (800 / 1250 N·m, exactly the teeth ratio) unbalanced, yet the torsional coordinates
/// stay vibratory instead of drifting away.
#[test]
fn nominal_speed_mode_holds_the_rigid_rotation_against_friction_losses() {
    let mut p = Params::default();
    p.operating.torque_fluctuation = 0.0;
    assert!(p.model.friction);
    let t_mesh = TAU / (p.operating.speed * p.pinion.teeth as f64);
    let mut sim = Simulation::new(p).unwrap();
    let mut worst = 0.0f64;
    for i in 1..=400 {
        sim.advance_to(i as f64 * t_mesh).unwrap();
        let o = sim.outputs();
        worst = worst.max(o.pinion.theta.abs());
        assert!(o.mesh.friction_force != 0.0 || i < 2, "friction must act");
    }
    // The vibratory twist is of the order of the mesh deflection over the base radius (~1e-3 rad).
    assert!(worst < 5e-3, "pinion twist {worst} rad");
}

/// The holding torque of the nominal-speed mode is the torque imbalance: without friction it
/// equals T_g·r_p/r_g − T_p at every instant; with friction its mean is the friction loss, a small
/// positive fraction of the driving torque (a mesh efficiency of 98–99.9 %).
#[test]
fn holding_torque_is_the_torque_imbalance_and_the_friction_loss() {
    let mut p = base();
    let ratio = p.pinion.teeth as f64 / p.gear.teeth as f64;
    p.operating.load_torque = 1300.0;
    let t_mesh = TAU / (p.operating.speed * p.pinion.teeth as f64);
    let mut sim = Simulation::new(p.clone()).unwrap();
    let imbalance = 1300.0 * ratio - p.operating.drive_torque;
    for i in 1..=50 {
        sim.advance_to(i as f64 * 0.37 * t_mesh).unwrap();
        let h = sim.outputs().holding_torque;
        assert!(
            (h - imbalance).abs() < 1e-9 * imbalance.abs(),
            "{h} vs {imbalance}"
        );
    }
    let mut f = Params::default();
    assert!(f.model.friction);
    f.operating.torque_fluctuation = 0.0;
    let mut sim = Simulation::new(f.clone()).unwrap();
    sim.advance_to(100.0 * t_mesh).unwrap();
    let n = 32 * 50;
    let mut sum = 0.0;
    for i in 1..=n {
        sim.advance_to((100.0 + i as f64 / 32.0) * t_mesh).unwrap();
        sum += sim.outputs().holding_torque;
    }
    // 800 / 1250 N·m is exactly the teeth ratio: the mean holding torque is the friction loss.
    let loss = sum / n as f64 / f.operating.drive_torque;
    assert!(
        loss > 1e-3 && loss < 0.02,
        "friction loss {loss} of the driving torque"
    );
}

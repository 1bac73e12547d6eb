//! The full mesh physics in the equations of motion: equivalence with the harmonic model when
//! switched off, friction that always dissipates, stiffness of the right magnitude, roughness
//! that scales with Ra, and the torque balance through the mesh.

use beveloid::dynamics::{GearPair, State, NDOF, NSTATE, THETA_G, THETA_P};
use beveloid::mesh::{self, Evaluation, HarmonicMesh, MeshExcitation, TabulatedMesh};
use beveloid::params::Params;
use beveloid::params::StiffnessModel;
use beveloid::simulation::Simulation;
use std::f64::consts::TAU;

fn mesh_period(p: &Params) -> f64 {
    TAU / (p.operating.speed * p.pinion.teeth as f64)
}

/// With roughness off, harmonic stiffness and a friction bound of zero, the geometry-based model
/// reproduces the pure harmonic model bit for bit.
#[test]
fn switched_off_mesh_physics_equals_the_harmonic_model() {
    let mut harmonic = Params::default();
    harmonic.mesh.stiffness_model = StiffnessModel::Harmonic;
    harmonic.model.roughness = false;
    harmonic.model.friction = false;
    let mut tabulated = harmonic.clone();
    tabulated.model.friction = true;
    tabulated.lubricant.friction_limit = 0.0;
    assert!(matches!(
        mesh::build(&harmonic).unwrap(),
        MeshExcitation::Harmonic(_)
    ));
    assert!(matches!(
        mesh::build(&tabulated).unwrap(),
        MeshExcitation::Tabulated(_)
    ));
    let mut a = Simulation::new(harmonic.clone()).unwrap();
    let mut b = Simulation::new(tabulated).unwrap();
    let t = mesh_period(&harmonic);
    for i in 1..=200 {
        a.advance_to(i as f64 * 0.37 * t).unwrap();
        b.advance_to(i as f64 * 0.37 * t).unwrap();
        let (oa, ob) = (a.outputs(), b.outputs());
        assert_eq!(oa.mesh.dte.to_bits(), ob.mesh.dte.to_bits(), "step {i}");
        assert_eq!(oa.pinion.bearing_force, ob.pinion.bearing_force, "step {i}");
    }
}

/// Friction forces and moments never put energy into the pair: their power on the absolute
/// velocities (rigid rotation included) is ≤ 0 at every phase and vibration state.
#[test]
fn friction_always_dissipates_and_respects_its_bound() {
    let p = Params::default();
    let mesh = mesh::build(&p).unwrap();
    let law = match Simulation::new(p.clone())
        .unwrap()
        .system()
        .friction()
        .clone()
    {
        beveloid::dynamics::FrictionLaw::None => panic!("friction must be on by default"),
        law => law,
    };
    let sys = GearPair::new(&p, mesh, law);
    let y0 = sys.initial_state(0.0);
    let mut rng = 0x1234_5678_u64;
    let mut next = || {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        (rng >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let (mut active, mut max_mu) = (0, 0.0f64);
    for k in 0..2000 {
        let t = k as f64 * mesh_period(&p) / 997.0;
        let mut y: State = y0;
        for i in 0..NDOF {
            y[NDOF + i] = next()
                * if i == THETA_P || i == THETA_G {
                    20.0
                } else {
                    0.2
                };
        }
        let m = sys.mesh_state(t, &y);
        // Friction power: the two moments on the absolute speeds plus the translations.
        let power = m.friction_moment_pinion * m.speeds[0]
            + m.friction_moment_gear * m.speeds[1]
            + friction_translation_power(&sys, &y);
        assert!(
            power <= 1e-9 * m.force.abs(),
            "friction power {power} W at t = {t}"
        );
        for i in 0..m.sample.pairs_in_contact {
            assert!(m.mu[i] >= 0.0 && m.mu[i] <= p.lubricant.friction_limit);
            max_mu = max_mu.max(m.mu[i]);
        }
        if m.friction_force != 0.0 {
            active += 1;
        }
    }
    assert!(active > 1000, "friction active in {active} of 2000 states");
    assert!(max_mu > 0.01, "largest μ {max_mu}");
}

/// Power of the friction force on the translational velocities, from the equations of motion:
/// the difference of the right-hand sides with and without friction, times the masses.
fn friction_translation_power(sys: &GearPair, y: &State) -> f64 {
    let mut frictionless = sys.clone();
    frictionless.set_friction(beveloid::dynamics::FrictionLaw::None);
    let (mut a, mut b) = ([0.0; NSTATE], [0.0; NSTATE]);
    beveloid::solver::OdeSystem::rhs(sys, 0.0, y, &mut a);
    beveloid::solver::OdeSystem::rhs(&frictionless, 0.0, y, &mut b);
    let p = Params::default();
    let masses = [
        p.pinion.mass,
        p.pinion.mass,
        p.pinion.mass,
        0.0,
        p.gear.mass,
        p.gear.mass,
        p.gear.mass,
        0.0,
    ];
    (0..NDOF)
        .map(|i| masses[i] * (a[NDOF + i] - b[NDOF + i]) * y[NDOF + i])
        .sum()
}

#[test]
fn default_mesh_stiffness_has_the_iso_order_of_magnitude() {
    let p = Params::default();
    let harmonic = HarmonicMesh::from_params(&p).without_ste();
    let t = TabulatedMesh::build(&p, harmonic).unwrap();
    // Along the normal, per mm of face width, in N/(mm·µm): ISO 6336 c_γ ≈ 20 (transverse).
    let per_width = t.mean_stiffness() / p.mesh.face_width * 1e-9;
    assert!(
        (12.0..35.0).contains(&per_width),
        "mean mesh stiffness {per_width} N/(mm·µm)"
    );
    assert!(
        t.contact_ratio() > 1.5,
        "contact ratio {}",
        t.contact_ratio()
    );
}

/// The fast table (interpolated slice stiffness, tabulated flank profiles) agrees with the exact
/// evaluation at every contact: stiffness to 1e-11 relative (required 1e-6), STE and backlash to
/// 2e-6 Ra (1e-6 of each flank's Ra per flank; required 1e-3 Ra), pair data to rounding; on the default crossed beveloid pair, a
/// spur pair, and seeded flanks of different Ra.
#[test]
fn fast_table_matches_the_exact_evaluation() {
    let mut spur = Params::default();
    for g in [&mut spur.pinion, &mut spur.gear] {
        (g.helix_angle, g.cone_angle) = (0.0, 0.0);
    }
    let mut seeded = Params::default();
    seeded.surface.seed = 42;
    (seeded.pinion.ra, seeded.gear.ra) = (0.4e-6, 0.8e-6);
    seeded.mesh.table_resolution = 1024;
    for (name, p) in [
        ("default", Params::default()),
        ("spur", spur),
        ("seeded", seeded),
    ] {
        let h = HarmonicMesh::from_params(&p).without_ste();
        let fast = TabulatedMesh::build(&p, h.clone()).unwrap();
        let again = TabulatedMesh::build(&p, h.clone()).unwrap();
        let exact = TabulatedMesh::build_with(&p, h, Evaluation::Exact).unwrap();
        assert_eq!(fast.contact_ratio(), exact.contact_ratio());
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
        assert!(rel(fast.mean_stiffness(), exact.mean_stiffness()) < 1e-11);
        let ra = p.pinion.ra.min(p.gear.ra);
        let res = fast.resolution();
        let (mut dk, mut de, mut db, mut ds, mut scale): (f64, f64, f64, f64, f64) =
            (0.0, 0.0, 0.0, 0.0, 0.0);
        for i in 0..2 * res {
            let phase = i as f64 / (2 * res) as f64;
            let (a, b) = (fast.sample(phase), exact.sample(phase));
            assert_eq!(a, again.sample(phase), "{name}: deterministic build");
            dk = dk.max(rel(a.stiffness, b.stiffness));
            de = de.max((a.ste - b.ste).abs());
            db = db.max((a.backlash - b.backlash).abs());
            ds = ds.max((a.ste_slope - b.ste_slope).abs());
            scale = scale.max(b.ste.abs());
            assert_eq!(a.pairs_in_contact, b.pairs_in_contact, "{name} {phase}");
            for (x, y) in a.pairs.iter().zip(&b.pairs) {
                assert!(rel(x.share + 1.0, y.share + 1.0) < 1e-11, "{name} {phase}");
                // Stiffness-weighted means: equal to rounding.
                for (u, v) in [
                    (x.position, y.position),
                    (x.rho_pinion, y.rho_pinion),
                    (x.rho_gear, y.rho_gear),
                    (x.length, y.length),
                ] {
                    assert!((u - v).abs() < 1e-15, "{name} {phase}");
                }
            }
        }
        eprintln!(
            "{name}: stiffness {dk:.1e} relative, STE {:.1e} Ra, backlash {:.1e} Ra, STE slope \
             {:.1e} Ra per cycle (STE up to {:.1} Ra)",
            de / ra,
            db / ra,
            ds / ra,
            scale / ra
        );
        assert!(scale > 0.1 * ra, "{name}: the roughness is present");
        assert!(dk < 1e-11, "{name}: stiffness {dk:e}");
        assert!(
            de < 2e-6 * ra && db < 2e-6 * ra,
            "{name}: STE {de:e}, backlash {db:e}"
        );
        // The Hermite slope of the grid STE amplifies the grid error by at most ~4 per cell.
        assert!(ds < 1e-5 * ra * res as f64, "{name}: STE slope {ds:e}");
    }
}

/// The fractal STE grows in proportion to Ra (G is calibrated to Ra), and the backlash never
/// falls below b₀.
#[test]
fn roughness_excitation_scales_with_ra() {
    let rms_ste = |ra: f64| {
        let mut p = Params::default();
        p.pinion.ra = ra;
        p.gear.ra = ra;
        p.mesh.ste_amplitude = 0.0;
        let h = HarmonicMesh::new(1.0, [0.0; 3], [0.0; 3], 0.0, 0.0, p.mesh.backlash0);
        let t = TabulatedMesh::build(&p, h).unwrap();
        let n = 4000;
        let samples: Vec<_> = (0..n).map(|i| t.sample(i as f64 / n as f64)).collect();
        assert!(samples.iter().all(|s| s.backlash >= p.mesh.backlash0));
        let mean = samples.iter().map(|s| s.ste).sum::<f64>() / n as f64;
        (samples.iter().map(|s| (s.ste - mean).powi(2)).sum::<f64>() / n as f64).sqrt()
    };
    let (a, b) = (rms_ste(0.4e-6), rms_ste(1.6e-6));
    assert!(a > 1e-9, "fractal STE must be present: rms {a}");
    // D depends weakly on Ra, so the ratio is close to, not exactly, 4.
    assert!((b / a - 4.0).abs() < 0.8, "rms STE ratio {}", b / a);
}

/// Over whole mesh cycles the mean mesh force times the pinion's moment arm balances the mean
/// driving torque (the torque fluctuation averages out over whole revolutions).
#[test]
fn mean_mesh_force_balances_the_driving_torque() {
    let mut p = Params::default();
    p.operating.torque_fluctuation = 0.0;
    p.model.friction = false;
    let mut sim = Simulation::new(p.clone()).unwrap();
    let arm = sim.system().normal()[THETA_P];
    let t = mesh_period(&p);
    sim.advance_to(100.0 * t).unwrap();
    let n = 32 * 100;
    let mut sum = 0.0;
    for i in 1..=n {
        sim.advance_to((100.0 + i as f64 / 32.0) * t).unwrap();
        sum += sim.outputs().mesh.force;
    }
    let mean = sum / n as f64;
    let expected = p.operating.drive_torque / arm;
    assert!(
        (mean - expected).abs() < 0.01 * expected,
        "mean force {mean} N, torque balance {expected} N"
    );
}

/// Share of the loaded samples (pairs in contact away from the pitch point, over 10 mesh cycles
/// after 20) whose friction coefficient sits at the bound, at flank roughness Ra.
fn friction_at_bound(ra: f64) -> f64 {
    let mut p = Params::default();
    p.pinion.ra = ra;
    p.gear.ra = ra;
    let t = mesh_period(&p);
    let mut sim = Simulation::new(p.clone()).unwrap();
    sim.advance_to(20.0 * t).unwrap();
    let (mut loaded, mut bound) = (0, 0);
    for i in 1..=1000 {
        sim.advance_to((20.0 + i as f64 / 100.0) * t).unwrap();
        let o = sim.outputs();
        for mu in o.mesh.pair_friction {
            if mu > 0.0 {
                loaded += 1;
                bound += (mu == p.lubricant.friction_limit) as usize;
            }
        }
    }
    bound as f64 / loaded as f64
}

/// The Xu–Kahraman regression on the default pair: below Ra ≈ 1.4 µm the friction coefficient
/// stays under the 0.1 bound everywhere, above it the bound holds μ over most of the contact
/// (the regression's exp(exp(S)) growth is cut, not extrapolated).
#[test]
fn friction_saturates_at_its_bound_above_the_fitted_roughness() {
    let (smooth, mid, rough) = (
        friction_at_bound(0.8e-6),
        friction_at_bound(1.4e-6),
        friction_at_bound(2.0e-6),
    );
    println!("share of loaded pair samples at the friction bound: Ra 0.8 um {smooth:.3}, 1.4 um {mid:.3}, 2.0 um {rough:.3}");
    assert_eq!(smooth, 0.0);
    assert!(rough > 0.7, "{rough}");
}

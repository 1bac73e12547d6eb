//! Each flank's roughness enters the mesh once, on its own side of the dead zone (issue 11).

use beveloid::analysis::spectrum::fft_in_place;
use beveloid::dynamics::{NDOF, THETA_P};
use beveloid::mesh::{HarmonicMesh, MeshSample, TabulatedMesh};
use beveloid::params::{ContactModel, StiffnessModel};
use beveloid::params::{GearParams, Params};
use beveloid::simulation::Simulation;
use beveloid::surface::{Phases, SurfaceSpec, ToothSurfaces};
use std::f64::consts::TAU;

fn mesh_period(p: &Params) -> f64 {
    TAU / (p.operating.speed * p.pinion.teeth as f64)
}

/// FNV-1a over the bits of δ, F_m and the bearing forces sampled at 400 instants, and the
/// number of samples in coast contact.
fn fingerprint(p: Params) -> (u64, usize) {
    let mut sim = Simulation::new(p.clone()).unwrap();
    let t = mesh_period(&p);
    let mut h = 0xcbf2_9ce4_8422_2325_u64;
    let mut coast = 0;
    for i in 1..=400 {
        sim.advance_to(i as f64 * 0.13 * t).unwrap();
        let o = sim.outputs();
        coast += (o.mesh.contact == -1) as usize;
        for x in [
            o.mesh.dte,
            o.mesh.force,
            o.pinion.bearing_force[0],
            o.gear.bearing_force[1],
        ] {
            for b in x.to_bits().to_le_bytes() {
                h = (h ^ b as u64).wrapping_mul(0x0100_0000_01b3);
            }
        }
    }
    (h, coast)
}

/// Smooth flanks: the new dead zone gives the same trajectories bit for bit as before issue 11
/// (fingerprints recorded on main before the change, with the symmetric backlash function of
/// the previous formulation), in steady drive contact and in an impacting case that reaches the
/// coast flanks. Re-recorded since with the dead-zone formulation unchanged: when the physics
/// moved from the platform's C math library to the pure-Rust `libm` (the same bits on every
/// platform), when the harmonic STE became one sincos of the reduced phase (last-bit
/// changes; the impacting case then has 15 instead of 14 coast-contact samples), and when the
/// right-hand side took the friction law in its tabulated split form (issue 16: μ changes by
/// at most 6e-8 relative, the friction force by 4e-11 of the mesh force,
/// `benches/friction_accuracy.rs`; the impacting case, which amplifies last-bit changes, then
/// has 13 coast-contact samples), and when the step-size controller took its powers as one
/// exp of logarithms (issue 16: step sizes change at rounding level; against an rtol 1e-10 run
/// the steady case's DTE is 2.5e-10 m off before and after, the two differ by 3.1e-11 m; the
/// impacting case is as far from that reference as before, now with 12 coast-contact samples,
/// the reference has 14), and when the right-hand side's friction took table-driven ln and e^x
/// and the harmonic STE became part of the mesh table (issue 16: against an rtol 1e-10 run the
/// steady case's DTE is 2.50e-10 m off, 2.49e-10 m before, old and new 2.9e-11 m apart; the
/// impacting case as far from the reference as before, 4.8e-5 m against 3.7e-5 m, with 16
/// coast-contact samples, the reference 14), and when the accepted steps' size came from
/// Söderlind's H211PI filter instead of Hairer's PI controller (issue 16: against an rtol 1e-10
/// run the steady case's DTE is 1.66e-10 m off, 2.49e-10 m before; the impacting case 4.9e-5 m,
/// 5.2e-5 m before, with 13 coast-contact samples, 16 before, the reference 14).
#[test]
fn smooth_flanks_are_unchanged_bit_for_bit() {
    let mut steady = Params::default();
    steady.model.roughness = false;
    let mut impacting = steady.clone();
    impacting.mesh.ste_amplitude = 100e-6;
    impacting.operating.drive_torque = 40.0;
    impacting.operating.load_torque = 62.5;
    let a = fingerprint(steady);
    let b = fingerprint(impacting);
    assert_eq!(a, (16986169577951290365, 0));
    assert_eq!(b, (5680713774152804195, 13));
}

/// V·q of the current state: the relative displacement along the mesh normal (m).
fn normal_displacement(sim: &Simulation) -> f64 {
    let v = sim.system().normal();
    (0..NDOF).map(|i| v[i] * sim.state()[i]).sum()
}

/// A torsional pair with a constant, very stiff mesh (k = 1e12 N/m, mesh mode ≈ 130 kHz) driven
/// slowly (250 rpm: the roughness excites far below the mesh mode), rough flanks with independent
/// phases, no friction.
fn stiff_rough(ra: f64, torque_sign: f64) -> Params {
    let mut p = Params::default();
    p.pinion.ra = ra;
    p.gear.ra = ra;
    p.surface.seed = 7;
    p.model.friction = false;
    p.model.translational_dofs = false;
    p.mesh.stiffness_model = StiffnessModel::Harmonic;
    p.mesh.k_mean = 1e12;
    p.mesh.k_amp = [0.0; 3];
    p.mesh.ste_amplitude = 0.0;
    p.mesh.damping_ratio = 0.1;
    p.operating.speed = 250.0 * std::f64::consts::PI / 30.0;
    p.operating.drive_torque *= torque_sign;
    p.operating.load_torque *= torque_sign;
    p.solver.max_step = 2e-6;
    p
}

/// Stiff-mesh limit: the loaded flank follows its own roughness exactly. Driven on the drive
/// flanks, V·q = b₀ + e_r(t) + F/k; driven on the coast flanks (torques reversed), V·q =
/// −b_c(t) + F/k, b_c the coast clearance, with no trace of the drive flanks' roughness. F/k is
/// ~1e-8 m here; the roughness swings by micrometres. (Before issue 11, with one b on both sides,
/// the drive-loaded V·q followed b₀ + e_r + b_c − b₀ instead.)
#[test]
fn stiff_mesh_loaded_flank_follows_its_roughness() {
    for sign in [1.0, -1.0] {
        let p = stiff_rough(1.6e-6, sign);
        let mut sim = Simulation::new(p.clone()).unwrap();
        let t = mesh_period(&p);
        let b0 = p.mesh.backlash0;
        let arm = sim.system().normal()[THETA_P];
        let c_m = sim.system().mesh_damping();
        sim.advance_to(2.0 * t).unwrap();
        let (mut worst, mut swing_lo, mut swing_hi) = (0.0f64, f64::MAX, f64::MIN);
        let (mut other_lo, mut other_hi) = (f64::MAX, f64::MIN);
        for i in 1..=400 {
            sim.advance_to((2.0 + i as f64 / 100.0) * t).unwrap();
            let o = sim.outputs();
            let x = normal_displacement(&sim);
            // Mean static deflection under the mean torque, not the instantaneous f(δ).
            let static_deflection = p.operating.drive_torque / arm / p.mesh.k_mean;
            let (expected, other) = if sign > 0.0 {
                assert_eq!(o.mesh.contact, 1);
                (b0 + o.mesh.ste, -o.mesh.backlash)
            } else {
                assert_eq!(o.mesh.contact, -1);
                (-o.mesh.backlash, b0 + o.mesh.ste)
            };
            let r = x - static_deflection - expected;
            worst = worst.max(r.abs());
            other_lo = other_lo.min(other);
            other_hi = other_hi.max(other);
            swing_lo = swing_lo.min(expected);
            swing_hi = swing_hi.max(expected);
            // The deflection output is what the stiffness multiplies.
            let elastic = (o.mesh.force - c_m * o.mesh.dte_rate) / o.mesh.stiffness;
            assert!((o.mesh.deflection - elastic).abs() < 1e-9 * elastic.abs());
        }
        let swing = swing_hi - swing_lo;
        assert!(
            swing > 1e-6,
            "the loaded flank's roughness must swing: {swing:e}"
        );
        assert!(
            worst < 0.01 * swing,
            "side {sign}: |V.q - F/k - expected| = {worst:e} m, swing {swing:e} m"
        );
        // The other side's roughness swings as much: following it instead would fail the bound.
        let other_swing = other_hi - other_lo;
        assert!(other_swing > 0.3 * swing, "side {sign}: {other_swing:e}");
        println!("side {sign}: residual {worst:e} m, loaded-flank swing {swing:e} m, other flanks' swing {other_swing:e} m");
    }
}

/// (mesh.deflection, mesh.ste) over `cycles` whole mesh cycles at `per_cycle` samples per cycle,
/// after a transient of 30 cycles, for the default pair at flank roughness Ra.
fn deflection_and_ste(ra: f64, cycles: usize, per_cycle: usize) -> (Vec<f64>, Vec<f64>) {
    let mut p = Params::default();
    p.pinion.ra = ra;
    p.gear.ra = ra;
    let t = mesh_period(&p);
    let mut sim = Simulation::new(p).unwrap();
    sim.advance_to(30.0 * t).unwrap();
    let (mut d, mut e) = (Vec::new(), Vec::new());
    for i in 1..=cycles * per_cycle {
        sim.advance_to((30.0 + i as f64 / per_cycle as f64) * t)
            .unwrap();
        let o = sim.outputs();
        d.push(o.mesh.deflection);
        e.push(o.mesh.ste);
    }
    (d, e)
}

/// RMS of the part of a periodic record above `cutoff` (Hz) by its DFT (the record spans whole
/// periods, so there is no leakage).
fn rms_above(x: &[f64], sample_rate: f64, cutoff: f64) -> f64 {
    let n = x.len();
    let (mut re, mut im) = (x.to_vec(), vec![0.0; n]);
    fft_in_place(&mut re, &mut im);
    let df = sample_rate / n as f64;
    let power: f64 = (1..n / 2)
        .filter(|&k| k as f64 * df > cutoff)
        .map(|k| 2.0 * (re[k] * re[k] + im[k] * im[k]))
        .sum();
    (power).sqrt() / n as f64
}

/// Above the mesh modes the gears cannot follow the roughness, so the drive flanks' roughness
/// goes into the elastic deflection: between Ra 0.2 and 3 µm the change of `mesh.deflection`
/// above the modes is of the order of the change of the STE (before issue 11 it was ~6 % of it,
/// the roughness cancelling between STE and backlash).
#[test]
fn rough_flanks_reach_the_elastic_deflection_above_the_mesh_modes() {
    let (cycles, per_cycle) = (16, 256);
    let (d_lo, e_lo) = deflection_and_ste(0.2e-6, cycles, per_cycle);
    let (d_hi, e_hi) = deflection_and_ste(3e-6, cycles, per_cycle);
    let p = Params::default();
    let sim = Simulation::new(p.clone()).unwrap();
    let sys = sim.system();
    let f_mode = (sys.mesh().mean_stiffness() / sys.equivalent_mass()).sqrt() / TAU;
    let cutoff = 3.0 * f_mode;
    let rate = per_cycle as f64 / mesh_period(&p);
    let diff = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x - y).collect::<Vec<_>>();
    let dd = rms_above(&diff(&d_hi, &d_lo), rate, cutoff);
    let de = rms_above(&diff(&e_hi, &e_lo), rate, cutoff);
    let ratio = dd / de;
    println!(
        "mesh mode {f_mode:.0} Hz, cutoff {cutoff:.0} Hz: rms change above it of the deflection {dd:e} m, of the STE {de:e} m, ratio {ratio:.3}"
    );
    assert!(
        de > 1e-8,
        "the STE must change with Ra above the modes: {de:e}"
    );
    assert!((0.7..1.3).contains(&ratio), "ratio {ratio}");
}

/// The fractal STE of a parameter set over one mesh cycle at the table's grid points (harmonic STE
/// off), with the samples.
fn fractal_ste(p: &Params) -> Vec<MeshSample> {
    let h = HarmonicMesh::from_params(p).without_ste();
    let t = TabulatedMesh::build(p, h).unwrap();
    let n = p.mesh.table_resolution as usize;
    (0..n).map(|i| t.sample(i as f64 / n as f64)).collect()
}

fn peak_to_peak(x: impl Iterator<Item = f64>) -> f64 {
    let (lo, hi) = x.fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(v), b.max(v)));
    hi - lo
}

/// Pointwise contact model on a spur pair (all slices alike): at every grid point the STE and the
/// coast clearance are the pair-stiffness-weighted means of Z_p(u) + Z_g(u) and of the coast gaps,
/// u = s − s_A the roll distance from the start of the path of contact, s_A from the involute
/// geometry computed here (the gear's tip circle), the flank profiles built here from Ra.
#[test]
fn pointwise_contact_model_is_the_flank_heights_at_the_contact_points() {
    let mut p = Params::default();
    for g in [&mut p.pinion, &mut p.gear] {
        g.helix_angle = 0.0;
        g.cone_angle = 0.0;
        g.ra = 1.6e-6;
    }
    p.surface.contact_model = ContactModel::Pointwise;
    p.surface.seed = 3;
    p.mesh.slices = 5;
    p.mesh.table_resolution = 1024;
    // Standard spur involutes (no shift): radii along the line of action.
    let (m, alpha) = (p.mesh.normal_module, p.mesh.normal_pressure_angle);
    let radii = |n: u32| {
        let r = m * n as f64 / 2.0;
        (r, r + m * p.mesh.addendum_coefficient, r * alpha.cos())
    };
    let ((rp, rap, rbp), (rg, rag, rbg)) = (radii(p.pinion.teeth), radii(p.gear.teeth));
    let s_a = -((rag * rag - rbg * rbg).sqrt() - rg * alpha.sin());
    let s_e = (rap * rap - rbp * rbp).sqrt() - rp * alpha.sin();
    let spec = |g: &GearParams| {
        SurfaceSpec::from_ra(
            g.ra,
            s_e - s_a,
            p.surface.cutoff_wavelength,
            Phases::Deterministic,
        )
    };
    let flanks = ToothSurfaces::new(
        &spec(&p.pinion),
        &spec(&p.gear),
        Phases::Seeded(p.surface.seed),
    )
    .unwrap();
    let b0 = p.mesh.backlash0;
    let (mut worst_e, mut worst_b) = (0.0f64, 0.0f64);
    let samples = fractal_ste(&p);
    for smp in &samples {
        let pairs = &smp.pairs[..smp.pairs_in_contact];
        let w: f64 = pairs.iter().map(|q| q.share).sum();
        let e: f64 = pairs
            .iter()
            .map(|q| q.share * flanks.ste(q.position - s_a))
            .sum::<f64>()
            / w;
        let b: f64 = pairs
            .iter()
            .map(|q| q.share * flanks.backlash(b0, q.position - s_a))
            .sum::<f64>()
            / w;
        worst_e = worst_e.max((smp.ste - e).abs());
        worst_b = worst_b.max((smp.backlash - b).abs());
    }
    let pp = peak_to_peak(samples.iter().map(|s| s.ste));
    let single = peak_to_peak((0..=4000).map(|k| flanks.ste((s_e - s_a) * k as f64 / 4000.0)));
    println!("spur pointwise: STE p-p {pp:e} m (Z_p + Z_g of one pair along the path: {single:e} m), worst |e - e_expected| {worst_e:e}, |b - b_expected| {worst_b:e}");
    assert!(pp > 3e-6, "{pp:e}");
    assert!(
        worst_e < 1e-4 * pp && worst_b < 1e-4 * pp,
        "{worst_e:e} {worst_b:e}"
    );
}

/// Scale of the two contact models on the default pair at Ra 1.6 µm: the pointwise STE swings by
/// several times the line average (issue 11: about 14–25 µm pointwise vs 3 µm line-averaged),
/// the default (line average) is unchanged.
#[test]
fn pointwise_ste_is_several_times_the_line_average() {
    let mut p = Params::default();
    assert_eq!(p.surface.contact_model, ContactModel::LineAverage);
    p.pinion.ra = 1.6e-6;
    p.gear.ra = 1.6e-6;
    let line = peak_to_peak(fractal_ste(&p).iter().map(|s| s.ste));
    p.surface.contact_model = ContactModel::Pointwise;
    let point = peak_to_peak(fractal_ste(&p).iter().map(|s| s.ste));
    p.surface.seed = 5;
    let point_seeded = peak_to_peak(fractal_ste(&p).iter().map(|s| s.ste));
    p.surface.contact_model = ContactModel::LineAverage;
    let line_seeded = peak_to_peak(fractal_ste(&p).iter().map(|s| s.ste));
    println!(
        "Ra 1.6 um, STE peak-to-peak: line average {line:e} m, pointwise {point:e} m (seed 0); seed 5: {line_seeded:e} m, {point_seeded:e} m"
    );
    assert!(point > 3.0 * line, "{point:e} vs {line:e}");
}

/// The fractal STE is continuous across the end of the mesh cycle, where the table wraps
/// (φ = 1 is φ = 0 with the slot labels shifted by one): for both contact models the jump
/// from φ = 1 − ε to φ = 1 + ε is no larger than the change over one grid cell elsewhere. The
/// Poincaré section sits at integer φ, so a step there would split a periodic orbit's
/// section in two.
#[test]
fn fractal_ste_is_continuous_across_the_cycle_wrap() {
    for (model, helix) in [
        (ContactModel::LineAverage, true),
        (ContactModel::Pointwise, true),
        (ContactModel::Pointwise, false),
    ] {
        let mut p = Params::default();
        p.pinion.ra = 1.6e-6;
        p.gear.ra = 1.6e-6;
        p.surface.contact_model = model;
        if !helix {
            for g in [&mut p.pinion, &mut p.gear] {
                g.helix_angle = 0.0;
                g.cone_angle = 0.0;
            }
        }
        let h = HarmonicMesh::from_params(&p).without_ste();
        let t = TabulatedMesh::build(&p, h).unwrap();
        let n = p.mesh.table_resolution as usize;
        let cell = (1..n)
            .map(|i| {
                (t.sample(i as f64 / n as f64).ste - t.sample((i - 1) as f64 / n as f64).ste).abs()
            })
            .fold(0.0f64, f64::max);
        let eps = 1e-9;
        let wrap = (t.sample(1.0 + eps).ste - t.sample(1.0 - eps).ste).abs();
        println!("contact model {model:?}, helix {helix}: jump across the wrap {wrap:e} m, largest grid-cell change {cell:e} m");
        assert!(
            wrap <= cell,
            "contact model {model:?}: {wrap:e} vs {cell:e}"
        );
    }
}

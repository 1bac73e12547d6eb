//! Physics checks of the stiffness table against independent calculations.

use super::*;
use crate::geometry::{GearSpec, PairSpec};
use std::f64::consts::PI;

const E: f64 = 206e9;
const NU: f64 = 0.3;
const M: f64 = 3e-3;
const B: f64 = 0.02;

fn spur_spec(slices: usize) -> PairSpec {
    PairSpec::new(GearSpec::new(32, M, B), GearSpec::new(50, M, B), slices)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Composite Simpson rule with `n` (even) panels.
fn simpson(a: f64, b: f64, n: usize, f: impl Fn(f64) -> f64) -> f64 {
    let h = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for i in 1..n {
        s += f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

fn inv(a: f64) -> f64 {
    a.tan() - a
}

/// Independent compliance times width (m²/N) of a standard-rack spur tooth (N teeth, shift x,
/// bore radius r_int) loaded at roll distance `rho`: the involute is traced in Cartesian
/// coordinates as a function of the radius, the force direction is the curve's numerical
/// normal, and the beam energies are integrated over the height with Simpson's rule.
fn independent_tooth(n: f64, x: f64, r_int: f64, rho: f64) -> f64 {
    let a0 = 20f64.to_radians();
    let (r, rb) = (M * n / 2.0, M * n / 2.0 * a0.cos());
    let rf = r - (1.25 - x) * M;
    // Polar angle of the flank from the tooth centre line at radius R.
    let psi_b = (PI * M / 2.0 + 2.0 * x * M * a0.tan()) / (2.0 * r) + inv(a0);
    let psi = |rr: f64| psi_b - inv((rb / rr).min(1.0).acos());
    let point = |rr: f64| (rr * psi(rr).sin(), rr * psi(rr).cos());
    let rc = (rb * rb + rho * rho).sqrt();
    let (hc, yc) = point(rc);
    let d = 1e-7 * rc;
    let (p1, p2) = (point(rc - d), point(rc + d));
    let (tx, ty) = (p2.0 - p1.0, p2.1 - p1.1);
    // Inward normal (towards the centre line), the direction of the force on the tooth.
    let (mut nx, mut ny) = (ty, -tx);
    if nx > 0.0 {
        (nx, ny) = (-nx, -ny);
    }
    let a1 = (-ny).atan2(-nx);
    let (s1, c1) = a1.sin_cos();
    let moment = |y: f64| c1 * (yc - y) - s1 * hc;
    let g = E / (2.0 * (1.0 + NU));
    // Energy densities per unit force² at height y with half thickness h.
    let dens = |y: f64, h: f64| {
        let i = (2.0 * h).powi(3) / 12.0;
        moment(y).powi(2) / (E * i) + 1.2 * c1 * c1 / (g * 2.0 * h) + s1 * s1 / (E * 2.0 * h)
    };
    let lo = rb.max(rf);
    let dy_dr = |rr: f64| {
        let alpha = (rb / rr).min(1.0).acos();
        psi(rr).cos() + rr * psi(rr).sin() * alpha.sin() / rb
    };
    let mut c = simpson(lo, rc, 4000, |rr| {
        let (h, y) = point(rr);
        dens(y, h) * dy_dr(rr)
    });
    if rf < rb {
        let hb = rb * psi_b.sin();
        let (y0, y1) = ((rf * rf - hb * hb).sqrt(), rb * psi_b.cos());
        c += simpson(y0, y1, 200, |y| dens(y, hb));
    }
    // Sainsot fillet-foundation with docs/model.md's θ_f, re-typed here.
    let rho_s = 0.25 / (1.0 - a0.sin());
    let theta = (PI / 2.0 + 2.0 * a0.tan() * (1.0 - rho_s) + 2.0 * rho_s / a0.cos()) / n;
    let hf = rf / r_int;
    let poly = |k: [f64; 6]| {
        k[0] / theta.powi(2) + k[1] * hf * hf + k[2] * hf / theta + k[3] / theta + k[4] * hf + k[5]
    };
    let l = poly([-5.574e-5, -1.9986e-3, -2.3015e-4, 4.7702e-3, 0.0271, 6.8045]);
    let m = poly([60.111e-5, 28.100e-3, -83.431e-4, -9.9256e-3, 0.1624, 0.9086]);
    let p = poly([-50.952e-5, 185.50e-3, 0.0538e-4, 53.300e-3, 0.2895, 0.9236]);
    let q = poly([
        -6.2042e-5, 9.0889e-3, -4.0964e-4, 7.8297e-3, -0.1472, 0.6904,
    ]);
    // The force line crosses the centre line at y_c − h_c tan α_1.
    let u = (yc - hc * a1.tan() - rf) / (2.0 * rf * theta);
    c + c1 * c1 / E * (l * u * u + m * u + p * (1.0 + q * a1.tan().powi(2)))
}

/// Independent single-pair stiffness (N/m) of the 32/50 spur pair at pinion roll `rho_p`.
fn independent_pair(rho_p: f64, width: f64) -> f64 {
    let a0 = 20f64.to_radians();
    let loa = 0.123 * a0.sin();
    let hertz = 4.0 * (1.0 - NU * NU) / (PI * E);
    let c = hertz
        + independent_tooth(32.0, 0.0, 0.5 * M * (16.0 - 1.25), rho_p)
        + independent_tooth(50.0, 0.0, 0.5 * M * (25.0 - 1.25), loa - rho_p);
    width / c
}

#[test]
fn spur_contact_ratio_matches_the_iso_formula() {
    let t = MeshCycleTable::build(&spur_spec(1), 64).unwrap();
    let a = 20f64.to_radians();
    let (ra1, ra2) = (0.051, 0.078);
    let (rb1, rb2) = (0.048 * a.cos(), 0.075 * a.cos());
    let eps = ((ra1 * ra1 - rb1 * rb1).sqrt() + (ra2 * ra2 - rb2 * rb2).sqrt() - 0.123 * a.sin())
        / (PI * M * a.cos());
    assert!(
        (t.contact_ratio() - eps).abs() < 1e-12,
        "{} vs {eps}",
        t.contact_ratio()
    );
    assert!((eps - 1.7112).abs() < 1e-4);
    assert_eq!(t.pairs(), 3);
}

#[test]
fn spur_pair_stiffness_matches_an_independent_beam_integration() {
    let t = MeshCycleTable::build(&spur_spec(1), 200).unwrap();
    let g = t.geometry();
    let sl = &g.slices[0];
    // Pinion root below its base circle (straight segment), gear root above its base circle.
    assert!(sl.pinion.root_radius < sl.pinion.base_radius);
    assert!(sl.gear.root_radius > sl.gear.base_radius);
    let model = SliceStiffness::new(sl, &g.spec);
    let gl = GaussLegendre::new();
    for f in [0.0, 0.2, 0.5, 0.8, 1.0] {
        let rho = sl.start_roll + f * (sl.end_roll - sl.start_roll);
        let (ours, theirs) = (model.stiffness(rho, &gl), independent_pair(rho, B));
        assert!(rel(ours, theirs) < 2e-5, "at {f}: {ours:e} vs {theirs:e}");
    }
    // Single pair at the pitch point: per mm of face width, against ISO 6336's c' ≈ 14.
    let k1 = model.stiffness(sl.pitch_roll, &gl);
    assert!(rel(k1, independent_pair(sl.pitch_roll, B)) < 2e-5);
    let c1 = k1 * 1e-6 / (B * 1e3);
    // ISO 6336-1 c'_th = 1/q' (x = 0) times C_M = 0.8 for solid gears.
    let q: f64 = 0.04723 + 0.15551 / 32.0 + 0.25791 / 50.0;
    let c_iso = 0.8 / q;
    assert!((c_iso - 13.97).abs() < 0.05);
    // Analytical potential-energy models scatter ±40 % around ISO's empirical value.
    assert!((8.0..25.0).contains(&c1), "single-pair {c1} N/(mm·µm)");
    assert!(rel(c1, c_iso) < 0.4, "single-pair {c1} vs ISO {c_iso}");

    // Double contact at φ = 0.1: two pairs one base pitch apart, in parallel.
    let i = 20;
    let rho = g.roll_start + 0.1 * g.base_pitch;
    let k2 = independent_pair(rho, B) + independent_pair(rho + g.base_pitch, B);
    assert!(
        rel(t.stiffness_at(i), k2) < 2e-5,
        "{:e} vs {k2:e}",
        t.stiffness_at(i)
    );
    assert!(t.grid_sample(i).k_pair[..2].iter().all(|&k| k > 0.0));
    // Single contact at φ = 0.85 (ε_α = 1.711): only slot 0 touches.
    let rho = g.roll_start + 0.85 * g.base_pitch;
    assert_eq!(t.grid_sample(170).k_pair[1], 0.0);
    assert!(rel(t.stiffness_at(170), independent_pair(rho, B)) < 2e-5);

    // Mean mesh stiffness against ISO's c_γα = c'(0.75 ε_α + 0.25).
    let cg = t.mean_stiffness() * 1e-6 / (B * 1e3);
    let cg_iso = c_iso * (0.75 * t.contact_ratio() + 0.25);
    assert!(
        (8.0..30.0).contains(&cg) && rel(cg, cg_iso) < 0.4,
        "{cg} vs {cg_iso}"
    );
}

#[test]
fn slices_of_a_wide_spur_pair_add_up() {
    let one = MeshCycleTable::build(&spur_spec(1), 100).unwrap();
    let mut wide = spur_spec(6);
    wide.pinion.face_width = 2.0 * B;
    wide.gear.face_width = 2.5 * B; // the common width 2B is used
    let six = MeshCycleTable::build(&wide, 100).unwrap();
    for i in 0..100 {
        assert!(
            rel(six.stiffness_at(i), 2.0 * one.stiffness_at(i)) < 1e-12,
            "{i}"
        );
        let (a, b) = (six.grid_sample(i), one.grid_sample(i));
        for j in 0..3 {
            assert!(
                (a.s[j] - b.s[j]).abs() < 1e-15 && (a.length[j] - 2.0 * b.length[j]).abs() < 1e-15
            );
        }
    }
}

#[test]
fn helical_pair_fluctuates_less_than_spur() {
    let fluct = |t: &MeshCycleTable| (t.max_stiffness() - t.min_stiffness()) / t.mean_stiffness();
    let spur = MeshCycleTable::build(&spur_spec(12), 200).unwrap();
    let mut spec = spur_spec(12);
    spec.pinion.helix_angle = 15f64.to_radians();
    spec.gear.helix_angle = -15f64.to_radians();
    let hel = MeshCycleTable::build(&spec, 200).unwrap();
    let (fs, fh) = (fluct(&spur), fluct(&hel));
    // Spur ≈ 0.51, helical (ε_β = 0.55) ≈ 0.39.
    assert!(fs > 0.4 && fh < 0.85 * fs, "spur {fs}, helical {fh}");
    // With an overlap of exactly one pitch the contact line length is constant: only the
    // variation of stiffness along the line (and slicing, ~1/slices) is left.
    let mut one = spec.clone();
    one.slices = 20;
    let b = PI * M / 15f64.to_radians().sin() * 20.0 / 19.0;
    (one.pinion.face_width, one.gear.face_width) = (b, b);
    let f1 = fluct(&MeshCycleTable::build(&one, 200).unwrap());
    assert!(f1 < 0.2 * fs, "ε_β = 1: {f1}");
    assert!(hel.contact_ratio() > spur.contact_ratio() + 0.4);
    // Contact lines are inclined: a slot's contact length is Σ Δz / cos β_b.
    let bb = hel.geometry().contact_line_angle;
    let s = hel.grid_sample(50);
    for j in 0..s.pairs {
        let inc: f64 = hel
            .slice_contacts(50, j)
            .iter()
            .filter(|c| c.k > 0.0)
            .map(|c| c.length)
            .sum();
        assert!((s.length[j] - inc).abs() < 1e-15 && (inc * bb.cos()) <= B + 1e-15);
    }
}

#[test]
fn beveloid_pair_builds_and_varies_across_the_face() {
    let mut spec = spur_spec(10);
    spec.pinion.cone_angle = 5f64.to_radians();
    spec.gear.cone_angle = -5f64.to_radians();
    let res = 200;
    let t = MeshCycleTable::build(&spec, res).unwrap();
    let n = t.geometry().slices.len();
    // Cycle-mean stiffness of every slice.
    let mut per = vec![0.0; n];
    for i in 0..res {
        for j in 0..t.pairs() {
            for (c, sc) in t.slice_contacts(i, j).iter().enumerate() {
                per[c] += sc.k / res as f64;
            }
        }
    }
    let total: f64 = per.iter().sum();
    assert!(rel(total, t.mean_stiffness()) < 1e-12);
    // The shift runs from x = ∓0.29 across the face: slices differ, but stay within ±25 %
    // of the mean and change smoothly (no slice jumps more than 6 % from its neighbour).
    let mean = total / n as f64;
    let spread = per
        .iter()
        .fold(0.0f64, |a, &k| a.max((k - mean).abs() / mean));
    assert!(spread > 0.005 && spread < 0.25, "spread {spread}: {per:?}");
    assert!(per.windows(2).all(|w| rel(w[1], w[0]) < 0.06), "{per:?}");
    // Same mid-face design without cone: close in the mean, slices identical.
    let cyl = MeshCycleTable::build(&spur_spec(10), res).unwrap();
    assert!(rel(t.mean_stiffness(), cyl.mean_stiffness()) < 0.1);
    // Crossed orientation (x_p + x_g varies): each slice at its own centre distance.
    spec.gear.cone_angle = 5f64.to_radians();
    let crossed = MeshCycleTable::build(&spec, res).unwrap();
    let sl = &crossed.geometry().slices;
    assert!(sl[n - 1].center_distance > sl[0].center_distance);
    assert!(crossed.min_stiffness() > 0.0);
}

#[test]
fn sampling_interpolates_wraps_and_continues_the_slots() {
    let mut spec = spur_spec(8);
    spec.pinion.helix_angle = 10f64.to_radians();
    spec.gear.helix_angle = -10f64.to_radians();
    let t = MeshCycleTable::build(&spec, 128).unwrap();
    let (a, b) = (t.grid_sample(10), t.grid_sample(11));
    let mid = t.sample(10.5 / 128.0);
    assert!((mid.k - 0.5 * (a.k + b.k)).abs() < 1e-6 * a.k);
    let wrapped = t.sample(10.5 / 128.0 - 3.0);
    assert!((wrapped.k - mid.k).abs() < 1e-6 * mid.k && (wrapped.s[1] - mid.s[1]).abs() < 1e-15);
    // Slot j at φ = 1 is slot j + 1 at φ = 0.
    let (end, start) = (t.grid_sample(128), t.grid_sample(0));
    for j in 0..t.pairs() - 1 {
        assert!((end.s[j] - start.s[j + 1]).abs() < 1e-12);
        assert!(rel(end.k_pair[j] + 1.0, start.k_pair[j + 1] + 1.0) < 1e-9);
    }
    // Slots are consistent with their slices and with the total.
    for i in [0, 40, 90] {
        let s = t.grid_sample(i);
        assert!(rel(s.k_pair.iter().sum::<f64>(), s.k) < 1e-12);
        for j in 0..s.pairs {
            let cs = t.slice_contacts(i, j);
            let k: f64 = cs.iter().map(|c| c.k).sum();
            let ks: f64 = cs.iter().map(|c| c.k * c.s).sum();
            assert!((k - s.k_pair[j]).abs() <= 1e-9 * s.k);
            if k > 0.0 {
                assert!((ks / k - s.s[j]).abs() < 1e-12);
                assert!(
                    (s.rho_p[j] + s.rho_g[j] - t.geometry().slices[0].line_of_action).abs() < 1e-12
                );
            }
        }
    }
}

#[test]
fn impossible_geometry_is_rejected_with_the_parameter_named() {
    let err = |f: &dyn Fn(&mut PairSpec)| {
        let mut s = spur_spec(4);
        f(&mut s);
        match MeshCycleTable::build(&s, 32) {
            Ok(_) => panic!("accepted {s:?}"),
            Err(e) => e.to_string(),
        }
    };
    let e = err(&|s| s.pinion.teeth = 12);
    assert!(
        e.contains("pinion.profile_shift") && e.contains("undercuts pinion.teeth = 12"),
        "{e}"
    );
    let e = err(&|s| {
        s.pinion.teeth = 12;
        s.pinion.profile_shift = 1.5
    });
    assert!(
        e.contains("pinion.profile_shift") && e.contains("pointed tip"),
        "{e}"
    );
    // A large shift of a standard-rack pinion makes the gear tip dig below its involute.
    let e = err(&|s| s.pinion.profile_shift = 1.0);
    assert!(
        e.contains("pinion.profile_shift = 1.0000") && e.contains("below its involute"),
        "{e}"
    );
    let e = err(&|s| {
        s.pinion.addendum_coefficient = 0.5;
        s.gear.addendum_coefficient = 0.5
    });
    assert!(
        e.contains("contact ratio ε_γ = 0.91") && e.contains("ε_γ ≥ 1"),
        "{e}"
    );
    let e = err(&|s| s.pinion.normal_module = f64::INFINITY);
    assert!(e.contains("pinion.normal_module = inf"), "{e}");
    let e = err(&|s| s.gear.bore_radius = 0.08);
    assert!(e.contains("gear.bore_radius = 0.08"), "{e}");
    let e = err(&|s| {
        s.slices = 20;
        s.pinion.face_width = 0.1;
        s.gear.face_width = 0.1;
        s.pinion.helix_angle = 40f64.to_radians();
        s.gear.helix_angle = -40f64.to_radians();
    });
    assert!(e.contains("MAX_PAIRS"), "{e}");
    let mut s = spur_spec(4);
    s.slices = 0;
    assert!(MeshCycleTable::build(&s, 32).is_err_and(|e| e.to_string().contains("mesh.slices = 0")));
    let e = MeshCycleTable::build(&spur_spec(1), 1);
    assert!(e.is_err_and(|e| e.to_string().contains("mesh.table_resolution = 1")));
}

/// Largest relative difference of the interpolated table from the exact one over every grid
/// point, slot and slice contact; the positions, curvatures and lengths agree exactly.
fn interpolated_vs_exact(spec: &PairSpec, res: usize) -> f64 {
    let fast = MeshCycleTable::build(spec, res).unwrap();
    let exact = MeshCycleTable::build_with(spec, res, StiffnessEvaluation::Exact).unwrap();
    let mut worst = 0.0f64;
    for i in 0..=res {
        let (a, b) = (fast.grid_sample(i), exact.grid_sample(i));
        worst = worst.max(rel(a.k, b.k));
        for j in 0..a.pairs {
            worst = worst.max((a.k_pair[j] - b.k_pair[j]).abs() / b.k);
            for q in [
                a.s[j] - b.s[j],
                a.rho_p[j] - b.rho_p[j],
                a.rho_g[j] - b.rho_g[j],
            ] {
                assert!(q.abs() <= 1e-9 * fast.geometry().base_pitch, "{i} {j}");
            }
            assert!(rel(a.length[j] + 1.0, b.length[j] + 1.0) < 1e-15);
            if i < res {
                for (c, d) in fast
                    .slice_contacts(i, j)
                    .iter()
                    .zip(exact.slice_contacts(i, j))
                {
                    assert_eq!((c.k > 0.0, c.s, c.length), (d.k > 0.0, d.s, d.length));
                    if d.k > 0.0 {
                        worst = worst.max(rel(c.k, d.k));
                    }
                }
            }
        }
    }
    for (x, y) in [
        (fast.mean_stiffness(), exact.mean_stiffness()),
        (fast.min_stiffness(), exact.min_stiffness()),
        (fast.max_stiffness(), exact.max_stiffness()),
    ] {
        worst = worst.max(rel(x, y));
    }
    worst
}

#[test]
fn interpolated_stiffness_matches_the_exact_integrals() {
    let default = crate::mesh::pair_spec(&crate::params::Params::default());
    let mut helical = spur_spec(8);
    helical.pinion.helix_angle = 20f64.to_radians();
    helical.gear.helix_angle = -20f64.to_radians();
    helical.pinion.cone_angle = 6f64.to_radians();
    helical.gear.cone_angle = -6f64.to_radians();
    for (name, spec, res) in [
        ("default beveloid", default, 1024),
        ("spur", spur_spec(5), 512),
        ("helical beveloid", helical, 256),
    ] {
        let worst = interpolated_vs_exact(&spec, res);
        eprintln!("{name}: worst relative stiffness difference {worst:e}");
        assert!(worst < 1e-11, "{name}: {worst:e}");
    }
}

/// Bending + shear + axial compliance times width (m²/N) of a standard-rack spur tooth (N teeth,
/// no shift) loaded at roll `rho`, from a tooth cut numerically: the rack outline (straight
/// flank, tip round of radius c*m/(1 − sin α), tip line) as a polyline is rolled on the reference
/// circle in small steps of the gear angle; the tooth's half thickness at a height y is the
/// smallest x at which any position of the outline crosses the line y (the discrete envelope);
/// the cantilever energies are integrated over y by the trapezoidal rule from where the tooth
/// leaves the root circle up to the contact.
fn enveloped_tooth(n: f64, rho: f64) -> f64 {
    let a0 = 20f64.to_radians();
    let (r, rb) = (M * n / 2.0, M * n / 2.0 * a0.cos());
    let rf = r - 1.25 * M;
    let half_s = PI * M / 4.0;
    let rho_t = 0.25 * M / (1.0 - a0.sin());
    let vc = rf + rho_t;
    let uc = half_s + (r - vc) * a0.tan() + rho_t / a0.cos();
    // The rack outline facing the tooth's right flank, in the rack frame (u, v).
    let mut outline = Vec::new();
    for k in 0..=100 {
        outline.push([uc + M * (1.0 - k as f64 / 100.0), rf]);
    }
    for k in 1..=600 {
        let t = 1.5 * PI - (0.5 * PI - a0) * k as f64 / 600.0;
        outline.push([uc + rho_t * t.cos(), vc + rho_t * t.sin()]);
    }
    let v_tangent = vc - rho_t * a0.sin();
    for k in 1..=400 {
        let v = v_tangent + (r + 1.5 * M - v_tangent) * k as f64 / 400.0;
        outline.push([half_s - (v - r) * a0.tan(), v]);
    }
    // Contact point and force angle on the involute (as in the model's cantilever).
    let a2 = half_s / r + inv(a0);
    let a1 = rho / rb - a2;
    let (s1, c1) = a1.sin_cos();
    let (yc, hc) = (rb * (c1 + (a1 + a2) * s1), rb * ((a1 + a2) * c1 - s1));
    let (y0, dy) = (rf * (1.0 - 0.04 * 32.0 / n), 0.5e-6);
    let levels = ((yc - y0) / dy) as usize + 1;
    let mut h = vec![f64::INFINITY; levels];
    let steps = 10_000;
    let mut pts = vec![[0.0; 2]; outline.len()];
    for j in 0..=steps {
        let phi = -0.35 + 0.45 * j as f64 / steps as f64;
        let (sn, cs) = phi.sin_cos();
        for (p, &[u, v]) in pts.iter_mut().zip(&outline) {
            let xs = u + r * phi;
            *p = [cs * xs - sn * v, sn * xs + cs * v];
        }
        for w in pts.windows(2) {
            let ([xa, ya], [xb, yb]) = (w[0], w[1]);
            let (lo, hi) = (ya.min(yb), ya.max(yb));
            if hi < y0 || (xa < 0.0 && xb < 0.0) || hi == lo {
                continue;
            }
            let k0 = (((lo - y0) / dy).ceil().max(0.0)) as usize;
            let mut k = k0;
            while k < levels && y0 + k as f64 * dy <= hi {
                let y = y0 + k as f64 * dy;
                let x = xa + (xb - xa) * (y - ya) / (yb - ya);
                if x > 0.0 && x < h[k] {
                    h[k] = x;
                }
                k += 1;
            }
        }
    }
    let g = E / (2.0 * (1.0 + NU));
    let dens = |y: f64, hb: f64| {
        let m = c1 * (yc - y) - s1 * hc;
        m * m / (E * (2.0 * hb).powi(3) / 12.0)
            + 1.2 * c1 * c1 / (g * 2.0 * hb)
            + s1 * s1 / (E * 2.0 * hb)
    };
    // The lowest level of the cantilever: the last one on the root circle.
    let first = (0..levels)
        .rev()
        .find(|&k| h[k].hypot(y0 + k as f64 * dy) < rf + 1e-9)
        .expect("the cut tooth reaches the root circle");
    let mut c = 0.0;
    for k in first..levels - 1 {
        let (ya, yb) = (y0 + k as f64 * dy, y0 + (k + 1) as f64 * dy);
        c += 0.5 * dy * (dens(ya, h[k]) + dens(yb, h[k + 1]));
    }
    // The piece from the last level to the contact.
    let yl = y0 + (levels - 1) as f64 * dy;
    c + (yc - yl) * dens(yl, h[levels - 1])
}

/// The trochoid fillet joins the involute at the form circle and the root circle at its end, and
/// the cantilever energy with it matches a tooth cut numerically by the rack within 0.01 %; the
/// straight base-circle segment misses that tooth by more (it is more compliant: the real
/// fillet flares out wider than the base-circle width).
#[test]
fn trochoid_root_matches_a_numerically_cut_tooth() {
    use crate::geometry::{GearSlice, RootFillet};
    let gl = GaussLegendre::new();
    for n in [32u32, 50] {
        let mut spec = GearSpec::new(n, M, B);
        spec.root_fillet = RootFillet::Trochoid;
        let slice = GearSlice::new(&spec, "pinion", 0.0).unwrap();
        let tooth = ToothModel::new(&slice, &spec);
        let straight = ToothModel::new(
            &slice,
            &GearSpec {
                root_fillet: RootFillet::Straight,
                ..spec.clone()
            },
        );
        let fillet = tooth.trochoid.as_ref().unwrap();
        // Continuity with the involute at the form circle, and the root circle at the end.
        let (rb, a2) = (slice.base_radius, slice.base_half_angle);
        let af = a2 - slice.form_roll / rb;
        let involute = [
            rb * (af.sin() + (a2 - af) * af.cos()),
            rb * (af.cos() - (a2 - af) * af.sin()),
        ];
        for k in 0..2 {
            assert!(
                (fillet.form_point[k] - involute[k]).abs() < 1e-12,
                "{n}: {fillet:?}"
            );
        }
        let [hr, yr] = fillet.root_point;
        assert!((hr.hypot(yr) - slice.root_radius).abs() < 1e-12);
        let mut worst = 0.0f64;
        for f in [0.2, 0.5, 0.9] {
            let tip_roll = (slice.tip_radius.powi(2) - rb * rb).sqrt();
            let rho = slice.form_roll + f * (tip_roll - slice.form_roll);
            let c = tooth.compliance(rho, &gl);
            let ours = c.bending + c.shear + c.axial;
            let cut = enveloped_tooth(n as f64, rho);
            let s = straight.compliance(rho, &gl);
            let old = s.bending + s.shear + s.axial;
            println!(
                "N = {n}, roll {:.3} mm: trochoid {ours:e}, cut tooth {cut:e} ({:+.3} %), straight {old:e} ({:+.2} %)",
                rho * 1e3,
                100.0 * (ours / cut - 1.0),
                100.0 * (old / cut - 1.0)
            );
            assert!(rel(ours, cut) < 1e-4, "{n} at {f}: {ours:e} vs {cut:e}");
            worst = worst.max(rel(old, cut));
        }
        assert!(
            worst > 1e-2,
            "{n}: the straight segment should differ, {worst}"
        );
    }
}

/// How much the trochoid root moves the pair stiffness (printed for docs/physics.md): single-pair
/// stiffness at the pitch point and mean mesh stiffness of spur pairs, trochoid vs straight.
#[test]
fn trochoid_root_stiffens_the_pair() {
    use crate::geometry::RootFillet;
    for (np, ng, m) in [(32u32, 50u32, 4e-3), (19, 48, 4e-3)] {
        let pair = |root| {
            let spec = |n| GearSpec {
                root_fillet: root,
                ..GearSpec::new(n, m, B)
            };
            MeshCycleTable::build(&PairSpec::new(spec(np), spec(ng), 1), 256).unwrap()
        };
        let (s, t) = (pair(RootFillet::Straight), pair(RootFillet::Trochoid));
        let gl = GaussLegendre::new();
        let single = |tab: &MeshCycleTable| {
            let g = tab.geometry();
            SliceStiffness::new(&g.slices[0], &g.spec).stiffness(g.slices[0].pitch_roll, &gl)
        };
        let (k1s, k1t) = (single(&s), single(&t));
        let (kms, kmt) = (s.mean_stiffness(), t.mean_stiffness());
        println!(
            "{np}/{ng}, m = {} mm: single pair at the pitch point {:+.2} %, mean mesh stiffness {:+.2} % (trochoid vs straight)",
            m * 1e3,
            100.0 * (k1t / k1s - 1.0),
            100.0 * (kmt / kms - 1.0)
        );
        assert!(k1t > k1s && kmt > kms);
        assert!(k1t < 1.1 * k1s && kmt < 1.1 * kms);
    }
    // The default crossed beveloid pair, through the parameter.
    let mean = |root_fillet| {
        let mut p = crate::params::Params::default();
        p.mesh.root_fillet = root_fillet;
        crate::mesh::build(&p).unwrap().mean_stiffness()
    };
    let (s, t) = (mean(RootFillet::Straight), mean(RootFillet::Trochoid));
    println!(
        "default beveloid pair: mean mesh stiffness {:+.2} % (trochoid vs straight)",
        100.0 * (t / s - 1.0)
    );
    assert!(t > s && t < 1.1 * s);
}

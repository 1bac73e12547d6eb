//! The reconstructed paper case `params/paper-reconstruction.toml` (issue 11 item 3): the file
//! loads as `--params` reads it (FMU variable names), with the intended values, every key an FMU
//! parameter or input; and a physics check that can fail: at Ra 0.2 µm the pair stays in drive
//! contact, at Ra 3 µm its teeth separate (the start and the end of the reconstructed Fig. 9).
//! The sweeps are `scripts/paper-reconstruction.sh`; `docs/paper-comparison.md` reports them.

use beveloid::analysis::values::apply_file;
use beveloid::analysis::{simulate_gear, SampleSpec};
use beveloid::params::Params;
use beveloid::simulation::variables;
use beveloid::variables::{Access, Causality};

const FILE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../params/paper-reconstruction.toml"
);

fn table() -> serde_json::Value {
    let text = std::fs::read_to_string(FILE).unwrap();
    let t: toml::Value = toml::from_str(&text).unwrap();
    serde_json::to_value(t).unwrap()
}

fn reconstruction() -> Params {
    let mut p = Params::default();
    apply_file(&mut p, &table(), FILE).unwrap();
    variables::validate(&p).unwrap();
    p
}

/// The dotted names of the file's leaves.
fn keys(prefix: &str, v: &serde_json::Value, out: &mut Vec<String>) {
    match v {
        serde_json::Value::Object(map) => {
            for (k, v) in map {
                let name = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                keys(&name, v, out);
            }
        }
        _ => out.push(prefix.to_string()),
    }
}

fn get(p: &Params, name: &str) -> f64 {
    let (_, var) = variables::by_name(name).unwrap_or_else(|| panic!("{name}: no such variable"));
    match var.access {
        Access::Param { get, .. } => get(p),
        _ => panic!("{name} is not a parameter or input"),
    }
}

#[test]
fn the_file_loads_through_the_fmu_names_with_the_intended_values() {
    let mut names = Vec::new();
    keys("", &table(), &mut names);
    for n in &names {
        let (_, var) = variables::by_name(n).unwrap_or_else(|| panic!("{n}: not an FMU variable"));
        assert!(
            matches!(var.causality, Causality::Parameter | Causality::Input),
            "{n}: {:?}",
            var.causality
        );
    }
    let p = reconstruction();
    let rpm = std::f64::consts::PI / 30.0;
    let intended = [
        ("operating.speed", 2500.0 * rpm),
        ("drive.torque", 800.0),
        ("load.torque", 1250.0),
        ("drive.torque_fluctuation", 0.0),
        ("pinion.density", 1.3 * 7850.0),
        ("gear.density", 1.3 * 7850.0),
        ("pinion.Ra", 0.2e-6),
        ("gear.Ra", 0.2e-6),
        ("mesh.normal_module", 8e-3),
        ("mesh.face_width", 60e-3),
        ("mesh.damping_ratio", 0.05),
        ("mesh.backlash0", 50e-6),
        ("surface.contact_model", 2.0),
        ("surface.seed", 2.0),
    ];
    for (name, want) in intended {
        let got = get(&p, name);
        assert!(
            (got - want).abs() <= 1e-12 * want.abs(),
            "{name}: {got} instead of {want}"
        );
    }
    // A partial [gear] table keeps the gear's own defaults (the bug of the former loader gave it
    // the pinion's teeth, helix and cone).
    let d = Params::default();
    assert_eq!(p.gear.teeth, 50);
    assert_eq!(
        (p.gear.helix_angle, p.gear.cone_angle),
        (d.gear.helix_angle, d.gear.cone_angle)
    );
    // Nothing but the named values differs from the defaults.
    let mut q = Params::default();
    for (name, want) in intended {
        variables::set_by_name(&mut q, name, want).unwrap();
    }
    assert_eq!(names.len(), intended.len(), "{names:?}");
    for var in variables::variables() {
        if let Access::Param { get, .. } = var.access {
            assert!(
                (get(&p) - get(&q)).abs() <= 1e-12 * get(&q).abs(),
                "{}",
                var.name
            );
        }
    }
    // The bodies from the geometry: 1.3 × the steel disks (the values the file documents and
    // the reconstruction's sweeps were first run with, to their four digits).
    for (gear, mass, inertia) in [(&p.pinion, 31.73, 0.2743), (&p.gear, 77.60, 1.635)] {
        let body = gear.body(&p.mesh);
        assert!((body.mass / mass - 1.0).abs() < 2e-4, "{}", body.mass);
        assert!(
            (body.inertia / inertia - 1.0).abs() < 2e-4,
            "{}",
            body.inertia
        );
    }
    // The physically plausible ranges of issue 11.
    assert!((0.03..=0.17).contains(&p.mesh.damping_ratio));
    for k in [&p.pinion, &p.gear]
        .iter()
        .flat_map(|g| g.support_stiffness[..2].to_vec())
    {
        assert!((1e8..=1e9).contains(&k), "bearing stiffness {k}");
    }
}

/// The spread of δ over the Poincaré section (m).
fn section_spread(rec: &beveloid::analysis::GearRecord) -> f64 {
    let section: Vec<f64> = rec.poincare().points.iter().map(|q| q[0]).collect();
    section.iter().cloned().fold(f64::MIN, f64::max)
        - section.iter().cloned().fold(f64::MAX, f64::min)
}

/// At Ra 0.2 µm the reconstructed pair repeats every mesh period (its mesh mode sits near the
/// mesh frequency, so the teeth already separate for part of each period), at Ra 3 µm it does
/// not: the section spreads over more than 5 µm (the start and the end of the reconstructed
/// Fig. 9). Short runs: 400 mesh periods of transient, 24 recorded.
#[test]
fn period_one_at_low_roughness_and_not_periodic_at_high_roughness() {
    let spec = SampleSpec {
        transient_periods: 400,
        periods: 24,
        samples_per_period: 16,
    };
    let run = |ra: f64| {
        let mut p = reconstruction();
        p.pinion.ra = ra;
        p.gear.ra = ra;
        simulate_gear(&p, &spec).unwrap()
    };
    let low = run(0.2e-6);
    let (spread_low, lost_low) = (
        section_spread(&low),
        low.loss_of_contact() as f64 / low.contact.len() as f64,
    );
    let high = run(3.0e-6);
    let spread_high = section_spread(&high);
    println!(
        "Ra 0.2 um: section spread {spread_low:e} m, out of drive contact {lost_low:.3}; \
         Ra 3 um: section spread {spread_high:e} m"
    );
    assert!(
        spread_low < 0.1e-6,
        "section spread {spread_low:e} m at Ra 0.2 um"
    );
    assert!((0.2..0.6).contains(&lost_low), "{lost_low}");
    assert!(
        spread_high > 5e-6,
        "section spread {spread_high:e} m at Ra 3 um"
    );
}

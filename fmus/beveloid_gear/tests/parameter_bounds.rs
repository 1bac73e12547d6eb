//! Every bound an FMU advertises (`min`/`max` in its model description, from the parameter's one
//! declared range, `beveloid::params::ranges`) is admissible on its own: set alone on the
//! default parameter set, it passes the single-value checks, and the model builds, or, for the
//! few ends that make no gear pair with the other defaults, the refusal names those other
//! parameters.
//!
//! - every end of every parameter and input of the gear FMU and the three drivetrain FMUs,
//!   through the variable table and the model's initialization (`FmuModel::exit_initialization`);
//! - a sample of the gear FMU's ends through its C ABI (fmi2SetReal/Integer, initialization);
//! - the combination refusals: exactly the listed ends, each message naming another parameter.

mod common;

use beveloid::drivetrain::{motor::MotorFmu, propeller::PropellerFmu, shaft::ShaftFmu};
use beveloid::geometry::{GeometryError, PairGeometry};
use beveloid::mesh::MeshError;
use beveloid::params::{ranges, Params};
use beveloid::simulation::fmu::{GearFmu, GearFmuError};
use beveloid::simulation::variables;
use beveloid::simulation::SimError;
use beveloid::variables::{self as generic, Access, VarType, Variable};
use beveloid_fmi::fmi::FmuModel;

/// One advertised end: variable, value, and the model's answer to it alone.
struct End {
    name: &'static str,
    value: f64,
    answer: Result<(), String>,
}

/// Every advertised end of model `M`'s parameters and inputs, each set alone on `M`'s default
/// parameter set and initialized. A value the table itself refuses panics: an advertised bound
/// must pass its own checks.
fn ends<M: FmuModel>() -> Vec<End>
where
    M::Params: Default + Clone,
{
    let table: &[Variable<M::Params, M::Outputs>] = M::variables();
    let mut out = Vec::new();
    for var in table {
        let Access::Param { bounds, .. } = var.access else {
            continue;
        };
        let (min, max) = bounds.admissible(var.ty != VarType::Real);
        for value in [min, max] {
            let mut p = M::Params::default();
            if let Err(e) = generic::set_by_name(table, &mut p, var.name, value) {
                panic!(
                    "{} advertises {value:e}, which its own check refuses: {e}",
                    var.name
                );
            }
            let answer = M::exit_initialization(p, 0.0, Some(0.1))
                .map(|_| ())
                .map_err(|e| e.to_string());
            out.push(End {
                name: var.name,
                value,
                answer,
            });
        }
    }
    out
}

/// The ends of `M` refused alone, each with a message that names a parameter of the table
/// other than the one set (else the refusal is a single-value one, a wrong declaration).
fn combination_refusals<M: FmuModel>() -> (usize, Vec<String>)
where
    M::Params: Default + Clone,
{
    let table: &[Variable<M::Params, M::Outputs>] = M::variables();
    let all = ends::<M>();
    let mut refused = Vec::new();
    for end in &all {
        let Err(message) = &end.answer else { continue };
        let others: Vec<&str> = table
            .iter()
            .map(|v| v.name)
            .filter(|n| *n != end.name && message.contains(n))
            .collect();
        assert!(
            !others.is_empty(),
            "{} = {:e} is refused alone, naming no other parameter: {message}",
            end.name,
            end.value
        );
        refused.push(format!(
            "{} {}",
            end.name,
            if end.value == refused_min(table, end.name) {
                "min"
            } else {
                "max"
            }
        ));
    }
    (all.len(), refused)
}

fn refused_min<P, O>(table: &[Variable<P, O>], name: &str) -> f64 {
    let (_, var) = generic::by_name(table, name).unwrap();
    let Access::Param { bounds, .. } = var.access else {
        unreachable!()
    };
    bounds.admissible(var.ty != VarType::Real).0
}

/// The gear FMU's ends that make no gear pair with the other defaults: the geometry couples
/// them (undercut, pointed tips, base pitches that must match, a bore inside the body), and
/// no range of one parameter can take that coupling away without refusing pairs that mesh.
const GEAR_COMBINATIONS: &[&str] = &[
    "pinion.teeth min",
    "pinion.helix_angle min",
    "pinion.helix_angle max",
    "pinion.cone_angle min",
    "pinion.cone_angle max",
    "pinion.profile_shift min",
    "pinion.profile_shift max",
    "pinion.bore_radius max",
    "gear.teeth min",
    "gear.helix_angle min",
    "gear.helix_angle max",
    "gear.cone_angle min",
    "gear.cone_angle max",
    "gear.profile_shift min",
    "gear.profile_shift max",
    "gear.bore_radius max",
    "mesh.normal_module min",
    "mesh.normal_pressure_angle min",
    "mesh.normal_pressure_angle max",
    "mesh.face_width max",
    "mesh.addendum_coefficient min",
    "mesh.addendum_coefficient max",
    "operating.speed min",
];

#[test]
fn every_bound_the_gear_fmu_advertises_is_admissible_alone_or_names_the_others() {
    let (total, refused) = combination_refusals::<GearFmu>();
    assert_eq!(total, 156);
    assert_eq!(refused, GEAR_COMBINATIONS, "{refused:#?}");
}

#[test]
fn every_bound_the_drivetrain_fmus_advertise_is_admissible_alone() {
    for (model, (total, refused)) in [
        ("motor", combination_refusals::<MotorFmu>()),
        ("propeller", combination_refusals::<PropellerFmu>()),
        ("shaft", combination_refusals::<ShaftFmu>()),
    ] {
        assert!(total > 10, "{model}: {total}");
        assert!(refused.is_empty(), "{model}: {refused:#?}");
    }
}

/// The FMU advertises what the physics checks: for every parameter the geometry, the surface
/// and the friction law check, the table's bounds are the declared range, in the table's unit.
#[test]
fn the_table_advertises_the_declared_ranges() {
    let mut checked = vec![
        ("mesh.normal_module", ranges::NORMAL_MODULE),
        ("mesh.normal_pressure_angle", ranges::NORMAL_PRESSURE_ANGLE),
        ("mesh.face_width", ranges::FACE_WIDTH),
        ("mesh.addendum_coefficient", ranges::ADDENDUM_COEFFICIENT),
        (
            "mesh.tip_clearance_coefficient",
            ranges::TIP_CLEARANCE_COEFFICIENT,
        ),
        ("mesh.slices", ranges::SLICES),
        ("surface.cutoff_wavelength", ranges::CUTOFF_WAVELENGTH),
        ("lubricant.viscosity", ranges::VISCOSITY),
        ("lubricant.friction_limit", ranges::FRICTION_LIMIT),
    ];
    for gear in ["pinion", "gear"] {
        let own = |field: &str| -> &'static str { format!("{gear}.{field}").leak() };
        checked.extend([
            (own("teeth"), ranges::TEETH),
            (own("helix_angle"), ranges::HELIX_ANGLE),
            (own("cone_angle"), ranges::CONE_ANGLE),
            (own("profile_shift"), ranges::PROFILE_SHIFT),
            (own("bore_radius"), ranges::BORE_RADIUS),
            (own("young_modulus"), ranges::YOUNG_MODULUS),
            (own("poisson_ratio"), ranges::POISSON_RATIO),
            (own("Ra"), ranges::RA),
            (own("fractal_dimension"), ranges::FRACTAL_DIMENSION),
            (own("fractal_roughness"), ranges::FRACTAL_ROUGHNESS),
        ]);
    }
    for (name, range) in checked {
        let (_, var) = variables::by_name(name).unwrap();
        let Access::Param { bounds, .. } = var.access else {
            panic!("{name}")
        };
        assert_eq!(
            (bounds.min, bounds.max, bounds.min_open, bounds.max_open),
            (range.min, range.max, range.min_open, range.max_open),
            "{name}"
        );
        let unit = if var.unit.name() == "1" {
            ""
        } else {
            var.unit.name()
        };
        assert_eq!(range.unit, unit, "{name}");
    }
}

/// A bound refused in combination says which parameters: the pinion's helix angle at its
/// advertised maximum with the gear's left at the default's opposite hand.
#[test]
fn a_combination_refusal_names_the_other_parameters() {
    let mut p = Params::default();
    variables::set_by_name(&mut p, "pinion.helix_angle", ranges::HELIX_ANGLE.max).unwrap();
    variables::validate(&p).unwrap();
    let e = GearFmu::exit_initialization(p.clone(), 0.0, None)
        .err()
        .unwrap();
    // The FMU's error wraps the geometry's, which carries the parameters.
    match &e {
        GearFmuError::Simulation(SimError::Mesh(MeshError::Geometry(
            GeometryError::Combination {
                parameter, with, ..
            },
        ))) => {
            assert_eq!(parameter, "gear.helix_angle");
            assert!(with.iter().any(|w| w == "pinion.helix_angle"), "{with:?}");
        }
        other => panic!("{other:?}"),
    }
    let e = e.to_string();
    assert!(
        e.contains("gear.helix_angle = -0.17453292519943295 rad")
            && e.contains("pinion.helix_angle = 0.7853981633974483 rad")
            && e.contains("use matching helix angles of opposite hand"),
        "{e}"
    );
    // The typed error carries the parameters.
    let spec = beveloid::mesh::pair_spec(&p);
    match PairGeometry::new(&spec) {
        Err(GeometryError::Combination {
            parameter, with, ..
        }) => {
            assert_eq!(parameter, "gear.helix_angle");
            assert!(with.iter().any(|w| w == "pinion.helix_angle"), "{with:?}");
        }
        other => panic!("{other:?}"),
    }
    // A single value out of range is a range error with the declaration in it.
    let mut bad = spec.clone();
    bad.pinion.teeth = 4;
    match PairGeometry::new(&bad) {
        Err(GeometryError::Range(e)) => {
            assert_eq!(
                (e.name.as_str(), e.value, e.range),
                ("pinion.teeth", 4.0, ranges::TEETH)
            );
            assert_eq!(
                e.to_string(),
                "pinion.teeth = 4: out of range, allowed [5, 500]"
            );
        }
        other => panic!("{other:?}"),
    }
}

/// Through the C ABI: ends that were refused before their declarations were fixed (bores of 0
/// against an open interval, Ra = 5e-324 below what the fractal law takes, a tip clearance of 1
/// against [0, 1)), and others of each type, each set alone and initialized.
#[test]
fn a_sample_of_ends_is_accepted_through_the_c_abi() {
    let fmu = common::Fmu::load();
    for name in [
        "pinion.bore_radius",
        "gear.bore_radius",
        "pinion.Ra",
        "gear.Ra",
        "mesh.tip_clearance_coefficient",
        "mesh.face_width",
        "surface.cutoff_wavelength",
        "gear.poisson_ratio",
        "pinion.teeth",
        "mesh.slices",
    ] {
        let (_, var) = variables::by_name(name).unwrap();
        let Access::Param { bounds, .. } = var.access else {
            panic!("{name}")
        };
        let integer = var.ty != VarType::Real;
        let (min, max) = bounds.admissible(integer);
        // Less the ends refused in combination (GEAR_COMBINATIONS).
        let alone = |end: &str| !GEAR_COMBINATIONS.contains(&format!("{name} {end}").as_str());
        let values = [(min, alone("min")), (max, alone("max"))];
        for v in values.iter().filter(|(_, alone)| *alone).map(|(v, _)| *v) {
            let inst = fmu.instance("bounds", true);
            // A small table keeps the 16 initializations quick.
            assert_eq!(inst.set_integer("mesh.table_resolution", 64), common::OK);
            let status = if integer {
                inst.set_integer(name, v as i32)
            } else {
                inst.set_real(name, v)
            };
            assert_eq!(status, common::OK, "{name} = {v:e}");
            assert_eq!(inst.setup(None), common::OK);
            assert_eq!(inst.enter(), common::OK, "{name} = {v:e}");
            assert_eq!(inst.exit(), common::OK, "{name} = {v:e}");
        }
    }
}

/// Through the C ABI, a combination refusal is an error of fmi2ExitInitializationMode whose
/// logged message names the parameters that do not go together.
#[test]
fn a_combination_refusal_through_the_c_abi_names_the_parameters() {
    let fmu = common::Fmu::load();
    let inst = fmu.instance("bounds", true);
    assert_eq!(inst.set_integer("mesh.table_resolution", 64), common::OK);
    assert_eq!(
        inst.set_real("mesh.face_width", ranges::FACE_WIDTH.max),
        common::OK
    );
    assert_eq!(inst.setup(None), common::OK);
    assert_eq!(inst.enter(), common::OK);
    assert_ne!(inst.exit(), common::OK);
    assert!(
        inst.logged(&[
            "fmi2ExitInitializationMode",
            "undercuts pinion.teeth = 32",
            "pinion.cone_angle = 0.06981317007977318 rad over the face width 2000 mm",
        ]),
        "{:?}",
        inst.log
            .messages()
            .iter()
            .map(|m| m.text.clone())
            .collect::<Vec<_>>()
    );
}

//! What `<ModelStructure>` declares is what the models do: for every FMU and every input, the
//! outputs that change when that input is set at a communication point, before any step, are
//! exactly the declared `<Outputs>` dependencies, and the outputs whose initial values change
//! with it in initialization mode are exactly the declared `<InitialUnknowns>` inputs. The
//! generated XML lists them (1-based indices), every parameter being a known of
//! `<InitialUnknowns>` too. In Model Exchange the declared `<Outputs>` and `<Derivatives>`
//! dependencies on the states and inputs are the models' true ones: every output or derivative
//! that a perturbed state or input changes declares it, and, against the exact Jacobians, every
//! non-zero partial derivative is declared and every declared one is non-zero for one of the
//! parameter sets.

use beveloid::drivetrain::motor::MotorFmu;
use beveloid::drivetrain::propeller::PropellerFmu;
use beveloid::drivetrain::shaft::ShaftFmu;
use beveloid::params::{DriveMode, StiffnessModel};
use beveloid::simulation::fmu::GearFmu;
use beveloid::variables::{Access, Causality, VarType, Variable};
use beveloid_fmi::fmi::model_description::model_description;
use beveloid_fmi::fmi::FmuModel;
use std::collections::BTreeSet;

type Var<M> = Variable<<M as FmuModel>::Params, <M as FmuModel>::Outputs>;

fn outputs_of<M: FmuModel>(model: &M) -> Vec<f64> {
    let o = model.outputs();
    M::variables()
        .iter()
        .filter_map(|v| match v.access {
            Access::Output { get, .. } => Some(get(&o)),
            _ => None,
        })
        .collect()
}

/// The model's outputs followed by its `n` state derivatives.
fn outputs_and_derivatives<M: FmuModel>(model: &M, n: usize) -> Vec<f64> {
    let mut dx = vec![0.0; n];
    model.derivatives(&mut dx);
    let mut values = outputs_of(model);
    values.extend(dx);
    values
}

fn output_names<M: FmuModel>() -> Vec<&'static str> {
    M::variables()
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.name)
        .collect()
}

/// A different admissible value of an input: 10 % and one unit away from `v`, towards the
/// middle of its range.
fn perturbed<M: FmuModel>(var: &Var<M>, v: f64) -> f64 {
    let Access::Param { bounds, .. } = var.access else {
        unreachable!()
    };
    let step = 0.1 * v.abs() + 1.0;
    let candidate = if v + step <= bounds.max && v + step < 0.5 * (bounds.min + bounds.max) + step {
        v + step
    } else {
        v - step
    };
    var.check(candidate)
        .expect("a perturbed input inside its bounds");
    candidate
}

/// The outputs (names) that differ between two output vectors.
fn changed<M: FmuModel>(a: &[f64], b: &[f64]) -> BTreeSet<&'static str> {
    output_names::<M>()
        .into_iter()
        .zip(a.iter().zip(b))
        .filter(|(_, (x, y))| x.to_bits() != y.to_bits())
        .map(|(n, _)| n)
        .collect()
}

/// Checks the declarations of model `M` over the given parameter sets (`configure` turns the
/// defaults into each), stepping `warm_up` seconds before the communication-point probe.
fn check_dependencies<M: FmuModel>(configs: &[fn(&mut M::Params)], warm_up: f64) {
    let vars = M::variables();
    let inputs: Vec<&Var<M>> = vars
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .collect();
    assert!(!inputs.is_empty());
    for input in inputs {
        let Access::Param { get, set, .. } = input.access else {
            unreachable!()
        };
        let mut step_seen = BTreeSet::new();
        let mut init_seen = BTreeSet::new();
        for configure in configs {
            let mut params = M::Params::default();
            configure(&mut params);
            let mut moved = params.clone();
            set(&mut moved, perturbed::<M>(input, get(&params)));

            // Initialization mode: the model built from the parameter set with the input changed.
            let a =
                M::exit_initialization(params.clone(), 0.0, None).expect("a valid default model");
            let b =
                M::exit_initialization(moved.clone(), 0.0, None).expect("a valid perturbed model");
            init_seen.extend(changed::<M>(&outputs_of(&a), &outputs_of(&b)));

            // A communication point after a few steps: set the input, read before stepping.
            let mut m = a;
            m.do_step(warm_up).expect("the warm-up steps");
            let before = outputs_of(&m);
            let mut with_input = m.params().clone();
            set(&mut with_input, get(&moved));
            m.set_inputs(&with_input).expect("the input is accepted");
            step_seen.extend(changed::<M>(&before, &outputs_of(&m)));
        }
        let mut wrong = Vec::new();
        for var in vars.iter() {
            let Access::Output { feedthrough, .. } = var.access else {
                continue;
            };
            for (phase, list, seen) in [
                ("at a communication point", feedthrough.step, &step_seen),
                ("in initialization mode", feedthrough.initial, &init_seen),
            ] {
                let declared = list.contains(&input.name);
                if declared != seen.contains(var.name) {
                    wrong.push(format!(
                        "{} {phase}: declared {declared}, observed {}",
                        var.name, !declared
                    ));
                }
            }
        }
        assert!(
            wrong.is_empty(),
            "{}, input {}:\n{}",
            M::info().model_identifier,
            input.name,
            wrong.join("\n")
        );
    }
}

/// The XML's `<Unknown>` elements of one list, as (index, dependencies).
fn unknowns(xml: &str, list: &str) -> Vec<(usize, Vec<usize>)> {
    let start = xml.find(&format!("<{list}>")).expect("the list");
    let end = xml.find(&format!("</{list}>")).expect("its end");
    xml[start..end]
        .split("<Unknown ")
        .skip(1)
        .map(|e| unknown(e, "index"))
        .collect()
}

/// One unknown's element text as (its `key` attribute, its dependencies).
fn unknown(element: &str, key: &str) -> (usize, Vec<usize>) {
    let attr = |name: &str| {
        let at = element.find(&format!("{name}=\"")).expect(name) + name.len() + 2;
        element[at..at + element[at..].find('"').unwrap()].to_string()
    };
    let deps = attr("dependencies")
        .split_whitespace()
        .map(|d| d.parse().unwrap())
        .collect();
    (attr(key).parse().unwrap(), deps)
}

/// The generated XML says what the table declares.
fn check_xml<M: FmuModel>() {
    let vars = M::variables();
    let xml = model_description::<M>();
    let index = |name: &str| vars.iter().position(|v| v.name == name).unwrap() + 1;
    let parameters: Vec<usize> = (1..=vars.len())
        .filter(|&i| vars[i - 1].causality == Causality::Parameter)
        .collect();
    let outputs = unknowns(&xml, "Outputs");
    let states: Vec<usize> = vars
        .iter()
        .filter_map(|v| match v.access {
            Access::Derivative { of, .. } => Some(index(of)),
            _ => None,
        })
        .collect();
    let output_index: BTreeSet<usize> = (1..=vars.len())
        .filter(|&i| vars[i - 1].causality == Causality::Output)
        .collect();
    let initial: Vec<_> = unknowns(&xml, "InitialUnknowns")
        .into_iter()
        .filter(|(i, _)| output_index.contains(i))
        .collect();
    let declared: Vec<(usize, &Var<M>)> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, v)| (i + 1, v))
        .collect();
    assert_eq!(outputs.len(), declared.len());
    assert_eq!(initial.len(), declared.len());
    for ((i, var), ((oi, odeps), (ii, ideps))) in declared.iter().zip(outputs.iter().zip(&initial))
    {
        let Access::Output { feedthrough, .. } = var.access else {
            unreachable!()
        };
        assert_eq!((*i, *i), (*oi, *ii));
        let mut step: Vec<usize> = feedthrough.step.iter().map(|n| index(n)).collect();
        match M::dependencies(var.name) {
            // The model's own declaration: its inputs are the table's feedthrough.
            Some(declared) => {
                // `time` is no ScalarVariable: FMI 2.0 leaves it out.
                let declared: Vec<_> = declared.into_iter().filter(|d| d.0 != "time").collect();
                let mut inputs: Vec<usize> = declared
                    .iter()
                    .map(|(n, _)| index(n))
                    .filter(|&d| vars[d - 1].causality == Causality::Input)
                    .collect();
                inputs.sort_unstable();
                let mut table = step.clone();
                table.sort_unstable();
                assert_eq!(
                    inputs, table,
                    "{}: declared inputs vs feedthrough",
                    var.name
                );
                step = declared.iter().map(|(n, _)| index(n)).collect();
            }
            None if feedthrough.states => step.extend(&states),
            None => {}
        }
        step.sort_unstable();
        step.dedup();
        assert_eq!(&step, odeps, "{}", var.name);
        let mut init: Vec<usize> = parameters.clone();
        init.extend(feedthrough.initial.iter().map(|n| index(n)));
        init.sort_unstable();
        assert_eq!(&init, ideps, "{}", var.name);
        for &d in odeps {
            let known = vars[d - 1].causality == Causality::Input || states.contains(&d);
            assert!(
                known,
                "{}: depends on {d}, neither input nor state",
                var.name
            );
        }
    }
}

/// Model Exchange: every output and state derivative that changes when one continuous state
/// or one input is moved (at a point after a few steps) lists that state or input among its
/// `dependencies` in the XML — no undeclared dependency (that the declarations are no wider
/// than the model is [`check_jacobian_sparsity`]'s part).
fn check_exchange_dependencies<M: FmuModel>(configure: fn(&mut M::Params), warm_up: f64) {
    let vars = M::variables();
    let xml = model_description::<M>();
    let n = beveloid::variables::state_count(vars);
    let index = |name: &str| vars.iter().position(|v| v.name == name).unwrap() + 1;
    // (index of the unknown, its name, its declared dependencies)
    let mut declared: Vec<(usize, &str, Vec<usize>)> = Vec::new();
    for list in ["Outputs", "Derivatives"] {
        if xml.contains(&format!("<{list}>")) {
            for (i, deps) in unknowns(&xml, list) {
                declared.push((i, vars[i - 1].name, deps));
            }
        }
    }
    let read = |m: &M| outputs_and_derivatives(m, n);
    let mut params = M::Params::default();
    configure(&mut params);
    let mut m = M::exit_initialization(params, 0.0, None).expect("a valid model");
    m.do_step(warm_up).expect("the warm-up steps");
    let base = read(&m);
    let mut x = vec![0.0; n];
    m.continuous_states(&mut x);
    let mut wrong = Vec::new();
    let mut compare = |known: usize, what: &str, moved: &[f64]| {
        for ((unknown, name, deps), (a, b)) in declared.iter().zip(base.iter().zip(moved)) {
            if a.to_bits() != b.to_bits() && !deps.contains(&known) {
                wrong.push(format!("{name} (index {unknown}) changes with {what}"));
            }
        }
    };
    for j in 0..n {
        let mut y = x.clone();
        y[j] += 1e-3 * y[j].abs().max(1e-3);
        let mut p = M::from_snapshot(&m.snapshot()).unwrap();
        p.set_continuous_states(&y).unwrap();
        let state = vars
            .iter()
            .find_map(|v| match v.access {
                Access::Derivative { index: i, of, .. } if i == j => Some(of),
                _ => None,
            })
            .unwrap();
        compare(index(state), state, &read(&p));
    }
    for input in vars.iter().filter(|v| v.causality == Causality::Input) {
        let Access::Param { get, set, .. } = input.access else {
            unreachable!()
        };
        let mut p = M::from_snapshot(&m.snapshot()).unwrap();
        let mut with_input = p.params().clone();
        let value = perturbed::<M>(input, get(&with_input));
        set(&mut with_input, value);
        p.set_inputs(&with_input).unwrap();
        compare(index(input.name), input.name, &read(&p));
    }
    assert!(
        wrong.is_empty(),
        "{}: undeclared dependencies:\n{}",
        M::info().model_identifier,
        wrong.join("\n")
    );
}

/// The FMI 3.0 `<Output>`, `<ContinuousStateDerivative>` or `<InitialUnknown>` elements, as
/// (value reference, dependencies).
fn unknowns3(xml: &str, element: &str) -> Vec<(usize, Vec<usize>)> {
    xml.split(&format!("<{element} "))
        .skip(1)
        .map(|e| unknown(e, "valueReference"))
        .collect()
}

/// The independent variable `time` in FMI 3.0 (whose knowns include it, unlike FMI 2.0's): an
/// output or state derivative lists `time`'s value reference among its dependencies exactly
/// when moving the time alone (same states and inputs, after `warm_up` seconds, Model
/// Exchange) changes it for one of the parameter sets (the Real ones: an Integer one changes only
/// when it switches), and an output whose initial value the
/// start time changes lists it in `<InitialUnknown>` (where every unknown lists it, as it
/// lists every parameter).
fn check_time_dependencies<M: FmuModel>(configs: &[fn(&mut M::Params)], warm_up: f64) {
    let vars = M::variables();
    let xml = beveloid_fmi::fmi3::model_description::model_description::<M>();
    let time = vars.len();
    assert!(xml.contains(&format!("name=\"time\" valueReference=\"{time}\"")));
    let n = beveloid::variables::state_count(vars);
    // (value reference, declared on time) of the outputs, then the state derivatives.
    let unknown_vrs: Vec<usize> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(vr, _)| vr)
        .chain(
            vars.iter()
                .enumerate()
                .filter_map(|(vr, v)| match v.access {
                    Access::Derivative { .. } => Some(vr),
                    _ => None,
                }),
        )
        .collect();
    let declared = |element: &str| -> BTreeSet<usize> {
        unknowns3(&xml, element)
            .into_iter()
            .filter(|(_, deps)| deps.contains(&time))
            .map(|(vr, _)| vr)
            .collect()
    };
    let mut step_declared = declared("Output");
    step_declared.extend(declared("ContinuousStateDerivative"));
    let init_declared: BTreeSet<usize> = declared("InitialUnknown")
        .into_iter()
        .filter(|&vr| vars[vr].causality == Causality::Output)
        .collect();
    let read = |m: &M| outputs_and_derivatives(m, n);
    let (mut step_seen, mut init_seen) = (BTreeSet::new(), BTreeSet::new());
    for configure in configs {
        let mut params = M::Params::default();
        configure(&mut params);
        let a = M::exit_initialization(params.clone(), 0.0, None).expect("a valid model");
        let b = M::exit_initialization(params, 1e-3, None).expect("a valid model");
        let (oa, ob) = (outputs_of(&a), outputs_of(&b));
        init_seen.extend(
            unknown_vrs
                .iter()
                .zip(oa.iter().zip(&ob))
                .filter(|(_, (x, y))| x.to_bits() != y.to_bits())
                .map(|(vr, _)| *vr),
        );
        let mut m = a;
        m.do_step(warm_up).expect("the warm-up steps");
        let base = read(&m);
        let mut p = M::from_snapshot(&m.snapshot()).unwrap();
        p.set_time(m.time() + 1e-4);
        step_seen.extend(
            unknown_vrs
                .iter()
                .zip(base.iter().zip(&read(&p)))
                .filter(|(_, (x, y))| x.to_bits() != y.to_bits())
                .map(|(vr, _)| *vr),
        );
    }
    let mut wrong = Vec::new();
    for (phase, declared, seen, exact) in [
        ("in continuous-time mode", &step_declared, &step_seen, true),
        ("in initialization mode", &init_declared, &init_seen, false),
    ] {
        let undeclared = seen.difference(declared);
        // A declared dependency of a Real unknown shows (an Integer one may not switch).
        let unseen = declared
            .difference(seen)
            .filter(|&&vr| exact && vars[vr].ty == VarType::Real);
        for vr in undeclared.chain(unseen) {
            wrong.push(format!(
                "{} {phase}: declared on time {}, observed {}",
                vars[*vr].name,
                declared.contains(vr),
                seen.contains(vr)
            ));
        }
    }
    assert!(
        wrong.is_empty(),
        "{}:\n{}",
        M::info().model_identifier,
        wrong.join("\n")
    );
}

/// The declared `<Outputs>` and `<Derivatives>` dependencies against the model's exact
/// Jacobian ([`FmuModel::directional_derivative`]) at a point after `warm_up` seconds of each
/// parameter set, both ways: every non-zero partial derivative of a Real unknown is declared,
/// and every declared dependency of a Real unknown is non-zero for at least one of the
/// parameter sets (the declaration is no wider than the model).
fn check_jacobian_sparsity<M: FmuModel>(configs: &[fn(&mut M::Params)], warm_up: f64) {
    if !M::PROVIDES_DERIVATIVES {
        return;
    }
    let vars = M::variables();
    let xml = model_description::<M>();
    let index = |name: &str| vars.iter().position(|v| v.name == name).unwrap() + 1;
    let n = beveloid::variables::state_count(vars);
    // Knowns: (index, state index or input index).
    let mut knowns: Vec<(usize, Result<usize, usize>)> = vars
        .iter()
        .filter_map(|v| match v.access {
            Access::Derivative { index: i, of, .. } => Some((index(of), Ok(i))),
            _ => None,
        })
        .collect();
    let inputs: Vec<usize> = (1..=vars.len())
        .filter(|&i| vars[i - 1].causality == Causality::Input && vars[i - 1].ty == VarType::Real)
        .collect();
    knowns.extend(inputs.iter().enumerate().map(|(j, &i)| (i, Err(j))));
    let mut declared: Vec<(usize, Vec<usize>)> = Vec::new();
    for list in ["Outputs", "Derivatives"] {
        if xml.contains(&format!("<{list}>")) {
            declared.extend(
                unknowns(&xml, list)
                    .into_iter()
                    .filter(|(i, _)| vars[i - 1].ty == VarType::Real),
            );
        }
    }
    let mut seen: BTreeSet<(usize, usize)> = BTreeSet::new();
    let mut wrong = Vec::new();
    for configure in configs {
        let mut params = M::Params::default();
        configure(&mut params);
        let mut m = M::exit_initialization(params, 0.0, None).expect("a valid model");
        m.do_step(warm_up).expect("the warm-up steps");
        for &(known, which) in &knowns {
            let (mut dx, mut du) = (vec![0.0; n], vec![0.0; inputs.len()]);
            match which {
                Ok(i) => dx[i] = 1.0,
                Err(j) => du[j] = 1.0,
            }
            let mut d_derivatives = vec![0.0; n];
            let d_outputs = m
                .directional_derivative(&dx, &du, &mut d_derivatives)
                .expect("the model provides derivatives");
            for (unknown, deps) in &declared {
                let value = match vars[unknown - 1].access {
                    Access::Output { get, .. } => get(&d_outputs),
                    Access::Derivative { index: i, .. } => d_derivatives[i],
                    _ => unreachable!(),
                };
                if value != 0.0 {
                    seen.insert((*unknown, known));
                    if !deps.contains(&known) {
                        wrong.push(format!(
                            "d {} / d {} = {value:e}, not declared",
                            vars[unknown - 1].name,
                            vars[known - 1].name
                        ));
                    }
                }
            }
        }
    }
    for (unknown, deps) in &declared {
        for known in deps {
            if !seen.contains(&(*unknown, *known)) {
                wrong.push(format!(
                    "{} is declared to depend on {}, but d/d{} is 0 for every parameter set",
                    vars[unknown - 1].name,
                    vars[known - 1].name,
                    vars[known - 1].name
                ));
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "{}:\n{}",
        M::info().model_identifier,
        wrong.join("\n")
    );
}

#[test]
fn gear_outputs_depend_on_what_the_model_description_says() {
    use beveloid::params::Params;
    // The cheap model in both drive modes, and the full default model.
    let configs: [fn(&mut Params); 4] = [
        |p| {
            p.mesh.stiffness_model = StiffnessModel::Harmonic;
            p.model.roughness = false;
            p.model.friction = false;
        },
        |p| {
            p.mesh.stiffness_model = StiffnessModel::Harmonic;
            p.model.drive_mode = DriveMode::Drivetrain;
        },
        |_| {},
        // Unloaded: the teeth separate, so the contact state follows the input torques.
        |p| {
            p.mesh.stiffness_model = StiffnessModel::Harmonic;
            p.operating.drive_torque = 0.0;
            p.operating.load_torque = 0.0;
        },
    ];
    check_dependencies::<GearFmu>(&configs, 2e-4);
    check_xml::<GearFmu>();
    let mut sparsity = configs.to_vec();
    sparsity.push(|p| p.model.drive_mode = DriveMode::Drivetrain);
    check_jacobian_sparsity::<GearFmu>(&sparsity, 2e-4);
    check_time_dependencies::<GearFmu>(&sparsity, 2e-4);
    for configure in configs {
        check_exchange_dependencies::<GearFmu>(configure, 2e-4);
    }
}

#[test]
fn propeller_outputs_depend_on_what_the_model_description_says() {
    check_dependencies::<PropellerFmu>(&[|_| {}], 1e-3);
    check_xml::<PropellerFmu>();
    check_exchange_dependencies::<PropellerFmu>(|_| {}, 1e-3);
    check_jacobian_sparsity::<PropellerFmu>(&[|_| {}], 1e-3);
    check_time_dependencies::<PropellerFmu>(&[|_| {}], 1e-3);
}

#[test]
fn motor_outputs_depend_on_what_the_model_description_says() {
    // Running and loaded, so that every product with the speed shows.
    check_dependencies::<MotorFmu>(
        &[|p| {
            p.motor.speed_setpoint = 200.0;
            p.shaft_speed = 150.0;
            p.initial_torque = 300.0;
            p.motor.rated_power = 1e4; // power-limited: the limit follows the speed
        }],
        1e-3,
    );
    check_xml::<MotorFmu>();
    // At the power limit (the limit follows the speed, the integral is held) and inside the
    // limits (integrating, the command follows both states and inputs).
    check_jacobian_sparsity::<MotorFmu>(
        &[
            |p| {
                p.motor.speed_setpoint = 200.0;
                p.shaft_speed = 150.0;
                p.initial_torque = 300.0;
                p.motor.rated_power = 1e4;
            },
            |p| {
                p.motor.speed_setpoint = 155.0;
                p.shaft_speed = 150.0;
                p.initial_torque = 300.0;
            },
        ],
        1e-3,
    );
    check_exchange_dependencies::<MotorFmu>(
        |p| {
            p.motor.speed_setpoint = 200.0;
            p.shaft_speed = 150.0;
            p.initial_torque = 300.0;
            p.motor.rated_power = 1e4;
        },
        1e-3,
    );
    check_time_dependencies::<MotorFmu>(
        &[|p| {
            p.motor.speed_setpoint = 200.0;
            p.shaft_speed = 150.0;
            p.initial_torque = 300.0;
            p.motor.rated_power = 1e4;
        }],
        1e-3,
    );
}

#[test]
fn shaft_outputs_depend_on_what_the_model_description_says() {
    // The driven-end inertia (default) and the massless coupling between two gear pairs
    // (shaft.driven_end = 2), where flange_b.speed_input drives the torques and the speed.
    let configs: [fn(&mut beveloid::drivetrain::shaft::ShaftFmuParams); 2] = [
        |_| {},
        |p| {
            p.driven_end = beveloid::drivetrain::shaft::fmu::DRIVEN_END_COUPLING;
            p.speed_a = 150.0;
            p.speed_b_input = 149.0;
        },
    ];
    check_dependencies::<ShaftFmu>(&configs, 1e-3);
    check_xml::<ShaftFmu>();
    check_jacobian_sparsity::<ShaftFmu>(
        &[
            |p| {
                p.speed_a = 150.0;
                p.torque_b = 1200.0;
            },
            configs[1],
        ],
        1e-3,
    );
    check_exchange_dependencies::<ShaftFmu>(
        |p| {
            p.speed_a = 150.0;
            p.torque_b = 1200.0;
            p.initial_speed = 100.0;
        },
        1e-3,
    );
    check_exchange_dependencies::<ShaftFmu>(configs[1], 1e-3);
    check_time_dependencies::<ShaftFmu>(&configs, 1e-3);
}

//! The work budget of one step (`Simulation::advance_to`, one `fmi2DoStep` of the gear): counted
//! in evaluations of the equations of motion, so the limit is deterministic. The tests set small
//! budgets and check the mechanism exactly; none measures time.

use beveloid::params::Params;
use beveloid::simulation::fmu::GearFmu;
use beveloid::simulation::variables::set_by_name;
use beveloid::simulation::{SimError, Simulation, MAX_EVALUATIONS_PER_CALL};
use beveloid::solver::SolverError;
use beveloid_fmi::fmi::FmuModel;

/// The harmonic model with a tight tolerance: many adaptive steps, cheap ones.
fn params() -> Params {
    let mut p = Params::default();
    for (name, v) in [
        ("mesh.stiffness_model", 2.0),
        ("model.roughness", 0.0),
        ("model.friction", 0.0),
        ("solver.rel_tol", 1e-11),
    ] {
        set_by_name(&mut p, name, v).unwrap();
    }
    p
}

const T_END: f64 = 2e-3;

/// Evaluations one call needs to reach T_END without a limit, and the final state.
fn unlimited() -> (u64, Simulation) {
    let mut sim = Simulation::new(params()).unwrap();
    assert_eq!(sim.evaluation_budget(), MAX_EVALUATIONS_PER_CALL);
    let before = sim.evaluations();
    sim.advance_to(T_END).unwrap();
    (sim.evaluations() - before, sim)
}

#[test]
fn the_budget_is_exact_and_the_step_stops_where_it_ran_out() {
    let (needed, reference) = unlimited();
    // Well above the fewest possible (T_END / max_step · 6 = 240): the adaptive steps are short.
    assert!(needed > 600, "{needed}");
    // Exactly enough: the same result, bit for bit.
    let mut sim = Simulation::new(params()).unwrap();
    sim.set_evaluation_budget(needed);
    sim.advance_to(T_END).unwrap();
    assert_eq!(sim.state(), reference.state());
    assert_eq!(sim.evaluations(), reference.evaluations());
    // Half of it: stopped before T_END, after at least the budget and at most one more step.
    let mut sim = Simulation::new(params()).unwrap();
    let budget = needed / 2;
    sim.set_evaluation_budget(budget);
    match sim.advance_to(T_END) {
        Err(SimError::Solver(SolverError::TooManySteps { t })) => {
            assert!(t > 0.0 && t < T_END, "{t}");
            assert_eq!(sim.time(), t);
        }
        other => panic!("{other:?}"),
    }
    let used = sim.evaluations() - (reference.evaluations() - needed);
    assert!(
        used >= budget && used < budget + 6 * 100,
        "{used} for {budget}"
    );
    // The next call gets a new budget and gets there: the work is not lost.
    sim.advance_to(T_END).unwrap();
    assert_eq!(sim.time(), T_END);
}

#[test]
fn a_step_that_cannot_fit_the_budget_fails_at_once() {
    // 2 ms at most 50 µs per step is at least 40 steps of 6 evaluations: 240 > 200.
    let mut sim = Simulation::new(params()).unwrap();
    sim.set_evaluation_budget(200);
    let before = sim.evaluations();
    assert_eq!(
        sim.advance_to(T_END),
        Err(SimError::Solver(SolverError::TooManySteps { t: 0.0 }))
    );
    assert_eq!((sim.evaluations(), sim.time()), (before, 0.0));
    // 240 fits the check (and then runs out while stepping, as above).
    sim.set_evaluation_budget(240);
    assert!(matches!(
        sim.advance_to(T_END),
        Err(SimError::Solver(SolverError::TooManySteps { .. }))
    ));
    assert!(sim.evaluations() > before);
}

#[test]
fn the_gear_fmu_reports_the_budget_and_lets_a_shorter_step_retry() {
    let (needed, _) = unlimited();
    let mut fmu = GearFmu::exit_initialization(params(), 0.0, None).unwrap();
    fmu.set_evaluation_budget(needed / 2);
    let e = fmu.do_step(T_END).unwrap_err();
    let message = e.to_string();
    assert!(
        message.contains(&format!(
            "the work budget of one fmi2DoStep ({} evaluations",
            needed / 2
        )) && message.contains("too many solver steps"),
        "{e}"
    );
    assert!(e.retryable, "a shorter step can get past the budget");
    let reached = fmu.time();
    assert!(reached > 0.0 && reached < T_END);
    // From there the rest fits.
    fmu.do_step(T_END).unwrap();
}

/// The default budget is what the documentation says: at most about 10 s of CPU at the most
/// expensive evaluation measured (0.45 µs, the largest mesh table), so 2·10⁷ evaluations.
#[test]
fn the_default_budget_is_the_documented_one() {
    assert_eq!(MAX_EVALUATIONS_PER_CALL, 20_000_000);
    assert!(MAX_EVALUATIONS_PER_CALL as f64 * 0.45e-6 <= 10.0);
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/reliability.md"))
        .unwrap();
    assert!(
        doc.contains("2·10⁷ evaluations of the equations of motion"),
        "docs/reliability.md does not state the budget"
    );
}

/// The drive motor's sub-steps of τ/20 are bounded too: a step that would need more than
/// `MAX_SUBSTEPS_PER_CALL` (e.g. a tiny time constant or a huge step) fails at once, retryable,
/// and a step within the budget works.
#[test]
fn the_motor_refuses_a_step_beyond_its_sub_step_budget_at_once() {
    use beveloid::drivetrain::motor::{MotorFmu, MotorFmuParams, MAX_SUBSTEPS_PER_CALL};
    let mut p = MotorFmuParams::default();
    p.motor.time_constant = 1e-300;
    let mut fmu = MotorFmu::exit_initialization(p.clone(), 0.0, None).unwrap();
    let e = fmu.do_step(1.0).unwrap_err();
    assert!(
        e.to_string()
            .contains("more than the work budget of one fmi2DoStep"),
        "{e}"
    );
    assert!(e.retryable);
    assert_eq!(fmu.time(), 0.0);
    // Exactly at the budget: accepted (τ/20 · budget).
    p.motor.time_constant = 0.02;
    let mut fmu = MotorFmu::exit_initialization(p, 0.0, None).unwrap();
    let max_h = 0.001 * MAX_SUBSTEPS_PER_CALL as f64;
    assert!(fmu.do_step(max_h * 1.001).is_err());
    fmu.do_step(1.0).unwrap();
    assert_eq!(fmu.time(), 1.0);
}

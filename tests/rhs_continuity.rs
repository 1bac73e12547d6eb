//! The right-hand side of the full model is continuous across the tooth-pair entries and exits
//! of the tabulated mesh and across the friction reversal at the pitch point, which is why they
//! are not event indicators (docs/fmu.md, "Event indicators"): an importer's solver meets a
//! kink there, not a jump. The dead-zone contact changes, which switch the mesh damping on and
//! off, are event indicators and are kept out of these runs by staying in contact.

use beveloid::dynamics::{GearPair, State, NDOF, NSTATE, THETA_P};
use beveloid::mesh::MAX_PAIRS;
use beveloid::params::Params;
use beveloid::simulation::Simulation;
use beveloid::solver::OdeSystem;
use std::f64::consts::TAU;

/// The largest change of each RHS component between neighbouring samples of `n` instants over
/// `[t0, t0 + span]` at the fixed state `y`, with the number of tooth-pair count changes and of
/// pitch-point passages (a pair's contact position changing sign) seen on the way.
fn largest_steps(
    pair: &GearPair,
    y: &State,
    t0: f64,
    span: f64,
    n: usize,
    in_contact: bool,
) -> ([f64; NSTATE], usize, usize) {
    let mut largest = [0.0f64; NSTATE];
    let (mut entries_exits, mut pitch_passages) = (0, 0);
    let mut previous: Option<(State, usize, [f64; MAX_PAIRS])> = None;
    for i in 0..=n {
        let t = t0 + span * i as f64 / n as f64;
        let mut dy = [0.0; NSTATE];
        pair.rhs(t, y, &mut dy);
        let m = pair.mesh_state(t, y);
        if in_contact {
            assert_eq!(m.contact, 1, "the run stays on the drive flank at t = {t}");
        }
        let pairs = m.sample.pairs_in_contact;
        let mut positions = [0.0; MAX_PAIRS];
        for (p, s) in positions.iter_mut().zip(&m.sample.pairs[..pairs]) {
            *p = s.position;
        }
        if let Some((before, pairs_before, positions_before)) = previous {
            for k in 0..NSTATE {
                largest[k] = largest[k].max((dy[k] - before[k]).abs());
            }
            if pairs != pairs_before {
                entries_exits += 1;
            } else {
                pitch_passages += (0..pairs)
                    .filter(|&j| (positions[j] > 0.0) != (positions_before[j] > 0.0))
                    .count();
            }
        }
        previous = Some((dy, pairs, positions));
    }
    (largest, entries_exits, pitch_passages)
}

/// A jump J of the RHS keeps the largest neighbour difference at J however fine the sampling;
/// a continuous (Lipschitz) RHS halves it when the spacing halves. Over four mesh cycles of the
/// full default model (PE stiffness, roughness, friction), a 16-fold refinement must shrink
/// every component's largest step by at least 8 (16 for a Lipschitz function; the margin
/// covers the roughness's fine structure), and the runs must cross entries, exits and
/// pitch-point passages.
#[test]
fn the_rhs_is_continuous_across_pair_entries_exits_and_the_pitch_point() {
    let params = Params::default();
    assert!(params.model.friction && params.model.roughness);
    let sim = Simulation::new(params.clone()).unwrap();
    let pair = sim.system();
    let y = *sim.state();
    let period = TAU / (params.operating.speed * params.pinion.teeth as f64);
    let span = 4.0 * period;
    let coarse_n = 1 << 14;
    let (coarse, entries_exits, pitch_passages) =
        largest_steps(pair, &y, 0.0, span, coarse_n, true);
    let (fine, ..) = largest_steps(pair, &y, 0.0, span, 16 * coarse_n, true);
    assert!(entries_exits >= 8, "{entries_exits} entries and exits");
    assert!(pitch_passages >= 4, "{pitch_passages} pitch-point passages");
    for k in 0..NSTATE {
        if coarse[k] == 0.0 {
            assert_eq!(fine[k], 0.0, "state {k}");
            continue;
        }
        let shrink = coarse[k] / fine[k];
        assert!(
            shrink >= 8.0,
            "state {k}: largest step {:e} over {coarse_n} samples, {:e} over 16x as many \
             (x{shrink:.2}): a jump",
            coarse[k],
            fine[k]
        );
    }
}

/// The measure sees a jump: with `mesh.damping_in_contact_only` the mesh damping c_m·δ̇ is
/// switched off in the dead zone, a jump at every contact change; a state on the drive
/// threshold with a mesh deflection rate crosses it as the roughness moves the threshold and
/// the STE.
#[test]
fn the_measure_sees_the_damping_switched_off_in_the_dead_zone() {
    let mut params = Params::default();
    params.mesh.damping_in_contact_only = true;
    let sim = Simulation::new(params.clone()).unwrap();
    let pair = sim.system();
    let mut y = *sim.state();
    let period = TAU / (params.operating.speed * params.pinion.teeth as f64);
    // δ − δ_d = V·q − g(t) with g = e + δ_d: put V·q at the median of g over the run, so that
    // the contact changes wherever g crosses it, and give the mesh a deflection rate.
    let mut g: Vec<f64> = (0..=1000)
        .map(|i| {
            let m = pair.mesh_state(0.5 * period * i as f64 / 1000.0, &y);
            m.sample.ste + m.sample.drive_threshold()
        })
        .collect();
    g.sort_by(f64::total_cmp);
    let m = pair.mesh_state(0.0, &y);
    let vq = m.delta + m.sample.ste;
    y[THETA_P] += (g[500] - vq) / pair.normal()[THETA_P];
    y[NDOF + THETA_P] += 0.01;
    let coarse_n = 1 << 12;
    let (coarse, ..) = largest_steps(pair, &y, 0.0, 0.5 * period, coarse_n, false);
    let (fine, ..) = largest_steps(pair, &y, 0.0, 0.5 * period, 16 * coarse_n, false);
    // Every force component carries the mesh force; each must see the jump.
    let mut seen = 0;
    for k in NDOF..NSTATE {
        if coarse[k] > 0.0 {
            seen += 1;
            assert!(
                coarse[k] / fine[k] < 2.0,
                "state {k}: {:e} -> {:e}",
                coarse[k],
                fine[k]
            );
        }
    }
    assert!(seen >= 2, "{coarse:?}");
}

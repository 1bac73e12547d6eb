//! Times the once-per-parameter-set model build: `Simulation::new`, the stiffness table alone and
//! the whole tabulated mesh, for the default parameter set (median of repeated builds, release).

use beveloid::mesh::{pair_spec, HarmonicMesh, TabulatedMesh};
use beveloid::params::Params;
use beveloid::simulation::Simulation;
use beveloid::stiffness::MeshCycleTable;
use std::time::Instant;

/// (best, median) wall time of `reps` calls (ms).
fn time_ms(reps: usize, mut f: impl FnMut()) -> (f64, f64) {
    let mut t: Vec<f64> = (0..reps)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    t.sort_by(f64::total_cmp);
    (t[0], t[reps / 2])
}

fn main() {
    let reps: usize = std::env::var("REPS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(11);
    let p = Params::default();
    let spec = pair_spec(&p);
    let res = p.mesh.table_resolution as usize;
    let harmonic = HarmonicMesh::from_params(&p);
    let stiff = time_ms(reps, || {
        std::hint::black_box(MeshCycleTable::build(&spec, res).unwrap());
    });
    let mesh = time_ms(reps, || {
        std::hint::black_box(TabulatedMesh::build(&p, harmonic.clone()).unwrap());
    });
    let sim = time_ms(reps, || {
        std::hint::black_box(Simulation::new(p.clone()).unwrap());
    });
    println!("best / median of {reps} builds (ms):");
    for (label, (best, median)) in [
        ("stiffness table", stiff),
        ("tabulated mesh", mesh),
        ("Simulation::new", sim),
    ] {
        println!("  {label:<16} {best:>8.2} / {median:>8.2}");
    }
}

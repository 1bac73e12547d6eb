//! The `beveloid` command line end to end: parameter file and overrides, outputs written, and
//! errors naming the variable, value and allowed range; sweeps that keep every finished point,
//! stop cleanly on a signal, resume to the files of an uninterrupted run and lock their output
//! directory; bad arguments refused with a message, never a panic or endless work.

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_beveloid"))
}

fn scratch(name: &str) -> PathBuf {
    static NEXT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let k = NEXT.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
    let dir = std::env::temp_dir().join(format!("beveloid-cli-{}-{k}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn classify_reads_a_toml_file_and_overrides_and_writes_json() {
    let dir = scratch("classify");
    let params = dir.join("p.toml");
    std::fs::write(
        &params,
        "[drive]\ntorque_fluctuation = 0.0\n[model]\nroughness = false\nfriction = \"false\"\n",
    )
    .unwrap();
    let out = bin()
        .args(["classify", "--params"])
        .arg(&params)
        .args([
            "--set",
            "mesh.stiffness_model=2",
            "--set",
            "mesh.k_amp1=0",
            "--set",
            "mesh.k_amp2=0",
            "--set",
            "mesh.k_amp3=0",
        ])
        .args([
            "--set",
            "operating.speed=3000rpm",
            "--transient",
            "100",
            "--periods",
            "40",
        ])
        .arg("--lyapunov")
        .arg("--out")
        .arg(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("classify.json")).unwrap()).unwrap();
    assert_eq!(json["motion"], "period-1");
    assert_eq!(json["code"], 1);
    let lambda = json["lyapunov_per_s"].as_f64().unwrap();
    assert!(
        lambda < 0.0,
        "a stable period-1 orbit has λ₁ < 0, got {lambda}"
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("n = 3000 rpm"), "{stdout}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_override_names_variable_value_and_range() {
    let dir = scratch("bad");
    let out = bin()
        .args(["simulate", "--set", "mesh.backlash0=-3"])
        .arg("--out")
        .arg(&dir)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("mesh.backlash0") && err.contains("-3") && err.contains("allowed"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn sweep_writes_csv_and_figures_in_value_order() {
    let dir = scratch("sweep");
    let out = bin()
        .args([
            "sweep",
            "--param",
            "pinion.Ra,gear.Ra",
            "--from",
            "0.2um",
            "--to",
            "1.0um",
        ])
        .args([
            "--steps",
            "3",
            "--transient",
            "20",
            "--periods",
            "20",
            "--threads",
            "2",
            "--lyapunov",
        ])
        .arg("--out")
        .arg(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let cls = std::fs::read_to_string(dir.join("classification.csv")).unwrap();
    let values: Vec<f64> = cls
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(values.len(), 3);
    assert!(
        (values[0] - 0.2).abs() < 1e-9 && (values[2] - 1.0).abs() < 1e-9,
        "{values:?}"
    );
    assert!(cls.starts_with("value_um,motion"), "{cls}");
    for line in cls.lines().skip(1) {
        let lambda: f64 = line.rsplit(',').next().unwrap().parse().unwrap();
        assert!(lambda.is_finite(), "{line}");
    }
    let bif = std::fs::read_to_string(dir.join("bifurcation.csv")).unwrap();
    assert_eq!(bif.lines().count(), 1 + 3 * 20);
    for f in ["bifurcation.png", "bifurcation.svg"] {
        assert!(std::fs::metadata(dir.join(f)).unwrap().len() > 1000, "{f}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

fn run(args: &[&str], out: &Path) -> Output {
    bin().args(args).arg("--out").arg(out).output().unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Runs a command that must be refused: a non-zero exit with a message, no panic; returns stderr.
fn refused(args: &[&str]) -> String {
    let dir = scratch("refused");
    let o = run(args, &dir);
    let err = stderr(&o);
    assert!(!o.status.success(), "{args:?} was accepted: {err}");
    assert!(
        matches!(o.status.code(), Some(1 | 2)),
        "{args:?}: {:?} {err}",
        o.status
    );
    assert!(
        !err.contains("panicked") && !err.is_empty(),
        "{args:?}: {err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
    err
}

/// A small 1-D sweep (each point a short run); `n` values.
fn small_sweep(n: usize) -> Vec<String> {
    [
        "sweep",
        "--param",
        "pinion.Ra,gear.Ra",
        "--from",
        "0.2um",
        "--to",
        "1.0um",
        "--transient",
        "5",
        "--periods",
        "10",
        "--steps",
    ]
    .iter()
    .map(|s| s.to_string())
    .chain([n.to_string()])
    .collect()
}

fn small_sweep2d() -> Vec<String> {
    [
        "sweep2d",
        "--x",
        "pinion.Ra,gear.Ra",
        "--x-from",
        "0.2um",
        "--x-to",
        "1.0um",
        "--x-steps",
        "3",
        "--y",
        "operating.speed",
        "--y-from",
        "2000rpm",
        "--y-to",
        "3000rpm",
        "--y-steps",
        "2",
        "--transient",
        "5",
        "--periods",
        "10",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

fn run_owned(args: &[String], extra: &[&str], out: &Path) -> Output {
    bin()
        .args(args)
        .args(extra)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap()
}

/// Every file under `dir` (relative path → bytes).
fn files(dir: &Path) -> std::collections::BTreeMap<PathBuf, Vec<u8>> {
    let mut all = std::collections::BTreeMap::new();
    let mut todo = vec![dir.to_path_buf()];
    while let Some(d) = todo.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                todo.push(p);
            } else {
                all.insert(
                    p.strip_prefix(dir).unwrap().to_path_buf(),
                    std::fs::read(&p).unwrap(),
                );
            }
        }
    }
    all
}

fn kept_points(dir: &Path) -> usize {
    std::fs::read_dir(dir.join(".sweep/points"))
        .map(|r| r.count())
        .unwrap_or(0)
}

/// The same files, byte for byte, and the sweep's outputs among them.
fn assert_same_files(reference: &Path, resumed: &Path, expected: &[&str]) {
    let (a, b) = (files(reference), files(resumed));
    let names =
        |m: &std::collections::BTreeMap<PathBuf, Vec<u8>>| m.keys().cloned().collect::<Vec<_>>();
    assert_eq!(names(&a), names(&b));
    for f in expected {
        assert!(a.contains_key(Path::new(f)), "{f} missing: {:?}", names(&a));
    }
    for (name, bytes) in &a {
        assert!(bytes == &b[name], "{} differs", name.display());
    }
}

#[test]
fn a_stopped_sweep_resumes_to_the_files_of_an_uninterrupted_run() {
    let (reference, resumed) = (scratch("resume-ref"), scratch("resume"));
    let args = small_sweep(6);
    let o = run_owned(&args, &["--threads", "2"], &reference);
    assert!(o.status.success(), "{}", stderr(&o));
    // Stopped after two points on one thread: the two are kept, nothing final is written.
    let o = run_owned(&args, &["--threads", "1", "--stop-after", "2"], &resumed);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("2 of 6 points") && err.contains("--resume"),
        "{err}"
    );
    assert_eq!(kept_points(&resumed), 2);
    assert!(!resumed.join("classification.csv").exists());
    // Resumed (stopped once more on the way), then finished on another thread count.
    let o = run_owned(
        &args,
        &["--threads", "1", "--resume", "--stop-after", "1"],
        &resumed,
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert_eq!(kept_points(&resumed), 3);
    let o = run_owned(&args, &["--threads", "2", "--resume"], &resumed);
    let err = stderr(&o);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains("resuming: 3 of 6 points already finished"),
        "{err}"
    );
    assert_same_files(
        &reference,
        &resumed,
        &[
            "bifurcation.csv",
            "classification.csv",
            "bifurcation.png",
            "bifurcation.svg",
        ],
    );
    assert!(!resumed.join(".sweep").exists());
    for d in [reference, resumed] {
        std::fs::remove_dir_all(d).unwrap();
    }
}

#[test]
fn a_stopped_sweep2d_resumes_to_the_files_of_an_uninterrupted_run() {
    let (reference, resumed) = (scratch("resume2d-ref"), scratch("resume2d"));
    let args = small_sweep2d();
    let o = run_owned(&args, &[], &reference);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = run_owned(&args, &["--threads", "1", "--stop-after", "4"], &resumed);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert_eq!(kept_points(&resumed), 4);
    assert!(!resumed.join("regime.csv").exists());
    let o = run_owned(&args, &["--resume"], &resumed);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_same_files(
        &reference,
        &resumed,
        &["regime.csv", "regime.png", "regime.svg"],
    );
    for d in [reference, resumed] {
        std::fs::remove_dir_all(d).unwrap();
    }
}

/// Starts a sweep of `n` points on one thread with stderr piped that stops after `paused`
/// points and waits for a signal; returns it once it waits.
fn paused(
    n: usize,
    paused: usize,
    out: &Path,
) -> (std::process::Child, BufReader<std::process::ChildStderr>) {
    let mut child = bin()
        .args(small_sweep(n))
        .args([
            "--threads",
            "1",
            "--pause-after",
            &paused.to_string(),
            "--out",
        ])
        .arg(out)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut err = BufReader::new(child.stderr.take().unwrap());
    let mut line = String::new();
    loop {
        line.clear();
        assert!(
            err.read_line(&mut line).unwrap() > 0,
            "the sweep did not pause"
        );
        if line.starts_with("paused after") {
            break;
        }
    }
    (child, err)
}

fn signal(child: &std::process::Child, sig: i32) {
    // SAFETY: kill(2) on the child's pid; no memory is passed.
    assert_eq!(unsafe { libc::kill(child.id() as i32, sig) }, 0);
}

/// A signal while a sweep runs: the finished points are kept, the exit is 128 + the signal with
/// a message, and `--resume` ends with the files of an uninterrupted run.
fn interrupted_and_resumed(number: i32, name: &str) {
    let (reference, dir) = (scratch(&format!("{name}-ref")), scratch(name));
    let n = 5;
    let (mut child, mut err) = paused(n, 2, &dir);
    signal(&child, number);
    let status = child.wait().unwrap();
    let mut rest = String::new();
    std::io::Read::read_to_string(&mut err, &mut rest).unwrap();
    assert_eq!(status.code(), Some(128 + number), "{rest}");
    assert!(
        rest.contains(&format!("interrupted by {name}: 2 of 5 points"))
            && rest.contains("--resume"),
        "{rest}"
    );
    assert_eq!(kept_points(&dir), 2);
    assert!(!dir.join("classification.csv").exists());
    let o = run_owned(&small_sweep(n), &["--resume", "--threads", "2"], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("resuming: 2 of 5"), "{}", stderr(&o));
    let o = run_owned(&small_sweep(n), &["--threads", "2"], &reference);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_same_files(
        &reference,
        &dir,
        &["bifurcation.csv", "classification.csv", "bifurcation.png"],
    );
    for d in [reference, dir] {
        std::fs::remove_dir_all(d).unwrap();
    }
}

#[test]
fn sigterm_keeps_the_finished_points_and_resume_finishes_the_sweep() {
    interrupted_and_resumed(libc::SIGTERM, "SIGTERM");
}

#[test]
fn sigint_keeps_the_finished_points_and_resume_finishes_the_sweep() {
    interrupted_and_resumed(libc::SIGINT, "SIGINT");
}

#[test]
fn a_second_sweep_into_the_same_out_is_refused() {
    let dir = scratch("lock");
    let (mut first, _err) = paused(5, 1, &dir);
    let o = run_owned(&small_sweep(3), &[], &dir);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("in use by another sweep"), "{err}");
    signal(&first, libc::SIGTERM);
    assert!(!first.wait().unwrap().success());
    // Once the first has ended the directory is free again (its kept points discarded on
    // request).
    let o = run_owned(&small_sweep(3), &["--restart"], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A sweep into a directory holding another run's kept points starts only when told what to do
/// with them: refused without --resume or --restart (exit 1, a message naming both, every file
/// as it was), continued by --resume, discarded by --restart (which gives the files of an
/// uninterrupted run).
#[test]
fn a_sweep_over_kept_points_needs_resume_or_restart() {
    let (reference, dir) = (scratch("choice-ref"), scratch("choice"));
    let o = run_owned(&small_sweep(4), &["--threads", "2"], &reference);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = run_owned(
        &small_sweep(4),
        &["--threads", "1", "--stop-after", "2"],
        &dir,
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert_eq!(kept_points(&dir), 2);
    let before = files(&dir);
    for args in [small_sweep(4), small_sweep(5)] {
        let o = run_owned(&args, &["--threads", "1"], &dir);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{err}");
        assert!(
            err.contains("--resume") && err.contains("--restart") && err.contains("2 points"),
            "{err}"
        );
        assert!(
            files(&dir) == before,
            "a refused sweep changed {}",
            dir.display()
        );
    }
    let o = run_owned(&small_sweep(4), &["--resume", "--restart"], &dir);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(files(&dir) == before);
    // --restart with other settings discards the kept points and starts afresh.
    let o = run_owned(
        &small_sweep(5),
        &["--restart", "--threads", "1", "--stop-after", "1"],
        &dir,
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert_eq!(kept_points(&dir), 1);
    // --restart with the reference's settings ends with its files.
    let o = run_owned(&small_sweep(4), &["--restart", "--threads", "2"], &dir);
    let err = stderr(&o);
    assert!(o.status.success(), "{err}");
    assert!(!err.contains("resuming"), "{err}");
    assert_same_files(&reference, &dir, &["bifurcation.csv", "classification.csv"]);
    // A finished sweep leaves no kept points: the same command runs again without a flag.
    let o = run_owned(&small_sweep(4), &["--threads", "2"], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    // The same for a regime map.
    let o = run_owned(
        &small_sweep2d(),
        &["--threads", "1", "--stop-after", "1"],
        &dir,
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let before = files(&dir);
    let o = run_owned(&small_sweep2d(), &[], &dir);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("--resume") && err.contains("--restart"),
        "{err}"
    );
    assert!(files(&dir) == before);
    let o = run_owned(&small_sweep2d(), &["--resume"], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    for d in [reference, dir] {
        std::fs::remove_dir_all(d).unwrap();
    }
}

#[test]
fn files_of_an_earlier_sweep_are_not_taken_for_new_results() {
    let dir = scratch("stale");
    let o = run_owned(&small_sweep(3), &[], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(dir.join("classification.csv").exists());
    // A new sweep removes the old results before it starts: stopped, it leaves none.
    let o = run_owned(
        &small_sweep(4),
        &["--stop-after", "1", "--threads", "1"],
        &dir,
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    for f in [
        "classification.csv",
        "bifurcation.csv",
        "bifurcation.png",
        "bifurcation.svg",
    ] {
        assert!(
            !dir.join(f).exists(),
            "{f} of the earlier run is still there"
        );
    }
    // Its points cannot be resumed by a sweep with other settings.
    let o = run_owned(&small_sweep(5), &["--resume"], &dir);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("other settings"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn sweeps_off_a_terminal_print_progress_lines() {
    let dir = scratch("progress");
    let o = run_owned(&small_sweep(40), &["--threads", "2"], &dir);
    let err = stderr(&o);
    assert!(o.status.success(), "{err}");
    let lines: Vec<&str> = err
        .lines()
        .filter(|l| l.starts_with("progress: "))
        .collect();
    // A line every 5 % of 40 points: after every second point.
    assert_eq!(lines.len(), 20, "{err}");
    assert_eq!(lines[0], "progress: 2/40 points (5%)");
    assert_eq!(lines[19], "progress: 40/40 points (100%)");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_sweep_whose_every_point_fails_exits_non_zero() {
    let dir = scratch("all-fail");
    let o = run(
        &[
            "sweep",
            "--param",
            "mesh.backlash0",
            "--from",
            "-2um",
            "--to",
            "-1um",
            "--steps",
            "3",
        ],
        &dir,
    );
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("every one of the 3 points failed") && err.contains("mesh.backlash0"),
        "{err}"
    );
    let cls = std::fs::read_to_string(dir.join("classification.csv")).unwrap();
    assert_eq!(
        cls.lines().filter(|l| l.contains(",failed,")).count(),
        3,
        "{cls}"
    );
    // The same for a regime map.
    let o = run(
        &[
            "sweep2d",
            "--x",
            "pinion.Ra",
            "--x-from",
            "1um",
            "--x-to",
            "2um",
            "--x-steps",
            "2",
            "--y",
            "mesh.backlash0",
            "--y-from",
            "-2um",
            "--y-to",
            "-1um",
            "--y-steps",
            "2",
        ],
        &dir,
    );
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("every one of the 4 points failed"), "{err}");
    let map = std::fs::read_to_string(dir.join("regime.csv")).unwrap();
    assert_eq!(
        map.lines().filter(|l| l.contains(",failed,")).count(),
        4,
        "{map}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn huge_steps_and_periods_are_refused() {
    let e = refused(&[
        "sweep",
        "--param",
        "pinion.Ra",
        "--from",
        "0.1um",
        "--to",
        "1um",
        "--steps",
        "18446744073709551615",
    ]);
    assert!(e.contains("--steps") && e.contains("100000"), "{e}");
    let e = refused(&["classify", "--periods", "1000000000000"]);
    assert!(e.contains("--periods"), "{e}");
    let e = refused(&["simulate", "--transient", "1000000000000"]);
    assert!(e.contains("--transient"), "{e}");
    let e = refused(&[
        "sweep2d",
        "--x",
        "pinion.Ra",
        "--x-from",
        "0.1um",
        "--x-to",
        "1um",
        "--x-steps",
        "1000",
        "--y",
        "gear.Ra",
        "--y-from",
        "0.1um",
        "--y-to",
        "1um",
        "--y-steps",
        "1000",
    ]);
    assert!(e.contains("1000000 cells"), "{e}");
}

#[test]
fn huge_samples_per_period_is_refused() {
    let e = refused(&["simulate", "--samples-per-period", "100000000"]);
    assert!(e.contains("--samples-per-period"), "{e}");
    let e = refused(&[
        "simulate",
        "--samples-per-period",
        "4096",
        "--periods",
        "100000",
    ]);
    assert!(e.contains("samples in one time series"), "{e}");
}

#[test]
fn huge_thread_count_is_refused() {
    let e = refused(&[
        "sweep",
        "--param",
        "pinion.Ra",
        "--from",
        "0.1um",
        "--to",
        "1um",
        "--threads",
        "10000",
    ]);
    assert!(e.contains("--threads") && e.contains("256"), "{e}");
}

#[test]
fn huge_harmonics_is_refused() {
    let e = refused(&["simulate", "--harmonics", "100000000"]);
    assert!(e.contains("--harmonics") && e.contains("1000"), "{e}");
}

#[test]
fn classify_with_zero_periods_is_refused() {
    let e = refused(&["classify", "--periods", "0"]);
    assert!(e.contains("--periods"), "{e}");
}

#[test]
fn zero_lyapunov_separation_is_refused() {
    let e = refused(&["classify", "--lyapunov", "--d0", "0"]);
    assert!(e.contains("--d0"), "{e}");
    let e = refused(&["classify", "--lyapunov", "--d0", "nan"]);
    assert!(e.contains("--d0"), "{e}");
}

#[test]
fn linked_parameters_of_different_units_are_refused() {
    let e = refused(&[
        "sweep",
        "--param",
        "pinion.Ra,operating.speed",
        "--from",
        "1",
        "--to",
        "2",
    ]);
    assert!(
        e.contains("pinion.Ra (m)") && e.contains("operating.speed (rad/s)"),
        "{e}"
    );
}

#[test]
fn the_same_variable_on_both_sweep2d_axes_is_refused() {
    let e = refused(&[
        "sweep2d",
        "--x",
        "pinion.Ra,gear.Ra",
        "--x-from",
        "0.1um",
        "--x-to",
        "1um",
        "--y",
        "gear.Ra",
        "--y-from",
        "0.1um",
        "--y-to",
        "1um",
    ]);
    assert!(e.contains("gear.Ra is on both axes"), "{e}");
}

#[test]
fn unknown_names_get_a_suggestion() {
    let e = refused(&["classify", "--set", "pinion.ra=1e-6"]);
    assert!(e.contains("did you mean pinion.Ra"), "{e}");
    let e = refused(&[
        "sweep",
        "--param",
        "operating.sped",
        "--from",
        "1",
        "--to",
        "2",
    ]);
    assert!(e.contains("did you mean operating.speed"), "{e}");
}

/// A short classification run; returns stdout.
fn classify_quick(extra: &[&str]) -> String {
    let dir = scratch("quick");
    let o = bin()
        .args(["classify", "--transient", "2", "--periods", "4"])
        .args(extra)
        .arg("--out")
        .arg(&dir)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    std::fs::remove_dir_all(&dir).unwrap();
    String::from_utf8_lossy(&o.stdout).into_owned()
}

#[test]
fn micro_sign_units_and_boolean_words_are_accepted() {
    let out = classify_quick(&[
        "--set",
        "pinion.Ra=0.45µm",
        "--set",
        "gear.Ra=0.45um",
        "--set",
        "model.roughness=false",
        "--set",
        "model.friction=true",
    ]);
    assert!(
        out.contains("Ra = 0.45 µm") && out.contains("roughness off; friction on"),
        "{out}"
    );
    let e = refused(&["classify", "--set", "model.friction=maybe"]);
    assert!(e.contains("true/false"), "{e}");
}

#[test]
fn params_files_take_the_fmu_names_with_units() {
    let example =
        Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../..")).join("params/example.toml");
    let out = classify_quick(&["--params", example.to_str().unwrap()]);
    assert!(
        out.contains("n = 3000 rpm")
            && out.contains("Ra = 0.40 µm")
            && out.contains("friction off"),
        "{out}"
    );
    let dir = scratch("params-json");
    let json = dir.join("p.json");
    std::fs::write(
        &json,
        r#"{"operating.speed": "2000rpm", "model": {"friction": false}}"#,
    )
    .unwrap();
    let out = classify_quick(&["--params", json.to_str().unwrap()]);
    assert!(
        out.contains("n = 2000 rpm") && out.contains("friction off"),
        "{out}"
    );
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "[operating]\nsped = \"2000rpm\"\n").unwrap();
    let e = refused(&["classify", "--params", bad.to_str().unwrap()]);
    assert!(
        e.contains("bad.toml") && e.contains("did you mean operating.speed"),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A value out of range is answered in the variable's display unit, says what unit the number
/// was read in, and suggests the unit the user probably meant, from --set and parameter files.
#[test]
fn out_of_range_values_are_answered_in_the_display_unit_with_a_hint() {
    let e = refused(&["classify", "--set", "pinion.Ra=1.6"]);
    assert!(
        e.contains(
            "pinion.Ra = 1.6: out of range, allowed [0.01, 50] um (the value is in m); did you \
             mean 1.6um?"
        ),
        "{e}"
    );
    let e = refused(&["classify", "--set", "pinion.helix_angle=30"]);
    assert!(
        e.contains("allowed [-45, 45] deg (the value is in rad); did you mean 30deg?"),
        "{e}"
    );
    let dir = scratch("range-files");
    let toml = dir.join("p.toml");
    std::fs::write(&toml, "[gear]\nRa = 1.6\n").unwrap();
    let e = refused(&["classify", "--params", toml.to_str().unwrap()]);
    assert!(
        e.contains("p.toml: gear.Ra = 1.6: out of range") && e.contains("did you mean 1.6um?"),
        "{e}"
    );
    let json = dir.join("p.json");
    std::fs::write(&json, r#"{"mesh.backlash0": "50mm"}"#).unwrap();
    let e = refused(&["classify", "--params", json.to_str().unwrap()]);
    assert!(
        e.contains("mesh.backlash0 = 50mm: out of range, allowed [0, 10000] um (50mm = 0.05 m)")
            && e.contains("did you mean 50um?"),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Misspelt or internal names in parameter files get a "did you mean" with the FMU's names, as
/// in --set: a dotted internal name, an array where the FMU has one name per axis, an output.
#[test]
fn params_file_names_get_a_suggestion() {
    let dir = scratch("params-names");
    let cases = [
        (
            "a.toml",
            "[operating]\ndrive_torque = 300\n",
            "did you mean drive.torque?",
        ),
        (
            "b.json",
            r#"{"pinion": {"support_stiffness": [1e8, 1e8]}}"#,
            "did you mean pinion.support_stiffness_x or pinion.support_stiffness_y or \
             pinion.support_stiffness_z?",
        ),
        (
            "c.toml",
            "[mesh]\nbacklash = 1e-5\n",
            "did you mean mesh.backlash0?",
        ),
        (
            "d.json",
            r#"{"pinoin": {"Ra": "0.4um"}}"#,
            "did you mean pinion.Ra",
        ),
    ];
    for (name, text, hint) in cases {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        let e = refused(&["classify", "--params", path.to_str().unwrap()]);
        assert!(e.contains(name) && e.contains(hint), "{name}: {e}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `simulate` prints the bodies in use (the calculated parameters, from the geometry of the
/// pair given), and warns on stderr when the loads do not balance through the ratio.
#[test]
fn simulate_prints_the_bodies_in_use_and_warns_about_unbalanced_loads() {
    use beveloid::params::Params;
    let dir = scratch("bodies");
    let run = |extra: &[&str]| {
        bin()
            .args([
                "simulate",
                "--set",
                "mesh.stiffness_model=2",
                "--set",
                "pinion.teeth=25",
            ])
            .args([
                "--set",
                "gear.teeth=60",
                "--transient",
                "5",
                "--periods",
                "8",
            ])
            .args(extra)
            .arg("--out")
            .arg(&dir)
            .output()
            .unwrap()
    };
    let out = run(&["--set", "drive.torque=300"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut p = Params::default();
    (p.pinion.teeth, p.gear.teeth) = (25, 60);
    let body = p.pinion.body(&p.mesh);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains(&format!("pinion.body_mass = {:.4} kg", body.mass)),
        "{stdout}"
    );
    assert!(
        stdout.contains(&format!("pinion.body_inertia = {:.4e} kg.m2", body.inertia)),
        "{stdout}"
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("warning: drive.torque = 300 N.m"),
        "{stderr}"
    );
    assert!(stderr.contains("the balanced load is 720 N.m"), "{stderr}");
    let balanced = run(&["--set", "drive.torque=300", "--set", "load.torque=720"]);
    assert!(balanced.status.success());
    assert!(!String::from_utf8_lossy(&balanced.stderr).contains("warning"));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A CSV of the command line as (header, rows of fields); quoted fields (the evidence) may hold
/// commas, so fields are split outside quotes.
fn csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let split = |line: &str| {
        let (mut fields, mut cur, mut quoted) = (Vec::new(), String::new(), false);
        for ch in line.chars() {
            match ch {
                '"' => quoted = !quoted,
                ',' if !quoted => fields.push(std::mem::take(&mut cur)),
                c => cur.push(c),
            }
        }
        fields.push(cur);
        fields
    };
    let mut lines = text.lines();
    let header = split(lines.next().unwrap());
    (header, lines.map(split).collect())
}

fn column(header: &[String], name: &str) -> usize {
    header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name} in {header:?}"))
}

/// The class column stem of a motion label (as regime_probability.csv names them).
fn class_of(motion: &str) -> &'static str {
    match motion {
        "period-1" => "period1",
        m if m.starts_with("period-") => "period_n",
        "quasi-periodic" => "quasi_periodic",
        "chaotic" => "chaotic",
        "undetermined" => "undetermined",
        "failed" => "failed",
        m => panic!("unknown motion {m}"),
    }
}

/// Checks `regime_probability.csv` against the per-realization rows of `per_realization`
/// (`grid` grid columns): one line per grid point, its realizations the rows there, each class's
/// count the rows of that class, the fraction count/realizations, and the Wilson interval
/// around it inside [0, 1]. Returns the counts by class over the whole ensemble.
fn check_probability_table(
    dir: &Path,
    per_realization: &str,
    grid: usize,
    seeds: &[u64],
) -> std::collections::BTreeMap<String, usize> {
    let (h, rows) = csv(&dir.join(per_realization));
    assert_eq!(h[grid], "seed", "{h:?}");
    let (ph, prob) = csv(&dir.join("regime_probability.csv"));
    assert_eq!(ph[..grid], h[..grid]);
    assert_eq!(rows.len(), prob.len() * seeds.len());
    let motion = column(&h, "motion");
    let mut total = std::collections::BTreeMap::new();
    for (g, p) in prob.iter().enumerate() {
        let group = &rows[g * seeds.len()..(g + 1) * seeds.len()];
        // Ordered by grid point, then by seed as given; the grid fields are the rows'.
        let got: Vec<u64> = group.iter().map(|r| r[grid].parse().unwrap()).collect();
        assert_eq!(got, seeds);
        for r in group {
            assert_eq!(r[..grid], p[..grid]);
        }
        let n: usize = p[column(&ph, "realizations")].parse().unwrap();
        assert_eq!(n, seeds.len());
        let mut sum = 0;
        for class in [
            "period1",
            "period_n",
            "quasi_periodic",
            "chaotic",
            "undetermined",
            "failed",
        ] {
            let count = group
                .iter()
                .filter(|r| class_of(&r[motion]) == class)
                .count();
            let field = |s: &str| -> f64 { p[column(&ph, s)].parse().unwrap() };
            assert_eq!(
                field(&format!("n_{class}")) as usize,
                count,
                "{class} at {p:?}"
            );
            let frac = field(&format!("p_{class}"));
            assert_eq!(frac, count as f64 / n as f64, "{class}");
            let (lo, hi) = (
                field(&format!("p_{class}_lo")),
                field(&format!("p_{class}_hi")),
            );
            assert!(
                0.0 <= lo && lo <= frac && frac <= hi && hi <= 1.0,
                "{class}: {p:?}"
            );
            // Wilson, not Wald: never a zero-width interval at 0 or n.
            assert!(hi - lo > 0.05, "{class}: {p:?}");
            sum += count;
            *total.entry(class.to_string()).or_insert(0) += count;
        }
        assert_eq!(sum, n);
    }
    total
}

#[test]
fn an_ensemble_sweep_tables_the_counts_of_its_realizations() {
    let dir = scratch("ensemble");
    let o = run_owned(&small_sweep(2), &["--seeds", "0..2"], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    check_probability_table(&dir, "classification.csv", 1, &[0, 1, 2]);
    let (h, rows) = csv(&dir.join("bifurcation.csv"));
    assert_eq!(h[..2], ["value_um".to_string(), "seed".to_string()]);
    assert_eq!(
        rows.len(),
        2 * 3 * 10,
        "one section point per period and realization"
    );
    for f in ["regime_probability.png", "regime_probability.svg"] {
        assert!(dir.join(f).exists(), "{f}");
    }
    // The realizations differ: the seeds reach the model (the W–M phases move δ).
    let (_, cls) = csv(&dir.join("classification.csv"));
    let k = column(&h, "dte_um");
    let first = |seed: &str| -> Vec<String> {
        rows.iter()
            .filter(|r| r[0] == rows[0][0] && r[1] == seed)
            .map(|r| r[k].clone())
            .collect()
    };
    assert_ne!(first("1"), first("2"));
    assert_eq!(cls.len(), 6);
    // A list is taken in its order; a seed twice, a reversed range or a swept seed are refused.
    let o = run_owned(&small_sweep(1), &["--seeds", "2,0"], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    check_probability_table(&dir, "classification.csv", 1, &[2, 0]);
    for bad in ["1,1", "3..1", "x"] {
        let o = run_owned(&small_sweep(1), &["--seeds", bad], &dir);
        assert!(!o.status.success());
        assert!(stderr(&o).contains("--seeds"), "{}", stderr(&o));
    }
    let err = refused(&[
        "sweep",
        "--param",
        "surface.seed",
        "--from",
        "1",
        "--to",
        "2",
        "--seeds",
        "0..1",
    ]);
    assert!(err.contains("also swept"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_ensemble_regime_map_tables_each_cell() {
    let dir = scratch("ensemble2d");
    let o = run_owned(&small_sweep2d(), &["--seeds", "1..2"], &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    check_probability_table(&dir, "regime.csv", 2, &[1, 2]);
    let (_, prob) = csv(&dir.join("regime_probability.csv"));
    assert_eq!(prob.len(), 6, "3 × 2 cells");
    for f in [
        "regime_probability.png",
        "regime_probability.svg",
        "regime.png",
    ] {
        assert!(dir.join(f).exists(), "{f}");
    }
    let svg = std::fs::read_to_string(dir.join("regime_probability.svg")).unwrap();
    assert!(
        svg.contains("P(chaotic)") && svg.contains("P(not period-1)"),
        "both maps"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_interrupted_ensemble_resumes_to_the_files_of_an_uninterrupted_run() {
    let (reference, resumed) = (scratch("ens-ref"), scratch("ens-resume"));
    let args = small_sweep(2);
    let seeds = ["--seeds", "0..2"];
    let o = run_owned(
        &args,
        &[&seeds[..], &["--threads", "2"]].concat(),
        &reference,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let o = run_owned(
        &args,
        &[&seeds[..], &["--threads", "1", "--stop-after", "2"]].concat(),
        &resumed,
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("2 of 6 points"), "{}", stderr(&o));
    assert_eq!(kept_points(&resumed), 2);
    assert!(!resumed.join("regime_probability.csv").exists());
    // Another seed set is another sweep: refused for --resume.
    let o = run_owned(&args, &["--seeds", "0..3", "--resume"], &resumed);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("other settings"), "{}", stderr(&o));
    let o = run_owned(&args, &[&seeds[..], &["--resume"]].concat(), &resumed);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("resuming: 2 of 6 points"),
        "{}",
        stderr(&o)
    );
    assert_same_files(
        &reference,
        &resumed,
        &[
            "classification.csv",
            "bifurcation.csv",
            "regime_probability.csv",
            "regime_probability.png",
            "regime_probability.svg",
        ],
    );
    for d in [reference, resumed] {
        std::fs::remove_dir_all(d).unwrap();
    }
}

/// `classify --periods 5`: five section points are too few for the 0–1 test (and to see
/// periods up to 8), so the motion is undetermined, not quasi-periodic.
#[test]
fn classify_on_five_periods_is_undetermined() {
    let dir = scratch("undetermined");
    // The default pair rings for hundreds of mesh periods: after 5 periods nothing repeats.
    let o = bin()
        .args(["classify", "--transient", "5", "--periods", "5", "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("classify.json")).unwrap()).unwrap();
    assert_eq!(json["motion"], "undetermined", "{json}");
    assert_eq!(json["code"], -2);
    std::fs::remove_dir_all(&dir).unwrap();
}

const RECONSTRUCTION: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../params/paper-reconstruction.toml"
);

/// The reconstructed paper case at Ra 2.0 µm (issue 28): the 0–1 test reads chaos there at the
/// file's tolerance and at the tighter one, but λ₁ < 0, so the label is "quasi-periodic
/// (uncertain)" with λ₁ and the reason, never chaotic.
#[test]
fn a_chaotic_verdict_with_a_negative_lyapunov_exponent_is_relabelled() {
    let dir = scratch("relabel");
    let o = bin()
        .args(["classify", "--params", RECONSTRUCTION])
        .args(["--set", "pinion.Ra=2.0um", "--set", "gear.Ra=2.0um"])
        .args(["--transient", "600", "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("classify.json")).unwrap()).unwrap();
    let lambda = json["lyapunov_per_s"].as_f64().unwrap();
    assert!(lambda < 0.0, "{json}");
    assert!(
        json["k"].as_f64().unwrap() > 0.5,
        "the 0–1 test reads chaos: {json}"
    );
    assert_eq!(json["motion"], "quasi-periodic", "{json}");
    assert!(
        json["uncertain"]
            .as_str()
            .is_some_and(|u| u.contains("0-1 test chaotic but lambda_1")),
        "{json}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// In an ensemble sweep of the reconstruction (short runs), every chaotic row has λ₁ > 0 in it,
/// and the rows the 0–1 test called chaotic with λ₁ ≤ 0 are quasi-periodic (uncertain): both
/// occur here, so the rule is exercised both ways.
#[test]
fn no_chaotic_row_without_a_positive_lyapunov_exponent() {
    let dir = scratch("chaos-proof");
    let o = bin()
        .args(["sweep", "--params", RECONSTRUCTION])
        .args([
            "--param",
            "pinion.Ra,gear.Ra",
            "--from",
            "0.1um",
            "--to",
            "3.0um",
        ])
        .args([
            "--steps",
            "4",
            "--seeds",
            "1..2",
            "--transient",
            "20",
            "--periods",
            "30",
        ])
        .arg("--out")
        .arg(&dir)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let (h, rows) = csv(&dir.join("classification.csv"));
    let (m, l, e) = (
        column(&h, "motion"),
        column(&h, "lyapunov_per_s"),
        column(&h, "evidence"),
    );
    let (mut chaotic, mut relabelled) = (0, 0);
    for r in &rows {
        if r[m] == "chaotic" {
            let lambda: f64 = r[l].parse().unwrap_or_else(|_| panic!("no λ₁: {r:?}"));
            assert!(lambda > 0.0, "{r:?}");
            chaotic += 1;
        }
        if r[e].contains("0-1 test chaotic but lambda_1") {
            assert_eq!(r[m], "quasi-periodic");
            assert!(r[l].parse::<f64>().unwrap() <= 0.0, "{r:?}");
            relabelled += 1;
        }
    }
    assert!(chaotic > 0 && relabelled > 0, "{rows:?}");
    check_probability_table(&dir, "classification.csv", 1, &[1, 2]);
    std::fs::remove_dir_all(&dir).unwrap();
}

//! `beveloid simulate --stop-time T --output-interval H --output-file F.csv` against the FMU
//! itself: the cdylib driven through its C ABI as fmpy drives it (fmi2SetupExperiment with the
//! stop time, the same start values, fmi2DoStep from one communication point to the next,
//! every output read with fmi2GetReal/fmi2GetInteger) gives the CSV's numbers bit for bit; and
//! `beveloid variables` lists the variable table. The cdylib is the gear FMU crate's
//! (`fmus/beveloid_gear`), built by the same workspace test run (`cargo test --workspace`).

#[path = "../../../fmus/beveloid_gear/tests/common/mod.rs"]
mod common;

use beveloid::simulation::variables::variables;
use beveloid::variables::Causality;
use common::{abi_outputs, Fmu, OK};
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_beveloid"))
}

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("beveloid-record-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The CSV: header names and rows of values.
fn read_csv(path: &std::path::Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse::<f64>().unwrap()).collect())
        .collect();
    (header, rows)
}

/// fmpy's communication points for a variable step size: n·H, the last clipped to T.
fn fmpy_points(stop: f64, h: f64) -> Vec<f64> {
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.abs().max(b.abs());
    let (mut t, mut n, mut points) = (0.0, 0u64, vec![0.0]);
    while !(t > stop || close(t, stop)) {
        let regular = (n + 1) as f64 * h;
        let next = if regular > stop && !close(regular, stop) {
            stop
        } else {
            regular
        };
        points.push(next);
        t = next;
        if close(t, regular) {
            n += 1;
        }
    }
    points
}

#[test]
fn the_recorded_csv_is_the_fmus_own_results_bit_for_bit() {
    let dir = scratch("abi");
    let csv = dir.join("r.csv");
    // A stop time off the output grid: the last row is the stop time, as in fmpy.
    let (stop, h) = (2.05e-3, 1e-4);
    let o = bin()
        .args([
            "simulate",
            "--stop-time",
            "2.05e-3",
            "--output-interval",
            "1e-4",
        ])
        .args([
            "--set",
            "pinion.Ra=0.4um",
            "--set",
            "operating.speed=3000rpm",
        ])
        .arg("--output-file")
        .arg(&csv)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (header, rows) = read_csv(&csv);
    let outputs: Vec<&str> = variables()
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.name)
        .collect();
    assert_eq!(header[0], "time");
    assert_eq!(&header[1..], &outputs[..]);
    let points = fmpy_points(stop, h);
    assert_eq!(rows.len(), 22);
    assert_eq!(rows.len(), points.len());

    let fmu = Fmu::load();
    let inst = fmu.instance("record", false);
    assert_eq!(inst.set_real("pinion.Ra", 4e-7), OK);
    assert_eq!(
        inst.set_real("operating.speed", 100.0 * std::f64::consts::PI),
        OK
    );
    inst.initialize(Some(stop));
    for (k, row) in rows.iter().enumerate() {
        if k > 0 {
            let t = points[k - 1];
            assert_eq!(
                inst.do_step(t, points[k] - t),
                OK,
                "{:?}",
                inst.log.messages()
            );
        }
        assert_eq!(row[0].to_bits(), points[k].to_bits(), "time of row {k}");
        let abi = abi_outputs(&inst);
        for (j, (csv, fmu)) in row[1..].iter().zip(&abi).enumerate() {
            assert!(
                csv.to_bits() == fmu.to_bits(),
                "row {k} (t = {}), {}: CSV {csv:e}, FMU {fmu:e}",
                points[k],
                outputs[j]
            );
        }
    }
    assert_eq!(*rows.last().unwrap().first().unwrap(), stop);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_recording_takes_a_list_of_names_and_refuses_bad_ones() {
    let dir = scratch("names");
    // The folder of the file is made if missing.
    let csv = dir.join("sub").join("r.csv");
    let run = |extra: &[&str]| {
        bin()
            .args([
                "simulate",
                "--stop-time",
                "5e-4",
                "--output-interval",
                "2.5e-4",
            ])
            .args(extra)
            .arg("--output-file")
            .arg(&csv)
            .output()
            .unwrap()
    };
    let o = run(&["--output", "mesh.dte,pinion.Ra", "--set", "pinion.Ra=0.2um"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "time,mesh.dte,pinion.Ra");
    assert_eq!(lines.len(), 4, "{text}");
    let times: Vec<&str> = lines[1..]
        .iter()
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(times, ["0", "2.5e-4", "5e-4"]);
    // The parameter as set: 0.2um is the double of 2e-7.
    assert!(lines[1..].iter().all(|l| l.ends_with(",2e-7")), "{text}");
    // A misspelt name, a bad stop time: refused, and no file is left behind.
    std::fs::remove_file(&csv).unwrap();
    let o = run(&["--output", "mesh.dtee"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("did you mean mesh.dte"), "{err}");
    assert!(!csv.exists());
    let o = bin()
        .args(["simulate", "--stop-time", "-1", "--output-interval", "1e-4"])
        .arg("--output-file")
        .arg(&csv)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(!csv.exists());
    // More than 10⁷ rows: refused before any work.
    let o = bin()
        .args([
            "simulate",
            "--stop-time",
            "1e3",
            "--output-interval",
            "1e-6",
        ])
        .arg("--output-file")
        .arg(&csv)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("more than 1e7 rows"), "{err}");
    assert!(!csv.exists());
    // The analysis options do not mix with a recording.
    let o = run(&["--periods", "4"]);
    assert_eq!(o.status.code(), Some(2));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn variables_lists_the_whole_table() {
    let o = bin().arg("variables").output().unwrap();
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    let lines: Vec<&str> = text.lines().collect();
    let header: Vec<&str> = lines[0].split_whitespace().collect();
    assert_eq!(
        header,
        [
            "name",
            "causality",
            "variability",
            "unit",
            "default",
            "range",
            "description"
        ]
    );
    assert_eq!(lines.len(), 1 + variables().len());
    for (line, v) in lines[1..].iter().zip(variables()) {
        assert!(line.starts_with(&format!("{} ", v.name)), "{line}");
        assert!(line.ends_with(v.description), "{line}");
    }
    let ra = lines.iter().find(|l| l.starts_with("pinion.Ra ")).unwrap();
    let cells: Vec<&str> = ra.split_whitespace().collect();
    assert_eq!(
        &cells[1..6],
        ["parameter", "fixed", "m", "(um)", "2e-7"],
        "{ra}"
    );
    assert!(ra.contains("[1e-8, 5e-5]"), "{ra}");
    let o = bin()
        .args(["variables", "--causality", "input"])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&o.stdout);
    let names: Vec<&str> = text
        .lines()
        .skip(1)
        .map(|l| l.split(' ').next().unwrap())
        .collect();
    assert_eq!(names, ["drive.torque", "load.torque"]);
    let o = bin()
        .args(["variables", "--causality", "inputs"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
}

#[test]
fn help_says_what_the_product_is() {
    let o = bin().arg("--help").output().unwrap();
    let help = String::from_utf8_lossy(&o.stdout);
    assert!(
        help.starts_with("The command line of the crossed beveloid gear pair FMU"),
        "{help}"
    );
    for claim in [
        "FMI 2.0 and FMI 3.0",
        "Co-Simulation and Model Exchange",
        "Python package",
    ] {
        assert!(help.contains(claim), "{claim}: {help}");
    }
    assert!(!help.contains("FMI 2.0 Co-Simulation FMU"), "{help}");
    // What it claims is what the FMUs' model descriptions declare.
    use beveloid::simulation::fmu::GearFmu;
    let fmi2 = beveloid_fmi::fmi::model_description::model_description::<GearFmu>();
    let fmi3 = beveloid_fmi::fmi3::model_description::model_description::<GearFmu>();
    for (md, version) in [(fmi2, "2.0"), (fmi3, "3.0")] {
        assert!(
            md.contains(&format!("fmiVersion=\"{version}\"")),
            "{version}"
        );
        assert!(
            md.contains("<CoSimulation") && md.contains("<ModelExchange"),
            "{version}"
        );
    }
    assert!(
        help.contains("variables") && help.contains("sweep2d"),
        "{help}"
    );
}

//! `beveloid`: nonlinear-dynamics analysis of the crossed beveloid gear pair from the command
//! line: simulate one operating point (time series, four-panel figure), classify its motion,
//! sweep parameters for bifurcation diagrams and regime maps; list the FMU's variables, and
//! record the FMU's own experiment as fmpy and fmusim do (`simulate --output-file`).

use beveloid::analysis::checkpoint::{run_pending, write_atomic, Checkpoint, Existing, RunEnd};
use beveloid::analysis::plot::{
    self, Bifurcation, FourPanel, PlotError, ProbabilityMaps, ProbabilityPlot, RegimePlot,
};
use beveloid::analysis::study::{
    self, axis, axis_label, csv_unit, ensemble_regime_record, ensemble_sweep_record, load_params,
    read_params_file, regime_record, sweep_record, RunOptions,
};
use beveloid::analysis::{ensemble, export, fmu_run, Motion};
use beveloid::params::{Params, StiffnessModel};
use beveloid::simulation::fmu::GearFmu;
use clap::{Args, Parser, Subcommand};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::{IsTerminal, Write};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

/// `println!` that ignores a closed stdout (e.g. piped into `head`) instead of panicking.
macro_rules! say {
    ($($arg:tt)*) => {{
        let _ = writeln!(std::io::stdout(), $($arg)*);
    }};
}
use std::process::ExitCode;

/// Upper bounds of the command line's counts, shared with the Python package.
use beveloid::analysis::limits;

/// A count argument in `lo..=hi`.
fn count(lo: u64, hi: u64) -> clap::builder::RangedU64ValueParser<usize> {
    clap::builder::RangedU64ValueParser::<usize>::new().range(lo..=hi)
}

/// The first line of `--help`: what the product is.
const ABOUT: &str = "The command line of the crossed beveloid gear pair FMU: phase planes, \
    Poincaré maps, spectra, motion classification and parameter sweeps of the gear model, its \
    variables, and the FMU's own experiment recorded as fmpy and fmusim record it";

/// The rest of `--help`.
const LONG_ABOUT: &str = "The project builds the gear pair (8-DOF nonlinear dynamics with \
    time-varying mesh stiffness, backlash, fractal tooth roughness and EHL friction) as FMI 2.0 \
    and FMI 3.0 FMUs, each with Co-Simulation and Model Exchange, three drivetrain FMUs to chain \
    it with, this command line and the Python package `beveloid`. The command line runs the \
    same Rust model as the FMUs.";

/// Nonlinear-dynamics analysis of the crossed beveloid gear pair.
#[derive(Parser)]
#[command(
    name = "beveloid",
    version,
    about = ABOUT,
    long_about = format!("{ABOUT}.\n\n{LONG_ABOUT}")
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Simulate one operating point: time-series CSV and the four-panel figure; or, with
    /// --output-file, the FMU's own experiment from 0 to --stop-time recorded every
    /// --output-interval as fmpy and fmusim record it.
    Simulate {
        #[command(flatten)]
        common: Common,
        /// Record the FMU's experiment into this CSV (fmusim style: `time` and the FMU's
        /// variable names, values in SI, one row per output interval from 0 to --stop-time)
        /// instead of the analysis files of --out.
        #[arg(long, requires_all = ["stop_time", "output_interval"],
              conflicts_with_all = ["samples_per_period", "shown", "harmonics", "transient",
                                    "periods", "max_period", "rel_tol", "out"])]
        output_file: Option<PathBuf>,
        /// Stop time T of the recorded experiment (s).
        #[arg(long, requires = "output_file", allow_hyphen_values = true)]
        stop_time: Option<f64>,
        /// Output interval H of the recorded experiment (s): rows at 0, H, 2H, ... and T.
        #[arg(long, requires = "output_file", allow_hyphen_values = true)]
        output_interval: Option<f64>,
        /// Variables recorded, comma-separated FMU names (outputs or parameters; default: every
        /// output).
        #[arg(long, value_delimiter = ',', requires = "output_file")]
        output: Vec<String>,
        /// Samples per mesh period of the time series (the fractal STE puts ~100 roughness
        /// wavelengths into each mesh period, which the phase plane only shows when resolved);
        /// 1 to 4096, and periods × samples per period at most 10⁷.
        #[arg(long, default_value_t = 512, value_parser = count(1, limits::SAMPLES_PER_PERIOD))]
        samples_per_period: usize,
        /// Mesh periods shown in the time-response panel.
        #[arg(long, default_value_t = 20)]
        shown: usize,
        /// Mesh-frequency harmonics marked in the spectrum (at most 1000).
        #[arg(long, default_value_t = 6, value_parser = count(0, limits::HARMONICS))]
        harmonics: usize,
    },
    /// Classify the motion at one operating point (printed, and written as JSON).
    Classify {
        #[command(flatten)]
        common: Common,
        /// Estimate the largest Lyapunov exponent λ₁ whatever the motion (Benettin, two
        /// trajectories from the end of the record; slower). Without it λ₁ is computed only to
        /// check a chaotic verdict, which needs λ₁ > 0.
        #[arg(long)]
        lyapunov: bool,
        /// Initial separation d₀ of the Lyapunov companion trajectory (m; above 0, at most 1e-3).
        #[arg(long, default_value_t = 1e-9)]
        d0: f64,
    },
    /// List every variable of the FMU (name, causality, variability, unit, default, range,
    /// description), from its variable table.
    Variables {
        /// Only the variables of this causality (parameter, input, output, local).
        #[arg(long)]
        causality: Option<String>,
    },
    /// Bifurcation sweep of one parameter (or linked parameters, comma-separated).
    Sweep {
        #[command(flatten)]
        common: Common,
        #[command(flatten)]
        run: SweepRun,
        /// Variable name(s), e.g. `pinion.Ra,gear.Ra` or `operating.speed`.
        #[arg(long)]
        param: String,
        /// First value (SI, or with a display unit: 0.2um, 1000rpm).
        #[arg(long, allow_hyphen_values = true)]
        from: String,
        /// Last value.
        #[arg(long, allow_hyphen_values = true)]
        to: String,
        /// Number of values (1 to 100000).
        #[arg(long, default_value_t = 50, value_parser = count(1, limits::POINTS))]
        steps: usize,
        /// Estimate the largest Lyapunov exponent λ₁ at every value (about triples the work of a
        /// periodic point). Without it λ₁ is computed only where the 0–1 test reads chaos, which
        /// needs λ₁ > 0 to be labelled chaotic.
        #[arg(long)]
        lyapunov: bool,
    },
    /// 2-D sweep giving a regime map of the motion type.
    Sweep2d {
        #[command(flatten)]
        common: Common,
        #[command(flatten)]
        run: SweepRun,
        /// Horizontal variable name(s).
        #[arg(long)]
        x: String,
        /// First horizontal value.
        #[arg(long, allow_hyphen_values = true)]
        x_from: String,
        /// Last horizontal value.
        #[arg(long, allow_hyphen_values = true)]
        x_to: String,
        /// Horizontal values (1 to 100000; the map at most 100000 cells).
        #[arg(long, default_value_t = 20, value_parser = count(1, limits::POINTS))]
        x_steps: usize,
        /// Vertical variable name(s) (none of the horizontal ones).
        #[arg(long)]
        y: String,
        /// First vertical value.
        #[arg(long, allow_hyphen_values = true)]
        y_from: String,
        /// Last vertical value.
        #[arg(long, allow_hyphen_values = true)]
        y_to: String,
        /// Vertical values (1 to 100000; the map at most 100000 cells).
        #[arg(long, default_value_t = 20, value_parser = count(1, limits::POINTS))]
        y_steps: usize,
    },
}

/// Options of the sweeps' runs.
#[derive(Args)]
struct SweepRun {
    /// Run every grid point once for each Weierstrass–Mandelbrot phase seed (surface.seed) of
    /// this set: `A..B` (A to B, both included) or a list `0,3,7`. Adds a `seed` column to the
    /// per-realization rows and writes regime_probability.csv (per grid point: realizations, and
    /// the count, fraction and 95 % Wilson score interval of each motion class) with its figure.
    #[arg(long, value_name = "A..B|LIST")]
    seeds: Option<String>,
    /// Worker threads (0: one per core; at most 256).
    #[arg(long, default_value_t = 0, value_parser = count(0, limits::THREADS))]
    threads: usize,
    /// Keep the points already finished in --out by an interrupted run of the same sweep (same
    /// command, axes, parameters and sampling) and run only the others.
    #[arg(long, conflicts_with = "restart")]
    resume: bool,
    /// Discard the points an interrupted run left in --out and start afresh (without --resume
    /// or --restart a sweep into a directory holding another run's points is refused).
    #[arg(long)]
    restart: bool,
    /// Stop as if interrupted once this many points are finished in this run (for tests).
    #[arg(long, hide = true)]
    stop_after: Option<usize>,
    /// Once this many points are finished in this run, start no other and wait for SIGINT or
    /// SIGTERM (for tests: a signal at a known point of the run).
    #[arg(long, hide = true)]
    pause_after: Option<usize>,
}

/// Options every command accepts.
#[derive(Args)]
struct Common {
    /// Parameter file (TOML, or JSON by the .json extension): the FMU's variable names as in
    /// --set (`"pinion.Ra" = "0.8um"`, or `Ra = 0.8e-6` under `[pinion]`); see
    /// params/example.toml.
    #[arg(long)]
    params: Option<PathBuf>,
    /// Override a parameter by its FMU variable name, e.g. `--set pinion.Ra=0.8um` (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Output directory.
    #[arg(long, default_value = "out")]
    out: PathBuf,
    /// Mesh periods discarded as transient (at most 100000).
    #[arg(long, default_value_t = 200, value_parser = count(0, limits::PERIODS))]
    transient: usize,
    /// Mesh periods recorded, one Poincaré point each (1 to 100000).
    #[arg(long, default_value_t = 256, value_parser = count(1, limits::PERIODS))]
    periods: usize,
    /// Longest period reported as period-n (1 to 1000).
    #[arg(long, default_value_t = 8, value_parser = count(1, limits::MAX_PERIOD))]
    max_period: usize,
    /// Same-point tolerance relative to the attractor size (above 0, below 1).
    #[arg(long, default_value_t = 1e-3)]
    rel_tol: f64,
}

impl Common {
    fn load(&self) -> Result<Params, Failure> {
        limits::REL_TOL.check("--rel-tol", self.rel_tol)?;
        let p = self.params()?;
        for warning in beveloid::simulation::variables::initialization_warnings(&p) {
            eprintln!("warning: {warning}");
        }
        std::fs::create_dir_all(&self.out).map_err(|e| format!("{}: {e}", self.out.display()))?;
        Ok(p)
    }

    /// The parameters of --params and --set.
    fn params(&self) -> Result<Params, Failure> {
        let file = match &self.params {
            Some(path) => Some((read_params_file(path)?, path.display().to_string())),
            None => None,
        };
        let tables: Vec<(&serde_json::Value, &str)> =
            file.iter().map(|(t, s)| (t, s.as_str())).collect();
        Ok(load_params(&tables, &self.set)?)
    }

    /// The sampling and classifier settings.
    fn run(&self) -> RunOptions {
        RunOptions {
            transient: self.transient,
            periods: self.periods,
            max_period: self.max_period,
            rel_tol: self.rel_tol,
        }
    }
}

/// The operating point for figure titles, leaving out the swept variables `omit`; the model
/// switches on a second line.
fn operating_point(p: &Params, omit: &[String]) -> String {
    let skip = |name: &str| omit.iter().any(|n| n == name);
    let mut parts = Vec::new();
    if !skip("operating.speed") {
        parts.push(format!(
            "n = {:.0} rpm",
            p.operating.speed * 30.0 / std::f64::consts::PI
        ));
    }
    match (skip("pinion.Ra"), skip("gear.Ra")) {
        (false, false) if p.pinion.ra == p.gear.ra => {
            parts.push(format!("Ra = {:.2} µm", p.pinion.ra * 1e6))
        }
        (sp, sg) => {
            if !sp {
                parts.push(format!("Ra_p = {:.2} µm", p.pinion.ra * 1e6));
            }
            if !sg {
                parts.push(format!("Ra_g = {:.2} µm", p.gear.ra * 1e6));
            }
        }
    }
    if !skip("drive.torque") {
        parts.push(format!("T_p = {:.0} N·m", p.operating.drive_torque));
    }
    if !skip("load.torque") {
        parts.push(format!("T_g = {:.0} N·m", p.operating.load_torque));
    }
    if !skip("mesh.backlash0") {
        parts.push(format!("b₀ = {:.1} µm", p.mesh.backlash0 * 1e6));
    }
    let model = match p.mesh.stiffness_model {
        StiffnessModel::PotentialEnergy => "potential-energy",
        StiffnessModel::Harmonic => "harmonic",
    };
    let on = |b: bool| if b { "on" } else { "off" };
    format!(
        "{}\nmesh stiffness: {model}; roughness {}; friction {}; torque fluctuation {:.0} N·m",
        parts.join(", "),
        on(p.model.roughness),
        on(p.model.friction),
        p.operating.torque_fluctuation
    )
}

/// The calculated parameters in use (the bodies from the geometry, or as given), as the FMU
/// reports them after initialization: `pinion.body_mass = 2.832 kg, ...`.
fn calculated(p: &Params) -> String {
    use beveloid::variables::Access;
    let parts: Vec<String> = beveloid::simulation::variables::variables()
        .iter()
        .filter_map(|v| match v.access {
            Access::Calculated { get } => {
                let x = get(p);
                let x = if x.abs() >= 0.1 {
                    format!("{x:.4}")
                } else {
                    format!("{x:.4e}")
                };
                Some(format!("{} = {x} {}", v.name, v.unit.name()))
            }
            _ => None,
        })
        .collect();
    parts.join(", ")
}

/// Progress of a sweep on stderr: a bar on a terminal, else a line every 5 % (so that a log, CI
/// or a notebook sees it too).
struct Progress {
    total: usize,
    done: AtomicUsize,
    bar: Option<ProgressBar>,
}

impl Progress {
    fn new(total: usize, done: usize) -> Self {
        let bar = std::io::stderr().is_terminal().then(|| {
            let bar =
                ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::stderr());
            if let Ok(style) = ProgressStyle::with_template(
                "{bar:40} {pos}/{len} points, {elapsed} elapsed, ETA {eta}",
            ) {
                bar.set_style(style);
            }
            bar.set_position(done as u64);
            bar
        });
        let me = Self {
            total,
            done: AtomicUsize::new(done),
            bar,
        };
        if me.bar.is_none() && done > 0 {
            me.line(done);
        }
        me
    }

    fn line(&self, done: usize) {
        eprintln!(
            "progress: {done}/{} points ({}%)",
            self.total,
            done * 100 / self.total.max(1)
        );
    }

    /// Counts one finished point; returns the points finished so far.
    fn inc(&self) -> usize {
        let done = self.done.fetch_add(1, Ordering::SeqCst) + 1;
        match &self.bar {
            Some(bar) => bar.inc(1),
            None => {
                let every = self.total.div_ceil(20).max(1);
                if done % every == 0 || done == self.total {
                    self.line(done);
                }
            }
        }
        done
    }

    fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

fn written(paths: &[PathBuf]) {
    for p in paths {
        say!("wrote {}", p.display());
    }
}

fn simulate(c: &Common, spp: usize, shown: usize, harmonics: usize) -> Result<(), Failure> {
    let p = c.load()?;
    let study::Simulated {
        record: rec,
        classification: cls,
        poincare: set,
        spectrum,
    } = study::simulate(&p, &c.run(), spp)?;
    let fm = rec.mesh_frequency();
    let csv = |name: &str| c.out.join(name);
    export::time_series(&csv("simulate.csv"), &rec)?;
    export::poincare(&csv("poincare.csv"), &set.points)?;
    export::spectrum(&csv("spectrum.csv"), &spectrum)?;
    say!("{}", operating_point(&p, &[]).replace('\n', "; "));
    say!(
        "mesh frequency f_m = {fm:.2} Hz, motion: {}",
        cls.describe()
    );
    for h in spectrum.harmonics(fm, harmonics) {
        say!(
            "  {:.1} f_m: {:9.2} Hz  {:.4e} µm",
            h.frequency / fm,
            h.frequency,
            h.amplitude * 1e6
        );
    }
    say!("{}", calculated(&p));
    let um: Vec<f64> = rec.dte.iter().map(|x| x * 1e6).collect();
    let mut spectrum_um = spectrum.clone();
    spectrum_um.amplitude.iter_mut().for_each(|a| *a *= 1e6);
    let fig = FourPanel {
        title: operating_point(&p, &[]),
        time: rec.time.clone(),
        x: um,
        v: rec.dte_rate.clone(),
        poincare: set.points.iter().map(|q| [q[0] * 1e6, q[1]]).collect(),
        spectrum: spectrum_um,
        mesh_frequency: fm,
        harmonics,
        periods_shown: shown.min(c.periods),
        samples_per_period: spp,
        classification: Some(cls),
    };
    written(&[
        csv("simulate.csv"),
        csv("poincare.csv"),
        csv("spectrum.csv"),
    ]);
    written(&plot::four_panel(&c.out.join("simulate"), &fig)?);
    Ok(())
}

/// `simulate --output-file`: the FMU's experiment recorded as fmusim does.
fn record(
    c: &Common,
    path: &std::path::Path,
    (stop, interval): (f64, f64),
    names: &[String],
) -> Result<(), Failure> {
    let p = c.params()?;
    let vars = fmu_run::recorded(names)?;
    let rows = fmu_run::record_csv(p, stop, interval, &vars, path)?;
    say!(
        "wrote {} ({rows} rows of time and {} variables)",
        path.display(),
        vars.len()
    );
    Ok(())
}

/// `variables`: every variable of the table, as `fmpy info` lists them.
fn variables_cmd(causality: Option<&str>) -> Result<(), Failure> {
    let (header, rows) =
        beveloid_fmi::fmi::docs::rows::<GearFmu>(beveloid_fmi::fmi::Standard::Fmi2);
    let col = |name: &str| header.iter().position(|h| *h == name);
    let shown = [
        "name",
        "causality",
        "variability",
        "unit",
        "start",
        "range",
        "description",
    ];
    let cols: Vec<usize> = shown.iter().filter_map(|n| col(n)).collect();
    let causality_col = col("causality").ok_or("no causality column")?;
    if let Some(c) = causality {
        if !rows.iter().any(|r| r[causality_col] == c) {
            let known: std::collections::BTreeSet<&str> =
                rows.iter().map(|r| r[causality_col].as_str()).collect();
            return Err(format!(
                "--causality {c}: none, the causalities are {}",
                known.into_iter().collect::<Vec<_>>().join(", ")
            )
            .into());
        }
    }
    let rows: Vec<&Vec<String>> = rows
        .iter()
        .filter(|r| causality.map_or(true, |c| r[causality_col] == c))
        .collect();
    let titles: Vec<&str> = cols
        .iter()
        .map(|&i| {
            if header[i] == "start" {
                "default"
            } else {
                header[i]
            }
        })
        .collect();
    let width = |k: usize| {
        rows.iter()
            .map(|r| r[cols[k]].chars().count())
            .chain([titles[k].len()])
            .max()
            .unwrap_or(0)
    };
    let widths: Vec<usize> = (0..cols.len()).map(width).collect();
    let line = |cells: Vec<&str>| {
        let mut text = String::new();
        for (k, cell) in cells.iter().enumerate() {
            if k + 1 == cells.len() {
                text += cell;
            } else {
                text += &format!("{cell:<w$}  ", w = widths[k]);
            }
        }
        say!("{}", text.trim_end());
    };
    line(titles.clone());
    for r in rows {
        line(cols.iter().map(|&i| r[i].as_str()).collect());
    }
    Ok(())
}

fn classify_cmd(c: &Common, lyapunov: bool, d0: f64) -> Result<(), Failure> {
    let p = c.load()?;
    let (json, cls) = study::classify_report(&p, &c.run(), lyapunov, d0)?;
    say!(
        "{}: {}",
        operating_point(&p, &[]).replace('\n', "; "),
        cls.describe()
    );
    let text = serde_json::to_string_pretty(&json)?;
    say!("{text}");
    let path = c.out.join("classify.json");
    std::fs::write(&path, text + "\n")?;
    written(&[path]);
    Ok(())
}

/// An exclusive lock on a sweep's output directory (`.sweep.lock`, flock), held while the sweep
/// runs and released by the kernel when the process ends however it ends (Unix only: elsewhere
/// the file is opened but not locked).
struct DirLock {
    _file: std::fs::File,
}

impl DirLock {
    fn acquire(out: &std::path::Path) -> Result<Self, Failure> {
        let path = out.join(".sweep.lock");
        let file = std::fs::OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(&path)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        #[cfg(unix)]
        {
            use std::os::unix::io::AsRawFd;
            // SAFETY: flock on a descriptor this function owns; no memory is passed.
            let r = unsafe { libc::flock(file.as_raw_fd(), libc::LOCK_EX | libc::LOCK_NB) };
            if r != 0 {
                let e = std::io::Error::last_os_error();
                return Err(if e.raw_os_error() == Some(libc::EWOULDBLOCK) {
                    format!(
                        "{} is in use by another sweep (locked: {}); wait for it to end or use \
                         another --out",
                        out.display(),
                        path.display()
                    )
                } else {
                    format!("{}: cannot lock: {e}", path.display())
                }
                .into());
            }
        }
        Ok(Self { _file: file })
    }
}

/// SIGINT and SIGTERM raise `stop` (the sweep finishes the points in flight, keeps them and
/// exits non-zero) and record which signal came in `which`; a second signal ends the process at
/// once.
struct Interrupt {
    stop: Arc<AtomicBool>,
    which: Arc<AtomicUsize>,
}

impl Interrupt {
    fn install() -> Result<Self, Failure> {
        use signal_hook::consts::{SIGINT, SIGTERM};
        let stop = Arc::new(AtomicBool::new(false));
        let which = Arc::new(AtomicUsize::new(0));
        for sig in [SIGINT, SIGTERM] {
            // Registered first, so it sees the flag of an earlier signal only.
            signal_hook::flag::register_conditional_shutdown(sig, 128 + sig, Arc::clone(&stop))
                .map_err(|e| format!("cannot handle signal {sig}: {e}"))?;
            signal_hook::flag::register_usize(sig, Arc::clone(&which), sig as usize)
                .map_err(|e| format!("cannot handle signal {sig}: {e}"))?;
            signal_hook::flag::register(sig, Arc::clone(&stop))
                .map_err(|e| format!("cannot handle signal {sig}: {e}"))?;
        }
        Ok(Self { stop, which })
    }

    /// The error of a stopped sweep, with the exit status of the signal (or 1).
    fn stopped(&self, done: usize, total: usize, out: &std::path::Path) -> Failure {
        let (why, code) = match self.which.load(Ordering::SeqCst) {
            0 => ("stopped (--stop-after)".to_string(), 1),
            s => (
                format!(
                    "interrupted by {}",
                    if s == signal_hook::consts::SIGINT as usize {
                        "SIGINT"
                    } else {
                        "SIGTERM"
                    }
                ),
                128 + s as u8,
            ),
        };
        Failure {
            code,
            error: format!(
                "{why}: {done} of {total} points finished and kept in {}; run the same command \
                 with --resume to finish the sweep",
                out.join(".sweep").display()
            )
            .into(),
        }
    }
}

/// What ends a command: the error (the library's typed errors as they are, or the command
/// line's own message) and the exit status it ends the process with.
struct Failure {
    code: u8,
    error: Box<dyn std::error::Error>,
}

/// Any error (or message) ends the process with status 1.
impl<E: Into<Box<dyn std::error::Error>>> From<E> for Failure {
    fn from(error: E) -> Self {
        Self {
            code: 1,
            error: error.into(),
        }
    }
}

/// Runs the points of a sweep kept in `out/.sweep` (see `analysis::checkpoint`): refuses a
/// directory holding another run's points unless `--resume` (continue them) or `--restart`
/// (discard them), then removes the final files of an earlier run, and returns every point's
/// record by index.
fn run_sweep<W>(
    out: &std::path::Path,
    finals: &[&str],
    manifest: &str,
    n: usize,
    run: &SweepRun,
    work: W,
) -> Result<(Vec<serde_json::Value>, Checkpoint), Failure>
where
    W: Fn(usize) -> String + Sync,
{
    let interrupt = Interrupt::install()?;
    let existing = Existing::from_flags(run.resume, run.restart)?;
    // Opened before anything in `out` changes: a refused run leaves it as it was.
    let (ck, done) = Checkpoint::open(out, manifest, existing)?;
    for f in finals {
        let path = out.join(f);
        if path.exists() {
            std::fs::remove_file(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        }
    }
    if run.resume {
        eprintln!("resuming: {} of {n} points already finished", done.len());
    }
    let progress = Progress::new(n, done.len());
    let kept = AtomicUsize::new(0);
    let (records, end) = run_pending(
        n,
        done,
        run.threads.min(n),
        &interrupt.stop,
        work,
        |i, text| {
            ck.record(i, text)
                .map_err(|e| format!("{}: cannot keep point {i}: {e}", out.display()))?;
            progress.inc();
            let k = kept.fetch_add(1, Ordering::SeqCst) + 1;
            if run.stop_after.is_some_and(|s| k >= s) {
                interrupt.stop.store(true, Ordering::SeqCst);
            }
            if run.pause_after == Some(k) {
                eprintln!("paused after {k} points until a signal");
                while !interrupt.stop.load(Ordering::SeqCst) {
                    std::thread::sleep(std::time::Duration::from_millis(10));
                }
            }
            Ok::<(), String>(())
        },
    )?;
    progress.finish();
    if end == RunEnd::Stopped {
        return Err(interrupt.stopped(records.len(), n, out));
    }
    let records = records
        .into_iter()
        .map(|(i, text)| {
            serde_json::from_str(&text).map_err(|e| {
                format!(
                    "{}: the kept record of point {i} is unreadable ({e}); run with --restart",
                    out.display()
                )
            })
        })
        .collect::<Result<Vec<serde_json::Value>, String>>()?;
    Ok((records, ck))
}

/// Writes a figure through temporary names renamed into place.
fn figure(
    out: &std::path::Path,
    stem: &str,
    draw: impl FnOnce(&std::path::Path) -> Result<Vec<PathBuf>, PlotError>,
) -> Result<Vec<PathBuf>, Failure> {
    let tmp = out.join(format!(".{stem}.partial-{}", std::process::id()));
    let mut paths = Vec::new();
    for p in draw(&tmp)? {
        let ext = p.extension().map(|e| e.to_owned()).unwrap_or_default();
        let target = out.join(stem).with_extension(ext);
        std::fs::rename(&p, &target).map_err(|e| format!("{}: {e}", target.display()))?;
        paths.push(target);
    }
    Ok(paths)
}

fn write_final(path: &std::path::Path, text: &str) -> Result<(), Failure> {
    write_atomic(path, text.as_bytes()).map_err(|e| format!("{}: {e}", path.display()).into())
}

/// The motion of a record's code (n, 0 quasi-periodic, −1 chaotic, −2 undetermined), none for a
/// failed point.
fn motion_of(record: &serde_json::Value) -> Option<Motion> {
    study::record_motion(record)
}

/// The most frequent motion of each group of `per` records (the first of equally frequent
/// ones): the band of an ensemble's bifurcation diagram and regime map.
fn most_frequent(records: &[serde_json::Value], per: usize) -> Vec<Option<Motion>> {
    records
        .chunks(per.max(1))
        .map(|g| {
            let motions: Vec<Option<Motion>> = g.iter().map(motion_of).collect();
            let mut best = (0, None);
            for m in &motions {
                let n = motions.iter().filter(|x| *x == m).count();
                if n > best.0 {
                    best = (n, *m);
                }
            }
            best.1
        })
        .collect()
}

/// The seeds of `--seeds`, checked against the grid (`points` grid points; `names` the swept
/// variables, of which `surface.seed` must not be one).
fn seeds_of(run: &SweepRun, points: usize, names: &[&String]) -> Result<Option<Vec<u64>>, Failure> {
    let Some(text) = &run.seeds else {
        return Ok(None);
    };
    if names.iter().any(|n| *n == ensemble::SEED_VARIABLE) {
        return Err(format!(
            "--seeds sets {}, which is also swept; sweep it or give --seeds, not both",
            ensemble::SEED_VARIABLE
        )
        .into());
    }
    let seeds = ensemble::parse_seeds(text, limits::POINTS as usize)?;
    let total = points.saturating_mul(seeds.len());
    if total as u64 > limits::POINTS {
        return Err(format!(
            "{points} grid points × {} seeds = {total} runs: at most {}",
            seeds.len(),
            limits::POINTS
        )
        .into());
    }
    Ok(Some(seeds))
}

/// The error of a sweep whose every point failed (the files with the reasons are written).
/// An error when no point of a sweep gave a result, naming the first point's reason.
fn all_failed(records: &[serde_json::Value]) -> Result<(), Failure> {
    if records.iter().all(|r| motion_of(r).is_none()) {
        let first_error = records
            .iter()
            .find_map(|r| r["error"].as_str())
            .unwrap_or_default();
        return Err(Failure::from(format!(
            "every one of the {} points failed (reasons in the CSV), e.g.: {first_error}",
            records.len()
        )));
    }
    Ok(())
}

fn sweep_cmd(
    c: &Common,
    run: &SweepRun,
    param: &str,
    (from, to, steps): (&str, &str, usize),
    lyapunov: bool,
) -> Result<(), Failure> {
    let p = c.load()?;
    let ax = axis(param, from, to, steps)?;
    let seeds = seeds_of(run, ax.values.len(), &ax.names.iter().collect::<Vec<_>>())?;
    let _lock = DirLock::acquire(&c.out)?;
    let opts = c.run().sweep_options(run.threads, lyapunov);
    let (label, unit, factor) = axis_label(&ax);
    let u = csv_unit(&unit);
    let mut finals = vec![
        "bifurcation.csv",
        "classification.csv",
        "bifurcation.png",
        "bifurcation.svg",
    ];
    if seeds.is_some() {
        finals.extend([
            "regime_probability.csv",
            "regime_probability.png",
            "regime_probability.svg",
        ]);
    }
    let per = seeds.as_ref().map_or(1, Vec::len);
    let n = ax.values.len() * per;
    let (records, ck) = run_sweep(
        &c.out,
        &finals,
        &study::manifest("sweep", &p, &[&ax], &c.run(), lyapunov, seeds.as_deref()),
        n,
        run,
        |i| match &seeds {
            Some(s) => ensemble_sweep_record(&p, &ax, s, i, &opts, &unit, factor),
            None => sweep_record(&p, &ax, i, &opts, &unit, factor),
        },
    )?;
    let text = |key: &str| -> String {
        records
            .iter()
            .map(|r| r[key].as_str().unwrap_or_default())
            .collect()
    };
    let (bif, cls) = (
        c.out.join("bifurcation.csv"),
        c.out.join("classification.csv"),
    );
    let seeded = |header: String| match seeds {
        Some(_) => export::insert_field(&header, 1, "seed"),
        None => header,
    };
    write_final(
        &bif,
        &(seeded(export::bifurcation_header(&u)) + &text("bifurcation")),
    )?;
    write_final(
        &cls,
        &(seeded(export::classification_header(&u)) + &text("classification")),
    )?;
    let mut files = vec![bif, cls];
    if seeds.is_some() {
        let path = c.out.join("regime_probability.csv");
        let table =
            study::regime_probability(&records, per, "classification", &format!("value_{u}"), 1);
        write_final(&path, &table)?;
        files.push(path);
    }
    for r in &records {
        say!("{}", r["line"].as_str().unwrap_or_default());
    }
    written(&files);
    if let Err(e) = all_failed(&records) {
        let _ = ck.remove();
        return Err(e);
    }
    let samples: Vec<Vec<f64>> = records
        .chunks(per)
        .map(|g| {
            g.iter()
                .flat_map(|r| {
                    r["dte_um"]
                        .as_array()
                        .map(|a| a.iter().filter_map(|x| x.as_f64()).collect::<Vec<f64>>())
                        .unwrap_or_default()
                })
                .collect()
        })
        .collect();
    let realizations = match &seeds {
        Some(s) => format!(
            " ({} W–M realizations per value, band: the most frequent motion)",
            s.len()
        ),
        None => String::new(),
    };
    let fig = Bifurcation {
        title: format!(
            "Bifurcation diagram over {}{realizations}: {}",
            ax.names.join(" = "),
            operating_point(&p, &ax.names)
        ),
        x_label: label.clone(),
        y_label: "δ at t = k·T_m (µm)".into(),
        values: ax.values.iter().map(|v| v * factor).collect(),
        samples,
        motion: most_frequent(&records, per),
    };
    written(&figure(&c.out, "bifurcation", |stem| {
        plot::bifurcation(stem, &fig)
    })?);
    if let Some(s) = &seeds {
        let fig = ProbabilityPlot {
            title: format!(
                "Motion over {} in {} W–M realizations: {}",
                ax.names.join(" = "),
                s.len(),
                operating_point(
                    &p,
                    &[ax.names.clone(), vec!["surface.seed".into()]].concat()
                )
            ),
            x_label: label,
            values: ax.values.iter().map(|v| v * factor).collect(),
            fractions: study::class_fractions(&records, per),
        };
        written(&figure(&c.out, "regime_probability", |stem| {
            plot::probability_stack(stem, &fig)
        })?);
    }
    ck.remove()
        .map_err(|e| format!("{}: {e}", c.out.join(".sweep").display()))?;
    Ok(())
}

fn sweep2d_cmd(
    c: &Common,
    run: &SweepRun,
    x: (&str, &str, &str, usize),
    y: (&str, &str, &str, usize),
) -> Result<(), Failure> {
    let p = c.load()?;
    let (ax, ay) = (axis(x.0, x.1, x.2, x.3)?, axis(y.0, y.1, y.2, y.3)?);
    if let Some(both) = ax.names.iter().find(|n| ay.names.contains(n)) {
        return Err(Failure::from(format!(
            "{both} is on both axes; a regime map needs two different variables"
        )));
    }
    let (nx, cells) = (ax.values.len(), ax.values.len() * ay.values.len());
    let what = format!("{nx} × {} = {cells} cells", ay.values.len());
    limits::points(what, cells as u64, "map")?;
    let seeds = seeds_of(
        run,
        cells,
        &ax.names.iter().chain(&ay.names).collect::<Vec<_>>(),
    )?;
    let per = seeds.as_ref().map_or(1, Vec::len);
    let n = cells * per;
    let _lock = DirLock::acquire(&c.out)?;
    let opts = c.run().sweep_options(run.threads, false);
    let ((lx, ux, fx), (ly, uy, fy)) = (axis_label(&ax), axis_label(&ay));
    let (ux, uy) = (csv_unit(&ux), csv_unit(&uy));
    let units = [(ux.as_str(), fx), (uy.as_str(), fy)];
    let mut finals = vec!["regime.csv", "regime.png", "regime.svg"];
    if seeds.is_some() {
        finals.extend([
            "regime_probability.csv",
            "regime_probability.png",
            "regime_probability.svg",
        ]);
    }
    let (records, ck) = run_sweep(
        &c.out,
        &finals,
        &study::manifest(
            "sweep2d",
            &p,
            &[&ax, &ay],
            &c.run(),
            false,
            seeds.as_deref(),
        ),
        n,
        run,
        |k| match &seeds {
            Some(s) => ensemble_regime_record(&p, (&ax, &ay), s, k, &opts, units),
            None => regime_record(&p, &ax, &ay, k, &opts, units),
        },
    )?;
    let path = c.out.join("regime.csv");
    let rows: String = records
        .iter()
        .map(|r| r["regime"].as_str().unwrap_or_default())
        .collect();
    let header = match seeds {
        Some(_) => export::insert_field(&export::regime_header(units), 2, "seed"),
        None => export::regime_header(units),
    };
    write_final(&path, &(header + &rows))?;
    let mut files = vec![path];
    if seeds.is_some() {
        let path = c.out.join("regime_probability.csv");
        let table =
            study::regime_probability(&records, per, "regime", &format!("x_{ux},y_{uy}"), 2);
        write_final(&path, &table)?;
        files.push(path);
    }
    written(&files);
    if let Err(e) = all_failed(&records) {
        let _ = ck.remove();
        return Err(e);
    }
    let swept = [ax.names.clone(), ay.names.clone()].concat();
    let realizations = match &seeds {
        Some(s) => format!(
            " ({} W–M realizations per cell: the most frequent motion)",
            s.len()
        ),
        None => String::new(),
    };
    let fig = RegimePlot {
        title: format!("Regime map{realizations}: {}", operating_point(&p, &swept)),
        x_label: lx.clone(),
        y_label: ly.clone(),
        x: ax.values.iter().map(|v| v * fx).collect(),
        y: ay.values.iter().map(|v| v * fy).collect(),
        motion: most_frequent(&records, per),
    };
    written(&figure(&c.out, "regime", |stem| {
        plot::regime_map(stem, &fig)
    })?);
    if let Some(s) = &seeds {
        let fig = ProbabilityMaps {
            title: format!(
                "Probability over {} W–M realizations: {}",
                s.len(),
                operating_point(&p, &swept)
            ),
            x_label: lx,
            y_label: ly,
            x: ax.values.iter().map(|v| v * fx).collect(),
            y: ay.values.iter().map(|v| v * fy).collect(),
            fractions: study::class_fractions(&records, per),
        };
        written(&figure(&c.out, "regime_probability", |stem| {
            plot::probability_maps(stem, &fig)
        })?);
    }
    ck.remove()
        .map_err(|e| format!("{}: {e}", c.out.join(".sweep").display()))?;
    Ok(())
}

fn run(cli: Cli) -> Result<(), Failure> {
    match &cli.command {
        Command::Simulate {
            common,
            output_file: Some(path),
            stop_time: Some(stop),
            output_interval: Some(interval),
            output,
            ..
        } => Ok(record(common, path, (*stop, *interval), output)?),
        Command::Simulate {
            common,
            samples_per_period,
            shown,
            harmonics,
            ..
        } => {
            limits::samples(common.periods as u64, *samples_per_period as u64)?;
            Ok(simulate(common, *samples_per_period, *shown, *harmonics)?)
        }
        Command::Variables { causality } => Ok(variables_cmd(causality.as_deref())?),
        Command::Classify {
            common,
            lyapunov,
            d0,
        } => {
            limits::D0.check("--d0", *d0)?;
            Ok(classify_cmd(common, *lyapunov, *d0)?)
        }
        Command::Sweep {
            common,
            run,
            param,
            from,
            to,
            steps,
            lyapunov,
        } => sweep_cmd(common, run, param, (from, to, *steps), *lyapunov),
        Command::Sweep2d {
            common,
            run,
            x,
            x_from,
            x_to,
            x_steps,
            y,
            y_from,
            y_to,
            y_steps,
        } => sweep2d_cmd(
            common,
            run,
            (x, x_from, x_to, *x_steps),
            (y, y_from, y_to, *y_steps),
        ),
    }
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", e.error);
            ExitCode::from(e.code)
        }
    }
}

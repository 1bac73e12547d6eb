//! Motion classification from a Poincaré section: period-n (n ≤ `max_period`) when the section
//! repeats after n returns within a tolerance relative to the attractor size; otherwise
//! quasi-periodic or chaotic by the 0–1 test on the section's first coordinate; undetermined when
//! the section is too short for that (fewer than [`ClassifyOptions::min_points`] points and no
//! period found).
//!
//! "Chaotic" needs evidence, because integration noise on a slowly ringing periodic orbit passes
//! the 0–1 test too (noise is what the test calls chaos): from the section alone, K above the
//! threshold on at least `min_chaos_points` points that do not nearly repeat (every return
//! mismatch above `near_period_factor` × `rel_tol`); from the model ([`confirm`]), the same verdict
//! again at a tighter integration tolerance, and a positive largest Lyapunov exponent when one is
//! computed. A label without that evidence carries a [`Doubt`], printed by
//! [`Classification::describe`]. [`confirm`] always computes λ₁ for a verdict that is still
//! chaotic at the tighter tolerance, so a model's "chaotic" always comes with λ₁ > 0.

use super::poincare::PoincareSet;
use super::zero_one::{zero_one_k, ZeroOneOptions};
use serde::Serialize;

/// Type of steady-state motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Motion {
    /// Periodic with n forcing (mesh) periods, 1 ≤ n ≤ `max_period`.
    Period(u32),
    /// Many distinct section points, regular (K below the threshold): a closed curve, or a period
    /// longer than `max_period`.
    QuasiPeriodic,
    /// Many distinct section points and K above the threshold.
    Chaotic,
    /// Too few section points to judge: no period found on them, and fewer than the 0–1 test
    /// and the period search need ([`ClassifyOptions::min_points`]). Not a motion type.
    Undetermined,
}

impl Motion {
    /// Short label: "period-2", "quasi-periodic", "chaotic", "undetermined".
    pub fn label(&self) -> String {
        match self {
            Motion::Period(n) => format!("period-{n}"),
            Motion::QuasiPeriodic => "quasi-periodic".into(),
            Motion::Chaotic => "chaotic".into(),
            Motion::Undetermined => "undetermined".into(),
        }
    }

    /// Integer code for maps and CSV: n for period-n, 0 quasi-periodic, −1 chaotic, −2
    /// undetermined.
    pub fn code(&self) -> i32 {
        match self {
            Motion::Period(n) => *n as i32,
            Motion::QuasiPeriodic => 0,
            Motion::Chaotic => -1,
            Motion::Undetermined => -2,
        }
    }

    /// The motion of a [`Motion::code`] (None for a code no motion has).
    pub fn from_code(code: i64) -> Option<Motion> {
        match code {
            -2 => Some(Motion::Undetermined),
            -1 => Some(Motion::Chaotic),
            0 => Some(Motion::QuasiPeriodic),
            n if n > 0 && n <= u32::MAX as i64 => Some(Motion::Period(n as u32)),
            _ => None,
        }
    }
}

impl std::fmt::Display for Motion {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.label())
    }
}

/// Classifier settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClassifyOptions {
    /// Two section points are the same when they differ by less than this fraction of the
    /// attractor's extent in every coordinate (-).
    pub rel_tol: f64,
    /// Longest period reported as period-n (-).
    pub max_period: u32,
    /// K of the 0–1 test above which many-point motion is chaotic (-).
    pub k_threshold: f64,
    /// Options of the 0–1 test.
    pub zero_one: ZeroOneOptions,
    /// Fewest section points on which a chaotic verdict of the 0–1 test is trusted (-).
    pub min_chaos_points: usize,
    /// A non-repeating section whose smallest return mismatch (n ≤ `max_period`) is below this
    /// factor × `rel_tol` nearly repeats: a period-n orbit seen through ringing or integration
    /// noise, never labelled chaotic (-).
    pub near_period_factor: f64,
}

impl Default for ClassifyOptions {
    fn default() -> Self {
        Self {
            rel_tol: 1e-3,
            max_period: 8,
            k_threshold: 0.5,
            zero_one: ZeroOneOptions::default(),
            min_chaos_points: 200,
            near_period_factor: 30.0,
        }
    }
}

/// Fewest samples the 0–1 test reads (shorter series give K = 0, see
/// [`crate::analysis::zero_one::zero_one_k`]).
pub const ZERO_ONE_MIN_POINTS: usize = 20;

impl ClassifyOptions {
    /// Fewest section points on which a section that does not repeat is classified
    /// (quasi-periodic or chaotic): enough for the 0–1 test ([`ZERO_ONE_MIN_POINTS`]) and for
    /// every period up to `max_period` to return twice (2·`max_period`). A shorter section that
    /// repeats with a period n (2n points or more) is still period-n; otherwise it is
    /// [`Motion::Undetermined`].
    pub fn min_points(&self) -> usize {
        ZERO_ONE_MIN_POINTS.max(2 * self.max_period as usize)
    }
}

/// Why a label is uncertain.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Doubt {
    /// The 0–1 test read chaos on fewer than `min_chaos_points` section points (-).
    ShortRecord(usize),
    /// The section nearly repeats after this many returns (mismatch below `near_period_factor`
    /// × `rel_tol`): ringing or integration noise on a period-n orbit, labelled quasi-periodic.
    NearPeriod(u32),
    /// Chaotic at the run's tolerance, not at the tighter one of the re-run: the label is the
    /// re-run's (the loose verdict was integration noise).
    ToleranceSensitive,
    /// The section reads chaotic but the largest Lyapunov exponent λ₁ (1/s) is not positive:
    /// labelled quasi-periodic.
    LyapunovNotPositive(f64),
}

impl std::fmt::Display for Doubt {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Doubt::ShortRecord(n) => write!(f, "0-1 test on only {n} section points"),
            Doubt::NearPeriod(n) => write!(f, "nearly period-{n} (ringing or integration noise)"),
            Doubt::ToleranceSensitive => {
                f.write_str("chaotic only at the loose tolerance, label from the tighter re-run")
            }
            Doubt::LyapunovNotPositive(l) => {
                write!(f, "0-1 test chaotic but lambda_1 = {l:.3e} 1/s")
            }
        }
    }
}

/// Result of a classification.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Classification {
    /// The motion type.
    pub motion: Motion,
    /// Distinct section points: n for period-n (the minimal period), else the clusters found by
    /// leader clustering at the tolerance, counted up to 1000 (-).
    pub clusters: usize,
    /// The 0–1 test statistic K of the section's first coordinate (-); computed only when no
    /// period ≤ `max_period` was found.
    pub k: Option<f64>,
    /// Largest distance between a point and the point n returns later, for the period n found
    /// (or for n = 1), relative to the attractor extent (-).
    pub mismatch: f64,
    /// Why the label is uncertain (None: the evidence holds).
    pub doubt: Option<Doubt>,
    /// Chaos confirmed by the model: the same verdict at a tighter tolerance, and λ₁ > 0
    /// ([`confirm`]); false from the section alone.
    pub confirmed: bool,
}

/// Relative max-norm distance between two points.
fn distance(a: &[f64; 2], b: &[f64; 2], scale: &[f64; 2]) -> f64 {
    (0..2)
        .map(|i| {
            let d = (a[i] - b[i]).abs();
            if scale[i] > 0.0 {
                d / scale[i]
            } else {
                d
            }
        })
        .fold(0.0, f64::max)
}

/// Largest relative distance between p_i and p_{i+n}.
fn return_mismatch(set: &PoincareSet, n: usize) -> f64 {
    let p = &set.points;
    (0..p.len().saturating_sub(n))
        .map(|i| distance(&p[i], &p[i + n], &set.scale))
        .fold(0.0, f64::max)
}

/// Number of distinct points with leader clustering at `tol`, stopping at `cap`.
pub fn count_clusters(set: &PoincareSet, tol: f64, cap: usize) -> usize {
    let mut leaders: Vec<[f64; 2]> = Vec::new();
    for p in &set.points {
        if !leaders.iter().any(|l| distance(l, p, &set.scale) <= tol) {
            leaders.push(*p);
            if leaders.len() >= cap {
                break;
            }
        }
    }
    leaders.len()
}

/// Classifies the motion behind a Poincaré section: period-n for the shortest n ≤ `max_period`
/// seen to repeat (on at least 2n points); otherwise [`Motion::Undetermined`] on fewer than
/// [`ClassifyOptions::min_points`] points, else the 0–1 verdict.
pub fn classify(set: &PoincareSet, opts: &ClassifyOptions) -> Classification {
    let len = set.points.len();
    for n in (1..=opts.max_period as usize).take_while(|&n| 2 * n <= len) {
        let mismatch = return_mismatch(set, n);
        if mismatch <= opts.rel_tol {
            // A cycle whose points are not distinct is a shorter period seen through noise
            // near the tolerance: report the distinct points (when they divide the cycle).
            let cycle = PoincareSet {
                points: set.points[..n].to_vec(),
                scale: set.scale,
            };
            let distinct = count_clusters(&cycle, opts.rel_tol, n);
            let n = if n % distinct == 0 { distinct } else { n };
            return Classification {
                motion: Motion::Period(n as u32),
                clusters: n,
                k: None,
                mismatch,
                doubt: None,
                confirmed: false,
            };
        }
    }
    if len < opts.min_points() {
        return Classification {
            motion: Motion::Undetermined,
            clusters: count_clusters(set, opts.rel_tol, 1000),
            k: None,
            mismatch: return_mismatch(set, 1),
            doubt: None,
            confirmed: false,
        };
    }
    // Only for motion that does not repeat: on a periodic section the 0–1 test would read the
    // integrator's noise below the tolerance as chaos.
    let series: Vec<f64> = set.points.iter().map(|p| p[0]).collect();
    let k = zero_one_k(&series, &opts.zero_one);
    let clusters = count_clusters(set, opts.rel_tol, 1000);
    // The period whose returns come closest, and how close (relative to the tolerance).
    let nearest = (1..=opts.max_period as usize)
        .filter(|&n| n < set.points.len())
        .map(|n| (n, return_mismatch(set, n)))
        .min_by(|a, b| a.1.total_cmp(&b.1));
    let near_period = nearest
        .filter(|&(_, m)| m <= opts.near_period_factor * opts.rel_tol)
        .map(|(n, _)| n as u32);
    let (motion, doubt) = if k <= opts.k_threshold {
        (Motion::QuasiPeriodic, near_period.map(Doubt::NearPeriod))
    } else if let Some(n) = near_period {
        (Motion::QuasiPeriodic, Some(Doubt::NearPeriod(n)))
    } else if set.points.len() < opts.min_chaos_points {
        (Motion::Chaotic, Some(Doubt::ShortRecord(set.points.len())))
    } else {
        (Motion::Chaotic, None)
    };
    Classification {
        motion,
        clusters,
        k: Some(k),
        mismatch: return_mismatch(set, 1),
        doubt,
        confirmed: false,
    }
}

/// Model evidence for a chaotic verdict. `loose` is the classification of the run at its own
/// tolerance; when it reads chaotic or is in doubt, `tighter` classifies a re-run at a tighter
/// tolerance, and `lyapunov` computes λ₁ (1/s) for a verdict still chaotic.
///
/// - loose not chaotic and without doubt: returned as it is (no re-run);
/// - the re-run not chaotic: its label, with [`Doubt::ToleranceSensitive`] when the loose run
///   read chaotic (else the re-run's own doubt);
/// - the re-run chaotic (with or without a doubt of its own): λ₁ is computed; chaotic and
///   `confirmed` when λ₁ > 0 (a doubt of the section, such as a short record, is kept),
///   quasi-periodic with [`Doubt::LyapunovNotPositive`] when λ₁ ≤ 0 (or not a number).
///
/// So a chaotic label that `confirm` returns always has λ₁ > 0, returned beside it.
pub fn confirm<E>(
    loose: Classification,
    tighter: impl FnOnce() -> Result<Classification, E>,
    lyapunov: impl FnOnce() -> Result<f64, E>,
) -> Result<(Classification, Option<f64>), E> {
    if loose.motion != Motion::Chaotic && loose.doubt.is_none() {
        return Ok((loose, None));
    }
    let mut tight = tighter()?;
    if tight.motion != Motion::Chaotic {
        if loose.motion == Motion::Chaotic {
            tight.doubt = Some(Doubt::ToleranceSensitive);
        }
        return Ok((tight, None));
    }
    let lambda = lyapunov()?;
    if lambda > 0.0 {
        tight.confirmed = true;
    } else {
        tight.motion = Motion::QuasiPeriodic;
        tight.doubt = Some(Doubt::LyapunovNotPositive(lambda));
        tight.confirmed = false;
    }
    Ok((tight, Some(lambda)))
}

impl Classification {
    /// One-line summary, e.g. "period-2 (2 section points)", "chaotic (K = 0.97, 300 section
    /// points; confirmed at a tighter tolerance)" or "quasi-periodic (K = 0.93, 300 section
    /// points; uncertain: nearly period-1 (ringing or integration noise))".
    pub fn describe(&self) -> String {
        let points = match self.clusters {
            1 => "1 section point".to_string(),
            n => format!("{n} section points"),
        };
        let base = match self.k {
            Some(k) => format!("{} (K = {k:.3}, {points}", self.motion),
            None => format!("{} ({points}", self.motion),
        };
        match (self.doubt, self.confirmed) {
            (Some(d), _) => format!("{base}; uncertain: {d})"),
            (None, true) => {
                format!("{base}; confirmed at a tighter tolerance and by lambda_1 > 0)")
            }
            (None, false) => format!("{base})"),
        }
    }
}

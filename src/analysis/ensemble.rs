//! Regimes as probabilities over realizations of the flank roughness: a sweep or regime map run
//! at every grid point for each Weierstrass–Mandelbrot phase seed (`surface.seed`), and the
//! fraction of realizations in each class of motion at each grid point, with a 95 % Wilson score
//! interval (`regime_probability.csv`).
//!
//! The classes: period-1, period-n (n > 1), quasi-periodic (including "quasi-periodic
//! (uncertain)"), chaotic (λ₁ > 0, see [`super::classify::confirm`]), undetermined (too few
//! section points) and failed (the run did not finish, or the value was invalid).

use super::classify::Motion;

/// The variable a realization's seed is set to.
pub const SEED_VARIABLE: &str = "surface.seed";

/// The largest seed (`surface.seed` is an FMI Integer, at most 2³¹ − 1).
pub const MAX_SEED: u64 = 2_147_483_647;

/// Why a `--seeds` text is refused ([`parse_seeds`]); the message quotes the text and says
/// what is accepted.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("--seeds {text}: {problem}; give A..B (both included) or a list 0,3,7")]
pub struct SeedsError {
    /// The text given.
    pub text: String,
    /// What is wrong with it.
    pub problem: SeedsProblem,
}

/// What is wrong with a `--seeds` text.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SeedsProblem {
    /// A part that is not a non-negative integer.
    #[error("{0:?} is not a non-negative integer")]
    NotAnInteger(String),
    /// A seed above [`MAX_SEED`].
    #[error("{0} is above {MAX_SEED}")]
    TooLarge(u64),
    /// A range `A..B` with B below A.
    #[error("{to} is below {from}")]
    Reversed {
        /// A.
        from: u64,
        /// B.
        to: u64,
    },
    /// A seed listed twice.
    #[error("seed {0} is given twice")]
    Twice(u64),
    /// More seeds than allowed.
    #[error("{count} seeds: at most {max}")]
    TooMany {
        /// How many were given.
        count: u64,
        /// The most allowed.
        max: usize,
    },
}

/// The seeds of `--seeds`: `A..B` (every seed from A to B, both included) or a comma-separated
/// list (`0,3,7`); each at most [`MAX_SEED`], none twice, at most `max_count` of them.
pub fn parse_seeds(text: &str, max_count: usize) -> Result<Vec<u64>, SeedsError> {
    let bad = |problem: SeedsProblem| SeedsError {
        text: text.to_string(),
        problem,
    };
    let one = |s: &str| -> Result<u64, SeedsError> {
        let v: u64 = s
            .trim()
            .parse()
            .map_err(|_| bad(SeedsProblem::NotAnInteger(s.trim().to_string())))?;
        if v > MAX_SEED {
            return Err(bad(SeedsProblem::TooLarge(v)));
        }
        Ok(v)
    };
    let too_many = |count: u64| {
        bad(SeedsProblem::TooMany {
            count,
            max: max_count,
        })
    };
    let seeds: Vec<u64> = if let Some((a, b)) = text.split_once("..") {
        let (a, b) = (one(a)?, one(b)?);
        if b < a {
            return Err(bad(SeedsProblem::Reversed { from: a, to: b }));
        }
        if b - a >= max_count as u64 {
            return Err(too_many(b - a + 1));
        }
        (a..=b).collect()
    } else {
        let v = text
            .split(',')
            .map(one)
            .collect::<Result<Vec<u64>, SeedsError>>()?;
        let mut sorted = v.clone();
        sorted.sort_unstable();
        if let Some(w) = sorted.windows(2).find(|w| w[0] == w[1]) {
            return Err(bad(SeedsProblem::Twice(w[0])));
        }
        v
    };
    if seeds.len() > max_count {
        return Err(too_many(seeds.len() as u64));
    }
    Ok(seeds)
}

/// The classes of motion of `regime_probability.csv`, in its column order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Class {
    /// Period-1.
    Period1,
    /// Period-n, n > 1.
    PeriodN,
    /// Quasi-periodic, also when uncertain (e.g. the 0–1 test read chaos but λ₁ ≤ 0).
    QuasiPeriodic,
    /// Chaotic: the 0–1 test at two tolerances and λ₁ > 0.
    Chaotic,
    /// Too few section points to judge.
    Undetermined,
    /// The run failed or the value was invalid.
    Failed,
}

impl Class {
    /// Every class, in column order.
    pub const ALL: [Class; 6] = [
        Class::Period1,
        Class::PeriodN,
        Class::QuasiPeriodic,
        Class::Chaotic,
        Class::Undetermined,
        Class::Failed,
    ];

    /// The class of a motion (None: failed).
    pub fn of(m: Option<Motion>) -> Class {
        match m {
            Some(Motion::Period(1)) => Class::Period1,
            Some(Motion::Period(_)) => Class::PeriodN,
            Some(Motion::QuasiPeriodic) => Class::QuasiPeriodic,
            Some(Motion::Chaotic) => Class::Chaotic,
            Some(Motion::Undetermined) => Class::Undetermined,
            None => Class::Failed,
        }
    }

    /// Column-name stem: `period1`, `period_n`, `quasi_periodic`, `chaotic`, `undetermined`,
    /// `failed`.
    pub fn column(&self) -> &'static str {
        match self {
            Class::Period1 => "period1",
            Class::PeriodN => "period_n",
            Class::QuasiPeriodic => "quasi_periodic",
            Class::Chaotic => "chaotic",
            Class::Undetermined => "undetermined",
            Class::Failed => "failed",
        }
    }

    /// Legend label: "period-1", "period-n (n > 1)", ...
    pub fn label(&self) -> &'static str {
        match self {
            Class::Period1 => "period-1",
            Class::PeriodN => "period-n (n > 1)",
            Class::QuasiPeriodic => "quasi-periodic",
            Class::Chaotic => "chaotic",
            Class::Undetermined => "undetermined",
            Class::Failed => "failed",
        }
    }
}

/// z of a two-sided 95 % normal interval (the 97.5 % quantile of the standard normal).
pub const Z95: f64 = 1.959_963_984_540_054;

/// The Wilson score interval (lo, hi) of a proportion of `k` in `n` at normal quantile `z`
/// (E. B. Wilson, J. Am. Stat. Assoc. 22 (1927) 209–212): inside [0, 1], not degenerate at k = 0
/// or k = n. (0, 1) for n = 0.
pub fn wilson(k: usize, n: usize, z: f64) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let (k, n) = (k as f64, n as f64);
    let p = k / n;
    let z2 = z * z;
    let centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
    let half = z / (1.0 + z2 / n) * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt();
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

/// The number of realizations in each class ([`Class::ALL`] order).
pub fn counts(motions: impl IntoIterator<Item = Option<Motion>>) -> [usize; 6] {
    let mut c = [0; 6];
    for m in motions {
        let class = Class::of(m);
        c[Class::ALL.iter().position(|&k| k == class).unwrap_or(5)] += 1;
    }
    c
}

/// The header of `regime_probability.csv` after the grid columns `grid` (e.g. `value_um`):
/// `realizations`, then for each class `n_<class>,p_<class>,p_<class>_lo,p_<class>_hi` (with
/// the newline).
pub fn probability_header(grid: &str) -> String {
    let mut h = format!("{grid},realizations");
    for c in Class::ALL {
        let s = c.column();
        h += &format!(",n_{s},p_{s},p_{s}_lo,p_{s}_hi");
    }
    h + "\n"
}

/// The line of `regime_probability.csv` for one grid point: its grid fields `grid` (as in the
/// per-realization file), the realizations, and each class's count, fraction and 95 % Wilson
/// interval (with the newline).
pub fn probability_row(grid: &str, counts: &[usize; 6]) -> String {
    let n: usize = counts.iter().sum();
    let mut r = format!("{grid},{n}");
    for &k in counts {
        let p = if n > 0 { k as f64 / n as f64 } else { f64::NAN };
        let (lo, hi) = wilson(k, n, Z95);
        r += &format!(",{k},{p:e},{lo:e},{hi:e}");
    }
    r + "\n"
}

/// The fractions of each class of `counts` (NaN when there are none).
pub fn fractions(counts: &[usize; 6]) -> [f64; 6] {
    let n: usize = counts.iter().sum();
    counts.map(|k| if n > 0 { k as f64 / n as f64 } else { f64::NAN })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeds_as_a_range_or_a_list() {
        assert_eq!(parse_seeds("0..3", 100), Ok(vec![0, 1, 2, 3]));
        assert_eq!(parse_seeds("7", 100), Ok(vec![7]));
        assert_eq!(parse_seeds("5, 2,9", 100), Ok(vec![5, 2, 9]));
        for bad in ["3..1", "a..2", "-1", "1,1", "0..200", "2147483648", ""] {
            assert!(parse_seeds(bad, 100).is_err(), "{bad}");
        }
    }

    #[test]
    fn a_refused_seed_text_says_what_is_wrong_with_it() {
        let problem = |text: &str| parse_seeds(text, 100).unwrap_err().problem;
        assert_eq!(problem("3..1"), SeedsProblem::Reversed { from: 3, to: 1 });
        assert_eq!(problem("a..2"), SeedsProblem::NotAnInteger("a".into()));
        assert_eq!(problem("1,2,1"), SeedsProblem::Twice(1));
        assert_eq!(
            problem("0..200"),
            SeedsProblem::TooMany {
                count: 201,
                max: 100
            }
        );
        assert_eq!(problem("2147483648"), SeedsProblem::TooLarge(2_147_483_648));
        let e = parse_seeds("3..1", 100).unwrap_err();
        assert_eq!(e.text, "3..1");
        assert_eq!(
            e.to_string(),
            "--seeds 3..1: 1 is below 3; give A..B (both included) or a list 0,3,7"
        );
    }

    /// Wilson's interval against the closed form evaluated by hand (z = 1.959964): 0 of 20 gives
    /// (0, 2·0.080563), 10 of 20 gives 0.5 ± 0.200702, 20 of 20 mirrors 0 of 20.
    #[test]
    fn wilson_interval_matches_reference_values() {
        let close =
            |a: (f64, f64), b: (f64, f64)| (a.0 - b.0).abs() < 5e-6 && (a.1 - b.1).abs() < 5e-6;
        // k = 0 of 20: (0, 0.16113); 10 of 20: (0.29929, 0.70071); 20 of 20: (0.83887, 1).
        assert!(
            close(wilson(0, 20, Z95), (0.0, 0.161125)),
            "{:?}",
            wilson(0, 20, Z95)
        );
        assert!(
            close(wilson(10, 20, Z95), (0.299298, 0.700702)),
            "{:?}",
            wilson(10, 20, Z95)
        );
        assert!(
            close(wilson(20, 20, Z95), (0.838875, 1.0)),
            "{:?}",
            wilson(20, 20, Z95)
        );
        assert_eq!(wilson(0, 0, Z95), (0.0, 1.0));
    }

    #[test]
    fn the_row_counts_every_realization_once() {
        let c = counts([
            Some(Motion::Period(1)),
            Some(Motion::Period(3)),
            Some(Motion::Chaotic),
            None,
            Some(Motion::Period(1)),
            Some(Motion::Undetermined),
        ]);
        assert_eq!(c, [2, 1, 0, 1, 1, 1]);
        let row = probability_row("1e0", &c);
        let fields: Vec<&str> = row.trim().split(',').collect();
        assert_eq!(
            fields.len(),
            probability_header("value").trim().split(',').count()
        );
        assert_eq!(
            (fields[1], fields[2], fields[3]),
            ("6", "2", "3.333333333333333e-1")
        );
    }
}

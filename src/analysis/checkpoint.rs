//! Sweeps that lose nothing: every finished point is kept on disk as it completes (one file per
//! point, written under a temporary name and renamed into place), a run can stop between points
//! at a flag (a signal handler's) with the points in flight finished, and a later run resumes
//! from the points on disk when its settings (the manifest) are the same.
//!
//! Layout in the output directory: `.sweep/manifest` (the settings of the run, compared byte for
//! byte on resume) and `.sweep/points/NNNNNNNN` (the record of point N, opaque text).

use rayon::prelude::*;
use std::collections::BTreeMap;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;

/// Writes `bytes` to `path` through a temporary file in the same directory that is flushed to
/// disk and then renamed over `path`: readers see the old file or the whole new one, never a part.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let tmp = temporary_name(path);
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// `dir/.name.tmp-PID`: a temporary name beside `path`, unique to this process.
pub fn temporary_name(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{file}.tmp-{}", std::process::id(), file = name))
}

/// What a sweep does with the checkpoint (`.sweep/`) an earlier run left in its output
/// directory: the command line's `--resume` / `--restart`, the Python package's
/// `resume=` / `restart=`. Finished points are never discarded unless asked: by default a
/// directory holding another run's checkpoint is refused.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Existing {
    /// Refuse to start when a checkpoint is there (neither flag): the error names `--resume`
    /// and `--restart` and the checkpoint is left untouched.
    #[default]
    Refuse,
    /// Continue the checkpoint's sweep (`--resume`): its settings (the manifest) must be the
    /// same; its finished points are kept and only the others are run.
    Resume,
    /// Discard the checkpoint and start afresh (`--restart`).
    Restart,
}

impl Existing {
    /// The choice of the two flags `resume` and `restart`; both at once is an error.
    pub fn from_flags(resume: bool, restart: bool) -> Result<Self, CheckpointError> {
        match (resume, restart) {
            (true, true) => Err(CheckpointError::ResumeAndRestart),
            (true, false) => Ok(Self::Resume),
            (false, true) => Ok(Self::Restart),
            (false, false) => Ok(Self::Refuse),
        }
    }
}

/// Why a sweep's checkpoint cannot be opened ([`Existing::from_flags`], [`Checkpoint::open`]).
#[derive(Debug, thiserror::Error)]
pub enum CheckpointError {
    /// Both `--resume` and `--restart`.
    #[error(
        "resume and restart exclude each other: resume continues the kept sweep, restart \
         discards it"
    )]
    ResumeAndRestart,
    /// The output directory holds another run's checkpoint and neither flag was given.
    #[error("{}", refusal(.out, .kept))]
    Occupied {
        /// The output directory.
        out: PathBuf,
        /// What it holds.
        kept: Kept,
    },
    /// `--resume` of a checkpoint written with other settings.
    #[error(
        "{} holds an unfinished sweep with other settings (command, axes, parameters or \
         sampling differ; {} kept); run it again with its own settings and --resume to \
         continue it, or with --restart to discard it",
        .out.display(),
        points(.kept.points)
    )]
    OtherSettings {
        /// The output directory.
        out: PathBuf,
        /// What it holds.
        kept: Kept,
    },
    /// The checkpoint cannot be read, removed or written.
    #[error("{}: {error}", .path.display())]
    Io {
        /// The file or folder.
        path: PathBuf,
        /// The system's error.
        #[source]
        error: io::Error,
    },
}

/// What an output directory holds of an earlier sweep.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Kept {
    /// The earlier run had the same settings (manifest) as this one: `--resume` can continue
    /// it.
    pub same_settings: bool,
    /// Points it finished.
    pub points: usize,
}

/// The checkpoint an earlier run left in `out/.sweep`, if any, compared with `manifest`.
pub fn kept(out: &Path, manifest: &str) -> Option<Kept> {
    let dir = out.join(".sweep");
    if !dir.exists() {
        return None;
    }
    let old = std::fs::read_to_string(dir.join("manifest")).ok();
    let points = std::fs::read_dir(dir.join("points")).map_or(0, |entries| {
        entries
            .filter_map(Result::ok)
            .filter(|e| e.file_name().to_string_lossy().parse::<usize>().is_ok())
            .count()
    });
    if old.is_none() && points == 0 {
        // A run that ended before it had written its manifest: nothing finished to keep.
        return None;
    }
    let same_settings = old.is_some_and(|m| m == manifest);
    Some(Kept {
        same_settings,
        points,
    })
}

/// "1 point", "2 points".
fn points(n: usize) -> String {
    if n == 1 {
        "1 point".into()
    } else {
        format!("{n} points")
    }
}

/// The error of a sweep refused because `out` holds the checkpoint `k` of another run.
fn refusal(out: &Path, k: &Kept) -> String {
    let what = if k.same_settings {
        "an unfinished run of this sweep"
    } else {
        "an unfinished sweep with other settings"
    };
    let resume = if k.same_settings {
        "--resume to continue it"
    } else {
        "the same settings and --resume to continue it"
    };
    format!(
        "{} holds {what} ({} finished, kept in {}); run with {resume}, or with \
         --restart to discard them and start afresh (or use another --out)",
        out.display(),
        points(k.points),
        out.join(".sweep").display()
    )
}

/// The on-disk state of one sweep in an output directory.
#[derive(Debug)]
pub struct Checkpoint {
    dir: PathBuf,
}

impl Checkpoint {
    /// Opens the sweep state in `out/.sweep` for a run with settings `manifest`, doing with an
    /// earlier run's state what `existing` says:
    /// - no earlier state: a new one is started (whatever `existing`), no points returned;
    /// - [`Existing::Refuse`]: an error naming `--resume` and `--restart` (nothing is changed);
    /// - [`Existing::Resume`]: the earlier state must have been written with the same
    ///   `manifest` (else an error says so, nothing changed); its finished points are returned
    ///   by index;
    /// - [`Existing::Restart`]: the earlier state is removed and a new one started.
    pub fn open(
        out: &Path,
        manifest: &str,
        existing: Existing,
    ) -> Result<(Self, BTreeMap<usize, String>), CheckpointError> {
        let dir = out.join(".sweep");
        let err = |p: &Path, error: io::Error| CheckpointError::Io {
            path: p.to_path_buf(),
            error,
        };
        let me = Self { dir: dir.clone() };
        let manifest_path = dir.join("manifest");
        let mut done = BTreeMap::new();
        if let Some(k) = kept(out, manifest) {
            match existing {
                Existing::Refuse => {
                    return Err(CheckpointError::Occupied {
                        out: out.to_path_buf(),
                        kept: k,
                    })
                }
                Existing::Resume if !k.same_settings && manifest_path.exists() => {
                    return Err(CheckpointError::OtherSettings {
                        out: out.to_path_buf(),
                        kept: k,
                    });
                }
                Existing::Resume if manifest_path.exists() => {
                    let points = me.points_dir();
                    for entry in std::fs::read_dir(&points).map_err(|e| err(&points, e))? {
                        let entry = entry.map_err(|e| err(&points, e))?;
                        let name = entry.file_name().to_string_lossy().into_owned();
                        match name.parse::<usize>() {
                            Ok(index) => {
                                let text = std::fs::read_to_string(entry.path())
                                    .map_err(|e| err(&points, e))?;
                                done.insert(index, text);
                            }
                            // A temporary file of a point being written when the run ended.
                            Err(_) => {
                                let _ = std::fs::remove_file(entry.path());
                            }
                        }
                    }
                    return Ok((me, done));
                }
                // Restart, or a state without a manifest (a run that ended before it had
                // written one, so before any point): started afresh.
                _ => std::fs::remove_dir_all(&dir).map_err(|e| err(&dir, e))?,
            }
        }
        let points = me.points_dir();
        std::fs::create_dir_all(&points).map_err(|e| err(&points, e))?;
        write_atomic(&manifest_path, manifest.as_bytes()).map_err(|e| err(&manifest_path, e))?;
        Ok((me, done))
    }

    fn points_dir(&self) -> PathBuf {
        self.dir.join("points")
    }

    /// Keeps the record of point `index` (atomically: a point file is whole or absent).
    pub fn record(&self, index: usize, text: &str) -> io::Result<()> {
        write_atomic(
            &self.points_dir().join(format!("{index:08}")),
            text.as_bytes(),
        )
    }

    /// Removes the state once the final files are written.
    pub fn remove(self) -> io::Result<()> {
        std::fs::remove_dir_all(&self.dir)
    }
}

/// How a run of the pending points ended.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum RunEnd {
    /// Every point is done.
    Complete,
    /// `stop` was raised: the points in flight were finished and kept, the others not started.
    Stopped,
}

/// Runs `work` for every index in `0..n` that is not in `done`, on a pool of `threads` workers
/// (0: one per core), handing each result to `keep` as it completes (from the worker thread).
/// No new point starts once `stop` is set. Returns every record (`done` plus the new ones) by
/// index, and how the run ended; the first error of `keep` stops the run and is returned.
pub fn run_pending<W, K, E>(
    n: usize,
    mut done: BTreeMap<usize, String>,
    threads: usize,
    stop: &AtomicBool,
    work: W,
    keep: K,
) -> Result<(BTreeMap<usize, String>, RunEnd), E>
where
    W: Fn(usize) -> String + Sync,
    K: Fn(usize, &str) -> Result<(), E> + Sync,
    E: Send,
{
    let pending: Vec<usize> = (0..n).filter(|i| !done.contains_key(i)).collect();
    let failure: Mutex<Option<E>> = Mutex::new(None);
    let run = || {
        pending
            .par_iter()
            .filter_map(|&i| {
                if stop.load(Ordering::SeqCst) {
                    return None;
                }
                let text = work(i);
                if let Err(e) = keep(i, &text) {
                    stop.store(true, Ordering::SeqCst);
                    failure
                        .lock()
                        .unwrap_or_else(|p| p.into_inner())
                        .get_or_insert(e);
                }
                Some((i, text))
            })
            .collect::<Vec<(usize, String)>>()
    };
    let new = match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
        Ok(pool) => pool.install(run),
        Err(_) => run(),
    };
    if let Some(e) = failure.into_inner().unwrap_or_else(|p| p.into_inner()) {
        return Err(e);
    }
    done.extend(new);
    let end = if done.len() == n {
        RunEnd::Complete
    } else {
        RunEnd::Stopped
    };
    Ok((done, end))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("beveloid-ckpt-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn a_stopped_run_resumes_to_the_same_records() {
        let dir = scratch("resume");
        let stop = AtomicBool::new(false);
        let (ck, done) = Checkpoint::open(&dir, "m1", Existing::Refuse).unwrap();
        assert!(done.is_empty());
        let count = std::sync::atomic::AtomicUsize::new(0);
        let (first, end) = run_pending(
            10,
            done,
            1,
            &stop,
            |i| format!("point {i}"),
            |i, t| {
                ck.record(i, t)?;
                if count.fetch_add(1, Ordering::SeqCst) + 1 == 4 {
                    stop.store(true, Ordering::SeqCst);
                }
                Ok::<(), io::Error>(())
            },
        )
        .unwrap();
        assert_eq!(end, RunEnd::Stopped);
        assert_eq!(first.len(), 4);
        let points = |dir: &Path| {
            std::fs::read_dir(dir.join(".sweep/points"))
                .unwrap()
                .count()
        };
        // Without a choice a kept sweep is refused, and left as it was.
        for m in ["m1", "m2"] {
            let e = Checkpoint::open(&dir, m, Existing::Refuse).unwrap_err();
            let CheckpointError::Occupied { out, kept } = &e else {
                panic!("not a refusal: {e:?}");
            };
            assert_eq!((out, kept.points, kept.same_settings), (&dir, 4, m == "m1"));
            let e = e.to_string();
            assert!(e.contains("--resume") && e.contains("--restart"), "{e}");
            assert!(e.contains("(4 points finished"), "{e}");
            assert_eq!(points(&dir), 4);
        }
        // Other settings cannot resume these points.
        let e = Checkpoint::open(&dir, "m2", Existing::Resume).unwrap_err();
        assert!(
            matches!(&e, CheckpointError::OtherSettings { kept, .. } if kept.points == 4),
            "{e:?}"
        );
        let e = e.to_string();
        assert!(
            e.contains("other settings") && e.contains("--restart"),
            "{e}"
        );
        assert_eq!(points(&dir), 4);
        let (ck, done) = Checkpoint::open(&dir, "m1", Existing::Resume).unwrap();
        assert_eq!(done, first);
        let stop = AtomicBool::new(false);
        let (all, end) = run_pending(
            10,
            done,
            2,
            &stop,
            |i| format!("point {i}"),
            |i, t| ck.record(i, t),
        )
        .unwrap();
        assert_eq!(end, RunEnd::Complete);
        let expect: BTreeMap<usize, String> = (0..10).map(|i| (i, format!("point {i}"))).collect();
        assert_eq!(all, expect);
        // Only an explicit restart forgets the old points, whatever the settings.
        let (_, done) = Checkpoint::open(&dir, "m2", Existing::Restart).unwrap();
        assert!(done.is_empty());
        assert_eq!(points(&dir), 0);
        assert_eq!(
            kept(&dir, "m2"),
            Some(Kept {
                same_settings: true,
                points: 0
            })
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

#[cfg(test)]
mod choice_tests {
    use super::*;

    #[test]
    fn the_flags_choose_one_way_and_not_both() {
        assert_eq!(
            Existing::from_flags(false, false).ok(),
            Some(Existing::Refuse)
        );
        assert_eq!(
            Existing::from_flags(true, false).ok(),
            Some(Existing::Resume)
        );
        assert_eq!(
            Existing::from_flags(false, true).ok(),
            Some(Existing::Restart)
        );
        let e = Existing::from_flags(true, true).unwrap_err();
        assert!(matches!(e, CheckpointError::ResumeAndRestart), "{e:?}");
        assert_eq!(
            e.to_string(),
            "resume and restart exclude each other: resume continues the kept sweep, restart \
             discards it"
        );
    }

    #[test]
    fn an_empty_directory_starts_with_any_choice() {
        for (k, existing) in [Existing::Refuse, Existing::Resume, Existing::Restart]
            .into_iter()
            .enumerate()
        {
            let dir = std::env::temp_dir()
                .join(format!("beveloid-ckpt-{}-empty-{k}", std::process::id()));
            let _ = std::fs::remove_dir_all(&dir);
            std::fs::create_dir_all(&dir).unwrap();
            assert_eq!(kept(&dir, "m"), None);
            let (_, done) = Checkpoint::open(&dir, "m", existing).unwrap();
            assert!(done.is_empty());
            std::fs::remove_dir_all(&dir).unwrap();
        }
    }
}

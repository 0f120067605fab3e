//! The paper's simulation study behind `aspl-soccer experiment`, `merge` and `report`.
//!
//! An experiment is a grid of independent runs, one per (team size, seed index): the two
//! algorithms of the match-up (ASPL against pure Q by default) play `games` games and
//! learn, exactly as `train` does, each run into its own folder `OUT/runs/size-NN-seed-K/`
//! with the same files. Seed index k plays with the seed `base_seed + k` and, on odd k, with
//! the sides swapped, so no side advantage hides in the result. `OUT/experiment.json` (the
//! [`Manifest`]) records what the experiment is, so that a resumed, sharded or merged
//! experiment can check it is combining runs of the same study.
//!
//! A run is finished when its `summary.json` exists and parses (the trainer writes it last);
//! any other run folder is cleared and the run redone. Runs are spread over worker threads,
//! each with its own single-threaded Bevy app, longest first; the results do not depend on
//! the number of workers or on the sharding.

pub mod cli;
mod execute;
mod manifest;
pub mod merge;
pub mod plot;
pub mod report;
pub mod stats;

use std::fmt;
use std::fs;
use std::path::{Path, PathBuf};
use std::str::FromStr;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::Instant;

use indicatif::{MultiProgress, ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::files::{FileError, RUN_FILES, write_atomic};
use crate::logic::config::{ConfigError, MAX_TEAM_SIZE, SimConfig, TeamKind};
use crate::logic::team::PerTeam;
use crate::run::{EvalOptions, RunError, RunMode, RunOptions, run_with_progress};

/// The manifest's file name in an experiment folder.
pub const MANIFEST_FILE: &str = "experiment.json";
/// The file that records how long each session of an experiment took.
pub const TIMING_FILE: &str = "timing.json";
/// The folder of the run folders.
pub const RUNS_DIR: &str = "runs";
/// The manifest's `format` field.
pub const MANIFEST_FORMAT: &str = "aspl-soccer-experiment";
/// The manifest's `version` field.
pub const MANIFEST_VERSION: u32 = 2;

/// Why an experiment, merge or report could not be done.
#[derive(Debug, Error)]
pub enum ExperimentError {
    /// A run failed.
    #[error(transparent)]
    Run(#[from] RunError),
    /// The config is invalid.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A file exists but cannot be used.
    #[error("{path}: {why}")]
    File {
        /// The file or folder.
        path: PathBuf,
        /// What is wrong with it.
        why: String,
    },
    /// A file or folder could not be read or written.
    #[error("{action} {path}: {error}")]
    Io {
        /// What was being done.
        action: &'static str,
        /// The file or folder.
        path: PathBuf,
        /// The error (not a `source`: the message already holds it).
        error: std::io::Error,
    },
    /// A file could not be written.
    #[error(transparent)]
    Write(#[from] FileError),
    /// Something about the request is wrong.
    #[error("{0}")]
    Invalid(String),
}

pub(crate) fn io_err(
    action: &'static str,
    path: &Path,
) -> impl FnOnce(std::io::Error) -> ExperimentError {
    let path = path.to_path_buf();
    move |error| ExperimentError::Io {
        action,
        path,
        error,
    }
}

pub(crate) fn file_err(path: &Path, why: impl fmt::Display) -> ExperimentError {
    ExperimentError::File {
        path: path.to_path_buf(),
        why: why.to_string(),
    }
}

pub use execute::*;
pub use manifest::*;
#[allow(
    unused_imports,
    reason = "the children's crate-visible items, for each other and the tests"
)]
use {execute::*, manifest::*};

#[cfg(test)]
mod tests {
    use super::*;

    fn manifest(sizes: &[usize], seeds: u32) -> Result<Manifest, ExperimentError> {
        Manifest::new(
            &SimConfig::default(),
            sizes,
            seeds,
            10,
            20,
            [TeamKind::Aspl, TeamKind::Q],
            EvalOptions::off(),
            Vec::new(),
        )
    }

    #[test]
    fn shards_parse_and_reject_bad_input() {
        assert_eq!("2/3".parse(), Ok(Shard { index: 2, count: 3 }));
        for bad in ["0/2", "3/2", "1/0", "2", "a/b", "", "1/2/3"] {
            let e = bad.parse::<Shard>().unwrap_err();
            assert!(e.contains("--shard"), "{bad}: {e}");
        }
    }

    #[test]
    fn shards_partition_the_runs() {
        let m = manifest(&[11, 1, 3], 3).unwrap();
        assert_eq!(m.team_sizes, [1, 3, 11]);
        let all = m.runs();
        assert_eq!(all.len(), 9);
        assert_eq!(all[0].team_size, 11, "longest runs first");
        let mut union: Vec<RunSpec> = (1..=4)
            .flat_map(|k| m.shard_runs(Some(Shard { index: k, count: 4 })))
            .collect();
        union.sort();
        let mut sorted = all.clone();
        sorted.sort();
        assert_eq!(union, sorted);
    }

    #[test]
    fn seeds_and_sides_follow_the_seed_index() {
        let m = manifest(&[2], 2).unwrap();
        let even = m.run_config(RunSpec::base(2, 0));
        let odd = m.run_config(RunSpec::base(2, 1));
        assert_eq!((even.seed, odd.seed), (7, 8));
        assert_eq!(
            (even.blue.kind, even.yellow.kind),
            (TeamKind::Aspl, TeamKind::Q)
        );
        assert_eq!(
            (odd.blue.kind, odd.yellow.kind),
            (TeamKind::Q, TeamKind::Aspl)
        );
        assert_eq!((odd.blue.size, odd.yellow.size), (2, 2));
        assert_eq!(m.config, even);
    }

    #[test]
    fn bad_experiments_are_refused() {
        let msg = |r: Result<Manifest, ExperimentError>| r.unwrap_err().to_string();
        assert!(msg(manifest(&[], 1)).contains("empty"));
        assert!(msg(manifest(&[12], 1)).contains("team size 12"));
        assert!(msg(manifest(&[0], 1)).contains("team size 0"));
        assert!(msg(manifest(&[3, 3], 1)).contains("twice"));
        assert!(msg(manifest(&[3], 0)).contains("--seeds"));
    }

    #[test]
    fn differences_name_the_fields() {
        let a = manifest(&[1, 3], 2).unwrap();
        let mut b = a.clone();
        b.games = 11;
        b.config.learning.alpha = 0.5;
        let d = a.differences(&b);
        assert_eq!(d.len(), 2, "{d:?}");
        assert!(d[0].starts_with("config.learning.alpha"), "{d:?}");
        assert!(d[1].starts_with("games: 10 vs 11"), "{d:?}");
        assert!(a.differences(&a.clone()).is_empty());
    }
}

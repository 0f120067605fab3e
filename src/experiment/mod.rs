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

use crate::files::{FileError, write_atomic};
use crate::logic::config::{ConfigError, MAX_TEAM_SIZE, SimConfig, TeamKind};
use crate::logic::team::PerTeam;
use crate::run::{EvalOptions, RUN_FILES, RunError, RunMode, RunOptions, run_with_progress};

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

/// Shard K of N (K from 1): the runs whose position in [`Manifest::runs`] is K − 1 modulo N.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// Which shard, 1 to `count`.
    pub index: usize,
    /// How many shards.
    pub count: usize,
}

impl FromStr for Shard {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let bad = || format!("--shard `{s}`: expected K/N with 1 <= K <= N, e.g. 1/4");
        let (k, n) = s.split_once('/').ok_or_else(bad)?;
        let index: usize = k.trim().parse().map_err(|_| bad())?;
        let count: usize = n.trim().parse().map_err(|_| bad())?;
        if index == 0 || count == 0 || index > count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// One run of the grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct RunSpec {
    /// The arm: 0 the base config, `i` the manifest's variant `i − 1`.
    pub arm: usize,
    /// Robots per team.
    pub team_size: usize,
    /// Which seed, from 0.
    pub seed_index: u32,
}

impl RunSpec {
    /// The run of the base arm at `team_size` and `seed_index`.
    pub fn base(team_size: usize, seed_index: u32) -> RunSpec {
        RunSpec {
            arm: 0,
            team_size,
            seed_index,
        }
    }

    /// The run's folder name in its arm's folder.
    pub fn leaf(&self) -> String {
        format!("size-{:02}-seed-{}", self.team_size, self.seed_index)
    }

    /// The run's name: its folder under `runs/` (`size-NN-seed-K` for the base arm,
    /// `VARIANT/size-NN-seed-K` for a variant's).
    pub fn name_in(&self, m: &Manifest) -> String {
        match self.arm {
            0 => self.leaf(),
            i => format!("{}/{}", m.variants[i - 1].name, self.leaf()),
        }
    }

    /// Whether the match-up's sides are swapped (odd seed indices).
    pub fn swapped(&self) -> bool {
        self.seed_index % 2 == 1
    }

    /// The side (0 blue, 1 yellow) on which the match-up's algorithm `alg` (0 or 1) plays.
    pub fn side_of(&self, alg: usize) -> usize {
        if self.swapped() { 1 - alg } else { alg }
    }

    /// Relative cost of one game: a decision cycle costs about (2 + n) × 13 µs at n a side
    /// (1 v 1: 38 µs, 5 v 5: 90 µs, 11 v 11: 155 µs on the development machine).
    fn cost_per_game(&self) -> u64 {
        2 + self.team_size as u64
    }
}

/// One arm of an ablation (`experiment --variant NAME=FILE.ron`): a config played over the
/// same team sizes and seeds as the base config, into `runs/NAME/`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Variant {
    /// The arm's name (letters, digits, `-`, `_`; not `base`).
    pub name: String,
    /// Its config; team sizes, kinds, seed and cycles per game are set per run as for the
    /// base config.
    pub config: SimConfig,
}

/// The name of the base arm in reports.
pub const BASE_ARM: &str = "base";

/// The seed of seed index `index`: `base + index`, so seed index 0 replays `train --seed base`.
pub fn run_seed(base: u64, index: u32) -> u64 {
    base.wrapping_add(u64::from(index))
}

/// What an experiment is: `OUT/experiment.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    /// Always [`MANIFEST_FORMAT`].
    pub format: String,
    /// Always [`MANIFEST_VERSION`].
    pub version: u32,
    /// Team sizes, ascending.
    pub team_sizes: Vec<usize>,
    /// Seeds per team size.
    pub seeds: u32,
    /// Games per run.
    pub games: u32,
    /// Decision cycles per game (equal to `config.cycles_per_game`).
    pub cycles: u32,
    /// Games per block of `curve.csv` (the paper: 20).
    pub block: u32,
    /// Seed index k plays with seed `base_seed + k`.
    pub base_seed: u64,
    /// The two algorithms: `matchup[0]` plays blue on even seed indices, yellow on odd ones.
    pub matchup: [TeamKind; 2],
    /// The config of the first run (team size `team_sizes[0]`, seed index 0); the other runs
    /// differ from it only in team sizes, seed and sides.
    pub config: SimConfig,
    /// The frozen checkpoint evaluation of every run (off in version-1 manifests).
    #[serde(default = "EvalOptions::off")]
    pub eval: EvalOptions,
    /// The ablation arms besides the base config (none in version-1 manifests).
    #[serde(default)]
    pub variants: Vec<Variant>,
}

impl Manifest {
    /// The experiment of `team_sizes` × `seeds` runs of `games` games on `base` (whose seed is
    /// the base seed and whose cycles per game are used). Team sizes are sorted; bad input is
    /// an error naming it.
    pub fn new(
        base: &SimConfig,
        team_sizes: &[usize],
        seeds: u32,
        games: u32,
        block: u32,
        matchup: [TeamKind; 2],
        eval: EvalOptions,
        variants: Vec<Variant>,
    ) -> Result<Manifest, ExperimentError> {
        let mut sizes = team_sizes.to_vec();
        sizes.sort_unstable();
        if let Some(w) = sizes.windows(2).find(|w| w[0] == w[1]) {
            return Err(ExperimentError::Invalid(format!(
                "--team-sizes: team size {} is given twice",
                w[0]
            )));
        }
        let mut m = Manifest {
            format: MANIFEST_FORMAT.into(),
            version: MANIFEST_VERSION,
            team_sizes: sizes,
            seeds,
            games,
            cycles: base.cycles_per_game,
            block,
            base_seed: base.seed,
            matchup,
            config: base.clone(),
            eval,
            variants: variants
                .into_iter()
                .map(|mut v| {
                    // Only the method differs between arms: one seed and game length.
                    v.config.seed = base.seed;
                    v.config.cycles_per_game = base.cycles_per_game;
                    v
                })
                .collect(),
        };
        if let Some(&first) = m.team_sizes.first() {
            m.config = m.run_config(RunSpec::base(first, 0));
            for i in 0..m.variants.len() {
                m.variants[i].config = m.run_config(RunSpec {
                    arm: i + 1,
                    team_size: first,
                    seed_index: 0,
                });
            }
        }
        m.validate()?;
        Ok(m)
    }

    /// Checks every field; the error names the first bad one.
    pub fn validate(&self) -> Result<(), ExperimentError> {
        let bad = |s: String| Err(ExperimentError::Invalid(s));
        if self.format != MANIFEST_FORMAT || !(1..=MANIFEST_VERSION).contains(&self.version) {
            return bad(format!(
                "not a {MANIFEST_FORMAT} manifest of version 1 to {MANIFEST_VERSION} (format `{}`, version {})",
                self.format, self.version
            ));
        }
        let mut names = vec![BASE_ARM];
        for v in &self.variants {
            let ok = !v.name.is_empty()
                && v.name
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_');
            if !ok {
                return bad(format!(
                    "--variant `{}`: a variant's name takes letters, digits, - and _ only",
                    v.name
                ));
            }
            if names.contains(&v.name.as_str()) {
                return bad(format!(
                    "--variant `{}`: the name is taken (by the base arm or another variant)",
                    v.name
                ));
            }
            names.push(&v.name);
        }
        if self.team_sizes.is_empty() {
            return bad("--team-sizes is empty: give at least one team size, e.g. 1,3,5,11".into());
        }
        if let Some(n) = self
            .team_sizes
            .iter()
            .find(|n| !(1..=MAX_TEAM_SIZE).contains(*n))
        {
            return bad(format!(
                "--team-sizes: team size {n} is not in 1..={MAX_TEAM_SIZE}"
            ));
        }
        if !self.team_sizes.is_sorted() || self.team_sizes.windows(2).any(|w| w[0] == w[1]) {
            return bad("team_sizes must be ascending, without repeats".into());
        }
        if self.seeds == 0 {
            return bad("--seeds must be at least 1".into());
        }
        if self.games == 0 {
            return bad("--games must be at least 1".into());
        }
        if self.block == 0 {
            return bad("--block must be at least 1".into());
        }
        let [a, b] = self.matchup;
        if a == b {
            return bad(format!(
                "the match-up must compare two different kinds (both are `{a}`)"
            ));
        }
        for k in self.matchup {
            if k == TeamKind::Human {
                return bad("`human` needs the desktop app; an experiment takes aspl, q, scripted or random".into());
            }
        }
        if self.eval.every > 0 && (self.eval.games == 0 || self.eval.cycles == 0) {
            return bad("--eval-games and --eval-cycles must be at least 1".into());
        }
        if self.cycles != self.config.cycles_per_game {
            return bad(format!(
                "cycles {} differs from config.cycles_per_game {}",
                self.cycles, self.config.cycles_per_game
            ));
        }
        for r in self.runs() {
            self.run_config(r).validate()?;
        }
        Ok(())
    }

    /// Every run, in the order they are scheduled: largest team size first (the longest
    /// runs), then by arm and seed index.
    pub fn runs(&self) -> Vec<RunSpec> {
        let mut runs = Vec::new();
        for &team_size in self.team_sizes.iter().rev() {
            for arm in 0..=self.variants.len() {
                for seed_index in 0..self.seeds {
                    runs.push(RunSpec {
                        arm,
                        team_size,
                        seed_index,
                    });
                }
            }
        }
        runs
    }

    /// The arms' names: `base`, then the variants'.
    pub fn arm_names(&self) -> Vec<&str> {
        std::iter::once(BASE_ARM)
            .chain(self.variants.iter().map(|v| v.name.as_str()))
            .collect()
    }

    /// The runs of `shard` (all runs without one).
    pub fn shard_runs(&self, shard: Option<Shard>) -> Vec<RunSpec> {
        let runs = self.runs();
        match shard {
            None => runs,
            Some(s) => runs
                .into_iter()
                .enumerate()
                .filter(|(i, _)| i % s.count == s.index - 1)
                .map(|(_, r)| r)
                .collect(),
        }
    }

    /// The full config of run `r`.
    pub fn run_config(&self, r: RunSpec) -> SimConfig {
        let mut c = match r.arm {
            0 => self.config.clone(),
            i => self.variants[i - 1].config.clone(),
        };
        c.seed = run_seed(self.base_seed, r.seed_index);
        c.blue.size = r.team_size;
        c.yellow.size = r.team_size;
        c.blue.kind = self.matchup[r.side_of(0)];
        c.yellow.kind = self.matchup[r.side_of(1)];
        c
    }

    /// The options that play run `r` into `out`'s run folder.
    pub fn run_options(&self, out: &Path, r: RunSpec) -> RunOptions {
        RunOptions {
            config: self.run_config(r),
            games: self.games,
            block: self.block,
            out: run_dir(out, self, r),
            force: false,
            load: PerTeam::new(None, None),
            learn: true,
            progress: false,
            eval: self.eval.clone(),
            checkpoint_every: crate::run::DEFAULT_CHECKPOINT_EVERY,
            resume: crate::run::Resume::IfSame,
        }
    }

    /// Reads and checks `dir/experiment.json`.
    pub fn load(dir: &Path) -> Result<Manifest, ExperimentError> {
        let path = dir.join(MANIFEST_FILE);
        let text = fs::read_to_string(&path).map_err(io_err("cannot read", &path))?;
        let m: Manifest = serde_json::from_str(&text)
            .map_err(|e| file_err(&path, format!("not a valid experiment manifest: {e}")))?;
        m.validate().map_err(|e| file_err(&path, e))?;
        Ok(m)
    }

    /// The manifest as pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a manifest always serializes")
    }

    /// The fields (dotted paths) in which `other` differs from `self`.
    pub fn differences(&self, other: &Manifest) -> Vec<String> {
        let a = serde_json::to_value(self).expect("a manifest always serializes");
        let b = serde_json::to_value(other).expect("a manifest always serializes");
        let mut out = Vec::new();
        diff_values("", &a, &b, &mut out);
        out
    }

    /// Errors unless `other` (read from `what`) is the same experiment.
    pub(crate) fn ensure_same(&self, other: &Manifest, what: &Path) -> Result<(), ExperimentError> {
        let d = self.differences(other);
        if d.is_empty() {
            return Ok(());
        }
        Err(file_err(
            what,
            format!(
                "holds a different experiment (differs in {}); use another folder",
                d.join("; ")
            ),
        ))
    }
}

/// Collects the paths where two JSON values differ, as `path: a vs b`.
fn diff_values(path: &str, a: &serde_json::Value, b: &serde_json::Value, out: &mut Vec<String>) {
    use serde_json::Value;
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            let mut keys: Vec<&String> = x.keys().chain(y.keys()).collect();
            keys.sort();
            keys.dedup();
            for k in keys {
                let p = if path.is_empty() {
                    k.clone()
                } else {
                    format!("{path}.{k}")
                };
                match (x.get(k), y.get(k)) {
                    (Some(u), Some(v)) => diff_values(&p, u, v, out),
                    _ => out.push(format!("{p}: present in only one")),
                }
            }
        }
        _ if a != b => out.push(format!("{path}: {a} vs {b}")),
        _ => {}
    }
}

/// Run `r`'s folder in experiment folder `out`.
pub fn run_dir(out: &Path, m: &Manifest, r: RunSpec) -> PathBuf {
    out.join(RUNS_DIR).join(r.name_in(m))
}

/// What a run's `summary.json` holds: the trainer's own type, read back.
pub use crate::sim::metrics::{Summary, TeamSummary};

/// Where a run stands.
#[derive(Clone, Debug)]
pub enum RunState {
    /// Its `summary.json` parses and belongs to this experiment.
    Finished(Box<Summary>),
    /// Its folder holds nothing.
    Missing,
    /// Its folder holds files but no valid `summary.json` (the reason): it is redone.
    Unfinished(String),
}

/// Reads run `r`'s state in experiment folder `out`. A `summary.json` that parses but was
/// made by another config or game count is an error, not a run to redo: the folder holds
/// someone's results.
pub fn run_state(out: &Path, m: &Manifest, r: RunSpec) -> Result<RunState, ExperimentError> {
    let dir = run_dir(out, m, r);
    let summary = dir.join("summary.json");
    let text = match fs::read_to_string(&summary) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            let any = fs::read_dir(&dir)
                .map(|mut d| d.next().is_some())
                .unwrap_or(false);
            return Ok(if any {
                RunState::Unfinished("no summary.json".into())
            } else {
                RunState::Missing
            });
        }
        Err(e) => return Err(io_err("cannot read", &summary)(e)),
    };
    let s: Summary = match serde_json::from_str(&text) {
        Ok(s) => s,
        Err(e) => {
            return Ok(RunState::Unfinished(format!(
                "summary.json does not parse: {e}"
            )));
        }
    };
    let want = m.run_config(r);
    if s.config != want || s.games != m.games || s.mode != RunMode::Train || s.eval != m.eval {
        let mut d = Vec::new();
        diff_values(
            "config",
            &serde_json::to_value(&s.config).expect("a config serializes"),
            &serde_json::to_value(&want).expect("a config serializes"),
            &mut d,
        );
        if s.games != m.games {
            d.push(format!("games: {} vs {}", s.games, m.games));
        }
        if s.mode != RunMode::Train {
            d.push(format!("mode: {:?} vs train", s.mode));
        }
        if s.eval != m.eval {
            d.push(format!("eval: {:?} vs {:?}", s.eval, m.eval));
        }
        return Err(file_err(
            &summary,
            format!(
                "was made by a different run than {} asks for ({}); move the folder away",
                MANIFEST_FILE,
                d.join("; ")
            ),
        ));
    }
    Ok(RunState::Finished(Box::new(s)))
}

/// Removes what an unfinished run left in its folder (its result files and temporaries),
/// and nothing else.
fn clear_unfinished(dir: &Path) -> Result<(), ExperimentError> {
    let entries = fs::read_dir(dir).map_err(io_err("cannot list", dir))?;
    for e in entries {
        let e = e.map_err(io_err("cannot list", dir))?;
        let name = e.file_name();
        let name = name.to_string_lossy();
        let temp = name.starts_with('.') && name.contains(".tmp-");
        if temp || RUN_FILES.contains(&name.as_ref()) {
            let p = e.path();
            fs::remove_file(&p).map_err(io_err("cannot remove", &p))?;
        }
    }
    Ok(())
}

/// When one run of a session started and ended, in seconds from the session's start.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunTiming {
    /// The run's folder name.
    pub run: String,
    /// Robots per team.
    pub team_size: usize,
    /// Start (s).
    pub start_s: f64,
    /// End (s).
    pub end_s: f64,
}

/// One invocation of `experiment` that ran something.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Session {
    /// Worker threads.
    pub jobs: usize,
    /// The shard run, if any (`K/N`).
    pub shard: Option<String>,
    /// Wall-clock seconds of the session.
    pub wall_seconds: f64,
    /// The runs it played.
    pub runs: Vec<RunTiming>,
}

/// `OUT/timing.json`: the sessions that played the experiment's runs. Wall-clock times are
/// the only thing in an experiment folder that differs between two identical experiments.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Timing {
    /// Every session, in order.
    pub sessions: Vec<Session>,
}

impl Timing {
    /// Reads `dir/timing.json` (empty when there is none).
    pub fn load(dir: &Path) -> Result<Timing, ExperimentError> {
        let path = dir.join(TIMING_FILE);
        match fs::read_to_string(&path) {
            Ok(t) => serde_json::from_str(&t).map_err(|e| {
                file_err(
                    &path,
                    format!("does not parse ({e}); repair or remove it (it only holds timings)"),
                )
            }),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(Timing::default()),
            Err(e) => Err(io_err("cannot read", &path)(e)),
        }
    }

    /// Writes `dir/timing.json`.
    pub fn save(&self, dir: &Path) -> Result<(), ExperimentError> {
        let json = serde_json::to_string_pretty(self).expect("timings always serialize");
        Ok(write_atomic(&dir.join(TIMING_FILE), json.as_bytes())?)
    }
}

/// What `experiment` is asked to do.
#[derive(Clone, Debug)]
pub struct ExperimentOptions {
    /// The experiment.
    pub manifest: Manifest,
    /// The experiment folder.
    pub out: PathBuf,
    /// Worker threads (at least 1).
    pub jobs: usize,
    /// Only this shard's runs.
    pub shard: Option<Shard>,
    /// Progress bars on stderr and a line per finished run.
    pub progress: bool,
}

/// What `experiment` did.
#[derive(Clone, Debug)]
pub struct ExperimentOutcome {
    /// Runs played in this session.
    pub ran: usize,
    /// Of those, runs redone because an earlier session left them unfinished.
    pub redone: usize,
    /// Runs already finished, skipped.
    pub skipped: usize,
    /// Runs of the whole experiment not finished yet (other shards').
    pub missing: Vec<String>,
    /// Wall-clock seconds of this session.
    pub wall_seconds: f64,
    /// The report, written when every run is finished.
    pub report: Option<report::Report>,
}

/// Creates `out` with its manifest, or checks that the manifest already there is `m`.
/// A folder that holds other files but no manifest is refused.
pub(crate) fn claim_experiment_dir(out: &Path, m: &Manifest) -> Result<(), ExperimentError> {
    let path = out.join(MANIFEST_FILE);
    if path.exists() {
        let old = Manifest::load(out)?;
        return old.ensure_same(m, out);
    }
    if out.exists() {
        let mut entries = fs::read_dir(out).map_err(io_err("cannot list", out))?;
        if entries.next().is_some() {
            return Err(file_err(
                out,
                format!("is not empty and holds no {MANIFEST_FILE}; choose a new or empty folder"),
            ));
        }
    }
    fs::create_dir_all(out.join(RUNS_DIR)).map_err(io_err("cannot create", out))?;
    write_atomic(&path, m.to_json().as_bytes())?;
    Ok(())
}

/// Runs the experiment (or its shard), skipping finished runs and redoing unfinished ones,
/// then writes the report if every run of the experiment is finished.
pub fn experiment(opts: &ExperimentOptions) -> Result<ExperimentOutcome, ExperimentError> {
    let m = &opts.manifest;
    m.validate()?;
    if opts.jobs == 0 {
        return Err(ExperimentError::Invalid("--jobs must be at least 1".into()));
    }
    claim_experiment_dir(&opts.out, m)?;
    let mut timing = Timing::load(&opts.out)?;
    let mut pending = Vec::new();
    let (mut skipped, mut redone) = (0, 0);
    for r in m.shard_runs(opts.shard) {
        match run_state(&opts.out, m, r)? {
            RunState::Finished(_) => skipped += 1,
            RunState::Missing => pending.push(r),
            RunState::Unfinished(why) => {
                if opts.progress {
                    eprintln!("redoing {} ({why})", r.name_in(m));
                }
                clear_unfinished(&run_dir(&opts.out, m, r))?;
                redone += 1;
                pending.push(r);
            }
        }
    }
    let start = Instant::now();
    let runs = execute(opts, &pending)?;
    let wall_seconds = start.elapsed().as_secs_f64();
    if !runs.is_empty() {
        timing.sessions.push(Session {
            jobs: opts.jobs,
            shard: opts.shard.map(|s| s.to_string()),
            wall_seconds,
            runs,
        });
        timing.save(&opts.out)?;
    }
    let mut missing = Vec::new();
    for r in m.runs() {
        if !matches!(run_state(&opts.out, m, r)?, RunState::Finished(_)) {
            missing.push(r.name_in(m));
        }
    }
    let report = if missing.is_empty() {
        Some(report::write_report(&opts.out)?)
    } else {
        None
    };
    Ok(ExperimentOutcome {
        ran: pending.len(),
        redone,
        skipped,
        missing,
        wall_seconds,
        report,
    })
}

/// Plays `pending` on `opts.jobs` worker threads, in order (each worker takes the next run
/// when it is free), with one progress bar per running job and a total.
fn execute(
    opts: &ExperimentOptions,
    pending: &[RunSpec],
) -> Result<Vec<RunTiming>, ExperimentError> {
    let m = &opts.manifest;
    let target = if opts.progress {
        ProgressDrawTarget::stderr()
    } else {
        ProgressDrawTarget::hidden()
    };
    let multi = MultiProgress::with_draw_target(target);
    let units: u64 = pending
        .iter()
        .map(|r| r.cost_per_game() * u64::from(m.games))
        .sum();
    let total = multi.add(ProgressBar::new(units));
    total.set_style(
        ProgressStyle::with_template(
            "{prefix:>16} {bar:30} {percent:>3}%  {msg}  [{elapsed_precise} < {eta_precise}]",
        )
        .expect("a valid template"),
    );
    total.set_prefix("total");
    total.set_message(format!("0/{} runs", pending.len()));
    let run_style = ProgressStyle::with_template("{prefix:>16} {bar:30} {pos}/{len} games  {msg}")
        .expect("a valid template");
    let start = Instant::now();
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let timings = Mutex::new(Vec::new());
    let errors = Mutex::new(Vec::new());
    let workers = opts.jobs.min(pending.len());
    std::thread::scope(|scope| {
        for _ in 0..workers {
            scope.spawn(|| {
                while !stop.load(Ordering::SeqCst) {
                    let i = next.fetch_add(1, Ordering::SeqCst);
                    let Some(&r) = pending.get(i) else { break };
                    let bar = multi.insert_before(&total, ProgressBar::new(u64::from(m.games)));
                    bar.set_style(run_style.clone());
                    bar.set_prefix(format!("{0} v {0} seed {1}", r.team_size, r.seed_index));
                    let t0 = start.elapsed().as_secs_f64();
                    let cost = r.cost_per_game();
                    let result =
                        run_with_progress(&m.run_options(&opts.out, r), bar.clone(), &mut || {
                            total.inc(cost);
                        });
                    multi.remove(&bar);
                    let t1 = start.elapsed().as_secs_f64();
                    match result {
                        Ok(res) => {
                            let n = done.fetch_add(1, Ordering::SeqCst) + 1;
                            total.set_message(format!("{n}/{} runs", pending.len()));
                            if opts.progress {
                                let s = &res.summary;
                                multi.suspend(|| {
                                    eprintln!(
                                        "done {} ({n}/{}): blue {} {} : {} {} yellow in {:.0} s",
                                        r.name_in(m),
                                        pending.len(),
                                        s.blue.kind,
                                        s.blue.stats.goals,
                                        s.yellow.stats.goals,
                                        s.yellow.kind,
                                        s.wall_seconds
                                    );
                                });
                            }
                            timings.lock().expect("no worker panics").push((
                                i,
                                RunTiming {
                                    run: r.name_in(m),
                                    team_size: r.team_size,
                                    start_s: t0,
                                    end_s: t1,
                                },
                            ));
                        }
                        Err(e) => {
                            stop.store(true, Ordering::SeqCst);
                            errors
                                .lock()
                                .expect("no worker panics")
                                .push(format!("run {}: {e}", r.name_in(m)));
                        }
                    }
                }
            });
        }
    });
    total.finish_and_clear();
    let errors = errors.into_inner().expect("no worker panics");
    if !errors.is_empty() {
        return Err(ExperimentError::Invalid(errors.join("\n")));
    }
    let mut timings = timings.into_inner().expect("no worker panics");
    timings.sort_by_key(|(i, _)| *i);
    Ok(timings.into_iter().map(|(_, t)| t).collect())
}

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

//! The trainer and evaluator behind `aspl-soccer train` and `aspl-soccer eval`: play games on
//! a [`Session`], learn (or not), and write the run folder atomically ([`crate::files`]).
//!
//! A run folder holds `curve.csv` (one row per block of games), `summary.json` (the totals,
//! documented in the README) and, for learning teams, `blue.policy.json` /
//! `yellow.policy.json`. Every file is written to a temporary name and renamed, so an
//! interrupted run never leaves a half-written file; a folder that already holds results is
//! refused unless `force` is set.

use std::fs;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use serde::{Deserialize, Serialize};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use thiserror::Error;

use crate::files::{
    CURVE_FILE, EVAL_FILE, FileError, LoadError, RUN_FILES, SUMMARY_FILE, load_policy,
    policy_file_name, write_atomic,
};
use crate::logic::config::{ConfigError, SimConfig, TeamKind};
use crate::logic::policy::TeamPolicy;
use crate::logic::team::{PerTeam, Team};
use crate::replay;
pub use crate::sim::metrics::{
    CurveRow, DEFAULT_EVAL_SEED, EvalOptions, EvalRow, RunMode, Summary, TeamSummary, curve_row,
};
use crate::sim::{BetaSchedule, Between, GameReport, Learning, Session, TeamStats};

/// Games between a training run's checkpoints by default.
pub const DEFAULT_CHECKPOINT_EVERY: u32 = 50;

/// A training run's checkpoint in its folder, while the run is not finished.
pub const CHECKPOINT_FILE: &str = "checkpoint.json";
const CHECKPOINT_FORMAT: &str = "aspl-soccer-checkpoint";
const CHECKPOINT_VERSION: u32 = 1;

static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// Asks every run in this process to stop after its current game, writing a checkpoint
/// (the command line's Ctrl-C handler calls it).
pub fn interrupt() {
    INTERRUPTED.store(true, Ordering::SeqCst);
}

/// Withdraws [`interrupt`]: runs started from now on play to the end.
pub fn clear_interrupt() {
    INTERRUPTED.store(false, Ordering::SeqCst);
}

/// Everything a training run needs to continue to the same bits: its request, the match
/// between two games, the tables, and what it has recorded so far.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Checkpoint {
    /// "aspl-soccer-checkpoint".
    pub format: String,
    /// The checkpoint format version.
    pub version: u32,
    /// The run's config.
    pub config: SimConfig,
    /// Games the run plays in all.
    pub games: u32,
    /// Games per curve row.
    pub block: u32,
    /// The run's checkpoint evaluation.
    pub eval: EvalOptions,
    /// Games finished.
    pub done: u32,
    /// The match between games `done − 1` and `done`.
    pub between: Between,
    /// Each learning team's tables, as policy files.
    pub policies: PerTeam<Option<String>>,
    /// Every game's report so far.
    pub reports: Vec<GameReport>,
    /// The curve rows so far.
    pub curve: Vec<CurveRow>,
    /// The evaluation rows so far.
    pub eval_rows: Vec<EvalRow>,
    /// Wall-clock seconds so far, and of them in evaluation.
    pub wall_seconds: f64,
    /// Wall-clock seconds of evaluation so far.
    pub eval_seconds: f64,
}

/// What to run.
#[derive(Clone, Debug)]
pub struct RunOptions {
    /// The match (team sizes and kinds, weights, hyper-parameters, seed, cycles per game).
    pub config: SimConfig,
    /// Games to play.
    pub games: u32,
    /// Games per row of `curve.csv` (the paper sums goals every 20 games).
    pub block: u32,
    /// The run folder.
    pub out: PathBuf,
    /// Overwrite results already in `out`.
    pub force: bool,
    /// Policies to start from, per team (gzipped or not).
    pub load: PerTeam<Option<PathBuf>>,
    /// Learn (train) or play frozen, greedy policies (eval).
    pub learn: bool,
    /// Show a progress bar on stderr (it stays hidden when stderr is not a terminal).
    pub progress: bool,
    /// Frozen checkpoint evaluation while training (ignored by eval runs).
    pub eval: EvalOptions,
    /// Write a checkpoint every this many games of training (0: only when interrupted).
    pub checkpoint_every: u32,
    /// Whether to continue from a checkpoint in `out`.
    pub resume: Resume,
    /// Which games to record as replays, into `out/replays/`.
    pub record: RecordPlan,
}

/// The folder of a run's replays.
pub const REPLAY_DIR: &str = "replays";
/// Which games a run records (`--record`), each as `replays/game-NNNNNN.replay.gz`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum RecordPlan {
    /// None.
    #[default]
    Nothing,
    /// Every game.
    All,
    /// Every game's goals: the 10 s before each goal and 1 s after
    /// (`game-NNNNNN-goals.replay.gz`; a game without a goal writes nothing).
    Goals,
    /// Every N-th game: games 0, N, 2N, … (0-based) and the last.
    Every(u32),
    /// The last N games.
    Last(u32),
}

impl RecordPlan {
    /// Whether game `game` (0-based) of a run of `games` is recorded.
    pub fn wants(self, game: u32, games: u32) -> bool {
        match self {
            RecordPlan::Nothing => false,
            RecordPlan::All | RecordPlan::Goals => true,
            RecordPlan::Every(n) => game.is_multiple_of(n.max(1)) || game + 1 == games,
            RecordPlan::Last(n) => game + n >= games,
        }
    }
}

impl std::str::FromStr for RecordPlan {
    type Err = String;

    fn from_str(s: &str) -> Result<RecordPlan, String> {
        let count = |v: &str| {
            v.parse::<u32>().ok().filter(|&n| n >= 1).ok_or_else(|| {
                format!("`{s}`: the count `{v}` is not a whole number of at least 1")
            })
        };
        match s.split_once(':') {
            None if s == "all" => Ok(RecordPlan::All),
            None if s == "goals" => Ok(RecordPlan::Goals),
            None if s == "none" => Ok(RecordPlan::Nothing),
            Some(("every", n)) => Ok(RecordPlan::Every(count(n)?)),
            Some(("last", n)) => Ok(RecordPlan::Last(count(n)?)),
            _ => Err(format!(
                "`{s}` is not a recording plan: all, goals, every:N, last:N or none"
            )),
        }
    }
}

/// Writes game `game`'s replay (its frames as `session` recorded them) into `out/replays/`;
/// `started` is each team's games trained when the game began.
fn save_replay(
    opts: &RunOptions,
    session: &Session,
    game: u32,
    frames: Vec<replay::Frame>,
    started: &PerTeam<Option<u64>>,
) -> Result<(), RunError> {
    let source = |t: Team| {
        opts.load[t]
            .as_ref()
            .map_or_else(|| "fresh".to_string(), |p| p.display().to_string())
    };
    let teams = PerTeam::from_fn(|t| {
        let tables = started[t].map(|games| (source(t), games));
        replay::TeamInfo::of(&opts.config, t, session.learning(t), tables)
    });
    let r = replay::Replay::of_game(&opts.config, game, teams, frames);
    let (r, name) = if opts.record == RecordPlan::Goals {
        let Some(r) = r.goals_only(replay::GOAL_CYCLES_BEFORE, replay::GOAL_CYCLES_AFTER) else {
            return Ok(());
        };
        (r, format!("game-{game:06}-goals.{}", replay::EXTENSION))
    } else {
        (r, format!("game-{game:06}.{}", replay::EXTENSION))
    };
    let dir = opts.out.join(REPLAY_DIR);
    fs::create_dir_all(&dir).map_err(FileError::of("cannot create", &dir))?;
    r.save(&dir.join(name))
        .map_err(|e| RunError::Invalid(e.to_string()))
}

/// Continuing a run from the checkpoint in its folder.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Resume {
    /// Start afresh.
    No,
    /// Continue the checkpoint's own run (`train --resume OUT`): its config, games, block and
    /// evaluation replace the request's.
    Adopt,
    /// Continue the checkpoint if it is of this very request, else start afresh (an
    /// experiment's unfinished run).
    IfSame,
}

/// Why a run could not be done.
#[derive(Debug, Error)]
pub enum RunError {
    /// The config is invalid.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A policy file could not be used.
    #[error(transparent)]
    Load(#[from] LoadError),
    /// A file could not be read or written.
    #[error(transparent)]
    File(#[from] FileError),
    /// The run folder already holds results.
    #[error("{0} already holds results ({1}); choose another --out or pass --force to overwrite")]
    OutExists(PathBuf, String),
    /// Interrupted (Ctrl-C) after `done` games, with a checkpoint written.
    #[error("interrupted after game {done}; the checkpoint is in {}: continue with `aspl-soccer train --resume {}`", out.display(), out.display())]
    Interrupted {
        /// The run folder.
        out: PathBuf,
        /// Games finished.
        done: u32,
    },
    /// Something else about the request is wrong.
    #[error("{0}")]
    Invalid(String),
}

/// The result of a run, also written to the run folder.
#[derive(Clone, Debug)]
pub struct RunResult {
    /// The summary written to `summary.json`.
    pub summary: Summary,
    /// The rows written to `curve.csv`.
    pub curve: Vec<CurveRow>,
    /// Every game's report.
    pub games: Vec<GameReport>,
    /// The final tables of each learning team.
    pub policies: PerTeam<Option<TeamPolicy>>,
    /// The rows written to `eval.csv` (empty without checkpoint evaluation).
    pub eval: Vec<EvalRow>,
}

/// Checks the request and loads the starting policies; touches no file.
fn prepare(opts: &RunOptions) -> Result<PerTeam<Option<TeamPolicy>>, RunError> {
    let c = &opts.config;
    c.validate()?;
    if opts.games == 0 {
        return Err(RunError::Invalid("--games must be at least 1".into()));
    }
    if opts.block == 0 {
        return Err(RunError::Invalid("--block must be at least 1".into()));
    }
    let e = &opts.eval;
    if opts.learn && e.every > 0 {
        if e.games == 0 {
            return Err(RunError::Invalid("--eval-games must be at least 1".into()));
        }
        if !(1..=1_000_000).contains(&e.cycles) {
            return Err(RunError::Invalid(
                "--eval-cycles must be 1 to 1000000".into(),
            ));
        }
        if let Some(k) = e
            .opponents
            .iter()
            .find(|k| !matches!(k, TeamKind::Scripted | TeamKind::Aspl | TeamKind::Random))
        {
            return Err(RunError::Invalid(format!(
                "--eval-opponents: `{k}` cannot be a reference opponent; use scripted, aspl (untrained) or random"
            )));
        }
    }
    let mut loaded = PerTeam::new(None, None);
    for team in Team::BOTH {
        let t = c.team(team);
        if let Some(problem) = crate::rerun::headless_problem(c, team) {
            return Err(RunError::Invalid(problem));
        }
        let Some(path) = &opts.load[team] else {
            continue;
        };
        if !t.kind.learns() {
            return Err(RunError::Invalid(format!(
                "--load-{} given, but {} plays `{}`, which has no policy",
                team.name(),
                team.name(),
                t.kind
            )));
        }
        loaded[team] = Some(load_policy(path, c, team)?);
    }
    Ok(loaded)
}

/// Refuses a folder that already holds results (unless forced) and creates it.
fn claim_out(out: &Path, force: bool) -> Result<(), RunError> {
    if !force {
        let present: Vec<&str> = RUN_FILES
            .iter()
            .copied()
            .filter(|f| out.join(f).exists())
            .collect();
        if !present.is_empty() {
            return Err(RunError::OutExists(out.to_path_buf(), present.join(", ")));
        }
    }
    fs::create_dir_all(out).map_err(|e| FileError::of("cannot create", out)(e).into())
}

fn team_summary(config: &SimConfig, team: Team, t: &TeamStats, states: usize) -> TeamSummary {
    TeamSummary {
        kind: config.team(team).kind,
        size: config.team(team).size,
        stats: t.clone(),
        states_visited: states,
    }
}

/// Plays the games of `opts` without writing anything.
pub fn simulate(opts: &RunOptions) -> Result<RunResult, RunError> {
    let loaded = prepare(opts)?;
    play(opts, loaded, None, &progress_bar(opts), &mut || {})
}

/// The bar `run` draws on stderr (hidden unless `opts.progress`).
fn progress_bar(opts: &RunOptions) -> ProgressBar {
    let bar = if opts.progress {
        ProgressBar::with_draw_target(Some(u64::from(opts.games)), ProgressDrawTarget::stderr())
    } else {
        ProgressBar::hidden()
    };
    bar.set_style(
        ProgressStyle::with_template(
            "{bar:30} {pos}/{len} games  {msg}  [{elapsed_precise} < {eta}]",
        )
        .expect("a valid template"),
    );
    bar
}

/// Plays the games of `opts`, starting from the already loaded policies.
/// `bar` advances by one per game and shows the score; `on_game` is called after each game.
fn play(
    opts: &RunOptions,
    loaded: PerTeam<Option<TeamPolicy>>,
    resume: Option<Checkpoint>,
    bar: &ProgressBar,
    on_game: &mut dyn FnMut(),
) -> Result<RunResult, RunError> {
    let c = &opts.config;
    let learning = Learning {
        on: PerTeam::from_fn(|t| opts.learn && c.team(t).kind.learns()),
        schedule: BetaSchedule::Run(opts.games),
    };
    let mut session = Session::new(c.clone(), loaded, learning)?;
    let start = Instant::now();
    let mut games = Vec::with_capacity(opts.games as usize);
    let mut curve = Vec::new();
    let mut totals = PerTeam::<TeamStats>::default();
    let mut collisions_all = 0;
    let mut cycles = 0u64;
    let (mut first, mut wall_before, mut eval_seconds) = (0, 0.0, 0.0);
    let mut eval_rows = Vec::new();
    if let Some(k) = resume {
        session
            .continue_from(&k.between)
            .map_err(|e| RunError::Invalid(format!("{CHECKPOINT_FILE}: {e}")))?;
        for r in &k.reports {
            for (acc, s) in totals.0.iter_mut().zip(r.stats.teams.iter()) {
                acc.add(s);
            }
            collisions_all += r.stats.collisions_all;
            cycles += u64::from(r.cycles);
        }
        games = k.reports;
        curve = k.curve;
        eval_rows = k.eval_rows;
        (first, wall_before, eval_seconds) = (k.done, k.wall_seconds, k.eval_seconds);
        bar.set_position(u64::from(first));
    }
    let checkpoints = if opts.learn {
        opts.eval.checkpoints(opts.games)
    } else {
        Vec::new()
    };
    let checkpoint =
        |session: &Session, done: u32, rows: &mut Vec<EvalRow>| -> Result<f64, RunError> {
            if !checkpoints.contains(&done) {
                return Ok(0.0);
            }
            let t0 = Instant::now();
            bar.set_message(format!("evaluating the tables of game {done}"));
            let games = opts.eval.games_at(done, opts.games);
            for (team, p) in session.policies().pairs() {
                let Some(p) = p else { continue };
                for &opponent in &opts.eval.opponents {
                    rows.push(evaluate(c, team, p, opponent, done, games, &opts.eval)?);
                }
            }
            Ok(t0.elapsed().as_secs_f64())
        };
    if first == 0 {
        eval_seconds += checkpoint(&session, 0, &mut eval_rows)?;
    }
    for g in first..opts.games {
        let recording = opts.record.wants(g, opts.games);
        let started = session
            .policies()
            .each_ref()
            .map(|p| p.as_ref().map(|p| p.games_trained));
        // A sparring game of training: a stand-in plays one side (config `sparring`).
        if opts.learn {
            for (team, stand_in) in c.stand_ins(g).pairs() {
                session
                    .stand_in(team, *stand_in)
                    .map_err(RunError::Invalid)?;
            }
        }
        if recording {
            session.start_recording();
        }
        let report = session.play_game();
        if recording {
            let frames = session.stop_recording();
            save_replay(opts, &session, g, frames, &started)?;
        }
        for (acc, s) in totals.0.iter_mut().zip(report.stats.teams.iter()) {
            acc.add(s);
        }
        collisions_all += report.stats.collisions_all;
        cycles += u64::from(report.cycles);
        games.push(report);
        let done = g + 1;
        if done % opts.block == 0 || done == opts.games {
            let from = ((done - 1) / opts.block * opts.block) as usize;
            curve.push(curve_row(curve.len() as u32 + 1, done, &games[from..]));
        }
        let secs = start.elapsed().as_secs_f64().max(1e-9);
        bar.set_message(format!(
            "goals blue {} : {} yellow  {:.0} cycles/s",
            totals[Team::Blue].goals,
            totals[Team::Yellow].goals,
            cycles as f64 / secs
        ));
        eval_seconds += checkpoint(&session, done, &mut eval_rows)?;
        bar.inc(1);
        on_game();
        let interrupted = INTERRUPTED.load(Ordering::SeqCst);
        if interrupted && !opts.learn {
            bar.abandon();
            return Err(RunError::Invalid(format!(
                "interrupted after game {done}; an eval run keeps no checkpoint"
            )));
        }
        let due = opts.checkpoint_every > 0 && done % opts.checkpoint_every == 0;
        if opts.learn && done < opts.games && (interrupted || due) {
            let k = Checkpoint {
                format: CHECKPOINT_FORMAT.into(),
                version: CHECKPOINT_VERSION,
                config: c.clone(),
                games: opts.games,
                block: opts.block,
                eval: opts.eval.clone(),
                done,
                between: session.between().expect("a game just ended"),
                policies: session
                    .policies()
                    .each_ref()
                    .map(|p| p.as_ref().map(|p| p.to_json(&c.state))),
                reports: games.clone(),
                curve: curve.clone(),
                eval_rows: eval_rows.clone(),
                wall_seconds: wall_before + start.elapsed().as_secs_f64(),
                eval_seconds,
            };
            let json = serde_json::to_vec(&k).expect("a checkpoint always serializes");
            write_atomic(&opts.out.join(CHECKPOINT_FILE), &json)?;
            if interrupted {
                bar.abandon();
                return Err(RunError::Interrupted {
                    out: opts.out.clone(),
                    done,
                });
            }
        }
    }
    bar.finish_and_clear();
    let wall_seconds = wall_before + start.elapsed().as_secs_f64();
    let policies = session.policies().clone();
    let states = policies
        .each_ref()
        .map(|p| p.as_ref().map_or(0, TeamPolicy::states_visited));
    let summary = Summary {
        mode: if opts.learn {
            RunMode::Train
        } else {
            RunMode::Eval
        },
        blue: team_summary(c, Team::Blue, &totals[Team::Blue], states[Team::Blue]),
        yellow: team_summary(c, Team::Yellow, &totals[Team::Yellow], states[Team::Yellow]),
        collisions_all,
        games: opts.games,
        cycles,
        wall_seconds,
        cycles_per_second: cycles as f64 / wall_seconds.max(1e-9),
        seed: c.seed,
        eval: if checkpoints_on(opts) {
            opts.eval.clone()
        } else {
            EvalOptions::off()
        },
        eval_seconds,
        config: c.clone(),
    };
    Ok(RunResult {
        summary,
        curve,
        games,
        policies,
        eval: eval_rows,
    })
}

/// Whether `opts` evaluates checkpoints.
fn checkpoints_on(opts: &RunOptions) -> bool {
    opts.learn && !opts.eval.checkpoints(opts.games).is_empty()
}

/// Plays `games` frozen, greedy games of `policy` (on `team`'s side of `config`) against
/// the reference `opponent`, on the evaluation seed and cycles of `e`, and sums them into an
/// [`EvalRow`]. The games are the same sequence at every checkpoint, so a checkpoint with
/// more games plays the others' first.
pub fn evaluate(
    config: &SimConfig,
    team: Team,
    policy: &TeamPolicy,
    opponent: TeamKind,
    games_trained: u32,
    games: u32,
    e: &EvalOptions,
) -> Result<EvalRow, RunError> {
    let mut c = config.clone();
    c.seed = e.seed;
    c.cycles_per_game = e.cycles;
    c.team_mut(team.opponent()).kind = opponent;
    c.team_mut(team.opponent()).size = config.team(team).size;
    // The opponent keeps the fresh (untrained) tables a session starts with.
    let mut policies = PerTeam::new(None, None);
    policies[team] = Some(policy.clone());
    let mut session = Session::new(c, policies, Learning::frozen())?;
    let mut own = TeamStats::default();
    let mut against = 0;
    let mut cycles = 0;
    for _ in 0..games {
        let r = session.play_game();
        own.add(&r.stats.teams[team]);
        against += r.stats.teams[team.opponent()].goals;
        cycles += u64::from(r.cycles);
    }
    Ok(EvalRow {
        games_trained,
        team,
        kind: config.team(team).kind,
        opponent,
        games,
        cycles,
        goals_for: own.goals,
        goals_against: against,
        goal_diff_per_game: (f64::from(own.goals) - f64::from(against)) / f64::from(games.max(1)),
        shots: own.shots,
        shots_scored: own.shots_scored,
        passes: own.passes,
        passes_completed: own.passes_completed,
        collisions_own: own.collisions_own,
        kicks: own.kicks,
    })
}

/// Plays the games of `opts` and writes the run folder.
pub fn run(opts: &RunOptions) -> Result<RunResult, RunError> {
    run_with_progress(opts, progress_bar(opts), &mut || {})
}

/// [`run`], drawing its progress on `bar` (its length and style are the caller's) and calling
/// `on_game` after each game: how `experiment` shows many runs at once.
pub fn run_with_progress(
    opts: &RunOptions,
    bar: ProgressBar,
    on_game: &mut dyn FnMut(),
) -> Result<RunResult, RunError> {
    // Check everything that can fail before the first file is touched.
    let adopted = match opts.resume {
        Resume::No => None,
        Resume::Adopt => Some(read_checkpoint(opts)?),
        Resume::IfSame => read_checkpoint(opts).ok().filter(|(o, _, _)| {
            o.config == opts.config
                && o.games == opts.games
                && o.block == opts.block
                && o.eval == opts.eval
                && opts.learn
        }),
    };
    let (opts, loaded, resume) = match adopted {
        Some((o, loaded, k)) => (o, loaded, Some(k)),
        None => {
            let loaded = prepare(opts)?;
            claim_out(&opts.out, opts.force)?;
            (opts.clone(), loaded, None)
        }
    };
    let opts = &opts;
    let result = play(opts, loaded, resume, &bar, on_game)?;
    let mut csv_out = csv::Writer::from_writer(Vec::new());
    for row in &result.curve {
        csv_out
            .serialize(row)
            .map_err(|e| RunError::Invalid(format!("curve.csv: {e}")))?;
    }
    let csv_bytes = csv_out
        .into_inner()
        .map_err(|e| RunError::Invalid(format!("curve.csv: {e}")))?;
    write_atomic(&opts.out.join(CURVE_FILE), &csv_bytes)?;
    if !result.eval.is_empty() {
        let mut out = csv::Writer::from_writer(Vec::new());
        for row in &result.eval {
            out.serialize(row)
                .map_err(|e| RunError::Invalid(format!("eval.csv: {e}")))?;
        }
        let bytes = out
            .into_inner()
            .map_err(|e| RunError::Invalid(format!("eval.csv: {e}")))?;
        write_atomic(&opts.out.join(EVAL_FILE), &bytes)?;
    }
    if opts.learn {
        for (team, p) in result.policies.pairs() {
            if let Some(p) = p {
                let path = opts.out.join(policy_file_name(team));
                write_atomic(&path, p.to_json(&opts.config.state).as_bytes())?;
            }
        }
    }
    let json = serde_json::to_string_pretty(&result.summary).expect("a summary always serializes");
    write_atomic(&opts.out.join(SUMMARY_FILE), json.as_bytes())?;
    // The run is finished: its checkpoint says nothing more.
    let k = opts.out.join(CHECKPOINT_FILE);
    if k.exists() {
        fs::remove_file(&k).map_err(FileError::of("cannot remove", &k))?;
    }
    Ok(result)
}

/// Reads the checkpoint in `opts.out`: the run's own options (with `opts`' progress and
/// checkpoint interval), its tables, and where it stands.
fn read_checkpoint(
    opts: &RunOptions,
) -> Result<(RunOptions, PerTeam<Option<TeamPolicy>>, Checkpoint), RunError> {
    let path = opts.out.join(CHECKPOINT_FILE);
    if opts.out.join(SUMMARY_FILE).exists() {
        return Err(RunError::Invalid(format!(
            "{} holds a finished run (summary.json); there is nothing to resume",
            opts.out.display()
        )));
    }
    let text = crate::files::read_text(&path)?;
    let bad = |why: String| RunError::Invalid(format!("{}: {why}", path.display()));
    let invalid = |e: serde_json::Error| bad(format!("not a valid checkpoint: {e}"));
    // Read once as JSON: the fields a checkpoint was written with tell its build (below).
    let written: serde_json::Value = serde_json::from_str(&text).map_err(invalid)?;
    // Every build writes `rule.keeper_in_goal`; a checkpoint without it comes from a build
    // before docs/ABLATIONS.md round 36, whose Search drove to the kick-off spots whatever
    // `rule.home_follows_ball` said (and kept the keeper in goal, which the missing field
    // reads as). It continues with the homes it played, so it resumes to its own bits.
    let before_homes = written.pointer("/config/rule/keeper_in_goal").is_none();
    let mut k: Checkpoint = serde_json::from_value(written).map_err(invalid)?;
    if k.format != CHECKPOINT_FORMAT || k.version != CHECKPOINT_VERSION {
        return Err(bad(format!(
            "format {} version {}; this build reads {CHECKPOINT_FORMAT} version {CHECKPOINT_VERSION}",
            k.format, k.version
        )));
    }
    if k.done == 0 || k.done >= k.games || k.reports.len() != k.done as usize {
        return Err(bad(format!(
            "{} games done of {}, with {} reports",
            k.done,
            k.games,
            k.reports.len()
        )));
    }
    if before_homes {
        k.config.rule.home_follows_ball = 0.0;
    }
    let o = RunOptions {
        config: k.config.clone(),
        games: k.games,
        block: k.block,
        eval: k.eval.clone(),
        learn: true,
        load: PerTeam::new(None, None),
        resume: Resume::Adopt,
        ..opts.clone()
    };
    prepare(&o)?;
    let mut loaded = PerTeam::new(None, None);
    for (team, text) in k.policies.pairs() {
        if let Some(text) = text {
            loaded[team] = Some(
                crate::files::parse_policy(text, &o.config, team)
                    .map_err(|e| bad(format!("the {} tables: {e}", team.name())))?,
            );
        }
    }
    Ok((o, loaded, k))
}

//! The trainer and evaluator behind `aspl-soccer train` and `aspl-soccer eval`: play games on
//! the headless app, learn (or not), and write the run folder atomically.
//!
//! A run folder holds `curve.csv` (one row per block of games), `summary.json` (the totals,
//! documented in the README) and, for learning teams, `blue.policy.json` /
//! `yellow.policy.json`. Every file is written to a temporary name and renamed, so an
//! interrupted run never leaves a half-written file; a folder that already holds results is
//! refused unless `force` is set.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::logic::config::{ConfigError, SimConfig, TeamKind};
use crate::logic::pitch::Team;
use crate::logic::policy::{PolicyError, TeamPolicy};
use crate::sim::{GameReport, LearnControl, Policies, TeamStats, headless_app, play_game};

/// The files a finished run writes; any of them present means the folder holds results.
pub const RUN_FILES: [&str; 5] = [
    "curve.csv",
    "eval.csv",
    "summary.json",
    "blue.policy.json",
    "yellow.policy.json",
];

/// Frozen checkpoint evaluation (SPEC section 7): at game 0 and every `every` games of a
/// training run, each learning team's current tables are frozen and play `games` greedy
/// games against each reference opponent, on seeds of their own (`seed`, the same at every
/// checkpoint, so checkpoints differ only in the tables). The world's noise makes every one
/// of those games a different trial.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EvalOptions {
    /// Games between checkpoints; 0 turns the evaluation off.
    pub every: u32,
    /// Games per checkpoint and opponent.
    pub games: u32,
    /// Decision cycles per evaluation game.
    pub cycles: u32,
    /// Seed of the evaluation games: kept apart from training seeds, and the same at every
    /// checkpoint.
    pub seed: u64,
    /// The reference opponents: `scripted`, and `aspl` (an untrained ASPL team of the run's
    /// config: its rule ε with the neutral parameters).
    pub opponents: Vec<TeamKind>,
}

impl Default for EvalOptions {
    fn default() -> Self {
        EvalOptions {
            every: 100,
            games: 20,
            cycles: 600,
            seed: DEFAULT_EVAL_SEED,
            opponents: vec![TeamKind::Scripted, TeamKind::Aspl],
        }
    }
}

impl EvalOptions {
    /// No checkpoint evaluation.
    pub fn off() -> EvalOptions {
        EvalOptions {
            every: 0,
            ..EvalOptions::default()
        }
    }

    /// The checkpoints of a run of `games` games: 0, every `every` games, and the end.
    pub fn checkpoints(&self, games: u32) -> Vec<u32> {
        if self.every == 0 || self.games == 0 || self.opponents.is_empty() {
            return Vec::new();
        }
        let mut at: Vec<u32> = (0..=games).step_by(self.every as usize).collect();
        if at.last() != Some(&games) {
            at.push(games);
        }
        at
    }
}

/// The default seed of evaluation games, far from the small training seeds.
pub const DEFAULT_EVAL_SEED: u64 = 1_000_000;

/// One row of `eval.csv`: a learning team's frozen tables after `games_trained` games,
/// against one reference opponent, summed over the checkpoint's games.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EvalRow {
    /// Training games played before the checkpoint.
    pub games_trained: u32,
    /// The evaluated team's side.
    pub team: Team,
    /// The evaluated team's kind.
    pub kind: TeamKind,
    /// The reference opponent.
    pub opponent: TeamKind,
    /// Evaluation games played.
    pub games: u32,
    /// Decision cycles played.
    pub cycles: u64,
    /// Goals scored.
    pub goals_for: u32,
    /// Goals conceded.
    pub goals_against: u32,
    /// (goals for − goals against) / games.
    pub goal_diff_per_game: f64,
    /// Table 2 shots.
    pub shots: u32,
    /// Shots that scored.
    pub shots_scored: u32,
    /// Table 2 passes.
    pub passes: u32,
    /// Passes completed.
    pub passes_completed: u32,
    /// Own-team collision episodes.
    pub collisions_own: u32,
    /// Kicks of any kind.
    pub kicks: u32,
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
    /// Policies to start from, per team.
    pub load: [Option<PathBuf>; 2],
    /// Learn (train) or play frozen, greedy policies (eval).
    pub learn: bool,
    /// Show a progress bar on stderr (it stays hidden when stderr is not a terminal).
    pub progress: bool,
    /// Frozen checkpoint evaluation while training (ignored by eval runs).
    pub eval: EvalOptions,
}

/// Why a run could not be done.
#[derive(Debug, Error)]
pub enum RunError {
    /// The config is invalid.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A policy file could not be used.
    #[error("cannot load {path}: {source}")]
    Policy {
        /// The file.
        path: PathBuf,
        /// Why.
        source: PolicyError,
    },
    /// A file could not be read or written.
    #[error("{action} {path}: {source}")]
    Io {
        /// What was being done.
        action: &'static str,
        /// The file or folder.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// The run folder already holds results.
    #[error("{0} already holds results ({1}); choose another --out or pass --force to overwrite")]
    OutExists(PathBuf, String),
    /// Something else about the request is wrong.
    #[error("{0}")]
    Invalid(String),
}

/// One row of `curve.csv`. Success rates are fractions of the attempts in the block, empty
/// when the block had none.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CurveRow {
    /// Block number, from 1.
    pub block: u32,
    /// Games played up to the end of the block.
    pub games: u32,
    /// Blue goals in the block.
    pub blue_goals: u32,
    /// Yellow goals in the block.
    pub yellow_goals: u32,
    /// Blue shots that scored / blue shots.
    pub blue_shot_success: Option<f64>,
    /// Yellow shots that scored / yellow shots.
    pub yellow_shot_success: Option<f64>,
    /// Blue passes completed / blue passes.
    pub blue_pass_success: Option<f64>,
    /// Yellow passes completed / yellow passes.
    pub yellow_pass_success: Option<f64>,
    /// Collisions between two blue robots.
    pub blue_collisions: u32,
    /// Collisions between two yellow robots.
    pub yellow_collisions: u32,
    /// Blue shots in the block.
    pub blue_shots: u32,
    /// Yellow shots in the block.
    pub yellow_shots: u32,
    /// Blue passes in the block.
    pub blue_passes: u32,
    /// Yellow passes in the block.
    pub yellow_passes: u32,
    /// All robot-robot collisions in the block.
    pub collisions_all: u32,
    /// States visited by the blue tables at the end of the block.
    pub blue_states_visited: usize,
    /// States visited by the yellow tables at the end of the block.
    pub yellow_states_visited: usize,
}

/// A team's totals in `summary.json`: its kind and size, the counters of [`TeamStats`]
/// (goals, shots, shots_scored, passes, passes_completed, collisions_own, levels) and the
/// states its tables visited.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TeamSummary {
    /// Team kind.
    pub kind: TeamKind,
    /// Robots.
    pub size: usize,
    /// The counters, summed over the run.
    #[serde(flatten)]
    pub stats: TeamStats,
    /// States visited by the team's tables at the end (0 for kinds without tables).
    pub states_visited: usize,
}

/// The whole of `summary.json`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    /// "train" or "eval".
    pub mode: &'static str,
    /// Blue totals.
    pub blue: TeamSummary,
    /// Yellow totals.
    pub yellow: TeamSummary,
    /// All robot-robot collisions.
    pub collisions_all: u32,
    /// Games played.
    pub games: u32,
    /// Decision cycles simulated.
    pub cycles: u64,
    /// Wall-clock seconds of the run (the one field that differs between identical runs).
    pub wall_seconds: f64,
    /// Decision cycles per wall-clock second.
    pub cycles_per_second: f64,
    /// The seed.
    pub seed: u64,
    /// The checkpoint evaluation (train only; `every` 0 when off).
    pub eval: EvalOptions,
    /// Wall-clock seconds spent in checkpoint evaluation (included in `wall_seconds`).
    pub eval_seconds: f64,
    /// The full config used.
    pub config: SimConfig,
}

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename, so
/// readers see either the old file or the whole new one.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), RunError> {
    let io = |action, source| RunError::Io {
        action,
        path: path.to_path_buf(),
        source,
    };
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("out");
    let tmp = path.with_file_name(format!(".{name}.tmp-{}", std::process::id()));
    {
        // Closed at the end of the block, before the rename.
        let mut f = fs::File::create(&tmp).map_err(|e| io("cannot create", e))?;
        f.write_all(bytes).map_err(|e| io("cannot write", e))?;
        f.sync_all().map_err(|e| io("cannot sync", e))?;
    }
    fs::rename(&tmp, path).map_err(|e| io("cannot rename into", e))
}

fn rate(num: u32, den: u32) -> Option<f64> {
    (den > 0).then(|| f64::from(num) / f64::from(den))
}

/// The row of `curve.csv` for one block of games (`games`: played up to its end).
pub fn curve_row(block: u32, games: u32, reports: &[GameReport]) -> CurveRow {
    let mut t = [TeamStats::default(), TeamStats::default()];
    let mut all = 0;
    for r in reports {
        for (acc, s) in t.iter_mut().zip(&r.stats.teams) {
            acc.add(s);
        }
        all += r.stats.collisions_all;
    }
    let last = reports.last().map_or([0, 0], |r| r.states_visited);
    let [b, y] = &t;
    CurveRow {
        block,
        games,
        blue_goals: b.goals,
        yellow_goals: y.goals,
        blue_shot_success: rate(b.shots_scored, b.shots),
        yellow_shot_success: rate(y.shots_scored, y.shots),
        blue_pass_success: rate(b.passes_completed, b.passes),
        yellow_pass_success: rate(y.passes_completed, y.passes),
        blue_collisions: b.collisions_own,
        yellow_collisions: y.collisions_own,
        blue_shots: b.shots,
        yellow_shots: y.shots,
        blue_passes: b.passes,
        yellow_passes: y.passes,
        collisions_all: all,
        blue_states_visited: last[0],
        yellow_states_visited: last[1],
    }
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
    pub policies: [Option<TeamPolicy>; 2],
    /// The rows written to `eval.csv` (empty without checkpoint evaluation).
    pub eval: Vec<EvalRow>,
}

/// Checks the request and loads the starting policies; touches no file.
fn prepare(opts: &RunOptions) -> Result<[Option<TeamPolicy>; 2], RunError> {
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
    let mut loaded = [None, None];
    for team in Team::BOTH {
        let t = c.team(team);
        if t.kind == TeamKind::Human {
            return Err(RunError::Invalid(format!(
                "{} is `human`, which needs the desktop app; headless runs take aspl, q, scripted or random",
                team.name()
            )));
        }
        let Some(path) = &opts.load[team.index()] else {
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
        let text = fs::read_to_string(path).map_err(|source| RunError::Io {
            action: "cannot read",
            path: path.clone(),
            source,
        })?;
        let p = TeamPolicy::from_json(&text, t.kind, t.size, &c.state, &c.learning).map_err(
            |source| RunError::Policy {
                path: path.clone(),
                source,
            },
        )?;
        loaded[team.index()] = Some(p);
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
    fs::create_dir_all(out).map_err(|source| RunError::Io {
        action: "cannot create",
        path: out.to_path_buf(),
        source,
    })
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
    play(opts, loaded, &progress_bar(opts), &mut || {})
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
    loaded: [Option<TeamPolicy>; 2],
    bar: &ProgressBar,
    on_game: &mut dyn FnMut(),
) -> Result<RunResult, RunError> {
    let c = &opts.config;
    let mut app = headless_app(c.clone())?;
    {
        let world = app.world_mut();
        let mut policies = world.resource_mut::<Policies>();
        for (slot, p) in policies.0.iter_mut().zip(loaded) {
            if p.is_some() {
                *slot = p;
            }
        }
        let mut control = world.resource_mut::<LearnControl>();
        control.total_games = opts.games;
        control.learning = Team::BOTH.map(|t| opts.learn && c.team(t).kind.learns());
    }
    let start = Instant::now();
    let mut games = Vec::with_capacity(opts.games as usize);
    let mut curve = Vec::new();
    let mut totals = [TeamStats::default(), TeamStats::default()];
    let mut collisions_all = 0;
    let mut cycles = 0u64;
    let checkpoints = if opts.learn {
        opts.eval.checkpoints(opts.games)
    } else {
        Vec::new()
    };
    let mut eval_rows = Vec::new();
    let mut eval_seconds = 0.0;
    let mut checkpoint =
        |app: &bevy::app::App, done: u32, rows: &mut Vec<EvalRow>| -> Result<(), RunError> {
            if !checkpoints.contains(&done) {
                return Ok(());
            }
            let t0 = Instant::now();
            bar.set_message(format!("evaluating the tables of game {done}"));
            let policies = &app.world().resource::<Policies>().0;
            for team in Team::BOTH {
                let Some(p) = &policies[team.index()] else {
                    continue;
                };
                for &opponent in &opts.eval.opponents {
                    rows.push(evaluate(c, team, p, opponent, done, &opts.eval)?);
                }
            }
            eval_seconds += t0.elapsed().as_secs_f64();
            Ok(())
        };
    checkpoint(&app, 0, &mut eval_rows)?;
    for g in 0..opts.games {
        let report = play_game(&mut app);
        for (acc, s) in totals.iter_mut().zip(&report.stats.teams) {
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
            totals[0].goals,
            totals[1].goals,
            cycles as f64 / secs
        ));
        checkpoint(&app, done, &mut eval_rows)?;
        bar.inc(1);
        on_game();
    }
    bar.finish_and_clear();
    let wall_seconds = start.elapsed().as_secs_f64();
    let policies = app.world().resource::<Policies>().0.clone();
    let states = [0, 1].map(|i| policies[i].as_ref().map_or(0, TeamPolicy::states_visited));
    let summary = Summary {
        mode: if opts.learn { "train" } else { "eval" },
        blue: team_summary(c, Team::Blue, &totals[0], states[0]),
        yellow: team_summary(c, Team::Yellow, &totals[1], states[1]),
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

/// Plays `e.games` frozen, greedy games of `policy` (on `team`'s side of `config`) against
/// the reference `opponent`, on the evaluation seed, and sums them into an [`EvalRow`].
pub fn evaluate(
    config: &SimConfig,
    team: Team,
    policy: &TeamPolicy,
    opponent: TeamKind,
    games_trained: u32,
    e: &EvalOptions,
) -> Result<EvalRow, RunError> {
    let mut c = config.clone();
    c.seed = e.seed;
    c.cycles_per_game = e.cycles;
    c.team_mut(team.opponent()).kind = opponent;
    c.team_mut(team.opponent()).size = config.team(team).size;
    let mut app = headless_app(c)?;
    {
        let world = app.world_mut();
        // The opponent keeps the fresh (untrained) tables the app starts with.
        world.resource_mut::<Policies>().0[team.index()] = Some(policy.clone());
        world.resource_mut::<LearnControl>().learning = [false, false];
    }
    let mut own = TeamStats::default();
    let mut against = 0;
    let mut cycles = 0;
    for _ in 0..e.games {
        let r = play_game(&mut app);
        own.add(&r.stats.teams[team.index()]);
        against += r.stats.teams[team.opponent().index()].goals;
        cycles += u64::from(r.cycles);
    }
    Ok(EvalRow {
        games_trained,
        team,
        kind: config.team(team).kind,
        opponent,
        games: e.games,
        cycles,
        goals_for: own.goals,
        goals_against: against,
        goal_diff_per_game: (f64::from(own.goals) - f64::from(against)) / f64::from(e.games.max(1)),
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
    let loaded = prepare(opts)?;
    claim_out(&opts.out, opts.force)?;
    let result = play(opts, loaded, &bar, on_game)?;
    let mut csv_out = csv::Writer::from_writer(Vec::new());
    for row in &result.curve {
        csv_out
            .serialize(row)
            .map_err(|e| RunError::Invalid(format!("curve.csv: {e}")))?;
    }
    let csv_bytes = csv_out
        .into_inner()
        .map_err(|e| RunError::Invalid(format!("curve.csv: {e}")))?;
    write_atomic(&opts.out.join("curve.csv"), &csv_bytes)?;
    if !result.eval.is_empty() {
        let mut out = csv::Writer::from_writer(Vec::new());
        for row in &result.eval {
            out.serialize(row)
                .map_err(|e| RunError::Invalid(format!("eval.csv: {e}")))?;
        }
        let bytes = out
            .into_inner()
            .map_err(|e| RunError::Invalid(format!("eval.csv: {e}")))?;
        write_atomic(&opts.out.join("eval.csv"), &bytes)?;
    }
    if opts.learn {
        for team in Team::BOTH {
            if let Some(p) = &result.policies[team.index()] {
                let path = opts.out.join(format!("{}.policy.json", team.name()));
                write_atomic(&path, p.to_json(&opts.config.state).as_bytes())?;
            }
        }
    }
    let json = serde_json::to_string_pretty(&result.summary).expect("a summary always serializes");
    write_atomic(&opts.out.join("summary.json"), json.as_bytes())?;
    Ok(result)
}

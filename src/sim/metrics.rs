//! What a match counts and what a run reports: the per-game counters ([`TeamStats`],
//! [`GameStats`], [`GameReport`]), the rows of `curve.csv` ([`CurveRow`]) and `eval.csv`
//! ([`EvalRow`]), and `summary.json` ([`Summary`]): the one type the trainer writes and the
//! experiment reads back.

use bevy::prelude::Resource;
use serde::{Deserialize, Serialize};

use crate::logic::aspl::LEVELS;
use crate::logic::config::{SimConfig, TeamKind};
use crate::logic::pitch::Team;
use crate::logic::team::PerTeam;

/// What a run did: learn, or play frozen policies.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum RunMode {
    /// `aspl-soccer train`.
    Train,
    /// `aspl-soccer eval`.
    Eval,
}

/// Counters of one team in one game (or summed over many).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TeamStats {
    /// Goals scored.
    pub goals: u32,
    /// Kicks of any kind (absent in summaries made before Table 2's attempts).
    #[serde(default)]
    pub kicks: u32,
    /// Shots (Table 2): kicks from the shooting zone at the goal mouth, fast enough to reach
    /// the line, one per possession ([`crate::logic::attempts`]).
    pub shots: u32,
    /// Shots that scored within the shot window with no opponent touch.
    pub shots_scored: u32,
    /// Passes (Table 2): kicks along a line near a teammate 0.25 to 1.5 m away.
    pub passes: u32,
    /// Passes whose receiver was the next to touch the ball, within the pass window.
    pub passes_completed: u32,
    /// Contact episodes between two robots of this team.
    pub collisions_own: u32,
    /// Decisions taken at each level (index = level number − 1).
    pub levels: [u64; LEVELS],
}

impl TeamStats {
    /// Adds `other` into `self`.
    pub fn add(&mut self, other: &TeamStats) {
        self.goals += other.goals;
        self.kicks += other.kicks;
        self.shots += other.shots;
        self.shots_scored += other.shots_scored;
        self.passes += other.passes;
        self.passes_completed += other.passes_completed;
        self.collisions_own += other.collisions_own;
        for (a, b) in self.levels.iter_mut().zip(other.levels) {
            *a += b;
        }
    }

    /// Takes `other` (counted earlier, so at most `self`) out of `self`.
    pub fn sub(&mut self, other: &TeamStats) {
        self.goals -= other.goals;
        self.kicks -= other.kicks;
        self.shots -= other.shots;
        self.shots_scored -= other.shots_scored;
        self.passes -= other.passes;
        self.passes_completed -= other.passes_completed;
        self.collisions_own -= other.collisions_own;
        for (a, b) in self.levels.iter_mut().zip(other.levels) {
            *a -= b;
        }
    }
}

/// Counters of the current game.
#[derive(Resource, Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GameStats {
    /// Per team, indexed by [`Team::index`].
    pub teams: PerTeam<TeamStats>,
    /// Robot-robot contact episodes, both teams and across teams.
    pub collisions_all: u32,
}

/// The report of one finished game.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GameReport {
    /// 0-based index of the game in the match.
    pub game: u32,
    /// Decision cycles played.
    pub cycles: u32,
    /// The game's counters.
    pub stats: GameStats,
    /// States visited by each team's tables at the end of the game (0 if it has none).
    pub states_visited: PerTeam<usize>,
}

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
    /// Games per opponent at the two checkpoints a learning gain is read from, game 0 and
    /// the end of training; 0: `games`, as at every other checkpoint. The gain is the
    /// difference of two such measures, so these two decide how far it can be told from
    /// noise (README, "Measuring learning").
    #[serde(default, skip_serializing_if = "crate::logic::config::is_zero")]
    pub ends_games: u32,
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
            ends_games: 0,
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

    /// Games per opponent at `checkpoint` of a run of `total` games: `ends_games` (if set)
    /// at game 0 and at the end, `games` at the others.
    pub fn games_at(&self, checkpoint: u32, total: u32) -> u32 {
        if self.ends_games > 0 && (checkpoint == 0 || checkpoint == total) {
            self.ends_games
        } else {
            self.games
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
    /// Blue shots that scored (absent in files made before the counts were written).
    #[serde(default)]
    pub blue_shots_scored: Option<u32>,
    /// Yellow shots that scored.
    #[serde(default)]
    pub yellow_shots_scored: Option<u32>,
    /// Blue passes completed.
    #[serde(default)]
    pub blue_passes_completed: Option<u32>,
    /// Yellow passes completed.
    #[serde(default)]
    pub yellow_passes_completed: Option<u32>,
}

/// One team's figures in a [`CurveRow`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurveTeam {
    /// Goals.
    pub goals: u32,
    /// Shots.
    pub shots: u32,
    /// Shots that scored.
    pub shots_scored: u32,
    /// Passes.
    pub passes: u32,
    /// Passes completed.
    pub passes_completed: u32,
    /// Own-team collision episodes.
    pub collisions: u32,
}

impl CurveRow {
    /// `team`'s figures. Files made before the counts were written give them back from the
    /// success fractions.
    pub fn team(&self, team: Team) -> CurveTeam {
        let count = |n: Option<u32>, rate: Option<f64>, of: u32| {
            n.unwrap_or_else(|| (rate.unwrap_or(0.0) * f64::from(of)).round() as u32)
        };
        match team {
            Team::Blue => CurveTeam {
                goals: self.blue_goals,
                shots: self.blue_shots,
                shots_scored: count(
                    self.blue_shots_scored,
                    self.blue_shot_success,
                    self.blue_shots,
                ),
                passes: self.blue_passes,
                passes_completed: count(
                    self.blue_passes_completed,
                    self.blue_pass_success,
                    self.blue_passes,
                ),
                collisions: self.blue_collisions,
            },
            Team::Yellow => CurveTeam {
                goals: self.yellow_goals,
                shots: self.yellow_shots,
                shots_scored: count(
                    self.yellow_shots_scored,
                    self.yellow_shot_success,
                    self.yellow_shots,
                ),
                passes: self.yellow_passes,
                passes_completed: count(
                    self.yellow_passes_completed,
                    self.yellow_pass_success,
                    self.yellow_passes,
                ),
                collisions: self.yellow_collisions,
            },
        }
    }
}

/// A team's totals in `summary.json`: its kind and size, the counters of [`TeamStats`]
/// (goals, shots, shots_scored, passes, passes_completed, collisions_own, levels) and the
/// states its tables visited.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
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
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// Training or frozen evaluation.
    pub mode: RunMode,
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
    /// The checkpoint evaluation (train only; `every` 0 when off, and in summaries made
    /// before it existed).
    #[serde(default = "EvalOptions::off")]
    pub eval: EvalOptions,
    /// Wall-clock seconds spent in checkpoint evaluation (included in `wall_seconds`).
    #[serde(default)]
    pub eval_seconds: f64,
    /// The full config used.
    pub config: SimConfig,
}

fn rate(num: u32, den: u32) -> Option<f64> {
    (den > 0).then(|| f64::from(num) / f64::from(den))
}

/// The row of `curve.csv` for one block of games (`games`: played up to its end).
pub fn curve_row(block: u32, games: u32, reports: &[GameReport]) -> CurveRow {
    let mut t = PerTeam::<TeamStats>::default();
    let mut all = 0;
    for r in reports {
        for (acc, s) in t.0.iter_mut().zip(r.stats.teams.iter()) {
            acc.add(s);
        }
        all += r.stats.collisions_all;
    }
    let last = reports
        .last()
        .map_or(PerTeam::default(), |r| r.states_visited);
    let [b, y] = &t.0;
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
        blue_states_visited: last[Team::Blue],
        yellow_states_visited: last[Team::Yellow],
        blue_shots_scored: Some(b.shots_scored),
        yellow_shots_scored: Some(y.shots_scored),
        blue_passes_completed: Some(b.passes_completed),
        yellow_passes_completed: Some(y.passes_completed),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn report(shots: u32, scored: u32, passes: u32, completed: u32) -> GameReport {
        let t = TeamStats {
            goals: scored,
            shots,
            shots_scored: scored,
            passes,
            passes_completed: completed,
            ..TeamStats::default()
        };
        GameReport {
            game: 0,
            cycles: 10,
            stats: GameStats {
                teams: PerTeam::new(t, TeamStats::default()),
                collisions_all: 0,
            },
            states_visited: PerTeam::default(),
        }
    }

    #[test]
    fn curve_rows_keep_counts_and_old_rows_give_them_back() {
        let row = curve_row(1, 2, &[report(3, 1, 7, 2), report(4, 2, 0, 0)]);
        let blue = row.team(Team::Blue);
        assert_eq!((blue.shots, blue.shots_scored), (7, 3));
        assert_eq!((blue.passes, blue.passes_completed), (7, 2));
        assert_eq!(row.blue_shot_success, Some(3.0 / 7.0));
        assert_eq!(row.team(Team::Yellow).shots_scored, 0);
        // A row of a file made before the counts: from the fractions.
        let old = CurveRow {
            blue_shots_scored: None,
            blue_passes_completed: None,
            ..row
        };
        assert_eq!(old.team(Team::Blue), blue);
    }

    #[test]
    fn summaries_read_back_what_the_trainer_writes() {
        let json = r#"{"mode":"eval","games":1}"#;
        assert!(
            serde_json::from_str::<Summary>(json).is_err(),
            "fields are required"
        );
        assert_eq!(serde_json::to_string(&RunMode::Train).unwrap(), "\"train\"");
    }
}

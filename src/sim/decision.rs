//! The decision of each robot at the start of a cycle: potentials, the level from ε, and the
//! action inside the level's subspace (or over all 200 actions for the pure-Q baseline).

use bevy::prelude::*;
use rand::RngExt;

use super::{
    AsplLevel, ChosenAction, ExternalAction, ExternalCommand, GameStats, LearnControl, Learner,
    MatchConfig, MatchPitch, MatchState, Perception, Policies, PotentialField, Robot, RobotRng,
    SimSystems,
};
use crate::logic::aspl::{ALL_ACTIONS, Level, SUBSPACE, action_index, rule_context, select_level};
use crate::logic::config::TeamKind;
use crate::logic::field::{ball_progress, potentials};
use crate::logic::policy::row_of;
use crate::logic::qlearning::{
    AsplTable, History, HistoryEntry, Pessimism, QTable, backed_off_values, beta_at,
    boltzmann_sample, greedy_backed_off, greedy_tried,
};
use rand::rngs::ChaCha8Rng;

pub(super) fn plugin(app: &mut App) {
    // Each step feeds the next: potentials need the perception, the level needs the
    // potentials, the choice needs the level.
    app.add_systems(
        FixedUpdate,
        update_potentials.in_set(SimSystems::Potentials),
    );
    app.add_systems(FixedUpdate, select_levels.in_set(SimSystems::Level));
    app.add_systems(FixedUpdate, choose_actions.in_set(SimSystems::Choose));
}

/// The action of one robot in table row `row`: while it learns, a Boltzmann draw recorded
/// in its history (entry `(row, u, v(row))`, equation 3); otherwise the greedy choice among
/// tried actions, or `None` when the row offers nothing (the caller's fallback applies).
///
/// A table made with `learning.level_backoff` (it keeps its levels' means) has both choices
/// read the row leaning on its level ([`backed_off_values`], [`greedy_backed_off`]); the
/// history's v is the row's own max either way.
fn choose_in_row(
    table: &QTable,
    row: usize,
    learning: bool,
    record_greedy: bool,
    beta: f32,
    pessimism: Pessimism,
    default: Option<usize>,
    at: DecisionAt,
    rng: &mut ChaCha8Rng,
    scratch: &mut Scratch,
    history: &mut History,
) -> Option<usize> {
    if !learning {
        let a = greedy_backed_off(table, row, default, pessimism);
        if record_greedy && let Some(u) = a {
            history.push(at.entry(table, row, u));
        }
        return a;
    }
    let u = if table.level_backoff().is_some() {
        backed_off_values(table, row, &mut scratch.values);
        boltzmann_sample(
            &scratch.values,
            beta,
            rng.random::<f32>(),
            &mut scratch.weights,
        )
    } else {
        boltzmann_sample(
            table.row(row),
            beta,
            rng.random::<f32>(),
            &mut scratch.weights,
        )
    };
    history.push(at.entry(table, row, u));
    Some(u)
}

/// A pure-Q robot's action under `learning.rule_levels`, as an index into all 200: the 25
/// actions of `level` in the 200 of `row`, a Boltzmann draw while it learns (recorded with v
/// the level's max), otherwise the greedy choice among the level's tried actions. Where it
/// has none, greedy play takes `untried` (an index into the level's 25: its neutral, with
/// `rule_levels_neutral`), or without one a uniform draw among them.
fn choose_in_level(
    table: &QTable,
    row: usize,
    level: Level,
    learning: bool,
    beta: f32,
    pessimism: Pessimism,
    untried: Option<usize>,
    at: DecisionAt,
    rng: &mut ChaCha8Rng,
    scratch: &mut Scratch,
    history: &mut History,
) -> usize {
    let lo = level.index() * SUBSPACE;
    let block = lo..lo + SUBSPACE;
    let q = &table.row(row)[block.clone()];
    if !learning {
        let a = greedy_tried(q, &table.counts(row)[block], None, pessimism)
            .or(untried)
            .unwrap_or_else(|| rng.random_range(0..SUBSPACE));
        return lo + a;
    }
    let u = lo + boltzmann_sample(q, beta, rng.random::<f32>(), &mut scratch.weights);
    // With row baselines the row holds advantages: v is b + the level's max A.
    let v = table.baseline(row).0 + q.iter().copied().fold(f32::NEG_INFINITY, f32::max);
    history.push(HistoryEntry {
        v,
        ..at.entry(table, row, u)
    });
    u
}

/// What a history entry records of the moment of a decision besides its row and action.
#[derive(Clone, Copy)]
struct DecisionAt {
    /// The ball's progress towards the opponents' goal.
    progress: f32,
    /// The ASPL level from ε; `None` for a pure-Q robot, whose level is its action's.
    level: Option<Level>,
    /// The decision cycle of the game.
    cycle: u32,
}

impl DecisionAt {
    fn entry(self, table: &QTable, row: usize, u: usize) -> HistoryEntry {
        let level = self
            .level
            .unwrap_or_else(|| Level::from_index(u / SUBSPACE));
        HistoryEntry {
            row: row as u32,
            action: u as u16,
            v: table.max(row),
            progress: self.progress,
            level: level.index() as u8,
            cycle: self.cycle,
        }
    }
}

/// Buffers the choice reuses between calls, so the hot path does not allocate.
#[derive(Default)]
struct Scratch {
    weights: Vec<f32>,
    values: Vec<f32>,
}

fn update_potentials(
    config: Res<MatchConfig>,
    pitch: Res<MatchPitch>,
    mut robots: Query<(&Perception, &mut PotentialField)>,
) {
    for (p, mut field) in &mut robots {
        let pot = potentials(p, &config.potentials);
        field.potentials = pot;
        field.context = rule_context(p, &pot, &pitch, &config.potentials, config.rule.press);
    }
}

fn select_levels(
    config: Res<MatchConfig>,
    mut robots: Query<(&Robot, &PotentialField, &mut AsplLevel)>,
) {
    for (robot, field, mut level) in &mut robots {
        // Only ASPL and external robots use ε, and pure Q under `learning.rule_levels`; the
        // others get their level from the action they choose (an external robot's may
        // override it).
        let kind = config.team(robot.id.team).kind;
        if kind == TeamKind::Aspl
            || config.is_external(robot.id)
            || (kind == TeamKind::Q && config.learning_for(kind).rule_levels)
        {
            level.0 = select_level(&field.context, &config.rule);
        }
    }
}

fn choose_actions(
    config: Res<MatchConfig>,
    pitch: Res<MatchPitch>,
    state: Res<MatchState>,
    control: Res<LearnControl>,
    policies: Res<Policies>,
    mut stats: ResMut<GameStats>,
    mut robots: Query<(
        &Robot,
        &Perception,
        &PotentialField,
        &mut AsplLevel,
        &mut ChosenAction,
        &mut Learner,
        &mut RobotRng,
        &ExternalCommand,
    )>,
    mut scratch: Local<Scratch>,
) {
    // Pure Q may learn by its own hyper-parameters (`q_learning`); the ASPL-only options
    // below are `learning`'s.
    let games = control.games_before.saturating_add(state.game);
    let beta = |kind| beta_at(config.learning_for(kind), games, control.total_games);
    let all_histories = config.learning.aspl_table == AsplTable::SharedAllHistories;
    let neutral = config.learning.neutral_by_level();
    let fixed = config.learning.fixed_by_level();
    for (robot, perception, field, mut level, mut chosen, mut learner, mut rng, external) in
        &mut robots
    {
        let team = robot.id.team;
        if config.is_external(robot.id) {
            // Decided outside, every cycle: no hold, no table, no history.
            let (lvl, action) = match external.0 {
                Some(ExternalAction::Subspace(a)) => (level.0, a),
                Some(ExternalAction::Level(l, a)) => (l, a),
                None | Some(ExternalAction::Raw { .. }) => (level.0, neutral[level.0.index()]),
            };
            level.0 = lvl;
            *chosen = ChosenAction {
                level: lvl,
                action,
                receiver: field.context.free_teammate.map(|(n, _)| n),
                state: config.state.encode_level(perception, &pitch, lvl),
                kicked: false,
                held: 0,
            };
            stats.teams[team].levels[lvl.index()] += 1;
            continue;
        }
        let kind = config.team(team).kind;
        let learn = config.learning_for(kind);
        let s = if kind == TeamKind::Aspl {
            config.state.encode_level(perception, &pitch, level.0)
        } else {
            config.state.encode(perception, &pitch)
        };
        // A learner's choice stands for up to `hold_cycles` cycles while the situation it
        // was made in lasts: an ASPL robot's level from ε, a pure-Q robot's state (its level
        // is part of its own choice, so it has no other situation to watch).
        let situation_lasts = match kind {
            TeamKind::Aspl => chosen.level == level.0,
            // Under `rule_levels` pure Q's choice is one of ε's level, so that must last too.
            TeamKind::Q if learn.rule_levels => chosen.state == s && chosen.level == level.0,
            _ => chosen.state == s,
        };
        if kind.learns() && chosen.held.saturating_add(1) < learn.hold_cycles && situation_lasts {
            chosen.held += 1;
            chosen.state = s;
            chosen.kicked = false;
            chosen.receiver = field.context.free_teammate.map(|(n, _)| n);
            level.0 = chosen.level;
            stats.teams[team].levels[chosen.level.index()] += 1;
            continue;
        }
        let policy = policies.0[team].as_ref();
        let learning = learner.learning && control.learning[team];
        let (lvl, action) = match kind {
            TeamKind::Aspl => {
                let Some(policy) = policy else { continue };
                let table = &policy.tables[policy.table_for(robot.id.number)];
                let row = row_of(kind, s, level.0).row;
                // Unseen states and actions fall back to the level's neutral parameters.
                let n = neutral[level.0.index()];
                // A knocked-out level (`learning.fixed_levels`) plays them always.
                let a = if fixed[level.0.index()] {
                    None
                } else {
                    choose_in_row(
                        table,
                        row,
                        learning,
                        all_histories && control.learning[team],
                        beta(kind),
                        learn.pessimism(),
                        Some(n),
                        DecisionAt {
                            progress: ball_progress(&perception.0),
                            level: Some(level.0),
                            cycle: state.cycle,
                        },
                        &mut rng.0,
                        &mut scratch,
                        &mut learner.history,
                    )
                }
                .unwrap_or(n);
                (level.0, a)
            }
            TeamKind::Q => {
                let Some(policy) = policy else { continue };
                let table = &policy.tables[0];
                let row = row_of(kind, s, level.0).row;
                let at = DecisionAt {
                    progress: ball_progress(&perception.0),
                    level: None,
                    cycle: state.cycle,
                };
                let u = if learn.rule_levels {
                    // ε's level, and only its 25 actions (`learning.rule_levels`).
                    let untried = learn
                        .rule_levels_neutral
                        .then(|| learn.neutral_by_level()[level.0.index()]);
                    choose_in_level(
                        table,
                        row,
                        level.0,
                        learning,
                        beta(kind),
                        learn.pessimism(),
                        untried,
                        at,
                        &mut rng.0,
                        &mut scratch,
                        &mut learner.history,
                    )
                } else {
                    // Unseen states pick uniformly at random (SPEC 6).
                    choose_in_row(
                        table,
                        row,
                        learning,
                        false,
                        beta(kind),
                        learn.pessimism(),
                        None,
                        at,
                        &mut rng.0,
                        &mut scratch,
                        &mut learner.history,
                    )
                    .unwrap_or_else(|| rng.random_range(0..ALL_ACTIONS))
                };
                (Level::from_index(u / SUBSPACE), u % SUBSPACE)
            }
            TeamKind::Scripted => (Level::KickToGoal, action_index(2, 4)),
            TeamKind::Random => {
                let u = rng.random_range(0..ALL_ACTIONS);
                (Level::from_index(u / SUBSPACE), u % SUBSPACE)
            }
            // The human's own robot is driven by `HumanCommand`; the others keep to their homes.
            TeamKind::Human => (Level::Search, action_index(2, 3)),
            // Every robot of an external team is decided above.
            TeamKind::External => continue,
        };
        level.0 = lvl;
        *chosen = ChosenAction {
            level: lvl,
            action,
            receiver: field.context.free_teammate.map(|(n, _)| n),
            state: s,
            kicked: false,
            held: 0,
        };
        stats.teams[team].levels[lvl.index()] += 1;
    }
}

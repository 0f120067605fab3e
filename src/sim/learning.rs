//! The trial-end backup (equations 4 and 5) for every robot in its learning phase, and the
//! game log written when a game ends.

use bevy::prelude::*;

use super::{
    GameLog, GameReport, GameStats, LearnControl, Learner, MatchConfig, MatchState, Policies,
    Robot, SimSystems, StepEvents,
};
use crate::logic::config::TeamKind;
use crate::logic::pitch::RobotId;
use crate::logic::qlearning::{AsplTable, backup};

pub(super) fn plugin(app: &mut App) {
    // The game is logged after the last backup, so its report counts the final states.
    app.add_systems(
        FixedUpdate,
        (learn_at_trial_end, log_finished_game)
            .chain()
            .in_set(SimSystems::Learn),
    );
}

fn learn_at_trial_end(
    config: Res<MatchConfig>,
    events: Res<StepEvents>,
    control: Res<LearnControl>,
    mut policies: ResMut<Policies>,
    mut robots: Query<(Entity, &Robot, &mut Learner)>,
    mut order: Local<Vec<(RobotId, Entity)>>,
) {
    let Some(end) = events.trial_end else { return };
    let all_histories = config.learning.aspl_table == AsplTable::SharedAllHistories;
    // Pure-Q robots share one table, so the order of their backups matters: canonical.
    order.clear();
    order.extend(robots.iter().map(|(e, r, _)| (r.id, e)));
    order.sort();
    for &(id, entity) in order.iter() {
        let Ok((_, _, mut learner)) = robots.get_mut(entity) else {
            continue;
        };
        let kind = config.team(id.team).kind;
        let feeds = learner.learning || (all_histories && kind == TeamKind::Aspl);
        if feeds
            && control.learning[id.team]
            && let Some(policy) = policies.0[id.team].as_mut()
        {
            let t = policy.table_for(id.number);
            backup(
                &mut policy.tables[t],
                &learner.history,
                end.reward(id.team),
                config.learning_for(kind),
            );
        }
        learner.history.clear();
    }
}

fn log_finished_game(
    state: Res<MatchState>,
    stats: Res<GameStats>,
    control: Res<LearnControl>,
    config: Res<MatchConfig>,
    mut policies: ResMut<Policies>,
    mut log: ResMut<GameLog>,
) {
    if !state.game_over {
        return;
    }
    for (team, p) in policies.0.pairs_mut() {
        // Tables that sat a game out behind a stand-in did not play it.
        if let Some(p) = p
            && control.learning[team]
            && config.0.team(team).kind.learns()
        {
            p.games_trained += 1;
        }
    }
    let states_visited = policies
        .0
        .each_ref()
        .map(|p| p.as_ref().map_or(0, |p| p.states_visited()));
    log.0.push(GameReport {
        game: state.game,
        cycles: state.cycle,
        stats: stats.clone(),
        states_visited,
    });
}

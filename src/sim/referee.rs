//! The referee: requests from the front end, game starts and kick-offs (in
//! [`SimSystems::Control`]), and after the physics step: touches and collisions from rapier's
//! contact events, goals, stuck and escaped balls, escaped robots, the decision clock, and
//! trial and game ends (in [`SimSystems::Referee`]).

use bevy::prelude::*;
use bevy_rapier2d::prelude::*;

use super::spawn::kickoff_heading;
use super::{
    Ball, BallTracker, ChosenAction, GameStats, LearnControl, Learner, MatchConfig, MatchPitch,
    MatchState, Robot, SimControl, SimSystems, StepEvents, TrialEnd,
};
use crate::logic::config::TeamKind;
use crate::logic::pitch::RobotId;

pub(super) fn plugin(app: &mut App) {
    // Requests and kick-offs first, so this step's decisions see the new positions.
    app.add_systems(FixedUpdate, apply_control.in_set(SimSystems::Control));
    // Contacts before goals: a touch in the same step as a goal still counts.
    app.add_systems(
        FixedUpdate,
        (read_contacts, call_the_game)
            .chain()
            .in_set(SimSystems::Referee),
    );
}

/// Records that robot `id` touched the ball at `step`, resolving an open shot or pass: any
/// other robot's touch ends it (a pass succeeds if that robot is a teammate); the kicker's
/// own touch ends it once a cycle has passed since the kick.
pub(super) fn register_touch(
    tracker: &mut BallTracker,
    stats: &mut GameStats,
    id: RobotId,
    step: u64,
    steps_per_cycle: u32,
) {
    tracker.cycles_untouched = 0;
    if let Some(p) = tracker.pending {
        if id != p.by {
            if p.pass && id.team == p.by.team {
                stats.teams[p.by.team.index()].passes_completed += 1;
            }
            tracker.pending = None;
        } else if step > p.step + u64::from(steps_per_cycle) {
            tracker.pending = None;
        }
    }
    tracker.last_touch = Some(id);
}

/// Which robots learn in game `game` (SPEC 6): an ASPL team's robots take turns, one per
/// phase of `phase_games` games, round robin; a pure-Q team learns all at once.
pub fn learns_in_game(
    kind: TeamKind,
    number: u8,
    team_size: usize,
    game: u32,
    phase_games: u32,
) -> bool {
    match kind {
        TeamKind::Aspl => {
            let turn = (game / phase_games.max(1)) as usize % team_size.max(1);
            usize::from(number) == turn + 1
        }
        TeamKind::Q => true,
        _ => false,
    }
}

fn apply_control(
    config: Res<MatchConfig>,
    mut control: ResMut<SimControl>,
    mut state: ResMut<MatchState>,
    mut events: ResMut<StepEvents>,
    mut tracker: ResMut<BallTracker>,
    mut stats: ResMut<GameStats>,
    learn: Res<LearnControl>,
    mut robots: Query<
        (
            &Robot,
            &mut Transform,
            &mut Velocity,
            &mut ExternalForce,
            &mut Learner,
            &mut ChosenAction,
        ),
        Without<Ball>,
    >,
    mut ball: Single<(&mut Transform, &mut Velocity), With<Ball>>,
) {
    events.trial_end = None;
    events.kicks.clear();
    events.collisions.clear();
    if !state.started || state.game_over || control.new_game {
        if state.started {
            state.game += 1;
        }
        let game = state.game;
        *state = MatchState {
            game,
            started: true,
            ..MatchState::default()
        };
        *stats = GameStats::default();
        *tracker = BallTracker::default();
        for (robot, .., mut learner, _) in &mut robots {
            let team = config.team(robot.id.team);
            learner.history.clear();
            learner.learning = learn.learning[robot.id.team.index()]
                && learns_in_game(
                    team.kind,
                    robot.id.number,
                    team.size,
                    game,
                    config.learning.phase_games,
                );
        }
        control.new_game = false;
        control.kick_off = true;
    }
    if control.kick_off {
        control.kick_off = false;
        for (robot, mut t, mut v, mut f, _, mut chosen) in &mut robots {
            *t = Transform::from_xyz(robot.home.x, robot.home.y, 0.0)
                .with_rotation(Quat::from_rotation_z(kickoff_heading(robot.id.team)));
            *v = Velocity::zero();
            f.force = Vec2::ZERO;
            *chosen = ChosenAction::default();
        }
        place_ball(&mut ball, Vec2::ZERO);
        tracker.pending = None;
        tracker.cycles_untouched = 0;
    }
    if let Some(at) = control.place_ball.take() {
        place_ball(&mut ball, at);
        tracker.pending = None;
        tracker.cycles_untouched = 0;
    }
    state.decision_step = state.step.is_multiple_of(u64::from(config.steps_per_cycle));
}

/// Puts the ball at `at`, at rest.
fn place_ball(ball: &mut (Mut<Transform>, Mut<Velocity>), at: Vec2) {
    ball.0.translation = at.extend(0.0);
    *ball.1 = Velocity::zero();
}

fn read_contacts(
    config: Res<MatchConfig>,
    state: Res<MatchState>,
    mut contacts: ResMut<Messages<CollisionEvent>>,
    mut tracker: ResMut<BallTracker>,
    mut stats: ResMut<GameStats>,
    mut events: ResMut<StepEvents>,
    robots: Query<(&Robot, &Transform)>,
    balls: Query<(), With<Ball>>,
) {
    // Drained here rather than read: the headless loop never runs Bevy's message update, and
    // the contacts of a step are only ever needed in that step.
    for ev in contacts.drain() {
        let CollisionEvent::Started(a, b, _) = ev else {
            continue;
        };
        match (robots.get(a), robots.get(b)) {
            (Ok((ra, ta)), Ok((rb, tb))) => {
                stats.collisions_all += 1;
                if ra.id.team == rb.id.team {
                    stats.teams[ra.id.team.index()].collisions_own += 1;
                }
                events
                    .collisions
                    .push((ta.translation.truncate() + tb.translation.truncate()) / 2.0);
            }
            // A robot and the ball, in either order.
            (Ok((r, _)), Err(_)) | (Err(_), Ok((r, _)))
                if balls.contains(a) || balls.contains(b) =>
            {
                register_touch(
                    &mut tracker,
                    &mut stats,
                    r.id,
                    state.step,
                    config.steps_per_cycle,
                );
            }
            _ => {}
        }
    }
}

fn call_the_game(
    config: Res<MatchConfig>,
    pitch: Res<MatchPitch>,
    mut state: ResMut<MatchState>,
    mut control: ResMut<SimControl>,
    mut tracker: ResMut<BallTracker>,
    mut stats: ResMut<GameStats>,
    mut events: ResMut<StepEvents>,
    mut ball: Single<(&mut Transform, &mut Velocity), With<Ball>>,
    mut robots: Query<(&Robot, &mut Transform, &mut Velocity), Without<Ball>>,
) {
    let at = ball.0.translation.truncate();
    if let Some(scorer) = pitch.scoring_team(at) {
        state.score[scorer.index()] += 1;
        state.trials += 1;
        stats.teams[scorer.index()].goals += 1;
        if let Some(p) = tracker.pending.take()
            && !p.pass
            && p.by.team == scorer
        {
            stats.teams[scorer.index()].shots_scored += 1;
        }
        events.trial_end = Some(TrialEnd {
            scorer: Some(scorer),
        });
        // Applied at the start of the next step, before anyone decides.
        control.kick_off = true;
    } else if pitch.is_escaped(at) {
        let spot = nearest_free_ball_spot(&pitch.free_ball_spots(), at);
        place_ball(&mut ball, spot);
        tracker.pending = None;
    }
    state.step += 1;
    if !state.step.is_multiple_of(u64::from(config.steps_per_cycle)) {
        return;
    }
    // Once a cycle is enough for robots: the walls hold them, this only catches the rare
    // one squeezed through a corner.
    for (robot, mut t, mut v) in &mut robots {
        if pitch.is_escaped(t.translation.truncate()) {
            t.translation = robot.home.extend(0.0);
            *v = Velocity::zero();
        }
    }
    state.cycle += 1;
    tracker.cycles_untouched += 1;
    if tracker.cycles_untouched >= config.stuck_ball_cycles() && events.trial_end.is_none() {
        let spot = nearest_free_ball_spot(&pitch.free_ball_spots(), at);
        place_ball(&mut ball, spot);
        tracker.pending = None;
        tracker.cycles_untouched = 0;
    }
    if state.cycle >= config.cycles_per_game {
        state.game_over = true;
        if events.trial_end.is_none() {
            state.trials += 1;
            events.trial_end = Some(TrialEnd { scorer: None });
        }
    }
}

/// The free-ball spot nearest to `at` (ties to the first in order).
fn nearest_free_ball_spot(spots: &[Vec2; 4], at: Vec2) -> Vec2 {
    spots
        .iter()
        .copied()
        .min_by(|a, b| a.distance_squared(at).total_cmp(&b.distance_squared(at)))
        .unwrap_or(Vec2::ZERO)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::logic::pitch::Team;

    #[test]
    fn aspl_robots_learn_one_at_a_time_round_robin() {
        let learners = |game| {
            (1..=3u8)
                .filter(|&n| learns_in_game(TeamKind::Aspl, n, 3, game, 20))
                .collect::<Vec<_>>()
        };
        assert_eq!(learners(0), vec![1]);
        assert_eq!(learners(19), vec![1]);
        assert_eq!(learners(20), vec![2]);
        assert_eq!(learners(45), vec![3]);
        assert_eq!(learners(60), vec![1]);
        assert!(learns_in_game(TeamKind::Q, 4, 5, 7, 20));
        assert!(!learns_in_game(TeamKind::Random, 1, 5, 0, 20));
    }

    #[test]
    fn pass_resolves_at_the_next_toucher() {
        let mut tr = BallTracker::default();
        let mut st = GameStats::default();
        let a = RobotId {
            team: Team::Blue,
            number: 1,
        };
        let b = RobotId {
            team: Team::Blue,
            number: 2,
        };
        let c = RobotId {
            team: Team::Yellow,
            number: 1,
        };
        tr.pending = Some(super::super::PendingKick {
            by: a,
            pass: true,
            step: 10,
        });
        register_touch(&mut tr, &mut st, a, 12, 6); // the kicker still in contact: ignored
        assert!(tr.pending.is_some());
        register_touch(&mut tr, &mut st, b, 30, 6);
        assert_eq!(st.teams[0].passes_completed, 1);
        assert!(tr.pending.is_none());
        tr.pending = Some(super::super::PendingKick {
            by: a,
            pass: true,
            step: 40,
        });
        register_touch(&mut tr, &mut st, c, 50, 6);
        assert_eq!(st.teams[0].passes_completed, 1);
        assert!(tr.pending.is_none());
    }
}

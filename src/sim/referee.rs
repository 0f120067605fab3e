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
use crate::logic::attempts::{Outcome, classify_kick};
use crate::logic::config::{SimConfig, TeamKind};
use crate::logic::pitch::RobotId;

pub(super) fn plugin(app: &mut App) {
    // Requests and kick-offs first, so this step's decisions see the new positions.
    app.add_systems(
        FixedUpdate,
        (apply_control, super::physics::fresh_world_at_game_start)
            .chain()
            .in_set(SimSystems::Control),
    );
    // Contacts before goals: a touch in the same step as a goal still counts.
    app.add_systems(
        FixedUpdate,
        (read_contacts, call_the_game)
            .chain()
            .in_set(SimSystems::Referee),
    );
}

/// Adds the outcome of a resolved attempt to its team's counters.
fn count(stats: &mut GameStats, outcome: Option<Outcome>) {
    let Some(o) = outcome else { return };
    let t = &mut stats.teams[o.team];
    if o.pass {
        t.passes += 1;
        t.passes_completed += u32::from(o.success);
    } else {
        t.shots += 1;
        t.shots_scored += u32::from(o.success);
    }
}

/// Records that robot `id` touched the ball at `step`, which may resolve the attempt in
/// flight.
fn register_touch(
    tracker: &mut BallTracker,
    stats: &mut GameStats,
    id: RobotId,
    step: u64,
    steps_per_cycle: u32,
) {
    tracker.cycles_untouched = 0;
    let outcome = tracker.attempts.touch(id, step, steps_per_cycle);
    count(stats, outcome);
    tracker.last_touch = Some(id);
}

/// The referee re-placed the ball: the attempt in flight fails.
fn interrupt(tracker: &mut BallTracker, stats: &mut GameStats) {
    let outcome = tracker.attempts.interrupt();
    count(stats, outcome);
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

/// Whether robot `id` learns in game `game`: learning is on for its team and it is the
/// robot's turn ([`learns_in_game`]).
pub(super) fn learner_on(config: &SimConfig, learn: &LearnControl, id: RobotId, game: u32) -> bool {
    let team = config.team(id.team);
    learn.learning[id.team]
        && learns_in_game(
            team.kind,
            id.number,
            team.size,
            game,
            config.learning_for(team.kind).phase_games,
        )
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
            learner.history.clear();
            learner.learning = learner_on(&config, &learn, robot.id, game);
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
        // Unrolled as at the first kick-off, so a game starts the same however many came
        // before it (a match continued from a checkpoint plays the same bits).
        if config.fresh_physics_each_game {
            ball.0.rotation = Quat::IDENTITY;
        }
        interrupt(&mut tracker, &mut stats);
        tracker.cycles_untouched = 0;
    }
    if let Some(at) = control.place_ball.take() {
        place_ball(&mut ball, at);
        interrupt(&mut tracker, &mut stats);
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
    pitch: Res<MatchPitch>,
    state: Res<MatchState>,
    mut contacts: ResMut<Messages<CollisionEvent>>,
    mut tracker: ResMut<BallTracker>,
    mut stats: ResMut<GameStats>,
    mut events: ResMut<StepEvents>,
    robots: Query<(&Robot, &Transform)>,
    balls: Query<(), With<Ball>>,
    mut mates: Local<Vec<(u8, Vec2)>>,
) {
    let spc = config.steps_per_cycle;
    // This step's kicks came before its physics, so before its contacts. A kick is a touch
    // and may open a shot or a pass, told apart by the kick's line and the kicker's mates.
    for kick in events.kicks.iter_mut() {
        mates.clear();
        mates.extend(
            robots
                .iter()
                .filter(|(r, _)| r.id.team == kick.by.team && r.id != kick.by)
                .map(|(r, t)| (r.id.number, t.translation.truncate())),
        );
        mates.sort_by_key(|(n, _)| *n);
        kick.class = classify_kick(
            kick.by.team,
            kick.from,
            kick.velocity,
            &mates,
            &pitch,
            config.robot.ball_damping,
            &config.metrics,
        );
        stats.teams[kick.by.team].kicks += 1;
        tracker.cycles_untouched = 0;
        tracker.last_touch = Some(kick.by);
        let outcome = tracker.attempts.kick(kick.by, kick.class, state.step, spc);
        count(&mut stats, outcome);
    }
    let gap_steps = (config.metrics.collision_gap_s * config.physics_hz).round() as u64;
    // Drained here rather than read: the headless loop never runs Bevy's message update, and
    // the contacts of a step are only ever needed in that step.
    for ev in contacts.drain() {
        let (a, b, started) = match ev {
            CollisionEvent::Started(a, b, _) => (a, b, true),
            CollisionEvent::Stopped(a, b, _) => (a, b, false),
        };
        match (robots.get(a), robots.get(b)) {
            (Ok((ra, ta)), Ok((rb, tb))) => {
                if !started {
                    tracker.contacts.stopped(ra.id, rb.id, state.step);
                } else if tracker
                    .contacts
                    .started(ra.id, rb.id, state.step, gap_steps)
                {
                    stats.collisions_all += 1;
                    if ra.id.team == rb.id.team {
                        stats.teams[ra.id.team].collisions_own += 1;
                    }
                    events
                        .collisions
                        .push((ta.translation.truncate() + tb.translation.truncate()) / 2.0);
                }
            }
            // A robot and the ball, in either order.
            (Ok((r, _)), Err(_)) | (Err(_), Ok((r, _)))
                if started && (balls.contains(a) || balls.contains(b)) =>
            {
                register_touch(&mut tracker, &mut stats, r.id, state.step, spc);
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
        stats.teams[scorer].goals += 1;
        let outcome = tracker.attempts.goal(scorer);
        count(&mut stats, outcome);
        events.trial_end = Some(TrialEnd {
            scorer: Some(scorer),
        });
        // Applied at the start of the next step, before anyone decides.
        control.kick_off = true;
    } else if pitch.is_escaped(at) {
        let spot = nearest_free_ball_spot(&pitch.free_ball_spots(), at);
        place_ball(&mut ball, spot);
        interrupt(&mut tracker, &mut stats);
    }
    let outcome = tracker
        .attempts
        .tick(state.step, config.physics_hz, &config.metrics);
    count(&mut stats, outcome);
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
        interrupt(&mut tracker, &mut stats);
        tracker.cycles_untouched = 0;
    }
    if state.cycle >= config.cycles_per_game {
        state.game_over = true;
        // The game's counters are final: what is still in flight failed.
        interrupt(&mut tracker, &mut stats);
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
}

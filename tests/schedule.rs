//! The headless schedule: goals, kick-off, trial ends and rewards, schedule hygiene.

mod common;

use aspl_soccer::logic::config::TeamKind;
use aspl_soccer::logic::pitch::Team;
use aspl_soccer::logic::team::PerTeam;
use aspl_soccer::sim::{
    Ball, GameStats, Learning, MatchPitch, MatchState, Policies, Robot, Session, StepEvents,
    headless_app, step,
};
use bevy::prelude::*;
use bevy_rapier2d::prelude::Velocity;

fn ball_pos(app: &mut App) -> Vec2 {
    let w = app.world_mut();
    let mut q = w.query_filtered::<&Transform, With<Ball>>();
    q.single(w).unwrap().translation.truncate()
}

#[test]
fn a_ball_pushed_into_the_goal_scores_once_and_resets_to_kick_off() {
    let mut app = headless_app(common::config(2, TeamKind::Q, TeamKind::Q, 3000, 1)).unwrap();
    // One decision step so every robot has a history entry, then roll the ball into
    // Yellow's goal (at +x) from just in front of it.
    step(&mut app);
    let hl = app.world().resource::<MatchPitch>().half_length();
    {
        let w = app.world_mut();
        let mut q = w.query_filtered::<(&mut Transform, &mut Velocity), With<Ball>>();
        let (mut t, mut v) = q.single_mut(w).unwrap();
        t.translation = Vec3::new(hl - 0.06, 0.0, 0.0);
        v.linear = Vec2::new(2.0, 0.0);
    }
    let mut trial_ends = Vec::new();
    let mut goal_step = None;
    // Until shortly after the kick-off: long enough to see a second goal if the referee
    // counted one ball twice, too short for a robot to score again from its home position.
    for i in 0..40 {
        step(&mut app);
        if let Some(end) = app.world().resource::<StepEvents>().trial_end {
            trial_ends.push(end);
            goal_step.get_or_insert(i);
        }
        if goal_step == Some(i) {
            // The goal step: the ball is in the pocket, the kick-off comes next step.
            assert!(ball_pos(&mut app).x > hl);
        } else if goal_step == Some(i - 1) {
            assert!(
                ball_pos(&mut app).length() < 0.05,
                "ball back on the centre spot"
            );
            let w = app.world_mut();
            let mut robots = w.query::<(&Robot, &Transform)>();
            for (r, t) in robots.iter(w) {
                assert!(
                    t.translation.truncate().distance(r.home) < 0.05,
                    "{:?} at home",
                    r.id
                );
            }
        }
    }
    assert_eq!(trial_ends.len(), 1, "exactly one trial end: {trial_ends:?}");
    assert_eq!(trial_ends[0].scorer, Some(Team::Blue));
    assert_eq!(trial_ends[0].reward(Team::Blue), 1.0);
    assert_eq!(trial_ends[0].reward(Team::Yellow), -1.0);
    assert_eq!(app.world().resource::<MatchState>().score, [1, 0]);
    assert_eq!(
        app.world().resource::<GameStats>().teams[Team::Blue].goals,
        1
    );
    // The backup used R = +1 for the scorers and -1 for the others.
    let policies = app.world().resource::<Policies>();
    let blue = &policies.0[Team::Blue].as_ref().unwrap().tables[0];
    let yellow = &policies.0[Team::Yellow].as_ref().unwrap().tables[0];
    let values = |t: &aspl_soccer::logic::qlearning::QTable| -> Vec<f32> {
        t.visited_rows()
            .flat_map(|(_, r)| r.to_vec())
            .filter(|v| *v != 0.0)
            .collect()
    };
    let (b, y) = (values(blue), values(yellow));
    assert!(
        !b.is_empty() && b.iter().all(|v| *v > 0.0),
        "blue learned +1: {b:?}"
    );
    assert!(
        !y.is_empty() && y.iter().all(|v| *v < 0.0),
        "yellow learned -1: {y:?}"
    );
}

/// A session as `headless_app` sets it up: both teams learning over 1000 games.
fn session(c: aspl_soccer::SimConfig) -> Session {
    Session::new(c, PerTeam::default(), Learning::run(1000)).unwrap()
}

#[test]
fn a_game_ends_after_its_cycles_with_a_time_out_trial() {
    let mut s = session(common::config(1, TeamKind::Random, TeamKind::Random, 50, 3));
    let r = s.play_game();
    assert_eq!(r.cycles, 50);
    assert_eq!(s.clock().step, 300, "6 physics steps per decision cycle");
    assert_eq!(s.steps(), 300);
    // The next game starts from zero.
    let r2 = s.play_game();
    assert_eq!((r2.game, r2.cycles), (1, 50));
}

#[test]
fn every_team_size_from_1_to_11_runs() {
    for n in [1, 2, 4, 7, 11] {
        let r = session(common::config(n, TeamKind::Aspl, TeamKind::Q, 20, 5)).play_game();
        let decisions: u64 = r.stats.teams.iter().flat_map(|t| t.levels).sum();
        assert_eq!(
            decisions,
            2 * n as u64 * 20,
            "every robot decides every cycle at {n} a side"
        );
    }
}

#[test]
fn robots_stay_on_the_pitch() {
    let mut app = headless_app(common::config(
        5,
        TeamKind::Random,
        TeamKind::Scripted,
        300,
        9,
    ))
    .unwrap();
    let pitch = *app.world().resource::<MatchPitch>();
    for _ in 0..1800 {
        step(&mut app);
        let w = app.world_mut();
        let mut q = w.query::<&Transform>();
        for t in q.iter(w) {
            assert!(!pitch.is_escaped(t.translation.truncate()));
        }
    }
}

#[test]
fn the_simulation_lives_in_fixed_update_only() {
    use bevy::app::{FixedFirst, FixedLast, FixedPostUpdate, FixedPreUpdate};
    use bevy::ecs::schedule::ScheduleLabel;
    let mut app = headless_app(common::config(2, TeamKind::Aspl, TeamKind::Q, 30, 4)).unwrap();
    let schedules = app.world_mut().resource_mut::<Schedules>();
    // bevy_time's one system in FixedPostUpdate only flags that messages may be updated in
    // `First`, which the headless loop never runs; everything else must be in FixedUpdate.
    for (label, allowed) in [
        (FixedFirst.intern(), 0),
        (FixedPreUpdate.intern(), 0),
        (FixedPostUpdate.intern(), 1),
        (FixedLast.intern(), 0),
    ] {
        let n = schedules.get(label).map_or(0, |s| s.systems_len());
        assert!(
            n <= allowed,
            "{label:?} has {n} systems, which Session's loop would skip"
        );
    }
}

#[test]
fn sessions_loop_equals_stepping_one_by_one() {
    let c = common::config(3, TeamKind::Aspl, TeamKind::Q, 100, 6);
    let fast = session(c.clone()).play_game();
    let mut b = headless_app(c).unwrap();
    loop {
        step(&mut b);
        if b.world().resource::<MatchState>().game_over {
            break;
        }
    }
    let slow = b
        .world()
        .resource::<aspl_soccer::sim::GameLog>()
        .0
        .last()
        .cloned()
        .unwrap();
    assert_eq!(fast, slow);
}

#[test]
fn no_simulation_system_is_ambiguous() {
    // Every system of ours has a definite order relative to every other system that touches
    // the same data (rapier's own internal ambiguities are upstream's and left out).
    let mut app = headless_app(common::config(2, TeamKind::Aspl, TeamKind::Q, 30, 4)).unwrap();
    step(&mut app);
    let world = app.world_mut();
    world.resource_scope(|world, schedules: Mut<Schedules>| {
        let schedule = schedules.get(FixedUpdate).unwrap();
        let graph = schedule.graph();
        let ours: Vec<_> = graph
            .conflicting_systems()
            .to_string(graph, world.components())
            .filter(|(a, b, _)| a.contains("aspl_soccer") || b.contains("aspl_soccer"))
            .collect();
        assert!(ours.is_empty(), "ambiguous: {ours:#?}");
    });
}

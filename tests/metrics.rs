//! Table 2's attempts on scripted scenes in the real simulation: a shot that scores, a
//! blocked shot, a completed pass, an intercepted pass, and one long contact counted as one
//! collision episode. The rules themselves are unit-tested in `logic::attempts`; these check
//! that the referee feeds them the kicks, touches, goals and contacts of the physics.

mod common;

use aspl_soccer::logic::action::Noise;
use aspl_soccer::logic::config::{SimConfig, TeamKind};
use aspl_soccer::logic::pitch::{BALL_RADIUS_M, PitchSize, ROBOT_HALF_M, RobotId, Team};
use aspl_soccer::sim::{Ball, GameStats, HumanCommand, Robot, TeamStats, headless_app, step};
use bevy::prelude::*;

/// A scene on the 2.20 m × 1.80 m pitch without noise: each robot of two human-driven teams
/// at a spot facing a heading (its home, so undriven robots hold it), the ball at rest.
struct Scene {
    app: App,
}

impl Scene {
    fn new(blue: &[(Vec2, f32)], yellow: &[(Vec2, f32)], ball: Vec2) -> Scene {
        let mut c: SimConfig =
            common::config(blue.len(), TeamKind::Human, TeamKind::Human, 100_000, 3);
        c.yellow.size = yellow.len();
        c.pitch = PitchSize::Middle;
        c.noise = Noise::none();
        let mut app = headless_app(c).unwrap();
        // The first step starts the game, whose kick-off puts everyone at home facing the
        // opponent goal: the scene is set up after it.
        step(&mut app);
        {
            let w = app.world_mut();
            let mut q = w.query::<(&mut Robot, &mut Transform)>();
            for (mut r, mut t) in q.iter_mut(w) {
                let spots = if r.id.team == Team::Blue {
                    blue
                } else {
                    yellow
                };
                let (at, heading) = spots[usize::from(r.id.number) - 1];
                r.home = at;
                *t = Transform::from_xyz(at.x, at.y, 0.0)
                    .with_rotation(Quat::from_rotation_z(heading));
            }
            let mut b = w.query_filtered::<&mut Transform, With<Ball>>();
            b.single_mut(w).unwrap().translation = ball.extend(0.0);
        }
        Scene { app }
    }

    fn command(&mut self, id: RobotId, cmd: HumanCommand) {
        let w = self.app.world_mut();
        let mut q = w.query::<(&Robot, &mut HumanCommand)>();
        for (r, mut h) in q.iter_mut(w) {
            if r.id == id {
                *h = cmd;
            }
        }
    }

    /// Kicks with `id` on the next kickable step, then lets `seconds` of play pass.
    fn kick_and_wait(&mut self, id: RobotId, seconds: f32) {
        self.command(
            id,
            HumanCommand {
                drive: Vec2::ZERO,
                kick: true,
            },
        );
        for _ in 0..6 {
            step(&mut self.app);
        }
        self.command(id, HumanCommand::default());
        self.wait(seconds);
    }

    fn wait(&mut self, seconds: f32) {
        for _ in 0..(seconds * 60.0) as u32 {
            step(&mut self.app);
        }
    }

    fn team(&self, team: Team) -> TeamStats {
        self.app.world().resource::<GameStats>().teams[team].clone()
    }
}

const B1: RobotId = RobotId {
    team: Team::Blue,
    number: 1,
};

/// Where the ball rests just in front of a robot at `at` facing `heading`.
fn in_front(at: Vec2, heading: f32) -> Vec2 {
    at + Vec2::from_angle(heading) * (ROBOT_HALF_M + BALL_RADIUS_M + 0.005)
}

#[test]
fn a_shot_that_scores() {
    let me = Vec2::new(0.55, 0.0);
    let far = (Vec2::new(-0.9, 0.6), 0.0);
    let mut s = Scene::new(&[(me, 0.0)], &[far], in_front(me, 0.0));
    s.kick_and_wait(B1, 1.5);
    let t = s.team(Team::Blue);
    assert_eq!(
        (t.goals, t.kicks, t.shots, t.shots_scored),
        (1, 1, 1, 1),
        "{t:?}"
    );
    assert_eq!(t.passes, 0);
}

#[test]
fn a_blocked_shot_fails() {
    let me = Vec2::new(0.45, 0.0);
    // A yellow robot square in the shot's line, 0.3 m ahead.
    let keeper = (Vec2::new(0.8, 0.0), std::f32::consts::PI);
    let mut s = Scene::new(&[(me, 0.0)], &[keeper], in_front(me, 0.0));
    s.kick_and_wait(B1, 3.5);
    let t = s.team(Team::Blue);
    assert_eq!((t.goals, t.shots, t.shots_scored), (0, 1, 0), "{t:?}");
}

#[test]
fn a_completed_pass() {
    let up = std::f32::consts::FRAC_PI_2;
    let me = Vec2::new(-0.5, -0.4);
    // The receiver 0.8 m along the kick's line, facing the ball.
    let mate = (Vec2::new(-0.5, 0.4), -up);
    let far = (Vec2::new(0.9, 0.6), 0.0);
    let mut s = Scene::new(&[(me, up), mate], &[far], in_front(me, up));
    s.kick_and_wait(B1, 1.5);
    let t = s.team(Team::Blue);
    assert_eq!((t.kicks, t.passes, t.passes_completed), (1, 1, 1), "{t:?}");
    assert_eq!(t.shots, 0);
}

#[test]
fn an_intercepted_pass_fails() {
    let up = std::f32::consts::FRAC_PI_2;
    let me = Vec2::new(-0.5, -0.4);
    let mate = (Vec2::new(-0.5, 0.4), -up);
    // An opponent on the line, between passer and receiver.
    let thief = (Vec2::new(-0.5, 0.0), -up);
    let mut s = Scene::new(&[(me, up), mate], &[thief], in_front(me, up));
    s.kick_and_wait(B1, 2.5);
    let t = s.team(Team::Blue);
    assert_eq!((t.passes, t.passes_completed), (1, 0), "{t:?}");
}

/// Drives robots 1 and 2 of blue head-on into each other (or apart) for `seconds`: equal
/// and opposite forces on one line, so they press face to face without sliding off.
fn push(s: &mut Scene, seconds: f32, together: bool) {
    let b2 = RobotId {
        team: Team::Blue,
        number: 2,
    };
    let sign = if together { 1.0 } else { -1.0 };
    let drive = |x: f32| HumanCommand {
        drive: Vec2::new(x, 0.0),
        kick: false,
    };
    s.command(B1, drive(sign));
    s.command(b2, drive(-sign));
    s.wait(seconds);
}

#[test]
fn one_long_contact_is_one_collision_episode() {
    let far = (Vec2::new(0.9, 0.6), 0.0);
    let a = (Vec2::new(-0.5, 0.0), 0.0);
    let b = (Vec2::new(-0.3, 0.0), std::f32::consts::PI);
    let mut s = Scene::new(&[a, b], &[far], Vec2::new(0.0, -0.7));
    // Pressed together for 3 s: one episode.
    push(&mut s, 3.0, true);
    assert_eq!(s.team(Team::Blue).collisions_own, 1);
    // Apart for a moment (well under 0.5 s) and together again: still the same episode.
    push(&mut s, 0.1, false);
    push(&mut s, 1.0, true);
    assert_eq!(s.team(Team::Blue).collisions_own, 1);
    // Apart for a second, then together again: a second episode.
    push(&mut s, 0.5, false);
    push(&mut s, 0.5, true);
    assert_eq!(s.team(Team::Blue).collisions_own, 1, "still apart");
    push(&mut s, 2.0, true);
    assert_eq!(s.team(Team::Blue).collisions_own, 2);
}

//! Builds each robot's [`Perception`]: itself, the ball, both goals, its home, and the
//! robots inside its view range.

use bevy::math::ops;
use bevy::prelude::*;

use super::{Ball, MatchConfig, MatchPitch, Perception, Robot, SimSystems};
use crate::logic::config::SimConfig;
use crate::logic::field::LocalView;
use crate::logic::pitch::{Pitch, RobotId};

pub(super) fn plugin(app: &mut App) {
    // Observations are built before any robot decides.
    app.add_systems(FixedUpdate, update_perception.in_set(SimSystems::Sense));
}

/// Planar position and heading of a transform. Bodies only ever turn about z, so the
/// heading is read straight off the quaternion (a full Euler decomposition costs more than a
/// robot's whole decision).
pub fn pose(t: &Transform) -> (Vec2, f32) {
    let q = t.rotation;
    (t.translation.truncate(), 2.0 * ops::atan2(q.z, q.w))
}

/// The keeper's spot: on the line from its goal centre towards the ball, 30 % of the goal
/// width out, so it stands between the ball and the goal.
fn guard_spot(pitch: &Pitch, own_goal: Vec2, ball: Vec2) -> Vec2 {
    let out = Vec2::new(-own_goal.x.signum(), 0.0);
    let mut dir = (ball - own_goal).normalize_or(out);
    // A ball level with or behind the goal line: stay in front of the goal.
    if dir.dot(out) < 0.3 {
        dir = Vec2::new(out.x * 0.3, dir.y.signum() * (1.0f32 - 0.09).sqrt());
    }
    own_goal + dir * (0.3 * pitch.goal_width_m)
}

fn update_perception(
    config: Res<MatchConfig>,
    pitch: Res<MatchPitch>,
    ball: Single<&Transform, With<Ball>>,
    mut robots: Query<(&Robot, &Transform, &mut Perception)>,
    mut snapshot: Local<Vec<(RobotId, Vec2)>>,
) {
    snapshot.clear();
    snapshot.extend(
        robots
            .iter()
            .map(|(r, t, _)| (r.id, t.translation.truncate())),
    );
    // Canonical order, so every list below is sorted by team and shirt number.
    snapshot.sort_by_key(|(id, _)| *id);
    let ball = ball.translation.truncate();
    for (robot, t, mut p) in &mut robots {
        let (me, heading) = pose(t);
        perceive(
            &config.0, &pitch.0, robot, me, heading, ball, &snapshot, &mut p.0,
        );
    }
}

/// Robot `robot`'s view at pose (`me`, `heading`) with the ball at `ball` and every robot at
/// the positions of `snapshot` (sorted by id): the one definition of what a robot sees, for
/// the decision step and for [`super::Session::observe`].
pub(super) fn perceive(
    config: &SimConfig,
    pitch: &Pitch,
    robot: &Robot,
    me: Vec2,
    heading: f32,
    ball: Vec2,
    snapshot: &[(RobotId, Vec2)],
    view: &mut LocalView,
) {
    let range2 = config.view_range_m.map(|r| r * r);
    let rule = &config.rule;
    let id = robot.id;
    view.team = Some(id.team);
    view.number = id.number;
    view.me = me;
    view.heading = heading;
    view.ball = ball;
    view.goal = pitch.opponent_goal(id.team);
    view.own_goal = pitch.own_goal(id.team);
    view.keeper = rule.keeper && id.number == 1 && rule.has_keeper(config.team(id.team).size);
    view.home = if view.keeper {
        if rule.keeper_in_goal {
            robot.home
        } else {
            guard_spot(pitch, view.own_goal, ball)
        }
    } else if rule.home_follows_ball != 0.0 {
        let limit = pitch.half_length() - 0.1;
        let x = (robot.home.x + rule.home_follows_ball * ball.x).clamp(-limit, limit);
        Vec2::new(x, robot.home.y)
    } else {
        robot.home
    };
    view.opponents.clear();
    view.teammates.clear();
    for &(other, pos) in snapshot {
        if other == id || range2.is_some_and(|r2| pos.distance_squared(me) > r2) {
            continue;
        }
        if other.team == id.team {
            view.teammates.push((other.number, pos));
        } else {
            view.opponents.push(pos);
        }
    }
}

/// The four potentials of every robot of `config` with the robots at `bodies` (every robot,
/// sorted by id, with its heading) and the ball at `ball`: what the decision step computes
/// from those positions, for a front-end that has positions but no running match (the app's
/// replays). In the order of `bodies`.
pub fn potentials_at(
    config: &SimConfig,
    bodies: &[(RobotId, Vec2, f32)],
    ball: Vec2,
) -> Vec<crate::logic::field::Potentials> {
    let pitch = config.pitch();
    let homes = super::spawn::lineup(config, &pitch);
    let snapshot: Vec<(RobotId, Vec2)> = bodies.iter().map(|(id, p, _)| (*id, *p)).collect();
    let mut view = LocalView::default();
    bodies
        .iter()
        .map(|&(id, me, heading)| {
            let home = homes
                .iter()
                .find(|(h, _)| *h == id)
                .map_or(Vec2::ZERO, |(_, at)| *at);
            let robot = Robot { id, home };
            perceive(
                config, &pitch, &robot, me, heading, ball, &snapshot, &mut view,
            );
            crate::logic::field::potentials(&view, &config.potentials)
        })
        .collect()
}

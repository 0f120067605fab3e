//! Builds each robot's [`Perception`]: itself, the ball, both goals, its home, and the
//! robots inside its view range.

use bevy::prelude::*;

use super::{Ball, MatchConfig, MatchPitch, Perception, Robot, SimSystems};
use crate::logic::pitch::RobotId;

pub(super) fn plugin(app: &mut App) {
    // Observations are built before any robot decides.
    app.add_systems(FixedUpdate, update_perception.in_set(SimSystems::Sense));
}

/// Planar position and heading of a transform. Bodies only ever turn about z, so the
/// heading is read straight off the quaternion (a full Euler decomposition costs more than a
/// robot's whole decision).
pub fn pose(t: &Transform) -> (Vec2, f32) {
    let q = t.rotation;
    (t.translation.truncate(), 2.0 * q.z.atan2(q.w))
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
    let range2 = config.view_range_m.map(|r| r * r);
    for (robot, t, mut p) in &mut robots {
        let id = robot.id;
        let (me, heading) = pose(t);
        let view = &mut p.0;
        view.team = Some(id.team);
        view.number = id.number;
        view.me = me;
        view.heading = heading;
        view.ball = ball;
        view.goal = pitch.opponent_goal(id.team);
        view.own_goal = pitch.own_goal(id.team);
        view.home = robot.home;
        view.opponents.clear();
        view.teammates.clear();
        for &(other, pos) in snapshot.iter() {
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
}

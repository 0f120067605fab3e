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

/// The unit vector along the pitch's axis from the own goal centre `own_goal` into the pitch,
/// and the direction from that centre to `ball`, kept within the cone of half-angle
/// `acos(min_cos)` about it: a ball level with or behind the goal line gives the cone's edge on
/// the ball's side. The one reading of "towards the ball" for the keeper's guard spot and the
/// lane homes.
fn towards_ball(own_goal: Vec2, ball: Vec2, min_cos: f32) -> (Vec2, Vec2) {
    let out = Vec2::new(-own_goal.x.signum(), 0.0);
    let dir = (ball - own_goal).normalize_or(out);
    if dir.dot(out) < min_cos {
        let edge = Vec2::new(
            out.x * min_cos,
            dir.y.signum() * (1.0 - min_cos * min_cos).sqrt(),
        );
        return (out, edge);
    }
    (out, dir)
}

/// The keeper's spot: on the line from its goal centre towards the ball, 30 % of the goal
/// width out, so it stands between the ball and the goal (in front of the goal when the ball
/// is level with or behind the goal line).
fn guard_spot(pitch: &Pitch, own_goal: Vec2, ball: Vec2) -> Vec2 {
    let (_, dir) = towards_ball(own_goal, ball, 0.3);
    own_goal + dir * (0.3 * pitch.goal_width_m)
}

/// A field player's home with `rule.lane_homes`: `home` turned about the own goal centre by
/// the angle between the pitch's axis and the line from that centre to the ball (at most
/// 60° either way), and drawn towards the centre by the ball's distance from it over half
/// the pitch length (a factor from `least_scale` to 1), so the formation faces the ball and
/// stands between it and the goal. Turning and scaling keep the team's spots apart. No angle
/// is computed: the turn is the ball direction's unit vector, so the spot is plain arithmetic.
pub fn lane_spot(pitch: &Pitch, own_goal: Vec2, home: Vec2, ball: Vec2, least_scale: f32) -> Vec2 {
    let (out, dir) = towards_ball(own_goal, ball, 0.5);
    // (cos, sin) of the turn from `out` to `dir`.
    let turn = Vec2::new(dir.dot(out), out.perp_dot(dir));
    let scale = ((ball - own_goal).length() / pitch.half_length()).clamp(least_scale, 1.0);
    let spot = own_goal + turn.rotate(home - own_goal) * scale;
    let (lx, ly) = (pitch.half_length() - 0.1, pitch.half_width() - 0.1);
    Vec2::new(spot.x.clamp(-lx, lx), spot.y.clamp(-ly, ly))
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
    } else {
        let home = if rule.home_follows_ball != 0.0 {
            let limit = pitch.half_length() - 0.1;
            let x = (robot.home.x + rule.home_follows_ball * ball.x).clamp(-limit, limit);
            Vec2::new(x, robot.home.y)
        } else {
            robot.home
        };
        if rule.lane_homes {
            lane_spot(pitch, view.own_goal, home, ball, rule.lane_least_scale)
        } else {
            home
        }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::logic::aspl::DEFAULT_LANE_LEAST_SCALE as LEAST;
    use crate::logic::pitch::{PitchSize, ROBOT_SIZE_M, Team, formation};

    /// `rule.lane_homes`: the formation turns to face the ball (at most 60°) and draws in
    /// towards the own goal as the ball comes into the own half, spots apart and on the pitch.
    #[test]
    fn lane_spots_face_the_ball_and_stand_between_it_and_the_goal() {
        for size in [3, 5, 11] {
            let pitch = Pitch::from_size(PitchSize::Auto, size);
            let (hl, hw) = (pitch.half_length(), pitch.half_width());
            for team in Team::BOTH {
                let goal = pitch.own_goal(team);
                let out = Vec2::new(-goal.x.signum(), 0.0);
                let homes = formation(&pitch, team, size, false);
                // A ball straight out from the goal at or past the halfway line: no change.
                for x in [0.0, 0.5] {
                    let ball = Vec2::new(out.x * x * hl, 0.0);
                    for &h in &homes {
                        assert!(lane_spot(&pitch, goal, h, ball, LEAST).distance(h) < 1e-5);
                    }
                }
                for (bx, by) in [(-0.6, 0.4), (-0.3, -0.7), (-0.9, 0.1), (0.2, 0.8)] {
                    // (bx, by): the ball in the team's attack frame, fractions of the half
                    // length and width.
                    let ball = Vec2::new(out.x * bx * hl, by * hw);
                    let to_ball = ball - goal;
                    let scale = (to_ball.length() / hl).clamp(LEAST, 1.0);
                    let spots: Vec<Vec2> = homes
                        .iter()
                        .map(|&h| lane_spot(&pitch, goal, h, ball, LEAST))
                        .collect();
                    for (i, (&s, &h)) in spots.iter().zip(&homes).enumerate() {
                        assert!(s.x.abs() <= hl - 0.1 + 1e-6 && s.y.abs() <= hw - 0.1 + 1e-6);
                        // Unclamped, a turn and a scale about the goal centre.
                        let clamped = (s.x.abs() - (hl - 0.1)).abs() < 1e-5
                            || (s.y.abs() - (hw - 0.1)).abs() < 1e-5;
                        if !clamped {
                            let want = (h - goal).length() * scale;
                            assert!(((s - goal).length() - want).abs() < 1e-4, "{size} {s}");
                        }
                        for &t in &spots[..i] {
                            assert!(s.distance(t) > 0.25 * ROBOT_SIZE_M, "{size} {s} {t}");
                        }
                    }
                    // A home on the pitch's axis lands on the line from the goal to the ball
                    // when that line is within 60° of the axis, and nearer the goal than the
                    // ball is in the own half.
                    let dir = to_ball.normalize();
                    let axis = Vec2::new(goal.x + out.x * 0.25 * hl, 0.0);
                    let s = lane_spot(&pitch, goal, axis, ball, LEAST);
                    if s.x.abs() >= hl - 0.1 - 1e-5 {
                        // Kept 0.1 m off the goal line instead (the small pitch, a near ball).
                        assert!(s.x.abs() < hl);
                    } else if dir.dot(out) >= 0.5 {
                        assert!((s - goal).perp_dot(dir).abs() < 1e-4, "{size} {ball} {s}");
                        if bx < 0.0 {
                            assert!((s - goal).length() < to_ball.length());
                        }
                    } else {
                        // Turned by the 60° limit, towards the ball's side.
                        let turned = (s - goal).normalize();
                        assert!((turned.dot(out) - 0.5).abs() < 1e-4, "{turned}");
                        assert_eq!(turned.y.signum(), ball.y.signum());
                    }
                    // A least scale of 1 turns the formation and draws nothing in.
                    let turned = lane_spot(&pitch, goal, axis, ball, 1.0);
                    assert!(((turned - goal).length() - 0.25 * hl).abs() < 1e-4);
                }
            }
        }
    }
}

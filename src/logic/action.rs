//! Turning a level and its parameters (d, f) into motor commands: the kick model and the
//! reference direction of each level (SPEC sections 1 and 3).
//!
//! The robot is driven holonomically: a force `FP(f)·F_max` along `rot(DP(d)) · r̂`, where `r̂`
//! is the level's reference direction, and the body turns to face where it drives. A kicking
//! level (1, 2, 8) aims its kick along `rot(DP(d)) · r̂` with speed `FP(f)·kick_speed_max`; while
//! the ball is not kickable, the robot first drives to the spot behind the ball on that line.
//! The ball is kickable when its centre is within `kick_margin_m` of the robot's front face and
//! inside the front cone, as in the RoboCup server.

use bevy::math::{Vec2, ops};
use serde::{Deserialize, Serialize};

use super::aspl::{DP, FP, Level, action_parts};
use super::pitch::{BALL_RADIUS_M, ROBOT_HALF_M};

/// Physical parameters of the robots and their kicks.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RobotParams {
    /// F_max: the largest drive force (N). With the damping below, top speed is
    /// `F_max / (mass · linear_damping)` = 1.5 m/s at the defaults.
    pub force_max_n: f32,
    /// Linear damping of the robots (1/s): floor friction and motor drag.
    pub linear_damping: f32,
    /// Ball speed of a full-force kick (m/s).
    pub kick_speed_max_mps: f32,
    /// How far in front of its face the robot reaches the ball (m).
    pub kick_margin_m: f32,
    /// Half-angle of the front cone in which the ball is kickable (degrees).
    pub kick_cone_deg: f32,
    /// A kick goes at most this far off the robot's heading (degrees); a kick aimed wider
    /// first brings the robot round behind the ball, as a real robot's push does. 180: any
    /// direction away from the robot (the kick only has to leave its front half-plane; the
    /// project's earlier model).
    pub kick_max_off_heading_deg: f32,
    /// Largest turn rate of the body (rad/s).
    pub turn_rate_max: f32,
    /// Linear damping of the ball (1/s): its rolling friction.
    pub ball_damping: f32,
}

impl Default for RobotParams {
    fn default() -> Self {
        RobotParams {
            force_max_n: 3.0,
            linear_damping: 4.0,
            kick_speed_max_mps: 3.0,
            kick_margin_m: 0.03,
            kick_cone_deg: 60.0,
            kick_max_off_heading_deg: 60.0,
            turn_rate_max: 12.0,
            ball_damping: 0.6,
        }
    }
}

/// The world's noise: how far a real small-size robot's kicks and motors stray from what
/// was commanded. Each draw comes from the robot's own seeded stream, so a noisy match is
/// still the same bits for the same seed; with every deviation 0 nothing is drawn.
///
/// The defaults are of the order of a MiroSot / small-size robot: wheel slip and motor
/// spread of about 10 % in force and 5 degrees in direction, and a kick (a push of the
/// robot's front) that strays by about 4 degrees and 8 % in speed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Noise {
    /// Standard deviation of a kick's direction (degrees).
    pub kick_direction_sd_deg: f32,
    /// Standard deviation of a kick's speed, as a fraction of the commanded speed.
    pub kick_speed_sd: f32,
    /// Standard deviation of the drive force, as a fraction, drawn once per decision cycle.
    pub motor_force_sd: f32,
    /// Standard deviation of the drive direction (degrees), drawn once per decision cycle.
    pub motor_direction_sd_deg: f32,
}

impl Default for Noise {
    fn default() -> Self {
        Noise {
            kick_direction_sd_deg: 4.0,
            kick_speed_sd: 0.08,
            motor_force_sd: 0.10,
            motor_direction_sd_deg: 5.0,
        }
    }
}

impl Noise {
    /// No noise at all: commands are executed exactly (the project's world before noise).
    pub fn none() -> Noise {
        Noise {
            kick_direction_sd_deg: 0.0,
            kick_speed_sd: 0.0,
            motor_force_sd: 0.0,
            motor_direction_sd_deg: 0.0,
        }
    }

    /// `v` turned by `angle_sd_deg · z1` degrees and scaled by `1 + scale_sd · z2` (kept in
    /// [0.5, 1.5]), for two standard normal draws `z1`, `z2`.
    pub fn perturb(v: Vec2, angle_sd_deg: f32, scale_sd: f32, z1: f32, z2: f32) -> Vec2 {
        let turned = Vec2::from_angle((angle_sd_deg * z1).to_radians()).rotate(v);
        turned * (1.0 + scale_sd * z2).clamp(0.5, 1.5)
    }
}

/// What the action needs to know about the world, in world coordinates.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ActionInput {
    /// The robot's position.
    pub me: Vec2,
    /// The robot's heading (radians).
    pub heading: f32,
    /// The ball.
    pub ball: Vec2,
    /// Centre of the opponent goal.
    pub goal: Vec2,
    /// Centre of the own goal.
    pub own_goal: Vec2,
    /// Home position in the formation.
    pub home: Vec2,
    /// The summed repulsion vector of the visible opponents (escape direction).
    pub escape: Vec2,
    /// Where the chosen pass receiver stands, if any.
    pub receiver: Option<Vec2>,
}

/// The motor command of one physics step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Command {
    /// Drive force on the robot (N).
    pub drive: Vec2,
    /// New ball velocity if the robot kicks this step (m/s).
    pub kick: Option<Vec2>,
}

fn unit_or(v: Vec2, fallback: Vec2) -> Vec2 {
    v.try_normalize().unwrap_or(fallback)
}

/// The heading as a unit vector.
pub fn heading_vec(heading: f32) -> Vec2 {
    Vec2::from_angle(heading)
}

/// Whether the ball is within reach of the robot's front (the kick model).
pub fn kickable(inp: &ActionInput, p: &RobotParams) -> bool {
    let to_ball = inp.ball - inp.me;
    let dist = to_ball.length();
    if dist > ROBOT_HALF_M + BALL_RADIUS_M + p.kick_margin_m {
        return false;
    }
    if dist < 1e-6 {
        return true;
    }
    let cos = heading_vec(inp.heading).dot(to_ball / dist);
    cos >= ops::cos(p.kick_cone_deg.to_radians())
}

/// The reference direction of a level (SPEC section 3), before the DP offset.
pub fn reference_direction(level: Level, inp: &ActionInput) -> Vec2 {
    let forward = unit_or(inp.goal - inp.own_goal, Vec2::X);
    match level {
        Level::KickToGoal => unit_or(inp.goal - inp.ball, forward),
        Level::KickAway => unit_or(inp.ball - inp.own_goal, forward),
        Level::Dribble => unit_or(inp.goal - inp.ball, forward),
        Level::DashToBall => unit_or(inp.ball - inp.me, forward),
        Level::AvoidOpponent => unit_or(inp.escape, unit_or(inp.home - inp.me, -forward)),
        Level::DashToGoal => unit_or(inp.goal - inp.me, forward),
        Level::Search => unit_or(inp.home - inp.me, forward),
        Level::Pass => match inp.receiver {
            Some(r) => unit_or(r - inp.ball, forward),
            // No receiver in sight: a pass becomes a kick towards the goal.
            None => unit_or(inp.goal - inp.ball, forward),
        },
    }
}

/// Force towards the spot just behind the ball on the line `dir`, detouring round the ball
/// when the robot is on its far side. Slows down near the ball so it does not knock it away.
fn approach(inp: &ActionInput, dir: Vec2, force: f32) -> Vec2 {
    let contact = ROBOT_HALF_M + BALL_RADIUS_M;
    let behind = inp.ball - dir * (contact + 0.005);
    let rel = inp.me - inp.ball;
    let mut target = behind;
    if rel.dot(dir) > -contact * 0.5 {
        // On the wrong side: go round, on the side the robot already is.
        let side = if dir.perp_dot(rel) >= 0.0 { 1.0 } else { -1.0 };
        target = inp.ball - dir * (contact + 0.06) + dir.perp() * side * (contact + 0.04);
    }
    let to = target - inp.me;
    let slow = (to.length() / 0.15).clamp(0.35, 1.0);
    unit_or(to, dir) * force * slow
}

/// The command of one physics step for `level` with subspace action `action` (0..25).
/// `may_kick` is false once the robot has kicked in the current decision cycle.
pub fn plan(
    level: Level,
    action: usize,
    inp: &ActionInput,
    p: &RobotParams,
    may_kick: bool,
) -> Command {
    let (d, f) = action_parts(action);
    let dir = Vec2::from_angle(DP[d]).rotate(reference_direction(level, inp));
    let strength = FP[f];
    let f_max = p.force_max_n;
    match level {
        Level::KickToGoal | Level::KickAway | Level::Pass => {
            let on_heading = p.kick_max_off_heading_deg >= 180.0
                || dir.dot(heading_vec(inp.heading))
                    >= ops::cos(p.kick_max_off_heading_deg.to_radians());
            if kickable(inp, p) && dir.dot(inp.ball - inp.me) > 0.0 && on_heading {
                let kick =
                    (may_kick && strength > 0.0).then(|| dir * strength * p.kick_speed_max_mps);
                Command {
                    drive: Vec2::ZERO,
                    kick,
                }
            } else {
                Command {
                    drive: approach(inp, dir, f_max),
                    kick: None,
                }
            }
        }
        Level::Dribble => {
            let to_ball = inp.ball - inp.me;
            // Behind the ball and roughly in line: push; otherwise get behind it first.
            let aligned = to_ball.dot(dir) > 0.0
                && to_ball.perp_dot(dir).abs() < ROBOT_HALF_M
                && to_ball.length() < ROBOT_HALF_M + BALL_RADIUS_M + 0.05;
            let drive = if aligned {
                dir * strength * f_max
            } else {
                approach(inp, dir, strength * f_max)
            };
            Command { drive, kick: None }
        }
        Level::Search => {
            // Arrive at home instead of circling it.
            let slow = ((inp.home - inp.me).length() / 0.15).min(1.0);
            Command {
                drive: dir * strength * f_max * slow,
                kick: None,
            }
        }
        Level::DashToBall => {
            // Run to the ball so as to arrive behind it on the line to the goal (rotated by
            // the offset): a robot that rams the ball from the side only knocks it away,
            // and the next cycle's level (shoot, dribble, pass) needs it in front.
            let line = Vec2::from_angle(DP[d]).rotate(unit_or(inp.goal - inp.ball, Vec2::X));
            Command {
                drive: approach(inp, line, strength * f_max),
                kick: None,
            }
        }
        Level::AvoidOpponent | Level::DashToGoal => Command {
            drive: dir * strength * f_max,
            kick: None,
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::logic::aspl::{NEUTRAL_ACTION, action_index};

    fn input() -> ActionInput {
        ActionInput {
            me: Vec2::new(0.0, 0.0),
            heading: 0.0,
            ball: Vec2::new(0.065, 0.0),
            goal: Vec2::new(1.1, 0.0),
            own_goal: Vec2::new(-1.1, 0.0),
            home: Vec2::new(-0.5, 0.0),
            ..ActionInput::default()
        }
    }

    #[test]
    fn kick_when_the_ball_is_at_the_front() {
        let p = RobotParams::default();
        let c = plan(Level::KickToGoal, action_index(2, 4), &input(), &p, true);
        let k = c.kick.expect("kickable ball in front");
        assert!((k.length() - p.kick_speed_max_mps).abs() < 1e-5);
        assert!(k.x > 0.99 * p.kick_speed_max_mps);
        // Only once per decision cycle.
        assert!(
            plan(Level::KickToGoal, action_index(2, 4), &input(), &p, false)
                .kick
                .is_none()
        );
    }

    #[test]
    fn ball_behind_the_robot_is_not_kickable() {
        let p = RobotParams::default();
        let mut inp = input();
        inp.heading = std::f32::consts::PI;
        assert!(!kickable(&inp, &p));
        let c = plan(Level::KickToGoal, NEUTRAL_ACTION, &inp, &p, true);
        assert!(c.kick.is_none());
        assert!(c.drive.length() > 0.0, "drives to the ball first");
    }

    #[test]
    fn offsets_rotate_the_reference_direction() {
        let p = RobotParams::default();
        let mut inp = input();
        inp.ball = Vec2::new(0.5, 0.5);
        let straight = plan(Level::DashToGoal, action_index(2, 4), &inp, &p, true).drive;
        let left = plan(Level::DashToGoal, action_index(4, 4), &inp, &p, true).drive;
        assert!((straight.length() - p.force_max_n).abs() < 1e-5);
        assert!((straight.angle_to(left) - std::f32::consts::FRAC_PI_2).abs() < 1e-5);
        let none = plan(Level::DashToBall, action_index(2, 0), &inp, &p, true).drive;
        assert_eq!(none, Vec2::ZERO);
    }

    #[test]
    fn dash_to_ball_arrives_behind_it() {
        let p = RobotParams::default();
        let mut inp = input();
        // Robot beside the ball: it goes round to the spot behind it, back and across.
        inp.me = Vec2::new(0.3, 0.3);
        inp.ball = Vec2::new(0.3, 0.0);
        let d = plan(Level::DashToBall, NEUTRAL_ACTION, &inp, &p, true).drive;
        assert!(d.x < 0.0 && d.y < 0.0, "{d}");
        // Robot already behind the ball: straight at it.
        inp.me = Vec2::new(0.0, 0.0);
        inp.ball = Vec2::new(0.3, 0.0);
        let d = plan(Level::DashToBall, NEUTRAL_ACTION, &inp, &p, true).drive;
        assert!(d.x > 0.0 && d.y.abs() < 1e-4, "{d}");
    }

    #[test]
    fn avoid_follows_the_escape_vector() {
        let p = RobotParams::default();
        let mut inp = input();
        inp.escape = Vec2::new(0.0, -3.0);
        let c = plan(Level::AvoidOpponent, action_index(2, 4), &inp, &p, true);
        assert!(c.drive.y < -0.99 * p.force_max_n);
    }

    #[test]
    fn pass_aims_at_the_receiver() {
        let p = RobotParams::default();
        let mut inp = input();
        inp.receiver = Some(Vec2::new(0.065, 0.8));
        // Receiver is to the left of the ball; with the ball in front the kick is sideways,
        // which is outside the front half-plane, so the robot repositions instead.
        assert!(
            plan(Level::Pass, NEUTRAL_ACTION, &inp, &p, true)
                .kick
                .is_none()
        );
        inp.receiver = Some(Vec2::new(0.8, 0.3));
        let k = plan(Level::Pass, action_index(2, 4), &inp, &p, true)
            .kick
            .unwrap();
        assert!(k.angle_to(Vec2::new(0.8 - 0.065, 0.3)).abs() < 1e-4);
    }
}

//! Pitch geometry, body constants and formations (the teams are in [`super::team`]), in SI units (m, kg, s, rad).
//!
//! The world follows SPEC section 1 (FIRA MiroSot): a walled pitch with chamfered corners and
//! goal pockets behind the goal lines. Blue defends the goal at negative x and attacks +x;
//! Yellow the opposite. Everything here is plain data shared by the simulation, the
//! potential field and the state encoding.

use bevy::math::Vec2;
use serde::{Deserialize, Serialize};

/// Edge length of a robot's square body (MiroSot: 7.5 cm cube).
pub const ROBOT_SIZE_M: f32 = 0.075;
/// Half the robot's edge: the collider's half extent.
pub const ROBOT_HALF_M: f32 = ROBOT_SIZE_M / 2.0;
/// Mass of one robot.
pub const ROBOT_MASS_KG: f32 = 0.5;
/// Ball diameter (an orange golf ball).
pub const BALL_DIAMETER_M: f32 = 0.0427;
/// Ball radius, derived from the diameter.
pub const BALL_RADIUS_M: f32 = BALL_DIAMETER_M / 2.0;
/// Ball mass.
pub const BALL_MASS_KG: f32 = 0.046;
/// Thickness of the wall colliders. Thicker than the distance a kicked ball travels in one
/// physics step, so nothing tunnels through without CCD.
pub const WALL_THICKNESS_M: f32 = 0.10;

/// Bounciness of the walls.
pub const WALL_RESTITUTION: f32 = 0.6;
/// Friction of the walls.
pub const WALL_FRICTION: f32 = 0.1;
/// Bounciness of the ball.
pub const BALL_RESTITUTION: f32 = 0.5;
/// Friction of the ball's surface.
pub const BALL_FRICTION: f32 = 0.2;
/// Angular damping of the ball (1/s).
pub const BALL_ANGULAR_DAMPING: f32 = 1.0;
/// Bounciness of the robots.
pub const ROBOT_RESTITUTION: f32 = 0.2;
/// Friction of the robots' sides.
pub const ROBOT_FRICTION: f32 = 0.3;
/// Angular damping of the robots (1/s).
pub const ROBOT_ANGULAR_DAMPING: f32 = 5.0;

pub use super::team::{RobotId, Team};

/// The named pitch sizes of SPEC section 1, or a custom one.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum PitchSize {
    /// Chosen from the larger team size: up to 3 Small, up to 7 Middle, else Large.
    Auto,
    /// 1.50 m x 1.30 m, 0.40 m goals (MiroSot small league, 1 v 1 and 3 v 3).
    Small,
    /// 2.20 m x 1.80 m, 0.40 m goals (MiroSot middle league, 5 v 5).
    Middle,
    /// 4.00 m x 2.80 m, 0.60 m goals (MiroSot large league, 11 v 11).
    Large,
    /// Any size, in metres.
    Custom {
        /// Goal line to goal line.
        length_m: f32,
        /// Side wall to side wall.
        width_m: f32,
        /// Width of the goal mouth.
        goal_width_m: f32,
    },
}

/// The resolved geometry of one pitch. Origin at the centre spot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pitch {
    /// Goal line to goal line, along x.
    pub length_m: f32,
    /// Side wall to side wall, along y.
    pub width_m: f32,
    /// Width of each goal mouth.
    pub goal_width_m: f32,
    /// Depth of each goal pocket behind the goal line.
    pub goal_depth_m: f32,
    /// Leg length of the 45-degree corner chamfers.
    pub corner_m: f32,
}

impl Pitch {
    /// Resolves a [`PitchSize`] for the given largest team size.
    pub fn from_size(size: PitchSize, largest_team: usize) -> Pitch {
        let (length_m, width_m, goal_width_m) = match size {
            PitchSize::Auto if largest_team <= 3 => (1.50, 1.30, 0.40),
            PitchSize::Auto if largest_team <= 7 => (2.20, 1.80, 0.40),
            PitchSize::Auto => (4.00, 2.80, 0.60),
            PitchSize::Small => (1.50, 1.30, 0.40),
            PitchSize::Middle => (2.20, 1.80, 0.40),
            PitchSize::Large => (4.00, 2.80, 0.60),
            PitchSize::Custom {
                length_m,
                width_m,
                goal_width_m,
            } => (length_m, width_m, goal_width_m),
        };
        Pitch {
            length_m,
            width_m,
            goal_width_m,
            goal_depth_m: 0.15,
            corner_m: 0.07,
        }
    }

    /// Half the length: the x of the goal lines.
    pub fn half_length(&self) -> f32 {
        self.length_m / 2.0
    }

    /// Half the width: the y of the side walls.
    pub fn half_width(&self) -> f32 {
        self.width_m / 2.0
    }

    /// Centre of the goal mouth that `team` attacks (the G of the potentials).
    pub fn opponent_goal(&self, team: Team) -> Vec2 {
        Vec2::new(team.attack_sign() * self.half_length(), 0.0)
    }

    /// Centre of the goal mouth that `team` defends.
    pub fn own_goal(&self, team: Team) -> Vec2 {
        -self.opponent_goal(team)
    }

    /// The team that scores when the ball is at `ball`, if it is wholly inside a goal pocket.
    pub fn scoring_team(&self, ball: Vec2) -> Option<Team> {
        if ball.y.abs() >= self.goal_width_m / 2.0 {
            return None;
        }
        let over = self.half_length() + BALL_RADIUS_M;
        if ball.x > over {
            Some(Team::Blue)
        } else if ball.x < -over {
            Some(Team::Yellow)
        } else {
            None
        }
    }

    /// Whether a point lies outside everything a body can legally reach (the pitch plus the
    /// goal pockets, with a small tolerance). Used to re-place escaped bodies.
    pub fn is_escaped(&self, p: Vec2) -> bool {
        let tol = 0.05;
        p.x.abs() > self.half_length() + self.goal_depth_m + tol
            || p.y.abs() > self.half_width() + tol
            || (p.x.abs() > self.half_length() + tol && p.y.abs() > self.goal_width_m / 2.0 + tol)
    }

    /// `x` expressed in `team`'s attack frame and normalised: -1 at its own goal line, +1 at
    /// the opponent's.
    pub fn attack_x(&self, team: Team, x: f32) -> f32 {
        team.attack_sign() * x / self.half_length()
    }

    /// The four MiroSot free-ball spots, used when the referee re-places a stuck ball.
    pub fn free_ball_spots(&self) -> [Vec2; 4] {
        let x = self.half_length() / 2.0;
        let y = self.half_width() / 2.0;
        [
            Vec2::new(-x, -y),
            Vec2::new(-x, y),
            Vec2::new(x, -y),
            Vec2::new(x, y),
        ]
    }
}

/// One fixed collider of the pitch boundary.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WallShape {
    /// An axis-aligned box: centre and half extents.
    Cuboid {
        /// Centre of the box.
        center: Vec2,
        /// Half width and half height.
        half: Vec2,
    },
    /// A corner chamfer: a right triangle filling the corner.
    Triangle([Vec2; 3]),
}

impl Pitch {
    /// The boundary: side walls, end walls beside the goal mouths, the goal pockets (back and
    /// sides) and the four 45-degree corner chamfers. Shared by the ECS world and the bare
    /// rapier benchmark, so both simulate the same scene.
    pub fn walls(&self) -> Vec<WallShape> {
        let (hl, hw, t) = (self.half_length(), self.half_width(), WALL_THICKNESS_M);
        let (gw, gd, c) = (self.goal_width_m / 2.0, self.goal_depth_m, self.corner_m);
        let cuboid = |x: f32, y: f32, hx: f32, hy: f32| WallShape::Cuboid {
            center: Vec2::new(x, y),
            half: Vec2::new(hx, hy),
        };
        let mut out = Vec::with_capacity(16);
        for sy in [-1.0f32, 1.0] {
            out.push(cuboid(0.0, sy * (hw + t / 2.0), hl + gd + t, t / 2.0));
        }
        for sx in [-1.0f32, 1.0] {
            let half = (hw - gw) / 2.0;
            out.push(cuboid(sx * (hl + gd + t / 2.0), 0.0, t / 2.0, gw + t));
            for sy in [-1.0f32, 1.0] {
                out.push(cuboid(sx * (hl + t / 2.0), sy * (gw + half), t / 2.0, half));
                out.push(cuboid(
                    sx * (hl + gd / 2.0),
                    sy * (gw + t / 2.0),
                    gd / 2.0,
                    t / 2.0,
                ));
                let corner = Vec2::new(sx * hl, sy * hw);
                out.push(WallShape::Triangle([
                    corner,
                    corner - Vec2::new(sx * c, 0.0),
                    corner - Vec2::new(0.0, sy * c),
                ]));
            }
        }
        out
    }
}

/// Kick-off (and home) positions of a team of `n` robots, in world coordinates, index 0 being
/// robot number 1.
///
/// With `keeper`, robot 1 starts in goal (see
/// [`RuleConfig::keeper_from`](crate::logic::aspl::RuleConfig::keeper_from)). The field
/// players are dealt round-robin onto up to three lines (forwards at a quarter of the half,
/// midfield at a half, defence at three quarters), each line spread evenly across the width,
/// so any team size from 1 to 11 gets a sensible shape without a table per size.
pub fn formation(pitch: &Pitch, team: Team, n: usize, keeper: bool) -> Vec<Vec2> {
    let hl = pitch.half_length();
    let hw = pitch.half_width();
    let sign = team.attack_sign();
    let mut out = Vec::with_capacity(n);
    if keeper {
        out.push(Vec2::new(-sign * (hl - 0.10), 0.0));
    }
    let field = n - usize::from(keeper);
    let lines = field.clamp(1, 3);
    let line_x = [0.25, 0.5, 0.75];
    let mut per_line = vec![0usize; lines];
    for i in 0..field {
        per_line[i % lines] += 1;
    }
    for (line, &count) in per_line.iter().enumerate() {
        for k in 0..count {
            let y = (k as f32 + 1.0) / (count as f32 + 1.0) * 2.0 * hw * 0.8 - hw * 0.8;
            out.push(Vec2::new(-sign * hl * line_x[line], y));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn auto_pitch_follows_team_size() {
        assert_eq!(Pitch::from_size(PitchSize::Auto, 1).length_m, 1.5);
        assert_eq!(Pitch::from_size(PitchSize::Auto, 5).length_m, 2.2);
        assert_eq!(Pitch::from_size(PitchSize::Auto, 11).length_m, 4.0);
    }

    #[test]
    fn goal_needs_the_whole_ball_over_the_line() {
        let p = Pitch::from_size(PitchSize::Middle, 5);
        assert_eq!(p.scoring_team(Vec2::new(1.10, 0.0)), None);
        assert_eq!(p.scoring_team(Vec2::new(1.13, 0.0)), Some(Team::Blue));
        assert_eq!(p.scoring_team(Vec2::new(-1.13, 0.1)), Some(Team::Yellow));
        assert_eq!(p.scoring_team(Vec2::new(1.13, 0.3)), None);
    }

    #[test]
    fn formations_stay_in_own_half_and_are_distinct() {
        let pitch = Pitch::from_size(PitchSize::Large, 11);
        for n in 1..=11 {
            for team in Team::BOTH {
                let f = formation(&pitch, team, n, n >= 4);
                assert_eq!(f.len(), n);
                for (i, p) in f.iter().enumerate() {
                    assert!(p.x * team.attack_sign() < 0.0, "{team:?} {n} {p}");
                    assert!(p.y.abs() < pitch.half_width());
                    for q in &f[..i] {
                        assert!(p.distance(*q) > 2.0 * ROBOT_SIZE_M);
                    }
                }
            }
        }
    }
}

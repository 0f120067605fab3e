//! The input vector i(p, t) of the paper: a robot's local view reduced to one discrete state
//! index (SPEC section 5).
//!
//! Default encoding, every part configurable:
//!
//! | part | bins |
//! | --- | --- |
//! | distance to the ball | 5, split at `ball_distance_edges_m` |
//! | bearing of the ball relative to the goal direction | 8 sectors |
//! | distance to the nearest visible opponent | 3, split at `opponent_distance_edges_m`; none visible counts as farthest |
//! | bearing of that opponent relative to the goal direction | 4 sectors (0 when none is visible) |
//! | the robot's third of the pitch, in its attack frame | 3 |
//! | whether a visible teammate is nearer the ball | 2 |
//!
//! The index is mixed-radix in that order (the ball distance varies slowest), so 5·8·3·4·3·2 =
//! 2880 states by default.

use std::f32::consts::{PI, TAU};

use serde::{Deserialize, Serialize};

use super::aspl::Level;
use super::field::LocalView;
use super::pitch::{Pitch, Team};

/// How the local view is binned into a state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StateEncoding {
    /// Ascending distance edges for the ball (m); n edges make n + 1 bins.
    pub ball_distance_edges_m: Vec<f32>,
    /// Sectors of the ball bearing relative to the goal direction.
    pub ball_bearing_sectors: u32,
    /// Ascending distance edges for the nearest opponent (m).
    pub opponent_distance_edges_m: Vec<f32>,
    /// Sectors of the nearest opponent's bearing relative to the goal direction.
    pub opponent_bearing_sectors: u32,
    /// Bands of the robot's x along its attack direction.
    pub pitch_bands: u32,
    /// Whether to include the "a visible teammate is nearer the ball" bit.
    pub teammate_nearer_bit: bool,
    /// An ASPL robot's state keeps only the parts its level uses (`level_parts`).
    pub per_level: bool,
    /// With `per_level`, which parts each level keeps (level 1 first), in index order: ball
    /// distance, ball bearing, nearest-opponent distance, its bearing, pitch band, teammate
    /// bit.
    pub level_parts: [[bool; 6]; 8],
}

/// The default `level_parts`: what each level's action depends on, kept coarse so that
/// each row gathers many trials (the ablations in `docs/ABLATIONS.md`).
pub const LEVEL_PARTS: [[bool; 6]; 8] = [
    // 1 Kick-to-Goal: where the ball lies against the goal line, the nearest opponent's
    // distance and bearing.
    [false, true, true, true, false, false],
    // 2 Kick-Away: the same.
    [false, true, true, true, false, false],
    // 3 Dribble: the ball's bearing and how near an opponent is.
    [false, true, true, false, false, false],
    // 4 Dash-to-Ball: how far the ball is.
    [true, false, false, false, false, false],
    // 5 Avoid: which way the nearest opponent is.
    [false, false, false, true, false, false],
    // 6 Dash-to-Goal: where on the pitch.
    [false, false, false, false, true, false],
    // 7 Search: where on the pitch.
    [false, false, false, false, true, false],
    // 8 Pass: the ball against the goal line and the opponent pressing.
    [false, true, true, true, false, false],
];

/// The per-level parts of the project's first per-level reading, finer than
/// [`LEVEL_PARTS`] (the `f-h10` ablation arm).
pub const LEVEL_PARTS_FINE: [[bool; 6]; 8] = [
    [false, true, true, true, true, false],
    [false, true, true, true, true, false],
    [false, true, true, true, true, false],
    [true, true, true, false, false, false],
    [false, false, true, true, true, false],
    [true, false, true, false, true, false],
    [true, false, false, false, true, true],
    [false, true, true, true, false, false],
];

impl Default for StateEncoding {
    fn default() -> Self {
        StateEncoding {
            ball_distance_edges_m: vec![0.10, 0.25, 0.50, 1.00],
            ball_bearing_sectors: 8,
            opponent_distance_edges_m: vec![0.15, 0.40],
            opponent_bearing_sectors: 4,
            pitch_bands: 3,
            teammate_nearer_bit: true,
            per_level: true,
            level_parts: LEVEL_PARTS,
        }
    }
}

/// Number of the bin of `x` among ascending `edges`.
fn bin(x: f32, edges: &[f32]) -> u32 {
    edges.iter().take_while(|&&e| x >= e).count() as u32
}

/// Sector of the angle `a` (any range) among `n` equal sectors centred on 0.
fn sector(a: f32, n: u32) -> u32 {
    let n = n.max(1);
    let width = TAU / n as f32;
    let shifted = (a + PI + width / 2.0).rem_euclid(TAU);
    ((shifted / width) as u32).min(n - 1)
}

impl StateEncoding {
    /// The sizes of the parts, in index order.
    pub fn radices(&self) -> [u32; 6] {
        [
            self.ball_distance_edges_m.len() as u32 + 1,
            self.ball_bearing_sectors.max(1),
            self.opponent_distance_edges_m.len() as u32 + 1,
            self.opponent_bearing_sectors.max(1),
            self.pitch_bands.max(1),
            if self.teammate_nearer_bit { 2 } else { 1 },
        ]
    }

    /// Total number of states.
    pub fn states(&self) -> usize {
        self.radices().iter().map(|&r| r as usize).product()
    }

    /// The parts of the state of `view`, each below its radix.
    pub fn parts(&self, view: &LocalView, pitch: &Pitch) -> [u32; 6] {
        let team = view.team.unwrap_or(Team::Blue);
        let goal_dir = view.goal - view.me;
        let to_ball = view.ball - view.me;
        let ball_d = bin(to_ball.length(), &self.ball_distance_edges_m);
        let ball_b = sector(goal_dir.angle_to(to_ball), self.ball_bearing_sectors);
        let nearest = view
            .opponents
            .iter()
            .map(|q| *q - view.me)
            .min_by(|a, b| a.length_squared().total_cmp(&b.length_squared()));
        let (opp_d, opp_b) = match nearest {
            Some(q) => (
                bin(q.length(), &self.opponent_distance_edges_m),
                sector(goal_dir.angle_to(q), self.opponent_bearing_sectors),
            ),
            None => (self.opponent_distance_edges_m.len() as u32, 0),
        };
        let bands = self.pitch_bands.max(1);
        let ax = (pitch.attack_x(team, view.me.x) + 1.0) / 2.0;
        let band = ((ax * bands as f32).max(0.0) as u32).min(bands - 1);
        let my_d2 = to_ball.length_squared();
        let mate_nearer = self.teammate_nearer_bit
            && view
                .teammates
                .iter()
                .any(|(_, t)| (view.ball - *t).length_squared() < my_d2);
        [ball_d, ball_b, opp_d, opp_b, band, u32::from(mate_nearer)]
    }

    /// The state index of `view`: the mixed-radix number of its parts.
    pub fn encode(&self, view: &LocalView, pitch: &Pitch) -> u32 {
        self.index(self.parts(view, pitch))
    }

    /// The state index of an ASPL robot at `level`: [`Self::encode`], or with `per_level`
    /// the index of the parts that level keeps.
    pub fn encode_level(&self, view: &LocalView, pitch: &Pitch, level: Level) -> u32 {
        let mut parts = self.parts(view, pitch);
        if self.per_level {
            for (p, keep) in parts.iter_mut().zip(self.level_parts[level.index()]) {
                if !keep {
                    *p = 0;
                }
            }
        }
        self.index(parts)
    }

    fn index(&self, parts: [u32; 6]) -> u32 {
        parts
            .iter()
            .zip(self.radices().iter())
            .fold(0u32, |acc, (&p, &r)| acc * r + p)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::logic::pitch::PitchSize;
    use bevy::math::{Vec2, ops};

    fn view() -> LocalView {
        LocalView {
            team: Some(Team::Blue),
            me: Vec2::new(0.0, 0.0),
            ball: Vec2::new(0.3, 0.0),
            goal: Vec2::new(1.1, 0.0),
            ..LocalView::default()
        }
    }

    #[test]
    fn default_has_2880_states() {
        assert_eq!(StateEncoding::default().states(), 2880);
    }

    #[test]
    fn parts_of_a_known_view() {
        let enc = StateEncoding::default();
        let pitch = Pitch::from_size(PitchSize::Middle, 5);
        let mut v = view();
        // Ball 0.3 m ahead, dead on the goal line: bin 2, sector 4 (centred on 0).
        assert_eq!(enc.parts(&v, &pitch), [2, 4, 2, 0, 1, 0]);
        v.opponents = vec![Vec2::new(0.0, 0.1), Vec2::new(-0.5, 0.0)];
        v.teammates = vec![(2, Vec2::new(0.25, 0.0))];
        v.me = Vec2::new(0.0, 0.0);
        // Nearest opponent 0.1 m to the left (bearing +pi/2): bin 0, sector 3 of 4.
        assert_eq!(enc.parts(&v, &pitch), [2, 4, 0, 3, 1, 1]);
    }

    #[test]
    fn every_state_index_is_in_range() {
        let enc = StateEncoding::default();
        let pitch = Pitch::from_size(PitchSize::Middle, 5);
        let n = enc.states() as u32;
        for i in 0..200 {
            let a = i as f32 * 0.37;
            let v = LocalView {
                team: Some(if i % 2 == 0 { Team::Blue } else { Team::Yellow }),
                me: Vec2::new(ops::sin(a) * 1.3, ops::cos(a) * 1.0),
                ball: Vec2::new(ops::cos(a * 1.7) * 1.1, ops::sin(a * 0.3) * 0.9),
                goal: Vec2::new(1.1, 0.0),
                opponents: vec![Vec2::new(ops::cos(a), ops::sin(a))],
                ..LocalView::default()
            };
            assert!(enc.encode(&v, &pitch) < n);
        }
    }

    #[test]
    fn per_level_states_keep_only_their_parts() {
        let pitch = Pitch::from_size(PitchSize::Middle, 5);
        let full = StateEncoding {
            per_level: false,
            ..StateEncoding::default()
        };
        let compact = StateEncoding::default();
        let mut v = view();
        v.opponents = vec![Vec2::new(0.0, 0.1)];
        for level in Level::ALL {
            assert_eq!(
                full.encode_level(&v, &pitch, level),
                full.encode(&v, &pitch)
            );
        }
        // Search keeps only the band (1): index 1 · 2 (the teammate bit's radix).
        assert_eq!(compact.encode_level(&v, &pitch, Level::Search), 2);
        let fine = StateEncoding {
            level_parts: LEVEL_PARTS_FINE,
            ..compact.clone()
        };
        // The fine reading keeps the ball distance (bin 2), the band and the teammate bit.
        let radices = full.radices();
        let want = ((2 * radices[1] * radices[2] * radices[3]) * radices[4] + 1) * radices[5];
        assert_eq!(fine.encode_level(&v, &pitch, Level::Search), want);
        // Moving the opponent changes Avoid's state but not Search's.
        let mut w = v.clone();
        w.opponents = vec![Vec2::new(0.3, 0.0)];
        assert_eq!(
            compact.encode_level(&v, &pitch, Level::Search),
            compact.encode_level(&w, &pitch, Level::Search)
        );
        assert_ne!(
            compact.encode_level(&v, &pitch, Level::AvoidOpponent),
            compact.encode_level(&w, &pitch, Level::AvoidOpponent)
        );
    }

    #[test]
    fn sectors_wrap() {
        assert_eq!(sector(0.0, 8), 4);
        assert_eq!(sector(PI, 8), 0);
        assert_eq!(sector(-PI, 8), 0);
        assert_eq!(sector(PI / 2.0, 4), 3);
        assert_eq!(sector(-PI / 2.0, 4), 1);
    }
}

//! The local potential field of SPEC section 2 (paper section 2.1).
//!
//! Masses: robot 1, ball 2, goal 2. For a learner at `P` with the opponents `Q_i` and the
//! teammates `T_j` inside its view range, the ball `B` and the centre of the opponent goal `G`:
//!
//! ```text
//! RP_Q = w_Q · Σ_i 1     / |P − Q_i|     repulsion from the opponents
//! RP_T = w_T · Σ_j 0.5   / |P − T_j|     repulsion from the teammates
//! AR_B = w_B · (1 × 2)   / |P − B|       attraction of the ball
//! AR_G = w_G · (1 × 2)   / |P − G|       attraction of the goal
//! ```
//!
//! `w_*` are the user-tunable coefficients (all 1 in the paper). Every distance is clamped below
//! at `min_distance_m`, so no potential is infinite. Each term also carries a vector: its
//! magnitude times the unit direction of the force (away from a repeller, towards an
//! attractor); the sum of the repulsion vectors is the escape direction of Avoid-Opponent.

use bevy::math::Vec2;
use serde::{Deserialize, Serialize};

use super::pitch::Team;

/// The four user-tunable coefficients of the potentials, and the clamping distance.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PotentialWeights {
    /// w_Q: weight of the repulsion from opponents (paper: 1).
    pub opponent: f32,
    /// w_T: weight of the repulsion from teammates (paper: 1).
    pub teammate: f32,
    /// w_B: weight of the attraction of the ball (paper: 1).
    pub ball: f32,
    /// w_G: weight of the attraction of the goal (paper: 1).
    pub goal: f32,
    /// Distances are clamped below at this value (m): the contact distance of two robots.
    pub min_distance_m: f32,
}

impl Default for PotentialWeights {
    fn default() -> Self {
        PotentialWeights {
            opponent: 1.0,
            teammate: 1.0,
            ball: 1.0,
            goal: 1.0,
            min_distance_m: 0.075,
        }
    }
}

/// What one robot perceives at a decision cycle: itself, the ball, the goals, and the robots
/// inside its view range. Built by the simulation's sense step, read by everything after it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LocalView {
    /// The robot's team (fixes the attack direction).
    pub team: Option<Team>,
    /// The robot's shirt number (tie-breaks between teammates).
    pub number: u8,
    /// P: the robot's position.
    pub me: Vec2,
    /// The robot's heading, radians from +x.
    pub heading: f32,
    /// B: the ball's position (the overhead camera sees it everywhere).
    pub ball: Vec2,
    /// G: centre of the opponent goal mouth.
    pub goal: Vec2,
    /// Centre of the own goal mouth.
    pub own_goal: Vec2,
    /// Where Search takes the robot: its formation spot (moved along the pitch with the ball by
    /// `rule.home_follows_ball`), or for a keeper its spot in the goal mouth or its guard spot.
    pub home: Vec2,
    /// Whether the robot keeps goal (robot 1 of a team of 4 or more, when the rule has a
    /// keeper).
    pub keeper: bool,
    /// Q_i: visible opponents.
    pub opponents: Vec<Vec2>,
    /// T_j: visible teammates, with their shirt numbers.
    pub teammates: Vec<(u8, Vec2)>,
}

/// The four potentials of one robot and their vectors.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Potentials {
    /// RP_Q, summed over visible opponents.
    pub rp_q: f32,
    /// The largest single RP_Qi: the repulsion of the nearest visible opponent.
    pub rp_q_max: f32,
    /// RP_T, summed over visible teammates.
    pub rp_t: f32,
    /// AR_B.
    pub ar_b: f32,
    /// AR_G.
    pub ar_g: f32,
    /// Σ RP_Qi · unit(P − Q_i): the escape direction, scaled.
    pub v_rp_q: Vec2,
    /// Σ RP_Tj · unit(P − T_j).
    pub v_rp_t: Vec2,
    /// AR_B · unit(B − P).
    pub v_ar_b: Vec2,
    /// AR_G · unit(G − P).
    pub v_ar_g: Vec2,
}

impl Potentials {
    /// The resultant force of the field: the sum of the four vectors.
    pub fn resultant(&self) -> Vec2 {
        self.v_rp_q + self.v_rp_t + self.v_ar_b + self.v_ar_g
    }
}

/// `mass / max(|from − to|, min)` and the unit vector from `from` to `to` (zero if they
/// coincide).
fn term(from: Vec2, to: Vec2, mass: f32, min: f32) -> (f32, Vec2) {
    let d = to - from;
    let len = d.length();
    let magnitude = mass / len.max(min);
    let dir = if len > 0.0 { d / len } else { Vec2::ZERO };
    (magnitude, dir)
}

/// Attraction of the ball as seen from any position `p` (used to compare teammates).
pub fn ball_attraction(p: Vec2, ball: Vec2, w: &PotentialWeights) -> f32 {
    w.ball * 2.0 / p.distance(ball).max(w.min_distance_m)
}

/// Repulsion from `opponents` felt at any position `p` (how much a teammate is pressed).
pub fn opponent_repulsion(p: Vec2, opponents: &[Vec2], w: &PotentialWeights) -> f32 {
    opponents
        .iter()
        .map(|q| w.opponent / p.distance(*q).max(w.min_distance_m))
        .sum()
}

/// The largest single repulsion `w_Q / |p − Q_i|` among `opponents` at `p`: how much the
/// nearest opponent presses there (0 with none).
pub fn nearest_opponent_repulsion(p: Vec2, opponents: &[Vec2], w: &PotentialWeights) -> f32 {
    opponents
        .iter()
        .map(|q| w.opponent / p.distance(*q).max(w.min_distance_m))
        .fold(0.0, f32::max)
}

/// How far the ball is along the line from the centre of the robot's own goal mouth to the
/// opponents': 0 at its own goal, 1 at the opponents' (outside [0, 1] behind either line).
/// The per-decision reward of `learning.progress_reward` is its change.
pub fn ball_progress(view: &LocalView) -> f32 {
    let axis = view.goal - view.own_goal;
    let len2 = axis.length_squared();
    if len2 == 0.0 {
        return 0.5;
    }
    (view.ball - view.own_goal).dot(axis) / len2
}

/// Computes the four potentials of the learner of `view` (SPEC section 2).
pub fn potentials(view: &LocalView, w: &PotentialWeights) -> Potentials {
    let min = w.min_distance_m;
    let mut out = Potentials::default();
    for q in &view.opponents {
        // Repulsion points away from the opponent: the unit vector from Q to P.
        let (m, dir) = term(*q, view.me, w.opponent, min);
        out.rp_q += m;
        out.rp_q_max = out.rp_q_max.max(m);
        out.v_rp_q += m * dir;
    }
    for (_, t) in &view.teammates {
        let (m, dir) = term(*t, view.me, w.teammate * 0.5, min);
        out.rp_t += m;
        out.v_rp_t += m * dir;
    }
    let (m, dir) = term(view.me, view.ball, w.ball * 2.0, min);
    out.ar_b = m;
    out.v_ar_b = m * dir;
    let (m, dir) = term(view.me, view.goal, w.goal * 2.0, min);
    out.ar_g = m;
    out.v_ar_g = m * dir;
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f32, b: f32) -> bool {
        (a - b).abs() < 1e-5
    }

    fn view() -> LocalView {
        LocalView {
            me: Vec2::new(0.0, 0.0),
            ball: Vec2::new(0.5, 0.0),
            goal: Vec2::new(1.1, 0.0),
            opponents: vec![Vec2::new(0.0, 0.25), Vec2::new(-0.5, 0.0)],
            teammates: vec![(2, Vec2::new(0.0, -0.5))],
            ..LocalView::default()
        }
    }

    #[test]
    fn hand_computed_values() {
        let p = potentials(&view(), &PotentialWeights::default());
        // RP_Q = 1/0.25 + 1/0.5 = 6; escape vector = 4·(0,-1) + 2·(1,0).
        assert!(close(p.rp_q, 6.0));
        assert!(close(p.rp_q_max, 4.0), "the nearest opponent alone");
        assert!(close(p.v_rp_q.x, 2.0) && close(p.v_rp_q.y, -4.0));
        // RP_T = 0.5/0.5 = 1, pushing towards +y.
        assert!(close(p.rp_t, 1.0));
        assert!(close(p.v_rp_t.y, 1.0));
        // AR_B = 2/0.5 = 4 towards +x; AR_G = 2/1.1.
        assert!(close(p.ar_b, 4.0) && close(p.v_ar_b.x, 4.0));
        assert!(close(p.ar_g, 2.0 / 1.1));
        let r = p.resultant();
        assert!(close(r.x, 2.0 + 4.0 + 2.0 / 1.1) && close(r.y, -3.0));
    }

    #[test]
    fn weights_scale_each_term() {
        let w = PotentialWeights {
            opponent: 2.0,
            teammate: 0.0,
            ball: 0.5,
            goal: 3.0,
            ..PotentialWeights::default()
        };
        let p = potentials(&view(), &w);
        assert!(close(p.rp_q, 12.0));
        assert!(close(p.rp_t, 0.0));
        assert!(close(p.ar_b, 2.0));
        assert!(close(p.ar_g, 6.0 / 1.1));
    }

    #[test]
    fn distances_are_clamped() {
        let mut v = view();
        v.ball = v.me; // on top of the ball
        v.opponents = vec![Vec2::new(0.01, 0.0)];
        let w = PotentialWeights::default();
        let p = potentials(&v, &w);
        assert!(close(p.ar_b, 2.0 / w.min_distance_m));
        assert_eq!(p.v_ar_b, Vec2::ZERO);
        assert!(close(p.rp_q, 1.0 / w.min_distance_m));
        assert!(p.v_rp_q.x < 0.0, "escape points away from the opponent");
        assert!(p.rp_q.is_finite() && p.ar_b.is_finite());
    }

    #[test]
    fn helpers_match_the_terms() {
        let w = PotentialWeights::default();
        let v = view();
        let p = potentials(&v, &w);
        assert!(close(ball_attraction(v.me, v.ball, &w), p.ar_b));
        assert!(close(opponent_repulsion(v.me, &v.opponents, &w), p.rp_q));
        assert!(close(
            nearest_opponent_repulsion(v.me, &v.opponents, &w),
            p.rp_q_max
        ));
    }
}

//! Table 2's attempts, counted the same way for every team kind (SPEC section 7): which
//! kicks are shots and passes, how each one resolves, and own-team collision episodes.
//!
//! The paper's Table 2 reports, per 100 attempts, the shooting success, the passing success
//! and the collisions of its 5 v 5 competition. Its attempts are deliberate ones, so here a
//! kick's *geometry* decides what it is, never the level or action that produced it:
//!
//! - **Shot**: a kick from inside the shooting zone (the ball within
//!   `shot_zone × pitch length` of the opponent goal centre) whose line crosses the goal mouth
//!   and whose speed carries the ball to the line within `shot_window_s` under the ball's
//!   rolling friction (`|v|/c · (1 − e^(−c·W)) ≥ distance`). Repeated kicks by one robot with
//!   no other robot's touch in between are one attempt: the last one counts. It succeeds when
//!   the kicker's team scores within `shot_window_s` with no opponent touch.
//! - **Pass**: any other kick whose line passes within `pass_lane_m` of a teammate standing
//!   `pass_min_m` to `pass_max_m` from the ball, ahead of it (the nearest such line picks the
//!   receiver). It succeeds when that teammate is the next robot to touch the ball, within
//!   `pass_window_s`.
//! - **Collision episode**: two robots of one team come into contact; the same pair counts
//!   again only after it has been apart for `collision_gap_s`.
//!
//! Everything here is plain state driven by the referee ([`AttemptTracker`],
//! [`ContactEpisodes`]), so each rule is unit-tested on scripted sequences.

use bevy::math::{Vec2, ops};
use serde::{Deserialize, Serialize};

use super::pitch::{Pitch, RobotId, Team};

/// The definitions of Table 2's attempts: zones, windows and distances.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MetricRules {
    /// Shooting zone: the ball within this fraction of the pitch length of the opponent goal
    /// centre (0.35: 0.77 m on the 2.20 m pitch).
    pub shot_zone: f32,
    /// A shot must reach the goal line within this time, and scores only within it (s).
    pub shot_window_s: f32,
    /// A pass succeeds only if its receiver touches the ball within this time (s).
    pub pass_window_s: f32,
    /// Nearest receiver distance from the ball for a pass (m).
    pub pass_min_m: f32,
    /// Farthest receiver distance from the ball for a pass (m).
    pub pass_max_m: f32,
    /// How close the kick's line must pass to the receiver (m).
    pub pass_lane_m: f32,
    /// A pair of robots in contact again counts as a new collision only after this long
    /// apart (s).
    pub collision_gap_s: f32,
}

impl Default for MetricRules {
    fn default() -> Self {
        MetricRules {
            shot_zone: 0.35,
            shot_window_s: 3.0,
            pass_window_s: 2.0,
            pass_min_m: 0.25,
            pass_max_m: 1.5,
            pass_lane_m: 0.15,
            collision_gap_s: 0.5,
        }
    }
}

/// What a kick is, by its geometry.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum KickClass {
    /// A shot at the opponent goal.
    Shot,
    /// A pass to the teammate with this shirt number.
    Pass {
        /// The intended receiver.
        to: u8,
    },
    /// Neither (a clearance, a dribble tap, a kick into the wall).
    Other,
}

/// How far a ball kicked at `speed` rolls within `window_s` under linear damping `c` (1/s):
/// `speed/c · (1 − e^(−c·window))`.
pub fn roll_distance(speed: f32, c: f32, window_s: f32) -> f32 {
    if c <= 1e-6 {
        speed * window_s
    } else {
        speed / c * (1.0 - ops::exp(-c * window_s))
    }
}

/// Classifies a kick by `team` giving the ball at `ball` the velocity `v`. `mates` are the
/// kicker's teammates (shirt number and position, the kicker left out), in shirt order.
pub fn classify_kick(
    team: Team,
    ball: Vec2,
    v: Vec2,
    mates: &[(u8, Vec2)],
    pitch: &Pitch,
    ball_damping: f32,
    r: &MetricRules,
) -> KickClass {
    let speed = v.length();
    if speed < 1e-6 {
        return KickClass::Other;
    }
    let dir = v / speed;
    let goal = pitch.opponent_goal(team);
    if ball.distance(goal) <= r.shot_zone * pitch.length_m && dir.x * (goal.x - ball.x) > 0.0 {
        // Where the line crosses the goal line, and how far along it that is.
        let t = (goal.x - ball.x) / dir.x;
        let y = ball.y + t * dir.y;
        if (y - goal.y).abs() <= pitch.goal_width_m / 2.0
            && roll_distance(speed, ball_damping, r.shot_window_s) >= t
        {
            return KickClass::Shot;
        }
    }
    let mut best: Option<(u8, f32)> = None;
    for &(number, at) in mates {
        let rel = at - ball;
        let d = rel.length();
        let along = rel.dot(dir);
        let off = rel.perp_dot(dir).abs();
        if d < r.pass_min_m || d > r.pass_max_m || along <= 0.0 || off > r.pass_lane_m {
            continue;
        }
        if best.is_none_or(|(_, o)| off < o) {
            best = Some((number, off));
        }
    }
    best.map_or(KickClass::Other, |(to, _)| KickClass::Pass { to })
}

/// A shot or pass whose outcome is not known yet.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Attempt {
    /// The kicker.
    pub by: RobotId,
    /// The receiver's shirt number for a pass, `None` for a shot.
    pub to: Option<u8>,
    /// The physics step of the kick.
    pub step: u64,
    /// Whether a robot other than the kicker has touched the ball since.
    pub other_touch: bool,
}

/// The outcome of one resolved attempt.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Outcome {
    /// The kicker's team.
    pub team: Team,
    /// A pass (true) or a shot (false).
    pub pass: bool,
    /// Whether it succeeded.
    pub success: bool,
}

/// Follows the one attempt in flight, from its kick to its outcome. Time is counted in
/// physics steps; `steps_per_cycle` steps make a decision cycle, `hz` steps a second.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct AttemptTracker {
    /// The attempt in flight.
    pub pending: Option<Attempt>,
}

impl AttemptTracker {
    fn close(&mut self, success: bool) -> Option<Outcome> {
        self.pending.take().map(|a| Outcome {
            team: a.by.team,
            pass: a.to.is_some(),
            success,
        })
    }

    /// Robot `by` touched the ball (with its body, or by kicking it) at `step`. The kicker's
    /// own touches within a cycle of its kick are the kick itself and are ignored.
    pub fn touch(&mut self, by: RobotId, step: u64, steps_per_cycle: u32) -> Option<Outcome> {
        let a = self.pending.as_mut()?;
        if by == a.by {
            if step <= a.step + u64::from(steps_per_cycle) || a.to.is_none() {
                // A shot stays in flight while its kicker follows the ball.
                return None;
            }
            // The passer reached the ball again before the receiver.
            return self.close(false);
        }
        if by.team != a.by.team {
            return self.close(false);
        }
        match a.to {
            Some(to) => self.close(by.number == to),
            None => {
                a.other_touch = true;
                None
            }
        }
    }

    /// Robot `by` kicked the ball at `step`; `class` is what the kick is. A kick is also a
    /// touch: it may resolve the attempt in flight, then it opens its own. A kick by the
    /// same robot with no other touch since its last one replaces that attempt (one attempt
    /// per possession); any other open attempt is closed as failed.
    pub fn kick(
        &mut self,
        by: RobotId,
        class: KickClass,
        step: u64,
        steps_per_cycle: u32,
    ) -> Option<Outcome> {
        let mut out = None;
        match self.pending {
            Some(a) if a.by == by && !a.other_touch => self.pending = None,
            Some(a) if a.by == by => out = self.close(false),
            Some(_) => {
                out = self.touch(by, step, steps_per_cycle);
                if out.is_none() {
                    out = self.close(false);
                }
            }
            None => {}
        }
        let to = match class {
            KickClass::Shot => None,
            KickClass::Pass { to } => Some(to),
            KickClass::Other => return out,
        };
        self.pending = Some(Attempt {
            by,
            to,
            step,
            other_touch: false,
        });
        out
    }

    /// `scorer` scored: a shot of that team succeeds; anything else in flight fails.
    pub fn goal(&mut self, scorer: Team) -> Option<Outcome> {
        let a = self.pending?;
        self.close(a.to.is_none() && a.by.team == scorer)
    }

    /// The clock at `step`: an attempt past its window fails.
    pub fn tick(&mut self, step: u64, hz: f32, r: &MetricRules) -> Option<Outcome> {
        let a = self.pending?;
        let window = if a.to.is_some() {
            r.pass_window_s
        } else {
            r.shot_window_s
        };
        (step.saturating_sub(a.step) as f32 > window * hz).then(|| self.close(false))?
    }

    /// The referee re-placed the ball (kick-off, a stuck or escaped ball, the game's end):
    /// the attempt in flight fails.
    pub fn interrupt(&mut self) -> Option<Outcome> {
        self.close(false)
    }
}

/// The largest team size the contact matrix is laid out for.
const MAX_ROBOTS_PER_TEAM: usize = super::config::MAX_TEAM_SIZE;

fn slot(id: RobotId) -> usize {
    id.team.index() * MAX_ROBOTS_PER_TEAM + usize::from(id.number).saturating_sub(1)
}

/// Contact episodes between pairs of robots: a pair's new contact is a new episode only
/// after the pair has been apart for the gap.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactEpisodes {
    /// Per pair (upper triangle used): whether in contact now, and the step the last contact
    /// ended (`None`: never in contact).
    pairs: Vec<(bool, Option<u64>)>,
}

impl Default for ContactEpisodes {
    fn default() -> Self {
        let n = 2 * MAX_ROBOTS_PER_TEAM;
        ContactEpisodes {
            pairs: vec![(false, None); n * n],
        }
    }
}

impl ContactEpisodes {
    fn index(a: RobotId, b: RobotId) -> usize {
        let (i, j) = (slot(a).min(slot(b)), slot(a).max(slot(b)));
        i * 2 * MAX_ROBOTS_PER_TEAM + j
    }

    /// `a` and `b` came into contact at `step`: whether this begins a new episode
    /// (`gap_steps` or more since their last contact ended, or the first contact).
    pub fn started(&mut self, a: RobotId, b: RobotId, step: u64, gap_steps: u64) -> bool {
        let p = &mut self.pairs[Self::index(a, b)];
        let new = !p.0 && p.1.is_none_or(|end| step.saturating_sub(end) >= gap_steps);
        p.0 = true;
        new
    }

    /// `a` and `b` separated at `step`.
    pub fn stopped(&mut self, a: RobotId, b: RobotId, step: u64) {
        let p = &mut self.pairs[Self::index(a, b)];
        p.0 = false;
        p.1 = Some(step);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::logic::pitch::PitchSize;

    fn id(team: Team, number: u8) -> RobotId {
        RobotId { team, number }
    }

    const B1: RobotId = RobotId {
        team: Team::Blue,
        number: 1,
    };
    const B2: RobotId = RobotId {
        team: Team::Blue,
        number: 2,
    };
    const Y1: RobotId = RobotId {
        team: Team::Yellow,
        number: 1,
    };

    fn pitch() -> Pitch {
        Pitch::from_size(PitchSize::Middle, 5)
    }

    fn classify(ball: Vec2, v: Vec2, mates: &[(u8, Vec2)]) -> KickClass {
        classify_kick(
            Team::Blue,
            ball,
            v,
            mates,
            &pitch(),
            0.6,
            &MetricRules::default(),
        )
    }

    #[test]
    fn shots_need_the_zone_the_mouth_and_the_speed() {
        // 0.5 m out, straight at the goal centre (+x), fast: a shot.
        assert_eq!(
            classify(Vec2::new(0.6, 0.0), Vec2::new(2.0, 0.0), &[]),
            KickClass::Shot
        );
        // Same kick from the halfway line: outside the 0.77 m zone.
        assert_eq!(
            classify(Vec2::new(0.0, 0.0), Vec2::new(2.0, 0.0), &[]),
            KickClass::Other
        );
        // Wide of the post (0.2 m half-width): 0.5 m out aiming 0.35 m off-centre.
        assert_eq!(
            classify(Vec2::new(0.6, 0.0), Vec2::new(0.5, 0.35) * 4.0, &[]),
            KickClass::Other
        );
        // Too slow to reach the line within 3 s: 0.5 m needs more than 0.5·0.6/(1-e^-1.8).
        assert_eq!(
            classify(Vec2::new(0.6, 0.0), Vec2::new(0.3, 0.0), &[]),
            KickClass::Other
        );
        assert!(roll_distance(0.3, 0.6, 3.0) < 0.5 && roll_distance(0.4, 0.6, 3.0) > 0.5);
        // Away from the goal: never a shot.
        assert_eq!(
            classify(Vec2::new(0.6, 0.0), Vec2::new(-2.0, 0.0), &[]),
            KickClass::Other
        );
    }

    #[test]
    fn passes_need_a_teammate_near_the_line_at_a_pass_distance() {
        let ball = Vec2::new(-0.5, 0.0);
        let v = Vec2::new(0.0, 2.0);
        // Mate 2 on the line 0.6 m ahead, mate 3 0.1 m off it: the closer line wins.
        let mates = [(2, Vec2::new(-0.4, 0.6)), (3, Vec2::new(-0.5, 0.8))];
        assert_eq!(classify(ball, v, &mates), KickClass::Pass { to: 3 });
        // Too close (0.2 m) or too far (1.6 m), behind the ball, or off the lane: no pass.
        for at in [
            Vec2::new(-0.5, 0.2),
            Vec2::new(-0.5, 1.6),
            Vec2::new(-0.5, -0.6),
            Vec2::new(-0.2, 0.6),
        ] {
            assert_eq!(classify(ball, v, &[(2, at)]), KickClass::Other, "{at}");
        }
        // A shot is a shot even with a mate on its line.
        assert_eq!(
            classify(
                Vec2::new(0.6, 0.0),
                Vec2::new(2.0, 0.0),
                &[(2, Vec2::new(0.9, 0.0))]
            ),
            KickClass::Shot
        );
    }

    /// Runs `steps` ticks of the clock from `from`, returning the first outcome.
    fn run_clock(t: &mut AttemptTracker, from: u64, steps: u64) -> Option<Outcome> {
        let r = MetricRules::default();
        (from..from + steps).find_map(|s| t.tick(s, 60.0, &r))
    }

    #[test]
    fn a_shot_that_scores() {
        let mut t = AttemptTracker::default();
        assert_eq!(t.kick(B1, KickClass::Shot, 100, 6), None);
        // The kicker's own contact right after the kick and a teammate's touch do not end it.
        assert_eq!(t.touch(B1, 102, 6), None);
        assert_eq!(t.touch(B2, 130, 6), None);
        assert_eq!(run_clock(&mut t, 100, 100), None);
        assert_eq!(
            t.goal(Team::Blue),
            Some(Outcome {
                team: Team::Blue,
                pass: false,
                success: true
            })
        );
        assert!(t.pending.is_none());
    }

    #[test]
    fn a_blocked_shot_and_a_slow_one_fail() {
        let mut t = AttemptTracker::default();
        t.kick(B1, KickClass::Shot, 100, 6);
        let o = t.touch(Y1, 120, 6).expect("the keeper's touch ends it");
        assert!(!o.success && !o.pass);
        // A later goal no longer counts for that shot.
        assert_eq!(t.goal(Team::Blue), None);
        t.kick(B1, KickClass::Shot, 300, 6);
        let o = run_clock(&mut t, 300, 200).expect("3 s pass");
        assert!(!o.success);
    }

    #[test]
    fn repeated_kicks_of_one_possession_are_one_attempt() {
        let mut t = AttemptTracker::default();
        assert_eq!(t.kick(B1, KickClass::Shot, 100, 6), None);
        assert_eq!(t.kick(B1, KickClass::Shot, 130, 6), None);
        assert_eq!(t.kick(B1, KickClass::Shot, 160, 6), None);
        assert_eq!(t.pending.map(|a| a.step), Some(160), "the last kick counts");
        let o = t.goal(Team::Blue).unwrap();
        assert!(o.success);
        // After a teammate's touch, the kicker's next shot is a new attempt: the old one
        // fails.
        t.kick(B1, KickClass::Shot, 400, 6);
        t.touch(B2, 410, 6);
        let o = t
            .kick(B1, KickClass::Shot, 440, 6)
            .expect("the old attempt closes");
        assert!(!o.success);
        assert!(t.pending.is_some());
    }

    #[test]
    fn a_completed_pass_and_an_intercepted_one() {
        let mut t = AttemptTracker::default();
        t.kick(B1, KickClass::Pass { to: 2 }, 100, 6);
        assert_eq!(t.touch(B1, 103, 6), None, "the kick's own contact");
        let o = t.touch(B2, 140, 6).unwrap();
        assert!(o.pass && o.success);
        // Intercepted by an opponent.
        t.kick(B1, KickClass::Pass { to: 2 }, 200, 6);
        assert!(!t.touch(Y1, 230, 6).unwrap().success);
        // Reached by the wrong teammate.
        t.kick(B1, KickClass::Pass { to: 3 }, 300, 6);
        assert!(!t.touch(B2, 330, 6).unwrap().success);
        // Not reached within 2 s.
        t.kick(B1, KickClass::Pass { to: 2 }, 400, 6);
        assert!(!run_clock(&mut t, 400, 150).unwrap().success);
        // The receiver's own kick completes the pass and opens its own attempt.
        t.kick(B1, KickClass::Pass { to: 2 }, 600, 6);
        let o = t.kick(B2, KickClass::Shot, 640, 6).unwrap();
        assert!(o.pass && o.success);
        assert_eq!(t.pending.map(|a| a.by), Some(B2));
        // A goal while a pass is in flight is not the pass's success.
        t.interrupt();
        t.kick(B1, KickClass::Pass { to: 2 }, 700, 6);
        assert!(!t.goal(Team::Blue).unwrap().success);
    }

    #[test]
    fn one_long_contact_is_one_episode() {
        let mut c = ContactEpisodes::default();
        let (a, b) = (id(Team::Blue, 2), id(Team::Blue, 5));
        assert!(c.started(a, b, 10, 30));
        // Contact flickers within the episode (the solver separates and rejoins them).
        c.stopped(a, b, 20);
        assert!(!c.started(b, a, 25, 30));
        c.stopped(a, b, 200);
        // Apart for less than 0.5 s (30 steps): still the same episode.
        assert!(!c.started(a, b, 220, 30));
        c.stopped(a, b, 240);
        // Apart for 0.5 s: a new one.
        assert!(c.started(a, b, 270, 30));
        // Other pairs are independent.
        assert!(c.started(a, id(Team::Yellow, 11), 271, 30));
    }
}

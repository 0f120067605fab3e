//! The eight Action Selection Priority Levels and the rule ε that picks one (SPEC sections 3
//! and 4; paper section 2.1, equation 1):
//!
//! ```text
//! ASPL(t) = ε(RP_Q(t), RP_T(t), AR_B(t), AR_G(t))                      (1)
//! ```
//!
//! The paper leaves ε open ("determined according to the environment"). The project's ε is
//! data: an ordered list of [`Rule`]s, each a conjunction of [`Condition`]s over the
//! potentials; the first rule whose conditions all hold gives the level. Every threshold the
//! conditions use lives in [`Thresholds`], so the panel and the config can tune them.
//!
//! Each level owns a 5 × 5 subspace of actions: a direction offset `DP(d)` added to the
//! level's reference direction and a force `FP(f)` (SPEC section 3):
//!
//! ```text
//! DP = {−π/2, −π/4, 0, π/4, π/2}      FP = {0, F_max/4, F_max/2, 3F_max/4, F_max}
//! ```
//!
//! (The extracted paper lists DP out of order; the set is read sorted.)

use std::f32::consts::FRAC_PI_4;

use serde::{Deserialize, Serialize};

use super::field::{
    LocalView, PotentialWeights, Potentials, ball_attraction, nearest_opponent_repulsion,
    opponent_repulsion,
};
use super::pitch::{Pitch, Team};

/// Number of levels.
pub const LEVELS: usize = 8;
/// Number of direction offsets in DP.
pub const DIRECTIONS: usize = 5;
/// Number of forces in FP.
pub const FORCES: usize = 5;
/// Actions in one level's subspace: |DP| × |FP| = 25.
pub const SUBSPACE: usize = DIRECTIONS * FORCES;
/// The whole action space of the pure-Q baseline: 8 × 25 = 200.
pub const ALL_ACTIONS: usize = LEVELS * SUBSPACE;
/// The neutral parameters of a level (offset 0, force 3 F_max / 4), used by an ASPL robot in a
/// state its table has never seen (SPEC section 6).
pub const NEUTRAL_ACTION: usize = action_index(2, 3);

/// The direction offsets DP, radians.
pub const DP: [f32; DIRECTIONS] = [
    -2.0 * FRAC_PI_4,
    -FRAC_PI_4,
    0.0,
    FRAC_PI_4,
    2.0 * FRAC_PI_4,
];
/// The forces FP as fractions of F_max (or of the maximum kick speed for kicking levels).
pub const FP: [f32; FORCES] = [0.0, 0.25, 0.5, 0.75, 1.0];

/// Index of the action (d, f) inside a level's subspace: `d · 5 + f`.
pub const fn action_index(d: usize, f: usize) -> usize {
    d * FORCES + f
}

/// Splits a subspace index back into (d, f).
pub const fn action_parts(a: usize) -> (usize, usize) {
    (a / FORCES, a % FORCES)
}

/// The eight levels of Table 1, in the project's reading of the damaged table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Level {
    /// 1: kick the ball towards the opponent goal.
    KickToGoal,
    /// 2: kick the ball away from the own goal (clearance).
    KickAway,
    /// 3: push the ball towards the opponent goal with the body.
    Dribble,
    /// 4: run to the ball.
    DashToBall,
    /// 5: escape along the summed repulsion of the opponents.
    AvoidOpponent,
    /// 6: run towards the opponent goal (a support run).
    DashToGoal,
    /// 7: search ball and goal: take the home position in the formation.
    Search,
    /// 8: pass the ball to a teammate.
    Pass,
}

impl Level {
    /// All levels in number order.
    pub const ALL: [Level; LEVELS] = [
        Level::KickToGoal,
        Level::KickAway,
        Level::Dribble,
        Level::DashToBall,
        Level::AvoidOpponent,
        Level::DashToGoal,
        Level::Search,
        Level::Pass,
    ];

    /// Zero-based index (level number − 1).
    pub fn index(self) -> usize {
        self as usize
    }

    /// The level with a zero-based index, 0 to 7 (a larger one is a bug, and panics).
    pub fn from_index(i: usize) -> Level {
        Level::ALL[i]
    }

    /// The paper's level number, 1 to 8.
    pub fn number(self) -> u8 {
        self as u8 + 1
    }

    /// The paper's name of the level.
    pub fn name(self) -> &'static str {
        match self {
            Level::KickToGoal => "Kick-Ball-to-Goal",
            Level::KickAway => "Kick-Away",
            Level::Dribble => "Dribble-Ball",
            Level::DashToBall => "Dash-to-Ball",
            Level::AvoidOpponent => "Avoid-Opponent",
            Level::DashToGoal => "Dash-to-Goal",
            Level::Search => "Search-Ball/Goal",
            Level::Pass => "Pass-Ball-to-Teammate",
        }
    }

    /// Whether the level's action is a kick (its force is a kick speed).
    pub fn is_kick(self) -> bool {
        matches!(self, Level::KickToGoal | Level::KickAway | Level::Pass)
    }
}

/// The tunable thresholds of the rule ε. Potentials are the weighted values of
/// [`super::field::potentials`], so a threshold reads as a distance: AR_B ≥ 2/d means "within
/// d of the ball" at weight 1.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Thresholds {
    /// "Has the ball": AR_B at or above this (default 20: within 0.10 m).
    pub possession_ar_b: f32,
    /// "Close to the goal" (shoot): AR_G at or above this (default 1.5: within 1.33 m).
    pub shoot_ar_g: f32,
    /// "Close to the goal" also needs the robot within this fraction of the pitch length of
    /// the opponent goal centre (0.35 is Table 2's shooting zone, `metrics.shot_zone`); 0
    /// sets no such limit (the paper's AR_G threshold alone, the default). On the small
    /// pitch AR_G ≥ 1.5 holds within 1.33 m, nearly all of its 1.5 m length.
    pub shoot_zone: f32,
    /// "Opponents press": RP_Q at or above this (default 3.5: one opponent within 0.29 m).
    pub press_rp_q: f32,
    /// "An opponent is very close" (avoid): RP_Q at or above this (default 6.5: 0.15 m).
    pub avoid_rp_q: f32,
    /// The own defensive zone: the ball within this fraction of the pitch length from the
    /// own goal line (default 0.33).
    pub defensive_zone: f32,
    /// A teammate is "less pressed" when its RP_Q is lower than the robot's by this margin.
    pub pass_margin: f32,
}

impl Default for Thresholds {
    fn default() -> Self {
        Thresholds {
            possession_ar_b: 20.0,
            shoot_ar_g: 1.5,
            shoot_zone: 0.0,
            press_rp_q: 3.5,
            avoid_rp_q: 6.5,
            defensive_zone: 0.33,
            pass_margin: 1.0,
        }
    }
}

/// One condition of a rule, evaluated against a [`RuleContext`] and the [`Thresholds`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Condition {
    /// AR_B ≥ possession threshold.
    HasBall,
    /// AR_B < possession threshold.
    NoBall,
    /// AR_G ≥ shoot threshold.
    NearGoal,
    /// RP_Q ≥ press threshold.
    Pressed,
    /// RP_Q < press threshold.
    NotPressed,
    /// The ball is in the own defensive zone.
    BallInDefensiveZone,
    /// The ball is in the attacking half.
    BallInAttackingHalf,
    /// A visible teammate's RP_Q is below the robot's by at least the pass margin.
    TeammateLessPressed,
    /// The robot has the highest AR_B among itself and the teammates it sees (ties go to the
    /// lower shirt number): it is the one that should go for the ball.
    NearestToBall,
    /// RP_Q ≥ avoid threshold.
    OpponentVeryClose,
    /// The robot keeps goal (see [`RuleConfig::keeper`]).
    IsKeeper,
    /// The robot does not keep goal.
    NotKeeper,
    /// Among itself and its visible teammates, leaving out the one that goes for the ball,
    /// the robot is nearest the opponent goal (highest AR_G; ties to the lower shirt
    /// number): the one support run at a time.
    BestSupport,
    /// The robot has the second highest AR_B among itself and the teammates it sees (ties to
    /// the lower shirt number): the one that would go for the ball next.
    SecondNearestToBall,
    /// A visible opponent is at least as near the ball as the team's nearest robot (by AR_B,
    /// among those this robot sees): the ball is contested.
    BallContested,
}

/// What "opponents press" measures (the conditions `Pressed`, `NotPressed`,
/// `OpponentVeryClose` and `TeammateLessPressed`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum PressMeasure {
    /// RP_Q summed over every visible opponent (five distant opponents read as one close
    /// one).
    Sum,
    /// The largest single RP_Qi, the nearest opponent's: the paper's equation 1 lists RP_Qi
    /// per opponent, so a threshold reads as one opponent's distance.
    Nearest,
}

/// One rule of ε: if every condition holds, the robot takes `level`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rule {
    /// All must hold (an empty list always holds).
    pub when: Vec<Condition>,
    /// The level chosen.
    pub level: Level,
}

/// The rule ε: thresholds and the ordered rule list. If no rule matches, the level is
/// [`Level::Search`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RuleConfig {
    /// Thresholds used by the conditions.
    pub thresholds: Thresholds,
    /// What the press conditions measure.
    pub press: PressMeasure,
    /// Robot 1 of a team of [`Self::keeper_from`] or more keeps goal: `IsKeeper` holds for it,
    /// and its home (where Search takes it) is its kick-off spot in the goal mouth, or with
    /// [`Self::keeper_in_goal`] off a guard spot on the line from its goal centre to the ball.
    pub keeper: bool,
    /// The smallest team with a keeper (its kick-off spot in goal, and the role when
    /// [`Self::keeper`] is on); the paper's MiroSot team of 5 has one. Default 4: at 3 v 3 all
    /// three robots play in the field.
    pub keeper_from: usize,
    /// Field players' homes shift along the pitch by this fraction of the ball's x (0, the
    /// default: the fixed formation), so Search keeps the team's shape around the ball.
    pub home_follows_ball: f32,
    /// The keeper's home is its kick-off spot in the goal mouth (true, the default) or a guard
    /// spot 30 % of the goal width out on the line from its goal centre to the ball (false).
    ///
    /// Every build before `docs/ABLATIONS.md` round 36 played fixed homes and the keeper in
    /// its goal mouth whatever the config said (the drive read the kick-off spot, not the
    /// home the robot perceives), so the defaults are what every earlier study measured.
    /// Round 36 measured the other readings: a stronger untrained team, and less learning.
    /// Always written, so a file names what it played: a file without it is from a build
    /// that played the keeper in goal, which is what it reads as.
    pub keeper_in_goal: bool,
    /// Field players' homes guard the lane from the own goal to the ball (false, the default:
    /// the formation's kick-off spots). On, the formation turns about the own goal centre
    /// to face the ball (by at most 60°) and draws towards that goal as the ball comes into
    /// the own half (scaled by the ball's distance from the goal centre over half the pitch
    /// length, at least [`Self::lane_least_scale`]): the robots that Search stand, each on its own spot, between
    /// the ball and the goal, and none of them goes for the ball, so teammates' actions still
    /// do not overlap. A reading of Search-Ball/Goal's home, which the paper leaves open
    /// (`docs/ABLATIONS.md` round 45). The keeper keeps [`Self::keeper_in_goal`]'s home.
    #[serde(skip_serializing_if = "crate::logic::config::is_zero")]
    pub lane_homes: bool,
    /// With [`Self::lane_homes`], the least factor the formation is drawn in by, in (0, 1]
    /// (1: it only turns). Default 0.3.
    #[serde(skip_serializing_if = "is_default_lane_scale")]
    pub lane_least_scale: f32,
    /// Ordered rules; the first match wins.
    pub rules: Vec<Rule>,
}

/// [`RuleConfig::lane_least_scale`]'s default.
pub const DEFAULT_LANE_LEAST_SCALE: f32 = 0.3;

fn is_default_lane_scale(s: &f32) -> bool {
    *s == DEFAULT_LANE_LEAST_SCALE
}

impl RuleConfig {
    /// Whether a team of `size` robots has a keeper's spot (robot 1, in its goal).
    pub fn has_keeper(&self, size: usize) -> bool {
        size >= self.keeper_from
    }
}

impl Default for RuleConfig {
    /// SPEC section 4, read as the project does (README, "The rule ε"): "pressed" is the
    /// nearest opponent's RP_Qi (the paper's equation 1 lists RP_Qi per opponent); robot 1
    /// of a team of four or more keeps goal; only one robot makes the support run to the
    /// opponent goal (the method's premise, no overlap of teammates' actions, beyond level
    /// 4); homes are the formation's kick-off spots, the keeper's in its goal mouth (round
    /// 36: what every earlier study played, and the reading that learns). A robot that has the ball
    /// but matched none of the ball rules keeps dribbling rather than walking away from it.
    /// `docs/configs/legacy.ron` holds the project's earlier rule.
    fn default() -> Self {
        use Condition::*;
        let rule = |when: &[Condition], level| Rule {
            when: when.to_vec(),
            level,
        };
        RuleConfig {
            thresholds: Thresholds::default(),
            press: PressMeasure::Nearest,
            keeper: true,
            keeper_from: 4,
            home_follows_ball: 0.0,
            keeper_in_goal: true,
            lane_homes: false,
            lane_least_scale: DEFAULT_LANE_LEAST_SCALE,
            rules: vec![
                rule(&[IsKeeper, HasBall], Level::KickAway),
                rule(
                    &[IsKeeper, NearestToBall, BallInDefensiveZone],
                    Level::DashToBall,
                ),
                rule(&[IsKeeper], Level::Search),
                rule(&[HasBall, NearGoal], Level::KickToGoal),
                rule(&[HasBall, BallInDefensiveZone, Pressed], Level::KickAway),
                rule(&[HasBall, NotPressed], Level::Dribble),
                rule(&[HasBall, Pressed, TeammateLessPressed], Level::Pass),
                rule(&[HasBall], Level::Dribble),
                rule(&[NoBall, NearestToBall], Level::DashToBall),
                rule(&[NoBall, OpponentVeryClose], Level::AvoidOpponent),
                rule(
                    &[NoBall, BallInAttackingHalf, BestSupport],
                    Level::DashToGoal,
                ),
                rule(&[], Level::Search),
            ],
        }
    }
}

/// Everything ε looks at, derived from one robot's view and potentials.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RuleContext {
    /// The robot's potentials.
    pub potentials: Potentials,
    /// The ball's x in the robot's attack frame, −1 (own goal line) to +1.
    pub ball_attack_x: f32,
    /// Whether the robot has the highest AR_B among itself and its visible teammates.
    pub nearest_to_ball: bool,
    /// The least-pressed visible teammate: (shirt number, its press).
    pub free_teammate: Option<(u8, f32)>,
    /// The robot's press: RP_Q or its nearest opponent's RP_Qi ([`PressMeasure`]).
    pub press: f32,
    /// Whether the robot keeps goal.
    pub keeper: bool,
    /// Whether the robot is its team's one support runner (see [`Condition::BestSupport`]).
    pub best_support: bool,
    /// Whether the robot is second nearest the ball (see [`Condition::SecondNearestToBall`]).
    pub second_to_ball: bool,
    /// Whether an opponent is as near the ball as the team's nearest robot
    /// (see [`Condition::BallContested`]).
    pub ball_contested: bool,
    /// The robot's distance to the opponent goal centre, in pitch lengths.
    pub goal_distance_lengths: f32,
}

/// Builds the [`RuleContext`] of a robot. Teammates' AR_B, AR_G and press are computed from
/// what this robot sees, with the same weights, so the comparison is like with like.
pub fn rule_context(
    view: &LocalView,
    potentials: &Potentials,
    pitch: &Pitch,
    w: &PotentialWeights,
    press: PressMeasure,
) -> RuleContext {
    let team = view.team.unwrap_or(Team::Blue);
    let press_at = |p| match press {
        PressMeasure::Sum => opponent_repulsion(p, &view.opponents, w),
        PressMeasure::Nearest => nearest_opponent_repulsion(p, &view.opponents, w),
    };
    // The robot that goes for the ball: the highest AR_B, ties to the lower shirt number;
    // and the next one for it (`second`), by the same order.
    let ranks_above = |(n, ar): (u8, f32), (m, best): (u8, f32)| ar > best || (ar == best && n < m);
    let mut chaser = (view.number, potentials.ar_b);
    let mut second: Option<(u8, f32)> = None;
    let mut free: Option<(u8, f32)> = None;
    for &(number, t) in &view.teammates {
        let candidate = (number, ball_attraction(t, view.ball, w));
        if ranks_above(candidate, chaser) {
            second = Some(chaser);
            chaser = candidate;
        } else if second.is_none_or(|s| ranks_above(candidate, s)) {
            second = Some(candidate);
        }
        let p = press_at(t);
        // Strictly lower wins, so ties keep the lowest shirt number (teammates come sorted).
        if free.is_none_or(|(_, q)| p < q) {
            free = Some((number, p));
        }
    }
    let nearest = chaser.0 == view.number;
    let ball_contested = view
        .opponents
        .iter()
        .any(|&o| ball_attraction(o, view.ball, w) >= chaser.1);
    // The support runner: nearest the opponent goal among the others.
    let goal_attraction =
        |p: bevy::math::Vec2| w.goal * 2.0 / p.distance(view.goal).max(w.min_distance_m);
    let best_support = !nearest
        && view.teammates.iter().all(|&(number, t)| {
            let ar = goal_attraction(t);
            number == chaser.0
                || ar < potentials.ar_g
                || (ar == potentials.ar_g && number > view.number)
        });
    RuleContext {
        potentials: *potentials,
        ball_attack_x: pitch.attack_x(team, view.ball.x),
        nearest_to_ball: nearest,
        free_teammate: free,
        press: match press {
            PressMeasure::Sum => potentials.rp_q,
            PressMeasure::Nearest => potentials.rp_q_max,
        },
        keeper: view.keeper,
        best_support,
        second_to_ball: second.is_some_and(|(n, _)| n == view.number),
        ball_contested,
        goal_distance_lengths: view.me.distance(view.goal) / pitch.length_m,
    }
}

impl Condition {
    /// Whether this condition holds.
    pub fn holds(self, c: &RuleContext, th: &Thresholds) -> bool {
        let p = &c.potentials;
        match self {
            Condition::HasBall => p.ar_b >= th.possession_ar_b,
            Condition::NoBall => p.ar_b < th.possession_ar_b,
            Condition::NearGoal => {
                p.ar_g >= th.shoot_ar_g
                    && (th.shoot_zone <= 0.0 || c.goal_distance_lengths <= th.shoot_zone)
            }
            Condition::Pressed => c.press >= th.press_rp_q,
            Condition::NotPressed => c.press < th.press_rp_q,
            Condition::BallInDefensiveZone => c.ball_attack_x < -1.0 + 2.0 * th.defensive_zone,
            Condition::BallInAttackingHalf => c.ball_attack_x > 0.0,
            Condition::TeammateLessPressed => c
                .free_teammate
                .is_some_and(|(_, press)| press + th.pass_margin <= c.press),
            Condition::NearestToBall => c.nearest_to_ball,
            Condition::OpponentVeryClose => c.press >= th.avoid_rp_q,
            Condition::IsKeeper => c.keeper,
            Condition::NotKeeper => !c.keeper,
            Condition::BestSupport => c.best_support,
            Condition::SecondNearestToBall => c.second_to_ball,
            Condition::BallContested => c.ball_contested,
        }
    }
}

/// The rule ε: the level of the first rule whose conditions all hold, else Search.
pub fn select_level(c: &RuleContext, rule: &RuleConfig) -> Level {
    rule.rules
        .iter()
        .find(|r| r.when.iter().all(|cond| cond.holds(c, &rule.thresholds)))
        .map_or(Level::Search, |r| r.level)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::logic::field::potentials;
    use crate::logic::pitch::PitchSize;
    use bevy::math::Vec2;

    /// The earlier rule, as `docs/configs/legacy.ron` (the file users run) writes it.
    fn legacy_rule() -> RuleConfig {
        crate::logic::config::SimConfig::from_ron(include_str!("../../docs/configs/legacy.ron"))
            .expect("legacy.ron is a valid config")
            .rule
    }

    /// A Blue robot at `me` on the middle pitch, with the ball, opponents and teammates.
    fn level_at(me: Vec2, ball: Vec2, opponents: &[Vec2], mates: &[Vec2]) -> Level {
        let pitch = Pitch::from_size(PitchSize::Middle, 5);
        let view = LocalView {
            team: Some(Team::Blue),
            number: 1,
            me,
            ball,
            goal: pitch.opponent_goal(Team::Blue),
            own_goal: pitch.own_goal(Team::Blue),
            opponents: opponents.to_vec(),
            teammates: mates
                .iter()
                .enumerate()
                .map(|(i, t)| (i as u8 + 2, *t))
                .collect(),
            ..LocalView::default()
        };
        let w = PotentialWeights::default();
        let p = potentials(&view, &w);
        select_level(
            &rule_context(&view, &p, &pitch, &w, PressMeasure::Sum),
            &legacy_rule(),
        )
    }

    fn v(x: f32, y: f32) -> Vec2 {
        Vec2::new(x, y)
    }

    #[test]
    fn level_1_ball_near_the_opponent_goal() {
        assert_eq!(
            level_at(v(0.6, 0.0), v(0.65, 0.0), &[], &[]),
            Level::KickToGoal
        );
    }

    #[test]
    fn the_shooting_zone_limits_near_goal_on_the_small_pitch() {
        // On the 1.5 m pitch a robot with the ball 1.2 m from the opponent goal centre is
        // "near goal" by AR_G >= 1.5 alone (1.33 m); with shoot_zone 0.35 (0.525 m) it is
        // not, and it dribbles; 0.4 m from the goal it shoots either way.
        let pitch = Pitch::from_size(PitchSize::Small, 3);
        let goal = pitch.opponent_goal(Team::Blue);
        let level = |me: Vec2, zone: f32| {
            let view = LocalView {
                team: Some(Team::Blue),
                number: 1,
                me,
                ball: me + v(0.05, 0.0),
                goal,
                own_goal: pitch.own_goal(Team::Blue),
                ..LocalView::default()
            };
            let w = PotentialWeights::default();
            let p = potentials(&view, &w);
            let mut rule = RuleConfig::default();
            rule.thresholds.shoot_zone = zone;
            select_level(
                &rule_context(&view, &p, &pitch, &w, PressMeasure::Nearest),
                &rule,
            )
        };
        let far = goal - v(1.2, 0.0);
        let near = goal - v(0.4, 0.0);
        assert_eq!(level(far, 0.0), Level::KickToGoal);
        assert_eq!(level(far, 0.35), Level::Dribble);
        assert_eq!(level(near, 0.0), Level::KickToGoal);
        assert_eq!(level(near, 0.35), Level::KickToGoal);
    }

    #[test]
    fn level_2_pressed_in_own_defensive_zone() {
        let l = level_at(v(-0.8, 0.2), v(-0.75, 0.2), &[v(-0.6, 0.2)], &[]);
        assert_eq!(l, Level::KickAway);
    }

    #[test]
    fn level_3_free_ball_in_midfield() {
        assert_eq!(
            level_at(v(-0.3, 0.0), v(-0.25, 0.0), &[], &[]),
            Level::Dribble
        );
    }

    #[test]
    fn the_second_robot_joins_only_a_contested_ball() {
        // Robot 1 at (0, 0), a mate nearer the ball at (0.2, 0), another further at (-0.6, 0).
        // With the rule of docs/ablations/s29.second.ron, robot 1 goes for the ball when an
        // opponent is as near it as the mate, and not otherwise.
        let pitch = Pitch::from_size(PitchSize::Middle, 5);
        let context = |me: Vec2, opponents: &[Vec2]| {
            let view = LocalView {
                team: Some(Team::Blue),
                number: 1,
                me,
                ball: v(0.3, 0.0),
                goal: pitch.opponent_goal(Team::Blue),
                own_goal: pitch.own_goal(Team::Blue),
                opponents: opponents.to_vec(),
                teammates: vec![(2, v(0.2, 0.0)), (3, v(-0.6, 0.0))],
                ..LocalView::default()
            };
            let w = PotentialWeights::default();
            let p = potentials(&view, &w);
            rule_context(&view, &p, &pitch, &w, PressMeasure::Nearest)
        };
        // The arm of docs/ablations/ (ABLATIONS round 29), as users run it.
        let rule = crate::logic::config::SimConfig::from_ron(include_str!(
            "../../docs/ablations/s29.second.ron"
        ))
        .expect("s29.second.ron is a valid config")
        .rule;
        let free = context(v(0.0, 0.0), &[v(-0.5, 0.6)]);
        assert!(free.second_to_ball && !free.ball_contested && !free.nearest_to_ball);
        assert_ne!(select_level(&free, &rule), Level::DashToBall);
        let contested = context(v(0.0, 0.0), &[v(0.33, 0.0)]);
        assert!(contested.second_to_ball && contested.ball_contested);
        assert_eq!(select_level(&contested, &rule), Level::DashToBall);
        // The third robot stays out of it, contested or not.
        let third = context(v(-0.8, 0.0), &[v(0.33, 0.0)]);
        assert!(!third.second_to_ball && third.ball_contested);
        assert_ne!(select_level(&third, &rule), Level::DashToBall);
        // The default rule has no such rule: robot 1 leaves the ball to its mate.
        assert_ne!(
            select_level(&contested, &RuleConfig::default()),
            Level::DashToBall
        );
    }

    #[test]
    fn level_4_the_nearest_teammate_goes() {
        assert_eq!(
            level_at(v(0.0, 0.0), v(0.3, 0.0), &[], &[v(-0.5, 0.3)]),
            Level::DashToBall
        );
    }

    #[test]
    fn level_5_avoid_when_a_nearer_mate_goes_and_an_opponent_is_close() {
        let l = level_at(
            v(-0.2, -0.4),
            v(0.3, 0.3),
            &[v(-0.1, -0.4)],
            &[v(0.25, 0.3)],
        );
        assert_eq!(l, Level::AvoidOpponent);
    }

    #[test]
    fn level_6_support_run_when_the_ball_is_forward() {
        assert_eq!(
            level_at(v(0.0, -0.5), v(0.5, 0.3), &[], &[v(0.45, 0.3)]),
            Level::DashToGoal
        );
    }

    #[test]
    fn level_7_home_when_the_ball_is_back() {
        assert_eq!(
            level_at(v(0.0, -0.5), v(-0.5, 0.3), &[], &[v(-0.45, 0.3)]),
            Level::Search
        );
    }

    #[test]
    fn level_8_pass_when_pressed_and_a_mate_is_free() {
        let l = level_at(
            v(-0.3, 0.0),
            v(-0.25, 0.0),
            &[v(-0.15, 0.1)],
            &[v(-0.1, -0.6)],
        );
        assert_eq!(l, Level::Pass);
    }

    #[test]
    fn teammates_do_not_all_rush_the_ball() {
        // Three teammates around a loose ball: exactly one dashes to it.
        let ball = v(0.1, 0.1);
        let robots = [v(0.0, 0.0), v(-0.3, 0.2), v(0.4, -0.3)];
        let dashing = robots
            .iter()
            .enumerate()
            .filter(|&(i, me)| {
                let mates: Vec<Vec2> = robots
                    .iter()
                    .enumerate()
                    .filter(|&(j, _)| j != i)
                    .map(|(_, t)| *t)
                    .collect();
                level_at(*me, ball, &[], &mates) == Level::DashToBall
            })
            .count();
        assert_eq!(dashing, 1);
    }

    #[test]
    fn empty_rule_list_falls_back_to_search() {
        let c = RuleContext::default();
        let rule = RuleConfig {
            rules: vec![],
            ..RuleConfig::default()
        };
        assert_eq!(select_level(&c, &rule), Level::Search);
    }

    #[test]
    fn action_indices_round_trip() {
        for a in 0..SUBSPACE {
            let (d, f) = action_parts(a);
            assert_eq!(action_index(d, f), a);
        }
        assert_eq!(action_parts(NEUTRAL_ACTION), (2, 3));
        assert_eq!(DP[2], 0.0);
        assert_eq!(FP[3], 0.75);
    }
}

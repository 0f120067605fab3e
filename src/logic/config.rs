//! The one configuration of a match, as a serde struct read from RON, and its validation.
//!
//! `aspl-soccer config` prints [`DEFAULT_CONFIG_RON`], the commented default; a test keeps it
//! equal to [`SimConfig::default`]. Every field has a default, so a config file only needs the
//! fields it changes; unknown fields are errors, and [`SimConfig::validate`] names any field
//! whose value is out of range together with the range allowed.

use std::fmt;

use serde::{Deserialize, Serialize};
use thiserror::Error;

use super::action::{Noise, RobotParams};
use super::aspl::{LEVELS, Level, RuleConfig};
use super::attempts::MetricRules;
use super::discretize::StateEncoding;
use super::field::PotentialWeights;
use super::pitch::{Pitch, PitchSize, RobotId, Team};
use super::qlearning::{LearnConfig, NeutralProblem};
use super::team::PerTeam;

/// The commented default configuration, as printed by `aspl-soccer config`.
pub static DEFAULT_CONFIG_RON: &str = include_str!("default_config.ron");

/// The largest team size allowed.
pub const MAX_TEAM_SIZE: usize = 11;

/// How a team chooses its actions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TeamKind {
    /// Q-learning inside the ASPL subspace; robots learn one at a time (SPEC 6).
    Aspl,
    /// Pure Q-learning over all 200 actions with one shared table (policy sharing).
    Q,
    /// Every robot chases the ball and kicks at the goal.
    Scripted,
    /// Uniformly random level and parameters at every decision.
    Random,
    /// One robot driven from the keyboard (desktop app only); the others stand still.
    Human,
    /// Every robot's action comes from outside at each decision cycle (the Python API,
    /// [`crate::sim::Session::act`]); a robot given nothing plays its level's neutral
    /// action.
    External,
}

impl TeamKind {
    /// Every kind, for listings and error messages.
    pub const ALL: [TeamKind; 6] = [
        TeamKind::Aspl,
        TeamKind::Q,
        TeamKind::Scripted,
        TeamKind::Random,
        TeamKind::Human,
        TeamKind::External,
    ];

    /// The name used in files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            TeamKind::Aspl => "aspl",
            TeamKind::Q => "q",
            TeamKind::Scripted => "scripted",
            TeamKind::Random => "random",
            TeamKind::Human => "human",
            TeamKind::External => "external",
        }
    }

    /// Whether this kind keeps a Q-table that can learn and be saved.
    pub fn learns(self) -> bool {
        matches!(self, TeamKind::Aspl | TeamKind::Q)
    }

    /// Whether this kind can stand in for a team in a sparring game: it keeps no tables and
    /// needs no one outside (see [`Sparring`]).
    pub fn can_stand_in(self) -> bool {
        matches!(self, TeamKind::Scripted | TeamKind::Random)
    }
}

impl fmt::Display for TeamKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for TeamKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        TeamKind::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| {
                let names: Vec<_> = TeamKind::ALL.iter().map(|k| k.name()).collect();
                format!(
                    "unknown team kind `{s}`: expected one of {}",
                    names.join(", ")
                )
            })
    }
}

/// One side of the match.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TeamConfig {
    /// How the team plays.
    pub kind: TeamKind,
    /// Robots on the pitch, 1 to 11.
    pub size: usize,
    /// How many of the team's robots, from number 1 up, take their actions from outside
    /// (as a team of kind `external` does) while the others play `kind`: a learner in
    /// Python with teammates of another kind. 0 (the default) to `size`.
    #[serde(skip_serializing_if = "is_zero")]
    pub external: usize,
}

/// For `skip_serializing_if`: a field at its zero default is left out of the file, so files
/// written before the field existed and files written after it without it are the same.
pub(crate) fn is_zero<T: Default + PartialEq>(n: &T) -> bool {
    *n == T::default()
}

/// Rules of the referee.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RefereeConfig {
    /// A ball no robot has touched for this long (s) is re-placed on a free-ball spot.
    pub stuck_ball_s: f32,
}

impl Default for RefereeConfig {
    fn default() -> Self {
        RefereeConfig { stuck_ball_s: 10.0 }
    }
}

/// Everything that defines a match. Same config and seed, same match, bit for bit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SimConfig {
    /// Seed of every random draw of the match.
    pub seed: u64,
    /// Pitch size (Auto picks it from the team size).
    pub pitch: PitchSize,
    /// The blue team (defends −x).
    pub blue: TeamConfig,
    /// The yellow team (defends +x).
    pub yellow: TeamConfig,
    /// Decision cycles per game (paper: "time period 3000").
    pub cycles_per_game: u32,
    /// Physics steps per decision cycle (6 at 60 Hz: a 100 ms cycle).
    pub steps_per_cycle: u32,
    /// Physics steps per simulated second.
    pub physics_hz: f32,
    /// Rapier's solver iterations per step (rapier's default is 4). Contacts here are
    /// robots and a ball sliding on a plane, with no stacks to keep upright: 2 resolve them
    /// without visible overlap, at about half the solver's cost.
    pub solver_iterations: usize,
    /// Start every game in a fresh rapier world (and the ball unrolled), so a game plays the
    /// same whatever came before it and a match continued from a checkpoint keeps its bits.
    /// `false`: rapier's caches carry over from game to game (the earlier behaviour).
    pub fresh_physics_each_game: bool,
    /// How far a robot sees other robots (m); `None` sees the whole pitch.
    pub view_range_m: Option<f32>,
    /// Robot and kick physics.
    pub robot: RobotParams,
    /// The world's noise on kicks and motors.
    pub noise: Noise,
    /// The coefficients of the potentials.
    pub potentials: PotentialWeights,
    /// The rule ε mapping potentials to a level.
    pub rule: RuleConfig,
    /// How a robot's view becomes a discrete state.
    pub state: StateEncoding,
    /// Learning hyper-parameters (of every team that learns, unless `q_learning` is set).
    pub learning: LearnConfig,
    /// The learning hyper-parameters of pure-Q teams (`q`), when they are to differ from
    /// `learning`'s: a whole [`LearnConfig`], so its fields not given take their defaults, not
    /// `learning`'s. `None`: pure Q learns and plays by `learning`, as ASPL does. With it an
    /// arm can change ASPL's learner and keep its opponent's (ABLATIONS round 40), or give
    /// the baseline its own hyper-parameters.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub q_learning: Option<LearnConfig>,
    /// Referee rules.
    pub referee: RefereeConfig,
    /// What counts as a shot, a pass and a collision (Table 2).
    pub metrics: MetricRules,
    /// Training games against a fixed sparring partner between the head-to-head games
    /// (`None`: every game is head to head, as in the paper). Read by `train` and
    /// `experiment`, not by evaluation.
    pub sparring: Option<Sparring>,
}

/// Sparring games: in every `every`-th game one side is played by `kind` instead of its own
/// team, whose tables sit the game out untouched. The side alternates: the first sparring
/// game stands in for yellow (so blue trains against `kind`), the next for blue, and so on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sparring {
    /// The stand-in: `scripted` or `random` (a kind without tables).
    pub kind: TeamKind,
    /// Every `every`-th game is a sparring game (1: every game; 2: games 2, 4, 6, ...).
    pub every: u32,
}

impl Sparring {
    /// The side `kind` plays in game `game` (from 0), if it is a sparring game.
    pub fn stands_in(&self, game: u32) -> Option<Team> {
        let every = self.every.max(1);
        if !(game + 1).is_multiple_of(every) {
            return None;
        }
        Some(if (game / every).is_multiple_of(2) {
            Team::Yellow
        } else {
            Team::Blue
        })
    }
}

impl Default for TeamConfig {
    fn default() -> Self {
        TeamConfig {
            kind: TeamKind::Aspl,
            size: 5,
            external: 0,
        }
    }
}

impl Default for SimConfig {
    fn default() -> Self {
        SimConfig {
            seed: 7,
            pitch: PitchSize::Auto,
            blue: TeamConfig {
                kind: TeamKind::Aspl,
                size: 5,
                external: 0,
            },
            yellow: TeamConfig {
                kind: TeamKind::Q,
                size: 5,
                external: 0,
            },
            cycles_per_game: 3000,
            steps_per_cycle: 6,
            physics_hz: 60.0,
            solver_iterations: 2,
            fresh_physics_each_game: true,
            view_range_m: Some(1.0),
            robot: RobotParams::default(),
            noise: Noise::default(),
            potentials: PotentialWeights::default(),
            rule: RuleConfig::default(),
            state: StateEncoding::default(),
            learning: LearnConfig::default(),
            q_learning: None,
            referee: RefereeConfig::default(),
            metrics: MetricRules::default(),
            sparring: None,
        }
    }
}

/// A configuration that cannot be used.
#[derive(Debug, Error, PartialEq)]
pub enum ConfigError {
    /// The text is not valid RON for a config (syntax, unknown field, wrong type).
    #[error("invalid config: {0}")]
    Parse(String),
    /// A field holds a value outside its allowed range.
    #[error("config field `{field}` = {value} is out of range: {allowed}")]
    OutOfRange {
        /// Dotted path of the field.
        field: String,
        /// The value found.
        value: String,
        /// What is allowed.
        allowed: String,
    },
}

fn out_of_range(field: &str, value: impl fmt::Display, allowed: &str) -> ConfigError {
    ConfigError::OutOfRange {
        field: field.to_string(),
        value: value.to_string(),
        allowed: allowed.to_string(),
    }
}

/// The checks of one [`LearnConfig`], its fields named `{at}.field` (`learning` or
/// `q_learning`).
fn validate_learning(l: &LearnConfig, at: &str) -> Result<(), ConfigError> {
    check(&format!("{at}.alpha"), l.alpha, 0.0, 1.0, true, false)?;
    check(&format!("{at}.gamma"), l.gamma, 0.0, 1.0, true, true)?;
    check(&format!("{at}.lambda"), l.lambda, 0.0, 1.0, false, false)?;
    if !(1..=100_000).contains(&l.h_max) {
        return Err(out_of_range(
            &format!("{at}.h_max"),
            l.h_max,
            "must be 1 to 100000",
        ));
    }
    check(
        &format!("{at}.beta_start"),
        l.beta_start,
        0.0,
        1.0e4,
        false,
        false,
    )?;
    check(
        &format!("{at}.beta_end"),
        l.beta_end,
        0.0,
        1.0e4,
        false,
        false,
    )?;
    if l.phase_games == 0 {
        return Err(out_of_range(
            &format!("{at}.phase_games"),
            0,
            "must be at least 1",
        ));
    }
    if l.hold_cycles == 0 {
        return Err(out_of_range(
            &format!("{at}.hold_cycles"),
            0,
            "must be at least 1",
        ));
    }
    check(
        &format!("{at}.neutral_prior"),
        l.neutral_prior,
        -1.0,
        1.0,
        false,
        false,
    )?;
    // Each level may be named once in a per-level list.
    let twice = |field: &str, level: Level| {
        ConfigError::Parse(format!(
            "`{at}.{field}` names {level:?} more than once (each level may be named \
             once)"
        ))
    };
    match l.neutral_actions_problem() {
        Some(NeutralProblem::OutOfRange(entry)) => {
            return Err(out_of_range(
                &format!("{at}.neutral_actions"),
                entry,
                "offset and force must each be 0 to 4 (indices into DP and FP)",
            ));
        }
        Some(NeutralProblem::Twice(level)) => return Err(twice("neutral_actions", level)),
        None => {}
    }
    if let Some(level) = l.fixed_levels_twice() {
        return Err(twice("fixed_levels", level));
    }
    check(
        &format!("{at}.greedy_pessimism"),
        l.greedy_pessimism,
        0.0,
        10.0,
        false,
        false,
    )?;
    check(
        &format!("{at}.level_backoff"),
        l.level_backoff,
        0.0,
        1.0e6,
        false,
        false,
    )?;
    check(
        &format!("{at}.progress_reward"),
        l.progress_reward,
        0.0,
        10.0,
        false,
        false,
    )?;
    if let Some(level) = l.progress_levels_twice() {
        return Err(twice("progress_levels", level));
    }
    if l.progress_window > 100_000 {
        return Err(out_of_range(
            &format!("{at}.progress_window"),
            l.progress_window,
            "must be 0 to 100000 decision cycles",
        ));
    }
    Ok(())
}

/// Checks `lo <= x <= hi` (with exclusive ends where asked) and finiteness.
fn check(
    field: &str,
    x: f32,
    lo: f32,
    hi: f32,
    lo_open: bool,
    hi_open: bool,
) -> Result<(), ConfigError> {
    let ok = x.is_finite()
        && if lo_open { x > lo } else { x >= lo }
        && if hi_open { x < hi } else { x <= hi };
    if ok {
        return Ok(());
    }
    let l = if lo_open { "(" } else { "[" };
    let h = if hi_open { ")" } else { "]" };
    let hi_s = if hi.is_infinite() {
        "inf".to_string()
    } else {
        hi.to_string()
    };
    Err(out_of_range(
        field,
        x,
        &format!("must be in {l}{lo}, {hi_s}{h}"),
    ))
}

fn non_negative(field: &str, x: f32) -> Result<(), ConfigError> {
    check(field, x, 0.0, f32::INFINITY, false, true)
}

fn positive(field: &str, x: f32) -> Result<(), ConfigError> {
    check(field, x, 0.0, f32::INFINITY, true, true)
}

impl SimConfig {
    /// The default world with `size` robots a side, `blue` against `yellow`, games of
    /// `cycles` decision cycles, seed `seed`.
    pub fn matchup(
        size: usize,
        blue: TeamKind,
        yellow: TeamKind,
        cycles: u32,
        seed: u64,
    ) -> SimConfig {
        let mut c = SimConfig {
            seed,
            cycles_per_game: cycles,
            ..SimConfig::default()
        };
        c.blue.size = size;
        c.yellow.size = size;
        c.blue.kind = blue;
        c.yellow.kind = yellow;
        c
    }

    /// Parses a RON config (missing fields take their defaults) and validates it.
    pub fn from_ron(text: &str) -> Result<SimConfig, ConfigError> {
        let parse = |e: ron::error::SpannedError| ConfigError::Parse(e.to_string());
        let mut de = ron::Deserializer::from_str_with_options(text, &ron::Options::default())
            .map_err(parse)?;
        // serde_path_to_error tracks the field being read, so a wrong type or an integer out
        // of bounds names its field beside ron's position ("learning.h_max: 1:21-1:22: ...").
        // A syntax error between fields ends the path in segments it could not name ("?"):
        // the error is then named by the value it is inside.
        let cfg: SimConfig = serde_path_to_error::deserialize(&mut de).map_err(|e| {
            let path = e.path().to_string();
            let path = path.trim_end_matches(".?");
            let spanned = de.span_error(e.into_inner());
            if path.is_empty() || path == "." || path == "?" {
                parse(spanned)
            } else {
                ConfigError::Parse(format!("`{path}`: {spanned}"))
            }
        })?;
        de.end().map_err(|e| parse(de.span_error(e)))?;
        cfg.validate()?;
        Ok(cfg)
    }

    /// The config as pretty RON (without comments).
    pub fn to_ron(&self) -> String {
        ron::ser::to_string_pretty(self, ron::ser::PrettyConfig::default())
            .expect("a SimConfig always serializes")
    }

    /// The learning hyper-parameters a team of `kind` learns and plays by: `q_learning` for
    /// pure Q when it is set, `learning` otherwise.
    pub fn learning_for(&self, kind: TeamKind) -> &LearnConfig {
        match (kind, &self.q_learning) {
            (TeamKind::Q, Some(q)) => q,
            _ => &self.learning,
        }
    }

    /// The team config of `team`.
    pub fn team(&self, team: Team) -> &TeamConfig {
        match team {
            Team::Blue => &self.blue,
            Team::Yellow => &self.yellow,
        }
    }

    /// Mutable team config of `team`.
    pub fn team_mut(&mut self, team: Team) -> &mut TeamConfig {
        match team {
            Team::Blue => &mut self.blue,
            Team::Yellow => &mut self.yellow,
        }
    }

    /// Whether robot `id` takes its actions from outside: its team is `external`, or it is
    /// one of the team's first `external` robots.
    pub fn is_external(&self, id: RobotId) -> bool {
        let t = self.team(id.team);
        t.kind == TeamKind::External || usize::from(id.number) <= t.external
    }

    /// The resolved pitch.
    pub fn pitch(&self) -> Pitch {
        Pitch::from_size(self.pitch, self.blue.size.max(self.yellow.size))
    }

    /// Length of one physics step (s).
    pub fn dt(&self) -> f32 {
        1.0 / self.physics_hz
    }

    /// Decision cycles without a touch after which the ball is re-placed.
    pub fn stuck_ball_cycles(&self) -> u32 {
        let cycle_s = self.steps_per_cycle as f32 * self.dt();
        (self.referee.stuck_ball_s / cycle_s).ceil().max(1.0) as u32
    }

    /// Checks every field against its allowed range; the error names the first bad field.
    pub fn validate(&self) -> Result<(), ConfigError> {
        for team in Team::BOTH {
            let t = self.team(team);
            if !(1..=MAX_TEAM_SIZE).contains(&t.size) {
                return Err(out_of_range(
                    &format!("{}.size", team.name()),
                    t.size,
                    &format!("a team has 1 to {MAX_TEAM_SIZE} robots"),
                ));
            }
            if t.external > t.size {
                return Err(out_of_range(
                    &format!("{}.external", team.name()),
                    t.external,
                    &format!("at most the team's {} robots", t.size),
                ));
            }
        }
        if let PitchSize::Custom {
            length_m,
            width_m,
            goal_width_m,
        } = self.pitch
        {
            check("pitch.length_m", length_m, 0.5, 20.0, false, false)?;
            check("pitch.width_m", width_m, 0.5, 20.0, false, false)?;
            check(
                "pitch.goal_width_m",
                goal_width_m,
                0.1,
                width_m - 0.2,
                false,
                false,
            )?;
        }
        if !(1..=1_000_000).contains(&self.cycles_per_game) {
            return Err(out_of_range(
                "cycles_per_game",
                self.cycles_per_game,
                "must be 1 to 1000000",
            ));
        }
        if !(1..=120).contains(&self.steps_per_cycle) {
            return Err(out_of_range(
                "steps_per_cycle",
                self.steps_per_cycle,
                "must be 1 to 120",
            ));
        }
        check("physics_hz", self.physics_hz, 10.0, 1000.0, false, false)?;
        if !(1..=32).contains(&self.solver_iterations) {
            return Err(out_of_range(
                "solver_iterations",
                self.solver_iterations,
                "must be 1 to 32",
            ));
        }
        if let Some(v) = self.view_range_m {
            positive("view_range_m", v)?;
        }
        let r = &self.robot;
        positive("robot.force_max_n", r.force_max_n)?;
        positive("robot.linear_damping", r.linear_damping)?;
        non_negative("robot.kick_speed_max_mps", r.kick_speed_max_mps)?;
        check(
            "robot.kick_speed_max_mps",
            r.kick_speed_max_mps,
            0.0,
            6.0,
            false,
            false,
        )?;
        non_negative("robot.kick_margin_m", r.kick_margin_m)?;
        check(
            "robot.kick_cone_deg",
            r.kick_cone_deg,
            0.0,
            180.0,
            false,
            false,
        )?;
        check(
            "robot.kick_max_off_heading_deg",
            r.kick_max_off_heading_deg,
            0.0,
            180.0,
            false,
            false,
        )?;
        positive("robot.turn_rate_max", r.turn_rate_max)?;
        non_negative("robot.ball_damping", r.ball_damping)?;
        let n = &self.noise;
        check(
            "noise.kick_direction_sd_deg",
            n.kick_direction_sd_deg,
            0.0,
            45.0,
            false,
            false,
        )?;
        check(
            "noise.kick_speed_sd",
            n.kick_speed_sd,
            0.0,
            0.5,
            false,
            false,
        )?;
        check(
            "noise.motor_force_sd",
            n.motor_force_sd,
            0.0,
            0.5,
            false,
            false,
        )?;
        check(
            "noise.motor_direction_sd_deg",
            n.motor_direction_sd_deg,
            0.0,
            45.0,
            false,
            false,
        )?;
        let w = &self.potentials;
        non_negative("potentials.opponent", w.opponent)?;
        non_negative("potentials.teammate", w.teammate)?;
        non_negative("potentials.ball", w.ball)?;
        non_negative("potentials.goal", w.goal)?;
        positive("potentials.min_distance_m", w.min_distance_m)?;
        let th = &self.rule.thresholds;
        non_negative("rule.thresholds.possession_ar_b", th.possession_ar_b)?;
        non_negative("rule.thresholds.shoot_ar_g", th.shoot_ar_g)?;
        non_negative("rule.thresholds.press_rp_q", th.press_rp_q)?;
        non_negative("rule.thresholds.avoid_rp_q", th.avoid_rp_q)?;
        check(
            "rule.thresholds.defensive_zone",
            th.defensive_zone,
            0.0,
            1.0,
            false,
            false,
        )?;
        check(
            "rule.thresholds.shoot_zone",
            th.shoot_zone,
            0.0,
            1.0,
            false,
            false,
        )?;
        non_negative("rule.thresholds.pass_margin", th.pass_margin)?;
        if self.rule.keeper_from < 2 {
            return Err(out_of_range(
                "rule.keeper_from",
                self.rule.keeper_from,
                "must be at least 2 (a keeper and a field player)",
            ));
        }
        check(
            "rule.home_follows_ball",
            self.rule.home_follows_ball,
            0.0,
            1.0,
            false,
            false,
        )?;
        check(
            "rule.lane_least_scale",
            self.rule.lane_least_scale,
            0.0,
            1.0,
            true,
            false,
        )?;
        let s = &self.state;
        for (name, edges) in [
            ("state.ball_distance_edges_m", &s.ball_distance_edges_m),
            (
                "state.opponent_distance_edges_m",
                &s.opponent_distance_edges_m,
            ),
        ] {
            let ascending = edges.windows(2).all(|p| p[0] < p[1]);
            if edges.len() > 16 || !ascending || edges.iter().any(|e| !e.is_finite() || *e <= 0.0) {
                return Err(out_of_range(
                    name,
                    format!("{edges:?}"),
                    "must be at most 16 positive distances in ascending order",
                ));
            }
        }
        for (name, n) in [
            ("state.ball_bearing_sectors", s.ball_bearing_sectors),
            ("state.opponent_bearing_sectors", s.opponent_bearing_sectors),
            ("state.pitch_bands", s.pitch_bands),
        ] {
            if !(1..=64).contains(&n) {
                return Err(out_of_range(name, n, "must be 1 to 64"));
            }
        }
        let rows = s.states() * LEVELS;
        if rows > 4_000_000 {
            return Err(out_of_range(
                "state",
                format!("{} states", s.states()),
                "the encoding may have at most 500000 states",
            ));
        }
        validate_learning(&self.learning, "learning")?;
        if let Some(q) = &self.q_learning {
            validate_learning(q, "q_learning")?;
        }
        positive("referee.stuck_ball_s", self.referee.stuck_ball_s)?;
        let m = &self.metrics;
        check("metrics.shot_zone", m.shot_zone, 0.0, 2.0, true, false)?;
        positive("metrics.shot_window_s", m.shot_window_s)?;
        positive("metrics.pass_window_s", m.pass_window_s)?;
        non_negative("metrics.pass_min_m", m.pass_min_m)?;
        check(
            "metrics.pass_max_m",
            m.pass_max_m,
            m.pass_min_m,
            100.0,
            true,
            false,
        )?;
        positive("metrics.pass_lane_m", m.pass_lane_m)?;
        non_negative("metrics.collision_gap_s", m.collision_gap_s)?;
        if let Some(sp) = &self.sparring {
            if !sp.kind.can_stand_in() {
                return Err(out_of_range(
                    "sparring.kind",
                    sp.kind,
                    "must be scripted or random (a stand-in keeps no tables)",
                ));
            }
            if !(1..=1000).contains(&sp.every) {
                return Err(out_of_range(
                    "sparring.every",
                    sp.every,
                    "must be 1 to 1000 games",
                ));
            }
        }
        Ok(())
    }

    /// The stand-in on each side in game `game` (from 0) of a training run: the sparring
    /// partner on the side it plays in a sparring game, `None` where a team plays itself.
    pub fn stand_ins(&self, game: u32) -> PerTeam<Option<TeamKind>> {
        let mut stand_ins = PerTeam::new(None, None);
        if let Some(sp) = self.sparring
            && let Some(side) = sp.stands_in(game)
        {
            stand_ins[side] = Some(sp.kind);
        }
        stand_ins
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_printed_default_is_the_default() {
        let parsed = SimConfig::from_ron(DEFAULT_CONFIG_RON).expect("default config parses");
        assert_eq!(parsed, SimConfig::default());
    }

    #[test]
    fn default_validates_and_round_trips() {
        let c = SimConfig::default();
        c.validate().unwrap();
        assert_eq!(SimConfig::from_ron(&c.to_ron()).unwrap(), c);
    }

    #[test]
    fn missing_fields_take_defaults() {
        let c = SimConfig::from_ron("(seed: 3, blue: (size: 2))").unwrap();
        assert_eq!(c.seed, 3);
        assert_eq!(c.blue.size, 2);
        assert_eq!(c.blue.kind, TeamKind::Aspl);
        assert_eq!(c.learning, LearnConfig::default());
    }

    fn err(text: &str) -> String {
        SimConfig::from_ron(text).unwrap_err().to_string()
    }

    #[test]
    fn bad_configs_name_the_field_and_range() {
        let e = err("(blue: (size: 0))");
        assert!(e.contains("blue.size") && e.contains("1 to 11"), "{e}");
        let e = err("(yellow: (size: 12))");
        assert!(e.contains("yellow.size") && e.contains("1 to 11"), "{e}");
        let e = err("(potentials: (ball: -1.0))");
        assert!(
            e.contains("potentials.ball") && e.contains("[0, inf)"),
            "{e}"
        );
        let e = err("(learning: (gamma: 1.0))");
        assert!(e.contains("learning.gamma") && e.contains("(0, 1)"), "{e}");
        let e = err("(learning: (gamma: 0.0))");
        assert!(e.contains("learning.gamma"), "{e}");
        let e = err("(learning: (hold_cycles: 0))");
        assert!(e.contains("learning.hold_cycles"), "{e}");
        let e = err("(learning: (alpha: 1.5))");
        assert!(e.contains("learning.alpha") && e.contains("(0, 1]"), "{e}");
        let e = err("(state: (ball_distance_edges_m: [0.5, 0.2]))");
        assert!(e.contains("state.ball_distance_edges_m"), "{e}");
    }

    #[test]
    fn type_errors_name_their_field_and_position() {
        // (text, what the message must start with after "invalid config: ", what else it
        // must hold).
        let cases: &[(&str, &str, &str)] = &[
            // An integer out of its type's bounds, a string for a number: the field's
            // dotted path and where in the text the value is.
            (
                "(learning: (h_max: -3))",
                "`learning.h_max`: 1:21",
                "out of bounds",
            ),
            (
                "(state: (pitch_bands: \"x\"))",
                "`state.pitch_bands`: 1:22",
                "integer",
            ),
            // ron reads `2` as the integer, then wants a comma: the error is inside q_learning.
            (
                "(q_learning: Some((phase_games: 2.5)))",
                "`q_learning`: 1:34",
                "comma",
            ),
            (
                "(rule: (rules: [(when: [], level: Search), (when: [Sometimes], level: Pass)]))",
                "`rule.rules[1].when[0]`: 1:52",
                "Sometimes",
            ),
            // Broken text outside any field (unclosed, trailing): ron's message alone.
            ("(learning: (alpha: 0.5)", "1:23", "comma"),
            ("(seed: 3) x", "1:10", "trailing"),
        ];
        for (text, head, holds) in cases {
            let e = err(text);
            let rest = e.strip_prefix("invalid config: ").unwrap_or("");
            assert!(rest.starts_with(head) && e.contains(holds), "{text}: {e}");
        }
    }

    #[test]
    fn unknown_keys_and_kinds_are_named() {
        let e = err("(sede: 3)");
        assert!(e.contains("sede"), "{e}");
        let e = err("(blue: (kind: goalie))");
        assert!(e.contains("goalie"), "{e}");
        let e = err("(learning: (gama: 0.5))");
        assert!(e.contains("gama"), "{e}");
        assert!(
            "wizard"
                .parse::<TeamKind>()
                .unwrap_err()
                .contains("aspl, q, scripted, random")
        );
    }

    #[test]
    fn sparring_alternates_the_side_it_stands_in_for() {
        let c = SimConfig::from_ron("(sparring: Some((kind: scripted, every: 2)))").unwrap();
        let yellow: Vec<_> = (0..8).map(|g| c.stand_ins(g)[Team::Yellow]).collect();
        let blue: Vec<_> = (0..8).map(|g| c.stand_ins(g)[Team::Blue]).collect();
        let s = Some(TeamKind::Scripted);
        assert_eq!(yellow, [None, s, None, None, None, s, None, None]);
        assert_eq!(blue, [None, None, None, s, None, None, None, s]);
        let every = SimConfig::from_ron("(sparring: Some((kind: random, every: 1)))").unwrap();
        let sides: Vec<Option<Team>> = (0..4)
            .map(|g| every.sparring.unwrap().stands_in(g))
            .collect();
        assert_eq!(
            sides,
            [
                Some(Team::Yellow),
                Some(Team::Blue),
                Some(Team::Yellow),
                Some(Team::Blue)
            ]
        );
        let none = SimConfig::default();
        assert!((0..50).all(|g| none.stand_ins(g) == PerTeam::new(None, None)));
    }

    #[test]
    fn a_sparring_partner_keeps_no_tables() {
        let e = err("(sparring: Some((kind: q, every: 2)))");
        assert!(
            e.contains("sparring.kind") && e.contains("scripted or random"),
            "{e}"
        );
        let e = err("(sparring: Some((kind: scripted, every: 0)))");
        assert!(e.contains("sparring.every"), "{e}");
        let e = err("(sparring: Some((kind: scripted)))");
        assert!(e.contains("every"), "{e}");
    }

    #[test]
    fn neutral_actions_name_a_level_once_with_indices_in_range() {
        use crate::logic::aspl::{Level, NEUTRAL_ACTION, action_index};
        let e = err("(learning: (neutral_actions: [(level: Pass, offset: 5, force: 1)]))");
        assert!(
            e.contains("learning.neutral_actions")
                && e.contains("offset: 5")
                && e.contains("0 to 4"),
            "{e}"
        );
        let e = err(
            "(learning: (neutral_actions: [(level: Pass, offset: 1, force: 1), \
             (level: Pass, offset: 2, force: 4)]))",
        );
        assert!(e.contains("names Pass more than once"), "{e}");
        let c = SimConfig::from_ron(
            "(learning: (neutral_actions: [(level: DashToBall, offset: 4, force: 0)]))",
        )
        .unwrap();
        let n = c.learning.neutral_by_level();
        assert_eq!(n[Level::DashToBall.index()], action_index(4, 0));
        assert_eq!(n[Level::Pass.index()], NEUTRAL_ACTION);
    }

    #[test]
    fn every_committed_config_loads() {
        // The ablations' arms (`experiment --variant NAME=FILE.ron`) and the configs of
        // docs/configs stay runnable as the config grows.
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs");
        let mut n = 0;
        for dir in ["ablations", "configs"] {
            for e in std::fs::read_dir(root.join(dir)).unwrap() {
                let path = e.unwrap().path();
                if path.extension().is_some_and(|x| x == "ron") {
                    let text = std::fs::read_to_string(&path).unwrap();
                    if let Err(e) = SimConfig::from_ron(&text) {
                        panic!("{}: {e}", path.display());
                    }
                    n += 1;
                }
            }
        }
        assert!(n >= 10, "only {n} configs found");
    }

    #[test]
    fn stuck_ball_is_ten_seconds_of_cycles() {
        assert_eq!(SimConfig::default().stuck_ball_cycles(), 100);
    }
}

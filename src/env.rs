//! The environments of the Python API (`python/`), in Rust: one [`Env`] is a match in which
//! some robots of one team are external (their actions come from outside every decision
//! cycle), stepped one cycle at a time; a [`Batch`] steps many of them on worker threads.
//! The Python layer only converts arrays and builds the Gymnasium and PettingZoo classes.
//!
//! - Actions ([`ActionSpace`]): `aspl` (offset and force inside the level the rule ε chose),
//!   `levels` (the level too), `flat` (the pure-Q baseline's 200 actions), `raw` (drive and
//!   kick).
//! - Observations ([`ObsMode`]): `features`, a fixed vector per robot in its team's frame
//!   ([`EnvSpec::feature_names`]), or `state_index`, a table row for tabular learners.
//! - Rewards: the paper's +1 / −1 at a goal, for every controlled robot.
//! - Episodes ([`Episode`]): a trial (a goal ends it, the game's end truncates it) or a game.
//!
//! Everything goes through [`Session`]; the same seed and actions give the same bits.

use std::sync::{Arc, Mutex, mpsc};

use bevy::math::{Vec2, ops};

use crate::logic::aspl::{LEVELS, Level, SUBSPACE};
use crate::logic::config::{SimConfig, TeamKind};
use crate::logic::policy::TeamPolicy;
use crate::logic::team::{PerTeam, RobotId, Team};
use crate::sim::metrics::TeamStats;
use crate::sim::{Body, ExternalAction, Learning, Observation, Observations, Session};

/// How an external robot is told what to do.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ActionSpace {
    /// `MultiDiscrete([5, 5])`: direction offset and force inside the subspace of the level
    /// the rule ε chose (the paper's subspace).
    Aspl,
    /// `MultiDiscrete([8, 5, 5])`: the level, then offset and force inside it.
    Levels,
    /// `Discrete(200)`: level · 25 + offset · 5 + force, the pure-Q baseline's actions.
    Flat,
    /// `Box(3)`: drive x and y in the team's frame (length at most 1 of the full force) and
    /// a kick along the heading at that fraction of the full kick speed (0: none).
    Raw,
}

impl ActionSpace {
    /// Every action space, in documentation order.
    pub const ALL: [ActionSpace; 4] = [
        ActionSpace::Aspl,
        ActionSpace::Levels,
        ActionSpace::Flat,
        ActionSpace::Raw,
    ];

    /// Its name in the Python API.
    pub fn name(self) -> &'static str {
        match self {
            ActionSpace::Aspl => "aspl",
            ActionSpace::Levels => "levels",
            ActionSpace::Flat => "flat",
            ActionSpace::Raw => "raw",
        }
    }

    /// Numbers per robot and action: 2, 3, 1 (integers) or 3 (floats).
    pub fn width(self) -> usize {
        match self {
            ActionSpace::Aspl => 2,
            ActionSpace::Levels | ActionSpace::Raw => 3,
            ActionSpace::Flat => 1,
        }
    }

    /// The upper bounds (exclusive) of a discrete space's numbers; empty for `raw`.
    pub fn nvec(self) -> &'static [i64] {
        match self {
            ActionSpace::Aspl => &[5, 5],
            ActionSpace::Levels => &[8, 5, 5],
            ActionSpace::Flat => &[200],
            ActionSpace::Raw => &[],
        }
    }
}

/// What an agent observes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ObsMode {
    /// A float vector per robot, laid out as [`EnvSpec::feature_names`].
    Features,
    /// One table row: with the `aspl` action space the row of ASPL's table (its per-level
    /// state at the level ε chose, times 8, plus the level), otherwise the paper's state
    /// i(p, t), the pure-Q table's row.
    StateIndex,
}

impl ObsMode {
    /// Its name in the Python API.
    pub fn name(self) -> &'static str {
        match self {
            ObsMode::Features => "features",
            ObsMode::StateIndex => "state_index",
        }
    }
}

/// Where an episode ends.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Episode {
    /// At a goal (terminated) or at the end of the game (truncated): the paper's trial.
    Trial,
    /// At the end of the game (truncated; goals only give rewards).
    Game,
}

impl Episode {
    /// Its name in the Python API.
    pub fn name(self) -> &'static str {
        match self {
            Episode::Trial => "trial",
            Episode::Game => "game",
        }
    }
}

macro_rules! from_name {
    ($t:ty, $what:literal, [$($v:expr),*]) => {
        impl std::str::FromStr for $t {
            type Err = String;
            fn from_str(s: &str) -> Result<Self, String> {
                let all = [$($v),*];
                all.into_iter().find(|v| v.name() == s).ok_or_else(|| {
                    let names: Vec<&str> = all.iter().map(|v| v.name()).collect();
                    format!(concat!("unknown ", $what, " `{}`: expected one of {}"), s, names.join(", "))
                })
            }
        }
    };
}
from_name!(
    ActionSpace,
    "action space",
    [
        ActionSpace::Aspl,
        ActionSpace::Levels,
        ActionSpace::Flat,
        ActionSpace::Raw
    ]
);
from_name!(
    ObsMode,
    "observation",
    [ObsMode::Features, ObsMode::StateIndex]
);
from_name!(Episode, "episode", [Episode::Trial, Episode::Game]);

/// The snake-case names of the levels, in index order (feature names, `info`).
pub const LEVEL_NAMES: [&str; LEVELS] = [
    "kick_to_goal",
    "kick_away",
    "dribble",
    "dash_to_ball",
    "avoid_opponent",
    "dash_to_goal",
    "search",
    "pass",
];

/// The per-step events of the controlled team ([`StepOut::events`]), in order.
pub const EVENT_NAMES: [&str; 8] = [
    "goals_for",
    "goals_against",
    "kicks",
    "shots",
    "shots_scored",
    "passes",
    "passes_completed",
    "collisions",
];

/// Everything that defines an environment.
#[derive(Clone, Debug)]
pub struct EnvSpec {
    /// The match: both teams' kinds and sizes; the controlled team's first `agents` robots
    /// are external ([`EnvSpec::new`] sets that).
    pub config: SimConfig,
    /// The team whose robots are controlled.
    pub control: Team,
    /// Controlled robots: numbers 1 to `agents` of `control`.
    pub agents: usize,
    /// How they are told what to do.
    pub action_space: ActionSpace,
    /// What they observe.
    pub observation: ObsMode,
    /// Where an episode ends.
    pub episode: Episode,
    /// Tables the teams start from (a policy file), where given.
    pub policies: PerTeam<Option<TeamPolicy>>,
    /// Whether the teams of learning kinds (aspl, q) learn as they play (off: frozen,
    /// greedy).
    pub learn: bool,
}

impl EnvSpec {
    /// A spec for `config` whose team `control` has its first `agents` robots external.
    /// A team of kind `external` must be controlled whole.
    pub fn new(
        mut config: SimConfig,
        control: Team,
        agents: usize,
        action_space: ActionSpace,
        observation: ObsMode,
        episode: Episode,
        policies: PerTeam<Option<TeamPolicy>>,
        learn: bool,
    ) -> Result<EnvSpec, String> {
        let size = config.team(control).size;
        if agents == 0 || agents > size {
            return Err(format!(
                "agents = {agents}: the controlled team has {size} robots, so 1 to {size}"
            ));
        }
        for team in Team::BOTH {
            let t = config.team(team);
            if t.kind == TeamKind::Human {
                return Err("`human` needs the desktop app's keyboard".into());
            }
            if team != control && (t.kind == TeamKind::External || t.external > 0) {
                return Err(format!(
                    "the opponent ({}) cannot be external: only the controlled team takes actions",
                    team.name()
                ));
            }
        }
        let t = config.team_mut(control);
        if t.kind == TeamKind::External && agents < size {
            return Err(format!(
                "teammates of kind `external` need actions: control all {size} robots, or pick teammates of another kind"
            ));
        }
        t.external = agents;
        config.validate().map_err(|e| e.to_string())?;
        Ok(EnvSpec {
            config,
            control,
            agents,
            action_space,
            observation,
            episode,
            policies,
            learn,
        })
    }

    /// Whether robot `id` is one of the controlled robots.
    pub fn is_agent(&self, id: RobotId) -> bool {
        id.team == self.control && usize::from(id.number) <= self.agents
    }

    /// The controlled robots, in agent order.
    pub fn agent_ids(&self) -> Vec<RobotId> {
        (1..=self.agents)
            .map(|n| RobotId {
                team: self.control,
                number: n as u8,
            })
            .collect()
    }

    /// The agent names: `blue_0`, `blue_1`, … (shirt number − 1).
    pub fn agent_names(&self) -> Vec<String> {
        self.agent_ids()
            .iter()
            .map(|id| format!("{}_{}", id.team.name(), id.number - 1))
            .collect()
    }

    /// The number of table rows a `state_index` observation ranges over.
    pub fn state_count(&self) -> usize {
        let states = self.config.state.states();
        if self.action_space == ActionSpace::Aspl {
            states * LEVELS
        } else {
            states
        }
    }

    /// Numbers per agent in a `features` observation.
    pub fn obs_width(&self) -> usize {
        // The 29 of the robot itself, then 5 per teammate and per opponent (a test keeps
        // this equal to the names' count).
        let own = self.config.team(self.control).size;
        let other = self.config.team(self.control.opponent()).size;
        29 + 5 * (own - 1 + other)
    }

    /// The name of every number of a `features` observation, in order. Positions and
    /// velocities are in the robot's team frame: +x towards the goal it attacks (the pitch
    /// turned half a turn for yellow), metres and seconds. A slot of a robot out of view
    /// (`view_range_m`) reads 0 with `_seen` 0.
    pub fn feature_names(&self) -> Vec<String> {
        let mut n: Vec<String> = ["rp_q", "rp_t", "ar_b", "ar_g"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        n.extend(LEVEL_NAMES.iter().map(|l| format!("level_{l}")));
        n.extend(
            [
                "state",
                "x",
                "y",
                "cos_heading",
                "sin_heading",
                "vx",
                "vy",
                "spin",
                "ball_dx",
                "ball_dy",
                "ball_vx",
                "ball_vy",
                "goal_dx",
                "goal_dy",
                "own_goal_dx",
                "own_goal_dy",
                "time_left",
            ]
            .iter()
            .map(|s| s.to_string()),
        );
        let own = self.config.team(self.control).size;
        let other = self.config.team(self.control.opponent()).size;
        for (prefix, count) in [("mate", own - 1), ("opp", other)] {
            for i in 0..count {
                for f in ["seen", "dx", "dy", "vx", "vy"] {
                    n.push(format!("{prefix}{i}_{f}"));
                }
            }
        }
        n
    }

    /// The name of every number of the global state ([`Env::write_state`]), in the pitch's
    /// own frame (+x towards yellow's goal).
    pub fn state_names(&self) -> Vec<String> {
        let mut n = Vec::new();
        for team in Team::BOTH {
            for k in 0..self.config.team(team).size {
                for f in ["x", "y", "cos_heading", "sin_heading", "vx", "vy", "spin"] {
                    n.push(format!("{}{k}_{f}", team.name()));
                }
            }
        }
        n.extend(
            [
                "ball_x",
                "ball_y",
                "ball_vx",
                "ball_vy",
                "score_blue",
                "score_yellow",
                "time_left",
            ]
            .iter()
            .map(|s| s.to_string()),
        );
        n
    }

    /// Checks the actions of one env's agents (`ints` or `floats`, the agents' numbers one
    /// after the other).
    pub fn parse(&self, ints: &[i64], floats: &[f32]) -> Result<Vec<ExternalAction>, String> {
        let w = self.action_space.width();
        (0..self.agents)
            .map(|a| {
                let r = a * w..(a + 1) * w;
                let (i, f) = if self.action_space == ActionSpace::Raw {
                    (&[][..], &floats[r])
                } else {
                    (&ints[r], &[][..])
                };
                self.action(i, f, a)
            })
            .collect()
    }

    /// An agent's action from its numbers (`ints` for the discrete spaces, `floats` for
    /// `raw`), range-checked; the error names agent `agent`.
    fn action(&self, ints: &[i64], floats: &[f32], agent: usize) -> Result<ExternalAction, String> {
        let who = format_args!("{}_{agent}", self.control.name());
        let check = |name: &str, v: i64, n: i64| {
            if (0..n).contains(&v) {
                Ok(v as usize)
            } else {
                Err(format!(
                    "action of {who}: {name} {v} is out of range 0 to {} ({} action space)",
                    n - 1,
                    self.action_space.name()
                ))
            }
        };
        Ok(match self.action_space {
            ActionSpace::Aspl => ExternalAction::Subspace(
                check("offset", ints[0], 5)? * 5 + check("force", ints[1], 5)?,
            ),
            ActionSpace::Levels => ExternalAction::Level(
                Level::from_index(check("level", ints[0], 8)?),
                check("offset", ints[1], 5)? * 5 + check("force", ints[2], 5)?,
            ),
            ActionSpace::Flat => {
                let u = check("action", ints[0], 200)?;
                ExternalAction::Level(Level::from_index(u / SUBSPACE), u % SUBSPACE)
            }
            ActionSpace::Raw => {
                if let Some(bad) = floats.iter().find(|v| !v.is_finite()) {
                    return Err(format!("action of {who}: {bad} is not a finite number"));
                }
                let (x, y, kick) = (floats[0], floats[1], floats[2]);
                if !(-1.0..=1.0).contains(&x) || !(-1.0..=1.0).contains(&y) {
                    return Err(format!(
                        "action of {who}: drive ({x}, {y}) is out of range: each part -1 to 1"
                    ));
                }
                if !(0.0..=1.0).contains(&kick) {
                    return Err(format!(
                        "action of {who}: kick {kick} is out of range 0 to 1"
                    ));
                }
                ExternalAction::Raw {
                    drive: frame(self.control, Vec2::new(x, y)),
                    kick,
                }
            }
        })
    }
}

/// A vector in `team`'s frame from the pitch frame, and back (half a turn for yellow).
fn frame(team: Team, v: Vec2) -> Vec2 {
    match team {
        Team::Blue => v,
        Team::Yellow => -v,
    }
}

/// The actions of one step, for every agent of every env in order.
#[derive(Clone, Copy, Debug)]
pub enum Actions<'a> {
    /// `aspl`, `levels`, `flat`: [`ActionSpace::width`] integers per agent.
    Discrete(&'a [i64]),
    /// `raw`: 3 floats per agent.
    Continuous(&'a [f32]),
}

/// What one step of one env gave.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepOut {
    /// The reward of every controlled robot: +1 for a goal scored, −1 for one conceded.
    pub reward: f32,
    /// The episode ended at a goal (`trial` episodes).
    pub terminated: bool,
    /// The episode ended at the game's end.
    pub truncated: bool,
    /// The controlled team's events in the step, as [`EVENT_NAMES`].
    pub events: [u32; EVENT_NAMES.len()],
    /// The step was an automatic reset: no action was played (Gymnasium's next-step
    /// autoreset).
    pub reset: bool,
}

/// One match with external robots, stepped one decision cycle at a time.
pub struct Env {
    spec: Arc<EnvSpec>,
    session: Session,
    obs: Observations,
    /// The last step ended the episode.
    ended: bool,
    /// Cycles stepped since the last reset.
    cycles: u64,
}

impl Env {
    /// A match of `spec` with the seed `seed`.
    pub fn new(spec: Arc<EnvSpec>, seed: u64) -> Result<Env, String> {
        let mut session = Self::build_session(&spec, seed)?;
        let obs = session.observe(|id| spec.is_agent(id));
        Ok(Env {
            spec,
            session,
            obs,
            ended: false,
            cycles: 0,
        })
    }

    fn build_session(spec: &EnvSpec, seed: u64) -> Result<Session, String> {
        let mut config = spec.config.clone();
        config.seed = seed;
        let learning = Learning {
            on: PerTeam::from_fn(|t| spec.learn && config.team(t).kind.learns()),
            ..Learning::frozen()
        };
        Session::new(config, spec.policies.clone(), learning).map_err(|e| e.to_string())
    }

    /// The spec.
    pub fn spec(&self) -> &EnvSpec {
        &self.spec
    }

    /// The match.
    pub fn session(&mut self) -> &mut Session {
        &mut self.session
    }

    /// Starts a new episode: with a seed, a new match on that seed; without, the match
    /// goes on (a new trial at kick-off, or a new game), unless the last step ended an
    /// episode, which already began the next.
    pub fn reset(&mut self, seed: Option<u64>) -> Result<(), String> {
        if let Some(seed) = seed {
            self.session = Self::build_session(&self.spec, seed)?;
        } else if !self.ended && self.cycles > 0 {
            match self.spec.episode {
                Episode::Trial => self.session.kick_off(),
                Episode::Game => self.session.new_game(),
            }
        }
        self.ended = false;
        self.cycles = 0;
        let spec = &self.spec;
        self.obs = self.session.observe(|id| spec.is_agent(id));
        Ok(())
    }

    /// Whether the last step ended an episode.
    pub fn ended(&self) -> bool {
        self.ended
    }

    /// Checks the actions of this env's agents (`ints` or `floats`, the agents' numbers
    /// one after the other), without playing them.
    pub fn parse(&self, ints: &[i64], floats: &[f32]) -> Result<Vec<ExternalAction>, String> {
        self.spec.parse(ints, floats)
    }

    /// Plays one decision cycle with `actions` (from [`Env::parse`]).
    pub fn step(&mut self, actions: &[ExternalAction]) -> StepOut {
        let orders: Vec<_> = self
            .spec
            .agent_ids()
            .into_iter()
            .zip(actions.iter().copied())
            .collect();
        self.session
            .act(&orders)
            .expect("parsed actions of external robots");
        let team = self.spec.control;
        let before_game = self.session.clock().game;
        let before = self.session.game_stats().teams.clone();
        self.session.run_cycle();
        let clock = self.session.clock();
        let now = self.session.game_stats().teams.clone();
        // Counters since the step began, across a game's end.
        let delta = |t: Team| -> TeamStats {
            let mut d = now[t].clone();
            if clock.game != before_game
                && let Some(report) = self.session.log().last()
            {
                d.add(&report.stats.teams[t]);
            }
            d.sub(&before[t]);
            d
        };
        let (own, opp) = (delta(team), delta(team.opponent()));
        let game_end = clock.cycle >= self.spec.config.cycles_per_game;
        let reward = own.goals as f32 - opp.goals as f32;
        // A goal ends the trial (at most one per cycle: the kick-off follows it).
        let goal = own.goals + opp.goals > 0;
        let (terminated, truncated) = match self.spec.episode {
            Episode::Trial => (goal, game_end && !goal),
            Episode::Game => (false, game_end),
        };
        self.ended = terminated || truncated;
        self.cycles += 1;
        let spec = &self.spec;
        self.obs = self.session.observe(|id| spec.is_agent(id));
        StepOut {
            reward,
            terminated,
            truncated,
            events: [
                own.goals,
                opp.goals,
                own.kicks,
                own.shots,
                own.shots_scored,
                own.passes,
                own.passes_completed,
                own.collisions_own,
            ],
            reset: false,
        }
    }

    /// The observation of every agent at the start of the next cycle.
    pub fn observations(&self) -> impl Iterator<Item = &Observation> {
        self.obs.robots.iter()
    }

    /// The level the rule ε gives each agent now.
    pub fn levels(&self) -> impl Iterator<Item = Level> + '_ {
        self.observations().map(|o| o.level)
    }

    /// Writes every agent's `features` observation into `out` (agents × width).
    pub fn write_features(&self, out: &mut [f32]) {
        let width = self.spec.obs_width();
        let cycles = self.spec.config.cycles_per_game as f32;
        let time_left = 1.0 - self.session_cycle() as f32 / cycles;
        for (o, out) in self.observations().zip(out.chunks_mut(width)) {
            features(&self.spec, o, &self.obs.ball, time_left, out);
        }
    }

    fn session_cycle(&self) -> u32 {
        let c = self.session.clock();
        // A game that ended starts again at the next step.
        if c.cycle >= self.spec.config.cycles_per_game {
            0
        } else {
            c.cycle
        }
    }

    /// Writes this env's observations (env `i` of `out`'s buffers).
    fn write_out(&self, out: &mut BatchOut<'_>, i: usize) {
        let agents = self.spec.agents;
        let width = self.spec.obs_width() * agents;
        if let Some(f) = out.features.as_deref_mut() {
            self.write_features(&mut f[i * width..(i + 1) * width]);
        }
        if let Some(r) = out.rows.as_deref_mut() {
            self.write_state_index(&mut r[i * agents..(i + 1) * agents]);
        }
        if let Some(l) = out.levels.as_deref_mut() {
            for (o, level) in l[i * agents..(i + 1) * agents]
                .iter_mut()
                .zip(self.levels())
            {
                *o = level.index() as i64;
            }
        }
    }

    /// Writes every agent's `state_index` observation into `out` (one per agent).
    pub fn write_state_index(&self, out: &mut [i64]) {
        let aspl = self.spec.action_space == ActionSpace::Aspl;
        for (o, out) in self.observations().zip(out.iter_mut()) {
            *out = if aspl {
                (o.level_state as usize * LEVELS + o.level.index()) as i64
            } else {
                i64::from(o.state)
            };
        }
    }

    /// Writes the global state ([`EnvSpec::state_names`]) into `out`.
    pub fn write_state(&self, out: &mut [f32]) {
        let mut i = 0;
        let mut put = |v: f32| {
            out[i] = v;
            i += 1;
        };
        for (_, b) in &self.obs.bodies {
            for v in [
                b.pos.x,
                b.pos.y,
                ops::cos(b.heading),
                ops::sin(b.heading),
                b.velocity.x,
                b.velocity.y,
                b.spin,
            ] {
                put(v);
            }
        }
        let ball = &self.obs.ball;
        let score = self.session.clock().score;
        let cycles = self.spec.config.cycles_per_game as f32;
        for v in [
            ball.pos.x,
            ball.pos.y,
            ball.velocity.x,
            ball.velocity.y,
            score[Team::Blue] as f32,
            score[Team::Yellow] as f32,
            1.0 - self.session_cycle() as f32 / cycles,
        ] {
            put(v);
        }
    }

    /// Every robot with its current level, and the ball, as they stand now (a picture).
    pub fn bodies(&mut self) -> (Vec<(RobotId, Body, Level)>, Body) {
        let levels = self.session.robots();
        let robots = self
            .obs
            .bodies
            .iter()
            .zip(levels)
            .map(|((id, b), view)| (*id, *b, view.level))
            .collect();
        (robots, self.obs.ball)
    }
}

/// One agent's `features` (see [`EnvSpec::feature_names`]).
fn features(spec: &EnvSpec, o: &Observation, ball: &Body, time_left: f32, out: &mut [f32]) {
    let team = o.id.team;
    let f = |v: Vec2| frame(team, v);
    let me = f(o.body.pos);
    let heading = f(Vec2::from_angle(o.body.heading));
    let p = &o.potentials;
    let mut i = 0;
    let mut put = |v: f32| {
        out[i] = v;
        i += 1;
    };
    for v in [p.rp_q, p.rp_t, p.ar_b, p.ar_g] {
        put(v);
    }
    for l in 0..LEVELS {
        put(if o.level.index() == l { 1.0 } else { 0.0 });
    }
    put(o.state as f32);
    let vel = f(o.body.velocity);
    let rel = |at: Vec2| f(at - o.body.pos);
    let (ball_at, ball_v) = (rel(ball.pos), f(ball.velocity));
    let (goal, own_goal) = (rel(o.view.goal), rel(o.view.own_goal));
    for v in [
        me.x,
        me.y,
        heading.x,
        heading.y,
        vel.x,
        vel.y,
        o.body.spin,
        ball_at.x,
        ball_at.y,
        ball_v.x,
        ball_v.y,
        goal.x,
        goal.y,
        own_goal.x,
        own_goal.y,
        time_left,
    ] {
        put(v);
    }
    let own = spec.config.team(team).size;
    let other = spec.config.team(team.opponent()).size;
    let slots = |t: Team, count: usize, skip: Option<u8>| {
        (1..=count as u8 + u8::from(skip.is_some()))
            .filter(move |&n| Some(n) != skip)
            .map(move |n| RobotId { team: t, number: n })
    };
    let mates = slots(team, own - 1, Some(o.id.number));
    let opps = slots(team.opponent(), other, None);
    for id in mates.chain(opps) {
        match o.seen.iter().find(|(s, _)| *s == id) {
            Some((_, b)) => {
                let (d, v) = (rel(b.pos), f(b.velocity));
                for x in [1.0, d.x, d.y, v.x, v.y] {
                    put(x);
                }
            }
            None => {
                for _ in 0..5 {
                    put(0.0);
                }
            }
        }
    }
}

/// When a [`Batch`] starts the next episode of an env whose episode ended (Gymnasium's
/// `AutoresetMode`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Autoreset {
    /// The step after the end is the reset: its actions are ignored, its reward is 0.
    NextStep,
    /// The step that ends an episode also resets; the final observation is kept apart.
    SameStep,
    /// Never: the caller resets ended envs itself.
    Disabled,
}

impl Autoreset {
    /// Its name in the Python API (Gymnasium's `AutoresetMode` values).
    pub fn name(self) -> &'static str {
        match self {
            Autoreset::NextStep => "next_step",
            Autoreset::SameStep => "same_step",
            Autoreset::Disabled => "disabled",
        }
    }
}
from_name!(
    Autoreset,
    "autoreset mode",
    [
        Autoreset::NextStep,
        Autoreset::SameStep,
        Autoreset::Disabled
    ]
);

/// Many envs of one spec, stepped together on persistent worker threads: worker `k` always
/// steps the same envs (its part), so what a match allocates stays with one thread.
pub struct Batch {
    spec: Arc<EnvSpec>,
    /// The envs, `chunk` to a part (the last part may be shorter).
    parts: Vec<Arc<Mutex<Vec<Env>>>>,
    chunk: usize,
    len: usize,
    /// One per part, or none: the calling thread steps everything.
    workers: Vec<Worker>,
    autoreset: Autoreset,
}

/// A worker thread and its channels.
struct Worker {
    jobs: Option<mpsc::Sender<Job>>,
    /// In a mutex only so that a batch is `Sync` (the Python class must be).
    done: Mutex<mpsc::Receiver<Bufs>>,
    handle: Option<std::thread::JoinHandle<()>>,
}

/// One step of a part: its envs' actions and the buffers to write into.
struct Job {
    actions: Vec<Vec<ExternalAction>>,
    out: Bufs,
}

/// A part's outputs, owned (they travel between threads).
#[derive(Default)]
struct Bufs {
    steps: Vec<StepOut>,
    features: Option<Vec<f32>>,
    rows: Option<Vec<i64>>,
    levels: Option<Vec<i64>>,
    finals: Option<Vec<f32>>,
}

impl Bufs {
    fn view(&mut self) -> BatchOut<'_> {
        BatchOut {
            steps: &mut self.steps,
            features: self.features.as_deref_mut(),
            rows: self.rows.as_deref_mut(),
            levels: self.levels.as_deref_mut(),
            final_features: self.finals.as_deref_mut(),
        }
    }
}

impl Drop for Batch {
    fn drop(&mut self) {
        for w in &mut self.workers {
            w.jobs.take();
        }
        for w in &mut self.workers {
            if let Some(h) = w.handle.take() {
                let _ = h.join();
            }
        }
    }
}

/// Steps `envs` with `acts` and writes their outputs (env `i` of `out` is `envs[i]`).
fn run_part(
    envs: &mut [Env],
    acts: &[Vec<ExternalAction>],
    autoreset: Autoreset,
    mut out: BatchOut<'_>,
) {
    for (i, (env, a)) in envs.iter_mut().zip(acts).enumerate() {
        let width = env.spec.obs_width() * env.spec.agents;
        let step = if autoreset == Autoreset::NextStep && env.ended() {
            env.reset(None).expect("a reset without a seed");
            StepOut {
                reset: true,
                ..StepOut::default()
            }
        } else {
            env.step(a)
        };
        out.steps[i] = step;
        if autoreset == Autoreset::SameStep && env.ended() {
            if let Some(f) = out.final_features.as_deref_mut() {
                env.write_features(&mut f[i * width..(i + 1) * width]);
            }
            env.reset(None).expect("a reset without a seed");
        }
        env.write_out(&mut out, i);
    }
}

impl Batch {
    /// `seeds.len()` envs of `spec`, env `i` on `seeds[i]`, stepped on up to `threads`
    /// threads.
    pub fn new(
        spec: EnvSpec,
        seeds: &[u64],
        threads: usize,
        autoreset: Autoreset,
    ) -> Result<Batch, String> {
        if seeds.is_empty() {
            return Err("a batch needs at least one env".into());
        }
        let spec = Arc::new(spec);
        let len = seeds.len();
        let chunk = len.div_ceil(threads.max(1));
        let mut parts = Vec::new();
        for part in seeds.chunks(chunk) {
            let envs = part
                .iter()
                .map(|&s| Env::new(spec.clone(), s))
                .collect::<Result<Vec<_>, _>>()?;
            parts.push(Arc::new(Mutex::new(envs)));
        }
        let workers = if parts.len() > 1 {
            parts
                .iter()
                .enumerate()
                .map(|(k, part)| {
                    let (jobs, inbox) = mpsc::channel::<Job>();
                    let (outbox, done) = mpsc::channel::<Bufs>();
                    let part = part.clone();
                    let handle = std::thread::Builder::new()
                        .name(format!("aspl-soccer env worker {k}"))
                        .spawn(move || {
                            for mut job in inbox {
                                let mut envs = part.lock().expect("an env worker panicked");
                                run_part(&mut envs, &job.actions, autoreset, job.out.view());
                                drop(envs);
                                if outbox.send(job.out).is_err() {
                                    break;
                                }
                            }
                        })
                        .map_err(|e| format!("cannot start an env worker thread: {e}"))?;
                    Ok(Worker {
                        jobs: Some(jobs),
                        done: Mutex::new(done),
                        handle: Some(handle),
                    })
                })
                .collect::<Result<Vec<_>, String>>()?
        } else {
            Vec::new()
        };
        Ok(Batch {
            spec,
            parts,
            chunk,
            len,
            workers,
            autoreset,
        })
    }

    /// The spec.
    pub fn spec(&self) -> &EnvSpec {
        &self.spec
    }

    /// When an ended env starts its next episode.
    pub fn autoreset(&self) -> Autoreset {
        self.autoreset
    }

    /// Envs in the batch.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether the batch is empty (never: it has at least one env).
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Calls `f` with env `i` (between steps).
    pub fn with_env<R>(&self, i: usize, f: impl FnOnce(&mut Env) -> R) -> R {
        let mut part = self.parts[i / self.chunk]
            .lock()
            .expect("an env worker panicked");
        f(&mut part[i % self.chunk])
    }

    /// Calls `f` with every env in order.
    pub fn each_env(&self, mut f: impl FnMut(usize, &mut Env)) {
        for (k, part) in self.parts.iter().enumerate() {
            let mut part = part.lock().expect("an env worker panicked");
            for (j, env) in part.iter_mut().enumerate() {
                f(k * self.chunk + j, env);
            }
        }
    }

    /// Resets every env (with `seeds[i]` where given).
    pub fn reset(&mut self, seeds: Option<&[u64]>) -> Result<(), String> {
        if let Some(s) = seeds
            && s.len() != self.len
        {
            return Err(format!("{} seeds for {} envs", s.len(), self.len));
        }
        let mut result = Ok(());
        self.each_env(|i, env| {
            if result.is_ok() {
                result = env.reset(seeds.map(|s| s[i]));
            }
        });
        result
    }

    /// Steps every env with its agents' actions (`ints` or `floats`: envs × agents × the
    /// action space's width), after checking all of them: a bad action changes nothing.
    /// The workers also write their envs' observations into `out` (those asked for), after
    /// an env's reset where the autoreset mode makes one.
    pub fn step(&mut self, actions: Actions<'_>, out: BatchOut<'_>) -> Result<(), String> {
        let spec = &self.spec;
        let per_env = spec.agents * spec.action_space.width();
        let need = per_env * self.len;
        let (ints, floats) = match actions {
            Actions::Discrete(a) if spec.action_space != ActionSpace::Raw => (a, &[][..]),
            Actions::Continuous(a) if spec.action_space == ActionSpace::Raw => (&[][..], a),
            _ => {
                return Err(format!(
                    "the {} action space takes {} actions",
                    spec.action_space.name(),
                    if spec.action_space == ActionSpace::Raw {
                        "float"
                    } else {
                        "integer"
                    }
                ));
            }
        };
        let got = ints.len().max(floats.len());
        if got != need {
            return Err(format!(
                "{got} action numbers for {} envs × {} agents × {} = {need}",
                self.len,
                spec.agents,
                spec.action_space.width()
            ));
        }
        let raw = spec.action_space == ActionSpace::Raw;
        let mut parsed = (0..self.len)
            .map(|i| {
                let r = i * per_env..(i + 1) * per_env;
                if raw {
                    spec.parse(&[], &floats[r])
                } else {
                    spec.parse(&ints[r], &[])
                }
            })
            .collect::<Result<Vec<_>, _>>()?;
        if self.workers.is_empty() {
            let mut envs = self.parts[0].lock().expect("an env worker panicked");
            run_part(&mut envs, &parsed, self.autoreset, out);
            return Ok(());
        }
        let parts = out.split(self.len, self.chunk);
        let mut acts = Vec::new();
        while !parsed.is_empty() {
            let rest = parsed.split_off(self.chunk.min(parsed.len()));
            acts.push(std::mem::replace(&mut parsed, rest));
        }
        for ((w, a), part) in self.workers.iter().zip(acts).zip(&parts) {
            let buf = |b: &Option<&mut [f32]>| b.as_ref().map(|b| vec![f32::NAN; b.len()]);
            let ibuf = |b: &Option<&mut [i64]>| b.as_ref().map(|b| vec![0; b.len()]);
            let job = Job {
                actions: a,
                out: Bufs {
                    steps: vec![StepOut::default(); part.steps.len()],
                    features: buf(&part.features),
                    rows: ibuf(&part.rows),
                    levels: ibuf(&part.levels),
                    finals: buf(&part.final_features),
                },
            };
            w.jobs
                .as_ref()
                .expect("a live worker")
                .send(job)
                .map_err(|_| "an env worker stopped".to_string())?;
        }
        for (w, mut part) in self.workers.iter().zip(parts) {
            let got = w
                .done
                .lock()
                .expect("only the stepping thread receives")
                .recv()
                .map_err(|_| "an env worker stopped".to_string())?;
            part.steps.copy_from_slice(&got.steps);
            for (to, from) in [
                (part.features.as_deref_mut(), got.features.as_deref()),
                (part.final_features.as_deref_mut(), got.finals.as_deref()),
            ] {
                if let (Some(to), Some(from)) = (to, from) {
                    to.copy_from_slice(from);
                }
            }
            for (to, from) in [
                (part.rows.as_deref_mut(), got.rows.as_deref()),
                (part.levels.as_deref_mut(), got.levels.as_deref()),
            ] {
                if let (Some(to), Some(from)) = (to, from) {
                    to.copy_from_slice(from);
                }
            }
        }
        Ok(())
    }
}

/// Where [`Batch::step`] writes, for every env in order (each part optional but `steps`):
/// the step's outcome, then the observations the agents see next.
#[derive(Debug, Default)]
pub struct BatchOut<'a> {
    /// One per env.
    pub steps: &'a mut [StepOut],
    /// `features`: envs × agents × [`EnvSpec::obs_width`].
    pub features: Option<&'a mut [f32]>,
    /// `state_index`: envs × agents.
    pub rows: Option<&'a mut [i64]>,
    /// ε's level of each agent: envs × agents.
    pub levels: Option<&'a mut [i64]>,
    /// With [`Autoreset::SameStep`]: the features an ended env showed before its reset
    /// (left as they are for the others).
    pub final_features: Option<&'a mut [f32]>,
}

impl<'a> BatchOut<'a> {
    /// Splits into parts of `chunk` envs each (the last may be shorter), `n` envs in all.
    fn split(self, n: usize, chunk: usize) -> Vec<BatchOut<'a>> {
        fn per<T>(buf: &Option<&mut [T]>, n: usize) -> usize {
            buf.as_deref().map_or(0, |b| b.len() / n.max(1))
        }
        fn cut<T>(buf: Option<&mut [T]>, size: usize) -> Vec<Option<&mut [T]>> {
            match buf {
                Some(b) => b.chunks_mut(size.max(1)).map(Some).collect(),
                None => Vec::new(),
            }
        }
        let f = per(&self.features, n);
        let r = per(&self.rows, n);
        let l = per(&self.levels, n);
        let ff = per(&self.final_features, n);
        let mut features = cut(self.features, f * chunk).into_iter();
        let mut rows = cut(self.rows, r * chunk).into_iter();
        let mut levels = cut(self.levels, l * chunk).into_iter();
        let mut finals = cut(self.final_features, ff * chunk).into_iter();
        self.steps
            .chunks_mut(chunk)
            .map(|steps| BatchOut {
                steps,
                features: features.next().flatten(),
                rows: rows.next().flatten(),
                levels: levels.next().flatten(),
                final_features: finals.next().flatten(),
            })
            .collect()
    }
}

impl Env {
    /// Draws the match as it stands into `canvas` (the pitch, both teams with their levels'
    /// rings, the ball).
    pub fn draw(&mut self, canvas: &mut crate::raster::Canvas) {
        use crate::logic::pitch::{BALL_RADIUS_M, ROBOT_SIZE_M};
        use crate::raster::{Frame, PitchShape, RobotMark};
        let pitch = self.spec.config.pitch();
        let (robots, ball) = self.bodies();
        let marks: Vec<RobotMark> = robots
            .iter()
            .map(|(id, b, level)| RobotMark {
                side: id.team.into(),
                pos: b.pos.into(),
                heading: b.heading,
                level: Some(level.index() as u8),
                size_m: ROBOT_SIZE_M,
            })
            .collect();
        canvas.draw(&Frame {
            pitch: PitchShape::from(&pitch),
            robots: &marks,
            ball: ball.pos.into(),
            ball_radius_m: BALL_RADIUS_M,
            trail: &[],
        });
    }
}

/// An environment as the Python API describes it, in names: what [`EnvOptions::build`]
/// checks and turns into an [`EnvSpec`]. A kind is `aspl`, `q`, `scripted`, `random` or
/// the path of a policy file (`.json` or `.json.gz`, its kind read from the file).
#[derive(Clone, Debug, PartialEq)]
pub struct EnvOptions {
    /// Robots a side, 1 to 11.
    pub team_size: usize,
    /// `blue` or `yellow`.
    pub control: String,
    /// Controlled robots (numbers 1 up); `None`: the whole team.
    pub agents: Option<usize>,
    /// The kind of the controlled team's other robots.
    pub teammates: String,
    /// The other team's kind.
    pub opponent: String,
    /// `aspl`, `levels`, `flat` or `raw`.
    pub action_space: String,
    /// `features` or `state_index`.
    pub observation: String,
    /// `trial` or `game`.
    pub episode: String,
    /// A config file (RON, gzipped or not) to start from; `None`: the defaults.
    pub config: Option<std::path::PathBuf>,
    /// Decision cycles per game; `None`: the config's.
    pub game_cycles: Option<u32>,
    /// Whether the teams of learning kinds learn as they play.
    pub learn: bool,
}

impl Default for EnvOptions {
    fn default() -> Self {
        EnvOptions {
            team_size: 5,
            control: "blue".into(),
            agents: None,
            teammates: "aspl".into(),
            opponent: "aspl".into(),
            action_space: "aspl".into(),
            observation: "features".into(),
            episode: "trial".into(),
            config: None,
            game_cycles: None,
            learn: false,
        }
    }
}

impl EnvOptions {
    /// Checks every option and builds the spec; the error names the option at fault.
    pub fn build(&self) -> Result<EnvSpec, String> {
        use crate::logic::config::MAX_TEAM_SIZE;
        if !(1..=MAX_TEAM_SIZE).contains(&self.team_size) {
            return Err(format!(
                "team_size = {}: a team has 1 to {MAX_TEAM_SIZE} robots",
                self.team_size
            ));
        }
        let control = match self.control.as_str() {
            "blue" => Team::Blue,
            "yellow" => Team::Yellow,
            other => return Err(format!("control = `{other}`: expected blue or yellow")),
        };
        let agents = self.agents.unwrap_or(self.team_size);
        if agents == 0 || agents > self.team_size {
            return Err(format!(
                "agents = {agents}: 1 to team_size ({})",
                self.team_size
            ));
        }
        let action_space: ActionSpace = self
            .action_space
            .parse()
            .map_err(|e| format!("action_space: {e}"))?;
        let observation: ObsMode = self
            .observation
            .parse()
            .map_err(|e| format!("observation: {e}"))?;
        let episode: Episode = self.episode.parse().map_err(|e| format!("episode: {e}"))?;
        let mut config = match &self.config {
            Some(path) => crate::files::load_config(path).map_err(|e| format!("config: {e}"))?,
            None => SimConfig::default(),
        };
        if let Some(c) = self.game_cycles {
            config.cycles_per_game = c;
        }
        for team in Team::BOTH {
            config.team_mut(team).size = self.team_size;
            config.team_mut(team).external = 0;
        }
        let mut files = PerTeam::new(None, None);
        let mut kind_of = |team: Team, what: &str, name: &str| -> Result<TeamKind, String> {
            if let Ok(k) = name.parse::<TeamKind>() {
                if matches!(k, TeamKind::Human | TeamKind::External) {
                    return Err(format!(
                        "{what} = `{name}`: expected aspl, q, scripted, random or a policy file"
                    ));
                }
                return Ok(k);
            }
            let path = std::path::Path::new(name);
            if !(name.ends_with(".json") || name.ends_with(".json.gz")) {
                return Err(format!(
                    "{what} = `{name}`: not a kind (aspl, q, scripted, random) nor a policy file (.json, .json.gz)"
                ));
            }
            let kind = crate::files::policy_kind(path).map_err(|e| format!("{what}: {e}"))?;
            files[team] = Some(path.to_path_buf());
            Ok(kind)
        };
        let opponent = kind_of(control.opponent(), "opponent", &self.opponent)?;
        config.team_mut(control.opponent()).kind = opponent;
        let own = if agents == self.team_size {
            TeamKind::External
        } else {
            kind_of(control, "teammates", &self.teammates)?
        };
        config.team_mut(control).kind = own;
        config.validate().map_err(|e| format!("config: {e}"))?;
        let mut policies = PerTeam::new(None, None);
        for team in Team::BOTH {
            if let Some(path) = &files[team] {
                let what = if team == control {
                    "teammates"
                } else {
                    "opponent"
                };
                policies[team] = Some(
                    crate::files::load_policy(path, &config, team)
                        .map_err(|e| format!("{what}: {e}"))?,
                );
            }
        }
        EnvSpec::new(
            config,
            control,
            agents,
            action_space,
            observation,
            episode,
            policies,
            self.learn,
        )
    }
}

//! [`Session`]: the one handle on a running match. Everything outside `sim/` (the trainer,
//! the evaluator, the benchmark, the app, and next the Python API and replays) builds,
//! steps, commands and reads a match through it, and none of them touches the ECS world:
//! the resources and components of [`super::world`] are the simulation's own.
//!
//! - Building: [`Session::new`] with a config, the policies to start from and a
//!   [`Learning`] set-up.
//! - Stepping: one loop, [`Session::step_until`] (a step limit, a wall-clock deadline
//!   checked at cycle boundaries, and a look at every step), and [`Session::play_game`].
//! - Commands: [`Session::new_game`], [`Session::place_ball`], [`Session::drive`],
//!   [`Session::set_learning`], [`Session::replace_policy`], [`Session::update_live`],
//!   [`Session::stand_in`].
//! - Views: [`Session::robots`], [`Session::ball`], [`Session::inspect`],
//!   [`Session::clock`], [`Session::game_stats`], [`Session::log`],
//!   [`Session::policies`].

use bevy::ecs::world::World;
use bevy::math::Vec2;
use bevy::platform::time::Instant;
use bevy::prelude::*;
use bevy_rapier2d::prelude::ExternalForce;

use super::referee::learner_on;
use super::sensing::perceive;
use super::spawn::kickoff_heading;
use super::{
    AsplLevel, Ball, ChosenAction, GameLog, GameReport, GameStats, HumanCommand, KickEvent,
    LearnControl, Learner, MatchConfig, MatchPitch, MatchState, Perception, Policies,
    PotentialField, Robot, SimControl, StepEvents, TrialEnd, headless_app, pose,
};
use super::{ExternalAction, ExternalCommand};
use crate::logic::aspl::{Level, SUBSPACE};
use crate::logic::aspl::{rule_context, select_level};
use crate::logic::config::{ConfigError, SimConfig, TeamKind};
use crate::logic::field::{LocalView, Potentials, potentials};
use crate::logic::pitch::Pitch;
use crate::logic::policy::TeamPolicy;
use crate::logic::qlearning::{beta_at, boltzmann_probs};
use crate::logic::team::{PerTeam, RobotId, Team};
use bevy_rapier2d::prelude::Velocity;
use serde::{Deserialize, Serialize};

use super::RobotRng;
use super::recording::Recorder;
use crate::replay;

/// The length of the β schedule when nothing says otherwise: the paper's 1000 games.
pub const DEFAULT_SCHEDULE_GAMES: u32 = 1000;

/// Where the Boltzmann β of a session stands (it rises from `beta_start` to `beta_end`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BetaSchedule {
    /// A run of this many games, from its start (the trainer).
    Run(u32),
    /// Continue the policies' own training: from the games they were trained for (the most
    /// of the two teams) to their end value; fresh tables follow the 1000-game schedule.
    /// Kept up to date when a policy is replaced (the app).
    ContinueTrained,
}

/// How a session learns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Learning {
    /// Per team: learning on (Boltzmann choice, backups). Ignored for kinds that do not
    /// learn.
    pub on: PerTeam<bool>,
    /// The β schedule.
    pub schedule: BetaSchedule,
}

impl Learning {
    /// Both teams learn over a run of `games` games.
    pub fn run(games: u32) -> Learning {
        Learning {
            on: PerTeam::new(true, true),
            schedule: BetaSchedule::Run(games),
        }
    }

    /// Frozen, greedy play: nothing learns.
    pub fn frozen() -> Learning {
        Learning {
            on: PerTeam::new(false, false),
            schedule: BetaSchedule::Run(DEFAULT_SCHEDULE_GAMES),
        }
    }
}

/// The match clock and score.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Clock {
    /// 0-based index of the current game.
    pub game: u32,
    /// Decision cycles completed in the current game.
    pub cycle: u32,
    /// Physics steps into the current game.
    pub step: u64,
    /// Goals in the current game.
    pub score: PerTeam<u32>,
    /// Trials finished in the current game.
    pub trials: u32,
}

/// What one physics step left, for a look at every step of [`Session::step_until`].
#[derive(Clone, Copy, Debug)]
pub struct StepView<'a> {
    /// Physics steps run since the session was built, this one included.
    pub step: u64,
    /// The ball's position after the step.
    pub ball: Vec2,
    /// The kicks of the step, classified by the referee.
    pub kicks: &'a [KickEvent],
    /// Where collision episodes began in the step.
    pub collisions: &'a [Vec2],
    /// The trial that ended in the step, if one did.
    pub trial_end: Option<TrialEnd>,
}

/// What one robot looks like now.
#[derive(Clone, Debug)]
pub struct RobotView {
    /// Team and number.
    pub id: RobotId,
    /// Position (m).
    pub pos: Vec2,
    /// Heading (rad).
    pub heading: f32,
    /// The ASPL level of its current cycle.
    pub level: Level,
    /// Its four potentials and their vectors.
    pub potentials: Potentials,
    /// The drive force it applies (N), pitch coordinates.
    pub drive: Vec2,
    /// Whether it is in its learning phase.
    pub learning: bool,
}

/// A robot's last decision and the table entries behind it (the app's inspector).
#[derive(Clone, Debug)]
pub struct Inspection {
    /// Team and number.
    pub id: RobotId,
    /// Its team's kind.
    pub kind: TeamKind,
    /// The state index of its last decision.
    pub state: u32,
    /// The state's parts (ball distance, ball bearing, opponent distance, opponent
    /// bearing, pitch band, teammate nearer), in the encoding's order.
    pub parts: [u32; 6],
    /// The potentials of its last decision.
    pub potentials: Potentials,
    /// Its level.
    pub level: Level,
    /// The chosen action inside the level's subspace (d · 5 + f).
    pub action: usize,
    /// The 5 × 5 Q-values of that level in that state (d rows, f columns), if the team
    /// learns.
    pub q: Option<[f32; SUBSPACE]>,
    /// Updates each of those entries has had.
    pub counts: Option<[u32; SUBSPACE]>,
    /// The Boltzmann probabilities of those actions at the current β (for pure Q: the
    /// share of the 200-action distribution that falls on this level's 25).
    pub probs: Option<[f32; SUBSPACE]>,
    /// The current β.
    pub beta: f32,
    /// Whether the robot learns in this game.
    pub learning: bool,
}

/// A match between two games: what a new session needs, beside the config and the tables,
/// to continue it to the same bits (the trainer's checkpoints).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Between {
    /// Games finished.
    pub games_played: u32,
    /// Every robot's random stream: how many 32-bit words it has drawn, in canonical order.
    pub streams: Vec<(RobotId, String)>,
}

/// A running match: the world of the simulation's headless app, reachable only through
/// these methods. The session keeps the app's world alone (the app's runner is not `Send`),
/// so a session can move to another thread (the Python API's worker threads).
pub struct Session {
    world: World,
    /// Each side's kind in the config it was built with (a stand-in changes the live one).
    own_kinds: PerTeam<TeamKind>,
    schedule: BetaSchedule,
    steps: u64,
    recorder: Option<Recorder>,
}

impl Session {
    /// A match of `config` (validated), starting from `policies` where given (fresh tables
    /// otherwise; a team whose kind does not learn has none), learning as `learning` says.
    pub fn new(
        config: SimConfig,
        policies: PerTeam<Option<TeamPolicy>>,
        learning: Learning,
    ) -> Result<Session, ConfigError> {
        let mut app = headless_app(config)?;
        let mut world = std::mem::take(app.world_mut());
        let mut have = world.resource_mut::<Policies>();
        for (slot, p) in have.0.0.iter_mut().zip(policies.0) {
            if p.is_some() {
                *slot = p;
            }
        }
        world.resource_mut::<LearnControl>().learning = learning.on;
        let own_kinds = {
            let c = &world.resource::<MatchConfig>().0;
            PerTeam::from_fn(|t| c.team(t).kind)
        };
        let mut session = Session {
            world,
            own_kinds,
            schedule: learning.schedule,
            steps: 0,
            recorder: None,
        };
        session.apply_schedule();
        Ok(session)
    }

    pub(super) fn world(&self) -> &World {
        &self.world
    }

    pub(super) fn world_mut(&mut self) -> &mut World {
        &mut self.world
    }

    fn apply_schedule(&mut self) {
        let (before, total) = match self.schedule {
            BetaSchedule::Run(games) => (0, games),
            BetaSchedule::ContinueTrained => {
                let trained = self
                    .policies()
                    .iter()
                    .flatten()
                    .map(|p| p.games_trained)
                    .max()
                    .unwrap_or(0);
                let trained = u32::try_from(trained).unwrap_or(u32::MAX);
                let total = if trained > 0 {
                    trained
                } else {
                    DEFAULT_SCHEDULE_GAMES
                };
                (trained, total)
            }
        };
        let mut control = self.world_mut().resource_mut::<LearnControl>();
        control.games_before = before;
        control.total_games = total;
    }

    // ---- stepping ----------------------------------------------------------------------

    /// Runs up to `limit` physics steps (unbounded if `None`), stopping early at the first
    /// decision-cycle boundary past `deadline`, and shows each step to `on_step`. Returns
    /// the steps run. The deadline only decides how many steps run now, never what they
    /// compute.
    pub fn step_until(
        &mut self,
        limit: Option<u32>,
        deadline: Option<Instant>,
        mut on_step: impl FnMut(&StepView),
    ) -> u32 {
        self.run(limit, deadline, false, Some(&mut on_step))
    }

    /// Runs `steps` physics steps.
    pub fn run_steps(&mut self, steps: u32) -> u32 {
        self.run(Some(steps), None, false, None)
    }

    /// Steps until the current game ends and returns its report. The next step starts a
    /// new game (kick-off, the learners of the next phase).
    pub fn play_game(&mut self) -> GameReport {
        self.run(None, None, true, None);
        self.log()
            .last()
            .cloned()
            .expect("a finished game is logged")
    }

    /// The one stepping loop. Every system of the simulation lives in `FixedUpdate` (a test
    /// checks that the other fixed schedules are empty), so the loop holds that one schedule
    /// out of the world for the whole call instead of paying for five schedules per step.
    fn run(
        &mut self,
        limit: Option<u32>,
        deadline: Option<Instant>,
        until_game_over: bool,
        mut on_step: Option<&mut dyn FnMut(&StepView)>,
    ) -> u32 {
        let per_cycle = self.config().steps_per_cycle;
        let base = self.steps;
        let mut done = 0u32;
        let recorder = &mut self.recorder;
        self.world.schedule_scope(FixedUpdate, |world, schedule| {
            let mut ball = world.query_filtered::<&Transform, With<Ball>>();
            let mut recorded = recorder.is_some().then(|| world.query());
            while limit.is_none_or(|n| done < n)
                && !deadline
                    .is_some_and(|d| at_cycle_boundary(world, per_cycle) && Instant::now() >= d)
            {
                schedule.run(world);
                done += 1;
                if let (Some(r), Some(q)) = (recorder.as_mut(), recorded.as_mut()) {
                    r.after_step(world, q, &mut ball);
                }
                if let Some(f) = on_step.as_mut() {
                    let at = ball
                        .single(world)
                        .map_or(Vec2::ZERO, |t| t.translation.truncate());
                    let events = world.resource::<StepEvents>();
                    f(&StepView {
                        step: base + u64::from(done),
                        ball: at,
                        kicks: &events.kicks,
                        collisions: &events.collisions,
                        trial_end: events.trial_end,
                    });
                }
                if until_game_over && world.resource::<MatchState>().game_over {
                    break;
                }
            }
        });
        self.steps += u64::from(done);
        done
    }

    /// Starts recording a replay: every decision cycle that begins from the next step on
    /// becomes a [`replay::Frame`] (recording again starts afresh). Recording only reads the
    /// world: the match plays the same bits.
    pub fn start_recording(&mut self) {
        let s = self.world().resource::<MatchState>();
        let kick_off = !s.started || s.game_over || self.world().resource::<SimControl>().kick_off;
        self.recorder = Some(Recorder::new(kick_off));
    }

    /// Stops recording and returns the frames, in order (empty when not recording). After
    /// [`Session::play_game`] they are the game's, for [`replay::Header::robots`]' order.
    pub fn stop_recording(&mut self) -> Vec<replay::Frame> {
        self.recorder
            .take()
            .map(Recorder::finish)
            .unwrap_or_default()
    }

    /// The match between two games: `None` in the middle of a game.
    pub fn between(&mut self) -> Option<Between> {
        let state = self.world().resource::<MatchState>();
        let games_played = match (state.started, state.game_over) {
            (false, _) => 0,
            (true, true) => state.game + 1,
            (true, false) => return None,
        };
        let world = self.world_mut();
        let mut q = world.query::<(&Robot, &RobotRng)>();
        let mut streams: Vec<(RobotId, String)> = q
            .iter(world)
            .map(|(r, rng)| (r.id, rng.0.get_word_pos().to_string()))
            .collect();
        streams.sort();
        Some(Between {
            games_played,
            streams,
        })
    }

    /// Continues a match from `between`, in a session that has not stepped yet and was built
    /// with the same config and the tables of that moment: its next game is game
    /// `between.games_played`, and every robot's random stream stands where it stood.
    pub fn continue_from(&mut self, between: &Between) -> Result<(), String> {
        if self.steps > 0 {
            return Err("a session continues a match only before its first step".into());
        }
        if !self.config().fresh_physics_each_game {
            return Err(
                "continuing a match needs `fresh_physics_each_game: true` in the config".into(),
            );
        }
        let world = self.world_mut();
        let mut q = world.query::<(&Robot, &mut RobotRng)>();
        let mut ids: Vec<RobotId> = q.iter(world).map(|(r, _)| r.id).collect();
        ids.sort();
        let theirs: Vec<RobotId> = between.streams.iter().map(|(id, _)| *id).collect();
        if ids != theirs {
            return Err(format!(
                "the checkpoint has {} robots, this match {}",
                theirs.len(),
                ids.len()
            ));
        }
        for (robot, mut rng) in q.iter_mut(world) {
            let (_, pos) = between
                .streams
                .iter()
                .find(|(id, _)| *id == robot.id)
                .expect("the same robots");
            let pos: u128 = pos
                .parse()
                .map_err(|_| format!("not a stream position: `{pos}`"))?;
            rng.0.set_word_pos(pos);
        }
        if between.games_played > 0 {
            // The next step starts a new game, as after the last step of a game.
            *world.resource_mut::<MatchState>() = MatchState {
                game: between.games_played - 1,
                started: true,
                game_over: true,
                ..MatchState::default()
            };
        }
        Ok(())
    }

    // ---- commands ----------------------------------------------------------------------

    /// Abandons the current game at the next step and kicks off a new one (same match, same
    /// policies).
    pub fn new_game(&mut self) {
        self.world_mut().resource_mut::<SimControl>().new_game = true;
    }

    /// Lets `kind`, a kind without tables (scripted or random), play `team`'s side from the
    /// next game on; `None` gives the side back to its own kind. The team's tables sit the
    /// games out untouched and stay in [`Session::policies`]. Only between games (before
    /// the first step, or after a game's last), and not for a human or external team. How
    /// `train` plays a config's [`crate::logic::config::Sparring`] games.
    pub fn stand_in(&mut self, team: Team, kind: Option<TeamKind>) -> Result<(), String> {
        let own = self.own_kinds[team];
        let kind = kind.unwrap_or(own);
        if kind != own && !kind.can_stand_in() {
            return Err(format!(
                "a stand-in for {} must be scripted or random, not `{kind}`",
                team.name()
            ));
        }
        let t = self.config().team(team);
        let (live, external) = (t.kind, t.external);
        if kind != own && (external > 0 || matches!(own, TeamKind::Human | TeamKind::External)) {
            return Err(format!(
                "{} is played from outside ({own}); a stand-in cannot take its side",
                team.name()
            ));
        }
        let state = self.world().resource::<MatchState>();
        if state.started && !state.game_over {
            return Err("a stand-in takes a side only between games".into());
        }
        if live != kind {
            self.world_mut()
                .resource_mut::<MatchConfig>()
                .0
                .team_mut(team)
                .kind = kind;
        }
        Ok(())
    }

    /// Puts robots and ball back to the kick-off positions at the next step (a new trial),
    /// keeping the clock and the score.
    pub fn kick_off(&mut self) {
        self.world_mut().resource_mut::<SimControl>().kick_off = true;
    }

    /// Moves the ball to `at` (clamped inside the pitch) and stops it, at the next step.
    pub fn place_ball(&mut self, at: Vec2) {
        let pitch = self.pitch();
        let half = Vec2::new(pitch.half_length(), pitch.half_width());
        let at = at.clamp(-half * 0.95, half * 0.95);
        self.world_mut().resource_mut::<SimControl>().place_ball = Some(at);
    }

    /// Drives robot `id` of a `human` team: a direction and throttle (length ≤ 1, pitch
    /// coordinates) and a kick; every other robot of a human team keeps to its home (Search,
    /// as `rule.home_follows_ball` and `rule.keeper_in_goal` place it). `None` releases all
    /// of them. Returns whether `id` takes the command (its team is human).
    pub fn drive(&mut self, id: Option<RobotId>, drive: Vec2, kick: bool) -> bool {
        let drive = drive.clamp_length_max(1.0);
        let config = self.config();
        let human = id.filter(|id| config.team(id.team).kind == TeamKind::Human);
        let world = self.world_mut();
        let mut q = world.query::<(&Robot, &mut HumanCommand)>();
        for (robot, mut cmd) in q.iter_mut(world) {
            let next = if Some(robot.id) == human {
                HumanCommand { drive, kick }
            } else {
                HumanCommand::default()
            };
            // Written only on a change, so change detection means a change.
            if *cmd != next {
                *cmd = next;
            }
        }
        human.is_some()
    }

    /// Learning on or off for `team` from now on: the robots whose turn it is start (or
    /// stop) at once, not at the next game; stopping drops their unfinished histories.
    pub fn set_learning(&mut self, team: Team, on: bool) {
        let config = self.config().clone();
        let world = &mut self.world;
        world.resource_mut::<LearnControl>().learning[team] = on;
        let game = world.resource::<MatchState>().game;
        let control = world.resource::<LearnControl>().clone();
        let mut q = world.query::<(&Robot, &mut Learner)>();
        for (robot, mut learner) in q.iter_mut(world) {
            if robot.id.team == team {
                learner.learning = learner_on(&config, &control, robot.id, game);
                if !on {
                    learner.history.clear();
                }
            }
        }
    }

    /// Replaces `team`'s tables (`None`: fresh, untrained ones). A
    /// [`BetaSchedule::ContinueTrained`] session continues β from the new policies.
    pub fn replace_policy(&mut self, team: Team, policy: Option<TeamPolicy>) {
        let policy = policy.or_else(|| {
            let c = self.config();
            // The team's own kind, also while a stand-in plays its side.
            let kind = self.own_kinds[team];
            TeamPolicy::new(
                kind,
                c.team(team).size,
                c.state.states(),
                c.learning_for(kind),
            )
        });
        self.world_mut().resource_mut::<Policies>().0[team] = policy;
        self.apply_schedule();
    }

    /// Copies the live fields of `draft` (the weights, the rule ε, the learning
    /// hyper-parameters but `h_max`) into the running match, if the result is valid; they
    /// take effect at the next decision cycle. Returns whether anything changed.
    pub fn update_live(&mut self, draft: &SimConfig) -> Result<bool, ConfigError> {
        let now = self.config();
        if draft.potentials == now.potentials
            && draft.rule == now.rule
            && draft.learning == now.learning
        {
            return Ok(false);
        }
        let mut next = now.clone();
        next.potentials = draft.potentials.clone();
        next.rule = draft.rule.clone();
        next.learning = crate::logic::qlearning::LearnConfig {
            h_max: now.learning.h_max,
            ..draft.learning.clone()
        };
        next.validate()?;
        self.world_mut().resource_mut::<MatchConfig>().0 = next;
        Ok(true)
    }

    // ---- views -------------------------------------------------------------------------

    /// The config the match runs with (live changes included).
    pub fn config(&self) -> &SimConfig {
        &self.world().resource::<MatchConfig>().0
    }

    /// The resolved pitch.
    pub fn pitch(&self) -> Pitch {
        self.config().pitch()
    }

    /// Physics steps run since the session was built.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The match clock and the current game's score.
    pub fn clock(&self) -> Clock {
        let s = self.world().resource::<MatchState>();
        Clock {
            game: s.game,
            cycle: s.cycle,
            step: s.step,
            score: PerTeam(s.score),
            trials: s.trials,
        }
    }

    /// The current game's counters so far.
    pub fn game_stats(&self) -> &GameStats {
        self.world().resource::<GameStats>()
    }

    /// Every game finished since the session was built.
    pub fn log(&self) -> &[GameReport] {
        &self.world().resource::<GameLog>().0
    }

    /// The teams' tables (`None` for teams that do not learn).
    pub fn policies(&self) -> &PerTeam<Option<TeamPolicy>> {
        &self.world().resource::<Policies>().0
    }

    /// Whether learning is on for a team.
    pub fn learning(&self, team: Team) -> bool {
        self.world().resource::<LearnControl>().learning[team]
    }

    /// Every robot, in canonical order (Blue first, by number).
    pub fn robots(&mut self) -> Vec<RobotView> {
        let world = self.world_mut();
        let mut q = world.query::<(
            &Robot,
            &Transform,
            &AsplLevel,
            &PotentialField,
            &ExternalForce,
            &Learner,
        )>();
        let mut out: Vec<RobotView> = q
            .iter(world)
            .map(|(r, t, level, field, force, learner)| {
                let (pos, heading) = pose(t);
                RobotView {
                    id: r.id,
                    pos,
                    heading,
                    level: level.0,
                    potentials: field.potentials,
                    drive: force.force,
                    learning: learner.learning,
                }
            })
            .collect();
        out.sort_by_key(|r| r.id);
        out
    }

    /// The ball's position.
    pub fn ball(&mut self) -> Vec2 {
        let world = self.world_mut();
        let mut q = world.query_filtered::<&Transform, With<Ball>>();
        q.iter(world)
            .next()
            .map_or(Vec2::ZERO, |t| t.translation.truncate())
    }

    /// Robot `id`'s last decision and the table entries behind it.
    pub fn inspect(&mut self, id: RobotId) -> Option<Inspection> {
        let world = self.world_mut();
        let mut q = world.query::<(
            &Robot,
            &Perception,
            &PotentialField,
            &ChosenAction,
            &Learner,
        )>();
        let (perception, field, chosen, learner) = q
            .iter(world)
            .find(|(r, ..)| r.id == id)
            .map(|(_, p, f, c, l)| (p.0.clone(), f.potentials, *c, l.learning))?;
        // Read from here on: the config by reference (the inspector runs every frame).
        let world = self.world();
        let config = &world.resource::<MatchConfig>().0;
        let pitch = world.resource::<MatchPitch>().0;
        let control = world.resource::<LearnControl>();
        let state = world.resource::<MatchState>();
        let kind = config.team(id.team).kind;
        let beta = beta_at(
            config.learning_for(kind),
            control.games_before.saturating_add(state.game),
            control.total_games,
        );
        let policy = world.resource::<Policies>().0[id.team].as_ref();
        let (mut q_vals, mut counts, mut probs) = (None, None, None);
        if let Some(policy) = policy {
            let table = &policy.tables[policy.table_for(id.number)];
            let at = policy.row_of(chosen.state, chosen.level);
            if at.row < table.rows() {
                let values = table.row(at.row);
                let mut p = Vec::new();
                boltzmann_probs(values, beta, &mut p);
                let slice =
                    |v: &[f32]| -> [f32; SUBSPACE] { std::array::from_fn(|i| v[at.offset + i]) };
                // With row baselines the entries are advantages: the value is b + A.
                let (b, _) = table.baseline(at.row);
                q_vals = Some(slice(values).map(|a| b + a));
                probs = Some(slice(&p));
                let c = table.counts(at.row);
                counts = Some(std::array::from_fn(|i| c[at.offset + i]));
            }
        }
        Some(Inspection {
            id,
            kind,
            state: chosen.state,
            parts: config.state.parts(&perception, &pitch),
            potentials: field,
            level: chosen.level,
            action: chosen.action,
            q: q_vals,
            counts,
            probs,
            beta,
            learning: learner && control.learning[id.team],
        })
    }
}

/// A body's pose and motion.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Body {
    /// Position (m).
    pub pos: Vec2,
    /// Heading (rad; 0 for the ball).
    pub heading: f32,
    /// Velocity (m/s).
    pub velocity: Vec2,
    /// Angular velocity (rad/s).
    pub spin: f32,
}

/// What one robot will see when the next decision cycle begins ([`Session::observe`]).
#[derive(Clone, Debug)]
pub struct Observation {
    /// Team and number.
    pub id: RobotId,
    /// Its pose and motion.
    pub body: Body,
    /// Its local view (the ball, both goals, its home, the robots within its range).
    pub view: LocalView,
    /// The robots within its range, in canonical order, with their motion.
    pub seen: Vec<(RobotId, Body)>,
    /// Its four potentials (equation 1).
    pub potentials: Potentials,
    /// The level the rule ε gives it.
    pub level: Level,
    /// The paper's discrete state i(p, t) (the pure-Q table's row).
    pub state: u32,
    /// Its state at that level as ASPL's table keys it
    /// ([`crate::logic::discretize::StateEncoding::encode_level`]).
    pub level_state: u32,
}

/// The [`Observation`]s of the robots asked for, and every body, at the start of the next
/// decision cycle.
#[derive(Clone, Debug)]
pub struct Observations {
    /// The robots asked for, in canonical order (Blue first, by number).
    pub robots: Vec<Observation>,
    /// Every robot's body, in canonical order.
    pub bodies: Vec<(RobotId, Body)>,
    /// The ball.
    pub ball: Body,
}

impl Session {
    /// Steps to the next decision-cycle boundary (a whole cycle from one). Returns the steps
    /// run.
    pub fn run_cycle(&mut self) -> u32 {
        let per_cycle = u64::from(self.config().steps_per_cycle);
        let world = self.world();
        let s = world.resource::<MatchState>();
        let fresh = !s.started || s.game_over || world.resource::<SimControl>().new_game;
        let left = if fresh {
            per_cycle
        } else {
            per_cycle - s.step % per_cycle
        };
        self.run_steps(left as u32)
    }

    /// Tells external robots what to do from the next decision cycle on (until told
    /// otherwise), all or none: a robot that is not external or an action out of range
    /// refuses the whole list.
    pub fn act(&mut self, actions: &[(RobotId, ExternalAction)]) -> Result<(), String> {
        let config = self.config();
        for &(id, action) in actions {
            if id.number == 0 || usize::from(id.number) > config.team(id.team).size {
                return Err(format!(
                    "there is no robot {} {}",
                    id.team.name(),
                    id.number
                ));
            }
            if !config.is_external(id) {
                return Err(format!(
                    "robot {} {} is not external (its team plays `{}`)",
                    id.team.name(),
                    id.number,
                    config.team(id.team).kind
                ));
            }
            match action {
                ExternalAction::Subspace(a) | ExternalAction::Level(_, a) if a >= SUBSPACE => {
                    return Err(format!(
                        "action index {a} is out of range: a subspace has {SUBSPACE} actions (d · 5 + f)"
                    ));
                }
                ExternalAction::Raw { drive, kick } if !(drive.is_finite() && kick.is_finite()) => {
                    return Err("a raw action must be finite".into());
                }
                _ => {}
            }
        }
        // One pass over the robots for the whole list (this runs every cycle of an env).
        let world = self.world_mut();
        let mut q = world.query::<(&Robot, &mut ExternalCommand)>();
        for (robot, mut cmd) in q.iter_mut(world) {
            if let Some(&(_, action)) = actions.iter().find(|(id, _)| *id == robot.id)
                && cmd.0 != Some(action)
            {
                cmd.0 = Some(action);
            }
        }
        Ok(())
    }

    /// What the robots `which` accepts will see when the next decision cycle begins: the
    /// current bodies, or the kick-off positions when the next step kicks off (a new game,
    /// after a goal), through the same perception, potentials, rule ε and state encoding as
    /// the decision step itself; and every body. Meant for cycle boundaries, where an
    /// external robot decides.
    pub fn observe(&mut self, which: impl Fn(RobotId) -> bool) -> Observations {
        let world = &mut self.world;
        let mut bodies = world.query::<(&Robot, &Transform, &Velocity)>();
        let mut robots: Vec<(Robot, Body)> = bodies
            .iter(world)
            .map(|(r, t, v)| {
                let (pos, heading) = pose(t);
                (
                    *r,
                    Body {
                        pos,
                        heading,
                        velocity: v.linear,
                        spin: v.angular,
                    },
                )
            })
            .collect();
        robots.sort_by_key(|(r, _)| r.id);
        let mut ball_q = world.query_filtered::<(&Transform, &Velocity), With<Ball>>();
        let mut ball = ball_q
            .iter(world)
            .next()
            .map_or(Body::default(), |(t, v)| Body {
                pos: t.translation.truncate(),
                heading: 0.0,
                velocity: v.linear,
                spin: v.angular,
            });
        let world = &self.world;
        let config = &world.resource::<MatchConfig>().0;
        let pitch = world.resource::<MatchPitch>().0;
        let state = world.resource::<MatchState>();
        let control = world.resource::<SimControl>();
        if !state.started || state.game_over || control.new_game || control.kick_off {
            for (robot, body) in &mut robots {
                *body = Body {
                    pos: robot.home,
                    heading: kickoff_heading(robot.id.team),
                    ..Body::default()
                };
            }
            ball = Body::default();
        }
        if let Some(at) = control.place_ball {
            ball = Body {
                pos: at,
                ..Body::default()
            };
        }
        let snapshot: Vec<(RobotId, Vec2)> = robots.iter().map(|(r, b)| (r.id, b.pos)).collect();
        let range2 = config.view_range_m.map(|r| r * r);
        let observed = robots
            .iter()
            .filter(|(robot, _)| which(robot.id))
            .map(|(robot, body)| {
                let mut view = LocalView::default();
                perceive(
                    config,
                    &pitch,
                    robot,
                    body.pos,
                    body.heading,
                    ball.pos,
                    &snapshot,
                    &mut view,
                );
                let pot = potentials(&view, &config.potentials);
                let context =
                    rule_context(&view, &pot, &pitch, &config.potentials, config.rule.press);
                let level = select_level(&context, &config.rule);
                let seen = robots
                    .iter()
                    .filter(|(o, b)| {
                        o.id != robot.id
                            && !range2.is_some_and(|r2| b.pos.distance_squared(body.pos) > r2)
                    })
                    .map(|(o, b)| (o.id, *b))
                    .collect();
                Observation {
                    id: robot.id,
                    body: *body,
                    state: config.state.encode(&view, &pitch),
                    level_state: config.state.encode_level(&view, &pitch, level),
                    view,
                    seen,
                    potentials: pot,
                    level,
                }
            })
            .collect();
        Observations {
            robots: observed,
            bodies: robots.iter().map(|(r, b)| (r.id, *b)).collect(),
            ball,
        }
    }
}

/// Whether the next step begins a decision cycle (or a new game).
fn at_cycle_boundary(world: &World, per_cycle: u32) -> bool {
    let s = world.resource::<MatchState>();
    !s.started
        || s.game_over
        || world.resource::<SimControl>().new_game
        || s.step.is_multiple_of(u64::from(per_cycle))
}

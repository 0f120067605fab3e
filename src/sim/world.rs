//! The components and resources of the simulation, its own: outside `sim/` a match is
//! reached only through [`super::Session`].

use bevy::prelude::*;
use rand::rngs::ChaCha8Rng;

use crate::logic::aspl::{Level, NEUTRAL_ACTION, RuleContext};
use crate::logic::attempts::{AttemptTracker, ContactEpisodes, KickClass};
use crate::logic::config::SimConfig;
use crate::logic::field::{LocalView, Potentials};
use crate::logic::pitch::{Pitch, RobotId, Team};
use crate::logic::policy::TeamPolicy;
use crate::logic::qlearning::History;
use crate::logic::team::PerTeam;

pub use super::metrics::{GameReport, GameStats, TeamStats};

/// The config of the running match. Changes to weights, thresholds and learning
/// hyper-parameters take effect at the next decision cycle; team sizes and kinds need a new
/// app.
#[derive(Resource, Clone, Debug, Deref, DerefMut)]
pub struct MatchConfig(pub SimConfig);

/// The resolved pitch geometry of the match.
#[derive(Resource, Clone, Copy, Debug, Deref)]
pub struct MatchPitch(pub Pitch);

/// A robot: its identity and its place in the formation. Robots live for the whole match
/// and are teleported at kick-off, never respawned.
#[derive(Component, Clone, Copy, Debug)]
pub struct Robot {
    /// Team and shirt number.
    pub id: RobotId,
    /// Kick-off and home position.
    pub home: Vec2,
}

/// The ball.
#[derive(Component, Clone, Copy, Debug, Default)]
pub struct Ball;

/// A wall, goal post or corner chamfer.
#[derive(Component, Clone, Copy, Debug, Default)]
pub struct Wall;

/// What the robot perceived at the last decision cycle.
#[derive(Component, Clone, Debug, Default, Deref, DerefMut)]
pub struct Perception(pub LocalView);

/// The robot's four potentials, their vectors, and the inputs of the rule ε.
#[derive(Component, Clone, Copy, Debug, Default)]
pub struct PotentialField {
    /// RP_Q, RP_T, AR_B, AR_G and their vectors.
    pub potentials: Potentials,
    /// What ε looks at.
    pub context: RuleContext,
}

/// The robot's current level: from ε for ASPL robots, from the chosen action otherwise.
#[derive(Component, Clone, Copy, Debug, Deref, DerefMut)]
pub struct AsplLevel(pub Level);

impl Default for AsplLevel {
    fn default() -> Self {
        AsplLevel(Level::Search)
    }
}

/// The action the robot executes during the current decision cycle.
#[derive(Component, Clone, Copy, Debug)]
pub struct ChosenAction {
    /// The level whose reference direction and kick model apply.
    pub level: Level,
    /// Index (d · 5 + f) inside the level's subspace.
    pub action: usize,
    /// Shirt number of the pass receiver, for level 8.
    pub receiver: Option<u8>,
    /// The discrete state i(p, t) the action was chosen in.
    pub state: u32,
    /// Whether the robot already kicked in this cycle (one kick per cycle).
    pub kicked: bool,
    /// Decision cycles this choice has been held for; `u32::MAX` for the placeholder of a
    /// kick-off, which no one chose, so the first decision after it is always a fresh one.
    pub held: u32,
}

impl Default for ChosenAction {
    fn default() -> Self {
        ChosenAction {
            level: Level::Search,
            action: NEUTRAL_ACTION,
            receiver: None,
            state: 0,
            kicked: false,
            held: u32::MAX,
        }
    }
}

/// The robot's learner: its history list and whether it is in its learning phase.
#[derive(Component, Clone, Debug, Default)]
pub struct Learner {
    /// H(p), at most H_max entries; emptied at every trial end.
    pub history: History,
    /// True while this robot learns (Boltzmann choice and updates); false: it acts greedily
    /// from its table and does not update.
    pub learning: bool,
}

/// The robot's own random stream, derived from the match seed and its [`RobotId`], so no
/// draw depends on the order in which robots are visited.
#[derive(Component, Deref, DerefMut)]
pub struct RobotRng(pub ChaCha8Rng);

/// The action a human driver asks for (desktop app): a drive direction and a kick.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct HumanCommand {
    /// Desired drive, unit length or zero.
    pub drive: Vec2,
    /// Kick towards the heading at the next kickable step.
    pub kick: bool,
}

/// The action of an external robot (the Python API) for the next decision cycle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ExternalAction {
    /// Index d · 5 + f inside the subspace of the level the rule ε chose (the paper's
    /// choice, made from outside).
    Subspace(usize),
    /// A level and the index d · 5 + f inside its subspace.
    Level(Level, usize),
    /// A drive (pitch coordinates, length at most 1 of the full force) and a kick along the
    /// heading at this fraction of the full kick speed (0: no kick) at the cycle's first
    /// kickable step.
    Raw {
        /// Drive direction and throttle.
        drive: Vec2,
        /// Kick speed as a fraction of the full kick, 0 to 1.
        kick: f32,
    },
}

/// What an external robot was told to do this cycle (`None`: its level's neutral action).
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct ExternalCommand(pub Option<ExternalAction>);

/// The clock and score of the match.
#[derive(Resource, Clone, Debug, Default)]
pub struct MatchState {
    /// Games finished before the current one (0-based index of the current game).
    pub game: u32,
    /// Physics steps into the current game.
    pub step: u64,
    /// Decision cycles completed in the current game.
    pub cycle: u32,
    /// Goals in the current game, indexed by [`Team::index`].
    pub score: [u32; 2],
    /// Trials finished in the current game.
    pub trials: u32,
    /// Whether the current physics step begins a decision cycle.
    pub decision_step: bool,
    /// Set on the last step of a game; the next step starts a new one.
    pub game_over: bool,
    /// Whether the first game has begun (kick-off placed, learners assigned).
    pub started: bool,
}

/// The learned tables of each team that learns (`None` for scripted, random, human).
#[derive(Resource, Clone, Debug, Default)]
pub struct Policies(pub PerTeam<Option<TeamPolicy>>);

/// How learning runs: the length of the run (for the β schedule), and per team whether it
/// learns and whether it plays greedily (evaluation).
#[derive(Resource, Clone, Debug)]
pub struct LearnControl {
    /// Games in the whole run: β rises from `beta_start` to `beta_end` over them.
    pub total_games: u32,
    /// Per team: learning on (Boltzmann choice, backups) or off.
    pub learning: PerTeam<bool>,
    /// Games the policies were trained for before this run: β continues from there (the
    /// desktop app resumes trained policies; the trainer starts at 0).
    pub games_before: u32,
}

impl Default for LearnControl {
    fn default() -> Self {
        LearnControl {
            total_games: 1000,
            learning: PerTeam::new(true, true),
            games_before: 0,
        }
    }
}

/// Requests from a front end, applied at the start of the next step.
#[derive(Resource, Clone, Debug, Default)]
pub struct SimControl {
    /// Abandon the current game and start a new one at kick-off.
    pub new_game: bool,
    /// Put robots and ball back to the kick-off positions, keeping clock and score.
    pub kick_off: bool,
    /// Move the ball here (and stop it).
    pub place_ball: Option<Vec2>,
}

/// Outcome of a trial that ended during this step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TrialEnd {
    /// The team that scored, or `None` when the game ran out of time.
    pub scorer: Option<Team>,
}

impl TrialEnd {
    /// R(t_e) for `team`: +1 if it scored, −1 if it conceded, 0 at a time-out.
    pub fn reward(&self, team: Team) -> f32 {
        match self.scorer {
            Some(t) if t == team => 1.0,
            Some(_) => -1.0,
            None => 0.0,
        }
    }
}

/// What happened during the current step (cleared at its start).
#[derive(Resource, Clone, Debug, Default)]
pub struct StepEvents {
    /// A trial ended in this step.
    pub trial_end: Option<TrialEnd>,
    /// The kicks of this step.
    pub kicks: Vec<KickEvent>,
    /// Where own- or cross-team collision episodes began in this step.
    pub collisions: Vec<Vec2>,
}

/// One kick: who, at which level, from where, and what the referee made of it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KickEvent {
    /// The kicker.
    pub by: RobotId,
    /// The level whose action kicked.
    pub level: Level,
    /// The ball's position at the kick.
    pub from: Vec2,
    /// The ball's new velocity (m/s).
    pub velocity: Vec2,
    /// Shot, pass or neither, by the kick's geometry (set by the referee after the step's
    /// physics; [`KickClass::Other`] until then).
    pub class: KickClass,
}

/// The referee's memory of the ball and the robots: who touched the ball last, since when,
/// the shot or pass in flight, and which robots are in contact.
#[derive(Resource, Clone, Debug, Default)]
pub struct BallTracker {
    /// The last robot to touch the ball.
    pub last_touch: Option<RobotId>,
    /// Decision cycles since any robot touched the ball.
    pub cycles_untouched: u32,
    /// The shot or pass in flight (Table 2's attempts).
    pub attempts: AttemptTracker,
    /// Robot-robot contact episodes.
    pub contacts: ContactEpisodes,
}

/// Every finished game of the match, in order.
#[derive(Resource, Clone, Debug, Default)]
pub struct GameLog(pub Vec<GameReport>);
